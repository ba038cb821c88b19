"""The slot-equivariant networks (learning.nets, ``mrta train --net set``): permuting the task
slots of a real observation permutes the action probabilities and bids (to 1e-6), the same
weights run at K = 3 and 5 and at 5 and 20 robots, a tiny ``mrta train --net set`` run in task
and bid modes gives a model that ``learned`` plays on another team size and K, and a model file
whose network does not fit this version is refused with one clear error."""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pytest
import torch as th
import yaml
from typer.testing import CliRunner

import baselines
import mrta_env
from learning.bid_env import bid_env
from learning.nets import (
    SetCritic,
    SlotSetActor,
    layout_for,
    layout_of_size,
    parameter_count,
    slot_layout,
)
from learning.policies import MaskedSetPolicy, SetPolicy
from learning.run_files import META_NAME, POLICY_NAME, read_model_meta
from learning.task_env import task_env
from mrta.cli import app
from mrta_env.config_errors import ConfigError
from mrta_env.observe import obs_dim

#: a scenario whose task slots and nearby rows are all in use early on
BUSY = {"tasks.count": 4, "robots.0.count": 6, "env.nearby_robots": 3}


def _rollout(env, steps: int, seed: int, rng: np.random.Generator) -> list[np.ndarray]:
    """The observations (n, D) of ``steps`` random decisions of a learner env."""
    from learning.modes import get_mode

    mode = get_mode("bid" if hasattr(env, "auction") else "task")
    obs, _ = env.reset(seed=seed)
    seen = []
    for _ in range(steps):
        if not env.agents:
            break
        seen.append(np.stack([obs[a] for a in env.possible_agents]))
        obs, *_ = env.step(mode.sample_actions(env, rng))
    return seen


def _permuted(x: np.ndarray, layout, perm: np.ndarray) -> np.ndarray:
    """``x`` with slot k's entries (its task block, its assignment bit, its mask or auction
    entries) moved to where slot ``perm^-1(k)`` was: new slot j holds old slot ``perm[j]``."""
    idx = np.asarray(layout.slot_index)
    y = x.copy()
    y[:, idx] = x[:, idx[perm]]
    return y


def _known_rows(x: np.ndarray, layout) -> np.ndarray:
    return x[:, list(layout.known_index)].sum(axis=1)


@pytest.mark.parametrize("mode", ["task", "bid"])
def test_permuted_slots_permute_the_outputs(mode):
    make = task_env if mode == "task" else bid_env
    env = make("deadline", **BUSY)
    layout = slot_layout(env)
    assert (layout.mode, layout.K, layout.M) == (mode, 4, 3)
    th.manual_seed(0)
    cls = MaskedSetPolicy if mode == "task" else SetPolicy
    policy = cls(env.observation_space("robot_0"), env.action_space("robot_0"), lambda _: 1e-3,
                 slot_mode=mode)  # fmt: skip
    x = np.concatenate(_rollout(env, 30, 5, np.random.default_rng(0)))
    x = x[_known_rows(x, layout) >= 2]  # rows where several slots are known: a real test
    assert len(x) > 50
    rng = np.random.default_rng(1)
    actor = policy.mlp_extractor.actor
    with th.no_grad():
        for head in (actor.slot_head, actor.other_head):  # a trained net's scale, not 0.01's
            if head is not None:
                head.weight.normal_(0.0, 0.3)
        out = actor(th.as_tensor(x))
        value = policy.predict_values(th.as_tensor(x)).squeeze(-1)
        assert out.std(dim=0).min() > 0.01  # every output depends on the observation
        for _ in range(5):
            perm = rng.permutation(layout.K)
            if (perm == np.arange(layout.K)).all():
                continue
            y = th.as_tensor(_permuted(x, layout, perm))
            out_y = actor(y)
            slots = list(layout.slot_actions)
            if mode == "task":
                masks = x[:, -(layout.K + 2) :] > 0.5
                masks_y = y.numpy()[:, -(layout.K + 2) :] > 0.5
                p = th.where(th.as_tensor(masks), out, -1e8).softmax(-1)
                p_y = th.where(th.as_tensor(masks_y), out_y, -1e8).softmax(-1)
                # the action probabilities, and SB3's own distribution of them
                dist = policy.get_distribution(y, action_masks=masks_y).distribution
                assert th.allclose(dist.probs, p_y, atol=1e-6)
                np.testing.assert_allclose(p_y[:, slots], p[:, slots][:, perm], atol=1e-6)
                others = list(layout.other_actions)
                np.testing.assert_allclose(p_y[:, others], p[:, others], atol=1e-6)
                assert not np.allclose(p_y[:, slots], p[:, slots], atol=1e-3)  # they did move
            else:
                np.testing.assert_allclose(out_y, out[:, perm], atol=1e-6)
                assert not np.allclose(out_y, out, atol=1e-3)
            np.testing.assert_allclose(policy.predict_values(y).squeeze(-1), value, atol=1e-6)
        # the nearby robots are a set too: their order changes nothing (but float32 sums taken
        # in another order: up to 5e-7 measured)
        near = np.asarray(layout.near_index)
        z = x.copy()
        z[:, near] = x[:, near[::-1]]
        np.testing.assert_allclose(actor(th.as_tensor(z)), out, atol=1e-5)


def test_the_same_weights_run_at_three_and_five_slots_and_any_team_size():
    th.manual_seed(0)
    small = layout_for("task", 3, 2)
    actor = SlotSetActor(small)
    for K, n in ((3, 5), (5, 5), (3, 20), (5, 20)):
        env = task_env("deadline", **{"tasks.count": K, "robots.0.count": n,
                                       "env.nearby_robots": 2})  # fmt: skip
        layout = slot_layout(env)
        x = np.concatenate(_rollout(env, 20, 7, np.random.default_rng(K + n)))
        with th.no_grad():
            out = actor(th.as_tensor(x), layout)
        assert out.shape == (len(x), K + 2) and th.isfinite(out).all()
    # a K = 3 observation written into a K = 5 layout (slots 3 and 4 empty, as a slot no robot
    # knows is): the same logits for the three slots and for keep / release
    env = task_env("deadline", **{"tasks.count": 3, "env.nearby_robots": 2})
    x = np.concatenate(_rollout(env, 30, 2, np.random.default_rng(0)))
    big = layout_for("task", 5, 2)
    y = np.zeros((len(x), big.size), np.float32)
    y[:, list(big.own_index)] = x[:, list(small.own_index)]
    y[:, np.asarray(big.slot_index)[:3]] = x[:, np.asarray(small.slot_index)]
    y[:, np.asarray(big.near_index)] = x[:, np.asarray(small.near_index)]
    with th.no_grad():
        a, b = actor(th.as_tensor(x), small), actor(th.as_tensor(y), big)
    np.testing.assert_allclose(b[:, [0, 1, 2, 3, 6]], a, atol=1e-6)


def test_the_critic_takes_any_team_size_and_robot_order():
    th.manual_seed(0)
    critic = SetCritic(hidden=32)
    for K, n in ((3, 5), (5, 20)):
        env = mrta_env.parallel_env("deadline", **{"tasks.count": K, "robots.0.count": n})
        env.reset(seed=1)
        s = th.as_tensor(env.state())[None]
        with th.no_grad():
            v = critic(s, K)
            rows = s[0, : 6 * n].reshape(n, 6)[th.randperm(n)]
            t = s.clone()
            t[0, : 6 * n] = rows.reshape(-1)
            assert v.shape == (1,) and th.isfinite(v).all()
            assert th.allclose(critic(t, K), v, atol=1e-6)
    with pytest.raises(ValueError, match="not env.state"):
        critic(th.zeros(1, 10), 4)


def test_layouts_come_from_the_field_tables():
    for mode in ("task", "bid"):
        for K, M in ((1, 0), (3, 2), (7, 5)):
            L = layout_for(mode, K, M)
            used = [*L.own_index, *np.ravel(L.slot_index), *np.ravel(L.near_index)]
            # every entry of the observation is read exactly once
            assert sorted(used) == list(range(L.size))
            assert layout_of_size(mode, L.size, L.actions) == L
            assert L.features == layout_for(mode, 2, 1).features
    assert layout_for("task", 3, 2).size == obs_dim(3, 2) + 5
    with pytest.raises(ValueError, match="not a mode='task' observation"):
        layout_of_size("task", obs_dim(3, 0) + 5 + 1, 5)


@pytest.mark.parametrize(
    "cls, mode, n_other", [(MaskedSetPolicy, "task", 2), (SetPolicy, "bid", 0)]
)
def test_the_parameter_count_is_the_networks(cls, mode, n_other):
    make = task_env if mode == "task" else bid_env
    env = make("deadline")
    p = cls(env.observation_space("robot_0"), env.action_space("robot_0"), lambda _: 1e-3,
            slot_mode=mode, hidden=24)  # fmt: skip
    n = sum(t.numel() for t in p.parameters())
    assert n == parameter_count(p.layout.features, n_other, 24)


# --------------------------------------------------------------------------- training


HP = ["--hp", "n_steps=64", "--hp", "batch_size=96", "--hp", "n_epochs=4"]


@pytest.fixture(scope="module")
def set_runs(tiny, tmp_path_factory, entry_points):
    """A tiny ``mrta train --net set`` run per mode (3 robots, K = 3)."""
    runs = {}
    for mode in ("task", "bid"):
        out = tmp_path_factory.mktemp("set") / mode
        res = CliRunner().invoke(app, ["train", tiny, "--mode", mode, "--net", "set",
                                       "--timesteps", "2000", "--out", str(out), *HP,
                                       "--eval-seeds", "0", "--no-progress"])  # fmt: skip
        assert res.exit_code == 0, res.output
        runs[mode] = out
    return runs


@pytest.mark.parametrize("mode", ["task", "bid"])
def test_a_set_model_plays_another_team_size_and_k(set_runs, tiny, mode):
    out = set_runs[mode]
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["net"]["kind"] == "set" and cfg["net"]["hidden"] == 64
    assert cfg["num_timesteps"] >= 2000
    run = yaml.safe_load((out / "run.yaml").read_text())
    assert run["net"] == {"kind": "set", "hidden": 64, "activation": "tanh"}
    meta = read_model_meta(out / "model.zip")
    assert meta["net"] == cfg["net"] and meta["shape"]["K"] == 3 and meta["shape"]["robots"] == 3
    results = {}
    for over in ({}, {"robots.0.count": 5, "tasks.count": 4}, {"robots.0.count": 8}):
        env = mrta_env.parallel_env(tiny, **over)
        pol = baselines.make("learned", path=str(out / "model.zip"))  # no any_team_size
        env.reset(seed=11)
        pol.reset(env)
        steps = 0
        while env.agents:
            actions = pol.act(env)
            assert set(actions) == set(env.agents)
            env.step(actions)
            steps += 1
        results[env.unwrapped.n, env.unwrapped.K] = env.unwrapped.metrics()["tasks_finished"]
        assert steps > 10
    assert set(results) == {(3, 3), (5, 4), (8, 3)}
    assert sum(results.values()) > 0


def test_a_set_model_samples_reproducibly(set_runs, tiny):
    path = str(set_runs["task"] / "model.zip")

    def episode(seed: int) -> list:
        env = mrta_env.parallel_env(tiny, **{"robots.0.count": 4})
        pol = baselines.make("learned", path=path, deterministic=False, seed=seed)
        env.reset(seed=3)
        pol.reset(env)
        acts = []
        for _ in range(40):
            a = pol.act(env)
            acts.append(sorted(a.items()))
            env.step(a)
        return acts

    state = th.random.get_rng_state()
    first = episode(0)
    assert th.equal(th.random.get_rng_state(), state)  # torch's global stream left alone
    assert episode(0) == first and episode(1) != first


def test_a_set_run_resumes(tiny, tmp_path, entry_points):
    from learning.train import train

    out = tmp_path / "r"
    hp = {"n_steps": 32, "batch_size": 48, "n_epochs": 1}
    train(tiny, mode="bid", net="set", timesteps=96, seed=1, out=out, hyperparams=hp,
          progress=False)  # fmt: skip
    res = train(tiny, mode="bid", net="set", timesteps=192, seed=1, out=out, hyperparams=hp,
                resume=True, progress=False)  # fmt: skip
    assert res.num_timesteps >= 192 and isinstance(res.model.policy, SetPolicy)
    with pytest.raises(ValueError, match="other settings"):
        train(tiny, mode="bid", timesteps=288, seed=1, out=out, hyperparams=hp, resume=True,
              progress=False)  # fmt: skip


@pytest.mark.parametrize(
    "args, words",
    [
        (["--net", "conv"], "net='conv'; allowed: mlp, set"),
        (["--net", "set", "--mode", "bid", "--algo", "maskable_ppo"], "does not train"),
    ],
)
def test_a_bad_net_exits_2_before_anything_is_written(tiny, tmp_path, args, words):
    res = CliRunner().invoke(app, ["train", tiny, "--out", str(tmp_path / "r"), "--timesteps",
                                   "64", "--no-progress", *args])  # fmt: skip
    assert res.exit_code == 2, res.output
    assert words in res.output and "Traceback" not in res.output
    assert not (tmp_path / "r").exists()


def _rewrite_meta(src, dst, change) -> None:
    with zipfile.ZipFile(src) as z:
        meta = json.loads(z.read(META_NAME))
        weights = z.read(POLICY_NAME)
    change(meta)
    with zipfile.ZipFile(dst, "w") as z:
        z.writestr(META_NAME, json.dumps(meta))
        z.writestr(POLICY_NAME, weights)


@pytest.mark.parametrize(
    "change, words",
    [
        (lambda m: m["net"].update(inputs=[17, 11, 4]), "net.inputs"),
        (lambda m: m["net"].update(hidden=32), "do not fit the network"),
        (lambda m: m["net"].update(kind="conv"), "net"),
        (lambda m: m["net"].update(hidden=4096), "net.hidden"),
        (lambda m: m["shape"].update(observation_size=54), "shape.observation_size"),
    ],
)
def test_a_set_model_whose_network_does_not_fit_is_refused(set_runs, tmp_path, change, words):
    from learning.learned import load_network

    bad = tmp_path / "bad.zip"
    _rewrite_meta(set_runs["task"] / "model.zip", bad, change)
    with pytest.raises((ConfigError, ValueError)) as exc:
        load_network(bad)
    assert words in str(exc.value), str(exc.value)
