"""The sweep engine: a trial function over a grid of parameters times a set of seeds, one table.

:func:`monte_carlo` runs any trial function over a grid of parameters (the noise levels of
fig26; also clutter density or the detection curve) times the trial seeds of
:func:`trial_seeds`, serially, on all local cores (joblib) or on a Dask cluster, with the same
table on every backend, and caches every trial in its own small file so that an interrupted
sweep resumes where it stopped.

A trial function has the signature ``trial(seed, **parameters) -> list[dict]``: one call is
one paired trial (the same truth and measurements for every tracker variant), one flat record
per tracker with at least ``tracker`` and ``correct``; it must be deterministic in its
arguments except for the keys in :data:`NONDETERMINISTIC`, and a module-level function (so
that process and Dask workers can import it). The paper's trial is
:func:`~topotrack.experiments.intersection_trial.run_intersection_trial`; the studies of
:mod:`topotrack.experiments.association_study` pass it.
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import hashlib
import importlib
import inspect
import itertools
import json
import math
import os
import socket
import time
import warnings
from collections.abc import Mapping, Sequence
from itertools import product
from numbers import Integral, Real
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from topotrack import paths
from topotrack._validation import (
    check_bool,
    check_n_jobs,
    check_path,
    check_records,
    check_seed,
    check_table,
)

__all__ = [
    "BACKENDS",
    "CLAIM_STALE_SECONDS",
    "CacheWarning",
    "DEFAULT_CACHE_DIR",
    "NONDETERMINISTIC",
    "TIMING_KEYS",
    "deterministic_view",
    "monte_carlo",
    "table_digest",
    "trial_seeds",
    "write_csv",
    "write_timings",
]

BACKENDS = ("serial", "joblib", "dask")
"""Execution backends of :func:`monte_carlo`."""

NONDETERMINISTIC = ("runtime",)
"""Record keys allowed to differ between two runs of the same trial (wall-clock times).

:func:`write_csv` leaves them out of a table's CSV, so that rerunning a sweep rewrites its CSV
byte for byte; ``timings_path`` receives them instead (:func:`write_timings`)."""

TIMING_KEYS = ("point", "trial", "seed", "tracker")
"""The columns that tie a row of a timings file (:func:`write_timings`) to its table row."""

DEFAULT_CACHE_DIR = paths.BUILD_DIR / "montecarlo"
"""Where trial results are cached by default (inside the git-ignored ``build/``)."""

_CACHE_FORMAT = 2  # 2: entries carry a checksum of their records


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
    seed = check_seed(seed, generator=False)
    children = np.random.SeedSequence(seed).spawn(n_trials)
    return [int(c.generate_state(1, dtype=np.uint32)[0] & 0x7FFFFFFF) for c in children]


def monte_carlo(
    trial,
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
    timings_path=None,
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
    trial : callable
        A module-level function (process and Dask workers import it by name, so a
        lambda or a nested function is refused), e.g.
        :func:`~topotrack.experiments.intersection_trial.run_intersection_trial`.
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
    n_jobs : int or None, default=-1
        joblib workers, or the LocalCluster's worker count, as joblib counts them: -1 all
        cores, -2 all but one, ..., None one.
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
        Read and write the cache (an interrupted sweep then resumes). An entry that does
        not parse, has no records or fails its checksum is computed again with a
        :class:`CacheWarning`; two sweeps on one cache share the trials (each claims a
        trial before computing it and waits for the trials the other has claimed).
    version : str, default="1"
        Part of the cache key: change it to invalidate cached results whose
        code lives outside the trial's package.
    progress : bool, default=True
        Show a tqdm progress bar over trials.
    csv_path : str or Path, default=None
        Also write the table there as CSV (:func:`write_csv`), without the wall-clock
        columns of :data:`NONDETERMINISTIC`: rerunning the sweep rewrites it byte for byte,
        so it can be committed.
    timings_path : str or Path, default=None
        Write the wall-clock columns there (:func:`write_timings`), one row per table row,
        with where each time comes from: ``from_cache`` (measured by an earlier run) and
        ``first_in_process`` (the first trial a process computed: its time includes
        compiling the numba kernels, about half a minute on a fresh clone, or reading
        them from numba's cache). Keep it out of version control (e.g. under ``build/``).

    Returns
    -------
    list of dict
        All records, in grid-point order, then trial order, then the order the
        trial returned them. A sweep that does not finish raises; it never
        returns part of the table.

    Examples
    --------
    >>> from topotrack.experiments.intersection_trial import run_intersection_trial
    >>> short = {"trackers": ("kinematic",), "lead_time": 4.0, "duration_after": 4.0}
    >>> table = monte_carlo(run_intersection_trial, grid={"sigma_angle": [1e-4, 5e-4]},
    ...                     n_trials=2, trial_kwargs=short, backend="serial", use_cache=False,
    ...                     progress=False)
    >>> [(r["sigma_angle"], r["trial"], r["tracker"]) for r in table][:3]
    [(0.0001, 0, 'kinematic'), (0.0001, 1, 'kinematic'), (0.0005, 0, 'kinematic')]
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
    n_jobs = check_n_jobs(n_jobs)
    use_cache, progress = check_bool(use_cache, "use_cache"), check_bool(progress, "progress")
    processes = check_bool(processes, "processes")
    if not isinstance(timeout, Real) or not timeout > 0:
        raise ValueError(f"timeout must be a positive number of seconds; got {timeout!r}")
    if scheduler is not None and backend != "dask":
        raise ValueError(f"scheduler is for backend='dask' only; got backend={backend!r}")
    if not isinstance(version, str):
        raise TypeError(f"version must be a string; got {type(version).__name__}")
    cache_dir = check_path(cache_dir, "cache_dir", default=DEFAULT_CACHE_DIR)
    if csv_path is not None:
        csv_path = check_path(csv_path, "csv_path")

    names = list(grid)
    points = [dict(zip(names, values, strict=True)) for values in product(*grid.values())]
    tasks = []
    for p, point in enumerate(points):
        kwargs = {**trial_kwargs, **point}
        for k, s in enumerate(seeds):
            tasks.append((p, k, s, kwargs))

    cache = None
    if use_cache:
        cache = _Cache(cache_dir, name, version)
    results = [None] * len(tasks)
    first_run = [False] * len(tasks)  # the first trial a process computed (it compiled)
    computed = set()  # computed by this sweep (the others were read from the cache)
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
    def claimed(todo, mine):
        # claimed one by one as the backend takes them, so two sweeps share the work
        for i in todo:
            if cache is not None:
                if not cache.claim(tasks[i][2], tasks[i][3]):
                    continue  # another sweep computes it: wait for its result below
                # stored by another sweep since we looked?
                results[i] = cache.load(tasks[i][2], tasks[i][3], warn=False)
                if results[i] is not None:
                    cache.release(tasks[i][2], tasks[i][3])
                    bar.update(1)
                    continue
            mine.append(i)
            yield (i, trial, name, tasks[i][2], tasks[i][3])

    try:
        while missing:
            mine = []
            runs = _execute(claimed(missing, mine), backend, n_jobs, scheduler, processes,
                            timeout)  # fmt: skip
            for i, records, first in runs:
                results[i] = records
                first_run[i] = first
                computed.add(i)
                if cache is not None:
                    cache.store(tasks[i][2], tasks[i][3], records)
                bar.update(1)
            if cache is None or any(results[i] is None for i in mine):
                break  # every trial was ours; one the backend dropped is reported below
            # trials another sweep on this cache claimed are waited for, not repeated
            waiting = [i for i in missing if results[i] is None]
            for i in waiting:
                results[i] = cache.load(tasks[i][2], tasks[i][3], warn=False)
                if results[i] is not None:
                    bar.update(1)
            missing = [i for i in waiting if results[i] is None]
            if missing and not mine:
                time.sleep(_POLL_SECONDS)
    finally:
        bar.close()
        if cache is not None:
            cache.release_all()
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
    if timings_path is not None:
        origin = []
        for i, records in enumerate(results):
            for _ in records:
                origin.append({"from_cache": i not in computed, "first_in_process": first_run[i]})
        write_timings(table, timings_path, origin=origin)
    return table


def deterministic_view(records):
    """``records`` without the :data:`NONDETERMINISTIC` keys (to compare two runs).

    NaN never equals NaN, so compare two views with :func:`table_digest`, or
    through JSON, not with ``==``. Every field must hold one scalar
    (:func:`~topotrack._validation.check_table`: a NumPy scalar is read as its number).
    """
    return [{k: v for k, v in r.items() if k not in NONDETERMINISTIC}
            for r in check_table(records)]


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
    """Write records as CSV, columns in first-seen order, without the wall-clock columns.

    The keys of :data:`NONDETERMINISTIC` are left out, so a rerun of the same sweep writes
    the same bytes (:func:`write_timings` writes them to a file of their own). Floats are
    written with ``repr`` (exact round trip); NaN as ``nan``. Returns the path.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "t.csv"
    >>> print(write_csv([{"trial": 0, "p_right": 0.25, "runtime": 1.7}], path).read_text())
    trial,p_right
    0,0.25
    <BLANKLINE>
    """
    records = check_table(records, min_size=1)
    columns = [k for k in dict.fromkeys(k for r in records for k in r)
               if k not in NONDETERMINISTIC]
    return _write_rows(records, columns, path)


def write_timings(records, path, *, origin=None):
    """Write the wall-clock columns of a sweep's table as CSV; return the path.

    One row per record: the keys of :data:`TIMING_KEYS` a record has (which table row it
    is), its :data:`NONDETERMINISTIC` columns, and, where ``origin`` gives them (one dict
    per record, as :func:`monte_carlo` does), ``from_cache`` and ``first_in_process``: a
    time read from the cache was measured by an earlier run, and the first trial a process
    computes includes compiling (or loading) the numba kernels.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "t.csv"
    >>> rows = [{"point": 0, "trial": 0, "tracker": "kinematic", "p_right": 0.25, "runtime": 31.5}]
    >>> origin = [{"from_cache": False, "first_in_process": True}]
    >>> print(write_timings(rows, path, origin=origin).read_text())
    point,trial,tracker,runtime,from_cache,first_in_process
    0,0,kinematic,31.5,False,True
    <BLANKLINE>
    """
    records = check_records(records, min_size=1)
    if origin is not None:
        if not isinstance(origin, Sequence) or len(origin) != len(records) or not all(
            isinstance(o, Mapping) for o in origin
        ):
            raise ValueError(f"origin must hold one dict per record ({len(records)}); got "
                             f"{type(origin).__name__} of length {len(origin)}")  # fmt: skip
        records = [{**r, **o} for r, o in zip(records, origin, strict=True)]
    present = set(k for r in records for k in r)
    columns = [k for k in (*TIMING_KEYS, *NONDETERMINISTIC, "from_cache", "first_in_process")
               if k in present]
    return _write_rows(records, columns, path)


def _write_rows(records, columns, path):
    path = check_path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, restval="", extrasaction="ignore")
        writer.writeheader()
        for r in records:
            writer.writerow({k: repr(v) if isinstance(v, float) else v for k, v in r.items()})
    return path


# --------------------------------------------------------------------------- execution


_TRIALS_RUN_HERE = [0]  # trials this process has computed (the first one compiled)


def _run_task(index, function, name, seed, kwargs):
    """Worker side: run the trial; ``(index, plain records, first trial of this process)``."""
    first = _TRIALS_RUN_HERE[0] == 0
    _TRIALS_RUN_HERE[0] += 1
    records = function(seed, **kwargs)
    if not isinstance(records, list) or not records:
        raise TypeError(
            f"trial {name} must return a non-empty list of dict records; "
            f"got {type(records).__name__} for seed {seed}"
        )
    return index, [_plain_record(r, name) for r in records], first


def _execute(jobs, backend, n_jobs, scheduler, processes, timeout):
    """Yield ``(index, records)`` as trials finish (any order); ``jobs`` is consumed lazily."""
    jobs = iter(jobs)
    first = next(jobs, None)
    if first is None:
        return
    jobs = itertools.chain([first], jobs)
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
        n_workers = 1 if n_jobs is None else n_jobs if n_jobs > 0 else \
            max(1, (os.cpu_count() or 1) + 1 + n_jobs)  # joblib's count: -1 every core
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


class CacheWarning(RuntimeWarning):
    """A cached trial was unreadable, edited or incomplete, and is being computed again."""


CLAIM_STALE_SECONDS = 6 * 3600.0
"""A claim older than this (six hours) is taken over even if its process may be alive."""

_POLL_SECONDS = 0.5


class _Cache:
    """One JSON file per trial, named by the SHA-256 of everything that determines it.

    A file holds ``{"key", "records", "checksum"}``, the checksum the SHA-256 of the records'
    canonical JSON. :meth:`load` uses an entry only if it parses, its key is this trial's, its
    records are a non-empty list of dicts and its checksum matches; otherwise it warns
    (:class:`CacheWarning`) and the trial is computed again (and the file rewritten). Files
    are written whole or not at all (a temporary file, then an atomic rename).

    Two sweeps may share a folder: before computing a trial a sweep *claims* it, creating
    ``<hash>.claim`` exclusively (``O_CREAT | O_EXCL``, atomic on a local file system) with
    its host and process id; the other sweep then waits for the result instead of computing
    it again. A claim is released when the result is stored or the sweep ends (any exit
    path); one left by a killed sweep is *stale* and taken over: on the same host when its
    process is gone, on any host after :data:`CLAIM_STALE_SECONDS`.
    """

    def __init__(self, folder, name, version):
        self.folder = folder
        self.base = {
            "format": _CACHE_FORMAT,
            "trial": name,
            "version": version,
            "code": _code_fingerprint(name),
        }
        self.claimed = set()

    def _key(self, seed, kwargs):
        key = dict(self.base, seed=int(seed), kwargs=_canonical(dict(kwargs), "trial_kwargs"))
        text = _dumps(key)
        return key, self.folder / f"{hashlib.sha256(text.encode()).hexdigest()}.json"

    def load(self, seed, kwargs, *, warn=True):
        """The cached records of a trial, or None (absent or refused, with a warning)."""
        key, path = self._key(seed, kwargs)
        try:
            text = path.read_text()
        except FileNotFoundError:
            return None
        problem = _entry_problem(text, json.loads(_dumps(key)))
        if problem is None:
            stored = json.loads(text)
            # the stored text's keys are sorted (canonical JSON); give each record back its
            # fields in the order the trial made them, so that a table read from the cache
            # is written to CSV as the computed one (an entry without the order, as sorted)
            orders = stored.get("fields")
            if orders is None:
                return stored["records"]
            return [{k: r[k] for k in order} for r, order in zip(stored["records"], orders,
                                                                  strict=True)]
        if warn:
            warnings.warn(f"cache entry {path} {problem}: computing the trial again",
                          CacheWarning, stacklevel=3)  # fmt: skip
        return None

    def store(self, seed, kwargs, records):
        key, path = self._key(seed, kwargs)
        self.folder.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(_dumps({"key": key, "records": records, "checksum": _checksum(records),
                               "fields": [list(r) for r in records]}))
        os.replace(tmp, path)  # atomic: a reader sees the whole file or none
        self.release(seed, kwargs)

    def claim(self, seed, kwargs):
        """Claim a trial for this process; False if another live sweep holds it."""
        _, path = self._key(seed, kwargs)
        claim = path.with_suffix(".claim")
        self.folder.mkdir(parents=True, exist_ok=True)
        for _ in range(2):
            try:
                fd = os.open(claim, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                if not _stale(claim):
                    return False
                with contextlib.suppress(FileNotFoundError):
                    claim.unlink()
                continue
            with os.fdopen(fd, "w") as f:
                json.dump({"host": socket.gethostname(), "pid": os.getpid(),
                           "time": time.time()}, f)  # fmt: skip
            self.claimed.add(claim)
            return True
        return False

    def release(self, seed, kwargs):
        _, path = self._key(seed, kwargs)
        self._unlink(path.with_suffix(".claim"))

    def release_all(self):
        for claim in list(self.claimed):
            self._unlink(claim)

    def _unlink(self, claim):
        if claim in self.claimed:
            self.claimed.discard(claim)
            with contextlib.suppress(FileNotFoundError):
                claim.unlink()


def _checksum(records):
    return hashlib.sha256(_dumps(records).encode()).hexdigest()


def _entry_problem(text, key):
    """Why a cache file's text cannot be used (a phrase), or None if it can."""
    try:
        stored = json.loads(text)
    except json.JSONDecodeError:
        return "is not valid JSON (cut short?)"
    if not isinstance(stored, dict):
        return f"holds a JSON {type(stored).__name__}, not an entry"
    if stored.get("key") != key:
        return "belongs to another trial (its key differs)"
    records = stored.get("records")
    if not isinstance(records, list) or not records or not all(
        isinstance(r, dict) for r in records
    ):
        return f"has no records (got {records!r:.40})"
    if stored.get("checksum") != _checksum(records):
        return "was edited (its checksum does not match its records)"
    fields = stored.get("fields", None)
    if fields is not None and (
        not isinstance(fields, list) or len(fields) != len(records)
        or not all(isinstance(f, list) and len(f) == len(r) and set(f) == set(r)
                   for f, r in zip(fields, records, strict=False))
    ):
        return "has a field order that does not match its records"
    return None


def _stale(claim):
    """Whether a claim file was left by a sweep that is gone."""
    try:
        info = json.loads(claim.read_text())
        host, pid, since = info["host"], int(info["pid"]), float(info["time"])
    except FileNotFoundError:
        return True
    except (ValueError, KeyError, TypeError):  # half-written: judge by its age
        try:
            return time.time() - claim.stat().st_mtime > 60.0
        except FileNotFoundError:
            return True
    if time.time() - since > CLAIM_STALE_SECONDS:
        return True
    if host != socket.gethostname():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:  # alive, another user's
        return False
    return False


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
    """``"module:qualname"`` of a module-level trial function (its cache identity)."""
    if not callable(trial) or isinstance(trial, type):
        raise TypeError(f"trial must be a module-level function; got {trial!r}")
    name = f"{getattr(trial, '__module__', '?')}:{getattr(trial, '__qualname__', '?')}"
    try:
        same = _resolve(name) is trial
    except (ImportError, AttributeError, ValueError):
        same = False
    if not same:
        raise ValueError(
            f"trial must be importable by name for process and Dask workers (a module-level "
            f"function); {trial!r} is not reachable as {name!r}"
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
