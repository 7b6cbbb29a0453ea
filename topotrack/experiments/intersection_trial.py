r"""One intersection trial, end to end: truth, one set of scans, each tracker variant on them.

A trial (paper, "Tracker Numerical Examples", Figs. 22-26) is a speeder and a
normal driver stopped side by side at a red light and leaving at green
(:func:`~topotrack.simulation.intersection_scenario`), seen by an airborne EO
sensor about 5 km away (:class:`~topotrack.tracking.AirborneEOSensor`, orbit
radius 4 km at 3 km altitude) at ``frame_rate`` frames per second, with
detection falling with speed (:class:`~topotrack.tracking.SpeedDetectionModel`)
and Poisson clutter. One seed gives the truth and one set of scans; every
requested tracker runs on those same scans (paired trials).

**The stop, measured (issue 6 follow-up).** ``python
benchmarks/intersection_failures.py`` (seeds 0-49, both trackers; breakdown by
:func:`failure_kind`). With a single motion model
(``--no-stopped-mode``) the kinematic tracker ended wrong in 82 / 56 / 54 %
of trials at 100 / 300 / 600 microradians, more at low noise than at high:
the stop, not the angle noise, decided. Two causes, both in the tracker core:

* *lost* (18 / 6 / 7 trials): a track that stops being detected while its
  car brakes coasts on (:class:`~topotrack.tracking.damped.DampedVelocity`
  decays the velocity only with :math:`\tau` = 3 s), is captured by false
  alarms or deleted, and a new track takes the car at green;
* *swapped* (23 / 22 / 20): a waiting track's velocity estimate decays to
  0 m/s, so :math:`P_D` at that speed makes its misses cost nothing, but
  the motion model still lets it wander at :math:`\sqrt{q\tau/2}` = 5.5 m/s
  per axis: within a few seconds its position uncertainty exceeds the
  3.2 m between the lanes (and the other car's first detection falls in
  its gate), so at green either track takes either car.

The trials' trackers therefore carry a stopped mode
(:func:`~topotrack.experiments.scenario.default_stopped_mode`;
:mod:`topotrack.tracking.stopped`): a parked
car's position no longer diffuses, and misses of a track the moving mode
expects to see (mean :math:`P_D` over its velocity spread) move it into the
stopped mode. Kinematic wrong rates became 10 / 46 / 52 % (the behavior
tracker's 10 / 32 / 42 % with models trained on this filter), from nearly
always right to a coin flip as the noise grows, as the paper's premise has it.

Seeds: :class:`numpy.random.SeedSequence` ``(seed)`` spawns two children, one
for the truth (the scenario's integer seed is drawn from it) and one for the
measurements, so the two are independent and each is repeatable.

The sensor, motion models and trackers are the paper's setup of
:mod:`topotrack.experiments.scenario`. Trackers (names of
:func:`run_intersection_trial`'s ``trackers``; see
:func:`~topotrack.experiments.scenario.parse_tracker`):

``"kinematic"``
    The MHT with the kinematic (SRIF) score only.
``"behavior"``
    Plus the behavior term (:class:`~topotrack.tracking.behavior_term.BehaviorTerm`)
    on persistence features of the track's estimated speed, window
    :data:`~topotrack.experiments.scenario.DEFAULT_WINDOW` seconds.
``"behavior-summary"``
    The same term on mean / max speed features (the ablation baseline).
``"behavior-w5"``, ``"behavior-summary-w20"``, ...
    Another window length (seconds) among the fitted ones.
``"oracle"`` (``"oracle-w20"``, ...)
    The behavior tracker told, from green on, the true class of the vehicle each track held
    before green (:class:`~topotrack.experiments.oracle.OracleBehaviorTerm`, from the scans'
    measurement origins): the ceiling of what learning the labels before green can give.

**The verdict** is what the tracker finally believes: its final best hypothesis's
own track histories, judged by the true origins of the measurements each track took
(:func:`~topotrack.tracking.metrics.history_verdict`): the track that took most of a
vehicle's last 5 detections before both vehicles stopped (:func:`stop_time`) must be
the track that took most of its last 5 detections after green. The trial is right,
swapped, lost or other; also recorded: the strict form (both tracks took only their
vehicle's measurements all their life) and the soft one (the probability of the final
hypotheses that are right). The earlier reading, on per-scan output labels matched to
the vehicles within ``max_distance`` (wider than the 3.2 m between the lanes), is kept
as ``label_correct``: it counted some relabellings as corrections and failed some
trials whose final answer was right.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_increasing,
    check_integer_array,
    check_path,
    check_positive,
    check_real,
    check_record,
    check_seed,
)
from topotrack.datasets import load_behavior_models
from topotrack.experiments.scenario import (
    make_sensor,
    make_tracker,
    parse_tracker,
    tracker_components,
)
from topotrack.tracking.metrics import HistoryJudge, HistoryVerdict

__all__ = [
    "MAX_SCANS",
    "TrialRun",
    "association_right",
    "case_moments",
    "check_trackers",
    "correction_time",
    "run_intersection_trial",
    "select_case_trial",
    "simulate_trial",
    "stop_time",
    "track_trial",
]


MAX_SCANS = 3000
"""Most scans of one trial: ``frame_rate * (lead_time + duration_after)`` may not exceed it.

The paper's trial is 60 s at 2 frames per second, 120 scans, about a second of tracking per
tracker; 3,000 scans (50 Hz over the same minute) took 63 s for the kinematic tracker alone
(seed 0, on a shared 2-core machine). Beyond it a trial would run for hours
(``frame_rate=1e4`` asks for 600,000 scans), so it is refused.
"""


def _check_trial(trial, fields=("times", "positions", "speeds", "t_intersection")):
    """``trial`` if it has the fields of an :class:`~topotrack.simulation.IntersectionTrial`
    that are read."""
    if not all(hasattr(trial, f) for f in fields):
        raise ParameterError(f"trial must be an IntersectionTrial (from simulate_trial or "
                             f"intersection_scenario), got {type(trial).__name__}")  # fmt: skip
    return trial


def stop_time(trial, threshold=0.1):
    """The first truth time at which both vehicles are slower than ``threshold`` m/s.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> stop_time(NS(times=np.arange(4.0), speeds=np.array([[5, 0, 0, 3], [5, 2, 0, 3.0]])))
    2.0
    """
    _check_trial(trial, ("times", "speeds"))
    threshold = check_positive(threshold, "threshold")
    slow = np.flatnonzero(np.all(np.asarray(trial.speeds) < threshold, axis=0))
    if slow.size == 0:
        raise ValueError(f"the vehicles are never both slower than {threshold!r} m/s")
    return float(np.asarray(trial.times)[slow[0]])


def _child_seeds(seed):
    truth, meas = np.random.SeedSequence(check_seed(seed, generator=False)).spawn(2)
    return int(truth.generate_state(1)[0] & 0x7FFFFFFF), np.random.default_rng(meas)


def simulate_trial(seed, *, sigma_angle=3e-4, clutter_rate=2.0, detection=None,
                   frame_rate=2.0, lead_time=25.0, duration_after=35.0, scenario_knobs=None):
    """Truth and scans of one trial.

    The truth is :func:`~topotrack.simulation.intersection_scenario` at 10 Hz
    (``duration_after`` seconds after green), cropped to start ``lead_time``
    seconds before the light turns green (or at its start, if later).

    Returns
    -------
    trial : IntersectionTrial
    keep : (T,) bool array
        The truth frames kept.
    scans : list of Scan
    sensor : AirborneEOSensor
    """
    from topotrack.simulation import intersection_scenario
    from topotrack.tracking import simulate_scans

    lead_time = check_positive(lead_time, "lead_time")
    duration_after = check_positive(duration_after, "duration_after")
    frame_rate = check_positive(frame_rate, "frame_rate")
    n_scans = frame_rate * (lead_time + duration_after)
    if n_scans > MAX_SCANS:
        raise ParameterError(
            f"frame_rate must be at most {MAX_SCANS / (lead_time + duration_after):g} frames per "
            f"second for {lead_time + duration_after:g} s tracked (MAX_SCANS = {MAX_SCANS} scans "
            f"per trial; lead_time + duration_after = {lead_time + duration_after:g} s), "
            f"got {frame_rate!r}"
        )
    # the sensor first: its parameters are checked before SUMO runs (it draws nothing)
    sensor = make_sensor(sigma_angle=sigma_angle, frame_rate=frame_rate,
                         clutter_rate=clutter_rate, detection=detection)
    truth_seed, rng = _child_seeds(seed)
    knobs = dict(scenario_knobs or {})
    knobs.setdefault("duration_after", duration_after)
    trial = intersection_scenario(truth_seed, **knobs)
    keep = trial.times >= trial.t_intersection - lead_time - 1e-9
    scans = simulate_scans(times=trial.times[keep], positions=trial.positions[:, keep],
                           sensor=sensor, seed=rng)
    return trial, keep, scans, sensor


def correction_time(matches, frame_times, t_intersection, t_reference=None):
    """Seconds from ``t_intersection`` to the frame from which the association stays right.

    Each truth's reference track is the one matched to it at its last matched
    frame before ``t_reference`` (default ``t_intersection``). After
    ``t_intersection`` a truth's current track is its last matched track so
    far (carried over frames where it is unmatched); the association is right
    at a frame when every truth's current track is its reference track. The
    result is the time of the first frame at or after ``t_intersection`` from
    which it is right up to the end, minus ``t_intersection``: 0 if it never
    went wrong, NaN if it is wrong at the end (then
    :func:`~topotrack.tracking.metrics.association_correct` with split time
    ``t_reference`` says wrong too).

    Examples
    --------
    >>> m = np.array([[3, 4], [3, 4], [4, 3], [3, 4]])
    >>> correction_time(m, [0.0, 1.0, 2.0, 3.0], 0.5)
    2.5

    ``t_intersection`` must lie in ``(frame_times[0], frame_times[-1]]``: a frame before it
    to take the reference tracks from, a frame at or after it to judge.
    """
    t = check_increasing(frame_times, "frame_times")
    t_intersection = check_real(t_intersection, "t_intersection")
    if not t[0] < t_intersection <= t[-1]:
        raise ParameterError(
            f"t_intersection must be in (frame_times[0], frame_times[-1]] = ({float(t[0])!r}, "
            f"{float(t[-1])!r}], got {t_intersection!r}"
        )
    right = association_right(matches, frame_times, t_intersection, t_reference)
    return _correction_time(right, frame_times, t_intersection)


def association_right(matches, frame_times, t_intersection, t_reference=None):
    """Per frame, whether the association is right (see :func:`correction_time`).

    Frames before ``t_intersection`` are True. A truth never matched before
    ``t_reference`` makes every later frame wrong.

    Examples
    --------
    >>> m = np.array([[3, 4], [3, 4], [4, 3], [-1, -1]])
    >>> association_right(m, [0.0, 1.0, 2.0, 3.0], 0.5).tolist()
    [True, True, False, False]
    """
    matches = check_integer_array(matches, "matches", ndim=2, minimum=-1)
    t = check_increasing(frame_times, "frame_times")
    if t.shape != (matches.shape[0],):
        raise ValueError(f"frame_times must have shape ({matches.shape[0]},) (one time per row "
                         f"of matches {matches.shape}), got {t.shape}")  # fmt: skip
    t_intersection = check_real(t_intersection, "t_intersection")
    t_reference = t_intersection if t_reference is None else check_real(t_reference,
                                                                         "t_reference")
    if t_reference > t_intersection:
        raise ValueError(
            f"t_reference must be <= t_intersection ({t_intersection!r}), got {t_reference!r}"
        )
    right = np.ones(t.size, dtype=bool)
    after = np.flatnonzero(t >= t_intersection)
    for v in range(matches.shape[1]):
        before = np.flatnonzero((t < t_reference) & (matches[:, v] >= 0))
        if before.size == 0:
            right[after] = False
            continue
        held = matches[before[-1], v]
        current = -1
        for k in after:
            if matches[k, v] >= 0:
                current = matches[k, v]
            right[k] &= current == held
    return right


@dataclass(frozen=True, eq=False)
class TrialRun:
    """One tracker on one trial's scans.

    Attributes
    ----------
    tracker : str
    results : list of ScanResult
    p_speeder : list of dict
        Per scan, ``{track_id: P(speeder)}`` of the best hypothesis's tracks
        (0.5 for every track of a tracker without behavior term).
    metrics : TrackingMetrics
    correction_time : float
    runtime : float
        Seconds spent in the tracker.
    behavior_updates : tuple of float
        Scan times at which the behavior term updated a track of the best
        hypothesis (empty without one).
    best_tracks : list of tuple of TrackNode
        Per scan, the best hypothesis's track nodes (their ``parent`` chains
        are the tracks' histories as that hypothesis sees them).
    right : (K,) bool array
        Per scan, whether the best hypothesis at that scan is right by its own track
        histories (:func:`~topotrack.tracking.metrics.history_verdict` on the scans so far;
        True before green).
    components : list of (str, str)
        :func:`tracker_components` of the tracker.
    scans : list of Scan
        The scans, with each measurement's true origin (for inspection).
    final_hypotheses : list of (float, tuple of TrackNode)
        The tracker's hypotheses after the last scan, best first: probability and tracks
        (each node's ``time``, ``measurement`` row and ``parent`` are its history).
    verdict : HistoryVerdict
        The final best hypothesis judged on its track histories.
    p_right : float
        Probability mass of the final hypotheses that are right.
    verdicts : list of HistoryVerdict or None
        Per scan after green, the best hypothesis's verdict then (None before green).
    label_right : (K,) bool array
        Per scan, :func:`association_right` on the per-scan output ids (the secondary,
        label-based reading).
    """

    tracker: str
    results: list
    p_speeder: list
    metrics: object
    correction_time: float
    runtime: float
    behavior_updates: tuple = ()
    best_tracks: list = None
    right: np.ndarray = None
    components: list = None
    scans: list = None
    final_hypotheses: list = None
    verdict: HistoryVerdict = None
    p_right: float = float("nan")
    verdicts: list = None
    label_right: np.ndarray = None


def track_trial(trial, keep, scans, sensor, *, tracker="kinematic", max_hypotheses=10,
                update_interval=5.0, max_distance=5.0, model_path=None, models=None,
                motion=None, tracker_sensor=None, mht_options=None):
    """Run one tracker variant on a trial's scans; returns a :class:`TrialRun`.

    ``motion`` (default :func:`default_motion`), ``tracker_sensor`` (the
    sensor model the tracker assumes; default ``sensor``) and ``mht_options``
    (more keyword arguments of the tracker) are shared by every variant.
    """
    from topotrack.tracking.metrics import evaluate_tracking

    _check_trial(trial)
    n_times = len(trial.times)
    keep = np.asarray(keep)
    if keep.dtype != bool or keep.shape != (n_times,) or not keep.any():
        raise ParameterError(f"keep must be a bool mask of the trial's {n_times} truth times, "
                             f"not all False (from simulate_trial), got {keep.dtype} of shape "
                             f"{keep.shape}")  # fmt: skip
    if isinstance(scans, (str, bytes)) or not hasattr(scans, "__len__") or not len(scans):
        raise ParameterError(f"scans must be a non-empty list of Scan (from simulate_trial), "
                             f"got {type(scans).__name__}")  # fmt: skip
    truth = None
    if parse_tracker(tracker)[0] == "oracle":  # the ceiling: labels from the truth at green
        _check_trial(trial, ("behavior", "t_intersection"))
        truth = {"scans": scans, "behavior": trial.behavior, "t_switch": trial.t_intersection}
    mht = make_tracker(sensor if tracker_sensor is None else tracker_sensor, tracker=tracker,
                       max_hypotheses=max_hypotheses, update_interval=update_interval,
                       model_path=model_path, models=models, motion=motion,
                       mht_options=mht_options, truth=truth)  # fmt: skip
    terms = mht.terms
    start = time.perf_counter()
    mht.reset()
    results, p_speeder, updates, best_tracks = [], [], [], []
    for scan in scans:
        results.append(mht.step(scan))
        best = mht.hypotheses_[0].tracks
        best_tracks.append(best)
        if terms:  # the behavior term is the tracker's first (and only) term
            shown = {r.node_id: r.track_id for r in results[-1].tracks}  # output ids
            view = getattr(terms[0], "behavior_state", None)  # several windows as one
            states = [(nd, nd.term_states[0] if view is None else view(nd.term_states[0]))
                      for nd in best]
            p_speeder.append({shown[nd.track_id]: st.p_speeder for nd, st in states})
            if any(st.last_update == scan.time and nd.time == scan.time and st.updated
                   for nd, st in states):
                updates.append(float(scan.time))
        else:
            p_speeder.append({r.track_id: 0.5 for r in results[-1].tracks})
    runtime = time.perf_counter() - start
    t_ref = stop_time(trial)
    m = evaluate_tracking(
        truth_times=trial.times[keep], truth_positions=trial.positions[:, keep, :2],
        results=results, max_distance=max_distance, t_intersection=t_ref,
    )
    frame_times = [r.time for r in results]
    label_right = association_right(m.matches, frame_times, trial.t_intersection, t_ref)
    # history_verdict's verdicts, each node of the tree summarized once
    judge = HistoryJudge(scans, t_before=t_ref, t_after=trial.t_intersection,
                         n_vehicles=trial.positions.shape[0])
    verdicts = [judge.verdict(best_tracks[k], k) if r.time >= trial.t_intersection else None
                for k, r in enumerate(results)]
    right = np.array([v is None or v.right for v in verdicts])
    final = [(h.probability, h.tracks) for h in mht.hypotheses_]
    p_right = float(sum(p for p, tracks in final if judge.verdict(tracks).right))
    return TrialRun(tracker=tracker, results=results, p_speeder=p_speeder, metrics=m,
                    correction_time=_correction_time(right, frame_times, trial.t_intersection),
                    runtime=runtime, behavior_updates=tuple(updates), best_tracks=best_tracks,
                    right=right, components=tracker_components(mht), scans=list(scans),
                    final_hypotheses=final, verdict=verdicts[-1], p_right=p_right,
                    verdicts=verdicts, label_right=label_right)  # fmt: skip


def _correction_time(right, frame_times, t_intersection):
    """Seconds from green to the scan from which ``right`` holds to the end (NaN if not)."""
    t = np.asarray(frame_times, dtype=float)
    after = np.flatnonzero(t >= t_intersection)
    if after.size == 0 or not right[after[-1]]:
        return float("nan")
    wrong = np.flatnonzero(~right[after])
    if wrong.size == 0:
        return 0.0
    return float(t[after[wrong[-1] + 1]] - t_intersection)


def run_intersection_trial(
    seed, *, sigma_angle=3e-4, trackers=("kinematic", "behavior"), clutter_rate=2.0,
    detection=None, max_hypotheses=10, scenario_knobs=None, frame_rate=2.0, lead_time=25.0,
    duration_after=35.0, update_interval=5.0, max_distance=5.0, model_path=None, models=None,
):  # fmt: skip
    """One Monte Carlo trial: one truth, one set of scans, each tracker on them.

    Parameters
    ----------
    seed : int
        Non-negative; the truth and the scans come from it (see the module).
    sigma_angle : float, default=3e-4
        Angle noise, radians (300 microradians: about 1.5 m across the line
        of sight at 5 km, half the 3.2 m lane spacing).
    trackers : sequence of str, default=("kinematic", "behavior")
        Variants (see :func:`parse_tracker`).
    clutter_rate : float, default=2.0
        Mean false alarms per frame over the 1.2 km square footprint.
    detection : SpeedDetectionModel, optional
        Default :class:`~topotrack.tracking.SpeedDetectionModel` ()
        (:math:`P_D` from 0.02 stopped to 0.95 above about 4 m/s).
    max_hypotheses : int, default=10
        As in the paper.
    scenario_knobs : dict, optional
        Passed to :func:`~topotrack.simulation.intersection_scenario`.
    frame_rate : float, default=2.0
        Sensor frames per second; at most :data:`MAX_SCANS` scans per trial.
    lead_time, duration_after : float, default=25.0, 35.0
        Seconds tracked before and after the light turns green.
    update_interval : float, default=5.0
        Seconds between behavior updates of a track.
    max_distance : float, default=5.0
        Metres: a track further than this from a vehicle does not hold it
        (the lanes are 3.2 m apart).
    model_path : path-like, optional
        Behavior models file (default the shipped ``data/`` one).
    models : BehaviorModels, optional
        Already loaded models (saves reloading in loops).

    Returns
    -------
    list of dict
        One flat record per tracker: ``seed``, ``sigma_angle``, ``tracker``,
        ``correct`` (the final best hypothesis is right by its own track histories:
        :func:`~topotrack.tracking.metrics.history_verdict`), ``verdict`` (right /
        swapped / lost / other), ``correct_strict`` (right, and both tracks took only their
        vehicle's measurements all their life), ``p_right`` (the probability mass of the
        final hypotheses that are right), ``label_correct`` (the secondary, label reading:
        each vehicle's per-scan output id after green is the one it had before the stop,
        :func:`~topotrack.tracking.metrics.association_correct` at ``max_distance``),
        ``id_switches``, ``idf1``,
        ``correction_time`` (s after green until the best hypothesis stays right by its
        histories, NaN if it ends wrong), ``position_rmse``
        (m), ``runtime`` (s, the tracker only), ``n_scans``,
        ``t_intersection``, ``t_stop`` (both stopped: the reference for
        ``correct``), ``turns``, ``speeder_lane``, ``clutter_rate``,
        ``max_hypotheses``, ``frame_rate``, ``lead_time``,
        ``duration_after``, ``update_interval``, ``window`` (NaN for
        kinematic), ``features``, ``scenario_knobs`` (a repr string).
    """
    trackers = check_trackers(trackers)
    parsed = [parse_tracker(t) for t in trackers]
    if model_path is not None:
        model_path = check_path(model_path, "model_path")
    trial, keep, scans, sensor = simulate_trial(
        seed, sigma_angle=sigma_angle, clutter_rate=clutter_rate, detection=detection,
        frame_rate=frame_rate, lead_time=lead_time, duration_after=duration_after,
        scenario_knobs=scenario_knobs,
    )  # fmt: skip
    if models is None and any(p[0] in ("behavior", "oracle") for p in parsed):
        models = load_behavior_models(model_path)
    records = []
    for name, (_, features, window) in zip(trackers, parsed, strict=True):
        run = track_trial(trial, keep, scans, sensor, tracker=name,
                          max_hypotheses=max_hypotheses, update_interval=update_interval,
                          max_distance=max_distance, models=models)
        m = run.metrics
        records.append({
            "seed": int(seed), "sigma_angle": float(sigma_angle), "tracker": name,
            "correct": run.verdict.right, "verdict": run.verdict.verdict,
            "correct_strict": bool(run.verdict.strict), "p_right": run.p_right,
            "label_correct": bool(np.all(m.association_correct)),
            "id_switches": int(m.id_switches), "idf1": float(m.idf1),
            "correction_time": float(run.correction_time),
            "position_rmse": float(m.position_rmse), "runtime": float(run.runtime),
            "n_scans": len(scans), "t_intersection": float(trial.t_intersection),
            "t_stop": stop_time(trial),
            "turns": "/".join(trial.turns),
            "speeder_lane": int(trial.lanes[int(np.argmax(trial.behavior))]),
            "clutter_rate": float(clutter_rate), "max_hypotheses": int(max_hypotheses),
            "frame_rate": float(frame_rate), "lead_time": float(lead_time),
            "duration_after": float(duration_after), "update_interval": float(update_interval),
            "window": float("nan") if window is None or isinstance(window, tuple)
                      else float(window),
            "features": features or "none",
            "scenario_knobs": repr(sorted((scenario_knobs or {}).items())),
        })  # fmt: skip
    return records


def check_trackers(trackers, *, exactly=None):
    """``trackers`` as a tuple of tracker names (each one :func:`parse_tracker` reads).

    Examples
    --------
    >>> check_trackers(["kinematic", "behavior-w10"])
    ('kinematic', 'behavior-w10')
    """
    if isinstance(trackers, str):
        raise ValueError(f"trackers must be a sequence of names, got the string {trackers!r}")
    try:
        trackers = tuple(trackers)
    except TypeError as err:
        raise ParameterError(f"trackers must be a sequence of tracker names, got "
                             f"{type(trackers).__name__} {trackers!r}") from err  # fmt: skip
    if not trackers:
        raise ValueError("trackers must name at least one tracker, got ()")
    if exactly is not None and len(trackers) != exactly:
        raise ParameterError(f"trackers must name exactly {exactly} trackers (without, then with "
                             f"the behavior term), got {trackers!r}")  # fmt: skip
    for t in trackers:
        parse_tracker(t)
    return trackers


def select_case_trial(seeds, *, sigma_angle=3e-4, trackers=("kinematic", "behavior"),
                      models=None, **trial_options):
    """The case study's trial: the first seed where both trackers swap and only one recovers.

    Rule (fixed before looking at any picture), on the trackers' own track histories
    (:attr:`TrialRun.verdict`, :attr:`TrialRun.verdicts`): walking ``seeds`` in order, the
    first trial in which the first tracker's (no behavior term) final best hypothesis is
    swapped, the second's is right, and at the last scan before the second tracker's
    correction both best hypotheses are swapped (so there is a moment after the light turns
    green when both hold the swapped tracks, the paper's Fig. 24; see :func:`case_moments`).
    Returns ``(seed, trial, keep, scans, runs)`` with ``runs`` a dict tracker ->
    :class:`TrialRun`; raises ``ValueError`` if no seed qualifies.
    """
    trackers = check_trackers(trackers, exactly=2)
    if models is None:
        models = load_behavior_models()
    passes = {k: trial_options.pop(k) for k in ("clutter_rate", "detection", "frame_rate",
                                                 "lead_time", "duration_after",
                                                 "scenario_knobs") if k in trial_options}
    for seed in seeds:
        trial, keep, scans, sensor = simulate_trial(seed, sigma_angle=sigma_angle, **passes)
        runs = {name: track_trial(trial, keep, scans, sensor, tracker=name, models=models,
                                  **trial_options) for name in trackers}  # fmt: skip
        a, b = (runs[name] for name in trackers)
        if (a.verdict.verdict == "swapped" and b.verdict.right
                and _both_swapped_before_fix(trial, a, b) is not None):
            return seed, trial, keep, scans, runs
    raise ValueError(f"no seed in {list(seeds)!r} has a swap that only {trackers[1]!r} corrects")


def _both_swapped_before_fix(trial, first, second):
    """Index of the last scan before ``second``'s correction where both are swapped, or None."""
    if not np.isfinite(second.correction_time):
        return None
    times = np.array([r.time for r in first.results])
    before = np.flatnonzero(
        (times >= trial.t_intersection) & (times < trial.t_intersection + second.correction_time)
    )
    if before.size == 0:
        return None
    k = int(before[-1])
    if any(run.verdicts[k] is None or run.verdicts[k].verdict != "swapped"
           for run in (first, second)):
        return None
    return k


def case_moments(trial, runs, *, trackers=("kinematic", "behavior"), before=3.0, after=2.0):
    """The three moments the case-study figures show (the paper's Figs. 23-25), in seconds.

    ``fig23``: ``before`` seconds before the light turns green; ``fig24``: the
    last scan before the behavior tracker's correcting update, where both
    trackers hold the swapped association (the rule of :func:`select_case_trial`
    guarantees one); ``fig25``: ``after`` seconds after that update.
    """
    _check_trial(trial, ("times", "t_intersection"))
    trackers = check_trackers(trackers, exactly=2)
    check_record(runs, "runs", keys=tuple(trackers))
    before = check_real(before, "before", minimum=0.0)
    after = check_real(after, "after", minimum=0.0)
    first, second = (runs[name] for name in trackers)
    k = _both_swapped_before_fix(trial, first, second)
    if k is None:
        raise ValueError(
            "runs has no scan after green where both trackers are swapped before the correction; "
            "pick the trial with select_case_trial"
        )
    t_fix = trial.t_intersection + second.correction_time
    return {
        "fig23": trial.t_intersection - before,
        "fig24": float(first.results[k].time),
        "fig25": t_fix + after,
    }
