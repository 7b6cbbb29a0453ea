r"""Square Root Information Filter (SRIF).

The estimate is held as an information pair :math:`(R, z)` with :math:`R` upper
triangular and :math:`R x = z + v`, :math:`v \sim \mathcal N(0, I)`; hence the
state estimate is :math:`\hat x = R^{-1} z` and its covariance
:math:`P = R^{-1} R^{-T}`. Time and measurement updates are orthogonal (QR,
Householder) transformations of stacked whitened equations (Bierman 1977;
Bierman 1990, cited by the paper in "The Tracker").
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.linalg import cholesky

from topotrack._validation import (
    ParameterError,
    check_array,
    check_integer,
    check_real,
    check_spd,
    check_triangular,
)

from . import _kernels

__all__ = [
    "InformationState",
    "from_moments",
    "predict",
    "predict_batch",
    "predict_batch_factored",
    "predict_factors",
    "stacked_covariances",
    "update",
    "update_nonlinear",
    "update_nonlinear_batch",
]

_LOG_2PI = float(np.log(2.0 * np.pi))


@dataclass(frozen=True, eq=False)
class InformationState:
    """A square-root information pair: ``R`` (n, n) upper triangular, ``z`` (n,).

    Examples
    --------
    >>> s = from_moments([1.0, 2.0], [[4.0, 0.0], [0.0, 1.0]])
    >>> s.mean
    array([1., 2.])
    >>> s.covariance
    array([[4., 0.],
           [0., 1.]])
    """

    R: np.ndarray
    z: np.ndarray

    @cached_property
    def mean(self):
        """The state estimate :math:`R^{-1} z`."""
        return np.linalg.solve(self.R, self.z)

    @cached_property
    def covariance(self):
        """The error covariance :math:`R^{-1} R^{-T}`."""
        Rinv = np.linalg.inv(self.R)
        return Rinv @ Rinv.T

    @classmethod
    def with_moments(cls, R, z, mean, covariance=None):
        """A state whose mean (and covariance) a batched step already computed.

        They are kept as :attr:`mean` and :attr:`covariance` instead of being solved again
        (the caller vouches that they belong to ``(R, z)``).
        """
        state = cls(R=R, z=z)
        state.__dict__["mean"] = mean
        if covariance is not None:
            state.__dict__["covariance"] = covariance
        return state


def stacked_covariances(states):
    """Covariances (k, n, n) of InformationStates; known ones reused, the rest in one batch.

    The computed ones are kept on their states, as :attr:`InformationState.covariance`
    keeps its value.
    """
    if isinstance(states, (str, bytes)) or not hasattr(states, "__len__"):
        raise ParameterError(f"states must be a list of InformationState, got "
                             f"{type(states).__name__} {states!r:.60}")  # fmt: skip
    for i, state in enumerate(states):
        if not isinstance(state, InformationState):
            raise ParameterError(f"states must be InformationStates, got "
                                 f"{type(state).__name__} {state!r:.60} at index {i}")
    n = len(states[0].z) if states else 0
    out = np.empty((len(states), n, n))
    todo = []
    for i, state in enumerate(states):
        known = state.__dict__.get("covariance")
        if known is None:
            todo.append(i)
        else:
            out[i] = known
    if todo:
        Rinv = _kernels.inv_upper(np.ascontiguousarray(np.stack([states[i].R for i in todo])))
        out[todo] = Rinv @ np.swapaxes(Rinv, 1, 2)
        for i in todo:
            states[i].__dict__["covariance"] = out[i]
    return out


def _check_state(state, name="state"):
    """``(R, z)`` of an InformationState: ``R`` upper triangular, nonzero diagonal, ``z`` finite."""
    if not isinstance(state, InformationState):
        raise ParameterError(
            f"{name} must be an InformationState, got {type(state).__name__} {state!r:.60}"
        )
    R = check_triangular(state.R, f"{name}.R", ndim=2)
    z = check_array(state.z, f"{name}.z", shape=(R.shape[0],))
    return R, z


def _check_pairs(R, z):
    """A stack of pairs: ``R`` (N, n, n) upper triangular, ``z`` (N, n), all finite."""
    R = check_triangular(R, "R", ndim=3)
    z = check_array(z, "z", ndim=2)
    if z.shape != R.shape[:2]:
        raise ParameterError(f"z must have shape {R.shape[:2]} (one row per R of shape "
                             f"{R.shape}), got shape {z.shape}")  # fmt: skip
    return R, z


def _check_motion(transition, noise_covariance, n=None):
    """``F`` (n, n) finite and ``Q`` (n, n) symmetric positive definite or exactly zero."""
    F = check_array(transition, "transition", ndim=2)
    if F.shape[0] != F.shape[1] or (n is not None and F.shape[0] != n):
        size = F.shape[0] if n is None else n
        raise ParameterError(f"transition must have shape ({size}, {size}), got shape {F.shape}")
    Q = check_array(noise_covariance, "noise_covariance", shape=F.shape)
    if np.any(Q):
        check_spd(Q, "noise_covariance")
    if not np.isfinite(np.linalg.cond(F)) or np.linalg.cond(F) > 1.0 / np.finfo(float).eps:
        raise ParameterError(f"transition must be an invertible matrix, got {F.tolist()!r:.80}")
    return F, Q


def _triangularize(A):
    """Upper-triangular factor of ``A`` by Householder QR, rows signed so the diagonal is >= 0."""
    return _triangularize_batch(np.asarray(A, dtype=float)[None])[0]


def from_moments(mean, covariance):
    """The information pair of a Gaussian with the given ``mean`` (n,) and ``covariance`` (n, n).

    :math:`R` is the inverse of the lower Cholesky factor's transpose:
    :math:`P = L L^T`, :math:`R = L^{-1}` made upper by a QR, :math:`z = R \\hat x`.
    """
    mean = check_array(mean, "mean", ndim=1)
    P = check_array(covariance, "covariance")
    if P.shape != (mean.size, mean.size):
        raise ParameterError(
            f"covariance must have shape ({mean.size}, {mean.size}) for a mean of shape "
            f"{mean.shape}, got shape {P.shape}"
        )
    check_spd(P, "covariance")
    info = np.linalg.inv(P)
    R = cholesky(0.5 * (info + info.T), lower=False)
    return InformationState(R=R, z=R @ mean)


def predict(state, transition, noise_covariance):
    r"""Time update :math:`x_{k+1} = F x_k + w`, :math:`w \sim \mathcal N(0, Q)`.

    With :math:`Q = L_Q L_Q^T` and :math:`R_w = L_Q^{-1}`, the prior equations
    in the unknowns :math:`(w, x_{k+1})` are

    .. math::

        \begin{pmatrix} R_w & 0 \\ -R F^{-1} & R F^{-1} \end{pmatrix}
        \begin{pmatrix} w \\ x_{k+1} \end{pmatrix} =
        \begin{pmatrix} 0 \\ z \end{pmatrix},

    and a QR of the stacked matrix leaves the predicted pair
    :math:`(\bar R, \bar z)` in its lower-right block. A zero :math:`Q`
    (a zero step) reduces to :math:`\bar R = R F^{-1}`.

    Parameters
    ----------
    state : InformationState
        :math:`(R, z)` at time :math:`k`.
    transition : (n, n) array
        :math:`F`, invertible.
    noise_covariance : (n, n) array
        :math:`Q`, symmetric positive definite or exactly zero.
    """
    R, _ = _check_state(state)
    F, Q = _check_motion(transition, noise_covariance, R.shape[0])
    n = state.R.shape[0]
    RFinv = np.linalg.solve(F.T, state.R.T).T
    if not np.any(Q):
        T = _triangularize(np.column_stack([RFinv, state.z]))
        return InformationState(R=T[:n, :n], z=T[:n, n])
    Rw = np.linalg.inv(cholesky(Q, lower=True))
    A = np.zeros((2 * n, 2 * n + 1))
    A[:n, :n] = Rw
    A[n:, :n] = -RFinv
    A[n:, n : 2 * n] = RFinv
    A[n:, 2 * n] = state.z
    T = _triangularize(A)
    return InformationState(R=T[n : 2 * n, n : 2 * n], z=T[n : 2 * n, 2 * n])


def _whitened_update(state, H, y, L):
    """QR of the prior stacked over the whitened measurement rows; returns (posterior, |e|^2)."""
    n = state.R.shape[0]
    # small dense solves: LAPACK gesv beats the per-call overhead of solve_triangular here
    Hw = np.linalg.solve(L, H)
    yw = np.linalg.solve(L, y)
    A = np.vstack(
        [np.column_stack([state.R, state.z]), np.column_stack([Hw, yw])]
    )
    T = _triangularize(A)
    post = InformationState(R=T[:n, :n], z=T[:n, n])
    return post, float(T[n, n] ** 2)


def _log_likelihood(prior, post, L, e2):
    m = L.shape[0]
    return float(
        -0.5 * m * _LOG_2PI
        - np.sum(np.log(np.abs(np.diag(L))))
        - np.sum(np.log(np.abs(np.diag(post.R))))
        + np.sum(np.log(np.abs(np.diag(prior.R))))
        - 0.5 * e2
    )


def _check_measurement(y, L, m_expected=None):
    y = check_array(y, "measurement", ndim=1)
    if m_expected is not None and y.size != m_expected:
        raise ParameterError(
            f"measurement must be a vector of length {m_expected} (the rows of "
            f"measurement_matrix), got shape {y.shape}"
        )
    L = check_array(L, "noise_cholesky")
    if L.shape != (y.size, y.size):
        raise ParameterError(
            f"noise_cholesky must have shape ({y.size}, {y.size}) for a measurement of shape "
            f"{y.shape}, got shape {L.shape}"
        )
    return y, check_triangular(L, "noise_cholesky", lower=True)


def update(state, measurement_matrix, measurement, noise_cholesky):
    r"""Linear measurement update :math:`y = H x + v`, :math:`v \sim \mathcal N(0, L L^T)`.

    The whitened rows :math:`L^{-1} H x = L^{-1} y` are stacked under the
    prior and triangularized,

    .. math::

        Q^T \begin{pmatrix} \bar R & \bar z \\ L^{-1} H & L^{-1} y \end{pmatrix}
        = \begin{pmatrix} \hat R & \hat z \\ 0 & e \end{pmatrix},

    and the measurement log-likelihood :math:`\ln \mathcal N(y; H\bar x, S)`,
    :math:`S = H \bar P H^T + L L^T`, is, in SRIF quantities,

    .. math::

        \ln p(y) = -\tfrac m2 \ln 2\pi - \sum_i \ln|L_{ii}|
                   - \sum_i \ln|\hat R_{ii}| + \sum_i \ln|\bar R_{ii}|
                   - \tfrac12 \lVert e \rVert^2 ,

    since :math:`\det S = \det(L)^2 \det(\hat R)^2 / \det(\bar R)^2` and
    :math:`\lVert e \rVert^2 = \nu^T S^{-1} \nu`. The paper's equation (eq:srif)
    prints :math:`-\tfrac12(e^T e + 2 \log\det R_{k/k} / \log\det R_{k/k-1})`, a
    ratio of log-determinants where their difference belongs (and without the
    noise and :math:`2\pi` constants, which matter when comparing with the
    false-alarm density); we use the difference.

    Parameters
    ----------
    state : InformationState
        The prior :math:`(\bar R, \bar z)`.
    measurement_matrix : (m, n) array
        :math:`H`.
    measurement : (m,) array
        :math:`y`.
    noise_cholesky : (m, m) array
        :math:`L`, lower triangular with :math:`L L^T` the noise covariance.

    Returns
    -------
    posterior : InformationState
    log_likelihood : float

    Examples
    --------
    >>> prior = from_moments([0.0], [[1.0]])
    >>> post, ll = update(prior, [[1.0]], [1.0], [[1.0]])
    >>> post.mean, post.covariance
    (array([0.5]), array([[0.5]]))
    >>> bool(np.isclose(ll, -0.5 * np.log(2 * np.pi * 2.0) - 0.25))
    True
    """
    R, _ = _check_state(state)
    H = check_array(measurement_matrix, "measurement_matrix", ndim=2)
    if H.shape[1] != R.shape[0]:
        raise ParameterError(
            f"measurement_matrix must have {R.shape[0]} columns (the state's size), "
            f"got shape {H.shape}"
        )
    y, L = _check_measurement(measurement, noise_cholesky, H.shape[0])
    post, e2 = _whitened_update(state, H, y, L)
    return post, _log_likelihood(state, post, L, e2)


def update_nonlinear(
    state,
    measurement_function,
    jacobian,
    measurement,
    noise_cholesky,
    *,
    residual=None,
    max_iterations=10,
    tolerance=1e-9,
):
    r"""Nonlinear measurement update :math:`y = h(x) + v` by Gauss-Newton iterations.

    Each iteration linearizes at the current iterate :math:`x_i`,
    :math:`h(x) \approx h(x_i) + H_i (x - x_i)`, and makes the linear update of
    :func:`update` from the *prior* with the pseudo-measurement
    :math:`y - h(x_i) + H_i x_i`; this minimizes
    :math:`\lVert \bar R x - \bar z\rVert^2 + \lVert L^{-1}(y - h(x))\rVert^2`
    (the iterated EKF of Bell and Cathey 1993, in square-root form). Iterations
    stop when the step is below ``tolerance * (1 + |x|)`` or after
    ``max_iterations``. The log-likelihood is that of the last linearization.

    Parameters
    ----------
    state : InformationState
        The prior; its mean is the first linearization point.
    measurement_function : callable
        ``h(x) -> (m,)``.
    jacobian : callable
        ``H(x) -> (m, n)``.
    measurement : (m,) array
        :math:`y`.
    noise_cholesky : (m, m) array
        :math:`L`.
    residual : callable, optional
        ``residual(y, h(x)) -> (m,)``; default ``y - h(x)``. Angle measurements
        pass a wrapping residual.
    max_iterations : int, default=10
    tolerance : float, default=1e-9

    Returns
    -------
    posterior : InformationState
    log_likelihood : float
    iterations : int
    """
    _check_state(state)
    _check_functions(measurement_function, jacobian, residual)
    y, L = _check_measurement(measurement, noise_cholesky)
    max_iterations = check_integer(max_iterations, "max_iterations", minimum=1)
    tolerance = check_real(tolerance, "tolerance", minimum=0.0)
    x = state.mean
    post, e2 = state, 0.0
    it = 0
    while it < int(max_iterations):
        it += 1
        H = np.asarray(jacobian(x), dtype=float)
        hx = np.asarray(measurement_function(x), dtype=float)
        r = y - hx if residual is None else np.asarray(residual(y, hx), dtype=float)
        if H.shape != (y.size, x.size) or hx.shape != y.shape:
            raise ParameterError(
                f"measurement_function and jacobian must return shapes {y.shape} and "
                f"{(y.size, x.size)} at the state, got {hx.shape} and {H.shape}"
            )
        if not (np.all(np.isfinite(H)) and np.all(np.isfinite(r))):
            raise ParameterError(
                f"measurement_function, jacobian and residual must be finite at the state "
                f"{x.tolist()!r:.80}, got h(x) = {hx.tolist()!r:.60}, H(x) with "
                f"{int(np.sum(~np.isfinite(H)))} non-finite entries"
            )
        post, e2 = _whitened_update(state, H, r + H @ x, L)
        x_new = post.mean
        step = float(np.linalg.norm(x_new - x))
        x = x_new
        if step <= tolerance * (1.0 + float(np.linalg.norm(x))):
            break
    return post, _log_likelihood(state, post, L, e2), it


def _check_functions(measurement_function, jacobian, residual):
    """The measurement model's functions: callables (``residual`` may be None)."""
    for name, f in (("measurement_function", measurement_function), ("jacobian", jacobian),
                    ("residual", residual)):
        if not callable(f) and not (name == "residual" and f is None):
            raise ParameterError(f"{name} must be a function (callable), got "
                                 f"{type(f).__name__} {f!r:.60}")  # fmt: skip


def _triangularize_batch(A):
    """:func:`_triangularize` over a stack (N, rows, cols) of matrices (compiled Householder)."""
    return _kernels.triangularize(np.ascontiguousarray(A, dtype=float))


def predict_batch(R, z, transition, noise_covariance):
    """:func:`predict` for a stack of pairs ``R`` (N, n, n), ``z`` (N, n); returns (R, z).

    One :math:`F` and :math:`Q` for the whole stack; the same stacked QR as
    :func:`predict`, done by one batched LAPACK call.
    """
    R, z = _check_pairs(R, z)
    _check_motion(transition, noise_covariance, R.shape[1])
    return predict_batch_factored(R, z, *predict_factors(transition, noise_covariance))


def predict_factors(transition, noise_covariance):
    """``(F^{-1}, R_w)`` of one motion step, :math:`R_w^T R_w = Q^{-1}` (``R_w`` None if Q = 0).

    Computed once per time step and reused by :func:`predict_batch_factored`.
    """
    F, Q = _check_motion(transition, noise_covariance)
    Rw = np.linalg.inv(cholesky(Q, lower=True)) if np.any(Q) else None
    return np.linalg.inv(F), Rw


def predict_batch_factored(R, z, transition_inverse, noise_root):
    """:func:`predict_batch` from :func:`predict_factors`' ``(F^{-1}, R_w)``.

    The factors are taken as :func:`predict_factors` made them (checked there: the filter
    calls this for every time step of every scan with its own).
    """
    R, z = _check_pairs(R, z)
    N, n = z.shape
    RFinv = R @ transition_inverse
    Rw = noise_root
    if Rw is None:
        T = _triangularize_batch(np.concatenate([RFinv, z[:, :, None]], axis=2))
        return T[:, :n, :n], T[:, :n, n]
    A = np.zeros((N, 2 * n, 2 * n + 1))
    A[:, :n, :n] = Rw
    A[:, n:, :n] = -RFinv
    A[:, n:, n : 2 * n] = RFinv
    A[:, n:, 2 * n] = z
    T = _triangularize_batch(A)
    return T[:, n : 2 * n, n : 2 * n], T[:, n : 2 * n, 2 * n]


def update_nonlinear_batch(
    R,
    z,
    measurement_function,
    jacobian,
    measurements,
    noise_cholesky,
    *,
    residual=None,
    max_iterations=10,
    tolerance=1e-9,
):
    """:func:`update_nonlinear` for N independent problems at once.

    ``R`` (N, n, n), ``z`` (N, n) are the priors, ``measurements`` (N, m);
    ``measurement_function`` maps (K, n) states to (K, m) and ``jacobian`` to
    (K, m, n). Each problem iterates until its own step is small, exactly as the
    single-problem function does.

    Returns
    -------
    R_post : (N, n, n)
    z_post : (N, n)
    mean : (N, n)
    log_likelihood : (N,)
    iterations : (N,) int
    """
    R, z = _check_pairs(R, z)
    _check_functions(measurement_function, jacobian, residual)
    L = check_triangular(noise_cholesky, "noise_cholesky", lower=True, ndim=2)
    N, n = z.shape
    m = L.shape[0]
    Y = check_array(measurements, "measurements", shape=(N, m))
    max_iterations = check_integer(max_iterations, "max_iterations", minimum=1)
    tolerance = check_real(tolerance, "tolerance", minimum=0.0)
    Linv = np.ascontiguousarray(np.linalg.inv(L))
    R = np.ascontiguousarray(R)
    z = np.ascontiguousarray(z)
    x = _kernels.solve_upper(R, z)
    R_post = R.copy()
    z_post = z.copy()
    e2 = np.zeros(N)
    iters = np.zeros(N, dtype=int)
    active = np.arange(N)
    for _ in range(int(max_iterations)):
        xa = x[active]
        H = np.ascontiguousarray(jacobian(xa), dtype=float)
        hx = np.asarray(measurement_function(xa), dtype=float)
        Ya = Y[active]
        r = Ya - hx if residual is None else np.asarray(residual(Ya, hx), dtype=float)
        y = np.ascontiguousarray(r + np.einsum("kij,kj->ki", H, xa))
        Rk, zk, e2k, x_new = _kernels.srif_update_step(R[active], z[active], H, y, Linv)
        R_post[active] = Rk
        z_post[active] = zk
        e2[active] = e2k
        step = np.linalg.norm(x_new - xa, axis=1)
        x[active] = x_new
        iters[active] += 1
        done = step <= tolerance * (1.0 + np.linalg.norm(x_new, axis=1))
        active = active[~done]
        if active.size == 0:
            break
    logdiag = lambda M: np.sum(np.log(np.abs(np.diagonal(M, axis1=1, axis2=2))), axis=1)  # noqa: E731
    ll = (
        -0.5 * m * _LOG_2PI
        - np.sum(np.log(np.abs(np.diag(L))))
        - logdiag(R_post)
        + logdiag(R)
        - 0.5 * e2
    )
    return R_post, z_post, x, ll, iters
