r"""Association: each parent hypothesis's best children, by clusters and k-best assignment.

Per parent, its tracks and the measurements they gate form independent clusters
(union-find). Each cluster's :math:`m \times (n + m)` cost matrix (rows measurements;
columns the :math:`n` tracks, cost :math:`-(\Delta L_{update} - \Delta L_{miss})` inside the
gate, then one new-track column per measurement, cost :math:`-\Delta L_{new}`; an unused
track column is a miss) gives its k best assignments by Murty's algorithm
(:func:`~topotrack.tracking.murty.k_best_assignments`; a cluster of one track and one
measurement, the commonest, needs no solver). The clusters' lists are combined into the
parent's k best children, whose log-weight is the parent's plus the sum of the chosen
children's score changes (Reid's recursion, paper eq. reid; Bar-Shalom, Willett and Tian
2011). A measurement no track of a parent gates starts a track in every child.

The same cluster (the same track nodes and rows) recurs in many parents; its options are
computed once per scan.
"""

from __future__ import annotations

import itertools
import math
from typing import NamedTuple

import numpy as np

from topotrack._validation import check_integer

from .hypotheses import Hypothesis
from .murty import ENUMERATE_LIMIT, k_best_assignments

__all__ = ["Association", "ChildHypothesis", "Expanded"]


class Expanded(NamedTuple):
    """One parent node's children at a scan: its miss child and its update children by row."""

    miss: object
    updates: dict


class ChildHypothesis(NamedTuple):
    """A child of a parent hypothesis before it is built: its log-weight and its decisions.

    Attributes
    ----------
    log_weight : float
        The parent's normalized log-weight plus the child's score change.
    parent : Hypothesis
    fixed : dict
        ``{id(parent node) or ("b", row): child node}`` of the clusters with one option and
        of the lone measurements (which start tracks).
    choices : tuple or None
        The chosen option (such a dict) of each cluster with several options, as a chain
        ``(earlier choices, dict)`` (None: none), so that combining clusters costs O(1).
    """

    log_weight: float
    parent: Hypothesis
    fixed: dict
    choices: tuple

    def tracks(self):
        """The child's track nodes: the parent's tracks' successors in order, then new tracks."""
        full = dict(self.fixed)
        chain = self.choices
        while chain is not None:
            chain, choice = chain
            full.update(choice)
        nodes = [full[id(nd)] for nd in self.parent.tracks]
        new = sorted((key[1], v) for key, v in full.items() if isinstance(key, tuple))
        return nodes + [v for _, v in new]


class Association:
    """Clusters and k-best assignment (see the module).

    Parameters
    ----------
    k_best : int, optional
        Children per parent; default the tracker's ``max_hypotheses``.
    """

    def __init__(self, *, k_best=None):
        self.k_best = None if k_best is None else check_integer(k_best, "k_best", minimum=1)

    def __repr__(self):
        return f"Association(k_best={self.k_best})"

    def children(self, hypotheses, expanded, births, *, k):
        """Every parent's k best children, ranked best first (a stable sort).

        Parameters
        ----------
        hypotheses : sequence of Hypothesis
            The parents, normalized.
        expanded : dict
            ``{id(node): Expanded}`` for every node of every parent.
        births : list of TrackNode
            The new track of each measurement row.
        k : int
            Children per parent (``k_best`` if set, else the tracker's budget).

        Returns
        -------
        list of ChildHypothesis
        """
        k = int(self.k_best or k)
        m = len(births)
        gated = sorted({j for exp in expanded.values() for j in exp.updates})
        gated_set = set(gated)
        lone = {("b", j): births[j] for j in range(m) if j not in gated_set}
        lone_rows = (gated, sum(b.score for b in lone.values()), lone)
        cache = {}
        out = []
        for hyp in hypotheses:
            for score, fixed, choice in self._parent(hyp, expanded, lone_rows, k, births, cache):
                out.append(ChildHypothesis(hyp.log_weight + score, hyp, fixed, choice))
        out.sort(key=lambda c: -c.log_weight)
        return out

    def _parent(self, hyp, expanded, rows, k, births, cache):
        """The k best ``(score change, fixed, choices)`` children of one parent, by cluster.

        Clusters in the order of their first member (tracks in order, then the rows that no
        track of this parent gates); a track that gates nothing is a cluster of its own with
        one option (the miss), so only the gating tracks are joined (union-find).
        """
        tracks = hyp.tracks
        gated, lone_score, lone = rows  # rows some track gates; the rest start tracks anyway
        root = {}  # gating track index -> its parent in the union-find
        owner = {}  # row -> a gating track that gates it

        def find(a):
            while root[a] != a:
                root[a] = root[root[a]]
                a = root[a]
            return a

        for i, node in enumerate(tracks):
            updates = expanded[id(node)].updates
            if not updates:
                continue
            root[i] = i
            for j in updates:
                o = owner.get(j)
                if o is None:
                    owner[j] = i
                else:
                    ra, rb = find(i), find(o)
                    if ra != rb:
                        root[max(ra, rb)] = min(ra, rb)
        members = {}
        for i in root:
            members.setdefault(find(i), ([], []))[0].append(i)
        for j in gated:
            o = owner.get(j)
            if o is not None:
                members[find(o)][1].append(j)

        # clusters with a single option are fixed; the others' option lists are
        # combined into the k best joint options
        fixed, fixed_score = dict(lone), lone_score
        several = []  # the option lists of the clusters with several options, in order
        for i, node in enumerate(tracks):
            if i not in root:  # gates nothing: it misses
                miss = expanded[id(node)].miss
                fixed_score += miss.score - node.score
                fixed[id(node)] = miss
                continue
            if find(i) != i:
                continue  # not the first track of its cluster
            tr, ms = members[i]
            key = (tuple(id(tracks[c]) for c in tr), tuple(ms))
            if key not in cache:  # the same cluster recurs in other parents
                cache[key] = _cluster_options(tracks, tr, ms, expanded, k, births)
            opts = cache[key]
            if len(opts) == 1:
                fixed_score += opts[0][0]
                fixed.update(opts[0][1])
                continue
            several.append(opts)
        options = _k_best_joint(several, k)
        for j in gated:  # rows gated by other parents' tracks only: new tracks here
            if j not in owner:
                fixed_score += births[j].score
                fixed[("b", j)] = births[j]
        return [(fixed_score + score, fixed, choice) for score, choice in options]


def _k_best_joint(several, k):
    """The ``k`` best joint options ``(score, chain)`` of independent clusters' option lists.

    Each list is sorted best first. The clusters are merged in order, each merge keeping the
    ``k`` best partial sums (exact for a sum over independent clusters). A cluster whose
    second option loses more against its first than the ``k``-th smallest such loss of all
    the clusters cannot deviate from its first option in the ``k`` best joint options (each
    deviation only adds loss), so it is merged with its first option alone: the same
    options, in the same order and summed in the same order, at a cost that grows with
    ``k`` instead of with the number of clusters (a tracker of 64 cars has 64 of them).
    """
    options = [(0.0, None)]  # (score, a chain of {id(track) or ('b', j): node}, one a cluster)
    if not several:
        return options
    losses = sorted(opts[0][0] - opts[1][0] for opts in several)
    bound = losses[min(k, len(losses)) - 1]
    bound += 1e-9 * (1.0 + abs(bound))  # rounding of the sums: err on the side of merging
    for opts in several:
        if opts[0][0] - opts[1][0] > bound:
            s2, c2 = opts[0]
            options = [(s1 + s2, (c1, c2)) for s1, c1 in options]
            continue
        merged = [(s1 + s2, (c1, c2)) for s1, c1 in options for s2, c2 in opts]
        merged.sort(key=lambda o: -o[0])
        options = merged[:k]
    return options


def _cluster_options(tracks, tr, ms, expanded, k, births):
    """The k best options ``(score, {key: node})`` of one cluster (tracks ``tr``, rows ``ms``)."""
    if not tr:  # a lone measurement: it starts a track
        return [(births[ms[0]].score, {("b", ms[0]): births[ms[0]]})]
    miss = {id(tracks[i]): expanded[id(tracks[i])].miss for i in tr}
    base = sum(expanded[id(tracks[i])].miss.score - tracks[i].score for i in tr)
    if not ms:
        return [(base, dict(miss))]
    nt, nm = len(tr), len(ms)
    if nt == 1 and nm == 1:  # the commonest cluster: take the measurement or miss it
        nd, j = tracks[tr[0]], ms[0]
        upd, b = expanded[id(nd)].updates[j], births[j]
        take = (base + (upd.score - miss[id(nd)].score), {id(nd): upd})
        start = (base + b.score, {**miss, ("b", j): b})
        return ([take, start] if take[0] >= start[0] else [start, take])[:k]
    # each row's feasible columns and costs: the tracks that gate it, then its own new track
    feasible = []
    for a, j in enumerate(ms):
        row = []
        for c, i in enumerate(tr):
            upd = expanded[id(tracks[i])].updates.get(j)
            if upd is not None:
                row.append((c, -(upd.score - miss[id(tracks[i])].score)))
        row.append((nt + a, -births[j].score))
        feasible.append(row)
    if math.prod(len(row) for row in feasible) <= ENUMERATE_LIMIT:
        # as k_best_assignments enumerates small problems (the same costs, ties, order)
        found = []
        for combo in itertools.product(*feasible):
            cols = tuple(c for c, _ in combo)
            if len(set(cols)) == len(cols):
                found.append((sum(v for _, v in combo), cols))
        found.sort()
        best = [(float(c), cols) for c, cols in found[:k]]
    else:
        C = np.full((nm, nt + nm), np.inf)
        for a, row in enumerate(feasible):
            for c, v in row:
                C[a, c] = v
        best = k_best_assignments(C, k)
    opts = []
    for cost, cols in best:
        choice = dict(miss)
        for a, col in enumerate(cols):
            j = ms[a]
            if col < nt:
                nd = tracks[tr[col]]
                choice[id(nd)] = expanded[id(nd)].updates[j]
            else:
                choice[("b", j)] = births[j]
        opts.append((base - cost, choice))
    return opts
