"""Item 9: the torchrl backend's collection and training frames/s (a frame = one env step of
the whole team) on the ``deadline`` preset in task mode, with 1 and 2 ``MultiSyncCollector``
workers and with 2 ``RayCollector`` workers on a local Ray, against the raw env's steps/s in the
same run (:mod:`learning.torchrl_backend.throughput`); skipped when torchrl is missing (the
Ray rows when Ray is).

Targets: 2 MultiSync workers collect at >= 0.8 of twice one worker's rate (linear scaling), and
MAPPO trains at >= 0.5 of the raw env's steps/s (the SB3 item's target, P9) on 1 worker. The
Ray figure is reported as measured: its daemons share the cores with the workers."""

from __future__ import annotations

from typing import Any

from mrta.bench.common import fmt, progress_bar, yes

__all__ = ["KEY", "TITLE", "SCALING_TARGET", "TRAINING_TARGET", "run", "report_rows"]

KEY = "torchrl"
TITLE = "torchrl backend collection and training vs raw env"
#: frames/s of 2 MultiSync workers over twice one worker's
SCALING_TARGET = 0.8
#: MAPPO training frames/s over the raw env's steps/s
TRAINING_TARGET = 0.5


def run(quick: bool = False, progress: bool = True) -> dict[str, Any]:
    """The item's figures (module docstring); ``meets_target`` None when torchrl is missing or
    the run is quick."""
    try:
        import tensordict  # noqa: F401
        import torchrl  # noqa: F401

        from learning.throughput import raw_steps_per_s
        from learning.torchrl_backend.throughput import (
            collection_frames_per_s,
            training_frames_per_s,
        )
    except ImportError as exc:
        return {"target": SCALING_TARGET, "meets_target": None,
                "note": f"torchrl is not installed ({exc.name}): pip install "
                        "'mrta-env[integrations]'"}  # fmt: skip
    fpw, batches = (64, 2) if quick else (256, 4)
    timesteps = 2_560 if quick else 20_480
    raw_steps = 200 if quick else 1000
    before = raw_steps_per_s("deadline", "task", raw_steps)
    rows: list[dict[str, Any]] = []
    plan = [("collect", "local", 1), ("collect", "local", 2), ("collect", "ray", 2),
            ("train", "local", 1), ("train", "local", 2)]  # fmt: skip
    for what, kind, workers in progress_bar(plan, progress, "torchrl", len(plan)):
        started = False
        if kind == "ray":
            try:
                import ray
            except ImportError as exc:
                rows.append({"what": what, "collection": kind, "workers": workers,
                             "skipped": f"ray is not installed ({exc.name})"})  # fmt: skip
                continue
            if not ray.is_initialized():
                ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
                started = True
        try:
            if what == "collect":
                r = collection_frames_per_s(kind, workers, frames_per_worker=fpw, batches=batches)
            else:
                r = training_frames_per_s(workers, timesteps=timesteps, n_steps=fpw, kind=kind)
        finally:
            if started:
                ray.shutdown()
        rows.append({"what": what, **r})
    after = raw_steps_per_s("deadline", "task", raw_steps)
    raw = (before + after) / 2
    for r in rows:
        if "frames_per_s" in r:
            r["ratio_to_raw"] = round(r["frames_per_s"] / raw, 3)
    by = {(r["what"], r["collection"], r["workers"]): r for r in rows}
    one, two = by[("collect", "local", 1)], by[("collect", "local", 2)]
    scaling = two["frames_per_s"] / (2 * one["frames_per_s"])
    train1 = by[("train", "local", 1)]
    out: dict[str, Any] = {
        "raw_env_steps_per_s": round(raw, 1),
        "raw_before_after": (round(before, 1), round(after, 1)),
        "rows": rows,
        "scaling_1_to_2": round(scaling, 3),
        "training_ratio": train1["ratio_to_raw"],
        "target": SCALING_TARGET,
        "training_target": TRAINING_TARGET,
        "meets_scaling": bool(scaling >= SCALING_TARGET),
        "meets_training": bool(train1["ratio_to_raw"] >= TRAINING_TARGET),
    }
    out["meets_target"] = None if quick else (out["meets_scaling"] and out["meets_training"])
    if quick:
        out["note"] = f"quick run: {fpw} frames per worker per batch, {batches} timed batches"
    return out


def report_rows(result: dict[str, Any], quick: bool) -> list[str]:
    """One row per measurement, then the two targets."""
    if "rows" not in result:
        return []
    raw = result["raw_env_steps_per_s"]
    rows = []
    for r in result["rows"]:
        name = (f"torchrl {'collection' if r['what'] == 'collect' else 'MAPPO training'} "
                f"frames/s, {r['workers']} {r['collection']} worker(s), `deadline` task mode")  # fmt: skip
        if "skipped" in r:
            rows.append(f"| {name} | skipped ({r['skipped']}) | | | | |")
            continue
        rows.append(f"| {name} | {fmt(r['frames_per_s'])} | raw env {fmt(raw)} | "
                    f"{r['ratio_to_raw']:.2f} | | |")  # fmt: skip
    judged = None if quick else result["meets_scaling"]
    rows.append(f"| torchrl scaling 1 -> 2 MultiSync workers (collection) | | linear | "
                f"{result['scaling_1_to_2']:.2f} | ≥ {SCALING_TARGET:g} | {yes(judged)} |")  # fmt: skip
    judged = None if quick else result["meets_training"]
    rows.append(f"| torchrl MAPPO training (1 worker) vs raw env | | | "
                f"{result['training_ratio']:.2f} | ≥ {TRAINING_TARGET:g} | {yes(judged)} |")  # fmt: skip
    return rows
