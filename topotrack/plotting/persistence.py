"""Figures of the persistence tutorial: functions, diagrams, matchings, skew, binning."""

from __future__ import annotations

import string

import matplotlib.patches as mpatches
import numpy as np
from matplotlib.colors import LogNorm

from topotrack.plotting import COLORS, axis_label, new_axes

__all__ = [
    "plot_function",
    "plot_diagram",
    "plot_matching",
    "plot_skewed",
    "plot_partition",
    "plot_stability",
    "plot_bin_image",
]


def plot_function(
    times,
    values,
    *,
    ax=None,
    label=None,
    color=None,
    critical=None,
    letters=None,
    ylabel="value",
    units="",
):
    """Draw a sampled function; optionally mark and letter its critical points.

    Parameters
    ----------
    times, values : (n,) array-like
        The function's samples (drawn linearly interpolated).
    ax : matplotlib Axes, default=None
        Where to draw; a new figure if ``None``.
    label, color : str, default=None
        Legend label and line colour.
    critical : (minima, maxima) index arrays, default=None
        Critical points to mark (e.g. from :func:`topotrack.examples.critical_points`):
        minima as triangles pointing up (births), maxima pointing down (deaths).
    letters : str, default=None
        Letters for the critical points in time order (default A, B, C, ...).
    ylabel : str, default="value"
        What the function measures, for the value axis' label.
    units : str, default=""
        The value axis' units, for its label.

    Returns
    -------
    Axes
    """
    ax = new_axes(ax)
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    (line,) = ax.plot(times, values, color=color, label=label)
    if critical is not None:
        minima, maxima = (np.asarray(c, dtype=int) for c in critical)
        order = np.sort(np.concatenate([minima, maxima]))
        letters = letters or string.ascii_uppercase
        c = line.get_color()
        ax.plot(times[minima], values[minima], "^", color=c, ms=6)
        ax.plot(times[maxima], values[maxima], "v", color=c, ms=6)
        span = np.ptp(values) or 1.0
        for k, i in enumerate(order):
            below = i in set(minima.tolist())
            ax.annotate(
                letters[k % len(letters)],
                (times[i], values[i]),
                xytext=(0, -11 if below else 5),
                textcoords="offset points",
                ha="center",
                fontsize=9,
                color=c,
            )
        ax.set_ylim(values.min() - 0.08 * span, values.max() + 0.08 * span)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(axis_label(ylabel, units))
    return ax


def _finite_range(*diagrams):
    pts = np.concatenate([np.asarray(d, dtype=float).reshape(-1, 2) for d in diagrams])
    finite = pts[np.isfinite(pts)]
    if finite.size == 0:
        return 0.0, 1.0
    lo, hi = float(finite.min()), float(finite.max())
    pad = 0.05 * (hi - lo or 1.0)
    return lo - pad, hi + pad


def plot_diagram(
    diagram, *, ax=None, label=None, color=None, marker="o", size=30, lim=None, units="", alpha=1.0
):
    """Draw a persistence diagram (birth, death) with the diagonal.

    Points at death ``inf`` are drawn on a dashed line labelled ``inf`` at the top.
    Diagonal points (zero persistence, as in augmented diagrams) are drawn like
    the others; with many of them, a smaller ``size`` helps.

    Returns
    -------
    Axes
    """
    ax = new_axes(ax)
    d = np.asarray(diagram, dtype=float).reshape(-1, 2)
    lo, hi = lim if lim is not None else _finite_range(d)
    ax.plot([lo, hi], [lo, hi], color=COLORS["diagonal"], lw=1, zorder=0)
    finite = np.isfinite(d[:, 1])
    ax.scatter(
        d[finite, 0], d[finite, 1], s=size, marker=marker, color=color, label=label, alpha=alpha
    )
    if (~finite).any():
        top = hi + 0.04 * (hi - lo)
        ax.axhline(top, color=COLORS["diagonal"], ls="--", lw=1)
        ax.scatter(
            d[~finite, 0], np.full((~finite).sum(), top), s=size, marker=marker, color=color,
            alpha=alpha,
        )  # fmt: skip
        ax.annotate("inf", (lo, top), xytext=(2, 2), textcoords="offset points", fontsize=8)
        hi = top + 0.03 * (hi - lo)
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_aspect("equal")
    ax.set_xlabel(axis_label("birth", units))
    ax.set_ylabel(axis_label("death", units))
    return ax


def plot_matching(a, b, matching, *, ax=None, color="0.3"):
    """Draw a matching between diagrams ``a`` and ``b`` as segments.

    ``matching`` has rows ``[i, j, d]`` (the convention of
    :func:`topotrack.distances.bottleneck`): ``i = -1`` or ``j = -1`` means the
    point is matched to its nearest diagonal point, drawn as its L-infinity
    projection ``((b + d) / 2, (b + d) / 2)``.

    Returns
    -------
    Axes
    """
    ax = new_axes(ax)
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    for i, j, _ in np.asarray(matching, dtype=float).reshape(-1, 3):
        i, j = int(i), int(j)
        if i < 0 and j < 0:
            continue
        p = a[i] if i >= 0 else None
        q = b[j] if j >= 0 else None
        if p is None:
            p = np.full(2, q.mean())
        if q is None:
            q = np.full(2, p.mean())
        if not (np.isfinite(p).all() and np.isfinite(q).all()):
            continue
        ax.plot([p[0], q[0]], [p[1], q[1]], color=color, lw=0.8, zorder=1)
    return ax


def plot_skewed(diagram, *, ax=None, label=None, color=None, marker="o", size=30, units=""):
    """Draw a diagram after the skew map: birth against lifetime (death - birth).

    Returns
    -------
    Axes
    """
    from topotrack.features import skew

    ax = new_axes(ax)
    s = skew(diagram)
    s = s[np.isfinite(s[:, 1])]
    ax.scatter(s[:, 0], s[:, 1], s=size, marker=marker, color=color, label=label)
    ax.axhline(0.0, color=COLORS["diagonal"], lw=1, zorder=0)
    ax.set_xlabel(axis_label("birth", units))
    ax.set_ylabel(axis_label("lifetime", units))
    return ax


def plot_partition(binner, *, ax=None, diagram=None, counts=True, units="", color=None):
    """Draw the binning partition of a fitted :class:`~topotrack.features.BinnedDiagram`.

    The grid lines are the bin edges in the (birth, lifetime) plane; the
    overflow regions (births at or below ``alpha0`` or above ``alpha1``,
    lifetimes above ``beta``) are shaded.  With ``diagram``, its skewed points
    are drawn and, if ``counts``, each non-empty cell shows its count.

    Returns
    -------
    Axes
    """
    from topotrack.features import skew

    ax = new_axes(ax)
    a0, a1, beta = binner.alpha0_, binner.alpha1_, binner.beta_
    pts = skew(diagram) if diagram is not None else np.empty((0, 2))
    pts_f = pts[np.isfinite(pts[:, 1])]
    width = a1 - a0
    x_lo = min(a0 - 0.35 * width, pts_f[:, 0].min() - 0.05 * width if len(pts_f) else np.inf)
    x_hi = max(a1 + 0.35 * width, pts_f[:, 0].max() + 0.05 * width if len(pts_f) else -np.inf)
    y_hi = max(1.3 * beta, 1.05 * pts_f[:, 1].max() if len(pts_f) else 0.0)
    shade = {"color": "0.85", "zorder": 0, "lw": 0}
    ax.add_patch(mpatches.Rectangle((x_lo, 0), a0 - x_lo, y_hi, **shade))
    ax.add_patch(mpatches.Rectangle((a1, 0), x_hi - a1, y_hi, **shade))
    ax.add_patch(
        mpatches.Rectangle((a0, beta), a1 - a0, y_hi - beta, label="overflow bins", **shade)
    )
    for x in binner.birth_edges_[1:-1]:
        ax.plot([x, x], [0, y_hi], color="0.4", lw=0.8)
    for y in binner.lifetime_edges_[1:-1]:
        ax.plot([x_lo, x_hi], [y, y], color="0.4", lw=0.8)
    if diagram is not None:
        ax.scatter(pts_f[:, 0], pts_f[:, 1], s=14, color=color, zorder=3, label="diagram points")
        if counts:
            grid = binner.transform([diagram])[0].reshape(binner.feature_shape_)
            xs = np.concatenate([[x_lo], binner.birth_edges_[1:-1], [x_hi]])
            ys = np.concatenate([binner.lifetime_edges_[:-1], [y_hi]])
            for i, j in zip(*np.nonzero(grid), strict=True):
                ax.text(
                    0.5 * (xs[j] + xs[j + 1]),
                    ys[i] + 0.75 * (ys[i + 1] - ys[i]),
                    str(grid[i, j]),
                    ha="center",
                    va="center",
                    fontsize=8,
                    color="C3",
                    zorder=4,
                )
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(0, y_hi)
    ax.grid(False)
    ax.set_xlabel(axis_label("birth", units))
    ax.set_ylabel(axis_label("lifetime", units))
    return ax


def plot_stability(table, *, ax=None, units=""):
    """Distances between the diagrams of a function and its noisy copies against ``||f - g||_inf``.

    ``table`` is the record dict of
    :func:`topotrack.experiments.stability.stability_curve`: arrays ``sup_norm``,
    ``bottleneck`` and ``wasserstein`` (one entry per noisy copy).  The line
    ``y = x`` is the bound of the stability theorem for the bottleneck distance.

    Returns
    -------
    Axes
    """
    ax = new_axes(ax)
    x = np.asarray(table["sup_norm"])
    ax.scatter(x, table["bottleneck"], s=18, label="bottleneck distance", color="C0")
    ax.scatter(
        x, table["wasserstein"], s=18, marker="s", label="2-Wasserstein distance", color="C1"
    )
    top = float(np.max(x)) * 1.05 if x.size else 1.0
    ax.plot([0, top], [0, top], color="k", lw=1, ls="--", label=r"bound $\|f-g\|_\infty$")
    ax.set_xlabel(axis_label(r"$\|f - g\|_\infty$", units))
    ax.set_ylabel(axis_label("distance between diagrams", units))
    ax.legend()
    return ax


def _edge_labels(edges):
    return ["-inf" if e == -np.inf else "inf" if e == np.inf else f"{e:.3g}" for e in edges]


def plot_bin_image(
    image, binner, *, ax=None, cmap="viridis", diverging=False, log_scale=False,
    colorbar_label="", units="", title=None, annotate=False, fmt="{:g}",
):
    """Draw values on the bin grid of a fitted binner: counts, rates, probabilities, coefficients.

    Row ``i`` of ``image`` is drawn at height ``i`` (lowest lifetimes at the
    bottom), column ``j`` at ``j`` (earliest births left); the ticks are the
    bin edges (``alpha0 ... alpha1`` across, ``0 ... beta`` up), the outer
    cells being the overflow bins.

    Parameters
    ----------
    image : (r_v, r_h) array-like or (r_v * r_h,) array-like
        One value per bin (a row of the count matrix, a model parameter).
    binner : fitted :class:`topotrack.features.BinnedDiagram`
        For the grid shape and edges.
    ax : matplotlib Axes, default=None
        Where to draw.
    cmap : str, default="viridis"
        Colour map (``"RdBu_r"`` is used when ``diverging``).
    diverging : bool, default=False
        Centre the colour scale at 0 (for logistic coefficients).
    log_scale : bool, default=False
        Logarithmic colour scale over the positive values (zeros are left
        blank): the diagonal bins of augmented diagrams hold far more points
        than the others.
    colorbar_label : str, default=""
        Label of the colour bar.
    units : str, default=""
        Units of births and lifetimes.
    title : str, default=None
        Axes title.
    annotate : bool, default=False
        Write each non-zero value in its cell, formatted with ``fmt``.
    fmt : str, default="{:g}"
        Format of the annotations.

    Returns
    -------
    Axes
    """
    ax = new_axes(ax)
    image = np.asarray(image, dtype=float).reshape(binner.feature_shape_)
    kwargs = {"cmap": cmap}
    if diverging:
        bound = float(np.max(np.abs(image))) or 1.0
        kwargs = {"cmap": "RdBu_r", "vmin": -bound, "vmax": bound}
    elif log_scale:
        positive = image[image > 0]
        if positive.size:
            kwargs["norm"] = LogNorm(vmin=positive.min(), vmax=positive.max())
            image = np.ma.masked_less_equal(image, 0)
    mesh = ax.imshow(image, origin="lower", aspect="auto", interpolation="nearest", **kwargs)
    r_v, r_h = binner.feature_shape_
    ax.set_xticks(np.arange(r_h + 1) - 0.5, _edge_labels(binner.birth_edges_), rotation=60)
    ax.set_yticks(np.arange(r_v + 1) - 0.5, _edge_labels(binner.lifetime_edges_))
    ax.tick_params(labelsize=7)
    ax.grid(False)
    ax.set_xlabel(axis_label("birth", units))
    ax.set_ylabel(axis_label("lifetime", units))
    if title is not None:
        ax.set_title(title)
    if annotate:
        for i, j in zip(*np.nonzero(np.ma.filled(image, 0)), strict=True):
            r, g, b, _ = mesh.cmap(mesh.norm(image[i, j]))
            dark = 0.299 * r + 0.587 * g + 0.114 * b < 0.5  # text colour readable on the cell
            ax.text(j, i, fmt.format(image[i, j]), ha="center", va="center", fontsize=7,
                    color="w" if dark else "k")  # fmt: skip
    colorbar = ax.figure.colorbar(mesh, ax=ax)
    colorbar.set_label(colorbar_label)
    return ax
