r"""Stone Soup in and out: its detections feed our tracker, its metrics judge our tracks.

`Stone Soup <https://stonesoup.readthedocs.io>`_ (dstl) is the framework most tracking
researchers compose trackers in. This module is the bridge, both ways (the optional extra
``pip install topotrack[stonesoup]``; Stone Soup is imported only when a function here needs
it, so ``topotrack`` imports without it):

* **detections in**: :func:`scans_from_detections` turns what a Stone Soup detector or
  detection simulator yields (``(timestamp, set of Detection)`` per scan) into our
  :class:`~topotrack.tracking.Scan` s and the measurement model that made them
  (:func:`sensor_from_stonesoup`): ``LinearGaussian`` on the positions becomes a
  :class:`~topotrack.tracking.CartesianSensor`, ``CartesianToBearingRange`` a
  :class:`~topotrack.tracking.RangeBearingSensor`, ``CartesianToElevationBearing`` (an
  airborne EO sensor whose platform position is each scan's ``translation_offset``) an
  :class:`ElevationBearingSensor`. Each scan keeps the true origin of its measurements
  (a ``TrueDetection``'s ground-truth path, ``Clutter``), so our verdict can judge them;
* **detections out**: :func:`detections_from_scans` and :func:`stonesoup_measurement_model`
  do the reverse for our own scans (the paper's EO scans fed to Stone Soup's trackers);
* **tracks out**: :func:`tracks_from_results` (the tracker's per-scan output, by output id)
  and :func:`tracks_from_nodes` (the track histories of a hypothesis, e.g. the final best)
  give Stone Soup ``Track`` s whose updates hold the original ``Detection`` objects;
  :func:`paths_from_truth` and :func:`truth_positions` convert ground truth both ways;
* **tracks in**: :func:`nodes_from_tracks` reads a Stone Soup tracker's tracks as chains
  of :class:`HistoryNode` (which detection each update took), the form that
  :func:`~topotrack.tracking.metrics.history_verdict` judges;
* **metrics**: :func:`stonesoup_metrics` runs Stone Soup's OSPA and SIAP metric generators.

The behavior term as a Stone Soup hypothesiser wrapper is
:class:`~topotrack.tracking.stonesoup_behavior.BehaviorHypothesiser`.

**States.** Stone Soup orders a planar constant-velocity state :math:`(x, \dot x, y, \dot y)`
(:data:`POSITION_MAPPING` = (0, 2), :data:`VELOCITY_MAPPING` = (1, 3)); ours is
:math:`(p_x, p_y, v_x, v_y)`. The elevation-bearing model needs a height: its states are
:math:`(x, \dot x, y, \dot y, z, \dot z)` with the target on flat ground at
``ground_height`` (``mapping=(0, 2, 4)``). Times are seconds since ``start`` (default the
first scan's timestamp).

**Measurements** keep Stone Soup's order: (x, y) in metres, (bearing, range), and
(elevation, bearing) for the EO model (our :class:`~topotrack.tracking.AirborneEOSensor`
measures (azimuth, elevation): :func:`detections_from_scans` swaps them). Models with a
rotation offset are refused: bearings would be relative to the sensor's heading.

Examples
--------
>>> import datetime
>>> from stonesoup.models.measurement.linear import LinearGaussian
>>> from stonesoup.types.detection import Clutter, Detection
>>> model = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.diag([4.0, 1.0]))
>>> t0 = datetime.datetime(2026, 1, 1)
>>> dets = [(t0, {Detection([[3.0], [4.0]], timestamp=t0, measurement_model=model)}),
...         (t0 + datetime.timedelta(seconds=0.5),
...          {Clutter([[9.0], [1.0]], timestamp=t0 + datetime.timedelta(seconds=0.5),
...                   measurement_model=model)})]
>>> out = scans_from_detections(dets, clutter_rate=1.0, clutter_volume=1e4)
>>> out.sensor
CartesianSensor(covariance=[[4.0, 0.0], [0.0, 1.0]], frame_rate=2, clutter_rate=1)
>>> [s.time for s in out.scans], out.scans[1].origins.tolist(), out.scans[0].volume
([0.0, 0.5], [-1], 10000.0)
"""

from __future__ import annotations

import datetime
import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_generator,
    check_integer_array,
    check_positive,
    check_probability,
    check_real,
    check_spd,
)

from .contracts import DetectionModel, MeasurementModel, check_part
from .detection import ConstantDetection
from .measurements import CLUTTER, Scan
from .planar import CartesianSensor, RangeBearingSensor
from .sensor import MAX_CLUTTER_RATE, AirborneEOSensor, wrap_angle

__all__ = [
    "POSITION_MAPPING",
    "UNKNOWN_ORIGIN",
    "VELOCITY_MAPPING",
    "ConvertedScans",
    "ElevationBearingSensor",
    "HistoryNode",
    "StoneSoupMetrics",
    "clutter_of",
    "detections_from_scans",
    "nodes_from_tracks",
    "paths_from_truth",
    "scans_from_detections",
    "sensor_from_stonesoup",
    "stonesoup_measurement_model",
    "stonesoup_metrics",
    "stonesoup_state",
    "tracks_from_nodes",
    "track_order",
    "tracks_from_results",
    "truth_positions",
]

POSITION_MAPPING = (0, 2)
"""Indices of :math:`(x, y)` in a Stone Soup constant-velocity state."""

VELOCITY_MAPPING = (1, 3)
"""Indices of :math:`(\\dot x, \\dot y)` in a Stone Soup constant-velocity state."""

UNKNOWN_ORIGIN = -2
"""Origin of a plain ``Detection`` (neither ``TrueDetection`` nor ``Clutter``): unknown."""

_LOG_MAX_FLOAT = math.log(np.finfo(float).max)
_OURS = (0, 2, 1, 3)  # Stone Soup (x, vx, y, vy) indices of our (px, py, vx, vy)


def _require_stonesoup():
    try:
        import stonesoup  # noqa: F401
    except ImportError as err:  # pragma: no cover - the test environment has it
        raise ImportError(
            "Stone Soup is needed for topotrack.tracking.stonesoup: pip install "
            "'topotrack[stonesoup]'"
        ) from err


def _seconds(timestamp, start):
    if not isinstance(timestamp, datetime.datetime):
        raise ParameterError(f"timestamps must be datetime.datetime objects, got "
                             f"{type(timestamp).__name__} {timestamp!r:.60}")  # fmt: skip
    return (timestamp - start).total_seconds()


def _timestamp(t, start):
    return start + datetime.timedelta(seconds=float(t))


def _check_start(start, name="start", *, optional=True):
    """``start`` if it is a ``datetime.datetime`` (or None, where ``optional``)."""
    if (start is None and optional) or isinstance(start, datetime.datetime):
        return start
    raise ParameterError(f"{name} must be a datetime.datetime (the time that is 0 s), got "
                         f"{type(start).__name__} {start!r:.60}")  # fmt: skip


def _check_index_pair(value, name):
    """``value`` as a tuple of two distinct state indices >= 0 (a mapping: x, y in order)."""
    arr = check_integer_array(value, name, ndim=1, minimum=0)
    if arr.shape != (2,) or arr[0] == arr[1]:
        raise ParameterError(f"{name} must be two distinct state indices (x, y), got "
                             f"{arr.tolist()}")  # fmt: skip
    return tuple(int(i) for i in arr)


def _check_iterable(value, name, what):
    """``value`` if it is an iterable (not a str): ``what`` says of what."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise ParameterError(f"{name} must be {what}, got {type(value).__name__} "
                             f"{value!r:.60}")  # fmt: skip
    return value


def _check_converted(converted, name="converted", *, optional=False):
    if (converted is None and optional) or isinstance(converted, ConvertedScans):
        return converted
    raise ParameterError(f"{name} must be a ConvertedScans (from scans_from_detections), got "
                         f"{type(converted).__name__}")  # fmt: skip


# --------------------------------------------------------------- the EO model
class ElevationBearingSensor:
    r"""An airborne EO sensor measuring elevation and bearing from a platform at known places.

    The measurement model of Stone Soup's ``CartesianToElevationBearing``, as our
    :class:`~topotrack.tracking.contracts.MeasurementModel`: a ground target at
    :math:`(p_x, p_y)` on flat ground at height :math:`g` (``ground_height``), seen from the
    platform at :math:`s(t)`, with :math:`d = (p_x, p_y, g) - s(t)`,

    .. math::

        h_t(x) = \begin{pmatrix} \operatorname{atan2}(d_z, \sqrt{d_x^2 + d_y^2}) \\
                 \operatorname{atan2}(d_y, d_x) \end{pmatrix} + v,
        \qquad v \sim \mathcal N(0, \Sigma),

    elevation (negative, looking down) then bearing counter-clockwise from east, radians:
    Stone Soup's order (:class:`~topotrack.tracking.AirborneEOSensor` is the same geometry
    in the order (azimuth, elevation), on an orbit). The platform position :math:`s(t)` is
    interpolated linearly between the ``platform_times`` given (Stone Soup's detections
    carry it as each scan's model's ``translation_offset``). False alarms are a Poisson
    number with mean ``clutter_rate`` uniform over the angular box that bounds the square
    ground footprint, whose area in rad^2 is :meth:`volume`.

    Parameters
    ----------
    platform_times : (n,) array
        Seconds, strictly increasing (one time: a platform that stands still).
    platform_positions : (n, 3) array
        :math:`s` at those times, metres, above ``ground_height``.
    covariance : (2, 2) array
        :math:`\Sigma`, rad^2 (elevation, bearing).
    ground_height : float, default=0.0
        :math:`g`, metres.
    frame_rate : float, default=1.0
        Frames per second of simulated scans.
    clutter_rate : float, default=1.0
    center : (2,) float, default=(0, 0)
    footprint_half_width : float, default=300.0
        Metres.
    detection : DetectionModel, optional
        Default :class:`~topotrack.tracking.ConstantDetection` ().

    Examples
    --------
    >>> s = ElevationBearingSensor(platform_times=[0.0], platform_positions=[[4000.0, 0, 3000]],
    ...                            covariance=np.eye(2) * 1e-8)
    >>> np.round(s.measure(np.zeros((1, 4)), 0.0), 4)
    array([[-0.6435,  3.1416]])
    >>> np.round(s.back_project(s.measure(np.array([[10.0, -5.0, 0, 0]]), 0.0), 0.0), 6)
    array([[10., -5.]])
    """

    ndim_measurement = 2

    def __init__(self, *, platform_times, platform_positions, covariance, ground_height=0.0,
                 frame_rate=1.0, clutter_rate=1.0, center=(0.0, 0.0),
                 footprint_half_width=300.0, detection=None):
        t = check_array(platform_times, "platform_times", ndim=1)
        if t.size == 0 or np.any(np.diff(t) <= 0):
            raise ParameterError(f"platform_times must be a non-empty, strictly increasing "
                                 f"array of seconds, got {t!r:.80}")  # fmt: skip
        p = check_array(platform_positions, "platform_positions", shape=(t.size, 3))
        self.ground_height = check_real(ground_height, "ground_height")
        if np.any(p[:, 2] <= self.ground_height):
            raise ParameterError(f"platform_positions must be above the ground (height > "
                                 f"ground_height = {self.ground_height:g} m), got heights "
                                 f"{p[:, 2]!r:.80}")  # fmt: skip
        self.platform_times, self.platform_positions = t, p
        self.covariance = check_spd(covariance, "covariance", ndim=2, size=2)
        self._cholesky = np.linalg.cholesky(self.covariance)
        self.frame_rate = check_real(frame_rate, "frame_rate", minimum=0.0, open_minimum=True)
        self.clutter_rate = check_real(clutter_rate, "clutter_rate", minimum=0.0,
                                       maximum=MAX_CLUTTER_RATE)  # fmt: skip
        self.center = check_array(center, "center", shape=(2,))
        self.footprint_half_width = check_positive(footprint_half_width, "footprint_half_width")
        self.detection = ConstantDetection() if detection is None else check_part(
            detection, DetectionModel, "detection")

    def __repr__(self):
        return (f"ElevationBearingSensor({self.platform_times.size} platform positions, "
                f"sigma=({math.sqrt(self.covariance[0, 0]):.3g}, "
                f"{math.sqrt(self.covariance[1, 1]):.3g}) rad, clutter_rate="
                f"{self.clutter_rate:g})")

    @property
    def noise_cholesky(self):
        """:math:`L` with :math:`L L^T = \\Sigma`, lower triangular (2, 2)."""
        return self._cholesky.copy()

    def platform_position(self, t):
        """:math:`s(t)` (3,), linear between the platform times (``t`` within their span)."""
        t = check_real(t, "t")
        times = self.platform_times
        if times.size == 1:
            return self.platform_positions[0].copy()
        tol = 1e-6 * (1.0 + abs(t))
        if not times[0] - tol <= t <= times[-1] + tol:
            raise ParameterError(f"t must lie within the platform's times [{times[0]:g}, "
                                 f"{times[-1]:g}] s, got {t!r}")  # fmt: skip
        return np.array([np.interp(t, times, self.platform_positions[:, c]) for c in range(3)])

    def _deltas(self, xy, t):
        s = self.platform_position(t)
        xy = np.asarray(xy, dtype=float)
        return xy[..., 0] - s[0], xy[..., 1] - s[1], np.full(xy.shape[:-1], self.ground_height
                                                             - s[2])

    def _angles(self, xy, t):
        dx, dy, dz = self._deltas(xy, t)
        return np.stack([np.arctan2(dz, np.hypot(dx, dy)), np.arctan2(dy, dx)], axis=-1)

    @staticmethod
    def _states(states):
        states = check_array(states, "states")
        if states.shape[-1:] != (4,):
            raise ParameterError(f"states must have shape (..., 4), got shape {states.shape}")
        return states

    def measure(self, states, t):
        """:math:`h_t(x)` (elevation, bearing) of states (..., 4): (..., 2)."""
        return self._angles(self._states(states)[..., :2], t)

    def jacobian(self, states, t):
        r""":math:`\partial h_t / \partial x` (..., 2, 4) of states (..., 4).

        With :math:`\rho^2 = d_x^2 + d_y^2`, :math:`r^2 = \rho^2 + d_z^2`:
        :math:`\partial\,\mathrm{el}/\partial p = -d_z (d_x, d_y) / (\rho r^2)`,
        :math:`\partial\,\mathrm{b}/\partial p = (-d_y, d_x) / \rho^2`; velocity columns 0.
        Defined away from the point straight below the platform.
        """
        dx, dy, dz = self._deltas(self._states(states)[..., :2], t)
        rho2 = dx**2 + dy**2
        if np.any(rho2 == 0):
            raise ParameterError("states must not stand straight below the platform (the "
                                 "bearing is undefined there), got such a state")
        rho = np.sqrt(rho2)
        r2 = rho2 + dz**2
        J = np.zeros(dx.shape + (2, 4))
        J[..., 0, 0] = -dz * dx / (rho * r2)
        J[..., 0, 1] = -dz * dy / (rho * r2)
        J[..., 1, 0] = -dy / rho2
        J[..., 1, 1] = dx / rho2
        return J

    @staticmethod
    def canonical(measurements):
        """The same (elevation, bearing) measurements, the bearing wrapped to [-pi, pi)."""
        z = np.array(measurements, dtype=float)
        z[..., 1] = wrap_angle(z[..., 1])
        return z

    def residual(self, measured, predicted):
        """Measurement minus prediction, bearing wrapped (:meth:`canonical`)."""
        return self.canonical(np.asarray(measured, dtype=float)
                              - np.asarray(predicted, dtype=float))

    def back_project(self, measurements, t):
        r"""Ground points (..., 2) on the plane :math:`z = g` seen at (elevation, bearing).

        The line of sight :math:`s + \lambda u`, :math:`u = (\cos e \cos b, \cos e \sin b,
        \sin e)`, meets the ground at :math:`\lambda = (g - s_z) / \sin e` (``e < 0``).
        """
        z = check_array(measurements, "measurements")
        if z.shape[-1:] != (2,) or np.any(z[..., 0] >= 0):
            raise ParameterError(f"measurements must be (elevation < 0, bearing) rows of shape "
                                 f"(..., 2) (looking down), got {z!r:.80}")  # fmt: skip
        e, b = z[..., 0], z[..., 1]
        s = self.platform_position(t)
        lam = (self.ground_height - s[2]) / np.sin(e)
        return np.stack([s[0] + lam * np.cos(e) * np.cos(b), s[1] + lam * np.cos(e) * np.sin(b)],
                        axis=-1)

    def footprint_box(self, t):
        """``(b_centre, b_lo, b_hi, el_lo, el_hi)``: the angular box of the ground footprint.

        Bearings are offsets from ``b_centre`` (the footprint centre's bearing).
        """
        w = self.footprint_half_width
        corners = self.center + np.array([[-w, -w], [w, -w], [w, w], [-w, w]])
        ang = self._angles(corners, t)
        b_c = float(self._angles(self.center, t)[1])
        off = wrap_angle(ang[:, 1] - b_c)
        return b_c, float(off.min()), float(off.max()), float(ang[:, 0].min()), float(
            ang[:, 0].max())

    def volume(self, t):
        """Area (rad^2) of the angular footprint box at ``t``."""
        _, lo, hi, elo, ehi = self.footprint_box(t)
        return (hi - lo) * (ehi - elo)

    def sample_clutter(self, t, rng):
        """A Poisson(``clutter_rate``) number of false alarms (k, 2), uniform in the box."""
        b_c, lo, hi, elo, ehi = self.footprint_box(t)
        k = int(check_generator(rng).poisson(self.clutter_rate))
        el = rng.uniform(elo, ehi, size=k)
        b = wrap_angle(b_c + rng.uniform(lo, hi, size=k))
        return np.column_stack([el, b])

    def simulate(self, points, t, rng):
        """Noisy (elevation, bearing) (k, 2) of ground points (k, 2) or (k, 3).

        A third column is ignored: the targets stand on the flat ground of this model.
        """
        p = check_array(points, "points", ndim=2)
        if p.shape[1] not in (2, 3):
            raise ParameterError(f"points must have shape (k, 2) or (k, 3), got shape {p.shape}")
        if not isinstance(rng, np.random.Generator):
            raise ParameterError(f"rng must be a numpy.random.Generator, got "
                                 f"{type(rng).__name__} {rng!r:.60}")  # fmt: skip
        z = self._angles(p[:, :2], t)
        return z + rng.standard_normal(z.shape) @ self._cholesky.T


# --------------------------------------------------------------- models both ways
def _no_rotation(model, name):
    rot = getattr(model, "rotation_offset", None)
    if rot is not None and np.any(np.asarray(rot, dtype=float) != 0):
        raise ParameterError(
            f"{name} must have no rotation_offset (bearings relative to a rotated sensor are "
            f"not converted), got rotation_offset {np.asarray(rot, dtype=float).ravel().tolist()}"
        )


def _offset(model, n):
    off = getattr(model, "translation_offset", None)
    if off is None:
        return np.zeros(n)
    return np.asarray(off, dtype=float).ravel()[:n]


def _check_mapping(model, expected, name):
    mapping = tuple(int(m) for m in model.mapping)
    if mapping != tuple(expected):
        raise ParameterError(f"{name}.mapping must be {tuple(expected)} (the state's x, y"
                             f"{', z' if len(expected) == 3 else ''} in that order: "
                             f"position_mapping), got {mapping}")  # fmt: skip
    return mapping


def sensor_from_stonesoup(model, *, clutter_rate, detection_probability=0.9, frame_rate=1.0,
                          platform_times=None, platform_positions=None,
                          position_mapping=POSITION_MAPPING, ground_height=0.0,
                          center=(0.0, 0.0), footprint_half_width=300.0):
    r"""Our measurement model for a Stone Soup measurement model.

    ===================================  ================================================
    Stone Soup                           topotrack
    ===================================  ================================================
    ``LinearGaussian`` (x, y)            :class:`~topotrack.tracking.CartesianSensor`
    ``CartesianToBearingRange``          :class:`~topotrack.tracking.RangeBearingSensor`
    ``CartesianToElevationBearing``      :class:`ElevationBearingSensor`
    ===================================  ================================================

    Parameters
    ----------
    model : stonesoup.models.measurement.MeasurementModel
        Its ``mapping`` must pick the state's (x, y) (``position_mapping``; (x, y, z) with
        z at index ``position_mapping[1] + 2`` for elevation-bearing), without a rotation
        offset; a bearing-range model's noise must be diagonal.
    clutter_rate : float
        Mean false alarms per scan.
    detection_probability : float, default=0.9
        :math:`P_D` (:class:`~topotrack.tracking.ConstantDetection`).
    frame_rate : float, default=1.0
        Frames per second (what :func:`~topotrack.tracking.simulate_scans` would use).
    platform_times, platform_positions : arrays, optional
        Elevation-bearing only: where the platform was when (default: the model's
        ``translation_offset``, standing still).
    position_mapping : (2,) int, default=(0, 2)
    ground_height : float, default=0.0
        Elevation-bearing only: the flat ground's height (the state's z).
    center, footprint_half_width
        The footprint square the false alarms are simulated over.

    Returns
    -------
    MeasurementModel
    """
    _require_stonesoup()
    from stonesoup.models.measurement.linear import LinearGaussian
    from stonesoup.models.measurement.nonlinear import (
        CartesianToBearingRange,
        CartesianToElevationBearing,
    )

    name = type(model).__name__
    if not (callable(getattr(model, "covar", None)) and hasattr(model, "mapping")):
        raise ParameterError(f"model must be a Stone Soup measurement model (LinearGaussian, "
                             f"CartesianToBearingRange or CartesianToElevationBearing), got "
                             f"{name}")  # fmt: skip
    detection_probability = check_probability(detection_probability, "detection_probability",
                                              open_low=True, open_high=True)
    px, py = _check_index_pair(position_mapping, "position_mapping")
    common = dict(frame_rate=frame_rate, clutter_rate=clutter_rate, center=center,
                  footprint_half_width=footprint_half_width,
                  detection=ConstantDetection(probability=detection_probability))
    R = np.asarray(model.covar(), dtype=float)
    if isinstance(model, LinearGaussian):
        _check_mapping(model, (px, py), "model")
        return CartesianSensor(covariance=R, **common)
    if isinstance(model, CartesianToBearingRange):
        _check_mapping(model, (px, py), "model")
        _no_rotation(model, "model")
        if R[0, 1] != 0 or R[1, 0] != 0:
            raise ParameterError(f"model.noise_covar must be diagonal for a bearing-range "
                                 f"model (RangeBearingSensor), got {R.tolist()}")  # fmt: skip
        return RangeBearingSensor(position=_offset(model, 2), sigma_bearing=math.sqrt(R[0, 0]),
                                  sigma_range=math.sqrt(R[1, 1]), **common)
    if isinstance(model, CartesianToElevationBearing):
        _check_mapping(model, (px, py, py + 2), "model")
        _no_rotation(model, "model")
        if platform_times is None:
            platform_times, platform_positions = [0.0], [_offset(model, 3)]
        return ElevationBearingSensor(platform_times=platform_times,
                                      platform_positions=platform_positions, covariance=R,
                                      ground_height=ground_height, **common)
    raise ParameterError(f"model must be a LinearGaussian, CartesianToBearingRange or "
                         f"CartesianToElevationBearing measurement model, got {name}")


def stonesoup_measurement_model(sensor, t=0.0, *, ndim_state=None):
    """The Stone Soup measurement model of our ``sensor`` at time ``t`` (seconds).

    :class:`~topotrack.tracking.CartesianSensor` -> ``LinearGaussian`` (``ndim_state`` 4,
    mapping (0, 2)); :class:`~topotrack.tracking.RangeBearingSensor` ->
    ``CartesianToBearingRange``; :class:`~topotrack.tracking.AirborneEOSensor` (flat terrain)
    and :class:`ElevationBearingSensor` -> ``CartesianToElevationBearing`` (``ndim_state``
    6, mapping (0, 2, 4), ``translation_offset`` the platform position at ``t``). Stone Soup's
    measurement order is kept: an EO measurement of ours, (azimuth, elevation), is
    (elevation, bearing) there (:func:`detections_from_scans` swaps the columns).

    Examples
    --------
    >>> from topotrack.tracking import RangeBearingSensor
    >>> m = stonesoup_measurement_model(RangeBearingSensor(position=(5.0, 0.0)))
    >>> type(m).__name__, m.translation_offset.ravel().tolist()
    ('CartesianToBearingRange', [5.0, 0.0])
    """
    _require_stonesoup()
    from stonesoup.models.measurement.linear import LinearGaussian
    from stonesoup.models.measurement.nonlinear import (
        CartesianToBearingRange,
        CartesianToElevationBearing,
    )
    from stonesoup.types.array import StateVector

    check_part(sensor, MeasurementModel, "sensor")
    L = sensor.noise_cholesky
    R = L @ L.T
    if isinstance(sensor, CartesianSensor):
        return LinearGaussian(ndim_state=ndim_state or 4, mapping=POSITION_MAPPING, noise_covar=R)
    if isinstance(sensor, RangeBearingSensor):
        return CartesianToBearingRange(ndim_state=ndim_state or 4, mapping=POSITION_MAPPING,
                                       noise_covar=R,
                                       translation_offset=StateVector(list(sensor.position)))
    if isinstance(sensor, (AirborneEOSensor, ElevationBearingSensor)):
        if isinstance(sensor, AirborneEOSensor):
            slope = getattr(sensor.terrain, "slope", None)
            if slope is None or np.any(np.asarray(slope) != 0):
                raise ParameterError("sensor must see flat terrain (a PlanarTerrain without "
                                     f"slope) to become a Stone Soup model, got "
                                     f"{sensor.terrain!r}")  # fmt: skip
            R = R[::-1, ::-1]  # ours is (azimuth, elevation)
        return CartesianToElevationBearing(
            ndim_state=ndim_state or 6, mapping=(0, 2, 4), noise_covar=R,
            translation_offset=StateVector(list(sensor.platform_position(float(t)))))
    raise ParameterError(f"sensor must be a CartesianSensor, RangeBearingSensor, "
                         f"AirborneEOSensor or ElevationBearingSensor, got "
                         f"{type(sensor).__name__}")  # fmt: skip


# --------------------------------------------------------------- detections in
@dataclass(frozen=True, eq=False)
class ConvertedScans:
    """Stone Soup detections as our scans (:func:`scans_from_detections`).

    Attributes
    ----------
    scans : list of Scan
        One per Stone Soup scan, in time order; ``origins`` index ``paths`` (``CLUTTER`` for
        ``Clutter``, :data:`UNKNOWN_ORIGIN` for a plain ``Detection``).
    sensor : MeasurementModel
        The measurement model of the detections (:func:`sensor_from_stonesoup`).
    start : datetime.datetime
        The time that is 0 s.
    detections : list of list of Detection
        ``detections[k][j]`` is the Stone Soup detection of ``scans[k].measurements[j]``.
    paths : list of GroundTruthPath
        The ground-truth paths the detections came from, in the order of their indices.
    timestamps : list of datetime.datetime, optional
        The scans' Stone Soup timestamps (default ``start`` plus each scan's time).
    """

    scans: list
    sensor: object
    start: datetime.datetime
    detections: list
    paths: list
    timestamps: list = None
    index: dict = field(init=False, repr=False)

    def __post_init__(self):
        if self.timestamps is None:
            object.__setattr__(self, "timestamps", [_timestamp(s.time, self.start)
                                                    for s in self.scans])
        object.__setattr__(self, "index", {id(d): (k, j) for k, row in enumerate(self.detections)
                                           for j, d in enumerate(row)})

    def key(self, detection):
        """``(scan index, row)`` of a Stone Soup detection of these scans (None if not one)."""
        return self.index.get(id(detection))


def _scan_items(detections):
    """``[(timestamp, [detections])]`` from (timestamp, set) pairs or bare sets."""
    out = []
    for item in detections:
        if isinstance(item, tuple) and len(item) == 2 and isinstance(item[0], datetime.datetime):
            ts, dets = item
            dets = list(dets)
        else:
            dets = list(item)
            stamps = {d.timestamp for d in dets}
            if len(stamps) != 1:
                raise ParameterError(f"detections must be (timestamp, set of Detection) pairs, "
                                     f"or sets of detections sharing one timestamp; got a set "
                                     f"with {len(stamps)} timestamps")  # fmt: skip
            ts = stamps.pop()
        out.append((ts, dets))
    if not out:
        raise ParameterError("detections must hold at least one scan, got none")
    return out


def clutter_of(simulator):
    """``(clutter_rate, clutter_volume)`` of a Stone Soup ``SimpleDetectionSimulator``.

    The volume is the product of the widths of its ``meas_range`` (measurement units), so
    ``clutter_rate / clutter_volume`` is its ``clutter_spatial_density``.
    """
    if not all(hasattr(simulator, a) for a in ("clutter_rate", "meas_range")):
        raise ParameterError(f"simulator must be a Stone Soup SimpleDetectionSimulator (with "
                             f"clutter_rate and meas_range), got {type(simulator).__name__}")
    rate = check_real(simulator.clutter_rate, "simulator.clutter_rate", minimum=0.0)
    box = np.asarray(simulator.meas_range, dtype=float)
    return rate, float(np.prod(np.diff(box, axis=-1)))


def scans_from_detections(detections, *, clutter_rate, clutter_volume, detection_probability=0.9,
                          paths=None, start=None, position_mapping=POSITION_MAPPING,
                          ground_height=0.0, center=(0.0, 0.0), footprint_half_width=300.0):
    r"""Our scans and measurement model from what a Stone Soup detector yields.

    Parameters
    ----------
    detections : iterable
        Per scan ``(timestamp, set of Detection)`` (what Stone Soup detectors and detection
        simulators yield; their sets may be reused, so they are copied as they come) or a
        set of detections sharing one timestamp; in increasing time. Every detection carries
        its ``measurement_model`` (one kind and noise throughout; an elevation-bearing model's
        ``translation_offset``, the platform position, may change from scan to scan).
    clutter_rate : float
        Mean false alarms per scan (a ``SimpleDetectionSimulator``'s: :func:`clutter_of`).
    clutter_volume : float
        Size of the region of measurement space the false alarms fall in (m^2, rad m,
        rad^2): the tracker's false-alarm density is ``clutter_rate / clutter_volume``, the
        simulator's ``clutter_spatial_density``. Each scan's ``volume``.
    detection_probability : float, default=0.9
        :math:`P_D` of the targets.
    paths : sequence of GroundTruthPath, optional
        The truth, in the order its indices should have (default: the paths of the
        ``TrueDetection`` s, by first detection).
    start : datetime.datetime, optional
        The time that is 0 s (default the first scan's timestamp).
    position_mapping, ground_height, center, footprint_half_width
        As in :func:`sensor_from_stonesoup`.

    Returns
    -------
    ConvertedScans
        Measurements in each scan sorted by their values (the order of a set is not
        repeatable).
    """
    _require_stonesoup()
    from stonesoup.types.detection import Clutter, TrueDetection

    clutter_volume = check_positive(clutter_volume, "clutter_volume")
    _check_iterable(detections, "detections", "an iterable of (timestamp, set of Detection)")
    start = _check_start(start)
    items = [(ts, list(dets)) for ts, dets in _scan_items(detections)]
    start = items[0][0] if start is None else start
    times = np.array([_seconds(ts, start) for ts, _ in items])
    if np.any(np.diff(times) <= 0):
        raise ParameterError(f"detections must come in strictly increasing time, got scan "
                             f"times {times.tolist()!r:.100} s")  # fmt: skip
    models = [d.measurement_model for _, dets in items for d in dets]
    if not models:
        raise ParameterError("detections must hold at least one detection (the measurement "
                             "model is read from them), got only empty scans")
    if any(m is None for m in models):
        raise ParameterError("every detection must carry its measurement_model, got a "
                             "detection without one")
    kinds = {type(m).__name__ for m in models}
    if len(kinds) > 1:
        raise ParameterError(f"detections must share one kind of measurement model, got "
                             f"{sorted(kinds)}")  # fmt: skip
    noise = {tuple(np.asarray(m.covar(), dtype=float).ravel()) for m in models}
    if len(noise) > 1:
        raise ParameterError(f"detections' measurement models must share one noise "
                             f"covariance, got {len(noise)} different ones")  # fmt: skip
    eo = kinds == {"CartesianToElevationBearing"}
    platform = []
    for ts, dets in items:
        offsets = {tuple(_offset(d.measurement_model, 3)) for d in dets}
        if len(offsets) > 1 and (eo or kinds == {"CartesianToBearingRange"}):
            raise ParameterError(f"the detections of one scan must share one sensor position "
                                 f"(translation_offset), got {len(offsets)} at {ts}")
        if eo and offsets:
            platform.append((_seconds(ts, start), offsets.pop()))
    if not eo:
        offsets = {tuple(_offset(m, 2)) for m in models}
        if len(offsets) > 1:
            raise ParameterError(f"detections' measurement models must share one "
                                 f"translation_offset, got {len(offsets)}")  # fmt: skip
    frame_rate = 1.0 / float(np.median(np.diff(times))) if times.size > 1 else 1.0
    options = dict(clutter_rate=clutter_rate, detection_probability=detection_probability,
                   frame_rate=frame_rate, position_mapping=position_mapping,
                   ground_height=ground_height, center=center,
                   footprint_half_width=footprint_half_width)
    if eo:
        options.update(platform_times=[p[0] for p in platform],
                       platform_positions=[p[1] for p in platform])
    sensor = sensor_from_stonesoup(models[0], **options)
    paths = [] if paths is None else list(paths)
    path_index = {id(p): i for i, p in enumerate(paths)}
    scans, rows = [], []
    for (_, dets), t in zip(items, times, strict=True):
        dets = sorted(dets, key=lambda d: tuple(np.asarray(d.state_vector, dtype=float).ravel()))
        Z = np.array([np.asarray(d.state_vector, dtype=float).ravel() for d in dets],
                     dtype=float).reshape(-1, 2)
        origins = []
        for d in dets:
            if isinstance(d, TrueDetection):
                p = d.groundtruth_path
                if id(p) not in path_index:
                    path_index[id(p)] = len(paths)
                    paths.append(p)
                origins.append(path_index[id(p)])
            elif isinstance(d, Clutter):
                origins.append(CLUTTER)
            else:
                origins.append(UNKNOWN_ORIGIN)
        scans.append(Scan(time=float(t), measurements=sensor.canonical(Z),
                          origins=np.array(origins, dtype=int), volume=float(clutter_volume)))
        rows.append(dets)
    return ConvertedScans(scans=scans, sensor=sensor, start=start, detections=rows, paths=paths,
                          timestamps=[ts for ts, _ in items])


# --------------------------------------------------------------- detections out
def detections_from_scans(scans, sensor, *, start=None, paths=None):
    """Stone Soup detections of our ``scans`` of ``sensor``: per scan ``(timestamp, set)``.

    Each detection carries the Stone Soup model of the sensor at its scan
    (:func:`stonesoup_measurement_model`) and ``metadata["key"] = (scan index, row)``; an
    :class:`~topotrack.tracking.AirborneEOSensor`'s (azimuth, elevation) become Stone Soup's
    (elevation, bearing). With ``paths`` (the truth as ``GroundTruthPath`` s, indexed like
    the scans' origins) a vehicle's detection is a ``TrueDetection`` of its path and a false
    alarm ``Clutter``; without, all are plain ``Detection`` s.

    Returns
    -------
    list of (datetime.datetime, set of Detection)
    """
    _require_stonesoup()
    from stonesoup.types.angle import Bearing, Elevation
    from stonesoup.types.array import StateVector
    from stonesoup.types.detection import Clutter, Detection, TrueDetection

    _check_iterable(scans, "scans", "a sequence of Scan")
    start = datetime.datetime(2026, 1, 1) if _check_start(start) is None else start
    swap = isinstance(sensor, AirborneEOSensor)
    eo = swap or isinstance(sensor, ElevationBearingSensor)
    rb = isinstance(sensor, RangeBearingSensor)
    fixed = None if eo else stonesoup_measurement_model(sensor)
    out = []
    for k, scan in enumerate(scans):
        model = stonesoup_measurement_model(sensor, scan.time) if eo else fixed
        ts = _timestamp(scan.time, start)
        Z = np.asarray(scan.measurements, dtype=float).reshape(-1, 2)
        dets = set()
        for j, z in enumerate(Z):
            if eo:
                el, b = (z[1], z[0]) if swap else (z[0], z[1])
                vector = StateVector([Elevation(el), Bearing(b)])
            elif rb:
                vector = StateVector([Bearing(z[0]), z[1]])
            else:
                vector = StateVector([z[0], z[1]])
            meta = {"key": (k, j)}
            o = int(scan.origins[j])
            if paths is not None and o >= 0:
                det = TrueDetection(vector, timestamp=ts, measurement_model=model, metadata=meta,
                                    groundtruth_path=paths[o])
            elif paths is not None and o == CLUTTER:
                det = Clutter(vector, timestamp=ts, measurement_model=model, metadata=meta)
            else:
                det = Detection(vector, timestamp=ts, measurement_model=model, metadata=meta)
            dets.add(det)
        out.append((ts, dets))
    return out


# --------------------------------------------------------------- states and truth
def stonesoup_state(mean, *, ndim_state=4, ground_height=0.0):
    """Our state (4,) as a Stone Soup state vector (``ndim_state``, 1): (x, vx, y, vy[, z, vz]).

    ``mean`` is 1-D, finite, its first four entries (px, py, vx, vy) taken.

    Examples
    --------
    >>> stonesoup_state(np.array([1.0, 2.0, 3.0, 4.0])).ravel().tolist()
    [1.0, 3.0, 2.0, 4.0]
    """
    if ndim_state not in (4, 6):
        raise ParameterError(f"ndim_state must be 4 or 6, got {ndim_state!r}")
    m = check_array(mean, "mean", ndim=1, min_size=4)
    out = np.zeros(ndim_state)
    out[[0, 2, 1, 3]] = m[:4]
    if ndim_state == 6:
        out[4] = ground_height
    return out[:, None]


def _stonesoup_covariance(cov, ndim_state):
    P = np.zeros((ndim_state, ndim_state))
    idx = [0, 2, 1, 3]
    P[np.ix_(idx, idx)] = np.asarray(cov, dtype=float)
    if ndim_state == 6:
        P[4, 4], P[5, 5] = 1e-4, 1e-6  # the height pinned at the ground
    return P


def paths_from_truth(times, positions, *, start=None, ids=None):
    """Stone Soup ``GroundTruthPath`` s of truth ``positions`` (n, T, 2 or 3) at ``times``.

    States are (x, vx, y, vy), velocities by central differences (``numpy.gradient``) over
    the times the path is present: a NaN position (the truth absent) leaves its time out of
    the path. ``ids`` name them
    (default ``"0"``, ``"1"``, ...).
    """
    _require_stonesoup()
    from stonesoup.types.groundtruth import GroundTruthPath, GroundTruthState

    t = check_array(times, "times", ndim=1)
    p = check_array(positions, "positions", ndim=3, allow_nan=True)
    if p.shape[1] != t.size:
        raise ParameterError(f"positions must have shape (n, {t.size}, 2 or 3) for {t.size} "
                             f"times, got shape {p.shape}")  # fmt: skip
    start = datetime.datetime(2026, 1, 1) if _check_start(start) is None else start
    out = []
    for i in range(p.shape[0]):
        # the times the truth is present: a velocity next to an absent position is the
        # difference across the gap (central differences over the present times), not NaN
        seen = np.flatnonzero(np.all(np.isfinite(p[i, :, :2]), axis=1))
        xy = p[i, seen, :2]
        v = np.gradient(xy, t[seen], axis=0) if seen.size > 1 else np.zeros_like(xy)
        states = [GroundTruthState(stonesoup_state(np.r_[xy[j], v[j]]),
                                   timestamp=_timestamp(t[k], start))
                  for j, k in enumerate(seen)]
        out.append(GroundTruthPath(states, id=str(i if ids is None else ids[i])))
    return out


def truth_positions(paths, times, *, start, position_mapping=POSITION_MAPPING):
    """Positions (n, K, 2) of Stone Soup paths at ``times`` (s since ``start``), NaN if absent.

    Linear between a path's states; NaN before its first state and after its last.
    """
    t = check_array(times, "times", ndim=1)
    paths = list(_check_iterable(paths, "paths", "a sequence of GroundTruthPath"))
    start = _check_start(start, optional=False)
    position_mapping = _check_index_pair(position_mapping, "position_mapping")
    out = np.full((len(paths), t.size, 2), np.nan)
    for i, path in enumerate(paths):
        pt = np.array([_seconds(s.timestamp, start) for s in path.states])
        if pt.size == 0:
            continue
        xy = np.array([[float(s.state_vector[m, 0]) for m in position_mapping]
                       for s in path.states])
        inside = (t >= pt[0] - 1e-9) & (t <= pt[-1] + 1e-9)
        for c in range(2):
            out[i, inside, c] = np.interp(t[inside], pt, xy[:, c])
    return out


# --------------------------------------------------------------- tracks out
def _state(mean, cov, t, start, detection, ndim_state, ground_height):
    from stonesoup.types.hypothesis import SingleHypothesis
    from stonesoup.types.prediction import GaussianStatePrediction, StatePrediction
    from stonesoup.types.update import GaussianStateUpdate, StateUpdate

    sv = stonesoup_state(mean, ndim_state=ndim_state, ground_height=ground_height)
    ts = _timestamp(t, start)
    if detection is not None:
        hyp = SingleHypothesis(None, detection)
        if cov is None:
            return StateUpdate(sv, hypothesis=hyp, timestamp=ts)
        return GaussianStateUpdate(sv, _stonesoup_covariance(cov, ndim_state), hypothesis=hyp,
                                   timestamp=ts)
    if cov is None:
        return StatePrediction(sv, timestamp=ts)
    return GaussianStatePrediction(sv, _stonesoup_covariance(cov, ndim_state), timestamp=ts)


def _detection(converted, index, t, row):
    if row < 0 or converted is None:
        return None
    k = index.get(round(float(t), 9))
    if k is None:
        raise ParameterError(f"results must come from the converted scans: no scan at "
                             f"t = {t!r} s")  # fmt: skip
    return converted.detections[k][row]


def tracks_from_results(results, *, converted=None, start=None, confirmed_only=True,
                        ndim_state=4, ground_height=0.0):
    """Stone Soup ``Track`` s of our tracker's per-scan output (``ScanResult`` s), by output id.

    Each output id becomes a ``Track`` (``id`` the output id as a string) with one state per
    scan at which it was reported: a ``GaussianStateUpdate`` whose hypothesis holds the
    Stone Soup detection the track took (with ``converted``, the
    :class:`ConvertedScans` the tracker ran on), else a ``GaussianStatePrediction``.
    These are what the tracker said as it went, the tracks Stone Soup's own trackers
    produce and its metric generators read. A Stone Soup track has a state at every scan of
    its life; an output id that is missing from some scans (the best hypothesis then held no
    confirmed track of that id) and comes back is cut there: each stretch is a ``Track`` of
    its own (``id`` ``"7"``, then ``"7#1"``, ...), so Stone Soup's SIAP counts the break.

    Parameters
    ----------
    results : sequence of ScanResult
    converted : ConvertedScans, optional
        The scans' Stone Soup detections and start time.
    start : datetime.datetime, optional
        Without ``converted``: the time that is 0 s (default 2026-01-01).
    confirmed_only : bool, default=True
    ndim_state : {4, 6}, default=4
        6 for the elevation-bearing state (x, vx, y, vy, z, vz) at ``ground_height``.

    Returns
    -------
    set of Track
    """
    _require_stonesoup()
    from stonesoup.types.track import Track

    check_bool(confirmed_only, "confirmed_only")
    _check_iterable(results, "results", "a sequence of ScanResult (the tracker's run)")
    start = _start(converted, start)
    index = _time_index(converted)
    stretches, last = {}, {}  # id -> list of state lists; id -> scan number last reported
    for k, r in enumerate(results):
        for rep in r.tracks:
            if confirmed_only and not rep.confirmed:
                continue
            tid = int(rep.track_id)
            det = _detection(converted, index, r.time, int(rep.measurement))
            state = _state(rep.state, rep.covariance, r.time, start, det, ndim_state,
                           ground_height)
            if last.get(tid) != k - 1:
                stretches.setdefault(tid, []).append([])
            stretches[tid][-1].append(state)
            last[tid] = k
    return {Track(states, id=str(tid) if n == 0 else f"{tid}#{n}")
            for tid, runs in stretches.items() for n, states in enumerate(runs)}


def tracks_from_nodes(nodes, *, converted=None, start=None, confirmed_only=True, ndim_state=4,
                      ground_height=0.0):
    """Stone Soup ``Track`` s of track nodes' histories (e.g. ``mht.hypotheses_[0].tracks``).

    Each node's chain (``parent`` back to the birth) becomes a ``Track`` (``id`` the node's
    ``track_id``) of its estimates (``mean``; states without covariance), an update holding
    the detection it took at each scan where it took one: what the hypothesis finally
    believes each track was.
    """
    _require_stonesoup()
    from stonesoup.types.track import Track

    check_bool(confirmed_only, "confirmed_only")
    _check_iterable(nodes, "nodes", "a sequence of track nodes")
    start = _start(converted, start)
    index = _time_index(converted)
    out = set()
    for node in nodes:
        if confirmed_only and not node.confirmed:
            continue
        chain = []
        n = node
        while n is not None:
            chain.append(n)
            n = n.parent
        states = [_state(n.mean, None, n.time, start,
                         _detection(converted, index, n.time, int(n.measurement)),
                         ndim_state, ground_height) for n in reversed(chain)]
        out.add(Track(states, id=str(node.track_id)))
    return out


def _start(converted, start):
    if _check_converted(converted, optional=True) is not None:
        return converted.start
    return datetime.datetime(2026, 1, 1) if _check_start(start) is None else start


def _time_index(converted):
    if converted is None:
        return {}
    return {round(float(s.time), 9): k for k, s in enumerate(converted.scans)}


# --------------------------------------------------------------- tracks in
@dataclass(frozen=True, eq=False)
class HistoryNode:
    """One state of a Stone Soup track read as our track node: what it took at one scan.

    The fields :func:`~topotrack.tracking.metrics.history_verdict` and
    :func:`~topotrack.tracking.metrics.detection_holders` read (``track_id``, ``time``,
    ``measurement`` row or -1, ``parent``), with the estimate (``mean``, ours) and
    ``confirmed``.
    """

    track_id: int
    time: float
    measurement: int
    mean: np.ndarray
    parent: HistoryNode | None = None
    confirmed: bool = True


def _taken(state, key):
    """The ``(k, j)`` a Stone Soup state's update took: its single hypothesis's detection,
    or a JPDA-style multiple hypothesis's most probable one (when it beats the miss)."""
    from stonesoup.types.hypothesis import SingleHypothesis
    from stonesoup.types.multihypothesis import MultipleHypothesis
    from stonesoup.types.update import Update

    if not isinstance(state, Update):
        return None
    h = state.hypothesis
    if isinstance(h, MultipleHypothesis):
        single = list(h)
        if not single:
            return None
        h = max(single, key=lambda s: float(s.probability))
    if isinstance(h, SingleHypothesis) and h:
        return key(h.measurement)
    return None


def track_order(track):
    """A sort key of a Stone Soup track from what it holds: its states' times and vectors.

    Stone Soup gives a track a random id (a ``uuid4``) and keeps a tracker's tracks in a set,
    so neither orders them the same from one process to the next; sorted by this key, the
    same tracks come in the same order in every run (birth time first, then the states).

    Examples
    --------
    >>> import datetime
    >>> from types import SimpleNamespace as NS
    >>> t0 = datetime.datetime(2026, 1, 1)
    >>> a = NS(states=[NS(timestamp=t0, state_vector=np.array([[1.0], [0.0]]))])
    >>> b = NS(states=[NS(timestamp=t0, state_vector=np.array([[0.0], [5.0]]))])
    >>> [tr is b for tr in sorted([a, b], key=track_order)]
    [True, False]
    """
    states = getattr(track, "states", None)
    if states is None or isinstance(states, (str, bytes)) or not all(
        hasattr(st, "timestamp") and hasattr(st, "state_vector") for st in states
    ):
        raise ParameterError(f"track must be a Stone Soup Track (states with a timestamp and a "
                             f"state_vector), got {type(track).__name__}")  # fmt: skip
    return tuple((st.timestamp, tuple(float(v) for v in np.ravel(st.state_vector)))
                 for st in states)


def nodes_from_tracks(tracks, converted, *, position_mapping=POSITION_MAPPING,
                      velocity_mapping=VELOCITY_MAPPING):
    """Stone Soup tracks as chains of :class:`HistoryNode`: which detection each took when.

    For every track (in :func:`track_order`; ``track_id`` its rank), one node per state at a scan
    time of ``converted``: the row of the detection its update took (a hard-decision
    tracker's single hypothesis; for a soft one such as JPDA, whose state mixes all gated
    detections, the most probable detection when it is more probable than a miss), -1 for
    a prediction. Detections are found by identity among ``converted.detections`` or by
    their ``metadata["key"]`` (:func:`detections_from_scans`). The last node of each chain
    is returned, ready for :func:`~topotrack.tracking.metrics.history_verdict`.
    """
    _check_iterable(tracks, "tracks", "a set of Stone Soup Track")
    converted = _check_converted(converted)
    idx = [*_check_index_pair(position_mapping, "position_mapping"),
           *_check_index_pair(velocity_mapping, "velocity_mapping")]
    index = _time_index(converted)

    def key(det):
        k = converted.key(det)
        if k is None:
            k = det.metadata.get("key") if hasattr(det, "metadata") else None
        return None if k is None else tuple(int(i) for i in k)

    out = []
    for tid, track in enumerate(sorted(tracks, key=track_order)):
        node = None
        for state in track.states:
            t = _seconds(state.timestamp, converted.start)
            k = index.get(round(t, 9))
            if k is None:
                continue
            got = _taken(state, key)
            row = got[1] if got is not None and got[0] == k else -1
            mean = np.array([float(state.state_vector[i, 0]) for i in idx])
            node = HistoryNode(track_id=tid, time=float(converted.scans[k].time),
                               measurement=int(row), mean=mean, parent=node)
        if node is not None:
            out.append(node)
    return out


# --------------------------------------------------------------- metrics
class StoneSoupMetrics(NamedTuple):
    """Stone Soup's OSPA and SIAP summaries of one run (:func:`stonesoup_metrics`).

    Attributes
    ----------
    ospa : float
        OSPA distance (m) averaged over the time steps.
    ospa_series : (K,) array
        Per time step.
    completeness, ambiguity, spuriousness : float
        SIAP C (target 1), A (target 1), S (target 0).
    position_accuracy : float
        SIAP PA (m).
    track_number_rate : float
        SIAP R, track-number changes per truth-second tracked (target 0).
    longest_segment : float
        SIAP LS, the longest track segment's share of each truth's life (target 1).
    """

    ospa: float
    ospa_series: np.ndarray
    completeness: float
    ambiguity: float
    spuriousness: float
    position_accuracy: float
    track_number_rate: float
    longest_segment: float


def stonesoup_metrics(tracks, paths, *, ospa_cutoff=10.0, ospa_order=1.0,
                      association_threshold=5.0, position_mapping=POSITION_MAPPING,
                      velocity_mapping=VELOCITY_MAPPING):
    """Stone Soup's OSPA (``OSPAMetric``) and SIAP (``SIAPMetrics``) of ``tracks`` on ``paths``.

    Distances are Euclidean on the positions (``position_mapping`` of the tracks' and the
    paths' states, metres); SIAP associates tracks with truths by Stone Soup's
    ``TrackToTruth`` at ``association_threshold`` metres (3 time steps to confirm, 2 to end).
    OSPA's order ``ospa_order`` is :math:`p \\ge 1` (a metric), with ``ospa_cutoff ** p``
    finite.

    Returns
    -------
    StoneSoupMetrics
    """
    _require_stonesoup()
    from stonesoup.dataassociator.tracktotrack import TrackToTruth
    from stonesoup.measures import Euclidean
    from stonesoup.metricgenerator.manager import MultiManager
    from stonesoup.metricgenerator.ospametric import OSPAMetric
    from stonesoup.metricgenerator.tracktotruthmetrics import SIAPMetrics

    _check_iterable(tracks, "tracks", "a set of Stone Soup Track")
    _check_iterable(paths, "paths", "a set of GroundTruthPath")
    position_mapping = _check_index_pair(position_mapping, "position_mapping")
    velocity_mapping = _check_index_pair(velocity_mapping, "velocity_mapping")
    ospa_cutoff = check_positive(ospa_cutoff, "ospa_cutoff")
    # OSPA of order p averages distances**p (cut at the cutoff): p >= 1, cutoff**p finite
    ospa_order = check_real(ospa_order, "ospa_order", minimum=1.0)
    if ospa_cutoff > 1.0 and ospa_order * math.log(ospa_cutoff) >= _LOG_MAX_FLOAT:
        raise ParameterError(f"ospa_order must keep ospa_cutoff ** ospa_order finite "
                             f"(ospa_cutoff = {ospa_cutoff!r}), got {ospa_order!r}")
    position = Euclidean(mapping=position_mapping, mapping2=tuple(POSITION_MAPPING))
    velocity = Euclidean(mapping=velocity_mapping, mapping2=tuple(VELOCITY_MAPPING))
    ospa = OSPAMetric(c=ospa_cutoff, p=ospa_order, measure=position)
    siap = SIAPMetrics(position_measure=position, velocity_measure=velocity)
    manager = MultiManager(
        [ospa, siap],
        associator=TrackToTruth(association_threshold=check_positive(
            association_threshold, "association_threshold"), measure=position))
    manager.add_data({"tracks": set(tracks), "groundtruth_paths": set(paths)})
    metrics = manager.generate_metrics()
    series = metrics["ospa_generator"]["OSPA distances"].value
    values = np.array([float(m.value) for m in series]) if isinstance(series, list) \
        else np.array([float(series)])
    s = metrics["siap_generator"]
    return StoneSoupMetrics(
        ospa=float(values.mean()), ospa_series=values,
        completeness=float(s["SIAP Completeness"].value),
        ambiguity=float(s["SIAP Ambiguity"].value),
        spuriousness=float(s["SIAP Spuriousness"].value),
        position_accuracy=float(s["SIAP Position Accuracy"].value),
        track_number_rate=float(s["SIAP Rate of Track Number Change"].value),
        longest_segment=float(s["SIAP Longest Track Segment"].value),
    )
