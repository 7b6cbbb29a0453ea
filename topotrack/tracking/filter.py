r"""The batched two-mode (moving / stopped) SRIF step: one filter for the tracker and the training.

Every track state is an information pair :math:`(R, z)` (:mod:`~topotrack.tracking.srif`)
with its mean and, with a stopped mode, :math:`\mu = P(\text{stopped})`. One step of
:math:`k` tracks over :math:`\Delta t_i` seconds is

1. :meth:`TwoModeFilter.predict` of a :class:`TrackStates` batch: with a stopped mode, first
   the IMM mixing of the two modes' own posteriors (:attr:`Estimate.modes`, a
   :class:`~topotrack.tracking.stopped.ModeStates`) into each mode's start; then the moving
   mode by the motion model (the square-root
   time update, factored once per distinct :math:`\Delta t`), its detection probability
   :math:`P_D` (at the predicted speed for a confirmed single-mode track, else the mean of
   :math:`P_D` over the predicted velocity law), and with a stopped mode its prediction,
   its prior :math:`\mu^-` and its mean :math:`P_D`
   (:class:`~topotrack.tracking.stopped.StoppedMode`); tentative tracks stay moving;
2. :meth:`TwoModeFilter.gate`: which measurements each track's modes gate;
3. :meth:`TwoModeFilter.update`: the Gauss-Newton update of each (track, measurement)
   pair in both modes as one stacked problem, the log-likelihood
   :math:`\ln \sum_{\text{mode}} w\, P_D\, \mathcal N(\nu; 0, S)`, each mode's posterior
   (kept for the next mixing) and their moment-matched merge, the track's one estimate
   (:func:`~topotrack.tracking.stopped.collapse`);
4. :meth:`TwoModeFilter.miss`: the same for a missed detection, :math:`\ln \sum w (1 - P_D)`
   (with ``negative_information`` the moving mode's state is updated on the miss too:
   :func:`miss_posterior`).

The measurement model is any :class:`~topotrack.tracking.contracts.MeasurementModel`
(measurement function, Jacobian, residual, noise factor, detection model), the motion any
:class:`~topotrack.tracking.contracts.MotionModel`, the second mode any
:class:`~topotrack.tracking.contracts.ModeModel`; the filter checks them when it is built.
:class:`~topotrack.tracking.mht.MultipleHypothesisTracker` calls it for every distinct
track node of a scan (:mod:`~topotrack.tracking.expansion`), and the behavior models'
training (:mod:`topotrack.experiments.behavior_training`) for every training path with the
association known, so the classifiers learn from the estimates the tracker makes.
:func:`birth_information` starts a track from one measurement, for both.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from topotrack._validation import ParameterError, check_bool, check_integer, check_real

from . import _kernels
from .contracts import MeasurementModel, ModeModel, MotionModel, check_part
from .srif import predict_batch_factored, predict_factors, update_nonlinear_batch
from .stopped import ModeStates, collapse

__all__ = [
    "Estimate",
    "Prediction",
    "StoppedPrediction",
    "TrackStates",
    "TwoModeFilter",
    "birth_information",
    "covariances",
    "information_from_moments",
    "miss_posterior",
]


def covariances(R):
    """Covariances :math:`R^{-1} R^{-T}` (k, n, n) of upper-triangular factors ``R`` (k, n, n)."""
    Rinv = _kernels.inv_upper(np.ascontiguousarray(R))
    return Rinv @ np.swapaxes(Rinv, 1, 2)


def information_from_moments(mean, cov):
    """``(R, z)`` with :math:`R^T R = P^{-1}`, :math:`z = R x`, batched (k, n) and (k, n, n)."""
    return _kernels.information_from_moments(np.ascontiguousarray(mean, dtype=float),
                                             np.ascontiguousarray(cov, dtype=float))


def birth_information(sensor, Z, t, initial_speed_sigma):
    """``(R, z, x0)`` of new tracks started by measurements ``Z`` (m, d) at time ``t``.

    The position is the measurement back-projected to the ground (``sensor.back_project``)
    with the information of one measurement, :math:`J^T (L L^T)^{-1} J` with :math:`J` the
    position columns of the sensor's Jacobian there; the velocity is zero with
    ``initial_speed_sigma`` (m/s) per axis.
    """
    xy = sensor.back_project(Z, t)
    x0 = np.column_stack([xy, np.zeros((len(Z), 2))])
    A = np.linalg.solve(sensor.noise_cholesky, sensor.jacobian(x0, t)[:, :, :2])
    info = np.zeros((len(Z), 4, 4))
    info[:, :2, :2] = np.swapaxes(A, 1, 2) @ A
    info[:, 2, 2] = info[:, 3, 3] = 1.0 / initial_speed_sigma**2
    R = np.swapaxes(np.linalg.cholesky(info), 1, 2)
    return R, np.einsum("kij,kj->ki", R, x0), x0


def miss_posterior(mean, cov, detection):
    r"""Moment-matched state after a missed detection under speed-dependent :math:`P_D`.

    With :math:`P_D(v) = P_{\max} - (P_{\max} - P_{\min}) e^{-|v|^2/v_0^2}` and the
    predicted state :math:`\mathcal N(\bar x, P)`, the posterior after a miss is exactly

    .. math::

        p(x \mid \text{miss}) \propto (1 - P_{\max})\,\mathcal N(x; \bar x, P)
          + (P_{\max} - P_{\min})\, e^{-|v|^2/v_0^2}\,\mathcal N(x; \bar x, P),

    whose second component is the Kalman update of :math:`\bar x` on the
    pseudo-measurement :math:`v = 0` with noise :math:`(v_0^2/2) I`, of weight
    :math:`(P_{\max} - P_{\min})\,\mathbb E[e^{-|v|^2/v_0^2}]`; the mixture is
    moment-matched to one Gaussian. Batched over the leading axis of ``mean`` (k, 4)
    and ``cov`` (k, 4, 4); returns ``(R, z, mean, cov)`` of the posterior.
    """
    p_max, p_min, v0 = detection.p_max, detection.p_min, detection.v_ref
    mu, Svv = mean[:, 2:], cov[:, 2:, 2:]
    S = Svv + (v0**2 / 2.0) * np.eye(2)
    Sinv = np.linalg.inv(S)
    # E[exp(-|v|^2 / v0^2)] under N(mu, Svv)
    quad = np.einsum("ki,kij,kj->k", mu, Sinv, mu) / 2.0
    kernel = np.exp(-quad) / np.sqrt(np.linalg.det(2.0 * S / v0**2))
    w_stop = (p_max - p_min) * kernel
    b = w_stop / ((1.0 - p_max) + w_stop)  # weight of the "slow" component
    K = cov[:, :, 2:] @ Sinv  # (k, 4, 2): update on the pseudo-measurement v = 0
    m2 = mean - np.einsum("kij,kj->ki", K, mu)
    P2 = cov - K @ cov[:, 2:, :]
    d = m2 - mean
    new_mean = mean + b[:, None] * d
    a = 1.0 - b
    new_cov = a[:, None, None] * cov + b[:, None, None] * P2 \
        + (a * b)[:, None, None] * d[:, :, None] * d[:, None, :]
    new_cov = (new_cov + np.swapaxes(new_cov, 1, 2)) / 2.0
    R, z = information_from_moments(new_mean, new_cov)
    return R, z, new_mean, new_cov


class TrackStates(NamedTuple):
    """The posteriors of ``k`` tracks, stacked: what :meth:`TwoModeFilter.predict` starts from.

    Attributes
    ----------
    R, z : (k, 4, 4), (k, 4) arrays
        Information pairs (:mod:`~topotrack.tracking.srif`).
    confirmed : (k,) bool array
        Confirmed tracks (only they may be stopped).
    mean, cov : (k, 4), (k, 4, 4) arrays or None
        The posteriors' moments; needed with a stopped mode only.
    p_stop : (k,) array or None
        :math:`P(\\text{stopped})`; needed with a stopped mode only.
    seen_speed : (k,) array or None
        Each track's (moving-mode) speed estimate at its last detection, m/s: a car last
        seen fast cannot be standing yet (:meth:`~topotrack.tracking.stopped.StoppedMode.prior`).
    modes : ModeStates or None
        The mode-conditioned posteriors (:attr:`Estimate.modes`); without them both modes
        start from ``mean, cov`` (a track's first step).
    """

    R: np.ndarray
    z: np.ndarray
    confirmed: np.ndarray
    mean: np.ndarray | None = None
    cov: np.ndarray | None = None
    p_stop: np.ndarray | None = None
    seen_speed: np.ndarray | None = None
    modes: ModeStates | None = None


@dataclass(frozen=True, eq=False)
class StoppedPrediction:
    """The stopped mode's side of a :class:`Prediction` of ``k`` tracks.

    Attributes
    ----------
    R, z, mean, cov : (k, 4, 4), (k, 4), (k, 4), (k, 4, 4) arrays
        Its prediction, as information pairs and moments.
    prior : (k,) array
        :math:`\\mu^-`, the prior probability of the stopped mode (0 for tentative tracks).
    ln_prior, ln_moving : (k,) arrays
        :math:`\\ln \\mu^-` and :math:`\\ln(1 - \\mu^-)`.
    p_detect : float
        The stopped mode's mean :math:`P_D`.
    """

    R: np.ndarray
    z: np.ndarray
    mean: np.ndarray
    cov: np.ndarray
    prior: np.ndarray
    ln_prior: np.ndarray
    ln_moving: np.ndarray
    p_detect: float


@dataclass(frozen=True, eq=False)
class Prediction:
    """Predicted states of ``k`` tracks (:meth:`TwoModeFilter.predict`).

    Attributes
    ----------
    R, z : (k, 4, 4), (k, 4) arrays
        The moving mode's information pairs.
    mean, cov : (k, 4), (k, 4, 4) arrays
        Its moments.
    ln_pd, ln_miss : (k,) arrays
        :math:`\\ln P_D` and :math:`\\ln(1 - P_D)` of the moving mode.
    confirmed : (k,) bool array
    stopped : StoppedPrediction or None
        The stopped mode's prediction (with a stopped mode).
    """

    R: np.ndarray
    z: np.ndarray
    mean: np.ndarray
    cov: np.ndarray
    ln_pd: np.ndarray
    ln_miss: np.ndarray
    confirmed: np.ndarray
    stopped: StoppedPrediction | None = None

    def __len__(self):
        return len(self.R)


@dataclass(frozen=True, eq=False)
class Estimate:
    """Posterior states after :meth:`TwoModeFilter.update` or :meth:`TwoModeFilter.miss`.

    Attributes
    ----------
    R, z, mean : (k, 4, 4), (k, 4), (k, 4) arrays
    cov : (k, 4, 4) array or None
        Known for misses (the moments are at hand); ``None`` after updates.
    log_likelihood : (k,) array
        :math:`\\ln` of the data's likelihood under the prediction: detection
        probability, residual density and mode mixing included.
    p_stop : (k,) array
        :math:`P(\\text{stopped})` after the step (0 without a stopped mode).
    modes : ModeStates or None
        With a stopped mode, the mode-conditioned posteriors, (k, 4) and (k, 4, 4) each,
        which the next :meth:`TwoModeFilter.predict` mixes (IMM); ``R, z, mean`` are their
        moment-matched merge. ``None`` without a stopped mode.
    """

    R: np.ndarray
    z: np.ndarray
    mean: np.ndarray
    cov: np.ndarray | None
    log_likelihood: np.ndarray
    p_stop: np.ndarray
    modes: ModeStates | None = None


class TwoModeFilter:
    """The batched SRIF step of every track, with an optional stopped mode (see the module).

    Parameters
    ----------
    sensor : MeasurementModel
        Measurement function, Jacobian, residual, noise factor and detection model
        (:class:`~topotrack.tracking.contracts.MeasurementModel`).
    motion : MotionModel
        The moving mode's motion model (``transition(dt)``, ``covariance(dt)``), e.g.
        :class:`~topotrack.tracking.ConstantVelocity` or
        :class:`~topotrack.tracking.DampedVelocity`.
    stopped_mode : ModeModel, optional
        The second mode (:class:`~topotrack.tracking.StoppedMode`); ``None`` for one mode.
    negative_information : bool, default=False
        Update the moving mode's state on a miss (:func:`miss_posterior`); needs a
        detection model whose :math:`P_D` falls with speed (``p_max``, ``p_min``,
        ``v_ref``: :class:`~topotrack.tracking.SpeedDetectionModel`).
    max_iterations : int, default=5
        Gauss-Newton iterations of a measurement update.
    tolerance : float, default=1e-6
        Gauss-Newton stops once a step is below ``tolerance * (1 + |x|)``.
    """

    def __init__(self, *, sensor, motion, stopped_mode=None, negative_information=False,
                 max_iterations=5, tolerance=1e-6):
        self.sensor = check_part(sensor, MeasurementModel, "sensor")
        self.motion = check_part(motion, MotionModel, "motion")
        self.stopped_mode = None if stopped_mode is None else check_part(
            stopped_mode, ModeModel, "stopped_mode")
        self.negative_information = check_bool(negative_information, "negative_information")
        if self.negative_information and not all(
                hasattr(sensor.detection, a) for a in ("p_max", "p_min", "v_ref")):
            raise ParameterError(
                "negative_information needs a detection model whose P_D falls with speed "
                "(p_max, p_min, v_ref: a SpeedDetectionModel), got sensor.detection = "
                f"{sensor.detection!r}: with a constant P_D a miss says nothing of the state"
            )
        self.max_iterations = check_integer(max_iterations, "max_iterations", minimum=1)
        self.tolerance = check_real(tolerance, "tolerance", minimum=0.0, open_minimum=True)
        self._factors = {}  # dt -> the motion step's factors (scans come at few intervals)

    def __repr__(self):
        return (f"TwoModeFilter(sensor={self.sensor!r}, motion={self.motion!r}, stopped_mode="
                f"{self.stopped_mode!r}, max_iterations={self.max_iterations})")

    def _motion_factors(self, dt):
        factors = self._factors.get(dt)
        if factors is None:
            factors = self._factors[dt] = predict_factors(
                self.motion.transition(dt), self.motion.covariance(dt)
            )
        return factors

    def predict(self, states, dt, *, since_seen=None):
        """Predict ``k`` tracks ``dt`` seconds ahead; returns a :class:`Prediction`.

        Parameters
        ----------
        states : TrackStates
            The posteriors (with a stopped mode their moments and ``p_stop`` too).
        dt : (k,) array
            Seconds from each posterior to the predicted time.
        since_seen : (k,) array, optional
            Seconds from each track's last detection to the predicted time; with
            ``states.seen_speed`` it bounds how soon a car last seen fast can stand
            (:meth:`~topotrack.tracking.stopped.StoppedMode.prior`).
        """
        R, z = states.R, states.z
        dts = np.asarray(dt, dtype=float)
        confirmed = np.asarray(states.confirmed, dtype=bool)
        stop = self.stopped_mode
        if stop is not None:
            mean, cov, modes = states.mean, states.cov, states.modes
            if mean is None or cov is None or states.p_stop is None:
                raise ValueError("states.mean, cov and p_stop are needed with a stopped mode, "
                                 "got None")
            xm0, Pm0, xs0, Ps0 = (mean, cov, mean, cov) if modes is None else modes
            p_ms, p_sm = stop.transitions(dts, seen_speed=states.seen_speed,
                                          since_seen=since_seen)
            mu0 = np.where(confirmed, np.asarray(states.p_stop, dtype=float), 0.0)
            mu = np.where(confirmed, mu0 * (1.0 - p_sm) + (1.0 - mu0) * p_ms, 0.0)
            # IMM mixing: each mode starts from the mixture of the mode-conditioned
            # posteriors weighted by P(previous mode | this mode)
            w_move = mu0 * p_sm / (1.0 - mu)
            with np.errstate(divide="ignore", invalid="ignore"):
                w_stop = np.where(mu > 0, mu0 * (1.0 - p_sm) / mu, 0.0)
            mixed = np.flatnonzero(mu0 > 0) if modes is not None else np.empty(0, int)
            if mixed.size:  # the moving mode's mixed start replaces the merged posterior
                xmix, Pmix = collapse(w_move[mixed], xs0[mixed], Ps0[mixed], xm0[mixed],
                                      Pm0[mixed], check=False)
                R, z = np.array(R, dtype=float), np.array(z, dtype=float)
                R[mixed], z[mixed] = information_from_moments(xmix, Pmix)
            xs, Ps = stop.predict(*collapse(w_stop, xs0, Ps0, xm0, Pm0, check=False), dts)
        Rb = np.empty((len(R), 4, 4))
        zb = np.empty((len(R), 4))
        for step in np.unique(dts):
            sel = np.flatnonzero(dts == step)
            Rb[sel], zb[sel] = predict_batch_factored(R[sel], z[sel], *self._motion_factors(step))
        Rinv = _kernels.inv_upper(Rb)
        P = Rinv @ np.swapaxes(Rinv, 1, 2)
        xbar = np.einsum("kij,kj->ki", Rinv, zb)
        detection = self.sensor.detection
        pd = np.where(
            confirmed & (stop is None),
            detection.pd(np.hypot(xbar[:, 2], xbar[:, 3])),
            detection.expected(xbar[:, 2:], P[:, 2:, 2:]),
        )
        stopped = None
        if stop is not None:
            Rs, zs = information_from_moments(xs, Ps)
            with np.errstate(divide="ignore"):
                ln_mu, ln_mv = np.log(mu), np.log1p(-mu)
            stopped = StoppedPrediction(R=Rs, z=zs, mean=xs, cov=Ps, prior=mu, ln_prior=ln_mu,
                                        ln_moving=ln_mv,
                                        p_detect=stop.detection_probability(detection))
        return Prediction(R=Rb, z=zb, mean=xbar, cov=P, ln_pd=np.log(pd), ln_miss=np.log1p(-pd),
                          confirmed=confirmed, stopped=stopped)

    def gate(self, prediction, Z, t, threshold):
        """(k, m) bool: the measurements ``Z`` (m, d) within ``threshold`` of either mode.

        The test is :math:`\\nu^T S^{-1} \\nu \\le` ``threshold``, with the stopped mode's
        gate counting for confirmed tracks only.
        """
        p, k = prediction, len(prediction)
        if p.stopped is None:
            return self._gated(p.mean, p.cov, Z, t, threshold)
        xs, Ps = p.stopped.mean, p.stopped.cov
        both = self._gated(np.concatenate([p.mean, xs]), np.concatenate([p.cov, Ps]), Z, t,
                           threshold)  # both modes' gates in one stacked call
        return both[:k] | (both[k:] & p.confirmed[:, None])

    def _gated(self, mean, cov, Z, t, threshold):
        sensor = self.sensor
        L = sensor.noise_cholesky
        H = sensor.jacobian(mean, t)
        S = H @ cov @ np.swapaxes(H, 1, 2) + L @ L.T
        nu = sensor.residual(Z[None, :, :], sensor.measure(mean, t)[:, None, :])
        d2 = np.einsum("kmi,kij,kmj->km", nu, np.linalg.inv(S), nu)
        return d2 <= threshold

    def _update(self, R, z, Z, t):
        sensor = self.sensor
        Rp, zp, xp, ll, _ = update_nonlinear_batch(
            R, z,
            lambda x: sensor.measure(x, t),
            lambda x: sensor.jacobian(x, t),
            Z, sensor.noise_cholesky,
            residual=sensor.residual,
            max_iterations=self.max_iterations,
            tolerance=self.tolerance,
        )  # fmt: skip
        return Rp, zp, xp, ll

    def update(self, prediction, tracks, Z, t):
        """Update tracks ``tracks`` (n,) of ``prediction`` with measurements ``Z`` (n, d).

        A track may appear in several pairs (one per gated measurement). Returns an
        :class:`Estimate` per pair.
        """
        p = prediction
        k = np.asarray(tracks, dtype=int)
        p_upd = np.zeros(len(k))
        stopped = p.stopped
        two = np.flatnonzero(stopped.prior[k] > 0) if stopped is not None else np.empty(0, int)
        # the moving-mode updates of all pairs and the stopped-mode updates of the
        # pairs whose track may be stopped, as one stacked Gauss-Newton problem
        ks = k[two]
        if len(two):
            Rp, zp, xp, ll = self._update(np.concatenate([p.R[k], stopped.R[ks]]),
                                          np.concatenate([p.z[k], stopped.z[ks]]),
                                          np.concatenate([Z, Z[two]]), t)
        else:
            Rp, zp, xp, ll = self._update(p.R[k], p.z[k], Z, t)
        Rq, xq, lq = Rp[len(k):], xp[len(k):], ll[len(k):]
        Rp, zp, xp = Rp[: len(k)], zp[: len(k)], xp[: len(k)]
        ll = ll[: len(k)] + p.ln_pd[k]
        modes = None
        if stopped is not None:  # the moving mode's posterior; the stopped one where it may be
            Pp = covariances(Rp)
            modes = ModeStates(xp.copy(), Pp, xp.copy(), Pp.copy())
        if len(two):  # pairs of tracks that may be stopped: merge both modes
            lw_s = stopped.ln_prior[ks] + np.log(stopped.p_detect) + lq
            lw_m = stopped.ln_moving[ks] + ll[two]
            ll[two] = np.logaddexp(lw_s, lw_m)
            p_upd[two] = w = np.exp(lw_s - ll[two])
            Pq = covariances(Rq)
            modes.stopped_mean[two], modes.stopped_cov[two] = xq, Pq
            xm2, Pm2 = collapse(w, xq, Pq, xp[two], Pp[two], check=False)
            Rp[two], zp[two] = information_from_moments(xm2, Pm2)
            xp[two] = xm2
        return Estimate(R=Rp, z=zp, mean=xp, cov=None, log_likelihood=ll, p_stop=p_upd,
                        modes=modes)

    def miss(self, prediction):
        """Every track of ``prediction`` missed; returns an :class:`Estimate` per track."""
        p = prediction
        if self.negative_information:
            Rm, zm, xm, Pm = miss_posterior(p.mean, p.cov, self.sensor.detection)
        else:
            Rm, zm, xm, Pm = p.R, p.z, p.mean, p.cov
        ln_miss = p.ln_miss
        p_miss = np.zeros(len(p))
        modes = None
        if p.stopped is not None:
            st = p.stopped
            lw_s, lw_m = st.ln_prior + np.log1p(-st.p_detect), st.ln_moving + ln_miss
            ln_miss = np.logaddexp(lw_s, lw_m)
            p_miss = np.exp(lw_s - ln_miss)
            modes = ModeStates(xm, Pm, st.mean, st.cov)
            xm, Pm = collapse(p_miss, st.mean, st.cov, xm, Pm, check=False)
            Rm, zm = information_from_moments(xm, Pm)
        return Estimate(R=Rm, z=zm, mean=xm, cov=Pm, log_likelihood=ln_miss, p_stop=p_miss,
                        modes=modes)
