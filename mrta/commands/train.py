"""``mrta train``: parameter-shared PPO on the task-choice or bid env (learning.train), then an
evaluation against every baseline on held-out seeds."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

from learning.modes import MAX_ENVS, get_mode, mode_names
from mrta.app import UsageFailure, app, fail, out_console, parse_params, parse_sets
from mrta_env.files import OutputError

__all__ = ["train", "curve"]


#: the modes and their algorithms, from the registry (learning.modes)
_MODES_HELP = "; ".join(f"{m} ({get_mode(m).description})" for m in mode_names()) + "."
_ALGOS_HELP = "The algorithm; per mode: " + "; ".join(
    f"{m}: {', '.join(get_mode(m).algos)} (default {get_mode(m).default_algo})"
    for m in mode_names()
)


@app.command()
def train(
    scenario: Annotated[str, typer.Argument(help="Preset name (see `mrta presets`) or YAML file.")],
    mode: Annotated[str, typer.Option(help=_MODES_HELP)] = "task",
    algo: Annotated[str | None, typer.Option(help=_ALGOS_HELP)] = None,
    net: Annotated[
        str,
        typer.Option(
            help="The network: mlp (the flat MLP) or set (slot-equivariant: one shared "
            "per-slot encoder with pooling over slots and robots; plays any K and team size; "
            "both backends)."
        ),
    ] = "mlp",
    timesteps: Annotated[int, typer.Option(help="Agent steps in total.", min=1)] = 100_000,
    seed: Annotated[int, typer.Option(help="Seed of the network and of training.", min=0)] = 0,
    out: Annotated[
        Path | None, typer.Option(help="Output folder (default runs/train/SCENARIO_MODE).")
    ] = None,
    envs: Annotated[
        int,
        typer.Option(
            help=f"Env copies (worker processes when > 1; at most {MAX_ENVS}).",
            min=1,
            max=MAX_ENVS,
        ),
    ] = 1,  # fmt: skip
    set_: Annotated[
        list[str] | None,
        typer.Option("--set", "-s", help="Dotted override KEY=VALUE (YAML value); repeatable."),
    ] = None,
    auction: Annotated[
        list[str] | None,
        typer.Option(help="guerrero_oliver parameter of the bid env KEY=VALUE; repeatable."),
    ] = None,
    hp: Annotated[
        list[str] | None,
        typer.Option(help="SB3 algorithm argument KEY=VALUE (n_steps, gamma, ...); repeatable."),
    ] = None,
    resume: Annotated[bool, typer.Option(help="Continue from the last checkpoint in OUT.")] = False,
    checkpoint_every: Annotated[
        int | None, typer.Option(help="Agent steps between checkpoints.", min=1)
    ] = None,
    keep_checkpoints: Annotated[
        int, typer.Option(help="Checkpoints kept, the newest (0: all, for `mrta curve`).", min=0)
    ] = 3,
    randomize: Annotated[
        list[str] | None,
        typer.Option(
            help="Training across conditions: KEY=LOW:HIGH (an integer in LOW..HIGH for an "
            "integer key, uniform otherwise) or KEY=V1,V2,... (one of the values), drawn for "
            "each episode from its seed, e.g. tasks.deadline=600:1500; repeatable. A varying "
            "team size (robots.0.count=5:20) is padded to the largest team and needs --net set."
        ),
    ] = None,
    imitate: Annotated[
        str | None,
        typer.Option(
            help="Task mode: a policy spec the network copies before PPO (behaviour cloning), "
            "e.g. guerrero_oliver:model=FILE."
        ),
    ] = None,
    imitate_episodes: Annotated[
        int, typer.Option(help="Teacher episodes (training seeds) to copy.", min=1)
    ] = 16,
    imitate_epochs: Annotated[int, typer.Option(help="Behaviour-cloning epochs.", min=1)] = 30,
    eval_seeds: Annotated[
        int,
        typer.Option(
            help="Held-out evaluation episodes per policy, on the first seeds of the selection "
            "set (4000000, ...; mrta_env.seed_sets); 0: none.",
            min=0,
        ),
    ] = 10,
    workers: Annotated[int, typer.Option(help="Evaluation episodes run at once.", min=1)] = 2,
    progress: Annotated[bool, typer.Option(help="Show progress bars.")] = True,
    backend: Annotated[
        str,
        typer.Option(
            help="Training backend: sb3 (SB3's PPO/MaskablePPO, --envs) or "
            "torchrl (mappo/ippo, --collectors; on Ray when RAY_ADDRESS is set)."
        ),
    ] = "sb3",
    collectors: Annotated[
        int,
        typer.Option(help="torchrl backend: collector workers, one env each.", min=1, max=MAX_ENVS),
    ] = 1,
) -> None:
    """Train a parameter-shared PPO policy; write OUT/model.zip, OUT/config.yaml, checkpoints,
    TensorBoard logs, and an evaluation against every baseline on held-out seeds (OUT/eval)."""
    import shlex

    from learning.randomize import parse_randomize
    from learning.train import evaluation_experiment
    from learning.train import train as run_train
    from mrta.compare import CompareError
    from mrta.compare import compare as run_compare
    from mrta_env.config import ConfigError
    from mrta_env.seed_sets import seeds_of

    out_dir = out if out is not None else Path("runs") / "train" / f"{Path(scenario).stem}_{mode}"
    if backend not in ("sb3", "torchrl"):
        fail(f"--backend {backend!r}; allowed: sb3, torchrl")
    if backend == "torchrl":
        if imitate is not None or envs != 1:
            fail("--imitate and --envs apply to --backend sb3; the torchrl backend collects on "
                 "--collectors workers")  # fmt: skip
        from learning.torchrl_backend.train import train as run_train  # noqa: F811

        if randomize:
            fail("--randomize applies to --backend sb3")
    elif collectors != 1:
        fail("--collectors applies to --backend torchrl; the sb3 backend runs --envs env "
             "copies")  # fmt: skip
    try:
        extra = ({"collectors": collectors, "net": net} if backend == "torchrl"
                 else {"envs": envs, "imitate": imitate, "imitate_episodes": imitate_episodes,
                       "imitate_epochs": imitate_epochs, "net": net,
                       "randomize": parse_randomize(randomize or []) or None})  # fmt: skip
        result = run_train(
            scenario, mode=mode, algo=algo, timesteps=timesteps, seed=seed, out=out_dir,
            overrides=parse_sets(set_ or []), resume=resume,
            auction=parse_params(auction or [], "--auction"),
            hyperparams=parse_params(hp or [], "--hp"), checkpoint_every=checkpoint_every,
            keep_checkpoints=keep_checkpoints, progress=progress,
            command=shlex.join(["mrta", *sys.argv[1:]]), **extra,
        )  # fmt: skip
    except (ConfigError, UsageFailure, OutputError, ValueError, TypeError) as exc:
        fail(str(exc))
    im = result.config.get("imitation")
    if im:
        out_console.print(
            f"imitation of {im['teacher']}: {im['decisions']} decisions from {im['episodes']} "
            f"episodes, agreement {im['agreement']:.3f}, {im['wall_time_s']:.0f} s",
            highlight=False,
        )
    out_console.print(
        f"wrote {result.model_path} ({result.num_timesteps} agent steps, "
        f"{result.env_steps_per_s:.0f} env steps/s) and {out_dir / 'config.yaml'}",
        highlight=False,
    )
    if eval_seeds == 0:
        return
    from mrta.compare import SUMMARY_FILE

    eval_dir = out_dir / "eval"
    try:
        run_compare(
            evaluation_experiment(out_dir, seeds_of("selection", eval_seeds)), eval_dir,
            workers=workers,
            progress=progress, resume=resume,
        )  # fmt: skip
    except (ConfigError, CompareError, ValueError) as exc:
        fail(str(exc))
    print((eval_dir / SUMMARY_FILE).read_text())
    out_console.print(f"wrote {eval_dir}/results.csv and summary.md", highlight=False)


def _short_spec(spec: str) -> str:
    """A policy spec for a legend: file paths among its values by their file name alone."""
    name, _, params = spec.partition(":")
    parts = []
    for item in filter(None, params.split(",")):
        key, _, value = item.partition("=")
        parts.append(f"{key}={Path(value).stem}" if "/" in value else item)
    return name + (" " + ", ".join(parts) if parts else "")


@app.command()
def curve(
    run: Annotated[Path, typer.Argument(help="A `mrta train` output folder.")],
    seeds: Annotated[
        str,
        typer.Option(
            help="Held-out seeds the checkpoints play: a seed set (selection:0-7, the default; "
            "mrta_env.seed_sets) or seeds like 4000000-4000007."
        ),
    ] = "selection:0-7",
    checkpoints: Annotated[
        Path | None, typer.Option(help="Folder of step_N.zip files (default RUN/checkpoints).")
    ] = None,
    baseline: Annotated[
        list[str] | None,
        typer.Option(
            help="Policy spec played on the same seeds and drawn as a line, e.g. "
            "guerrero_oliver:interference=polynomial; repeatable."
        ),
    ] = None,
    set_: Annotated[
        list[str] | None,
        typer.Option("--set", "-s", help="Dotted scenario override KEY=VALUE; repeatable."),
    ] = None,
    out: Annotated[Path | None, typer.Option(help="PNG to write (default RUN/curve.png).")] = None,
    workers: Annotated[int, typer.Option(help="Episodes run at once.", min=1)] = 2,
) -> None:
    """Evaluate every checkpoint of a training run on held-out seeds and draw its curve (the
    training return, and deadlines met against training minutes beside the baselines); the
    figures also go to a CSV beside the PNG."""
    import csv
    import io

    from learning.curves import evaluate_checkpoints, plot_curve
    from learning.episodes import EpisodeJob, on_time, run_episodes
    from learning.run_files import CHECKPOINTS, CURVE_FILE, MODEL_FILE, read_model_meta
    from mrta.app import user_errors
    from mrta_env.files import atomic_write_text, check_output_path
    from mrta_env.seed_sets import parse_seeds
    from mrta_env.stats import ci95

    with user_errors():
        seed_list = parse_seeds(seeds, "--seeds")
        if max(seed_list) > 2**31 - 1:
            raise UsageFailure(f"--seeds {seeds!r}: seeds up to 2**31 - 1 = {2**31 - 1}")
        overrides = parse_sets(set_ or [])
        if not (run / MODEL_FILE).is_file() and not (checkpoints or run / CHECKPOINTS).is_dir():
            raise UsageFailure(
                f"RUN {str(run)!r}: not a `mrta train` folder (no model.zip, no checkpoints/)"
            )
        png = out if out is not None else run / CURVE_FILE
        check_output_path(png, "--out", kind="file", suffixes=(".png",))
        import baselines

        specs = [baselines.parse_policy_spec(b) for b in baseline or []]
        for name, params in specs:
            baselines.make(name, **params)  # a bad spec is refused before anything runs
        rows = evaluate_checkpoints(run, seed_list, checkpoints, overrides, workers)
        meta = read_model_meta(rows[-1]["path"])
        over = {**(meta.get("overrides") or {}), **overrides}
        jobs = [EpisodeJob(meta["scenario"], over, n, p, s) for n, p in specs for s in seed_list]
        results = run_episodes(jobs, workers) if jobs else []
        refs = {}
        for i, spec in enumerate(baseline or []):
            mine = results[i * len(seed_list) : (i + 1) * len(seed_list)]
            refs[_short_spec(spec)] = {
                "deadline_met_rate": ci95([r["deadline_met_rate"] for r in mine])[0],
                "on_time": ci95([on_time(r) for r in mine])[0],
            }
        plot_curve(run, png, evaluations=rows, references=refs,
                   title=f"{run.name}: held-out seeds {seeds}")  # fmt: skip
        table = png.with_suffix(".csv")
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
        atomic_write_text(table, buf.getvalue())
    for r in rows:
        out_console.print(
            f"step {r['step']:>10,}  {r['wall_s'] / 60:6.1f} min  deadline met "
            f"{r['deadline_met_rate']:.3f} ± {r['deadline_met_rate_ci95']:.3f}  on time "
            f"{r['on_time']:.1f}",
            highlight=False,
        )
    for spec, v in refs.items():
        out_console.print(
            f"{spec}: deadline met {v['deadline_met_rate']:.3f}, on time {v['on_time']:.1f}",
            highlight=False,
        )
    out_console.print(f"wrote {png} and {table}", highlight=False)
