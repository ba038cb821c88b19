"""mrta-env: a PettingZoo multi-robot task-allocation env on a pymunk world.

>>> import mrta_env
>>> env = mrta_env.parallel_env("deadline", **{"tasks.deadline": 900})
>>> obs, infos = env.reset(seed=0)
"""

from mrta_env.config import (
    ConfigError,
    ScenarioConfig,
    load_scenario,
    preset_names,
)
from mrta_env.env import AgentKeyError, MRTAParallelEnv, env, parallel_env, raw_env
from mrta_env.snapshot import RobotView, Snapshot, TaskView

__version__ = "0.1.0"

__all__ = [
    "AgentKeyError",
    "ConfigError",
    "MRTAParallelEnv",
    "RobotView",
    "ScenarioConfig",
    "Snapshot",
    "TaskView",
    "env",
    "load_scenario",
    "parallel_env",
    "preset_names",
    "raw_env",
]
