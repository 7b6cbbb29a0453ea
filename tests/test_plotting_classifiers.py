import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from topotrack.plotting import plot_learning_curves, plot_reliability  # noqa: E402


def _summary():
    return [
        {"features": "speed", "model": m, "train_size": n, "error_mean": e,
         "error_ci_low": e - 0.01, "error_ci_high": e + 0.01}
        for m, base in (("logistic", 0.2), ("poisson", 0.3))
        for n, e in ((10, base), (100, base / 2))
    ]  # fmt: skip


def test_learning_curves_draw_one_line_per_model_in_percent():
    ax = plot_learning_curves(_summary(), "speed")
    bars = ax.containers  # one errorbar container per model
    assert len(bars) == 2
    np.testing.assert_allclose(bars[0].lines[0].get_ydata(), [20.0, 10.0])
    np.testing.assert_allclose(bars[1].lines[0].get_ydata(), [30.0, 15.0])
    assert ax.get_ylabel() == "test error (%)"
    plt.close(ax.figure)


def test_unknown_feature_set_is_named():
    with pytest.raises(ValueError, match="features 'turning' is not in the summary"):
        plot_learning_curves(_summary(), "turning")
    with pytest.raises(ValueError, match="features 'turning' is not in the curves"):
        plot_reliability([{"features": "speed", "model": "poisson"}], "turning")
