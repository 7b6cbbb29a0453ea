import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sklearn.base import clone
from sklearn.naive_bayes import MultinomialNB
from sklearn.pipeline import Pipeline

from topotrack.features import BinnedDiagram, SublevelDiagrams, check_diagram, skew, unskew


def _cell_by_definition(b, life, r_v, r_h, alpha0, alpha1, beta):
    """The paper's partition, written out interval by interval (the oracle)."""
    s_v = beta / (r_v - 1)
    s_h = (alpha1 - alpha0) / (r_h - 2)
    rows = [
        (i, lo, hi) for i, (lo, hi) in enumerate((k * s_v, (k + 1) * s_v) for k in range(r_v - 1))
    ]
    row = None
    if life > beta:
        row = r_v - 1
    elif life == 0:
        row = 0
    else:
        for i, lo, hi in rows:
            if lo < life <= hi + 1e-12 * max(1.0, hi):
                row = i
                break
    if b <= alpha0:
        col = 0
    elif b > alpha1:
        col = r_h - 1
    else:
        col = next(
            j
            for j in range(1, r_h - 1)
            if alpha0 + (j - 1) * s_h < b <= alpha0 + j * s_h + 1e-12 * max(1.0, abs(alpha1))
        )
    return row, col


def _random_diagrams(rng, n, k):
    out = []
    for _ in range(n):
        b = rng.normal(size=k)
        life = np.where(rng.random(k) < 0.3, 0.0, rng.exponential(1.0, size=k))
        out.append(np.column_stack([b, b + life]))
    return out


def test_skew_roundtrip_and_values():
    d = np.array([[1.0, 4.0], [-2.0, -2.0], [0.0, np.inf]])
    np.testing.assert_array_equal(skew(d), [[1.0, 3.0], [-2.0, 0.0], [0.0, np.inf]])
    np.testing.assert_array_equal(unskew(skew(d[:2])), d[:2])


def test_hand_computed_bins():
    # r_v=3 rows: [0, .5], (.5, 1], (1, inf]; r_h=4 columns: (-inf, 0], (0, 1], (1, 2], (2, inf)
    binner = BinnedDiagram(r_v=3, r_h=4, alpha0=0.0, alpha1=2.0, beta=1.0).fit([[[0, 1]]])
    diagram = [
        [0.0, 0.0],
        [0.0, 0.5],
        [0.25, 1.25],
        [1.0, 5.0],
        [2.0, 2.0],
        [2.5, 2.6],
        [0.0, np.inf],
    ]
    rows, cols = binner.bin_indices(diagram)
    np.testing.assert_array_equal(rows, [0, 0, 1, 2, 0, 0, 2])
    np.testing.assert_array_equal(cols, [0, 0, 1, 1, 2, 3, 0])
    np.testing.assert_array_equal(binner.lifetime_edges_, [0.0, 0.5, 1.0, np.inf])
    np.testing.assert_array_equal(binner.birth_edges_, [-np.inf, 0.0, 1.0, 2.0, np.inf])


@settings(max_examples=40, deadline=None)
@given(
    st.integers(2, 8),
    st.integers(3, 9),
    st.integers(0, 2**32 - 1),
)
def test_every_point_in_exactly_the_defined_cell(r_v, r_h, seed):
    rng = np.random.default_rng(seed)
    diagrams = _random_diagrams(rng, 5, 20)
    binner = BinnedDiagram(r_v=r_v, r_h=r_h).fit(diagrams)
    counts = binner.transform(diagrams)
    np.testing.assert_array_equal(counts.sum(axis=1), [len(d) for d in diagrams])
    for d, row_counts in zip(diagrams, counts, strict=True):
        expected = np.zeros((r_v, r_h), dtype=int)
        for b, death in d:
            expected[
                _cell_by_definition(
                    b, death - b, r_v, r_h, binner.alpha0_, binner.alpha1_, binner.beta_
                )
            ] += 1
        np.testing.assert_array_equal(row_counts.reshape(r_v, r_h), expected)


def test_parameters_learned_from_training_data_only():
    rng = np.random.default_rng(4)
    train = _random_diagrams(rng, 10, 15)
    test = [d * 10 for d in _random_diagrams(rng, 5, 15)]
    binner = BinnedDiagram(r_v=4, r_h=5).fit(train)
    learned = (binner.alpha0_, binner.alpha1_, binner.beta_)
    births = np.concatenate([d[:, 0] for d in train])
    assert learned[0] == pytest.approx(np.quantile(births, 0.05))
    assert learned[1] == pytest.approx(np.quantile(births, 0.95))
    binner.transform(test)
    assert (binner.alpha0_, binner.alpha1_, binner.beta_) == learned
    refit = clone(binner).fit(test)
    assert refit.alpha1_ != learned[1]


def test_given_parameters_are_kept():
    binner = BinnedDiagram(alpha0=-1.0, alpha1=1.0, beta=2.0).fit([[[5.0, 6.0]]])
    assert (binner.alpha0_, binner.alpha1_, binner.beta_) == (-1.0, 1.0, 2.0)


def test_sparse_output_equals_dense():
    rng = np.random.default_rng(5)
    diagrams = _random_diagrams(rng, 6, 10)
    dense = BinnedDiagram(r_v=4, r_h=5).fit_transform(diagrams)
    sp = BinnedDiagram(r_v=4, r_h=5, sparse_output=True).fit_transform(diagrams)
    np.testing.assert_array_equal(sp.toarray(), dense)
    assert BinnedDiagram(r_v=4, r_h=5).fit(diagrams).to_images(dense).shape == (6, 4, 5)


def test_augmented_diagrams_count_every_sample_in_a_pipeline():
    rng = np.random.default_rng(6)
    signals = np.cumsum(rng.normal(size=(30, 25)), axis=1)
    y = np.repeat([0, 1], 15)
    signals[y == 1] += 0.5 * np.sin(np.arange(25))
    steps = Pipeline([("diagrams", SublevelDiagrams()), ("bins", BinnedDiagram(r_v=4, r_h=5))])
    counts = steps.fit_transform(signals)
    np.testing.assert_array_equal(counts.sum(axis=1), 25)
    model = Pipeline(steps.steps + [("clf", MultinomialNB())]).fit(signals, y)
    assert model.predict(signals).shape == (30,)


@pytest.mark.parametrize(
    ("params", "match"),
    [
        ({"r_v": 1}, "r_v must be an integer >= 2"),
        ({"r_h": 2}, "r_h must be an integer >= 3"),
        ({"r_v": 2.5}, "r_v must be an integer"),
        ({"beta": 0.0}, "beta must be > 0"),
        ({"beta": np.nan}, "beta must be a finite number"),
        ({"alpha0": 1.0, "alpha1": 1.0}, "alpha1 must be greater than alpha0"),
        ({"birth_quantiles": (0.9, 0.1)}, "birth_quantiles must be two increasing"),
        ({"lifetime_quantile": 0.0}, "lifetime_quantile must be in"),
    ],
)
def test_bad_parameters(params, match):
    with pytest.raises(ValueError, match=match):
        BinnedDiagram(**params).fit([[[0.0, 1.0], [1.0, 3.0]]])


@pytest.mark.parametrize(
    ("X", "match"),
    [
        ([], "at least one diagram"),
        (np.zeros((3, 2)), "list of diagrams, got one"),
        ([np.zeros((3, 3))], r"X\[0\] must have shape \(k, 2\)"),
        ([[[0.0, np.nan]]], r"X\[0\] must not contain NaN"),
        ([[[1.0, 0.0]]], r"X\[0\] deaths must not be below births"),
        ([[[np.inf, np.inf]]], r"X\[0\] births must be finite"),
    ],
)
def test_bad_diagrams(X, match):
    with pytest.raises(ValueError, match=match):
        BinnedDiagram(alpha0=0.0, alpha1=1.0, beta=1.0).fit(X)


def test_degenerate_training_births_are_reported():
    with pytest.raises(ValueError, match="too few distinct births"):
        BinnedDiagram().fit([[[1.0, 2.0], [1.0, 3.0]]])
    with pytest.raises(ValueError, match="no positive finite lifetime"):
        BinnedDiagram().fit([[[1.0, 1.0], [2.0, 2.0]]])


def test_check_diagram_accepts_empty():
    assert check_diagram(np.empty((0, 2))).shape == (0, 2)
    assert check_diagram([]).shape == (0, 2)


def test_sublevel_diagrams_bad_params():
    with pytest.raises(ValueError, match="essential must be one of"):
        SublevelDiagrams(essential="never").fit_transform([[0.0, 1.0]])
