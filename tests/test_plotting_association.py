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


def _observation_rows(with_evidence):
    rows = []
    for sigma in (2.5e-4, 5.5e-4):
        for i, lead in enumerate((25.0, 40.0, 60.0)):
            row = {"lead_time": lead, "sigma_angle": sigma, "n_trials": 20}
            for j, t in enumerate(("kinematic", "behavior", "oracle")):
                rate = 0.5 + 0.1 * j + 0.05 * i
                row.update({f"{t}_rate": rate, f"{t}_low": rate - 0.1,
                            f"{t}_high": min(rate + 0.1, 1.0)})
            if with_evidence:
                row.update(learned_median=0.5 + i, learned_q25=0.2 + i, learned_q75=1.0 + i,
                           evidence_median=7.0, evidence_q25=5.0, evidence_q75=9.0,
                           evidence_scenarios=40)
            rows.append(row)
    return rows


def test_observation_figure_bars_are_the_rows_and_the_legend_names_every_line():
    from topotrack.plotting.association import TRACKER_LABELS, observation_figure

    rows = _observation_rows(True)
    fig = observation_figure(rows, n_trials=20)
    assert len(fig.axes) == 3  # two noise levels and the evidence
    ax = fig.axes[1]
    assert ax.get_title() == "550 µrad, 20 paired trials per point"
    assert [t.get_text() for t in fig.legends[0].get_texts()] == [
        TRACKER_LABELS[t] for t in ("kinematic", "behavior", "oracle")]
    for k, tracker in enumerate(("kinematic", "behavior", "oracle")):
        bars = _bars(ax, k)
        want = [r for r in rows if r["sigma_angle"] == 5.5e-4]
        np.testing.assert_allclose(bars[:, 1], [r[f"{tracker}_low"] for r in want])
        np.testing.assert_allclose(bars[:, 2], [r[f"{tracker}_high"] for r in want])
        np.testing.assert_allclose(bars[:, 0], [25.0, 40.0, 60.0], atol=3.0)  # dodged
    ev = fig.axes[2]
    texts = [t.get_text() for t in fig.legends[1].get_texts()]
    assert texts == ["learned before green, 250 µrad", "labels known, 250 µrad",
                     "learned before green, 550 µrad", "labels known, 550 µrad"]
    np.testing.assert_allclose(_bars(ev, 0)[:, 1:], [[0.2, 1.0], [1.2, 2.0], [2.2, 3.0]])
    assert "nats" in ev.get_ylabel() and "(s)" in ev.get_xlabel()
    plt.close(fig)
    fig = observation_figure(_observation_rows(False), n_trials=20)
    assert len(fig.axes) == 2
    plt.close(fig)
    with pytest.raises(ValueError, match="summary must"):
        observation_figure([{"lead_time": 25.0}], n_trials=20)
