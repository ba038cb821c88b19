"""Model files are read without unpickling anything: crafted pickles in a checkpoint's SB3 data
or in its weights run nothing (the ``learned`` policy, ``mrta curve`` and ``mrta train --resume``
refuse or ignore them), members are read with size bounds, ``mrta.json`` is validated naming the
field, and the shipped models, converted to the current format, play the episodes they played
before."""

from __future__ import annotations

import base64
import io
import json
import pickle
import shutil
import tracemalloc
import zipfile
from pathlib import Path

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

import baselines
import mrta_env
from learning.run_files import (
    META_NAME,
    POLICY_NAME,
    last_checkpoint,
    read_model_meta,
    upgrade_model_file,
)
from learning.train import train
from mrta.cli import app
from mrta_env.config_errors import ConfigError

MODELS = Path(__file__).parent.parent / "learning" / "models"
#: the models shipped before preset version 2 (observation size 53 at K = 3), kept as fixtures
#: of the model-file format and of its conversion; they no longer fit the env's observations
V1_MODELS = Path(__file__).parent / "data" / "v1_models"
HP = {"n_steps": 32, "batch_size": 48}


class Payload:
    """Unpickled, it creates the file ``path`` (``open(path, "w")``): a stand-in for any code."""

    def __init__(self, path: Path):
        self.path = str(path)

    def __reduce__(self):
        return (open, (self.path, "w"))


def _pickled(path: Path) -> str:
    return base64.b64encode(pickle.dumps(Payload(path))).decode()


def _torch_payload(path: Path) -> bytes:
    buf = io.BytesIO()
    torch.save(Payload(path), buf)
    return buf.getvalue()


def craft(src: Path, dst: Path, marks: Path, *, data=True, weights=(), extra_entry=False) -> Path:
    """A copy of the model file ``src`` with a payload (creating a file in ``marks``) in every
    pickled entry of its SB3 data (``data``), in each member of ``weights``, and
    (``extra_entry``) in a pickled entry SB3 does not know."""
    with zipfile.ZipFile(src) as z:
        items = {i.filename: z.read(i) for i in z.infolist()}
    if data and "data" in items:
        d = json.loads(items["data"])
        for key, value in d.items():
            if isinstance(value, dict) and ":serialized:" in value:
                value[":serialized:"] = _pickled(marks / f"data.{key}")
        if extra_entry:
            d["evil"] = {":type:": "<class 'x'>", ":serialized:": _pickled(marks / "data.evil")}
        items["data"] = json.dumps(d).encode()
    for member in weights:
        items[member] = _torch_payload(marks / member)
    with zipfile.ZipFile(dst, "w") as z:
        for name, content in items.items():
            z.writestr(name, content)
    return dst


@pytest.fixture(scope="module")
def run(tiny, tmp_path_factory, entry_points):
    out = tmp_path_factory.mktemp("run") / "bid"
    train(tiny, mode="bid", algo="ppo", timesteps=96, seed=0, out=out, hyperparams=HP,
          checkpoint_every=96, progress=False, envs=1)  # fmt: skip
    return out


def _resume_copy(run: Path, dst: Path) -> Path:
    shutil.copytree(run, dst, ignore=shutil.ignore_patterns("tb", "model.zip", "config.yaml"))
    return last_checkpoint(dst)


def test_the_payloads_are_live(run, tmp_path):
    """The payloads create their file when anything unpickles them (else the tests below would
    prove nothing); SB3's own loader without replacements runs those in the data."""
    pickle.loads(base64.b64decode(_pickled(tmp_path / "a")))
    assert (tmp_path / "a").exists()
    torch.load(io.BytesIO(_torch_payload(tmp_path / "b")), weights_only=False)
    assert (tmp_path / "b").exists()
    from stable_baselines3.common.save_util import json_to_data

    bad = craft(last_checkpoint(run), tmp_path / "bad.zip", tmp_path)
    json_to_data(zipfile.ZipFile(bad).read("data").decode())  # what SB3's load does with it
    assert (tmp_path / "data.lr_schedule").exists() and (tmp_path / "data.policy_class").exists()


def test_learned_runs_no_pickle_of_a_crafted_file(run, tiny, tmp_path, entry_points):
    marks = tmp_path / "marks"
    marks.mkdir()
    ckpt = last_checkpoint(run)
    # pickles in every entry of the SB3 data: never read by `learned`, which plays the weights
    only_data = craft(ckpt, tmp_path / "data.zip", marks)
    env = mrta_env.parallel_env(tiny)
    env.reset(seed=1)
    pol = baselines.make("learned", path=str(only_data))
    pol.reset(env)
    while env.agents:
        env.step(pol.act(env))
    # a pickle in the weights: refused, in the policy, `mrta run` and evaluation
    in_weights = craft(ckpt, tmp_path / "weights.zip", marks, weights=(POLICY_NAME,))
    with pytest.raises(ValueError, match="not a plain state dict of tensors"):
        baselines.make("learned", path=str(in_weights)).reset(env)
    res = CliRunner().invoke(app, ["run", tiny, "--policy", f"learned:path={in_weights}",
                                   "--no-progress"])  # fmt: skip
    assert res.exit_code == 2 and "policy.pth: not a plain state dict" in res.output, res.output
    assert "Traceback" not in res.output
    assert list(marks.iterdir()) == []


def test_mrta_curve_refuses_a_crafted_checkpoint(run, tmp_path, entry_points):
    marks = tmp_path / "marks"
    marks.mkdir()
    folder = tmp_path / "run"
    (folder / "checkpoints").mkdir(parents=True)
    ckpt = last_checkpoint(run)
    craft(ckpt, folder / "checkpoints" / ckpt.name, marks, weights=(POLICY_NAME,))
    res = CliRunner().invoke(app, ["curve", str(folder), "--seeds", "1", "--workers", "1",
                                   "--out", str(tmp_path / "c.png")])  # fmt: skip
    assert res.exit_code == 2, res.output
    assert "not a plain state dict of tensors" in res.output and "Traceback" not in res.output
    assert list(marks.iterdir()) == [] and not (tmp_path / "c.png").exists()


def test_resume_replaces_every_pickled_entry(run, tiny, tmp_path, entry_points):
    """Pickles in the entries SB3 writes are replaced, not loaded: the run resumes, and
    nothing was run; the weights and the step counter are the checkpoint's."""
    marks = tmp_path / "marks"
    marks.mkdir()
    out = tmp_path / "resumed"
    ckpt = _resume_copy(run, out)
    before = torch.load(io.BytesIO(zipfile.ZipFile(ckpt).read(POLICY_NAME)), weights_only=True)
    craft(ckpt, ckpt, marks)
    pickled = [k for k, v in json.loads(zipfile.ZipFile(ckpt).read("data")).items()
               if isinstance(v, dict) and ":serialized:" in v]  # fmt: skip
    assert {"policy_class", "lr_schedule", "clip_range", "observation_space"} <= set(pickled)
    from stable_baselines3.common.callbacks import BaseCallback

    class Capture(BaseCallback):
        def _on_training_start(self) -> None:
            self.steps = self.model.num_timesteps
            self.weights = {k: v.clone() for k, v in self.model.policy.state_dict().items()}

        def _on_step(self) -> bool:
            return True

    cap = Capture()
    res = train(tiny, mode="bid", algo="ppo", timesteps=192, seed=0, out=out, hyperparams=HP,
                checkpoint_every=96, progress=False, resume=True, callbacks=[cap])  # fmt: skip
    assert list(marks.iterdir()) == []
    assert cap.steps == int(ckpt.name[5:-4]) and res.num_timesteps >= 192
    assert all(torch.equal(cap.weights[k], v) for k, v in before.items())


@pytest.mark.parametrize(
    "kw, words",
    [
        (
            {"extra_entry": True},
            "pickled entries that cannot be rebuilt without running code (evil)",
        ),
        ({"data": False, "weights": (POLICY_NAME,)}, "cannot be loaded, refused"),
        ({"data": False, "weights": ("policy.optimizer.pth",)}, "cannot be loaded, refused"),
        ({"data": False, "weights": ("pytorch_variables.pth",)}, "cannot be loaded, refused"),
    ],
)
def test_mrta_train_resume_refuses_a_crafted_checkpoint(run, tiny, tmp_path, kw, words):
    marks = tmp_path / "marks"
    marks.mkdir()
    out = tmp_path / "resumed"
    ckpt = _resume_copy(run, out)
    craft(ckpt, ckpt, marks, **kw)
    res = CliRunner().invoke(app, ["train", tiny, "--mode", "bid", "--timesteps", "192",
                                   "--seed", "0", "--out", str(out), "--resume", "--hp",
                                   "n_steps=32", "--hp", "batch_size=48", "--checkpoint-every",
                                   "96", "--no-progress", "--eval-seeds", "0"])  # fmt: skip
    assert res.exit_code == 2, res.output
    assert words in " ".join(res.output.split()) and "Traceback" not in res.output
    assert list(marks.iterdir()) == []
    assert not (out / "model.zip").exists()


def test_a_checkpoint_with_other_members_is_not_resumed(run, tiny, tmp_path):
    out = tmp_path / "resumed"
    ckpt = _resume_copy(run, out)
    with zipfile.ZipFile(ckpt, "a") as z:
        z.writestr("extra.pth", b"x")
    with pytest.raises(ValueError, match="members 'extra.pth'"):
        train(tiny, mode="bid", algo="ppo", timesteps=192, seed=0, out=out, hyperparams=HP,
              checkpoint_every=96, progress=False, resume=True)  # fmt: skip


def test_a_checkpoint_with_bad_episodes_is_not_resumed(run, tiny, tmp_path):
    out = tmp_path / "resumed"
    ckpt = _resume_copy(run, out)
    with zipfile.ZipFile(ckpt) as z:
        items = {i.filename: z.read(i) for i in z.infolist()}
    assert json.loads(items["mrta_episodes.json"]) == []  # no episode finished in 96 steps
    items["mrta_episodes.json"] = json.dumps([{"r": 1.0, "l": -1, "t": 0.5}]).encode()
    with zipfile.ZipFile(ckpt, "w") as z:
        for name, content in items.items():
            z.writestr(name, content)
    with pytest.raises(ConfigError, match=r"mrta_episodes.json\):\n  episodes.0.l = -1: "):
        train(tiny, mode="bid", algo="ppo", timesteps=192, seed=0, out=out, hyperparams=HP,
              checkpoint_every=96, progress=False, resume=True)  # fmt: skip


def _with_meta(src: Path, dst: Path, meta: object = None, raw: bytes | None = None) -> Path:
    with zipfile.ZipFile(src) as z:
        items = {i.filename: z.read(i) for i in z.infolist()}
    items[META_NAME] = raw if raw is not None else json.dumps(meta).encode()
    with zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as z:
        for name, content in items.items():
            z.writestr(name, content)
    return dst


def test_an_oversized_member_is_refused_before_it_is_inflated(tmp_path):
    src = V1_MODELS / "deadline_task.zip"
    bomb = tmp_path / "bomb.zip"
    with zipfile.ZipFile(src) as z:
        weights = z.read(POLICY_NAME)
    with zipfile.ZipFile(bomb, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr(POLICY_NAME, weights)
        with z.open(META_NAME, "w") as f:  # 64 MB of spaces, a few tens of kB packed
            chunk = b" " * (1 << 20)
            for _ in range(64):
                f.write(chunk)
    assert bomb.stat().st_size < 1 << 20
    tracemalloc.start()
    with pytest.raises(ValueError, match=r"its mrta.json is 67,108,864 bytes unpacked; .* at most"):
        read_model_meta(bomb)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 4 << 20, peak  # nothing near the member's size was allocated


def _meta(**changes):
    meta = json.loads(zipfile.ZipFile(V1_MODELS / "deadline_task.zip").read(META_NAME))
    for dotted, value in changes.items():
        *path, last = dotted.split("__")
        d = meta
        for p in path:
            d = d[p]
        if value is KeyError:
            del d[last]
        else:
            d[last] = value
    return meta


@pytest.mark.parametrize(
    "meta, words",
    [
        (_meta(shape__mode=KeyError), "shape.mode: required key is missing"),
        (
            _meta(shape__mode="vote"),
            "shape.mode = 'vote': unknown mode; allowed: bid, task, utility",
        ),
        (_meta(shape__K="3"), "shape.K = '3': "),
        (_meta(shape__robots=True), "shape.robots = True: "),
        (_meta(shape__observation_size=53.0), "shape.observation_size = 53.0: "),
        (_meta(shape=[1, 2]), "shape = [1, 2]: must be a mapping of keys"),
        (_meta(net__activation="sigmoid"), "net.activation = 'sigmoid': must be one of tanh"),
        (_meta(net__kind="transformer"), "net.kind = 'transformer': must be the network's kind"),
        (_meta(net__pi=[4096] * 16), "net = "),
        (_meta(algo="ppo2"), "algo = 'ppo2': mode task trains with maskable_ppo, ppo"),
        (_meta(format=3), "format = 3: must be 2"),
        (_meta(surprise=1), "surprise = 1: unknown key"),
        ([1, 2, 3], "<top level> = [1, 2, 3]: must be a mapping of keys"),
    ],
)
def test_a_bad_meta_is_refused_naming_the_field(tmp_path, meta, words, entry_points):
    path = _with_meta(V1_MODELS / "deadline_task.zip", tmp_path / "m.zip", meta)
    with pytest.raises(ConfigError, match="^invalid model file") as err:
        read_model_meta(path)
    assert words in str(err.value)
    res = CliRunner().invoke(app, ["run", "deadline", "--policy", f"learned:path={path}",
                                   "--no-progress"])  # fmt: skip
    assert res.exit_code == 2 and words in res.output and "Traceback" not in res.output


@pytest.mark.parametrize(
    "raw, words", [(b"{not json", "its mrta.json is not JSON"), (b"[" * 100_000, "not JSON")]
)
def test_a_meta_that_is_not_json_is_refused(tmp_path, raw, words):
    path = _with_meta(V1_MODELS / "deadline_task.zip", tmp_path / "m.zip", raw=raw)
    with pytest.raises(ValueError, match=words):
        read_model_meta(path)


def test_weights_that_do_not_fit_the_described_network_are_refused(tmp_path, entry_points):
    path = _with_meta(V1_MODELS / "deadline_task.zip", tmp_path / "m.zip",
                      _meta(net__pi=[32, 32]))  # fmt: skip
    with pytest.raises(ValueError, match=r"weights do not fit the network .* \[32, 32\]"):
        from learning.learned import load_network

        load_network(path)


def test_an_earlier_format_is_refused_with_the_way_to_convert_it(tmp_path):
    old = _meta(format=KeyError, net=KeyError)
    path = _with_meta(V1_MODELS / "deadline_task.zip", tmp_path / "old.zip", old)
    with pytest.raises(ValueError, match="earlier format .*`python -m learning.run_files upgrade"):
        read_model_meta(path)
    new = upgrade_model_file(path, tmp_path / "new.zip")
    assert read_model_meta(new) == read_model_meta(V1_MODELS / "deadline_task.zip")
    assert new.read_bytes() == (V1_MODELS / "deadline_task.zip").read_bytes()


#: what each shipped model computed before its conversion to the current format, measured with
#: the earlier loader (SB3's ``load`` of the earlier files, which are in the repository's
#: history) on a fixed batch of 64 observations (``_batch``): the masked action probabilities of
#: the task models (the first row, the sum of action x probability, the most likely action of
#: every row) and the bid model's action means (the first row, their sum and absolute sum).
#: Independent of the world, so it holds across preset versions (the conversion was also checked
#: episode by episode on preset version 0, when it was made).
BEFORE_CONVERSION = {
    "task": {
        "probs_sum": 64.0,
        "probs_first": [
            3.7999998312443495e-05,
            0.0007810000097379088,
            1.9999999949504854e-06,
            0.9991790056228638,
            0.0,
        ],
        "probs_weighted": 92.96992359543583,
        "argmax": [
            3,
            1,
            0,
            1,
            2,
            3,
            1,
            2,
            1,
            0,
            3,
            0,
            0,
            0,
            4,
            0,
            2,
            3,
            0,
            0,
            1,
            1,
            3,
            0,
            1,
            1,
            3,
            1,
            1,
            1,
            3,
            1,
            0,
            0,
            0,
            0,
            2,
            0,
            1,
            0,
            1,
            1,
            2,
            1,
            2,
            3,
            0,
            2,
            1,
            1,
            4,
            4,
            3,
            2,
            1,
            0,
            0,
            3,
            3,
            0,
            3,
            0,
            1,
            3,
        ],
    },
    "task_scratch": {
        "probs_sum": 64.0,
        "probs_first": [
            0.07994800060987473,
            0.4507580101490021,
            0.4024919867515564,
            0.06680099666118622,
            0.0,
        ],
        "probs_weighted": 100.21256743744016,
        "argmax": [
            1,
            1,
            1,
            1,
            1,
            3,
            1,
            2,
            1,
            2,
            0,
            0,
            0,
            2,
            0,
            1,
            1,
            1,
            1,
            0,
            1,
            2,
            1,
            2,
            1,
            1,
            2,
            1,
            1,
            2,
            1,
            1,
            2,
            0,
            0,
            2,
            2,
            0,
            1,
            0,
            1,
            1,
            1,
            1,
            2,
            1,
            2,
            2,
            1,
            1,
            1,
            1,
            1,
            2,
            2,
            1,
            1,
            1,
            1,
            0,
            0,
            2,
            1,
            1,
        ],
    },
    "bid": {
        "mean_sum": -21.957355499267578,
        "mean_first": [0.3484500050544739, -0.07647000253200531, 0.43607398867607117],
        "mean_abs": 71.27996826171875,
    },
}


def _batch(size: int, n_actions: int, masked: bool) -> np.ndarray:
    rng = np.random.default_rng(20261218)
    x = rng.uniform(-1, 1, (64, size)).astype(np.float32)
    if masked:
        m = (rng.random((64, n_actions)) < 0.6).astype(np.float32)
        m[:, 0] = 1.0  # keep is always valid
        x[:, -n_actions:] = m
    return x


@pytest.mark.parametrize("name", list(BEFORE_CONVERSION))
def test_the_converted_shipped_models_compute_as_before(name):
    import torch

    from learning.learned import load_network

    path = V1_MODELS / f"deadline_{name}.zip"
    with zipfile.ZipFile(path) as z:
        assert sorted(z.namelist()) == [META_NAME, POLICY_NAME]  # nothing pickled ships
    meta, net = load_network(path)
    expected = BEFORE_CONVERSION[name]
    masked = meta.shape.mode == "task"
    x = _batch(meta.shape.observation_size, meta.shape.actions, masked)
    with torch.no_grad():
        obs = torch.as_tensor(x)
        if masked:
            mask = x[:, -meta.shape.actions :] > 0.5
            probs = net.get_distribution(obs, action_masks=mask).distribution.probs.numpy()
            assert probs.argmax(1).tolist() == expected["argmax"]
            np.testing.assert_allclose(probs[0], expected["probs_first"], atol=2e-6)
            weighted = float((probs * np.arange(meta.shape.actions)).sum())
            assert weighted == pytest.approx(expected["probs_weighted"], abs=1e-4)
        else:
            mean = net.get_distribution(obs).distribution.mean.numpy()
            np.testing.assert_allclose(mean[0], expected["mean_first"], atol=2e-6)
            assert float(mean.sum()) == pytest.approx(expected["mean_sum"], abs=1e-4)
            assert float(np.abs(mean).sum()) == pytest.approx(expected["mean_abs"], abs=1e-4)


def test_the_shipped_model_plays_an_episode_and_version_1_models_are_refused():
    from learning.learned import LearnedPolicy

    env = mrta_env.parallel_env("deadline", **{"tasks.deadline": 900, "world.ticks": 3000})
    pol = LearnedPolicy(path=str(MODELS / "general_task.zip"), deterministic=False)
    env.reset(seed=4_000_000)
    pol.reset(env)
    while env.agents:
        env.step(pol.act(env))
    assert env.unwrapped.metrics()["tasks_finished"] >= 3
    old = LearnedPolicy(path=str(V1_MODELS / "deadline_task.zip"))
    with pytest.raises(ValueError, match="observation size 53.*observation size 61"):
        old.reset(env)
