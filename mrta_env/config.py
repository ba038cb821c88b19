"""Scenario and experiment configuration: pydantic schemas, YAML loading and dotted overrides.

A scenario is the whole description of one world (arena, depot, robots, tasks, behaviour) and of
the env built on it (step mode, observation layout, reward). Every key is validated before
anything runs; a bad file or override raises one :class:`ConfigError` whose lines each name the
dotted key, the value given and what is allowed.

>>> cfg = load_scenario("deadline", {"tasks.deadline": 900})
>>> cfg.tasks.deadline
900
"""

from __future__ import annotations

import copy
import itertools
import math
import reprlib
import types
from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any, Literal, Union, get_args, get_origin

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

__all__ = [
    "ConfigError",
    "ScenarioConfig",
    "ExperimentConfig",
    "PolicySpec",
    "load_scenario",
    "load_experiment",
    "apply_overrides",
    "validate",
    "read_yaml",
    "preset_names",
    "experiment_names",
    "CONFIG_DIR",
]

#: Folder holding the shipped presets (``scenarios/``), experiments and fitted models.
CONFIG_DIR = Path(__file__).resolve().parent.parent / "configs"


class ConfigError(ValueError):
    """A scenario, experiment or override was refused; ``errors`` lists ``(key, value, why)``."""

    def __init__(self, source: str, errors: list[tuple[str, Any, str]]):
        self.source = source
        self.errors = errors
        lines = [f"invalid {source}:"]
        for key, value, why in errors:
            shown = "" if value is _MISSING else f" = {value!r}"
            lines.append(f"  {key or '<top level>'}{shown}: {why}")
        super().__init__("\n".join(lines))


_MISSING = object()


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


PosFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
Point = tuple[
    Annotated[float, Field(allow_inf_nan=False)], Annotated[float, Field(allow_inf_nan=False)]
]
Priority = Annotated[int, Field(ge=1, le=5)]


class DepotConfig(_Strict):
    """The delivery point: a static circle."""

    position: Point = (560.0, 200.0)
    radius: PosFloat = 20.0


class WorldConfig(_Strict):
    """Arena, physics and sensing."""

    arena: tuple[PosFloat, PosFloat] = (600.0, 400.0)
    ticks: Annotated[int, Field(gt=0)] = 35000
    substeps: Annotated[int, Field(ge=1, le=64)] = 4
    collisions: bool = True
    depot: DepotConfig = DepotConfig()
    known_tasks: bool = True
    sensor_range: PosFloat = 60.0
    comm_range: Annotated[float, Field(ge=0, allow_inf_nan=False)] | None = Field(
        None, description="a distance >= 0, or null (perfect communication)"
    )
    reach: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 2.0
    """How far (du) beyond touching a robot may be from an object or the depot to load/unload."""

    @model_validator(mode="after")
    def _depot_inside(self) -> WorldConfig:
        # checked here, not in ScenarioConfig, so it is reported along with other keys' errors
        w, h = self.arena
        (dx, dy), r = self.depot.position, self.depot.radius
        if not (r <= dx <= w - r and r <= dy <= h - r):
            raise _GeometryErrors(
                [
                    (
                        "world.depot.position",
                        [dx, dy],
                        f"the depot (radius {r:g}) must lie inside the arena [0, {w:g}] x [0, {h:g}]",
                    )
                ]
            )
        return self


class BehaviourConfig(_Strict):
    """Gains of the motor schemas (Arkin): summed, then clipped to the robot's speed."""

    goal_gain: Annotated[float, Field(ge=0)] = 1.0
    avoid_robot_gain: Annotated[float, Field(ge=0)] = 2.0
    avoid_robot_range: Annotated[float, Field(gt=0)] = 3.0
    """Robot-avoidance range, in multiples of the robot radius."""
    avoid_static_gain: Annotated[float, Field(ge=0)] = 1.0
    avoid_static_range: Annotated[float, Field(ge=0)] = 10.0
    """Distance (du) from a wall or a non-goal object at which avoid-static starts."""
    noise_gain: Annotated[float, Field(ge=0)] = 0.1
    noise_period: Annotated[int, Field(ge=1)] = 10
    """Ticks between renewals of the persistent noise vector."""


class RobotGroup(_Strict):
    """A group of identical robots; the team is the groups expanded in order."""

    count: Annotated[int, Field(ge=1, le=5000)]
    load_capacity: Annotated[int, Field(ge=1)] = 2
    speed: PosFloat = 3.0
    radius: PosFloat = 5.0


class UniformSpawn(_Strict):
    mode: Literal["uniform"] = "uniform"
    depot_distance: tuple[PosFloat, PosFloat] | None = Field(
        None,
        description="[low, high] (du, low <= high): only positions this far from the depot's "
        "centre, or null (anywhere in the arena)",
    )
    """Keep objects inside a band of distances from the depot (e.g. paper 1 §5.1's 138..399)."""


class RingSpawn(_Strict):
    mode: Literal["ring"]
    distance: PosFloat


class FixedSpawn(_Strict):
    mode: Literal["fixed"]
    positions: Annotated[list[Point], Field(min_length=1)]


Spawn = Annotated[UniformSpawn | RingSpawn | FixedSpawn, Field(discriminator="mode")]


class TasksConfig(_Strict):
    """The objects present at once and how they appear."""

    kind: Literal["transport", "visit"] = "transport"
    count: Annotated[int, Field(ge=1, le=1000)] = 3
    weight: (
        Annotated[int, Field(ge=1)]
        | tuple[Annotated[int, Field(ge=1)], Annotated[int, Field(ge=1)]]
    ) = Field(
        40,
        description="a whole number >= 1, or [low, high] (drawn uniformly) with 1 <= low <= high",
    )
    deadline: Annotated[int, Field(gt=0)] | None = Field(
        1200, description="a whole number of ticks > 0, or null (no deadline)"
    )
    priority: Priority | Annotated[list[Priority], Field(min_length=1)] = Field(
        1, description="an integer 1..5, or a non-empty list of them (assigned in order)"
    )
    spawn: Spawn = UniformSpawn()
    respawn: bool = True
    size: PosFloat = 6.0
    """Half side (du) of a transport object's square."""

    @model_validator(mode="after")
    def _weight_range(self) -> TasksConfig:
        if isinstance(self.weight, tuple) and self.weight[0] > self.weight[1]:
            raise _GeometryErrors(
                [("tasks.weight", list(self.weight), "[low, high] needs low <= high")]
            )
        return self


class RewardConfig(_Strict):
    """Weights of the shared team reward's terms (see the env docstring)."""

    weight: float = 1.0
    on_time_bonus: float = 10.0
    late_penalty: float = 0.0
    distance: float = 0.0


class EnvConfig(_Strict):
    """How the PettingZoo env exposes the world (see :mod:`mrta_env.env`)."""

    step_mode: Literal["event", "tick"] = "event"
    decision_interval: Annotated[int, Field(ge=1)] = 50
    observation: Literal["dict", "flat"] = "dict"
    strict_actions: bool = False
    nearby_robots: Annotated[int, Field(ge=0, le=64)] = 0
    """How many nearest robots each observation lists (relative position, load)."""
    reward: RewardConfig = RewardConfig()


class ScenarioConfig(_Strict):
    """One world and its env. Build it with :func:`load_scenario`."""

    name: str = "custom"
    description: str = ""
    world: WorldConfig = WorldConfig()
    robots: Annotated[list[RobotGroup], Field(min_length=1)] = [RobotGroup(count=10)]
    tasks: TasksConfig = TasksConfig()
    env: EnvConfig = EnvConfig()
    behaviour: BehaviourConfig = BehaviourConfig()

    @property
    def n_robots(self) -> int:
        return sum(g.count for g in self.robots)

    @model_validator(mode="after")
    def _geometry(self) -> ScenarioConfig:
        errors: list[tuple[str, Any, str]] = []
        w, h = self.world.arena
        dx, dy = self.world.depot.position
        r = self.world.depot.radius
        margin = self.tasks.size
        spawn = self.tasks.spawn
        if isinstance(spawn, FixedSpawn):
            for i, (x, y) in enumerate(spawn.positions):
                if not (margin <= x <= w - margin and margin <= y <= h - margin):
                    errors.append(
                        (
                            f"tasks.spawn.positions.{i}",
                            [x, y],
                            f"must lie inside the arena [{margin:g}, {w - margin:g}] x "
                            f"[{margin:g}, {h - margin:g}] (object half size {margin:g})",
                        )
                    )
        elif isinstance(spawn, UniformSpawn) and spawn.depot_distance is not None:
            low, high = spawn.depot_distance
            far = max(
                math.hypot(cx - dx, cy - dy)
                for cx in (margin, w - margin)
                for cy in (margin, h - margin)
            )
            if low > high or low > far:
                errors.append(
                    (
                        "tasks.spawn.depot_distance",
                        [low, high],
                        f"needs low <= high and low <= {far:.1f} (the farthest point of the "
                        "arena from the depot)",
                    )
                )
        elif isinstance(spawn, RingSpawn):
            far = max(
                math.hypot(cx - dx, cy - dy)
                for cx in (margin, w - margin)
                for cy in (margin, h - margin)
            )
            if spawn.distance > far or spawn.distance < r + margin:
                errors.append(
                    (
                        "tasks.spawn.distance",
                        spawn.distance,
                        f"a ring around the depot must fit in the arena: allowed "
                        f"{r + margin:g} .. {far:.1f}",
                    )
                )
        if self.world.collisions:
            # two robots closing head-on must not cover more than half a radius per physics
            # substep, or contacts are found too late (deep overlaps, tunnelling)
            # (a fast robot meets the smallest one: the fastest speed against the smallest radius)
            need = math.ceil(
                4 * max(g.speed for g in self.robots) / min(g.radius for g in self.robots)
            )
            if self.world.substeps < need:
                errors.append(
                    (
                        "world.substeps",
                        self.world.substeps,
                        f"robots moving {max(g.speed for g in self.robots):g} du/tick with radius "
                        f"{min(g.radius for g in self.robots):g} need at least {need} substeps "
                        "(robots closing head-on cover at most half a radius per substep)",
                    )
                )
            area = sum(g.count * math.pi * g.radius**2 for g in self.robots)
            if area > 0.3 * w * h:
                errors.append(
                    (
                        "robots",
                        self.n_robots,
                        f"the robots cover {area / (w * h):.0%} of the arena; at most 30%",
                    )
                )
        size = self.tasks.size
        if 4 * size > min(w, h):
            errors.append(
                (
                    "tasks.size",
                    size,
                    f"objects (side {2 * size:g}) must fit the arena {w:g} x {h:g}: at most "
                    f"{min(w, h) / 4:g} (a quarter of its shorter side)",
                )
            )
        if self.n_robots > 5000:
            errors.append(("robots", self.n_robots, "at most 5000 robots in all"))
        if errors:
            raise _GeometryErrors(errors)
        return self


class _GeometryErrors(ValueError):
    def __init__(self, errors: list[tuple[str, Any, str]]):
        self.errors = errors
        super().__init__("; ".join(f"{k}: {why}" for k, _, why in errors))


# --------------------------------------------------------------------------- experiments


class PolicySpec(BaseModel):
    """A policy of an experiment: a registered baseline name and its parameters."""

    model_config = ConfigDict(extra="allow", frozen=True)
    name: str

    @property
    def params(self) -> dict[str, Any]:
        return dict(self.model_extra or {})


class ExperimentConfig(_Strict):
    """A sweep: a scenario, a grid of dotted overrides, policies and seeds."""

    name: str
    description: str = ""
    scenario: str
    set: dict[str, Any] = {}
    """Dotted overrides applied to the scenario before the grid."""
    grid: dict[str, Annotated[list[Any], Field(min_length=1)]] = {}
    points: list[dict[str, Any]] = []
    """Explicit points (dotted overrides that vary together, e.g. robots and tasks), each
    crossed with the grid."""
    policies: Annotated[list[PolicySpec], Field(min_length=1)]
    seeds: Annotated[list[int], Field(min_length=1)]

    def grid_points(self) -> list[dict[str, Any]]:
        """Every point × every combination of the grid, as dotted overrides (one empty dict
        when there is neither)."""
        keys = list(self.grid)
        product = [
            dict(zip(keys, combo, strict=True)) for combo in itertools.product(*self.grid.values())
        ]
        if not self.points:
            return product
        return [{**p, **g} for p in self.points for g in product]


# --------------------------------------------------------------------------- loading


def preset_names() -> list[str]:
    """Names of the shipped scenario presets (``configs/scenarios/*.yaml``)."""
    return sorted(p.stem for p in (CONFIG_DIR / "scenarios").glob("*.yaml"))


def experiment_names() -> list[str]:
    """Names of the shipped experiments (``configs/experiments/*.yaml``)."""
    return sorted(p.stem for p in (CONFIG_DIR / "experiments").glob("*.yaml"))


def read_yaml(path: Path, what: str) -> dict[str, Any]:
    try:
        text = path.read_text()
    except OSError as exc:
        raise ConfigError(
            what, [(what, str(path), f"cannot read the file: {exc.strerror}")]
        ) from None
    except UnicodeDecodeError:
        raise ConfigError(
            what, [(what, str(path), "cannot read the file: it is not UTF-8 text")]
        ) from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        context, start = getattr(exc, "context", None), getattr(exc, "context_mark", None)
        if context and start and mark and start.line != mark.line:  # e.g. an unclosed '['
            problem += f" ({context} started at line {start.line + 1}, column {start.column + 1})"
        raise ConfigError(
            f"{what} {path}", [("", _MISSING, f"YAML syntax error at {where}{problem}")]
        ) from None
    if data is None:
        raise ConfigError(f"{what} {path}", [("", _MISSING, "the file is empty")])
    if not isinstance(data, dict):
        raise ConfigError(
            f"{what} {path}", [("", type(data).__name__, "the file must hold a mapping of keys")]
        )
    return data


def _resolve(source: str | Path, folder: str, names: list[str], what: str) -> tuple[dict, str]:
    path = Path(source)
    if path.suffix in (".yaml", ".yml") or path.is_file():
        return read_yaml(path, what), f"{what} {path}"
    preset = CONFIG_DIR / folder / f"{source}.yaml"
    if preset.exists():
        return read_yaml(preset, what), f"{what} '{source}'"
    raise ConfigError(
        what, [(what, str(source), f"no such file or preset; presets: {', '.join(names)}")]
    )


def apply_overrides(data: Mapping[str, Any], overrides: Mapping[str, Any] | None) -> dict[str, Any]:
    """Return a deep copy of ``data`` with dotted overrides applied.

    ``{"tasks.deadline": 900}`` sets one leaf, ``{"robots.0.count": 4}`` indexes a list, and
    ``{"tasks.spawn": {...}}`` or ``{"robots": [...]}`` replaces a whole subtree. A key that
    crosses a value that is neither a mapping nor a list raises :class:`ConfigError`.
    """
    out = copy.deepcopy(dict(data))
    for dotted, value in (overrides or {}).items():
        parts = str(dotted).split(".")
        node: Any = out
        for i, part in enumerate(parts):
            last = i == len(parts) - 1
            where = ".".join(parts[:i])
            if isinstance(node, list):
                if not (part.isdigit() and int(part) < len(node)):
                    raise ConfigError(
                        "override",
                        [
                            (
                                dotted,
                                value,
                                f"'{where}' is a list of {len(node)}; use an index "
                                f"0..{len(node) - 1}"
                                if node
                                else f"'{where}' is an empty list",
                            )
                        ],
                    )
                key: Any = int(part)
            elif isinstance(node, dict):
                key = part
                if not last and node.get(key) is None:
                    node[key] = {}
            else:
                raise ConfigError(
                    "override",
                    [
                        (
                            dotted,
                            value,
                            f"'{where}' is {reprlib.repr(node)}, not a mapping of keys or a list",
                        )
                    ],
                )
            if last:
                node[key] = copy.deepcopy(value)
            else:
                if isinstance(node[key], tuple):  # e.g. from a dumped config: index it like a list
                    node[key] = list(node[key])
                node = node[key]
    return out


def _strip(t: Any) -> Any:
    """``Annotated[X, ...]`` -> ``X`` and ``X | None`` -> ``X`` (pydantic tags neither in locations)."""
    while True:
        if get_origin(t) is Annotated:
            t = get_args(t)[0]
        elif _is_union(t) and len([a for a in get_args(t) if a is not type(None)]) == 1:
            t = next(a for a in get_args(t) if a is not type(None))
        else:
            return t


def _is_union(t: Any) -> bool:
    return get_origin(t) in (Union, types.UnionType)


def _is_model(t: Any) -> bool:
    return isinstance(t, type) and issubclass(t, BaseModel)


def _branch(union: Any, tag: Any) -> Any:
    """The member of ``union`` that pydantic names ``tag`` in an error location (or None)."""
    for member in get_args(union):
        s = _strip(member)
        if _is_model(s):
            mode = s.model_fields.get("mode")
            if mode is not None and tag in get_args(_strip(mode.annotation)):
                return s
        elif isinstance(tag, str):
            name = getattr(get_origin(s) or s, "__name__", "")
            if name and tag.split("[")[0] in (name, f"constrained-{name}"):
                return member
    return None


class _Where:
    """An error location walked along the schema: the user's key and what the schema has there."""

    def __init__(self, model: type[BaseModel], loc: tuple):
        self.parts: list[Any] = []
        self.field: Any = None  # FieldInfo of the last model field on the way
        self.field_depth = -1  # len(parts) just after that field
        self.via_union = False  # a union member tag followed that field
        t: Any = model
        for part in loc:
            t = _strip(t) if t is not None else None
            if t is not None and _is_union(t):
                t = _branch(t, part)
                self.via_union = self.via_union or len(self.parts) == self.field_depth
                continue
            self.parts.append(part)
            if _is_model(t) and isinstance(part, str) and part in t.model_fields:
                self.field = t.model_fields[part]
                self.field_depth, self.via_union = len(self.parts), False
                t = self.field.annotation
            elif get_origin(t) is list and isinstance(part, int):
                t = get_args(t)[0]
            elif get_origin(t) is tuple and isinstance(part, int) and part < len(get_args(t)):
                t = get_args(t)[part]
            else:
                t = None
        self.type = _strip(t) if t is not None else None

    @property
    def key(self) -> str:
        return ".".join(str(p) for p in self.parts)

    def allowed(self) -> str:
        """What may be written here when a mapping is expected ('' if unknown)."""
        if _is_model(self.type):
            keys = ", ".join(sorted(self.type.model_fields))
            extra = self.type.model_config.get("extra") != "forbid"
            return f"keys: {keys} and parameters" if extra else f"allowed keys: {keys}"
        if self.type is not None and _is_union(self.type):
            modes = [
                m
                for member in get_args(self.type)
                if _is_model(_strip(member)) and "mode" in _strip(member).model_fields
                for m in get_args(_strip(_strip(member).model_fields["mode"].annotation))
            ]
            if modes:
                return f"mode: {', '.join(modes)}"
        return ""


#: pydantic error types meaning "the value has the wrong type" (not "out of range")
_TYPE_ERRORS = ("_type", "_parsing", "_from_float", "literal_error")


def _from_validation(err: ValidationError, model: type[BaseModel], source: str) -> ConfigError:
    errors: list[tuple[str, Any, str]] = []
    for e in err.errors():
        ctx_err = (e.get("ctx") or {}).get("error")
        if isinstance(ctx_err, _GeometryErrors):
            errors.extend(ctx_err.errors)
            continue
        kind = e["type"]
        where = _Where(model, tuple(e["loc"]))
        key = where.key
        msg = e["msg"].removeprefix("Value error, ")
        msg = msg.replace("a valid tuple", "a list").replace("Tuple should", "List should")
        value = e.get("input", _MISSING)
        described = where.field is not None and where.field.description
        if kind == "extra_forbidden":
            allowed = _Where(model, tuple(e["loc"])[:-1]).allowed()
            msg = "unknown key" + (f"; {allowed}" if allowed else "")
        elif kind == "missing" and where.parts and isinstance(where.parts[-1], int):
            n = len(get_args(_Where(model, tuple(e["loc"])[:-1]).type)) or where.parts[-1] + 1
            key = ".".join(str(p) for p in where.parts[:-1])
            msg = f"needs exactly {n} items, got {len(value) if isinstance(value, list) else '?'}"
        elif kind == "missing":
            value = _MISSING
            msg = "required key is missing"
        elif kind == "union_tag_invalid":
            msg = f"unknown mode; allowed: {e['ctx']['expected_tags'].replace(chr(39), '')}"
            value = value.get("mode", value) if isinstance(value, dict) else value
            key = f"{key}.mode"
        elif kind == "union_tag_not_found":
            value = _MISSING
            key = f"{key}.mode"
            msg = f"required key is missing; allowed: {where.allowed().removeprefix('mode: ')}"
        elif (
            described
            and len(where.parts) == where.field_depth
            and (where.via_union or kind.endswith(_TYPE_ERRORS))
        ):
            msg = f"must be {where.field.description}"
        elif kind in ("model_type", "model_attributes_type", "dict_type"):
            allowed = where.allowed()
            msg = "must be a mapping of keys" + (f"; {allowed}" if allowed else "")
        errors.append((key, value, msg))
    # a value failing every branch of a union (int | list) is reported by its deepest error, and
    # once; distinct errors about one key (e.g. two cross-field checks on `robots`) are all kept
    keys = [k for k, _, _ in errors]
    unique = [
        (k, v, m)
        for i, (k, v, m) in enumerate(errors)
        if not any(o.startswith(k + ".") for o in keys)
        and not any(k == k2 and m == m2 for k2, _, m2 in errors[:i])
    ]
    return ConfigError(source, unique)


def validate(model: type[BaseModel], data: Mapping[str, Any], source: str) -> Any:
    """Validate ``data`` against any pydantic ``model``; errors become one :class:`ConfigError`
    naming each dotted key, its value and what is allowed (shared by model and result files)."""
    try:
        return model.model_validate(data)
    except ValidationError as err:
        raise _from_validation(err, model, source) from None


def load_scenario(
    scenario: str | Path | ScenarioConfig | Mapping[str, Any] = "deadline",
    overrides: Mapping[str, Any] | None = None,
) -> ScenarioConfig:
    """Build a validated :class:`ScenarioConfig`.

    Parameters
    ----------
    scenario
        A preset name (see :func:`preset_names`), a YAML path, a mapping, or a config object.
    overrides
        Dotted keys applied before validation, e.g. ``{"tasks.deadline": 900}``.
    """
    if isinstance(scenario, ScenarioConfig):
        data, source = scenario.model_dump(mode="json"), f"scenario '{scenario.name}'"
    elif isinstance(scenario, Mapping):
        data, source = dict(scenario), "scenario"
    else:
        data, source = _resolve(scenario, "scenarios", preset_names(), "scenario")
    if overrides:
        source += " with overrides"
    return validate(ScenarioConfig, apply_overrides(data, overrides), source)


def load_experiment(experiment: str | Path | Mapping[str, Any]) -> ExperimentConfig:
    """Build a validated :class:`ExperimentConfig`; every grid point must give a valid scenario."""
    if isinstance(experiment, Mapping):
        data, source = dict(experiment), "experiment"
    else:
        data, source = _resolve(experiment, "experiments", experiment_names(), "experiment")
    exp = validate(ExperimentConfig, data, source)
    try:
        plain = load_scenario(exp.scenario)
    except ConfigError as err:
        raise ConfigError(source, _blame(err, {}, "scenario", exp.scenario)) from None
    try:
        base = load_scenario(plain, exp.set)
    except ConfigError as err:
        raise ConfigError(source, _blame(err, exp.set, "set", exp.set)) from None
    errors: list[tuple[str, Any, str]] = []
    for i, point in enumerate(exp.points or [{}]):
        try:
            at_point = load_scenario(base, point)
        except ConfigError as err:
            errors += [e for e in _blame(err, point, f"points.{i}", point) if e not in errors]
            continue
        for combo in ExperimentConfig.grid_points(exp.model_copy(update={"points": []})):
            try:
                load_scenario(at_point, combo)
            except ConfigError as err:
                errors += [e for e in _blame(err, combo, "grid", combo) if e not in errors]
    if errors:
        raise ConfigError(source, errors)
    return exp


def _blame(
    err: ConfigError, overrides: Mapping[str, Any], prefix: str, value: Any
) -> list[tuple[str, Any, str]]:
    """Re-key a scenario's errors under the experiment key that caused them: ``<prefix>.<key>``
    for the override the error is about, else ``prefix`` itself with ``value``."""
    out = []
    for key, val, why in err.errors:
        related = [
            k for k in overrides if key == k or key.startswith(f"{k}.") or k.startswith(f"{key}.")
        ]
        if not related and len(overrides) == 1:
            related = list(overrides)  # e.g. a grid over world.arena that leaves the depot outside
        detail = f"{key or '<top level>'}{'' if val is _MISSING else f' = {val!r}'}: {why}"
        if related:
            k = max(related, key=len)
            out.append((f"{prefix}.{k}", overrides[k], why if key == k else detail))
        else:
            out.append((prefix, value, why if key == prefix else detail))
    return out
