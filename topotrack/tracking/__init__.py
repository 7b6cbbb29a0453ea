"""The tracker: measurement, motion and mode models, the SRIF, score terms, and the MHT's parts.

Data flow: ground truth -> :func:`simulate_scans` (seeded scans of any measurement model) ->
:class:`MultipleHypothesisTracker` (composed by :func:`build_tracker` from a sensor, a motion,
optionally a stopped mode and the behavior term; its parts: the two-mode SRIF step of
:mod:`~topotrack.tracking.filter`, score terms, track management, association, output
labels, each behind a contract of :mod:`~topotrack.tracking.contracts`) ->
:mod:`topotrack.tracking.metrics`.
"""

from .association import Association
from .behavior_term import (
    BehaviorExperts,
    BehaviorState,
    BehaviorTerm,
    SpeedWindowModel,
    WindowSmoother,
)
from .builder import build_tracker
from .contracts import DetectionModel, MeasurementModel, ModeModel, MotionModel, TerrainModel
from .damped import DampedVelocity
from .detection import ConstantDetection, SpeedDetectionModel
from .filter import TrackStates, TwoModeFilter
from .hypotheses import Hypothesis, ScanResult, TrackNode, TrackReport
from .labels import OutputLabels
from .management import TrackManagement
from .measurements import CLUTTER, Scan, simulate_scans
from .metrics import TrackingMetrics, evaluate_tracking
from .mht import MultipleHypothesisTracker
from .motion import ConstantVelocity
from .murty import k_best_assignments
from .planar import CartesianSensor, RangeBearingSensor
from .scoring import MultiRateTerm, ScoreTerm, TypeTerm, WeightedTerms
from .sensor import AirborneEOSensor, PlanarTerrain, wrap_angle
from .srif import InformationState, from_moments, predict, update, update_nonlinear
from .stopped import ModeStates, StoppedMode
from .synthetic import Truth, crossing_truth, stop_and_go_truth

__all__ = [
    "CLUTTER",
    "AirborneEOSensor",
    "Association",
    "BehaviorExperts",
    "BehaviorState",
    "BehaviorTerm",
    "CartesianSensor",
    "ConstantDetection",
    "ConstantVelocity",
    "DampedVelocity",
    "DetectionModel",
    "Hypothesis",
    "InformationState",
    "MeasurementModel",
    "ModeModel",
    "ModeStates",
    "MotionModel",
    "MultiRateTerm",
    "MultipleHypothesisTracker",
    "OutputLabels",
    "PlanarTerrain",
    "RangeBearingSensor",
    "Scan",
    "ScanResult",
    "ScoreTerm",
    "SpeedDetectionModel",
    "SpeedWindowModel",
    "StoppedMode",
    "TerrainModel",
    "TrackManagement",
    "TrackNode",
    "TrackReport",
    "TrackStates",
    "TrackingMetrics",
    "TwoModeFilter",
    "Truth",
    "TypeTerm",
    "WeightedTerms",
    "WindowSmoother",
    "build_tracker",
    "crossing_truth",
    "evaluate_tracking",
    "from_moments",
    "k_best_assignments",
    "predict",
    "simulate_scans",
    "stop_and_go_truth",
    "update",
    "update_nonlinear",
    "wrap_angle",
]
