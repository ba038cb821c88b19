"""The network classes :func:`learning.train.train` builds.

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

import numpy as np
import torch as th
from sb3_contrib.common.maskable.policies import MaskableActorCriticPolicy

__all__ = ["MaskedMlpPolicy"]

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
