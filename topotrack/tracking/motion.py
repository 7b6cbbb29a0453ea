"""Nearly-constant-velocity motion model on the ground plane.

The state is :math:`x = (p_x, p_y, v_x, v_y)` in metres and metres per second,
in the local east-north frame of the scenario.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from topotrack._validation import ParameterError, check_positive, check_real

__all__ = ["ConstantVelocity"]


def check_dt(dt):
    """A time step in seconds: finite and >= 0 (shared by the motion models)."""
    return check_real(dt, "dt", minimum=0.0)


def finite_noise(Q, dt, q):
    """``Q`` if every entry is finite; else the step is too long for a covariance to exist in
    floating point (the position variance :math:`q\\,\\Delta t^3 / 3` is beyond the largest
    float), and ``dt`` is refused with the longest step that has one."""
    if np.isfinite(Q).all():
        return Q
    longest = (3.0 / q) ** (1.0 / 3.0) * sys.float_info.max ** (1.0 / 3.0)
    raise ParameterError(
        f"dt must be short enough for a finite process noise covariance (q dt^3 / 3 at most the "
        f"largest float: dt <= {0.999 * longest:.3g} s at noise_intensity={q!r}), got {dt!r}"
    )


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
        self.noise_intensity = check_positive(noise_intensity, "noise_intensity")

    def transition(self, dt):
        """The transition matrix :math:`F` (4, 4) for a step of ``dt`` seconds."""
        dt = check_dt(dt)
        F = np.eye(4)
        F[0, 2] = F[1, 3] = dt
        return F

    def covariance(self, dt):
        """The process noise covariance :math:`Q` (4, 4) for a step of ``dt`` seconds.

        A step so long that :math:`q\\,\\Delta t^3 / 3` exceeds the largest float (about
        :math:`10^{103}` s at :math:`q = 1`) has no covariance in floating point and is
        refused, naming the longest step that has one.
        """
        dt = check_dt(dt)
        q = self.noise_intensity
        return finite_noise(cv_noise(q, dt), dt, q)


def cv_noise(q, dt):
    """The constant-velocity :math:`Q` (4, 4); ``inf`` entries only where the true ones exceed
    the largest float (:func:`finite_noise` then refuses the step)."""
    try:
        pp, pv = q * dt**3 / 3.0, q * dt**2 / 2.0
    except OverflowError:  # dt**3 beyond the largest float: q first, below
        pp = pv = math.inf
    if not math.isfinite(pp):  # q dt^3 may still be a float when dt^3 is not
        pp, pv = q / 3.0 * dt * dt * dt, q / 2.0 * dt * dt
    Q = np.zeros((4, 4))
    Q[0, 0] = Q[1, 1] = pp
    Q[0, 2] = Q[2, 0] = Q[1, 3] = Q[3, 1] = pv
    Q[2, 2] = Q[3, 3] = q * dt
    return Q


def power(x, k):
    """``x**k`` of a Python float, ``inf`` where it overflows (Python raises there)."""
    try:
        return x**k
    except OverflowError:
        return math.inf
