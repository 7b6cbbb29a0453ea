"""Tests of topotrack.experiments: splits, evaluation, learning curves, baselines, calibration."""

import numpy as np
import pytest
from gudhi.representations import PersistenceImage
from scipy import stats
from sklearn.base import BaseEstimator, TransformerMixin
from sklearn.metrics import brier_score_loss, log_loss

from topotrack.experiments import (
    BinnedFeatures,
    PersistenceImages,
    baseline_curves,
    best_errors,
    evaluate,
    held_out_splits,
    learning_curves,
    log_posterior,
    reliability_curves,
    summarize,
    summary_statistics,
    wilson_interval,
)
from topotrack.features import BinnedDiagram
from topotrack.models import PoissonNB, logistic_regression, make_models
from topotrack.persistence import sublevel_diagrams


@pytest.fixture(scope="module")
def toy():
    """40 short signals: class 1 oscillates faster, wider in "speed"; "noise" is uninformative."""
    rng = np.random.default_rng(7)
    n, length = 40, 30
    y = np.repeat([0, 1], n // 2)
    t = np.linspace(0.0, 1.0, length)
    speed = np.array(
        [
            10 + (1 + 3 * c) * np.sin(2 * np.pi * (2 + 3 * c) * t + rng.uniform(0, 6))
            + rng.normal(0, 0.2, length)
            for c in y
        ]
    )
    noise = rng.normal(size=(n, length))
    signals = {"speed": speed, "noise": noise}
    diagrams = {k: sublevel_diagrams(v, augmented=True) for k, v in signals.items()}
    splits = held_out_splits(y, train_sizes=[6, 16], n_repeats=3, test_size=14, seed=1)
    return signals, diagrams, y, splits


# -- splits -------------------------------------------------------------------------------------


def test_splits_fixed_test_set_disjoint_stratified_and_seeded():
    y = np.array([0] * 30 + [1] * 10)
    a = held_out_splits(y, train_sizes=[4, 8, 20], n_repeats=4, test_size=0.25, seed=3)
    b = held_out_splits(y, train_sizes=[4, 8, 20], n_repeats=4, test_size=0.25, seed=3)
    assert a.test.size == 10
    assert np.bincount(y[a.test]).tolist() in ([7, 3], [8, 2])
    np.testing.assert_array_equal(np.sort(np.concatenate([a.test, a.pool])), np.arange(40))
    for key, idx in a.train.items():
        assert idx.size == key[0]
        assert np.intersect1d(idx, a.test).size == 0
        assert np.unique(idx).size == idx.size
        assert set(y[idx]) == {0, 1}  # both classes even in the smallest sets
        np.testing.assert_array_equal(idx, b.train[key])
    # 20 of the pool's 22 + 8 = 30: 3:1 class ratio kept.
    assert np.bincount(y[a.train[(20, 0)]]).tolist() == [15, 5]
    assert a.tasks()[:2] == [(4, 0), (4, 1)] and len(a.tasks()) == 12
    # Repeats differ, and another seed gives another test set.
    assert not np.array_equal(a.train[(8, 0)], a.train[(8, 1)])
    c = held_out_splits(y, train_sizes=[4], test_size=0.25, seed=4)
    assert not np.array_equal(a.test, c.test)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"train_sizes": [5], "test_size": 1.5}, r"test_size must be a fraction in \(0, 1\)"),
        ({"train_sizes": [5], "test_size": 9}, "test_size must leave at least 2 samples"),
        ({"train_sizes": [1]}, r"train_sizes must lie in \[2, 7\]"),
        ({"train_sizes": [8]}, r"train_sizes must lie in \[2, 7\] .* got \[8\]"),
        ({"train_sizes": [6, 4]}, "train_sizes must be increasing and distinct; got"),
        ({"train_sizes": [4], "n_repeats": 0}, "n_repeats must be an integer >= 1, got 0"),
    ],
)
def test_splits_reject_bad_arguments(kwargs, match):
    y = np.repeat([0, 1], 5)
    kwargs.setdefault("test_size", 3)
    with pytest.raises(ValueError, match=match):
        held_out_splits(y, **kwargs)


def test_splits_need_two_classes():
    with pytest.raises(ValueError, match="y must hold at least 2 classes; got 1"):
        held_out_splits(np.zeros(10), train_sizes=[4])


# -- evaluation ---------------------------------------------------------------------------------


def _count_featurizer(X):
    def featurize(train, test):
        return {"counts": (X[train], X[test])}

    return featurize


def test_evaluate_matches_a_manual_fit_and_sklearn_metrics():
    rng = np.random.default_rng(0)
    y = np.repeat([0, 1], 30)
    X = rng.poisson(np.where(y[:, None] == 1, [1.0, 2.0, 0.5], [1.5, 1.0, 1.0]))
    splits = held_out_splits(y, train_sizes=[10, 30], n_repeats=2, test_size=20, seed=0)
    records = evaluate(_count_featurizer(X), {"poisson": PoissonNB()}, y, splits, keep_proba=True)
    assert len(records) == 4
    for r in records:
        train = splits.train[(r["train_size"], r["repeat"])]
        model = PoissonNB().fit(X[train], y[train])
        X_test, y_test = X[splits.test], y[splits.test]
        assert r["error"] == pytest.approx(np.mean(model.predict(X_test) != y_test))
        proba = model.predict_proba(X_test)
        assert r["log_loss"] == pytest.approx(log_loss(y_test, proba), rel=1e-9)
        assert r["brier"] == pytest.approx(brier_score_loss(y_test, proba[:, 1]), rel=1e-9)
        np.testing.assert_allclose(r["proba"], proba[:, 1])
        assert r["n_test"] == 20 and r["features"] == "counts" and r["model"] == "poisson"


def test_evaluate_is_the_same_serial_and_parallel(toy):
    _, diagrams, y, splits = toy
    featurize = BinnedFeatures(diagrams, binner=BinnedDiagram(r_v=4, r_h=5))
    models = {"logistic": logistic_regression()}
    serial = evaluate(featurize, models, y, splits, seed=5)
    parallel = evaluate(featurize, models, y, splits, seed=5, n_jobs=2)
    assert serial == parallel
    other = evaluate(featurize, models, y, splits, seed=6)
    assert [r["error"] for r in other] != [] and len(other) == len(serial)


def test_log_posterior_is_finite_where_predict_log_proba_is_not():
    X = np.array([[0, 1], [0, 2], [3, 0], [4, 0]])
    y = np.array([0, 0, 1, 1])
    clf = logistic_regression(alpha=1e-6).fit(X, y)
    far = np.array([[0, 10_000]])
    with np.errstate(divide="ignore"):
        assert np.isneginf(clf.predict_log_proba(far)).any()
    lp = log_posterior(clf, far)
    assert np.all(np.isfinite(lp)) and lp[0, 1] < -100
    nb = PoissonNB().fit(X, y)
    np.testing.assert_allclose(log_posterior(nb, X), nb.predict_log_proba(X))


def test_summarize_by_hand_and_wilson_against_scipy():
    records = [
        {"features": "f", "model": "m", "train_size": 10, "repeat": r, "n_test": 100,
         "error": e, "log_loss": 0.1 * (r + 1), "brier": 0.05}
        for r, e in enumerate([0.02, 0.04, 0.06])
    ]  # fmt: skip
    (row,) = summarize(records)
    assert row["error_mean"] == pytest.approx(0.04)
    assert row["error_std"] == pytest.approx(0.02)
    half = stats.t.ppf(0.975, 2) * 0.02 / np.sqrt(3)
    assert (row["error_ci_low"], row["error_ci_high"]) == pytest.approx((0.04 - half, 0.04 + half))
    ci = stats.binomtest(4, 100).proportion_ci(confidence_level=0.95, method="wilson")
    assert (row["error_wilson_low"], row["error_wilson_high"]) == pytest.approx((ci.low, ci.high))
    assert row["log_loss_mean"] == pytest.approx(0.2) and row["brier_mean"] == pytest.approx(0.05)
    assert row["n_repeats"] == 3
    np.testing.assert_allclose(wilson_interval(0.04, 100), [ci.low, ci.high])
    # At an error of 0 the interval starts exactly at 0 (no round-off below or above it).
    low, high = wilson_interval(0.0, 300)
    assert low == 0.0 and high == pytest.approx(stats.binomtest(0, 300).proportion_ci(
        method="wilson").high)
    with pytest.raises(ValueError, match=r"confidence must be in \(0, 1\); got 1.5"):
        summarize(records, confidence=1.5)


def test_best_errors_picks_the_lowest_mean_at_the_largest_size():
    rows = [
        {"features": "a", "model": "m1", "train_size": 5, "error_mean": 0.0},
        {"features": "a", "model": "m1", "train_size": 9, "error_mean": 0.3},
        {"features": "a", "model": "m2", "train_size": 9, "error_mean": 0.1},
        {"features": "b", "model": "m1", "train_size": 9, "error_mean": 0.2},
    ]
    best = best_errors(rows)
    assert [(r["features"], r["model"]) for r in best] == [("a", "m2"), ("b", "m1")]
    assert best_errors(rows, train_size=5)[0]["error_mean"] == 0.0
    with pytest.raises(ValueError, match=r"train_size must be one of \[5, 9\]; got 7"):
        best_errors(rows, train_size=7)


# -- learning curves ----------------------------------------------------------------------------


class SpyBinner(TransformerMixin, BaseEstimator):
    """Stand-in binner: remembers the diagrams it was fitted on; one feature, the point count."""

    fitted_on = []

    def fit(self, X, y=None):
        SpyBinner.fitted_on.append([np.asarray(d) for d in X])
        return self

    def transform(self, X):
        return np.array([[len(d)] for d in X])


def test_binning_is_fitted_on_training_diagrams_only(toy):
    _, diagrams, _, splits = toy
    SpyBinner.fitted_on = []
    featurize = BinnedFeatures(diagrams, binner=SpyBinner())
    train = splits.train[(6, 0)]
    features = featurize(train, splits.test)
    assert len(SpyBinner.fitted_on) == 2  # one binner per behavior function
    for fitted, name in zip(SpyBinner.fitted_on, ["speed", "noise"], strict=True):
        assert len(fitted) == train.size
        for d, i in zip(fitted, train, strict=True):
            np.testing.assert_array_equal(d, diagrams[name][i])
    # Combined: the bins of every function side by side.
    X_train, X_test = features["combined"]
    np.testing.assert_array_equal(X_train, np.hstack([features["speed"][0], features["noise"][0]]))
    assert X_test.shape == (splits.test.size, 2)


def test_binned_features_reject_unequal_diagram_lists(toy):
    _, diagrams, _, _ = toy
    with pytest.raises(ValueError, match="same number of diagrams per function"):
        BinnedFeatures({"speed": diagrams["speed"], "noise": diagrams["noise"][:-1]})


def test_learning_curves_separate_the_toy_classes(toy):
    _, diagrams, y, splits = toy
    records = learning_curves(diagrams, y, splits, binner=BinnedDiagram(r_v=4, r_h=5))
    assert len(records) == 3 * 3 * 2 * 3  # feature sets x models x sizes x repeats
    summary = {(r["features"], r["model"], r["train_size"]): r for r in summarize(records)}
    # The informative function is learned by every model; pure noise stays near chance.
    for model in make_models():
        assert summary[("speed", model, 16)]["error_mean"] <= 0.1
    assert np.mean([summary[("noise", m, 16)]["error_mean"] for m in make_models()]) >= 0.2


# -- baselines ----------------------------------------------------------------------------------


def test_summary_statistics_by_hand():
    X, names = summary_statistics({"a": [[1.0, 2.0, 3.0]], "b": [[0.0, 4.0]]})
    np.testing.assert_allclose(X, [[3.0, 2.0, np.std([1, 2, 3]), 4.0, 2.0, 2.0]])
    assert names == ["a_max", "a_mean", "a_std", "b_max", "b_mean", "b_std"]
    with pytest.raises(ValueError, match=r"signals\['a'\] must hold one non-empty 1-D signal"):
        summary_statistics({"a": [[]]})


def test_persistence_images_match_gudhi_and_the_formula():
    diagrams = [np.array([[0.0, 1.0], [0.5, 0.5], [1.0, 3.0]]), np.array([[0.2, 2.0], [1.0, 1.0]])]
    imager = PersistenceImages(resolution=4, bandwidth=0.25).fit(diagrams)
    np.testing.assert_allclose(imager.im_range_, [0.0, 1.0, 0.0, 2.0])
    assert imager.sigma_ == pytest.approx(0.5)
    images = imager.transform(diagrams)
    # gudhi on all points, diagonal ones included (weight 0), same range and width.
    oracle = PersistenceImage(
        bandwidth=0.5, weight=lambda p: p[1], resolution=[4, 4], im_range=[0.0, 1.0, 0.0, 2.0]
    ).fit_transform(diagrams)
    np.testing.assert_allclose(images, oracle / oracle.max())
    assert images.max() == pytest.approx(1.0)
    # One pixel by hand: diagram 1 at (birth 0, lifetime 0), before scaling. Its points are
    # (b, l) = (0.2, 1.8) with weight 1.8 and (1.0, 0.0) with weight 0; sigma^2 = 0.25.
    pixel = 1.8 * np.exp(-(0.2**2 + 1.8**2) / (2 * 0.25)) / (2 * np.pi * 0.25)
    assert oracle[1].reshape(4, 4)[0, 0] == pytest.approx(pixel)


@pytest.mark.parametrize(
    ("params", "match"),
    [
        ({"resolution": 1}, "resolution must be an integer >= 2, got 1"),
        ({"bandwidth": 0}, "bandwidth must be a positive number; got 0"),
        ({"weight": "linear"}, "weight must be 'persistence' or 'constant'; got 'linear'"),
    ],
)
def test_persistence_images_reject_bad_parameters(params, match):
    with pytest.raises(ValueError, match=match):
        PersistenceImages(**params).fit([np.array([[0.0, 1.0]])])


def test_baselines_on_the_same_splits(toy):
    signals, diagrams, y, splits = toy
    records = baseline_curves(signals, diagrams, y, splits, keep_proba=True)
    names = {r["features"] for r in records}
    assert names == {
        "speed_stats", "noise_stats", "speed_max", "combined_stats",
        "speed_image", "noise_image", "combined_image",
    }  # fmt: skip
    assert {r["model"] for r in records} == {"logistic"}
    assert {(r["train_size"], r["repeat"]) for r in records} == set(splits.tasks())
    best = {r["features"]: r["error_mean"] for r in best_errors(records)}
    assert best["speed_stats"] <= 0.15  # the toy classes differ in amplitude: stats see it
    with pytest.raises(ValueError, match="signals and diagrams must not both be None"):
        baseline_curves(None, None, y, splits)


# -- calibration --------------------------------------------------------------------------------


def test_reliability_curves_by_hand():
    records = [
        {"features": "f", "model": "m", "train_size": 8, "proba": np.array([0.05, 0.15, 0.95])},
        {"features": "f", "model": "m", "train_size": 8, "proba": np.array([0.12, 0.5, 1.0])},
        {"features": "f", "model": "m", "train_size": 4, "proba": np.array([0.9, 0.9, 0.9])},
    ]
    curve = reliability_curves(records, [0, 1, 1], n_bins=2)
    # Bin [0, 0.5): 0.05 (y 0), 0.15 (y 1), 0.12 (y 0); bin [0.5, 1]: 0.95, 0.5, 1.0 (y 1, 1, 1).
    assert [r["bin"] for r in curve] == [0, 1]
    assert curve[0]["mean_predicted"] == pytest.approx((0.05 + 0.15 + 0.12) / 3)
    assert curve[0]["fraction_positive"] == pytest.approx(1 / 3) and curve[0]["count"] == 3
    assert curve[1]["mean_predicted"] == pytest.approx((0.95 + 0.5 + 1.0) / 3)
    assert curve[1]["fraction_positive"] == 1.0
    small = reliability_curves(records, [0, 1, 1], n_bins=2, train_size=4)
    assert [(r["bin"], r["count"]) for r in small] == [(1, 3)]


def test_reliability_curves_reject_bad_input():
    records = [{"features": "f", "model": "m", "train_size": 8, "proba": np.array([0.1, 0.9])}]
    with pytest.raises(ValueError, match="y_test must hold 0/1 indicators"):
        reliability_curves(records, [0, 2])
    with pytest.raises(ValueError, match=r"y_test must have one entry per test sample \(2\)"):
        reliability_curves(records, [0, 1, 1])
    with pytest.raises(ValueError, match="keep_proba=True"):
        reliability_curves([{"train_size": 8}], [0, 1])
    with pytest.raises(ValueError, match="n_bins must be an integer >= 1, got 0"):
        reliability_curves(records, [0, 1], n_bins=0)
