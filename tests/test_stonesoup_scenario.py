"""The Stone Soup scenario: the replayed truth, Stone Soup's detections as our scans."""

# Stone Soup is part of the test environment (environment.txt): these tests must run in CI,
# so a missing Stone Soup fails them rather than skipping them.

import numpy as np
import pytest

from topotrack.experiments.stonesoup_scenario import replay


def test_replay_grows_each_path_by_one_state_per_time():
    t = np.array([0.0, 0.5, 1.0])
    xy = np.array([[[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]], [[0.0, 3.0], [0.0, 4.0], [0.0, 5.0]]])
    seen = [(ts, {p.id: (len(p), p[-1].state_vector.ravel().tolist()) for p in paths})
            for ts, paths in replay(t, xy)]
    assert [len(s) for _, s in seen] == [2, 2, 2]
    assert seen[1][1]["0"] == (2, [5.0, 10.0, 0.0, 0.0])  # x, vx, y, vy at 0.5 s
    assert seen[2][1]["1"] == (3, [0.0, 0.0, 5.0, 2.0])
    assert (seen[2][0] - seen[0][0]).total_seconds() == 1.0


@pytest.mark.slow
@pytest.mark.sumo
def test_scenario_detections_are_stonesoup_detections_of_the_sumo_truth():
    from topotrack.experiments.stonesoup_scenario import scenario_detections
    from topotrack.tracking import CartesianSensor
    from topotrack.tracking import stonesoup as bridge

    conv, trial = scenario_detections(5, sigma=1.0, detection_probability=0.9,
                                      clutter_rate=1.0)
    assert isinstance(conv.sensor, CartesianSensor) and len(conv.paths) == 2
    times = np.array([s.time for s in conv.scans])
    truth = bridge.truth_positions(conv.paths, times, start=conv.start)
    err = [np.linalg.norm(s.measurements[j] - truth[s.origins[j], k])
           for k, s in enumerate(conv.scans) for j in np.flatnonzero(s.origins >= 0)]
    # a vehicle's detections sit around its truth with the sensor's 1 m per axis
    assert 0.8 < np.sqrt(np.mean(np.square(err)) / 2) < 1.2
    n = sum(int(np.sum(s.origins >= 0)) for s in conv.scans)
    assert 0.85 * 2 * len(conv.scans) < n < 0.95 * 2 * len(conv.scans)
