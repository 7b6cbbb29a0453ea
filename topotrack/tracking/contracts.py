r"""The written contracts between the tracker's parts: the few members each part must have.

A tracker is composed from parts (:func:`~topotrack.tracking.builder.build_tracker`,
:class:`~topotrack.tracking.mht.MultipleHypothesisTracker`), as in Stone Soup: each part is
passed in, and anything that has the members below plugs in. Each contract is a
:class:`typing.Protocol`; :func:`check_part` checks an object against one when a tracker, a
filter or a simulator is built, and names what is missing, so a wrong part fails at once
with its name instead of deep inside a run.

* :class:`MeasurementModel`: predicted measurement, Jacobian, noise, residual (angle
  wrapping where it applies) and canonical form, clutter rate and volume, detection model,
  back-projection (a track's start), and the noisy simulation with a generator (the one
  owner of its noise). :class:`~topotrack.tracking.AirborneEOSensor` (the paper's),
  :class:`~topotrack.tracking.CartesianSensor`, :class:`~topotrack.tracking.RangeBearingSensor`.
* :class:`DetectionModel`: :math:`P_D` at a speed and its mean over a velocity law.
  :class:`~topotrack.tracking.SpeedDetectionModel`,
  :class:`~topotrack.tracking.ConstantDetection`.
* :class:`MotionModel`: transition :math:`F(\Delta t)` and process noise
  :math:`Q(\Delta t)`. :class:`~topotrack.tracking.ConstantVelocity`,
  :class:`~topotrack.tracking.DampedVelocity`.
* :class:`ModeModel`: the stopped mode's switching probabilities, prediction and mean
  :math:`P_D`. :class:`~topotrack.tracking.StoppedMode`.
* :class:`TerrainModel`: ground height and its gradient (the EO sensor's elevation data).
  :class:`~topotrack.tracking.PlanarTerrain`.

A measurement model may also offer ``compiled_model(t)``, its code and numbers for the
filter's compiled pass (:mod:`topotrack.tracking._scan`; the shipped models do); without it
the filter calls ``measure``, ``jacobian`` and ``residual`` on stacked arrays, with the same
results to rounding.

Score terms are :class:`~topotrack.tracking.scoring.ScoreTerm` subclasses (the tracker
calls :meth:`~topotrack.tracking.scoring.ScoreTerm.birth`,
:meth:`~topotrack.tracking.scoring.ScoreTerm.score_children` and
:meth:`~topotrack.tracking.scoring.ScoreTerm.same_state`).

States are :math:`x = (p_x, p_y, v_x, v_y)` in metres and metres per second on the ground
plane; a measurement is a vector of ``ndim_measurement`` numbers.

Examples
--------
A model satisfies a contract by having its members:

>>> from topotrack.tracking import CartesianSensor, DampedVelocity
>>> isinstance(CartesianSensor(), MeasurementModel), isinstance(DampedVelocity(), MotionModel)
(True, True)
>>> check_part(DampedVelocity(), MeasurementModel, "sensor")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
topotrack._validation.ParameterError: sensor must be a measurement model ... back_project, ...
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from topotrack._validation import ParameterError

__all__ = [
    "DetectionModel",
    "MeasurementModel",
    "ModeModel",
    "MotionModel",
    "TerrainModel",
    "check_part",
]


@runtime_checkable
class DetectionModel(Protocol):
    """What the tracker asks of a detection model (:mod:`~topotrack.tracking.detection`)."""

    def pd(self, speed):
        """:math:`P_D` (same shape) at speeds ``speed`` (m/s, >= 0)."""

    def expected(self, velocity_mean, velocity_covariance):
        """Mean :math:`P_D` (...) over velocity laws :math:`N(\\mu, \\Sigma)`.

        ``velocity_mean`` (..., 2), ``velocity_covariance`` (..., 2, 2).
        """


@runtime_checkable
class MotionModel(Protocol):
    """A linear-Gaussian motion model :math:`x_{k+1} = F x_k + w`, :math:`w \\sim N(0, Q)`."""

    def transition(self, dt):
        """:math:`F` (4, 4) over ``dt`` >= 0 seconds."""

    def covariance(self, dt):
        """:math:`Q` (4, 4) over ``dt`` >= 0 seconds."""


@runtime_checkable
class ModeModel(Protocol):
    """A second motion mode (the stopped mode, :class:`~topotrack.tracking.StoppedMode`)."""

    def transitions(self, dt, *, seen_speed=None, since_seen=None):
        """``(pi_ms, pi_sm)`` (k,): probabilities of entering and of leaving the mode."""

    def predict(self, mean, cov, dt):
        """The mode's prediction ``(mean (k, 4), cov (k, 4, 4))`` over ``dt`` (k,) seconds."""

    def detection_probability(self, detection):
        """Mean :math:`P_D` of a target in this mode under ``detection`` (a float)."""


@runtime_checkable
class TerrainModel(Protocol):
    """Ground height :math:`g(x, y)` in metres and its gradient."""

    def height(self, x, y):
        """:math:`g(x, y)`, broadcasting."""

    def gradient(self, x, y):
        """``(dg/dx, dg/dy)``, each broadcast like ``x``."""


@runtime_checkable
class MeasurementModel(Protocol):
    r"""What the tracker, the scan simulator and the behavior training ask of a sensor.

    The measurement of a ground target at state :math:`x` at time :math:`t` is
    :math:`z = h_t(x) + v`, :math:`v \sim N(0, L L^T)`; false alarms are a Poisson number
    (mean ``clutter_rate`` per frame) uniform over a region of measurement space of size
    :meth:`volume`, so their density is ``clutter_rate / volume``.

    Attributes
    ----------
    ndim_measurement : int
        Length of a measurement.
    frame_rate : float
        Frames per second of the simulated scans.
    clutter_rate : float
        Mean false alarms per frame.
    detection : DetectionModel
    noise_cholesky : (m, m) array
        :math:`L`, lower triangular.
    """

    ndim_measurement: int
    frame_rate: float
    clutter_rate: float
    detection: DetectionModel

    @property
    def noise_cholesky(self):
        """:math:`L` (m, m), lower triangular, :math:`L L^T` the measurement noise."""

    def measure(self, states, t):
        """:math:`h_t(x)` (..., m) of states (..., 4), noise-free."""

    def jacobian(self, states, t):
        """:math:`\\partial h_t / \\partial x` (..., m, 4) of states (..., 4)."""

    def canonical(self, measurements):
        """The same measurements (..., m) in the model's canonical range (angles wrapped)."""

    def residual(self, measured, predicted):
        """Measurement minus prediction (..., m), angles wrapped where the model has them."""

    def back_project(self, measurements, t):
        """Ground positions (..., 2) that measurements (..., m) see (a track's start)."""

    def volume(self, t):
        """Size of the clutter region in measurement units (rad^2, m^2, rad m)."""

    def sample_clutter(self, t, rng):
        """A Poisson(``clutter_rate``) number of false alarms (k, m), uniform in the region."""

    def simulate(self, points, t, rng):
        """Noisy measurements (k, m) of ground points (k, 2), or (k, 3) with their height.

        The one place the model's noise is drawn (from ``rng``); angles may be left outside
        their canonical range (:meth:`canonical` wraps them).
        """


_WHAT = {
    MeasurementModel: "a measurement model",
    DetectionModel: "a detection model",
    MotionModel: "a motion model",
    ModeModel: "a mode model",
    TerrainModel: "a terrain model",
}


def _members(protocol):
    names = set(getattr(protocol, "__annotations__", {}))
    for klass in protocol.__mro__:
        if klass in (Protocol, object) or klass.__name__ == "Generic":
            continue
        names |= {n for n in vars(klass) if not n.startswith("_")}
    return sorted(names)


def check_part(value, protocol, name):
    """Return ``value`` if it has every member of ``protocol``; else a :class:`ParameterError`.

    The error names the parameter (``name``), the contract and the members ``value`` lacks.
    ``protocol`` is one of this module's contracts (a :class:`typing.Protocol` class).

    Examples
    --------
    >>> from topotrack.tracking import ConstantVelocity
    >>> check_part(ConstantVelocity(), MotionModel, "motion").noise_intensity
    1.0
    >>> check_part(None, MotionModel, "motion")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: motion must be a motion model ... covariance, transition
    """
    if not (isinstance(protocol, type) and getattr(protocol, "_is_protocol", False)):
        raise ParameterError(f"protocol must be a contract (a typing.Protocol class such as "
                             f"MotionModel), got {type(protocol).__name__} {protocol!r:.60}")
    if not isinstance(name, str) or not name:
        raise ParameterError(f"name must be the parameter's name (a non-empty str), got "
                             f"{type(name).__name__} {name!r:.60}")  # fmt: skip
    missing = [m for m in _members(protocol) if not hasattr(value, m)]
    if missing:
        text = repr(value)
        text = text if len(text) <= 60 else text[:57] + "..."
        raise ParameterError(
            f"{name} must be {_WHAT.get(protocol, protocol.__name__)} (the {protocol.__name__} "
            f"contract of topotrack.tracking.contracts), got {type(value).__name__} {text} "
            f"without {', '.join(missing)}"
        )
    return value
