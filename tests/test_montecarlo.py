"""Tests of topotrack.experiments.montecarlo: backends agree, the cache resumes, statistics."""

import csv
import math

import numpy as np
import pytest
from scipy import stats

from topotrack.experiments import montecarlo as mc
from topotrack.experiments import wilson_interval

TRIAL = "topotrack.experiments.montecarlo:example_trial"
GRID = {"sigma_angle": [100e-6, 400e-6, 800e-6]}


def sweep(tmp_path=None, **kw):
    options = dict(grid=GRID, n_trials=6, backend="serial", progress=False)
    options.update(kw)
    if tmp_path is None:
        options.setdefault("use_cache", False)
    else:
        options.setdefault("cache_dir", tmp_path)
    return mc.monte_carlo(TRIAL, **options)


# ----------------------------------------------------------------------------- the sweep


def test_table_layout_and_labels():
    table = sweep()
    assert len(table) == 3 * 6 * 2
    assert [r["point"] for r in table[:12]] == [0] * 12
    assert [r["trial"] for r in table[:4]] == [0, 0, 1, 1]
    assert [r["tracker"] for r in table[:2]] == ["kinematic", "behavior"]
    seeds = mc.trial_seeds(0, 6)
    # common random numbers: the same trial seeds at every level
    for p in range(3):
        assert [r["seed"] for r in table if r["point"] == p][::2] == seeds
    # each record is exactly the trial's, plus the labels
    first = mc.example_trial(seeds[1], sigma_angle=400e-6)
    got = [r for r in table if r["point"] == 1 and r["trial"] == 1]
    assert mc.deterministic_view(got) == mc.deterministic_view(
        [{"point": 1, "trial": 1, **r} for r in first]
    )


def test_grid_is_a_cartesian_product_and_labels_missing_keys():
    table = mc.monte_carlo(
        TRIAL, grid={"sigma_angle": [1e-4, 5e-4], "scale_behavior": [1e-4, 1e-3]}, n_trials=2,
        backend="serial", use_cache=False, progress=False,
    )
    points = {(r["sigma_angle"], r["scale_behavior"]) for r in table}
    assert points == {(1e-4, 1e-4), (1e-4, 1e-3), (5e-4, 1e-4), (5e-4, 1e-3)}
    # every grid parameter reached the trial
    for r in table:
        (direct,) = [
            d for d in mc.example_trial(r["seed"], sigma_angle=r["sigma_angle"],
                                        scale_behavior=r["scale_behavior"])
            if d["tracker"] == r["tracker"]
        ]
        assert (r["correct"], r["idf1"]) == (direct["correct"], direct["idf1"])


def test_serial_joblib_and_dask_give_the_same_table():
    serial = sweep()
    joblib = sweep(backend="joblib", n_jobs=2)
    dask = sweep(backend="dask", n_jobs=2, processes=False)
    assert mc.table_digest(serial) == mc.table_digest(joblib) == mc.table_digest(dask)
    # NaN correction times survive the workers (they are why == is not used)
    assert any(math.isnan(r["correction_time"]) for r in dask)
    assert mc.table_digest(serial) != mc.table_digest(sweep(seed=1))


def test_dask_with_a_connected_client():
    distributed = pytest.importorskip("distributed")
    with distributed.Client(processes=False, n_workers=1, threads_per_worker=2,
                            dashboard_address=None) as client:
        table = sweep(backend="dask", scheduler=client)
        assert client.status == "running"  # a client we did not open is not closed
    assert mc.table_digest(table) == mc.table_digest(sweep())


def test_interrupted_sweep_resumes_to_the_uninterrupted_table(tmp_path, monkeypatch):
    uninterrupted = sweep(tmp_path / "a")
    calls = []
    original = mc.example_trial

    def interrupted(seed, **kw):
        if len(calls) == 7:
            raise KeyboardInterrupt
        calls.append(seed)
        return original(seed, **kw)

    monkeypatch.setattr(mc, "example_trial", interrupted)
    with pytest.raises(KeyboardInterrupt):
        sweep(tmp_path / "b")  # nothing is returned: no partial table
    assert len(list((tmp_path / "b").glob("*.json"))) == 7

    calls.clear()

    def counting(seed, **kw):
        calls.append(seed)
        return original(seed, **kw)

    monkeypatch.setattr(mc, "example_trial", counting)
    resumed = sweep(tmp_path / "b")
    assert len(calls) == 18 - 7  # only the missing trials ran
    assert mc.table_digest(resumed) == mc.table_digest(uninterrupted)
    calls.clear()
    again = sweep(tmp_path / "b")
    assert calls == []
    assert mc.table_digest(again) == mc.table_digest(uninterrupted)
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


def test_trial_errors_propagate_and_nothing_is_returned():
    with pytest.raises(ValueError, match="trackers must name"):
        sweep(trial_kwargs={"trackers": ("kinematic", "oracle")}, backend="joblib", n_jobs=2)


# ----------------------------------------------------------------------------- bad arguments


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
        ({"n_jobs": 0}, "n_jobs must be a positive integer or -1"),
        ({"seed": -1}, "seed must be a non-negative integer"),
        ({"scheduler": "tcp://127.0.0.1:8786"}, "scheduler is for backend='dask' only"),
        ({"trial_kwargs": {"sigma_angle": 1.0}}, "must not repeat grid parameters"),
    ],
)
def test_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sweep(**kwargs)


def test_bad_trial():
    with pytest.raises(ValueError, match="importable by name"):
        mc.monte_carlo(lambda seed: [], grid=GRID, n_trials=1, use_cache=False)
    with pytest.raises(ValueError, match="has no function 'nope'"):
        mc.monte_carlo("topotrack.experiments.montecarlo:nope", grid=GRID, n_trials=1)
    with pytest.raises(ValueError, match="'module:function'"):
        mc.monte_carlo("topotrack.experiments.montecarlo", grid=GRID, n_trials=1)


def test_unreachable_scheduler_fails_fast(tmp_path):
    with pytest.raises(ConnectionError, match=r"scheduler 'tcp://127.0.0.1:9' is unreachable"):
        sweep(tmp_path, backend="dask", scheduler="tcp://127.0.0.1:9", timeout=1)
    assert list(tmp_path.glob("*.json")) == []


def test_unhashable_parameter():
    with pytest.raises(TypeError, match=r"grid\['sigma_angle'\]\[0\] must be built from"):
        sweep(grid={"sigma_angle": [object()]})


# ----------------------------------------------------------------------------- statistics


def test_summary_against_scipy_wilson_and_by_hand():
    table = sweep(n_trials=20)
    summary = mc.summarize_trials(table)
    assert [(r["sigma_angle"], r["tracker"]) for r in summary][:2] == [
        (100e-6, "kinematic"), (100e-6, "behavior")]
    for row in summary:
        rows = [r for r in table if r["sigma_angle"] == row["sigma_angle"]
                and r["tracker"] == row["tracker"]]
        x = sum(r["correct"] for r in rows)
        assert (row["n_trials"], row["n_correct"]) == (20, x)
        ci = stats.binomtest(x, 20).proportion_ci(confidence_level=0.95, method="wilson")
        assert (row["success_low"], row["success_high"]) == pytest.approx((ci.low, ci.high))
        times = [r["correction_time"] for r in rows if r["correct"]]
        assert row["corrected_fraction"] == len(times) / 20
        if times:
            assert row["correction_time_median"] == np.median(times)
    rates = {(r["sigma_angle"], r["tracker"]): r["success_rate"] for r in summary}
    assert rates[(800e-6, "kinematic")] < rates[(100e-6, "kinematic")]


def test_summary_rejects_non_boolean_outcomes():
    with pytest.raises(ValueError, match="correct must be boolean"):
        mc.summarize_trials([{"sigma_angle": 1, "tracker": "k", "correct": 0.5}])
    with pytest.raises(ValueError, match="records must have the key 'sigma_angle'"):
        mc.summarize_trials([{"tracker": "k", "correct": True}])


def test_mcnemar_exact_by_hand():
    # b=1, c=9: p = 2 * (C(10,0) + C(10,1)) / 2^10
    assert mc.mcnemar_exact(1, 9) == pytest.approx(22 / 1024)
    assert mc.mcnemar_exact(9, 1) == pytest.approx(22 / 1024)
    assert mc.mcnemar_exact(3, 3) == 1.0
    assert mc.mcnemar_exact(0, 0) == 1.0
    assert mc.mcnemar_exact(0, 5) == pytest.approx(2 / 32)
    with pytest.raises(ValueError, match="b must be a non-negative integer count"):
        mc.mcnemar_exact(-1, 2)


def test_paired_comparison_on_a_hand_made_table():
    # per level: 5 both right, 1 only kinematic, 6 only behavior, 2 neither
    pattern = [(1, 1)] * 5 + [(1, 0)] + [(0, 1)] * 6 + [(0, 0)] * 2
    rows = [
        {"sigma_angle": 3e-4, "seed": s, "tracker": t, "correct": bool(ok)}
        for s, (k, b) in enumerate(pattern)
        for t, ok in (("kinematic", k), ("behavior", b))
    ]
    (r,) = mc.paired_comparison(rows)
    assert (r["n_pairs"], r["both"], r["baseline_only"], r["treatment_only"], r["neither"]) == (
        14, 5, 1, 6, 2)
    assert r["difference"] == pytest.approx(5 / 14)
    assert r["mcnemar_p"] == pytest.approx(2 * (1 + 7) / 2**7)
    assert r["difference_low"] < 5 / 14 < r["difference_high"]
    with pytest.raises(ValueError, match="trials must be paired"):
        mc.paired_comparison(rows[:-1])


def test_newcombe_interval_properties():
    # phi = 0 when 0 <= ad - bc <= n/2: the square-and-add of the two Wilson intervals
    a, b, c, d = 2, 2, 2, 2  # ad - bc = 0
    n = 8
    p1 = p2 = 0.5
    l1, u1 = wilson_interval(p1, n)
    low, high = mc.newcombe_paired_interval(a, b, c, d)
    assert low == pytest.approx(-math.hypot(p2 - l1, u1 - p1))
    assert high == pytest.approx(math.hypot(u1 - p2, p1 - l1))
    # swapping the trackers mirrors the interval
    lo1, hi1 = mc.newcombe_paired_interval(14, 0, 5, 22)
    lo2, hi2 = mc.newcombe_paired_interval(14, 5, 0, 22)
    assert (lo2, hi2) == pytest.approx((-hi1, -lo1))
    assert lo1 < 5 / 41 < hi1
    # no discordant pairs: the interval still has width and contains 0
    lo, hi = mc.newcombe_paired_interval(10, 0, 0, 10)
    assert lo < 0 < hi
    with pytest.raises(ValueError, match="at least one pair"):
        mc.newcombe_paired_interval(0, 0, 0, 0)


def test_newcombe_interval_covers_in_simulation():
    # coverage of the paired difference over many simulated tables near 95 %
    rng = np.random.default_rng(0)
    probs = np.array([0.6, 0.05, 0.25, 0.1])  # a, b, c, d cells; true difference 0.2
    hits = 0
    for _ in range(400):
        a, b, c, d = rng.multinomial(60, probs)
        lo, hi = mc.newcombe_paired_interval(int(a), int(b), int(c), int(d))
        hits += lo <= 0.2 <= hi
    assert 0.91 <= hits / 400 <= 0.99


def test_threshold_crossing_by_hand_and_censoring():
    def rows(counts, tracker):
        return [{"sigma_angle": x, "seed": s, "tracker": tracker, "correct": s < n}
                for x, n in counts for s in range(10)]

    # rates 1.0, 0.8, 0.2: crosses 0.9 halfway between 1 and 2
    # "early" is below at the first level; "late" never falls below
    table = (rows([(1.0, 10), (2.0, 8), (3.0, 2)], "mid")
             + rows([(1.0, 5), (2.0, 5), (3.0, 5)], "early")
             + rows([(1.0, 10), (2.0, 10), (3.0, 10)], "late"))
    out = {r["tracker"]: r for r in mc.threshold_crossing(table, n_boot=300, seed=1)}
    assert out["mid"]["crossing"] == pytest.approx(1.5)
    assert out["mid"]["crossing_low"] <= 1.5 <= out["mid"]["crossing_high"]
    assert out["early"]["crossing"] == -math.inf
    assert out["late"]["crossing"] == math.inf
    assert out["late"]["crossing_low"] == math.inf  # every resample is right every time
    # at threshold 0.5: between 2 (0.8) and 3 (0.2) -> 2 + 0.3/0.6 = 2.5
    out = {r["tracker"]: r for r in mc.threshold_crossing(table, threshold=0.5, n_boot=10)}
    assert out["mid"]["crossing"] == pytest.approx(2.5)
    again = mc.threshold_crossing(table, n_boot=300, seed=1)
    assert again == mc.threshold_crossing(table, n_boot=300, seed=1)
    with pytest.raises(ValueError, match="threshold must be in"):
        mc.threshold_crossing(table, threshold=0)
    with pytest.raises(ValueError, match="every tracker needs a record"):
        mc.threshold_crossing(table[:-1])


# ----------------------------------------------------------------------------- the real trial


def _real_trackers():
    # the behavior tracker once its module and its shipped model exist (issue 7)
    try:
        from topotrack.tracking.behavior import load_behavior_models

        load_behavior_models()
    except (ImportError, FileNotFoundError):
        return ("kinematic",)
    return ("kinematic", "behavior")


@pytest.mark.slow
def test_real_trial_gives_the_same_table_on_every_backend():
    # short trials (8 s before green, 12 s after) keep the test fast; same code path
    short = {"trackers": _real_trackers(), "lead_time": 8.0, "duration_after": 12.0}
    kw = dict(grid={"sigma_angle": [100e-6, 600e-6]}, n_trials=3, use_cache=False,
              progress=False, trial_kwargs=short)
    serial = mc.monte_carlo(mc.DEFAULT_TRIAL, backend="serial", **kw)
    joblib = mc.monte_carlo(mc.DEFAULT_TRIAL, backend="joblib", n_jobs=2, **kw)
    dask = mc.monte_carlo(mc.DEFAULT_TRIAL, backend="dask", n_jobs=2, processes=False, **kw)
    assert len(serial) == 2 * 3 * len(_real_trackers())
    assert mc.table_digest(serial) == mc.table_digest(joblib) == mc.table_digest(dask)
    assert {r["sigma_angle"] for r in serial} == {100e-6, 600e-6}


@pytest.mark.slow
def test_detection_trial_is_the_intersection_trial_with_that_curve():
    from topotrack.experiments.intersection import run_intersection_trial
    from topotrack.tracking import SpeedDetectionModel

    short = {"trackers": ("kinematic",), "lead_time": 8.0, "duration_after": 12.0}
    (got,) = mc.detection_trial(4, v_ref=3.0, **short)
    (want,) = run_intersection_trial(4, detection=SpeedDetectionModel(v_ref=3.0), **short)
    assert (got["v_ref"], got["p_min"], got["p_max"]) == (3.0, 0.02, 0.95)
    assert mc.table_digest([{k: got[k] for k in want}]) == mc.table_digest([want])


def test_detection_models_enter_the_cache_key(tmp_path):
    from topotrack.tracking import SpeedDetectionModel

    one = mc._canonical(SpeedDetectionModel(v_ref=1.0), "detection")
    two = mc._canonical(SpeedDetectionModel(v_ref=2.0), "detection")
    assert one != two and one["v_ref"] == 1.0
    assert one == mc._canonical(SpeedDetectionModel(v_ref=1.0), "detection")


def test_cli_prints_rates_paired_test_and_crossings(tmp_path, capsys):
    import argparse

    parser = argparse.ArgumentParser()
    mc.add_cli_arguments(parser)
    args = parser.parse_args(["--trial", TRIAL, "--levels", "100", "800", "--trials", "5",
                              "--backend", "serial", "--no-progress", "--cache-dir",
                              str(tmp_path), "--csv", str(tmp_path / "t.csv")])
    assert mc.run_cli(args) == 0
    out = capsys.readouterr().out
    table = sweep(grid={"sigma_angle": [100e-6, 800e-6]}, n_trials=5)
    (low,) = [r for r in mc.summarize_trials(table)
              if r["sigma_angle"] == 100e-6 and r["tracker"] == "kinematic"]
    assert f"kinematic: {low['n_correct']:4d}/5" in out
    assert "McNemar p =" in out and "falls below 90% at" in out
    assert (tmp_path / "t.csv").exists()
