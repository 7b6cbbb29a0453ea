r"""The public way to build a tracker: a sensor, a motion, optionally a stopped mode and behavior.

:func:`build_tracker` composes a :class:`~topotrack.tracking.mht.MultipleHypothesisTracker`
from the parts a tracking researcher chooses, each with a documented default, so the
paper's tracker is one call and every variation is one argument:

>>> from topotrack.tracking import CartesianSensor, StoppedMode
>>> tracker = build_tracker(CartesianSensor(), stopped_mode=StoppedMode())
>>> type(tracker.motion).__name__, type(tracker.stopped_mode).__name__, tracker.terms
('DampedVelocity', 'StoppedMode', ())

With a behavior model (a :class:`~topotrack.behavior_model.BehaviorModel`, e.g. one of
:func:`topotrack.datasets.load_behavior_models`) it adds the behavior term
(:class:`~topotrack.tracking.behavior_term.BehaviorTerm`), which reads the track's windows as
the model was trained (the model's window, sample rate and smoothing; the smoothing
re-filters under this tracker's motion model).
"""

from __future__ import annotations

from topotrack._validation import ParameterError, check_positive

from .behavior_term import BehaviorExperts, BehaviorTerm, SpeedWindowModel
from .contracts import MotionModel, check_part
from .damped import DampedVelocity
from .mht import MultipleHypothesisTracker
from .scoring import check_terms

__all__ = ["build_tracker"]


def build_tracker(sensor, *, motion=None, stopped_mode=None, behavior=None, update_interval=5.0,
                  terms=(), max_hypotheses=10, deletion_drop=15.0, birth_rate=0.05,
                  gate_probability=0.9999, clutter_rate=None, **options):
    r"""A :class:`~topotrack.tracking.mht.MultipleHypothesisTracker` from its main parts.

    Parameters
    ----------
    sensor : MeasurementModel
        :class:`~topotrack.tracking.AirborneEOSensor`,
        :class:`~topotrack.tracking.CartesianSensor`,
        :class:`~topotrack.tracking.RangeBearingSensor`, or one's own
        (:class:`~topotrack.tracking.contracts.MeasurementModel`).
    motion : MotionModel, optional
        Default :class:`~topotrack.tracking.DampedVelocity` () (:math:`\tau` = 3 s,
        :math:`q` = 20 m^2/s^3): cars that brake and stop, the motion the shipped behavior
        models were trained under. :class:`~topotrack.tracking.ConstantVelocity` is the
        classical alternative.
    stopped_mode : ModeModel, optional
        E.g. :class:`~topotrack.tracking.StoppedMode` () for cars waiting at lights (the
        paper's trials use it); default ``None``, one motion mode.
    behavior : SpeedWindowModel, BehaviorTerm or BehaviorExperts, optional
        A behavior model (the term is built on it, updating every ``update_interval``
        seconds) or a ready term (:class:`~topotrack.tracking.BehaviorExperts`: several
        windows combined); default ``None``, the kinematic tracker.
    update_interval : float, default=5.0
        Seconds between behavior updates of a track (> 0): the term's, so only with a
        behavior model (a ready term has its own, and without a model there is no term).
    terms : sequence of ScoreTerm, default=()
        More score terms (after the behavior term).
    max_hypotheses : int, default=10
        Hypotheses kept after each scan (the paper's 10).
    deletion_drop : float, default=15.0
        A confirmed track is deleted when its score falls this far below its maximum (the
        intersection trials use 30, so a track can wait out a red light).
    birth_rate : float, default=0.05
        Expected new targets per scan.
    gate_probability : float, default=0.9999
        The chi-square gate.
    clutter_rate : float, optional
        Expected false alarms per scan, default ``sensor.clutter_rate``.
    **options
        Any other keyword of :class:`~topotrack.tracking.mht.MultipleHypothesisTracker`
        (``k_best``, ``initial_speed_sigma``, ``confirm_threshold``, ``delete_threshold``,
        ``n_scan``, ``max_iterations``, ``merge_threshold``, ``negative_information``, or its
        parts ``management``, ``association``, ``labels``).

    Returns
    -------
    MultipleHypothesisTracker
    """
    motion = DampedVelocity() if motion is None else check_part(motion, MotionModel, "motion")
    check_positive(update_interval, "update_interval")
    if not isinstance(behavior, SpeedWindowModel) and not _is_default(update_interval, 5.0):
        raise ParameterError(
            f"update_interval must not be given without a behavior model (it is the behavior "
            f"term's: a ready BehaviorTerm has its own, and without behavior= there is no term), "
            f"got update_interval={update_interval!r} with behavior={behavior!r:.60}"
        )
    terms = check_terms(terms)
    all_terms = []
    if behavior is not None:
        if isinstance(behavior, (BehaviorTerm, BehaviorExperts)):
            all_terms.append(behavior)
        elif isinstance(behavior, SpeedWindowModel):
            all_terms.append(BehaviorTerm(model=behavior, update_interval=update_interval,
                                          filter_motion=motion))
        else:
            raise TypeError(f"behavior must be a behavior model (a SpeedWindowModel such as "
                            f"BehaviorModel), a BehaviorTerm or BehaviorExperts, got "
                            f"{type(behavior).__name__}")
    all_terms.extend(terms)
    # the numbers left at their defaults are not passed, so that a part passed in
    # (management=...) keeps its own
    numbers = {"max_hypotheses": max_hypotheses, "deletion_drop": deletion_drop,
               "birth_rate": birth_rate, "stopped_mode": stopped_mode}
    numbers = {k: v for k, v in numbers.items() if not _is_default(v, _DEFAULTS[k])}
    return MultipleHypothesisTracker(
        sensor=sensor, motion=motion, terms=all_terms, gate_probability=gate_probability,
        clutter_rate=clutter_rate, **numbers, **options,
    )


_DEFAULTS = {"max_hypotheses": 10, "deletion_drop": 15.0, "birth_rate": 0.05,
             "stopped_mode": None}


def _is_default(value, default):
    """``value`` is ``default`` (None), or the same number (a bool is not a number)."""
    if default is None or value is None:
        return value is default
    return type(value) in (int, float) and value == default
