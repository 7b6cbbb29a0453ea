"""Synthetic ground truth for tests and examples (no simulator needed)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from topotrack._validation import ParameterError, check_array, check_positive, check_real

__all__ = ["Truth", "crossing_truth", "stop_and_go_truth"]

MAX_SAMPLES = 10**7
"""The most truth samples (``duration / dt + 1``) a synthetic truth may have."""


def _sample_times(duration, dt, names, got):
    """``0, dt, ..., duration``: at least two samples (``dt <= duration``), at most
    :data:`MAX_SAMPLES`; ``names`` are the parameters that set the duration, ``got`` their
    values."""
    if dt > duration:
        raise ParameterError(f"dt must be at most the duration ({duration:g} s: at least two "
                             f"samples), got {dt!r}")  # fmt: skip
    if duration / dt + 1 > MAX_SAMPLES:
        raise ParameterError(
            f"{names} must give at most MAX_SAMPLES = {MAX_SAMPLES:g} samples at dt = {dt:g} s "
            f"(a duration of at most {dt * (MAX_SAMPLES - 1):g} s), got {got}: "
            f"{duration:g} s"
        )
    return np.arange(0.0, duration + dt / 2, dt)


@dataclass(frozen=True, eq=False)
class Truth:
    """Ground truth in the layout the SUMO scenario returns.

    Attributes
    ----------
    times : (T,) float array
    positions : (n_targets, T, 2) float array
    t_intersection : float
        When the vehicles are closest.
    """

    times: np.ndarray
    positions: np.ndarray
    t_intersection: float


def crossing_truth(*, speed=10.0, angle=np.pi / 2, duration=30.0, dt=0.1, offset=0.0):
    r"""Two constant-velocity vehicles whose paths cross at the origin at ``duration / 2``.

    Vehicle 0 drives east, vehicle 1 along the direction ``angle`` (radians from
    east), both at ``speed`` m/s; vehicle 1 is shifted by ``offset`` metres
    perpendicular to its path, so ``offset`` is the miss distance.

    Examples
    --------
    >>> truth = crossing_truth(duration=2.0, dt=1.0)
    >>> truth.positions[:, 1]
    array([[0., 0.],
           [0., 0.]])
    """
    speed = check_real(speed, "speed")
    angle = check_real(angle, "angle")
    duration = check_positive(duration, "duration")
    dt = check_positive(dt, "dt")
    offset = check_real(offset, "offset")
    times = _sample_times(duration, dt, "duration", f"duration={duration!r}")
    s = speed * (times - duration / 2)
    d1 = np.array([np.cos(angle), np.sin(angle)])
    n1 = np.array([-d1[1], d1[0]])
    p0 = np.column_stack([s, np.zeros_like(s)])
    p1 = s[:, None] * d1 + offset * n1
    return Truth(times=times, positions=np.stack([p0, p1]) + 0.0, t_intersection=duration / 2)


def stop_and_go_truth(
    *, speeds=(12.0, 8.0), gap=6.0, stop=5.0, decel=3.0, approach=40.0, dt=0.1
):
    r"""Two vehicles driving east side by side, ``gap`` metres apart, that brake to a
    stop at :math:`x = 0`, wait ``stop`` seconds and leave at their own speeds.

    Each vehicle brakes and accelerates at ``decel`` m/s^2; vehicle :math:`i`
    starts ``approach`` metres before its braking point at speed ``speeds[i]``.

    Examples
    --------
    >>> truth = stop_and_go_truth(dt=0.5)
    >>> bool(np.allclose(truth.positions[:, :, 1].max(axis=1), [0.0, 6.0]))
    True
    """
    speeds = check_array(speeds, "speeds", ndim=1, min_size=1, minimum=0.0, open_minimum=True)
    gap = check_real(gap, "gap")
    stop = check_real(stop, "stop", minimum=0.0)
    decel = check_positive(decel, "decel")
    approach = check_positive(approach, "approach")
    dt = check_positive(dt, "dt")
    profiles = []
    for v in speeds.tolist():
        t_brake = v / decel
        d_brake = v * t_brake / 2
        t0 = approach / v
        profiles.append((v, t0, t_brake, d_brake))
    t_stop_end = max(t0 + tb for _, t0, tb, _ in profiles) + stop
    duration = t_stop_end + max(tb for _, _, tb, _ in profiles) + approach / min(speeds)
    times = _sample_times(duration, dt, "speeds, stop, decel and approach",
                          f"speeds={speeds.tolist()!r:.40}, stop={stop!r}, decel={decel!r}, "
                          f"approach={approach!r}")
    positions = []
    for i, (v, t0, tb, db) in enumerate(profiles):
        x = np.empty_like(times)
        start = -(approach + db)
        for k, t in enumerate(times):
            if t < t0:
                x[k] = start + v * t
            elif t < t0 + tb:
                u = t - t0
                x[k] = start + approach + v * u - decel * u**2 / 2
            elif t < t_stop_end:
                x[k] = 0.0
            else:
                u = t - t_stop_end
                x[k] = decel * u**2 / 2 if u < tb else db + v * (u - tb)
        positions.append(np.column_stack([x, np.full_like(x, i * gap)]))
    return Truth(times=times, positions=np.stack(positions), t_intersection=t_stop_end)
