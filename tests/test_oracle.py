"""Tests of topotrack.experiments.oracle: the behavior term told the true labels at green."""

from types import SimpleNamespace as NS

import numpy as np
import pytest

from topotrack._validation import ParameterError
from topotrack.experiments.intersection_trial import (
    run_intersection_trial,
    simulate_trial,
    track_trial,
)
from topotrack.experiments.oracle import ORACLE_CERTAINTY, OracleBehaviorTerm
from topotrack.experiments.scenario import make_sensor, make_tracker, parse_tracker
from topotrack.tracking import DampedVelocity


def test_tracker_names():
    assert parse_tracker("oracle") == ("oracle", "persistence", 10.0)
    assert parse_tracker("oracle-summary-w20") == ("oracle", "summary", 20.0)
    # the existing names read as before
    assert parse_tracker("behavior") == ("behavior", "persistence", 10.0)
    assert parse_tracker("kinematic") == ("kinematic", None, None)
    for bad in ("oracles", "kinematic-w10", "oracle-w0"):
        with pytest.raises(ValueError, match="tracker"):
            parse_tracker(bad)


def test_an_oracle_needs_the_truth_and_only_an_oracle_takes_it(models):
    sensor = make_sensor(sigma_angle=3e-4)
    with pytest.raises(ParameterError, match="^truth must be given exactly for an oracle"):
        make_tracker(sensor, tracker="oracle", models=models)
    with pytest.raises(ParameterError, match="^truth must be given exactly for an oracle"):
        make_tracker(sensor, tracker="behavior", models=models,
                     truth={"scans": [], "behavior": [0, 1], "t_switch": 0.0})
    with pytest.raises(ParameterError, match="truth must"):
        make_tracker(sensor, tracker="oracle", models=models, truth={"scans": []})


def _scans(origins_by_time):
    return [NS(time=float(t), origins=np.asarray(o)) for t, o in origins_by_time]


def _chain(taken):
    """Nodes of one track: ``taken`` is [(time, measurement row)], oldest first."""
    node = None
    for t, row in taken:
        node = NS(time=float(t), measurement=row, parent=node)
    return node


@pytest.fixture(scope="module")
def term(model):
    # vehicle 0 is the speeder, vehicle 1 the normal driver; green at t = 10
    scans = _scans([(t, [0, 1, -1]) for t in range(20)])
    return OracleBehaviorTerm(model=model, filter_motion=DampedVelocity(), scans=scans,
                              behavior=[1, 0], t_switch=10.0)


def test_the_label_is_the_vehicle_of_most_of_the_last_five_detections_before_green(term):
    # rows: 0 -> vehicle 0 (speeder), 1 -> vehicle 1 (normal), 2 -> clutter, -1 a miss
    held_0 = [(t, 0) for t in range(10)] + [(t, 1) for t in range(10, 20)]  # swapped after
    assert term.label(_chain(held_0)) == 1  # what it held before green decides, not after
    # early vehicle-1 detections are outside the last five; clutter and misses do not count
    late_switch = [(0, 1), (1, 1), (2, 1), (3, 0), (4, 0), (5, 2), (6, 0), (7, -1), (8, 1),
                   (9, 0), (12, 1)]
    assert term.label(_chain(late_switch)) == 1  # last five vehicle ones: 0, 0, 0, 1, 0
    tie = [(0, 2), (5, 1), (6, 0), (7, 1), (8, 0), (11, 1)]  # 2:2, the latest (vehicle 0)
    assert term.label(_chain(tie)) == 1
    assert term.label(_chain([(2, 1), (4, 1), (12, 0)])) == 0
    assert term.label(_chain([(3, 2), (4, -1), (12, 0)])) is None  # clutter only
    assert term.label(_chain([(11, 0), (12, 0)])) is None  # born after green


def test_after_green_the_posterior_is_the_truth_and_before_it_the_behavior_terms(term, model):
    from topotrack.tracking import BehaviorTerm
    from topotrack.tracking.behavior_term import BehaviorState

    plain = BehaviorTerm(model=model, filter_motion=DampedVelocity())
    node = _chain([(t, 1) for t in range(12)])
    state = BehaviorState(0.0, np.array([0.3, 0.7]), False)
    # not due (updated at t = 9, interval 5): nothing added, the state carries the label
    llr, after = term.score_children([(state._replace(last_update=9.0), 1, node)], scan=None)[0]
    assert llr == 0.0
    np.testing.assert_allclose(after.posterior, [ORACLE_CERTAINTY, 1 - ORACLE_CERTAINTY])
    before = node.parent.parent.parent  # t = 8, before green: the state as the plain term's
    waiting = state._replace(last_update=5.0)
    for t in (term, plain):
        llr, kept = t.score_children([(waiting, 1, before)], scan=None)[0]
        assert llr == 0.0 and kept is waiting


def test_bad_truth_is_refused(model):
    kw = {"model": model, "filter_motion": DampedVelocity(), "t_switch": 1.0}
    with pytest.raises(ParameterError, match="^behavior must hold each vehicle's class"):
        OracleBehaviorTerm(scans=_scans([(0, [0])]), behavior=[0, 2], **kw)
    with pytest.raises(ParameterError, match="^scans must be a non-empty sequence of Scan"):
        OracleBehaviorTerm(scans=[], behavior=[0, 1], **kw)
    with pytest.raises(ParameterError, match="^scans must be a sequence of Scan"):
        OracleBehaviorTerm(scans="scans", behavior=[0, 1], **kw)


@pytest.fixture(scope="module")
def runs(models):
    trial, keep, scans, sensor = simulate_trial(1, sigma_angle=5.5e-4)
    return trial, scans, {name: track_trial(trial, keep, scans, sensor, tracker=name,
                                            models=models)
                          for name in ("kinematic", "behavior", "oracle")}


def test_the_oracle_is_the_behavior_tracker_until_green(runs):
    trial, scans, r = runs
    before = [k for k, s in enumerate(scans) if s.time < trial.t_intersection]
    assert len(before) > 40
    for k in before:
        assert r["oracle"].p_speeder[k] == r["behavior"].p_speeder[k]
        assert r["oracle"].results[k].hypotheses == r["behavior"].results[k].hypotheses


def test_after_green_each_track_believes_its_cars_true_class(runs):
    trial, scans, r = runs
    times = [s.time for s in scans]
    n_checked = 0
    for k, s in enumerate(scans):
        if s.time < trial.t_intersection:
            continue
        shown = {res.node_id: res.track_id for res in r["oracle"].results[k].tracks}
        for nd in r["oracle"].best_tracks[k]:
            # the test's own reading of the track's history: its vehicle detections before green
            held, x = [], nd
            while x is not None:
                if x.time < trial.t_intersection and x.measurement >= 0:
                    v = int(scans[times.index(x.time)].origins[x.measurement])
                    if v >= 0:
                        held.append(v)
                x = x.parent
            if not held:
                continue
            last = held[:5]  # newest first
            vehicle = max(set(last), key=lambda v: (last.count(v), -last.index(v)))
            p = r["oracle"].p_speeder[k][shown[nd.track_id]]
            assert p == pytest.approx(float(trial.behavior[vehicle]), abs=1e-6)
            n_checked += 1
    assert n_checked > 100


def test_the_oracle_keeps_a_swap_apart_that_the_kinematic_tracker_makes(runs):
    # seed 1 at 550 microradians: the kinematic tracker ends swapped; with the labels known the
    # final best hypothesis is right and holds more of the probability than the behavior one
    _, _, r = runs
    assert r["kinematic"].verdict.verdict == "swapped"
    assert r["oracle"].verdict.right
    assert r["oracle"].p_right > r["behavior"].p_right > r["kinematic"].p_right


def test_run_intersection_trial_takes_the_oracle_and_leaves_the_others_alone(models):
    short = {"lead_time": 12.0, "duration_after": 12.0, "sigma_angle": 3e-4}
    both = run_intersection_trial(4, trackers=("kinematic", "behavior", "oracle"), models=models,
                                  **short)
    alone = run_intersection_trial(4, trackers=("kinematic", "behavior"), models=models, **short)
    assert [r["tracker"] for r in both] == ["kinematic", "behavior", "oracle"]
    for a, b in zip(both[:2], alone, strict=True):
        assert {k: repr(v) for k, v in a.items() if k != "runtime"} == {
            k: repr(v) for k, v in b.items() if k != "runtime"}  # repr: nan == nan
    assert both[2]["features"] == "persistence" and both[2]["window"] == 10.0
