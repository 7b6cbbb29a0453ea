"""Window-length invariance: train on windows of one length, test on windows of another.

The paper's experiment (section "Experimental results", figures LRerr, Perr
and Merr): diagrams are computed from windows of :math:`w` consecutive values
of the speed function, the three models are trained on windows of length
:math:`w_\\text{train}` and tested on windows of length :math:`w_\\text{test}`,
for :math:`w_\\text{train}, w_\\text{test} \\in \\{5, 10, 15, 20, 25, 30\\}`, over
25 randomized runs. :func:`window_length_grid` runs that grid;
:func:`window_length_curve` measures the error at matched lengths up to the
whole path (how long a window the tracker's behavior term needs);
:func:`summarize_windows` and :func:`error_grid` reduce the runs to a mean and a
spread per cell.

Every run draws, from its own seed, a stratified train/test split of the
paths, a random order of the training paths, one random window position per
path and length, and the seeds of the models; the partition of the binned
diagram is learned from the training diagrams (of the training length) only.
"""

from __future__ import annotations

import dataclasses
from collections import defaultdict
from numbers import Integral, Real

import numpy as np
from joblib import Parallel, delayed
from sklearn.base import clone
from tqdm.auto import tqdm

from topotrack._validation import (
    check_array,
    check_bool,
    check_generator,
    check_integer,
    check_labels,
    check_n_jobs,
    check_records,
    check_seed,
)
from topotrack.experiments.evaluation import evaluate
from topotrack.experiments.splits import held_out_splits
from topotrack.features import BinnedDiagram
from topotrack.models import make_models
from topotrack.persistence import sublevel_diagrams

__all__ = [
    "LONG_LENGTHS",
    "PAPER_LENGTHS",
    "ErrorGrid",
    "error_grid",
    "random_windows",
    "summarize_windows",
    "window_diagrams",
    "window_length_curve",
    "window_length_grid",
]

PAPER_LENGTHS = (5, 10, 15, 20, 25, 30)
"""The paper's window lengths, for training and for testing."""

LONG_LENGTHS = (45, 60, 90, 120, 180)
"""Longer windows of :func:`window_length_curve` (the full path length is added to them)."""


def _check_signals(signals, y):
    signals = check_array(signals, "signals", allow_nan=True, allow_inf=True)
    if signals.ndim != 2 or signals.shape[1] == 0 or signals.shape[0] == 0:
        raise ValueError(
            f"signals must be a 2-D array (n_paths, n_values) with both >= 1; "
            f"got shape {signals.shape}"
        )
    if not np.all(np.isfinite(signals)):
        raise ValueError("signals must be finite; got NaN or inf values")
    if y is None:
        return signals, None
    y = check_labels(y)
    if y.shape != (signals.shape[0],):
        raise ValueError(
            f"y must hold one label per path, shape ({signals.shape[0]},); got shape {y.shape}"
        )
    return signals, y


def _check_length(length, n_values, name):
    if isinstance(length, bool) or not isinstance(length, Integral):
        raise ValueError(f"{name} must be an integer; got {length!r}")
    if not 1 <= length <= n_values:
        raise ValueError(
            f"{name} must lie in [1, {n_values}] (a window cannot be longer than the "
            f"{n_values} values of a path); got {length!r}"
        )
    return int(length)


def _check_lengths(lengths, n_values, name):
    values = list(np.atleast_1d(np.asarray(lengths, dtype=object))) if lengths is not None else []
    if not values:
        raise ValueError(f"{name} must hold at least one window length; got {lengths!r}")
    for v in values:
        if isinstance(v, bool) or not isinstance(v, Integral):
            raise ValueError(f"{name} must hold integers; got {lengths!r}")
    values = [int(v) for v in values]
    too_long = [v for v in values if not 1 <= v <= n_values]
    if too_long:
        raise ValueError(
            f"{name} must lie in [1, {n_values}] (a window cannot be longer than the "
            f"{n_values} values of a path); got {too_long} in {values}"
        )
    if values != sorted(set(values)):
        raise ValueError(f"{name} must be increasing and distinct; got {values}")
    return tuple(values)


def random_windows(signals, length, *, rng):
    """One window of ``length`` consecutive values per path, at a uniformly random position.

    For path :math:`n` with values :math:`f_n(0), \\dots, f_n(N - 1)` the start
    :math:`s_n` is drawn uniformly from :math:`\\{0, \\dots, N - w\\}`
    (:math:`w` = ``length``), independently per path, and the window is
    :math:`(f_n(s_n), \\dots, f_n(s_n + w - 1))`.

    Parameters
    ----------
    signals : (n_paths, N) array-like
        One behavior function per row (e.g. the speed).
    length : int
        Window length :math:`w`, ``1 <= length <= N``.
    rng : numpy.random.Generator
        Source of the start positions.

    Returns
    -------
    windows : (n_paths, length) ndarray of float64
    starts : (n_paths,) ndarray of int64
        :math:`s_n`.

    Examples
    --------
    >>> signals = np.arange(12.0).reshape(2, 6)
    >>> windows, starts = random_windows(signals, 6, rng=np.random.default_rng(0))
    >>> windows.tolist(), starts.tolist()
    ([[0.0, 1.0, 2.0, 3.0, 4.0, 5.0], [6.0, 7.0, 8.0, 9.0, 10.0, 11.0]], [0, 0])
    >>> windows, starts = random_windows(signals, 2, rng=np.random.default_rng(1))
    >>> bool(np.all(windows[:, 1] - windows[:, 0] == 1))
    True
    """
    signals, _ = _check_signals(signals, None)
    check_generator(rng)
    n_paths, n_values = signals.shape
    length = _check_length(length, n_values, "length")
    starts = rng.integers(0, n_values - length + 1, size=n_paths)
    index = starts[:, None] + np.arange(length)
    return np.take_along_axis(signals, index, axis=1), starts


def window_diagrams(signals, length, *, rng, augmented=True, essential="max"):
    """Persistence diagrams of one random window per path (see :func:`random_windows`).

    Parameters
    ----------
    signals : (n_paths, N) array-like
        One behavior function per row.
    length : int
        Window length, ``1 <= length <= N``.
    rng : numpy.random.Generator
        Source of the window positions.
    augmented : bool, default=True
        Augmented diagrams (the paper's Algorithm 1): a window of :math:`w`
        values gives exactly :math:`w` points.
    essential : {"max", "inf", "drop"}, default="max"
        See :func:`topotrack.persistence.sublevel_diagram`.

    Returns
    -------
    list of (k, 2) ndarray
        One diagram per path.

    Examples
    --------
    >>> d = window_diagrams([[0.0, 2.0, 1.0, 3.0]], 4, rng=np.random.default_rng(0))
    >>> d[0].tolist()  # (0, 3) essential, (1, 2) the merge at 2, two diagonal points
    [[0.0, 3.0], [2.0, 2.0], [1.0, 2.0], [3.0, 3.0]]
    """
    windows, _ = random_windows(signals, length, rng=rng)
    return sublevel_diagrams(windows, augmented=augmented, essential=essential)


class _CrossLengthFeatures:
    """Featurizer for :func:`~topotrack.experiments.evaluation.evaluate`, one set per pair.

    For each training length ``a`` a clone of ``binner`` is fitted on the
    training paths' diagrams of length ``a`` only; the test paths' diagrams of
    each paired length ``b`` are binned with that partition. Feature set
    ``(a, b)`` is ``(X_train(a), X_test(a, b))``.
    """

    def __init__(self, diagrams, pairs, binner):
        self.diagrams = diagrams
        self.pairs = pairs
        self.binner = binner

    def __call__(self, train, test):
        by_train = defaultdict(list)
        for a, b in self.pairs:
            by_train[a].append(b)
        features = {}
        for a, test_lengths in by_train.items():
            binner = clone(self.binner)
            X_train = np.asarray(binner.fit_transform([self.diagrams[a][i] for i in train]))
            for b in test_lengths:
                X_test = np.asarray(binner.transform([self.diagrams[b][i] for i in test]))
                features[(a, b)] = (X_train, X_test)
        return features


def _run(signals, y, pairs, child, n_test_spec, train_size, models, binner, augmented, essential):
    """One randomized run: split, training order, window positions, fits; a list of records."""
    rng = np.random.default_rng(child)
    split_seed, model_seed = (int(v) for v in rng.integers(0, 2**31 - 1, size=2))
    splits = held_out_splits(
        y, train_sizes=[train_size], n_repeats=1, test_size=n_test_spec, seed=split_seed
    )
    # held_out_splits returns sorted indices; the input order is part of what a run randomizes.
    order = rng.permutation(splits.train[(train_size, 0)])
    splits = dataclasses.replace(splits, train={(train_size, 0): order})
    lengths = sorted({w for pair in pairs for w in pair})
    diagrams = {
        w: window_diagrams(signals, w, rng=rng, augmented=augmented, essential=essential)
        for w in lengths
    }
    featurize = _CrossLengthFeatures(diagrams, pairs, binner)
    records = evaluate(featurize, models, y, splits, seed=model_seed, n_jobs=1)
    out = []
    for r in records:
        a, b = r["features"]
        row = {
            "model": r["model"],
            "train_length": a,
            "test_length": b,
            "n_train": int(train_size),
            "n_test": r["n_test"],
            "error": r["error"],
            "log_loss": r["log_loss"],
        }
        if "brier" in r:
            row["brier"] = r["brier"]
        out.append(row)
    return out


def _n_test(n, test_size):
    if isinstance(test_size, Integral) and not isinstance(test_size, bool):
        return int(test_size)
    if isinstance(test_size, Real) and 0 < test_size < 1:
        return int(round(test_size * n))
    raise ValueError(
        f"test_size must be a fraction in (0, 1) or a number of samples; got {test_size!r}"
    )


def _study(
    signals, y, pairs, *, n_runs, test_size, train_size, models, binner, augmented, essential,
    seed, n_jobs, progress,
):
    check_integer(n_runs, "n_runs", minimum=1)
    check_n_jobs(n_jobs)
    check_bool(progress, "progress")
    n = y.size
    n_classes = np.unique(y).size
    n_test = _n_test(n, test_size)
    n_pool = n - n_test
    if train_size is None:
        train_size = n_pool
    if isinstance(train_size, bool) or not isinstance(train_size, Integral):
        raise ValueError(f"train_size must be an integer or None; got {train_size!r}")
    if n_pool >= n_classes and not n_classes <= train_size <= n_pool:
        raise ValueError(
            f"train_size must lie in [{n_classes}, {n_pool}] (classes, paths left after the "
            f"test set); got {train_size!r}"
        )
    models = make_models(seed=seed) if models is None else models
    if not models:
        raise ValueError("models must name at least one estimator; got an empty dict")
    binner = BinnedDiagram() if binner is None else binner
    # Fail on bad splits here, before any worker starts (held_out_splits words the error).
    held_out_splits(y, train_sizes=[train_size], n_repeats=1, test_size=test_size, seed=seed)
    children = np.random.SeedSequence(check_seed(seed, generator=False)).spawn(n_runs)
    jobs = (
        delayed(_run)(
            signals, y, pairs, child, test_size, int(train_size), models, binner, augmented,
            essential,
        )
        for child in children
    )
    results = Parallel(n_jobs=n_jobs, return_as="generator")(jobs)
    records = []
    for run, run_records in enumerate(
        tqdm(results, total=n_runs, disable=not progress, desc="window runs")
    ):
        records.extend({"run": run, **r} for r in run_records)
    return records


def window_length_grid(
    signals,
    y,
    *,
    train_lengths=PAPER_LENGTHS,
    test_lengths=None,
    n_runs=25,
    test_size=0.3,
    train_size=None,
    models=None,
    binner=None,
    augmented=True,
    essential="max",
    seed=0,
    n_jobs=1,
    progress=False,
):
    """Test error of each model for every (train length, test length) pair, over random runs.

    In run :math:`r` the paths are split into a stratified training set
    :math:`T_r` (in random order) and test set :math:`S_r`; every path
    :math:`n` gets, for every length :math:`w`, a window of :math:`w`
    consecutive values at a random position and its diagram :math:`D_{n,w}`.
    For a training length :math:`a` the bin partition :math:`\\omega` is fitted
    on :math:`\\{D_{n,a} : n \\in T_r\\}`, each model :math:`m` is fitted on the
    binned :math:`\\{\\text{bin}_\\omega(D_{n,a})\\}_{n \\in T_r}`, and for each
    test length :math:`b`

    .. math::

        e_{m,r}(a, b) = \\frac{1}{|S_r|} \\sum_{n \\in S_r}
            \\left[\\hat y_m\\big(\\text{bin}_\\omega(D_{n,b})\\big) \\ne y_n\\right].

    Parameters
    ----------
    signals : (n_paths, N) array-like
        One behavior function per path; the paper uses the speed.
    y : (n_paths,) array-like
        Class labels.
    train_lengths : sequence of int, default=PAPER_LENGTHS
        Training window lengths :math:`a`, increasing, each in ``[1, N]``.
    test_lengths : sequence of int, default=None
        Test window lengths :math:`b`; ``None`` means ``train_lengths``.
    n_runs : int, default=25
        Randomized runs (the paper's 25).
    test_size : float or int, default=0.3
        Fraction (or number) of paths held out per run, stratified.
    train_size : int, default=None
        Training paths per run, drawn (stratified) from the rest; ``None``: all of them.
    models : dict of str to estimator, default=None
        ``None``: :func:`topotrack.models.make_models`, the paper's three.
    binner : transformer, default=None
        Unfitted diagram binner; ``None``: :class:`topotrack.features.BinnedDiagram()`.
    augmented : bool, default=True
        Augmented diagrams, as in the paper's experiments.
    essential : {"max", "inf", "drop"}, default="max"
        The essential class of each diagram.
    seed : int, default=0
        Root seed; run :math:`r` draws everything from the :math:`r`-th child
        of ``numpy.random.SeedSequence(seed)``, so the result does not depend
        on ``n_jobs``.
    n_jobs : int, default=1
        Parallel workers over runs (joblib).
    progress : bool, default=False
        Show a tqdm progress bar over runs.

    Returns
    -------
    list of dict
        One record per (run, train length, test length, model), in that
        order, with keys ``run``, ``model``, ``train_length``, ``test_length``,
        ``n_train``, ``n_test``, ``error``, ``log_loss`` and, for two classes,
        ``brier``. Reduce with :func:`summarize_windows`.

    Raises
    ------
    ValueError
        If a length is longer than a path, the lengths are empty or not
        increasing, ``n_runs < 1``, or the split is impossible.

    Notes
    -----
    The paper reports standard deviations over its 25 runs "all less than
    :math:`10^{-28}`". A test error over :math:`|S|` paths is a multiple of
    :math:`1/|S|`, so a spread that small means every run gave the same
    error in every cell: its runs cannot have varied the split or the
    windows. Here they do, and :func:`summarize_windows` reports the spread
    that results.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> y = np.repeat([0, 1], 20)
    >>> signals = rng.normal(size=(40, 40)) * np.where(y == 1, 3.0, 1.0)[:, None]
    >>> records = window_length_grid(signals, y, train_lengths=[10, 20], n_runs=2, seed=0)
    >>> len(records)  # 2 runs x 3 models x 2 x 2 cells
    24
    >>> r = records[0]
    >>> r["run"], r["train_length"], r["test_length"], r["model"], r["n_train"], r["n_test"]
    (0, 10, 10, 'logistic', 28, 12)
    """
    signals, y = _check_signals(signals, y)
    n_values = signals.shape[1]
    train_lengths = _check_lengths(train_lengths, n_values, "train_lengths")
    test_lengths = (
        train_lengths
        if test_lengths is None
        else _check_lengths(test_lengths, n_values, "test_lengths")
    )
    pairs = [(a, b) for a in train_lengths for b in test_lengths]
    return _study(
        signals, y, pairs, n_runs=n_runs, test_size=test_size, train_size=train_size,
        models=models, binner=binner, augmented=augmented, essential=essential, seed=seed,
        n_jobs=n_jobs, progress=progress,
    )


def window_length_curve(
    signals,
    y,
    *,
    lengths=None,
    n_runs=25,
    test_size=0.3,
    train_size=None,
    models=None,
    binner=None,
    augmented=True,
    essential="max",
    seed=0,
    n_jobs=1,
    progress=False,
):
    """Test error against window length, trained and tested at the same length.

    The diagonal :math:`e_{m,r}(w, w)` of :func:`window_length_grid`, for
    lengths up to the whole path: how long a window the behavior term of the
    tracker needs.

    Parameters
    ----------
    signals : (n_paths, N) array-like
        One behavior function per path.
    y : (n_paths,) array-like
        Class labels.
    lengths : sequence of int, default=None
        Window lengths, increasing, each in ``[1, N]``. ``None``: the
        lengths of :data:`PAPER_LENGTHS` and :data:`LONG_LENGTHS` shorter
        than :math:`N`, then :math:`N` itself (the whole path).
    n_runs, test_size, train_size, models, binner, augmented, essential, seed, n_jobs, progress
        As in :func:`window_length_grid`.

    Returns
    -------
    list of dict
        Records as in :func:`window_length_grid`, with
        ``train_length == test_length``.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> y = np.repeat([0, 1], 20)
    >>> signals = rng.normal(size=(40, 40)) * np.where(y == 1, 3.0, 1.0)[:, None]
    >>> records = window_length_curve(signals, y, n_runs=2, seed=0)
    >>> sorted({r["test_length"] for r in records})
    [5, 10, 15, 20, 25, 30, 40]
    """
    signals, y = _check_signals(signals, y)
    n_values = signals.shape[1]
    if lengths is None:
        lengths = [w for w in (*PAPER_LENGTHS, *LONG_LENGTHS) if w < n_values] + [n_values]
    lengths = _check_lengths(lengths, n_values, "lengths")
    pairs = [(w, w) for w in lengths]
    return _study(
        signals, y, pairs, n_runs=n_runs, test_size=test_size, train_size=train_size,
        models=models, binner=binner, augmented=augmented, essential=essential, seed=seed,
        n_jobs=n_jobs, progress=progress,
    )


def summarize_windows(records):
    """Mean and spread of the test error over runs, per (model, train length, test length).

    For cell :math:`(a, b)` of model :math:`m` over :math:`R` runs:

    .. math::

        \\bar e = \\frac{1}{R} \\sum_r e_{m,r}(a, b), \\qquad
        s = \\sqrt{\\frac{1}{R - 1} \\sum_r \\big(e_{m,r}(a, b) - \\bar e\\big)^2}

    (:math:`s` is NaN for a single run: a spread needs two).

    Parameters
    ----------
    records : list of dict
        From :func:`window_length_grid` or :func:`window_length_curve`.

    Returns
    -------
    list of dict
        Keys ``model``, ``train_length``, ``test_length``, ``n_runs``,
        ``n_test``, ``error_mean``, ``error_std``, ``error_min``,
        ``error_max``, ``log_loss_mean``; in the order first seen.

    Examples
    --------
    >>> rows = summarize_windows([
    ...     {"model": "m", "train_length": 5, "test_length": 5, "n_test": 4, "error": 0.25,
    ...      "log_loss": 0.5},
    ...     {"model": "m", "train_length": 5, "test_length": 5, "n_test": 4, "error": 0.75,
    ...      "log_loss": 0.7},
    ... ])
    >>> rows[0]["error_mean"], round(rows[0]["error_std"], 4), rows[0]["n_runs"]
    (0.5, 0.3536, 2)
    """
    records = check_records(records, min_size=1, keys=("model", "train_length", "test_length",
                                                       "n_test", "error", "log_loss"))
    groups = defaultdict(list)
    for r in records:
        groups[(r["model"], r["train_length"], r["test_length"])].append(r)
    out = []
    for (model, a, b), rows in groups.items():
        errors = np.array([r["error"] for r in rows], dtype=float)
        out.append(
            {
                "model": model,
                "train_length": a,
                "test_length": b,
                "n_runs": len(rows),
                "n_test": rows[0]["n_test"],
                "error_mean": float(errors.mean()),
                "error_std": float(errors.std(ddof=1)) if errors.size > 1 else float("nan"),
                "error_min": float(errors.min()),
                "error_max": float(errors.max()),
                "log_loss_mean": float(np.mean([r["log_loss"] for r in rows])),
            }
        )
    return out


@dataclasses.dataclass(frozen=True)
class ErrorGrid:
    """One statistic of one model on the train-length by test-length grid.

    Attributes
    ----------
    model : str
        The model's name.
    statistic : str
        The summary key the values come from (``"error_mean"``, ``"error_std"``, ...).
    train_lengths : tuple of int
        Row labels, increasing.
    test_lengths : tuple of int
        Column labels, increasing.
    values : (len(train_lengths), len(test_lengths)) ndarray of float64
        ``values[i, j]`` for training length ``train_lengths[i]`` and test
        length ``test_lengths[j]``; NaN for a pair that was not run.
    """

    model: str
    statistic: str
    train_lengths: tuple
    test_lengths: tuple
    values: np.ndarray


def error_grid(summary, model, *, statistic="error_mean"):
    """Arrange one model's summary rows as a train-length by test-length array.

    Parameters
    ----------
    summary : list of dict
        From :func:`summarize_windows` (records are summarized first).
    model : str
        Which model.
    statistic : str, default="error_mean"
        A numeric key of the summary rows, e.g. ``"error_std"``.

    Returns
    -------
    ErrorGrid

    Examples
    --------
    >>> rows = [{"model": "m", "train_length": a, "test_length": b, "error_mean": a + b / 10}
    ...         for a in (5, 10) for b in (5, 10)]
    >>> grid = error_grid(rows, "m")
    >>> grid.train_lengths, grid.values.tolist()
    ((5, 10), [[5.5, 6.0], [10.5, 11.0]])
    """
    rows = check_records(summary, "summary", min_size=1, keys=("model",))
    if "error_mean" not in rows[0]:
        rows = summarize_windows(rows)
    rows = check_records(rows, "summary", keys=("model", "train_length", "test_length"))
    models = list(dict.fromkeys(r["model"] for r in rows))
    if model not in models:
        raise ValueError(f"model must be one of {models}; got {model!r}")
    rows = [r for r in rows if r["model"] == model]
    if statistic not in rows[0]:
        raise ValueError(f"statistic must be a key of the summary rows {sorted(rows[0])}; "
                         f"got {statistic!r}")
    train_lengths = tuple(sorted({r["train_length"] for r in rows}))
    test_lengths = tuple(sorted({r["test_length"] for r in rows}))
    values = np.full((len(train_lengths), len(test_lengths)), np.nan)
    for r in rows:
        values[train_lengths.index(r["train_length"]), test_lengths.index(r["test_length"])] = r[
            statistic
        ]
    return ErrorGrid(
        model=model, statistic=statistic, train_lengths=train_lengths,
        test_lengths=test_lengths, values=values,
    )
