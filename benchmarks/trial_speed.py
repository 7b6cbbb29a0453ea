"""Speed of the tracker: paired intersection trials and scans of many cars, against older code.

Run ``python benchmarks/trial_speed.py [--baseline 54a5fb9] [--trials 3] [--repeats 3]
[--targets 2 4 8 16 32 64]`` from the repository root. The baseline is checked out as a git
worktree (``git worktree add --detach``, kept in the system's temporary folder and reused);
each measurement runs in a fresh process on one core (``OMP``/BLAS threads 1) with the code of
one version on its path, the two versions alternating (A B A B ...), after a warm-up trial
that compiles and loads the numba kernels, so the ratio of each A/B pair is taken under the
same load. Printed:

* **paired trials**: the same paired trials (``run_intersection_trial``'s steps: the truth
  and scans, then both trackers with their verdicts and metrics, at 300 and 550
  microradians, seeds 2, 3, ...), seconds per paired trial for each version, the ratio per
  pair and its median, milliseconds per scan per tracker (``track_trial``), and each
  process's peak resident memory;
* **the floor**: the compiled pass alone (the arithmetic of a scan: prediction, gating and
  updates of every node and pair) at the trials' sizes, in microseconds per scan;
* **scans of many cars**: ``--targets`` cars on a grid of streets 20 m apart (half driving
  east, half north, 10 m/s, so they pass crossings every 2 s), the airborne EO sensor at
  300 microradians and 2 false alarms a frame, the kinematic tracker over 20 s at 2 frames a
  second: milliseconds per scan for each version.

Times are CPU seconds of the measuring process (``time.process_time``), which a loaded
machine distorts less than wall time; quote the ratios.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

CHILD = r"""
import json, resource, sys, time
import numpy as np
from topotrack.datasets import load_behavior_models
from topotrack.experiments.intersection_trial import (run_intersection_trial, simulate_trial,
                                                     track_trial)
from topotrack.experiments.scenario import make_sensor, make_tracker
from topotrack.tracking import simulate_scans

task = json.loads(sys.argv[1])
models = load_behavior_models()
run_intersection_trial(1, sigma_angle=5.5e-4, models=models)  # compile and load the kernels
out = {}
if task["kind"] == "trials":  # run_intersection_trial's steps, each timed
    cpu, scans, tracker_time = 0.0, 0, {"kinematic": 0.0, "behavior": 0.0}
    for sigma in (3e-4, 5.5e-4):
        for seed in task["seeds"]:
            t0 = time.process_time()
            trial = simulate_trial(seed, sigma_angle=sigma)
            cpu += time.process_time() - t0
            for name in tracker_time:
                t0 = time.process_time()
                track_trial(*trial, tracker=name, models=models)
                spent = time.process_time() - t0
                tracker_time[name] += spent
                cpu += spent
            scans += len(trial[2])
    n = 2 * len(task["seeds"])
    out = {"per_trial": cpu / n,
           "ms_per_scan": {k: 1e3 * v / scans for k, v in tracker_time.items()}}
    try:  # the compiled pass alone, at the trials' sizes (new code only)
        import topotrack.tracking._scan as S
        calls = []
        kernel = S.scan_step
        S.scan_step = lambda *a: calls.append(a) or kernel(*a)
        run_intersection_trial(task["seeds"][0], sigma_angle=5.5e-4, models=models)
        S.scan_step = kernel
        t0 = time.process_time()
        for a in calls:
            kernel(*a)
        out["floor_us"] = 1e6 * (time.process_time() - t0) / len(calls)
        out["sizes"] = [float(np.mean([len(a[0]) for a in calls])),
                        float(np.mean([len(a[16]) for a in calls]))]
    except ImportError:
        pass
else:  # cars on a grid of streets 20 m apart
    n_cars, t = task["n_cars"], np.arange(0.0, 20.0 + 1e-9, 0.1)
    pos = []
    for i in range(n_cars):
        lane = 20.0 * (i // 2) - 10.0 * (n_cars // 2)
        start = -100.0 - 7.0 * (i % 5)
        s = start + 10.0 * t
        row = np.full_like(s, lane)
        pos.append(np.c_[s, row] if i % 2 == 0 else np.c_[row, s])
    sensor = make_sensor(sigma_angle=3e-4, clutter_rate=2.0,
                         footprint_half_width=max(600.0, 20.0 * n_cars))
    scans = simulate_scans(times=t, positions=np.stack(pos), sensor=sensor, seed=0)
    mht = make_tracker(sensor, tracker="kinematic")
    t0 = time.process_time()
    mht.run(scans)
    out = {"ms_per_scan": 1e3 * (time.process_time() - t0) / len(scans)}
out["peak_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
print("RESULT " + json.dumps(out))
"""


def _worktree(rev):
    path = Path(tempfile.gettempdir()) / f"topotrack-baseline-{rev}"
    if not (path / "topotrack").is_dir():
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(path), rev],
                       check=True, capture_output=True)
    return path


def _measure(code_root, task):
    env = {**os.environ, "PYTHONPATH": str(code_root), "OMP_NUM_THREADS": "1",
           "OPENBLAS_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}
    env.pop("TOPOTRACK_ROOT", None)  # each version reads its own data/
    done = subprocess.run([sys.executable, "-c", CHILD, json.dumps(task)], env=env,
                          capture_output=True, text=True, cwd=code_root, check=False)
    for line in done.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:])
    raise RuntimeError(f"the measurement failed in {code_root}:\n{done.stderr[-2000:]}")


def _median(values):
    v = sorted(values)
    return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--baseline", default="54a5fb9",
                    help="the git revision to compare with (default: main before the speed work)")
    ap.add_argument("--trials", type=int, default=3, help="seeds per noise level")
    ap.add_argument("--repeats", type=int, default=3, help="A/B pairs of each measurement")
    ap.add_argument("--targets", type=int, nargs="*", default=[2, 4, 8, 16, 32, 64])
    args = ap.parse_args(argv)
    base = _worktree(args.baseline)
    print(f"this code: {ROOT}; baseline {args.baseline}: {base}", flush=True)
    task = {"kind": "trials", "seeds": list(range(2, 2 + args.trials))}
    pairs = []
    for rep in range(args.repeats):
        new, old = _measure(ROOT, task), _measure(base, task)
        pairs.append((new, old))
        print(f"  pair {rep + 1}: {new['per_trial']:.3f} s against {old['per_trial']:.3f} s per "
              f"paired trial, ratio {old['per_trial'] / new['per_trial']:.2f}", flush=True)
    ratios = [o["per_trial"] / n["per_trial"] for n, o in pairs]
    print(f"\npaired trials (300 and 550 microradians, seeds {task['seeds']}, both trackers), "
          f"{args.repeats} A/B pairs:")
    for name, i in (("this code", 0), (f"baseline {args.baseline}", 1)):
        runs = [p[i] for p in pairs]
        per_scan = {k: _median([r["ms_per_scan"][k] for r in runs]) for k in runs[0]["ms_per_scan"]}
        print(f"  {name:18s} {_median([r['per_trial'] for r in runs]):6.3f} s per paired trial; "
              + ", ".join(f"{k} {v:.2f} ms/scan" for k, v in per_scan.items())
              + f"; peak memory {max(r['peak_mb'] for r in runs):.0f} MB")
    each = ", ".join(f"{r:.2f}" for r in ratios)
    print(f"  speed-up: median {_median(ratios):.2f} (pairs {each})")
    floor = [n.get("floor_us") for n, _ in pairs if n.get("floor_us")]
    if floor:
        k, m = pairs[0][0]["sizes"]
        total = _median([sum(n["ms_per_scan"].values()) / 2 for n, _ in pairs])
        print(f"  the floor: the compiled pass alone takes {_median(floor):.0f} us per scan "
              f"({k:.1f} track nodes, {m:.1f} measurements on average), "
              f"{100 * _median(floor) / (1e3 * total):.0f} % of the {total:.2f} ms a scan costs")
    if args.targets:
        print("\nscans of many cars (kinematic tracker, EO sensor at 300 microradians, "
              "2 false alarms a frame), ms per scan:")
        print(f"  {'cars':>5s} {'this code':>10s} {'baseline':>10s} {'ratio':>6s}")
        for n_cars in args.targets:
            t = {"kind": "grid", "n_cars": n_cars}
            rows = [(_measure(ROOT, t), _measure(base, t)) for _ in range(max(1, args.repeats - 1))]
            a = _median([r[0]["ms_per_scan"] for r in rows])
            b = _median([r[1]["ms_per_scan"] for r in rows])
            print(f"  {n_cars:5d} {a:10.2f} {b:10.2f} {b / a:6.2f}", flush=True)


if __name__ == "__main__":
    main()
