"""The torchrl training backend (``mrta train --backend torchrl``): time limits bootstrap in the
collector's output, runs on 2 MultiSyncCollector workers and on 2 Ray workers produce a model
the ``learned`` policy plays (every batch collected by the learner's current weights), and a
run killed with SIGKILL resumes with its step count."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

pytest.importorskip("torchrl", reason="the torchrl backend needs torchrl (the integrations extra)")

import baselines  # noqa: E402
import mrta_env  # noqa: E402
from learning.run_files import read_model_meta  # noqa: E402
from learning.torchrl_backend.envs import GROUP, make_torchrl_env  # noqa: E402
from learning.torchrl_backend.nets import SetCritic, SharedActor  # noqa: E402
from learning.torchrl_backend.train import STATE_NAME, _as_batch, gae, sampler, train  # noqa: E402
from mrta.cli import app  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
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
#: ends by termination: two objects, no respawn
TERMINATED = {**TINY, "world.ticks": 5000, "tasks.respawn": False, "tasks.weight": 2}
HP = {"n_steps": 40, "n_epochs": 2}


def _collect(overrides, frames, seed=5):
    from torchrl.collectors import Collector

    env = make_torchrl_env("task", "deadline", overrides, {}, seed)
    D = env.observation_spec[GROUP, "observation"].shape[-1]
    torch.manual_seed(0)
    actor = SharedActor(D, 4, [16], torch.nn.Tanh, False)
    c = Collector(env, sampler(actor, True), frames_per_batch=frames, total_frames=frames)
    td = next(iter(c))
    c.shutdown()
    return td


def _replay(overrides, actions, seed=5):
    """The task-choice env replayed with the collector's actions: its states, per step."""
    from learning.train import make_env

    env = make_env("task", "deadline", overrides, {})
    env.reset(seed=seed)
    states, ends = [env.state()], []
    for a in actions:
        _, _, term, trunc, _ = env.step({f"robot_{i}": int(x) for i, x in enumerate(a)})
        states.append(env.state())
        ends.append((any(term.values()), any(trunc.values())))
        if not env.agents:
            break
    return states, ends


def test_a_time_limit_is_a_truncation_whose_last_state_the_advantage_bootstraps_from():
    td = _collect(TRUNCATED, 60)
    b = _as_batch(td)
    trunc = td["next", "truncated"].squeeze(-1)
    assert trunc.any() and not td["next", "terminated"].any()
    first = int(torch.nonzero(trunc)[0])
    states, ends = _replay(TRUNCATED, td[GROUP, "action"][: first + 1].numpy())
    assert ends[-1] == (False, True) and len(ends) == first + 1
    # the collector keeps the episode's last state in `next`, not the reset's first state
    np.testing.assert_allclose(td["next", "state"][first].numpy(), states[-1])
    assert not torch.equal(td["state"][first + 1], td["next", "state"][first])
    assert float(td["state"][first + 1][-1]) == 0.0  # a fresh episode's time
    critic = SetCritic(2)
    v, v_next = critic(b.state), critic(b.next_state)
    r = b.reward.mean(-1)
    adv, _ = gae(r, v, v_next, b.terminated, b.done, 0.9, 0.0)
    # lambda 0: the TD error, bootstrapped from V(last state) at the time limit
    expect = r[0, first] + 0.9 * v_next[0, first] - v[0, first]
    assert torch.allclose(adv[0, first], expect) and abs(float(v_next[0, first].detach())) > 0
    # and the advantage does not run on into the next episode
    adv1, _ = gae(r, v, v_next, b.terminated, b.done, 0.9, 1.0)
    assert torch.allclose(adv1[0, first], expect)


def test_a_termination_does_not_bootstrap():
    td = _collect(TERMINATED, 400)
    b = _as_batch(td)
    term = b.terminated[0]
    assert term.any() and not td["next", "truncated"].any()
    t = int(torch.nonzero(term)[0])
    critic = SetCritic(2)
    v, v_next = critic(b.state), critic(b.next_state)
    r = b.reward.mean(-1)
    adv, _ = gae(r, v, v_next, b.terminated, b.done, 0.9, 0.95)
    assert torch.allclose(adv[0, t], r[0, t] - v[0, t])


class OnPolicy:
    """Checks every batch against the learner's weights of that moment: the log-probabilities
    the workers recorded are the learner's (the weights were pushed after every update)."""

    def __init__(self) -> None:
        self.batches = 0
        self.worst = 0.0

    def __call__(self, td, learner) -> None:
        b = _as_batch(td)
        with torch.no_grad():
            dist = learner.actor.distribution(b.obs, b.mask)
            lp = dist.log_prob(b.action)
            if learner.continuous:
                lp = lp.sum(-1)
        self.worst = max(self.worst, float((lp - b.log_prob).abs().max()))
        self.batches += 1


def _plays(model: Path, scenario, overrides) -> dict:
    policy = baselines.make("learned", path=str(model))
    env = mrta_env.parallel_env(scenario, **overrides)
    env.reset(seed=3)
    policy.reset(env)
    while env.agents:
        env.step(policy.act(env))
    return env.unwrapped.metrics()


def _check_run(res, out: Path, check: OnPolicy, mode: str, algo: str, tiny: str) -> None:
    assert res.num_timesteps >= 600
    assert check.batches >= 3 and check.worst < 1e-4
    meta = read_model_meta(out / "model.zip")
    assert meta["backend"] == "torchrl" and meta["algo"] == algo and meta["shape"]["mode"] == mode
    with zipfile.ZipFile(out / "model.zip") as z:
        assert sorted(z.namelist()) == ["mrta.json", "policy.pth"]
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["backend"] == "torchrl" and cfg["collectors"] == 2
    assert cfg["num_timesteps"] == res.num_timesteps and cfg["collect_frames_per_s"] > 0
    assert (out / "curve.png").is_file() and list((out / "tb").glob("*/events.out.tfevents.*"))
    ckpts = sorted((out / "checkpoints").glob("step_*.zip"))
    assert ckpts and ckpts[-1].name == f"step_{res.num_timesteps:012d}.zip"
    with zipfile.ZipFile(ckpts[-1]) as z:
        assert STATE_NAME in z.namelist()
    m = _plays(out / "model.zip", tiny, {})
    assert 0 <= m["deadline_met_rate"] <= 1 or np.isnan(m["deadline_met_rate"])
    # the shape check: another slot count is refused, naming both shapes
    with pytest.raises(ValueError, match="was trained for"):
        _plays(out / "model.zip", tiny, {"tasks.count": 4})


def test_two_multisync_workers_train_mappo_through_the_cli(tiny, tmp_path, entry_points):
    from typer.testing import CliRunner

    out = tmp_path / "mappo"
    check = OnPolicy()
    import learning.torchrl_backend.train as tb

    real = tb.train

    def with_check(*args, **kwargs):
        return real(*args, callbacks=[check], **kwargs)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(tb, "train", with_check)
        mp.delenv("RAY_ADDRESS", raising=False)
        res = CliRunner().invoke(app, [
            "train", tiny, "--backend", "torchrl", "--collectors", "2", "--timesteps", "600",
            "--hp", "n_steps=40", "--hp", "n_epochs=2", "--out", str(out), "--eval-seeds", "0",
            "--no-progress",
        ])  # fmt: skip
    assert res.exit_code == 0, res.output
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["collection"] == "local" and cfg["algo"] == "mappo"

    class Res:
        num_timesteps = cfg["num_timesteps"]

    _check_run(Res, out, check, "task", "mappo", tiny)


def test_two_ray_workers_train_ippo_in_bid_mode(tiny, tmp_path, entry_points):
    ray = pytest.importorskip("ray", reason="the Ray collection needs ray (the ray extra)")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        check = OnPolicy()
        out = tmp_path / "ippo"
        res = train(tiny, mode="bid", algo="ippo", timesteps=600, out=out, collectors=2,
                    hyperparams=HP, progress=False, collection="ray", callbacks=[check])  # fmt: skip
    finally:
        ray.shutdown()
    assert res.config["collection"] == "ray"
    _check_run(res, out, check, "bid", "ippo", tiny)


def test_a_run_killed_with_sigkill_resumes_with_its_step_count(tiny, tmp_path):
    out = tmp_path / "killed"
    code = (
        "from learning.torchrl_backend.train import train\n"
        f"train({tiny!r}, timesteps=100000, out={str(out)!r}, hyperparams={HP!r}, "
        "checkpoint_every=120, progress=False, collection='local')\n"
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and len(list((out / "checkpoints").glob("*.zip"))) < 2:
            assert proc.poll() is None, "the training process ended before it was killed"
            time.sleep(0.5)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the learner and its collector workers
        proc.wait()
    ckpts = sorted((out / "checkpoints").glob("step_*.zip"))
    assert len(ckpts) >= 2 and not (out / "model.zip").exists()
    killed_at = int(ckpts[-1].stem.split("_")[1])
    target = killed_at + 240
    res = train(tiny, timesteps=target, out=out, hyperparams=HP, checkpoint_every=120,
                progress=False, collection="local", resume=True)  # fmt: skip
    assert res.config["resumed_from"] == str(ckpts[-1])
    assert killed_at < res.num_timesteps and res.num_timesteps - killed_at <= 240 + 120
    assert res.num_timesteps >= target
    # the checkpoints go on from the step count, and so does the curve
    steps = [int(p.stem.split("_")[1]) for p in sorted((out / "checkpoints").glob("*.zip"))]
    assert steps[-1] == res.num_timesteps and all(s > 0 for s in steps)
    from learning.curves import returns

    logged = [r["step"] for r in returns(out)]
    assert logged and max(logged) == res.num_timesteps
    # other settings are refused
    with pytest.raises(ValueError, match="other settings"):
        train(tiny, timesteps=target, out=out, hyperparams={"n_steps": 41}, progress=False,
              collection="local", resume=True)  # fmt: skip


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["--backend", "jax"], "--backend 'jax'"),
        (["--algo", "mappo"], "torchrl backend"),
        (["--backend", "torchrl", "--algo", "maskable_ppo"], "allowed: mappo, ippo"),
        (["--backend", "torchrl", "--envs", "2"], "--collectors"),
        (["--collectors", "2"], "--backend torchrl"),
        (["--backend", "torchrl", "--net", "cnn"], "net='cnn'"),
    ],
)
def test_bad_backend_arguments_exit_2(tiny, tmp_path, args, words):
    from typer.testing import CliRunner

    res = CliRunner().invoke(app, ["train", tiny, "--out", str(tmp_path / "r"), "--timesteps",
                                   "10", "--eval-seeds", "0", *args])  # fmt: skip
    assert res.exit_code == 2 and words in res.output, res.output
    assert not (tmp_path / "r").exists()


def test_model_files_name_their_backend(tmp_path):
    from learning.run_files import validate_meta

    meta = {"format": 2, "shape": {"mode": "task", "K": 2, "robots": 3,
                                   "observation_size": 41, "actions": 4},
            "algo": "mappo", "net": {"kind": "mlp", "pi": [64], "vf": [64],
                                     "activation": "tanh"},
            "auction": {}, "scenario": "deadline", "overrides": {}}  # fmt: skip
    with pytest.raises(ValueError, match="backend"):
        validate_meta(meta, "m.zip")  # no backend: sb3, which does not train mappo
    assert validate_meta({**meta, "backend": "torchrl"}, "m.zip").backend == "torchrl"
    assert validate_meta({**meta, "algo": "ppo"}, "m.zip").backend == "sb3"
    json.dumps(meta)


@pytest.mark.parametrize("mode", ["task", "bid"])
def test_the_set_actor_trains_and_plays_any_slot_count_and_team_size(tiny, tmp_path, mode):
    out = tmp_path / f"set_{mode}"
    with pytest.MonkeyPatch.context() as mp:
        mp.delenv("RAY_ADDRESS", raising=False)
        res = train(tiny, mode=mode, timesteps=400, out=out, collectors=1, net="set",
                    hyperparams={"n_steps": 40, "n_epochs": 2},
                    progress=False)  # fmt: skip
    meta = read_model_meta(res.model_path)
    assert meta["backend"] == "torchrl" and meta["net"]["kind"] == "set"
    assert "vf" not in meta["net"] and len(meta["net"]["inputs"]) == 3
    K = mrta_env.parallel_env(tiny).unwrapped.K
    for overrides in ({}, {"tasks.count": K + 2}, {"robots.0.count": 5}):
        # strict actions: any action the masks do not allow raises; so does a refused shape
        m = _plays(res.model_path, tiny, {**overrides, "env.strict_actions": True})
        assert m["ticks"] > 0


def test_the_set_actor_permutes_with_the_slots():
    from learning.nets import layout_for
    from learning.torchrl_backend.nets import SetActor

    torch.manual_seed(0)
    env = mrta_env.parallel_env("deadline")
    obs, _ = env.reset(seed=2)
    K = env.unwrapped.K
    layout = layout_for("task", K, 0)
    actor = SetActor("task", layout.size, K + 2, False, 32, "tanh")
    a = env.agents[0]
    x = np.concatenate([obs[a]["observation"], obs[a]["action_mask"].astype(np.float32)])
    perm = [2, 0, 1]
    from mrta_env import observe as ob

    own = ob.N_SELF + ob.N_SELF_PER_K * K
    y = x.copy()
    for new, old in enumerate(perm):  # task blocks, the assignment one-hot and the mask entries
        y[own + ob.N_TASK * new : own + ob.N_TASK * (new + 1)] = x[
            own + ob.N_TASK * old : own + ob.N_TASK * (old + 1)
        ]
        y[ob.S_ASSIGNMENT + new] = x[ob.S_ASSIGNMENT + old]
        y[layout.size - (K + 2) + 1 + new] = x[layout.size - (K + 2) + 1 + old]
    with torch.no_grad():
        px = actor(torch.as_tensor(x)[None])[0]
        py = actor(torch.as_tensor(y)[None])[0]
    torch.testing.assert_close(py[1 : K + 1], px[1 : K + 1][perm], atol=1e-6, rtol=0)
    torch.testing.assert_close(py[[0, K + 1]], px[[0, K + 1]], atol=1e-6, rtol=0)
