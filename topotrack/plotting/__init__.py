"""Every figure of topotrack, in one style.

matplotlib lives here and in the notebooks only.  The house style is set once,
in :data:`STYLE`; :func:`use_style` applies it (notebooks call it once at the
top), and every figure is written through :func:`save_figure` so names and
formats are uniform.  Plot helpers take ``ax=None`` and return the axes (or the
figure, for multi-panel figures), so they compose into a notebook's subplots.

The helpers are grouped by figure family in submodules and re-exported here.
"""

from __future__ import annotations

import contextlib

import matplotlib as mpl
import matplotlib.pyplot as plt

from topotrack import paths
from topotrack._validation import ParameterError, check_path

__all__ = ["STYLE", "COLORS", "use_style", "style", "save_figure", "new_axes", "axis_label"]

STYLE = {
    "figure.figsize": (6.4, 4.0),
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "savefig.bbox": "tight",
    "font.size": 10,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "legend.fontsize": 9,
    "lines.linewidth": 1.5,
    "image.cmap": "viridis",
}
"""The rcParams every topotrack figure is drawn with."""

COLORS = {
    "normal": "#1f77b4",
    "aggressive": "#d62728",
    "noisy": "#d62728",
    "clean": "#000000",
    # the paper's red / blue / green, in the colour-blind-safe hues of Okabe and Ito (2008):
    # vermillion, blue, bluish green stay apart for every common colour-vision deficiency
    "logistic": "#D55E00",
    "poisson": "#0072B2",
    "multinomial": "#009E73",
    "diagonal": "0.5",
}
"""Colours with a meaning shared across figures (classes, models, clean/noisy)."""


def use_style():
    """Apply :data:`STYLE` to the running session (call once, at a notebook's top)."""
    mpl.rcParams.update(STYLE)


@contextlib.contextmanager
def style():
    """Context manager: draw inside it with :data:`STYLE`, leave global state untouched."""
    with mpl.rc_context(STYLE):
        yield


def new_axes(ax=None, **subplots_kw):
    """Return ``ax`` if given, else the axes of a new figure."""
    if ax is not None:
        return ax
    _, ax = plt.subplots(**subplots_kw)
    return ax


def axis_label(quantity, units=""):
    """``"speed (m/s)"`` from ``"speed"`` and ``"m/s"``; just the quantity without units."""
    return f"{quantity} ({units})" if units else quantity


def save_figure(fig, name, figure_dir=None, *, formats=("png",)):
    """Write ``fig`` as ``<figure_dir>/<name>.<fmt>`` for each format and return the paths.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure to write.
    name : str
        File name without extension, e.g. ``"speeds"`` (FIGURES.md lists the names).
    figure_dir : str or Path, default=None
        Target folder, resolved by :func:`topotrack.paths.output_dir`: ``None``
        means the git-ignored :data:`topotrack.paths.SCRATCH_FIGURES_DIR`, so
        notebooks run at their defaults never overwrite the committed
        ``figures/``; ``python -m topotrack reproduce`` passes
        :data:`topotrack.paths.FIGURES_DIR`.
    formats : tuple of str, default=("png",)
        File formats, each a matplotlib format name.

    The resolution and the tight bounding box of :data:`STYLE` are passed explicitly, so a
    figure drawn without :func:`use_style` is written the same way, nothing clipped (a
    legend placed below the axes, a rotated tick label).
    """
    if not hasattr(fig, "savefig"):
        raise ParameterError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    if not isinstance(name, str) or not name or "/" in name or "." in name:
        raise ValueError(f"name must be a plain file stem such as 'speeds', got {name!r}")
    if not formats:
        raise ValueError("formats must name at least one file format, got an empty sequence")
    folder = paths.output_dir(None if figure_dir is None else check_path(figure_dir, "figure_dir"))
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for fmt in formats:
        target = folder / f"{name}.{fmt}"
        fig.savefig(target, format=fmt, metadata=_metadata(fmt), dpi=STYLE["savefig.dpi"],
                    bbox_inches=STYLE["savefig.bbox"])
        written.append(target)
    return written


def _metadata(fmt):
    # No creation dates or software versions in the files: the same figure gives the same bytes.
    if fmt == "png":
        return {"Software": None}
    if fmt in ("pdf", "svg"):
        return {"Creator": None, "Date": None} if fmt == "pdf" else {"Date": None}
    return None


# The figure families, re-exported (imported last: they use the names above).
from topotrack.plotting.association import (  # noqa: E402
    TRACKER_COLORS,
    TRACKER_LABELS,
    plot_fig26,
    plot_paired_difference,
    plot_success_rates,
)
from topotrack.plotting.classifiers import (  # noqa: E402
    MODEL_LABELS,
    MODEL_MARKERS,
    plot_baselines,
    plot_diagrams,
    plot_learning_curves,
    plot_profiles,
    plot_reliability,
)
from topotrack.plotting.persistence import (  # noqa: E402
    plot_bin_image,
    plot_diagram,
    plot_function,
    plot_matched_diagrams,
    plot_matching,
    plot_partition,
    plot_skewed,
    plot_stability,
)
from topotrack.plotting.tracking import (  # noqa: E402
    TRACK_COLORS,
    plot_block_diagram,
    plot_p_speeder,
    plot_scenario,
    plot_tracks,
    scenario_legend,
    track_colors,
    tracker_stages,
)
from topotrack.plotting.windows import plot_error_curve, plot_error_grid  # noqa: E402

__all__ += [
    "MODEL_LABELS",
    "TRACK_COLORS",
    "TRACKER_COLORS",
    "TRACKER_LABELS",
    "plot_fig26",
    "plot_paired_difference",
    "plot_success_rates",
    "plot_block_diagram",
    "plot_p_speeder",
    "plot_scenario",
    "plot_tracks",
    "scenario_legend",
    "track_colors",
    "tracker_stages",
    "MODEL_MARKERS",
    "plot_baselines",
    "plot_bin_image",
    "plot_diagram",
    "plot_diagrams",
    "plot_error_curve",
    "plot_error_grid",
    "plot_function",
    "plot_learning_curves",
    "plot_matched_diagrams",
    "plot_matching",
    "plot_partition",
    "plot_profiles",
    "plot_reliability",
    "plot_skewed",
    "plot_stability",
]
