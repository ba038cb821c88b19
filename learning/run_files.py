"""The files of a training run's folder (what :func:`learning.train.train` writes, what
:mod:`learning.curves` and the ``learned`` policy read), and the model files themselves.

A model file is a zip that is read without unpickling anything:

``mrta.json``
    Its metadata (:class:`ModelMeta`, format :data:`MODEL_FORMAT`): the shape it plays (mode,
    K, robots, observation and action sizes), the algorithm, the network's architecture
    (``net``), the auction's parameters (bid mode) and the scenario it was trained on.
``policy.pth``
    The network's weights, a state dict of tensors, read with ``torch.load(weights_only=True)``
    into the network ``mrta.json`` describes.

``mrta train`` writes the final ``model.zip`` with these two members only. Its checkpoints are
whole SB3 models (``data``, the optimizer state...) with ``mrta.json`` beside them: the
``learned`` policy and ``mrta curve`` read only the two members above; ``mrta train --resume``
hands SB3's loader a replacement for every pickled entry of ``data``
(:func:`sb3_custom_objects`), so nothing in the file is unpickled there either. Every member is
read with a size bound checked before it is inflated (:func:`read_member`).

Model files of the earlier format (an ``mrta.json`` without ``format`` and ``net``) are
refused with the way to convert them: ``python -m learning.run_files upgrade OLD NEW``
(:func:`upgrade_model_file`, which itself unpickles nothing).
"""

from __future__ import annotations

import io
import json
import zipfile
from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from mrta_env.config_errors import ConfigError, FieldErrors, validate
from mrta_env.json_input import parse_json
from mrta_env.yaml_input import read_yaml

__all__ = [
    "MODEL_FILE",
    "CONFIG_FILE",
    "RUN_FILE",
    "CHECKPOINTS",
    "TB_DIR",
    "CURVE_FILE",
    "META_NAME",
    "POLICY_NAME",
    "MODEL_FORMAT",
    "ACTIVATIONS",
    "ModelMeta",
    "MlpNet",
    "SetNet",
    "SetModelMeta",
    "ModelShape",
    "read_member",
    "read_model_meta",
    "read_policy_state",
    "check_shape",
    "write_policy_file",
    "sb3_custom_objects",
    "upgrade_model_file",
    "last_checkpoint",
    "earlier_segments",
]

MODEL_FILE = "model.zip"
CONFIG_FILE = "config.yaml"
RUN_FILE = "run.yaml"
CHECKPOINTS = "checkpoints"
TB_DIR = "tb"
CURVE_FILE = "curve.png"
#: the metadata inside a model file: its shape, algorithm, network, auction, scenario
META_NAME = "mrta.json"
#: the network's weights inside a model file (SB3 names it so too)
POLICY_NAME = "policy.pth"
#: a checkpoint's last finished training episodes (SB3's ``ep_info_buffer``, as JSON)
EPISODES_NAME = "mrta_episodes.json"
#: the version of :class:`ModelMeta` this code writes and reads
MODEL_FORMAT = 2

#: bounds checked on a member's declared size before it is read (and again while reading)
META_MAX_BYTES = 1 << 20
POLICY_MAX_BYTES = 64 << 20
DATA_MAX_BYTES = 64 << 20
OPTIMIZER_MAX_BYTES = 160 << 20
#: a whole checkpoint read for resuming (and the members a zip may list)
CHECKPOINT_MAX_BYTES = 320 << 20
MAX_MEMBERS = 32
#: the most weights a network in a model file may have (16M floats, 64 MB)
MAX_PARAMETERS = 16_000_000

#: the activations a network may use: the name in ``mrta.json`` -> the ``torch.nn`` class
ACTIVATIONS = {"tanh": "Tanh", "relu": "ReLU", "elu": "ELU", "leaky_relu": "LeakyReLU",
               "gelu": "GELU", "silu": "SiLU"}  # fmt: skip


# --------------------------------------------------------------------------- the metadata


class _Strict(BaseModel):
    """JSON as written: no type coercion ("3" is not 3, true is not 1), no unknown keys."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)


Size = Annotated[int, Field(ge=1, le=1_000_000)]
Layer = Annotated[int, Field(ge=1, le=4096)]


class ModelShape(_Strict):
    """What a model plays: it must match the scenario's (``check_shape`` in learning.train)."""

    mode: str = Field(description="a learned-policy mode (task or bid)")
    K: Annotated[int, Field(ge=1, le=10_000)]
    robots: Annotated[int, Field(ge=1, le=100_000)]
    observation_size: Size
    actions: Size

    @model_validator(mode="after")
    def _known_mode(self) -> ModelShape:
        from learning.modes import mode_names

        if self.mode not in mode_names():
            raise FieldErrors(
                [("shape.mode", self.mode, f"unknown mode; allowed: {', '.join(mode_names())}")]
            )
        return self


class MlpNet(_Strict):
    """SB3's actor-critic MLP: separate ``pi`` (actor) and ``vf`` (critic) hidden layers on the
    flat observation, one activation, the action head of the mode (a categorical over the
    actions in task mode, a diagonal Gaussian with a learned ``log_std`` in bid mode).

    ``net`` names its ``kind``: the other network, :class:`SetNet`, is another model with its
    own ``kind``, read by :class:`SetModelMeta` (:func:`validate_meta` picks the class by the
    kind, so that every error names the field of that network)."""

    kind: Literal["mlp"] = Field(description="the network's kind: mlp or set")
    pi: Annotated[list[Layer], Field(min_length=0, max_length=16)]
    vf: Annotated[list[Layer], Field(min_length=0, max_length=16)]
    activation: Literal[tuple(ACTIVATIONS)] = Field(  # type: ignore[valid-type]
        description=f"one of {', '.join(ACTIVATIONS)}"
    )

    def parameters(self, inputs: int, actions: int) -> int:
        """How many weights the network has (checked before anything is built)."""

        def mlp(sizes: list[int]) -> int:
            return sum((a + 1) * b for a, b in zip(sizes, sizes[1:], strict=False))

        pi, vf = [inputs, *self.pi], [inputs, *self.vf]
        return mlp(pi) + mlp(vf) + (pi[-1] + 1) * actions + vf[-1] + 1 + actions


class SetNet(_Strict):
    """The slot-equivariant network of :mod:`learning.nets` (``mrta train --net set``): one
    hidden width, one activation, and the feature counts it reads (own, per slot, nearby),
    which must be those of this version's observation fields for the model's mode: the same
    weights then run at any K and any team size."""

    kind: Literal["set"] = Field(description="the network's kind: set")
    hidden: Annotated[int, Field(ge=1, le=512)]
    activation: Literal[tuple(ACTIVATIONS)] = Field(  # type: ignore[valid-type]
        description=f"one of {', '.join(ACTIVATIONS)}"
    )
    inputs: Annotated[list[Annotated[int, Field(ge=1, le=10_000)]],
                      Field(min_length=3, max_length=3)]  # fmt: skip

    def check(self, mode: str, observation_size: int, actions: int) -> int:
        """The network's weight count, once its inputs are checked against the layout of
        ``mode``'s observation of this size (:func:`learning.nets.layout_of_size`)."""
        from learning.nets import layout_of_size, parameter_count

        try:
            layout = layout_of_size(mode, observation_size, actions)
        except ValueError as exc:
            raise FieldErrors([("shape.observation_size", observation_size, str(exc))]) from None
        if list(layout.features) != self.inputs:
            raise FieldErrors(
                [("net.inputs", self.inputs, f"this version's observation fields give "
                  f"{list(layout.features)} (own, per-slot, nearby features) in mode {mode}: the "
                  "model was trained on another observation layout; train it again")]
            )  # fmt: skip
        return parameter_count(layout.features, len(layout.other_actions), self.hidden)


JsonScalar = str | int | float | bool | None


class ModelMeta(_Strict):
    """``mrta.json`` of a model file (format :data:`MODEL_FORMAT`)."""

    format: Literal[2] = Field(description="2 (the format this version reads)")
    #: the training backend that wrote it (absent in SB3's files: sb3)
    backend: Literal["sb3", "torchrl"] = Field("sb3", description="sb3 or torchrl")
    shape: ModelShape
    algo: str = Field(description="the algorithm it was trained with")
    net: MlpNet
    auction: dict[str, JsonScalar]
    scenario: str | dict[str, Any]
    overrides: dict[str, Any]

    @model_validator(mode="after")
    def _algo_and_size(self) -> ModelMeta:
        from learning.modes import get_algorithm, get_mode

        mode = get_mode(self.shape.mode)
        if self.algo not in mode.algos:
            raise FieldErrors(
                [("algo", self.algo, f"mode {mode.name} trains with {', '.join(mode.algos)}")]
            )
        if get_algorithm(self.algo).backend != self.backend:
            raise FieldErrors([("backend", self.backend, f"algo {self.algo} is trained by "
                                f"backend {get_algorithm(self.algo).backend}")])  # fmt: skip
        if isinstance(self.net, SetNet):
            n = self.net.check(mode.name, self.shape.observation_size, self.shape.actions)
        else:
            n = self.net.parameters(self.shape.observation_size, self.shape.actions)
        if n > MAX_PARAMETERS:
            raise FieldErrors(
                [("net", self.net.model_dump(), f"{n:,} weights; at most {MAX_PARAMETERS:,}")]
            )
        return self


class SetModelMeta(ModelMeta):
    """``mrta.json`` of a model of the set network (``net.kind: set``)."""

    net: SetNet


# --------------------------------------------------------------------------- reading


def _not_a_model(path: Path, why: str) -> ValueError:
    return ValueError(f"path={str(path)!r} is not a model written by `mrta train` ({why})")


def read_member(z: zipfile.ZipFile, name: str, limit: int, path: str | Path) -> bytes:
    """The member ``name`` of the open zip ``z``, refused (``ValueError``) when its declared
    size is over ``limit`` bytes, before anything is inflated; the read itself stops at the
    bound too (a zip whose header lies about the size gives a CRC error, not more bytes)."""
    try:
        info = z.getinfo(name)
    except KeyError:
        raise _not_a_model(Path(path), f"no {name} in it") from None
    if info.file_size > limit:
        raise ValueError(
            f"path={str(path)!r}: its {name} is {info.file_size:,} bytes unpacked; a model "
            f"file's {name} may have at most {limit:,}"
        )
    try:
        with z.open(info) as f:
            data = f.read(limit + 1)
    except (zipfile.BadZipFile, OSError, EOFError, NotImplementedError, RuntimeError) as exc:
        raise _not_a_model(Path(path), f"its {name} cannot be read: {exc}") from None
    if len(data) > limit:
        raise ValueError(f"path={str(path)!r}: its {name} is over {limit:,} bytes")
    return data


def _open_zip(path: Path) -> zipfile.ZipFile:
    if not path.is_file():
        raise ValueError(f"path={str(path)!r}: no such model file (write one with `mrta train`)")
    try:
        z = zipfile.ZipFile(path)
    except (zipfile.BadZipFile, OSError, ValueError):
        raise _not_a_model(path, "not a zip file") from None
    if len(z.infolist()) > MAX_MEMBERS:
        z.close()
        raise _not_a_model(path, f"more than {MAX_MEMBERS} members")
    return z


def _parse_meta(raw: bytes, path: Path) -> Any:
    # the project's bounded JSON reader: depth, values and integer digits capped, no NaN
    try:
        return parse_json(raw, f"{META_NAME} of {path}", max_bytes=META_MAX_BYTES)
    except ConfigError as exc:
        why = str(exc).splitlines()[-1].strip()
        raise _not_a_model(path, f"its {META_NAME} is not JSON within bounds: {why}") from None


def _raw_meta(path: Path) -> Any:
    with _open_zip(path) as z:
        return _parse_meta(read_member(z, META_NAME, META_MAX_BYTES, path), path)


def validate_meta(raw: Any, path: str | Path) -> ModelMeta:
    """``raw`` (parsed ``mrta.json``) as a :class:`ModelMeta`, or one :class:`ConfigError`
    naming each field, its value and what is allowed (an earlier format: how to convert it)."""
    if isinstance(raw, dict) and "format" not in raw and "net" not in raw and "shape" in raw:
        raise ValueError(
            f"path={str(path)!r}: a model file of the earlier format (its {META_NAME} does not "
            "describe its network); convert it, without running anything in it, with "
            f"`python -m learning.run_files upgrade {path} NEW.zip`"
        )
    net = raw.get("net") if isinstance(raw, dict) else None
    cls = SetModelMeta if isinstance(net, dict) and net.get("kind") == "set" else ModelMeta
    return validate(cls, raw, f"model file {str(path)!r} ({META_NAME})")


def read_model_meta(path: str | Path) -> dict[str, Any]:
    """The validated metadata of a model file (:class:`ModelMeta` as a mapping); a
    ``ValueError`` (a :class:`ConfigError` for a bad field) if it is not one."""
    path = Path(path)
    return validate_meta(_raw_meta(path), path).model_dump(mode="json")


def load_state_dict_bytes(raw: bytes, what: str) -> dict[str, Any]:
    """A state dict (``{name: tensor}``) from the bytes of a ``.pth`` member, loaded with
    ``torch.load(weights_only=True)``: anything else than tensors and plain containers (a
    pickled object, code) is refused with one ``ValueError``, and nothing in it runs."""
    import pickle

    import torch

    try:
        state = torch.load(io.BytesIO(raw), map_location="cpu", weights_only=True)
    except (pickle.UnpicklingError, RuntimeError, EOFError, ValueError, TypeError,
            AttributeError, ImportError, KeyError, IndexError, OSError,
            zipfile.BadZipFile) as exc:  # fmt: skip
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ValueError(
            f"{what}: not a plain state dict of tensors (loading it would have to run code, "
            f"or it is damaged), refused: {first[:200]}"
        ) from None
    if not isinstance(state, Mapping) or not all(
        isinstance(k, str) and isinstance(v, torch.Tensor) for k, v in state.items()
    ):
        raise ValueError(f"{what}: not a state dict ({{name: tensor}}), refused")
    return dict(state)


def read_policy_state(path: str | Path) -> tuple[ModelMeta, dict[str, Any]]:
    """A model file's validated metadata and its network's weights (``policy.pth`` through
    :func:`load_state_dict_bytes`); every member read with its bound."""
    path = Path(path)
    with _open_zip(path) as z:
        meta = validate_meta(_parse_meta(read_member(z, META_NAME, META_MAX_BYTES, path), path),
                             path)  # fmt: skip
        raw = read_member(z, POLICY_NAME, POLICY_MAX_BYTES, path)
    return meta, load_state_dict_bytes(raw, f"path={str(path)!r}: its {POLICY_NAME}")


def _describe(shape: dict[str, Any]) -> str:
    return (
        f"mode={shape['mode']}, K={shape['K']} task slots, {shape['robots']} robots, "
        f"observation size {shape['observation_size']}, {shape['actions']} actions"
    )


def check_shape(
    meta: dict[str, Any], shape: dict[str, Any], path: str | Path, any_team_size: bool = False
) -> None:
    """Refuse a model whose shape differs from ``shape``, naming both."""
    keys = [k for k in ("mode", "K", "robots", "observation_size", "actions")]
    if any_team_size:
        keys.remove("robots")
    trained = meta["shape"]
    if any(trained.get(k) != shape[k] for k in keys):
        raise ValueError(
            f"model {str(path)!r} was trained for {_describe(trained)}; this scenario has "
            f"{_describe(shape)}"
        )


# --------------------------------------------------------------------------- writing


def _zip_entry(name: str) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = 0o644 << 16
    return info


def write_policy_file(tmp: str | Path, meta: Mapping[str, Any], state: Mapping[str, Any]) -> None:
    """Write a model file of the two members (``mrta.json``, ``policy.pth``) to ``tmp``, byte
    for byte the same for the same weights and metadata (fixed member dates)."""
    import torch

    validate_meta(dict(meta), tmp)  # only a file this code can read back is written
    buf = io.BytesIO()
    torch.save({k: v.detach().cpu() for k, v in state.items()}, buf)
    with zipfile.ZipFile(tmp, "w") as z:
        z.writestr(_zip_entry(META_NAME), json.dumps(dict(meta), indent=1, sort_keys=True))
        z.writestr(_zip_entry(POLICY_NAME), buf.getvalue())


# --------------------------------------------------------------------------- SB3's loader

#: members an SB3 checkpoint of this project holds, with their bounds
CHECKPOINT_MEMBERS = {
    "data": DATA_MAX_BYTES,
    POLICY_NAME: POLICY_MAX_BYTES,
    "policy.optimizer.pth": OPTIMIZER_MAX_BYTES,
    "pytorch_variables.pth": POLICY_MAX_BYTES,
    EPISODES_NAME: 16 << 20,
    "_stable_baselines3_version": 1024,
    "system_info.txt": 1 << 16,
    META_NAME: META_MAX_BYTES,
}


class Episode(_Strict):
    """One finished training episode as SB3's monitor records it: return, length, time."""

    r: float
    l: Annotated[int, Field(ge=0)]  # noqa: E741 (SB3's key)
    t: Annotated[float, Field(ge=0)]


class _Episodes(_Strict):
    episodes: Annotated[list[Episode], Field(max_length=100_000)]


def read_checkpoint(
    path: str | Path,
) -> tuple[ModelMeta, bytes, dict[str, Any], list[dict[str, Any]] | None]:
    """A checkpoint for resuming, read once into memory (so that what is checked is what SB3
    loads): its metadata, its bytes, the JSON of its SB3 ``data`` member, and its last
    finished episodes (``mrta_episodes.json``; None in a checkpoint without it). Refused when it
    is larger than :data:`CHECKPOINT_MAX_BYTES`, has a member SB3's loader would read that is
    not one of :data:`CHECKPOINT_MEMBERS`, or a member over its bound."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"resume: no checkpoint file {str(path)!r}")
    size = path.stat().st_size
    if size > CHECKPOINT_MAX_BYTES:
        raise ValueError(f"resume: {path} is {size:,} bytes; at most {CHECKPOINT_MAX_BYTES:,}")
    with path.open("rb") as f:
        raw = f.read(CHECKPOINT_MAX_BYTES + 1)
    try:
        z = zipfile.ZipFile(io.BytesIO(raw))
    except (zipfile.BadZipFile, ValueError):
        raise _not_a_model(path, "not a zip file") from None
    with z:
        names = z.namelist()
        unknown = sorted(set(names) - set(CHECKPOINT_MEMBERS))
        if unknown or len(names) != len(set(names)):
            raise ValueError(
                f"resume: {path} is not a checkpoint of `mrta train` (members "
                f"{', '.join(map(repr, unknown)) or 'repeated'}; allowed: "
                f"{', '.join(CHECKPOINT_MEMBERS)})"
            )
        # every member read once, within its bound; the checks below read these bytes
        members = {name: read_member(z, name, CHECKPOINT_MEMBERS[name], path) for name in names}
        meta = validate_meta(_parse_meta(members[META_NAME], path), path)
        if "data" not in names:
            raise _not_a_model(path, "no SB3 data in it: a policy file cannot be resumed")
        try:
            data = json.loads(members["data"])
        except (ValueError, RecursionError):
            raise _not_a_model(path, "its SB3 data is not JSON") from None
        episodes = None
        if EPISODES_NAME in names:
            listed = _parse_meta(members[EPISODES_NAME], path)
            source = f"checkpoint {str(path)!r} ({EPISODES_NAME})"
            checked = validate(_Episodes, {"episodes": listed}, source)
            episodes = [e.model_dump() for e in checked.episodes]
    if not isinstance(data, dict):
        raise _not_a_model(path, "its SB3 data is not a JSON object")
    return meta, raw, data, episodes


def sb3_custom_objects(
    data: Mapping[str, Any], replacements: Mapping[str, Any], path: str | Path
) -> dict[str, Any]:
    """SB3 ``custom_objects`` that replace every pickled (``:serialized:``) entry of a
    checkpoint's ``data`` (and every key of ``replacements``), so that SB3's ``load``
    unpickles nothing; a pickled entry without a replacement is refused (``ValueError``)."""
    pickled = sorted(k for k, v in data.items() if isinstance(v, dict) and ":serialized:" in v)
    missing = [k for k in pickled if k not in replacements]
    if missing:
        raise ValueError(
            f"resume: {path} holds pickled entries that cannot be rebuilt without running code "
            f"({', '.join(missing)}), refused; nothing in it was run"
        )
    return dict(replacements)


# --------------------------------------------------------------------------- conversion


def _net_from_state(state: Mapping[str, Any], path: Path) -> dict[str, Any]:
    """The ``net`` of an SB3 MLP actor-critic from its weights' names and shapes."""

    def layers(prefix: str) -> list[int]:
        sizes, i = [], 0
        while f"{prefix}.{i}.weight" in state:
            sizes.append(int(state[f"{prefix}.{i}.weight"].shape[0]))
            i += 2  # Linear, activation, Linear, ...
        return sizes

    pi, vf = layers("mlp_extractor.policy_net"), layers("mlp_extractor.value_net")
    if "action_net.weight" not in state or "value_net.weight" not in state:
        raise ValueError(f"upgrade: {path}: its weights are not SB3's MLP actor-critic")
    return {"kind": "mlp", "pi": pi, "vf": vf, "activation": "tanh"}


def upgrade_model_file(src: str | Path, dst: str | Path, training_state: bool = False) -> Path:
    """Convert a model file of the earlier format (an ``mrta.json`` without its network) into
    one :func:`read_policy_state` reads: the network is read off the weights' names and shapes
    (SB3's MLP actor-critic; its activation is SB3's default, tanh, which the earlier
    ``mrta train`` always used: a checkpoint whose SB3 ``data`` records other ``policy_kwargs``
    is refused). Nothing in ``src`` is unpickled. ``training_state``: copy the SB3 members too
    (a checkpoint that ``--resume`` can continue); else write the two members only."""
    from mrta_env.files import atomic_write

    src, dst = Path(src), Path(dst)
    with _open_zip(src) as z:
        old = _parse_meta(read_member(z, META_NAME, META_MAX_BYTES, src), src)
        if not isinstance(old, dict) or not all(k in old for k in ("shape", "algo", "auction")):
            raise _not_a_model(src, f"its {META_NAME} lacks shape, algo or auction")
        if "format" in old:
            raise ValueError(f"upgrade: {src} is already of format {old['format']!r}")
        state = load_state_dict_bytes(read_member(z, POLICY_NAME, POLICY_MAX_BYTES, src),
                                      f"path={str(src)!r}: its {POLICY_NAME}")  # fmt: skip
        if "data" in z.namelist():
            data = json.loads(read_member(z, "data", DATA_MAX_BYTES, src))
            kwargs = data.get("policy_kwargs") if isinstance(data, dict) else None
            if kwargs not in (None, {}):
                raise ValueError(
                    f"upgrade: {src} was trained with policy_kwargs {kwargs!r}; only SB3's "
                    "default network can be read off its weights"
                )
        members = {
            i.filename: read_member(z, i.filename, CHECKPOINT_MEMBERS[i.filename], src)
            for i in z.infolist()
            if training_state and i.filename in CHECKPOINT_MEMBERS and i.filename != META_NAME
        }
    meta = {"format": MODEL_FORMAT, "shape": old["shape"], "algo": old["algo"],
            "net": _net_from_state(state, src), "auction": old["auction"],
            "scenario": old.get("scenario"), "overrides": old.get("overrides") or {}}  # fmt: skip
    validate_meta(meta, src)

    def write(tmp: str) -> None:
        if not members:
            write_policy_file(tmp, meta, state)
            return
        with zipfile.ZipFile(tmp, "w") as out:
            for name, content in members.items():
                out.writestr(_zip_entry(name), content)
            out.writestr(_zip_entry(META_NAME), json.dumps(meta, indent=1, sort_keys=True))

    atomic_write(dst, write, durable=True)
    return dst


#: what a resumed run's config.yaml keeps of each earlier segment of the run
SEGMENT_KEYS = ("command", "num_timesteps", "resumed_from", "wall_time_s", "env_steps_per_s",
                "imitation")  # fmt: skip


def earlier_segments(config_file: Path) -> list[dict[str, Any]]:
    """The segments before this one: those the last config.yaml lists, then that run itself
    (nothing if the run never finished a segment)."""
    try:
        before = read_yaml(config_file, str(config_file))
    except (OSError, ValueError):  # a ConfigError too: a run without a readable config.yaml
        return []
    if not isinstance(before, dict):
        return []
    own = {k: before[k] for k in SEGMENT_KEYS if k in before}
    return [*(before.get("earlier_segments") or []), own]


def last_checkpoint(out: str | Path) -> Path | None:
    """The newest checkpoint in ``out/checkpoints``, if any."""
    found = sorted((Path(out) / CHECKPOINTS).glob("step_*.zip"))
    return found[-1] if found else None


def _main(argv: list[str]) -> int:
    """``python -m learning.run_files upgrade OLD NEW [--training-state]``."""
    args = [a for a in argv if a != "--training-state"]
    if len(args) != 3 or args[0] != "upgrade":
        print("usage: python -m learning.run_files upgrade OLD.zip NEW.zip [--training-state]")
        return 2
    try:
        out = upgrade_model_file(args[1], args[2], "--training-state" in argv)
    except (ConfigError, ValueError, OSError) as exc:
        print(f"error: {exc}")
        return 2
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    import sys

    raise SystemExit(_main(sys.argv[1:]))
