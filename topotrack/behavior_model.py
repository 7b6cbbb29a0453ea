r"""A fitted behavior classifier on windows of speed, tempered: what the behavior term asks.

The paper ("The Improved Tracker") feeds the track score with the likelihood of behavior data
given a behavior, :math:`p(x \mid b)`, from a classifier trained by "the logistic regression
approach described previously". A :class:`BehaviorModel` is one such classifier for one window
length: the features of a window of speeds :math:`s` (the augmented 0-dim sublevel diagram,
binned, or for the ablation the mean and maximum speed or the speed samples themselves), a
two-class logistic model, and a
temperature :math:`\tau`. :func:`fit_behavior_model` fits one; :class:`BehaviorModels` holds the
fitted set and converts it to and from the arrays stored in ``data/behavior_model.npz``
(:func:`topotrack.datasets.load_behavior_models` reads and checks that file;
:mod:`topotrack.experiments.behavior_training` makes the training windows and regenerates it).

**Tempering.** A classifier's :math:`\log p(x \mid b)` is over-confident (the paper's logistic
regression on raw bin counts gives log-losses of tens of nats where it is wrong), and a tracker
that takes it as a likelihood lets one odd window overrule the kinematics. We standardize the
features before the SGD fit (folded back into the coefficients) and fit one temperature
:math:`\tau > 0` per model on held-out training paths (temperature scaling, Guo et al. 2017:
the :math:`\tau` minimizing the held-out log-loss of the posterior
:math:`\propto e^{\tau \log p(x \mid b)}`), so the tempered posteriors are calibrated. The
paper does not discuss it; it is our choice.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from scipy.special import logsumexp

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_integer,
    check_json,
    check_positive,
    check_real,
    check_record,
    check_seed,
)

__all__ = [
    "FEATURE_KINDS",
    "SMOOTHED_READING",
    "BehaviorModel",
    "BehaviorModels",
    "fit_behavior_model",
]

FEATURE_KINDS = ("persistence", "summary", "samples")
"""Feature kinds of a behavior model: binned augmented diagrams, (mean, max) speed, or the
window's speed samples themselves (the plain baseline of the ablation)."""

SMOOTHED_READING = {"smoother": "rts", "motion": "ConstantVelocity", "noise_intensity": 5.0}
"""How the shipped models' windows are read: the track's filtered estimates re-filtered under
constant velocity (5 m^2/s^3) and Rauch-Tung-Striebel smoothed over the window
(:class:`~topotrack.tracking.behavior_term.WindowSmoother`). A model carries its reading
(:attr:`BehaviorModel.reading`); the tracker's behavior term reads windows the same way."""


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


@dataclass(frozen=True, eq=False, repr=False)
class BehaviorModel:
    r"""A fitted behavior classifier on speed windows, with its tempering.

    Features of a window of speeds :math:`s` (``n_samples`` values): for
    ``"persistence"`` the counts of its augmented 0-dim sublevel diagram in
    the :class:`~topotrack.features.BinnedDiagram` partition ``binning``;
    for ``"summary"`` (mean, max); for ``"samples"`` the ``n_samples`` speeds themselves
    (oldest first). The classifier is logistic,
    :math:`\log p(b = 1 \mid x) - \log p(b = 0 \mid x) = \langle\theta, x\rangle + c`
    (``coef``, ``intercept``); :meth:`log_likelihood` is
    :math:`\tau \log p(x \mid b)` up to a term constant in :math:`b`
    (:func:`~topotrack.models.class_log_likelihood` with the uniform training
    prior), :math:`\tau` = ``temperature``.

    Attributes
    ----------
    features : {"persistence", "summary", "samples"}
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
    reading : dict or None
        How the training windows' speeds were read from the tracker's estimates: ``None``,
        the filtered estimates; or a smoothing, e.g. :data:`SMOOTHED_READING`.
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
    reading: dict | None = None

    def __post_init__(self):
        if self.features not in FEATURE_KINDS:
            raise ParameterError(f"features must be one of {FEATURE_KINDS}, got "
                                 f"{self.features!r}")  # fmt: skip
        check_positive(self.window, "window")
        check_positive(self.frame_rate, "frame_rate")
        check_integer(self.n_samples, "n_samples", minimum=1)
        check_array(self.coef, "coef", ndim=1, min_size=1)
        check_real(self.intercept, "intercept")
        check_positive(self.temperature, "temperature")
        if self.features == "persistence":
            check_record(self.binning, "binning", keys=("alpha0", "alpha1", "beta", "r_v",
                                                        "r_h", "zero_row"))
        elif self.binning is not None:
            raise ParameterError(f"binning must be None for features={self.features!r}, got "
                                 f"{self.binning!r}"[:200])  # fmt: skip
        check_record(self.metrics, "metrics")
        if self.reading is not None:
            check_record(self.reading, "reading", keys=("smoother", "motion"))

    @property
    def key(self):
        """``"<features>_w<window>"``, e.g. ``"persistence_w10"``."""
        return f"{self.features}_w{self.window:g}"

    def __repr__(self):
        accuracy = self.metrics.get("held_out_accuracy")
        held = "" if accuracy is None else f", held-out accuracy {accuracy:.3f}"
        reading = "" if self.reading is None else ", smoothed windows"
        return (f"BehaviorModel({self.key}: logistic on {len(self.coef)} {self.features} "
                f"features of {self.n_samples} speeds at {self.frame_rate:g} Hz{reading}, "
                f"temperature {self.temperature:.3f}{held})")

    @cached_property
    def _pipeline(self):
        from sklearn.pipeline import Pipeline

        return Pipeline([("clf", _linear_model(self.coef, self.intercept))])

    @cached_property
    def _binner(self):
        from topotrack.features import BinnedDiagram

        b = self.binning
        return BinnedDiagram(
            r_v=int(b["r_v"]), r_h=int(b["r_h"]), alpha0=float(b["alpha0"]),
            alpha1=float(b["alpha1"]), beta=float(b["beta"]), zero_row=bool(b["zero_row"]),
        ).fit([np.array([[0.0, 1.0]])])  # fmt: skip

    def transform(self, speeds):
        """Feature vectors (n, n_features) of speed windows (n, ``n_samples``)."""
        s = check_array(speeds, "speeds", allow_nan=True, allow_inf=True)
        if s.ndim == 1:
            s = s[None, :]
        if s.ndim != 2 or s.shape[1] != self.n_samples or s.shape[0] == 0:
            raise ValueError(
                f"speeds must have shape (n, {self.n_samples}) for the {self.key} model "
                f"({self.window:g} s at {self.frame_rate:g} Hz), got {np.shape(speeds)}"
            )
        if not np.all(np.isfinite(s)):
            raise ValueError("speeds must be finite, got NaN or inf")
        if self.features == "summary":
            return _summary_features(s)
        if self.features == "samples":
            return s
        from topotrack.persistence import sublevel_diagrams

        diagrams = sublevel_diagrams(s, augmented=True, essential="max")
        return self._binner.transform(diagrams).astype(float)

    def log_likelihood(self, speeds, *, tempered=True):
        """:math:`\\tau \\log p(x \\mid b)` (n, 2) for speed windows (n, ``n_samples``).

        Computed by :func:`~topotrack.models.class_log_likelihood` on the
        logistic model (uniform prior).
        """
        from topotrack.models import class_log_likelihood

        tempered = check_bool(tempered, "tempered")
        ll = class_log_likelihood(self._pipeline, self.transform(speeds))
        return self.temperature * ll if tempered else ll

    def tempered_log_likelihood(self, speeds):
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
                       r_h=10, logistic_alpha=1e-3, reading=None):
    """Fit one :class:`BehaviorModel` on speed windows; temper it on the held-out ones.

    Parameters
    ----------
    speeds : (n, n_samples) array
    y : (n,) int array
        0 normal, 1 speeder; both among the training rows.
    train : (n,) bool array
        Training rows; the others fit the temperature and give the metrics.
    features : {"persistence", "summary", "samples"}
    window, frame_rate : float
    seed : int, default=0
        The logistic regression's SGD seed.
    r_v, r_h : int, default=10
        Bins of the partition (``"persistence"``), learned from the training
        diagrams at :class:`~topotrack.features.BinnedDiagram`'s default quantiles.
    logistic_alpha : float, default=1e-3
        As in :func:`~topotrack.models.logistic_regression`.
    reading : dict, optional
        How the windows' speeds were read (:attr:`BehaviorModel.reading`), stored with the
        model: ``None`` for the filtered estimates, else e.g. :data:`SMOOTHED_READING`.
    """
    from topotrack.features import BinnedDiagram
    from topotrack.models import logistic_regression
    from topotrack.persistence import sublevel_diagrams

    if features not in FEATURE_KINDS:
        raise ValueError(f"features must be one of {FEATURE_KINDS}, got {features!r}")
    speeds = check_array(speeds, "speeds", ndim=2)
    if speeds.shape[0] < 2 or speeds.shape[1] < 1:
        raise ParameterError(f"speeds must hold at least 2 windows (training and held-out) of "
                             f"at least 1 speed, got shape {speeds.shape}")  # fmt: skip
    labels = check_array(y, "y", shape=(len(speeds),))
    if not np.all((labels == 0) | (labels == 1)):
        bad = float(labels[(labels != 0) & (labels != 1)][0])
        raise ParameterError(f"y must hold the labels 0 (normal) and 1 (speeder), got {bad!r}")
    y = labels.astype(int)
    train = np.asarray(train)
    if train.dtype != bool or train.shape != y.shape:
        raise ParameterError(f"train must be a bool array of shape {y.shape} (a mask of rows), "
                             f"got {train.dtype} of shape {train.shape}")  # fmt: skip
    if train.all() or not train.any():
        raise ValueError("train must leave both training and held-out rows")
    if not (np.any(y[train] == 0) and np.any(y[train] == 1)):
        raise ParameterError(
            "y must hold both labels 0 and 1 among the training rows, got only "
            f"{sorted(set(y[train].tolist()))}"
        )
    window = check_positive(window, "window")
    frame_rate = check_positive(frame_rate, "frame_rate")
    check_seed(seed, sklearn=True)
    r_v = check_integer(r_v, "r_v", minimum=1)
    r_h = check_integer(r_h, "r_h", minimum=1)
    logistic_alpha = check_positive(logistic_alpha, "logistic_alpha")
    binning = None
    if features == "persistence":
        diagrams = sublevel_diagrams(speeds, augmented=True, essential="max")
        binner = BinnedDiagram(r_v=r_v, r_h=r_h).fit([diagrams[i] for i in np.flatnonzero(train)])
        X = binner.transform(diagrams).astype(float)
        binning = {"alpha0": binner.alpha0_, "alpha1": binner.alpha1_, "beta": binner.beta_,
                   "r_v": int(r_v), "r_h": int(r_h), "zero_row": bool(binner.zero_row)}  # fmt: skip
    elif features == "summary":
        X = _summary_features(speeds)
    else:
        X = speeds
    # standardize for SGD, then fold the scaling into the coefficients
    mu = X[train].mean(axis=0)
    sd = X[train].std(axis=0)
    sd[sd == 0] = 1.0
    try:
        clf = logistic_regression(seed=seed, alpha=logistic_alpha).fit((X[train] - mu) / sd,
                                                                       y[train])
    except ValueError as err:  # SGD's "Floating-point under-/overflow occurred at epoch ..."
        if "overflow" not in str(err):
            raise
        raise ParameterError(f"logistic_alpha must be small enough for the SGD fit to stay "
                             f"finite on standardized features, got {logistic_alpha!r} "
                             f"({err})") from err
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
                         binning=binning, metrics=metrics, reading=reading)  # fmt: skip


class BehaviorModels:
    """The fitted models by feature kind and window, with their training parameters.

    Parameters
    ----------
    models : iterable of BehaviorModel
    params : dict
        Training parameters.
    """

    def __init__(self, models, params):
        if isinstance(models, (str, bytes, BehaviorModel)) or not hasattr(models, "__iter__"):
            raise ParameterError(f"models must be an iterable of BehaviorModel, got "
                                 f"{type(models).__name__}")  # fmt: skip
        models = list(models)
        for i, m in enumerate(models):
            if not isinstance(m, BehaviorModel):
                raise ParameterError(f"models[{i}] must be a BehaviorModel, got "
                                     f"{type(m).__name__} {m!r}"[:200])  # fmt: skip
        params = check_record(params, "params")
        self.models = {m.key: m for m in models}
        self.params = dict(check_json(params, "params"))  # the file records them as JSON

    def __repr__(self):
        order = sorted(self.models.values(), key=lambda m: (m.features, m.window))
        return (f"BehaviorModels({len(order)} models: "
                f"{', '.join(m.key for m in order)})")

    def get(self, *, features="persistence", window=10.0):
        """The model for ``features`` and ``window`` seconds; ValueError if none was fitted."""
        key = f"{features}_w{check_positive(window, 'window'):g}"
        if key not in self.models:
            raise ValueError(
                f"no behavior model for features={features!r}, window={window!r} s; the "
                f"file holds {sorted(self.models)} (fit more with "
                "`python -m topotrack behavior-model --regenerate`)"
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
                "reading": m.reading,
            }  # fmt: skip
        for key, d in meta["models"].items():
            check_json(d, f"the model {key!r}'s fields (binning, metrics, ...)")
        arrays["meta"] = np.array(json.dumps(meta, sort_keys=True))
        return arrays

    @classmethod
    def from_arrays(cls, arrays):
        """Inverse of :meth:`to_arrays`."""
        check_record(arrays, "arrays", keys=("meta",))
        try:
            meta = json.loads(str(np.asarray(arrays["meta"]).reshape(-1)[0]))
            models = [
                BehaviorModel(
                    features=d["features"], window=float(d["window"]),
                    frame_rate=float(d["frame_rate"]), n_samples=int(d["n_samples"]),
                    coef=np.asarray(arrays[f"{key}.coef"], dtype=float),
                    intercept=float(d["intercept"]), temperature=float(d["temperature"]),
                    binning=d["binning"], metrics=d["metrics"],
                    reading=d["reading"] if "reading" in d else (
                        SMOOTHED_READING if meta["params"].get("smoothing") else None),
                )  # fmt: skip
                for key, d in sorted(meta["models"].items())
            ]
        except (KeyError, ValueError, TypeError) as err:
            raise ValueError(
                f"the behavior model file is not one written by BehaviorModels ({err!r}); "
                f"regenerate it with `python -m topotrack behavior-model --regenerate`"
            ) from err
        return cls(models, meta["params"])
