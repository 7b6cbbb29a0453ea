r"""A Stone Soup scenario: Stone Soup's detection simulator on the intersection, four trackers.

The paper's intersection (a speeder and a normal driver side by side at a red light,
:func:`~topotrack.simulation.intersection_scenario`) as a Stone Soup user would set it up:
the SUMO truth becomes Stone Soup ``GroundTruthPath`` s (:func:`replay` feeds them to a
detection simulator scan by scan), Stone Soup's ``SimpleDetectionSimulator`` makes the
detections (a ``LinearGaussian`` position sensor, ``sigma`` metres per axis, constant
:math:`P_D`, Poisson clutter uniform over the 600 m square around the junction), and the
bridge (:func:`~topotrack.tracking.stonesoup.scans_from_detections`) gives our scans. Four
trackers track the same detections (:func:`scenario_trial`):

* ``"topotrack MHT"`` and ``"topotrack MHT + behavior"``: the paper's trackers
  (:func:`~topotrack.experiments.scenario.make_tracker`: damped velocity, the stopped mode,
  without and with the behavior term on the shipped 10 s persistence model);
* ``"Stone Soup GNN"`` and ``"Stone Soup GNN + behavior"``: Stone Soup's GNN
  (:mod:`~topotrack.experiments.stonesoup_peers`), without and with the behavior term as a
  hypothesiser wrapper (:class:`~topotrack.tracking.stonesoup_behavior.BehaviorHypothesiser`).

Stone Soup's ground-truth simulators move targets by a transition model (a random walk in
velocity), with no drivers and no behavior, so the truth is SUMO's; everything after it is
Stone Soup's. Each tracker is judged by our verdict on what it finally believes
(:func:`~topotrack.tracking.metrics.history_verdict`: the track holding each vehicle before
both stopped must hold it after green) and by Stone Soup's OSPA and SIAP
(:func:`~topotrack.tracking.stonesoup.stonesoup_metrics`) on its per-scan output.
"""

from __future__ import annotations

import datetime
import math
import time
from dataclasses import dataclass

import numpy as np

from topotrack._validation import ParameterError, check_positive, check_probability, check_real
from topotrack.datasets import load_behavior_models
from topotrack.experiments.intersection_trial import simulate_trial, stop_time
from topotrack.experiments.scenario import make_behavior_term, make_tracker
from topotrack.experiments.stonesoup_peers import PeerSettings, check_motion_noise, run_peer
from topotrack.tracking import ConstantVelocity
from topotrack.tracking import stonesoup as bridge
from topotrack.tracking.metrics import history_verdict
from topotrack.tracking.sensor import MAX_CLUTTER_RATE

__all__ = ["TRACKERS", "ScenarioRun", "replay", "scenario_detections", "scenario_trial"]

TRACKERS = ("topotrack MHT", "topotrack MHT + behavior", "Stone Soup GNN",
            "Stone Soup GNN + behavior")
"""The four trackers of :func:`scenario_trial`, in table order."""

START = datetime.datetime(2026, 1, 1)
HALF_WIDTH = 300.0  # m: the square around the junction the clutter falls in


def replay(times, positions, *, start=START):
    """Truth as a Stone Soup ground-truth source: per time ``(timestamp, set of paths)``.

    The set is ordered (path 0 first): a detection simulator draws each path's detection and
    noise in the order it iterates the set, and a plain set of paths iterates in the order of
    their memory addresses, which changes from run to run.

    ``positions`` (n, T, 2); each path grows by one state (x, vx, y, vy; velocities by
    central differences) per step, so a detection simulator sees each path's current state
    as ``path[-1]``, as it does with Stone Soup's own simulators. The paths are built as the
    generator runs: ``list(replay(...))[-1][1]`` holds them whole.
    """
    from ordered_set import OrderedSet
    from stonesoup.types.groundtruth import GroundTruthPath, GroundTruthState

    t = np.asarray(times, dtype=float)
    p = np.asarray(positions, dtype=float)[:, :, :2]
    v = np.gradient(p, t, axis=1)
    paths = [GroundTruthPath(id=str(i)) for i in range(p.shape[0])]
    for k in range(t.size):
        ts = start + datetime.timedelta(seconds=float(t[k]))
        for i, path in enumerate(paths):
            path.append(GroundTruthState(bridge.stonesoup_state(np.r_[p[i, k], v[i, k]]),
                                         timestamp=ts, metadata={"index": i}))
        yield ts, OrderedSet(paths)


def scenario_detections(seed, *, sigma=1.5, detection_probability=0.9, clutter_rate=2.0,
                        frame_rate=2.0):
    """Stone Soup's detections of one intersection trial: ``(ConvertedScans, trial)``.

    The truth is the trial ``seed``'s (:func:`~topotrack.experiments.intersection_trial.
    simulate_trial`, the fig26 cut: 25 s before green to 35 s after), sampled at
    ``frame_rate``; Stone Soup's ``SimpleDetectionSimulator`` (seeded from ``seed``)
    observes it.
    """
    from stonesoup.models.measurement.linear import LinearGaussian
    from stonesoup.simulator.simple import SimpleDetectionSimulator

    sigma = check_positive(sigma, "sigma")
    if not math.isfinite(sigma * sigma):  # the noise covariance is sigma**2 per axis
        raise ParameterError(f"sigma must have a finite square (sigma**2 is the noise "
                             f"variance), got {sigma!r}")  # fmt: skip
    detection_probability = check_probability(detection_probability, "detection_probability",
                                              open_low=True, open_high=True)
    clutter_rate = check_real(clutter_rate, "clutter_rate", minimum=0.0,
                              maximum=MAX_CLUTTER_RATE)
    frame_rate = check_positive(frame_rate, "frame_rate")
    trial, keep, _, _ = simulate_trial(seed, frame_rate=frame_rate)
    tt, pos = trial.times[keep], trial.positions[:, keep, :2]
    frames = tt[0] + np.arange(int(np.floor((tt[-1] - tt[0]) * frame_rate + 1e-9)) + 1) \
        / frame_rate
    xy = np.stack([np.column_stack([np.interp(frames, tt, pos[i, :, c]) for c in range(2)])
                   for i in range(pos.shape[0])])
    rng = np.random.default_rng([int(seed), 23])
    model = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.eye(2) * sigma**2,
                           seed=int(rng.integers(2**31)))
    centre = np.zeros(2)
    detector = SimpleDetectionSimulator(
        groundtruth=replay(frames, xy), measurement_model=model,
        meas_range=np.array([[centre[0] - HALF_WIDTH, centre[0] + HALF_WIDTH],
                             [centre[1] - HALF_WIDTH, centre[1] + HALF_WIDTH]]),
        detection_probability=detection_probability, clutter_rate=clutter_rate,
        seed=int(rng.integers(2**31)))
    items = [(ts, set(d)) for ts, d in detector]
    paths = sorted({d.groundtruth_path for _, dets in items for d in dets
                    if hasattr(d, "groundtruth_path")}, key=lambda p: int(p.id))
    rate, volume = bridge.clutter_of(detector)
    conv = bridge.scans_from_detections(
        items, clutter_rate=max(rate, 1e-6), clutter_volume=volume,
        detection_probability=detection_probability, paths=paths, start=START,
        center=centre, footprint_half_width=HALF_WIDTH)
    return conv, trial


@dataclass(frozen=True, eq=False)
class ScenarioRun:
    """One tracker on the scenario: ``tracker``, ``nodes`` (its final tracks' histories),
    ``tracks`` (its per-scan output as Stone Soup tracks), ``verdict``, ``metrics``."""

    tracker: str
    nodes: list
    tracks: set
    verdict: object
    metrics: object
    seconds: float


def scenario_trial(seed, *, sigma=1.5, detection_probability=0.9, clutter_rate=2.0,
                   motion_noise=3.0, confirmed_misses=40, models=None, trackers=TRACKERS):
    """The four trackers on one Stone Soup scenario: ``(records, runs, conv, trial)``.

    ``motion_noise`` and ``confirmed_misses`` are the Stone Soup GNN's (its
    ``ConstantVelocity`` :math:`q`, m^2/s^3, and the misses that delete a confirmed track).
    ``records`` are flat dicts (``seed``, ``tracker``, ``correct``, ``verdict``, ``ospa``,
    ``siap_c``, ``siap_a``, ``siap_s``, ``siap_r``, ``ms`` per scan); ``runs`` maps each
    tracker to its :class:`ScenarioRun`.
    """
    if isinstance(trackers, (str, bytes)) or not hasattr(trackers, "__iter__") or \
            not (trackers := tuple(trackers)) or any(t not in TRACKERS for t in trackers):
        raise ParameterError(f"trackers must be a non-empty sequence of names from {TRACKERS}, "
                             f"got {trackers!r:.120}")  # fmt: skip
    check_motion_noise(motion_noise)  # before the detections and the first trackers run
    conv, trial = scenario_detections(seed, sigma=sigma,
                                      detection_probability=detection_probability,
                                      clutter_rate=clutter_rate)
    models = load_behavior_models() if models is None else models
    judge = dict(t_before=stop_time(trial), t_after=trial.t_intersection, n_vehicles=2)
    runs = {}
    for name in trackers:
        if name.startswith("topotrack"):
            kind = "behavior" if name.endswith("behavior") else "kinematic"
            mht = make_tracker(conv.sensor, tracker=kind, models=models)
            begin = time.perf_counter()
            results = mht.run(conv.scans)
            seconds = time.perf_counter() - begin
            nodes = [n for n in mht.hypotheses_[0].tracks if n.confirmed]
            tracks = bridge.tracks_from_results(results, converted=conv)
        else:
            term = None
            if name.endswith("behavior"):
                term = make_behavior_term(models=models,
                                          motion=ConstantVelocity(noise_intensity=motion_noise))
            settings = PeerSettings(kind="GNN", motion_noise=motion_noise,
                                    prob_detect=detection_probability,
                                    confirmed_misses=confirmed_misses, behavior=term)
            run = run_peer(conv, None, settings)
            nodes, tracks, seconds = run.nodes, run.output_tracks, run.seconds
        verdict = history_verdict(nodes, conv.scans, **judge)
        metrics = bridge.stonesoup_metrics(tracks, conv.paths, ospa_cutoff=10.0,
                                           association_threshold=5.0)
        runs[name] = ScenarioRun(tracker=name, nodes=nodes, tracks=tracks, verdict=verdict,
                                 metrics=metrics, seconds=seconds)
    records = [dict(seed=int(seed), tracker=r.tracker, correct=r.verdict.right,
                    verdict=r.verdict.verdict, ospa=r.metrics.ospa,
                    siap_c=r.metrics.completeness, siap_a=r.metrics.ambiguity,
                    siap_s=r.metrics.spuriousness, siap_r=r.metrics.track_number_rate,
                    ms=1000 * r.seconds / len(conv.scans)) for r in runs.values()]
    return records, runs, conv, trial
