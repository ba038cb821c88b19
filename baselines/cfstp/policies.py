"""The CFSTP solvers as policies (:mod:`baselines.cfstp`): :class:`CFSTPPolicy` reads each
decision's snapshot into a :class:`~baselines.cfstp.problem.CFProblem` and turns an allocation
into actions; ``edf``, ``cfla``, ``ccf`` and ``cts`` are registered here."""

from __future__ import annotations

from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field

from baselines.base import Flag, Integer, Number, Policy, Text, register
from baselines.cfstp.ccf_cts import cluster_allocate
from baselines.cfstp.cfla import cfla_allocate
from baselines.cfstp.edf import edf_allocate
from baselines.cfstp.problem import (
    CFProblem,
    SnapshotValue,
    build_problem,
    late_tasks,
    with_allocation,
)
from baselines.guerrero_oliver import GuerreroOliver, OptionalCoefficient
from mrta_env.actions import KEEP, release, serve
from mrta_env.snapshot import Snapshot

# ---------------------------------------------------------------------- policies

_VALUES = ("eq2", "model")
_MODEL_KINDS = ("polynomial", "exponential")


class CFSTPPolicy(Policy):
    """A CFSTP solver run online: each decision is a time step of the solver (package
    docstring). Subclasses give :meth:`allocate`.

    Parameters
    ----------
    value : {"eq2", "model"}
        The coalition value: paper 1 eq. 2 summed, or paper 1's group capacity with the
        fitted interference model (as ``guerrero_oliver``).
    interference : {"polynomial", "exponential"}, optional
        With ``value="model"``: eq. 3-4 (default) or eq. 7.
    model : str
        With ``value="model"``: ``default``, ``paper`` or a model file path.
    alpha, beta, gamma : float, optional
        With ``value="model"``: explicit coefficients (per 1000 ticks) instead of ``model``.
    slack : float
        Ticks subtracted from every deadline (>= 0).
    serve_late : bool
        Agents the rule leaves free serve the objects that cannot be finished on time any more.
    """

    preset = "deadline"

    def __init__(
        self,
        value: Literal["eq2", "model"] = "eq2",
        interference: Literal["polynomial", "exponential"] | None = None,
        model: Annotated[
            Text, Field(description="'default', 'paper' or the path of a model file")
        ] = "default",
        alpha: OptionalCoefficient = None,
        beta: OptionalCoefficient = None,
        gamma: OptionalCoefficient = None,
        slack: Annotated[Number, Field(ge=0, le=1e6, description="ticks, 0 .. 1e6")] = 0.0,
        serve_late: Flag = True,
    ):
        if value not in _VALUES:
            raise ValueError(f"value={value!r}; allowed: {', '.join(_VALUES)}")
        model_params = {"interference": interference, "alpha": alpha, "beta": beta,
                        "gamma": gamma}  # fmt: skip
        if value == "eq2":
            given = [f"{k}={v!r}" for k, v in model_params.items() if v is not None]
            given += [f"model={model!r}"] if model != "default" else []
            if given:
                raise ValueError(
                    f"{', '.join(given)} has no effect with value='eq2' (no interference "
                    "model); drop it or use value=model"
                )
            self.capacity = GuerreroOliver(interference="none")
        else:
            kind = "polynomial" if interference is None else interference
            if kind not in _MODEL_KINDS:
                raise ValueError(
                    f"interference={interference!r}; allowed with value=model: "
                    f"{', '.join(_MODEL_KINDS)}"
                )
            self.capacity = GuerreroOliver(
                interference=kind, model=model, alpha=alpha, beta=beta, gamma=gamma
            )
        if not isinstance(slack, int | float) or isinstance(slack, bool) or slack < 0:
            raise ValueError(f"slack={slack!r}: must be a number of ticks >= 0")
        if not isinstance(serve_late, bool):
            raise ValueError(f"serve_late={serve_late!r}: must be true or false")
        self.value = value
        self.interference = interference
        self.slack = float(slack)
        self.serve_late = serve_late
        self.allocation: dict[int, tuple[int, int]] = {}  # agent -> (slot, task uid)

    def allocate(self, problem: CFProblem) -> dict[int, int]:
        """The solver's time step: ``{agent: slot}`` for the free agents it allocates."""
        raise NotImplementedError

    def reset(self, env: Any) -> None:
        self.allocation = {}

    def act(self, env: Any) -> dict[str, int]:
        snap = env.unwrapped.snapshot()
        # an agent is free again once its task has no weight left at the object
        for a, (slot, uid) in list(self.allocation.items()):
            t = snap.tasks[slot]
            if t.uid != uid or not t.open:
                del self.allocation[a]
        value = SnapshotValue(snap, self.capacity)
        current = {a: s for a, (s, _) in self.allocation.items()}
        problem = build_problem(snap, current, value, self.slack)
        got = self.allocate(problem)
        if self.serve_late:
            got.update(self._late(with_allocation(problem, got)))
        for a, slot in got.items():
            self.allocation[a] = (slot, snap.tasks[slot].uid)
        return self._actions(env, snap)

    def _late(self, p: CFProblem) -> dict[int, int]:
        """The free agents' late objects: each goes to the one it reaches first."""
        late = sorted(t.slot for t in late_tasks(p))
        free = np.asarray(p.free, dtype=np.int64)
        if not late or not free.size:
            return {}
        arr = p.arrival[np.ix_(free, np.asarray(late, dtype=np.intp))]
        first = arr.argmin(axis=1)  # the earliest reached, ties to the lowest slot
        reach = np.isfinite(arr[np.arange(free.size), first])
        return {int(a): late[j] for a, j in zip(free[reach], first[reach].tolist(), strict=True)}

    def _actions(self, env: Any, snap: Snapshot) -> dict[str, int]:
        K = len(snap.tasks)
        actions = {}
        for agent in env.agents:
            i = env.unwrapped.agent_index[agent]
            current = snap.robots[i].assignment
            if i in self.allocation:
                slot = self.allocation[i][0]
                actions[agent] = KEEP if current == slot else serve(slot)
            else:
                actions[agent] = KEEP if current is None else release(K)
        return actions


def _check_candidates(max_candidates: int) -> int:
    if isinstance(max_candidates, bool) or not isinstance(max_candidates, int):
        raise ValueError(f"max_candidates={max_candidates!r}: must be an integer >= 1")
    if not 1 <= max_candidates <= 20:
        raise ValueError(f"max_candidates={max_candidates}: must be in 1..20 (2^m coalitions)")
    return max_candidates


@register("edf")
class EDF(CFSTPPolicy):
    """Earliest deadline first with CFLA's ECF coalitions (:func:`edf_allocate`).

    ``max_candidates`` (int, 1..20): the ECF search keeps the earliest-arriving candidates
    only; the other parameters are :class:`CFSTPPolicy`'s."""

    def __init__(
        self,
        value: Literal["eq2", "model"] = "eq2",
        interference: Literal["polynomial", "exponential"] | None = None,
        model: Annotated[
            Text, Field(description="'default', 'paper' or the path of a model file")
        ] = "default",
        alpha: OptionalCoefficient = None,
        beta: OptionalCoefficient = None,
        gamma: OptionalCoefficient = None,
        slack: Annotated[Number, Field(ge=0, le=1e6, description="ticks, 0 .. 1e6")] = 0.0,
        serve_late: Flag = True,
        max_candidates: Annotated[Integer, Field(ge=1, le=20)] = 12,
    ):
        super().__init__(value, interference, model, alpha, beta, gamma, slack, serve_late)
        self.max_candidates = _check_candidates(max_candidates)

    def allocate(self, problem: CFProblem) -> dict[int, int]:
        return edf_allocate(problem, self.max_candidates)


@register("cfla")
class CFLA(CFSTPPolicy):
    """Coalition formation with look-ahead (Ramchurn et al. 2010), or CFLA+ with
    ``improved=True`` (:func:`cfla_allocate`).

    ``improved`` (bool): CFLA+'s look-ahead; ``max_candidates`` (int, 1..20) as for ``edf``;
    the other parameters are :class:`CFSTPPolicy`'s."""

    def __init__(
        self,
        value: Literal["eq2", "model"] = "eq2",
        interference: Literal["polynomial", "exponential"] | None = None,
        model: Annotated[
            Text, Field(description="'default', 'paper' or the path of a model file")
        ] = "default",
        alpha: OptionalCoefficient = None,
        beta: OptionalCoefficient = None,
        gamma: OptionalCoefficient = None,
        slack: Annotated[Number, Field(ge=0, le=1e6, description="ticks, 0 .. 1e6")] = 0.0,
        serve_late: Flag = True,
        improved: Flag = False,
        max_candidates: Annotated[Integer, Field(ge=1, le=20)] = 12,
    ):
        super().__init__(value, interference, model, alpha, beta, gamma, slack, serve_late)
        if not isinstance(improved, bool):
            raise ValueError(f"improved={improved!r}: must be true or false")
        self.improved = improved
        self.max_candidates = _check_candidates(max_candidates)

    def allocate(self, problem: CFProblem) -> dict[int, int]:
        return cfla_allocate(problem, self.improved, self.max_candidates)


@register("ccf")
class CCF(CFSTPPolicy):
    """Cluster-based coalition formation (Capezzuto et al., EUMAS 2020): free agents pick the
    closest reachable task, unallocated first (:func:`cluster_allocate`, ``order="arrival"``).
    Parameters: :class:`CFSTPPolicy`'s."""

    def allocate(self, problem: CFProblem) -> dict[int, int]:
        return cluster_allocate(problem, order="arrival")


@register("cts")
class CTS(CFSTPPolicy):
    """Cluster-based task scheduling (Capezzuto et al.): free agents pick the reachable task of
    earliest deadline, then earliest arrival, unallocated first (:func:`cluster_allocate`,
    ``order="deadline"``). Parameters: :class:`CFSTPPolicy`'s."""

    def allocate(self, problem: CFProblem) -> dict[int, int]:
        return cluster_allocate(problem, order="deadline")
