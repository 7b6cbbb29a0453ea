r"""One scan's kinematics for every distinct track node: its miss child and its update children.

Every track node alive in some hypothesis is predicted to the scan once, however many
hypotheses hold it; each gated (node, measurement) pair is updated once. The filter
(:class:`~topotrack.tracking.filter.TwoModeFilter`, or anything with its four methods) does
all of it as stacked arrays; this module turns the nodes into the filter's
:class:`~topotrack.tracking.filter.TrackStates` and its estimates back into one
:class:`Child` per (node, decision). The kinematic score change of a child is the
log-likelihood ratio of its data against a false alarm:

.. math::

    \Delta L = \begin{cases}
      \ln \sum_{\text{mode}} w\, P_D\, \mathcal N(\nu; 0, S) - \ln \beta_{FA}
        & \text{the track takes the measurement} \\
      \ln \sum_{\text{mode}} w\,(1 - P_D) & \text{missed detection,}
    \end{cases}

:math:`\beta_{FA}` the false-alarm density (``ln_fa`` its logarithm).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .filter import TrackStates
from .hypotheses import TrackNode
from .srif import InformationState, stacked_covariances
from .stopped import ModeStates

__all__ = ["Child", "expand"]


class Child(NamedTuple):
    """What one scan did to one parent node, before the score terms and the track's status.

    Attributes
    ----------
    parent : TrackNode
    info : InformationState
        The child's posterior (its mean, and for a miss its covariance, already known).
    mean : (4,) array
    row : int
        The measurement taken, -1 for a miss.
    p_stop : float
        :math:`P(\\text{stopped})` after the scan (0 without a stopped mode).
    delta : float
        The kinematic score change (the module).
    modes : ModeStates or None
        The child's mode-conditioned posteriors (with a stopped mode).
    """

    parent: TrackNode
    info: InformationState
    mean: np.ndarray
    row: int
    p_stop: float
    delta: float
    modes: ModeStates | None = None


def track_states(nodes, filter):
    """The :class:`~topotrack.tracking.filter.TrackStates` of ``nodes`` (what ``filter`` needs).

    The moments and mode states are stacked only when the filter has a stopped mode; a node
    without mode states (a new track) starts both modes from its one posterior.
    """
    infos = [nd.info for nd in nodes]
    confirmed = np.array([nd.confirmed for nd in nodes])
    R, z = np.stack([i.R for i in infos]), np.stack([i.z for i in infos])
    if filter.stopped_mode is None:
        return TrackStates(R=R, z=z, confirmed=confirmed)
    means, covs = np.stack([nd.mean for nd in nodes]), stacked_covariances(infos)
    modes = ModeStates(*(np.stack([merged if nd.modes is None else nd.modes[i]
                                   for nd, merged in zip(nodes, both, strict=True)])
                         for i, both in enumerate((means, covs, means, covs))))
    return TrackStates(R=R, z=z, confirmed=confirmed, mean=means, cov=covs,
                       p_stop=np.array([nd.p_stop for nd in nodes]),
                       seen_speed=np.array([nd.seen_speed for nd in nodes]), modes=modes)


def expand(nodes, Z, t, *, filter, gate_threshold, ln_fa):
    """Every child of ``nodes`` at a scan ``Z`` (m, d) at time ``t``: misses, then updates.

    Parameters
    ----------
    nodes : sequence of TrackNode
        The distinct live nodes (each once).
    Z : (m, d) array
        The scan's measurements.
    t : float
        The scan's time, seconds.
    filter : TwoModeFilter
        ``predict``, ``gate``, ``update``, ``miss`` over stacked tracks.
    gate_threshold : float
        The gate on :math:`\\nu^T S^{-1} \\nu`.
    ln_fa : float
        :math:`\\ln \\beta_{FA}`.

    Returns
    -------
    list of Child
        One miss child per node, in the order of ``nodes``, then one update child per gated
        (node, row) pair, by node and row.
    """
    if not nodes:
        return []
    states = track_states(nodes, filter)
    dt = np.array([t - nd.time for nd in nodes])
    since = np.array([t - nd.seen_time for nd in nodes]) if filter.stopped_mode else None
    pred = filter.predict(states, dt, since_seen=since)
    pairs = (np.argwhere(filter.gate(pred, Z, t, gate_threshold)) if len(Z)
             else np.empty((0, 2), int))
    miss = filter.miss(pred)
    p_miss, ln_miss = miss.p_stop.tolist(), miss.log_likelihood.tolist()
    kids = [Child(nd, InformationState.with_moments(miss.R[a], miss.z[a], miss.mean[a],
                                                    miss.cov[a]),
                  miss.mean[a], -1, p_miss[a], ln_miss[a],
                  None if miss.modes is None else miss.modes.take(a))
            for a, nd in enumerate(nodes)]  # fmt: skip
    if len(pairs):
        upd = filter.update(pred, pairs[:, 0], Z[pairs[:, 1]], t)
        gain, p_upd = (upd.log_likelihood - ln_fa).tolist(), upd.p_stop.tolist()
        kids += [Child(nodes[a], InformationState.with_moments(upd.R[q], upd.z[q], upd.mean[q]),
                       upd.mean[q], jj, p_upd[q], gain[q],
                       None if upd.modes is None else upd.modes.take(q))
                 for q, (a, jj) in enumerate(pairs.tolist())]  # fmt: skip
    return kids
