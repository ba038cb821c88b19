"""The search spaces of ``mrta tune``: what is sampled for each policy and how sampled values
become the policy's parameters (an interference model file for ``guerrero_oliver``); the table
is in :mod:`learning.tune`'s docstring. Adding a policy is one entry in :func:`_spaces`."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from learning.tune.errors import TuneError

__all__ = [
    "Param",
    "SearchSpace",
    "SPACES",
    "space",
    "bins_model",
    "power_model",
    "coefficient_table",
    "MODEL_FILE",
]

MODEL_FILE = "model.yaml"


@dataclass(frozen=True)
class Param:
    """One sampled parameter: a float (``log`` scale optional) or an integer in [low, high], or
    one of ``choices`` (``low``/``high`` unused)."""

    name: str
    low: float
    high: float
    log: bool = False
    integer: bool = False
    choices: tuple[bool | str, ...] | None = None

    def suggest(self, trial: Any) -> float | int | bool | str:
        if self.choices is not None:
            return trial.suggest_categorical(self.name, list(self.choices))
        if self.integer:
            return trial.suggest_int(self.name, int(self.low), int(self.high), log=self.log)
        return trial.suggest_float(self.name, self.low, self.high, log=self.log)


@dataclass(frozen=True)
class SearchSpace:
    """A policy and the parameters to search (see :mod:`learning.tune`).

    ``build(values, folder)`` turns the sampled values into the policy's parameters (it may
    write files into ``folder``, e.g. a model file); ``initial`` are the values of the
    policy's defaults, enqueued as the study's first trial.
    """

    policy: str
    name: str
    params: tuple[Param, ...]
    build: Callable[[Mapping[str, float], Path], dict[str, Any]]
    initial: Callable[[], dict[str, float]]
    default_params: Mapping[str, Any] = field(default_factory=dict)
    """The policy parameters the tuned result is compared with on held-out seeds."""
    writes_model: bool = False
    model: Callable[[Mapping[str, Any], dict], Any] | None = None
    """With ``writes_model``: ``model(values, source)``, the interference model the sampled
    values stand for (written as ``OUT/model.yaml`` with its provenance in ``source``)."""

    @property
    def key(self) -> str:
        return f"{self.policy}:{self.name}"


def _bin_distances(bins: int) -> list[float]:
    from mrta_env.papers import PAPER1_DISTANCES

    if bins == 1:
        return [float(np.mean(PAPER1_DISTANCES))]
    return [float(d) for d in np.linspace(min(PAPER1_DISTANCES), max(PAPER1_DISTANCES), bins)]


def _default_table():
    from baselines.guerrero_oliver import DEFAULT_MODEL_PATH
    from baselines.interference_model import load_model

    return load_model(DEFAULT_MODEL_PATH).polynomial


#: ranges of α, β, γ (per 1000 ticks, paper 1 Table 1's unit); they hold the fitted model of
#: this world and the paper's Table 1
ALPHA_RANGE, BETA_RANGE, GAMMA_RANGE = (0.0, 3.0), (-10.0, 10.0), (-15.0, 15.0)
#: the reference distance of the power-law space (du)
D_REF = 250.0


def _polynomial_model(distances, alpha, beta, gamma, description: str, source: dict):
    from baselines.interference_model import CoefficientTable, InterferenceModel

    return InterferenceModel(
        description=description,
        polynomial=CoefficientTable(
            distances=[float(d) for d in distances],
            alpha=[float(a) for a in alpha],
            beta=[float(b) for b in beta],
            gamma=[float(g) for g in gamma],
        ),
        source=source,
    )


def _write_model(model, folder: Path) -> dict[str, Any]:
    from baselines.interference_model import save_model

    path = Path(folder) / MODEL_FILE
    save_model(model, path)
    return {"interference": "polynomial", "model": str(path)}


def bins_model(values: Mapping[str, float], bins: int, source: dict | None = None):
    """The interference model of the ``bins`` space: α_i, β_i, γ_i at :func:`_bin_distances`."""
    ds = _bin_distances(bins)
    a = [values[f"alpha_{i}"] for i in range(bins)]
    b = [values[f"beta_{i}"] for i in range(bins)]
    g = [values[f"gamma_{i}"] for i in range(bins)]
    return _polynomial_model(
        ds, a, b, g, f"tuned I(N) at {bins} distances (paper 1, eq. 4)", source or {}
    )


def power_model(values: Mapping[str, float], source: dict | None = None):
    """The ``power`` space's model, α(d) = a_α (d/250)^b_α, β(d) = a_β (d/250)^b_β, γ
    constant, tabulated at D1..D7 (linear in between)."""
    from mrta_env.papers import PAPER1_DISTANCES

    ds = np.asarray(PAPER1_DISTANCES, float)
    a = values["a_alpha"] * (ds / D_REF) ** values["b_alpha"]
    b = values["a_beta"] * (ds / D_REF) ** values["b_beta"]
    g = np.full_like(ds, values["gamma"])
    return _polynomial_model(
        ds, a, b, g, "tuned I(N) with alpha(d), beta(d) power laws (paper 1, eq. 4)", source or {}
    )


def _guerrero_bins(bins: int) -> SearchSpace:
    params = []
    for i in range(bins):
        params += [
            Param(f"alpha_{i}", *ALPHA_RANGE),
            Param(f"beta_{i}", *BETA_RANGE),
            Param(f"gamma_{i}", *GAMMA_RANGE),
        ]

    def initial() -> dict[str, float]:
        table = _default_table()
        out = {}
        for i, d in enumerate(_bin_distances(bins)):
            a, b, g = table.at(d)
            out[f"alpha_{i}"] = float(np.clip(a, *ALPHA_RANGE))
            out[f"beta_{i}"] = float(np.clip(b, *BETA_RANGE))
            out[f"gamma_{i}"] = float(np.clip(g, *GAMMA_RANGE))
        return out

    return SearchSpace(
        policy="guerrero_oliver",
        name="bins",
        params=tuple(params),
        build=lambda v, folder: _write_model(bins_model(v, bins), folder),
        initial=initial,
        default_params={"interference": "polynomial"},
        writes_model=True,
        model=lambda v, source: bins_model(v, bins, source),
    )


def _power_fit(ds: np.ndarray, ys: np.ndarray) -> tuple[float, float]:
    """(a, b) of y = a (d / D_REF)^b through the end points (b = 0 if the signs differ)."""
    a = float(np.interp(D_REF, ds, ys))
    y0, y1 = float(ys[0]), float(ys[-1])
    b = math.log(y1 / y0) / math.log(ds[-1] / ds[0]) if y0 * y1 > 0 else 0.0
    return a, float(np.clip(b, -4.0, 1.0))


def _guerrero_power() -> SearchSpace:
    def initial() -> dict[str, float]:
        t = _default_table()
        ds = np.asarray(t.distances, float)
        aa, ba = _power_fit(ds, np.asarray(t.alpha))
        ab, bb = _power_fit(ds, np.asarray(t.beta))
        return {
            "a_alpha": float(np.clip(aa, *ALPHA_RANGE)),
            "b_alpha": ba,
            "a_beta": float(np.clip(ab, *BETA_RANGE)),
            "b_beta": bb,
            "gamma": float(np.clip(np.mean(t.gamma), *GAMMA_RANGE)),
        }

    return SearchSpace(
        policy="guerrero_oliver",
        name="power",
        params=(
            Param("a_alpha", *ALPHA_RANGE),
            Param("b_alpha", -4.0, 1.0),
            Param("a_beta", *BETA_RANGE),
            Param("b_beta", -4.0, 1.0),
            Param("gamma", *GAMMA_RANGE),
        ),
        build=lambda v, folder: _write_model(power_model(v), folder),
        initial=initial,
        default_params={"interference": "polynomial"},
        writes_model=True,
        model=power_model,
    )


def _plain_space(
    policy: str, params: tuple[Param, ...], fixed: Mapping[str, Any] | None = None
) -> SearchSpace:
    import baselines

    defaults = baselines.available()[policy]
    fixed = dict(fixed or {})

    def build(values: Mapping[str, float], folder: Path) -> dict[str, Any]:
        return {**fixed, **{k: v for k, v in values.items()}}

    def initial() -> dict[str, Any]:
        return _initial_values(params, defaults)

    return SearchSpace(policy, "main", params, build, initial, default_params=fixed)


def _initial_values(params: Sequence[Param], defaults: Mapping[str, Any]) -> dict[str, Any]:
    """The policy's default value of each parameter (clipped into its range)."""
    out: dict[str, Any] = {}
    for p in params:
        v = defaults[p.name]
        if p.choices is not None:
            out[p.name] = v
            continue
        out[p.name] = float(np.clip(v, p.low, p.high)) if v is not None else p.low
        if p.integer:
            out[p.name] = int(out[p.name])
    return out


#: the deadline slack the CFSTP solvers' spaces search (ticks)
SLACK_RANGE = (0.0, 300.0)
#: distances of the CFSTP solvers' ``model`` space (as ``guerrero_oliver``'s default ``bins``)
CFSTP_BINS = 3


def _cfstp_space(policy: str, with_model: bool) -> SearchSpace:
    """A CFSTP solver's space: the deadline slack and ``serve_late`` (``cfla`` also
    ``improved``); ``model``: the coalition value with the interference model
    (``value=model``) whose α, β, γ (paper 1, eq. 4) are searched at :data:`CFSTP_BINS`
    distances, as ``guerrero_oliver``'s ``bins`` space does."""
    import baselines

    defaults = baselines.available()[policy]
    params: list[Param] = [
        Param("slack", *SLACK_RANGE),
        Param("serve_late", 0, 0, choices=(True, False)),
    ]
    if policy == "cfla":
        params.append(Param("improved", 0, 0, choices=(False, True)))
    own = tuple(params)
    if with_model:
        guerrero = _guerrero_bins(CFSTP_BINS)
        params += list(guerrero.params)

    def build(values: Mapping[str, Any], folder: Path) -> dict[str, Any]:
        out = {p.name: values[p.name] for p in own}
        if with_model:
            out.update(value="model", **_write_model(bins_model(values, CFSTP_BINS), folder))
        return out

    def initial() -> dict[str, Any]:
        out = _initial_values(own, defaults)
        if with_model:
            out.update(_guerrero_bins(CFSTP_BINS).initial())
        return out

    return SearchSpace(
        policy,
        "model" if with_model else "eq2",
        tuple(params),
        build,
        initial,
        default_params={"value": "model"} if with_model else {},
        writes_model=with_model,
        model=(lambda v, source: bins_model(v, CFSTP_BINS, source)) if with_model else None,
    )


def _spaces() -> dict[str, Callable[..., SearchSpace]]:
    return {
        "guerrero_oliver:bins": _guerrero_bins,
        "guerrero_oliver:power": lambda bins=None: _guerrero_power(),
        "threshold_priority:main": lambda bins=None: _plain_space(
            "threshold_priority",
            (
                Param("threshold", 0.25, 32.0, log=True),
                Param("aggregation_wait", 0, 2000, integer=True),
            ),
        ),
        "response_threshold:main": lambda bins=None: _plain_space(
            "response_threshold",
            (Param("threshold", 1.0, 5000.0, log=True), Param("steepness", 0.5, 8.0)),
        ),
        "bertsekas:main": lambda bins=None: _plain_space(
            "bertsekas", (Param("eps", 1e-4, 1.0, log=True),)
        ),
        **{
            f"{solver}:{name}": (
                lambda bins=None, s=solver, m=(name == "model"): _cfstp_space(s, m)
            )
            for solver in ("edf", "cfla", "ccf", "cts")
            for name in ("eq2", "model")
        },
    }


#: the searchable spaces, ``policy:space``
SPACES: tuple[str, ...] = tuple(_spaces())


def space(
    policy: str, name: str | None = None, bins: int = 3, fixed: Mapping[str, Any] | None = None
) -> SearchSpace:
    """The :class:`SearchSpace` ``policy:name`` (``name`` None: the policy's first space);
    ``fixed`` are policy parameters held at the given values in every trial and in the
    default the result is compared with (e.g. ``{"deadline_mode": "remaining"}``)."""
    sp = _space(policy, name, bins)
    fixed = dict(fixed or {})
    if not fixed:
        return sp
    import baselines

    known = baselines.available()[sp.policy]
    searched = {p.name for p in sp.params}
    for k in fixed:
        if k not in known:
            raise TuneError(
                f"fixed parameter {k!r} is not a parameter of {sp.policy}; "
                f"allowed: {', '.join(sorted(known))}"
            )
        if k in searched or (sp.writes_model and k in ("model", "interference")):
            raise TuneError(f"fixed parameter {k!r} is what space {sp.key} searches")
    try:  # a value the policy refuses is refused here, before any episode runs
        baselines.make(sp.policy, **{**sp.default_params, **fixed})
    except (TypeError, ValueError) as exc:
        raise TuneError(f"fixed parameters {fixed}: {exc}") from None
    build = sp.build
    return replace(
        sp,
        build=lambda v, folder: {**build(v, folder), **fixed},
        default_params={**sp.default_params, **fixed},
    )


def _space(policy: str, name: str | None, bins: int) -> SearchSpace:
    table = _spaces()
    if name is None:
        name = next((k.split(":")[1] for k in table if k.split(":")[0] == policy), "")
    key = f"{policy}:{name}"
    if not any(k.startswith(f"{policy}:") for k in table):
        tunable = sorted({k.split(":")[0] for k in table})
        raise TuneError(f"policy {policy!r} has no search space; tunable: {', '.join(tunable)}")
    if key not in table:
        raise TuneError(f"no search space {key!r}; available: {', '.join(table)}")
    if not 1 <= int(bins) <= 7:
        raise TuneError(f"bins={bins}: must be 1..7")
    return table[key](int(bins)) if key == "guerrero_oliver:bins" else table[key]()


def coefficient_table(
    tuned: str | Path, distances: Sequence[float] | None = None
) -> list[dict[str, float]]:
    """α, β, γ of I(N) (paper 1, eq. 4, per 1000 ticks) at ``distances`` (default D1..D7) from
    a tuned model file (``OUT/model.yaml``), beside this world's fit (the shipped model) and
    paper 1's Table 1 (linear in between, as the auction reads them): one row per distance,
    keys ``d``, ``tuned_alpha`` ... ``paper_gamma``."""
    from baselines.guerrero_oliver import DEFAULT_MODEL_PATH
    from baselines.interference_model import PAPER_TABLE1, load_model
    from mrta_env.papers import PAPER1_DISTANCES

    models = {
        "tuned": load_model(tuned),
        "fitted": load_model(DEFAULT_MODEL_PATH),
        "paper": PAPER_TABLE1,
    }
    rows = []
    for d in distances if distances is not None else PAPER1_DISTANCES:
        row = {"d": float(d)}
        for label, m in models.items():
            a, b, g = m.polynomial.at(float(d))
            row.update({f"{label}_alpha": a, f"{label}_beta": b, f"{label}_gamma": g})
        rows.append(row)
    return rows
