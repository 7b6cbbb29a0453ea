"""Tests of topotrack.plotting itself: the house style and how figures are written."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

from topotrack import plotting  # noqa: E402


def _legend_below_figure():
    fig, ax = plt.subplots(figsize=(4.0, 3.0))
    ax.plot([0, 1], [0, 1], label="a legend entry placed under the axes, as fig22's is")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2))
    return fig


def test_save_figure_writes_the_house_resolution_and_tight_box_without_use_style(tmp_path):
    with matplotlib.rc_context(matplotlib.rcParamsDefault):
        matplotlib.use("Agg")
        fig = _legend_below_figure()
        (path,) = plotting.save_figure(fig, "below", tmp_path)
        fig.savefig(tmp_path / "plain.png")  # what a bare savefig does: 100 dpi, clipped
        plt.close(fig)
    width, height = Image.open(path).size
    plain = Image.open(tmp_path / "plain.png").size
    assert plain == (400, 300)  # the legend is cut off below 300 px
    assert height > 1.5 * 300  # 150 dpi, and grown to hold the legend
    assert round(Image.open(path).info["dpi"][0]) == 150
    rows = np.asarray(Image.open(path).convert("L"))
    assert rows[-int(0.1 * height):].min() < 128  # the legend's text is in the bottom tenth
