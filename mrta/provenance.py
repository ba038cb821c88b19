"""What a sweep's rows were run under, recorded beside them, so a resume cannot mix runs.

A sweep's output folder holds, besides ``results.csv``:

``experiment.yaml``
    The experiment as run (overrides folded into ``set``); ``mrta compare out/experiment.yaml``
    runs it again.
``inputs.json``
    The resolved scenario (every key, defaults included, after ``set``) and the SHA-256 of
    every file read to resolve the scenario and build the policies (the scenario YAML or
    preset, model files named by policies, anything else they open): see :func:`reads`.

:func:`check_resume` refuses (:class:`~mrta.errors.CompareError`) rows run under another
experiment name, scenario, ``set``, resolved scenario or changed input file, and results whose
records were deleted. Growing an experiment (more seeds, grid values or policies) stays
allowed: those are visible in every row's key columns.
"""

from __future__ import annotations

import contextlib
import contextvars
import hashlib
import json
import os
import sys
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from mrta.cells import plain
from mrta.errors import CompareError
from mrta.experiment import ExperimentConfig
from mrta.results import INPUTS_FILE, SETTINGS_FILE
from mrta_env.files import atomic_write_bytes

__all__ = ["reads", "inputs_record", "check_resume", "write_records"]

#: files that are code or caches, not inputs (imports can happen while policies are built)
_NOT_INPUTS = {".py", ".pyc", ".pyo", ".so", ".pyd", ".dylib", ".nbi", ".nbc", ".pth"}
_SYSTEM = ("/proc/", "/sys/", "/dev/")

_sink: contextvars.ContextVar[set[str] | None] = contextvars.ContextVar("mrta_reads", default=None)
_hooked = False


def _audit(event: str, args: tuple) -> None:
    if event != "open":
        return
    sink = _sink.get()
    if sink is None:
        return
    path, mode, flags = (tuple(args) + (None, None, None))[:3]
    if isinstance(path, int) or path is None:
        return
    if isinstance(mode, str):
        if any(c in mode for c in "wax+"):
            return
    elif isinstance(flags, int) and flags & (os.O_WRONLY | os.O_RDWR):
        return
    with contextlib.suppress(TypeError, ValueError):
        sink.add(os.fsdecode(path))


@contextlib.contextmanager
def reads() -> Iterator[set[str]]:
    """Collect, in the set yielded, the files this thread opens for reading inside the block
    (through Python's ``open`` audit event, so whatever reads them is seen). Code, caches and
    system files are left out when the block ends; paths are absolute and resolved."""
    global _hooked
    if not _hooked:
        sys.addaudithook(_audit)  # process-wide and permanent: it returns at once when idle
        _hooked = True
    found: set[str] = set()
    token = _sink.set(found)
    try:
        yield found
    finally:
        _sink.reset(token)
        kept = set()
        for name in found:
            p = Path(name).resolve()
            if (
                p.suffix in _NOT_INPUTS
                or "__pycache__" in p.parts
                or str(p).startswith(_SYSTEM)
                or not p.is_file()
            ):
                continue
            kept.add(str(p))
        found.clear()
        found.update(kept)


def _sha256(path: str) -> str | None:
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
    except OSError:
        return None
    return h.hexdigest()


def _identity(exp: ExperimentConfig) -> dict[str, Any]:
    """What a row's key columns cannot show: the experiment's name, scenario and ``set``."""
    return json.loads(
        json.dumps(plain({"name": exp.name, "scenario": exp.scenario, "set": dict(exp.set)}))
    )


def inputs_record(
    exp: ExperimentConfig, scenario: Mapping[str, Any], files: set[str]
) -> dict[str, Any]:
    """The content of ``inputs.json`` for ``exp`` run on the resolved ``scenario`` (its
    ``model_dump(mode="json")``) with the input ``files`` (from :func:`reads`)."""
    return {
        "experiment": _identity(exp),
        "scenario": json.loads(json.dumps(plain(scenario))),
        "files": {f: _sha256(f) for f in sorted(files)},
    }


def _diff(then: Any, now: Any, at: str = "") -> list[str]:
    """Dotted keys where two JSON values differ."""
    if isinstance(then, dict) and isinstance(now, dict):
        out = []
        for k in [*then, *(k for k in now if k not in then)]:
            out += _diff(then.get(k), now.get(k), f"{at}.{k}" if at else str(k))
        return out
    if isinstance(then, list) and isinstance(now, list) and len(then) == len(now):
        return [
            d
            for i, (a, b) in enumerate(zip(then, now, strict=True))
            for d in _diff(a, b, f"{at}.{i}")
        ]
    return [] if then == now else [f"{at or '(all)'}: {then!r} then, {now!r} now"]


def _refuse(folder: Path, why: str) -> CompareError:
    return CompareError(
        f"cannot resume in {folder}: {why}; resuming would mix rows run under different "
        "inputs. Nothing was changed; choose another output folder (or move the old results "
        "away)."
    )


def check_resume(folder: Path, exp: ExperimentConfig, record: dict[str, Any]) -> dict[str, Any]:
    """Refuse to add rows to ``folder``'s results unless they were run under the same
    experiment identity, resolved scenario and input files as ``record`` (this run's
    :func:`inputs_record`); return the record to write back (the earlier files and the new)."""
    import yaml

    settings, inputs = folder / SETTINGS_FILE, folder / INPUTS_FILE
    for path in (settings, inputs):
        if path.is_symlink():
            raise _refuse(folder, f"{path.name} is a symbolic link")
    if not settings.exists():
        raise _refuse(folder, f"results.csv is there but {SETTINGS_FILE} was deleted")
    if not inputs.exists():
        raise _refuse(folder, f"results.csv is there but {INPUTS_FILE} is missing (deleted, or "
                      "written by an older version that did not record its inputs)")  # fmt: skip
    try:
        old_exp = yaml.safe_load(settings.read_text(encoding="utf-8")) or {}
        old = json.loads(inputs.read_text(encoding="utf-8"))
        then_id, then_scenario, then_files = old["experiment"], old["scenario"], old["files"]
        if not isinstance(old_exp, dict) or not isinstance(then_files, dict):
            raise TypeError
    except (OSError, ValueError, TypeError, KeyError, yaml.YAMLError):
        raise _refuse(
            folder, f"{SETTINGS_FILE} or {INPUTS_FILE} is unreadable or damaged"
        ) from None
    settings_id = json.loads(json.dumps(plain({
        "name": old_exp.get("name"), "scenario": old_exp.get("scenario"),
        "set": old_exp.get("set") or {},
    })))  # fmt: skip
    now_id = record["experiment"]
    diffs = _diff(then_id, now_id) or _diff(settings_id, now_id)
    if diffs:
        raise _refuse(
            folder, "its results were run with other settings (" + "; ".join(diffs[:5]) + ")"
        )
    diffs = _diff(then_scenario, record["scenario"])
    if diffs:
        more = f"; and {len(diffs) - 5} more" if len(diffs) > 5 else ""
        raise _refuse(folder, "the resolved scenario differs (" + "; ".join(diffs[:5]) + more + ")")
    changed = [
        f for f, digest in record["files"].items() if f in then_files and then_files[f] != digest
    ]
    if changed:
        raise _refuse(folder, "input file(s) changed since the earlier run: " + ", ".join(changed))
    return {**record, "files": {**then_files, **record["files"]}}


def write_records(folder: Path, exp: ExperimentConfig, record: dict[str, Any]) -> None:
    """Write ``experiment.yaml`` and ``inputs.json`` atomically (before any row is added)."""
    import yaml

    text = (
        "# The experiment as `mrta compare` ran it (overrides folded into `set`).\n"
        + yaml.safe_dump(plain(exp.model_dump(mode="json")), sort_keys=False, allow_unicode=True)
    )
    atomic_write_bytes(folder / SETTINGS_FILE, text.encode("utf-8"), durable=True)
    data = json.dumps(record, indent=1, sort_keys=True) + "\n"
    atomic_write_bytes(folder / INPUTS_FILE, data.encode("utf-8"), durable=True)
