"""``mrta.compare``: experiment sweeps, the crash-safe results file, resume, summaries, figures,
the Ray backend, and the shipped experiment files."""

from __future__ import annotations

import csv
import io
import math
import os
import pickle
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

import mrta_env
from mrta.compare import (
    RESULTS_FILE,
    CompareError,
    ci95,
    compare,
    episodes,
    load_results,
    run_episode,
    summarize,
)
from mrta.experiment import load_experiment
from mrta_env.config import ConfigError

#: 2 grid points x 2 policies x 2 seeds; light objects so tasks finish in a short episode
SMALL = {
    "name": "small",
    "description": "test sweep",
    "scenario": "deadline",
    "set": {"world.ticks": 1200, "tasks.weight": 10},
    "grid": {"tasks.deadline": [150, 400]},
    "policies": [{"name": "guerrero_oliver", "interference": "none"}, {"name": "random"}],
    "seeds": [0, 1],
}

#: 12 episodes long enough (~0.3 s each) to be killed part-way
KILLABLE = {
    "name": "killable",
    "scenario": "deadline",
    "set": {"world.ticks": 15000, "tasks.weight": 10},
    "grid": {"tasks.deadline": [300, 600, 900]},
    "policies": [{"name": "greedy_nearest"}, {"name": "random"}],
    "seeds": [0, 1],
}


def metric_names(scenario: str, overrides: dict) -> list[str]:
    """The env's metrics, then the policy's decision counts (baselines.diagnosis)."""
    from baselines.diagnosis import diagnosis_columns

    env = mrta_env.parallel_env(scenario, **overrides)
    env.reset(seed=0)
    return list(env.unwrapped.metrics()) + diagnosis_columns(env.unwrapped.K)


def read_rows(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    """Header and rows of a results.csv as raw text cells."""
    text = path.read_text()
    assert text.endswith("\n")
    reader = csv.reader(io.StringIO(text))
    header = next(reader)
    return header, [dict(zip(header, r, strict=True)) for r in reader]


def row_key(row: dict[str, str]) -> tuple:
    """An episode's identity from its cells (independent of mrta.compare's key function)."""
    return tuple(
        row[c]
        for c in ("policy", "interference", "policy.seed", "tasks.deadline", "seed")
        if c in row
    )


def by_key(rows: list[dict[str, str]]) -> dict[tuple, dict[str, str]]:
    out = {row_key(r): r for r in rows}
    assert len(out) == len(rows), "duplicate episode rows"
    return out


def same(a: float, b: float) -> bool:
    return (math.isnan(a) and math.isnan(b)) or a == b


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("small") / "run"
    df = compare(SMALL, out, workers=2, progress=False)
    return out, df


# --------------------------------------------------------------------------- end to end


def test_small_experiment_end_to_end(small_run):
    out, df = small_run
    import baselines

    metrics = metric_names("deadline", SMALL["set"])
    header, rows = read_rows(out / RESULTS_FILE)
    go_params = list(baselines.available()["guerrero_oliver"])
    assert go_params[:5] == ["interference", "model", "alpha", "beta", "gamma"]
    assert list(baselines.available()["random"]) == ["seed"]
    expected = [
        "experiment", "policy",
        *go_params,  # every guerrero_oliver parameter, with its default when not set
        "policy.seed",  # random's `seed`, renamed: `seed` is the episode's
        "model_sha256",  # the hash of the files the row's policy read (its model)
        "tasks.deadline", "seed", *metrics,
    ]  # fmt: skip
    assert header == expected
    assert list(df.columns) == expected
    assert (out / RESULTS_FILE).read_text().count("experiment,policy") == 1

    # one row per episode, each episode once
    assert len(rows) == 8 and len(df) == 8
    assert sorted(by_key(rows)) == sorted(
        (p, i, s, str(d), str(seed))
        for d in (150, 400)
        for p, i, s in (("guerrero_oliver", "none", ""), ("random", "", "0"))
        for seed in (0, 1)
    )
    for r in rows:
        assert r["experiment"] == "small"
        if r["policy"] == "guerrero_oliver":  # self-describing: defaults filled in
            assert (r["model"], r["alpha"], r["policy.seed"]) == ("default", "", "")
            assert r["model_sha256"] == ""  # interference=none reads no model file
        else:
            assert (r["interference"], r["model"], r["policy.seed"]) == ("", "", "0")
            assert r["model_sha256"] == ""  # nor does random

    # a row holds exactly what run_episode gives for that episode
    r = next(r for r in rows if r["policy"] == "guerrero_oliver" and r["tasks.deadline"] == "400")
    direct = run_episode(
        "deadline",
        {**SMALL["set"], "tasks.deadline": 400},
        "guerrero_oliver",
        {"interference": "none"},
        int(r["seed"]),
    )
    for m in metrics:
        assert same(float(r[m]) if r[m] else math.nan, direct[m]), m

    # the frame is the file, in episode order
    assert load_results(out).equals(load_results(out / RESULTS_FILE))
    assert df[["policy", "tasks.deadline", "seed"]].astype(str).agg("/".join, axis=1).tolist() == [
        f"{p}/{d}/{s}" for d in (150, 400) for p in ("guerrero_oliver", "random") for s in (0, 1)
    ]

    summary = (out / "summary.md").read_text()
    assert "±" in summary and "Student t" in summary
    for text in (
        "guerrero_oliver",
        "random",
        "| 150 |",
        "| 400 |",
        "weight_delivered",
        "deadline_met_rate",
    ):
        assert text in summary, text
    main, paired = summary.split("## Paired differences against `guerrero_oliver`")
    paired, diagnosis = paired.split("## Diagnosis")
    table = [ln for ln in main.splitlines() if ln.startswith("| 1") or ln.startswith("| 4")]
    assert len(table) == 4  # 2 grid points x 2 policies
    rows = [ln for ln in paired.splitlines() if ln.startswith("| 1") or ln.startswith("| 4")]
    assert [r.split(" | ")[1:3] for r in rows] == [["random", "2"], ["random", "2"]]
    rows = [ln for ln in diagnosis.splitlines() if ln.startswith("| 1") or ln.startswith("| 4")]
    assert [r.split(" | ")[1:3] for r in rows] == [
        [p, "2"] for _ in (150, 400) for p in ("guerrero_oliver", "random")
    ]
    assert summary == summarize(df, load_experiment(SMALL))

    assert df[[c for c in df.columns if c.startswith("lateness_")]].to_numpy().sum() > 0
    figures = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert figures == ["deadline_met.png", "lateness.png"]
    for name in figures:
        data = (out / "figures" / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000

    settings = yaml.safe_load((out / "experiment.yaml").read_text())
    assert load_experiment(settings).model_dump() == load_experiment(SMALL).model_dump()
    assert not [p for p in out.rglob(".*") if p.is_file()], "temporary files left behind"


def test_refuses_to_overwrite_without_resume(small_run):
    out, _ = small_run
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    with pytest.raises(CompareError, match=r"resume.*--out"):
        compare(SMALL, out, workers=1, progress=False)
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before


def test_resume_repairs_a_torn_last_line_and_runs_only_what_is_missing(small_run, tmp_path):
    src, _ = small_run
    out = tmp_path / "run"
    shutil.copytree(src, out)
    results = out / RESULTS_FILE
    full = results.read_text()
    lines = full.splitlines(keepends=True)
    torn = lines[-1][: len(lines[-1]) // 2]  # half a row, no newline: a write cut short
    results.write_text("".join(lines[:-2]) + torn)

    with pytest.warns(UserWarning, match="torn last line"):
        df = compare(SMALL, out, workers=1, resume=True, progress=False)
    header, rows = read_rows(results)
    _, ref = read_rows(src / RESULTS_FILE)
    assert len(rows) == 8 and len(df) == 8
    assert by_key(rows) == by_key(ref)  # the two lost rows were run again, identically

    # nothing left to do: the file is untouched
    again = results.read_bytes()
    compare(SMALL, out, workers=1, resume=True, progress=False)
    assert results.read_bytes() == again

    # a grown experiment (one more seed) runs only the new episodes
    grown = {**SMALL, "seeds": [0, 1, 2]}
    df = compare(grown, out, workers=1, resume=True, progress=False)
    _, rows = read_rows(results)
    assert len(rows) == 12 and len(df) == 12
    assert results.read_bytes().startswith(again)


def test_resume_refuses_other_settings_or_columns(small_run, tmp_path):
    src, _ = small_run
    out = tmp_path / "run"
    shutil.copytree(src, out)
    before = (out / RESULTS_FILE).read_bytes()
    with pytest.raises(CompareError, match="other settings"):
        compare(SMALL, out, resume=True, progress=False, overrides={"world.ticks": 900})
    other = {**SMALL, "policies": [{"name": "greedy_nearest"}]}  # other parameter columns
    with pytest.raises(CompareError, match="other columns"):
        compare(other, out, resume=True, progress=False)
    assert (out / RESULTS_FILE).read_bytes() == before


def test_bad_policy_is_refused_before_anything_is_written(tmp_path):
    bad = {
        **SMALL,
        "policies": [
            {"name": "random", "bogus": 1},
            {"name": "threshold_priority", "threshold": -1},
        ],
    }
    with pytest.raises(ConfigError) as err:
        compare(bad, tmp_path / "run", progress=False)
    assert "policies.0.bogus" in str(err.value)
    assert not (tmp_path / "run").exists()
    with pytest.raises(ConfigError, match=r"(?s)policies\.0.*threshold = -1"):
        compare(
            {**SMALL, "policies": [{"name": "threshold_priority", "threshold": -1}]},
            tmp_path / "run",
            progress=False,
        )
    assert not (tmp_path / "run" / RESULTS_FILE).exists()


# --------------------------------------------------------------------------- SIGKILL


#: the child of the SIGKILL test: ``compare`` with a test-only hook, installed from outside
#: mrta.results, that SIGKILLs the process right after the row number $MRTA_TEST_KILL_AFTER_ROWS
#: (counted in this process) was appended: a kill at a known point, with no polling or timing
KILLED_CHILD = """
import os, signal, sys
import mrta.compare as mc
import mrta.results as mr

kill_after = int(os.environ["MRTA_TEST_KILL_AFTER_ROWS"])
append = mr.Appender.append
appended = 0

def append_then_die(self, fields):
    global appended
    append(self, fields)
    appended += 1
    if appended == kill_after:
        os.kill(os.getpid(), signal.SIGKILL)

mr.Appender.append = append_then_die
mc.compare(sys.argv[1], sys.argv[2], workers=1, progress=False, resume=sys.argv[3] == "resume")
"""


def run_killed(exp_path: Path, out: Path, kill_after: int, resume: bool) -> None:
    env = {**os.environ, "MRTA_TEST_KILL_AFTER_ROWS": str(kill_after)}
    proc = subprocess.run(
        [
            sys.executable,
            "-c",
            KILLED_CHILD,
            str(exp_path),
            str(out),
            "resume" if resume else "new",
        ],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        timeout=300,
    )
    assert proc.returncode == -signal.SIGKILL, proc.stderr.decode()[-2000:]


def test_resume_after_sigkill_gives_the_uninterrupted_rows(tmp_path):
    exp_path = tmp_path / "killable.yaml"
    exp_path.write_text(yaml.safe_dump(KILLABLE))
    n = len(episodes(exp_path))
    assert n == 12

    reference = tmp_path / "reference"
    compare(exp_path, reference, workers=2, progress=False)
    _, ref_rows = read_rows(reference / RESULTS_FILE)

    out = tmp_path / "killed"
    results = out / RESULTS_FILE
    run_killed(exp_path, out, kill_after=5, resume=False)  # killed after its 5th row
    _, rows = read_rows(results)
    assert len(rows) == 5
    assert (out / "experiment.yaml").exists()
    first = results.read_bytes()

    run_killed(exp_path, out, kill_after=3, resume=True)  # a resumed run, killed in turn
    _, rows = read_rows(results)
    assert len(rows) == 8 and results.read_bytes().startswith(first)

    compare(exp_path, out, workers=2, resume=True, progress=False)
    header, rows = read_rows(results)
    keys = [row_key(r) for r in rows]
    assert len(keys) == len(set(keys)) == n  # every episode once: none lost, none duplicated
    assert by_key(rows) == by_key(ref_rows)  # and bit-identical to the uninterrupted run


def test_settings_are_written_before_the_results_header(tmp_path, monkeypatch):
    import mrta.compare as mc

    class Killed(BaseException):
        """Stands for a kill between the two writes."""

    real = mc.atomic_write_bytes

    def write(path, data, **kwargs):
        if Path(path).name == RESULTS_FILE:
            raise Killed
        return real(path, data, **kwargs)

    out = tmp_path / "run"
    monkeypatch.setattr(mc, "atomic_write_bytes", write)
    with pytest.raises(Killed):
        compare(SMALL, out, workers=1, progress=False)
    assert (out / "experiment.yaml").exists() and not (out / RESULTS_FILE).exists()
    monkeypatch.undo()
    # nothing to resume: a fresh run starts there (no results means no refusal)
    df = compare({**SMALL, "seeds": [0]}, out, workers=1, progress=False)
    assert len(df) == 4


# --------------------------------------------------------------------------- Ray


def test_ray_backend_gives_the_local_rows(small_run, tmp_path):
    ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'mrta-env[ray]')")
    src, _ = small_run
    ray.init(num_cpus=2, include_dashboard=False)
    try:
        df = compare(SMALL, tmp_path / "ray", backend="ray", workers=2, progress=False)
        assert ray.is_initialized(), "compare shut down a Ray it did not start"
    finally:
        ray.shutdown()
    header, rows = read_rows(tmp_path / "ray" / RESULTS_FILE)
    local_header, local_rows = read_rows(src / RESULTS_FILE)
    assert header == local_header and len(df) == 8
    assert by_key(rows) == by_key(local_rows)


# --------------------------------------------------------------------------- pieces


def test_ci95_is_student_t():
    mean, hw = ci95([1.0, 2.0, 3.0])
    assert mean == 2.0
    assert hw == pytest.approx(
        4.302652729911275 / math.sqrt(3), rel=1e-9
    )  # t(0.975, 2) * s / sqrt(n)
    assert ci95([5.0, float("nan"), 5.0]) == (5.0, 0.0)
    m, h = ci95([7.0])
    assert m == 7.0 and math.isnan(h)
    assert all(math.isnan(v) for v in ci95([]))


def test_episodes_are_the_full_product_with_stable_keys():
    eps = episodes(SMALL)
    assert len(eps) == 8
    assert len({e.key for e in eps}) == 8
    assert [e.key for e in eps] == [e.key for e in episodes(load_experiment(SMALL))]
    first = eps[0]
    assert (
        first.policy == "guerrero_oliver"
        and first.seed == 0
        and first.overrides == {"tasks.deadline": 150}
    )
    assert first.param_dict["model"] == "default"  # defaults filled in
    assert first.key.startswith(
        "guerrero_oliver(interference=none, model=default, alpha=, beta=, gamma="
    )
    assert first.key.endswith(") | tasks.deadline=150 | seed=0")
    assert pickle.loads(pickle.dumps(first)) == first
    assert pickle.loads(pickle.dumps(run_episode)) is run_episode
    with pytest.raises(ConfigError, match="listed twice"):
        episodes({**SMALL, "seeds": [0, 0]})


def test_the_sweep_owns_columns_keys_and_rows():
    from mrta.grid import MODEL_COLUMN, Sweep

    exp = load_experiment(SMALL)
    names = metric_names("deadline", SMALL["set"])
    sweep = Sweep(exp).with_metrics(names)
    assert sweep.param_columns["seed"] == "policy.seed"  # random's seed: the episode's is taken
    assert sweep.header.index(MODEL_COLUMN) == sweep.header.index("tasks.deadline") - 1
    assert sweep.policy_keys()[1] == "random(seed=0)"
    metrics = dict.fromkeys(names, 1.5)
    for ep in sweep.episodes:
        row = dict(zip(sweep.header, sweep.row(ep, metrics, "ab" * 32), strict=True))
        assert sweep.row_key(row) == ep.key  # a row read back names its episode
        assert sweep.row_policy_key(row) == ep.policy_key
        assert row[MODEL_COLUMN] == "ab" * 32 and row["weight_delivered"] == "1.5"
    assert sweep.row_key({**row, "policy": "greedy_nearest"}) is None  # not the experiment's
    assert [e.key for e in sweep.episodes] == [e.key for e in episodes(exp)]


def test_inputs_record_the_versions_of_each_run(small_run, tmp_path):
    import json

    from mrta_env.versions import versions

    src, _ = small_run
    out = tmp_path / "run"
    shutil.copytree(src, out)
    assert json.loads((out / "inputs.json").read_text())["versions"] == [versions()]
    compare({**SMALL, "seeds": [0, 1, 2]}, out, workers=1, resume=True, progress=False)
    assert json.loads((out / "inputs.json").read_text())["versions"] == [versions()]  # once


EXPERIMENTS = {
    "interference": 8 * 7 * 1 * 3,
    "deadline_auction": 3 * 4 * 16,  # 3 deadlines x 2 interference terms x 2 readings x 16 seeds
    "priorities": 4 * 10 * 12,
    "priorities_by_priority": 1 * 10 * 16,
    "dynamic_assignment": None,  # a grid or, with `points`, the diagonal: checked below
    "dynamic_assignment_comm": 14 * 1 * 3,
}


@pytest.mark.parametrize("name", sorted(EXPERIMENTS))
def test_shipped_experiments_validate(name):
    import baselines

    exp = load_experiment(name)
    assert exp.name == name and "paper" in exp.description.lower()
    eps = episodes(exp)
    if EXPERIMENTS[name] is not None:
        assert len(eps) == EXPERIMENTS[name]
    for spec in exp.policies:
        assert spec.name in baselines.available()
    if name == "dynamic_assignment":
        diagonal = {
            (e.policy, e.overrides["robots.0.count"], e.seed)
            for e in eps
            if e.overrides.get("robots.0.count") == e.overrides.get("tasks.count")
        }
        assert diagonal == {
            (p, n, s)
            for p in ("lexicographic", "fcfs", "bertsekas")
            for n in (10, 20, 30, 40, 50)
            for s in (0, 1, 2)
        }
    if name == "priorities":
        teams = [
            sorted(g["load_capacity"] for g in e.overrides["robots"] for _ in range(g["count"]))
            for e in eps[:: 10 * 12]
        ]
        assert teams == [[3, 3, 3, 3, 3], [1, 1, 1, 1, 11], [1, 1, 3, 5, 5], [1, 2, 3, 4, 5]]
        assert {(e.param_dict["threshold"], e.param_dict["preemption"]) for e in eps} == {
            (t, p) for t in (0, 2, 4, 6, 8) for p in (False, True)
        }
