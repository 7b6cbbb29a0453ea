"""Figures of the Monte Carlo study: fig26, the paired difference, the parameter sweeps.

Every helper reads the plain rows of :mod:`topotrack.experiments.statistics`
(:func:`~topotrack.experiments.statistics.summarize_trials`,
:func:`~topotrack.experiments.statistics.paired_comparison`,
:func:`~topotrack.experiments.statistics.threshold_crossing`), takes
``ax=None`` (a new figure if ``None``) and returns the axes; none changes
global style.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from topotrack._validation import (
    ParameterError,
    check_bool,
    check_instance,
    check_integer,
    check_real,
    check_records,
)
from topotrack.plotting import axis_label, new_axes

__all__ = [
    "TRACKER_COLORS",
    "TRACKER_LABELS",
    "plot_fig26",
    "plot_paired_difference",
    "observation_figure",
    "plot_success_rates",
    "sweeps_figure",
]

TRACKER_COLORS = {"kinematic": "0.35", "behavior": "#d62728", "behavior-summary": "#1f77b4",
                  "behavior-samples": "#2ca02c", "oracle": "#9467bd"}
"""Colour of each tracker variant (others cycle through matplotlib's defaults)."""

TRACKER_LABELS = {
    "kinematic": "without topology (kinematic MHT)",
    "behavior": "with topology (behavior LLR)",
    "behavior-summary": "mean/max speed features",
    "behavior-samples": "speed samples as features",
    "oracle": "oracle: true labels at green (ceiling)",
}
"""Legend label of each tracker variant (others are shown by name)."""

_MICRORADIAN = 1e6


def _check_key(x):
    if not isinstance(x, str) or not x:
        raise ParameterError(f"x must be the name of the swept key (a non-empty str), got "
                             f"{type(x).__name__} {x!r}")  # fmt: skip
    return x


def _x_label(x, x_scale):
    if x == "sigma_angle" and x_scale == _MICRORADIAN:
        return axis_label("angular measurement noise $\\sigma_\\theta$", "µrad")
    return x if x_scale == 1 else f"{x} (x {x_scale:g})"


def plot_success_rates(
    summary, *, x="sigma_angle", x_scale=None, xlabel=None, trackers=None, crossings=None,
    log_x=False, dodge=0.0, ax=None, title=None, legend_title=None,
):
    """Success rate against a swept parameter, one line per tracker, Wilson error bars.

    Parameters
    ----------
    summary : list of dict
        From :func:`~topotrack.experiments.statistics.summarize_trials` with
        ``by=x``.
    x : str, default="sigma_angle"
        The swept key.
    x_scale : float, default=None
        Multiplies ``x`` for the axis; ``None``: :math:`10^6` for
        ``sigma_angle`` (radians to microradians), else 1.
    xlabel : str, default=None
        Axis label; a default is made from ``x``.
    trackers : sequence of str, default=None
        Which trackers, in legend order (default: all, first seen first).
    crossings : list of dict, default=None
        From :func:`~topotrack.experiments.statistics.threshold_crossing`:
        a dashed line at each finite crossing, its interval shaded, the
        threshold drawn dotted.
    log_x : bool, default=False
        Logarithmic x axis, ticks labelled at the levels.
    dodge : float, default=0.0
        Shift the trackers sideways by this fraction (of a decade on a log
        axis, of the x range otherwise) so their error bars do not overlap;
        the ticks stay at the true levels.
    ax : matplotlib Axes, default=None
    title : str, default=None
    legend_title : str, default=None
        Heading of the legend (e.g. what the error bars are).

    The legend has a white background, so lines it covers do not cross its text.

    Returns
    -------
    Axes

    Examples
    --------
    >>> rows = [{"sigma_angle": s, "tracker": t, "success_rate": r, "success_low": r - 0.1,
    ...          "success_high": min(r + 0.1, 1.0)}
    ...         for t, rates in (("kinematic", (0.9, 0.5)), ("behavior", (1.0, 0.9)))
    ...         for s, r in zip((1e-4, 5e-4), rates)]
    >>> ax = plot_success_rates(rows)
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['without topology (kinematic MHT)', 'with topology (behavior LLR)']
    >>> [float(v) for v in ax.lines[0].get_xdata()]
    [100.0, 500.0]
    """
    log_x = check_bool(log_x, "log_x")
    summary = check_records(summary, "summary", min_size=1, keys=(
        "tracker", _check_key(x), "success_rate", "success_low", "success_high"))
    dodge = check_real(dodge, "dodge", minimum=-1.0, maximum=1.0)
    if crossings:
        crossings = check_records(crossings, "crossings", keys=(
            "tracker", "threshold", "crossing", "crossing_low", "crossing_high"))
    ax = new_axes(ax)
    if x_scale is None:
        x_scale = _MICRORADIAN if x == "sigma_angle" else 1.0
    if trackers is None:
        trackers = list(dict.fromkeys(r["tracker"] for r in summary))
    levels = np.unique([float(r[x]) * x_scale for r in summary])
    span = float(np.ptp(levels)) or 1.0
    for i, tracker in enumerate(trackers):
        rows = sorted((r for r in summary if r["tracker"] == tracker), key=lambda r: r[x])
        if not rows:
            raise ValueError(f"trackers names {tracker!r}, which summary does not hold")
        xs = np.array([r[x] for r in rows], dtype=float) * x_scale
        shift = dodge * (i - (len(trackers) - 1) / 2)
        xs = xs * 10.0**shift if log_x else xs + shift * span
        rate = np.array([r["success_rate"] for r in rows])
        err = np.array([[r["success_rate"] - r["success_low"] for r in rows],
                        [r["success_high"] - r["success_rate"] for r in rows]])
        ax.errorbar(
            xs, rate, yerr=err, marker="o", capsize=3, color=TRACKER_COLORS.get(tracker),
            label=TRACKER_LABELS.get(tracker, tracker),
        )
    if crossings:
        threshold = crossings[0]["threshold"]
        ax.axhline(threshold, color="0.5", linestyle=":", linewidth=1,
                   label=f"{threshold:.0%} success")
        for c in crossings:
            if c["tracker"] not in trackers or not math.isfinite(c["crossing"]):
                continue
            color = TRACKER_COLORS.get(c["tracker"])
            name = TRACKER_LABELS.get(c["tracker"], c["tracker"]).split(" (")[0]
            ax.axvline(c["crossing"] * x_scale, color=color, linestyle="--", linewidth=1,
                       label=f"{name}: falls below {threshold:.0%}")
            low, high = c["crossing_low"], c["crossing_high"]
            if math.isfinite(low) and math.isfinite(high):
                ax.axvspan(low * x_scale, high * x_scale, color=color or "0.5", alpha=0.12,
                           label=f"{name}: 95% bootstrap interval")
    if log_x:
        ax.set_xscale("log")
        ax.set_xticks(levels, [f"{v:g}" for v in levels])
        ax.minorticks_off()
    ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel(xlabel or _x_label(x, x_scale))
    ax.set_ylabel("correct association through the intersection")
    ax.legend(loc="lower left", fontsize=7, title=legend_title, title_fontsize=7, frameon=True,
              facecolor="white", edgecolor="none", framealpha=0.9)
    if title:
        ax.set_title(title)
    return ax


def sweeps_figure(panels, *, sigma_urad, n_trials, dodge=0.03):
    """The sweeps beyond the paper (mc_sweeps): success rate against each swept parameter.

    One panel per entry of ``panels``, all titled the same way (``"<what>, <sigma> µrad,
    <n> trials per level"``), the trackers dodged sideways by ``dodge`` of the panel's x
    range so that their markers and bars do not overlap, the legend naming the bars.

    Parameters
    ----------
    panels : sequence of (str, str, str, list of dict)
        ``(what, x, xlabel, summary)``: the panel's name (``"clutter density"``), the swept
        key, the axis label, and :func:`~topotrack.experiments.statistics.summarize_trials`
        of that sweep ``by=x``.
    sigma_urad : float
        The sweeps' angular noise, microradians.
    n_trials : int
        Trials per level.
    dodge : float, default=0.03

    Returns
    -------
    Figure

    Examples
    --------
    >>> rows = [{"v_ref": v, "tracker": t, "success_rate": 0.8, "success_low": 0.6,
    ...          "success_high": 0.9} for v in (1.0, 3.0) for t in ("kinematic", "behavior")]
    >>> fig = sweeps_figure([("detection curve", "v_ref", "v0 (m/s)", rows)], sigma_urad=300,
    ...                     n_trials=40)
    >>> fig.axes[0].get_title()
    'detection curve, 300 µrad, 40 trials per level'
    """
    rule = "a non-empty list of (what, x, xlabel, summary) tuples"
    check_instance(panels, "panels", (list, tuple), rule)
    bad = [k for k, p in enumerate(panels) if not (isinstance(p, (list, tuple)) and len(p) == 4)]
    if not panels or bad:
        got = "an empty list" if not panels else f"{type(panels[bad[0]]).__name__} at {bad[0]}"
        raise ParameterError(f"panels must be {rule}, got {got}")
    sigma_urad = check_real(sigma_urad, "sigma_urad", minimum=0.0)
    n_trials = check_integer(n_trials, "n_trials", minimum=1)
    fig, axes = plt.subplots(1, len(panels), figsize=(6.0 * len(panels), 4.2), squeeze=False)
    for ax, (what, x, xlabel, summary) in zip(axes[0], panels, strict=True):
        plot_success_rates(summary, x=x, ax=ax, dodge=dodge, xlabel=xlabel,
                           title=f"{what}, {sigma_urad:g} µrad, {n_trials} trials per level",
                           legend_title="bars: 95% Wilson intervals")  # fmt: skip
    return fig


def plot_fig26(summary, *, crossings=None, n_trials=None, ax=None):
    """The paper's fig26: association success against angular noise, with and without topology.

    :func:`plot_success_rates` over ``sigma_angle`` in microradians on a log
    axis (the levels are spaced geometrically), the trackers dodged apart;
    ``n_trials`` goes into the title when given.

    Examples
    --------
    >>> rows = [{"sigma_angle": 1e-4, "tracker": "kinematic", "success_rate": 1.0,
    ...          "success_low": 0.8, "success_high": 1.0}]
    >>> plot_fig26(rows, n_trials=20).get_title()
    'Monte Carlo association performance (20 trials per level, 95% Wilson intervals)'
    """
    ax = plot_success_rates(summary, x="sigma_angle", crossings=crossings, log_x=True,
                            dodge=0.01, ax=ax)
    what = f"{n_trials} trials per level, " if n_trials else ""
    ax.set_title(f"Monte Carlo association performance ({what}95% Wilson intervals)")
    return ax


def plot_paired_difference(
    paired, *, x="sigma_angle", x_scale=None, xlabel=None, log_x=False, ax=None, annotate=True,
    title=None,
):
    """Paired difference of success rates (treatment minus baseline) with Newcombe intervals.

    Each point is :math:`(c - b)/n` at one level, where :math:`c` (:math:`b`)
    counts the trials only the treatment (only the baseline) got right; the
    bars are Newcombe's paired 95% interval and, with ``annotate``, the
    McNemar exact p-value is written above each point.

    Parameters
    ----------
    paired : list of dict
        From :func:`~topotrack.experiments.statistics.paired_comparison`.
    x, x_scale, xlabel, log_x, ax, title
        As in :func:`plot_success_rates`.
    annotate : bool, default=True
        Write the p-values.

    Returns
    -------
    Axes

    Examples
    --------
    >>> rows = [{"sigma_angle": 3e-4, "difference": 0.2, "difference_low": 0.05,
    ...          "difference_high": 0.35, "mcnemar_p": 0.004}]
    >>> [t.get_text() for t in plot_paired_difference(rows).texts]
    ['p=0.004']
    """
    log_x, annotate = check_bool(log_x, "log_x"), check_bool(annotate, "annotate")
    paired = check_records(paired, "paired", min_size=1, keys=(
        _check_key(x), "difference", "difference_low", "difference_high",
        *(("mcnemar_p",) if annotate else ())))
    ax = new_axes(ax)
    if x_scale is None:
        x_scale = _MICRORADIAN if x == "sigma_angle" else 1.0
    rows = sorted(paired, key=lambda r: r[x])
    xs = np.array([r[x] for r in rows], dtype=float) * x_scale
    diff = np.array([r["difference"] for r in rows])
    err = np.array([[r["difference"] - r["difference_low"] for r in rows],
                    [r["difference_high"] - r["difference"] for r in rows]])
    ax.axhline(0.0, color="0.5", linewidth=1)
    ax.errorbar(xs, diff, yerr=err, marker="s", capsize=3, color=TRACKER_COLORS["behavior"],
                linestyle="-", label="paired difference, Newcombe 95% interval")
    if annotate:
        for xi, r in zip(xs, rows, strict=True):
            ax.annotate(f"p={r['mcnemar_p']:.2g}", (xi, r["difference_high"]),
                        textcoords="offset points", xytext=(0, 4), ha="center", fontsize=8)
        low, high = ax.get_ylim()
        ax.set_ylim(low, high + 0.08 * (high - low))  # room for the labels
    if log_x:
        ax.set_xscale("log")
        ax.set_xticks(xs, [f"{v:g}" for v in xs])
        ax.minorticks_off()
    ax.set_xlabel(xlabel or _x_label(x, x_scale))
    ax.set_ylabel("success with topology minus without")
    if annotate:  # an empty handle whose label explains the numbers
        ax.plot([], [], " ", label="p: McNemar's exact test, two-sided, uncorrected")
    ax.legend(loc="upper left", fontsize=7)
    if title:
        ax.set_title(title)
    return ax


def observation_figure(summary, *, n_trials, trackers=("kinematic", "behavior", "oracle"),
                       evidence=True):
    """Success against the observation time before green, one panel per noise level.

    ``summary`` are :func:`~topotrack.experiments.observation_time.observation_summary` rows:
    per noise level a panel of :func:`plot_success_rates` over ``lead_time`` (seconds tracked
    before green), one line per tracker with Wilson bars, the oracle term the ceiling; with
    ``evidence`` (and the rows' ``learned_*`` / ``evidence_*`` columns) a last panel with the
    behavior evidence per intersection: what the term learns of the labels before green and
    what the windows after green give with the labels known (median, quartile bars). The
    trackers' legend is the figure's, under the success panels; the evidence panel has its
    own under it.

    Returns the figure.

    Examples
    --------
    >>> rows = [{"lead_time": t, "sigma_angle": 5.5e-4, "n_trials": 10, "observed_median": t,
    ...          **{f"{k}_{c}": v for k in ("kinematic", "behavior", "oracle")
    ...             for c, v in (("rate", 0.8), ("low", 0.5), ("high", 0.95))}}
    ...         for t in (25.0, 60.0)]
    >>> len(observation_figure(rows, n_trials=10).axes)
    1
    """
    from topotrack.experiments.intersection_trial import check_trackers

    trackers = check_trackers(trackers)
    n_trials = check_integer(n_trials, "n_trials", minimum=1)
    evidence = check_bool(evidence, "evidence")
    summary = check_records(summary, "summary", min_size=1, keys=(
        "lead_time", "sigma_angle", *(f"{t}_{c}" for t in trackers
                                      for c in ("rate", "low", "high"))))
    sigmas = sorted({r["sigma_angle"] for r in summary})
    leads = sorted({r["lead_time"] for r in summary})
    with_ev = evidence and all("learned_median" in r for r in summary)
    n_panels = len(sigmas) + with_ev
    fig, axes = plt.subplots(1, n_panels, figsize=(4.6 * n_panels, 4.6), squeeze=False)
    axes = axes[0]
    xlabel = axis_label("observation time before green (lead time)", "s")
    for ax, sigma in zip(axes, sigmas, strict=False):
        rows = [{"lead_time": r["lead_time"], "tracker": t, "success_rate": r[f"{t}_rate"],
                 "success_low": r[f"{t}_low"], "success_high": r[f"{t}_high"]}
                for r in summary if r["sigma_angle"] == sigma for t in trackers]
        plot_success_rates(rows, x="lead_time", trackers=list(trackers), dodge=0.02, ax=ax,
                           xlabel=xlabel,
                           title=f"{_MICRORADIAN * sigma:.0f} µrad, {n_trials} paired trials "
                                 "per point")
        ax.get_legend().remove()
        ax.set_xticks(leads, [f"{v:g}" for v in leads])
        low = min(r[f"{t}_low"] for r in summary for t in trackers)
        ax.set_ylim(max(0.0, np.floor(10 * low) / 10 - 0.05), 1.03)
    handles, labels = axes[0].get_legend_handles_labels()
    share = len(sigmas) / n_panels  # the success panels' part of the width
    fig.legend(handles, labels, loc="upper center", ncol=len(trackers), fontsize=8,
               frameon=False, title="success rate; bars: 95% Wilson intervals",
               title_fontsize=8, bbox_to_anchor=(share / 2, 0.13))
    if with_ev:
        ax = axes[-1]
        markers = ("o", "s", "^", "D")
        n_series = 2 * len(sigmas)
        for i, sigma in enumerate(sigmas):
            rows = sorted((r for r in summary if r["sigma_angle"] == sigma),
                          key=lambda r: r["lead_time"])
            for j, (name, style, label) in enumerate((("learned", "-", "learned before green"),
                                                      ("evidence", "--", "labels known"))):
                shift = 0.9 * (2 * i + j - (n_series - 1) / 2)
                xs = np.array([r["lead_time"] for r in rows]) + shift
                med = np.array([r[f"{name}_median"] for r in rows])
                err = np.array([med - [r[f"{name}_q25"] for r in rows],
                                np.array([r[f"{name}_q75"] for r in rows]) - med])
                ax.errorbar(xs, med, yerr=err, marker=markers[i % 4], linestyle=style,
                            capsize=3, color=TRACKER_COLORS["behavior"] if name == "learned"
                            else TRACKER_COLORS["oracle"],
                            label=f"{label}, {_MICRORADIAN * sigma:.0f} µrad")
        ax.set_xticks(leads, [f"{v:g}" for v in leads])
        ax.axhline(0.0, color="0.5", linewidth=1)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(axis_label("right over swapped pairing", "nats per intersection"))
        ax.set_title("behavior evidence, held-out scenarios")
        h, lab = ax.get_legend_handles_labels()
        fig.legend(h, lab, loc="upper center", ncol=2, fontsize=8, frameon=False,
                   title="evidence: median; bars: quartiles", title_fontsize=8,
                   bbox_to_anchor=(share + (1 - share) / 2, 0.13))
    fig.tight_layout(rect=(0.0, 0.13, 1.0, 1.0))
    return fig
