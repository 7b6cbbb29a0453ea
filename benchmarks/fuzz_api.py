"""Fuzz of the public API: every name in every module's ``__all__``, called with bad input.

Run ``PYTHONPATH=. python benchmarks/fuzz_api.py [--call-timeout 5] [--budget 20] [--show K]``
from the repository root (``PYTHONPATH`` picks the checkout to measure: point it at another
worktree to measure that one).

How it works:

1. Every public module of ``topotrack`` (not ``__main__``, not ``_private``) is imported
   and every name of its ``__all__`` that it defines itself is taken: functions, classes
   (their constructor) and the public methods of an instance of each class that can be
   built.
2. A **valid call** is made first, from example arguments chosen by parameter name
   (:data:`EXAMPLES`: ``times`` a 1-D increasing array, ``diagram`` an (n, 2) array, ``seed``
   0...) and each parameter's default. A name whose valid call fails or takes longer than
   ``--call-timeout`` seconds is *not reached* and counted apart.
3. Each parameter is then replaced, one at a time, by **bad values** derived from its
   valid value (:func:`mutations`): for a number NaN, +inf, -1, 0, 2.5 where an integer
   was, 1e300, the number as a string, a bool; for an array the array with a NaN, with an
   inf, empty, with an extra axis, reversed (if increasing), as strings, as bools, as
   objects; for a bool the string ``"no"`` and 1; for a string an integer and ``""``.
   A mutation equal to the valid value is skipped.
4. Each bad call is classified:

   ``clear``      a ``ValueError``/``TypeError`` whose message names the parameter;
   ``vague``      an exception raised in topotrack code that does not name it;
   ``internal``   an ``IndexError``, ``KeyError``, ``ZeroDivisionError``, ``AttributeError``,
                  ``UnboundLocalError``, ``AssertionError`` or ``RecursionError`` (a traceback
                  type, wherever raised);
   ``numpy``      an error raised inside NumPy, SciPy, scikit-learn... that does not name it;
   ``nan``        no error, and the result holds NaN or inf where the valid call's did not;
   ``accepted``   no error otherwise (the bad value was taken: a silent coercion, or a value
                  that is in fact valid there, e.g. -1 for ``n_jobs``);
   ``hang``       no answer within ``--call-timeout`` seconds (SIGALRM), twice (the first
                  call of a compiled path includes its compilation).

Per function at most ``--budget`` seconds are spent; calls left over are counted as
``skipped``. Side effects are confined: the script runs in a temporary working folder and
leaves out the names that write into the repository or run notebooks (:data:`LEFT_OUT`).
The counts by module go to stdout, then the ``--show`` first non-clear outcomes of each kind.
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
    "topotrack.reproduce": {"reproduce", "refresh_outputs", "run_notebook"},
    "topotrack.datasets": {"update_manifest_section", "write_behavior_dataset",
                           "regenerate_behavior_dataset"},
    "topotrack.report": {"write_reproduction_report"},
    "topotrack.experiments.behavior_training": {"fit_behavior_models", "main"},
}


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang


def _rng():
    return np.random.default_rng(0)


def examples():
    """Valid example arguments by parameter name (a guess per name, not per function)."""
    from topotrack.tracking import AirborneEOSensor, ConstantVelocity, SpeedDetectionModel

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
    from types import SimpleNamespace as NS

    from topotrack.tracking import from_moments

    results = [NS(time=float(t), tracks=[NS(track_id=1, state=np.array([10.0 * t, 0, 10, 0]),
                                            confirmed=True)]) for t in times]  # fmt: skip
    return {
        "state": from_moments(np.zeros(4), P), "results": results,
        "measurement_function": lambda x: np.asarray(x)[..., :2],
        "jacobian": lambda x: np.broadcast_to(np.eye(2, 4), np.shape(x)[:-1] + (2, 4)),
        "truth": np.zeros((1, times.size, 2)), "frames": [{1: np.zeros(2)}] * times.size,
        "states": [from_moments(np.zeros(4), P)] * 2, "dts": np.full(3, 0.5),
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
        "rows": records, "sensor": AirborneEOSensor(), "motion": ConstantVelocity(),
        "detection": SpeedDetectionModel(), "mean": np.zeros(4), "cov": P, "covariance": P,
        "means": np.zeros((3, 4)), "covariances": np.stack([P] * 3), "R": R, "z": np.zeros(4),
        "transition": ConstantVelocity().transition(0.5), "noise_covariance":
        ConstantVelocity().covariance(0.5), "measurement": np.array([np.pi, -0.6]),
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


def _valid_arguments(function, table):
    """``(parameters, kwargs)`` for a valid call, or None if a required name has no example."""
    try:
        sig = inspect.signature(function)
    except (TypeError, ValueError):
        return None
    params, kwargs = [], {}
    for p in sig.parameters.values():
        if p.name == "self" or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        if p.default is not p.empty:
            params.append((p.name, p.default))
            continue
        if p.name not in table:
            return None
        kwargs[p.name] = table[p.name]
        params.append((p.name, table[p.name]))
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


def fuzz_callable(label, function, counts, examples_, timeout, budget, shown):
    """Fuzz one callable; add its outcomes to ``counts``; return the valid result or None."""
    found = _valid_arguments(function, examples_)
    if found is None:
        counts["not reached"] += 1
        return None
    params, kwargs = found
    valid, err = _call(function, (), kwargs, timeout)
    if err is not None:
        counts["not reached"] += 1
        return None
    counts["reached"] += 1
    valid_bad = _has_bad(valid)
    start = time.perf_counter()
    for pname, good in params:
        for what, bad in mutations(good):
            if _same(bad, good):
                continue
            if time.perf_counter() - start > budget:
                counts["skipped"] += 1
                continue
            args = dict(kwargs, **{pname: bad})
            result, err = _call(function, (), args, timeout)
            if isinstance(err, Hang):  # once more: the first call of a path may compile it
                result, err = _call(function, (), args, timeout)
            if err is None:
                kind = "nan" if (not valid_bad and _has_bad(result)) else "accepted"
            else:
                kind = _classify(err, pname, err.__traceback__)
            counts[kind] += 1
            if kind != "clear":
                text = "" if err is None else f": {type(err).__name__}: {str(err)[:90]}"
                shown[kind].append(f"{label}({pname}={what}){text}")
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


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--call-timeout", type=float, default=5.0, help="seconds per call")
    parser.add_argument("--budget", type=float, default=20.0, help="seconds per function")
    parser.add_argument("--show", type=int, default=5, help="examples of each outcome")
    args = parser.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    signal.signal(signal.SIGALRM, _alarm)
    examples_ = examples()
    import topotrack

    print(f"topotrack from {Path(topotrack.__file__).parent}")
    table, shown = {}, collections.defaultdict(list)
    total_start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="fuzz-api-") as tmp:
        cwd = os.getcwd()
        os.chdir(tmp)
        try:
            for module in modules():
                counts = collections.Counter()
                for name in module.__all__:
                    obj = getattr(module, name, None)
                    if getattr(obj, "__module__", None) != module.__name__ or not callable(obj):
                        continue
                    if name in LEFT_OUT.get(module.__name__, ()):
                        counts["left out"] += 1
                        continue
                    label = f"{module.__name__.removeprefix('topotrack.')}.{name}"
                    instance = fuzz_callable(label, obj, counts, examples_, args.call_timeout,
                                             args.budget, shown)  # fmt: skip
                    plt.close("all")
                    if inspect.isclass(obj) and instance is not None:
                        for attr, method in inspect.getmembers(instance, inspect.ismethod):
                            if attr.startswith("_") or attr in ("fit", "get_params",
                                                                "set_params"):
                                continue
                            fuzz_callable(f"{label}.{attr}", method, counts, examples_,
                                          args.call_timeout, args.budget, shown)  # fmt: skip
                            plt.close("all")
                table[module.__name__.removeprefix("topotrack.")] = counts
        finally:
            os.chdir(cwd)
    columns = ("reached", "not reached", *KINDS, "skipped")
    width = max(len(m) for m in table) + 2
    print(f"\n{'module':<{width}}" + "".join(f"{c:>12}" for c in columns))
    total = collections.Counter()
    for module, counts in table.items():
        total.update(counts)
        print(f"{module:<{width}}" + "".join(f"{counts[c]:>12}" for c in columns))
    print(f"{'TOTAL':<{width}}" + "".join(f"{total[c]:>12}" for c in columns))
    calls = sum(total[k] for k in KINDS)
    print(f"\n{calls} bad calls on {total['reached']} callables reached "
          f"({total['not reached']} not reached, {total['left out']} left out) in "
          f"{time.perf_counter() - total_start:.0f} s")
    for kind in KINDS[1:]:
        if shown[kind]:
            print(f"\n-- {kind} ({len(shown[kind])}), first {args.show}:")
            for line in shown[kind][: args.show]:
                print("   " + line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
