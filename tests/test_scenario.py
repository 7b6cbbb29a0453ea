"""Tests of topotrack.experiments.scenario: the paper's sensor, motion models and trackers."""

import pytest

from topotrack.experiments.scenario import (
    make_sensor,
    make_tracker,
    parse_tracker,
    tracker_components,
)


def test_parse_tracker():
    assert parse_tracker("behavior") == ("behavior", "persistence", 10.0)
    assert parse_tracker("behavior-w5") == ("behavior", "persistence", 5.0)
    assert parse_tracker("behavior-summary") == ("behavior", "summary", 10.0)
    assert parse_tracker("behavior-samples-w20") == ("behavior", "samples", 20.0)
    assert parse_tracker("behavior-multi") == ("behavior", "persistence", (5.0, 10.0, 20.0))
    assert parse_tracker("oracle-summary-multi") == ("oracle", "summary", (5.0, 10.0, 20.0))
    for bad in ("kinematic-w5", "behaviour", "behavior-w", "behavior-sample", 3,
                "kinematic-multi", "behavior-multi-w5", "behavior-w5-multi", "behavior-multiple"):
        with pytest.raises(ValueError, match="tracker must be 'kinematic' or 'behavior"):
            parse_tracker(bad)


def test_tracker_components_name_the_parts_of_the_tracker():
    sensor = make_sensor(sigma_angle=2e-4)
    kin = dict(tracker_components(make_tracker(sensor, tracker="kinematic")))
    beh = dict(tracker_components(make_tracker(sensor, tracker="behavior-summary-w5")))
    assert "behavior estimation" not in kin
    assert beh["behavior estimation"] == "BehaviorTerm(window=5, update_interval=5)"
    assert beh["behavior features"] == "smoothed speed -> (mean, max)"  # the shipped models
    assert "sigma_angle=0.0002" in kin["sensor"]


def test_a_multi_tracker_combines_the_three_windows_with_equal_weights(models):
    from topotrack.tracking import BehaviorExperts, BehaviorTerm

    mht = make_tracker(make_sensor(sigma_angle=2e-4), tracker="behavior-multi", models=models)
    (term,) = mht.terms
    assert isinstance(term, BehaviorExperts) and term.windows == (5.0, 10.0, 20.0)
    assert term.weights.tolist() == pytest.approx([1 / 3] * 3)
    assert all(type(t) is BehaviorTerm and t.update_interval == 5.0 for t in term.terms)
    parts = dict(tracker_components(mht))
    assert parts["behavior estimation"].startswith("BehaviorExperts(0.333 x BehaviorTerm(window=5")
    assert parts["behavior features"] == "smoothed speed -> sublevel_diagrams -> BinnedDiagram"


def test_one_expert_of_weight_one_is_the_behavior_tracker_bit_for_bit(models):
    # wiring: the wrapper adds w * llr to the score, and 1.0 * llr is llr, so the tracker
    # with the default term wrapped alone must make every hypothesis of the default tracker
    from topotrack.experiments.intersection_trial import simulate_trial
    from topotrack.tracking import BehaviorExperts

    _, _, scans, sensor = simulate_trial(2, sigma_angle=5.5e-4, lead_time=12.0,
                                         duration_after=12.0)
    plain = make_tracker(sensor, tracker="behavior", models=models)
    (term,) = plain.terms
    wrapped = make_tracker(sensor, tracker="behavior", models=models)
    wrapped.terms = (BehaviorExperts(terms=[term], weights=[1.0]),)
    halved = make_tracker(sensor, tracker="behavior", models=models)
    halved.terms = (BehaviorExperts(terms=[term], weights=[0.5]),)  # the test can tell
    for tracker in (plain, wrapped, halved):
        tracker.reset()
    differ = 0
    for scan in scans:
        a, b, c = plain.step(scan), wrapped.step(scan), halved.step(scan)
        assert a.hypotheses == b.hypotheses
        assert [h.probability for h in plain.hypotheses_] == [
            h.probability for h in wrapped.hypotheses_]
        differ += a.hypotheses != c.hypotheses
    assert differ > 0


def test_trials_run_the_multi_trackers(models):
    from topotrack.experiments.intersection_trial import run_intersection_trial

    short = {"lead_time": 12.0, "duration_after": 12.0, "sigma_angle": 3e-4}
    records = run_intersection_trial(4, trackers=("behavior", "behavior-multi", "oracle-multi"),
                                     models=models, **short)
    assert [r["tracker"] for r in records] == ["behavior", "behavior-multi", "oracle-multi"]
    assert records[1]["features"] == "persistence" and records[1]["window"] != records[1]["window"]
    assert records[0]["window"] == 10.0
