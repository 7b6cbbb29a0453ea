"""Scans: one frame of measurements each, and the scan simulator for any measurement model."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_integer_array,
    check_seed,
)

from .contracts import MeasurementModel, check_part

__all__ = ["CLUTTER", "Scan", "simulate_scans"]

CLUTTER = -1
"""Origin label of a false alarm."""

MAX_FRAMES = 10**7
"""The most frames :func:`simulate_scans` makes (``sensor.frame_rate`` times the truth's span)."""


@dataclass(frozen=True, eq=False)
class Scan:
    """One frame of measurements.

    Attributes
    ----------
    time : float
        Seconds.
    measurements : (m, d) float array
        One row per measurement, in the sensor's measurement space (``d`` its
        ``ndim_measurement``): azimuth and elevation in radians for
        :class:`~topotrack.tracking.AirborneEOSensor`, east and north in metres for
        :class:`~topotrack.tracking.CartesianSensor`, bearing (rad) and range (m) for
        :class:`~topotrack.tracking.RangeBearingSensor`.
    origins : (m,) int array
        Truth index of the vehicle that made each measurement, or ``CLUTTER``
        (-1). For evaluation only: the tracker never reads it.
    volume : float
        Size of the sensor's clutter region in measurement space (rad^2, m^2, rad m):
        the false-alarm density is the clutter rate over it.
    features : (m,) int array or None
        Target-type feature (classifier output) of each measurement.
    """

    time: float
    measurements: np.ndarray
    origins: np.ndarray
    volume: float
    features: np.ndarray | None = None


def _check_truth(times, positions):
    # real numbers (a str, bool or object array is refused, not cast); finite below
    times = check_array(times, "times", allow_nan=True, allow_inf=True)
    positions = check_array(positions, "positions", allow_nan=True, allow_inf=True)
    if times.ndim != 1 or times.size < 2:
        raise ValueError(f"times must be a 1-D array of length >= 2, got shape {times.shape}")
    if not np.all(np.isfinite(times)) or np.any(np.diff(times) <= 0):
        raise ValueError("times must be finite and strictly increasing")
    if positions.ndim != 3 or positions.shape[1] != times.size or positions.shape[2] not in (2, 3):
        raise ValueError(
            f"positions must have shape (n_targets, {times.size}, 2 or 3), got {positions.shape}"
        )
    if not np.all(np.isfinite(positions)):
        raise ValueError("positions must be finite")
    return times, positions


def simulate_scans(
    *,
    times,
    positions,
    sensor,
    seed,
    target_types=None,
    type_confusion=None,
    false_target_features=None,
):
    r"""Seeded scans of the ``sensor`` observing ground truth.

    Frames are at :math:`t_0 + k / f` (``sensor.frame_rate`` :math:`f`) up to the
    last truth time; truth positions are linearly interpolated to them and
    speeds come from central differences. Vehicle :math:`i` is detected with
    probability :math:`P_D(v_i)` (``sensor.detection``) and measured with the sensor's
    noise (``sensor.simulate``, e.g. :math:`h(p_i) + \mathcal N(0, \sigma^2 I)`, angles
    wrapped by ``sensor.canonical``); then a
    Poisson number of false alarms is added (``sensor.sample_clutter``) and the scan is
    shuffled. Any :class:`~topotrack.tracking.contracts.MeasurementModel` works.

    Parameters
    ----------
    times : (T,) array
        Truth times, seconds, strictly increasing.
    positions : (n_targets, T, 2 or 3) array
        East, north (and up) in metres; a third column is the ground height the
        sensor sees, otherwise the sensor's terrain gives it.
    sensor : MeasurementModel
        E.g. :class:`~topotrack.tracking.AirborneEOSensor`.
    seed : int or numpy.random.Generator
        An integer >= 0 or a generator (:func:`topotrack._validation.check_seed`).
    target_types : (n_targets,) int array, optional
        True type of each vehicle; with ``type_confusion`` each detection gets a
        feature drawn from row ``type_confusion[type]``.
    type_confusion : (n_types, n_features) array, optional
        Rows are :math:`p(\text{feature} \mid \text{type})`.
    false_target_features : (n_features,) array, optional
        :math:`p(\text{feature} \mid \text{false target})`, default uniform.

    Returns
    -------
    list of Scan

    Examples
    --------
    >>> from topotrack.tracking.sensor import AirborneEOSensor
    >>> t = np.linspace(0.0, 2.0, 3)
    >>> pos = np.stack([np.column_stack([10.0 * t, 0.0 * t])])
    >>> scans = simulate_scans(times=t, positions=pos,
    ...                        sensor=AirborneEOSensor(frame_rate=2.0), seed=0)
    >>> len(scans), scans[1].time
    (5, 0.5)
    """
    times, positions = _check_truth(times, positions)
    check_part(sensor, MeasurementModel, "sensor")
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(
        check_seed(seed))
    n_targets = positions.shape[0]
    with_types = type_confusion is not None
    if with_types:
        C = check_array(type_confusion, "type_confusion")
        if C.ndim != 2 or C.size == 0 or np.any(C < 0) or not np.allclose(C.sum(axis=1), 1.0):
            raise ParameterError("type_confusion must be a 2-D array of probability rows")
        if target_types is None:
            raise ParameterError("target_types must be given with type_confusion (the true "
                                 "type of each vehicle), got None")
        types = check_integer_array(target_types, "target_types")
        if types.shape != (n_targets,) or (n_targets and (types.min() < 0 or
                                                          types.max() >= C.shape[0])):
            raise ParameterError(
                f"target_types must be {n_targets} integers in [0, {C.shape[0]}), got {types!r}"
            )
        if false_target_features is None:
            fa = np.full(C.shape[1], 1.0 / C.shape[1])
        else:
            fa = check_array(false_target_features, "false_target_features")
            if fa.shape != (C.shape[1],) or np.any(fa < 0) or not np.isclose(fa.sum(), 1.0):
                raise ParameterError(
                    f"false_target_features must be {C.shape[1]} probabilities summing to 1"
                )
    span = (times[-1] - times[0]) * sensor.frame_rate
    if not span < MAX_FRAMES:
        raise ParameterError(
            f"sensor.frame_rate and times must give at most MAX_FRAMES = {MAX_FRAMES:g} frames, "
            f"got {sensor.frame_rate!r} frames per second over {times[-1] - times[0]:g} s"
        )
    n_frames = int(np.floor(span + 1e-9)) + 1
    frame_times = times[0] + np.arange(n_frames) / sensor.frame_rate
    velocities = np.gradient(positions[:, :, :2], times, axis=1)
    # every frame's truth at once: (n_frames, n_targets, columns); no targets: clutter only
    at = np.empty((n_frames, 0, positions.shape[2]))
    speed = np.empty((n_frames, 0))
    if n_targets:
        at = np.stack([np.stack([np.interp(frame_times, times, positions[i, :, c])
                                 for c in range(positions.shape[2])], axis=-1)
                       for i in range(n_targets)], axis=1)
        speed = np.stack([np.hypot(np.interp(frame_times, times, velocities[i, :, 0]),
                                   np.interp(frame_times, times, velocities[i, :, 1]))
                          for i in range(n_targets)], axis=1)
    scans = []
    for f, t in enumerate(frame_times):
        p = at[f]
        pd = sensor.detection.pd(speed[f])
        detected = np.flatnonzero(rng.random(n_targets) < pd)
        z = sensor.canonical(sensor.simulate(p[detected], float(t), rng))
        clutter = sensor.sample_clutter(t, rng)
        meas = np.vstack([z, clutter])
        origins = np.concatenate([detected, np.full(len(clutter), CLUTTER)]).astype(int)
        features = None
        if with_types:
            features = np.empty(len(meas), dtype=int)
            for j, o in enumerate(origins):
                probs = fa if o == CLUTTER else C[types[o]]
                features[j] = rng.choice(probs.size, p=probs)
        order = rng.permutation(len(meas))
        scans.append(
            Scan(
                time=float(t),
                measurements=meas[order],
                origins=origins[order],
                volume=float(sensor.volume(t)),
                features=None if features is None else features[order],
            )
        )
    return scans
