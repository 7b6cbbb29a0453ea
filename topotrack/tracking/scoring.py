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

__all__ = ["MultiRateTerm", "ScoreTerm", "TypeTerm", "WeightedTerms", "check_terms",
           "score_children"]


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


class WeightedTerms(ScoreTerm):
    r"""Several score terms as one, their log-likelihood ratios weighted: a tempered product.

    With terms :math:`k = 1, \dots, K` and weights :math:`w_k > 0` (``weights``), every
    call (birth, update, miss) adds

    .. math::

        \Delta L = \sum_{k=1}^{K} w_k\, \Delta L_k,
        \qquad\text{the likelihood ratio } \prod_k \Lambda_k^{w_k},

    each term :math:`k` scoring the track with its own state, exactly as it would alone
    (its posterior follows its own evidence, untempered). The state of a track is the tuple
    of the terms' states, in their order.

    **Why weights.** Terms that read the same data (behavior windows of 5, 10 and 20 s
    over the same track) are correlated experts: summing their LLRs (:math:`w_k = 1`, as
    separate terms of the tracker would) counts the shared evidence about :math:`K` times.
    A product of experts tempered to :math:`\sum_k w_k = 1` counts it once when the
    experts agree completely (:math:`\Lambda_k = \Lambda`, the product is
    :math:`\Lambda`), and never more than its most confident expert; when they are
    independent it undercounts (the conservative side). The default :math:`w_k = 1/K` is
    the geometric mean of the :math:`K` likelihood ratios (Hinton 2002, "Training products
    of experts"; the tempering as in generalized Bayes). The paper combines one behavior
    classifier; the combination is our addition.

    Parameters
    ----------
    terms : sequence of ScoreTerm
        At least one.
    weights : (K,) array-like, optional
        Positive and finite, one per term; default ``1 / K`` each.

    Examples
    --------
    >>> term = WeightedTerms(terms=[TypeTerm(confusion=[[0.9, 0.1], [0.2, 0.8]])] * 2,
    ...                      weights=[0.25, 0.5])
    >>> from types import SimpleNamespace
    >>> llr, states = term.birth(scan=SimpleNamespace(features=np.array([0])), index=0,
    ...                          node=None)
    >>> round(llr, 4), len(states)
    (0.0715, 2)
    """

    def __init__(self, *, terms, weights=None):
        terms = check_terms(terms)
        if not terms:
            raise ParameterError("terms must hold at least one ScoreTerm, got ()")
        if weights is None:
            weights = np.full(len(terms), 1.0 / len(terms))
        weights = check_array(weights, "weights", shape=(len(terms),), minimum=0.0,
                              open_minimum=True)
        self.terms = terms
        self.weights = weights
        self._w = weights.tolist()

    def __repr__(self):
        parts = ", ".join(f"{w:.4g} * {t!r}" for w, t in zip(self._w, self.terms, strict=True))
        return f"{type(self).__name__}({parts})"

    def _combine(self, scored):
        """``(sum_k w_k llr_k, (state_1, ..., state_K))`` of one call's ``[(llr_k, state_k)]``."""
        llr = 0.0
        for w, (d, _) in zip(self._w, scored, strict=True):
            llr += w * d
        return float(llr), tuple(st for _, st in scored)

    def same_state(self, a, b):
        """Whether every term finds its part of ``a`` and ``b`` interchangeable."""
        return all(t.same_state(x, y) for t, x, y in zip(self.terms, a, b, strict=True))

    def birth(self, *, scan, index, node):
        return self._combine([t.birth(scan=scan, index=index, node=node) for t in self.terms])

    def score_children(self, calls, *, scan):
        """Each term scores all the calls at once (its own batching), then the sum is weighted."""
        per_term = [term.score_children([(state[k], index, node) for state, index, node in calls],
                                        scan=scan)
                    for k, term in enumerate(self.terms)]
        return [self._combine(scored) for scored in zip(*per_term, strict=True)]

    def update(self, state, *, scan, index, node):
        return self.score_children([(state, index, node)], scan=scan)[0]

    def miss(self, state, *, scan, node):
        return self.score_children([(state, -1, node)], scan=scan)[0]
