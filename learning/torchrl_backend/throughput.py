"""Collection and training throughput of the torchrl backend against the raw env, measured in
the same run (``mrta bench``'s ``torchrl`` item, :mod:`mrta.bench.torchrl`).

A *frame* is one env step of the whole team. :func:`collection_frames_per_s` times a
collector (``local``: ``MultiSyncCollector``; ``ray``: ``RayCollector`` on the Ray this
process is connected to) with an untrained actor over ``batches`` batches after one untimed
batch (the workers' start and first steps are not counted), the weights pushed after every
batch as training does. :func:`training_frames_per_s` trains MAPPO and reports the frames/s
of the training loop (collection and the learner's updates; the workers' start excluded), the
learner's update cost and the bytes of weights each update sends to every worker.
"""

from __future__ import annotations

import tempfile
import time
from typing import Any

__all__ = ["collection_frames_per_s", "training_frames_per_s", "weight_bytes"]


def weight_bytes(module: Any) -> int:
    """The bytes of ``module``'s parameters and buffers (what one weight push sends)."""
    import torch

    return int(sum(t.numel() * t.element_size() for t in
                   [*module.parameters(), *module.buffers()] if isinstance(t, torch.Tensor)))  # fmt: skip


def collection_frames_per_s(
    kind: str, workers: int, scenario: Any = "deadline", mode: str = "task",
    frames_per_worker: int = 256, batches: int = 4, overrides: dict[str, Any] | None = None,
    seed: int = 0,
) -> dict[str, Any]:  # fmt: skip
    """Frames/s of ``workers`` collector workers of ``kind`` (see the module docstring)."""
    import torch

    from learning.torchrl_backend.envs import env_factory
    from learning.torchrl_backend.nets import SharedActor
    from learning.torchrl_backend.train import make_collector, push_weights, sampler
    from learning.train import make_env

    probe = make_env(mode, scenario, overrides, {})
    a = probe.possible_agents[0]
    inputs, space = int(probe.observation_space(a).shape[0]), probe.action_space(a)
    probe.close()
    continuous = not hasattr(space, "n")
    actor = SharedActor(inputs, int(space.shape[0]) if continuous else int(space.n), [64, 64],
                        torch.nn.Tanh, continuous)  # fmt: skip
    policy = sampler(actor, mode == "task")
    factories = [env_factory(mode, scenario, overrides or {}, {}, seed + i) for i in range(workers)]
    fpb = frames_per_worker * workers
    t0 = time.perf_counter()
    collector = make_collector(kind, factories, policy, fpb, fpb * (batches + 1))
    push_weights(collector, policy)
    startup = time.perf_counter() - t0
    frames, t_first = 0, None
    try:
        for i, td in enumerate(collector):
            push_weights(collector, policy)
            if i == 0:
                t_first = time.perf_counter()
                continue
            frames += int(td.numel())
            if i >= batches:
                break
        wall = time.perf_counter() - t_first
    finally:
        collector.shutdown()
    return {"collection": kind, "workers": workers, "frames": frames,
            "frames_per_s": round(frames / wall, 1), "startup_s": round(startup, 1)}  # fmt: skip


def training_frames_per_s(
    workers: int, scenario: Any = "deadline", mode: str = "task", timesteps: int = 20_480,
    n_steps: int = 256, kind: str = "local", overrides: dict[str, Any] | None = None,
) -> dict[str, Any]:  # fmt: skip
    """MAPPO's training frames/s on ``workers`` collector workers, its learner's update cost
    and its weights' bytes per update (see the module docstring)."""
    from learning.torchrl_backend.train import train

    with tempfile.TemporaryDirectory() as tmp:
        res = train(scenario, mode=mode, algo="mappo", timesteps=timesteps, out=tmp,
                    collectors=workers, overrides=overrides, hyperparams={"n_steps": n_steps},
                    progress=False, checkpoint_every=timesteps, collection=kind)  # fmt: skip
    cfg = res.config
    n = cfg["shape"]["robots"]
    frames = res.num_timesteps / n
    batches = max(1, round(frames / (n_steps * workers)))
    return {
        "collection": kind, "workers": workers, "frames": int(frames),
        "frames_per_s": round(res.env_steps_per_s, 1),
        "collect_frames_per_s": cfg["collect_frames_per_s"],
        "update_s_per_batch": round(cfg["update_s"] / batches, 3),
        "update_ms_per_1000_samples": round(1000 * cfg["update_s"] / max(1, res.num_timesteps)
                                            * 1000, 2),  # fmt: skip
        "weight_bytes_per_update": weight_bytes(res.model.actor),
        "startup_s": cfg["startup_s"],
    }  # fmt: skip
