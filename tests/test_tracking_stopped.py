"""Tests of topotrack.tracking.stopped: the mode switch, its P_D, its prediction, the collapse.

The switch is checked against the continuous-time two-state Markov chain (generator matrix,
scipy's matrix exponential), with which it agrees to first order in the step; the stopped
car's P_D against the Rayleigh law of its speed and against samples; the collapse against
samples of the mixture.
"""

import numpy as np
import pytest
from scipy.linalg import expm

from topotrack.tracking import SpeedDetectionModel
from topotrack.tracking.stopped import StoppedMode, collapse

T_STOP, T_GO = 12.0, 4.0


def _chain(dt):
    """P(dt) = expm(G dt) of the chain on (moving, stopped) with rates 1/T_stop, 1/T_go."""
    G = np.array([[-1 / T_STOP, 1 / T_STOP], [1 / T_GO, -1 / T_GO]])
    return expm(G * dt)


def test_switch_is_the_first_jump_of_the_chain_and_agrees_to_second_order():
    mode = StoppedMode(stop_time=T_STOP, go_time=T_GO)
    a, b = 1 / T_STOP, 1 / T_GO
    # by hand: a jump out of a state of rate r within dt has probability 1 - exp(-r dt)
    p_ms, p_sm = mode.switch(np.array([0.5, 3.0]))
    np.testing.assert_allclose(p_ms, 1 - np.exp(-a * np.array([0.5, 3.0])), rtol=1e-14)
    np.testing.assert_allclose(p_sm, 1 - np.exp(-b * np.array([0.5, 3.0])), rtol=1e-14)
    # against the matrix exponential: equal to first order in dt (the rates are right);
    # the gap is second order, below a b dt^2 (the chance of jumping out and back)
    for dt in (1e-3, 1e-2, 1e-1):
        P = _chain(dt)
        p_ms, p_sm = mode.switch(dt)
        assert abs(p_ms - P[0, 1]) <= a * b * dt**2 and abs(p_sm - P[1, 0]) <= a * b * dt**2
        assert p_ms / P[0, 1] == pytest.approx(1.0, abs=2 * b * dt)
        assert p_sm / P[1, 0] == pytest.approx(1.0, abs=2 * a * dt)
    assert mode.switch(0.0) == (0.0, 0.0)


def test_prior_is_one_step_of_the_chain_on_p_stop():
    mode = StoppedMode(stop_time=T_STOP, go_time=T_GO)
    p = np.array([0.0, 0.25, 1.0])
    dt = 0.5
    p_ms, p_sm = mode.switch(dt)
    M = np.array([[1 - p_ms, p_ms], [p_sm, 1 - p_sm]])  # one scan's transition matrix
    expected = (np.column_stack([1 - p, p]) @ M)[:, 1]
    np.testing.assert_allclose(mode.prior(p, dt), expected, rtol=1e-14)
    assert np.all((mode.prior(p, dt) >= 0) & (mode.prior(p, dt) <= 1))


def test_stopped_detection_probability_is_the_rayleigh_mean():
    det = SpeedDetectionModel(p_max=0.8, p_min=0.1, v_ref=0.5)
    mode = StoppedMode(speed_sigma=0.4)
    # |v| of N(0, s^2 I) is Rayleigh(s): E[exp(-|v|^2 / v0^2)] = 1 / (1 + 2 s^2 / v0^2)
    hand = 0.1 + 0.7 * (1 - 1 / (1 + 2 * 0.16 / 0.25))
    assert mode.detection_probability(det) == pytest.approx(hand, rel=1e-12)
    v = np.random.default_rng(4).normal(scale=0.4, size=(200_000, 2))
    assert mode.detection_probability(det) == pytest.approx(
        det.pd(np.hypot(v[:, 0], v[:, 1])).mean(), abs=3e-3)


def test_predict_keeps_the_position_and_resets_the_velocity():
    mode = StoppedMode(speed_sigma=0.5, position_noise=0.2)
    rng = np.random.default_rng(5)
    mean = rng.normal(size=(3, 4))
    A = rng.normal(size=(3, 4, 4))
    cov = A @ np.swapaxes(A, 1, 2) + np.eye(4)
    mean0, cov0 = mean.copy(), cov.copy()
    dt = np.array([0.0, 0.5, 2.0])
    m, P = mode.predict(mean, cov, dt)
    np.testing.assert_array_equal(mean, mean0)  # inputs untouched
    np.testing.assert_array_equal(cov, cov0)
    for k in range(3):
        np.testing.assert_array_equal(m[k], [*mean[k, :2], 0.0, 0.0])
        np.testing.assert_allclose(P[k, :2, :2], cov[k, :2, :2] + 0.2 * dt[k] * np.eye(2))
        np.testing.assert_array_equal(P[k, :2, 2:], 0.0)  # the new velocity is independent
        np.testing.assert_array_equal(P[k, 2:, 2:], 0.25 * np.eye(2))
    # a scalar dt applies to every track
    m1, P1 = mode.predict(mean, cov, 0.5)
    np.testing.assert_array_equal(P1[1], P[1])


def test_collapse_matches_a_sampled_mixture_batched():
    rng = np.random.default_rng(6)
    k, n = 3, 4
    ma, mb = rng.normal(scale=2.0, size=(2, k, n))
    A = rng.normal(size=(2, k, n, n))
    Pa, Pb = A @ np.swapaxes(A, 2, 3) + 0.5 * np.eye(n)
    w = np.array([0.0, 0.7, 1.0])
    m, P = collapse(w, ma, Pa, mb, Pb)
    # the pure ends are the components themselves
    np.testing.assert_allclose(m[0], mb[0]) and np.testing.assert_allclose(P[0], Pb[0])
    np.testing.assert_allclose(m[2], ma[2]) and np.testing.assert_allclose(P[2], Pa[2])
    N = 400_000
    pick = rng.random(N) < w[1]
    x = np.where(pick[:, None], rng.multivariate_normal(ma[1], Pa[1], N),
                 rng.multivariate_normal(mb[1], Pb[1], N))  # fmt: skip
    np.testing.assert_allclose(m[1], x.mean(axis=0), atol=0.03)
    np.testing.assert_allclose(P[1], np.cov(x.T), atol=0.03 * np.abs(P[1]).max())
    np.testing.assert_array_equal(P, np.swapaxes(P, 1, 2))
    # the filter's unchecked call computes the same numbers
    m2, P2 = collapse(w, ma, Pa, mb, Pb, check=False)
    np.testing.assert_array_equal(m2, m)
    np.testing.assert_array_equal(P2, P)


@pytest.mark.parametrize(("bad", "got"), [(np.inf, "inf"), ("1", "str '1'"),
                                          (None, "NoneType None")])
def test_stopped_mode_rejects_non_numbers(bad, got):
    with pytest.raises(ValueError, match=f"^go_time must be a finite number > 0, got {got}$"):
        StoppedMode(go_time=bad)
