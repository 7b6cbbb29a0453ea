"""The claims of notebooks 01 and 03 (topotrack.experiments.claims): verdicts from hand tables."""

import numpy as np
import pytest

from topotrack import distances, persistence
from topotrack.experiments import claims
from topotrack.experiments.stability import stability_curve
from topotrack.report import VERDICTS, Claim


def _by_key(found):
    assert all(isinstance(c, Claim) and c.verdict in VERDICTS for c in found)
    return {c.key: c for c in found}


def _matching_case():
    t = np.linspace(0, 6 * np.pi, 400)
    f = 10 * np.sin(t) + 0.5 * t
    g = f + np.random.default_rng(3).normal(0, 0.05, size=f.shape)
    d_f, d_g = (persistence.sublevel_diagram(h, augmented=False) for h in (f, g))
    _, matching = distances.bottleneck(d_f, d_g, matching=True)
    return f, d_f, d_g, matching


def test_stability_claims_on_a_real_curve_hold_for_the_bottleneck():
    f, d_f, d_g, matching = _matching_case()
    table = stability_curve(f, [0.05, 0.5], n_trials=4, seed=1)
    found = _by_key(claims.stability_claims(table, diagram=d_f, noisy_diagram=d_g,
                                            matching=matching))  # fmt: skip
    assert found["stability.bottleneck"].verdict == "holds"
    assert "8 of 8 noisy copies" in found["stability.bottleneck"].measured
    assert found["stability.wasserstein"].verdict == "holds partly"
    assert found["stability.noise_matching"].verdict == "holds"
    assert f"the {len(d_f)} dots of D_0(f)" in found["stability.noise_matching"].measured


def test_a_violated_bound_is_reported_as_not_holding():
    f, d_f, d_g, matching = _matching_case()
    table = {"noise": np.array([1.0, 1.0]), "sup_norm": np.array([1.0, 2.0]),
             "bottleneck": np.array([0.5, 2.5]), "wasserstein": np.array([2.0, 3.0])}  # fmt: skip
    found = _by_key(claims.stability_claims(table, diagram=d_f, noisy_diagram=d_g,
                                            matching=matching))  # fmt: skip
    assert found["stability.bottleneck"].verdict == "does not hold"
    assert "in 1 of 2 noisy copies" in found["stability.bottleneck"].measured


def test_a_matching_that_sends_a_big_dot_to_the_diagonal_breaks_the_caption():
    d_f = np.array([[0.0, 10.0]])
    d_g = np.array([[0.0, 10.0], [1.0, 1.5]])
    bad = np.array([[0, 1, 9.0], [-1, 0, 5.0]])  # the big dot of g goes to the diagonal
    table = {"noise": np.ones(1), "sup_norm": np.ones(1), "bottleneck": np.ones(1),
             "wasserstein": np.ones(1)}  # fmt: skip
    found = _by_key(claims.stability_claims(table, diagram=d_f, noisy_diagram=d_g, matching=bad))
    assert found["stability.noise_matching"].verdict == "does not hold"


def _summary(grid_by_model, std=0.01, n_runs=5, n_test=100):
    lengths = (5, 10, 30)
    return [
        {"model": m, "train_length": a, "test_length": b, "n_runs": n_runs, "n_test": n_test,
         "error_mean": grid[i][j], "error_std": std}
        for m, grid in grid_by_model.items()
        for i, a in enumerate(lengths)
        for j, b in enumerate(lengths)
    ]  # fmt: skip


def test_window_claims_hold_when_short_training_suffices_and_short_tests_are_worst():
    grid = [[0.30, 0.20, 0.10], [0.31, 0.19, 0.10], [0.32, 0.21, 0.09]]
    found = _by_key(claims.window_claims(_summary({"poisson": grid, "multinomial": grid})))
    assert found["window.train_small"].verdict == "holds"
    assert "Poisson 5" in found["window.train_small"].measured
    assert found["window.short_tests"].verdict == "holds"
    assert "in 6 of 6 rows" in found["window.short_tests"].measured
    # 95 % interval of the mean over 5 runs: 30.0 +- 1.96 * 1.0 / sqrt(5) percent
    assert "30.0 % [29.1, 30.9] at 5" in found["window.short_tests"].measured
    assert found["window.std"].verdict == "does not hold"
    assert "one of the 100 test paths moves an error by 1.00 pp" in found["window.std"].measured


def test_window_claims_see_a_model_that_needs_long_training_and_a_row_that_is_not_worst_short():
    good = [[0.30, 0.20, 0.10], [0.31, 0.19, 0.10], [0.32, 0.21, 0.09]]
    logistic = [[0.30, 0.40, 0.45], [0.25, 0.20, 0.30], [0.40, 0.22, 0.10]]
    found = _by_key(claims.window_claims(_summary({"logistic": logistic, "poisson": good})))
    assert found["window.train_small"].verdict == "holds partly"
    assert "logistic regression no length of the grid" in found["window.train_small"].measured
    assert found["window.short_tests"].verdict == "holds partly"
    assert "logistic regression trained on 5" in found["window.short_tests"].note
    assert "logistic regression trained on 10" in found["window.short_tests"].note


def test_a_gap_of_exactly_the_tolerance_counts_as_enough():
    grid = [[0.32, 0.20, 0.10], [0.30, 0.20, 0.10], [0.30, 0.20, 0.10]]
    found = _by_key(claims.window_claims(_summary({"poisson": grid}), tolerance=0.02))
    assert "Poisson 5" in found["window.train_small"].measured


def test_zero_spread_holds_and_one_run_is_not_testable():
    grid = [[0.30, 0.20, 0.10]] * 3
    assert _by_key(claims.window_claims(_summary({"poisson": grid}, std=0.0)))[
        "window.std"
    ].verdict == "holds"
    rows = _summary({"poisson": grid}, std=float("nan"), n_runs=1)
    assert _by_key(claims.window_claims(rows))["window.std"].verdict == "not testable"
    with pytest.raises(ValueError, match=r"^summary must be a list of at least 1 dict, got list"):
        claims.window_claims([])


def test_association_claims_verdicts_by_hand():
    import math

    from topotrack.experiments.claims import association_claims

    def row(x, b, c, p):
        return {"sigma_angle": x, "baseline_only": b, "treatment_only": c, "mcnemar_p": p,
                "difference": (c - b) / 100, "difference_low": 0.0, "difference_high": 0.2}

    summary = [{"n_trials": 100}]
    wins = [row(250e-6, 1, 12, 0.003), row(800e-6, 2, 20, 1e-4)]
    mixed = [row(250e-6, 3, 5, 0.7), row(800e-6, 2, 20, 1e-4)]
    beyond = {"ratio": math.inf, "ratio_low": 1.6, "ratio_high": math.inf}
    modest = {"ratio": 1.2, "ratio_low": 1.05, "ratio_high": 1.4}
    none = {"ratio": 1.1, "ratio_low": 0.8, "ratio_high": 1.4}
    better, higher = association_claims(summary, wins, beyond)
    assert (better.verdict, higher.verdict) == ("holds", "holds")
    assert "never falls below 70%" in higher.measured
    assert association_claims(summary, mixed, modest)[0].verdict == "holds partly"
    assert association_claims(summary, mixed, modest)[1].verdict == "holds partly"
    assert association_claims(summary, wins, none)[1].verdict == "does not hold"
    # too few trials: some resamples have no crossing at all, so the ratio's bound is NaN;
    # the claim is not testable, and says so in words, never "at least nan"
    unbounded = {"ratio": math.inf, "ratio_low": math.nan, "ratio_high": math.nan}
    higher = association_claims(summary, wins, unbounded)[1]
    assert higher.verdict == "not testable"
    assert "nan" not in higher.measured and "in some bootstrap resamples" in higher.measured
    neither = association_claims(summary, wins, dict(unbounded, ratio=math.nan))[1]
    assert neither.measured.startswith("the ratio of the two crossings is undefined: both")
    with pytest.raises(ValueError, match="250 microradians"):
        association_claims(summary, [row(100e-6, 0, 1, 1.0)], none)


def test_training_scenarios_are_no_trial_of_the_study():
    # the behavior models learn from intersection runs whose SUMO seeds no evaluated trial
    # uses: fig26's trials, notebook 04's case search and ablation, the benchmark seeds
    import numpy as np

    from topotrack.experiments.behavior_training import (
        DEFAULT_TRAINING,
        intersection_training_seeds,
    )
    from topotrack.experiments.sweep import trial_seeds

    def truth_seed(seed):
        child = np.random.SeedSequence(int(seed)).spawn(2)[0]
        return int(child.generate_state(1)[0] & 0x7FFFFFFF)

    trials = set(trial_seeds(0, 100)) | set(range(0, 40)) | set(range(5000, 5100))
    evaluated = {truth_seed(s) for s in trials}
    training = set(intersection_training_seeds(DEFAULT_TRAINING["intersection_scenarios"]))
    assert len(training) == DEFAULT_TRAINING["intersection_scenarios"]
    assert not training & evaluated
