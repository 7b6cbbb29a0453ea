"""Figures of the classifier study: test error by behavior function and data condition.

The helpers take ``ax=None`` and return the axes; they never change global style.
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import check_records
from topotrack.plotting import new_axes

__all__ = ["FEATURE_COLORS", "plot_study"]

FEATURE_COLORS = {
    "speed": "#1f77b4",
    "acceleration": "#ff7f0e",
    "turning": "#2ca02c",
    "combined": "#9467bd",
}
"""One colour per binned-diagram feature set (the behavior function)."""

_BASELINE_MARKS = {
    "speed_max": ("x", "maximum speed alone"),
    "combined_stats": ("D", "summary statistics, all functions"),
    "speed_image": ("*", "persistence image, speed"),
}


def plot_study(rows, *, ax=None, conditions=None, labels=None):
    """Grouped bars: per data condition, the best model's test error of each behavior function.

    Parameters
    ----------
    rows : list of dict
        :func:`topotrack.experiments.classifier_study.study_table`.
    ax : matplotlib Axes, default=None
    conditions : sequence of str, default=None
        Conditions to draw, in order; default all, as first seen.
    labels : dict of str to str, default=None
        Tick label per condition (default its name).

    Returns
    -------
    Axes

    Notes
    -----
    A bar is the lowest mean test error over the three models of one feature set; its
    error bar the 95 % Wilson interval over the test set. Feature sets a condition lacks
    (the tracked conditions have the speed function only) are left out. Each bar is labelled
    with its error in percent. Baselines (logistic regression on standardized features) are
    drawn as black marks at their test error, right of the bars.
    """
    rows = check_records(rows, "rows", min_size=1, keys=(
        "condition", "family", "features", "model", "error_mean", "error_wilson_low",
        "error_wilson_high"))
    ax = new_axes(ax, figsize=(10, 4.4))
    names = list(dict.fromkeys(r["condition"] for r in rows)) if conditions is None else list(
        conditions)  # fmt: skip
    unknown = set(names) - {r["condition"] for r in rows}
    if unknown:
        raise ValueError(f"conditions {sorted(unknown)} have no rows")
    labels = labels or {}
    kinds = list(FEATURE_COLORS)
    width = 0.8 / len(kinds)
    drawn = set()
    for g, name in enumerate(names):
        present = [kind for kind in kinds if any(
            r["condition"] == name and r["family"] == "bins" and r["features"] == kind
            for r in rows)]  # fmt: skip
        for k, kind in enumerate(present):
            r = min((r for r in rows if r["condition"] == name and r["family"] == "bins"
                     and r["features"] == kind), key=lambda r: r["error_mean"])  # fmt: skip
            x = g + width * (k + 0.5 - len(present) / 2) - 0.05
            mean = 100 * r["error_mean"]
            ax.text(x, 100 * r["error_wilson_high"] + 0.4, f"{mean:.1f}", ha="center",
                    va="bottom", fontsize=7)  # fmt: skip
            err = 100 * np.array([[r["error_mean"] - r["error_wilson_low"]],
                                  [r["error_wilson_high"] - r["error_mean"]]])  # fmt: skip
            ax.bar(x, mean, width=width * 0.9, color=FEATURE_COLORS[kind],
                   label=None if kind in drawn else f"binned diagrams: {kind}")  # fmt: skip
            ax.errorbar(x, mean, yerr=err, fmt="none", color="0.2", capsize=2, lw=1)
            drawn.add(kind)
        for base, (marker, text) in _BASELINE_MARKS.items():
            cand = [r for r in rows if r["condition"] == name and r["features"] == base]
            if cand:
                ax.plot(g + 0.44, 100 * cand[0]["error_mean"], marker=marker, color="k",
                        ls="none", ms=6 if marker != "*" else 9,
                        label=None if base in drawn else f"baseline: {text}")  # fmt: skip
                drawn.add(base)
    ax.errorbar([], [], yerr=[], fmt="none", color="0.2", capsize=2,
                label="95 % Wilson interval (test set)")  # fmt: skip
    ax.set_xticks(np.arange(len(names)), [labels.get(n, n) for n in names])
    ax.set_xlim(-0.55, len(names) - 0.4)
    ax.set_ylabel("held-out test error (%), best of three models")
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    return ax
