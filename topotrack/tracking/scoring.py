r"""Score terms: the parts of a track's log-likelihood ratio beyond kinematics.

A track's score is a sum of terms (paper, "The Improved Tracker": "changes in
the LLR score for a track due to the current kinematic, type, and behavior
data, respectively, are summed"). The kinematic term lives in the tracker
core (it also moves the state); every other term is a :class:`ScoreTerm`
passed to the tracker, each with its own per-track state, copied (shared,
immutable) when a track branches. A term sees the new track node, whose
``history`` gives the track's own recent (time, state estimate) pairs, so a
term may run at its own rate (:class:`MultiRateTerm`).
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import ParameterError, check_array, check_positive

__all__ = ["MultiRateTerm", "ScoreTerm", "TypeTerm", "check_terms", "score_children"]


def _same(a, b):
    if a is b:
        return True
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    try:
        x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    except (TypeError, ValueError):
        return False
    return x.shape == y.shape and bool(np.allclose(x, y, rtol=0.0, atol=1e-9))


class ScoreTerm:
    """Interface of a score term; the default contributes nothing.

    Each method returns ``(llr, state)``: the LLR increment (natural log) and
    the term's new per-track state. ``scan`` is the current
    :class:`~topotrack.tracking.measurements.Scan`, ``index`` the measurement
    row, ``node`` the new track node (kinematics already updated; its
    ``parent`` chain is the track's past).

    A state is shared by every hypothesis that holds the track, so a term must
    never modify a state in place: it returns a new object (as
    :class:`TypeTerm` returns a new posterior array).
    """

    def birth(self, *, scan, index, node):
        """Contribution of a new track started by measurement ``index``."""
        return 0.0, None

    def same_state(self, a, b):
        """Whether two per-track states are interchangeable (for merging hypotheses).

        Default: the same object, or equal numbers / arrays, recursively through
        tuples and lists, to ``1e-9``.
        """
        return _same(a, b)

    def update(self, state, *, scan, index, node):
        """Contribution of the track taking measurement ``index`` (relative to a false alarm)."""
        return 0.0, state

    def miss(self, state, *, scan, node):
        """Contribution of a missed detection."""
        return 0.0, state

    def score_children(self, calls, *, scan):
        """``[(llr, state), ...]`` for all of a scan's new track nodes at once.

        ``calls`` lists ``(state, index, node)``, ``index`` the measurement row
        or -1 for a miss. The tracker calls this once per scan; the default
        calls :meth:`update` or :meth:`miss` for each. A term whose work
        batches (one model evaluation for many windows) overrides it, and must
        return what those methods would.
        """
        return [
            self.miss(state, scan=scan, node=node) if index < 0
            else self.update(state, scan=scan, index=index, node=node)
            for state, index, node in calls
        ]


def check_terms(terms):
    """``terms`` as a tuple of :class:`ScoreTerm` s (anything else is refused by name)."""
    if isinstance(terms, (str, bytes)) or not hasattr(terms, "__iter__"):
        raise ParameterError(f"terms must be a sequence of ScoreTerm, got "
                             f"{type(terms).__name__} {terms!r:.60}")  # fmt: skip
    terms = tuple(terms)
    for i, term in enumerate(terms):
        if not isinstance(term, ScoreTerm):
            raise ParameterError(f"terms must be a sequence of ScoreTerm (a subclass of "
                                 f"topotrack.tracking.ScoreTerm), got {type(term).__name__} "
                                 f"{term!r:.60} at index {i}")  # fmt: skip
    return terms


def score_children(terms, children, *, scan):
    """Each child's score change from the kinematics and every term, and its term states.

    ``children`` are :class:`~topotrack.tracking.expansion.Child` ren of one scan. Each
    term scores all of them in one call (:meth:`ScoreTerm.score_children`, which sees each
    new node: its kinematics and history, its parent's score and status); the changes are
    summed in the terms' order after the kinematic one. Returns ``(deltas, states)``: per
    child, the total change (float) and the tuple of its term states (the parent's without
    terms).
    """
    deltas = [kid.delta for kid in children]
    states = [kid.node.parent.term_states for kid in children]
    if terms:
        per_term = [
            term.score_children(
                [(kid.node.parent.term_states[i], kid.row, kid.node) for kid in children],
                scan=scan,
            )
            for i, term in enumerate(terms)
        ]
        states = []
        for c, scored in enumerate(zip(*per_term, strict=True)):
            for d, _ in scored:  # in the terms' order, as the score adds them
                deltas[c] += d
            states.append(tuple(st for _, st in scored))
    return deltas, states


class TypeTerm(ScoreTerm):
    r"""Target-type feature term (paper, eq. joint).

    With :math:`N_T` types, a confusion matrix
    :math:`C_{if} = p(f \mid T_i)` (``confusion``) for the feature :math:`f` of
    a measurement (``scan.features[index]``), the false-target feature law
    :math:`p(f \mid FT)` (``false_target``) and the track's type posterior
    :math:`\pi_i = p(T_i \mid Z^{k-1}_{fs})` (the term state), an update adds

    .. math::

        \ln \sum_{i=1}^{N_T} C_{if}\, \pi_i - \ln p(f \mid FT),
        \qquad \pi_i \leftarrow \frac{C_{if} \pi_i}{\sum_l C_{lf} \pi_l},

    the likelihood of a detected target relative to a false target, and the
    recursive type posterior. A new track starts from ``prior``; a miss adds
    nothing and keeps :math:`\pi`.

    Parameters
    ----------
    confusion : (n_types, n_features) array
        Rows are probability vectors.
    prior : (n_types,) array, optional
        Default uniform.
    false_target : (n_features,) array, optional
        Default uniform.

    Examples
    --------
    >>> term = TypeTerm(confusion=[[0.9, 0.1], [0.2, 0.8]])
    >>> from types import SimpleNamespace
    >>> scan = SimpleNamespace(features=np.array([0]))
    >>> llr, post = term.birth(scan=scan, index=0, node=None)
    >>> round(llr, 4), np.round(post, 4)
    (0.0953, array([0.8182, 0.1818]))
    """

    def __init__(self, *, confusion, prior=None, false_target=None):
        C = check_array(confusion, "confusion")
        if C.ndim != 2 or C.size == 0 or np.any(C < 0) or not np.allclose(C.sum(axis=1), 1.0):
            raise ParameterError(f"confusion must be a 2-D array of probability rows, got {C!r}")
        self.confusion = C
        nt, nf = C.shape
        self.prior = self._probs("prior", prior, nt)
        self.false_target = self._probs("false_target", false_target, nf)

    @staticmethod
    def _probs(name, p, n):
        if p is None:
            return np.full(n, 1.0 / n)
        p = check_array(p, name)
        if p.shape != (n,) or np.any(p <= 0) or not np.isclose(p.sum(), 1.0):
            raise ParameterError(f"{name} must be {n} positive probabilities summing to 1, "
                                 f"got {p!r}")
        return p

    def _feature(self, scan, index):
        if scan.features is None:
            raise ValueError("scan.features must be given when a TypeTerm is used, got None")
        f = int(scan.features[index])
        if not 0 <= f < self.confusion.shape[1]:
            raise ValueError(
                f"scan.features must be in [0, {self.confusion.shape[1]}), got {f!r}"
            )
        return f

    def _step(self, post, scan, index):
        f = self._feature(scan, index)
        joint = self.confusion[:, f] * post
        total = joint.sum()
        return float(np.log(total) - np.log(self.false_target[f])), joint / total

    def birth(self, *, scan, index, node):
        return self._step(self.prior, scan, index)

    def update(self, state, *, scan, index, node):
        return self._step(state, scan, index)


class MultiRateTerm(ScoreTerm):
    """A term that reads the track's recent state estimates every ``update_interval`` seconds.

    Subclasses implement :meth:`evaluate`. The per-track state is
    ``(last_time, inner)``: at birth ``last_time`` is the birth time and
    ``inner`` is :meth:`initial_state`; whenever at least ``update_interval``
    seconds have passed, :meth:`evaluate` gets the track's (time, state) history
    over the last ``window`` seconds and returns ``(llr, inner)``.

    Parameters
    ----------
    update_interval : float
    window : float
    """

    def __init__(self, *, update_interval, window):
        self.update_interval = check_positive(update_interval, "update_interval")
        self.window = check_positive(window, "window")

    def initial_state(self):
        """The ``inner`` state of a new track."""
        return None

    def evaluate(self, inner, times, states):
        """Return ``(llr, inner)`` from ``times`` (w,) and ``states`` (w, 4)."""
        raise NotImplementedError

    def _maybe(self, state, node):
        last, inner = state
        if node.time - last < self.update_interval - 1e-9:
            return 0.0, state
        times, states = node.history(self.window)
        llr, inner = self.evaluate(inner, times, states)
        return float(llr), (node.time, inner)

    def birth(self, *, scan, index, node):
        return 0.0, (node.time, self.initial_state())

    def update(self, state, *, scan, index, node):
        return self._maybe(state, node)

    def miss(self, state, *, scan, node):
        return self._maybe(state, node)
