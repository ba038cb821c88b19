"""The policy interface every baseline implements, and the registry behind ``baselines.make``.

Policies register with :func:`register` (the baselines of this package) or, from any installed
distribution, through the entry-point group ``mrta.policies``: an entry ``NAME = "module:Class"``
(``Class`` a :class:`Policy` subclass) makes ``baselines.make(NAME)``, ``mrta run --policy NAME``,
``mrta compare`` and ``mrta policies`` know it, e.g. in the plugin's ``pyproject.toml``::

    [project.entry-points."mrta.policies"]
    my_auction = "my_package.policy:MyAuction"
"""

from __future__ import annotations

import inspect
import math
import warnings
from collections.abc import Callable
from typing import Any

__all__ = [
    "ENTRY_POINT_GROUP",
    "Policy",
    "register",
    "make",
    "available",
    "load_plugins",
    "parse_policy_spec",
    "preset_of",
]

#: the entry-point group through which other distributions register policies
ENTRY_POINT_GROUP = "mrta.policies"


class Policy:
    """A scripted allocation policy.

    ``reset(env)`` is called after every ``env.reset``; ``act(env)`` returns one action per live
    agent (the env's ``Discrete(K + 2)`` task choice), reading ``env.unwrapped.snapshot()``.
    """

    name: str = "policy"
    #: the scenario preset the policy was written for (used by docs and tests)
    preset: str = "deadline"

    def reset(self, env: Any) -> None:
        """Prepare for a new episode of ``env`` (already reset)."""

    def act(self, env: Any) -> dict[str, int]:
        raise NotImplementedError


_REGISTRY: dict[str, Callable[..., Policy]] = {}
_PLUGINS: dict[str, str] = {}  # name -> "module:attr" of the policies loaded from entry points
_plugins_loaded = False


def register(name: str) -> Callable[[type[Policy]], type[Policy]]:
    """Class decorator: make a policy available as ``baselines.make(name, **params)``."""

    def deco(cls: type[Policy]) -> type[Policy]:
        cls.name = name
        _REGISTRY[name] = cls
        return cls

    return deco


def load_plugins(refresh: bool = False) -> dict[str, str]:
    """Register the policies of the ``mrta.policies`` entry points (once; again with
    ``refresh``); return ``{name: "module:attr"}`` of those loaded. A plugin that fails to
    import, is not a :class:`Policy` subclass or takes a built-in name is skipped with a
    warning naming it."""
    global _plugins_loaded
    if _plugins_loaded and not refresh:
        return dict(_PLUGINS)
    _plugins_loaded = True
    from importlib.metadata import entry_points

    for ep in entry_points(group=ENTRY_POINT_GROUP):
        if _PLUGINS.get(ep.name) == ep.value:
            continue  # already loaded (or the same entry seen twice in the installed metadata)
        where = f"policy plugin {ep.name!r} ({ep.value}, entry point group {ENTRY_POINT_GROUP!r})"
        if ep.name in _REGISTRY:
            warnings.warn(f"{where} ignored: the name is taken by a built-in policy", stacklevel=2)
            continue
        try:
            obj = ep.load()
        except Exception as exc:  # a broken plugin must not take the baselines down with it
            warnings.warn(f"{where} could not be loaded: {type(exc).__name__}: {exc}", stacklevel=2)
            continue
        if not (isinstance(obj, type) and issubclass(obj, Policy)):
            warnings.warn(f"{where} ignored: {obj!r} is not a Policy subclass", stacklevel=2)
            continue
        obj.name = ep.name
        _REGISTRY[ep.name] = obj
        _PLUGINS[ep.name] = ep.value
    return dict(_PLUGINS)


def preset_of(name: str) -> str:
    """The preset a registered policy was written for."""
    load_plugins()
    return _REGISTRY[name].preset


def available() -> dict[str, dict[str, Any]]:
    """Every registered name (plugins included) with its parameters and their defaults."""
    load_plugins()
    out = {}
    for name, cls in sorted(_REGISTRY.items()):
        sig = inspect.signature(cls.__init__)
        out[name] = {
            p.name: (None if p.default is inspect.Parameter.empty else p.default)
            for p in list(sig.parameters.values())[1:]
            if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)
        }
    return out


def make(name: str, **params: Any) -> Policy:
    """Build the registered policy ``name`` with ``params``; unknown names or parameters raise
    ``ValueError`` listing what exists."""
    load_plugins()
    if name not in _REGISTRY:
        raise ValueError(f"unknown policy {name!r}; available: {', '.join(sorted(_REGISTRY))}")
    allowed = available()[name]
    bad = [k for k in params if k not in allowed]
    if bad:
        listed = ", ".join(f"{k}={v!r}" for k, v in allowed.items()) or "none"
        raise ValueError(
            f"policy {name!r} has no parameter(s) {', '.join(bad)}; parameters: {listed}"
        )
    non_finite = [k for k, v in params.items() if isinstance(v, float) and not math.isfinite(v)]
    if non_finite:
        raise ValueError(
            f"policy {name!r}: {', '.join(f'{k}={params[k]!r}' for k in non_finite)}: "
            "parameters must be finite numbers (not nan or inf)"
        )
    try:
        return _REGISTRY[name](**params)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"policy {name!r}: {exc}") from None


def parse_policy_spec(spec: str) -> tuple[str, dict[str, Any]]:
    """Parse ``NAME[:k=v,...]`` (values read as YAML scalars: ``3``, ``0.5``, ``true``, ``abc``,
    within the limits of :func:`mrta_env.yaml_input.parse_yaml_value`)."""
    from mrta_env.yaml_input import parse_yaml_value

    name, _, rest = spec.partition(":")
    params: dict[str, Any] = {}
    for item in filter(None, (s.strip() for s in rest.split(","))):
        key, eq, value = item.partition("=")
        if not eq or not key:
            raise ValueError(f"policy spec {spec!r}: expected NAME:key=value,..., got {item!r}")
        params[key.strip()] = parse_yaml_value(value, key.strip(), f"policy spec {name.strip()!r}")
    return name.strip(), params
