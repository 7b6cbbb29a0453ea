"""Tests of topotrack.distances: hand-computed cases, gudhi and brute force as oracles, metric
axioms, matchings."""

import itertools
import warnings

import gudhi
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from topotrack.distances import bottleneck, wasserstein

INF = np.inf


# --------------------------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------------------------


def _brute_force(a, b, p, q):
    """W_p (p = inf: bottleneck) of two small finite diagrams, over all bijections.

    The diagrams are completed by one diagonal copy per point of the other diagram (the
    standard reduction: more copies never help), and every bijection of the completed
    sets is tried.
    """
    a, b = np.asarray(a, float).reshape(-1, 2), np.asarray(b, float).reshape(-1, 2)
    n, m = len(a), len(b)

    def ground(u, v):
        return np.linalg.norm(u - v, ord=q)

    def to_diag(u):
        mid = (u[0] + u[1]) / 2
        return ground(u, np.array([mid, mid]))

    best = INF
    for perm in itertools.permutations(range(n + m)):
        costs = []
        for r, c in enumerate(perm):
            if r < n and c < m:
                costs.append(ground(a[r], b[c]))
            elif r < n:
                costs.append(to_diag(a[r]))
            elif c < m:
                costs.append(to_diag(b[c]))
        costs = np.array(costs)
        value = costs.max(initial=0.0) if p == INF else (costs**p).sum() ** (1 / p)
        best = min(best, value)
    return best


def _random_diagram(rng, k, *, integer=False, essential=0):
    if integer:
        births = rng.integers(0, 5, k).astype(float)
        deaths = births + rng.integers(0, 4, k)
    else:
        births = rng.uniform(-5, 5, k)
        deaths = births + rng.exponential(1.5, k)
    d = np.c_[births, deaths]
    if essential:
        d = np.r_[d, np.c_[rng.uniform(-5, 5, essential), np.full(essential, INF)]]
    return d[rng.permutation(len(d))]


def _check_matching(a, b, m, q):
    """Every point appears once; each d is the stated ground distance. Returns d column."""
    a, b = np.asarray(a, float).reshape(-1, 2), np.asarray(b, float).reshape(-1, 2)
    i, j = m[:, 0].astype(int), m[:, 1].astype(int)
    assert sorted(i[i >= 0].tolist()) == list(range(len(a)))
    assert sorted(j[j >= 0].tolist()) == list(range(len(b)))
    assert not ((i < 0) & (j < 0)).any()
    for ii, jj, d in m:
        ii, jj = int(ii), int(jj)
        if ii >= 0 and jj >= 0:
            u, v = a[ii], b[jj]
            if np.isinf(u).any():
                fin = np.isfinite(u)
                expected = np.abs(u[fin] - v[fin]).max()
            else:
                expected = np.linalg.norm(u - v, ord=q)
        else:
            u = a[ii] if ii >= 0 else b[jj]
            expected = (u[1] - u[0]) * 2.0 ** (1 / q - 1)
        assert d == pytest.approx(expected, rel=1e-12, abs=1e-12)
    return m[:, 2]


# --------------------------------------------------------------------------------------------
# Hand-computed cases
# --------------------------------------------------------------------------------------------

A2 = [[0.0, 4.0], [1.0, 2.0]]
B1 = [[0.0, 3.0]]


def test_hand_computed_bottleneck():
    # (0,4) -> (0,3) costs 1 (L-inf); (1,2) -> diagonal costs 1/2.  Sending (0,4) to the
    # diagonal would cost 2.
    assert bottleneck(A2, B1) == 1.0
    d, m = bottleneck(A2, B1, matching=True)
    np.testing.assert_array_equal(m, [[0, 0, 1.0], [1, -1, 0.5]])
    assert bottleneck(B1, A2) == 1.0


def test_hand_computed_wasserstein():
    assert wasserstein(A2, B1, p=1) == 1.5
    assert wasserstein(A2, B1, p=2) == pytest.approx(np.sqrt(1 + 0.25), rel=1e-15)
    # L1 ground metric: the distance to the diagonal is d - b, so (1,2) costs 1.
    assert wasserstein(A2, B1, p=1, internal_p=1) == 2.0
    # L2: (d - b) / sqrt(2) to the diagonal.
    assert wasserstein([[0.0, 2.0]], [], p=1, internal_p=2) == pytest.approx(np.sqrt(2))


def test_empty_and_diagonal_points():
    empty = np.empty((0, 2))
    assert bottleneck(empty, empty) == 0.0
    assert wasserstein([], [], p=1) == 0.0
    d, m = wasserstein(empty, empty, matching=True)
    assert d == 0.0 and m.shape == (0, 3)
    assert bottleneck(empty, [[1.0, 3.0]]) == 1.0
    # Points on the diagonal cost nothing.
    assert bottleneck([[2.0, 2.0], [5.0, 5.0]], empty) == 0.0
    assert wasserstein(A2 + [[7.0, 7.0]], B1, p=2) == wasserstein(A2, B1, p=2)


def test_essential_points():
    # Births of the infinite points are matched in sorted order: |0 - 1| and |2 - 5|.
    a = [[0.0, 1.0], [0.0, INF], [2.0, INF]]
    b = [[0.0, 2.0], [1.0, INF], [5.0, INF]]
    assert bottleneck(a, b) == 3.0
    assert wasserstein(a, b, p=2) == pytest.approx(np.sqrt(1 + 1 + 9), rel=1e-15)
    d, m = wasserstein(a, b, p=2, matching=True)
    np.testing.assert_array_equal(m, [[0, 0, 1.0], [1, 1, 1.0], [2, 2, 3.0]])
    # Birth -inf: matched by death; (-inf, inf): free among themselves.
    assert bottleneck([[-INF, 3.0], [-INF, INF]], [[-INF, 1.0], [-INF, INF]]) == 2.0
    # Different numbers of essential points: infinitely far apart (persim returns a finite
    # number there).
    assert bottleneck([[0.0, INF]], [[0.0, INF], [1.0, INF]]) == INF
    assert wasserstein([[0.0, INF]], [], p=1) == INF
    d, m = bottleneck([[0.0, INF], [0.0, 1.0]], [[0.5, 1.0]], matching=True)
    assert d == INF
    np.testing.assert_array_equal(m[0], [0, -1, INF])
    # The finite points: (0, 1) -> (0.5, 1) at 0.5, or both to the diagonal (0.5 and 0.25);
    # both are optimal, and the matching is one of them.
    assert m[1:].tolist() in ([[1, 0, 0.5]], [[1, -1, 0.5], [-1, 0, 0.25]])


def test_p_inf_is_bottleneck():
    rng = np.random.default_rng(5)
    for _ in range(20):
        a, b = _random_diagram(rng, 6, essential=1), _random_diagram(rng, 4, essential=1)
        assert wasserstein(a, b, p=INF) == bottleneck(a, b)


# --------------------------------------------------------------------------------------------
# Oracles
# --------------------------------------------------------------------------------------------


def _oracle_diagrams(seed, count, max_points, essential=True):
    rng = np.random.default_rng(seed)
    for t in range(count):
        ess = int(rng.integers(0, 3)) if essential and t % 3 == 0 else 0
        yield (
            _random_diagram(
                rng, int(rng.integers(0, max_points)), integer=t % 2 == 1, essential=ess
            ),
            _random_diagram(
                rng, int(rng.integers(0, max_points)), integer=t % 2 == 0, essential=ess
            ),
        )


def test_bottleneck_agrees_with_exact_oracles():
    # Two exact oracles: hera's bottleneck with delta=0, and gudhi's own exact mode (e=0).
    # gudhi 3.13's exact mode is known to miss the optimum on some inputs (its matching
    # search, fixed upstream in gudhi-devel PR 1367); where it disagrees, our returned
    # matching certifies a smaller maximum cost, so gudhi's value is not the minimum.
    from gudhi.hera import bottleneck_distance as hera_bottleneck

    disagreements = 0
    for a, b in _oracle_diagrams(11, 400, 25):
        d, m = bottleneck(a, b, matching=True)
        assert _check_matching(a, b, m, INF).max(initial=0.0) == d
        assert d == pytest.approx(hera_bottleneck(a, b, delta=0), rel=1e-9, abs=1e-12)
        expected = gudhi.bottleneck_distance(a, b, e=0)
        if d != pytest.approx(expected, rel=1e-9, abs=1e-12):
            disagreements += 1
            assert d < expected
    assert disagreements <= 8  # 3 of 400 with this seed


def test_gudhi_exact_bottleneck_counterexample():
    # An input on which gudhi 3.13's exact mode returns 1.5164... (b[2] sent to the
    # diagonal); brute force over all bijections finds 1.3567... (b[2] matched to a[1]).
    a = np.array([[1.0, 2.0], [0.0, 1.0], [2.0, 3.0]])
    b = np.array(
        [
            [-0.31603941532440505, 1.5286346008476386],
            [-1.2941238166268434, 0.876800745992198],
            [-0.6762159806964263, 2.35667172120721],
        ]
    )
    expected = _brute_force(a, b, INF, INF)
    assert expected == pytest.approx(1.35667172120721, rel=1e-12)
    d, m = bottleneck(a, b, matching=True)
    assert d == pytest.approx(expected, rel=1e-12)
    assert [1, 2] in m[:, :2].tolist()


def test_wasserstein_agrees_with_gudhi_pot():
    pytest.importorskip("ot", reason="gudhi's exact Wasserstein distance needs POT")
    from gudhi.wasserstein import wasserstein_distance

    for a, b in _oracle_diagrams(12, 100, 25):
        for p, q in ((1, INF), (2, INF), (1, 1), (2, 2), (3.5, 1), (1.5, 2)):
            with warnings.catch_warnings():
                # gudhi warns of an infinite distance; POT of an empty problem.
                warnings.simplefilter("ignore")
                expected = wasserstein_distance(a, b, order=p, internal_p=q)
                d, m = wasserstein(a, b, p=p, internal_p=q, matching=True)
                assert d == pytest.approx(expected, rel=1e-9, abs=1e-12)
                costs = _check_matching(a, b, m, q)
                assert (costs**p).sum() ** (1 / p) == pytest.approx(d, rel=1e-12, abs=1e-12)


def test_wasserstein_close_to_gudhi_hera():
    # Hera's auction algorithm is approximate (relative error delta): a check that needs no
    # POT.  Hera 3.13 may not terminate on points on the diagonal or on a diagram without
    # finite points, so it gets finite off-diagonal points only (diagonal points cost
    # nothing; essential points are tested against POT and by hand).
    from gudhi.hera import wasserstein_distance

    for a, b in _oracle_diagrams(13, 100, 25, essential=False):
        a, b = a[a[:, 1] > a[:, 0]], b[b[:, 1] > b[:, 0]]
        if len(a) == 0 or len(b) == 0:
            continue
        for p in (1, 2):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                expected = wasserstein_distance(a, b, order=p, internal_p=INF, delta=1e-5)
            assert wasserstein(a, b, p=p) == pytest.approx(expected, rel=2e-5, abs=1e-12)


def test_agrees_with_brute_force_on_small_diagrams():
    for a, b in _oracle_diagrams(14, 40, 4, essential=False):
        for p, q in ((1, INF), (2, INF), (2, 2), (3, 1), (INF, INF), (INF, 2)):
            expected = _brute_force(a, b, p, q)
            assert wasserstein(a, b, p=p, internal_p=q) == pytest.approx(expected, rel=1e-12)
        assert bottleneck(a, b) == pytest.approx(_brute_force(a, b, INF, INF), rel=1e-12)


# --------------------------------------------------------------------------------------------
# Properties
# --------------------------------------------------------------------------------------------

coord = st.floats(-100, 100, allow_nan=False).map(lambda v: round(v, 3))


@st.composite
def diagrams(draw, max_size=7, essential=0):
    rows = draw(
        st.lists(st.tuples(coord, st.floats(0, 50, allow_nan=False)), min_size=0, max_size=max_size)
    )
    d = np.array([[b, b + length] for b, length in rows], dtype=float).reshape(-1, 2)
    if essential:
        births = draw(st.lists(coord, min_size=essential, max_size=essential))
        d = np.r_[d, np.c_[births, np.full(essential, INF)]]
    return d


orders = st.sampled_from([(1, INF), (2, INF), (2, 2), (1.5, 1), (INF, INF)])


@settings(max_examples=60, deadline=None)
@given(diagrams(essential=1), diagrams(essential=1), orders)
def test_symmetry_and_matching_consistency(a, b, order):
    p, q = order
    dab, mab = wasserstein(a, b, p=p, internal_p=q, matching=True)
    dba = wasserstein(b, a, p=p, internal_p=q)
    assert dab == pytest.approx(dba, rel=1e-12, abs=1e-12)
    costs = _check_matching(a, b, mab, q)
    total = costs.max(initial=0.0) if p == INF else (costs**p).sum() ** (1 / p)
    assert total == pytest.approx(dab, rel=1e-12, abs=1e-12)


@settings(max_examples=60, deadline=None)
@given(diagrams(essential=1), orders, st.randoms(use_true_random=False))
def test_zero_on_equal_diagrams(a, order, rnd):
    p, q = order
    shuffled = a[rnd.sample(range(len(a)), len(a))]
    assert wasserstein(a, shuffled, p=p, internal_p=q) == 0.0
    assert bottleneck(a, a) == 0.0


@settings(max_examples=60, deadline=None)
@given(diagrams(), diagrams(), diagrams(), orders)
def test_triangle_inequality(a, b, c, order):
    p, q = order
    ab = wasserstein(a, b, p=p, internal_p=q)
    bc = wasserstein(b, c, p=p, internal_p=q)
    ac = wasserstein(a, c, p=p, internal_p=q)
    assert ac <= (ab + bc) * (1 + 1e-12) + 1e-12


@settings(max_examples=40, deadline=None)
@given(diagrams(), diagrams())
def test_bottleneck_below_wasserstein(a, b):
    # ||x||_inf <= ||x||_p for the vector of matched costs: W_inf <= W_p for every p.
    w_inf = bottleneck(a, b)
    for p in (1, 2, 5):
        assert w_inf <= wasserstein(a, b, p=p) * (1 + 1e-12) + 1e-12


# --------------------------------------------------------------------------------------------
# Bad input
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("diagram", "match"),
    [
        ([1.0, 2.0, 3.0], r"a must have shape \(k, 2\).*\(3,\)"),
        ([[1.0, 2.0, 3.0]], r"a must have shape \(k, 2\).*\(1, 3\)"),
        ([[1.0, np.nan]], r"a must not hold NaN; got row 0"),
        ([[0.0, 1.0], [2.0, 1.0]], r"a must have death >= birth; got row 1: \[2.0, 1.0\]"),
        ([[INF, INF]], r"a must not have birth \+inf"),
        ([[-INF, -INF]], r"a must not have death -inf"),
    ],
)
def test_bad_diagrams(diagram, match):
    with pytest.raises(ValueError, match=match):
        bottleneck(diagram, B1)
    with pytest.raises(ValueError, match=match):
        wasserstein(diagram, B1)
    with pytest.raises(ValueError, match=match.replace("a must", "b must")):
        wasserstein(B1, diagram)


def test_bad_orders_and_flags():
    with pytest.raises(ValueError, match=r"p must be >= 1 \(or inf\); got 0.5"):
        wasserstein(A2, B1, p=0.5)
    with pytest.raises(ValueError, match=r"p must be >= 1 .*got nan"):
        wasserstein(A2, B1, p=np.nan)
    with pytest.raises(ValueError, match=r"internal_p must be >= 1 .*got 0.0"):
        wasserstein(A2, B1, internal_p=0.0)
    with pytest.raises(TypeError, match=r"p must be a real number"):
        wasserstein(A2, B1, p="2")
    with pytest.raises(TypeError, match=r"matching must be a bool; got 1"):
        bottleneck(A2, B1, matching=1)
    with pytest.raises(TypeError, match=r"a must hold real numbers"):
        bottleneck([["x", "y"]], B1)


def test_wasserstein_order_is_validated_without_coercion():
    for bad in (True, np.bool_(False), "2", None, 2 + 0j):
        with pytest.raises(TypeError, match=r"p must be a real number >= 1 \(or inf\); got"):
            wasserstein(A2, B1, p=bad)
        with pytest.raises(TypeError, match=r"internal_p must be a real number >= 1"):
            wasserstein(A2, B1, internal_p=bad)
    with pytest.raises(ValueError, match=r"p must be >= 1 \(or inf\); got -inf"):
        wasserstein(A2, B1, p=-INF)
    with pytest.raises(ValueError, match=r"p must be >= 1 \(or inf\) and representable as a"):
        wasserstein(A2, B1, p=10**400)
    assert wasserstein(A2, B1, p=np.int64(1)) == 1.5


@pytest.mark.parametrize(
    ("diagram", "error", "match"),
    [
        (np.array([[True, True]]), TypeError, r"a must hold real numbers; got dtype bool"),
        (np.array([[1 + 0j, 2 + 0j]]), TypeError, r"a must hold real numbers; got dtype complex"),
        ([[0.0, 1.0], [2.0, "3"]], TypeError, r"a must hold real numbers; got dtype <U"),
        (np.zeros((2, 2, 1)), ValueError, r"a must have shape \(k, 2\).*\(2, 2, 1\)"),
        (np.float64(1.0), ValueError, r"a must have shape \(k, 2\).*\(\)"),
        ([[-1e308, 1e308]], ValueError, r"a must have finite lifetimes .*got row 0"),
        ([[0.0, 1.0], [INF, 1.0]], ValueError, r"a must not have birth \+inf; got row 1"),
        ([[0.0, 1.0], [2.0]], ValueError, r"a must have shape \(k, 2\) .*got a ragged sequence"),
        (np.ma.array([[0.0, 1.0]], mask=[[1, 0]]), TypeError, r"a must be a plain array"),
    ],
)
def test_more_bad_diagrams(diagram, error, match):
    with pytest.raises(error, match=match):
        bottleneck(diagram, B1)
    with pytest.raises(error, match=match):
        wasserstein(diagram, B1, p=1)


# --------------------------------------------------------------------------------------------
# Scales, large p, large diagrams (issue 15 and 18)
# --------------------------------------------------------------------------------------------


def _stable_power_sum(costs, p):
    """(sum x^p)^(1/p) as max * (sum (x / max)^p)^(1/p); the max for p = inf."""
    top = costs.max(initial=0.0)
    if p == INF or top == 0:
        return top
    return top * ((costs / top) ** p).sum() ** (1 / p)


def _stable_brute_force(a, b, p, q):
    """W_p over all bijections, each cost vector summed as max * (sum (x / max)^p)^(1/p)
    so that large p neither underflows nor overflows (an oracle for p = 400 and beyond)."""
    a, b = np.asarray(a, float).reshape(-1, 2), np.asarray(b, float).reshape(-1, 2)
    n, m = len(a), len(b)
    factor = 2.0 ** (1 / q - 1)
    best = INF
    for perm in itertools.permutations(range(n + m)):
        costs = []
        for r, c in enumerate(perm):
            if r < n and c < m:
                costs.append(np.linalg.norm(a[r] - b[c], ord=q))
            elif r < n:
                costs.append((a[r, 1] - a[r, 0]) * factor)
            elif c < m:
                costs.append((b[c, 1] - b[c, 0]) * factor)
        best = min(best, _stable_power_sum(np.array(costs), p))
    return best


def test_large_orders_do_not_underflow():
    # Issue 15: p=400 gave 0.0 (the powers underflowed); the optimum matches (0, .6) to
    # (0, .5) at 0.1 and sends (.1, .4) to the diagonal at 0.15.
    a, b = [[0, 0.6], [0.1, 0.4]], [[0, 0.5]]
    assert wasserstein(a, b, p=300) == pytest.approx(0.15, rel=1e-12)
    assert wasserstein(a, b, p=400) == pytest.approx(0.15, rel=1e-12)
    d, m = wasserstein(a, b, p=1e6, matching=True)
    assert d == pytest.approx(0.15, rel=1e-12)
    np.testing.assert_allclose(m, [[0, 0, 0.1], [1, -1, 0.15]], rtol=1e-12)
    for a, b in _oracle_diagrams(15, 30, 4, essential=False):
        for p in (50, 400, 5000):
            for q in (INF, 2):
                expected = _stable_brute_force(a, b, p, q)
                assert wasserstein(a, b, p=p, internal_p=q) == pytest.approx(
                    expected, rel=1e-12, abs=1e-300
                )


@settings(max_examples=50, deadline=None)
@given(
    diagrams(max_size=6),
    diagrams(max_size=6),
    st.sampled_from([2.0**-660, 2.0**-330, 2.0**330, 2.0**830]),  # about 1e-200 ... 1e250
    st.sampled_from([(1, INF), (2, INF), (2, 2), (7, 1), (INF, INF)]),
)
def test_distances_scale_with_the_diagrams(a, b, scale, order):
    # W_p(s a, s b) = s W_p(a, b): large values do not overflow into an infeasible problem,
    # small ones do not underflow to 0. Powers of two scale every coordinate exactly: with
    # s = 1e-200, b = [[3, 3.00000012]] rounds differently once scaled, and the lifetime's
    # cancellation turns that into a 7e-10 relative change (hypothesis found it), an input
    # rounding, not the distance's. The property is one of real numbers: a subnormal
    # input (below 2.2e-308, e.g. a lifetime 5e-324) has no relative precision, and the
    # unscaled distance itself rounds (half of 5e-324 is 0), so such examples test nothing.
    tiny = np.finfo(float).tiny
    assume(not any(((np.abs(d) < tiny) & (d != 0)).any() or
                   ((np.abs(d[:, 1] - d[:, 0]) < tiny) & (d[:, 1] != d[:, 0])).any()
                   for d in (a, b) if len(d)))
    p, q = order
    expected = wasserstein(a, b, p=p, internal_p=q)
    got = wasserstein(a * scale, b * scale, p=p, internal_p=q)
    assert got == pytest.approx(expected * scale, rel=1e-9, abs=1e-300)


@settings(max_examples=60, deadline=None)
@given(
    diagrams(max_size=3),
    diagrams(max_size=3),
    st.sampled_from([(1, INF), (2, INF), (3, 1), (400, INF), (INF, INF), (INF, 1)]),
    st.integers(0, 2),
)
def test_agrees_with_brute_force_with_ties_and_diagonal_points(a, b, order, n_diagonal):
    # Integer coordinates make ties of costs; zero-lifetime points are what augmented
    # diagrams add.
    p, q = order
    a = np.r_[np.round(a / 20), np.repeat(np.arange(n_diagonal, dtype=float), 2).reshape(-1, 2)]
    b = np.round(b / 20)
    expected = _stable_brute_force(a, b, p, q)
    d, m = wasserstein(a, b, p=p, internal_p=q, matching=True)
    assert d == pytest.approx(expected, rel=1e-12, abs=1e-12)
    costs = _check_matching(a, b, m, q)
    assert _stable_power_sum(costs, p) == pytest.approx(d, rel=1e-12, abs=1e-12)


def _augmented(rng, k, n_diagonal):
    """A diagram with ``n_diagonal`` zero-lifetime points (as an augmented diagram has)."""
    d = _random_diagram(rng, k, integer=bool(rng.integers(0, 2)))
    births = rng.integers(-5, 5, n_diagonal).astype(float)
    return np.r_[d, np.c_[births, births]][rng.permutation(k + n_diagonal)]


def test_agrees_with_pot_on_augmented_diagrams_with_ties_and_duplicates():
    pytest.importorskip("ot", reason="gudhi's exact Wasserstein distance needs POT")
    from gudhi.hera import bottleneck_distance as hera_bottleneck
    from gudhi.wasserstein import wasserstein_distance

    rng = np.random.default_rng(16)
    for t in range(60):
        a = _augmented(rng, int(rng.integers(0, 40)), int(rng.integers(0, 20)))
        b = _augmented(rng, int(rng.integers(0, 40)), int(rng.integers(0, 20)))
        if t % 5 == 0:  # duplicated points: the lower bound is 0, the scaled path is used
            b = np.r_[a, a[: len(a) // 2]]
        for p, q in ((1, INF), (2, INF), (2, 1), (3.5, 2)):
            expected = wasserstein_distance(a, b, order=p, internal_p=q)
            d, m = wasserstein(a, b, p=p, internal_p=q, matching=True)
            assert d == pytest.approx(expected, rel=1e-9, abs=1e-12)
            costs = _check_matching(a, b, m, q)
            assert (costs**p).sum() ** (1 / p) == pytest.approx(d, rel=1e-12, abs=1e-12)
        d, m = bottleneck(a, b, matching=True)
        assert d == pytest.approx(hera_bottleneck(a, b, delta=0), rel=1e-12, abs=1e-12)
        assert _check_matching(a, b, m, INF).max(initial=0.0) == d


@pytest.mark.slow
def test_large_dense_diagrams():
    # Issue 15: two 2,000-point diagrams dense in [0, 2] made scipy's bipartite matching
    # hang (1,500 points took 2 s).  Here 1,500 points, checked against hera's exact
    # bottleneck and POT's network simplex.
    pytest.importorskip("ot", reason="gudhi's exact Wasserstein distance needs POT")
    from gudhi.hera import bottleneck_distance as hera_bottleneck
    from gudhi.wasserstein import wasserstein_distance

    rng = np.random.default_rng(17)
    a, b = (np.sort(rng.uniform(0, 2, (1500, 2)), axis=1) for _ in range(2))
    d, m = bottleneck(a, b, matching=True)
    assert d == pytest.approx(hera_bottleneck(a, b, delta=0), rel=1e-12)
    assert _check_matching(a, b, m, INF).max() == d
    for p in (1, 2):
        assert wasserstein(a, b, p=p) == pytest.approx(
            wasserstein_distance(a, b, order=p), rel=1e-9
        )


def test_assignment_kernel_agrees_with_scipy():
    # The shortest-augmenting-path kernel behind wasserstein, against scipy's
    # linear_sum_assignment: square and rectangular problems with ties and negative
    # costs; and with an unlimited last column (the diagonal) against n copies of it,
    # with forbidden (inf) pairs.
    from scipy.optimize import linear_sum_assignment

    from topotrack._matching import assignment

    rng = np.random.default_rng(18)
    for t in range(400):
        n = int(rng.integers(1, 9))
        m = int(rng.integers(n, 12)) if t % 2 else n
        k = rng.integers(-5, 6, (n, m)).astype(float) if t % 3 else rng.normal(size=(n, m))
        col = assignment(k, False)
        assert len(set(col.tolist())) == n
        rows, cols = linear_sum_assignment(k)
        assert k[np.arange(n), col].sum() == pytest.approx(k[rows, cols].sum(), abs=1e-12)

        m = int(rng.integers(0, 8))
        k = rng.integers(-5, 6, (n, m + 1)).astype(float)
        k[:, :m][rng.random((n, m)) < 0.3] = INF
        col = assignment(k, True)
        taken = col[col < m].tolist()
        assert len(set(taken)) == len(taken)
        copies = np.hstack([k[:, :m], np.repeat(k[:, -1:], n, axis=1)])
        rows, cols = linear_sum_assignment(np.where(np.isinf(copies), 1e9, copies))
        assert k[np.arange(n), col].sum() == pytest.approx(copies[rows, cols].sum())
