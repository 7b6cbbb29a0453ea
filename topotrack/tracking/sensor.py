r"""Airborne electro-optical sensor: angle measurements, detection and clutter.

A platform flies a circular orbit of radius :math:`\rho_0` at altitude
:math:`h_0` around the scene centre :math:`c`. A ground target at
:math:`(p_x, p_y)` sits at height :math:`g(p_x, p_y)` given by the terrain
(flat by default; the paper uses terrain elevation data, "The Tracker"). With
:math:`d = (p_x, p_y, g(p_x, p_y)) - s(t)`, :math:`s(t)` the platform position,
the sensor measures

.. math::

    h(x) = \begin{pmatrix} \operatorname{atan2}(d_y, d_x) \\
           \operatorname{atan2}(d_z, \sqrt{d_x^2 + d_y^2}) \end{pmatrix}
    + v, \qquad v \sim \mathcal N(0, \sigma^2 I_2),

azimuth counter-clockwise from east and elevation (negative, looking down), in
radians, :math:`\sigma` being ``sigma_angle``.
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_generator,
    check_integer,
    check_real,
)

from ._scan import EO as _EO
from .contracts import DetectionModel, TerrainModel, check_part
from .detection import SpeedDetectionModel

__all__ = ["AirborneEOSensor", "PlanarTerrain", "SpeedDetectionModel", "wrap_angle"]


MAX_SIGMA_ANGLE = 0.1
"""The largest angle noise (radians, 5.7 degrees) a sensor may be given: beyond it the noisy
line of sight can leave the ground."""

MAX_CLUTTER_RATE = 1e5
"""The most false alarms per frame a sensor may be given (a frame of more is no frame)."""


def wrap_angle(a):
    """Wrap angles (radians, finite) to :math:`[-\\pi, \\pi)`.

    Examples
    --------
    >>> float(wrap_angle(3 * np.pi / 2))
    -1.5707963267948966
    """
    return _wrap(check_array(a, "a"))


def _wrap(a):
    """:func:`wrap_angle` without the check, for the measurement model's inner calls."""
    return (np.asarray(a, dtype=float) + np.pi) % (2.0 * np.pi) - np.pi


def _positive(name, value, *, allow_zero=False):
    return check_real(value, name, minimum=0.0, open_minimum=not allow_zero)


class PlanarTerrain:
    r"""Ground height :math:`g(x, y) = g_0 + a x + b y` (metres).

    The default is flat ground at height 0. Any object with the same two
    methods (``height``, ``gradient``: the
    :class:`~topotrack.tracking.contracts.TerrainModel` contract) can stand in for terrain
    elevation data.

    Parameters
    ----------
    height0 : float, default=0.0
        :math:`g_0`, finite.
    slope : (2,) float, default=(0, 0)
        :math:`(a, b)`, finite.

    Examples
    --------
    >>> float(PlanarTerrain(height0=5.0, slope=(0.1, 0.0)).height(10.0, 3.0))
    6.0
    """

    def __init__(self, *, height0=0.0, slope=(0.0, 0.0)):
        self.height0 = check_real(height0, "height0")
        self.slope = check_array(slope, "slope", shape=(2,))

    def __repr__(self):
        return f"PlanarTerrain(height0={self.height0:g}, slope={tuple(self.slope.tolist())})"

    def height(self, x, y):
        """:math:`g(x, y)`, broadcasting."""
        return self.height0 + self.slope[0] * np.asarray(x) + self.slope[1] * np.asarray(y)

    def gradient(self, x, y):
        """:math:`(\\partial g/\\partial x, \\partial g/\\partial y)`, each broadcast like x."""
        shape = np.broadcast(np.asarray(x), np.asarray(y)).shape
        return np.full(shape, self.slope[0]), np.full(shape, self.slope[1])


class AirborneEOSensor:
    r"""An EO sensor on a platform in a circular orbit, measuring azimuth and elevation.

    The platform position is
    :math:`s(t) = (c_x + \rho_0 \cos(\omega t + \phi), c_y + \rho_0 \sin(\omega t +
    \phi), h_0)` with :math:`\omega = 2\pi / T_{\mathrm{orbit}}`. False alarms are
    a Poisson number with mean ``clutter_rate`` per frame, uniform in the
    angular box that bounds the ground footprint (the square of half-width
    ``footprint_half_width`` around the centre); its area in rad^2 is
    :meth:`volume`, so the false-alarm density is ``clutter_rate / volume``.
    It satisfies the :class:`~topotrack.tracking.contracts.MeasurementModel` contract.

    Parameters
    ----------
    sigma_angle : float, default=2e-4
        :math:`\sigma`, radians (the Monte Carlo variable of the paper), in
        (0, :data:`MAX_SIGMA_ANGLE`].
    frame_rate : float, default=5.0
        Frames per second.
    orbit_radius : float, default=4000.0
    altitude : float, default=3000.0
    orbit_period : float, default=600.0
        Seconds per orbit.
    orbit_phase : float, default=0.0
        :math:`\phi`, radians, finite.
    center : (2,) float, default=(0, 0)
    footprint_half_width : float, default=300.0
        Metres.
    clutter_rate : float, default=10.0
        Mean false alarms per frame, in [0, :data:`MAX_CLUTTER_RATE`].
    detection : DetectionModel, optional
        Default :class:`~topotrack.tracking.detection.SpeedDetectionModel` ().
    terrain : TerrainModel, optional
        Default :class:`PlanarTerrain` () (flat ground at height 0).

    Examples
    --------
    >>> s = AirborneEOSensor(orbit_radius=4000.0, altitude=3000.0)
    >>> s.platform_position(0.0)
    array([4000.,    0., 3000.])
    >>> np.round(s.measure(np.array([[0.0, 0.0, 0.0, 0.0]]), 0.0), 4)
    array([[ 3.1416, -0.6435]])
    """

    ndim_measurement = 2

    def __init__(
        self,
        *,
        sigma_angle=2e-4,
        frame_rate=5.0,
        orbit_radius=4000.0,
        altitude=3000.0,
        orbit_period=600.0,
        orbit_phase=0.0,
        center=(0.0, 0.0),
        footprint_half_width=300.0,
        clutter_rate=10.0,
        detection=None,
        terrain=None,
    ):
        self.sigma_angle = check_real(sigma_angle, "sigma_angle", minimum=0.0,
                                      maximum=MAX_SIGMA_ANGLE, open_minimum=True)  # fmt: skip
        self.frame_rate = _positive("frame_rate", frame_rate)
        self.orbit_radius = _positive("orbit_radius", orbit_radius, allow_zero=True)
        self.altitude = _positive("altitude", altitude)
        self.orbit_period = _positive("orbit_period", orbit_period)
        self.orbit_phase = check_real(orbit_phase, "orbit_phase")
        self.center = check_array(center, "center", shape=(2,))
        self.footprint_half_width = _positive("footprint_half_width", footprint_half_width)
        self.clutter_rate = check_real(clutter_rate, "clutter_rate", minimum=0.0,
                                       maximum=MAX_CLUTTER_RATE)  # fmt: skip
        self.detection = SpeedDetectionModel() if detection is None else check_part(
            detection, DetectionModel, "detection")
        self.terrain = PlanarTerrain() if terrain is None else check_part(
            terrain, TerrainModel, "terrain")
        self._check_geometry()

    def _check_geometry(self):
        """Refuse a scene the sensor cannot see: terrain at or above the platform over the
        footprint, or a footprint of no angular size (a float's view of a scene too far away
        or too small, whose clutter density would be infinite)."""
        w = self.footprint_half_width
        points = self.center + np.array([[0.0, 0.0], [-w, -w], [w, -w], [w, w], [-w, w]])
        heights = np.asarray(self.terrain.height(points[:, 0], points[:, 1]), dtype=float)
        if not np.all(heights < self.altitude):
            raise ParameterError(
                f"terrain must lie below the platform's altitude ({self.altitude:g} m) over the "
                f"footprint, got heights {heights.tolist()!r:.80} at its centre and corners"
            )
        v = self.volume(0.0)
        if not (np.isfinite(v) and v > 0):
            raise ParameterError(
                f"orbit_radius, altitude, center and footprint_half_width must give a footprint "
                f"of nonzero angular size (a clutter region of finite density), got "
                f"orbit_radius={self.orbit_radius:g}, altitude={self.altitude:g}, center="
                f"{self.center.tolist()}, footprint_half_width={w:g}: a volume of {v!r} rad^2"
            )

    def __repr__(self):
        return (f"AirborneEOSensor(sigma_angle={self.sigma_angle:g}, frame_rate="
                f"{self.frame_rate:g}, orbit_radius={self.orbit_radius:g}, altitude="
                f"{self.altitude:g}, clutter_rate={self.clutter_rate:g})")

    @property
    def noise_cholesky(self):
        """:math:`L = \\sigma I_2`, the Cholesky factor of the measurement noise."""
        return self.sigma_angle * np.eye(2)

    def platform_position(self, t):
        """:math:`s(t)`, shape (3,), at a finite time ``t`` (seconds)."""
        return self._platform(check_real(t, "t"))

    def _platform(self, t):
        a = 2.0 * np.pi * float(t) / self.orbit_period + self.orbit_phase
        return np.array(
            [
                self.center[0] + self.orbit_radius * np.cos(a),
                self.center[1] + self.orbit_radius * np.sin(a),
                self.altitude,
            ]
        )

    def _deltas(self, xy, t, heights=None):
        xy = np.asarray(xy, dtype=float)
        s = self._platform(t)
        g = self.terrain.height(xy[..., 0], xy[..., 1]) if heights is None else heights
        return xy[..., 0] - s[0], xy[..., 1] - s[1], g - s[2]

    def _check_below(self, dx, dy, dz, name):
        """Refuse points straight below (or above) the platform or level with it."""
        bad = (np.hypot(dx, dy) == 0) | ~(dz < 0)
        if np.any(bad):
            i = tuple(int(k) for k in np.unravel_index(int(np.argmax(bad)), np.shape(bad)))
            raise ParameterError(
                f"{name} must be ground points below the platform's altitude and not straight "
                f"below it (azimuth and elevation are defined there), got the point at index "
                f"{i[0] if len(i) == 1 else i}, {float(np.atleast_1d(dz)[i]):.3g} m below "
                f"the platform at {float(np.atleast_1d(np.hypot(dx, dy))[i]):.3g} m"
            )

    def measure_points(self, xy, t, heights=None):
        """Noise-free (az, el) (..., 2) of ground points ``xy`` (..., 2) at a finite time ``t``.

        ``heights`` (broadcast to ``xy.shape[:-1]``) are the points' heights, default the
        terrain's; all finite.
        """
        xy = check_array(xy, "xy")
        if xy.shape[-1:] != (2,):
            raise ParameterError(f"xy must have shape (..., 2), got shape {xy.shape}")
        if heights is not None:
            heights = check_array(heights, "heights")
            try:
                fits = np.broadcast_shapes(heights.shape, xy.shape[:-1]) == xy.shape[:-1]
            except ValueError:
                fits = False
            if not fits:
                raise ParameterError(f"heights must broadcast to shape {xy.shape[:-1]} (one "
                                     f"per point), got shape {heights.shape}")  # fmt: skip
        return self._points(xy, check_real(t, "t"), heights)

    def _points(self, xy, t, heights=None):
        """:meth:`measure_points` without the checks, for the sensor's own calls."""
        dx, dy, dz = self._deltas(xy, t, heights)
        return np.stack([np.arctan2(dy, dx), np.arctan2(dz, np.hypot(dx, dy))], axis=-1)

    def measure(self, states, t):
        """:math:`h(x)` for finite states (..., 4) at a finite time ``t``: (..., 2)."""
        states = check_array(states, "states")
        if states.shape[-1:] != (4,):
            raise ParameterError(f"states must have shape (..., 4), got shape {states.shape}")
        return self._points(states[..., :2], check_real(t, "t"))

    def jacobian(self, states, t):
        r""":math:`\partial h / \partial x` for states (..., 4): (..., 2, 4).

        With :math:`\rho^2 = d_x^2 + d_y^2`, :math:`r^2 = \rho^2 + d_z^2` and the
        terrain slope :math:`(g_x, g_y)`:
        :math:`\partial\,\mathrm{az}/\partial p = (-d_y, d_x)/\rho^2`,
        :math:`\partial\,\mathrm{el}/\partial p = (-d_z d_x/(\rho r^2) + g_x \rho/r^2,
        -d_z d_y/(\rho r^2) + g_y \rho/r^2)`; velocity columns are zero. Defined for
        finite states below the platform's altitude and not straight below it.
        """
        states = check_array(states, "states")
        if states.shape[-1:] != (4,):
            raise ParameterError(f"states must have shape (..., 4), got shape {states.shape}")
        t = check_real(t, "t")
        self._check_below(*self._deltas(states[..., :2], t), "states")
        return self._jacobian(states, t)

    def _jacobian(self, states, t):
        """:meth:`jacobian` without the checks, for the filter's own batched steps."""
        states = np.asarray(states, dtype=float)
        dx, dy, dz = self._deltas(states[..., :2], t)
        gx, gy = self.terrain.gradient(states[..., 0], states[..., 1])
        rho2 = dx**2 + dy**2
        rho = np.sqrt(rho2)
        r2 = rho2 + dz**2
        J = np.zeros(states.shape[:-1] + (2, 4))
        J[..., 0, 0] = -dy / rho2
        J[..., 0, 1] = dx / rho2
        J[..., 1, 0] = -dz * dx / (rho * r2) + gx * rho / r2
        J[..., 1, 1] = -dz * dy / (rho * r2) + gy * rho / r2
        return J

    def compiled_model(self, t):
        """``(kind, parameters)`` of this sensor at time ``t`` for the filter's compiled pass.

        The platform position, the terrain's height and slope and its height at the scene
        centre, when the terrain is a :class:`PlanarTerrain`; None otherwise (the filter
        then calls :meth:`measure` and :meth:`jacobian`).
        """
        if type(self.terrain) is not PlanarTerrain:
            return None
        s = self._platform(t)
        g0 = float(self.terrain.height(self.center[0], self.center[1]))
        return _EO, np.array([s[0], s[1], s[2], self.terrain.height0, self.terrain.slope[0],
                              self.terrain.slope[1], g0])

    @staticmethod
    def canonical(measurements):
        """The same measurements (..., 2) with the azimuth wrapped to :math:`[-\\pi, \\pi)`."""
        z = np.array(measurements, dtype=float)
        z[..., 0] = _wrap(z[..., 0])
        return z

    def residual(self, measured, predicted):
        """Measurement minus prediction, azimuth wrapped (:meth:`canonical`)."""
        return self.canonical(np.asarray(measured, dtype=float)
                              - np.asarray(predicted, dtype=float))

    def simulate(self, points, t, rng):
        r"""Noisy measurements :math:`h_t(p) + v`, :math:`v \sim N(0, \sigma^2 I)`, of points.

        ``points`` (k, 2) are east and north in metres (the terrain gives the height), or
        (k, 3) with the height the sensor sees in the third column; ``rng`` a NumPy
        generator (the draws: ``rng.standard_normal((k, 2))``). The azimuth is as the noise
        left it (near the :math:`\pm\pi` cut it may leave :math:`[-\pi, \pi)`);
        :meth:`canonical` wraps it, as :func:`~topotrack.tracking.simulate_scans` does.
        Returns (k, 2).
        """
        p = check_array(points, "points", ndim=2)
        if p.shape[1] not in (2, 3):
            raise ParameterError(f"points must have shape (k, 2) or (k, 3), got shape {p.shape}")
        if not isinstance(rng, np.random.Generator):
            raise ParameterError(f"rng must be a numpy.random.Generator, got "
                                 f"{type(rng).__name__} {rng!r:.60}")  # fmt: skip
        t = check_real(t, "t")
        z = self._points(p[:, :2], t, p[:, 2] if p.shape[1] == 3 else None)
        return z + rng.standard_normal(z.shape) @ self.noise_cholesky.T

    def back_project(self, measurement, t, *, iterations=20):
        r"""Ground points :math:`(p_x, p_y)` seen at angles ``measurement`` (..., 2) at ``t``.

        The line of sight :math:`s + \lambda u`,
        :math:`u = (\cos e \cos a, \cos e \sin a, \sin e)`, is intersected with the
        terrain by Newton's method on
        :math:`f(\lambda) = s_z + \lambda u_z - g(s_x + \lambda u_x, s_y + \lambda u_y)`
        (exact in one step on planar terrain), at most ``iterations`` (>= 1) steps. Returns
        shape (..., 2).
        """
        iterations = check_integer(iterations, "iterations", minimum=1)
        zm = check_array(measurement, "measurement")
        if zm.shape[-1:] != (2,):
            raise ParameterError(f"measurement must have shape (..., 2), got shape {zm.shape}")
        a, e = zm[..., 0], zm[..., 1]
        if np.any(e >= 0):
            raise ValueError(f"measurement elevation must be < 0 (looking down), got {zm!r}")
        s = self._platform(check_real(t, "t"))
        u = np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], axis=-1)
        g0 = float(self.terrain.height(self.center[0], self.center[1]))
        lam = (g0 - s[2]) / u[..., 2]
        for _ in range(iterations):
            p = s + lam[..., None] * u
            g = self.terrain.height(p[..., 0], p[..., 1])
            gx, gy = self.terrain.gradient(p[..., 0], p[..., 1])
            step = (p[..., 2] - g) / (u[..., 2] - gx * u[..., 0] - gy * u[..., 1])
            lam = lam - step
            if np.all(np.abs(step) < 1e-9 * (1.0 + np.abs(lam))):
                break
        p = s + lam[..., None] * u
        if not np.all(np.isfinite(p)):
            raise ParameterError(
                f"measurement must be lines of sight that meet the terrain, got {zm!r:.80}"
            )
        return p[..., :2]

    def footprint_box(self, t):
        """Angular box ``(az_centre, az_lo, az_hi, el_lo, el_hi)`` bounding the ground footprint.

        ``az_lo`` and ``az_hi`` are offsets from ``az_centre`` (wrapped), so the box
        never straddles the :math:`\\pm\\pi` cut. ``t`` is a finite time (seconds).
        """
        t = check_real(t, "t")
        w = self.footprint_half_width
        corners = self.center + np.array([[-w, -w], [w, -w], [w, w], [-w, w]])
        ang = self._points(corners, t)
        az_c = float(self._points(self.center, t)[0])
        off = _wrap(ang[:, 0] - az_c)
        return az_c, float(off.min()), float(off.max()), float(ang[:, 1].min()), float(
            ang[:, 1].max()
        )

    def volume(self, t):
        """Area (rad^2) of the angular footprint box at time ``t``."""
        _, lo, hi, elo, ehi = self.footprint_box(t)
        return (hi - lo) * (ehi - elo)

    def sample_clutter(self, t, rng):
        """A Poisson(``clutter_rate``) number of false alarms (k, 2), uniform in the box.

        ``rng`` is a NumPy generator (the draws: ``rng.poisson``, then ``rng.uniform``).
        """
        check_generator(rng)
        az_c, lo, hi, elo, ehi = self.footprint_box(t)
        k = int(rng.poisson(self.clutter_rate))
        az = _wrap(az_c + rng.uniform(lo, hi, size=k))
        el = rng.uniform(elo, ehi, size=k)
        return np.column_stack([az, el])
