"""Learning curves of the paper's three models on binned diagrams of the behavior functions.

The paper's experiment (section "Experimental results", figures spd_err,
acc_err, trn_err and cmb_err): test error against training-set size, for
binned augmented diagrams of the speed, the acceleration and the turning
function, and of all three combined (their bins concatenated), for logistic
regression, the Poisson model and the multinomial model.
"""

from __future__ import annotations

import numpy as np
from sklearn.base import clone

from topotrack._validation import check_record, check_records
from topotrack.behavior import behavior_functions
from topotrack.experiments.evaluation import evaluate, summarize
from topotrack.features import BinnedDiagram
from topotrack.models import make_models
from topotrack.persistence import sublevel_diagrams

__all__ = [
    "BEHAVIOR_KINDS",
    "BinnedFeatures",
    "behavior_diagrams",
    "best_errors",
    "learning_curves",
]

BEHAVIOR_KINDS = ("speed", "acceleration", "turning")
"""The behavior functions of the paper, in its order."""


def behavior_diagrams(positions, times, *, kinds=BEHAVIOR_KINDS, augmented=True, essential="max"):
    """Behavior functions of every path and their sublevel-set persistence diagrams.

    Parameters
    ----------
    positions : (n_paths, n_samples, d) array-like
        The tracks (d = 2 or 3).
    times : (n_samples,) or (n_paths, n_samples) array-like
        Their sample times.
    kinds : sequence of str, default=BEHAVIOR_KINDS
        Behavior functions (names of :data:`topotrack.behavior.BEHAVIOR_FUNCTIONS`).
    augmented : bool, default=True
        Augmented diagrams (the paper's Algorithm 1), as in its experiments.
    essential : {"max", "inf", "drop"}, default="max"
        The essential class, see :func:`topotrack.persistence.sublevel_diagram`.

    Returns
    -------
    signals : dict of str to (n_paths, length) ndarray
        The behavior functions.
    diagrams : dict of str to list of (k, 2) ndarray
        One diagram per path and kind.
    """
    signals = behavior_functions(positions, times, kinds=kinds)
    diagrams = {
        kind: sublevel_diagrams(values, augmented=augmented, essential=essential)
        for kind, values in signals.items()
    }
    return signals, diagrams


class BinnedFeatures:
    """Featurizer for :func:`~topotrack.experiments.evaluation.evaluate`: binned diagrams.

    Called with training and test indices, it fits one clone of ``binner`` per
    behavior function on that function's *training* diagrams only (so the
    learned partition :math:`\\alpha_0, \\alpha_1, \\beta` never sees a test
    diagram), bins training and test diagrams, and returns one feature set per
    function plus, if ``combined`` is a name, the concatenation of all of them.

    Parameters
    ----------
    diagrams : dict of str to list of (k, 2) array
        Per behavior function, one diagram per sample.
    binner : transformer, default=None
        Unfitted diagram binner; ``None`` means
        :class:`topotrack.features.BinnedDiagram` with its defaults.
    combined : str or None, default="combined"
        Name of the concatenated feature set; ``None`` to leave it out (it is
        left out anyway for a single function).
    """

    def __init__(self, diagrams, *, binner=None, combined="combined"):
        check_record(diagrams, "diagrams")
        if not diagrams:
            raise ValueError("diagrams must map at least one behavior function to its diagrams")
        lengths = {name: len(d) for name, d in diagrams.items()}
        if len(set(lengths.values())) != 1:
            raise ValueError(
                f"diagrams must hold the same number of diagrams per function; got {lengths}"
            )
        self.diagrams = diagrams
        self.binner = BinnedDiagram() if binner is None else binner
        self.combined = combined

    def __call__(self, train, test):
        features = {}
        for name, diagrams in self.diagrams.items():
            binner = clone(self.binner)
            X_train = binner.fit_transform([diagrams[i] for i in train])
            X_test = binner.transform([diagrams[i] for i in test])
            features[name] = (np.asarray(X_train), np.asarray(X_test))
        if self.combined is not None and len(features) > 1:
            features[self.combined] = (
                np.hstack([f[0] for f in features.values()]),
                np.hstack([f[1] for f in features.values()]),
            )
        return features


def learning_curves(
    diagrams,
    y,
    splits,
    *,
    models=None,
    binner=None,
    combined="combined",
    seed=0,
    n_jobs=1,
    keep_proba=False,
    progress=False,
):
    """Test error against training size for binned diagrams, per function and combined.

    For every training subset :math:`T` of ``splits`` and behavior function
    :math:`f`, the bin partition is fitted on :math:`\\{D(f_n) : n \\in T\\}`,
    the diagrams of :math:`T` and of the fixed test set are binned, and each
    model is fitted on :math:`T` and scored on the test set; the "combined"
    features concatenate the bins of all functions.

    Parameters
    ----------
    diagrams : dict of str to list of (k, 2) array
        Per behavior function, one diagram per sample (see
        :func:`behavior_diagrams`).
    y : (n_samples,) array-like
        Class labels (0 normal, 1 aggressive in the paper's data).
    splits : HeldOutSplits
        Test set and training subsets
        (:func:`~topotrack.experiments.splits.held_out_splits`).
    models : dict of str to estimator, default=None
        ``None``: :func:`topotrack.models.make_models`, the paper's three.
    binner : transformer, default=None
        Unfitted binner, ``None`` for :class:`~topotrack.features.BinnedDiagram()`.
    combined : str or None, default="combined"
        Name of the concatenated feature set, ``None`` to skip it.
    seed, n_jobs, keep_proba, progress
        As in :func:`~topotrack.experiments.evaluation.evaluate`.

    Returns
    -------
    list of dict
        The records of :func:`~topotrack.experiments.evaluation.evaluate`;
        reduce them with :func:`~topotrack.experiments.evaluation.summarize`.
    """
    featurize = BinnedFeatures(diagrams, binner=binner, combined=combined)
    models = make_models(seed=seed) if models is None else models
    return evaluate(
        featurize, models, y, splits, seed=seed, n_jobs=n_jobs, keep_proba=keep_proba,
        progress=progress,
    )


def best_errors(records_or_summary, *, train_size=None):
    """The lowest mean test error per feature set, with its model and intervals.

    Parameters
    ----------
    records_or_summary : list of dict
        Records of :func:`learning_curves` (summarized here) or the output of
        :func:`~topotrack.experiments.evaluation.summarize`.
    train_size : int, default=None
        Compare models at this training size; ``None`` means the largest.

    Returns
    -------
    list of dict
        One summary row per feature set (the best model's), in the order first seen.
    """
    rows = check_records(records_or_summary, "records_or_summary", min_size=1)
    if "error_mean" not in rows[0]:
        rows = summarize(rows)
    check_records(rows, "records_or_summary", keys=("features", "train_size", "error_mean"))
    size = max(r["train_size"] for r in rows) if train_size is None else train_size
    at_size = [r for r in rows if r["train_size"] == size]
    if not at_size:
        sizes = sorted({r["train_size"] for r in rows})
        raise ValueError(f"train_size must be one of {sizes}; got {train_size!r}")
    best = {}
    for r in at_size:
        if r["features"] not in best or r["error_mean"] < best[r["features"]]["error_mean"]:
            best[r["features"]] = r
    return list(best.values())
