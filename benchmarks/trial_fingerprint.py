"""Everything a fixed sample of intersection trials computes, to compare two versions of the code.

Run ``python benchmarks/trial_fingerprint.py --save before.pkl`` on one version and
``python benchmarks/trial_fingerprint.py --compare before.pkl`` on another: it reruns the same
trials (seeds 0-5 at 100, 300 and 550 microradians, the ``kinematic`` and ``behavior``
trackers, the trial's defaults) and records, per scan, every output of the tracker (each
reported track's id, state, covariance, score, measurement row and status; every kept
hypothesis's probability, track ids and assignments; P(speeder) of each track) and the
trial's verdicts. ``--compare`` prints the SHA-256 of both, whether they are identical bit
for bit, and otherwise the largest relative difference of any real number (an entry of a
state or covariance relative to the largest entry of that vector) and whether every integer,
label and verdict is equal.

A refactoring that claims "the same numbers" must show the same SHA-256; a change of the
arithmetic (a compiled kernel summing in another order) must show every discrete outcome
equal and real numbers within 1e-9 relative.
"""

import argparse
import hashlib
import math
import pickle
import sys
import time

from topotrack.datasets import load_behavior_models
from topotrack.experiments.intersection_trial import simulate_trial, track_trial

SEEDS = range(6)
SIGMAS = (1e-4, 3e-4, 5.5e-4)
TRACKERS = ("kinematic", "behavior")


def _run_record(run):
    scans = []
    for result, p in zip(run.results, run.p_speeder, strict=True):
        tracks = [(t.track_id, t.state.tolist(), t.covariance.ravel().tolist(), float(t.score),
                   int(t.measurement), bool(t.confirmed), int(t.node_id))
                  for t in result.tracks]  # fmt: skip
        hyps = [(float(prob), tuple(int(i) for i in ids)) for prob, ids in result.hypotheses]
        assigns = [sorted((int(k), int(v)) for k, v in a.items()) for a in result.assignments]
        speeder = sorted((int(k), float(v)) for k, v in p.items())
        scans.append((float(result.time), tracks, hyps, assigns, speeder))
    verdicts = [None if v is None else (v.verdict, bool(v.right), bool(v.strict))
                for v in run.verdicts]
    return {"scans": scans, "verdict": run.verdict.verdict, "p_right": float(run.p_right),
            "verdicts": verdicts, "correction_time": float(run.correction_time),
            "behavior_updates": [float(t) for t in run.behavior_updates]}


def fingerprint():
    """``{(seed, sigma, tracker): record}`` of the fixed sample, and the seconds it took."""
    models = load_behavior_models()
    out, spent = {}, 0.0
    for sigma in SIGMAS:
        for seed in SEEDS:
            trial, keep, scans, sensor = simulate_trial(seed, sigma_angle=sigma)
            for name in TRACKERS:
                start = time.perf_counter()
                run = track_trial(trial, keep, scans, sensor, tracker=name, models=models)
                spent += time.perf_counter() - start
                out[(seed, sigma, name)] = _run_record(run)
    return out, spent


def digest(records):
    return hashlib.sha256(pickle.dumps(records, protocol=4)).hexdigest()


def _walk(a, b, path, worst, discrete, scale=0.0):
    """Compare two records; a real number relative to the largest of its vector's entries."""
    if isinstance(a, float) and isinstance(b, float):
        if math.isnan(a) and math.isnan(b):
            return
        scale = max(abs(a), abs(b), scale)
        rel = 0.0 if a == b else abs(a - b) / scale
        if rel > worst[0]:
            worst[0], worst[1] = rel, path
        return
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        if len(a) != len(b):
            discrete.append(f"{path}: length {len(a)} against {len(b)}")
            return
        floats = [abs(x) for x in a if isinstance(x, float) and math.isfinite(x)]
        vector = max(floats) if len(floats) == len(a) and len(a) > 1 else 0.0
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _walk(x, y, f"{path}[{i}]", worst, discrete, vector)
        return
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            discrete.append(f"{path}: keys differ")
            return
        for k in a:
            _walk(a[k], b[k], f"{path}.{k}", worst, discrete)
        return
    if a != b:
        discrete.append(f"{path}: {a!r} against {b!r}")


def compare(old, new):
    """``(largest relative difference, where, list of discrete differences)``."""
    worst, discrete = [0.0, ""], []
    if old.keys() != new.keys():
        return float("inf"), "", ["the two samples hold different trials"]
    for key in old:
        _walk(old[key], new[key], str(key), worst, discrete)
    return worst[0], worst[1], discrete


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--save", help="write the sample's records to this file")
    ap.add_argument("--compare", help="compare the sample with the records in this file")
    args = ap.parse_args(argv)
    records, spent = fingerprint()
    print(f"{len(records)} tracker runs ({len(SEEDS)} seeds x {len(SIGMAS)} noise levels x "
          f"{len(TRACKERS)} trackers), {spent:.1f} s in the trackers")
    print(f"SHA-256 of this code's records: {digest(records)}")
    if args.save:
        with open(args.save, "wb") as f:
            pickle.dump(records, f, protocol=4)
    if args.compare:
        with open(args.compare, "rb") as f:
            old = pickle.load(f)
        print(f"SHA-256 of the saved records:  {digest(old)}")
        if digest(old) == digest(records):
            print("identical, bit for bit")
            return 0
        rel, where, discrete = compare(old, records)
        print(f"largest relative difference of a real number: {rel:.3g} (at {where})")
        print(f"discrete differences (ids, rows, verdicts, lengths): {len(discrete)}")
        for line in discrete[:20]:
            print("  " + line)
        return 0 if not discrete and rel <= 1e-9 else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
