"""Tests of topotrack.plotting.classifier_figures: each figure of notebook 02 has its panels.

Tiny stand-in data with known numbers; each function must return a Figure whose axes,
labels and drawn values are those of the data it was given.
"""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from topotrack.features import BinnedDiagram  # noqa: E402
from topotrack.plotting import classifier_figures as cfig  # noqa: E402

NAMES = ("normal", "aggressive")
Y = np.array([0, 1, 0, 1, 0, 1])


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _main_axes(fig):
    """The figure's panels, without colour bars."""
    return [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]


def _diagrams():
    rng = np.random.default_rng(0)
    out = []
    for _ in Y:
        b = rng.uniform(0.0, 5.0, 6)
        out.append(np.column_stack([b, b + rng.uniform(0.0, 2.0, 6)]))
    return out


def _summary(features=("speed", "acceleration", "turning", "combined"), models=None):
    models = models or {"logistic": 0.1, "poisson": 0.2, "multinomial": 0.3}
    return [
        {"features": f, "model": m, "train_size": n, "error_mean": e * k / n,
         "error_ci_low": e * k / n - 0.01, "error_ci_high": e * k / n + 0.01,
         "error_wilson_low": e * k / n - 0.02, "error_wilson_high": e * k / n + 0.02}
        for k, f in enumerate(features, start=1) for m, e in models.items() for n in (10, 20)
    ]  # fmt: skip


def test_profiles_figure_one_panel_per_class_on_a_shared_range():
    t = np.arange(4.0)
    signals = np.array([[0, 1, 2, 3], [0, 5, 9, 2], [1, 1, 1, 1], [2, 2, 2, 2], [0, 0, 0, 0],
                        [20, 0, 0, 0]], dtype=float)  # fmt: skip
    fig = cfig.profiles_figure(t, signals, Y, names=NAMES, classes=(0,), n_show=2)
    assert isinstance(fig, Figure)
    (ax,) = fig.axes
    assert len(ax.lines) == 2  # the first two normal paths (rows 0 and 2)
    np.testing.assert_array_equal(ax.lines[1].get_ydata(), signals[2])
    assert ax.get_ylabel() == "speed (m/s)"
    low, high = ax.get_ylim()
    assert low < 0.0 and 9.0 < high < 20.0  # both classes' shown paths (not the third one)
    both = cfig.profiles_figure(t, signals, Y, names=NAMES, n_show=2, quantity="turning")
    assert [a.get_ylim() for a in both.axes] == [(low, high)] * 2
    assert both.axes[1].get_legend().get_texts()[0].get_text() == "aggressive drivers"
    with pytest.raises(ValueError, match="times must have one entry per column"):
        cfig.profiles_figure(np.arange(3.0), signals, Y, names=NAMES)
    with pytest.raises(ValueError, match=r"classes \[2\] have no sample"):
        cfig.profiles_figure(t, signals, Y, names=NAMES, classes=(2,))


def test_diagram_and_bin_figures():
    dgms = _diagrams()
    fig = cfig.diagrams_figure(dgms, Y, 1, names=NAMES, n_show=2, lim=(0.0, 8.0))
    (ax,) = fig.axes
    points = np.vstack([c.get_offsets() for c in ax.collections])
    assert len(points) == 12  # two diagrams of six points
    assert ax.get_xlim() == (0.0, 8.0)
    assert ax.get_legend().get_texts()[0].get_text() == "aggressive drivers (2 paths)"
    binner = BinnedDiagram(r_v=3, r_h=3).fit(dgms)
    counts = binner.transform(dgms)
    fig = cfig.bin_means_figure(counts, Y, 0, binner, names=NAMES)
    (ax,) = _main_axes(fig)
    assert ax.get_title() == "normal drivers, speed"
    np.testing.assert_allclose(np.ma.filled(ax.images[0].get_array(), 0.0).sum(),
                               counts[Y == 0].mean(axis=0).sum())  # fmt: skip
    fig = cfig.coefficients_figure(np.arange(9.0) - 4.0, binner)
    assert _main_axes(fig)[0].get_title() == "logistic regression"
    fig = cfig.class_parameters_figure(np.ones((2, 9)), binner, names=NAMES, label="rate λ")
    assert [a.get_title() for a in _main_axes(fig)] == ["normal drivers", "aggressive drivers"]
    with pytest.raises(ValueError, match="values must have one row per class"):
        cfig.class_parameters_figure(np.ones(9), binner, names=NAMES, label="rate λ")


def test_error_curve_baselines_and_calibration_figures():
    summary = _summary()
    fig = cfig.error_curve_figure(summary, "turning")
    (ax,) = fig.axes
    assert ax.get_title() == "binned diagrams: turning" and len(ax.containers) == 3
    baselines = [dict(r, features=f) for f in cfig.BASELINE_FEATURES
                 for r in _summary(("x",), {"logistic": 0.4})]  # fmt: skip
    fig = cfig.baselines_figure(summary, baselines)
    (ax,) = fig.axes
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert len(labels) == 4 + len(cfig.BASELINE_FEATURES)
    assert labels[0] == "binned diagrams: speed (logistic regression)"  # its best model
    curves = [{"features": f, "model": m, "bin": b, "mean_predicted": 0.1 + 0.8 * b / 9,
               "fraction_positive": 0.1 + 0.8 * b / 9, "count": 5}
              for f in cfig.BINNED_FEATURES for m in ("logistic", "poisson") for b in (0, 4, 9)]
    fig = cfig.calibration_figure(curves)
    assert [a.get_title() for a in fig.axes] == ["speed", "acceleration", "turning", "all three"]
    # a 2 x 2 grid within a 7-inch page, one legend for the figure, none per panel
    assert fig.get_size_inches()[0] <= 7.0
    assert [a.get_subplotspec().get_geometry()[:2] for a in fig.axes] == [(2, 2)] * 4
    assert [a.get_legend() for a in fig.axes] == [None] * 4 and len(fig.legends) == 1
    assert [t.get_text() for t in fig.legends[0].get_texts()] == [
        "perfectly calibrated", "logistic regression", "Poisson",
        "predictions per bin (log height)"]


def test_binning_study_figure():
    study = [{"features": f, "model": m, "zero_row": z, "lifetime_quantile": q,
              "cv_error_mean": 0.1 + 0.1 * q + 0.05 * z, "cv_error_std": 0.01}
             for f in ("speed", "acceleration", "turning")
             for m in ("logistic", "poisson", "multinomial") for z in (False, True)
             for q in (0.95, 0.5, 0.75)]  # fmt: skip
    fig = cfig.binning_study_figure(study, n_folds=5, n_train=70)
    assert [a.get_title() for a in fig.axes] == [
        f"{f}: 5-fold CV, 70 training paths" for f in ("speed", "acceleration", "turning")]
    first = fig.axes[0].containers[0]  # logistic, no zero row, by increasing quantile
    np.testing.assert_allclose(np.asarray(first.lines[0].get_xdata(), float), [0.5, 0.75, 0.95])
    np.testing.assert_allclose(np.asarray(first.lines[0].get_ydata(), float), [15.0, 17.5, 19.5])
    legend = [t.get_text() for t in fig.axes[1].get_legend().get_texts()]
    assert legend[:2] == ["logistic regression, no zero row", "logistic regression, zero row"]
    assert legend[-1] == "± 1 standard deviation over the folds"
    with pytest.raises(ValueError, match="study has no rows for 'turning'"):
        cfig.binning_study_figure([r for r in study if r["features"] != "turning"], n_folds=5,
                                  n_train=70)  # fmt: skip


def test_study_figure_words_the_conditions():
    rows = [{"condition": c, "family": "bins", "features": "speed", "model": "logistic",
             "error_mean": 0.1, "error_wilson_low": 0.05, "error_wilson_high": 0.15}
            for c in ("shipped", "overlap", "tracked 300 µrad")]  # fmt: skip
    fig = cfig.study_figure(rows, title="held-out test error")
    (ax,) = fig.axes
    assert [t.get_text() for t in ax.get_xticklabels()] == [
        "shipped\n(exact positions)", "overlap\n(exact positions)", "tracked\n300 µrad"]
    assert ax.get_title() == "held-out test error"
