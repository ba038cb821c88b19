"""The vector env as a gymnasium ``VectorEnv``: one slot per agent (``num_envs = E x n``).

A gymnasium ``VectorEnv`` has one reward, one termination and one truncation per sub-env, so
it cannot carry the ``(E, n)`` per-agent arrays of :class:`mrta_env.vector_env.VectorEnv`.
As the project's SB3 adapter (:mod:`learning.vec_env`) does, this one flattens the agents into
slots: slot ``s`` is agent ``s % n`` of copy ``s // n`` (parameter sharing), with

- observations ``(E * n, *obs)`` (dict observations: per key), actions ``(E * n,)``;
- rewards, terminations, truncations ``(E * n,)``; the copy's team reward is every slot's;
- infos: the env's per-agent infos as ``(E * n,)`` arrays, each with gymnasium's ``_key``
  mask of the slots that have it, ``action_mask`` ``(E * n, K + 2)``, ``autoreset`` per slot;
- ``action_masks()`` ``(E * n, K + 2)`` bool (what MaskablePPO-style learners ask for);
- autoreset ``NEXT_STEP`` (``metadata["autoreset_mode"]``), seeds as the vector env's:
  ``reset(seed=s)`` gives copy ``e`` the seed ``s + e`` (a list: one seed per copy).

Every preset is registered with gymnasium on ``import mrta_env`` as ``mrta/<preset>-v<N>``
(``mrta/deadline-v2``), with this module as its ``vector_entry_point``:

>>> import gymnasium, numpy as np
>>> import mrta_env
>>> venv = gymnasium.make_vec("mrta/deadline-v2", num_envs=2, **{"env.observation": "flat"})
>>> venv.num_envs, venv.copies, venv.agents_per_copy  # 2 copies x 10 robots
(20, 2, 10)
>>> obs, infos = venv.reset(seed=0)
>>> obs.shape
(20, 61)
>>> obs, rewards, terminations, truncations, infos = venv.step(np.zeros(20, np.int64))
>>> rewards.shape, venv.action_masks().shape
((20,), (20, 5))
>>> venv.close()

There is no single-env ``gymnasium.make`` for these ids: one copy is n agents; use
``mrta_env.parallel_env`` (PettingZoo) or :class:`learning.vec_env.StackedAgents`.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
from gymnasium.vector.utils import batch_space

from mrta_env.vector_env import VectorEnv, vector_env

__all__ = ["AgentSlotsVectorEnv", "make_vec"]


class AgentSlotsVectorEnv(gymnasium.vector.VectorEnv):
    """A :class:`~mrta_env.vector_env.VectorEnv` with its agents flattened into slots; see the
    module docstring.

    :param venv: the batched multi-agent vector env (closed with this one).
    """

    metadata = {"autoreset_mode": gymnasium.vector.AutoresetMode.NEXT_STEP}

    def __init__(self, venv: VectorEnv):
        if venv.autoreset != "next_step":
            raise ValueError(
                f"venv.autoreset={venv.autoreset!r}: a gymnasium VectorEnv here is next-step"
            )
        self.venv = venv
        self.copies = venv.num_envs
        self.agents_per_copy = venv.n
        self.num_envs = venv.num_envs * venv.n
        self.single_observation_space = venv.single_observation_space
        self.single_action_space = venv.single_action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = None
        self.closed = False

    def _flat(self, x: Any) -> Any:
        if isinstance(x, dict):
            return {k: self._flat(v) for k, v in x.items()}
        return np.asarray(x).reshape(self.num_envs, *np.shape(x)[2:])

    def _infos(self, infos: dict[str, Any]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for k, v in infos.items():
            if k == "autoreset":
                v = np.repeat(v, self.agents_per_copy)
            elif isinstance(v, np.ndarray) and v.shape[:2] == (self.copies, self.agents_per_copy):
                v = self._flat(v)
            else:
                continue
            out[k] = v
            have = infos.get(f"_{k}")  # only some copies have the key
            out[f"_{k}"] = (
                np.ones(self.num_envs, bool)
                if have is None
                else np.repeat(have, self.agents_per_copy)
            )
        return out

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict | None = None):
        """Reset every copy; ``seed``: an integer (copy ``e`` gets ``seed + e``), a list of one
        seed per copy, or None."""
        obs, infos = self.venv.reset(seed=seed, options=options)
        return self._flat(obs), self._infos(infos)

    def step(self, actions: Any):
        """``actions``: one per slot, ``(E * n,)`` (``(E * n, *shape)`` for Box actions)."""
        acts = np.asarray(actions)
        if acts.shape[:1] != (self.num_envs,):
            raise ValueError(
                f"actions: shape {acts.shape} given, ({self.num_envs}, ...) expected (one per "
                f"slot: {self.copies} copies x {self.agents_per_copy} agents)"
            )
        acts = acts.reshape(self.copies, self.agents_per_copy, *acts.shape[1:])
        obs, rewards, terms, truncs, infos = self.venv.step(acts)
        return (
            self._flat(obs),
            rewards.reshape(-1),
            terms.reshape(-1),
            truncs.reshape(-1),
            self._infos(infos),
        )

    def action_masks(self) -> np.ndarray:
        """``(E * n, A)`` bool: each slot's valid actions now."""
        return self._flat(self.venv.action_masks())

    def close_extras(self, **kwargs: Any) -> None:
        self.venv.close()


def make_vec(
    num_envs: int = 1,
    scenario: Any = "deadline",
    mode: str = "sync",
    max_cycles: int | None = None,
    **overrides: Any,
) -> AgentSlotsVectorEnv:
    """``gymnasium.make_vec``'s entry point: ``num_envs`` copies (``E``) of the scenario with
    ``E x n`` slots; ``mode`` ``"sync"`` or ``"async"``, overrides as dotted keys."""
    return AgentSlotsVectorEnv(
        vector_env(scenario, num_envs, mode, max_cycles=max_cycles, **overrides)
    )
