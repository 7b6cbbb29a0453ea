"""Tests of the behavior score term, its models and the damped-velocity motion model."""

import json
import shutil

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.special import expit

from topotrack import datasets
from topotrack.models import class_log_likelihood
from topotrack.tracking import ConstantVelocity
from topotrack.tracking.behavior import (
    MANIFEST_KEY,
    MODEL_FILE,
    BehaviorModels,
    BehaviorTerm,
    _fit_temperature,
    fit_behavior_models,
    load_behavior_models,
    window_speeds,
)
from topotrack.tracking.damped import DampedVelocity
from topotrack.tracking.mht import TrackNode

RATE = 2.0


@pytest.fixture(scope="module")
def models():
    return load_behavior_models()


@pytest.fixture(scope="module")
def model(models):
    return models.get(features="persistence", window=10.0)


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


# ---------------------------------------------------------------- models
def test_fast_log_likelihood_equals_class_log_likelihood(model):
    s = np.abs(np.random.default_rng(0).normal(8.0, 3.0, size=(7, model.n_samples)))
    oracle = model.temperature * class_log_likelihood(model._pipeline(), model.transform(s))
    np.testing.assert_allclose(model.fast_log_likelihood(s), oracle, rtol=0, atol=1e-12)
    np.testing.assert_allclose(model.log_likelihood(s), oracle, rtol=0, atol=1e-12)


def test_models_cover_the_ablation_and_classify_above_chance(models):
    for features in ("persistence", "summary"):
        for w in (5.0, 10.0, 20.0):
            m = models.get(features=features, window=w)
            assert m.n_samples == int(round(w * RATE)) + 1
            assert m.metrics["held_out_log_loss_tempered"] <= m.metrics["held_out_log_loss_raw"]
    assert models.get(features="persistence", window=20.0).metrics["held_out_accuracy"] > 0.6


def test_temperature_recovers_an_overconfidence_factor():
    rng = np.random.default_rng(0)
    d = rng.normal(0.0, 2.0, size=20000)
    y = (rng.random(d.size) < expit(d)).astype(int)
    ll = np.column_stack([np.zeros_like(d), 5.0 * d])  # five times over-confident
    tau, raw, tempered = _fit_temperature(ll, y)
    assert tau == pytest.approx(0.2, abs=0.01)
    assert tempered < raw


def test_saved_models_match_their_manifest(tmp_path, models):
    section = datasets.read_manifest_section(MANIFEST_KEY)
    assert section["file"] == MODEL_FILE
    assert section["parameters"] == json.loads(json.dumps(models.params))
    for key, m in models.models.items():
        assert section["models"][key]["temperature"] == m.temperature
    # a copy loads; a changed byte does not
    shutil.copy(datasets._data_dir(None) / MODEL_FILE, tmp_path / MODEL_FILE)
    shutil.copy(datasets._data_dir(None) / "manifest.json", tmp_path / "manifest.json")
    assert sorted(load_behavior_models(tmp_path).models) == sorted(models.models)
    raw = bytearray((tmp_path / MODEL_FILE).read_bytes())
    raw[100] ^= 0xFF
    (tmp_path / MODEL_FILE).write_bytes(bytes(raw))
    with pytest.raises(datasets.ChecksumError, match="records"):
        load_behavior_models(tmp_path)


def test_regenerating_gives_the_shipped_models(models):
    # the shipped file is what `behavior-model --regenerate` fits from the shipped data with
    # the current filter: a change to the tracker's filter that is not refitted shows here.
    # Mean / max speed models are smooth in the speeds (tight tolerance); persistence models
    # go through bin counts and SGD, so rounding may move a few held-out rows (loose one).
    fresh = fit_behavior_models()
    assert fresh.params == models.params
    for key, m in models.models.items():
        f = fresh.models[key]
        if m.features == "summary":
            np.testing.assert_allclose(f.coef, m.coef, rtol=1e-7, atol=1e-12)
            assert f.temperature == pytest.approx(m.temperature, rel=1e-6)
        if m.binning is None:
            assert f.binning is None
        else:
            assert {k: f.binning[k] for k in ("r_v", "r_h", "zero_row")} == \
                {k: m.binning[k] for k in ("r_v", "r_h", "zero_row")}
            for k in ("alpha0", "alpha1", "beta"):
                assert f.binning[k] == pytest.approx(m.binning[k], rel=1e-6)
        assert f.metrics["held_out_accuracy"] == pytest.approx(
            m.metrics["held_out_accuracy"], abs=0.01)
        assert f.temperature == pytest.approx(m.temperature, abs=0.05)


def test_round_trip_and_a_foreign_file(models, tmp_path):
    again = BehaviorModels.from_arrays(models.to_arrays())
    for key, m in models.models.items():
        np.testing.assert_array_equal(again.models[key].coef, m.coef)
        assert again.models[key].binning == m.binning
    with pytest.raises(ValueError, match="not one written by BehaviorModels"):
        BehaviorModels.from_arrays({"meta": np.array("{}")})
    with pytest.raises(ValueError, match="no behavior model for features='summary', window=7"):
        models.get(features="summary", window=7)


def test_manifest_section_rejects_the_datasets_keys(tmp_path):
    with pytest.raises(ValueError, match="must not be one of the data set's own keys"):
        datasets.update_manifest_section("files", {}, tmp_path)


# ------------------------------------------------------------------ term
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
    with pytest.raises(TypeError, match="model must be a BehaviorModel"):
        BehaviorTerm(model="persistence_w10", window=10.0)
    with pytest.raises(ValueError, match="update_interval must be a finite number > 0"):
        BehaviorTerm(model=model, window=10.0, update_interval=0.0)


def test_no_history_gains_nothing(model):
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0)
    _, slow_like, _, _ = extreme_windows(model)
    node = chain(np.concatenate([np.full(5, 8.0), slow_like]))
    llr, state = term.miss((0.0, term.prior.copy(), False), scan=None, node=node)
    assert llr == 0.0  # exactly: the posterior is the prior
    assert state[2] and state[0] == node.time
    assert state[1][1] > 0.5  # but it learns the behavior


def test_llr_by_hand(model):
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0, overlap_discount=False)
    normal, speeder, _, _ = extreme_windows(model)
    post = np.array([0.2, 0.8])
    node = chain(np.concatenate([np.full(3, 8.0), normal]))
    llr, state = term.miss((0.0, post, False), scan=None, node=node)
    ll = model.temperature * class_log_likelihood(model._pipeline(),
                                                  model.transform(normal[None]))[0]
    p = np.exp(ll)
    assert llr == pytest.approx(np.log(p @ post) - np.log(p @ [0.5, 0.5]), abs=1e-12)
    np.testing.assert_allclose(state[1], p * post / (p @ post), atol=1e-12)
    assert llr < 0  # a normal-looking window contradicts a speeder history


def test_behavior_raises_the_hypothesis_that_keeps_each_track_s_behavior(model):
    term = BehaviorTerm(model=model, update_interval=5.0, window=10.0)
    normal, speeder, dmin, dmax = extreme_windows(model)
    assert dmin < 0 < dmax
    history = {"a": np.array([0.1, 0.9]), "b": np.array([0.9, 0.1])}  # a speeder, b normal

    def gain(track, window):
        node = chain(np.concatenate([np.full(3, 8.0), window]))
        return term.miss((0.0, history[track], False), scan=None, node=node)[0]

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
        if state[2]:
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
        calls.append(((last, post, bool(c % 2)), int(rng.integers(-1, 3)), node))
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
    state = (0.0, post, False)
    term.miss(state, scan=None, node=chain(np.full(25, 9.0)))
    np.testing.assert_array_equal(post, [0.3, 0.7])


def test_trackers_agree_until_the_first_behavior_update(models):
    from topotrack.experiments.intersection import simulate_trial, track_trial

    trial, keep, scans, sensor = simulate_trial(3, sigma_angle=3e-4, lead_time=15.0,
                                                duration_after=20.0)
    kin = track_trial(trial, keep, scans, sensor, tracker="kinematic")
    beh = track_trial(trial, keep, scans, sensor, tracker="behavior", models=models)
    first = beh.behavior_updates[0]
    assert first >= scans[0].time + 10.0
    n_same = 0
    for rk, rb in zip(kin.results, beh.results, strict=True):
        if rk.time >= first:
            break
        assert rk.hypotheses == rb.hypotheses
        for a, b in zip(rk.tracks, rb.tracks, strict=True):
            assert a.track_id == b.track_id
            np.testing.assert_array_equal(a.state, b.state)
        n_same += 1
    assert n_same > 10


# ---------------------------------------------------------------- motion
def test_training_filter_keeps_a_parked_car_where_the_tracker_would():
    # the classifiers learn from the trials' filter: with the stopped mode a car waiting at a
    # light (P_D near P_min, so almost never seen) stays put and its speed estimate at 0, as
    # in the tracker; the single-mode filter lets the waiting car's estimate wander off
    from topotrack.experiments.intersection import (
        default_motion,
        default_stopped_mode,
        make_sensor,
    )
    from topotrack.tracking.behavior import _training_filter

    t = np.arange(0.0, 60.0, 1.0 / RATE)
    v = np.where(t < 15, 10.0, np.where(t < 40, 0.0, 10.0))  # drive, wait 25 s, drive
    xy = np.zeros((50, t.size, 2))
    xy[:, :, 0] = np.cumsum(v) / RATE - 300.0
    v_true = np.tile(v, (50, 1))
    sensor = make_sensor(sigma_angle=3e-4, frame_rate=RATE, clutter_rate=0.0)
    parked = (t >= 20) & (t < 40)
    err, speed = {}, {}
    for name, stop in (("single", None), ("two-mode", default_stopped_mode())):
        est = _training_filter(xy, v_true, sensor, default_motion(), np.random.default_rng(0),
                               stopped_mode=stop)
        err[name] = np.abs(est[:, parked, 0] - xy[:, parked, 0]).mean()
        speed[name] = np.hypot(est[:, parked, 2], est[:, parked, 3]).mean()
    assert err["two-mode"] < 4.0  # metres, mean over the wait (the lanes are 3.2 m apart)
    assert 2.0 * err["two-mode"] < err["single"]
    assert speed["two-mode"] < 0.05 < speed["single"]


def test_damped_velocity_is_the_exact_discretization():
    m = DampedVelocity(time_constant=2.0, noise_intensity=3.0)
    dt = 0.7
    b = 1.0 / m.time_constant
    A = np.zeros((4, 4))
    A[0, 2] = A[1, 3] = 1.0
    A[2, 2] = A[3, 3] = -b
    G = np.zeros((4, 4))
    G[2, 2] = G[3, 3] = m.noise_intensity
    # Van Loan: expm of [[-A, G], [0, A^T]] dt gives F and Q
    M = expm(np.block([[-A, G], [np.zeros((4, 4)), A.T]]) * dt)
    F = M[4:, 4:].T
    Q = F @ M[:4, 4:]
    np.testing.assert_allclose(m.transition(dt), F, atol=1e-12)
    np.testing.assert_allclose(m.covariance(dt), Q, atol=1e-12)


def test_damped_velocity_tends_to_constant_velocity():
    m = DampedVelocity(time_constant=1e7, noise_intensity=2.0)
    cv = ConstantVelocity(noise_intensity=2.0)
    np.testing.assert_allclose(m.transition(0.5), cv.transition(0.5), atol=1e-7)
    np.testing.assert_allclose(m.covariance(0.5), cv.covariance(0.5), rtol=1e-5, atol=1e-7)


def test_damped_velocity_bad_input():
    with pytest.raises(ValueError, match="time_constant must be a finite number > 0"):
        DampedVelocity(time_constant=0.0)
    with pytest.raises(ValueError, match="dt must be a finite number >= 0"):
        DampedVelocity().transition(-1.0)


def test_cli_verifies_the_shipped_models(capsys, tmp_path):
    import argparse

    from topotrack.tracking.behavior import add_cli_arguments, run_cli

    parser = add_cli_arguments(argparse.ArgumentParser())
    assert run_cli(parser.parse_args([])) == 0
    out = capsys.readouterr().out
    assert "persistence_w10: held-out accuracy" in out
    assert run_cli(parser.parse_args(["--output", str(tmp_path)])) == 1
    assert "has no 'behavior_model' section" in capsys.readouterr().err
