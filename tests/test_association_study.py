"""Tests of topotrack.experiments.association_study: the fig26 study and its sweeps, for real."""

import csv

import pytest

from topotrack.experiments import association_study, statistics
from topotrack.experiments import sweep as engine
from topotrack.experiments.intersection_trial import run_intersection_trial


@pytest.mark.slow
def test_real_trial_gives_the_same_table_on_every_backend():
    # short trials (8 s before green, 12 s after) keep the test fast; same code path
    short = {"trackers": ("kinematic", "behavior"), "lead_time": 8.0, "duration_after": 12.0}
    kw = dict(grid={"sigma_angle": [100e-6, 600e-6]}, n_trials=3, use_cache=False,
              progress=False, trial_kwargs=short)
    serial = engine.monte_carlo(run_intersection_trial, backend="serial", **kw)
    joblib = engine.monte_carlo(run_intersection_trial, backend="joblib", n_jobs=2, **kw)
    dask = engine.monte_carlo(run_intersection_trial, backend="dask", n_jobs=2, processes=False,
                              **kw)
    assert len(serial) == 2 * 3 * 2
    assert engine.table_digest(serial) == engine.table_digest(joblib) == engine.table_digest(dask)
    assert {r["sigma_angle"] for r in serial} == {100e-6, 600e-6}


@pytest.mark.slow
def test_detection_trial_is_the_intersection_trial_with_that_curve():
    from topotrack.tracking import SpeedDetectionModel

    short = {"trackers": ("kinematic",), "lead_time": 8.0, "duration_after": 12.0}
    (got,) = association_study.detection_trial(4, v_ref=3.0, **short)
    (want,) = run_intersection_trial(4, detection=SpeedDetectionModel(v_ref=3.0), **short)
    assert (got["v_ref"], got["p_min"], got["p_max"]) == (3.0, 0.02, 0.95)
    assert engine.table_digest([{k: got[k] for k in want}]) == engine.table_digest([want])


def test_detection_models_enter_the_cache_key(tmp_path):
    # two detection curves are two cache entries; the same curve again is a cache hit
    from topotrack.tracking import SpeedDetectionModel

    short = {"trackers": ("kinematic",), "lead_time": 4.0, "duration_after": 4.0,
             "sigma_angle": 3e-4}
    for v_ref in (1.0, 2.0, 1.0):
        engine.monte_carlo(run_intersection_trial, grid={"detection": [
            SpeedDetectionModel(v_ref=v_ref)]}, n_trials=1, trial_kwargs=short,
            backend="serial", progress=False, cache_dir=tmp_path)
    assert len(list(tmp_path.glob("*.json"))) == 2


def test_cli_prints_rates_paired_test_and_crossings(tmp_path, capsys):
    from topotrack.__main__ import main

    assert main(["montecarlo", "--levels", "100", "800", "--trials", "2", "--backend", "serial",
                 "--no-progress", "--cache-dir", str(tmp_path), "--csv",
                 str(tmp_path / "t.csv")]) == 0
    out = capsys.readouterr().out
    table = association_study.noise_sweep([100e-6, 800e-6], n_trials=2, backend="serial",
                                          progress=False, cache_dir=tmp_path)
    (low,) = [r for r in statistics.summarize_trials(table)
              if r["sigma_angle"] == 100e-6 and r["tracker"] == "kinematic"]
    assert f"kinematic: {low['n_correct']:4d}/2" in out
    assert "McNemar p =" in out and "falls below 90% at" in out
    # the table as typed (100 urad is 0.0001 rad, not 9.999999999999999e-05), no wall-clock
    # column; the run times beside it, the first trial of the process marked as compiling
    with (tmp_path / "t.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert sorted({r["sigma_angle"] for r in rows}) == ["0.0001", "0.0008"]
    assert "runtime" not in rows[0] and len(rows) == len(table)
    with (tmp_path / "t.timings.csv").open(newline="") as f:
        timings = list(csv.DictReader(f))
    assert [(t["point"], t["trial"], t["tracker"]) for t in timings] == [
        (r["point"], r["trial"], r["tracker"]) for r in rows]
    assert all(float(t["runtime"]) > 0 for t in timings)
    assert {t["from_cache"] for t in timings} == {"False"}


@pytest.mark.parametrize("argv", [["--trials", "0"], ["--jobs", "0"], ["--threshold", "2"],
                                  ["--levels", "-5"], ["--trackers", "kalman"]])
def test_cli_refuses_bad_arguments_with_one_line_and_status_2(argv, capsys):
    from topotrack.__main__ import main

    with pytest.raises(SystemExit) as stop:
        main(["montecarlo", *argv])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("python -m topotrack montecarlo: error: argument --")


@pytest.mark.parametrize("levels", [["100"], ["100", "100"]])
def test_cli_one_level_sweep_prints_no_crossing(levels, tmp_path, capsys):
    from topotrack.__main__ import main

    assert main(["montecarlo", "--levels", *levels, "--trials", "1", "--trackers", "kinematic",
                 "--backend", "serial", "--no-progress", "--cache-dir", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "one level: no crossing" in out and "falls below" not in out
