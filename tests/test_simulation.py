"""Tests of topotrack.simulation: driver laws, networks, live SUMO runs, the intersection trial."""

import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from topotrack.simulation import (
    DRIVER_CLASSES,
    DRIVER_PARAM_NAMES,
    build_grid_network,
    build_intersection_network,
    draw_driver_params,
    generate_behavior_dataset,
    intersection_scenario,
)
from topotrack.simulation.drivers import vtype_xml

# --- driver parameters ---------------------------------------------------------------------


def _bounds(law):
    return (law[1], law[2]) if law[0] == "uniform" else (law[3], law[4])


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), labels=st.lists(st.integers(0, 1), min_size=1, max_size=40))
def test_driver_params_within_their_class_laws(seed, labels):
    params = draw_driver_params(np.random.default_rng(seed), labels)
    labels = np.array(labels)
    assert params.shape == labels.shape
    for label, cls in enumerate(("normal", "aggressive")):
        for name in DRIVER_PARAM_NAMES:
            lo, hi = _bounds(DRIVER_CLASSES[cls][name])
            values = params[name][labels == label]
            assert np.all((values >= lo) & (values <= hi)), (cls, name, values)


def test_driver_params_truncated_normal_has_its_mean():
    # 4000 aggressive speed factors: truncated N(1.15, 0.08) on [0.95, 1.35] is symmetric.
    p = draw_driver_params(np.random.default_rng(0), np.ones(4000, dtype=int))
    assert abs(p["speedFactor"].mean() - 1.15) < 0.005
    assert 0.07 < p["speedFactor"].std() < 0.085


def test_driver_params_same_seed_same_bytes():
    a = draw_driver_params(np.random.default_rng(5), [0, 1, 0])
    b = draw_driver_params(np.random.default_rng(5), [0, 1, 0])
    assert a.tobytes() == b.tobytes()


def test_step_length_below_every_tau():
    # SUMO's Krauss model needs step <= tau, else mass rear-end collisions.
    from topotrack.simulation.run import STEP_LENGTH

    assert STEP_LENGTH <= min(_bounds(DRIVER_CLASSES[c]["tau"])[0] for c in DRIVER_CLASSES)


def test_driver_params_bad_input():
    with pytest.raises(TypeError, match="rng must be a numpy.random.Generator"):
        draw_driver_params(0, [0, 1])
    with pytest.raises(ValueError, match="target must be a 1-D array of 0/1 labels"):
        draw_driver_params(np.random.default_rng(0), [0, 2])


def test_vtype_xml_round_trips_the_parameters():
    p = draw_driver_params(np.random.default_rng(1), [1])[0]
    el = ET.fromstring(vtype_xml("x", p))
    assert el.get("carFollowModel") == "Krauss"
    for name in DRIVER_PARAM_NAMES:
        assert float(el.get(name)) == p[name]  # repr is exact
    no_lc = ET.fromstring(vtype_xml("x", p, lane_change=False))
    assert no_lc.get("lcSpeedGain") is None


# --- networks ------------------------------------------------------------------------------


@pytest.mark.sumo
def test_grid_network_topology(tmp_path):
    import sumolib

    net = sumolib.net.readNet(str(build_grid_network(tmp_path, n_junctions=3, block_length=100)))
    nodes = net.getNodes()
    assert len(nodes) == 9
    assert all(n.getType() == "traffic_light" for n in nodes)
    # 3 x 3 grid: 12 streets, two directions each
    assert len(net.getEdges(withInternal=False)) == 24
    assert all(e.getLaneNumber() == 2 for e in net.getEdges(withInternal=False))


@pytest.mark.sumo
def test_networks_are_reproducible(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    a = build_intersection_network(tmp_path / "a").read_bytes()
    b = build_intersection_network(tmp_path / "b").read_bytes()
    assert a == b
    assert b"generated on" not in a


def test_network_bad_arguments(tmp_path):
    with pytest.raises(ValueError, match="n_junctions must be an integer >= 3, got 2"):
        build_grid_network(tmp_path, n_junctions=2)
    with pytest.raises(ValueError, match=r"^block_length must be a finite number > 0, got -1$"):
        build_grid_network(tmp_path, block_length=-1)
    with pytest.raises(ValueError, match=r"^approach_length must be a finite number > 0, got 0$"):
        build_intersection_network(tmp_path, approach_length=0)


# --- the behavior data set ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"n_paths": 1}, ValueError, "n_paths must be an integer >= 2, got 1"),
        ({"n_samples": 1}, ValueError, "n_samples must be an integer >= 2, got 1"),
        ({"n_paths": 2.5}, TypeError, "n_paths must be an integer >= 2, got float"),
        ({"seed": "abc"}, TypeError, r"^seed must be an integer >= 0, got str 'abc'$"),
        ({"seed": 1.0}, TypeError, r"^seed must be an integer >= 0, got float 1.0$"),
        ({"seed": np.random.default_rng(0)}, TypeError, r"^seed must be an integer >= 0, got "
                                                        r"Generator"),
        ({"seed": -3}, ValueError, r"^seed must be an integer >= 0, got -3$"),
        ({"n_jobs": 0}, ValueError, r"^n_jobs must be a nonzero integer or None, got 0$"),
    ],
)
def test_generate_bad_arguments(kwargs, error, match):
    args = {"n_paths": 4, "n_samples": 5, "seed": 0} | kwargs
    with pytest.raises(error, match=match):
        generate_behavior_dataset(args.pop("n_paths"), args.pop("n_samples"), **args)


@pytest.fixture(scope="module")
def small_set():
    return generate_behavior_dataset(6, 40, seed=3, chunk_size=3)


@pytest.mark.sumo
def test_live_small_run(small_set):
    d = small_set
    assert d.positions.shape == (6, 40, 3)
    assert d.positions.dtype == np.float64
    np.testing.assert_array_equal(d.times, np.arange(40.0))
    assert sorted(d.target.tolist()) == [0, 0, 0, 1, 1, 1]
    assert d.complete.all()
    assert not np.isnan(d.positions).any()
    assert d.teleports.sum() == 0
    assert d.driver_params.shape == (6,)
    assert "Seed: 3." in d.DESCR
    # Departures: within each chunk of 3, one second apart (insertion may be delayed, not early)
    assert np.all(d.depart_times >= np.tile([0.0, 1.0, 2.0], 2) - 1e-9)


@pytest.mark.sumo
def test_live_run_obeys_the_road_and_the_speed_limit(small_set):
    d = small_set
    block = 250.0
    xy = d.positions[..., :2]
    # Every sample lies on a street of the 250 m grid (lane centres 1.6 and 4.8 m off the
    # street axis; junction interiors within ~12 m of a crossing).
    off = np.abs(xy - block * np.round(xy / block)).min(axis=-1)
    assert off.max() < 12.0
    # Flat network
    assert np.all(d.positions[..., 2] == 0.0)
    # Displacement per second never exceeds the driver's desired speed (plus a lane change's
    # sideways 3.2 m over 2 s).
    step = np.linalg.norm(np.diff(xy, axis=1), axis=2)
    vmax = d.driver_params["speedFactor"] * 13.89
    assert np.all(step.max(axis=1) <= vmax + 1.6 + 1e-6)
    # ... and every vehicle moves.
    assert np.all(step.sum(axis=1) > 50.0)


@pytest.mark.sumo
def test_same_seed_same_bytes_serial_or_parallel(small_set):
    par = generate_behavior_dataset(6, 40, seed=3, chunk_size=3, n_jobs=2)
    for name in ("positions", "target", "driver_params", "depart_times", "collisions"):
        assert small_set[name].tobytes() == par[name].tobytes(), name
    other = generate_behavior_dataset(6, 40, seed=4, chunk_size=3)
    assert other.positions.tobytes() != small_set.positions.tobytes()


# --- the intersection scenario ------------------------------------------------------------


@pytest.fixture(scope="module")
def trials():
    return [intersection_scenario(seed) for seed in range(8)]


@pytest.mark.sumo
def test_trial_shapes_and_labels(trials):
    for t in trials:
        n = t.times.size
        assert t.positions.shape == (2, n, 3)
        assert t.velocities.shape == (2, n, 3)
        assert t.speeds.shape == (2, n)
        assert not np.isnan(t.positions).any()
        assert sorted(t.behavior.tolist()) == [0, 1]
        assert t.behavior_names == ("normal", "aggressive")
        np.testing.assert_allclose(np.diff(t.times), 0.1, atol=1e-12)
        assert t.times[0] == 0.0
        assert 0.0 < t.t_intersection < t.times[-1]
        assert t.times[-1] == pytest.approx(t.t_intersection + 40.0)
        assert all(r.ndim == 2 and r.shape[1] == 2 for r in t.roads)
        # lane centre lines clipped to the 120 m square; the last entry is the junction outline
        assert all(np.abs(r).max() <= 120.0 + 1e-9 for r in t.roads[:-1])
        assert len(t.roads) > 8


@pytest.mark.sumo
def test_trial_is_confusing_at_the_light(trials):
    for t in trials:
        k = int(round(t.t_intersection * 10))
        gap = np.linalg.norm(t.positions[0, k, :2] - t.positions[1, k, :2])
        assert gap == pytest.approx(3.2, abs=0.05)  # side by side, one lane (3.2 m) apart
        assert t.speeds[:, k].max() < 0.1  # both at a standstill
        assert np.all(t.positions[:, k, 0] < 0)  # before the stop line, on the west arm


@pytest.mark.sumo
def test_trial_exit_directions_follow_the_turns(trials):
    for t in trials:
        for i, turn in enumerate(t.turns):
            x, y = t.positions[i, -1, :2]
            expected = {"straight": x > 50 and abs(y) < 10, "left": y > 50, "right": y < -50}
            assert expected[turn], (t.seed, i, turn, x, y)
            assert turn == "straight" or turn == {0: "right", 1: "left"}[int(t.lanes[i])]


@pytest.mark.sumo
def test_trials_vary_across_seeds(trials):
    assert len({t.turns for t in trials}) > 1
    assert len({tuple(t.lanes.tolist()) for t in trials}) == 2
    assert len({t.behavior[0] for t in trials}) == 2
    assert len({round(t.t_intersection, 1) for t in trials}) > 4


@pytest.mark.sumo
def test_trial_velocity_matches_finite_differences(trials):
    # SUMO's default Euler update: x(t + dt) = x(t) + v(t + dt) dt; on the straight west
    # approach (heading east) the finite difference equals the speed.
    for t in trials:
        for i in range(2):
            dx = np.diff(t.positions[i, :, 0]) / 0.1
            on_approach = t.positions[i, 1:, 0] < -30.0
            assert on_approach.sum() > 50
            np.testing.assert_allclose(dx[on_approach], t.speeds[i, 1:][on_approach], atol=1e-6)
            np.testing.assert_allclose(
                t.velocities[i, 1:, 0][on_approach], t.speeds[i, 1:][on_approach], atol=1e-9
            )


@pytest.mark.sumo
def test_trial_same_seed_same_bytes(trials):
    again = intersection_scenario(3)
    assert again.positions.tobytes() == trials[3].positions.tobytes()
    assert again.t_intersection == trials[3].t_intersection
    assert again.driver_params.tobytes() == trials[3].driver_params.tobytes()


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"seed": "a"}, TypeError, r"^seed must be an integer >= 0, got str 'a'$"),
        ({"seed": -1}, ValueError, r"^seed must be an integer >= 0, got -1$"),
        ({"frame_rate": 1.0}, ValueError, "frame_rate gives a SUMO step of 1.0 s, longer than"),
        ({"frame_rate": 0}, ValueError, "frame_rate must be a positive finite number, got 0"),
        ({"turn_probability": 1.5}, ValueError, r"turn_probability must be in \[0, 1\], got 1.5"),
        ({"red_dwell": (5, 1)}, ValueError, "red_dwell must satisfy 0 <= low <= high"),
        ({"red_dwell": 3}, ValueError, r"red_dwell must be a pair \(low, high\)"),
        ({"depart_spread": -1}, ValueError, "depart_spread must be a positive finite number"),
    ],
)
def test_trial_bad_arguments(kwargs, error, match):
    args = {"seed": 0} | kwargs
    with pytest.raises(error, match=match):
        intersection_scenario(args.pop("seed"), **args)


# --- the overlap design ----------------------------------------------------------------------


def _law_threshold_error(normal, aggressive):
    """Best single-threshold error of two uniform laws with equal priors, by brute force on c."""
    c = np.linspace(min(normal[1], aggressive[1]), max(normal[2], aggressive[2]), 20001)

    def cdf(law, x):
        return np.clip((x - law[1]) / (law[2] - law[1]), 0.0, 1.0)

    up = 0.5 * (1 - cdf(normal, c)) + 0.5 * cdf(aggressive, c)  # aggressive above c
    return float(min(up.min(), (1 - up).min()))


def test_overlap_design_every_parameter_errs_a_quarter():
    from topotrack.simulation.drivers import OVERLAP_DRIVER_CLASSES as laws

    for name in DRIVER_PARAM_NAMES:
        err = _law_threshold_error(laws["normal"][name], laws["aggressive"][name])
        assert err == pytest.approx(0.25, abs=1e-3), name
    # ... while the shipped design gives most parameters away (disjoint ranges)
    assert _law_threshold_error(DRIVER_CLASSES["normal"]["accel"],
                                DRIVER_CLASSES["aggressive"]["accel"]) == 0.0  # fmt: skip


def test_overlap_design_within_sumo_rules():
    from topotrack.simulation.drivers import EMERGENCY_DECEL, OVERLAP_DRIVER_CLASSES
    from topotrack.simulation.run import STEP_LENGTH

    for laws in OVERLAP_DRIVER_CLASSES.values():
        assert laws["tau"][1] >= STEP_LENGTH
        assert 0 <= laws["sigma"][1] and laws["sigma"][2] <= 1
        assert laws["decel"][2] < EMERGENCY_DECEL


def test_driver_params_follow_the_given_laws():
    from topotrack.simulation.drivers import OVERLAP_DRIVER_CLASSES as laws

    p = draw_driver_params(np.random.default_rng(3), np.repeat([0, 1], 2000), laws)
    for label, cls in enumerate(("normal", "aggressive")):
        for name in DRIVER_PARAM_NAMES:
            _, lo, hi = laws[cls][name]
            v = p[name][label * 2000 : (label + 1) * 2000]
            assert lo <= v.min() and v.max() <= hi
            assert v.mean() == pytest.approx((lo + hi) / 2, abs=0.02 * (hi - lo))


def test_driver_params_bad_laws():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="classes must be a dict with exactly the keys"):
        draw_driver_params(rng, [0], {"normal": DRIVER_CLASSES["normal"]})
    bad = {c: dict(v) for c, v in DRIVER_CLASSES.items()}
    bad["normal"]["accel"] = ("uniform", 3.0, 2.0)
    with pytest.raises(ValueError, match=r"classes\['normal'\]\['accel'\] must be"):
        draw_driver_params(rng, [0], bad)


def test_generate_bad_variant():
    with pytest.raises(ValueError, match="variant must be one of"):
        generate_behavior_dataset(4, 5, variant="nope")


# ------------------------------------------------------------ scratch folders (issue 15)


def test_a_killed_process_leaves_no_scratch_folder_behind(tmp_path):
    from topotrack.simulation._sumo import remove_stale_folders, scratch_folder

    code = ("import sys, time; from pathlib import Path\n"
            "from topotrack.simulation._sumo import scratch_folder\n"
            "with scratch_folder('trial', sys.argv[1]) as f:\n"
            "    (f / 'trial.rou.xml').write_text('<routes/>'); print(f, flush=True)\n"
            "    time.sleep(600)\n")  # fmt: skip
    import topotrack

    env = dict(os.environ, PYTHONPATH=str(Path(topotrack.__file__).parents[1]))
    worker = subprocess.Popen([sys.executable, "-c", code, str(tmp_path)], env=env,
                              stdout=subprocess.PIPE, text=True)  # fmt: skip
    leaked = Path(worker.stdout.readline().strip())
    worker.kill()  # SIGKILL: no finally block, no atexit
    worker.wait()
    assert leaked.exists()
    mine = tmp_path / f"topotrack-trial-{os.getpid()}-alive"
    mine.mkdir()  # a live process's folder is kept
    with scratch_folder("trial", tmp_path) as fresh:  # the next run cleans up first
        assert not leaked.exists() and mine.exists() and fresh.exists()
    assert not fresh.exists()
    assert remove_stale_folders(tmp_path) == 0


def test_a_scratch_folder_is_removed_when_its_block_raises(tmp_path):
    from topotrack.simulation._sumo import scratch_folder

    with pytest.raises(RuntimeError, match="SUMO failed"), scratch_folder("net", tmp_path) as f:
        (f / "net.xml").write_text("<net/>")
        raise RuntimeError("SUMO failed")
    assert list(tmp_path.iterdir()) == []
