r"""Detection models: the probability that a sensor detects a target, as a function of its speed.

Every measurement model (:mod:`~topotrack.tracking.contracts`) carries one as ``detection``;
the tracker asks it for :math:`P_D` of a track whose velocity it knows as a Gaussian
(:meth:`expected`), and the scan simulator for :math:`P_D` at a true speed (:meth:`pd`).

* :class:`SpeedDetectionModel`: motion detection that fails on slow and stopped vehicles
  (the paper's airborne EO setting);
* :class:`ConstantDetection`: the same :math:`P_D` at every speed (a radar, a camera with an
  appearance detector, most trackers' default).
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import ParameterError, check_array, check_real, check_spd

__all__ = ["ConstantDetection", "SpeedDetectionModel"]

V_REF_CLOSED_FORM = (1e-150, 1e150)
"""The range of :math:`v_0` in which :meth:`SpeedDetectionModel.expected`'s closed form has
normal floats (:math:`v_0^2` among them); outside it the same expectation is computed from the
covariances' eigenvalues without :math:`v_0^2`, and inside it nothing changes (the filter's
compiled pass, which has the closed form only, is used inside it)."""


def _check_velocity_law(velocity_mean, velocity_covariance):
    mu = check_array(velocity_mean, "velocity_mean")
    S = check_spd(velocity_covariance, "velocity_covariance", semidefinite=True, size=2)
    if mu.shape[-1:] != (2,) or mu.shape[:-1] != S.shape[:-2]:
        raise ParameterError(
            f"velocity_mean must have shape {S.shape[:-2] + (2,)} for a velocity_covariance "
            f"of shape {S.shape}, got shape {mu.shape}"
        )
    return mu, S


class SpeedDetectionModel:
    r"""Probability of detection as a function of ground speed.

    Motion detection fails on slow and stopped vehicles (paper, "Tracker
    Numerical Examples"); the paper does not give the function, so we use

    .. math::

        P_D(v) = P_{\min} + (P_{\max} - P_{\min})\left(1 - e^{-v^2/v_0^2}\right),

    near :math:`P_{\min}` at standstill and near :math:`P_{\max}` above
    :math:`2 v_0`. A tracker knows the velocity only as a Gaussian
    :math:`\mathcal N(\mu, \Sigma)`; :meth:`expected` returns the exact mean of
    :math:`P_D` under it,

    .. math::

        \mathbb E[e^{-|v|^2/v_0^2}] = \det(I + 2\Sigma/v_0^2)^{-1/2}
        \exp\!\left(-\mu^T (v_0^2 I + 2\Sigma)^{-1} \mu\right),

    which tends to :math:`P_D(|\mu|)` as :math:`\Sigma \to 0`. An extreme :math:`v_0`
    gives its limit: :math:`P_{\min}` at every speed as :math:`v_0 \to \infty` (the car
    must go faster than any speed to be seen well), and as :math:`v_0 \to 0`
    :math:`P_{\max}` except where the velocity is surely 0.

    Parameters
    ----------
    p_max : float, default=0.95
    p_min : float, default=0.02
        Strictly positive so a missed detection of a stopped car costs little
        but an update never has :math:`\ln 0`.
    v_ref : float, default=2.0
        :math:`v_0`, metres per second.

    Examples
    --------
    >>> m = SpeedDetectionModel(p_max=0.9, p_min=0.1, v_ref=2.0)
    >>> float(m.pd(0.0)), round(float(m.pd(10.0)), 6)
    (0.1, 0.9)
    >>> float(m.expected([0.0, 0.0], np.zeros((2, 2))))
    0.1
    """

    def __init__(self, *, p_max=0.95, p_min=0.02, v_ref=2.0):
        self.p_max = check_real(p_max, "p_max", minimum=0.0, open_minimum=True)
        self.p_min = check_real(p_min, "p_min", minimum=0.0, open_minimum=True)
        self.v_ref = check_real(v_ref, "v_ref", minimum=0.0, open_minimum=True)
        if not self.p_min <= self.p_max < 1.0:
            raise ValueError(
                f"need 0 < p_min <= p_max < 1, got p_min={p_min!r}, p_max={p_max!r}"
            )

    def __repr__(self):
        return (f"SpeedDetectionModel(p_max={self.p_max:g}, p_min={self.p_min:g}, "
                f"v_ref={self.v_ref:g})")

    def pd(self, speed):
        """:math:`P_D(v)` for speeds ``speed`` (any shape, m/s >= 0; inf gives ``p_max``)."""
        v = check_array(speed, "speed", allow_inf=True, minimum=0.0)
        if not V_REF_CLOSED_FORM[0] <= self.v_ref:  # (v / v0)^2 overflows to inf: its limit
            with np.errstate(over="ignore"):
                return self.p_min + (self.p_max - self.p_min) * (
                    1.0 - np.exp(-((v / self.v_ref) ** 2)))
        return self.p_min + (self.p_max - self.p_min) * (1.0 - np.exp(-((v / self.v_ref) ** 2)))

    def expected(self, velocity_mean, velocity_covariance):
        r""":math:`\mathbb E[P_D(|v|)]`, :math:`v \sim \mathcal N(\mu, \Sigma)`, batched.

        ``velocity_mean`` (..., 2) and ``velocity_covariance`` (..., 2, 2), finite, the
        covariances symmetric positive semidefinite (anything else would make the
        expectation a number outside [0, 1]).
        """
        mu, S = _check_velocity_law(velocity_mean, velocity_covariance)
        if not V_REF_CLOSED_FORM[0] <= self.v_ref <= V_REF_CLOSED_FORM[1]:
            return self.p_min + (self.p_max - self.p_min) * (1.0 - _kernel_mean(mu, S,
                                                                                 self.v_ref))
        v2 = self.v_ref**2
        det = np.linalg.det(np.eye(2) + 2.0 * S / v2)
        sol = np.linalg.solve(v2 * np.eye(2) + 2.0 * S, mu[..., None])[..., 0]
        quad = np.sum(mu * sol, axis=-1)
        e = np.exp(-quad) / np.sqrt(det)
        return self.p_min + (self.p_max - self.p_min) * (1.0 - e)


def _kernel_mean(mu, S, v0):
    r""":math:`\mathbb E[e^{-|v|^2/v_0^2}]`, :math:`v \sim \mathcal N(\mu, \Sigma)`, for any
    :math:`v_0 > 0` (no :math:`v_0^2` is formed).

    With :math:`\Sigma = V \operatorname{diag}(\lambda) V^T` and :math:`w = V^T \mu`, the
    closed form is :math:`\prod_i (1 + 2\lambda_i/v_0^2)^{-1/2}
    \exp(-w_i^2 / (v_0^2 + 2\lambda_i))`; a factor with :math:`v_0^2 + 2\lambda_i = 0` (a
    velocity component surely :math:`w_i`) is 1 if :math:`w_i = 0`, else 0.
    """
    lam, V = np.linalg.eigh(S)
    lam = np.maximum(lam, 0.0)  # a semidefinite covariance's round-off
    w = np.einsum("...ji,...j->...i", V, mu)
    with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
        log_det = -0.5 * np.log1p(2.0 * lam / v0 / v0)
        den = v0 * v0 + 2.0 * lam
        quad = np.where(den > 0, w * w / np.where(den > 0, den, 1.0),
                        np.where(w == 0, 0.0, np.inf))
    return np.exp(np.sum(log_det - quad, axis=-1))


class ConstantDetection:
    r"""The same probability of detection :math:`P_D` at every speed.

    Parameters
    ----------
    probability : float, default=0.9
        :math:`P_D`, in (0, 1).

    Examples
    --------
    >>> d = ConstantDetection(probability=0.8)
    >>> d.pd([0.0, 30.0]).tolist(), float(d.expected([1.0, 2.0], np.eye(2)))
    ([0.8, 0.8], 0.8)
    """

    def __init__(self, *, probability=0.9):
        self.probability = check_real(probability, "probability", minimum=0.0, maximum=1.0,
                                      open_minimum=True, open_maximum=True)  # fmt: skip

    def __repr__(self):
        return f"ConstantDetection(probability={self.probability:g})"

    def pd(self, speed):
        """:math:`P_D` for speeds ``speed`` (any shape, m/s >= 0)."""
        v = check_array(speed, "speed", allow_inf=True, minimum=0.0)
        return np.full(v.shape, self.probability)

    def expected(self, velocity_mean, velocity_covariance):
        """:math:`P_D` for velocity laws ``velocity_mean`` (..., 2), ``velocity_covariance``."""
        mu, _ = _check_velocity_law(velocity_mean, velocity_covariance)
        return np.full(mu.shape[:-1], self.probability)
