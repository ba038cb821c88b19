"""``mrta tune-grid`` and per-cell policy entries: a campaign of 2 cells x 2 policies x 2 trials
on a tiny scenario writes one tuned folder per cell and an index; run again it plays nothing;
an experiment naming those folders plays, at each grid point, that cell's tuned parameters, its
rows say so, its summary shows one policy per cell, and a grid point without a tuned cell is one
error before anything runs."""

import math

import pytest
import yaml
from typer.testing import CliRunner

import baselines
from baselines.rollout import run_episode
from mrta.cli import app
from mrta.compare import compare
from mrta.grid import PER_CELL_COLUMN, Sweep
from mrta.per_cell import INDEX_FILE, cell_name, read_index
from mrta_env.config import ConfigError

#: a tiny deadline scenario: 4 robots, 2 objects, 1500 ticks (as tests/test_tune.py)
TINY = {"world.ticks": 1500, "robots.0.count": 4, "tasks.count": 2, "tasks.weight": 10}
SETS = [a for k, v in TINY.items() for a in ("--set", f"{k}={v}")]
POLICIES = ["--policy", "guerrero_oliver:bins", "--policy", "threshold_priority"]
ARGS = [*POLICIES, "--grid", "tasks.deadline=600,900", *SETS, "--trials", "2",
        "--train-seeds", "tuning:0", "--heldout-seeds", "selection:0", "--pruner", "none",
        "--bins", "2", "--no-progress"]  # fmt: skip
CELLS = ["tasks.deadline=600", "tasks.deadline=900"]


def tune_grid(out, *extra):
    return CliRunner().invoke(app, ["tune-grid", *ARGS, "--out", str(out), *extra])


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    out = tmp_path_factory.mktemp("campaign")
    res = tune_grid(out)
    assert res.exit_code == 0, res.output
    return out, res.output


def test_a_campaign_writes_a_tuned_folder_per_cell_and_an_index(campaign):
    out, output = campaign
    for folder, policy in (("guerrero_oliver-bins", "guerrero_oliver"),
                           ("threshold_priority-main", "threshold_priority")):  # fmt: skip
        index = read_index(out / folder)
        assert index.policy == policy and index.keys == ["tasks.deadline"]
        assert [c.folder for c in index.cells] == CELLS
        assert [c.values for c in index.cells] == [{"tasks.deadline": 600}, {"tasks.deadline": 900}]
        assert index.set == TINY
        for cell, deadline in zip(CELLS, (600, 900), strict=True):
            tuned = yaml.safe_load((out / folder / cell / "tuned.yaml").read_text())
            assert tuned["overrides"] == {**TINY, "tasks.deadline": deadline}
            assert tuned["trials_finished"] == 2
            assert tuned["train_seeds"] == [2_000_000] and tuned["heldout_seeds"] == [4_000_000]
            assert tuned["objective"] == "maximize on_time"
            assert (out / folder / cell / "study.db").is_file()
        assert f"{out / folder}:" in output
    assert (out / "guerrero_oliver-bins" / CELLS[0] / "model.yaml").is_file()
    # per cell, the folder whose tuned parameters did best on the held-out (selection) seeds
    best = yaml.safe_load((out / "best.yaml").read_text())
    assert best["heldout_seeds"] == [4_000_000] and list(best["cells"]) == CELLS
    for cell in CELLS:
        scores = {
            f: yaml.safe_load((out / f / cell / "tuned.yaml").read_text())["heldout"]["tuned"][
                "objective"
            ]["mean"]
            for f in ("guerrero_oliver-bins", "threshold_priority-main")
        }
        assert best["cells"][cell]["heldout"] == scores
        top = max(scores.values())
        assert best["cells"][cell]["best"] == min(f for f, v in scores.items() if v == top)
        assert f"{cell:<50} {best['cells'][cell]['best']}" in output


def test_a_finished_campaign_is_skipped_and_its_plan_says_so(campaign):
    out, _ = campaign
    before = {p: p.read_bytes() for p in out.rglob("tuned.yaml")}
    plan = tune_grid(out, "--dry-run")
    assert plan.exit_code == 0, plan.output
    assert plan.output.count(" done") == 4 and "episodes: at most 0 " in plan.output
    again = tune_grid(out)
    assert again.exit_code == 0, again.output
    assert {p: p.read_bytes() for p in out.rglob("tuned.yaml")} == before  # nothing re-tuned
    # a grown grid plans only the new cells: 2 policies x (2 trials x 1 seed + 2 x 1 held-out)
    grown = CliRunner().invoke(
        app, ["tune-grid", *[a if a != "tasks.deadline=600,900" else "tasks.deadline=600,900,1200"
                             for a in ARGS], "--out", str(out), "--dry-run"]
    )  # fmt: skip
    assert grown.exit_code == 0, grown.output
    assert grown.output.count(" todo") == 2 and "episodes: at most 8 " in grown.output


def test_an_index_written_under_other_settings_is_refused(campaign):
    out, _ = campaign
    res = CliRunner().invoke(
        app, ["tune-grid", *ARGS, "--set", "tasks.weight=12", "--out", str(out), "--dry-run"]
    )
    assert res.exit_code == 2
    assert "holds cells tuned under other settings" in res.output and "set:" in res.output


@pytest.mark.parametrize(
    "extra, why",
    [
        (["--train-seeds", "evaluation:0"], "are evaluation seeds"),
        (["--heldout-seeds", "tuning:0"], "overlap"),
        (["--policy", "nope"], "--policy 'nope'"),
        (["--grid", "tasks.deadline=[1]"], "--grid cell {'tasks.deadline': [1]}: invalid scenario"),
        (["--grid", "tasks.deadline"], "expected KEY=V1,V2"),
        (["--objective", "nope"], "not a metric"),
    ],
)
def test_bad_arguments_are_refused_before_anything_runs(tmp_path, extra, why):
    args = list(ARGS)
    if extra[0] == "--grid":
        i = args.index("--grid")
        args[i + 1] = extra[1]
        extra = []
    res = CliRunner().invoke(app, ["tune-grid", *args, *extra, "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and why in res.output, res.output
    assert not (tmp_path / "o").exists()


def _experiment(out, deadlines=(600, 900), **entry):
    return {
        "name": "per_cell",
        "scenario": "deadline",
        "set": TINY,
        "grid": {"tasks.deadline": list(deadlines)},
        "policies": [
            {"name": "guerrero_oliver", "per_cell": str(out / "guerrero_oliver-bins")},
            {"name": "threshold_priority", "per_cell": str(out / "threshold_priority-main"),
             **entry},
            {"name": "threshold_priority"},
        ],
        "seeds": "evaluation:0",
    }  # fmt: skip


def test_an_experiment_plays_each_cells_tuned_parameters(campaign, tmp_path):
    out, _ = campaign
    df = compare(_experiment(out), tmp_path / "run", workers=1, progress=False)
    assert len(df) == 2 * 3
    for deadline, cell in zip((600, 900), CELLS, strict=True):
        at = df[df["tasks.deadline"] == deadline]
        go = at[at["policy"] == "guerrero_oliver"].iloc[0]
        assert go["model"] == str(out / "guerrero_oliver-bins" / cell / "model.yaml")
        assert go[PER_CELL_COLUMN] == str(out / "guerrero_oliver-bins")
        tp = at[at["policy"] == "threshold_priority"]
        tuned = yaml.safe_load((out / "threshold_priority-main" / cell / "tuned.yaml").read_text())
        mine = tp[tp[PER_CELL_COLUMN].notna()].iloc[0]
        for k, v in tuned["params"].items():
            assert mine[k] == pytest.approx(v)
        assert tp[tp[PER_CELL_COLUMN].isna()].shape[0] == 1  # the plain entry, no folder
        # the row is the episode of that cell's tuned parameters
        params = {k: go[k] for k in ("interference", "model")}
        direct = run_episode(
            "deadline", baselines.make("guerrero_oliver", **params), 5_000_000,
            overrides={**TINY, "tasks.deadline": deadline},
        )  # fmt: skip
        assert go["tasks_finished"] == direct["tasks_finished"]
        assert go["weight_delivered"] == pytest.approx(direct["weight_delivered"])
    # the two cells' models differ, and the rows say which each came from
    assert df[df["policy"] == "guerrero_oliver"]["model_sha256"].nunique() == 2
    summary = (tmp_path / "run" / "summary.md").read_text()
    for deadline in (600, 900):
        assert f"| {deadline} | guerrero_oliver (tuned per cell) | 1 |" in summary
        assert f"| {deadline} | threshold_priority (tuned per cell) | 1 |" in summary
        assert f"| {deadline} | threshold_priority | 1 |" in summary
    # resuming finds every row by its exact key and plays nothing
    again = compare(_experiment(out), tmp_path / "run", workers=1, progress=False, resume=True)
    assert again.equals(df)


def test_a_grid_point_without_a_tuned_cell_is_one_error_before_anything_runs(campaign, tmp_path):
    out, _ = campaign
    with pytest.raises(ConfigError) as err:
        compare(_experiment(out, (600, 900, 1200)), tmp_path / "run", workers=1, progress=False)
    text = str(err.value)
    assert "policies.0.per_cell" in text and "policies.1.per_cell" in text
    assert "no tuned file for the cell tasks.deadline=1200" in text
    assert "the folder has the cells: tasks.deadline=600, tasks.deadline=900" in text
    assert not (tmp_path / "run").exists()


def test_an_entry_may_not_change_a_tuned_parameter(campaign):
    out, _ = campaign
    with pytest.raises(ConfigError, match=r"policies\.1\.threshold = 3\.5: the per-cell tuned"):
        Sweep(load(_experiment(out, threshold=3.5)))
    # one the tuned files do not set is added to every cell
    sweep = Sweep(load(_experiment(out, preemption=True)))
    assert all(v.params["preemption"] for v in sweep.variants if v.per_cell and v.index == 1)


def test_a_folder_without_an_index_or_of_another_policy_is_refused(campaign, tmp_path):
    out, _ = campaign
    exp = _experiment(out)
    exp["policies"][0]["per_cell"] = str(tmp_path)
    with pytest.raises(ConfigError, match=rf"policies\.0\.per_cell.*{INDEX_FILE}.*missing"):
        Sweep(load(exp))
    exp["policies"][0]["per_cell"] = str(out / "threshold_priority-main")
    with pytest.raises(ConfigError, match=r"policies\.0\.per_cell.*tuned files of guerrero_oliver"):
        Sweep(load(exp))


def test_a_tuned_file_of_another_cell_is_refused(campaign, tmp_path):
    import shutil

    out, _ = campaign
    copy = tmp_path / "tp"
    shutil.copytree(out / "threshold_priority-main", copy)
    shutil.copy(copy / CELLS[1] / "tuned.yaml", copy / CELLS[0] / "tuned.yaml")
    exp = _experiment(out)
    exp["policies"][1]["per_cell"] = str(copy)
    with pytest.raises(ConfigError, match=r"policies\.1\.per_cell.*tuned for another cell"):
        Sweep(load(exp))


def load(data):
    from mrta.experiment import load_experiment

    return load_experiment(data)


def test_cell_names_are_stable_and_plain():
    assert cell_name({"tasks.deadline": 900, "robots.0.count": 10}) == (
        "robots.0.count=10,tasks.deadline=900"
    )
    assert cell_name({"b": None, "a": True, "c": 0.5}) == "a=true,b=null,c=0.5"
    for bad in ([1, 2], "a/b", math.inf * 0):
        with pytest.raises(ValueError, match="cannot name a cell"):
            cell_name({"k": bad})


ONE = ["--policy", "threshold_priority", "--grid", "tasks.deadline=900", *SETS,
       "--train-seeds", "tuning:0", "--heldout-seeds", "selection:0", "--pruner", "none",
       "--no-progress"]  # fmt: skip


def test_an_unfinished_cell_continues_its_study_and_a_busy_folder_is_refused(tmp_path):
    import optuna

    from mrta_env.files import folder_lock

    out = tmp_path / "o"
    first = CliRunner().invoke(app, ["tune-grid", *ONE, "--trials", "1", "--out", str(out)])
    assert first.exit_code == 0, first.output
    cell = out / "threshold_priority-main" / "tasks.deadline=900"
    url = f"sqlite:///{cell / 'study.db'}"
    name = yaml.safe_load((cell / "tuned.yaml").read_text())["study"]
    kept = optuna.load_study(study_name=name, storage=url).trials[0].params
    plan = CliRunner().invoke(app, ["tune-grid", *ONE, "--trials", "2", "--out", str(out),
                                    "--dry-run"])  # fmt: skip
    assert " partial" in plan.output and "episodes: at most 4 " in plan.output
    with folder_lock(out / "threshold_priority-main"):
        busy = CliRunner().invoke(app, ["tune-grid", *ONE, "--trials", "2", "--out", str(out)])
    assert busy.exit_code == 2 and "in use by another run" in busy.output
    more = CliRunner().invoke(app, ["tune-grid", *ONE, "--trials", "2", "--out", str(out)])
    assert more.exit_code == 0, more.output
    trials = optuna.load_study(study_name=name, storage=url).trials
    assert len(trials) == 2 and trials[0].params == kept  # the first trial kept, one added
    assert yaml.safe_load((cell / "tuned.yaml").read_text())["trials_finished"] == 2
