"""``mrta presets`` and ``mrta policies``: what is shipped and registered."""

from __future__ import annotations

from rich.table import Table

from mrta.app import app, out_console

__all__ = ["presets", "policies"]


@app.command()
def presets() -> None:
    """List the shipped scenario presets."""
    from mrta_env.config import load_scenario, preset_names

    table = Table(title="scenario presets")
    table.add_column("name")
    table.add_column("robots", justify="right")
    table.add_column("description")
    for name in preset_names():
        cfg = load_scenario(name)
        table.add_row(name, str(cfg.n_robots), " ".join(cfg.description.split()))
    out_console.print(table)


@app.command()
def policies() -> None:
    """List the registered policies and their parameters."""
    import baselines

    table = Table(title="policies (use --policy NAME:k=v,...)")
    table.add_column("name")
    table.add_column("parameters (defaults)")
    for name, params in baselines.available().items():
        table.add_row(name, ", ".join(f"{k}={v!r}" for k, v in params.items()) or "—")
    out_console.print(table)
