"""What each shipped behavior model gives the tracker: accuracy and right-versus-swapped evidence.

Run ``python benchmarks/behavior_evidence.py [--scenarios 90] [--sigmas 1e-4 3e-4 6e-4]``.

On held-out intersection scenarios (seeds from
:data:`~topotrack.experiments.behavior_training.INTERSECTION_EVALUATION_ROOT`: neither the
training scenarios nor any trial), estimated by the tracker's filter and read as the behavior
term reads its windows, per model and angle noise: the windows' accuracy and log-loss (tempered
posterior, nats), and the per-scenario right-versus-swapped evidence (nats) of the windows that
decide a trial (after green, every 5 s, 30 s): median [quartiles] and the fraction of scenarios
in which it favours the right pairing, with the labels known and learned from the windows before
green (:func:`topotrack.experiments.behavior_training.pair_evidence`).
"""

import argparse
import time

from topotrack.datasets import load_behavior_models
from topotrack.experiments.behavior_training import pair_evidence


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenarios", type=int, default=90)
    ap.add_argument("--sigmas", type=float, nargs="+", default=[1e-4, 3e-4, 6e-4])
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args()
    start = time.perf_counter()
    rows = pair_evidence(load_behavior_models(), n_scenarios=args.scenarios,
                         sigma_angles=args.sigmas, n_jobs=args.jobs)
    print("evidence per intersection (nats), right pairing over swapped: median [q25, q75] "
          "(fraction > 0); labels known, and learned from the window ending at green")
    print(f"{'model':16s} {'noise':>9s} {'pairs':>5s} {'windows':>7s} {'accuracy':>8s} "
          f"{'log-loss':>8s}  {'labels known':>30s}  {'labels learned':>30s}")
    for r in rows:
        known = (f"{r['evidence_median']:+6.2f} [{r['evidence_q25']:+6.2f}, "
                 f"{r['evidence_q75']:+6.2f}] ({r['positive']:.2f})")
        learned = (f"{r['learned_median']:+6.2f} [{r['learned_q25']:+6.2f}, "
                   f"{r['learned_q75']:+6.2f}] ({r['learned_positive']:.2f})")
        print(f"{r['model']:16s} {r['sigma_angle'] * 1e6:6.0f} µrad {r['n_scenarios']:5d} "
              f"{r['n_windows']:7d} {r['accuracy']:8.3f} {r['log_loss']:8.3f}  {known:>30s}  "
              f"{learned:>30s}")
    print(f"{time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    main()
