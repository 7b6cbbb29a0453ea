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
    for bad in ("kinematic-w5", "behaviour", "behavior-w", "behavior-sample", 3):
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
