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

After each update interval's rows, the three windows combined as the ``behavior-multi``
tracker combines them (a tempered product of experts, weight 1/3 each,
:class:`~topotrack.tracking.BehaviorExperts`): per scenario the weighted sum of the three
windows' evidences, learned and known (:func:`~topotrack.experiments.behavior_training.
weighted_evidence`; the scenarios all three windows score).
"""

import argparse
import time

import numpy as np

from topotrack.datasets import load_behavior_models
from topotrack.experiments.behavior_training import pair_evidence, weighted_evidence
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
                                 keys=keys, n_jobs=args.jobs, per_scenario=True)
            combined = [weighted_evidence([r for r in rows if r["sigma_angle"] == s_],
                                          model="multi (5+10+20)/3")
                        for s_ in args.sigmas]
            for r in rows + combined:
                learned = (f"{r['learned_median']:+6.2f} [{r['learned_q25']:+6.2f}, "
                           f"{r['learned_q75']:+6.2f}] ({r['learned_positive']:.2f})")
                known = (f"{r['evidence_median']:+6.2f} [{r['evidence_q25']:+6.2f}, "
                         f"{r['evidence_q75']:+6.2f}] ({r['positive']:.2f})")
                print(f"{lead:5.0f} {r['model']:16s} {interval:6.1f} "
                      f"{r['sigma_angle'] * 1e6:6.0f} µrad {r['n_scenarios']:5d}  "
                      f"{learned:>30s}  {known:>30s}")
            for s_ in args.sigmas:  # the combination against the default, scenario by scenario
                by = {r["model"]: r for r in rows if r["sigma_angle"] == s_}
                multi, default = combined[args.sigmas.index(s_)], by["persistence_w10"]
                print(f"{lead:5.0f} multi - persistence_w10 {interval:6.1f} {s_ * 1e6:6.0f} µrad:"
                      f" learned {_paired(by, 'learned_values')}, known "
                      f"{_paired(by, 'evidence_values')} (medians {multi['learned_median']:+.2f}"
                      f" vs {default['learned_median']:+.2f}, {multi['evidence_median']:+.2f} vs "
                      f"{default['evidence_median']:+.2f})")
    print(f"{time.perf_counter() - start:.0f} s")


def _paired(by, field):
    """Median [quartiles] of multi minus the 10 s window per common scenario, fraction > 0."""
    rows = [by[k] for k in sorted(by)]
    common = sorted(set.intersection(*(set(r["scenarios"]) for r in rows)))
    value = {k: dict(zip(r["scenarios"], r[field], strict=True)) for k, r in by.items()}
    diff = np.array([sum(value[k][s] for k in by) / len(by) - value["persistence_w10"][s]
                     for s in common])
    q25, med, q75 = np.percentile(diff, [25, 50, 75])
    return f"{med:+.2f} [{q25:+.2f}, {q75:+.2f}] ({np.mean(diff > 0):.2f} > 0)"


if __name__ == "__main__":
    main()
