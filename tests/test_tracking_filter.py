"""Tests of topotrack.tracking.filter: the batched two-mode SRIF step against one-track oracles.

Oracles: srif.predict and srif.update_nonlinear on one track at a time, filterpy's
ExtendedKalmanFilter for a one-iteration update, a brute-force Mahalanobis gate, the
two-mode mixture (mode weights, moment matching) written out by hand, and weighted samples
for the miss posterior.
"""

import numpy as np
import pytest
from filterpy.kalman import ExtendedKalmanFilter

from topotrack.tracking import (
    AirborneEOSensor,
    ConstantVelocity,
    SpeedDetectionModel,
    StoppedMode,
    TwoModeFilter,
)
from topotrack.tracking.filter import (
    TrackStates,
    birth_information,
    covariances,
    information_from_moments,
    miss_posterior,
)
from topotrack.tracking.sensor import wrap_angle
from topotrack.tracking.srif import InformationState, from_moments, predict, update_nonlinear

SIGMA = 3e-4  # rad: about 1.7 m on the ground at the default 5 km slant range
T = 12.0  # s, the scan time of every update


def _sensor():
    return AirborneEOSensor(sigma_angle=SIGMA, clutter_rate=1.0)


def _filter(*, stopped=False, negative_information=False, **kw):
    return TwoModeFilter(
        sensor=_sensor(),
        motion=ConstantVelocity(noise_intensity=2.0),
        stopped_mode=StoppedMode(stop_time=8.0, go_time=6.0, speed_sigma=0.3) if stopped else None,
        negative_information=negative_information,
        **kw,
    )


def _tracks(seed=0, k=6):
    """k posteriors: positions near the scene centre, speeds from parked to 12 m/s.

    Returns the information pairs (R, z) built one by one by srif.from_moments, the
    moments, the steps dt, confirmed flags and P(stopped).
    """
    rng = np.random.default_rng(seed)
    mean = np.column_stack([rng.uniform(-40, 40, (k, 2)), rng.normal(size=(k, 2))])
    mean[:, 2:] *= np.linspace(0.0, 12.0, k)[:, None]  # track 0 parked
    A = rng.normal(size=(k, 4, 4))
    cov = 0.5 * A @ np.swapaxes(A, 1, 2) + np.diag([1.0, 1.0, 0.5, 0.5])
    states = [from_moments(m, P) for m, P in zip(mean, cov, strict=True)]
    R = np.stack([s.R for s in states])
    z = np.stack([s.z for s in states])
    dt = np.array([0.2, 0.5, 0.2, 1.0, 0.5, 0.2][:k])
    confirmed = np.array([True, True, False, True, True, False][:k])
    p_stop = np.array([0.9, 0.5, 0.0, 0.1, 0.02, 0.0][:k])
    return R, z, mean, cov, dt, confirmed, p_stop


def _predict(f, R, z, dt, *, confirmed, mean=None, cov=None, p_stop=None, modes=None,
             seen_speed=None, since_seen=None):
    """The filter's prediction of the stacked tracks (its TrackStates batch)."""
    states = TrackStates(R=R, z=z, confirmed=confirmed, mean=mean, cov=cov, p_stop=p_stop,
                         seen_speed=seen_speed, modes=modes)
    return f.predict(states, dt, since_seen=since_seen)


def _measure(sensor, states, seed):
    rng = np.random.default_rng(seed)
    return sensor.measure(states, T) + SIGMA * rng.standard_normal((len(states), 2))


def _cv_predict(motion, R, z, dt):
    """Per-track srif.predict: (means, covariances)."""
    out = [predict(InformationState(R=Ri, z=zi), motion.transition(d), motion.covariance(d))
           for Ri, zi, d in zip(R, z, dt, strict=True)]  # fmt: skip
    return np.stack([s.mean for s in out]), np.stack([s.covariance for s in out])


def _one_update(f, mean, cov, y):
    """srif.update_nonlinear on one track, with the filter's iteration settings."""
    s = f.sensor
    post, ll, _ = update_nonlinear(
        from_moments(mean, cov), lambda x: s.measure(x, T), lambda x: s.jacobian(x, T), y,
        s.noise_cholesky, residual=s.residual, max_iterations=f.max_iterations,
        tolerance=f.tolerance,
    )  # fmt: skip
    return post.mean, post.covariance, ll


def _mix(w, ma, Pa, mb, Pb):
    """Mean and covariance of w N(ma, Pa) + (1 - w) N(mb, Pb), written out."""
    m = w * ma + (1 - w) * mb
    P = w * (Pa + np.outer(ma - m, ma - m)) + (1 - w) * (Pb + np.outer(mb - m, mb - m))
    return m, P


# -- moments <-> information --------------------------------------------------------------------


def test_covariances_and_information_from_moments_invert_each_other():
    _, _, mean, cov, *_ = _tracks(1)
    R, z = information_from_moments(mean, cov)
    assert np.all(np.tril(R, -1) == 0) and np.all(np.diagonal(R, axis1=1, axis2=2) > 0)
    np.testing.assert_allclose(np.swapaxes(R, 1, 2) @ R, np.linalg.inv(cov), rtol=1e-10,
                               atol=1e-12)  # fmt: skip
    np.testing.assert_allclose(np.linalg.solve(R, z[:, :, None])[:, :, 0], mean, atol=1e-10)
    np.testing.assert_allclose(covariances(R), cov, rtol=1e-10, atol=1e-12)
    # the unique factor with a positive diagonal: the one scipy's Cholesky gives
    for k in range(len(mean)):
        np.testing.assert_allclose(R[k], from_moments(mean[k], cov[k]).R, rtol=1e-9, atol=1e-12)


def test_information_from_moments_rejects_an_indefinite_covariance():
    cov = np.diag([1.0, 1.0, -1.0, 1.0])[None]
    with pytest.raises(ValueError, match="covariance must be positive definite"):
        information_from_moments(np.zeros((1, 4)), cov)


# -- births -------------------------------------------------------------------------------------


def test_birth_information_is_one_angle_measurement_of_the_ground_point():
    sensor = _sensor()
    truth = np.array([[10.0, -20.0, 0.0, 0.0], [-150.0, 80.0, 0.0, 0.0]])
    Z = sensor.measure(truth, T)
    R, z, x0 = birth_information(sensor, Z, T, 7.0)
    np.testing.assert_allclose(x0, truth, atol=1e-6)  # back-projected to the ground
    P = covariances(R)
    np.testing.assert_allclose(np.linalg.solve(R, z[:, :, None])[:, :, 0], x0, atol=1e-9)
    for k in range(2):
        # the position information J^T J / sigma^2, J by central differences of h
        J = np.empty((2, 2))
        for c in range(2):
            e = np.zeros(4)
            e[c] = 1e-3
            J[:, c] = (sensor.measure(x0[k] + e, T) - sensor.measure(x0[k] - e, T)) / 2e-3
        np.testing.assert_allclose(np.linalg.inv(P[k][:2, :2]), J.T @ J / SIGMA**2, rtol=1e-5)
        np.testing.assert_allclose(P[k][2:, 2:], 49.0 * np.eye(2), rtol=1e-12)
        np.testing.assert_allclose(P[k][:2, 2:], 0.0, atol=1e-12)


def test_birth_information_rejects_a_measurement_above_the_horizon():
    with pytest.raises(ValueError, match="measurement elevation must be < 0"):
        birth_information(_sensor(), np.array([[0.3, 0.1]]), T, 5.0)


# -- predict ------------------------------------------------------------------------------------


def test_predict_matches_srif_predict_track_by_track():
    f = _filter()
    R, z, mean, cov, dt, confirmed, _ = _tracks(2)
    p = _predict(f, R, z, dt, confirmed=confirmed)
    xbar, Pbar = _cv_predict(f.motion, R, z, dt)
    np.testing.assert_allclose(p.mean, xbar, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(p.cov, Pbar, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(covariances(p.R), Pbar, rtol=1e-10, atol=1e-10)
    assert np.all(np.tril(p.R, -1) == 0)
    # confirmed: P_D at the predicted speed; tentative: its mean under the velocity law
    det = f.sensor.detection
    pd = np.where(confirmed, det.pd(np.hypot(xbar[:, 2], xbar[:, 3])),
                  [det.expected(m[2:], P[2:, 2:]) for m, P in zip(xbar, Pbar, strict=True)])
    np.testing.assert_allclose(np.exp(p.ln_pd), pd, rtol=1e-12)
    np.testing.assert_allclose(np.exp(p.ln_miss), 1 - pd, rtol=1e-12)
    assert p.stopped is None and len(p) == len(R)


def test_predict_with_a_stopped_mode():
    f = _filter(stopped=True)
    R, z, mean, cov, dt, confirmed, p_stop = _tracks(3)
    p = _predict(f, R, z, dt, confirmed=confirmed, mean=mean, cov=cov, p_stop=p_stop)
    xbar, Pbar = _cv_predict(f.motion, R, z, dt)
    det = f.sensor.detection
    # with two modes every moving-mode P_D is the mean over the velocity law
    pd = [det.expected(m[2:], P[2:, 2:]) for m, P in zip(xbar, Pbar, strict=True)]
    np.testing.assert_allclose(np.exp(p.ln_pd), pd, rtol=1e-12)
    st = p.stopped
    Rs, zs, xs, Ps, mu, ln_mu, ln_mv, pd_s = (st.R, st.z, st.mean, st.cov, st.prior,
                                              st.ln_prior, st.ln_moving, st.p_detect)
    # the stopped mode keeps the position, grows it by position_noise * dt, resets the speed
    np.testing.assert_allclose(xs[:, :2], mean[:, :2])
    np.testing.assert_array_equal(xs[:, 2:], 0.0)
    np.testing.assert_allclose(Ps[:, :2, :2],
                               cov[:, :2, :2] + (0.01 * dt)[:, None, None] * np.eye(2))
    np.testing.assert_allclose(Ps[:, 2:, 2:], np.broadcast_to(0.09 * np.eye(2), (6, 2, 2)))
    np.testing.assert_allclose(covariances(Rs), Ps, rtol=1e-10, atol=1e-12)
    # the two-state chain: stay stopped w.p. exp(-dt/T_go), stop w.p. 1 - exp(-dt/T_stop);
    # tentative tracks are never stopped
    hand = p_stop * np.exp(-dt / 6.0) + (1 - p_stop) * (1 - np.exp(-dt / 8.0))
    np.testing.assert_allclose(mu, np.where(confirmed, hand, 0.0), rtol=1e-12)
    with np.errstate(divide="ignore"):
        np.testing.assert_array_equal(ln_mu, np.log(mu))
    np.testing.assert_allclose(ln_mv, np.log1p(-mu))
    assert pd_s == pytest.approx(det.expected(np.zeros(2), 0.09 * np.eye(2)))
    assert zs.shape == (6, 4)


def test_predict_with_mode_conditioned_states_is_the_imm_mixing_by_hand():
    # each mode starts from the mixture of both modes' own posteriors, weighted by
    # P(previous mode | this mode) (Bar-Shalom, Li and Kirubarajan 2001, sec. 11.6.6)
    f = _filter(stopped=True)
    R, z, mean, cov, dt, confirmed, p_stop = _tracks(4)
    rng = np.random.default_rng(4)
    mean_s = mean + rng.normal(scale=2.0, size=mean.shape)  # the stopped mode's own estimate
    mean_s[:, 2:] = 0.0
    cov_s = cov * 0.3
    modes = (mean, cov, mean_s, cov_s)
    merged = [_mix(w, ms, Ps, m, P) for w, ms, Ps, m, P in zip(p_stop, mean_s, cov_s, mean, cov,
                                                                 strict=True)]
    xm, Pm = np.stack([m for m, _ in merged]), np.stack([P for _, P in merged])
    Rm, zm = information_from_moments(xm, Pm)
    p = _predict(f, Rm, zm, dt, confirmed=confirmed, mean=xm, cov=Pm, p_stop=p_stop, modes=modes)
    stop = f.stopped_mode
    for i in range(len(dt)):
        mu0 = p_stop[i] if confirmed[i] else 0.0
        go, halt = 1 - np.exp(-dt[i] / stop.go_time), 1 - np.exp(-dt[i] / stop.stop_time)
        mu = mu0 * (1 - go) + (1 - mu0) * halt if confirmed[i] else 0.0
        # the moving mode: from stopped w.p. mu0 go / (1 - mu), then the motion model
        m0, P0 = _mix(mu0 * go / (1 - mu), mean_s[i], cov_s[i], mean[i], cov[i])
        F, Q = f.motion.transition(dt[i]), f.motion.covariance(dt[i])
        np.testing.assert_allclose(p.mean[i], F @ m0, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(p.cov[i], F @ P0 @ F.T + Q, rtol=1e-8, atol=1e-9)
        # the stopped mode: from stopped w.p. mu0 (1 - go) / mu, then frozen
        ws = mu0 * (1 - go) / mu if mu > 0 else 0.0
        s0, S0 = _mix(ws, mean_s[i], cov_s[i], mean[i], cov[i])
        np.testing.assert_allclose(p.stopped.mean[i], np.r_[s0[:2], 0.0, 0.0], atol=1e-9)
        np.testing.assert_allclose(p.stopped.cov[i][:2, :2],
                                   S0[:2, :2] + stop.position_noise * dt[i] * np.eye(2),
                                   rtol=1e-9, atol=1e-12)
        assert p.stopped.prior[i] == pytest.approx(mu, abs=1e-15)
    # without the mode-conditioned states both modes start from the merged posterior
    q = _predict(f, Rm, zm, dt, confirmed=confirmed, mean=xm, cov=Pm, p_stop=p_stop)
    np.testing.assert_allclose(q.mean, _cv_predict(f.motion, Rm, zm, dt)[0], atol=1e-9)
    assert not np.allclose(q.mean[confirmed], p.mean[confirmed])


def test_update_and_miss_return_the_mode_conditioned_posteriors():
    f, p, mean, cov, dt, confirmed, p_stop = _stopped_prediction(13)
    tracks = np.arange(len(p))
    Z = _measure(f.sensor, p.mean, seed=14)
    est = f.update(p, tracks, Z, T)
    miss = f.miss(p)
    for i in tracks:
        xs, Ps, mu, _, _ = _hand_modes(f, p, mean, cov, dt, p_stop, i)
        mm, Pmm, _ = _one_update(f, p.mean[i], p.cov[i], Z[i])
        np.testing.assert_allclose(est.modes.moving_mean[i], mm, rtol=1e-8, atol=1e-8)
        np.testing.assert_allclose(est.modes.moving_cov[i], Pmm, rtol=1e-7, atol=1e-9)
        if mu > 0:  # the stopped mode's own update; tentative tracks keep the moving one
            ms, Pss, _ = _one_update(f, xs, Ps, Z[i])
        else:
            ms, Pss = mm, Pmm
        np.testing.assert_allclose(est.modes.stopped_mean[i], ms, rtol=1e-8, atol=1e-8)
        np.testing.assert_allclose(est.modes.stopped_cov[i], Pss, rtol=1e-7, atol=1e-9)
        # and the merged estimate is their mixture
        m, P = _mix(est.p_stop[i], est.modes.stopped_mean[i], est.modes.stopped_cov[i], mm, Pmm)
        np.testing.assert_allclose(est.mean[i], m, rtol=1e-8, atol=1e-8)
        np.testing.assert_allclose(miss.modes.moving_mean[i], p.mean[i])
        np.testing.assert_allclose(miss.modes.stopped_mean[i], xs, atol=1e-12)


def test_predict_needs_the_moments_with_a_stopped_mode():
    f = _filter(stopped=True)
    R, z, mean, cov, dt, confirmed, p_stop = _tracks(3)
    with pytest.raises(ValueError, match="mean, cov and p_stop are needed with a stopped mode"):
        _predict(f, R, z, dt, confirmed=confirmed, mean=mean, cov=cov)


def test_predict_rejects_a_negative_step():
    R, z, _, _, dt, confirmed, _ = _tracks(3)
    with pytest.raises(ValueError, match="dt must be a finite number >= 0, got -0.5"):
        _predict(_filter(), R, z, np.full(len(dt), -0.5), confirmed=confirmed)


# -- gate ---------------------------------------------------------------------------------------


def _brute_d2(sensor, means, covs, Z):
    """Mahalanobis distances (k, m), one (track, measurement) pair at a time."""
    d2 = np.empty((len(means), len(Z)))
    for i, (m, P) in enumerate(zip(means, covs, strict=True)):
        H = sensor.jacobian(m, T)
        S = H @ P @ H.T + SIGMA**2 * np.eye(2)
        for j, y in enumerate(Z):
            nu = y - sensor.measure(m, T)
            nu[0] = wrap_angle(nu[0])
            d2[i, j] = nu @ np.linalg.solve(S, nu)
    return d2


def _between(d2):
    """A threshold between two of the distances, near their median (no ties with it)."""
    s = np.sort(d2.ravel())
    i = len(s) // 2
    return (s[i - 1] + s[i]) / 2


def test_gate_is_the_brute_force_mahalanobis_test():
    f = _filter()
    R, z, _, _, dt, confirmed, _ = _tracks(4)
    p = _predict(f, R, z, dt, confirmed=confirmed)
    Z = _measure(f.sensor, p.mean + [3.0, -2.0, 0.0, 0.0], seed=4)
    d2 = _brute_d2(f.sensor, p.mean, p.cov, Z)
    thr = _between(d2)
    got = f.gate(p, Z, T, thr)
    np.testing.assert_array_equal(got, d2 <= thr)
    assert got.any() and not got.all()


def test_gate_with_a_stopped_mode_counts_it_for_confirmed_tracks_only():
    f = _filter(stopped=True)
    R, z, mean, cov, dt, confirmed, p_stop = _tracks(5)
    p = _predict(f, R, z, dt, confirmed=confirmed, mean=mean, cov=cov, p_stop=p_stop)
    xs, Ps = f.stopped_mode.predict(mean, cov, dt)
    Z = _measure(f.sensor, np.concatenate([p.mean, xs]), seed=5)
    d_moving = _brute_d2(f.sensor, p.mean, p.cov, Z)
    d_stopped = _brute_d2(f.sensor, xs, Ps, Z)
    thr = 1.0  # the modes overlap at wide gates; at this one some pairs gate in one mode only
    expected = (d_moving <= thr) | (confirmed[:, None] & (d_stopped <= thr))
    got = f.gate(p, Z, T, thr)
    np.testing.assert_array_equal(got, expected)
    # the stopped mode's gate changes the answer somewhere, and is ignored for tentative tracks
    assert np.any(got & ~(d_moving <= thr))
    assert np.any(~confirmed[:, None] & (d_stopped <= thr) & ~got)


# -- update -------------------------------------------------------------------------------------


def test_update_matches_srif_update_nonlinear_per_pair():
    f = _filter()
    R, z, _, _, dt, confirmed, _ = _tracks(6)
    p = _predict(f, R, z, dt, confirmed=confirmed)
    tracks = np.array([0, 1, 1, 3, 5, 2])  # track 1 in two pairs
    Z = _measure(f.sensor, p.mean[tracks] + [1.0, 2.0, 0.0, 0.0], seed=6)
    est = f.update(p, tracks, Z, T)
    P_est = covariances(est.R)
    for n, (i, y) in enumerate(zip(tracks, Z, strict=True)):
        m, P, ll = _one_update(f, p.mean[i], p.cov[i], y)
        np.testing.assert_allclose(est.mean[n], m, rtol=1e-9, atol=1e-8)
        np.testing.assert_allclose(P_est[n], P, rtol=1e-8, atol=1e-10)
        assert est.log_likelihood[n] == pytest.approx(ll + p.ln_pd[i], abs=1e-7)
    np.testing.assert_array_equal(est.p_stop, 0.0)
    assert est.cov is None


def test_one_iteration_update_is_filterpy_extended_kalman_filter():
    f = _filter(max_iterations=1)
    s = f.sensor
    R, z, _, _, dt, confirmed, _ = _tracks(7)
    p = _predict(f, R, z, dt, confirmed=confirmed)
    tracks = np.arange(len(R))
    Z = _measure(s, p.mean + [-2.0, 1.5, 0.0, 0.0], seed=7)
    est = f.update(p, tracks, Z, T)
    P_est = covariances(est.R)
    for i in tracks:
        ekf = ExtendedKalmanFilter(dim_x=4, dim_z=2)
        ekf.x = p.mean[i].copy()
        ekf.P = p.cov[i].copy()
        ekf.R = SIGMA**2 * np.eye(2)
        ekf.update(Z[i], lambda x: s.jacobian(x, T), lambda x: s.measure(x, T),
                   residual=s.residual)  # fmt: skip
        np.testing.assert_allclose(est.mean[i], ekf.x, rtol=1e-9, atol=1e-8)
        np.testing.assert_allclose(P_est[i], ekf.P, rtol=1e-7, atol=1e-9)
        assert est.log_likelihood[i] - p.ln_pd[i] == pytest.approx(ekf.log_likelihood, abs=1e-6)


def _stopped_prediction(seed):
    """Slow confirmed tracks, so both modes explain the measurements."""
    f = _filter(stopped=True)
    R, z, mean, cov, dt, confirmed, p_stop = _tracks(seed)
    mean = mean.copy()
    mean[:, 2:] *= 0.1  # 0 to 1.2 m/s
    cov = cov * 0.2
    R, z = information_from_moments(mean, cov)
    p = _predict(f, R, z, dt, confirmed=confirmed, mean=mean, cov=cov, p_stop=p_stop)
    return f, p, mean, cov, dt, confirmed, p_stop


def _hand_modes(f, p, mean, cov, dt, p_stop, i):
    """The moving and stopped predictions of track i, and mu^-, P_D of both, by hand."""
    stop, det = f.stopped_mode, f.sensor.detection
    xs = np.r_[mean[i, :2], 0.0, 0.0]
    Ps = np.zeros((4, 4))
    Ps[:2, :2] = cov[i, :2, :2] + stop.position_noise * dt[i] * np.eye(2)
    Ps[2:, 2:] = stop.speed_sigma**2 * np.eye(2)
    mu = p_stop[i] * np.exp(-dt[i] / stop.go_time) \
        + (1 - p_stop[i]) * (1 - np.exp(-dt[i] / stop.stop_time))
    if not p.confirmed[i]:
        mu = 0.0
    pd_m = det.expected(p.mean[i, 2:], p.cov[i, 2:, 2:])
    pd_s = det.expected(np.zeros(2), stop.speed_sigma**2 * np.eye(2))
    return xs, Ps, mu, pd_m, pd_s


def test_update_with_a_stopped_mode_is_the_two_mode_mixture():
    f, p, mean, cov, dt, confirmed, p_stop = _stopped_prediction(8)
    tracks = np.array([0, 1, 2, 3, 3, 4, 5])
    rng = np.random.default_rng(8)
    Z = _measure(f.sensor, p.mean[tracks] + rng.normal(scale=0.7, size=(7, 4)), seed=9)
    est = f.update(p, tracks, Z, T)
    P_est = covariances(est.R)
    mixed = []
    for n, (i, y) in enumerate(zip(tracks, Z, strict=True)):
        xs, Ps, mu, pd_m, pd_s = _hand_modes(f, p, mean, cov, dt, p_stop, i)
        mm, Pm, llm = _one_update(f, p.mean[i], p.cov[i], y)
        ms, Pss, lls = _one_update(f, xs, Ps, y)
        w_s, w_m = mu * pd_s * np.exp(lls), (1 - mu) * pd_m * np.exp(llm)
        post = w_s / (w_s + w_m)
        m, P = _mix(post, ms, Pss, mm, Pm)
        assert est.log_likelihood[n] == pytest.approx(np.log(w_s + w_m), abs=1e-7)
        assert est.p_stop[n] == pytest.approx(post, abs=1e-9)
        np.testing.assert_allclose(est.mean[n], m, rtol=1e-8, atol=1e-8)
        np.testing.assert_allclose(P_est[n], P, rtol=1e-7, atol=1e-9)
        mixed.append(post)
    mixed = np.array(mixed)
    assert np.all(mixed[~confirmed[tracks]] == 0.0)  # tentative tracks stay moving
    assert np.any((mixed > 0.05) & (mixed < 0.95))  # a real mixture was merged


# -- miss ---------------------------------------------------------------------------------------


def test_miss_without_negative_information_keeps_the_prediction():
    f = _filter()
    R, z, _, _, dt, confirmed, _ = _tracks(10)
    p = _predict(f, R, z, dt, confirmed=confirmed)
    est = f.miss(p)
    np.testing.assert_array_equal(est.mean, p.mean)
    np.testing.assert_array_equal(est.cov, p.cov)
    np.testing.assert_array_equal(est.R, p.R)
    np.testing.assert_allclose(np.exp(est.log_likelihood), 1 - np.exp(p.ln_pd), rtol=1e-12)
    np.testing.assert_array_equal(est.p_stop, 0.0)


def test_miss_with_negative_information_is_miss_posterior():
    f = _filter(negative_information=True)
    R, z, _, _, dt, confirmed, _ = _tracks(11)
    p = _predict(f, R, z, dt, confirmed=confirmed)
    est = f.miss(p)
    Rm, zm, xm, Pm = miss_posterior(p.mean, p.cov, f.sensor.detection)
    np.testing.assert_array_equal(est.mean, xm)
    np.testing.assert_array_equal(est.cov, Pm)
    np.testing.assert_allclose(est.log_likelihood, p.ln_miss)


@pytest.mark.parametrize("negative_information", [False, True])
def test_miss_with_a_stopped_mode_is_the_two_mode_mixture(negative_information):
    f, p, mean, cov, dt, confirmed, p_stop = _stopped_prediction(12)
    f.negative_information = negative_information
    est = f.miss(p)
    if negative_information:
        _, _, moving_mean, moving_cov = miss_posterior(p.mean, p.cov, f.sensor.detection)
    else:
        moving_mean, moving_cov = p.mean, p.cov
    for i in range(len(p)):
        xs, Ps, mu, pd_m, pd_s = _hand_modes(f, p, mean, cov, dt, p_stop, i)
        w_s, w_m = mu * (1 - pd_s), (1 - mu) * (1 - pd_m)
        m, P = _mix(w_s / (w_s + w_m), xs, Ps, moving_mean[i], moving_cov[i])
        assert est.log_likelihood[i] == pytest.approx(np.log(w_s + w_m), rel=1e-12)
        assert est.p_stop[i] == pytest.approx(w_s / (w_s + w_m), rel=1e-12)
        np.testing.assert_allclose(est.mean[i], m, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(est.cov[i], P, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(covariances(est.R[i : i + 1])[0], P, rtol=1e-9, atol=1e-12)
    # a missed confirmed track becomes more likely stopped (a stopped car is rarely seen)
    assert np.all(est.p_stop[confirmed] > p.stopped.prior[confirmed])


def test_miss_posterior_matches_weighted_samples_with_correlated_position():
    """Another detection law and a position-velocity correlation: the miss moves the position."""
    det = SpeedDetectionModel(p_max=0.9, p_min=0.05, v_ref=3.0)
    mean = np.array([[5.0, -3.0, 1.0, -0.5], [0.0, 10.0, -4.0, 2.0]])
    cov = np.array([np.diag([4.0, 2.0, 1.5, 1.0]), np.diag([1.0, 1.0, 2.0, 2.0])])
    cov[0, 0, 2] = cov[0, 2, 0] = 2.0  # east position and east velocity correlated
    cov[1, 1, 3] = cov[1, 3, 1] = -1.0
    R, z, m_post, P_post = miss_posterior(mean, cov, det)
    rng = np.random.default_rng(20)
    for k in range(2):
        x = rng.multivariate_normal(mean[k], cov[k], size=300_000)
        w = 1.0 - det.pd(np.hypot(x[:, 2], x[:, 3]))
        w /= w.sum()
        m_mc = w @ x
        P_mc = (x - m_mc).T @ ((x - m_mc) * w[:, None])
        np.testing.assert_allclose(m_post[k], m_mc, atol=0.03)
        np.testing.assert_allclose(P_post[k], P_mc, atol=0.05 * np.abs(P_mc).max())
        np.testing.assert_allclose(covariances(R[k : k + 1])[0], P_post[k], rtol=1e-9)
    # the velocity shrinks towards standstill and a correlated position follows it: east down
    # with a positive correlation, north up with a negative one
    assert m_post[0, 0] < mean[0, 0] - 0.2 and m_post[1, 1] > mean[1, 1] + 0.1


def test_miss_posterior_is_the_prior_when_detection_ignores_speed():
    det = SpeedDetectionModel(p_max=0.6, p_min=0.6)
    _, _, mean, cov, *_ = _tracks(13)
    _, _, m, P = miss_posterior(mean, cov, det)
    np.testing.assert_allclose(m, mean, atol=1e-12)
    np.testing.assert_allclose(P, cov, atol=1e-12)


# -- batched = one by one -----------------------------------------------------------------------


@pytest.mark.parametrize("stopped", [False, True])
def test_batched_step_equals_one_track_at_a_time(stopped):
    f = _filter(stopped=stopped, negative_information=True)
    R, z, mean, cov, dt, confirmed, p_stop = _tracks(14)
    extra = {"mean": mean, "cov": cov, "p_stop": p_stop} if stopped else {}
    p = _predict(f, R, z, dt, confirmed=confirmed, **extra)
    tracks = np.array([0, 1, 2, 2, 3, 4, 5])
    Z = _measure(f.sensor, p.mean[tracks], seed=14)
    up, miss = f.update(p, tracks, Z, T), f.miss(p)
    for n, i in enumerate(tracks):
        one = {key: v[i : i + 1] for key, v in extra.items()}
        q = _predict(f, R[i : i + 1], z[i : i + 1], dt[i : i + 1], confirmed=confirmed[i : i + 1],
                      **one)  # fmt: skip
        u1 = f.update(q, [0], Z[n : n + 1], T)
        m1 = f.miss(q)
        for a, b in ((up.mean[n], u1.mean[0]), (up.R[n], u1.R[0]), (up.z[n], u1.z[0]),
                     (miss.mean[i], m1.mean[0]), (miss.cov[i], m1.cov[0])):  # fmt: skip
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)
        assert up.log_likelihood[n] == pytest.approx(u1.log_likelihood[0], rel=1e-12)
        assert up.p_stop[n] == pytest.approx(u1.p_stop[0], rel=1e-12, abs=1e-15)
        assert miss.log_likelihood[i] == pytest.approx(m1.log_likelihood[0], rel=1e-12)
        assert miss.p_stop[i] == pytest.approx(m1.p_stop[0], rel=1e-12, abs=1e-15)


def test_update_rejects_non_finite_measurements():
    f = _filter()
    R, z, _, _, dt, confirmed, _ = _tracks(15)
    p = _predict(f, R, z, dt, confirmed=confirmed)
    with pytest.raises(ValueError, match="measurements must hold finite numbers, got nan"):
        f.update(p, [0], np.array([[np.nan, -0.6]]), T)
