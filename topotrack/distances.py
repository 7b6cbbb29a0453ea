r"""Bottleneck and Wasserstein distances between persistence diagrams.

A diagram is a multiset of points :math:`(b, d)` with :math:`b \le d`, given as a
``(k, 2)`` array; as in Bendich et al., section "Stability", every diagram also
contains each diagonal point :math:`(u, u)` with infinite multiplicity, so that
diagrams with different numbers of points can be matched bijectively: a point may
go to the diagonal, at the cost of its distance to it.

Points may be *essential*: death :math:`+\infty` (the class that never dies, as
gudhi reports it), birth :math:`-\infty`, or both.  They are matched only among
themselves, category by category, as gudhi does; diagrams whose numbers of
essential points of some category differ are infinitely far apart.

Public API
----------
``bottleneck(a, b, *, matching=False)``
    the exact bottleneck distance (ground metric :math:`L^\infty`).
``wasserstein(a, b, *, p=2, internal_p=inf, matching=False)``
    the exact :math:`p`-Wasserstein distance with ground metric :math:`L^q`,
    :math:`q` = ``internal_p``.

With ``matching=True`` both also return an optimal matching as a ``(K, 3)`` array of
rows ``[i, j, d]``: point ``a[i]`` goes to point ``b[j]`` at ground distance ``d``, and
``-1`` in place of ``i`` or ``j`` stands for the diagonal (the persim convention).
"""

import numbers

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import maximum_bipartite_matching

__all__ = ["bottleneck", "wasserstein"]


# --------------------------------------------------------------------------------------------
# Validation and splitting
# --------------------------------------------------------------------------------------------


def _as_diagram(a, name):
    """``a`` as a valid (k, 2) float64 diagram, or an error naming ``name``."""
    arr = np.asarray(a)
    if arr.dtype == object or not (
        np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)
    ):
        raise TypeError(f"{name} must hold real numbers; got dtype {arr.dtype}")
    if arr.size == 0 and arr.ndim == 1:
        arr = arr.reshape(0, 2)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{name} must have shape (k, 2) (rows birth, death); got {arr.shape}")
    arr = arr.astype(np.float64, copy=False)
    rules = (
        (np.isnan(arr).any(axis=1), "must not hold NaN"),
        (arr[:, 0] == np.inf, "must not have birth +inf"),
        (arr[:, 1] == -np.inf, "must not have death -inf"),
        (arr[:, 1] < arr[:, 0], "must have death >= birth"),
    )
    for bad, rule in rules:
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise ValueError(f"{name} {rule}; got row {i}: {arr[i].tolist()}")
    return arr


def _check_order(value, name, default_hint):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number >= 1 {default_hint}; got {value!r}")
    value = float(value)
    if not value >= 1:  # also rejects NaN
        raise ValueError(f"{name} must be >= 1 {default_hint}; got {value!r}")
    return value


def _check_flag(value, name):
    if not isinstance(value, bool | np.bool_):
        raise TypeError(f"{name} must be a bool; got {value!r}")
    return bool(value)


# The essential categories: (finite, +inf) matched by birth, (-inf, finite) by death,
# (-inf, +inf) at no cost.  Each entry: mask function, coordinate that is compared.
_ESSENTIAL = (
    (lambda x: np.isfinite(x[:, 0]) & (x[:, 1] == np.inf), 0),
    (lambda x: (x[:, 0] == -np.inf) & np.isfinite(x[:, 1]), 1),
    (lambda x: (x[:, 0] == -np.inf) & (x[:, 1] == np.inf), None),
)


def _ground(a, b, q):
    """Pairwise :math:`L^q` distances between the rows of ``a`` (n, 2) and ``b`` (m, 2)."""
    delta = np.abs(a[:, None, :] - b[None, :, :])
    if q == np.inf:
        return delta.max(axis=2)
    if q == 1:
        return delta.sum(axis=2)
    return (delta**q).sum(axis=2) ** (1 / q)


def _to_diagonal(a, q):
    r""":math:`L^q` distance of each row to the diagonal: :math:`(d - b)\, 2^{1/q - 1}`."""
    return (a[:, 1] - a[:, 0]) * 2.0 ** (1 / q - 1)


def _essential_parts(a, b):
    """Match the essential points of ``a`` and ``b``, category by category.

    Returns ``(ok, pairs)``: ``ok`` is False if some category has different counts in
    the two diagrams; ``pairs`` is a list of ``(i, j, d)`` (indices into ``a``, ``b``;
    ``-1`` and ``d = inf`` for the points of a category whose counts differ).
    Within a category, the points are matched in sorted order of their finite
    coordinate (stable: ties keep their input order), which is optimal for every
    cost that is a convex function of the difference.
    """
    ok = True
    pairs = []
    for mask_of, coord in _ESSENTIAL:
        ia = np.flatnonzero(mask_of(a))
        ib = np.flatnonzero(mask_of(b))
        if ia.size != ib.size:
            ok = False
            pairs += [(int(i), -1, np.inf) for i in ia] + [(-1, int(j), np.inf) for j in ib]
            continue
        if coord is None:
            pairs += [(int(i), int(j), 0.0) for i, j in zip(ia, ib, strict=True)]
            continue
        ia = ia[np.argsort(a[ia, coord], kind="stable")]
        ib = ib[np.argsort(b[ib, coord], kind="stable")]
        cost = np.abs(a[ia, coord] - b[ib, coord])
        pairs += [(int(i), int(j), float(c)) for i, j, c in zip(ia, ib, cost, strict=True)]
    return ok, pairs


def _finite_index(x):
    return np.flatnonzero(np.isfinite(x).all(axis=1))


def _matching_array(pairs):
    """The rows ``[i, j, d]`` sorted: by ``i`` for the points of ``a``, then by ``j``."""
    if not pairs:
        return np.empty((0, 3))
    m = np.array(pairs, dtype=np.float64)
    order = np.lexsort((m[:, 1], m[:, 0], m[:, 0] < 0))
    return m[order]


# --------------------------------------------------------------------------------------------
# Finite parts
# --------------------------------------------------------------------------------------------


def _augmented_costs(fa, fb, q):
    """The (n + m) x (m + n) cost matrix of the matching problem with the diagonal.

    Rows: the n points of ``fa``, then m diagonal copies (one per point of ``fb``);
    columns: the m points of ``fb``, then n diagonal copies (one per point of ``fa``).
    A point reaches the diagonal only through its own copy (inf elsewhere); two
    diagonal copies match at cost 0.
    """
    n, m = fa.shape[0], fb.shape[0]
    cost = np.full((n + m, m + n), np.inf)
    cost[:n, :m] = _ground(fa, fb, q)
    cost[n + np.arange(m), np.arange(m)] = _to_diagonal(fb, q)
    cost[np.arange(n), m + np.arange(n)] = _to_diagonal(fa, q)
    cost[n:, m:] = 0.0
    return cost


def _pairs_from_assignment(rows, cols, cost, ia, ib):
    """Translate an assignment of the augmented problem into ``(i, j, d)`` rows."""
    n, m = ia.size, ib.size
    pairs = []
    for r, c in zip(rows, cols, strict=True):
        if r < n:
            j = int(ib[c]) if c < m else -1
            pairs.append((int(ia[r]), j, float(cost[r, c])))
        elif c < m:
            pairs.append((-1, int(ib[c]), float(cost[r, c])))
    return pairs


def _finite_wasserstein(fa, fb, p, q):
    """Return ``(sum of d**p, pairs)`` for the finite points: the Hungarian method."""
    n, m = fa.shape[0], fb.shape[0]
    if n + m == 0:
        return 0.0, []
    cost = _augmented_costs(fa, fb, q)
    # Diagonal copies: a point may take any copy at the same cost (an equivalent,
    # everywhere finite matrix, which linear_sum_assignment needs to be feasible).
    cost[:n, m:] = cost[np.arange(n), m + np.arange(n)][:, None]
    cost[n:, :m] = cost[n + np.arange(m), np.arange(m)][None, :]
    rows, cols = linear_sum_assignment(cost**p)
    pairs = _pairs_from_assignment(rows, cols, cost, np.arange(n), np.arange(m))
    return float(np.sum(cost[rows, cols] ** p)), pairs


def _covers(within):
    """Whether the bipartite graph ``within`` (heavy points x all points, bool) matches
    every row: a maximum matching (Hopcroft-Karp) has as many edges as there are rows."""
    if within.shape[0] == 0:
        return True
    if not within.any(axis=1).all():
        return False
    match = maximum_bipartite_matching(csr_matrix(within), perm_type="column")
    return bool((match >= 0).all())


def _finite_bottleneck(fa, fb, q):
    """Return ``(bottleneck distance, pairs)`` for the finite points.

    The distance is the smallest candidate :math:`t` (a ground distance between two
    points, or of a point to the diagonal) for which a matching with all costs
    :math:`\\le t` exists, found by binary search over the sorted candidates.  The test
    at :math:`t`: every point farther than :math:`t` from the diagonal (*heavy*) must be
    matched to a point of the other diagram within :math:`t`, the others may go to the
    diagonal.  By the Mendelsohn-Dulmage theorem, a matching covering the heavy points
    of both diagrams exists if and only if one covers those of ``fa`` and one covers
    those of ``fb``: two maximum bipartite matchings (Hopcroft-Karp) on the pairs within
    :math:`t`.  The final matching is a perfect matching of the standard augmented
    graph (each point with its own diagonal copy, diagonal copies among themselves) at
    the optimal :math:`t`.
    """
    n, m = fa.shape[0], fb.shape[0]
    if n + m == 0:
        return 0.0, []
    cost = _augmented_costs(fa, fb, q)
    ground = cost[:n, :m]
    da, db = _to_diagonal(fa, q), _to_diagonal(fb, q)
    # Every point must go somewhere: t is at least its cheapest option, and at most the
    # cost of sending every point to the diagonal.
    lower = max(cost[:n].min(axis=1).max(initial=0.0), cost[:, :m].min(axis=0).max(initial=0.0))
    upper = max(da.max(initial=0.0), db.max(initial=0.0))
    candidates = np.unique(cost[np.isfinite(cost)])
    candidates = candidates[(candidates >= lower) & (candidates <= upper)]

    def feasible(t):
        within = ground <= t
        return _covers(within[da > t]) and _covers(within[:, db > t].T)

    lo, hi = 0, candidates.size - 1  # feasible(candidates[hi]): all to the diagonal
    while lo < hi:
        mid = (lo + hi) // 2
        if feasible(candidates[mid]):
            hi = mid
        else:
            lo = mid + 1
    t = candidates[hi]
    match = maximum_bipartite_matching(csr_matrix(cost <= t), perm_type="column")
    pairs = _pairs_from_assignment(np.arange(n + m), match, cost, np.arange(n), np.arange(m))
    return float(t), pairs


def _split(a, b):
    ia, ib = _finite_index(a), _finite_index(b)
    return ia, ib, a[ia], b[ib]


def _reindex(pairs, ia, ib):
    return [(int(ia[i]) if i >= 0 else -1, int(ib[j]) if j >= 0 else -1, d) for i, j, d in pairs]


def _bottleneck(a, b, q, matching):
    ia, ib, fa, fb = _split(a, b)
    value, pairs = _finite_bottleneck(fa, fb, q)
    ok, ess = _essential_parts(a, b)
    value = max([value] + [d for _, _, d in ess]) if ok else np.inf
    if not matching:
        return float(value)
    return float(value), _matching_array(_reindex(pairs, ia, ib) + ess)


# --------------------------------------------------------------------------------------------
# Public functions
# --------------------------------------------------------------------------------------------


def bottleneck(a, b, *, matching=False):
    r"""Exact bottleneck distance between two persistence diagrams.

    .. math::

        W_\infty(A, B) = \min_{\phi : A \to B} \; \max_{u \in A} \|u - \phi(u)\|_\infty,

    over the bijections :math:`\phi` between the diagrams :math:`A` = ``a`` and
    :math:`B` = ``b``, each completed by the diagonal with infinite multiplicity
    (Bendich et al., section "Stability", where this is :math:`W_\infty`).  A point
    :math:`(b, d)` is at :math:`L^\infty` distance :math:`(d - b)/2` from the diagonal.

    Parameters
    ----------
    a, b : (n, 2), (m, 2) array-like
        The diagrams, rows (birth, death) with death >= birth; empty diagrams are
        allowed.  Death :math:`+\infty` and birth :math:`-\infty` mark essential
        points; death :math:`-\infty`, birth :math:`+\infty` and NaN are errors.
    matching : bool, default=False
        Also return an optimal matching.

    Returns
    -------
    distance : float
        :math:`W_\infty(A, B)`; ``inf`` if the diagrams have different numbers of
        essential points of some category (death inf; birth -inf; both).
    matching : (K, 3) ndarray of float64
        Only if ``matching``: rows ``[i, j, d]``, point ``a[i]`` matched to ``b[j]``
        (``-1``: the diagonal) at ground distance ``d``; every point of ``a`` and ``b``
        appears once, rows of ``a``'s points first by ``i``, then the points of ``b``
        that go to the diagonal by ``j``.  The largest ``d`` is the distance.  When the
        distance is ``inf``, the essential points of the unequal categories are
        listed against the diagonal with ``d = inf`` (every bijection is then optimal).

    Raises
    ------
    ValueError
        If a diagram is not of shape (k, 2), holds NaN, has death < birth, death
        :math:`-\infty` or birth :math:`+\infty`.
    TypeError
        If a diagram does not hold real numbers, or ``matching`` is not a bool.

    See Also
    --------
    wasserstein : the :math:`p`-Wasserstein distances; ``p=inf`` is this one for other
        ground metrics.

    Notes
    -----
    The finite points are matched exactly: the distance is one of the candidate
    values (a ground distance between two points, or of one point to the diagonal),
    the smallest :math:`t` at which a matching with all costs :math:`\le t` exists,
    found by binary search over the sorted candidates.  At :math:`t`, the points
    farther than :math:`t` from the diagonal must be matched within :math:`t` to
    points of the other diagram; by the Mendelsohn-Dulmage theorem this holds if and
    only if those of each diagram can be, which two maximum bipartite matchings
    (Hopcroft-Karp, ``scipy.sparse.csgraph.maximum_bipartite_matching``) decide.
    Essential points are matched within their category in sorted order of their
    finite coordinate, at the cost of its difference, as gudhi does.  The paper notes
    that the distances can be computed by max-flow / min-cut; bipartite matching is
    that computation.

    Examples
    --------
    >>> from topotrack.distances import bottleneck
    >>> bottleneck([[0.0, 4.0], [1.0, 2.0]], [[0.0, 3.0]])
    1.0
    >>> d, m = bottleneck([[0.0, 4.0], [1.0, 2.0]], [[0.0, 3.0]], matching=True)
    >>> m
    array([[ 0. ,  0. ,  1. ],
           [ 1. , -1. ,  0.5]])
    >>> bottleneck([[0.0, float("inf")]], [[2.0, float("inf")], [1.0, 3.0]])
    2.0
    """
    a = _as_diagram(a, "a")
    b = _as_diagram(b, "b")
    return _bottleneck(a, b, np.inf, _check_flag(matching, "matching"))


def wasserstein(a, b, *, p=2, internal_p=np.inf, matching=False):
    r"""Exact :math:`p`-Wasserstein distance between two persistence diagrams.

    .. math::

        W_p(A, B) = \min_{\phi : A \to B}
        \Bigl(\sum_{u \in A} \|u - \phi(u)\|_q^{\,p}\Bigr)^{1/p},

    over the bijections :math:`\phi` between the diagrams :math:`A` = ``a`` and
    :math:`B` = ``b``, each completed by the diagonal with infinite multiplicity, with
    the ground metric :math:`L^q`, :math:`q` = ``internal_p`` (Bendich et al., section
    "Stability").  A point :math:`(b, d)` is at :math:`L^q` distance
    :math:`(d - b)\, 2^{1/q - 1}` from the diagonal.

    Parameters
    ----------
    a, b : (n, 2), (m, 2) array-like
        The diagrams; see :func:`bottleneck` for the rules.
    p : float, default=2
        The order :math:`p \ge 1`; ``p=inf`` gives the bottleneck distance for the
        ground metric :math:`L^q`.
    internal_p : float, default=inf
        The ground metric's :math:`q \ge 1`; the default :math:`L^\infty` is gudhi's.
    matching : bool, default=False
        Also return an optimal matching.

    Returns
    -------
    distance : float
        :math:`W_p(A, B)`; ``inf`` if the diagrams have different numbers of essential
        points of some category.
    matching : (K, 3) ndarray of float64
        Only if ``matching``: rows ``[i, j, d]`` as in :func:`bottleneck`, ``d`` the
        :math:`L^q` ground distance of the pair (not raised to :math:`p`), so that
        ``(m[:, 2] ** p).sum() ** (1 / p)`` is the distance.

    Raises
    ------
    ValueError
        If a diagram breaks a rule of :func:`bottleneck`, or ``p`` or ``internal_p`` is
        less than 1 (or NaN).
    TypeError
        If a diagram does not hold real numbers, ``p`` or ``internal_p`` is not a real
        number, or ``matching`` is not a bool.

    See Also
    --------
    bottleneck : the case :math:`p = \infty`, :math:`q = \infty`.

    Notes
    -----
    **Erratum.**  The paper writes the cost of a bijection as
    :math:`C_p(\phi) = (\sum_u \|u - \phi(u)\|_p)^{1/p}`, which omits the power
    :math:`p` inside the sum and ties the ground norm to :math:`p`; the
    :math:`p`-Wasserstein distance is :math:`(\sum_u \|u - \phi(u)\|_q^p)^{1/p}`, with
    its own ground norm :math:`q`, which is what we compute.  The paper calls
    :math:`W_\infty` the bottleneck distance (and :math:`W_1` the earth mover's
    distance).

    The finite points are matched exactly by the Hungarian method
    (``scipy.optimize.linear_sum_assignment``) on the standard
    :math:`(n + m) \times (m + n)` cost matrix in which each point may also go to
    the diagonal; essential points are matched within their category in sorted
    order, as gudhi does.

    Examples
    --------
    >>> from topotrack.distances import wasserstein
    >>> wasserstein([[0.0, 4.0], [1.0, 2.0]], [[0.0, 3.0]], p=1)
    1.5
    >>> round(wasserstein([[0.0, 4.0], [1.0, 2.0]], [[0.0, 3.0]], p=2), 6)
    1.118034
    >>> wasserstein([[0.0, 4.0]], [[0.0, 3.0]], p=1, internal_p=1)
    1.0
    """
    a = _as_diagram(a, "a")
    b = _as_diagram(b, "b")
    p = _check_order(p, "p", "(or inf)")
    q = _check_order(internal_p, "internal_p", "(or inf)")
    matching = _check_flag(matching, "matching")
    if p == np.inf:
        return _bottleneck(a, b, q, matching)
    ia, ib, fa, fb = _split(a, b)
    total, pairs = _finite_wasserstein(fa, fb, p, q)
    ok, ess = _essential_parts(a, b)
    if ok:
        total += sum(d**p for _, _, d in ess)
        value = total ** (1 / p)
    else:
        value = np.inf
    if not matching:
        return float(value)
    return float(value), _matching_array(_reindex(pairs, ia, ib) + ess)
