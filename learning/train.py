"""Parameter-shared PPO on the task-choice env or the bid env (``mrta train``).

One network acts for every robot (each robot is one slot of the vector env, see
:mod:`learning.vec_env`): Stable-Baselines3's ``PPO`` in both modes, or sb3-contrib's
``MaskablePPO`` in task mode with the masks of :class:`learning.task_env.TaskChoiceEnv`. The
modes, their envs, algorithms and default algorithm come from :mod:`learning.modes`.

``train(...)`` writes into ``out``:

``run.yaml``
    The settings of the run, written first; ``resume`` refuses other settings.
``checkpoints/step_<N>.zip``
    Every ``checkpoint_every`` agent steps and at the end (the last ``keep_checkpoints`` are
    kept, default three; 0 keeps all, for :func:`learning.curves.evaluate_checkpoints`); each is a
    whole SB3 model (weights, optimizer state, step counter) with the same ``mrta.json``.
    ``resume=True`` continues from the last one up to ``timesteps`` (the env restarts at a
    fresh episode; the random streams are not those of an uninterrupted run; the last finished
    episodes, for the logged mean return, are kept as JSON in the checkpoint). SB3's loader
    reads it with a replacement for every pickled entry, so nothing in the file is unpickled
    (:func:`learning.run_files.sb3_custom_objects`).
``tb/``
    TensorBoard logs (``tensorboard --logdir out/tb``); a resumed run continues its curve.
``model.zip``
    The final model: its network's weights (``policy.pth``) and its metadata (``mrta.json``:
    shape, algorithm, network (``net``: the MLP's layers, or the set network's width and
    inputs), auction parameters, scenario), nothing pickled
    (:mod:`learning.run_files`): the ``learned`` policy reads it.
``config.yaml``
    The exact command, the scenario (name and every resolved value), seed, settings, package
    versions, wall time and throughput. With ``randomize`` (``--randomize``), the checked ranges
    (``randomize``, also in run.yaml), their rule (``randomize_rule``) and, when the team
    size varies, the padded team (``padded_robots``, ``robots_range``). A resumed run also lists the earlier segments that
    finished (``earlier_segments``: command, steps, wall time, throughput, imitation) and the
    training time of all of them (``total_wall_time_s``).
``curve.png``
    The training return against agent steps (:func:`learning.curves.plot_curve`; ``mrta curve
    DIR`` adds the checkpoints' held-out performance).

Timesteps are *agent* steps, SB3's count: one env step of n robots is n timesteps. Training
episodes are seeded ``seed, seed + 1, ...`` (one per env copy) at the start and continue the
env's random stream afterwards; :data:`EVAL_SEED_BASE` keeps the held-out evaluation seeds
apart from them. With ``randomize``, each training episode is built with the values its seed draws
(:mod:`learning.randomize`).
"""

from __future__ import annotations

import copy
import functools
import json
import platform
import shlex
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field

import baselines
from learning.modes import (
    MAX_ENVS,
    LearnedMode,
    get_algorithm,
    get_mode,
    mode_names,
    resolve_algo,
)
from learning.run_files import (
    ACTIVATIONS,
    CHECKPOINTS,
    CONFIG_FILE,
    CURVE_FILE,
    MODEL_FILE,
    MODEL_FORMAT,
    RUN_FILE,
    TB_DIR,
    check_shape,
    earlier_segments,
    last_checkpoint,
    read_model_meta,
)
from learning.run_files_sb3 import (
    checkpoint_callback,
    net_meta,
    no_distribution_checks,
    policy_kwargs,
    resume_model,
    save_checkpoint,
    save_policy,
)
from mrta_env.config import load_scenario
from mrta_env.config_errors import validate
from mrta_env.files import atomic_write_text, check_output_path
from mrta_env.schema import Real, Whole
from mrta_env.versions import versions
from mrta_env.yaml_input import read_yaml

__all__ = [
    "algo_class",
    "EVAL_SEED_BASE",
    "TrainResult",
    "train",
    "make_env",
    "model_shape",
    "read_model_meta",
    "check_shape",
    "evaluation_experiment",
    "last_checkpoint",
    "HyperParams",
    "MAX_ENVS",
]

#: held-out evaluation seeds start here, far from the training seeds
EVAL_SEED_BASE = 1_000_000
KEEP_CHECKPOINTS = 3
#: PPO settings used unless ``hyperparams`` says otherwise: ``n_steps`` per slot, so a rollout
#: holds ``n_steps x envs x robots`` samples; ``batch_size`` defaults to half a rollout (two
#: minibatches per epoch, as MAPPO-style shared-parameter PPO does), 5 epochs
DEFAULT_HYPERPARAMS: dict[str, Any] = {
    "n_steps": 128,
    "n_epochs": 5,
    "learning_rate": 3e-4,
    "reward_scale": 0.01,
}
#: the settings of :class:`HyperParams` that are the trainer's, not the SB3 algorithm's
TRAINER_SETTINGS = ("reward_scale",)
#: the most samples in one rollout (``n_steps x envs x robots``; the buffer holds them all)
MAX_ROLLOUT = 1 << 24


class HyperParams(BaseModel):
    """The SB3 algorithm arguments ``train(hyperparams=...)`` (``mrta train --hp``) accepts,
    each checked: finite numbers, integers where integers are meant, no booleans for numbers."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    n_steps: Annotated[Whole, Field(ge=1, le=100_000)] = 128
    batch_size: Annotated[Whole, Field(ge=2, le=MAX_ROLLOUT)] | None = None
    n_epochs: Annotated[Whole, Field(ge=1, le=1000)] = 5
    learning_rate: Annotated[Real, Field(gt=0, le=1)] = 3e-4
    gamma: Annotated[Real, Field(gt=0, le=1)] = 0.99
    gae_lambda: Annotated[Real, Field(ge=0, le=1)] = 0.95
    clip_range: Annotated[Real, Field(gt=0, le=10)] = 0.2
    clip_range_vf: Annotated[Real, Field(gt=0, le=1e6)] | None = None
    ent_coef: Annotated[Real, Field(ge=0, le=10)] = 0.0
    vf_coef: Annotated[Real, Field(ge=0, le=10)] = 0.5
    max_grad_norm: Annotated[Real, Field(gt=0, le=1e6)] = 0.5
    normalize_advantage: Annotated[bool, Field(strict=True)] = True
    target_kl: Annotated[Real, Field(gt=0, le=1e6)] | None = None
    stats_window_size: Annotated[Whole, Field(ge=1, le=100_000)] = 100
    #: the factor every training reward is multiplied by before the learner sees it (the env's
    #: reward, logs and evaluations stay unscaled). PPO clips one gradient norm over actor and
    #: critic together; with the env's rewards (tens per task finished on time) the critic's
    #: squared error dwarfs the policy's loss (gradient norms about 950 and 0.6 on the deadline
    #: preset) and the clip leaves the actor almost nothing. 0.01 brings returns to order 1.
    reward_scale: Annotated[Real, Field(gt=0, le=1e6)] = 0.01


class SetNetArgs(BaseModel):
    """``train(net=...)`` for the slot-equivariant network (:mod:`learning.nets`): ``"set"``,
    or a mapping with ``kind: set`` and any of the fields below."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    kind: Literal["set"]
    #: None: :data:`learning.nets.DEFAULT_HIDDEN`
    hidden: Annotated[Whole, Field(ge=1, le=512)] | None = None
    activation: Literal[tuple(ACTIVATIONS)] = "tanh"  # type: ignore[valid-type]


def check_net(net: Any, mode: LearnedMode) -> dict[str, Any]:
    """``net`` (``"mlp"``, ``"set"`` or a mapping, :class:`SetNetArgs`) as the settings a run
    records: ``{"kind": "mlp"}`` or the set network's kind, width and activation; one error
    naming the value and what is allowed."""
    if net == "mlp" or net == {"kind": "mlp"}:
        return {"kind": "mlp"}
    from learning.nets import DEFAULT_HIDDEN, layout_modes  # torch: imported when needed

    if net == "set":
        net = {"kind": "set"}
    if not isinstance(net, dict) or net.get("kind") != "set":
        raise ValueError(f"net={net!r}; allowed: mlp, set (or a mapping with kind: set)")
    if mode.name not in layout_modes():
        raise ValueError(
            f"net='set': mode {mode.name!r} has no slot layout (learning.nets); set networks "
            f"exist for mode {' or '.join(map(repr, layout_modes()))}"
        )
    checked = validate(SetNetArgs, net, "net").model_dump()
    return {**checked, "hidden": checked["hidden"] or DEFAULT_HIDDEN}


def reward_scale(hp: dict[str, Any]) -> float:
    """The run's ``reward_scale`` (:class:`HyperParams`); 1.0 for a run recorded before it."""
    return float(hp.get("reward_scale", 1.0))


def check_hyperparams(hyperparams: dict[str, Any] | None) -> dict[str, Any]:
    """:data:`DEFAULT_HYPERPARAMS` with ``hyperparams`` over them, validated
    (:class:`HyperParams`); one :class:`~mrta_env.config_errors.ConfigError` naming each bad
    key, its value and what is allowed."""
    given = {**DEFAULT_HYPERPARAMS, **dict(hyperparams or {})}
    checked = validate(HyperParams, given, "hyper-parameters (--hp)")
    return {k: getattr(checked, k) for k in given}


@dataclass
class TrainResult:
    """What :func:`train` made: the folder, the model file, its steps and throughput."""

    out: Path
    model_path: Path
    num_timesteps: int
    env_steps_per_s: float
    wall_time_s: float
    config: dict[str, Any] = field(repr=False)
    model: Any = field(default=None, repr=False)


# --------------------------------------------------------------------------- envs and shapes


def make_env(
    mode: str,
    scenario: Any,
    overrides: dict[str, Any] | None = None,
    auction: dict[str, Any] | None = None,
):
    """The ParallelEnv a ``mode`` learner trains on (the mode's factory in
    :mod:`learning.modes`; picklable as a ``functools.partial``)."""
    return get_mode(mode).make_env(scenario, dict(overrides or {}), dict(auction or {}))


def model_shape(mode: str, env: Any) -> dict[str, Any]:
    """The shape a model must match: mode, K, robot count, observation and action sizes."""
    a = env.possible_agents[0]
    space = env.action_space(a)
    actions = int(space.n) if hasattr(space, "n") else int(space.shape[0])
    return {
        "mode": mode,
        "K": int(env.K),
        "robots": int(env.n),
        "observation_size": int(env.observation_space(a).shape[0]),
        "actions": actions,
    }


def _versions() -> dict[str, str]:
    return versions(("mrta-env", "torch", "stable-baselines3", "sb3-contrib", "gymnasium",
                     "pettingzoo", "numpy", "pymunk"), core=False)  # fmt: skip


# --------------------------------------------------------------------------- train


def algo_class(algo: str):
    """The SB3 algorithm class of ``algo`` (:mod:`learning.modes`)."""
    return get_algorithm(algo).sb3_class()


def policy_class(algo: str, net: str = "mlp") -> Any:
    """The network class ``algo`` trains (:mod:`learning.modes`): with ``net="mlp"`` SB3's MLP
    actor-critic for ``ppo``, and for ``maskable_ppo`` the same masked MLP with a cheaper
    rollout step (:class:`learning.policies.MaskedMlpPolicy`); with ``net="set"`` the
    slot-equivariant networks (:class:`learning.policies.SetPolicy`, ``MaskedSetPolicy``)."""
    return get_algorithm(algo).policy_for(net)


def _check_imitation(mode: LearnedMode, teacher: str, episodes: int, epochs: int) -> None:
    if not mode.imitation:
        can = [m for m in mode_names() if get_mode(m).imitation]
        raise ValueError(
            f"imitate={teacher!r} needs mode={' or '.join(map(repr, can))} (a teacher picks "
            f"tasks; mode={mode.name!r} cannot copy one)"
        )
    for key, v in (("imitate_episodes", episodes), ("imitate_epochs", epochs)):
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise ValueError(f"{key}={v!r}: must be a whole number >= 1")
    try:
        name, params = baselines.parse_policy_spec(teacher)
        baselines.make(name, **params)
    except (ValueError, TypeError, KeyError) as exc:
        raise ValueError(f"imitate={teacher!r}: {exc}") from None


def _check_args(
    mode: str, algo: str | None, timesteps: int, envs: int, seed: int, keep_checkpoints: int,
    backend: str = "sb3",
) -> tuple[LearnedMode, str]:  # fmt: skip
    """The mode and the algorithm (``None``: the mode's default), and the counts, checked."""
    algo = resolve_algo(mode, algo)
    if get_algorithm(algo).backend != backend:
        raise ValueError(f"algo={algo!r} trains on the {get_algorithm(algo).backend} backend "
                         f"(--backend {get_algorithm(algo).backend}), not on {backend}")  # fmt: skip
    for name, v, low in (("timesteps", timesteps, 1), ("envs", envs, 1), ("seed", seed, 0),
                         ("keep_checkpoints", keep_checkpoints, 0)):  # fmt: skip
        if isinstance(v, bool) or not isinstance(v, int) or v < low:
            extra = " (0: keep all)" if name == "keep_checkpoints" else ""
            raise ValueError(f"{name}={v!r}: must be a whole number >= {low}{extra}")
    if envs > MAX_ENVS:
        raise ValueError(f"envs={envs!r}: at most {MAX_ENVS} (each env copy is a process)")
    return get_mode(mode), algo


def _scenario_arg(scenario: Any) -> Any:
    """A scenario as a string a worker (and config.yaml) can use: a preset name or an absolute
    YAML path; mappings are kept as they are."""
    if isinstance(scenario, (str, Path)):
        p = Path(scenario)
        if p.suffix in (".yaml", ".yml") and p.exists():
            return str(p.resolve())
        return str(scenario)
    return scenario


@dataclass
class _Plan:
    """A training run as :func:`train` checked it, before anything is built or written."""

    scenario: Any
    cfg: Any  #: the resolved ScenarioConfig
    mode: LearnedMode
    algo: str
    overrides: dict[str, Any]
    auction: dict[str, Any]
    hp: dict[str, Any]
    out: Path
    timesteps: int
    seed: int
    envs: int
    resume: bool
    settings: dict[str, Any]  #: what run.yaml records, and what a resume must repeat
    net: dict[str, Any] = field(default_factory=lambda: {"kind": "mlp"})
    imitate: str | None = None
    imitate_episodes: int = 16
    imitate_epochs: int = 30
    #: ``--randomize``: the checked ranges (:class:`learning.randomize.Randomization`)
    randomize: Any = None

    def env_factory(self) -> Any:
        """The picklable factory of the env of the run's scenario (the teacher's, in
        imitation)."""
        return functools.partial(make_env, self.mode.name, self.scenario, self.overrides,
                                 self.auction)  # fmt: skip

    def train_env_factory(self) -> Any:
        """The picklable factory of the env the learner trains on: :meth:`env_factory`'s, or
        with ``randomize`` the env that draws each episode's values
        (:class:`learning.randomize.RandomizedEnv`)."""
        if self.randomize is None:
            return self.env_factory()
        from learning.randomize import randomized_env

        r = self.randomize
        return functools.partial(randomized_env, self.mode.name, self.scenario, self.overrides,
                                 self.auction, dict(r.entries), r.max_robots)  # fmt: skip


def _plan(
    scenario: Any, mode: str, algo: str | None, timesteps: int, seed: int, out: str | Path,
    envs: int, overrides: dict[str, Any] | None, resume: bool, auction: dict[str, Any] | None,
    hyperparams: dict[str, Any] | None, keep_checkpoints: int, imitate: str | None,
    imitate_episodes: int, imitate_epochs: int, net: Any = "mlp",
    randomize: dict[str, Any] | None = None, backend: str = "sb3",
) -> _Plan:  # fmt: skip
    """Step 1: every argument checked, the scenario resolved; nothing built or written."""
    spec, algo = _check_args(mode, algo, timesteps, envs, seed, keep_checkpoints, backend)
    net = check_net(net, spec)
    overrides = dict(overrides or {})
    auction = dict(auction or {})
    if auction and not spec.takes_auction:
        takes = [m for m in mode_names() if get_mode(m).takes_auction]
        raise ValueError(f"auction parameters only apply to mode={' or '.join(map(repr, takes))}")
    hp = check_hyperparams(hyperparams)
    out = check_output_path(out, "out", kind="folder")  # e.g. an existing file: refused here
    scenario = _scenario_arg(scenario)
    cfg = load_scenario(scenario, overrides)  # a bad scenario or override fails here
    from learning.randomize import check_randomize

    rand = check_randomize(randomize, scenario, overrides, spec, net["kind"], auction)
    slots = (rand.max_robots if rand is not None else None) or cfg.n_robots  # padded team
    rollout = int(hp["n_steps"]) * envs * slots
    if rollout > MAX_ROLLOUT:
        raise ValueError(
            f"n_steps={hp['n_steps']} x envs={envs} x {slots} robots = {rollout:,} "
            f"samples per rollout; at most {MAX_ROLLOUT:,}"
        )
    if rollout < 2:
        raise ValueError("n_steps x envs x robots must be at least 2 (PPO needs 2 samples)")
    if hp.get("batch_size") is None:
        hp["batch_size"] = max(2, rollout // 2)
    if spec.check_auction is not None:
        spec.check_auction(auction)  # bad auction parameters fail here
    if imitate is not None:
        _check_imitation(spec, imitate, imitate_episodes, imitate_epochs)
    settings = {
        "scenario": scenario if isinstance(scenario, str) else copy.deepcopy(scenario),
        "overrides": overrides,
        "mode": spec.name,
        "algo": algo,
        "seed": seed,
        "envs": envs,
        "auction": auction,
        "hyperparams": hp,
    }
    if imitate is not None:  # recorded only when used: older runs resume unchanged
        settings["imitate"] = {"teacher": imitate, "episodes": imitate_episodes,
                               "epochs": imitate_epochs}  # fmt: skip
    if net["kind"] != "mlp":  # likewise: an MLP run's settings are those of before
        settings["net"] = net
    if rand is not None:  # likewise; a resume with other ranges is refused
        settings["randomize"] = {k: dict(e) for k, e in rand.entries.items()}
    return _Plan(scenario, cfg, spec, algo, overrides, auction, hp, out, timesteps, seed, envs,
                 resume, json.loads(json.dumps(settings, default=str)), net, imitate,
                 imitate_episodes, imitate_epochs, rand)  # fmt: skip


def _checkpoint_to_resume(plan: _Plan) -> Path | None:
    """Step 2: the output folder checked: a resume needs a checkpoint and the same settings, a
    new run an empty folder; the checkpoint to resume from, if any."""
    out, run_file = plan.out, plan.out / RUN_FILE
    ckpt = last_checkpoint(out)
    if plan.resume:
        if ckpt is None:
            raise ValueError(f"resume: no checkpoint in {out / CHECKPOINTS} to resume from")
        before = read_yaml(run_file, f"resume: {run_file}") if run_file.exists() else None
        if before is not None and before != plan.settings:
            diffs = [f"{k}: {before.get(k)!r} then, {v!r} now"
                     for k, v in plan.settings.items() if before.get(k) != v]  # fmt: skip
            raise ValueError(
                f"resume: {out} was trained with other settings ({'; '.join(diffs)}); "
                "choose another --out or the same settings"
            )
        return ckpt
    if ckpt is not None or (out / MODEL_FILE).exists():
        raise ValueError(
            f"{out} already holds a training run; pass resume (--resume) to continue it, or "
            "choose another output folder (--out). Nothing was changed."
        )
    return None


def _probe(plan: _Plan) -> tuple[dict[str, Any], int]:
    """Step 3: one env built to read the model's shape and the robot count."""
    probe = plan.train_env_factory()()
    try:
        return model_shape(plan.mode.name, probe), int(probe.n)
    finally:
        probe.close()


def _build_model(plan: _Plan, venv: Any, ckpt: Path | None, shape: dict[str, Any]) -> Any:
    """Step 4: the SB3 model, new or resumed from ``ckpt``."""
    tb = str(plan.out / TB_DIR)
    kind = plan.net["kind"]
    if ckpt is not None:
        return resume_model(ckpt, plan.algo, venv, plan.hp, shape, tb, kind)
    kwargs = policy_kwargs(plan.net, plan.mode.name)
    hp = {k: v for k, v in plan.hp.items() if k not in TRAINER_SETTINGS}
    try:
        return algo_class(plan.algo)(policy_class(plan.algo, kind), venv, seed=plan.seed,
                                     device="cpu", verbose=0, tensorboard_log=tb,
                                     **({"policy_kwargs": kwargs} if kwargs else {}),
                                     **hp)  # fmt: skip
    except TypeError as exc:
        raise ValueError(f"hyperparams: {exc}") from None


def _imitate(plan: _Plan, model: Any, progress: bool) -> dict[str, Any] | None:
    """Step 5 (``imitate``, a new run only): the teacher's episodes recorded and copied into
    ``model``'s network; what config.yaml records of it."""
    if plan.imitate is None or plan.resume:
        return None
    from learning.imitation import collect, pretrain

    t0 = time.perf_counter()
    seeds = [plan.seed + i for i in range(plan.imitate_episodes)]
    demos = collect(plan.env_factory(), plan.imitate, seeds, gamma=float(model.gamma),
                    progress=progress)  # fmt: skip
    fit = pretrain(model.policy, demos, epochs=plan.imitate_epochs, seed=plan.seed,
                   progress=progress, return_scale=reward_scale(plan.hp))  # fmt: skip
    return {**plan.settings["imitate"], "decisions": len(demos),
            "teacher_on_time": round(demos.teacher_on_time, 2),
            **{k: round(v, 4) for k, v in fit.items()},
            "wall_time_s": round(time.perf_counter() - t0, 1)}  # fmt: skip


def _start_folder(plan: _Plan, model: Any, meta: dict[str, Any], imitated: bool) -> None:
    """Step 6, once the model could be built: run.yaml, and the imitation's copy as the
    step-0 checkpoint (the curve's first point)."""
    plan.out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(plan.out / RUN_FILE, yaml.safe_dump(plan.settings, sort_keys=False))
    if imitated:
        (plan.out / CHECKPOINTS).mkdir(exist_ok=True)
        save_checkpoint(model, plan.out / CHECKPOINTS / f"step_{0:012d}.zip", meta)


def _learn(
    plan: _Plan, model: Any, meta: dict[str, Any], checkpoint_every: int | None,
    keep_checkpoints: int, callbacks: list[Any] | None, progress: bool,
) -> float:  # fmt: skip
    """Step 7: PPO up to ``timesteps`` agent steps, checkpoints saved on the way; the wall
    time of the training."""
    every = checkpoint_every or max(1, plan.timesteps // 10)
    cbs = [checkpoint_callback(plan.out / CHECKPOINTS, every, meta, int(keep_checkpoints)),
           *(callbacks or [])]  # fmt: skip
    t0 = time.perf_counter()
    remaining = max(0, plan.timesteps - model.num_timesteps)
    if remaining:
        with no_distribution_checks():
            model.learn(total_timesteps=remaining, callback=cbs, progress_bar=progress,
                        reset_num_timesteps=not plan.resume,
                        tb_log_name=f"{plan.mode.name}_{plan.algo}")  # fmt: skip
    return time.perf_counter() - t0


def _finish(
    plan: _Plan, model: Any, meta: dict[str, Any], ckpt: Path | None, start_steps: int,
    n_agents: int, wall: float, imitation: dict[str, Any] | None, command: str | None,
) -> TrainResult:  # fmt: skip
    """Step 8: model.zip, config.yaml and curve.png written."""
    import torch

    out = plan.out
    done = model.num_timesteps - start_steps
    steps_per_s = done / n_agents / wall if wall > 0 and done else float("nan")
    earlier = earlier_segments(out / CONFIG_FILE) if plan.resume else []
    model_path = out / MODEL_FILE
    save_policy(model, model_path, meta)
    config = {
        "command": command or _python_call(plan.settings, plan.timesteps, out, plan.resume),
        **plan.settings,
        "scenario_name": plan.cfg.name,
        "scenario_config": plan.cfg.model_dump(mode="json"),
        "timesteps": plan.timesteps,
        "num_timesteps": int(model.num_timesteps),
        "resumed_from": str(ckpt) if plan.resume else None,
        "earlier_segments": earlier,
        "total_wall_time_s": round(wall + sum(e.get("wall_time_s") or 0 for e in earlier), 3),
        **({"imitation": imitation} if imitation is not None else {}),
        **_randomize_record(plan),
        "shape": meta["shape"],
        "net": meta["net"],
        "wall_time_s": round(wall, 3),
        "env_steps_per_s": round(steps_per_s, 2) if steps_per_s == steps_per_s else None,
        "torch_threads": torch.get_num_threads(),
        "versions": _versions(),
        "platform": platform.platform(),
    }
    atomic_write_text(out / CONFIG_FILE, yaml.safe_dump(config, sort_keys=False))
    try:
        from learning.curves import plot_curve

        plot_curve(out, out / CURVE_FILE,
                   title=f"{plan.cfg.name}: {plan.mode.name} mode, {plan.algo}")  # fmt: skip
    except ImportError:  # matplotlib or tensorboard missing: the model is written all the same
        pass
    return TrainResult(out, model_path, int(model.num_timesteps), steps_per_s, wall, config, model)


def _randomize_record(plan: _Plan) -> dict[str, Any]:
    """What config.yaml adds for ``--randomize`` (the ranges are in the settings): the rule,
    and the padded team size when the team size varies."""
    r = plan.randomize
    if r is None:
        return {}
    from learning.randomize import RULE

    team = {"padded_robots": r.max_robots, "robots_range": [r.min_robots, r.max_robots]}
    return {"randomize_rule": RULE, **(team if r.max_robots is not None else {})}


def train(
    scenario: Any = "deadline",
    mode: str = "task",
    algo: str | None = None,
    timesteps: int = 100_000,
    seed: int = 0,
    out: str | Path = "runs/train",
    envs: int = 1,
    overrides: dict[str, Any] | None = None,
    resume: bool = False,
    auction: dict[str, Any] | None = None,
    hyperparams: dict[str, Any] | None = None,
    checkpoint_every: int | None = None,
    progress: bool = True,
    callbacks: list[Any] | None = None,
    command: str | None = None,
    torch_threads: int = 1,
    keep_checkpoints: int = KEEP_CHECKPOINTS,
    imitate: str | None = None,
    imitate_episodes: int = 16,
    imitate_epochs: int = 30,
    net: Any = "mlp",
    randomize: dict[str, Any] | None = None,
) -> TrainResult:
    """Train a parameter-shared policy and write ``out`` (module docstring).

    :param scenario: preset name, YAML path or mapping.
    :param mode: a learned-policy mode of :mod:`learning.modes`: ``"task"`` (the task-choice
        env) or ``"bid"`` (the bid env), or one registered since.
    :param algo: an algorithm the mode trains with; None: the mode's default
        (``maskable_ppo`` for ``task``, ``ppo`` for ``bid``).
    :param timesteps: agent steps to train in total (a resumed run counts its earlier ones).
    :param seed: seeds the network, SB3 and the first training episodes.
    :param out: the output folder.
    :param envs: env copies, each in its own worker process when > 1 (at most
        :data:`~learning.modes.MAX_ENVS`).
    :param overrides: dotted scenario overrides (``{"tasks.deadline": 900}``).
    :param resume: continue from the last checkpoint in ``out``.
    :param auction: ``guerrero_oliver`` parameters of the bid env's auction (bid mode).
    :param hyperparams: SB3 algorithm arguments (:class:`HyperParams`: ``n_steps``,
        ``gamma``...).
    :param checkpoint_every: agent steps between checkpoints (default: a tenth of the run).
    :param progress: show SB3's progress bar (tqdm + rich).
    :param callbacks: extra SB3 callbacks.
    :param command: the command line to record in config.yaml (default: this call).
    :param torch_threads: torch's intra-op threads (the networks are small: one thread is
        fastest, and leaves the other cores to the env workers).
    :param keep_checkpoints: checkpoints kept (the newest); 0 keeps every one.
    :param imitate: task mode: a policy spec (``guerrero_oliver:model=FILE,...``) the network
        copies before PPO starts (:mod:`learning.imitation`); its episodes are played on the
        training seeds ``seed, seed + 1, ...``, and the copy is saved as the step-0 checkpoint.
    :param imitate_episodes: teacher episodes recorded for the copy.
    :param imitate_epochs: passes of behaviour cloning over them.
    :param net: the network: ``"mlp"`` (SB3's MLP actor-critic, the default) or ``"set"`` (the
        slot-equivariant network of :mod:`learning.nets`, which plays any K and any team size;
        a mapping ``{"kind": "set", "hidden": 64, "activation": "tanh"}`` sets its size,
        :class:`SetNetArgs`); recorded in run.yaml (set only), config.yaml and the model file.
    :param randomize: training across conditions (``mrta train --randomize``): ``{KEY:
        "LOW:HIGH" | "V1,V2,..." | {"low": L, "high": H} | [V1, V2, ...]}``, each episode's
        values drawn from its seed (:mod:`learning.randomize`); a varying team size is padded
        to the largest team and needs ``net="set"``. The checked ranges and their rule are
        recorded in run.yaml (a resume must repeat them) and config.yaml.
    """
    plan = _plan(scenario, mode, algo, timesteps, seed, out, envs, overrides, resume,
                 auction, hyperparams, keep_checkpoints, imitate, imitate_episodes,
                 imitate_epochs, net, randomize)  # fmt: skip
    ckpt = _checkpoint_to_resume(plan)

    import torch
    from stable_baselines3.common.vec_env import VecMonitor

    from learning.vec_env import ScaledRewards, make_vec_env

    torch.set_num_threads(torch_threads)
    shape, n_agents = _probe(plan)
    venv = ScaledRewards(VecMonitor(make_vec_env(plan.train_env_factory(), envs=plan.envs)),
                         reward_scale(plan.hp))  # fmt: skip
    try:
        model = _build_model(plan, venv, ckpt, shape)
        meta = {"format": MODEL_FORMAT, "shape": shape, "algo": plan.algo,
                "net": net_meta(model.policy), "auction": plan.auction,
                "scenario": plan.settings["scenario"], "overrides": plan.overrides}  # fmt: skip
        imitation = _imitate(plan, model, progress)
        _start_folder(plan, model, meta, imitation is not None)  # the first thing written
        start_steps = model.num_timesteps
        wall = _learn(plan, model, meta, checkpoint_every, keep_checkpoints, callbacks, progress)
    finally:
        venv.close()
    return _finish(plan, model, meta, ckpt, start_steps, n_agents, wall, imitation, command)


def _python_call(settings: dict[str, Any], timesteps: int, out: Path, resume: bool) -> str:
    args = ", ".join(
        f"{k}={v!r}" for k, v in {**settings, "timesteps": timesteps, "out": str(out),
                                  "resume": resume}.items()
    )  # fmt: skip
    return f"learning.train.train({args})  # {shlex.join([sys.executable, *sys.argv])}"


# --------------------------------------------------------------------------- evaluation


def evaluation_experiment(
    out: str | Path, seeds: list[int] | int = 10, policies: list[str] | None = None
) -> dict[str, Any]:
    """An experiment (a mapping ``mrta compare`` runs) that evaluates ``out/model.zip``
    against every built-in baseline (or ``policies``) on the same held-out seeds
    (``EVAL_SEED_BASE + i`` when ``seeds`` is a count), in the model's scenario."""
    out = Path(out)
    model = out / MODEL_FILE
    meta = read_model_meta(model)
    if isinstance(seeds, int):
        seeds = [EVAL_SEED_BASE + i for i in range(seeds)]
    plugins = baselines.load_plugins()  # e.g. `learned` itself: not a baseline
    names = policies or [n for n in baselines.available() if n not in plugins]
    return {
        "name": f"eval_{out.name}",
        "description": f"{model} against the baselines on held-out seeds",
        "scenario": meta["scenario"],
        "set": meta.get("overrides") or {},
        "policies": [{"name": "learned", "path": str(model.resolve())}]
        + [{"name": n} for n in names],
        "seeds": list(seeds),
    }
