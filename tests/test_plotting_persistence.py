"""Figure helpers of the tutorial (topotrack.plotting.persistence, .windows, .classifiers)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from topotrack.features import BinnedDiagram  # noqa: E402
from topotrack.plotting import classifiers as cplot  # noqa: E402
from topotrack.plotting import persistence as pplot  # noqa: E402
from topotrack.plotting import windows as wplot  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_matching_is_drawn_above_the_dots_with_one_legend_entry():
    a = np.array([[0.0, 4.0], [1.0, 1.5]])
    b = np.array([[0.1, 4.2]])
    matching = np.array([[0, 0, 0.2], [1, -1, 0.25]])
    ax = pplot.plot_matched_diagrams(a, b, matching, lim=(0, 5))
    segments = [ln for ln in ax.get_lines() if ln.get_label() == "optimal matching"]
    assert len(segments) == 1  # one legend entry ...
    dots = max(c.get_zorder() for c in ax.collections)
    assert all(ln.get_zorder() > dots for ln in ax.get_lines()[-2:])  # ... and on top
    # the dot (1, 1.5) goes to its diagonal projection (1.25, 1.25)
    np.testing.assert_allclose(ax.get_lines()[-1].get_xydata(), [[1.0, 1.5], [1.25, 1.25]])


def test_stability_panels_draw_the_bound_only_for_the_bottleneck_distance():
    table = {"sup_norm": np.array([1.0, 2.0]), "bottleneck": np.array([0.5, 1.5]),
             "wasserstein": np.array([2.0, 4.0])}  # fmt: skip
    fig, (a, b) = plt.subplots(1, 2)
    pplot.plot_stability(table, ax=a, distance="bottleneck")
    pplot.plot_stability(table, ax=b, distance="wasserstein")
    assert [ln.get_linestyle() for ln in a.get_lines()] == ["--"]
    assert b.get_lines() == []
    assert "no bound" in b.get_title()
    with pytest.raises(ValueError, match="distance must be 'bottleneck' or 'wasserstein'"):
        pplot.plot_stability(table, distance="w1")


def test_zero_row_is_labelled_once_at_its_centre():
    binner = BinnedDiagram(r_v=4, r_h=4, alpha0=0.0, alpha1=2.0, beta=1.0).fit(
        [np.array([[0.0, 0.0], [1.0, 1.5]])]
    )
    ax = pplot.plot_bin_image(np.ones(16), binner)
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert labels[0] == "0 (diagonal)" and labels.count("0") == 0
    assert ax.get_yticks()[0] == 0.0
    assert labels[-1] == "∞"
    assert [t.get_text() for t in ax.get_xticklabels()][0] == "−∞"


def test_colorbar_of_a_left_panel_gets_room_from_its_neighbour():
    binner = BinnedDiagram(r_v=3, r_h=3, alpha0=0.0, alpha1=2.0, beta=1.0).fit(
        [np.array([[0.0, 0.0], [1.0, 1.5]])]
    )
    fig, (left, right) = plt.subplots(1, 2)
    assert fig.subplotpars.wspace < 0.5
    pplot.plot_bin_image(np.ones(9), binner, ax=left, colorbar_label="rate")
    assert fig.subplotpars.wspace == 0.5


def test_error_curve_labels_ticks_that_do_not_touch_and_dodges_models():
    assert wplot._spaced([5, 10, 15, 20, 25, 30, 45, 359], 0.12) == [5, 10, 15, 20, 30, 45, 359]
    rows = [{"model": m, "train_length": w, "test_length": w, "error_mean": 0.2,
             "error_std": 0.01} for m in ("poisson", "multinomial") for w in (20, 25, 30)]
    ax = wplot.plot_error_curve(rows)
    assert [t.get_text() for t in ax.get_xticklabels()] == ["20", "", "30"]
    x0, x1 = (c.lines[0].get_xdata() for c in ax.containers)
    assert np.all(x0 < x1) and np.allclose(np.sqrt(x0 * x1), [20, 25, 30])


def _curves(bins_by_model):
    return [{"features": "speed", "model": m, "bin": b, "mean_predicted": (b + 0.5) / 10,
             "fraction_positive": (b + 0.5) / 10, "count": 10 * (b + 1)}
            for m, bins in bins_by_model.items() for b in bins]  # fmt: skip


def test_reliability_breaks_lines_over_empty_bins_and_has_one_legend():
    fig, (a, b) = plt.subplots(1, 2)
    curves = _curves({"poisson": [0, 1, 5, 6, 7]})
    cplot.plot_reliability(curves, "speed", ax=a)
    cplot.plot_reliability(curves, "speed", ax=b)
    drawn = [ln for ln in a.get_lines() if len(ln.get_xdata()) > 0 and ln.get_linestyle() == "-"]
    assert [len(ln.get_xdata()) for ln in drawn] == [2, 3]  # runs 0-1 and 5-7, no line across
    assert a.get_legend() is not None and b.get_legend() is None
    assert len(a.patches) == 5 + 1  # one count bar per populated bin, plus the legend proxy
    assert any("tallest bar: 80 predictions" in t.get_text() for t in a.texts)


def test_reliability_says_when_all_predictions_are_near_0_or_1():
    ax = cplot.plot_reliability(_curves({"poisson": [0, 9], "logistic": [0, 9]}), "speed")
    assert any("outermost bins" in t.get_text() for t in ax.texts)
    ax = cplot.plot_reliability(_curves({"poisson": [0, 4, 9]}), "speed")
    assert not any("outermost bins" in t.get_text() for t in ax.texts)


def test_baseline_labels_are_words():
    labels = [cplot._humanize(t) for t in ("bins speed (logistic)", "bins combined (poisson)",
                                           "speed_max", "acceleration_stats", "combined_image")]
    assert labels == ["binned diagrams: speed (logistic regression)",
                      "binned diagrams: all three (Poisson)", "maximum speed",
                      "acceleration statistics", "persistence images, all three"]  # fmt: skip


def test_error_grids_can_share_one_colour_bar():
    from topotrack.experiments.windows import ErrorGrid

    values = np.array([[0.03, 0.02], [0.01, 0.02]])
    grid = ErrorGrid(model="poisson", statistic="error_std", train_lengths=(5, 10),
                     test_lengths=(5, 10), values=values)  # fmt: skip
    fig, axes = plt.subplots(1, 2)
    for ax in axes:
        wplot.plot_error_grid(grid, ax=ax, colorbar=False)
    assert len(fig.axes) == 2  # no colour bar axes added
    wplot.plot_error_grid(grid, ax=axes[0])
    assert len(fig.axes) == 3


def test_partition_ticks_of_a_learned_beta_have_three_digits():
    d = np.array([[0.0, 0.0], [1.0, 3.5], [2.0, 40.0]])
    binner = BinnedDiagram(r_v=4, r_h=4, alpha0=0.0, alpha1=2.0, beta=1.93448).fit([d])
    ax = pplot.plot_partition(binner, diagram=d)
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert labels == ["0", "0.967", "1.93", "3.87", "9.67", "19.3"]


def test_noise_figure_titles_both_sides_of_the_theorem():
    from topotrack.experiments.stability import noisy_copy

    t = np.linspace(0.0, 10.0, 101)
    f = np.sin(t) + 0.1 * t
    c = noisy_copy(f, 0.2, seed=1)
    fig = pplot.noise_figure(t, f, c, units="MPH", ylabel="speed")
    left, right = fig.axes[:2]
    assert left.get_title() == "noise: Gaussian, σ = 0.2 MPH"
    assert right.get_title() == (f"bottleneck $d_B$ = {c.bottleneck:.2f} MPH ≤ ‖f − g‖∞ = "
                                 f"{c.sup_norm:.2f} MPH")
    np.testing.assert_array_equal(left.lines[0].get_ydata(), c.noisy)
    assert left.get_ylabel() == "speed (MPH)" and right.get_xlabel() == "birth (MPH)"
