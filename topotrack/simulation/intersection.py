"""The tracker's test case: a speeder and a normal driver stopped side by side at a red light.

Both vehicles come from the west on the two lanes of the same approach, stop
at the stop line of a signalized four-way intersection (a few metres apart,
near standstill, where a kinematic tracker loses its grip on who is who), wait
for green and leave: straight on (parallel), or the right-lane vehicle turning
right / the left-lane one turning left. Afterwards their speed behavior
differs, which the topological behavior classifier can see.
"""

import functools
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from topotrack._validation import check_seed

from ._sumo import (
    LIBSUMO_LOCK,
    scratch_folder,
    scratch_folder_for_process,
    sumo_binary,
    sumo_home,
)
from .drivers import CLASS_NAMES, draw_driver_params, vtype_xml
from .network import INTERSECTION_TLS, build_intersection_network

__all__ = ["IntersectionTrial", "intersection_scenario"]

_EXITS = {"straight": "C2E", "right": "C2S", "left": "C2N"}
_TURN_OF_LANE = {0: "right", 1: "left"}  # the turn each approach lane allows besides straight


@dataclass(frozen=True, eq=False)
class IntersectionTrial:
    """Ground truth of one intersection trial.

    Attributes
    ----------
    times : (T,) ndarray
        Seconds since the first frame in which both vehicles are on the road.
    positions : (2, T, 3) ndarray
        East, north, up (metres) in a frame centred on the intersection.
    velocities : (2, T, 3) ndarray
        Velocity (m/s) from SUMO's speed, heading and slope.
    speeds : (2, T) ndarray
        SUMO's speed (m/s).
    behavior : (2,) ndarray of int
        0 normal, 1 speeder (aggressive).
    behavior_names : tuple of str
        ``("normal", "aggressive")``.
    driver_params : (2,) structured ndarray
        The vehicles' drawn vType attributes
        (see :func:`~topotrack.simulation.drivers.draw_driver_params`).
    t_intersection : float
        Time (same clock as ``times``) the light turns green: the split
        between "before" and "after" the intersection.
    lanes : (2,) ndarray of int
        Approach lane of each vehicle (0 right, 1 left).
    turns : tuple of str
        Each vehicle's way out: ``"straight"``, ``"right"`` or ``"left"``.
    roads : list of (k, 2) ndarray
        Lane centre lines (and the junction outline, closed) within
        ``roads_radius`` of the centre, for plotting.
    seed : int
        The seed that made the trial.
    knobs : dict
        The scenario parameters used.
    """

    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    speeds: np.ndarray
    behavior: np.ndarray
    behavior_names: tuple
    driver_params: np.ndarray
    t_intersection: float
    lanes: np.ndarray
    turns: tuple
    roads: list = field(repr=False)
    seed: int = 0
    knobs: dict = field(default_factory=dict)


_NET_DIR = None


@functools.lru_cache(maxsize=8)
def _network(approach_length, exit_length):
    global _NET_DIR
    if _NET_DIR is None:
        _NET_DIR = scratch_folder_for_process("intersection")
    sub = Path(_NET_DIR) / f"{approach_length!r}_{exit_length!r}"
    sub.mkdir(exist_ok=True)
    return build_intersection_network(sub, approach_length=approach_length, exit_length=exit_length)


def _clip_segment(p, q, r):
    """Liang-Barsky clip of segment pq to the square [-r, r]^2; None if outside."""
    t0, t1 = 0.0, 1.0
    d = q - p
    for k in range(2):
        for s, bound in ((-1.0, -r), (1.0, r)):
            # constraint s * (p + t d) <= s * bound, i.e. t * den <= num
            den = s * d[k]
            num = s * (bound - p[k])
            if den == 0:
                if num < 0:
                    return None
                continue
            t = num / den
            if den > 0:
                t1 = min(t1, t)
            else:
                t0 = max(t0, t)
    if t0 > t1:
        return None
    return p + t0 * d, p + t1 * d


def _clip_polyline(points, r):
    pieces, current = [], []
    for p, q in zip(points[:-1], points[1:], strict=True):
        seg = _clip_segment(p, q, r)
        if seg is None:
            if len(current) > 1:
                pieces.append(np.array(current))
            current = []
            continue
        a, b = seg
        if not current or not np.allclose(current[-1], a):
            if len(current) > 1:
                pieces.append(np.array(current))
            current = [a]
        current.append(b)
    if len(current) > 1:
        pieces.append(np.array(current))
    return pieces


def _roads(libsumo, radius):
    roads = []
    for lane in sorted(libsumo.lane.getIDList()):
        shape = np.array(libsumo.lane.getShape(lane), dtype=np.float64)[:, :2]
        roads += _clip_polyline(shape, radius)
    outline = np.array(libsumo.junction.getShape(INTERSECTION_TLS), dtype=np.float64)[:, :2]
    if len(outline):
        roads.append(np.vstack([outline, outline[:1]]))
    return roads


def _check_positive(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise TypeError(f"{name} must be a positive number, got {type(value).__name__}")
    if not value > 0 or not np.isfinite(value):
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return float(value)


def intersection_scenario(
    seed, *, frame_rate=10.0, approach_length=300.0, exit_length=1000.0,
    depart_spread=8.0, red_dwell=(2.0, 8.0), turn_probability=0.3, duration_after=40.0,
    roads_radius=120.0,
):  # fmt: skip
    r"""Simulate one trial: a speeder and a normal driver wait side by side at a red light.

    Two vehicles, one of each class (which one is the speeder, and which lane
    each takes, are drawn at random), enter the west arm of a four-way
    signalized intersection (:func:`~topotrack.simulation.network.build_intersection_network`)
    ``approach_length`` metres before it, at their desired speed, one after
    the other: departures :math:`d_i \sim U(0, \text{depart\_spread})` s. The
    light is red for them until both have stopped (speed < 0.1 m/s) at the
    stop line, side by side one lane (3.2 m) apart, and for a further
    :math:`U(\text{red\_dwell})` seconds; then it turns green at
    :math:`t_\times` (``t_intersection``). Each vehicle independently turns
    (the right lane right, the left lane left) with probability
    ``turn_probability``, else goes straight on. Lane changing is off, so they
    stay in their lanes. The trial is recorded every :math:`1/f` s
    (:math:`f` = ``frame_rate``, also SUMO's step) from the first frame in
    which both are on the road until ``duration_after`` seconds after green,
    or until one leaves the network (the trial is then cropped, never padded).

    The paper (Sec. "Tracker Numerical Examples", Fig. 22) shows "two vehicles
    where one has a driver who is a speeder and one who is a normal driver",
    tracked through an intersection, and gives no further geometry; this
    scenario is our concrete version.

    Parameters
    ----------
    seed : int
        Non-negative seed: classes, driver parameters, lanes, turns,
        departures, dwell and SUMO's seed.
    frame_rate : float, default=10.0
        Truth frames per second, at most 1000; the SUMO step is ``1 / frame_rate`` (SUMO's
        shortest is 1 ms) and must not exceed any driver's ``tau`` (0.6 s at least).
    approach_length, exit_length : float, default=300.0, 1000.0
        Arm lengths, metres.
    depart_spread : float, default=8.0
        Departures are drawn in [0, depart_spread] seconds, at most 3600 (an hour).
    red_dwell : (float, float), default=(2.0, 8.0)
        Range of the extra red time after both have stopped, seconds.
    turn_probability : float, default=0.3
        Probability that a vehicle turns (in [0, 1]).
    duration_after : float, default=40.0
        Seconds recorded after green.
    roads_radius : float, default=120.0
        Half width of the square in which ``roads`` are returned.

    Returns
    -------
    IntersectionTrial

    Examples
    --------
    >>> trial = intersection_scenario(0)
    >>> trial.positions.shape[0], sorted(trial.behavior.tolist())
    (2, [0, 1])
    >>> k = int(round(trial.t_intersection * 10))  # the frame the light turns green
    >>> gap = trial.positions[0, k, :2] - trial.positions[1, k, :2]
    >>> bool(float((gap**2).sum()) ** 0.5 < 5.0 and trial.speeds[:, k].max() < 0.1)
    True
    """
    seed = check_seed(seed, generator=False)
    frame_rate = _check_positive("frame_rate", frame_rate)
    approach_length = _check_positive("approach_length", approach_length)
    exit_length = _check_positive("exit_length", exit_length)
    duration_after = _check_positive("duration_after", duration_after)
    roads_radius = _check_positive("roads_radius", roads_radius)
    if frame_rate > 1000.0:
        raise ValueError(f"frame_rate must be at most 1000 frames per second (SUMO's shortest "
                         f"step is 1 ms), got {frame_rate!r}")  # fmt: skip
    if depart_spread != 0:
        depart_spread = _check_positive("depart_spread", depart_spread)
        if depart_spread > 3600.0:
            raise ValueError(f"depart_spread must be at most 3600 seconds, got {depart_spread!r}")
    try:
        lo, hi = (float(v) for v in red_dwell)
    except (TypeError, ValueError) as err:
        raise ValueError(
            f"red_dwell must be a pair (low, high) of seconds, got {red_dwell!r}"
        ) from err
    if not 0 <= lo <= hi or not np.isfinite(hi):
        raise ValueError(f"red_dwell must satisfy 0 <= low <= high, got {red_dwell!r}")
    if isinstance(turn_probability, (bool, str)) or not 0 <= turn_probability <= 1:
        raise ValueError(f"turn_probability must be in [0, 1], got {turn_probability!r}")
    step = 1.0 / frame_rate

    rng = np.random.default_rng(seed)
    behavior = rng.permutation(np.array([0, 1], dtype=np.int64))
    params = draw_driver_params(rng, behavior)
    if step > params["tau"].min():
        raise ValueError(
            f"frame_rate gives a SUMO step of {step} s, longer than a driver's tau "
            f"({params['tau'].min():.3f} s); use frame_rate >= {1 / params['tau'].min():.3f}"
        )
    lanes = rng.permutation(np.array([0, 1], dtype=np.int64))
    turns = tuple(
        _TURN_OF_LANE[int(lane)] if turn else "straight"
        for lane, turn in zip(lanes, rng.random(2) < turn_probability, strict=True)
    )
    departs = rng.uniform(0.0, depart_spread, size=2)
    # Departures on the step grid so that both are inserted exactly when asked.
    departs = np.round(departs / step) * step
    dwell = float(rng.uniform(lo, hi))
    sumo_seed = int(rng.integers(0, 2**31 - 1))
    knobs = {
        "frame_rate": frame_rate, "approach_length": approach_length,
        "exit_length": exit_length, "depart_spread": float(depart_spread),
        "red_dwell": (lo, hi), "turn_probability": float(turn_probability),
        "duration_after": duration_after, "roads_radius": roads_radius,
        "departs": departs.tolist(), "dwell": dwell, "sumo_seed": sumo_seed,
    }  # fmt: skip

    import libsumo

    sumo_home()
    net_file = _network(approach_length, exit_length)
    with scratch_folder("trial") as tmp:
        rou = Path(tmp) / "trial.rou.xml"
        lines = ["<routes>"]
        for i in range(2):
            lines.append("    " + vtype_xml(f"t{i}", params[i], lane_change=False))
        for i in np.argsort(departs, kind="stable"):
            lines.append(
                f'    <vehicle id="{i}" type="t{i}" depart="{float(departs[i])!r}" '
                f'departLane="{lanes[i]}" departSpeed="desired">\n'
                f'        <route edges="W2C {_EXITS[turns[i]]}"/>\n    </vehicle>'
            )
        lines.append("</routes>\n")
        rou.write_text("\n".join(lines), encoding="utf-8")
        cmd = [
            sumo_binary("sumo"), "-n", str(net_file), "-r", str(rou), "--seed", str(sumo_seed),
            "--step-length", repr(step), "--collision.check-junctions", "true",
            "--collision.action", "warn", "--no-step-log", "true", "--no-warnings", "true",
        ]  # fmt: skip
        with LIBSUMO_LOCK:
            libsumo.start(cmd)
            try:
                result = _simulate(libsumo, step, duration_after, dwell, roads_radius)
            finally:
                libsumo.close()
    times, positions, velocities, speeds, t_green, roads = result
    # Frame k is at k / frame_rate exactly (SUMO's clock minus the first frame, on its grid).
    frames = np.round((times - times[0]) / step)
    return IntersectionTrial(
        times=frames / frame_rate,
        positions=positions,
        velocities=velocities,
        speeds=speeds,
        behavior=behavior,
        behavior_names=CLASS_NAMES,
        driver_params=params,
        t_intersection=float(np.round((t_green - times[0]) / step) / frame_rate),
        lanes=lanes,
        turns=turns,
        roads=roads,
        seed=seed,
        knobs=knobs,
    )


def _simulate(libsumo, step, duration_after, dwell, roads_radius):
    tls = INTERSECTION_TLS
    links = libsumo.trafficlight.getControlledLinks(tls)
    red = "r" * len(links)
    green = "".join(
        "G" if any(link[0].startswith("W2C_") for link in group) else "r" for group in links
    )
    libsumo.trafficlight.setRedYellowGreenState(tls, red)
    roads = _roads(libsumo, roads_radius)
    ids = ("0", "1")
    frames, t_stop, t_green = [], None, None
    t_max = 600.0
    while True:
        libsumo.simulationStep()
        now = libsumo.simulation.getTime()
        for vid in libsumo.simulation.getDepartedIDList():
            libsumo.vehicle.setLaneChangeMode(vid, 0)  # no lane changes: stay side by side
        present = set(libsumo.vehicle.getIDList())
        if frames and not present.issuperset(ids):
            break  # one vehicle has left the network: crop here
        if present.issuperset(ids):
            row = []
            for vid in ids:
                x, y, z = libsumo.vehicle.getPosition3D(vid)
                v = libsumo.vehicle.getSpeed(vid)
                heading = np.deg2rad(libsumo.vehicle.getAngle(vid))  # clockwise from north
                slope = np.deg2rad(libsumo.vehicle.getSlope(vid))
                vh = v * np.cos(slope)
                row.append((x, y, z, vh * np.sin(heading), vh * np.cos(heading),
                            v * np.sin(slope), v))  # fmt: skip
            frames.append((now, row))
            if t_green is None:
                if t_stop is None and all(r[6] < 0.1 for r in row):
                    t_stop = now
                if t_stop is not None and now >= t_stop + dwell - 1e-9:
                    libsumo.trafficlight.setRedYellowGreenState(tls, green)
                    t_green = now
            elif now >= t_green + duration_after - 1e-9:
                break
        if now > t_max:
            raise RuntimeError(f"intersection trial did not finish within {t_max} s of simulation")
    if t_green is None:
        raise RuntimeError("the vehicles never both stopped at the red light")
    times = np.array([f[0] for f in frames], dtype=np.float64)
    data = np.array([f[1] for f in frames], dtype=np.float64)  # (T, 2, 7)
    data = np.transpose(data, (1, 0, 2))
    return times, data[..., 0:3].copy(), data[..., 3:6].copy(), data[..., 6].copy(), t_green, roads
