"""Figures of the window-length study: error heat maps (LRerr, Perr, Merr) and the error curve.

Both helpers take ``ax=None`` (a new figure if ``None``) and return the axes;
neither changes global style. Errors are drawn in percent.
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_bool,
    check_instance,
    check_real,
    check_records,
)
from topotrack.plotting import COLORS, new_axes
from topotrack.plotting.classifiers import MODEL_LABELS, MODEL_MARKERS

__all__ = ["plot_error_curve", "plot_error_grid"]


def plot_error_grid(
    grid,
    *,
    ax=None,
    cmap="viridis",
    vmin=None,
    vmax=None,
    fmt="{:.1f}",
    label="mean test error (%)",
    title=None,
    colorbar=True,
):
    """Heat map of an :class:`~topotrack.experiments.windows.ErrorGrid`, values annotated.

    Rows are training window lengths (shortest at the top), columns test
    window lengths; each cell shows ``100 * values`` (percent, or percentage
    points for a spread).

    Parameters
    ----------
    grid : ErrorGrid
        From :func:`topotrack.experiments.windows.error_grid`.
    ax : matplotlib Axes, default=None
        Where to draw.
    cmap : str, default="viridis"
        Colour map.
    vmin, vmax : float, default=None
        Colour limits in percent (share them between panels to compare models).
    fmt : str, default="{:.1f}"
        Format of the annotations.
    label : str, default="mean test error (%)"
        Colour-bar label, with its unit.
    title : str, default=None
        Axes title.
    colorbar : bool, default=True
        Draw this panel's colour bar; ``False`` for panels that share one (draw it
        with ``fig.colorbar(ax.images[0], ax=axes, label=...)``).

    Returns
    -------
    Axes

    Examples
    --------
    >>> from topotrack.experiments.windows import ErrorGrid
    >>> grid = ErrorGrid(model="poisson", statistic="error_mean", train_lengths=(5, 10),
    ...                  test_lengths=(5, 10), values=np.array([[0.3, 0.2], [0.31, np.nan]]))
    >>> ax = plot_error_grid(grid)
    >>> [t.get_text() for t in ax.texts]  # percent; the cell that was not run stays blank
    ['30.0', '20.0', '31.0']
    """
    colorbar = check_bool(colorbar, "colorbar")
    from topotrack.experiments.windows import ErrorGrid

    grid = check_instance(grid, "grid", ErrorGrid, "an ErrorGrid (from error_grid)")
    if not isinstance(fmt, str):
        raise ParameterError(f"fmt must be a format string such as '{{:.1f}}', got "
                             f"{type(fmt).__name__} {fmt!r}")  # fmt: skip
    ax = new_axes(ax)
    values = 100.0 * np.asarray(grid.values, dtype=float)
    image = ax.imshow(values, cmap=cmap, vmin=vmin, vmax=vmax, aspect="auto")
    ax.set_xticks(range(len(grid.test_lengths)), [str(w) for w in grid.test_lengths])
    ax.set_yticks(range(len(grid.train_lengths)), [str(w) for w in grid.train_lengths])
    ax.set_xlabel("test window length (speed samples, 1 s apart)")
    ax.set_ylabel("training window length (samples)")
    ax.grid(False)
    low, high = image.get_clim()
    middle = 0.5 * (low + high)
    for i in range(values.shape[0]):
        for j in range(values.shape[1]):
            if np.isnan(values[i, j]):
                continue
            # Dark text on the bright half of viridis, light text on the dark half.
            color = "black" if values[i, j] > middle else "white"
            ax.text(j, i, fmt.format(values[i, j]), ha="center", va="center", color=color,
                    fontsize=9)
    if colorbar:
        ax.figure.colorbar(image, ax=ax).set_label(label)
    if title is not None:
        ax.set_title(title)
    return ax


def _spaced(ticks, min_decades):
    """The ticks to label on a log axis: each at least ``min_decades`` from the last labelled."""
    kept = []
    for t in ticks:
        if not kept or np.log10(t / kept[-1]) >= min_decades:
            kept.append(t)
    if len(kept) > 1 and kept[-1] != ticks[-1]:
        kept[-1] = ticks[-1]  # always label the longest window
    return kept


def plot_error_curve(summary, *, ax=None, models=None, log_x=True, dodge=0.012):
    """Mean test error against window length, one line per model, error bars one std over runs.

    Parameters
    ----------
    summary : list of dict
        Rows of :func:`topotrack.experiments.windows.summarize_windows`; only
        rows with ``train_length == test_length`` are drawn.
    ax : matplotlib Axes, default=None
        Where to draw.
    models : sequence of str, default=None
        Which models, in legend order; ``None``: all, in the order first seen.
    log_x : bool, default=True
        Logarithmic length axis (the lengths span 5 to the whole path).  Every
        length gets a tick; labels are thinned where they would touch.
    dodge : float, default=0.012
        Horizontal offset between the models' markers, in decades (log axis) or
        as a fraction of the length (linear axis), so that equal values stay
        visible; 0 draws them at the exact lengths.

    Returns
    -------
    Axes

    Examples
    --------
    >>> rows = [{"model": "poisson", "train_length": w, "test_length": w, "error_mean": e,
    ...          "error_std": 0.01} for w, e in ((5, 0.4), (30, 0.3))]
    >>> ax = plot_error_curve(rows)
    >>> ax.get_lines()[0].get_ydata().tolist()
    [40.0, 30.0]
    """
    log_x = check_bool(log_x, "log_x")
    summary = check_records(summary, "summary", min_size=1, keys=(
        "model", "train_length", "test_length", "error_mean", "error_std"))
    dodge = check_real(dodge, "dodge", minimum=-1.0, maximum=1.0)
    ax = new_axes(ax)
    rows = [r for r in summary if r["train_length"] == r["test_length"]]
    if not rows:
        raise ValueError("summary must hold rows with train_length == test_length; got none")
    names = list(dict.fromkeys(r["model"] for r in rows)) if models is None else list(models)
    for k, name in enumerate(names):
        mine = sorted((r for r in rows if r["model"] == name), key=lambda r: r["test_length"])
        if not mine:
            raise ValueError(f"models must be models of the summary; got {name!r} without rows")
        shift = (k - (len(names) - 1) / 2) * dodge
        factor = 10.0**shift if log_x else 1.0 + shift
        lengths = np.array([r["test_length"] for r in mine], dtype=float) * factor
        mean = 100.0 * np.array([r["error_mean"] for r in mine])
        std = 100.0 * np.nan_to_num(np.array([r["error_std"] for r in mine]))
        ax.errorbar(lengths, mean, yerr=std, color=COLORS.get(name), marker=MODEL_MARKERS.get(name),
                    capsize=3, label=MODEL_LABELS.get(name, name))
    ticks = sorted({r["test_length"] for r in rows})
    if log_x:
        ax.set_xscale("log")
        labelled = set(_spaced(ticks, 0.12))
        ax.set_xticks(ticks, [str(w) if w in labelled else "" for w in ticks])
        ax.minorticks_off()
    ax.set_xlabel("window length, train = test (speed samples, 1 s apart)")
    ax.set_ylabel("test error (%)")
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper right", title="error bars: ±1 s.d. over runs", title_fontsize=8)
    return ax
