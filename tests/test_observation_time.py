"""Tests of topotrack.experiments.observation_time: success against observation time."""

import math

import numpy as np
import pytest
from test_behavior_training import _flat_and_mean_speed_models

from topotrack._validation import ParameterError
from topotrack.experiments import observation_time as obs
from topotrack.experiments.claims import observation_claims
from topotrack.experiments.intersection_trial import run_intersection_trial, simulate_trial
from topotrack.experiments.statistics import mcnemar_exact, wilson_interval


def test_approach_length():
    assert obs.approach_length(25.0) == obs.PAPER_APPROACH == 300.0
    assert obs.approach_length(10.0) == 300.0
    assert obs.approach_length(90.0) == 300.0 + 20.0 * 65.0
    with pytest.raises(ValueError, match="lead_time"):
        obs.approach_length(0.0)


def test_the_paper_lead_is_the_fig26_trial_and_the_observed_time_is_the_scans():
    kw = {"sigma_angle": 3e-4, "trackers": ("kinematic",), "duration_after": 8.0}
    at_paper = obs.observation_trial(7, lead_time=25.0, **kw)
    plain = run_intersection_trial(7, **kw)
    for a, b in zip(at_paper, plain, strict=True):
        assert {k: repr(v) for k, v in a.items() if k not in ("runtime", "approach_length",
                                                                "observed_time")} == {
            k: repr(v) for k, v in b.items() if k != "runtime"}
        assert a["approach_length"] == 300.0
    for lead in (25.0, 40.0):
        (rec,) = obs.observation_trial(7, lead_time=lead, **kw)
        knobs = None if lead == 25.0 else {"approach_length": obs.approach_length(lead)}
        trial, _, scans, _ = simulate_trial(7, sigma_angle=3e-4, lead_time=lead,
                                            duration_after=8.0, scenario_knobs=knobs)
        assert rec["observed_time"] == pytest.approx(trial.t_intersection - scans[0].time,
                                                     abs=1e-9)
        assert rec["lead_time"] == lead
    assert rec["observed_time"] == pytest.approx(40.0)  # the 600 m approach fills 40 s
    assert rec["scenario_knobs"] == "[('approach_length', 600.0)]"
    with pytest.raises(ParameterError, match="^scenario_knobs must not be given"):
        obs.observation_trial(7, lead_time=40.0, scenario_knobs={}, **kw)


def _records(outcomes, lead=25.0, sigma=5.5e-4, observed=None):
    """Records of one cell: outcomes is a list of (kinematic, behavior, oracle) per seed."""
    return [{"lead_time": lead, "sigma_angle": sigma, "seed": s, "tracker": t, "correct": bool(c),
             "observed_time": lead if observed is None else observed[s]}
            for s, row in enumerate(outcomes)
            for t, c in zip(("kinematic", "behavior", "oracle"), row, strict=True)]


def test_summary_by_hand():
    # 10 seeds: kinematic right in 4, behavior in 8, oracle in 9
    outcomes = [(1, 1, 1)] * 4 + [(0, 1, 1)] * 4 + [(0, 0, 1)] + [(0, 0, 0)]
    observed = [25.0] * 9 + [20.0]
    rows = obs.observation_summary(_records(outcomes, observed=observed))
    (r,) = rows
    assert (r["kinematic_right"], r["behavior_right"], r["oracle_right"]) == (4, 8, 9)
    assert (r["behavior_only"], r["kinematic_only"]) == (4, 0)
    assert r["p_vs_kinematic"] == mcnemar_exact(0, 4)
    assert (r["behavior_only_vs_oracle"], r["oracle_only"]) == (0, 1)
    assert r["p_vs_oracle"] == 1.0
    assert r["wrong_vs_oracle"] == 2.0 and r["wrong_vs_kinematic"] == pytest.approx(2 / 6)
    assert (r["behavior_low"], r["behavior_high"]) == tuple(wilson_interval(0.8, 10))
    assert r["observed_median"] == 25.0 and r["observed_min"] == 20.0
    ev = [{"lead_time": 25.0, "sigma_angle": 5.5e-4, "n_scenarios": 12, "learned_median": 0.5,
           "learned_q25": 0.1, "learned_q75": 1.0, "learned_positive": 0.75,
           "evidence_median": 6.0, "evidence_q25": 4.0, "evidence_q75": 8.0, "positive": 0.9}]
    recs = _records(outcomes)
    for rec in recs:  # the soft reading and the verdicts, when recorded
        rec["p_right"] = 0.9 if rec["correct"] else 0.2
        rec["verdict"] = "right" if rec["correct"] else ("lost" if rec["seed"] == 9 else "swapped")
    (r,) = obs.observation_summary(recs, ev)
    assert r["learned_median"] == 0.5 and r["evidence_median"] == 6.0
    assert r["evidence_positive"] == 0.9 and r["learned_positive"] == 0.75
    assert r["evidence_scenarios"] == 12
    assert r["behavior_p_right"] == pytest.approx(0.8 * 0.9 + 0.2 * 0.2)
    assert (r["kinematic_swapped"], r["kinematic_lost"], r["kinematic_other"]) == (5, 1, 0)
    assert (r["oracle_swapped"], r["oracle_lost"]) == (0, 1)
    # nobody wrong: no ratio; only behavior wrong: inf
    (r,) = obs.observation_summary(_records([(1, 1, 1), (1, 0, 1)]))
    assert r["wrong_vs_oracle"] == math.inf and r["wrong_vs_kinematic"] == math.inf
    (r,) = obs.observation_summary(_records([(1, 1, 1)]))
    assert math.isnan(r["wrong_vs_oracle"])
    with pytest.raises(ParameterError, match="records must be dicts with the keys"):
        obs.observation_summary([{"lead_time": 25.0}])


def test_first_sufficient_lead_by_hand():
    # 25 s: behavior as wrong as kinematic; 60 s: behavior wrong 2, oracle 2, kinematic 10
    short = [(0, 0, 1)] * 6 + [(1, 1, 1)] * 14
    long_ = [(0, 1, 1)] * 8 + [(0, 0, 0)] * 2 + [(1, 1, 1)] * 10
    table = _records(short, lead=25.0) + _records(long_, lead=60.0)
    first = obs.first_sufficient_lead(table, sigma_angle=5.5e-4, n_boot=300, seed=1)
    assert first["lead"] == 60.0
    assert first["behavior_wrong"] == [6, 2] and first["oracle_wrong"] == [0, 2]
    assert first["kinematic_wrong"] == [6, 10]
    assert first["lead_low"] <= 60.0 <= first["lead_high"]
    assert 0.5 < first["reached"] <= 1.0
    # the same seeds resampled give the same interval; a stricter goal is never reached
    assert obs.first_sufficient_lead(table, sigma_angle=5.5e-4, n_boot=300, seed=1) == first
    never = obs.first_sufficient_lead(table, sigma_angle=5.5e-4, vs_kinematic=0.1, n_boot=50)
    assert never["lead"] == math.inf
    with pytest.raises(ParameterError, match="^sigma_angle must be one of the records' levels"):
        obs.first_sufficient_lead(table, sigma_angle=2.5e-4)
    with pytest.raises(ValueError, match="n_boot"):
        obs.first_sufficient_lead(table, sigma_angle=5.5e-4, n_boot=0)

    # the claim follows it
    summary = obs.observation_summary(table)
    (claim,) = observation_claims(summary, first)
    assert claim.verdict == "holds" and "first hold at 60 s" in claim.measured
    (claim,) = observation_claims(summary, never)
    assert claim.verdict == "holds partly"  # 1.5 x the oracle is reached, 0.1 x kinematic not
    # the ceiling: the oracle is wrong 0/6 and 2/10 as often as the kinematic tracker
    assert "the oracle term itself is wrong 0.00-0.20 x as often as the kinematic" in (
        claim.measured)
    hopeless = _records([(1, 0, 1)] * 3 + [(1, 1, 1)] * 7, lead=25.0)
    h_first = obs.first_sufficient_lead(hopeless, sigma_angle=5.5e-4, n_boot=20)
    (claim,) = observation_claims(obs.observation_summary(hopeless), h_first)
    assert claim.verdict == "does not hold"


def test_sweep_bad_input():
    with pytest.raises(ParameterError, match="^lead_times must be positive seconds"):
        obs.observation_sweep([25.0, 0.0], n_trials=1)
    with pytest.raises(ParameterError, match="^sigma_angles must be positive radians"):
        obs.observation_sweep([25.0], [-1e-4], n_trials=1)
    with pytest.raises(ValueError, match="tracker"):
        obs.observation_sweep([25.0], n_trials=1, trackers=["nope"])


def test_the_study_seeds_are_no_other_studys():
    from topotrack.experiments.behavior_training import (
        DEFAULT_TRAINING,
        INTERSECTION_EVALUATION_ROOT,
        intersection_training_seeds,
    )
    from topotrack.experiments.sweep import trial_seeds

    def truth_seed(seed):
        child = np.random.SeedSequence(int(seed)).spawn(2)[0]
        return int(child.generate_state(1)[0] & 0x7FFFFFFF)

    mine = {truth_seed(s) for s in trial_seeds(obs.OBSERVATION_ROOT, 100)}
    others = {truth_seed(s) for s in set(trial_seeds(0, 100)) | set(range(0, 40))
              | set(range(5000, 5100))}
    training = set(intersection_training_seeds(DEFAULT_TRAINING["intersection_scenarios"]))
    evaluation = set(intersection_training_seeds(200, root=INTERSECTION_EVALUATION_ROOT))
    assert len(mine) == 100
    assert not mine & (others | training | evaluation)


def test_pair_evidence_learns_more_from_a_longer_approach(models):
    # the tracker's model learns each car's label from the track before green: from the stop
    # and the wait at the paper's lead (median 0.35 nat over these 10 scenarios), from the
    # cruise as well when the cars are watched 90 s (2.3 nats); the windows after green give
    # about the same either way (8.7 and 8.5 nats with the labels known)
    from topotrack.experiments.behavior_training import pair_evidence

    kw = {"n_scenarios": 10, "sigma_angles": (2.5e-4,)}
    (short,) = pair_evidence(models, keys=["persistence_w10"], **kw)
    (long_,) = pair_evidence(models, keys=["persistence_w10"], lead=90.0,
                             scenario_knobs={"approach_length": obs.approach_length(90.0)}, **kw)
    assert long_["learned_median"] > short["learned_median"] + 1.0
    assert long_["learned_q25"] > short["learned_q25"]
    assert abs(long_["evidence_median"] - short["evidence_median"]) < 2.0
    # keys and the explicit defaults leave the default rows as they were
    toy = _flat_and_mean_speed_models()
    default = pair_evidence(toy, **kw)
    assert pair_evidence(toy, lead=20.0, scenario_knobs=None, **kw) == default
    assert pair_evidence(toy, keys=["summary_w5"], **kw) == [
        r for r in default if r["model"] == "summary_w5"]
    with pytest.raises(ParameterError, match="^keys must name models"):
        pair_evidence(toy, keys=["persistence_w10"], **kw)
