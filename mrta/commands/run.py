"""``mrta run``: one episode, its metrics as a table or JSON, optionally an animated GIF."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table

from mrta.app import SEED_RANGE, app, jsonable, out_console, parse_sets, user_errors
from mrta_env.files import atomic_write, check_output_path

__all__ = ["run", "run_and_render"]


def run_and_render(
    scenario: str,
    policy: str = "greedy_nearest",
    seed: int = 0,
    overrides: dict[str, Any] | None = None,
    render_path: Path | None = None,
    max_frames: int = 300,
    progress: bool = True,
    max_cycles: int | None = None,
) -> dict[str, float]:
    """Run one episode of ``scenario`` with ``policy`` (``NAME[:k=v,...]``); return its metrics.

    With ``render_path`` an animated GIF of at most ``max_frames`` frames is written there
    (atomically); ``progress`` shows a tqdm bar of the ticks on stderr."""
    from tqdm import tqdm

    import baselines
    import mrta_env
    from baselines.rollout import run_episode

    name, params = baselines.parse_policy_spec(policy)
    pol = baselines.make(name, **params)
    env = mrta_env.parallel_env(
        scenario,
        render_mode="rgb_array" if render_path else None,
        max_cycles=max_cycles,
        **(overrides or {}),
    )
    ticks = env.config.world.ticks
    every = max(1, ticks // max_frames)
    frames: list[Any] = []
    state = {"next_frame": 0, "tick": 0}
    bar = tqdm(
        total=ticks, unit="tick", disable=not progress, file=sys.stderr, leave=False,
        desc=f"{env.config.name} / {name}",
    )  # fmt: skip

    def on_step(env: Any) -> None:
        tick = env.unwrapped.world.tick
        bar.update(tick - state["tick"])
        state["tick"] = tick
        if render_path and (
            not env.agents or (tick >= state["next_frame"] and len(frames) < max_frames)
        ):
            frames.append(env.render())  # every `every` ticks, and the last state
            state["next_frame"] = tick + every

    try:
        metrics = run_episode(env, pol, seed, on_step=on_step)
    finally:
        bar.close()
    if render_path:
        import imageio.v3 as iio

        fps = env.metadata["render_fps"] // 3

        def write(tmp: str) -> None:
            iio.imwrite(tmp, frames, extension=".gif", duration=int(1000 / fps), loop=0)

        atomic_write(render_path, write)
    env.close()
    return metrics


@app.command()
def run(
    scenario: Annotated[str, typer.Argument(help="Preset name (see `mrta presets`) or YAML file.")],
    policy: Annotated[
        str, typer.Option("--policy", "-p", help="NAME[:k=v,...]; see `mrta policies`.")
    ] = "greedy_nearest",
    seed: Annotated[
        int, typer.Option(help="Episode seed (fixes the whole episode).", callback=SEED_RANGE)
    ] = 0,
    set_: Annotated[
        list[str] | None,
        typer.Option("--set", "-s", help="Dotted override KEY=VALUE (YAML value); repeatable."),
    ] = None,
    render: Annotated[
        Path | None, typer.Option(help="Write an animated GIF of the episode here.")
    ] = None,
    max_cycles: Annotated[
        int | None, typer.Option(help="Stop after this many env steps.", min=1)
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the metrics as JSON.")] = False,
    progress: Annotated[bool, typer.Option(help="Show a progress bar.")] = True,
) -> None:
    """Run one episode and print its metrics."""
    with user_errors(f"--render {render}" if render is not None else None):
        overrides = parse_sets(set_ or [])
        if render is not None:
            check_output_path(render, "--render", suffixes=(".gif",))
        metrics = run_and_render(
            scenario, policy, seed, overrides, render, progress=progress and not as_json,
            max_cycles=max_cycles,
        )  # fmt: skip
    if as_json:
        print(json.dumps(jsonable(metrics), indent=2, allow_nan=False))
        return
    table = Table(title=f"{scenario} · {policy} · seed {seed}")
    table.add_column("metric")
    table.add_column("value", justify="right")
    for k, v in metrics.items():
        table.add_row(k, "—" if math.isnan(v) else f"{v:.4g}")
    out_console.print(table)
    if render is not None:
        out_console.print(f"wrote {render}")
