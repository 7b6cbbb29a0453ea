"""The compiled pass of a scan (topotrack.tracking._scan via TwoModeFilter.step and .births)
against its oracle, the filter's NumPy methods (predict, gate, miss, update and
birth_information), for every compiled measurement model, both detection models, one or two
modes; and the incremental verdicts (HistoryJudge) against history_verdict on every
hypothesis of real trials.
"""

import numpy as np
import pytest

from topotrack.tracking import (
    AirborneEOSensor,
    CartesianSensor,
    ConstantDetection,
    DampedVelocity,
    RangeBearingSensor,
    StoppedMode,
    TrackStates,
    TwoModeFilter,
)
from topotrack.tracking.filter import ScanStep, birth_information, covariances
from topotrack.tracking.srif import from_moments


def _sensors():
    return {
        "eo": AirborneEOSensor(sigma_angle=3e-4, clutter_rate=1.0, orbit_radius=4000.0,
                               altitude=3000.0),
        "cartesian": CartesianSensor(covariance=[[2.0, 0.4], [0.4, 1.0]]),
        "range-bearing": RangeBearingSensor(position=(-500.0, -300.0), sigma_bearing=2e-3,
                                            sigma_range=1.5),
        "eo-constant-pd": AirborneEOSensor(sigma_angle=3e-4, clutter_rate=1.0,
                                           detection=ConstantDetection(probability=0.8)),
    }


def _states(k, rng, two):
    mean = np.column_stack([rng.uniform(-60, 60, (k, 2)), rng.normal(scale=6.0, size=(k, 2))])
    A = rng.normal(size=(k, 4, 4))
    cov = 0.3 * A @ np.swapaxes(A, 1, 2) + np.diag([2.0, 2.0, 1.0, 1.0])
    infos = [from_moments(m, P) for m, P in zip(mean, cov, strict=True)]
    R, z = np.stack([s.R for s in infos]), np.stack([s.z for s in infos])
    confirmed = rng.random(k) < 0.7
    if not two:
        return TrackStates(R=R, z=z, confirmed=confirmed)
    B = rng.normal(size=(k, 4, 4))
    cov_s = 0.2 * B @ np.swapaxes(B, 1, 2) + np.diag([1.0, 1.0, 0.05, 0.05])
    mean_s = mean + rng.normal(scale=0.5, size=(k, 4))
    mean_s[:, 2:] = 0.0
    return TrackStates(R=R, z=z, confirmed=confirmed, mean=mean, cov=cov,
                       p_stop=np.where(confirmed, rng.uniform(0.0, 0.9, k), 0.0),
                       seen_speed=rng.uniform(0.0, 12.0, k),
                       modes=(mean, cov, mean_s, cov_s))


def _numpy_step(f, states, dt, Z, t, gate, since):
    """The oracle: TwoModeFilter's NumPy methods, as step runs them without the compiled pass."""
    pred = f.predict(states, dt, since_seen=since)
    pairs = np.argwhere(f.gate(pred, Z, t, gate))
    miss = f.miss(pred)
    upd = f.update(pred, pairs[:, 0], Z[pairs[:, 1]], t)
    return pairs, miss, upd


@pytest.mark.parametrize("two", [False, True], ids=["one mode", "stopped mode"])
@pytest.mark.parametrize("name", list(_sensors()))
def test_the_compiled_pass_equals_the_numpy_filter(name, two):
    sensor = _sensors()[name]
    f = TwoModeFilter(sensor=sensor, motion=DampedVelocity(),
                      stopped_mode=StoppedMode() if two else None)
    assert f.compiled
    rng = np.random.default_rng(7)
    states = _states(12, rng, two)
    dt = np.where(rng.random(12) < 0.8, 0.5, 1.0)  # two steps: two motion factors
    since = rng.uniform(0.0, 3.0, 12) if two else None
    t = 30.0
    mean = np.linalg.solve(states.R, states.z[..., None])[..., 0]
    truth = mean[:8, :2] + mean[:8, 2:] * dt[:8, None]  # near 8 of the predictions
    Z = sensor.canonical(sensor.simulate(truth + rng.normal(scale=1.0, size=(8, 2)), t, rng))
    gate = 13.8
    step = f.step(states, dt, Z, t, gate, since_seen=since)
    assert isinstance(step, ScanStep)
    pairs, miss, upd = _numpy_step(f, states, dt, Z, t, gate, since)
    assert len(pairs) >= 8  # the scan gates most tracks
    np.testing.assert_array_equal(step.pairs, pairs)
    k = len(states.R)
    for got, want in ((step.block.R[:k], miss.R), (step.block.z[:k], miss.z),
                      (step.block.mean[:k], miss.mean), (step.block.cov[:k], miss.cov),
                      (step.block.R[k:], upd.R), (step.block.z[k:], upd.z),
                      (step.block.mean[k:], upd.mean), (step.block.cov[k:], covariances(upd.R))):
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())
    np.testing.assert_allclose(step.log_likelihood,
                               np.r_[miss.log_likelihood, upd.log_likelihood], rtol=1e-10)
    np.testing.assert_allclose(step.p_stop, np.r_[miss.p_stop, upd.p_stop], rtol=1e-9,
                               atol=1e-13)
    if two:
        for got, a, b in zip(step.block.modes, miss.modes, upd.modes, strict=True):
            want = np.concatenate([a, b])
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())


@pytest.mark.parametrize("name", list(_sensors()))
def test_compiled_births_equal_birth_information(name):
    sensor = _sensors()[name]
    f = TwoModeFilter(sensor=sensor, motion=DampedVelocity())
    rng = np.random.default_rng(3)
    Z = sensor.canonical(sensor.simulate(rng.uniform(-200, 200, (6, 2)), 12.0, rng))
    R, z, x0, cov = f.births(Z, 12.0, 10.0)
    R0, z0, x00 = birth_information(sensor, Z, 12.0, 10.0)
    np.testing.assert_allclose(x0, x00, rtol=1e-10, atol=1e-7)
    np.testing.assert_allclose(R, R0, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(z, z0, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(cov, covariances(R0), rtol=1e-9, atol=1e-12)


def test_the_judge_equals_history_verdict_on_every_hypothesis_of_real_trials():
    # every scan's best hypothesis and the final ones of two trials, both trackers: the
    # incremental verdict is history_verdict's, field for field
    from topotrack.experiments.intersection_trial import simulate_trial, stop_time, track_trial
    from topotrack.tracking.metrics import HistoryJudge, history_verdict

    checked = 0
    for seed in (5, 6):
        trial, keep, scans, sensor = simulate_trial(seed, sigma_angle=5.5e-4, lead_time=15.0,
                                                    duration_after=20.0)
        run = track_trial(trial, keep, scans, sensor, tracker="kinematic")
        kw = {"t_before": stop_time(trial), "t_after": trial.t_intersection, "n_vehicles": 2}
        judge = HistoryJudge(scans, **kw)
        for k, tracks in enumerate(run.best_tracks):
            if run.results[k].time >= trial.t_intersection:
                assert judge.verdict(tracks, k) == history_verdict(tracks, scans[: k + 1], **kw)
                checked += 1
        for _, tracks in run.final_hypotheses:
            assert judge.verdict(tracks) == history_verdict(tracks, scans, **kw)
            checked += 1
    assert checked > 50
