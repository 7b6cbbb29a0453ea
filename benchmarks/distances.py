"""Benchmark: bottleneck and Wasserstein distances, topotrack against gudhi.

Run ``python benchmarks/distances.py [--pairs 20] [--repeats 5]``.

For diagrams of 20, 50 and 100 points (the sizes of speed-profile diagrams), each row
times ``--pairs`` random diagram pairs, best of ``--repeats`` interleaved repeats:

* bottleneck: ``topotrack.distances.bottleneck`` against gudhi's exact mode
  ``gudhi.bottleneck_distance(a, b, e=0)`` (and its default, nearly exact mode);
* Wasserstein, p = 1 and 2 (ground metric L-inf): ``topotrack.distances.wasserstein``
  against gudhi's exact POT-based ``gudhi.wasserstein.wasserstein_distance`` (if POT is
  installed) and the approximate ``gudhi.hera.wasserstein_distance`` (delta=0.01).

Ratios are peer time / topotrack time (above 1: topotrack is faster).
"""

import argparse
import time
import warnings

import gudhi
import numpy as np
from gudhi.hera import wasserstein_distance as hera_wasserstein

from topotrack.distances import bottleneck, wasserstein

try:
    import ot  # noqa: F401  (gudhi.wasserstein needs POT only when called)
    from gudhi.wasserstein import wasserstein_distance as pot_wasserstein
except ImportError:
    pot_wasserstein = None


def _diagram(rng, k):
    births = rng.uniform(0, 10, k)
    return np.c_[births, births + rng.exponential(1.5, k)]


def _best(f, pairs, repeats):
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        for a, b in pairs:
            f(a, b)
        best = min(best, time.perf_counter() - t0)
    return best / len(pairs)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    warnings.simplefilter("ignore")

    rows = []
    for k in (20, 50, 100):
        pairs = [(_diagram(rng, k), _diagram(rng, k)) for _ in range(args.pairs)]
        jobs = {
            "bottleneck": (
                lambda a, b: bottleneck(a, b),
                {
                    "gudhi e=0": lambda a, b: gudhi.bottleneck_distance(a, b, e=0),
                    "gudhi default e": lambda a, b: gudhi.bottleneck_distance(a, b),
                },
            ),
        }
        for p in (1, 2):
            peers = {"hera delta=0.01": lambda a, b, p=p: hera_wasserstein(a, b, order=p)}
            if pot_wasserstein is not None:
                peers["gudhi POT (exact)"] = lambda a, b, p=p: pot_wasserstein(a, b, order=p)
            jobs[f"wasserstein p={p}"] = (lambda a, b, p=p: wasserstein(a, b, p=p), peers)
        for name, (ours, peers) in jobs.items():
            t_ours = _best(ours, pairs, args.repeats)
            for peer, f in peers.items():
                t_peer = _best(f, pairs, args.repeats)
                rows.append((k, name, peer, t_ours, t_peer))

    print(f"per pair, best of {args.repeats} repeats over {args.pairs} random pairs")
    print(
        f"{'points':>6s}  {'distance':18s} {'peer':18s} {'topotrack [ms]':>14s} "
        f"{'peer [ms]':>10s} {'peer/topotrack':>15s}"
    )
    for k, name, peer, t_ours, t_peer in rows:
        print(
            f"{k:6d}  {name:18s} {peer:18s} {1e3 * t_ours:14.3f} {1e3 * t_peer:10.3f} "
            f"{t_peer / t_ours:15.2f}"
        )


if __name__ == "__main__":
    main()
