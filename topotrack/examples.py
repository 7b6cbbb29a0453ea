"""Small hand-made signals for the persistence tutorial and the tests.

The paper's motivating story (Section "A poor choice: transient critical
values"): two vehicles enter a freeway with a 65 MPH limit and reach the same top
speed of 70 MPH.  Vehicle A speeds up evenly, holds nearly constant speed and
slows gradually at the exit; vehicle B guns it, speeds up and slows down while
passing and tailgating, and exits with a sharp deceleration.  Their maximum
speeds are equal; their shapes, and so their persistence diagrams, are not.

The profiles are piecewise linear through documented control points, so their
critical values are exactly the control values and every persistence pair can
be checked by hand.
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import check_array, check_integer, check_positive

__all__ = ["FREEWAY_CONTROL_POINTS", "freeway_speed_profiles", "critical_points"]

FREEWAY_CONTROL_POINTS = {
    "normal": (
        (0.0, 25.0),  # on-ramp
        (60.0, 69.0),  # even acceleration up to near 70
        (110.0, 67.5),  # a small sag
        (200.0, 70.0),  # top speed
        (290.0, 68.5),
        (360.0, 30.0),  # gradual exit
    ),
    "aggressive": (
        (0.0, 25.0),
        (20.0, 66.0),  # guns it
        (45.0, 61.0),  # slows behind traffic
        (70.0, 69.0),  # passes
        (100.0, 63.0),  # tailgates
        (130.0, 67.5),
        (160.0, 64.5),
        (200.0, 70.0),  # top speed: the same as the normal driver's
        (250.0, 62.0),
        (300.0, 68.0),
        (345.0, 66.5),
        (360.0, 35.0),  # sharp deceleration at the exit
    ),
}
"""Control points (time in s, speed in MPH) of the two tutorial profiles."""


def freeway_speed_profiles(*, n_samples=361, duration=360.0):
    """The two freeway speed profiles of the paper's example, sampled on a regular grid.

    Parameters
    ----------
    n_samples : int, default=361
        Number of samples over ``[0, duration]`` (at least 2).
    duration : float, default=360.0
        Length of the profiles in seconds (the control points are scaled to it).

    Returns
    -------
    times : (n_samples,) ndarray
        Seconds.
    profiles : dict of str to (n_samples,) ndarray
        ``"normal"`` and ``"aggressive"`` speeds in MPH.

    Examples
    --------
    >>> t, p = freeway_speed_profiles(n_samples=5)
    >>> t
    array([  0.,  90., 180., 270., 360.])
    >>> float(p["normal"].max()) <= 70.0
    True
    """
    check_integer(n_samples, "n_samples", minimum=2)
    duration = check_positive(duration, "duration")
    times = np.linspace(0.0, duration, n_samples)
    profiles = {}
    for name, points in FREEWAY_CONTROL_POINTS.items():
        t, v = np.asarray(points).T
        profiles[name] = np.interp(times, t * duration / 360.0, v)
    return times, profiles


def critical_points(values):
    """Indices of the local minima and maxima of a sampled, linearly interpolated function.

    Endpoints count (a function that rises from its first sample has a local
    minimum there).  Plateaus are reduced to their first sample.

    Returns
    -------
    minima, maxima : ndarray of int
        Indices into ``values``, increasing.

    Examples
    --------
    >>> critical_points([3.0, 1.0, 2.0, 2.0, 0.0, 4.0])
    (array([1, 4]), array([0, 2, 5]))
    """
    x = check_array(values, "values", allow_nan=True, allow_inf=True)
    if x.ndim != 1 or x.size == 0:
        raise ValueError(f"values must be a non-empty 1-D array, got shape {x.shape}")
    if not np.isfinite(x).all():
        raise ValueError("values must be finite, got NaN or inf")
    keep = np.concatenate([[True], np.diff(x) != 0])  # first sample of each plateau
    idx = np.flatnonzero(keep)
    y = x[idx]
    if y.size == 1:
        return np.array([0]), np.array([], dtype=int)
    left = np.concatenate([[np.inf], y[:-1]])
    right = np.concatenate([y[1:], [np.inf]])
    minima = idx[(y < left) & (y < right)]
    left = np.concatenate([[-np.inf], y[:-1]])
    right = np.concatenate([y[1:], [-np.inf]])
    maxima = idx[(y > left) & (y > right)]
    return minima, maxima
