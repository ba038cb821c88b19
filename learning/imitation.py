"""Imitation warm start for task mode: the network first copies a scripted policy (behaviour
cloning), then PPO trains on from there (``mrta train --imitate SPEC``).

:func:`collect` plays the teacher (any policy spec, e.g. a tuned ``guerrero_oliver``) on the
task-choice env the learner trains on, on training seeds, and keeps

* every robot decision the learner would make — a robot that may choose more than ``KEEP``
  (:func:`learning.task_env.decision_masks`): its observation, its mask and the teacher's
  action;
* every agent step, decisions or not: the observation and the discounted return of the env's
  reward from there on (what PPO's value head predicts; the episode ends on the time limit,
  and the return is not bootstrapped past it).

:func:`pretrain` fits the policy to them: cross-entropy of the teacher's action under the mask
for the actor, squared error to the return for the critic, Adam, minibatches. The teacher acts
on the base env exactly as it does in ``mrta run``; where it would reassign a robot at work,
the task-choice env keeps the task, as it does for the learner.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

import baselines
from learning.episodes import on_time as episode_on_time
from learning.task_env import TaskChoiceEnv
from mrta_env.actions import KEEP

__all__ = ["Demonstrations", "agreement", "collect", "pretrain"]


@dataclass
class Demonstrations:
    """What :func:`collect` recorded; see the module docstring."""

    obs: np.ndarray  #: (M, D) float32, the decisions' observations
    actions: np.ndarray  #: (M,) int64, the teacher's actions
    masks: np.ndarray  #: (M, A) bool, the decisions' masks
    value_obs: np.ndarray  #: (S, D) float32, every agent step's observation
    returns: np.ndarray  #: (S,) float32, the discounted return from each of them
    episodes: int
    teacher_on_time: float  #: objects delivered on time per episode, mean over the episodes

    def __len__(self) -> int:
        return len(self.actions)


def collect(
    make_env: Any,
    teacher: str,
    seeds: list[int],
    gamma: float = 0.99,
    progress: bool = False,
) -> Demonstrations:
    """Play ``teacher`` (a policy spec, ``name:key=value,...``) on ``make_env()`` (a
    :class:`~learning.task_env.TaskChoiceEnv`) once per seed and record its decisions."""
    name, params = baselines.parse_policy_spec(teacher)
    policy = baselines.make(name, **params)
    obs_d, act_d, mask_d, obs_v, ret_v = [], [], [], [], []
    on_time = []
    it: Any = seeds
    if progress:
        from tqdm.auto import tqdm

        it = tqdm(seeds, desc=f"imitate {name}", unit="episode")
    for seed in it:
        env = make_env()
        if not isinstance(env, TaskChoiceEnv):
            raise ValueError("imitation needs the task-choice env (mode='task')")
        obs, _ = env.reset(seed=int(seed))
        policy.reset(env.base)
        size = env.observation_space(env.possible_agents[0]).shape[0]
        steps_obs, steps_rew = [], []
        while env.agents:
            masks = env.action_masks()
            acts = policy.act(env.base)
            row_obs = np.zeros((env.n, size), np.float32)
            for a, o in obs.items():
                i = env.agent_index[a]
                row_obs[i] = o
                act = int(acts.get(a, KEEP))
                if masks[i, 1:].any() and masks[i, act]:  # a decision the learner makes too
                    obs_d.append(o)
                    act_d.append(act)
                    mask_d.append(masks[i])
            obs, rewards, _, _, _ = env.step(acts)
            steps_obs.append(row_obs)
            steps_rew.append([float(rewards.get(a, 0.0)) for a in env.possible_agents])
        on_time.append(episode_on_time(env.base.metrics()))
        env.close()
        rew = np.asarray(steps_rew, np.float64)
        ret = np.zeros_like(rew)
        acc = np.zeros(rew.shape[1])
        for t in range(len(rew) - 1, -1, -1):  # G_t = r_t + gamma G_{t+1}, per robot
            acc = rew[t] + gamma * acc
            ret[t] = acc
        obs_v.append(np.concatenate(steps_obs))
        ret_v.append(ret.reshape(-1))
    if not act_d:
        raise ValueError(f"imitate={teacher!r}: the teacher made no decision to copy")
    return Demonstrations(
        obs=np.asarray(obs_d, np.float32),
        actions=np.asarray(act_d, np.int64),
        masks=np.asarray(mask_d, bool),
        value_obs=np.concatenate(obs_v).astype(np.float32),
        returns=np.concatenate(ret_v).astype(np.float32),
        episodes=len(seeds),
        teacher_on_time=float(np.mean(on_time)),
    )


def pretrain(
    policy: Any,
    demos: Demonstrations,
    epochs: int = 10,
    batch_size: int = 512,
    learning_rate: float = 1e-3,
    seed: int = 0,
    progress: bool = False,
    return_scale: float = 1.0,
) -> dict[str, float]:
    """Fit an SB3 (maskable) actor-critic ``policy`` to ``demos`` in place; return the final
    epoch's mean cross-entropy, the share of decisions where the policy's most likely action
    is the teacher's, and the critic's mean squared error (of the scaled returns).

    ``return_scale``: the critic learns ``return_scale`` times the returns, the scale PPO's
    rewards will have (``reward_scale``). The actor's and the critic's gradients are clipped
    apart (norm 0.5 each), so that the critic's error, large at the start, cannot shrink the
    actor's step."""
    import torch as th

    rng = np.random.default_rng(seed)
    params = [p for p in policy.parameters() if p.requires_grad]
    opt = th.optim.Adam(params, lr=learning_rate)
    obs = th.as_tensor(demos.obs)
    acts = th.as_tensor(demos.actions)
    masks = th.as_tensor(demos.masks)
    vobs = th.as_tensor(demos.value_obs)
    rets = th.as_tensor(demos.returns * np.float32(return_scale))
    m, s = len(acts), len(rets)
    n_batches = -(-m // batch_size)  # every decision in every epoch
    stats: dict[str, float] = {}
    with th.no_grad():  # the critic starts at the mean return; it learns the rest
        policy.value_net.bias.add_(rets.mean() - policy.predict_values(vobs).mean())
    policy.set_training_mode(True)
    it: Any = range(epochs)
    if progress:
        from tqdm.auto import tqdm

        it = tqdm(it, desc="behaviour cloning", unit="epoch")
    for _ in it:
        order, vorder = rng.permutation(m), rng.permutation(s)
        vbatch = max(1, s // n_batches)
        ce_sum = v_sum = 0.0
        for b in range(n_batches):
            i = th.as_tensor(order[b * batch_size : (b + 1) * batch_size])
            j = th.as_tensor(vorder[b * vbatch : (b + 1) * vbatch])
            _, log_prob, _ = policy.evaluate_actions(obs[i], acts[i], action_masks=masks[i])
            values = policy.predict_values(vobs[j]).flatten()
            ce = -log_prob.mean()
            v_loss = th.nn.functional.mse_loss(values, rets[j])
            opt.zero_grad()
            _clipped_backward(params, (ce, 0.5 * v_loss), 0.5)
            opt.step()
            ce_sum += ce.item()
            v_sum += v_loss.item()
        stats = {"cross_entropy": ce_sum / n_batches, "value_mse": v_sum / n_batches}
    policy.set_training_mode(False)
    stats["agreement"] = agreement(policy, demos)
    return stats


def _clipped_backward(params: list[Any], losses: tuple[Any, ...], max_norm: float) -> None:
    """Set ``params``' gradients to the sum of each loss's gradient, each clipped to
    ``max_norm`` on its own."""
    import torch as th

    total = [th.zeros_like(p) for p in params]
    for loss in losses:
        grads = th.autograd.grad(loss, params, retain_graph=True, allow_unused=True)
        grads = [th.zeros_like(p) if g is None else g for p, g in zip(params, grads, strict=True)]
        norm = th.sqrt(sum((g * g).sum() for g in grads))
        factor = min(1.0, max_norm / (float(norm) + 1e-6))
        for t, g in zip(total, grads, strict=True):
            t.add_(g, alpha=factor)
    for p, t in zip(params, total, strict=True):
        p.grad = t


def agreement(policy: Any, demos: Demonstrations) -> float:
    """The share of ``demos``' decisions where ``policy``'s most likely action (under the
    mask) is the teacher's."""
    import torch as th

    with th.no_grad():
        dist = policy.get_distribution(th.as_tensor(demos.obs), action_masks=demos.masks)
        return float((dist.mode() == th.as_tensor(demos.actions)).float().mean())
