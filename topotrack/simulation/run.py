"""Running SUMO through libsumo and recording the behavior data set.

The recipe, end to end (every random choice drawn from one ``seed``):

1. A city grid (:func:`~topotrack.simulation.network.build_grid_network`,
   7 x 7 signalized junctions, 250 m blocks, two lanes, 50 km/h).
2. Balanced labels (a random permutation of alternating 0/1), per-vehicle
   driver parameters (:func:`~topotrack.simulation.drivers.draw_driver_params`).
3. For each vehicle a route: a random walk over the grid's streets, never
   turning back, at least :data:`ROUTE_LENGTH` metres long, so that even the
   fastest driver is still on it after the last sample.
4. Vehicles are simulated in fixed chunks of ``chunk_size`` vehicles (one SUMO
   run each, its own SUMO ``--seed``), departing :data:`DEPART_SPACING`
   seconds apart from random streets, so that each chunk's traffic interacts
   at the lights and on shared streets. The chunks, not the jobs, fix the
   result: any ``n_jobs`` gives the same bytes.
5. Each step of :data:`STEP_LENGTH` s, every vehicle on the network is
   watched; from its insertion on, every :data:`SAMPLE_INTERVAL` s its
   ``getPosition3D`` is recorded, and after its last sample it is removed.
"""

import re
from pathlib import Path

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_bool,
    check_integer,
    check_n_jobs,
    check_path,
    check_seed,
)

from ._sumo import LIBSUMO_LOCK, scratch_folder, sumo_binary, sumo_home, sumo_version
from .drivers import CLASS_NAMES, DRIVER_VARIANTS, draw_driver_params, vtype_xml
from .network import build_grid_network

__all__ = [
    "DEFAULT_SEED",
    "generate_behavior_dataset",
    "behavior_sumo_options",
    "write_sumo_config",
    "GRID",
    "STEP_LENGTH",
    "SAMPLE_INTERVAL",
    "ROUTE_LENGTH",
    "DEPART_SPACING",
    "CHUNK_SIZE",
]

DEFAULT_SEED = 20190101
"""Seed of the shipped behavior data set."""

GRID = {"n_junctions": 7, "block_length": 250.0, "lanes": 2, "speed": 13.89}
"""The city grid's parameters (see ``build_grid_network``)."""

STEP_LENGTH = 0.5
"""SUMO step, seconds: finer than the sampling and below every driver's ``tau`` (>= 0.6 s)."""

SAMPLE_INTERVAL = 1.0
"""Seconds between two recorded positions."""

LANECHANGE_DURATION = 2.0
"""``--lanechange.duration`` (s): lane changes take time instead of jumping 3.2 m sideways."""

ROUTE_LENGTH = 9000.0
"""Minimum route length, metres (fastest driver: 13.89 m/s * 1.35 * 360 s = 6.75 km)."""

DEPART_SPACING = 1.0
"""Seconds between consecutive departures within a chunk."""

CHUNK_SIZE = 100
"""Vehicles per SUMO run."""

TIME_TO_TELEPORT = 300.0
"""SUMO's default jam-teleport time, kept so that a gridlock shows up (and is reported)."""


def behavior_sumo_options(step_length=STEP_LENGTH):
    """The SUMO options of every behavior run, as ``(name, value)`` pairs."""
    return [
        ("step-length", repr(float(step_length))),
        ("lanechange.duration", repr(LANECHANGE_DURATION)),
        ("collision.check-junctions", "true"),
        ("collision.action", "warn"),
        ("time-to-teleport", repr(TIME_TO_TELEPORT)),
        ("no-step-log", "true"),
        ("no-warnings", "true"),
    ]


def write_sumo_config(path, net_file, options):
    """Write a ``.sumocfg`` naming ``net_file`` (relative to it) and ``options``."""
    path, net_file = check_path(path), check_path(net_file, "net_file")
    options = list(options) if isinstance(options, (list, tuple)) else options
    if not isinstance(options, list) or not all(
            isinstance(o, (tuple, list)) and len(o) == 2 and isinstance(o[0], str)
            and re.fullmatch(r"[A-Za-z0-9_.-]+", o[0]) and not set('"<>&') & set(str(o[1]))
            for o in options):
        raise ParameterError(f"options must be (name, value) pairs of SUMO options (plain "
                             f"names, values without quotes or <>&), got {options!r}"[:200])
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<configuration>",
        "    <input>",
        f'        <net-file value="{Path(net_file).name}"/>',
        "    </input>",
        "    <processing>",
    ]
    lines += [f'        <{name} value="{value}"/>' for name, value in options]
    lines += ["    </processing>", "</configuration>", ""]
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


def _grid_successors(net_file):
    import sumolib

    net = sumolib.net.readNet(str(net_file))
    succ = {}
    length = {}
    for edge in net.getEdges(withInternal=False):
        back = edge.getFromNode().getID()
        nxt = sorted(
            e.getID() for e in edge.getToNode().getOutgoing() if e.getToNode().getID() != back
        )
        succ[edge.getID()] = nxt
        length[edge.getID()] = edge.getLength()
    return succ, length


def _random_routes(rng, succ, length, n, min_length):
    edges = sorted(succ)
    routes = []
    for start in rng.integers(0, len(edges), size=n):
        route = [edges[start]]
        total = length[route[0]]
        while total < min_length:
            options = succ[route[-1]]
            route.append(options[rng.integers(0, len(options))])
            total += length[route[-1]]
        routes.append(route)
    return routes


def _run_chunk(net_file, sumo_seed, vehicles, n_samples, step_length, sample_interval):
    """Simulate one chunk; ``vehicles`` is a list of (params_row_dict, route, depart)."""
    import libsumo

    sumo_home()
    every = int(round(sample_interval / step_length))
    m = len(vehicles)
    positions = np.full((m, n_samples, 3), np.nan)
    depart = np.full(m, np.nan)
    collisions = np.zeros(m, dtype=np.int64)
    teleports = np.zeros(m, dtype=np.int64)
    emergency = np.zeros(m, dtype=np.int64)
    complete = np.zeros(m, dtype=bool)
    decel = np.array([v[0]["decel"] for v in vehicles])
    with scratch_folder("sumo") as tmp:
        rou = Path(tmp) / "chunk.rou.xml"
        lines = ["<routes>"]
        for i, (params, route, t0) in enumerate(vehicles):
            lines.append("    " + vtype_xml(f"t{i}", params))
            lines.append(
                f'    <vehicle id="{i}" type="t{i}" depart="{t0!r}" departLane="best" '
                f'departSpeed="0">\n        <route edges="{" ".join(route)}"/>\n    </vehicle>'
            )
        lines.append("</routes>\n")
        rou.write_text("\n".join(lines), encoding="utf-8")
        cmd = [sumo_binary("sumo"), "-n", str(net_file), "-r", str(rou), "--seed", str(sumo_seed)]
        for name, value in behavior_sumo_options(step_length):
            cmd += [f"--{name}", value]
        t_end = max(v[2] for v in vehicles) + 3 * n_samples * sample_interval
        with LIBSUMO_LOCK:
            libsumo.start(cmd)
            try:
                active = {}  # index -> steps since departure
                n_done = 0
                while n_done < m and libsumo.simulation.getTime() < t_end:
                    libsumo.simulationStep()
                    for vid in libsumo.simulation.getDepartedIDList():
                        active[int(vid)] = 0
                        depart[int(vid)] = libsumo.vehicle.getDeparture(vid)
                    for vid in libsumo.simulation.getStartingTeleportIDList():
                        teleports[int(vid)] += 1
                    for vid in libsumo.simulation.getCollidingVehiclesIDList():
                        collisions[int(vid)] += 1
                    for vid in libsumo.simulation.getArrivedIDList():
                        if active.pop(int(vid), None) is not None:
                            n_done += 1  # left its route before its last sample
                    for i in list(active):
                        vid = str(i)
                        if libsumo.vehicle.getAcceleration(vid) < -decel[i] - 1e-9:
                            emergency[i] += 1
                        steps = active[i]
                        active[i] = steps + 1
                        if steps % every:
                            continue
                        k = steps // every
                        positions[i, k] = libsumo.vehicle.getPosition3D(vid)
                        if k == n_samples - 1:
                            complete[i] = True
                            libsumo.vehicle.remove(vid)
                            del active[i]
                            n_done += 1
            finally:
                libsumo.close()
    return positions, depart, collisions, teleports, emergency, complete


def generate_behavior_dataset(
    n_paths=1000, n_samples=360, seed=DEFAULT_SEED, *, n_jobs=1, chunk_size=CHUNK_SIZE,
    progress=False, variant="shipped",
):  # fmt: skip
    r"""Simulate normal and aggressive drivers in a SUMO city and record their paths.

    Vehicle :math:`i` yields positions :math:`p_i(t_j) \in \mathbb{R}^3`
    at :math:`t_j = j\,\Delta`, :math:`j = 0, \dots, n_{samples}-1`, with
    :math:`\Delta` = :data:`SAMPLE_INTERVAL` seconds after its insertion
    into the network, as SUMO reports them (``getPosition3D``, no sensor
    noise; z is 0 on the flat grid). The paper (Sec. "Experimental results")
    used 1000 SUMO paths of "around 360" samples, half normal, half
    aggressive; it gives neither the network nor the driver models, so the
    recipe here is ours (see :mod:`topotrack.simulation.run` and
    :data:`~topotrack.simulation.drivers.DRIVER_CLASSES`). The ``"overlap"``
    variant runs the same recipe with the driver laws of
    :data:`~topotrack.simulation.drivers.OVERLAP_DRIVER_CLASSES`.

    Parameters
    ----------
    n_paths : int, default=1000
        Number of vehicles :math:`n` (at least 2); labels are balanced
        (:math:`\lfloor n/2 \rfloor` aggressive).
    n_samples : int, default=360
        Samples per vehicle (at least 2).
    seed : int, default=DEFAULT_SEED
        Non-negative seed of everything: labels, parameters, routes,
        departures and SUMO's own seeds.
    n_jobs : int or None, default=1
        Worker processes (joblib, loky; -1 every core); the result does not depend on it.
    chunk_size : int, default=CHUNK_SIZE
        Vehicles per SUMO run; part of the recipe (changes the result).
    progress : bool, default=False
        Show a tqdm progress bar over the chunks.
    variant : {"shipped", "overlap"}, default="shipped"
        The driver design (:data:`~topotrack.simulation.drivers.DRIVER_VARIANTS`).

    Returns
    -------
    sklearn.utils.Bunch
        ``positions`` (n, n_samples, 3) float64 metres; ``times``
        (n_samples,) float64 seconds since each vehicle's insertion (a shared
        grid); ``target`` (n,) int64, 0 normal 1 aggressive; ``target_names``;
        ``driver_params`` structured (n,) array of the drawn vType
        attributes; ``depart_times`` (n,) SUMO insertion times;
        ``collisions`` (steps in which SUMO reported the vehicle in a
        collision), ``teleports``, ``emergency_brakes`` (steps braking harder
        than its own ``decel``), ``complete`` (all samples recorded; otherwise
        the missing rows are NaN); ``sumo_seeds`` per chunk; ``params`` the
        generator's parameters (with ``variant`` for every variant but the
        shipped one, whose recorded parameters predate variants); ``DESCR``.

    Raises
    ------
    ValueError, TypeError
        If ``n_paths`` < 2, ``n_samples`` < 2, ``seed`` is not a
        non-negative int, or ``variant`` is not a known variant.

    Examples
    --------
    >>> data = generate_behavior_dataset(4, 5, seed=1)
    >>> data.positions.shape, data.target.tolist().count(1), bool(data.complete.all())
    ((4, 5, 3), 2, True)
    """
    progress = check_bool(progress, "progress")
    from sklearn.utils import Bunch

    n_paths = check_integer(n_paths, "n_paths", minimum=2)
    n_samples = check_integer(n_samples, "n_samples", minimum=2)
    seed = check_seed(seed, generator=False)  # a manifest records it
    n_jobs = check_n_jobs(n_jobs)
    chunk_size = check_integer(chunk_size, "chunk_size", minimum=1)
    if variant not in DRIVER_VARIANTS:
        raise ValueError(f"variant must be one of {sorted(DRIVER_VARIANTS)}, got {variant!r}")
    classes = DRIVER_VARIANTS[variant]

    rng = np.random.default_rng(seed)
    target = rng.permutation(np.arange(n_paths, dtype=np.int64) % 2)
    params = draw_driver_params(rng, target, classes)
    n_chunks = -(-n_paths // chunk_size)
    sumo_seeds = rng.integers(0, 2**31 - 1, size=n_chunks)

    with scratch_folder("net") as tmp:
        net_file = build_grid_network(tmp, **GRID)
        succ, length = _grid_successors(net_file)
        routes = _random_routes(rng, succ, length, n_paths, ROUTE_LENGTH)
        local = np.arange(n_paths) % chunk_size
        departs = local * DEPART_SPACING
        chunks = []
        for c in range(n_chunks):
            idx = range(c * chunk_size, min((c + 1) * chunk_size, n_paths))
            veh = [
                ({k: float(params[k][i]) for k in params.dtype.names}, routes[i],
                 float(departs[i]))
                for i in idx
            ]  # fmt: skip
            chunks.append((int(sumo_seeds[c]), veh))

        args = (n_samples, STEP_LENGTH, SAMPLE_INTERVAL)
        if n_jobs in (None, 1):
            results = (_run_chunk(net_file, s, veh, *args) for s, veh in chunks)
        else:
            from joblib import Parallel, delayed

            results = Parallel(n_jobs=n_jobs, backend="loky", return_as="generator")(
                delayed(_run_chunk)(net_file, s, veh, *args) for s, veh in chunks
            )
        if progress:
            from tqdm.auto import tqdm

            results = tqdm(results, total=n_chunks, desc="SUMO chunks", unit="chunk")
        parts = list(results)

    positions, depart, collisions, teleports, emergency, complete = (
        np.concatenate([p[k] for p in parts]) for k in range(6)
    )
    gen_params = {
        "n_paths": n_paths,
        "n_samples": n_samples,
        "seed": seed,
        "chunk_size": chunk_size,
        "step_length": STEP_LENGTH,
        "sample_interval": SAMPLE_INTERVAL,
        "lanechange_duration": LANECHANGE_DURATION,
        "route_length": ROUTE_LENGTH,
        "depart_spacing": DEPART_SPACING,
        "grid": dict(GRID),
        "driver_classes": {k: {p: list(v) for p, v in d.items()} for k, d in
                           classes.items()},
        "sumo_version": sumo_version(),
        "libsumo_version": _libsumo_version(),
    }  # fmt: skip
    if variant != "shipped":
        gen_params["variant"] = variant
    return Bunch(
        positions=positions,
        times=np.arange(n_samples, dtype=np.float64) * SAMPLE_INTERVAL,
        target=target,
        target_names=list(CLASS_NAMES),
        driver_params=params,
        depart_times=depart,
        collisions=collisions,
        teleports=teleports,
        emergency_brakes=emergency,
        complete=complete,
        sumo_seeds=sumo_seeds,
        params=gen_params,
        DESCR=describe(gen_params),
    )


def _libsumo_version():
    import libsumo

    return libsumo.getVersion()[1]


def describe(params):
    """The ``DESCR`` text of a behavior data set made with generator ``params``."""
    g = params["grid"]
    cls = params["driver_classes"]

    def law(v):
        if v[0] == "uniform":
            return f"U({v[1]}, {v[2]})"
        return f"N({v[1]}, {v[2]}^2) truncated to [{v[3]}, {v[4]}]"

    lines = [
        "SUMO behavior data set (topotrack)"
        + (f", variant {params['variant']!r}" if "variant" in params else ""),
        "==================================",
        "",
        f"{params['n_paths']} vehicle paths of {params['n_samples']} (x, y, z) samples, "
        f"one every {params['sample_interval']} s from the vehicle's insertion, as SUMO "
        f"{params['sumo_version']} reports them (getPosition3D; no sensor noise; z = 0, flat).",
        "Labels balanced: 0 normal, 1 aggressive.",
        "",
        f"Network: netgenerate grid of {g['n_junctions']} x {g['n_junctions']} signalized "
        f"junctions, {g['block_length']} m blocks, {g['lanes']} lanes per direction, "
        f"{g['speed']} m/s speed limit.",
        f"Routes: random walks without U-turns, >= {params['route_length']} m.",
        f"Simulation: chunks of {params['chunk_size']} vehicles per SUMO run, departures "
        f"{params['depart_spacing']} s apart, step {params['step_length']} s, lane changes "
        f"lasting {params['lanechange_duration']} s, collisions checked on junctions too.",
        f"Seed: {params['seed']}.",
        "",
        "Driver classes (Krauss car following, LC2013 lane changing), each vehicle drawing",
        "its own parameters:",
    ]
    for name, laws in cls.items():
        lines.append(f"  {name}: " + ", ".join(f"{p} ~ {law(v)}" for p, v in laws.items()))
    return "\n".join(lines) + "\n"
