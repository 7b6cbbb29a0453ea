"""Tests of topotrack.models: the Poisson model, the model factories, class log-likelihoods."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy import stats
from sklearn.linear_model import LogisticRegression, SGDClassifier
from sklearn.naive_bayes import MultinomialNB
from sklearn.pipeline import Pipeline
from sklearn.preprocessing import FunctionTransformer
from sklearn.utils.estimator_checks import parametrize_with_checks

from topotrack.models import (
    MODEL_NAMES,
    PoissonNB,
    check_counts,
    class_log_likelihood,
    logistic_regression,
    make_models,
    multinomial,
)

# Tiny data set: class 0 puts its counts in bin 1, class 1 in bin 0.
X_TINY = np.array([[0, 2], [0, 4], [4, 0], [2, 0]])
Y_TINY = np.array([0, 0, 1, 1])


def poisson_counts(n_per_class=40, seed=0):
    """Two classes of Poisson counts over 6 bins with different rate profiles."""
    rng = np.random.default_rng(seed)
    rates = np.array([[3.0, 1.0, 0.2, 0.0, 2.0, 0.5], [0.5, 2.0, 2.0, 1.0, 0.2, 0.5]])
    X = np.vstack([rng.poisson(r, size=(n_per_class, r.size)) for r in rates])
    y = np.repeat([0, 1], n_per_class)
    return X, y, rates


@parametrize_with_checks([PoissonNB(), PoissonNB(alpha=1.0, fit_prior=False)])
def test_poisson_nb_passes_scikit_learn_checks(estimator, check):
    check(estimator)


def test_poisson_rates_and_likelihood_by_hand():
    clf = PoissonNB(alpha=0.1).fit(X_TINY, Y_TINY)
    # lambda_{c,i} = (alpha + sum of counts) / N_c with N_c = 2.
    np.testing.assert_allclose(clf.rate_, [[0.05, 3.05], [3.05, 0.05]])
    np.testing.assert_array_equal(clf.class_count_, [2, 2])
    np.testing.assert_array_equal(clf.feature_count_, [[0, 6], [6, 0]])
    x = np.array([[1, 2]])
    # log p(x | 0) = 1 log 0.05 - 0.05 + 2 log 3.05 - 3.05 - log(1! 2!)
    expected_0 = math.log(0.05) - 0.05 + 2 * math.log(3.05) - 3.05 - math.log(2)
    expected_1 = math.log(3.05) - 3.05 + 2 * math.log(0.05) - 0.05 - math.log(2)
    np.testing.assert_allclose(clf.log_likelihood(x), [[expected_0, expected_1]])
    np.testing.assert_allclose(class_log_likelihood(clf, x), [[expected_0, expected_1]])
    # Equal priors: the posterior is the normalized likelihood.
    p0 = 1.0 / (1.0 + math.exp(expected_1 - expected_0))
    np.testing.assert_allclose(clf.predict_proba(x), [[p0, 1 - p0]])
    assert clf.predict(x)[0] == 0


def test_poisson_likelihood_matches_scipy_poisson():
    X, y, _ = poisson_counts()
    clf = PoissonNB(alpha=0.5).fit(X, y)
    oracle = np.stack(
        [stats.poisson.logpmf(X, clf.rate_[k]).sum(axis=1) for k in range(2)], axis=1
    )
    np.testing.assert_allclose(clf.log_likelihood(X), oracle, rtol=1e-12)


def test_poisson_rate_tends_to_the_paper_mle_and_recovers_rates():
    X, y, rates = poisson_counts(n_per_class=4000, seed=1)
    clf = PoissonNB(alpha=1e-9).fit(X, y)
    means = np.stack([X[y == k].mean(axis=0) for k in range(2)])
    np.testing.assert_allclose(clf.rate_, means, atol=1e-9)
    np.testing.assert_allclose(clf.rate_, rates, atol=0.1)
    # The zero-rate bin (class 0, bin 3) stays positive: no log 0.
    assert clf.rate_[0, 3] > 0
    assert np.all(np.isfinite(clf.log_likelihood([[0, 0, 0, 5, 0, 0]])))


def test_poisson_unseen_bin_lowers_likelihood_without_minus_infinity():
    clf = PoissonNB(alpha=0.1).fit(X_TINY, Y_TINY)
    ll = clf.log_likelihood([[3, 0]])
    assert np.all(np.isfinite(ll))
    assert ll[0, 1] > ll[0, 0]


def test_poisson_priors():
    X = np.array([[1], [1], [1], [3]])
    y = np.array([0, 0, 0, 1])
    fitted = PoissonNB().fit(X, y)
    np.testing.assert_allclose(np.exp(fitted.class_log_prior_), [0.75, 0.25])
    uniform = PoissonNB(fit_prior=False).fit(X, y)
    np.testing.assert_allclose(np.exp(uniform.class_log_prior_), [0.5, 0.5])
    fixed = PoissonNB(class_prior=[0.1, 0.9]).fit(X, y)
    np.testing.assert_allclose(np.exp(fixed.class_log_prior_), [0.1, 0.9])
    # The prior moves the posterior but not the likelihood.
    x = [[2]]
    np.testing.assert_allclose(uniform.log_likelihood(x), fixed.log_likelihood(x))
    assert fixed.predict_proba(x)[0, 1] > uniform.predict_proba(x)[0, 1]


def test_poisson_string_labels():
    clf = PoissonNB().fit(X_TINY, np.array(["normal", "normal", "aggressive", "aggressive"]))
    assert list(clf.classes_) == ["aggressive", "normal"]
    assert list(clf.predict([[0, 3], [3, 0]])) == ["normal", "aggressive"]


@pytest.mark.parametrize(
    ("bad", "match"),
    [
        ([[0, -1], [0, 4], [4, 0], [2, 0]], "Negative values in data: X must hold non-negative"),
        ([[0, 1.5], [0, 4], [4, 0], [2, 0]], r"X must hold integer counts; got 1.5 at row 0"),
    ],
)
def test_poisson_rejects_bad_counts_in_fit(bad, match):
    with pytest.raises(ValueError, match=match):
        PoissonNB().fit(bad, Y_TINY)


@pytest.mark.parametrize(
    ("bad", "match"),
    [([[0, -2]], "non-negative counts; got -2 at row 0, column 1"), ([[0.25, 1]], "integer")],
)
def test_count_models_reject_bad_counts_in_likelihood(bad, match):
    poisson = PoissonNB().fit(X_TINY, Y_TINY)
    multi = multinomial().fit(X_TINY, Y_TINY)
    for method in (poisson.predict, poisson.predict_proba, poisson.log_likelihood):
        with pytest.raises(ValueError, match=match):
            method(bad)
    for model in (poisson, multi):
        with pytest.raises(ValueError, match=match):
            class_log_likelihood(model, bad)


@pytest.mark.parametrize(
    ("params", "match"),
    [
        ({"alpha": 0.0}, r"'alpha' parameter of PoissonNB must be a float in the range \(0"),
        ({"alpha": -1}, "'alpha' parameter"),
        ({"class_prior": [0.5, 0.6]}, r"class_prior must be positive and sum to 1; got \[0.5"),
        ({"class_prior": [1.0]}, r"class_prior must have one entry per class \(2\); got shape"),
    ],
)
def test_poisson_rejects_bad_parameters(params, match):
    with pytest.raises(ValueError, match=match):
        PoissonNB(**params).fit(X_TINY, Y_TINY)


def test_check_counts():
    np.testing.assert_array_equal(check_counts([[1, 2]]), [[1.0, 2.0]])
    with pytest.raises(ValueError, match=r"X must be a 2-D array of counts; got .* shape \(3,\)"):
        check_counts([1, 2, 3])
    with pytest.raises(ValueError, match="bins must hold finite counts; got nan"):
        check_counts([[np.nan]], name="bins")


def test_multinomial_is_the_paper_mle_at_alpha_zero():
    X = np.array([[1, 3], [0, 4], [3, 1]])
    clf = multinomial(alpha=0.0).fit(X, [0, 0, 1])
    # theta_c = sum of the class's rows / total count of the class
    np.testing.assert_allclose(np.exp(clf.feature_log_prob_), [[1 / 8, 7 / 8], [3 / 4, 1 / 4]])


def test_multinomial_log_likelihood_matches_scipy_multinomial():
    X, y, _ = poisson_counts()
    clf = multinomial(alpha=1.0).fit(X, y)
    theta = np.exp(clf.feature_log_prob_)
    oracle = np.stack(
        [stats.multinomial.logpmf(X, n=X.sum(axis=1), p=theta[k]) for k in range(2)], axis=1
    )
    np.testing.assert_allclose(class_log_likelihood(clf, X), oracle, rtol=1e-10)


def test_multinomial_likelihood_by_hand():
    clf = multinomial(alpha=1.0).fit(X_TINY, Y_TINY)
    # theta_0 = ([0, 6] + 1) / 8
    ll = class_log_likelihood(clf, [[1, 2]])
    expected_0 = math.log(3) + math.log(1 / 8) + 2 * math.log(7 / 8)
    expected_1 = math.log(3) + math.log(7 / 8) + 2 * math.log(1 / 8)
    np.testing.assert_allclose(ll, [[expected_0, expected_1]])


def test_multinomial_rejects_wrong_number_of_bins():
    clf = multinomial().fit(X_TINY, Y_TINY)
    with pytest.raises(ValueError, match="X must have 2 features"):
        class_log_likelihood(clf, [[1, 2, 3]])


def test_logistic_log_likelihood_is_posterior_over_prior():
    X, y, _ = poisson_counts()
    clf = logistic_regression(seed=3).fit(X, y)
    assert isinstance(clf, SGDClassifier) and clf.loss == "log_loss"
    ll = class_log_likelihood(clf, X)
    assert np.all(np.isfinite(ll))  # scikit-learn's log(predict_proba) underflows to -inf here
    proba = clf.predict_proba(X)
    finite = proba > 1e-8  # scikit-learn computes 1 - p, which loses digits below that
    np.testing.assert_allclose(ll[finite], np.log(proba[finite]) + np.log(2), rtol=1e-6)
    # For two classes the log-likelihood ratio is the decision function (uniform prior) ...
    np.testing.assert_allclose(ll[:, 1] - ll[:, 0], clf.decision_function(X), atol=1e-9)
    # ... and a prior shifts it by the log prior odds.
    ll_prior = class_log_likelihood(clf, X, class_prior=[0.8, 0.2])
    np.testing.assert_allclose(
        ll_prior[:, 1] - ll_prior[:, 0], clf.decision_function(X) + math.log(4), atol=1e-9
    )
    assert clf.score(X, y) > 0.85


def test_multiclass_logistic_log_posterior_is_stable_and_right():
    rng = np.random.default_rng(0)
    X = rng.poisson(2.0, size=(60, 4))
    y = np.argmax(X[:, :3], axis=1)
    for clf in (LogisticRegression(max_iter=2000), logistic_regression(seed=0)):
        clf.fit(X, y)
        ll = class_log_likelihood(clf, X, class_prior=[0.2, 0.3, 0.5])
        np.testing.assert_allclose(
            ll, np.log(clf.predict_proba(X)) - np.log([0.2, 0.3, 0.5]), rtol=1e-8
        )
        big = class_log_likelihood(clf, 1000 * X[:3])
        assert np.all(np.isfinite(big))


def test_logistic_is_reproducible_by_seed():
    X, y, _ = poisson_counts()
    a = logistic_regression(seed=5).fit(X, y).coef_
    b = logistic_regression(seed=5).fit(X, y).coef_
    np.testing.assert_array_equal(a, b)


def test_log_likelihood_rejects_bad_prior_and_unsupported_models():
    clf = logistic_regression().fit(X_TINY, Y_TINY)
    with pytest.raises(ValueError, match=r"class_prior must be 2 positive numbers summing to 1"):
        class_log_likelihood(clf, X_TINY, class_prior=[0.5, 0.25])
    hinge = SGDClassifier(loss="hinge", random_state=0).fit(X_TINY, Y_TINY)
    with pytest.raises(TypeError, match="got SGDClassifier, which has no predict_log_proba"):
        class_log_likelihood(hinge, X_TINY)


def test_log_likelihood_through_a_pipeline():
    doubled = FunctionTransformer(lambda X: 2 * np.asarray(X))
    pipe = Pipeline([("double", doubled), ("clf", PoissonNB())]).fit(X_TINY, Y_TINY)
    direct = PoissonNB().fit(2 * X_TINY, Y_TINY)
    np.testing.assert_allclose(
        class_log_likelihood(pipe, [[1, 1]]), direct.log_likelihood([[2, 2]])
    )


def test_signals_to_diagrams_to_bins_to_poisson_pipeline():
    """The end-to-end Pipeline of the design: signals -> diagrams -> bins -> PoissonNB."""
    from topotrack.features import BinnedDiagram, SublevelDiagrams

    rng = np.random.default_rng(2)
    t = np.linspace(0, 1, 60)
    y = np.repeat([0, 1], 20)
    signals = np.array(
        [np.sin(2 * np.pi * (2 + 4 * c) * t + rng.uniform(0, 6)) + rng.normal(0, 0.1, 60)
         for c in y]
    )  # fmt: skip
    pipe = Pipeline(
        [("diagrams", SublevelDiagrams()), ("bins", BinnedDiagram(r_v=5, r_h=6)),
         ("clf", PoissonNB())]
    ).fit(signals, y)  # fmt: skip
    assert pipe.score(signals, y) >= 0.9
    ll = class_log_likelihood(pipe, signals)
    bins = pipe[:-1].transform(signals)
    np.testing.assert_allclose(ll, pipe[-1].log_likelihood(bins))


def test_make_models_names_and_types():
    models = make_models(seed=1)
    assert tuple(models) == MODEL_NAMES
    assert isinstance(models["poisson"], PoissonNB)
    assert isinstance(models["multinomial"], MultinomialNB)
    assert models["logistic"].random_state == 1


@settings(max_examples=30, deadline=None)
@given(
    x=arrays(np.int64, (3, 6), elements=st.integers(0, 8)),
    seed=st.integers(0, 2**16),
)
def test_bayes_rule_recovers_each_models_posterior(x, seed):
    """Property: softmax(log p(x | c) + log prior) is the model's own predict_proba."""
    X, y, _ = poisson_counts(n_per_class=15, seed=seed)
    for name, model in make_models(seed=seed).items():
        model.fit(X, y)
        log_prior = np.log([0.5, 0.5]) if name == "logistic" else model.class_log_prior_
        joint = class_log_likelihood(model, x) + log_prior
        posterior = np.exp(joint - joint.max(axis=1, keepdims=True))
        posterior /= posterior.sum(axis=1, keepdims=True)
        np.testing.assert_allclose(posterior, model.predict_proba(x), rtol=1e-7, atol=1e-12)
