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


def test_replay_gives_the_paths_in_their_order_whatever_their_addresses():
    # a detection simulator draws each path's detection in the order it iterates them; a
    # plain set of paths iterates by memory address, so the same seed gave other detections
    # from one call to the next (the paths' order changed with what else was allocated)
    t = np.array([0.0, 0.5])
    xy = np.zeros((6, 2, 2))
    for k in range(40):
        junk = [object() for _ in range(7 * k)]  # other allocations: other addresses
        _, paths = next(replay(t, xy))
        assert [p.id for p in paths] == ["0", "1", "2", "3", "4", "5"], k
        del junk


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


@pytest.mark.slow
@pytest.mark.sumo
def test_the_same_seed_gives_the_same_detections_in_one_process():
    # the detection simulator draws in the order it iterates the truth's paths; a plain set
    # of paths iterates by memory address, so a second call drew the detections of the two
    # cars in another order (different scans from the same seed)
    from topotrack.experiments.stonesoup_scenario import scenario_detections

    a, _ = scenario_detections(3)
    b, _ = scenario_detections(3)
    assert len(a.scans) == len(b.scans)
    for x, y in zip(a.scans, b.scans, strict=True):
        np.testing.assert_array_equal(x.measurements, y.measurements)
        np.testing.assert_array_equal(x.origins, y.origins)
