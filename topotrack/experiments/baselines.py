"""Baselines on the same splits: summary statistics and persistence images.

So that a reader can judge what the topology adds, the learning-curve
experiment is repeated, on the same held-out test set and training subsets,
with two other feature maps and logistic regression:

* summary statistics of each behavior function -- its maximum, mean and
  standard deviation. The paper (section "A poor choice: transient critical
  values") argues that the maximum speed is a poor invariant of behavior; the
  ``speed_max`` feature set tests exactly that claim;
* a persistence image (Adams et al. 2017) of the same augmented diagrams, a
  standard vectorization of persistence diagrams, here gudhi's
  :class:`gudhi.representations.PersistenceImage` with its range learned on
  the training diagrams.
"""

from __future__ import annotations

import numbers

import numpy as np
from sklearn.base import BaseEstimator, TransformerMixin, clone
from sklearn.pipeline import Pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.utils.validation import check_is_fitted

from topotrack._validation import ParameterError, check_integer, check_record
from topotrack.experiments.evaluation import evaluate
from topotrack.features import check_diagrams
from topotrack.models import logistic_regression

__all__ = [
    "ImageFeatures",
    "PersistenceImages",
    "StatisticsFeatures",
    "baseline_curves",
    "scaled_logistic",
    "summary_statistics",
]


def summary_statistics(signals):
    """Maximum, mean and standard deviation of each behavior function of each path.

    Parameters
    ----------
    signals : dict of str to (n_paths, length) array-like or list of 1-D arrays
        Behavior functions, one row (or array) per path.

    Returns
    -------
    X : (n_paths, 3 * n_functions) ndarray
        Columns ``max, mean, std`` of each function, in the dict's order.
    names : list of str
        Column names such as ``"speed_max"``.

    Examples
    --------
    >>> X, names = summary_statistics({"speed": [[1.0, 3.0], [2.0, 2.0]]})
    >>> X
    array([[3., 2., 1.],
           [2., 2., 0.]])
    >>> names
    ['speed_max', 'speed_mean', 'speed_std']
    """
    check_record(signals, "signals")
    if not signals:
        raise ParameterError("signals must map at least one behavior function to its signals")
    columns, names = [], []
    for kind, values in signals.items():
        rows = [np.asarray(v, dtype=np.float64) for v in values]
        if not rows or any(r.ndim != 1 or r.size == 0 for r in rows):
            raise ValueError(f"signals[{kind!r}] must hold one non-empty 1-D signal per path")
        for stat, fn in (("max", np.max), ("mean", np.mean), ("std", np.std)):
            columns.append([fn(r) for r in rows])
            names.append(f"{kind}_{stat}")
    return np.array(columns).T, names


def scaled_logistic(*, seed=0):
    """Standardize the features, then :func:`topotrack.models.logistic_regression`.

    Summary statistics and image pixels have scales of their own; stochastic
    gradient descent needs them standardized (the binned counts of the
    paper's models are fed raw, as in the paper).
    """
    return Pipeline([("scale", StandardScaler()), ("clf", logistic_regression(seed=seed))])


class PersistenceImages(TransformerMixin, BaseEstimator):
    """Persistence images of diagrams, with range and bandwidth learned from the training set.

    A point :math:`(b, d)` maps to :math:`(b, \\ell = d - b)`; the image is

    .. math::

        \\rho(x, y) = \\sum_{(b, \\ell)} w(b, \\ell)\\,
            \\frac{1}{2\\pi\\sigma^2} e^{-((x-b)^2 + (y-\\ell)^2) / (2\\sigma^2)}

    sampled on a ``resolution`` x ``resolution`` grid over the training
    diagrams' birth and lifetime ranges, with
    :math:`\\sigma` = ``bandwidth`` times the larger range width, and divided
    by the largest pixel of the training images (one constant, so pixels keep
    their relative sizes and the classifier sees values of order one). The weight
    :math:`w` is the lifetime :math:`\\ell` (``"persistence"``, the usual
    choice of Adams et al., under which the zero-lifetime points of an
    augmented diagram vanish) or 1 (``"constant"``, which keeps them).
    Computed by :class:`gudhi.representations.PersistenceImage`.

    Parameters
    ----------
    resolution : int, default=10
        Pixels per side.
    bandwidth : float, default=0.05
        Gaussian width as a fraction of the larger of the two ranges.
    weight : {"persistence", "constant"}, default="persistence"
        Point weight :math:`w`.

    Attributes
    ----------
    im_range_ : (4,) ndarray
        ``[birth_min, birth_max, lifetime_min, lifetime_max]`` of the training diagrams.
    sigma_ : float
        The Gaussian width used.
    scale_ : float
        The largest pixel of the training images, which every image is divided by.
    """

    def __init__(self, *, resolution=10, bandwidth=0.05, weight="persistence"):
        self.resolution = resolution
        self.bandwidth = bandwidth
        self.weight = weight

    def _check_params(self):
        r = self.resolution
        check_integer(r, "resolution", minimum=2)
        if not isinstance(self.bandwidth, numbers.Real) or not self.bandwidth > 0:
            raise ValueError(f"bandwidth must be a positive number; got {self.bandwidth!r}")
        if self.weight not in ("persistence", "constant"):
            raise ValueError(
                f"weight must be 'persistence' or 'constant'; got {self.weight!r}"
            )

    def fit(self, X, y=None):
        """Learn the image range and Gaussian width from the training diagrams ``X``."""
        self._check_params()
        diagrams = _finite_diagrams(X)
        points = np.vstack(diagrams)
        if points.size == 0:
            raise ValueError("X must hold diagram points, all finite (use essential='max')")
        lifetimes = points[:, 1] - points[:, 0]
        self.im_range_ = np.array(
            [points[:, 0].min(), points[:, 0].max(), lifetimes.min(), lifetimes.max()]
        )
        span = max(self.im_range_[1] - self.im_range_[0], self.im_range_[3] - self.im_range_[2])
        if not span > 0:
            raise ValueError("X must hold diagram points spread over a positive range")
        self.sigma_ = float(self.bandwidth * span)
        self.scale_ = 1.0
        largest = self._images(diagrams).max()
        self.scale_ = float(largest) if largest > 0 else 1.0
        return self

    def transform(self, X):
        """Images, flattened: ``(n_diagrams, resolution ** 2)``, divided by ``scale_``."""
        check_is_fitted(self)
        return self._images(_finite_diagrams(X))

    def _images(self, diagrams):
        if self.weight == "persistence":
            weight = _lifetime
            # Zero-lifetime points have weight 0: leaving them out changes no pixel.
            diagrams = [d[d[:, 1] > d[:, 0]] for d in diagrams]
        else:
            weight = _one
        from gudhi.representations import PersistenceImage  # 1.5 s to import: only when used

        imager = PersistenceImage(
            bandwidth=self.sigma_,
            weight=weight,
            resolution=[self.resolution, self.resolution],
            im_range=list(self.im_range_),
        )
        return imager.fit_transform(diagrams) / self.scale_

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.two_d_array = False
        return tags


def _finite_diagrams(X):
    """``X`` checked (:func:`~topotrack.features.check_diagrams`), every point finite."""
    diagrams = check_diagrams(X, "X")
    for i, d in enumerate(diagrams):
        if not np.all(np.isfinite(d)):
            k = int(np.argmax(~np.all(np.isfinite(d), axis=1)))
            raise ParameterError(
                f"X[{i}] must hold finite points (an image has no place for an essential "
                f"point: use essential='max'), got {d[k].tolist()!r} at row {k}"
            )
    return diagrams


def _lifetime(point):
    return point[1]


def _one(point):
    return 1.0


class StatisticsFeatures:
    """Featurizer: summary statistics per function, the maximum speed alone, and all of them.

    Parameters
    ----------
    signals : dict of str to (n_paths, length) array
        Behavior functions.
    """

    def __init__(self, signals):
        self.stats, self.names = summary_statistics(signals)
        kinds = list(signals)
        self.columns = {
            f"{kind}_stats": [i for i, n in enumerate(self.names) if n.rsplit("_", 1)[0] == kind]
            for kind in kinds
        }
        if "speed_max" in self.names:
            self.columns["speed_max"] = [self.names.index("speed_max")]
        if len(kinds) > 1:
            self.columns["combined_stats"] = list(range(len(self.names)))

    def __call__(self, train, test):
        return {
            name: (self.stats[np.ix_(train, cols)], self.stats[np.ix_(test, cols)])
            for name, cols in self.columns.items()
        }


class ImageFeatures:
    """Featurizer: persistence images per function (fitted on the training diagrams) and combined.

    Parameters
    ----------
    diagrams : dict of str to list of (k, 2) array
        Per behavior function, one diagram per path.
    imager : transformer, default=None
        Unfitted image transformer, ``None`` for :class:`PersistenceImages()`.
    """

    def __init__(self, diagrams, *, imager=None):
        check_record(diagrams, "diagrams")
        if not diagrams:
            raise ParameterError("diagrams must map at least one behavior function to its "
                                 "diagrams")
        self.diagrams = diagrams
        self.imager = PersistenceImages() if imager is None else imager

    def __call__(self, train, test):
        features = {}
        for kind, diagrams in self.diagrams.items():
            imager = clone(self.imager)
            features[f"{kind}_image"] = (
                imager.fit_transform([diagrams[i] for i in train]),
                imager.transform([diagrams[i] for i in test]),
            )
        if len(features) > 1:
            features["combined_image"] = (
                np.hstack([v[0] for v in features.values()]),
                np.hstack([v[1] for v in features.values()]),
            )
        return features


def baseline_curves(
    signals, diagrams, y, splits, *, imager=None, seed=0, n_jobs=1, keep_proba=False,
    progress=False,
):
    """Learning curves of the baselines, with logistic regression, on the given splits.

    Feature sets: ``<kind>_stats`` (maximum, mean, standard deviation of one
    function), ``speed_max`` (the maximum speed alone), ``combined_stats``
    (all statistics); and ``<kind>_image``, ``combined_image`` (persistence
    images of the diagrams, range and scale learned on each training subset).
    All are classified by :func:`scaled_logistic` (per-feature
    standardization, then the paper's logistic regression): on the SUMO data
    set it gives the images a much lower error than raw pixels do, so the
    baseline is not handicapped by its classifier.

    Parameters
    ----------
    signals : dict of str to (n_paths, length) array or None
        Behavior functions per path, or ``None`` to skip the statistics.
    diagrams : dict of str to list of (k, 2) array or None
        Their diagrams, or ``None`` to skip the images.
    y : (n_paths,) array-like
        Class labels.
    splits : HeldOutSplits
        The same splits as the learning curves being compared with.
    imager : transformer, default=None
        ``None`` for :class:`PersistenceImages()`.
    seed, n_jobs, keep_proba, progress
        As in :func:`~topotrack.experiments.evaluation.evaluate`.

    Returns
    -------
    list of dict
        Records of :func:`~topotrack.experiments.evaluation.evaluate`, model ``"logistic"``.
    """
    runs = []  # (featurizer, model); two featurizers, one evaluate call each, same splits
    if signals is not None:
        runs.append((StatisticsFeatures(signals), scaled_logistic(seed=seed)))
    if diagrams is not None:
        runs.append((ImageFeatures(diagrams, imager=imager), scaled_logistic(seed=seed)))
    if not runs:
        raise ValueError("signals and diagrams must not both be None")
    records = []
    for featurize, model in runs:
        records += evaluate(
            featurize, {"logistic": model}, y, splits, seed=seed, n_jobs=n_jobs,
            keep_proba=keep_proba, progress=progress,
        )
    return records
