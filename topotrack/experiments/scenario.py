r"""The paper's tracking setup: the airborne EO sensor, the motion models, the trackers.

"A sensor measurement model and error model for an airborne EO sensor were used to produce
simulated data" (paper, "Tracker Numerical Examples"); "the MHT is run with a maximum of 10
multi-track hypotheses"; "the logistic regression approach described previously was used ...
to produce a behavior classifier". Here, in one place:

* :func:`make_sensor`: the :class:`~topotrack.tracking.AirborneEOSensor` about 5 km from the
  scene (orbit radius 4 km at 3 km altitude), 2 frames per second, angle noise
  ``sigma_angle``, detection falling with speed, Poisson clutter;
* :func:`default_motion` and :func:`default_stopped_mode`: the moving mode
  (:class:`~topotrack.tracking.damped.DampedVelocity`) and the parked-car mode
  (:class:`~topotrack.tracking.StoppedMode`) of every tracker and of the behavior training;
* :func:`parse_tracker`, :func:`make_behavior_term` and :func:`make_tracker`: the tracker
  variants by name (``"kinematic"``, ``"behavior"``, ``"behavior-summary-w20"``, ...;
  ``"behavior-multi"``, the 5, 10 and 20 s windows as one term,
  :class:`~topotrack.tracking.BehaviorExperts`; and
  ``"oracle"``, the behavior tracker told each track's true label at green, a ceiling that
  reads the truth: :mod:`topotrack.experiments.oracle`);
* :func:`tracker_components`: the parts of a built tracker, for the block diagrams.

Trials (:mod:`topotrack.experiments.intersection_trial`) and the behavior training
(:mod:`topotrack.experiments.behavior_training`) both build on these, so the classifier
learns from the sensor and filter the tracker uses.
"""

from __future__ import annotations

import re

from topotrack._validation import ParameterError, check_instance, check_path, check_record
from topotrack.behavior_model import SMOOTHED_READING
from topotrack.datasets import load_behavior_models
from topotrack.tracking import (
    AirborneEOSensor,
    BehaviorExperts,
    BehaviorTerm,
    DampedVelocity,
    MultipleHypothesisTracker,
    StoppedMode,
    build_tracker,
    srif,
)
from topotrack.tracking.behavior_term import WindowSmoother

__all__ = [
    "DEFAULT_WINDOW",
    "DELETION_DROP",
    "MULTI_WINDOWS",
    "behavior_smoother",
    "default_motion",
    "default_stopped_mode",
    "make_behavior_term",
    "make_sensor",
    "make_tracker",
    "parse_tracker",
    "tracker_components",
]

DEFAULT_WINDOW = 10.0
"""Behavior window (seconds) of the ``"behavior"`` tracker."""

DELETION_DROP = 30.0
"""Score drop (nats below its maximum) that deletes a confirmed track in the trials.

The tracker's default (15) deletes a track waiting at a red light within a
few seconds when its estimate has not quite slowed to 0; 30 lets it wait out
the light (see :mod:`topotrack.tracking.damped`).
"""


def default_motion():
    """The trials' motion model: :class:`~topotrack.tracking.damped.DampedVelocity` ()."""
    return DampedVelocity()


def default_stopped_mode():
    """The trials' stopped mode: :class:`~topotrack.tracking.stopped.StoppedMode` ().

    Without it a track waiting at the red light forgets which lane it is in
    (see the module's note on the measured failures).
    """
    return StoppedMode()


def make_sensor(*, sigma_angle, frame_rate=2.0, clutter_rate=2.0, detection=None,
                footprint_half_width=600.0):
    """The trial's airborne EO sensor (orbit radius 4 km, altitude 3 km: about 5 km slant range).

    Examples
    --------
    >>> round((4000.0**2 + 3000.0**2) ** 0.5)
    5000
    >>> make_sensor(sigma_angle=3e-4).frame_rate
    2.0
    """
    return AirborneEOSensor(
        sigma_angle=sigma_angle, frame_rate=frame_rate, clutter_rate=clutter_rate,
        detection=detection, footprint_half_width=footprint_half_width,
        orbit_radius=4000.0, altitude=3000.0,
    )  # fmt: skip


MULTI_WINDOWS = (5.0, 10.0, 20.0)
"""Windows (seconds) a ``"behavior-multi"`` tracker combines
(:class:`~topotrack.tracking.BehaviorExperts`, weight 1/3 each)."""

_TRACKER = re.compile(
    r"^(kinematic|behavior|oracle)(?:-(summary|samples))?(?:-w(\d+(?:\.\d+)?)|-(multi))?$")


def parse_tracker(tracker):
    """``(kind, features, window)`` of a tracker name ``tracker``.

    ``kind`` is ``"kinematic"``, ``"behavior"`` or ``"oracle"`` (the behavior term with each
    track's true label from green on, :class:`~topotrack.experiments.oracle.OracleBehaviorTerm`:
    a ceiling, it reads the truth), ``features`` ``None``, ``"persistence"``, ``"summary"`` or
    ``"samples"``, ``window`` seconds or ``None``; for ``"...-multi"`` (the windows of
    :data:`MULTI_WINDOWS` combined, :class:`~topotrack.tracking.BehaviorExperts`) the tuple
    of those windows.

    Examples
    --------
    >>> parse_tracker("behavior-summary-w20")
    ('behavior', 'summary', 20.0)
    >>> parse_tracker("kinematic")
    ('kinematic', None, None)
    >>> parse_tracker("oracle")
    ('oracle', 'persistence', 10.0)
    >>> parse_tracker("behavior-multi")
    ('behavior', 'persistence', (5.0, 10.0, 20.0))
    """
    m = _TRACKER.match(tracker) if isinstance(tracker, str) else None
    if m is None or (m.group(1) == "kinematic" and (m.group(2) or m.group(3) or m.group(4))):
        raise ParameterError(
            "tracker must be 'kinematic' or 'behavior[-summary|-samples][-w<seconds>|-multi]' "
            f"(e.g. 'behavior-w20'; 'oracle...' as 'behavior...'), got {tracker!r}"
        )
    if m.group(1) == "kinematic":
        return "kinematic", None, None
    features = m.group(2) or "persistence"
    if m.group(4):
        return m.group(1), features, MULTI_WINDOWS
    window = float(m.group(3)) if m.group(3) else DEFAULT_WINDOW
    if not window > 0:
        raise ValueError(f"tracker's window (-w<seconds>) must be > 0 s, got {tracker!r}")
    return m.group(1), features, window


def behavior_smoother(motion=None):
    """How the behavior window's speeds are read: smoothed under a constant-velocity model.

    The track is filtered with ``motion`` (default :func:`default_motion`, whose damping
    pulls an unseen car's speed to zero); the window is filtered again under
    :class:`~topotrack.tracking.ConstantVelocity` with ``noise_intensity=5`` m^2/s^3 and
    smoothed (:class:`~topotrack.tracking.behavior_term.WindowSmoother`; the reading
    :data:`~topotrack.behavior_model.SMOOTHED_READING` that the shipped models carry). Measured by
    ``python benchmarks/behavior_speeds.py`` (see :mod:`topotrack.tracking.smoother`): the
    windows' speed error at 300 microradians falls from RMS 3.1 m/s, bias -2.1 m/s
    (filtered) to RMS 1.1 m/s, bias +0.04 m/s.
    """
    return WindowSmoother.from_reading(
        SMOOTHED_READING, filter_motion=default_motion() if motion is None else motion)


def make_behavior_term(features="persistence", window=DEFAULT_WINDOW, *, update_interval=5.0,
                       model_path=None, models=None, motion=None):
    """The behavior score term on the shipped model for ``features`` and ``window`` seconds.

    ``models`` (a loaded :class:`~topotrack.behavior_model.BehaviorModels`) saves reloading;
    otherwise the file at ``model_path`` (default ``data/``) is loaded and checked. The term
    reads windows as the model was trained (:class:`~topotrack.tracking.BehaviorTerm`); a
    smoothed reading re-filters under ``motion`` (default :func:`default_motion`), the
    tracker's. ``window`` a tuple of seconds (:data:`MULTI_WINDOWS`, a ``"...-multi"``
    tracker) gives one term per window combined as
    :class:`~topotrack.tracking.BehaviorExperts` (equal weights).
    """
    if models is None:
        models = load_behavior_models(None if model_path is None
                                      else check_path(model_path, "model_path"))
    motion = default_motion() if motion is None else motion
    if isinstance(window, tuple):  # several windows: one term each, as a product of experts
        return BehaviorExperts(terms=[
            BehaviorTerm(model=models.get(features=features, window=w),
                         update_interval=update_interval, filter_motion=motion)
            for w in window])
    return BehaviorTerm(model=models.get(features=features, window=window),
                        update_interval=update_interval, filter_motion=motion)


def make_tracker(sensor, *, tracker="kinematic", max_hypotheses=10, update_interval=5.0,
                 model_path=None, models=None, motion=None, mht_options=None, truth=None):
    """The paper's tracker variant ``tracker`` on ``sensor``, built by
    :func:`~topotrack.tracking.build_tracker`.

    The trials' parts: :func:`default_motion`, :func:`default_stopped_mode`,
    :data:`DELETION_DROP`, and for ``"behavior..."`` and ``"oracle..."`` the shipped model named
    by :func:`parse_tracker`; ``mht_options`` overrides any keyword of the tracker. An
    ``"oracle..."`` tracker needs ``truth``: a dict with the run's ``scans`` (with their
    origins), the vehicles' ``behavior`` classes and ``t_switch``, the time from which each
    track's label is known (:class:`~topotrack.experiments.oracle.OracleBehaviorTerm`);
    the other trackers refuse it.
    """
    kind, features, window = parse_tracker(tracker)
    if (kind == "oracle") != (truth is not None):
        raise ParameterError(
            f"truth must be given exactly for an oracle tracker (a dict of scans, behavior and "
            f"t_switch), got tracker={tracker!r} with truth "
            f"{'None' if truth is None else type(truth).__name__}")
    motion = default_motion() if motion is None else motion
    behavior = None
    if kind == "behavior":
        behavior = make_behavior_term(features, window, update_interval=update_interval,
                                      model_path=model_path, models=models, motion=motion)
    elif kind == "oracle":
        from topotrack.experiments.oracle import OracleBehaviorTerm

        truth = check_record(truth, "truth", keys=("scans", "behavior", "t_switch"))
        if models is None:
            models = load_behavior_models(None if model_path is None
                                          else check_path(model_path, "model_path"))
        oracles = [OracleBehaviorTerm(
            model=models.get(features=features, window=w), update_interval=update_interval,
            filter_motion=motion, scans=truth["scans"], behavior=truth["behavior"],
            t_switch=truth["t_switch"]) for w in (window if isinstance(window, tuple)
                                                  else (window,))]
        behavior = BehaviorExperts(terms=oracles) if isinstance(window, tuple) else oracles[0]
    options = {"deletion_drop": DELETION_DROP, "stopped_mode": default_stopped_mode(),
               **dict(mht_options or {})}
    return build_tracker(sensor, motion=motion, behavior=behavior,
                         max_hypotheses=max_hypotheses, **options)


def tracker_components(mht):
    """``(role, name)`` of each part of a tracker, read from the objects themselves.

    The block diagrams (Figs. 20 and 21) are drawn from this list, so they
    cannot drift from the code.

    Examples
    --------
    >>> mht = make_tracker(make_sensor(sigma_angle=3e-4))
    >>> dict(tracker_components(mht))["motion model"]
    'DampedVelocity(time_constant=3, noise_intensity=20) + StoppedMode'
    """
    check_instance(mht, "mht", MultipleHypothesisTracker,
                   "a MultipleHypothesisTracker (from make_tracker or build_tracker)")
    s, m, det = mht.sensor, mht.motion, mht.sensor.detection
    # the paper's sensor and detection by their numbers; any other part by its repr
    sensor = (f"{type(s).__name__}(sigma_angle={s.sigma_angle:g}, frame_rate={s.frame_rate:g})"
              if hasattr(s, "sigma_angle") else repr(s))
    detection = (f"{type(det).__name__}(p_min={det.p_min:g}, v_ref={det.v_ref:g})"
                 if hasattr(det, "p_min") and hasattr(det, "v_ref") else repr(det))
    out = [
        ("sensor", sensor),
        ("detection", detection),
        ("kinematic estimation", f"{srif.__name__}.{srif.update_nonlinear_batch.__name__} "
                                 "(SRIF, Gauss-Newton)"),
        ("motion model", f"{type(m).__name__}(" + ", ".join(
            f"{k}={getattr(m, k):g}" for k in ("time_constant", "noise_intensity")
            if hasattr(m, k)) + ")" + (
            "" if mht.stopped_mode is None else f" + {type(mht.stopped_mode).__name__}")),
        ("data association", f"{type(mht).__name__}(max_hypotheses={mht.max_hypotheses})"),
    ]  # fmt: skip
    for term in mht.terms:
        name = type(term).__name__
        if isinstance(term, BehaviorExperts):
            out.append(("behavior estimation", f"{name}(" + ", ".join(
                f"{w:.3g} x {type(t).__name__}(window={t.window:g}, update_interval="
                f"{t.update_interval:g})" for w, t in zip(term.weights, term.terms, strict=True))
                + ")"))
            term = term.terms[0]  # the features and likelihood are every window's
            name = type(term).__name__
            speed = "smoothed speed" if getattr(term, "smoother", None) else "speed"
            out.append(("behavior features", f"{speed} -> sublevel_diagrams -> BinnedDiagram"
                        if term.model.features == "persistence" else f"{speed} -> (mean, max)"))
            out.append(("behavior likelihood", "class_log_likelihood x each window's "
                                               "temperature, geometric mean of the LRs"))
        elif hasattr(term, "model"):
            out.append(("behavior estimation",
                        f"{name}(window={term.window:g}, update_interval="
                        f"{term.update_interval:g})"))  # fmt: skip
            speed = "smoothed speed" if getattr(term, "smoother", None) else "speed"
            if term.model.features == "persistence":
                out.append(("behavior features", f"{speed} -> sublevel_diagrams -> BinnedDiagram"))
            else:
                out.append(("behavior features", f"{speed} -> (mean, max)"))
            out.append(("behavior likelihood", f"class_log_likelihood x temperature "
                                               f"{term.model.temperature:.2f}"))  # fmt: skip
        else:
            out.append(("score term", name))
    return out
