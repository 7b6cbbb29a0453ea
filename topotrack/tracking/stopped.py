r"""A stopped-vehicle mode for the MHT: two interacting motion modes per track (IMM).

A car waiting at a red light does not move, and it is almost never detected
(:class:`~topotrack.tracking.SpeedDetectionModel`). Under a single motion
model such as :class:`~topotrack.tracking.damped.DampedVelocity` a waiting
track's position uncertainty grows like a random walk of speed
:math:`\sqrt{q\tau/2}` (5.5 m/s per axis at its defaults): after a few seconds
it is wider than the gap to the car in the next lane, and at green either
track takes either car. With a stopped mode the tracker can believe the car
is parked, and then its position stays known.

Each confirmed track carries :math:`\mu = P(\text{stopped})`. Per scan, after
:math:`\Delta t` seconds,

.. math::

    \mu^- = \mu\,(1 - \pi_{sm}) + (1 - \mu)\,\pi_{ms}, \qquad
    \pi_{ms} = 1 - e^{-\Delta t / T_{\text{stop}}}, \quad
    \pi_{sm} = 1 - e^{-\Delta t / T_{\text{go}}},

with :math:`T_{\text{stop}}` (``stop_time``) the mean time a car drives
before it stops and :math:`T_{\text{go}}` (``go_time``) the mean wait. A car cannot stop
at once, though: one last seen at speed :math:`v_s` (its estimate at its last detection,
:math:`\tau_s` seconds ago) moves at least at :math:`v_{\min} = \max(0, v_s - a_{\max}\tau_s)`
with :math:`a_{\max}` (``max_deceleration``) the hardest braking, so the stopping probability
is :math:`\pi_{ms}\, e^{-v_{\min}^2 / v_0^2}` (:math:`v_0` = ``stop_speed``): missed
detections of a fast car do not park its track (without this a cruising track that misses
a few frames, which the stopped mode explains far better than the moving one, falls into the
stopped mode and loses its car). The
moving mode predicts with the tracker's motion model; the stopped mode keeps
the position (variance grows by ``position_noise`` :math:`\times \Delta t`) and
sets the velocity to :math:`\mathcal N(0, \sigma_s^2 I)` (``speed_sigma``).
Each mode is updated (or missed) with its own prediction and its own
:math:`P_D` (for the stopped mode :math:`\mathbb E[P_D]` under its velocity
law, about :math:`P_{\min}`); the mode weights are :math:`\mu^-` times the
mode's likelihood and the track's score change is the log of their sum.

Each track keeps both modes' own posteriors (the interacting multiple model, IMM;
Bar-Shalom, Li and Kirubarajan 2001, sec. 11.6.6): before a prediction, each mode starts
from the mixture of the two posteriors weighted by the probability of the previous mode
given this one, moment-matched (:func:`collapse`): the moving mode from the stopped one
with weight :math:`\mu\,\pi_{sm} / (1 - \mu^-)`, the stopped mode from the stopped one
with weight :math:`\mu (1 - \pi_{sm}) / \mu^-`. The track's one Gaussian (its output,
gate-free quantities, the smoother's input) is the moment-matched merge of the two
posteriors. **Measured against** merging the two modes into one Gaussian every scan
(generalized pseudo-Bayes of order 1, which this module did before): a launching car's
moving-mode velocity was pulled to zero by the merge, so at green a track that missed
its car twice fell back into the stopped mode while the car drove off, and the other
car's track took it (``python benchmarks/intersection_failures.py --seeds 200
--sigmas 5e-5 1e-4 --trackers kinematic``, seeds 5000-5199: wrong in 2 and 10 of 200
trials at 50 and 100 microradians with GPB1, 0 and 4 with IMM). Tentative tracks stay in
the moving mode (:math:`\mu = 0`), so a track born on a false alarm cannot hide as a
parked car.

The paper does not describe how its tracker handles stopped vehicles (it
says its SRIF has "position, velocity and acceleration states"); this is our
choice.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from topotrack._validation import ParameterError, check_array, check_bool, check_positive

__all__ = ["ModeStates", "StoppedMode", "collapse"]


class ModeStates(NamedTuple):
    """The two modes' own posteriors of tracks (the IMM's state), which the next prediction mixes.

    Batched, (k, 4) means and (k, 4, 4) covariances (:attr:`Estimate.modes
    <topotrack.tracking.filter.Estimate>`), or one track's, (4,) and (4, 4)
    (:attr:`TrackNode.modes <topotrack.tracking.hypotheses.TrackNode>`).

    Attributes
    ----------
    moving_mean, moving_cov : arrays
        The moving mode's posterior.
    stopped_mean, stopped_cov : arrays
        The stopped mode's posterior.
    """

    moving_mean: np.ndarray
    moving_cov: np.ndarray
    stopped_mean: np.ndarray
    stopped_cov: np.ndarray

    def take(self, index):
        """The posteriors of tracks ``index`` (an int for one track, an index array for many)."""
        return ModeStates(*(m[index] for m in self))


class StoppedMode:
    r"""Parameters of the stopped mode (see the module).

    Parameters
    ----------
    stop_time : float, default=20.0
        :math:`T_{\text{stop}}`, seconds.
    go_time : float, default=20.0
        :math:`T_{\text{go}}`, seconds.
    speed_sigma : float, default=0.2
        :math:`\sigma_s`, m/s per axis, the velocity spread of a stopped car.
    position_noise : float, default=0.01
        m^2/s, the growth of a stopped car's position variance per axis.
    max_deceleration : float, default=8.0
        :math:`a_{\max}`, m/s^2: the hardest braking a car of the scene does.
    stop_speed : float, default=2.0
        :math:`v_0`, m/s: the speed scale below which a car may be standing.

    Examples
    --------
    >>> mode = StoppedMode(stop_time=10.0, go_time=10.0)
    >>> [round(float(p), 4) for p in mode.switch(1.0)]
    [0.0952, 0.0952]
    >>> mean, cov = mode.predict(np.array([[1.0, 2.0, 3.0, 4.0]]), np.eye(4)[None], 2.0)
    >>> mean.tolist(), np.diag(cov[0]).tolist()
    ([[1.0, 2.0, 0.0, 0.0]], [1.02, 1.02, 0.04000000000000001, 0.04000000000000001])
    """

    def __init__(self, *, stop_time=20.0, go_time=20.0, speed_sigma=0.2, position_noise=0.01,
                 max_deceleration=8.0, stop_speed=2.0):
        self.stop_time = check_positive(stop_time, "stop_time")
        self.go_time = check_positive(go_time, "go_time")
        self.speed_sigma = check_positive(speed_sigma, "speed_sigma")
        if not np.isfinite(self.speed_sigma * self.speed_sigma):
            raise ParameterError(f"speed_sigma must have a finite square (the stopped mode's "
                                 f"velocity variance), at most 1e154 m/s, got {speed_sigma!r}")
        self.position_noise = check_positive(position_noise, "position_noise")
        self.max_deceleration = check_positive(max_deceleration, "max_deceleration")
        self.stop_speed = check_positive(stop_speed, "stop_speed")

    def switch(self, dt):
        """``(pi_ms, pi_sm)``: probabilities of stopping and of leaving within ``dt`` (>= 0) s."""
        dt = check_array(dt, "dt", minimum=0.0)
        return -np.expm1(-dt / self.stop_time), -np.expm1(-dt / self.go_time)

    def prior(self, p_stop, dt, *, seen_speed=None, since_seen=None):
        r""":math:`\mu^-`: P(stopped) ``dt`` seconds after P(stopped) = ``p_stop``.

        With ``seen_speed`` (m/s, the speed estimate at the last detection) and
        ``since_seen`` (seconds from it to the predicted time), the stopping probability
        is damped by :math:`e^{-v_{\min}^2 / v_0^2}` (see the module); without them it is
        :math:`\pi_{ms}`.
        """
        p_stop = check_array(p_stop, "p_stop", minimum=0.0, maximum=1.0)
        p_ms, p_sm = self.transitions(dt, seen_speed=seen_speed, since_seen=since_seen)
        return p_stop * (1.0 - p_sm) + (1.0 - p_stop) * p_ms

    def transitions(self, dt, *, seen_speed=None, since_seen=None):
        r"""``(pi_ms, pi_sm)`` over ``dt`` seconds, the stopping one damped by the speed floor.

        :meth:`switch` with :math:`\pi_{ms}` times :math:`e^{-v_{\min}^2 / v_0^2}` when
        ``seen_speed`` and ``since_seen`` are given (see :meth:`prior`).
        """
        p_ms, p_sm = self.switch(dt)
        if seen_speed is not None:
            v_min = np.maximum(0.0, np.asarray(seen_speed, dtype=float)
                               - self.max_deceleration * np.asarray(since_seen, dtype=float))
            p_ms = p_ms * np.exp(-np.square(v_min / self.stop_speed))
        return p_ms, p_sm

    def detection_probability(self, detection):
        r"""A stopped car's mean :math:`P_D` under its velocity law :math:`N(0, \sigma_s^2 I)`.

        ``detection`` is a detection model with an ``expected(velocity_mean,
        velocity_covariance)`` method (:class:`~topotrack.tracking.SpeedDetectionModel`).
        """
        if not callable(getattr(detection, "expected", None)):
            raise ParameterError(
                f"detection must be a detection model with an expected(velocity_mean, "
                f"velocity_covariance) method, got {type(detection).__name__} {detection!r}"
            )
        return float(detection.expected(np.zeros(2), self.speed_sigma**2 * np.eye(2)))

    def __repr__(self):
        return (f"StoppedMode(stop_time={self.stop_time:g}, go_time={self.go_time:g}, "
                f"speed_sigma={self.speed_sigma:g}, position_noise={self.position_noise:g}, "
                f"max_deceleration={self.max_deceleration:g}, stop_speed={self.stop_speed:g})")

    def predict(self, mean, cov, dt):
        """Stopped-mode prediction of states ``mean`` (k, 4), ``cov`` (k, 4, 4) over ``dt`` (k,).

        ``dt`` (seconds, finite, >= 0) is one number or one per state.
        """
        dt = check_array(dt, "dt", minimum=0.0)
        dt = np.broadcast_to(dt, (len(mean),))
        m = np.array(mean, dtype=float)
        m[:, 2:] = 0.0
        P = np.zeros_like(np.asarray(cov, dtype=float))
        P[:, :2, :2] = cov[:, :2, :2] + (self.position_noise * dt)[:, None, None] * np.eye(2)
        P[:, 2:, 2:] = self.speed_sigma**2 * np.eye(2)
        return m, P


def collapse(weight, mean_a, cov_a, mean_b, cov_b, *, check=True):
    r"""Moment-matched Gaussian of the mixture :math:`w\,\mathcal N_a + (1 - w)\,\mathcal N_b`.

    Batched: ``weight`` (k,) in [0, 1], means (k, n), covariances (k, n, n), all finite.
    ``check=False`` skips those checks, for the filter's own batched steps, whose arguments
    it computed itself (they ran on every scan of every track: 6 % of a trial).

    Examples
    --------
    >>> m, P = collapse(np.array([0.5]), np.zeros((1, 1)), np.eye(1)[None],
    ...                 np.full((1, 1), 2.0), np.eye(1)[None])
    >>> float(m[0, 0]), float(P[0, 0, 0])
    (1.0, 2.0)
    """
    if check_bool(check, "check"):
        w = check_array(weight, "weight", ndim=1, minimum=0.0, maximum=1.0)
        mean_a = check_array(mean_a, "mean_a", ndim=2)
        if mean_a.shape[0] != w.size:
            raise ParameterError(f"mean_a must have one row per weight ({w.size}), got shape "
                                 f"{mean_a.shape}")  # fmt: skip
        mean_b = check_array(mean_b, "mean_b", shape=mean_a.shape)
        cov_a = check_array(cov_a, "cov_a", shape=mean_a.shape + mean_a.shape[1:])
        cov_b = check_array(cov_b, "cov_b", shape=cov_a.shape)
    else:
        w = np.asarray(weight, dtype=float)
    d = mean_a - mean_b
    mean = mean_b + w[:, None] * d
    cov = w[:, None, None] * cov_a + (1.0 - w)[:, None, None] * cov_b \
        + (w * (1.0 - w))[:, None, None] * d[:, :, None] * d[:, None, :]
    return mean, (cov + np.swapaxes(cov, 1, 2)) / 2.0
