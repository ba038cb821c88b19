"""The text of a value in ``results.csv``, and plain (JSON-able) values.

Numbers as Python's shortest round-trip ``repr`` (so a re-read value is bit-identical),
booleans ``true``/``false``, lists and mappings (a team of robot groups, say) as compact JSON,
``None`` and NaN as an empty cell; equal values give equal text.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

__all__ = ["cell", "plain"]


def cell(value: Any) -> str:
    """The CSV text of a value (see the module docstring); equal values give equal text."""
    if isinstance(value, np.generic):
        value = value.item()
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ""
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        # a row is one physical line: a line break inside a value is written JSON-escaped
        return json.dumps(value) if ("\n" in value or "\r" in value) else value
    return json.dumps(plain(value), sort_keys=True, separators=(",", ":"))


def plain(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Mapping):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if hasattr(value, "model_dump"):
        return plain(value.model_dump(mode="json"))
    return value
