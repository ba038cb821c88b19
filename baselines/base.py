"""The policy interface every baseline implements, and the registry behind ``baselines.make``."""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable
from typing import Any

__all__ = ["Policy", "register", "make", "available", "parse_policy_spec", "preset_of"]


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


def register(name: str) -> Callable[[type[Policy]], type[Policy]]:
    """Class decorator: make a policy available as ``baselines.make(name, **params)``."""

    def deco(cls: type[Policy]) -> type[Policy]:
        cls.name = name
        _REGISTRY[name] = cls
        return cls

    return deco


def preset_of(name: str) -> str:
    """The preset a registered policy was written for."""
    return _REGISTRY[name].preset


def available() -> dict[str, dict[str, Any]]:
    """Every registered name with its parameters and their defaults."""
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
