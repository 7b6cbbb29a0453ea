"""Tests of topotrack.tracking.association: the k best joint options of independent clusters
against brute force."""

import itertools

import numpy as np
import pytest

from topotrack.tracking.association import _k_best_joint


def _brute(several, k):
    """Every joint option, best first: scores summed cluster by cluster (the same order)."""
    out = []
    for combo in itertools.product(*several):
        score = 0.0
        for s, _ in combo:
            score += s
        out.append((score, tuple(c for _, c in combo)))
    out.sort(key=lambda o: -o[0])
    return out[:k]


def _flatten(chain):
    out = []
    while chain is not None:
        chain, c = chain
        out.append(c)
    return tuple(reversed(out))


@pytest.mark.parametrize("seed", range(30))
def test_the_k_best_joint_options_are_the_brute_forces(seed):
    rng = np.random.default_rng(seed)
    n_clusters = int(rng.integers(1, 9))
    several = []
    for c in range(n_clusters):
        n = int(rng.integers(2, 4))
        scores = np.sort(rng.normal(scale=float(rng.choice([0.1, 3.0, 30.0])), size=n))[::-1]
        several.append([(float(s), (c, i)) for i, s in enumerate(scores)])
    k = int(rng.integers(1, 12))
    got = [(s, _flatten(chain)) for s, chain in _k_best_joint(several, k)]
    want = _brute(several, k)
    assert [c for _, c in got] == [c for _, c in want]
    assert [s for s, _ in got] == [s for s, _ in want]  # summed in the same order: equal


def test_clusters_that_cannot_deviate_are_merged_with_their_first_option():
    # 40 two-option clusters: only those whose second option loses least can deviate in the
    # 3 best joint options
    several = [[(0.0, (c, 0)), (-1.0 - c, (c, 1))] for c in range(40)]
    got = [_flatten(chain) for _, chain in _k_best_joint(several, 3)]
    assert got[0] == tuple((c, 0) for c in range(40))
    assert got[1] == ((0, 1),) + tuple((c, 0) for c in range(1, 40))
    assert got[2] == ((0, 0), (1, 1)) + tuple((c, 0) for c in range(2, 40))
