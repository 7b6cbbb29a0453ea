r"""0-dimensional sublevel-set persistence of sampled 1-D functions.

A signal is a finite sequence of samples :math:`u_0, \dots, u_{n-1}` taken at
times :math:`t_0 < \dots < t_{n-1}`; joining the samples by straight lines
gives a continuous function :math:`f`.  Its 0-dimensional persistence diagram
:math:`D_0(f)` records, for every connected component of the sublevel sets

.. math::

    f_c = f^{-1}\bigl((-\infty, c]\bigr),

the level at which it is born (a local minimum of :math:`f`) and the level at
which it dies by merging with an older component (a local maximum).  This is
the section "Persistence Diagrams" of Bendich et al., "Topological and
Statistical Behavior Classifiers for Tracking Applications", with the
augmented variant of its Algorithm 1.

The diagram depends only on the sequence of values, not on the times: any
strictly monotone change of the time axis moves the critical points but not
their values.

Public API
----------
``sublevel_diagram(values, *, augmented=True, essential="max")``
    the diagram of one signal.
``sublevel_diagrams(batch, *, augmented=True, essential="max")``
    the diagrams of many signals (rows of a 2-D array, or a list of 1-D arrays).
"""

import numbers

import numpy as np
from numba import njit

__all__ = ["ESSENTIAL_MODES", "sublevel_diagram", "sublevel_diagrams"]

ESSENTIAL_MODES = ("max", "inf", "drop")
"""The accepted values of ``essential``, in the order of their kernel codes."""


# --------------------------------------------------------------------------------------------
# Kernel
# --------------------------------------------------------------------------------------------


@njit(cache=True, inline="always")
def _record(owner, birth, death, out, start, augmented, exti, bs, ds):
    """Store the point (birth, death) owned by the minimum at position ``owner`` of ``ext``.

    Augmented: in the row of its sample.  Otherwise: in the slot of the minimum (the
    minima sit at the even positions of ``ext``), compacted later.
    """
    if augmented:
        out[start + exti[owner], 0] = birth
        out[start + exti[owner], 1] = death
    else:
        bs[owner >> 1] = birth
        ds[owner >> 1] = death


@njit(cache=True)
def _signal_pairs(x, out, start, augmented, mode, ext, exti, smin, sown, smax, bs, ds):
    """Write the diagram of the 1-D signal ``x`` into ``out[start:]``; return its row count.

    ``ext``, ``exti``, ``smin``, ``sown``, ``smax``, ``bs`` and ``ds`` are scratch arrays of
    length at least ``len(x)``, reused across the signals of a batch.
    """
    n = x.shape[0]
    # 1. Extrema in the (value, index) order: sample i is lower than sample j if
    #    x[i] < x[j], or x[i] == x[j] and i < j.  Minima (births, ends included) and
    #    interior maxima (deaths) alternate in ext, starting and ending with a minimum;
    #    an end sample that is a maximum is no death (its component merely reaches the
    #    end).  Written branch-free: the direction of a random signal is unpredictable.
    #    Augmented: every sample starts with its diagonal point; births overwrite it.
    gmax = x[0]
    if augmented:
        for i in range(n):
            out[start + i, 0] = x[i]
            out[start + i, 1] = x[i]
    ext[0] = x[0]
    exti[0] = 0
    q = 1
    if n > 1:
        q = np.int64(x[1] >= x[0])
        for i in range(1, n - 1):
            c = x[i]
            left = x[i - 1]
            right = x[i + 1]
            gmax = max(gmax, c)
            ext[q] = c
            exti[q] = i
            q += ((left > c) & (right >= c)) | ((left <= c) & (right < c))
        c = x[n - 1]
        gmax = max(gmax, c)
        ext[q] = c
        exti[q] = n - 1
        q += x[n - 2] > c
    # 2. Elder rule by a stack sweep over ext = m0, M1, m1, ..., MK, mK.  smin[0..k] are
    #    basin minima (sown: their positions in ext), smax[1..k] the strictly decreasing
    #    maxima between them.  A maximum not lower than the top one closes the top basin:
    #    the younger of the minima on its two sides (the higher; the right one if equal,
    #    being later) dies there, and the two basins merge.  At the end the remaining
    #    maxima close from the right.
    k = 0
    smin[0] = ext[0]
    sown[0] = 0
    for r in range(1, q + 1, 2):
        v = ext[r] if r < q else np.inf
        while k >= 1 and v >= smax[k]:
            lo = smin[k - 1]
            hi = smin[k]
            right_younger = hi >= lo
            young = sown[k] if right_younger else sown[k - 1]
            sown[k - 1] = sown[k - 1] if right_younger else sown[k]
            smin[k - 1] = min(lo, hi)
            _record(young, max(lo, hi), smax[k], out, start, augmented, exti, bs, ds)
            k -= 1
        if r < q:
            k += 1
            smax[k] = v
            smin[k] = ext[r + 1]
            sown[k] = r + 1
    # 3. The essential class, born at the global minimum smin[0].
    death = gmax if mode == 0 else np.inf
    if augmented:
        e = exti[sown[0]]
        if mode == 2:
            for i in range(start + e, start + n - 1):
                out[i, 0] = out[i + 1, 0]
                out[i, 1] = out[i + 1, 1]
            return n - 1
        out[start + e, 0] = smin[0]
        out[start + e, 1] = death
        return n
    # 4. Without augmentation: the points in the order of their birth samples.  The
    #    zero-persistence pairs that the index tie-break creates at plateaus are not
    #    reported: they are diagonal points, like the samples that are no births.
    ess = sown[0] >> 1
    bs[ess] = smin[0]
    ds[ess] = death
    rows = 0
    for j in range((q + 1) >> 1):
        out[start + rows, 0] = bs[j]
        out[start + rows, 1] = ds[j]
        rows += ((j != ess) & (ds[j] > bs[j])) | ((j == ess) & (mode != 2))
    return rows


@njit(cache=True)
def _batch_pairs(flat, offsets, augmented, mode):
    """Diagrams of the signals ``flat[offsets[s]:offsets[s + 1]]``, packed into one array.

    Returns ``(rows, counts)``; signal ``s`` owns ``counts[s]`` consecutive rows, in order.
    A diagram never has more rows than its signal has samples, so the packed rows fit in
    ``len(flat)`` rows written front to back.
    """
    n_signals = offsets.shape[0] - 1
    longest = 1
    for s in range(n_signals):
        length = offsets[s + 1] - offsets[s]
        if length > longest:
            longest = length
    out = np.empty((flat.shape[0] + 1, 2))
    counts = np.empty(n_signals, dtype=np.int64)
    ext = np.empty(longest)
    exti = np.empty(longest, dtype=np.int64)
    smin = np.empty(longest)
    sown = np.empty(longest, dtype=np.int64)
    smax = np.empty(longest)
    bs = np.empty(longest)
    ds = np.empty(longest)
    row = 0
    for s in range(n_signals):
        x = flat[offsets[s] : offsets[s + 1]]
        c = _signal_pairs(x, out, row, augmented, mode, ext, exti, smin, sown, smax, bs, ds)
        counts[s] = c
        row += c
    return out[:row], counts


# --------------------------------------------------------------------------------------------
# Validation
# --------------------------------------------------------------------------------------------


def _check_options(augmented, essential):
    if not isinstance(augmented, bool | np.bool_):
        raise TypeError(f"augmented must be a bool; got {augmented!r}")
    if not isinstance(essential, str) or essential not in ESSENTIAL_MODES:
        raise ValueError(f"essential must be one of {ESSENTIAL_MODES}; got {essential!r}")
    return bool(augmented), ESSENTIAL_MODES.index(essential)


def _as_signal(values, name):
    """``values`` as a finite, non-empty 1-D float64 array, or an error naming ``name``."""
    arr = np.asarray(values)
    if arr.dtype == object or not (
        np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)
    ):
        raise TypeError(f"{name} must hold real numbers; got dtype {arr.dtype}")
    if arr.ndim != 1:
        raise ValueError(f"{name} must be 1-D (one signal); got shape {arr.shape}")
    if arr.shape[0] == 0:
        raise ValueError(f"{name} must hold at least one sample; got an empty array")
    arr = np.ascontiguousarray(arr, dtype=np.float64)
    _check_finite(arr, name)
    return arr


def _check_finite(arr, name):
    finite = np.isfinite(arr)
    if not finite.all():
        where = np.argwhere(~finite)[0]
        index = int(where[0]) if where.size == 1 else tuple(int(w) for w in where)
        raise ValueError(
            f"{name} must be finite (no NaN or inf); got {arr[tuple(where)]} at index {index}"
        )


# --------------------------------------------------------------------------------------------
# Public functions
# --------------------------------------------------------------------------------------------


def sublevel_diagram(values, *, augmented=True, essential="max"):
    r"""0-dimensional sublevel-set persistence diagram of a sampled 1-D function.

    The samples :math:`u_i` = ``values[i]``, :math:`i = 0, \dots, n-1`, are joined by
    straight lines into a continuous function :math:`f`; the diagram :math:`D_0(f)` has
    one point :math:`(u_b, u_d)` for each component of the sublevel sets
    :math:`f_c = f^{-1}((-\infty, c])` born at level :math:`u_b` (a local minimum) and
    killed at level :math:`u_d` (a local maximum) by the *elder rule*: when two
    components meet, the younger one (higher birth) dies
    (Bendich et al., section "Persistence Diagrams").

    Parameters
    ----------
    values : (n,) array-like of real numbers
        The samples :math:`u_0, \dots, u_{n-1}`, finite, :math:`n \ge 1`.  The sample
        times do not matter: the diagram depends only on the sequence of values.
    augmented : bool, default=True
        If True, add the diagonal point :math:`(u_i, u_i)` for every sample that is not
        a birth, as the paper's Algorithm 1 ("augmented discrete Morse filtration") does
        for every sample that extends or merges components: the diagrams the paper's
        classifiers bin (and the default of :class:`topotrack.features.SublevelDiagrams`).
        False gives the ordinary diagram, the critical pairs only.
    essential : {"max", "inf", "drop"}, default="max"
        The class born at the global minimum :math:`m` never dies.  ``"max"`` pairs it
        with the global maximum :math:`M`, giving :math:`(m, M)` (the paper's pairing:
        :math:`(A, H)` in its example); ``"inf"`` gives :math:`(m, \infty)`, as gudhi
        does; ``"drop"`` leaves it out.

    Returns
    -------
    diagram : (k, 2) ndarray of float64
        Rows (birth, death).  Every sample that is a birth owns one point, its class's;
        with augmentation every other sample owns its diagonal point.  The rows are in
        the order of their owning samples along the signal, a fixed order that costs
        no sort (sort the rows, e.g. ``d[np.lexsort((d[:, 1], d[:, 0]))]``, to compare
        diagrams as multisets).  Without augmentation :math:`k` is the number of
        finite points, each with death > birth, plus 1 for the essential point under
        ``"max"`` and ``"inf"``.  With augmentation :math:`k = n` under ``"max"`` and
        ``"inf"`` (row :math:`i` is then owned by sample :math:`i`; the global maximum
        sample owns its diagonal point, and under ``"max"`` it is also the death of the
        essential class) and :math:`k = n - 1` under ``"drop"``.

    Raises
    ------
    ValueError
        If ``values`` is not 1-D, is empty or holds NaN or inf, or if ``essential`` is
        not one of the modes.
    TypeError
        If ``values`` does not hold real numbers or ``augmented`` is not a bool.

    See Also
    --------
    sublevel_diagrams : the same for many signals at once.

    Notes
    -----
    **Ties.**  The paper assumes distinct values and breaks ties "by a small
    deformation".  We order the samples by value, then index (sample :math:`i` is
    lower than sample :math:`j` if :math:`u_i < u_j`, or :math:`u_i = u_j` and
    :math:`i < j`), which is the elder rule applied to :math:`u_i + \epsilon i` in the
    limit :math:`\epsilon \to 0`.  Births are then the samples lower than both
    neighbours (an end sample: than its one neighbour), deaths the interior samples
    higher than both.  The off-diagonal points do not depend on the tie rule: they are
    those of the interpolated function itself, in which a plateau (a run of equal
    samples) enters a sublevel set all at once.  The index order may create a
    zero-persistence pair :math:`(v, v)` at a plateau (in ``[5, 3, 3, 1, 5]`` the first
    3 is a birth killed by the second 3); such pairs are diagonal points, so they are
    reported only in the augmented diagram, where each is the row of its birth
    sample, the same row every non-birth sample gets.  The augmented diagram as a
    multiset does not depend on the tie rule at all.  The essential point is always
    reported (under ``"max"``), even when it is :math:`(m, m)` for a constant signal.

    **Algorithm.**  A death :math:`u_j` kills the younger of the oldest minima of its
    two *basins*, the stretches on either side of :math:`j` that reach to the nearest
    higher sample: the point is :math:`(\max(\min L_j, \min R_j), u_j)`.  One sweep
    over the alternating minima and maxima, with a stack of basin minima separated
    by strictly decreasing maxima, finds all these pairs in :math:`O(n)` time and
    memory: a maximum that is not lower than the maximum on top of the stack closes
    the top basin pair.  The kernel is compiled with numba; a batch of signals runs
    in one compiled loop.

    **Erratum.**  The paper's Algorithm 1 relabels every member of the younger class
    at each merge, which is quadratic in the worst case (the paper states
    :math:`O(n \log n)`), and its second neighbour test adds :math:`i_k - 1` to the
    neighbour set where :math:`i_k + 1` is meant.  We compute the intended
    (corrected) result, in linear time.

    References
    ----------
    P. Bendich et al., "Topological and Statistical Behavior Classifiers for Tracking
    Applications", section "Persistence Diagrams" and Algorithm 1.

    Examples
    --------
    The ordinary diagram: minima 0 < 1 < 2, maxima 3 < 4 < 5 (the last sample, 5, is the
    global maximum):

    >>> from topotrack.persistence import sublevel_diagram
    >>> sublevel_diagram([0.0, 4.0, 1.0, 3.0, 2.0, 5.0], augmented=False)
    array([[0., 5.],
           [1., 4.],
           [2., 3.]])
    >>> sublevel_diagram([0.0, 4.0, 1.0, 3.0, 2.0, 5.0], augmented=False, essential="inf")
    array([[ 0., inf],
           [ 1.,  4.],
           [ 2.,  3.]])

    Augmented, row i belongs to sample i:

    >>> sublevel_diagram([0.0, 4.0, 1.0, 5.0], augmented=True)
    array([[0., 5.],
           [4., 4.],
           [1., 4.],
           [5., 5.]])

    A plateau gives no off-diagonal point of its own:

    >>> sublevel_diagram([5.0, 3.0, 3.0, 1.0, 5.0], augmented=False)
    array([[1., 5.]])
    >>> sublevel_diagram([5.0, 3.0, 3.0, 1.0, 5.0], augmented=True)
    array([[5., 5.],
           [3., 3.],
           [3., 3.],
           [1., 5.],
           [5., 5.]])
    """
    aug, mode = _check_options(augmented, essential)
    x = _as_signal(values, "values")
    rows, _ = _batch_pairs(x, np.array([0, x.shape[0]], dtype=np.int64), aug, mode)
    return rows


def sublevel_diagrams(batch, *, augmented=True, essential="max", name="batch"):
    r"""0-dimensional sublevel-set persistence diagrams of many signals.

    The same diagram as :func:`sublevel_diagram` for each signal, computed in one
    compiled loop.

    Parameters
    ----------
    batch : (s, n) array-like, or sequence of (n_j,) array-likes
        The signals: the rows of a 2-D array, or 1-D arrays of possibly different
        lengths.  Each signal must satisfy the rules of :func:`sublevel_diagram`.  An
        empty batch (no signals) gives an empty list.
    augmented : bool, default=True
        See :func:`sublevel_diagram`.
    essential : {"max", "inf", "drop"}, default="max"
        See :func:`sublevel_diagram`.
    name : str, default="batch"
        The argument's name in error messages (a caller passes its own, e.g. ``"X"``).

    Returns
    -------
    diagrams : list of (k_j, 2) ndarray of float64
        One diagram per signal, in order, each with the rows and row order of
        :func:`sublevel_diagram`.  The arrays are disjoint views of one buffer.

    Raises
    ------
    ValueError
        If a 2-D ``batch`` has no samples per row or holds NaN or inf, if an array
        ``batch`` is not 2-D, if a signal of a list is invalid (the error names it as
        ``batch[j]``), or if ``essential`` is not one of the modes.
    TypeError
        If ``batch`` or one of its signals does not hold real numbers, or ``augmented``
        is not a bool.

    Examples
    --------
    >>> import numpy as np
    >>> from topotrack.persistence import sublevel_diagrams
    >>> d = sublevel_diagrams(np.array([[0.0, 2.0, 1.0, 3.0], [3.0, 2.0, 1.0, 0.0]]),
    ...                       augmented=False)
    >>> [x.tolist() for x in d]
    [[[0.0, 3.0], [1.0, 2.0]], [[0.0, 3.0]]]
    >>> [len(x) for x in sublevel_diagrams([[1.0], [0.0, 1.0, 0.0]], augmented=True)]
    [1, 3]
    """
    aug, mode = _check_options(augmented, essential)
    if isinstance(batch, np.ndarray):
        flat, offsets = _flatten_array(batch, name)
    else:
        flat, offsets = _flatten_list(batch, name)
    if offsets.shape[0] == 1:
        return []
    rows, counts = _batch_pairs(flat, offsets, aug, mode)
    bounds = np.concatenate(([0], np.cumsum(counts)))
    return [rows[bounds[s] : bounds[s + 1]] for s in range(counts.shape[0])]


def _flatten_array(batch, name):
    if batch.dtype == object or not (
        np.issubdtype(batch.dtype, np.integer) or np.issubdtype(batch.dtype, np.floating)
    ):
        raise TypeError(f"{name} must hold real numbers; got dtype {batch.dtype}")
    if batch.ndim != 2:
        raise ValueError(
            f"{name} must be a 2-D array (one signal per row) or a list of 1-D arrays; "
            f"got an array of shape {batch.shape}"
        )
    n_signals, length = batch.shape
    if n_signals > 0 and length == 0:
        raise ValueError(f"{name} signals must hold at least one sample; got shape {batch.shape}")
    flat = np.ascontiguousarray(batch, dtype=np.float64).reshape(-1)
    _check_finite(flat.reshape(batch.shape), name)
    offsets = np.arange(n_signals + 1, dtype=np.int64) * length
    return flat, offsets


def _flatten_list(batch, name):
    if isinstance(batch, str | bytes) or isinstance(batch, numbers.Number):
        raise TypeError(
            f"{name} must be a 2-D array or a sequence of 1-D arrays; got {type(batch).__name__}"
        )
    try:
        signals = [_as_signal(x, f"{name}[{j}]") for j, x in enumerate(batch)]
    except TypeError as err:
        if f"{name}[" in str(err):
            raise
        raise TypeError(
            f"{name} must be a 2-D array or a sequence of 1-D arrays; got {type(batch).__name__}"
        ) from err
    lengths = np.array([x.shape[0] for x in signals], dtype=np.int64)
    offsets = np.concatenate(([0], np.cumsum(lengths))).astype(np.int64)
    flat = np.concatenate(signals) if signals else np.empty(0)
    return flat, offsets
