r"""The behavior score term: a recursive behavior classifier nested inside data association.

The paper ("The Improved Tracker") adds to each track's score the change in
log-likelihood ratio due to behavior data, "analogous to Equations
(likelihood) and (joint) for target type features", with behaviors
:math:`b \in \{\text{normal}, \text{speeder}\}` in place of target types and
updated "at a slower rate", over "an interval of time sufficient for the
behavior to be observed". Here:

* every ``update_interval`` seconds a track's speed over the last ``window``
  seconds is read from its own SRIF estimates,
  :math:`s_i = \lVert (\hat v_{x,i}, \hat v_{y,i}) \rVert` (never from truth):
  :func:`window_speeds`, or from the same estimates smoothed over the window
  (:class:`WindowSmoother`: each estimate then uses all of the window's measurements;
  the filtered speeds lag and are biased low by the damped motion model);
* the model gives :math:`\ell_b(s) = \tau \log p(x(s) \mid b)`, the tempered class
  log-likelihoods of the window's features;
* :class:`BehaviorTerm` turns them into the LLR increment and the recursive behavior
  posterior, kept per track as a :class:`BehaviorState`.

The model is anything with the small protocol :class:`SpeedWindowModel`: the shipped
:class:`~topotrack.behavior_model.BehaviorModel` (persistence or mean / max features,
fitted by :mod:`topotrack.experiments.behavior_training`), or a toy one in a test.

**The model is checked against the track it reads.** A model was trained on windows of
``window`` seconds sampled at ``frame_rate`` (``n_samples`` speeds) and read in one way
(``reading``: the filtered estimates, or smoothed as :class:`WindowSmoother` does, described
by :data:`~topotrack.behavior_model.SMOOTHED_READING`). The term always shows it windows of
that kind: it reads them the model's way (a smoothed model needs the tracker's motion model,
``filter_motion``, to re-filter the track's estimates, and a different smoother is refused),
and when the tracker's scans come at another rate than the model's it resamples the track's
window at the model's sample times (linear interpolation of the speeds; a tracker scanning
more slowly than the model was trained is refused, since its windows lack the samples).
A model trained at 2 Hz on a 5 Hz sensor thereby still scores 10 s windows (before, it took
the last 21 estimates: 4 s).

Windows that overlap (``window > update_interval``) share samples, so their evidence
is not independent; with ``overlap_discount`` (default) the term multiplies the
log-likelihoods by :math:`\min(1, \Delta_u / w)`, counting each second of speed about
once. The paper does not discuss it; it is our choice.

Windows of several lengths are combined by :class:`BehaviorExperts`: one behavior term per
window, their log-likelihood ratios weighted as a tempered product of experts
(:class:`~topotrack.tracking.scoring.WeightedTerms`; default the geometric mean).
"""

from __future__ import annotations

from typing import NamedTuple, Protocol, runtime_checkable

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_increasing,
    check_integer,
    check_real,
)
from topotrack.behavior_model import SMOOTHED_READING

from .contracts import MotionModel, check_part
from .damped import DampedVelocity
from .motion import ConstantVelocity
from .scoring import ScoreTerm, WeightedTerms

__all__ = [
    "SMOOTHED_READING",
    "BehaviorExperts",
    "BehaviorState",
    "BehaviorTerm",
    "SpeedWindowModel",
    "WindowSmoother",
    "track_speeds",
    "window_speeds",
]

_MOTIONS = {"ConstantVelocity": ConstantVelocity, "DampedVelocity": DampedVelocity}
_SPACING_TOL = 1e-6  # seconds: two sample spacings this close are the same


@runtime_checkable
class SpeedWindowModel(Protocol):
    r"""What :class:`BehaviorTerm` needs of a behavior model.

    Attributes
    ----------
    window : float
        Seconds of speed per window.
    frame_rate : float
        Samples per second of the windows the model was trained on.
    n_samples : int
        Speed samples per window (``round(window * frame_rate) + 1``).

    A model may also have ``reading``: how its training windows were read, ``None`` (the
    filtered estimates; the default when absent) or a description such as
    :data:`~topotrack.behavior_model.SMOOTHED_READING` (:meth:`WindowSmoother.from_reading`).
    """

    window: float
    frame_rate: float
    n_samples: int

    def tempered_log_likelihood(self, speeds):
        r""":math:`\ell_b` (n, 2) of speed windows (n, ``n_samples``), up to a constant per row.

        Columns: normal, speeder.
        """


class BehaviorState(NamedTuple):
    r"""The behavior term's state of one track node.

    Attributes
    ----------
    last_update : float
        Time of the track's last behavior update (its birth at first), seconds.
    posterior : (2,) array
        :math:`p(b \mid Z^k_{bs})` over (normal, speeder).
    updated : bool
        Whether this node's scan updated it.
    """

    last_update: float
    posterior: np.ndarray
    updated: bool

    @property
    def p_speeder(self):
        r""":math:`P(\text{speeder})`."""
        return float(self.posterior[1])


class WindowSmoother:
    """How the behavior window's speeds are read: smoothed over the window, not filtered.

    The window looks back ``window`` seconds, so each of its estimates may use all of the
    window's measurements: the track's filtered moments are filtered again under ``motion``
    (from the information each step added under ``filter_motion``, the tracker's own model)
    and smoothed (Rauch-Tung-Striebel; :mod:`~topotrack.tracking.smoother`). The tracker's
    kinematics stay causal; only the behavior term reads the smoothed window.

    Parameters
    ----------
    motion : ConstantVelocity or DampedVelocity
        The model the window is smoothed under.
    filter_motion : MotionModel, optional
        The model the track was filtered with (None: ``motion``).

    Examples
    --------
    >>> from topotrack.tracking import DampedVelocity
    >>> w = WindowSmoother.from_reading(SMOOTHED_READING, filter_motion=DampedVelocity())
    >>> w.reading == SMOOTHED_READING, type(w.motion).__name__, w.motion.noise_intensity
    (True, 'ConstantVelocity', 5.0)
    """

    def __init__(self, *, motion, filter_motion=None):
        if type(motion).__name__ not in _MOTIONS:
            raise ParameterError(f"motion must be a ConstantVelocity or DampedVelocity (the "
                                 f"models a window reading can name), got "
                                 f"{type(motion).__name__} {motion!r:.60}")  # fmt: skip
        self.motion = motion
        self.filter_motion = None if filter_motion is None else check_part(
            filter_motion, MotionModel, "filter_motion")

    def __repr__(self):
        return f"WindowSmoother(motion={self.motion!r}, filter_motion={self.filter_motion!r})"

    @property
    def reading(self):
        """The description of this reading that a model stores (see :meth:`from_reading`)."""
        numbers = {k: float(getattr(self.motion, k)) for k in ("noise_intensity", "time_constant")
                   if hasattr(self.motion, k)}
        return {"smoother": "rts", "motion": type(self.motion).__name__, **numbers}

    @classmethod
    def from_reading(cls, reading, *, filter_motion):
        """The smoother a model's ``reading`` describes, for tracks filtered by ``filter_motion``.

        ``reading`` is ``{"smoother": "rts", "motion": "ConstantVelocity" or
        "DampedVelocity", and the motion's numbers}``, e.g.
        :data:`~topotrack.behavior_model.SMOOTHED_READING`.
        """
        if not isinstance(reading, dict) or reading.get("smoother") != "rts" \
                or reading.get("motion") not in _MOTIONS:
            raise ParameterError(f"reading must describe an RTS smoothing under "
                                 f"{' or '.join(_MOTIONS)} (like SMOOTHED_READING), got "
                                 f"{reading!r:.80}")  # fmt: skip
        numbers = {k: v for k, v in reading.items() if k not in ("smoother", "motion")}
        return cls(motion=_MOTIONS[reading["motion"]](**numbers), filter_motion=filter_motion)

    def node_speeds(self, nodes, window):
        """Per track node, ``(times, smoothed speeds)`` of its last ``window`` seconds.

        The tracker's own nodes (which keep their states in their scans' blocks) are read
        and smoothed stack by stack (:func:`~topotrack.tracking.smoother.smooth_node_windows`),
        nodes built otherwise one by one (:func:`~topotrack.tracking.smoother.smooth_nodes`).
        """
        from .smoother import smooth_node_windows, smooth_nodes

        if all(hasattr(nd, "block") and nd.block.cov is not None for nd in nodes):
            return [(times, _speeds(means)) for times, means in
                    smooth_node_windows(nodes, window, self.motion,
                                        filter_motion=self.filter_motion)]
        return [(history.times, _speeds(smoothed.means))
                for history, smoothed in smooth_nodes(nodes, window, self.motion,
                                                      filter_motion=self.filter_motion,
                                                      check=False)]

    def window_speeds(self, dt, means, covariances):
        """Smoothed speeds (m, w) of filtered windows ``means`` (m, w, 4) at step ``dt``."""
        from .smoother import smooth_batch

        s = smooth_batch(dt, means, covariances, self.motion, filter_motion=self.filter_motion)
        return _speeds(s.means)


# ----------------------------------------------------------------- speeds
def track_speeds(states):
    """Speeds :math:`\\lVert(\\hat v_x, \\hat v_y)\\rVert` (m/s) of state estimates (..., 4).

    Examples
    --------
    >>> track_speeds(np.array([[0.0, 0.0, 3.0, 4.0], [1.0, 1.0, 0.0, 0.0]]))
    array([5., 0.])
    """
    s = check_array(states, "states")
    if s.ndim < 1 or s.shape[-1] != 4:
        raise ParameterError(f"states must have shape (..., 4), got {s.shape}")
    return _speeds(s)


def _speeds(states):
    """:func:`track_speeds` without the checks, for the term's own estimates."""
    return np.hypot(states[..., 2], states[..., 3])


def window_speeds(times, states, *, window, n_samples):
    """The speed function of a track's last ``window`` seconds: ``n_samples`` values.

    Parameters
    ----------
    times : (w,) array
        The track's estimate times, increasing (as
        :meth:`~topotrack.tracking.TrackNode.history` returns them).
    states : (w, 4) array
    window : float
        Seconds, > 0; the history must span at least this.
    n_samples : int
        Samples a window holds at the model's frame rate
        (``round(window * frame_rate) + 1``, at least 2); the last ones are used.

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
    window, n_samples = _check_window(window, n_samples)
    times = check_increasing(times, "times", min_size=0)
    states = check_array(states, "states")
    if states.shape != (times.size, 4):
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
    return _speeds(states[-n_samples:])


def _spans(node, window):
    """Whether ``node``'s track history over the last ``window`` s spans the whole window."""
    t_end = node.time
    oldest = t_end
    while node is not None and node.time >= t_end - window - 1e-9:
        oldest = node.time
        node = node.parent
    return t_end - oldest >= window - 1e-6


def _check_window(window, n_samples):
    window = check_real(window, "window", minimum=0.0, open_minimum=True)
    return window, check_integer(n_samples, "n_samples", minimum=2)


# ------------------------------------------------------------------ term
class BehaviorTerm(ScoreTerm):
    r"""Behavior LLR term: a recursive behavior posterior per track, updated every few seconds.

    The term's per-track state is a :class:`BehaviorState` :math:`(t_u, \pi, u)`:
    the time of the track's last behavior update (its birth at first), the posterior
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
    log-likelihood (:meth:`SpeedWindowModel.tempered_log_likelihood`), :math:`\pi^0` the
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

    **The window the model sees** is read as the model was trained (see the module): its
    ``window`` and sample times (resampled from the track's own when the scans come at
    another rate) and its ``reading``.

    Parameters
    ----------
    model : SpeedWindowModel
        E.g. a :class:`~topotrack.behavior_model.BehaviorModel`.
    update_interval : float, default=5.0
        Seconds between updates of a track (the paper's slower rate).
    window : float, optional
        Seconds of speed per update; default, and the only value allowed, the model's
        ``window``.
    prior : (2,) array, default=(0.5, 0.5)
        :math:`\pi^0` (normal, speeder).
    overlap_discount : bool, default=True
    smoother : WindowSmoother, optional
        How the window's speeds are read. Default: the model's ``reading``
        (:meth:`WindowSmoother.from_reading`), or the filtered estimates for a model
        without one. A smoother that reads otherwise than the model was trained is refused.
    filter_motion : MotionModel, optional
        The tracker's motion model (its moving mode's), which a smoothed reading needs to
        re-filter the track's estimates; required when the model's reading is smoothed and
        no ``smoother`` is given (:func:`~topotrack.tracking.builder.build_tracker` passes
        it).

    Examples
    --------
    >>> from topotrack.datasets import load_behavior_models
    >>> from topotrack.tracking import DampedVelocity
    >>> model = load_behavior_models().get(features="persistence", window=10)
    >>> term = BehaviorTerm(model=model, filter_motion=DampedVelocity())
    >>> term
    BehaviorTerm(model='persistence_w10', window=10, update_interval=5, reading='smoothed')
    >>> from types import SimpleNamespace as NS
    >>> llr, state = term.birth(scan=None, index=0, node=NS(time=0.0))
    >>> llr, state.posterior.tolist()
    (0.0, [0.5, 0.5])
    """

    def __init__(self, *, model, update_interval=5.0, window=None, prior=(0.5, 0.5),
                 overlap_discount=True, smoother=None, filter_motion=None):
        if not isinstance(model, SpeedWindowModel):
            raise TypeError(
                "model must have window, frame_rate, n_samples and "
                "tempered_log_likelihood(speeds) (a SpeedWindowModel such as BehaviorModel), "
                f"got {type(model).__name__}"
            )
        model_window = check_real(model.window, "model.window", minimum=0.0, open_minimum=True)
        rate = check_real(model.frame_rate, "model.frame_rate", minimum=0.0, open_minimum=True)
        n = check_integer(model.n_samples, "model.n_samples", minimum=2)
        if n != int(round(model_window * rate)) + 1:
            raise ParameterError(
                f"model.n_samples must be round(window * frame_rate) + 1 = "
                f"{int(round(model_window * rate)) + 1} for the model's {model_window:g} s "
                f"at {rate:g} Hz, got {n}"
            )
        self.update_interval = check_real(update_interval, "update_interval", minimum=0.0,
                                          open_minimum=True)  # fmt: skip
        window = model_window if window is None else check_real(window, "window", minimum=0.0,
                                                                open_minimum=True)
        if abs(model_window - window) > 1e-9:
            raise ValueError(
                f"model does not match: window must equal the model's window "
                f"({model.window!r} s), got {window!r}"
            )
        prior = check_array(prior, "prior", shape=(2,))
        if np.any(prior <= 0) or not np.isclose(prior.sum(), 1.0):
            raise ValueError(f"prior must be 2 positive probabilities summing to 1, got {prior!r}")
        self.model = model
        self.window = float(window)
        self.prior = prior
        self.overlap_discount = check_bool(overlap_discount, "overlap_discount")
        self.smoother = self._reading(model, smoother, filter_motion)
        self._spacing = 1.0 / rate
        self._log_prior = np.log(prior)
        self._kappa = (min(1.0, self.update_interval / self.window) if self.overlap_discount
                       else 1.0)

    @staticmethod
    def _reading(model, smoother, filter_motion):
        """The smoother that reads windows as ``model`` was trained (None: filtered)."""
        reading = getattr(model, "reading", None)
        if smoother is not None and not isinstance(smoother, WindowSmoother):
            raise TypeError(f"smoother must be a WindowSmoother or None, got {smoother!r}")
        if reading is None:
            if smoother is not None:
                raise ParameterError(
                    "smoother must be None: the model was trained on the tracker's filtered "
                    f"windows (model.reading is None), got {smoother!r}"
                )
            return None
        if smoother is None:
            if filter_motion is None:
                raise ParameterError(
                    f"filter_motion must be the tracker's motion model: the model was trained "
                    f"on smoothed windows ({reading}), which re-filter the track's estimates "
                    f"from what each of the tracker's steps added; got None"
                )
            return WindowSmoother.from_reading(reading, filter_motion=filter_motion)
        if smoother.reading != reading:
            raise ParameterError(
                f"smoother must read windows as the model was trained ({reading}), got "
                f"{smoother.reading}"
            )
        if filter_motion is not None and smoother.filter_motion is not filter_motion:
            raise ParameterError("filter_motion must be the smoother's filter_motion when both "
                                 f"are given, got {filter_motion!r:.60}")
        return smoother

    def __repr__(self):
        name = getattr(self.model, "key", type(self.model).__name__)
        return (f"BehaviorTerm(model={name!r}, window={self.window:g}, update_interval="
                f"{self.update_interval:g}, reading="
                f"{'filtered' if self.smoother is None else 'smoothed'!r})")

    def _model_window(self, times, speeds):
        """The model's ``n_samples`` speeds of a track window read at ``times``.

        At the model's own sampling, its last ``n_samples``; otherwise the speeds linearly
        interpolated at the model's sample times ending at the window's end.
        """
        n, spacing = self.model.n_samples, self._spacing
        steps = np.diff(times)
        if times.size >= n and np.all(np.abs(steps[-(n - 1):] - spacing) <= _SPACING_TOL):
            return speeds[-n:]
        if np.median(steps) > spacing + _SPACING_TOL:
            raise ValueError(
                f"the track's estimates come every {np.median(steps):g} s, more sparsely than "
                f"the {spacing:g} s between the samples the behavior model was trained on "
                f"({self.model.frame_rate:g} Hz): use a model trained at the scan rate"
            )
        grid = times[-1] - spacing * np.arange(n - 1, -1, -1)
        return np.interp(grid, times, speeds)

    def step(self, posterior, times, states):
        """``(llr, new posterior)`` for one window of filtered (unsmoothed) states.

        ``posterior`` (2,) are the probabilities of (normal, speeder) before it (summing to
        1); ``times`` (w,) strictly increasing, spanning the window; ``states`` (w, 4) the
        track's estimates then, finite.
        """
        posterior = check_array(posterior, "posterior", shape=(2,), minimum=0.0, maximum=1.0)
        if not np.isclose(posterior.sum(), 1.0):
            raise ParameterError(f"posterior must be 2 probabilities summing to 1, got "
                                 f"{posterior.tolist()!r}")  # fmt: skip
        times = check_increasing(times, "times", min_size=0)
        states = check_array(states, "states")
        if states.shape != (times.size, 4):
            raise ParameterError(f"states must have shape ({times.size}, 4) (one row per time "
                                 f"of times), got shape {states.shape}")  # fmt: skip
        s = _speeds(states)
        if times.size < 2 or times[-1] - times[0] < self.window - 1e-6:
            raise ValueError(f"times must span the window ({self.window:g} s), got "
                             f"{times.size} times")  # fmt: skip
        ll = self.model.tempered_log_likelihood(self._model_window(times, s)[None, :])[0]
        return self._bayes(posterior, self._kappa * ll)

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
            if node.time - last >= self.update_interval - 1e-9 and _spans(node, self.window):
                due.append(c)
                if self.smoother is None:
                    times, states = node.history(self.window)
                    speeds.append(self._model_window(times, _speeds(states)))
                continue
            # not due, or the track is younger than a window: nothing, try again next scan
            out[c] = (0.0, BehaviorState(last, post, False) if updated else state)
        if due:
            if self.smoother is not None:
                speeds = [self._model_window(times, sp) for times, sp in
                          self.smoother.node_speeds([calls[c][2] for c in due], self.window)]
            ll = self._kappa * self.model.tempered_log_likelihood(np.stack(speeds))
            # _bayes for every due window at once
            joint = ll + np.log(np.stack([calls[c][0].posterior for c in due]))
            norm = np.logaddexp(joint[:, 0], joint[:, 1])
            ref = ll + self._log_prior
            llr = (norm - np.logaddexp(ref[:, 0], ref[:, 1])).tolist()
            post = np.exp(joint - norm[:, None])
            for q, c in enumerate(due):
                out[c] = (llr[q], BehaviorState(float(calls[c][2].time), post[q], True))
        return out

    def birth(self, *, scan, index, node):
        return 0.0, BehaviorState(float(node.time), self.prior.copy(), False)

    def update(self, state, *, scan, index, node):
        return self.score_children([(state, index, node)], scan=scan)[0]

    def miss(self, state, *, scan, node):
        return self.score_children([(state, -1, node)], scan=scan)[0]


class BehaviorExperts(WeightedTerms):
    r"""Behavior terms on windows of several lengths as one term: a tempered product of experts.

    Each :class:`BehaviorTerm` :math:`k` (e.g. the shipped models of 5, 10 and 20 s) keeps its
    own posterior :math:`\pi^{(k)}` and scores its own windows as it would alone; the track's
    score gains :math:`\sum_k w_k\, \Delta L_{b,k}` (:class:`~topotrack.tracking.scoring.
    WeightedTerms`, which holds the math and why the weights sum to 1: the windows read the
    same speeds, so their evidence is strongly correlated). Short windows learn more of each
    car before green, long ones tell the pairing apart better after it
    (``benchmarks/observation_evidence.py``); the product lets each contribute.

    The behavior posterior it reports (:meth:`behavior_state`, read by the trials) is the
    product of the experts' posteriors normalized,
    :math:`\pi_b \propto \prod_k (\pi^{(k)}_b)^{w_k / \sum_j w_j}`.

    Parameters
    ----------
    terms : sequence of BehaviorTerm
        At least one.
    weights : (K,) array-like, optional
        Positive and finite; default ``1 / K`` each.

    Examples
    --------
    >>> from topotrack.datasets import load_behavior_models
    >>> from topotrack.tracking import DampedVelocity
    >>> models = load_behavior_models()
    >>> term = BehaviorExperts(terms=[
    ...     BehaviorTerm(model=models.get(features="persistence", window=w),
    ...                  filter_motion=DampedVelocity()) for w in (5, 10, 20)])
    >>> term.windows, np.round(term.weights, 4).tolist()
    ((5.0, 10.0, 20.0), [0.3333, 0.3333, 0.3333])
    >>> from types import SimpleNamespace as NS
    >>> llr, states = term.birth(scan=None, index=0, node=NS(time=0.0))
    >>> llr, term.behavior_state(states).posterior.tolist()
    (0.0, [0.5, 0.5])
    """

    def __init__(self, *, terms, weights=None):
        super().__init__(terms=terms, weights=weights)
        for i, term in enumerate(self.terms):
            if not isinstance(term, BehaviorTerm):
                raise ParameterError(f"terms must be BehaviorTerm s, got "
                                     f"{type(term).__name__} at index {i}")  # fmt: skip
        self._share = self.weights / self.weights.sum()

    @property
    def windows(self):
        """Each term's window, seconds, in the terms' order."""
        return tuple(t.window for t in self.terms)

    @property
    def update_interval(self):
        """The terms' update interval when they share one (seconds), else None."""
        intervals = {t.update_interval for t in self.terms}
        return intervals.pop() if len(intervals) == 1 else None

    def behavior_state(self, state):
        """One :class:`BehaviorState` of a track's combined ``state`` (the terms' states).

        Posterior: the normalized weighted geometric mean of the terms' posteriors;
        ``last_update``: the latest of theirs; ``updated``: whether any term updated.
        """
        if (not isinstance(state, (tuple, list)) or len(state) != len(self.terms)
                or not all(isinstance(st, BehaviorState) for st in state)):
            raise ParameterError(f"state must be a tuple of {len(self.terms)} BehaviorState s "
                                 f"(one per term, a track's state of this term), got "
                                 f"{type(state).__name__} {state!r:.60}")  # fmt: skip
        log_post = sum(s * np.log(st.posterior) for s, st in zip(self._share, state,
                                                                 strict=True))
        post = np.exp(log_post - np.logaddexp(log_post[0], log_post[1]))
        return BehaviorState(max(st.last_update for st in state), post,
                             any(st.updated for st in state))
