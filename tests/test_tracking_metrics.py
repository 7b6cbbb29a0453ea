"""Tracking metrics against brute force and hand-computed cases."""

import itertools

import numpy as np
import pytest

from topotrack.tracking import (
    AirborneEOSensor,
    ConstantVelocity,
    MultipleHypothesisTracker,
    crossing_truth,
    simulate_scans,
)
from topotrack.tracking.metrics import (
    association_correct,
    clear_mot_matches,
    evaluate_tracking,
    idf1,
)


def _random_case(rng, n_truth, n_tracks, K):
    truth = rng.uniform(0, 10, size=(n_truth, K, 2))
    truth[rng.random((n_truth, K)) < 0.2] = np.nan
    frames = []
    for _ in range(K):
        fr = {}
        for h in range(n_tracks):
            if rng.random() < 0.7:
                fr[100 + h] = rng.uniform(0, 10, size=2)
        frames.append(fr)
    return truth, frames


def _brute_idf1(truth, frames, d):
    ids = sorted({h for fr in frames for h in fr})
    n = truth.shape[0]

    def tp(v, h):
        return sum(1 for k, fr in enumerate(frames) if h in fr and np.all(np.isfinite(truth[v, k]))
                   and np.linalg.norm(truth[v, k] - fr[h]) <= d)

    best = 0
    slots = ids + [None] * n
    for perm in itertools.permutations(slots, n):
        hs = [h for h in perm if h is not None]
        if len(set(hs)) != len(hs):
            continue
        best = max(best, sum(tp(v, h) for v, h in enumerate(perm) if h is not None))
    n_truth = int(np.sum(np.all(np.isfinite(truth), axis=2)))
    n_track = sum(len(fr) for fr in frames)
    return 2 * best / (n_truth + n_track)


@pytest.mark.parametrize("seed", range(12))
def test_idf1_matches_brute_force(seed):
    rng = np.random.default_rng(seed)
    truth, frames = _random_case(rng, int(rng.integers(1, 4)), int(rng.integers(1, 4)), 6)
    got, _ = idf1(truth, frames, max_distance=4.0)
    assert got == pytest.approx(_brute_idf1(truth, frames, 4.0))


def test_hand_computed_swap():
    # two truths moving apart along x; tracks 1 and 2 swap halfway
    truth = np.zeros((2, 4, 2))
    truth[0, :, 1] = 0.0
    truth[1, :, 1] = 10.0
    frames = [{1: [0, 0], 2: [0, 10]}, {1: [0, 0], 2: [0, 10]},
              {2: [0, 0], 1: [0, 10]}, {2: [0, 0], 1: [0, 10]}]
    m, switches = clear_mot_matches(truth, frames, max_distance=1.0)
    assert m.tolist() == [[1, 2], [1, 2], [2, 1], [2, 1]]
    assert switches == 2
    score, match = idf1(truth, frames, max_distance=1.0)
    assert score == pytest.approx(2 * 4 / 16)
    assert association_correct(m, [0.0, 1.0, 2.0, 3.0], 1.5).tolist() == [False, False]
    assert association_correct(m, [0.0, 1.0, 2.0, 3.0], 0.5).tolist() == [False, False]
    assert association_correct(m, [0.0, 1.0, 2.0, 3.0], 2.5).tolist() == [True, True]


def test_previous_match_is_kept_while_valid():
    truth = np.array([[[0.0, 0.0], [0.0, 0.0]]])
    # frame 2: track 5 is farther than track 6 but still inside the radius: no switch
    frames = [{5: [0.1, 0.0]}, {5: [0.9, 0.0], 6: [0.0, 0.0]}]
    m, switches = clear_mot_matches(truth, frames, max_distance=1.0)
    assert m[:, 0].tolist() == [5, 5] and switches == 0


def test_tracker_on_separated_crossing_scores_perfectly():
    truth = crossing_truth(offset=60.0, duration=12.0)
    sensor = AirborneEOSensor(clutter_rate=5.0)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=sensor, seed=0)
    res = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity()).run(scans)
    m = evaluate_tracking(truth_times=truth.times, truth_positions=truth.positions,
                          results=res, max_distance=5.0, t_intersection=truth.t_intersection)
    assert m.id_switches == 0 and m.false_tracks == 0 and m.missed_truths == 0
    assert m.idf1 > 0.9
    assert m.position_rmse < 3.0
    assert m.association_correct.tolist() == [True, True]


def test_bad_input():
    with pytest.raises(ValueError, match="truth must have shape"):
        clear_mot_matches(np.zeros((1, 3, 2)), [{}], max_distance=1.0)
    with pytest.raises(ValueError, match="max_distance must be a finite number > 0"):
        idf1(np.zeros((1, 1, 2)), [{}], max_distance=0.0)
    with pytest.raises(ValueError, match="frame_times must have shape"):
        association_correct(np.zeros((2, 1), int), [0.0], 0.5)


def _chain(tid, rows, t0=0):
    from types import SimpleNamespace as NS

    node = None
    for k, j in enumerate(rows):
        node = NS(track_id=tid, time=float(t0 + k), measurement=j, parent=node)
    return node


def _scans(origins):
    from types import SimpleNamespace as NS

    return [NS(time=float(k), origins=np.array(o)) for k, o in enumerate(origins)]


def test_history_verdict_by_hand():
    from topotrack.tracking.metrics import history_verdict

    scans = _scans([[0, 1]] * 6)
    judge = dict(t_before=3.0, t_after=3.0, n_last=3)
    # right and pure; right but one track once took the other car's measurement (not strict)
    v = history_verdict([_chain(7, [0] * 6), _chain(8, [1] * 6)], scans, **judge)
    assert (v.verdict, v.strict, v.before, v.after) == ("right", True, (7, 8), (7, 8))
    v = history_verdict([_chain(7, [0, 1, 0, 0, 0, 0]), _chain(8, [1, -1, 1, 1, 1, 1])], scans,
                        **judge)
    assert (v.verdict, v.strict) == ("right", False)
    # swapped after the split
    v = history_verdict([_chain(7, [0, 0, 0, 1, 1, 1]), _chain(8, [1, 1, 1, 0, 0, 0])], scans,
                        **judge)
    assert v.verdict == "swapped"
    # lost: a new track took car 1 after the split (its old track deleted: not in the tracks)
    v = history_verdict([_chain(7, [0] * 6), _chain(9, [1, 1, 1], t0=3)], scans, **judge)
    assert v.verdict == "lost" and v.before == (7, None)
    # other: one track held both cars before (merged), then both were held apart
    both = _scans([[0, 1]] * 3 + [[0, 1]] * 3)
    v = history_verdict([_chain(7, [0, 0, 0, 0, 0, 0]), _chain(8, [-1, -1, -1, 1, 1, 1])],
                        both, t_before=3.0, t_after=3.0, n_last=3)
    assert v.verdict == "lost"  # car 1 had no track before: its first detections untaken
    # a tie between two tracks over a vehicle's detections gives no holder
    v = history_verdict([_chain(7, [0, 0, -1, 0, 0, 0]), _chain(8, [-1, -1, 0, 1, 1, 1]),
                         _chain(9, [1, 1, 1, -1, -1, -1])], scans, t_before=3.0, t_after=3.0,
                        n_last=2)
    assert v.before[0] is None and v.verdict == "lost"
    with pytest.raises(ValueError, match="n_last must be an integer >= 1"):
        history_verdict([], scans, t_before=1.0, t_after=2.0, n_last=0)
    with pytest.raises(ValueError, match="t_before must be <= t_after"):
        history_verdict([], scans, t_before=3.0, t_after=2.0)


def test_history_verdict_other_when_one_track_holds_both_cars():
    from topotrack.tracking.metrics import history_verdict

    scans = _scans([[0], [1], [0], [1], [0], [1]])  # the cars are seen one at a time
    v = history_verdict([_chain(7, [0] * 6)], scans, t_before=3.0, t_after=4.0, n_last=1)
    assert (v.verdict, v.before, v.after) == ("other", (7, 7), (7, 7))


def test_metrics_repr_gives_the_scores_not_the_match_array():
    from types import SimpleNamespace as NS

    track = NS(track_id=1, state=np.zeros(4), confirmed=True)
    results = [NS(time=float(k), tracks=[track]) for k in range(121)]
    m = evaluate_tracking(truth_times=np.arange(121.0), truth_positions=np.zeros((1, 121, 2)),
                          results=results, t_intersection=60.0)
    text = repr(m)
    assert text == ("TrackingMetrics(idf1=1.000, id_switches=0, position_rmse=0.000, "
                    "false_tracks=0, missed_truths=0, missed_frames=0, false_frames=0, "
                    "association_correct=[True], matches=<array of 121 scans x 1 truths>)")
