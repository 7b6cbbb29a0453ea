"""Figures of the tracker case study (paper Figs. 20-25): block diagrams, scenario, tracks.

Every helper takes ``ax=None`` and returns the axes; none changes global style.
"""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Rectangle
from matplotlib.path import Path

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_positive,
    check_real,
)

from . import COLORS, axis_label, new_axes

__all__ = [
    "TRACK_COLORS",
    "case_figure",
    "plot_block_diagram",
    "plot_p_speeder",
    "plot_scenario",
    "scenario_legend",
    "plot_tracks",
    "track_colors",
    "track_history",
    "tracker_stages",
    "zoom_box",
]

TRACK_COLORS = ("#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2", "#bcbd22")
"""Track colours, assigned to track ids in the order they first appear."""


def _num(x, digits=2):
    """A parameter as a reader writes it: ``2`` not ``2.0``; ``0.05``; ``300``."""
    return f"{float(x):.{digits}g}"


def tracker_stages(mht):
    """The stages of a tracker in a tracking engineer's words, with its live parameters in units.

    Everything is read from the tracker object (its sensor, detection model, motion model,
    stopped mode and score terms), so the block diagrams (:func:`plot_block_diagram`) cannot
    drift from the code.

    Parameters
    ----------
    mht : MultipleHypothesisTracker
        E.g. :func:`~topotrack.experiments.scenario.make_tracker`.

    Returns
    -------
    dict of str to (str, list of str)
        Stage key to ``(heading, lines)``. Keys ``sensor``, ``data tap``, ``gating``,
        ``kinematic``, ``target type``, ``score``, ``hypotheses``; with a behavior term
        also ``behavior``, ``window``, ``classifier`` and the features: ``diagram`` and
        ``bins`` (persistence model) or ``summary`` (mean / max speed model).
    """
    from topotrack.tracking import MultipleHypothesisTracker

    if not isinstance(mht, MultipleHypothesisTracker):
        raise ParameterError(f"mht must be a MultipleHypothesisTracker (e.g. make_tracker()), "
                             f"got {type(mht).__name__} {mht!r}"[:200])  # fmt: skip
    s, det, m = mht.sensor, mht.sensor.detection, mht.motion
    slant = float(np.linalg.norm(s.platform_position(0.0) - np.array([*s.center, 0.0])))
    side = 2.0 * s.footprint_half_width / 1e3
    clutter = s.clutter_rate if mht.clutter_rate is None else mht.clutter_rate
    stopped = mht.stopped_mode
    terms = [t for t in mht.terms if hasattr(t, "model")]
    moving = (f"moving: damped velocity, time constant {_num(m.time_constant)} s,"
              if hasattr(m, "time_constant") else "moving: constant velocity,")
    stages = {
        "sensor": ("sensor: airborne EO", [
            f"orbit radius {s.orbit_radius / 1e3:.1f} km at {s.altitude / 1e3:.1f} km altitude",
            f"slant range to the scene {slant / 1e3:.1f} km",
            f"frame rate {_num(s.frame_rate)} Hz (a frame every {_num(1 / s.frame_rate)} s)",
            f"angular noise σ = {_num(s.sigma_angle * 1e6, 3)} µrad "
            f"(≈ {s.sigma_angle * slant:.1f} m at that range)",
            f"detection probability {100 * det.p_min:.0f} % when stopped,",
            f"{100 * det.p_max:.0f} % above {_num(2 * det.v_ref)} m/s",
            f"clutter: {_num(clutter)} false alarms per frame, uniform",
            f"over the {side:.1f} km × {side:.1f} km footprint ({clutter / side**2:.1f} per km²)",
        ]),
        "data tap": ("data tap (upstream)", [
            "line-of-sight angles", "(azimuth, elevation)", "of every detection"]),
        "gating": ("screening and gating", [
            "each track takes only the detections",
            "inside its χ² gate on the angle residual",
            f"(2 degrees of freedom; {100 * mht.gate_probability:.2f} % of",
            "the track's own detections pass)",
        ]),
        "kinematic": ("kinematic estimation (SRIF)", [
            "square-root information filter,",
            f"Gauss-Newton angle update (≤ {mht.max_iterations} iterations)",
            moving,
            f"acceleration noise {_num(m.noise_intensity)} m²/s³",
            *([] if stopped is None else
              [f"stopped mode: below {_num(stopped.stop_speed)} m/s a car may stand"]),
            f"new track: speed σ {_num(mht.initial_speed_sigma)} m/s per axis",
        ]),
        "target type": ("target-type estimation", [
            "not used here: the scenario", "has no target-type features"]),
        "score": ("track score: log-likelihood ratio (LLR)", [
            "sum of the LLR changes of every scan: detection or miss, kinematic residual fit"
            + (", behavior" if terms else ""),
            f"tentative track confirmed at {mht.confirm_threshold:+.1f}, deleted at "
            f"{mht.delete_threshold:+.1f} (sequential probability ratio test)".replace("-", "−"),
            f"confirmed track deleted when {_num(mht.deletion_drop)} below its best score",
        ]),
        "hypotheses": ("hypothesis management", [
            "per hypothesis: tracks and gated detections split into independent clusters; each",
            "cluster's best assignments (Murty); a detection no track takes starts a new track",
            f"new targets expected: {_num(mht.birth_rate)} per frame",
            f"hypotheses ranked by the sum of their track scores; at most {mht.max_hypotheses}"
            " kept",
            "output: the confirmed tracks of the best hypothesis",
        ]),
    }
    for term in terms[:1]:
        model = term.model
        smoother = getattr(term, "smoother", None)
        stages["behavior"] = ("behavior estimation", [
            "recursive Bayes over (normal, speeder),",
            f"prior {term.prior[0]:.2g} / {term.prior[1]:.2g}, updated every "
            f"{_num(term.update_interval)} s",
            f"on the last {_num(term.window)} s of the track",
            *(["overlapping windows discounted:", "each second of speed counts once"]
              if term.overlap_discount else []),
        ])
        stages["window"] = ("speed window", [
            f"last {_num(term.window)} s: {model.n_samples} speeds",
            f"at {_num(model.frame_rate)} Hz, " + ("smoothed" if smoother else "filtered"),
            *(["(constant velocity,", f"q = {_num(smoother.motion.noise_intensity)} m²/s³)"]
              if smoother is not None else []),
        ])
        if model.features == "persistence":
            b = model.binning
            stages["diagram"] = ("persistence diagram", [
                "0-dim sublevel sets", "of the speeds,", "augmented"])
            stages["bins"] = ("binned features", [
                f"counts in {b['r_v']} × {b['r_h']} bins", "of (birth, lifetime)",
                *(["zero lifetimes in", "a row of their own"] if b.get("zero_row") else [])])
        else:
            stages["summary"] = ("summary features", ["mean and maximum", "speed of the window"])
        stages["classifier"] = ("classifier", [
            "logistic regression;",
            "tempering: its log-",
            f"likelihoods × {model.temperature:.2f},",
            "fitted on held-out",
            "windows so that the",
            "probabilities are",
            "calibrated",
        ])
    return stages


_BOX_STYLE = {
    "stage": {"fc": "#e8eef7", "ec": "0.3", "ls": "-"},
    "sensor": {"fc": "#fdf1e0", "ec": "0.3", "ls": "-"},
    "score": {"fc": "#e7f4e4", "ec": "0.3", "ls": "-"},
    "behavior": {"fc": "#fbe3e3", "ec": COLORS["aggressive"], "ls": "-"},
    "unused": {"fc": "white", "ec": "0.55", "ls": "--"},
}
_HEAD, _BODY, _LINE = 8.5, 7.5, 0.128  # font sizes (pt), body line height (inches)


def _diagram_box(ax, x0, x1, top, bottom, heading, lines, kind="stage"):
    """A rounded stage box (inches, y up) with a bold heading and its lines; returns its rect."""
    style = _BOX_STYLE[kind]
    ax.add_patch(FancyBboxPatch((x0, bottom), x1 - x0, top - bottom, gid="box",
                                boxstyle="round,pad=0,rounding_size=0.08", fc=style["fc"],
                                ec=style["ec"], ls=style["ls"], lw=1.0))  # fmt: skip
    gray = "0.45" if kind == "unused" else "k"
    n = len(lines) + 1
    y = (top + bottom) / 2 + (n - 1) * _LINE / 2 + 0.03
    ax.text((x0 + x1) / 2, y, heading, ha="center", va="center", fontsize=_HEAD,
            fontweight="bold", color=gray)  # fmt: skip
    if lines:
        ax.text((x0 + x1) / 2, y - _LINE * 0.62, "\n".join(lines), ha="center", va="top",
                fontsize=_BODY, color=gray, linespacing=1.2)  # fmt: skip
    return x0, x1, top, bottom


def _diagram_arrow(ax, points, label=None, at=None, ha="left", rotation=0, color="0.25"):
    """An arrow along the polyline ``points`` (inches), its head at the last point."""
    ax.add_patch(FancyArrowPatch(path=Path(points), arrowstyle="-|>", mutation_scale=11,
                                 color=color, lw=1.1, gid="arrow"))  # fmt: skip
    if label:
        ax.text(*at, label, ha=ha, va="center", fontsize=_BODY, color=color,
                rotation=rotation, linespacing=1.2)  # fmt: skip


def plot_block_diagram(mht, *, ax=None, title=None):
    """Block diagram of a tracker, in the stage words of the paper's Figs. 20 and 21.

    The sensor feeds its detections (the data tap) through screening and gating into data
    association, drawn as the paper does: nested inverse problems. Hypothesis management
    pairs tracks with detections; the kinematic estimation (SRIF) and, with a behavior term,
    the behavior estimation return LLR changes, summed into the track score that ranks and
    prunes the hypotheses. With a behavior term the extra branch is drawn in red: the
    track's smoothed speed window, its persistence diagram, the binned features, the
    classifier (tempered log-likelihoods) and the recursive behavior estimate. The words and
    parameters are :func:`tracker_stages` of ``mht``.

    The diagram is laid out in inches: without ``ax`` it gets a figure of its own size
    (13 in wide), with ``ax`` the axes should have that shape.

    Parameters
    ----------
    mht : MultipleHypothesisTracker
        The tracker drawn (e.g. :func:`~topotrack.experiments.scenario.make_tracker`).
    ax : matplotlib Axes, default=None
    title : str, default=None
        Default names the tracker and the paper's figure.

    Returns
    -------
    Axes
    """
    st = tracker_stages(mht)
    behavior = "behavior" in st
    width, height = 13.0, (7.75 if behavior else 5.95)
    if ax is None:
        fig = plt.figure(figsize=(width, height + 0.45))
        ax = fig.add_axes((0.0, 0.0, 1.0, height / (height + 0.45)))
    ax.set_xlim(0.0, width)
    ax.set_ylim(0.0, height)
    ax.axis("off")

    def y(d):  # inches below the top
        return height - d

    row1 = (0.8, 1.7)
    row2 = (2.4, 3.85)
    row3 = (4.5, 5.85)
    row4 = (6.5, 7.55) if behavior else (4.55, 5.75)
    # the data-association frame, holding the nested estimators, the score and the hypotheses
    ax.add_patch(FancyBboxPatch((3.4, y(row4[1] + 0.1)), 12.9 - 3.4, row4[1] + 0.1 - 0.15,
                                boxstyle="round,pad=0,rounding_size=0.12", fc="#f7f7f7",
                                ec="0.4", lw=1.2, ls="--", gid="frame"))  # fmt: skip
    ax.text((3.4 + 12.9) / 2, y(0.45), "data association: nested inverse problems "
            "(multiple hypothesis tracking)", ha="center", va="center", fontsize=9.5,
            fontweight="bold")  # fmt: skip

    # sensor, data tap, screening and gating (left, outside data association)
    _diagram_box(ax, 0.05, 3.1, y(0.5), y(2.15), *st["sensor"], kind="sensor")
    _diagram_box(ax, 0.05, 3.1, y(row4[0]), y(row4[1]), *st["gating"])
    _diagram_arrow(ax, [(0.5, y(2.15)), (0.5, y(row4[0]))])
    head, lines = st["data tap"]
    ax.text(0.65, y(2.35), head, ha="left", va="top", fontsize=_BODY, fontweight="bold",
            color="0.25")  # fmt: skip
    ax.text(0.65, y(2.35) - _LINE * 1.1, "\n".join(lines), ha="left", va="top", fontsize=_BODY,
            color="0.25", linespacing=1.2)  # fmt: skip
    ax.legend(handles=[
        FancyBboxPatch((0, 0), 1, 1, **_BOX_STYLE["unused"], label="in the paper's tracker,\n"
                       "not used in this scenario"),
        *([FancyBboxPatch((0, 0), 1, 1, fc=_BOX_STYLE["behavior"]["fc"],
                          ec=_BOX_STYLE["behavior"]["ec"],
                          label="behavior branch\n(added to the tracker\nof Fig. 20)")]
          if behavior else []),
    ], loc="upper left", bbox_to_anchor=(0.6, y(row4[0] - (1.75 if behavior else 1.05))),
        bbox_transform=ax.transData, fontsize=_BODY, handlelength=1.6, labelspacing=0.9,
        borderaxespad=0.0)  # fmt: skip
    mid4 = y(sum(row4) / 2)
    _diagram_arrow(ax, [(3.1, mid4), (4.85, mid4)], "gated\ndetections", at=(3.55, mid4 + 0.2))

    # track score (top), estimators (middle), hypothesis management (bottom)
    _diagram_box(ax, 3.65, 12.0, y(row1[0]), y(row1[1]), *st["score"], kind="score")
    _diagram_box(ax, 4.85, 12.0, y(row4[0]), y(row4[1]), *st["hypotheses"], kind="score")
    if behavior:
        _diagram_box(ax, 3.65, 6.45, y(row2[0]), y(row2[1]), *st["kinematic"])
        _diagram_box(ax, 6.85, 8.65, y(row2[0]), y(row2[1]), *st["target type"], kind="unused")
        _diagram_box(ax, 9.05, 12.0, y(row2[0]), y(row2[1]), *st["behavior"], kind="behavior")
    else:
        _diagram_box(ax, 3.65, 7.3, y(row2[0]), y(row2[1]), *st["kinematic"])
        _diagram_box(ax, 8.3, 12.0, y(row2[0]), y(row2[1]), *st["target type"], kind="unused")
    _diagram_arrow(ax, [(5.1, y(row4[0])), (5.1, y(row2[1]))], "track–detection\npairs",
                   at=(5.22, y(row4[0] - 0.32)))  # fmt: skip
    _diagram_arrow(ax, [(4.9, y(row2[0])), (4.9, y(row1[1]))], "kinematic LLR change,\n"
                   "every frame", at=(5.02, y((row1[1] + row2[0]) / 2)))  # fmt: skip
    mid1 = y(sum(row1) / 2)
    _diagram_arrow(ax, [(12.0, mid1), (12.35, mid1), (12.35, mid4), (12.0, mid4)],
                   "track scores", at=(12.55, (mid1 + mid4) / 2), ha="center", rotation=90)
    if behavior:
        red = COLORS["aggressive"]
        term = next(t for t in mht.terms if hasattr(t, "model"))
        chain = ["window", "diagram", "bins"] if "diagram" in st else ["window", "summary"]
        widths = [1.4, 1.5, 1.4] if len(chain) == 3 else [1.4, 3.13]
        x = 5.4
        for k, key in enumerate([*chain, "classifier"]):
            w = widths[k] if k < len(chain) else 12.0 - x
            _diagram_box(ax, x, x + w, y(row3[0]), y(row3[1]), *st[key], kind="behavior")
            if k:
                _diagram_arrow(ax, [(x - 0.23, y(sum(row3) / 2)), (x, y(sum(row3) / 2))],
                               color=red)
            x += w + 0.23
        _diagram_arrow(ax, [(6.1, y(row2[1])), (6.1, y(row3[0]))], "the track's own\n"
                       "SRIF estimates", at=(6.22, y((row2[1] + row3[0]) / 2)), color=red)
        _diagram_arrow(ax, [(11.2, y(row3[0])), (11.2, y(row2[1]))], "tempered class\n"
                       "log-likelihoods", at=(11.08, y((row2[1] + row3[0]) / 2)), ha="right",
                       color=red)  # fmt: skip
        _diagram_arrow(ax, [(10.5, y(row2[0])), (10.5, y(row1[1]))], "behavior LLR change,\n"
                       f"every {_num(term.update_interval)} s",
                       at=(10.62, y((row1[1] + row2[0]) / 2)), color=red)  # fmt: skip
    ax.set_title(title or (
        "MHT tracker with topological behavior features (paper, Fig. 21), as run here"
        if behavior else "MHT tracker without behavior features (paper, Fig. 20), as run here"),
        fontsize=12)  # fmt: skip
    return ax


_LANES = {0: "right", 1: "left"}


_TRIAL_FIELDS = ("times", "positions", "speeds", "behavior", "behavior_names", "driver_params",
                 "lanes", "turns", "roads", "t_intersection")


def _check_trial(trial, keep=None):
    """``(trial, keep)``: an intersection trial and a bool mask of its times (None: all)."""
    if not all(hasattr(trial, f) for f in _TRIAL_FIELDS):
        raise ParameterError(f"trial must be an IntersectionTrial (from simulate_trial or "
                             f"intersection_scenario), got {type(trial).__name__}")  # fmt: skip
    n = len(trial.times)
    if keep is None:
        return trial, np.ones(n, dtype=bool)
    keep = np.asarray(keep)
    if keep.dtype != bool or keep.shape != (n,) or not keep.any():
        raise ParameterError(f"keep must be a bool mask of the trial's {n} times, not all "
                             f"False, got {keep.dtype} of shape {keep.shape}")  # fmt: skip
    return trial, keep


def _check_run(run, name="run"):
    if not all(hasattr(run, f) for f in ("tracker", "results", "best_tracks")) or \
            not len(run.results):
        raise ParameterError(f"{name} must be a TrialRun (from track_trial), got "
                             f"{type(run).__name__}")  # fmt: skip
    return run


def _check_limits(lim, name, *, optional=False):
    """``(low, high)`` with low < high (or None, the caller's default, where ``optional``)."""
    if lim is None and optional:
        return None
    lim = check_array(lim, name, shape=(2,))
    if not lim[0] < lim[1]:
        raise ParameterError(f"{name} must be (low, high) with low < high, got {tuple(lim)}")
    return lim


def _exit_words(turn, end):
    """``"straight on, leaves east"`` from a turn and the path's last (east, north) point."""
    way = ("east" if end[0] > 0 else "west") if abs(end[0]) >= abs(end[1]) else (
        "north" if end[1] > 0 else "south")
    return f"{'straight on' if turn == 'straight' else 'turns ' + turn}, leaves {way}"


def scenario_legend(trial, keep=None):
    """What each car does, in words: ``[label of car 0, label of car 1, label of the stop]``.

    Lane, way out (from the path's last point) and top speed (the trial's SUMO speeds over
    ``keep``), then the driver as drawn: desired speed (SUMO's speed factor, a multiple of
    the speed limit) and largest acceleration; last the stop: both cars' distance when the
    light turns green, and when.
    """
    trial, keep = _check_trial(trial, keep)
    k = int(np.argmin(np.abs(trial.times - trial.t_intersection)))
    out = []
    for i in range(2):
        who = "speeder" if trial.behavior[i] == 1 else "normal driver"
        driver = trial.driver_params[i]
        out.append(f"{who}: {_LANES.get(int(trial.lanes[i]), str(trial.lanes[i]))} lane, "
                   f"{_exit_words(trial.turns[i], trial.positions[i, keep][-1])}, "
                   f"top speed {trial.speeds[i, keep].max():.1f} m/s;\n"
                   f"wants {driver['speedFactor']:.2f} × the speed limit, accelerates at up to "
                   f"{driver['accel']:.1f} m/s²")  # fmt: skip
    gap = float(np.linalg.norm(trial.positions[0, k, :2] - trial.positions[1, k, :2]))
    out.append(f"both waiting at the red light, {gap:.1f} m apart;\n"
               f"the light turns green at t = {trial.t_intersection:.1f} s")
    return out


def plot_scenario(trial, sensor, *, ax=None, keep=None, radius=80.0):
    """The intersection, both vehicles' paths, and the direction and range of the platform.

    The legend (below the axes) says what each car does (:func:`scenario_legend`); a dot
    marks each car when the light turns green. The platform (``sensor``) orbits kilometres
    away; an arrow from the intersection points to its position at the first frame,
    labelled with its slant range and elevation, and an inset (upper right, over the empty
    quadrant) draws its orbit and line of sight in km.
    """
    trial, keep = _check_trial(trial, keep)
    if not all(hasattr(sensor, f) for f in ("platform_position", "center", "orbit_radius")):
        raise ParameterError(f"sensor must be an AirborneEOSensor (e.g. make_sensor()), got "
                             f"{type(sensor).__name__}")  # fmt: skip
    radius = check_positive(radius, "radius")
    ax = new_axes(ax, figsize=(6.4, 7.4))
    words = scenario_legend(trial, keep)
    for road in trial.roads:
        ax.plot(road[:, 0], road[:, 1], color="0.75", lw=1.0, zorder=1)
    ax.plot([], [], color="0.75", lw=1.0, label="lane centre lines")
    k = int(np.argmin(np.abs(trial.times - trial.t_intersection)))
    for i in range(2):
        name = trial.behavior_names[int(trial.behavior[i])]
        p = trial.positions[i, keep]
        ax.plot(p[:, 0], p[:, 1], color=COLORS[name], lw=2.0, label=words[i], zorder=3)
        ax.plot(*trial.positions[i, k, :2], "o", color=COLORS[name], ms=6, zorder=4)
    ax.plot([], [], "o", color="0.3", label=words[2])
    t0 = float(trial.times[keep][0])
    s = sensor.platform_position(t0)
    d = s[:2] - sensor.center
    u = d / np.linalg.norm(d)
    slant = float(np.linalg.norm(s - np.array([*sensor.center, 0.0])))
    elev = float(np.degrees(np.arctan2(s[2], np.linalg.norm(d))))
    a = 0.55 * radius * u
    ax.annotate("", xy=a, xytext=(0, 0), arrowprops={"arrowstyle": "-|>", "color": "k"})
    below = np.array([u[1], -u[0]]) if u[0] >= 0 else np.array([-u[1], u[0]])
    ax.annotate(f"to the platform:\n{slant / 1000:.1f} km, {elev:.0f}° up", xy=0.75 * a,
                xytext=tuple(24 * below), textcoords="offset points", fontsize=8,
                ha="center", va="center")  # fmt: skip
    # inset: the platform's orbit and line of sight, in km, over the empty upper right
    ins = ax.inset_axes([0.62, 0.6, 0.36, 0.36])
    a = np.linspace(0.0, 2.0 * np.pi, 200)
    ins.plot(sensor.orbit_radius * np.cos(a) / 1e3, sensor.orbit_radius * np.sin(a) / 1e3,
             color="0.6", lw=0.8)  # fmt: skip
    ins.plot([sensor.center[0] / 1e3, s[0] / 1e3], [sensor.center[1] / 1e3, s[1] / 1e3],
             color="k", lw=0.8, ls="--")  # fmt: skip
    ins.plot(s[0] / 1e3, s[1] / 1e3, "k^", ms=5)
    ins.plot(*(sensor.center / 1e3), "s", color="0.3", ms=4)
    ins.set_aspect("equal")
    ins.set_title("platform orbit, seen from above", fontsize=7)
    ins.set_xlabel(axis_label("east", "km"), fontsize=6, labelpad=1)
    ins.set_ylabel(axis_label("north", "km"), fontsize=6, labelpad=1)
    ins.tick_params(labelsize=6, pad=1)
    ins.set_facecolor("white")
    ax.plot([], [], "k^", ms=5, ls="none",
            label="inset: the platform at the first frame, its orbit (grey)\n"
                  "and line of sight (dashed) to the scene (square)")  # fmt: skip
    ax.set_xlim(-radius, radius)
    ax.set_ylim(-radius, radius)
    ax.set_aspect("equal")
    ax.set_xlabel(axis_label("east", "m"))
    ax.set_ylabel(axis_label("north", "m"))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.11), fontsize=8, labelspacing=0.8)
    ax.set_title("Scenario: a speeder and a normal driver at a red light,\n"
                 "observed by airborne EO")
    return ax


def track_history(node):
    """``(times, states)`` of a track node's whole parent chain, oldest first."""
    if not all(hasattr(node, f) for f in ("time", "mean", "parent")):
        raise ParameterError(f"node must be a track node (time, mean, parent; e.g. of "
                             f"TrialRun.best_tracks), got {type(node).__name__}")  # fmt: skip
    times, states = [], []
    while node is not None:
        times.append(node.time)
        states.append(node.mean)
        node = node.parent
    return np.array(times[::-1]), np.array(states[::-1])


def track_colors(runs):
    """``{track_id: colour}`` for the confirmed tracks of ``runs``, in order of appearance."""
    if isinstance(runs, (str, bytes)) or not hasattr(runs, "__iter__"):
        raise ParameterError(f"runs must be a sequence of TrialRun, got {type(runs).__name__}")
    runs = [_check_run(r, f"runs[{i}]") for i, r in enumerate(runs)]
    ids = []
    for run in runs:
        for tracks in run.best_tracks:
            for nd in tracks:
                if nd.confirmed and nd.track_id not in ids:
                    ids.append(nd.track_id)
    return {tid: TRACK_COLORS[i % len(TRACK_COLORS)] for i, tid in enumerate(ids)}


def _detected(node):
    """Whether a track node took a detection (``measurement`` is the row taken, -1 a miss)."""
    row = getattr(node, "measurement", None)
    return row is None or int(row) >= 0


def zoom_box(trial, *, before=25.0, after=30.0, margin=3.5):
    """``(xlim, ylim)`` around where the two cars wait: the stop line, the lanes well apart.

    From the cars' positions when the light turns green: east from ``before`` metres behind
    the rear car to ``after`` metres past the front one, north ``margin`` metres beyond the
    outer lanes (about 10 m for two lanes 3.2 m apart).
    """
    trial, _ = _check_trial(trial)
    before, after, margin = (check_real(v, name, minimum=0.0) for v, name in (
        (before, "before"), (after, "after"), (margin, "margin")))
    k = int(np.argmin(np.abs(trial.times - trial.t_intersection)))
    x, y = trial.positions[:, k, 0], trial.positions[:, k, 1]
    return ((float(x.min()) - before, float(x.max()) + after),
            (float(y.min()) - margin, float(y.max()) + margin))


def _fitted_ylim(trial, keep, xlim, margin=10.0, minimum=25.0):
    """North limits holding the truth inside ``xlim``, at least ``minimum`` metres tall."""
    p = trial.positions[:, keep, :2].reshape(-1, 2)
    inside = p[(p[:, 0] >= xlim[0]) & (p[:, 0] <= xlim[1]), 1]
    lo, hi = (float(inside.min()), float(inside.max())) if inside.size else (-10.0, 10.0)
    lo, hi = lo - margin, hi + margin
    if hi - lo < minimum:
        mid = (lo + hi) / 2
        lo, hi = mid - minimum / 2, mid + minimum / 2
    return lo, hi


def plot_tracks(trial, run, t, *, ax=None, keep=None, colors=None, xlim=(-50.0, 50.0),
                ylim=None, title=None, aspect="equal", legend=True):
    """The best hypothesis's confirmed tracks at time ``t`` over the truth.

    Each track is drawn over its whole history as that hypothesis sees it, so a later
    correction of an old association shows. Where a track took no detection (it coasted
    on its prediction: cars are hardly detected while slow or waiting) its line is thin
    and dashed, so the stretches the detections decided stand out; a dot marks where
    each track is at ``t``.

    Parameters
    ----------
    trial, run
        The trial and one tracker's run on it (``run.results``, ``run.best_tracks``).
    t : float
        Seconds; the scan at or after ``t`` is drawn.
    ax : matplotlib Axes, default=None
    keep : boolean array, default=None
        Truth samples drawn (the trial's tracked span).
    colors : dict, default=None
        Track id to colour (:func:`track_colors`).
    xlim : (float, float), default=(-50, 50)
        East, metres.
    ylim : (float, float), default=None
        North, metres; None: the truth inside ``xlim`` with 10 m to spare.
    aspect : {"equal", "auto"}, default="equal"
        "auto" stretches north (a zoom where the lanes must lie far apart).
    legend : bool, default=True
        Draw the axes' own legend (:func:`case_figure` draws one per row instead).

    Returns
    -------
    Axes
    """
    trial, keep = _check_trial(trial, keep)
    run = _check_run(run)
    t = check_real(t, "t")
    xlim, ylim = _check_limits(xlim, "xlim"), _check_limits(ylim, "ylim", optional=True)
    if not isinstance(aspect, str) or aspect not in ("equal", "auto"):
        raise ParameterError(f"aspect must be 'equal' or 'auto', got {type(aspect).__name__} "
                             f"{aspect!r}")  # fmt: skip
    legend = check_bool(legend, "legend")
    ax = new_axes(ax, figsize=(5.0, 4.5))
    colors = track_colors([run]) if colors is None else colors
    if ylim is None:
        ylim = _fitted_ylim(trial, keep, xlim)
    times = np.array([r.time for r in run.results])
    k = int(np.searchsorted(times, t - 1e-9))
    k = min(k, len(times) - 1)
    for road in trial.roads:
        ax.plot(road[:, 0], road[:, 1], color="0.85", lw=0.8, zorder=1)
    now = trial.times[keep] <= times[k] + 1e-9
    for i in range(2):
        p = trial.positions[i, keep][now]
        b = int(trial.behavior[i])
        ax.plot(p[:, 0], p[:, 1], color=COLORS[trial.behavior_names[b]], lw=5.0, alpha=0.25,
                label="truth: " + ("speeder" if b == 1 else "normal"), zorder=2)  # fmt: skip
    coasted = False
    for nd in sorted(run.best_tracks[k], key=lambda n: n.track_id):
        if not nd.confirmed:
            continue
        _, st = track_history(nd)
        seen = []
        node = nd
        while node is not None:
            seen.append(_detected(node))
            node = node.parent
        seen = np.array(seen[::-1])
        color = colors.get(nd.track_id, "k")
        solid = st[:, :2]
        if not seen[1:].all():
            coasted = True
            ax.plot(st[:, 0], st[:, 1], color=color, lw=0.9, ls=(0, (2, 2)), alpha=0.6,
                    zorder=3)  # fmt: skip
            # break the solid line before every node that took no detection
            pieces = []
            for j in range(1, len(st)):
                if seen[j]:
                    pieces += [st[j - 1, :2], st[j, :2], [np.nan, np.nan]]
            solid = np.array(pieces) if pieces else np.full((1, 2), np.nan)
        ax.plot(solid[:, 0], solid[:, 1], color=color, lw=1.4, label=f"track {nd.track_id}",
                zorder=3)  # fmt: skip
        ax.plot(st[-1, 0], st[-1, 1], "o", color=color, ms=4, zorder=4)
    if coasted:
        ax.plot([], [], color="0.3", lw=0.9, ls=(0, (2, 2)),
                label="thin dashed: coasting, no detection")  # fmt: skip
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect(aspect)
    ax.set_xlabel(axis_label("east", "m"))
    ax.set_ylabel(axis_label("north", "m"))
    if legend:
        ax.legend(loc="upper left", fontsize=7)
    ax.set_title(title or f"{run.tracker}, t = {times[k]:.1f} s")
    return ax


def case_figure(trial, runs, t, *, keep=None, colors=None, zoom=None, figsize=(12.0, 9.0)):
    """Figs. 23-25: the trackers' best hypotheses at time ``t``, whole scene, stop line, P(speeder).

    One column per run (e.g. without and with topology). Top row: the scene (60 m of road
    either side of the intersection, true scale) with the zoomed region outlined; middle
    row: that region, around where the cars wait at the stop line (:func:`zoom_box`), its
    north axis stretched so the lanes 3.2 m apart lie far apart on the page; bottom row:
    each track's P(speeder) (:func:`plot_p_speeder`). One legend per row of panels, outside
    the data.

    Parameters
    ----------
    trial
        The trial (:func:`~topotrack.experiments.intersection_trial.simulate_trial`).
    runs : mapping of str to run
        Column title to the tracker's run, e.g. ``{"without topology": kin, "with topology":
        beh}``.
    t : float
        Seconds.
    keep : boolean array, default=None
    colors : dict, default=None
        Track id to colour; default :func:`track_colors` of all runs (one id, one colour).
    zoom : ((float, float), (float, float)), default=None
        ``(xlim, ylim)`` of the middle row; default :func:`zoom_box`.
    figsize : (float, float), default=(12, 9)

    Returns
    -------
    Figure
    """
    _check_trial(trial, keep)
    if not isinstance(runs, Mapping) or not runs:
        got = "an empty mapping" if isinstance(runs, Mapping) else type(runs).__name__
        raise ParameterError(f"runs must be a non-empty mapping of column title to TrialRun, "
                             f"got {got}")
    runs = {label: _check_run(run, f"runs[{label!r}]") for label, run in runs.items()}
    figsize = tuple(float(v) for v in check_array(figsize, "figsize", shape=(2,), minimum=0.0,
                                                  open_minimum=True))  # fmt: skip
    colors = track_colors(list(runs.values())) if colors is None else colors
    zx, zy = zoom_box(trial) if zoom is None else zoom
    fig = plt.figure(figsize=figsize, layout="constrained")
    scene, belief = fig.subfigures(2, 1, height_ratios=[1.9, 1.0])
    axes = scene.subplots(2, len(runs), squeeze=False, gridspec_kw={"height_ratios": [0.6, 1.0]})
    lower = belief.subplots(1, len(runs), squeeze=False)[0]
    for j, (label, run) in enumerate(runs.items()):
        times = np.array([r.time for r in run.results])
        now = times[min(int(np.searchsorted(times, t - 1e-9)), len(times) - 1)]
        top = plot_tracks(trial, run, t, ax=axes[0, j], keep=keep, colors=colors, legend=False,
                          xlim=(-60.0, 60.0), title=f"{label}, t = {now:.1f} s")
        top.add_patch(Rectangle((zx[0], zy[0]), zx[1] - zx[0], zy[1] - zy[0], fill=False,
                                ec="0.25", lw=0.9, ls="--", zorder=5))  # fmt: skip
        plot_tracks(trial, run, t, ax=axes[1, j], keep=keep, colors=colors, legend=False,
                    xlim=zx, ylim=zy, aspect="auto",
                    title=f"{label}: the stop line, north stretched")
        plot_p_speeder(trial, run, t, ax=lower[j], colors=colors, legend=False)
    for ax in (*axes[:, 1:].ravel(), *lower[1:]):
        ax.set_ylabel("")
    handles = {}
    for ax in axes.ravel():
        for line in ax.get_lines():
            if not line.get_label().startswith("_"):
                handles.setdefault(line.get_label(), line)
    order = sorted(handles, key=lambda n: (not n.startswith("truth"), "coasting" in n,
                                           n))  # fmt: skip
    handles["zoomed below (dashed box)"] = Rectangle((0, 0), 1, 1, fill=False, ec="0.25",
                                                     ls="--")  # fmt: skip
    order.append("zoomed below (dashed box)")
    scene.legend([handles[n] for n in order], order, loc="outside right upper", fontsize=8)
    below = {}
    for ax in lower:
        for line in ax.get_lines():
            if not line.get_label().startswith("_"):
                below.setdefault(line.get_label(), line)
    belief.legend(list(below.values()), list(below), loc="outside right upper", fontsize=8)
    return fig


def plot_p_speeder(trial, run, t, *, ax=None, colors=None, title=None, legend=True):
    """Each confirmed track's P(speeder) over time, as the best hypothesis at ``t`` sees it.

    Without a behavior term it is 0.5 for every track (as in the paper): one line, labelled
    so. A solid vertical line marks the moment ``t``, a dashed one the green light.
    """
    legend = check_bool(legend, "legend")
    trial, _ = _check_trial(trial)
    run = _check_run(run)
    t = check_real(t, "t")
    ax = new_axes(ax, figsize=(5.0, 3.0))
    colors = track_colors([run]) if colors is None else colors
    times = np.array([r.time for r in run.results])
    k = min(int(np.searchsorted(times, t - 1e-9)), len(times) - 1)
    confirmed = [nd for nd in sorted(run.best_tracks[k], key=lambda n: n.track_id)
                 if nd.confirmed]
    has_term = any(nd.term_states for nd in confirmed)
    if has_term and not all(hasattr(nd.term_states[0], "p_speeder")
                            for nd in confirmed if nd.term_states):
        raise ParameterError(
            "run must be of a tracker with one behavior term (its track states carry "
            "p_speeder); this run's first score term keeps "
            f"{type(next(nd for nd in confirmed if nd.term_states).term_states[0]).__name__} "
            "states (several windows combined: read their P(speeder) from run.p_speeder)")
    if not has_term:
        ax.plot([times[0], times[k]], [0.5, 0.5], color="0.3", lw=1.5,
                label="every track: 0.5 (no behavior term)")
    for nd in confirmed if has_term else ():
        tt, p = [], []
        node = nd
        while node is not None:
            tt.append(node.time)
            p.append(node.term_states[0].p_speeder if node.term_states else 0.5)
            node = node.parent
        ax.plot(tt[::-1], p[::-1], color=colors.get(nd.track_id, "k"), drawstyle="steps-post",
                label=f"track {nd.track_id}")  # fmt: skip
    ax.axvline(trial.t_intersection, color="0.5", ls="--", lw=1.0, label="light turns green")
    ax.axvline(times[k], color="k", lw=0.8, label=f"this moment ({times[k]:.1f} s)")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlim(times[0], times[-1])
    ax.set_xlabel(axis_label("time", "s"))
    ax.set_ylabel("P(speeder)")
    if legend:
        ax.legend(loc="upper left", fontsize=7)
    ax.set_title(title or ("with topology: each track's P(speeder)" if has_term
                           else "without topology: no behavior estimate"))
    return ax
