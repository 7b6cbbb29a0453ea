"""Benchmark: 0-dimensional sublevel diagrams of many signals, topotrack against gudhi.

Run ``python benchmarks/persistence.py [--signals 1000] [--samples 360] [--repeats 15]``.

The workload is the paper's: one diagram per random-walk signal (a speed profile is of
this kind).  Compared, in one run, warm (numba compiled, gudhi imported), single thread,
each the best of ``--repeats`` interleaved repeats:

* ``topotrack``: ``sublevel_diagrams(X, essential="inf", augmented=False)`` (the gudhi
  convention);
* ``gudhi CubicalPersistence``: ``CubicalPersistence(homology_dimensions=0,
  n_jobs=1).fit_transform(X)``, gudhi's fastest public path for 1-D signals (it calls
  gudhi's linear-time C++ routine for functions on a line);
* ``gudhi CubicalComplex loop``: ``CubicalComplex(vertices=x)`` and ``persistence()`` per
  signal, for reference.

The outputs are checked to agree (as sorted arrays) before timing.  Neither topotrack nor
gudhi sorts its rows (topotrack's are in the time order of the birth samples).
"""

import argparse
import time

import numpy as np
from gudhi import CubicalComplex
from gudhi.sklearn.cubical_persistence import CubicalPersistence

from topotrack.persistence import sublevel_diagrams


def _ours(X):
    return sublevel_diagrams(X, essential="inf", augmented=False)


def _gudhi_cp(X):
    return CubicalPersistence(homology_dimensions=0, n_jobs=1).fit_transform(X)


def _gudhi_loop(X):
    out = []
    for x in X:
        cc = CubicalComplex(vertices=x)
        cc.compute_persistence()
        out.append(cc.persistence_intervals_in_dimension(0))
    return out


def _sorted(d):
    d = np.asarray(d, dtype=float).reshape(-1, 2)
    return d[np.lexsort((d[:, 1], d[:, 0]))]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--signals", type=int, default=1000)
    parser.add_argument("--samples", type=int, default=360)
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    rng = np.random.default_rng(args.seed)
    X = np.cumsum(rng.standard_normal((args.signals, args.samples)), axis=1)

    runs = {
        "topotrack sublevel_diagrams": _ours,
        "gudhi CubicalPersistence": _gudhi_cp,
        "gudhi CubicalComplex loop": _gudhi_loop,
    }
    results = {name: f(X) for name, f in runs.items()}  # warm-up (numba compile), then check
    reference = results["gudhi CubicalComplex loop"]
    for name, diagrams in results.items():
        for j, (a, b) in enumerate(zip(diagrams, reference, strict=True)):
            if not np.array_equal(_sorted(a), _sorted(b)):
                raise SystemExit(f"{name} disagrees with gudhi on signal {j}")

    best = dict.fromkeys(runs, np.inf)
    for _ in range(args.repeats):
        for name, f in runs.items():
            t0 = time.perf_counter()
            f(X)
            best[name] = min(best[name], time.perf_counter() - t0)

    ours = best["topotrack sublevel_diagrams"]
    print(
        f"{args.signals} random-walk signals of {args.samples} samples, "
        f"best of {args.repeats} warm repeats"
    )
    print(f"{'method':32s} {'time [ms]':>10s} {'ratio to topotrack':>19s}")
    for name, t in best.items():
        print(f"{name:32s} {1e3 * t:10.2f} {t / ours:19.2f}")


if __name__ == "__main__":
    main()
