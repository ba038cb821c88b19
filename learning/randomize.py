"""Training across conditions (``mrta train --randomize KEY=LOW:HIGH``): each training episode
is built with its own scenario values, drawn from the episode seed.

A randomized key is a dotted scenario key, as ``--set`` takes it, with one of two rules:

``KEY=LOW:HIGH``
    a value in ``[LOW, HIGH]``: an integer drawn uniformly from ``LOW .. HIGH`` (both ends
    included) when the key holds an integer (``tasks.deadline``, ``robots.0.count``), else a
    real number drawn uniformly from ``[LOW, HIGH)``; recorded as ``{rule: integer | uniform,
    low, high}``.
``KEY=V1,V2,...``
    one of the values, each equally likely; recorded as ``{rule: choice, values: [...]}``.

The draws come from the episode's own stream ``randomize`` (:mod:`mrta_env.streams`), one
sub-stream per key (:func:`key_id`): ``SeedSequence(episode_seed, spawn_key=(5, key_id))``. They
depend on the episode seed alone: not on the world's streams, the policy, the other keys or
their order, so two runs with the same seed train on the same sequence of conditions. The
world knows nothing of this: :class:`RandomizedEnv` builds the episode's env from the scenario
with the drawn values as overrides at each ``reset`` and plays it.

Everything is checked by :func:`check_randomize` before anything runs, with one
:class:`~mrta_env.config_errors.ConfigError` naming the option, the key, the value and what is
allowed: an unknown key, a malformed range, ``LOW > HIGH``, non-integer ends for an integer
key, a value the scenario schema refuses at either end (each key alone, and all keys at their
low and at their high ends together), a key that ``--set`` also fixes, and a key that cannot
vary per episode because it changes the learner's observation or action space (``tasks.count``,
``env.nearby_robots``, ``env.observation``, ...: a vector env's spaces are fixed).

Team sizes (docs/learning.md, "Training across conditions"): a key that changes the robot
count is played **padded to the largest team**: every episode's env has the drawn count of
robots and the wrapper always shows the largest count of agents; the agents beyond the drawn
team are absent robots: an all-zero observation, a reward of 0, an empty ``keep`` as the only
valid action in task mode (``action_masks``), their actions ignored, ``infos[agent]["padded"]``
true. A set network (``--net set``) is shared over robots and reads no robot count off its input
size, so the padded rows only cost compute; an MLP model is tied to one team size
(``learned``'s shape check), so :func:`check_randomize` refuses a varying team without
``net="set"``.

>>> r = Randomization({"tasks.deadline": {"rule": "integer", "low": 600, "high": 1500}})
>>> r.draw(7) == r.draw(7), 600 <= r.draw(7)["tasks.deadline"] <= 1500
(True, True)
"""

from __future__ import annotations

import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from gymnasium.utils import seeding
from pettingzoo import ParallelEnv

from mrta_env.actions import KEEP
from mrta_env.config import load_scenario
from mrta_env.config_errors import ConfigError, shown
from mrta_env.environment import AgentKeyError
from mrta_env.streams import EpisodeStreams, seed_from
from mrta_env.yaml_input import parse_yaml_value

__all__ = [
    "OPTION",
    "RULE",
    "RULES",
    "MAX_VALUES",
    "Randomization",
    "RandomizedEnv",
    "check_randomize",
    "key_id",
    "parse_randomize",
    "randomized_env",
]

#: the option the errors name
OPTION = "--randomize"
#: the rule, as config.yaml records it
RULE = (
    "each episode draws every key from its own stream of the episode seed "
    "(mrta_env.streams: randomize, then crc32 of the key): rule integer = uniform over "
    "LOW..HIGH inclusive, uniform = uniform in [LOW, HIGH), choice = one of the values; a "
    "varying team is padded to the largest (absent robots: zero observation, reward 0, keep "
    "only)"
)
#: the rules an entry may name
RULES = ("integer", "uniform", "choice")
#: the most values ``KEY=V1,V2,...`` may list
MAX_VALUES = 1000


def key_id(key: str) -> int:
    """The sub-stream of ``key`` in the episode's ``randomize`` stream: CRC-32 of its UTF-8
    text (part of the reproducibility contract: never changed)."""
    return zlib.crc32(key.encode("utf-8"))


def _refuse(key: str, value: Any, why: str) -> ConfigError:
    return ConfigError(f"{OPTION} (training across conditions)", [(key, value, why)])


# --------------------------------------------------------------------------- parsing


def parse_randomize(items: Sequence[str]) -> dict[str, str]:
    """``--randomize KEY=SPEC`` items as ``{KEY: SPEC}`` (the specs are read by
    :func:`check_randomize`); a malformed item or a key given twice is one
    :class:`ConfigError`."""
    out: dict[str, str] = {}
    for item in items:
        key, eq, spec = str(item).partition("=")
        key = key.strip()
        if not eq or not key:
            raise _refuse(
                key or "?", item, "expected KEY=LOW:HIGH or KEY=V1,V2,..., e.g. "
                "tasks.deadline=600:1500",
            )  # fmt: skip
        if key in out:
            raise _refuse(key, spec, f"given twice ({out[key]!r} and {spec.strip()!r}); once")
        out[key] = spec.strip()
    return out


def _yaml(text: str, key: str) -> Any:
    try:
        return parse_yaml_value(text.strip(), key, f"{OPTION} value")
    except ConfigError as exc:
        raise _refuse(key, text, exc.errors[0][2] if exc.errors else str(exc)) from None


def _raw_entry(key: str, spec: Any) -> dict[str, Any]:
    """``spec`` as ``{"low", "high"}`` or ``{"values"}``, its values parsed, not yet typed."""
    if isinstance(spec, Mapping):
        given = dict(spec)
        rule = given.pop("rule", None)
        if rule is not None and rule not in RULES:
            raise _refuse(key, spec, f"rule {rule!r}; allowed: {', '.join(RULES)}")
        if set(given) == {"low", "high"} or set(given) == {"values"}:
            spec = given
        else:
            raise _refuse(key, spec, "a mapping needs low and high, or values")
        if "values" in spec and not isinstance(spec["values"], (list, tuple)):
            raise _refuse(key, spec, "values must be a list")
        raw = {k: (list(v) if k == "values" else v) for k, v in spec.items()}
        return {**raw, **({"rule": rule} if rule is not None else {})}
    if isinstance(spec, (list, tuple)):
        return {"values": list(spec)}
    if not isinstance(spec, str):
        raise _refuse(key, spec, "expected LOW:HIGH or V1,V2,... (e.g. 600:1500)")
    text = spec.strip()
    if ":" in text and "," not in text:
        parts = text.split(":")
        if len(parts) != 2 or not all(p.strip() for p in parts):
            raise _refuse(key, spec, "expected LOW:HIGH, e.g. 600:1500")
        return {"low": _yaml(parts[0], key), "high": _yaml(parts[1], key)}
    if "," in text:
        parts = text.split(",")
        if not all(p.strip() for p in parts):
            raise _refuse(key, spec, "expected V1,V2,... with no empty value")
        return {"values": [_yaml(p, key) for p in parts]}
    raise _refuse(key, spec, "expected LOW:HIGH (a range) or V1,V2,... (a list of values)")


def _is_int(v: Any) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, (bool, np.bool_))


def _is_number(v: Any) -> bool:
    return _is_int(v) or (isinstance(v, (float, np.floating)) and np.isfinite(v))


_ABSENT = object()


def _lookup(tree: Any, key: str) -> Any:
    """The value at dotted ``key`` of a dumped config, or :data:`_ABSENT`."""
    node = tree
    for part in key.split("."):
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return _ABSENT
    return node


def _typed_entry(key: str, spec: Any, raw: dict[str, Any], current: Any) -> dict[str, Any]:
    """The recorded entry: the rule and its typed values; the range rules checked, and a rule
    given (a mapping's ``rule``) the one the key takes."""
    raw = dict(raw)
    given = raw.pop("rule", None)
    entry = _derived_entry(key, spec, raw, current)
    if given is not None and given != entry["rule"]:
        raise _refuse(key, spec, f"rule {given!r} given; this key and range take {entry['rule']!r}")
    return entry


def _derived_entry(key: str, spec: Any, raw: dict[str, Any], current: Any) -> dict[str, Any]:
    if "values" in raw:
        values = raw["values"]
        if not values:
            raise _refuse(key, spec, "an empty list; give at least one value")
        if len(values) > MAX_VALUES:
            raise _refuse(key, spec, f"{len(values)} values; at most {MAX_VALUES}")
        return {"rule": "choice", "values": [v.item() if isinstance(v, np.generic) else v
                                             for v in values]}  # fmt: skip
    low, high = raw["low"], raw["high"]
    if _is_int(current) or (current is None and _is_int(low) and _is_int(high)):
        if not (_is_int(low) and _is_int(high)):
            raise _refuse(
                key, spec, f"an integer key: LOW and HIGH must be integers (got {shown(low)} "
                f"and {shown(high)})",
            )  # fmt: skip
        rule, low, high = "integer", int(low), int(high)
    elif isinstance(current, (float, np.floating)) or current is None:
        if not (_is_number(low) and _is_number(high)):
            raise _refuse(
                key, spec, f"LOW and HIGH must be finite numbers (got {shown(low)} and "
                f"{shown(high)})",
            )  # fmt: skip
        rule, low, high = "uniform", float(low), float(high)
    else:
        raise _refuse(
            key, spec, f"a range needs a number key; {key} holds {shown(current)} "
            f"({type(current).__name__}): give a list of values instead (KEY=V1,V2,...)",
        )  # fmt: skip
    if low > high:
        raise _refuse(key, spec, f"LOW {low} > HIGH {high}; LOW must be at most HIGH")
    return {"rule": rule, "low": low, "high": high}


def _ends(entry: Mapping[str, Any]) -> list[Any]:
    """The values a check tries: both ends of a range, every value of a list."""
    if entry["rule"] == "choice":
        return list(entry["values"])
    return [entry["low"], entry["high"]] if entry["low"] != entry["high"] else [entry["low"]]


def _draw(entry: Mapping[str, Any], rng: np.random.Generator) -> Any:
    if entry["rule"] == "integer":
        return int(rng.integers(entry["low"], entry["high"], endpoint=True))
    if entry["rule"] == "uniform":
        return float(rng.uniform(entry["low"], entry["high"]))
    values = entry["values"]
    return values[int(rng.integers(len(values)))]


# --------------------------------------------------------------------------- the draws


@dataclass(frozen=True)
class Randomization:
    """The checked ranges (``entries``: ``{key: {"rule", ...}}``, what run.yaml records) and
    the padded team size (``max_robots``; None when the team size does not vary)."""

    entries: Mapping[str, Mapping[str, Any]]
    max_robots: int | None = None
    min_robots: int | None = field(default=None, compare=False)

    def draw(self, episode_seed: int) -> dict[str, Any]:
        """The scenario values of the episode of ``episode_seed`` (module docstring)."""
        streams = EpisodeStreams(episode_seed)
        return {k: _draw(e, streams.randomize(key_id(k))) for k, e in self.entries.items()}


def _load(scenario: Any, overrides: Mapping[str, Any], key: str, spec: Any, what: str) -> Any:
    try:
        return load_scenario(scenario, dict(overrides))
    except ConfigError as exc:
        why = "; ".join(w if k == key else f"{k} = {shown(v)}: {w}" for k, v, w in exc.errors)
        raise _refuse(key, spec, f"the scenario refuses {what}: {why}") from None


def _spaces(mode: Any, scenario: Any, overrides: Mapping[str, Any], auction: Mapping) -> tuple:
    env = mode.make_env(scenario, dict(overrides), dict(auction))
    try:
        a = env.possible_agents[0]
        return env.observation_space(a), env.action_space(a)
    finally:
        env.close()


def check_randomize(
    randomize: Mapping[str, Any] | None,
    scenario: Any,
    overrides: Mapping[str, Any] | None,
    mode: Any,
    net_kind: str = "mlp",
    auction: Mapping[str, Any] | None = None,
) -> Randomization | None:
    """``randomize`` (``{KEY: "LOW:HIGH" | "V1,V2,..." | {"low", "high"} | {"values"} | list}``)
    checked against the scenario and the mode's env (:class:`~learning.modes.LearnedMode`), as
    a :class:`Randomization`; None when nothing is randomized. Every refusal is one
    :class:`ConfigError` naming ``--randomize``, the key, the value and what is allowed (module
    docstring), raised before anything is built or written."""
    if not randomize:
        return None
    if not isinstance(randomize, Mapping):
        raise _refuse("randomize", randomize, "a mapping KEY -> LOW:HIGH or list of values")
    overrides = dict(overrides or {})
    auction = dict(auction or {})
    if mode.check_auction is not None:
        mode.check_auction(auction)
    base = load_scenario(scenario, overrides)
    tree = base.model_dump(mode="python")
    base_spaces = _spaces(mode, scenario, overrides, auction)
    entries: dict[str, dict[str, Any]] = {}
    team_keys: dict[str, dict[Any, int]] = {}
    for key, spec in randomize.items():
        if not isinstance(key, str) or not key.strip():
            raise _refuse(str(key), spec, "a dotted scenario key, e.g. tasks.deadline")
        if key in overrides:
            raise _refuse(
                key, spec, f"also fixed by --set {key}={shown(overrides[key])}; give it once"
            )
        raw = _raw_entry(key, spec)
        current = _lookup(tree, key)
        if current is _ABSENT:  # the schema names the key and what is allowed
            first = raw["values"][0] if "values" in raw and raw["values"] else raw.get("low")
            _load(scenario, {**overrides, key: first}, key, spec, f"the key {key!r}")
            raise _refuse(key, spec, "not a key of the resolved scenario")
        entry = _typed_entry(key, spec, raw, current)
        sizes: dict[Any, int] = {}
        for v in _ends(entry):
            over = {**overrides, key: v}
            cfg = _load(scenario, over, key, spec, f"{shown(v)}")
            if _spaces(mode, scenario, over, auction) != base_spaces:
                raise _refuse(
                    key, spec, f"cannot vary per episode: at {shown(v)} the {mode.name} env's "
                    "observation or action space changes (a vector env's spaces are fixed); "
                    "allowed: keys that keep them, e.g. tasks.deadline, robots.0.count",
                )  # fmt: skip
            sizes[v] = cfg.n_robots
        entries[key] = entry
        if set(sizes.values()) != {base.n_robots}:
            team_keys[key] = sizes
    for end in ("low", "high"):  # every key at the same end at once
        together = {k: _ends(e)[0 if end == "low" else -1] for k, e in entries.items()}
        if len(together) > 1:
            _load(scenario, {**overrides, **together}, next(iter(together)),
                  randomize[next(iter(together))], f"every key at its {end} end {together}")  # fmt: skip
    if not team_keys:
        return Randomization(entries)
    if net_kind != "set":
        key = next(iter(team_keys))
        lo, hi = min(team_keys[key].values()), max(team_keys[key].values())
        raise _refuse(
            key, randomize[key], f"the team size varies ({lo} .. {hi} robots) and an {net_kind} "
            "model is tied to one team size; allowed with --net set (a set network plays any "
            "team size), or fix this key",
        )  # fmt: skip
    biggest = {k: max(s, key=s.__getitem__) for k, s in team_keys.items()}
    smallest = {k: min(s, key=s.__getitem__) for k, s in team_keys.items()}
    key = next(iter(team_keys))
    hi = _load(scenario, {**overrides, **biggest}, key, randomize[key], "the largest team")
    lo = _load(scenario, {**overrides, **smallest}, key, randomize[key], "the smallest team")
    return Randomization(entries, int(hi.n_robots), int(lo.n_robots))


# --------------------------------------------------------------------------- the env


def _zero_like(v: Any) -> Any:
    if isinstance(v, (bool, np.bool_)):
        return False
    if isinstance(v, np.ndarray):
        return np.zeros_like(v)
    if isinstance(v, (int, float, np.number)):
        return type(v)(0)
    return None


class RandomizedEnv(ParallelEnv):
    """The learner's env of ``mode`` with each episode's scenario values drawn by
    ``randomization`` (module docstring), padded to ``randomization.max_robots`` agents when
    the team size varies.

    ``reset(seed=s)`` makes ``s`` the episode seed; a reset without a seed draws the next one
    from the env's own generator (as :class:`mrta_env.environment.MRTAParallelEnv` does). The
    episode's values are :attr:`episode_values`; the env playing it is :attr:`inner` (rebuilt
    when the values change). ``action_masks()`` exists when the mode's env has it (task mode):
    the inner masks, and ``keep`` alone for the absent robots.

    :param mode: a learned-policy mode's name (:mod:`learning.modes`).
    :param scenario: preset name, YAML path or mapping.
    :param overrides: the run's fixed dotted overrides (``--set``).
    :param auction: the bid env's auction parameters.
    :param entries: the checked ranges (:attr:`Randomization.entries`).
    :param max_robots: the padded team size (None: the team size does not vary).
    """

    metadata = {"name": "mrta_randomized_v0", "render_modes": [], "is_parallelizable": True}

    def __init__(
        self,
        mode: str,
        scenario: Any,
        overrides: Mapping[str, Any] | None,
        auction: Mapping[str, Any] | None,
        entries: Mapping[str, Mapping[str, Any]],
        max_robots: int | None = None,
    ):
        from learning.modes import get_mode

        self._mode = get_mode(mode)
        self.scenario = scenario
        self.overrides = dict(overrides or {})
        self.auction = dict(auction or {})
        self.randomization = Randomization(dict(entries), max_robots)
        self.inner = self._build(self.overrides)
        self._built = dict(self.overrides)
        first = self.inner.possible_agents[0]
        self._obs_space = self.inner.observation_space(first)
        self._act_space = self.inner.action_space(first)
        self.K = int(self.inner.K)
        self.n = int(max_robots or self.inner.n)
        self.possible_agents = [f"robot_{i}" for i in range(self.n)]
        self.agents: list[str] = []
        self._live: list[str] = []
        self.render_mode = None
        self.np_random, self._np_random_seed = seeding.np_random(None)
        #: the current episode's seed and the values it drew
        self.episode_seed: int | None = None
        self.episode_values: dict[str, Any] = {}
        if hasattr(self.inner, "action_masks"):
            self.action_masks = self._action_masks

    def _build(self, overrides: Mapping[str, Any]) -> Any:
        return self._mode.make_env(self.scenario, dict(overrides), dict(self.auction))

    @property
    def config(self) -> Any:
        """The scenario of the current episode (its drawn values resolved)."""
        return self.inner.config

    def observation_space(self, agent: str):
        self._check(agent)
        return self._obs_space

    def action_space(self, agent: str):
        self._check(agent)
        return self._act_space

    def _check(self, agent: str) -> None:
        if agent not in self.possible_agents:
            raise AgentKeyError(
                f"unknown agent {agent!r}; agents are robot_0 .. robot_{self.n - 1}"
            )

    # ------------------------------------------------------------------ padding

    def _pads(self) -> list[str]:
        return self.possible_agents[len(self._live) :]

    def _obs(self, obs: dict[str, Any]) -> dict[str, Any]:
        if not obs:
            return obs
        zero = np.zeros(self._obs_space.shape, self._obs_space.dtype)
        return {**obs, **{a: zero.copy() for a in self._pads()}}

    def _infos(self, infos: dict[str, dict]) -> dict[str, dict]:
        for a in self._live:
            infos.setdefault(a, {})["padded"] = False
        template = infos.get(self._live[0], {})
        pads = self._pads()
        for a in pads:
            row = {k: _zero_like(v) for k, v in template.items()}
            if "action_mask" in template:
                row["action_mask"][KEEP] = 1
            row["padded"] = True
            infos[a] = row
        return infos

    def _action_masks(self) -> np.ndarray:
        inner = np.asarray(self.inner.action_masks(), bool)
        masks = np.zeros((self.n, inner.shape[1]), bool)
        masks[: len(inner)] = inner
        masks[len(inner) :, KEEP] = True
        return masks

    # ------------------------------------------------------------------ API

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            EpisodeStreams(seed)  # a bad seed is refused, naming it
            self.np_random, self._np_random_seed = seeding.np_random(int(seed))
            self.episode_seed = int(seed)
        else:  # the next episode of the generator (fixed by the last seed given)
            self.episode_seed = seed_from(self.np_random)
            self._np_random_seed = self.episode_seed
        self.episode_values = self.randomization.draw(self.episode_seed)
        over = {**self.overrides, **self.episode_values}
        if over != self._built:
            self.inner.close()
            self.inner = self._build(over)
            self._built = over
        if self.inner.n > self.n:  # pragma: no cover - check_randomize computed the largest
            raise RuntimeError(f"{self.inner.n} robots drawn; padded to {self.n} only")
        obs, infos = self.inner.reset(seed=self.episode_seed, options=options)
        self._live = list(self.inner.possible_agents)
        self.agents = list(self.possible_agents)
        return self._obs(obs), self._infos(infos)

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() called before reset() or after the episode ended")
        if not isinstance(actions, dict):
            raise TypeError(f"actions must be a dict agent -> action, got {type(actions).__name__}")
        for a in actions:
            self._check(a)
        live = set(self._live)
        obs, rewards, terms, truncs, infos = self.inner.step(
            {a: v for a, v in actions.items() if a in live}
        )
        term, trunc = any(terms.values()), any(truncs.values())
        pads = self._pads()
        rewards = {**rewards, **dict.fromkeys(pads, 0.0)}
        terms = {**terms, **dict.fromkeys(pads, term)}
        truncs = {**truncs, **dict.fromkeys(pads, trunc)}
        done = not self.inner.agents
        self.agents = [] if done else list(self.possible_agents)
        return self._obs(obs), rewards, terms, truncs, self._infos(infos)

    def state(self) -> np.ndarray:
        """The inner env's state (its size follows the episode's team)."""
        return self.inner.state()

    def snapshot(self) -> Any:
        return self.inner.snapshot()

    def metrics(self) -> dict[str, float]:
        return self.inner.metrics()

    def render(self) -> Any:
        return self.inner.render()

    def close(self) -> None:
        self.inner.close()


def randomized_env(
    mode: str,
    scenario: Any,
    overrides: Mapping[str, Any] | None,
    auction: Mapping[str, Any] | None,
    entries: Mapping[str, Mapping[str, Any]],
    max_robots: int | None = None,
) -> RandomizedEnv:
    """A :class:`RandomizedEnv` (the picklable factory :mod:`learning.train` ships to its env
    workers as a ``functools.partial``)."""
    return RandomizedEnv(mode, scenario, overrides, auction, entries, max_robots)
