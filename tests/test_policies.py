"""learning.policies: the cheaper masked rollout step gives the parent's actions, values and
log-probabilities."""

from __future__ import annotations

import numpy as np
import pytest

th = pytest.importorskip("torch")
pytest.importorskip("sb3_contrib")

from gymnasium import spaces  # noqa: E402
from sb3_contrib.common.maskable.policies import MaskableActorCriticPolicy  # noqa: E402

from learning.policies import MaskedMlpPolicy  # noqa: E402


def _pair(n_actions: int = 5, obs_dim: int = 7):
    obs_space = spaces.Box(-1.0, 1.0, (obs_dim,), np.float32)
    act_space = spaces.Discrete(n_actions)
    th.manual_seed(0)
    parent = MaskableActorCriticPolicy(obs_space, act_space, lambda _: 3e-4)
    ours = MaskedMlpPolicy(obs_space, act_space, lambda _: 3e-4)
    ours.load_state_dict(parent.state_dict())
    return parent, ours


@pytest.mark.parametrize("deterministic", [False, True])
def test_forward_matches_the_parent(deterministic: bool) -> None:
    parent, ours = _pair()
    rng = np.random.default_rng(1)
    for _ in range(20):
        obs = th.as_tensor(rng.uniform(-1, 1, (10, 7)), dtype=th.float32)
        masks = rng.random((10, 5)) < 0.6
        masks[np.arange(10), rng.integers(0, 5, 10)] = True  # one valid action per row at least
        seed = int(rng.integers(1 << 30))
        with th.no_grad():
            th.manual_seed(seed)
            a0, v0, lp0 = parent(obs, deterministic=deterministic, action_masks=masks)
            th.manual_seed(seed)
            a1, v1, lp1 = ours(obs, deterministic=deterministic, action_masks=masks)
        assert th.equal(a0, a1)
        assert masks[np.arange(10), a1.numpy()].all()  # never a masked action
        assert th.equal(v0, v1)
        assert th.allclose(lp0, lp1, atol=1e-6)


def test_forward_without_masks_matches_the_parent() -> None:
    parent, ours = _pair()
    obs = th.as_tensor(np.random.default_rng(2).uniform(-1, 1, (64, 7)), dtype=th.float32)
    with th.no_grad():
        th.manual_seed(3)
        a0, _, lp0 = parent(obs)
        th.manual_seed(3)
        a1, _, lp1 = ours(obs)
    assert th.equal(a0, a1)
    assert th.allclose(lp0, lp1, atol=1e-6)
