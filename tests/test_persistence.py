"""Tests of topotrack.persistence: hand-computed diagrams, gudhi as oracle, theorems."""

import gudhi
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from topotrack.distances import bottleneck
from topotrack.persistence import sublevel_diagram, sublevel_diagrams


def _sorted(d):
    """Rows sorted by birth, then death: a diagram as a multiset."""
    d = np.asarray(d, dtype=float).reshape(-1, 2)
    return d[np.lexsort((d[:, 1], d[:, 0]))]


def _off_diagonal(d):
    return _sorted(d[d[:, 1] > d[:, 0]])


# Signals: floats of moderate size (midpoints never overflow), and small integers, which
# make ties and plateaus common.
floats = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
float_signals = st.lists(floats, min_size=1, max_size=40).map(np.array)
int_signals = st.lists(st.integers(-3, 3), min_size=1, max_size=40).map(
    lambda v: np.array(v, dtype=float)
)
signals = st.one_of(float_signals, int_signals)
modes = st.sampled_from(["max", "inf", "drop"])


# --------------------------------------------------------------------------------------------
# Hand-computed cases
# --------------------------------------------------------------------------------------------

# The shape of the paper's aggressive speed function (section "Persistence Diagrams"):
# minima A < B < C < E, pairs (A, H), (C, D), (E, F), (B, G), H the global maximum.
A, B, C, D, E, F, G, H = 0.0, 1.0, 2.0, 4.0, 3.0, 5.0, 6.0, 10.0
AGGRESSIVE = [B, G, A, D, C, F, E, H]


def test_paper_aggressive_example():
    # Rows in the order of their birth samples: B (t0), A (t2), C (t4), E (t6).
    expected = np.array([[B, G], [A, H], [C, D], [E, F]])
    np.testing.assert_array_equal(sublevel_diagram(AGGRESSIVE, augmented=False), expected)


def test_paper_normal_example():
    # Minima a < b, maxima c < d; pairs (a, d) and (b, c).
    a, b, c, d = 0.0, 1.0, 2.0, 3.0
    np.testing.assert_array_equal(sublevel_diagram([b, c, a, d], augmented=False), [[b, c], [a, d]])


def test_essential_modes_on_paper_example():
    inf = sublevel_diagram(AGGRESSIVE, essential="inf", augmented=False)
    np.testing.assert_array_equal(inf, [[B, G], [A, np.inf], [C, D], [E, F]])
    drop = sublevel_diagram(AGGRESSIVE, essential="drop", augmented=False)
    np.testing.assert_array_equal(drop, [[B, G], [C, D], [E, F]])


def test_augmented_paper_example():
    # Row i belongs to sample i: a birth's pair, or the sample's diagonal point.
    aug = sublevel_diagram(AGGRESSIVE, augmented=True)
    expected = [[B, G], [G, G], [A, H], [D, D], [C, D], [F, F], [E, F], [H, H]]
    np.testing.assert_array_equal(aug, expected)
    drop = sublevel_diagram(AGGRESSIVE, augmented=True, essential="drop")
    np.testing.assert_array_equal(drop, np.delete(np.array(expected), 2, axis=0))


def test_single_sample_and_constant_signals():
    np.testing.assert_array_equal(sublevel_diagram([2.5], augmented=False), [[2.5, 2.5]])
    np.testing.assert_array_equal(sublevel_diagram([2.5], essential="inf", augmented=False),
                                  [[2.5, np.inf]])
    assert sublevel_diagram([2.5], essential="drop", augmented=False).shape == (0, 2)
    np.testing.assert_array_equal(sublevel_diagram([3, 3, 3], augmented=False), [[3.0, 3.0]])
    np.testing.assert_array_equal(sublevel_diagram([3, 3, 3], augmented=True), [[3, 3]] * 3)


def test_plateaus_give_no_zero_persistence_points():
    # The index tie-break makes the first 3 a birth killed by the second: (3, 3), diagonal.
    np.testing.assert_array_equal(sublevel_diagram([5, 3, 3, 1, 5], augmented=False), [[1.0, 5.0]])
    # A maximum plateau kills once; a minimum plateau gives birth once.
    np.testing.assert_array_equal(sublevel_diagram([0, 2, 2, 2, 1, 1, 3], augmented=False),
                                  [[0, 3], [1, 2]])
    # Equal minima that are not adjacent: one of them dies, at the value between.
    np.testing.assert_array_equal(sublevel_diagram([1, 4, 1], augmented=False), [[1, 4], [1, 4]])


def test_monotone_signals_have_only_the_essential_point():
    np.testing.assert_array_equal(sublevel_diagram(np.arange(10.0), augmented=False), [[0.0, 9.0]])
    np.testing.assert_array_equal(sublevel_diagram(np.arange(10.0)[::-1], augmented=False),
                                  [[0.0, 9.0]])


def test_integer_input_gives_float64():
    d = sublevel_diagram(np.array([3, 1, 2, 0], dtype=np.int32), augmented=False)
    assert d.dtype == np.float64
    np.testing.assert_array_equal(d, [[1, 2], [0, 3]])


# --------------------------------------------------------------------------------------------
# gudhi as oracle
# --------------------------------------------------------------------------------------------


def _gudhi_h0(x, construction):
    """gudhi's H0 diagram of the signal x.

    ``vertices=x`` is the lower-star filtration of the path graph (vertex i at x[i], edge
    (i, i + 1) at max(x[i], x[i + 1])): its sublevel complex at level c has the components
    of the sublevel set of the linear interpolation, since on each edge the interpolation
    is monotone (the part of an edge below c is empty, the whole edge, or a segment
    hanging from one end).  ``top_dimensional_cells=x`` (sample i as the interval i, the
    vertex between two intervals at their minimum) gives the same H0 in 1-D: intervals i
    and i + 1 are joined exactly when both are present.  gudhi reports no zero-persistence
    pairs (min_persistence=0 keeps persistence > 0 only).
    """
    cc = gudhi.CubicalComplex(**{construction: x})
    cc.compute_persistence()
    return cc.persistence_intervals_in_dimension(0)


def _random_signals(rng, count):
    out = []
    for k in range(count):
        n = int(rng.integers(1, 60))
        kind = k % 4
        if kind == 0:
            x = rng.standard_normal(n)
        elif kind == 1:
            x = rng.integers(0, 4, n).astype(float)  # many ties and plateaus
        elif kind == 2:
            x = np.repeat(rng.integers(0, 6, n), rng.integers(1, 4, n)).astype(float)
        else:
            x = np.cumsum(rng.standard_normal(n))
        out.append(x)
    return out


@pytest.mark.parametrize("construction", ["vertices", "top_dimensional_cells"])
def test_agrees_with_gudhi_cubical_complex(construction):
    rng = np.random.default_rng(20240611)
    xs = _random_signals(rng, 2000)
    # Long signals, and the extreme stack shapes: maxima rising (every new maximum pops
    # the stack) and falling (the stack grows to n / 2), with equal minima.
    xs += [np.cumsum(rng.standard_normal(5000)) for _ in range(3)]
    teeth = np.zeros(2001)
    teeth[1::2] = np.arange(1000)
    xs += [teeth, teeth[::-1].copy(), teeth + np.linspace(0, 1, 2001)]
    ours = sublevel_diagrams(xs, essential="inf", augmented=False)
    for x, d in zip(xs, ours, strict=True):
        np.testing.assert_array_equal(_sorted(d), _sorted(_gudhi_h0(x, construction)))


def test_essential_max_is_global_max_and_finite_part_matches_gudhi():
    rng = np.random.default_rng(7)
    xs = _random_signals(rng, 1000)
    with_max = sublevel_diagrams(xs, essential="max", augmented=False)
    dropped = sublevel_diagrams(xs, essential="drop", augmented=False)
    for x, dm, dd in zip(xs, with_max, dropped, strict=True):
        g = _gudhi_h0(x, "vertices")
        np.testing.assert_array_equal(_sorted(dd), _sorted(g[np.isfinite(g[:, 1])]))
        np.testing.assert_array_equal(_sorted(dm), _sorted(np.r_[dd, [[x.min(), x.max()]]]))


def test_batch_array_and_list_agree_with_single_calls():
    rng = np.random.default_rng(3)
    X = np.cumsum(rng.standard_normal((50, 30)), axis=1)
    X[::5, 10:14] = X[::5, 10:11]  # plateaus
    for kwargs in ({}, {"augmented": False}, {"essential": "drop", "augmented": False}):
        singles = [sublevel_diagram(x, **kwargs) for x in X]
        for batch in (X, list(X), [list(x) for x in X]):
            for a, b in zip(sublevel_diagrams(batch, **kwargs), singles, strict=True):
                np.testing.assert_array_equal(a, b)
    ragged = [X[0, :1], X[1], X[2, :7]]
    for a, x in zip(sublevel_diagrams(ragged, augmented=False), ragged, strict=True):
        np.testing.assert_array_equal(a, sublevel_diagram(x, augmented=False))
    assert sublevel_diagrams([], augmented=False) == []
    assert sublevel_diagrams(np.empty((0, 5)), augmented=False) == []


# --------------------------------------------------------------------------------------------
# Properties
# --------------------------------------------------------------------------------------------


@settings(max_examples=150, deadline=None)
@given(signals, modes)
def test_augmented_size_and_rows_belong_to_samples(x, essential):
    aug = sublevel_diagram(x, augmented=True, essential=essential)
    plain = sublevel_diagram(x, essential=essential, augmented=False)
    n = x.shape[0]
    assert aug.shape == (n - 1 if essential == "drop" else n, 2)
    if essential != "drop":
        # Row i belongs to sample i: its birth coordinate is the sample's value.
        np.testing.assert_array_equal(aug[:, 0], x)
    # The augmented diagram adds diagonal points only.
    np.testing.assert_array_equal(_off_diagonal(aug), _off_diagonal(plain))
    assert (plain[:, 1] >= plain[:, 0]).all()
    finite = plain[np.isfinite(plain[:, 1])]
    # Without augmentation, only the essential point may lie on the diagonal.
    assert (finite[:, 1] == finite[:, 0]).sum() <= (1 if essential == "max" else 0)


@settings(max_examples=150, deadline=None)
@given(signals, modes)
def test_only_the_sequence_of_values_matters(x, essential):
    # A strictly increasing reparametrisation of time, sampled: insert the midpoint of
    # each segment.  The interpolated function is the same up to the time change, so
    # the diagram is the same; the augmented diagram gains one diagonal point per
    # midpoint and nothing else.  Reversing time is a (decreasing) homeomorphism too.
    refined = np.empty(2 * x.shape[0] - 1)
    refined[0::2] = x
    a, b = x[:-1], x[1:]
    # a point of each segment: the midpoint, kept between the ends where rounding of
    # subnormals would leave them (5e-324 / 2 + 5e-324 / 2 == 0)
    refined[1::2] = np.clip(a / 2 + b / 2, np.minimum(a, b), np.maximum(a, b))
    kw = {"essential": essential}
    plain = {"essential": essential, "augmented": False}
    np.testing.assert_array_equal(
        _sorted(sublevel_diagram(refined, **plain)), _sorted(sublevel_diagram(x, **plain))
    )
    mids = np.repeat(refined[1::2, None], 2, axis=1)
    np.testing.assert_array_equal(
        _sorted(sublevel_diagram(refined, augmented=True, **kw)),
        _sorted(np.r_[sublevel_diagram(x, augmented=True, **kw), mids]),
    )
    np.testing.assert_array_equal(
        _sorted(sublevel_diagram(x[::-1], augmented=True, **kw)),
        _sorted(sublevel_diagram(x, augmented=True, **kw)),
    )
    # Repeating samples (a pause in time) adds diagonal points only.
    slowed = np.repeat(x, 3)
    np.testing.assert_array_equal(
        _sorted(sublevel_diagram(slowed, **plain)), _sorted(sublevel_diagram(x, **plain))
    )


@settings(max_examples=150, deadline=None)
@given(signals, modes)
def test_increasing_change_of_values_maps_the_diagram(x, essential):
    # D(h o f) = h(D(f)) for strictly increasing h; h(v) = 4 v + 2 ** 20 rounds, so it is
    # only non-decreasing in floating point (ties may appear), which the rule must survive.
    h = 4 * x + 2.0**20
    mapped = sublevel_diagram(x, essential=essential, augmented=False) * 4 + 2.0**20
    ours = sublevel_diagram(h, essential=essential, augmented=False)
    np.testing.assert_array_equal(_off_diagonal(ours), _off_diagonal(mapped))
    # Exactly increasing (a power of two): the same rows, in the same order.
    np.testing.assert_array_equal(
        sublevel_diagram(4 * x, essential=essential, augmented=False),
        4 * sublevel_diagram(x, essential=essential, augmented=False),
    )


@st.composite
def signal_pairs(draw):
    x = draw(signals)
    noise = draw(st.lists(st.floats(-5, 5, allow_nan=False), min_size=x.size, max_size=x.size))
    return x, x + np.array(noise)


@settings(max_examples=150, deadline=None)
@given(signal_pairs(), modes, st.booleans())
def test_stability(pair, essential, augmented):
    # Cohen-Steiner, Edelsbrunner, Harer: W_inf(D(f), D(g)) <= ||f - g||_inf.
    f, g = pair
    kw = {"essential": essential, "augmented": augmented}
    d = bottleneck(sublevel_diagram(f, **kw), sublevel_diagram(g, **kw))
    assert d <= np.max(np.abs(f - g)) * (1 + 1e-12) + 1e-12


# --------------------------------------------------------------------------------------------
# Bad input
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("values", "match"),
    [
        ([1.0, np.nan, 2.0], r"values must be finite.*nan at index 1"),
        ([1.0, np.inf], r"values must be finite.*inf at index 1"),
        ([], r"values must hold at least one sample"),
        ([[1.0, 2.0], [3.0, 4.0]], r"values must be 1-D.*\(2, 2\)"),
        (3.0, r"values must be 1-D.*\(\)"),
    ],
)
def test_bad_values(values, match):
    with pytest.raises(ValueError, match=match):
        sublevel_diagram(values, augmented=False)


def test_bad_options_and_types():
    with pytest.raises(ValueError, match=r"essential must be one of .*'max'.*got 'forever'"):
        sublevel_diagram([1.0, 2.0], essential="forever", augmented=False)
    with pytest.raises(TypeError, match=r"augmented must be a bool; got 1"):
        sublevel_diagram([1.0, 2.0], augmented=1)
    with pytest.raises(TypeError, match=r"values must hold real numbers; got dtype <U1"):
        sublevel_diagram(["a", "b"], augmented=False)
    with pytest.raises(TypeError, match=r"values must hold real numbers; got dtype complex"):
        sublevel_diagram(np.array([1j, 2]), augmented=False)


def test_bad_batches():
    with pytest.raises(ValueError, match=r"batch\[1\] must be finite.*nan at index 2"):
        sublevel_diagrams([[1.0, 2.0], [0.0, 1.0, np.nan]], augmented=False)
    with pytest.raises(ValueError, match=r"batch\[0\] must hold at least one sample"):
        sublevel_diagrams([[]], augmented=False)
    with pytest.raises(ValueError, match=r"batch must be finite.*at index \(1, 0\)"):
        sublevel_diagrams(np.array([[1.0, 2.0], [np.inf, 0.0]]), augmented=False)
    with pytest.raises(ValueError, match=r"batch must be a 2-D array.*shape \(2, 2, 2\)"):
        sublevel_diagrams(np.zeros((2, 2, 2)), augmented=False)
    with pytest.raises(ValueError, match=r"batch signals must hold at least one sample"):
        sublevel_diagrams(np.zeros((3, 0)), augmented=False)
    with pytest.raises(ValueError, match=r"batch\[1\] must be 1-D"):
        sublevel_diagrams([[1.0], [[1.0]]], augmented=False)
    with pytest.raises(TypeError, match=r"batch must be a 2-D array or a sequence"):
        sublevel_diagrams(5.0, augmented=False)
    with pytest.raises(ValueError, match=r"essential must be one of"):
        sublevel_diagrams([[1.0]], essential="none", augmented=False)
