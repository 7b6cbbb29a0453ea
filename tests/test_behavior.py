import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from topotrack import behavior


def _irregular_times(rng, n):
    return np.cumsum(rng.uniform(0.2, 2.0, size=n))


def test_lengths():
    t = np.arange(10.0)
    p = np.random.default_rng(0).normal(size=(10, 3))
    assert behavior.velocity(p, t).shape == (9, 3)
    assert behavior.speed(p, t).shape == (9,)
    assert behavior.acceleration(p, t).shape == (8,)
    assert behavior.turning(p, t).shape == (8,)
    assert behavior.sample_times(t, "speed").shape == (9,)
    assert behavior.sample_times(t, "acceleration").shape == (8,)


def test_constant_velocity_on_irregular_grid():
    rng = np.random.default_rng(1)
    t = _irregular_times(rng, 50)
    v0 = np.array([3.0, -4.0, 0.5])
    p = np.array([1.0, 2.0, 3.0]) + t[:, None] * v0
    np.testing.assert_allclose(behavior.speed(p, t), np.linalg.norm(v0), rtol=1e-12)
    np.testing.assert_allclose(behavior.acceleration(p, t), 0.0, atol=1e-9)
    np.testing.assert_allclose(behavior.turning(p, t), 0.0, atol=1e-9)


def test_constant_acceleration_is_exact_on_irregular_grid():
    # The midpoint rule makes the estimate exact for quadratic motion, whatever the spacing.
    rng = np.random.default_rng(2)
    t = _irregular_times(rng, 40)
    acc = np.array([0.3, -1.2])
    p = np.array([5.0, 1.0]) + np.outer(t, [2.0, 1.0]) + 0.5 * np.outer(t**2, acc)
    np.testing.assert_allclose(behavior.acceleration(p, t), np.linalg.norm(acc), rtol=1e-9)


def test_uniform_circular_motion_turning():
    # On a circle of radius r at angular rate w, sampled every dt, consecutive chord velocities
    # have equal norm 2 r sin(w dt / 2) / dt and meet at angle w dt.
    r, w, dt = 20.0, 0.1, 0.5
    t = np.arange(0, 30, dt)
    p = np.column_stack([r * np.cos(w * t), r * np.sin(w * t)])
    chord_speed = 2 * r * np.sin(w * dt / 2) / dt
    np.testing.assert_allclose(behavior.speed(p, t), chord_speed, rtol=1e-12)
    np.testing.assert_allclose(behavior.turning(p, t), chord_speed * np.sin(w * dt), rtol=1e-9)


def test_turning_at_standstill_is_zero():
    p = [[0, 0], [1, 0], [1, 0], [1, 1]]
    np.testing.assert_array_equal(behavior.turning(p, [0.0, 1.0, 2.0, 3.0]), [0.0, 0.0])


@settings(max_examples=50, deadline=None)
@given(
    arrays(float, (12, 3), elements=st.floats(-10, 10)),
    st.floats(0, 2 * np.pi),
    arrays(float, 3, elements=st.floats(-1e3, 1e3)),
)
def test_invariant_under_rigid_motion(steps, angle, shift):
    # Turning is discontinuous at zero speed (the angle is undefined there), so the property
    # is stated for tracks that move at least 0.1 m per step.
    assume(np.all(np.linalg.norm(steps, axis=1) > 0.1))
    p = np.cumsum(steps, axis=0)
    t = np.arange(12.0)
    c, s = np.cos(angle), np.sin(angle)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    q = p @ rot.T + shift
    for kind, f in behavior.BEHAVIOR_FUNCTIONS.items():
        np.testing.assert_allclose(f(q, t), f(p, t), atol=1e-6, err_msg=kind)


def test_batch_matches_single_tracks():
    rng = np.random.default_rng(3)
    p = rng.normal(size=(4, 20, 3))
    t = np.arange(20.0)
    out = behavior.behavior_functions(p, t)
    for kind, f in behavior.BEHAVIOR_FUNCTIONS.items():
        np.testing.assert_array_equal(out[kind], np.stack([f(pi, t) for pi in p]))


def test_sliding_windows():
    w = behavior.sliding_windows(np.arange(10), 4, step=3)
    np.testing.assert_array_equal(w, [[0, 1, 2, 3], [3, 4, 5, 6], [6, 7, 8, 9]])
    assert behavior.sliding_windows(np.arange(5), 5).shape == (1, 5)


@pytest.mark.parametrize(
    ("positions", "times", "match"),
    [
        (np.zeros((5, 4)), np.arange(5.0), r"^positions must have shape \(n, 2\) or \(n, 3\)"),
        (np.zeros(5), np.arange(5.0), r"^positions must be 2-D, got shape \(5,\)$"),
        (np.zeros((5, 2)), np.arange(4.0), "same length"),
        (np.zeros((5, 2)), np.zeros((5, 1)), "times must be 1-D"),
        (np.full((5, 2), np.nan), np.arange(5.0), r"^positions must hold finite numbers, got nan"),
        (np.zeros((5, 2)), [0, 1, np.inf, 3, 4], r"^times must hold finite numbers, got inf"),
        (np.zeros((5, 2)), [0, 1, 1, 3, 4], r"strictly increasing, got 1.0 after 1.0 at index 2"),
        (np.zeros((5, 2)).astype(str), np.arange(5.0), r"^positions must hold real numbers"),
        (np.zeros((1, 2)), [0.0], "at least 2 samples"),
    ],
)
def test_bad_input(positions, times, match):
    with pytest.raises(ValueError, match=match):
        behavior.speed(positions, times)


def test_bad_window_arguments():
    with pytest.raises(ValueError, match="length must not exceed"):
        behavior.sliding_windows(np.arange(5), 6)
    with pytest.raises(ValueError, match="step must be an integer >= 1, got 0"):
        behavior.sliding_windows(np.arange(5), 2, step=0)
    with pytest.raises(ValueError, match="kinds must be"):
        behavior.behavior_functions(np.zeros((3, 2)), np.arange(3.0), kinds=["jerk"])
    with pytest.raises(ValueError, match="at least 3 samples"):
        behavior.acceleration(np.zeros((2, 2)), [0.0, 1.0])


def test_batch_with_per_track_times_and_bad_tracks():
    rng = np.random.default_rng(8)
    p = rng.normal(size=(3, 15, 2))
    t = np.cumsum(rng.uniform(0.5, 1.5, size=(3, 15)), axis=1)
    out = behavior.behavior_functions(p, t, kinds=["acceleration"])["acceleration"]
    single = [behavior.acceleration(pi, ti) for pi, ti in zip(p, t, strict=True)]
    np.testing.assert_allclose(out, np.stack(single))
    p[2, 4, 1] = np.nan
    with pytest.raises(ValueError, match="NaN or inf values in track 2"):
        behavior.behavior_functions(p, t[0])
    with pytest.raises(ValueError, match=r"times must have shape \(n,\) or \(n_tracks, n\)"):
        behavior.behavior_functions(p, t[:2])
    t[1, 3] = t[1, 2]
    with pytest.raises(ValueError, match="strictly increasing"):
        behavior.behavior_functions(np.zeros((3, 15, 2)), t)
