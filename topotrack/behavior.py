"""Behavior functions of a track: speed, acceleration and turning.

The paper (Section "Behavior Functions") computes, from a tracklet's positions
:math:`p_i = (x_i, y_i, z_i)` at times :math:`t_0 < t_1 < \\dots < t_{n-1}`, the
velocity by finite differences and three functions of it:

.. math::

    v_i = \\frac{p_i - p_{i-1}}{t_i - t_{i-1}}, \\qquad
    s_i = \\lVert v_i \\rVert, \\qquad
    a_i = \\lVert \\dot v_i \\rVert, \\qquad
    T_i = \\frac{\\lVert v_i \\rVert + \\lVert v_{i+1} \\rVert}{2} \\sin\\theta_i ,

with :math:`\\theta_i` the angle between :math:`v_i` and :math:`v_{i+1}`.

Lengths: from ``n`` samples, :func:`velocity` and :func:`speed` return ``n - 1``
values, :func:`acceleration` and :func:`turning` return ``n - 2``.

Sampling may be irregular.  A backward difference :math:`v_i` is the mean
velocity over :math:`[t_{i-1}, t_i]`, so it belongs to the midpoint
:math:`m_i = (t_{i-1} + t_i)/2`; the acceleration differentiates the velocities
over those midpoints, :math:`\\dot v_i = (v_{i+1} - v_i) / (m_{i+1} - m_i)`, which
is exact for motion of constant acceleration on any time grid (dividing by
:math:`t_{i+1} - t_i` instead, as "estimated similarly to v" might be read, is
not).  :func:`sample_times` returns the time each value belongs to.
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import ParameterError, check_array, check_increasing, check_integer

__all__ = [
    "velocity",
    "speed",
    "acceleration",
    "turning",
    "sample_times",
    "behavior_functions",
    "sliding_windows",
    "BEHAVIOR_FUNCTIONS",
]


def _check_dims(positions, shape):
    """``positions`` (an array) has a last axis of 2 or 3 coordinates and ``shape`` before it."""
    if positions.shape[:-1] != shape or positions.shape[-1] not in (2, 3):
        want = ", ".join(["n_tracks"] * (len(shape) == 2) + ["n"])
        raise ParameterError(f"positions must have shape ({want}, 2) or ({want}, 3), got shape "
                             f"{positions.shape}")  # fmt: skip


def _validate_track(positions, times):
    times = check_increasing(times, "times", min_size=0)
    positions = check_array(positions, "positions", ndim=2)
    if positions.shape[0] != times.shape[0]:
        raise ParameterError(
            f"times and positions must have the same length, got {times.shape[0]} times "
            f"and {positions.shape[0]} positions"
        )
    _check_dims(positions, times.shape)
    return positions, times


def _require_samples(n, needed, what):
    if n < needed:
        raise ValueError(f"{what} needs at least {needed} samples, got {n}")


# Kernels: positions (..., n, d), times (..., n), already validated.


def _velocity(p, t):
    return np.diff(p, axis=-2) / np.diff(t, axis=-1)[..., None]


def _speed(p, t):
    return np.linalg.norm(_velocity(p, t), axis=-1)


def _acceleration(p, t):
    dv = np.diff(_velocity(p, t), axis=-2) / np.diff(_midpoints(t), axis=-1)[..., None]
    return np.linalg.norm(dv, axis=-1)


def _turning(p, t):
    v = _velocity(p, t)
    if v.shape[-1] == 2:
        v = np.concatenate([v, np.zeros(v.shape[:-1] + (1,))], axis=-1)
    s = np.linalg.norm(v, axis=-1)
    cross = np.linalg.norm(np.cross(v[..., :-1, :], v[..., 1:, :]), axis=-1)
    denom = s[..., :-1] * s[..., 1:]
    sin_theta = np.divide(cross, denom, out=np.zeros_like(cross), where=denom > 0)
    return 0.5 * (s[..., :-1] + s[..., 1:]) * sin_theta


_KERNELS = {"speed": (_speed, 2), "acceleration": (_acceleration, 3), "turning": (_turning, 3)}


def velocity(positions, times):
    """Backward-difference velocity :math:`v_i = (p_i - p_{i-1}) / (t_i - t_{i-1})`.

    Parameters
    ----------
    positions : (n, d) array-like
        Positions in metres, ``d`` = 2 or 3.
    times : (n,) array-like
        Strictly increasing sample times in seconds (irregular spacing allowed).

    Returns
    -------
    (n - 1, d) ndarray
        Velocities in m/s; row ``i`` is the mean velocity over ``[t_i, t_{i+1}]``.

    Examples
    --------
    >>> velocity([[0, 0], [1, 0], [3, 0]], [0.0, 1.0, 2.0])
    array([[1., 0.],
           [2., 0.]])
    """
    positions, times = _validate_track(positions, times)
    _require_samples(times.size, 2, "velocity")
    return _velocity(positions, times)


def speed(positions, times):
    """Speed :math:`s_i = \\lVert v_i \\rVert` in m/s, ``n - 1`` values from ``n`` samples.

    Examples
    --------
    >>> speed([[0, 0], [3, 4], [3, 4]], [0.0, 1.0, 3.0])
    array([5., 0.])
    """
    positions, times = _validate_track(positions, times)
    _require_samples(times.size, 2, "speed")
    return _speed(positions, times)


def _midpoints(times):
    return 0.5 * (times[..., 1:] + times[..., :-1])


def acceleration(positions, times):
    """Acceleration magnitude :math:`a_i = \\lVert \\dot v_i \\rVert` in m/s², ``n - 2`` values.

    The velocities :math:`v_i` (see :func:`velocity`) sit at the midpoints of their
    sampling intervals; :math:`\\dot v_i = (v_{i+1} - v_i)/(m_{i+1} - m_i)`, exact
    for constant acceleration on any increasing time grid.

    Examples
    --------
    >>> t = [0.0, 1.0, 3.0, 3.5]
    >>> x = [[0.5 * 2.0 * ti**2, 0.0] for ti in t]   # constant 2 m/s^2
    >>> acceleration(x, t)
    array([2., 2.])
    """
    positions, times = _validate_track(positions, times)
    _require_samples(times.size, 3, "acceleration")
    return _acceleration(positions, times)


def turning(positions, times):
    """Turning, ``n - 2`` values: speed times the sine of the turn between velocities.

    .. math:: T_i = \\tfrac12(\\lVert v_i\\rVert + \\lVert v_{i+1}\\rVert)\\sin\\theta_i

    :math:`\\theta_i \\in [0, \\pi]` is the (unsigned) angle between consecutive
    velocities, so :math:`T_i \\ge 0` and a car in a straight line scores 0.
    Where a velocity is zero the angle is undefined; we set :math:`\\sin\\theta_i = 0`
    there (a standing vehicle does not turn).

    Examples
    --------
    >>> # a quarter turn at 1 m/s: east, then north
    >>> turning([[0, 0], [1, 0], [1, 1]], [0.0, 1.0, 2.0])
    array([1.])
    """
    positions, times = _validate_track(positions, times)
    _require_samples(times.size, 3, "turning")
    return _turning(positions, times)


def sample_times(times, kind):
    """The time each value of behavior function ``kind`` belongs to.

    Speed values sit at interval midpoints (``n - 1`` times); acceleration and
    turning values at the interior samples :math:`t_1, \\dots, t_{n-2}` (for
    acceleration, the midpoint of :math:`m_i, m_{i+1}` on a regular grid). ``times`` are
    one track's: finite, strictly increasing, at least as many as the function needs
    (2 for speed, 3 for the others).

    Examples
    --------
    >>> sample_times([0.0, 1.0, 2.0, 3.0], "speed")
    array([0.5, 1.5, 2.5])
    >>> sample_times([0.0, 1.0, 2.0, 3.0], "turning")
    array([1., 2.])
    """
    if not isinstance(kind, str) or kind not in BEHAVIOR_FUNCTIONS:
        raise ParameterError(f"kind must be one of {sorted(BEHAVIOR_FUNCTIONS)}, got {kind!r}")
    times = check_increasing(times, "times", min_size=_KERNELS[kind][1])
    if kind == "speed":
        return _midpoints(times)
    return times[1:-1].copy()


BEHAVIOR_FUNCTIONS = {"speed": speed, "acceleration": acceleration, "turning": turning}
"""The behavior functions by name."""


def behavior_functions(positions, times, *, kinds=("speed", "acceleration", "turning")):
    """Behavior functions of one track or of a batch of tracks.

    Parameters
    ----------
    positions : (n, d) or (n_tracks, n, d) array-like
        One track, or several tracks of equal length.
    times : (n,) or (n_tracks, n) array-like
        Sample times: shared by all tracks, or one row per track.
    kinds : sequence of str, default=("speed", "acceleration", "turning")
        Which functions, names from :data:`BEHAVIOR_FUNCTIONS`.

    Returns
    -------
    dict of str to ndarray
        For each kind, an array of shape ``(len,)`` for one track, or
        ``(n_tracks, len)`` for a batch (``len`` as documented per function); a batch of
        no tracks, ``(0, n, d)``, gives ``(0, len)`` arrays.

    Examples
    --------
    >>> pos = [[[0, 0], [1, 0], [2, 0]], [[0, 0], [0, 2], [0, 4]]]
    >>> behavior_functions(pos, [0.0, 1.0, 2.0], kinds=["speed"])["speed"]
    array([[1., 1.],
           [2., 2.]])
    """
    if isinstance(kinds, str) or not hasattr(kinds, "__iter__"):
        raise ParameterError(f"kinds must be a non-empty list of names from "
                             f"{sorted(BEHAVIOR_FUNCTIONS)}, got {kinds!r}")  # fmt: skip
    kinds = list(kinds)
    unknown = [k for k in kinds if not isinstance(k, str) or k not in BEHAVIOR_FUNCTIONS]
    if unknown or not kinds:
        raise ParameterError(
            f"kinds must be a non-empty list of names from {sorted(BEHAVIOR_FUNCTIONS)}, "
            f"got {kinds!r}"
        )
    positions = check_array(positions, "positions", allow_nan=True, allow_inf=True)
    if positions.ndim == 2:
        return {k: BEHAVIOR_FUNCTIONS[k](positions, times) for k in kinds}
    if positions.ndim != 3:
        raise ParameterError(
            f"positions must have shape (n, d) or (n_tracks, n, d), got shape {positions.shape}"
        )
    times = check_array(times, "times")
    if times.ndim == 1:
        times = check_increasing(times, "times", min_size=0)  # the shared grid
        grid = times
    elif times.shape == positions.shape[:2]:
        grid = None
    else:
        raise ParameterError(
            f"times must have shape (n,) or (n_tracks, n) = {positions.shape[:2]}, "
            f"got shape {times.shape}"
        )
    if times.shape[-1] != positions.shape[1]:
        raise ParameterError(f"times must have one entry per sample of positions "
                             f"({positions.shape[1]}), got shape {times.shape}")  # fmt: skip
    _check_dims(positions, (positions.shape[0], times.shape[-1]))
    for i in range(positions.shape[0]) if grid is None else ():
        check_increasing(times[i], f"times[{i}]", min_size=0)
    if not np.all(np.isfinite(positions)):
        bad = int(np.flatnonzero(~np.isfinite(positions).all(axis=(1, 2)))[0])
        raise ParameterError(f"positions must be finite, got NaN or inf values in track {bad}")
    out = {}
    for k in kinds:
        kernel, needed = _KERNELS[k]
        _require_samples(positions.shape[1], needed, k)
        out[k] = kernel(positions, times)
    return out


def sliding_windows(values, length, *, step=1):
    """Consecutive windows of ``length`` values, ``step`` apart.

    Parameters
    ----------
    values : (n,) array-like
        A behavior function (finite real numbers).
    length : int
        Window length in samples, ``1 <= length <= n``.
    step : int, default=1
        Offset between the starts of consecutive windows.

    Returns
    -------
    (n_windows, length) ndarray
        A read-only view; ``n_windows = (n - length) // step + 1``.

    Examples
    --------
    >>> sliding_windows([1, 2, 3, 4, 5], 3, step=2)
    array([[1., 2., 3.],
           [3., 4., 5.]])
    """
    values = check_array(values, "values", ndim=1)
    check_integer(length, "length", minimum=1)
    check_integer(step, "step", minimum=1)
    if length > values.size:
        raise ValueError(
            f"length must not exceed the number of values ({values.size}), got {length}"
        )
    return np.lib.stride_tricks.sliding_window_view(values, length)[::step]
