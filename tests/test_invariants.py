"""Property tests on random valid scenarios: weight conserved, robots inside the arena, no deep
overlaps, records and time budgets consistent."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mrta_env.config import load_scenario
from mrta_env.kernel import RobotFloat, RobotInt, TaskInt
from mrta_env.world import World


@st.composite
def scenarios(draw):
    W = draw(st.sampled_from([200.0, 400.0, 600.0]))
    H = draw(st.sampled_from([150.0, 300.0, 400.0]))
    collisions = draw(st.booleans())
    groups = draw(
        st.lists(
            st.fixed_dictionaries(
                {
                    "count": st.integers(1, 8),
                    "load_capacity": st.integers(1, 5),
                    "speed": st.floats(0.5, 4.0),
                    "radius": st.floats(2.0, 6.0),
                }
            ),
            min_size=1,
            max_size=3,
        )
    )
    kind = draw(st.sampled_from(["transport", "transport", "visit"]))
    depot = [W - 30.0, H / 2]
    spawn = draw(
        st.sampled_from(
            [
                {"mode": "uniform"},
                {"mode": "ring", "distance": min(W, H) * 0.4},
                {"mode": "fixed", "positions": [[40.0, 40.0], [W / 2, H - 40.0]]},
            ]
        )
    )
    weight = draw(st.one_of(st.integers(1, 30), st.tuples(st.integers(1, 5), st.integers(5, 20))))
    radius_min = min(g["radius"] for g in groups)
    speed_max = max(g["speed"] for g in groups)
    need = int(np.ceil(4 * speed_max / radius_min))
    return {
        "world": {
            "arena": [W, H],
            "ticks": draw(st.integers(200, 1500)),
            "substeps": draw(st.integers(need, need + 3))
            if collisions
            else draw(st.integers(1, 4)),
            "collisions": collisions,
            "depot": {"position": depot, "radius": 15.0},
            "known_tasks": draw(st.booleans()),
            "sensor_range": 80.0,
            "comm_range": draw(st.one_of(st.none(), st.floats(10.0, 300.0))),
        },
        "robots": groups,
        "tasks": {
            "kind": kind,
            "count": draw(st.integers(1, 5)),
            "weight": list(weight) if isinstance(weight, tuple) else weight,
            "deadline": draw(st.one_of(st.none(), st.integers(50, 2000))),
            "priority": draw(st.one_of(st.integers(1, 5), st.lists(st.integers(1, 5), min_size=1))),
            "spawn": spawn,
            "respawn": draw(st.booleans()),
        },
    }


def _drive(world: World, rng: np.random.Generator) -> None:
    """Random allocation: free robots serve a random servable task, sometimes switch/release."""
    while world.tick < world.cfg.world.ticks and not world.done:
        ok = world.can_serve()
        for i in range(world.n):
            if world.RI[i, RobotInt.NEEDS_DECISION] or rng.random() < 0.02:
                world.RI[i, RobotInt.NEEDS_DECISION] = 0
                choices = np.flatnonzero(ok[i])
                if len(choices) and rng.random() < 0.9:
                    world.assign(i, int(rng.choice(choices)))
                else:
                    world.assign(i, -1)
        world.record_coalitions()
        world.run(int(rng.integers(1, 60)))
        world.share_knowledge()
        _check(world)


def _check(world: World) -> None:
    TI = world.TI
    active = TI[:, TaskInt.ACTIVE] == 1
    # weight conserved: delivered + carried + remaining = spawned
    assert world.weight_delivered + world.weight_carried + world.weight_remaining == (
        world.weight_spawned
    )
    # per slot: delivered + in transit + remaining = weight
    a = TI[active]
    np.testing.assert_array_equal(
        a[:, TaskInt.DELIVERED] + a[:, TaskInt.IN_TRANSIT] + a[:, TaskInt.REMAINING],
        a[:, TaskInt.WEIGHT],
    )
    assert np.all(world.RI[:, RobotInt.LOAD] <= world.RI[:, RobotInt.CAPACITY])
    assert np.all(world.RI[:, RobotInt.LOAD] >= 0)
    # robots inside the arena
    pos = world.positions
    r = world.RF[:, RobotFloat.RADIUS]
    slack = 0.5 if world.collisions else 0.0
    inner = r if world.collisions else 0.0
    assert np.all(pos[:, 0] >= inner - slack) and np.all(pos[:, 0] <= world.width - inner + slack)
    assert np.all(pos[:, 1] >= inner - slack) and np.all(pos[:, 1] <= world.height - inner + slack)
    # no deep overlaps between robots (physics resolves contacts)
    if world.collisions and world.n > 1:
        d = np.hypot(*(pos[:, None, :] - pos[None, :, :]).transpose(2, 0, 1))
        np.fill_diagonal(d, np.inf)
        overlap = (r[:, None] + r[None, :]) - d
        assert overlap.max() < 0.5 * r.min(), overlap.max()
    # time budget: every tick is spent in exactly one status
    RI = world.RI
    spent = (
        RI[:, RobotInt.TICKS_LOADING]
        + RI[:, RobotInt.TICKS_UNLOADING]
        + RI[:, RobotInt.TICKS_MOVING]
        + RI[:, RobotInt.TICKS_BLOCKED]
    )
    np.testing.assert_array_equal(spent + RI[:, RobotInt.TICKS_IDLE], world.tick)
    # records consistent
    for rec in world.task_records:
        assert rec.finish is not None and rec.appear <= rec.finish <= world.tick
        if rec.found is not None:
            assert rec.appear <= rec.found <= rec.finish
        if rec.served is not None:
            assert rec.appear <= rec.served <= rec.finish
        assert all(0 <= s <= world.n for _, s in rec.coalition)
        ticks = [t for t, _ in rec.coalition]
        assert ticks == sorted(ticks)
    assert len({rec.uid for rec in world.task_records}) == len(world.task_records)


@settings(
    max_examples=40, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)
@given(scenarios(), st.integers(0, 2**31 - 1))
def test_world_invariants_on_random_scenarios(data, seed):
    cfg = load_scenario(data)
    world = World(cfg, np.random.default_rng(seed))
    _check(world)
    _drive(world, np.random.default_rng(seed + 1))
    m = world.metrics()
    assert m["tasks_finished"] == len(world.task_records)
    assert m["weight_delivered"] == world.weight_delivered
    assert m["distance_min"] <= m["distance_mean"] <= m["distance_max"]
