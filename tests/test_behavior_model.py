"""Tests of topotrack.behavior_model: the fitted behavior classifiers and their tempering."""

import numpy as np
import pytest
from scipy.special import expit
from sklearn.linear_model import LogisticRegression

from topotrack.behavior_model import BehaviorModels, _fit_temperature
from topotrack.models import class_log_likelihood

RATE = 2.0


def test_tempered_log_likelihood_equals_class_log_likelihood(model):
    s = np.abs(np.random.default_rng(0).normal(8.0, 3.0, size=(7, model.n_samples)))
    clf = LogisticRegression()  # the same logistic model, built by scikit-learn
    clf.coef_, clf.intercept_ = model.coef[None, :], np.array([model.intercept])
    clf.classes_, clf.n_features_in_ = np.array([0, 1]), model.coef.size
    oracle = model.temperature * class_log_likelihood(clf, model.transform(s))
    np.testing.assert_allclose(model.tempered_log_likelihood(s), oracle, rtol=0, atol=1e-12)
    np.testing.assert_allclose(model.log_likelihood(s), oracle, rtol=0, atol=1e-12)


def test_models_cover_the_ablation_and_classify_above_chance(models):
    for features in ("persistence", "summary", "samples"):
        for w in (5.0, 10.0, 20.0):
            m = models.get(features=features, window=w)
            assert m.n_samples == int(round(w * RATE)) + 1
            assert m.metrics["held_out_log_loss_tempered"] <= m.metrics["held_out_log_loss_raw"]
    assert models.get(features="persistence", window=20.0).metrics["held_out_accuracy"] > 0.6


def test_samples_features_are_the_speeds_themselves(models):
    m = models.get(features="samples", window=10.0)
    s = np.abs(np.random.default_rng(1).normal(8.0, 3.0, size=(4, m.n_samples)))
    np.testing.assert_array_equal(m.transform(s), s)
    d = s @ m.coef + m.intercept  # the logistic model on the samples, by hand
    ll = m.tempered_log_likelihood(s)
    np.testing.assert_allclose(ll[:, 1] - ll[:, 0], m.temperature * d, rtol=1e-12, atol=1e-12)


def test_temperature_recovers_an_overconfidence_factor():
    rng = np.random.default_rng(0)
    d = rng.normal(0.0, 2.0, size=20000)
    y = (rng.random(d.size) < expit(d)).astype(int)
    ll = np.column_stack([np.zeros_like(d), 5.0 * d])  # five times over-confident
    tau, raw, tempered = _fit_temperature(ll, y)
    assert tau == pytest.approx(0.2, abs=0.01)
    assert tempered < raw


def test_round_trip_and_a_foreign_file(models, tmp_path):
    again = BehaviorModels.from_arrays(models.to_arrays())
    for key, m in models.models.items():
        np.testing.assert_array_equal(again.models[key].coef, m.coef)
        assert again.models[key].binning == m.binning
    with pytest.raises(ValueError, match="not one written by BehaviorModels"):
        BehaviorModels.from_arrays({"meta": np.array("{}")})
    with pytest.raises(ValueError, match="no behavior model for features='summary', window=7"):
        models.get(features="summary", window=7)


def test_reprs_are_one_short_line(models):
    text = repr(models)
    assert text.startswith("BehaviorModels(9 models: persistence_w5, persistence_w10,")
    assert "\n" not in text and len(text) < 200
    one = repr(models.get(features="persistence", window=10.0))
    assert one.startswith("BehaviorModel(persistence_w10: logistic on 100 persistence features "
                          "of 21 speeds at 2 Hz, smoothed windows, temperature ")
    assert "held-out accuracy 0.685" in one and "array" not in one and len(one) < 160
