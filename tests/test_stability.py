import numpy as np
import pytest

from topotrack.examples import freeway_speed_profiles
from topotrack.experiments.stability import stability_curve


def test_bound_holds_and_table_shape():
    _, p = freeway_speed_profiles()
    table = stability_curve(p["aggressive"], [0.0, 0.5, 2.0], n_trials=4, seed=3)
    assert all(v.shape == (12,) for v in table.values())
    np.testing.assert_array_equal(table["noise"], np.repeat([0.0, 0.5, 2.0], 4))
    # no noise: identical diagrams
    np.testing.assert_array_equal(table["bottleneck"][:4], 0.0)
    np.testing.assert_array_equal(table["sup_norm"][:4], 0.0)
    # the stability theorem
    assert np.all(table["bottleneck"] <= table["sup_norm"] + 1e-12)
    # noise creates many small features: W2 adds them up, the bottleneck does not
    assert np.mean(table["wasserstein"][8:]) > np.mean(table["bottleneck"][8:])


def test_same_seed_same_table():
    signal = np.sin(np.linspace(0, 10, 80))
    a = stability_curve(signal, [0.1, 0.3], n_trials=3, seed=7)
    b = stability_curve(signal, [0.1, 0.3], n_trials=3, seed=7)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key])


@pytest.mark.parametrize(
    ("levels", "trials", "match"),
    [
        ([], 1, "non-empty"),
        ([-1.0], 1, ">= 0"),
        ([0.1], 0, "n_trials must be an integer >= 1, got 0"),
    ],
)
def test_bad_arguments(levels, trials, match):
    with pytest.raises(ValueError, match=match):
        stability_curve(np.arange(5.0), levels, n_trials=trials)


def test_noisy_copy_is_the_seeded_copy_and_both_sides_of_the_theorem():
    from topotrack.distances import bottleneck
    from topotrack.experiments.stability import noisy_copy
    from topotrack.persistence import sublevel_diagram

    f = 10 * np.sin(np.linspace(0, 12, 200)) + np.linspace(0, 5, 200)
    c = noisy_copy(f, 0.5, seed=3)
    # the tutorial's own computation, written out
    g = f + np.random.default_rng(3).normal(0.0, 0.5, size=f.shape)
    np.testing.assert_array_equal(c.noisy, g)
    np.testing.assert_array_equal(c.noisy_diagram, sublevel_diagram(g, augmented=False))
    assert c.bottleneck == bottleneck(sublevel_diagram(f, augmented=False), c.noisy_diagram)
    assert c.sup_norm == np.max(np.abs(f - g)) and c.bottleneck <= c.sup_norm
    # the same seed: the same noise pattern at every level, scaled
    np.testing.assert_allclose(noisy_copy(f, 1.5, seed=3).noisy - f, 3 * (g - f))
    still = noisy_copy(f, 0.0, seed=3)
    assert still.bottleneck == 0.0 and still.sup_norm == 0.0
    with pytest.raises(ValueError, match="noise"):
        noisy_copy(f, -1.0)
