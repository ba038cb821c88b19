"""``ConfigError`` and the rewriting of pydantic's errors into it.

Every refused input (a scenario, an experiment, an override, a model file) ends in one
:class:`ConfigError` whose lines each name the dotted key the user wrote, the value given (shown
bounded, with :mod:`reprlib`) and what is allowed. :func:`validate` turns a pydantic
``ValidationError`` into such lines by walking each error location along the schema, so that
union members and ``Annotated`` wrappers never appear in a key.
"""

from __future__ import annotations

import reprlib
import types
from collections.abc import Mapping
from typing import Annotated, Any, Union, get_args, get_origin

from pydantic import BaseModel, ValidationError

__all__ = ["ConfigError", "FieldErrors", "MISSING", "shown", "shown_key", "validate"]

#: at most this many lines are listed in one error (the rest are counted)
MAX_LINES = 20

_repr = reprlib.Repr()
_repr.maxstring = _repr.maxother = 80
_repr.maxlist = _repr.maxtuple = _repr.maxdict = _repr.maxset = 6
_repr.maxlevel = 3
_repr.maxlong = 40


class _Missing:
    def __repr__(self) -> str:
        return "<missing>"


#: the value of an error line that is about a key's absence, or about the whole input
MISSING: Any = _Missing()


def shown(value: Any) -> str:
    """``repr(value)`` cut to a bounded length (long strings, lists and numbers are elided)."""
    return _repr.repr(value)


class ConfigError(ValueError):
    """A scenario, experiment or override was refused; ``errors`` lists ``(key, value, why)``."""

    def __init__(self, source: str, errors: list[tuple[str, Any, str]]):
        self.source = source
        self.errors = errors
        lines = [f"invalid {source}:"]
        for key, value, why in errors[:MAX_LINES]:
            value_text = "" if value is MISSING else f" = {shown(value)}"
            lines.append(f"  {shown_key(key)}{value_text}: {why}")
        if len(errors) > MAX_LINES:
            lines.append(f"  ... and {len(errors) - MAX_LINES} more errors")
        super().__init__("\n".join(lines))


def shown_key(key: str) -> str:
    """A dotted key as printed (``<top level>`` when empty; very long keys elided)."""
    if not key:
        return "<top level>"
    return key if len(key) <= 120 else f"{key[:60]}...{key[-40:]}"


class FieldErrors(ValueError):
    """Raised inside a model validator to report ``(key, value, why)`` lines with full dotted
    keys (cross-field checks), instead of pydantic's location of the validator."""

    def __init__(self, errors: list[tuple[str, Any, str]]):
        self.errors = errors
        super().__init__("; ".join(f"{k}: {why}" for k, _, why in errors))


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
        if isinstance(ctx_err, FieldErrors):
            errors.extend(ctx_err.errors)
            continue
        kind = e["type"]
        where = _Where(model, tuple(e["loc"]))
        key = where.key
        msg = e["msg"].removeprefix("Value error, ")
        msg = msg.replace("a valid tuple", "a list").replace("Tuple should", "List should")
        value = e.get("input", MISSING)
        described = where.field is not None and where.field.description
        if kind == "extra_forbidden":
            allowed = _Where(model, tuple(e["loc"])[:-1]).allowed()
            msg = "unknown key" + (f"; {allowed}" if allowed else "")
        elif kind == "missing" and where.parts and isinstance(where.parts[-1], int):
            n = len(get_args(_Where(model, tuple(e["loc"])[:-1]).type)) or where.parts[-1] + 1
            key = ".".join(str(p) for p in where.parts[:-1])
            msg = f"needs exactly {n} items, got {len(value) if isinstance(value, list) else '?'}"
        elif kind == "missing":
            value = MISSING
            msg = "required key is missing"
        elif kind == "union_tag_invalid":
            msg = f"unknown mode; allowed: {e['ctx']['expected_tags'].replace(chr(39), '')}"
            value = value.get("mode", value) if isinstance(value, dict) else value
            key = f"{key}.mode"
        elif kind == "union_tag_not_found":
            value = MISSING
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
        elif kind == "finite_number":
            msg = "must be a finite number (not nan or inf)"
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
    except RecursionError:
        raise ConfigError(source, [("", MISSING, "nested too deeply")]) from None
