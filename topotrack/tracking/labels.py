"""Output labels: track ids that stay put when the best hypothesis changes.

Tracks in the hypothesis tree keep the id they were born with, and two hypotheses may hold
different trees for the same vehicle (one born on its first detection, one on a later one);
so when the best hypothesis changes, its track ids may jump. The output
(:attr:`TrackReport.track_id <topotrack.tracking.hypotheses.TrackReport>`) is carried over
instead: each track of the new best hypothesis takes the id of the previous scan's output
track with which it shares the most of their last ``memory`` detections (scan times and
measurement rows; a car waiting at a light may go undetected for many seconds), matched one
to one for the largest total (Hungarian); a track that shares none gets a new id.
:attr:`TrackReport.node_id <topotrack.tracking.hypotheses.TrackReport>` keeps the tree's id.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.optimize import linear_sum_assignment

from topotrack._validation import check_integer

__all__ = ["LabelState", "OutputLabels"]


class LabelState(NamedTuple):
    """What the labeller remembers between scans.

    Attributes
    ----------
    shown : tuple of (int, TrackNode)
        The last scan's output: each output id and its track node.
    next_id : int
        The next new output id.
    memo : dict or None
        ``{id(node): (node, its last detections)}`` of the nodes seen so far (each node's
        are its parent's and its own), so a scan costs O(tracks), not a walk through each
        track's history.
    """

    shown: tuple = ()
    next_id: int = 0
    memo: dict | None = None


class OutputLabels:
    """Stable output ids by shared detection history (see the module).

    Parameters
    ----------
    memory : int, default=20
        How many of each track's last detections are compared.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> a = NS(time=1.0, measurement=0, parent=NS(time=0.0, measurement=2, parent=None))
    >>> b = NS(time=1.0, measurement=1, parent=a.parent)  # another tree, same past detection
    >>> labels = OutputLabels()
    >>> ids, state = labels.assign([a], LabelState())
    >>> ids, labels.assign([b], state)[0]
    ([0], [0])
    """

    def __init__(self, *, memory=20):
        self.memory = check_integer(memory, "memory", minimum=1)

    def __repr__(self):
        return f"OutputLabels(memory={self.memory})"

    def detections(self, node, memo=None):
        """``{(time, row)}`` of the last ``memory`` detections of ``node``'s track.

        With ``memo`` (a dict), each node's are kept and built from its parent's.
        """
        if memo is None:
            out = set()
            while node is not None and len(out) < self.memory:
                if node.measurement >= 0:
                    out.add((node.time, node.measurement))
                node = node.parent
            return out
        chain = []
        while node is not None and id(node) not in memo:
            chain.append(node)
            node = node.parent
        last = () if node is None else memo[id(node)][1]
        for nd in reversed(chain):
            if nd.measurement >= 0:
                last = (last + ((nd.time, nd.measurement),))[-self.memory:]
            memo[id(nd)] = (nd, last)
        return set(last)

    def assign(self, best, state):
        """Output ids of the track nodes ``best`` (in order), and the new :class:`LabelState`."""
        ids = [-1] * len(best)
        shown, next_id, memo = state
        memo = {} if memo is None else memo
        if shown and best:
            owner = {}  # a detection -> the old output track that took it
            for c, (_, n) in enumerate(shown):
                for key in self.detections(n, memo):
                    owner[key] = c
            overlap = np.zeros((len(best), len(shown)), dtype=int)
            for r, n in enumerate(best):
                for key in self.detections(n, memo):
                    c = owner.get(key)
                    if c is not None:
                        overlap[r, c] += 1
            rows, cols = linear_sum_assignment(-overlap)
            for r, c in zip(rows.tolist(), cols.tolist(), strict=True):
                if overlap[r, c] > 0:
                    ids[r] = shown[c][0]
        for i in range(len(best)):
            if ids[i] < 0:
                ids[i] = next_id
                next_id += 1
        return ids, LabelState(tuple(zip(ids, best, strict=True)), next_id, memo)
