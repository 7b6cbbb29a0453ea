import numpy as np
import pytest

from topotrack import examples
from topotrack.persistence import sublevel_diagram


def test_freeway_profiles_share_top_speed_but_not_shape():
    times, p = examples.freeway_speed_profiles()
    assert times.shape == (361,)
    assert p["normal"].max() == p["aggressive"].max() == 70.0
    normal, aggressive = (sublevel_diagram(p[k], augmented=False) for k in ("normal", "aggressive"))
    # By hand from the control points: minima 25 (start), 67.5 (sag), 30 (exit); maxima 69, 70.
    np.testing.assert_array_equal(
        normal[np.lexsort((normal[:, 1], normal[:, 0]))], [[25.0, 70.0], [30.0, 70.0], [67.5, 69.0]]
    )
    assert len(aggressive) == 6
    # The most persistent dot is the same for both: (global min, global max).
    for d in (normal, aggressive):
        np.testing.assert_array_equal(d[np.argmax(d[:, 1] - d[:, 0])], [25.0, 70.0])


def test_sampling_does_not_change_the_pairs():
    # Piecewise linear profiles: any grid containing the control points gives the same pairs.
    _, coarse = examples.freeway_speed_profiles(n_samples=73)  # every 5 s
    _, fine = examples.freeway_speed_profiles(n_samples=721)  # every 0.5 s
    for k in coarse:
        np.testing.assert_array_equal(sublevel_diagram(coarse[k], augmented=False),
                                      sublevel_diagram(fine[k], augmented=False))


def test_critical_points_by_hand():
    minima, maxima = examples.critical_points([3.0, 1.0, 2.0, 2.0, 0.0, 4.0])
    np.testing.assert_array_equal(minima, [1, 4])
    np.testing.assert_array_equal(maxima, [0, 2, 5])
    minima, maxima = examples.critical_points([5.0])
    np.testing.assert_array_equal(minima, [0])
    assert maxima.size == 0


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"n_samples": 1}, "n_samples must be an integer >= 2"), ({"duration": -1.0}, "duration")],
)
def test_bad_profile_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        examples.freeway_speed_profiles(**kwargs)


def test_bad_critical_point_input():
    with pytest.raises(ValueError, match="non-empty 1-D"):
        examples.critical_points([])
    with pytest.raises(ValueError, match="finite"):
        examples.critical_points([0.0, np.nan])
