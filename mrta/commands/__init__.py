"""The ``mrta`` commands, one module each; importing a module registers its commands on
:data:`mrta.app.app` (:mod:`mrta.cli` imports them all)."""
