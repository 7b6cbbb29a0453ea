"""EO sensor model, detection model and the seeded scan generator."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from topotrack.tracking import (
    CLUTTER,
    AirborneEOSensor,
    PlanarTerrain,
    SpeedDetectionModel,
    crossing_truth,
    simulate_scans,
    stop_and_go_truth,
)


def _sloped():
    return AirborneEOSensor(terrain=PlanarTerrain(height0=15.0, slope=(0.03, -0.02)))


def test_jacobian_matches_finite_differences():
    s = _sloped()
    rng = np.random.default_rng(0)
    X = np.column_stack([rng.uniform(-300, 300, (20, 2)), rng.normal(0, 5, (20, 2))])
    J = s.jacobian(X, 12.0)
    h = 1e-3
    for c in range(4):
        d = np.zeros(4)
        d[c] = h
        fd = (s.measure(X + d, 12.0) - s.measure(X - d, 12.0)) / (2 * h)
        np.testing.assert_allclose(J[:, :, c], fd, rtol=1e-6, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(x=st.floats(-300, 300), y=st.floats(-300, 300), t=st.floats(0, 600))
def test_back_projection_inverts_measurement(x, y, t):
    s = _sloped()
    z = s.measure(np.array([x, y, 0.0, 0.0]), t)
    np.testing.assert_allclose(s.back_project(z, t), [x, y], atol=1e-6)


def test_hand_computed_angles():
    s = AirborneEOSensor(orbit_radius=4000.0, altitude=3000.0)
    az, el = s.measure(np.zeros(4), 0.0)
    assert az == pytest.approx(np.pi)
    assert el == pytest.approx(-np.arctan2(3000.0, 4000.0))
    assert s.residual(np.array([np.pi - 0.01, 0.0]), np.array([-np.pi + 0.01, 0.0]))[
        0
    ] == pytest.approx(-0.02)


def test_expected_detection_probability_matches_monte_carlo():
    m = SpeedDetectionModel(p_max=0.9, p_min=0.05, v_ref=3.0)
    rng = np.random.default_rng(1)
    mu = np.array([1.5, -2.0])
    A = np.array([[2.0, 0.5], [0.0, 1.0]])
    S = A @ A.T
    v = rng.multivariate_normal(mu, S, size=400_000)
    mc = m.pd(np.hypot(v[:, 0], v[:, 1])).mean()
    assert m.expected(mu, S) == pytest.approx(mc, abs=3e-3)
    assert m.expected(mu, np.zeros((2, 2))) == pytest.approx(m.pd(np.hypot(*mu)))
    assert m.pd(0.0) == pytest.approx(0.05)


def test_clutter_poisson_and_inside_footprint_box():
    s = AirborneEOSensor(clutter_rate=7.0)
    rng = np.random.default_rng(3)
    counts = []
    az_c, lo, hi, elo, ehi = s.footprint_box(50.0)
    for _ in range(2000):
        c = s.sample_clutter(50.0, rng)
        counts.append(len(c))
        off = (c[:, 0] - az_c + np.pi) % (2 * np.pi) - np.pi
        assert np.all((off >= lo) & (off <= hi) & (c[:, 1] >= elo) & (c[:, 1] <= ehi))
    assert np.mean(counts) == pytest.approx(7.0, abs=0.2)
    assert np.var(counts) == pytest.approx(7.0, rel=0.15)
    assert s.volume(50.0) == pytest.approx((hi - lo) * (ehi - elo))


def test_scans_are_seeded_and_carry_truth_origins():
    truth = crossing_truth(duration=10.0)
    s = AirborneEOSensor(sigma_angle=1e-4, clutter_rate=3.0)
    a = simulate_scans(times=truth.times, positions=truth.positions, sensor=s, seed=5)
    b = simulate_scans(times=truth.times, positions=truth.positions, sensor=s, seed=5)
    c = simulate_scans(times=truth.times, positions=truth.positions, sensor=s, seed=6)
    assert len(a) == 51 and a[-1].time == pytest.approx(10.0)
    same = [x.measurements.tobytes() == y.measurements.tobytes() for x, y in zip(a, b, strict=True)]
    diff = [x.measurements.tobytes() != y.measurements.tobytes() for x, y in zip(a, c, strict=True)]
    assert all(same) and any(diff)
    # a measurement attributed to vehicle i lies within 5 sigma of its true angles
    for scan in a:
        for zj, o in zip(scan.measurements, scan.origins, strict=True):
            if o != CLUTTER:
                i = np.argmin(np.abs(truth.times - scan.time))
                true = s.measure(np.r_[truth.positions[o, i], 0.0, 0.0], scan.time)
                assert np.all(np.abs(s.residual(zj, true)) < 5e-4)


def test_stopped_vehicles_are_rarely_detected():
    truth = stop_and_go_truth(stop=20.0)
    s = AirborneEOSensor(clutter_rate=0.0, detection=SpeedDetectionModel(p_max=0.95, p_min=0.02))
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=s, seed=0)
    v = np.gradient(truth.positions[0, :, 0], truth.times)
    stopped = [sc for sc in scans if abs(np.interp(sc.time, truth.times, v)) < 1e-9]
    moving = [sc for sc in scans if abs(np.interp(sc.time, truth.times, v)) > 8.0]
    rate = lambda scs: np.mean([np.sum(sc.origins == 0) for sc in scs])  # noqa: E731
    assert len(stopped) > 50 and len(moving) > 20
    assert rate(stopped) < 0.1
    assert rate(moving) > 0.85


def test_type_features_follow_confusion_rows():
    truth = crossing_truth(duration=20.0)
    s = AirborneEOSensor(clutter_rate=2.0)
    C = np.array([[0.8, 0.2], [0.3, 0.7]])
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=s, seed=2,
                           target_types=[0, 1], type_confusion=C,
                           false_target_features=[0.5, 0.5])
    f = np.concatenate([sc.features for sc in scans])
    o = np.concatenate([sc.origins for sc in scans])
    assert np.mean(f[o == 0] == 0) == pytest.approx(0.8, abs=0.07)
    assert np.mean(f[o == 1] == 1) == pytest.approx(0.7, abs=0.07)


def test_bad_input():
    truth = crossing_truth(duration=2.0)
    s = AirborneEOSensor()
    with pytest.raises(ValueError, match="positions must have shape"):
        simulate_scans(times=truth.times, positions=truth.positions[:, :-1], sensor=s, seed=0)
    with pytest.raises(ValueError, match="strictly increasing"):
        simulate_scans(times=truth.times[::-1], positions=truth.positions, sensor=s, seed=0)
    with pytest.raises(ValueError,
                       match=r"sigma_angle must be a finite number in \(0, 0.1\], got -1.0"):
        AirborneEOSensor(sigma_angle=-1.0)
    with pytest.raises(ValueError, match="p_min <= p_max < 1"):
        SpeedDetectionModel(p_max=0.5, p_min=0.6)
    with pytest.raises(ValueError, match="target_types"):
        simulate_scans(times=truth.times, positions=truth.positions, sensor=s, seed=0,
                       target_types=[0, 5], type_confusion=np.eye(2))
