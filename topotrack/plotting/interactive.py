"""A figure with a slider: move the slider in JupyterLab and the figure is drawn again in place.

:func:`slider_figure` takes a function that draws a whole figure for one value of a parameter
(built on the other plotting helpers) and the values the slider offers. In a notebook it shows
the slider and, under it, the figure of the chosen value; moving the slider redraws the figure
in the same output (an IPython display that is updated, so no figure piles up). Run headless
(papermill, nbval) or outside IPython it draws only the figure of the default value, which the
notebook can save as usual: the static figure and the interactive one are the same drawing.

ipywidgets (pinned in ``environment.txt``, with the notebook tools) is imported only when a
slider is shown.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Sequence
from numbers import Real

import matplotlib.pyplot as plt

from topotrack._validation import ParameterError, check_bool

__all__ = ["slider_figure", "png_bytes"]


def png_bytes(fig):
    """The figure as PNG bytes, at the house style's resolution and tight box."""
    from topotrack.plotting import STYLE

    if not hasattr(fig, "savefig"):
        raise ParameterError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=STYLE["figure.dpi"], bbox_inches="tight")
    return buffer.getvalue()


def _label(value, units):
    text = f"{value:g}" if isinstance(value, Real) else str(value)
    return f"{text} {units}".strip()


def slider_figure(draw, values, *, value, description="", units="", show=None):
    """Draw ``draw(value)``; in a notebook, with a slider over ``values`` that redraws it.

    Parameters
    ----------
    draw : callable
        ``draw(v) -> matplotlib.figure.Figure``: the whole figure for one value.
    values : sequence
        The values the slider offers, in order (e.g. noise levels, scan times).
    value
        The value drawn first (and the only one drawn headless); one of ``values``.
    description : str, default=""
        The slider's label (e.g. ``"noise σ"``).
    units : str, default=""
        Written after each value on the slider (``"MPH"``, ``"s"``).
    show : bool, default=None
        Show the slider and the live figure; ``None``: when running inside an IPython
        kernel (a notebook; papermill and nbval are too, and there the slider is inert).

    Returns
    -------
    matplotlib.figure.Figure
        The figure of ``value`` (closed for pyplot, so the notebook does not show it twice;
        :func:`topotrack.plotting.save_figure` still writes it).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> def draw(a):
    ...     fig, ax = plt.subplots()
    ...     ax.plot([0, 1], [0, a])
    ...     return fig
    >>> fig = slider_figure(draw, [0.5, 1.0, 2.0], value=1.0, show=False)
    >>> fig.axes[0].lines[0].get_ydata().tolist()
    [0.0, 1.0]
    """
    if not isinstance(draw, Callable):
        raise TypeError(f"draw must be a function value -> Figure; got {type(draw).__name__}")
    if isinstance(values, (str, bytes)) or not isinstance(values, Sequence) or not values:
        raise ValueError(f"values must be a non-empty sequence of slider values; got {values!r}")
    values = list(values)
    if value not in values:
        raise ValueError(f"value must be one of values {values!r}; got {value!r}")
    fig = draw(value)
    plt.close(fig)
    if show is None:
        show = _in_kernel()
    else:
        show = check_bool(show, "show")
    if not show:
        return fig
    import ipywidgets
    from IPython.display import Image, display

    slider = ipywidgets.SelectionSlider(
        options=[(_label(v, units), v) for v in values], value=value, description=description,
        continuous_update=False, layout=ipywidgets.Layout(width="70%"),
        style={"description_width": "initial"},
    )
    display(slider)
    handle = display(Image(png_bytes(fig)), display_id=True)

    def redraw(change):
        new = draw(change["new"])
        plt.close(new)
        handle.update(Image(png_bytes(new)))

    slider.observe(redraw, names="value")
    return fig


def _in_kernel():
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython is pinned
        return False
    shell = get_ipython()
    return shell is not None and getattr(shell, "kernel", None) is not None
