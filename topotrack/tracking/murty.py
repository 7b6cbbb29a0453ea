"""k best assignments by Murty's algorithm on scipy's ``linear_sum_assignment``."""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np
from scipy.optimize import linear_sum_assignment

from topotrack._validation import ParameterError, check_array, check_integer

__all__ = ["ENUMERATE_LIMIT", "k_best_assignments"]

ENUMERATE_LIMIT = 64
"""Problems with at most this many candidate maps are enumerated instead of solved."""


def _solve(C):
    """Optimal (cost, cols) of C or None if infeasible; cols[i] is row i's column."""
    try:
        rows, cols = linear_sum_assignment(C)
    except ValueError:
        return None
    cost = float(C[rows, cols].sum())
    if not np.isfinite(cost):
        return None
    out = np.empty(C.shape[0], dtype=int)
    out[rows] = cols
    return cost, out


def k_best_assignments(cost, k):
    r"""The ``k`` lowest-cost assignments of every row of ``cost`` to a distinct column.

    Solves, for the :math:`k` best :math:`\sigma`, the problem
    :math:`\min_\sigma \sum_i C_{i\sigma(i)}` over injective maps
    :math:`\sigma` from rows to columns of :math:`C` (``cost``, shape (n, m),
    :math:`n \le m`; ``inf`` marks a forbidden pair). Murty (1968): the best
    solution is found by ``scipy.optimize.linear_sum_assignment``; the solution
    space left is partitioned, for each row in turn, into the subproblem that
    keeps the earlier rows' columns and forbids this row's, and the best of all
    open subproblems is the next solution. Small problems (at most
    :data:`ENUMERATE_LIMIT` candidate maps, the product of the rows' numbers
    of finite entries, as in most gating clusters of a tracker) are
    enumerated directly instead, which is several times faster than even one
    call of the solver. Ties are broken deterministically: by discovery order
    in Murty's algorithm, by the column tuple when enumerated.

    Parameters
    ----------
    cost : (n, m) array
        Real numbers; ``inf`` forbids a pair (no NaN, no ``-inf``).
    k : int
        At least 1.

    Returns
    -------
    list of (float, (n,) int array)
        Costs in non-decreasing order with each row's column; fewer than ``k``
        when fewer feasible assignments exist.

    Examples
    --------
    >>> C = np.array([[1.0, 2.0], [2.0, 4.0]])
    >>> [(c, a.tolist()) for c, a in k_best_assignments(C, 3)]
    [(4.0, [1, 0]), (5.0, [0, 1])]
    """
    C = np.array(check_array(cost, "cost", allow_nan=True, allow_inf=True))  # a copy
    if C.ndim != 2 or C.shape[0] > C.shape[1]:
        raise ParameterError(f"cost must be a 2-D array with rows <= columns, got shape "
                             f"{C.shape}")  # fmt: skip
    if np.any(np.isnan(C)) or np.any(C == -np.inf):
        raise ParameterError("cost must not contain NaN or -inf")
    k = check_integer(k, "k", minimum=1)
    n = C.shape[0]
    if n == 0:
        return [(0.0, np.empty(0, dtype=int))]
    listed = _enumerate(C, k)
    return _murty(C, k) if listed is None else listed


def _enumerate(C, k):
    """The k best by listing every injective map of finite entries; None if too many."""
    rows = C.tolist()
    feasible = [[j for j, v in enumerate(row) if v != np.inf] for row in rows]
    if math.prod(len(f) for f in feasible) > ENUMERATE_LIMIT:
        return None
    found = []
    for cols in itertools.product(*feasible):
        if len(set(cols)) == len(cols):
            found.append((sum(rows[i][c] for i, c in enumerate(cols)), cols))
    found.sort()
    return [(float(c), np.array(cols, dtype=int)) for c, cols in found[:k]]


def _murty(C, k):
    n = C.shape[0]
    first = _solve(C)
    if first is None:
        return []
    counter = 0
    # heap entries: (cost, order, assignment, matrix, first free row)
    heap = [(first[0], counter, first[1], C, 0)]
    out = []
    while heap and len(out) < int(k):
        c, _, sol, M, start = heapq.heappop(heap)
        out.append((c, sol))
        M = M.copy()
        for i in range(start, n):
            sub = M.copy()
            sub[i, sol[i]] = np.inf
            res = _solve(sub)
            if res is not None:
                counter += 1
                heapq.heappush(heap, (res[0], counter, res[1], sub, i))
            # force row i to its current column for the following subproblems
            j = sol[i]
            keep = M[i, j]
            M[i, :] = np.inf
            M[:, j] = np.inf
            M[i, j] = keep
    return out
