"""Figures of the classifier experiments: profiles, diagrams, bin images, learning curves.

Every helper takes ``ax=None`` (a new figure if ``None``) and returns the axes;
none changes global style. Colours and markers follow the paper: logistic
regression red triangles, the Poisson model blue squares, the multinomial
model green circles, in the colour-blind-safe hues of Okabe and Ito (vermillion, blue,
bluish green: :data:`topotrack.plotting.COLORS`).
"""

from __future__ import annotations

import re

import matplotlib.patches as mpatches
import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_positive,
    check_real,
    check_records,
)
from topotrack.features import check_diagrams
from topotrack.plotting import COLORS, axis_label, new_axes
from topotrack.plotting.persistence import plot_bin_image, plot_diagram

__all__ = [
    "FEATURE_LABELS",
    "MODEL_LABELS",
    "feature_label",
    "MODEL_MARKERS",
    "plot_baselines",
    "plot_bin_image",
    "plot_diagrams",
    "plot_learning_curves",
    "plot_profiles",
    "plot_reliability",
]

MODEL_MARKERS = {"logistic": "^", "poisson": "s", "multinomial": "o"}
"""The paper's markers: logistic triangles, Poisson squares, multinomial circles."""

MODEL_LABELS = {
    "logistic": "logistic regression",
    "poisson": "Poisson",
    "multinomial": "multinomial",
}
"""Legend labels of the three models."""


def _rows_of(records, features, models, what, keys=()):
    """The records of one feature set, and the models to draw (default: all of them, in order)."""
    records = check_records(records, what, min_size=1, keys=("features",))
    rows = [r for r in records if r["features"] == features]
    if not rows:
        raise ValueError(f"features {features!r} is not in the {what}")
    check_records(rows, what, keys=("model", *keys))
    if models is None:
        models = list(dict.fromkeys(r["model"] for r in rows))
    return rows, models


def plot_profiles(
    times, signals, *, ax=None, color=None, label=None, units="", time_units="s", ylim=None
):
    """Draw several behavior functions of one class as thin lines over time.

    Parameters
    ----------
    times : (n,) array-like
        Sample times of the values (shared).
    signals : (n_paths, n) array-like
        One function per row.
    ax : matplotlib Axes, default=None
        Where to draw.
    color : str, default=None
        Line colour (e.g. ``COLORS["normal"]``).
    label : str, default=None
        Legend label (given to the first line only); the legend sits above the
        axes, off the data.
    units, time_units : str
        Units of the values and of the times, for the axis labels.
    ylim : (float, float), default=None
        Value range; pass the same range to the figures of both classes so they
        can be compared (default: the data's).

    Returns
    -------
    Axes
    """
    times = check_array(times, "times", ndim=1, min_size=1)
    signals = np.atleast_2d(check_array(signals, "signals"))
    if signals.ndim != 2 or signals.shape[1] != times.size:
        raise ParameterError(f"signals must have one row per path of {times.size} values (one "
                             f"per time), got shape {signals.shape}")  # fmt: skip
    ax = new_axes(ax)
    for k, row in enumerate(signals):
        ax.plot(times, row, color=color, lw=0.8, alpha=0.8, label=label if k == 0 else None)
    ax.set_xlabel(axis_label("time", time_units))
    ax.set_ylabel(axis_label("value", units))
    if ylim is not None:
        ax.set_ylim(*ylim)
    if label is not None:
        ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), borderaxespad=0.2)
    return ax


def plot_diagrams(diagrams, *, ax=None, color=None, label=None, units="", size=8, lim=None):
    """Overlay several (augmented) persistence diagrams of one class, with the diagonal.

    Parameters
    ----------
    diagrams : list of (k, 2) array
        Finite diagrams (birth, death), e.g. with ``essential="max"``.
    ax : matplotlib Axes, default=None
        Where to draw.
    color, label : str, default=None
        Point colour and legend label.
    units : str, default=""
        Units of the function values, for the axis labels.
    size : float, default=8
        Marker size (augmented diagrams hold hundreds of points each).
    lim : (float, float), default=None
        Axis range; default the data's.

    Returns
    -------
    Axes
    """
    check_positive(size, "size")
    points = np.vstack(check_diagrams(diagrams, "diagrams"))
    ax = plot_diagram(
        points[np.all(np.isfinite(points), axis=1)], ax=ax, color=color, label=label, size=size,
        lim=lim, units=units, alpha=0.4,
    )  # fmt: skip
    if label is not None:
        ax.legend(loc="lower right")
    return ax


def plot_learning_curves(summary, features, *, ax=None, models=None, title=None):
    """Test error against training size, one line per model, with confidence intervals.

    Parameters
    ----------
    summary : list of dict
        From :func:`topotrack.experiments.summarize`.
    features : str
        Which feature set (e.g. ``"speed"``).
    ax : matplotlib Axes, default=None
        Where to draw.
    models : sequence of str, default=None
        Models to draw; default every model of ``features`` in ``summary``.
    title : str, default=None
        Axes title.

    Returns
    -------
    Axes
    """
    rows, models = _rows_of(summary, features, models, "summary", keys=(
        "train_size", "error_mean", "error_ci_low", "error_ci_high"))
    ax = new_axes(ax)
    for model in models:
        mine = sorted((r for r in rows if r["model"] == model), key=lambda r: r["train_size"])
        sizes = np.array([r["train_size"] for r in mine])
        mean = np.array([r["error_mean"] for r in mine])
        low = np.array([r["error_ci_low"] for r in mine])
        high = np.array([r["error_ci_high"] for r in mine])
        yerr = np.vstack([mean - low, high - mean])
        ax.errorbar(
            sizes, 100 * mean, yerr=100 * np.nan_to_num(yerr), color=COLORS.get(model),
            marker=MODEL_MARKERS.get(model, "o"), capsize=3, lw=1.2,
            label=MODEL_LABELS.get(model, model),
        )  # fmt: skip
    ax.set_xscale("log")
    ax.set_xlabel("training set size (paths)")
    ax.set_ylabel("test error (%)")
    ax.set_ylim(bottom=0)
    ax.set_title(title if title is not None else features)
    ax.legend()
    return ax


FEATURE_LABELS = {
    "speed": "speed",
    "acceleration": "acceleration",
    "turning": "turning",
    "combined": "all three",
    "speed_max": "maximum speed",
}
"""Words for the feature-set ids of the experiments (``<kind>_stats`` and
``<kind>_image`` are worded from the kind)."""


def feature_label(features):
    """Words for a feature-set id: ``"speed_stats"`` -> ``"speed statistics"``.

    Examples
    --------
    >>> [feature_label(f) for f in ("speed_max", "combined_image", "turning_stats", "speed")]
    ['maximum speed', 'persistence images, all three', 'turning statistics', 'speed']
    """
    if not isinstance(features, str):
        raise ParameterError(f"features must be a feature-set id (str), got "
                             f"{type(features).__name__} {features!r}")  # fmt: skip
    if features in FEATURE_LABELS:
        return FEATURE_LABELS[features]
    kind, _, what = features.rpartition("_")
    words = FEATURE_LABELS.get(kind, kind.replace("_", " "))
    if what == "stats":
        return f"statistics, {words}" if kind == "combined" else f"{words} statistics"
    if what == "image":
        if kind == "combined":
            return f"persistence images, {words}"
        return f"{words} persistence image"
    return features.replace("_", " ")


def _humanize(label):
    """A bar label with the ids of feature sets and models replaced by words."""
    def words(match):
        token = match.group(0)
        if token in MODEL_LABELS:
            return MODEL_LABELS[token]
        if "_" in token or token in FEATURE_LABELS:
            return feature_label(token)
        return token

    text = re.sub(r"^bins (\w+)", lambda m: f"binned diagrams: {m.group(1)}", label)
    return re.sub(r"[A-Za-z]+(?:_[A-Za-z]+)+|\b(?:logistic|poisson|multinomial|combined)\b",
                  words, text)


def plot_baselines(
    summary, feature_sets, *, ax=None, train_size=None, labels=None, humanize=True
):
    """Horizontal bars: the test error of several feature sets at one training size, with intervals.

    One bar per ``(features, model)`` pair, top to bottom in the given order,
    labelled in words on the left.

    Parameters
    ----------
    summary : list of dict
        From :func:`topotrack.experiments.summarize` (records of any studies together).
    feature_sets : sequence of (str, str)
        ``(features, model)`` pairs to compare, in drawing order; a bar has
        its model's colour (the legend names the models).
    ax : matplotlib Axes, default=None
        Where to draw.
    train_size : int, default=None
        Training size compared; default the largest.
    labels : sequence of str, default=None
        Bar labels; default ``"features (model)"``.
    humanize : bool, default=True
        Replace the ids of feature sets and models in the labels by words
        (``speed_stats`` -> "speed statistics", ``logistic`` -> "logistic
        regression", a leading ``bins`` -> "binned diagrams:").

    Returns
    -------
    Axes
    """
    humanize = check_bool(humanize, "humanize")
    summary = check_records(summary, "summary", min_size=1, keys=(
        "features", "model", "train_size", "error_mean", "error_wilson_low", "error_wilson_high"))
    if isinstance(feature_sets, (str, bytes)) or not hasattr(feature_sets, "__iter__") or \
            not all(isinstance(p, (tuple, list)) and len(p) == 2 for p in feature_sets):
        raise ParameterError(f"feature_sets must be a sequence of (features, model) pairs, got "
                             f"{feature_sets!r}"[:200])  # fmt: skip
    ax = new_axes(ax)
    size = max(r["train_size"] for r in summary) if train_size is None else train_size
    index = {(r["features"], r["model"]): r for r in summary if r["train_size"] == size}
    missing = [p for p in feature_sets if tuple(p) not in index]
    if missing:
        raise ValueError(f"feature_sets {missing} have no summary row at train_size {size}")
    rows = [index[tuple(p)] for p in feature_sets]
    mean = np.array([r["error_mean"] for r in rows])
    low = np.array([r["error_wilson_low"] for r in rows])
    high = np.array([r["error_wilson_high"] for r in rows])
    positions = np.arange(len(rows))
    colors = [COLORS.get(p[1], "0.5") for p in feature_sets]
    ax.barh(positions, 100 * mean, color=colors, alpha=0.7)
    handles = [
        mpatches.Patch(color=COLORS.get(model, "0.5"), alpha=0.7,
                       label=f"{MODEL_LABELS.get(model, model)}: mean over repeats, n = {size}")
        for model in dict.fromkeys(p[1] for p in feature_sets)
    ]  # fmt: skip
    handles.append(ax.errorbar(
        100 * mean, positions, xerr=100 * np.vstack([mean - low, high - mean]), fmt="none",
        color="k", capsize=3, label="95% Wilson interval (test set)",
    ))  # fmt: skip
    if labels is None:
        labels = [f"{f} ({m})" for f, m in feature_sets]
    if humanize:
        labels = [_humanize(str(label)) for label in labels]
    ax.set_yticks(positions, labels)
    ax.set_ylim(len(rows) - 0.5, -0.5)  # first pair at the top
    ax.set_xlabel("test error (%)")
    ax.set_xlim(left=0)
    ax.grid(axis="y", visible=False)
    ax.legend(handles=handles, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncols=2)
    return ax


def _runs(bins):
    """Sorted bin indices in runs of consecutive bins: [0, 1, 4, 5] -> [[0, 1], [4, 5]]."""
    runs = []
    for b in bins:
        if runs and b == runs[-1][-1] + 1:
            runs[-1].append(b)
        else:
            runs.append([b])
    return runs


def plot_reliability(curves, features, *, ax=None, models=None, legend=None, n_bins=None,
                     fontsize=8):
    """Reliability curve: observed fraction of class 1 against the predicted probability.

    Points of neighbouring probability bins are joined; across an empty bin the
    line breaks, so no straight line claims calibration where there are no
    predictions.  Bars along the bottom show how many test predictions fall in
    each bin (one bar per model, height logarithmic in the count, the largest
    count written on the panel).  When every model fills at most two bins (all
    predictions near 0 or 1), the panel says so: its curve holds no more than
    that.

    Parameters
    ----------
    curves : list of dict
        From :func:`topotrack.experiments.reliability_curves` (keys ``bin``,
        ``mean_predicted``, ``fraction_positive``, ``count``).
    features : str
        Which feature set.
    ax : matplotlib Axes, default=None
        Where to draw.
    models : sequence of str, default=None
        Models to draw; default all of ``features``.
    legend : bool, default=None
        Draw the legend; ``None``: only on the first axes of the figure, so a row
        of panels has one legend.
    n_bins : int, default=None
        Number of probability bins of ``curves``; default the largest bin index + 1,
        at least 10.
    fontsize : float, default=8
        Size of the panel's notes (the tallest bar, all predictions near 0 or 1), points
        (> 1: the tallest bar's note is a point smaller).

    Returns
    -------
    Axes
    """
    rows, models = _rows_of(curves, features, models, "curves", keys=(
        "bin", "count", "mean_predicted", "fraction_positive"))
    # the note under the bars is set a point smaller
    fontsize = check_real(fontsize, "fontsize", minimum=1.0, open_minimum=True)
    ax = new_axes(ax)
    k_bins = n_bins or max(10, 1 + max(int(r["bin"]) for r in rows))
    ax.plot([0, 1], [0, 1], color=COLORS["diagonal"], lw=1, ls="--", label="perfectly calibrated")
    counts = {m: {int(r["bin"]): int(r["count"]) for r in rows if r["model"] == m} for m in models}
    largest = max((c for per in counts.values() for c in per.values()), default=1)
    width = 1.0 / k_bins / (len(models) + 1)
    bar_axes = ax.get_xaxis_transform()
    for k, model in enumerate(models):
        mine = sorted((r for r in rows if r["model"] == model), key=lambda r: r["bin"])
        color = COLORS.get(model)
        by_bin = {int(r["bin"]): r for r in mine}
        for run in _runs(sorted(by_bin)):
            ax.plot([by_bin[b]["mean_predicted"] for b in run],
                    [by_bin[b]["fraction_positive"] for b in run], color=color, lw=1.2,
                    marker=MODEL_MARKERS.get(model, "o"), ms=5)  # fmt: skip
        ax.plot([], [], color=color, marker=MODEL_MARKERS.get(model, "o"), ms=5,
                label=MODEL_LABELS.get(model, model))  # fmt: skip
        for b, c in counts[model].items():
            height = 0.18 * np.log10(1 + c) / np.log10(1 + largest)
            ax.bar(b / k_bins + (k + 0.5) * width, height, width=width, bottom=0.0, color=color,
                   alpha=0.35, transform=bar_axes, zorder=0)  # fmt: skip
    ax.add_patch(mpatches.Rectangle((0, 0), 0, 0, color="0.6", alpha=0.35,
                                    label="predictions per bin (log height)"))  # fmt: skip
    ax.text(0.98, 0.2, f"tallest bar: {largest} predictions", transform=ax.transAxes,
            ha="right", va="bottom", fontsize=fontsize - 1, color="0.3")  # fmt: skip
    if all(len(per) <= 2 for per in counts.values()):
        total = sum(sum(per.values()) for per in counts.values())
        ax.text(0.5, 0.55, f"all {total} predictions lie in the outermost bins\n"
                "(near 0 or 1): no curve between them", transform=ax.transAxes, ha="center",
                va="center", fontsize=fontsize, color="0.25",
                bbox={"facecolor": "white", "edgecolor": "0.7", "alpha": 0.9})  # fmt: skip
    ax.set_xlim(-0.02, 1.02)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("predicted probability of aggressive")
    ax.set_ylabel("observed fraction aggressive")
    ax.set_title(feature_label(features))
    if legend is None:
        legend = ax is ax.figure.axes[0]
    if legend:
        ax.legend(loc="upper left", fontsize=8)
    return ax
