"""The ``mrta`` command line: metrics as JSON, determinism, GIF rendering, listings, and bad input
ending with exit code 2 and a short message, never a traceback (README, "Command line")."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest
from typer.testing import CliRunner

import baselines
from mrta.app import parse_sets
from mrta.cli import app
from mrta_env.config import preset_names

#: keeps every episode tiny
SHORT = ["--set", "world.ticks=1500"]

#: metric names every episode reports (mrta_env.records.episode_metrics)
REPORTED_METRICS = [
    "tasks_finished",
    "deadline_met_rate",
    "weight_delivered",
    "mean_time_to_finish",
    "distance_total",
    "distance_mean",
    "distance_min",
    "distance_max",
    "iterations",
    *[f"deadline_met_rate_p{p}" for p in range(1, 6)],
    *[f"mean_time_to_finish_p{p}" for p in range(1, 6)],
]


@pytest.fixture
def runner() -> CliRunner:
    return CliRunner()


def invoke(runner: CliRunner, *args: str):
    return runner.invoke(app, list(args), catch_exceptions=False)


def strict_json(text: str) -> dict:
    """Parse JSON, refusing the non-standard NaN / Infinity literals."""

    def bad(name):
        raise AssertionError(f"non-standard JSON constant {name}")

    return json.loads(text, parse_constant=bad)


def run_json(runner: CliRunner, *args: str) -> dict:
    result = invoke(runner, "run", *args, "--json")
    assert result.exit_code == 0, result.output
    return strict_json(result.stdout)


def assert_usage_error(result, *words: str) -> str:
    """Exit code 2, a short message naming the problem, no traceback."""
    assert result.exit_code == 2, result.output
    text = result.stderr
    assert "Traceback" not in result.output
    assert text.lstrip().startswith("error:"), text
    for word in words:
        assert word in text, f"{word!r} not in {text!r}"
    assert len([ln for ln in text.splitlines() if ln.strip()]) <= 4, text
    assert result.stdout == ""
    return text


# --------------------------------------------------------------------------- run --json


def test_run_json_has_the_reported_metrics(runner):
    metrics = run_json(runner, "deadline", *SHORT)
    for name in REPORTED_METRICS:
        assert name in metrics, name
    for name, value in metrics.items():
        assert value is None or isinstance(value, (int, float)), (name, value)
    assert metrics["iterations"] <= 1500
    assert metrics["distance_min"] <= metrics["distance_mean"] <= metrics["distance_max"]
    assert metrics["distance_total"] >= metrics["distance_max"] > 0
    assert metrics["deadline_met_rate"] is None or 0 <= metrics["deadline_met_rate"] <= 1
    # deadline: every object has priority 1, so the other priorities have no figures
    assert metrics["deadline_met_rate_p2"] is None and metrics["mean_time_to_finish_p5"] is None


def test_same_seed_same_json_other_seed_other_json(runner):
    first = run_json(runner, "deadline", *SHORT, "--seed", "7")
    again = run_json(runner, "deadline", *SHORT, "--seed", "7")
    other = run_json(runner, "deadline", *SHORT, "--seed", "8")
    assert first == again
    assert first != other


def test_overrides_reach_the_episode(runner):
    short = run_json(
        runner, "interference", "--set", "world.ticks=300", "--set", "robots.0.count=2"
    )
    assert short["iterations"] <= 300
    # distance is summed over the robots actually built: 2 of them
    assert short["distance_total"] == pytest.approx(2 * short["distance_mean"])


def test_policy_with_parameters_and_max_cycles(runner):
    metrics = run_json(runner, "deadline", *SHORT, "--policy", "random:seed=3", "--max-cycles", "2")
    assert metrics["iterations"] < 1500  # stopped by max-cycles, not by the tick budget


def test_run_prints_a_table_without_json(runner):
    result = invoke(runner, "run", "deadline", "--set", "world.ticks=300", "--no-progress")
    assert result.exit_code == 0, result.output
    for name in ("tasks_finished", "distance_total", "iterations"):
        assert name in result.stdout


def test_run_a_scenario_file(runner, tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text("name: tiny\nworld: {ticks: 300}\nrobots: [{count: 2}]\ntasks: {count: 1}\n")
    metrics = run_json(runner, str(path))
    assert metrics["distance_total"] == pytest.approx(2 * metrics["distance_mean"])


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["deadline", "--set", "tasks.deadline"], ["--set", "tasks.deadline", "KEY=VALUE"]),
        (["deadline", "--set", "=5"], ["--set", "KEY=VALUE"]),
        (["deadline", "--set", "tasks.weight=[1,"], ["--set", "YAML"]),
        (["deadline", "--set", "tasks.bogus=1"], ["tasks.bogus", "unknown key", "weight"]),
        (["deadline", "--set", "world.ticks=-3"], ["world.ticks", "-3", "greater than 0"]),
        (["deadline", "--set", "world.ticks.max=3"], ["world.ticks.max", "not a mapping"]),
        (["deadline", "--set", "robots.4.count=3"], ["robots.4.count", "0..0"]),
        (
            ["deadline", "--set", "tasks.spawn={mode: spiral}"],
            ["tasks.spawn.mode", "spiral", "ring"],
        ),
        # square brackets in a message are text, not console markup
        (
            ["deadline", "--set", "tasks.weight=[50, 10]"],
            ["tasks.weight", "[50, 10]", "[low, high]"],
        ),
        (["no_such_preset"], ["no_such_preset", "deadline", "interference"]),
        (["missing/file.yaml"], ["missing/file.yaml", "cannot read"]),
        (["deadline", "--policy", "no_such_policy"], ["no_such_policy", "greedy_nearest"]),
        (["deadline", "--policy", "random:speed=3"], ["random", "speed", "seed"]),
        (["deadline", "--policy", "random:seed"], ["random:seed"]),
        (["deadline", "--render", "out.png"], ["--render", "out.png", ".gif"]),
    ],
)
def test_bad_input_exits_2_with_a_short_message(runner, tmp_path, monkeypatch, args, words):
    monkeypatch.chdir(tmp_path)
    result = invoke(runner, "run", *SHORT, *args, "--no-progress")
    assert_usage_error(result, *words)
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_bad_yaml_file_gives_the_line(runner, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("name: x\nworld:\n\tticks: 5\n")
    assert_usage_error(invoke(runner, "run", str(path)), str(path), "line 3")


def test_several_scenario_errors_are_all_shown(runner):
    result = invoke(
        runner, "run", "deadline", "--set", "tasks.count=0", "--set", "env.step_mode=turns",
        "--set", "world.depot.position=[0, 0]",
    )  # fmt: skip
    assert_usage_error(result, "tasks.count", "env.step_mode", "world.depot.position")


@pytest.mark.parametrize(
    "args",
    [
        ["deadline", "--set", "tasks.weight=[50,10]"],
        ["deadline", "--render", "out.jpeg"],
        ["deadline", "--set", "no_equals_sign"],
        ["deadline", "--render", "."],
    ],
)
def test_bad_input_is_refused_before_anything_runs(runner, monkeypatch, tmp_path, args):
    monkeypatch.chdir(tmp_path)
    import mrta_env

    def must_not_run(*a, **k):
        raise AssertionError("the episode started")

    monkeypatch.setattr(mrta_env.MRTAParallelEnv, "reset", must_not_run)
    result = invoke(runner, "run", *args)
    assert_usage_error(result)


def test_typer_usage_errors_exit_2(runner):
    result = runner.invoke(app, ["run", "deadline", "--seed", "abc"])
    assert result.exit_code == 2 and "Traceback" not in result.output
    result = runner.invoke(app, ["run", "deadline", "--max-cycles", "0"])
    assert result.exit_code == 2 and "Traceback" not in result.output
    result = runner.invoke(app, ["run"])
    assert result.exit_code == 2 and "scenario" in result.output.lower()


# --------------------------------------------------------------------------- --render


def gif_frames(path: Path) -> np.ndarray:
    frames = iio.imread(path, index=None, extension=".gif")
    assert frames.ndim == 4 and frames.shape[-1] in (3, 4), frames.shape
    return frames


def test_render_writes_an_animated_gif(runner, tmp_path):
    out = tmp_path / "sub" / "out.gif"  # the folder is made
    result = invoke(
        runner, "run", "deadline", "--set", "world.ticks=600", "--render", str(out), "--json"
    )
    assert result.exit_code == 0, result.output
    strict_json(result.stdout)  # --json output is not spoilt by the rendering
    frames = gif_frames(out)
    assert len(frames) >= 5
    assert not all(np.array_equal(frames[0], f) for f in frames[1:])  # it moves
    meta = iio.immeta(out, index=0, extension=".gif")
    assert meta.get("loop") == 0 and meta.get("duration", 0) > 0
    # written atomically: no temporary file left behind, and the usual file mode
    assert [p.name for p in out.parent.iterdir()] == ["out.gif"]
    (tmp_path / "ref").touch()
    assert out.stat().st_mode & 0o777 == (tmp_path / "ref").stat().st_mode & 0o777


def test_render_replaces_an_existing_file(runner, tmp_path):
    out = tmp_path / "OUT.GIF"  # the suffix check ignores case
    out.write_bytes(b"old")
    result = invoke(
        runner, "run", "deadline", "--set", "world.ticks=300", "--render", str(out), "--no-progress"
    )
    assert result.exit_code == 0, result.output
    assert len(gif_frames(out)) >= 2
    assert f"wrote {out}" in result.stdout.replace("\n", "")


def test_failed_render_leaves_nothing_behind(runner, tmp_path, monkeypatch):
    out = tmp_path / "out.gif"

    def disk_full(path, *args, **kwargs):
        Path(path).write_bytes(b"GIF89a partial")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(iio, "imwrite", disk_full)
    result = invoke(
        runner, "run", "deadline", "--set", "world.ticks=300", "--render", str(out), "--no-progress"
    )
    assert_usage_error(result, "out.gif", "No space left")
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- listings


def test_presets_lists_every_preset(runner):
    result = invoke(runner, "presets")
    assert result.exit_code == 0, result.output
    for name in preset_names():
        assert name in result.stdout


def test_policies_lists_every_policy_and_its_parameters(runner):
    result = invoke(runner, "policies")
    assert result.exit_code == 0, result.output
    registered = baselines.available()
    assert {"random", "greedy_nearest"} <= set(registered)
    for name, params in registered.items():
        assert name in result.stdout
        for param in params:
            assert param in result.stdout


def test_help_lists_the_commands(runner):
    result = invoke(runner, "--help")
    assert result.exit_code == 0
    for command in ("run", "presets", "policies", "bench"):
        assert command in result.stdout


def test_parse_sets_reads_yaml_values():
    got = parse_sets(["a.b=3", "c=[1, 2]", "d={mode: ring, distance: 5}", "e=null", "f = x=y"])
    assert got == {
        "a.b": 3,
        "c": [1, 2],
        "d": {"mode": "ring", "distance": 5},
        "e": None,
        "f": "x=y",
    }


# --------------------------------------------------------------------------- the real script


def mrta_command() -> list[str]:
    here = Path(sys.executable).parent / "mrta"
    if here.exists():
        return [str(here)]
    found = shutil.which("mrta")
    return [found] if found else [sys.executable, "-m", "mrta.cli"]


def mrta(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "SDL_VIDEODRIVER": "dummy", "COLUMNS": "80"}
    return subprocess.run(
        [*mrta_command(), *args], capture_output=True, text=True, cwd=cwd, env=env, timeout=300
    )


def test_script_run_json_end_to_end(tmp_path):
    proc = mrta("run", "deadline", *SHORT, "--seed", "3", "--json", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    metrics = strict_json(proc.stdout)
    assert set(REPORTED_METRICS) <= set(metrics)
    # the same episode in this process gives the same figures
    assert metrics == run_json(CliRunner(), "deadline", *SHORT, "--seed", "3")


def test_script_bad_input_end_to_end(tmp_path):
    proc = mrta(
        "run",
        "deadline",
        "--set",
        "tasks.weight=[50, 10]",
        "--set",
        "robots=[{count: 0}]",
        cwd=tmp_path,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr + proc.stdout
    assert "tasks.weight = [50, 10]" in proc.stderr and "[low, high]" in proc.stderr
    assert "robots.0.count = 0" in proc.stderr
    # one line per error, not wrapped at the terminal width
    assert len(proc.stderr.strip().splitlines()) == 3
    proc = mrta("run", "nowhere", "--policy", "nope", cwd=tmp_path)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert list(tmp_path.iterdir()) == []
