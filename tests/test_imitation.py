"""learning.imitation: the teacher's decisions and returns are recorded as the learner would see
them, behaviour cloning copies a teacher on held-out seeds, and ``train(imitate=...)`` starts PPO
from the copy (saved as the step-0 checkpoint)."""

from __future__ import annotations

import functools

import numpy as np
import pytest
import torch
import yaml
from typer.testing import CliRunner

import baselines
from learning.imitation import agreement, collect, pretrain
from learning.policies import MaskedMlpPolicy
from learning.run_files import CHECKPOINTS
from learning.train import EVAL_SEED_BASE, make_env, train
from mrta.cli import app
from mrta_env.actions import KEEP

TEACHER = "greedy_nearest"  # a function of the observation: a network can copy it closely
TRAIN_SEEDS = list(range(8))
HELD_OUT = [EVAL_SEED_BASE + i for i in range(10)]


@pytest.fixture(scope="module")
def env_fn(tiny):
    return functools.partial(make_env, "task", tiny, None, {})


def _policy(env_fn):
    env = env_fn()
    torch.manual_seed(0)
    return MaskedMlpPolicy(env.observation_space(env.possible_agents[0]),
                           env.action_space(env.possible_agents[0]), lambda _: 3e-4)  # fmt: skip


def test_collect_records_decisions_and_discounted_returns(env_fn):
    gamma = 0.9
    demos = collect(env_fn, TEACHER, [3], gamma=gamma)
    again = collect(env_fn, TEACHER, [3], gamma=gamma)
    for field in ("obs", "actions", "masks", "value_obs", "returns"):
        assert np.array_equal(getattr(demos, field), getattr(again, field)), field
    # a decision is a robot that may do more than keep its task, and the teacher's choice is allowed
    assert demos.masks[:, 1:].any(axis=1).all()
    assert demos.masks[np.arange(len(demos)), demos.actions].all()
    assert (demos.actions != KEEP).any()
    # the return of each robot's first step is its discounted episode reward, played apart
    env = env_fn()
    teacher = baselines.make(TEACHER)
    env.reset(seed=3)
    teacher.reset(env.base)
    discounted, t = np.zeros(env.n), 0
    while env.agents:
        _, rew, *_ = env.step(teacher.act(env.base))
        discounted += gamma**t * np.array([rew.get(a, 0.0) for a in env.possible_agents])
        t += 1
    assert len(demos.returns) == t * env.n
    assert np.allclose(demos.returns[: env.n], discounted, rtol=1e-5)


def test_behaviour_cloning_copies_the_teacher_on_held_out_seeds(env_fn):
    demos = collect(env_fn, TEACHER, TRAIN_SEEDS)
    held = collect(env_fn, TEACHER, HELD_OUT)
    untrained = _policy(env_fn)
    policy = _policy(env_fn)
    stats = pretrain(policy, demos, epochs=300, batch_size=128)
    # an untrained network already agrees on 0.2-0.67 of the decisions (torch seeds 0-5: the
    # teacher's choice follows the relative positions); the copy must do clearly better
    assert stats["agreement"] > 0.95
    assert agreement(policy, held) > max(0.8, agreement(untrained, held) + 0.1)
    # the critic predicts the held-out returns better than their mean does (checked: 0.6 x var)
    with torch.no_grad():
        v = policy.predict_values(torch.as_tensor(held.value_obs)).flatten().numpy()
    assert np.mean((v - held.returns) ** 2) < 0.8 * held.returns.var()


def test_train_starts_from_the_copy(tiny, env_fn, tmp_path):
    from sb3_contrib import MaskablePPO

    out = tmp_path / "run"
    res = train(tiny, mode="task", timesteps=192, out=out, imitate=TEACHER, imitate_episodes=8,
                imitate_epochs=300, hyperparams={"n_steps": 64, "batch_size": 96},
                progress=False, keep_checkpoints=0)  # fmt: skip
    im = res.config["imitation"]
    assert im["teacher"] == TEACHER and im["episodes"] == 8 and im["decisions"] > 0
    assert im["agreement"] > 0.85  # one minibatch of 512 per epoch here: 0.91 when checked
    step0 = out / CHECKPOINTS / f"step_{0:012d}.zip"
    copy = MaskablePPO.load(step0, device="cpu")
    assert copy.num_timesteps == 0
    held = collect(env_fn, TEACHER, HELD_OUT)
    assert agreement(copy.policy, held) > 0.75
    # resuming loads the last checkpoint: nothing is copied again
    again = train(tiny, mode="task", timesteps=256, out=out, imitate=TEACHER, imitate_episodes=8,
                  imitate_epochs=300, hyperparams={"n_steps": 64, "batch_size": 96},
                  progress=False, keep_checkpoints=0, resume=True)  # fmt: skip
    assert "imitation" not in again.config and again.num_timesteps >= 256


@pytest.mark.parametrize(
    "kw, words",
    [
        ({"mode": "bid", "algo": "ppo"}, ["imitate", "mode='task'"]),
        ({"imitate": "no_such_policy"}, ["imitate", "no_such_policy"]),
        ({"imitate_episodes": 0}, ["imitate_episodes", "0", ">= 1"]),
    ],
)
def test_imitation_is_refused_where_it_cannot_apply(tiny, tmp_path, kw, words):
    kw = {"imitate": TEACHER, **kw}
    with pytest.raises(ValueError) as err:
        train(tiny, timesteps=64, out=tmp_path / "run", progress=False, **kw)
    for w in words:
        assert w in str(err.value)
    assert not (tmp_path / "run").exists()


def test_mrta_train_imitate_bad_spec_exits_2(tiny, tmp_path):
    res = CliRunner().invoke(app, ["train", tiny, "--imitate", "no_such_policy", "--timesteps",
                                   "64", "--out", str(tmp_path / "r"), "--eval-seeds", "0"])  # fmt: skip
    assert res.exit_code == 2
    assert "no_such_policy" in res.output


def test_mrta_train_imitate_end_to_end(tiny, tmp_path):
    out = tmp_path / "r"
    res = CliRunner().invoke(app, ["train", tiny, "--imitate", TEACHER, "--imitate-episodes", "2",
                                   "--timesteps", "192", "--hp", "n_steps=64", "--hp",
                                   "batch_size=96", "--keep-checkpoints", "0", "--out", str(out),
                                   "--eval-seeds", "0", "--no-progress"])  # fmt: skip
    assert res.exit_code == 0, res.output
    assert f"imitation of {TEACHER}" in res.output
    assert (out / CHECKPOINTS / f"step_{0:012d}.zip").is_file()
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["imitation"]["episodes"] == 2 and config["imitation"]["teacher"] == TEACHER


def test_each_loss_is_clipped_on_its_own():
    from learning.imitation import _clipped_backward

    w = torch.nn.Parameter(torch.zeros(2))
    small = (w * torch.tensor([0.3, 0.0])).sum()  # gradient norm 0.3: kept as it is
    large = (w * torch.tensor([0.0, 900.0])).sum()  # gradient norm 900: clipped to 0.5
    _clipped_backward([w], (small, large), 0.5)
    np.testing.assert_allclose(w.grad.numpy(), [0.3, 0.5], rtol=1e-5)
    # one clip over the sum, as before, would leave the small loss 0.3 * 0.5 / 900
    w.grad = None
    (small + large).backward()
    torch.nn.utils.clip_grad_norm_([w], 0.5)
    assert float(w.grad[0]) < 1e-3
