"""Murty's k-best assignment against brute-force enumeration."""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from topotrack.tracking import k_best_assignments, murty


def _brute_force(C):
    n, m = C.shape
    costs = []
    for cols in itertools.permutations(range(m), n):
        c = C[np.arange(n), list(cols)].sum()
        if np.isfinite(c):
            costs.append(float(c))
    return sorted(costs)


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(1, 4),
    extra=st.integers(0, 3),
    k=st.integers(1, 30),
    seed=st.integers(0, 2**32 - 1),
    p_inf=st.sampled_from([0.0, 0.3, 0.6]),
)
def test_k_best_costs_equal_brute_force(n, extra, k, seed, p_inf):
    rng = np.random.default_rng(seed)
    C = rng.integers(0, 6, size=(n, n + extra)).astype(float)  # ties on purpose
    C[rng.random(C.shape) < p_inf] = np.inf
    got = k_best_assignments(C, k)
    expected = _brute_force(C)[:k]
    assert [c for c, _ in got] == pytest.approx(expected)
    seen = set()
    for c, cols in got:
        assert len(set(cols.tolist())) == n  # a column used at most once
        assert C[np.arange(n), cols].sum() == pytest.approx(c)
        seen.add(tuple(cols.tolist()))
    assert len(seen) == len(got)  # no assignment listed twice


def test_hand_computed_three_by_three():
    C = np.array([[1.0, 2.0, 9.0], [3.0, 1.0, 9.0], [9.0, 9.0, 1.0]])
    got = k_best_assignments(C, 3)
    assert [c for c, _ in got] == [3.0, 6.0, 19.0]
    assert got[0][1].tolist() == [0, 1, 2]
    assert got[1][1].tolist() == [1, 0, 2]


def test_infeasible_and_bad_input():
    assert k_best_assignments(np.array([[np.inf, np.inf]]), 2) == []
    with pytest.raises(ValueError, match="rows <= columns"):
        k_best_assignments(np.zeros((3, 2)), 1)
    with pytest.raises(ValueError, match="k must be an integer >= 1"):
        k_best_assignments(np.zeros((2, 2)), 0)
    with pytest.raises(ValueError, match="NaN"):
        k_best_assignments(np.array([[np.nan]]), 1)


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(1, 3),
    extra=st.integers(0, 3),
    k=st.integers(1, 12),
    seed=st.integers(0, 2**32 - 1),
    p_inf=st.sampled_from([0.0, 0.4]),
)
def test_enumeration_shortcut_equals_murty(n, extra, k, seed, p_inf):
    # small problems are enumerated, not solved: the same k best, assignment by assignment
    rng = np.random.default_rng(seed)
    C = rng.normal(size=(n, n + extra))  # no ties: the order is unique
    C[rng.random(C.shape) < p_inf] = np.inf
    listed = murty._enumerate(C, k)
    solved = murty._murty(C, k)
    if listed is None:  # above the enumeration limit: k_best_assignments solves it
        assert np.prod(np.isfinite(C).sum(axis=1)) > murty.ENUMERATE_LIMIT
        return
    assert [c for c, _ in listed] == pytest.approx([c for c, _ in solved], abs=1e-12)
    assert [a.tolist() for _, a in listed] == [a.tolist() for _, a in solved]
