"""The behavior term as a Stone Soup hypothesiser wrapper: exactly the term's likelihood ratio
on each hypothesis, nothing for a track without behavior history, the tracker's choice read."""

# Stone Soup is part of the test environment (environment.txt): these tests must run in CI,
# so a missing Stone Soup fails them rather than skipping them.

import datetime

import numpy as np
import pytest
from stonesoup.hypothesiser.distance import DistanceHypothesiser
from stonesoup.hypothesiser.probability import PDAHypothesiser
from stonesoup.measures import Mahalanobis
from stonesoup.models.measurement.linear import LinearGaussian
from stonesoup.models.transition.linear import (
    CombinedLinearGaussianTransitionModel,
    ConstantVelocity,
)
from stonesoup.predictor.kalman import KalmanPredictor
from stonesoup.types.array import StateVector
from stonesoup.types.detection import Detection
from stonesoup.types.state import GaussianState
from stonesoup.types.track import Track
from stonesoup.updater.kalman import KalmanUpdater

from topotrack._validation import ParameterError
from topotrack.tracking import BehaviorTerm
from topotrack.tracking.stonesoup_behavior import BehaviorHypothesiser

T0 = datetime.datetime(2026, 1, 1)
DT = 0.5
Q = 0.5


class ToyModel:
    """Normal drivers near 5 m/s, speeders near 15 m/s, on the mean speed of a 2 s window."""

    window, frame_rate, n_samples = 2.0, 2.0, 5

    def tempered_log_likelihood(self, speeds):
        m = np.mean(speeds, axis=1)
        return np.column_stack([-0.5 * (m - 5.0) ** 2, -0.5 * (m - 15.0) ** 2])


def _parts():
    predictor = KalmanPredictor(CombinedLinearGaussianTransitionModel(
        [ConstantVelocity(Q), ConstantVelocity(Q)]))
    updater = KalmanUpdater(measurement_model=None)
    inner = PDAHypothesiser(predictor, updater, clutter_spatial_density=1e-4, prob_detect=0.9)
    term = BehaviorTerm(model=ToyModel(), update_interval=1.0)
    return predictor, updater, inner, BehaviorHypothesiser(hypothesiser=inner, updater=updater,
                                                            behavior=term)


MODEL = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.eye(2))


def _at(k):
    return T0 + datetime.timedelta(seconds=k * DT)


def _det(x, y, k):
    return Detection(StateVector([x, y]), timestamp=_at(k), measurement_model=MODEL)


def _fast_track(n):
    """A track at 15 m/s east for ``n`` states (0.5 s apart)."""
    return Track([GaussianState(StateVector([15.0 * DT * k, 15.0, 0.0, 0.0]),
                                np.diag([1.0, 1.0, 1.0, 1.0]), timestamp=_at(k))
                  for k in range(n)])


def _ratios(inner_h, wrapped_h):
    """Per detection (None: miss), wrapped / inner probability, over the miss's."""
    a = {h.measurement if h else None: float(h.probability) for h in inner_h}
    b = {h.measurement if h else None: float(h.probability) for h in wrapped_h}
    return {k: (b[k] / b[None]) / (a[k] / a[None]) for k in a}


def test_not_due_and_first_update_change_nothing():
    _, _, inner, wrapper = _parts()
    track = _fast_track(3)  # 1.0 s old: due by interval, but its history is shorter than 2 s
    dets = {_det(15.0 * DT * 3, 0.0, 3), _det(15.0 * DT * 3 - 2.0, 0.5, 3)}
    assert set(_ratios(inner.hypothesise(track, dets, _at(3)),
                       wrapper.hypothesise(track, dets, _at(3))).values()) == {1.0}
    track = _fast_track(5)  # 2 s of history: due; a track without behavior history gains 0
    dets = {_det(15.0 * DT * 5, 0.0, 5), _det(15.0 * DT * 5 - 2.0, 0.5, 5)}
    r = _ratios(inner.hypothesise(track, dets, _at(5)), wrapper.hypothesise(track, dets, _at(5)))
    np.testing.assert_allclose(list(r.values()), 1.0, rtol=1e-12)
    # the tracker appended nothing at that time: no choice, so no behavior update
    state = wrapper.track_behavior(track)
    assert (state.last_update, state.posterior.tolist()) == (T0, [0.5, 0.5])


def test_the_ratio_is_the_terms_likelihood_ratio_and_the_choice_moves_the_posterior():
    predictor, updater, inner, wrapper = _parts()
    track = _fast_track(5)
    fast = _det(15.0 * DT * 5, 0.0, 5)
    hyps = wrapper.hypothesise(track, {fast, _det(15.0 * DT * 5 - 3.0, 0.0, 5)}, _at(5))
    chosen = next(h for h in hyps if h and h.measurement is fast)
    track.append(updater.update(chosen))  # the tracker takes the fast detection
    for k in (6,):  # one more scan on the fast line, not due (1 s interval)
        d = _det(15.0 * DT * k, 0.0, k)
        hyps = wrapper.hypothesise(track, {d}, _at(k))
        track.append(updater.update(next(h for h in hyps if h)))
    state = wrapper.track_behavior(track)
    assert state.last_update == _at(5) and state.p_speeder > 0.99  # the choice was read
    # due again at 3.5 s: a detection that keeps the speed against one that slows the car
    keep, slow = _det(15.0 * DT * 7, 0.0, 7), _det(15.0 * DT * 7 - 1.5, 0.0, 7)
    inner_h = inner.hypothesise(track, {keep, slow}, _at(7))
    wrapped = wrapper.hypothesise(track, {keep, slow}, _at(7))
    r = _ratios(inner_h, wrapped)
    # the oracle: the term's own LLR of each hypothesis's window (track + its posterior)
    term = wrapper.behavior
    expect = {}
    for h in inner_h:
        post = updater.update(h) if h else h.prediction
        states = [s for s in [*track.states, post]
                  if (post.timestamp - s.timestamp).total_seconds() <= 2.0 + 1e-9]
        times = np.array([(s.timestamp - T0).total_seconds() for s in states])
        means = np.array([np.asarray(s.state_vector, dtype=float).ravel()[[0, 2, 1, 3]]
                          for s in states])
        expect[h.measurement if h else None] = term.step(state.posterior, times, means)[0]
    for k in (keep, slow):
        assert r[k] == pytest.approx(np.exp(expect[k] - expect[None]), rel=1e-9)
    assert r[keep] > r[slow]  # the window that agrees with the speeder history gains
    assert sum(float(h.probability) for h in wrapped) == pytest.approx(1.0)


def test_distance_hypotheses_are_refused_by_name():
    predictor, updater, _, _ = _parts()
    wrapper = BehaviorHypothesiser(
        hypothesiser=DistanceHypothesiser(predictor, updater, Mahalanobis(), missed_distance=3),
        updater=updater, behavior=BehaviorTerm(model=ToyModel()))
    with pytest.raises(ParameterError, match="probability hypotheses"):
        wrapper.hypothesise(_fast_track(5), {_det(37.5, 0.0, 5)}, _at(5))


def test_behavior_must_be_a_behavior_term():
    _, updater, inner, _ = _parts()
    with pytest.raises(ParameterError, match="behavior must be a topotrack BehaviorTerm"):
        BehaviorHypothesiser(hypothesiser=inner, updater=updater, behavior=ToyModel())


def test_a_mixture_update_moves_the_posterior_by_the_hypotheses_weights():
    """JPDA appends one update holding every hypothesis: the posterior is their mixture."""
    from stonesoup.types.update import GaussianStateUpdate

    _, updater, _, wrapper = _parts()
    track = _fast_track(5)
    hyps = wrapper.hypothesise(track, {_det(37.5, 0.0, 5), _det(36.0, 0.5, 5)}, _at(5))
    pending = wrapper.track_behavior(track)  # nothing appended yet: no update
    assert pending.last_update == T0
    hyps = wrapper.hypothesise(track, {_det(37.5, 0.0, 5), _det(36.0, 0.5, 5)}, _at(5))
    _, posts = wrapper.stored_behavior(track).pending
    w = np.array([float(h.probability) for h in hyps])
    expect = sum(wi * posts[id(h.measurement) if h else None][1]
                 for wi, h in zip(w, hyps, strict=True)) / w.sum()
    best = max(hyps, key=lambda h: float(h.probability))
    track.append(GaussianStateUpdate(updater.update(best).state_vector,
                                     updater.update(best).covar, hyps, _at(5)))
    state = wrapper.track_behavior(track)
    assert state.last_update == _at(5)
    np.testing.assert_allclose(state.posterior, expect)
