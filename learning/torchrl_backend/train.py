"""MAPPO and IPPO on TorchRL's collectors (``mrta train --backend torchrl``).

One actor is shared by every robot (:mod:`learning.torchrl_backend.nets`, ``--net``), with
the env's decision masks in task mode. The critic is MAPPO's centralised value of the team on
``env.state()`` (a set encoder over robots and task slots: any team size), or IPPO's value of
each robot's own observation. The loss is PPO's clipped surrogate (Schulman et al. 2017,
eq. 7) on generalised advantage estimates (Schulman et al. 2016, eq. 16), with the same
hyper-parameters as the SB3 backend (:class:`learning.train.HyperParams`).

Collection: ``collectors`` worker processes of TorchRL's ``MultiSyncCollector`` on this
machine, or (``collection="ray"``, the default when ``RAY_ADDRESS`` is set) TorchRL's
``RayCollector`` with one CPU per remote worker, on the cluster ``RAY_ADDRESS`` names (or a
Ray already initialised, or a local one started here). The learner runs in this process; the
actor's weights are pushed to every worker after every update, so every batch is collected by
the current policy.

A *frame* is one env step of the whole team; ``timesteps`` counts agent steps, as the SB3
backend does (a frame of n robots is n timesteps), so that the two backends' run folders,
checkpoints and curves line up. The run folder is the SB3 backend's (:mod:`learning.train`):
``run.yaml``, ``config.yaml``, ``tb/`` (``rollout/ep_rew_mean`` by agent step),
``checkpoints/step_<N>.zip`` and ``model.zip``. A checkpoint is a model file (``mrta.json``,
``policy.pth``: what the ``learned`` policy and ``mrta curve`` read) plus the training state
(``torchrl_state.pth``: critic, optimiser, step counter, last episodes' returns; read with
``torch.load(weights_only=True)``), saved between an update and the next batch; ``resume``
continues from the newest, its step count included.
"""

from __future__ import annotations

import io
import math
import os
import platform
import time
import zipfile
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from learning.run_files import (
    CHECKPOINTS,
    CONFIG_FILE,
    CURVE_FILE,
    MODEL_FILE,
    MODEL_FORMAT,
    TB_DIR,
    check_shape,
    earlier_segments,
    read_member,
    read_policy_state,
    write_policy_file,
)
from mrta_env.files import atomic_write, atomic_write_text

__all__ = ["train", "BACKEND", "ALGOS", "STATE_NAME", "Learner", "gae"]

BACKEND = "torchrl"
#: the algorithms of this backend, the first the default
ALGOS = ("mappo", "ippo")
#: a checkpoint's training state (critic, optimiser, counters)
STATE_NAME = "torchrl_state.pth"
STATE_MAX_BYTES = 192 << 20
#: the actor's hidden layers and the critics' width
ACTOR_LAYERS = [64, 64]
CRITIC_WIDTH = 64
COLLECTIONS = ("local", "ray")


def gae(
    reward: Any, value: Any, next_value: Any, terminated: Any, done: Any, gamma: float, lam: float
) -> tuple[Any, Any]:
    """Advantages and returns over ``(E, T, ...)`` batches (time on axis 1): the TD error
    ``r + gamma V(s') (1 - terminated) - V(s)`` (a time limit is not a termination: its
    ``V(s')`` is the value of the episode's last state, which the collector keeps in
    ``next``), accumulated backwards and cut where an episode ended (Schulman et al. 2016,
    eq. 16)."""
    import torch

    T = reward.shape[1]
    adv = torch.zeros_like(reward)
    last = torch.zeros_like(reward[:, 0])
    not_term, not_done = 1.0 - terminated.float(), 1.0 - done.float()
    for t in reversed(range(T)):
        delta = reward[:, t] + gamma * next_value[:, t] * not_term[:, t] - value[:, t]
        last = delta + gamma * lam * not_done[:, t] * last  # eq. 16, reset at an episode's end
        adv[:, t] = last
    return adv, adv + value


@dataclass
class _Batch:
    """A collected batch as the learner uses it, ``(E, T, ...)``."""

    obs: Any
    next_obs: Any
    mask: Any
    action: Any
    log_prob: Any
    state: Any
    next_state: Any
    reward: Any  # (E, T, n)
    terminated: Any  # (E, T)
    done: Any  # (E, T)


def _as_batch(td: Any) -> _Batch:
    """The learner's view of a collector's output (2-D ``[workers, frames]``, or 1-D)."""
    from learning.torchrl_backend.envs import GROUP

    if td.batch_dims == 1:
        td = td.unsqueeze(0)
    elif td.batch_dims > 2:
        td = td.reshape(-1, td.shape[-1])
    nxt = td.get("next")
    mask = td.get((GROUP, "action_mask"), None)
    return _Batch(
        obs=td.get((GROUP, "observation")), next_obs=nxt.get((GROUP, "observation")),
        mask=mask, action=td.get((GROUP, "action")), log_prob=td.get((GROUP, "log_prob")),
        state=td.get("state"), next_state=nxt.get("state"),
        reward=nxt.get((GROUP, "reward")).squeeze(-1),
        terminated=nxt.get("terminated").squeeze(-1), done=nxt.get("done").squeeze(-1),
    )  # fmt: skip


def sampler(actor: Any, masked: bool) -> Any:
    """The collectors' policy: :class:`~learning.torchrl_backend.nets.SampleStep` on the
    robots' observations (and masks), writing their actions and log-probabilities."""
    from tensordict.nn import TensorDictModule

    from learning.torchrl_backend.envs import GROUP
    from learning.torchrl_backend.nets import SampleStep

    keys = [(GROUP, "observation")] + ([(GROUP, "action_mask")] if masked else [])
    return TensorDictModule(SampleStep(actor), in_keys=keys,
                            out_keys=[(GROUP, "action"), (GROUP, "log_prob")])  # fmt: skip


class Learner:
    """The actor (inside :class:`learning.torchrl_backend.nets.ActorPolicy`, the class the
    ``learned`` policy loads), the critic and their optimiser, and PPO's update."""

    def __init__(self, algo: str, mode: str, shape: dict[str, Any], net: dict[str, Any],
                 hp: dict[str, Any], obs_space: Any, act_space: Any) -> None:  # fmt: skip
        import torch

        from learning.run_files import ACTIVATIONS
        from learning.torchrl_backend.nets import ActorPolicy, ObsCritic, SetCritic

        self.algo, self.mode, self.hp = algo, mode, hp
        activation = getattr(torch.nn, ACTIVATIONS[net["activation"]])
        self.player = ActorPolicy(obs_space, act_space, net_arch={"pi": net.get("pi", [])},
                                  activation_fn=activation, kind=net["kind"], mode=mode,
                                  net=net)  # fmt: skip
        self.actor = self.player.actor
        self.continuous = self.player.continuous
        if algo == "mappo":
            self.critic = SetCritic(shape["K"], CRITIC_WIDTH, activation)
        else:
            self.critic = ObsCritic(shape["observation_size"], [CRITIC_WIDTH] * 2, activation)
        params = list(self.actor.parameters()) + list(self.critic.parameters())
        self.optimizer = torch.optim.Adam(params, lr=float(hp["learning_rate"]), eps=1e-5)

    def state_dict(self) -> dict[str, Any]:
        return {"critic": self.critic.state_dict(), "optimizer": self.optimizer.state_dict()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.critic.load_state_dict(state["critic"])
        self.optimizer.load_state_dict(state["optimizer"])

    def values(self, b: _Batch) -> tuple[Any, Any]:
        """``V(s)`` and ``V(s')``: ``(E, T)`` of the team (MAPPO) or ``(E, T, n)`` per robot."""
        if self.algo == "mappo":
            return self.critic(b.state), self.critic(b.next_state)
        return self.critic(b.obs), self.critic(b.next_obs)

    def advantages(self, b: _Batch) -> tuple[Any, Any, Any]:
        """Per-robot advantages ``(E, T, n)``, the critic's targets and its old values."""
        import torch

        from learning.train import reward_scale

        hp = self.hp
        with torch.no_grad():
            v, v_next = self.values(b)
            scale = reward_scale(hp)  # the learner's rewards, scaled
            if self.algo == "mappo":  # one team reward (every robot's is the team's)
                reward, term, done = b.reward.mean(-1) * scale, b.terminated, b.done
            else:
                n = b.reward.shape[-1]
                reward = b.reward * scale
                term = b.terminated.unsqueeze(-1).expand(-1, -1, n)
                done = b.done.unsqueeze(-1).expand(-1, -1, n)
            adv, ret = gae(reward, v, v_next, term, done, float(hp["gamma"]),
                           float(hp["gae_lambda"]))  # fmt: skip
            robot_adv = adv.unsqueeze(-1).expand_as(b.reward) if self.algo == "mappo" else adv
        return robot_adv, ret, v

    def update(self, b: _Batch, rng: np.random.Generator) -> dict[str, float]:
        """PPO's epochs of minibatches over the batch ``b``; the mean losses."""
        import torch

        hp = self.hp
        adv, ret, v_old = self.advantages(b)
        E, T, n = b.reward.shape
        frames = E * T
        flat = lambda x: x.reshape(frames, *x.shape[2:])  # noqa: E731
        obs, act, lp_old = flat(b.obs), flat(b.action), flat(b.log_prob)
        mask = flat(b.mask) if b.mask is not None else None
        adv, ret, v_old = flat(adv), flat(ret), flat(v_old)
        state = flat(b.state)
        mb = max(1, int(hp["batch_size"]) // n)  # minibatch of frames (batch_size: samples)
        clip, vf_clip = float(hp["clip_range"]), hp.get("clip_range_vf")
        stats: dict[str, list[float]] = {"policy_loss": [], "value_loss": [], "entropy": [],
                                         "approx_kl": [], "clip_fraction": []}  # fmt: skip
        stop = False
        for _ in range(int(hp["n_epochs"])):
            order = torch.as_tensor(rng.permutation(frames))
            kls = []
            for start in range(0, frames, mb):
                i = order[start : start + mb]
                a = adv[i]
                if hp.get("normalize_advantage", True) and a.numel() > 1:
                    a = (a - a.mean()) / (a.std() + 1e-8)
                dist = self.actor.distribution(obs[i], None if mask is None else mask[i])
                lp = dist.log_prob(act[i])
                ent = dist.entropy()
                if self.continuous:
                    lp, ent = lp.sum(-1), ent.sum(-1)
                log_ratio = lp - lp_old[i]
                ratio = log_ratio.exp()
                # the clipped surrogate (Schulman et al. 2017, eq. 7), over every robot's step
                surrogate = torch.min(ratio * a, ratio.clamp(1 - clip, 1 + clip) * a)
                policy_loss = -surrogate.mean()
                v = self.critic(state[i]) if self.algo == "mappo" else self.critic(obs[i])
                if vf_clip is not None:
                    v = v_old[i] + (v - v_old[i]).clamp(-float(vf_clip), float(vf_clip))
                value_loss = (ret[i] - v).pow(2).mean()
                entropy = ent.mean()
                loss = (policy_loss + float(hp["vf_coef"]) * value_loss
                        - float(hp["ent_coef"]) * entropy)  # fmt: skip
                self.optimizer.zero_grad()
                loss.backward()
                # actor and critic share no weight: each gradient clipped on its own, so the
                # critic's error cannot shrink the policy's step (learning.train.HyperParams,
                # reward_scale)
                for part in (self.actor, self.critic):
                    torch.nn.utils.clip_grad_norm_(part.parameters(), float(hp["max_grad_norm"]))
                self.optimizer.step()
                with torch.no_grad():
                    kl = float(((ratio - 1) - log_ratio).mean())
                    kls.append(kl)
                    stats["policy_loss"].append(float(policy_loss))
                    stats["value_loss"].append(float(value_loss))
                    stats["entropy"].append(float(entropy))
                    stats["approx_kl"].append(kl)
                    stats["clip_fraction"].append(float(((ratio - 1).abs() > clip).float().mean()))
                target = hp.get("target_kl")
                if target is not None and kl > 1.5 * float(target):  # as SB3 stops
                    stop = True
                    break
            if stop:
                break
        return {k: float(np.mean(v)) for k, v in stats.items() if v}


# --------------------------------------------------------------------------- the run's files


def _net_spec(net: str, mode: str, shape: dict[str, Any]) -> dict[str, Any]:
    """The actor's ``net`` as the model file records it: the MLP's layers, or the set
    network's width and the feature counts it reads (:class:`learning.run_files.SetNet`)."""
    if net == "set":
        from learning.nets import DEFAULT_HIDDEN, layout_of_size

        layout = layout_of_size(mode, shape["observation_size"], shape["actions"])
        return {"kind": "set", "hidden": DEFAULT_HIDDEN, "activation": "tanh",
                "inputs": list(layout.features)}  # fmt: skip
    return {"kind": net, "pi": list(ACTOR_LAYERS), "activation": "tanh"}


def _meta(plan: Any, shape: dict[str, Any], net: dict[str, Any]) -> dict[str, Any]:
    vf = [CRITIC_WIDTH] if plan.algo == "mappo" else [CRITIC_WIDTH] * 2
    net = net if net["kind"] == "set" else {**net, "vf": vf}  # the set network has no vf
    return {"format": MODEL_FORMAT, "backend": BACKEND, "shape": shape, "algo": plan.algo,
            "net": net, "auction": plan.auction,
            "scenario": plan.settings["scenario"], "overrides": plan.overrides}  # fmt: skip


def save_model(path: Path, meta: dict[str, Any], learner: Learner) -> None:
    """The final model file, atomically: ``mrta.json`` and the actor's weights only."""
    state = learner.player.state_dict()
    atomic_write(path, lambda tmp: write_policy_file(tmp, meta, state), durable=True)


def save_checkpoint(path: Path, meta: dict[str, Any], learner: Learner, steps: int,
                    episodes: list[float]) -> None:  # fmt: skip
    """A checkpoint, atomically: the model file's members and the training state."""
    import torch

    buf = io.BytesIO()
    torch.save(
        {
            **learner.state_dict(),
            "num_timesteps": torch.tensor(steps),
            "episodes": torch.tensor(episodes, dtype=torch.float64),
        },
        buf,
    )
    actor = learner.player.state_dict()

    def write(tmp: str) -> None:
        write_policy_file(tmp, meta, actor)
        with zipfile.ZipFile(tmp, "a") as z:
            z.writestr(STATE_NAME, buf.getvalue())

    atomic_write(path, write, durable=True)


def load_checkpoint(path: Path, learner: Learner, shape: dict[str, Any],
                    algo: str) -> tuple[int, list[float]]:  # fmt: skip
    """Restore ``learner`` from a checkpoint (shape and algorithm checked, every member read
    within its bound, nothing unpickled); its step count and last episodes' returns."""
    import pickle

    import torch

    meta, actor = read_policy_state(path)
    check_shape(meta.model_dump(mode="json"), shape, path)
    if meta.algo != algo or meta.backend != BACKEND:
        raise ValueError(f"resume: {path} was trained with algo={meta.algo!r} on backend "
                         f"{meta.backend!r}, not algo={algo!r} on {BACKEND!r}")  # fmt: skip
    with zipfile.ZipFile(path) as z:
        if STATE_NAME not in z.namelist():
            raise ValueError(f"resume: {path} holds no training state ({STATE_NAME})")
        raw = read_member(z, STATE_NAME, STATE_MAX_BYTES, path)
    try:
        state = torch.load(io.BytesIO(raw), map_location="cpu", weights_only=True)
        learner.player.load_state_dict(actor, strict=True)
        learner.load_state_dict(state)
        steps = int(state["num_timesteps"])
        episodes = [float(x) for x in state["episodes"].tolist()]
    except (pickle.UnpicklingError, RuntimeError, KeyError, ValueError, TypeError,
            AttributeError) as exc:  # fmt: skip
        first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
        raise ValueError(f"resume: {path} cannot be loaded, refused: {first[:300]}") from None
    return steps, episodes


# --------------------------------------------------------------------------- collection


def _collection(collection: str | None) -> str:
    if collection is None:
        return "ray" if os.environ.get("RAY_ADDRESS") else "local"
    if collection not in COLLECTIONS:
        raise ValueError(f"collection={collection!r}; allowed: {', '.join(COLLECTIONS)}")
    return collection


def make_collector(kind: str, factories: list[Any], policy: Any, frames_per_batch: int,
                   total_frames: int) -> Any:  # fmt: skip
    """The collector of ``kind`` over one env per factory (one worker each), for
    ``total_frames`` frames (a multiple of ``frames_per_batch``)."""
    if kind == "local":
        from torchrl.collectors import MultiSyncCollector
        from torchrl.weight_update import SharedMemWeightSyncScheme

        return MultiSyncCollector(
            factories, policy, frames_per_batch=frames_per_batch, total_frames=total_frames,
            weight_sync_schemes={"policy": SharedMemWeightSyncScheme(atomic=True)},
        )  # fmt: skip
    from torchrl.collectors.distributed import RayCollector

    return RayCollector(
        factories, policy, frames_per_batch=frames_per_batch, total_frames=total_frames,
        num_collectors=len(factories), sync=True,
        remote_configs={"num_cpus": 1, "num_gpus": 0, "memory": 1 << 30},
    )  # fmt: skip


def push_weights(collector: Any, policy: Any) -> None:
    """The learner's actor weights to every worker of ``collector``."""
    from tensordict import TensorDict

    collector.update_policy_weights_(TensorDict.from_module(policy).data)


def _start_ray(kind: str, workers: int) -> bool:
    """Ray connected (``RAY_ADDRESS``'s cluster, or a local Ray of ``workers`` CPUs) unless it
    already is; whether this call started it."""
    if kind != "ray":
        return False
    try:
        import ray
    except ImportError as exc:
        raise ValueError(
            "collection on Ray needs Ray, which is not installed: pip install 'mrta-env[ray]'"
        ) from exc
    if ray.is_initialized():
        return False
    address = os.environ.get("RAY_ADDRESS")
    if address:
        ray.init(address=address)
    else:
        ray.init(num_cpus=max(1, workers), include_dashboard=False)
    return True


# --------------------------------------------------------------------------- train


def train(
    scenario: Any = "deadline",
    mode: str = "task",
    algo: str | None = None,
    timesteps: int = 100_000,
    seed: int = 0,
    out: str | Path = "runs/train",
    collectors: int = 1,
    overrides: dict[str, Any] | None = None,
    resume: bool = False,
    auction: dict[str, Any] | None = None,
    hyperparams: dict[str, Any] | None = None,
    checkpoint_every: int | None = None,
    progress: bool = True,
    command: str | None = None,
    torch_threads: int = 1,
    keep_checkpoints: int = 3,
    net: str = "mlp",
    collection: str | None = None,
    callbacks: list[Any] | None = None,
) -> Any:
    """Train MAPPO or IPPO and write the run folder ``out`` (module docstring); a
    :class:`learning.train.TrainResult`.

    :param scenario: preset name, YAML path or mapping.
    :param mode: ``"task"`` or ``"bid"`` (:mod:`learning.modes`).
    :param algo: ``"mappo"`` (default) or ``"ippo"``.
    :param timesteps: agent steps in total (a resumed run counts its earlier ones).
    :param seed: seeds the networks, the minibatches and the first episode of each worker
        (``seed + i``).
    :param out: the output folder.
    :param collectors: collector workers (processes, or Ray actors), one env each.
    :param overrides: dotted scenario overrides.
    :param resume: continue from the newest checkpoint in ``out``.
    :param auction: ``guerrero_oliver`` parameters (bid mode).
    :param hyperparams: :class:`learning.train.HyperParams` (``n_steps`` frames per worker per
        batch; ``batch_size`` agent samples per minibatch).
    :param checkpoint_every: agent steps between checkpoints (default: a tenth of the run).
    :param progress: a progress bar.
    :param command: the command line config.yaml records.
    :param torch_threads: the learner's torch threads.
    :param keep_checkpoints: checkpoints kept, the newest (0: all).
    :param net: the actor's network, a kind of :data:`learning.torchrl_backend.nets.ACTORS`.
    :param collection: ``"local"`` (MultiSyncCollector) or ``"ray"`` (RayCollector); None:
        ``"ray"`` when ``RAY_ADDRESS`` is set, else ``"local"``.
    :param callbacks: ``callback(batch, learner)`` for every collected batch (the collector's
        tensordict), before the update it feeds.
    """
    import yaml

    from learning import train as sb3_train
    from learning.torchrl_backend.nets import ACTORS

    algo = ALGOS[0] if algo is None else algo
    if algo not in ALGOS:
        raise ValueError(f"algo={algo!r} does not train on backend {BACKEND!r}; allowed: "
                         f"{', '.join(ALGOS)} (default {ALGOS[0]})")  # fmt: skip
    if net not in ACTORS:
        raise ValueError(f"net={net!r}; allowed: {', '.join(ACTORS)}")
    kind = _collection(collection)
    plan = sb3_train._plan(scenario, mode, algo, timesteps, seed, out, collectors, overrides,
                           resume, auction, hyperparams, keep_checkpoints, None, 16, 30,
                           backend=BACKEND)  # fmt: skip
    plan.settings.update(backend=BACKEND, net=net)
    hp = {**sb3_train.HyperParams().model_dump(), **plan.hp}  # every setting PPO reads
    ckpt = sb3_train._checkpoint_to_resume(plan)

    import torch

    torch.set_num_threads(torch_threads)
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    shape, n = sb3_train._probe(plan)
    probe = plan.env_factory()()
    obs_space = probe.observation_space(probe.possible_agents[0])
    act_space = probe.action_space(probe.possible_agents[0])
    probe.close()
    net_spec = _net_spec(net, mode, shape)
    learner = Learner(algo, mode, shape, net_spec, hp, obs_space, act_space)
    meta = _meta(plan, shape, net_spec)
    steps, episodes = 0, []
    if ckpt is not None:
        steps, episodes = load_checkpoint(ckpt, learner, shape, algo)
    window = deque(episodes, maxlen=int(hp["stats_window_size"]))
    plan.out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(plan.out / sb3_train.RUN_FILE, yaml.safe_dump(plan.settings,
                                                                     sort_keys=False))  # fmt: skip
    every = checkpoint_every or max(1, plan.timesteps // 10)
    folder = plan.out / CHECKPOINTS
    folder.mkdir(exist_ok=True)
    from torch.utils.tensorboard import SummaryWriter

    tb_runs = sorted((plan.out / TB_DIR).glob(f"{mode}_{algo}_*"))
    writer = SummaryWriter(str(plan.out / TB_DIR / f"{mode}_{algo}_{len(tb_runs) + 1}"))

    from learning.torchrl_backend.envs import env_factory

    # a resumed run's workers start fresh episodes on seeds past the first segment's
    base = seed + (steps // max(1, n)) * collectors if steps else seed
    factories = [env_factory(mode, plan.scenario, plan.overrides, plan.auction, base + i)
                 for i in range(collectors)]  # fmt: skip
    policy = sampler(learner.actor, mode == "task")
    frames_per_batch = int(plan.hp["n_steps"]) * collectors
    started = _start_ray(kind, collectors)
    start_steps, last_ckpt = steps, steps
    running: dict[int, float] = {}
    collect_s = update_s = 0.0
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=plan.timesteps, initial=steps, unit="step", desc=f"{algo} {mode}")
    collector = None
    startup_s = 0.0
    t0 = time.perf_counter()
    try:
        if steps < plan.timesteps:
            batches = math.ceil((plan.timesteps - steps) / (frames_per_batch * n))
            collector = make_collector(kind, factories, policy, frames_per_batch,
                                       batches * frames_per_batch)  # fmt: skip
            push_weights(collector, policy)  # the workers start from the learner's weights
            startup_s = time.perf_counter() - t0
            t0 = tc = time.perf_counter()
            for td in collector:
                collect_s += time.perf_counter() - tc
                b = _as_batch(td)
                for cb in callbacks or []:
                    cb(td, learner)
                _episode_returns(td, b, running, window)
                tu = time.perf_counter()
                stats = learner.update(b, rng)
                push_weights(collector, policy)
                update_s += time.perf_counter() - tu
                steps += int(b.reward.numel())  # agent steps: frames x robots
                if bar is not None:
                    bar.update(int(b.reward.numel()))
                if window:
                    writer.add_scalar("rollout/ep_rew_mean", float(np.mean(window)), steps)
                for k, v in stats.items():
                    writer.add_scalar(f"train/{k}", v, steps)
                writer.add_scalar("time/frames_per_s", b.reward.shape[0] * b.reward.shape[1]
                                  / max(1e-9, collect_s + update_s) , steps)  # fmt: skip
                if steps - last_ckpt >= every and steps < plan.timesteps:
                    _checkpoint(folder, meta, learner, steps, window, keep_checkpoints)
                    last_ckpt = steps
                if steps >= plan.timesteps:
                    break
                tc = time.perf_counter()
            _checkpoint(folder, meta, learner, steps, window, keep_checkpoints)
        wall = time.perf_counter() - t0
    finally:
        ts = time.perf_counter()
        if collector is not None:
            collector.shutdown()
        shutdown_s = time.perf_counter() - ts
        writer.close()
        if bar is not None:
            bar.close()
        if started:
            import ray

            ray.shutdown()
    return _finish(plan, learner, meta, ckpt, start_steps, steps, n, wall, command,
                   {"collection": kind, "collectors": collectors, "collect_s": round(collect_s, 3),
                    "update_s": round(update_s, 3), "startup_s": round(startup_s, 3),
                    "shutdown_s": round(shutdown_s, 3)})  # fmt: skip


def _episode_returns(td: Any, b: _Batch, running: dict[int, float], window: deque) -> None:
    """The team return of every episode that ended in the batch, into ``window`` (episodes
    are told apart by the collector's trajectory ids, so they continue across batches)."""
    ids = td.get(("collector", "traj_ids"), None)
    team = b.reward.mean(-1)
    if ids is None:
        return
    ids = ids.reshape(team.shape)
    for e in range(team.shape[0]):
        for t in range(team.shape[1]):
            k = int(ids[e, t])
            running[k] = running.get(k, 0.0) + float(team[e, t])
            if bool(b.done[e, t]):
                window.append(running.pop(k))


def _checkpoint(folder: Path, meta: dict[str, Any], learner: Learner, steps: int,
                window: deque, keep: int) -> None:  # fmt: skip
    save_checkpoint(folder / f"step_{steps:012d}.zip", meta, learner, steps, list(window))
    if keep > 0:
        for old in sorted(folder.glob("step_*.zip"))[:-keep]:
            old.unlink(missing_ok=True)


def _finish(plan: Any, learner: Learner, meta: dict[str, Any], ckpt: Path | None,
            start_steps: int, steps: int, n: int, wall: float, command: str | None,
            collection: dict[str, Any]) -> Any:  # fmt: skip
    """model.zip, config.yaml and curve.png written; the :class:`TrainResult`."""
    import torch
    import yaml

    from learning import train as sb3_train
    from mrta_env.versions import versions

    out = plan.out
    done = steps - start_steps
    rate = done / n / wall if wall > 0 and done else math.nan
    earlier = earlier_segments(out / CONFIG_FILE) if plan.resume else []
    model_path = out / MODEL_FILE
    save_model(model_path, meta, learner)
    frames = done / n
    config = {
        "command": command
        or sb3_train._python_call(plan.settings, plan.timesteps, out, plan.resume),  # fmt: skip
        **plan.settings,
        "scenario_name": plan.cfg.name,
        "scenario_config": plan.cfg.model_dump(mode="json"),
        "timesteps": plan.timesteps,
        "num_timesteps": int(steps),
        "resumed_from": str(ckpt) if plan.resume else None,
        "earlier_segments": earlier,
        "total_wall_time_s": round(wall + sum(e.get("wall_time_s") or 0 for e in earlier), 3),
        "shape": meta["shape"],
        "wall_time_s": round(wall, 3),
        "env_steps_per_s": round(rate, 2) if rate == rate else None,
        **collection,
        "collect_frames_per_s": (
            round(frames / collection["collect_s"], 2) if collection["collect_s"] > 0 else None
        ),  # fmt: skip
        "torch_threads": torch.get_num_threads(),
        "versions": versions(
            (
                "mrta-env",
                "torch",
                "torchrl",
                "tensordict",
                "ray",
                "gymnasium",
                "pettingzoo",
                "numpy",
                "pymunk",
            ),
            core=False,
        ),  # fmt: skip
        "platform": platform.platform(),
    }
    atomic_write_text(out / CONFIG_FILE, yaml.safe_dump(config, sort_keys=False))
    try:
        from learning.curves import plot_curve

        plot_curve(out, out / CURVE_FILE,
                   title=f"{plan.cfg.name}: {plan.mode.name} mode, {plan.algo} (torchrl)")  # fmt: skip
    except ImportError:
        pass
    return sb3_train.TrainResult(out, model_path, int(steps), rate, wall, config, learner)
