r"""Fixed-interval smoothing of a track's filtered history for the behavior window.

The behavior window (:mod:`~topotrack.tracking.behavior_term`) looks back ``window``
seconds, so every estimate in it may use all of the window's measurements, later ones
included; the tracker's own kinematics stay causal. Only the filtered moments are
needed, never the measurements themselves.

**Rauch-Tung-Striebel.** Given a track's filtered moments :math:`(\hat x_{k|k}, P_{k|k})`
at times :math:`t_0 < \dots < t_{w-1}` and a motion model :math:`x_{k+1} = F_k x_k + w_k`,
:math:`w_k \sim \mathcal N(0, Q_k)`, with :math:`F_k = F(t_{k+1} - t_k)`
(``motion.transition``) and :math:`Q_k = Q(t_{k+1} - t_k)` (``motion.covariance``), the
recursion of Rauch, Tung and Striebel (1965; Bar-Shalom, Li and Kirubarajan 2001,
sec. 8.6) runs backwards from :math:`\hat x_{w-1|w-1}`:

.. math::

    \hat x_{k+1|k} = F_k \hat x_{k|k}, \qquad
    P_{k+1|k} = F_k P_{k|k} F_k^T + Q_k, \qquad
    C_k = P_{k|k} F_k^T P_{k+1|k}^{-1},

    \hat x_{k|w-1} = \hat x_{k|k} + C_k \left(\hat x_{k+1|w-1} - \hat x_{k+1|k}\right), \qquad
    P_{k|w-1} = P_{k|k} + C_k \left(P_{k+1|w-1} - P_{k+1|k}\right) C_k^T.

For a linear-Gaussian filter with that motion model this is :math:`p(x_k \mid z_{0:w-1})`
exactly, and :math:`P_{k|w-1} \preceq P_{k|k}`: smoothing never loses information. The
step at :math:`k` reads only the filtered moments from :math:`k` on, so smoothing the last
``window`` seconds of a history gives there the same estimates as smoothing all of it.

**Smoothing under another motion model** (``filter_motion``). The tracker's
:class:`~topotrack.tracking.damped.DampedVelocity` pulls an unobserved velocity to 0, so
its filtered speeds lag low, most of all at the newest estimate, which no smoother can
revise. Each filter step's information beyond its own prediction
:math:`\bar x_k = \tilde F_k \hat x_{k-1|k-1}`,
:math:`\bar P_k = \tilde F_k P_{k-1|k-1} \tilde F_k^T + \tilde Q_k` (the filter's model
:math:`\tilde F, \tilde Q`) is

.. math::

    \Lambda_k = P_{k|k}^{-1} - \bar P_k^{-1}, \qquad
    \eta_k = P_{k|k}^{-1} \hat x_{k|k} - \bar P_k^{-1} \bar x_k,

which is :math:`H^T R^{-1} H` and :math:`H^T R^{-1} z` for a linear update :math:`z = Hx + v`,
:math:`v \sim \mathcal N(0, R)` (:func:`measurement_information`). The window is filtered
again under ``motion`` :math:`(F, Q)` from :math:`(\hat x_{0|0}, P_{0|0})` with that
information,

.. math::

    P'_{k|k} = \left((F_k P'_{k-1|k-1} F_k^T + Q_k)^{-1} + \Lambda_k\right)^{-1}, \qquad
    \hat x'_{k|k} = P'_{k|k} \left((F_k P'_{k-1|k-1} F_k^T + Q_k)^{-1}
                    F_k \hat x'_{k-1|k-1} + \eta_k\right),

and then smoothed by the recursion above under ``motion``. For a linear-Gaussian filter
this is exactly the filter and smoother that ``motion`` would have run on the same
measurements (from the same first estimate). The tracker's filter is not quite that:
angle updates are Gauss-Newton (an iterated EKF, whose :math:`\Lambda_k, \eta_k` are those
of the last linearization), and with a stopped mode each scan's estimate is the merge of
two interacting modes into one Gaussian (:mod:`~topotrack.tracking.stopped`), which can
widen the posterior beyond the
moving mode's prediction, so that :math:`\Lambda_k` is indefinite (such steps still
carry information, e.g. that a car stands). A step whose
:math:`\Lambda_k + 10^{-9} \max_i |(\Lambda_k)_{ii}|\, I` has a Cholesky factor is kept as
it is; otherwise, with
:math:`\Lambda_k = V \operatorname{diag}(\lambda) V^T`, it keeps the directions in which it
added information, :math:`V_+` (eigenvalues above :math:`10^{-9} \max_i |\lambda_i|`):
:math:`\Lambda_k^+ = V_+ \operatorname{diag}(\lambda_+) V_+^T` and
:math:`\eta_k^+ = V_+ V_+^T \eta_k` (the same pseudo-measurement
:math:`\Lambda_k^{+} y = \eta_k^+` restricted to those directions). These are our
choices; the paper does not smooth (its behavior term reads "the track's" speed).

**Measured** (``python benchmarks/behavior_speeds.py``: 30 intersection trials per noise
level from seed 5000, the kinematic tracker's final tracks, 10 s windows every 5 s, each
window against the true speed of the car of most of its detections). Speed error RMS / bias
(m/s) at 50 / 300 / 600 microradians: filtered 1.75 / -0.90, 3.13 / -2.13, 4.26 / -3.14;
smoothed with the tracker's :class:`~topotrack.tracking.damped.DampedVelocity` 0.68 / -0.01,
1.34 / -0.07, 2.15 / -0.30, but its newest estimate is the filtered one (bias -0.81 / -2.05
/ -3.05: every window ends in a false dip); re-filtered and smoothed under
:class:`~topotrack.tracking.ConstantVelocity` (``noise_intensity=5``) 0.56 / +0.03,
1.06 / +0.04, 1.85 / -0.10, newest estimate +0.09 / +0.13 / -0.01. The damped model keeps a
standing car's speed nearer 0 (RMS 1.13 against 1.32 m/s below 0.5 m/s at 300
microradians).

:func:`history_moments` reads a :class:`~topotrack.tracking.TrackNode` chain;
:func:`smooth` smooths one history (any time steps); :func:`smooth_batch` many
histories of equal length at one step at once (the tracker scores many children per
scan); :func:`smooth_nodes` the histories of many track nodes, batched where it can. The
behavior window's speeds are :func:`~topotrack.tracking.behavior_term.track_speeds` of
the smoothed means.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from topotrack._validation import ParameterError, check_array, check_bool, check_increasing

from . import srif

__all__ = [
    "History",
    "SmoothedHistory",
    "history_moments",
    "measurement_information",
    "smooth",
    "smooth_batch",
    "smooth_node_windows",
    "smooth_nodes",
]

_RANK_TOL = 1e-9
"""Eigenvalues of a step's information below this times its largest modulus count as 0."""


class _HistoryFields(NamedTuple):
    times: np.ndarray
    means: np.ndarray
    covariances: np.ndarray


class History(_HistoryFields):
    """A track's filtered moments over a window, oldest first.

    Built by a caller, the fields are checked (finite, ``times`` strictly increasing, the
    shapes below); this module builds its own with ``History._make`` (already checked).

    Attributes
    ----------
    times : (w,) array
        Seconds, increasing.
    means : (w, 4) array
        :math:`\\hat x_{k|k} = (p_x, p_y, v_x, v_y)`.
    covariances : (w, 4, 4) array
        :math:`P_{k|k}`.
    """

    __slots__ = ()

    def __new__(cls, times, means, covariances):
        times = check_increasing(times, "times")
        means = check_array(means, "means", shape=(times.size, None))
        covariances = _check_covariances(covariances, means)
        return super().__new__(cls, times, means, covariances)


class _SmoothedFields(NamedTuple):
    means: np.ndarray
    covariances: np.ndarray


class SmoothedHistory(_SmoothedFields):
    """Smoothed moments of one or many histories.

    Built by a caller, the fields are checked (finite, the shapes below); this module
    builds its own with ``SmoothedHistory._make``.

    Attributes
    ----------
    means : (..., w, n) array
        :math:`\\hat x_{k|w-1}`.
    covariances : (..., w, n, n) array
        :math:`P_{k|w-1}`.
    """

    __slots__ = ()

    def __new__(cls, means, covariances):
        means = check_array(means, "means")
        if means.ndim < 2:
            raise ParameterError(f"means must be (..., w, n), got shape {means.shape}")
        return super().__new__(cls, means, _check_covariances(covariances, means))


def _check_covariances(covariances, means):
    covariances = check_array(covariances, "covariances")
    if covariances.shape != means.shape + means.shape[-1:]:
        want = means.shape + means.shape[-1:]
        raise ParameterError(f"covariances must have shape {want} (one (n, n) matrix per "
                             f"mean), got shape {covariances.shape}")  # fmt: skip
    return covariances


# ----------------------------------------------------------------- input
def history_moments(node, window):
    """The filtered moments of a :class:`~topotrack.tracking.TrackNode` chain's last ``window`` s.

    Follows ``node.parent`` back while a node's time is within ``window`` seconds of
    ``node.time`` (the nodes :meth:`~topotrack.tracking.TrackNode.history` returns) and reads
    each node's ``time``, ``mean`` and ``covariance`` (for a node without one, its
    ``info.covariance``, computed in one batch where the state does not hold it yet, by
    :func:`~topotrack.tracking.srif.stacked_covariances`, which keeps them on the states).

    Parameters
    ----------
    node : TrackNode
        The newest node of the track.
    window : float
        Seconds, >= 0.

    Returns
    -------
    History
        ``(times (w,), means (w, 4), covariances (w, 4, 4))``, oldest first.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> from topotrack.tracking import from_moments
    >>> a = NS(time=0.0, mean=np.zeros(4), info=from_moments(np.zeros(4), np.eye(4)), parent=None)
    >>> b = NS(time=0.5, mean=np.ones(4), info=from_moments(np.ones(4), 2 * np.eye(4)), parent=a)
    >>> h = history_moments(b, 1.0)
    >>> h.times.tolist(), h.means[:, 0].tolist(), h.covariances[:, 0, 0].round(12).tolist()
    ([0.0, 0.5], [0.0, 1.0], [1.0, 2.0])
    >>> history_moments(b, 0.2).times.tolist()
    [0.5]
    """
    if isinstance(window, bool) or not isinstance(window, (int, float, np.number)) \
            or not np.isfinite(window) or window < 0:
        raise ValueError(f"window must be a finite number >= 0 seconds, got {window!r}")
    for attr in ("time", "mean", "info", "parent"):
        if not hasattr(node, attr):
            raise TypeError(
                f"node must be a TrackNode (time, mean, info, parent), got "
                f"{type(node).__name__} without {attr!r}"
            )
    chain = []
    t_end = float(node.time)
    while node is not None and node.time >= t_end - window - 1e-9:
        chain.append(node)
        node = node.parent
    chain.reverse()
    times = np.array([nd.time for nd in chain], dtype=float)
    means = np.array([nd.mean for nd in chain], dtype=float)
    try:  # a TrackNode keeps its covariance
        covs = np.array([nd.covariance for nd in chain], dtype=float)
    except AttributeError:  # a node built by hand: from its information pair
        covs = srif.stacked_covariances([nd.info for nd in chain])
    return History._make((times, means, covs))


def _check_moments(means, covariances, batched):
    """``means`` ([m,] w, n) and ``covariances`` ([m,] w, n, n) as float arrays, checked."""
    # real numbers (a str, bool or object array is refused, not cast); finite below
    means = check_array(means, "means", allow_nan=True, allow_inf=True)
    covs = check_array(covariances, "covariances", allow_nan=True, allow_inf=True)
    ndim = 3 if batched else 2
    if means.ndim != ndim or means.shape[-2] < 1 or means.shape[-1] < 1:
        shape = "(m, w, n)" if batched else "(w, n)"
        raise ValueError(f"means must have shape {shape} with w, n >= 1, got {means.shape}")
    n = means.shape[-1]
    if covs.shape != means.shape + (n,):
        raise ValueError(
            f"covariances must have shape {means.shape + (n,)} for means of shape "
            f"{means.shape}, got {covs.shape}"
        )
    if not (np.all(np.isfinite(means)) and np.all(np.isfinite(covs))):
        raise ValueError("means and covariances must be finite, got NaN or inf")
    scale = np.max(np.abs(covs), axis=(-1, -2), keepdims=True)
    if np.any(np.abs(covs - np.swapaxes(covs, -1, -2)) > 1e-8 * scale + 1e-300):
        raise ValueError("covariances must be symmetric")
    return means, covs


def _check_motion(motion, n, name="motion"):
    for attr in ("transition", "covariance"):
        if not callable(getattr(motion, attr, None)):
            raise TypeError(
                f"{name} must have transition(dt) and covariance(dt) (a ConstantVelocity or "
                f"DampedVelocity), got {type(motion).__name__}"
            )
    shapes = np.shape(motion.transition(0.0)), np.shape(motion.covariance(0.0))
    if shapes != ((n, n), (n, n)):
        raise ValueError(
            f"{name} must act on the {n}-dimensional state of the means, its transition and "
            f"covariance have shapes {shapes[0]} and {shapes[1]}"
        )


def _step_matrices(motion, dts, n):
    """``F`` and ``Q`` (len(dts), n, n) of ``motion`` for the steps ``dts``."""
    dts = np.asarray(dts, dtype=float)
    if dts.size and np.all(dts == dts[0]):  # one step: the matrices once
        F = np.repeat(np.asarray(motion.transition(dts[0]), dtype=float)[None], dts.size, axis=0)
        Q = np.repeat(np.asarray(motion.covariance(dts[0]), dtype=float)[None], dts.size, axis=0)
        return F, Q
    F = np.array([motion.transition(dt) for dt in dts], dtype=float).reshape(len(dts), n, n)
    Q = np.array([motion.covariance(dt) for dt in dts], dtype=float).reshape(len(dts), n, n)
    return F, Q


def _check_times(times, w):
    times = check_array(times, "times", allow_nan=True, allow_inf=True)
    if times.shape != (w,):
        raise ValueError(f"times must have shape ({w},) for {w} estimates, got {times.shape}")
    if not np.all(np.isfinite(times)) or np.any(np.diff(times) <= 0):
        raise ValueError(f"times must be finite and strictly increasing, got {times!r}")
    return times


def _check_dt(dt):
    if isinstance(dt, bool) or not isinstance(dt, (int, float, np.number)) \
            or not np.isfinite(dt) or dt <= 0:
        raise ValueError(f"dt must be a finite number > 0 seconds, got {dt!r}")
    return float(dt)


# ------------------------------------------------------------------ math
# Compiled loops over stacks of small matrices (one call per stack): NumPy's batched
# inv / solve spend most of their time on per-call overhead at 4 states and ~21 steps.


@njit(cache=True)
def _cholesky_inverse(A, out, L, Li):
    """``out`` = :math:`A^{-1}` of a symmetric positive definite ``A`` (n, n); False if not.

    ``L`` and ``Li`` (n, n) are scratch space (the factor and its inverse).
    """
    n = A.shape[0]
    L[:] = 0.0
    for j in range(n):
        d = A[j, j]
        for k in range(j):
            d -= L[j, k] * L[j, k]
        if not d > 0.0:
            return False
        L[j, j] = np.sqrt(d)
        for i in range(j + 1, n):
            s = A[i, j]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            L[i, j] = s / L[j, j]
    Li[:] = 0.0  # L^{-1}, lower triangular
    for j in range(n):
        Li[j, j] = 1.0 / L[j, j]
        for i in range(j + 1, n):
            s = 0.0
            for k in range(j, i):
                s -= L[i, k] * Li[k, j]
            Li[i, j] = s / L[i, i]
    for i in range(n):  # A^{-1} = L^{-T} L^{-1}
        for j in range(i + 1):
            s = 0.0
            for k in range(i, n):
                s += Li[k, i] * Li[k, j]
            out[i, j] = s
            out[j, i] = s
    return True


@njit(cache=True)
def _predict_one(F, Q, x, P, x_out, P_out, FP):
    """``x_out`` = :math:`F x`, ``P_out`` = :math:`F P F^T + Q` (symmetric), ``FP`` = :math:`FP`."""
    n = x.shape[0]
    for i in range(n):
        s = 0.0
        for j in range(n):
            s += F[i, j] * x[j]
        x_out[i] = s
        for j in range(n):
            s = 0.0
            for k in range(n):
                s += F[i, k] * P[k, j]
            FP[i, j] = s
    for i in range(n):
        for j in range(i + 1):
            s = Q[i, j]
            for k in range(n):
                s += FP[i, k] * F[j, k]
            P_out[i, j] = s
            P_out[j, i] = s


@njit(cache=True)
def _information_kernel(x, P, F, Q, info, eta):
    """:math:`(\\Lambda_k, \\eta_k)` of each row (the module); -1, or the first step that failed."""
    m, w, n = x.shape
    L, Li = np.empty((n, n)), np.empty((n, n))
    x_bar, P_bar, FP = np.empty(n), np.empty((n, n)), np.empty((n, n))
    Y_bar, Y_post = np.empty((n, n)), np.empty((n, n))
    for i in range(m):
        for k in range(1, w):
            _predict_one(F[k - 1], Q[k - 1], x[i, k - 1], P[i, k - 1], x_bar, P_bar, FP)
            if not (_cholesky_inverse(P_bar, Y_bar, L, Li)
                    and _cholesky_inverse(P[i, k], Y_post, L, Li)):
                return k
            for a in range(n):
                s = 0.0
                for b in range(n):
                    info[i, k - 1, a, b] = Y_post[a, b] - Y_bar[a, b]
                    s += Y_post[a, b] * x[i, k, b] - Y_bar[a, b] * x_bar[b]
                eta[i, k - 1, a] = s
    return -1


@njit(cache=True)
def _positive_part_kernel(info, eta, tol):
    """In place, :math:`(\\Lambda^+, \\eta^+)` of the steps whose information is indefinite."""
    m, w1, n = eta.shape
    L, Li = np.empty((n, n)), np.empty((n, n))
    shifted, scratch = np.empty((n, n)), np.empty((n, n))
    for i in range(m):
        for k in range(w1):
            top = 0.0
            for a in range(n):
                top = max(top, abs(info[i, k, a, a]))
            shifted[:] = info[i, k]
            for a in range(n):
                shifted[a, a] += tol * top + 1e-300
            if _cholesky_inverse(shifted, scratch, L, Li):  # positive semi-definite to within tol
                continue
            lam, V = np.linalg.eigh(info[i, k])
            keep = lam > tol * np.max(np.abs(lam))
            c = V.T @ eta[i, k]
            for a in range(n):
                e = 0.0
                for j in range(n):
                    if keep[j]:
                        e += V[a, j] * c[j]
                eta[i, k, a] = e
                for b in range(a + 1):
                    s = 0.0
                    for j in range(n):
                        if keep[j]:
                            s += V[a, j] * lam[j] * V[b, j]
                    info[i, k, a, b] = s
                    info[i, k, b, a] = s


@njit(cache=True)
def _refilter_kernel(x, P, info, eta, F, Q, xf, Pf):
    """Forward information filter under (F, Q) from each row's first estimate (the module)."""
    m, w, n = x.shape
    L, Li = np.empty((n, n)), np.empty((n, n))
    x_bar, P_bar, FP = np.empty(n), np.empty((n, n)), np.empty((n, n))
    Y_bar, Y, Pk = np.empty((n, n)), np.empty((n, n)), np.empty((n, n))
    y = np.empty(n)
    for i in range(m):
        xf[i, 0] = x[i, 0]
        Pf[i, 0] = P[i, 0]
        for k in range(1, w):
            _predict_one(F[k - 1], Q[k - 1], xf[i, k - 1], Pf[i, k - 1], x_bar, P_bar, FP)
            if not _cholesky_inverse(P_bar, Y_bar, L, Li):
                return k
            for a in range(n):
                s = eta[i, k - 1, a]
                for b in range(n):
                    Y[a, b] = Y_bar[a, b] + info[i, k - 1, a, b]
                    s += Y_bar[a, b] * x_bar[b]
                y[a] = s
            if not _cholesky_inverse(Y, Pk, L, Li):
                return k
            for a in range(n):
                s = 0.0
                for b in range(n):
                    Pf[i, k, a, b] = Pk[a, b]
                    s += Pk[a, b] * y[b]
                xf[i, k, a] = s
    return -1


@njit(cache=True)
def _rts_kernel(x, P, F, Q, xs, Ps):
    """The backward recursion (the module) over each row; -1, or the first step that failed."""
    m, w, n = x.shape
    L, Li = np.empty((n, n)), np.empty((n, n))
    x_pred, P_pred, FP = np.empty(n), np.empty((n, n)), np.empty((n, n))
    P_inv, C, D, CD = np.empty((n, n)), np.empty((n, n)), np.empty((n, n)), np.empty((n, n))
    d = np.empty(n)
    for i in range(m):
        xs[i, w - 1] = x[i, w - 1]
        Ps[i, w - 1] = P[i, w - 1]
        for k in range(w - 2, -1, -1):
            _predict_one(F[k], Q[k], x[i, k], P[i, k], x_pred, P_pred, FP)
            if not _cholesky_inverse(P_pred, P_inv, L, Li):
                return k
            for a in range(n):  # C = (F P)^T P_pred^{-1} = P F^T P_pred^{-1}
                for b in range(n):
                    s = 0.0
                    for j in range(n):
                        s += FP[j, a] * P_inv[j, b]
                    C[a, b] = s
                d[a] = xs[i, k + 1, a] - x_pred[a]
                for b in range(n):
                    D[a, b] = Ps[i, k + 1, a, b] - P_pred[a, b]
            for a in range(n):
                s = x[i, k, a]
                for b in range(n):
                    s += C[a, b] * d[b]
                    t = 0.0
                    for j in range(n):
                        t += C[a, j] * D[j, b]
                    CD[a, b] = t
                xs[i, k, a] = s
            for a in range(n):  # P + C D C^T, symmetric
                for b in range(a + 1):
                    s = P[i, k, a, b]
                    for j in range(n):
                        s += CD[a, j] * C[b, j]
                    Ps[i, k, a, b] = s
                    Ps[i, k, b, a] = s
    return -1


def _information(means, covs, F, Q):
    """:math:`(\\Lambda_k, \\eta_k)` (m, w-1, n, n), (m, w-1, n) of moments (m, w, n), checked."""
    m, w, n = means.shape
    info, eta = np.empty((m, w - 1, n, n)), np.empty((m, w - 1, n))
    k = _information_kernel(means, covs, F, Q, info, eta)
    if k >= 0:
        raise ValueError(
            f"the covariance of estimate {k} or its prediction from estimate {k - 1} is not "
            "positive definite"
        )
    return info, eta


def _smooth(means, covs, motion, filter_motion, dts):
    """Both steps of the module on moments (m, w, n), (m, w, n, n) at steps ``dts`` (w-1,)."""
    means, covs = np.ascontiguousarray(means), np.ascontiguousarray(covs)
    n = means.shape[-1]
    F, Q = _step_matrices(motion, dts, n)
    if filter_motion is not None:
        info, eta = _information(means, covs, *_step_matrices(filter_motion, dts, n))
        _positive_part_kernel(info, eta, _RANK_TOL)
        xf, Pf = np.empty_like(means), np.empty_like(covs)
        k = _refilter_kernel(means, covs, info, eta, F, Q, xf, Pf)
        if k >= 0:
            raise ValueError(
                f"re-filtering under motion, the prediction or the update of estimate {k} is "
                "not positive definite"
            )
        means, covs = xf, Pf
    xs, Ps = np.empty_like(means), np.empty_like(covs)
    k = _rts_kernel(means, covs, F, Q, xs, Ps)
    if k >= 0:
        raise ValueError(
            f"the predicted covariance from estimate {k} to {k + 1} is not positive definite: "
            "the covariances and the motion model's process noise must not both be singular"
        )
    return SmoothedHistory._make((xs, Ps))


# ------------------------------------------------------------------ API
def measurement_information(times, means, covariances, filter_motion):
    r""":math:`(\Lambda_k, \eta_k)`, the information each filter step added to its prediction.

    .. math::

        \Lambda_k = P_{k|k}^{-1} - \bar P_k^{-1}, \qquad
        \eta_k = P_{k|k}^{-1} \hat x_{k|k} - \bar P_k^{-1} \bar x_k, \qquad
        k = 1, \dots, w - 1,

    with :math:`(\bar x_k, \bar P_k)` the prediction of :math:`(\hat x_{k-1|k-1},
    P_{k-1|k-1})` by ``filter_motion`` (see the module). Not projected: a merge of two
    modes can make :math:`\Lambda_k` indefinite.

    Parameters
    ----------
    times : (w,) array
        Seconds, strictly increasing.
    means : (w, n) array
    covariances : (w, n, n) array
    filter_motion : ConstantVelocity or DampedVelocity
        The motion model the moments were filtered with.

    Returns
    -------
    info : (w - 1, n, n) array
    eta : (w - 1, n) array

    Examples
    --------
    A position measured with variance 1/4 (information 4) after a prediction:

    >>> from topotrack.tracking import ConstantVelocity
    >>> cv = ConstantVelocity(noise_intensity=1.0)
    >>> P0 = np.eye(4); Pbar = cv.transition(1.0) @ P0 @ cv.transition(1.0).T + cv.covariance(1.0)
    >>> H = np.eye(4)[:1]; P1 = np.linalg.inv(np.linalg.inv(Pbar) + 4.0 * H.T @ H)
    >>> x1 = P1 @ (4.0 * H.T @ [3.0])  # the prior mean is 0
    >>> info, eta = measurement_information([0.0, 1.0], [np.zeros(4), x1], [P0, P1], cv)
    >>> np.round(info[0], 9)[0].tolist(), np.round(eta[0], 9).tolist()[:2]
    ([4.0, 0.0, 0.0, 0.0], [12.0, 0.0])
    """
    means, covs = _check_moments(means, covariances, batched=False)
    w, n = means.shape
    times = _check_times(times, w)
    _check_motion(filter_motion, n, "filter_motion")
    info, eta = _information(np.ascontiguousarray(means[None]), np.ascontiguousarray(covs[None]),
                             *_step_matrices(filter_motion, np.diff(times), n))
    return info[0], eta[0]


def smooth(times, means, covariances, motion, *, filter_motion=None):
    r"""Smoothed moments of one filtered history (see the module).

    Parameters
    ----------
    times : (w,) array
        Seconds, strictly increasing (any steps).
    means : (w, n) array
        Filtered means :math:`\hat x_{k|k}`.
    covariances : (w, n, n) array
        Filtered covariances :math:`P_{k|k}`, symmetric positive definite.
    motion : ConstantVelocity or DampedVelocity
        The smoother's motion model: anything with ``transition(dt)`` :math:`F` and
        ``covariance(dt)`` :math:`Q`, (n, n).
    filter_motion : ConstantVelocity or DampedVelocity, optional
        The motion model the moments were filtered with, if not ``motion``: the window
        is then filtered again under ``motion`` from the information of each step
        (see the module) before the Rauch-Tung-Striebel recursion.

    Returns
    -------
    SmoothedHistory
        ``means`` (w, n) :math:`\hat x_{k|w-1}` and ``covariances`` (w, n, n)
        :math:`P_{k|w-1}`; without ``filter_motion`` the last row is the filtered one.

    Raises
    ------
    ValueError
        If the shapes do not match, a value is not finite, ``times`` is not strictly
        increasing, the covariances are not symmetric or a covariance is singular.
    TypeError
        If ``motion`` or ``filter_motion`` lacks ``transition`` or ``covariance``.

    Examples
    --------
    Two estimates 1 s apart under constant velocity: the second (a velocity of 2 m/s,
    known exactly) corrects the first's unknown velocity.

    >>> from topotrack.tracking import ConstantVelocity
    >>> P0 = np.diag([1e-6, 1e-6, 100.0, 100.0])
    >>> P1 = np.diag([1e-6, 1e-6, 1e-6, 1e-6])
    >>> s = smooth([0.0, 1.0], [[0, 0, 0, 0], [2, 0, 2, 0]], [P0, P1],
    ...            ConstantVelocity(noise_intensity=1e-6))
    >>> np.round(s.means, 3)
    array([[0., 0., 2., 0.],
           [2., 0., 2., 0.]])
    """
    means, covs = _check_moments(means, covariances, batched=False)
    w, n = means.shape
    times = _check_times(times, w)
    _check_motion(motion, n)
    if filter_motion is not None:
        _check_motion(filter_motion, n, "filter_motion")
    s = _smooth(means[None], covs[None], motion, filter_motion, np.diff(times))
    return SmoothedHistory._make((s.means[0], s.covariances[0]))


def smooth_batch(dt, means, covariances, motion, *, filter_motion=None):
    r"""Smoothed moments of many histories of equal length at one step, all at once.

    The same recursions as :func:`smooth` over all rows at once, with the motion
    models' matrices computed once for the step ``dt``: row :math:`i` equals
    ``smooth(t0 + dt * arange(w), means[i], covariances[i], motion,
    filter_motion=filter_motion)``.

    Parameters
    ----------
    dt : float
        Seconds between consecutive estimates, > 0.
    means : (m, w, n) array
    covariances : (m, w, n, n) array
    motion : ConstantVelocity or DampedVelocity
    filter_motion : ConstantVelocity or DampedVelocity, optional
        As for :func:`smooth`.

    Returns
    -------
    SmoothedHistory
        ``means`` (m, w, n) and ``covariances`` (m, w, n, n).

    Examples
    --------
    >>> from topotrack.tracking import ConstantVelocity, DampedVelocity
    >>> x = np.zeros((3, 5, 4)); P = np.broadcast_to(np.eye(4), (3, 5, 4, 4))
    >>> s = smooth_batch(0.5, x, P, ConstantVelocity(noise_intensity=5.0),
    ...                  filter_motion=DampedVelocity())
    >>> s.means.shape, s.covariances.shape
    ((3, 5, 4), (3, 5, 4, 4))
    """
    dt = _check_dt(dt)
    means, covs = _check_moments(means, covariances, batched=True)
    n = means.shape[-1]
    _check_motion(motion, n)
    if filter_motion is not None:
        _check_motion(filter_motion, n, "filter_motion")
    return _smooth(means, covs, motion, filter_motion, np.full(means.shape[1] - 1, dt))


def smooth_nodes(nodes, window, motion, *, filter_motion=None, check=True):
    r"""The smoothed last ``window`` seconds of each of many track nodes.

    :func:`history_moments` of each node, then :func:`smooth_batch` over the histories
    of equal length and equal steps (the usual case: one node per scan), :func:`smooth`
    for any other.

    Parameters
    ----------
    nodes : sequence of TrackNode
    window : float
        Seconds, >= 0.
    motion, filter_motion
        As for :func:`smooth`.
    check : bool, default=True
        Check the motion models and the histories' moments; ``False`` for the tracker's own
        nodes, whose moments its filter made (the behavior term's windows, every few seconds
        for every child of a scan).

    Returns
    -------
    list of (History, SmoothedHistory)
        Per node, its filtered window and the smoothed one.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> from topotrack.tracking import ConstantVelocity, from_moments
    >>> node = None
    >>> for k in range(4):
    ...     x = np.array([2.0 * k, 0.0, 2.0, 0.0])
    ...     node = NS(time=0.5 * k, mean=x, info=from_moments(x, np.eye(4)), parent=node)
    >>> [(h.times.size, s.means.shape) for h, s in smooth_nodes([node, node.parent], 1.0,
    ...                                                          ConstantVelocity())]
    [(3, (3, 4)), (3, (3, 4))]
    """
    check = check_bool(check, "check")
    if isinstance(nodes, (str, bytes)) or not hasattr(nodes, "__iter__"):
        raise ParameterError(f"nodes must be a sequence of TrackNode, got {type(nodes).__name__} "
                             f"{nodes!r:.60}")  # fmt: skip
    if check:
        _check_motion(motion, 4)
        if filter_motion is not None:
            _check_motion(filter_motion, 4, "filter_motion")
    histories = [history_moments(nd, window) for nd in nodes]
    out = [None] * len(histories)
    groups = {}
    for i, h in enumerate(histories):
        steps = np.diff(h.times)
        if steps.size and np.ptp(steps) <= 1e-9 * max(1.0, steps[0]):
            key = (h.times.size, round(float(steps[0]), 9))
            groups.setdefault(key, (float(steps[0]), []))[1].append(i)
        else:
            out[i] = (h, smooth(h.times, h.means, h.covariances, motion,
                                filter_motion=filter_motion))
    for dt, rows in groups.values():
        means = np.stack([histories[i].means for i in rows])
        covs = np.stack([histories[i].covariances for i in rows])
        if check:
            s = smooth_batch(dt, means, covs, motion, filter_motion=filter_motion)
        else:
            s = _smooth(means, covs, motion, filter_motion, np.full(means.shape[1] - 1, dt))
        for j, i in enumerate(rows):
            out[i] = (histories[i], SmoothedHistory._make((s.means[j], s.covariances[j])))
    return out


def smooth_node_windows(nodes, window, motion, *, filter_motion=None):
    r"""Smoothed speeds' windows of many of the tracker's own nodes, gathered block by block.

    The fast form of :func:`smooth_nodes` for :class:`~topotrack.tracking.TrackNode` s that
    store their state in their scan's :class:`~topotrack.tracking.hypotheses.NodeBlock`:
    the windows of nodes at the same times (the children of one scan) are read from the
    scans' blocks with one indexing per scan and smoothed as one stack (the same recursions
    and numbers as :func:`smooth_nodes`; unchecked: the moments are the filter's).

    Returns
    -------
    list of (times (w,), means (w, 4))
        Per node, its window's times and smoothed means.
    """
    groups = {}
    for i, node in enumerate(nodes):
        t_end = node.time
        chain, times = [], []
        nd = node
        while nd is not None and nd.time >= t_end - window - 1e-9:
            chain.append(nd)
            times.append(nd.time)
            nd = nd.parent
        groups.setdefault(tuple(reversed(times)), []).append((i, chain[::-1]))
    out = [None] * len(nodes)
    for key, members in groups.items():
        times = np.array(key, dtype=float)
        w, m = len(key), len(members)
        means, covs = np.empty((m, w, 4)), np.empty((m, w, 4, 4))
        for p in range(w):  # every member's node at one scan: that scan's blocks
            by_block = {}
            for q, (_, chain) in enumerate(members):
                nd = chain[p]
                g = by_block.get(id(nd.block))
                if g is None:
                    g = by_block[id(nd.block)] = (nd.block, [], [])
                g[1].append(q)
                g[2].append(nd.row)
            for block, at, rows in by_block.values():
                means[at, p] = block.mean[rows]
                covs[at, p] = block.cov[rows]
        steps = np.diff(times)
        if steps.size and np.ptp(steps) <= 1e-9 * max(1.0, steps[0]):
            steps = np.full(w - 1, float(steps[0]))
        s = _smooth(means, covs, motion, filter_motion, steps)
        for q, (i, _) in enumerate(members):
            out[i] = (times, s.means[q])
    return out
