"""Tests of topotrack.tracking.behavior_term: speed windows and the behavior LLR term."""

import dataclasses

import numpy as np
import pytest

from topotrack.tracking.behavior_term import BehaviorState, BehaviorTerm, window_speeds
from topotrack.tracking.hypotheses import TrackNode

RATE = 2.0


@pytest.fixture(scope="module")
def model(models):
    """The shipped 10 s persistence model, as if trained on filtered windows.

    The chains below carry no covariances, so the term's math is tested on the filtered
    reading; the shipped (smoothed) reading is tested at the end of this file.
    """
    return dataclasses.replace(models.get(features="persistence", window=10.0), reading=None)


def chain(speeds, *, t0=0.0, heading=(1.0, 0.0), term_state=None):
    """A track (TrackNode chain) moving at ``speeds`` (one per frame at RATE Hz)."""
    node, x = None, np.zeros(2)
    h = np.asarray(heading, dtype=float)
    for k, s in enumerate(speeds):
        x = x + s * h / RATE
        node = TrackNode(track_id=0, time=t0 + k / RATE, info=None,
                         mean=np.array([x[0], x[1], s * h[0], s * h[1]]), score=0.0,
                         birth_score=0.0, max_score=0.0, measurement=0,
                         term_states=(term_state,), confirmed=True, parent=node)
    return node


def extreme_windows(model, n=200):
    """The most normal-looking and most speeder-looking of ``n`` random speed windows."""
    rng = np.random.default_rng(1)
    base = rng.uniform(2.0, 15.0, size=(n, 1))
    amp = rng.uniform(0.0, 3.0, size=(n, 1))
    s = np.abs(base + amp * rng.standard_normal((n, model.n_samples)))
    ll = model.log_likelihood(s)
    d = ll[:, 1] - ll[:, 0]
    return s[np.argmin(d)], s[np.argmax(d)], d.min(), d.max()


def test_window_longer_than_history_is_an_error():
    node = chain(np.full(11, 5.0))  # 5 s of history
    times, states = node.history(10.0)
    with pytest.raises(ValueError, match=r"window \(10.0 s\) must not be longer than the track"):
        window_speeds(times, states, window=10.0, n_samples=21)
    # a history at another frame rate than the model's
    t = np.arange(11) * 1.0
    with pytest.raises(ValueError, match="frame rate does not match"):
        window_speeds(t, np.zeros((11, 4)), window=10.0, n_samples=21)


def test_model_that_does_not_match_the_term(model):
    with pytest.raises(ValueError, match="model does not match: window must equal"):
        BehaviorTerm(model=model, window=20.0)
    with pytest.raises(TypeError, match="model must have window, frame_rate, n_samples and"):
        BehaviorTerm(model="persistence_w10", window=10.0)
    with pytest.raises(ValueError, match="update_interval must be a finite number > 0"):
        BehaviorTerm(model=model, window=10.0, update_interval=0.0)


def test_no_history_gains_nothing(model):
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0)
    _, slow_like, _, _ = extreme_windows(model)
    node = chain(np.concatenate([np.full(5, 8.0), slow_like]))
    llr, state = term.miss(BehaviorState(0.0, term.prior.copy(), False), scan=None, node=node)
    assert llr == 0.0  # exactly: the posterior is the prior
    assert state.updated and state.last_update == node.time
    assert state.posterior[1] > 0.5  # but it learns the behavior


def test_llr_by_hand(model):
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0, overlap_discount=False)
    normal, speeder, _, _ = extreme_windows(model)
    post = np.array([0.2, 0.8])
    node = chain(np.concatenate([np.full(3, 8.0), normal]))
    llr, state = term.miss(BehaviorState(0.0, post, False), scan=None, node=node)
    ll = model.log_likelihood(normal[None])[0]  # tau * class_log_likelihood, checked inputs
    p = np.exp(ll)
    assert llr == pytest.approx(np.log(p @ post) - np.log(p @ [0.5, 0.5]), abs=1e-12)
    np.testing.assert_allclose(state.posterior, p * post / (p @ post), atol=1e-12)
    assert llr < 0  # a normal-looking window contradicts a speeder history


def test_behavior_raises_the_hypothesis_that_keeps_each_track_s_behavior(model):
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0)
    normal, speeder, dmin, dmax = extreme_windows(model)
    assert dmin < 0 < dmax
    history = {"a": np.array([0.1, 0.9]), "b": np.array([0.9, 0.1])}  # a speeder, b normal

    def gain(track, window):
        node = chain(np.concatenate([np.full(3, 8.0), window]))
        return term.miss(BehaviorState(0.0, history[track], False), scan=None, node=node)[0]

    right = gain("a", speeder) + gain("b", normal)
    swapped = gain("a", normal) + gain("b", speeder)
    assert right > 0 > swapped


def test_updates_only_every_update_interval(model):
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0)
    speeds = 8.0 + np.sin(np.arange(60) / 2.0)
    state = term.birth(scan=None, index=0, node=chain(speeds[:1]))[1]
    updated = []
    for k in range(1, 60):
        node = chain(speeds[: k + 1])
        llr, state = term.miss(state, scan=None, node=node)
        if state.updated:
            updated.append(node.time)
        else:
            assert llr == 0.0
    # first once the track is a window old, then every update_interval seconds
    assert updated == [10.0, 15.0, 20.0, 25.0]


def test_scoring_a_scan_at_once_equals_one_by_one(model):
    # the tracker scores all of a scan's children in one call; due windows go through the
    # model as one stack, the rest are not due (too young, or updated too recently)
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0)
    rng = np.random.default_rng(3)
    calls = []
    for c in range(12):
        n = int(rng.integers(3, 40))
        node = chain(np.abs(8.0 + 3.0 * rng.standard_normal(n)))
        last = node.time - float(rng.choice([2.0, 5.0, 9.0]))
        post = rng.dirichlet([1.0, 1.0])
        calls.append((BehaviorState(last, post, bool(c % 2)), int(rng.integers(-1, 3)), node))
    together = term.score_children(calls, scan=None)
    alone = [term.update(st, scan=None, index=i, node=nd) if i >= 0
             else term.miss(st, scan=None, node=nd) for st, i, nd in calls]
    assert sum(st[2] for _, st in together) >= 3  # some were due, some not
    assert any(not st[2] for _, st in together)
    for (l1, s1), (l2, s2) in zip(together, alone, strict=True):
        assert l1 == pytest.approx(l2, abs=1e-12)
        assert s1[0] == s2[0] and s1[2] == s2[2]
        np.testing.assert_allclose(s1[1], s2[1], atol=1e-12)


def test_state_is_never_modified_in_place(model):
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0)
    post = np.array([0.3, 0.7])
    state = BehaviorState(0.0, post, False)
    term.miss(state, scan=None, node=chain(np.full(25, 9.0)))
    np.testing.assert_array_equal(post, [0.3, 0.7])


class ToyModel:
    """A model of the small protocol: speeder if the window's mean speed is above 10 m/s."""

    window = 10.0
    frame_rate = RATE
    n_samples = 21

    def tempered_log_likelihood(self, speeds):
        d = np.mean(speeds, axis=1) - 10.0
        return np.column_stack([-d, d])


def test_any_model_of_the_protocol_drives_the_term():
    term = BehaviorTerm(model=ToyModel(), update_interval=5.0, window=10.0,
                        overlap_discount=False)
    state = BehaviorState(0.0, np.array([0.5, 0.5]), False)
    llr, state = term.miss(state, scan=None, node=chain(np.full(21, 11.0)))
    # from the uniform prior the LLR is 0 and the posterior is softmax(ll): by hand
    assert llr == pytest.approx(0.0, abs=1e-12)
    assert state.p_speeder == pytest.approx(np.exp(1.0) / (np.exp(1.0) + np.exp(-1.0)))
    # a second window that agrees with it gains, one that contradicts it loses
    agree, _ = term.miss(state, scan=None, node=chain(np.full(31, 11.0), t0=0.0))
    contra, _ = term.miss(state, scan=None, node=chain(np.full(31, 9.0), t0=0.0))
    assert agree > 0 > contra
    with pytest.raises(TypeError, match="tempered_log_likelihood"):
        BehaviorTerm(model=object(), window=10.0)


def test_the_behavior_window_reads_the_smoothers_speeds():
    # a constructed track (TrackNode chain with covariances): with a smoother the term's
    # window speeds are exactly the smoother's speeds of that window, not the filtered ones
    from topotrack.tracking import ConstantVelocity, DampedVelocity, from_moments
    from topotrack.tracking.behavior_term import WindowSmoother
    from topotrack.tracking.smoother import history_moments, smooth

    rng = np.random.default_rng(3)
    node = None
    for k in range(25):
        x = np.array([5.0 * k / RATE, 0.0, 5.0 + rng.normal(0, 1.0), rng.normal(0, 0.5)])
        A = rng.normal(size=(4, 4))
        P = A @ A.T / 4 + 0.5 * np.eye(4)
        node = TrackNode(track_id=0, time=k / RATE, info=from_moments(x, P), mean=x, score=0.0,
                         birth_score=0.0, max_score=0.0, measurement=0,
                         term_states=(None,), confirmed=True, parent=node)
    smoother = WindowSmoother(motion=ConstantVelocity(noise_intensity=5.0),
                              filter_motion=DampedVelocity())
    times, speeds = smoother.node_speeds([node], 10.0)[0]
    got = speeds[-21:]
    np.testing.assert_array_equal(times[-21:], np.arange(4, 25) / RATE)
    h = history_moments(node, 10.0)
    s = smooth(h.times, h.means, h.covariances, ConstantVelocity(noise_intensity=5.0),
               filter_motion=DampedVelocity())
    np.testing.assert_allclose(got, np.hypot(s.means[-21:, 2], s.means[-21:, 3]), rtol=1e-12)
    filtered = window_speeds(*node.history(10.0), window=10.0, n_samples=21)
    assert np.max(np.abs(got - filtered)) > 0.1  # smoothing changed them

    model = Recorder(reading=smoother.reading)
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0, smoother=smoother)
    term.miss(BehaviorState(0.0, np.array([0.5, 0.5]), False), scan=None, node=node)
    np.testing.assert_allclose(model.seen[0], got, rtol=1e-12)
    # the same reading built from the model's description and the tracker's motion
    term = BehaviorTerm(model=model, filter_motion=DampedVelocity())
    term.miss(BehaviorState(0.0, np.array([0.5, 0.5]), False), scan=None, node=node)
    np.testing.assert_allclose(model.seen[0], got, rtol=1e-12)


class Recorder:
    """A model of the protocol that records the windows it is shown."""

    window = 10.0

    def __init__(self, *, frame_rate=RATE, reading=None):
        self.frame_rate = frame_rate
        self.n_samples = int(round(self.window * frame_rate)) + 1
        self.reading = reading

    def tempered_log_likelihood(self, speeds):
        self.seen = np.array(speeds)
        return np.zeros((len(speeds), 2))


def test_the_term_reads_windows_as_the_model_was_trained(models):
    # the shipped models carry their reading (smoothed); a term built without the tracker's
    # motion model cannot build it, and one given another reading is refused
    from topotrack.behavior_model import SMOOTHED_READING
    from topotrack.tracking import ConstantVelocity, DampedVelocity
    from topotrack.tracking.behavior_term import WindowSmoother

    shipped = models.get(features="persistence", window=10.0)
    assert shipped.reading == SMOOTHED_READING
    with pytest.raises(ValueError, match="filter_motion must be the tracker's motion model"):
        BehaviorTerm(model=shipped)
    other = WindowSmoother(motion=ConstantVelocity(noise_intensity=1.0),
                           filter_motion=DampedVelocity())
    with pytest.raises(ValueError, match="smoother must read windows as the model was trained"):
        BehaviorTerm(model=shipped, smoother=other)
    with pytest.raises(ValueError, match="smoother must be None: the model was trained on"):
        BehaviorTerm(model=Recorder(), smoother=other)
    term = BehaviorTerm(model=shipped, filter_motion=DampedVelocity())
    assert term.smoother.reading == SMOOTHED_READING and term.window == 10.0


def test_a_model_trained_at_2_hz_on_a_5_hz_track_scores_its_own_window():
    # 30 s of a track at 5 Hz whose speed ramps: the 2 Hz model must see 21 speeds of the
    # last 10 s at its own sample times (not the last 21 estimates, 4 s), by hand
    node, x = None, 0.0
    times = np.arange(151) / 5.0
    for t in times:
        v = 5.0 + 0.5 * t
        x += v / 5.0
        node = TrackNode(track_id=0, time=float(t), info=None, mean=np.array([x, 0.0, v, 0.0]),
                         score=0.0, birth_score=0.0, max_score=0.0, measurement=0,
                         term_states=(None,), confirmed=True, parent=node)
    model = Recorder(frame_rate=2.0)
    term = BehaviorTerm(model=model, update_interval=5.0)
    term.miss(BehaviorState(0.0, np.array([0.5, 0.5]), False), scan=None, node=node)
    grid = 30.0 - 0.5 * np.arange(20, -1, -1)
    np.testing.assert_allclose(model.seen[0], 5.0 + 0.5 * grid, rtol=1e-12)
    # a 1 Hz track is sparser than the 2 Hz model's samples: refused, not invented
    node = None
    for t in np.arange(31.0):
        node = TrackNode(track_id=0, time=float(t), info=None, mean=np.array([t, 0.0, 1.0, 0.0]),
                         score=0.0, birth_score=0.0, max_score=0.0, measurement=0,
                         term_states=(None,), confirmed=True, parent=node)
    with pytest.raises(ValueError, match="more sparsely than the 0.5 s between the samples"):
        term.miss(BehaviorState(0.0, np.array([0.5, 0.5]), False), scan=None, node=node)


def test_a_model_whose_sample_count_disagrees_with_its_rate_is_refused():
    bad = Recorder()
    bad.n_samples = 11
    with pytest.raises(ValueError, match=r"model.n_samples must be round\(window \* frame_rate"):
        BehaviorTerm(model=bad)


# -- BehaviorExperts: windows of several lengths as one term ------------------------------------


@pytest.fixture(scope="module")
def window_models(models):
    """The shipped 5, 10 and 20 s persistence models, as if trained on filtered windows."""
    return [dataclasses.replace(models.get(features="persistence", window=w), reading=None)
            for w in (5.0, 10.0, 20.0)]


def test_experts_score_is_the_weighted_sum_of_the_single_windows(window_models):
    from topotrack.tracking import BehaviorExperts

    weights = [0.2, 0.5, 0.3]
    term = BehaviorExperts(terms=[BehaviorTerm(model=m) for m in window_models],
                           weights=weights)
    singles = [BehaviorTerm(model=m) for m in window_models]  # the oracle: separate terms
    rng = np.random.default_rng(5)
    calls = []
    for _ in range(14):
        n = int(rng.integers(8, 60))
        node = chain(np.abs(8.0 + 3.0 * rng.standard_normal(n)))
        state = tuple(BehaviorState(node.time - float(rng.choice([2.0, 5.0, 9.0])),
                                    rng.dirichlet([1.0, 1.0]), False) for _ in range(3))
        calls.append((state, int(rng.integers(-1, 3)), node))
    got = term.score_children(calls, scan=None)
    n_updated = 0
    for (llr, states), (state, i, node) in zip(got, calls, strict=True):
        alone = [s.miss(st, scan=None, node=node) for s, st in zip(singles, state, strict=True)]
        assert llr == pytest.approx(sum(w * a[0] for w, a in zip(weights, alone, strict=True)),
                                    abs=1e-12)
        for mine, (_, theirs) in zip(states, alone, strict=True):
            assert mine.last_update == theirs.last_update and mine.updated == theirs.updated
            np.testing.assert_allclose(mine.posterior, theirs.posterior, atol=1e-15)
        n_updated += sum(st.updated for st in states)
        assert term.update(state, scan=None, index=max(i, 0), node=node)[0] == pytest.approx(
            llr, abs=1e-12)  # one window alone, or in a stack: equal to rounding
    assert 5 <= n_updated < 3 * len(calls)  # some windows were due, some not


def test_experts_posterior_is_the_normalized_weighted_geometric_mean(window_models):
    from topotrack.tracking import BehaviorExperts

    term = BehaviorExperts(terms=[BehaviorTerm(model=m) for m in window_models],
                           weights=[1.0, 2.0, 1.0])
    state = (BehaviorState(3.0, np.array([0.2, 0.8]), False),
             BehaviorState(7.0, np.array([0.5, 0.5]), True),
             BehaviorState(5.0, np.array([0.9, 0.1]), False))
    view = term.behavior_state(state)
    # by hand: (0.2^.25 0.5^.5 0.9^.25, 0.8^.25 0.5^.5 0.1^.25), normalized
    g = np.array([0.2 ** 0.25 * 0.9 ** 0.25, 0.8 ** 0.25 * 0.1 ** 0.25])
    np.testing.assert_allclose(view.posterior, g / g.sum(), rtol=1e-12)
    assert view.last_update == 7.0 and view.updated is True
    assert term.windows == (5.0, 10.0, 20.0) and term.update_interval == 5.0


def test_experts_refuse_other_terms_and_bad_weights(window_models):
    from topotrack.tracking import BehaviorExperts, TypeTerm

    terms = [BehaviorTerm(model=m) for m in window_models]
    with pytest.raises(ValueError, match=r"^terms must be BehaviorTerm s, got TypeTerm at index 1"):
        BehaviorExperts(terms=[terms[0], TypeTerm(confusion=[[1.0]])])
    with pytest.raises(ValueError, match=r"^weights must .*> 0"):
        BehaviorExperts(terms=terms, weights=[0.5, 0.0, 0.5])
    with pytest.raises(ValueError, match=r"^weights must hold finite numbers, got nan"):
        BehaviorExperts(terms=terms, weights=[0.5, float("nan"), 0.5])
    state = BehaviorState(0.0, np.array([0.5, 0.5]), False)
    with pytest.raises(ValueError, match=r"^state must be a tuple of 3 BehaviorState s"):
        BehaviorExperts(terms=terms).behavior_state((state, state))
    with pytest.raises(ValueError, match=r"^state must be a tuple of 3 BehaviorState s"):
        BehaviorExperts(terms=terms).behavior_state(None)
