"""SRIF against a covariance Kalman filter (filterpy), an iterated EKF, chi-square consistency."""

import numpy as np
import pytest
from filterpy.kalman import KalmanFilter
from scipy.stats import chi2, multivariate_normal

from topotrack.tracking import AirborneEOSensor, ConstantVelocity, PlanarTerrain
from topotrack.tracking.srif import from_moments, predict, update, update_nonlinear


def _linear_problem(seed, steps=15):
    rng = np.random.default_rng(seed)
    model = ConstantVelocity(noise_intensity=float(rng.uniform(0.1, 3.0)))
    H = rng.normal(size=(2, 4))
    A = rng.normal(size=(2, 2))
    Rm = A @ A.T + 0.5 * np.eye(2)
    dts = rng.uniform(0.05, 1.0, size=steps)
    ys = rng.normal(scale=5.0, size=(steps, 2))
    x0 = rng.normal(size=4)
    B = rng.normal(size=(4, 4))
    P0 = B @ B.T + np.eye(4)
    return model, H, Rm, dts, ys, x0, P0


@pytest.mark.parametrize("seed", range(5))
def test_linear_srif_matches_filterpy_kalman(seed):
    model, H, Rm, dts, ys, x0, P0 = _linear_problem(seed)
    kf = KalmanFilter(dim_x=4, dim_z=2)
    kf.x = x0.copy()
    kf.P = P0.copy()
    kf.H = H
    kf.R = Rm
    state = from_moments(x0, P0)
    L = np.linalg.cholesky(Rm)
    for dt, y in zip(dts, ys, strict=True):
        kf.F = model.transition(dt)
        kf.Q = model.covariance(dt)
        kf.predict()
        state = predict(state, model.transition(dt), model.covariance(dt))
        np.testing.assert_allclose(state.mean, kf.x, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(state.covariance, kf.P, rtol=1e-9, atol=1e-9)
        S = H @ kf.P @ H.T + Rm
        expected_ll = multivariate_normal(H @ kf.x, S).logpdf(y)
        kf.update(y)
        state, ll = update(state, H, y, L)
        np.testing.assert_allclose(state.mean, kf.x, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(state.covariance, kf.P, rtol=1e-9, atol=1e-9)
        assert ll == pytest.approx(expected_ll, abs=1e-9)
        assert ll == pytest.approx(kf.log_likelihood, abs=1e-9)


def test_zero_step_prediction_is_identity():
    s = from_moments([1.0, 2.0, 3.0, 4.0], np.diag([1.0, 2.0, 3.0, 4.0]))
    m = ConstantVelocity()
    p = predict(s, m.transition(0.0), m.covariance(0.0))
    np.testing.assert_allclose(p.mean, s.mean, atol=1e-12)
    np.testing.assert_allclose(p.covariance, s.covariance, atol=1e-12)


def _iekf(x0, P, y, h, jac, Rm, iterations, residual):
    """Covariance-form iterated EKF (Bell and Cathey), the test oracle."""
    x = x0.copy()
    for _ in range(iterations):
        Hi = jac(x)
        S = Hi @ P @ Hi.T + Rm
        K = P @ Hi.T @ np.linalg.inv(S)
        nu = residual(y, h(x)) - Hi @ (x0 - x)
        x = x0 + K @ nu
    Pp = (np.eye(4) - K @ Hi) @ P
    ll = multivariate_normal(np.zeros(2), S).logpdf(nu)
    return x, Pp, ll


@pytest.mark.parametrize("iterations", [1, 3, 8])
def test_angle_update_matches_iterated_ekf(iterations):
    rng = np.random.default_rng(iterations)
    sensor = AirborneEOSensor(
        sigma_angle=1e-3, terrain=PlanarTerrain(height0=20.0, slope=(0.02, -0.01))
    )
    t = 7.0
    for _ in range(5):
        truth = np.array([*rng.uniform(-200, 200, 2), *rng.normal(0, 5, 2)])
        x0 = truth + np.array([*rng.normal(0, 30, 2), *rng.normal(0, 3, 2)])
        P = np.diag([900.0, 900.0, 9.0, 9.0])
        y = sensor.measure(truth, t) + rng.normal(0, 1e-3, 2)
        h = lambda x: sensor.measure(x, t)  # noqa: E731
        jac = lambda x: sensor.jacobian(x, t)  # noqa: E731
        post, ll, it = update_nonlinear(
            from_moments(x0, P), h, jac, y, sensor.noise_cholesky,
            residual=sensor.residual, max_iterations=iterations, tolerance=0.0,
        )
        assert it == iterations
        xe, Pe, lle = _iekf(x0, P, y, h, jac, sensor.noise_cholesky**2, iterations,
                            sensor.residual)
        np.testing.assert_allclose(post.mean, xe, rtol=1e-9, atol=1e-7)
        np.testing.assert_allclose(post.covariance, Pe, rtol=1e-7, atol=1e-9)
        assert ll == pytest.approx(lle, abs=1e-6)


def test_gauss_newton_converges_where_one_ekf_step_does_not():
    sensor = AirborneEOSensor(sigma_angle=1e-4, orbit_radius=500.0, altitude=300.0)
    t = 0.0
    truth = np.array([-150.0, 120.0, 0.0, 0.0])
    x0 = np.array([60.0, -40.0, 0.0, 0.0])
    prior = from_moments(x0, np.diag([1e5, 1e5, 1.0, 1.0]))
    y = sensor.measure(truth, t)
    args = (lambda x: sensor.measure(x, t), lambda x: sensor.jacobian(x, t), y,
            sensor.noise_cholesky)
    one, _, _ = update_nonlinear(prior, *args, residual=sensor.residual, max_iterations=1)
    many, _, it = update_nonlinear(prior, *args, residual=sensor.residual, max_iterations=30)
    err_one = np.linalg.norm(one.mean[:2] - truth[:2])
    err_many = np.linalg.norm(many.mean[:2] - truth[:2])
    assert err_many < 0.05 * err_one
    assert err_many < 1.0
    assert it < 30


def test_nees_and_nis_inside_chi_square_bounds():
    rng = np.random.default_rng(2024)
    model = ConstantVelocity(noise_intensity=0.5)
    H = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]])
    Rm = np.diag([4.0, 1.0])
    L = np.linalg.cholesky(Rm)
    runs, steps, dt = 200, 20, 0.5
    F, Q = model.transition(dt), model.covariance(dt)
    Lq = np.linalg.cholesky(Q)
    P0 = np.diag([25.0, 25.0, 4.0, 4.0])
    nees, nis = np.zeros(runs), np.zeros(runs)
    for r in range(runs):
        x = rng.multivariate_normal(np.zeros(4), P0)
        s = from_moments(np.zeros(4), P0)
        for _ in range(steps):
            x = F @ x + Lq @ rng.standard_normal(4)
            y = H @ x + L @ rng.standard_normal(2)
            s = predict(s, F, Q)
            P = s.covariance
            nu = y - H @ s.mean
            nis[r] = nu @ np.linalg.solve(H @ P @ H.T + Rm, nu)
            s, _ = update(s, H, y, L)
        e = x - s.mean
        nees[r] = e @ np.linalg.solve(s.covariance, e)
    lo, hi = chi2.ppf([0.005, 0.995], runs * 4) / runs
    assert lo < nees.mean() < hi
    lo, hi = chi2.ppf([0.005, 0.995], runs * 2) / runs
    assert lo < nis.mean() < hi


def test_bad_measurement_input():
    s = from_moments(np.zeros(4), np.eye(4))
    H = np.eye(2, 4)
    with pytest.raises(ValueError, match="measurement must hold finite numbers, got nan"):
        update(s, H, [np.nan, 0.0], np.eye(2))
    with pytest.raises(ValueError, match="vector of length 2"):
        update(s, H, [0.0, 0.0, 1.0], np.eye(2))
    with pytest.raises(ValueError, match="noise_cholesky must have shape"):
        update(s, H, [0.0, 0.0], np.eye(3))
    with pytest.raises(ValueError, match="dt must be a finite number >= 0"):
        ConstantVelocity().transition(-1.0)
    with pytest.raises(ValueError, match="noise_intensity"):
        ConstantVelocity(noise_intensity=0.0)
    with pytest.raises(ValueError, match="covariance must have shape"):
        from_moments([0.0, 0.0], np.eye(3))


def test_batched_predict_and_angle_update_equal_the_single_problem_functions():
    from topotrack.tracking.srif import predict_batch, update_nonlinear_batch

    rng = np.random.default_rng(9)
    sensor = AirborneEOSensor(sigma_angle=5e-4)
    model = ConstantVelocity(noise_intensity=0.7)
    t, dt = 3.0, 0.2
    states = []
    for _ in range(6):
        x = np.array([*rng.uniform(-200, 200, 2), *rng.normal(0, 8, 2)])
        B = rng.normal(size=(4, 4))
        states.append(from_moments(x, B @ B.T + np.diag([25.0, 25.0, 4.0, 4.0])))
    R = np.stack([s.R for s in states])
    z = np.stack([s.z for s in states])
    Rb, zb = predict_batch(R, z, model.transition(dt), model.covariance(dt))
    Y = np.empty((6, 2))
    for i, s in enumerate(states):
        p = predict(s, model.transition(dt), model.covariance(dt))
        np.testing.assert_allclose(Rb[i], p.R, atol=1e-12)
        np.testing.assert_allclose(zb[i], p.z, atol=1e-9)
        Y[i] = sensor.measure(p.mean, t) + rng.normal(0, 5e-4, 2)
    h = lambda x: sensor.measure(x, t)  # noqa: E731
    jac = lambda x: sensor.jacobian(x, t)  # noqa: E731
    Rp, zp, xp, ll, its = update_nonlinear_batch(
        Rb, zb, h, jac, Y, sensor.noise_cholesky, residual=sensor.residual, max_iterations=6
    )
    for i in range(6):
        from topotrack.tracking.srif import InformationState

        post, lli, iti = update_nonlinear(
            InformationState(R=Rb[i], z=zb[i]), h, jac, Y[i], sensor.noise_cholesky,
            residual=sensor.residual, max_iterations=6,
        )
        assert its[i] == iti
        np.testing.assert_allclose(xp[i], post.mean, rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(Rp[i], post.R, rtol=1e-10, atol=1e-9)
        assert ll[i] == pytest.approx(lli, abs=1e-9)
    with pytest.raises(ValueError, match="measurements must hold finite numbers, got nan"):
        update_nonlinear_batch(Rb, zb, h, jac, np.full((6, 2), np.nan), sensor.noise_cholesky)


def test_angle_model_nees_inside_chi_square_bounds():
    rng = np.random.default_rng(77)
    sensor = AirborneEOSensor(sigma_angle=5e-4)
    model = ConstantVelocity(noise_intensity=0.2)
    runs, steps, dt = 100, 20, 0.2
    F, Q = model.transition(dt), model.covariance(dt)
    Lq = np.linalg.cholesky(Q)
    P0 = np.diag([100.0, 100.0, 9.0, 9.0])
    nees = np.zeros(runs)
    for r in range(runs):
        x = np.array([0.0, 0.0, 8.0, -3.0])
        s = from_moments(x + rng.multivariate_normal(np.zeros(4), P0), P0)
        t = 0.0
        for _ in range(steps):
            t += dt
            x = F @ x + Lq @ rng.standard_normal(4)
            y = sensor.measure(x, t) + sensor.sigma_angle * rng.standard_normal(2)
            s = predict(s, F, Q)
            s, _, _ = update_nonlinear(
                s, lambda v, t=t: sensor.measure(v, t), lambda v, t=t: sensor.jacobian(v, t),
                y, sensor.noise_cholesky, residual=sensor.residual,
            )
        e = x - s.mean
        nees[r] = e @ np.linalg.solve(s.covariance, e)
    lo, hi = chi2.ppf([0.005, 0.995], runs * 4) / runs
    assert lo < nees.mean() < hi
