r"""Track management: births, the sequential ratio test, deletion, and the hypothesis budget.

* **Births.** Every measurement of a scan starts a tentative track in every child (back-
  projected to the ground, zero velocity with ``initial_speed_sigma``:
  :func:`~topotrack.tracking.filter.birth_information`). A measurement no track takes is a
  new target or a false alarm, which is not branched on, so its likelihood is the sum
  :math:`\beta_{NT} + \beta_{FA}`, relative to the false alarm :math:`\beta_{FA}` that every
  score is measured against: a new track's score is :math:`\ln(1 + \beta_{NT} / \beta_{FA})`
  (Reid 1979's hypothesis weights summed over the two labels; an earlier version weighted
  it :math:`\ln(\beta_{NT} / \beta_{FA})`, as if it were surely a new target, which
  penalized unexplained measurements by :math:`\ln(\beta_{NT} / (\beta_{NT} + \beta_{FA}))`,
  -3.7 nats in the trials), plus the score terms' births.
* **The sequential probability ratio test.** A tentative track is confirmed once its score
  gain since birth reaches ``confirm_threshold`` :math:`\ln((1-\beta)/\alpha)` and deleted
  once it falls to ``delete_threshold`` :math:`\ln(\beta/(1-\alpha))` (Wald; Blackman and
  Popoli 1999, sec. 6.2); a confirmed track is deleted when its score falls
  ``deletion_drop`` below its maximum.
* **Pruning and merging** (:meth:`TrackManagement.select`): all children of all parents are
  ranked; N-scan pruning keeps only those that agree with the best on every decision older
  than ``n_scan`` scans (if asked); deleted tracks are dropped; two children with the same
  tracks whose states are equivalent (:meth:`TrackManagement.equivalent`) merge, their
  probabilities summed; the best ``max_hypotheses`` are kept (children below the cut are
  dropped, even a duplicate of a kept one) and normalized.
"""

from __future__ import annotations

import operator

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_integer,
    check_positive,
    check_real,
)

from .filter import INITIAL_SPEED_SIGMA_RANGE
from .hypotheses import Hypothesis, NodeBlock, TrackNode

__all__ = ["CONFIRM_THRESHOLD", "DELETE_THRESHOLD", "TrackManagement"]

_TRACK_ID = operator.attrgetter("track_id")

CONFIRM_THRESHOLD = float(np.log(0.9 / 1e-3))
"""The ratio test's default upper threshold :math:`\\ln((1 - \\beta)/\\alpha)`, with
:math:`\\alpha = 10^{-3}`, :math:`\\beta = 0.1`."""

DELETE_THRESHOLD = float(np.log(0.1 / 0.999))
"""The ratio test's default lower threshold :math:`\\ln(\\beta/(1 - \\alpha))`."""


class TrackManagement:
    """Births, the ratio test, deletion, N-scan pruning, merging and the hypothesis budget.

    Parameters
    ----------
    birth_rate : float, default=0.05
        Expected new targets per scan; :math:`\\beta_{NT}` = rate / ``scan.volume``.
    initial_speed_sigma : float, default=10.0
        Standard deviation (m/s) of each velocity component of a new track, in
        :data:`~topotrack.tracking.filter.INITIAL_SPEED_SIGMA_RANGE` ([1e-150, 1e150]: its
        information :math:`1/\\sigma^2` a normal float).
    confirm_threshold : float, default=CONFIRM_THRESHOLD
    delete_threshold : float, default=DELETE_THRESHOLD
        Below ``confirm_threshold``.
    deletion_drop : float, default=15.0
        A confirmed track is deleted when its score is this far below its maximum.
    max_hypotheses : int, default=10
        Hypotheses kept after each scan (the paper's 10).
    n_scan : int, optional
        N-scan pruning: keep only hypotheses that agree with the best on all decisions
        older than ``n_scan`` scans.
    merge_threshold : float, default=0.0
        Two children with the same tracks (by id and status) merge when every pair of their
        track states is within squared Mahalanobis distance ``merge_threshold`` and the
        score terms report equal states (:meth:`ScoreTerm.same_state
        <topotrack.tracking.scoring.ScoreTerm.same_state>`). Without it, an old decision that
        no longer changes any estimate (a false alarm taken or missed many scans ago) can
        split the hypothesis budget in two for ever. ``0`` (the default) merges identical
        children only: on the crossing of ``benchmarks/tracker.py`` (30 seeds) ``1e-3`` and
        ``0`` gave the same number of identity switches to within noise.

    Examples
    --------
    >>> m = TrackManagement(birth_rate=0.5)
    >>> round(m.birth_log_ratio(2.0), 4)  # ln(1 + 0.5 / 2)
    0.2231
    """

    def __init__(self, *, birth_rate=0.05, initial_speed_sigma=10.0,
                 confirm_threshold=CONFIRM_THRESHOLD, delete_threshold=DELETE_THRESHOLD,
                 deletion_drop=15.0, max_hypotheses=10, n_scan=None, merge_threshold=0.0):
        self.birth_rate = check_positive(birth_rate, "birth_rate")
        self.initial_speed_sigma = check_real(
            initial_speed_sigma, "initial_speed_sigma", minimum=INITIAL_SPEED_SIGMA_RANGE[0],
            maximum=INITIAL_SPEED_SIGMA_RANGE[1])
        self.confirm_threshold = check_real(confirm_threshold, "confirm_threshold")
        self.delete_threshold = check_real(delete_threshold, "delete_threshold")
        if not self.delete_threshold < self.confirm_threshold:
            raise ParameterError(f"delete_threshold must be below confirm_threshold "
                                 f"({confirm_threshold!r}), got {delete_threshold!r}")
        self.deletion_drop = check_positive(deletion_drop, "deletion_drop")
        self.max_hypotheses = check_integer(max_hypotheses, "max_hypotheses", minimum=1)
        self.n_scan = None if n_scan is None else check_integer(n_scan, "n_scan", minimum=1)
        self.merge_threshold = check_real(merge_threshold, "merge_threshold", minimum=0.0)

    def __repr__(self):
        return (f"TrackManagement(birth_rate={self.birth_rate:g}, deletion_drop="
                f"{self.deletion_drop:g}, max_hypotheses={self.max_hypotheses}, n_scan="
                f"{self.n_scan}, merge_threshold={self.merge_threshold:g})")

    # ------------------------------------------------------------------ births
    def birth_log_ratio(self, clutter_rate):
        """A new track's kinematic score :math:`\\ln(1 + \\beta_{NT} / \\beta_{FA})`.

        ``clutter_rate`` is the expected number of false alarms per scan (a finite number > 0;
        the ratio of the densities is that of the rates, the scan's volume cancelling).
        """
        return float(np.log1p(self.birth_rate / check_positive(clutter_rate, "clutter_rate")))

    def births(self, filter, Z, t, scan, *, terms, first_id, ln_ratio):
        """New-track nodes for every measurement row of ``Z`` (back-projection, batched).

        Their states are the ``filter``'s (:meth:`TwoModeFilter.births
        <topotrack.tracking.filter.TwoModeFilter.births>`). Track ids are ``first_id,
        first_id + 1, ...`` by row; each score term adds its birth contribution
        (:meth:`~topotrack.tracking.scoring.ScoreTerm.birth`).
        """
        if not len(Z):
            return []
        block = NodeBlock(*filter.births(Z, t, self.initial_speed_sigma))
        out = []
        for j in range(len(Z)):
            node = TrackNode(first_id + j, t, score=ln_ratio, birth_score=ln_ratio,
                             max_score=ln_ratio, measurement=j, term_states=(),
                             confirmed=False, seen_time=t, block=block, row=j)
            if terms:
                delta, states = ln_ratio, []
                for term in terms:
                    d, s_ = term.birth(scan=scan, index=j, node=node)
                    delta += d
                    states.append(s_)
                node.score = node.birth_score = node.max_score = delta
                node.term_states = tuple(states)
            out.append(node)
        return out

    # ----------------------------------------------------------- ratio test
    def successors(self, children, deltas, states, t):
        """The new nodes of ``children`` (:class:`~topotrack.tracking.expansion.Child`) at ``t``.

        Each node's score is its parent's plus ``deltas``, its term states ``states``; a
        tentative track whose gain since birth reaches ``confirm_threshold`` is confirmed.
        The node remembers its last detection (time and moving-mode speed). The children's
        nodes are completed in place (they are new: no hypothesis holds them yet).
        """
        out = []
        for kid, delta, st in zip(children, deltas, states, strict=True):
            node = kid.node
            nd = node.parent
            score = nd.score + delta
            node.score, node.max_score, node.term_states = score, max(nd.max_score, score), st
            node.confirmed = nd.confirmed or score - nd.birth_score >= self.confirm_threshold
            if kid.row >= 0:  # the speed if it moves
                modes = node.block.modes
                v = node.mean if modes is None else modes.moving_mean[node.row]
                node.seen_time, node.seen_speed = t, float(np.hypot(v[2], v[3]))
            out.append(node)
        return out

    def alive(self, node):
        """Whether ``node``'s track survives the ratio test (tentative) or the drop (confirmed)."""
        if node.confirmed:
            return node.score >= node.max_score - self.deletion_drop
        return node.score - node.birth_score >= self.delete_threshold

    # ------------------------------------------------------ pruning, merging
    def equivalent(self, a, b, terms=()):
        """Whether two track tuples (same ids, same order) predict the same future."""
        for na, nb in zip(a, b, strict=True):
            if na is nb:
                continue
            if self.merge_threshold == 0:
                return False
            d = nb.info.R @ (na.mean - nb.mean)
            if float(d @ d) > self.merge_threshold or abs(na.p_stop - nb.p_stop) > 1e-9:
                return False
            for term, sa, sb in zip(terms, na.term_states, nb.term_states, strict=True):
                if not term.same_state(sa, sb):
                    return False
        return True

    def select(self, children, *, next_hid, terms=()):
        """The kept, normalized hypotheses of a scan's ranked ``children``.

        ``children`` are :class:`~topotrack.tracking.association.ChildHypothesis` es, best
        first (their ``tracks()`` builds a child's nodes, called only for those that make
        the cut). New hypothesis ids start at ``next_hid``. Returns ``(hypotheses, next_hid)``,
        best first.
        """
        n_scan = int(self.n_scan or 1)
        if self.n_scan is not None:
            # N-scan pruning: decisions older than n_scan scans follow the best child
            best = (children[0].parent.hid,) + children[0].parent.ancestors
            if len(best) >= n_scan:
                children = [c for c in children
                            if ((c.parent.hid,) + c.parent.ancestors)[n_scan - 1]
                            == best[n_scan - 1]]
        alive = {}
        kept, index = [], {}
        exact = self.merge_threshold == 0  # twins are children of the very same nodes
        for child in children:
            if len(kept) >= self.max_hypotheses:
                break  # children below the cut are dropped (duplicates of kept ones too)
            lw, parent = child.log_weight, child.parent
            living = []
            for nd in child.tracks():
                ok = alive.get(id(nd))
                if ok is None:
                    ok = alive[id(nd)] = self.alive(nd)
                if ok:
                    living.append(nd)
            tracks = tuple(sorted(living, key=_TRACK_ID))
            if exact:
                key = tuple(map(id, tracks))
                twin = index.get(key)
            else:
                key = tuple((nd.track_id, nd.confirmed) for nd in tracks)
                twin = next((i for i in index.get(key, ())
                             if self.equivalent(kept[i].tracks, tracks, terms)), None)
            if twin is not None:
                h = kept[twin]
                kept[twin] = Hypothesis(h.tracks, float(np.logaddexp(h.log_weight, lw)), h.hid,
                                        h.ancestors)
                continue
            if exact:
                index[key] = len(kept)
            else:
                index.setdefault(key, []).append(len(kept))
            anc = ((parent.hid,) + parent.ancestors)[:n_scan]
            kept.append(Hypothesis(tracks, lw, next_hid, anc))
            next_hid += 1
        kept.sort(key=lambda h: -h.log_weight)  # merging duplicates can reorder
        lw = np.array([h.log_weight for h in kept])
        top = lw.max()
        total = top + np.log(np.sum(np.exp(lw - top)))  # logsumexp; scipy's costs 5 % of a scan
        return [Hypothesis(h.tracks, float(h.log_weight - total), h.hid, h.ancestors)
                for h in kept], next_hid
