"""The training envs as TorchRL sees them: :class:`TeamEnv`, a TorchRL ``EnvBase`` over a
mode's ParallelEnv (:mod:`learning.modes`), every robot in one group ``robot``.

Per step (a *frame*: one env step of the whole team) it holds:

``("robot", "observation")``
    ``(n, D)`` float: each robot's observation as the mode's env gives it (task mode: the base
    observation with its mask appended, what the ``learned`` policy feeds the network).
``("robot", "action_mask")``
    task mode: ``(n, K + 2)`` bool, the env's decision mask
    (:func:`learning.task_env.decision_masks`: only ``KEEP`` for a robot at work).
``state``
    ``env.state()``, the global state a centralised critic reads.
``("robot", "reward")``, ``done``, ``terminated``, ``truncated``
    the team's reward per robot; a time limit is ``truncated`` and not ``terminated``, and the
    collector keeps the last observation and state in ``next`` (a learner bootstraps there).

TorchRL's ``PettingZooWrapper`` wraps the same envs too (``use_mask=True,
categorical_actions=True, return_state=True``), but converts every info entry and checks the
specs at each step: it costs about four times the env step itself on the ``deadline`` preset,
while this class builds the step's tensors straight from the env's arrays.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
import torch

__all__ = ["make_torchrl_env", "env_factory", "GROUP"]

#: the one agent group (every robot)
GROUP = "robot"


def _team_env_class() -> type:
    from tensordict import TensorDict
    from torchrl.data import Bounded, Categorical, Composite, Unbounded
    from torchrl.envs import EnvBase

    class TeamEnv(EnvBase):
        """A mode's ParallelEnv as a TorchRL env; see the module docstring."""

        batch_locked = False

        def __init__(self, env: Any, masked: bool) -> None:
            super().__init__(device="cpu", batch_size=torch.Size([]))
            self.env, self.masked = env, bool(masked)
            self.agents = list(env.possible_agents)
            n, K = env.n, env.K
            self.n, self.K = n, K
            obs_size = int(env.observation_space(self.agents[0]).shape[0])
            space = env.action_space(self.agents[0])
            self.discrete = hasattr(space, "n")
            robot_obs = {"observation": Unbounded((n, obs_size), dtype=torch.float32)}
            if self.masked:
                robot_obs["action_mask"] = Categorical(2, (n, int(space.n)), dtype=torch.bool)
            state_size = int(env.state_space.shape[0])
            self.observation_spec = Composite(
                {GROUP: Composite(robot_obs, shape=(n,)),
                 "state": Unbounded((state_size,), dtype=torch.float32)}
            )  # fmt: skip
            act = (Categorical(int(space.n), (n,), dtype=torch.int64) if self.discrete
                   else Bounded(-1.0, 1.0, (n, int(space.shape[0])), dtype=torch.float32))  # fmt: skip
            self.action_spec = Composite({GROUP: Composite({"action": act}, shape=(n,))})
            self.reward_spec = Composite(
                {GROUP: Composite({"reward": Unbounded((n, 1))}, shape=(n,))}
            )
            self.done_spec = Composite({
                k: Categorical(2, (1,), dtype=torch.bool)
                for k in ("done", "terminated", "truncated")
            })  # fmt: skip
            self._seed: int | None = None
            self._obs_size = obs_size

        def _observation(self, obs: dict[str, np.ndarray]) -> dict[str, Any]:
            rows = np.zeros((self.n, self._obs_size), np.float32)
            for a, o in obs.items():
                rows[self.env.agent_index[a]] = o
            robot: dict[str, Any] = {"observation": torch.from_numpy(rows)}
            if self.masked:
                robot["action_mask"] = torch.from_numpy(self.env.action_masks())
            state = torch.from_numpy(np.asarray(self.env.state(), np.float32))
            return {GROUP: robot, "state": state}

        def _pack(self, out: dict[str, Any]) -> Any:
            out[GROUP] = TensorDict(out[GROUP], batch_size=[self.n])
            return TensorDict(out, batch_size=[])

        def _reset(self, tensordict: Any = None, **kwargs: Any) -> Any:
            # the first episode on the seed given, the later ones continue the env's stream
            obs, _ = self.env.reset(seed=self._seed)
            self._seed = None
            out = self._observation(obs)
            false = torch.zeros(1, dtype=torch.bool)
            out.update(done=false, terminated=false.clone(), truncated=false.clone())
            return self._pack(out)

        def _step(self, tensordict: Any) -> Any:
            acts = tensordict.get((GROUP, "action")).detach().cpu().numpy()
            actions = {a: (int(acts[i]) if self.discrete else acts[i])
                       for i, a in enumerate(self.agents)}  # fmt: skip
            obs, rew, term, trunc, _ = self.env.step(actions)
            if len(obs) != self.n:  # the envs observe every robot, the last step's too
                raise RuntimeError(f"the env observed {len(obs)} of {self.n} robots")
            out = self._observation(obs)
            r = np.array([rew.get(a, 0.0) for a in self.agents], np.float32).reshape(-1, 1)
            terminated = any(term.values())
            truncated = any(trunc.values()) and not terminated
            out[GROUP]["reward"] = torch.from_numpy(r)
            out["terminated"] = torch.tensor([terminated])
            out["truncated"] = torch.tensor([truncated])
            out["done"] = torch.tensor([terminated or truncated])
            return self._pack(out)

        def _set_seed(self, seed: int | None) -> None:
            self._seed = None if seed is None else int(seed)

        def close(self, *, raise_if_closed: bool = True) -> None:  # noqa: D102
            self.env.close()
            super().close(raise_if_closed=raise_if_closed)

    return TeamEnv


@functools.cache
def _cls() -> type:
    return _team_env_class()


def __getattr__(name: str) -> Any:
    if name == "TeamEnv":  # built on first use: torchrl is imported only then
        return _cls()
    raise AttributeError(name)


def make_torchrl_env(mode: str, scenario: Any, overrides: dict[str, Any],
                     auction: dict[str, Any], seed: int | None = None) -> Any:  # fmt: skip
    """The TorchRL env of ``mode`` on ``scenario`` (see the module docstring); its first
    episode is seeded ``seed``, the later ones continue the env's random stream."""
    from learning.train import make_env

    env = _cls()(make_env(mode, scenario, overrides, auction), masked=mode == "task")
    env._set_seed(seed)
    return env


def env_factory(mode: str, scenario: Any, overrides: dict[str, Any],
                auction: dict[str, Any], seed: int | None = None) -> Any:  # fmt: skip
    """A picklable factory of :func:`make_torchrl_env` (what each collector worker calls)."""
    return functools.partial(make_torchrl_env, mode, scenario, dict(overrides or {}),
                             dict(auction or {}), seed)  # fmt: skip
