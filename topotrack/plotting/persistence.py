"""Figures of the persistence tutorial: functions, diagrams, matchings, skew, binning."""

from __future__ import annotations

import string

import matplotlib.patches as mpatches
import matplotlib.pyplot as plt
import matplotlib.ticker as mticker
import numpy as np
from matplotlib.colors import LogNorm

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_positive,
    check_record,
)
from topotrack.distances import check_matching
from topotrack.experiments.stability import NoisyCopy
from topotrack.features import check_diagram
from topotrack.plotting import COLORS, axis_label, new_axes

__all__ = [
    "plot_function",
    "plot_diagram",
    "plot_matching",
    "plot_matched_diagrams",
    "noise_figure",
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
        minima as triangles pointing up (births), maxima pointing down (deaths),
        each kind with its legend entry.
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
    times = check_array(times, "times", ndim=1, min_size=1)
    values = check_array(values, "values", shape=times.shape)
    ax = new_axes(ax)
    (line,) = ax.plot(times, values, color=color, label=label)
    if critical is not None:
        minima, maxima = (np.asarray(c, dtype=int) for c in critical)
        order = np.sort(np.concatenate([minima, maxima]))
        letters = letters or string.ascii_uppercase
        c = line.get_color()
        ax.plot(times[minima], values[minima], "^", color=c, ms=6,
                label="local minimum (a birth)")  # fmt: skip
        ax.plot(times[maxima], values[maxima], "v", color=c, ms=6,
                label="local maximum (a death)")  # fmt: skip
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
    check_positive(size, "size")
    d = check_diagram(diagram)
    ax = new_axes(ax)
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


def plot_matching(a, b, matching, *, ax=None, color="#9467bd", label=None, lw=1.2, zorder=4):
    """Draw a matching between diagrams ``a`` and ``b`` as segments, above the dots.

    ``matching`` has rows ``[i, j, d]`` (the convention of
    :func:`topotrack.distances.bottleneck`): ``i = -1`` or ``j = -1`` means the
    point is matched to its nearest diagonal point, drawn as its L-infinity
    projection ``((b + d) / 2, (b + d) / 2)``.

    Parameters
    ----------
    a, b : (n, 2), (m, 2) array-like
        The diagrams.
    matching : (K, 3) array-like
        Rows ``[i, j, d]``.
    ax : matplotlib Axes, default=None
        Where to draw.
    color : str, default="#9467bd"
        Segment colour (a purple no class of the tutorial uses).
    label : str, default=None
        Legend label (given to the first segment only).
    lw : float, default=1.2
        Segment width.
    zorder : float, default=4
        Drawing order; the default puts the segments above scatter dots (zorder 1),
        so short segments stay visible.

    Returns
    -------
    Axes
    """
    a, b = check_diagram(a, name="a"), check_diagram(b, name="b")
    matching = check_matching(matching, len(a), len(b))
    ax = new_axes(ax)
    for i, j, _ in matching:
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
        ax.plot([p[0], q[0]], [p[1], q[1]], color=color, lw=lw, zorder=zorder,
                solid_capstyle="round", label=label)  # fmt: skip
        label = None
    return ax


def plot_matched_diagrams(
    a, b, matching, *, ax=None, colors=("k", "C3"), labels=("$D_0(f)$", "$D_0(g)$"), lim=None,
    units="", zoom=None, matching_label="optimal matching",
):
    """Two diagrams and their optimal matching, the matching drawn above the dots.

    ``a`` is drawn as open rings, ``b`` as small dots, and each matched pair
    (or a dot and its diagonal projection) as a segment on top, so that even
    short segments can be seen.  With ``zoom``, an inset magnifies a region
    where the matching is dense (a box on the main axes shows where).

    Parameters
    ----------
    a, b : (n, 2), (m, 2) array-like
        The diagrams, e.g. of a function and of its noisy copy.
    matching : (K, 3) array-like
        Rows ``[i, j, d]`` as :func:`topotrack.distances.bottleneck` returns them.
    ax : matplotlib Axes, default=None
        Where to draw.
    colors, labels : (str, str)
        Colours and legend labels of ``a`` and ``b``.
    lim : (float, float), default=None
        Axis range of both axes.
    units : str, default=""
        Units of births and deaths.
    zoom : (float, float, float, float), default=None
        ``(x0, x1, y0, y1)`` of the region the inset magnifies.
    matching_label : str, default="optimal matching"
        Legend label of the segments.

    Returns
    -------
    Axes
        The main axes (the inset, if any, is ``ax.child_axes[0]``).
    """
    a, b = check_diagram(a, name="a"), check_diagram(b, name="b")
    check_matching(matching, len(a), len(b))
    for pair, what in ((colors, "colors"), (labels, "labels")):
        if not (isinstance(pair, (tuple, list)) and len(pair) == 2):
            raise ParameterError(f"{what} must be a pair (for a, for b), got {pair!r}"[:200])
    ax = new_axes(ax)

    def draw(target, ring, dot):
        plot_diagram(b, ax=target, color=colors[1], size=dot, label=labels[1], lim=lim,
                     units=units)  # fmt: skip
        plot_diagram(a, ax=target, color="none", size=ring, label=labels[0], lim=lim, units=units)
        target.collections[-1].set_edgecolor(colors[0])
        target.collections[-1].set_linewidth(1.3)
        plot_matching(a, b, matching, ax=target, label=matching_label)

    draw(ax, 70, 12)
    if zoom is not None:
        x0, x1, y0, y1 = zoom
        inset = ax.inset_axes([0.42, 0.08, 0.5, 0.5])
        draw(inset, 110, 18)
        inset.set_xlim(x0, x1)
        inset.set_ylim(y0, y1)
        inset.set_xlabel("")
        inset.set_ylabel("")
        inset.tick_params(labelsize=7)
        ax.indicate_inset_zoom(inset, edgecolor="0.3")
    return ax


def noise_figure(times, values, copy, *, units="", ylabel="value", lim=None, zoom=None,
                 colors=None):
    """The tutorial's figure ``noise``: a function, a noisy copy, their diagrams and matching.

    Left, :math:`f` (``values``) and :math:`g` (``copy.noisy``) against ``times``; right,
    :math:`D_0(f)` as rings and :math:`D_0(g)` as dots with the optimal bottleneck matching
    on top (:func:`plot_matched_diagrams`), titled with both sides of the stability theorem,
    :math:`d_B \\le \\lVert f - g \\rVert_\\infty`, and the noise.

    Parameters
    ----------
    times, values : (n,) array-like
        The function.
    copy : NoisyCopy
        From :func:`topotrack.experiments.stability.noisy_copy`.
    units, ylabel : str
        Units and name of the values (``"MPH"``, ``"speed"``).
    lim, zoom
        As in :func:`plot_matched_diagrams`.
    colors : (str, str), default=None
        Of :math:`f` and :math:`g`; default ``COLORS["clean"]``, ``COLORS["noisy"]``.

    Returns
    -------
    Figure
    """
    if not isinstance(copy, NoisyCopy):
        raise ParameterError(f"copy must be a NoisyCopy (from "
                             f"topotrack.experiments.stability.noisy_copy), got "
                             f"{type(copy).__name__}")  # fmt: skip
    clean, noisy = colors or (COLORS["clean"], COLORS["noisy"])
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(11, 4.6),
                                   gridspec_kw={"width_ratios": [1.4, 1]})  # fmt: skip
    plot_function(times, copy.noisy, ax=ax0, color=noisy, label="noisy copy $g$")
    plot_function(times, values, ax=ax0, color=clean, label="function $f$", ylabel=ylabel,
                  units=units)  # fmt: skip
    ax0.legend(loc="lower center")
    ax0.set_title(f"noise: Gaussian, σ = {copy.noise:g} {units}".rstrip())
    plot_matched_diagrams(copy.diagram, copy.noisy_diagram, copy.matching, ax=ax1, lim=lim,
                          units=units, colors=(clean, noisy), zoom=zoom)  # fmt: skip
    ax1.legend(loc="upper left", bbox_to_anchor=(0.0, 0.8))
    unit = f" {units}" if units else ""
    ax1.set_title(f"bottleneck $d_B$ = {copy.bottleneck:.2f}{unit} ≤ ‖f − g‖∞ = "
                  f"{copy.sup_norm:.2f}{unit}")
    return fig


def plot_skewed(diagram, *, ax=None, label=None, color=None, marker="o", size=30, units=""):
    """Draw a diagram after the skew map: birth against lifetime (death - birth).

    Returns
    -------
    Axes
    """
    from topotrack.features import skew

    check_positive(size, "size")
    s = skew(diagram)
    ax = new_axes(ax)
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
    lifetimes above ``beta``) are hatched.  With ``diagram``, its skewed points
    are drawn and, if ``counts``, each non-empty cell shows its count.  When
    the points reach far above ``beta``, the lifetime axis is linear up to
    ``beta`` and logarithmic above it.

    Returns
    -------
    Axes
    """
    counts = check_bool(counts, "counts")
    from topotrack.features import skew

    binner = check_binner(binner)
    if diagram is not None:
        diagram = check_diagram(diagram)
    ax = new_axes(ax)
    a0, a1, beta = binner.alpha0_, binner.alpha1_, binner.beta_
    pts = skew(diagram) if diagram is not None else np.empty((0, 2))
    pts_f = pts[np.isfinite(pts[:, 1])]
    width = a1 - a0
    x_lo = min(a0 - 0.35 * width, pts_f[:, 0].min() - 0.05 * width if len(pts_f) else np.inf)
    x_hi = max(a1 + 0.35 * width, pts_f[:, 0].max() + 0.05 * width if len(pts_f) else -np.inf)
    y_hi = max(1.3 * beta, 1.05 * pts_f[:, 1].max() if len(pts_f) else 0.0)
    shade = {"facecolor": "0.93", "edgecolor": "0.78", "hatch": "//", "zorder": 0, "lw": 0}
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
    if y_hi > 2 * beta:
        # Linear up to beta (the binned range), logarithmic above: the long-lived
        # pairs stay in view without squeezing the bins into a strip.
        ax.set_yscale("symlog", linthresh=beta, linscale=2.0)
        ax.set_ylim(0, y_hi)
        ticks = [t for t in (0, beta / 2, beta, 2 * beta, 5 * beta, 10 * beta) if t <= y_hi]
        ax.set_yticks(ticks, [f"{t:.3g}" for t in ticks])  # a learned beta is 1.93 not 1.93448
        ax.yaxis.set_minor_locator(mticker.NullLocator())
    ax.grid(False)
    ax.set_xlabel(axis_label("birth", units))
    ax.set_ylabel(axis_label("lifetime", units))
    return ax


def check_binner(binner, name="binner"):
    """``binner`` if it is a fitted :class:`~topotrack.features.BinnedDiagram`."""
    from sklearn.utils.validation import check_is_fitted

    from topotrack.features import BinnedDiagram

    if not isinstance(binner, BinnedDiagram):
        raise ParameterError(f"{name} must be a fitted BinnedDiagram, got "
                             f"{type(binner).__name__} {binner!r}"[:200])  # fmt: skip
    check_is_fitted(binner, ("alpha0_", "alpha1_", "beta_"))
    return binner


def plot_stability(table, *, ax=None, units="", distance="bottleneck"):
    """One diagram distance against ``||f - g||_inf`` over noisy copies ``g`` of ``f``.

    ``table`` is the record dict of
    :func:`topotrack.experiments.stability.stability_curve`: arrays ``sup_norm``,
    ``bottleneck`` and ``wasserstein`` (one entry per noisy copy).

    With ``distance="bottleneck"`` the line ``y = x`` is drawn: the stability
    theorem's bound :math:`d_B(D_0(f), D_0(g)) \\le \\lVert f - g \\rVert_\\infty`,
    with the region it excludes shaded.  With ``distance="wasserstein"`` no line
    is drawn, because no bound with constant 1 applies to :math:`W_2`; the axes
    say so.  Draw the two in separate panels, so neither distance is read
    against the other's bound.

    Returns
    -------
    Axes
    """
    if distance not in ("bottleneck", "wasserstein"):
        raise ValueError(
            f"distance must be 'bottleneck' or 'wasserstein', got {distance!r}"
        )
    table = check_record(table, "table", keys=("sup_norm", distance))
    x = check_array(table["sup_norm"], "table['sup_norm']", ndim=1, minimum=0.0)
    y = check_array(table[distance], f"table[{distance!r}]", shape=(x.size,), minimum=0.0)
    ax = new_axes(ax)
    top = float(max(np.max(x), np.max(y))) * 1.05 if x.size else 1.0
    sup = r"$\|f - g\|_\infty$"
    if distance == "bottleneck":
        ax.fill_between([0, top], [0, top], [top, top], facecolor="0.93", edgecolor="0.75",
                        hatch="//", lw=0, zorder=0, label="excluded by the theorem")  # fmt: skip
        ax.plot([0, top], [0, top], color="k", lw=1, ls="--",
                label=r"bound $d_B \leq \|f - g\|_\infty$")  # fmt: skip
        ax.scatter(x, y, s=18, color="C0", label=f"$d_B$, one noisy copy ({x.size} in all)",
                   zorder=3)  # fmt: skip
        ax.set_ylim(0, top)
        ax.set_title("bottleneck distance: stability theorem, C = 1")
        ax.set_ylabel(axis_label("bottleneck distance $d_B$", units))
    else:
        ax.scatter(x, y, s=18, marker="s", color="C1",
                   label=f"$W_2$, one noisy copy ({x.size} in all)", zorder=3)  # fmt: skip
        ax.set_ylim(0, float(np.max(y)) * 1.08 if y.size else 1.0)
        ax.set_title("2-Wasserstein distance: no bound with C = 1")
        ax.set_ylabel(axis_label("2-Wasserstein distance $W_2$", units))
    ax.set_xlim(0, float(np.max(x)) * 1.05 if x.size else 1.0)
    ax.set_xlabel(axis_label(sup, units))
    ax.legend(loc="lower right" if distance == "bottleneck" else "upper left")
    return ax


def _edge_labels(edges):
    return ["−∞" if e == -np.inf else "∞" if e == np.inf else f"{e:.3g}" for e in edges]


def _lifetime_ticks(edges):
    """Tick positions and labels of the lifetime rows; a zero row gets one label at its centre."""
    edges = np.asarray(edges, dtype=float)
    labels = _edge_labels(edges)
    positions = list(np.arange(edges.size) - 0.5)
    if edges.size > 2 and edges[0] == edges[1] == 0.0:
        # Row 0 is the single value 0 (the augmented diagonal): label its centre, not its edges.
        return [0.0, *positions[2:]], ["0 (diagonal)", *labels[2:]]
    return positions, labels


def _make_room_for_colorbar(ax):
    """Widen the gap to a right-hand neighbour so a colour bar's label does not cover its ticks."""
    fig = ax.figure
    if fig.get_layout_engine() is not None or not hasattr(ax, "get_subplotspec"):
        return
    spec = ax.get_subplotspec()
    if spec is None:
        return
    grid = spec.get_gridspec()
    if spec.colspan.stop < grid.ncols and fig.subplotpars.wspace < 0.5:
        fig.subplots_adjust(wspace=0.5)


def plot_bin_image(
    image, binner, *, ax=None, cmap="viridis", diverging=False, log_scale=False,
    colorbar_label="", units="", title=None, annotate=False, fmt="{:g}",
):
    """Draw values on the bin grid of a fitted binner: counts, rates, probabilities, coefficients.

    Row ``i`` of ``image`` is drawn at height ``i`` (lowest lifetimes at the
    bottom), column ``j`` at ``j`` (earliest births left); the ticks are the
    bin edges (``alpha0 ... alpha1`` across, ``0 ... beta`` up), the outer
    cells being the overflow bins; a zero-lifetime row (``zero_row=True``, the
    augmented diagonal) is labelled at its centre.  When the axes has a
    neighbour to its right in a figure without a layout engine, the gap
    between them is widened so the colour bar's label stays clear of the
    neighbour's tick labels.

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
    diverging, log_scale, annotate = (check_bool(v, name) for v, name in (
        (diverging, "diverging"), (log_scale, "log_scale"), (annotate, "annotate")))
    binner = check_binner(binner)
    image = check_array(image, "image")
    if image.size != int(np.prod(binner.feature_shape_)):
        raise ParameterError(f"image must hold one value per bin of the binner, "
                             f"{binner.feature_shape_[0]} x {binner.feature_shape_[1]}, got "
                             f"shape {image.shape}")  # fmt: skip
    ax = new_axes(ax)
    image = image.reshape(binner.feature_shape_)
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
    ax.set_yticks(*_lifetime_ticks(binner.lifetime_edges_))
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
    _make_room_for_colorbar(ax)
    colorbar = ax.figure.colorbar(mesh, ax=ax)
    colorbar.set_label(colorbar_label)
    return ax
