"""Tests of topotrack.tracking.damped: the damped-velocity motion model."""

import numpy as np
import pytest
from scipy.linalg import expm

from topotrack.tracking import ConstantVelocity
from topotrack.tracking.damped import DampedVelocity


def test_damped_velocity_is_the_exact_discretization():
    m = DampedVelocity(time_constant=2.0, noise_intensity=3.0)
    dt = 0.7
    b = 1.0 / m.time_constant
    A = np.zeros((4, 4))
    A[0, 2] = A[1, 3] = 1.0
    A[2, 2] = A[3, 3] = -b
    G = np.zeros((4, 4))
    G[2, 2] = G[3, 3] = m.noise_intensity
    # Van Loan: expm of [[-A, G], [0, A^T]] dt gives F and Q
    M = expm(np.block([[-A, G], [np.zeros((4, 4)), A.T]]) * dt)
    F = M[4:, 4:].T
    Q = F @ M[:4, 4:]
    np.testing.assert_allclose(m.transition(dt), F, atol=1e-12)
    np.testing.assert_allclose(m.covariance(dt), Q, atol=1e-12)


def test_damped_velocity_tends_to_constant_velocity():
    m = DampedVelocity(time_constant=1e7, noise_intensity=2.0)
    cv = ConstantVelocity(noise_intensity=2.0)
    np.testing.assert_allclose(m.transition(0.5), cv.transition(0.5), atol=1e-7)
    np.testing.assert_allclose(m.covariance(0.5), cv.covariance(0.5), rtol=1e-5, atol=1e-7)


def test_damped_velocity_bad_input():
    with pytest.raises(ValueError, match=r"^time_constant must be a number > 0, got 0.0$"):
        DampedVelocity(time_constant=0.0)
    with pytest.raises(ValueError, match="dt must be a finite number >= 0"):
        DampedVelocity().transition(-1.0)
