"""Tests of topotrack.experiments.evaluation: fitting and scoring on every subset, summaries."""

import classifier_toy
import numpy as np
import pytest
from scipy import stats
from sklearn.metrics import brier_score_loss, log_loss

from topotrack.experiments import (
    BinnedFeatures,
    evaluate,
    held_out_splits,
    log_posterior,
    summarize,
    wilson_interval,
)
from topotrack.features import BinnedDiagram
from topotrack.models import PoissonNB, logistic_regression


@pytest.fixture(scope="module")
def toy():
    """The toy problem of classifier_toy (40 signals, two classes, fixed splits)."""
    return classifier_toy.toy_problem()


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
    with pytest.raises(ValueError,
                       match=r"^confidence must be a finite number in \(0, 1\), got 1.5$"):
        summarize(records, confidence=1.5)
