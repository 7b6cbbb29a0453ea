"""What the behavior term learns before green, by window length and update interval and lead time.

Run ``python benchmarks/observation_evidence.py [--scenarios 100] [--leads 25 90]``.

A first look at issue 27's "best use of what the track shows before green", on held-out
scenarios only (no trials): :func:`~topotrack.experiments.behavior_training.pair_evidence` of the
shipped persistence models (windows 5, 10 and 20 s) at update intervals 2.5 and 5 s, the
scenarios cut from each lead time before green with the study's approach
(:func:`~topotrack.experiments.observation_time.approach_length`), at 250 and 550 microradians.
Per row: the learned evidence (the term's windows before green, each track's own, accumulated as
the term does: every window on the update grid, discounted for overlap) and the known evidence
(the windows after green with the labels known), median [quartiles] nats per intersection, and
the fraction of scenarios favouring the right pairing. It does not change any default.
"""

import argparse
import time

from topotrack.datasets import load_behavior_models
from topotrack.experiments.behavior_training import pair_evidence
from topotrack.experiments.observation_time import PAPER_APPROACH, approach_length


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenarios", type=int, default=100)
    ap.add_argument("--leads", type=float, nargs="+", default=[25.0, 90.0])
    ap.add_argument("--sigmas", type=float, nargs="+", default=[2.5e-4, 5.5e-4])
    ap.add_argument("--intervals", type=float, nargs="+", default=[2.5, 5.0])
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args()
    models = load_behavior_models()
    keys = [k for k in sorted(models.models) if k.startswith("persistence")]
    start = time.perf_counter()
    print(f"{'lead':>5s} {'model':16s} {'update':>6s} {'noise':>9s} {'pairs':>5s}  "
          f"{'learned before green':>30s}  {'labels known':>30s}")
    for lead in args.leads:
        length = approach_length(lead)
        knobs = None if length == PAPER_APPROACH else {"approach_length": length}
        for interval in args.intervals:
            rows = pair_evidence(models, n_scenarios=args.scenarios, sigma_angles=args.sigmas,
                                 update_interval=interval, lead=lead, scenario_knobs=knobs,
                                 keys=keys, n_jobs=args.jobs)
            for r in rows:
                learned = (f"{r['learned_median']:+6.2f} [{r['learned_q25']:+6.2f}, "
                           f"{r['learned_q75']:+6.2f}] ({r['learned_positive']:.2f})")
                known = (f"{r['evidence_median']:+6.2f} [{r['evidence_q25']:+6.2f}, "
                         f"{r['evidence_q75']:+6.2f}] ({r['positive']:.2f})")
                print(f"{lead:5.0f} {r['model']:16s} {interval:6.1f} "
                      f"{r['sigma_angle'] * 1e6:6.0f} µrad {r['n_scenarios']:5d}  "
                      f"{learned:>30s}  {known:>30s}")
    print(f"{time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    main()
