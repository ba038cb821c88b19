"""mrta-env: a PettingZoo multi-robot task-allocation env on a pymunk world.

>>> import mrta_env
>>> env = mrta_env.parallel_env("deadline", **{"tasks.deadline": 900})
>>> obs, infos = env.reset(seed=0)

Every preset is also a versioned PettingZoo module (``mrta_env.deadline_v2.parallel_env()``),
registered on import: ``pettingzoo.make("parallel", "mrta/deadline_v2")``.
``mrta_env.vector_env("deadline", num_envs=8)`` batches E copies into ``(E, n, ...)`` arrays
(:mod:`mrta_env.vector_env`); ``gymnasium.make_vec("mrta/deadline-v2", num_envs=8)`` gives them
as a gymnasium vector env with one slot per agent.
"""

from mrta_env import actions  # noqa: F401  (KEEP, serve(slot), release(K))
from mrta_env.config import (
    ConfigError,
    ScenarioConfig,
    load_scenario,
    preset_names,
)
from mrta_env.environment import (
    AgentKeyError,
    MRTAAECEnv,
    MRTAParallelEnv,
    env,
    parallel_env,
    raw_env,
)
from mrta_env.registration import register_envs
from mrta_env.snapshot import RobotView, Snapshot, TaskView
from mrta_env.vector_env import CopyError, VectorEnv, vector_env

__version__ = "0.1.0"

register_envs()

__all__ = [
    "AgentKeyError",
    "ConfigError",
    "CopyError",
    "MRTAAECEnv",
    "MRTAParallelEnv",
    "RobotView",
    "ScenarioConfig",
    "Snapshot",
    "TaskView",
    "VectorEnv",
    "env",
    "load_scenario",
    "parallel_env",
    "preset_names",
    "raw_env",
    "vector_env",
]
