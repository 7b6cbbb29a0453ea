"""Tests of the tracker's seams: the contracts, a toy measurement model, the parts, the builder.

A measurement model written here (a camera looking straight down, measuring pixel
coordinates) plugs into the tracker, the scan simulator and the behavior training by
satisfying the MeasurementModel contract; the tracker's parts are swapped and checked.
"""

import numpy as np
import pytest

from topotrack.tracking import (
    Association,
    BehaviorTerm,
    ConstantDetection,
    ConstantVelocity,
    DampedVelocity,
    MeasurementModel,
    MultipleHypothesisTracker,
    OutputLabels,
    StoppedMode,
    TrackManagement,
    TwoModeFilter,
    build_tracker,
    crossing_truth,
    simulate_scans,
)
from topotrack.tracking.contracts import check_part


class PixelCamera:
    """A nadir camera: pixel (column, row) = (x - x0, y0 - y) / gsd, noise in pixels."""

    ndim_measurement = 2
    frame_rate = 5.0
    clutter_rate = 3.0

    def __init__(self, gsd=0.25, sigma_px=4.0, corner=(-300.0, 300.0), size=2400):
        self.gsd, self.sigma_px = gsd, sigma_px
        self.corner = np.asarray(corner, dtype=float)
        self.size = size
        self.detection = ConstantDetection(probability=0.9)

    @property
    def noise_cholesky(self):
        return self.sigma_px * np.eye(2)

    def measure(self, states, t):
        s = np.asarray(states, dtype=float)
        return np.stack([(s[..., 0] - self.corner[0]) / self.gsd,
                         (self.corner[1] - s[..., 1]) / self.gsd], axis=-1)

    def jacobian(self, states, t):
        s = np.asarray(states, dtype=float)
        J = np.zeros(s.shape[:-1] + (2, 4))
        J[..., 0, 0] = 1.0 / self.gsd
        J[..., 1, 1] = -1.0 / self.gsd
        return J

    def canonical(self, measurements):
        return np.array(measurements, dtype=float)

    def residual(self, measured, predicted):
        return np.asarray(measured, dtype=float) - np.asarray(predicted, dtype=float)

    def back_project(self, measurements, t):
        z = np.asarray(measurements, dtype=float)
        return np.stack([self.corner[0] + self.gsd * z[..., 0],
                         self.corner[1] - self.gsd * z[..., 1]], axis=-1)

    def volume(self, t):
        return float(self.size**2)

    def sample_clutter(self, t, rng):
        return rng.uniform(0, self.size, size=(int(rng.poisson(self.clutter_rate)), 2))

    def simulate(self, points, t, rng):
        p = np.asarray(points, dtype=float)[:, :2]
        z = self.measure(np.c_[p, np.zeros_like(p)], t)
        return z + self.sigma_px * rng.standard_normal(z.shape)


def test_a_toy_measurement_model_drives_the_tracker():
    camera = PixelCamera()
    assert isinstance(camera, MeasurementModel)
    truth = crossing_truth(offset=10.0, duration=16.0)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=camera, seed=4)
    assert scans[0].measurements.shape[1] == 2 and scans[0].volume == 2400.0**2
    results = build_tracker(camera, motion=ConstantVelocity(noise_intensity=1.0)).run(scans)
    final = [t for t in results[-1].tracks if t.confirmed]
    assert len(final) == 2
    # the state is in metres on the ground, whatever the measurement space
    ends = sorted(final, key=lambda t: t.state[0])
    want = sorted(truth.positions[:, -1], key=lambda p: p[0])
    for tr, p in zip(ends, want, strict=True):
        np.testing.assert_allclose(tr.state[:2], p, atol=2.0)
    for res, scan in zip(results, scans, strict=True):  # every taken measurement is a car's
        for tr in res.tracks:
            if tr.confirmed and tr.measurement >= 0:
                assert scan.origins[tr.measurement] >= 0 or res.time < 2.0


def test_the_behavior_training_filter_takes_any_measurement_model():
    from topotrack.experiments.behavior_training import training_filter

    camera = PixelCamera()
    camera.frame_rate = 2.0
    t = np.arange(41) / 2.0
    speed = 8.0 + 2.0 * np.sin(t / 3.0)
    x = np.cumsum(speed) / 2.0 - 50.0
    xy = np.stack([np.c_[x, np.zeros_like(x)], np.c_[np.zeros_like(x), -x]])
    v = np.stack([speed, speed])
    est = training_filter(xy, v, camera, ConstantVelocity(noise_intensity=2.0),
                          np.random.default_rng(0))
    # after a few seconds the filtered speed follows the true one to within a metre per second
    err = np.hypot(est[:, 10:, 2], est[:, 10:, 3]) - v[:, 10:]
    assert np.sqrt(np.mean(err**2)) < 1.0


def test_a_part_without_a_contract_member_is_refused_by_name():
    NoSimulate = type("NoSimulate", (), {k: v for k, v in vars(PixelCamera).items()
                                         if k not in ("simulate", "__dict__", "__weakref__")})
    with pytest.raises(ValueError, match="sensor must be a measurement model .* without simulate"):
        MultipleHypothesisTracker(sensor=NoSimulate(), motion=ConstantVelocity())
    with pytest.raises(ValueError, match="sensor and motion must be given .* motion=None"):
        MultipleHypothesisTracker(sensor=PixelCamera(), motion=None)
    with pytest.raises(ValueError, match="motion must be a motion model .* transition"):
        MultipleHypothesisTracker(sensor=PixelCamera(), motion="constant velocity")
    with pytest.raises(ValueError, match="stopped_mode must be a mode model"):
        MultipleHypothesisTracker(sensor=PixelCamera(), motion=ConstantVelocity(), stopped_mode=5)
    with pytest.raises(ValueError, match="terms must be a sequence of ScoreTerm .* at index 0"):
        MultipleHypothesisTracker(sensor=PixelCamera(), motion=ConstantVelocity(), terms=[5])
    with pytest.raises(ValueError, match="negative_information needs a detection model"):
        MultipleHypothesisTracker(sensor=PixelCamera(), motion=ConstantVelocity(),
                                  negative_information=True)
    assert check_part(PixelCamera(), MeasurementModel, "sensor").gsd == 0.25


def test_the_parts_pass_in_and_their_numbers_live_in_them():
    camera = PixelCamera()
    filt = TwoModeFilter(sensor=camera, motion=DampedVelocity(), stopped_mode=StoppedMode())
    manage = TrackManagement(max_hypotheses=4, deletion_drop=30.0)
    mht = MultipleHypothesisTracker(filter=filt, management=manage,
                                    association=Association(k_best=2), labels=OutputLabels())
    assert mht.sensor is camera and mht.stopped_mode is filt.stopped_mode
    assert mht.max_hypotheses == 4 and mht.association.k_best == 2
    truth = crossing_truth(offset=10.0, duration=6.0)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=camera, seed=0)
    res = mht.run(scans)
    assert max(len(r.hypotheses) for r in res) == 4
    # a number given beside the part that owns it is ambiguous: refused, not dropped
    with pytest.raises(ValueError, match="max_hypotheses must not be given with management="):
        MultipleHypothesisTracker(filter=filt, management=manage, max_hypotheses=10)
    with pytest.raises(ValueError, match="stopped_mode, max_iterations must not be given with"):
        MultipleHypothesisTracker(filter=filt, stopped_mode=None, max_iterations=3)
    with pytest.raises(ValueError, match="motion must be the filter's motion"):
        MultipleHypothesisTracker(filter=filt, motion=DampedVelocity())
    with pytest.raises(ValueError, match="sensor and motion must be given"):
        MultipleHypothesisTracker(sensor=camera)


def test_swapping_the_default_parts_for_equal_ones_changes_nothing():
    camera = PixelCamera()
    truth = crossing_truth(offset=10.0, duration=8.0)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=camera, seed=2)
    a = MultipleHypothesisTracker(sensor=camera, motion=ConstantVelocity(), deletion_drop=20.0,
                                  k_best=3).run(scans)
    b = MultipleHypothesisTracker(
        filter=TwoModeFilter(sensor=camera, motion=ConstantVelocity()),
        management=TrackManagement(deletion_drop=20.0), association=Association(k_best=3),
    ).run(scans)
    for ra, rb in zip(a, b, strict=True):
        assert ra.hypotheses == rb.hypotheses
        assert [t.state.tobytes() for t in ra.tracks] == [t.state.tobytes() for t in rb.tracks]


def test_build_tracker_composes_the_behavior_term_with_the_trackers_motion(models):
    from topotrack.experiments.scenario import make_sensor

    motion = DampedVelocity(noise_intensity=12.0)
    model = models.get(features="persistence", window=10.0)
    mht = build_tracker(make_sensor(sigma_angle=3e-4), motion=motion, stopped_mode=StoppedMode(),
                        behavior=model, update_interval=4.0, deletion_drop=30.0)
    (term,) = mht.terms
    assert isinstance(term, BehaviorTerm) and term.model is model
    assert term.smoother.filter_motion is motion and term.update_interval == 4.0
    assert mht.management.deletion_drop == 30.0 and mht.motion is motion
    with pytest.raises(TypeError, match="behavior must be a behavior model"):
        build_tracker(make_sensor(sigma_angle=3e-4), behavior="persistence")
    # numbers left at their defaults are not passed, so a part passed in keeps its own
    mht = build_tracker(PixelCamera(), management=TrackManagement(max_hypotheses=3))
    assert mht.max_hypotheses == 3
