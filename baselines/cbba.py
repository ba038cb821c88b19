"""``cbaa``: the consensus-based auction (Choi, Brunet & How, "Consensus-based decentralized
auctions for robust task allocation", IEEE T-RO 2009) for paper 3's one-on-one tasks.

The paper's bundle algorithm (CBBA) lets an agent hold a bundle of tasks; a ``visit`` task of
the ``dynamic_assignment`` preset takes one robot and each robot visits one task, so the bundle
has length 1 and CBBA is its single-assignment case, the **CBAA** (the paper's §III). Each agent
``i`` keeps ``x_i`` (the task it holds, or none), ``y_i`` (its copy of the winning bid of every
task) and ``z_i`` (its copy of each task's winner). Each iteration (a *consensus round*) has
two phases (the paper's Algorithms 1 and 2):

1. **Auction**: an agent that holds no task bids for the task of highest score among those it
   could win, ``h_ij = [c_ij > y_ij]`` (and a tie won by the lower agent index), setting
   ``y_ij = c_ij``, ``z_ij = i``.
2. **Consensus**: every agent takes, task by task, the highest bid among its own copy and its
   neighbours' in the comm graph (max-consensus, ties to the lower winner index), and drops its
   task if the winner is now someone else.

Messages go only along comm links (``world.comm_range``), one hop per round. On a connected
graph the CBAA reaches a conflict-free assignment (no two agents hold one task) within
``min(N_u, N_t) · D`` rounds, ``D`` the graph's diameter (the paper's convergence theorem;
``N_t · D`` is the weaker form), and it is the sequential greedy assignment, so with
non-negative scores its total is at least half the optimum. On a disconnected graph the
consensus runs inside each connected component: each component's assignment is conflict-free
and greedy *among its own agents*, but agents of different components may hold the same task
(nothing reaches across), and no bound relates the union to the optimum.

In this env (:class:`baselines.dynamic.DynamicAllocation`, paper 3's dynamic loop) every env
step each comm component re-allocates its own robots on its merged information, as for
``bertsekas``; here by a fresh CBAA over the component's comm graph. Scores turn distances into
non-negative rewards, ``c_ij = L - d_ij`` with ``L`` the largest robot-task distance in the
component: a full assignment's score total is ``m L - Σ d``, so the greedy maximum of scores is
a greedy minimum of total distance (Bertsekas' objective). Tasks validly claimed by robots
outside the component (docs/dynamic_allocation.md, "Stale claims") keep ``L - d_ij`` while
free tasks get ``L + 1`` more, so every reserved task scores below every free one and is used
only when the free ones run out.

Rounds: :attr:`CBAA.rounds` counts the consensus rounds of the episode and
:attr:`CBAA.last_rounds` those of the last env step (the env's ``iterations`` metric counts
env steps, not rounds). A round that changes nothing ends a run and is not counted.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.sparse.csgraph import connected_components, shortest_path

from baselines.base import register
from baselines.dynamic import DynamicAllocation

__all__ = ["CBAAResult", "cbaa", "round_bound", "CBAA"]

_NONE = np.iinfo(np.int64).max  # "no winner" sorts after every agent index


@dataclass(frozen=True)
class CBAAResult:
    """The outcome of :func:`cbaa`."""

    task: np.ndarray
    """``(n,)`` the task each agent holds (-1: none)."""
    rounds: int
    """Consensus rounds until nothing changed (the round that showed it not counted)."""
    bids: np.ndarray
    """``(n, K)`` each agent's copy of the winning bids ``y`` (``-inf``: no bid seen)."""
    winners: np.ndarray
    """``(n, K)`` each agent's copy of the winners ``z`` (-1: none)."""
    converged: bool
    """Whether a round changed nothing before ``max_rounds``."""


class _MaxConsensus:
    """One synchronous max-consensus exchange over a comm graph (Choi et al. 2009,
    Algorithm 2): each agent takes, per task, the highest bid of its closed neighbourhood and
    the lowest winner index holding it. Agents that hear everyone take the column maxima; the
    others reduce over their neighbours (memory O(links · K))."""

    def __init__(self, adj: np.ndarray, complete: bool = False) -> None:
        if complete:  # everyone hears everyone (``_complete``)
            self.full = np.arange(adj.shape[0])
            self.partial = self.nbr = self.starts = self.counts = np.zeros(0, dtype=np.intp)
            return
        closed = adj | np.eye(adj.shape[0], dtype=bool)
        everyone = closed.all(axis=1)
        self.full = np.flatnonzero(everyone)
        self.partial = np.flatnonzero(~everyone)
        agent, self.nbr = np.nonzero(closed[self.partial])
        self.starts = np.searchsorted(agent, np.arange(self.partial.size))
        self.counts = np.diff(np.append(self.starts, self.nbr.size))

    def __call__(self, y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        new_y, new_z = y.copy(), z.copy()
        if self.full.size:
            top = y.max(axis=0)
            new_y[self.full] = top
            new_z[self.full] = np.where(y == top, z, _NONE).min(axis=0)
        if self.partial.size:
            gathered = y[self.nbr]  # (sum of closed degrees, K)
            top = np.maximum.reduceat(gathered, self.starts, axis=0)
            holds = gathered == np.repeat(top, self.counts, axis=0)
            winners = np.where(holds, z[self.nbr], _NONE)
            new_y[self.partial] = top
            new_z[self.partial] = np.minimum.reduceat(winners, self.starts, axis=0)
        return new_y, new_z


def round_bound(adjacency: ArrayLike, n_tasks: int) -> int:
    """The CBAA's convergence bound, ``min(N_u, N_t) · D`` rounds (Choi et al. 2009), with
    ``D`` the largest diameter of the graph's connected components."""
    adj = np.asarray(adjacency, dtype=bool)
    n = adj.shape[0]
    if n == 0 or n_tasks == 0:
        return 0
    return min(n, n_tasks) * max(_diameter(adj & ~np.eye(n, dtype=bool)), 1)


def _complete(adj: np.ndarray) -> bool:
    """Whether every pair of distinct agents is linked (the diagonal ignored), by counting:
    no ``(n, n)`` temporary."""
    n = adj.shape[0]
    return np.count_nonzero(adj) - np.count_nonzero(adj.diagonal()) == n * (n - 1)


def _diameter(adj: np.ndarray) -> int:
    """The largest hop diameter of the components of the graph ``adj`` (no self-loops). A
    component whose agents all hear each other has diameter 1 (checked from the degrees, in
    O(n^2)); the others by breadth-first search from every agent."""
    degree = adj.sum(axis=1)
    if (degree == adj.shape[0] - 1).all():
        return int(adj.shape[0] > 1)  # one complete graph
    count, labels = connected_components(adj, directed=False)
    sizes = np.bincount(labels, minlength=count)
    diameter = 0
    for c in range(count):
        if sizes[c] <= 1:
            continue
        members = np.flatnonzero(labels == c)
        if (degree[members] == sizes[c] - 1).all():
            diameter = max(diameter, 1)  # complete: everyone is one hop from everyone
            continue
        hops = shortest_path(adj[np.ix_(members, members)], directed=False, unweighted=True)
        diameter = max(diameter, int(hops.max()))
    return diameter


def cbaa(scores: ArrayLike, adjacency: ArrayLike, max_rounds: int | None = None) -> CBAAResult:
    """Run the CBAA (Choi, Brunet & How 2009, Algorithms 1-2) to convergence.

    Parameters
    ----------
    scores : array_like, shape (n, K)
        ``c_ij``, agent i's score for task j (finite; ``-inf`` = agent i may not take task j).
    adjacency : array_like of bool, shape (n, n)
        Symmetric comm graph (the diagonal is ignored). Need not be connected: consensus then
        stays inside each component (module docstring).
    max_rounds : int, optional
        The most rounds to run (default ``2 · (round_bound + 1)``, room for the round that
        shows convergence); ``converged`` says whether a round changed nothing.
    """
    c = np.asarray(scores, dtype=float)
    if c.ndim != 2:
        raise ValueError(f"scores must be 2-D (agents x tasks), got shape {c.shape}")
    if np.isnan(c).any() or np.isposinf(c).any():
        raise ValueError("scores must be finite numbers (or -inf for a forbidden pair)")
    n, K = c.shape
    adj = np.asarray(adjacency).astype(bool)
    if adj.shape != (n, n):
        raise ValueError(f"adjacency must have shape {(n, n)}, got {adj.shape}")
    complete = _complete(adj)  # a complete graph is symmetric
    if not complete and not np.array_equal(adj, adj.T):
        raise ValueError("adjacency must be symmetric (undirected communication graph)")
    consensus = _MaxConsensus(adj, complete)
    if max_rounds is None:
        # round_bound: a complete graph has diameter 1 (0 for one agent, counted as 1)
        bound: int = min(n, K) if complete and n and K else round_bound(adj, K)
        max_rounds = 2 * (bound + 1)
    ids = np.arange(n, dtype=np.int64)
    task = np.full(n, -1, dtype=np.int64)
    y = np.full((n, K), -np.inf)
    z = np.full((n, K), _NONE, dtype=np.int64)
    if n == 0 or K == 0:
        return CBAAResult(task, 0, y, np.where(z == _NONE, -1, z), True)
    rounds = 0
    converged = False
    for _ in range(max_rounds):
        before = (task.copy(), y.copy(), z.copy())
        # Phase 1, auction (Algorithm 1): an agent without a task bids for its best winnable one
        idle = np.flatnonzero(task < 0)
        if idle.size:
            ci = c[idle]
            # h_ij: outbids the known winner (ties go to the lower agent index)
            can = (ci > y[idle]) | ((ci == y[idle]) & (idle[:, None] < z[idle]))
            can &= np.isfinite(ci)
            masked = np.where(can, ci, -np.inf)
            best = np.argmax(masked, axis=1)  # J_i = argmax_j h_ij c_ij (ties: lower j)
            bids = can.any(axis=1)
            who, j = idle[bids], best[bids]
            task[who] = j
            y[who, j] = c[who, j]
            z[who, j] = who
        # Phase 2, consensus (Algorithm 2): y_ij <- max_{k in N_i ∪ {i}} y_kj, z with it
        y, z = consensus(y, z)
        held = task >= 0
        lost = held & (z[ids, np.maximum(task, 0)] != ids)
        task[lost] = -1  # outbid: release the task
        if (
            np.array_equal(task, before[0])
            and np.array_equal(y, before[1])
            and np.array_equal(z, before[2])
        ):
            converged = True
            break
        rounds += 1
    return CBAAResult(task, rounds, y, np.where(z == _NONE, -1, z), converged)


@register("cbaa")
class CBAA(DynamicAllocation):
    """The consensus-based auction (CBBA with bundles of one) over each comm component's graph,
    re-run every env step (module docstring). No parameters."""

    def allocate(self, robots, free, reserved, cost, adjacency):
        m = robots.size
        out = np.full(m, -1, dtype=np.int64)
        cols = np.concatenate([free, reserved]).astype(np.int64)
        if not cols.size or not m:
            return out
        d = cost[:, cols]
        top = float(d.max())
        scores = top - d  # c_ij = L - d_ij >= 0
        scores[:, : free.size] += top + 1.0  # any free task beats any reserved one
        result = cbaa(scores, adjacency)
        if not result.converged:
            raise RuntimeError(f"CBAA did not converge in {result.rounds} rounds")
        self.rounds += result.rounds
        self.last_rounds += result.rounds
        got = result.task >= 0
        out[got] = cols[result.task[got]]
        return out
