"""Tests of topotrack.experiments.statistics: Wilson, McNemar, Newcombe, threshold crossings."""

import math

import numpy as np
import pytest
import stand_ins
from scipy import stats

from topotrack.experiments import statistics
from topotrack.experiments import sweep as engine
from topotrack.experiments.statistics import wilson_interval

GRID = {"sigma_angle": [100e-6, 400e-6, 800e-6]}


def sweep(**kw):
    options = dict(grid=GRID, n_trials=6, backend="serial", progress=False, use_cache=False)
    options.update(kw)
    return engine.monte_carlo(stand_ins.example_trial, **options)


def test_summary_against_scipy_wilson_and_by_hand():
    table = sweep(n_trials=20)
    summary = statistics.summarize_trials(table)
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
        statistics.summarize_trials([{"sigma_angle": 1, "tracker": "k", "correct": 0.5}])
    with pytest.raises(ValueError, match="records must have the key 'sigma_angle'"):
        statistics.summarize_trials([{"tracker": "k", "correct": True}])


def test_mcnemar_exact_by_hand():
    # b=1, c=9: p = 2 * (C(10,0) + C(10,1)) / 2^10
    assert statistics.mcnemar_exact(1, 9) == pytest.approx(22 / 1024)
    assert statistics.mcnemar_exact(9, 1) == pytest.approx(22 / 1024)
    assert statistics.mcnemar_exact(3, 3) == 1.0
    assert statistics.mcnemar_exact(0, 0) == 1.0
    assert statistics.mcnemar_exact(0, 5) == pytest.approx(2 / 32)
    with pytest.raises(ValueError, match="b must be a non-negative integer count"):
        statistics.mcnemar_exact(-1, 2)


def test_paired_comparison_on_a_hand_made_table():
    # per level: 5 both right, 1 only kinematic, 6 only behavior, 2 neither
    pattern = [(1, 1)] * 5 + [(1, 0)] + [(0, 1)] * 6 + [(0, 0)] * 2
    rows = [
        {"sigma_angle": 3e-4, "seed": s, "tracker": t, "correct": bool(ok)}
        for s, (k, b) in enumerate(pattern)
        for t, ok in (("kinematic", k), ("behavior", b))
    ]
    (r,) = statistics.paired_comparison(rows)
    assert (r["n_pairs"], r["both"], r["baseline_only"], r["treatment_only"], r["neither"]) == (
        14, 5, 1, 6, 2)
    assert r["difference"] == pytest.approx(5 / 14)
    assert r["mcnemar_p"] == pytest.approx(2 * (1 + 7) / 2**7)
    assert r["difference_low"] < 5 / 14 < r["difference_high"]
    with pytest.raises(ValueError, match="trials must be paired"):
        statistics.paired_comparison(rows[:-1])


def test_newcombe_interval_properties():
    # phi = 0 when 0 <= ad - bc <= n/2: the square-and-add of the two Wilson intervals
    a, b, c, d = 2, 2, 2, 2  # ad - bc = 0
    n = 8
    p1 = p2 = 0.5
    l1, u1 = wilson_interval(p1, n)
    low, high = statistics.newcombe_paired_interval(a, b, c, d)
    assert low == pytest.approx(-math.hypot(p2 - l1, u1 - p1))
    assert high == pytest.approx(math.hypot(u1 - p2, p1 - l1))
    # swapping the trackers mirrors the interval
    lo1, hi1 = statistics.newcombe_paired_interval(14, 0, 5, 22)
    lo2, hi2 = statistics.newcombe_paired_interval(14, 5, 0, 22)
    assert (lo2, hi2) == pytest.approx((-hi1, -lo1))
    assert lo1 < 5 / 41 < hi1
    # no discordant pairs: the interval still has width and contains 0
    lo, hi = statistics.newcombe_paired_interval(10, 0, 0, 10)
    assert lo < 0 < hi
    with pytest.raises(ValueError, match="at least one pair"):
        statistics.newcombe_paired_interval(0, 0, 0, 0)


def test_newcombe_interval_covers_in_simulation():
    # coverage of the paired difference over many simulated tables near 95 %
    rng = np.random.default_rng(0)
    probs = np.array([0.6, 0.05, 0.25, 0.1])  # a, b, c, d cells; true difference 0.2
    hits = 0
    for _ in range(400):
        a, b, c, d = rng.multinomial(60, probs)
        lo, hi = statistics.newcombe_paired_interval(int(a), int(b), int(c), int(d))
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
    out = {r["tracker"]: r for r in statistics.threshold_crossing(table, n_boot=300, seed=1)}
    assert out["mid"]["crossing"] == pytest.approx(1.5)
    assert out["mid"]["crossing_low"] <= 1.5 <= out["mid"]["crossing_high"]
    assert out["early"]["crossing"] == -math.inf
    assert out["late"]["crossing"] == math.inf
    assert out["late"]["crossing_low"] == math.inf  # every resample is right every time
    # at threshold 0.5: between 2 (0.8) and 3 (0.2) -> 2 + 0.3/0.6 = 2.5
    out = {r["tracker"]: r for r in statistics.threshold_crossing(table, threshold=0.5, n_boot=10)}
    assert out["mid"]["crossing"] == pytest.approx(2.5)
    again = statistics.threshold_crossing(table, n_boot=300, seed=1)
    assert again == statistics.threshold_crossing(table, n_boot=300, seed=1)
    with pytest.raises(ValueError, match=r"^threshold must be a finite number in \(0, 1\], got "):
        statistics.threshold_crossing(table, threshold=0)
    with pytest.raises(ValueError, match="every tracker needs a record"):
        statistics.threshold_crossing(table[:-1])
