"""Stone Soup's GNN and JPDA composed on our scans: they track a clean crossing, their
histories read as ours, the behavior wrapper plugs in, settings are checked."""

# Stone Soup is part of the test environment (environment.txt): these tests must run in CI,
# so a missing Stone Soup fails them rather than skipping them.

import numpy as np
import pytest

from topotrack._validation import ParameterError
from topotrack.experiments.stonesoup_peers import PeerSettings, run_peer
from topotrack.tracking import (
    BehaviorTerm,
    CartesianSensor,
    crossing_truth,
    simulate_scans,
)
from topotrack.tracking.metrics import history_verdict


class ToyModel:
    window, frame_rate, n_samples = 4.0, 2.0, 9

    def tempered_log_likelihood(self, speeds):
        m = np.mean(speeds, axis=1)
        return np.column_stack([-0.5 * (m - 5.0) ** 2, -0.5 * (m - 15.0) ** 2])


@pytest.fixture(scope="module")
def crossing():
    truth = crossing_truth(duration=16.0, angle=0.8)
    sensor = CartesianSensor(clutter_rate=0.5)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=sensor, seed=4)
    return scans, sensor


@pytest.mark.slow
@pytest.mark.parametrize("kind,behavior", [("GNN", False), ("JPDA", False), ("GNN", True),
                                           ("JPDA", True)])
def test_peers_track_a_clean_crossing_right(crossing, kind, behavior):
    scans, sensor = crossing
    term = BehaviorTerm(model=ToyModel(), update_interval=2.0) if behavior else None
    run = run_peer(scans, sensor, PeerSettings(kind=kind, motion_noise=0.1, prob_detect=0.9,
                                               behavior=term))
    assert len(run.frames) == len(scans) and run.seconds > 0
    v = history_verdict(run.nodes, scans, t_before=6.0, t_after=10.0, n_vehicles=2)
    assert v.verdict == "right"
    # each node's row is a measurement of its scan, and the output tracks are Stone Soup's
    for node in run.nodes:
        while node is not None:
            k = next(i for i, s in enumerate(scans) if s.time == node.time)
            assert -1 <= node.measurement < len(scans[k].measurements)
            node = node.parent
    assert max(len(t) for t in run.output_tracks) > 10


def test_a_run_over_its_budget_stops(crossing):
    scans, sensor = crossing
    with pytest.raises(TimeoutError, match="budget"):
        run_peer(scans, sensor, PeerSettings(kind="GNN", motion_noise=0.1, prob_detect=0.9),
                 budget=1e-9)


@pytest.mark.parametrize("bad,match", [
    (dict(kind="MFA"), "kind must be one of"),
    (dict(motion_noise=0.0), "motion_noise"),
    (dict(prob_detect=1.0), "prob_detect"),
    (dict(confirmed_misses=0), "confirmed_misses"),
])
def test_settings_are_checked_by_name(bad, match):
    with pytest.raises(ParameterError, match=match):
        PeerSettings(**{"kind": "GNN", "motion_noise": 1.0, "prob_detect": 0.9, **bad})
