"""From a PettingZoo ParallelEnv to a Stable-Baselines3 ``VecEnv``, one vector slot per agent
(parameter sharing), with time limits kept as truncations.

Why not SuperSuit: its ``concat_vec_envs_v1`` (through ``pettingzoo_env_to_vec_env_v1``) folds
``truncated`` into ``done`` without ``TimeLimit.truncated``, so SB3 treats every time limit as a
terminal state and never bootstraps the value there — and every preset of this project ends on
its time limit; it also lacks ``seed``, ``has_attr``, ``env_method``, ``env_is_wrapped`` and
``action_masks``, which SB3 2.x and MaskablePPO call.

:func:`make_vec_env` runs E copies on :class:`mrta_env.vector_env.VectorEnv` (in this
process, or one spawn worker process per copy) in its same-step autoreset mode, and
:class:`VectorSlots` turns its ``(E, n, ...)`` arrays into SB3's ``VecEnv`` with one slot per
agent (``num_envs = E * n``): per-slot rewards, dones, infos (the agent's own info; when the
copy's episode ends, the final step's, plus ``TimeLimit.truncated = truncated and not
terminated`` and the slot's row of ``terminal_observation``, as SB3's own vector envs set
them), ``action_masks`` per slot, and ``get_attr``/``env_method``/``env_is_wrapped`` answered
per slot from the slot's copy. ``mrta bench``'s item ``vector`` measures the vector env against
a loop of single envs; on SB3's side it is as fast as the route it replaced, which stays
available in two layers around SB3's own vector envs:

1. :class:`StackedAgents` turns a ParallelEnv whose agents all live for the whole episode into
   one gymnasium ``Env`` with stacked observations ``(n, *obs)`` and actions ``(n, *act)``
   (``Discrete(k)`` becomes ``MultiDiscrete([k] * n)``); the per-agent rewards and infos travel
   in ``info["rewards"]`` and ``info["agents"]``; ``action_masks()`` is the wrapped env's. The
   agents' infos leave out the base env's ``action_mask`` array: the learner's masks are
   ``action_masks()`` (for the task-choice env, the decision masks), and SB3 deep-copies every
   info on every step. It passes gymnasium's ``check_env``.
2. :class:`AgentSlots` splits a ``DummyVecEnv``/``SubprocVecEnv`` of :class:`StackedAgents`
   copies into n slots each, with the same slot rules as :class:`VectorSlots`.

>>> import mrta_env
>>> venv = make_vec_env(lambda: mrta_env.parallel_env("deadline", **{"env.observation": "flat"}),
...                     envs=1)
>>> venv.num_envs  # 1 copy x 10 robots (``envs=2``: two worker processes, 20 slots)
10
>>> venv.close()
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Sequence
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv
from stable_baselines3.common.env_util import is_wrapped
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper

from mrta_env.vector_env import CopyError, VectorEnv
from mrta_env.workers import START_METHOD

__all__ = ["StackedAgents", "AgentSlots", "ScaledRewards", "VectorSlots", "make_vec_env"]

#: methods whose result is one value per agent (split over the slots, not repeated)
PER_AGENT_METHODS = ("action_masks",)


def _stack_space(space: gymnasium.Space, n: int) -> gymnasium.Space:
    if isinstance(space, spaces.Discrete):
        if space.start != 0:
            raise ValueError(f"Discrete action spaces must start at 0, got start={space.start}")
        return spaces.MultiDiscrete([int(space.n)] * n)
    if isinstance(space, spaces.Box):
        return spaces.Box(
            np.broadcast_to(space.low, (n, *space.shape)).copy(),
            np.broadcast_to(space.high, (n, *space.shape)).copy(),
            dtype=space.dtype,
        )
    raise TypeError(f"only Box and Discrete spaces can be stacked over agents, got {space}")


def _unstack_space(space: gymnasium.Space) -> gymnasium.Space:
    if isinstance(space, spaces.MultiDiscrete):
        return spaces.Discrete(int(space.nvec.flat[0]))
    assert isinstance(space, spaces.Box)
    return spaces.Box(space.low[0], space.high[0], dtype=space.dtype)


class _AgentInfos(list):
    """One step's per-agent infos. SB3's ``DummyVecEnv`` deep-copies every info on every step
    (0.3 ms a step for ten agents' small dicts, a tenth of a training step); these lists are
    built fresh each step and :class:`AgentSlots` copies each entry into its slot's own dict,
    so a deep copy may share them."""

    def __deepcopy__(self, memo: dict) -> _AgentInfos:
        return self


class StackedAgents(gymnasium.Env):
    """A ParallelEnv as one gymnasium Env, its agents stacked along the first axis.

    Every agent must share one observation space (a ``Box``) and one action space, and all of
    them must live from ``reset`` to the end of the episode (as in this project's envs);
    anything else raises ``RuntimeError`` naming what differs.

    :param env: the ParallelEnv (it is reset by this wrapper).
    """

    metadata = {"render_modes": []}

    def __init__(self, env: ParallelEnv):
        self.par = env
        self.agents_order = list(env.possible_agents)
        self.n = len(self.agents_order)
        first = self.agents_order[0]
        obs_space, act_space = env.observation_space(first), env.action_space(first)
        for a in self.agents_order[1:]:
            if env.observation_space(a) != obs_space or env.action_space(a) != act_space:
                raise RuntimeError(
                    f"agent {a!r} has other spaces than {first!r}: cannot share a policy"
                )
        if not isinstance(obs_space, spaces.Box):
            raise TypeError(f"observations must be a Box to be stacked, got {obs_space}")
        self.observation_space = _stack_space(obs_space, self.n)
        self.action_space = _stack_space(act_space, self.n)
        self._discrete = isinstance(act_space, spaces.Discrete)

    def _stack(self, obs: dict[str, Any]) -> np.ndarray:
        missing = [a for a in self.agents_order if a not in obs]
        if missing:
            raise RuntimeError(
                f"no observation for agent(s) {missing}: every agent must live for the whole episode"
            )
        return np.stack([np.asarray(obs[a]) for a in self.agents_order]).astype(
            self.observation_space.dtype
        )

    def _infos(self, infos: dict[str, Any]) -> _AgentInfos:
        return _AgentInfos(
            {k: v for k, v in infos.get(a, {}).items() if k != "action_mask"}
            for a in self.agents_order
        )

    def reset(self, seed: int | None = None, options: dict | None = None):
        """Reset the wrapped env with ``seed`` (and seed :attr:`np_random` with it, as
        gymnasium's ``Env.reset`` does; the env's own streams come from the wrapped env)."""
        super().reset(seed=seed)
        obs, infos = self.par.reset(seed=seed, options=options)
        return self._stack(obs), {"agents": self._infos(infos)}

    def step(self, action: np.ndarray):
        if self._discrete:
            acts = {a: int(action[i]) for i, a in enumerate(self.agents_order)}
        else:
            acts = {a: np.asarray(action[i]) for i, a in enumerate(self.agents_order)}
        obs, rewards, terms, truncs, infos = self.par.step(acts)
        live = set(self.par.agents)
        if live and live != set(self.agents_order):
            raise RuntimeError(
                f"agents {sorted(set(self.agents_order) - live)} left before the episode ended"
            )
        r = np.array([float(rewards[a]) for a in self.agents_order], np.float32)
        terminated = any(bool(terms[a]) for a in self.agents_order)
        truncated = any(bool(truncs[a]) for a in self.agents_order) and not terminated
        info = {"agents": self._infos(infos), "rewards": r}
        return self._stack(obs), float(r.mean()), terminated, truncated, info

    def action_masks(self) -> np.ndarray:
        """``(n, n_actions)`` bool: the wrapped env's ``action_masks()`` (all valid without one)."""
        fn = getattr(self.par, "action_masks", None)
        if fn is None:
            return np.ones((self.n, int(self.action_space.nvec[0])), bool)
        return np.asarray(fn(), bool)

    def render(self):
        return self.par.render()

    def close(self) -> None:
        self.par.close()


class ScaledRewards(VecEnvWrapper):
    """The rewards of ``venv`` multiplied by ``scale`` (``reward_scale`` of
    :class:`learning.train.HyperParams`); put outside ``VecMonitor`` so that the episode
    returns it logs stay the env's. Everything else passes through (action masks included)."""

    def __init__(self, venv: VecEnv, scale: float):
        super().__init__(venv)
        self.scale = float(scale)

    def reset(self) -> Any:
        return self.venv.reset()

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        return obs, rewards * self.scale, dones, infos

    def action_masks(self) -> np.ndarray:
        return self.venv.action_masks()  # type: ignore[attr-defined]


class AgentSlots(VecEnvWrapper):
    """Splits a VecEnv of :class:`StackedAgents` copies into one slot per agent.

    Slot ``s`` is agent ``s % n`` of copy ``s // n``.

    :param venv: a ``DummyVecEnv``/``SubprocVecEnv`` of :class:`StackedAgents`.
    :param n_agents: agents per copy.
    """

    def __init__(self, venv: VecEnv, n_agents: int):
        self.venv = venv
        self.n = int(n_agents)
        self.copies = venv.num_envs
        VecEnv.__init__(
            self,
            num_envs=self.copies * self.n,
            observation_space=_unstack_space(venv.observation_space),
            action_space=_unstack_space(venv.action_space),
        )
        self.class_attributes = dict(inspect.getmembers(self.__class__))

    def _copies_of(self, indices: Any) -> tuple[list[int], list[int]]:
        slots = list(self._get_indices(indices))
        return slots, sorted({s // self.n for s in slots})

    def reset(self) -> np.ndarray:
        obs = self.venv.reset()
        infos = getattr(self.venv, "reset_infos", [{}] * self.copies)
        self.reset_infos = [
            (info.get("agents") or [{}] * self.n)[j] for info in infos for j in range(self.n)
        ]
        return obs.reshape(self.num_envs, *obs.shape[2:])

    def step_async(self, actions: np.ndarray) -> None:
        actions = np.asarray(actions)
        self.venv.step_async(actions.reshape(self.copies, self.n, *actions.shape[1:]))

    def step_wait(self):
        obs, _, dones, infos = self.venv.step_wait()
        rewards = np.concatenate([info["rewards"] for info in infos]).astype(np.float32)
        slot_infos = []
        for info in infos:
            for j in range(self.n):
                d = dict(info["agents"][j])
                if "TimeLimit.truncated" in info:
                    d["TimeLimit.truncated"] = info["TimeLimit.truncated"]
                if "terminal_observation" in info:
                    d["terminal_observation"] = info["terminal_observation"][j]
                slot_infos.append(d)
        return (
            obs.reshape(self.num_envs, *obs.shape[2:]),
            rewards,
            np.repeat(dones, self.n),
            slot_infos,
        )

    def action_masks(self) -> np.ndarray:
        """``(num_envs, n_actions)``: every slot's mask (what MaskablePPO asks for)."""
        return np.stack(self.env_method("action_masks"))

    def env_method(self, method_name: str, *args, indices: Any = None, **kwargs) -> list[Any]:
        slots, copies = self._copies_of(indices)
        res = dict(
            zip(
                copies,
                self.venv.env_method(method_name, *args, indices=copies, **kwargs),
                strict=True,
            )
        )
        if method_name in PER_AGENT_METHODS:
            return [res[s // self.n][s % self.n] for s in slots]
        return [res[s // self.n] for s in slots]

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        slots, copies = self._copies_of(indices)
        res = dict(zip(copies, self.venv.get_attr(attr_name, copies), strict=True))
        return [res[s // self.n] for s in slots]

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        _, copies = self._copies_of(indices)
        self.venv.set_attr(attr_name, value, copies)

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        slots, copies = self._copies_of(indices)
        res = dict(zip(copies, self.venv.env_is_wrapped(wrapper_class, copies), strict=True))
        return [res[s // self.n] for s in slots]

    def seed(self, seed: int | None = None) -> Sequence[int | None]:
        """Seed the copies for their next reset: copy e gets ``seed + e`` (SB3's rule)."""
        return self.venv.seed(seed)


def _has_attr(env: Any, name: str) -> bool:
    return hasattr(env, name)


def _is_wrapped(env: Any, wrapper_class: type) -> bool:
    return is_wrapped(env, wrapper_class)


def _item(v: Any) -> Any:
    return v.item() if isinstance(v, np.generic) else v


class VectorSlots(VecEnv):
    """An SB3 ``VecEnv`` over :class:`mrta_env.vector_env.VectorEnv` (same-step autoreset),
    one slot per agent: what :class:`StackedAgents` + ``DummyVecEnv``/``SubprocVecEnv`` +
    :class:`AgentSlots` do, in one layer and with the per-agent arrays batched by the copies.

    Slot ``s`` is agent ``s % n`` of copy ``s // n``. When a copy's episode ends, each of its
    slots is done and its info is the final step's, with ``terminal_observation`` (the slot's
    row of the final observation) and ``TimeLimit.truncated = truncated and not terminated``
    (SB3's rule: PPO bootstraps the value there); the returned observation is the new
    episode's first, and ``reset_infos`` holds its infos. ``action_masks()`` and
    ``env_method("action_masks")`` are per slot (the copy's ``action_masks()`` when it has one,
    e.g. the task-choice env's decision masks); ``get_attr``/``env_method``/``env_is_wrapped``
    are answered per slot from the slot's copy. ``seed(s)`` seeds copy ``e`` with ``s + e`` at
    the next reset (SB3's rule).

    :param venv: the vector env, built with ``autoreset="same_step"``; its per-agent
        observation space must be a ``Box`` (flat observations).
    """

    def __init__(self, venv: VectorEnv):
        if venv.autoreset != "same_step":
            raise ValueError(f"venv.autoreset={venv.autoreset!r}: SB3 needs 'same_step'")
        if not isinstance(venv.single_observation_space, spaces.Box):
            raise TypeError(
                f"observations must be a Box to be stacked, got {venv.single_observation_space}"
            )
        self.venv = venv
        self.n = venv.n
        self.copies = venv.num_envs
        self._copy_seeds: list[int | None] = [None] * self.copies
        super().__init__(
            num_envs=self.copies * self.n,
            observation_space=venv.single_observation_space,
            action_space=venv.single_action_space,
        )

    # ------------------------------------------------------------------ slots

    def _flat(self, x: np.ndarray) -> np.ndarray:
        return x.reshape(self.num_envs, *x.shape[2:])

    def _slot_infos(self, infos: dict[str, Any]) -> list[dict[str, Any]]:
        keys = [k for k, v in infos.items() if k != "action_mask" and isinstance(v, np.ndarray)]
        return [{k: _item(infos[k][j]) for k in keys} for j in range(self.n)]

    def _slots_of(self, indices: Any) -> tuple[list[int], list[int]]:
        slots = list(self._get_indices(indices))
        return slots, sorted({s // self.n for s in slots})

    # ------------------------------------------------------------------ VecEnv

    def reset(self) -> np.ndarray:
        options = list(self._options[:: self.n])
        if any(o != options[0] for o in options):
            raise ValueError("set_options: every copy must get the same options here")
        obs, infos = self.venv.reset(seed=self._copy_seeds, options=options[0] or None)
        self._copy_seeds = [None] * self.copies
        self._reset_seeds()
        self._reset_options()
        self._infos_of = infos
        self.reset_infos = [
            info for e in range(self.copies) for info in self._slot_infos(self._copy(infos, e))
        ]
        return self._flat(obs)

    def _copy(self, infos: dict[str, Any], e: int) -> dict[str, Any]:
        """Copy ``e``'s per-agent info arrays (the keys it has: gymnasium's ``_key`` masks)."""
        return {
            k: v[e]
            for k, v in infos.items()
            if isinstance(v, np.ndarray)
            and v.ndim >= 2
            and infos.get(f"_{k}", (True,) * (e + 1))[e]
        }

    def step_async(self, actions: np.ndarray) -> None:
        actions = np.asarray(actions)
        self._actions = actions.reshape(self.copies, self.n, *actions.shape[1:])

    def step_wait(self):
        obs, rewards, terms, truncs, infos = self.venv.step(self._actions)
        dones = np.zeros(self.num_envs, bool)
        slot_infos: list[dict[str, Any]] = []
        finals = infos["final_observation"]
        for e in range(self.copies):
            now = self._slot_infos(self._copy(infos, e))
            if finals[e] is None:  # SB3's own vector envs flag every step
                for d in now:
                    d["TimeLimit.truncated"] = False
                slot_infos += now
                continue
            terminated = bool(terms[e].any())
            truncated = bool(truncs[e].any()) and not terminated
            final = self._slot_infos(
                {k: v for k, v in infos["final_info"][e].items() if isinstance(v, np.ndarray)}
            )
            for j in range(self.n):
                d = final[j]
                d["TimeLimit.truncated"] = truncated
                d["terminal_observation"] = finals[e][j]
                slot_infos.append(d)
                self.reset_infos[e * self.n + j] = now[j]
            dones[e * self.n : (e + 1) * self.n] = True
        return self._flat(obs), rewards.reshape(-1).astype(np.float32), dones, slot_infos

    def action_masks(self) -> np.ndarray:
        """``(num_envs, n_actions)``: every slot's mask (what MaskablePPO asks for)."""
        return self._flat(self.venv.action_masks())

    def seed(self, seed: int | None = None) -> Sequence[int | None]:
        """Seed the copies for their next reset: copy e gets ``seed + e`` (SB3's rule)."""
        if seed is None:
            seed = int(np.random.randint(0, np.iinfo(np.uint32).max, dtype=np.uint32))
        self._copy_seeds = [seed + e for e in range(self.copies)]
        return list(self._copy_seeds)

    def close(self) -> None:
        self.venv.close()

    def _per_copy(self, fn: Callable[..., list[Any]], copies: list[int]) -> dict[int, Any]:
        try:
            return dict(zip(copies, fn(copies), strict=True))
        except CopyError as err:  # SB3 asks with get_attr and expects AttributeError
            if isinstance(err.error, AttributeError):
                raise err.error from err
            raise

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        slots, copies = self._slots_of(indices)
        res = self._per_copy(lambda c: self.venv.get_attr(attr_name, indices=c), copies)
        return [res[s // self.n] for s in slots]

    def has_attr(self, attr_name: str) -> bool:
        return all(self.venv.apply(_has_attr, attr_name))

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        _, copies = self._slots_of(indices)
        self.venv.set_attr(attr_name, value, indices=copies)

    def env_method(self, method_name: str, *args, indices: Any = None, **kwargs) -> list[Any]:
        slots, copies = self._slots_of(indices)
        if method_name == "action_masks" and not args and not kwargs:
            masks = self.action_masks()
            return [masks[s] for s in slots]
        res = self._per_copy(
            lambda c: self.venv.call(method_name, *args, indices=c, **kwargs), copies
        )
        if method_name in PER_AGENT_METHODS:
            return [res[s // self.n][s % self.n] for s in slots]
        return [res[s // self.n] for s in slots]

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        slots, copies = self._slots_of(indices)
        res = self._per_copy(
            lambda c: self.venv.apply(_is_wrapped, wrapper_class, indices=c), copies
        )
        return [res[s // self.n] for s in slots]

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [None] * self.num_envs


def make_vec_env(
    env_fn: Callable[[], ParallelEnv],
    envs: int = 1,
    subprocess: bool | None = None,
    start_method: str | None = None,
) -> VectorSlots:
    """``envs`` copies of ``env_fn()`` as one VecEnv with a slot per agent
    (:class:`VectorSlots` over :class:`mrta_env.vector_env.VectorEnv`). ``subprocess``
    (default: ``envs > 1``) runs each copy in its own worker process (``env_fn`` is shipped
    with cloudpickle); workers start with ``spawn``, the start method of every pool of the
    project (``start_method`` may only name it)."""
    if isinstance(envs, bool) or not isinstance(envs, (int, np.integer)) or envs < 1:
        raise ValueError(f"envs={envs!r}: must be an integer >= 1")
    if start_method not in (None, START_METHOD):
        raise ValueError(f"start_method={start_method!r}: the workers start with {START_METHOD!r}")
    if subprocess is None:
        subprocess = envs > 1
    mode = "async" if subprocess else "sync"
    return VectorSlots(VectorEnv([env_fn] * int(envs), mode=mode, autoreset="same_step"))
