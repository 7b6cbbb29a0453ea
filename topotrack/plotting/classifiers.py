"""Figures of the classifier experiments: profiles, diagrams, bin images, learning curves.

Every helper takes ``ax=None`` (a new figure if ``None``) and returns the axes;
none changes global style. Colours and markers follow the paper: logistic
regression red triangles, the Poisson model blue squares, the multinomial
model green circles.
"""

from __future__ import annotations

import numpy as np

from topotrack.plotting import COLORS, axis_label, new_axes
from topotrack.plotting.persistence import plot_bin_image, plot_diagram

__all__ = [
    "MODEL_LABELS",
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


def _rows_of(records, features, models, what):
    """The records of one feature set, and the models to draw (default: all of them, in order)."""
    rows = [r for r in records if r["features"] == features]
    if not rows:
        raise ValueError(f"features {features!r} is not in the {what}")
    if models is None:
        models = list(dict.fromkeys(r["model"] for r in rows))
    return rows, models


def plot_profiles(times, signals, *, ax=None, color=None, label=None, units="", time_units="s"):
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
        Legend label (given to the first line only).
    units, time_units : str
        Units of the values and of the times, for the axis labels.

    Returns
    -------
    Axes
    """
    ax = new_axes(ax)
    signals = np.atleast_2d(np.asarray(signals, dtype=float))
    times = np.asarray(times, dtype=float)
    for k, row in enumerate(signals):
        ax.plot(times, row, color=color, lw=0.8, alpha=0.8, label=label if k == 0 else None)
    ax.set_xlabel(axis_label("time", time_units))
    ax.set_ylabel(axis_label("value", units))
    if label is not None:
        ax.legend(loc="upper right")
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
    points = np.vstack([np.asarray(d, dtype=float).reshape(-1, 2) for d in diagrams])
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
    ax = new_axes(ax)
    rows, models = _rows_of(summary, features, models, "summary")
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


def plot_baselines(summary, feature_sets, *, ax=None, train_size=None, labels=None):
    """Bar chart of the test error of several feature sets at one training size, with intervals.

    Parameters
    ----------
    summary : list of dict
        From :func:`topotrack.experiments.summarize` (records of any studies together).
    feature_sets : sequence of (str, str)
        ``(features, model)`` pairs to compare, in drawing order; a bar has
        its model's colour.
    ax : matplotlib Axes, default=None
        Where to draw.
    train_size : int, default=None
        Training size compared; default the largest.
    labels : sequence of str, default=None
        Bar labels; default ``"features / model"``.

    Returns
    -------
    Axes
    """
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
    ax.bar(positions, 100 * mean, color=colors, alpha=0.7, label=f"mean over repeats, n = {size}")
    ax.errorbar(
        positions, 100 * mean, yerr=100 * np.vstack([mean - low, high - mean]), fmt="none",
        color="k", capsize=3, label="95% Wilson interval (test set)",
    )  # fmt: skip
    if labels is None:
        labels = [f"{f} / {m}" for f, m in feature_sets]
    ax.set_xticks(positions, labels, rotation=60, ha="right")
    ax.set_ylabel("test error (%)")
    ax.legend()
    return ax


def plot_reliability(curves, features, *, ax=None, models=None):
    """Reliability curve: observed fraction of class 1 against the predicted probability.

    Parameters
    ----------
    curves : list of dict
        From :func:`topotrack.experiments.reliability_curves`.
    features : str
        Which feature set.
    ax : matplotlib Axes, default=None
        Where to draw.
    models : sequence of str, default=None
        Models to draw; default all of ``features``.

    Returns
    -------
    Axes
    """
    ax = new_axes(ax)
    rows, models = _rows_of(curves, features, models, "curves")
    ax.plot([0, 1], [0, 1], color=COLORS["diagonal"], lw=1, ls="--", label="perfectly calibrated")
    for model in models:
        mine = sorted((r for r in rows if r["model"] == model), key=lambda r: r["bin"])
        ax.plot(
            [r["mean_predicted"] for r in mine], [r["fraction_positive"] for r in mine],
            color=COLORS.get(model), marker=MODEL_MARKERS.get(model, "o"),
            label=MODEL_LABELS.get(model, model),
        )  # fmt: skip
    ax.set_xlim(-0.02, 1.02)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("predicted probability of aggressive")
    ax.set_ylabel("observed fraction aggressive")
    ax.set_title(features)
    ax.legend()
    return ax
