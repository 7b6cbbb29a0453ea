r"""Compiled kernels for stacks of small matrices: the SRIF's QR, triangular solves and inverses.

The tracker's linear algebra is many tiny problems (4 states, 2 angles, a few
dozen track nodes per scan). NumPy's batched ``qr``, ``solve`` and ``inv`` spend
most of their time on per-call overhead at that size; these loops do the same
arithmetic in one compiled call per stack. They are exact algorithms, not
approximations, and are tested against NumPy / LAPACK
(``tests/test_tracking_kernels.py``); the results agree to rounding, not bit for
bit (LAPACK orders its sums differently).

All matrices called ``R`` are upper triangular with a non-zero diagonal, as the
SRIF's square-root information matrices are (:mod:`topotrack.tracking.srif`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = [
    "information_from_moments",
    "inv_upper",
    "solve_upper",
    "srif_update_step",
    "triangularize",
]


@njit(cache=True)
def householder_rows(T):
    r"""In place: ``T`` (r, c) becomes the R factor of its QR in its first min(r, c) rows.

    Column by column, a Householder reflection :math:`I - 2 v v^T / v^T v` maps
    the column's part on and below the diagonal to :math:`(\beta, 0, \ldots)`
    with :math:`\beta = -\mathrm{sign}(\alpha)\lVert\cdot\rVert` (no cancellation);
    then every row is signed so that the diagonal is >= 0, as
    :func:`~topotrack.tracking.srif._triangularize` does.
    """
    r, c = T.shape
    K = min(r, c)
    v = np.empty(r)
    for j in range(K):
        norm2 = 0.0
        for i in range(j, r):
            norm2 += T[i, j] * T[i, j]
        if norm2 == 0.0:
            continue
        alpha = T[j, j]
        beta = -np.sqrt(norm2) if alpha >= 0.0 else np.sqrt(norm2)
        v[j] = alpha - beta
        vv = v[j] * v[j]
        for i in range(j + 1, r):
            v[i] = T[i, j]
            vv += v[i] * v[i]
        T[j, j] = beta
        for i in range(j + 1, r):
            T[i, j] = 0.0
        for col in range(j + 1, c):
            s = 0.0
            for i in range(j, r):
                s += v[i] * T[i, col]
            s *= 2.0 / vv
            for i in range(j, r):
                T[i, col] -= s * v[i]
    for i in range(K):
        if T[i, i] < 0.0:
            for col in range(c):
                T[i, col] = -T[i, col]
    for i in range(K, r):
        for col in range(c):
            T[i, col] = 0.0


@njit(cache=True)
def triangularize(A):
    """R factors (N, min(r, c), c) of a stack ``A`` (N, r, c), diagonals >= 0."""
    N, r, c = A.shape
    K = min(r, c)
    out = np.empty((N, K, c))
    T = np.empty((r, c))
    for k in range(N):
        T[:, :] = A[k]
        householder_rows(T)
        out[k] = T[:K]
    return out


@njit(cache=True)
def back_substitute(R, b, x):
    n = b.shape[0]
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= R[i, j] * x[j]
        x[i] = s / R[i, i]


@njit(cache=True)
def solve_upper(R, b):
    """:math:`x = R^{-1} b` for stacks ``R`` (N, n, n) upper triangular and ``b`` (N, n)."""
    N, n = b.shape
    x = np.empty((N, n))
    for k in range(N):
        back_substitute(R[k], b[k], x[k])
    return x


@njit(cache=True)
def inv_upper(R):
    """:math:`R^{-1}` (upper triangular) of a stack ``R`` (N, n, n) of upper-triangular matrices."""
    N, n, _ = R.shape
    out = np.zeros((N, n, n))
    e = np.zeros(n)
    col = np.empty(n)
    for k in range(N):
        for j in range(n):
            e[:] = 0.0
            e[j] = 1.0
            back_substitute(R[k], e, col)
            out[k, :, j] = col
    return out


@njit(cache=True)
def srif_update_step(R, z, H, y, Linv):
    r"""One linear SRIF measurement update for each of N problems.

    Triangularizes :math:`\begin{pmatrix} R & z \\ L^{-1} H & L^{-1} y \end{pmatrix}`
    (``R`` (N, n, n), ``z`` (N, n), ``H`` (N, m, n), ``y`` (N, m), ``Linv``
    (m, m)) and returns the posterior ``(R, z)``, the squared whitened residual
    :math:`e^2` (its entry below ``z``; 0 when m = 0) and the posterior mean
    :math:`R^{-1} z`, as :func:`~topotrack.tracking.srif.update_nonlinear_batch`
    needs them per Gauss-Newton iteration.
    """
    N, n = z.shape
    m = y.shape[1]
    rows = n + m
    A = np.empty((rows, n + 1))
    R_post = np.empty((N, n, n))
    z_post = np.empty((N, n))
    e2 = np.zeros(N)
    x = np.empty((N, n))
    for k in range(N):
        A[:n, :n] = R[k]
        A[:n, n] = z[k]
        for a in range(m):
            for b in range(n):
                s = 0.0
                for q in range(m):
                    s += Linv[a, q] * H[k, q, b]
                A[n + a, b] = s
            s = 0.0
            for q in range(m):
                s += Linv[a, q] * y[k, q]
            A[n + a, n] = s
        householder_rows(A)
        R_post[k] = A[:n, :n]
        z_post[k] = A[:n, n]
        if m > 0:
            e2[k] = A[n, n] * A[n, n]
        back_substitute(R_post[k], z_post[k], x[k])
    return R_post, z_post, e2, x


@njit(cache=True)
def inverse_upper(U, out, e, col):
    """``out`` = :math:`U^{-1}` of an upper-triangular ``U`` (n, n), column by column by back
    substitution (so upper triangular too); ``e`` and ``col`` (n,) are scratch."""
    n = U.shape[0]
    for j in range(n):
        e[:] = 0.0
        e[j] = 1.0
        back_substitute(U, e, col)
        for i in range(n):
            out[i, j] = col[i]


@njit(cache=True)
def information_one(x, P, R, z, U, e, col):
    """``R`` (n, n) upper with :math:`R^T R = P^{-1}` and ``z = R x``, into ``R`` and ``z``.

    One Gaussian of :func:`information_from_moments`; ``U`` (n, n), ``e`` and ``col`` (n,)
    are scratch. Raises ``ValueError`` if ``P`` is not positive definite.
    """
    n = x.shape[0]
    U[:, :] = 0.0
    for j in range(n - 1, -1, -1):
        s = P[j, j]
        for q in range(j + 1, n):
            s -= U[j, q] * U[j, q]
        if not s > 0.0:
            raise ValueError("covariance must be positive definite")
        U[j, j] = np.sqrt(s)
        for i in range(j):
            s = P[i, j]
            for q in range(j + 1, n):
                s -= U[i, q] * U[j, q]
            U[i, j] = s / U[j, j]
    inverse_upper(U, R, e, col)
    for i in range(n):
        s = 0.0
        for j in range(i, n):
            s += R[i, j] * x[j]
        z[i] = s


@njit(cache=True)
def information_from_moments(mean, cov):
    r"""``(R, z)`` of stacked Gaussians: upper-triangular :math:`R^T R = P^{-1}`, :math:`z = R x`.

    ``mean`` (N, n), ``cov`` (N, n, n) symmetric positive definite. With the
    "upper" Cholesky factorization :math:`P = U U^T` (:math:`U` upper
    triangular, positive diagonal), :math:`R = U^{-1}`: upper triangular with
    a positive diagonal and :math:`R^T R = (U U^T)^{-1}`, so it is the unique
    factor that :math:`\mathrm{chol}(P^{-1})^T` gives, without inverting
    :math:`P`. Raises ``ValueError`` if a covariance is not positive definite.
    """
    N, n = mean.shape
    R = np.zeros((N, n, n))
    z = np.empty((N, n))
    U = np.zeros((n, n))
    e = np.zeros(n)
    col = np.empty(n)
    for k in range(N):
        information_one(mean[k], cov[k], R[k], z[k], U, e, col)
    return R, z
