"""The MHT on synthetic crossings: separation, clutter, ambiguity, type term, determinism."""

import numpy as np
import pytest

from topotrack.tracking import (
    AirborneEOSensor,
    ConstantVelocity,
    MultipleHypothesisTracker,
    MultiRateTerm,
    Scan,
    TypeTerm,
    crossing_truth,
    simulate_scans,
)


def _run(truth, *, sigma=2e-4, clutter=10.0, seed=3, terms=(), features=None, **kw):
    sensor = AirborneEOSensor(sigma_angle=sigma, clutter_rate=clutter)
    extra = {}
    if features is not None:
        extra = dict(target_types=[0, 1], type_confusion=features)
    scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=sensor,
                           seed=seed, **extra)
    mht = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity(noise_intensity=1.0),
                                    terms=terms, **kw)
    return mht, scans, mht.run(scans)


def _origins_used(results, scans):
    """Track id -> truth origins of the measurements it used in the best hypothesis."""
    out = {}
    for r, sc in zip(results, scans, strict=True):
        for tr in r.tracks:
            if tr.measurement >= 0:
                out.setdefault(tr.track_id, []).append(int(sc.origins[tr.measurement]))
    return out


def _identity(result, scan):
    """Track id -> truth origin for the best hypothesis's confirmed tracks at one scan."""
    return {tr.track_id: int(scan.origins[tr.measurement]) for tr in result.tracks
            if tr.confirmed and tr.measurement >= 0}


def _correct_mass(result, scan, identity):
    """Probability of the hypotheses in which no track holds another vehicle."""
    mass = 0.0
    for (p, _), assign in zip(result.hypotheses, result.assignments, strict=True):
        ok = all(scan.origins[assign[t]] == o for t, o in identity.items()
                 if assign.get(t, -1) >= 0)
        mass += p * ok
    return mass


def test_well_separated_crossing_no_swap_no_false_tracks():
    truth = crossing_truth(offset=60.0, duration=16.0)
    _, scans, res = _run(truth)
    used = _origins_used(res, scans)
    confirmed = sorted({tr.track_id for r in res for tr in r.tracks if tr.confirmed})
    assert len(confirmed) == 2
    held = [set(used[t]) for t in confirmed]
    assert held == [{0}, {1}] or held == [{1}, {0}]  # each track one vehicle, whole run
    assert min(len(used[t]) for t in confirmed) > 0.8 * len(scans)
    final = [tr for tr in res[-1].tracks if tr.confirmed]
    for tr in final:
        v = used[tr.track_id][0]
        assert np.linalg.norm(tr.state[:2] - truth.positions[v, -1]) < 3.0
        assert np.linalg.norm(tr.state[2:] - np.gradient(truth.positions[v], 0.1, axis=0)[-1]) < 2.0


def test_clutter_only_confirms_no_track():
    sensor = AirborneEOSensor(clutter_rate=30.0)
    rng = np.random.default_rng(0)
    scans = []
    for k in range(40):
        t = 0.2 * k
        z = sensor.sample_clutter(t, rng)
        scans.append(Scan(time=t, measurements=z, origins=np.full(len(z), -1),
                          volume=sensor.volume(t)))
    mht = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity())
    res = mht.run(scans)
    assert not any(tr.confirmed for r in res for tr in r.tracks)
    assert max(len(r.tracks) for r in res) < 100  # tentative clutter tracks are deleted


def test_ambiguous_crossing_keeps_several_hypotheses():
    truth = crossing_truth(angle=0.3, duration=16.0)
    _, scans, res = _run(truth, sigma=1e-3, clutter=2.0)
    for r in res:
        assert sum(p for p, _ in r.hypotheses) == pytest.approx(1.0)
        probs = [p for p, _ in r.hypotheses]
        assert probs == sorted(probs, reverse=True)
    at = [r for r in res if abs(r.time - truth.t_intersection) < 1.0]
    alive = [sum(p > 0.05 for p, _ in r.hypotheses) for r in at]
    assert min(alive) >= 3
    assert max(r.hypotheses[0][0] for r in at) < 0.8
    assert len([tr for tr in res[-1].tracks if tr.confirmed]) == 2


def test_type_term_raises_the_right_hypothesis():
    truth = crossing_truth(angle=0.3, duration=16.0)
    C = np.array([[0.85, 0.15], [0.15, 0.85]])
    masses = {}
    for label, terms in (("kinematic", ()), ("typed", (TypeTerm(confusion=C),))):
        masses[label] = []
        for seed in (3, 4, 5):
            _, scans, res = _run(truth, sigma=1e-3, clutter=2.0, seed=seed, terms=terms,
                                 features=C)
            times = np.array([r.time for r in res])
            k0 = int(np.argmin(np.abs(times - (truth.t_intersection - 3.0))))
            ident = _identity(res[k0], scans[k0])
            assert sorted(ident.values()) == [0, 1]
            masses[label].append(np.mean([_correct_mass(r, s, ident)
                                          for r, s in zip(res[-10:], scans[-10:], strict=True)]))
    assert np.mean(masses["typed"]) > np.mean(masses["kinematic"]) + 0.1
    assert min(masses["typed"]) > 0.9


def test_n_scan_pruning_keeps_one_root():
    truth = crossing_truth(angle=0.3, duration=12.0)
    mht, _, res = _run(truth, sigma=1e-3, clutter=2.0, n_scan=2)
    roots = {h.ancestors[1] for h in mht.hypotheses_}
    assert len(roots) == 1
    free, _, res_free = _run(truth, sigma=1e-3, clutter=2.0)
    assert len(mht.hypotheses_) <= len(free.hypotheses_)


def test_runs_are_deterministic():
    truth = crossing_truth(angle=0.3, duration=8.0)
    runs = [_run(truth, sigma=1e-3, clutter=5.0, seed=11)[2] for _ in range(2)]
    for a, b in zip(*runs, strict=True):
        assert a.hypotheses == b.hypotheses
        assert [t.state.tobytes() for t in a.tracks] == [t.state.tobytes() for t in b.tracks]


class _CountingTerm(MultiRateTerm):
    """Stand-in behavior term: +1 per evaluation, remembers the windows it saw."""

    def __init__(self):
        super().__init__(update_interval=1.0, window=2.0)
        self.spans = []

    def initial_state(self):
        return 0

    def evaluate(self, inner, times, states):
        self.spans.append((times[-1] - times[0], states.shape))
        return 1.0, inner + 1


def test_multi_rate_term_plugs_in_without_touching_the_core():
    truth = crossing_truth(offset=300.0, duration=6.0)
    truth = type(truth)(times=truth.times, positions=truth.positions[:1],
                        t_intersection=truth.t_intersection)
    term = _CountingTerm()
    _, scans, plain = _run(truth, clutter=0.5, seed=2)
    _, _, counted = _run(truth, clutter=0.5, seed=2, terms=(term,))
    a = [t for t in plain[-1].tracks if t.confirmed]
    b = [t for t in counted[-1].tracks if t.confirmed]
    assert len(a) == len(b) == 1
    # the track is born at t=0 and evaluated at t=1, 2, ..., 6: six +1 increments
    assert b[0].score - a[0].score == pytest.approx(6.0)
    spans = [s for s, _ in term.spans]
    assert max(spans) <= 2.0 + 1e-9 and max(spans) > 1.5
    assert all(shape[1] == 4 for _, shape in term.spans)


def test_bad_scans():
    sensor = AirborneEOSensor()
    mht = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity())
    mht.reset()
    empty = mht.step(Scan(time=0.0, measurements=np.empty((0, 2)), origins=np.empty(0, int),
                          volume=1e-2))
    assert empty.tracks == [] and empty.hypotheses == [(1.0, ())]
    with pytest.raises(ValueError, match="^scan.measurements must hold finite numbers, got nan"):
        mht.step(Scan(time=1.0, measurements=np.array([[np.nan, -0.5]]), origins=np.array([0]),
                      volume=1e-2))
    with pytest.raises(ValueError, match="shape \\(m, 2\\)"):
        mht.step(Scan(time=1.0, measurements=np.zeros((2, 3)), origins=np.zeros(2, int),
                      volume=1e-2))
    mht.step(Scan(time=2.0, measurements=np.empty((0, 2)), origins=np.empty(0, int),
                  volume=1e-2))
    with pytest.raises(ValueError, match="must not go backwards"):
        mht.step(Scan(time=1.5, measurements=np.empty((0, 2)), origins=np.empty(0, int),
                      volume=1e-2))
    with pytest.raises(ValueError, match="max_hypotheses must be an integer >= 1"):
        MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity(),
                                  max_hypotheses=0).reset()
    typed = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity(),
                                      terms=(TypeTerm(confusion=np.eye(2)),))
    with pytest.raises(ValueError, match="scan.features must be given"):
        typed.run([Scan(time=0.0, measurements=np.array([[np.pi, -0.6]]),
                        origins=np.array([0]), volume=1e-2)])


def test_merging_leaves_no_equivalent_hypotheses():
    truth = crossing_truth(angle=0.3, duration=10.0)
    mht, scans, res = _run(truth, sigma=5e-4, clutter=5.0, seed=1, merge_threshold=1e-2)
    hyps = mht.hypotheses_
    for a in range(len(hyps)):
        for b in range(a + 1, len(hyps)):
            ta, tb = hyps[a].tracks, hyps[b].tracks
            same_ids = [n.track_id for n in ta] == [n.track_id for n in tb]
            assert not (same_ids and mht.management.equivalent(ta, tb, mht.terms))
    for r in res:
        assert sum(p for p, _ in r.hypotheses) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="merge_threshold must be a finite number >= 0"):
        MultipleHypothesisTracker(sensor=AirborneEOSensor(), motion=ConstantVelocity(),
                                  merge_threshold=-1.0).reset()


def test_default_same_state():
    from topotrack.tracking import ScoreTerm

    t = ScoreTerm()
    assert t.same_state((1.0, np.array([0.5, 0.5])), (1.0, np.array([0.5, 0.5])))
    assert not t.same_state((1.0, np.array([0.5, 0.5])), (1.0, np.array([0.4, 0.6])))
    assert not t.same_state(np.zeros(2), np.zeros(3))
    assert not t.same_state(object(), object())


def test_miss_posterior_matches_weighted_samples():
    """The moment-matched miss update against importance weights (1 - P_D) on samples."""
    from topotrack.tracking import SpeedDetectionModel
    from topotrack.tracking.filter import miss_posterior

    det = SpeedDetectionModel()
    rng = np.random.default_rng(0)
    mean = np.array([[3.0, -1.0, 2.5, 0.8], [0.0, 0.0, 6.0, 0.0]])
    A = rng.normal(size=(2, 4, 4))
    cov = A @ np.swapaxes(A, 1, 2) + np.eye(4)
    R, z, m_post, P_post = miss_posterior(mean, cov, det)
    for k in range(2):
        x = rng.multivariate_normal(mean[k], cov[k], size=400_000)
        w = 1.0 - det.pd(np.hypot(x[:, 2], x[:, 3]))
        w /= w.sum()
        m_mc = w @ x
        P_mc = (x - m_mc).T @ ((x - m_mc) * w[:, None])
        np.testing.assert_allclose(m_post[k], m_mc, atol=0.03)
        np.testing.assert_allclose(P_post[k], P_mc, atol=0.06 * np.abs(P_mc).max())
        np.testing.assert_allclose(R[k].T @ R[k] @ P_post[k], np.eye(4), atol=1e-9)
        np.testing.assert_allclose(np.linalg.solve(R[k], z[k]), m_post[k], atol=1e-9)
    # the miss pulls the velocity towards 0 (slow cars are rarely detected)
    assert np.all(np.hypot(m_post[:, 2], m_post[:, 3]) < np.hypot(mean[:, 2], mean[:, 3]))


def test_negative_information_slows_a_coasting_track():
    """A track that stops getting detections slows down faster with the miss update."""
    from topotrack.tracking.damped import DampedVelocity

    sensor = AirborneEOSensor(sigma_angle=1e-4, clutter_rate=1e-3)
    truth = crossing_truth(speed=5.0, duration=6.0, dt=0.5)
    scans = simulate_scans(times=truth.times[:9], positions=truth.positions[:1, :9],
                           sensor=sensor, seed=0)
    empty = [Scan(time=t, measurements=np.empty((0, 2)), origins=np.empty(0, dtype=int),
                  volume=scans[0].volume)
             for t in truth.times[9:]]
    speeds = {}
    for neg in (False, True):
        mht = MultipleHypothesisTracker(sensor=sensor, motion=DampedVelocity(),
                                        deletion_drop=50.0, negative_information=neg)
        res = mht.run(scans + empty)
        last = [t for t in res[-1].tracks if t.confirmed]
        assert len(last) == 1
        speeds[neg] = float(np.hypot(*last[0].state[2:]))
    assert speeds[True] < 0.5 * speeds[False]


def _stop_and_go_run(stopped_mode, seed, gap=3.2):
    from topotrack.tracking import stop_and_go_truth
    from topotrack.tracking.damped import DampedVelocity
    from topotrack.tracking.metrics import evaluate_tracking

    truth = stop_and_go_truth(gap=gap, stop=8.0)
    sensor = AirborneEOSensor(sigma_angle=1e-4, clutter_rate=2.0, frame_rate=2.0,
                              orbit_radius=4000.0, altitude=3000.0)
    scans = simulate_scans(times=truth.times[::5], positions=truth.positions[:, ::5],
                           sensor=sensor, seed=seed)
    mht = MultipleHypothesisTracker(sensor=sensor, motion=DampedVelocity(), deletion_drop=30.0,
                                    stopped_mode=stopped_mode)
    results, best = [], []
    mht.reset()
    for scan in scans:
        results.append(mht.step(scan))
        best.append(mht.hypotheses_[0].tracks)
    m = evaluate_tracking(truth_times=truth.times, truth_positions=truth.positions,
                          results=results, t_intersection=truth.t_intersection - 8.0)
    return truth, results, best, m


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_stop_and_go_pair_keeps_its_identities_with_the_stopped_mode(seed):
    """Two cars 3.2 m apart wait 8 s almost undetected at 0.5 m noise: no swap, no loss."""
    from topotrack.tracking.stopped import StoppedMode

    truth, results, best, m = _stop_and_go_run(StoppedMode(), seed)
    assert bool(np.all(m.association_correct)), m.matches.tolist()
    # while they wait, both tracks believe their car is parked, their position
    # uncertainty no longer grows (without the mode it grows by metres) and
    # each stays nearer its own lane (y = 0 or gap)
    t = np.array([r.time for r in results])
    early, late = (int(np.argmin(np.abs(t - (truth.t_intersection - d)))) for d in (6.0, 2.0))
    sd = {}
    for k in (early, late):
        confirmed = [nd for nd in best[k] if nd.confirmed]
        assert len(confirmed) == 2
        for nd in confirmed:
            assert nd.p_stop > 0.9
            sd.setdefault(nd.track_id, []).append(np.sqrt(nd.info.covariance[1, 1]))
            lane = int(np.argmin(np.abs(nd.mean[1] - np.array([0.0, 3.2]))))
            shown = {r.node_id: r.track_id for r in results[k].tracks}  # output ids
            held = np.flatnonzero(m.matches[k] == shown[nd.track_id])
            assert held.size == 1 and lane == held[0]
    for a, b in sd.values():
        assert b < a + 0.3


def test_without_the_stopped_mode_a_waiting_track_forgets_its_lane():
    truth, results, best, m = _stop_and_go_run(None, 0)
    t = np.array([r.time for r in results])
    k = int(np.argmin(np.abs(t - (truth.t_intersection - 2.0))))
    sds = [np.sqrt(nd.info.covariance[1, 1]) for nd in best[k] if nd.confirmed]
    assert sds and min(sds) > 3.2


def test_stopped_mode_bad_input_and_collapse_moments():
    from topotrack.tracking.stopped import StoppedMode, collapse

    for name in ("stop_time", "go_time", "speed_sigma", "position_noise"):
        for bad in (0.0, -1.0, float("nan"), True):
            with pytest.raises(ValueError, match=f"{name} must be a finite number > 0"):
                StoppedMode(**{name: bad})
    rng = np.random.default_rng(1)
    ma, mb = rng.normal(size=(2, 1, 3))
    A = rng.normal(size=(2, 3, 3))
    Pa, Pb = A @ np.swapaxes(A, 1, 2) + np.eye(3)
    w = 0.3
    x = np.where(rng.random(300_000)[:, None] < w,
                 rng.multivariate_normal(ma[0], Pa, 300_000),
                 rng.multivariate_normal(mb[0], Pb, 300_000))
    m, P = collapse(np.array([w]), ma, Pa[None], mb, Pb[None])
    np.testing.assert_allclose(m[0], x.mean(axis=0), atol=0.02)
    np.testing.assert_allclose(P[0], np.cov(x.T), atol=0.05)


def test_stopped_mode_prior_and_detection_probability():
    from topotrack.tracking import SpeedDetectionModel
    from topotrack.tracking.stopped import StoppedMode

    mode = StoppedMode(stop_time=10.0, go_time=5.0, speed_sigma=0.3)
    # a two-state Markov chain: from moving, stop w.p. 1 - exp(-dt/T_stop); from stopped,
    # stay w.p. exp(-dt/T_go)
    np.testing.assert_allclose(mode.prior(np.array([0.0, 1.0, 0.4]), 2.0),
                               [1 - np.exp(-0.2), np.exp(-0.4),
                                0.4 * np.exp(-0.4) + 0.6 * (1 - np.exp(-0.2))])
    det = SpeedDetectionModel()
    rng = np.random.default_rng(2)
    v = rng.normal(scale=0.3, size=(400_000, 2))
    assert mode.detection_probability(det) == pytest.approx(
        det.pd(np.hypot(v[:, 0], v[:, 1])).mean(), abs=1e-3)


def test_default_score_children_calls_update_or_miss():
    # a term without a batched scorer is scored one child at a time, miss for row -1
    from types import SimpleNamespace

    term = TypeTerm(confusion=[[0.9, 0.1], [0.2, 0.8]])
    scan = SimpleNamespace(features=np.array([1, 0]))
    post = np.array([0.5, 0.5])
    got = term.score_children([(post, 0, None), (post, -1, None), (post, 1, None)], scan=scan)
    expected = [term.update(post, scan=scan, index=0, node=None),
                term.miss(post, scan=scan, node=None),
                term.update(post, scan=scan, index=1, node=None)]
    assert [g[0] for g in got] == [e[0] for e in expected]
    assert got[1][0] == 0.0 and got[1][1] is post  # a miss keeps the type posterior
    for g, e in zip(got, expected, strict=True):
        np.testing.assert_array_equal(g[1], e[1])


def test_unassigned_measurement_weight_equals_brute_force_over_new_target_and_false_alarm():
    # one tentative track, then a scan of two measurements: the MHT's three children
    # (track takes row 0, track takes row 1, track misses) must have the probabilities of a
    # brute-force enumeration of every association in which each unassigned measurement is
    # a false alarm (beta_FA) or a new target (beta_NT), summed over those labels
    from topotrack.tracking import srif

    sensor = AirborneEOSensor(sigma_angle=2e-4, clutter_rate=2.0)
    truth = crossing_truth(offset=60.0, duration=2.0, dt=0.5)
    x0 = truth.positions[0, 0]
    z0 = sensor.measure_points(x0[None], 0.0)
    z1 = sensor.measure_points(np.array([x0 + [4.0, 0.3], x0 + [6.0, -0.5]]), 0.5)
    vol = sensor.volume(0.0)
    scans = [Scan(time=0.0, measurements=z0, origins=np.array([0]), volume=vol),
             Scan(time=0.5, measurements=z1, origins=np.array([0, -1]), volume=vol)]
    mht = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity(), birth_rate=0.5,
                                    gate_probability=1 - 1e-12)
    mht.reset()
    mht.step(scans[0])
    (track,) = mht.hypotheses_[0].tracks
    res = mht.step(scans[1])
    b_fa, b_nt = 2.0 / vol, 0.5 / vol
    # the oracle: the track's prediction, one single-problem SRIF update per row
    F, Q = mht.motion.transition(0.5), mht.motion.covariance(0.5)
    pred = srif.predict(track.info, F, Q)
    pd = float(sensor.detection.expected(pred.mean[2:], pred.covariance[2:, 2:]))
    like = []
    for j in range(2):
        _, ll, _ = srif.update_nonlinear(
            pred, lambda x: sensor.measure(x[None], 0.5)[0],
            lambda x: sensor.jacobian(x[None], 0.5)[0], z1[j], sensor.noise_cholesky,
            residual=sensor.residual, max_iterations=5, tolerance=1e-6)
        like.append(np.exp(ll))
    weights = {"take 0": pd * like[0] * (b_fa + b_nt), "take 1": pd * like[1] * (b_fa + b_nt),
               "miss": (1 - pd) * (b_fa + b_nt) ** 2}
    total = sum(weights.values())
    want = sorted((w / total for w in weights.values()), reverse=True)
    got = [p for p, _ in res.hypotheses]
    assert len(got) == 3
    np.testing.assert_allclose(got, want, rtol=1e-5)
    # the weight once used, ln(beta_NT / beta_FA), would not match
    old = {"take 0": pd * like[0] * b_nt, "take 1": pd * like[1] * b_nt,
           "miss": (1 - pd) * b_nt ** 2}
    old_want = sorted((w / sum(old.values()) for w in old.values()), reverse=True)
    assert not np.allclose(got, old_want, rtol=1e-3)


def test_output_ids_are_stable_when_the_best_hypothesis_changes():
    # through the intersection the best hypothesis changes between trees that hold the same
    # car (born on different detections); the output ids follow the tracks' shared
    # measurement history, so they switch less often than the tree's ids (seeds 5000-5011,
    # short trials at 300 microradians: 11 against 13 switches when this was written)
    import dataclasses

    from topotrack.experiments.intersection_trial import simulate_trial, track_trial
    from topotrack.tracking.metrics import evaluate_tracking

    stable = tree = 0
    for seed in range(5000, 5012):
        trial, keep, scans, sensor = simulate_trial(seed, sigma_angle=3e-4, lead_time=12.0,
                                                    duration_after=12.0)
        run = track_trial(trial, keep, scans, sensor, tracker="kinematic")
        for r in run.results:
            ids = [t.track_id for t in r.tracks]
            assert len(set(ids)) == len(ids)
        by_node = [dataclasses.replace(r, tracks=[dataclasses.replace(t, track_id=t.node_id)
                                                  for t in r.tracks]) for r in run.results]
        kw = dict(truth_times=trial.times[keep], truth_positions=trial.positions[:, keep, :2])
        a = evaluate_tracking(results=run.results, **kw).id_switches
        b = evaluate_tracking(results=by_node, **kw).id_switches
        assert a <= b
        stable, tree = stable + a, tree + b
    assert stable < tree


def test_missed_detections_do_not_park_a_fast_car():
    # a car at 10 m/s missed for three frames in a row: the stopped mode explains misses far
    # better than the moving mode (0.98 against 0.05 each), but a car seen at 10 m/s cannot
    # be standing 0.5 s later. With the speed floor the track stays moving early in the gap;
    # with instant stops it soon believes the car parked, and only the moving mode's own
    # (mode-conditioned) estimate, which coasted on, lets it take the car when it is seen again
    from topotrack.tracking.damped import DampedVelocity
    from topotrack.tracking.stopped import StoppedMode

    sensor = AirborneEOSensor(sigma_angle=1e-4, clutter_rate=0.5, frame_rate=2.0,
                              orbit_radius=4000.0, altitude=3000.0)
    truth = crossing_truth(offset=200.0, duration=30.0, dt=0.5)
    scans = simulate_scans(times=truth.times, positions=truth.positions[:1], sensor=sensor,
                           seed=1)
    gap = range(40, 43)  # 20.0 - 21.0 s: no detection of the car
    scans = [s if k not in gap else Scan(time=s.time, measurements=s.measurements[s.origins < 0],
                                         origins=s.origins[s.origins < 0], volume=s.volume)
             for k, s in enumerate(scans)]
    during, after, n_tracks = {}, {}, {}
    for name, mode in (("physical", StoppedMode()),
                       ("instant", StoppedMode(max_deceleration=1e9))):
        mht = MultipleHypothesisTracker(sensor=sensor, motion=DampedVelocity(),
                                        deletion_drop=30.0, stopped_mode=mode)
        mht.reset()
        for k, scan in enumerate(scans):
            mht.step(scan)
            confirmed = [n for n in mht.hypotheses_[0].tracks if n.confirmed]
            if k in gap:
                during.setdefault(name, []).append([n.p_stop for n in confirmed])
            if k == gap[-1] + 1:  # the car is seen again
                after[name] = [n.p_stop for n in confirmed]
        n_tracks[name] = sum(n.confirmed for n in mht.hypotheses_[0].tracks)
    # the floor: seen at 10 m/s, the car cannot stand 0.5 s or 1 s later (v_min 6 and 2 m/s)
    (phys,), (inst,) = zip(*during["physical"], strict=True), zip(*during["instant"], strict=True)
    assert phys[0] < 1e-3 and phys[1] < 0.2 and inst[0] > 0.2 and inst[1] > 0.7
    assert all(p < q for p, q in zip(phys, inst, strict=True))
    for name in ("physical", "instant"):
        assert len(after[name]) == 1 and after[name][0] < 0.05
        assert n_tracks[name] == 1


def test_stopped_mode_prior_with_the_speed_floor_by_hand():
    from topotrack.tracking.stopped import StoppedMode

    mode = StoppedMode(stop_time=10.0, max_deceleration=4.0, stop_speed=2.0)
    p_ms, _ = mode.switch(1.0)
    free = mode.prior(0.0, 1.0)
    assert free == pytest.approx(p_ms)
    # seen at 10 m/s 1.5 s ago: at least 4 m/s now, stopping damped by exp(-(4/2)^2)
    assert mode.prior(0.0, 1.0, seen_speed=10.0, since_seen=1.5) == pytest.approx(
        p_ms * np.exp(-4.0))
    assert mode.prior(0.0, 1.0, seen_speed=10.0, since_seen=3.0) == pytest.approx(p_ms)
    # a stopped car stays stopped as before: the floor only damps moving -> stopped
    assert mode.prior(1.0, 1.0, seen_speed=10.0, since_seen=0.5) == pytest.approx(
        mode.prior(1.0, 1.0))
