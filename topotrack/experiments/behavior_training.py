r"""Training the tracker's behavior classifiers on what the tracker sees, and regenerating them.

The paper: "the behavior functions considered here are computed from SRIF kinematic state
estimates. Consequently, the estimate errors need to be taken into account when performing
machine learning to determine conditional likelihood functions." So the classifiers are
trained on estimated speeds (:func:`training_speeds`): the 1000 SUMO paths of
:func:`~topotrack.datasets.load_behavior_dataset`, observed by the trials' airborne sensor
(:func:`~topotrack.experiments.scenario.make_sensor`) at the tracker's frame rate and filtered
by the tracker's own two-mode filter (:func:`training_filter`, which runs
:class:`~topotrack.tracking.filter.TwoModeFilter` with the association known), cut into
windows of the tracker's lengths. :func:`fit_behavior_models` fits one
:class:`~topotrack.behavior_model.BehaviorModel` per feature kind and window;
:func:`regenerate_behavior_models` writes them to ``data/behavior_model.npz`` with their
training parameters in the ``behavior_model`` section of ``data/manifest.json``
(``python -m topotrack behavior-model --regenerate``).
"""

from __future__ import annotations

import sys
import time

import numpy as np

from topotrack import datasets
from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_generator,
    check_instance,
    check_integer,
    check_n_jobs,
    check_positive,
    check_real,
    check_record,
    check_records,
    check_seed,
)
from topotrack.behavior_model import (
    FEATURE_KINDS,
    SMOOTHED_READING,
    BehaviorModels,
    fit_behavior_model,
)
from topotrack.experiments.scenario import (
    behavior_smoother,
    default_motion,
    default_stopped_mode,
    make_sensor,
)
from topotrack.tracking.behavior_term import track_speeds
from topotrack.tracking.contracts import MeasurementModel, MotionModel, check_part
from topotrack.tracking.filter import (
    INITIAL_SPEED_SIGMA_RANGE,
    TrackStates,
    TwoModeFilter,
    birth_information,
    covariances,
)
from topotrack.tracking.stopped import ModeStates

__all__ = [
    "DEFAULT_TRAINING",
    "REGENERATE_COMMAND",
    "INTERSECTION_EVALUATION_ROOT",
    "INTERSECTION_TRAINING_ROOT",
    "fit_behavior_models",
    "intersection_speeds",
    "intersection_training_seeds",
    "pair_evidence",
    "regenerate_behavior_models",
    "training_filter",
    "training_speeds",
    "weighted_evidence",
]

REGENERATE_COMMAND = "python -m topotrack behavior-model --regenerate"
"""The command that refits the shipped behavior models."""

DEFAULT_TRAINING = {
    "windows": [5.0, 10.0, 20.0],
    "features": list(FEATURE_KINDS),
    "sigma_angles": [5e-5, 1e-4, 2e-4, 3e-4, 4e-4, 6e-4, 8e-4, 1e-3],
    "frame_rate": 2.0,
    "burn_in": 10.0,
    "held_out_fraction": 0.3,
    "seed": 0,
    "r_v": 10,
    "r_h": 10,
    "logistic_alpha": 1e-3,
    "stopped_mode": True,
    "smoothing": True,
    "intersection_scenarios": 200,
}
"""Training parameters of the shipped models (recorded in the manifest)."""


def training_filter(xy, v_true, sensor, motion, rng, initial_speed_sigma=10.0,
                    max_iterations=5, stopped_mode=None, return_covariances=False):
    """SRIF estimates (N, K, 4) of N paths xy (N, K, 2) at the sensor's frame times from 0.

    Track start as in the MHT (back-projected first measurement, zero velocity
    with ``initial_speed_sigma``); each frame: predict, then update with the
    measurement if the car was detected (:math:`P_D` at its true speed), else
    miss it, by the tracker's own :class:`~topotrack.tracking.filter.TwoModeFilter`
    (with ``stopped_mode`` each path carries the moving and the stopped mode, as a
    confirmed track of the MHT does), so the classifiers learn from the estimates
    the tracker makes. With ``return_covariances`` also the covariances (N, K, 4, 4).

    The measurements are the sensor's (``sensor.simulate``: its noise, drawn from ``rng``);
    updates take them wrapped (``sensor.canonical``), as the tracker's scans hold them, but a
    path's first estimate is back-projected from the angles as drawn (whose azimuth may lie
    beyond the :math:`\\pm\\pi` cut, which this scene's azimuth of about :math:`\\pi` at time 0
    reaches). Both give the same ground point to the last bits; the shipped models were
    fitted so, and their SGD fits are that sensitive: starting from the wrapped angles moved
    the persistence models' coefficients by 12-40 % (in norm), and so every trial.
    """
    xy = check_array(xy, "xy", shape=(None, None, 2))
    N, K, _ = xy.shape
    if N == 0 or K == 0:
        raise ParameterError(f"xy must hold at least one path of at least one frame, got shape "
                             f"{xy.shape}")  # fmt: skip
    v_true = check_array(v_true, "v_true", shape=(N, K), minimum=0.0)
    check_part(sensor, MeasurementModel, "sensor")
    check_part(motion, MotionModel, "motion")
    check_generator(rng)
    initial_speed_sigma = check_real(initial_speed_sigma, "initial_speed_sigma",
                                     minimum=INITIAL_SPEED_SIGMA_RANGE[0],
                                     maximum=INITIAL_SPEED_SIGMA_RANGE[1])
    check_integer(max_iterations, "max_iterations", minimum=1)
    return_covariances = check_bool(return_covariances, "return_covariances")
    dt = np.full(N, 1.0 / sensor.frame_rate)
    filt = TwoModeFilter(sensor=sensor, motion=motion, stopped_mode=stopped_mode,
                         max_iterations=max_iterations, tolerance=1e-9)
    confirmed = np.ones(N, dtype=bool)
    p_stop = np.zeros(N)
    seen_time, seen_speed = np.zeros(N), np.zeros(N)  # the last detection, as a track keeps it
    modes = None  # the mode-conditioned posteriors, as a track node keeps them
    out = np.empty((N, K, 4))
    covs = np.empty((N, K, 4, 4)) if return_covariances else None
    for k in range(K):
        t = k * dt[0]
        z = sensor.simulate(xy[:, k], t, rng)  # the sensor's own noise
        detected = rng.random(N) < sensor.detection.pd(v_true[:, k])
        if k == 0:  # started from the angles as drawn (see the docstring)
            R, zz, out[:, 0] = birth_information(sensor, z, t, initial_speed_sigma)
            cov = covariances(R)
            if covs is not None:
                covs[:, 0] = cov
            continue
        states = TrackStates(R=R, z=zz, confirmed=confirmed, mean=out[:, k - 1], cov=cov,
                             p_stop=p_stop, seen_speed=seen_speed, modes=modes)
        pred = filt.predict(states, dt, since_seen=t - seen_time)
        est = filt.miss(pred)
        R, zz, out[:, k], cov, p_stop = (est.R.copy(), est.z.copy(), est.mean.copy(),
                                          est.cov.copy(), est.p_stop.copy())
        modes = None if est.modes is None else ModeStates(*(m.copy() for m in est.modes))
        sel = np.flatnonzero(detected)
        if sel.size:
            upd = filt.update(pred, sel, sensor.canonical(z[sel]), t)
            R[sel], zz[sel], out[sel, k], p_stop[sel] = upd.R, upd.z, upd.mean, upd.p_stop
            cov[sel] = covariances(upd.R)
            moving = upd.mean
            if modes is not None:
                for m, m_sel in zip(modes, upd.modes, strict=True):
                    m[sel] = m_sel
                moving = upd.modes.moving_mean
            seen_time[sel], seen_speed[sel] = t, np.hypot(moving[:, 2], moving[:, 3])
        if covs is not None:
            covs[:, k] = cov
    return (out, covs) if return_covariances else out


def _check_sampling(windows, sigma_angles, frame_rate):
    """``windows`` (list of float s), ``sigma_angles`` (array, rad) and ``frame_rate`` (Hz),
    checked: non-empty, each > 0."""
    windows = [float(w) for w in check_array(windows, "windows", ndim=1, min_size=1,
                                             minimum=0.0, open_minimum=True)]  # fmt: skip
    sigma_angles = check_array(sigma_angles, "sigma_angles", ndim=1, min_size=1, minimum=0.0,
                               open_minimum=True)  # fmt: skip
    return windows, sigma_angles, check_positive(frame_rate, "frame_rate")


def training_speeds(*, windows, sigma_angles, frame_rate=2.0, burn_in=10.0, seed=0,
                    motion=None, detection=None, data=None, stopped_mode=True, smoothing=False):
    """Estimated-speed windows of the SUMO paths as the tracker sees them.

    Each path of the behavior data set (360 s at 1 s) is cut into segments of
    ``burn_in + max(windows)`` seconds; each segment is moved so that its
    middle is at the scene centre (where the trials happen), linearly
    interpolated to ``frame_rate``, observed by the trials' airborne sensor
    (:func:`~topotrack.experiments.scenario.make_sensor`, no clutter,
    :math:`P_D` at the true speed) with an angle noise drawn from
    ``sigma_angles`` (the noise levels the tracker meets, one per segment,
    balanced), and filtered by the SRIF with ``motion`` (default the trials'
    :func:`~topotrack.experiments.scenario.default_motion`) with, if
    ``stopped_mode``, the trials' stopped mode
    (:func:`~topotrack.experiments.scenario.default_stopped_mode`), as the
    trials' tracker runs. The window of each length ends at the segment's end; with
    ``smoothing`` its speeds are read from the window smoothed as the behavior term reads it
    (:func:`~topotrack.experiments.scenario.behavior_smoother`).

    Returns
    -------
    dict
        ``speeds`` {window: (n, round(window * frame_rate) + 1) array},
        ``target`` (n,), ``path`` (n,) path index, ``sigma_angle`` (n,).
    """
    windows, sigma_angles, frame_rate = _check_sampling(windows, sigma_angles, frame_rate)
    burn_in = check_real(burn_in, "burn_in", minimum=0.0)
    check_seed(seed)
    data = datasets.load_behavior_dataset() if data is None else check_record(
        data, "data", keys=("positions", "times", "target"))
    stopped_mode = check_bool(stopped_mode, "stopped_mode")
    smoothing = check_bool(smoothing, "smoothing")
    motion = default_motion() if motion is None else motion
    stop = default_stopped_mode() if stopped_mode else None
    rng = np.random.default_rng(seed)
    times = np.asarray(data.times, dtype=float)
    seg_len = burn_in + max(windows)
    if seg_len > times[-1] - times[0] + 1e-9:
        raise ParameterError(f"burn_in + max(windows) = {seg_len:g} s must fit in a path of "
                             f"{times[-1] - times[0]:g} s, got burn_in={burn_in!r}")  # fmt: skip
    if seg_len * frame_rate > 100_000:
        raise ParameterError(f"frame_rate must be at most {100_000 / seg_len:g} frames per "
                             f"second for segments of {seg_len:g} s (100000 frames each), got "
                             f"{frame_rate!r}")  # fmt: skip
    starts = np.arange(times[0], times[-1] - seg_len + 1e-9, seg_len)
    n_frames = int(round(seg_len * frame_rate)) + 1
    local = np.arange(n_frames) / frame_rate
    pos = np.asarray(data.positions, dtype=float)[:, :, :2]
    segs, owners = [], []
    for s0 in starts:
        tt = s0 + local
        xy = np.stack([
            np.stack([np.interp(tt, times, pos[p, :, c]) for c in range(2)], axis=-1)
            for p in range(pos.shape[0])
        ])  # fmt: skip
        segs.append(xy - xy[:, n_frames // 2][:, None, :])
        owners.append(np.arange(pos.shape[0]))
    xy = np.concatenate(segs)
    path = np.concatenate(owners)
    v_true = np.linalg.norm(np.gradient(xy, local, axis=1), axis=2)
    sig = np.asarray(sigma_angles, dtype=float)[rng.permutation(len(xy)) % len(sigma_angles)]
    est = np.empty(xy.shape[:2] + (4,))
    covs = np.empty(xy.shape[:2] + (4, 4)) if smoothing else None
    for s in np.unique(sig):
        sel = np.flatnonzero(sig == s)
        sensor = make_sensor(sigma_angle=float(s), frame_rate=frame_rate, clutter_rate=0.0,
                             detection=detection)  # fmt: skip
        got = training_filter(xy[sel], v_true[sel], sensor, motion, rng, stopped_mode=stop,
                              return_covariances=smoothing)
        if smoothing:
            est[sel], covs[sel] = got
        else:
            est[sel] = got
    speeds = track_speeds(est)
    smoother = behavior_smoother(motion) if smoothing else None
    out = {}
    for w in windows:
        n = int(round(w * frame_rate)) + 1
        out[w] = (speeds[:, -n:] if smoother is None else
                  smoother.window_speeds(1.0 / frame_rate, est[:, -n:], covs[:, -n:]))
    return {"speeds": out, "target": np.asarray(data.target)[path], "path": path,
            "sigma_angle": sig}  # fmt: skip


INTERSECTION_TRAINING_ROOT = 20261215
"""Root of the training scenarios' seeds: :class:`numpy.random.SeedSequence` children of it,
as the trials draw theirs from their own seeds, so no training scenario is a trial's."""


INTERSECTION_EVALUATION_ROOT = 20261218
"""Root of the held-out scenarios that choose and judge the models (:func:`pair_evidence`):
apart from the training scenarios and from every trial."""


def intersection_training_seeds(n_scenarios, *, root=None):
    """The SUMO seeds of the training scenarios (disjoint from every trial's truth seed).

    ``root`` (default :data:`INTERSECTION_TRAINING_ROOT`) gives another disjoint family.
    """
    n_scenarios = check_integer(n_scenarios, "n_scenarios", minimum=0)
    root = INTERSECTION_TRAINING_ROOT if root is None else check_seed(root, "root",
                                                                      generator=False)
    children = np.random.SeedSequence(root).spawn(n_scenarios)
    return [int(c.generate_state(1)[0] & 0x7FFFFFFF) for c in children]


def intersection_speeds(*, n_scenarios, windows, sigma_angles, frame_rate=2.0, lead=20.0,
                        after=30.0, every=2.5, min_age=10.0, seed=0, motion=None,
                        detection=None, stopped_mode=True, smoothing=False, n_jobs=1,
                        root=None, scenario_knobs=None):
    """Speed windows of both vehicles of intersection scenarios, as the tracker estimates them.

    The domain that decides a trial: the approach, the stop at the red light, the launch at
    green and the exits. Each of ``n_scenarios``
    :func:`~topotrack.simulation.intersection_scenario` runs (seeds
    :func:`intersection_training_seeds`, or the children of ``root`` for held-out scenarios,
    e.g. :data:`INTERSECTION_EVALUATION_ROOT`) is cut from ``lead`` s before green to ``after`` s
    after it (shorter runs are dropped), sampled at ``frame_rate``, observed by the trials'
    sensor at one angle noise of ``sigma_angles`` (balanced over scenarios) and filtered by
    :func:`training_filter` (optionally smoothed per window as the behavior term reads it).
    Windows end every ``every`` seconds once the track is ``min_age`` s old, so each vehicle
    gives many windows around the stop and the launch. ``scenario_knobs`` (e.g.
    ``{"approach_length": 1000.0}``) go to every scenario run.

    Returns
    -------
    dict
        ``speeds`` {window: (n, round(window * frame_rate) + 1)}, ``target`` (n,),
        ``path`` (n,) vehicle index (two per scenario, ``2 i`` and ``2 i + 1``),
        ``sigma_angle`` (n,), ``end`` (n,) the window's end in seconds after green.
    """
    from joblib import Parallel, delayed

    from topotrack.simulation import intersection_scenario

    n_scenarios = check_integer(n_scenarios, "n_scenarios", minimum=1)
    windows, sigma_angles, frame_rate = _check_sampling(windows, sigma_angles, frame_rate)
    lead = check_real(lead, "lead", minimum=0.0)
    after = check_real(after, "after", minimum=0.0)
    every = check_positive(every, "every")
    if round(every * frame_rate) < 1:
        raise ParameterError(f"every must round to at least one frame (1 / frame_rate = "
                             f"{1.0 / frame_rate:g} s), got {every!r}")  # fmt: skip
    min_age = check_real(min_age, "min_age", minimum=0.0)
    check_seed(seed)
    check_n_jobs(n_jobs)
    stopped_mode = check_bool(stopped_mode, "stopped_mode")
    smoothing = check_bool(smoothing, "smoothing")
    n_frames = int(round((lead + after) * frame_rate)) + 1
    if n_frames > 100_000:
        raise ParameterError(
            f"frame_rate must be at most {100_000 / (lead + after):g} frames per second for "
            f"lead + after = {lead + after:g} s (100000 frames per vehicle), got {frame_rate!r}"
        )
    n_max = int(round(max(windows) * frame_rate)) + 1
    if max(int(round(min_age * frame_rate)), n_max - 1) >= n_frames:
        raise ParameterError(
            f"min_age and windows must leave a window end within lead + after = "
            f"{lead + after:g} s, got min_age={min_age!r}, longest window {max(windows)!r} s"
        )
    motion = default_motion() if motion is None else motion
    stop = default_stopped_mode() if stopped_mode else None
    knobs = check_record({} if scenario_knobs is None else scenario_knobs, "scenario_knobs")
    seeds = intersection_training_seeds(n_scenarios, root=root)
    trials = Parallel(n_jobs=n_jobs)(delayed(intersection_scenario)(s, **knobs) for s in seeds)
    span = (n_frames - 1) / frame_rate
    if not any(tr.t_intersection - lead >= tr.times[0] and
               tr.t_intersection - lead + span <= tr.times[-1] for tr in trials):
        raise ParameterError(
            f"lead and after must fit in a scenario run (lead + after = {lead + after:g} s; "
            f"the longest of the {len(trials)} runs is "
            f"{max(tr.times[-1] - tr.times[0] for tr in trials):g} s), got lead={lead!r}, "
            f"after={after!r}"
        )
    local = np.arange(n_frames) / frame_rate
    xy, target = [], []
    for trial in trials:
        tt = trial.t_intersection - lead + local
        if tt[0] < trial.times[0] or tt[-1] > trial.times[-1]:
            continue
        for v in range(trial.positions.shape[0]):
            xy.append(np.column_stack([np.interp(tt, trial.times, trial.positions[v, :, c])
                                       for c in range(2)]))
            target.append(int(trial.behavior[v]))
    xy, target = np.stack(xy), np.asarray(target)
    rng = np.random.default_rng(seed)
    v_true = np.linalg.norm(np.gradient(xy, local, axis=1), axis=2)
    per_pair = rng.permutation(len(xy) // 2) % len(sigma_angles)
    sig = np.asarray(sigma_angles, dtype=float)[np.repeat(per_pair, 2)]
    est = np.empty(xy.shape[:2] + (4,))
    covs = np.empty(xy.shape[:2] + (4, 4))
    for s_ in np.unique(sig):
        sel = np.flatnonzero(sig == s_)
        sensor = make_sensor(sigma_angle=float(s_), frame_rate=frame_rate, clutter_rate=0.0,
                             detection=detection)
        est[sel], covs[sel] = training_filter(xy[sel], v_true[sel], sensor, motion, rng,
                                              stopped_mode=stop, return_covariances=True)
    smoother = behavior_smoother(motion) if smoothing else None
    # windows end every `every` s once the track is `min_age` s old and the longest window
    # fits, the same ends for every length (rows line up across lengths: end-major order)
    first = max(int(round(min_age * frame_rate)), n_max - 1)
    keep_ends = list(range(first, n_frames, int(round(every * frame_rate))))
    out = {}
    for w in windows:
        n = int(round(w * frame_rate)) + 1
        m = np.concatenate([est[:, e - n + 1:e + 1] for e in keep_ends])
        P = np.concatenate([covs[:, e - n + 1:e + 1] for e in keep_ends])
        out[w] = track_speeds(m) if smoother is None else smoother.window_speeds(
            1.0 / frame_rate, m, P)
    vehicles = np.arange(len(xy))
    end = np.repeat(local[keep_ends] - lead, len(xy))
    return {"speeds": out, "target": np.tile(target, len(keep_ends)),
            "path": np.tile(vehicles, len(keep_ends)), "sigma_angle": np.tile(sig, len(keep_ends)),
            "end": end}


def pair_evidence(models, *, n_scenarios=90, sigma_angles=(1e-4, 3e-4, 6e-4),
                  update_interval=5.0, after=30.0, root=INTERSECTION_EVALUATION_ROOT, seed=1,
                  n_jobs=1, lead=20.0, scenario_knobs=None, keys=None, per_scenario=False):
    r"""What each model gives the tracker, on held-out intersection scenarios.

    The scenarios (``n_scenarios``, seeds from ``root``: neither training scenarios nor
    trials) are estimated as in training (:func:`intersection_speeds`, the shipped models'
    smoothing; each pair of vehicles at one angle noise of ``sigma_angles``, balanced). Per
    model and angle noise:

    * ``accuracy`` and ``log_loss`` (nats, tempered posterior) of the windows one by one;
    * the **right-versus-swapped evidence** of each scenario: the behavior term's windows
      after green (ending every ``update_interval`` s up to ``after`` s), scored under the
      true labels against the swapped ones,
      :math:`\sum_e \pm\,(d_A(e) - d_B(e))` with :math:`d = \tau(\log p(x \mid
      \text{speeder}) - \log p(x \mid \text{normal}))` and the sign of "A is the speeder":
      the nats a tracker that knew which car was which before the stop would get for the
      right pairing over the swapped one. Its median and quartiles, and the fraction of
      scenarios in which it favours the right pairing (``positive``);
    * the same as the behavior term sees it (``learned_*``), which must learn the labels
      from the track's own past: each track's behavior log-likelihood
      :math:`\log \sum_b \tfrac12 \prod_e p(x_e \mid b)^{c}` (the tempered windows, each
      discounted by :math:`c = \min(1, \Delta_u / w)` as
      :class:`~topotrack.tracking.behavior_term.BehaviorTerm` does) over the windows ending
      every ``update_interval`` s up to green (the approach and the wait, from 20 s before
      green as the window length allows) and the windows after it, right pairing minus
      swapped one (each track keeps its windows before green and takes the other car's
      after).

    ``lead`` (seconds before green the scenarios are cut from, default 20: the learned
    evidence's windows end from ``lead`` s before green on, as the window length allows) and
    ``scenario_knobs`` (e.g. a longer ``approach_length``, so that the cars are on the road
    ``lead`` s before green) go to :func:`intersection_speeds`; ``keys`` (default every
    model) names the models to score, e.g. ``["persistence_w10"]``. With ``per_scenario``
    each row also holds its scenarios' values: ``scenarios`` (the scenario indices),
    ``evidence_values`` and ``learned_values`` (lists of nats, in that order), which
    :func:`weighted_evidence` combines over models.

    Returns a list of dict rows (model, features, window, sigma_angle, n_scenarios,
    n_windows, accuracy, log_loss, evidence_median, evidence_q25, evidence_q75, positive,
    learned_median, learned_q25, learned_q75, learned_positive).
    """
    check_instance(models, "models", BehaviorModels,
                   "a BehaviorModels (e.g. datasets.load_behavior_models())")
    update_interval = check_positive(update_interval, "update_interval")
    after = check_positive(after, "after")
    if update_interval > after:
        raise ParameterError(f"update_interval must be at most after = {after:g} s (a window "
                             f"must end after green to be scored), got {update_interval!r}")
    if keys is None:
        keys = sorted(models.models)
    elif (isinstance(keys, (str, bytes)) or not hasattr(keys, "__iter__")
          or not (keys := list(keys)) or not all(k in models.models for k in keys)):
        raise ParameterError(f"keys must name models of models ({sorted(models.models)}), "
                             f"got {keys!r}")
    keys = sorted(keys)
    by_window = {}
    for w in sorted({models.models[k].window for k in keys}):
        # windows as early as their length allows: the approach is the tracker's only
        # source of each car's label before the stop
        by_window[w] = intersection_speeds(
            n_scenarios=n_scenarios, windows=[w], sigma_angles=list(sigma_angles), after=after,
            min_age=w, seed=seed, stopped_mode=models.params.get("stopped_mode", True),
            smoothing=models.params.get("smoothing", False), n_jobs=n_jobs, root=root,
            lead=lead, scenario_knobs=scenario_knobs)
    rows = []
    for key in keys:
        m = models.models[key]
        data = by_window[m.window]
        y, path, sig, end = data["target"], data["path"], data["sigma_angle"], data["end"]
        n_pairs = int(path.max()) // 2 + 1
        on_grid = np.isclose(np.mod(end + 1e-9, update_interval), 0.0, atol=1e-6)
        decides, before = on_grid & (end > 0), on_grid & (end <= 0)
        ll = m.tempered_log_likelihood(data["speeds"][m.window])
        d = ll[:, 1] - ll[:, 0]
        post = np.exp(ll - np.logaddexp(ll[:, :1], ll[:, 1:]))
        c = min(1.0, update_interval / m.window)

        def track_ll(pre, post_, ll=ll, c=c):  # log sum_b 1/2 prod_e p(x_e | b)^c
            tot = c * (ll[pre].sum(axis=0) + ll[post_].sum(axis=0))
            return float(np.logaddexp(tot[0], tot[1]) - np.log(2.0))

        for s_ in sigma_angles:
            at = np.isclose(sig, s_)
            ok = (d[at] > 0) == (y[at] == 1)
            loss = -np.mean(np.log(post[at, 1][y[at] == 1]).tolist()
                            + np.log(post[at, 0][y[at] == 0]).tolist())
            ev, learned, scenarios = [], [], []
            for i in range(n_pairs):
                a, b = 2 * i, 2 * i + 1
                sel = at & decides
                da, db = d[sel & (path == a)], d[sel & (path == b)]
                ya, yb = y[path == a], y[path == b]
                if not len(da) or ya[0] == yb[0]:
                    continue  # another noise level, or not one speeder and one normal driver
                ev.append((da.sum() - db.sum()) * (1.0 if ya[0] == 1 else -1.0))
                pa, pb = [np.flatnonzero(at & (path == v) & before) for v in (a, b)]
                qa, qb = [np.flatnonzero(sel & (path == v)) for v in (a, b)]
                learned.append(track_ll(pa, qa) + track_ll(pb, qb)
                               - track_ll(pa, qb) - track_ll(pb, qa))
                scenarios.append(i)
            row = {"model": key, "features": m.features, "window": m.window,
                   "sigma_angle": float(s_), "n_scenarios": len(ev), "n_windows": int(at.sum()),
                   "accuracy": float(ok.mean()), "log_loss": float(loss)}
            row.update(_evidence_summary(ev, learned))
            if per_scenario:
                row.update({"scenarios": scenarios, "evidence_values": [float(x) for x in ev],
                            "learned_values": [float(x) for x in learned]})
            rows.append(row)
    return rows


def _evidence_summary(ev, learned):
    """Median, quartiles and fraction positive of the known and learned evidence."""
    row = {}
    for name, values in (("evidence", ev), ("learned", learned)):
        v = np.asarray(values, dtype=float)
        q25, med, q75 = np.percentile(v, [25, 50, 75]) if v.size else (np.nan,) * 3
        row.update({f"{name}_median": float(med), f"{name}_q25": float(q25),
                    f"{name}_q75": float(q75)})
        row["positive" if name == "evidence" else "learned_positive"] = (
            float(np.mean(v > 0)) if v.size else np.nan)
    return row


def weighted_evidence(rows, *, weights=None, model="multi"):
    r"""The evidence of models combined as a tempered product of experts, per scenario.

    ``rows`` are :func:`pair_evidence` rows with ``per_scenario=True`` of one angle noise
    (one row per model, e.g. the 5, 10 and 20 s persistence models). A tracker whose
    behavior score is :math:`\sum_k w_k \Delta L_k`
    (:class:`~topotrack.tracking.BehaviorExperts`, each model's term keeping its own
    posterior) accumulates, per track and so per pairing, the weighted sum of what each
    model's term accumulates alone; its right-versus-swapped evidence in a scenario is
    therefore :math:`\sum_k w_k E_k` of the models' evidences :math:`E_k` there, learned
    and known alike (each as :func:`pair_evidence` counts it). Over the scenarios every
    row holds, returns one row: ``model``, ``sigma_angle``, ``n_scenarios`` and the
    medians, quartiles and fractions positive of :func:`pair_evidence`.

    ``weights`` (one per row, > 0) default ``1 / len(rows)`` each.

    Examples
    --------
    >>> rows = [{"sigma_angle": 1e-4, "scenarios": [0, 1, 2], "evidence_values": [3.0, 1.0, 2.0],
    ...          "learned_values": [1.0, -1.0, 0.5]},
    ...         {"sigma_angle": 1e-4, "scenarios": [0, 2], "evidence_values": [6.0, 0.0],
    ...          "learned_values": [0.0, 0.5]}]
    >>> r = weighted_evidence(rows)
    >>> r["n_scenarios"], r["evidence_median"], r["learned_median"], r["learned_positive"]
    (2, 2.75, 0.5, 1.0)
    """
    rows = check_records(rows, "rows", min_size=1,
                         keys=("sigma_angle", "scenarios", "evidence_values", "learned_values"))
    sigmas = {float(r["sigma_angle"]) for r in rows}
    if len(sigmas) != 1:
        raise ParameterError(f"rows must be of one sigma_angle, got {sorted(sigmas)!r}")
    if weights is None:
        weights = np.full(len(rows), 1.0 / len(rows))
    weights = check_array(weights, "weights", shape=(len(rows),), minimum=0.0,
                          open_minimum=True)
    common = sorted(set.intersection(*(set(r["scenarios"]) for r in rows)))
    ev, learned = np.zeros(len(common)), np.zeros(len(common))
    for w, r in zip(weights.tolist(), rows, strict=True):
        at = {s: j for j, s in enumerate(r["scenarios"])}
        pick = [at[s] for s in common]
        ev += w * np.asarray(r["evidence_values"], dtype=float)[pick]
        learned += w * np.asarray(r["learned_values"], dtype=float)[pick]
    return {"model": model, "sigma_angle": sigmas.pop(), "n_scenarios": len(common),
            **_evidence_summary(ev, learned)}


def fit_behavior_models(*, progress=False, data=None, n_jobs=1, **params):
    """Fit every (features, window) model of the training parameters (see DEFAULT_TRAINING).

    The windows: the city paths' (:func:`training_speeds`) and, with
    ``intersection_scenarios`` > 0, many per vehicle of that many intersection scenarios
    (:func:`intersection_speeds`, seeds disjoint from the trials'). Held-out rows are whole
    paths (``held_out_fraction`` of each class), so the temperature and the metrics come
    from paths the classifier never saw. ``n_jobs`` runs the SUMO scenarios in parallel
    (the result does not depend on it).
    """
    p = {**DEFAULT_TRAINING, **params}
    unknown = set(params) - set(DEFAULT_TRAINING)
    if unknown:
        raise ValueError(f"unknown training parameters {sorted(unknown)}; "
                         f"known: {sorted(DEFAULT_TRAINING)}")  # fmt: skip
    check_seed(p["seed"], "seed", generator=False)  # the manifest records it
    n_jobs = check_n_jobs(n_jobs)
    start = time.perf_counter()
    tr = training_speeds(windows=p["windows"], sigma_angles=p["sigma_angles"],
                         frame_rate=p["frame_rate"], burn_in=p["burn_in"], seed=p["seed"],
                         data=data, stopped_mode=p["stopped_mode"],
                         smoothing=p["smoothing"])  # fmt: skip
    if p["intersection_scenarios"]:
        more = intersection_speeds(n_scenarios=p["intersection_scenarios"], windows=p["windows"],
                                   sigma_angles=p["sigma_angles"], frame_rate=p["frame_rate"],
                                   seed=p["seed"], stopped_mode=p["stopped_mode"],
                                   smoothing=p["smoothing"], n_jobs=n_jobs)
        offset = int(tr["path"].max()) + 1  # the scenario vehicles are paths of their own
        tr = {"speeds": {w: np.concatenate([tr["speeds"][w], more["speeds"][w]])
                         for w in tr["speeds"]},
              "target": np.concatenate([tr["target"], more["target"]]),
              "path": np.concatenate([tr["path"], more["path"] + offset]),
              "sigma_angle": np.concatenate([tr["sigma_angle"], more["sigma_angle"]])}
    rng = np.random.default_rng(p["seed"])
    n_paths = int(tr["path"].max()) + 1
    target_of_path = np.zeros(n_paths, dtype=int)
    target_of_path[tr["path"]] = tr["target"]
    held_paths = np.zeros(n_paths, dtype=bool)
    for c in (0, 1):
        idx = np.flatnonzero(target_of_path == c)
        k = int(round(p["held_out_fraction"] * idx.size))
        held_paths[rng.permutation(idx)[:k]] = True
    train = ~held_paths[tr["path"]]
    models = []
    for features in p["features"]:
        for w in p["windows"]:
            m = fit_behavior_model(tr["speeds"][float(w)], tr["target"], train,
                                   features=features, window=w, frame_rate=p["frame_rate"],
                                   seed=p["seed"], r_v=p["r_v"], r_h=p["r_h"],
                                   logistic_alpha=p["logistic_alpha"],
                                   reading=SMOOTHED_READING if p["smoothing"] else None)
            models.append(m)
            if progress:
                print(f"{m.key}: held-out accuracy {m.metrics['held_out_accuracy']:.3f}, "
                      f"log-loss {m.metrics['held_out_log_loss_raw']:.3f} -> "
                      f"{m.metrics['held_out_log_loss_tempered']:.3f} nats at temperature "
                      f"{m.temperature:.3f}", file=sys.stderr)  # fmt: skip
    if progress:
        print(f"fitted in {time.perf_counter() - start:.1f} s", file=sys.stderr)
    return BehaviorModels(models, p)


def regenerate_behavior_models(data_dir=None, *, progress=False, n_jobs=1, **params):
    """Fit the models, write ``<data_dir>/behavior_model.npz`` and its manifest section.

    Returns the :class:`BehaviorModels`.
    """
    models = fit_behavior_models(progress=progress, n_jobs=n_jobs, **params)
    folder = datasets.data_folder(data_dir)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / datasets.BEHAVIOR_MODEL_FILE
    datasets.write_npz(path, models.to_arrays())
    command = REGENERATE_COMMAND + ("" if data_dir is None else f" --output {data_dir}")
    section = {
        "file": datasets.BEHAVIOR_MODEL_FILE, "sha256": datasets.file_sha256(path),
        "bytes": path.stat().st_size,
        "command": command, "parameters": models.params,
        "models": {k: {"temperature": m.temperature, **m.metrics}
                   for k, m in sorted(models.models.items())},
        "description": "behavior classifiers on tracker-estimated speed windows "
                       "(topotrack.experiments.behavior_training)",
    }  # fmt: skip
    datasets.update_manifest_section(datasets.BEHAVIOR_MODEL_KEY, section, folder)
    return models
