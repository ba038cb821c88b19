"""The decision-cost bench item (``mrta bench`` item 7) and the array forms the policies use
for it: each must give the numbers the pair-by-pair definitions give, bit for bit."""

from __future__ import annotations

import mrta_env
from baselines.guerrero_oliver import GuerreroOliver, work_capacity_table
from mrta.bench import ITEMS, decisions


def test_the_work_capacity_table_is_eq2_pair_by_pair() -> None:
    env = mrta_env.parallel_env(
        "deadline",
        **{"robots": [{"count": 3, "radius": 8.0}, {"count": 2, "radius": 5.0, "load_capacity": 3}],
           "tasks.count": 4, "tasks.weight": [5, 20]},
    )  # fmt: skip
    env.reset(seed=3)
    snap = env.unwrapped.snapshot()
    pol = GuerreroOliver()
    table = work_capacity_table(snap.robots, snap.tasks, snap)
    for r in snap.robots:
        for t in snap.tasks:
            assert table[r.index, t.slot] == pol.work_capacity(r, t, snap)
    assert len({float(x) for x in table.ravel()}) > 1


def test_the_decision_item_reports_growth_and_judges_nothing_when_quick() -> None:
    assert decisions in ITEMS and decisions.KEY == "decisions"
    out = decisions.bench_decisions(quick=True, progress=False, policies=("guerrero_oliver", "cts"))
    assert out["meets_target"] is None and "quick" in out["note"]
    assert {(r["policy"], r["robots"], r["tasks"]) for r in out["rows"]} == {
        (p, n, k) for p in ("guerrero_oliver", "cts") for n in (20, 50) for k in (3, 10)
    }
    for r in out["rows"]:
        assert r["calls"] >= 5 and 0 < r["median_s"] <= r["p95_s"] <= r["max_s"]
    assert len(out["growth"]) == 4
    rows = decisions.report_rows(out, quick=True)
    assert len(rows) == 4 and all("growth" in row for row in rows)


def test_the_scale_scenario_builds_at_5000_robots() -> None:
    for preset in ("deadline", "dynamic_assignment"):
        cfg = mrta_env.load_scenario(preset, decisions.scenario(preset, 5000, 300))
        assert sum(g.count for g in cfg.robots) == 5000 and cfg.tasks.count == 300


def test_the_cbaa_bound_uses_the_graphs_diameter() -> None:
    """round_bound's diameter (complete components from their degrees, the others by
    breadth-first search) is the all-pairs shortest paths' largest finite hop count."""
    import numpy as np
    from scipy.sparse.csgraph import shortest_path

    from baselines.cbba import round_bound

    rng = np.random.default_rng(0)
    for _ in range(200):
        n = int(rng.integers(1, 25))
        adj = rng.random((n, n)) < rng.random()
        adj = adj | adj.T
        hops = shortest_path(adj & ~np.eye(n, dtype=bool), directed=False, unweighted=True)
        diameter = int(hops[np.isfinite(hops)].max())
        assert round_bound(adj, 7) == min(n, 7) * max(diameter, 1)


def test_the_completion_walk_as_arrays_is_the_walk_step_by_step(monkeypatch) -> None:
    """CFSTP completion times from the array walk (long coalitions) equal the step-by-step
    walk, bit for bit: ties in arrival, agents that never arrive, zero workloads."""
    import numpy as np

    from baselines.cfstp import problem
    from baselines.guerrero_oliver import GuerreroOliver

    env = mrta_env.parallel_env("deadline", **{"robots.0.count": 150, "tasks.count": 4})
    env.reset(seed=1)
    value = problem.SnapshotValue(env.unwrapped.snapshot(), GuerreroOliver())
    rng = np.random.default_rng(0)
    checked = 0
    for _ in range(300):
        m = int(rng.integers(1, 150))
        members = rng.permutation(150)[:m].tolist()
        arrivals = np.sort(rng.integers(0, 60, size=m).astype(float))
        if rng.random() < 0.3:
            arrivals[int(rng.integers(0, m)) :] = np.inf
        slot, work = int(rng.integers(0, 4)), float(rng.choice([0.0, 1.0, 7.0, 40.0, 400.0]))
        monkeypatch.setattr(problem, "VECTOR_MIN", 10**9)
        walk = problem._finish(members, arrivals.tolist(), slot, work, value)
        monkeypatch.setattr(problem, "VECTOR_MIN", 0)
        arrays = problem._finish(members, arrivals.tolist(), slot, work, value)
        assert arrays == walk or (np.isinf(arrays) and np.isinf(walk))
        checked += np.isfinite(walk)
        # completion_time sorts first (ties by agent) and takes the array walk directly
        shuffled = rng.permutation(m)
        ms, arr = [members[j] for j in shuffled], arrivals[shuffled].tolist()
        monkeypatch.setattr(problem, "VECTOR_MIN", 10**9)
        walk = problem.completion_time(ms, arr, slot, work, value)
        monkeypatch.setattr(problem, "VECTOR_MIN", 0)
        arrays = problem.completion_time(ms, arr, slot, work, value)
        assert arrays == walk or (np.isinf(arrays) and np.isinf(walk))
    assert checked > 100
