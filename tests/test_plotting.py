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


# Machado, Oliveira and Fernandes (2009), full severity, on linear RGB: the red-green
# deficiencies, about 8 % of men (tritanopia, about 0.01 %, merges blue and bluish green; the
# markers, squares and circles, still tell those models apart)
_DEFICIENCIES = {
    "deuteranopia": [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413],
                     [-0.011820, 0.042940, 0.968881]],
    "protanopia": [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216],
                   [-0.003882, -0.048116, 1.051998]],
}
_XYZ = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])


def _lab_seen(color, matrix):
    """CIELAB of ``color`` as a reader with that deficiency sees it."""
    rgb = np.asarray(matplotlib.colors.to_rgb(color))
    linear = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    xyz = _XYZ @ np.clip(np.asarray(matrix) @ linear, 0.0, 1.0) / _XYZ.sum(axis=1)
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def test_model_colours_stay_apart_for_red_green_colour_blind_readers():
    models = [plotting.COLORS[m] for m in ("logistic", "poisson", "multinomial")]
    for name, matrix in _DEFICIENCIES.items():
        seen = [_lab_seen(c, matrix) for c in models]
        gaps = [np.linalg.norm(a - b) for i, a in enumerate(seen) for b in seen[i + 1:]]
        assert min(gaps) > 30, (name, gaps)  # Delta E: clearly different colours
        # the check has teeth: the former red and green merge (Delta E 24 and 10)
        red, green = (_lab_seen(c, matrix) for c in ("red", "green"))
        assert np.linalg.norm(red - green) < 30
