"""``python -m mrta`` and the ``mrta`` console script: check that the ``cli`` extra is
installed, then run :mod:`mrta.cli`."""

from __future__ import annotations

import importlib.util
import sys

#: modules of the ``cli`` extra (``pip install "mrta-env[cli]"``) the commands import
CLI_MODULES = ("typer", "rich", "tqdm", "pandas", "matplotlib", "imageio")


def main() -> None:
    """Console entry point (``mrta``)."""
    missing = [m for m in CLI_MODULES if importlib.util.find_spec(m) is None]
    if missing:
        print(
            f"error: the mrta command needs the 'cli' extra (missing: {', '.join(missing)}); "
            "install it with: pip install 'mrta-env[cli]'",
            file=sys.stderr,
        )
        sys.exit(2)
    from mrta.cli import main as cli_main

    cli_main()


if __name__ == "__main__":
    main()
