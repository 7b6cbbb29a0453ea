"""Tests of topotrack.plotting.association: the bars drawn are the intervals computed."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import stand_ins  # noqa: E402

from topotrack.experiments import statistics  # noqa: E402
from topotrack.experiments.sweep import monte_carlo  # noqa: E402
from topotrack.plotting.association import (  # noqa: E402
    plot_fig26,
    plot_paired_difference,
    plot_success_rates,
    sweeps_figure,
)

GRID = {"sigma_angle": [100e-6, 300e-6, 900e-6]}


@pytest.fixture(scope="module")
def table():
    return monte_carlo(stand_ins.example_trial, grid=GRID, n_trials=12, backend="serial",
                          use_cache=False, progress=False)


def _bars(ax, k):
    """(x, y_low, y_high) of the k-th errorbar container's vertical bars."""
    segments = ax.containers[k].lines[2][0].get_segments()
    return np.array([[s[0, 0], s[0, 1], s[1, 1]] for s in segments])


def test_fig26_bars_are_the_wilson_intervals_in_microradians(table):
    summary = statistics.summarize_trials(table)
    ax = plot_fig26(summary, n_trials=12)
    for k, tracker in enumerate(["kinematic", "behavior"]):
        rows = [r for r in summary if r["tracker"] == tracker]
        bars = _bars(ax, k)
        np.testing.assert_allclose(bars[:, 1], [r["success_low"] for r in rows])
        np.testing.assert_allclose(bars[:, 2], [r["success_high"] for r in rows])
        # dodged by 1 % of a decade, either side of the true level
        np.testing.assert_allclose(bars[:, 0], [1e6 * r["sigma_angle"] for r in rows],
                                   rtol=0.03)
    assert [t.get_text() for t in ax.get_xticklabels()] == ["100", "300", "900"]
    plt.close("all")


def test_crossings_draw_the_threshold_and_the_crossing(table):
    summary = statistics.summarize_trials(table)
    crossings = statistics.threshold_crossing(table, n_boot=100)
    ax = plot_success_rates(summary, crossings=crossings)
    finite = [c for c in crossings if np.isfinite(c["crossing"])]
    assert finite  # the stand-in crosses 90 % inside this grid
    vertical = [line.get_xdata()[0] for line in ax.lines if line.get_linestyle() == "--"]
    np.testing.assert_allclose(sorted(vertical), sorted(1e6 * c["crossing"] for c in finite))
    plt.close("all")


def test_paired_difference_bars_and_p_values(table):
    paired = statistics.paired_comparison(table)
    ax = plot_paired_difference(paired)
    bars = _bars(ax, 0)
    np.testing.assert_allclose(bars[:, 1], [r["difference_low"] for r in paired])
    np.testing.assert_allclose(bars[:, 2], [r["difference_high"] for r in paired])
    assert [t.get_text() for t in ax.texts] == [f"p={r['mcnemar_p']:.2g}" for r in paired]
    plt.close("all")


def test_unknown_tracker_is_refused(table):
    with pytest.raises(ValueError, match="trackers names 'oracle'"):
        plot_success_rates(statistics.summarize_trials(table), trackers=["oracle"])


def test_sweeps_figure_titles_alike_names_the_bars_and_dodges_the_markers(table):
    summary = statistics.summarize_trials(table)
    fig = sweeps_figure([("clutter density", "sigma_angle", "noise", summary),
                         ("detection curve", "sigma_angle", "noise", summary)],
                        sigma_urad=300, n_trials=12)  # fmt: skip
    assert [ax.get_title() for ax in fig.axes] == [
        "clutter density, 300 µrad, 12 trials per level",
        "detection curve, 300 µrad, 12 trials per level"]
    for ax in fig.axes:
        assert ax.get_legend().get_title().get_text() == "bars: 95% Wilson intervals"
        kin, beh = _bars(ax, 0)[:, 0], _bars(ax, 1)[:, 0]
        span = 1e6 * (GRID["sigma_angle"][-1] - GRID["sigma_angle"][0])
        # the two trackers sit 3 % of the range apart at every level, either side of it
        np.testing.assert_allclose(beh - kin, 0.03 * span)
        np.testing.assert_allclose((beh + kin) / 2, [1e6 * s for s in GRID["sigma_angle"]])
    plt.close("all")
