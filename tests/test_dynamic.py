"""Paper 3's dynamic one-on-one allocation (``baselines.dynamic``): lexicographic, FCFS and the
Bertsekas auction, re-allocated every iteration inside comm components, on the
``dynamic_assignment`` preset."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

import baselines
import mrta_env
from baselines.dynamic import ETA_SLACK

METHODS = ("bertsekas", "fcfs", "lexicographic")
SIZES = (10, 20, 30, 40, 50)
SEEDS = (0, 1, 2)  # paper 3 §4: 3 repetitions
DIAGONAL = float(np.hypot(10.0, 10.0))


@dataclass
class Episode:
    metrics: dict
    terminated: bool
    steps: int
    policy: baselines.Policy
    violations: list = field(default_factory=list)  # one-on-one / locality failures
    reassigned: int = 0  # robots whose task changed before they reached it
    cross_duplicates: int = 0  # steps where robots of different components chose one task


def make_env(n: int, comm_range: float | None = None):
    overrides = {"robots.0.count": n, "tasks.count": n}
    if comm_range is not None:
        overrides["world.comm_range"] = comm_range
    return mrta_env.parallel_env("dynamic_assignment", **overrides)


def targets_of(snap, actions: dict, env) -> np.ndarray:
    """The task slot each robot serves after ``actions`` (-1 none)."""
    K = len(snap.tasks)
    out = np.full(len(snap.robots), -1)
    for agent, a in actions.items():
        i = env.unwrapped.agent_index[agent]
        cur = snap.robots[i].assignment
        out[i] = (-1 if cur is None else cur) if a == 0 else (a - 1 if a <= K else -1)
    return out


def run(name: str, n: int, seed: int, comm_range: float | None = None, check=None, **params):
    """One episode; ``check(step, snap, targets, policy)`` is called after every ``act``."""
    env = make_env(n, comm_range)
    policy = baselines.make(name, **params)
    env.reset(seed=seed)
    policy.reset(env)
    ep = Episode({}, False, 0, policy)
    prev = np.full(n, -1)
    while env.agents:
        snap = env.unwrapped.snapshot()
        actions = policy.act(env)
        tg = targets_of(snap, actions, env)
        # a robot still on its way (task unchanged by the world) whose task changed = re-routed
        held = np.array([-1 if r.assignment is None else r.assignment for r in snap.robots])
        ep.reassigned += int(np.sum((prev >= 0) & (held == prev) & (tg != prev)))
        comps = np.asarray(snap.components)
        live = tg >= 0
        for c in np.unique(comps):
            t = tg[(comps == c) & live]
            if t.size != np.unique(t).size:
                ep.violations.append((ep.steps, "two robots of one component on one task"))
        if np.unique(tg[live]).size < live.sum():
            ep.cross_duplicates += 1
        if check is not None:
            check(ep.steps, snap, tg, policy)
        _, _, terms, _, _ = env.step(actions)
        after = env.unwrapped.snapshot()
        prev = np.array([-1 if r.assignment is None else r.assignment for r in after.robots])
        ep.steps += 1
        ep.terminated = all(terms.values())
    ep.metrics = env.unwrapped.metrics()
    return ep


# --- registry --------------------------------------------------------------------------------


def test_registered_with_parameters():
    avail = baselines.available()
    assert avail["lexicographic"] == {} and avail["fcfs"] == {}
    assert avail["bertsekas"] == {"eps": None, "distributed": True}
    with pytest.raises(ValueError, match="eps"):
        baselines.make("bertsekas", eps=0)
    with pytest.raises(ValueError, match="distributed"):
        baselines.make("bertsekas", distributed="yes")


# --- allocation rules on hand-made problems ---------------------------------------------------


def test_rules_on_a_hand_made_cost_matrix():
    # robots 0, 1, 2 (label order); tasks 0..3; greedy robot 0 grabs task 1, which robot 1
    # needs far more; the optimum is 0->0, 1->1, 2->2 (cost 2 + 1 + 1 = 4)
    cost = np.array([[2.0, 1.0, 9.0, 9.0], [9.0, 1.0, 9.0, 8.0], [9.0, 9.0, 1.0, 9.0]])
    robots, free, none = np.arange(3), np.arange(4), np.array([], dtype=int)
    adj = ~np.eye(3, dtype=bool)
    lex = baselines.make("lexicographic").allocate(robots, free, none, cost, adj)
    fcfs = baselines.make("fcfs").allocate(robots, free, none, cost, adj)
    auc = baselines.make("bertsekas").allocate(robots, free, none, cost, adj)
    assert lex.tolist() == [0, 1, 2]
    assert fcfs.tolist() == [1, 3, 2]  # robot 0 closest = 1, robot 1 closest left = 3, ...
    assert auc.tolist() == [0, 1, 2]
    line = np.array([[False, True, False], [True, False, True], [False, True, False]])
    dist = baselines.make("bertsekas", distributed=True).allocate(robots, free, none, cost, line)
    assert dist.tolist() == [0, 1, 2]


def test_reserved_tasks_are_used_only_when_free_ones_run_out():
    cost = np.array([[1.0, 5.0, 6.0], [1.5, 5.0, 7.0]])
    robots, adj = np.arange(2), ~np.eye(2, dtype=bool)
    # task 0 is claimed by an absent robot: both robots avoid it while tasks 1 and 2 are free
    for name in METHODS:
        got = baselines.make(name).allocate(robots, np.array([1, 2]), np.array([0]), cost, adj)
        assert 0 not in got.tolist(), name
        # only one free task: one robot must take the reserved one rather than stay idle
        got = baselines.make(name).allocate(robots, np.array([2]), np.array([0]), cost, adj)
        assert sorted(got.tolist()) == [0, 2], name
    cost = np.array([[1.0, 5.0, 6.0], [3.0, 5.0, 2.0]])
    got = baselines.make("bertsekas").allocate(robots, np.array([2]), np.array([0]), cost, adj)
    assert got.tolist() == [0, 2]  # one reserved task, cheapest way: 1 + 2 < 6 + 3
    got = baselines.make("fcfs").allocate(robots, np.array([2]), np.array([0]), cost, adj)
    assert got.tolist() == [2, 0]  # robot 0 first: the only free task


@pytest.mark.parametrize("m,t", [(4, 9), (6, 6), (7, 3)])
def test_distributed_allocation_is_optimal_on_rectangular_problems(m, t):
    rng = np.random.default_rng([m, t])
    cost = rng.uniform(0, 10, size=(m, t))
    adj = np.zeros((m, m), dtype=bool)
    i = np.arange(m - 1)
    adj[i, i + 1] = adj[i + 1, i] = True  # a line: not complete, so the distributed auction runs
    pol = baselines.make("bertsekas", distributed=True)
    pol.rounds = pol.last_rounds = 0
    got = pol.allocate(np.arange(m), np.arange(t), np.array([], dtype=int), cost, adj)
    assert pol.rounds > 0
    r, c = linear_sum_assignment(cost)
    assigned = got >= 0
    assert assigned.sum() == min(m, t) and np.unique(got[assigned]).size == assigned.sum()
    assert cost[np.flatnonzero(assigned), got[assigned]].sum() == pytest.approx(
        cost[r, c].sum(), abs=1e-4
    )


# --- perfect communication: paper 3 Fig. 1 ----------------------------------------------------


@pytest.fixture(scope="module")
def perfect():
    """Every method, n = 10..50, 3 seeds, perfect communication (paper 3 §4, Fig. 1)."""

    def matching(step, snap, tg, policy):
        # one-on-one: the remaining robots and the remaining tasks are perfectly matched
        active = sorted(t.slot for t in snap.tasks if t.active)
        busy = sorted(tg[tg >= 0].tolist())
        assert busy == active, f"step {step}: tasks {active}, served {busy}"

    return {
        (name, n, seed): run(name, n, seed, check=matching)
        for name in METHODS
        for n in SIZES
        for seed in SEEDS
    }


def test_every_episode_finishes_all_tasks(perfect):
    for (name, n, seed), ep in perfect.items():
        assert ep.terminated, (name, n, seed)
        assert ep.metrics["tasks_finished"] == n, (name, n, seed)
        assert ep.metrics["iterations"] == ep.steps  # decision_interval 1: a step is a tick


def test_one_on_one_and_no_reallocation_churn_with_perfect_information(perfect):
    # The matching check ran at every step (an AssertionError would have failed the fixture).
    # With perfect information each rule's allocation is stable while robots walk straight to
    # their tasks (moving toward one's task lowers its cost by the step, every other by at most
    # as much), so no robot is ever re-routed.
    for key, ep in perfect.items():
        assert not ep.violations, key
        assert ep.reassigned == 0, key


def test_auction_beats_fcfs_beats_lexicographic_F11(perfect):
    """Paper 3 Fig. 1a / F11: total distance auction <= FCFS <= lexicographic, for every n
    (means over the 3 seeds; the auction is also never worse than FCFS on a single seed, since
    its total is the optimal matching's)."""

    def mean(name, n, key="distance_total"):
        return np.mean([perfect[(name, n, s)].metrics[key] for s in SEEDS])

    for n in SIZES:
        auc, fcfs, lex = (mean(m, n) for m in METHODS)
        assert auc <= fcfs <= lex, (n, auc, fcfs, lex)
        assert auc < lex and fcfs < lex
        for s in SEEDS:
            assert perfect[("bertsekas", n, s)].metrics["distance_total"] <= (
                perfect[("fcfs", n, s)].metrics["distance_total"] + 1e-9
            )
        # Fig. 1d: the biggest gap is in the maximum distance; the auction's max is the lowest
        assert mean("bertsekas", n, "distance_max") <= mean("fcfs", n, "distance_max")


def test_auction_total_is_the_optimal_matching(perfect):
    # with perfect information the dynamic auction walks the optimal initial matching: its
    # distance is the matching's cost less the last sub-step in reach of each task
    for n in (10, 30):
        env = make_env(n)
        env.reset(seed=0)
        snap = env.unwrapped.snapshot()
        d = np.hypot(*(snap.positions[:, None] - snap.task_positions[None]).transpose(2, 0, 1))
        r, c = linear_sum_assignment(d)
        total = perfect[("bertsekas", n, 0)].metrics["distance_total"]
        speed = snap.robots[0].speed
        assert d[r, c].sum() - n * (speed + 0.1) <= total <= d[r, c].sum()


# --- limited communication --------------------------------------------------------------------


@pytest.mark.parametrize("name", METHODS)
def test_allocation_uses_only_component_information(name):
    """comm_range 2: no two robots of one component are ever on one task (the component
    allocates one-on-one), yet robots of *different* components do pick the same task (they
    cannot know of each other) -- a global allocator would never do that -- and at the start
    an isolated robot with no records of anyone takes its nearest task (fcfs, bertsekas) or the
    first task in label order (lexicographic), whatever the others do."""
    alone = []

    def at_start(step, snap, tg, policy):
        if step:
            return
        comps = np.asarray(snap.components)
        d = np.hypot(*(snap.positions[:, None] - snap.task_positions[None]).transpose(2, 0, 1))
        for i in range(len(comps)):
            if np.sum(comps == comps[i]) == 1:
                want = 0 if name == "lexicographic" else int(np.argmin(d[i]))
                alone.append((int(tg[i]), want))

    eps = []
    # an isolated robot at the start is rare in this layout: five seeds show at least two
    for seed in (*SEEDS, 3, 4):
        ep = run(name, 30, seed, comm_range=2.0, check=at_start)
        assert not ep.violations, (seed, ep.violations[:3])
        assert ep.terminated
        eps.append(ep)
    assert len(alone) >= 2 and all(got == want for got, want in alone), alone
    assert sum(ep.cross_duplicates for ep in eps) > 0


def test_information_state_is_newest_wins_multi_hop():
    """The policy's records equal an independent replay of paper 3 §3's exchange: own record
    refreshed every iteration, newest record per robot wins inside a component; robots outside
    the component are known only as last heard of, and what is known is what was true then."""
    n = 20
    history = []  # per step: (tick, targets, cost rows)
    expected = np.full((n, n), -1)

    def check(step, snap, tg, policy):
        nonlocal expected
        now = snap.tick
        d = np.hypot(*(snap.positions[:, None] - snap.task_positions[None]).transpose(2, 0, 1))
        history.append((now, tg.copy(), d))
        comps = np.asarray(snap.components)
        new = expected.copy()
        np.fill_diagonal(new, now)
        for c in np.unique(comps):
            m = np.flatnonzero(comps == c)
            new[m] = new[m].max(axis=0)
        expected = new
        assert np.array_equal(policy.stamp, expected), step
        same = comps[:, None] == comps[None, :]
        assert np.all(policy.stamp[same] == now)
        assert np.all(policy.stamp[~same] < now)
        by_tick = {h[0]: h for h in history}
        for i in range(n):
            for r in range(n):
                s = policy.stamp[i, r]
                if s < 0:
                    continue
                _, targets, costs = by_tick[s]
                assert policy.belief_task[i, r] == targets[r], (step, i, r)
                got = policy.belief(i, r)["costs"]
                np.testing.assert_array_equal(got, costs[r], err_msg=f"{step} {i} {r}")

    ep = run("bertsekas", n, 1, comm_range=2.0, check=check)
    assert ep.terminated
    # records did travel: some robot knew of a robot it had never been in a component with
    # at the time of that record's stamp, i.e. multi-hop relaying happened beyond the start
    stale = ep.policy.stamp < history[-1][0]
    assert stale.any() and (ep.policy.stamp >= 0).sum() > n


def test_stale_claims_reserve_until_expected_arrival():
    env = make_env(3, comm_range=0.0)
    env.reset(seed=0)
    pol = baselines.make("bertsekas")
    pol.reset(env)
    snap = env.unwrapped.snapshot()
    active = np.array([t.active for t in snap.tasks])
    uid = np.array([t.uid for t in snap.tasks])
    me = np.array([0])
    pol.stamp[0, 1], pol.belief_task[0, 1], pol.belief_uid[0, 1] = 5, 2, uid[2]
    pol.belief_eta[0, 1] = 5 + 30 + ETA_SLACK
    assert pol._claims(me, active, uid, 20).tolist() == [False, False, True]
    assert not pol._claims(me, active, uid, 5 + 31 + ETA_SLACK).any()  # arrival passed: stale
    gone = active.copy()
    gone[2] = False
    assert not pol._claims(me, gone, uid, 20).any()  # task visited: claim over
    pol.belief_done[0, 1] = True
    assert not pol._claims(me, active, uid, 20).any()  # robot known to be done
    pol.belief_done[0, 1] = False
    assert not pol._claims(np.array([0, 1]), active, uid, 20).any()  # present: no claim


def test_distributed_and_centralised_components_agree():
    # inside each component the distributed auction (run over its non-complete graph) and the
    # centralised one find the same optimal allocation
    d = run("bertsekas", 20, 0, comm_range=2.0, distributed=True)
    c = run("bertsekas", 20, 0, comm_range=2.0, distributed=False)
    assert d.policy.rounds > 0 and c.policy.rounds == 0
    assert d.metrics["distance_total"] == pytest.approx(c.metrics["distance_total"], abs=0.5)


@pytest.mark.parametrize("n", [10, 20])
def test_distance_and_iterations_fall_with_comm_range(n, perfect):
    """Paper 3 Fig. 2a-b: overall distance and iterations fall as the comm range grows from 0
    to 3 to the arena diagonal (means over 3 seeds); at the diagonal the graph is complete and
    the result is that of perfect communication."""
    res = {
        cr: [run("bertsekas", n, s, comm_range=cr).metrics for s in SEEDS]
        for cr in (0.0, 3.0, DIAGONAL)
    }
    dist = {cr: np.mean([m["distance_total"] for m in ms]) for cr, ms in res.items()}
    its = {cr: np.mean([m["iterations"] for m in ms]) for cr, ms in res.items()}
    assert dist[0.0] > dist[3.0] >= dist[DIAGONAL], dist
    assert its[0.0] > its[3.0] >= its[DIAGONAL], its
    full = [perfect[("bertsekas", n, s)].metrics["distance_total"] for s in SEEDS]
    assert [m["distance_total"] for m in res[DIAGONAL]] == full


_MEMORY_CHILD = """
import resource
resource.setrlimit(resource.RLIMIT_AS, ({limit}, {limit}))
import mrta_env, baselines
env = mrta_env.parallel_env(
    "dynamic_assignment",
    **{{"robots.0.count": {n}, "tasks.count": {n}, "world.comm_range": 1.0}},
)
env.reset(seed=0)
policy = baselines.make("lexicographic")
policy.reset(env)
for _ in range(3):
    env.step(policy.act(env))
print("costs", policy.belief(0, 0)["costs"].shape)
"""


def test_information_state_fits_in_memory_at_a_thousand_robots_and_tasks():
    """n = K = 1000 under a 2 GB address-space limit: the records are O(n^2 + n K) (the
    n x n x K cost table they replace needs 8 GB on its own)."""
    import os
    import subprocess
    import sys

    code = _MEMORY_CHILD.format(limit=2 * 1024**3, n=1000)
    # one thread per pool: on a many-core machine per-thread buffers would fill the address
    # space for reasons that have nothing to do with the policy
    one = dict.fromkeys(
        ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"), "1"
    )
    env = {**os.environ, **one, "MALLOC_ARENA_MAX": "2"}
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=600, env=env
    )
    assert out.returncode == 0, out.stderr[-2000:]
    assert "costs (1000,)" in out.stdout


@pytest.mark.parametrize(
    ("name", "comm_range"), [("bertsekas", None), ("cbaa", None), ("fcfs", 3.5)]
)
def test_shared_records_match_the_matrices(name: str, comm_range: float | None) -> None:
    """Records kept once while every robot is in one component make the same decisions and
    read as the same matrices as records kept as ``(n, n)`` matrices every iteration."""
    n = 12
    envs = [make_env(n, comm_range) for _ in range(2)]
    fast, dense = baselines.make(name), baselines.make(name)
    for env, pol in zip(envs, (fast, dense), strict=True):
        env.reset(seed=3)
        pol.reset(env)
    shared_steps = 0
    fields = ("stamp", "belief_task", "belief_uid", "belief_pos", "belief_distance")
    fields += ("belief_eta", "belief_done")
    while envs[0].agents:
        dense._densify()  # the matrices, whatever the last iteration kept
        a, b = fast.act(envs[0]), dense.act(envs[1])
        assert a == b
        shared_steps += fast._shared is not None
        for f in fields:
            assert np.array_equal(getattr(fast, f), getattr(dense, f)), f
        # reading the matrices turned ``fast``'s records into matrices; share them again when
        # every holder holds the same row, as an iteration over one component leaves them
        d = fast._dense
        if all((arr == arr[:1]).all() for arr in d.values()):
            fast._shared = {f: arr[0].copy() for f, arr in d.items()}
            fast._dense = None
        for env, acts in zip(envs, (a, b), strict=True):
            env.step(acts)
    assert shared_steps > 5, shared_steps
