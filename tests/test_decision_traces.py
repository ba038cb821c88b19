"""Decision traces: what the coalition and consensus policies decide, step for step.

Each case runs one policy in one small scenario for a fixed number of env steps and records a
hash of every decision's actions (and, for the policies that keep them, their protocol
counters at the end) in ``tests/data/decision_traces.json``. The test replays each case and
compares the decisions step by step, so a change of speed (a spatial index, a heap, a
vectorised bid table) that alters a single decision, or a tie broken another way, fails at the
first step where it differs.

A change of behaviour that is *meant* changes traces; then regenerate them deliberately and
say why in the commit:

    PYTHONPATH=$PWD python tests/test_decision_traces.py --regenerate

The trajectories run through the world, so the traces are bit-exact for the numerical
packages pinned in ``constraints.txt``, as the golden hashes are (``tests/test_golden.py``);
with other versions installed the test is skipped with the reason, and ``MRTA_GOLDEN_STRICT=1``
turns that skip into a failure.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from pathlib import Path
from typing import Any

import pytest

import mrta_env
from baselines import coalition
from baselines.base import make
from baselines.threshold_priority import ThresholdPriority

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_golden import version_drift  # noqa: E402

TRACE_FILE = Path(__file__).with_name("data") / "decision_traces.json"

#: the deadline preset at a few sizes and deadlines: (robots, tasks, deadline, seed)
_DEADLINE_CELLS = ((5, 3, 900, 0), (10, 3, 1200, 1), (20, 5, 600, 2), (14, 4, 1500, 3))
_DEADLINE_POLICIES: dict[str, tuple[str, dict[str, Any]]] = {
    "go_none_full": ("guerrero_oliver", {}),
    "go_poly_full": ("guerrero_oliver", {"interference": "polynomial"}),
    "go_none_remaining": ("guerrero_oliver", {"deadline_mode": "remaining"}),
    "go_poly_remaining": (
        "guerrero_oliver",
        {"interference": "polynomial", "deadline_mode": "remaining"},
    ),
    "edf": ("edf", {}),
    "cfla": ("cfla", {}),
    "cfla_improved": ("cfla", {"improved": True}),
    "ccf": ("ccf", {}),
    "cts": ("cts", {}),
}

#: name -> (policy, params, scenario, overrides, seed, env steps)
CASES: dict[str, tuple[str, dict[str, Any], str, dict[str, Any], int, int]] = {}
for _key, (_policy, _params) in _DEADLINE_POLICIES.items():
    for _n, _k, _dl, _seed in _DEADLINE_CELLS:
        CASES[f"{_key}_n{_n}_k{_k}_dl{_dl}"] = (
            _policy,
            _params,
            "deadline",
            {"robots.0.count": _n, "tasks.count": _k, "tasks.deadline": _dl},
            _seed,
            60,
        )
# the leader auction with tasks found by sensing, a limited comm graph and aggregation
CASES["go_poly_unknown_comm_n12"] = (
    "guerrero_oliver",
    {"interference": "polynomial"},
    "deadline",
    {
        "robots.0.count": 12,
        "tasks.count": 4,
        "world.known_tasks": False,
        "world.comm_range": 150.0,
    },
    4,
    60,
)
for _key, _params in (("tp_default", {}), ("tp_preemption", {"preemption": True})):
    for _n, _seed in ((5, 0), (12, 1), (20, 2)):
        _over = {} if _n == 5 else {"robots.1.count": _n - 4}
        CASES[f"{_key}_n{_n}"] = ("threshold_priority", _params, "priorities", _over, _seed, 60)
# aggregation (robots free for a while join the neediest group) and segregation, with one
# comm component and with several, and with preemption
CASES["tp_aggregation_n12"] = (
    "threshold_priority",
    {"aggregation_wait": 50},
    "priorities",
    {"robots.1.count": 8},
    5,
    60,
)
CASES["tp_aggregation_comm_n20"] = (
    "threshold_priority",
    {"aggregation_wait": 100},
    "priorities",
    {"robots.1.count": 16, "world.comm_range": 120.0},
    6,
    60,
)
CASES["tp_aggregation_preemption_n16"] = (
    "threshold_priority",
    {"aggregation_wait": 100, "preemption": True},
    "priorities",
    {"robots.1.count": 12},
    7,
    60,
)
CASES["tp_aggregation_deadline_n30"] = (
    "threshold_priority",
    {"aggregation_wait": 0},
    "deadline",
    {"robots.0.count": 30, "tasks.count": 4},
    8,
    60,
)
for _n, _comm, _seed in ((10, None, 0), (15, 3.0, 1), (20, 2.0, 2)):
    CASES[f"cbaa_n{_n}_comm{_comm}"] = (
        "cbaa",
        {},
        "dynamic_assignment",
        {"robots.0.count": _n, "tasks.count": _n, "world.comm_range": _comm},
        _seed,
        80,
    )
# paper 3's one-on-one rules, with perfect communication and on comm graphs of several
# components (where the distributed auction, stale claims and relaying done robots apply)
for _policy, _params in (
    ("bertsekas", {}),
    ("bertsekas", {"distributed": False}),
    ("fcfs", {}),
    ("lexicographic", {}),
):
    _key = _policy + ("_central" if _params else "")
    for _n, _comm, _seed in ((10, None, 0), (15, 3.0, 1), (20, 2.0, 2)):
        CASES[f"{_key}_n{_n}_comm{_comm}"] = (
            _policy,
            _params,
            "dynamic_assignment",
            {"robots.0.count": _n, "tasks.count": _n, "world.comm_range": _comm},
            _seed,
            80,
        )


def _digest(value: Any) -> str:
    return hashlib.sha256(repr(value).encode()).hexdigest()[:12]


def _counters(policy: Any) -> dict[str, Any]:
    """The protocol counters a policy keeps (leader-to-leader transfers, consensus rounds)."""
    out: dict[str, Any] = {}
    stats = getattr(policy, "stats", None)
    if stats is not None and hasattr(stats, "transfers"):
        out["transfers"] = stats.transfers
    if hasattr(policy, "rounds"):
        out["rounds"] = policy.rounds
    return out


def trace(name: str) -> dict[str, Any]:
    """Case ``name`` run now: ``steps`` = one hash per decision (the actions, sorted by agent,
    with the tick), ``counters`` = :func:`_counters` at the end."""
    policy_name, params, scenario, overrides, seed, steps = CASES[name]
    env = mrta_env.parallel_env(scenario, **overrides)
    env.reset(seed=seed)
    policy = make(policy_name, **params)
    policy.reset(env)
    hashes = []
    for _ in range(steps):
        if not env.agents:
            break
        actions = policy.act(env)
        tick = env.unwrapped.world.tick
        hashes.append(_digest((tick, sorted(actions.items()))))
        env.step(actions)
    return {"steps": hashes, "counters": _counters(policy)}


def _traces() -> dict[str, Any]:
    return json.loads(TRACE_FILE.read_text())


@pytest.mark.parametrize("name", sorted(CASES))
def test_decisions_unchanged(name: str) -> None:
    drift = version_drift()
    if drift:
        why = "decision traces are bit-exact for constraints.txt's versions; installed: " + (
            ", ".join(drift)
        )
        if os.environ.get("MRTA_GOLDEN_STRICT") == "1":
            pytest.fail(why)
        pytest.skip(why)
    expected = _traces()["cases"].get(name)
    assert expected is not None, f"no decision trace for {name}; regenerate (module docstring)"
    got = trace(name)
    assert len(got["steps"]) >= 10, f"{name}: only {len(got['steps'])} decisions"
    for step, (want, have) in enumerate(zip(expected["steps"], got["steps"], strict=False)):
        assert have == want, f"{name}: the decision at step {step} differs"
    assert len(got["steps"]) == len(expected["steps"])
    assert got["counters"] == expected["counters"]


class _OwnNeed(ThresholdPriority):
    """A subclass with its own :meth:`need` (the same numbers): aggregation may not assume a
    group's need depends on its own members only, and recomputes every need."""

    def need(self, members, task, snap):
        return super().need(members, task, snap)


@pytest.mark.parametrize("name", ["tp_aggregation_comm_n20", "tp_aggregation_deadline_n30"])
@pytest.mark.parametrize("variant", ["compare", "own_need"])
def test_aggregation_decides_alike_on_every_path(
    name: str, variant: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Aggregation's heaps, its pass over the groups (more kinds of robots than
    ``HEAP_KINDS``) and its path for a need that is not local make the same decisions."""
    if version_drift() and os.environ.get("MRTA_GOLDEN_STRICT") != "1":
        pytest.skip("decision traces are bit-exact for constraints.txt's versions")
    if variant == "compare":
        monkeypatch.setattr(coalition, "HEAP_KINDS", 0)
    else:
        monkeypatch.setitem(globals(), "make", lambda _name, **kw: _OwnNeed(**kw))
        assert not _OwnNeed()._need_is_local()
    assert trace(name) == _traces()["cases"][name]


class _OwnEnergy(ThresholdPriority):
    """A subclass with its own :meth:`energy` (the same numbers): negotiation takes the
    member-by-member path, not the one by capacity totals."""

    def energy(self, members, task, snap):
        return super().energy(members, task, snap)


@pytest.mark.parametrize(
    "name", ["tp_preemption_n20", "tp_aggregation_preemption_n16", "tp_preemption_n12"]
)
def test_negotiation_decides_alike_on_both_paths(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Leader-to-leader negotiation by capacity totals (load capacities) and member by member
    make the same transfers."""
    if version_drift() and os.environ.get("MRTA_GOLDEN_STRICT") != "1":
        pytest.skip("decision traces are bit-exact for constraints.txt's versions")
    monkeypatch.setitem(globals(), "make", lambda _name, **kw: _OwnEnergy(**kw))
    assert trace(name) == _traces()["cases"][name]


def test_traces_exercise_the_protocols() -> None:
    """The fixture is not vacuous: leader-to-leader transfers and consensus rounds happen."""
    cases = _traces()["cases"]
    assert sum(c["counters"].get("transfers", 0) for k, c in cases.items() if "preemption" in k)
    assert all(c["counters"]["rounds"] > 0 for k, c in cases.items() if k.startswith("cbaa"))
    assert all(
        c["counters"]["rounds"] > 0
        for k, c in cases.items()
        if k.startswith("bertsekas_n") and not k.endswith("None")
    )
    assert set(cases) == set(CASES)


def _regenerate() -> None:
    out = {"cases": {name: trace(name) for name in sorted(CASES)}}
    TRACE_FILE.parent.mkdir(exist_ok=True)
    TRACE_FILE.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    print(f"wrote {len(out['cases'])} traces to {TRACE_FILE}")


if __name__ == "__main__":
    if sys.argv[1:] == ["--regenerate"]:
        _regenerate()
    else:
        sys.exit("usage: PYTHONPATH=$PWD python tests/test_decision_traces.py --regenerate")
