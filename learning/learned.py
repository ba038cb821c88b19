"""The ``learned`` policy: any model saved by ``mrta train``, run through the policy interface
(``baselines.make("learned", path=...)``, ``mrta run --policy learned:path=DIR/model.zip``,
experiment files, ``mrta compare`` locally or on Ray).

It is registered through the ``mrta.policies`` entry point (``baselines`` may not import
``learning``). The model loads in the process that runs the episode (each pool or Ray worker),
with one torch thread. A model of the flat MLP (``mrta train --net mlp``) is tied to one
observation space: its shape (mode, K, robots, observation size, actions; stored in the model
file) must match the scenario's, or it is refused with both shapes named;
``any_team_size=true`` accepts another robot count (the network is shared over robots, so it
runs at any team size: for generalisation studies). A model of the slot-equivariant network
(``--net set``, :mod:`learning.nets`) is not: the policy calls its actor directly on the
scenario's own layout (:func:`learning.nets.slot_layout`), so it plays any K, any team size
and any ``env.nearby_robots`` without ``any_team_size``.

* task mode: the model picks each free robot's task (the masks of
  :func:`learning.task_env.decision_masks`; a robot at work keeps its task);
* bid mode: the model outputs every robot's bids and ``guerrero_oliver``'s auction (with the
  auction parameters the model was trained with) forms the coalitions;
* utility mode: the model outputs every robot's work capacity for every task slot
  (:func:`learning.utility_env.capacity_of` of its output) and ``guerrero_oliver``'s auction
  (with the auction parameters the model was trained with) reads them wherever it reads
  eq. 2 (:class:`learning.utility_env.LearnedCapacityAuction`).

The model file is read without unpickling anything (:mod:`learning.run_files`): its
``mrta.json`` is validated, the network it describes is built, and its weights are loaded with
``torch.load(weights_only=True)``; a file that would need to run code is refused.

``deterministic=true`` (the default) plays each robot's most likely action;
``deterministic=false`` samples from the network's distribution, from a random stream per
(``seed``, episode seed) as ``random`` does: an episode repeats exactly, and torch's global
random state is left as it was.
"""

from __future__ import annotations

import contextlib
import random
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated, Any

import numpy as np
from pydantic import Field

from baselines.base import Flag, Policy, Seed, Text
from learning.modes import get_algorithm, get_mode
from learning.run_files import (
    ACTIVATIONS,
    ModelMeta,
    check_shape,
    read_model_meta,
    read_policy_state,
)

__all__ = ["LearnedPolicy", "build_network", "load_network"]


@contextlib.contextmanager
def _global_streams_kept() -> Iterator[None]:
    """Restore the global random states of ``random``, numpy and torch on exit."""
    import torch

    py, np_state = random.getstate(), np.random.get_state()
    with torch.random.fork_rng(devices=[]):
        try:
            yield
        finally:
            random.setstate(py)
            np.random.set_state(np_state)


def build_network(meta: ModelMeta) -> Any:
    """The network ``meta`` describes (its ``net``, the spaces of its mode and shape, the
    network class of its algorithm), with fresh weights; torch's global random state is left
    as it was."""
    import torch

    mode, algo = get_mode(meta.shape.mode), get_algorithm(meta.algo)
    obs_space, act_space = mode.spaces(meta.shape.observation_size, meta.shape.actions)
    net = meta.net
    if meta.backend == "torchrl" and net.kind == "set":  # the actor alone, as it was trained
        from learning.torchrl_backend.nets import ActorPolicy

        with _global_streams_kept():
            return ActorPolicy(obs_space, act_space, kind="set", mode=mode.name,
                               net=net.model_dump())  # fmt: skip
    cls = algo.policy_for(net.kind)
    if net.kind == "set":
        from learning.policies import set_policy_kwargs

        kwargs = set_policy_kwargs(net.model_dump(), mode.name)
    else:
        kwargs = {"net_arch": {"pi": list(net.pi), "vf": list(net.vf)},
                  "activation_fn": getattr(torch.nn, ACTIVATIONS[net.activation])}  # fmt: skip
    with _global_streams_kept():
        return cls(obs_space, act_space, lambda _: 0.0, **kwargs)


def _describe_net(meta: ModelMeta) -> str:
    net = meta.net
    if net.kind == "set":
        return f"set, hidden {net.hidden}, inputs {net.inputs}"
    return f"{net.kind} {net.pi}/{net.vf}"


def load_network(path: str | Path) -> tuple[ModelMeta, Any]:
    """A model file's validated metadata and its network, weights loaded (evaluation mode);
    ``ValueError`` naming the file and what is wrong, and nothing in the file is run."""
    meta, state = read_policy_state(path)
    policy = build_network(meta)
    try:
        policy.load_state_dict(state, strict=True)
    except RuntimeError as exc:
        first = str(exc).strip().splitlines()[0]
        raise ValueError(
            f"path={str(path)!r}: its weights do not fit the network its mrta.json describes "
            f"({_describe_net(meta)}): {first[:300]}"
        ) from None
    policy.set_training_mode(False)
    return meta, policy


class LearnedPolicy(Policy):
    """A saved model as a policy; see the module docstring."""

    def __init__(
        self,
        path: Annotated[
            Text | None, Field(description="the path of a model written by `mrta train`")
        ] = None,
        deterministic: Flag = True,
        any_team_size: Flag = False,
        seed: Seed = 0,
    ):
        if path is None:
            raise ValueError(
                "path is required: learned:path=DIR/model.zip (written by `mrta train`)"
            )
        self.path = Path(path)
        self.meta = read_model_meta(self.path)
        self.mode = get_mode(self.meta["shape"]["mode"])
        self.algorithm = get_algorithm(self.meta["algo"])
        self.deterministic = bool(deterministic)
        self.any_team_size = bool(any_team_size)
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"seed={seed!r}: must be a whole number >= 0")
        self.seed = int(seed)
        self._rng = np.random.default_rng(self.seed)
        self._network = None
        self.auction = None
        #: a set network: the layout of the scenario being played (set at each reset)
        self.set_net = self.meta["net"]["kind"] == "set"
        self._layout = None

    def _load(self) -> Any:
        if self._network is None:
            import torch

            torch.set_num_threads(1)
            _, self._network = load_network(self.path)
        return self._network

    def _shape(self, env: Any) -> dict[str, Any]:
        base = env.unwrapped
        K = base.K
        space = base.observation_space(base.possible_agents[0])
        D = space["observation"].shape[0] if hasattr(space, "spaces") else space.shape[0] - (K + 2)
        size, actions = self.mode.sizes(D, K)
        return {"mode": self.mode.name, "K": K, "robots": base.n, "observation_size": size,
                "actions": actions}  # fmt: skip

    def reset(self, env: Any) -> None:
        if self.set_net:  # any K, team size and nearby count: the actor reads the layout
            from learning.nets import slot_layout

            self._layout = slot_layout(env, self.mode.name)
            size = self._shape(env)["observation_size"]
            if self._layout.size != size:  # pragma: no cover - the mode and nets disagree
                raise ValueError(f"layout of {self._layout.size} values, observation of {size}")
        else:
            check_shape(self.meta, self._shape(env), self.path, self.any_team_size)
        self._load()
        # a stream per (policy seed, episode seed): episodes differ, reruns repeat
        episode = getattr(env.unwrapped, "_np_random_seed", None)
        self._rng = np.random.default_rng([self.seed, 0 if episode is None else int(episode)])
        if self.mode.reset is not None:
            self.mode.reset(self, env)

    def predict(self, x: np.ndarray, **kw: Any) -> np.ndarray:
        """The network's actions for the rows ``x`` (one per robot): the most likely ones, or
        (``deterministic=false``) drawn from the policy's own stream."""
        network = self._load()
        if self.set_net:
            return self._set_predict(network, x, kw.get("action_masks"))
        if self.deterministic:
            return network.predict(x, deterministic=True, **kw)[0]
        import torch

        with torch.random.fork_rng(devices=[]):  # sample from our stream, restore torch's
            torch.manual_seed(int(self._rng.integers(2**63 - 1)))
            return network.predict(x, deterministic=False, **kw)[0]

    def _set_predict(self, network: Any, x: np.ndarray, masks: np.ndarray | None) -> np.ndarray:
        """A set network's actions, from its actor called on this scenario's layout: the
        (masked) most likely action or the mean bid, or (``deterministic=false``) a draw from
        the same distributions SB3 samples in training (softmax; Gaussian with the shared
        ``log_std``), from the policy's own stream. Bids are clipped to [-1, 1]."""
        import torch

        from learning.policies import MASKED_LOGIT

        # an SB3 policy's actor, or the torchrl backend's (learning.torchrl_backend.nets)
        sb3 = hasattr(network, "mlp_extractor")
        actor = network.mlp_extractor.actor if sb3 else network.actor
        with torch.no_grad():
            out = actor(torch.as_tensor(np.asarray(x, np.float32)), self._layout)
            g = None
            if not self.deterministic:
                g = torch.Generator().manual_seed(int(self._rng.integers(2**63 - 1)))
            discrete = hasattr(network.action_space, "n") if sb3 else not network.continuous
            if discrete:  # logits over the task-choice actions
                if masks is not None:
                    out = torch.where(torch.as_tensor(np.asarray(masks, bool)), out, MASKED_LOGIT)
                if g is None:
                    return out.argmax(dim=-1).numpy()
                return torch.multinomial(out.softmax(dim=-1), 1, generator=g).squeeze(-1).numpy()
            if g is not None:
                noise = torch.randn(out.shape, generator=g)
                out = out + (network if sb3 else actor).log_std.exp() * noise
            return out.clamp(-1.0, 1.0).numpy()

    def act(self, env: Any) -> dict[str, int]:
        self._load()
        return self.mode.act(self, env)
