"""The bid env: each robot's action is its bid for every task slot, and paper 1's leader auction
turns the bids into coalitions — the learned network *is* the auction's utility function.

| Import             | ``from learning.bid_env import bid_env; env = bid_env("deadline")`` |
|--------------------|---------------------------------------------------------------------|
| Actions            | Continuous                                                          |
| Parallel API       | Yes                                                                 |
| Agents             | ``robot_0 … robot_{n-1}``, as in the base env                       |
| Action shape       | (K,), K = ``tasks.count``                                           |
| Action values      | [-1, 1]: the robot's bid for each task slot                         |
| Observation shape  | (D + 2 + 3 K,), D = the base env's observation size                 |
| Observation values | [-1, 1] (per-field bounds below)                                    |

At every decision (a step of the base env :mod:`mrta_env.environment`, event mode by default) every
robot sends one bid per task slot. The auction is :class:`baselines.guerrero_oliver.GuerreroOliver`
itself — the same code as the ``guerrero_oliver`` baseline, called with the bids as its bid
matrix (``act(env, bids=...)``): leaders are elected by highest bid, each leader takes the
highest bids first, and the *work capacity* of paper 1 eq. 2 still decides when a group is
large enough (eq. 1) and, with interference, whether a robot is admitted (eq. 3-7). Bids only
rank; their scale does not matter. A robot already in a group sends bids that are not read
(the auction only asks free robots). The auction's own options (``interference``, ``model``,
``deadline_mode``, ...) are given as ``auction={...}``.

### Actions

``Box(-1, 1, (K,), float32)`` per robot: bid for slot k at index k. Values outside [-1, 1] are
clipped (as SB3 clips); a wrong shape or a non-finite value raises ``ValueError`` naming the
agent; unknown or missing agent keys raise as in the base env.

### Observations

One flat ``Box`` per robot: the base env's observation vector (its module docstring documents
indices ``0 .. D-1``; the action mask is left out, bids are never masked), then the auction's
state as this robot knows it:

| index              | field                                                          | range  |
|--------------------|----------------------------------------------------------------|--------|
| 0 .. D-1           | the base env's observation (``mrta_env.environment``, same order)      | [-1, 1] |
| D                  | in a group (the auction will not read this robot's bids)        | {0, 1} |
| D + 1              | leads a group                                                  | {0, 1} |
| then per slot k (3 each):                                                         |||
| +0                 | own work capacity for the task, paper 1 eq. 2, × 2 (0 if closed) | [0, 1] |
| +1                 | the task has a leader                                          | {0, 1} |
| +2                 | its group still recruits (eq. 1 not met)                       | {0, 1} |

### Rewards, termination, truncation, infos

Those of the base env (one shared team reward; truncated at ``world.ticks`` or ``max_cycles``).
``infos[agent]`` adds ``task_action``, the task-choice action the auction gave the robot.

### Arguments

``bid_env(scenario="deadline", render_mode=None, max_cycles=None, auction=None, **overrides)``:
the base env's arguments, plus ``auction``, the ``guerrero_oliver`` parameters.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
from pettingzoo import ParallelEnv

import baselines
from baselines.guerrero_oliver import GuerreroOliver
from learning.wrapped_env import BaseEnvViews
from mrta_env.environment import AgentKeyError, MRTAParallelEnv
from mrta_env.observe import split_observation
from mrta_env.snapshot import Snapshot

__all__ = [
    "BidEnv",
    "bid_env",
    "bid_observations",
    "observation_size",
    "N_SELF_EXTRA",
    "N_SLOT_EXTRA",
]

#: fields added per robot (in a group, leads) and per task slot (work capacity, led, recruits)
N_SELF_EXTRA = 2
N_SLOT_EXTRA = 3


def observation_size(base_dim: int, K: int) -> int:
    """Length of a bid-env observation over a base observation of ``base_dim`` values."""
    return base_dim + N_SELF_EXTRA + N_SLOT_EXTRA * K


def bid_observations(base_obs: np.ndarray, auction: GuerreroOliver, snap: Snapshot) -> np.ndarray:
    """The bid env's observations ``(n, D + 2 + 3 K)`` from the base env's ``(n, D)`` vectors
    and the auction's state (module docstring); shared with the ``learned`` policy."""
    n, K = len(snap.robots), len(snap.tasks)
    extra = np.zeros((n, N_SELF_EXTRA + N_SLOT_EXTRA * K), np.float32)
    leaders = {g.leader for g in auction.groups.values()}
    for i in auction.group_of:
        extra[i, 0] = 1.0
        extra[i, 1] = float(i in leaders)
    led = {g.slot: g for g in auction.groups.values()}
    for t in snap.tasks:
        o = N_SELF_EXTRA + N_SLOT_EXTRA * t.slot
        if not t.open:
            continue
        for r in snap.robots:
            # eq. 2 is < 1/2 by construction: C V / (2 (C V + d))
            extra[r.index, o] = 2.0 * auction.work_capacity(r, t, snap)
        g = led.get(t.slot)
        if g is not None and g.uid == t.uid:
            extra[:, o + 1] = 1.0
            extra[:, o + 2] = float(not auction.satisfied(g.members, t, snap))
    return np.concatenate([np.asarray(base_obs, np.float32), extra], axis=1)


class BidEnv(BaseEnvViews, ParallelEnv):
    """PettingZoo ParallelEnv of bids over the task-choice env; see the module docstring."""

    metadata = dict(MRTAParallelEnv.metadata, name="mrta_bid_v0")

    def __init__(
        self,
        scenario: Any = "deadline",
        render_mode: str | None = None,
        max_cycles: int | None = None,
        auction: dict[str, Any] | None = None,
        **overrides: Any,
    ):
        self.base = MRTAParallelEnv(scenario, render_mode, max_cycles, **overrides)
        self.auction_params = dict(auction or {})
        policy = baselines.make("guerrero_oliver", **self.auction_params)
        assert isinstance(policy, GuerreroOliver)
        self.auction: GuerreroOliver = policy
        self.render_mode = render_mode
        self.config = self.base.config
        self.n, self.K = self.base.n, self.base.K
        self.possible_agents = list(self.base.possible_agents)
        self.agent_index = dict(self.base.agent_index)
        self.agents: list[str] = []
        base_space = self.base.observation_space(self.possible_agents[0])
        if isinstance(base_space, gymnasium.spaces.Dict):
            base_box = base_space["observation"]
            self.base_dim = int(base_box.shape[0])
        else:  # flat: the mask (K + 2 values) is appended
            base_box = base_space
            self.base_dim = int(base_box.shape[0]) - (self.K + 2)
        extra = observation_size(self.base_dim, self.K) - self.base_dim
        low = np.concatenate([base_box.low[: self.base_dim], np.zeros(extra)])
        high = np.concatenate([base_box.high[: self.base_dim], np.ones(extra)])
        self._obs_space = gymnasium.spaces.Box(
            low.astype(np.float32), high.astype(np.float32), dtype=np.float32
        )
        self._act_space = gymnasium.spaces.Box(-1.0, 1.0, (self.K,), dtype=np.float32)
        self.state_space = self.base.state_space

    def observation_space(self, agent: str) -> gymnasium.Space:
        self.base.observation_space(agent)  # raises on an unknown agent
        return self._obs_space

    def action_space(self, agent: str) -> gymnasium.Space:
        self.base.action_space(agent)  # raises on an unknown agent
        return self._act_space

    def _observations(self, base_obs: dict[str, Any]) -> dict[str, np.ndarray]:
        """One observation per agent of ``base_obs`` (the last step's too: they are the
        terminal observations a learner bootstraps from)."""
        if not base_obs:
            return {}
        rows = np.zeros((self.n, self.base_dim), np.float32)
        for a, o in base_obs.items():
            rows[self.agent_index[a]] = self._base_vector(o)
        obs = bid_observations(rows, self.auction, self.base.snapshot())
        return {a: obs[self.agent_index[a]] for a in base_obs}

    def _base_vector(self, o: Any) -> np.ndarray:
        return np.asarray(split_observation(o, self.K)[0], np.float32)

    def reset(self, seed: int | None = None, options: dict | None = None):
        obs, infos = self.base.reset(seed=seed, options=options)
        self.auction.reset(self.base)
        self.agents = list(self.base.agents)
        return self._observations(obs), self._infos(infos)

    @staticmethod
    def _infos(infos: dict[str, dict]) -> dict[str, dict]:
        """The base env's infos without its task-choice ``action_mask`` (flat mode): bids are a
        Box, every bid is valid, and wrappers read that key as a mask of *this* env's actions."""
        for info in infos.values():
            info.pop("action_mask", None)
        return infos

    def slot_values(self, actions: dict[str, Any], noun: str, missing_says: str) -> np.ndarray:
        """The ``(n, K)`` array of one step's per-slot ``actions`` (``noun``: what they are,
        for the errors), checked: a dict over every live agent, shape ``(K,)``, finite."""
        if not isinstance(actions, dict):
            raise TypeError(f"actions must be a dict agent -> {noun}, got {type(actions).__name__}")
        unknown = [a for a in actions if a not in self.agents]
        if unknown:
            raise AgentKeyError(
                f"unknown agent key(s) {unknown!r} in actions; live agents are robot_0 .. "
                f"robot_{self.n - 1}"
            )
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise AgentKeyError(
                f"actions are missing for agent(s) {missing!r}; every live agent {missing_says}"
            )
        values = np.zeros((self.n, self.K))
        for agent, value in actions.items():
            v = np.asarray(value, dtype=np.float64)
            if v.shape != (self.K,):
                raise ValueError(
                    f"{noun} of agent {agent!r} have shape {v.shape}; expected ({self.K},), one "
                    "per task slot"
                )
            if not np.isfinite(v).all():
                raise ValueError(f"{noun} of agent {agent!r} must be finite, got {v.tolist()}")
            values[self.agent_index[agent]] = v
        return values

    def _play(self, task_actions: dict[str, int]):
        """Step the base env with the auction's ``task_actions``; this env's step result."""
        obs, rewards, terms, truncs, infos = self.base.step(task_actions)
        for a, info in self._infos(infos).items():
            info["task_action"] = int(task_actions[a])
        out = self._observations(obs)
        self.agents = list(self.base.agents)
        return out, rewards, terms, truncs, infos

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() called before reset() or after the episode ended")
        bids = np.clip(self.slot_values(actions, "bids", "bids"), -1.0, 1.0)
        return self._play(self.auction.act(self.base, bids=bids))


def bid_env(
    scenario: Any = "deadline",
    render_mode: str | None = None,
    max_cycles: int | None = None,
    auction: dict[str, Any] | None = None,
    **overrides: Any,
) -> BidEnv:
    """The bid ParallelEnv; see the module docstring."""
    return BidEnv(
        scenario, render_mode=render_mode, max_cycles=max_cycles, auction=auction, **overrides
    )
