r"""Stone Soup's trackers on our scans, composed as a Stone Soup user would, judged like ours.

:func:`run_peer` runs Stone Soup's GNN (``GNNWith2DAssignment``, the exact global nearest
neighbour by linear assignment) or JPDA (``JPDAwithEHM``, exact JPDA by efficient hypothesis
management) on a list of our :class:`~topotrack.tracking.Scan` s of one of our measurement
models, through the bridge :mod:`topotrack.tracking.stonesoup`; with a behavior term the
hypothesiser is wrapped in
:class:`~topotrack.tracking.stonesoup_behavior.BehaviorHypothesiser`.

**Like for like with our MHT.** Every tracker starts its tracks from the scans (no truth
given). The Stone Soup trackers use Stone Soup's own ``MultiMeasurementInitiator`` and
``UpdateTimeStepsDeleter`` with our MHT's birth model (:class:`MeasurementInitiator`: the
detection back-projected to the ground, its position covariance :math:`J^{-1} R J^{-T}`
from one measurement, velocity zero with ``speed_sigma`` per axis) and its life cycle in
effect: a tentative track is confirmed at its ``confirm_points``-th detection and deleted at
its first miss (``tentative_misses``), a confirmed track after ``confirmed_misses`` misses
in a row. Filters are extended Kalman filters on the same measurements, a constant-velocity
model with intensity ``motion_noise`` (:math:`q`, m^2/s^3) on each ground axis (the EO
model's 6-state target has its height pinned at the flat ground); hypotheses come from
``PDAHypothesiser`` (probability :math:`P_D \mathcal N(\nu; 0, S) / \lambda`, miss
:math:`1 - P_D P_G`) with the scans' clutter density :math:`\lambda`, gated at
``gate_probability``, so GNN maximises the joint likelihood and the behavior wrapper
multiplies a likelihood.

**What a tracker took.** :attr:`PeerRun.nodes` are the confirmed tracks as chains of
:class:`~topotrack.tracking.stonesoup.HistoryNode` (which detection each update took; for
JPDA, which blends all gated detections, the most probable one when it beats the miss), the
form :func:`~topotrack.tracking.metrics.history_verdict` judges.
"""

from __future__ import annotations

import datetime
import time
from dataclasses import dataclass

import numpy as np
from scipy.stats import chi2

from topotrack._validation import (
    ParameterError,
    check_integer,
    check_positive,
    check_probability,
    check_real,
)
from topotrack.tracking import AirborneEOSensor, BehaviorTerm
from topotrack.tracking.stonesoup import (
    ConvertedScans,
    ElevationBearingSensor,
    detections_from_scans,
    nodes_from_tracks,
    stonesoup_state,
    track_order,
)

__all__ = ["KINDS", "MAX_MOTION_NOISE", "PeerRun", "PeerSettings", "measurement_of", "run_peer"]

KINDS = ("GNN", "JPDA")
"""The Stone Soup trackers :func:`run_peer` builds."""

START = datetime.datetime(2026, 1, 1)
Z_SIGMA, VZ_SIGMA = 1e-2, 1e-3  # m, m/s: the EO target's height pinned at the ground


MAX_MOTION_NOISE = 1e12
"""The largest ``motion_noise`` (m^2/s^3) a peer is given: above it, at the scenario's 2 Hz,
the states' covariances grow so far past the measurement noise that the behavior term's
smoother (information form) no longer finds them positive definite (measured on scenario 0:
1e12 runs, 1e20 fails; 3 is the scenario's value)."""


def check_motion_noise(value, name="motion_noise"):
    """``value`` as a float if it is a motion noise intensity in (0, :data:`MAX_MOTION_NOISE`]:
    the one rule of the peers' and the scenario's ``motion_noise`` (an argument check, not in
    ``__all__``)."""
    return check_real(value, name, minimum=0.0, open_minimum=True, maximum=MAX_MOTION_NOISE)


@dataclass(frozen=True)
class PeerSettings:
    """How a Stone Soup peer is composed (see the module).

    Attributes
    ----------
    kind : {"GNN", "JPDA"}
    motion_noise : float
        :math:`q`, m^2/s^3, of Stone Soup's ``ConstantVelocity`` on each ground axis, in
        (0, :data:`MAX_MOTION_NOISE`].
    prob_detect : float
        :math:`P_D` of the hypothesiser.
    gate_probability : float, default=0.9999
    speed_sigma : float, default=10.0
        m/s per axis of a new track's velocity.
    confirm_points : int, default=3
    tentative_misses : int, default=1
    confirmed_misses : int, default=6
    behavior : BehaviorTerm, optional
        With it, the hypothesiser is wrapped in the behavior term.
    """

    kind: str
    motion_noise: float
    prob_detect: float
    gate_probability: float = 0.9999
    speed_sigma: float = 10.0
    confirm_points: int = 3
    tentative_misses: int = 1
    confirmed_misses: int = 6
    behavior: BehaviorTerm | None = None

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ParameterError(f"kind must be one of {KINDS}, got {self.kind!r}")
        check_motion_noise(self.motion_noise)
        check_probability(self.prob_detect, "prob_detect", open_low=True, open_high=True)
        check_probability(self.gate_probability, "gate_probability", open_low=True,
                          open_high=True)
        check_positive(self.speed_sigma, "speed_sigma")
        for name in ("confirm_points", "tentative_misses", "confirmed_misses"):
            check_integer(getattr(self, name), name, minimum=1)
        if self.behavior is not None and not isinstance(self.behavior, BehaviorTerm):
            raise ParameterError(f"behavior must be a BehaviorTerm or None, got "
                                 f"{type(self.behavior).__name__}")  # fmt: skip


@dataclass(frozen=True, eq=False)
class PeerRun:
    """One Stone Soup tracker on one set of scans.

    Attributes
    ----------
    frames : list of dict
        Per scan, ``{track number: (x, y)}`` of the confirmed tracks then (for CLEAR-MOT).
    nodes : list of HistoryNode
        The confirmed tracks' histories (the last node of each chain).
    tracks : set of Track
        The Stone Soup tracks (every track confirmed at some time, deleted ones included).
    output_tracks : set of Track
        What the tracker reported as it went: per track, its state at each scan at which it
        was a confirmed track (the counterpart of
        :func:`~topotrack.tracking.stonesoup.tracks_from_results`, for Stone Soup's metrics).
    seconds : float
        Wall clock of the tracker's own work (the detections already built).
    converted : ConvertedScans
        The scans with their Stone Soup detections.
    """

    frames: list
    nodes: list
    tracks: set
    seconds: float
    converted: ConvertedScans
    output_tracks: set = None


def measurement_of(detection, sensor):
    """Our measurement vector (2,) of a Stone Soup detection of ``sensor``.

    Stone Soup's order, except for :class:`~topotrack.tracking.AirborneEOSensor`, whose
    (azimuth, elevation) is Stone Soup's (elevation, bearing) swapped.
    """
    if not hasattr(detection, "state_vector"):
        raise ParameterError(f"detection must be a Stone Soup Detection, got "
                             f"{type(detection).__name__}")  # fmt: skip
    z = np.asarray(detection.state_vector, dtype=float).ravel()
    return z[::-1].copy() if isinstance(sensor, AirborneEOSensor) else z


def _ndim_state(sensor):
    return 6 if isinstance(sensor, (AirborneEOSensor, ElevationBearingSensor)) else 4


def _initiator_class():
    from stonesoup.base import Property
    from stonesoup.initiator.base import Initiator
    from stonesoup.types.hypothesis import SingleHypothesis
    from stonesoup.types.track import Track
    from stonesoup.types.update import GaussianStateUpdate

    class MeasurementInitiator(Initiator):
        """One tentative track per detection: our MHT's birth model in Stone Soup's state."""

        sensor: object = Property(doc="Our measurement model of the detections.")
        speed_sigma: float = Property(doc="Velocity standard deviation per axis, m/s.")
        ndim_state: int = Property(default=4, doc="4, or 6 with the height pinned.")
        start: datetime.datetime = Property(default=START, doc="The time that is 0 s.")

        def initiate(self, detections, timestamp, **kwargs):
            tracks = set()
            t = (timestamp - self.start).total_seconds()
            L = self.sensor.noise_cholesky
            for det in detections:
                z = measurement_of(det, self.sensor)
                xy = self.sensor.back_project(z[None, :], t)[0]
                J = self.sensor.jacobian(np.array([[xy[0], xy[1], 0.0, 0.0]]), t)[0][:, :2]
                A = np.linalg.solve(J, L)
                P = np.zeros((self.ndim_state, self.ndim_state))
                P[np.ix_([0, 2], [0, 2])] = A @ A.T
                P[1, 1] = P[3, 3] = self.speed_sigma**2
                if self.ndim_state == 6:
                    P[4, 4], P[5, 5] = Z_SIGMA**2, VZ_SIGMA**2
                sv = stonesoup_state(np.array([xy[0], xy[1], 0.0, 0.0]),
                                     ndim_state=self.ndim_state)
                tracks.add(Track([GaussianStateUpdate(
                    sv, P, hypothesis=SingleHypothesis(None, det), timestamp=timestamp)]))
            return tracks

    return MeasurementInitiator


def _tracker(settings, sensor, density, start):
    from stonesoup.dataassociator.neighbour import GNNWith2DAssignment
    from stonesoup.dataassociator.probability import JPDAwithEHM
    from stonesoup.deleter.time import UpdateTimeStepsDeleter
    from stonesoup.hypothesiser.distance import DistanceHypothesiser
    from stonesoup.hypothesiser.probability import PDAHypothesiser
    from stonesoup.initiator.simple import MultiMeasurementInitiator
    from stonesoup.measures import Mahalanobis
    from stonesoup.models.transition.linear import (
        CombinedLinearGaussianTransitionModel,
        ConstantVelocity,
    )
    from stonesoup.predictor.kalman import ExtendedKalmanPredictor
    from stonesoup.tracker.simple import MultiTargetMixtureTracker, MultiTargetTracker
    from stonesoup.types.state import GaussianState
    from stonesoup.updater.kalman import ExtendedKalmanUpdater

    from topotrack.tracking.stonesoup_behavior import BehaviorHypothesiser

    n = _ndim_state(sensor)
    q = float(settings.motion_noise)
    axes = [ConstantVelocity(q), ConstantVelocity(q)]
    if n == 6:
        axes.append(ConstantVelocity(VZ_SIGMA**2 / 100))
    predictor = ExtendedKalmanPredictor(CombinedLinearGaussianTransitionModel(axes))
    updater = ExtendedKalmanUpdater(measurement_model=None)
    gate = float(np.sqrt(chi2.ppf(settings.gate_probability, sensor.ndim_measurement)))
    holding = GNNWith2DAssignment(DistanceHypothesiser(predictor, updater, Mahalanobis(),
                                                       missed_distance=gate))
    initiator = MultiMeasurementInitiator(
        prior_state=GaussianState(np.zeros(n), np.eye(n)),  # unused: initiator is given
        deleter=UpdateTimeStepsDeleter(settings.tentative_misses),
        data_associator=holding, updater=updater, min_points=settings.confirm_points,
        initiator=_initiator_class()(sensor=sensor, speed_sigma=settings.speed_sigma,
                                     ndim_state=n, start=start),
    )
    hypothesiser = PDAHypothesiser(predictor, updater, clutter_spatial_density=density,
                                   prob_detect=settings.prob_detect,
                                   prob_gate=settings.gate_probability)
    if settings.behavior is not None:
        hypothesiser = BehaviorHypothesiser(hypothesiser=hypothesiser, updater=updater,
                                            behavior=settings.behavior)
    common = dict(initiator=initiator, deleter=UpdateTimeStepsDeleter(settings.confirmed_misses),
                  detector=None, updater=updater)
    if settings.kind == "GNN":
        return MultiTargetTracker(data_associator=GNNWith2DAssignment(hypothesiser), **common)
    return MultiTargetMixtureTracker(data_associator=JPDAwithEHM(hypothesiser), **common)


def run_peer(scans, sensor, settings, *, clutter_rate=None, budget=None):
    """Stone Soup's ``settings.kind`` tracker on our ``scans`` of ``sensor``: a :class:`PeerRun`.

    ``scans`` is a list of our scans (their Stone Soup detections are made by
    :func:`~topotrack.tracking.stonesoup.detections_from_scans`) or the
    :class:`~topotrack.tracking.stonesoup.ConvertedScans` of Stone Soup's own detections
    (:func:`~topotrack.tracking.stonesoup.scans_from_detections`; the tracker then runs on
    those very detections and ``sensor`` may be None: the converted one is used).
    ``clutter_rate`` (default ``sensor.clutter_rate``) over each scan's ``volume`` is the
    hypothesiser's clutter density. With ``budget`` (seconds) a run still going past it
    raises :class:`TimeoutError` (checked between scans).
    """
    if not isinstance(settings, PeerSettings):
        raise ParameterError(f"settings must be a PeerSettings, got {type(settings).__name__}")
    if isinstance(scans, ConvertedScans):
        converted = scans
        sensor = converted.sensor if sensor is None else sensor
        det_scans = [(ts, set(rows)) for ts, rows in zip(converted.timestamps,
                                                          converted.detections, strict=True)]
        scans = converted.scans
    else:
        if isinstance(scans, (str, bytes)) or not hasattr(scans, "__iter__"):
            raise ParameterError(f"scans must be a list of Scan or a ConvertedScans, got "
                                 f"{type(scans).__name__}")  # fmt: skip
        scans = list(scans)
        if not scans:
            raise ParameterError("scans must hold at least one scan, got none")
        det_scans = detections_from_scans(scans, sensor, start=START)
        rows = [sorted(d, key=lambda x: x.metadata["key"][1]) for _, d in det_scans]
        converted = ConvertedScans(scans=scans, sensor=sensor, start=START, detections=rows,
                                   paths=[], timestamps=[ts for ts, _ in det_scans])
    rate = sensor.clutter_rate if clutter_rate is None else check_positive(clutter_rate,
                                                                           "clutter_rate")
    density = max(float(rate), 1e-9) / float(np.mean([s.volume for s in scans]))
    tracker = _tracker(settings, sensor, density, converted.start)
    frames, seen, reported = [], set(), {}
    begin = time.perf_counter()
    for ts, dets in det_scans:
        _, tracks = tracker.update_tracker(ts, set(dets))
        frames.append({tr: (float(tr.state.state_vector[0, 0]),
                            float(tr.state.state_vector[2, 0])) for tr in tracks})
        for tr in tracks:
            reported.setdefault(tr, []).append(tr.state)
        seen |= tracks
        if budget is not None and time.perf_counter() - begin > budget:
            raise TimeoutError(f"{settings.kind} exceeded its budget of {budget:g} s after "
                               f"{len(frames)} of {len(det_scans)} scans")
    seconds = time.perf_counter() - begin
    number = {tr: i for i, tr in enumerate(sorted(seen, key=track_order))}
    frames = [{number[tr]: np.array(xy) for tr, xy in fr.items()} for fr in frames]
    nodes = nodes_from_tracks(seen, converted)
    from stonesoup.types.track import Track

    output = {Track(states, id=str(tr.id)) for tr, states in reported.items()}
    return PeerRun(frames=frames, nodes=nodes, tracks=seen, seconds=seconds,
                   converted=converted, output_tracks=output)
