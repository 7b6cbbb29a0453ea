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
:meth:`TwoModeFilter.step` runs the four for one scan in one compiled pass over every track
and gated pair (:mod:`topotrack.tracking._scan`) when the models have a compiled form (the
shipped ones do), else through these NumPy methods; the results agree to rounding (tested).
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

from . import _kernels, _scan
from .contracts import MeasurementModel, ModeModel, MotionModel, check_part
from .detection import V_REF_CLOSED_FORM, ConstantDetection, SpeedDetectionModel
from .hypotheses import NodeBlock
from .srif import predict_batch_factored, predict_factors, update_nonlinear_batch
from .stopped import ModeStates, StoppedMode, collapse

__all__ = [
    "INITIAL_SPEED_SIGMA_RANGE",
    "Estimate",
    "Prediction",
    "ScanStep",
    "StoppedPrediction",
    "TrackStates",
    "TwoModeFilter",
    "birth_information",
    "covariances",
    "information_from_moments",
    "miss_posterior",
]


INITIAL_SPEED_SIGMA_RANGE = (1e-150, 1e150)
"""The range (m/s) of a new track's velocity spread :func:`birth_information` can start from:
its information :math:`1/\\sigma^2` must be a normal float (1e300 divided by zero)."""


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
    ``initial_speed_sigma`` (m/s) per axis, in :data:`INITIAL_SPEED_SIGMA_RANGE`.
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


@dataclass(frozen=True, eq=False)
class ScanStep:
    """One scan's pass of :meth:`TwoModeFilter.step` over ``k`` tracks.

    Attributes
    ----------
    block : NodeBlock
        The posteriors: rows ``0 .. k-1`` each track missed, then one row per gated pair.
    pairs : (p, 2) int array
        The gated (track, measurement row) pairs, by track and row.
    log_likelihood : (k + p,) array
        Per row, :math:`\\ln` of its data's likelihood under the prediction (detection
        probability, residual density and mode mixing included; a miss's is
        :math:`\\ln \\sum w (1 - P_D)`).
    p_stop : (k + p,) array
        Per row, :math:`P(\\text{stopped})` after the scan.
    """

    block: NodeBlock
    pairs: np.ndarray
    log_likelihood: np.ndarray
    p_stop: np.ndarray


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
        if self.negative_information and not (
                all(hasattr(sensor.detection, a) for a in ("p_max", "p_min", "v_ref"))
                and V_REF_CLOSED_FORM[0] <= sensor.detection.v_ref <= V_REF_CLOSED_FORM[1]):
            raise ParameterError(
                "negative_information needs a detection model whose P_D falls with speed "
                "(p_max, p_min, v_ref: a SpeedDetectionModel, v_ref in "
                f"[{V_REF_CLOSED_FORM[0]:g}, {V_REF_CLOSED_FORM[1]:g}]), got sensor.detection = "
                f"{sensor.detection!r}: with a constant P_D a miss says nothing of the state"
            )
        self.max_iterations = check_integer(max_iterations, "max_iterations", minimum=1)
        self.tolerance = check_real(tolerance, "tolerance", minimum=0.0, open_minimum=True)
        self._factors = {}  # dt -> the motion step's factors (scans come at few intervals)
        self._cache = {}  # the compiled pass's inputs that do not change between scans

    @property
    def compiled(self):
        """Whether :meth:`step` and :meth:`births` run compiled (see :mod:`._scan`).

        They do for the shipped models: a measurement model with ``compiled_model`` (the EO
        sensor on planar terrain, Cartesian, range-bearing), a
        :class:`~topotrack.tracking.SpeedDetectionModel` or
        :class:`~topotrack.tracking.ConstantDetection` (a ``v_ref`` in
        :data:`~topotrack.tracking.detection.V_REF_CLOSED_FORM`), no stopped mode or a
        :class:`~topotrack.tracking.StoppedMode`, and no negative information; otherwise
        they run the NumPy methods (the same numbers to rounding).
        """
        sensor = self.sensor
        det = sensor.detection
        return (callable(getattr(sensor, "compiled_model", None))
                and getattr(sensor, "ndim_measurement", None) == 2
                and (type(det) is ConstantDetection or (
                    type(det) is SpeedDetectionModel
                    and V_REF_CLOSED_FORM[0] <= det.v_ref <= V_REF_CLOSED_FORM[1]))
                and (self.stopped_mode is None or type(self.stopped_mode) is StoppedMode)
                and not self.negative_information)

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

    def step(self, states, dt, Z, t, threshold, *, since_seen=None):
        """One scan for ``k`` tracks: predict, gate, miss every track, update every gated pair.

        Returns a :class:`ScanStep`. ``states``, ``dt`` and ``since_seen`` as for
        :meth:`predict`; ``Z`` (m, d) the scan's measurements at time ``t``; ``threshold``
        the gate (:meth:`gate`).
        """
        spec = self.sensor.compiled_model(t) if self.compiled else None
        if spec is not None:
            return self._compiled_step(spec, states, dt, Z, threshold, since_seen)
        pred = self.predict(states, dt, since_seen=since_seen)
        pairs = (np.argwhere(self.gate(pred, Z, t, threshold)) if len(Z)
                 else np.empty((0, 2), int))
        miss = self.miss(pred)
        if not len(pairs):
            return ScanStep(NodeBlock(miss.R, miss.z, miss.mean, miss.cov, miss.modes), pairs,
                            miss.log_likelihood, miss.p_stop)
        upd = self.update(pred, pairs[:, 0], Z[pairs[:, 1]], t)
        modes = None
        if miss.modes is not None:
            modes = ModeStates(*(np.concatenate([a, b])
                                 for a, b in zip(miss.modes, upd.modes, strict=True)))
        block = NodeBlock(np.concatenate([miss.R, upd.R]), np.concatenate([miss.z, upd.z]),
                          np.concatenate([miss.mean, upd.mean]),
                          np.concatenate([miss.cov, covariances(upd.R)]), modes)
        return ScanStep(block, pairs, np.concatenate([miss.log_likelihood, upd.log_likelihood]),
                        np.concatenate([miss.p_stop, upd.p_stop]))

    def _noise(self):
        """``(L L^T, L^{-1}, sum log |L_ii|)`` of the sensor's noise factor (kept per factor)."""
        L = np.asarray(self.sensor.noise_cholesky, dtype=float)
        key = L.tobytes()
        got = self._cache.get(("noise", key))
        if got is None:
            got = self._cache[("noise", key)] = (
                L @ L.T, np.ascontiguousarray(np.linalg.inv(L)),
                float(np.sum(np.log(np.abs(np.diag(L))))))
        return got

    def _stop_numbers(self, det, detection_numbers):
        """The stopped mode's numbers and mean :math:`P_D` for the compiled pass (kept)."""
        stop = self.stopped_mode
        numbers = (stop.stop_time, stop.go_time, stop.speed_sigma, stop.position_noise,
                   stop.max_deceleration, stop.stop_speed)
        key = ("stop", numbers, detection_numbers)
        got = self._cache.get(key)
        if got is None:
            got = self._cache[key] = (np.array(numbers), stop.detection_probability(det))
        return got

    def _factor_stacks(self, dts):
        """``(dt_index, F^{-1} (S, 4, 4), R_w (S, 4, 4), has R_w (S,))`` of the steps ``dts``."""
        first = dts[0] if len(dts) else 0.0
        if len(dts) and np.all(dts == first):
            key = ("factors", float(first))
            got = self._cache.get(key)
            if got is None:
                f = self._motion_factors(float(first))
                got = self._cache[key] = (
                    np.ascontiguousarray(f[0][None], dtype=float),
                    (np.zeros((4, 4)) if f[1] is None else f[1])[None].copy(),
                    np.array([f[1] is not None]))
            return (np.zeros(len(dts), dtype=np.int64),) + got
        steps, dt_index = np.unique(dts, return_inverse=True)
        factors = [self._motion_factors(step) for step in steps]
        return (dt_index.astype(np.int64),
                np.ascontiguousarray(np.stack([f[0] for f in factors]), dtype=float),
                np.stack([np.zeros((4, 4)) if f[1] is None else f[1] for f in factors]),
                np.array([f[1] is not None for f in factors]))

    def _compiled_step(self, spec, states, dt, Z, threshold, since_seen):
        kind, params = spec
        dts = np.asarray(dt, dtype=float)
        dt_index, Finv, Rw, has_rw = self._factor_stacks(dts)
        det = self.sensor.detection
        if type(det) is ConstantDetection:
            p_min = p_max = det.probability
            v_ref = 1.0
        else:
            p_min, p_max, v_ref = det.p_min, det.p_max, det.v_ref
        stop = self.stopped_mode
        two = stop is not None
        k = len(states.R)
        if two:
            modes = states.modes
            mixing = modes is not None
            if modes is None:
                modes = (states.mean, states.cov, states.mean, states.cov)
            mm, mP, sm, sP = (np.ascontiguousarray(x, dtype=float) for x in modes)
            p_stop = np.asarray(states.p_stop, dtype=float)
            use_floor = states.seen_speed is not None
            seen = np.asarray(states.seen_speed if use_floor else np.zeros(k), dtype=float)
            since = np.asarray(since_seen if since_seen is not None else np.zeros(k), float)
            if use_floor and since_seen is None:
                raise ValueError("since_seen is needed with states.seen_speed, got None")
            stop_p, pd_s = self._stop_numbers(det, (p_min, p_max, v_ref))
        else:
            mm = mP = sm = sP = np.empty((0, 4, 4))
            mm = sm = np.empty((0, 4))
            mixing = use_floor = False
            p_stop = seen = since = np.zeros(k)
            stop_p, pd_s = np.zeros(6), 0.0
        LL, Linv, log_det_L = self._noise()
        out = _scan.scan_step(
            np.ascontiguousarray(states.R, dtype=float), np.ascontiguousarray(states.z, float),
            mm, mP, sm, sP, np.asarray(states.confirmed, dtype=bool), p_stop, seen, since,
            use_floor, dts, dt_index, Finv, Rw, has_rw,
            np.ascontiguousarray(Z, dtype=float).reshape(-1, 2), kind, params, LL, Linv,
            log_det_L, float(threshold), True, float(p_min), float(p_max), float(v_ref), two,
            mixing, stop_p, float(pd_s), self.max_iterations, self.tolerance,
        )  # fmt: skip
        R, z, mean, cov, ll, p, omm, omP, osm, osP, pairs = out
        modes = ModeStates(omm, omP, osm, osP) if two else None
        return ScanStep(NodeBlock(R, z, mean, cov, modes), pairs, ll, p)

    def births(self, Z, t, initial_speed_sigma):
        """``(R, z, x0, cov)`` of new tracks started by measurements ``Z`` (m, d) at ``t``.

        :func:`birth_information` (compiled for the shipped measurement models), with the
        covariances.
        """
        spec = self.sensor.compiled_model(t) if self.compiled else None
        if spec is None or not len(Z):
            R, z, x0 = birth_information(self.sensor, Z, t, initial_speed_sigma)
            return R, z, x0, covariances(R) if len(Z) else np.empty((0, 4, 4))
        kind, params = spec
        Z = np.ascontiguousarray(Z, dtype=float)
        if kind == _scan.EO and np.any(Z[:, 1] >= 0):
            raise ValueError(f"measurement elevation must be < 0 (looking down), got {Z!r}")
        _, Linv, _ = self._noise()
        return _scan.births(Z, kind, params, float(params[-1]) if kind == _scan.EO else 0.0,
                            Linv, float(initial_speed_sigma))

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
