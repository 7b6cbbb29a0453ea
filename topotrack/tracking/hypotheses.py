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

from topotrack._validation import check_array, check_instance, check_real

from .srif import InformationState
from .stopped import ModeStates

__all__ = [
    "Hypothesis",
    "NodeBlock",
    "ScanResult",
    "TrackNode",
    "TrackReport",
    "best_tracks",
    "report",
]


class NodeBlock:
    """The states of the track nodes one scan made, as stacked arrays (one row a node).

    The filter's compiled pass reads and writes whole blocks; a :class:`TrackNode` holds
    its block and row, and its ``mean``, ``info``, ``covariance`` and ``modes`` read that row.

    Attributes
    ----------
    R, z : (n, 4, 4), (n, 4) arrays or None
        Information pairs (:mod:`~topotrack.tracking.srif`).
    mean, cov : (n, 4), (n, 4, 4) arrays (``cov`` may be None)
        The moments.
    modes : ModeStates or None
        The mode-conditioned posteriors (with a stopped mode).
    """

    __slots__ = ("R", "cov", "mean", "modes", "z")

    def __init__(self, R, z, mean, cov=None, modes=None):
        self.R, self.z, self.mean, self.cov, self.modes = R, z, mean, cov, modes

    @classmethod
    def single(cls, info, mean, modes=None):
        """A block of one node from an InformationState (or None), its mean and mode states.

        ``mean`` is the state estimate (n,) (or None), ``modes`` a
        :class:`~topotrack.tracking.stopped.ModeStates` of one track (or None); all finite.
        """
        R = z = cov = None
        if info is not None:
            check_instance(info, "info", InformationState,
                           "an InformationState (e.g. from_moments(mean, covariance)) or None")
        if mean is not None:
            mean = check_array(mean, "mean", ndim=1, min_size=1)
        if modes is not None:
            check_instance(modes, "modes", ModeStates, "a ModeStates (one track's) or None")
            for name, x in zip(modes._fields, modes, strict=True):
                check_array(x, f"modes.{name}")
        if info is not None:
            R, z = np.asarray(info.R)[None], np.asarray(info.z)[None]
            known = info.__dict__.get("covariance")
            cov = None if known is None else np.asarray(known)[None]
        m = None if mean is None else np.asarray(mean)[None]
        if modes is not None:
            modes = ModeStates(*(np.asarray(x)[None] for x in modes))
        return cls(R, z, m, cov, modes)

    def __len__(self):
        return len(self.mean)


class TrackNode:
    """One track's state after one scan; shared between hypotheses (never modify one).

    The constructor takes the state as ``info``, ``mean`` and ``modes``; the tracker's own
    nodes instead point into the :class:`NodeBlock` of their scan (``block``, ``row``).

    Attributes
    ----------
    track_id : int
    time : float
    info : InformationState
    mean : (4,) array
    covariance : (4, 4) array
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
    block, row : NodeBlock, int
        Where the node's state is stored.
    """

    __slots__ = ("_info", "birth_score", "block", "confirmed", "max_score", "measurement",
                 "p_stop", "parent", "row", "score", "seen_speed", "seen_time", "term_states",
                 "time", "track_id")

    def __init__(self, track_id, time, info=None, mean=None, score=0.0, birth_score=0.0,
                 max_score=0.0, measurement=-1, term_states=(), confirmed=False, parent=None,
                 p_stop=0.0, seen_time=0.0, seen_speed=0.0, modes=None, *, block=None, row=0):
        if block is None:
            block = NodeBlock.single(info, mean, modes)
        self.track_id, self.time, self.block, self.row = track_id, time, block, row
        self.score, self.birth_score, self.max_score = score, birth_score, max_score
        self.measurement, self.term_states, self.confirmed = measurement, term_states, confirmed
        self.parent, self.p_stop = parent, p_stop
        self.seen_time, self.seen_speed = seen_time, seen_speed
        self._info = info

    @classmethod
    def child_of(cls, parent, time, block, row, measurement, p_stop):
        """A child of ``parent`` at ``time``, its state in ``block`` row ``row``.

        Score, status, term states and last detection are still the parent's: the score
        terms see the child so, then track management sets them
        (:meth:`~topotrack.tracking.management.TrackManagement.successors`).
        """
        node = cls.__new__(cls)
        node.track_id, node.time, node.block, node.row = parent.track_id, time, block, row
        node.score, node.birth_score = parent.score, parent.birth_score
        node.max_score, node.measurement = parent.max_score, measurement
        node.term_states, node.confirmed = parent.term_states, parent.confirmed
        node.parent, node.p_stop = parent, p_stop
        node.seen_time, node.seen_speed = parent.seen_time, parent.seen_speed
        node._info = None
        return node

    def __repr__(self):
        return (f"TrackNode(track_id={self.track_id}, time={self.time:g}, measurement="
                f"{self.measurement}, score={self.score:.3f}, confirmed={self.confirmed})")

    @property
    def mean(self):
        """The state estimate (4,): position (m) and velocity (m/s)."""
        return self.block.mean[self.row]

    @property
    def covariance(self):
        """The estimate's covariance (4, 4)."""
        cov = self.block.cov
        return self.info.covariance if cov is None else cov[self.row]

    @property
    def info(self):
        """The state as an :class:`~topotrack.tracking.srif.InformationState` (moments known)."""
        if self._info is None and self.block.R is not None:
            b, r = self.block, self.row
            self._info = InformationState.with_moments(
                b.R[r], b.z[r], b.mean[r], None if b.cov is None else b.cov[r])
        return self._info

    @property
    def modes(self):
        """The mode-conditioned posteriors of this track (ModeStates), or None."""
        modes = self.block.modes
        return None if modes is None else modes.take(self.row)

    def history(self, window):
        """``(times (w,), states (w, 4))`` of the track over the last ``window`` s, oldest first.

        ``window`` is a number >= 0 of seconds (``inf``: the whole history).
        """
        window = check_real(window, "window", minimum=0.0, allow_inf=True)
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
    covs = np.array([n.covariance for n in best]).reshape(len(best), 4, 4)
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
