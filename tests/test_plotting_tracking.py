"""Tests of topotrack.plotting.tracking: the helpers draw what they are given (Agg backend).

Stand-in trials, runs and track nodes with known numbers; the drawn artists' data are read
back and compared with them.
"""

import re
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.colors import to_hex  # noqa: E402

from topotrack.plotting import COLORS  # noqa: E402
from topotrack.plotting.tracking import (  # noqa: E402
    TRACK_COLORS,
    plot_block_diagram,
    plot_p_speeder,
    plot_scenario,
    plot_tracks,
    scenario_legend,
    track_colors,
    track_history,
    tracker_stages,
)
from topotrack.tracking import AirborneEOSensor, BehaviorState  # noqa: E402

TIMES = np.arange(0.0, 10.5, 0.5)


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _trial():
    s = TIMES - 5.0
    pos = np.stack([np.column_stack([4.0 * s, 0 * s]), np.column_stack([0 * s, 6.0 * s])])
    road = np.array([[-60.0, 0.0], [60.0, 0.0]])
    params = np.array([(0.95, 2.5), (1.2, 3.75)], dtype=[("speedFactor", float), ("accel", float)])
    speeds = np.stack([np.full(TIMES.size, 4.0), np.linspace(0.0, 6.0, TIMES.size)])
    return SimpleNamespace(times=TIMES, positions=pos, roads=[road, road[:, ::-1]],
                           behavior=np.array([0, 1]), behavior_names=("normal", "aggressive"),
                           turns=("straight", "left"), t_intersection=5.0, lanes=np.array([0, 1]),
                           speeds=speeds, driver_params=params)  # fmt: skip


def _node(track_id, times, *, confirmed=True, p_speeder=None):
    """A chain of track nodes over ``times``: state (t, -t, 1, -1) * track_id."""
    node = None
    for k, t in enumerate(times):
        states = ()
        if p_speeder is not None:
            p = p_speeder[k]
            states = (BehaviorState(last_update=t, posterior=np.array([1 - p, p]), updated=True),)
        node = SimpleNamespace(time=t, mean=track_id * np.array([t, -t, 1.0, -1.0]), parent=node,
                               confirmed=confirmed, track_id=track_id, term_states=states)
    return node


def _run(best, tracker="behavior"):
    return SimpleNamespace(results=[SimpleNamespace(time=t) for t in TIMES[: len(best)]],
                           best_tracks=best, tracker=tracker)  # fmt: skip


def test_track_history_follows_the_parent_chain_oldest_first():
    times, states = track_history(_node(2, [0.0, 0.5, 1.0]))
    np.testing.assert_array_equal(times, [0.0, 0.5, 1.0])
    np.testing.assert_array_equal(states[:, 0], [0.0, 1.0, 2.0])
    assert states.shape == (3, 4)


def test_track_colors_in_order_of_first_appearance_confirmed_only():
    a, b, c = _node(7, [0.0]), _node(3, [0.0]), _node(9, [0.0], confirmed=False)
    runs = [_run([[a], [c, b, a]]), _run([[b, _node(11, [0.0])]])]
    colors = track_colors(runs)
    assert list(colors) == [7, 3, 11]
    assert list(colors.values()) == list(TRACK_COLORS[:3])
    many = track_colors([_run([[_node(i, [0.0]) for i in range(len(TRACK_COLORS) + 1)]])])
    assert many[len(TRACK_COLORS)] == TRACK_COLORS[0]  # the palette cycles


def test_plot_tracks_draws_confirmed_histories_over_the_truth_up_to_t():
    trial = _trial()
    k = 8  # t = 4 s
    best = [[_node(1, TIMES[: j + 1]), _node(2, TIMES[: j + 1], confirmed=False)]
            for j in range(len(TIMES))]  # fmt: skip
    ax = plot_tracks(trial, _run(best), 4.0)
    lines = {ln.get_label(): ln for ln in ax.lines}
    assert "track 2" not in lines  # tentative
    np.testing.assert_array_equal(lines["track 1"].get_xdata(), TIMES[: k + 1])
    np.testing.assert_array_equal(lines["track 1"].get_ydata(), -TIMES[: k + 1])
    truth = lines["truth: speeder"]
    np.testing.assert_array_equal(truth.get_ydata(), trial.positions[1, : k + 1, 1])
    assert to_hex(truth.get_color()) == to_hex(COLORS["aggressive"])
    assert to_hex(lines["truth: normal"].get_color()) == to_hex(COLORS["normal"])
    assert ax.get_title() == "behavior, t = 4.0 s"
    assert ax.get_xlim() == (-50.0, 50.0) and ax.get_xlabel() == "east (m)"
    # the given axes are used and returned
    fig, given = plt.subplots()
    assert plot_tracks(trial, _run(best), 4.0, ax=given, colors={1: "#123456"}) is given
    assert [to_hex(ln.get_color()) for ln in given.lines if ln.get_label() == "track 1"] \
        == ["#123456"]


def test_plot_p_speeder_draws_each_tracks_posterior_as_steps():
    trial = _trial()
    p = np.linspace(0.5, 0.9, len(TIMES))
    best = [[_node(4, TIMES[: j + 1], p_speeder=p), _node(5, TIMES[: j + 1])]
            for j in range(len(TIMES))]  # fmt: skip
    ax = plot_p_speeder(trial, _run(best), 10.0)
    lines = {ln.get_label(): ln for ln in ax.lines}
    np.testing.assert_array_equal(lines["track 4"].get_xdata(), TIMES)
    np.testing.assert_allclose(lines["track 4"].get_ydata(), p)
    assert lines["track 4"].get_drawstyle() == "steps-post"
    np.testing.assert_array_equal(lines["track 5"].get_ydata(), 0.5)  # no behavior term
    assert list(lines["light turns green"].get_xdata()) == [5.0, 5.0]
    assert ax.get_ylabel() == "P(speeder)" and ax.get_xlim() == (0.0, 10.0)


def test_scenario_legend_says_what_each_car_does():
    words = scenario_legend(_trial())
    # car 0 drives east along y = 0 (straight, leaves east); car 1 north along x = 0
    assert words[0] == ("normal driver: right lane, straight on, leaves east, top speed 4.0 m/s;"
                        "\nwants 0.95 × the speed limit, accelerates at up to 2.5 m/s²")
    assert words[1].startswith("speeder: left lane, turns left, leaves north, top speed 6.0 m/s;")
    # at the light (t = 5) both are at the origin
    assert words[2] == ("both waiting at the red light, 0.0 m apart;\n"
                        "the light turns green at t = 5.0 s")
    # only the kept frames count
    keep = TIMES <= 4.0
    assert "top speed 2.4 m/s" in scenario_legend(_trial(), keep)[1]


def test_plot_scenario_draws_paths_and_the_platform_direction():
    trial = _trial()
    sensor = AirborneEOSensor(orbit_radius=4000.0, altitude=3000.0)
    ax = plot_scenario(trial, sensor)
    words = scenario_legend(trial)
    lines = {ln.get_label(): ln for ln in ax.lines}
    for i in range(2):
        np.testing.assert_array_equal(lines[words[i]].get_xdata(), trial.positions[i, :, 0])
        np.testing.assert_array_equal(lines[words[i]].get_ydata(), trial.positions[i, :, 1])
    dots = [ln for ln in ax.lines if ln.get_marker() == "o" and len(ln.get_xdata()) == 1]
    np.testing.assert_allclose(sorted((d.get_xdata()[0], d.get_ydata()[0]) for d in dots),
                               [(0.0, 0.0), (0.0, 0.0)])  # both at the intersection at t = 5
    # the platform at t = 0 is (4000, 0, 3000): 5 km slant range, atan(3/4) = 37 deg up
    assert any(t.get_text() == "to the platform:\n5.0 km, 37° up" for t in ax.texts)
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend[:4] == ["lane centre lines", *words]
    assert legend[4].startswith("inset: the platform at the first frame")
    inset = ax.child_axes[0]
    orbit = inset.lines[0]
    np.testing.assert_allclose(np.hypot(orbit.get_xdata(), orbit.get_ydata()), 4.0)
    assert ax.get_xlim() == (-80.0, 80.0)
    # the inset and its tick labels sit inside the main axes, clear of its tick labels
    fig = ax.figure
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    frame = ax.get_window_extent(r)
    inset_box = inset.get_tightbbox(r)
    assert frame.x0 < inset_box.x0 and inset_box.x1 <= frame.x1 + 1
    assert frame.y0 < inset_box.y0 and inset_box.y1 <= frame.y1 + 1
    for label in ax.get_xticklabels() + ax.get_yticklabels():
        assert not _extent_overlap(label.get_window_extent(r), inset_box)


def _extent_overlap(a, b, tol=0.5):
    """Whether two display-space Bboxes overlap by more than ``tol`` pixels."""
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > tol) and (min(a.y1, b.y1) - max(a.y0, b.y0) > tol)


def _inside(a, b, tol=1.0):
    return a.x0 >= b.x0 - tol and a.x1 <= b.x1 + tol and a.y0 >= b.y0 - tol and a.y1 <= b.y1 + tol


def _check_layout(ax):
    """No text crosses a box or the frame, no two texts or boxes overlap, no arrow crosses a box.

    Returns the number of boxes, arrows and texts checked.
    """
    fig = ax.figure
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    boxes = [p for p in ax.patches if p.get_gid() == "box"]
    frames = [p for p in ax.patches if p.get_gid() == "frame"]
    arrows = [p for p in ax.patches if p.get_gid() == "arrow"]
    texts = [t for t in ax.texts if t.get_text()]
    box_ext = [b.get_window_extent(r) for b in boxes]
    text_ext = [t.get_window_extent(r) for t in texts] + [ax.get_legend().get_window_extent(r)]
    for e in text_ext:  # a text (or the legend) lies wholly inside a box or frame, or clear of it
        for b in box_ext + [f.get_window_extent(r) for f in frames]:
            assert _inside(e, b) or not _extent_overlap(e, b), (e, b)
    for i, a in enumerate(text_ext):
        for b in text_ext[i + 1:]:
            assert not _extent_overlap(a, b), (a, b)
    for i, a in enumerate(box_ext):
        for b in box_ext[i + 1:]:
            assert not _extent_overlap(a, b), (a, b)
    for arrow in arrows:  # sample the arrow's outline: no point strictly inside any box
        path = arrow.get_path()
        v = path.vertices[path.codes != path.CLOSEPOLY] if path.codes is not None else path.vertices
        pts = arrow.get_transform().transform(v)
        dense = np.vstack([np.linspace(p, q, 60) for p, q in zip(pts[:-1], pts[1:], strict=True)])
        for e in box_ext:
            strictly = ((dense[:, 0] > e.x0 + 2) & (dense[:, 0] < e.x1 - 2)
                        & (dense[:, 1] > e.y0 + 2) & (dense[:, 1] < e.y1 - 2))  # fmt: skip
            assert not strictly.any(), (e, dense[strictly][:3])
    return len(boxes), len(arrows), len(texts)


@pytest.fixture(scope="module")
def trackers():
    from topotrack.datasets import load_behavior_models
    from topotrack.experiments.scenario import make_sensor, make_tracker

    models = load_behavior_models()
    sensor = make_sensor(sigma_angle=3e-4)
    return {name: make_tracker(sensor, tracker=name, models=models)
            for name in ("kinematic", "behavior", "behavior-summary-w5")}  # fmt: skip


def test_tracker_stages_read_the_live_objects(trackers):
    from topotrack.experiments.scenario import make_sensor, make_tracker

    kin = tracker_stages(trackers["kinematic"])
    assert "behavior" not in kin and "classifier" not in kin
    sensor = "\n".join(kin["sensor"][1])
    assert "angular noise σ = 300 µrad (≈ 1.5 m at that range)" in sensor  # 3e-4 rad x 5 km
    assert "frame rate 2 Hz (a frame every 0.5 s)" in sensor
    assert "detection probability 2 % when stopped," in sensor and "95 % above 4 m/s" in sensor
    assert "(1.4 per km²)" in sensor  # 2 false alarms per frame over 1.2 km x 1.2 km
    assert "at most 10 kept" in "".join(kin["hypotheses"][1])
    assert "99.99 %" in "".join(kin["gating"][1])
    # another tracker, other words: nothing is typed in
    other = make_tracker(make_sensor(sigma_angle=2e-4, frame_rate=4.0), max_hypotheses=3)
    st = tracker_stages(other)
    assert "angular noise σ = 200 µrad (≈ 1.0 m at that range)" in st["sensor"][1]
    assert "frame rate 4 Hz (a frame every 0.25 s)" in st["sensor"][1]
    assert "at most 3 kept" in "".join(st["hypotheses"][1])
    beh = trackers["behavior"]
    st = tracker_stages(beh)
    model = beh.terms[0].model
    assert st["window"][1][0] == f"last 10 s: {model.n_samples} speeds"
    assert f"likelihoods × {model.temperature:.2f}," in st["classifier"][1]
    assert st["bins"][1][0] == f"counts in {model.binning['r_v']} × {model.binning['r_h']} bins"
    summary = tracker_stages(trackers["behavior-summary-w5"])
    assert "diagram" not in summary and summary["summary"][0] == "summary features"
    assert summary["window"][1][0].startswith("last 5 s: ")


@pytest.mark.parametrize("name, n_boxes", [("kinematic", 6), ("behavior", 11),
                                           ("behavior-summary-w5", 10)])
def test_block_diagram_is_laid_out_without_overlaps(trackers, name, n_boxes):
    ax = plot_block_diagram(trackers[name])
    boxes, arrows, texts = _check_layout(ax)
    assert boxes == n_boxes
    words = " ".join(t.get_text() for t in ax.texts)
    for stage in ("sensor: airborne EO", "screening and gating", "kinematic estimation (SRIF)",
                  "target-type estimation", "track score: log-likelihood ratio (LLR)",
                  "hypothesis management", "data tap"):
        assert stage in words
    # words, not code: no calls, reprs, snake_case names, module paths or "key=value"
    assert not re.search(r"[A-Za-z]\(|[a-z]_[a-z]|topotrack|\w=", words), words
    assert ("behavior estimation" in words) == name.startswith("behavior")
    assert ("persistence diagram" in words) == (name == "behavior")
    assert ax.get_title().endswith("as run here")


def test_layout_check_catches_a_text_crossing_a_box(trackers):
    ax = plot_block_diagram(trackers["kinematic"])
    ax.text(3.4, 5.0, "a label across the frame's left border", fontsize=8)
    with pytest.raises(AssertionError):
        _check_layout(ax)


def _coasting_node(track_id, misses):
    """A chain over TIMES whose nodes at the indices ``misses`` took no detection."""
    node = _node(track_id, TIMES)
    chain = []
    while node is not None:
        chain.append(node)
        node = node.parent
    for k, nd in enumerate(chain[::-1]):
        nd.measurement = -1 if k in misses else 0
    return chain[0]


def test_plot_tracks_draws_coasting_thin_and_dashed_and_breaks_the_solid_line():
    trial = _trial()
    best = [[_coasting_node(1, {3, 4})]] * len(TIMES)
    ax = plot_tracks(trial, _run(best), 10.0, legend=True)
    solid = next(ln for ln in ax.lines if ln.get_label() == "track 1")
    x = np.asarray(solid.get_xdata(), dtype=float)
    # the segments into nodes 3 and 4 are missing from the solid line, the others are there
    drawn = {(x[i], x[i + 1]) for i in range(len(x) - 1) if np.isfinite(x[i:i + 2]).all()}
    assert (TIMES[2], TIMES[3]) not in drawn and (TIMES[3], TIMES[4]) not in drawn
    assert (TIMES[4], TIMES[5]) in drawn and (TIMES[0], TIMES[1]) in drawn
    dashed = [ln for ln in ax.lines if ln.get_linestyle() not in ("-", "None")
              and ln.get_label().startswith("_")]
    assert len(dashed) == 1 and len(dashed[0].get_xdata()) == len(TIMES)
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend[-1] == "thin dashed: coasting, no detection"
    # a track that took every detection has no dashed line and no such legend entry
    ax = plot_tracks(trial, _run([[_coasting_node(1, set())]] * len(TIMES)), 10.0)
    assert "thin dashed: coasting, no detection" not in [
        t.get_text() for t in ax.get_legend().get_texts()]


def test_case_figure_has_scene_zoom_and_belief_rows_with_one_legend_per_row():
    from matplotlib.patches import Rectangle

    from topotrack.plotting.tracking import case_figure, zoom_box

    trial = _trial()
    best = [[_node(4, TIMES[: j + 1], p_speeder=np.linspace(0.5, 0.9, len(TIMES))),
             _node(5, TIMES[: j + 1])] for j in range(len(TIMES))]  # fmt: skip
    runs = {"without topology": _run(best, "kinematic"), "with topology": _run(best)}
    fig = case_figure(trial, runs, 6.0)
    scene, belief = fig.subfigs
    assert len(scene.axes) == 4 and len(belief.axes) == 2
    assert len(scene.legends) == 1 and len(belief.legends) == 1
    assert all(ax.get_legend() is None for ax in fig.axes)
    (zx, zy) = zoom_box(trial)
    zoomed = scene.axes[2]
    assert zoomed.get_xlim() == zx and zoomed.get_ylim() == zy
    assert zoomed.get_aspect() == "auto" and scene.axes[0].get_aspect() == 1.0
    box = [p for p in scene.axes[0].patches if isinstance(p, Rectangle)]
    assert [(b.get_x(), b.get_y(), b.get_width()) for b in box] == [(zx[0], zy[0], zx[1] - zx[0])]
    labels = [t.get_text() for t in scene.legends[0].get_texts()]
    assert labels == ["truth: normal", "truth: speeder", "track 4", "track 5",
                      "zoomed below (dashed box)"]
    assert [a.get_title() for a in scene.axes[:2]] == ["without topology, t = 6.0 s",
                                                       "with topology, t = 6.0 s"]


def test_plot_p_speeder_refuses_a_run_whose_term_combines_windows():
    """behavior-multi's track states are one BehaviorState per window: no single p_speeder
    to draw (an AttributeError before)."""
    import matplotlib.pyplot as plt

    from topotrack._validation import ParameterError
    from topotrack.datasets import load_behavior_models
    from topotrack.experiments.intersection_trial import simulate_trial, track_trial
    from topotrack.plotting.tracking import plot_p_speeder

    trial, keep, scans, sensor = simulate_trial(0, lead_time=4.0, duration_after=4.0)
    run = track_trial(trial, keep, scans, sensor, tracker="behavior-multi",
                      models=load_behavior_models())
    try:
        with pytest.raises(ParameterError, match=r"^run must be of a tracker with one behavior"):
            plot_p_speeder(trial, run, trial.t_intersection)
    finally:
        plt.close("all")
