"""Tests of topotrack.experiments.intersection_trial: one intersection trial, end to end."""

import math

import numpy as np
import pytest

from topotrack.experiments.intersection_trial import (
    correction_time,
    run_intersection_trial,
    simulate_trial,
    stop_time,
    track_trial,
)
from topotrack.tracking.metrics import association_correct

SHORT = {"lead_time": 12.0, "duration_after": 12.0}


@pytest.fixture(scope="module")
def records():
    return run_intersection_trial(4, sigma_angle=3e-4, trackers=("kinematic", "behavior"), **SHORT)


def test_correction_time_by_hand():
    t = [0.0, 1.0, 2.0, 3.0, 4.0]
    right = np.array([[3, 4]] * 5)
    assert correction_time(right, t, 1.5) == 0.0
    swapped_then_fixed = np.array([[3, 4], [3, 4], [4, 3], [4, 3], [3, 4]])
    assert correction_time(swapped_then_fixed, t, 1.5) == 2.5
    stays_swapped = np.array([[3, 4], [3, 4], [4, 3], [4, 3], [4, 3]])
    assert math.isnan(correction_time(stays_swapped, t, 1.5))
    # unmatched frames carry the last match; the reference can be before the split
    gap = np.array([[3, 4], [-1, 4], [-1, -1], [4, 3], [-1, -1]])
    assert math.isnan(correction_time(gap, t, 1.5, 0.5))
    assert correction_time(np.array([[3, 4], [4, 3], [-1, -1], [3, 4], [-1, -1]]), t, 1.5,
                           0.5) == 1.5
    # the verdict at the end is association_correct's
    for m in (right, swapped_then_fixed, stays_swapped):
        ok = bool(np.all(association_correct(m, t, 1.5)))
        assert ok == (not math.isnan(correction_time(m, t, 1.5)))
    with pytest.raises(ValueError, match="t_reference must be <= t_intersection"):
        correction_time(right, t, 1.5, 2.0)
    with pytest.raises(ValueError, match="frame_times must have shape"):
        correction_time(right, t[:3], 1.5)


def test_records_are_flat_plain_and_paired(records):
    assert [r["tracker"] for r in records] == ["kinematic", "behavior"]
    keys = {"seed", "sigma_angle", "tracker", "correct", "id_switches", "idf1",
            "correction_time", "position_rmse", "runtime", "clutter_rate", "max_hypotheses"}
    for r in records:
        assert keys <= set(r)
        for v in r.values():
            assert type(v) in (bool, int, float, str)
        assert isinstance(r["correct"], bool) and isinstance(r["id_switches"], int)
        assert 0.0 <= r["idf1"] <= 1.0
        assert r["correct"] == (not math.isnan(r["correction_time"]))
    a, b = records
    for k in ("n_scans", "t_intersection", "t_stop", "turns", "speeder_lane", "seed"):
        assert a[k] == b[k]


def test_same_seed_same_records(records):
    again = run_intersection_trial(4, sigma_angle=3e-4, trackers=("kinematic", "behavior"),
                                   **SHORT)
    for r, s in zip(records, again, strict=True):
        r, s = dict(r), dict(s)
        r.pop("runtime"), s.pop("runtime")
        assert repr(r) == repr(s)  # NaN-safe equality


def test_truth_and_measurements_are_independent_and_repeatable():
    trial_a, keep_a, scans_a, _ = simulate_trial(1, sigma_angle=3e-4, **SHORT)
    trial_b, _, scans_b, _ = simulate_trial(1, sigma_angle=6e-4, **SHORT)
    # another noise level: the same truth and the same detections / clutter draws
    np.testing.assert_array_equal(trial_a.positions, trial_b.positions)
    assert [len(s.measurements) for s in scans_a] == [len(s.measurements) for s in scans_b]
    assert scans_a[0].time >= trial_a.t_intersection - SHORT["lead_time"] - 1e-9
    assert stop_time(trial_a) <= trial_a.t_intersection
    trial_c, *_ = simulate_trial(2, sigma_angle=3e-4, **SHORT)
    assert not np.array_equal(trial_c.knobs["departs"], trial_a.knobs["departs"]) or (
        trial_c.knobs["dwell"] != trial_a.knobs["dwell"])


def test_bad_input():
    with pytest.raises(ValueError, match=r"^seed must be an integer >= 0, got "):
        run_intersection_trial(-1, trackers=("kinematic",))
    with pytest.raises(ValueError, match="trackers must be a sequence of names"):
        run_intersection_trial(0, trackers="kinematic")
    with pytest.raises(ValueError, match="tracker must be 'kinematic' or"):
        run_intersection_trial(0, trackers=("kalman",))
    with pytest.raises(ValueError, match="lead_time must be a finite number > 0"):
        simulate_trial(0, lead_time=0.0)


def test_case_trial_rule():
    from topotrack.experiments.intersection_trial import select_case_trial

    seed, trial, keep, scans, runs = select_case_trial(range(0, 3), sigma_angle=3e-4)
    kin, beh = runs["kinematic"], runs["behavior"]
    assert not kin.right[-1] and beh.right[-1]
    t = np.array([r.time for r in kin.results])
    after = t >= trial.t_intersection
    assert not kin.right[after].all() and not beh.right[after].all()
    with pytest.raises(ValueError, match="no seed in"):
        select_case_trial([], sigma_angle=3e-4)


def test_trackers_agree_until_the_first_behavior_update(models):
    from topotrack.experiments.intersection_trial import simulate_trial

    trial, keep, scans, sensor = simulate_trial(3, sigma_angle=3e-4, lead_time=15.0,
                                                duration_after=20.0)
    kin = track_trial(trial, keep, scans, sensor, tracker="kinematic")
    beh = track_trial(trial, keep, scans, sensor, tracker="behavior", models=models)
    first = beh.behavior_updates[0]
    assert first >= scans[0].time + 10.0
    n_same = 0
    for rk, rb in zip(kin.results, beh.results, strict=True):
        if rk.time >= first:
            break
        assert rk.hypotheses == rb.hypotheses
        for a, b in zip(rk.tracks, rb.tracks, strict=True):
            assert a.track_id == b.track_id
            np.testing.assert_array_equal(a.state, b.state)
        n_same += 1
    assert n_same > 10
