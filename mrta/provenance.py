"""What a sweep's rows were run under, recorded beside them, so a resume cannot mix runs.

A sweep's output folder holds, besides ``results.csv``:

``experiment.yaml``
    The experiment as run (overrides folded into ``set``); ``mrta compare out/experiment.yaml``
    runs it again.
``inputs.json``
    The resolved scenario (every key, defaults included, after ``set``), the SHA-256 of
    ``experiment.yaml`` as written, and the SHA-256 of every file read to resolve the scenario
    and build the policies (:func:`reads`), each under its *role* in the experiment
    (:func:`resolve_inputs`), not its path: ``scenario``; ``policy P, parameter K`` for a file a
    policy parameter names (a model or tuned file; ``P`` is the policy with every parameter, as
    in the rows' key columns, so the same rows always have the same roles);
    ``policy P, shipped file F`` for a shipped file a policy reads by default; ``file F`` for any
    other file (``F`` relative to the working folder when inside it). ``models`` gives each
    policy's *model hash*, the value of its rows' ``model_sha256`` column; ``versions`` the
    versions (:func:`mrta_env.versions.versions`) of each run that added rows, recorded, never
    compared.

:func:`check_resume` refuses (:class:`~mrta.errors.CompareError`) rows run under another
experiment name, scenario, ``set`` or resolved scenario, an input that differs in any role
(the same ``model: model.yaml`` read from another folder included), an edited
``experiment.yaml``, results whose records were deleted, and folders written before inputs
were recorded by role. Growing an experiment (more seeds, grid values or policies) stays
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
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mrta.cells import plain
from mrta.errors import CompareError
from mrta.experiment import ExperimentConfig
from mrta.results import INPUTS_FILE, SETTINGS_FILE
from mrta_env.config_errors import ConfigError
from mrta_env.files import atomic_write_bytes
from mrta_env.versions import versions

if TYPE_CHECKING:
    from mrta.grid import Sweep

__all__ = [
    "FORMAT",
    "Inputs",
    "reads",
    "resolve_inputs",
    "inputs_record",
    "check_resume",
    "check_unchanged",
    "settings_text",
    "write_records",
]

#: the format of inputs.json written here (a folder without it was written before inputs were
#: recorded by role and rows recorded their model's hash)
FORMAT = "mrta-inputs/2"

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


def sha256_file(path: str | Path) -> str | None:
    """The SHA-256 (hex) of a file's bytes; None when it cannot be read."""
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
    except OSError:
        return None
    return h.hexdigest()


def _shown_path(path: Path) -> str:
    """How a file is named in a role: relative to the working folder when inside it."""
    with contextlib.suppress(ValueError, OSError):
        return str(path.relative_to(Path.cwd().resolve()))
    return str(path)


def _shipped(path: Path) -> str | None:
    from mrta_env.shipped import CONFIG_DIR

    with contextlib.suppress(ValueError, OSError):
        return str(path.relative_to(CONFIG_DIR.resolve()))
    return None


def _named(value: Any) -> Path | None:
    """The resolved path a policy parameter names, if it is a non-empty text."""
    if not isinstance(value, (str, Path)) or not str(value) or "\0" in str(value):
        return None
    with contextlib.suppress(OSError, ValueError, RuntimeError):
        return Path(value).expanduser().resolve()
    return None


def _policy_role(path: Path, params: Mapping[str, Any]) -> str | None:
    """The role of a file a policy read: ``parameter K`` for the file a parameter names (``K:
    NAME`` for a file inside a folder it names), ``shipped file F`` for a shipped one, else
    None (not one of the policy's own files)."""
    for k, v in params.items():
        target = _named(v)
        if target is None:
            continue
        if path == target:
            return f"parameter {k}"
        if target.is_dir() and path.is_relative_to(target):
            return f"parameter {k}: {path.relative_to(target)}"
    shipped = _shipped(path)
    return None if shipped is None else f"shipped file {shipped}"


def model_digest(files: Mapping[str, str | None]) -> str:
    """A policy's model hash from its files (``name -> sha256``): the file's own SHA-256 when
    it reads one (what ``sha256sum`` prints), a SHA-256 over the sorted ``name=sha256`` lines
    when several, ``""`` when none."""
    if not files:
        return ""
    if len(files) == 1:
        return next(iter(files.values())) or ""
    text = "".join(f"{k}={v}\n" for k, v in sorted(files.items()))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


@dataclass
class Inputs:
    """What a sweep's rows are run under, beyond the experiment itself."""

    scenario: Any
    """The resolved :class:`~mrta_env.config.ScenarioConfig`."""
    files: dict[str, dict[str, str | None]]
    """role -> ``{"sha256": ..., "path": ...}`` (the path is for the reader, never compared)."""
    models: dict[str, str]
    """policy key -> model hash (:func:`model_digest`), the rows' ``model_sha256``."""
    policy_files: dict[str, dict[str, str | None]]
    """policy key -> ``{path: sha256}`` of the files behind its model hash (what a worker
    checks after each episode: :func:`check_unchanged`)."""


def resolve_inputs(sweep: Sweep) -> Inputs:
    """Resolve the sweep's scenario and build each of its policies once, so that a bad value
    or a missing model file is refused up front (:class:`ConfigError` naming
    ``policies.<i>``), and record every file they read under its role (module docstring)."""
    import baselines
    from mrta_env.config import load_scenario

    exp = sweep.exp
    files: dict[str, dict[str, str | None]] = {}

    def add(role: str, path: Path) -> str | None:
        digest = sha256_file(path)
        files[role] = {"sha256": digest, "path": str(path)}
        return digest

    with reads() as found:
        scenario = load_scenario(exp.scenario, exp.set)
    named = _named(exp.scenario)
    own = [p for p in map(Path, sorted(found)) if p == named or _shipped(p) is not None]
    if len(found) == 1 or len(own) == 1:
        main = own[0] if len(own) == 1 else Path(next(iter(found)))
        add("scenario", main)
        found.discard(str(main))
    others = set(found)

    models: dict[str, str] = {}
    policy_files: dict[str, dict[str, str | None]] = {}
    errors = []
    for v in sweep.variants:  # each entry, and each cell of a per-cell entry
        i, name, params, pkey = v.index, v.name, v.params, v.key
        if pkey in models:
            continue
        try:
            with reads() as found:
                baselines.make(name, **v.given)
        except ValueError as exc:
            errors.append((f"policies.{i}", {"name": name, **v.given}, str(exc)))
            continue
        mine: dict[str, str | None] = {}
        for path in map(Path, sorted(found)):
            role = _policy_role(path, params)
            if role is None:
                others.add(str(path))
                continue
            mine[role] = add(f"policy {pkey}, {role}", path)
            policy_files.setdefault(pkey, {})[str(path)] = mine[role]
        models[pkey] = model_digest(mine)
    if errors:
        raise ConfigError(f"experiment '{exp.name}'", errors)
    for name in sorted(others):
        path = Path(name)
        add(f"file {_shown_path(path)}", path)
    return Inputs(scenario, files, models, policy_files)


def check_unchanged(files: Mapping[str, str | None]) -> None:
    """Raise ``ValueError`` if a file (``{path: sha256}``, from :attr:`Inputs.policy_files`)
    no longer has the SHA-256 it had when the sweep started: a row run after the change would
    record a model hash that is not its model's."""
    for path, digest in files.items():
        now = sha256_file(path)
        if now != digest:
            raise ValueError(
                f"{path} changed during the run (sha256 {digest} when it started, {now} now), "
                "so this episode's row would not say which model it came from; put the file "
                "back as it was (or start a new output folder for the new one)"
            )


def _identity(exp: ExperimentConfig) -> dict[str, Any]:
    """What a row's key columns cannot show: the experiment's name, scenario and ``set``."""
    return json.loads(
        json.dumps(plain({"name": exp.name, "scenario": exp.scenario, "set": dict(exp.set)}))
    )


def inputs_record(exp: ExperimentConfig, inputs: Inputs) -> dict[str, Any]:
    """The content of ``inputs.json`` for ``exp`` run under ``inputs`` (the SHA-256 of
    ``experiment.yaml`` is added by :func:`write_records`)."""
    return {
        "format": FORMAT,
        "experiment": _identity(exp),
        "scenario": json.loads(json.dumps(plain(inputs.scenario.model_dump(mode="json")))),
        "inputs": {role: dict(v) for role, v in sorted(inputs.files.items())},
        "models": dict(sorted(inputs.models.items())),
        "versions": [versions()],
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


def _refuse(folder: Path, why: str, todo: str | None = None) -> CompareError:
    return CompareError(
        f"cannot resume in {folder}: {why}; resuming would mix rows run under different "
        "inputs. Nothing was changed; "
        + (todo or "choose another output folder (or move the old results away).")
    )


def _old_version(folder: Path, why: str) -> CompareError:
    return CompareError(
        f"cannot resume in {folder}: {why}. It was written by an earlier version of `mrta "
        "compare`, which recorded input files by absolute path and did not record in each row "
        "the hash of the model it came from, so its rows cannot be checked against this run's "
        "inputs. Nothing was changed; start a new output folder (--out) and run the whole "
        "experiment there (or move the old results away)."
    )


def _read_records(folder: Path) -> tuple[bytes, dict[str, Any]]:
    """The bytes of experiment.yaml and the content of inputs.json, both read with bounds."""
    from mrta_env.json_input import read_json
    from mrta_env.yaml_input import MAX_BYTES

    settings, inputs = folder / SETTINGS_FILE, folder / INPUTS_FILE
    for path in (settings, inputs):
        if path.is_symlink():
            raise _refuse(folder, f"{path.name} is a symbolic link")
    if not settings.exists():
        raise _refuse(folder, f"results.csv is there but {SETTINGS_FILE} was deleted")
    if not inputs.exists():
        raise _old_version(folder, f"results.csv is there but {INPUTS_FILE} is missing (deleted, "
                           "or the folder was written before inputs were recorded)")  # fmt: skip
    try:
        old = read_json(inputs, INPUTS_FILE)
    except ConfigError as exc:
        raise _refuse(folder, f"{INPUTS_FILE} is unreadable or damaged ({exc})") from None
    if not isinstance(old, dict):
        raise _refuse(folder, f"{INPUTS_FILE} is damaged (not a JSON object)")
    if old.get("format") != FORMAT:
        if "format" not in old and "files" in old:
            raise _old_version(folder, f"its {INPUTS_FILE} keys input files by path")
        raise _refuse(
            folder,
            f"{INPUTS_FILE} has format {old.get('format')!r}, not {FORMAT!r} (another version of "
            "mrta-env wrote it, or it was edited)",
        )
    try:
        info = settings.stat()
        if info.st_size > MAX_BYTES:
            raise _refuse(folder, f"{SETTINGS_FILE} has {info.st_size} bytes; at most {MAX_BYTES}")
        with open(settings, "rb") as f:
            raw = f.read(MAX_BYTES + 1)
    except OSError as exc:
        raise _refuse(folder, f"{SETTINGS_FILE} cannot be read: {exc.strerror}") from None
    return raw, old


def check_resume(folder: Path, exp: ExperimentConfig, record: dict[str, Any]) -> dict[str, Any]:
    """Refuse to add rows to ``folder``'s results unless they were run under the same
    experiment identity, resolved scenario and inputs (role by role) as ``record`` (this run's
    :func:`inputs_record`), with ``experiment.yaml`` as the earlier run wrote it; return the
    record to write back (the earlier inputs and the new)."""
    from mrta_env.yaml_input import parse_yaml

    raw, old = _read_records(folder)
    try:
        then_id, then_scenario = old["experiment"], old["scenario"]
        then_files, then_models = old["inputs"], old["models"]
        then_yaml = old["experiment_sha256"]
        if not all(isinstance(v, dict) for v in (then_id, then_scenario, then_files, then_models)):
            raise TypeError
        if not all(isinstance(v, dict) for v in then_files.values()):
            raise TypeError
    except (KeyError, TypeError):
        raise _refuse(
            folder, f"{INPUTS_FILE} is damaged (keys missing or of the wrong type)"
        ) from None
    digest = hashlib.sha256(raw).hexdigest()
    if digest != then_yaml and raw != settings_text(exp).encode("utf-8"):
        raise _refuse(
            folder,
            f"{SETTINGS_FILE} was changed after `mrta compare` wrote it (sha256 {then_yaml} "
            f"recorded in {INPUTS_FILE}, {digest} now)",
            f"put back the {SETTINGS_FILE} the run wrote, or choose another output folder.",
        )
    try:
        old_exp = parse_yaml(raw.decode("utf-8"), f"{SETTINGS_FILE} of {folder}")
    except UnicodeDecodeError:
        raise _refuse(folder, f"{SETTINGS_FILE} is not UTF-8 text") from None
    except ConfigError as exc:
        raise _refuse(folder, f"{SETTINGS_FILE} cannot be read ({exc})") from None
    if not isinstance(old_exp, dict):
        raise _refuse(folder, f"{SETTINGS_FILE} is damaged (not a mapping of keys)")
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
    for role, now in record["inputs"].items():
        then = then_files.get(role)
        if then is not None and then.get("sha256") != now["sha256"]:
            raise _refuse(
                folder,
                f"the input '{role}' differs from the earlier run's: sha256 {then.get('sha256')} "
                f"then (read from {then.get('path')}), {now['sha256']} now (read from "
                f"{now['path']})",
                "resume with the file the earlier rows were run with, or choose another "
                "output folder (--out) for this one.",
            )
    for pkey, now_model in record["models"].items():
        if pkey in then_models and then_models[pkey] != now_model:
            then_roles = sorted(r for r in then_files if r.startswith(f"policy {pkey}, "))
            now_roles = sorted(r for r in record["inputs"] if r.startswith(f"policy {pkey}, "))
            raise _refuse(
                folder,
                f"the policy {pkey} read other files then ({', '.join(then_roles) or 'none'}; "
                f"model hash {then_models[pkey] or 'none'}) than now "
                f"({', '.join(now_roles) or 'none'}; model hash {now_model or 'none'})",
                "choose another output folder (--out) for this run.",
            )
    listed = old.get("versions")
    earlier = [v for v in listed if isinstance(v, dict)] if isinstance(listed, list) else []
    return {
        **record,
        # the versions of every run that added rows, each once, oldest first
        "versions": earlier + [v for v in record["versions"] if v not in earlier[-1:]],
        "inputs": dict(sorted({**then_files, **record["inputs"]}.items())),
        "models": dict(sorted({**then_models, **record["models"]}.items())),
    }


def settings_text(exp: ExperimentConfig) -> str:
    """The text of ``experiment.yaml`` for ``exp``."""
    import yaml

    return (
        "# The experiment as `mrta compare` ran it (overrides folded into `set`).\n"
        + yaml.safe_dump(plain(exp.model_dump(mode="json")), sort_keys=False, allow_unicode=True)
    )


def write_records(folder: Path, exp: ExperimentConfig, record: dict[str, Any]) -> None:
    """Write ``experiment.yaml`` and ``inputs.json`` (with the former's SHA-256) atomically,
    in that order (before any row is added)."""
    data = settings_text(exp).encode("utf-8")
    atomic_write_bytes(folder / SETTINGS_FILE, data, durable=True)
    record = {**record, "experiment_sha256": hashlib.sha256(data).hexdigest()}
    text = json.dumps(record, indent=1, sort_keys=True) + "\n"
    atomic_write_bytes(folder / INPUTS_FILE, text.encode("utf-8"), durable=True)
