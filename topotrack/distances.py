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

import math
import numbers

import numpy as np

from topotrack._matching import (
    assignment,
    augmented_costs,
    bottleneck_matching,
    ground_costs,
    lower_bound,
    reduced_costs,
)
from topotrack._validation import ParameterError, check_array, check_integer

__all__ = ["bottleneck", "check_matching", "wasserstein"]


# --------------------------------------------------------------------------------------------
# Validation and splitting
# --------------------------------------------------------------------------------------------


def check_matching(matching, n_a, n_b, *, name="matching", a_name="a", b_name="b"):
    """``matching`` as a (K, 3) float array of rows ``[i, j, d]`` between diagrams of ``n_a``
    and ``n_b`` points: ``i`` an index of ``a`` or -1, ``j`` of ``b`` or -1 (whole
    numbers), ``d`` a distance >= 0 (``inf`` allowed): what :func:`bottleneck` and
    :func:`wasserstein` return with ``matching=True``. ``a_name`` and ``b_name`` are the
    caller's names of the two diagrams, for the error.

    Examples
    --------
    >>> check_matching([[0, -1, 0.5]], 1, 0)
    array([[ 0. , -1. ,  0.5]])
    >>> check_matching([[0, 3, 0.5]], 1, 2)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: matching[:, 1] must hold indices of b (0 to 1) or -1, \
got 3.0 in row 0
    """
    n_a, n_b = check_integer(n_a, "n_a", minimum=0), check_integer(n_b, "n_b", minimum=0)
    m = check_array(matching, name, allow_inf=True)
    if m.size == 0:
        m = m.reshape(0, 3)
    if m.ndim != 2 or m.shape[1] != 3:
        raise ParameterError(f"{name} must have shape (K, 3), rows [i, j, d], got shape "
                             f"{m.shape}")  # fmt: skip
    for col, n, side, count in ((0, n_a, a_name, "n_a"), (1, n_b, b_name, "n_b")):
        idx = m[:, col]
        bad = ~np.isfinite(idx) | (idx != np.round(idx)) | (idx < -1) | (idx >= n)
        if bad.any():
            k = int(np.argmax(bad))
            rule = f"indices of {side} (0 to {n - 1}) or -1" if n else \
                f"-1 only ({side} has no points, {count} = 0)"
            raise ParameterError(f"{name}[:, {col}] must hold {rule}, got {float(idx[k])!r} in "
                                 f"row {k}")  # fmt: skip
    if (m[:, 2] < 0).any() or np.isnan(m[:, 2]).any():
        k = int(np.argmax(~(m[:, 2] >= 0)))
        raise ParameterError(f"{name}[:, 2] must hold distances >= 0, got {float(m[k, 2])!r} in "
                             f"row {k}")  # fmt: skip
    return m


def _as_diagram(a, name):
    """``(arr, finite)``: ``a`` as a valid (k, 2) float64 diagram and whether all its points
    are finite, or an error naming ``name``."""
    if isinstance(a, np.ma.MaskedArray):
        raise TypeError(
            f"{name} must be a plain array (a mask would be ignored); got a masked array"
        )
    try:
        arr = np.asarray(a)
    except ValueError as err:  # a ragged sequence
        raise ValueError(
            f"{name} must have shape (k, 2) (rows birth, death); got a ragged sequence"
        ) from err
    if arr.dtype == object or not (
        np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)
    ):
        raise TypeError(f"{name} must hold real numbers; got dtype {arr.dtype}")
    if arr.size == 0 and arr.ndim == 1:
        arr = arr.reshape(0, 2)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{name} must have shape (k, 2) (rows birth, death); got {arr.shape}")
    arr = np.ascontiguousarray(arr, dtype=np.float64)
    with np.errstate(all="ignore"):  # inf - inf and overflows are checked below
        life = arr[:, 1] - arr[:, 0]
    if np.isfinite(arr).all() and (life >= 0).all() and (life < np.inf).all():
        return arr, True
    rules = (
        (np.isnan(arr).any(axis=1), "must not hold NaN"),
        (arr[:, 0] == np.inf, "must not have birth +inf"),
        (arr[:, 1] == -np.inf, "must not have death -inf"),
        (arr[:, 1] < arr[:, 0], "must have death >= birth"),
        (
            np.isfinite(arr).all(axis=1) & (life == np.inf),
            "must have finite lifetimes death - birth (below 1.8e308)",
        ),
    )
    for bad, rule in rules:
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise ValueError(f"{name} {rule}; got row {i}: {arr[i].tolist()}")
    return arr, False


def _check_order(value, name, default_hint):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number >= 1 {default_hint}; got {value!r}")
    try:
        value = float(value)
    except OverflowError as err:  # an int beyond the float range
        raise ValueError(
            f"{name} must be >= 1 {default_hint} and representable as a float; got {value!r}"
        ) from err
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


def _essential_parts(a, b):
    """Match the essential points of ``a`` and ``b``, category by category.

    Returns ``(ok, rows)``: ``ok`` is False if some category has different counts in
    the two diagrams; ``rows`` is a (K, 3) array of ``[i, j, d]`` (indices into ``a``,
    ``b``; ``-1`` and ``d = inf`` for the points of a category whose counts differ).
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
    return ok, np.array(pairs, dtype=np.float64).reshape(-1, 3)


def _matching_array(parts):
    """The rows ``[i, j, d]`` of all ``parts``, sorted: by ``i`` for the points of ``a``,
    then by ``j`` for the points of ``b`` that go to the diagonal."""
    m = np.concatenate(parts)
    order = np.lexsort((m[:, 1], m[:, 0], m[:, 0] < 0))
    return m[order]


# --------------------------------------------------------------------------------------------
# Finite parts
# --------------------------------------------------------------------------------------------


class _Finite:
    """The finite points of two diagrams: their indices, costs and distances to the
    diagonal (:func:`topotrack._matching.ground_costs`)."""

    __slots__ = ("ia", "ib", "c", "da", "db")

    def __init__(self, a, b, a_finite, b_finite, q):
        self.ia = np.arange(len(a)) if a_finite else np.flatnonzero(np.isfinite(a).all(axis=1))
        self.ib = np.arange(len(b)) if b_finite else np.flatnonzero(np.isfinite(b).all(axis=1))
        fa = a if a_finite else a[self.ia]
        fb = b if b_finite else b[self.ib]
        self.c, self.da, self.db = ground_costs(fa, fb, q)

    def costs(self, mate_a):
        """The ground distances paid by the points of A and by the free points of B."""
        matched = mate_a >= 0
        d_a = self.da.copy()
        d_a[matched] = self.c[np.flatnonzero(matched), mate_a[matched]]
        free_b = np.ones(self.db.shape[0], dtype=bool)
        free_b[mate_a[matched]] = False
        return d_a, free_b, self.db[free_b]

    def rows(self, mate_a):
        """The matching as ``[i, j, d]`` rows, in the indices of the whole diagrams."""
        d_a, free_b, d_b = self.costs(mate_a)
        matched = mate_a >= 0
        j = np.full(mate_a.shape[0], -1, dtype=np.int64)
        j[matched] = self.ib[mate_a[matched]]
        rows_a = np.column_stack([self.ia, j, d_a])
        rows_b = np.column_stack([np.full(d_b.shape[0], -1), self.ib[free_b], d_b])
        return np.concatenate([rows_a, rows_b]).astype(np.float64)


def _bottleneck_mates(fin):
    """``(t, mate_a)``: the bottleneck distance of the finite parts and a matching."""
    if fin.da.size + fin.db.size == 0:
        return 0.0, np.empty(0, dtype=np.int64)
    t, mate_a = bottleneck_matching(fin.c, fin.da, fin.db)
    return float(t), mate_a


# Beyond this spread of the scaled costs, (x / s)^p would underflow for the costs that
# decide the optimum: exp(-600) is about 1e-261, far above the smallest double (1e-308).
_LOG_RANGE = 600.0


def _wasserstein_mates(fin, p):
    r"""``mate_a`` of an optimal matching of the finite parts for :math:`W_p`.

    The costs are divided by a scale :math:`s` before the power :math:`p`: the largest
    distance to the diagonal :math:`U` (the matching of all points to the diagonal then
    costs at most :math:`n + m`), so that :math:`(x/s)^p` cannot overflow for any cost
    that an optimal matching may use.  Every optimal matching pays at least the lower
    bound :math:`L` (:func:`topotrack._matching.lower_bound`) for some point; when
    :math:`(L/U)^p` would underflow (:math:`p \log(U/L) > 600`, or :math:`L = 0`), the
    scale is the bottleneck distance :math:`B` instead, under which an optimal matching
    costs between 1 and :math:`n + m`, and the problem is solved in its augmented form
    (no subtraction, costs above :math:`10^{300}` forbidden).
    """
    n, m = fin.c.shape
    upper = max(fin.da.max(initial=0.0), fin.db.max(initial=0.0))
    if upper == 0.0:  # every point on the diagonal
        return np.full(n, -1, dtype=np.int64)
    low = lower_bound(fin.c, fin.da, fin.db)
    if low > 0.0 and p * (math.log(upper) - math.log(low)) <= _LOG_RANGE:
        col = assignment(reduced_costs(fin.c, fin.da, fin.db, upper, p), True)
        return np.where(col < m, col, -1)
    scale, mate_a = bottleneck_matching(fin.c, fin.da, fin.db)
    if scale == 0.0:  # a matching at no cost
        return mate_a
    col = assignment(augmented_costs(fin.c, fin.da, fin.db, scale, p), False)
    return np.where(col[:n] < m, col[:n], -1)


def _power_sum_root(costs, p):
    r""":math:`(\sum_k x_k^p)^{1/p}` of non-negative ``costs``, computed as
    :math:`x_{\max} (\sum_k (x_k / x_{\max})^p)^{1/p}` so that no power overflows or
    underflows to a wrong result."""
    if costs.size == 0:
        return 0.0
    if p == 1.0:
        return float(costs.sum())
    top = costs.max()
    if top == 0.0 or top == np.inf:
        return float(top)
    return float(top * ((costs / top) ** p).sum() ** (1.0 / p))


def _distance(a, b, p, q, matching):
    a, a_finite = a
    b, b_finite = b
    fin = _Finite(a, b, a_finite, b_finite, q)
    if p == np.inf:
        value, mate_a = _bottleneck_mates(fin)
    else:
        mate_a = _wasserstein_mates(fin, p)
    ok, ess = (True, np.empty((0, 3))) if a_finite and b_finite else _essential_parts(a, b)
    if not ok:
        value = np.inf
    elif p == np.inf:
        value = max(value, ess[:, 2].max(initial=0.0))
    else:
        d_a, _, d_b = fin.costs(mate_a)
        value = _power_sum_root(np.concatenate([d_a, d_b, ess[:, 2]]), p)
    if not matching:
        return float(value)
    return float(value), _matching_array([fin.rows(mate_a), ess])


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
        :math:`-\infty`, birth :math:`+\infty`, or a finite point whose lifetime
        death - birth overflows (above 1.8e308).
    TypeError
        If a diagram does not hold real numbers (bool, complex, string or object
        arrays are refused, not converted), or ``matching`` is not a bool.

    See Also
    --------
    wasserstein : the :math:`p`-Wasserstein distances; ``p=inf`` is this one for other
        ground metrics.

    Notes
    -----
    The finite points are matched exactly: the distance is one of the candidate
    values (a ground distance between two points, or of one point to the diagonal),
    the smallest :math:`t` at which a matching with all costs :math:`\le t` exists,
    found by binary search over the sorted candidates.  Only the pairs closer to each
    other than one of them is to the diagonal can matter, and only they give
    candidates.  At :math:`t`, the points farther than :math:`t` from the diagonal
    must be matched within :math:`t` to points of the other diagram; by the
    Mendelsohn-Dulmage argument one matching covers those of both diagrams if and only
    if alternating paths cover first those of one diagram, then those of the other
    without uncovering any.  Each test starts from the matching of the largest
    :math:`t` found infeasible so far, so that few paths are searched (compiled,
    :func:`topotrack._matching.bottleneck_matching`; two diagrams of 2,000 points dense
    in :math:`[0, 2]` take about a second).  Essential points are matched within their
    category in sorted order of their finite coordinate, at the cost of its
    difference, as gudhi does.  The paper notes that the distances can be computed by
    max-flow / min-cut; bipartite matching is that computation.  Where several
    matchings are optimal, which one is returned is not specified.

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
    return _distance(a, b, np.inf, np.inf, _check_flag(matching, "matching"))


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

    The finite points are matched exactly by shortest augmenting paths
    (:func:`topotrack._matching.assignment`) on the :math:`n \times (m + 1)` problem
    in which the last column is the diagonal, open to every point of ``a``, and each
    point :math:`b_j` left unmatched pays its distance to the diagonal (subtracted
    from the costs of its column: :func:`topotrack._matching.reduced_costs`), rather
    than on the :math:`(n + m) \times (m + n)` matrix with one diagonal copy per
    point.  Pairs farther apart than the sum of their distances to the diagonal are
    left out.  The costs are divided by the largest distance to the diagonal before
    the power :math:`p`, and the distance is summed from the matched ground distances
    as :math:`x_{\max} (\sum_k (x_k / x_{\max})^p)^{1/p}`, so that large :math:`p`
    and large or tiny coordinates neither overflow nor underflow (``p=400`` once gave
    0).  When the costs span too many orders of magnitude for that scale
    (:math:`p \log(U / L) > 600`), the scale is the bottleneck distance and the
    problem is solved with diagonal copies.  The result is exact up to floating-point
    rounding of the costs, as for every linear-programming solver.  Essential points
    are matched within their category in sorted order, as gudhi does.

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
    return _distance(a, b, p, q, _check_flag(matching, "matching"))
