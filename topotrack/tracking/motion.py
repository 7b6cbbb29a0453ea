"""Nearly-constant-velocity motion model on the ground plane.

The state is :math:`x = (p_x, p_y, v_x, v_y)` in metres and metres per second,
in the local east-north frame of the scenario.
"""

from __future__ import annotations

import numpy as np

__all__ = ["ConstantVelocity"]


def check_dt(dt):
    """A time step in seconds: finite and >= 0 (shared by the motion models)."""
    dt = float(dt)
    if not np.isfinite(dt) or dt < 0:
        raise ValueError(f"dt must be a finite number >= 0, got {dt!r}")
    return dt


class ConstantVelocity:
    r"""Nearly-constant-velocity model driven by white-noise acceleration.

    Continuous-time white acceleration of power spectral density :math:`q`
    (``noise_intensity``, m^2 s^-3) on each axis gives, over a step
    :math:`\Delta t`,

    .. math::

        x_{k+1} = F x_k + w_k, \quad
        F = \begin{pmatrix} I_2 & \Delta t\, I_2 \\ 0 & I_2 \end{pmatrix}, \quad
        w_k \sim \mathcal N(0, Q), \quad
        Q = q \begin{pmatrix} \tfrac{\Delta t^3}{3} I_2 & \tfrac{\Delta t^2}{2} I_2 \\
                              \tfrac{\Delta t^2}{2} I_2 & \Delta t\, I_2 \end{pmatrix}.

    The paper ("The Tracker") only says the SRIF estimates position and velocity;
    this is the standard model of Bar-Shalom, Li and Kirubarajan (2001), sec. 6.2.

    Parameters
    ----------
    noise_intensity : float, default=1.0
        :math:`q`, the acceleration noise intensity, strictly positive.

    Examples
    --------
    >>> model = ConstantVelocity(noise_intensity=2.0)
    >>> model.transition(0.5) @ [0.0, 0.0, 2.0, -4.0]
    array([ 1., -2.,  2., -4.])
    >>> float(model.covariance(1.0)[2, 2])
    2.0
    """

    ndim = 4

    def __init__(self, *, noise_intensity=1.0):
        q = float(noise_intensity)
        if not np.isfinite(q) or q <= 0:
            raise ValueError(
                f"noise_intensity must be a finite number > 0, got {noise_intensity!r}"
            )
        self.noise_intensity = q

    def transition(self, dt):
        """The transition matrix :math:`F` (4, 4) for a step of ``dt`` seconds."""
        dt = check_dt(dt)
        F = np.eye(4)
        F[0, 2] = F[1, 3] = dt
        return F

    def covariance(self, dt):
        """The process noise covariance :math:`Q` (4, 4) for a step of ``dt`` seconds."""
        dt = check_dt(dt)
        q = self.noise_intensity
        Q = np.zeros((4, 4))
        Q[0, 0] = Q[1, 1] = q * dt**3 / 3.0
        Q[0, 2] = Q[2, 0] = Q[1, 3] = Q[3, 1] = q * dt**2 / 2.0
        Q[2, 2] = Q[3, 3] = q * dt
        return Q
