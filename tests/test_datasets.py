"""Tests of topotrack.datasets: the shipped set, its checksum, the reproducible file, the CLI."""

import hashlib
import json
import shutil

import numpy as np
import pytest

from topotrack import datasets
from topotrack.datasets import (
    BEHAVIOR_FILE,
    MANIFEST_FILE,
    ChecksumError,
    load_behavior_dataset,
    max_speed_threshold_accuracy,
)
from topotrack.paths import DATA_DIR
from topotrack.simulation.run import DEFAULT_SEED


def _cli(*argv):
    """``python -m topotrack data ARGV``'s exit status (argparse's own errors exit with 2)."""
    from topotrack.__main__ import main

    try:
        return main(["data", *argv])
    except SystemExit as stop:
        return stop.code


@pytest.fixture(scope="module")
def shipped():
    return load_behavior_dataset()


def test_shipped_set_matches_the_interface(shipped):
    d = shipped
    assert d.positions.shape == (1000, 360, 3)
    assert d.positions.dtype == np.float64
    np.testing.assert_array_equal(d.times, np.arange(360.0))
    assert d.target.shape == (1000,)
    assert np.bincount(d.target).tolist() == [500, 500]
    assert d.target_names == ["normal", "aggressive"]
    assert d.driver_params.shape == (1000,)
    assert "speedFactor" in d.driver_params.dtype.names
    assert not np.isnan(d.positions).any()
    assert d.complete.all()
    assert d.teleports.sum() == 0
    assert f"Seed: {DEFAULT_SEED}." in d.DESCR


def test_shipped_classes_overlap_in_maximum_speed(shipped):
    # The point of the study: the maximum speed alone must not classify well...
    acc = max_speed_threshold_accuracy(shipped.positions, shipped.times, shipped.target)
    assert 0.6 < acc < 0.9
    # ... while the classes do differ: aggressive drivers draw higher speed factors.
    sf = shipped.driver_params["speedFactor"]
    assert sf[shipped.target == 1].mean() > sf[shipped.target == 0].mean() + 0.1


def test_manifest_records_checksums_seed_and_version():
    manifest = json.loads((DATA_DIR / MANIFEST_FILE).read_text())
    assert manifest["default_seed"] == DEFAULT_SEED
    assert manifest["sumo_version"] == "1.28.0"
    assert manifest["generator"]["n_paths"] == 1000
    assert manifest["events"]["teleports"] == 0
    assert manifest["events"]["early_exits"] == 0
    for name, entry in manifest["files"].items():
        data = (DATA_DIR / name).read_bytes()
        assert hashlib.sha256(data).hexdigest() == entry["sha256"], name
        assert len(data) == entry["bytes"]


def test_checksum_failure_names_file_and_command(tmp_path):
    for name in (BEHAVIOR_FILE, MANIFEST_FILE):
        shutil.copy(DATA_DIR / name, tmp_path / name)
    raw = bytearray((tmp_path / BEHAVIOR_FILE).read_bytes())
    raw[len(raw) // 2] ^= 0xFF
    (tmp_path / BEHAVIOR_FILE).write_bytes(bytes(raw))
    expected = r"behavior\.npz has SHA-256 .*python -m topotrack data --regenerate"
    with pytest.raises(ChecksumError, match=expected):
        load_behavior_dataset(tmp_path)
    assert _cli("--output", str(tmp_path)) == 1


def test_missing_file_says_how_to_regenerate(tmp_path):
    with pytest.raises(FileNotFoundError, match="python -m topotrack data --regenerate"):
        load_behavior_dataset(tmp_path)


def test_npz_writer_is_reproducible_and_round_trips(tmp_path):
    arrays = {
        "a": np.arange(12.0).reshape(3, 4),
        "s": np.zeros(2, dtype=[("x", "f8"), ("y", "f8")]),
        "n": np.asarray(["normal", "aggressive"], dtype="U16"),
    }
    datasets._write_npz(tmp_path / "1.npz", arrays)
    datasets._write_npz(tmp_path / "2.npz", dict(reversed(arrays.items())))
    assert (tmp_path / "1.npz").read_bytes() == (tmp_path / "2.npz").read_bytes()
    with np.load(tmp_path / "1.npz", allow_pickle=False) as f:
        for k, v in arrays.items():
            assert f[k].dtype == v.dtype
            np.testing.assert_array_equal(f[k], v)


def test_max_speed_threshold_hand_computed():
    t = np.arange(3.0)
    p = np.zeros((4, 3, 3))
    p[:, :, 0] = np.array([[0, 1, 2], [0, 3, 6], [0, 2, 4], [0, 4, 8]])  # max speeds 1, 3, 2, 4
    # labels 0, 0, 1, 1: best threshold between 1 and 2 or at 3.5 -> 3 of 4 right
    assert max_speed_threshold_accuracy(p, t, np.array([0, 0, 1, 1])) == 0.75
    assert max_speed_threshold_accuracy(p, t, np.array([0, 1, 0, 1])) == 1.0


@pytest.mark.sumo
def test_cli_regenerates_a_small_set_byte_for_byte(tmp_path):
    small = ["--n-paths", "4", "--n-samples", "30", "--seed", "11", "--no-progress"]
    assert _cli("--regenerate", *small, "--output", str(tmp_path / "a")) == 0
    assert _cli("--regenerate", *small, "--jobs", "2", "--output", str(tmp_path / "b")) == 0
    for name in (BEHAVIOR_FILE, MANIFEST_FILE, "city.net.xml", "behavior.sumocfg"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    d = load_behavior_dataset(tmp_path / "a")
    assert d.positions.shape == (4, 30, 3)
    assert d.params["seed"] == 11
    assert _cli("--output", str(tmp_path / "a")) == 0


def test_cli_bad_arguments(tmp_path, capsys):
    assert _cli("--regenerate", "--n-paths", "1", "--output", str(tmp_path)) == 2
    assert "argument --n-paths: must be an integer >= 2, got 1" in capsys.readouterr().err
    assert not (tmp_path / BEHAVIOR_FILE).exists()


# --- the overlap variant ---------------------------------------------------------------------


@pytest.fixture(scope="module")
def overlap():
    return load_behavior_dataset(variant="overlap")


def test_overlap_set_same_size_and_pipeline(overlap, shipped):
    assert overlap.positions.shape == shipped.positions.shape
    assert np.bincount(overlap.target).tolist() == [500, 500]
    assert overlap.complete.all() and overlap.teleports.sum() == 0
    assert overlap.params["variant"] == "overlap"
    same = {k: v for k, v in overlap.params.items() if k not in ("driver_classes", "variant")}
    assert same == {k: shipped.params[k] for k in same}
    assert "variant 'overlap'" in overlap.DESCR


def test_no_single_driver_parameter_gives_the_overlap_class_away(overlap, shipped):
    sep = datasets.driver_param_separability(overlap)
    assert set(sep) == set(overlap.driver_params.dtype.names)
    assert min(sep.values()) >= 0.15, sep
    # the shipped design, by contrast, separates on every parameter but the speed factor
    shipped_sep = datasets.driver_param_separability(shipped)
    assert shipped_sep["accel"] == 0.0 and shipped_sep["speedFactor"] > 0.1


def test_best_threshold_error_equals_brute_force():
    rng = np.random.default_rng(0)
    for _ in range(20):
        x = np.round(rng.normal(size=30), 1)  # ties on purpose
        y = rng.integers(0, 2, size=30)
        cuts = np.concatenate([[-np.inf], np.unique(x)])
        brute = min(min(np.mean((x > c) != y), np.mean((x > c) == y)) for c in cuts)
        assert datasets.best_threshold_error(x, y) == pytest.approx(brute)
        up = min(np.mean((x > c) != y) for c in cuts)
        assert datasets.best_threshold_error(x, y, direction="greater") == pytest.approx(up)


def test_best_threshold_error_bad_input():
    with pytest.raises(ValueError, match=r"^target must have one label per value, shape \(2,\)"):
        datasets.best_threshold_error([1.0, 2.0], [0])
    with pytest.raises(ValueError, match=r"^values must hold finite numbers, got nan at index 1"):
        datasets.best_threshold_error([1.0, np.nan], [0, 1])
    with pytest.raises(ValueError, match="target must hold 0/1 labels"):
        datasets.best_threshold_error([1.0, 2.0], [0, 2])
    with pytest.raises(ValueError, match="direction must be"):
        datasets.best_threshold_error([1.0, 2.0], [0, 1], direction="less")


def test_overlap_manifest_section_leaves_the_shipped_keys_alone():
    manifest = json.loads((DATA_DIR / MANIFEST_FILE).read_text())
    section = manifest["overlap"]
    assert section["file"] == "behavior_overlap.npz"
    assert section["command"] == "python -m topotrack data --variant overlap --regenerate"
    raw = (DATA_DIR / section["file"]).read_bytes()
    assert hashlib.sha256(raw).hexdigest() == section["sha256"]
    assert manifest["files"][BEHAVIOR_FILE]["sha256"] == hashlib.sha256(
        (DATA_DIR / BEHAVIOR_FILE).read_bytes()).hexdigest()  # fmt: skip
    assert "behavior_overlap.npz" not in manifest["files"]


def test_overlap_checksum_failure_names_the_variant_command(tmp_path):
    shutil.copy(DATA_DIR / MANIFEST_FILE, tmp_path / MANIFEST_FILE)
    raw = bytearray((DATA_DIR / "behavior_overlap.npz").read_bytes())
    raw[-1] ^= 1
    (tmp_path / "behavior_overlap.npz").write_bytes(bytes(raw))
    with pytest.raises(ChecksumError, match="--variant overlap --regenerate"):
        load_behavior_dataset(tmp_path, variant="overlap")
    with pytest.raises(ValueError, match="variant must be one of"):
        load_behavior_dataset(variant="fast")


@pytest.mark.sumo
def test_cli_regenerates_a_small_overlap_set_byte_for_byte(tmp_path):
    small = ["--variant", "overlap", "--n-paths", "4", "--n-samples", "30", "--seed", "11",
             "--no-progress"]  # fmt: skip
    assert _cli("--regenerate", *small, "--output", str(tmp_path / "a")) == 0
    assert _cli("--regenerate", *small, "--jobs", "2", "--output", str(tmp_path / "b")) == 0
    name = "behavior_overlap.npz"
    assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    assert not (tmp_path / "a" / BEHAVIOR_FILE).exists()
    d = load_behavior_dataset(tmp_path / "a", variant="overlap")
    assert d.params["driver_classes"]["normal"]["accel"] == ["uniform", 1.8, 3.4]
    assert _cli("--variant", "overlap", "--output", str(tmp_path / "a")) == 0
