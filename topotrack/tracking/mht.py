r"""Reid's hypothesis-oriented multiple hypothesis tracker, composed from its parts.

Each scan :math:`Z(k)` updates the multi-track hypotheses :math:`\Omega^{k-1}_g` by Reid's
recursion (paper, eq. reid): every parent spawns its best children :math:`\Psi_h`, whose
log-weight is the parent's plus the sum of track-score changes (Bar-Shalom, Willett and Tian
2011; Blackman and Popoli 1999, ch. 6):

.. math::

    \Delta L = \begin{cases}
      \ln P_D + \ln \mathcal N(\nu; 0, S) - \ln \beta_{FA} + \sum_t \Delta L_t
        & \text{track takes a measurement} \\
      \ln(1 - P_D) + \sum_t \Delta L_t & \text{missed detection} \\
      \ln(1 + \beta_{NT} / \beta_{FA}) + \sum_t \Delta L_t & \text{new track}
    \end{cases}

with :math:`\ln \mathcal N(\nu; 0, S)` from the SRIF
(:func:`~topotrack.tracking.srif.update_nonlinear`), :math:`P_D` the detection probability
and :math:`\Delta L_t` the extra :class:`~topotrack.tracking.scoring.ScoreTerm` s. One scan is
five steps, each a part with one job, passed in (the paper's choices by default):

1. **kinematics**: the filter predicts every distinct live node once and updates every gated
   (node, measurement) pair (:mod:`~topotrack.tracking.expansion`; default
   :class:`~topotrack.tracking.filter.TwoModeFilter` of ``sensor``, ``motion`` and
   ``stopped_mode``);
2. **score terms**: each term scores every child at once
   (:func:`~topotrack.tracking.scoring.score_children`; ``terms``);
3. **births and the ratio test**: new tracks, confirmation and deletion
   (:class:`~topotrack.tracking.management.TrackManagement`);
4. **association**: each parent's k best children by clusters and Murty's algorithm
   (:class:`~topotrack.tracking.association.Association`);
5. **pruning and merging** (:meth:`TrackManagement.select
   <topotrack.tracking.management.TrackManagement.select>`), then **output ids** that stay
   put when the best hypothesis changes (:class:`~topotrack.tracking.labels.OutputLabels`).

:math:`P_D` of a confirmed single-mode track is :math:`P_D(|\hat v|)` at its predicted speed,
as the paper's setting asks: misses cost a track whose estimate has slowed almost nothing.
(A track that did not see its car brake, because detections thin out as it slows, coasts on
at speed and is deleted after a few seconds of misses: the confused tracklets at
intersections the paper describes. With ``stopped_mode`` the confirmed tracks use the mean
:math:`P_D` too, and a parked car is a mode of its own; see :mod:`topotrack.tracking.stopped`.)
A tentative track's velocity is barely known (a new track starts at zero velocity with
``initial_speed_sigma``), and :math:`P_D(0)` would make tracks born on false alarms immortal;
for those we use the mean of :math:`P_D` over the predicted velocity distribution
(:meth:`~topotrack.tracking.SpeedDetectionModel.expected`). The paper does not say how its
tracker handles this; this is our choice.

:func:`~topotrack.tracking.builder.build_tracker` is the short way to a tracker with a
stopped mode and the behavior term.
"""

from __future__ import annotations

import numpy as np
from scipy.stats import chi2

from topotrack._validation import (
    ParameterError,
    check_array,
    check_positive,
    check_probability,
    check_real,
)

from .association import Association, Expanded
from .contracts import MeasurementModel, check_part
from .expansion import expand
from .filter import TwoModeFilter
from .hypotheses import Hypothesis, best_tracks, report
from .labels import LabelState, OutputLabels
from .management import CONFIRM_THRESHOLD, DELETE_THRESHOLD, TrackManagement
from .scoring import check_terms, score_children

__all__ = ["MultipleHypothesisTracker"]


class _Default:
    """A keyword's documented default, told apart from the same value passed on purpose."""

    __slots__ = ("value",)

    def __init__(self, value):
        self.value = value

    def __repr__(self):
        return repr(self.value)


_FILTER_NUMBERS = {"stopped_mode": None, "negative_information": False, "max_iterations": 5}
_MANAGEMENT_NUMBERS = {
    "birth_rate": 0.05, "initial_speed_sigma": 10.0, "confirm_threshold": CONFIRM_THRESHOLD,
    "delete_threshold": DELETE_THRESHOLD, "deletion_drop": 15.0, "max_hypotheses": 10,
    "n_scan": None, "merge_threshold": 0.0,
}
_ASSOCIATION_NUMBERS = {"k_best": None}
_D = {k: _Default(v) for k, v in {**_FILTER_NUMBERS, **_MANAGEMENT_NUMBERS,
                                   **_ASSOCIATION_NUMBERS}.items()}


def _numbers(given, defaults, part, part_name):
    """The part's numbers from the keywords; with the part passed in, none may be passed too."""
    passed = {k: given[k] for k in defaults if not isinstance(given[k], _Default)}
    if part is not None and passed:
        raise ParameterError(
            f"{', '.join(passed)} must not be given with {part_name}= (they are "
            f"{part_name}'s numbers: set them on the {type(part).__name__}), got "
            + ", ".join(f"{k}={v!r}" for k, v in passed.items())
        )
    return {k: (given[k].value if isinstance(given[k], _Default) else given[k])
            for k in defaults}


def _part_number(part, name):
    """A read-only attribute of the tracker that reads ``name`` off its part ``part``."""
    return property(lambda self: getattr(getattr(self, part), name),
                    doc=f"``{part}.{name}`` (set it on the part).")


class MultipleHypothesisTracker:
    r"""Hypothesis-oriented MHT with SRIF kinematics, composed from parts (see the module).

    Parameters
    ----------
    sensor : MeasurementModel
        The measurement model (:class:`~topotrack.tracking.contracts.MeasurementModel`):
        :class:`~topotrack.tracking.AirborneEOSensor` (the paper's),
        :class:`~topotrack.tracking.CartesianSensor`,
        :class:`~topotrack.tracking.RangeBearingSensor` or one's own. With ``filter`` it may
        be omitted (the filter's is used) or must be the filter's.
    motion : MotionModel
        The moving mode's motion (:class:`~topotrack.tracking.ConstantVelocity`,
        :class:`~topotrack.tracking.DampedVelocity`); with ``filter`` as for ``sensor``.
    terms : sequence of ScoreTerm, default=()
        Score terms beyond the kinematics (the behavior term, a target-type term).
    stopped_mode : ModeModel, optional
        A second motion mode for parked vehicles
        (:class:`~topotrack.tracking.stopped.StoppedMode`: each confirmed track carries
        :math:`P(\text{stopped})`, both modes are predicted, updated and mixed every scan,
        IMM). With it the moving mode's :math:`P_D` is the mean over its predicted velocity
        law, for confirmed tracks too. Default ``None``: one mode.
    max_hypotheses : int, default=10
        Hypotheses kept after each scan (the paper's 10).
    k_best : int, optional
        Children per parent (default ``max_hypotheses``).
    gate_probability : float, default=0.9999
        Chi-square gate on :math:`\nu^T S^{-1} \nu` (``sensor.ndim_measurement`` degrees of
        freedom).
    clutter_rate : float, optional
        Expected false alarms per scan, default ``sensor.clutter_rate``;
        :math:`\beta_{FA}` = rate / ``scan.volume``.
    birth_rate : float, default=0.05
        Expected new targets per scan; :math:`\beta_{NT}` = rate / ``scan.volume``.
    initial_speed_sigma : float, default=10.0
        Standard deviation (m/s) of each velocity component of a new track.
    confirm_threshold : float, default=ln(0.9 / 1e-3)
        Ratio-test upper threshold on the gain since birth, :math:`\ln((1-\beta)/\alpha)`.
    delete_threshold : float, default=ln(0.1 / 0.999)
        Ratio-test lower threshold, :math:`\ln(\beta/(1-\alpha))`.
    deletion_drop : float, default=15.0
        A confirmed track is deleted when its score is this far below its maximum.
    n_scan : int, optional
        N-scan pruning (:class:`~topotrack.tracking.management.TrackManagement`).
    max_iterations : int, default=5
        Most Gauss-Newton iterations of a measurement update; they stop earlier once a step
        is below ``1e-6 * (1 + |x|)`` (a tenth of a millimetre here).
    merge_threshold : float, default=0.0
        Merging of equivalent children
        (:class:`~topotrack.tracking.management.TrackManagement`).
    negative_information : bool, default=False
        Update the state on a missed detection as well as the score
        (:func:`~topotrack.tracking.filter.miss_posterior`: under speed-dependent
        :math:`P_D` a miss says the car is probably slow). The paper does not describe a miss
        update; off by default (on the intersection trials it turns tracks lost during the
        stop into swapped ones: see :mod:`topotrack.experiments.intersection_trial`).
    filter : TwoModeFilter, optional
        The kinematic filter; default ``TwoModeFilter(sensor=sensor, motion=motion,
        stopped_mode=stopped_mode, negative_information=negative_information,
        max_iterations=max_iterations)``. With it, those numbers are the filter's and must
        not be passed.
    management : TrackManagement, optional
        Births, ratio test, deletion, pruning and merging; default built from
        ``birth_rate`` ... ``merge_threshold`` and ``max_hypotheses`` (which must then not
        be passed).
    association : Association, optional
        Clusters and k-best assignment; default ``Association(k_best=k_best)``.
    labels : OutputLabels, optional
        Stable output ids; default ``OutputLabels()``.

    Attributes
    ----------
    hypotheses_ : list of Hypothesis
        The kept hypotheses after the last scan, best first.
    time_ : float
        Time of the last scan.

    Examples
    --------
    >>> from topotrack.tracking import (AirborneEOSensor, ConstantVelocity,
    ...                                 crossing_truth, simulate_scans)
    >>> truth = crossing_truth(offset=60.0, duration=4.0)
    >>> sensor = AirborneEOSensor(clutter_rate=2.0)
    >>> scans = simulate_scans(times=truth.times, positions=truth.positions,
    ...                        sensor=sensor, seed=0)
    >>> mht = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity())
    >>> results = mht.run(scans)
    >>> sum(t.confirmed for t in results[-1].tracks)
    2
    """

    def __init__(
        self,
        *,
        sensor=None,
        motion=None,
        terms=(),
        stopped_mode=_D["stopped_mode"],
        max_hypotheses=_D["max_hypotheses"],
        k_best=_D["k_best"],
        gate_probability=0.9999,
        clutter_rate=None,
        birth_rate=_D["birth_rate"],
        initial_speed_sigma=_D["initial_speed_sigma"],
        confirm_threshold=_D["confirm_threshold"],
        delete_threshold=_D["delete_threshold"],
        deletion_drop=_D["deletion_drop"],
        n_scan=_D["n_scan"],
        max_iterations=_D["max_iterations"],
        merge_threshold=_D["merge_threshold"],
        negative_information=_D["negative_information"],
        filter=None,
        management=None,
        association=None,
        labels=None,
    ):
        given = dict(locals())
        if filter is None:
            if sensor is None or motion is None:
                raise ParameterError(
                    "sensor and motion must be given (a measurement model and a motion "
                    f"model), or a filter that has them, got sensor={sensor!r:.60}, "
                    f"motion={motion!r:.60}"
                )
            filter = TwoModeFilter(sensor=sensor, motion=motion,
                                   **_numbers(given, _FILTER_NUMBERS, None, "filter"))
        else:
            for attr in ("sensor", "motion", "stopped_mode", "predict", "gate", "update",
                         "miss"):
                if not hasattr(filter, attr):
                    raise ParameterError(f"filter must be a filter such as TwoModeFilter (with "
                                         f"sensor, motion, stopped_mode, predict, gate, update, "
                                         f"miss), got {type(filter).__name__} without {attr}")
            _numbers(given, _FILTER_NUMBERS, filter, "filter")
            for name, value in (("sensor", sensor), ("motion", motion)):
                if value is not None and value is not getattr(filter, name):
                    raise ParameterError(f"{name} must be the filter's {name} (or omitted) "
                                         f"when filter= is given, got {value!r:.60}")
        if management is None:
            management = TrackManagement(**_numbers(given, _MANAGEMENT_NUMBERS, None,
                                                    "management"))
        else:
            _numbers(given, _MANAGEMENT_NUMBERS, management, "management")
            for attr in ("births", "successors", "select", "birth_log_ratio", "max_hypotheses"):
                if not hasattr(management, attr):
                    raise ParameterError(f"management must be a TrackManagement, got "
                                         f"{type(management).__name__} without {attr}")
        if association is None:
            association = Association(**_numbers(given, _ASSOCIATION_NUMBERS, None,
                                                  "association"))
        else:
            _numbers(given, _ASSOCIATION_NUMBERS, association, "association")
            if not hasattr(association, "children"):
                raise ParameterError(f"association must be an Association, got "
                                     f"{type(association).__name__} without children")
        labels = OutputLabels() if labels is None else labels
        if not hasattr(labels, "assign"):
            raise ParameterError(f"labels must be an OutputLabels, got {type(labels).__name__} "
                                 "without assign")
        self.filter = filter
        check_part(filter.sensor, MeasurementModel, "sensor")
        self.terms = check_terms(terms)
        self.gate_probability = check_probability(gate_probability, "gate_probability",
                                                  open_low=True, open_high=True)  # fmt: skip
        self.clutter_rate = None if clutter_rate is None else check_positive(
            clutter_rate, "clutter_rate")
        self._rate_fa = check_positive(
            filter.sensor.clutter_rate if clutter_rate is None else clutter_rate,
            "clutter_rate")
        self.management = management
        self.association = association
        self.labels = labels

    # the parts' numbers, read where they live (read-only: set them on the part)
    sensor = _part_number("filter", "sensor")
    motion = _part_number("filter", "motion")
    stopped_mode = _part_number("filter", "stopped_mode")
    negative_information = _part_number("filter", "negative_information")
    max_iterations = _part_number("filter", "max_iterations")
    max_hypotheses = _part_number("management", "max_hypotheses")
    birth_rate = _part_number("management", "birth_rate")
    initial_speed_sigma = _part_number("management", "initial_speed_sigma")
    confirm_threshold = _part_number("management", "confirm_threshold")
    delete_threshold = _part_number("management", "delete_threshold")
    deletion_drop = _part_number("management", "deletion_drop")
    n_scan = _part_number("management", "n_scan")
    merge_threshold = _part_number("management", "merge_threshold")
    k_best = _part_number("association", "k_best")

    def __repr__(self):
        return (f"MultipleHypothesisTracker(sensor={self.sensor!r}, motion={self.motion!r}, "
                f"stopped_mode={self.stopped_mode!r}, terms={list(self.terms)!r}, "
                f"max_hypotheses={self.max_hypotheses})")

    def reset(self):
        """Forget all hypotheses; the next scan starts from nothing."""
        self._gate = float(chi2.ppf(self.gate_probability, df=self.sensor.ndim_measurement))
        self._next_track = 0
        self._next_hyp = 1
        self._labels = LabelState()
        self.hypotheses_ = [Hypothesis(tracks=(), log_weight=0.0, hid=0)]
        self.time_ = None
        return self

    def run(self, scans):
        """Process ``scans`` (a sequence of :class:`~topotrack.tracking.Scan`) from a fresh
        start; returns a list of :class:`ScanResult`."""
        if isinstance(scans, (str, bytes)) or not hasattr(scans, "__iter__"):
            raise ParameterError(f"scans must be a sequence of Scan, got {type(scans).__name__} "
                                 f"{scans!r:.60}")  # fmt: skip
        self.reset()
        return [self.step(scan) for scan in scans]

    def _check_scan(self, scan):
        """The one check of a scan, as it enters: ``(Z (m, d), t)``.

        A scan is anything with ``time``, ``measurements`` and ``volume``
        (:class:`~topotrack.tracking.Scan`): the time a finite number, not before the last
        scan's; the measurements real numbers (m, d), finite; the volume a finite number > 0.
        """
        missing = [a for a in ("time", "measurements", "volume") if not hasattr(scan, a)]
        if missing:
            raise ParameterError(f"scan must be a Scan (time, measurements, volume), got "
                                 f"{type(scan).__name__} {scan!r:.60} without "
                                 f"{', '.join(missing)}")  # fmt: skip
        d = self.sensor.ndim_measurement
        Z = check_array(scan.measurements, "scan.measurements")
        if Z.ndim != 2 or Z.shape[1] != d:
            if Z.size == 0:
                Z = np.empty((0, d))
            else:
                raise ParameterError(
                    f"scan.measurements must have shape (m, {d}), got "
                    f"{np.shape(scan.measurements)}"
                )
        t = check_real(scan.time, "scan.time")
        if self.time_ is not None and t < self.time_:
            raise ParameterError(
                f"scan.time must not go backwards: got {t!r} after {self.time_!r}"
            )
        check_positive(scan.volume, "scan.volume")
        return Z, t

    def step(self, scan):
        """Process one scan; returns its :class:`ScanResult`."""
        if not hasattr(self, "hypotheses_"):
            self.reset()
        Z, t = self._check_scan(scan)
        ln_fa = float(np.log(self._rate_fa / scan.volume))
        manage = self.management
        distinct = {}
        for hyp in self.hypotheses_:
            for node in hyp.tracks:
                distinct.setdefault(id(node), node)
        kids = expand(list(distinct.values()), Z, t, filter=self.filter,
                      gate_threshold=self._gate, ln_fa=ln_fa)
        deltas, states = score_children(self.terms, kids, scan=scan)
        expanded = {}
        for kid, child in zip(kids, manage.successors(kids, deltas, states, t), strict=True):
            if kid.row < 0:
                expanded[id(kid.parent)] = Expanded(child, {})
            else:
                expanded[id(kid.parent)].updates[kid.row] = child
        births = manage.births(self.filter, Z, t, scan, terms=self.terms,
                               first_id=self._next_track,
                               ln_ratio=manage.birth_log_ratio(self._rate_fa))
        self._next_track += len(births)
        children = self.association.children(self.hypotheses_, expanded, births,
                                              k=manage.max_hypotheses)
        self.hypotheses_, self._next_hyp = manage.select(children, next_hid=self._next_hyp,
                                                         terms=self.terms)
        self.time_ = t
        ids, self._labels = self.labels.assign(best_tracks(self.hypotheses_), self._labels)
        return report(t, self.hypotheses_, ids)
