"""Tests of topotrack.experiments.behavior_training: training windows, refitting, storage."""

import json
import shutil

import numpy as np
import pytest

from topotrack import datasets
from topotrack.datasets import BEHAVIOR_MODEL_FILE as MODEL_FILE
from topotrack.datasets import BEHAVIOR_MODEL_KEY as MANIFEST_KEY
from topotrack.datasets import load_behavior_models
from topotrack.experiments.behavior_training import fit_behavior_models, training_filter

RATE = 2.0


def test_saved_models_match_their_manifest(tmp_path, models):
    section = datasets.read_manifest_section(MANIFEST_KEY)
    assert section["file"] == MODEL_FILE
    assert section["parameters"] == json.loads(json.dumps(models.params))
    for key, m in models.models.items():
        assert section["models"][key]["temperature"] == m.temperature
    # a copy loads; a changed byte does not
    shutil.copy(datasets.data_folder() / MODEL_FILE, tmp_path / MODEL_FILE)
    shutil.copy(datasets.data_folder() / "manifest.json", tmp_path / "manifest.json")
    assert sorted(load_behavior_models(tmp_path).models) == sorted(models.models)
    raw = bytearray((tmp_path / MODEL_FILE).read_bytes())
    raw[100] ^= 0xFF
    (tmp_path / MODEL_FILE).write_bytes(bytes(raw))
    with pytest.raises(datasets.ChecksumError, match="records"):
        load_behavior_models(tmp_path)


def test_regenerating_gives_the_shipped_models(models):
    # the shipped file is what `behavior-model --regenerate` fits from the shipped data with
    # the current filter: a change to the tracker's filter that is not refitted shows here.
    # Mean / max speed and speed-sample models are smooth in the speeds (tighter tolerance);
    # persistence models go through bin counts, so rounding may move a few held-out rows
    # (loose one). Both are fitted by SGD, whose path follows the last bits of each sum:
    # between two CPUs (AVX2 and AVX-512 BLAS kernels, same packages) a coefficient moved by
    # 0.2 %, so the tolerance is 2 %, far below what a refit after a filter change moves.
    fresh = fit_behavior_models()
    assert fresh.params == models.params
    assert sorted(fresh.models) == sorted(models.models)
    for key, m in models.models.items():
        f = fresh.models[key]
        if m.features in ("summary", "samples"):
            np.testing.assert_allclose(f.coef, m.coef, rtol=2e-2, atol=2e-2 * np.abs(m.coef).max())
            assert f.temperature == pytest.approx(m.temperature, rel=2e-2)
        if m.binning is None:
            assert f.binning is None
        else:
            assert {k: f.binning[k] for k in ("r_v", "r_h", "zero_row")} == \
                {k: m.binning[k] for k in ("r_v", "r_h", "zero_row")}
            for k in ("alpha0", "alpha1", "beta"):
                assert f.binning[k] == pytest.approx(m.binning[k], rel=1e-6)
        assert f.metrics["held_out_accuracy"] == pytest.approx(
            m.metrics["held_out_accuracy"], abs=0.01)
        assert f.temperature == pytest.approx(m.temperature, abs=0.05)


def test_manifest_section_rejects_the_datasets_keys(tmp_path):
    with pytest.raises(ValueError, match="must not be one of the data set's own keys"):
        datasets.update_manifest_section("files", {}, tmp_path)


def test_training_filter_keeps_a_parked_car_where_the_tracker_would():
    # the classifiers learn from the trials' filter: with the stopped mode a car waiting at a
    # light (P_D near P_min, so almost never seen) stays put and its speed estimate at 0, as
    # in the tracker; the single-mode filter lets the waiting car's estimate wander off
    from topotrack.experiments.scenario import default_motion, default_stopped_mode, make_sensor

    t = np.arange(0.0, 60.0, 1.0 / RATE)
    # drive at 10 m/s, brake at 3 m/s^2 from t = 15 s, wait until 40 s, drive (a car stops
    # no faster than it can brake: the stopped mode knows that, see StoppedMode.prior)
    v = np.clip(10.0 - 3.0 * (t - 15.0), 0.0, 10.0)
    v[t >= 40] = 10.0
    xy = np.zeros((50, t.size, 2))
    xy[:, :, 0] = np.cumsum(v) / RATE - 300.0
    v_true = np.tile(v, (50, 1))
    sensor = make_sensor(sigma_angle=3e-4, frame_rate=RATE, clutter_rate=0.0)
    parked = (t >= 20) & (t < 40)
    err, speed = {}, {}
    for name, stop in (("single", None), ("two-mode", default_stopped_mode())):
        est = training_filter(xy, v_true, sensor, default_motion(), np.random.default_rng(0),
                              stopped_mode=stop)
        err[name] = np.abs(est[:, parked, 0] - xy[:, parked, 0]).mean()
        speed[name] = np.hypot(est[:, parked, 2], est[:, parked, 3]).mean()
    assert err["two-mode"] < 4.0  # metres, mean over the wait (the lanes are 3.2 m apart)
    assert 2.0 * err["two-mode"] < err["single"]
    assert speed["two-mode"] < 0.05 < speed["single"]


def test_cli_verifies_the_shipped_models(capsys, tmp_path):
    from topotrack.__main__ import main

    assert main(["behavior-model"]) == 0
    out = capsys.readouterr().out
    assert "persistence_w10: held-out accuracy" in out
    assert main(["behavior-model", "--output", str(tmp_path)]) == 1
    assert "has no 'behavior_model' section" in capsys.readouterr().err
    assert main(["behavior-model", "--output", str(tmp_path / "nope")]) == 1
    assert "not found" in capsys.readouterr().err


def _flat_and_mean_speed_models():
    from topotrack.behavior_model import BehaviorModel, BehaviorModels

    flat = BehaviorModel(features="summary", window=10.0, frame_rate=2.0, n_samples=21,
                         coef=np.zeros(2), intercept=0.0, temperature=1.0)
    # log p(x | speeder) - log p(x | normal) = mean speed - 9 m/s: "faster is a speeder"
    fast = BehaviorModel(features="summary", window=5.0, frame_rate=2.0, n_samples=11,
                         coef=np.array([1.0, 0.0]), intercept=-9.0, temperature=1.0)
    return BehaviorModels([flat, fast], {"smoothing": True, "stopped_mode": True})


def test_pair_evidence_of_a_model_that_ignores_the_speeds_is_zero():
    from topotrack.experiments.behavior_training import pair_evidence

    rows = pair_evidence(_flat_and_mean_speed_models(), n_scenarios=12, sigma_angles=(3e-4,))
    flat = next(r for r in rows if r["window"] == 10.0)
    assert flat["n_scenarios"] >= 8  # one speeder and one normal driver in (almost) every run
    for key in ("evidence_median", "evidence_q25", "evidence_q75", "learned_median"):
        assert flat[key] == 0.0
    assert flat["log_loss"] == pytest.approx(np.log(2.0))
    # the speeder wants 1.11 x the speed limit, the normal driver 0.99 x: a mean-speed model
    # favours the right pairing after green in most scenarios, by a few nats
    fast = next(r for r in rows if r["window"] == 5.0)
    assert fast["positive"] >= 0.7 and fast["evidence_median"] > 0.5


def test_weighted_evidence_of_a_null_expert_and_a_real_one_scales_the_real_one():
    from topotrack.experiments.behavior_training import pair_evidence, weighted_evidence

    rows = pair_evidence(_flat_and_mean_speed_models(), n_scenarios=12, sigma_angles=(3e-4,),
                         per_scenario=True)
    flat = next(r for r in rows if r["window"] == 10.0)
    fast = next(r for r in rows if r["window"] == 5.0)
    # the per-scenario values are what the row summarizes
    assert np.median(fast["learned_values"]) == pytest.approx(fast["learned_median"], abs=1e-12)
    assert len(fast["scenarios"]) == fast["n_scenarios"] == len(fast["evidence_values"])
    # the flat model's evidence is 0 everywhere, so the product is the other's, scaled by its
    # weight (percentiles commute with a positive scale)
    both = weighted_evidence([flat, fast], weights=[0.6, 0.4], model="toy")
    assert both["model"] == "toy" and both["sigma_angle"] == 3e-4
    assert both["n_scenarios"] == len(set(flat["scenarios"]) & set(fast["scenarios"]))
    for key in ("evidence_median", "evidence_q25", "evidence_q75", "learned_median"):
        assert both[key] == pytest.approx(0.4 * fast[key], abs=1e-12)
    assert both["positive"] == fast["positive"]
    # without per_scenario the rows stay as they were
    assert "scenarios" not in pair_evidence(_flat_and_mean_speed_models(), n_scenarios=4,
                                            sigma_angles=(3e-4,), keys=["summary_w5"])[0]


def test_weighted_evidence_refuses_bad_rows_and_weights():
    from topotrack.experiments.behavior_training import weighted_evidence

    row = {"sigma_angle": 1e-4, "scenarios": [0], "evidence_values": [1.0],
           "learned_values": [0.5]}
    with pytest.raises(ValueError, match=r"^weights must .*> 0"):
        weighted_evidence([row, row], weights=[1.0, 0.0])
    with pytest.raises(ValueError, match=r"^weights must hold finite numbers, got nan"):
        weighted_evidence([row, row], weights=[1.0, float("nan")])
    with pytest.raises(ValueError, match=r"^rows must be of one sigma_angle"):
        weighted_evidence([row, {**row, "sigma_angle": 2e-4}])
    with pytest.raises(ValueError, match=r"^rows must be dicts with the keys .*'scenarios'"):
        weighted_evidence([{"sigma_angle": 1e-4}])
