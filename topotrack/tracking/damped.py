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

from topotrack._validation import check_positive

from .motion import check_dt, cv_noise, finite_noise, power

__all__ = ["DampedVelocity"]

_CLOSED_FORM = (1e-90, 1e90)
"""The range of :math:`\\beta = 1/\\tau` in which the closed form's :math:`\\beta^3` is a
normal float; outside it the same matrices are computed from :math:`\\tau` and
:math:`\\Delta t` (no power of :math:`\\beta`), and inside it nothing changes."""

_CV_LIMIT = 2.0**-60
"""Below this :math:`\\beta\\Delta t` the damping moves no entry by half an ulp: the matrices
are the constant-velocity ones exactly."""


class DampedVelocity:
    r"""Nearly-constant-velocity motion whose velocity relaxes to 0 (see the module).

    Parameters
    ----------
    time_constant : float, default=3.0
        :math:`\tau`, seconds, > 0; ``inf`` is the constant-velocity model itself (so is,
        to the last bit, any :math:`\tau` with :math:`\Delta t / \tau < 2^{-60}`). A very
        short one gives its limit as well: the velocity forgotten within the step,
        :math:`F \to \begin{pmatrix} 1 & \tau \\ 0 & 0 \end{pmatrix}` per axis and
        :math:`Q \to q\,\mathrm{diag}(\tau^2 \Delta t, \tau / 2)` (the stationary spread).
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
    >>> from topotrack.tracking import ConstantVelocity
    >>> bool((DampedVelocity(time_constant=1e300, noise_intensity=1.0).covariance(0.5)
    ...       == ConstantVelocity(noise_intensity=1.0).covariance(0.5)).all())
    True
    """

    ndim = 4

    def __init__(self, *, time_constant=3.0, noise_intensity=20.0):
        self.time_constant = check_positive(time_constant, "time_constant", allow_inf=True)
        self.noise_intensity = check_positive(noise_intensity, "noise_intensity")

    def transition(self, dt):
        """The transition matrix :math:`F` (4, 4) for a step of ``dt`` seconds."""
        dt = check_dt(dt)
        tau = self.time_constant
        b = 1.0 / tau
        F = np.eye(4)
        if _closed_form(b, dt):
            a = np.exp(-b * dt)
            F[0, 2] = F[1, 3] = -np.expm1(-b * dt) / b
            F[2, 2] = F[3, 3] = a
            return F
        x = dt / tau  # inf for a tau so short that 1 / tau is not a float
        if x <= _CV_LIMIT:
            F[0, 2] = F[1, 3] = dt
            return F
        one_a = -np.expm1(-x)
        F[0, 2] = F[1, 3] = tau * one_a if x >= 1.0 else dt * (one_a / x)
        F[2, 2] = F[3, 3] = np.exp(-x)
        return F

    def covariance(self, dt):
        """The process noise covariance :math:`Q` (4, 4) for a step of ``dt`` seconds.

        A step whose :math:`Q` is beyond the largest float is refused, as by
        :meth:`ConstantVelocity.covariance <topotrack.tracking.ConstantVelocity.covariance>`.
        """
        dt = check_dt(dt)
        b = 1.0 / self.time_constant
        q = self.noise_intensity
        x = b * dt
        if not _closed_form(b, dt):
            return finite_noise(_scaled_noise(q, self.time_constant, dt), dt, q)
        with np.errstate(over="ignore"):  # an entry beyond the largest float: refused below
            one_a = -np.expm1(-b * dt)  # 1 - a, accurate for small steps
            one_a2 = -np.expm1(-2.0 * b * dt)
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
        return finite_noise(Q, dt, q)


def _closed_form(b, dt):
    """Whether the closed form in :math:`\\beta` is exact to rounding: :math:`\\beta` within
    :data:`_CLOSED_FORM`, :math:`\\beta\\Delta t` (unless :math:`\\Delta t = 0`) neither
    below it nor near overflow."""
    lo, hi = _CLOSED_FORM
    return lo <= b <= hi and (dt == 0.0 or lo <= b * dt <= hi**3)


def _scaled_noise(q, tau, dt):
    r""":math:`Q` from :math:`\tau` and :math:`\Delta t` (no power of :math:`\beta`), for a
    :math:`\tau` outside the closed form's range: the constant-velocity :math:`Q` below
    :data:`_CV_LIMIT`, the series in :math:`x = \Delta t / \tau` below :math:`10^{-3}`, else
    the closed form multiplied out, :math:`q\tau^2(\Delta t - \tau(2(1 - a) - (1 - a^2)/2))`,
    :math:`q(\tau(1 - a))^2/2`, :math:`q\tau(1 - a^2)/2`."""
    x = dt / tau
    if x <= _CV_LIMIT:
        return cv_noise(q, dt)
    with np.errstate(over="ignore"):  # an entry beyond the largest float is refused after
        return _scaled_entries(q, tau, dt, x)


def _scaled_entries(q, tau, dt, x):
    one_a, one_a2 = -np.expm1(-x), -np.expm1(-2.0 * x)
    if x < 1e-3:
        pp = q * power(dt, 3) * (1.0 / 3.0 - x / 4.0 + 7.0 * x**2 / 60.0)
        pv = q * power(dt, 2) / 2.0 * (one_a / x) ** 2
        vv = q * dt * (one_a2 / (2.0 * x))
    else:
        f_tau = dt - tau * (2.0 * one_a - one_a2 / 2.0) if x >= 1.0 else \
            tau * (x - 2.0 * one_a + one_a2 / 2.0)
        pp = q * tau * (tau * f_tau)
        pv = q * (tau * one_a) * (tau * one_a) / 2.0
        vv = q * tau * one_a2 / 2.0
    Q = np.zeros((4, 4))
    for i in range(2):
        Q[i, i] = pp
        Q[i, i + 2] = Q[i + 2, i] = pv
        Q[i + 2, i + 2] = vv
    return Q
