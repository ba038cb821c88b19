"""Versioned names of the shipped presets and their entries in PettingZoo's registry.

Each preset is an env with a version, as in PettingZoo and MPE2: a module
``mrta_env.<preset>_v<N>`` exposes ``env``, ``parallel_env`` and ``raw_env`` (the preset with
keyword overrides), its ``metadata["name"]`` is ``<preset>_v<N>``, and importing ``mrta_env``
registers ``mrta/<preset>_v<N>`` for ``pettingzoo.make("parallel" | "aec", ...)`` and, with
gymnasium, ``mrta/<preset>-v<N>`` for ``gymnasium.make_vec`` (agents as slots:
:mod:`mrta_env.gymnasium_vector`). A preset's
version goes up when its dynamics, spaces or rewards change in a way that breaks comparisons
with earlier results; a new preset is one YAML file, one line in :data:`PRESET_VERSIONS` and a
three-line module (its functions made by :func:`mrta_env.versioned.preset_api`). This module
imports no env: the env reads its names from here.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

__all__ = [
    "NAMESPACE",
    "PRESET_VERSIONS",
    "env_name",
    "gymnasium_id",
    "register_envs",
    "versioned_name",
]

#: registry namespace: ``mrta/deadline_v2``
NAMESPACE = "mrta"
#: version of every shipped preset (one source: the modules, metadata and registry follow it)
PRESET_VERSIONS: dict[str, int] = {
    "deadline": 2,
    "dynamic_assignment": 2,
    "interference": 2,
    "priorities": 2,
}
#: ``metadata["name"]`` of an env built from anything but a preset name
GENERIC_NAME = "mrta_env_v0"


def versioned_name(preset: str) -> str:
    """``deadline`` -> ``deadline_v2``."""
    return f"{preset}_v{PRESET_VERSIONS[preset]}"


def gymnasium_id(preset: str) -> str:
    """``deadline`` -> ``mrta/deadline-v2`` (gymnasium's id syntax: the version after ``-v``)."""
    return f"{NAMESPACE}/{preset}-v{PRESET_VERSIONS[preset]}"


def env_name(scenario: Any) -> str:
    """``metadata["name"]`` of an env built from ``scenario``: the versioned preset name for a
    preset name (overrides are parameters of the preset, as MPE2's ``N``), else
    :data:`GENERIC_NAME`."""
    if isinstance(scenario, str) and scenario in PRESET_VERSIONS and not Path(scenario).is_file():
        return versioned_name(scenario)
    return GENERIC_NAME


@functools.cache
def register_envs() -> None:
    """Register every preset as ``mrta/<preset>_v<N>`` in PettingZoo's AEC and parallel
    registries (PettingZoo versions without a registry are left alone), and as
    ``mrta/<preset>-v<N>`` in gymnasium's, with a ``vector_entry_point`` only (one copy is n
    agents, not a gymnasium ``Env``). Idempotent."""
    import gymnasium
    import pettingzoo

    for preset in PRESET_VERSIONS:
        gymnasium.register(
            gymnasium_id(preset),
            vector_entry_point="mrta_env.gymnasium_vector:make_vec",
            kwargs={"scenario": preset},
        )
    register = getattr(pettingzoo, "register", None)
    if register is None:
        return
    for preset in PRESET_VERSIONS:
        name = versioned_name(preset)
        for kind, fn in (("aec", "env"), ("parallel", "parallel_env")):
            register(kind, f"{NAMESPACE}/{name}", entry_point=f"mrta_env.{name}:{fn}")
