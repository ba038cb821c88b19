"""The SB3 side of a training run's files (:mod:`learning.run_files` holds the formats):
the ``net`` a model file records of an SB3 network, checkpoints (whole SB3 models with
``mrta.json``) and the final model file (``mrta.json`` and the weights only), the callback that
saves checkpoints while training, and resuming from a checkpoint through SB3's loader with a
replacement for every pickled entry, so that nothing in the file is unpickled; and torch's
distribution checks switched off while SB3 trains."""

from __future__ import annotations

import contextlib
import io
import json
import zipfile
from collections import deque
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from learning.modes import get_algorithm
from learning.run_files import (
    ACTIVATIONS,
    EPISODES_NAME,
    META_NAME,
    check_shape,
    read_checkpoint,
    sb3_custom_objects,
    write_policy_file,
)
from mrta_env.files import atomic_write

__all__ = [
    "no_distribution_checks",
    "net_meta",
    "save_checkpoint",
    "save_policy",
    "resume_model",
    "policy_kwargs",
    "checkpoint_callback",
]


def net_meta(policy: Any) -> dict[str, Any]:
    """The ``net`` entry of a model file's metadata for an SB3 actor-critic ``policy``; a
    ``ValueError`` for a network the model files cannot describe."""
    if hasattr(policy, "net_meta"):  # a network that describes itself (learning.policies)
        return policy.net_meta()
    arch = policy.net_arch
    pi, vf = (arch, arch) if isinstance(arch, list) else (arch.get("pi", []), arch.get("vf", []))
    names = {cls: name for name, cls in ACTIVATIONS.items()}
    activation = names.get(getattr(policy.activation_fn, "__name__", None))
    from stable_baselines3.common.torch_layers import FlattenExtractor

    if (
        activation is None
        or not isinstance(policy.features_extractor, FlattenExtractor)
        or not policy.share_features_extractor
        or getattr(policy, "use_sde", False)
        or policy.squash_output
    ):
        raise ValueError(
            "this network cannot be described in a model file: an MLP actor-critic on the flat "
            f"observation with one of the activations {', '.join(ACTIVATIONS)} is needed"
        )
    return {"kind": "mlp", "pi": [int(x) for x in pi], "vf": [int(x) for x in vf],
            "activation": activation}  # fmt: skip


def save_checkpoint(model: Any, path: Path, meta: dict[str, Any]) -> None:
    """Write a checkpoint, atomically: the whole SB3 model with ``meta`` inside, and its last
    finished episodes as JSON (what SB3 pickles in its data, which a resume does not read)."""
    episodes = [{"r": float(e["r"]), "l": int(e["l"]), "t": float(e["t"])}
                for e in (model.ep_info_buffer or [])]  # fmt: skip

    def write(tmp: str) -> None:
        model.save(tmp)
        with zipfile.ZipFile(tmp, "a") as z:
            z.writestr(META_NAME, json.dumps(meta, indent=1, sort_keys=True))
            z.writestr(EPISODES_NAME, json.dumps(episodes))

    atomic_write(path, write, durable=True)


def save_policy(model: Any, path: Path, meta: dict[str, Any]) -> None:
    """Write the final model file, atomically: ``meta`` and the network's weights only."""
    atomic_write(
        path, lambda tmp: write_policy_file(tmp, meta, model.policy.state_dict()), durable=True
    )


def policy_kwargs(net: dict[str, Any], mode: str) -> dict[str, Any]:
    """The ``policy_kwargs`` SB3 builds the network a model file's ``net`` describes with (the
    MLP: none, SB3's default network)."""
    if net["kind"] == "mlp":
        return {}
    from learning.policies import set_policy_kwargs

    return set_policy_kwargs(net, mode)


def resume_model(
    ckpt: Path, algo: str, venv: Any, hp: dict[str, Any], shape: dict[str, Any], tb: str,
    kind: str = "mlp",
) -> Any:  # fmt: skip
    """The SB3 model of checkpoint ``ckpt``, on ``venv``, loaded by SB3's own loader with a
    replacement for every pickled entry of its ``data`` (the network class, the spaces, the
    schedules from ``hp``; the last observations start empty, as the env restarts; the last
    finished episodes come from the checkpoint's JSON), from the bytes that were checked;
    nothing in the file is unpickled. ``kind``: the network kind the run trains, which must be
    the checkpoint's."""
    meta, raw, data, episodes = read_checkpoint(ckpt)
    check_shape(meta.model_dump(mode="json"), shape, ckpt)
    if meta.algo != algo:
        raise ValueError(f"resume: {ckpt} was trained with algo={meta.algo!r}, not {algo!r}")
    spec = get_algorithm(algo)
    net = meta.net.model_dump(mode="json")
    if net["kind"] != kind:
        raise ValueError(f"resume: {ckpt} was trained with net={net['kind']!r}, not {kind!r}")
    replacements = {
        "policy_class": spec.policy_for(kind),
        "policy_kwargs": policy_kwargs(net, meta.shape.mode),
        "observation_space": venv.observation_space,
        "action_space": venv.action_space,
        "learning_rate": hp["learning_rate"],
        "lr_schedule": None,  # rebuilt from learning_rate
        "clip_range": hp.get("clip_range", 0.2),
        "clip_range_vf": hp.get("clip_range_vf"),
        "rollout_buffer_class": None,  # the algorithm's own
        "rollout_buffer_kwargs": {},
        "action_noise": None,
        "_last_obs": None,
        "_last_episode_starts": None,
        "_last_original_obs": None,
        "ep_info_buffer": None,
        "ep_success_buffer": None,
    }
    custom = sb3_custom_objects(data, replacements, ckpt)
    try:
        model = spec.sb3_class().load(io.BytesIO(raw), env=venv, device="cpu",
                                      custom_objects=custom, tensorboard_log=tb)  # fmt: skip
    except Exception as exc:  # SB3 raises many kinds; torch's refusals included
        first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
        raise ValueError(f"resume: {ckpt} cannot be loaded, refused: {first[:300]}") from None
    if episodes is not None:  # the logged mean return goes on over the same episodes
        model.ep_info_buffer = deque(episodes, maxlen=model._stats_window_size)
        model.ep_success_buffer = deque(maxlen=model._stats_window_size)
    return model


def checkpoint_callback(folder: Path, every: int, meta: dict[str, Any], keep: int):
    from stable_baselines3.common.callbacks import BaseCallback

    class Checkpoints(BaseCallback):
        """Saves the model every ``every`` agent steps and at the end; keeps the last few.

        Saves happen between a policy update and the next rollout (and after the last update),
        so a checkpoint's weights, optimizer state and step counter belong together."""

        def __init__(self) -> None:
            super().__init__()
            self.last = 0

        def _on_training_start(self) -> None:
            self.last = self.model.num_timesteps

        def _save(self) -> None:
            save_checkpoint(self.model, folder / f"step_{self.model.num_timesteps:012d}.zip", meta)
            self.last = self.model.num_timesteps
            if keep > 0:
                for old in sorted(folder.glob("step_*.zip"))[:-keep]:
                    old.unlink(missing_ok=True)

        def _on_rollout_start(self) -> None:
            if self.model.num_timesteps - self.last >= every:
                self._save()

        def _on_step(self) -> bool:
            return True

        def _on_training_end(self) -> None:
            self._save()

    return Checkpoints()


@contextlib.contextmanager
def no_distribution_checks() -> Iterator[None]:
    """torch's argument checks of its distributions off while training, the previous setting
    restored after: SB3 builds a distribution for every rollout step (bid mode) and every
    minibatch (both modes), and the checks (a debugging aid, on by default) cost about 5% of
    a task-mode training step before its rollout step stopped building them; a non-finite
    output still fails, in the sampling."""
    import torch

    before = torch.distributions.Distribution._validate_args
    torch.distributions.Distribution.set_default_validate_args(False)
    try:
        yield
    finally:
        torch.distributions.Distribution.set_default_validate_args(before)
