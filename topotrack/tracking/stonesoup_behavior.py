r"""The paper's behavior term where Stone Soup users work: a hypothesiser wrapper.

:class:`BehaviorHypothesiser` wraps any Stone Soup hypothesiser whose hypotheses carry
probabilities (``PDAHypothesiser``, the one Stone Soup's JPDA and, by likelihood, its GNN
associators read) and multiplies each hypothesis's probability by the likelihood ratio of
the behavior data it implies, :math:`e^{\Delta L_b}`, with :math:`\Delta L_b` the behavior
log-likelihood ratio of :class:`~topotrack.tracking.BehaviorTerm` (paper, "The Improved
Tracker"): for a track due for a behavior update (``update_interval`` seconds since its
last, its history spanning the model's window) and a hypothesis :math:`h` (a detection, or
the miss), the speed window :math:`x_h` is read from the track's states followed by the
state :math:`h` leads to (the ``updater``'s posterior, or the prediction for a miss), and

.. math::

    \Delta L_b(h) = \ln \sum_b e^{\kappa \ell_b(x_h)} \pi_b
                  - \ln \sum_b e^{\kappa \ell_b(x_h)} \pi^0_b ,

:math:`\pi` the track's behavior posterior so far, :math:`\pi^0` the prior. So a
hypothesis whose window agrees with the track's behavior history gains, one that
contradicts it loses, and a track without behavior history gains nothing, exactly as in our
MHT. The associator (GNN, JPDA, ...) then works on the changed probabilities; the wrapped
hypothesiser's normalisation is kept.

The posterior moves on when the tracker has chosen: at the track's next call the wrapper
reads the state the tracker appended at the due time and takes the posterior of the
hypothesis it holds (a single hypothesis's detection; for a JPDA mixture update, the
posteriors averaged with the hypotheses' weights; a prediction, the miss's).

Windows are read as the model was trained (:class:`~topotrack.tracking.BehaviorTerm`:
its window, sample times and reading; a smoothed reading re-filters the window under the
term's ``filter_motion``, which should be the Stone Soup tracker's transition model as ours,
e.g. :class:`~topotrack.tracking.ConstantVelocity` ``(noise_intensity=q)`` for Stone Soup's
``ConstantVelocity(q)`` on both axes). A track's states must come at one rate (Stone Soup's
trackers append one state per scan).

Examples
--------
>>> from stonesoup.hypothesiser.probability import PDAHypothesiser
>>> from stonesoup.models.transition.linear import (
...     CombinedLinearGaussianTransitionModel, ConstantVelocity)
>>> from stonesoup.predictor.kalman import KalmanPredictor
>>> from stonesoup.updater.kalman import KalmanUpdater
>>> from topotrack.datasets import load_behavior_models
>>> from topotrack.tracking import BehaviorTerm
>>> from topotrack.tracking import ConstantVelocity as OurCV
>>> q = 1.0
>>> predictor = KalmanPredictor(CombinedLinearGaussianTransitionModel(
...     [ConstantVelocity(q), ConstantVelocity(q)]))
>>> updater = KalmanUpdater(measurement_model=None)
>>> term = BehaviorTerm(model=load_behavior_models().get(features="persistence", window=10),
...                     filter_motion=OurCV(noise_intensity=q))
>>> hypothesiser = BehaviorHypothesiser(
...     hypothesiser=PDAHypothesiser(predictor, updater, clutter_spatial_density=1e-4,
...                                  prob_detect=0.9),
...     updater=updater, behavior=term)
>>> hypothesiser.behavior.window
10.0
"""

from __future__ import annotations

import weakref
from typing import NamedTuple

import numpy as np
from stonesoup.base import Property
from stonesoup.hypothesiser.base import Hypothesiser
from stonesoup.types.hypothesis import SingleHypothesis, SingleProbabilityHypothesis
from stonesoup.types.multihypothesis import MultipleHypothesis
from stonesoup.types.numeric import Probability
from stonesoup.types.prediction import Prediction
from stonesoup.types.update import Update
from stonesoup.updater.base import Updater

from topotrack._validation import ParameterError

from .behavior_term import BehaviorTerm
from .stonesoup import POSITION_MAPPING, VELOCITY_MAPPING

__all__ = ["BehaviorHypothesiser", "TrackBehavior"]

_TOL = 1e-6  # seconds


class TrackBehavior(NamedTuple):
    """The wrapper's behavior state of one Stone Soup track.

    Attributes
    ----------
    last_update : datetime.datetime
        The track's last behavior update (its first state's time at first).
    posterior : (2,) array
        :math:`p(b \\mid \\text{the track's behavior data})` over (normal, speeder).
    pending : tuple or None
        ``(timestamp, {id(detection) or None: (detection, posterior)})`` of the last due
        scan, until the tracker's choice is read.
    scores : dict
        ``{id(detection) or None: llr}`` of the last due scan (for inspection).
    """

    last_update: object
    posterior: np.ndarray
    pending: tuple | None = None
    scores: dict | None = None

    @property
    def p_speeder(self):
        """:math:`P(\\text{speeder})`."""
        return float(self.posterior[1])


class BehaviorHypothesiser(Hypothesiser):
    """Adds the behavior log-likelihood ratio to the hypotheses of a Stone Soup hypothesiser.

    See the module. ``hypothesise`` returns the wrapped hypothesiser's
    ``MultipleHypothesis`` with each probability multiplied by :math:`e^{\\Delta L_b}` on a
    due scan (unchanged otherwise), renormalised when the wrapped one normalises.
    """

    hypothesiser: Hypothesiser = Property(
        doc="The wrapped hypothesiser; its hypotheses must carry probabilities "
            "(e.g. PDAHypothesiser).")
    updater: Updater = Property(
        doc="Updater giving each detection hypothesis's posterior state (the tracker's).")
    behavior: BehaviorTerm = Property(
        doc="The behavior term (topotrack.tracking.BehaviorTerm): model, update interval, "
            "window, prior and reading.")
    position_mapping: tuple = Property(default=POSITION_MAPPING,
                                       doc="Indices of x, y in the state vector.")
    velocity_mapping: tuple = Property(default=VELOCITY_MAPPING,
                                       doc="Indices of the x, y velocities in the state vector.")

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        if not isinstance(self.behavior, BehaviorTerm):
            raise ParameterError(f"behavior must be a topotrack BehaviorTerm, got "
                                 f"{type(self.behavior).__name__}")  # fmt: skip
        if not isinstance(self.hypothesiser, Hypothesiser):
            raise ParameterError(f"hypothesiser must be a Stone Soup Hypothesiser, got "
                                 f"{type(self.hypothesiser).__name__}")  # fmt: skip
        self._index = [*self.position_mapping, *self.velocity_mapping]
        self._tracks = weakref.WeakKeyDictionary()

    # ---------------------------------------------------------------- state
    def track_behavior(self, track):
        """The :class:`TrackBehavior` of ``track`` (the tracker's last choice read)."""
        state = self._tracks.get(track)
        if state is None:
            state = TrackBehavior(track.states[0].timestamp, self.behavior.prior.copy())
        if state.pending is not None:
            state = self._resolve(track, state)
        self._tracks[track] = state
        return state

    def stored_behavior(self, track):
        """The stored :class:`TrackBehavior` of ``track`` as it is (None if never seen), its
        ``pending`` choice not yet read (:meth:`track_behavior` reads it)."""
        return self._tracks.get(track)

    def _resolve(self, track, state):
        when, posteriors = state.pending
        chosen = next((s for s in reversed(track.states) if s.timestamp == when), None)
        if chosen is None:  # the tracker did not update the track then: try again later
            return state._replace(pending=None)
        post = None
        if isinstance(chosen, Update):
            h = chosen.hypothesis
            if isinstance(h, MultipleHypothesis):
                w = np.array([float(x.probability) for x in h])
                rows = [posteriors.get(id(x.measurement) if x else None) for x in h]
                if all(r is not None for r in rows) and w.sum() > 0:
                    post = sum(wi * r[1] for wi, r in zip(w, rows, strict=True)) / w.sum()
            elif isinstance(h, SingleHypothesis):
                got = posteriors.get(id(h.measurement) if h else None)
                post = None if got is None else got[1]
        elif isinstance(chosen, Prediction):
            got = posteriors.get(None)
            post = None if got is None else got[1]
        if post is None:
            return state._replace(pending=None)
        return TrackBehavior(when, np.asarray(post, dtype=float), None, state.scores)

    # ---------------------------------------------------------------- windows
    def _window(self, track, timestamp, last):
        """``(times (w,), means (w, 4), covariances (w, 4, 4))`` of the track's window
        ending with ``last`` (the hypothesis's posterior state), or None if too short."""
        window = self.behavior.window
        states = [*track.states, last]
        t_end = last.timestamp
        span = [s for s in states if (t_end - s.timestamp).total_seconds() <= window + _TOL]
        times = np.array([(s.timestamp - t_end).total_seconds() for s in span])
        if times.size < 2 or times[-1] - times[0] < window - _TOL:
            return None
        idx = self._index
        means = np.array([np.asarray(s.state_vector, dtype=float).ravel()[idx] for s in span])
        covs = np.array([np.asarray(s.covar, dtype=float)[np.ix_(idx, idx)] for s in span])
        return times, means, covs

    def _llrs(self, posterior, windows):
        """``[(llr, posterior)]`` of each window under the behavior term."""
        term = self.behavior
        if term.smoother is None:
            return [term.step(posterior, t, m) for t, m, _ in windows]
        out = []
        for times, means, covs in windows:
            steps = np.diff(times)
            if np.ptp(steps) > _TOL:
                raise ParameterError(f"track must have one state per scan at one rate to read "
                                     f"a smoothed behavior window, got state spacings "
                                     f"{steps.tolist()!r:.80}")  # fmt: skip
            speeds = term.smoother.window_speeds(float(steps[0]), means[None], covs[None])[0]
            pseudo = np.zeros((speeds.size, 4))
            pseudo[:, 2] = speeds  # track_speeds reads the speed back
            out.append(term.step(posterior, times, pseudo))
        return out

    # ---------------------------------------------------------------- the call
    def hypothesise(self, track, detections, timestamp, **kwargs):
        hypotheses = self.hypothesiser.hypothesise(track, detections, timestamp, **kwargs)
        single = list(hypotheses)
        if any(not isinstance(h, SingleProbabilityHypothesis) for h in single):
            raise ParameterError(
                "hypothesiser must give probability hypotheses (e.g. PDAHypothesiser: the "
                "behavior likelihood ratio multiplies a probability; a distance is no "
                f"likelihood), got {type(single[0]).__name__ if single else 'none'}"
            )
        state = self.track_behavior(track)
        due = (timestamp - state.last_update).total_seconds() >= \
            self.behavior.update_interval - 1e-9
        if not due or not single:
            return hypotheses
        posts = [self.updater.update(h) if h else h.prediction for h in single]
        windows = [self._window(track, timestamp, p) for p in posts]
        if any(w is None for w in windows):
            return hypotheses  # younger than a window: try again next scan
        results = self._llrs(state.posterior, windows)
        pending, scores = {}, {}
        for h, (llr, post) in zip(single, results, strict=True):
            key = id(h.measurement) if h else None
            h.probability = Probability(h.probability) * Probability(llr, log_value=True)
            pending[key] = (h.measurement if h else None, post)
            scores[key] = llr
        if getattr(hypotheses, "normalise", False):
            hypotheses.normalise_probabilities(total_weight=hypotheses.total_weight)
        self._tracks[track] = state._replace(pending=(timestamp, pending), scores=scores)
        return hypotheses
