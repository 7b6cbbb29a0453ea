r"""Damped-velocity (integrated Ornstein-Uhlenbeck) motion for vehicles that stop.

Each velocity component is an Ornstein-Uhlenbeck process that relaxes to 0
with time constant :math:`\tau` (``time_constant``), driven by white
acceleration noise of power spectral density :math:`q` (``noise_intensity``);
position integrates it (Bar-Shalom, Li and Kirubarajan 2001, sec. 8.2, Singer's
model one order down). With :math:`\beta = 1/\tau`, :math:`a = e^{-\beta \Delta t}`,
per axis

.. math::

    F = \begin{pmatrix} 1 & (1 - a)/\beta \\ 0 & a \end{pmatrix}, \qquad
    Q = q \begin{pmatrix}
        \frac{1}{\beta^2}\left(\Delta t - \frac{2(1 - a)}{\beta} + \frac{1 - a^2}{2\beta}\right)
        & \frac{(1 - a)^2}{2\beta^2} \\
        \frac{(1 - a)^2}{2\beta^2} & \frac{1 - a^2}{2\beta}
    \end{pmatrix},

the exact discretization of :math:`\dot v = -\beta v + w`; the state is
:math:`(p_x, p_y, v_x, v_y)` as for
:class:`~topotrack.tracking.ConstantVelocity`, which it becomes as
:math:`\tau \to \infty`.

Why: detections thin out as a car brakes (:math:`P_D` falls with speed), so a
constant-velocity track never sees its car stop and coasts on at its last
estimated speed, where :math:`P_D` is high and every miss is costly; it is
deleted within seconds, and both cars are re-acquired by new tracks after
green, so no tracker can carry an identity through the light. Under this model
an unobserved velocity decays to 0, so a track that loses its car while
braking slows down with it, misses become cheap (:math:`P_D` of a slow track is
small) and the track waits at the line. The paper does not say which motion
model its SRIF uses ("position, velocity and acceleration states").
"""

from __future__ import annotations

import numpy as np

from .motion import check_dt

__all__ = ["DampedVelocity"]


class DampedVelocity:
    r"""Nearly-constant-velocity motion whose velocity relaxes to 0 (see the module).

    Parameters
    ----------
    time_constant : float, default=3.0
        :math:`\tau`, seconds.
    noise_intensity : float, default=20.0
        :math:`q`, m^2 s^-3; the stationary speed spread per axis is
        :math:`\sqrt{q\tau/2}` (about 5.5 m/s at the defaults).

    Examples
    --------
    >>> m = DampedVelocity(time_constant=2.0, noise_intensity=1.0)
    >>> np.round(m.transition(2.0) @ [0.0, 0.0, 10.0, 0.0], 3)
    array([12.642,  0.   ,  3.679,  0.   ])
    >>> round(float(m.covariance(1e3)[2, 2]), 6)  # the stationary variance q tau / 2
    1.0
    """

    ndim = 4

    def __init__(self, *, time_constant=3.0, noise_intensity=20.0):
        for name, v in (("time_constant", time_constant), ("noise_intensity", noise_intensity)):
            if isinstance(v, bool) or not np.isfinite(float(v)) or float(v) <= 0:
                raise ValueError(f"{name} must be a finite number > 0, got {v!r}")
        self.time_constant = float(time_constant)
        self.noise_intensity = float(noise_intensity)

    def transition(self, dt):
        """The transition matrix :math:`F` (4, 4) for a step of ``dt`` seconds."""
        dt = check_dt(dt)
        b = 1.0 / self.time_constant
        a = np.exp(-b * dt)
        F = np.eye(4)
        F[0, 2] = F[1, 3] = -np.expm1(-b * dt) / b
        F[2, 2] = F[3, 3] = a
        return F

    def covariance(self, dt):
        """The process noise covariance :math:`Q` (4, 4) for a step of ``dt`` seconds."""
        dt = check_dt(dt)
        b = 1.0 / self.time_constant
        q = self.noise_intensity
        one_a = -np.expm1(-b * dt)  # 1 - a, accurate for small steps
        one_a2 = -np.expm1(-2.0 * b * dt)
        x = b * dt
        if x < 1e-3:  # x - 2(1 - e^-x) + (1 - e^-2x)/2 cancels: its series
            f = x**3 / 3.0 - x**4 / 4.0 + 7.0 * x**5 / 60.0
        else:
            f = x - 2.0 * one_a + one_a2 / 2.0
        pp = q * f / b**3
        pv = q * one_a**2 / (2.0 * b**2)
        vv = q * one_a2 / (2.0 * b)
        Q = np.zeros((4, 4))
        for i in range(2):
            Q[i, i] = pp
            Q[i, i + 2] = Q[i + 2, i] = pv
            Q[i + 2, i + 2] = vv
        return Q
