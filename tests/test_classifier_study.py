"""Tests of topotrack.experiments.classifier_study: conditions, the study table, the claims."""

import csv

import numpy as np
import pytest
from scipy import stats

from topotrack.behavior import behavior_functions
from topotrack.datasets import load_behavior_dataset
from topotrack.experiments import classifier_study as cs
from topotrack.experiments import held_out_splits
from topotrack.models import make_models


@pytest.fixture(scope="module")
def shipped():
    return load_behavior_dataset()


@pytest.fixture(scope="module")
def counts():
    """Poisson counts on 12 bins; class 1 has higher rates in the first 4 bins."""
    rng = np.random.default_rng(3)
    y = np.repeat([0, 1], 60)
    rates = np.full((2, 12), 3.0)
    rates[1, :4] = [9.0, 7.0, 5.0, 4.0]
    X = rng.poisson(rates[y]).astype(float)
    return X, y


def test_bin_contrasts_are_the_models_own_log_odds_per_count(counts):
    X, y = counts
    fitted = {k: m.fit(X, y) for k, m in make_models(seed=0).items()}
    contrasts = cs.bin_contrasts(fitted)
    x = X[:1].copy()
    for name, model in fitted.items():
        def log_odds(row, model=model):
            lp = model.predict_log_proba(row)
            return float(lp[0, 1] - lp[0, 0])

        for i in (0, 5):
            bumped = x.copy()
            bumped[0, i] += 1
            # one more count in bin i moves the log-odds by that bin's contrast
            assert log_odds(bumped) - log_odds(x) == pytest.approx(contrasts[name][i], abs=1e-9)
    # the informative bins get the largest contrasts under every model
    for c in contrasts.values():
        assert set(np.argsort(-c)[:3]) <= {0, 1, 2, 3}


def test_contrast_agreement_equals_rank_pearson_and_its_interval():
    rng = np.random.default_rng(0)
    a = rng.normal(size=50)
    c = {"a": a, "b": a + rng.normal(scale=0.5, size=50), "c": -np.exp(a)}
    out = {p["pair"]: p for p in cs.contrast_agreement(c)}
    assert set(out) == {"a-b", "a-c", "b-c"}
    brute = np.corrcoef(stats.rankdata(c["a"]), stats.rankdata(c["b"]))[0, 1]
    assert out["a-b"]["rho"] == pytest.approx(brute)
    assert out["a-c"]["rho"] == pytest.approx(-1.0)  # a decreasing function: reversed ranks
    p = out["a-b"]
    assert p["rho_low"] < p["rho"] < p["rho_high"] and p["n_bins"] == 50
    half = 1.959963984540054 * np.sqrt(1.06 / 47)
    assert np.arctanh(p["rho_high"]) - np.arctanh(p["rho"]) == pytest.approx(half)
    mask = np.arange(50) < 10
    assert cs.contrast_agreement(c, mask)[0]["n_bins"] == 10


def test_contrast_agreement_bad_input():
    c = {"a": np.arange(5.0), "b": np.arange(5.0)}
    with pytest.raises(ValueError, match=r"occupied must have shape \(5,\)"):
        cs.contrast_agreement(c, np.ones(4, dtype=bool))
    with pytest.raises(ValueError, match="at least 4 bins must be compared, got 3"):
        cs.contrast_agreement(c, np.arange(5) < 3)
    with pytest.raises(ValueError, match="fitted must hold the three models"):
        cs.bin_contrasts({"logistic": None})


def test_exact_condition_is_the_behavior_functions(shipped):
    keep = np.array([3, 10, 500])
    c = cs.exact_condition(shipped, keep, name="shipped", label="x")
    ref = behavior_functions(shipped.positions[keep], shipped.times)
    for kind in ("speed", "acceleration", "turning"):
        np.testing.assert_array_equal(c.signals[kind], ref[kind])
    np.testing.assert_array_equal(c.y, shipped.target[keep])
    assert len(c.diagrams()["speed"]) == 3


def test_tracked_condition_estimates_the_true_speeds(shipped):
    keep = np.arange(6)
    low = cs.tracked_condition(shipped, keep, sigma_angle=5e-5, seed=1)
    high = cs.tracked_condition(shipped, keep, sigma_angle=1e-3, seed=1)
    assert low.name == "tracked 50 µrad" and list(low.signals) == ["speed"]
    true = behavior_functions(shipped.positions[keep], shipped.times, kinds=("speed",))["speed"]
    est = low.signals["speed"]
    assert est.shape == (6, 350)  # 1 Hz frames on the data's grid, the first 10 s dropped
    err_low = np.mean(np.abs(est[:, :-1] - true[:, 10:]))
    err_high = np.mean(np.abs(high.signals["speed"][:, :-1] - true[:, 10:]))
    spread = np.mean(np.abs(true[:, 10:] - true[:, 10:].mean(axis=1, keepdims=True)))
    # the filter follows the car (far better than its mean speed); more noise, worse
    assert err_low < 0.3 * spread and err_low < 2.0 < err_high
    np.testing.assert_array_equal(low.y, shipped.target[keep])
    again = cs.tracked_condition(shipped, keep, sigma_angle=5e-5, seed=1)
    np.testing.assert_array_equal(again.signals["speed"], est)
    with pytest.raises(ValueError, match=r"^sigma_angle must be a finite number > 0, got 0.0$"):
        cs.tracked_condition(shipped, keep, sigma_angle=0.0)
    with pytest.raises(ValueError, match="burn_in must be shorter than the paths"):
        cs.tracked_condition(shipped, keep, sigma_angle=1e-4, burn_in=400.0)


def _toy_condition(name, rng, shift):
    y = np.repeat([0, 1], 30)
    t = np.linspace(0, 6 * np.pi, 40)
    speed = np.array([10 + (1 + shift * c) * np.sin(t + rng.uniform(0, 6)) for c in y])
    speed += rng.normal(0, 0.3, speed.shape)
    return cs.StudyCondition(name=name, label=name, signals={"speed": speed, "other": speed[:, ::-1]
                                                              + rng.normal(0, 1, speed.shape)},
                             y=y)  # fmt: skip


def test_condition_results_and_study_table(tmp_path):
    rng = np.random.default_rng(0)
    conds = [_toy_condition("easy", rng, 3.0), _toy_condition("hard", rng, 0.0)]
    splits = held_out_splits(conds[0].y, train_sizes=[10, 30], n_repeats=2, test_size=20, seed=0)
    small = cs.largest_size(splits)
    assert small.train_sizes == (30,) and set(small.train) == {(30, 0), (30, 1)}
    np.testing.assert_array_equal(small.test, splits.test)
    results = {c.name: cs.condition_results(c, small, r_v=4, r_h=3) for c in conds}
    rows = cs.study_table(results)
    bins = [r for r in rows if r["family"] == "bins"]
    assert {r["features"] for r in bins} == {"speed", "combined"}  # "other" is no study feature
    assert [r["features"] for r in rows if r["condition"] == "easy"][:3] == ["speed"] * 3
    assert all(r["train_size"] == 30 and r["n_test"] == 20 for r in rows)
    best = cs.best_by_condition(rows)
    assert best["easy"]["error_mean"] < best["hard"]["error_mean"]  # amplitudes differ only there
    path = cs.write_study_csv(rows, tmp_path / "t.csv")
    with path.open() as fh:
        back = list(csv.DictReader(fh))
    assert len(back) == len(rows)
    assert float(back[0]["error_mean"]) == pytest.approx(rows[0]["error_mean"], abs=1e-6)
    with pytest.raises(ValueError, match="results must hold summary rows"):
        cs.study_table(results, train_size=7)


def _row(cond, features, err, model="logistic", n=300, family="bins"):
    from topotrack.experiments import wilson_interval

    lo, hi = wilson_interval(err, n)
    return {"condition": cond, "family": family, "features": features, "model": model,
            "error_mean": err, "error_wilson_low": lo, "error_wilson_high": hi}  # fmt: skip


def _pairs(rho):
    return [{"pair": "logistic-poisson", "rho": rho, "rho_low": rho - 0.1, "rho_high": rho + 0.05,
             "n_bins": 50}]  # fmt: skip


def test_claims_hold_where_the_paper_says():
    rows = [_row("a", "speed", 0.010), _row("a", "acceleration", 0.05),
            _row("a", "turning", 0.2), _row("a", "combined", 0.008)]  # fmt: skip
    claims = {c["key"]: c for c in cs.claim_records(rows, {("a", "speed"): _pairs(0.9)})}
    assert {k: c["verdict"] for k, c in claims.items()} == dict.fromkeys(claims, "holds")
    assert "a: speed 1.0 %" in claims["speed_best"]["measured"]


def test_claims_fail_where_the_data_decide():
    rows = [_row("a", "speed", 0.10), _row("a", "acceleration", 0.0),
            _row("a", "turning", 0.3), _row("a", "combined", 0.03),
            _row("t", "speed", 0.30)]  # fmt: skip
    agreement = {("a", "speed"): _pairs(0.4), ("t", "speed"): _pairs(0.8)}
    claims = {c["key"]: c for c in cs.claim_records(
        rows, agreement, separability={"a": {"accel": 0.0, "sigma": 0.1}})}  # fmt: skip
    assert claims["speed_best"]["verdict"] == "does not hold"
    assert "accel errs 0.0 %" in claims["speed_best"]["note"]
    assert "Not testable on t" in claims["speed_best"]["note"]
    assert claims["combined_marginal"]["verdict"] == "does not hold"  # worse than acceleration
    assert claims["best_under_2pct"]["verdict"] == "holds partly"  # a yes, t no
    assert claims["same_bins"]["verdict"] == "holds partly"
    # a big, significant gain from combining is more than "marginal"
    rows2 = [_row("b", "speed", 0.20), _row("b", "acceleration", 0.25),
             _row("b", "turning", 0.3), _row("b", "combined", 0.05)]  # fmt: skip
    claim = cs.claim_records(rows2, {("b", "speed"): _pairs(0.9)})[1]
    assert claim["verdict"] == "does not hold" and "intervals apart" in claim["measured"]
    only_tracked = cs.claim_records([_row("t", "speed", 0.3)], {})
    assert only_tracked[0]["verdict"] == "not testable"
