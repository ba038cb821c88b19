"""The pymunk side of a world: one space, its bodies, its substeps and its bulk reads/writes.

:class:`Physics` builds a fresh :class:`pymunk.Space` (walls, depot, the solid objects, one
circle per robot), steps it ``substeps`` times per tick with ``dt = 1 / substeps`` and moves
the data across in bulk through ``pymunk.batch``: velocities in from :attr:`Physics.vel`
(written by the kernel), positions out into :attr:`Physics.body_pos` (read by the kernel).
It takes plain arrays (robot positions and radii, object positions) and knows nothing of the
packed arrays, the kernel or the episode (:mod:`mrta_env.world` drives it).

Without collisions (point robots, moved by the kernel) there is no space: :attr:`space` is
``None`` and the two arrays are the kernel's own.
"""

from __future__ import annotations

import math

import numpy as np
import pymunk
import pymunk.batch as pb

__all__ = ["BatchIO", "Physics"]

#: half thickness of the arena's walls (du); the walls lie outside the arena
WALL = 4.0


class BatchIO:
    """Bulk position read / velocity write through pymunk.batch.

    Uses pymunk.batch's own C entry points with pre-built request structs (what
    ``get_space_bodies`` / ``set_space_bodies`` build on every call) when they are there,
    and the public functions otherwise."""

    def __init__(self, space: pymunk.Space, read_buf: pb.Buffer, write_buf: pb.Buffer):
        self.space, self.read_buf, self.write_buf = space, read_buf, write_buf
        try:
            # pymunk.batch's C handles, not in its __all__: the public functions otherwise
            ffi, lib = pb.ffi, pb.lib  # pyright: ignore[reportPrivateImportUsage]
            self._get = ffi.new("pmBatchedData *")
            self._get.fields = pb.BodyFields.POSITION.value
            self._get.floatArray = read_buf._float_arr
            self._get.intArray = read_buf._int_arr
            self._set = ffi.new("pmBatchedData *")
            self._set.fields = pb.BodyFields.VELOCITY.value
            self._set.floatArray = write_buf._float_arr
            self._set.intArray = write_buf._int_arr
            self._each = lib.cpSpaceEachBody
            self._cspace = space._space
            self._get_fn = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
            self._set_fn = ffi.addressof(lib, "pmSpaceBodySetIteratorFuncBatched")
            self._farr_r = read_buf._float_arr
            self._farr_w = write_buf._float_arr
            self._n = self._farr_w.num
            self.read, self.write = self._fast_read, self._fast_write
        except (AttributeError, TypeError):  # another pymunk layout: public API
            self.read, self.write = self._public_read, self._public_write

    def _fast_read(self) -> None:
        self._farr_r.num = 0
        self._each(self._cspace, self._get_fn, self._get)

    def _fast_write(self) -> None:
        self._farr_w.num = 0
        self._each(self._cspace, self._set_fn, self._set)
        self._farr_w.num = self._n

    def _public_read(self) -> None:
        self.read_buf.clear()
        pb.get_space_bodies(self.space, pb.BodyFields.POSITION, self.read_buf)

    def _public_write(self) -> None:
        pb.set_space_bodies(self.space, pb.BodyFields.VELOCITY, self.write_buf)


class Physics:
    """The pymunk space of one world, or none without collisions.

    Parameters
    ----------
    radius
        ``(n,)`` robot radii (du).
    arena
        ``(width, height)`` (du).
    depot, depot_radius
        The depot's centre and radius: a static circle.
    box
        Side of a solid object's square (du); ``None``: objects are not bodies.
    collisions
        Whether robots are bodies at all; without, there is no space.
    substeps
        Physics steps per tick (``dt = 1 / substeps``).

    :meth:`build` makes the space; :attr:`vel` (every body's velocity, written by the
    kernel) and :attr:`body_pos` (every body's position after the last step) are the bulk
    buffers. pymunk's batch calls walk every body, static ones included (they come after the
    robots), so both arrays cover them all (zeros for the static bodies). Pickling carries
    the parameters and :attr:`vel` but no space: the owner calls :meth:`build` again
    (:attr:`needs_build`), see :meth:`mrta_env.world.World.__getstate__`.
    """

    def __init__(
        self,
        *,
        radius: np.ndarray,
        arena: tuple[float, float],
        depot: np.ndarray,
        depot_radius: float,
        box: float | None,
        collisions: bool,
        substeps: int,
    ):
        self.radius = np.array(radius, dtype=np.float64)
        self.n = len(self.radius)
        self.width, self.height = arena
        self.depot = depot
        self.depot_radius = depot_radius
        self.box = box
        self.collisions = collisions
        self.substeps = substeps
        self.dt = 1.0 / substeps
        self._substeps = range(substeps)
        self.space: pymunk.Space | None = None
        self.task_bodies: list[pymunk.Body] = []
        self.body_pos = np.zeros(2 * self.n)
        self.vel = np.zeros(2 * self.n)
        self.io: BatchIO | None = None
        self.needs_build = collisions

    def build(self, robot_xy: np.ndarray, task_xy: np.ndarray, keep_velocity: bool) -> None:
        """A fresh space (Chipmunk caches contact impulses between steps) with robot ``i`` at
        ``robot_xy[i]`` and solid object ``k`` at ``task_xy[k]``; ``keep_velocity``: the
        bodies' last velocities stay in :attr:`vel` (else zeros). Without collisions: none."""
        self.needs_build = False
        if not self.collisions:
            return
        vel = self.vel.copy() if keep_velocity else None
        self.task_bodies = []
        space = pymunk.Space()
        space.gravity = (0.0, 0.0)
        # one circle per robot, frictionless and inelastic (pymunk's defaults), added in one
        # call: the bodies in robot order, then their shapes in the same order (Chipmunk
        # numbers shapes in the order they are added; a body's place in the space is its own)
        bodies, shapes = [], []
        Body, Circle = pymunk.Body, pymunk.Circle
        for (x, y), r in zip(robot_xy.tolist(), self.radius.tolist(), strict=True):
            body = Body(1.0, math.inf)
            body.position = (x, y)
            bodies.append(body)
            shapes.append(Circle(body, r))
        space.add(*bodies, *shapes)
        t = WALL
        w, h = self.width, self.height
        for a, b in (((-t, -t), (w + t, -t)), ((w + t, -t), (w + t, h + t))):
            space.add(pymunk.Segment(space.static_body, a, b, t))
        for a, b in (((w + t, h + t), (-t, h + t)), ((-t, h + t), (-t, -t))):
            space.add(pymunk.Segment(space.static_body, a, b, t))
        depot = pymunk.Circle(space.static_body, self.depot_radius, tuple(self.depot))
        space.add(depot)
        if self.box is not None:
            s = self.box
            for k in range(len(task_xy)):
                body = pymunk.Body(body_type=pymunk.Body.STATIC)
                body.position = (task_xy[k, 0], task_xy[k, 1])
                space.add(body, pymunk.Poly.create_box(body, (s, s)))
                self.task_bodies.append(body)
        self.space = space
        self._bind_buffers(space)
        if vel is not None:
            self.vel[:] = vel

    def _bind_buffers(self, space: pymunk.Space) -> None:
        """Bind pymunk batch buffers once per space: every tick pymunk writes the bodies'
        positions into :attr:`body_pos` (a view of the read buffer, whose size never changes,
        so it is never reallocated) and reads velocities from :attr:`vel` (our array)."""
        self._read_buf = pb.Buffer()
        pb.get_space_bodies(space, pb.BodyFields.POSITION, self._read_buf)
        self.body_pos = np.frombuffer(self._read_buf.float_buf(), dtype=np.float64)
        self.vel = np.zeros(len(self.body_pos))
        self._write_buf = pb.Buffer()
        self._write_buf.set_float_buf(self.vel)
        self.io = BatchIO(space, self._read_buf, self._write_buf)
        self.step = self._bound_step()

    def _bound_step(self):
        """:meth:`step` for this space with everything it touches bound once (it runs every
        tick, and at 10 robots its attribute look-ups weigh against the physics itself): the
        velocities in, ``substeps`` calls of ``space.step``, the positions out, as
        :meth:`step` does them."""
        io, space, dt, substeps = self.io, self.space, self.dt, self._substeps
        assert io is not None and space is not None, "_bound_step() before build()"
        space_step = space.step
        write, read = io.write, io.read
        if write == io._fast_write and read == io._fast_read:
            each, cspace = io._each, io._cspace
            set_fn, set_, farr_w, n = io._set_fn, io._set, io._farr_w, io._n
            get_fn, get, farr_r = io._get_fn, io._get, io._farr_r

            def step(timer=None) -> int:
                farr_w.num = 0
                each(cspace, set_fn, set_)
                farr_w.num = n
                spent = 0
                if timer is None:
                    for _ in substeps:
                        space_step(dt)
                else:
                    t0 = timer()
                    for _ in substeps:
                        space_step(dt)
                    spent = timer() - t0
                farr_r.num = 0
                each(cspace, get_fn, get)
                return spent

        else:

            def step(timer=None) -> int:
                write()
                spent = 0
                if timer is None:
                    for _ in substeps:
                        space_step(dt)
                else:
                    t0 = timer()
                    for _ in substeps:
                        space_step(dt)
                    spent = timer() - t0
                read()
                return spent

        step.__doc__ = Physics.step.__doc__
        return step

    def step(self, timer=None) -> int:
        """One tick of physics: the velocities in, ``substeps`` steps, the positions out.
        With ``timer`` (e.g. ``time.perf_counter_ns``) returns the time spent in
        ``space.step`` (the physics floor), else 0. (A built space replaces this method by
        the same steps bound to it, :meth:`_bound_step`.)"""
        io, space, dt = self.io, self.space, self.dt
        assert io is not None and space is not None, "step() before build()"
        io.write()
        spent = 0
        if timer is None:
            for _ in self._substeps:
                space.step(dt)
        else:
            t0 = timer()
            for _ in self._substeps:
                space.step(dt)
            spent = timer() - t0
        io.read()
        return spent

    def move_task(self, k: int, position: np.ndarray) -> None:
        """Move solid object ``k`` (respawned) to ``position``."""
        if self.task_bodies and self.space is not None:
            body = self.task_bodies[k]
            body.position = tuple(position)
            self.space.reindex_shapes_for_body(body)

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        if self.space is not None:
            for key in ("space", "task_bodies", "_read_buf", "_write_buf", "io", "body_pos"):
                del state[key]  # body_pos: a view of the space's buffer, rebuilt with it
            state.pop("step", None)  # bound to the space (_bound_step)
            state.update(space=None, task_bodies=[], io=None, needs_build=True)
        return state
