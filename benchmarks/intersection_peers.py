r"""Benchmark: the paper's problem for the peers: Stone Soup's GNN and JPDA on the fig26 scans.

Run ``PYTHONPATH=. python benchmarks/intersection_peers.py [--levels 250 550] [--trials 100]
[--tune 8] [--out build/intersection_peers.csv]``.

**The scans** are the fig26 trials' (:func:`topotrack.experiments.intersection_trial.simulate_trial`
with the seeds :func:`topotrack.experiments.sweep.trial_seeds` ``(0, trials)`` of notebook 05,
at each angle noise of ``--levels`` microradians): a speeder and a normal driver stopped side
by side at a red light, seen by the airborne EO sensor at 2 Hz. Stone Soup's trackers get them
through the bridge (:func:`topotrack.tracking.stonesoup.detections_from_scans`: one
``CartesianToElevationBearing`` model per scan at the platform position) and are composed by
:mod:`topotrack.experiments.stonesoup_peers` (Stone Soup's ``ConstantVelocity`` on each ground
axis, extended Kalman filters, ``PDAHypothesiser`` with :math:`P_D` = 0.95, the sensor's at
speed, and the true clutter density; ``GNNWith2DAssignment``, ``JPDAwithEHM``; initiation
with our birth model). A Stone Soup user has no stopped mode and no speed-dependent
:math:`P_D`: that is what they would get.

**Their best settings**, chosen on seeds the study does not use (``trial_seeds(1, --tune)``
at every level): the motion noise :math:`q` in ``--q-grid`` m^2/s^3 and the misses that
delete a confirmed track in ``--misses-grid`` (at 2 Hz: 3 s, 20 s, 40 s; the red light's
wait is about 20 s), the setting with most seeds right (ties: the smaller :math:`q`, then
fewer misses).

**The wrapper**: the same GNN, with the behavior term added to its hypotheses
(:class:`~topotrack.tracking.stonesoup_behavior.BehaviorHypothesiser`, the shipped
persistence model with the 10 s window of the ``"behavior"`` tracker, its smoothed reading
re-filtered under our ``ConstantVelocity`` with GNN's :math:`q`), paired with GNN without.

**Judged like ours**: :func:`topotrack.tracking.metrics.history_verdict` on each tracker's
final tracks (the measurements each track took; JPDA's most probable detection per scan), the
vehicles' last 5 detections before both stopped against their last 5 after green. Our two
trackers' rows are notebook 05's fig26 records (``figures/fig26.csv``, the same seeds and
scans), paired seed by seed (their ms/scan from the table's ``runtime`` column, NaN when the
table has none). Rows are written to ``--out`` trial by trial; a tracker whose
time at a level passes ``--budget`` seconds is stopped there and reported as over budget.
"""

import argparse
import csv
import sys
import time
from pathlib import Path

import numpy as np

from topotrack.datasets import load_behavior_models
from topotrack.experiments.intersection_trial import simulate_trial, stop_time
from topotrack.experiments.scenario import make_behavior_term
from topotrack.experiments.statistics import paired_comparison, wilson_interval
from topotrack.experiments.stonesoup_peers import PeerSettings, run_peer
from topotrack.experiments.sweep import trial_seeds
from topotrack.tracking import ConstantVelocity
from topotrack.tracking.metrics import history_verdict

PD = 0.95
QS = (0.3, 1.0, 3.0, 10.0)
MISSES = (6, 40, 80)


def verdict_of(settings, trial, scans, sensor):
    run = run_peer(scans, sensor, settings)
    judge = dict(t_before=stop_time(trial), t_after=trial.t_intersection, n_vehicles=2)
    return history_verdict(run.nodes, scans, **judge), run.seconds / len(scans)


def tune(levels, n, qs=QS, misses=MISSES):
    """The best (q, misses) per kind on the tuning seeds; prints the tuning table."""
    seeds = trial_seeds(1, n)
    grid = [(q, m) for q in qs for m in misses]
    right = {(k, q, m): 0 for k in ("GNN", "JPDA") for q, m in grid}
    start = time.perf_counter()
    for i, seed in enumerate(seeds):
        for level in levels:
            trial, _, scans, sensor = simulate_trial(seed, sigma_angle=level * 1e-6)
            for kind in ("GNN", "JPDA"):
                for q, m in grid:
                    s = PeerSettings(kind=kind, motion_noise=q, prob_detect=PD, confirmed_misses=m)
                    v, _ = verdict_of(s, trial, scans, sensor)
                    right[(kind, q, m)] += v.right
        print(f"  tuning: {i + 1}/{n} seeds, {time.perf_counter() - start:.0f} s", flush=True)
    print(f"\ntuning on trial_seeds(1, {n}) x {len(levels)} levels ({n * len(levels)} trials): "
          "seeds right")
    print("q m^2/s^3  misses   GNN  JPDA")
    for q, m in grid:
        print(f"{q:9g} {m:7d} {right[('GNN', q, m)]:5d} {right[('JPDA', q, m)]:5d}")
    best = {}
    for kind in ("GNN", "JPDA"):
        best[kind] = max(grid, key=lambda g, k=kind: (right[(k, *g)], -g[0], -g[1]))
        print(f"best {kind}: q = {best[kind][0]:g}, misses = {best[kind][1]}")
    return best


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--levels", type=float, nargs="+", default=[250.0, 550.0],
                    help="angle noise, microradians")
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--tune", type=int, default=8, help="tuning seeds (0: use --q/--misses)")
    ap.add_argument("--q-grid", type=float, nargs="+", default=list(QS))
    ap.add_argument("--misses-grid", type=int, nargs="+", default=list(MISSES))
    ap.add_argument("--q", type=float, default=1.0)
    ap.add_argument("--misses", type=int, default=40)
    ap.add_argument("--budget", type=float, default=1800.0,
                    help="seconds of tracker time per tracker and level")
    ap.add_argument("--fig26", type=Path, default=Path("figures/fig26.csv"))
    ap.add_argument("--out", type=Path, default=Path("build/intersection_peers.csv"))
    args = ap.parse_args(argv)
    command = "PYTHONPATH=. python benchmarks/intersection_peers.py " + " ".join(
        argv or sys.argv[1:])
    models = load_behavior_models()
    best = tune(args.levels, args.tune, args.q_grid, args.misses_grid) if args.tune else {
        k: (args.q, args.misses) for k in ("GNN", "JPDA")}
    ours = {}
    with args.fig26.open() as fh:
        for r in csv.DictReader(fh):
            ours[(int(r["seed"]), round(float(r["sigma_angle"]) * 1e6))] = ours.get(
                (int(r["seed"]), round(float(r["sigma_angle"]) * 1e6)), {}) | {
                r["tracker"]: (r["correct"] == "True", r["verdict"],
                               float(r.get("runtime") or "nan"), int(r["n_scans"]))}
    q_g, m_g = best["GNN"]
    q_j, m_j = best["JPDA"]
    term = make_behavior_term(models=models, motion=ConstantVelocity(noise_intensity=q_g))
    peers = {
        "Stone Soup GNN": PeerSettings(kind="GNN", motion_noise=q_g, prob_detect=PD,
                                       confirmed_misses=m_g),
        "Stone Soup GNN + behavior": PeerSettings(kind="GNN", motion_noise=q_g, prob_detect=PD,
                                                  confirmed_misses=m_g, behavior=term),
        "Stone Soup JPDA": PeerSettings(kind="JPDA", motion_noise=q_j, prob_detect=PD,
                                        confirmed_misses=m_j),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fields = ["level_urad", "seed", "tracker", "correct", "verdict", "ms"]
    records = []
    with args.out.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields)
        writer.writeheader()
        spent = {(level, n): 0.0 for level in args.levels for n in peers}
        start = time.perf_counter()
        for i, seed in enumerate(trial_seeds(0, args.trials)):  # both levels seed by seed
            for level in args.levels:
                trial, _, scans, sensor = simulate_trial(seed, sigma_angle=level * 1e-6)
                rows = []
                for name, settings in peers.items():
                    if spent[(level, name)] > args.budget:
                        continue
                    v, ms = verdict_of(settings, trial, scans, sensor)
                    spent[(level, name)] += ms * len(scans)
                    rows.append(dict(level_urad=level, seed=seed, tracker=name,
                                     correct=v.right, verdict=v.verdict, ms=1000 * ms))
                mine = ours.get((seed, round(level)), {})
                for kind, label in (("kinematic", "topotrack MHT"),
                                    ("behavior", "topotrack MHT + behavior")):
                    if kind in mine:
                        ok, verdict, runtime, n_scans = mine[kind]
                        rows.append(dict(level_urad=level, seed=seed, tracker=label,
                                         correct=ok, verdict=verdict,
                                         ms=1000 * runtime / n_scans))
                for r in rows:
                    writer.writerow(r)
                fh.flush()
                records.extend(rows)
            if (i + 1) % 5 == 0 or i + 1 == args.trials:
                print(f"  {i + 1}/{args.trials} seeds at {len(args.levels)} levels, "
                      f"{time.perf_counter() - start:.0f} s (tracker seconds: "
                      + ", ".join(f"{n.replace('Stone Soup ', '')} @{lv:g} {s:.0f}"
                                  + (" OVER" if s > args.budget else "")
                                  for (lv, n), s in spent.items()) + ")", flush=True)
    for level in args.levels:
        report([r for r in records if r["level_urad"] == level], level,
               {n: spent[(level, n)] for n in peers}, args, best)
    print(f"(printed by: {command})")


def report(rows, level, spent, args, best):
    names = ["topotrack MHT", "topotrack MHT + behavior", "Stone Soup GNN",
             "Stone Soup GNN + behavior", "Stone Soup JPDA"]
    print(f"\nfig26 scans at {level:g} urad, {args.trials} seeds (trial_seeds(0, {args.trials})); "
          f"GNN q = {best['GNN'][0]:g}, misses {best['GNN'][1]}; JPDA q = {best['JPDA'][0]:g}, "
          f"misses {best['JPDA'][1]}")
    print(f"{'tracker':26s} {'right':>8s} {'95% Wilson':>14s} {'swap':>5s} {'lost':>5s} "
          f"{'other':>5s} {'ms/scan':>8s}")
    for n in names:
        rs = [r for r in rows if r["tracker"] == n]
        if not rs:
            continue
        k = sum(r["correct"] for r in rs)
        lo, hi = wilson_interval(k / len(rs), len(rs))
        c = {o: sum(r["verdict"] == o for r in rs) for o in ("swapped", "lost", "other")}
        flag = " over budget" if spent.get(n, 0) > args.budget else ""
        print(f"{n:26s} {k:3d}/{len(rs):<4d} [{lo:5.3f}, {hi:5.3f}] {c['swapped']:5d} "
              f"{c['lost']:5d} {c['other']:5d} {np.mean([r['ms'] for r in rs]):8.2f}{flag}")
    print("paired on the same seeds (McNemar exact, Newcombe 95 %):")
    for base, treat in (("Stone Soup GNN", "Stone Soup GNN + behavior"),
                        ("Stone Soup GNN", "topotrack MHT"), ("Stone Soup JPDA", "topotrack MHT"),
                        ("topotrack MHT", "topotrack MHT + behavior")):
        seeds = {r["seed"] for r in rows if r["tracker"] == base} & {
            r["seed"] for r in rows if r["tracker"] == treat}
        pair = [r for r in rows if r["seed"] in seeds and r["tracker"] in (base, treat)]
        if not pair:
            continue
        (p,) = paired_comparison(pair, by="level_urad", baseline=base, treatment=treat)
        print(f"  {treat} vs {base}: both {p['both']}, only {base} {p['baseline_only']}, only "
              f"{treat} {p['treatment_only']}, neither {p['neither']}; difference "
              f"{p['difference']:+.3f} [{p['difference_low']:+.3f}, {p['difference_high']:+.3f}],"
              f" McNemar p {p['mcnemar_p']:.4f}")


if __name__ == "__main__":
    main()
