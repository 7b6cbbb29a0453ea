r"""Reid's hypothesis-oriented multiple hypothesis tracker with LLR track scores.

Each scan :math:`Z(k)` updates the multi-track hypotheses :math:`\Omega^{k-1}_g`
by Reid's recursion (paper, eq. reid): every parent spawns its best children
:math:`\Psi_h`, whose log-weight is the parent's plus the sum of track-score
changes (Bar-Shalom, Willett and Tian 2011; Blackman and Popoli 1999, ch. 6):

.. math::

    \Delta L = \begin{cases}
      \ln P_D + \ln \mathcal N(\nu; 0, S) - \ln \beta_{FA} + \sum_t \Delta L_t
        & \text{track takes a measurement} \\
      \ln(1 - P_D) + \sum_t \Delta L_t & \text{missed detection} \\
      \ln(1 + \beta_{NT} / \beta_{FA}) + \sum_t \Delta L_t & \text{new track}
    \end{cases}

with :math:`\ln \mathcal N(\nu; 0, S)` from the SRIF
(:func:`~topotrack.tracking.srif.update_nonlinear`), :math:`P_D` the detection
probability at the track's predicted speed, and
:math:`\Delta L_t` the extra :class:`~topotrack.tracking.scoring.ScoreTerm` s.
A measurement no track takes starts a tentative track in every child: it is a new
target or a false alarm, which is not branched on, so its likelihood is the sum
:math:`\beta_{NT} + \beta_{FA}`, relative to the false alarm :math:`\beta_{FA}` that every
score is measured against (Reid 1979's hypothesis weights summed over the two labels;
an earlier version weighted it :math:`\ln(\beta_{NT} / \beta_{FA})`, as if it were surely
a new target, which penalized unexplained measurements by
:math:`\ln(\beta_{NT} / (\beta_{NT} + \beta_{FA}))`, -3.7 nats in the trials);
tentative tracks are confirmed or deleted by a
sequential probability ratio test on their score gain since birth, confirmed
tracks are deleted when their score falls ``deletion_drop`` below its maximum.

:math:`P_D` of a confirmed track is :math:`P_D(|\hat v|)` at its predicted
speed, as the paper's setting asks: misses cost a track whose estimate has
slowed almost nothing. (A track that did not see its car brake, because
detections thin out as it slows, coasts on at speed and is deleted after a few
seconds of misses: the confused tracklets at intersections the paper describes.
With ``stopped_mode`` the confirmed tracks use the mean :math:`P_D` too, and a
parked car is a mode of its own; see :mod:`topotrack.tracking.stopped`.)
A tentative track's velocity is barely known (a new
track starts at zero velocity with ``initial_speed_sigma``), and
:math:`P_D(0)` would make tracks born on false alarms immortal; for those we use
the mean of :math:`P_D` over the predicted velocity distribution
(:meth:`~topotrack.tracking.sensor.SpeedDetectionModel.expected`). The paper
does not say how its tracker handles this; this is our choice.

Per parent, tracks and the measurements they gate form independent clusters
(union-find); each cluster's :math:`m \times (n + m)` cost matrix (rows
measurements; columns the :math:`n` tracks, cost :math:`-(\Delta L_{update} -
\Delta L_{miss})` inside the gate, then one new-track column per measurement,
cost :math:`-\Delta L_{new}`; an unused track column is a miss) gives its k best
assignments by Murty's algorithm (:func:`~topotrack.tracking.murty.k_best_assignments`;
a cluster of one track and one measurement, the commonest, needs no solver); the
clusters' lists are combined into the parent's k best children. All children of
all parents are ranked, N-scan pruned if asked, duplicates merged, and the best
``max_hypotheses`` kept (children below the cut are dropped, even a duplicate of a
kept one) and normalized.

Tracks are immutable nodes in a tree: children share their parent, and
hypotheses share nodes, so a scan's work is done once per distinct node.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import NamedTuple

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.stats import chi2

from topotrack._validation import (
    ParameterError,
    check_bool,
    check_integer,
    check_positive,
    check_probability,
    check_real,
)

from .filter import TwoModeFilter, birth_information
from .murty import k_best_assignments
from .srif import InformationState, stacked_covariances

__all__ = [
    "Hypothesis",
    "MultipleHypothesisTracker",
    "ScanResult",
    "TrackNode",
    "TrackReport",
]


_ID_MEMORY = 20  # detections (the last ones) compared when output ids are carried over
_CONFIRM = float(np.log(0.9 / 1e-3))
_DELETE = float(np.log(0.1 / 0.999))


def _build(tracks, fixed, choices):
    """A child's track nodes: the parent's tracks' successors in order, then new tracks by row."""
    full = dict(fixed)
    for choice in choices:
        full.update(choice)
    nodes = [full[id(nd)] for nd in tracks]
    new = sorted((key[1], v) for key, v in full.items() if isinstance(key, tuple))
    return nodes + [v for _, v in new]


def _one(modes, a):
    """Track ``a``'s mode-conditioned posteriors out of a batch's (None stays None)."""
    return None if modes is None else tuple(m[a] for m in modes)


class _Kinematics(NamedTuple):
    """One child's kinematics before its score terms: what a scan did to a parent node."""

    parent: TrackNode
    info: InformationState
    mean: np.ndarray
    row: int  # the measurement taken, -1 for a miss
    p_stop: float
    delta: float  # the kinematic score change
    modes: tuple | None = None  # the mode-conditioned posteriors (Estimate.modes), one track's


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
    modes : tuple or None
        With a stopped mode, the mode-conditioned posteriors ``(mean_moving, cov_moving,
        mean_stopped, cov_stopped)`` that the next prediction mixes
        (:class:`~topotrack.tracking.filter.TwoModeFilter`); ``info`` and ``mean`` are their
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
    modes: tuple | None = None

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
        The output track's id, stable when the best hypothesis changes (see
        :class:`MultipleHypothesisTracker`, "Output ids").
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


class MultipleHypothesisTracker:
    r"""Hypothesis-oriented MHT on angle scans, with SRIF kinematics and pluggable terms.

    Parameters
    ----------
    sensor : AirborneEOSensor
        Measurement model :math:`h`, its Jacobian, noise, detection model and
        back-projection (for starting tracks).
    motion : ConstantVelocity
    terms : sequence of ScoreTerm, default=()
    max_hypotheses : int, default=10
    k_best : int, optional
        Children per parent (default ``max_hypotheses``).
    gate_probability : float, default=0.9999
        Chi-square gate on :math:`\nu^T S^{-1} \nu` (2 degrees of freedom).
    clutter_rate : float, optional
        Expected false alarms per scan, default ``sensor.clutter_rate``;
        :math:`\beta_{FA}` = rate / ``scan.volume``.
    birth_rate : float, default=0.05
        Expected new targets per scan; :math:`\beta_{NT}` = rate / ``scan.volume``.
    initial_speed_sigma : float, default=10.0
        Standard deviation (m/s) of each velocity component of a new track.
    confirm_threshold : float, default=ln(0.9 / 1e-3)
        SPRT upper threshold on the gain since birth, :math:`\ln((1-\beta)/\alpha)`.
    delete_threshold : float, default=ln(0.1 / 0.999)
        SPRT lower threshold, :math:`\ln(\beta/(1-\alpha))`.
    deletion_drop : float, default=15.0
        A confirmed track is deleted when its score is this far below its maximum.
    n_scan : int, optional
        N-scan pruning: keep only hypotheses that agree with the best on all
        decisions older than ``n_scan`` scans.
    max_iterations : int, default=5
        Most Gauss-Newton iterations of the angle update; they stop earlier once
        a step is below ``1e-6 * (1 + |x|)`` (a tenth of a millimetre here).
    merge_threshold : float, default=0.0
        Two children with the same tracks (by id and status) merge, their
        probabilities summed, when every pair of their track states is within
        squared Mahalanobis distance ``merge_threshold`` and the score terms
        report equal states (:meth:`ScoreTerm.same_state`). Without it, an old
        decision that no longer changes any estimate (a false alarm taken or
        missed many scans ago) can split the hypothesis budget in two for ever.
        ``0`` (the default) merges identical children only: on the crossing of
        ``benchmarks/tracker.py`` (30 seeds) ``1e-3`` and ``0`` gave the same
        number of identity switches to within noise.
    negative_information : bool, default=False
        Update the state on a missed detection as well as the score. With
        :math:`P_D(v) = P_{\max} - (P_{\max} - P_{\min}) e^{-|v|^2/v_0^2}`
        (:class:`~topotrack.tracking.SpeedDetectionModel`) and the predicted
        state :math:`\mathcal N(\bar x, P)`, the posterior after a miss is
        exactly the two-component mixture

        .. math::

            p(x \mid \text{miss}) \propto (1 - P_{\max})\,\mathcal N(x; \bar x, P)
              + (P_{\max} - P_{\min})\, e^{-|v|^2/v_0^2}\,\mathcal N(x; \bar x, P),

        whose second component is the Kalman update of :math:`\bar x` on the
        pseudo-measurement :math:`v = 0` with noise :math:`(v_0^2/2) I`, of
        weight :math:`(P_{\max} - P_{\min})\,\mathbb E[e^{-|v|^2/v_0^2}]`; the
        mixture is moment-matched to one Gaussian. A track that stops being
        detected is thereby told its car slowed (and is behind the coasted
        position). The paper does not describe a miss update; off by default
        (on the intersection trials it turns tracks lost during the stop into
        swapped ones: see :mod:`topotrack.experiments.intersection_trial`).
    stopped_mode : StoppedMode, optional
        A second motion mode for parked vehicles
        (:class:`~topotrack.tracking.stopped.StoppedMode`: each confirmed
        track carries :math:`P(\text{stopped})`, both modes are predicted,
        updated and merged every scan). With it the moving mode's :math:`P_D`
        is the mean over its predicted velocity law
        (:meth:`~topotrack.tracking.sensor.SpeedDetectionModel.expected`),
        for confirmed tracks too: a moving-mode estimate near 0 m/s with a
        spread of metres per second is not a slow car, and only then do
        misses tell the two modes apart. Default ``None``: one mode, as
        before.

    Output ids
    ----------
    Tracks in the hypothesis tree keep the id they were born with, and two hypotheses may
    hold different trees for the same vehicle (one born on its first detection, one on a
    later one); so when the best hypothesis changes, its track ids may jump. The output
    (:attr:`TrackReport.track_id`) is carried over instead: each track of the new best
    hypothesis takes the id of the previous scan's output track with which it shares the
    most of their last 20 detections (scan times and measurement rows; a car waiting at a
    light may go undetected for many seconds), matched one to one for the largest total; a
    track that shares none gets a new id.
    :attr:`TrackReport.node_id` keeps the tree's id.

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
        sensor,
        motion,
        terms=(),
        max_hypotheses=10,
        k_best=None,
        gate_probability=0.9999,
        clutter_rate=None,
        birth_rate=0.05,
        initial_speed_sigma=10.0,
        confirm_threshold=_CONFIRM,
        delete_threshold=_DELETE,
        deletion_drop=15.0,
        n_scan=None,
        max_iterations=5,
        merge_threshold=0.0,
        negative_information=False,
        stopped_mode=None,
    ):
        self.sensor = sensor
        self.motion = motion
        self.terms = tuple(terms)
        self.max_hypotheses = max_hypotheses
        self.k_best = k_best
        self.gate_probability = gate_probability
        self.clutter_rate = clutter_rate
        self.birth_rate = birth_rate
        self.initial_speed_sigma = initial_speed_sigma
        self.confirm_threshold = confirm_threshold
        self.delete_threshold = delete_threshold
        self.deletion_drop = deletion_drop
        self.n_scan = n_scan
        self.max_iterations = max_iterations
        self.merge_threshold = merge_threshold
        self.negative_information = negative_information
        self.stopped_mode = stopped_mode
        self._validate()

    # ------------------------------------------------------------------ setup
    def _validate(self):
        """Check every parameter (:mod:`topotrack._validation`); return the false-alarm rate."""
        check_integer(self.max_hypotheses, "max_hypotheses", minimum=1)
        if self.k_best is not None:
            check_integer(self.k_best, "k_best", minimum=1)
        check_probability(self.gate_probability, "gate_probability", open_low=True,
                          open_high=True)  # fmt: skip
        if not hasattr(self.sensor, "clutter_rate") or not hasattr(self.sensor, "measure"):
            raise ParameterError(f"sensor must be a sensor model such as AirborneEOSensor, "
                                 f"got {type(self.sensor).__name__} {self.sensor!r:.60}")
        rate = self.sensor.clutter_rate if self.clutter_rate is None else self.clutter_rate
        check_positive(rate, "clutter_rate")
        check_positive(self.birth_rate, "birth_rate")
        check_positive(self.initial_speed_sigma, "initial_speed_sigma")
        check_real(self.confirm_threshold, "confirm_threshold")
        check_real(self.delete_threshold, "delete_threshold")
        if not self.delete_threshold < self.confirm_threshold:
            raise ParameterError(f"delete_threshold must be below confirm_threshold "
                                 f"({self.confirm_threshold!r}), got {self.delete_threshold!r}")
        check_positive(self.deletion_drop, "deletion_drop")
        if self.n_scan is not None:
            check_integer(self.n_scan, "n_scan", minimum=1)
        check_integer(self.max_iterations, "max_iterations", minimum=1)
        check_real(self.merge_threshold, "merge_threshold", minimum=0.0)
        check_bool(self.negative_information, "negative_information")
        return rate

    def reset(self):
        """Forget all hypotheses; the next scan starts from nothing."""
        self._rate_fa = self._validate()
        self._gate = float(chi2.ppf(self.gate_probability, df=2))
        self._next_track = 0
        self._next_hyp = 1
        self._shown = []  # the last scan's output: (output id, track node)
        self._next_output = 0
        self.hypotheses_ = [Hypothesis(tracks=(), log_weight=0.0, hid=0)]
        self.time_ = None
        self._filter = TwoModeFilter(
            sensor=self.sensor, motion=self.motion, stopped_mode=self.stopped_mode,
            negative_information=self.negative_information,
            max_iterations=int(self.max_iterations), tolerance=1e-6,
        )
        return self

    def run(self, scans):
        """Process ``scans`` from a fresh start; returns a list of :class:`ScanResult`."""
        self.reset()
        return [self.step(scan) for scan in scans]

    # ------------------------------------------------------------- per scan
    def _check_scan(self, scan):
        Z = np.asarray(scan.measurements, dtype=float)
        if Z.ndim != 2 or Z.shape[1] != 2:
            if Z.size == 0:
                Z = np.empty((0, 2))
            else:
                raise ValueError(
                    f"scan.measurements must have shape (m, 2), got {np.shape(scan.measurements)}"
                )
        if not np.all(np.isfinite(Z)):
            raise ValueError("scan.measurements must be finite, got NaN or inf")
        t = float(scan.time)
        if not np.isfinite(t):
            raise ValueError(f"scan.time must be finite, got {scan.time!r}")
        if self.time_ is not None and t < self.time_:
            raise ValueError(
                f"scan.time must not go backwards: got {t!r} after {self.time_!r}"
            )
        if not (np.isfinite(scan.volume) and scan.volume > 0):
            raise ValueError(f"scan.volume must be a finite number > 0, got {scan.volume!r}")
        return Z, t

    def _score_children(self, kids, t, scan):
        """New track nodes at ``t`` from each child's :class:`_Kinematics`.

        Each term scores all children in one call
        (:meth:`~topotrack.tracking.scoring.ScoreTerm.score_children`: it sees
        the new node's kinematics and history); then score and status are set.
        """
        deltas = [kid.delta for kid in kids]
        states = [kid.parent.term_states for kid in kids]
        if self.terms:
            bases = [TrackNode(nd.track_id, t, info, mean, nd.score, nd.birth_score,
                               nd.max_score, row, nd.term_states, nd.confirmed, nd, p_stop)
                     for nd, info, mean, row, p_stop, _, _ in kids]
            per_term = [
                term.score_children(
                    [(kid.parent.term_states[i], kid.row, base)
                     for kid, base in zip(kids, bases, strict=True)],
                    scan=scan,
                )
                for i, term in enumerate(self.terms)
            ]
            states = []
            for c, scored in enumerate(zip(*per_term, strict=True)):
                for d, _ in scored:  # in the terms' order, as the score adds them
                    deltas[c] += d
                states.append(tuple(st for _, st in scored))
        out = []
        for (nd, info, mean, row, p_stop, _, modes), delta, st in zip(kids, deltas, states,
                                                                       strict=True):
            score = nd.score + delta
            v = mean if modes is None else modes[0]  # the speed if it moves
            seen = (t, float(np.hypot(v[2], v[3]))) if row >= 0 else (nd.seen_time,
                                                                       nd.seen_speed)
            out.append(TrackNode(
                nd.track_id, t, info, mean, score, nd.birth_score, max(nd.max_score, score), row,
                st, nd.confirmed or score - nd.birth_score >= self.confirm_threshold, nd, p_stop,
                *seen, modes,
            ))
        return out

    def _alive(self, node):
        if node.confirmed:
            return node.score >= node.max_score - self.deletion_drop
        return node.score - node.birth_score >= self.delete_threshold

    def _expand_all(self, nodes, Z, t, scan, ln_fa):
        """For each distinct node: its miss child and ``{row: update child}`` for gated rows.

        The prediction, gating and Gauss-Newton updates of all nodes and gated
        pairs are done as stacked (batched) linear algebra by the tracker's
        :class:`~topotrack.tracking.filter.TwoModeFilter`.
        """
        out = {}
        if not nodes:
            return out
        filt = self._filter
        two_mode = filt.stopped_mode is not None
        infos = [nd.info for nd in nodes]
        modes = None
        if two_mode:
            means, covs = np.stack([nd.mean for nd in nodes]), stacked_covariances(infos)
            modes = tuple(np.stack([merged if nd.modes is None else nd.modes[i]
                                    for nd, merged in zip(nodes, both, strict=True)])
                          for i, both in enumerate((means, covs, means, covs)))
        pred = filt.predict(
            np.stack([i.R for i in infos]), np.stack([i.z for i in infos]),
            np.array([t - nd.time for nd in nodes]),
            confirmed=np.array([nd.confirmed for nd in nodes]),
            mean=means if two_mode else None,
            cov=covs if two_mode else None,
            p_stop=np.array([nd.p_stop for nd in nodes]) if two_mode else None,
            seen_speed=np.array([nd.seen_speed for nd in nodes]) if two_mode else None,
            since_seen=np.array([t - nd.seen_time for nd in nodes]) if two_mode else None,
            modes=modes,
        )  # fmt: skip
        pairs = np.argwhere(filt.gate(pred, Z, t, self._gate)) if len(Z) else np.empty((0, 2), int)
        miss = filt.miss(pred)
        # every child's kinematics, then the score terms see them all at once
        p_miss, ln_miss = miss.p_stop.tolist(), miss.log_likelihood.tolist()
        kids = [_Kinematics(nd, InformationState.with_moments(miss.R[a], miss.z[a], miss.mean[a],
                                                              miss.cov[a]),
                            miss.mean[a], -1, p_miss[a], ln_miss[a], _one(miss.modes, a))
                for a, nd in enumerate(nodes)]  # fmt: skip
        if len(pairs):
            upd = filt.update(pred, pairs[:, 0], Z[pairs[:, 1]], t)
            gain, p_upd = (upd.log_likelihood - ln_fa).tolist(), upd.p_stop.tolist()
            kids += [_Kinematics(nodes[a], InformationState.with_moments(upd.R[q], upd.z[q],
                                                                         upd.mean[q]),
                                 upd.mean[q], jj, p_upd[q], gain[q], _one(upd.modes, q))
                     for q, (a, jj) in enumerate(pairs.tolist())]  # fmt: skip
        for kid, child in zip(kids, self._score_children(kids, t, scan), strict=True):
            if kid.row < 0:
                out[id(kid.parent)] = (child, {})
            else:
                out[id(kid.parent)][1][kid.row] = child
        return out

    def _births(self, Z, t, scan, ln_ratio):
        """New-track nodes for every measurement row (back-projection, batched)."""
        sensor = self.sensor
        if not len(Z):
            return []
        R, zz, x0 = birth_information(sensor, Z, t, self.initial_speed_sigma)
        out = []
        for j in range(len(Z)):
            node = TrackNode(
                track_id=self._next_track + j, time=t,
                info=InformationState.with_moments(R[j], zz[j], x0[j]), mean=x0[j],
                score=ln_ratio, seen_time=t,
                birth_score=ln_ratio, max_score=ln_ratio, measurement=j, term_states=(),
                confirmed=False,
            )
            if self.terms:
                delta, states = ln_ratio, []
                for term in self.terms:
                    d, s_ = term.birth(scan=scan, index=j, node=node)
                    delta += d
                    states.append(s_)
                node = replace(node, score=delta, birth_score=delta, max_score=delta,
                               term_states=tuple(states))
            out.append(node)
        self._next_track += len(Z)
        return out

    def step(self, scan):
        """Process one scan; returns its :class:`ScanResult`."""
        if not hasattr(self, "hypotheses_"):
            self.reset()
        Z, t = self._check_scan(scan)
        ln_fa = float(np.log(self._rate_fa / scan.volume))
        # an unassigned measurement is a new target or a false alarm (not branched on):
        # its likelihood beta_NT + beta_FA, relative to the false alarm's beta_FA
        ln_birth = float(np.log1p(self.birth_rate / self._rate_fa))
        m = len(Z)

        distinct = {}
        for hyp in self.hypotheses_:
            for node in hyp.tracks:
                distinct.setdefault(id(node), node)
        expanded = self._expand_all(list(distinct.values()), Z, t, scan, ln_fa)
        births = self._births(Z, t, scan, ln_birth)
        birth = births.__getitem__
        cache = {}

        k = int(self.k_best or self.max_hypotheses)
        gated = sorted({j for miss_upd in expanded.values() for j in miss_upd[1]})
        gated_set = set(gated)
        lone = {("b", j): births[j] for j in range(m) if j not in gated_set}
        lone_rows = (gated, sum(b.score for b in lone.values()), lone)
        children = []
        for hyp in self.hypotheses_:
            for score, parts in self._children(hyp, expanded, lone_rows, k, birth, cache):
                children.append((hyp.log_weight + score, hyp, parts))
        children.sort(key=lambda c: -c[0])
        n_scan = int(self.n_scan or 1)
        if self.n_scan is not None:
            # N-scan pruning: decisions older than n_scan scans follow the best child
            best = (children[0][1].hid,) + children[0][1].ancestors
            if len(best) >= n_scan:
                children = [c for c in children
                            if ((c[1].hid,) + c[1].ancestors)[n_scan - 1] == best[n_scan - 1]]

        alive = {}
        kept, index = [], {}
        for lw, parent, parts in children:
            if len(kept) >= self.max_hypotheses:
                break  # children below the cut are dropped (duplicates of kept ones too)
            tracks = _build(parent.tracks, *parts)
            for nd in tracks:
                if id(nd) not in alive:
                    alive[id(nd)] = self._alive(nd)
            tracks = tuple(sorted((nd for nd in tracks if alive[id(nd)]),
                                  key=lambda nd: nd.track_id))
            key = tuple((nd.track_id, nd.confirmed) for nd in tracks)
            twin = next((i for i in index.get(key, ()) if self._equivalent(kept[i].tracks, tracks)),
                        None)
            if twin is not None:
                kept[twin] = replace(
                    kept[twin], log_weight=float(np.logaddexp(kept[twin].log_weight, lw))
                )
                continue
            index.setdefault(key, []).append(len(kept))
            anc = ((parent.hid,) + parent.ancestors)[:n_scan]
            kept.append(Hypothesis(tracks=tracks, log_weight=lw, hid=self._next_hyp,
                                   ancestors=anc))
            self._next_hyp += 1
        kept.sort(key=lambda h: -h.log_weight)  # merging duplicates can reorder
        lw = np.array([h.log_weight for h in kept])
        top = lw.max()
        total = top + np.log(np.sum(np.exp(lw - top)))  # logsumexp; scipy's costs 5 % of a scan
        self.hypotheses_ = [replace(h, log_weight=float(h.log_weight - total)) for h in kept]
        self.time_ = t
        return self._result(t)

    def _equivalent(self, a, b):
        """Whether two track tuples (same ids, same order) predict the same future."""
        for na, nb in zip(a, b, strict=True):
            if na is nb:
                continue
            if self.merge_threshold == 0:
                return False
            d = nb.info.R @ (na.mean - nb.mean)
            if float(d @ d) > self.merge_threshold or abs(na.p_stop - nb.p_stop) > 1e-9:
                return False
            for term, sa, sb in zip(self.terms, na.term_states, nb.term_states, strict=True):
                if not term.same_state(sa, sb):
                    return False
        return True

    def _children(self, hyp, expanded, rows, k, birth, cache):
        """The k best ``(score change, (fixed, choices))`` children of one parent, by cluster.

        :func:`_build` turns ``(fixed, choices)`` into the child's track nodes;
        it is called only for children that make the cut.
        """
        tracks = hyp.tracks
        n = len(tracks)
        rows, lone_score, lone = rows  # rows some track gates; the rest start tracks anyway
        pos = {j: n + q for q, j in enumerate(rows)}
        # union-find over tracks (0..n-1) and gated measurements (n..)
        parent = list(range(n + len(rows)))

        def find(a):
            while parent[a] != a:
                parent[a] = parent[parent[a]]
                a = parent[a]
            return a

        for i, node in enumerate(tracks):
            for j in expanded[id(node)][1]:
                ra, rb = find(i), find(pos[j])
                if ra != rb:
                    parent[max(ra, rb)] = min(ra, rb)
        clusters = {}
        for a in range(n + len(rows)):
            if a < n:
                clusters.setdefault(find(a), ([], []))[0].append(a)
            else:
                clusters.setdefault(find(a), ([], []))[1].append(rows[a - n])

        # clusters with a single option are fixed; the others' option lists are
        # combined into the k best joint options
        fixed, fixed_score = dict(lone), lone_score
        options = [(0.0, ())]  # (score, one {id(track) or ('b', j): node} per cluster)
        for tr, ms in clusters.values():
            key = (tuple(id(tracks[i]) for i in tr), tuple(ms))
            if key not in cache:  # the same cluster recurs in other parents
                cache[key] = self._cluster_options(tracks, tr, ms, expanded, k, birth)
            opts = cache[key]
            if len(opts) == 1:
                fixed_score += opts[0][0]
                fixed.update(opts[0][1])
                continue
            merged = [(s1 + s2, c1 + (c2,)) for s1, c1 in options for s2, c2 in opts]
            merged.sort(key=lambda o: -o[0])
            options = merged[:k]
        return [(fixed_score + score, (fixed, choice)) for score, choice in options]

    def _cluster_options(self, tracks, tr, ms, expanded, k, birth):
        if not tr:  # a lone measurement: it starts a track
            return [(birth(ms[0]).score, {("b", ms[0]): birth(ms[0])})]
        miss = {id(tracks[i]): expanded[id(tracks[i])][0] for i in tr}
        base = sum(expanded[id(tracks[i])][0].score - tracks[i].score for i in tr)
        if not ms:
            return [(base, dict(miss))]
        nt, nm = len(tr), len(ms)
        if nt == 1 and nm == 1:  # the commonest cluster: take the measurement or miss it
            nd, j = tracks[tr[0]], ms[0]
            upd, b = expanded[id(nd)][1][j], birth(j)
            take = (base + (upd.score - miss[id(nd)].score), {id(nd): upd})
            start = (base + b.score, {**miss, ("b", j): b})
            return ([take, start] if take[0] >= start[0] else [start, take])[:k]
        C = np.full((nm, nt + nm), np.inf)
        for a, j in enumerate(ms):
            b = birth(j)
            C[a, nt + a] = -b.score
            for c, i in enumerate(tr):
                upd = expanded[id(tracks[i])][1].get(j)
                if upd is not None:
                    C[a, c] = -(upd.score - miss[id(tracks[i])].score)
        opts = []
        for cost, cols in k_best_assignments(C, k):
            choice = dict(miss)
            for a, col in enumerate(cols):
                j = ms[a]
                if col < nt:
                    nd = tracks[tr[col]]
                    choice[id(nd)] = expanded[id(nd)][1][j]
                else:
                    choice[("b", j)] = birth(j)
            opts.append((base - cost, choice))
        return opts

    def _output_ids(self, best):
        """Stable output ids of the best hypothesis's tracks (see "Output ids").

        Each track takes the id of the previous scan's output track with which it shares the
        most of their last ``_ID_MEMORY`` detections (times and rows), one to one (maximum
        total overlap); a track that shares none gets a new id.
        """

        def detections(node):
            out = set()
            while node is not None and len(out) < _ID_MEMORY:
                if node.measurement >= 0:
                    out.add((node.time, node.measurement))
                node = node.parent
            return out

        ids = [-1] * len(best)
        if self._shown and best:
            new = [detections(n) for n in best]
            old = [detections(n) for _, n in self._shown]
            overlap = np.array([[len(a & b) for b in old] for a in new])
            rows, cols = linear_sum_assignment(-overlap)
            for r, c in zip(rows.tolist(), cols.tolist(), strict=True):
                if overlap[r, c] > 0:
                    ids[r] = self._shown[c][0]
        for i in range(len(best)):
            if ids[i] < 0:
                ids[i] = self._next_output
                self._next_output += 1
        self._shown = list(zip(ids, best, strict=True))
        return ids

    def _result(self, t):
        best = sorted(self.hypotheses_[0].tracks, key=lambda n: n.track_id)
        covs = stacked_covariances([n.info for n in best])
        ids = self._output_ids(best)
        reports = [
            TrackReport(
                track_id=ids[i], state=n.mean.copy(), covariance=covs[i],
                score=n.score, measurement=n.measurement, confirmed=n.confirmed,
                node_id=n.track_id,
            )
            for i, n in enumerate(best)
        ]
        hyps = [(h.probability, tuple(sorted(n.track_id for n in h.tracks)))
                for h in self.hypotheses_]
        assigns = [{n.track_id: n.measurement for n in h.tracks} for h in self.hypotheses_]
        return ScanResult(time=t, tracks=reports, hypotheses=hyps, assignments=assigns)
