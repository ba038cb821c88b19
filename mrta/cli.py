"""The ``mrta`` command line: run an episode, list presets and policies, sweep, reproduce a
paper, fit the interference model, calibrate the world, train a policy, tune baselines, benchmark.

Every bad input (scenario file, override, policy, argument, output path) ends with one message
on stderr and exit code 2; nothing is written half-way (:mod:`mrta_env.files`). The app and
the shared error handling live in :mod:`mrta.app`; each command in a module of
:mod:`mrta.commands`, registered by importing it here. A new command is a new module there
and one name in :data:`COMMANDS`.
"""

from __future__ import annotations

import importlib
import sys

from mrta.app import UsageFailure, app, err_console

#: the modules of mrta.commands, in the order `mrta --help` lists their commands; importing one
#: registers its commands on `app`
COMMANDS = ("run", "listing", "sweeps", "fit", "calibrate", "train", "learning", "bench")
COMMANDS += ("tune_grid",)
for _name in COMMANDS:
    importlib.import_module(f"mrta.commands.{_name}")

__all__ = ["app", "main", "COMMANDS"]


def main() -> None:
    """Console entry point (``mrta``)."""
    try:
        app()
    except UsageFailure as exc:  # pragma: no cover - raised inside commands and handled there
        err_console.print(f"error: {exc}")
        sys.exit(2)


if __name__ == "__main__":
    main()
