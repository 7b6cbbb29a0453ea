"""Which training the behavior models need: pooled over noise, per band, or intersections only.

Run ``python benchmarks/behavior_training_domain.py [--window 10] [--scenarios 200]``.

Issue 14 asks for noise-aware models (one per noise band, or the noise as an input) and for
training windows from the domain the tracker meets. This measures the choices on the shipped
training windows (:data:`~topotrack.experiments.behavior_training.DEFAULT_TRAINING`: the city paths
and 200 intersection runs, estimated by the tracker's filter and smoother at 50-1000 microradians),
same held-out paths as the shipped fit, persistence features:

1. **pooled against per band**: the shipped pooled model against one model per band
   (at most 150, 150-450, above 450 microradians), each judged on its band's held-out windows
   (all, and the intersection ones alone): accuracy, log-loss (tempered posterior, nats) and the
   median evidence for the true label (nats per window);
2. **with the city paths against intersections only**: models fitted on the intersection windows
   alone, judged as the shipped ones are by
   :func:`~topotrack.experiments.behavior_training.pair_evidence` (held-out scenarios).
"""

import argparse

import numpy as np

from topotrack.behavior_model import BehaviorModels, fit_behavior_model
from topotrack.datasets import load_behavior_models
from topotrack.experiments.behavior_training import (
    DEFAULT_TRAINING,
    intersection_speeds,
    pair_evidence,
    training_speeds,
)

BANDS = ((0.0, 1.5e-4), (1.5e-4, 4.5e-4), (4.5e-4, 1.1e-3))


def _held_out(path, y, seed, fraction):
    rng = np.random.default_rng(seed)
    n = int(path.max()) + 1
    top = np.zeros(n, int)
    top[path] = y
    held = np.zeros(n, bool)
    for c in (0, 1):
        idx = np.flatnonzero(top == c)
        held[rng.permutation(idx)[: int(round(fraction * idx.size))]] = True
    return ~held[path]


def _fit(speeds, y, train, w, features="persistence"):
    p = DEFAULT_TRAINING
    return fit_behavior_model(speeds, y, train, features=features, window=w, frame_rate=2.0,
                              seed=p["seed"], r_v=p["r_v"], r_h=p["r_h"],
                              logistic_alpha=p["logistic_alpha"])


def _judge(m, speeds, y):
    ll = m.log_likelihood(speeds)
    post = np.exp(ll - np.logaddexp(ll[:, :1], ll[:, 1:]))
    d = ll[:, 1] - ll[:, 0]
    acc = np.mean((d > 0) == (y == 1))
    loss = -np.mean(np.where(y == 1, np.log(post[:, 1]), np.log(post[:, 0])))
    return acc, loss, np.median(np.where(y == 1, d, -d))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--window", type=float, default=10.0)
    ap.add_argument("--scenarios", type=int, default=DEFAULT_TRAINING["intersection_scenarios"])
    ap.add_argument("--evidence-scenarios", type=int, default=300)
    args = ap.parse_args()
    p, w = DEFAULT_TRAINING, float(args.window)
    common = {"sigma_angles": p["sigma_angles"], "seed": p["seed"], "stopped_mode": True,
              "smoothing": p["smoothing"]}
    city = training_speeds(windows=[w], frame_rate=2.0, burn_in=p["burn_in"], **common)
    inter = intersection_speeds(n_scenarios=args.scenarios, windows=[w], **common)
    offset = int(city["path"].max()) + 1
    S = np.concatenate([city["speeds"][w], inter["speeds"][w]])
    y = np.concatenate([city["target"], inter["target"]])
    path = np.concatenate([city["path"], inter["path"] + offset])
    sig = np.concatenate([city["sigma_angle"], inter["sigma_angle"]])
    at_inter = np.r_[np.zeros(len(city["target"]), bool), np.ones(len(inter["target"]), bool)]
    train = _held_out(path, y, p["seed"], p["held_out_fraction"])
    pooled = _fit(S, y, train, w)
    print(f"1. pooled against per noise band, persistence_w{w:g}, held-out windows")
    print(f"{'band (µrad)':>12s} {'windows':>8s} {'n':>5s}   {'pooled: acc  loss  evid.':>26s}"
          f"   {'per band: acc  loss  evid.':>28s}")
    for lo, hi in BANDS:
        inb = (sig > lo) & (sig <= hi)
        band = _fit(S[inb], y[inb], train[inb], w)
        for name, rows in (("all", inb & ~train), ("intersec.", inb & ~train & at_inter)):
            a, b = _judge(pooled, S[rows], y[rows]), _judge(band, S[rows], y[rows])
            print(f"{lo * 1e6:5.0f}-{hi * 1e6:<6.0f} {name:>8s} {rows.sum():5d}   "
                  f"{a[0]:11.3f} {a[1]:5.3f} {a[2]:+5.2f}   {b[0]:13.3f} {b[1]:5.3f} {b[2]:+5.2f}")
    print("\n2. city paths + intersections (shipped) against intersections only: pair_evidence")
    only = []
    train_i = _held_out(inter["path"], inter["target"], p["seed"], p["held_out_fraction"])
    for features in ("persistence", "summary"):
        only.append(_fit(inter["speeds"][w], inter["target"], train_i, w, features))
    shipped = load_behavior_models()
    pair = {"shipped": BehaviorModels([shipped.get(features=f, window=w)
                                       for f in ("persistence", "summary")], shipped.params),
            "intersections only": BehaviorModels(only, shipped.params)}
    print(f"{'training':>20s} {'model':>16s} {'µrad':>5s} {'acc':>6s} {'known':>7s} "
          f"{'learned':>8s}")
    for name, models in pair.items():
        for r in pair_evidence(models, n_scenarios=args.evidence_scenarios):
            print(f"{name:>20s} {r['model']:>16s} {r['sigma_angle'] * 1e6:5.0f} "
                  f"{r['accuracy']:6.3f} {r['evidence_median']:+7.2f} {r['learned_median']:+8.2f}")


if __name__ == "__main__":
    main()
