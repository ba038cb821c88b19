"""Tianshou PPO on mrta-env's AEC version: one policy shared by the robots (the same PPO
algorithm for every agent), the action mask applied to the actor's logits. A tiny budget (one
epoch of 200 env steps); raise ``world.ticks``, ``epoch_num_steps`` and ``max_epochs`` for real
training."""

import numpy as np
import torch
from tianshou.algorithm import PPO
from tianshou.algorithm.modelfree.reinforce import DiscreteActorPolicy
from tianshou.algorithm.multiagent.marl import MultiAgentOnPolicyAlgorithm
from tianshou.algorithm.optim import AdamOptimizerFactory
from tianshou.data import Collector, VectorReplayBuffer
from tianshou.env import DummyVectorEnv, PettingZooEnv
from tianshou.trainer import OnPolicyTrainerParams
from tianshou.utils.net.common import ActionReprNet

import mrta_env


def make_env():
    return PettingZooEnv(mrta_env.env("priorities", **{"world.ticks": 2000}))


class MaskedActor(ActionReprNet):
    """Logits for the robot's choices; the invalid ones are pushed to a large negative value."""

    def __init__(self, obs_dim, n_actions):
        super().__init__()
        self.net = torch.nn.Sequential(
            torch.nn.Linear(obs_dim, 64), torch.nn.Tanh(), torch.nn.Linear(64, n_actions)
        )

    def forward(self, obs, state=None, info=None):
        logits = self.net(torch.as_tensor(obs.obs, dtype=torch.float32))
        mask = torch.as_tensor(obs.mask, dtype=torch.bool)
        return logits.masked_fill(~mask, -1e8), state


class Critic(torch.nn.Module):
    """V(s) from the robot's observation (the mask is not an input)."""

    def __init__(self, obs_dim):
        super().__init__()
        self.net = torch.nn.Sequential(
            torch.nn.Linear(obs_dim, 64), torch.nn.Tanh(), torch.nn.Linear(64, 1)
        )

    def forward(self, obs, state=None, info=None):
        return self.net(torch.as_tensor(obs.obs, dtype=torch.float32))


torch.manual_seed(0)
env = make_env()
obs_dim = env.observation_space["observation"].shape[0]
n_actions = env.action_space.n
ppo = PPO(
    policy=DiscreteActorPolicy(
        actor=MaskedActor(obs_dim, n_actions),
        action_space=env.action_space,
        observation_space=env.observation_space,
    ),
    critic=Critic(obs_dim),
    optim=AdamOptimizerFactory(lr=3e-4),
)
algorithm = MultiAgentOnPolicyAlgorithm(algorithms=[ppo] * len(env.agents), env=env)

train_envs = DummyVectorEnv([make_env, make_env])
train_envs.seed(0)
collector = Collector(algorithm, train_envs, VectorReplayBuffer(400, len(train_envs)))
result = algorithm.run_training(
    OnPolicyTrainerParams(
        training_collector=collector,
        max_epochs=1,
        epoch_num_steps=200,
        collection_step_num_env_steps=100,
        batch_size=64,
        update_step_num_repetitions=1,
        multi_agent_return_reduction=lambda returns: returns.sum(axis=-1),
        show_progress=False,
    )
)
print("env steps collected:", result.train_step, "updates:", result.update_step)

# the trained policy only makes valid choices: 100 steps of it, every action within its mask
check = Collector(algorithm, DummyVectorEnv([make_env]), VectorReplayBuffer(100, 1))
check.collect(n_step=100, reset_before_collect=True)
buffer = check.buffer[: len(check.buffer)]
assert buffer.obs.mask[np.arange(len(buffer)), buffer.act].all()
