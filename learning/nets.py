"""Slot-equivariant networks: task slots and robots are sets, so one shared encoder reads every
task slot, pooling lets each slot see the others, and the same weights run at any K (task
slots), any team size and any ``env.nearby_robots``.

The observation a learner sees is one flat vector per robot; :class:`SlotLayout` says which of
its entries feed which part of the network. It is derived from the field tables of
:mod:`mrta_env.observe` (:data:`~mrta_env.observe.SELF_FIELDS`,
:data:`~mrta_env.observe.TASK_FIELDS`, :data:`~mrta_env.observe.NEARBY_FIELDS`) and from what
each mode appends (the action mask in task mode, :mod:`learning.task_env`; the auction's state
in bid mode, :mod:`learning.bid_env`); no offset is written here:

* **own features**: the robot's own block without its K-sized fields, and the mode's per-robot
  additions (task mode: the mask entries of ``KEEP`` and release; bid mode: in a group, leads);
* **per-slot features** of slot k: the task block of slot k, entry k of every K-sized field of
  the own block (the assignment one-hot), and the mode's per-slot additions (task mode: the
  mask entry of ``serve(k)``; bid mode: work capacity, led, recruits);
* **nearby features**: one row per listed nearby robot (0-padded rows are left out).

The network (one *trunk*, used twice: actor and critic have their own weights):

1. the own features and the mean over the nearby rows, each through a small MLP: the
   *context* (2 h values);
2. every slot's features with the context, through one shared MLP: ``e_k`` (h values);
3. ``z_k = MLP(e_k, mean_j e_j, max_j e_j)`` over the known slots j (a Deep Sets layer:
   permuting the slots permutes the ``z_k``; unknown slots, all 0, are left out of the pools);
4. the summary: the context with the mean and max of the ``z_k`` (4 h values).

Outputs: per-slot logits (task mode, the action ``serve(k)``) or per-slot bids (bid mode) from
one shared linear head on ``z_k``; the other actions (task mode: ``KEEP``, release) from a
linear head on the summary; the value from the summary. Permuting the slots of the input
permutes the per-slot outputs the same way and leaves the others and the value unchanged (a
test checks it to 1e-6 on the env's observations).

Public API (pure torch; SB3 is not imported here):

* :func:`slot_layout` ``(env, mode=None)``: the layout of an env (the base env, the task-choice
  env or the bid env; ``mode`` defaults to ``"bid"`` for a bid env, else ``"task"``);
  :func:`layout_for` ``(mode, K, M)`` the same from the counts.
* :class:`SlotSetActor` ``(layout, hidden=64, activation="tanh")``: ``actor(obs, layout)`` maps
  a batch of one agent's flat observations ``(B, layout.size)`` to ``(B, layout.actions)``
  logits (task mode: over ``KEEP, serve(0) .. serve(K-1), release``, unmasked) or bid means
  (bid mode). The layout given at construction fixes only the feature sizes: any layout of
  the same mode runs through the same weights.
* :class:`SetCritic` ``(hidden=64, activation="tanh")``: ``critic(state, K)`` maps a batch of
  the base env's ``env.state()`` vectors ``(B, state_dim(n, K))``, any team size n, to values
  ``(B,)`` (robots and task slots each pooled; a centralised critic).

The SB3 policies that train these networks are in :mod:`learning.policies` (``mrta train
--net set``); see docs/learning.md, "Networks".
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch as th
from torch import nn

from mrta_env.actions import KEEP, n_actions, release, serve
from mrta_env.observe import (
    K_SIZED,
    NEARBY_FIELDS,
    SELF_FIELDS,
    STATE_ROBOT,
    STATE_TASK,
    TASK_FIELDS,
    Field,
    obs_dim,
)

__all__ = [
    "SlotLayout",
    "slot_layout",
    "layout_for",
    "layout_of_size",
    "register_layout",
    "ModeLayout",
    "layout_modes",
    "SlotSetActor",
    "SlotSetValue",
    "SetCritic",
    "parameter_count",
    "DEFAULT_HIDDEN",
    "ACTIVATION_CLASSES",
]

#: width of every hidden layer unless told otherwise
DEFAULT_HIDDEN = 64
#: the activations a set network may use (the names of :data:`learning.run_files.ACTIVATIONS`)
ACTIVATION_CLASSES = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU,
                      "leaky_relu": nn.LeakyReLU, "gelu": nn.GELU, "silu": nn.SiLU}  # fmt: skip


# --------------------------------------------------------------------------- layouts


@dataclass(frozen=True)
class SlotLayout:
    """Which entries of one robot's flat observation feed which part of a set network (module
    docstring), for one mode, K task slots and M nearby robots."""

    mode: str
    K: int
    M: int
    #: length of the observation vector
    size: int
    #: length of the output: task mode the K + 2 actions, bid mode the K bids
    actions: int
    own_index: tuple[int, ...] = field(repr=False)
    #: (K, per-slot features): row k, the entries of slot k
    slot_index: tuple[tuple[int, ...], ...] = field(repr=False)
    #: (M, nearby features)
    near_index: tuple[tuple[int, ...], ...] = field(repr=False)
    #: the "known" entry of each slot (a slot not known to the robot is left out of the pools)
    known_index: tuple[int, ...] = field(repr=False)
    #: the output index of slot k's action (task: serve(k)) or bid
    slot_actions: tuple[int, ...] = field(repr=False)
    #: the output indices of the actions that are not per slot (task: KEEP, release)
    other_actions: tuple[int, ...] = field(repr=False)
    #: names of the per-robot, per-slot and nearby features, in input order (docs, errors)
    names: tuple[tuple[str, ...], tuple[str, ...], tuple[str, ...]] = field(repr=False)

    @property
    def features(self) -> tuple[int, int, int]:
        """``(own, per slot, nearby)`` feature counts: what the weights depend on (not K, M)."""
        return len(self.names[0]), len(self.names[1]), len(self.names[2])

    def tensors(self) -> dict[str, th.Tensor]:
        """The index tensors of this layout (built once per layout)."""
        cached = self.__dict__.get("_tensors")
        if cached is None:
            Ft, Fn = self.features[1], self.features[2]
            cached = {
                "own": th.as_tensor(self.own_index, dtype=th.long),
                "slot": th.as_tensor(self.slot_index, dtype=th.long).reshape(self.K, Ft),
                "near": th.as_tensor(self.near_index, dtype=th.long).reshape(self.M, Fn),
                "known": th.as_tensor(self.known_index, dtype=th.long),
                # output position a <- position in cat([slot outputs, other outputs])
                "order": th.as_tensor(
                    np.argsort(np.array(self.slot_actions + self.other_actions), kind="stable"),
                    dtype=th.long,
                ),
            }
            object.__setattr__(self, "_tensors", cached)  # a cache, not a field
        return cached


def _block(fields: tuple[Field, ...], start: int, K: int, prefix: str):
    """``(fixed entries, K-sized field offsets, names)`` of one block of fields at ``start``."""
    fixed, per_k, names, per_k_names, at = [], [], [], [], start
    for f in fields:
        if f.size == K_SIZED:
            per_k.append(at)
            per_k_names.append(f"{prefix}{f.name}[k]")
            at += K
        else:
            n = int(f.size)
            fixed += range(at, at + n)
            names += [f"{prefix}{f.name}" + (f"[{i}]" if n > 1 else "") for i in range(n)]
            at += n
    return fixed, per_k, names, per_k_names, at


@dataclass(frozen=True)
class ModeLayout:
    """How one mode extends the base observation of ``D`` values, for :func:`register_layout`
    (a new mode's set network is one such registration): ``extras(K, D)`` -> ``(own entries,
    a function of k giving slot k's entries, own names, per-slot names, observation size)``,
    and how the output maps to the slots."""

    extras: Callable[[int, int], tuple[list[int], Callable[[int], list[int]], list[str],
                                       list[str], int]]  # fmt: skip
    #: ``outputs(K)`` -> (actions, slot action indices, other action indices)
    outputs: Callable[[int], tuple[int, tuple[int, ...], tuple[int, ...]]]
    #: ``K_of(actions)``: the slot count of a network with this many outputs
    K_of: Callable[[int], int]
    #: ``base_of(size, K)``: the base observation length inside an observation of ``size``
    base_of: Callable[[int, int], int]


_LAYOUTS: dict[str, ModeLayout] = {}


def register_layout(mode: str, layout: ModeLayout, replace: bool = False) -> None:
    """Give mode ``mode`` a slot layout (its set network becomes available)."""
    if mode in _LAYOUTS and not replace:
        raise ValueError(f"mode {mode!r} already has a slot layout")
    _LAYOUTS[mode] = layout


def layout_modes() -> tuple[str, ...]:
    """The modes a set network can be built for."""
    return tuple(_LAYOUTS)


def _mode_layout(mode: str) -> ModeLayout:
    if mode not in _LAYOUTS:
        raise ValueError(
            f"net=set: mode {mode!r} has no slot layout; set networks exist for mode "
            f"{' or '.join(map(repr, _LAYOUTS))}"
        )
    return _LAYOUTS[mode]


def layout_for(mode: str, K: int, M: int) -> SlotLayout:
    """The layout of a ``mode`` learner's observation with ``K`` task slots and ``M`` listed
    nearby robots (``env.nearby_robots``)."""
    spec = _mode_layout(mode)
    if K < 1 or M < 0:
        raise ValueError(f"K={K}, M={M}: a layout needs K >= 1 task slots and M >= 0")
    own, per_k, own_names, per_k_names, at = _block(SELF_FIELDS, 0, K, "")
    task = _block(TASK_FIELDS, 0, K, "task.")
    near = _block(NEARBY_FIELDS, 0, K, "nearby.")
    if task[1] or near[1]:
        raise ValueError("only the own block may hold a field sized by K")
    n_task, n_near = task[4], near[4]
    known = task[2].index("task.known")
    slots = [[at + n_task * k + i for i in task[0]] + [c + k for c in per_k] for k in range(K)]
    base_near = at + n_task * K
    nearby = [[base_near + n_near * j + i for i in near[0]] for j in range(M)]
    D = base_near + n_near * M
    if obs_dim(K, M) != D:  # pragma: no cover - the field tables and obs_dim disagree
        raise AssertionError(f"layout of {D} entries; obs_dim(K, M) = {obs_dim(K, M)}")
    x_own, x_slot, x_own_names, x_slot_names, size = spec.extras(K, D)
    actions, slot_actions, other_actions = spec.outputs(K)
    return SlotLayout(
        mode=mode, K=K, M=M, size=size, actions=actions,
        own_index=tuple(own + x_own),
        slot_index=tuple(tuple(s + x_slot(k)) for k, s in enumerate(slots)),
        near_index=tuple(tuple(r) for r in nearby),
        known_index=tuple(at + n_task * k + known for k in range(K)),
        slot_actions=slot_actions, other_actions=other_actions,
        names=(tuple(own_names + x_own_names), tuple(task[2] + per_k_names + x_slot_names),
               tuple(near[2])),
    )  # fmt: skip


def layout_of_size(mode: str, size: int, actions: int) -> SlotLayout:
    """The layout of a ``mode`` network whose observation has ``size`` values and whose output
    ``actions`` (the spaces SB3 builds a policy for); ``ValueError`` if no K, M fit."""
    spec = _mode_layout(mode)
    K = spec.K_of(int(actions))
    rest = spec.base_of(int(size), K) - obs_dim(K, 0) if K >= 1 else -1
    n_near = obs_dim(K, 1) - obs_dim(K, 0)
    if K < 1 or rest < 0 or rest % n_near:
        raise ValueError(
            f"observation size {size} with {actions} actions is not a mode={mode!r} observation "
            "of this version's field tables (no count of task slots and nearby robots fits)"
        )
    return layout_for(mode, K, rest // n_near)


def slot_layout(env: Any, mode: str | None = None) -> SlotLayout:
    """The layout of ``env``'s observations for a set network: ``env`` the base env
    (:class:`mrta_env.environment.MRTAParallelEnv`, or a wrapper of it), the task-choice env
    or the bid env; ``mode`` the learner's mode (default: the env's ``layout_mode`` if it has
    one, e.g. ``"utility"``; else ``"bid"`` for a bid env, else ``"task"``). In task mode the
    input is the base observation with the action mask appended (what
    :class:`learning.task_env.TaskChoiceEnv` hands out)."""
    base = getattr(env, "base", None) or env.unwrapped
    if mode is None:
        from learning.bid_env import BidEnv

        mode = getattr(env, "layout_mode", None) or ("bid" if isinstance(env, BidEnv) else "task")
    return layout_for(mode, int(base.K), int(base.M))


def _task_extras(K: int, D: int):
    own = [D + KEEP, D + release(K)]
    return (
        own,
        (lambda k: [D + serve(k)]),
        ["mask.keep", "mask.release"],
        ["mask.serve[k]"],
        (D + n_actions(K)),
    )


def _task_outputs(K: int):
    return n_actions(K), tuple(serve(k) for k in range(K)), (KEEP, release(K))


def _bid_extras(K: int, D: int):
    from learning.bid_env import N_SELF_EXTRA, N_SLOT_EXTRA

    own = list(range(D, D + N_SELF_EXTRA))
    start = D + N_SELF_EXTRA

    def slot(k: int) -> list[int]:
        return list(range(start + N_SLOT_EXTRA * k, start + N_SLOT_EXTRA * (k + 1)))

    names = ["auction.in_group", "auction.leads"][:N_SELF_EXTRA]
    slot_names = [f"auction.slot[{i}]" for i in range(N_SLOT_EXTRA)]
    return own, slot, names, slot_names, start + N_SLOT_EXTRA * K


def _bid_base(size: int, K: int) -> int:
    from learning.bid_env import observation_size

    return size - (observation_size(0, K))


register_layout(
    "task",
    ModeLayout(_task_extras, _task_outputs, lambda a: a - n_actions(0),
                lambda size, K: size - n_actions(K)),
)  # fmt: skip
register_layout(
    "bid", ModeLayout(_bid_extras, lambda K: (K, tuple(range(K)), ()), lambda a: a, _bid_base)
)
# the utility env's observation has the bid env's sizes (learning.utility_env): same layout
register_layout(
    "utility",
    ModeLayout(_bid_extras, lambda K: (K, tuple(range(K)), ()), lambda a: a, _bid_base),
)


# --------------------------------------------------------------------------- the networks


def _activation(name: str) -> type[nn.Module]:
    if name not in ACTIVATION_CLASSES:
        raise ValueError(f"activation={name!r}; allowed: {', '.join(ACTIVATION_CLASSES)}")
    return ACTIVATION_CLASSES[name]


def _mlp(sizes: list[int], act: type[nn.Module]) -> nn.Sequential:
    """Linear layers ``sizes[0] -> ... -> sizes[-1]``, each followed by ``act``."""
    layers: list[nn.Module] = []
    for a, b in zip(sizes, sizes[1:], strict=False):
        layers += [nn.Linear(a, b), act()]
    return nn.Sequential(*layers)


def _mlp_count(sizes: list[int]) -> int:
    return sum((a + 1) * b for a, b in zip(sizes, sizes[1:], strict=False))


def _pools(z: th.Tensor, valid: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
    """Mean and max of ``z`` (B, S, h) over the rows where ``valid`` (B, S); 0 where no row
    is valid. Both are symmetric functions of the rows: the pools of a set."""
    w = valid.unsqueeze(-1).to(z.dtype)
    count = w.sum(1)
    mean = (z * w).sum(1) / count.clamp(min=1.0)
    top = z.masked_fill(~valid.unsqueeze(-1), -math.inf).amax(1)
    top = th.where(count > 0, top, th.zeros_like(top))
    return mean, top


class _RowsAndShared(nn.Module):
    """One linear layer over ``cat([x_k, y])`` for every row k of ``x`` (B, S, a) with the same
    ``y`` (B, b), computed as ``W_x x_k + W_y y``: ``y``'s part once per sample, not per row."""

    def __init__(self, a: int, b: int, out: int):
        super().__init__()
        self.rows = nn.Linear(a, out)
        self.shared = nn.Linear(b, out, bias=False)

    def forward(self, x: th.Tensor, y: th.Tensor) -> th.Tensor:
        return self.rows(x) + self.shared(y).unsqueeze(1)


class _SlotTrunk(nn.Module):
    """Steps 1-4 of the module docstring: per-slot embeddings ``z`` (B, K, h), the known slots
    (B, K) and the summary (B, 4 h)."""

    def __init__(self, features: tuple[int, int, int], hidden: int, act: type[nn.Module]):
        super().__init__()
        Fs, Ft, Fn = features
        h = hidden
        self.hidden = h
        self.act = act()
        self.own = _mlp([Fs, h, h], act)
        self.nearby = _mlp([Fn, h, h], act)
        self.slot_in = _RowsAndShared(Ft, 2 * h, h)  # the slot's features with the context
        self.slot_out = _mlp([h, h], act)
        self.mix = _RowsAndShared(h, 2 * h, h)  # e_k with the slots' mean and max

    @staticmethod
    def count(features: tuple[int, int, int], hidden: int) -> int:
        Fs, Ft, Fn = features
        h = hidden
        return (_mlp_count([Fs, h, h]) + _mlp_count([Fn, h, h]) + _mlp_count([Ft + 2 * h, h, h])
                + _mlp_count([3 * h, h]))  # fmt: skip

    def forward(self, obs: th.Tensor, layout: SlotLayout):
        idx = {k: v.to(obs.device) for k, v in layout.tensors().items()}
        B = obs.shape[0]
        own = self.own(obs[:, idx["own"]])
        if layout.M > 0:
            rows = obs[:, idx["near"]]  # (B, M, Fn)
            near = _pools(self.nearby(rows), rows.abs().sum(-1) > 0)[0]
        else:
            near = own.new_zeros(B, self.hidden)
        context = th.cat([own, near], dim=-1)  # (B, 2h)
        slots = obs[:, idx["slot"]]  # (B, K, Ft)
        e = self.slot_out(self.act(self.slot_in(slots, context)))  # (B, K, h), shared over k
        known = obs[:, idx["known"]] > 0.5
        z = self.act(self.mix(e, th.cat(_pools(e, known), dim=-1)))  # Deep Sets layer
        zmean, ztop = _pools(z, known)
        return z, known, th.cat([context, zmean, ztop], dim=-1)


def _check_input(obs: th.Tensor, layout: SlotLayout, features: tuple[int, int, int]) -> None:
    if layout.features != features:
        raise ValueError(
            f"a layout of features {layout.features} (own, per slot, nearby) for a network "
            f"built for {features}"
        )
    if obs.dim() != 2 or obs.shape[1] != layout.size:
        raise ValueError(
            f"observations of shape {tuple(obs.shape)}; this layout (mode={layout.mode}, "
            f"K={layout.K}, M={layout.M}) reads (B, {layout.size})"
        )


class SlotSetActor(nn.Module):
    """Per-slot logits (task mode) or bids (bid mode) from one shared per-slot encoder with
    pooling over the other slots and the nearby robots; see the module docstring.

    :param layout: a layout of the mode (:func:`slot_layout`); only its feature sizes and its
        count of non-slot actions are used, so any layout of that mode runs through the net.
    :param hidden: width of every hidden layer.
    :param activation: a name of :data:`ACTIVATION_CLASSES`.
    """

    def __init__(self, layout: SlotLayout, hidden: int = DEFAULT_HIDDEN,
                 activation: str = "tanh"):  # fmt: skip
        super().__init__()
        self.mode, self.features = layout.mode, layout.features
        self.n_other = len(layout.other_actions)
        self.layout = layout
        self.trunk = _SlotTrunk(self.features, hidden, _activation(activation))
        self.slot_head = nn.Linear(hidden, 1)
        self.other_head = nn.Linear(4 * hidden, self.n_other) if self.n_other else None
        for head in (self.slot_head, self.other_head):
            if head is not None:  # small initial outputs: a near-uniform first policy
                nn.init.orthogonal_(head.weight, gain=0.01)
                nn.init.zeros_(head.bias)

    def forward(self, obs: th.Tensor, layout: SlotLayout | None = None) -> th.Tensor:
        """``(B, layout.actions)`` logits or bids for ``(B, layout.size)`` observations."""
        layout = layout or self.layout
        _check_input(obs, layout, self.features)
        z, _, summary = self.trunk(obs, layout)
        out = self.slot_head(z).squeeze(-1)  # (B, K): one shared head over the slots
        if self.other_head is not None:
            out = th.cat([out, self.other_head(summary)], dim=-1)
        return out.index_select(1, layout.tensors()["order"].to(out.device))


class SlotSetValue(nn.Module):
    """The critic's latent of one agent's observation (the trunk's pooled summary through one
    layer), ``(B, hidden)``: what the SB3 policies' value head reads."""

    def __init__(self, layout: SlotLayout, hidden: int = DEFAULT_HIDDEN,
                 activation: str = "tanh"):  # fmt: skip
        super().__init__()
        act = _activation(activation)
        self.features = layout.features
        self.layout = layout
        self.trunk = _SlotTrunk(self.features, hidden, act)
        self.head = _mlp([4 * hidden, hidden], act)

    def forward(self, obs: th.Tensor, layout: SlotLayout | None = None) -> th.Tensor:
        layout = layout or self.layout
        _check_input(obs, layout, self.features)
        return self.head(self.trunk(obs, layout)[2])


def parameter_count(features: tuple[int, int, int], n_other: int, hidden: int) -> int:
    """Weights of an SB3 set policy (:class:`SlotSetActor`, :class:`SlotSetValue`, the value
    layer and, in bid mode, one shared ``log_std``), without building it."""
    h = hidden
    actor = _SlotTrunk.count(features, h) + (h + 1) + (4 * h + 1) * n_other
    value = _SlotTrunk.count(features, h) + _mlp_count([4 * h, h])
    return actor + value + (h + 1) + (0 if n_other else 1)


class SetCritic(nn.Module):
    """A centralised value of the base env's global state (``env.state()``,
    :data:`mrta_env.observe.STATE_ROBOT` per robot and :data:`~mrta_env.observe.STATE_TASK`
    per slot, then the time): robots and active task slots are each encoded by one shared MLP
    and pooled (mean and max), so the same weights take any team size and any K.

    :param hidden: width of every hidden layer.
    :param activation: a name of :data:`ACTIVATION_CLASSES`.
    """

    def __init__(self, hidden: int = DEFAULT_HIDDEN, activation: str = "tanh"):
        super().__init__()
        act = _activation(activation)
        self.R, self.T = len(STATE_ROBOT), len(STATE_TASK)
        self.active = [f[0] for f in STATE_TASK].index("active")
        self.robot = _mlp([self.R, hidden, hidden], act)
        self.task = _mlp([self.T, hidden, hidden], act)
        # + time, log team size, log K: the pools are means and maxima, blind to the counts
        self.head = nn.Sequential(_mlp([4 * hidden + 3, hidden], act), nn.Linear(hidden, 1))

    def forward(self, state: th.Tensor, K: int) -> th.Tensor:
        """``(B,)`` values of ``(B, state_dim(n, K))`` global states, n read off the length."""
        B, S = state.shape
        n, rest = divmod(S - self.T * K - 1, self.R)
        if n < 1 or rest:
            raise ValueError(f"a state of {S} values is not env.state() of a team with K={K}")
        robots = state[:, : n * self.R].reshape(B, n, self.R)
        tasks = state[:, n * self.R : n * self.R + self.T * K].reshape(B, K, self.T)
        r = _pools(self.robot(robots), th.ones(B, n, dtype=th.bool, device=state.device))
        t = _pools(self.task(tasks), tasks[..., self.active] > 0.5)
        counts = state.new_tensor([math.log(n), math.log(K)]).expand(B, 2)
        x = th.cat([*r, *t, state[:, -1:], counts], dim=-1)
        return self.head(x).squeeze(-1)
