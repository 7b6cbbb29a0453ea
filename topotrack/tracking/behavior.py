r"""The behavior score term: a recursive behavior classifier nested inside data association.

The paper ("The Improved Tracker") adds to each track's score the change in
log-likelihood ratio due to behavior data, "analogous to Equations
(likelihood) and (joint) for target type features", with behaviors
:math:`b \in \{\text{normal}, \text{speeder}\}` in place of target types and
updated "at a slower rate", over "an interval of time sufficient for the
behavior to be observed". Here:

* every ``update_interval`` seconds a track's speed over the last ``window``
  seconds is read from its own SRIF estimates,
  :math:`s_i = \lVert (\hat v_{x,i}, \hat v_{y,i}) \rVert` (never from truth);
* :math:`x` = its feature vector (the augmented 0-dim sublevel diagram, binned,
  or the mean and maximum speed for the ablation);
* :math:`\ell_b(x) = \tau \log p(x \mid b)` from the fitted classifier
  (:func:`~topotrack.models.class_log_likelihood`), tempered by :math:`\tau`
  (below);
* the LLR increment and the recursive behavior posterior (:class:`BehaviorTerm`).

The classifier is trained on what the tracker sees (:func:`training_speeds`):
the 1000 SUMO paths of :func:`~topotrack.datasets.load_behavior_dataset`,
observed by the same airborne sensor at the tracker's frame rate, filtered by
the same SRIF and motion model, cut into windows of the tracker's length (the
paper: "the estimate errors need to be taken into account when performing
machine learning"). :func:`fit_behavior_models` fits one model per feature
kind and window; they ship in ``data/behavior_model.npz`` with their
training parameters in the ``behavior_model`` section of
``data/manifest.json``, and ``python -m topotrack behavior-model
--regenerate`` rebuilds them (:func:`run_cli`).

**Tempering.** A classifier's :math:`\log p(x \mid b)` is over-confident
(the paper's logistic regression on raw bin counts gives log-losses of tens
of nats where it is wrong), and a tracker that takes it as a likelihood lets
one odd window overrule the kinematics. We standardize the features before
the SGD fit (folded back into the coefficients) and fit one temperature
:math:`\tau > 0` per model on held-out training paths (temperature scaling,
Guo et al. 2017: the :math:`\tau` minimizing the held-out log-loss of the
posterior :math:`\propto e^{\tau \log p(x \mid b)}`), so the tempered
posteriors are calibrated; the shipped models get :math:`\tau` of 0.5 to 0.9
(see the manifest). Windows that overlap (``window > update_interval``) share
samples, so their evidence is not independent; with ``overlap_discount``
(default) the term further multiplies by :math:`\min(1, \Delta_u / w)`,
counting each second of speed about once. The paper does not discuss either; both are our choices.
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.special import logsumexp

from .scoring import ScoreTerm

__all__ = [
    "FEATURE_KINDS",
    "MODEL_FILE",
    "MANIFEST_KEY",
    "REGENERATE_COMMAND",
    "BehaviorModel",
    "BehaviorModels",
    "BehaviorTerm",
    "add_cli_arguments",
    "fit_behavior_model",
    "fit_behavior_models",
    "load_behavior_models",
    "regenerate_behavior_models",
    "run_cli",
    "track_speeds",
    "training_speeds",
    "window_speeds",
]

FEATURE_KINDS = ("persistence", "summary")
MODEL_FILE = "behavior_model.npz"
MANIFEST_KEY = "behavior_model"
REGENERATE_COMMAND = "python -m topotrack behavior-model --regenerate"

DEFAULT_TRAINING = {
    "windows": [5.0, 10.0, 20.0],
    "features": list(FEATURE_KINDS),
    "sigma_angles": [5e-5, 1e-4, 2e-4, 3e-4, 4e-4, 6e-4, 8e-4, 1e-3],
    "frame_rate": 2.0,
    "burn_in": 10.0,
    "held_out_fraction": 0.3,
    "seed": 0,
    "r_v": 10,
    "r_h": 10,
    "logistic_alpha": 1e-3,
    "stopped_mode": True,
}
"""Training parameters of the shipped models (recorded in the manifest)."""


# ----------------------------------------------------------------- speeds
def track_speeds(states):
    """Speeds :math:`\\lVert(\\hat v_x, \\hat v_y)\\rVert` (m/s) of state estimates (..., 4).

    Examples
    --------
    >>> track_speeds(np.array([[0.0, 0.0, 3.0, 4.0], [1.0, 1.0, 0.0, 0.0]]))
    array([5., 0.])
    """
    s = np.asarray(states, dtype=float)
    if s.ndim < 1 or s.shape[-1] != 4:
        raise ValueError(f"states must have shape (..., 4), got {s.shape}")
    return np.hypot(s[..., 2], s[..., 3])


def window_speeds(times, states, *, window, n_samples):
    """The speed function of a track's last ``window`` seconds: ``n_samples`` values.

    Parameters
    ----------
    times : (w,) array
        The track's estimate times, increasing (as
        :meth:`~topotrack.tracking.TrackNode.history` returns them).
    states : (w, 4) array
    window : float
        Seconds; the history must span at least this.
    n_samples : int
        Samples a window holds at the model's frame rate
        (``round(window * frame_rate) + 1``); the last ones are used.

    Raises
    ------
    ValueError
        If the history is shorter than ``window`` or has fewer than
        ``n_samples`` estimates (another frame rate than the model's).

    Examples
    --------
    >>> t = np.arange(5) * 0.5
    >>> x = np.column_stack([t, 0 * t, 0 * t + 2.0, 0 * t])
    >>> window_speeds(t, x, window=2.0, n_samples=5)
    array([2., 2., 2., 2., 2.])
    >>> window_speeds(t, x, window=3.0, n_samples=7)
    Traceback (most recent call last):
    ...
    ValueError: window (3.0 s) must not be longer than the track history, which spans 2.0 s
    """
    times = np.asarray(times, dtype=float)
    states = np.asarray(states, dtype=float)
    if times.ndim != 1 or states.shape != (times.size, 4):
        raise ValueError(
            f"times (w,) and states (w, 4) must match, got {times.shape} and {states.shape}"
        )
    span = float(times[-1] - times[0]) if times.size else 0.0
    if span < window - 1e-6:
        raise ValueError(
            f"window ({window!r} s) must not be longer than the track history, "
            f"which spans {span!r} s"
        )
    if times.size < n_samples:
        raise ValueError(
            f"the track history has {times.size} estimates over {span!r} s, fewer than the "
            f"{n_samples} samples of the model's window: the tracker's frame rate does not "
            "match the model's"
        )
    return track_speeds(states[-n_samples:])


# ---------------------------------------------------------------- models
def _summary_features(speeds):
    return np.column_stack([speeds.mean(axis=1), speeds.max(axis=1)])


def _linear_model(coef, intercept):
    """A fitted two-class LogisticRegression with given parameters (no refit)."""
    from sklearn.linear_model import LogisticRegression

    clf = LogisticRegression()
    clf.coef_ = np.asarray(coef, dtype=float).reshape(1, -1)
    clf.intercept_ = np.asarray([float(intercept)])
    clf.classes_ = np.array([0, 1])
    clf.n_features_in_ = clf.coef_.shape[1]
    clf.n_iter_ = np.array([0])
    return clf


@dataclass(frozen=True, eq=False)
class BehaviorModel:
    r"""A fitted behavior classifier on speed windows, with its tempering.

    Features of a window of speeds :math:`s` (``n_samples`` values): for
    ``"persistence"`` the counts of its augmented 0-dim sublevel diagram in
    the :class:`~topotrack.features.BinnedDiagram` partition ``binning``;
    for ``"summary"`` (mean, max). The classifier is logistic,
    :math:`\log p(b = 1 \mid x) - \log p(b = 0 \mid x) = \langle\theta, x\rangle + c`
    (``coef``, ``intercept``); :meth:`log_likelihood` is
    :math:`\tau \log p(x \mid b)` up to a term constant in :math:`b`
    (:func:`~topotrack.models.class_log_likelihood` with the uniform training
    prior), :math:`\tau` = ``temperature``.

    Attributes
    ----------
    features : {"persistence", "summary"}
    window : float
        Seconds.
    frame_rate : float
        Frames per second of the training (and tracking) estimates.
    n_samples : int
        ``round(window * frame_rate) + 1``.
    coef : (n_features,) array
    intercept : float
    temperature : float
    binning : dict or None
        ``alpha0``, ``alpha1``, ``beta``, ``r_v``, ``r_h``, ``zero_row`` for
        ``"persistence"``.
    metrics : dict
        Held-out accuracy and log-losses (raw and tempered).
    """

    features: str
    window: float
    frame_rate: float
    n_samples: int
    coef: np.ndarray
    intercept: float
    temperature: float
    binning: dict | None = None
    metrics: dict = field(default_factory=dict)

    @property
    def key(self):
        """``"<features>_w<window>"``, e.g. ``"persistence_w10"``."""
        return f"{self.features}_w{self.window:g}"

    def _pipeline(self):
        from sklearn.pipeline import Pipeline

        cached = self.__dict__.get("_cached_pipeline")
        if cached is None:
            cached = Pipeline([("clf", _linear_model(self.coef, self.intercept))])
            self.__dict__["_cached_pipeline"] = cached
        return cached

    def _binner(self):
        from topotrack.features import BinnedDiagram

        cached = self.__dict__.get("_cached_binner")
        if cached is None:
            b = self.binning
            cached = BinnedDiagram(
                r_v=int(b["r_v"]), r_h=int(b["r_h"]), alpha0=float(b["alpha0"]),
                alpha1=float(b["alpha1"]), beta=float(b["beta"]), zero_row=bool(b["zero_row"]),
            ).fit([np.array([[0.0, 1.0]])])  # fmt: skip
            self.__dict__["_cached_binner"] = cached
        return cached

    def transform(self, speeds):
        """Feature vectors (n, n_features) of speed windows (n, ``n_samples``)."""
        s = np.asarray(speeds, dtype=float)
        if s.ndim == 1:
            s = s[None, :]
        if s.ndim != 2 or s.shape[1] != self.n_samples:
            raise ValueError(
                f"speeds must have shape (n, {self.n_samples}) for the {self.key} model "
                f"({self.window:g} s at {self.frame_rate:g} Hz), got {np.shape(speeds)}"
            )
        if not np.all(np.isfinite(s)):
            raise ValueError("speeds must be finite, got NaN or inf")
        if self.features == "summary":
            return _summary_features(s)
        from topotrack.persistence import sublevel_diagrams

        diagrams = sublevel_diagrams(s, augmented=True, essential="max")
        return self._binner().transform(diagrams).astype(float)

    def log_likelihood(self, speeds, *, tempered=True):
        """:math:`\\tau \\log p(x \\mid b)` (n, 2) for speed windows (n, ``n_samples``).

        Computed by :func:`~topotrack.models.class_log_likelihood` on the
        logistic model (uniform prior).
        """
        from topotrack.models import class_log_likelihood

        ll = class_log_likelihood(self._pipeline(), self.transform(speeds))
        return self.temperature * ll if tempered else ll

    def fast_log_likelihood(self, speeds):
        """:meth:`log_likelihood` (tempered) without scikit-learn's input checks, for the tracker.

        The same numbers (tested): :math:`\\log\\sigma(\\mp d) + \\log 2` with
        :math:`d = \\langle\\theta, x\\rangle + c`, times :math:`\\tau`.
        """
        d = self.transform(speeds) @ self.coef + self.intercept
        ll = np.column_stack([-np.logaddexp(0.0, d), -np.logaddexp(0.0, -d)]) + np.log(2.0)
        return self.temperature * ll

    def predict_proba(self, speeds, *, tempered=True):
        """Posterior :math:`p(b \\mid x)` (n, 2) under the uniform prior."""
        ll = self.log_likelihood(speeds, tempered=tempered)
        return np.exp(ll - logsumexp(ll, axis=1, keepdims=True))


def _fit_temperature(ll, y):
    """The :math:`\\tau` minimizing the mean log-loss of softmax(tau * ll) on (ll, y)."""
    from scipy.optimize import minimize_scalar

    d = ll[:, 1] - ll[:, 0]
    sign = np.where(y == 1, 1.0, -1.0)

    def loss(tau):
        return float(np.mean(np.logaddexp(0.0, -sign * tau * d)))

    res = minimize_scalar(loss, bounds=(1e-4, 10.0), method="bounded",
                          options={"xatol": 1e-6})  # fmt: skip
    return float(res.x), loss(1.0), float(res.fun)


def fit_behavior_model(speeds, y, train, *, features, window, frame_rate, seed=0, r_v=10,
                       r_h=10, logistic_alpha=1e-3):
    """Fit one :class:`BehaviorModel` on speed windows; temper it on the held-out ones.

    Parameters
    ----------
    speeds : (n, n_samples) array
    y : (n,) int array
        0 normal, 1 speeder.
    train : (n,) bool array
        Training rows; the others fit the temperature and give the metrics.
    features : {"persistence", "summary"}
    window, frame_rate : float
    seed : int, default=0
        The logistic regression's SGD seed.
    r_v, r_h : int, default=10
        Bins of the partition (``"persistence"``), learned from the training
        diagrams at :class:`~topotrack.features.BinnedDiagram`'s default quantiles.
    logistic_alpha : float, default=1e-3
        As in :func:`~topotrack.models.logistic_regression`.
    """
    from topotrack.features import BinnedDiagram
    from topotrack.models import logistic_regression
    from topotrack.persistence import sublevel_diagrams

    if features not in FEATURE_KINDS:
        raise ValueError(f"features must be one of {FEATURE_KINDS}, got {features!r}")
    speeds = np.asarray(speeds, dtype=float)
    y = np.asarray(y, dtype=int)
    train = np.asarray(train, dtype=bool)
    if speeds.ndim != 2 or y.shape != (len(speeds),) or train.shape != y.shape:
        raise ValueError(
            f"speeds (n, m), y (n,) and train (n,) must match, got {speeds.shape}, {y.shape}, "
            f"{train.shape}"
        )
    if train.all() or not train.any():
        raise ValueError("train must leave both training and held-out rows")
    binning = None
    if features == "persistence":
        diagrams = sublevel_diagrams(speeds, augmented=True, essential="max")
        binner = BinnedDiagram(r_v=r_v, r_h=r_h).fit([diagrams[i] for i in np.flatnonzero(train)])
        X = binner.transform(diagrams).astype(float)
        binning = {"alpha0": binner.alpha0_, "alpha1": binner.alpha1_, "beta": binner.beta_,
                   "r_v": int(r_v), "r_h": int(r_h), "zero_row": bool(binner.zero_row)}  # fmt: skip
    else:
        X = _summary_features(speeds)
    # standardize for SGD, then fold the scaling into the coefficients
    mu = X[train].mean(axis=0)
    sd = X[train].std(axis=0)
    sd[sd == 0] = 1.0
    clf = logistic_regression(seed=seed, alpha=logistic_alpha).fit((X[train] - mu) / sd, y[train])
    coef = clf.coef_[0] / sd
    intercept = float(clf.intercept_[0] - np.sum(clf.coef_[0] * mu / sd))
    n_samples = speeds.shape[1]
    model = BehaviorModel(features=features, window=float(window), frame_rate=float(frame_rate),
                          n_samples=n_samples, coef=coef, intercept=intercept, temperature=1.0,
                          binning=binning)  # fmt: skip
    held = ~train
    ll = model.log_likelihood(speeds[held], tempered=False)
    tau, raw_loss, tempered_loss = _fit_temperature(ll, y[held])
    acc = float(np.mean((ll[:, 1] > ll[:, 0]) == (y[held] == 1)))
    metrics = {"held_out_accuracy": acc, "held_out_log_loss_raw": raw_loss,
               "held_out_log_loss_tempered": tempered_loss, "n_train": int(train.sum()),
               "n_held_out": int(held.sum())}  # fmt: skip
    return BehaviorModel(features=features, window=float(window), frame_rate=float(frame_rate),
                         n_samples=n_samples, coef=coef, intercept=intercept, temperature=tau,
                         binning=binning, metrics=metrics)  # fmt: skip


class BehaviorModels:
    """The fitted models by feature kind and window, with their training parameters.

    Parameters
    ----------
    models : iterable of BehaviorModel
    params : dict
        Training parameters.
    """

    def __init__(self, models, params):
        self.models = {m.key: m for m in models}
        self.params = dict(params)

    def get(self, *, features="persistence", window=10.0):
        """The model for ``features`` and ``window`` seconds; ValueError if none was fitted."""
        key = f"{features}_w{float(window):g}"
        if key not in self.models:
            raise ValueError(
                f"no behavior model for features={features!r}, window={window!r} s; the "
                f"file holds {sorted(self.models)} (fit more with `{REGENERATE_COMMAND}`)"
            )
        return self.models[key]

    def to_arrays(self):
        """``{name: array}`` for :func:`~topotrack.datasets.write_npz`."""
        arrays, meta = {}, {"params": self.params, "models": {}}
        for key in sorted(self.models):
            m = self.models[key]
            arrays[f"{key}.coef"] = np.asarray(m.coef, dtype=np.float64)
            meta["models"][key] = {
                "features": m.features, "window": m.window, "frame_rate": m.frame_rate,
                "n_samples": m.n_samples, "intercept": m.intercept,
                "temperature": m.temperature, "binning": m.binning, "metrics": m.metrics,
            }  # fmt: skip
        arrays["meta"] = np.array(json.dumps(meta, sort_keys=True))
        return arrays

    @classmethod
    def from_arrays(cls, arrays):
        """Inverse of :meth:`to_arrays`."""
        try:
            meta = json.loads(str(np.asarray(arrays["meta"]).reshape(-1)[0]))
            models = [
                BehaviorModel(
                    features=d["features"], window=float(d["window"]),
                    frame_rate=float(d["frame_rate"]), n_samples=int(d["n_samples"]),
                    coef=np.asarray(arrays[f"{key}.coef"], dtype=float),
                    intercept=float(d["intercept"]), temperature=float(d["temperature"]),
                    binning=d["binning"], metrics=d["metrics"],
                )  # fmt: skip
                for key, d in sorted(meta["models"].items())
            ]
        except (KeyError, ValueError, TypeError) as err:
            raise ValueError(
                f"the behavior model file is not one written by BehaviorModels ({err!r}); "
                f"regenerate it with `{REGENERATE_COMMAND}`"
            ) from err
        return cls(models, meta["params"])


# ------------------------------------------------------------ training data
def _training_filter(xy, v_true, sensor, motion, rng, initial_speed_sigma=10.0,
                     max_iterations=5, stopped_mode=None):
    """SRIF estimates (N, K, 4) of N paths xy (N, K, 2) at the sensor's frame times from 0.

    Track start as in the MHT (back-projected first measurement, zero velocity
    with ``initial_speed_sigma``); each frame: predict, then update with the
    measurement if the car was detected (:math:`P_D` at its true speed). With
    ``stopped_mode`` each path carries the moving and the stopped mode and
    they are updated or missed and collapsed every frame exactly as a
    confirmed track of the MHT is (:mod:`topotrack.tracking.stopped`), so the
    classifiers learn from the estimates the tracker makes.
    """
    from .mht import _covariance, _to_information, birth_information
    from .srif import predict_batch, update_nonlinear_batch
    from .stopped import collapse

    N, K, _ = xy.shape
    dt = 1.0 / sensor.frame_rate
    L = sensor.noise_cholesky
    F, Q = motion.transition(dt), motion.covariance(dt)
    stop = stopped_mode
    if stop is not None:
        pd_s = stop.detection_probability(sensor.detection)
    mu = np.zeros(N)  # P(stopped)
    out = np.empty((N, K, 4))
    for k in range(K):
        t = k * dt
        z = sensor.measure_points(xy[:, k], t) + rng.standard_normal((N, 2)) @ L.T
        detected = rng.random(N) < sensor.detection.pd(v_true[:, k])
        if k == 0:
            R, zz, out[:, 0] = birth_information(sensor, z, t, initial_speed_sigma)
            continue
        sel = np.flatnonzero(detected)

        def update(R_, z_, t=t, sel=sel, y=z):
            return update_nonlinear_batch(
                R_[sel], z_[sel], lambda x: sensor.measure(x, t),
                lambda x: sensor.jacobian(x, t),
                sensor.residual(y[sel], 0.0 * y[sel]), L, residual=sensor.residual,
                max_iterations=max_iterations,
            )  # fmt: skip

        if stop is None:
            R, zz = predict_batch(R, zz, F, Q)
            if sel.size:
                Rp, zp, _, _, _ = update(R, zz)
                R[sel], zz[sel] = Rp, zp
        else:
            mean0 = np.linalg.solve(R, zz[:, :, None])[:, :, 0]
            xs, Ps = stop.predict(mean0, _covariance(R), dt)
            Rs, zs = _to_information(xs, Ps)
            R, zz = predict_batch(R, zz, F, Q)
            xm = np.linalg.solve(R, zz[:, :, None])[:, :, 0]
            Pm = _covariance(R)
            prior = stop.prior(mu, dt)
            pd_m = sensor.detection.expected(xm[:, 2:], Pm[:, 2:, 2:])
            lw_s = np.log(prior) + np.log1p(-pd_s)  # a miss, unless detected below
            lw_m = np.log1p(-prior) + np.log1p(-pd_m)
            if sel.size:
                Rp, _, xp, llm, _ = update(R, zz)
                Rq, _, xq, lls, _ = update(Rs, zs)
                lw_s[sel] = np.log(prior[sel]) + np.log(pd_s) + lls
                lw_m[sel] = np.log1p(-prior[sel]) + np.log(pd_m[sel]) + llm
                xs[sel], Ps[sel] = xq, _covariance(Rq)
                xm[sel], Pm[sel] = xp, _covariance(Rp)
            mu = np.exp(lw_s - np.logaddexp(lw_s, lw_m))
            mean, cov = collapse(mu, xs, Ps, xm, Pm)
            R, zz = _to_information(mean, cov)
        out[:, k] = np.linalg.solve(R, zz[:, :, None])[:, :, 0]
    return out


def training_speeds(*, windows, sigma_angles, frame_rate=2.0, burn_in=10.0, seed=0,
                    motion=None, detection=None, data=None, stopped_mode=True):
    """Estimated-speed windows of the SUMO paths as the tracker sees them.

    Each path of the behavior data set (360 s at 1 s) is cut into segments of
    ``burn_in + max(windows)`` seconds; each segment is moved so that its
    middle is at the scene centre (where the trials happen), linearly
    interpolated to ``frame_rate``, observed by the trials' airborne sensor
    (:func:`~topotrack.experiments.intersection.make_sensor`, no clutter,
    :math:`P_D` at the true speed) with an angle noise drawn from
    ``sigma_angles`` (the noise levels the tracker meets, one per segment,
    balanced), and filtered by the SRIF with ``motion`` (default the trials'
    :func:`~topotrack.experiments.intersection.default_motion`) with, if
    ``stopped_mode``, the trials' stopped mode
    (:func:`~topotrack.experiments.intersection.default_stopped_mode`), as the
    trials' tracker runs. The window of each length ends at the segment's end.

    Returns
    -------
    dict
        ``speeds`` {window: (n, round(window * frame_rate) + 1) array},
        ``target`` (n,), ``path`` (n,) path index, ``sigma_angle`` (n,).
    """
    from topotrack.datasets import load_behavior_dataset
    from topotrack.experiments.intersection import (
        default_motion,
        default_stopped_mode,
        make_sensor,
    )

    windows = [float(w) for w in windows]
    if not windows or min(windows) <= 0:
        raise ValueError(f"windows must be positive seconds, got {windows!r}")
    if burn_in < 0:
        raise ValueError(f"burn_in must be >= 0 seconds, got {burn_in!r}")
    data = load_behavior_dataset() if data is None else data
    motion = default_motion() if motion is None else motion
    stop = default_stopped_mode() if stopped_mode else None
    rng = np.random.default_rng(seed)
    times = np.asarray(data.times, dtype=float)
    seg_len = burn_in + max(windows)
    starts = np.arange(times[0], times[-1] - seg_len + 1e-9, seg_len)
    n_frames = int(round(seg_len * frame_rate)) + 1
    local = np.arange(n_frames) / frame_rate
    pos = np.asarray(data.positions, dtype=float)[:, :, :2]
    segs, owners = [], []
    for s0 in starts:
        tt = s0 + local
        xy = np.stack([
            np.stack([np.interp(tt, times, pos[p, :, c]) for c in range(2)], axis=-1)
            for p in range(pos.shape[0])
        ])  # fmt: skip
        segs.append(xy - xy[:, n_frames // 2][:, None, :])
        owners.append(np.arange(pos.shape[0]))
    xy = np.concatenate(segs)
    path = np.concatenate(owners)
    v_true = np.linalg.norm(np.gradient(xy, local, axis=1), axis=2)
    sig = np.asarray(sigma_angles, dtype=float)[rng.permutation(len(xy)) % len(sigma_angles)]
    est = np.empty(xy.shape[:2] + (4,))
    for s in np.unique(sig):
        sel = np.flatnonzero(sig == s)
        sensor = make_sensor(sigma_angle=float(s), frame_rate=frame_rate, clutter_rate=0.0,
                             detection=detection)  # fmt: skip
        est[sel] = _training_filter(xy[sel], v_true[sel], sensor, motion, rng,
                                    stopped_mode=stop)
    speeds = track_speeds(est)
    out = {}
    for w in windows:
        n = int(round(w * frame_rate)) + 1
        out[w] = speeds[:, -n:]
    return {"speeds": out, "target": np.asarray(data.target)[path], "path": path,
            "sigma_angle": sig}  # fmt: skip


def fit_behavior_models(*, progress=False, data=None, **params):
    """Fit every (features, window) model of the training parameters (see DEFAULT_TRAINING).

    Held-out rows are whole paths (``held_out_fraction`` of each class), so
    the temperature and the metrics come from paths the classifier never saw.
    """
    p = {**DEFAULT_TRAINING, **params}
    unknown = set(params) - set(DEFAULT_TRAINING)
    if unknown:
        raise ValueError(f"unknown training parameters {sorted(unknown)}; "
                         f"known: {sorted(DEFAULT_TRAINING)}")  # fmt: skip
    start = time.perf_counter()
    tr = training_speeds(windows=p["windows"], sigma_angles=p["sigma_angles"],
                         frame_rate=p["frame_rate"], burn_in=p["burn_in"], seed=p["seed"],
                         data=data, stopped_mode=p["stopped_mode"])  # fmt: skip
    rng = np.random.default_rng(p["seed"])
    n_paths = int(tr["path"].max()) + 1
    target_of_path = np.zeros(n_paths, dtype=int)
    target_of_path[tr["path"]] = tr["target"]
    held_paths = np.zeros(n_paths, dtype=bool)
    for c in (0, 1):
        idx = np.flatnonzero(target_of_path == c)
        k = int(round(p["held_out_fraction"] * idx.size))
        held_paths[rng.permutation(idx)[:k]] = True
    train = ~held_paths[tr["path"]]
    models = []
    for features in p["features"]:
        for w in p["windows"]:
            m = fit_behavior_model(tr["speeds"][float(w)], tr["target"], train,
                                   features=features, window=w, frame_rate=p["frame_rate"],
                                   seed=p["seed"], r_v=p["r_v"], r_h=p["r_h"],
                                   logistic_alpha=p["logistic_alpha"])  # fmt: skip
            models.append(m)
            if progress:
                print(f"{m.key}: held-out accuracy {m.metrics['held_out_accuracy']:.3f}, "
                      f"log-loss {m.metrics['held_out_log_loss_raw']:.3f} -> "
                      f"{m.metrics['held_out_log_loss_tempered']:.3f} nats at temperature "
                      f"{m.temperature:.3f}", file=sys.stderr)  # fmt: skip
    if progress:
        print(f"fitted in {time.perf_counter() - start:.1f} s", file=sys.stderr)
    return BehaviorModels(models, p)


# --------------------------------------------------------------- storage
def regenerate_behavior_models(data_dir=None, *, progress=False, **params):
    """Fit the models, write ``<data_dir>/behavior_model.npz`` and its manifest section.

    Returns the :class:`BehaviorModels`.
    """
    from topotrack import datasets

    models = fit_behavior_models(progress=progress, **params)
    folder = datasets._data_dir(data_dir)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / MODEL_FILE
    datasets.write_npz(path, models.to_arrays())
    command = REGENERATE_COMMAND + ("" if data_dir is None else f" --output {data_dir}")
    section = {
        "file": MODEL_FILE, "sha256": datasets._sha256(path), "bytes": path.stat().st_size,
        "command": command, "parameters": models.params,
        "models": {k: {"temperature": m.temperature, **m.metrics}
                   for k, m in sorted(models.models.items())},
        "description": "behavior classifiers on tracker-estimated speed windows "
                       "(topotrack.tracking.behavior)",
    }  # fmt: skip
    datasets.update_manifest_section(MANIFEST_KEY, section, folder)
    return models


_LOADED = {}


def load_behavior_models(data_dir=None, *, verify=True):
    """Load the fitted behavior models from ``data_dir`` (default ``data/``), checked first.

    Raises
    ------
    FileNotFoundError
        If the file or its manifest section is missing.
    topotrack.datasets.ChecksumError
        If the file's SHA-256 differs from its manifest section's.
    ValueError
        If the file is not a behavior model file.

    Examples
    --------
    >>> models = load_behavior_models()
    >>> models.get(features="persistence", window=10).n_samples
    21
    """
    import io

    from topotrack import datasets

    folder = datasets._data_dir(data_dir)
    if verify:
        path, raw = datasets.verify_manifest_file(MANIFEST_KEY, folder)
    else:
        path = folder / MODEL_FILE
        raw = path.read_bytes()
    key = (str(path), raw)
    if key not in _LOADED:
        with np.load(io.BytesIO(raw), allow_pickle=False) as npz:
            arrays = {k: npz[k] for k in npz.files}
        _LOADED.clear()
        _LOADED[key] = BehaviorModels.from_arrays(arrays)
    return _LOADED[key]


# ------------------------------------------------------------------ term
class BehaviorTerm(ScoreTerm):
    r"""Behavior LLR term: a recursive behavior posterior per track, updated every few seconds.

    The term's per-track state is :math:`(t_u, \pi, u)`: the time of the
    track's last behavior update (its birth at first), the posterior
    :math:`\pi_b = p(b \mid Z^{k-1}_{bs})` over behaviors, and whether this
    node's scan updated it. When at least ``update_interval`` seconds have
    passed since :math:`t_u` and the track's history spans ``window``
    seconds, its speed window gives :math:`x` and

    .. math::

        \Delta L_b = \ln \sum_b e^{\kappa \ell_b(x)}\, \pi_b
                   - \ln \sum_b e^{\kappa \ell_b(x)}\, \pi^0_b,
        \qquad
        \pi_b \leftarrow \frac{e^{\kappa \ell_b(x)}\, \pi_b}
                              {\sum_{b'} e^{\kappa \ell_{b'}(x)}\, \pi_{b'}},

    with :math:`\ell_b(x) = \tau \log p(x \mid b)` the model's tempered
    log-likelihood (:meth:`BehaviorModel.log_likelihood`), :math:`\pi^0` the
    behavior prior (``prior``) and :math:`\kappa = \min(1, \Delta_u / w)` with
    ``overlap_discount``, else 1. Otherwise the term adds 0 and keeps its state.

    **Derivation.** As for target types (paper, eq. joint), the likelihood of
    the new behavior data of a track given its own past is
    :math:`p(x \mid Z^{k-1}) = \sum_b p(x \mid b)\, p(b \mid Z^{k-1})` (a target
    keeps its behavior), and the posterior follows by Bayes' rule. A track's
    LLR compares it with the hypothesis that the data do not belong to this
    target's past: a window from a target of unknown behavior, whose
    likelihood is :math:`p(x) = \sum_b p(x \mid b)\, \pi^0_b`. (The
    false-target alternative of eq. joint has no analogue: a window of a
    track's own estimates is never a false alarm.) So a track with no behavior
    history (:math:`\pi = \pi^0`) gains exactly 0, a track whose window agrees
    with its history gains, and one whose window contradicts it loses; in
    the hypothesis that swaps two tracks after an intersection, both lose.
    The factor :math:`p(x)`, unknown for a discriminative model, cancels in the
    difference, so :func:`~topotrack.models.class_log_likelihood` up to a
    per-:math:`x` constant is enough.

    Parameters
    ----------
    model : BehaviorModel
        Its ``window`` must equal ``window``.
    update_interval : float, default=5.0
        Seconds between updates of a track (the paper's slower rate).
    window : float, default=10.0
        Seconds of speed per update.
    prior : (2,) array, default=(0.5, 0.5)
        :math:`\pi^0` (normal, speeder).
    overlap_discount : bool, default=True

    Examples
    --------
    >>> model = load_behavior_models().get(features="persistence", window=10)
    >>> term = BehaviorTerm(model=model, update_interval=5.0, window=10.0)
    >>> from types import SimpleNamespace as NS
    >>> llr, state = term.birth(scan=None, index=0, node=NS(time=0.0))
    >>> llr, state[1].tolist()
    (0.0, [0.5, 0.5])
    """

    def __init__(self, *, model, update_interval=5.0, window=10.0, prior=(0.5, 0.5),
                 overlap_discount=True):
        for name, v in (("update_interval", update_interval), ("window", window)):
            if isinstance(v, bool) or not np.isfinite(float(v)) or float(v) <= 0:
                raise ValueError(f"{name} must be a finite number > 0 seconds, got {v!r}")
        if not isinstance(model, BehaviorModel):
            raise TypeError(f"model must be a BehaviorModel, got {type(model).__name__}")
        if abs(model.window - float(window)) > 1e-9:
            raise ValueError(
                f"model does not match: window must equal the model's window "
                f"({model.window!r} s, {model.key}), got {window!r}"
            )
        prior = np.asarray(prior, dtype=float)
        if prior.shape != (2,) or np.any(prior <= 0) or not np.isclose(prior.sum(), 1.0):
            raise ValueError(f"prior must be 2 positive probabilities summing to 1, got {prior!r}")
        self.model = model
        self.update_interval = float(update_interval)
        self.window = float(window)
        self.prior = prior
        self.overlap_discount = bool(overlap_discount)
        self._log_prior = np.log(prior)
        self._kappa = min(1.0, self.update_interval / self.window) if overlap_discount else 1.0

    def step(self, posterior, times, states):
        """``(llr, new posterior)`` for one window of a track's history (times, states)."""
        s = window_speeds(times, states, window=self.window, n_samples=self.model.n_samples)
        return self._bayes(posterior, self._kappa * self.model.fast_log_likelihood(s[None, :])[0])

    def _bayes(self, posterior, ll):
        joint = ll + np.log(posterior)
        norm = np.logaddexp(joint[0], joint[1])
        ref = ll + self._log_prior
        llr = float(norm - np.logaddexp(ref[0], ref[1]))
        return llr, np.exp(joint - norm)

    def score_children(self, calls, *, scan):
        """All of a scan's children at once: the due windows go through the model as one stack."""
        out = [None] * len(calls)
        due, speeds = [], []
        for c, (state, _, node) in enumerate(calls):
            last, post, updated = state
            if node.time - last >= self.update_interval - 1e-9:
                times, states = node.history(self.window)
                if times.size and times[-1] - times[0] >= self.window - 1e-6:
                    due.append(c)
                    speeds.append(window_speeds(times, states, window=self.window,
                                                n_samples=self.model.n_samples))
                    continue
            # not due, or the track is younger than a window: nothing, try again next scan
            out[c] = (0.0, (last, post, False) if updated else state)
        if due:
            ll = self._kappa * self.model.fast_log_likelihood(np.stack(speeds))
            for c, row in zip(due, ll, strict=True):
                state, _, node = calls[c]
                llr, post = self._bayes(state[1], row)
                out[c] = (llr, (float(node.time), post, True))
        return out

    def birth(self, *, scan, index, node):
        return 0.0, (float(node.time), self.prior.copy(), False)

    def update(self, state, *, scan, index, node):
        return self.score_children([(state, index, node)], scan=scan)[0]

    def miss(self, state, *, scan, node):
        return self.score_children([(state, -1, node)], scan=scan)[0]


# ------------------------------------------------------------------- CLI
def add_cli_arguments(parser):
    """Add the ``behavior-model`` sub-command's options to an ``argparse`` parser."""
    parser.add_argument("--regenerate", action="store_true",
                        help="refit the behavior models and rewrite their manifest section")
    parser.add_argument("--output", type=Path, default=None,
                        help="folder to write / verify (default: the repository's data/)")
    parser.add_argument("--seed", type=int, default=DEFAULT_TRAINING["seed"],
                        help="training seed (default: the shipped models')")
    return parser


def run_cli(args):
    """Run the ``behavior-model`` sub-command; returns the exit code."""
    from topotrack.datasets import ChecksumError

    if args.regenerate:
        models = regenerate_behavior_models(args.output, progress=True, seed=args.seed)
    else:
        try:
            models = load_behavior_models(args.output)
        except (FileNotFoundError, ChecksumError, ValueError) as err:
            print(f"error: {err}", file=sys.stderr)
            return 1
    for key, m in sorted(models.models.items()):
        print(f"{key}: held-out accuracy {m.metrics['held_out_accuracy']:.3f}, log-loss "
              f"{m.metrics['held_out_log_loss_raw']:.3f} -> "
              f"{m.metrics['held_out_log_loss_tempered']:.3f} at temperature "
              f"{m.temperature:.3f}")  # fmt: skip
    return 0
