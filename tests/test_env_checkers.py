"""The peers' own conformance checkers on the project's adapters: gymnasium's ``check_env`` on
every gymnasium-facing single env (:class:`learning.vec_env.StackedAgents` over the base env
with flat observations, the task-choice env and the bid env), and TorchRL's
``check_env_specs`` on every preset through its ``PettingZooWrapper``."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import mrta_env
from learning.bid_env import bid_env
from learning.task_env import task_env
from learning.vec_env import StackedAgents
from mrta_env.config import preset_names

SHORT = {"world.ticks": 300}

ADAPTERS = {
    "flat base env": lambda p: mrta_env.parallel_env(p, **SHORT, **{"env.observation": "flat"}),
    "task-choice env": lambda p: task_env(p, **SHORT),
    "bid env": lambda p: bid_env(p, **SHORT),
}


@pytest.mark.parametrize("preset", preset_names())
@pytest.mark.parametrize("adapter", sorted(ADAPTERS))
def test_gymnasium_check_env_passes_on_stacked_agents(adapter, preset):
    env = StackedAgents(ADAPTERS[adapter](preset))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a checker warning is a failure too
        check_env(env, skip_render_check=True)
    env.close()


def test_stacked_agents_reset_seeds_np_random():
    env = StackedAgents(ADAPTERS["flat base env"]("deadline"))
    env.reset(seed=3)
    a = env.np_random.integers(1 << 30, size=4)
    env.reset(seed=3)
    np.testing.assert_array_equal(a, env.np_random.integers(1 << 30, size=4))
    assert env.np_random_seed == 3


@pytest.mark.parametrize("preset", preset_names())
def test_torchrl_check_env_specs_passes(preset):
    pytest.importorskip("torchrl")
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper
    from torchrl.envs.utils import check_env_specs

    env = PettingZooWrapper(
        env=mrta_env.parallel_env(preset, **SHORT),
        use_mask=True,
        categorical_actions=True,
        seed=0,
    )
    check_env_specs(env, seed=0)
    env.close()
