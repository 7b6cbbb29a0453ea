r"""Measurement models on the ground plane: Cartesian positions and a range-bearing radar.

The usual inputs of a tracking researcher besides the paper's airborne EO angles
(:class:`~topotrack.tracking.AirborneEOSensor`): detections already in metres (a camera's
geo-referenced pixels, a fused detector's output, one's own ``(t, x, y)`` data), and a
radar's bearing and range. Both satisfy the
:class:`~topotrack.tracking.contracts.MeasurementModel` contract, so the tracker, the scan
simulator (:func:`~topotrack.tracking.simulate_scans`) and the behavior training use them
as they use the EO sensor.

The state is :math:`x = (p_x, p_y, v_x, v_y)`; a target sits on the ground, so a height
column of simulated truth (``points`` of shape (k, 3)) does not enter these measurements.
False alarms are a Poisson number with mean ``clutter_rate`` per frame, uniform in
measurement space over the region that bounds the square footprint of half-width
``footprint_half_width`` around ``center``; :meth:`volume` is that region's size.

Examples
--------
>>> s = CartesianSensor(covariance=[[4.0, 0.0], [0.0, 1.0]])
>>> s.noise_cholesky
array([[2., 0.],
       [0., 1.]])
>>> r = RangeBearingSensor(position=(0.0, -100.0))
>>> np.round(r.measure(np.array([[0.0, 0.0, 5.0, 0.0]]), 0.0), 4)
array([[  1.5708, 100.    ]])
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import ParameterError, check_array, check_real, check_spd

from ._scan import CARTESIAN, RANGE_BEARING
from .contracts import DetectionModel, check_part
from .detection import ConstantDetection
from .sensor import MAX_CLUTTER_RATE, wrap_angle

__all__ = ["CartesianSensor", "RangeBearingSensor"]


def _check_states(states):
    states = check_array(states, "states")
    if states.shape[-1:] != (4,):
        raise ParameterError(f"states must have shape (..., 4), got shape {states.shape}")
    return states


def _check_points(points):
    p = check_array(points, "points", ndim=2)
    if p.shape[1] not in (2, 3):
        raise ParameterError(f"points must have shape (k, 2) or (k, 3), got shape {p.shape}")
    return p[:, :2]


def _check_time(t):
    """A time (seconds): the models are the same at every time, but a time is a finite number."""
    return check_real(t, "t")


def _check_rng(rng):
    if not isinstance(rng, np.random.Generator):
        raise ParameterError(f"rng must be a numpy.random.Generator, got "
                             f"{type(rng).__name__} {rng!r:.60}")  # fmt: skip
    return rng


class _PlanarSensor:
    """Frame rate, clutter, detection and footprint shared by the two planar models."""

    ndim_measurement = 2

    def __init__(self, *, frame_rate, clutter_rate, center, footprint_half_width, detection):
        self.frame_rate = check_real(frame_rate, "frame_rate", minimum=0.0, open_minimum=True)
        self.clutter_rate = check_real(clutter_rate, "clutter_rate", minimum=0.0,
                                       maximum=MAX_CLUTTER_RATE)  # fmt: skip
        self.center = check_array(center, "center", shape=(2,))
        self.footprint_half_width = check_real(footprint_half_width, "footprint_half_width",
                                               minimum=0.0, open_minimum=True)  # fmt: skip
        w = self.footprint_half_width
        area = (2.0 * w) * (2.0 * w)  # as volume computes it
        if not (np.isfinite(area) and area > 0):
            raise ParameterError(f"footprint_half_width must give a footprint whose area (2 w)^2 "
                                 f"is a finite number > 0 (w in about [1e-154, 6.7e153] m), got "
                                 f"{footprint_half_width!r}")  # fmt: skip
        self.detection = ConstantDetection() if detection is None else check_part(
            detection, DetectionModel, "detection")

    def _corners(self):
        w = self.footprint_half_width
        return self.center + np.array([[-w, -w], [w, -w], [w, w], [-w, w]])


class CartesianSensor(_PlanarSensor):
    r"""Position measurements :math:`z = (p_x, p_y) + v`, :math:`v \sim \mathcal N(0, \Sigma)`.

    Parameters
    ----------
    covariance : (2, 2) array, default=identity
        :math:`\Sigma`, m^2, symmetric positive definite.
    frame_rate : float, default=2.0
        Frames per second of simulated scans.
    clutter_rate : float, default=1.0
        Mean false alarms per frame, uniform over the footprint square
        (:meth:`volume` = its area in m^2).
    center : (2,) float, default=(0, 0)
    footprint_half_width : float, default=300.0
        Metres.
    detection : DetectionModel, optional
        Default :class:`~topotrack.tracking.detection.ConstantDetection` () (:math:`P_D` = 0.9).

    Examples
    --------
    >>> s = CartesianSensor()
    >>> s.measure(np.array([[3.0, 4.0, 1.0, 0.0]]), 0.0)
    array([[3., 4.]])
    >>> s.volume(0.0)
    360000.0
    """

    def __init__(self, *, covariance=((1.0, 0.0), (0.0, 1.0)), frame_rate=2.0, clutter_rate=1.0,
                 center=(0.0, 0.0), footprint_half_width=300.0, detection=None):
        super().__init__(frame_rate=frame_rate, clutter_rate=clutter_rate, center=center,
                         footprint_half_width=footprint_half_width, detection=detection)
        self.covariance = check_spd(covariance, "covariance", ndim=2, size=2)
        self._cholesky = np.linalg.cholesky(self.covariance)

    def compiled_model(self, t):
        """``(kind, parameters)`` for the filter's compiled pass (see ``_scan``)."""
        return CARTESIAN, np.zeros(0)

    def __repr__(self):
        return (f"CartesianSensor(covariance={self.covariance.tolist()}, frame_rate="
                f"{self.frame_rate:g}, clutter_rate={self.clutter_rate:g})")

    @property
    def noise_cholesky(self):
        """:math:`L` with :math:`L L^T = \\Sigma`, lower triangular (2, 2)."""
        return self._cholesky.copy()

    def measure(self, states, t):
        """:math:`h(x) = (p_x, p_y)` of states (..., 4): (..., 2)."""
        _check_time(t)
        return _check_states(states)[..., :2].copy()

    def jacobian(self, states, t):
        """:math:`\\partial h / \\partial x = (I_2\\; 0)` for states (..., 4): (..., 2, 4)."""
        states = _check_states(states)
        _check_time(t)
        J = np.zeros(states.shape[:-1] + (2, 4))
        J[..., 0, 0] = J[..., 1, 1] = 1.0
        return J

    @staticmethod
    def canonical(measurements):
        """The measurements themselves (a copy): positions have no angle to wrap."""
        return np.array(measurements, dtype=float)

    @staticmethod
    def residual(measured, predicted):
        """Measurement minus prediction (no angle to wrap)."""
        return np.asarray(measured, dtype=float) - np.asarray(predicted, dtype=float)

    def back_project(self, measurements, t):
        """The ground positions (..., 2) of position measurements (..., 2): themselves."""
        _check_time(t)
        z = check_array(measurements, "measurements")
        if z.shape[-1:] != (2,):
            raise ParameterError(f"measurements must have shape (..., 2), got shape {z.shape}")
        return z.copy()

    def volume(self, t):
        """Area (m^2) of the footprint square."""
        _check_time(t)
        return float((2.0 * self.footprint_half_width) ** 2)

    def sample_clutter(self, t, rng):
        """A Poisson(``clutter_rate``) number of false alarms (k, 2), uniform in the square."""
        _check_time(t)
        rng = _check_rng(rng)
        k = int(rng.poisson(self.clutter_rate))
        w = self.footprint_half_width
        return self.center + rng.uniform(-w, w, size=(k, 2))

    def simulate(self, points, t, rng):
        """Noisy positions (k, 2) of ground points (k, 2) or (k, 3): ``rng.standard_normal``."""
        _check_time(t)
        p = _check_points(points)
        return p + _check_rng(rng).standard_normal(p.shape) @ self._cholesky.T


class RangeBearingSensor(_PlanarSensor):
    r"""A ground radar at :math:`s` measuring bearing and range of ground targets.

    .. math::

        h(x) = \begin{pmatrix} \operatorname{atan2}(p_y - s_y, p_x - s_x) \\
               \lVert p - s \rVert \end{pmatrix} + v, \qquad
        v \sim \mathcal N(0, \operatorname{diag}(\sigma_b^2, \sigma_r^2)),

    bearing counter-clockwise from east in radians, wrapped to :math:`[-\pi, \pi)` (the order
    of Stone Soup's ``CartesianToBearingRange``), range in metres. False alarms are uniform
    over the bearing-range box that bounds the footprint square (the whole circle of
    bearings and ranges from 0 when the radar stands inside it).

    Parameters
    ----------
    position : (2,) float, default=(0, 0)
        :math:`s`, metres.
    sigma_bearing : float, default=1e-3
        :math:`\sigma_b`, radians.
    sigma_range : float, default=1.0
        :math:`\sigma_r`, metres.
    frame_rate : float, default=1.0
    clutter_rate : float, default=1.0
    center : (2,) float, default=(0, 0)
    footprint_half_width : float, default=300.0
    detection : DetectionModel, optional
        Default :class:`~topotrack.tracking.detection.ConstantDetection` ().

    Examples
    --------
    >>> r = RangeBearingSensor(position=(-500.0, 0.0))
    >>> r.back_project(np.array([[0.0, 500.0]]), 0.0)
    array([[0., 0.]])
    """

    def __init__(self, *, position=(0.0, 0.0), sigma_bearing=1e-3, sigma_range=1.0,
                 frame_rate=1.0, clutter_rate=1.0, center=(0.0, 0.0),
                 footprint_half_width=300.0, detection=None):
        super().__init__(frame_rate=frame_rate, clutter_rate=clutter_rate, center=center,
                         footprint_half_width=footprint_half_width, detection=detection)
        self.position = check_array(position, "position", shape=(2,))
        self.sigma_bearing = check_real(sigma_bearing, "sigma_bearing", minimum=0.0,
                                        maximum=0.1, open_minimum=True)  # fmt: skip
        self.sigma_range = check_real(sigma_range, "sigma_range", minimum=0.0,
                                      open_minimum=True)  # fmt: skip
        if not np.isfinite(self.sigma_range * self.sigma_range):
            raise ParameterError(f"sigma_range must have a finite square (the range noise's "
                                 f"variance), at most 1e154 m, got {sigma_range!r}")
        v = self.volume(0.0)
        if not (np.isfinite(v) and v > 0):
            raise ParameterError(
                f"position, center and footprint_half_width must give a bearing-range box of "
                f"nonzero size (a clutter region of finite density), got position="
                f"{self.position.tolist()}, center={self.center.tolist()}, footprint_half_width="
                f"{self.footprint_half_width:g}: a volume of {v!r} rad m"
            )

    def compiled_model(self, t):
        """``(kind, parameters)`` for the filter's compiled pass: the radar's position."""
        return RANGE_BEARING, self.position.copy()

    def __repr__(self):
        return (f"RangeBearingSensor(position={tuple(self.position.tolist())}, sigma_bearing="
                f"{self.sigma_bearing:g}, sigma_range={self.sigma_range:g}, frame_rate="
                f"{self.frame_rate:g}, clutter_rate={self.clutter_rate:g})")

    @property
    def noise_cholesky(self):
        """:math:`\\operatorname{diag}(\\sigma_b, \\sigma_r)`."""
        return np.diag([self.sigma_bearing, self.sigma_range])

    def _polar(self, xy):
        d = np.asarray(xy, dtype=float) - self.position
        return np.arctan2(d[..., 1], d[..., 0]), np.hypot(d[..., 0], d[..., 1]), d

    def measure(self, states, t):
        """:math:`h(x)` (bearing, range) of states (..., 4): (..., 2)."""
        _check_time(t)
        b, r, _ = self._polar(_check_states(states)[..., :2])
        return np.stack([b, r], axis=-1)

    def jacobian(self, states, t):
        r""":math:`\partial h / \partial x`: rows :math:`(-d_y, d_x, 0, 0)/r^2` and
        :math:`(d_x, d_y, 0, 0)/r`, :math:`d = p - s`; states (..., 4) away from the radar."""
        _, r, d = self._polar(_check_states(states)[..., :2])
        _check_time(t)
        if np.any(r == 0):
            raise ParameterError("states must not stand at the radar's position (bearing "
                                 f"undefined there), got a state at {self.position.tolist()}")
        J = np.zeros(r.shape + (2, 4))
        J[..., 0, 0] = -d[..., 1] / r**2
        J[..., 0, 1] = d[..., 0] / r**2
        J[..., 1, 0] = d[..., 0] / r
        J[..., 1, 1] = d[..., 1] / r
        return J

    @staticmethod
    def canonical(measurements):
        """The same (bearing, range) measurements with the bearing wrapped to [-pi, pi)."""
        z = np.array(measurements, dtype=float)
        z[..., 0] = wrap_angle(z[..., 0])
        return z

    def residual(self, measured, predicted):
        """Measurement minus prediction, bearing wrapped (:meth:`canonical`)."""
        return self.canonical(np.asarray(measured, dtype=float)
                              - np.asarray(predicted, dtype=float))

    def back_project(self, measurements, t):
        """Ground positions :math:`s + r (\\cos b, \\sin b)` (..., 2) of (bearing, range)."""
        _check_time(t)
        z = check_array(measurements, "measurements")
        if z.shape[-1:] != (2,) or np.any(z[..., 1] < 0):
            raise ParameterError(f"measurements must be (bearing, range >= 0) rows of shape "
                                 f"(..., 2), got {z!r:.80}")  # fmt: skip
        b, r = z[..., 0], z[..., 1]
        return self.position + np.stack([r * np.cos(b), r * np.sin(b)], axis=-1)

    def footprint_box(self, t):
        """``(b_centre, b_lo, b_hi, r_lo, r_hi)``: the bearing-range box of the footprint.

        Bearings are offsets from ``b_centre`` (the footprint centre's bearing), so the box
        never straddles the :math:`\\pm\\pi` cut.
        """
        _check_time(t)
        w = self.footprint_half_width
        d = np.abs(self.position - self.center)
        r_lo = float(np.hypot(*np.maximum(d - w, 0.0)))
        corners = self._corners()
        b, r, _ = self._polar(corners)
        if np.all(d <= w):  # the radar stands inside: every bearing
            return 0.0, -np.pi, np.pi, 0.0, float(r.max())
        b_c = float(self._polar(self.center)[0])
        off = wrap_angle(b - b_c)
        return b_c, float(off.min()), float(off.max()), r_lo, float(r.max())

    def volume(self, t):
        """Size (rad m) of the bearing-range box of the footprint."""
        _, lo, hi, r_lo, r_hi = self.footprint_box(t)
        return (hi - lo) * (r_hi - r_lo)

    def sample_clutter(self, t, rng):
        """A Poisson(``clutter_rate``) number of false alarms (k, 2), uniform in the box."""
        rng = _check_rng(rng)  # the box checks t
        b_c, lo, hi, r_lo, r_hi = self.footprint_box(t)
        k = int(rng.poisson(self.clutter_rate))
        b = wrap_angle(b_c + rng.uniform(lo, hi, size=k))
        r = rng.uniform(r_lo, r_hi, size=k)
        return np.column_stack([b, r])

    def simulate(self, points, t, rng):
        """Noisy (bearing, range) (k, 2) of ground points (k, 2) or (k, 3).

        The bearing is as the noise left it; :meth:`canonical` wraps it.
        """
        _check_time(t)
        p = _check_points(points)
        b, r, _ = self._polar(p)
        return np.column_stack([b, r]) + _check_rng(rng).standard_normal((len(p), 2)) \
            @ self.noise_cholesky.T
