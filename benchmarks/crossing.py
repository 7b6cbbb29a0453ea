r"""Benchmark: several targets crossing, made by Stone Soup; our MHT against its GNN and JPDA.

Run ``PYTHONPATH=. python benchmarks/crossing.py [--seeds 100] [--targets 4]
[--clutter 2 8] [--pd 0.95 0.8] [--budget 600] [--out build/crossing.csv]``.

**Workload, made by Stone Soup.** ``--targets`` vehicles (default 4) drive straight at
10 m/s through one point at ``duration / 2``: two pairs, each crossing at 0.3 rad, the pairs
at right angles, so all four merge around the centre, Stone Soup's
``MultiTargetGroundTruthSimulator`` with its ``ConstantVelocity`` at
:math:`q` = ``--motion-noise`` (0.01 m^2/s^3, velocity wander 0.5 m/s over the run) on both
axes; Stone Soup's ``SimpleDetectionSimulator`` observes them with a ``LinearGaussian``
position sensor (``--sigma`` 1.5 m per axis, 2 Hz), detection probability ``--pd`` and a
Poisson number of false alarms (mean ``--clutter`` per scan) uniform over the 400 m square.
The truth's starting points are jittered per seed (a few metres), so the crossings differ.
The bridge (:func:`topotrack.tracking.stonesoup.scans_from_detections`) turns the detections
into our scans; every tracker sees the same detections.

**Trackers, like for like.** Every tracker starts its tracks from the scans and uses the
truth's motion noise :math:`q` (matched), the same :math:`P_D`, clutter density and
chi-square gate (0.9999). Our MHT (``build_tracker``: constant velocity, 10 hypotheses,
the tracker's defaults otherwise) against Stone Soup's GNN (``GNNWith2DAssignment``) and
JPDA (``JPDAwithEHM``) as composed by :mod:`topotrack.experiments.stonesoup_peers`
(``MultiMeasurementInitiator`` with our birth model, confirmed at the third detection,
a tentative track deleted at its first miss, a confirmed one after 6 misses in a row).

**Verdict per seed**, the project's: :func:`topotrack.tracking.metrics.history_verdict` on
each tracker's final answer (our MHT's final best hypothesis, each Stone Soup track's
updates; for JPDA, which blends the gated detections, its most probable detection at
each scan when that beats the miss): for each vehicle, the track that took most of its
last 5 detections before the vehicles come within 15 m of one another must be the one that
took most of its last 5 after they are all 15 m apart again. Beside it, Stone Soup's OSPA
(``OSPAMetric``, c = 10 m, p = 1, mean over scans) and SIAP (``SIAPMetrics`` with
``TrackToTruth`` at 5 m: completeness C, ambiguity A, spuriousness S, rate of track number
changes R) on each tracker's per-scan output of confirmed tracks, and CLEAR-MOT identity
switches (5 m, start-up included).

**Cost.** Each cell (clutter rate, :math:`P_D`) prints one line per finished seed block and
writes its rows to ``--out`` as soon as it is done (an interrupted run keeps its finished
cells). A tracker whose time in a cell passes ``--budget`` seconds is stopped there and
reported as over budget with the seeds it finished, not waited for. Printed per cell and
tracker: seeds right (Wilson 95 %), swapped / lost / other, id switches, OSPA, SIAP C, A,
S, R, and milliseconds per scan with its ratio to the MHT's; then the paired tables against
the MHT (McNemar exact, Newcombe 95 %).
"""

import argparse
import csv
import datetime
import math
import sys
import time
from pathlib import Path

import numpy as np

from topotrack.experiments.statistics import paired_comparison, wilson_interval
from topotrack.experiments.stonesoup_peers import PeerSettings, run_peer
from topotrack.tracking import ConstantVelocity, build_tracker
from topotrack.tracking import stonesoup as bridge
from topotrack.tracking.metrics import clear_mot_matches, history_verdict, track_frames

SPEED = 10.0
REGION = 200.0  # m: half-width of the square the clutter falls in
SEPARATION = 15.0
MAX_DISTANCE = 5.0
TRACKERS = ("MHT", "GNN", "JPDA")
NAMES = {"MHT": "topotrack MHT", "GNN": "Stone Soup GNN", "JPDA": "Stone Soup JPDA"}
START = datetime.datetime(2026, 1, 1)


def headings(n):
    """Directions (rad) of ``n`` vehicles: pairs 0.3 rad apart, the pairs spread over pi."""
    pairs = math.ceil(n / 2)
    base = [np.pi * i / pairs for i in range(pairs)]
    return np.array([b + 0.3 * j for b in base for j in range(2)][:n])


def simulate(seed, args, clutter, pd):
    """Stone Soup's truth and detections of one seed: ``(ConvertedScans, truth (n, K, 2))``."""
    from stonesoup.models.measurement.linear import LinearGaussian
    from stonesoup.models.transition.linear import (
        CombinedLinearGaussianTransitionModel,
    )
    from stonesoup.models.transition.linear import ConstantVelocity as SSConstantVelocity
    from stonesoup.simulator.simple import (
        MultiTargetGroundTruthSimulator,
        SimpleDetectionSimulator,
    )
    from stonesoup.types.array import StateVector
    from stonesoup.types.state import GaussianState

    rng = np.random.default_rng(seed)
    half = args.duration / 2
    states = []
    for th in headings(args.targets):
        centre = rng.normal(0.0, 3.0, size=2)
        v = SPEED * np.array([np.cos(th), np.sin(th)])
        p = centre - v * half
        states.append(StateVector([p[0], v[0], p[1], v[1]]))
    q = args.motion_noise
    transition = CombinedLinearGaussianTransitionModel(
        [SSConstantVelocity(q), SSConstantVelocity(q)], seed=int(rng.integers(2**31)))
    truth = MultiTargetGroundTruthSimulator(
        transition_model=transition,
        initial_state=GaussianState(StateVector([0, 0, 0, 0]), np.eye(4), timestamp=START),
        timestep=datetime.timedelta(seconds=1 / args.rate),
        number_steps=int(round(args.duration * args.rate)) + 1, birth_rate=0.0,
        death_probability=0.0, preexisting_states=states, seed=int(rng.integers(2**31)))
    model = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.eye(2) * args.sigma**2,
                           seed=int(rng.integers(2**31)))
    detector = SimpleDetectionSimulator(
        groundtruth=truth, measurement_model=model,
        meas_range=np.array([[-REGION, REGION], [-REGION, REGION]]), detection_probability=pd,
        clutter_rate=clutter, seed=int(rng.integers(2**31)))
    items = [(ts, set(d)) for ts, d in detector]
    # the paths in the order of their starting states (the simulator keeps a set)
    order = {tuple(np.round(np.asarray(s, dtype=float).ravel(), 9)): i
             for i, s in enumerate(states)}
    paths = sorted(truth.groundtruth_paths, key=lambda p: order[
        tuple(np.round(np.asarray(p.states[0].state_vector, dtype=float).ravel(), 9))])
    rate, volume = bridge.clutter_of(detector)
    conv = bridge.scans_from_detections(items, clutter_rate=rate, clutter_volume=volume,
                                        detection_probability=pd, paths=paths, start=START,
                                        footprint_half_width=REGION)
    times = np.array([s.time for s in conv.scans])
    return conv, bridge.truth_positions(paths, times, start=START)


def judge_times(truth, times):
    """``(t_before, t_after)``: last time all vehicles are 15 m apart before the closest
    approach, first time they all are again after it (a truth that never gets 15 m apart
    on one side, 1 seed in 100 here, is judged at its widest separation on that side)."""
    n = truth.shape[0]
    sep = np.full(times.size, np.inf)
    for a in range(n):
        for b in range(a + 1, n):
            sep = np.minimum(sep, np.linalg.norm(truth[a] - truth[b], axis=1))
    k0 = int(np.argmin(sep))
    if k0 == 0 or k0 == times.size - 1:
        raise ValueError("duration must put the closest approach inside the run")
    k = np.arange(times.size)
    before = np.flatnonzero((k < k0) & (sep >= SEPARATION))
    after = np.flatnonzero((k > k0) & (sep >= SEPARATION))
    kb = before[-1] if before.size else int(np.argmax(np.where(k < k0, sep, -1.0)))
    ka = after[0] if after.size else int(np.argmax(np.where(k > k0, sep, -1.0)))
    return float(times[kb]) + 1e-9, float(times[ka])


def run_tracker(key, conv, args, pd):
    """``(frames, final nodes, output tracks, seconds)`` of one tracker on the scans."""
    if key == "MHT":
        mht = build_tracker(conv.sensor, motion=ConstantVelocity(noise_intensity=args.motion_noise),
                            gate_probability=0.9999)
        begin = time.perf_counter()
        results = mht.run(conv.scans)
        seconds = time.perf_counter() - begin
        nodes = [n for n in mht.hypotheses_[0].tracks if n.confirmed]
        return (track_frames(results), nodes,
                bridge.tracks_from_results(results, converted=conv), seconds)
    settings = PeerSettings(kind=key, motion_noise=args.motion_noise, prob_detect=pd)
    run = run_peer(conv.scans, conv.sensor, settings)
    return run.frames, run.nodes, run.output_tracks, run.seconds


def one_seed(seed, args, clutter, pd, keys):
    conv, truth = simulate(seed, args, clutter, pd)
    times = np.array([s.time for s in conv.scans])
    t_before, t_after = judge_times(truth, times)
    rows = []
    for key in keys:
        frames, nodes, tracks, seconds = run_tracker(key, conv, args, pd)
        verdict = history_verdict(nodes, conv.scans, t_before=t_before, t_after=t_after,
                                  n_vehicles=truth.shape[0])
        _, switches = clear_mot_matches(truth, frames, max_distance=MAX_DISTANCE)
        m = bridge.stonesoup_metrics(tracks, conv.paths, ospa_cutoff=10.0, ospa_order=1.0,
                                     association_threshold=MAX_DISTANCE)
        rows.append(dict(clutter=clutter, pd=pd, seed=seed, tracker=NAMES[key],
                         correct=verdict.right, verdict=verdict.verdict, switches=switches,
                         ospa=m.ospa, siap_c=m.completeness, siap_a=m.ambiguity,
                         siap_s=m.spuriousness, siap_r=m.track_number_rate,
                         ms=1000 * seconds / len(conv.scans), n_scans=len(conv.scans),
                         seconds=seconds))
    return rows


def run_cell(clutter, pd, args, writer):
    budget = {k: 0.0 for k in args.trackers}
    over = set()
    rows = []
    start = time.perf_counter()
    for i, seed in enumerate(range(args.first_seed, args.first_seed + args.seeds)):
        keys = [k for k in args.trackers if k not in over]
        got = one_seed(seed, args, clutter, pd, keys)
        for r in got:
            key = next(k for k in TRACKERS if NAMES[k] == r["tracker"])
            budget[key] += r["seconds"]
            if budget[key] > args.budget:
                over.add(key)
        rows.extend(got)
        if (i + 1) % args.progress == 0 or i + 1 == args.seeds:
            spent = ", ".join(f"{k} {budget[k]:.0f} s" + (" OVER" if k in over else "")
                              for k in args.trackers)
            print(f"  cell clutter={clutter:g} pd={pd:g}: {i + 1}/{args.seeds} seeds, "
                  f"{time.perf_counter() - start:.0f} s ({spent})", flush=True)
    for r in rows:
        writer.writerow(r)
    return rows, over


def report(rows, over, clutter, pd, args, command):
    names = [NAMES[k] for k in args.trackers]
    n_scans = rows[0]["n_scans"]
    print(f"\n{args.targets} vehicles crossing, clutter {clutter:g}/scan, P_D {pd:g}, "
          f"sigma {args.sigma:g} m, q {args.motion_noise:g} m^2/s^3 for every tracker, "
          f"{n_scans} scans; budget {args.budget:g} s per tracker and cell")
    print(f"{'tracker':16s} {'seeds':>5s} {'right':>7s} {'95% Wilson':>13s} {'swap':>4s} "
          f"{'lost':>4s} {'oth':>4s} {'id sw':>5s} {'OSPA m':>6s} {'SIAP C':>6s} {'A':>5s} "
          f"{'S':>5s} {'R':>6s} {'ms/scan':>7s} {'x MHT':>6s}")
    by = {n: [r for r in rows if r["tracker"] == n] for n in names}
    ms_mht = np.mean([r["ms"] for r in by[names[0]]])
    for n in names:
        rs = by[n]
        k = sum(r["correct"] for r in rs)
        lo, hi = wilson_interval(k / len(rs), len(rs))
        c = {o: sum(r["verdict"] == o for r in rs) for o in ("swapped", "lost", "other")}
        ms = np.mean([r["ms"] for r in rs])
        mean = {f: np.mean([r[f] for r in rs]) for f in ("ospa", "siap_c", "siap_a", "siap_s",
                                                          "siap_r")}
        key = next(t for t in TRACKERS if NAMES[t] == n)
        flag = " over budget" if key in over else ""
        print(f"{n:16s} {len(rs):5d} {k:3d}/{len(rs):<3d} [{lo:5.3f}, {hi:5.3f}] "
              f"{c['swapped']:4d} {c['lost']:4d} {c['other']:4d} "
              f"{sum(r['switches'] for r in rs):5d} {mean['ospa']:6.2f} {mean['siap_c']:6.3f} "
              f"{mean['siap_a']:5.2f} {mean['siap_s']:5.2f} {mean['siap_r']:6.3f} "
              f"{ms:7.2f} {ms / ms_mht:6.2f}{flag}")
    print(f"paired on the same seeds, {names[0]} against each (McNemar exact, Newcombe 95 %):")
    for n in names[1:]:
        seeds = {r["seed"] for r in by[n]}
        both = [r for r in rows if r["seed"] in seeds and r["tracker"] in (n, names[0])]
        (p,) = paired_comparison(both, by="clutter", baseline=n, treatment=names[0])
        print(f"  {n:16s} both {p['both']:3d}, only SS {p['baseline_only']:3d}, only MHT "
              f"{p['treatment_only']:3d}, neither {p['neither']:3d}; MHT - SS "
              f"{p['difference']:+.3f} [{p['difference_low']:+.3f}, {p['difference_high']:+.3f}], "
              f"McNemar p {p['mcnemar_p']:.4f}")
    print(f"(printed by: {command})", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--targets", type=int, default=4)
    ap.add_argument("--duration", type=float, default=28.0, help="seconds")
    ap.add_argument("--rate", type=float, default=2.0, help="scans per second")
    ap.add_argument("--sigma", type=float, default=1.5, help="m per axis")
    ap.add_argument("--motion-noise", type=float, default=0.01, help="q, m^2/s^3")
    ap.add_argument("--clutter", type=float, nargs="+", default=[2.0, 8.0])
    ap.add_argument("--pd", type=float, nargs="+", default=[0.95, 0.8])
    ap.add_argument("--trackers", nargs="+", choices=TRACKERS, default=list(TRACKERS))
    ap.add_argument("--budget", type=float, default=600.0,
                    help="seconds of tracker time per tracker and cell")
    ap.add_argument("--progress", type=int, default=10, help="seeds between progress lines")
    ap.add_argument("--out", type=Path, default=Path("build/crossing.csv"))
    args = ap.parse_args(argv)
    if args.trackers[0] != "MHT":
        ap.error("--trackers must start with MHT (the paired tests compare against it)")
    command = "PYTHONPATH=. python benchmarks/crossing.py " + " ".join(argv or sys.argv[1:])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fields = ["clutter", "pd", "seed", "tracker", "correct", "verdict", "switches", "ospa",
              "siap_c", "siap_a", "siap_s", "siap_r", "ms", "n_scans", "seconds"]
    with args.out.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields)
        writer.writeheader()
        for clutter in args.clutter:
            for pd in args.pd:
                rows, over = run_cell(clutter, pd, args, writer)
                fh.flush()
                report(rows, over, clutter, pd, args, command)


if __name__ == "__main__":
    main()
