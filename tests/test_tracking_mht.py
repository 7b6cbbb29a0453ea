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
    with pytest.raises(ValueError, match="must be finite"):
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
            assert not (same_ids and mht._equivalent(ta, tb))
    for r in res:
        assert sum(p for p, _ in r.hypotheses) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="merge_threshold must be >= 0"):
        MultipleHypothesisTracker(sensor=AirborneEOSensor(), motion=ConstantVelocity(),
                                  merge_threshold=-1.0).reset()


def test_default_same_state():
    from topotrack.tracking import ScoreTerm

    t = ScoreTerm()
    assert t.same_state((1.0, np.array([0.5, 0.5])), (1.0, np.array([0.5, 0.5])))
    assert not t.same_state((1.0, np.array([0.5, 0.5])), (1.0, np.array([0.4, 0.6])))
    assert not t.same_state(np.zeros(2), np.zeros(3))
    assert not t.same_state(object(), object())
