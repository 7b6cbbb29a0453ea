"""Persistence diagrams as feature vectors: the skew map and the binned diagram.

The paper (Section "Binning and feature vectors") maps a diagram
:math:`D = \\{(\\alpha_i, \\beta_i)\\}` (birth, death) to its skewed form
:math:`\\tilde D = \\{(\\alpha_i, \\beta_i - \\alpha_i)\\}` (birth, lifetime) and
counts the points of :math:`\\tilde D` in the cells of a rectangular partition
of the upper half plane.  The counts, flattened, are a sparse feature vector.

Two scikit-learn transformers make the pipeline
``signals -> diagrams -> bins -> classifier``:

- :class:`SublevelDiagrams`: 1-D signals to 0-dimensional (augmented) diagrams;
- :class:`BinnedDiagram`: diagrams to an ``(n, r_v * r_h)`` count matrix.

>>> from sklearn.pipeline import make_pipeline
>>> from sklearn.naive_bayes import MultinomialNB
>>> rng = np.random.default_rng(0)
>>> signals = np.cumsum(rng.normal(size=(40, 30)), axis=1)
>>> labels = np.repeat([0, 1], 20)
>>> signals[labels == 1] *= 3.0
>>> model = make_pipeline(SublevelDiagrams(), BinnedDiagram(r_v=5, r_h=6), MultinomialNB())
>>> model.fit(signals, labels).score(signals, labels) > 0.8
True
"""

from __future__ import annotations

import numbers

import numpy as np
from numba import njit
from scipy import sparse
from sklearn.base import BaseEstimator, TransformerMixin
from sklearn.utils.validation import check_is_fitted

from topotrack._validation import ParameterError, check_array

__all__ = ["skew", "unskew", "SublevelDiagrams", "BinnedDiagram", "check_diagram", "check_diagrams"]


_MAX_CELLS = 10**7


def _is_finite_real(value):
    """A real number (not a bool, not a string) that is finite."""
    return (
        isinstance(value, numbers.Real)
        and not isinstance(value, bool | np.bool_)
        and bool(np.isfinite(value))
    )


def _as_points(diagram, name):
    """``diagram`` as a ``(k, 2)`` float64 array of real numbers (its shape and type only)."""
    if isinstance(diagram, np.ma.MaskedArray):
        raise TypeError(
            f"{name} must be a plain array (a mask would be ignored); got a masked array"
        )
    if isinstance(diagram, np.ndarray):
        arr = diagram
    else:
        try:
            arr = np.asarray(diagram)
        except ValueError as err:  # a ragged sequence
            raise ValueError(
                f"{name} must have shape (k, 2) (birth, death); got a ragged sequence"
            ) from err
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} must hold real numbers (birth, death); got dtype {arr.dtype}")
    if arr.ndim == 1 and arr.size == 0:
        arr = arr.reshape(0, 2)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{name} must have shape (k, 2) (birth, death), got shape {arr.shape}")
    return arr.astype(np.float64, copy=False)


def _check_points(d, name):
    """Births finite; deaths finite or ``+inf`` and never below their births."""
    births, deaths = d[:, 0], d[:, 1]
    if np.isfinite(births).all() and (deaths >= births).all():  # also false on NaN
        return
    if np.isnan(d).any():
        i = int(np.flatnonzero(np.isnan(d).any(axis=1))[0])
        raise ValueError(f"{name} must not contain NaN, got row {i} = {d[i].tolist()}")
    if not np.isfinite(births).all():
        raise ValueError(f"{name} births must be finite, got {births[~np.isfinite(births)][:3]}")
    if (deaths == -np.inf).any():
        raise ValueError(f"{name} deaths must not be -inf")
    i = int(np.flatnonzero(deaths < births)[0])
    raise ValueError(
        f"{name} deaths must not be below births, got row {i} = ({d[i, 0]!r}, {d[i, 1]!r})"
    )


def check_diagram(diagram, *, name="diagram"):
    """Validate one persistence diagram and return it as a ``(k, 2)`` float array.

    Births must be finite; deaths finite or ``+inf`` and never below their births.

    Raises
    ------
    TypeError
        If the diagram does not hold real numbers (bools, strings and objects are refused,
        not converted).
    ValueError
        If it is not of shape ``(k, 2)`` or breaks a rule above; the message names
        ``name`` and the offending row.

    Examples
    --------
    >>> check_diagram([[0.0, 1.0], [2.0, np.inf]])
    array([[ 0.,  1.],
           [ 2., inf]])
    """
    d = _as_points(diagram, name)
    _check_points(d, name)
    return d


def skew(diagram):
    """The skew map :math:`(b, d) \\mapsto (b, d - b)`: birth and lifetime (persistence).

    Examples
    --------
    >>> skew([[1.0, 3.0], [2.0, 2.0]])
    array([[1., 2.],
           [2., 0.]])
    """
    d = check_diagram(diagram)
    return np.column_stack([d[:, 0], d[:, 1] - d[:, 0]])


def unskew(skewed):
    """Inverse of :func:`skew`: :math:`(b, \\ell) \\mapsto (b, b + \\ell)`.

    ``skewed`` is a ``(k, 2)`` array of (birth, lifetime) rows: births finite, lifetimes
    :math:`\\ell \\ge 0` (``+inf`` allowed).

    Examples
    --------
    >>> unskew(skew([[1.0, 3.0]]))
    array([[1., 3.]])
    """
    s = _as_points(skewed, "skewed")
    births, lifetimes = s[:, 0], s[:, 1]
    if not (np.isfinite(births).all() and (lifetimes >= 0).all()):
        bad = ~np.isfinite(births) | ~(lifetimes >= 0)
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(
            "skewed must hold finite births and lifetimes >= 0 (or +inf), "
            f"got row {i} = {s[i].tolist()}"
        )
    return np.column_stack([births, births + lifetimes])


def _diagram_items(X, name):
    """The diagrams of the list ``X`` (not yet checked one by one)."""
    if isinstance(X, np.ndarray) and X.ndim == 2 and X.shape[1] == 2 and X.dtype != object:
        raise ValueError(
            f"{name} must be a list of diagrams, got one (k, 2) array; wrap it as [diagram]"
        )
    if isinstance(X, str | bytes):
        raise ValueError(f"{name} must be a list of (k, 2) diagrams, got {type(X).__name__}")
    try:
        items = list(X)
    except TypeError as err:
        raise ValueError(
            f"{name} must be a list of (k, 2) diagrams, got {type(X).__name__}"
        ) from err
    if not items:
        raise ValueError(f"{name} must contain at least one diagram, got an empty list")
    return items


def check_diagrams(X, name="X"):
    """Validate a list of persistence diagrams (:func:`check_diagram` each); a list of arrays."""
    return [check_diagram(d, name=f"{name}[{i}]") for i, d in enumerate(_diagram_items(X, name))]


@njit(cache=True, inline="always")
def _left_index(edges, x, slope):
    """The number of ``edges`` (sorted) below ``x``: ``np.searchsorted(side="left")``.

    The guess ``1 + floor((x - e_0) * slope)`` is exact for evenly spaced edges up to
    rounding (``slope`` = edges per unit); the two loops then make it exact for any
    sorted edges.
    """
    n = edges.shape[0]
    if x <= edges[0]:
        return 0
    g = (x - edges[0]) * slope  # NaN for x = inf with a single edge (slope 0)
    i = 1 + int(g) if g < n else n
    while i < n and edges[i] < x:
        i += 1
    while i > 0 and edges[i - 1] >= x:
        i -= 1
    return i


@njit(cache=True)
def _slope(edges):
    """Edges per unit of evenly spaced ``edges`` (0 for a single edge)."""
    span = edges[-1] - edges[0]
    return (edges.size - 1) / span if edges.size > 1 and span > 0 else 0.0


@njit(cache=True)
def _count_cells(points, offsets, birth_inner, lifetime_inner, r_h, n_cells):
    """Counts ``(n_diagrams, n_cells)`` of the points ``offsets[k]:offsets[k + 1]`` of each
    diagram, and the index of the first invalid point (-1 if none).

    Cell of a point: ``row * r_h + col``, ``col`` the number of inner birth edges below
    the birth and ``row`` the number of inner lifetime edges below the lifetime (the
    right-closed cells :math:`(e_{k-1}, e_k]`).
    """
    n_diagrams = offsets.shape[0] - 1
    out = np.zeros((n_diagrams, n_cells), dtype=np.int64)
    birth_slope = _slope(birth_inner)
    lifetime_slope = _slope(lifetime_inner)
    for k in range(n_diagrams):
        for t in range(offsets[k], offsets[k + 1]):
            birth, death = points[t, 0], points[t, 1]
            if not (abs(birth) < np.inf and death >= birth):  # also false on NaN
                return out, t
            col = _left_index(birth_inner, birth, birth_slope)
            row = _left_index(lifetime_inner, death - birth, lifetime_slope)
            out[k, row * r_h + col] += 1
    return out, -1


class SublevelDiagrams(TransformerMixin, BaseEstimator):
    """Transform 1-D signals into their 0-dimensional sublevel-set persistence diagrams.

    A stateless transformer around :func:`topotrack.persistence.sublevel_diagrams`.

    Parameters
    ----------
    augmented : bool, default=True
        Add the diagonal point :math:`(f_i, f_i)` of every non-birth sample
        (the paper's augmented Morse filtration, Algorithm 1).
    essential : {"max", "inf", "drop"}, default="max"
        What becomes of the class born at the global minimum (see
        :func:`~topotrack.persistence.sublevel_diagram`).

    Examples
    --------
    >>> SublevelDiagrams(augmented=False).fit_transform([[0.0, 2.0, 1.0, 3.0]])
    [array([[0., 3.],
           [1., 2.]])]
    """

    def __init__(self, *, augmented=True, essential="max"):
        self.augmented = augmented
        self.essential = essential

    def fit(self, X, y=None):
        """Check the parameters; nothing is learned.  Returns ``self``."""
        self._check_params()
        self.n_signals_seen_ = len(X)
        return self

    def transform(self, X):
        """Return the list of ``(k, 2)`` diagrams of the signals ``X``.

        ``X`` is a 2-D array (one signal per row) or a list of 1-D signals of
        any lengths.
        """
        from topotrack.persistence import sublevel_diagrams

        self._check_params()
        return sublevel_diagrams(X, augmented=self.augmented, essential=self.essential, name="X")

    def _check_params(self):
        if not isinstance(self.augmented, bool | np.bool_):
            raise ValueError(f"augmented must be True or False, got {self.augmented!r}")
        if self.essential not in ("max", "inf", "drop"):
            raise ValueError(
                f"essential must be one of 'max', 'inf', 'drop', got {self.essential!r}"
            )

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.requires_fit = False
        tags.input_tags.two_d_array = False
        return tags


class BinnedDiagram(TransformerMixin, BaseEstimator):
    """Count the points of skewed diagrams in the paper's partition of the upper half plane.

    A diagram point :math:`(b, d)` is skewed to birth :math:`b` and lifetime
    :math:`\\ell = d - b \\ge 0` and counted in cell :math:`(i, j)` of an
    :math:`r_v \\times r_h` grid, with rows :math:`I_i` (lifetime) and
    columns :math:`J_j` (birth).  With ``zero_row=True`` (the default) the
    zero-lifetime points (the diagonal points that the augmented diagram adds)
    have a row of their own and :math:`(0, \\beta]` is split over the
    :math:`r_v - 2` rows above it:

    .. math::

        I_i = \\begin{cases}
            \\{0\\} & i = 0 \\\\
            ((i - 1)\\, s_v, i\\, s_v] & 0 < i < r_v - 1 \\\\
            (\\beta, \\infty] & i = r_v - 1
        \\end{cases}
        \\qquad s_v = \\frac{\\beta}{r_v - 2};

    with ``zero_row=False`` row 0 also holds the shortest positive lifetimes:

    .. math::

        I_i = \\begin{cases}
            [0, s_v] & i = 0 \\\\
            (i\\, s_v, (i + 1)\\, s_v] & 0 < i < r_v - 1 \\\\
            (\\beta, \\infty] & i = r_v - 1
        \\end{cases}
        \\qquad s_v = \\frac{\\beta}{r_v - 1}.

    The columns are the same in both cases,

    .. math::

        J_j = \\begin{cases}
            (-\\infty, \\alpha_0] & j = 0 \\\\
            (\\alpha_0 + (j-1) s_h, \\alpha_0 + j s_h] & 0 < j < r_h - 1 \\\\
            (\\alpha_1, \\infty) & j = r_h - 1
        \\end{cases}
        \\qquad s_h = \\frac{\\alpha_1 - \\alpha_0}{r_h - 2}.

    Every point of a diagram lands in exactly one cell (essential points with
    infinite death in the top row), so each row of the output sums to the
    number of points.  The output column of cell :math:`(i, j)` is
    ``i * r_h + j``; reshape a row to :attr:`feature_shape_` to see it as an
    image (row 0 = shortest lifetimes, column 0 = earliest births).

    **Why a zero row, and the defaults.**  An augmented diagram of a signal of
    :math:`n` samples has :math:`n` points, of which only the local minima
    (about 55 of 359 for a SUMO speed function) are off the diagonal.  On our
    SUMO data the two classes differ most in the *short* positive lifetimes
    (speed dithering: the median positive speed lifetime is 0.12 m/s for
    normal and 0.53 m/s for aggressive drivers), while :math:`\\beta` at the
    95 % quantile is set by the rare long lifetimes of stops (about 15 m/s).
    With the former defaults (``zero_row=False``, ``lifetime_quantile=0.95``,
    10 x 10 bins) row 0 was 1.6 m/s tall and all those short pairs shared it
    with about 300 diagonal points per path.  The defaults now are a zero row,
    :math:`\\beta` at the 75 % quantile (the long lifetimes go to the overflow
    row) and 15 x 8 bins (fewer birth columns, so the hundreds of diagonal
    counts do not swamp the naive Bayes models), chosen by 5-fold
    cross-validation on training paths only
    (:mod:`topotrack.experiments.binning`): mean cross-validated error over
    the three functions and three models 8.1 % against 15.2 % for the former
    defaults.  Of the three changes the lifetime quantile and the birth
    resolution matter most; the zero row is worth up to 5 points where the
    diagonal row would mix with the short pairs and ties elsewhere.

    **Erratum.**  The paper defines :math:`s_v = (r_v - 1)/\\beta` and
    :math:`s_h = (r_h - 2)/(\\alpha_1 - \\alpha_0)` and calls them bin heights
    and widths: those are inverted (they are bins per unit).  Its middle
    columns :math:`J_j = ((j-1)s_h, j s_h]` ignore :math:`\\alpha_0`, so they
    would not tile :math:`(\\alpha_0, \\alpha_1]`; and its rows partition
    :math:`(0, \\infty)`, leaving out the zero-lifetime points that the
    augmented diagram adds.  ``zero_row=True`` keeps the paper's partition of
    :math:`(0, \\infty)` for the off-diagonal points (:math:`(0, \\beta]` split
    evenly, plus the overflow row) and gives the zero lifetimes the extra row
    the paper omits; ``zero_row=False`` is the reading in which
    :math:`[0, \\beta]` is split evenly into :math:`r_v - 1` rows (zero
    lifetimes in the lowest).  The paper counts its rows from the top
    (:math:`I_1` is the overflow row); our row ``i`` is its :math:`I_{r_v - i}`.

    Parameters
    ----------
    r_v : int, default=15
        Vertical resolution (lifetime rows), at least 2 (3 with ``zero_row``).
        (It was 10 before the cross-validation study.)
    r_h : int, default=8
        Horizontal resolution (birth columns), at least 3.  (It was 10 before
        the cross-validation study.)
    alpha0, alpha1 : float, default=None
        Births at or below ``alpha0`` and above ``alpha1`` go to the outer
        columns.  ``None``: learned in :meth:`fit` as the
        ``birth_quantiles`` of the training births.
    beta : float, default=None
        Lifetimes above ``beta`` go to the top row.  ``None``: learned in
        :meth:`fit` as the ``lifetime_quantile`` of the training diagrams'
        positive finite lifetimes (the off-diagonal points only).
    birth_quantiles : (float, float), default=(0.05, 0.95)
        Quantiles of the training births for unset ``alpha0`` and ``alpha1``.
    lifetime_quantile : float, default=0.75
        Quantile of the positive finite training lifetimes for an unset
        ``beta``.  (It was 0.95 before the cross-validation study.)
    zero_row : bool, default=True
        Give the zero lifetimes row 0 to themselves (see above); ``False``
        restores the former partition.
    sparse_output : bool, default=False
        Return a ``scipy.sparse`` CSR matrix instead of a dense array.

    Attributes
    ----------
    alpha0_, alpha1_, beta_ : float
        The partition used (given or learned).
    birth_edges_ : (r_h + 1,) ndarray
        Column edges ``[-inf, alpha0, ..., alpha1, inf]``.
    lifetime_edges_ : (r_v + 1,) ndarray
        Row edges: ``[0, 0, s_v, ..., beta, inf]`` with ``zero_row`` (row 0
        is the single value 0), ``[0, s_v, ..., beta, inf]`` without.
    feature_shape_ : (int, int)
        ``(r_v, r_h)``.
    n_features_out_ : int
        ``r_v * r_h``.

    References
    ----------
    Bendich et al., "Topological and Statistical Behavior Classifiers for
    Tracking Applications", Section "Binning and feature vectors".

    Examples
    --------
    The paper's partition read with zero lifetimes in the lowest row:

    >>> binner = BinnedDiagram(r_v=3, r_h=4, alpha0=0.0, alpha1=2.0, beta=1.0, zero_row=False)
    >>> diagram = [[0.5, 0.5], [0.5, 1.2], [1.5, 9.0], [-1.0, 0.0], [0.2, 0.4]]
    >>> binner.fit_transform([diagram]).reshape(binner.feature_shape_)
    array([[0, 2, 0, 0],
           [1, 1, 0, 0],
           [0, 0, 1, 0]])

    With the zero row, the diagonal point ``(0.5, 0.5)`` is alone in row 0
    and ``(0, 1]`` is one row:

    >>> binner = BinnedDiagram(r_v=3, r_h=4, alpha0=0.0, alpha1=2.0, beta=1.0)
    >>> binner.fit_transform([diagram]).reshape(binner.feature_shape_)
    array([[0, 1, 0, 0],
           [1, 2, 0, 0],
           [0, 0, 1, 0]])
    >>> binner.lifetime_edges_
    array([ 0.,  0.,  1., inf])
    """

    def __init__(
        self,
        *,
        r_v=15,
        r_h=8,
        alpha0=None,
        alpha1=None,
        beta=None,
        birth_quantiles=(0.05, 0.95),
        lifetime_quantile=0.75,
        zero_row=True,
        sparse_output=False,
    ):
        self.r_v = r_v
        self.r_h = r_h
        self.alpha0 = alpha0
        self.alpha1 = alpha1
        self.beta = beta
        self.birth_quantiles = birth_quantiles
        self.lifetime_quantile = lifetime_quantile
        self.zero_row = zero_row
        self.sparse_output = sparse_output

    def _check_params(self):
        """Check every parameter; bools and strings are refused where numbers belong."""
        for name in ("zero_row", "sparse_output"):
            value = getattr(self, name)
            if not isinstance(value, bool | np.bool_):
                raise ParameterError(f"{name} must be True or False, got {value!r}")
        r_v_low = 3 if self.zero_row else 2
        for name, value, low in (("r_v", self.r_v, r_v_low), ("r_h", self.r_h, 3)):
            if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < low:
                rule = f"an integer >= {low}"
                if name == "r_v" and self.zero_row:
                    rule += " with zero_row=True (the zero row, one row for (0, beta], overflow)"
                raise ParameterError(f"{name} must be {rule}, got {value!r}")
        if self.r_v * self.r_h > _MAX_CELLS:
            raise ParameterError(
                f"r_v * r_h (cells per diagram) must be at most {_MAX_CELLS}, got "
                f"{self.r_v} * {self.r_h}"
            )
        for name in ("alpha0", "alpha1", "beta"):
            value = getattr(self, name)
            if value is not None and not _is_finite_real(value):
                raise ParameterError(f"{name} must be a finite number or None, got {value!r}")
        if self.beta is not None and self.beta <= 0:
            raise ParameterError(f"beta must be > 0, got {self.beta!r}")
        if self.alpha0 is not None and self.alpha1 is not None and self.alpha1 <= self.alpha0:
            raise ParameterError(
                f"alpha1 must be greater than alpha0, got alpha0={self.alpha0!r}, "
                f"alpha1={self.alpha1!r}"
            )
        q = self.birth_quantiles
        if not (
            isinstance(q, tuple | list | np.ndarray)
            and len(q) == 2
            and all(_is_finite_real(x) for x in q)
            and 0 <= q[0] < q[1] <= 1
        ):
            raise ParameterError(
                "birth_quantiles must be two increasing numbers in [0, 1], "
                f"got {self.birth_quantiles!r}"
            )
        if not (_is_finite_real(self.lifetime_quantile) and 0 < self.lifetime_quantile <= 1):
            raise ParameterError(
                f"lifetime_quantile must be in (0, 1], got {self.lifetime_quantile!r}"
            )

    def fit(self, X, y=None):
        """Learn the unset partition parameters from the training diagrams ``X``.

        Parameters
        ----------
        X : list of (k, 2) array-like
            Training diagrams (birth, death).
        y : ignored

        Returns
        -------
        self
        """
        self._check_params()
        diagrams = check_diagrams(X)
        births = np.concatenate([d[:, 0] for d in diagrams])
        lifetimes = np.concatenate([d[:, 1] - d[:, 0] for d in diagrams])
        if births.size == 0 and None in (self.alpha0, self.alpha1, self.beta):
            raise ValueError("X holds no diagram points to learn alpha0, alpha1 or beta from")
        q0, q1 = self.birth_quantiles
        alpha0 = float(np.quantile(births, q0)) if self.alpha0 is None else float(self.alpha0)
        alpha1 = float(np.quantile(births, q1)) if self.alpha1 is None else float(self.alpha1)
        if alpha1 <= alpha0:
            raise ValueError(
                "alpha1 must be greater than alpha0; learned from the training births "
                f"alpha0={alpha0!r}, alpha1={alpha1!r} (too few distinct births: "
                "set alpha0 and alpha1 or widen birth_quantiles)"
            )
        if self.beta is None:
            positive = lifetimes[np.isfinite(lifetimes) & (lifetimes > 0)]
            if positive.size == 0:
                raise ValueError(
                    "beta cannot be learned: the training diagrams have no positive finite "
                    "lifetime; set beta"
                )
            beta = float(np.quantile(positive, self.lifetime_quantile))
        else:
            beta = float(self.beta)
        self.alpha0_, self.alpha1_, self.beta_ = alpha0, alpha1, beta
        inner = np.linspace(alpha0, alpha1, self.r_h - 1)
        self.birth_edges_ = np.concatenate([[-np.inf], inner, [np.inf]])
        if self.zero_row:
            # Edges 0, 0, s_v, ...: searchsorted(side="left") sends exactly 0 to row 0.
            rows = np.concatenate([[0.0], np.linspace(0.0, beta, self.r_v - 1)])
        else:
            rows = np.linspace(0.0, beta, self.r_v)
        self.lifetime_edges_ = np.concatenate([rows, [np.inf]])
        self.feature_shape_ = (self.r_v, self.r_h)
        self.n_features_out_ = self.r_v * self.r_h
        return self

    def bin_indices(self, diagram):
        """Row and column of each point of one diagram: two int arrays of length k."""
        check_is_fitted(self)
        s = skew(diagram)
        # searchsorted(side="left") on the inner edges gives right-closed cells (e_{k-1}, e_k].
        cols = np.searchsorted(self.birth_edges_[1:-1], s[:, 0], side="left")
        rows = np.searchsorted(self.lifetime_edges_[1:-1], s[:, 1], side="left")
        return rows, cols

    def transform(self, X):
        """Count matrix ``(n_diagrams, r_v * r_h)``: int64, or CSR if ``sparse_output``.

        One compiled pass over all points of all diagrams checks each point (the rules of
        :func:`check_diagram`) and counts it in its cell.
        """
        check_is_fitted(self)
        arrays = [_as_points(d, f"X[{i}]") for i, d in enumerate(_diagram_items(X, "X"))]
        offsets = np.zeros(len(arrays) + 1, dtype=np.int64)
        np.cumsum([len(d) for d in arrays], out=offsets[1:])
        points = np.concatenate(arrays) if offsets[-1] else np.empty((0, 2))
        out, bad = _count_cells(
            points,
            offsets,
            self.birth_edges_[1:-1],
            self.lifetime_edges_[1:-1],
            self.r_h,
            self.n_features_out_,
        )
        if bad >= 0:
            i = int(np.searchsorted(offsets, bad, side="right")) - 1
            _check_points(arrays[i], f"X[{i}]")  # raises, naming the diagram and its row
        return sparse.csr_matrix(out) if self.sparse_output else out

    def to_images(self, counts):
        """Reshape feature rows ``(n, r_v * r_h)`` to images ``(n, r_v, r_h)``."""
        check_is_fitted(self)
        counts = counts.toarray() if sparse.issparse(counts) else np.asarray(counts)
        check_array(counts, "counts")  # real and finite (the dtype is kept)
        if counts.ndim != 2 or counts.shape[1] != self.n_features_out_:
            raise ValueError(
                f"counts must have shape (n, {self.n_features_out_}) (r_v * r_h = "
                f"{self.r_v} * {self.r_h} columns), got shape {counts.shape}"
            )
        return counts.reshape(-1, *self.feature_shape_)

    def get_feature_names_out(self, input_features=None):
        """Names ``bin_i_j`` (lifetime row i, birth column j) of the output columns."""
        check_is_fitted(self)
        return np.array(
            [f"bin_{i}_{j}" for i in range(self.r_v) for j in range(self.r_h)], dtype=object
        )

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.two_d_array = False
        return tags
