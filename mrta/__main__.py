"""``python -m mrta``: the ``mrta`` command."""

from mrta.cli import main

main()
