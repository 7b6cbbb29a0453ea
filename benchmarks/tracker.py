"""Benchmark: our MHT against Stone Soup's GNN, JPDA and multi-frame assignment (MFA).

Run ``python benchmarks/tracker.py [--seeds 5] [--duration 30] [--clutter 10]``
(needs ``pip install -r benchmarks/requirements-stonesoup.txt``).

The workload: two vehicles crossing at 10 m/s at a shallow angle (0.3 rad), seen by the
airborne EO sensor (az/el, ``--sigma`` rad, 5 Hz, about ``--clutter`` false alarms per
frame). Every tracker gets the same scans in the same run, seed by seed:

* ``topotrack MHT``: ``MultipleHypothesisTracker`` (SRIF, Murty, 10 hypotheses), which
  starts and deletes its own tracks from the clutter;
* Stone Soup (extended Kalman filters on the same angle measurements, a 6-state
  ``(x, vx, y, vy, z, vz)`` target with ``z`` pinned at the flat ground, one
  ``CartesianToElevationBearing`` model per scan at the platform position): ``GNN``
  (``GlobalNearestNeighbour``), ``JPDA`` and ``MFA`` (``MFADataAssociator``, slide window 3),
  each given the two true tracks at the first frame (no initiation, no deletion), as in
  Stone Soup's own MFA example; so their task is easier than ours.

Printed per tracker: milliseconds per scan (wall clock, mean over seeds), identity switches
summed over seeds (CLEAR-MOT, 10 m), and in how many seeds the association through the
crossing is correct (the track holding each vehicle before the crossing holds it at the end).
"""

import argparse
import datetime
import time

import numpy as np
from scipy.stats import chi2
from stonesoup.dataassociator.mfa import MFADataAssociator
from stonesoup.dataassociator.neighbour import GlobalNearestNeighbour
from stonesoup.dataassociator.probability import JPDA
from stonesoup.functions import gm_reduce_single
from stonesoup.hypothesiser.distance import DistanceHypothesiser
from stonesoup.hypothesiser.mfa import MFAHypothesiser
from stonesoup.hypothesiser.probability import PDAHypothesiser
from stonesoup.measures import Mahalanobis
from stonesoup.models.measurement.nonlinear import CartesianToElevationBearing
from stonesoup.models.transition.linear import (
    CombinedLinearGaussianTransitionModel,
)
from stonesoup.models.transition.linear import (
    ConstantVelocity as SSConstantVelocity,
)
from stonesoup.predictor.kalman import ExtendedKalmanPredictor
from stonesoup.types.angle import Bearing, Elevation
from stonesoup.types.array import StateVector, StateVectors
from stonesoup.types.detection import Detection
from stonesoup.types.mixture import GaussianMixture
from stonesoup.types.numeric import Probability
from stonesoup.types.state import GaussianState, TaggedWeightedGaussianState
from stonesoup.types.track import Track
from stonesoup.types.update import GaussianMixtureUpdate, GaussianStateUpdate
from stonesoup.updater.kalman import ExtendedKalmanUpdater

from topotrack.tracking import (
    AirborneEOSensor,
    ConstantVelocity,
    MultipleHypothesisTracker,
    crossing_truth,
    simulate_scans,
)
from topotrack.tracking.metrics import association_correct, clear_mot_matches, evaluate_tracking

Q = 1.0  # acceleration noise intensity, every tracker
PD = 0.95  # detection probability of a moving vehicle (the sensor's p_max)
T0 = datetime.datetime(2026, 1, 1)


def _detections(scan, sensor):
    s = sensor.platform_position(scan.time)
    model = CartesianToElevationBearing(
        ndim_state=6, mapping=(0, 2, 4), noise_covar=np.eye(2) * sensor.sigma_angle**2,
        translation_offset=StateVector(s),
    )
    ts = T0 + datetime.timedelta(seconds=scan.time)
    return ts, {
        Detection(StateVector([Elevation(el), Bearing(az)]), timestamp=ts,
                  measurement_model=model)
        for az, el in scan.measurements
    }


def _prior(truth, k=0):
    p = truth.positions[:, k]
    v = np.gradient(truth.positions, truth.times, axis=1)[:, k]
    return [(StateVector([p[i, 0], v[i, 0], p[i, 1], v[i, 1], 0.0, 0.0]),
             np.diag([25.0, 4.0, 25.0, 4.0, 1e-4, 1e-6])) for i in range(len(p))]


def _frames(tracks, n_scans):
    frames = [dict() for _ in range(n_scans)]
    for tid, tr in enumerate(tracks):
        for k, st in enumerate(tr.states[1:]):
            sv = st.state_vector if not isinstance(st, GaussianMixtureUpdate) else max(
                st.components, key=lambda c: c.weight).state_vector
            frames[k][tid] = np.array([float(sv[0, 0]), float(sv[2, 0])])
    return frames


def run_stonesoup(kind, truth, scans, sensor):
    transition = CombinedLinearGaussianTransitionModel(
        [SSConstantVelocity(Q), SSConstantVelocity(Q), SSConstantVelocity(1e-8)]
    )
    predictor = ExtendedKalmanPredictor(transition)
    updater = ExtendedKalmanUpdater(measurement_model=None)
    density = sensor.clutter_rate / scans[0].volume
    gate = float(chi2.ppf(0.9999, 2))
    if kind == "GNN":
        assoc = GlobalNearestNeighbour(DistanceHypothesiser(
            predictor, updater, Mahalanobis(), missed_distance=np.sqrt(gate)))
    else:
        hyp = PDAHypothesiser(predictor, updater, clutter_spatial_density=density,
                              prob_detect=PD, prob_gate=0.9999)
        assoc = JPDA(hyp) if kind == "JPDA" else MFADataAssociator(
            MFAHypothesiser(hyp), slide_window=3)
    t_first = T0 + datetime.timedelta(seconds=scans[0].time)
    if kind == "MFA":
        tracks = [Track([GaussianMixture([TaggedWeightedGaussianState(
            m, c, timestamp=t_first, weight=Probability(1), tag=[])])]) for m, c in _prior(truth)]
    else:
        tracks = [Track([GaussianState(m, c, timestamp=t_first)]) for m, c in _prior(truth)]
    det_scans = [_detections(s, sensor) for s in scans]
    start = time.perf_counter()
    for ts, dets in det_scans:
        associations = assoc.associate(set(tracks), dets, ts)
        for track, h in associations.items():
            if kind == "GNN":
                track.append(updater.update(h) if h else h.prediction)
            elif kind == "MFA":
                comps = [updater.update(x) if x else x.prediction for x in h]
                track.append(GaussianMixtureUpdate(components=comps, hypothesis=h))
            else:
                posts = [updater.update(x) if x else x.prediction for x in h]
                means = StateVectors([p.state_vector for p in posts])
                covs = np.stack([p.covar for p in posts], axis=2)
                w = np.asarray([float(x.probability) for x in h])
                m, c = gm_reduce_single(means, covs, w)
                track.append(GaussianStateUpdate(m, c, hypothesis=h, timestamp=ts))
    elapsed = time.perf_counter() - start
    return elapsed, _frames(tracks, len(scans))


def _truth_at(truth, scans):
    times = np.array([s.time for s in scans])
    return np.stack([np.column_stack([np.interp(times, truth.times, truth.positions[v, :, c])
                                      for c in range(2)]) for v in range(2)]), times


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--clutter", type=float, default=10.0)
    ap.add_argument("--sigma", type=float, default=5e-4)
    args = ap.parse_args(argv)
    truth = crossing_truth(angle=0.3, duration=args.duration)
    sensor = AirborneEOSensor(sigma_angle=args.sigma, clutter_rate=args.clutter)
    names = ["topotrack MHT", "Stone Soup GNN", "Stone Soup JPDA", "Stone Soup MFA"]
    ms = {n: [] for n in names}
    swaps = dict.fromkeys(names, 0)
    correct = dict.fromkeys(names, 0)
    for seed in range(args.seeds):
        scans = simulate_scans(times=truth.times, positions=truth.positions, sensor=sensor,
                               seed=seed)
        tr_pos, times = _truth_at(truth, scans)
        mht = MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity(noise_intensity=Q),
                                        max_hypotheses=10)
        start = time.perf_counter()
        res = mht.run(scans)
        ms[names[0]].append(1000 * (time.perf_counter() - start) / len(scans))
        m = evaluate_tracking(truth_times=truth.times, truth_positions=truth.positions,
                              results=res, max_distance=10.0, t_intersection=truth.t_intersection)
        swaps[names[0]] += m.id_switches
        correct[names[0]] += bool(np.all(m.association_correct))
        for name, kind in zip(names[1:], ("GNN", "JPDA", "MFA"), strict=True):
            elapsed, frames = run_stonesoup(kind, truth, scans, sensor)
            ms[name].append(1000 * elapsed / len(scans))
            matches, sw = clear_mot_matches(tr_pos, frames, max_distance=10.0)
            swaps[name] += sw
            correct[name] += bool(np.all(association_correct(matches, times,
                                                             truth.t_intersection)))
    print(f"{args.seeds} seeds, {len(scans)} scans each, ~{args.clutter:g} false alarms/frame, "
          f"sigma {args.sigma:g} rad")
    print(f"{'tracker':18s} {'ms/scan':>8s} {'id switches':>12s} {'correct':>8s}")
    for n in names:
        print(f"{n:18s} {np.mean(ms[n]):8.2f} {swaps[n]:12d} {correct[n]:5d}/{args.seeds}")


if __name__ == "__main__":
    main()
