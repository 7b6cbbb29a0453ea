"""Fuzz of the public API: every name in every module's ``__all__``, called with bad input.

Run ``PYTHONPATH=. python benchmarks/fuzz_api.py [--call-timeout 5] [--budget 20] [--show K]
[--modules M,...]``
from the repository root (``PYTHONPATH`` picks the checkout to measure: point it at another
worktree to measure that one).

How it works:

1. Every public module of ``topotrack`` (not ``__main__``, not ``_private``) is imported
   and every name of its ``__all__`` that it defines itself is taken: functions, classes
   (their constructor) and the public methods of an instance of each class that can be
   built.
2. A **valid call** is made first, from example arguments chosen by parameter name
   (:func:`examples`: ``times`` a 1-D increasing array, ``diagram`` an (n, 2) array, ``seed``
   0...) and each parameter's default; where a name means something else in one function
   (``X`` is diagrams for a binner, signals for :class:`SublevelDiagrams`) or has no
   generic example (a fitted binner, a trial, a tracker), :data:`CALLS` gives that callable
   its own arguments, built once from small real runs of the pipeline (:class:`Fixtures`:
   twelve SUMO paths, their diagrams and models, one short intersection trial tracked...),
   and :data:`INSTANCES` the (fitted) instance whose methods are called. A name whose valid
   call fails, whose example cannot be built, or that takes longer than ``--call-timeout``
   seconds (:data:`SLOW` for the ones that run SUMO) is *not reached*: counted apart and
   listed at the end with the reason (this is how a name that is new, or whose example no
   longer fits after a change of the API, shows up: the run goes on). A valid call has at
   least :data:`VALID_TIMEOUT` seconds (the first call of a compiled path compiles it). The
   tracker's examples are the products of one real scan done part by part
   (:func:`_last_scan`), its sensors' ground states (:func:`_tracker_calls`).
   A name in :data:`UNCHECKED` (the tracker's inner per-scan calls, which run unchecked on
   the arrays it made, and the plain records its steps build and read) gets its valid call
   only: it counts as reached and ``unchecked``, and is listed with the reason.
3. Each parameter is then replaced, one at a time, by **bad values** derived from its
   valid value (:func:`mutations`): for a number NaN, +inf, -1, 0, 2.5 where an integer
   was, 1e300, the number as a string, a bool; for an array the array with a NaN, with an
   inf, empty, with an extra axis, reversed (if increasing), as strings, as bools, as
   objects; for a bool the string ``"no"`` and 1; for a string an integer and ``""``.
   A mutation equal to the valid value, to the parameter's default (valid by definition:
   ``grid=None`` is a function's default grid) or to a value :data:`KNOWN_VALID` for that
   name (``n_jobs=-1``, every core) is skipped.
4. Each bad call is classified:

   ``clear``      a ``ValueError``/``TypeError`` whose message names the parameter;
   ``vague``      an exception raised in topotrack code that does not name it;
   ``internal``   an ``IndexError``, ``KeyError``, ``ZeroDivisionError``, ``AttributeError``,
                  ``UnboundLocalError``, ``AssertionError`` or ``RecursionError`` (a traceback
                  type, wherever raised);
   ``numpy``      an error raised inside NumPy, SciPy, scikit-learn... that does not name it;
   ``nan``        no error, and the result holds NaN or inf where the valid call's did not
                  (unless :data:`VALID_INF` says why that inf is right, and there is no NaN:
                  then ``accepted``);
   ``accepted``   no error otherwise (the bad value was taken: a silent coercion, or a value
                  that is in fact valid there, e.g. -1 for ``n_jobs``);
   ``hang``       no answer within ``--call-timeout`` seconds (SIGALRM), twice (the first
                  call of a compiled path includes its compilation).

Per function at most ``--budget`` seconds are spent; calls left over are counted as
``skipped``. Side effects are confined: the script runs in a temporary working folder, every
example path points into it, and it leaves out the names that write into the repository,
run notebooks or fit the shipped models for an hour (:data:`LEFT_OUT`, with the reason).
The counts by module go to stdout, then the ``--show`` first non-clear outcomes of each kind
and every name not reached. ``--modules`` restricts the run to some modules (prefixes,
comma-separated, e.g. ``--modules plotting,experiments.windows``).
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import importlib
import inspect
import io
import math
import os
import pkgutil
import signal
import sys
import tempfile
import time
import traceback
import warnings
from pathlib import Path

import numpy as np

KINDS = ("clear", "vague", "internal", "numpy", "nan", "accepted", "hang")
INTERNAL = (IndexError, KeyError, ZeroDivisionError, AttributeError, UnboundLocalError,
            AssertionError, RecursionError)  # fmt: skip

LEFT_OUT = {
    # write into the repository (data/, figures/, notebooks/, REPRODUCTION.md) or run notebooks
    "topotrack.reproduce": {"reproduce": "runs every notebook", "refresh_outputs":
                            "rewrites a committed notebook", "run_notebook": "runs a notebook",
                            "NotebookFailed": "an exception type",
                            "MissingFigures": "an exception type"},
    "topotrack.datasets": {"update_manifest_section": "writes data/manifest.json",
                           "write_behavior_dataset": "writes data/",
                           "regenerate_behavior_dataset": "writes data/",
                           "ChecksumError": "an exception type"},
    "topotrack.report": {"write_reproduction_report": "writes REPRODUCTION.md"},
    "topotrack.experiments.sweep": {"CacheWarning": "a warning type"},
    "topotrack.experiments.behavior_training": {
        "fit_behavior_models": "fits the shipped models (an hour)",
        "regenerate_behavior_models": "fits the shipped models and writes data/",
        "main": "the command line"},
    "topotrack.tracking.scoring.MultiRateTerm": {
        "evaluate": "abstract: a subclass implements it (the base raises NotImplementedError)"},
}
"""Names not called, with the reason (tests/test_bad_input.py covers their checks); a
class's methods are keyed by the class's full name."""

_RECORD = ("record: holds what it is given (a product of the tracker's own steps, which build "
           "and read it); {}")
_INNER = ("inner: the tracker calls it {} with its own arrays, unchecked (checked at the "
          "tracker's boundary: MultipleHypothesisTracker.step checks each scan as it enters, the "
          "constructors check their parts)")
_PER_SCAN = _INNER.format("every scan")
_PLAIN_RECORD = "record: holds what it is given (the product of a public function); {}"
_PER_CHILD = _INNER.format("for every child of every scan (scoring.score_children)")
UNCHECKED = {
    **{f"tracking.{name}": _RECORD.format(why) for name, why in {
        "association.ChildHypothesis": "Association.children builds it, "
                                       "TrackManagement.select reads it",
        "association.Expanded": "MultipleHypothesisTracker.step builds it, Association.children "
                                "reads it",
        "behavior_term.BehaviorState": "the behavior term's per-track state, built and read by "
                                       "BehaviorTerm",
        "expansion.Child": "expansion.expand builds it, the score terms and track management "
                           "read it",
        "filter.Estimate": "TwoModeFilter.update and miss build it",
        "filter.Prediction": "TwoModeFilter.predict builds it, gate, update and miss read it",
        "filter.ScanStep": "TwoModeFilter.step builds it, expansion.expand reads it",
        "filter.StoppedPrediction": "TwoModeFilter.predict builds it",
        "filter.TrackStates": "expansion.track_states (and the behavior training, from its "
                              "checked paths) build it, the filter reads it",
        "hypotheses.Hypothesis": "TrackManagement.select builds it",
        "hypotheses.NodeBlock": "the filter's pass builds one per scan",
        "hypotheses.ScanResult": "hypotheses.report builds it; evaluate_tracking and "
                                 "track_frames, which read it, check it",
        "hypotheses.TrackReport": "hypotheses.report builds it; evaluate_tracking and "
                                  "track_frames, which read it, check it",
        "hypotheses.TrackNode": "track management builds them; the functions that read a "
                                "node (history_moments, track_history, ...) check it",
        "labels.LabelState": "OutputLabels.assign builds and reads it",
        "measurements.Scan": "simulate_scans builds them; MultipleHypothesisTracker.step checks "
                             "each scan as it enters",
        "metrics.HistoryVerdict": "history_verdict and HistoryJudge build it",
        "metrics.TrackingMetrics": "evaluate_tracking builds it",
        "stopped.ModeStates": "the filter builds it",
        "srif.InformationState": "from_moments and the SRIF steps build it; predict, update "
                                 "and update_nonlinear check the state they are given",
        "srif.InformationState.with_moments": "the caller vouches that the moments belong to "
                                              "the pair (the tracker's nodes)",
        "synthetic.Truth": "crossing_truth and stop_and_go_truth build it",
    }.items()},
    **{name: _PLAIN_RECORD.format(why) for name, why in {
        "tracking.stonesoup.ConvertedScans": "scans_from_detections builds it; run_peer, "
                                             "nodes_from_tracks and tracks_from_* read it",
        "tracking.stonesoup.HistoryNode": "nodes_from_tracks builds it; history_verdict reads "
                                          "it",
        "tracking.stonesoup.StoneSoupMetrics": "stonesoup_metrics builds it",
        "tracking.stonesoup_behavior.TrackBehavior": "BehaviorHypothesiser builds and reads it "
                                                     "(its per-track state)",
        "experiments.stonesoup_peers.PeerRun": "run_peer builds it",
        "experiments.stonesoup_scenario.ScenarioRun": "scenario_trial builds it; "
                                                      "plot_scenario_tracks reads it",
    }.items()},
    **dict.fromkeys([f"tracking.stonesoup_behavior.BehaviorHypothesiser.{m}" for m in (
        "hypothesise", "track_behavior", "stored_behavior")],
        "inner: Stone Soup's tracker (its data associator) calls it for every track of every "
        "scan with its own tracks and detections, unchecked (the wrapper's parts are checked "
        "when it is built)"),
    "tracking.stonesoup.ElevationBearingSensor.residual": _INNER.format(
        "(its filter, in the NumPy path) for every (track, measurement) pair of every scan"),
    "experiments.stability.NoisyCopy": (
        "record: holds what it is given (a NamedTuple of noisy_copy's results); noisy_copy "
        "builds it, plotting.persistence.noise_figure, which reads it, checks it"),
    **dict.fromkeys([f"tracking.filter.TwoModeFilter.{m}" for m in (
        "births", "gate", "miss", "predict", "step", "update")] + [
        "tracking.filter.birth_information", "tracking.filter.covariances",
        "tracking.filter.information_from_moments", "tracking.filter.miss_posterior",
        "tracking.expansion.expand", "tracking.expansion.track_states",
        "tracking.association.Association.children", "tracking.hypotheses.best_tracks",
        "tracking.hypotheses.report", "tracking.hypotheses.TrackNode.child_of",
        "tracking.labels.OutputLabels.assign", "tracking.labels.OutputLabels.detections",
        "tracking.smoother.smooth_node_windows", "tracking.stopped.ModeStates.take",
        "tracking.behavior_term.WindowSmoother.node_speeds", "tracking.scoring.score_children",
        *(f"tracking.management.TrackManagement.{m}" for m in (
            "alive", "births", "equivalent", "select", "successors")),
    ], _PER_SCAN),
    **dict.fromkeys([f"tracking.{term}.{m}" for term in (
        "behavior_term.BehaviorTerm", "scoring.TypeTerm", "scoring.MultiRateTerm",
        "scoring.WeightedTerms", "behavior_term.BehaviorExperts")
        for m in ("birth", "miss", "update", "score_children", "same_state")], _PER_CHILD),
    **dict.fromkeys([f"experiments.oracle.OracleBehaviorTerm.{m}"
                     for m in ("birth", "miss", "update", "score_children", "same_state")],
                    _PER_CHILD),
    **dict.fromkeys([f"tracking.scoring.ScoreTerm.{m}" for m in (
        "birth", "miss", "update", "score_children", "same_state")],
        "an interface's default: contributes 0 and keeps the state, reading none of its "
        "arguments (the tracker calls it for every child of every scan)"),
    **dict.fromkeys([f"tracking.{s}.residual" for s in (
        "sensor.AirborneEOSensor", "planar.CartesianSensor", "planar.RangeBearingSensor")],
        _INNER.format("(its filter, in the NumPy path) for every (track, measurement) pair "
                      "of every scan")),
    **dict.fromkeys([f"tracking.{s}.compiled_model" for s in (
        "sensor.AirborneEOSensor", "planar.CartesianSensor", "planar.RangeBearingSensor")],
        _INNER.format("(its filter's compiled pass) at every scan's time")),
    "tracking.srif.predict_batch_factored": _INNER.format(
        "(its filter, in the NumPy path) for every time step of every scan, with the factors "
        "srif.predict_factors made and checked; it checks its stack R, z"),
    **dict.fromkeys(["tracking.sensor.PlanarTerrain.height",
                     "tracking.sensor.PlanarTerrain.gradient",
                     "tracking.stopped.StoppedMode.predict"],
                    _INNER.format("(its sensor or filter, in the NumPy path) for every point "
                                  "or track of every scan, after the sensor's public methods "
                                  "checked the points")),
}
"""Names whose valid call is made (so they are reached, and a change of their API shows) but
whose bad calls are not, each with the reason: the plain records the tracker's steps build and
read, and the tracker's inner per-scan calls, which run unchecked on the arrays it made (the
design: arguments are checked once, where they enter). Counted as ``unchecked`` and listed."""

PROTOCOL = ("a contract (typing.Protocol): not instantiable; tracking.contracts.check_part, "
            "which checks a part against it, is fuzzed")

SLOW = {  # seconds for the valid call and each bad one: these run SUMO or a tracker
    label: 120.0 for label in (
        "experiments.ablation.run_ablation", "experiments.association_study.clutter_sweep",
        "experiments.association_study.detection_sweep",
        "experiments.association_study.noise_sweep",
        "experiments.behavior_training.pair_evidence",
        "experiments.behavior_training.training_speeds",
        "experiments.classifier_study.tracked_condition",
        "experiments.intersection_trial.track_trial", "experiments.sweep.monte_carlo",
        "experiments.windows.window_length_grid", "simulation.network.build_grid_network",
        "simulation.run.generate_behavior_dataset", "plotting.tracking.plot_block_diagram",
        "experiments.stonesoup_scenario.scenario_trial",
        "experiments.stonesoup_scenario.scenario_detections",
        "experiments.stonesoup_peers.run_peer",
        "experiments.observation_time.observation_trial",
        "experiments.observation_time.observation_sweep",
        "experiments.observation_time.observation_evidence",
    )
}


VALID_TIMEOUT = 60.0
"""Seconds for each valid call at least (the first call of a compiled path compiles it)."""

KNOWN_VALID = {"n_jobs": (-1,)}
"""Values a mutation may produce that are valid for every parameter of that name (joblib's
``n_jobs=-1`` is every core: on a loaded machine its workers take longer to start than the
call timeout, which read as a hang)."""


_ESSENTIAL = ("the mutation puts +inf in the last death (a finite birth): an essential point, "
              "valid; {}")
VALID_INF = {
    **dict.fromkeys([f"distances.{f}({d}=array with inf)" for f in ("bottleneck", "wasserstein")
                     for d in ("a", "b")], _ESSENTIAL.format(
        "the other diagram has none, so the distance is +inf as documented (diagrams with "
        "different numbers of essential points are infinitely far apart)")),
    "distances.check_matching(matching=array with inf)": (
        "the mutation puts +inf in the last row's distance d: documented as allowed (an "
        "essential point matched to the diagonal, as bottleneck returns it)"),
    "features.skew(diagram=array with inf)": _ESSENTIAL.format("its lifetime is +inf"),
    "features.unskew(skewed=array with inf)": (
        "the mutation puts +inf in the last lifetime (a finite birth): an essential point, "
        "valid; its death is +inf"),
    **dict.fromkeys(["features.check_diagram(diagram=array with inf)",
                     "features.check_diagrams(X=array with inf)"],
                    _ESSENTIAL.format("returned as given")),
}
"""Bad calls whose infinite result is the right one, with the reason: an essential point
(death +inf) is a valid point of a diagram, and its distances can be +inf. Such a call counts
as ``accepted`` (not ``nan``) only if its result holds no NaN (a NaN, out of a birth of inf or
inf - inf, is never right); the mutations that put inf in a birth are refused by the
functions."""


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang


def _rng():
    return np.random.default_rng(0)


def examples():
    """Valid example arguments by parameter name (a guess per name, not per function).

    The tracker's names are looked up defensively: an example that cannot be built is left
    out, and the names needing it are not reached (its callables have their own examples in
    :func:`_tracker_calls`).
    """
    table = _generic_examples()
    try:
        table.update(_tracker_examples())
    except Exception as err:  # noqa: BLE001 - report and go on without them
        print(f"tracker examples not built ({type(err).__name__}: {err}); the names needing "
              f"them are not reached")
    return table


def _tracker_examples():
    from types import SimpleNamespace as NS

    from topotrack.tracking import (
        AirborneEOSensor,
        ConstantVelocity,
        SpeedDetectionModel,
        from_moments,
    )

    times = np.arange(0.0, 10.0, 0.5)
    P = np.diag([25.0, 25.0, 4.0, 4.0])
    results = [NS(time=float(t), tracks=[NS(track_id=1, state=np.array([10.0 * t, 0, 10, 0]),
                                            confirmed=True)]) for t in times]  # fmt: skip
    return {
        "state": from_moments(np.zeros(4), P), "results": results,
        "states": _ground_states(),
        "sensor": AirborneEOSensor(), "motion": ConstantVelocity(),
        "detection": SpeedDetectionModel(),
        "transition": ConstantVelocity().transition(0.5), "noise_covariance":
        ConstantVelocity().covariance(0.5),
    }


def _generic_examples():
    rng = _rng()
    times = np.arange(0.0, 10.0, 0.5)
    signal_ = 10.0 + np.cumsum(rng.normal(0, 0.5, 40))
    diagram = np.array([[0.0, 1.0], [0.2, 0.5], [0.1, 0.9]])
    speeds = 10.0 + rng.normal(0, 1, (12, 40))
    y = np.arange(12) % 2
    P = np.diag([25.0, 25.0, 4.0, 4.0])
    R = np.linalg.cholesky(np.linalg.inv(P)).T
    records = [{"sigma_angle": s, "tracker": t, "seed": k, "correct": bool((k + i) % 3),
                "idf1": 0.9, "id_switches": 0, "position_rmse": 1.0, "runtime": 0.1,
                "correction_time": 0.0}
               for s in (1e-4, 3e-4) for k in range(6)
               for i, t in enumerate(("kinematic", "behavior"))]  # fmt: skip
    return {
        "measurement_function": lambda x: np.asarray(x)[..., :2],
        "jacobian": lambda x: np.broadcast_to(np.eye(2, 4), np.shape(x)[:-1] + (2, 4)),
        "truth": np.zeros((1, times.size, 2)), "frames": [{1: np.zeros(2)}] * times.size,
        "dts": np.full(3, 0.5),
        "times": times, "t": times, "frame_times": times[:6], "positions":
        np.column_stack([times * 10.0, times * 0.0]), "values": signal_, "signal": signal_,
        "signals": speeds, "speeds": speeds, "batch": speeds, "x": signal_, "X": speeds,
        "diagram": diagram, "a": diagram, "b": diagram[:2] + 0.05, "diagrams": [diagram] * 12,
        "noisy_diagram": diagram + 0.01, "skewed": diagram, "y": y, "target": y,
        "train": np.arange(12) < 8, "y_test": y, "seed": 0, "rng": _rng(), "seeds": [0, 1],
        "n": 10, "k": 2, "rate": 0.5, "p": 2.0, "q": 2.0, "confidence": 0.95,
        "length": 8, "step": 2, "window": 10.0, "frame_rate": 2.0, "n_samples": 20,
        "n_trials": 2, "n_runs": 2, "n_repeats": 2, "n_bins": 5, "n_boot": 20, "n_splits": 2,
        "n_paths": 4, "n_scenarios": 2, "records": records, "records_or_summary": records,
        "rows": records, "mean": np.zeros(4), "cov": P, "covariance": P,
        "means": np.zeros((3, 4)), "covariances": np.stack([P] * 3), "R": R, "z": np.zeros(4),
        "measurement": np.array([np.pi, -0.6]),
        "measurements": np.array([[np.pi, -0.6]]), "noise_cholesky": 1e-3 * np.eye(2),
        "measurement_matrix": np.eye(2, 4), "matches": np.array([[3, 4]] * 6),
        "t_intersection": 1.0, "t_before": 1.0, "t_after": 2.0, "dt": 0.5, "weight":
        np.array([0.5]), "velocity_mean": np.zeros(2), "velocity_covariance": np.eye(2),
        "speed": np.array([0.0, 5.0]), "p_stop": np.array([0.5]), "path": "fuzz-file.txt",
        "name": "x", "kind": "fuzz", "key": "fuzz", "section": "fuzz", "value": 1.0,
        "threshold": 0.5, "max_distance": 5.0, "sigma_angle": 3e-4, "sigma_angles": [3e-4],
        "windows": [10.0], "clutter_rate": 2.0, "clutter_rates": [1.0], "v_ref": 2.0,
        "v_refs": [2.0], "grid": {"sigma_angle": [1e-4]}, "a_": 1, "c": 2, "d": 3,
        "truth_times": times, "truth_positions": np.zeros((1, times.size, 2)),
        "noise_levels": [0.0, 0.1], "train_sizes": [4], "pool": np.arange(8),
        "test": np.arange(8, 12), "levels": [1e-4, 3e-4], "rates": [0.9, 0.8],
    }


def _has_bad(result, depth=0):
    """Whether a result holds NaN or inf (numbers, arrays, sequences, dicts, 2 levels)."""
    if depth > 2:
        return False
    if isinstance(result, (float, np.floating)):
        return not math.isfinite(result)
    if isinstance(result, np.ndarray) and result.dtype.kind in "fc":
        return bool(result.size) and not np.all(np.isfinite(result))
    if isinstance(result, (list, tuple)):
        return any(_has_bad(r, depth + 1) for r in result[:50])
    if isinstance(result, dict):
        return any(_has_bad(r, depth + 1) for r in list(result.values())[:50])
    return False


def _has_nan(result, depth=0):
    """Whether a result holds NaN (as :func:`_has_bad`, infinities aside)."""
    if depth > 2:
        return False
    if isinstance(result, (float, np.floating)):
        return math.isnan(result)
    if isinstance(result, np.ndarray) and result.dtype.kind in "fc":
        return bool(np.isnan(result).any())
    if isinstance(result, (list, tuple)):
        return any(_has_nan(r, depth + 1) for r in result[:50])
    if isinstance(result, dict):
        return any(_has_nan(r, depth + 1) for r in list(result.values())[:50])
    return False


def mutations(value):
    """Bad values derived from a valid one, as ``(label, bad value)``."""
    out = []
    if isinstance(value, (bool, np.bool_)):
        out += [("str 'no'", "no"), ("int 1", 1)]
    elif isinstance(value, (int, np.integer)):
        out += [("nan", float("nan")), ("inf", float("inf")), ("-1", -1), ("0", 0),
                ("2.5", 2.5), ("1e300", 1e300), ("str", str(value)), ("True", True)]
    elif isinstance(value, (float, np.floating)):
        out += [("nan", float("nan")), ("inf", float("inf")), ("-1", -1.0), ("0", 0.0),
                ("1e300", 1e300), ("str", str(value)), ("True", True)]
    elif isinstance(value, str):
        out += [("int 42", 42), ("empty str", "")]
    elif isinstance(value, (np.ndarray, list, tuple)) and not isinstance(value, str):
        try:
            arr = np.asarray(value)
        except ValueError:
            arr = None
        if arr is not None and arr.dtype.kind in "iuf" and arr.size:
            f = arr.astype(float)
            with_nan = f.copy()
            with_nan.flat[0] = np.nan
            with_inf = f.copy()
            with_inf.flat[-1] = np.inf
            out += [("array with nan", with_nan), ("array with inf", with_inf),
                    ("empty", f[:0]), ("extra axis", f[None]),
                    ("str array", f.astype(str)), ("object array", f.astype(object))]
            if arr.dtype.kind != "b":
                out.append(("bool array", f != 0))
            if f.ndim == 1 and f.size > 1 and np.all(np.diff(f) > 0):
                out.append(("reversed", f[::-1].copy()))
        elif arr is not None and arr.dtype.kind == "b" and arr.size:
            out += [("int array", arr.astype(int) * 2), ("empty", arr[:0])]
        else:
            out += [("empty list", []), ("None", None)]
    elif value is None:
        pass  # an optional argument: its default is valid, None is not a bad value here
    else:
        out += [("None", None), ("float 3.0", 3.0)]
    return out


def _classify(err, pname, tb):
    message = str(err)
    if isinstance(err, Hang):
        return "hang"
    if isinstance(err, INTERNAL):
        return "internal"
    names = {pname, pname.rstrip("s"), pname.lstrip("_")}
    if isinstance(err, (ValueError, TypeError)) and any(n and n in message for n in names):
        return "clear"
    frames = traceback.extract_tb(tb)
    where = frames[-1].filename if frames else ""
    if "topotrack" in where and "site-packages" not in where:
        return "vague"
    return "numpy"


def _call(function, args, kwargs, timeout):
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        with warnings.catch_warnings(), contextlib.redirect_stdout(io.StringIO()), \
                contextlib.redirect_stderr(io.StringIO()), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            return function(*args, **kwargs), None
    except BaseException as err:  # noqa: BLE001 - everything is an outcome here
        if isinstance(err, KeyboardInterrupt):
            raise
        return None, err
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def _valid_arguments(function, table, override=None):
    """``(parameters, kwargs)`` for a valid call, or a str saying which name has no example.

    ``override`` (this callable's :data:`CALLS` entry) comes first, for required and
    optional parameters alike (and for the keywords a ``**kwargs`` takes); then the
    parameter's default; then the table by name.
    """
    override = override or {}
    try:
        sig = inspect.signature(function)
    except (TypeError, ValueError) as err:
        return f"no signature ({err})"
    params, kwargs = [], {}
    named = set()
    for p in sig.parameters.values():
        if p.name == "self" or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        named.add(p.name)
        if p.name in override:
            kwargs[p.name] = override[p.name]
            params.append((p.name, override[p.name]))
        elif p.default is not p.empty:
            params.append((p.name, p.default))
        elif p.name in table:
            kwargs[p.name] = table[p.name]
            params.append((p.name, table[p.name]))
        else:
            return f"no example for its argument {p.name!r}"
    if any(p.kind == p.VAR_KEYWORD for p in sig.parameters.values()):
        for name, value in override.items():
            if name not in named:
                kwargs[name] = value
                params.append((name, value))
    return params, kwargs


def _same(a, b):
    try:
        if type(a) is not type(b):
            return False
        if isinstance(a, np.ndarray):
            return a.shape == b.shape and a.dtype == b.dtype and bool(
                np.all((a == b) | (np.isnan(a) & np.isnan(b)) if a.dtype.kind == "f" else a == b))
        return bool(a == b)
    except Exception:  # noqa: BLE001
        return False


def fuzz_callable(label, function, counts, examples_, timeout, budget, shown, unreached,
                  fixtures, unchecked):
    """Fuzz one callable; add its outcomes to ``counts``; return the valid result or None.

    A callable not reached is added to ``unreached`` with the reason, one of
    :data:`UNCHECKED` (after its valid call) to ``unchecked``.
    """
    timeout = SLOW.get(label, timeout)
    override = None
    if label in CALLS:
        try:
            override = CALLS[label](fixtures)
        except Exception as err:  # noqa: BLE001 - an example that cannot be built
            counts["not reached"] += 1
            unreached.append((label, f"its example failed to build: {type(err).__name__}: "
                                     f"{str(err)[:120]}"))
            return None
    found = _valid_arguments(function, examples_, override)
    if isinstance(found, str):
        counts["not reached"] += 1
        unreached.append((label, found))
        return None
    params, kwargs = found
    try:
        defaults = {p.name: p.default for p in inspect.signature(function).parameters.values()
                    if p.default is not p.empty}
    except (TypeError, ValueError):
        defaults = {}
    # the valid call may compile a numba path (its cache is rebuilt after an edit of the
    # module): it gets a minute, the bad calls their limit
    valid, err = _call(function, (), kwargs, max(timeout, VALID_TIMEOUT))
    if err is not None:
        counts["not reached"] += 1
        what = "over the time limit" if isinstance(err, Hang) else \
            f"{type(err).__name__}: {str(err)[:120]}"
        unreached.append((label, f"its valid call failed: {what}"))
        return None
    counts["reached"] += 1
    if label in UNCHECKED:
        counts["unchecked"] += 1
        unchecked.append((label, UNCHECKED[label]))
        return valid
    valid_bad = _has_bad(valid)
    start = time.perf_counter()
    for pname, good in params:
        for what, bad in mutations(good):
            if _same(bad, good) or (pname in defaults and _same(bad, defaults[pname])) or \
                    any(_same(bad, v) for v in KNOWN_VALID.get(pname, ())):
                continue
            if time.perf_counter() - start > budget:
                counts["skipped"] += 1
                continue
            args = dict(kwargs, **{pname: bad})
            result, err = _call(function, (), args, timeout)
            if isinstance(err, Hang):  # once more: the first call of a path may compile it
                result, err = _call(function, (), args, timeout)
            call = f"{label}({pname}={what})"
            valid_inf = None
            if err is None:
                kind = "nan" if (not valid_bad and _has_bad(result)) else "accepted"
                if kind == "nan" and call in VALID_INF and not _has_nan(result):
                    kind, valid_inf = "accepted", VALID_INF[call]
            else:
                kind = _classify(err, pname, err.__traceback__)
            counts[kind] += 1
            if kind != "clear":
                text = "" if err is None else f": {type(err).__name__}: {str(err)[:90]}"
                if valid_inf:
                    text = f" (inf, valid: {valid_inf})"
                shown[kind].append(f"{call}{text}")
    return valid


def modules():
    import topotrack

    out = []
    for info in pkgutil.walk_packages(topotrack.__path__, "topotrack."):
        if info.name.endswith("__main__") or info.name.rsplit(".", 1)[-1].startswith("_"):
            continue  # the command line, and private modules (not public API)
        module = importlib.import_module(info.name)
        if getattr(module, "__all__", None) is not None:
            out.append(module)
    return out


# ------------------------------------------------------------- per-callable valid examples


class Fixtures:
    """Small real products of the pipeline, built on first use and kept (valid inputs).

    Twelve SUMO paths of the shipped data set (six of each class, 60 samples), their
    behavior functions, diagrams, a fitted binner and models, held-out splits and the
    records and summaries of the learning curves, baselines, binning study, window study and
    classifier study on them; synthetic trial records and their statistics; one short
    intersection trial (seed 0, 4 s before and after green) tracked without and with the
    behavior term. Every path points into the fuzz's temporary folder.
    """

    def __init__(self, tmp):
        self.tmp = tmp
        self._cache = {}

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        if name not in self._cache:
            builder = getattr(type(self), f"_{name}", None)
            if builder is None:
                raise AttributeError(name)
            self._cache[name] = builder(self)
        return self._cache[name]

    # the classifier data
    def _data(self):
        from topotrack.datasets import load_behavior_dataset

        return load_behavior_dataset()

    def _keep(self):
        t = self.data.target
        return np.sort(np.concatenate([np.flatnonzero(t == c)[:6] for c in (0, 1)]))

    def _small_data(self):
        from sklearn.utils import Bunch

        d, n = self.data, len(self.data.target)
        return Bunch(**{k: (v[self.keep] if isinstance(v, np.ndarray) and len(v) == n
                            and k != "times" else v) for k, v in d.items()})

    def _y(self):
        return self.data.target[self.keep]

    def _behavior(self):
        from topotrack.experiments.learning_curves import behavior_diagrams

        return behavior_diagrams(self.data.positions[self.keep][:, :60], self.data.times[:60])

    def _signals(self):
        return self.behavior[0]

    def _diagrams(self):
        return self.behavior[1]

    def _binner(self):
        from topotrack.features import BinnedDiagram

        return BinnedDiagram(r_v=4, r_h=4).fit(self.diagrams["speed"])

    def _counts(self):
        return np.asarray(self.binner.transform(self.diagrams["speed"]))

    def _poisson(self):
        from topotrack.models import PoissonNB

        return PoissonNB().fit(self.counts, self.y)

    def _fitted(self):
        from topotrack.models import make_models

        return {k: m.fit(self.counts, self.y) for k, m in make_models().items()}

    def _splits(self):
        from topotrack.experiments.splits import held_out_splits

        return held_out_splits(self.y, train_sizes=[4, 6], n_repeats=2, test_size=4)

    def _records(self):
        from topotrack.experiments.learning_curves import learning_curves
        from topotrack.features import BinnedDiagram

        return learning_curves(self.diagrams, self.y, self.splits,
                               binner=BinnedDiagram(r_v=4, r_h=4), keep_proba=True)

    def _obs_records(self):
        """Synthetic records of the observation-time study: 2 lead times, 3 trackers, 8 seeds."""
        rng = np.random.default_rng(7)
        rows = []
        for lead in (25.0, 60.0):
            for seed in range(8):
                for tracker, p in (("kinematic", 0.5), ("behavior", 0.8), ("oracle", 0.9)):
                    ok = bool(rng.random() < p)
                    rows.append({"lead_time": lead, "sigma_angle": 5.5e-4, "tracker": tracker,
                                 "seed": seed, "correct": ok, "observed_time": lead,
                                 "verdict": "right" if ok else "swapped",
                                 "p_right": 1.0 if ok else 0.0})
        return rows

    def _obs_summary(self):
        from topotrack.experiments.observation_time import observation_summary

        return observation_summary(self.obs_records)

    def _obs_first(self):
        from topotrack.experiments.observation_time import first_sufficient_lead

        return first_sufficient_lead(self.obs_records, sigma_angle=5.5e-4, n_boot=20)

    def _summary(self):
        from topotrack.experiments.evaluation import summarize

        return summarize(self.records)

    def _baseline_summary(self):
        from topotrack.experiments.baselines import baseline_curves
        from topotrack.experiments.evaluation import summarize

        return summarize(baseline_curves(self.signals, self.diagrams, self.y, self.splits))

    def _curves(self):
        from topotrack.experiments.calibration import reliability_curves

        return reliability_curves(self.records, self.y[self.splits.test], n_bins=4)

    def _study(self):
        from topotrack.experiments.binning import binning_study

        return binning_study(self.diagrams, self.y, train=self.splits.pool, n_splits=2,
                             grid={"zero_row": [False, True], "r_v": [4], "r_h": [4]})

    def _quantile_study(self):
        from topotrack.experiments.binning import binning_study

        return binning_study(self.diagrams, self.y, train=self.splits.pool, n_splits=2,
                             grid={"zero_row": [False, True], "lifetime_quantile": [0.5, 0.9],
                                   "r_v": [4], "r_h": [4]})

    def _condition(self):
        from topotrack.experiments.classifier_study import exact_condition

        return exact_condition(self.data, self.keep, name="exact", label="exact positions")

    def _study_rows(self):
        from topotrack.experiments import classifier_study as cs

        results = {"shipped": (self.summary, self.baseline_summary),
                   "exact": cs.condition_results(self.condition, cs.largest_size(self.splits),
                                                 r_v=4, r_h=4)}
        return cs.study_table(results)

    def _contrasts(self):
        from topotrack.experiments.classifier_study import fit_contrasts

        return fit_contrasts(self.diagrams["speed"], self.y, self.splits.pool, r_v=4, r_h=4)

    def _agreement(self):
        from topotrack.experiments.classifier_study import contrast_agreement

        return {("shipped", "speed"): contrast_agreement(*self.contrasts)}

    def _window_records(self):
        from topotrack.experiments.windows import window_length_grid

        return window_length_grid(self.signals["speed"], self.y, train_lengths=(5, 10),
                                  n_runs=2, test_size=4)

    def _window_summary(self):
        from topotrack.experiments.windows import summarize_windows

        return summarize_windows(self.window_records)

    def _error_grid(self):
        from topotrack.experiments.windows import error_grid

        return error_grid(self.window_summary, "poisson")

    # the stability figure
    def _stability(self):
        from topotrack.distances import bottleneck
        from topotrack.experiments.stability import stability_curve
        from topotrack.persistence import sublevel_diagram

        f = 10.0 + np.cumsum(_rng().normal(0, 0.5, 40))
        g = f + _rng().normal(0, 0.05, 40)
        d_f, d_g = sublevel_diagram(f), sublevel_diagram(g)
        _, matching = bottleneck(d_f, d_g, matching=True)
        return stability_curve(f, [0.05, 0.1], n_trials=2), d_f, d_g, matching

    # the tutorial's noise figure: a function and one noisy copy of it
    def _noisy_values(self):
        return 10.0 + np.cumsum(_rng().normal(0, 0.5, 40))

    def _noisy(self):
        from topotrack.experiments.stability import noisy_copy

        return noisy_copy(self.noisy_values, 0.1)

    # Stone Soup: one scenario (its detection simulator on trial 0, two of the four trackers)
    def _ss(self):
        from types import SimpleNamespace as NS

        from topotrack.experiments.stonesoup_scenario import scenario_trial

        records, runs, conv, trial = scenario_trial(0, trackers=("topotrack MHT",
                                                                 "Stone Soup GNN"))
        return NS(records=records, runs=runs, conv=conv, trial=trial,
                  frames=np.array([s.time for s in conv.scans]))

    def _ss_simulator(self):
        """A spent Stone Soup detection simulator (the one clutter_of reads)."""
        from stonesoup.models.measurement.linear import LinearGaussian
        from stonesoup.simulator.simple import SimpleDetectionSimulator

        from topotrack.experiments.stonesoup_scenario import replay

        model = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.eye(2), seed=1)
        return SimpleDetectionSimulator(
            groundtruth=replay(np.arange(3.0), np.zeros((1, 3, 2))), measurement_model=model,
            meas_range=np.array([[-100.0, 100.0], [-100.0, 100.0]]), detection_probability=0.9,
            clutter_rate=1.0, seed=2)

    def _ss_hypothesiser(self):
        """``(hypothesiser, updater)`` of Stone Soup, as the peers build them."""
        from stonesoup.hypothesiser.probability import PDAHypothesiser
        from stonesoup.models.transition.linear import (
            CombinedLinearGaussianTransitionModel,
            ConstantVelocity,
        )
        from stonesoup.predictor.kalman import KalmanPredictor
        from stonesoup.updater.kalman import KalmanUpdater

        predictor = KalmanPredictor(CombinedLinearGaussianTransitionModel(
            [ConstantVelocity(0.5), ConstantVelocity(0.5)]))
        updater = KalmanUpdater(measurement_model=None)
        return PDAHypothesiser(predictor, updater, clutter_spatial_density=1e-4,
                               prob_detect=0.9), updater

    # the Monte Carlo statistics, on synthetic trial records
    def _trial_records(self):
        return [{"sigma_angle": s, "tracker": t, "seed": k, "correct": bool((k + i) % 3),
                 "idf1": 0.9, "id_switches": 0, "position_rmse": 1.0, "runtime": 0.1,
                 "correction_time": 0.0, "features": "none" if t == "kinematic" else
                 "persistence", "window": float("nan") if t == "kinematic" else 10.0}
                for s in (1e-4, 3e-4) for k in range(6)
                for i, t in enumerate(("kinematic", "behavior"))]  # fmt: skip

    def _trial_summary(self):
        from topotrack.experiments.statistics import summarize_trials

        return summarize_trials(self.trial_records)

    def _paired(self):
        from topotrack.experiments.statistics import paired_comparison

        return paired_comparison(self.trial_records)

    def _ratio(self):
        from topotrack.experiments.statistics import crossing_ratio

        return crossing_ratio(self.trial_records, threshold=0.7, n_boot=20)

    def _crossings(self):
        from topotrack.experiments.statistics import threshold_crossing

        return threshold_crossing(self.trial_records, level="sigma_angle", threshold=0.7,
                                  n_boot=20)

    # one short intersection trial and its runs
    def _models(self):
        from topotrack.datasets import load_behavior_models

        return load_behavior_models()

    def _trial(self):
        from topotrack.experiments.intersection_trial import simulate_trial

        return simulate_trial(0, lead_time=4.0, duration_after=4.0)

    def _runs(self):
        from topotrack.experiments.intersection_trial import track_trial

        trial, keep, scans, sensor = self.trial
        return {name: track_trial(trial, keep, scans, sensor, tracker=name, models=self.models)
                for name in ("kinematic", "behavior")}

    def _case_runs(self):
        """The two runs made a case study: both swapped from green until the behavior
        tracker's correction 2 s after it (what select_case_trial finds in a long trial)."""
        import dataclasses
        from types import SimpleNamespace as NS

        swapped = NS(verdict="swapped", right=False)
        return {name: dataclasses.replace(run, correction_time=2.0,
                                          verdicts=[swapped] * len(run.results))
                for name, run in self.runs.items()}

    def _mht(self):
        from topotrack.experiments.scenario import make_tracker

        return make_tracker(self.trial[3], tracker="behavior", models=self.models)

    # the tracker's parts, on the same trial: the paper's behavior tracker (a stopped mode,
    # the behavior term) run over every scan but the last, and that last scan done part by
    # part (_last_scan)
    def _tracker(self):
        mht = _paper_tracker(self)
        mht.reset()
        for scan in self.trial[2][:-1]:
            mht.step(scan)
        return mht

    def _last(self):
        return _last_scan(self)

    def _node(self):
        """A confirmed track node of the last scan's best hypothesis (a history of 8 s)."""
        return max(self.last.hyps[0].tracks, key=lambda n: (n.confirmed, -n.track_id))

    def _history(self):
        from topotrack.tracking.smoother import history_moments

        return history_moments(self.node, 10.0)

    def _claims(self):
        from topotrack.report import Claim

        return [Claim("fuzz.works", "Sec. I", "it works", "it does", "holds", "a note")]

    def _claims_file(self):
        from topotrack.report import write_claims

        return write_claims(self.claims, "99", self.tmp)

    def _net_file(self):
        from topotrack.simulation.network import build_intersection_network

        (self.tmp / "net").mkdir(exist_ok=True)
        return build_intersection_network(self.tmp / "net")

    def _file(self):
        path = self.tmp / "fuzz-file.txt"
        path.write_text("fuzz")
        return path


def _paper_tracker(fx):
    """A fresh tracker as the trials build it (stopped mode, behavior term), on the trial's
    sensor."""
    from topotrack.experiments.scenario import make_tracker

    return make_tracker(fx.trial[3], tracker="behavior", models=fx.models)


def _last_scan(fx):
    """The trial's last scan done part by part, as ``MultipleHypothesisTracker.step`` does it,
    from the hypotheses of ``fx.tracker`` (which it does not change): every product of the
    scan, fresh objects on every call (some parts complete their inputs in place)."""
    from types import SimpleNamespace as NS

    from scipy.stats import chi2

    from topotrack.tracking.association import Expanded
    from topotrack.tracking.expansion import expand, track_states
    from topotrack.tracking.hypotheses import best_tracks, report
    from topotrack.tracking.labels import LabelState
    from topotrack.tracking.scoring import score_children

    mht = fx.tracker
    scan = fx.trial[2][-1]
    f, manage = mht.filter, mht.management
    Z, t = np.asarray(scan.measurements, dtype=float), float(scan.time)
    gate = float(chi2.ppf(mht.gate_probability, df=mht.sensor.ndim_measurement))
    rate = mht.sensor.clutter_rate if mht.clutter_rate is None else mht.clutter_rate
    ln_fa = float(np.log(rate / scan.volume))
    nodes = list({id(n): n for h in mht.hypotheses_ for n in h.tracks}.values())
    states = track_states(nodes, f)
    dt = np.array([t - n.time for n in nodes])
    since = np.array([t - n.seen_time for n in nodes])
    pred = f.predict(states, dt, since_seen=since)
    pairs = np.argwhere(f.gate(pred, Z, t, gate))
    kids = expand(nodes, Z, t, filter=f, gate_threshold=gate, ln_fa=ln_fa)
    deltas, term_states = score_children(mht.terms, kids, scan=scan)
    expanded = {}
    for kid, child in zip(kids, manage.successors(kids, deltas, term_states, t), strict=True):
        if kid.row < 0:
            expanded[id(kid.parent)] = Expanded(child, {})
        else:
            expanded[id(kid.parent)].updates[kid.row] = child
    births = manage.births(f, Z, t, scan, terms=mht.terms, first_id=1000,
                           ln_ratio=manage.birth_log_ratio(rate))
    children = mht.association.children(mht.hypotheses_, expanded, births,
                                        k=manage.max_hypotheses)
    hyps, _ = manage.select(children, next_hid=1000, terms=mht.terms)
    _, label_state = mht.labels.assign(best_tracks(mht.hypotheses_), LabelState())
    ids, _ = mht.labels.assign(best_tracks(hyps), label_state)
    return NS(mht=mht, scan=scan, Z=Z, t=t, gate=gate, ln_fa=ln_fa, rate=rate, nodes=nodes,
              states=states, dt=dt, since=since, pred=pred, pairs=pairs,
              update=f.update(pred, pairs[:, 0], Z[pairs[:, 1]], t), miss=f.miss(pred),
              step=f.step(states, dt, Z, t, gate, since_seen=since), kids=kids, deltas=deltas,
              term_states=term_states, expanded=expanded, births=births, children=children,
              hyps=hyps, label_state=label_state, ids=ids, result=report(t, hyps, ids))


def _fields(obj):
    import dataclasses

    return {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)}


def _t_mid(fx):
    times = [r.time for r in fx.runs["kinematic"].results]
    return float(times[len(times) // 2])


CALLS = {
    # the diagram core
    "behavior.sample_times": lambda fx: {"kind": "speed"},
    "behavior_model.BehaviorModel": lambda fx: _fields(next(iter(fx.models.models.values()))),
    "behavior_model.BehaviorModels": lambda fx: {"models": list(fx.models.models.values()),
                                                 "params": dict(fx.models.params)},
    "behavior_model.fit_behavior_model": lambda fx: {"features": "summary"},
    "behavior_model.BehaviorModels.from_arrays": lambda fx: {"arrays": fx.models.to_arrays()},
    "features.BinnedDiagram.bin_indices": lambda fx: {"diagram": fx.diagrams["speed"][0]},
    "features.BinnedDiagram.fit_transform": lambda fx: {"X": fx.diagrams["speed"]},
    "features.BinnedDiagram.transform": lambda fx: {"X": fx.diagrams["speed"]},
    "features.BinnedDiagram.to_images": lambda fx: {"counts": fx.counts},
    "features.check_diagrams": lambda fx: {"X": fx.diagrams["speed"]},
    "distances.check_matching": lambda fx: {"matching": fx.stability[3],
                                            "n_a": len(fx.stability[1]),
                                            "n_b": len(fx.stability[2])},
    "models.check_counts": lambda fx: {"X": fx.counts},
    "models.class_log_likelihood": lambda fx: {"model": fx.poisson, "X": fx.counts},
    "report.Claim": lambda fx: {"key": "fuzz.works", "section": "Sec. I", "paper": "it works",
                                "measured": "it does", "verdict": "holds"},
    "report.write_claims": lambda fx: {"claims": fx.claims, "notebook": "98",
                                       "directory": str(fx.tmp)},
    "report.read_claims": lambda fx: {"path": str(fx.claims_file)},
    "report.claims_markdown": lambda fx: {"claims": fx.claims},
    "reproduce.NotebookSpec": lambda fx: _fields(__import__(
        "topotrack.reproduce", fromlist=["x"]).list_notebooks()[0]),
    "reproduce.find_notebook": lambda fx: {"name": "01"},
    "reproduce.NotebookSpec.from_path": lambda fx: {"path": str(__import__(
        "topotrack.reproduce", fromlist=["x"]).list_notebooks()[0].path)},
    "reproduce.strip_outputs": lambda fx: {"nb": __import__("nbformat").read(
        str(__import__("topotrack.reproduce", fromlist=["x"]).list_notebooks()[0].path),
        as_version=4)},
    "reproduce.relative_paths": lambda fx: {"text": f"{fx.tmp}/x.png and /usr/lib/y"},
    "reproduce.figure_markdown": lambda fx: {"stem": "speeds", "alt": "two speed profiles",
                                             "notebook": "01"},
    "reproduce.shown_figures": lambda fx: {"path": str(__import__(
        "topotrack.reproduce", fromlist=["x"]).list_notebooks()[0].path)},
    "reproduce.nan_in_outputs": lambda fx: {"outputs": [
        {"output_type": "stream", "text": "the ratio is 0.5\n"},
        {"output_type": "display_data", "data": {"text/markdown": "| 0.5 |"}}]},
    # simulation and data sets
    "datasets.file_sha256": lambda fx: {"path": str(fx.file)},
    "datasets.write_npz": lambda fx: {"path": str(fx.tmp / "fuzz.npz"),
                                      "arrays": {"x": np.arange(3)}},
    "datasets.read_manifest_section": lambda fx: {"key": "behavior_model"},
    "datasets.verify_manifest_file": lambda fx: {"key": "behavior_model"},
    "datasets.best_threshold_error": lambda fx: {"values": fx.signals["speed"].max(axis=1),
                                                 "target": fx.y},
    "datasets.max_speed_threshold_accuracy": lambda fx: {
        "positions": fx.data.positions[fx.keep], "times": fx.data.times, "target": fx.y},
    "datasets.driver_param_separability": lambda fx: {"data": fx.small_data},
    "simulation.drivers.vtype_xml": lambda fx: {"type_id": "t0", "params": __import__(
        "topotrack.simulation.drivers", fromlist=["x"]).draw_driver_params(_rng(), [0])[0]},
    "simulation.intersection.IntersectionTrial": lambda fx: _fields(fx.trial[0]),
    "simulation.network.build_grid_network": lambda fx: {"directory": str(fx.tmp),
                                                         "n_junctions": 3},
    "simulation.network.build_intersection_network": lambda fx: {"directory": str(fx.tmp)},
    "simulation.run.generate_behavior_dataset": lambda fx: {"n_paths": 4, "n_samples": 5},
    "simulation.run.write_sumo_config": lambda fx: {"path": str(fx.tmp / "fuzz.sumocfg"),
                                                    "net_file": str(fx.net_file),
                                                    "options": [("begin", "0")]},
    # experiments
    "experiments.ablation.ablation_table": lambda fx: {"records": fx.trial_records},
    "experiments.ablation.run_ablation": lambda fx: {
        "seeds": [0], "trackers": ("kinematic",), "lead_time": 4.0, "duration_after": 4.0},
    "experiments.association_study.noise_sweep": lambda fx: {
        "levels": [3e-4], "n_trials": 1, "trackers": ("kinematic",), "backend": "serial",
        "use_cache": False, "progress": False},
    "experiments.association_study.clutter_sweep": lambda fx: {
        "clutter_rates": [1.0], "n_trials": 1, "trackers": ("kinematic",), "backend": "serial",
        "use_cache": False, "progress": False},
    "experiments.association_study.detection_sweep": lambda fx: {
        "v_refs": [2.0], "n_trials": 1, "trackers": ("kinematic",), "backend": "serial",
        "use_cache": False, "progress": False},
    "experiments.baselines.PersistenceImages.fit_transform": lambda fx: {
        "X": fx.diagrams["speed"]},
    "experiments.baselines.PersistenceImages.transform": lambda fx: {"X": fx.diagrams["speed"]},
    "experiments.baselines.StatisticsFeatures": lambda fx: {"signals": fx.signals},
    "experiments.baselines.ImageFeatures": lambda fx: {"diagrams": fx.diagrams},
    "experiments.baselines.summary_statistics": lambda fx: {"signals": fx.signals},
    "experiments.baselines.baseline_curves": lambda fx: {
        "signals": fx.signals, "diagrams": fx.diagrams, "y": fx.y, "splits": fx.splits},
    "experiments.behavior_training.weighted_evidence": lambda fx: {
        "rows": [{"sigma_angle": 1e-4, "scenarios": [0, 1], "evidence_values": [3.0, 1.0],
                  "learned_values": [1.0, -1.0]}] * 2, "weights": [0.5, 0.5]},
    "experiments.behavior_training.pair_evidence": lambda fx: {
        "models": fx.models, "n_scenarios": 2, "sigma_angles": (3e-4,)},
    "experiments.behavior_training.training_speeds": lambda fx: {
        "windows": [5.0], "sigma_angles": [3e-4], "data": fx.small_data},
    "experiments.binning.best_partitions": lambda fx: {"records": fx.study},
    "experiments.binning.binning_study": lambda fx: {
        "diagrams": fx.diagrams, "y": fx.y, "train": fx.splits.pool, "n_splits": 2,
        "grid": {"zero_row": [False, True], "r_v": [4], "r_h": [4]}},
    "experiments.calibration.reliability_curves": lambda fx: {
        "records": fx.records, "y_test": fx.y[fx.splits.test], "n_bins": 4},
    "experiments.claims.association_claims": lambda fx: {
        "summary": fx.trial_summary, "paired": fx.paired, "ratio": fx.ratio},
    "experiments.claims.case_study_claims": lambda fx: {
        "case": {"seed": 0, "n_searched": 1, **fx.runs}, "sigma_angle": 3e-4},
    "experiments.claims.stability_claims": lambda fx: dict(zip(
        ("table", "diagram", "noisy_diagram", "matching"), fx.stability, strict=True)),
    "experiments.claims.window_claims": lambda fx: {"summary": fx.window_summary},
    "experiments.claims.observation_claims": lambda fx: {"summary": fx.obs_summary,
                                                         "first": fx.obs_first},
    "experiments.observation_time.approach_length": lambda fx: {"lead_time": 40.0},
    "experiments.observation_time.observation_summary": lambda fx: {
        "records": fx.obs_records},
    "experiments.observation_time.first_sufficient_lead": lambda fx: {
        "records": fx.obs_records, "sigma_angle": 5.5e-4, "n_boot": 20},
    "experiments.observation_time.observation_trial": lambda fx: {
        "seed": 0, "lead_time": 25.0, "trackers": ("kinematic",), "duration_after": 4.0},
    "experiments.observation_time.observation_sweep": lambda fx: {
        "lead_times": [25.0], "sigma_angles": [5.5e-4], "n_trials": 1,
        "trackers": ("kinematic",), "backend": "serial", "use_cache": False,
        "progress": False},
    "experiments.observation_time.observation_evidence": lambda fx: {
        "lead_times": [25.0], "sigma_angles": [5.5e-4], "models": fx.models,
        "n_scenarios": 2},
    "experiments.oracle.OracleBehaviorTerm": lambda fx: {
        "scans": fx.trial[2], "behavior": fx.trial[0].behavior,
        "t_switch": fx.trial[0].t_intersection,
        "model": fx.models.get(features="persistence", window=10.0),
        "filter_motion": __import__("topotrack.experiments.scenario", fromlist=["x"])
        .default_motion()},
    "experiments.oracle.OracleBehaviorTerm.label": lambda fx: {"node": fx.node},
    "experiments.stability.NoisyCopy": lambda fx: fx.noisy._asdict(),
    "experiments.stability.noisy_copy": lambda fx: {"values": fx.noisy_values, "noise": 0.1},
    "experiments.classifier_study.StudyCondition": lambda fx: _fields(fx.condition),
    "experiments.classifier_study.best_by_condition": lambda fx: {"rows": fx.study_rows},
    "experiments.classifier_study.bin_contrasts": lambda fx: {"fitted": fx.fitted},
    "experiments.classifier_study.claim_records": lambda fx: {
        "rows": fx.study_rows, "agreement": fx.agreement},
    "experiments.classifier_study.condition_results": lambda fx: {
        "condition": fx.condition, "splits": __import__(
            "topotrack.experiments.classifier_study", fromlist=["x"]).largest_size(fx.splits),
        "r_v": 4, "r_h": 4},
    "experiments.classifier_study.contrast_agreement": lambda fx: dict(zip(
        ("contrasts", "occupied"), fx.contrasts, strict=True)),
    "experiments.classifier_study.exact_condition": lambda fx: {
        "data": fx.data, "keep": fx.keep, "name": "exact", "label": "exact positions"},
    "experiments.classifier_study.fit_contrasts": lambda fx: {
        "diagrams": fx.diagrams["speed"], "y": fx.y, "train": fx.splits.pool, "r_v": 4,
        "r_h": 4},
    "experiments.classifier_study.largest_size": lambda fx: {"splits": fx.splits},
    "experiments.classifier_study.study_table": lambda fx: {
        "results": {"shipped": (fx.summary, fx.baseline_summary)}},
    "experiments.classifier_study.tracked_condition": lambda fx: {
        "data": fx.small_data, "keep": np.arange(12), "sigma_angle": 3e-4},
    "experiments.classifier_study.write_study_csv": lambda fx: {
        "rows": fx.study_rows, "path": str(fx.tmp / "study.csv")},
    "experiments.evaluation.evaluate": lambda fx: {
        "featurize": __import__("topotrack.experiments.learning_curves", fromlist=["x"])
        .BinnedFeatures({"speed": fx.diagrams["speed"]}),
        "models": __import__("topotrack.models", fromlist=["x"]).make_models(), "y": fx.y,
        "splits": fx.splits},
    "experiments.evaluation.log_posterior": lambda fx: {"model": fx.poisson, "X": fx.counts},
    "experiments.evaluation.seeded_clone": lambda fx: {"estimator": fx.fitted["logistic"],
                                                       "seed": 0},
    "experiments.evaluation.summarize": lambda fx: {"records": fx.records},
    "experiments.intersection_trial.TrialRun": lambda fx: _fields(fx.runs["kinematic"]),
    "experiments.intersection_trial.case_moments": lambda fx: {"trial": fx.trial[0],
                                                               "runs": fx.case_runs},
    "experiments.behavior_training.training_filter": lambda fx: {
        "xy": fx.data.positions[fx.keep][:3, :10, :2], "v_true": np.full((3, 10), 10.0),
        "sensor": fx.trial[3], "motion": __import__("topotrack.experiments.scenario",
                                                   fromlist=["x"]).default_motion(),
        "rng": _rng()},
    "experiments.windows.window_length_curve": lambda fx: {
        "signals": fx.signals["speed"], "y": fx.y, "lengths": (5, 10), "n_runs": 2,
        "test_size": 4},
    "experiments.intersection_trial.stop_time": lambda fx: {"trial": fx.trial[0]},
    "experiments.intersection_trial.check_trackers": lambda fx: {
        "trackers": ("kinematic", "behavior-w10")},
    "experiments.intersection_trial.track_trial": lambda fx: dict(zip(
        ("trial", "keep", "scans", "sensor"), fx.trial, strict=True)),
    "experiments.learning_curves.BinnedFeatures": lambda fx: {"diagrams": fx.diagrams},
    "experiments.learning_curves.behavior_diagrams": lambda fx: {
        "positions": fx.data.positions[fx.keep][:, :60], "times": fx.data.times[:60]},
    "experiments.learning_curves.best_errors": lambda fx: {"records_or_summary": fx.summary},
    "experiments.learning_curves.learning_curves": lambda fx: {
        "diagrams": fx.diagrams, "y": fx.y, "splits": fx.splits},
    "experiments.scenario.parse_tracker": lambda fx: {"tracker": "behavior-summary-w10"},
    "experiments.scenario.tracker_components": lambda fx: {"mht": fx.mht},
    "experiments.statistics.mcnemar_exact": lambda fx: {"b": 3, "c": 1},
    "experiments.statistics.newcombe_paired_interval": lambda fx: {"a": 5, "b": 3, "c": 1,
                                                                   "d": 2},
    "experiments.sweep.monte_carlo": lambda fx: {
        "trial": __import__("topotrack.experiments.intersection_trial", fromlist=["x"])
        .run_intersection_trial, "grid": {"sigma_angle": [3e-4]}, "n_trials": 1,
        "trial_kwargs": {"trackers": ("kinematic",), "lead_time": 4.0, "duration_after": 4.0},
        "backend": "serial", "use_cache": False, "progress": False},
    "experiments.windows.ErrorGrid": lambda fx: _fields(fx.error_grid),
    "experiments.windows.error_grid": lambda fx: {"summary": fx.window_summary,
                                                  "model": "poisson"},
    "experiments.windows.summarize_windows": lambda fx: {"records": fx.window_records},
    "experiments.windows.window_length_grid": lambda fx: {
        "signals": fx.signals["speed"], "y": fx.y, "train_lengths": (5, 10), "n_runs": 2,
        "test_size": 4},
    # plotting
    "plotting.save_figure": lambda fx: {"fig": __import__("matplotlib.pyplot").pyplot.figure(),
                                        "name": "fuzz", "figure_dir": str(fx.tmp)},
    "plotting.axis_label": lambda fx: {"quantity": "speed", "units": "m/s"},
    "plotting.association.plot_fig26": lambda fx: {"summary": fx.trial_summary,
                                                   "crossings": fx.crossings},
    "plotting.association.plot_paired_difference": lambda fx: {"paired": fx.paired},
    "plotting.association.observation_figure": lambda fx: {
        "summary": fx.obs_summary, "n_trials": 8, "evidence": False},
    "plotting.association.sweeps_figure": lambda fx: {
        "panels": [("angular noise", "sigma_angle", "σ (rad)", fx.trial_summary)],
        "sigma_urad": 300.0, "n_trials": 6},
    "plotting.interactive.slider_figure": lambda fx: {
        "draw": lambda v: __import__("matplotlib.pyplot").pyplot.figure(),
        "values": [0.5, 1.0], "value": 1.0, "show": False},
    "plotting.interactive.png_bytes": lambda fx: {
        "fig": __import__("matplotlib.pyplot").pyplot.figure(figsize=(1.0, 1.0))},
    "plotting.association.plot_success_rates": lambda fx: {"summary": fx.trial_summary,
                                                           "crossings": fx.crossings},
    "plotting.classifier_figures.baselines_figure": lambda fx: {
        "summary": fx.summary, "baseline_summary": fx.baseline_summary},
    "plotting.classifier_figures.bin_means_figure": lambda fx: {
        "counts": fx.counts, "y": fx.y, "c": 0, "binner": fx.binner,
        "names": fx.data.target_names},
    "plotting.classifier_figures.binning_study_figure": lambda fx: {
        "study": fx.quantile_study, "n_folds": 2, "n_train": int(fx.splits.pool.size)},
    "plotting.classifier_figures.calibration_figure": lambda fx: {"curves": fx.curves},
    "plotting.classifier_figures.class_parameters_figure": lambda fx: {
        "values": fx.fitted["poisson"].rate_, "binner": fx.binner,
        "names": fx.data.target_names, "label": "rate"},
    "plotting.classifier_figures.coefficients_figure": lambda fx: {
        "coef": fx.fitted["logistic"].coef_[0], "binner": fx.binner},
    "plotting.classifier_figures.diagrams_figure": lambda fx: {
        "diagrams": fx.diagrams["speed"], "y": fx.y, "c": 0, "names": fx.data.target_names},
    "plotting.classifier_figures.error_curve_figure": lambda fx: {"summary": fx.summary,
                                                                  "features": "speed"},
    "plotting.classifier_figures.profiles_figure": lambda fx: {
        "times": fx.data.times[1:60], "signals": fx.signals["speed"], "y": fx.y,
        "names": fx.data.target_names},
    "plotting.classifier_figures.study_figure": lambda fx: {"rows": fx.study_rows},
    "plotting.classifiers.feature_label": lambda fx: {"features": "speed"},
    "plotting.classifiers.plot_baselines": lambda fx: {
        "summary": fx.baseline_summary, "feature_sets": [("speed_stats", "logistic"),
                                                          ("speed_image", "logistic")]},
    "plotting.classifiers.plot_learning_curves": lambda fx: {"summary": fx.summary,
                                                             "features": "speed"},
    "plotting.classifiers.plot_profiles": lambda fx: {"times": fx.data.times[1:60],
                                                      "signals": fx.signals["speed"]},
    "plotting.classifiers.plot_reliability": lambda fx: {"curves": fx.curves,
                                                         "features": "speed"},
    "plotting.persistence.plot_function": lambda fx: {"times": np.arange(40.0),
                                                      "values": fx.signals["speed"][0][:40]},
    "plotting.persistence.plot_matching": lambda fx: dict(zip(
        ("a", "b", "matching"), fx.stability[1:], strict=True)),
    "plotting.persistence.plot_matched_diagrams": lambda fx: dict(zip(
        ("a", "b", "matching"), fx.stability[1:], strict=True)),
    "plotting.persistence.plot_partition": lambda fx: {"binner": fx.binner,
                                                       "diagram": fx.diagrams["speed"][0]},
    "plotting.persistence.plot_stability": lambda fx: {"table": fx.stability[0]},
    "plotting.persistence.noise_figure": lambda fx: {
        "times": np.arange(40.0), "values": fx.noisy_values, "copy": fx.noisy},
    "plotting.persistence.plot_bin_image": lambda fx: {
        "image": fx.counts[0].reshape(fx.binner.feature_shape_), "binner": fx.binner},
    "plotting.study.plot_study": lambda fx: {"rows": fx.study_rows},
    "plotting.tracking.plot_block_diagram": lambda fx: {"mht": fx.mht},
    "plotting.tracking.tracker_stages": lambda fx: {"mht": fx.mht},
    "plotting.tracking.plot_p_speeder": lambda fx: {
        "trial": fx.trial[0], "run": fx.runs["behavior"], "t": _t_mid(fx)},
    "plotting.tracking.case_figure": lambda fx: {
        "trial": fx.trial[0], "runs": {"without topology": fx.runs["kinematic"],
                                       "with topology": fx.runs["behavior"]}, "t": _t_mid(fx)},
    "plotting.tracking.zoom_box": lambda fx: {"trial": fx.trial[0]},
    "plotting.tracking.plot_tracks": lambda fx: {
        "trial": fx.trial[0], "run": fx.runs["behavior"], "t": _t_mid(fx)},
    "plotting.tracking.plot_scenario": lambda fx: {"trial": fx.trial[0], "sensor": fx.trial[3],
                                                   "keep": fx.trial[1]},
    "plotting.tracking.scenario_legend": lambda fx: {"trial": fx.trial[0]},
    "plotting.tracking.track_colors": lambda fx: {"runs": list(fx.runs.values())},
    "plotting.tracking.track_history": lambda fx: {
        "node": next(n for nodes in fx.runs["behavior"].best_tracks[::-1] for n in nodes)},
    "plotting.windows.plot_error_curve": lambda fx: {"summary": fx.window_summary},
    "plotting.windows.plot_error_grid": lambda fx: {"grid": fx.error_grid},
}
"""Valid arguments of one callable (a function of :class:`Fixtures`), by label: where the
generic name table has no example or the wrong one (the tracker's are in
:func:`_tracker_calls`)."""


def _ground_states():
    """Three ground states (4,) in the sensors' footprints, none at a radar or below a
    platform."""
    return np.array([[10.0, -20.0, 5.0, 0.0], [-50.0, 30.0, 0.0, 2.0], [100.0, 80.0, -3.0, 1.0]])


def _window_states(n=21, step=0.5):
    """``(times, states)`` of a track driving east at 10 m/s: ``n`` estimates ``step`` apart."""
    times = step * np.arange(n)
    return times, np.column_stack([10.0 * times, 0.0 * times, 10.0 + 0.0 * times, 0.0 * times])


def _typed_scan(fx):
    """The last scan with a target-type feature per measurement (for TypeTerm)."""
    from topotrack.tracking import Scan

    scan = fx.last.scan
    return Scan(time=scan.time, measurements=scan.measurements, origins=scan.origins,
                volume=scan.volume, features=np.arange(len(scan.measurements)) % 2)


def _tracker_calls():
    """The tracker's entries of :data:`CALLS`: its parts on real products of one scan
    (:func:`_last_scan`), its sensors on ground states, its records from real ones."""
    from topotrack.tracking import (
        BehaviorTerm,
        ConstantVelocity,
        DampedVelocity,
        StoppedMode,
        TypeTerm,
        from_moments,
    )

    P = np.diag([25.0, 25.0, 4.0, 4.0])
    S = _ground_states()
    t_w, s_w = _window_states()
    calls = {
        # records: the fields of a real one
        "tracking.association.ChildHypothesis": lambda fx: fx.last.children[0]._asdict(),
        "tracking.association.Expanded": lambda fx: next(iter(fx.last.expanded.values()))
        ._asdict(),
        "tracking.behavior_term.BehaviorState": lambda fx: fx.node.term_states[0]._asdict(),
        "tracking.expansion.Child": lambda fx: fx.last.kids[0]._asdict(),
        "tracking.filter.Estimate": lambda fx: _fields(fx.last.update),
        "tracking.filter.Prediction": lambda fx: _fields(fx.last.pred),
        "tracking.filter.ScanStep": lambda fx: _fields(fx.last.step),
        "tracking.filter.StoppedPrediction": lambda fx: _fields(fx.last.pred.stopped),
        "tracking.filter.TrackStates": lambda fx: fx.last.states._asdict(),
        "tracking.hypotheses.Hypothesis": lambda fx: _fields(fx.last.hyps[0]),
        "tracking.hypotheses.NodeBlock": lambda fx: {
            k: getattr(fx.last.step.block, k) for k in ("R", "z", "mean", "cov", "modes")},
        "tracking.hypotheses.ScanResult": lambda fx: _fields(fx.last.result),
        "tracking.hypotheses.TrackReport": lambda fx: _fields(fx.last.result.tracks[0]),
        "tracking.labels.LabelState": lambda fx: fx.last.label_state._asdict(),
        "tracking.measurements.Scan": lambda fx: _fields(fx.last.scan),
        "tracking.metrics.HistoryVerdict": lambda fx: _fields(fx.runs["kinematic"].verdict),
        "tracking.metrics.TrackingMetrics": lambda fx: _fields(fx.runs["kinematic"].metrics),
        "tracking.stopped.ModeStates": lambda fx: fx.last.step.block.modes._asdict(),
        # the tracker and its parts at the last scan
        "tracking.mht.MultipleHypothesisTracker": lambda fx: {
            "sensor": fx.trial[3], "motion": DampedVelocity(), "stopped_mode": StoppedMode(),
            "deletion_drop": 30.0},
        "tracking.mht.MultipleHypothesisTracker.run": lambda fx: {"scans": fx.trial[2]},
        "tracking.mht.MultipleHypothesisTracker.step": lambda fx: {"scan": fx.trial[2][0]},
        "tracking.expansion.expand": lambda fx: {
            "nodes": fx.last.nodes, "Z": fx.last.Z, "t": fx.last.t,
            "filter": fx.last.mht.filter, "gate_threshold": fx.last.gate,
            "ln_fa": fx.last.ln_fa},
        "tracking.expansion.track_states": lambda fx: {"nodes": fx.last.nodes,
                                                       "filter": fx.last.mht.filter},
        "tracking.filter.TwoModeFilter.births": lambda fx: {
            "Z": fx.last.Z, "t": fx.last.t, "initial_speed_sigma": 10.0},
        "tracking.filter.TwoModeFilter.gate": lambda fx: {
            "prediction": fx.last.pred, "Z": fx.last.Z, "t": fx.last.t,
            "threshold": fx.last.gate},
        "tracking.filter.TwoModeFilter.miss": lambda fx: {"prediction": fx.last.pred},
        "tracking.filter.TwoModeFilter.predict": lambda fx: {
            "states": fx.last.states, "dt": fx.last.dt, "since_seen": fx.last.since},
        "tracking.filter.TwoModeFilter.step": lambda fx: {
            "states": fx.last.states, "dt": fx.last.dt, "Z": fx.last.Z, "t": fx.last.t,
            "threshold": fx.last.gate, "since_seen": fx.last.since},
        "tracking.filter.TwoModeFilter.update": lambda fx: {
            "prediction": fx.last.pred, "tracks": fx.last.pairs[:, 0],
            "Z": fx.last.Z[fx.last.pairs[:, 1]], "t": fx.last.t},
        "tracking.filter.birth_information": lambda fx: {
            "sensor": fx.trial[3], "Z": fx.last.Z, "t": fx.last.t, "initial_speed_sigma": 10.0},
        "tracking.filter.covariances": lambda fx: {"R": fx.last.pred.R},
        "tracking.filter.information_from_moments": lambda fx: {"mean": fx.last.pred.mean,
                                                                "cov": fx.last.pred.cov},
        "tracking.filter.miss_posterior": lambda fx: {
            "mean": fx.last.pred.mean, "cov": fx.last.pred.cov,
            "detection": fx.trial[3].detection},
        "tracking.scoring.score_children": lambda fx: {
            "terms": fx.last.mht.terms, "children": fx.last.kids, "scan": fx.last.scan},
        "tracking.scoring.check_terms": lambda fx: {"terms": fx.last.mht.terms},
        "tracking.management.TrackManagement.alive": lambda fx: {"node": fx.node},
        "tracking.management.TrackManagement.birth_log_ratio": lambda fx: {
            "clutter_rate": fx.last.rate},
        "tracking.management.TrackManagement.births": lambda fx: {
            "filter": fx.last.mht.filter, "Z": fx.last.Z, "t": fx.last.t, "scan": fx.last.scan,
            "terms": fx.last.mht.terms, "first_id": 1000,
            "ln_ratio": fx.last.mht.management.birth_log_ratio(fx.last.rate)},
        "tracking.management.TrackManagement.equivalent": lambda fx: {
            "a": fx.last.hyps[0].tracks, "b": fx.last.hyps[0].tracks,
            "terms": fx.last.mht.terms},
        "tracking.management.TrackManagement.select": lambda fx: {
            "children": fx.last.children, "next_hid": 1000, "terms": fx.last.mht.terms},
        "tracking.management.TrackManagement.successors": lambda fx: (lambda p: {
            "children": p.kids, "deltas": p.deltas, "states": p.term_states, "t": p.t})(
            _last_scan(fx)),  # fresh: it completes the children's nodes in place
        "tracking.association.Association.children": lambda fx: {
            "hypotheses": fx.tracker.hypotheses_, "expanded": fx.last.expanded,
            "births": fx.last.births, "k": 10},
        "tracking.labels.OutputLabels.assign": lambda fx: {
            "best": sorted(fx.last.hyps[0].tracks, key=lambda n: n.track_id),
            "state": fx.last.label_state},
        "tracking.labels.OutputLabels.detections": lambda fx: {"node": fx.node},
        "tracking.hypotheses.best_tracks": lambda fx: {"hypotheses": fx.last.hyps},
        "tracking.hypotheses.report": lambda fx: {"t": fx.last.t, "hypotheses": fx.last.hyps,
                                                  "ids": fx.last.ids},
        "tracking.hypotheses.TrackNode": lambda fx: {
            "track_id": 0, "time": 0.0, "info": from_moments(S[0], P), "mean": S[0]},
        "tracking.hypotheses.TrackNode.history": lambda fx: {"window": 10.0},
        "tracking.hypotheses.TrackNode.child_of": lambda fx: {
            "parent": fx.node, "time": fx.node.time + 0.5, "block": fx.last.step.block,
            "row": 0, "measurement": -1, "p_stop": 0.0},
        "tracking.hypotheses.NodeBlock.single": lambda fx: {
            "info": fx.node.info, "mean": fx.node.mean, "modes": fx.node.modes},
        "tracking.stopped.ModeStates.take": lambda fx: {"index": 0},
        "tracking.stopped.StoppedMode.predict": lambda fx: {
            "mean": fx.last.pred.mean, "cov": fx.last.pred.cov, "dt": fx.last.dt},
        "tracking.stopped.collapse": lambda fx: {
            "weight": np.full(3, 0.25), "mean_a": fx.last.pred.mean[:3],
            "cov_a": fx.last.pred.cov[:3], "mean_b": fx.last.pred.stopped.mean[:3],
            "cov_b": fx.last.pred.stopped.cov[:3]},
        # score terms
        "tracking.behavior_term.BehaviorTerm": lambda fx: {
            "model": fx.models.get(features="persistence", window=10.0),
            "filter_motion": DampedVelocity()},
        "tracking.behavior_term.BehaviorTerm.birth": lambda fx: {
            "scan": fx.last.scan, "index": 0, "node": fx.node},
        "tracking.behavior_term.BehaviorTerm.update": lambda fx: {
            "state": fx.node.term_states[0], "scan": fx.last.scan, "index": 0, "node": fx.node},
        "tracking.behavior_term.BehaviorTerm.miss": lambda fx: {
            "state": fx.node.term_states[0], "scan": fx.last.scan, "node": fx.node},
        "tracking.behavior_term.BehaviorTerm.score_children": lambda fx: {
            "calls": [(k.parent.term_states[0], k.row, k.node) for k in fx.last.kids],
            "scan": fx.last.scan},
        "tracking.behavior_term.BehaviorTerm.same_state": lambda fx: {
            "a": fx.node.term_states[0], "b": fx.node.term_states[0]},
        # two windows' terms as one (the constructor's example): a state per term
        "tracking.behavior_term.BehaviorExperts.birth": lambda fx: {
            "scan": fx.last.scan, "index": 0, "node": fx.node},
        "tracking.behavior_term.BehaviorExperts.update": lambda fx: {
            "state": (fx.node.term_states[0],) * 2, "scan": fx.last.scan, "index": 0,
            "node": fx.node},
        "tracking.behavior_term.BehaviorExperts.miss": lambda fx: {
            "state": (fx.node.term_states[0],) * 2, "scan": fx.last.scan, "node": fx.node},
        "tracking.behavior_term.BehaviorExperts.score_children": lambda fx: {
            "calls": [((k.parent.term_states[0],) * 2, k.row, k.node) for k in fx.last.kids],
            "scan": fx.last.scan},
        "tracking.behavior_term.BehaviorExperts.same_state": lambda fx: {
            "a": (fx.node.term_states[0],) * 2, "b": (fx.node.term_states[0],) * 2},
        "tracking.behavior_term.BehaviorExperts.behavior_state": lambda fx: {
            "state": (fx.node.term_states[0],) * 2},
        "tracking.behavior_term.BehaviorTerm.step": lambda fx: {
            "posterior": np.array([0.5, 0.5]), "times": t_w, "states": s_w},
        "tracking.behavior_term.WindowSmoother": lambda fx: {
            "motion": ConstantVelocity(noise_intensity=5.0), "filter_motion": DampedVelocity()},
        "tracking.behavior_term.WindowSmoother.from_reading": lambda fx: {
            "reading": fx.models.get(features="persistence", window=10.0).reading,
            "filter_motion": DampedVelocity()},
        "tracking.behavior_term.WindowSmoother.node_speeds": lambda fx: {
            "nodes": [fx.node], "window": 8.0},
        "tracking.behavior_term.WindowSmoother.window_speeds": lambda fx: {
            "dt": 0.5, "means": fx.history.means[None], "covariances":
            fx.history.covariances[None]},
        "tracking.behavior_term.window_speeds": lambda fx: {
            "times": t_w, "states": s_w, "window": 10.0, "n_samples": 21},
        "tracking.scoring.TypeTerm": lambda fx: {"confusion": [[0.9, 0.1], [0.2, 0.8]]},
        "tracking.scoring.MultiRateTerm": lambda fx: {"update_interval": 5.0, "window": 10.0},
        "tracking.scoring.WeightedTerms": lambda fx: {
            "terms": [TypeTerm(confusion=[[0.9, 0.1], [0.2, 0.8]])] * 2, "weights": [0.25, 0.75]},
        "tracking.behavior_term.BehaviorExperts": lambda fx: {
            "terms": [BehaviorTerm(model=fx.models.get(features="persistence", window=w),
                                   filter_motion=DampedVelocity()) for w in (5.0, 10.0)],
            "weights": [0.5, 0.5]},
        # the smoother on a real node's history
        "tracking.smoother.History": lambda fx: fx.history._asdict(),
        "tracking.smoother.history_moments": lambda fx: {"node": fx.node, "window": 10.0},
        "tracking.smoother.measurement_information": lambda fx: {
            **fx.history._asdict(), "filter_motion": DampedVelocity()},
        "tracking.smoother.smooth": lambda fx: {
            **fx.history._asdict(), "motion": ConstantVelocity(noise_intensity=5.0),
            "filter_motion": DampedVelocity()},
        "tracking.smoother.smooth_batch": lambda fx: {
            "dt": 0.5, "means": fx.history.means[None],
            "covariances": fx.history.covariances[None],
            "motion": ConstantVelocity(noise_intensity=5.0), "filter_motion": DampedVelocity()},
        "tracking.smoother.smooth_node_windows": lambda fx: {
            "nodes": [fx.node], "window": 8.0, "motion": ConstantVelocity(noise_intensity=5.0),
            "filter_motion": DampedVelocity()},
        "tracking.smoother.smooth_nodes": lambda fx: {
            "nodes": [fx.node], "window": 8.0, "motion": ConstantVelocity(noise_intensity=5.0),
            "filter_motion": DampedVelocity()},
        # the SRIF's batches
        "tracking.srif.predict_batch": lambda fx: {
            "R": fx.last.pred.R[:3], "z": fx.last.pred.z[:3],
            "transition": ConstantVelocity().transition(0.5),
            "noise_covariance": ConstantVelocity().covariance(0.5)},
        "tracking.srif.predict_batch_factored": lambda fx: dict(zip(
            ("transition_inverse", "noise_root"), __import__(
                "topotrack.tracking.srif", fromlist=["x"]).predict_factors(
                ConstantVelocity().transition(0.5), ConstantVelocity().covariance(0.5)),
            strict=True), R=fx.last.pred.R[:3], z=fx.last.pred.z[:3]),
        "tracking.srif.update_nonlinear_batch": lambda fx: {
            "R": fx.last.pred.R[:3], "z": fx.last.pred.z[:3],
            "measurements": fx.last.pred.mean[:3, :2] + 0.5},
        "tracking.srif.stacked_covariances": lambda fx: {
            "states": [from_moments(np.zeros(4), P), from_moments(np.ones(4), 2.0 * P)]},
        "tracking.murty.k_best_assignments": lambda fx: {
            "cost": np.array([[1.0, 2.0, np.inf], [2.0, 4.0, 1.0]]), "k": 3},
        "tracking.contracts.check_part": lambda fx: {
            "value": ConstantVelocity(), "protocol": __import__(
                "topotrack.tracking.contracts", fromlist=["x"]).MotionModel, "name": "value"},
        # scans and verdicts
        "tracking.measurements.simulate_scans": lambda fx: (lambda truth: {
            "times": truth.times, "positions": truth.positions, "sensor": __import__(
                "topotrack.tracking", fromlist=["x"]).AirborneEOSensor(), "seed": 0})(
            __import__("topotrack.tracking", fromlist=["x"]).crossing_truth(duration=4.0,
                                                                            dt=0.5)),
        "tracking.metrics.HistoryJudge": lambda fx: {
            "scans": fx.trial[2], "t_before": __import__(
                "topotrack.experiments.intersection_trial", fromlist=["x"]).stop_time(
                fx.trial[0]), "t_after": fx.trial[0].t_intersection, "n_vehicles": 2},
        "tracking.metrics.HistoryJudge.verdict": lambda fx: {
            "tracks": fx.runs["kinematic"].best_tracks[-1]},
        "tracking.metrics.detection_holders": lambda fx: {
            "tracks": fx.runs["kinematic"].best_tracks[-1], "scans": fx.trial[2]},
        "tracking.metrics.history_verdict": lambda fx: {
            "tracks": fx.runs["kinematic"].best_tracks[-1], "scans": fx.trial[2],
            "t_before": __import__("topotrack.experiments.intersection_trial",
                                   fromlist=["x"]).stop_time(fx.trial[0]),
            "t_after": fx.trial[0].t_intersection, "n_vehicles": 2},
        "tracking.metrics.track_history": lambda fx: {"node": fx.node},
        "tracking.sensor.PlanarTerrain.height": lambda fx: {"x": S[:, 0], "y": S[:, 1]},
        "tracking.sensor.PlanarTerrain.gradient": lambda fx: {"x": S[:, 0], "y": S[:, 1]},
    }
    # every score term's methods (the base ScoreTerm's defaults, TypeTerm, MultiRateTerm)
    for term in ("ScoreTerm", "TypeTerm", "MultiRateTerm", "WeightedTerms"):
        label = f"tracking.scoring.{term}"
        state = {"ScoreTerm": lambda fx: None, "TypeTerm": lambda fx: np.array([0.5, 0.5]),
                 "MultiRateTerm": lambda fx: (fx.node.time, None),
                 "WeightedTerms": lambda fx: (np.array([0.5, 0.5]), np.array([0.5, 0.5]))}[term]
        calls[f"{label}.birth"] = lambda fx: {"scan": _typed_scan(fx), "index": 0,
                                              "node": fx.node}
        calls[f"{label}.update"] = lambda fx, state=state: {
            "state": state(fx), "scan": _typed_scan(fx), "index": 0, "node": fx.node}
        calls[f"{label}.miss"] = lambda fx, state=state: {
            "state": state(fx), "scan": _typed_scan(fx), "node": fx.node}
        calls[f"{label}.score_children"] = lambda fx, state=state: {
            "calls": [(state(fx), 0, fx.node), (state(fx), -1, fx.node)],
            "scan": _typed_scan(fx)}
        calls[f"{label}.same_state"] = lambda fx, state=state: {"a": state(fx),
                                                                "b": state(fx)}
    # the sensors' methods on ground states at t = 0
    for sensor, cls in (("sensor", "AirborneEOSensor"), ("planar", "CartesianSensor"),
                        ("planar", "RangeBearingSensor")):
        label = f"tracking.{sensor}.{cls}"
        Z = lambda cls=cls: getattr(__import__("topotrack.tracking", fromlist=["x"]),  # noqa: E731
                                    cls)().measure(S, 0.0)
        zname = "measurement" if cls == "AirborneEOSensor" else "measurements"
        for method in ("measure", "jacobian"):
            calls[f"{label}.{method}"] = lambda fx: {"states": S, "t": 0.0}
        for method in ("compiled_model", "footprint_box", "platform_position", "volume"):
            calls[f"{label}.{method}"] = lambda fx: {"t": 0.0}
        calls[f"{label}.back_project"] = lambda fx, Z=Z, zname=zname: {zname: Z(), "t": 0.0}
        calls[f"{label}.residual"] = lambda fx, Z=Z: {"measured": Z(), "predicted": Z() + 1e-4}
        calls[f"{label}.simulate"] = lambda fx: {"points": S[:, :2], "t": 0.0, "rng": _rng()}
        calls[f"{label}.sample_clutter"] = lambda fx: {"t": 0.0, "rng": _rng()}
        calls[f"{label}.measure_points"] = lambda fx: {"xy": S[:, :2], "t": 0.0}
    return calls


def _stonesoup_calls():
    """The Stone Soup bridge's, peers' and scenario's entries of :data:`CALLS`: on one real
    scenario (:attr:`Fixtures._ss`: its detections, runs and records)."""
    import datetime

    def gnn(fx):
        return fx.ss.runs["Stone Soup GNN"]

    def model(fx):
        return fx.ss.conv.detections[0][0].measurement_model

    def track(fx):
        """The GNN's longest output track (a Stone Soup Track)."""
        return max(gnn(fx).tracks, key=lambda tr: (len(tr.states), str(tr.id)))

    def eb():
        from topotrack.tracking.stonesoup import ElevationBearingSensor

        return ElevationBearingSensor(
            platform_times=[0.0, 10.0],
            platform_positions=[[4000.0, 0.0, 3000.0], [0.0, 4000.0, 3000.0]],
            covariance=np.eye(2) * 1e-8)

    S = _ground_states()
    eb_label = "tracking.stonesoup.ElevationBearingSensor"
    hyp_label = "tracking.stonesoup_behavior.BehaviorHypothesiser"
    return {
        **{f"{eb_label}.{m}": (lambda fx: {"states": S, "t": 5.0}) for m in ("measure",
                                                                             "jacobian")},
        **{f"{eb_label}.{m}": (lambda fx: {"t": 5.0}) for m in ("footprint_box",
                                                                "platform_position", "volume")},
        f"{eb_label}.back_project": lambda fx: {"measurements": eb().measure(S, 5.0), "t": 5.0},
        f"{eb_label}.residual": lambda fx: {"measured": eb().measure(S, 5.0),
                                            "predicted": eb().measure(S, 5.0) + 1e-6},
        f"{eb_label}.simulate": lambda fx: {"points": S[:, :2], "t": 5.0, "rng": _rng()},
        f"{eb_label}.sample_clutter": lambda fx: {"t": 5.0, "rng": _rng()},
        f"{hyp_label}.hypothesise": lambda fx: {
            "track": track(fx), "detections": set(),
            "timestamp": track(fx).timestamp + datetime.timedelta(seconds=0.5)},
        f"{hyp_label}.track_behavior": lambda fx: {"track": track(fx)},
        f"{hyp_label}.stored_behavior": lambda fx: {"track": track(fx)},
        "tracking.stonesoup.ConvertedScans": lambda fx: _fields(fx.ss.conv),
        "tracking.stonesoup.ElevationBearingSensor": lambda fx: {
            "platform_times": [0.0, 10.0],
            "platform_positions": [[4000.0, 0.0, 3000.0], [0.0, 4000.0, 3000.0]],
            "covariance": np.eye(2) * 1e-8},
        "tracking.stonesoup.HistoryNode": lambda fx: _fields(gnn(fx).nodes[0]),
        "tracking.stonesoup.StoneSoupMetrics": lambda fx: fx.ss.runs["Stone Soup GNN"]
        .metrics._asdict(),
        "tracking.stonesoup.clutter_of": lambda fx: {"simulator": (lambda sim: (
            [None for _ in sim], sim)[1])(fx.ss_simulator)},
        "tracking.stonesoup.detections_from_scans": lambda fx: {
            "scans": fx.ss.conv.scans[:6], "sensor": fx.ss.conv.sensor},
        "tracking.stonesoup.nodes_from_tracks": lambda fx: {
            "tracks": gnn(fx).tracks, "converted": fx.ss.conv},
        "tracking.stonesoup.paths_from_truth": lambda fx: {
            "times": fx.ss.frames[:10], "positions": np.zeros((2, 10, 2))},
        "tracking.stonesoup.scans_from_detections": lambda fx: {
            "detections": list(zip(fx.ss.conv.timestamps[:6], map(set, fx.ss.conv
                                                                  .detections[:6]),
                                   strict=True)),
            "clutter_rate": 2.0, "clutter_volume": 600.0**2},
        "tracking.stonesoup.sensor_from_stonesoup": lambda fx: {"model": model(fx),
                                                                "clutter_rate": 2.0},
        "tracking.stonesoup.stonesoup_measurement_model": lambda fx: {
            "sensor": fx.ss.conv.sensor},
        "tracking.stonesoup.stonesoup_metrics": lambda fx: {"tracks": gnn(fx).tracks,
                                                            "paths": fx.ss.conv.paths},
        "tracking.stonesoup.stonesoup_state": lambda fx: {"mean": np.array([1.0, 2.0, 3.0,
                                                                            4.0])},
        "tracking.stonesoup.track_order": lambda fx: {"track": min(gnn(fx).tracks, key=len)},
        "tracking.stonesoup.tracks_from_nodes": lambda fx: {"nodes": gnn(fx).nodes,
                                                            "converted": fx.ss.conv},
        "tracking.stonesoup.tracks_from_results": lambda fx: {"results": fx.runs[
            "kinematic"].results},
        "tracking.stonesoup.truth_positions": lambda fx: {
            "paths": fx.ss.conv.paths, "times": fx.ss.frames[:10],
            "start": datetime.datetime(2026, 1, 1)},
        "tracking.stonesoup_behavior.BehaviorHypothesiser": lambda fx: dict(zip(
            ("hypothesiser", "updater"), fx.ss_hypothesiser, strict=True),
            behavior=_paper_tracker(fx).terms[0]),
        "tracking.stonesoup_behavior.TrackBehavior": lambda fx: {
            "last_update": None, "posterior": np.array([0.5, 0.5])},
        "experiments.stonesoup_peers.PeerRun": lambda fx: {
            "frames": [], "nodes": gnn(fx).nodes, "tracks": gnn(fx).tracks, "seconds": 1.0,
            "converted": fx.ss.conv},
        "experiments.stonesoup_peers.PeerSettings": lambda fx: {
            "kind": "GNN", "motion_noise": 3.0, "prob_detect": 0.9},
        "experiments.stonesoup_peers.measurement_of": lambda fx: {
            "detection": next(iter(fx.ss.conv.detections[0])), "sensor": fx.ss.conv.sensor},
        "experiments.stonesoup_peers.run_peer": lambda fx: {
            "scans": fx.ss.conv, "sensor": None, "settings": __import__(
                "topotrack.experiments.stonesoup_peers", fromlist=["x"]).PeerSettings(
                kind="GNN", motion_noise=3.0, prob_detect=0.9)},
        "experiments.stonesoup_scenario.ScenarioRun": lambda fx: _fields(gnn(fx)),
        "plotting.stonesoup.plot_scenario_scores": lambda fx: {"records": fx.ss.records},
        "plotting.stonesoup.plot_scenario_tracks": lambda fx: {
            "runs": fx.ss.runs, "truth_xy": fx.ss.trial.positions[:, :, :2]},
    }


CALLS.update(_tracker_calls())
# the oracle term is a BehaviorTerm: its methods take the same calls
CALLS.update({f"experiments.oracle.OracleBehaviorTerm.{m}": CALLS[
    f"tracking.behavior_term.BehaviorTerm.{m}"] for m in (
    "birth", "update", "miss", "score_children", "same_state", "step")})
CALLS.update(_stonesoup_calls())

INSTANCES = {
    "features.BinnedDiagram": lambda fx: fx.binner,
    "models.PoissonNB": lambda fx: fx.poisson,
    "behavior_model.BehaviorModel": lambda fx: fx.models.get(features="persistence",
                                                             window=10.0),
    "experiments.baselines.PersistenceImages": lambda fx: __import__(
        "topotrack.experiments.baselines", fromlist=["x"]).PersistenceImages(
            resolution=4).fit(fx.diagrams["speed"]),
}
INSTANCES.update({
    "tracking.behavior_term.BehaviorTerm": lambda fx: _paper_tracker(fx).terms[0],
    "tracking.behavior_term.WindowSmoother": lambda fx: _paper_tracker(fx).terms[0].smoother,
    "tracking.filter.TwoModeFilter": lambda fx: _paper_tracker(fx).filter,
    "tracking.management.TrackManagement": lambda fx: _paper_tracker(fx).management,
    "tracking.association.Association": lambda fx: _paper_tracker(fx).association,
    "tracking.labels.OutputLabels": lambda fx: _paper_tracker(fx).labels,
    "tracking.hypotheses.TrackNode": lambda fx: fx.node,
    "tracking.hypotheses.NodeBlock": lambda fx: fx.last.step.block,
    "tracking.stopped.ModeStates": lambda fx: fx.last.step.block.modes,
    "tracking.srif.InformationState": lambda fx: fx.node.info,
})
"""The instance whose methods are fuzzed, where the constructor's (unfitted) one cannot
answer them (the tracker's parts: those of a fresh paper tracker, whose methods the examples
of :func:`_tracker_calls` fit; its nodes and blocks: real ones of the last scan)."""

for _label in ("log_likelihood", "predict", "predict_joint_log_proba", "predict_log_proba",
               "predict_proba"):
    CALLS[f"models.PoissonNB.{_label}"] = lambda fx: {"X": fx.counts}
CALLS["models.PoissonNB.score"] = lambda fx: {"X": fx.counts, "y": fx.y}
CALLS["features.BinnedDiagram.get_feature_names_out"] = lambda fx: {}
for _label in ("log_likelihood", "predict_proba", "tempered_log_likelihood", "transform"):
    CALLS[f"behavior_model.BehaviorModel.{_label}"] = lambda fx: {
        "speeds": fx.signals["speed"][:, :21]}  # the 10 s model at 2 Hz: 21 speeds


def _methods(instance):
    """The public methods of an instance that are fuzzed (not scikit-learn's plumbing)."""
    return [(attr, method) for attr, method in inspect.getmembers(instance, inspect.ismethod)
            if not attr.startswith("_") and attr not in ("fit", "get_params", "set_params",
                                                         "get_metadata_routing")
            and not attr.startswith("set_")]  # fmt: skip


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--call-timeout", type=float, default=5.0, help="seconds per call")
    parser.add_argument("--budget", type=float, default=20.0, help="seconds per function")
    parser.add_argument("--show", type=int, default=5, help="examples of each outcome")
    parser.add_argument("--modules", default="", help="only these modules (comma-separated "
                                                      "prefixes, without 'topotrack.')")
    args = parser.parse_args(argv)
    only = tuple(m.strip() for m in args.modules.split(",") if m.strip())
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    signal.signal(signal.SIGALRM, _alarm)
    examples_ = examples()
    import topotrack

    print(f"topotrack from {Path(topotrack.__file__).parent}")
    table, shown, unreached, left_out = {}, collections.defaultdict(list), [], []
    unchecked = []
    total_start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="fuzz-api-") as tmp:
        cwd = os.getcwd()
        os.chdir(tmp)
        fixtures = Fixtures(Path(tmp))
        try:
            for module in modules():
                short = module.__name__.removeprefix("topotrack.")
                if only and not short.startswith(only):
                    continue
                counts = collections.Counter()
                for name in module.__all__:
                    obj = getattr(module, name, None)
                    if getattr(obj, "__module__", None) != module.__name__ or not callable(obj):
                        continue
                    label = f"{short}.{name}"
                    if name in LEFT_OUT.get(module.__name__, {}):
                        counts["left out"] += 1
                        left_out.append((label, LEFT_OUT[module.__name__][name]))
                        continue
                    if getattr(obj, "_is_protocol", False):
                        counts["left out"] += 1
                        left_out.append((label, PROTOCOL))
                        continue
                    instance = fuzz_callable(label, obj, counts, examples_, args.call_timeout,
                                             args.budget, shown, unreached, fixtures, unchecked)
                    plt.close("all")
                    if not inspect.isclass(obj):
                        continue
                    if label in INSTANCES:
                        try:
                            instance = INSTANCES[label](fixtures)
                        except Exception as err:  # noqa: BLE001 - reported, the run goes on
                            unreached.append((f"{label} (its methods)", f"no instance: "
                                              f"{type(err).__name__}: {str(err)[:120]}"))
                            instance = None
                    if instance is None:
                        continue
                    for attr, method in _methods(instance):
                        if attr in LEFT_OUT.get(f"{module.__name__}.{name}", {}):
                            counts["left out"] += 1
                            left_out.append((f"{label}.{attr}",
                                             LEFT_OUT[f"{module.__name__}.{name}"][attr]))
                            continue
                        fuzz_callable(f"{label}.{attr}", method, counts, examples_,
                                      args.call_timeout, args.budget, shown, unreached,
                                      fixtures, unchecked)  # fmt: skip
                        plt.close("all")
                table[short] = counts
        finally:
            os.chdir(cwd)
    columns = ("reached", "not reached", "unchecked", *KINDS, "skipped")
    width = max(len(m) for m in table) + 2
    print(f"\n{'module':<{width}}" + "".join(f"{c:>12}" for c in columns))
    total = collections.Counter()
    for module, counts in table.items():
        total.update(counts)
        print(f"{module:<{width}}" + "".join(f"{counts[c]:>12}" for c in columns))
    print(f"{'TOTAL':<{width}}" + "".join(f"{total[c]:>12}" for c in columns))
    calls = sum(total[k] for k in KINDS)
    print(f"\n{calls} bad calls on {total['reached']} callables reached "
          f"({total['unchecked']} of them unchecked, {total['not reached']} not reached, "
          f"{total['left out']} left out) in "
          f"{time.perf_counter() - total_start:.0f} s")
    for kind in KINDS[1:]:
        if shown[kind]:
            print(f"\n-- {kind} ({len(shown[kind])}), first {args.show}:")
            for line in shown[kind][: args.show]:
                print("   " + line)
    if unreached:
        print(f"\n-- not reached ({len(unreached)}):")
        for label, why in unreached:
            print(f"   {label}: {why}")
    if unchecked:
        print(f"\n-- unchecked ({len(unchecked)}): reached, bad calls not made")
        for label, why in unchecked:
            print(f"   {label}: {why}")
    if left_out:
        print(f"\n-- left out ({len(left_out)}):")
        for label, why in left_out:
            print(f"   {label}: {why}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
