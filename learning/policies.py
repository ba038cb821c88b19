"""The network classes :func:`learning.train.train` builds.

``mrta train --net mlp`` (the default) trains SB3's MLP actor-critic: ``ppo`` uses SB3's own
``ActorCriticPolicy``, ``maskable_ppo`` :class:`MaskedMlpPolicy` below. ``--net set`` trains the
slot-equivariant networks of :mod:`learning.nets` through :class:`SetPolicy` (``ppo``) and
:class:`MaskedSetPolicy` (``maskable_ppo``): the same SB3 classes with the actor
(:class:`learning.nets.SlotSetActor`, its per-slot logits or bids are the action head) and the
critic (:class:`learning.nets.SlotSetValue` and one linear value layer) in place of the MLPs;
in bid mode one ``log_std`` is shared by every slot, so that no weight depends on K.

:class:`MaskedMlpPolicy` is sb3-contrib's ``MaskableActorCriticPolicy`` with a cheaper
``forward``, the call that picks every rollout action. The parent builds a masked
``torch.distributions.Categorical`` three times per call (construction, masking, re-masking),
each with a ``logsumexp``; on the task-choice env that was about a fifth of a training step.
Here the masked logits are normalised once and sampled with the same ``torch.multinomial``
draw, so the actions, values and log-probabilities are those of the parent (a test compares
them on one seed). Everything else, the PPO loss in ``evaluate_actions`` included, is the
parent's.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from sb3_contrib.common.maskable.policies import MaskableActorCriticPolicy
from stable_baselines3.common.distributions import DiagGaussianDistribution
from stable_baselines3.common.policies import ActorCriticPolicy
from torch import nn

from learning.nets import DEFAULT_HIDDEN, SlotLayout, SlotSetActor, SlotSetValue, layout_of_size

__all__ = ["MaskedMlpPolicy", "SetPolicy", "MaskedSetPolicy", "SetExtractor", "set_policy_kwargs"]

#: the logit sb3-contrib gives a masked action (``MaskableCategorical.apply_masking``)
MASKED_LOGIT = -1e8


class MaskedMlpPolicy(MaskableActorCriticPolicy):
    """``MaskableActorCriticPolicy`` (the MLP actor-critic of MaskablePPO's ``"MlpPolicy"``)
    whose rollout ``forward`` skips the distribution objects; see the module docstring."""

    def forward(
        self,
        obs: th.Tensor,
        deterministic: bool = False,
        action_masks: np.ndarray | None = None,
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        features = self.extract_features(obs)
        if self.share_features_extractor:
            latent_pi, latent_vf = self.mlp_extractor(features)
        else:
            pi_features, vf_features = features
            latent_pi = self.mlp_extractor.forward_actor(pi_features)
            latent_vf = self.mlp_extractor.forward_critic(vf_features)
        values = self.value_net(latent_vf)
        logits = self.action_net(latent_pi).view(-1, self.action_space.n)
        if action_masks is not None:
            masks = th.as_tensor(action_masks, dtype=th.bool, device=logits.device)
            logits = th.where(masks.reshape(logits.shape), logits, MASKED_LOGIT)
        log_p = logits - logits.logsumexp(dim=-1, keepdim=True)  # as Categorical normalises
        if deterministic:
            actions = log_p.argmax(dim=-1)
        else:  # Categorical.sample's draw: multinomial over the softmax of the logits
            actions = th.multinomial(log_p.softmax(dim=-1), 1, True).squeeze(-1)
        log_prob = log_p.gather(-1, actions.unsqueeze(-1)).squeeze(-1)
        return actions, values, log_prob


# --------------------------------------------------------------------------- set networks


class SetExtractor(nn.Module):
    """What SB3 calls the ``mlp_extractor`` of a set policy: the actor's output (logits or bid
    means, the action head's input as it is) and the critic's latent."""

    def __init__(self, layout: SlotLayout, hidden: int, activation: str):
        super().__init__()
        self.actor = SlotSetActor(layout, hidden, activation)
        self.critic = SlotSetValue(layout, hidden, activation)
        self.latent_dim_pi = layout.actions
        self.latent_dim_vf = hidden

    def forward(self, features: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        return self.actor(features), self.critic(features)

    def forward_actor(self, features: th.Tensor) -> th.Tensor:
        return self.actor(features)

    def forward_critic(self, features: th.Tensor) -> th.Tensor:
        return self.critic(features)


def set_policy_kwargs(net: dict[str, Any], mode: str) -> dict[str, Any]:
    """The ``policy_kwargs`` of the set policy a model file's ``net`` describes."""
    return {"slot_mode": mode, "hidden": int(net["hidden"]), "activation": str(net["activation"])}


class _SetNetwork:
    """The set network in an SB3 actor-critic (mixed into both policy classes below)."""

    slot_mode: str
    hidden: int
    set_activation: str

    def _set_init(self, slot_mode: str, hidden: int, activation: str) -> None:
        self.slot_mode, self.hidden, self.set_activation = str(slot_mode), int(hidden), activation

    def _build(self, lr_schedule: Any) -> None:
        obs, act = self.observation_space, self.action_space
        actions = int(act.n) if hasattr(act, "n") else int(act.shape[0])
        self.layout = layout_of_size(self.slot_mode, int(obs.shape[0]), actions)
        self.mlp_extractor = SetExtractor(self.layout, self.hidden, self.set_activation)
        self.action_net = nn.Identity()  # the actor's per-slot head is the action head
        self.value_net = nn.Linear(self.hidden, 1)
        nn.init.orthogonal_(self.value_net.weight, gain=1.0)
        nn.init.zeros_(self.value_net.bias)
        if isinstance(self.action_dist, DiagGaussianDistribution):
            # one log_std for every slot's bid (broadcast by SB3's Gaussian): none depends on K
            self.log_std = nn.Parameter(th.full((1,), float(self.log_std_init)))
        self.optimizer = self.optimizer_class(self.parameters(), lr=lr_schedule(1),
                                              **self.optimizer_kwargs)  # fmt: skip

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()  # type: ignore[misc]
        data.update(slot_mode=self.slot_mode, hidden=self.hidden, activation=self.set_activation)
        return data

    def net_meta(self) -> dict[str, Any]:
        """The ``net`` entry of a model file's metadata for this network."""
        return {"kind": "set", "hidden": self.hidden, "activation": self.set_activation,
                "inputs": list(self.layout.features)}  # fmt: skip


class SetPolicy(_SetNetwork, ActorCriticPolicy):
    """SB3's actor-critic (``PPO``) with the set network; see the module docstring.

    :param slot_mode: the learned-policy mode whose observation layout the network reads
        (``task`` or ``bid``, :func:`learning.nets.layout_of_size`).
    :param hidden: width of every hidden layer.
    :param activation: the hidden layers' activation (:data:`learning.nets.ACTIVATION_CLASSES`).
    """

    def __init__(self, observation_space: Any, action_space: Any, lr_schedule: Any,
                 slot_mode: str = "task", hidden: int = DEFAULT_HIDDEN,
                 activation: str = "tanh", **kwargs: Any):  # fmt: skip
        self._set_init(slot_mode, hidden, activation)
        super().__init__(observation_space, action_space, lr_schedule, **kwargs)


class MaskedSetPolicy(_SetNetwork, MaskedMlpPolicy):
    """sb3-contrib's masked actor-critic (``MaskablePPO``) with the set network and
    :class:`MaskedMlpPolicy`'s rollout step; parameters as :class:`SetPolicy`."""

    def __init__(self, observation_space: Any, action_space: Any, lr_schedule: Any,
                 slot_mode: str = "task", hidden: int = DEFAULT_HIDDEN,
                 activation: str = "tanh", **kwargs: Any):  # fmt: skip
        self._set_init(slot_mode, hidden, activation)
        super().__init__(observation_space, action_space, lr_schedule, **kwargs)
