"""Black-box tuning of the scripted baselines' parameters (Optuna); ``mrta tune`` runs it.

Paper 1 (Guerrero & Oliver) says that "future learning algorithms only will need to tune α and
β". This package searches them — and the main parameters of the other scripted baselines, so
that learned policies are compared with *tuned* baselines, not defaults.

A :class:`SearchSpace` describes one policy and its parameter space: the :class:`Param` ranges
Optuna samples, the parameters held fixed, and how sampled values become the policy's
parameters (for ``guerrero_oliver`` they become an interference model file,
:class:`baselines.interference_model.InterferenceModel`, which the auction reads with
``model=FILE``). :data:`SPACES` lists them:

| policy               | space   | sampled                                                      |
|----------------------|---------|--------------------------------------------------------------|
| ``guerrero_oliver``  | ``bins`` (default) | α, β, γ of I(N) (paper 1, eq. 4) at ``bins`` distances over D1..D7, linear in between |
| ``guerrero_oliver``  | ``power`` | α(d) = a_α (d/250)^b_α, β(d) = a_β (d/250)^b_β, γ constant  |
| ``threshold_priority`` | ``main`` | TH (paper 2, eq. 1), aggregation wait                     |
| ``response_threshold`` | ``main`` | θ and the steepness n of T_θ(s) = sⁿ / (sⁿ + θⁿ)          |
| ``bertsekas``        | ``main`` | ε of the forward auction (log scale)                         |
| ``edf``, ``cfla``, ``ccf``, ``cts`` | ``eq2`` (default) | the deadline slack (0-300 ticks), ``serve_late`` (``cfla``: also ``improved``); the coalition value of eq. 2 |
| ``edf``, ``cfla``, ``ccf``, ``cts`` | ``model`` | the same, with ``value=model``: α, β, γ of I(N) (paper 1, eq. 4) at 3 distances, as ``guerrero_oliver``'s ``bins`` |

Every space starts the study with its default parameters (``guerrero_oliver``: the model fitted
on this world, :data:`baselines.guerrero_oliver.DEFAULT_MODEL_PATH`), so the best trial is never
worse than the default on the training seeds.

**Objective** (:class:`Objective`): the mean over the *training* seeds of ``metric + 1e-4 ×
tiebreak``; on a scenario with deadlines ``deadline_met_rate`` with ``tasks_finished`` as
tie-break (maximised), without deadlines ``weight_delivered`` (maximised), on ``visit`` tasks
``distance_total`` (minimised). ``on_time`` (the number of tasks finished by their deadline)
is also accepted: ``deadline_met_rate`` counts finished tasks only, so parameters that leave
some objects unserved can raise it while meeting fewer deadlines. After each seed the running mean is reported to Optuna, so a
pruner (median by default) stops hopeless trials early.

**Storage** (:mod:`learning.studies`, shared with :mod:`learning.calibrate`): any Optuna
storage URL (``sqlite:///FILE``, a ``postgresql://`` or ``mysql://`` URL), checked before
anything runs; a plain path means an SQLite file. A study is created or loaded, so a run
killed at any moment resumes with its finished trials kept, and several processes
(``workers``, on the project's pool) or machines sharing a database URL work on one study.
``trials`` is the number of finished (complete or pruned) trials the study should hold,
exactly, however many processes work on it; a resumed run only adds the missing ones. A trial
whose process died is failed (at once on resume when the process was on this machine, else
by the trial heartbeats) and run again once. The study records its settings (space, scenario,
overrides, seeds, objective); loading it with other settings is refused.

The package, one module per concern: :mod:`~learning.tune.spaces` (search spaces and the
model files they build), :mod:`~learning.tune.objective` (the objective and the seeds'
checks), :mod:`~learning.tune.study` (settings, sampler, pruner, workers) and
:mod:`~learning.tune.run` (:func:`tune`, the held-out evaluation, the files written).

**Held-out seeds**: the best parameters, and the defaults for comparison, are evaluated on
held-out seeds that must be disjoint from the training seeds (:func:`check_seeds`).

Files written (atomically, :mod:`mrta_env.files`) into ``out``: ``tuned.yaml`` (the best
parameters as a policy spec, the study, train and held-out figures, the command, the versions)
and, for ``guerrero_oliver``, ``model.yaml`` (the tuned interference model:
``guerrero_oliver:interference=polynomial,model=OUT/model.yaml``).
"""

from __future__ import annotations

from learning.studies import HEARTBEAT
from learning.tune.errors import TuneError
from learning.tune.objective import (
    DERIVED,
    TIEBREAK_WEIGHT,
    Objective,
    check_seeds,
    default_objective,
)
from learning.tune.run import RESULT_FILE, RESULT_FORMAT, check_sampler_seed, tune
from learning.tune.spaces import (
    ALPHA_RANGE,
    BETA_RANGE,
    D_REF,
    GAMMA_RANGE,
    MODEL_FILE,
    SPACES,
    Param,
    SearchSpace,
    bins_model,
    coefficient_table,
    power_model,
    space,
)
from learning.tune.spaces import _bin_distances as _bin_distances
from learning.tune.study import storage_url

__all__ = [
    "Param",
    "SearchSpace",
    "Objective",
    "SPACES",
    "space",
    "check_seeds",
    "storage_url",
    "default_objective",
    "tune",
    "TuneError",
    "coefficient_table",
    "RESULT_FILE",
    "MODEL_FILE",
    "RESULT_FORMAT",
    "DERIVED",
    "TIEBREAK_WEIGHT",
    "HEARTBEAT",
    "bins_model",
    "power_model",
    "check_sampler_seed",
    "ALPHA_RANGE",
    "BETA_RANGE",
    "GAMMA_RANGE",
    "D_REF",
]
