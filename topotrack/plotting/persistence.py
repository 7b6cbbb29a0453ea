"""Figures of the persistence tutorial: functions, diagrams, matchings, skew, binning."""

from __future__ import annotations

import string

import matplotlib.patches as mpatches
import numpy as np

from topotrack.plotting import COLORS, new_axes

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
    ax.set_ylabel(f"{ylabel} ({units})" if units else ylabel)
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
    diagram, *, ax=None, label=None, color=None, marker="o", size=30, lim=None, units=""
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
    ax.scatter(d[finite, 0], d[finite, 1], s=size, marker=marker, color=color, label=label)
    if (~finite).any():
        top = hi + 0.04 * (hi - lo)
        ax.axhline(top, color=COLORS["diagonal"], ls="--", lw=1)
        ax.scatter(d[~finite, 0], np.full((~finite).sum(), top), s=size, marker=marker, color=color)
        ax.annotate("inf", (lo, top), xytext=(2, 2), textcoords="offset points", fontsize=8)
        hi = top + 0.03 * (hi - lo)
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_aspect("equal")
    suffix = f" ({units})" if units else ""
    ax.set_xlabel(f"birth{suffix}")
    ax.set_ylabel(f"death{suffix}")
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
    suffix = f" ({units})" if units else ""
    ax.set_xlabel(f"birth{suffix}")
    ax.set_ylabel(f"lifetime{suffix}")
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
    suffix = f" ({units})" if units else ""
    ax.set_xlabel(f"birth{suffix}")
    ax.set_ylabel(f"lifetime{suffix}")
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
    suffix = f" ({units})" if units else ""
    ax.set_xlabel(rf"$\|f - g\|_\infty${suffix}")
    ax.set_ylabel(f"distance between diagrams{suffix}")
    ax.legend()
    return ax


def plot_bin_image(image, *, ax=None, annotate=True, cmap="Greys", label="count", fmt="{:d}"):
    """Draw an ``(r_v, r_h)`` bin grid (counts, rates, weights) as an image.

    Row 0 (shortest lifetimes) is at the bottom, as in :func:`plot_partition`;
    the outer columns and the top row are the overflow bins.

    Parameters
    ----------
    image : (r_v, r_h) array-like
        One value per bin, e.g. ``BinnedDiagram.to_images(X)[0]``.
    annotate : bool, default=True
        Write each non-zero value in its cell with ``fmt``.
    label : str, default="count"
        Colorbar label.

    Returns
    -------
    Axes
    """
    ax = new_axes(ax)
    image = np.asarray(image)
    r_v, r_h = image.shape
    im = ax.imshow(image, origin="lower", cmap=cmap, aspect="auto")
    ax.figure.colorbar(im, ax=ax, label=label)
    if annotate:
        top = image.max() if image.size else 0
        for i, j in zip(*np.nonzero(image), strict=True):
            value = image[i, j].item()
            dark = top and value > 0.6 * top
            ax.text(
                j,
                i,
                fmt.format(value),
                ha="center",
                va="center",
                fontsize=8,
                color="w" if dark else "k",
            )
    ax.set_xticks(range(r_h))
    ax.set_yticks(range(r_v))
    ax.set_xlabel("birth bin (0 and last: overflow)")
    ax.set_ylabel("lifetime bin (last: overflow)")
    ax.grid(False)
    return ax
