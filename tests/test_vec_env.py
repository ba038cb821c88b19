"""The ParallelEnv -> SB3 VecEnv adapter: one slot per agent, time limits stay truncations
(``TimeLimit.truncated`` and ``terminal_observation``, and SB3 bootstraps from them), and the
VecEnv methods SB3 2.x and MaskablePPO call."""

from __future__ import annotations

import functools

import numpy as np
import pytest
from sb3_contrib import MaskablePPO
from stable_baselines3 import PPO
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import VecEnvWrapper

from learning.train import make_env
from learning.vec_env import make_vec_env

TINY = {
    "world.arena": [240, 160],
    "world.depot.position": [220, 80],
    "world.depot.radius": 10,
    "robots": [{"count": 3, "load_capacity": 2, "speed": 3}],
    "tasks.count": 2,
    "tasks.weight": 6,
    "tasks.deadline": 150,
}
#: ends on the time limit after a few steps
TRUNCATED = {**TINY, "world.ticks": 300}
#: ends by termination: two objects, no respawn, long episodes
TERMINATED = {**TINY, "world.ticks": 5000, "tasks.respawn": False, "tasks.weight": 2}


def _fn(mode, overrides):
    return functools.partial(make_env, mode, "deadline", overrides, {})


def _keep_all(venv):
    return np.zeros(venv.num_envs, np.int64)


@pytest.mark.parametrize("mode", ["task", "bid"])
def test_one_slot_per_agent_and_truncation_stays_truncation(mode):
    venv = make_vec_env(_fn(mode, TRUNCATED), envs=1)
    twin = make_env(mode, "deadline", TRUNCATED, {})
    assert venv.num_envs == 3
    venv.seed(5)
    obs = venv.reset()
    tobs, _ = twin.reset(seed=5)
    np.testing.assert_array_equal(obs, np.stack([tobs[a] for a in twin.possible_agents]))
    rng = np.random.default_rng(0)
    steps = 0
    for _ in range(1000):
        steps += 1
        if mode == "task":
            masks = venv.action_masks()
            acts = np.array([rng.choice(np.flatnonzero(m)) for m in masks])
        else:
            acts = rng.uniform(-1, 1, (3, twin.K)).astype(np.float32)
        obs, rew, dones, infos = venv.step(acts)
        tobs, trew, tterm, ttrunc, _ = twin.step(
            {a: acts[i] for i, a in enumerate(twin.possible_agents)}
        )
        np.testing.assert_allclose(rew, [trew[a] for a in twin.possible_agents])
        if dones.any():
            break
        np.testing.assert_array_equal(obs, np.stack([tobs[a] for a in twin.possible_agents]))
    assert dones.all() and steps > 2
    assert all(ttrunc.values()) and not any(tterm.values())
    for i, a in enumerate(twin.possible_agents):
        assert infos[i]["TimeLimit.truncated"] is True
        np.testing.assert_array_equal(infos[i]["terminal_observation"], tobs[a])
    # after the auto-reset the slots hold a fresh episode's first observation
    assert not np.array_equal(obs, np.stack([tobs[a] for a in twin.possible_agents]))
    venv.close()


def test_a_real_termination_is_not_flagged_as_truncation():
    venv = make_vec_env(_fn("task", TERMINATED), envs=1)
    venv.seed(0)
    venv.reset()
    rng = np.random.default_rng(0)
    for _ in range(2000):
        acts = np.array([rng.choice(np.flatnonzero(m)) for m in venv.action_masks()])
        _, _, dones, infos = venv.step(acts)
        if dones.any():
            break
    assert dones.all()
    assert all(i["TimeLimit.truncated"] is False for i in infos)
    assert all("terminal_observation" in i for i in infos)
    venv.close()


class Recorder(VecEnvWrapper):
    """Keeps every step's raw rewards, dones and infos."""

    def __init__(self, venv):
        super().__init__(venv)
        self.steps = []

    def reset(self):
        return self.venv.reset()

    def step_wait(self):
        obs, rew, dones, infos = self.venv.step_wait()
        self.steps.append((rew.copy(), dones.copy(), infos))
        return obs, rew, dones, infos


@pytest.mark.parametrize(
    "algo, mode, overrides, bootstrapped",
    [
        (MaskablePPO, "task", TRUNCATED, True),
        (PPO, "bid", TRUNCATED, True),
        (MaskablePPO, "task", TERMINATED, False),
    ],
)
def test_sb3_bootstraps_the_value_at_a_time_limit(algo, mode, overrides, bootstrapped):
    venv = Recorder(make_vec_env(_fn(mode, overrides), envs=1))
    n_steps = 64 if bootstrapped else 512
    model = algo("MlpPolicy", venv, n_steps=n_steps, batch_size=64, seed=0, device="cpu")
    _, callback = model._setup_learn(n_steps * venv.num_envs, callback=None)
    callback.on_training_start(locals(), globals())
    model.collect_rollouts(venv, callback, model.rollout_buffer, n_rollout_steps=n_steps)
    done_steps = [t for t, (_, d, _) in enumerate(venv.steps) if d.any()]
    assert done_steps, "no episode ended inside the rollout"
    t = done_steps[0]
    raw, _, infos = venv.steps[t]
    stored = model.rollout_buffer.rewards[t]
    if bootstrapped:
        term = np.stack([i["terminal_observation"] for i in infos])
        obs_t = model.policy.obs_to_tensor(term)[0]
        import torch

        with torch.no_grad():
            values = model.policy.predict_values(obs_t).numpy().ravel()
        np.testing.assert_allclose(stored, raw + model.gamma * values, rtol=1e-5, atol=1e-5)
        assert np.abs(values).max() > 0  # the bootstrap term is really there
    else:
        np.testing.assert_allclose(stored, raw)  # terminal: nothing added
    venv.close()


def test_vec_env_methods_sb3_calls():
    venv = make_vec_env(_fn("task", TRUNCATED), envs=2)
    try:
        assert venv.num_envs == 6
        assert venv.seed(3) is not None
        obs = venv.reset()
        assert obs.shape == (6, venv.observation_space.shape[0])
        masks = venv.action_masks()
        assert masks.shape == (6, 4) and masks.dtype == bool and masks[:, 0].all()
        assert venv.has_attr("action_masks")
        assert venv.get_attr("n", indices=[0, 4]) == [3, 3]
        assert len(venv.env_method("action_masks", indices=[1, 5])) == 2
        assert venv.env_is_wrapped(Monitor) == [False] * 6
        # two worker processes, seeds 3 and 4: slot 3..5 is the second copy
        twin = make_env("task", "deadline", TRUNCATED, {})
        tobs, _ = twin.reset(seed=4)
        np.testing.assert_array_equal(obs[3:], np.stack([tobs[a] for a in twin.possible_agents]))
    finally:
        venv.close()


@pytest.mark.parametrize("mode", ["task", "bid"])
def test_the_vector_env_route_equals_the_two_layer_route_slot_for_slot(mode):
    """make_vec_env (VectorSlots over mrta_env.vector_env) against StackedAgents in SB3's
    DummyVecEnv split by AgentSlots: the same observations, rewards, dones, masks and infos
    (terminal observations and TimeLimit.truncated included) over two episodes of 2 copies."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from learning.vec_env import AgentSlots, StackedAgents, VectorSlots

    fn = _fn(mode, TRUNCATED)
    new = make_vec_env(fn, envs=2, subprocess=False)
    old = AgentSlots(DummyVecEnv([lambda: StackedAgents(fn()) for _ in range(2)]), 3)
    assert isinstance(new, VectorSlots) and new.num_envs == old.num_envs == 6
    assert new.observation_space == old.observation_space
    assert new.action_space == old.action_space
    new.seed(7)
    old.seed(7)
    np.testing.assert_array_equal(new.reset(), old.reset())
    assert new.reset_infos == old.reset_infos
    rng = np.random.default_rng(1)
    ends = 0
    for _ in range(300):
        if mode == "task":
            masks = new.action_masks()
            np.testing.assert_array_equal(masks, old.action_masks())
            acts = np.array([rng.choice(np.flatnonzero(m)) for m in masks])
        else:
            acts = rng.uniform(-1, 1, (6, 2)).astype(np.float32)
        a, b = new.step(acts), old.step(acts)
        for x, y in zip(a[:3], b[:3], strict=True):
            np.testing.assert_array_equal(x, y)
        for i, j in zip(a[3], b[3], strict=True):
            assert i.keys() == j.keys()
            for k in i:
                np.testing.assert_array_equal(i[k], j[k])
        ends += int(a[2].any())
        if ends == 2:
            break
    assert ends == 2
    new.close()
    old.close()


def test_scaled_rewards_scale_what_the_learner_sees_not_the_logged_returns():
    from stable_baselines3.common.vec_env import VecMonitor

    from learning.vec_env import ScaledRewards

    plain = VecMonitor(make_vec_env(_fn("task", TRUNCATED), envs=1))
    scaled = ScaledRewards(VecMonitor(make_vec_env(_fn("task", TRUNCATED), envs=1)), 0.01)
    for v in (plain, scaled):
        v.seed(3)
        v.reset()
    returns_plain, returns_scaled, seen = [], [], 0.0
    for _ in range(400):
        masks = plain.action_masks()
        serve = masks[:, 1:-1].argmax(axis=1) + 1  # the first task a slot may serve
        a = np.where(masks[:, 1:-1].any(axis=1), serve, 0)
        _, r_plain, _, info_plain = plain.step(a)
        _, r_scaled, _, info_scaled = scaled.step(a)
        np.testing.assert_allclose(r_scaled, 0.01 * r_plain, rtol=1e-6)
        np.testing.assert_array_equal(scaled.action_masks(), plain.action_masks())
        seen += float(np.abs(r_plain).sum())
        returns_plain += [i["episode"]["r"] for i in info_plain if "episode" in i]
        returns_scaled += [i["episode"]["r"] for i in info_scaled if "episode" in i]
    assert seen > 0 and returns_plain  # rewards were paid and episodes ended
    assert returns_scaled == returns_plain  # VecMonitor inside: the env's own returns
