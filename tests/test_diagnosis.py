"""The diagnosis of what a policy decided: serve shares per slot, coalitions, and the table.

The counting (baselines.diagnosis) on hand-built steps and on a scripted policy that serves
only slot 0; the columns in results.csv and the Diagnosis section of summary.md; tasks.csv
unchanged; a resume over a results.csv written before the columns existed; the table in
`mrta train`'s evaluation report.
"""

from __future__ import annotations

import csv
import io
import math
import shutil
from pathlib import Path
from types import SimpleNamespace

import pytest

import mrta_env
from baselines.diagnosis import DecisionCounter, diagnosis_columns
from baselines.rollout import run_episode
from mrta.compare import RESULTS_FILE, SUMMARY_FILE, compare
from mrta.results import load_results
from mrta.summary import diagnosis_table
from mrta.task_records import TASK_COLUMNS, TASKS_FILE
from mrta_env.actions import KEEP, serve

SHORT = {"world.ticks": 1200, "tasks.deadline": 900}
COUNTS = diagnosis_columns(3)  # the deadline preset has K = 3 task slots
REPO = Path(__file__).resolve().parents[1]


class OnlySlotZero:
    """Serves slot 0 with every free robot that can serve it; keeps everything else."""

    def reset(self, env) -> None:
        pass

    def act(self, env) -> dict[str, int]:
        snap = env.unwrapped.snapshot()
        servable = snap.servable
        return {
            agent: serve(0) if snap.robots[i].assignment is None and servable[i, 0] else KEEP
            for agent, i in env.unwrapped.agent_index.items()
        }


def header_of(path: Path) -> list[str]:
    return next(csv.reader(io.StringIO(path.read_text())))


# --------------------------------------------------------------------------- the counting


def _fake_env(assignments: list[int | None]) -> SimpleNamespace:
    robots = tuple(SimpleNamespace(assignment=a) for a in assignments)
    raw = SimpleNamespace(
        snapshot=lambda: SimpleNamespace(robots=robots),
        agent_index={f"robot_{i}": i for i in range(len(assignments))},
        world=SimpleNamespace(all_task_records=lambda: []),
    )
    return SimpleNamespace(unwrapped=raw)


def test_counter_counts_accepted_serves_to_free_robots_only():
    c = DecisionCounter(3)
    env = _fake_env([None, None, 2, None])
    # robot_0 serves slot 1 (free: counted); robot_1 releases (not a serve); robot_2 has a
    # task (not a free robot's decision); robot_3 serves slot 0 but the env refuses it
    actions = {"robot_0": serve(1), "robot_1": 4, "robot_2": serve(0), "robot_3": serve(0)}
    c.before_step(env, actions)
    c.after_step({a: {"invalid_action": int(a == "robot_3")} for a in actions})
    c.before_step(env, {"robot_0": serve(1), "robot_1": serve(2), "robot_3": KEEP})
    c.after_step({})
    m = c.metrics(env)
    assert m["serve_decisions"] == 3
    assert (m["serve_share_0"], m["serve_share_1"], m["serve_share_2"]) == (0.0, 2 / 3, 1 / 3)
    assert m["max_coalition"] == 0  # no object was ever served


def test_counter_without_decisions_gives_nan_shares():
    m = DecisionCounter(2).metrics(_fake_env([None]))
    assert m["serve_decisions"] == 0
    assert math.isnan(m["serve_share_0"]) and math.isnan(m["serve_share_1"])


def test_scripted_policy_serving_only_slot_zero():
    m = run_episode("deadline", OnlySlotZero(), seed=0, overrides=SHORT, diagnosis=True)
    assert m["serve_decisions"] > 0
    assert (m["serve_share_0"], m["serve_share_1"], m["serve_share_2"]) == (1.0, 0.0, 0.0)
    assert m["max_coalition"] >= 1
    assert set(COUNTS) <= set(m)


def test_counting_leaves_the_env_metrics_alone():
    import baselines

    plain = run_episode("deadline", baselines.make("greedy_nearest"), seed=3, overrides=SHORT)
    counted = run_episode(
        "deadline", baselines.make("greedy_nearest"), seed=3, overrides=SHORT, diagnosis=True
    )
    assert {k: counted[k] for k in plain} == pytest.approx(plain, nan_ok=True, rel=0, abs=0)
    assert set(counted) - set(plain) == set(COUNTS)
    # the largest coalition is at least the largest of the finished objects
    if plain["tasks_finished"]:
        assert counted["max_coalition"] >= plain["mean_coalition"]


def test_table_flags_the_starved_slots():
    import pandas as pd

    df = pd.DataFrame(
        {
            "experiment": "x",
            "policy": ["one_slot", "one_slot", "even"],
            "seed": [0, 1, 0],
            "tasks_finished": [3.0, 5.0, 6.0],
            "serve_decisions": [10.0, 20.0, 9.0],
            "serve_share_0": [1.0, 1.0, 1 / 3],
            "serve_share_1": [0.0, 0.0, 1 / 3],
            "serve_share_2": [0.0, 0.0, 1 / 3],
            "mean_coalition": [7.0, 6.0, 3.0],
            "max_coalition": [9.0, 10.0, 4.0],
        }
    )
    rows = {line.split(" | ")[0].strip("| "): line for line in diagnosis_table(df).splitlines()}
    assert rows["one_slot"] == (
        "| one_slot | 2 | 15.0 | 1.000 | **0.000** ⚠ | **0.000** ⚠ | 6.5 | 10 | 4.0 |"
    )
    assert rows["even"] == "| even | 1 | 9.0 | 0.333 | 0.333 | 0.333 | 3.0 | 4 | 6.0 |"
    assert "share 2" in rows["policy"] and "on time" not in rows["policy"]  # no such column


# --------------------------------------------------------------------------- mrta compare

EXP = {
    "name": "diag",
    "scenario": "deadline",
    "set": SHORT,
    "policies": [{"name": "greedy_nearest"}],
    "seeds": [0, 1],
}


@pytest.fixture(scope="module")
def diag_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("diag") / "run"
    compare(EXP, out, workers=1, progress=False, records=True)
    return out


def test_columns_reach_results_and_summary(diag_run):
    header = header_of(diag_run / RESULTS_FILE)
    assert header[-len(COUNTS) :] == COUNTS
    df = load_results(diag_run)
    shares = df[["serve_share_0", "serve_share_1", "serve_share_2"]].sum(axis=1)
    assert shares.to_numpy() == pytest.approx([1.0, 1.0])
    summary = (diag_run / SUMMARY_FILE).read_text()
    section = summary.split("## Diagnosis", 1)[1]
    assert "| policy | n | serve decisions | share 0 | share 1 | share 2 |" in section
    assert "| greedy_nearest | 2 |" in section
    # tasks.csv keeps its columns: the key columns, then the task's own
    assert header_of(diag_run / TASKS_FILE)[-len(TASK_COLUMNS) :] == TASK_COLUMNS
    assert not set(COUNTS) & set(header_of(diag_run / TASKS_FILE))


def test_resume_over_results_without_the_columns(diag_run, tmp_path):
    out = tmp_path / "old"
    shutil.copytree(diag_run, out)
    results = out / RESULTS_FILE
    rows = list(csv.reader(io.StringIO(results.read_text())))
    keep = [i for i, c in enumerate(rows[0]) if c not in COUNTS]
    old = "".join(",".join(r[i] for i in keep) + "\n" for r in rows)  # an older layout
    results.write_text(old)
    grown = {**EXP, "seeds": [0, 1, 2]}
    with pytest.warns(UserWarning, match="predates the decision-count columns"):
        df = compare(grown, out, workers=1, progress=False, resume=True, records=True)
    text = results.read_text()
    assert text.startswith(old)  # the old rows untouched, in their layout
    assert header_of(results) == [rows[0][i] for i in keep]
    assert len(df) == 3 and not set(COUNTS) & set(df.columns)
    assert list(load_results(out)["seed"]) == [0, 1, 2]
    summary = (out / SUMMARY_FILE).read_text()
    assert "No serve shares" in summary.split("## Diagnosis", 1)[1]
    assert "| greedy_nearest | 3 |" in summary.split("## Diagnosis", 1)[1]


# --------------------------------------------------------------------------- mrta train's eval


def test_train_evaluation_report_has_the_table(tmp_path):
    from learning.train import MODEL_FILE, evaluation_experiment

    run = tmp_path / "trained"
    run.mkdir()
    shutil.copy(REPO / "learning" / "models" / "general_task.zip", run / MODEL_FILE)
    exp = evaluation_experiment(run, [4000000], policies=["greedy_nearest"])
    compare(exp, run / "eval", workers=1, progress=False, overrides={"world.ticks": 800})
    section = (run / "eval" / SUMMARY_FILE).read_text().split("## Diagnosis", 1)[1]
    learned = next(line for line in section.splitlines() if line.startswith("| learned"))
    assert learned.count("|") == 13  # 12 cells: policy, n, decisions, 3 shares, 6 metrics
    assert "| greedy_nearest | 1 |" in section


def test_env_metrics_keep_their_names():
    env = mrta_env.parallel_env("deadline", **SHORT)
    env.reset(seed=0)
    assert not set(COUNTS) & set(env.unwrapped.metrics())  # counted beside the env
