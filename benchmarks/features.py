"""Benchmark: the whole feature pipeline of the classifier experiments, stage by stage.

Run ``python benchmarks/features.py [--paths 1000] [--repeats 3]``.

The workload is the paper's: the SUMO behavior data set (1000 paths of 360 samples; the first
``--paths`` of them) -> speed, acceleration and turning functions -> augmented 0-dimensional
diagrams -> binned diagrams (10 x 10, partition fitted on all paths) -> the three models fitted
on the bins of all three functions combined. Each stage is timed warm (numba compiled), single
process, best of ``--repeats``. Two stages are also timed against a peer, as a ratio:

* diagrams: gudhi's ``CubicalPersistence(homology_dimensions=0)`` on the same signals (plain,
  not augmented diagrams: gudhi has no augmented filtration, so ours does more work);
* binning: a one-shot vectorized numpy count over all diagrams at once (``searchsorted`` on
  the same edges, then ``bincount``), checked to give the same count matrix.
"""

import argparse
import time

import numpy as np
from gudhi.sklearn.cubical_persistence import CubicalPersistence

from topotrack.behavior import behavior_functions
from topotrack.datasets import load_behavior_dataset
from topotrack.features import BinnedDiagram
from topotrack.models import make_models
from topotrack.persistence import sublevel_diagrams

KINDS = ("speed", "acceleration", "turning")


def _best(fn, repeats):
    best, out = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def _numpy_bins(binner, diagrams):
    """Peer: all points of all diagrams binned in one vectorized pass."""
    sizes = np.array([len(d) for d in diagrams])
    points = np.concatenate(diagrams)
    births, lifetimes = points[:, 0], points[:, 1] - points[:, 0]
    cols = np.searchsorted(binner.birth_edges_[1:-1], births, side="left")
    rows = np.searchsorted(binner.lifetime_edges_[1:-1], lifetimes, side="left")
    owner = np.repeat(np.arange(len(diagrams)), sizes)
    n_cells = binner.r_v * binner.r_h
    cells = owner * n_cells + rows * binner.r_h + cols
    flat = np.bincount(cells, minlength=len(diagrams) * n_cells)
    return flat.reshape(len(diagrams), n_cells)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--paths", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    data = load_behavior_dataset()
    positions, times, y = data.positions[: args.paths], data.times, data.target[: args.paths]
    sublevel_diagrams(np.zeros((2, 5)), augmented=True)  # compile
    rows = []

    t, signals = _best(lambda: behavior_functions(positions, times, kinds=KINDS), args.repeats)
    rows.append(("behavior functions (3 per path)", t, None))

    t, diagrams = _best(
        lambda: {k: sublevel_diagrams(v, augmented=True) for k, v in signals.items()},
        args.repeats,
    )
    cp = CubicalPersistence(homology_dimensions=0, n_jobs=1)
    t_gudhi, _ = _best(lambda: [cp.fit_transform(v) for v in signals.values()], args.repeats)
    rows.append(("augmented diagrams (3 per path)", t, t_gudhi))

    binners = {k: BinnedDiagram().fit(diagrams[k]) for k in KINDS}
    t, bins = _best(
        lambda: {k: binners[k].transform(diagrams[k]) for k in KINDS}, args.repeats
    )
    t_numpy, peer = _best(
        lambda: {k: _numpy_bins(binners[k], diagrams[k]) for k in KINDS}, args.repeats
    )
    for k in KINDS:
        if not np.array_equal(bins[k], peer[k]):
            raise RuntimeError(f"the numpy peer disagrees with BinnedDiagram on {k}")
    rows.append(("binning 10 x 10 (3 per path)", t, t_numpy))
    t_fit, _ = _best(lambda: {k: BinnedDiagram().fit(diagrams[k]) for k in KINDS}, args.repeats)
    rows.append(("fitting the bin partitions", t_fit, None))

    X = np.hstack([bins[k] for k in KINDS])
    for name, model in make_models().items():
        t, _ = _best(lambda model=model: model.fit(X, y), args.repeats)
        rows.append((f"fit {name} on combined bins", t, None))

    n_points = sum(len(d) for k in KINDS for d in diagrams[k])
    print(f"{args.paths} paths x {positions.shape[1]} samples; {n_points} diagram points in all")
    print(f"{'stage':36s} {'seconds':>9s} {'ms/path':>8s} {'peer s':>8s} {'ours/peer':>9s}")
    total = 0.0
    for name, t, peer_t in rows:
        total += t
        peer_cols = f"{peer_t:8.4f} {t / peer_t:9.2f}" if peer_t else f"{'':8s} {'':9s}"
        print(f"{name:36s} {t:9.4f} {1000 * t / args.paths:8.3f} {peer_cols}")
    print(f"{'total':36s} {total:9.4f} {1000 * total / args.paths:8.3f}")


if __name__ == "__main__":
    main()
