"""E copies of the parallel env behind one batched multi-agent API (VMAS / MPE2 style).

| Import             | ``import mrta_env; venv = mrta_env.vector_env("deadline", num_envs=8)`` |
|--------------------|----------------------------------------------------------------------|
| Copies             | E = ``num_envs``, each a :class:`~mrta_env.environment.MRTAParallelEnv` |
| Agents per copy    | n (``venv.possible_agents``, the same in every copy)                 |
| Actions            | ``(E, n)`` integers (``Discrete(K + 2)`` per agent); ``(E, n, *shape)`` for a Box |
| Observations       | ``(E, n, D + K + 2)`` float32 (flat), or per key: ``{"observation": (E, n, D), "action_mask": (E, n, K + 2)}`` (dict) |
| Masks              | ``venv.action_masks()`` and ``infos["action_mask"]``: ``(E, n, K + 2)`` bool |
| Rewards            | ``(E, n)`` float64, per agent                                        |
| Terminations, truncations | ``(E, n)`` bool                                               |
| Infos              | one array per key: ``(E, n)`` for the env's per-agent infos, ``(E,)`` for ``autoreset``; a key only some copies have comes with gymnasium's ``_key`` mask ``(E,)`` |
| Modes              | ``sync`` (a loop in this process) or ``async`` (one worker process per copy) |

The batched arrays are exactly the stacked results of E independent envs: copy ``e`` seeded
``s`` and given the action rows ``actions[e]`` returns, step for step, what
``parallel_env(scenario, **overrides)`` reset with ``seed=s`` returns for
``{agent_j: actions[e, j]}`` (tests/test_vector_env.py checks it over whole episodes).

### Spaces

``single_observation_space`` / ``single_action_space`` are one agent's spaces (those of
``parallel_env(...).observation_space("robot_0")``); ``observation_space`` / ``action_space``
are the batched ones, shaped ``(E, n, ...)`` (a ``Dict`` of batched boxes in dict observation
mode, ``MultiDiscrete`` of shape ``(E, n)`` for discrete actions).

### Autoreset: next step

As gymnasium 1.x's ``AutoresetMode.NEXT_STEP``: the step on which a copy's episode ends
returns its final observation with ``terminations``/``truncations`` set (every agent of the
copy at once: the project's agents live for the whole episode). The *next* ``step`` resets that
copy instead of stepping it: its action row is ignored, it returns the first observation of a
new episode, zero rewards, no termination or truncation, and ``infos["autoreset"][e]`` is
``True``. No final observation is lost and none travels in ``infos``. ``autoreset="same_step"``
(what SB3 expects) resets in the step that ended the episode instead and hands the final
observations in ``infos["final_observation"]`` (``None`` for copies that did not end).

### Seeding and subsets

``reset(seed=s)`` seeds copy ``e`` with ``s + e``; ``reset(seed=[s_0, ..., s_{E-1}])`` gives
each copy its own (an entry ``None``: the copy's next episode of its generator); without a seed
each copy draws its next episode seed from its own generator (as the single env does), and an
autoreset does the same, so after ``reset(seed=s)`` every following episode of every copy is
fixed. ``reset(indices=[...])`` (or a boolean mask of length E) resets only those copies; the
returned batch holds the others' last observations and infos unchanged (``infos["autoreset"]``
is ``False`` everywhere), and a seed list then has one entry per copy reset, in ``indices``'
order (an integer seed still gives copy ``e`` the seed ``s + e``).

### Async mode

One worker process per copy, started with the ``spawn`` method as every pool of the project
(:mod:`mrta_env.workers`); workers exit with the parent. An exception in a copy (sync or
async) is raised as :class:`CopyError` naming the copy's index, with the original error as
``error`` and its traceback chained; the other copies have stepped, so ``reset`` before going
on. ``close()`` stops the workers (also on garbage collection); a script that uses ``async``
needs the ``if __name__ == "__main__":`` guard.

>>> import numpy as np
>>> import mrta_env
>>> venv = mrta_env.vector_env("deadline", num_envs=3, **{"env.observation": "flat"})
>>> obs, infos = venv.reset(seed=0)
>>> obs.shape, venv.action_masks().shape  # (E, n, D + K + 2), (E, n, K + 2)
((3, 10, 61), (3, 10, 5))
>>> obs, rewards, terminations, truncations, infos = venv.step(np.zeros((3, 10), np.int64))
>>> rewards.shape, terminations.shape, infos["needs_decision"].shape
((3, 10), (3, 10), (3, 10))
>>> venv.close()
"""

from __future__ import annotations

import contextlib
import functools
import multiprocessing
import os
import traceback
from collections.abc import Callable, Sequence
from typing import Annotated, Any, Literal, cast

import cloudpickle
import gymnasium
import numpy as np
from gymnasium import spaces
from pydantic import Field

from mrta_env.config_errors import ConfigError, validate
from mrta_env.schema import StrictModel, Whole
from mrta_env.workers import START_METHOD, _init_worker

__all__ = ["CopyError", "VectorEnv", "vector_env", "MAX_ENVS", "AUTORESET_MODES"]

#: the most copies one vector env runs
MAX_ENVS = 4096
#: the largest seed a copy's ``reset`` takes (the env's own bound)
MAX_SEED = 2**63 - 1
#: ``autoreset`` values: next step (default, gymnasium's NEXT_STEP) or same step (SB3's)
AUTORESET_MODES = ("next_step", "same_step")
#: seconds ``close`` waits for a worker to exit before it is terminated
CLOSE_TIMEOUT = 10.0


class _Arguments(StrictModel):
    """``vector_env``'s own arguments."""

    num_envs: Annotated[
        Whole, Field(ge=1, le=MAX_ENVS, description=f"an integer 1 .. {MAX_ENVS} (env copies)")
    ]
    mode: Annotated[Literal["sync", "async"], Field(description='"sync" or "async"')] = "sync"
    autoreset: Annotated[
        Literal["next_step", "same_step"], Field(description='"next_step" or "same_step"')
    ] = "next_step"


class _Seed(StrictModel):
    seed: Annotated[
        Annotated[Whole, Field(ge=0, le=MAX_SEED)] | None,
        Field(description="an integer 0 .. 2**63-1, or None (the copy's next episode)"),
    ] = None


class CopyError(RuntimeError):
    """Copy ``index`` of a vector env raised ``error`` (its traceback is chained as
    ``__cause__``; from a worker process, as text)."""

    def __init__(self, index: int, error: BaseException):
        super().__init__(f"env copy {index} failed: {type(error).__name__}: {error}")
        self.index = index
        self.error = error


class _RemoteTraceback(Exception):
    """A worker's traceback, as text (the ``__cause__`` of the re-raised error)."""

    def __init__(self, tb: str):
        super().__init__(tb)
        self.tb = tb

    def __str__(self) -> str:
        return self.tb


# --------------------------------------------------------------------------- one copy


def _stack_obs(obs: dict[str, Any], agents: Sequence[str]) -> Any:
    first = obs[agents[0]]
    if isinstance(first, dict):
        return {k: np.stack([np.asarray(obs[a][k]) for a in agents]) for k in first}
    return np.stack([np.asarray(obs[a]) for a in agents])


def _stack_infos(infos: dict[str, dict], agents: Sequence[str]) -> dict[str, np.ndarray]:
    rows = [infos.get(a) or {} for a in agents]
    out = {}
    for k in rows[0]:
        values = [row.get(k) for row in rows]
        try:
            out[k] = np.asarray(values)
        except ValueError:  # ragged values: kept one per agent
            arr = np.empty(len(values), object)
            arr[:] = values
            out[k] = arr
    return out


class _Copy:
    """One env copy and its autoreset state: the code both modes run (in this process or in a
    worker). Its results are batched arrays over the copy's agents."""

    def __init__(self, env_fn: Callable[[], Any], autoreset: str):
        self.env = env_fn()
        self.agents = list(self.env.possible_agents)
        self.n = len(self.agents)
        self.discrete = isinstance(self.env.action_space(self.agents[0]), spaces.Discrete)
        self.same_step = autoreset == "same_step"
        self.pending = False  # the last step ended the episode: the next step resets
        self.zeros = np.zeros(self.n)
        self.false = np.zeros(self.n, bool)

    def _masks(self, obs: Any, infos: dict[str, np.ndarray]) -> np.ndarray | None:
        fn = getattr(self.env, "action_masks", None)
        if fn is not None:
            return np.asarray(fn(), bool)
        if isinstance(obs, dict) and "action_mask" in obs:
            return obs["action_mask"].astype(bool)
        if "action_mask" in infos:
            return infos["action_mask"].astype(bool)
        return None

    def _check_agents(self, obs: dict[str, Any]) -> None:
        missing = [a for a in self.agents if a not in obs]
        if missing:
            raise RuntimeError(
                f"no observation for agent(s) {missing}: every agent must live for the whole "
                "episode"
            )

    def reset(self, seed: int | None, options: dict | None) -> tuple:
        obs, infos = self.env.reset(seed=seed, options=options)
        self._check_agents(obs)
        self.pending = False
        o, i = _stack_obs(obs, self.agents), _stack_infos(infos, self.agents)
        return o, self.zeros, self.false, self.false, i, self._masks(o, i), True, None

    def step(self, row: np.ndarray) -> tuple:
        if self.pending:  # next-step autoreset: the row is ignored
            return self.reset(None, None)
        if self.discrete:
            acts = dict(zip(self.agents, row.tolist(), strict=True))  # Python ints
        else:
            acts = {a: row[j] for j, a in enumerate(self.agents)}
        obs, rewards, terms, truncs, infos = self.env.step(acts)
        agents = self.agents
        r = np.array([rewards[a] for a in agents], np.float64)
        te = np.array([bool(terms[a]) for a in agents])
        tr = np.array([bool(truncs[a]) for a in agents])
        done = not self.env.agents
        if not done:
            self._check_agents(obs)
        o, i = _stack_obs(obs, agents), _stack_infos(infos, agents)
        if done and self.same_step:
            ro, _, _, _, ri, rm, _, _ = self.reset(None, None)
            return ro, r, te, tr, ri, rm, False, (o, i)
        self.pending = done
        return o, r, te, tr, i, self._masks(o, i), False, None

    def call(self, name: str, args: tuple, kwargs: dict) -> Any:
        attr = getattr(self.env, name)
        return attr(*args, **kwargs) if callable(attr) else attr

    def get_attr(self, name: str) -> Any:
        return getattr(self.env, name)

    def set_attr(self, name: str, value: Any) -> None:
        setattr(self.env, name, value)

    def apply(self, fn: Callable[..., Any], args: tuple) -> Any:
        return fn(self.env, *args)

    def describe(self) -> tuple:
        a = self.agents[0]
        return self.agents, self.env.observation_space(a), self.env.action_space(a)

    def close(self) -> None:
        self.env.close()


def _worker(remote: Any, parent_remote: Any, payload: bytes, autoreset: str, parent: int) -> None:
    """A worker process's loop: build the copy, then answer ``(command, args)`` messages with
    ``("ok", result)`` or ``("error", (exception or None, text, traceback))``."""
    _init_worker(parent)
    parent_remote.close()
    copy: _Copy | None = None
    try:
        while True:
            try:
                cmd, args = remote.recv()
            except (EOFError, KeyboardInterrupt):
                return
            try:
                if cmd == "init":
                    copy = _Copy(cloudpickle.loads(payload), autoreset)
                    result: Any = copy.describe()
                elif cmd == "close":
                    if copy is not None:
                        copy.close()
                    remote.send(("ok", None))
                    return
                else:
                    result = getattr(copy, cmd)(*args)
                remote.send(("ok", result))
            except Exception as exc:  # sent back: the parent raises it with the copy's index
                tb = traceback.format_exc()
                try:
                    blob = cloudpickle.dumps(exc)
                except Exception:
                    blob = None
                remote.send(("error", (blob, f"{type(exc).__name__}: {exc}", tb)))
    finally:
        remote.close()


# --------------------------------------------------------------------------- the vector env


class VectorEnv:
    """E copies of a ParallelEnv (built by ``env_fns``) as one batched multi-agent env; see the
    module docstring. :func:`vector_env` builds one from a scenario.

    :param env_fns: one zero-argument factory per copy, each returning a PettingZoo
        ``ParallelEnv`` whose agents live for the whole episode and share their spaces (with
        ``mode="async"`` the factories are shipped to the workers with cloudpickle).
    :param mode: ``"sync"`` (every copy in this process) or ``"async"`` (a worker process each).
    :param autoreset: ``"next_step"`` (default) or ``"same_step"``.
    """

    metadata = {"autoreset_mode": gymnasium.vector.AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        env_fns: Sequence[Callable[[], Any]],
        mode: str = "sync",
        autoreset: str = "next_step",
    ):
        args = validate(
            _Arguments,
            {"num_envs": len(env_fns), "mode": mode, "autoreset": autoreset},
            "vector_env argument",
        )
        self.num_envs: int = args.num_envs
        self.mode: str = args.mode
        self.autoreset: str = args.autoreset
        if self.autoreset == "same_step":
            self.metadata = {"autoreset_mode": gymnasium.vector.AutoresetMode.SAME_STEP}
        self.closed = False
        self._copies: list[_Copy] = []
        self._remotes: list[Any] = []
        self._procs: list[Any] = []
        if self.mode == "sync":
            self._copies = [_Copy(fn, self.autoreset) for fn in env_fns]
            described = [c.describe() for c in self._copies]
        else:
            ctx = multiprocessing.get_context(START_METHOD)
            for fn in env_fns:
                remote, work_remote = ctx.Pipe()
                proc = ctx.Process(
                    target=_worker,
                    args=(work_remote, remote, cloudpickle.dumps(fn), self.autoreset, os.getpid()),
                    daemon=True,
                )
                proc.start()
                work_remote.close()
                self._remotes.append(remote)
                self._procs.append(proc)
            try:
                described = self._broadcast("init", [()] * self.num_envs)
            except BaseException:
                self.close()
                raise
        agents, obs_space, act_space = described[0]
        for e, (a, o, s) in enumerate(described[1:], start=1):
            if a != agents or o != obs_space or s != act_space:
                self.close()
                raise ValueError(
                    f"env_fns[{e}] builds an env with other agents or spaces than env_fns[0]: "
                    "every copy must be the same env"
                )
        #: the agents of every copy, in the order of the batch's second axis
        self.possible_agents: list[str] = list(agents)
        self.n: int = len(agents)
        self.single_observation_space: gymnasium.Space = obs_space
        self.single_action_space: gymnasium.Space = act_space
        self.observation_space = _batch(obs_space, (self.num_envs, self.n))
        self.action_space = _batch(act_space, (self.num_envs, self.n))
        self._discrete = isinstance(act_space, spaces.Discrete)
        self._results: list[tuple | None] = [None] * self.num_envs
        self._masks: np.ndarray | None = None

    # ------------------------------------------------------------------ transport

    def _raise(self, index: int, payload: tuple) -> None:
        blob, text, tb = payload
        error: BaseException | None = None
        if blob is not None:
            try:
                error = cloudpickle.loads(blob)
            except Exception:
                error = None
        if not isinstance(error, BaseException):
            error = RuntimeError(text)
        raise CopyError(index, error) from _RemoteTraceback(tb)

    def _broadcast(self, cmd: str, per_copy: Sequence[tuple], indices: Sequence[int] | None = None):
        """Run ``cmd`` with ``per_copy[j]`` on copy ``indices[j]`` (default: every copy) and
        return the results in that order; the first failure raises :class:`CopyError`."""
        if self.closed:
            raise RuntimeError("the vector env is closed")
        idx = list(range(self.num_envs)) if indices is None else list(indices)
        if self.mode == "sync":
            out = []
            for e, args in zip(idx, per_copy, strict=True):
                try:
                    out.append(getattr(self._copies[e], cmd)(*args))
                except Exception as exc:
                    raise CopyError(e, exc) from exc
            return out
        for e, args in zip(idx, per_copy, strict=True):
            try:
                self._remotes[e].send((cmd, args))
            except (BrokenPipeError, OSError) as exc:
                raise CopyError(e, RuntimeError(self._dead(e))) from exc
        answers, failure = [], None
        for e in idx:  # every answer is read, so the pipes stay in step after a failure
            try:
                answers.append(self._remotes[e].recv())
            except (EOFError, OSError):
                answers.append(("error", (None, self._dead(e), "")))
            if answers[-1][0] != "ok" and failure is None:
                failure = (e, answers[-1][1])
        if failure is not None:
            self._raise(*failure)
        return [result for _, result in answers]

    def _dead(self, e: int) -> str:
        proc = self._procs[e]
        proc.join(0.1)
        return f"the worker process of copy {e} exited (exit code {proc.exitcode})"

    # ------------------------------------------------------------------ batching

    def _batch_results(self, fresh: dict[int, tuple], stepped: bool) -> tuple:
        for e, r in fresh.items():
            self._results[e] = r
        # every copy has reported by now (reset fills them all, and a step's copies replace theirs)
        res = cast(list[tuple], self._results)
        first = res[0]
        if isinstance(first[0], dict):
            obs: Any = {k: np.stack([r[0][k] for r in res]) for k in first[0]}
        else:
            obs = np.stack([r[0] for r in res])
        rewards = np.stack([r[1] for r in res])
        terms = np.stack([r[2] for r in res])
        truncs = np.stack([r[3] for r in res])
        infos = _batch_infos([r[4] for r in res])
        self._masks = None if first[5] is None else np.stack([r[5] for r in res])
        if self._masks is not None:
            infos["action_mask"] = self._masks
        infos["autoreset"] = np.array(
            [bool(r[6]) and e in fresh and stepped for e, r in enumerate(res)]
        )
        if self.autoreset == "same_step" and stepped:
            infos["final_observation"] = [
                fresh[e][7][0] if e in fresh and fresh[e][7] is not None else None
                for e in range(self.num_envs)
            ]
            infos["final_info"] = [
                fresh[e][7][1] if e in fresh and fresh[e][7] is not None else None
                for e in range(self.num_envs)
            ]
        return obs, rewards, terms, truncs, infos

    # ------------------------------------------------------------------ API

    def reset(
        self,
        seed: int | Sequence[int | None] | None = None,
        options: dict | None = None,
        indices: Sequence[int] | np.ndarray | None = None,
    ) -> tuple[Any, dict[str, Any]]:
        """Reset every copy, or only ``indices`` (copy indices, or a boolean mask of length
        E); returns the whole batch ``(observations, infos)``. ``seed``: an integer ``s``
        (copy ``e`` gets ``s + e``), one seed per copy reset (in ``indices``' order; ``None``
        entries draw from the copy's generator), or ``None``."""
        idx = self._indices(indices)
        seeds = self._seeds(seed, idx)
        if indices is not None and any(r is None for r in self._results):
            untouched = sorted(set(range(self.num_envs)) - set(idx))
            if any(self._results[e] is None for e in untouched):
                raise RuntimeError(
                    "reset(indices=...) before a first reset of every copy: call reset() first"
                )
        results = self._broadcast("reset", [(s, options) for s in seeds], idx)
        obs, _, _, _, infos = self._batch_results(dict(zip(idx, results, strict=True)), False)
        return obs, infos

    def step(self, actions: Any) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray, dict]:
        """Step every copy with its row of ``actions`` (``(E, n)`` integers, or
        ``(E, n, *shape)`` for Box actions); returns ``(observations, rewards, terminations,
        truncations, infos)``, batched as the module docstring says."""
        if any(r is None for r in self._results):
            raise RuntimeError("step() called before reset()")
        acts = self._check_actions(actions)
        results = self._broadcast("step", [(acts[e],) for e in range(self.num_envs)])
        return self._batch_results(dict(enumerate(results)), True)

    def action_masks(self) -> np.ndarray:
        """``(E, n, A)`` bool: every agent's valid actions now (the copies' ``action_masks()``
        when the env has one, else its ``action_mask``); all valid for an env without masks."""
        if any(r is None for r in self._results):
            raise RuntimeError("action_masks() called before reset()")
        if self._masks is None:
            if not self._discrete:
                raise RuntimeError("the env's actions are not discrete: it has no action masks")
            space = self.single_action_space
            assert isinstance(space, spaces.Discrete)
            return np.ones((self.num_envs, self.n, int(space.n)), bool)
        return self._masks

    def call(self, name: str, *args: Any, indices: Sequence[int] | None = None, **kwargs) -> list:
        """``env.name(*args, **kwargs)`` (or the attribute's value) of each copy."""
        idx = self._indices(indices)
        return self._broadcast("call", [(name, args, kwargs)] * len(idx), idx)

    def get_attr(self, name: str, indices: Sequence[int] | None = None) -> list:
        """Attribute ``name`` of each copy's env."""
        idx = self._indices(indices)
        return self._broadcast("get_attr", [(name,)] * len(idx), idx)

    def set_attr(self, name: str, value: Any, indices: Sequence[int] | None = None) -> None:
        """Set attribute ``name`` of each copy's env to ``value``."""
        idx = self._indices(indices)
        self._broadcast("set_attr", [(name, value)] * len(idx), idx)

    def apply(self, fn: Callable[..., Any], *args: Any, indices: Sequence[int] | None = None):
        """``fn(env, *args)`` on each copy's env, where it lives (``fn`` must be picklable for
        ``async``)."""
        idx = self._indices(indices)
        return self._broadcast("apply", [(fn, args)] * len(idx), idx)

    def close(self) -> None:
        """Close every copy and stop the workers (idempotent)."""
        if self.closed:
            return
        self.closed = True
        for c in self._copies:
            c.close()
        for remote in self._remotes:
            with contextlib.suppress(BrokenPipeError, OSError):
                remote.send(("close", None))
        for remote, proc in zip(self._remotes, self._procs, strict=True):
            try:
                if remote.poll(CLOSE_TIMEOUT):
                    remote.recv()
            except (EOFError, OSError):
                pass
            proc.join(CLOSE_TIMEOUT)
            if proc.is_alive():
                proc.terminate()
                proc.join(1.0)
            remote.close()

    def __del__(self) -> None:
        if not getattr(self, "closed", True):
            with contextlib.suppress(Exception):
                self.close()

    def __enter__(self) -> VectorEnv:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"VectorEnv(num_envs={self.num_envs}, n={self.n}, mode={self.mode!r})"

    # ------------------------------------------------------------------ checks

    def _indices(self, indices: Any) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        arr = np.asarray(indices)
        if arr.dtype == bool:
            if arr.shape != (self.num_envs,):
                raise ValueError(
                    f"indices: a boolean mask must have shape ({self.num_envs},), got {arr.shape}"
                )
            return [int(e) for e in np.flatnonzero(arr)]
        if arr.ndim != 1 or arr.dtype.kind not in "iu":
            raise ValueError(
                f"indices={indices!r}: copy indices (integers 0 .. {self.num_envs - 1}) or a "
                f"boolean mask of length {self.num_envs}"
            )
        idx = [int(e) for e in arr]
        bad = [e for e in idx if not 0 <= e < self.num_envs]
        if bad:
            raise ValueError(
                f"indices={idx!r}: {bad} out of range; copies are 0 .. {self.num_envs - 1}"
            )
        if len(set(idx)) != len(idx):
            raise ValueError(f"indices={idx!r}: a copy is named twice")
        return idx

    def _seeds(self, seed: Any, idx: list[int]) -> list[int | None]:
        if seed is None:
            return [None] * len(idx)
        if isinstance(seed, np.ndarray) and seed.ndim == 0:
            seed = seed.item()
        if isinstance(seed, (Sequence, np.ndarray)) and not isinstance(seed, (str, bytes)):
            seeds = list(seed)
            if len(seeds) != len(idx):
                raise ConfigError(
                    "reset argument",
                    [("seed", seed, f"one seed per copy reset: {len(idx)} entries (int or None)")],
                )
            return [validate(_Seed, {"seed": s}, "reset argument").seed for s in seeds]
        s = validate(_Seed, {"seed": seed}, "reset argument").seed
        if s + self.num_envs - 1 > MAX_SEED:
            raise ConfigError(
                "reset argument",
                [("seed", seed, f"seed + {self.num_envs - 1} (the last copy's) exceeds 2**63-1")],
            )
        return [s + e for e in idx]

    def _check_actions(self, actions: Any) -> np.ndarray:
        acts = np.asarray(actions)
        shape = self.single_action_space.shape
        assert shape is not None, "the action space has a shape (Discrete or Box)"
        want = (self.num_envs, self.n, *shape)
        if acts.shape != want:
            raise ValueError(
                f"actions: shape {acts.shape} given, {want} expected (copies x agents"
                + (")" if self._discrete else " x action shape)")
            )
        if self._discrete:
            if acts.dtype.kind not in "iu":
                space = self.single_action_space
                assert isinstance(space, spaces.Discrete)
                raise ValueError(
                    f"actions: dtype {acts.dtype} given; actions are integers in "
                    f"0 .. {int(space.n) - 1}"
                )
        elif acts.dtype.kind not in "fiu":
            raise ValueError(f"actions: dtype {acts.dtype} given; numbers expected")
        return acts


def _batch_infos(per_copy: list[dict[str, np.ndarray]]) -> dict[str, Any]:
    """The copies' info arrays stacked per key. A key that only some copies have (a wrapped
    env's step-only info, while another copy was just reset) is filled with zeros elsewhere
    and gets gymnasium's ``_key`` mask ``(E,)`` of the copies that have it; values whose shapes
    differ between copies stay a list."""
    keys = list(dict.fromkeys(k for info in per_copy for k in info))
    out: dict[str, Any] = {}
    for k in keys:
        have = np.array([k in info for info in per_copy])
        ref = next(info[k] for info in per_copy if k in info)
        values = [info[k] if k in info else np.zeros_like(ref) for info in per_copy]
        try:
            out[k] = np.stack(values)
        except ValueError:
            out[k] = values
        if not have.all():
            out[f"_{k}"] = have
    return out


def _batch(space: gymnasium.Space, shape: tuple[int, int]) -> gymnasium.Space:
    """One agent's space batched over copies and agents: ``(E, n, ...)``."""
    if isinstance(space, spaces.Dict):
        return spaces.Dict({k: _batch(s, shape) for k, s in space.spaces.items()})
    if isinstance(space, spaces.Discrete):
        return spaces.MultiDiscrete(
            np.full(shape, int(space.n)), start=np.full(shape, int(space.start))
        )
    if isinstance(space, spaces.Box):
        return spaces.Box(
            np.broadcast_to(space.low, (*shape, *space.shape)).copy(),
            np.broadcast_to(space.high, (*shape, *space.shape)).copy(),
            dtype=space.dtype,
        )
    raise TypeError(f"only Box, Discrete and Dict spaces can be batched, got {space}")


def vector_env(
    scenario: Any = "deadline",
    num_envs: int = 1,
    mode: str = "sync",
    *,
    max_cycles: int | None = None,
    autoreset: str = "next_step",
    **overrides: Any,
) -> VectorEnv:
    """``num_envs`` copies of ``parallel_env(scenario, max_cycles=max_cycles, **overrides)``
    as one :class:`VectorEnv` (``mode``: ``"sync"`` or ``"async"``); see the module
    docstring for shapes, autoreset and seeding. The scenario and overrides are checked once,
    here, before any copy is built."""
    from mrta_env.config import load_scenario
    from mrta_env.environment import parallel_env

    args = validate(
        _Arguments,
        {"num_envs": num_envs, "mode": mode, "autoreset": autoreset},
        "vector_env argument",
    )
    load_scenario(scenario, overrides)  # one clear error before any worker starts
    fn = functools.partial(parallel_env, scenario, max_cycles=max_cycles, **overrides)
    return VectorEnv([fn] * args.num_envs, mode=args.mode, autoreset=args.autoreset)
