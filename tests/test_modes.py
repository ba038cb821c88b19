"""learning.modes: one registry of learned-policy modes. A mode registered from this file alone
(an env, its sizes and how ``learned`` acts, one ``register_mode`` call) trains, is saved, and
plays through the ``learned`` policy; each mode's default algorithm applies wherever ``algo`` is
not given."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import baselines
import mrta_env
from learning.modes import (
    LearnedMode,
    base_rows,
    mode_names,
    register_mode,
    resolve_algo,
    unregister_mode,
)
from learning.run_files import read_model_meta
from learning.task_env import TaskChoiceEnv, decision_masks
from learning.train import train
from mrta_env.actions import KEEP, n_actions
from mrta_env.observe import obs_dim


class NoMaskEnv(TaskChoiceEnv):
    """The task-choice env whose observations leave the action mask out."""

    def __init__(self, scenario, **overrides):
        super().__init__(scenario, **overrides)
        size = self._obs_space.shape[0] - (self.K + 2)
        self._obs_space = gymnasium.spaces.Box(-np.inf, np.inf, (size,), dtype=np.float32)

    def _cut(self, obs):
        return {a: o[: -(self.K + 2)] for a, o in obs.items()}

    def reset(self, seed=None, options=None):
        obs, infos = super().reset(seed=seed, options=options)
        return self._cut(obs), infos

    def step(self, actions):
        obs, *rest = super().step(actions)
        return (self._cut(obs), *rest)


def _no_mask_env(scenario, overrides, auction):
    return NoMaskEnv(scenario, **overrides)


def _no_mask_act(policy, env):
    base = env.unwrapped
    rows, masks = base_rows(env)
    allowed = decision_masks(masks, base.snapshot())
    acts = policy.predict(rows)
    out = {}
    for a in env.agents:
        i = base.agent_index[a]
        ok = allowed[i, 1:].any() and allowed[i, int(acts[i])]
        out[a] = int(acts[i]) if ok else KEEP
    return out


TOY = LearnedMode(
    "toy_no_mask",
    "choose a task per robot, blind to the mask",
    _no_mask_env,
    lambda D, K: (D, n_actions(K)),
    lambda size, actions: (
        gymnasium.spaces.Box(-np.inf, np.inf, (size,), dtype=np.float32),
        gymnasium.spaces.Discrete(actions),
    ),
    _no_mask_act,
    algos=("ppo",),
    default_algo="ppo",
)


@pytest.fixture
def toy_mode():
    register_mode(TOY)
    yield TOY
    unregister_mode(TOY.name)


def test_a_mode_registered_from_a_test_file_trains_and_plays(toy_mode, tiny, tmp_path,
                                                              entry_points):  # fmt: skip
    res = train(tiny, mode=toy_mode.name, timesteps=300, seed=0, out=tmp_path / "toy",
                hyperparams={"n_steps": 32, "batch_size": 48}, progress=False)  # fmt: skip
    assert res.num_timesteps >= 300
    meta = read_model_meta(res.model_path)
    assert meta["algo"] == "ppo"  # the toy mode's default
    assert meta["shape"] == {"mode": "toy_no_mask", "K": 3, "robots": 3,
                             "observation_size": obs_dim(3, 0), "actions": 5}  # fmt: skip
    env = mrta_env.parallel_env(tiny)
    env.reset(seed=5)
    pol = baselines.make("learned", path=str(res.model_path))
    pol.reset(env)
    steps = 0
    while env.agents:
        env.step(pol.act(env))
        steps += 1
    assert steps > 0 and env.unwrapped.metrics()["ticks"] > 0
    from learning.train import make_env

    assert isinstance(make_env(toy_mode.name, tiny), NoMaskEnv)


def test_a_mode_is_refused_once_unregistered(tiny, tmp_path):
    assert "toy_no_mask" not in mode_names()
    with pytest.raises(ValueError, match="mode='toy_no_mask'; allowed: bid, task, utility"):
        train(tiny, mode="toy_no_mask", out=tmp_path / "r", progress=False)
    assert not (tmp_path / "r").exists()


def test_each_mode_trains_with_its_default_algorithm(tiny, tmp_path):
    assert resolve_algo("bid", None) == "ppo" and resolve_algo("task", None) == "maskable_ppo"
    res = train(tiny, mode="bid", timesteps=96, seed=0, out=tmp_path / "bid",
                hyperparams={"n_steps": 32, "batch_size": 48}, progress=False)  # fmt: skip
    assert res.config["algo"] == "ppo" and res.config["mode"] == "bid"
    with pytest.raises(ValueError, match="does not train mode='bid'"):
        resolve_algo("bid", "maskable_ppo")


def test_registering_checks_the_mode(toy_mode):
    with pytest.raises(ValueError, match="already registered"):
        register_mode(TOY)
    with pytest.raises(ValueError, match="unknown algorithms a2c"):
        register_mode(LearnedMode("x", "", _no_mask_env, TOY.sizes, TOY.spaces, TOY.act,
                                  algos=("a2c",), default_algo="a2c"))  # fmt: skip
    with pytest.raises(ValueError, match="default_algo 'ppo' is not in algos"):
        LearnedMode("x", "", _no_mask_env, TOY.sizes, TOY.spaces, TOY.act,
                    algos=("maskable_ppo",), default_algo="ppo")  # fmt: skip
