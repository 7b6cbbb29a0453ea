"""The Monte Carlo study: paired tracking trials over a grid of parameters, and their statistics.

The paper's fig26 (section "The Improved Tracker"): association performance
through the intersection against the angular measurement noise, 100 trials per
noise level, with and without topological (behavior) features, with error bars.
:func:`monte_carlo` runs any trial function over a grid of parameters (the noise
levels; also clutter density or the detection curve) times a set of trial
seeds, serially, on all local cores (joblib) or on a Dask cluster, with the same
table on every backend, and caches every trial in its own small file so that an
interrupted sweep resumes where it stopped. The statistics:

* :func:`summarize_trials`: success rate per level and tracker with its Wilson
  interval (:func:`~topotrack.experiments.evaluation.wilson_interval`);
* :func:`paired_comparison`: the paired 2x2 table per level, McNemar's exact
  test and Newcombe's interval for the paired difference of success rates;
* :func:`threshold_crossing`: for each tracker the noise level at which its
  success rate falls below a threshold, with a bootstrap interval over trials.

A trial function has the signature ``trial(seed, **parameters) -> list[dict]``:
one call is one paired trial (the same truth and measurements for every
tracker variant), one flat record per tracker with at least ``tracker`` and
``correct``; it must be deterministic in its arguments except for the keys in
:data:`NONDETERMINISTIC`. :func:`example_trial` is a cheap stand-in of that
shape for tests and benchmarks; the real one is
``topotrack.experiments.intersection:run_intersection_trial``.
"""

from __future__ import annotations

import csv
import dataclasses
import hashlib
import importlib
import inspect
import json
import math
import os
import time
from collections.abc import Mapping, Sequence
from itertools import product
from numbers import Integral, Real
from pathlib import Path

import numpy as np
from scipy import stats
from tqdm.auto import tqdm

from topotrack import paths
from topotrack.experiments.evaluation import wilson_interval

__all__ = [
    "BACKENDS",
    "add_cli_arguments",
    "DEFAULT_TRIAL",
    "NONDETERMINISTIC",
    "deterministic_view",
    "detection_trial",
    "example_trial",
    "mcnemar_exact",
    "monte_carlo",
    "newcombe_paired_interval",
    "paired_comparison",
    "run_cli",
    "summarize_trials",
    "table_digest",
    "threshold_crossing",
    "trial_seeds",
    "write_csv",
]

DEFAULT_TRIAL = "topotrack.experiments.intersection:run_intersection_trial"
"""The paired intersection trial of notebook 04, by name (importable by workers)."""

BACKENDS = ("serial", "joblib", "dask")
"""Execution backends of :func:`monte_carlo`."""

NONDETERMINISTIC = ("runtime",)
"""Record keys allowed to differ between two runs of the same trial (wall-clock times)."""

DEFAULT_CACHE_DIR = paths.BUILD_DIR / "montecarlo"
"""Where trial results are cached by default (inside the git-ignored ``build/``)."""

_CACHE_FORMAT = 1


# --------------------------------------------------------------------------- the stand-in trial


def example_trial(
    seed,
    *,
    sigma_angle=100e-6,
    clutter_rate=0.0,
    trackers=("kinematic", "behavior"),
    scale_kinematic=300e-6,
    scale_behavior=900e-6,
    cost=0,
):
    """A cheap, deterministic stand-in for a paired tracking trial (tests and benchmarks).

    One uniform draw :math:`u` from ``seed`` is shared by every tracker (the
    pairing); tracker :math:`m` is right when

    .. math::

        u < \\frac{e^{-\\lambda}}{1 + (\\sigma / s_m)^3},

    with :math:`\\sigma` = ``sigma_angle``, :math:`s_m` = ``scale_kinematic`` or
    ``scale_behavior`` and the clutter rate :math:`\\lambda` = ``clutter_rate``.
    So a tracker with a larger scale is right whenever one with a smaller scale
    is. This is a toy with the record shape of the real trial, not a model of
    tracking.

    Parameters
    ----------
    seed : int
        Trial seed.
    sigma_angle : float, default=100e-6
        Angular noise (radians).
    clutter_rate : float, default=0.0
        Clutter rate (any non-negative number).
    trackers : sequence of {"kinematic", "behavior"}, default=("kinematic", "behavior")
        The tracker variants, one record each.
    scale_kinematic, scale_behavior : float, default=300e-6, 900e-6
        :math:`s_m`, the noise at which tracker :math:`m` is right half the time.
    cost : int, default=0
        Busy work per tracker (matrix products of size 64), to give benchmarks a load.

    Returns
    -------
    list of dict
        One record per tracker: ``seed``, ``sigma_angle``, ``clutter_rate``,
        ``tracker``, ``correct``, ``id_switches``, ``idf1``, ``correction_time``,
        ``position_rmse``, ``runtime``.

    Examples
    --------
    >>> [(r["tracker"], r["correct"]) for r in example_trial(0, sigma_angle=500e-6)]
    [('kinematic', False), ('behavior', True)]
    """
    rng = np.random.default_rng(seed)
    u, jitter = rng.random(2)
    scales = {"kinematic": scale_kinematic, "behavior": scale_behavior}
    records = []
    for name in trackers:
        if name not in scales:
            raise ValueError(f"trackers must name 'kinematic' or 'behavior'; got {name!r}")
        start = time.perf_counter()
        work = np.eye(64)
        for _ in range(int(cost)):
            work = np.tanh(work @ work)
        p = math.exp(-clutter_rate) / (1.0 + (sigma_angle / scales[name]) ** 3)
        correct = bool(u < p)
        records.append(
            {
                "seed": int(seed),
                "sigma_angle": float(sigma_angle),
                "clutter_rate": float(clutter_rate),
                "tracker": name,
                "correct": correct,
                "id_switches": 0 if correct else 1,
                "idf1": float(1.0 - 0.5 * (not correct) * jitter),
                "correction_time": float(5.0 + 10.0 * jitter) if correct else math.nan,
                "position_rmse": float(5000.0 * sigma_angle * (1.0 + jitter)),
                "runtime": time.perf_counter() - start,
            }
        )
    return records


def detection_trial(seed, *, v_ref, p_min=0.02, p_max=0.95, **kwargs):
    """The intersection trial with the detection curve set by plain numbers (for sweeps).

    Runs ``run_intersection_trial(seed, detection=SpeedDetectionModel(p_max=p_max,
    p_min=p_min, v_ref=v_ref), **kwargs)``: detection probability

    .. math::

        P_D(v) = P_{\\min} + (P_{\\max} - P_{\\min})\\left(1 - e^{-v^2/v_0^2}\\right)

    with :math:`v_0` = ``v_ref`` (m/s), :math:`P_{\\min}` = ``p_min``,
    :math:`P_{\\max}` = ``p_max``. The larger :math:`v_0`, the faster detection
    fails as the vehicles slow for the light (the paper: "sensor detection
    degrades as vehicles slow and stop"; it gives no curve). Each record gains
    ``v_ref``, ``p_min`` and ``p_max``, so the sweep's table has scalar columns.
    """
    from topotrack.experiments.intersection import run_intersection_trial
    from topotrack.tracking import SpeedDetectionModel

    detection = SpeedDetectionModel(p_max=p_max, p_min=p_min, v_ref=v_ref)
    records = run_intersection_trial(seed, detection=detection, **kwargs)
    return [{**r, "v_ref": float(v_ref), "p_min": float(p_min), "p_max": float(p_max)}
            for r in records]


# --------------------------------------------------------------------------- the sweep


def trial_seeds(seed, n_trials):
    """The seeds of trials ``0 .. n_trials - 1``: one child of ``SeedSequence(seed)`` each.

    Every grid point uses the same trial seeds (common random numbers): trial
    :math:`k` sees the same truth at every noise level, so differences between
    levels are not blurred by different scenarios, and the bootstrap of
    :func:`threshold_crossing` resamples whole trials.

    Examples
    --------
    >>> trial_seeds(0, 3) == trial_seeds(0, 5)[:3]
    True
    """
    n_trials = _check_count(n_trials, "n_trials")
    seed = _check_seed(seed)
    children = np.random.SeedSequence(seed).spawn(n_trials)
    return [int(c.generate_state(1, dtype=np.uint32)[0] & 0x7FFFFFFF) for c in children]


def monte_carlo(
    trial=DEFAULT_TRIAL,
    *,
    grid,
    n_trials,
    seed=0,
    trial_kwargs=None,
    backend="joblib",
    n_jobs=-1,
    scheduler=None,
    processes=True,
    timeout=10.0,
    cache_dir=None,
    use_cache=True,
    version="1",
    progress=True,
    csv_path=None,
):
    """Run ``trial`` at every point of ``grid`` for ``n_trials`` seeds; one tidy table.

    For every grid point :math:`g` (the Cartesian product of ``grid``'s value
    lists, first key slowest) and every trial :math:`k < K` = ``n_trials``
    with seed :math:`s_k` from :func:`trial_seeds`, the study calls

    .. math::

        \\texttt{trial}(s_k, \\;**\\texttt{trial\\_kwargs}, \\;**g)

    and labels each returned record with ``trial`` = :math:`k`, ``point`` (the
    index of :math:`g`) and :math:`g`'s values (where the trial did not record
    them itself). The paper's fig26 is ``grid={"sigma_angle": levels}`` with
    :math:`K = 100`.

    Parameters
    ----------
    trial : str or callable, default=DEFAULT_TRIAL
        ``"module:function"``, or a module-level function (workers import it by
        name, so a lambda or a nested function is refused).
    grid : mapping of str to sequence
        Parameter name to its values, each list non-empty, e.g.
        ``{"sigma_angle": [50e-6, 100e-6]}``.
    n_trials : int
        Trials per grid point, at least 1.
    seed : int, default=0
        Root of the trial seeds.
    trial_kwargs : mapping, default=None
        Fixed keyword arguments of every call (they enter the cache key too).
    backend : {"serial", "joblib", "dask"}, default="joblib"
        ``"joblib"``: processes on the local cores; ``"dask"``: a
        ``dask.distributed`` cluster, at ``scheduler`` or a new ``LocalCluster``.
        Every backend returns the same table for the same seeds.
    n_jobs : int, default=-1
        joblib workers, or the LocalCluster's worker count (-1: all cores).
    scheduler : str or distributed.Client, default=None
        Dask only: a scheduler address (``"tcp://host:8786"``) or a connected
        client; ``None`` starts a LocalCluster for this sweep.
    processes : bool, default=True
        Dask LocalCluster only: worker processes (True) or threads (False).
    timeout : float, default=10.0
        Seconds to wait for the scheduler at ``scheduler`` before a
        ``ConnectionError``.
    cache_dir : str or Path, default=None
        One JSON file per trial, named by the SHA-256 of its key: the trial's
        name, ``version``, a fingerprint of the source of the trial's package
        (every ``.py`` file but ``plotting/``: any edit recomputes), the seed and
        every keyword argument. ``None``:
        :data:`DEFAULT_CACHE_DIR`.
    use_cache : bool, default=True
        Read and write the cache (an interrupted sweep then resumes).
    version : str, default="1"
        Part of the cache key: change it to invalidate cached results whose
        code lives outside the trial's package.
    progress : bool, default=True
        Show a tqdm progress bar over trials.
    csv_path : str or Path, default=None
        Also write the table there as CSV.

    Returns
    -------
    list of dict
        All records, in grid-point order, then trial order, then the order the
        trial returned them. A sweep that does not finish raises; it never
        returns part of the table.

    Examples
    --------
    >>> table = monte_carlo(example_trial, grid={"sigma_angle": [1e-4, 5e-4]}, n_trials=2,
    ...                     backend="serial", use_cache=False, progress=False)
    >>> [(r["sigma_angle"], r["trial"], r["tracker"], r["correct"]) for r in table][:3]
    [(0.0001, 0, 'kinematic', True), (0.0001, 0, 'behavior', True), (0.0001, 1, 'kinematic', True)]
    """
    name = _trial_name(trial)
    grid = _check_grid(grid)
    n_trials = _check_count(n_trials, "n_trials")
    seeds = trial_seeds(seed, n_trials)
    if trial_kwargs is None:
        trial_kwargs = {}
    if not isinstance(trial_kwargs, Mapping):
        raise TypeError(f"trial_kwargs must be a mapping; got {type(trial_kwargs).__name__}")
    clash = sorted(set(trial_kwargs) & set(grid))
    if clash:
        raise ValueError(f"trial_kwargs must not repeat grid parameters; both have {clash}")
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}; got {backend!r}")
    if isinstance(n_jobs, bool) or not isinstance(n_jobs, Integral) or n_jobs == 0 or n_jobs < -1:
        raise ValueError(f"n_jobs must be a positive integer or -1 (all cores); got {n_jobs!r}")
    if not isinstance(timeout, Real) or not timeout > 0:
        raise ValueError(f"timeout must be a positive number of seconds; got {timeout!r}")
    if scheduler is not None and backend != "dask":
        raise ValueError(f"scheduler is for backend='dask' only; got backend={backend!r}")
    if not isinstance(version, str):
        raise TypeError(f"version must be a string; got {type(version).__name__}")

    names = list(grid)
    points = [dict(zip(names, values, strict=True)) for values in product(*grid.values())]
    tasks = []
    for p, point in enumerate(points):
        kwargs = {**trial_kwargs, **point}
        for k, s in enumerate(seeds):
            tasks.append((p, k, s, kwargs))

    cache = None
    if use_cache:
        folder = Path(DEFAULT_CACHE_DIR if cache_dir is None else cache_dir)
        cache = _Cache(folder, name, version)
    results = [None] * len(tasks)
    missing = []
    for i, (_, _, s, kwargs) in enumerate(tasks):
        results[i] = cache.load(s, kwargs) if cache is not None else None
        if results[i] is None:
            missing.append(i)

    bar = tqdm(
        total=len(tasks),
        initial=len(tasks) - len(missing),
        disable=not progress,
        desc="trials",
        unit="trial",
    )
    try:
        jobs = [(i, name, tasks[i][2], tasks[i][3]) for i in missing]
        for i, records in _execute(jobs, backend, n_jobs, scheduler, processes, timeout):
            results[i] = records
            if cache is not None:
                cache.store(tasks[i][2], tasks[i][3], records)
            bar.update(1)
    finally:
        bar.close()
    incomplete = [i for i, r in enumerate(results) if r is None]
    if incomplete:  # a backend returned without raising but without every trial
        raise RuntimeError(f"{len(incomplete)} of {len(tasks)} trials returned no result")

    table = []
    for (p, k, _, _), records in zip(tasks, results, strict=True):
        point = points[p]
        for record in records:
            row = {"point": p, "trial": k}
            for key, value in point.items():
                if key not in record:
                    row[key] = value if _is_scalar(value) else _dumps(_canonical(value, key))
            row.update(record)
            table.append(row)
    if csv_path is not None:
        write_csv(table, csv_path)
    return table


def deterministic_view(records):
    """``records`` without the :data:`NONDETERMINISTIC` keys (to compare two runs).

    NaN never equals NaN, so compare two views with :func:`table_digest`, or
    through JSON, not with ``==``.
    """
    return [{k: v for k, v in r.items() if k not in NONDETERMINISTIC} for r in records]


def table_digest(records):
    """SHA-256 of the :func:`deterministic_view` of ``records`` in canonical JSON.

    Two sweeps gave the same table (up to run times) exactly when their digests
    agree; floats enter with all their digits, NaN as ``NaN``.

    Examples
    --------
    >>> table_digest([{"x": float("nan"), "runtime": 1.0}]) == table_digest(
    ...     [{"x": float("nan"), "runtime": 2.0}])
    True
    """
    return hashlib.sha256(_dumps(deterministic_view(records)).encode()).hexdigest()


def write_csv(records, path):
    """Write records as CSV, columns in first-seen order; return the path.

    Floats are written with ``repr`` (exact round trip); NaN as ``nan``.
    """
    if not records:
        raise ValueError("records must not be empty; there is no table to write")
    columns = list(dict.fromkeys(k for r in records for k in r))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, restval="")
        writer.writeheader()
        for r in records:
            writer.writerow({k: repr(v) if isinstance(v, float) else v for k, v in r.items()})
    return path


# --------------------------------------------------------------------------- execution


def _run_task(index, name, seed, kwargs):
    """Worker side: resolve the trial by name, run it, return plain records."""
    function = _resolve(name)
    records = function(seed, **kwargs)
    if not isinstance(records, list) or not records:
        raise TypeError(
            f"trial {name} must return a non-empty list of dict records; "
            f"got {type(records).__name__} for seed {seed}"
        )
    return index, [_plain_record(r, name) for r in records]


def _execute(jobs, backend, n_jobs, scheduler, processes, timeout):
    """Yield ``(index, records)`` as trials finish (any order)."""
    if not jobs:
        return
    if backend == "serial":
        for job in jobs:
            yield _run_task(*job)
    elif backend == "joblib":
        from joblib import Parallel, delayed

        parallel = Parallel(n_jobs=n_jobs, return_as="generator_unordered")
        yield from parallel(delayed(_run_task)(*job) for job in jobs)
    else:
        yield from _execute_dask(jobs, n_jobs, scheduler, processes, timeout)


def _execute_dask(jobs, n_jobs, scheduler, processes, timeout):
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as err:  # pragma: no cover - dask is pinned
        raise ImportError("backend='dask' needs dask and distributed installed") from err
    owned = []
    if scheduler is None:
        n_workers = (os.cpu_count() or 1) if n_jobs == -1 else n_jobs
        cluster = LocalCluster(
            n_workers=n_workers,
            threads_per_worker=1,
            processes=processes,
            dashboard_address=None,
        )
        client = Client(cluster)
        owned = [client, cluster]
    elif isinstance(scheduler, Client):
        client = scheduler
    elif isinstance(scheduler, str):
        if not scheduler.strip():
            raise ValueError("scheduler must be a scheduler address such as 'tcp://host:8786'")
        try:
            client = Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError) as err:
            raise ConnectionError(
                f"scheduler {scheduler!r} is unreachable (no answer within {timeout} s): {err}"
            ) from err
        owned = [client]
    else:
        raise TypeError(
            "scheduler must be an address string, a distributed.Client or None; "
            f"got {type(scheduler).__name__}"
        )
    futures = []
    try:
        futures = [client.submit(_run_task, *job, pure=False) for job in jobs]
        for future in as_completed(futures):
            yield future.result()
    finally:
        for future in futures:
            future.cancel()
        for thing in owned:
            thing.close()


# --------------------------------------------------------------------------- the cache


class _Cache:
    """One JSON file per trial, named by the SHA-256 of everything that determines it."""

    def __init__(self, folder, name, version):
        self.folder = folder
        self.base = {
            "format": _CACHE_FORMAT,
            "trial": name,
            "version": version,
            "code": _code_fingerprint(name),
        }

    def _key(self, seed, kwargs):
        key = dict(self.base, seed=int(seed), kwargs=_canonical(dict(kwargs), "trial_kwargs"))
        text = _dumps(key)
        return key, self.folder / f"{hashlib.sha256(text.encode()).hexdigest()}.json"

    def load(self, seed, kwargs):
        key, path = self._key(seed, kwargs)
        try:
            stored = json.loads(path.read_text())
        except (FileNotFoundError, json.JSONDecodeError):
            return None  # absent, or cut short by an interruption: run it again
        return stored["records"] if stored.get("key") == json.loads(_dumps(key)) else None

    def store(self, seed, kwargs, records):
        key, path = self._key(seed, kwargs)
        self.folder.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(_dumps({"key": key, "records": records}))
        os.replace(tmp, path)  # atomic: a reader sees the whole file or none


def _code_fingerprint(name):
    """SHA-256 of the ``.py`` sources of the trial's top-level package (or module file)."""
    module = importlib.import_module(name.split(":")[0])
    root = importlib.import_module(module.__name__.split(".")[0])
    if getattr(root, "__path__", None):
        files = sorted(
            p
            for folder in root.__path__
            for p in Path(folder).rglob("*.py")
            if "plotting" not in p.relative_to(folder).parts  # figures never change a trial
        )
    else:
        files = [Path(root.__file__)]
    digest = hashlib.sha256()
    for f in files:
        digest.update(f.as_posix().encode())
        digest.update(f.read_bytes())
    return digest.hexdigest()


def _dumps(value):
    return json.dumps(value, sort_keys=True, separators=(",", ":"))


def _canonical(value, where):
    """A JSON-able rendering of a parameter value that is the same in every process."""
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, np.generic):
        return _canonical(value.item(), where)
    if isinstance(value, Integral):
        return int(value)
    if isinstance(value, Real):
        value = float(value)
        return value if math.isfinite(value) else repr(value)
    if isinstance(value, np.ndarray):
        return {"__ndarray__": _canonical(value.tolist(), where), "dtype": str(value.dtype)}
    if isinstance(value, Mapping):
        if not all(isinstance(k, str) for k in value):
            raise TypeError(f"{where} must have string keys to be hashed; got {list(value)!r}")
        return {k: _canonical(v, f"{where}[{k!r}]") for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_canonical(v, f"{where}[{i}]") for i, v in enumerate(value)]
    cls = f"{type(value).__module__}.{type(value).__qualname__}"
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = {f.name: getattr(value, f.name) for f in dataclasses.fields(value)}
        return {"__class__": cls, **_canonical(fields, where)}
    if hasattr(value, "get_params"):
        return {"__class__": cls, **_canonical(value.get_params(), where)}
    params = _init_params(value)
    if params is not None:
        return {"__class__": cls, **_canonical(params, where)}
    raise TypeError(
        f"{where} must be built from numbers, strings, sequences, mappings, dataclasses or "
        f"objects that keep their keyword arguments as attributes (scikit-learn style) so "
        f"that it can enter the cache key; got {cls}"
    )


def _init_params(value):
    """``{name: value}`` of the ``__init__`` parameters an object keeps as attributes, or None."""
    try:
        signature = inspect.signature(type(value).__init__)
    except (TypeError, ValueError):
        return None
    names = [
        p.name
        for p in signature.parameters.values()
        if p.name != "self" and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    ]
    if not names or not all(hasattr(value, n) for n in names):
        return None
    return {n: getattr(value, n) for n in names}


# --------------------------------------------------------------------------- argument checks


def _trial_name(trial):
    if isinstance(trial, str):
        if trial.count(":") != 1:
            raise ValueError(f"trial must be 'module:function'; got {trial!r}")
        _resolve(trial)
        return trial
    if not callable(trial):
        raise TypeError(f"trial must be a 'module:function' string or a function; got {trial!r}")
    name = f"{getattr(trial, '__module__', '?')}:{getattr(trial, '__qualname__', '?')}"
    try:
        same = _resolve(name) is trial
    except (ImportError, AttributeError, ValueError):
        same = False
    if not same:
        raise ValueError(
            f"trial must be importable by name for process and Dask workers (a module-level "
            f"function, or pass 'module:function'); {trial!r} is not reachable as {name!r}"
        )
    return name


def _resolve(name):
    module_name, _, attribute = name.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:
        raise ValueError(f"trial {name!r}: cannot import module {module_name!r}: {err}") from err
    function = module
    for part in attribute.split("."):
        function = getattr(function, part, None)
    if not callable(function):
        raise ValueError(f"trial {name!r}: {module_name} has no function {attribute!r}")
    return function


def _check_grid(grid):
    if not isinstance(grid, Mapping) or not grid:
        raise ValueError(
            "grid must be a non-empty mapping of parameter name to values, e.g. "
            f"{{'sigma_angle': [5e-05, 0.0001]}}; got {grid!r}"
        )
    checked = {}
    for key, values in grid.items():
        if not isinstance(key, str) or key in ("seed", "trial", "point"):
            raise ValueError(f"grid keys must be parameter names other than seed; got {key!r}")
        if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)):
            raise ValueError(f"grid[{key!r}] must be a sequence of values; got {values!r}")
        values = list(values)
        if not values:
            raise ValueError(f"grid[{key!r}] must hold at least one value (a level); got []")
        _canonical(values, f"grid[{key!r}]")
        checked[key] = values
    return checked


def _check_count(value, name):
    if isinstance(value, bool) or not isinstance(value, Integral) or value < 1:
        raise ValueError(f"{name} must be an integer >= 1; got {value!r}")
    return int(value)


def _check_seed(seed):
    if isinstance(seed, bool) or not isinstance(seed, Integral) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer; got {seed!r}")
    return int(seed)


def _is_scalar(value):
    return value is None or isinstance(value, (bool, str, Integral, Real, np.generic))


def _plain_record(record, name):
    if not isinstance(record, Mapping):
        raise TypeError(f"trial {name} must return dict records; got {type(record).__name__}")
    out = {}
    for key, value in record.items():
        if isinstance(value, np.generic):
            value = value.item()
        if not (value is None or isinstance(value, (bool, int, float, str))):
            raise TypeError(
                f"trial {name}: record field {key!r} must be a plain bool/int/float/str; "
                f"got {type(value).__name__}"
            )
        out[str(key)] = value
    return out


# --------------------------------------------------------------------------- statistics


def _by_keys(by):
    keys = (by,) if isinstance(by, str) else tuple(by)
    if not keys:
        raise ValueError("by must name at least one record key")
    return keys


def _field(record, key):
    try:
        return record[key]
    except KeyError as err:
        raise ValueError(
            f"records must have the key {key!r}; a record has {sorted(record)}"
        ) from err


def _mean(values):
    values = [v for v in values if not (isinstance(v, float) and math.isnan(v))]
    return float(np.mean(values)) if values else math.nan


def summarize_trials(records, *, by="sigma_angle", outcome="correct", confidence=0.95):
    """Success rate per level and tracker, with its Wilson interval and the mean metrics.

    For the :math:`n` trials of one level and tracker, :math:`x` of them right,

    .. math::

        \\hat p = x / n, \\qquad
        \\hat p \\in [\\,L, U\\,] \\text{ (Wilson score interval at ``confidence``)},

    from :func:`~topotrack.experiments.evaluation.wilson_interval`. The paper
    shows "statistical error bars" without saying which; the Wilson interval
    stays inside [0, 1] and keeps its coverage near rates of 0 and 1, where the
    normal-approximation bar the paper may have used collapses to zero width.

    Parameters
    ----------
    records : list of dict
        From :func:`monte_carlo`.
    by : str or sequence of str, default="sigma_angle"
        The level key(s).
    outcome : str, default="correct"
        The boolean success key.
    confidence : float, default=0.95

    Returns
    -------
    list of dict
        In first-seen order of (level, tracker): the ``by`` keys, ``tracker``,
        ``n_trials``, ``n_correct``, ``success_rate``, ``success_low``,
        ``success_high``, and the means (NaN-free values only) of whichever of
        ``id_switches``, ``idf1``, ``position_rmse``, ``runtime`` are recorded;
        ``corrected_fraction`` and ``correction_time_median`` from
        ``correction_time`` (NaN where never corrected).

    Examples
    --------
    >>> rows = [{"sigma_angle": 1.0, "tracker": "k", "correct": c} for c in (1, 1, 1, 0)]
    >>> s = summarize_trials(rows)[0]
    >>> s["success_rate"], round(s["success_low"], 3), round(s["success_high"], 3)
    (0.75, 0.301, 0.954)
    """
    keys = _by_keys(by)
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1); got {confidence!r}")
    if not records:
        raise ValueError("records must not be empty")
    groups = {}
    for r in records:
        group = tuple(_field(r, k) for k in keys) + (_field(r, "tracker"),)
        groups.setdefault(group, []).append(r)
    out = []
    for group, rows in groups.items():
        outcomes = [_field(r, outcome) for r in rows]
        bad = [v for v in outcomes if v not in (True, False)]
        if bad:
            raise ValueError(f"{outcome} must be boolean in every record; got {bad[0]!r}")
        n, x = len(outcomes), int(sum(bool(v) for v in outcomes))
        low, high = wilson_interval(x / n, n, confidence=confidence)
        row = dict(zip(keys, group[:-1], strict=True))
        row.update(
            tracker=group[-1],
            n_trials=n,
            n_correct=x,
            success_rate=x / n,
            success_low=float(low),
            success_high=float(high),
        )
        for key in ("id_switches", "idf1", "position_rmse", "runtime"):
            if key in rows[0]:
                row[f"{key}_mean"] = _mean([r[key] for r in rows])
        if "correction_time" in rows[0]:
            times = [r["correction_time"] for r in rows if not math.isnan(r["correction_time"])]
            row["corrected_fraction"] = len(times) / n
            row["correction_time_median"] = float(np.median(times)) if times else math.nan
        out.append(row)
    return out


def mcnemar_exact(b, c):
    """McNemar's exact two-sided p-value for the discordant counts ``b`` and ``c``.

    Under the null hypothesis that both trackers succeed equally often, each of
    the :math:`b + c` discordant pairs favours either tracker with probability
    1/2, so

    .. math::

        p = \\min\\Bigl(1,\\; 2 \\sum_{i=0}^{\\min(b,c)} \\binom{b+c}{i} 2^{-(b+c)}\\Bigr),

    computed with :func:`scipy.stats.binomtest`; :math:`p = 1` when there is no
    discordant pair.

    Examples
    --------
    >>> round(mcnemar_exact(1, 9), 4)
    0.0215
    """
    for name, value in (("b", b), ("c", c)):
        if isinstance(value, bool) or not isinstance(value, Integral) or value < 0:
            raise ValueError(f"{name} must be a non-negative integer count; got {value!r}")
    if b + c == 0:
        return 1.0
    return float(stats.binomtest(int(b), int(b + c), 0.5, alternative="two-sided").pvalue)


def newcombe_paired_interval(a, b, c, d, *, confidence=0.95):
    """Newcombe's interval for a paired difference of proportions :math:`p_2 - p_1`.

    For the paired table (:math:`a`: both right, :math:`b`: only the first,
    :math:`c`: only the second, :math:`d`: neither, :math:`n` their sum),
    :math:`p_1 = (a+b)/n`, :math:`p_2 = (a+c)/n`, :math:`\\hat\\Delta = p_2 - p_1
    = (c-b)/n`, with Wilson intervals :math:`[l_i, u_i]` for :math:`p_i`,

    .. math::

        L = \\hat\\Delta - \\sqrt{(p_2-l_2)^2 - 2\\phi(p_2-l_2)(u_1-p_1) + (u_1-p_1)^2},\\\\
        U = \\hat\\Delta + \\sqrt{(u_2-p_2)^2 - 2\\phi(u_2-p_2)(p_1-l_1) + (p_1-l_1)^2},

    where :math:`\\phi` is the correlation of the table with Newcombe's
    continuity correction: :math:`\\phi = C/\\sqrt{(a+b)(c+d)(a+c)(b+d)}`, with
    :math:`C = ad - bc - n/2` if :math:`ad - bc > n/2`, :math:`C = ad - bc` if it
    is negative, else 0 (and :math:`\\phi = 0` when a margin is empty). Newcombe
    (1998), "Improved confidence intervals for the difference between binomial
    proportions based on paired data", Stat. Med. 17, method 10.

    Returns
    -------
    (2,) ndarray
        ``[L, U]``.

    Examples
    --------
    >>> np.round(newcombe_paired_interval(14, 0, 5, 22), 4)
    array([0.0115, 0.2265])
    """
    counts = (a, b, c, d)
    for name, value in zip("abcd", counts, strict=True):
        if isinstance(value, bool) or not isinstance(value, Integral) or value < 0:
            raise ValueError(f"{name} must be a non-negative integer count; got {value!r}")
    n = a + b + c + d
    if n == 0:
        raise ValueError("the paired table must hold at least one pair; got a=b=c=d=0")
    p1, p2 = (a + b) / n, (a + c) / n
    l1, u1 = wilson_interval(p1, n, confidence=confidence)
    l2, u2 = wilson_interval(p2, n, confidence=confidence)
    margins = float(a + b) * (c + d) * (a + c) * (b + d)
    cross = float(a * d - b * c)
    corrected = cross - n / 2 if cross > n / 2 else (cross if cross < 0 else 0.0)
    phi = corrected / math.sqrt(margins) if margins > 0 else 0.0
    delta = p2 - p1
    low = delta - math.sqrt(
        max((p2 - l2) ** 2 - 2 * phi * (p2 - l2) * (u1 - p1) + (u1 - p1) ** 2, 0.0)
    )
    high = delta + math.sqrt(
        max((u2 - p2) ** 2 - 2 * phi * (u2 - p2) * (p1 - l1) + (p1 - l1) ** 2, 0.0)
    )
    return np.array([low, high])


def _paired_outcomes(records, keys, baseline, treatment, outcome):
    """``{level: {seed: {tracker: bool}}}`` for the two trackers."""
    levels = {}
    for r in records:
        tracker = _field(r, "tracker")
        if tracker not in (baseline, treatment):
            continue
        level = tuple(_field(r, k) for k in keys)
        unit = _field(r, "seed")
        slot = levels.setdefault(level, {}).setdefault(unit, {})
        if tracker in slot:
            raise ValueError(
                f"two records of tracker {tracker!r} for seed {unit} at "
                f"{dict(zip(keys, level, strict=True))}"
            )
        slot[tracker] = bool(_field(r, outcome))
    if not levels:
        raise ValueError(f"records hold no tracker named {baseline!r} or {treatment!r}")
    for level, units in levels.items():
        for unit, slot in units.items():
            if len(slot) != 2:
                lacking = treatment if baseline in slot else baseline
                raise ValueError(
                    f"seed {unit} at {dict(zip(keys, level, strict=True))} has no {lacking!r} "
                    "record: trials must be paired"
                )
    return levels


def paired_comparison(
    records, *, by="sigma_angle", baseline="kinematic", treatment="behavior", outcome="correct",
    confidence=0.95,
):
    """Per level: the paired table of two trackers, McNemar's exact test, the difference.

    Trials are paired by ``seed`` (the same truth and measurements for both).
    With :math:`b` the trials only ``baseline`` got right and :math:`c` those
    only ``treatment`` got right, the difference of success rates is
    :math:`(c - b)/n` with :func:`newcombe_paired_interval`, and
    :func:`mcnemar_exact` tests it.

    Returns
    -------
    list of dict
        Per level, in first-seen order: the ``by`` keys, ``n_pairs``,
        ``both``, ``baseline_only``, ``treatment_only``, ``neither``,
        ``difference``, ``difference_low``, ``difference_high``, ``mcnemar_p``.

    Examples
    --------
    >>> rows = [{"sigma_angle": 1, "seed": s, "tracker": t, "correct": ok}
    ...         for s, (k, b) in enumerate([(1, 1), (0, 1), (0, 1), (1, 0)])
    ...         for t, ok in (("kinematic", k), ("behavior", b))]
    >>> r = paired_comparison(rows)[0]
    >>> r["baseline_only"], r["treatment_only"], r["difference"], r["mcnemar_p"]
    (1, 2, 0.25, 1.0)
    """
    keys = _by_keys(by)
    out = []
    for level, units in _paired_outcomes(records, keys, baseline, treatment, outcome).items():
        table = np.zeros((2, 2), dtype=int)  # [baseline right?][treatment right?]
        for slot in units.values():
            table[int(not slot[baseline]), int(not slot[treatment])] += 1
        a, b, c, d = int(table[0, 0]), int(table[0, 1]), int(table[1, 0]), int(table[1, 1])
        n = a + b + c + d
        low, high = newcombe_paired_interval(a, b, c, d, confidence=confidence)
        row = dict(zip(keys, level, strict=True))
        row.update(
            n_pairs=n,
            both=a,
            baseline_only=b,
            treatment_only=c,
            neither=d,
            difference=(c - b) / n,
            difference_low=float(low),
            difference_high=float(high),
            mcnemar_p=mcnemar_exact(b, c),
        )
        out.append(row)
    return out


def _crossings(levels, rates, threshold):
    """First crossing below ``threshold`` of each row of ``rates`` over increasing ``levels``.

    ``rates`` has shape (..., n_levels). Linear interpolation between the last
    level at or above the threshold and the first below it; ``-inf`` if the
    first level is already below, ``+inf`` if no level is.
    """
    below = rates < threshold
    first = np.argmax(below, axis=-1)
    none = ~below.any(axis=-1)
    j = np.maximum(first, 1)
    r_hi = np.take_along_axis(rates, (j - 1)[..., None], axis=-1)[..., 0]
    r_lo = np.take_along_axis(rates, j[..., None], axis=-1)[..., 0]
    x_hi, x_lo = levels[j - 1], levels[j]
    with np.errstate(divide="ignore", invalid="ignore"):
        x = x_hi + (r_hi - threshold) / (r_hi - r_lo) * (x_lo - x_hi)
    x = np.where(first == 0, -np.inf, x)
    return np.where(none, np.inf, x)


def threshold_crossing(
    records, *, level="sigma_angle", threshold=0.9, outcome="correct", n_boot=1000,
    confidence=0.95, seed=0,
):
    """For each tracker, the level at which its success rate first falls below ``threshold``.

    With the success rates :math:`\\hat p_j` at the increasing levels
    :math:`x_j`, the crossing is interpolated linearly between the last level
    still at or above the threshold :math:`\\tau` and the first below it,

    .. math::

        x^* = x_{j-1} + \\frac{\\hat p_{j-1} - \\tau}{\\hat p_{j-1} - \\hat p_j}
              (x_j - x_{j-1}),
        \\qquad j = \\min\\{\\, j : \\hat p_j < \\tau \\,\\},

    :math:`-\\infty` if the lowest level is already below and :math:`+\\infty`
    if no level is (the crossing lies outside the grid). Its interval is the
    percentile bootstrap over trials: ``n_boot`` resamples of the trial seeds
    with replacement, the same resample for every level and tracker (the
    trials are paired across both), drawn from ``seed``.

    Returns
    -------
    list of dict
        One per tracker: ``tracker``, ``threshold``, ``level`` (the key),
        ``crossing``, ``crossing_low``, ``crossing_high``, ``n_trials``,
        ``n_boot``. Infinite bounds mean beyond the grid.

    Examples
    --------
    >>> rows = [{"sigma_angle": x, "seed": s, "tracker": "k", "correct": s < n}
    ...         for x, n in ((1.0, 10), (2.0, 8), (3.0, 2)) for s in range(10)]
    >>> r = threshold_crossing(rows, n_boot=200)[0]
    >>> r["crossing"], bool(r["crossing_low"] <= 1.5 <= r["crossing_high"])
    (1.5, True)
    """
    if not isinstance(level, str):
        raise ValueError(f"level must be one record key; got {level!r}")
    if not 0 < threshold <= 1:
        raise ValueError(f"threshold must be in (0, 1]; got {threshold!r}")
    n_boot = _check_count(n_boot, "n_boot")
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1); got {confidence!r}")
    if not records:
        raise ValueError("records must not be empty")
    trackers = list(dict.fromkeys(_field(r, "tracker") for r in records))
    xs = sorted({float(_field(r, level)) for r in records})
    units = sorted({_field(r, "seed") for r in records})
    x_index = {x: j for j, x in enumerate(xs)}
    u_index = {u: k for k, u in enumerate(units)}
    cube = np.full((len(trackers), len(xs), len(units)), -1, dtype=np.int8)
    for r in records:
        t = trackers.index(r["tracker"])
        cube[t, x_index[float(r[level])], u_index[r["seed"]]] = bool(_field(r, outcome))
    if (cube < 0).any():
        raise ValueError(
            "every tracker needs a record for every (level, seed): the bootstrap resamples "
            "whole trials"
        )
    levels = np.array(xs)
    rng = np.random.default_rng(_check_seed(seed))
    draws = rng.integers(0, len(units), size=(n_boot, len(units)))
    out = []
    for t, tracker in enumerate(trackers):
        outcomes = cube[t].astype(float)
        point = float(_crossings(levels, outcomes.mean(axis=1), threshold))
        boot = _crossings(levels, outcomes[:, draws].mean(axis=-1).T, threshold)
        tail = (1 - confidence) / 2
        low, high = np.quantile(boot, [tail, 1 - tail], method="inverted_cdf")
        out.append(
            {
                "tracker": tracker,
                "threshold": float(threshold),
                "level": level,
                "crossing": point,
                "crossing_low": float(low),
                "crossing_high": float(high),
                "n_trials": len(units),
                "n_boot": n_boot,
            }
        )
    return out


# --------------------------------------------------------------------------- command line


def add_cli_arguments(parser):
    """Options of ``python -m topotrack montecarlo`` (the fig26 sweep from the shell)."""
    parser.add_argument("--levels", type=float, nargs="+",
                        default=[50, 75, 110, 170, 250, 370, 550, 800],
                        help="angular noise levels, microradians (default: the paper-scale 8)")
    parser.add_argument("--trials", type=int, default=100, help="trials per level")
    parser.add_argument("--trial", default=DEFAULT_TRIAL, help="the trial, 'module:function'")
    parser.add_argument("--trackers", nargs="+", default=["kinematic", "behavior"])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--backend", choices=BACKENDS, default="joblib")
    parser.add_argument("--jobs", type=int, default=-1, help="workers (-1: all cores)")
    parser.add_argument("--scheduler", default=None,
                        help="Dask scheduler address (implies --backend dask)")
    parser.add_argument("--local-cluster", action="store_true",
                        help="run on a new Dask LocalCluster (implies --backend dask)")
    parser.add_argument("--threshold", type=float, default=0.9)
    parser.add_argument("--csv", default=None, help="write the table there as CSV")
    parser.add_argument("--cache-dir", default=None)
    parser.add_argument("--no-cache", action="store_true")
    parser.add_argument("--no-progress", action="store_true")


def run_cli(args):
    """Run the sweep of :func:`add_cli_arguments`' options; print rates, McNemar, crossings."""
    backend = "dask" if (args.scheduler or args.local_cluster) else args.backend
    levels = [x * 1e-6 for x in args.levels]
    start = time.perf_counter()
    table = monte_carlo(
        args.trial, grid={"sigma_angle": levels}, n_trials=args.trials, seed=args.seed,
        trial_kwargs={"trackers": tuple(args.trackers)}, backend=backend, n_jobs=args.jobs,
        scheduler=args.scheduler, use_cache=not args.no_cache, cache_dir=args.cache_dir,
        progress=not args.no_progress, csv_path=args.csv,
    )  # fmt: skip
    seconds = time.perf_counter() - start
    print(f"{len(levels)} levels x {args.trials} trials x {len(args.trackers)} trackers "
          f"({backend}) in {seconds:.1f} s")
    for r in summarize_trials(table):
        print(f"sigma {1e6 * r['sigma_angle']:6.0f} urad  {r['tracker']:>18}: "
              f"{r['n_correct']:4d}/{r['n_trials']:<4d} = {r['success_rate']:.3f} "
              f"[{r['success_low']:.3f}, {r['success_high']:.3f}]")
    if {"kinematic", "behavior"} <= set(args.trackers):
        for r in paired_comparison(table):
            print(f"sigma {1e6 * r['sigma_angle']:6.0f} urad  behavior - kinematic: "
                  f"{r['difference']:+.3f} [{r['difference_low']:+.3f}, "
                  f"{r['difference_high']:+.3f}], discordant {r['baseline_only']}/"
                  f"{r['treatment_only']}, McNemar p = {r['mcnemar_p']:.3g}")
    for r in threshold_crossing(table, threshold=args.threshold, seed=args.seed):
        low, point, high = (_urad(r[k]) for k in ("crossing_low", "crossing", "crossing_high"))
        print(f"{r['tracker']:>18} falls below {args.threshold:.0%} at {point} [{low}, {high}]")
    return 0


def _urad(x):
    if math.isinf(x):
        return "below the grid" if x < 0 else "beyond the grid"
    return f"{1e6 * x:.0f} urad"
