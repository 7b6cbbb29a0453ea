"""Tests of topotrack.tracking.scoring: the default term, the type term (paper eq. joint), timing.

The type term is checked against the paper's eq. (joint) written out by hand: the sum of its
recursive LLR increments over a track's features is the log of the joint likelihood
:math:`\\sum_i \\pi_i \\prod_k C_{i f_k}` over the false-target likelihood
:math:`\\prod_k p(f_k \\mid FT)`, and its state is the batch posterior.
"""

from types import SimpleNamespace

import numpy as np
import pytest

from topotrack.tracking import MultiRateTerm, ScoreTerm, TypeTerm, WeightedTerms

C = np.array([[0.7, 0.1, 0.1, 0.1], [0.1, 0.6, 0.2, 0.1], [0.25, 0.25, 0.25, 0.25]])
PRIOR = np.array([0.5, 0.3, 0.2])
FT = np.array([0.4, 0.3, 0.2, 0.1])


def _scan(*features):
    return SimpleNamespace(features=np.array(features))


# -- the default term ---------------------------------------------------------------------------


def test_default_term_contributes_nothing_and_keeps_its_state():
    term = ScoreTerm()
    state = (1.0, np.array([0.2, 0.8]))
    assert term.birth(scan=_scan(0), index=0, node=None) == (0.0, None)
    llr, kept = term.update(state, scan=_scan(0), index=0, node=None)
    assert llr == 0.0 and kept is state
    llr, kept = term.miss(state, scan=_scan(0), node=None)
    assert llr == 0.0 and kept is state
    got = term.score_children([(state, 0, None), (state, -1, None)], scan=_scan(0))
    assert [g[0] for g in got] == [0.0, 0.0] and all(g[1] is state for g in got)


def test_default_same_state_recurses_with_a_1e9_tolerance():
    same = ScoreTerm().same_state
    a = (0.5, [np.array([0.1, 0.9]), (2.0, np.zeros(3))])
    assert same(a, (0.5, [np.array([0.1, 0.9 + 5e-10]), (2.0, np.zeros(3))]))
    assert not same(a, (0.5, [np.array([0.1, 0.9 + 5e-9]), (2.0, np.zeros(3))]))
    assert not same(a, (0.5, [np.array([0.1, 0.9])]))  # a shorter list
    assert not same((1.0, 2.0), [1.0, 2.0, 3.0])
    assert same(None, None) and not same(None, 0.0)
    assert not same("moving", "stopped")  # not numbers, not the same object


# -- the type term: paper eq. (joint) -----------------------------------------------------------


def test_type_term_one_step_by_hand():
    term = TypeTerm(confusion=C, prior=PRIOR, false_target=FT)
    llr, post = term.birth(scan=_scan(3, 1), index=1, node=None)  # feature 1
    joint = np.array([0.5 * 0.1, 0.3 * 0.6, 0.2 * 0.25])  # p(f, T_i) = C_if pi_i
    assert llr == pytest.approx(np.log(joint.sum()) - np.log(0.3))
    np.testing.assert_allclose(post, joint / joint.sum())
    assert llr == pytest.approx(np.log(0.28 / 0.3))


def test_type_term_recursion_is_the_joint_likelihood_of_all_features():
    rng = np.random.default_rng(3)
    term = TypeTerm(confusion=C, prior=PRIOR, false_target=FT)
    features = rng.integers(0, 4, size=12)
    llr, state = term.birth(scan=_scan(features[0]), index=0, node=None)
    total = llr
    for f in features[1:]:
        before = state.copy()
        llr, state_new = term.update(state, scan=_scan(0, f), index=1, node=None)
        np.testing.assert_array_equal(state, before)  # the shared state is never modified
        total += llr
        state = state_new
        llr, kept = term.miss(state, scan=_scan(f), node=None)  # a miss adds nothing
        assert llr == 0.0 and kept is state
    likelihood = PRIOR * np.prod(C[:, features], axis=1)  # sum_i p(f_1..f_n, T_i)
    assert total == pytest.approx(np.log(likelihood.sum()) - np.sum(np.log(FT[features])))
    np.testing.assert_allclose(state, likelihood / likelihood.sum(), rtol=1e-12)


def test_type_term_defaults_are_uniform():
    term = TypeTerm(confusion=C)
    np.testing.assert_allclose(term.prior, np.full(3, 1 / 3))
    np.testing.assert_allclose(term.false_target, np.full(4, 1 / 4))
    llr, _ = term.birth(scan=_scan(0), index=0, node=None)
    assert llr == pytest.approx(np.log(C[:, 0].mean() / 0.25))


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"confusion": [[0.5, 0.4]]}, "confusion must be a 2-D array of probability rows"),
        ({"confusion": [[1.2, -0.2]]}, "confusion must be a 2-D array of probability rows"),
        ({"confusion": [0.5, 0.5]}, "confusion must be a 2-D array of probability rows"),
        ({"confusion": C, "prior": [0.5, 0.5]}, "prior must be 3 positive probabilities"),
        ({"confusion": C, "prior": [0.0, 0.5, 0.5]}, "prior must be 3 positive probabilities"),
        ({"confusion": C, "false_target": [0.5, 0.5, 0.5, -0.5]},
         "false_target must be 4 positive probabilities summing to 1"),
    ],
)
def test_type_term_rejects_bad_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        TypeTerm(**kwargs)


def test_type_term_rejects_missing_or_unknown_features():
    term = TypeTerm(confusion=C)
    with pytest.raises(ValueError, match="scan.features must be given when a TypeTerm is used"):
        term.birth(scan=SimpleNamespace(features=None), index=0, node=None)
    with pytest.raises(ValueError, match=r"scan.features must be in \[0, 4\), got 4"):
        term.update(PRIOR, scan=_scan(4), index=0, node=None)


# -- the multi-rate term ------------------------------------------------------------------------


class _Recorder(MultiRateTerm):
    """Returns +1 per evaluation and counts them in its inner state."""

    def __init__(self, **kw):
        super().__init__(**kw)
        self.calls = []

    def initial_state(self):
        return 0

    def evaluate(self, inner, times, states):
        self.calls.append((times[0], times[-1]))
        return 1.0, inner + 1


def _node(t, window_log):
    """A track node whose history is the samples of the last ``window`` seconds at 10 Hz."""

    def history(window):
        window_log.append(window)
        times = np.arange(0.0, t + 1e-9, 0.1)
        times = times[times >= t - window - 1e-9]
        return times, np.zeros((len(times), 4))

    return SimpleNamespace(time=t, history=history)


def test_multi_rate_term_evaluates_once_per_interval():
    term = _Recorder(update_interval=1.0, window=2.5)
    asked = []
    llr, state = term.birth(scan=None, index=0, node=_node(0.0, asked))
    assert (llr, state) == (0.0, (0.0, 0))
    times = np.cumsum(np.full(30, 0.1))  # 0.1, ..., 3.0 with round-off: 10 x 0.1 < 1.0
    assert times[9] < 1.0
    evaluated = []
    for k, t in enumerate(times):
        node = _node(float(t), asked)
        if k % 3 == 2:
            llr, state = term.miss(state, scan=None, node=node)
        else:
            llr, state = term.update(state, scan=None, index=0, node=node)
        if llr:
            evaluated.append(round(float(t), 9))
    # at 1, 2 and 3 s (within the 1e-9 guard), by an update or a miss alike
    assert evaluated == [1.0, 2.0, 3.0]
    assert state == (pytest.approx(3.0), 3)
    assert asked == [2.5, 2.5, 2.5]  # the history is asked only when evaluating, for `window`
    assert [round(b - a, 6) for a, b in term.calls] == [1.0, 2.0, 2.5]


def test_multi_rate_term_without_evaluate_and_bad_parameters():
    term = MultiRateTerm(update_interval=0.5, window=1.0)
    _, state = term.birth(scan=None, index=0, node=_node(0.0, []))
    with pytest.raises(NotImplementedError):
        term.update(state, scan=None, index=0, node=_node(0.5, []))
    for name in ("update_interval", "window"):
        for bad in (0.0, -1.0, np.nan, np.inf):
            kw = {"update_interval": 1.0, "window": 1.0, name: bad}
            with pytest.raises(ValueError, match=f"{name} must be a finite number > 0"):
                MultiRateTerm(**kw)


# -- WeightedTerms: a tempered product of experts -----------------------------------------------


def test_weighted_terms_by_hand():
    # two type terms, feature 1 then 0: each term's LLR is its own eq. (joint) increment
    # (an independent oracle: the single terms), and the sum is weighted
    a = TypeTerm(confusion=C, prior=PRIOR, false_target=FT)
    b = TypeTerm(confusion=C[::-1], prior=PRIOR, false_target=FT)
    term = WeightedTerms(terms=[a, b], weights=[0.25, 2.0])
    llr, (sa, sb) = term.birth(scan=_scan(1), index=0, node=None)
    la, pa = a.birth(scan=_scan(1), index=0, node=None)
    lb, pb = b.birth(scan=_scan(1), index=0, node=None)
    assert llr == pytest.approx(0.25 * np.log(0.28 / 0.3) + 2.0 * lb, abs=1e-14)
    np.testing.assert_array_equal(sa, pa)
    np.testing.assert_array_equal(sb, pb)
    llr2, (sa2, sb2) = term.update((sa, sb), scan=_scan(0), index=0, node=None)
    la2, pa2 = a.update(pa, scan=_scan(0), index=0, node=None)
    lb2, pb2 = b.update(pb, scan=_scan(0), index=0, node=None)
    assert llr2 == pytest.approx(0.25 * la2 + 2.0 * lb2, abs=1e-14)
    np.testing.assert_array_equal(sa2, pa2)
    # a miss adds nothing for type terms
    assert term.miss((sa2, sb2), scan=_scan(0), node=None) == (0.0, (sa2, sb2))


def test_equal_weights_are_the_geometric_mean_and_agreeing_experts_count_once():
    a = TypeTerm(confusion=C, prior=PRIOR, false_target=FT)
    one = a.birth(scan=_scan(2), index=0, node=None)[0]
    term = WeightedTerms(terms=[a, a, a])  # three identical experts: the evidence once
    assert term.weights.tolist() == pytest.approx([1 / 3] * 3)
    assert term.birth(scan=_scan(2), index=0, node=None)[0] == pytest.approx(one, abs=1e-14)
    assert term.same_state(*[term.birth(scan=_scan(2), index=0, node=None)[1]] * 2)


def test_weighted_terms_score_children_equals_one_by_one():
    a = TypeTerm(confusion=C, prior=PRIOR, false_target=FT)
    term = WeightedTerms(terms=[a, TypeTerm(confusion=C[[1, 2, 0]])], weights=[0.5, 0.7])
    rng = np.random.default_rng(0)
    calls = [((rng.dirichlet([1, 1, 1]), rng.dirichlet([1, 1, 1])), int(i), None)
             for i in rng.integers(-1, 3, size=8)]
    scan = _scan(0, 3, 1)
    together = term.score_children(calls, scan=scan)
    for (llr, st), (state, i, _) in zip(together, calls, strict=True):
        alone = (term.miss(state, scan=scan, node=None) if i < 0
                 else term.update(state, scan=scan, index=i, node=None))
        assert llr == alone[0]
        for mine, theirs in zip(st, alone[1], strict=True):
            np.testing.assert_array_equal(mine, theirs)
        single = [t.miss(s, scan=scan, node=None) if i < 0
                  else t.update(s, scan=scan, index=i, node=None)
                  for t, s in zip(term.terms, state, strict=True)]
        assert llr == pytest.approx(0.5 * single[0][0] + 0.7 * single[1][0], abs=1e-14)


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"weights": [1.0, 0.0]}, r"^weights must .*> 0"),
    ({"weights": [1.0, -0.5]}, r"^weights must .*> 0"),
    ({"weights": [1.0, float("nan")]}, r"^weights must hold finite numbers, got nan"),
    ({"weights": [1.0, float("inf")]}, r"^weights must hold finite numbers"),
    ({"weights": [1.0]}, r"^weights must have shape \(2,\)"),
])
def test_weighted_terms_refuse_bad_weights(kwargs, match):
    a = TypeTerm(confusion=C)
    with pytest.raises(ValueError, match=match):
        WeightedTerms(terms=[a, a], **kwargs)


def test_weighted_terms_refuse_bad_terms():
    with pytest.raises(ValueError, match=r"^terms must hold at least one ScoreTerm"):
        WeightedTerms(terms=[])
    with pytest.raises(ValueError, match=r"^terms must be a sequence of ScoreTerm .* at index 1"):
        WeightedTerms(terms=[TypeTerm(confusion=C), "behavior"])
