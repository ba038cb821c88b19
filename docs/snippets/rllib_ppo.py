"""RLlib PPO on mrta-env: one policy shared by the robots, the action mask applied by RLlib's
ActionMaskingTorchRLModule. A tiny budget (one training iteration of 400 env steps); raise
``world.ticks``, ``train_batch_size_per_learner`` and the iterations for real training."""

import gymnasium as gym
import numpy as np
import ray
import torch
from ray.rllib.algorithms.ppo import PPOConfig
from ray.rllib.core.rl_module.multi_rl_module import MultiRLModuleSpec
from ray.rllib.core.rl_module.rl_module import RLModuleSpec
from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv
from ray.rllib.examples.rl_modules.classes.action_masking_rlm import ActionMaskingTorchRLModule
from ray.tune.registry import register_env

import mrta_env


class MaskedObservations(ParallelPettingZooEnv):
    """The env's dict observations under the keys ActionMaskingTorchRLModule reads:
    ``"observations"`` (the env's ``"observation"``) and ``"action_mask"`` (as float32)."""

    def __init__(self, env):
        super().__init__(env)
        self.observation_spaces = {
            agent: gym.spaces.Dict(
                observations=space["observation"],
                action_mask=gym.spaces.Box(0.0, 1.0, space["action_mask"].shape, np.float32),
            )
            for agent, space in self.observation_space.items()
        }
        self.observation_space = gym.spaces.Dict(self.observation_spaces)

    @staticmethod
    def rename(obs):
        return {
            agent: {
                "observations": o["observation"],
                "action_mask": o["action_mask"].astype(np.float32),
            }
            for agent, o in obs.items()
        }

    def reset(self, *, seed=None, options=None):
        obs, infos = super().reset(seed=seed, options=options)
        return self.rename(obs), infos

    def step(self, actions):
        obs, rewards, terminated, truncated, infos = super().step(actions)
        return self.rename(obs), rewards, terminated, truncated, infos


register_env(
    "mrta_priorities",
    lambda config: MaskedObservations(mrta_env.parallel_env("priorities", **config)),
)
ray.init(num_cpus=1, include_dashboard=False)
config = (
    PPOConfig()
    .environment("mrta_priorities", env_config={"world.ticks": 2000})
    .multi_agent(policies={"shared"}, policy_mapping_fn=lambda agent_id, *args, **kw: "shared")
    .rl_module(
        rl_module_spec=MultiRLModuleSpec(
            rl_module_specs={"shared": RLModuleSpec(module_class=ActionMaskingTorchRLModule)}
        )
    )
    .env_runners(num_env_runners=0)
    .training(train_batch_size_per_learner=400, minibatch_size=200, num_epochs=1)
)
algo = config.build_algo()
result = algo.train()
print("env steps sampled:", result["env_runners"]["num_env_steps_sampled_lifetime"])

# the trained policy only makes valid choices: 20 steps of it, every action within its mask
module = algo.get_module("shared")
env = MaskedObservations(mrta_env.parallel_env("priorities", **{"world.ticks": 2000}))
obs, infos = env.reset(seed=0)
for _ in range(20):
    batch = {
        "obs": {
            key: torch.as_tensor(np.stack([o[key] for o in obs.values()]))
            for key in ("observations", "action_mask")
        }
    }
    logits = module.forward_inference(batch)["action_dist_inputs"]
    choices = torch.distributions.Categorical(logits=logits).sample().tolist()
    actions = dict(zip(obs, choices, strict=True))
    assert all(obs[agent]["action_mask"][a] for agent, a in actions.items())
    obs, rewards, terminated, truncated, infos = env.step(actions)
algo.stop()
ray.shutdown()
