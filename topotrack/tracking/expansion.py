r"""One scan's kinematics for every distinct track node: its miss child and its update children.

Every track node alive in some hypothesis is predicted to the scan once, however many
hypotheses hold it; each gated (node, measurement) pair is updated once. The filter
(:class:`~topotrack.tracking.filter.TwoModeFilter`, or anything with its ``step``) does all of
it in one pass over stacked arrays (compiled for the shipped measurement, detection and mode
models); this module gathers the nodes' states into the filter's
:class:`~topotrack.tracking.filter.TrackStates`, stores its estimates as the scan's
:class:`~topotrack.tracking.hypotheses.NodeBlock` and makes one :class:`Child` per (node,
decision). The kinematic score change of a child is the log-likelihood ratio of its data
against a false alarm:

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
from .stopped import ModeStates

__all__ = ["Child", "expand", "track_states"]

_MODE_FIELDS = ("moving_mean", "moving_cov", "stopped_mean", "stopped_cov")


class Child(NamedTuple):
    """What one scan did to one parent node, before the score terms and the track's status.

    Attributes
    ----------
    node : TrackNode
        The child's node, its state in the scan's block; its score, status and term states
        are still the parent's (the score terms see it so; track management sets them).
    row : int
        The measurement taken, -1 for a miss.
    delta : float
        The kinematic score change (the module).
    """

    node: TrackNode
    row: int
    delta: float

    @property
    def parent(self):
        return self.node.parent


def _groups(nodes):
    """``[(block, positions, rows)]``: where each node's state is, grouped by block."""
    groups = {}
    for i, nd in enumerate(nodes):
        g = groups.get(id(nd.block))
        if g is None:
            g = groups[id(nd.block)] = (nd.block, [], [])
        g[1].append(i)
        g[2].append(nd.row)
    return list(groups.values())


def _gather(groups, k, field):
    """``field`` of every node's block row, stacked in the nodes' order."""
    if len(groups) == 1 and len(groups[0][1]) == k:
        block, _, rows = groups[0]
        return getattr(block, field)[rows]
    first = getattr(groups[0][0], field)
    out = np.empty((k,) + first.shape[1:])
    for block, at, rows in groups:
        out[at] = getattr(block, field)[rows]
    return out


def track_states(nodes, filter):
    """The :class:`~topotrack.tracking.filter.TrackStates` of ``nodes`` (what ``filter`` needs).

    The moments and mode states are gathered only when the filter has a stopped mode; a node
    without mode states (a new track) starts both modes from its one posterior.
    """
    k = len(nodes)
    groups = _groups(nodes)
    confirmed = np.array([nd.confirmed for nd in nodes])
    R, z = _gather(groups, k, "R"), _gather(groups, k, "z")
    if filter.stopped_mode is None:
        return TrackStates(R=R, z=z, confirmed=confirmed)
    means, covs = _gather(groups, k, "mean"), _gather(groups, k, "cov")
    if all(block.modes is not None for block, _, _ in groups):
        modes = ModeStates(*(_gather([(b.modes, at, rows) for b, at, rows in groups], k, f)
                             for f in _MODE_FIELDS))
    else:
        modes = ModeStates(means.copy(), covs.copy(), means.copy(), covs.copy())
        for block, at, rows in groups:
            if block.modes is not None:
                for mine, theirs in zip(modes, block.modes, strict=True):
                    mine[at] = theirs[rows]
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
        Its ``step`` over stacked tracks.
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
    out = filter.step(states, dt, Z, t, gate_threshold, since_seen=since)
    block = out.block
    k = len(nodes)
    p_stop, ll = out.p_stop.tolist(), out.log_likelihood.tolist()
    kids = [Child(TrackNode.child_of(nd, t, block, a, -1, p_stop[a]), -1, ll[a])
            for a, nd in enumerate(nodes)]
    for q, (a, jj) in enumerate(out.pairs.tolist()):
        kids.append(Child(TrackNode.child_of(nodes[a], t, block, k + q, jj, p_stop[k + q]), jj,
                          ll[k + q] - ln_fa))
    return kids
