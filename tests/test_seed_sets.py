"""The named seed sets: disjoint ranges holding the seeds the project already uses for each
purpose, a seed argument that names a set, and the commands' defaults drawn from them."""

import inspect
import itertools
from pathlib import Path

import pytest
import yaml

from mrta.experiment import load_experiment
from mrta_env.seed_sets import (
    SEED_SETS,
    SeedSetError,
    check_disjoint,
    parse_seeds,
    seeds_of,
    set_of,
)

ROOT = Path(__file__).resolve().parents[1]


def test_no_two_sets_overlap():
    check_disjoint()
    for a, b in itertools.combinations(SEED_SETS.values(), 2):
        assert a.stop <= b.start or b.stop <= a.start, (a.name, b.name)
    with pytest.raises(AssertionError, match="overlap"):
        check_disjoint([SEED_SETS["tuning"], SEED_SETS["selection"].__class__("x", 2_500_000,
                        2_600_000, 1, "")])  # fmt: skip


def test_every_seed_belongs_to_at_most_one_set():
    for s in SEED_SETS.values():
        assert set_of(s.start) == s.name and set_of(s.stop - 1) == s.name
        assert len(s.seeds()) == s.standard
    assert set_of(6_000_000) is None and set_of(10_000_000) is None


@pytest.mark.parametrize(
    "path, name",
    [
        ("configs/experiments/traps.yaml", "audit"),
        ("configs/experiments/paired.yaml", "audit"),
        ("learning/models/evaluation.yaml", "evaluation"),
        ("learning/models/diagnosis.yaml", "selection"),
        ("configs/experiments/deadline_auction.yaml", "training"),
    ],
)
def test_the_shipped_files_seeds_are_in_their_named_set(path, name):
    seeds = yaml.safe_load((ROOT / path).read_text())["seeds"]
    seeds = parse_seeds(seeds) if isinstance(seeds, str) else seeds
    assert {set_of(s) for s in seeds} == {name}


def test_the_seeds_already_named_in_the_project_are_in_their_sets():
    assert {set_of(s) for s in range(3_000_003, 3_000_023)} == {"world"}  # escape streams
    assert {set_of(s) for s in range(9_100_000, 9_100_010)} == {"tests"}  # fresh noise streams
    assert {set_of(s) for s in range(1_000_100, 1_000_108)} == {"legacy"}  # shipped curves


def test_a_seed_argument_names_a_set_or_gives_seeds():
    assert parse_seeds("selection") == seeds_of("selection") == list(range(4_000_000, 4_000_008))
    assert parse_seeds("evaluation:0-15") == list(range(5_000_000, 5_000_016))
    assert parse_seeds("tuning:0,3,5-6") == [2_000_000, 2_000_003, 2_000_005, 2_000_006]
    assert parse_seeds("4000000-4000002") == [4_000_000, 4_000_001, 4_000_002]
    assert parse_seeds(" 0,7 ") == [0, 7]


@pytest.mark.parametrize(
    "text, why",
    [
        ("nope", r"'nope' is not a seed set; expected .*training, legacy, tuning"),
        ("selection:1000000", r"out of range \(0 \.\. 999999\)"),
        ("selection:", r"empty list"),
        ("selection:a-b", r"'a-b' is not an integer or a range"),
        ("5-3", r"out of range"),
        ("0-20000", r"too many seeds"),
        ("", r"empty list"),
    ],
)
def test_a_bad_seed_argument_is_one_error_naming_the_option(text, why):
    with pytest.raises(SeedSetError, match=rf"^--seeds {text!r}: .*{why}"):
        parse_seeds(text, "--seeds")


def test_an_experiment_may_name_its_seeds_by_set():
    exp = load_experiment(
        {"name": "x", "scenario": "deadline", "policies": [{"name": "random"}],
         "seeds": "evaluation:0-3"}
    )  # fmt: skip
    assert exp.seeds == [5_000_000, 5_000_001, 5_000_002, 5_000_003]
    from mrta_env.config import ConfigError

    with pytest.raises(ConfigError, match=r"seeds = 'evaluaton:0-3'.*not a seed set"):
        load_experiment(
            {"name": "x", "scenario": "deadline", "policies": [{"name": "random"}],
             "seeds": "evaluaton:0-3"}
        )  # fmt: skip


def _default(command, name):
    return inspect.signature(command).parameters[name].default


def test_the_commands_defaults_come_from_their_sets():
    import learning.tune
    from mrta.commands.learning import tune_cmd
    from mrta.commands.train import curve

    assert {set_of(s) for s in parse_seeds(_default(tune_cmd, "train_seeds"))} == {"tuning"}
    assert {set_of(s) for s in parse_seeds(_default(tune_cmd, "heldout_seeds"))} == {"selection"}
    assert {set_of(s) for s in parse_seeds(_default(curve, "seeds"))} == {"selection"}
    sig = inspect.signature(learning.tune.tune).parameters
    assert {set_of(s) for s in sig["train_seeds"].default} == {"tuning"}
    assert {set_of(s) for s in sig["heldout_seeds"].default} == {"selection"}


def test_train_evaluates_on_the_selection_seeds(monkeypatch, tmp_path):
    """`mrta train`'s evaluation plays the first --eval-seeds seeds of the selection set."""
    from typer.testing import CliRunner

    import learning.train
    import mrta.compare
    from mrta.cli import app

    seen = {}

    class Result:
        config, model_path, num_timesteps, env_steps_per_s = {}, tmp_path / "m.zip", 0, 0.0

    monkeypatch.setattr(learning.train, "train", lambda *a, **k: Result())
    monkeypatch.setattr(
        learning.train, "evaluation_experiment", lambda out, seeds: seen.setdefault("s", seeds)
    )

    def fake_compare(exp, out, **kw):
        out.mkdir(parents=True, exist_ok=True)
        (out / mrta.compare.SUMMARY_FILE).write_text("")

    monkeypatch.setattr(mrta.compare, "compare", fake_compare)
    res = CliRunner().invoke(
        app, ["train", "deadline", "--out", str(tmp_path / "r"), "--eval-seeds", "3"]
    )
    assert res.exit_code == 0, res.output
    assert seen["s"] == [4_000_000, 4_000_001, 4_000_002]
