"""Classifiers of binned persistence diagrams, and the class log-likelihoods the tracker uses.

Three models of a binned diagram :math:`\\mathbf{x} \\in \\mathbb{N}^K` (the
flattened :math:`r_v \\times r_h` count matrix of
:class:`topotrack.features.BinnedDiagram`) are studied in the paper's section
"Learning Behavior from Diagrams" (Bendich et al.):

* logistic regression trained by stochastic gradient descent: scikit-learn's
  :class:`~sklearn.linear_model.SGDClassifier` with ``loss="log_loss"``
  (:func:`logistic_regression` builds it with the settings we use);
* independent Poisson counts per bin and class: :class:`PoissonNB`, written here;
* a multinomial draw of the counts: scikit-learn's
  :class:`~sklearn.naive_bayes.MultinomialNB` (:func:`multinomial` builds it).

:func:`class_log_likelihood` turns any of the three, once fitted, into the
per-class log-likelihoods :math:`\\log p(\\mathbf{x} \\mid c)` that the behavior
term of the tracker consumes; :func:`make_models` returns the three, unfitted,
under the names the experiments and figures use.

**Classes and factories.** :class:`PoissonNB` is a class because scikit-learn has no Poisson
naive Bayes; the other two models *are* scikit-learn's estimators, so :func:`logistic_regression`
and :func:`multinomial` are factories (lower-case, like :func:`sklearn.pipeline.make_pipeline`):
each returns an unfitted ``SGDClassifier`` or ``MultinomialNB`` with the paper's settings, which
``get_params``, ``clone`` and ``GridSearchCV`` treat as the scikit-learn classes they are. So
``PoissonNB(alpha=0.1)``, ``logistic_regression(seed=0)`` and ``multinomial(alpha=1.0)`` are the
three spellings; :func:`make_models` gives all three at once.
"""

from __future__ import annotations

from numbers import Real

import numpy as np
from scipy.special import gammaln, logsumexp
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.linear_model import LogisticRegression, SGDClassifier
from sklearn.naive_bayes import MultinomialNB
from sklearn.pipeline import Pipeline
from sklearn.utils._param_validation import Interval
from sklearn.utils.multiclass import check_classification_targets
from sklearn.utils.validation import check_is_fitted, validate_data

from topotrack._validation import (
    ParameterError,
    check_integer,
    check_labels,
    check_positive,
    check_real,
    check_seed,
)

__all__ = [
    "MODEL_NAMES",
    "PoissonNB",
    "check_counts",
    "class_log_likelihood",
    "logistic_regression",
    "make_models",
    "multinomial",
]

MODEL_NAMES = ("logistic", "poisson", "multinomial")
"""The three models of the paper, in its order (and the keys of :func:`make_models`)."""


def check_counts(X, *, name="X"):
    """Validate a matrix of bin counts: finite, non-negative, integer-valued.

    Parameters
    ----------
    X : (n_samples, n_features) array-like
        Feature vectors of binned diagrams, one per row.
    name : str, default="X"
        The argument's name, used in the error message.

    Returns
    -------
    X : (n_samples, n_features) ndarray of float64
        The same values, as floats (the count models compute in floating point).

    Raises
    ------
    ValueError
        If ``X`` is not 2-D, holds a non-finite, negative or non-integer entry.
        The message names the first offending entry.

    Examples
    --------
    >>> check_counts([[0, 2], [1, 3]])
    array([[0., 2.],
           [1., 3.]])
    >>> check_counts([[0, 1.5]])
    Traceback (most recent call last):
        ...
    ValueError: X must hold integer counts; got 1.5 at row 0, column 1
    """
    X = np.asarray(X, dtype=np.float64)
    if X.ndim != 2:
        raise ValueError(f"{name} must be a 2-D array of counts; got an array of shape {X.shape}")
    _check_count_values(X, name)
    return X


def _check_count_values(X, name):
    for rule, bad in (
        ("finite", ~np.isfinite(X)),
        ("non-negative", X < 0),
        ("integer", X != np.round(X)),
    ):
        if bad.any():
            row, col = np.argwhere(bad)[0]
            # scikit-learn's estimator checks expect the words "Negative values in data".
            lead = "Negative values in data: " if rule == "non-negative" else ""
            raise ValueError(
                f"{lead}{name} must hold {rule} counts; got {X[row, col]:g} "
                f"at row {row}, column {col}"
            )


class PoissonNB(ClassifierMixin, BaseEstimator):
    """Naive Bayes with independent Poisson counts per bin and class.

    Each of the :math:`K` bins of a binned diagram :math:`\\mathbf{x}` is an
    independent Poisson count with a rate :math:`\\lambda_{c,i}` for class
    :math:`c`:

    .. math::

        p(\\mathbf{x} \\mid c) = \\prod_{i=1}^{K}
            \\frac{\\lambda_{c,i}^{x_i}\\, e^{-\\lambda_{c,i}}}{x_i!},
        \\qquad
        \\lambda_{c,i} = \\frac{\\alpha + \\sum_{n : y_n = c} X_{n,i}}{N_c},

    where :math:`X_{n,i}` are the training counts (rows of ``X``), :math:`N_c`
    the number of training rows of class :math:`c` and :math:`\\alpha` the
    pseudo-count ``alpha``. The predicted class maximizes
    :math:`\\log p(\\mathbf{x} \\mid c) + \\log \\pi_c`, with :math:`\\pi_c` the
    class prior (the class frequencies if ``fit_prior``, else uniform, or
    ``class_prior`` if given); :meth:`predict_proba` is the posterior
    :math:`p(c \\mid \\mathbf{x}) \\propto p(\\mathbf{x} \\mid c)\\, \\pi_c`.

    Parameters
    ----------
    alpha : float, default=0.1
        Pseudo-count :math:`\\alpha > 0` added to every bin's total before
        dividing by :math:`N_c`. It keeps a bin never seen in a class at a small
        positive rate, so a count there lowers the likelihood instead of making
        it zero (:math:`\\log 0`). :math:`\\lambda_{c,i}` is the maximum a
        posteriori rate under the prior :math:`p(\\lambda) \\propto
        \\lambda^{\\alpha}`; as :math:`\\alpha \\to 0` it tends to the paper's
        maximum likelihood estimate, the mean count.
    fit_prior : bool, default=True
        Learn the class prior from the class frequencies; if False, use a
        uniform prior (pure maximum likelihood classification, as in the paper).
    class_prior : (n_classes,) array-like, default=None
        Fixed class prior; overrides ``fit_prior``. Must be positive and sum to 1.

    Attributes
    ----------
    classes_ : (n_classes,) ndarray
        The class labels, sorted.
    class_count_ : (n_classes,) ndarray of float64
        :math:`N_c`, the number of training rows of each class.
    feature_count_ : (n_classes, n_features) ndarray of float64
        :math:`\\sum_{n : y_n = c} X_{n,i}`, the total count of each bin per class.
    rate_ : (n_classes, n_features) ndarray of float64
        :math:`\\lambda_{c,i}`, the fitted rates.
    class_log_prior_ : (n_classes,) ndarray of float64
        :math:`\\log \\pi_c`.
    n_features_in_ : int
        :math:`K`, the number of bins.

    See Also
    --------
    sklearn.naive_bayes.MultinomialNB : the paper's multinomial model.
    class_log_likelihood : :math:`\\log p(\\mathbf{x} \\mid c)` for any of the three models.

    Notes
    -----
    The paper prints the Poisson probability as
    :math:`p_\\text{Poisson}(x \\mid \\lambda) = \\lambda^{-x} e^{-\\lambda} / x!`,
    a typo: the Poisson probability mass function is
    :math:`\\lambda^{x} e^{-\\lambda} / x!`, which is what this class uses. The
    paper's rate is the plain mean count; we add the pseudo-count ``alpha``
    (see above) and allow a class prior, which is uniform with
    ``fit_prior=False``. Rows must be counts: a negative or non-integer entry
    raises a :class:`ValueError` (the Poisson mass of a non-integer is undefined).

    References
    ----------
    P. Bendich et al., "Topological and Statistical Behavior Classifiers for
    Tracking Applications", section "Models for binned diagrams".

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[0, 2], [0, 4], [4, 0], [2, 0]])
    >>> y = np.array([0, 0, 1, 1])
    >>> clf = PoissonNB(alpha=0.1).fit(X, y)
    >>> clf.rate_
    array([[0.05, 3.05],
           [3.05, 0.05]])
    >>> clf.predict([[0, 3], [2, 1]])
    array([0, 1])
    >>> clf.predict_proba([[1, 1]]).round(3)
    array([[0.5, 0.5]])
    """

    _parameter_constraints = {
        "alpha": [Interval(Real, 0, None, closed="neither")],
        "fit_prior": ["boolean"],
        "class_prior": ["array-like", None],
    }

    def __init__(self, *, alpha=0.1, fit_prior=True, class_prior=None):
        self.alpha = alpha
        self.fit_prior = fit_prior
        self.class_prior = class_prior

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.positive_only = True
        # The estimator checks round their data to integers only for "categorical" estimators;
        # our input is integer counts, so we declare it and they feed us counts.
        tags.input_tags.categorical = True
        return tags

    def fit(self, X, y):
        """Fit the Poisson rates and the class prior.

        Parameters
        ----------
        X : (n_samples, n_features) array-like of non-negative integers
            Training bin counts, one binned diagram per row.
        y : (n_samples,) array-like
            Class labels.

        Returns
        -------
        self : PoissonNB
            The fitted estimator.
        """
        self._validate_params()
        X, y = validate_data(self, X, y, dtype=np.float64)
        check_classification_targets(y)
        _check_count_values(X, "X")
        self.classes_, y_index = np.unique(y, return_inverse=True)
        n_classes = self.classes_.size
        indicator = np.zeros((X.shape[0], n_classes))
        indicator[np.arange(X.shape[0]), y_index] = 1.0
        self.class_count_ = indicator.sum(axis=0)
        self.feature_count_ = indicator.T @ X
        self.rate_ = (self.feature_count_ + self.alpha) / self.class_count_[:, None]
        self.class_log_prior_ = self._log_prior(n_classes)
        return self

    def _log_prior(self, n_classes):
        if self.class_prior is not None:
            prior = np.asarray(self.class_prior, dtype=np.float64)
            if prior.shape != (n_classes,):
                raise ValueError(
                    f"class_prior must have one entry per class ({n_classes}); "
                    f"got shape {prior.shape}"
                )
            if np.any(prior <= 0) or not np.isclose(prior.sum(), 1.0):
                raise ValueError(
                    f"class_prior must be positive and sum to 1; got {prior.tolist()}"
                )
            return np.log(prior)
        if self.fit_prior:
            return np.log(self.class_count_) - np.log(self.class_count_.sum())
        return np.full(n_classes, -np.log(n_classes))

    def _check_X(self, X):
        check_is_fitted(self)
        try:
            X = validate_data(self, X, dtype=np.float64, reset=False)
        except ValueError as err:  # scikit-learn's words, with the argument named
            raise ValueError(f"X must be a 2-D array of bin counts, one row per sample: "
                             f"{err}") from err
        _check_count_values(X, "X")
        return X

    def score(self, X, y, sample_weight=None):
        """Mean accuracy on ``X`` against the labels ``y`` (scikit-learn's ``score``)."""
        X = self._check_X(X)
        y = check_labels(y)
        if y.shape != (X.shape[0],):
            raise ParameterError(f"y must hold one label per row of X ({X.shape[0]}), got "
                                 f"shape {y.shape}")  # fmt: skip
        return super().score(X, y, sample_weight=sample_weight)

    def log_likelihood(self, X):
        """Per-class log-likelihoods :math:`\\log p(\\mathbf{x} \\mid c)`, exact.

        .. math::

            \\log p(\\mathbf{x} \\mid c) = \\sum_i x_i \\log \\lambda_{c,i}
                - \\lambda_{c,i} - \\log \\Gamma(x_i + 1)

        Parameters
        ----------
        X : (n_samples, n_features) array-like of non-negative integers
            Bin counts.

        Returns
        -------
        (n_samples, n_classes) ndarray of float64
            Column ``k`` is the log-likelihood under class ``classes_[k]``.
        """
        X = self._check_X(X)
        return self._log_likelihood(X)

    def _log_likelihood(self, X):
        log_factorial = gammaln(X + 1.0).sum(axis=1, keepdims=True)
        return X @ np.log(self.rate_).T - self.rate_.sum(axis=1) - log_factorial

    def predict_joint_log_proba(self, X):
        """Joint log-probabilities :math:`\\log p(\\mathbf{x} \\mid c) + \\log \\pi_c`.

        Parameters
        ----------
        X : (n_samples, n_features) array-like of non-negative integers
            Bin counts.

        Returns
        -------
        (n_samples, n_classes) ndarray of float64
        """
        X = self._check_X(X)
        return self._log_likelihood(X) + self.class_log_prior_

    def predict_log_proba(self, X):
        """Log posterior :math:`\\log p(c \\mid \\mathbf{x})`, columns ordered as ``classes_``.

        Parameters
        ----------
        X : (n_samples, n_features) array-like of non-negative integers
            Bin counts.

        Returns
        -------
        (n_samples, n_classes) ndarray of float64
        """
        joint = self.predict_joint_log_proba(X)
        return joint - logsumexp(joint, axis=1, keepdims=True)

    def predict_proba(self, X):
        """Posterior :math:`p(c \\mid \\mathbf{x})`, columns ordered as ``classes_``.

        Parameters
        ----------
        X : (n_samples, n_features) array-like of non-negative integers
            Bin counts.

        Returns
        -------
        (n_samples, n_classes) ndarray of float64
        """
        return np.exp(self.predict_log_proba(X))

    def predict(self, X):
        """The class of largest posterior (largest prior-weighted likelihood).

        Parameters
        ----------
        X : (n_samples, n_features) array-like of non-negative integers
            Bin counts.

        Returns
        -------
        (n_samples,) ndarray
            Labels from ``classes_``.
        """
        joint = self.predict_joint_log_proba(X)
        return self.classes_[np.argmax(joint, axis=1)]


def logistic_regression(*, seed=0, alpha=1e-3, max_iter=1000, tol=1e-3):
    """Factory: logistic regression by stochastic gradient descent, as in the paper.

    .. math::

        p(c \\mid \\mathbf{x}) = \\frac{\\exp(\\langle \\theta_c, \\mathbf{x}\\rangle + b_c)}
            {\\sum_{c'} \\exp(\\langle \\theta_{c'}, \\mathbf{x}\\rangle + b_{c'})}

    trained by minimizing the log-loss with an :math:`\\ell_2` penalty
    ``alpha`` by stochastic gradient descent (Zhang 2004, the paper's
    reference), with averaged iterates so that the fitted coefficients do not
    depend on where the last epoch stopped.

    Parameters
    ----------
    seed : int, default=0
        Seed of the shuffling between epochs (``random_state``).
    alpha : float, default=1e-3
        :math:`\\ell_2` regularization strength.
    max_iter : int, default=1000
        Maximum number of epochs.
    tol : float, default=1e-3
        Stopping tolerance on the loss.

    Returns
    -------
    sklearn.linear_model.SGDClassifier
        Unfitted.

    Notes
    -----
    The paper writes the exponent as :math:`-\\langle\\theta_c, \\mathbf{x}\\rangle - b_c`;
    the sign is a convention (it flips :math:`\\theta, b`). For two classes
    scikit-learn stores one coefficient vector :math:`\\theta = \\theta_1 - \\theta_0`
    (``coef_[0]``), the only identifiable part of the softmax parameters.

    Examples
    --------
    >>> clf = logistic_regression(seed=0).fit([[0, 3], [0, 4], [3, 0], [4, 1]], [0, 0, 1, 1])
    >>> clf.predict([[0, 5], [5, 0]])
    array([0, 1])
    """
    seed = check_seed(seed, sklearn=True)
    alpha = check_positive(alpha, "alpha")
    max_iter = check_integer(max_iter, "max_iter", minimum=1)
    tol = None if tol is None else check_real(tol, "tol", minimum=0.0)
    return SGDClassifier(
        loss="log_loss",
        penalty="l2",
        alpha=alpha,
        max_iter=max_iter,
        tol=tol,
        average=True,
        random_state=seed,
    )


def multinomial(*, alpha=1.0):
    """Factory: the paper's multinomial model, a :class:`~sklearn.naive_bayes.MultinomialNB`.

    .. math::

        p(\\mathbf{x} \\mid c) = \\binom{|\\mathbf{x}|}{x_1, \\ldots, x_K}
            \\prod_{i=1}^K \\theta_{c,i}^{x_i},
        \\qquad
        \\theta_{c,i} = \\frac{\\alpha + \\sum_{n : y_n = c} X_{n,i}}
            {K\\alpha + \\sum_{n : y_n = c} |X_n|},

    with :math:`|\\mathbf{x}| = \\sum_i x_i` and :math:`X_n` the training rows.
    With :math:`\\alpha = 0` this is the paper's maximum likelihood estimate
    :math:`\\theta_c = \\sum_n X_n / \\sum_n |X_n|`; the default Laplace smoothing
    :math:`\\alpha = 1` keeps a bin never seen in a class at a positive
    probability. The fitted :math:`\\log\\theta_{c,i}` is ``feature_log_prob_``.
    scikit-learn's joint log-likelihood leaves out the multinomial coefficient,
    which does not depend on the class; :func:`class_log_likelihood` adds it back.

    Parameters
    ----------
    alpha : float, default=1.0
        Additive smoothing :math:`\\alpha \\ge 0`.

    Returns
    -------
    sklearn.naive_bayes.MultinomialNB
        Unfitted.

    Examples
    --------
    >>> clf = multinomial(alpha=0.0).fit([[1, 3], [0, 4], [3, 1]], [0, 0, 1])
    >>> np.exp(clf.feature_log_prob_)
    array([[0.125, 0.875],
           [0.75 , 0.25 ]])
    """
    alpha = check_real(alpha, "alpha", minimum=0.0)
    return MultinomialNB(alpha=alpha, force_alpha=True)


def make_models(*, seed=0, poisson_alpha=0.1, multinomial_alpha=1.0, logistic_alpha=1e-3):
    """The paper's three models, unfitted, keyed by :data:`MODEL_NAMES`.

    Parameters
    ----------
    seed : int, default=0
        Seed of the logistic regression's stochastic gradient descent.
    poisson_alpha : float, default=0.1
        Pseudo-count of :class:`PoissonNB`.
    multinomial_alpha : float, default=1.0
        Smoothing of the multinomial model.
    logistic_alpha : float, default=1e-3
        :math:`\\ell_2` penalty of the logistic regression.

    Returns
    -------
    dict
        ``{"logistic": SGDClassifier, "poisson": PoissonNB, "multinomial": MultinomialNB}``.

    Examples
    --------
    >>> sorted(make_models())
    ['logistic', 'multinomial', 'poisson']
    """
    poisson_alpha = check_positive(poisson_alpha, "poisson_alpha")
    multinomial_alpha = check_real(multinomial_alpha, "multinomial_alpha", minimum=0.0)
    logistic_alpha = check_positive(logistic_alpha, "logistic_alpha")
    return {
        "logistic": logistic_regression(seed=seed, alpha=logistic_alpha),
        "poisson": PoissonNB(alpha=poisson_alpha),
        "multinomial": multinomial(alpha=multinomial_alpha),
    }


def class_log_likelihood(model, X, *, class_prior=None):
    """Per-class log-likelihoods :math:`\\log p(\\mathbf{x} \\mid c)` from any fitted model.

    For the generative models the likelihood is exact:

    .. math::

        \\text{Poisson:}\\quad \\log p(\\mathbf{x} \\mid c) =
            \\sum_i x_i \\log\\lambda_{c,i} - \\lambda_{c,i} - \\log x_i!
        \\qquad
        \\text{multinomial:}\\quad \\log p(\\mathbf{x} \\mid c) =
            \\log \\frac{|\\mathbf{x}|!}{\\prod_i x_i!} + \\sum_i x_i \\log\\theta_{c,i}

    For a discriminative model (logistic regression) Bayes' rule gives it up to
    a term that depends on :math:`\\mathbf{x}` only,

    .. math::

        \\log p(\\mathbf{x} \\mid c) = \\log p(c \\mid \\mathbf{x}) - \\log \\pi_c
            + \\log p(\\mathbf{x}),

    and we return :math:`\\log p(c \\mid \\mathbf{x}) - \\log \\pi_c`. The dropped
    :math:`\\log p(\\mathbf{x})` is the same for every class, so it cancels in
    every likelihood ratio the tracker forms between behavior hypotheses for
    the same feature vector, and in posteriors :math:`p(c \\mid \\mathbf{x})`.
    For scikit-learn's linear models the log posterior is computed from the
    decision function in log space, so it stays finite where
    ``predict_log_proba`` (the log of a probability that underflowed to 0)
    would give ``-inf``.

    Parameters
    ----------
    model : fitted estimator
        A fitted :class:`PoissonNB`, :class:`~sklearn.naive_bayes.MultinomialNB`
        or other probabilistic classifier (one with ``predict_log_proba``, such as
        :class:`~sklearn.linear_model.SGDClassifier` with ``loss="log_loss"`` or
        :class:`~sklearn.linear_model.LogisticRegression`), which is treated as
        discriminative, or a :class:`~sklearn.pipeline.Pipeline` ending in one
        (its earlier steps transform ``X`` first, e.g. diagrams to bins).
    X : (n_samples, n_features) array-like
        Feature vectors (bin counts for the count models: non-negative
        integers), or the input of the pipeline.
    class_prior : (n_classes,) array-like, default=None
        :math:`\\pi_c` for a discriminative model: the class frequencies of its
        training set. ``None`` means uniform, right for the paper's balanced
        data (500 normal, 500 aggressive paths). Ignored by the generative
        models, whose likelihood does not involve the prior.

    Returns
    -------
    (n_samples, n_classes) ndarray of float64
        Column ``k`` belongs to ``model.classes_[k]``.

    Raises
    ------
    ValueError
        If the count models get negative or non-integer counts, or
        ``class_prior`` has the wrong length or is not a probability vector.
    TypeError
        If ``model`` is none of the supported kinds.

    Examples
    --------
    >>> X = np.array([[0, 2], [0, 4], [4, 0], [2, 0]])
    >>> y = np.array([0, 0, 1, 1])
    >>> models = {name: m.fit(X, y) for name, m in make_models().items()}
    >>> ll = class_log_likelihood(models["poisson"], [[0, 3]])
    >>> bool(ll[0, 0] > ll[0, 1])
    True
    >>> np.round(class_log_likelihood(models["multinomial"], [[1, 1]]), 3)
    array([[-1.52, -1.52]])
    """
    if not (hasattr(model, "fit") and hasattr(model, "get_params")):
        raise ParameterError(f"model must be a fitted scikit-learn classifier or pipeline, got "
                             f"{type(model).__name__} {model!r}"[:200])  # fmt: skip
    if isinstance(model, Pipeline):
        if len(model.steps) > 1:
            X = model[:-1].transform(X)
        model = model[-1]
    check_is_fitted(model)
    if isinstance(model, PoissonNB):
        return model.log_likelihood(X)
    if isinstance(model, MultinomialNB):
        X = check_counts(X)
        if X.shape[1] != model.feature_log_prob_.shape[1]:
            raise ValueError(
                f"X must have {model.feature_log_prob_.shape[1]} features (bins) like the "
                f"training data; got {X.shape[1]}"
            )
        coefficient = gammaln(X.sum(axis=1) + 1.0) - gammaln(X + 1.0).sum(axis=1)
        return X @ model.feature_log_prob_.T + coefficient[:, None]
    if hasattr(model, "predict_log_proba"):
        log_posterior = _log_posterior(model, X)
        n_classes = log_posterior.shape[1]
        if class_prior is None:
            log_prior = np.full(n_classes, -np.log(n_classes))
        else:
            prior = np.asarray(class_prior, dtype=np.float64)
            if prior.shape != (n_classes,) or np.any(prior <= 0) or not np.isclose(
                prior.sum(), 1.0
            ):
                raise ValueError(
                    f"class_prior must be {n_classes} positive numbers summing to 1; "
                    f"got {prior.tolist()}"
                )
            log_prior = np.log(prior)
        return log_posterior - log_prior
    raise TypeError(
        "model must be a fitted PoissonNB, MultinomialNB, a classifier with predict_log_proba "
        f"(e.g. SGDClassifier(loss='log_loss')) or a Pipeline ending in one; "
        f"got {type(model).__name__}, which has no predict_log_proba"
    )


def _log_posterior(model, X):
    """``log p(c | x)`` without the underflow of ``log(predict_proba)``.

    scikit-learn's linear models compute ``predict_log_proba`` as the log of
    ``predict_proba``, which is ``-inf`` once a probability underflows; from
    the decision function :math:`d` we take logs first:
    :math:`\\log\\sigma(d) = -\\log(1 + e^{-d})`.
    """
    if isinstance(model, SGDClassifier) and model.loss == "log_loss":
        d = model.decision_function(X)
        if d.ndim == 1:
            return np.column_stack([-np.logaddexp(0.0, d), -np.logaddexp(0.0, -d)])
        # One-versus-rest: probabilities are the normalized per-class sigmoids.
        log_sigmoid = -np.logaddexp(0.0, -d)
        return log_sigmoid - logsumexp(log_sigmoid, axis=1, keepdims=True)
    if isinstance(model, LogisticRegression):
        d = model.decision_function(X)
        if d.ndim == 1:
            return np.column_stack([-np.logaddexp(0.0, d), -np.logaddexp(0.0, -d)])
        return d - logsumexp(d, axis=1, keepdims=True)
    return model.predict_log_proba(X)

