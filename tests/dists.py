"""Test helper: a tiny installed distribution, made in a temporary folder, declaring entry points
(what ``pip install`` of a plugin package would leave on ``sys.path``)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]


def install_distribution(
    root: Path,
    monkeypatch: pytest.MonkeyPatch,
    name: str,
    entry_points: dict[str, dict[str, str]],
    modules: dict[str, str] | None = None,
) -> Path:
    """Write ``NAME-0.dist-info`` (METADATA, entry_points.txt) and ``modules`` (file name ->
    source) under ``root`` and put ``root`` first on ``sys.path`` and ``PYTHONPATH`` (so the
    subprocesses a test starts see the distribution too)."""
    info = root / f"{name.replace('-', '_')}-0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 0\n")
    lines = []
    for group, entries in entry_points.items():
        lines.append(f"[{group}]")
        lines += [f"{k} = {v}" for k, v in entries.items()]
    (info / "entry_points.txt").write_text("\n".join(lines) + "\n")
    for file, src in (modules or {}).items():
        (root / file).write_text(src)
    monkeypatch.syspath_prepend(str(root))
    paths = [str(root), os.environ.get("PYTHONPATH", "")]
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(p for p in paths if p))
    return root


def project_entry_points(group: str) -> dict[str, str]:
    """The entries of ``group`` that this project's pyproject.toml declares."""
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    return dict(data["project"].get("entry-points", {}).get(group, {}))


def ensure_project_entry_points(
    root: Path, monkeypatch: pytest.MonkeyPatch, group: str
) -> dict[str, str]:
    """Make the project's own ``group`` entry points visible even when the installed metadata
    predates them (an editable install made before they were declared): a stand-in
    distribution with exactly the entries of pyproject.toml."""
    from importlib.metadata import entry_points

    wanted = project_entry_points(group)
    have = {ep.name: ep.value for ep in entry_points(group=group)}
    if any(have.get(k) != v for k, v in wanted.items()):
        install_distribution(root, monkeypatch, "mrta-env-entry-points", {group: wanted})
    return wanted
