"""Tests of topotrack.experiments.ablation: the paired ablation table by hand, the trial wiring."""

import numpy as np
import pytest
from scipy import stats

from topotrack.experiments import ablation
from topotrack.experiments import intersection_trial as trial_module
from topotrack.experiments.ablation import ABLATION_TRACKERS, ablation_table, run_ablation

# (seed, kinematic correct, behavior-w10 correct, its correction time)
OUTCOMES = [(0, False, True, 12.0), (1, True, True, 3.0), (2, False, False, np.nan),
            (3, True, False, np.nan), (4, False, True, 20.0), (5, True, True, 7.0)]  # fmt: skip


def _records():
    recs = []
    for seed, kin, beh, t in OUTCOMES:
        recs.append({"tracker": "kinematic", "seed": seed, "correct": kin, "features": "none",
                     "window": np.nan, "correction_time": 1.0 + seed if kin else np.nan,
                     "idf1": 0.5 + 0.05 * seed, "runtime": 0.1})  # fmt: skip
        recs.append({"tracker": "behavior-w10", "seed": seed, "correct": beh,
                     "features": "persistence", "window": 10.0, "correction_time": t,
                     "idf1": 0.9 if beh else 0.4, "runtime": 0.3 + 0.1 * seed})  # fmt: skip
    # a variant run on seeds 0 and 2 only: paired on those
    recs += [{"tracker": "behavior-summary-w5", "seed": s, "correct": True, "features": "summary",
              "window": 5.0, "correction_time": 4.0, "idf1": 0.7, "runtime": 0.2}
             for s in (0, 2)]  # fmt: skip
    return recs


def test_ablation_table_by_hand():
    table = ablation_table(_records())
    assert list(table.index) == ["kinematic", "behavior-w10", "behavior-summary-w5"]
    kin, beh, summ = (table.loc[k] for k in table.index)
    assert (kin.trials, beh.trials, summ.trials) == (6, 6, 2)
    assert kin.wrong == pytest.approx(3 / 6) and beh.wrong == pytest.approx(2 / 6)
    assert summ.wrong == 0.0
    # behavior-w10 fixes seeds 0 and 4, breaks seed 3; the summary variant fixes 0 and 2
    assert (beh.fixed_by_behavior, beh.broken_by_behavior) == (2, 1)
    assert (summ.fixed_by_behavior, summ.broken_by_behavior) == (2, 0)
    assert (kin.fixed_by_behavior, kin.broken_by_behavior) == (0, 0)
    # the median over the right trials only: (3, 7, 12, 20) and (2, 4, 6) for kinematic
    assert beh.median_correction_time == pytest.approx(9.5)
    assert kin.median_correction_time == pytest.approx(4.0)
    assert beh.idf1 == pytest.approx((4 * 0.9 + 2 * 0.4) / 6)
    assert beh.runtime == pytest.approx(0.3 + 0.1 * 2.5)
    assert (beh.features, beh.window, summ.features, summ.window) == (
        "persistence", 10.0, "summary", 5.0)
    for row in (kin, beh):
        ci = stats.binomtest(int(round(row.wrong * 6)), 6).proportion_ci(method="wilson")
        assert (row.wrong_low, row.wrong_high) == pytest.approx((ci.low, ci.high))


def test_ablation_table_without_a_right_trial_has_no_correction_time():
    recs = [r for r in _records() if r["tracker"] == "kinematic" and not r["correct"]]
    row = ablation_table(recs).loc["kinematic"]
    assert row.wrong == 1.0 and np.isnan(row.median_correction_time)


def test_ablation_table_rejects_no_records():
    with pytest.raises(ValueError,
                       match=r"^records must be a list of at least 1 dict, got list \[\]$"):
        ablation_table([])


def test_run_ablation_runs_every_seed_with_the_same_options(monkeypatch):
    calls = []

    def fake_trial(seed, *, sigma_angle, trackers, **options):
        calls.append((seed, sigma_angle, trackers, options))
        return [{"tracker": t, "seed": seed} for t in trackers]

    monkeypatch.setattr(trial_module, "run_intersection_trial", fake_trial)
    records = run_ablation(np.array([3, 1]), sigma_angle=5e-4, clutter_rate=0.5)
    assert calls == [(3, 5e-4, ABLATION_TRACKERS, {"clutter_rate": 0.5}),
                     (1, 5e-4, ABLATION_TRACKERS, {"clutter_rate": 0.5})]  # fmt: skip
    assert [(r["seed"], r["tracker"]) for r in records] == \
        [(s, t) for s in (3, 1) for t in ABLATION_TRACKERS]
    assert all(type(c[0]) is int for c in calls)
    assert ablation.ABLATION_TRACKERS[0] == "kinematic"  # the baseline the table pairs with


def test_run_ablation_needs_a_seed():
    with pytest.raises(ValueError, match="seeds must hold at least one seed, got none"):
        run_ablation([])
