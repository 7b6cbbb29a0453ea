"""Tests of topotrack.experiments.windows: the window-length invariance study."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from topotrack.experiments.windows import (
    PAPER_LENGTHS,
    error_grid,
    random_windows,
    summarize_windows,
    window_diagrams,
    window_length_curve,
    window_length_grid,
)
from topotrack.features import BinnedDiagram
from topotrack.models import PoissonNB, multinomial

N_PATHS, N_VALUES = 40, 40


def _noisy(seed=0):
    """Two classes of white noise, the aggressive one three times as loud (a hard-ish task)."""
    rng = np.random.default_rng(seed)
    y = np.repeat([0, 1], N_PATHS // 2)
    signals = rng.normal(size=(N_PATHS, N_VALUES)) * np.where(y == 1, 3.0, 1.0)[:, None]
    return signals, y


def _generative_models():
    return {"poisson": PoissonNB(alpha=0.1), "multinomial": multinomial(alpha=1.0)}


# ---------------------------------------------------------------------------- windows


def test_random_windows_full_length_is_the_signal():
    signals = np.arange(20.0).reshape(4, 5)
    windows, starts = random_windows(signals, 5, rng=np.random.default_rng(3))
    np.testing.assert_array_equal(windows, signals)
    np.testing.assert_array_equal(starts, 0)


@settings(max_examples=40, deadline=None)
@given(
    n_paths=st.integers(1, 6),
    n_values=st.integers(1, 30),
    data=st.data(),
)
def test_random_windows_are_contiguous_slices_of_their_own_path(n_paths, n_values, data):
    length = data.draw(st.integers(1, n_values))
    seed = data.draw(st.integers(0, 2**32 - 1))
    signals = np.random.default_rng(seed).normal(size=(n_paths, n_values))
    windows, starts = random_windows(signals, length, rng=np.random.default_rng(seed))
    assert windows.shape == (n_paths, length)
    assert np.all((starts >= 0) & (starts <= n_values - length))
    for n in range(n_paths):
        np.testing.assert_array_equal(windows[n], signals[n, starts[n] : starts[n] + length])


def test_random_windows_cover_every_start_position():
    # With 2000 paths and 4 possible starts, every start is drawn (uniform positions).
    signals = np.zeros((2000, 6))
    _, starts = random_windows(signals, 3, rng=np.random.default_rng(0))
    assert set(starts.tolist()) == {0, 1, 2, 3}


def test_window_diagrams_are_augmented_with_one_point_per_value():
    signals, _ = _noisy()
    diagrams = window_diagrams(signals, 7, rng=np.random.default_rng(0))
    assert len(diagrams) == N_PATHS
    assert {len(d) for d in diagrams} == {7}


def test_random_windows_rejects_a_window_longer_than_the_path():
    with pytest.raises(ValueError, match=r"length must lie in \[1, 5\].*got 6"):
        random_windows(np.zeros((2, 5)), 6, rng=np.random.default_rng(0))
    with pytest.raises(TypeError, match="rng must be a numpy.random.Generator"):
        random_windows(np.zeros((2, 5)), 3, rng=0)


# ---------------------------------------------------------------------------- the grid


def test_grid_shape_and_records():
    signals, y = _noisy()
    records = window_length_grid(
        signals, y, train_lengths=[5, 10], test_lengths=[5, 10, 20], n_runs=2, seed=0
    )
    assert len(records) == 2 * 3 * 2 * 3  # runs x models x train x test
    summary = summarize_windows(records)
    assert len(summary) == 3 * 2 * 3
    for model in ("logistic", "poisson", "multinomial"):
        grid = error_grid(summary, model)
        assert grid.train_lengths == (5, 10)
        assert grid.test_lengths == (5, 10, 20)
        assert grid.values.shape == (2, 3)
        assert np.all((grid.values >= 0) & (grid.values <= 1))
    assert {r["n_test"] for r in records} == {12}
    assert {r["n_train"] for r in records} == {28}
    assert {r["n_runs"] for r in summary} == {2}


def test_serial_and_parallel_runs_give_the_same_numbers():
    signals, y = _noisy()
    kw = dict(train_lengths=[5, 15], test_lengths=[5, 30], n_runs=4, seed=7)
    serial = window_length_grid(signals, y, n_jobs=1, **kw)
    parallel = window_length_grid(signals, y, n_jobs=2, **kw)
    again = window_length_grid(signals, y, n_jobs=1, **kw)
    assert serial == parallel
    assert serial == again


def test_runs_vary_so_the_spread_is_real():
    # Each run redraws the split and the windows: the errors are not all equal, unlike the
    # paper's reported standard deviations below 1e-28.
    signals, y = _noisy()
    records = window_length_grid(signals, y, train_lengths=[5, 10], n_runs=6, seed=0)
    stds = error_grid(summarize_windows(records), "multinomial", statistic="error_std").values
    assert np.nanmax(stds) > 0.0
    other = window_length_grid(signals, y, train_lengths=[5, 10], n_runs=6, seed=1)
    assert [r["error"] for r in records] != [r["error"] for r in other]


def test_separable_classes_give_zero_error_in_every_cell():
    # Class 0 lives in [0, 1], class 1 in [10, 11]: their births fall in disjoint bins at any
    # window length. For balanced classes the two count models compare
    # sum_i x_i log(rate_1i / rate_0i) with 0, a rule that scaling x by the window length
    # cannot flip, so training at one length and testing at another is still error-free.
    rng = np.random.default_rng(0)
    y = np.repeat([0, 1], N_PATHS // 2)
    signals = rng.uniform(size=(N_PATHS, N_VALUES)) + 10.0 * y[:, None]
    records = window_length_grid(
        signals, y, train_lengths=[3, 10, 30], n_runs=3, models=_generative_models(), seed=0
    )
    assert {r["error"] for r in records} == {0.0}


def test_indistinguishable_classes_give_exactly_one_half():
    # Every window of a constant signal is the same, so every test path gets the same
    # features and the same prediction: with a balanced test set the error is exactly 1/2.
    y = np.repeat([0, 1], N_PATHS // 2)
    signals = np.full((N_PATHS, N_VALUES), 5.0)
    binner = BinnedDiagram(r_v=4, r_h=5, alpha0=0.0, alpha1=10.0, beta=1.0)
    records = window_length_grid(
        signals, y, train_lengths=[5, 20], n_runs=2, binner=binner, seed=0
    )
    assert {r["error"] for r in records} == {0.5}
    summary = summarize_windows(records)
    assert {r["error_std"] for r in summary} == {0.0}


class _RecordingBinner(BinnedDiagram):
    """A BinnedDiagram that remembers how many diagrams each fit saw."""

    fits = []

    def fit(self, X, y=None):
        type(self).fits.append(len(X))
        return super().fit(X, y)


def test_the_partition_is_fitted_on_training_diagrams_only():
    signals, y = _noisy()
    _RecordingBinner.fits = []
    window_length_grid(
        signals, y, train_lengths=[5, 10], n_runs=2, binner=_RecordingBinner(), seed=0
    )
    assert _RecordingBinner.fits == [28] * 4  # one fit per run and training length


def test_train_size_subsamples_the_training_paths():
    signals, y = _noisy()
    records = window_length_grid(signals, y, train_lengths=[5], n_runs=1, train_size=10)
    assert {r["n_train"] for r in records} == {10}


# ---------------------------------------------------------------------------- the curve


def test_curve_defaults_to_the_paper_lengths_and_the_whole_path():
    signals, y = _noisy()
    records = window_length_curve(signals, y, n_runs=1, seed=0)
    lengths = sorted({r["test_length"] for r in records})
    assert lengths == [*PAPER_LENGTHS, N_VALUES]
    assert all(r["train_length"] == r["test_length"] for r in records)
    grid = error_grid(records, "poisson")  # records are summarized on the way
    assert np.all(np.isnan(grid.values) == ~np.eye(len(lengths), dtype=bool))


def test_single_run_has_no_spread():
    signals, y = _noisy()
    summary = summarize_windows(window_length_curve(signals, y, lengths=[5], n_runs=1))
    assert all(np.isnan(r["error_std"]) for r in summary)


# ---------------------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"test_lengths": [5, 41]}, r"test_lengths must lie in \[1, 40\].*got \[41\]"),
        ({"train_lengths": [100]}, r"train_lengths must lie in \[1, 40\]"),
        ({"train_lengths": []}, "train_lengths must hold at least one window length"),
        ({"test_lengths": []}, "test_lengths must hold at least one window length"),
        ({"train_lengths": [10, 5]}, "train_lengths must be increasing and distinct"),
        ({"train_lengths": [5.5]}, "train_lengths must hold integers"),
        ({"n_runs": 0}, "n_runs must be an integer >= 1, got 0"),
        ({"n_runs": 2.0}, "n_runs must be an integer >= 1, got float 2.0"),
        ({"test_size": 1.5}, "test_size must be a fraction"),
        ({"train_size": 100}, r"train_size must lie in \[2, 28\]"),
        ({"models": {}}, "models must name at least one estimator"),
    ],
)
def test_grid_rejects_bad_arguments(kwargs, match):
    signals, y = _noisy()
    with pytest.raises(ValueError, match=match):
        window_length_grid(signals, y, **{"train_lengths": [5], "n_runs": 1, **kwargs})


def test_curve_rejects_a_window_longer_than_the_path():
    signals, y = _noisy()
    with pytest.raises(ValueError, match=r"lengths must lie in \[1, 40\].*got \[360\]"):
        window_length_curve(signals, y, lengths=[30, 360], n_runs=1)


def test_bad_signals_and_labels():
    signals, y = _noisy()
    with pytest.raises(ValueError, match="signals must be a 2-D array"):
        window_length_grid(signals[0], y, train_lengths=[5], n_runs=1)
    with pytest.raises(ValueError, match=r"y must hold one label per path, shape \(40,\)"):
        window_length_grid(signals, y[:-1], train_lengths=[5], n_runs=1)
    bad = signals.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="signals must be finite"):
        window_length_grid(bad, y, train_lengths=[5], n_runs=1)


def test_error_grid_rejects_unknown_model_and_statistic():
    rows = [{"model": "m", "train_length": 5, "test_length": 5, "error_mean": 0.1}]
    with pytest.raises(ValueError, match=r"model must be one of \['m'\]; got 'x'"):
        error_grid(rows, "x")
    with pytest.raises(ValueError, match="statistic must be a key"):
        error_grid(rows, "m", statistic="nope")
    with pytest.raises(ValueError,
                       match=r"^records must be a list of at least 1 dict, got list \[\]$"):
        summarize_windows([])


# ---------------------------------------------------------------------------- the invariance


def test_poisson_decision_ignores_the_scale_of_equal_total_counts():
    # Augmented diagrams of windows of length a all have a points, so with balanced classes the
    # total rates of the two classes agree and the Poisson rule reduces to the sign of
    # x . log(rate_1 / rate_0): multiplying a test vector by a window-length ratio keeps its class.
    rng = np.random.default_rng(0)
    p0, p1 = rng.dirichlet(np.ones(12)), rng.dirichlet(np.ones(12))
    X = np.vstack([rng.multinomial(20, p0, size=50), rng.multinomial(20, p1, size=50)])
    y = np.repeat([0, 1], 50)
    model = PoissonNB(alpha=0.1).fit(X, y)
    X_test = np.vstack([rng.multinomial(5, p0, size=100), rng.multinomial(5, p1, size=100)])
    np.testing.assert_array_equal(model.predict(X_test), model.predict(6 * X_test))


# ---------------------------------------------------------------------------- the figures


def test_heat_map_is_annotated_in_percent_with_a_labelled_colorbar():
    import matplotlib.pyplot as plt

    from topotrack.plotting.windows import plot_error_grid

    signals, y = _noisy()
    summary = summarize_windows(window_length_grid(signals, y, train_lengths=[5, 10], n_runs=2))
    grid = error_grid(summary, "logistic")
    fig, ax = plt.subplots()
    plot_error_grid(grid, ax=ax)
    texts = [float(t.get_text()) for t in ax.texts]
    np.testing.assert_allclose(texts, np.round(100 * grid.values.ravel(), 1))
    assert ax.get_xlabel().startswith("test window length")
    assert ax.get_ylabel().startswith("training window length")
    colorbars = [a for a in fig.axes if a is not ax]
    assert colorbars and colorbars[0].get_ylabel() == "mean test error (%)"
    plt.close(fig)


def test_error_curve_draws_matched_lengths_only():
    import matplotlib.pyplot as plt

    from topotrack.plotting.windows import plot_error_curve

    rows = [
        {"model": "poisson", "train_length": a, "test_length": b, "error_mean": 0.1 * a / 5,
         "error_std": 0.0}
        for a in (5, 10) for b in (5, 10)
    ]
    fig, ax = plt.subplots()
    plot_error_curve(rows, ax=ax)
    (container,) = ax.containers  # one errorbar per model
    line = container.lines[0]
    np.testing.assert_allclose(np.asarray(line.get_xdata(), dtype=float), [5, 10])
    np.testing.assert_allclose(np.asarray(line.get_ydata(), dtype=float), [10.0, 20.0])
    plt.close(fig)
    with pytest.raises(ValueError, match="train_length == test_length"):
        plot_error_curve([r for r in rows if r["train_length"] != r["test_length"]])
