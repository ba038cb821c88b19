"""The episode loop, written once: reset with a seed, ``policy.reset``, ``act``/``step`` until
every agent is done, then the episode's metrics.

Every runner of the project (``mrta run``, ``mrta compare``, ``mrta bench``, the interference
fit) plays episodes through :func:`run_episode`, so they agree on what an episode is.

>>> import baselines
>>> from baselines.rollout import run_episode
>>> m = run_episode("deadline", baselines.make("greedy_nearest"), seed=0,
...                 overrides={"world.ticks": 500})
>>> m["ticks"]
500.0
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, Protocol

__all__ = ["EpisodePolicy", "run_episode"]


class EpisodePolicy(Protocol):
    """What :func:`run_episode` needs of a policy (every :class:`baselines.Policy` has it)."""

    def reset(self, env: Any) -> None: ...

    def act(self, env: Any) -> dict[str, Any]: ...


def _is_env(obj: Any) -> bool:
    return callable(getattr(obj, "step", None)) and callable(getattr(obj, "reset", None))


def run_episode(
    env: Any,
    policy: EpisodePolicy | str,
    seed: int,
    *,
    overrides: Mapping[str, Any] | None = None,
    render_mode: str | None = None,
    max_cycles: int | None = None,
    on_step: Callable[[Any], None] | None = None,
    diagnosis: bool = False,
) -> dict[str, float]:
    """Play one whole episode and return ``env.unwrapped.metrics()`` (floats, NaN = undefined).

    Parameters
    ----------
    env
        A PettingZoo ``ParallelEnv`` of this project (used as it is and left open), or a
        scenario (preset name, YAML path, mapping or config) from which an env is built with
        ``overrides``, ``render_mode`` and ``max_cycles`` (and closed at the end).
    policy
        Anything with ``reset(env)`` and ``act(env) -> {agent: action}``, or a policy spec
        ``NAME[:k=v,...]`` for :func:`baselines.make`.
    seed
        The episode seed (``env.reset(seed=seed)`` fixes the whole episode).
    on_step
        Called with the env after the reset and after every step (progress bars, frames).
    diagnosis
        Also count the policy's serve decisions per task slot and the largest coalition,
        added as the columns of :func:`baselines.diagnosis.diagnosis_columns` (counted here,
        beside the env, whose metrics stay as they are).
    """
    from baselines.base import make, parse_policy_spec
    from baselines.diagnosis import DecisionCounter

    if isinstance(policy, str):
        name, params = parse_policy_spec(policy)
        policy = make(name, **params)
    own = not _is_env(env)
    if own:
        import mrta_env

        env = mrta_env.parallel_env(
            env, render_mode=render_mode, max_cycles=max_cycles, **dict(overrides or {})
        )
    elif overrides or render_mode is not None or max_cycles is not None:
        raise ValueError(
            "overrides, render_mode and max_cycles apply only to a scenario, not an env"
        )
    try:
        env.reset(seed=int(seed))
        policy.reset(env)
        counter = DecisionCounter(env.unwrapped.K) if diagnosis else None
        if on_step is not None:
            on_step(env)
        while env.agents:
            actions = policy.act(env)
            if counter is None:
                env.step(actions)
            else:
                counter.before_step(env, actions)
                counter.after_step(env.step(actions)[4])
            if on_step is not None:
                on_step(env)
        metrics = {k: float(v) for k, v in env.unwrapped.metrics().items()}
        return metrics if counter is None else {**metrics, **counter.metrics(env)}
    finally:
        if own:
            env.close()
