"""The benchmark helpers (``mrta.bench``) on tiny sizes: structure and sane figures only.

Speed itself is measured by ``mrta bench`` (docs/benchmarks.md), never asserted here."""

from __future__ import annotations

import math

import pytest

from mrta import bench


def _positive_finite(x: object) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and x > 0


def test_bench_helpers_on_tiny_sizes():
    world = bench._measure_world(10, ticks=300, warmup=20, rounds=3)
    for key in ("world_ticks_per_s", "floor_ticks_per_s", "ratio", "world_s", "physics_s"):
        assert _positive_finite(world[key]), (key, world[key])
    assert world["ticks"] == 300 and world["rounds"] == 3
    assert world["ratio"] == pytest.approx(world["physics_s"] / world["world_s"])
    assert world["target"] == bench.WORLD_TARGETS[10] and isinstance(world["meets_target"], bool)
    assert world["meets_target"] == (world["ratio"] >= world["target"])

    api = bench._measure_api(steps=60, rounds=2, warmup=5)
    assert _positive_finite(api["ours_steps_per_s"]) and api["steps"] == 60
    if api["ratio"] is not None:  # mpe2 installed
        assert _positive_finite(api["mpe_steps_per_s"]) and _positive_finite(api["ratio"])
        assert isinstance(api["meets_target"], bool)

    ep = bench._run_episode(900, "polynomial", 0, 300)
    assert ep["ticks"] == 300 and ep["steps"] > 0 and _positive_finite(ep["seconds"])

    machine = bench.machine_info()
    assert machine["cpu_count"] and machine["python"] and machine["numpy"]

    results = {
        "quick": True,
        "machine": machine,
        "world": {"runs": [world], "target": {"10": 0.5}, "meets_target": world["meets_target"]},
        "api": api,
        "workload": {
            "episodes": 1,
            "ticks_per_episode": 300,
            "workers": 1,
            "wall_s": ep["seconds"],
            "target": bench.WORKLOAD_TARGET_S,
            "full_workload": False,
            "meets_target": None,
        },
        "meets_all_targets": False,
    }
    report = bench.format_report(results)
    assert report.count("\n|") >= 4 and "physics floor" in report and "MPE2" in report


def test_workload_grid_is_paper_1_section_6():
    episodes, ticks = bench._workload_grid(quick=False)
    assert ticks == 35000 and len(episodes) == 24 and len(set(episodes)) == 24
    assert {d for d, _, _ in episodes} == {900, 1200, 1500}
    quick, qticks = bench._workload_grid(quick=True)
    assert qticks == 5000 and len(quick) == 4


def test_a_skipped_target_is_never_met():
    met = {"meets_target": True}
    missing = {"meets_target": None, "note": "mpe2 is not installed"}
    names = ["world", "api"]
    assert bench.overall(names, {"world": met, "api": met}) == (True, {})
    verdict, skipped = bench.overall(names, {"world": met, "api": missing})
    assert verdict is None and skipped == {"api": "mpe2 is not installed"}
    assert bench.overall(names, {"world": {"meets_target": False}, "api": missing})[0] is False
    report = bench.format_report(
        {"meets_all_targets": verdict, "skipped": skipped, "api": None, "world": None}
    )
    assert "All targets met: yes" not in report
    assert "Skipped targets (not counted as met): PettingZoo API vs MPE2" in report
    assert "mpe2 is not installed" in report


def test_mpe2_reference_is_found_under_either_name():
    mpe2 = pytest.importorskip("mpe2")
    module = bench._simple_spread()
    assert module.__name__ in bench.MPE_MODULES
    assert hasattr(mpe2, module.__name__.split(".")[-1])
    api = bench._measure_api(steps=20, rounds=1, warmup=2)
    assert api["mpe_module"] == module.__name__.split(".")[-1]
    assert isinstance(api["meets_target"], bool)


def test_training_item_reports_both_modes_against_the_raw_env():
    pytest.importorskip("sb3_contrib")
    tr = bench.bench_training(quick=True, progress=False)
    assert [r["mode"] for r in tr["runs"]] == ["task", "bid"]
    for r in tr["runs"]:
        assert _positive_finite(r["raw_env_steps_per_s"]) and _positive_finite(
            r["ppo_env_steps_per_s"]
        )
        assert r["ratio"] == pytest.approx(
            r["ppo_env_steps_per_s"] / r["raw_env_steps_per_s"], rel=0.01
        )
        assert r["timesteps"] == bench.TRAINING_TIMESTEPS_QUICK
    # a quick run is never judged against the target
    assert tr["meets_target"] is None and "quick run" in tr["note"]
    report = bench.format_report({"quick": True, "training": tr})
    assert report.count("PPO training env steps/s") == 2


def test_the_spawn_item_counts_draws_per_object_within_the_samplers_bound():
    from mrta.bench import spawn
    from mrta_env.placement import STATIC_ATTEMPTS

    r = spawn.run(quick=True)
    assert [row["K"] for row in r["rows"]] == [3, 100]
    for row in r["rows"]:
        assert 1.0 <= row["initial_per_object"] <= STATIC_ATTEMPTS * STATIC_ATTEMPTS
        assert row["respawns"] > 0 and 1.0 <= row["respawn_per_object"] <= STATIC_ATTEMPTS
    assert r["meets_target"] is True
    assert all("K = " in line for line in spawn.report_rows(r, True))


def test_world_item_at_constant_density_splits_each_tick_and_reports_the_growth():
    from mrta.bench import world as item

    assert item.scale_overrides(1000)["world.arena"] == pytest.approx([6000, 4000])
    assert item.scale_overrides(1000)["tasks.count"] == 300
    result = item.bench_world(quick=True, progress=False, robots=(10,), scale_robots=(10, 20))
    series = result["scale"]["runs"]
    assert [r["n_robots"] for r in series] == [10, 20]
    for r in series:
        parts = r["us_per_tick"]
        assert set(parts) == {"physics", "kernel", "events", "driver", "rebuild", "other"}
        assert parts["physics"] > 0 and parts["kernel"] > 0 and parts["other"] >= 0
        total = r["world_s"] * 1e6 / r["ticks"]
        assert sum(parts.values()) == pytest.approx(total)
        assert r["us_per_robot_tick"] == pytest.approx(total / r["n_robots"])
    growth = series[1]["us_per_robot_tick"] / series[0]["us_per_robot_tick"]
    assert result["scale"]["growth"] == pytest.approx(growth)
    assert result["scale"]["meets_goal"] is None  # a quick run does not judge the goal
    rows = item.report_rows(result, quick=True)
    assert any("constant density, 20 robots" in row for row in rows)
    assert any("growth" in row for row in rows)
    assert "| 20 |" in "\n".join(item.report_notes(result))
