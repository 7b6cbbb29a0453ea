r"""The oracle behavior term: the behavior tracker with each track's true label after green.

A ceiling for the behavior tracker, not a tracker: it reads the scans' true measurement
origins, which no real tracker has. What limits the behavior term (issue 27) is how well it
learns each car's behavior before green, from the track's own windows; the windows after
green then decide between the pairings of tracks and cars. :class:`OracleBehaviorTerm` is the
:class:`~topotrack.tracking.BehaviorTerm` with that learning replaced by the truth:

* before ``t_switch`` (the trials pass the time the light turns green) it is the behavior term
  exactly: the same windows, the same log-likelihood ratios, the same posteriors, so the
  oracle tracker's hypotheses equal the behavior tracker's up to green (tested);
* from ``t_switch`` on, a track that took vehicle detections before it is given the true
  class of its vehicle as its posterior, with certainty :data:`ORACLE_CERTAINTY`: the vehicle
  that made most of the last ``n_last`` (5) vehicle detections the track took before
  ``t_switch`` (the tie, the latest of them), and its class from ``behavior``. The windows
  after green are scored with the shipped model as usual against that posterior, so a
  hypothesis's behavior score is, up to :math:`10^{-9}`, the "labels known" evidence of
  :func:`~topotrack.experiments.behavior_training.pair_evidence`. A track without vehicle
  detections before ``t_switch`` (born after green, or on clutter only) keeps the learned
  posterior.

The label is a function of the track's history before ``t_switch`` alone, so it is the same
for every hypothesis that holds that history, and is set again at every update (a certain
posterior stays certain under Bayes' rule): no state beyond the behavior term's.

Tracker name ``"oracle"`` (and ``"oracle-w20"``, ``"oracle-summary"``, ... as for
``"behavior"``; :func:`~topotrack.experiments.scenario.parse_tracker`).
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_integer,
    check_node,
    check_real,
)
from topotrack.tracking import BehaviorTerm

__all__ = ["ORACLE_CERTAINTY", "OracleBehaviorTerm"]

ORACLE_CERTAINTY = 1.0 - 1e-9
"""The probability the oracle term gives a track's true class (1 would take the log of 0)."""


class OracleBehaviorTerm(BehaviorTerm):
    """:class:`~topotrack.tracking.BehaviorTerm` that knows each track's true label from
    ``t_switch`` on (see the module).

    Parameters
    ----------
    scans : sequence of Scan
        The run's scans, with their ``origins`` (the truth the term reads).
    behavior : (n_vehicles,) int array
        Each vehicle's class, 0 normal, 1 speeder
        (:attr:`~topotrack.simulation.IntersectionTrial.behavior`).
    t_switch : float
        Seconds (the scans' clock): the labels are known from then on (the trials: green).
    n_last : int, default=5
        A track's vehicle is the one of most of its last ``n_last`` vehicle detections before
        ``t_switch`` (as :func:`~topotrack.tracking.metrics.history_verdict` reads tracks).
    **term
        :class:`~topotrack.tracking.BehaviorTerm`'s keywords (``model``, ``update_interval``,
        ``filter_motion``, ...).
    """

    def __init__(self, *, scans, behavior, t_switch, n_last=5, **term):
        super().__init__(**term)
        if isinstance(scans, (str, bytes)) or not hasattr(scans, "__iter__"):
            raise ParameterError(f"scans must be a sequence of Scan (with origins), got "
                                 f"{type(scans).__name__}")  # fmt: skip
        scans = list(scans)
        if not scans or not all(hasattr(s, "time") and hasattr(s, "origins") for s in scans):
            raise ParameterError("scans must be a non-empty sequence of Scan (each with time "
                                 "and origins, from simulate_trial)")  # fmt: skip
        behavior = check_array(behavior, "behavior", ndim=1, min_size=1)
        if not np.all((behavior == 0) | (behavior == 1)):
            raise ParameterError(f"behavior must hold each vehicle's class, 0 (normal) or 1 "
                                 f"(speeder), got {behavior.tolist()!r}")  # fmt: skip
        self.behavior = behavior.astype(int)
        self.t_switch = check_real(t_switch, "t_switch")
        self.n_last = check_integer(n_last, "n_last", minimum=1)
        self._origins = {float(s.time): np.asarray(s.origins).tolist() for s in scans}
        eps = 1.0 - ORACLE_CERTAINTY
        self._known = [np.array([1.0 - eps, eps]), np.array([eps, 1.0 - eps])]
        self._memo = {}  # id(node) -> (node, last n_last vehicle origins up to it)

    def __repr__(self):
        return "Oracle" + super().__repr__() + f" known from t = {self.t_switch:g} s"

    def _recent(self, node):
        """The last ``n_last`` vehicle origins of the detections of ``node``'s chain."""
        chain = []
        while node is not None and id(node) not in self._memo:
            chain.append(node)
            node = node.parent
        recent = () if node is None else self._memo[id(node)][1]
        for nd in reversed(chain):
            if nd.measurement >= 0:
                origins = self._origins.get(float(nd.time))
                if origins is None:
                    raise ValueError(f"a track holds a node at t = {nd.time!r} s, which is no "
                                     "scan's time of the oracle's scans")
                v = origins[nd.measurement]
                if 0 <= v < self.behavior.size:
                    recent = (recent + (v,))[-self.n_last:]
            self._memo[id(nd)] = (nd, recent)  # the node kept: its id is never reused
        return recent

    def label(self, node):
        """The true class (0, 1) of the vehicle ``node``'s track held before ``t_switch``,
        or None if it took no vehicle detection then."""
        return self._label(check_node(node))

    def _label(self, node):
        while node is not None and node.time >= self.t_switch - 1e-9:
            node = node.parent
        recent = self._recent(node) if node is not None else ()
        if not recent:
            return None
        counts = {v: recent.count(v) for v in recent}
        best = max(counts.values())
        vehicle = next(v for v in reversed(recent) if counts[v] == best)
        return int(self.behavior[vehicle])

    def _with_truth(self, state, node):
        if node.time < self.t_switch - 1e-9:
            return state
        b = self._label(node)
        return state if b is None else state._replace(posterior=self._known[b])

    def score_children(self, calls, *, scan):
        """As :meth:`BehaviorTerm.score_children`, each track's posterior the truth after green."""
        calls = [(self._with_truth(state, node), index, node) for state, index, node in calls]
        return super().score_children(calls, scan=scan)
