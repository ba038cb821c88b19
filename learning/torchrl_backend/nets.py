"""The networks of the TorchRL backend, in plain torch (the ``learned`` policy plays a model of
this backend without TorchRL installed).

* the shared actor, one network for every robot on its flat observation: logits over the
  task-choice actions (task mode, masked by the env's decision masks) or the mean of a
  diagonal Gaussian over the bids with a learned ``log_std`` (bid mode, as SB3's PPO); an MLP
  (:class:`SharedActor`, ``--net mlp``) or the slot-equivariant network of
  :mod:`learning.nets` (:class:`SetActor`, ``--net set``). Built through :data:`ACTORS`, one
  entry per ``--net`` kind;
* :class:`ActorPolicy`, the same actor behind the SB3-like interface the ``learned`` policy
  calls (``predict``, ``set_training_mode``), built from a model file's ``mrta.json``;
* the critics: :class:`SetCritic` (MAPPO's centralised critic on ``env.state()``, a set
  encoder over the robots' and the task slots' rows, so one critic takes any team size) and
  :class:`ObsCritic` (IPPO's, an MLP on one robot's observation).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import torch
from torch import nn

from mrta_env.observe import STATE_ROBOT, STATE_TASK

__all__ = [
    "ACTORS",
    "SharedActor",
    "SetActor",
    "ActorPolicy",
    "SetCritic",
    "ObsCritic",
    "SampleStep",
    "make_actor",
    "mlp",
    "MASKED_LOGIT",
]

#: the logit a masked action gets (as :mod:`learning.policies`)
MASKED_LOGIT = -1e8
#: values per robot and per task slot in ``env.state()``, then one (the time)
ROBOT_ROW, TASK_ROW = len(STATE_ROBOT), len(STATE_TASK)


def mlp(sizes: Sequence[int], activation: type[nn.Module]) -> nn.Sequential:
    """Linear layers of ``sizes`` with ``activation`` between them (none after the last)."""
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(zip(sizes, sizes[1:], strict=False)):
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2:
            layers.append(activation())
    return nn.Sequential(*layers)


class _ActorHead(nn.Module):
    """The distribution of a shared actor, from its ``forward`` (logits, or the Gaussian's
    mean with the parameter ``log_std``)."""

    continuous: bool

    def distribution(
        self, x: torch.Tensor, mask: torch.Tensor | None = None
    ) -> torch.distributions.Distribution:
        """The action distribution on the rows ``x`` (``mask``: the allowed actions)."""
        out = self(x)
        # no argument checks (a debugging aid that costs a share of every rollout step, as
        # learning.run_files_sb3.no_distribution_checks says); a non-finite output still fails
        if self.continuous:
            scale = self.log_std.exp().expand_as(out)
            return torch.distributions.Normal(out, scale, validate_args=False)
        if mask is not None:
            out = torch.where(mask, out, torch.full_like(out, MASKED_LOGIT))
        return torch.distributions.Categorical(logits=out, validate_args=False)


class SharedActor(_ActorHead):
    """The actor every robot shares: ``forward(x)`` -> logits ``(B, A)`` (``continuous``
    False) or the Gaussian's mean ``(B, A)`` (``log_std`` a parameter of size A)."""

    def __init__(self, inputs: int, actions: int, hidden: Sequence[int],
                 activation: type[nn.Module], continuous: bool) -> None:  # fmt: skip
        super().__init__()
        self.body = mlp([inputs, *hidden], activation)
        self.act = activation() if hidden else nn.Identity()
        self.head = nn.Linear(hidden[-1] if hidden else inputs, actions)
        self.continuous = bool(continuous)
        if self.continuous:
            self.log_std = nn.Parameter(torch.zeros(actions))
        with torch.no_grad():  # small initial outputs: a near-uniform first policy
            self.head.weight.mul_(0.01)
            self.head.bias.zero_()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.head(self.act(self.body(x)) if len(self.body) else x)


class SetActor(_ActorHead):
    """The slot-equivariant actor (:class:`learning.nets.SlotSetActor`) as the shared actor:
    ``forward(x, layout=None)`` on rows of any leading shape, laid out as the training
    scenario's (``layout``: another scenario's layout of the same mode, any K and nearby count,
    as the ``learned`` policy passes it)."""

    def __init__(self, mode: str, inputs: int, actions: int, continuous: bool, hidden: int,
                 activation: str) -> None:  # fmt: skip
        super().__init__()
        from learning.nets import SlotSetActor, layout_of_size

        self.layout = layout_of_size(mode, inputs, actions)
        self.net = SlotSetActor(self.layout, hidden, activation)
        self.continuous = bool(continuous)
        if self.continuous:
            self.log_std = nn.Parameter(torch.zeros(actions))

    def forward(self, x: torch.Tensor, layout: Any = None) -> torch.Tensor:
        lead = x.shape[:-1]
        out = self.net(x.reshape(-1, x.shape[-1]), layout or self.layout)
        return out.reshape(*lead, out.shape[-1])


def _mlp_actor(mode: str, inputs: int, actions: int, continuous: bool, net: dict[str, Any],
               activation: type[nn.Module]) -> nn.Module:  # fmt: skip
    return SharedActor(inputs, actions, list(net.get("pi", [64, 64])), activation, continuous)


def _set_actor(mode: str, inputs: int, actions: int, continuous: bool, net: dict[str, Any],
               activation: type[nn.Module]) -> nn.Module:  # fmt: skip
    from learning.nets import DEFAULT_HIDDEN

    name = net.get("activation", "tanh")
    return SetActor(mode, inputs, actions, continuous, int(net.get("hidden") or DEFAULT_HIDDEN),
                    name)  # fmt: skip


#: ``--net`` kind -> ``build(mode, inputs, actions, continuous, net, activation)``, the actor a
#: model file's ``net`` describes (``kind`` with its fields: ``pi`` layers for ``mlp``,
#: ``hidden`` for ``set``); a new network is one entry here
ACTORS: dict[str, Callable[..., nn.Module]] = {"mlp": _mlp_actor, "set": _set_actor}


def make_actor(kind: str, mode: str, inputs: int, actions: int, continuous: bool,
               net: dict[str, Any], activation: type[nn.Module]) -> nn.Module:  # fmt: skip
    """The actor of ``kind`` (:data:`ACTORS`) for ``mode``'s rows of ``inputs`` values."""
    if kind not in ACTORS:
        raise ValueError(f"net={kind!r}; allowed: {', '.join(ACTORS)}")
    return ACTORS[kind](mode, inputs, actions, continuous, net, activation)


class ActorPolicy(nn.Module):
    """A TorchRL-backend actor as the ``learned`` policy plays it; built as SB3's network
    classes are (``cls(observation_space, action_space, lr_schedule, net_arch=...,
    activation_fn=...)``, see :func:`learning.learned.build_network`), its state dict is the
    actor's (``actor.*``)."""

    def __init__(self, observation_space: Any, action_space: Any, lr_schedule: Any = None,
                 net_arch: dict[str, list[int]] | None = None,
                 activation_fn: type[nn.Module] = nn.Tanh, kind: str = "mlp",
                 mode: str = "task", net: dict[str, Any] | None = None) -> None:  # fmt: skip
        super().__init__()
        continuous = not hasattr(action_space, "n")
        actions = int(action_space.shape[0]) if continuous else int(action_space.n)
        spec = {"pi": list((net_arch or {}).get("pi", [64, 64])), **(net or {})}
        self.actor = make_actor(kind, mode, int(observation_space.shape[0]), actions,
                                continuous, spec, activation_fn)  # fmt: skip
        self.continuous = continuous

    def set_training_mode(self, mode: bool) -> None:
        """SB3's name for ``train(mode)``."""
        self.train(mode)

    @torch.no_grad()
    def predict(self, x: np.ndarray, deterministic: bool = True,
                action_masks: np.ndarray | None = None) -> tuple[np.ndarray, None]:  # fmt: skip
        """The actions for the rows ``x`` (the most likely, or drawn from torch's stream), as
        SB3's ``predict`` returns them."""
        obs = torch.as_tensor(np.asarray(x, np.float32))
        mask = None if action_masks is None else torch.as_tensor(np.asarray(action_masks, bool))
        dist = self.actor.distribution(obs, mask)
        if deterministic:
            a = dist.mean if self.continuous else dist.logits.argmax(-1)
        else:
            a = dist.sample()
        if self.continuous:
            a = a.clamp(-1.0, 1.0)
        return a.numpy(), None


class SampleStep(nn.Module):
    """The collectors' policy step: ``forward(obs, mask)`` -> each robot's sampled action and
    its log-probability (summed over the bids in bid mode)."""

    def __init__(self, actor: nn.Module) -> None:
        super().__init__()
        self.actor = actor

    def forward(
        self, obs: torch.Tensor, mask: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        dist = self.actor.distribution(obs, mask)
        a = dist.sample()
        lp = dist.log_prob(a)
        if a.dtype.is_floating_point:  # a Gaussian per bid: one log-probability per robot
            lp = lp.sum(-1)
        return a, lp


class SetCritic(nn.Module):
    """MAPPO's centralised value of the team on ``env.state()``: each robot's row and each
    task slot's row through a shared encoder, mean- and max-pooled over the set, with the
    time, through a head; the robot count is read off the state's length, so one critic takes
    any team size (the slot count ``K`` is fixed)."""

    def __init__(self, K: int, hidden: int = 64, activation: type[nn.Module] = nn.Tanh) -> None:
        super().__init__()
        self.K = int(K)
        self.robot = nn.Sequential(mlp([ROBOT_ROW, hidden, hidden], activation), activation())
        self.task = nn.Sequential(mlp([TASK_ROW, hidden, hidden], activation), activation())
        self.head = mlp([4 * hidden + 1, hidden, 1], activation)

    def forward(self, state: torch.Tensor) -> torch.Tensor:
        """``(B, S)`` states -> ``(B,)`` values."""
        tasks_len = self.K * TASK_ROW
        n = (state.shape[-1] - tasks_len - 1) // ROBOT_ROW
        robots = state[..., : n * ROBOT_ROW].reshape(*state.shape[:-1], n, ROBOT_ROW)
        tasks = state[..., n * ROBOT_ROW : n * ROBOT_ROW + tasks_len]
        tasks = tasks.reshape(*state.shape[:-1], self.K, TASK_ROW)
        r, t = self.robot(robots), self.task(tasks)
        pooled = torch.cat([r.mean(-2), r.amax(-2), t.mean(-2), t.amax(-2), state[..., -1:]], -1)
        return self.head(pooled).squeeze(-1)


class ObsCritic(nn.Module):
    """IPPO's value of one robot's observation (shared over robots)."""

    def __init__(self, inputs: int, hidden: Sequence[int] = (64, 64),
                 activation: type[nn.Module] = nn.Tanh) -> None:  # fmt: skip
        super().__init__()
        self.net = mlp([inputs, *hidden, 1], activation)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """``(..., D)`` observations -> ``(...)`` values."""
        return self.net(obs).squeeze(-1)
