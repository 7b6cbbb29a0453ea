"""The behavior term's window length checked on paired trials, at the paper's and a long lead.

Run ``python benchmarks/observation_windows.py [--trials 100] [--leads 25 90] [--jobs 2]
[--trackers behavior behavior-multi]``.

``benchmarks/observation_evidence.py`` finds, on held-out scenarios, that 5 s windows learn the
most of each car before green and 20 s windows the least. This checks the shipped 5, 10 (the
default) and 20 s persistence models on the trials of notebook 07
(:func:`~topotrack.experiments.observation_time.observation_sweep`, its seeds, at 550
microradians): each tracker's right trials with Wilson intervals, and each window against the
default by the discordant pairs and McNemar's exact p; and ``behavior-multi``, the three
windows combined as a tempered product of experts (:class:`~topotrack.tracking.BehaviorExperts`,
weight 1/3 each). It changes no default. The trials go through the sweep cache, so a second
run with the same code and trackers reads them back.
"""

import argparse
import time

from topotrack.experiments.observation_time import observation_sweep
from topotrack.experiments.statistics import paired_comparison, summarize_trials

TRACKERS = ("kinematic", "behavior", "behavior-w5", "behavior-w20", "behavior-multi")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--leads", type=float, nargs="+", default=[25.0, 90.0])
    ap.add_argument("--sigma", type=float, default=5.5e-4)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--trackers", nargs="+", default=list(TRACKERS),
                    help="must include 'behavior', the baseline")
    args = ap.parse_args()
    if "behavior" not in args.trackers:
        ap.error("--trackers must include 'behavior' (the baseline)")
    start = time.perf_counter()
    table = observation_sweep(args.leads, [args.sigma], n_trials=args.trials,
                              trackers=args.trackers,
                              backend="joblib", n_jobs=args.jobs, progress=False)
    print(f"{args.trials} paired trials per lead time at {args.sigma * 1e6:.0f} µrad")
    for r in summarize_trials(table, by=("lead_time",)):
        print(f"lead {r['lead_time']:4.0f} s  {r['tracker']:14s} right {r['n_correct']:3d} "
              f"[{r['success_low']:.3f}, {r['success_high']:.3f}]")
    for tracker in [t for t in args.trackers if t not in ("kinematic", "behavior")]:
        for r in paired_comparison(table, by=("lead_time",), baseline="behavior",
                                   treatment=tracker):
            print(f"lead {r['lead_time']:4.0f} s  {tracker} against behavior (10 s): right only "
                  f"with {tracker} {r['treatment_only']}, only with behavior {r['baseline_only']},"
                  f" McNemar p = {r['mcnemar_p']:.3g}")
    print(f"{time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    main()
