"""Tests of topotrack.tracking.planar: Cartesian and range-bearing measurement models.

Oracles: central differences for the Jacobians, the inverse of the measurement function for
the back-projection, the chi-square law of the simulated noise, the clutter box's area, and
the tracker on a crossing judged by the true origins of the measurements each track took.
"""

import numpy as np
import pytest
from scipy import stats

from topotrack.tracking import (
    CartesianSensor,
    ConstantDetection,
    ConstantVelocity,
    MeasurementModel,
    MultipleHypothesisTracker,
    RangeBearingSensor,
    crossing_truth,
    simulate_scans,
)

STATES = np.array([[10.0, -20.0, 3.0, 1.0], [-150.0, 80.0, 0.0, -2.0], [250.0, 5.0, 9.0, 0.0]])


def _sensors():
    return [CartesianSensor(covariance=[[4.0, 1.0], [1.0, 2.0]], clutter_rate=2.0),
            RangeBearingSensor(position=(-400.0, -300.0), sigma_bearing=2e-3, sigma_range=2.0,
                               clutter_rate=2.0)]  # fmt: skip


@pytest.mark.parametrize("sensor", _sensors(), ids=["cartesian", "range-bearing"])
def test_the_models_satisfy_the_contract_and_their_jacobians_are_derivatives(sensor):
    assert isinstance(sensor, MeasurementModel)
    J = sensor.jacobian(STATES, 0.0)
    for c in range(4):
        e = np.zeros(4)
        e[c] = 1e-4
        fd = sensor.residual(sensor.measure(STATES + e, 0.0), sensor.measure(STATES - e, 0.0))
        np.testing.assert_allclose(J[:, :, c], fd / 2e-4, rtol=1e-6, atol=1e-10)


@pytest.mark.parametrize("sensor", _sensors(), ids=["cartesian", "range-bearing"])
def test_back_projection_inverts_the_measurement(sensor):
    z = sensor.measure(STATES, 0.0)
    np.testing.assert_allclose(sensor.back_project(z, 0.0), STATES[:, :2], rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("sensor", _sensors(), ids=["cartesian", "range-bearing"])
def test_simulated_noise_has_the_models_covariance(sensor):
    rng = np.random.default_rng(0)
    pts = np.repeat(STATES[:1, :2], 20_000, axis=0)
    nu = sensor.residual(sensor.simulate(pts, 0.0, rng), sensor.measure(STATES[:1], 0.0))
    L = sensor.noise_cholesky
    d2 = np.sum(np.linalg.solve(L, nu.T) ** 2, axis=0)  # Mahalanobis: chi-square, 2 dof
    assert stats.kstest(d2, "chi2", args=(2,)).pvalue > 1e-3
    # a height column of the truth does not enter a ground-plane measurement
    a = sensor.simulate(np.c_[STATES[:, :2], [1.0, 2.0, 3.0]], 0.0, np.random.default_rng(1))
    b = sensor.simulate(STATES[:, :2], 0.0, np.random.default_rng(1))
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("sensor", _sensors(), ids=["cartesian", "range-bearing"])
def test_clutter_lies_in_the_box_whose_size_is_the_volume(sensor):
    rng = np.random.default_rng(2)
    z = np.vstack([sensor.sample_clutter(0.0, rng) for _ in range(2000)])
    assert len(z) == pytest.approx(2000 * sensor.clutter_rate, rel=0.05)
    if isinstance(sensor, CartesianSensor):
        assert np.all(np.abs(z) <= sensor.footprint_half_width)
        assert sensor.volume(0.0) == pytest.approx((2 * sensor.footprint_half_width) ** 2)
    else:
        b_c, lo, hi, r_lo, r_hi = sensor.footprint_box(0.0)
        off = sensor.canonical(z - [b_c, 0.0])[:, 0]
        assert off.min() >= lo and off.max() <= hi
        assert z[:, 1].min() >= r_lo and z[:, 1].max() <= r_hi
        # the box holds the footprint: every corner and the centre fall inside it
        w = sensor.footprint_half_width
        xy = sensor.center + w * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]])
        corners = sensor.measure(np.c_[xy, np.zeros((4, 2))], 0.0)
        off = sensor.canonical(corners - [b_c, 0.0])[:, 0]
        assert np.all((off >= lo - 1e-12) & (off <= hi + 1e-12))
        assert sensor.volume(0.0) == pytest.approx((hi - lo) * (r_hi - r_lo))


def test_a_radar_inside_its_footprint_sees_every_bearing():
    r = RangeBearingSensor(position=(10.0, 20.0), footprint_half_width=100.0)
    b_c, lo, hi, r_lo, r_hi = r.footprint_box(0.0)
    assert (lo, hi, r_lo) == (-np.pi, np.pi, 0.0)
    assert r_hi == pytest.approx(np.hypot(110.0, 120.0))


def test_bearing_residual_wraps_and_the_radar_position_is_singular():
    r = RangeBearingSensor()
    nu = r.residual(np.array([np.pi - 0.01, 100.0]), np.array([-np.pi + 0.01, 90.0]))
    np.testing.assert_allclose(nu, [-0.02, 10.0], atol=1e-12)
    with pytest.raises(ValueError, match="states must not stand at the radar's position"):
        r.jacobian(np.zeros((1, 4)), 0.0)
    with pytest.raises(ValueError, match=r"measurements must be \(bearing, range >= 0\)"):
        r.back_project(np.array([[0.1, -5.0]]), 0.0)


def _origins(results, scans):
    """Output track id -> the true origins of the measurements it took."""
    out = {}
    for res, scan in zip(results, scans, strict=True):
        for tr in res.tracks:
            if tr.confirmed and tr.measurement >= 0:
                out.setdefault(tr.track_id, []).append(int(scan.origins[tr.measurement]))
    return out


@pytest.mark.parametrize("seed", [0, 1])
@pytest.mark.parametrize(
    "sensor",
    [CartesianSensor(covariance=np.diag([2.0, 2.0]), clutter_rate=5.0, frame_rate=5.0,
                     detection=ConstantDetection(probability=0.9)),
     RangeBearingSensor(position=(-500.0, -400.0), sigma_bearing=2e-3, sigma_range=1.5,
                        frame_rate=5.0, clutter_rate=5.0)],
    ids=["cartesian", "range-bearing"])  # fmt: skip
def test_the_tracker_follows_two_crossing_targets_with_each_model(sensor, seed):
    # two cars crossing at right angles 8 m apart at closest approach, seen through each
    # measurement model with clutter: two confirmed tracks, each took one car's measurements
    # (a few false alarms allowed), none swapped at the crossing
    truth = crossing_truth(offset=8.0, duration=20.0)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=sensor,
                           seed=seed)
    mht = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity(noise_intensity=1.0))
    results = mht.run(scans)
    final = [t for t in results[-1].tracks if t.confirmed]
    assert len(final) == 2
    used = _origins(results, scans)
    for tr in final:
        origins = np.array(used[tr.track_id])
        car = np.bincount(origins[origins >= 0]).argmax()
        assert np.mean(origins == car) > 0.95  # one car, all along (the crossing included)
        assert np.count_nonzero(origins == car) > 0.7 * len(scans)
        np.testing.assert_allclose(tr.state[:2], truth.positions[car, -1], atol=3.0)
    cars = sorted(np.bincount(np.array(used[t.track_id])[np.array(used[t.track_id]) >= 0]).argmax()
                  for t in final)  # fmt: skip
    assert cars == [0, 1]
