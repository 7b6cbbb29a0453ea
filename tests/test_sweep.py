"""Tests of topotrack.experiments.sweep: backends agree, the cache resumes, bad arguments."""

import csv
import json
import math
import os
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import stand_ins

from topotrack.experiments import sweep as engine

GRID = {"sigma_angle": [100e-6, 400e-6, 800e-6]}


def sweep(tmp_path=None, **kw):
    options = dict(grid=GRID, n_trials=6, backend="serial", progress=False)
    options.update(kw)
    if tmp_path is None:
        options.setdefault("use_cache", False)
    else:
        options.setdefault("cache_dir", tmp_path)
    return engine.monte_carlo(stand_ins.example_trial, **options)


def test_table_layout_and_labels():
    table = sweep()
    assert len(table) == 3 * 6 * 2
    assert [r["point"] for r in table[:12]] == [0] * 12
    assert [r["trial"] for r in table[:4]] == [0, 0, 1, 1]
    assert [r["tracker"] for r in table[:2]] == ["kinematic", "behavior"]
    seeds = engine.trial_seeds(0, 6)
    # common random numbers: the same trial seeds at every level
    for p in range(3):
        assert [r["seed"] for r in table if r["point"] == p][::2] == seeds
    # each record is exactly the trial's, plus the labels
    first = stand_ins.example_trial(seeds[1], sigma_angle=400e-6)
    got = [r for r in table if r["point"] == 1 and r["trial"] == 1]
    assert engine.deterministic_view(got) == engine.deterministic_view(
        [{"point": 1, "trial": 1, **r} for r in first]
    )


def test_grid_is_a_cartesian_product_and_labels_missing_keys():
    table = engine.monte_carlo(
        stand_ins.example_trial, n_trials=2,
        grid={"sigma_angle": [1e-4, 5e-4], "scale_behavior": [1e-4, 1e-3]},
        backend="serial", use_cache=False, progress=False,
    )
    points = {(r["sigma_angle"], r["scale_behavior"]) for r in table}
    assert points == {(1e-4, 1e-4), (1e-4, 1e-3), (5e-4, 1e-4), (5e-4, 1e-3)}
    # every grid parameter reached the trial
    for r in table:
        (direct,) = [
            d for d in stand_ins.example_trial(r["seed"], sigma_angle=r["sigma_angle"],
                                        scale_behavior=r["scale_behavior"])
            if d["tracker"] == r["tracker"]
        ]
        assert (r["correct"], r["idf1"]) == (direct["correct"], direct["idf1"])


def test_serial_joblib_and_dask_give_the_same_table():
    serial = sweep()
    joblib = sweep(backend="joblib", n_jobs=2)
    dask = sweep(backend="dask", n_jobs=2, processes=False)
    assert engine.table_digest(serial) == engine.table_digest(joblib) == engine.table_digest(dask)
    # NaN correction times survive the workers (they are why == is not used)
    assert any(math.isnan(r["correction_time"]) for r in dask)
    assert engine.table_digest(serial) != engine.table_digest(sweep(seed=1))


def test_dask_with_a_connected_client():
    distributed = pytest.importorskip("distributed")
    with distributed.Client(processes=False, n_workers=1, threads_per_worker=2,
                            dashboard_address=None) as client:
        table = sweep(backend="dask", scheduler=client)
        assert client.status == "running"  # a client we did not open is not closed
    assert engine.table_digest(table) == engine.table_digest(sweep())


def test_interrupted_sweep_resumes_to_the_uninterrupted_table(tmp_path, monkeypatch):
    uninterrupted = sweep(tmp_path / "a")
    calls = []

    def interrupt_after_seven(seed):
        if len(calls) == 7:
            raise KeyboardInterrupt
        calls.append(seed)

    monkeypatch.setattr(stand_ins, "HOOK", interrupt_after_seven)
    with pytest.raises(KeyboardInterrupt):
        sweep(tmp_path / "b")  # nothing is returned: no partial table
    assert len(list((tmp_path / "b").glob("*.json"))) == 7

    calls.clear()
    monkeypatch.setattr(stand_ins, "HOOK", calls.append)
    resumed = sweep(tmp_path / "b")
    assert len(calls) == 18 - 7  # only the missing trials ran
    assert engine.table_digest(resumed) == engine.table_digest(uninterrupted)
    calls.clear()
    again = sweep(tmp_path / "b")
    assert calls == []
    assert engine.table_digest(again) == engine.table_digest(uninterrupted)
    # cached runtimes come back as stored, so the whole table is identical too
    assert [r["runtime"] for r in again] == [r["runtime"] for r in resumed]


def test_cache_key_covers_parameters_version_and_trial(tmp_path, monkeypatch):
    sweep(tmp_path, n_trials=2)
    assert len(list(tmp_path.glob("*.json"))) == 6
    sweep(tmp_path, n_trials=3)  # adds only the third trial of each level
    assert len(list(tmp_path.glob("*.json"))) == 9
    sweep(tmp_path, n_trials=2, trial_kwargs={"scale_kinematic": 2e-4})
    assert len(list(tmp_path.glob("*.json"))) == 15
    sweep(tmp_path, n_trials=2, version="2")
    assert len(list(tmp_path.glob("*.json"))) == 21
    # a corrupt (cut-short) file is recomputed, not trusted
    victim = sorted(tmp_path.glob("*.json"))[0]
    victim.write_text("{\"key\": ")
    with pytest.warns(engine.CacheWarning, match="is not valid JSON"):
        sweep(tmp_path, n_trials=3)
        sweep(tmp_path, n_trials=2, trial_kwargs={"scale_kinematic": 2e-4})
        sweep(tmp_path, n_trials=2, version="2")
    assert victim.read_text().startswith("{")
    assert len(list(tmp_path.glob("*.json"))) == 21


def test_csv_beside_the_figure(tmp_path):
    table = sweep(csv_path=tmp_path / "fig26.csv")
    with (tmp_path / "fig26.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(table)
    assert [float(r["position_rmse"]) for r in rows] == [r["position_rmse"] for r in table]
    assert [r["correct"] == "True" for r in rows] == [r["correct"] for r in table]


def test_csv_leaves_the_wall_clock_out_and_the_timings_file_holds_it(tmp_path, monkeypatch):
    # a fresh process: its first trial is the one that compiles
    monkeypatch.setattr(engine, "_TRIALS_RUN_HERE", [0])
    out = tmp_path / "out"
    table = sweep(tmp_path / "cache", csv_path=out / "fig26.csv",
                  timings_path=tmp_path / "build" / "fig26.csv")
    first = (out / "fig26.csv").read_bytes()
    header = first.decode().splitlines()[0].split(",")
    assert "runtime" not in header and "position_rmse" in header
    with (tmp_path / "build" / "fig26.csv").open(newline="") as f:
        timings = list(csv.DictReader(f))
    assert list(timings[0]) == ["point", "trial", "seed", "tracker", "runtime", "from_cache",
                                "first_in_process"]
    assert [float(t["runtime"]) for t in timings] == [r["runtime"] for r in table]
    assert [(int(t["point"]), int(t["trial"]), t["tracker"]) for t in timings] == [
        (r["point"], r["trial"], r["tracker"]) for r in table]
    # the first trial computed here (both of its tracker rows) is marked, no other
    assert [t["first_in_process"] for t in timings] == ["True"] * 2 + ["False"] * 34
    assert {t["from_cache"] for t in timings} == {"False"}
    # a rerun without the cache measures other times, yet writes the same CSV bytes
    again = sweep(use_cache=False, csv_path=out / "again.csv")
    assert [r["runtime"] for r in again] != [r["runtime"] for r in table]
    assert (out / "again.csv").read_bytes() == first
    # from the cache: every time is an earlier run's, and says so
    sweep(tmp_path / "cache", timings_path=tmp_path / "cached.csv")
    with (tmp_path / "cached.csv").open(newline="") as f:
        cached = list(csv.DictReader(f))
    assert {(t["from_cache"], t["first_in_process"]) for t in cached} == {("True", "False")}


def test_write_timings_refuses_an_origin_of_another_length(tmp_path):
    with pytest.raises(ValueError, match=r"origin must hold one dict per record \(1\)"):
        engine.write_timings([{"trial": 0, "runtime": 1.0}], tmp_path / "t.csv", origin=[])


def test_trial_errors_propagate_and_nothing_is_returned():
    with pytest.raises(ValueError, match="trackers must name"):
        sweep(trial_kwargs={"trackers": ("kinematic", "oracle")}, backend="joblib", n_jobs=2)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"grid": {"sigma_angle": []}}, r"grid\['sigma_angle'\] must hold at least one value"),
        ({"grid": {}}, "grid must be a non-empty mapping"),
        ({"grid": {"sigma_angle": 1e-4}}, "must be a sequence"),
        ({"grid": {"seed": [1, 2]}}, "grid keys must be parameter names"),
        ({"n_trials": 0}, "n_trials must be an integer >= 1; got 0"),
        ({"n_trials": 2.5}, "n_trials must be an integer"),
        ({"backend": "spark"}, "backend must be one of .* got 'spark'"),
        ({"n_jobs": 0}, r"^n_jobs must be a nonzero integer or None, got 0$"),
        ({"seed": -1}, r"^seed must be an integer >= 0, got -1$"),
        ({"scheduler": "tcp://127.0.0.1:8786"}, "scheduler is for backend='dask' only"),
        ({"trial_kwargs": {"sigma_angle": 1.0}}, "must not repeat grid parameters"),
    ],
)
def test_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sweep(**kwargs)


def test_bad_trial():
    with pytest.raises(ValueError, match="importable by name"):
        engine.monte_carlo(lambda seed: [], grid=GRID, n_trials=1, use_cache=False)
    with pytest.raises(TypeError, match="trial must be a module-level function"):
        engine.monte_carlo("tests.stand_ins:example_trial", grid=GRID, n_trials=1)
    with pytest.raises(TypeError, match="must return a non-empty list of dict records"):
        engine.monte_carlo(stand_ins.empty_trial, grid=GRID, n_trials=1, use_cache=False,
                           backend="serial", progress=False)


def test_unreachable_scheduler_fails_fast(tmp_path):
    with pytest.raises(ConnectionError, match=r"scheduler 'tcp://127.0.0.1:9' is unreachable"):
        sweep(tmp_path, backend="dask", scheduler="tcp://127.0.0.1:9", timeout=1)
    assert list(tmp_path.glob("*.json")) == []


def test_unhashable_parameter():
    with pytest.raises(TypeError, match=r"grid\['sigma_angle'\]\[0\] must be built from"):
        sweep(grid={"sigma_angle": [object()]})


# ------------------------------------------------------------------ cache faults (issue 15)


def _one_entry(tmp_path):
    """A one-trial cache: (the table, the entry's path, its parsed content)."""
    table = sweep(tmp_path, grid={"sigma_angle": [400e-6]}, n_trials=1)
    (path,) = tmp_path.glob("*.json")
    return table, path, json.loads(path.read_text())


def test_an_edited_entry_is_refused_and_recomputed(tmp_path):
    table, path, stored = _one_entry(tmp_path)
    stored["records"][0]["correct"] = not stored["records"][0]["correct"]  # still valid JSON
    path.write_text(json.dumps(stored))
    with pytest.warns(engine.CacheWarning, match=r"was edited \(its checksum does not match"):
        again = sweep(tmp_path, grid={"sigma_angle": [400e-6]}, n_trials=1)
    assert engine.table_digest(again) == engine.table_digest(table)
    assert json.loads(path.read_text())["records"][0]["correct"] == table[0]["correct"]


@pytest.mark.parametrize("records", [None, [], "missing", [None], {"correct": True}])
def test_an_entry_without_records_is_recomputed(tmp_path, records):
    table, path, stored = _one_entry(tmp_path)
    if records == "missing":
        del stored["records"]
    else:
        stored["records"] = records
    path.write_text(json.dumps(stored))
    with pytest.warns(engine.CacheWarning, match="has no records"):
        again = sweep(tmp_path, grid={"sigma_angle": [400e-6]}, n_trials=1)
    assert engine.table_digest(again) == engine.table_digest(table)


def test_a_sweep_waits_for_a_trial_another_sweep_claimed(tmp_path, monkeypatch):
    reference = sweep(tmp_path / "ref", n_trials=2)
    # the "other sweep": this process's pid (alive) holds trial 0 of the first level ...
    cache = engine._Cache(tmp_path / "shared", engine._trial_name(stand_ins.example_trial), "1")
    seed0 = engine.trial_seeds(0, 2)[0]
    kwargs = {"sigma_angle": GRID["sigma_angle"][0]}
    other = engine._Cache(cache.folder, cache.base["trial"], "1")
    assert other.claim(seed0, kwargs)
    # ... and stores it while this sweep waits
    records = [dict(r) for r in stand_ins.example_trial(seed0, **kwargs)]
    timer = threading.Timer(1.0, other.store, (seed0, kwargs, records))
    calls = []
    monkeypatch.setattr(stand_ins, "HOOK", calls.append)
    timer.start()
    try:
        shared = sweep(tmp_path / "shared", n_trials=2)
    finally:
        timer.join()
    assert calls.count(seed0) == len(GRID["sigma_angle"]) - 1  # not at the claimed level
    assert len(calls) == 3 * 2 - 1
    assert engine.deterministic_view(shared) == engine.deterministic_view(reference)
    assert list((tmp_path / "shared").glob("*.claim")) == []


def test_a_claim_of_a_dead_process_is_taken_over(tmp_path):
    done = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)  # fmt: skip
    dead = int(done.stdout)
    table = sweep(tmp_path / "a", n_trials=1)
    cache = engine._Cache(tmp_path / "b", engine._trial_name(stand_ins.example_trial), "1")
    for point in GRID["sigma_angle"]:
        _, path = cache._key(engine.trial_seeds(0, 1)[0], {"sigma_angle": point})
        path.parent.mkdir(parents=True, exist_ok=True)
        path.with_suffix(".claim").write_text(json.dumps(
            {"host": socket.gethostname(), "pid": dead, "time": time.time()}))
    again = sweep(tmp_path / "b", n_trials=1)
    assert engine.deterministic_view(again) == engine.deterministic_view(table)
    assert list((tmp_path / "b").glob("*.claim")) == []


_CONCURRENT = """
import sys
import stand_ins
from topotrack.experiments import sweep as engine
log = open(sys.argv[2], "a")
stand_ins.HOOK = lambda seed: (log.write(f"{seed}\\n"), log.flush())
table = engine.monte_carlo(stand_ins.example_trial, grid={"sigma_angle": [1e-4, 4e-4, 8e-4]},
                           n_trials=8, trial_kwargs={"cost": 200}, backend="serial",
                           cache_dir=sys.argv[1], progress=False)
print(engine.table_digest(table))
"""


def test_two_concurrent_sweeps_on_one_cache_compute_each_trial_once(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(Path(__file__).parent), str(Path(engine.__file__).parents[2])]))
    logs = [tmp_path / "calls0.txt", tmp_path / "calls1.txt"]
    runs = [subprocess.Popen([sys.executable, "-c", _CONCURRENT, str(tmp_path / "cache"),
                              str(log)], env=env, stdout=subprocess.PIPE, text=True)
            for log in logs]  # fmt: skip
    digests = [run.communicate(timeout=300)[0].strip() for run in runs]
    assert [run.returncode for run in runs] == [0, 0]
    calls = [line for log in logs for line in log.read_text().split()]
    assert len(calls) == 3 * 8  # each trial once, over both sweeps
    assert digests[0] == digests[1]
    assert len(list((tmp_path / "cache").glob("*.json"))) == 3 * 8
    assert list((tmp_path / "cache").glob("*.claim")) == []


def test_a_table_read_from_the_cache_writes_the_same_csv_as_the_computed_one(tmp_path):
    # the cache's JSON has sorted keys; the records come back in the trial's field order
    computed = sweep(tmp_path / "cache")
    cached = sweep(tmp_path / "cache")
    assert [list(r) for r in cached] == [list(r) for r in computed]
    assert list(computed[0])[:3] != sorted(computed[0])[:3]  # the order is not just sorted
    a = engine.write_csv(computed, tmp_path / "a.csv").read_bytes()
    b = engine.write_csv(cached, tmp_path / "b.csv").read_bytes()
    assert a == b


def test_a_cache_entry_whose_field_order_does_not_match_is_computed_again(tmp_path):
    sweep(tmp_path)
    entry = sorted(tmp_path.glob("*.json"))[0]
    stored = json.loads(entry.read_text())
    stored["fields"][0] = stored["fields"][0][:-1]
    entry.write_text(json.dumps(stored))
    with pytest.warns(engine.CacheWarning, match="field order"):
        table = sweep(tmp_path)
    assert engine.table_digest(table) == engine.table_digest(sweep())
