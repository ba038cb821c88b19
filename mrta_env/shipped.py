"""The files shipped with the package: scenario presets, experiments and fitted models.

They live in the repository's top-level ``configs/`` folder (``scenarios/``, ``experiments/``,
``models/``). A built wheel carries the same files as package data under ``mrta_env/configs``
(``pyproject.toml`` maps that package onto ``configs/``), read through
:mod:`importlib.resources`; a source checkout (editable install, or ``PYTHONPATH``) reads the
folder itself. :func:`shipped_file` is the one place that turns a kind and a name into a file.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from mrta_env.config_errors import ConfigError

__all__ = [
    "CONFIG_DIR",
    "KINDS",
    "shipped_file",
    "shipped_names",
    "is_source_checkout",
    "default_output",
]

#: the kinds of shipped files, each a folder of ``NAME.yaml`` files
KINDS = ("scenarios", "experiments", "models")

_CHECKOUT = Path(__file__).resolve().parent.parent / "configs"


def _find_config_dir() -> Path:
    packaged = resources.files(__package__).joinpath("configs")
    if isinstance(packaged, Path) and packaged.is_dir():  # an installed wheel
        return packaged
    return _CHECKOUT  # a source checkout: the repository's configs/ folder


#: folder holding the shipped files: ``mrta_env/configs`` of an installed wheel, or the
#: repository's ``configs/`` in a source checkout
CONFIG_DIR: Path = _find_config_dir()


def is_source_checkout() -> bool:
    """True when the shipped files are the repository's own ``configs/`` folder (an editable
    install or ``PYTHONPATH``), False for an installed wheel."""
    return CONFIG_DIR == _CHECKOUT


def _kind(kind: str) -> Path:
    if kind not in KINDS:
        raise ValueError(f"kind={kind!r}; allowed: {', '.join(KINDS)}")
    return CONFIG_DIR / kind


def shipped_names(kind: str) -> list[str]:
    """Names of the shipped files of ``kind`` (``"scenarios"``, ``"experiments"``, ``"models"``)."""
    folder = _kind(kind)
    return sorted(p.stem for p in folder.glob("*.yaml")) if folder.is_dir() else []


def shipped_file(kind: str, name: str) -> Path:
    """The shipped file ``name`` of ``kind`` (it may not exist; see :func:`shipped_names`)."""
    return _kind(kind) / f"{name}.yaml"


def default_output(kind: str, name: str, option: str) -> Path:
    """Where a command writes the shipped file ``name`` of ``kind`` when ``option`` is not
    given: the checkout's own file (so the code that reads the shipped file reads it next).

    An installed wheel's files belong to the installation and are never rewritten: there the
    command needs ``option`` (and the reader is told that path explicitly), so what a shipped
    name means never depends on what was run on the machine before.
    """
    if is_source_checkout():
        return shipped_file(kind, name)
    raise ConfigError(
        "arguments",
        [
            (
                option,
                str(shipped_file(kind, name)),
                f"required: the shipped {kind[:-1]} '{name}' of an installed mrta-env is not "
                f"rewritten; give {option} FILE and name that file where it is read",
            )
        ],
    )
