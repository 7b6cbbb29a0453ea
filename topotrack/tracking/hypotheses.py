r"""The hypothesis tree: track nodes, multi-track hypotheses, and what the tracker reports.

A track is a chain of immutable :class:`TrackNode` s, one per scan, each pointing to its
``parent`` (the same track one scan earlier): the chain is the track's history, which
measurement it took at each scan (``measurement``, -1 for a miss) and its state estimate
then. A :class:`Hypothesis` is a tuple of track nodes (one per track it believes in) with a
normalized log-probability. Children share their parents' nodes and hypotheses share
nodes, so the tree is a directed acyclic graph of small objects, and a scan's work is done
once per distinct node.

The tracker's output for one scan is a :class:`ScanResult`: the best hypothesis's tracks as
:class:`TrackReport` s (with stable output ids, :mod:`~topotrack.tracking.labels`), and every
kept hypothesis.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .srif import InformationState, stacked_covariances
from .stopped import ModeStates

__all__ = ["Hypothesis", "ScanResult", "TrackNode", "TrackReport", "best_tracks", "report"]


@dataclass(frozen=True, eq=False, slots=True)
class TrackNode:
    """One track's state after one scan; immutable, shared between hypotheses.

    Attributes
    ----------
    track_id : int
    time : float
    info : InformationState
    mean : (4,) array
    score : float
        The track's LLR.
    birth_score : float
    max_score : float
    measurement : int
        Row of the scan's measurement this node used, -1 for a miss.
    term_states : tuple
        One state per score term.
    confirmed : bool
    parent : TrackNode or None
    p_stop : float
        Probability that the vehicle is stopped (0 without a stopped mode).
    seen_time, seen_speed : float
        Time (s) of the track's last detection and its moving-mode speed estimate then (m/s).
    modes : ModeStates or None
        With a stopped mode, the mode-conditioned posteriors that the next prediction mixes
        (:class:`~topotrack.tracking.stopped.ModeStates`, one track's;
        :class:`~topotrack.tracking.filter.TwoModeFilter`); ``info`` and ``mean`` are their
        merge.
    """

    track_id: int
    time: float
    info: InformationState
    mean: np.ndarray
    score: float
    birth_score: float
    max_score: float
    measurement: int
    term_states: tuple
    confirmed: bool
    parent: TrackNode | None = None
    p_stop: float = 0.0
    seen_time: float = 0.0
    seen_speed: float = 0.0
    modes: ModeStates | None = None

    def history(self, window):
        """``(times (w,), states (w, 4))`` of the track over the last ``window`` s, oldest first."""
        times, states = [], []
        node = self
        while node is not None and node.time >= self.time - window - 1e-9:
            times.append(node.time)
            states.append(node.mean)
            node = node.parent
        return np.array(times[::-1]), np.array(states[::-1])


@dataclass(frozen=True, eq=False)
class Hypothesis:
    """A multi-track hypothesis: its tracks and normalized log-probability."""

    tracks: tuple
    log_weight: float
    hid: int
    ancestors: tuple = ()

    @property
    def probability(self):
        return float(np.exp(self.log_weight))


@dataclass(frozen=True)
class TrackReport:
    """A track of the best hypothesis at one scan.

    Attributes
    ----------
    track_id : int
        The output track's id, stable when the best hypothesis changes
        (:mod:`~topotrack.tracking.labels`).
    state, covariance : (4,), (4, 4) arrays
    score : float
    measurement : int
        The scan's measurement row the track took, -1 for a miss.
    confirmed : bool
    node_id : int
        The id of the track in the hypothesis tree (:attr:`TrackNode.track_id`), the id
        that ``ScanResult.hypotheses`` and ``assignments`` use.
    """

    track_id: int
    state: np.ndarray
    covariance: np.ndarray
    score: float
    measurement: int
    confirmed: bool
    node_id: int = -1


@dataclass(frozen=True)
class ScanResult:
    """The tracker's output for one scan.

    Attributes
    ----------
    time : float
    tracks : list of TrackReport
        The best hypothesis's tracks (confirmed and tentative), with stable output ids.
    hypotheses : list of (float, tuple of int)
        Every kept hypothesis: probability and its tracks' node ids, best first.
    assignments : list of dict
        For each kept hypothesis, node id -> measurement row (-1 miss).
    """

    time: float
    tracks: list
    hypotheses: list
    assignments: list = field(default_factory=list)


def best_tracks(hypotheses):
    """The best hypothesis's track nodes, by tree id (the order of :func:`report`)."""
    return sorted(hypotheses[0].tracks, key=lambda n: n.track_id)


def report(t, hypotheses, ids):
    """The :class:`ScanResult` at time ``t`` of normalized ``hypotheses`` (best first).

    ``ids`` are the output ids of :func:`best_tracks` (:mod:`~topotrack.tracking.labels`).
    """
    best = best_tracks(hypotheses)
    covs = stacked_covariances([n.info for n in best])
    reports = [
        TrackReport(
            track_id=ids[i], state=n.mean.copy(), covariance=covs[i],
            score=n.score, measurement=n.measurement, confirmed=n.confirmed,
            node_id=n.track_id,
        )
        for i, n in enumerate(best)
    ]
    hyps = [(h.probability, tuple(sorted(n.track_id for n in h.tracks))) for h in hypotheses]
    assigns = [{n.track_id: n.measurement for n in h.tracks} for h in hypotheses]
    return ScanResult(time=t, tracks=reports, hypotheses=hyps, assignments=assigns)
