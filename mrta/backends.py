"""Where a sweep's episodes run: a local process pool (:mod:`mrta_env.workers`) or Ray tasks.

Both call :func:`run_episode` (a module-level function of plain arguments, so a pool or Ray can
ship it) and hand every finished episode to ``on_result`` in the main process, which saves it
at once.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from mrta.errors import CompareError
from mrta.grid import Episode

__all__ = ["BACKENDS", "run_episode", "run_local", "run_ray"]

OnResult = Callable[[Episode, dict[str, float]], None]
#: policy key -> {path: sha256} of the files behind its model hash
PolicyFiles = Mapping[str, Mapping[str, str | None]]


def run_episode(
    scenario: str | Mapping[str, Any],
    overrides: Mapping[str, Any] | None,
    policy_name: str,
    params: Mapping[str, Any] | None,
    seed: int,
    files: Mapping[str, str | None] | None = None,
    collect: Callable[[Any], dict[str, Any]] | None = None,
) -> dict[str, Any]:
    """Run one whole episode and return ``env.unwrapped.metrics()`` (floats, NaN = undefined)
    and the policy's decision counts (:mod:`baselines.diagnosis`).

    ``scenario`` is a preset name, a YAML path or a mapping (a resolved scenario);
    ``overrides`` dotted keys applied in order (the grid point); ``files`` the policy's model
    files with the SHA-256 the sweep recorded for them, checked once the episode has run
    (``ValueError`` if one changed: :func:`mrta.provenance.check_unchanged`); ``collect(env)``
    (a module-level function) adds what it returns from the finished env to the metrics."""
    import baselines
    import mrta_env
    from baselines.rollout import run_episode as play
    from mrta.provenance import check_unchanged

    policy = baselines.make(policy_name, **dict(params or {}))
    env = mrta_env.parallel_env(scenario, **dict(overrides or {}))
    try:
        metrics: dict[str, Any] = play(env, policy, seed, diagnosis=True)
        extra = collect(env) if collect is not None else {}
    finally:
        env.close()
    check_unchanged(files or {})
    return {**metrics, **extra}


def _failed(ep: Episode, exc: BaseException) -> CompareError:
    return CompareError(
        f"episode {ep.key} failed: {type(exc).__name__}: {exc}. The finished episodes are saved; "
        "fix the cause and run again with resume to do the rest."
    )


def _args(scenario: Mapping[str, Any], ep: Episode, files: PolicyFiles | None) -> tuple:
    mine = dict((files or {}).get(ep.policy_key, {}))
    return (dict(scenario), ep.overrides, ep.policy, ep.param_dict, ep.seed, mine)


def run_local(
    scenario: Mapping[str, Any],
    todo: Sequence[Episode],
    workers: int,
    on_result: OnResult,
    progress: bool = False,
    desc: str | None = None,
    initial: int = 0,
    job: Callable[..., dict[str, Any]] = run_episode,
    files: PolicyFiles | None = None,
) -> None:
    """Run ``todo`` on a pool of ``workers`` processes (1 = in this process); ``job`` plays
    one episode (a module-level function with :func:`run_episode`'s arguments); ``files``:
    each policy's model files, checked after every episode (:func:`run_episode`)."""
    from mrta_env.workers import JobFailed, imap

    jobs = [_args(scenario, ep, files) for ep in todo]
    try:
        for i, metrics in imap(
            job, jobs, workers, progress=progress, desc=desc, initial=initial,
            postfix=lambda i: f"{todo[i].policy} seed {todo[i].seed}",
        ):  # fmt: skip
            on_result(todo[i], metrics)
    except JobFailed as failed:
        raise _failed(todo[failed.index], failed.error) from failed.error


def run_ray(
    scenario: Mapping[str, Any],
    todo: Sequence[Episode],
    workers: int,
    on_result: OnResult,
    progress: bool = False,
    desc: str | None = None,
    initial: int = 0,
    job: Callable[..., dict[str, Any]] = run_episode,
    files: PolicyFiles | None = None,
) -> None:
    """Run ``todo`` as Ray tasks: on the cluster named by ``RAY_ADDRESS``, else on a local Ray
    started (and shut down) here with ``workers`` CPUs; an initialised Ray is used as it is.
    ``job`` plays one episode, as for :func:`run_local`."""
    try:
        import ray
    except ImportError as exc:
        raise CompareError(
            "backend 'ray' needs Ray, which is not installed: pip install 'mrta-env[ray]' "
            "(or use the local backend)"
        ) from exc
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=initial + len(todo), initial=initial, desc=desc, unit="episode")
    started = False
    if not ray.is_initialized():
        address = os.environ.get("RAY_ADDRESS")
        if address:  # a cluster: every node needs mrta-env installed
            ray.init(address=address)
        else:
            ray.init(num_cpus=max(1, workers), include_dashboard=False)
        started = True
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(job)
        refs = {remote.remote(*_args(scenario, ep, files)): ep for ep in todo}
        pending = list(refs)
        try:
            while pending:
                ready, pending = ray.wait(pending, num_returns=1)
                for ref in ready:
                    ep = refs[ref]
                    try:
                        metrics = ray.get(ref)
                    except Exception as exc:
                        cause = getattr(exc, "cause", None) or exc
                        raise _failed(ep, cause) from exc
                    on_result(ep, metrics)
                    if bar is not None:
                        bar.update(1)
        except BaseException:
            for ref in pending:
                with contextlib.suppress(Exception):  # already finished or gone
                    ray.cancel(ref, force=True)
            raise
    finally:
        if bar is not None:
            bar.close()
        if started:  # a local Ray we started is shut down; a cluster is only disconnected
            ray.shutdown()


#: backend name -> runner
BACKENDS: dict[str, Callable[..., None]] = {"local": run_local, "ray": run_ray}
