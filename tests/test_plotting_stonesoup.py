"""The Stone Soup scenario's figures: every tracker a panel, every mark in the legend."""

from types import SimpleNamespace as NS

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

from topotrack.plotting.stonesoup import plot_scenario_scores, plot_scenario_tracks  # noqa: E402


def _node(tid, xs, y):
    node = None
    for t, x in enumerate(xs):
        node = NS(track_id=tid, time=float(t), measurement=0, parent=node,
                  mean=np.array([x, y, 1.0, 0.0]))
    return node


def test_tracks_figure_has_a_panel_per_tracker_and_a_legend_for_every_mark():
    xs = np.linspace(-50, 50, 21)
    truth = np.stack([np.column_stack([xs, 0 * xs]), np.column_stack([xs, 0 * xs + 3.2])])
    runs = {name: NS(nodes=[_node(0, xs, 0.0), _node(1, xs, 3.2), _node(2, xs[:5], 9.0)],
                     verdict=NS(verdict="right", before=(0, 1)))
            for name in ("a", "b", "c", "d")}
    fig = plot_scenario_tracks(runs, truth, labels=("speeder", "normal driver"))
    axes = fig.axes
    assert [ax.get_title() for ax in axes] == [f"{n}: right" for n in "abcd"]
    texts = {t.get_text() for t in fig.legends[0].get_texts()}
    assert texts == {"truth: speeder", "truth: normal driver", "other track",
                     "track holding speeder before the stop",
                     "track holding normal driver before the stop"}
    lo, hi = axes[0].get_ylim()
    assert lo < 0 and hi > 3.2 and hi - lo < 30  # the lanes are apart on the figure
    matplotlib.pyplot.close(fig)


def test_scores_figure_counts_the_seeds_right():
    recs = [dict(tracker=t, correct=c, ospa=1.0, siap_c=0.9)
            for t, cs in (("x", (True, True, False)), ("y", (False, False, True))) for c in cs]
    fig = plot_scenario_scores(recs)
    notes = [t.get_text() for t in fig.axes[0].texts]
    assert notes == ["2/3", "1/3"]
    matplotlib.pyplot.close(fig)
