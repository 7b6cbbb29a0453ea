"""The compiled small-matrix kernels against NumPy / LAPACK."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from topotrack.tracking import _kernels


def _upper(rng, N, n):
    R = np.triu(rng.normal(size=(N, n, n)))
    d = np.arange(n)
    R[:, d, d] = rng.uniform(0.5, 3.0, size=(N, n)) * rng.choice([-1.0, 1.0], size=(N, n))
    return R


@settings(max_examples=40, deadline=None)
@given(N=st.integers(1, 6), r=st.integers(1, 9), c=st.integers(1, 9),
       seed=st.integers(0, 2**32 - 1))
def test_triangularize_is_a_qr_r_factor(N, r, c, seed):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(N, r, c)) * rng.uniform(0.01, 100.0)
    T = _kernels.triangularize(A)
    K = min(r, c)
    assert T.shape == (N, K, c)
    assert np.all(np.tril(T[:, :, :K], -1) == 0.0)  # upper triangular
    assert np.all(np.diagonal(T[:, :, :K], axis1=1, axis2=2) >= 0.0)  # signed as documented
    # R^T R = A^T A: the same Gram matrix, hence (with signs fixed) LAPACK's R
    np.testing.assert_allclose(np.swapaxes(T, 1, 2) @ T, np.swapaxes(A, 1, 2) @ A,
                               rtol=1e-10, atol=1e-10 * np.abs(A).max() ** 2)
    ref = np.linalg.qr(A, mode="r")
    signs = np.where(np.diagonal(ref[:, :, :K], axis1=1, axis2=2) < 0, -1.0, 1.0)
    if r >= c:  # full column rank (almost surely): the factor is unique up to row signs
        np.testing.assert_allclose(T, ref * signs[:, :, None], rtol=1e-9,
                                   atol=1e-9 * np.abs(A).max())


@settings(max_examples=40, deadline=None)
@given(N=st.integers(1, 6), n=st.integers(1, 6), seed=st.integers(0, 2**32 - 1))
def test_triangular_solve_and_inverse_equal_numpy(N, n, seed):
    rng = np.random.default_rng(seed)
    R = _upper(rng, N, n)
    b = rng.normal(size=(N, n))
    np.testing.assert_allclose(_kernels.solve_upper(R, b),
                               np.linalg.solve(R, b[:, :, None])[:, :, 0], rtol=1e-9, atol=1e-9)
    inv = _kernels.inv_upper(R)
    np.testing.assert_allclose(inv, np.linalg.inv(R), rtol=1e-9, atol=1e-9)
    assert np.all(np.tril(inv, -1) == 0.0)


@pytest.mark.parametrize("m", [0, 1, 2, 3])
def test_srif_update_step_is_the_stacked_least_squares_update(m):
    rng = np.random.default_rng(m)
    N, n = 5, 4
    R = np.abs(_upper(rng, N, n))
    z = rng.normal(size=(N, n))
    H = rng.normal(size=(N, m, n))
    y = rng.normal(size=(N, m))
    Lc = np.tril(rng.normal(size=(m, m))) + 2.0 * np.eye(m)
    Linv = np.linalg.inv(Lc) if m else np.zeros((0, 0))
    R_post, z_post, e2, x = _kernels.srif_update_step(R, z, H, y, Linv)
    for k in range(N):
        # the posterior minimizes |R x - z|^2 + |L^-1 (y - H x)|^2: normal equations
        A = np.vstack([R[k], Linv @ H[k]])
        b = np.concatenate([z[k], Linv @ y[k]])
        x_ref, res, *_ = np.linalg.lstsq(A, b, rcond=None)
        np.testing.assert_allclose(x[k], x_ref, rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(R_post[k].T @ R_post[k], A.T @ A, rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(R_post[k] @ x[k], z_post[k], rtol=1e-10, atol=1e-10)
        e2_ref = float(np.sum((A @ x_ref - b) ** 2))
        assert e2[k] == pytest.approx(e2_ref, rel=1e-9, abs=1e-12)


@settings(max_examples=40, deadline=None)
@given(N=st.integers(1, 6), n=st.integers(1, 5), seed=st.integers(0, 2**32 - 1))
def test_information_from_moments_equals_cholesky_of_the_inverse(N, n, seed):
    rng = np.random.default_rng(seed)
    G = rng.normal(size=(N, n, n))
    P = G @ np.swapaxes(G, 1, 2) + 0.1 * np.eye(n)
    x = rng.normal(size=(N, n))
    R, z = _kernels.information_from_moments(x, P)
    R_ref = np.swapaxes(np.linalg.cholesky(np.linalg.inv(P)), 1, 2)
    np.testing.assert_allclose(R, R_ref, rtol=1e-7, atol=1e-7 * np.abs(R_ref).max())
    np.testing.assert_allclose(z, np.einsum("kij,kj->ki", R_ref, x), rtol=1e-7,
                               atol=1e-7 * np.abs(R_ref).max() * (1 + np.abs(x).max()))


def test_information_from_moments_rejects_an_indefinite_covariance():
    with pytest.raises(ValueError, match="positive definite"):
        _kernels.information_from_moments(np.zeros((1, 2)), np.array([[[1.0, 2.0], [2.0, 1.0]]]))
