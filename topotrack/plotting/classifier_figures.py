"""The figures of the classifier experiments (notebook 02), one function per figure.

Each function takes the notebook's data and results and returns a new
:class:`~matplotlib.figure.Figure`, drawn with the panel helpers of
:mod:`topotrack.plotting.classifiers`, :mod:`~topotrack.plotting.persistence` and
:mod:`~topotrack.plotting.study`; the notebook only saves it. None changes global style.

* :func:`profiles_figure`: ``norm_spds``, ``agg_spds`` (one class each), ``acc_profiles``,
  ``trn_profiles`` (both classes);
* :func:`diagrams_figure`: ``norm_diagrams``, ``agg_diagrams``;
* :func:`bin_means_figure`: ``norm_bin_diagrams``, ``agg_bin_diagrams``;
* :func:`error_curve_figure`: ``spd_err``, ``acc_err``, ``trn_err``, ``cmb_err``;
* :func:`binning_study_figure`: ``binning_study``;
* :func:`coefficients_figure`: ``lrcoeff``;
* :func:`class_parameters_figure`: ``prates``, ``mprobs``;
* :func:`baselines_figure`: ``baselines``;
* :func:`calibration_figure`: ``calibration``;
* :func:`study_figure`: ``classifier_study``.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_integer,
    check_labels,
    check_positive,
    check_records,
)
from topotrack.experiments import best_errors
from topotrack.experiments.classifier_study import STUDY_FEATURES
from topotrack.features import check_diagrams
from topotrack.plotting import COLORS, axis_label
from topotrack.plotting.classifiers import (
    MODEL_LABELS,
    MODEL_MARKERS,
    plot_baselines,
    plot_diagrams,
    plot_learning_curves,
    plot_profiles,
    plot_reliability,
)
from topotrack.plotting.persistence import check_binner, plot_bin_image
from topotrack.plotting.study import plot_study

__all__ = [
    "BASELINE_FEATURES",
    "BINNED_FEATURES",
    "baselines_figure",
    "bin_means_figure",
    "binning_study_figure",
    "calibration_figure",
    "class_parameters_figure",
    "coefficients_figure",
    "diagrams_figure",
    "error_curve_figure",
    "profiles_figure",
    "study_figure",
]

BINNED_FEATURES = STUDY_FEATURES
"""The binned-diagram feature sets, in the order of the figures (the study's own,
:data:`~topotrack.experiments.classifier_study.STUDY_FEATURES`)."""

BASELINE_FEATURES = ("speed_max", "speed_stats", "acceleration_stats", "turning_stats",
                     "combined_stats", "speed_image", "acceleration_image", "turning_image",
                     "combined_image")  # fmt: skip
"""The baselines of the ``baselines`` figure (logistic regression), top to bottom."""


def _classes_of(y, classes, names, n=None):
    y = check_labels(y)
    if y.ndim != 1 or (n is not None and y.size != n):
        raise ParameterError(f"y must hold one label per path{f' ({n})' if n else ''}, got "
                             f"shape {y.shape}")  # fmt: skip
    _check_names(names)
    if isinstance(classes, (str, bytes)) or not hasattr(classes, "__len__") or not len(classes):
        raise ParameterError(f"classes must be a non-empty sequence of class labels, got "
                             f"{classes!r}")  # fmt: skip
    classes = [check_integer(c, f"classes[{i}]", minimum=0) for i, c in enumerate(classes)]
    missing = [c for c in classes if not np.any(y == c)]
    if missing:
        raise ValueError(f"classes {missing} have no sample in y (labels {np.unique(y).tolist()})")
    if max(classes) >= len(names):
        raise ValueError(f"names must name every class of {list(classes)}, got {list(names)}")
    return y


def _check_names(names):
    if isinstance(names, (str, bytes)) or not hasattr(names, "__len__") or not len(names) or \
            not all(isinstance(n, str) for n in names):
        raise ParameterError(f"names must be the class names by label (data.target_names: at "
                             f"least one), got {names!r}"[:200])  # fmt: skip
    return names


def profiles_figure(times, signals, y, *, names, classes=(0, 1), n_show=5, quantity="speed",
                    units="m/s"):  # fmt: skip
    """The first ``n_show`` behavior functions of each class in ``classes``, one panel each.

    Every panel, and every figure drawn from the same ``signals`` and ``y``, has the same
    value range: that of the shown functions of all classes, so the figure of one class
    (``norm_spds``) can be set beside that of the other (``agg_spds``).

    Parameters
    ----------
    times : (n,) array-like
        Sample times (s) of the ``n`` columns of ``signals``.
    signals : (n_paths, n) array-like
        One behavior function per path.
    y : (n_paths,) array-like of int
        Class of each path.
    names : sequence of str
        Class names by label (``data.target_names``); they pick the colours.
    classes : sequence of int, default=(0, 1)
        The classes drawn, one panel each (``(0,)`` for the normal drivers alone).
    n_show : int, default=5
    quantity, units : str
        The function's name and units, for the y axis.

    Returns
    -------
    Figure
    """
    signals = np.atleast_2d(check_array(signals, "signals", min_size=1))
    times = check_array(times, "times", ndim=1)
    n_show = check_integer(n_show, "n_show", minimum=1)
    if signals.ndim != 2 or times.shape != (signals.shape[1],):
        raise ValueError(f"times must have one entry per column of signals "
                         f"({signals.shape[1]}), got shape {times.shape}")  # fmt: skip
    y = _classes_of(y, classes, names, n=signals.shape[0])
    shown = {c: signals[y == c][:n_show] for c in np.unique(y)}
    lo = min(float(s.min()) for s in shown.values())
    hi = max(float(s.max()) for s in shown.values())
    pad = 0.04 * (hi - lo) or 0.5
    fig, axes = plt.subplots(1, len(classes), figsize=(6.4 if len(classes) == 1 else 10, 3.4),
                             sharey=True, squeeze=False)  # fmt: skip
    for ax, c in zip(axes[0], classes, strict=True):
        plot_profiles(times, shown[c], ax=ax, color=COLORS[names[c]],
                      label=f"{names[c]} drivers", units=units, ylim=(lo - pad, hi + pad))
        ax.set_ylabel(axis_label(quantity, units))
    return fig


def diagrams_figure(diagrams, y, c, *, names, n_show=5, lim=None, units="m/s"):
    """The augmented diagrams of the first ``n_show`` paths of class ``c``, overlaid.

    ``lim`` is the axis range (pass the same to both classes' figures).
    """
    diagrams = check_diagrams(diagrams, "diagrams")
    n_show = check_integer(n_show, "n_show", minimum=1)
    y = _classes_of(y, (c,), names, n=len(diagrams))
    shown = [d for d, label in zip(diagrams, y, strict=True) if label == c][:n_show]
    fig, ax = plt.subplots(figsize=(4.6, 4.6))
    plot_diagrams(shown, ax=ax, color=COLORS[names[c]], lim=lim,
                  label=f"{names[c]} drivers ({len(shown)} paths)", units=units)  # fmt: skip
    return fig


def bin_means_figure(counts, y, c, binner, *, names, quantity="speed", units="m/s"):
    """The mean count per bin of the paths of class ``c`` on ``binner``'s grid (log colours).

    ``counts`` is ``binner.transform(diagrams)``, one row per path.
    """
    binner = check_binner(binner)
    counts = check_array(np.asarray(counts), "counts", ndim=2, minimum=0.0, min_size=1)
    if counts.shape[1] != int(np.prod(binner.feature_shape_)):
        raise ParameterError(f"counts must have one column per bin of the binner "
                             f"({int(np.prod(binner.feature_shape_))}), got shape "
                             f"{counts.shape}")  # fmt: skip
    y = _classes_of(y, (c,), names, n=counts.shape[0])
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    plot_bin_image(np.asarray(counts)[y == c].mean(axis=0), binner, ax=ax, units=units,
                   log_scale=True, colorbar_label="mean count per path",
                   title=f"{names[c]} drivers, {quantity}")  # fmt: skip
    return fig


def error_curve_figure(summary, features):
    """Test error against training size of the three models on one binned feature set."""
    fig, ax = plt.subplots(figsize=(5.6, 3.8))
    plot_learning_curves(summary, features, ax=ax, title=f"binned diagrams: {features}")
    return fig


def binning_study_figure(study, *, n_folds, n_train, kinds=("speed", "acceleration", "turning"),
                         models=("logistic", "poisson", "multinomial")):  # fmt: skip
    """Cross-validated error against the lifetime quantile β, with and without a zero row.

    One panel per behavior function; per model (its colour and marker) a solid line with a
    zero-lifetime row of its own and a dotted one (open markers) without; error bars one
    standard deviation over the folds. The legend sits below the panels.

    Parameters
    ----------
    study : list of dict
        :func:`topotrack.experiments.binning.binning_study` records (``features``, ``model``,
        ``zero_row``, ``lifetime_quantile``, ``cv_error_mean``, ``cv_error_std``).
    n_folds, n_train : int
        Folds and training paths of the study, for the titles.
    kinds, models : sequence of str
        Panels and lines drawn.

    Returns
    -------
    Figure
    """
    study = check_records(study, "study", min_size=1, keys=(
        "features", "model", "zero_row", "lifetime_quantile", "cv_error_mean", "cv_error_std"))
    n_folds = check_integer(n_folds, "n_folds", minimum=2)
    n_train = check_integer(n_train, "n_train", minimum=1)
    for seq, what in ((kinds, "kinds"), (models, "models")):
        if isinstance(seq, (str, bytes)) or not hasattr(seq, "__len__") or not len(seq):
            raise ParameterError(f"{what} must be a non-empty sequence of names, got {seq!r}")
    fig, axes = plt.subplots(1, len(kinds), figsize=(14, 3.8), sharey=True, squeeze=False)
    for ax, kind in zip(axes[0], kinds, strict=True):
        for model in models:
            for zero_row in (False, True):
                rows = [r for r in study
                        if (r["features"], r["model"], r["zero_row"]) == (kind, model, zero_row)]
                if not rows:
                    raise ValueError(f"study has no rows for {kind!r}, {model!r}, "
                                     f"zero_row={zero_row}")  # fmt: skip
                rows.sort(key=lambda r: r["lifetime_quantile"])
                ax.errorbar([r["lifetime_quantile"] for r in rows],
                            [100 * r["cv_error_mean"] for r in rows],
                            yerr=[100 * r["cv_error_std"] for r in rows], capsize=3,
                            marker=MODEL_MARKERS[model], color=COLORS[model],
                            linestyle="-" if zero_row else ":",
                            mfc=None if zero_row else "none",
                            label=f"{MODEL_LABELS[model]}, "
                                  f"{'zero row' if zero_row else 'no zero row'}")  # fmt: skip
        ax.set_title(f"{kind}: {n_folds}-fold CV, {n_train} training paths")
        ax.set_xlabel("lifetime quantile setting β")
    axes[0, 0].set_ylabel("cross-validated error (%)")
    ax.errorbar([], [], yerr=[], fmt="none", color="0.3", capsize=3,
                label="± 1 standard deviation over the folds")  # fmt: skip
    axes[0, len(kinds) // 2].legend(*ax.get_legend_handles_labels(), loc="upper center",
                                    bbox_to_anchor=(0.5, -0.2), ncols=4, fontsize=8)
    return fig


def coefficients_figure(coef, binner, *, units="m/s"):
    """The logistic coefficients on the bin grid (positive: evidence for aggressive)."""
    binner = check_binner(binner)
    coef = check_array(coef, "coef")
    if coef.size != int(np.prod(binner.feature_shape_)):
        raise ParameterError(f"coef must hold one coefficient per bin of the binner "
                             f"({int(np.prod(binner.feature_shape_))}), got shape "
                             f"{coef.shape}")  # fmt: skip
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    plot_bin_image(np.ravel(coef), binner, ax=ax, diverging=True, units=units,
                   colorbar_label="coefficient (aggressive +)", title="logistic regression")
    return fig


def class_parameters_figure(values, binner, *, names, label, units="m/s"):
    """A count model's per-class parameters on the bin grid, one panel per class (log colours).

    ``values`` is ``(n_classes, n_bins)``: the Poisson rates or the multinomial
    probabilities; ``label`` names them on the colour bars.
    """
    binner = check_binner(binner)
    _check_names(names)
    values = check_array(values, "values", minimum=0.0)
    if values.ndim != 2 or values.shape[0] != len(names) or not len(names):
        raise ValueError(f"values must have one row per class ({len(names)}), "
                         f"got shape {values.shape}")  # fmt: skip
    fig, axes = plt.subplots(1, len(names), figsize=(11, 4.2))
    for ax, row, name in zip(axes, values, names, strict=True):
        plot_bin_image(row, binner, ax=ax, units=units, colorbar_label=label, log_scale=True,
                       title=f"{name} drivers")  # fmt: skip
    return fig


def baselines_figure(summary, baseline_summary):
    """Binned diagrams (best model of each feature set) against the baselines, as bars.

    The four binned feature sets with their best model (lowest mean test error at the
    largest training size, :func:`~topotrack.experiments.best_errors`), then
    :data:`BASELINE_FEATURES` with logistic regression.
    """
    keys = ("features", "model", "train_size", "error_mean", "error_wilson_low",
            "error_wilson_high")
    summary = check_records(summary, "summary", min_size=1, keys=keys)
    baseline_summary = check_records(baseline_summary, "baseline_summary", min_size=1,
                                     keys=keys)
    best = {r["features"]: r["model"] for r in best_errors(summary)}
    pairs = [(f, best[f]) for f in BINNED_FEATURES]
    pairs += [(f, "logistic") for f in BASELINE_FEATURES]
    labels = [f"bins {f} ({m})" for f, m in pairs[:4]] + list(BASELINE_FEATURES)
    fig, ax = plt.subplots(figsize=(9, 4.2))
    plot_baselines(list(summary) + list(baseline_summary), pairs, ax=ax, labels=labels)
    return fig


def calibration_figure(curves, features=BINNED_FEATURES, *, width=7.0):
    """Reliability curves of the three models, one panel per feature set, two per row.

    Within ``width`` inches (a journal page; 7 by default), one legend for the whole figure
    below the panels.
    """
    if isinstance(features, str) or not hasattr(features, "__len__") or not len(features) or \
            not all(isinstance(f, str) for f in features):
        raise ParameterError(f"features must be a non-empty sequence of feature-set names, got "
                             f"{features!r}")  # fmt: skip
    check_records(curves, "curves", min_size=1)
    width = check_positive(width, "width")
    n_rows = -(-len(features) // 2)
    fig, axes = plt.subplots(n_rows, 2, figsize=(width, 0.44 * width * n_rows + 0.9),
                             squeeze=False, sharex=True, sharey=True, layout="constrained")
    for ax, f in zip(axes.ravel(), features, strict=False):
        plot_reliability(curves, f, ax=ax, legend=False, fontsize=7)
    for ax in axes.ravel()[len(features):]:
        ax.set_visible(False)
    for ax in axes[:, 1:].ravel():
        ax.set_ylabel("")
    for ax in axes[:-1].ravel():
        ax.set_xlabel("")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=3, fontsize=8)
    return fig


def study_figure(rows, *, title=None):
    """The classifier study: per data condition, each behavior function's best test error.

    Tick labels break the condition names in two lines (``"tracked\\n300 µrad"``) and say
    that the shipped and overlap conditions use the exact positions.
    """
    rows = check_records(rows, "rows", min_size=1, keys=("condition",))
    names = list(dict.fromkeys(r["condition"] for r in rows))
    labels = {n: (f"{n}\n(exact positions)" if n in ("shipped", "overlap")
                  else n.replace("tracked ", "tracked\n")) for n in names}  # fmt: skip
    fig, ax = plt.subplots(figsize=(10, 4.6))
    plot_study(rows, ax=ax, labels=labels)
    if title:
        ax.set_title(title)
    return fig
