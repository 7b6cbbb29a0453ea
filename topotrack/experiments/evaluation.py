"""Fit models on every training subset, score them on the held-out test set, summarize.

The experiments of the paper and our baselines are all one loop: for each
training subset of a :class:`~topotrack.experiments.splits.HeldOutSplits`,
build feature matrices (fitting any feature parameters, such as the bin
partition, on the training subset only), fit each model, and score it on the
fixed test set. :func:`evaluate` runs that loop, serially or in parallel with
the same result, and returns one plain record (a dict) per (feature set,
model, training size, repeat); :func:`summarize` reduces the repeats to a
mean and confidence intervals.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np
from joblib import Parallel, delayed
from scipy import stats
from scipy.special import logsumexp
from sklearn.base import clone
from tqdm.auto import tqdm

from topotrack._validation import (
    ParameterError,
    check_bool,
    check_instance,
    check_n_jobs,
    check_probability,
    check_record,
    check_records,
    check_seed,
)
from topotrack.experiments.splits import HeldOutSplits
from topotrack.experiments.statistics import wilson_interval
from topotrack.models import class_log_likelihood

__all__ = ["evaluate", "log_posterior", "seeded_clone", "summarize"]


def log_posterior(model, X):
    """:math:`\\log p(c \\mid \\mathbf{x})` of a fitted model, computed in log space.

    .. math::

        \\log p(c \\mid \\mathbf{x}) = \\ell_c + \\log\\pi_c
            - \\log \\sum_{c'} e^{\\ell_{c'} + \\log\\pi_{c'}},

    with :math:`\\ell_c` from :func:`topotrack.models.class_log_likelihood` and
    :math:`\\pi_c` the model's class prior (``class_log_prior_`` of the naive
    Bayes models; for discriminative models the uniform prior that
    :func:`~topotrack.models.class_log_likelihood` assumed, so the posterior is
    the model's own). It is finite wherever ``log(predict_proba)`` would
    underflow to ``-inf``, so the log-loss of an over-confident model is
    measured, not clipped.

    Parameters
    ----------
    model : fitted estimator or Pipeline
        Any model :func:`~topotrack.models.class_log_likelihood` accepts.
    X : array-like
        Its input.

    Returns
    -------
    (n_samples, n_classes) ndarray of float64
    """
    ll = class_log_likelihood(model, X)
    final = model[-1] if hasattr(model, "steps") else model
    log_prior = getattr(final, "class_log_prior_", None)
    joint = ll if log_prior is None else ll + log_prior
    return joint - logsumexp(joint, axis=1, keepdims=True)


def seeded_clone(estimator, seed):
    """Clone ``estimator`` and set every ``random_state`` in it (nested too) to ``seed``."""
    seed = check_seed(seed, sklearn=True)
    est = clone(estimator)
    keys = [k for k in est.get_params(deep=True) if k.split("__")[-1] == "random_state"]
    if keys:
        est.set_params(**dict.fromkeys(keys, seed))
    return est


def _run_task(featurize, models, y, train, test, seed, keep_proba):
    features = featurize(train, test)
    y_train, y_test = y[train], y[test]
    records = []
    for feature_name, (X_train, X_test) in features.items():
        for model_name, estimator in models.items():
            model = seeded_clone(estimator, seed).fit(X_train, y_train)
            log_post = log_posterior(model, X_test)
            final = model[-1] if hasattr(model, "steps") else model
            truth = np.searchsorted(final.classes_, y_test)
            predicted = final.classes_[np.argmax(log_post, axis=1)]
            record = {
                "features": feature_name,
                "model": model_name,
                "error": float(np.mean(predicted != y_test)),
                "log_loss": float(-np.mean(log_post[np.arange(truth.size), truth])),
            }
            if final.classes_.size == 2:
                p1 = np.exp(log_post[:, 1])
                record["brier"] = float(np.mean((p1 - (truth == 1)) ** 2))
                if keep_proba:
                    record["proba"] = p1
            records.append(record)
    return records


def check_models(models, name="models"):
    """``models`` if it is a non-empty dict of name -> unfitted estimator (``fit`` and
    ``get_params``, as :func:`sklearn.base.clone` needs)."""
    check_record(models, name)
    if not models:
        raise ParameterError(f"{name} must name at least one model, got an empty dict")
    for key, model in models.items():
        if not (hasattr(model, "fit") and hasattr(model, "get_params")):
            raise ParameterError(f"{name}[{key!r}] must be a scikit-learn estimator, got "
                                 f"{type(model).__name__} {model!r}"[:200])  # fmt: skip
    return models


def evaluate(featurize, models, y, splits, *, seed=0, n_jobs=1, keep_proba=False, progress=False):
    """Test error, log-loss and Brier score of each model on each training subset.

    For each training subset :math:`T` of ``splits`` and the fixed test set
    :math:`S`, ``featurize(T, S)`` builds the feature matrices; every model is
    cloned, fitted on :math:`T` and scored on :math:`S`:

    .. math::

        \\text{error} = \\frac{1}{|S|}\\sum_{n \\in S} [\\hat y_n \\ne y_n],
        \\qquad
        \\text{log-loss} = -\\frac{1}{|S|}\\sum_{n \\in S} \\log p(y_n \\mid \\mathbf{x}_n),
        \\qquad
        \\text{Brier} = \\frac{1}{|S|}\\sum_{n \\in S} (p(1 \\mid \\mathbf{x}_n) - [y_n = 1])^2 .

    Parameters
    ----------
    featurize : callable
        ``featurize(train_indices, test_indices)`` returns a dict
        ``{feature_set_name: (X_train, X_test)}``. Anything it learns (bin
        edges, scalings) must come from the training indices only.
    models : dict of str to estimator
        Unfitted classifiers (or pipelines ending in one) with
        ``predict_log_proba``; they are cloned for every fit.
    y : (n_samples,) array-like
        Class labels of all samples.
    splits : HeldOutSplits
        From :func:`~topotrack.experiments.splits.held_out_splits`.
    seed : int, default=0
        Root of the per-fit seeds: fit ``k`` (in :meth:`HeldOutSplits.tasks`
        order) sets every ``random_state`` of its models from the ``k``-th
        child of ``numpy.random.SeedSequence(seed)``, so the result does not
        depend on ``n_jobs``.
    n_jobs : int, default=1
        Parallel workers (joblib); the result is identical for any value.
    keep_proba : bool, default=False
        Also keep, for binary problems, ``proba``: the predicted probability of
        ``classes_[1]`` on every test sample (for reliability curves).
    progress : bool, default=False
        Show a tqdm progress bar.

    Returns
    -------
    list of dict
        One record per (feature set, model, training size, repeat), with keys
        ``features``, ``model``, ``train_size``, ``repeat``, ``n_test``,
        ``error``, ``log_loss``, and for two classes ``brier`` (and ``proba``).
    """
    seed = check_seed(seed, generator=False)
    n_jobs = check_n_jobs(n_jobs)
    keep_proba, progress = check_bool(keep_proba, "keep_proba"), check_bool(progress, "progress")
    if not callable(featurize):
        raise ParameterError(f"featurize must be callable as featurize(train, test), got "
                             f"{type(featurize).__name__} {featurize!r}"[:200])  # fmt: skip
    check_models(models)
    splits = check_instance(splits, "splits", HeldOutSplits,
                            "a HeldOutSplits (from held_out_splits)")
    y = splits.check_labels(y)
    tasks = splits.tasks()
    children = np.random.SeedSequence(seed).spawn(len(tasks))
    task_seeds = [int(c.generate_state(1)[0] % (2**31 - 1)) for c in children]
    jobs = (
        delayed(_run_task)(
            featurize, models, y, splits.train[task], splits.test, s, keep_proba
        )
        for task, s in zip(tasks, task_seeds, strict=True)
    )
    results = Parallel(n_jobs=n_jobs)(
        tqdm(jobs, total=len(tasks), disable=not progress, desc="fits")
    )
    records = []
    for (size, repeat), task_records in zip(tasks, results, strict=True):
        for record in task_records:
            records.append(
                {
                    "features": record.pop("features"),
                    "model": record.pop("model"),
                    "train_size": size,
                    "repeat": repeat,
                    "n_test": int(splits.test.size),
                    **record,
                }
            )
    return records


def summarize(records, *, confidence=0.95):
    """Mean over repeats, with two confidence intervals, per (features, model, train_size).

    Two intervals answer two questions:

    * ``error_ci_low``, ``error_ci_high``: Student-*t* interval of the mean
      error over the :math:`R` repeats,
      :math:`\\bar e \\pm t_{R-1} s / \\sqrt{R}` -- how much the result moves
      with the training subset, on this test set;
    * ``error_wilson_low``, ``error_wilson_high``: Wilson interval of the mean
      error as a proportion over the :math:`|S|` test samples -- how much it
      would move with another test set of the same size (the fixed test set
      is shared by all repeats, so the *t* interval cannot see this).

    Parameters
    ----------
    records : list of dict
        From :func:`evaluate`.
    confidence : float, default=0.95
        Confidence level of both intervals.

    Returns
    -------
    list of dict
        Keys ``features``, ``model``, ``train_size``, ``n_repeats``, ``n_test``,
        ``error_mean``, ``error_std``, ``error_ci_low``, ``error_ci_high``,
        ``error_wilson_low``, ``error_wilson_high``, ``log_loss_mean``,
        ``log_loss_ci_low``, ``log_loss_ci_high`` and, if present,
        ``brier_mean``; in the order first seen.
    """
    confidence = check_probability(confidence, "confidence", open_low=True, open_high=True)
    records = check_records(records, keys=("features", "model", "train_size", "n_test", "error",
                                           "log_loss"))
    with_brier = [r for r in records if "brier" in r]
    if with_brier and len(with_brier) < len(records):
        check_records(records, keys=("brier",))  # all or none: names the first without it
    groups = defaultdict(list)
    for r in records:
        groups[(r["features"], r["model"], r["train_size"])].append(r)
    out = []
    for (features, model, size), rows in groups.items():
        n_test = rows[0]["n_test"]
        row = {
            "features": features,
            "model": model,
            "train_size": size,
            "n_repeats": len(rows),
            "n_test": n_test,
        }
        for key in ("error", "log_loss"):
            values = np.array([r[key] for r in rows])
            mean = float(values.mean())
            std = float(values.std(ddof=1)) if values.size > 1 else 0.0
            if values.size > 1:
                t = stats.t.ppf(0.5 + confidence / 2, df=values.size - 1)
                half = t * std / np.sqrt(values.size)
            else:
                half = np.nan
            row[f"{key}_mean"] = mean
            if key == "error":
                row["error_std"] = std
            row[f"{key}_ci_low"] = float(mean - half)
            row[f"{key}_ci_high"] = float(mean + half)
            if key == "error":
                low, high = wilson_interval(mean, n_test, confidence=confidence)
                row["error_wilson_low"], row["error_wilson_high"] = float(low), float(high)
        if "brier" in rows[0]:
            row["brier_mean"] = float(np.mean([r["brier"] for r in rows]))
        out.append(row)
    return out
