"""Figures of the Stone Soup scenario (notebook 06): the trackers' tracks, and their scores.

:func:`plot_scenario_tracks` draws, for one trial, what each tracker finally believes (its
final tracks' estimates) over the truth; :func:`plot_scenario_scores` the seeds each tracker
got right (our verdict, Wilson 95 % intervals) beside Stone Soup's OSPA and SIAP
completeness, over the trials of
:func:`~topotrack.experiments.stonesoup_scenario.scenario_trial`.
"""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np

from topotrack._validation import ParameterError, check_array, check_positive, check_records
from topotrack.experiments.statistics import wilson_interval

__all__ = ["plot_scenario_scores", "plot_scenario_tracks"]

_VEHICLE = ("#d62728", "#1f77b4")  # speeder red, normal driver blue


def _chain_xy(node):
    pts = []
    while node is not None:
        pts.append(node.mean[:2])
        node = node.parent
    return np.array(pts[::-1])


def plot_scenario_tracks(runs, truth_xy, *, labels=("vehicle 0", "vehicle 1"), center=None,
                         radius=70.0, axes=None):
    """One panel per tracker: its final confirmed tracks over the truth, near the junction.

    Parameters
    ----------
    runs : dict
        Tracker name -> :class:`~topotrack.experiments.stonesoup_scenario.ScenarioRun`.
    truth_xy : (2, K, 2) array
        The vehicles' positions at the scans, metres.
    labels : (2,) str
        What each vehicle is (e.g. "speeder", "normal driver").
    center : (2,) float, optional
        Centre of the view (default: the truth's position when the two are closest).
    radius : float, default=70.0
        Half-width of the view, metres; the other axis is fitted to the truth inside it
        (not to scale, so that the 3.2 m between the lanes shows).
    axes : sequence of Axes, optional
        One per tracker (default: a new 2 x 2 figure).

    Returns
    -------
    Figure
    """
    if not isinstance(runs, Mapping) or not runs:
        raise ParameterError(f"runs must be a non-empty mapping of tracker name to ScenarioRun, "
                             f"got {type(runs).__name__}")  # fmt: skip
    for name, run in runs.items():
        if not all(hasattr(run, a) for a in ("nodes", "verdict")):
            raise ParameterError(f"runs[{name!r}] must be a ScenarioRun (from scenario_trial), "
                                 f"got {type(run).__name__}")  # fmt: skip
    truth_xy = check_array(truth_xy, "truth_xy", allow_nan=True)
    if truth_xy.ndim != 3 or truth_xy.shape[0] < 2 or truth_xy.shape[1] < 1 or \
            truth_xy.shape[2] != 2:
        raise ParameterError(f"truth_xy must have shape (n >= 2, K >= 1, 2) (the vehicles' "
                             f"positions at the scans), got shape {truth_xy.shape}")
    if isinstance(labels, (str, bytes)) or not hasattr(labels, "__len__") or \
            len(labels) < truth_xy.shape[0]:
        raise ParameterError(f"labels must name each of the {truth_xy.shape[0]} vehicles, got "
                             f"{labels!r:.80}")  # fmt: skip
    radius = check_positive(radius, "radius")
    names = list(runs)
    if axes is None:
        fig, axes = plt.subplots(2, 2, figsize=(10.0, 6.4), sharex=True, sharey=True)
        axes = axes.ravel()
    fig = axes[0].figure
    if center is None:
        k = int(np.nanargmin(np.linalg.norm(truth_xy[0] - truth_xy[1], axis=1)))
        center = truth_xy[:, k].mean(axis=0)
    near = truth_xy[np.all(np.abs(truth_xy - center) <= radius, axis=-1)]
    span = np.ptp(near, axis=0) if near.size else np.full(2, 2 * radius)
    wide = int(np.argmax(span))  # the axis the roads run along
    box = np.empty((2, 2))
    box[wide] = center[wide] - radius, center[wide] + radius
    lo, hi = near[:, 1 - wide].min(), near[:, 1 - wide].max()
    box[1 - wide] = lo - max(6.0, 0.15 * (hi - lo)), hi + max(6.0, 0.15 * (hi - lo))
    palette = [_VEHICLE[0] if "speed" in str(label) else _VEHICLE[1] for label in labels]
    for ax, name in zip(axes, names, strict=False):
        run = runs[name]
        for v in range(truth_xy.shape[0]):
            ax.plot(truth_xy[v, :, 0], truth_xy[v, :, 1], color=palette[v], lw=6, alpha=0.22,
                    label=f"truth: {labels[v]}")
        held = {h: v for v, h in enumerate(run.verdict.before) if h is not None}
        for node in run.nodes:
            xy = _chain_xy(node)
            v = held.get(node.track_id)
            color = "0.45" if v is None else palette[v]
            what = "other track" if v is None else f"track holding {labels[v]} before the stop"
            ax.plot(xy[:, 0], xy[:, 1], color=color, lw=1.2, label=what)
        ax.set_xlim(*box[0])
        ax.set_ylim(*box[1])
        ax.set_title(f"{name}: {run.verdict.verdict}")
        ax.set_xlabel("east (m)")
        ax.set_ylabel("north (m)")
    handles, texts = [], []
    for ax in axes[: len(names)]:
        for h, t in zip(*ax.get_legend_handles_labels(), strict=True):
            if t not in texts:
                handles.append(h)
                texts.append(t)
    fig.legend(handles, texts, loc="lower center", ncol=2, bbox_to_anchor=(0.5, -0.02))
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    return fig


def plot_scenario_scores(records, *, trackers=None, axes=None):
    """Seeds right (Wilson 95 %), mean OSPA (m) and SIAP completeness, per tracker.

    ``records`` are :func:`~topotrack.experiments.stonesoup_scenario.scenario_trial`'s
    (``tracker``, ``correct``, ``ospa``, ``siap_c``). Returns the figure.
    """
    records = check_records(records, "records", min_size=1,
                            keys=("tracker", "correct", "ospa", "siap_c"))
    trackers = list(dict.fromkeys(r["tracker"] for r in records)) if trackers is None \
        else list(trackers)
    if axes is None:
        fig, axes = plt.subplots(1, 3, figsize=(11.0, 3.8), sharey=True)
    fig = axes[0].figure
    y = np.arange(len(trackers))[::-1]
    colors = ["#7f7f7f", "#2ca02c", "#9467bd", "#ff7f0e"]
    for i, name in enumerate(trackers):
        rs = [r for r in records if r["tracker"] == name]
        n = len(rs)
        rate = sum(bool(r["correct"]) for r in rs) / n
        lo, hi = wilson_interval(rate, n)
        c = colors[i % len(colors)]
        axes[0].errorbar(rate, y[i], xerr=[[rate - lo], [hi - rate]], fmt="o", color=c,
                         capsize=3)
        axes[0].annotate(f"{round(rate * n)}/{n}", (rate, y[i]), textcoords="offset points",
                         xytext=(0, 7), ha="center", fontsize=8)
        ospa = np.array([r["ospa"] for r in rs])
        axes[1].barh(y[i], ospa.mean(), color=c, alpha=0.8)
        axes[1].errorbar(ospa.mean(), y[i], xerr=ospa.std(ddof=1) if n > 1 else 0, fmt="none",
                         color="k", capsize=3)
        comp = np.array([r["siap_c"] for r in rs])
        axes[2].barh(y[i], comp.mean(), color=c, alpha=0.8)
    axes[0].set_yticks(y, trackers)
    axes[0].set_xlim(0, 1.05)
    axes[0].set_xlabel("seeds right (our verdict)\ndot: rate, bar: Wilson 95 % interval")
    axes[1].set_xlabel("OSPA (m), c = 10 m, p = 1\nbar: mean over seeds, line: +-1 s.d.")
    axes[2].set_xlim(0, 1.0)
    axes[2].set_xlabel("SIAP completeness\n(mean over seeds)")
    for ax in axes:
        ax.grid(axis="y", visible=False)
    fig.tight_layout()
    return fig
