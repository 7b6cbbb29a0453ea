"""Calibration of the classifiers: reliability curves of their test-set probabilities.

The tracker treats a model's output as a likelihood, so its probabilities
should mean what they say: among test samples given
:math:`p(\\text{aggressive} \\mid \\mathbf{x}) \\approx q`, a fraction
:math:`\\approx q` should be aggressive. The reliability curve plots the
observed fraction against the mean predicted probability per probability bin;
the log-loss and Brier score of :func:`~topotrack.experiments.evaluation.evaluate`
summarize the same property in one number.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from topotrack._validation import check_integer, check_labels, check_records

__all__ = ["reliability_curves"]


def reliability_curves(records, y_test, *, train_size=None, n_bins=10):
    """Observed frequency of class 1 against mean predicted probability, per probability bin.

    .. math::

        \\bar q_k = \\frac{1}{|B_k|}\\sum_{n \\in B_k} q_n, \\qquad
        \\bar o_k = \\frac{1}{|B_k|}\\sum_{n \\in B_k} [y_n = 1], \\qquad
        B_k = \\{n : q_n \\in [k/K, (k+1)/K)\\}

    with :math:`q_n` the predicted probability of ``classes_[1]`` on test sample
    :math:`n`, pooled over the repeats at one training size, and :math:`K`
    ``n_bins`` (the last bin is closed at 1). Empty bins are left out.

    Parameters
    ----------
    records : list of dict
        From :func:`~topotrack.experiments.evaluation.evaluate` with ``keep_proba=True``.
    y_test : (n_test,) array-like of {0, 1}
        Whether each test sample is of ``classes_[1]`` (``y[splits.test] == classes_[1]``;
        for labels 0/1, simply ``y[splits.test]``).
    train_size : int, default=None
        Use the fits at this training size; ``None`` means the largest.
    n_bins : int, default=10
        Number :math:`K` of equal-width probability bins.

    Returns
    -------
    list of dict
        Keys ``features``, ``model``, ``train_size``, ``bin``, ``mean_predicted``,
        ``fraction_positive``, ``count``.

    Examples
    --------
    >>> recs = [{"features": "f", "model": "m", "train_size": 4, "proba": np.array([0.1, 0.9])}]
    >>> [(r["mean_predicted"], r["fraction_positive"]) for r in reliability_curves(recs, [0, 1])]
    [(0.1, 0.0), (0.9, 1.0)]
    """
    y_test = check_labels(y_test, "y_test")
    if y_test.ndim != 1 or not np.isin(y_test, (0, 1)).all():
        raise ValueError("y_test must hold 0/1 indicators of classes_[1]")
    check_integer(n_bins, "n_bins", minimum=1)
    records = check_records(records)
    with_proba = [r for r in records if "proba" in r]
    if not with_proba:
        raise ValueError("records must come from evaluate(..., keep_proba=True); none has 'proba'")
    check_records(with_proba, keys=("features", "model", "train_size"))
    size = max(r["train_size"] for r in with_proba) if train_size is None else train_size
    pooled = defaultdict(list)
    for r in with_proba:
        if r["train_size"] == size:
            if r["proba"].shape != y_test.shape:
                raise ValueError(
                    f"y_test must have one entry per test sample ({r['proba'].size}); "
                    f"got {y_test.size}"
                )
            pooled[(r["features"], r["model"])].append(r["proba"])
    if not pooled:
        sizes = sorted({r["train_size"] for r in with_proba})
        raise ValueError(f"train_size must be one of {sizes}; got {train_size!r}")
    out = []
    for (features, model), probas in pooled.items():
        q = np.concatenate(probas)
        o = np.tile(y_test, len(probas))
        k = np.minimum((q * n_bins).astype(int), n_bins - 1)
        for b in range(n_bins):
            inside = k == b
            if inside.any():
                out.append(
                    {
                        "features": features,
                        "model": model,
                        "train_size": size,
                        "bin": b,
                        "mean_predicted": float(q[inside].mean()),
                        "fraction_positive": float(o[inside].mean()),
                        "count": int(inside.sum()),
                    }
                )
    return out
