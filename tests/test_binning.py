import itertools

import numpy as np
import pytest
from sklearn.base import clone
from sklearn.model_selection import StratifiedKFold
from sklearn.naive_bayes import MultinomialNB

from topotrack.experiments.binning import (
    DEFAULT_GRID,
    SEARCHED_GRIDS,
    best_partitions,
    binning_study,
    lifetime_contrast,
)
from topotrack.features import BinnedDiagram
from topotrack.models import PoissonNB
from topotrack.persistence import sublevel_diagrams

MODELS = {"poisson": PoissonNB(alpha=0.1), "multinomial": MultinomialNB()}


def _toy(n=40, length=30, seed=0):
    """Random walks; class 1 dithers more (larger steps), as aggressive drivers do."""
    rng = np.random.default_rng(seed)
    y = np.repeat([0, 1], n // 2)
    signals = np.cumsum(rng.normal(size=(n, length)) * (1 + y[:, None]), axis=1)
    return {"walk": sublevel_diagrams(signals, augmented=True)}, y


def test_lifetime_contrast_hand_computed():
    d0 = [[0.0, 0.0], [1.0, 1.0], [0.0, 2.0]]
    d1 = [[0.0, 0.0], [0.0, 4.0], [1.0, 3.0], [2.0, np.inf]]
    rows = lifetime_contrast([d0, d1, d0], [0, 1, 0], quantiles=[0.0, 1.0])
    assert rows[0] == {
        "label": 0,
        "points_per_diagram": 3.0,
        "diagonal_per_diagram": 2.0,
        "positive_per_diagram": 1.0,
        "lifetime_q0": 2.0,
        "lifetime_q1": 2.0,
    }
    # The infinite lifetime is neither diagonal nor a positive finite lifetime.
    assert rows[1]["points_per_diagram"] == 4.0
    assert rows[1]["diagonal_per_diagram"] == 1.0
    assert rows[1]["positive_per_diagram"] == 2.0
    assert (rows[1]["lifetime_q0"], rows[1]["lifetime_q1"]) == (2.0, 4.0)


def test_lifetime_contrast_bad_input():
    with pytest.raises(ValueError, match=r"y must hold one label per diagram \(2\)"):
        lifetime_contrast([[[0.0, 1.0]], [[0.0, 1.0]]], [0, 1, 1])
    with pytest.raises(ValueError, match="quantiles must be a non-empty sequence"):
        lifetime_contrast([[[0.0, 1.0]]], [0], quantiles=[1.5])


def test_study_equals_a_hand_written_cross_validation():
    diagrams, y = _toy()
    train = np.arange(2, 38)
    grid = {"zero_row": [False, True], "lifetime_quantile": [0.5]}
    records = binning_study(diagrams, y, train=train, grid=grid, models=MODELS, n_splits=3)
    assert len(records) == 2 * 2  # models x partitions
    folds = StratifiedKFold(n_splits=3, shuffle=True, random_state=0)
    X = [diagrams["walk"][i] for i in train]
    for r in records:
        errors = []
        for fit_idx, score_idx in folds.split(np.zeros(train.size), y[train]):
            binner = BinnedDiagram(zero_row=r["zero_row"], lifetime_quantile=0.5)
            F_fit = binner.fit_transform([X[i] for i in fit_idx])
            F_score = binner.transform([X[i] for i in score_idx])
            model = clone(MODELS[r["model"]]).fit(F_fit, y[train][fit_idx])
            errors.append(np.mean(model.predict(F_score) != y[train][score_idx]))
        assert r["cv_error_mean"] == pytest.approx(np.mean(errors))
        assert r["cv_error_std"] == pytest.approx(np.std(errors, ddof=1))
        assert r["n_train"] == train.size
    for m in MODELS:
        mine = [r for r in records if r["model"] == m]
        best = min(mine, key=lambda r: r["cv_error_mean"])
        assert best["rank"] == 1
        assert sorted(r["rank"] for r in mine) == [1, 2]


def test_study_never_looks_outside_train():
    diagrams, y = _toy(seed=1)
    train = np.arange(0, 40, 2)
    grid = {"lifetime_quantile": [0.5, 0.95]}
    before = binning_study(diagrams, y, train=train, grid=grid, models=MODELS, n_splits=2)
    poisoned = {"walk": list(diagrams["walk"])}
    for i in range(1, 40, 2):
        poisoned["walk"][i] = diagrams["walk"][i] * 1000.0
    after = binning_study(poisoned, y, train=train, grid=grid, models=MODELS, n_splits=2)
    assert before == after


def test_the_zero_row_separates_dithering_a_coarse_row_hides():
    # Class 1 adds small wiggles (short lifetimes) to shared big swings (long lifetimes): with
    # beta at a high quantile and no zero row, the wiggles share row 0 with the diagonal points.
    rng = np.random.default_rng(3)
    n, length = 60, 80
    y = np.repeat([0, 1], n // 2)
    t = np.arange(length)
    # Both classes swing over the same range (class 0 with a larger sine, class 1 with the
    # smaller sine plus the wiggle), so only the short lifetimes tell them apart.
    swings = (3.4 - 0.4 * y[:, None]) * np.sin(2 * np.pi * t / 40 + rng.uniform(0, 6, (n, 1)))
    wiggle = 0.4 * y[:, None] * np.sign(np.sin(np.pi * t / 2 + 0.5))
    signals = swings + wiggle
    diagrams = {"f": sublevel_diagrams(signals, augmented=True)}
    grid = {"zero_row": [False, True], "lifetime_quantile": [0.95], "r_v": [4]}
    records = binning_study(
        diagrams, y, train=np.arange(n), grid=grid, models={"m": MultinomialNB()}, n_splits=3
    )
    err = {r["zero_row"]: r["cv_error_mean"] for r in records}
    assert err[True] < err[False]
    assert err[True] <= 0.05


def test_default_grid_names_binned_diagram_parameters():
    assert set(DEFAULT_GRID) <= set(BinnedDiagram().get_params())


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"grid": {"colour": [1]}}, r"grid keys must be BinnedDiagram parameters .*\['colour'\]"),
        ({"grid": {"r_v": []}}, r"grid\['r_v'\] must be a non-empty list"),
        ({"train": np.array([0, 99])}, r"train must hold distinct indices in \[0, 40\)"),
        ({"train": np.array([0.5])}, "train must be a non-empty 1-D array of indices"),
        ({"n_splits": 1}, "n_splits must be an integer >= 2, got 1"),
    ],
)
def test_study_bad_input(kwargs, match):
    diagrams, y = _toy()
    args = {"train": np.arange(40), "grid": {"r_v": [5]}, "models": MODELS, **kwargs}
    with pytest.raises(ValueError, match=match):
        binning_study(diagrams, y, **args)


def test_best_partitions_averages_over_functions_and_models():
    records = [
        {"features": f, "model": m, "r_v": r, "cv_error_mean": e}
        for f, m, r, e in [
            ("a", "x", 5, 0.1),
            ("a", "y", 5, 0.5),
            ("b", "x", 5, 0.3),
            ("a", "x", 10, 0.2),
            ("a", "y", 10, 0.2),
            ("b", "x", 10, 0.2),
        ]
    ]
    rows = best_partitions(records)
    assert [r["r_v"] for r in rows] == [10, 5]
    assert rows[0]["mean_cv_error"] == pytest.approx(0.2)
    assert rows[1]["mean_cv_error"] == pytest.approx(0.3)
    assert rows[1]["worst_cv_error"] == pytest.approx(0.5)
    with pytest.raises(ValueError,
                       match=r"^records must be a list of at least 1 dict, got list \[\]$"):
        best_partitions([])


def test_a_list_of_grids_searches_their_union():
    diagrams, y = _toy(seed=2)
    grid = [{"r_v": [4]}, {"r_v": [6], "zero_row": [False]}]
    records = binning_study(diagrams, y, train=np.arange(40), grid=grid, models=MODELS, n_splits=2)
    cells = sorted({(r["r_v"], r["zero_row"]) for r in records})
    assert cells == [(4, True), (6, False)]  # zero_row of the first grid: the default
    assert sorted(r["rank"] for r in records if r["model"] == "poisson") == [1, 2]


def test_searched_grids_are_the_80_distinct_partitions():
    cells = set()
    n = 0
    for g in SEARCHED_GRIDS:
        keys = sorted(g)
        combos = list(itertools.product(*(g[k] for k in keys)))
        n += len(combos)
        cells |= {tuple(zip(keys, c, strict=True)) for c in combos}
    assert n == len(cells) == 80
