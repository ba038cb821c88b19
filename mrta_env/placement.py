"""Where objects and robots go: the spawn sampler and the robots' starting places.

:class:`Spawner` plans each task slot's objects, one after another: the ``i``-th object of
slot ``k`` draws from its own stream (:meth:`mrta_env.streams.EpisodeStreams.task`) its weight,
then candidate positions (``tasks.spawn``: ``uniform`` in the arena, optionally within a band
of depot distances; on a ``ring`` around the depot; one of ``fixed`` positions) until one obeys
the *static* rule below. What an object is therefore never depends on the policy, and a
rejected candidate never consumes another stream.

**The spacing rule** (:mod:`mrta_env.spacing`): a robot must always have room to pass, so a
solid object keeps a *pass gap* of one robot diameter plus ``PASS_MARGIN`` from the walls, the
depot and every other object.

* static (walls, depot, the band or ring): a candidate that breaks it is rejected and the
  next one drawn from the same stream, at most :data:`STATIC_ATTEMPTS` times; then the place
  is drawn among a fixed lattice of points that obey it (:meth:`Spawner.feasible_points`), so
  the cost of a spawn is bounded;
* between objects: at the episode's start an object takes the first of its candidates clear
  of the objects placed before it (at most :data:`STATIC_ATTEMPTS`); a later object's place is
  its first candidate, and if another object lies too close it *waits* until that one is
  finished (:meth:`mrta_env.world.World._spawn`), so what appears does not depend on the
  policy, only when. ``fixed`` positions are taken as given (several objects may share one).

:func:`place_robots` draws the robots' starting positions (stream ``placement``), clear of
each other, the depot and the objects.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mrta_env.config import FixedSpawn, RingSpawn, ScenarioConfig
from mrta_env.spacing import spawn_geometry
from mrta_env.task_kinds import TaskKind

__all__ = ["STATIC_ATTEMPTS", "Planned", "Spawner", "place_robots"]
#: candidates an object draws before its place is taken from the lattice of valid points
STATIC_ATTEMPTS = 64
#: uniform candidates drawn at a time once nothing else draws from the object's stream
#: (:meth:`Spawner._uniform_place`; it divides :data:`STATIC_ATTEMPTS`)
_DRAWN_AHEAD = 16
#: points per side of the lattice of valid places (built once per episode, when first needed)
LATTICE = 256
#: draws tried per robot before the layout is refused
ROBOT_ATTEMPTS = 10000


@dataclass(frozen=True)
class Planned:
    """The ``index``-th object of a slot: where it appears, its weight and priority."""

    index: int
    position: np.ndarray
    weight: int
    priority: int


class Spawner:
    """The objects' sampler of one episode (see the module docstring).

    Parameters
    ----------
    cfg
        The scenario (``tasks`` and the arena and depot of ``world``).
    kind
        The task kind: whether objects are solid; ``fixed_weight``.
    task_stream
        ``task_stream(slot, index)`` -> the generator of that object
        (:meth:`mrta_env.streams.EpisodeStreams.task`).
    """

    def __init__(self, cfg: ScenarioConfig, kind: TaskKind, task_stream):
        t = cfg.tasks
        self.tasks = t
        self.kind = kind
        self.task_stream = task_stream
        w = cfg.world
        self.width, self.height = float(w.arena[0]), float(w.arena[1])
        self.depot = np.array(w.depot.position, dtype=np.float64)
        self.depot_radius = float(w.depot.radius)
        g = spawn_geometry(cfg)
        self.pass_gap = g.pass_gap
        #: centre-to-centre distance two objects keep
        self.separation = g.separation
        self.lo, self.hi = g.lo, g.hi
        #: least distance of a solid object's centre from the depot's
        self.depot_clear = g.depot_clear
        self._next = [0] * t.count
        self._lattice: np.ndarray | None = None
        #: candidate positions drawn so far in the episode (bounded per object)
        self.draws = 0

    # ------------------------------------------------------------------ the static rule

    def _static_ok(self, p: np.ndarray) -> bool:
        if np.any(p < self.lo) or np.any(p > self.hi):
            return False
        spawn = self.tasks.spawn
        if isinstance(spawn, RingSpawn):
            return True  # on the ring by construction
        dd = math.hypot(p[0] - self.depot[0], p[1] - self.depot[1])
        if dd < self.depot_clear:
            return False
        band = getattr(spawn, "depot_distance", None)
        return band is None or band[0] <= dd <= band[1]

    def _candidate(self, rng: np.random.Generator) -> np.ndarray:
        self.draws += 1
        spawn = self.tasks.spawn
        if isinstance(spawn, RingSpawn):
            a = rng.uniform(0.0, 2 * math.pi)
            return self.depot + spawn.distance * np.array([math.cos(a), math.sin(a)])
        return rng.uniform(self.lo, self.hi)

    def _uniform_place(self, rng: np.random.Generator) -> np.ndarray | None:
        """The first uniform candidate that obeys the static rule, or ``None`` after
        :data:`STATIC_ATTEMPTS`: the candidates of :meth:`_candidate` and :meth:`_static_ok`,
        bit for bit, at a fraction of their cost. ``rng.uniform(lo, hi)`` is ``lo + (hi - lo)
        * u`` for the next two doubles ``u`` of ``rng.random``, so the candidates are drawn
        :data:`_DRAWN_AHEAD` at a time and checked in plain floats. A chunk may draw past the
        accepted candidate (the stream is then left unused, :meth:`plan`); the chunks add up
        to :data:`STATIC_ATTEMPTS` exactly, so the lattice draws where it did."""
        lo0, lo1 = float(self.lo[0]), float(self.lo[1])
        hi0, hi1 = float(self.hi[0]), float(self.hi[1])
        r0, r1 = float(self.hi[0] - self.lo[0]), float(self.hi[1] - self.lo[1])
        d0, d1 = float(self.depot[0]), float(self.depot[1])
        clear = self.depot_clear
        band = getattr(self.tasks.spawn, "depot_distance", None)
        b0, b1 = (-math.inf, math.inf) if band is None else (band[0], band[1])
        left = STATIC_ATTEMPTS
        while left:
            m = min(left, _DRAWN_AHEAD)
            left -= m
            u = rng.random(2 * m).tolist()
            for j in range(0, 2 * m, 2):
                self.draws += 1
                x, y = lo0 + r0 * u[j], lo1 + r1 * u[j + 1]
                if x < lo0 or x > hi0 or y < lo1 or y > hi1:
                    continue
                dd = math.hypot(x - d0, y - d1)
                if dd >= clear and b0 <= dd <= b1:
                    return np.array([x, y])
        return None

    def feasible_points(self) -> np.ndarray:
        """``(m, 2)``: a fixed lattice of places that obey the static rule (for a ring, points
        of the ring 1/4096 of a turn apart); built once, when first needed."""
        if self._lattice is None:
            spawn = self.tasks.spawn
            if isinstance(spawn, RingSpawn):
                a = np.linspace(0.0, 2 * math.pi, 4096, endpoint=False)
                pts = self.depot + spawn.distance * np.stack([np.cos(a), np.sin(a)], axis=1)
            else:
                xs = np.linspace(self.lo[0], self.hi[0], LATTICE)
                ys = np.linspace(self.lo[1], self.hi[1], LATTICE)
                pts = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1).reshape(-1, 2)
            self._lattice = pts[[self._static_ok(p) for p in pts]]
        return self._lattice

    def _static_place(self, rng: np.random.Generator, last: bool = False) -> np.ndarray:
        """The first candidate that obeys the static rule; after :data:`STATIC_ATTEMPTS`, a
        point of the lattice. ``last``: nothing draws from ``rng`` after this call unless the
        lattice is reached, so uniform candidates may be drawn ahead (:meth:`_uniform_place`)."""
        if last and not isinstance(self.tasks.spawn, RingSpawn):
            p = self._uniform_place(rng)
            if p is not None:
                return p
        else:
            for _ in range(STATIC_ATTEMPTS):
                p = self._candidate(rng)
                if self._static_ok(p):
                    return p
        pts = self.feasible_points()
        if not len(pts):
            raise ValueError(
                f"tasks.spawn: no place in the arena obeys the spawn rule (centres within "
                f"[{self.lo[0]:g}, {self.hi[0]:g}] x [{self.lo[1]:g}, {self.hi[1]:g}], at least "
                f"{self.depot_clear:g} du from the depot's centre, the band or ring given)"
            )
        return pts[int(rng.integers(len(pts)))].copy()

    # ------------------------------------------------------------------ objects

    def clear(self, p: np.ndarray, others: np.ndarray) -> bool:
        """Whether an object at ``p`` keeps its distance from the objects at ``others``
        (``(m, 2)``); ``fixed`` positions always do."""
        if isinstance(self.tasks.spawn, FixedSpawn) or not len(others):
            return True
        d2 = (others[:, 0] - p[0]) ** 2 + (others[:, 1] - p[1]) ** 2
        return bool(np.all(d2 >= self.separation * self.separation))

    def plan(self, k: int, others: np.ndarray, initial: bool) -> Planned:
        """Slot ``k``'s next object. ``initial``: at the episode's start, the first of its
        candidates clear of ``others`` (if none of :data:`STATIC_ATTEMPTS` is, the first:
        it waits); later, its first candidate (the world makes it wait while not clear)."""
        index = self._next[k]
        self._next[k] += 1
        rng = self.task_stream(k, index)
        t = self.tasks
        if self.kind.fixed_weight is not None:
            weight = int(self.kind.fixed_weight)
        elif isinstance(t.weight, tuple):
            weight = int(rng.integers(t.weight[0], t.weight[1] + 1))
        else:
            weight = int(t.weight)
        prio = t.priority if isinstance(t.priority, int) else t.priority[k % len(t.priority)]
        spawn = t.spawn
        if isinstance(spawn, FixedSpawn):
            self.draws += 1
            p = np.array(spawn.positions[int(rng.integers(len(spawn.positions)))], float)
        else:
            p = self._static_place(rng, last=not initial)
            if initial and not self.clear(p, others):
                first = p
                for _ in range(STATIC_ATTEMPTS - 1):
                    p = self._static_place(rng)
                    if self.clear(p, others):
                        break
                else:
                    p = first
        return Planned(index=index, position=p, weight=weight, priority=int(prio))


def place_robots(
    rng: np.random.Generator,
    radius: np.ndarray,
    arena: tuple[float, float],
    depot: np.ndarray,
    depot_radius: float,
    task_xy: np.ndarray,
    object_clearance: float,
    collisions: bool,
) -> np.ndarray:
    """``(n, 2)`` starting positions, uniform at random; with ``collisions`` not overlapping
    each other, the depot or the objects (``task_xy``, each ``object_clearance`` du around
    its centre). Raises ``ValueError`` when a robot finds no place in
    :data:`ROBOT_ATTEMPTS` draws."""
    r = radius
    n = len(r)
    width, height = arena
    placed = np.zeros((n, 2))
    gap = 0.5 if collisions else 0.0
    for i in range(n):
        for _attempt in range(ROBOT_ATTEMPTS):
            p = rng.uniform((r[i], r[i]), (width - r[i], height - r[i]))
            if collisions:
                if np.hypot(*(p - depot)) < depot_radius + r[i] + gap:
                    continue
                if len(task_xy) and np.any(
                    np.hypot(task_xy[:, 0] - p[0], task_xy[:, 1] - p[1])
                    < object_clearance + r[i] + gap
                ):
                    continue
                if i and np.any(
                    np.hypot(placed[:i, 0] - p[0], placed[:i, 1] - p[1]) < r[i] + r[:i] + gap
                ):
                    continue
            break
        else:
            raise ValueError(
                f"robots: cannot place robot {i} without overlap in the arena "
                f"{width:g} x {height:g}; use fewer or smaller robots"
            )
        placed[i] = p
    return placed
