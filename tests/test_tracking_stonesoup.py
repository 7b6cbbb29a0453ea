"""The Stone Soup bridge: models against Stone Soup's own, detections and tracks both ways, the
round trip through our MHT judged by Stone Soup's metrics beside our verdict."""

# Stone Soup is part of the test environment (environment.txt): these tests must run in CI,
# so a missing Stone Soup fails them rather than skipping them.

import datetime

import numpy as np
import pytest
from stonesoup.models.measurement.linear import LinearGaussian
from stonesoup.models.measurement.nonlinear import (
    CartesianToBearingRange,
    CartesianToElevationBearing,
)
from stonesoup.models.transition.linear import (
    CombinedLinearGaussianTransitionModel,
)
from stonesoup.models.transition.linear import (
    ConstantVelocity as SSConstantVelocity,
)
from stonesoup.simulator.simple import (
    MultiTargetGroundTruthSimulator,
    SimpleDetectionSimulator,
)
from stonesoup.types.array import StateVector
from stonesoup.types.detection import Detection
from stonesoup.types.state import GaussianState, State
from stonesoup.types.track import Track

from topotrack._validation import ParameterError
from topotrack.tracking import (
    AirborneEOSensor,
    CartesianSensor,
    ConstantVelocity,
    RangeBearingSensor,
    build_tracker,
    crossing_truth,
    simulate_scans,
)
from topotrack.tracking import stonesoup as bridge
from topotrack.tracking.metrics import history_verdict

T0 = datetime.datetime(2026, 1, 1)
RNG = np.random.default_rng(3)
STATES = np.column_stack([RNG.uniform(-200, 200, (20, 2)), RNG.uniform(-10, 10, (20, 2))])


def _ss_vector(state, n=4):
    return StateVector(bridge.stonesoup_state(state, ndim_state=n))


# ------------------------------------------------------------------ models, against Stone Soup
def test_cartesian_model_is_stonesoup_linear_gaussian():
    model = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.array([[4.0, 1.0],
                                                                               [1.0, 2.0]]))
    ours = bridge.sensor_from_stonesoup(model, clutter_rate=1.0)
    assert isinstance(ours, CartesianSensor)
    np.testing.assert_allclose(ours.noise_cholesky @ ours.noise_cholesky.T, model.covar())
    for x in STATES:
        np.testing.assert_allclose(ours.measure(x[None], 0.0)[0],
                                   np.asarray(model.function(State(_ss_vector(x)))).ravel())


def test_bearing_range_model_is_stonesoups():
    model = CartesianToBearingRange(ndim_state=4, mapping=(0, 2),
                                    noise_covar=np.diag([1e-6, 4.0]),
                                    translation_offset=StateVector([30.0, -500.0]))
    ours = bridge.sensor_from_stonesoup(model, clutter_rate=1.0)
    assert isinstance(ours, RangeBearingSensor)
    assert ours.position.tolist() == [30.0, -500.0]
    for x in STATES:
        ss = State(_ss_vector(x))
        np.testing.assert_allclose(ours.measure(x[None], 0.0)[0],
                                   np.asarray(model.function(ss), dtype=float).ravel(),
                                   atol=1e-12)
        J = np.asarray(model.jacobian(ss), dtype=float)[:, [0, 2, 1, 3]]
        # Stone Soup differentiates nonlinear models numerically: agreement to ~1e-5
        np.testing.assert_allclose(ours.jacobian(x[None], 0.0)[0], J, rtol=0,
                                   atol=1e-4 * np.abs(J).max())


def test_elevation_bearing_model_is_stonesoups_and_the_eo_sensors():
    platform = np.array([4000.0, 300.0, 3000.0])
    model = CartesianToElevationBearing(ndim_state=6, mapping=(0, 2, 4),
                                        noise_covar=np.eye(2) * 1e-8,
                                        translation_offset=StateVector(list(platform)))
    ours = bridge.sensor_from_stonesoup(model, clutter_rate=1.0)
    eo = AirborneEOSensor(orbit_radius=float(np.hypot(*platform[:2])),
                          orbit_phase=float(np.arctan2(platform[1], platform[0])),
                          altitude=3000.0)
    np.testing.assert_allclose(eo.platform_position(0.0), platform)
    for x in STATES:
        ss = State(_ss_vector(x, 6))
        z = ours.measure(x[None], 0.0)[0]
        np.testing.assert_allclose(z, np.asarray(model.function(ss), dtype=float).ravel(),
                                   atol=1e-12)
        np.testing.assert_allclose(z[::-1], eo.measure(x[None], 0.0)[0], atol=1e-12)
        J = np.asarray(model.jacobian(ss), dtype=float)[:, [0, 2, 1, 3]]
        np.testing.assert_allclose(ours.jacobian(x[None], 0.0)[0], J, rtol=0,
                                   atol=1e-3 * np.abs(J).max())
        np.testing.assert_allclose(ours.back_project(z[None], 0.0)[0], x[:2], atol=1e-6)


def test_elevation_bearing_jacobian_by_central_differences():
    s = bridge.ElevationBearingSensor(platform_times=[0.0, 10.0],
                                      platform_positions=[[4000, 0, 3000], [0, 4000, 3000]],
                                      covariance=np.eye(2) * 1e-8)
    x = np.array([[12.0, -40.0, 3.0, 1.0]])
    J = s.jacobian(x, 5.0)[0]
    h = 1e-4
    for i in range(4):
        e = np.zeros(4)
        e[i] = h
        num = (s.measure(x + e, 5.0) - s.measure(x - e, 5.0))[0] / (2 * h)
        np.testing.assert_allclose(J[:, i], num, atol=1e-10)
    np.testing.assert_allclose(s.platform_position(5.0), [2000, 2000, 3000])


@pytest.mark.parametrize("make", [
    lambda: LinearGaussian(ndim_state=4, mapping=(2, 0), noise_covar=np.eye(2)),
    lambda: CartesianToBearingRange(ndim_state=4, mapping=(0, 2), noise_covar=np.eye(2),
                                    rotation_offset=StateVector([0.0, 0.0, 0.3])),
    lambda: CartesianToBearingRange(ndim_state=4, mapping=(0, 2),
                                    noise_covar=np.array([[1.0, 0.1], [0.1, 1.0]])),
])
def test_models_that_do_not_convert_are_refused_by_name(make):
    with pytest.raises(ParameterError, match="model"):
        bridge.sensor_from_stonesoup(make(), clutter_rate=1.0)


# ------------------------------------------------------------------ detections both ways
@pytest.mark.parametrize("sensor", [
    CartesianSensor(covariance=[[4.0, 0.0], [0.0, 1.0]], clutter_rate=3.0),
    RangeBearingSensor(position=(-800.0, 100.0), clutter_rate=3.0),
    AirborneEOSensor(sigma_angle=3e-4, clutter_rate=3.0, frame_rate=2.0),
])
def test_scans_round_trip_through_stonesoup_detections(sensor):
    truth = crossing_truth(duration=4.0)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=sensor, seed=1)
    paths = bridge.paths_from_truth(truth.times, truth.positions, start=T0)
    dets = bridge.detections_from_scans(scans, sensor, start=T0, paths=paths)
    back = bridge.scans_from_detections(dets, clutter_rate=sensor.clutter_rate,
                                        clutter_volume=scans[0].volume, paths=paths)
    assert len(back.scans) == len(scans)
    for ours, theirs, rows in zip(scans, back.scans, back.detections, strict=True):
        assert theirs.time == pytest.approx(ours.time)
        keys = [d.metadata["key"][1] for d in rows]
        Z = np.asarray(ours.measurements)[keys]
        if isinstance(sensor, AirborneEOSensor):
            Z = Z[:, ::-1]  # Stone Soup's (elevation, bearing)
        np.testing.assert_allclose(theirs.measurements, Z, atol=1e-12)
        assert theirs.origins.tolist() == np.asarray(ours.origins)[keys].tolist()
    if isinstance(sensor, AirborneEOSensor):  # the platform moved, scan by scan
        for s in scans:
            np.testing.assert_allclose(back.sensor.platform_position(s.time),
                                       sensor.platform_position(s.time), atol=1e-9)


def test_detections_with_mixed_models_or_times_are_refused():
    a = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.eye(2))
    b = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=2 * np.eye(2))
    t1 = T0 + datetime.timedelta(seconds=1)
    with pytest.raises(ParameterError, match="noise covariance"):
        bridge.scans_from_detections(
            [(T0, {Detection([[0.0], [0.0]], timestamp=T0, measurement_model=a)}),
             (t1, {Detection([[0.0], [0.0]], timestamp=t1, measurement_model=b)})],
            clutter_rate=1.0, clutter_volume=1.0)
    with pytest.raises(ParameterError, match="increasing time"):
        bridge.scans_from_detections(
            [(t1, set()), (T0, {Detection([[0.0], [0.0]], timestamp=T0, measurement_model=a)})],
            clutter_rate=1.0, clutter_volume=1.0)
    with pytest.raises(ParameterError, match="clutter_volume"):
        bridge.scans_from_detections([(T0, set())], clutter_rate=1.0, clutter_volume=0.0)


# ------------------------------------------------------------------ metrics: oracles
def test_truth_as_tracks_scores_perfectly_and_a_missing_truth_costs_the_cutoff():
    truth = crossing_truth(duration=4.0)
    paths = bridge.paths_from_truth(truth.times, truth.positions, start=T0)
    tracks = {Track(list(p.states), id=f"t{i}") for i, p in enumerate(paths)}
    m = bridge.stonesoup_metrics(tracks, paths, ospa_cutoff=10.0)
    assert m.ospa == pytest.approx(0.0, abs=1e-9)
    assert (m.completeness, m.ambiguity, m.spuriousness) == (1.0, 1.0, 0.0)
    one = {t for t in tracks if t.id == "t0"}
    m1 = bridge.stonesoup_metrics(one, paths, ospa_cutoff=10.0, ospa_order=1.0)
    assert m1.ospa == pytest.approx(5.0)  # (0 + c) / 2 at every time
    assert m1.completeness == pytest.approx(0.5)


# ------------------------------------------------------------------ the round trip
def _stonesoup_scenario(seed, *, clutter=2.0, pd=0.95):
    q = 0.01
    transition = CombinedLinearGaussianTransitionModel([SSConstantVelocity(q),
                                                        SSConstantVelocity(q)], seed=seed)
    pre = [StateVector([-100, 10, -40, 4]), StateVector([-100, 10, 40, -4])]
    gt = MultiTargetGroundTruthSimulator(
        transition_model=transition, initial_state=GaussianState(StateVector([0, 0, 0, 0]),
                                                                 np.eye(4)),
        timestep=datetime.timedelta(seconds=0.5), number_steps=41, birth_rate=0.0,
        death_probability=0.0, preexisting_states=pre, seed=seed + 1)
    model = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.eye(2) * 2.0,
                           seed=seed + 2)
    det = SimpleDetectionSimulator(groundtruth=gt, measurement_model=model,
                                   meas_range=np.array([[-150, 150], [-150, 150]]),
                                   detection_probability=pd, clutter_rate=clutter,
                                   seed=seed + 3)
    items = [(ts, set(d)) for ts, d in det]
    paths = sorted(gt.groundtruth_paths, key=lambda p: float(p.states[0].state_vector[2, 0]))
    rate, volume = bridge.clutter_of(det)
    conv = bridge.scans_from_detections(items, clutter_rate=rate, clutter_volume=volume,
                                        detection_probability=pd, paths=paths)
    return conv, q


@pytest.mark.slow
def test_stonesoup_simulation_through_our_mht_judged_by_stonesoup_metrics_and_our_verdict():
    conv, q = _stonesoup_scenario(0)
    assert [int(np.sum(s.origins >= 0)) for s in conv.scans[:3]] != [0, 0, 0]
    mht = build_tracker(conv.sensor, motion=ConstantVelocity(noise_intensity=q))
    results = mht.run(conv.scans)
    best = mht.hypotheses_[0].tracks
    verdict = history_verdict(best, conv.scans, t_before=8.0, t_after=12.0)
    metrics = bridge.stonesoup_metrics(bridge.tracks_from_results(results, converted=conv),
                                       conv.paths, association_threshold=5.0)
    # our verdict and Stone Soup's metrics agree: both tracks held, one per truth
    assert verdict.verdict == "right"
    assert metrics.ambiguity == pytest.approx(1.0)
    assert metrics.completeness > 0.85 and metrics.spuriousness < 0.1
    assert metrics.ospa < 3.0
    # the histories survive the trip to Stone Soup tracks and back, detection for detection
    tracks = bridge.tracks_from_nodes(best, converted=conv)
    for track in tracks:
        for state in track.states:
            if hasattr(state, "hypothesis"):
                assert state.hypothesis.measurement in conv.detections[
                    conv.key(state.hypothesis.measurement)[0]]
    back = bridge.nodes_from_tracks(tracks, conv)
    again = history_verdict(back, conv.scans, t_before=8.0, t_after=12.0)
    assert (again.verdict, again.strict) == (verdict.verdict, verdict.strict)


def test_a_swap_is_seen_by_our_verdict_and_by_siap_track_number_changes():
    """Tracks that exchange their truths at the crossing: 'swapped' for our verdict, and
    Stone Soup's SIAP counts the truths' track changes (R > 0, LS < 1)."""
    truth = crossing_truth(duration=20.0, angle=0.6)
    sensor = CartesianSensor(clutter_rate=0.5)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=sensor, seed=2)
    times = np.array([s.time for s in scans])
    xy = np.stack([np.column_stack([np.interp(times, truth.times, truth.positions[v, :, c])
                                    for c in range(2)]) for v in range(2)])
    paths = bridge.paths_from_truth(times, xy, start=T0)
    half = len(scans) // 2
    tracks, nodes = set(), []
    for tid in range(2):  # track tid follows truth tid, then the other truth
        node, states = None, []
        for k, scan in enumerate(scans):
            want = tid if k < half else 1 - tid
            rows = np.flatnonzero(scan.origins == want)
            node = bridge.HistoryNode(track_id=tid, time=scan.time,
                                      measurement=int(rows[0]) if rows.size else -1,
                                      mean=np.zeros(4), parent=node)
            states.append(State(bridge.stonesoup_state(np.r_[xy[want, k], 0.0, 0.0]),
                                timestamp=T0 + datetime.timedelta(seconds=scan.time)))
        nodes.append(node)
        tracks.add(Track(states, id=str(tid)))
    t_mid = scans[half].time
    v = history_verdict(nodes, scans, t_before=t_mid - 2.0, t_after=t_mid + 2.0)
    m = bridge.stonesoup_metrics(tracks, paths, association_threshold=5.0)
    right = bridge.stonesoup_metrics({Track([State(bridge.stonesoup_state(
        np.r_[xy[i, k], 0.0, 0.0]), timestamp=T0 + datetime.timedelta(seconds=scans[k].time))
        for k in range(len(scans))], id=str(i)) for i in range(2)}, paths,
        association_threshold=5.0)
    assert v.verdict == "swapped"
    assert m.track_number_rate > 0 and m.longest_segment < 0.9
    assert right.track_number_rate == 0 and right.longest_segment == pytest.approx(1.0)


def test_an_output_id_with_a_gap_becomes_two_stonesoup_tracks_that_siap_can_score():
    """SIAP reads a track at every time of its association: a gap would break it."""
    from types import SimpleNamespace as NS

    def report(t, ids):
        return NS(time=t, tracks=[NS(track_id=i, state=np.array([10.0 * t, 0.0, 10.0, 0.0]),
                                     covariance=np.eye(4), measurement=-1, confirmed=True)
                                  for i in ids])

    results = [report(float(t), [3] if t not in (4, 5) else []) for t in range(10)]
    tracks = bridge.tracks_from_results(results, start=T0)
    assert sorted((t.id, len(t)) for t in tracks) == [("3", 4), ("3#1", 4)]
    paths = bridge.paths_from_truth(np.arange(10.0), np.array([[[10.0 * t, 0.0]
                                                                 for t in range(10)]]),
                                    start=T0)
    m = bridge.stonesoup_metrics(tracks, paths, association_threshold=5.0)
    assert m.completeness == pytest.approx(0.8) and m.track_number_rate > 0


def test_nodes_from_tracks_orders_tracks_by_what_they_hold_not_by_their_random_ids():
    """Stone Soup's track ids are uuid4s (another in every process): the chains and their
    ranks must come out the same whatever the ids are (notebook 06's figure drew its tracks
    in id order, so it changed from run to run)."""
    truth = crossing_truth(duration=10.0, angle=0.6)
    scans = simulate_scans(times=truth.times, positions=truth.positions,
                           sensor=CartesianSensor(clutter_rate=0.5), seed=3)
    conv = bridge.ConvertedScans(scans=scans, sensor=CartesianSensor(clutter_rate=0.5), start=T0,
                                 detections=[[] for _ in scans], paths=[],
                                 timestamps=[T0 + datetime.timedelta(seconds=s.time)
                                             for s in scans])

    def tracks(ids):
        return {Track([State(bridge.stonesoup_state(np.r_[truth.positions[v, k], 0.0, 0.0]),
                             timestamp=T0 + datetime.timedelta(seconds=float(scans[k].time)))
                       for k in range(v, len(scans))], id=ids[v]) for v in range(2)}

    def chains(nodes):
        out = []
        for node in nodes:
            chain = []
            while node is not None:
                chain.append((node.track_id, node.time, tuple(node.mean)))
                node = node.parent
            out.append(chain)
        return out

    a = chains(bridge.nodes_from_tracks(tracks(["a", "b"]), conv))
    b = chains(bridge.nodes_from_tracks(tracks(["b", "a"]), conv))
    assert a == b
    # the track born first comes first
    assert [c[-1][1] for c in a] == sorted(c[-1][1] for c in a)
    assert a[0][-1][1] < a[1][-1][1]
