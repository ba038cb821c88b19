"""Auction algorithms for the linear assignment problem (paper 3's ``bertsekas`` baseline).

Paper 3 (Lujak & Mitezović, *On efficiency in dynamic multi-robot task allocation*, AIRO 2020)
compares lexicographic ordering, FCFS and "the Bertsekas auction algorithm" [4, 5] for one-on-one
robot-task allocation, centralised and over a limited-range communication graph. This module
provides the two auctions it relies on:

- :func:`auction` -- Bertsekas' forward auction with ε-complementary slackness and ε-scaling
  (D. P. Bertsekas, *Network Optimization: Continuous and Discrete Models*, Athena Scientific
  1998 -- paper 3's ref. [4]; D. P. Bertsekas, "The auction algorithm: a distributed relaxation
  method for the assignment problem", Annals of Operations Research 14, 1988), a drop-in
  replacement for :func:`scipy.optimize.linear_sum_assignment`.
- :func:`distributed_auction` -- the synchronous distributed auction of M. M. Zavlanos,
  L. Spesivtsev & G. J. Pappas, *A distributed auction algorithm for the assignment problem*,
  47th IEEE CDC 2008, pp. 1212-1217 (paper 3's ref. [5]): every robot keeps its own copy of the
  prices and highest bidders and merges them with its neighbours' copies by max-consensus.

Both work internally on *benefits* ``a_ij`` to be maximised (``a = cost`` if ``maximize`` else
``-cost``). Integer-valued costs are solved exactly with integer arithmetic: benefits are
multiplied by ``n + 1`` and the final ε is 1, i.e. ε = 1/(n+1) < 1/n in cost units, so the
ε-optimality bound ``n ε < 1`` forces the optimum (Bertsekas 1988, 1998).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import linear_sum_assignment
from scipy.sparse.csgraph import connected_components, shortest_path

__all__ = ["auction", "bench_auction", "distributed_auction"]

#: ε-scaling factor between successive phases (Bertsekas recommends 4-10).
SCALING_FACTOR = 5
#: Relative ε used for non-integer costs when ``eps`` is None (see :func:`auction`).
DEFAULT_REL_EPS = 1e-9
#: Relative ε of :func:`distributed_auction` for non-integer costs when ``eps`` is None.
DEFAULT_REL_EPS_DISTRIBUTED = 1e-6
_INT_LIMIT = 2**60  # keep |benefit| * (n + 1) and all prices far from int64 overflow


@dataclass
class _Problem:
    """Benefits (to maximise) of the real persons, oriented so that persons <= objects."""

    benefit: NDArray  # (m, n) with m <= n, int64 (exact mode) or float64
    eps: float  # final ε in benefit units
    transposed: bool  # True if the persons are the columns of the cost matrix


def _as_cost(cost: ArrayLike) -> NDArray:
    c = np.asarray(cost)
    if c.ndim != 2:
        raise ValueError(f"cost matrix must be 2-D, got an array of shape {c.shape}")
    if c.dtype == bool:
        c = c.astype(np.int64)
    if not (np.issubdtype(c.dtype, np.integer) or np.issubdtype(c.dtype, np.floating)):
        raise ValueError(f"cost matrix must be real numeric, got dtype {c.dtype}")
    if np.issubdtype(c.dtype, np.floating):
        if np.isnan(c).any():
            raise ValueError("cost matrix contains NaN entries")
        if np.isinf(c).any():
            raise ValueError(
                "cost matrix contains infinite entries; the auction needs finite costs "
                "(encode forbidden pairs with a large finite cost)"
            )
    return c


def _prepare(cost: ArrayLike, maximize: bool, eps: float | None, rel_eps: float) -> _Problem:
    """Validate ``cost``, orient it wide (rows <= columns) and choose the final ε.

    The (virtual) square problem has ``n = max(rows, cols)`` persons: the real ones plus
    ``n - m`` dummy persons of zero benefit for every object.
    """
    c = _as_cost(cost)
    transposed = c.shape[0] > c.shape[1]
    if transposed:
        c = c.T
    n = c.shape[1]
    if eps is not None:
        eps = float(eps)
        if not np.isfinite(eps) or eps <= 0:
            raise ValueError(f"eps must be a finite positive number, got {eps}")
    magnitude = float(np.abs(c).max()) if c.size else 0.0
    integral = np.issubdtype(c.dtype, np.integer) or bool(np.all(c == np.round(c)))
    sign = 1 if maximize else -1
    if eps is None and integral and magnitude * (n + 1) * 4 < _INT_LIMIT:
        return _Problem(sign * c.astype(np.int64) * (n + 1), 1, transposed)
    if eps is None:
        eps = rel_eps * max(magnitude, 1e-300) / max(n, 1)
    resolution = 64 * np.spacing(max(magnitude, np.finfo(np.float64).tiny))
    if eps < resolution:
        raise ValueError(
            f"eps={eps:g} is below the floating-point resolution of the costs "
            f"(needs eps >= {resolution:g} for costs of magnitude {magnitude:g})"
        )
    return _Problem(sign * c.astype(np.float64), eps, transposed)


def _bid(values: NDArray, benefit_rows: NDArray, eps: float) -> tuple[NDArray, NDArray]:
    """Best object and bid price for each row of ``values = a_i. - p``.

    Bertsekas' bidding step: person i bids for ``j* = argmax_j a_ij - p_j`` and raises
    its price by ``v_i - w_i + ε`` (best minus second-best value plus ε), i.e. offers
    ``p_j* + v_i - w_i + ε = a_ij* - w_i + ε``. ``values`` is overwritten.
    """
    r = np.arange(values.shape[0])
    best = values.argmax(axis=1)
    values[r, best] = np.iinfo(np.int64).min if values.dtype.kind == "i" else -np.inf
    second = values.max(axis=1)
    return best, benefit_rows[r, best] - second + eps


def _jacobi_phase(
    benefit: NDArray, prices: NDArray, owner: NDArray, obj: NDArray, eps: float
) -> None:
    """One ε-phase of the Jacobi forward auction; updates ``prices``, ``owner``, ``obj`` in place.

    Persons ``0..m-1`` are the rows of ``benefit``, persons ``m..n-1`` are dummies of zero
    benefit. ``owner[j]`` is the person holding object j (-1 if none), ``obj[i]`` the object of
    person i. All unassigned persons bid at once (Jacobi); each object goes to its highest
    bidder, ties to the larger person index, and its previous holder becomes unassigned
    (Bertsekas' assignment step).

    Dummies are identical, so instead of all bidding for the cheapest object (all but one
    losing, and then outbidding each other one ε at a time) the ``u`` unassigned ones bid as a
    block, water-filling the price floor in one step: with ``L`` the (u+1)-th smallest price
    among objects not held by dummies, they bid ``L + ε`` for the ``u`` cheapest such objects,
    and dummies holding objects priced below ``L`` re-bid ``L + ε`` for them. After the step no
    price is below ``L``, so every dummy pays at most ``min_j p_j + ε`` (ε-CS), and each bid
    raises its object's price by at least ε, so the usual termination argument applies.
    """
    m = benefit.shape[0]
    while True:
        unassigned = np.flatnonzero(obj < 0)
        if not unassigned.size:
            return
        persons = unassigned[unassigned < m]
        dummies = unassigned[unassigned >= m]
        rows = benefit[persons]
        best, bids = _bid(rows - prices, rows, eps)
        if dummies.size:
            u = dummies.size
            open_obj = np.flatnonzero(owner < m)  # free or held by a real person (>= u + 1)
            part = np.argpartition(prices[open_obj], u)
            level = prices[open_obj[part[u]]] + eps
            dummy_held = np.flatnonzero(owner >= m)
            raised = dummy_held[prices[dummy_held] < level - eps]
            persons = np.concatenate([persons, dummies, owner[raised]])
            best = np.concatenate([best, open_obj[part[:u]], raised])
            block = np.full(u + raised.size, level, dtype=bids.dtype)
            bids = np.concatenate([bids, block])
        # highest bid per object: sort by (object, bid, person); the last of each run wins.
        order = np.lexsort((persons, bids, best))
        js = best[order]
        last = np.ones(js.size, dtype=bool)
        last[:-1] = js[1:] != js[:-1]
        win = order[last]
        won_obj, winner = best[win], persons[win]
        displaced = owner[won_obj]
        obj[displaced[displaced >= 0]] = -1
        owner[won_obj] = winner
        obj[winner] = won_obj
        prices[won_obj] = bids[win]


def _forward_auction(prob: _Problem) -> NDArray:
    """ε-scaled Jacobi forward auction; returns the object of every (real and dummy) person."""
    a = prob.benefit
    m, n = a.shape
    obj = np.full(n, -1, dtype=np.intp)
    if m == 0:
        return obj
    if n == 1:
        obj[0] = 0
        return obj
    owner = np.full(n, -1, dtype=np.intp)
    prices = np.zeros(n, dtype=a.dtype)
    # benefits of the virtual square problem span [min(a, 0), max(a, 0)] when dummies exist
    spread = max(a.max(), 0) - min(a.min(), 0) if m < n else a.max() - a.min()
    integer = a.dtype.kind == "i"
    eps = max(prob.eps, spread // SCALING_FACTOR if integer else spread / SCALING_FACTOR)
    while True:
        held = np.flatnonzero(obj >= 0)
        if held.size:
            # Keep the pairs that still satisfy ε-CS for the new (smaller) ε -- Bertsekas'
            # standard warm start of an ε-scaling phase; the others are released.
            real, dummy = held[held < m], held[held >= m]
            values = a[real] - prices
            ok_real = values[np.arange(real.size), obj[real]] >= values.max(axis=1) - eps
            ok_dummy = prices[obj[dummy]] <= prices.min() + eps
            drop = np.concatenate([real[~ok_real], dummy[~ok_dummy]])
            owner[obj[drop]] = -1
            obj[drop] = -1
        _jacobi_phase(a, prices, owner, obj, eps)
        if eps == prob.eps:
            return obj
        eps = max(prob.eps, eps // SCALING_FACTOR if integer else eps / SCALING_FACTOR)


def _result(prob: _Problem, obj: NDArray) -> tuple[NDArray, NDArray]:
    rows = np.arange(prob.benefit.shape[0], dtype=np.intp)
    cols = obj[: rows.size].astype(np.intp)
    if not prob.transposed:
        return rows, cols
    order = np.argsort(cols)
    return cols[order], rows[order]


def auction(
    cost: ArrayLike, maximize: bool = False, eps: float | None = None
) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Solve the linear assignment problem with Bertsekas' forward auction.

    Same signature and semantics as :func:`scipy.optimize.linear_sum_assignment`: for an
    ``m x k`` cost matrix it assigns ``min(m, k)`` rows to distinct columns, minimising (or
    maximising) the total cost, and returns ``(row_ind, col_ind)`` with ``row_ind`` ascending.

    Algorithm (Bertsekas 1988; *Network Optimization*, 1998, cited by paper 3 as [4]):
    forward auction on benefits ``a = ∓cost`` with **Jacobi** bidding -- in every iteration all
    unassigned persons (rows) bid at once for their best object at price ``a_ij* - w_i + ε``
    (``w_i`` = second-best value ``max_{j≠j*} a_ij - p_j``); each object goes to its highest
    bidder (ties: larger row index) and evicts its previous holder. Each phase ends with a full
    assignment satisfying ε-complementary slackness. **ε-scaling**: ε starts at
    ``(max a - min a) / 5`` and is divided by 5 per phase; prices carry over and pairs that still
    satisfy ε-CS for the new ε are kept.

    Parameters
    ----------
    cost : array_like, shape (m, k)
        Finite real costs. NaN and ±inf entries raise ``ValueError`` (unlike scipy, infinite
        "forbidden" entries are not supported; use a large finite cost).
    maximize : bool, default False
        Maximise the total instead of minimising it.
    eps : float, optional
        Final ε, in cost units. If given, the result is within ``n * eps`` of the optimum, with
        ``n = max(m, k)`` (the ε-CS optimality bound). If None and the costs are
        integer-valued, the solve is **exact**: benefits are multiplied by ``n + 1`` and the last
        phase uses ε = 1 in integer arithmetic (ε = 1/(n+1) < 1/n in cost units). If None and
        the costs are not integer-valued, ``eps = 1e-9 * max|cost| / n`` (result within
        ``1e-9 * max|cost|`` of the optimum).

    Returns
    -------
    row_ind, col_ind : ndarray of intp
        The assigned pairs; ``cost[row_ind, col_ind].sum()`` is the (ε-)optimal total.

    Raises
    ------
    ValueError
        If ``cost`` is not 2-D, not real-valued, contains NaN or infinite entries, or ``eps`` is
        not a positive finite number above the floating-point resolution of the costs.

    Notes
    -----
    Rectangular matrices: a tall matrix is solved transposed, so there are never more persons
    than objects; the ``m x k`` problem (``m < k``) is then the ``k x k`` one with ``k - m``
    dummy persons of zero cost for every object (paper 3 §1: "add a number of dummy nodes ...
    connected by dummy arcs of zero cost"). Every dummy pair costs the same, so an optimal
    padded assignment restricts to an optimal rectangular one. Dummies are never materialised:
    being identical, the unassigned ones bid as a block for the cheapest objects (see
    ``_jacobi_phase``). Memory is ``O(m k)``.
    """
    prob = _prepare(cost, maximize, eps, DEFAULT_REL_EPS)
    return _result(prob, _forward_auction(prob))


class _Consensus:
    """Max-consensus exchange of the local copies (Zavlanos et al. 2008, consensus step).

    ``p_ij <- max_{k in N_i ∪ {i}} p_kj`` and ``b_ij <- max {b_kj : k in N_i ∪ {i}, p_kj = p_ij}``
    (price ties go to the larger bidder index). Robots that hear everyone take the column
    maxima directly; the others reduce over their closed neighbourhood (:func:`_max_consensus`).
    """

    def __init__(self, adj: NDArray) -> None:
        closed = adj | np.eye(adj.shape[0], dtype=bool)
        self.full = np.flatnonzero(closed.all(axis=1)).astype(np.intp)
        self.partial = np.flatnonzero(~closed.all(axis=1)).astype(np.intp)
        robot, nbr = np.nonzero(closed[self.partial])
        self.nbr = nbr.astype(np.intp)
        self.indptr = np.searchsorted(robot, np.arange(self.partial.size + 1)).astype(np.intp)

    def __call__(self, prices: NDArray, bidders: NDArray) -> tuple[NDArray, NDArray]:
        new_p, new_b = np.empty_like(prices), np.empty_like(bidders)
        _max_consensus(
            prices, bidders, self.full, self.partial, self.indptr, self.nbr, new_p, new_b
        )
        return new_p, new_b


@njit(cache=True)
def _max_consensus(prices, bidders, full, partial, indptr, nbr, new_p, new_b):  # pragma: no cover
    """One max-consensus exchange into ``new_p``/``new_b``: rows ``full`` take the column maxima
    over every copy, each row ``partial[r]`` over the copies ``nbr[indptr[r]:indptr[r + 1]]``;
    the bidder is the largest index among the copies that hold the maximum price."""
    n, t = prices.shape
    top = np.empty(t, dtype=prices.dtype)
    who = np.empty(t, dtype=bidders.dtype)
    if full.size:
        top[:] = prices[0]
        who[:] = bidders[0]
        for k in range(1, n):
            _fold(prices, bidders, k, top, who)
        for r in full:
            new_p[r] = top
            new_b[r] = who
    for r in range(partial.size):
        first = nbr[indptr[r]]
        top[:] = prices[first]
        who[:] = bidders[first]
        for e in range(indptr[r] + 1, indptr[r + 1]):
            _fold(prices, bidders, nbr[e], top, who)
        new_p[partial[r]] = top
        new_b[partial[r]] = who


@njit(cache=True)
def _fold(prices, bidders, k, top, who):  # pragma: no cover
    """Merge copy ``k`` into the running maxima ``top`` (price) and ``who`` (its bidder; a price
    tie goes to the larger bidder index)."""
    for j in range(top.size):
        p = prices[k, j]
        if p > top[j]:
            top[j] = p
            who[j] = bidders[k, j]
        elif p == top[j] and bidders[k, j] > who[j]:
            who[j] = bidders[k, j]


def distributed_auction(
    cost: ArrayLike,
    adjacency: ArrayLike,
    eps: float | None = None,
    maximize: bool = False,
    max_rounds: int | None = None,
) -> tuple[NDArray[np.intp], NDArray[np.intp], int]:
    """Synchronous distributed auction of Zavlanos, Spesivtsev & Pappas (CDC 2008).

    ``n`` robots (rows) and ``n`` tasks (columns). Robot i keeps its own copy ``p_i`` of the task
    prices and ``b_i`` of the highest bidders and talks only to its neighbours in ``adjacency``.
    Each synchronous round, every robot

    1. **max-consensus**: for every task j takes the largest price among its own and its
       neighbours' copies (from the previous round), and as bidder the largest bidder index
       among the copies holding that price (Zavlanos et al. 2008, consensus step);
    2. **bidding**: if it holds no task, or its local copy says someone else is now the highest
       bidder of its task (``b_i[j_i] != i``), it bids for ``j* = argmax_j a_ij - p_ij`` and sets
       ``p_ij* += v_i - w_i + ε``, ``b_ij* = i`` (best minus second-best value plus ε, as in
       Bertsekas' auction).

    Stopping rule: the run stops after the first round at the end of which (a) every robot holds
    a task and is the highest bidder of it in its own copy (``b_i[j_i] = i``) and (b) all robots'
    copies ``(p_i, b_i)`` are identical. Then no robot would bid again and consensus changes
    nothing, so the state is a fixed point; the held tasks are distinct because they are
    distinct entries of the common ``b``. This global check stands in for the quiescence
    detection a deployment would use. ``rounds`` counts the rounds executed (each = one
    consensus exchange + one bidding step).

    Parameters
    ----------
    cost : array_like, shape (n, n)
        Finite real costs (robots x tasks).
    adjacency : array_like of bool, shape (n, n)
        Symmetric communication graph; the diagonal is ignored. Must be connected (the protocol
        needs it; run it per connected component).
    eps : float, optional
        ε in cost units; the result is within ``n * eps`` of the optimum (the "linear
        approximation of the optimal one" proved by Zavlanos et al. 2008). None: ε = 1/(n+1) for integer-valued costs (exact, solved in integer arithmetic
        on benefits scaled by n+1), else ``1e-6 * max|cost| / n``. No ε-scaling (the paper has
        none), so rounds grow like ``max|cost| / ε`` in the worst case.
    maximize : bool, default False
        Maximise the total instead of minimising it.
    max_rounds : int, optional
        Safety limit; ``RuntimeError`` if reached. Default: ``(diameter + 1) * n**2 *
        (ceil(spread / ε) + 2)``, generous for the protocol.

    Returns
    -------
    row_ind, col_ind : ndarray of intp
        ``row_ind = arange(n)``; ``col_ind[i]`` is robot i's task.
    rounds : int
        Number of synchronous rounds used.

    Raises
    ------
    ValueError
        Invalid cost or eps (as in :func:`auction`), non-square cost, adjacency of the wrong
        shape or not symmetric, or a disconnected graph.
    RuntimeError
        If ``max_rounds`` rounds pass without convergence.
    """
    c = _as_cost(cost)
    n = c.shape[0]
    if c.shape[0] != c.shape[1]:
        raise ValueError(f"distributed_auction needs a square cost matrix, got shape {c.shape}")
    adj = np.asarray(adjacency).astype(bool)
    if adj.shape != (n, n):
        raise ValueError(f"adjacency must have shape {(n, n)}, got {adj.shape}")
    if not np.array_equal(adj, adj.T):
        raise ValueError("adjacency must be symmetric (undirected communication graph)")
    adj = adj & ~np.eye(n, dtype=bool)
    if n > 0 and connected_components(adj, directed=False)[0] > 1:
        raise ValueError(
            "communication graph is not connected; run the distributed auction per component"
        )
    prob = _prepare(c, maximize, eps, DEFAULT_REL_EPS_DISTRIBUTED)
    a = prob.benefit
    rows = np.arange(n, dtype=np.intp)
    if n <= 1:
        return rows, rows.copy(), 0
    if max_rounds is None:
        steps = -(-(a.max() - a.min()) // prob.eps)  # ceil(spread / ε)
        diameter = int(shortest_path(adj, directed=False, unweighted=True).max())
        max_rounds = (diameter + 1) * n * n * (int(steps) + 2)
    consensus = _Consensus(adj)
    prices = np.zeros((n, n), dtype=a.dtype)  # prices[i, j]: robot i's copy of task j's price
    bidders = np.full((n, n), -1, dtype=np.intp)  # bidders[i, j]: robot i's copy of j's bidder
    task = np.full(n, -1, dtype=np.intp)  # task[i]: task robot i holds (-1: none)
    for rounds in range(1, max_rounds + 1):
        # 1. max-consensus with neighbours (Zavlanos et al. 2008, consensus step).
        prices, bidders = consensus(prices, bidders)
        # 2. robots without a task, or outbid in their local copy, bid (Zavlanos et al. 2008,
        #    bidding step; increment v - w + ε as in Bertsekas' auction).
        held = task >= 0
        outbid = ~held | (bidders[rows, np.where(held, task, 0)] != rows)
        bidders_now = np.flatnonzero(outbid)
        if bidders_now.size:
            i = bidders_now
            best, bids = _bid(a[i] - prices[i], a[i], prob.eps)
            prices[i, best] = bids
            bidders[i, best] = i
            task[i] = best
        elif (prices == prices[0]).all() and (bidders == bidders[0]).all():
            return rows, task.copy(), rounds
    raise RuntimeError(f"distributed auction did not converge in {max_rounds} rounds")


def bench_auction(n: int = 1000, seed: int = 0, repeat: int = 3) -> dict[str, float | int | bool]:
    """Time :func:`auction` against :func:`scipy.optimize.linear_sum_assignment`.

    Uses an ``n x n`` matrix of random integer costs in ``[0, 1000)``; each solver's time is the
    best of ``repeat`` runs.

    Returns
    -------
    dict
        ``n``, ``seed``, ``auction_s``, ``scipy_s``, ``ratio`` (auction / scipy) and ``same_cost``
        (whether both reached the same total cost).
    """
    cost = np.random.default_rng(seed).integers(0, 1000, size=(n, n))

    def best_time(fn):
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            out = fn(cost)
            times.append(time.perf_counter() - t0)
        return min(times), out

    t_auc, (r_a, c_a) = best_time(auction)
    t_sp, (r_s, c_s) = best_time(linear_sum_assignment)
    return {
        "n": n,
        "seed": seed,
        "auction_s": t_auc,
        "scipy_s": t_sp,
        "ratio": t_auc / t_sp,
        "same_cost": bool(cost[r_a, c_a].sum() == cost[r_s, c_s].sum()),
    }
