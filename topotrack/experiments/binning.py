"""How to bin: a cross-validated choice of the partition of a binned diagram.

The paper fixes the family of partitions (rectangular cells, overflow bins,
:math:`r_v \\times r_h` of them) but not its parameters.  This study chooses
them by :math:`k`-fold cross-validation **on training paths only**: for each
behavior function and model, scikit-learn's
:class:`~sklearn.model_selection.GridSearchCV` scores the pipeline
``BinnedDiagram -> model`` over a grid of partitions.  The diagrams are
computed once, before the search (:class:`~topotrack.features.SublevelDiagrams`
learns nothing, so this equals searching over
``SublevelDiagrams -> BinnedDiagram -> model``), and the partition is
re-learned on the training folds of every split.

:func:`lifetime_contrast` is the diagnosis behind the grid: where in the
(birth, lifetime) plane the two classes put their points.

What we found on the SUMO data set (5-fold cross-validation on the 700
training paths of notebook 02's paper-scale split; the 300 test paths unseen):

* **Where the classes differ.**  For all three functions the aggressive
  drivers' positive lifetimes are longer at the short end: median 0.12
  against 0.53 m/s for speed, 0.14 against 0.56 for acceleration, 1.8 against
  3.2 for turning.  The 95 % quantile that set :math:`\\beta` is instead the
  lifetime of stops (about 14-16 m/s for speed), so with the former
  partition (``zero_row=False``, ``lifetime_quantile=0.95``, 10 x 10) row 0
  was 1.6 m/s tall and held all those short pairs together with about 300
  diagonal points per path.  Restricted to the rows of positive lifetimes
  below :math:`\\beta`, the binned speed diagram is classified with 0-2 %
  cross-validated error; the zero row alone (the histogram of the
  non-critical speed values) gives 9-32 %, and with 10 birth columns its
  hundreds of counts swamp the naive Bayes models (14 % with all rows
  against 1.6 % without the zero row).  Acceleration is separable almost
  anywhere in the plane; turning carries little information anywhere
  (about 20 % at best).
* **What cross-validation prefers.**  Lowering :math:`\\beta` to the 75 %
  quantile matters most (speed, logistic: 9.0 % to 1.4 %; count models:
  29 % to 19 %); then fewer birth columns (7-8 instead of 10: count models
  on speed 14-19 % to 2-3 %); then more lifetime rows.  The zero row is
  worth 0-5 points where the diagonal row would mix with the short pairs
  (count models, 10 x 10, q = 0.75: 19 % to 14 %) and ties elsewhere.
  Averaged over the 9 (function, model) pairs, the former default scores
  15.2 %; the new default (``zero_row=True``, ``lifetime_quantile=0.75``,
  ``r_v=15``, ``r_h=8``) 8.1 %, within 0.1 point of the best of the 80
  partitions of :data:`SEARCHED_GRIDS` (8.0 %, the same with 30 rows).
"""

from __future__ import annotations

import numpy as np
from sklearn.model_selection import GridSearchCV, StratifiedKFold
from sklearn.pipeline import Pipeline

from topotrack._validation import (
    ParameterError,
    check_integer,
    check_labels,
    check_n_jobs,
    check_records,
    check_seed,
)
from topotrack.experiments.evaluation import seeded_clone
from topotrack.features import BinnedDiagram, check_diagrams
from topotrack.models import make_models

__all__ = [
    "DEFAULT_GRID",
    "SEARCHED_GRIDS",
    "best_partitions",
    "binning_study",
    "lifetime_contrast",
]

DEFAULT_GRID = {
    "zero_row": [False, True],
    "lifetime_quantile": [0.25, 0.5, 0.75, 0.95],
    "r_v": [5, 10, 20],
    "r_h": [5, 10],
}
"""The partitions :func:`binning_study` searches by default (``BinnedDiagram`` parameters)."""

SEARCHED_GRIDS = [
    DEFAULT_GRID,
    {"zero_row": [False, True], "lifetime_quantile": [0.9], "r_v": [10, 20], "r_h": [3, 5, 7]},
    {"zero_row": [False, True], "lifetime_quantile": [0.75], "r_v": [10, 20], "r_h": [3, 7]},
    {"zero_row": [False, True], "lifetime_quantile": [0.75], "r_v": [15, 30], "r_h": [6, 7, 8]},
]
"""The 80 distinct partitions searched to choose the defaults of ``BinnedDiagram``: the
default grid, then refinements around its best cells (pass as ``grid``)."""


def lifetime_contrast(diagrams, y, *, quantiles=(0.1, 0.25, 0.5, 0.75, 0.9, 0.95)):
    """Per class: points per diagram, off-diagonal points, and quantiles of their lifetimes.

    For class :math:`c`, the positive finite lifetimes
    :math:`\\{\\ell = d - b > 0 : (b, d) \\in D_n, y_n = c\\}` of all its
    diagrams are pooled and their ``quantiles`` taken; the diagonal points
    (:math:`\\ell = 0`, added by the augmented diagram) are counted apart.

    Parameters
    ----------
    diagrams : list of (k, 2) array-like
        One diagram per sample (birth, death).
    y : (n_samples,) array-like
        Class labels.
    quantiles : sequence of float, default=(0.1, 0.25, 0.5, 0.75, 0.9, 0.95)
        Lifetime quantiles to report.

    Returns
    -------
    list of dict
        One record per class: ``label``, ``points_per_diagram``,
        ``diagonal_per_diagram``, ``positive_per_diagram`` and
        ``lifetime_q{q}`` for each quantile (``nan`` if the class has no
        positive lifetime).

    Examples
    --------
    >>> d0 = [[0.0, 0.0], [0.0, 1.0]]
    >>> d1 = [[0.0, 0.0], [0.0, 3.0], [1.0, 2.0]]
    >>> rows = lifetime_contrast([d0, d1], [0, 1], quantiles=[0.5])
    >>> [(r["label"], r["diagonal_per_diagram"], r["lifetime_q0.5"]) for r in rows]
    [(0, 1.0, 1.0), (1, 1.0, 2.0)]
    """
    diagrams = check_diagrams(diagrams, name="diagrams")
    y = np.asarray(y)
    if y.shape != (len(diagrams),):
        raise ValueError(
            f"y must hold one label per diagram ({len(diagrams)}); got shape {y.shape}"
        )
    check_labels(y)
    q = np.asarray(quantiles, dtype=float)
    if q.ndim != 1 or q.size == 0 or not np.all((q >= 0) & (q <= 1)):
        raise ValueError(f"quantiles must be a non-empty sequence in [0, 1]; got {quantiles!r}")
    out = []
    for label in np.unique(y):
        mine = [d for d, c in zip(diagrams, y, strict=True) if c == label]
        life = np.concatenate([d[:, 1] - d[:, 0] for d in mine])
        positive = life[np.isfinite(life) & (life > 0)]
        row = {
            "label": label.item(),
            "points_per_diagram": life.size / len(mine),
            "diagonal_per_diagram": float(np.sum(life == 0)) / len(mine),
            "positive_per_diagram": positive.size / len(mine),
        }
        values = np.quantile(positive, q) if positive.size else np.full(q.size, np.nan)
        for qi, v in zip(q, values, strict=True):
            row[f"lifetime_q{qi:g}"] = float(v)
        out.append(row)
    return out


def _check_grid(grid):
    if isinstance(grid, list | tuple) and grid:
        for sub in grid:
            _check_grid(sub)
        return
    if not isinstance(grid, dict) or not grid:
        raise ValueError(
            "grid must be a non-empty dict (or list of dicts) of BinnedDiagram parameters; "
            f"got {grid!r}"
        )
    known = set(BinnedDiagram().get_params())
    unknown = sorted(set(grid) - known)
    if unknown:
        raise ValueError(
            f"grid keys must be BinnedDiagram parameters ({sorted(known)}); got {unknown}"
        )
    for key, values in grid.items():
        if isinstance(values, str) or not hasattr(values, "__len__") or len(values) == 0:
            raise ValueError(f"grid[{key!r}] must be a non-empty list of values; got {values!r}")


def binning_study(
    diagrams,
    y,
    *,
    train,
    grid=None,
    models=None,
    n_splits=5,
    seed=0,
    n_jobs=1,
):
    """Cross-validated test error of every partition in ``grid``, per function and model.

    For behavior function :math:`f`, model :math:`m` and partition
    parameters :math:`\\theta`, the score is the :math:`k`-fold
    cross-validated error on the training paths :math:`T` only,

    .. math::

        e(f, m, \\theta) = \\frac{1}{k} \\sum_{i=1}^{k}
            \\frac{1}{|T_i|} \\sum_{n \\in T_i}
            [\\hat y_{\\theta, m}(D(f_n); T \\setminus T_i) \\ne y_n],

    where :math:`T_1, \\ldots, T_k` are stratified folds of :math:`T` and
    :math:`\\hat y_{\\theta, m}(\\cdot; S)` is the pipeline
    ``BinnedDiagram(**theta) -> m`` fitted on :math:`S` (the partition's
    :math:`\\alpha_0, \\alpha_1, \\beta` are learned on :math:`S` too).  The
    held-out test set of the experiments must not be in ``train``.

    Parameters
    ----------
    diagrams : dict of str to list of (k, 2) array
        Per behavior function, one diagram per sample (all samples; only
        ``train`` is used).
    y : (n_samples,) array-like
        Class labels.
    train : (n_train,) array-like of int
        Indices of the training samples (for instance
        :attr:`HeldOutSplits.pool <topotrack.experiments.splits.HeldOutSplits>`).
    grid : dict of str to list, or list of such dicts, default=None
        ``BinnedDiagram`` parameters and the values to try (a list of dicts
        searches the union of their products, as in
        :class:`~sklearn.model_selection.GridSearchCV`); ``None`` means
        :data:`DEFAULT_GRID`.  Parameters not in the grid keep their defaults.
    models : dict of str to estimator, default=None
        ``None``: :func:`topotrack.models.make_models` (the paper's three).
    n_splits : int, default=5
        Folds :math:`k`.
    seed : int, default=0
        Seed of the folds and of every model's ``random_state``.
    n_jobs : int, default=1
        Parallel workers of :class:`~sklearn.model_selection.GridSearchCV`
        (same result for any value).

    Returns
    -------
    list of dict
        One record per (function, model, partition): ``features``, ``model``,
        the grid parameters, ``cv_error_mean``, ``cv_error_std`` (over the
        folds), ``rank`` (1 = lowest error for that function and model) and
        ``n_train``.

    Examples
    --------
    >>> from topotrack.persistence import sublevel_diagrams
    >>> rng = np.random.default_rng(0)
    >>> y = np.repeat([0, 1], 20)
    >>> signals = np.cumsum(rng.normal(size=(40, 40)), axis=1) * (1 + 2 * y[:, None])
    >>> records = binning_study({"f": sublevel_diagrams(signals, augmented=False)}, y,
    ...                         train=np.arange(40),
    ...                         grid={"zero_row": [False, True]}, n_splits=2)
    >>> sorted({(r["model"], r["zero_row"]) for r in records})[:2]
    [('logistic', False), ('logistic', True)]
    """
    if not isinstance(diagrams, dict) or not diagrams:
        raise ValueError("diagrams must map at least one behavior function to its diagrams")
    y = check_labels(y)
    n = {len(d) for d in diagrams.values()}
    if y.ndim != 1 or n != {y.size}:
        raise ParameterError(f"y must hold one label per diagram, shape ({sorted(n)[0]},), got "
                             f"shape {y.shape}")  # fmt: skip
    train = np.asarray(train)
    if train.ndim != 1 or train.size == 0 or not np.issubdtype(train.dtype, np.integer):
        raise ValueError(f"train must be a non-empty 1-D array of indices; got {train!r}")
    if train.min() < 0 or train.max() >= y.size or np.unique(train).size != train.size:
        raise ValueError(
            f"train must hold distinct indices in [0, {y.size}); got min {train.min()}, "
            f"max {train.max()}, {train.size - np.unique(train).size} repeated"
        )
    check_integer(n_splits, "n_splits", minimum=2)
    grid = DEFAULT_GRID if grid is None else grid
    _check_grid(grid)
    seed = check_seed(seed, sklearn=True)
    n_jobs = check_n_jobs(n_jobs)
    models = make_models(seed=seed) if models is None else models
    folds = StratifiedKFold(n_splits=n_splits, shuffle=True, random_state=seed)
    grids = grid if isinstance(grid, list | tuple) else [grid]
    param_grid = [{f"bins__{k}": list(v) for k, v in g.items()} for g in grids]
    defaults = BinnedDiagram().get_params()
    searched = list(dict.fromkeys(k for g in grids for k in g))  # every record names them all
    y_train = y[train]
    records = []
    for feature_name, feature_diagrams in diagrams.items():
        if len(feature_diagrams) != y.size:
            raise ValueError(
                f"diagrams[{feature_name!r}] must hold one diagram per label ({y.size}); "
                f"got {len(feature_diagrams)}"
            )
        X_train = [feature_diagrams[i] for i in train]
        for model_name, model in models.items():
            pipeline = Pipeline([("bins", BinnedDiagram()), ("model", seeded_clone(model, seed))])
            search = GridSearchCV(
                pipeline, param_grid, cv=folds, n_jobs=n_jobs, error_score="raise"
            ).fit(X_train, y_train)
            cv = search.cv_results_
            errors = 1.0 - np.column_stack([cv[f"split{i}_test_score"] for i in range(n_splits)])
            means = errors.mean(axis=1)
            ranks = np.argsort(np.argsort(means, kind="stable"), kind="stable") + 1
            for k, params in enumerate(cv["params"]):
                records.append(
                    {
                        "features": feature_name,
                        "model": model_name,
                        **{key: params.get(f"bins__{key}", defaults[key]) for key in searched},
                        "cv_error_mean": float(means[k]),
                        "cv_error_std": float(errors[k].std(ddof=1)),
                        "rank": int(ranks[k]),
                        "n_train": int(train.size),
                    }
                )
    return records


def best_partitions(records, *, keys=None):
    """The partition with the lowest cross-validated error averaged over functions and models.

    A single default must serve every behavior function and model, so the
    partitions of :func:`binning_study` are compared by their mean error over
    all (function, model) pairs,
    :math:`\\bar e(\\theta) = \\frac{1}{|F||M|}\\sum_{f, m} e(f, m, \\theta)`.

    Parameters
    ----------
    records : list of dict
        From :func:`binning_study`.
    keys : sequence of str, default=None
        The partition parameters; ``None``: every key that is not a score.

    Returns
    -------
    list of dict
        One row per partition, lowest :math:`\\bar e` first: the parameters,
        ``mean_cv_error`` and ``worst_cv_error`` (the largest
        :math:`e(f, m, \\theta)`).

    Examples
    --------
    >>> recs = [{"features": "f", "model": m, "zero_row": z, "cv_error_mean": e}
    ...         for m, z, e in [("a", False, 0.3), ("a", True, 0.1), ("b", False, 0.2),
    ...                         ("b", True, 0.2)]]
    >>> [(r["zero_row"], round(r["mean_cv_error"], 2)) for r in best_partitions(recs)]
    [(True, 0.15), (False, 0.25)]
    """
    records = check_records(records, min_size=1, keys=("cv_error_mean",))
    scores = {"features", "model", "cv_error_mean", "cv_error_std", "rank", "n_train"}
    if keys is not None and (isinstance(keys, (str, bytes)) or not hasattr(keys, "__iter__")):
        raise ParameterError(f"keys must be a sequence of record keys, got "
                             f"{type(keys).__name__} {keys!r}")  # fmt: skip
    keys = [k for k in records[0] if k not in scores] if keys is None else list(keys)
    records = check_records(records, keys=("cv_error_mean", *keys))
    groups = {}
    for r in records:
        groups.setdefault(tuple(r[k] for k in keys), []).append(r["cv_error_mean"])
    rows = [
        {
            **dict(zip(keys, values, strict=True)),
            "mean_cv_error": float(np.mean(errs)),
            "worst_cv_error": float(np.max(errs)),
        }
        for values, errs in groups.items()
    ]
    return sorted(rows, key=lambda r: r["mean_cv_error"])
