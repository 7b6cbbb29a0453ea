"""One test per bad-input fault of issue 15: each call now fails with one clear line naming
the parameter, the rule and the value (on the code before the issue each of these returned a
wrong number, NaN, or raised an unnamed or internal error).

The cache, timeout and scratch-folder faults are tested beside their modules
(test_sweep.py, test_reproduce.py, test_simulation.py); ``benchmarks/fuzz_api.py`` counts
the outcomes of bad calls over the whole public API.
"""

import re
from types import SimpleNamespace as NS

import numpy as np
import pytest

from topotrack.behavior_model import fit_behavior_model
from topotrack.experiments.intersection_trial import run_intersection_trial
from topotrack.experiments.statistics import newcombe_paired_interval, wilson_interval
from topotrack.tracking import (
    AirborneEOSensor,
    BehaviorTerm,
    ConstantVelocity,
    MultipleHypothesisTracker,
    PlanarTerrain,
    SpeedDetectionModel,
    from_moments,
    predict,
    update,
    update_nonlinear,
)
from topotrack.tracking.metrics import evaluate_tracking
from topotrack.tracking.srif import predict_batch, update_nonlinear_batch
from topotrack.tracking.stopped import StoppedMode, collapse

STATE = from_moments(np.zeros(2), np.eye(2))


def test_a_non_triangular_noise_factor_is_refused():
    # was accepted, with a log-likelihood of -2.903 where the truth is -2.616
    L = np.array([[1.0, 0.5], [0.5, 1.0]])
    with pytest.raises(ValueError, match=r"^noise_cholesky must be lower triangular with a "
                                         r"nonzero diagonal, got 0.5 above the diagonal"):
        update(STATE, np.eye(2), [1.0, 0.0], L)


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: update(STATE, [[np.nan, 0.0], [0.0, 1.0]], [1.0, 0.0], np.eye(2)),
         "measurement_matrix"),
        (lambda: update(STATE, np.eye(2), [1.0, 0.0], np.diag([1.0, np.inf])), "noise_cholesky"),
        (lambda: predict(STATE, [[1.0, np.nan], [0.0, 1.0]], np.eye(2)), "transition"),
        (lambda: predict_batch(np.full((1, 2, 2), np.nan), np.zeros((1, 2)), np.eye(2),
                               np.eye(2)), "R"),
        (lambda: update_nonlinear_batch(np.eye(2)[None], np.zeros((1, 2)), lambda x: x,
                                        lambda x: np.eye(2)[None].repeat(len(x), 0),
                                        np.zeros((1, 2)), np.diag([np.nan, 1.0])),
         "noise_cholesky"),
        (lambda: from_moments([np.nan, 0.0], np.eye(2)), "mean"),
    ],
)
def test_nan_or_inf_in_a_filter_input_is_refused(call, name):
    # each gave all-NaN states without an error
    with pytest.raises(ValueError, match=rf"^{name} must hold finite numbers, got (nan|inf)"):
        call()


@pytest.mark.parametrize(
    ("option", "match"),
    [
        ({"clutter_rate": np.inf}, r"^clutter_rate must be a finite number > 0, got inf$"),
        ({"birth_rate": np.inf}, r"^birth_rate must be a finite number > 0, got inf$"),
        ({"max_hypotheses": 2.5}, r"^max_hypotheses must be an integer >= 1, got float 2.5$"),
        ({"max_hypotheses": "3"}, r"^max_hypotheses must be an integer >= 1, got str '3'$"),
        ({"negative_information": "no"},
         r"^negative_information must be True or False, got str 'no'$"),
    ],
)
def test_the_tracker_refuses_bad_parameters_when_built(option, match):
    with pytest.raises(ValueError, match=match):
        MultipleHypothesisTracker(sensor=AirborneEOSensor(), motion=ConstantVelocity(), **option)


def _results(times):
    return [NS(time=t, tracks=[NS(track_id=1, state=np.zeros(4), confirmed=True)])
            for t in times]


@pytest.mark.parametrize(
    ("times", "match"),
    [
        ([1.0, 0.0], r"^truth_times must be strictly increasing, got 0.0 after 1.0 at index 1$"),
        ([0.0, 0.0], r"^truth_times must be strictly increasing, got 0.0 after 0.0 at index 1$"),
        ([0.0, np.nan], r"^truth_times must hold finite numbers, got nan at index 1$"),
    ],
)
def test_evaluate_tracking_refuses_bad_truth_times(times, match):
    with pytest.raises(ValueError, match=match):
        evaluate_tracking(truth_times=times, truth_positions=np.zeros((1, 2, 2)),
                          results=_results([0.0]))


def test_evaluate_tracking_refuses_a_run_without_scans():
    # results=[] scored IDF1 = 1.0 against a truth that was never tracked
    with pytest.raises(ValueError, match=r"^results must hold the ScanResult of at least one"):
        evaluate_tracking(truth_times=[0.0, 1.0], truth_positions=np.zeros((1, 2, 2)),
                          results=[])
    # scans without any track score what they are: nothing found
    m = evaluate_tracking(truth_times=[0.0, 1.0], truth_positions=np.zeros((1, 2, 2)),
                          results=[NS(time=0.0, tracks=[]), NS(time=1.0, tracks=[])])
    assert (m.idf1, m.missed_truths, m.missed_frames) == (0.0, 1, 2)


def test_a_negative_velocity_covariance_is_refused():
    # returned a detection probability outside [0, 1]
    with pytest.raises(ValueError, match=r"^velocity_covariance must be symmetric positive "
                                         r"semidefinite, got smallest eigenvalue -1.0$"):
        SpeedDetectionModel().expected([1.0, 0.0], -np.eye(2))


def test_a_negative_time_step_of_the_stopped_mode_is_refused():
    # switch(-1) returned negative switching probabilities
    with pytest.raises(ValueError, match=r"^dt must hold values >= 0, got -1.0$"):
        StoppedMode().switch(-1.0)


def test_a_collapse_weight_outside_the_unit_interval_is_refused():
    # weight=1.5 gave a covariance that is not positive semidefinite
    with pytest.raises(ValueError, match=r"^weight must hold values in \[0, 1\], got 1.5 at"):
        collapse(np.array([1.5]), np.zeros((1, 1)), np.eye(1)[None], np.ones((1, 1)),
                 np.eye(1)[None])


# -- issue 26, the tracker core: parts are checked against their contracts when built, and the
# -- sensor and the SRIF refuse NaN instead of passing it on (each failed on 54a5fb9: accepted,
# -- then an AttributeError inside run, or NaN returned)


def _tracker(**kw):
    return MultipleHypothesisTracker(**{"sensor": AirborneEOSensor(),
                                        "motion": ConstantVelocity(), **kw})


@pytest.mark.parametrize(("build", "match"), [
    (lambda: AirborneEOSensor(orbit_phase=float("nan")),
     r"^orbit_phase must be a finite number, got nan$"),
    (lambda: AirborneEOSensor(detection=5),
     r"^detection must be a detection model \(the DetectionModel contract .* expected, pd$"),
    (lambda: AirborneEOSensor(terrain="flat"),
     r"^terrain must be a terrain model .* got str 'flat' without gradient, height$"),
    (lambda: PlanarTerrain(height0=float("inf")), r"^height0 must be a finite number, got inf$"),
    (lambda: _tracker(motion=None), r"^sensor and motion must be given .* motion=None$"),
    (lambda: _tracker(stopped_mode=5),
     r"^stopped_mode must be a mode model .* got int 5 without detection_probability, predict, "
     r"transitions$"),
    (lambda: _tracker(terms=[5]),
     r"^terms must be a sequence of ScoreTerm \(a subclass of topotrack.tracking.ScoreTerm\), "
     r"got int 5 at index 0$"),
    (lambda: BehaviorTerm(model=_Toy(), overlap_discount="no"),
     r"^overlap_discount must be True or False, got str 'no'$"),
])  # fmt: skip
def test_tracker_parts_are_checked_when_built(build, match):
    with pytest.raises(ValueError, match=match):
        build()


class _Toy:
    """A behavior model of the protocol (filtered windows of 10 s at 2 Hz)."""

    window, frame_rate, n_samples = 10.0, 2.0, 21

    def tempered_log_likelihood(self, speeds):
        return np.zeros((len(speeds), 2))


@pytest.mark.parametrize(("call", "match"), [
    (lambda s: s.measure(np.array([[np.nan, 0.0, 0.0, 0.0]]), 0.0),
     r"^states must hold finite numbers, got nan at index \(0, 0\)$"),
    (lambda s: s.back_project(np.array([[np.nan, -0.6]]), 0.0),
     r"^measurement must hold finite numbers, got nan at index \(0, 0\)$"),
    (lambda s: s.jacobian(np.array([[4000.0, 0.0, 0.0, 0.0]]), 0.0),  # under the platform
     r"^states must be ground points below the platform's altitude and not straight below it"),
    (lambda s: s.platform_position(float("nan")), r"^t must be a finite number, got nan$"),
])  # fmt: skip
def test_the_sensor_refuses_what_it_cannot_measure(call, match):
    with pytest.raises(ValueError, match=match):
        call(AirborneEOSensor(orbit_radius=4000.0))


def test_update_nonlinear_refuses_a_nan_measurement_function_and_a_negative_tolerance():
    prior = from_moments(np.zeros(2), np.eye(2))
    h, H = (lambda x: np.array([x[0]])), (lambda x: np.array([[1.0, 0.0]]))
    with pytest.raises(ValueError, match=r"^tolerance must be a finite number >= 0, got -1$"):
        update_nonlinear(prior, h, H, [1.0], [[1.0]], tolerance=-1)
    with pytest.raises(ValueError, match=r"^measurement_function, jacobian and residual must be "
                                         r"finite at the state"):
        update_nonlinear(prior, lambda x: np.array([np.nan]), H, [1.0], [[1.0]])


def test_the_stopped_mode_predicts_no_negative_step():
    # predict(dt=-1) returned a covariance shrunk below the posterior's
    with pytest.raises(ValueError, match=r"^dt must hold values >= 0, got -1.0$"):
        StoppedMode().predict(np.zeros((1, 4)), np.eye(4)[None], -1.0)


def test_the_scenario_names_a_bad_tracker_and_model_path_and_a_vanishing_speed_spread():
    # tracker_components(None) was an AttributeError; make_behavior_term(model_path=42) named
    # data_dir; initial_speed_sigma=1e300 gave a singular birth information (1 / sigma^2 = 0)
    from topotrack.experiments.behavior_training import training_filter
    from topotrack.experiments.scenario import make_behavior_term, tracker_components
    from topotrack.tracking import DampedVelocity, TrackManagement

    with pytest.raises(ValueError, match=r"^mht must be a MultipleHypothesisTracker"):
        tracker_components(None)
    with pytest.raises(ValueError, match=r"^model_path must be a file path"):
        make_behavior_term(model_path=42)
    rule = r"^initial_speed_sigma must be a finite number in \[1e-150, 1e\+150\], got 1e\+300$"
    with pytest.raises(ValueError, match=rule):
        TrackManagement(initial_speed_sigma=1e300)
    with pytest.raises(ValueError, match=rule):
        training_filter(np.zeros((1, 3, 2)), np.zeros((1, 3)), AirborneEOSensor(frame_rate=2.0),
                        DampedVelocity(), np.random.default_rng(0), initial_speed_sigma=1e300)


def test_wilson_interval_over_no_trials_is_refused():
    # was a ZeroDivisionError
    with pytest.raises(ValueError, match=r"^n must be an integer >= 1, got 0$"):
        wilson_interval(0.5, 0)


def test_the_paired_interval_refuses_a_bad_confidence_and_counts_without_overflow():
    # confidence=2 gave NaN bounds
    with pytest.raises(ValueError, match=r"^confidence must be a finite number in \(0, 1\), "
                                         r"got 2$"):
        newcombe_paired_interval(1, 2, 3, 4, confidence=2)
    # uint8 counts overflowed in a + b + c + d (200 + 100 = 44) and gave a rate above 1
    small = newcombe_paired_interval(*(np.uint8(v) for v in (200, 100, 3, 4)))
    np.testing.assert_array_equal(small, newcombe_paired_interval(200, 100, 3, 4))


def test_behavior_labels_must_be_zero_and_one():
    # labels {1, 2} fitted a useless model without a word
    rng = np.random.default_rng(0)
    speeds = 10.0 + rng.normal(0, 1, (12, 20))
    train = np.arange(12) < 8
    with pytest.raises(ValueError, match=r"^y must hold the labels 0 \(normal\) and 1 "
                                         r"\(speeder\), got 2.0$"):
        fit_behavior_model(speeds, 1 + np.arange(12) % 2, train, features="summary",
                           window=10.0, frame_rate=2.0)
    with pytest.raises(ValueError, match=r"^y must hold both labels 0 and 1 among the "
                                         r"training rows, got only \[0\]$"):
        fit_behavior_model(speeds, (np.arange(12) >= 8).astype(int), train,
                           features="summary", window=10.0, frame_rate=2.0)


def test_a_trial_at_an_absurd_frame_rate_is_refused_at_once():
    # frame_rate=1e4 asked for 600,000 scans and ran for ever
    with pytest.raises(ValueError, match=r"^frame_rate must be at most 50 frames per second "
                                         r"for 60 s tracked \(MAX_SCANS = 3000"):
        run_intersection_trial(0, frame_rate=1e4)


# ------------------------------------------------- second pass (the fuzz's leftovers)


@pytest.mark.parametrize(
    ("option", "match"),
    [
        ({"frame_rate": 0.0}, r"^frame_rate must be a finite number > 0, got 0.0$"),
        ({"frame_rate": -1.0}, r"^frame_rate must be a finite number > 0, got -1.0$"),
        ({"sigma_angles": []}, r"^sigma_angles must hold at least 1 value, got shape \(0,\)$"),
        ({"n_scenarios": 0}, r"^n_scenarios must be an integer >= 1, got 0$"),
        ({"seed": 2.5}, r"^seed must be an integer >= 0, None or a numpy.random Generator, "
                        r"BitGenerator or SeedSequence, got float 2.5$"),
        ({"every": 0.0}, r"^every must be a finite number > 0, got 0.0$"),
        ({"every": 0.1}, r"^every must round to at least one frame"),
        ({"windows": [np.nan]}, r"^windows must hold finite numbers, got nan at index 0$"),
        ({"min_age": 1e300}, r"^min_age and windows must leave a window end within lead \+ "),
        ({"n_jobs": 2.5}, r"^n_jobs must be a nonzero integer or None, got float 2.5$"),
        ({"frame_rate": 1e300}, r"^frame_rate must be at most 2000 frames per second for lead "
                                r"\+ after = 50 s \(100000 frames per vehicle\), got 1e\+300$"),
    ],
)
def test_intersection_speeds_names_a_bad_parameter_before_running_a_scenario(option, match):
    # frame_rate <= 0 and empty sigma_angles were IndexErrors, the others unnamed numpy errors
    from topotrack.experiments.behavior_training import intersection_speeds

    args = {"n_scenarios": 2, "windows": [10.0], "sigma_angles": [3e-4]} | option
    with pytest.raises(ValueError, match=match):
        intersection_speeds(**args)


def test_intersection_training_seeds_refuses_a_negative_count():
    # was an OverflowError from numpy ("can't convert negative value to uint32_t")
    from topotrack.experiments.behavior_training import intersection_training_seeds

    with pytest.raises(ValueError, match=r"^n_scenarios must be an integer >= 0, got -1$"):
        intersection_training_seeds(-1)
    assert intersection_training_seeds(0) == []


@pytest.mark.parametrize(
    ("y", "match"),
    [
        (np.array([0.0, 1.0], dtype=object),
         r"^y must hold class labels \(numbers or strings\), got an array of dtype object$"),
        ([0.0, np.inf], r"^y must hold finite numbers, got inf at index 1$"),
    ],
)
def test_lifetime_contrast_refuses_object_and_infinite_labels(y, match):
    # an object array was an AttributeError ('float' object has no attribute 'item'),
    # an inf label a class of its own with NaN statistics
    from topotrack.experiments.binning import lifetime_contrast

    with pytest.raises(ValueError, match=match):
        lifetime_contrast([[[0.0, 1.0]], [[0.0, 2.0]]], y)


def test_window_length_curve_refuses_an_infinite_label():
    # was an IndexError deep in the error bookkeeping
    from topotrack.experiments.windows import window_length_curve

    y = np.repeat([0.0, 1.0], 10)
    y[-1] = np.inf
    with pytest.raises(ValueError, match=r"^y must hold finite numbers, got inf at index 19$"):
        window_length_curve(np.zeros((20, 10)), y, n_runs=1)


@pytest.mark.parametrize("module", ["classifier_study", "sweep"])
def test_the_csv_writers_refuse_no_rows_and_a_non_path(module, tmp_path):
    # write_study_csv([]) was an IndexError; path=42 a TypeError from pathlib, path="" an
    # IsADirectoryError
    import importlib

    mod = importlib.import_module(f"topotrack.experiments.{module}")
    write = mod.write_study_csv if module == "classifier_study" else mod.write_csv
    rows = [{"a": 1.0}]
    with pytest.raises(ValueError, match=r"must be a list of at least 1 dict, got list \[\]$"):
        write([], tmp_path / "x.csv")
    with pytest.raises(ValueError, match=r"^path must be a file path \(str or os.PathLike\), "
                                         r"got 42$"):
        write(rows, 42)
    with pytest.raises(ValueError, match=r"^path must be a non-empty file path, got str ''$"):
        write(rows, "")
    assert write(rows, tmp_path / "x.csv").read_text().splitlines()[0] == "a"


@pytest.mark.parametrize("detection", [None, 3.0])
def test_the_stopped_mode_names_a_detection_model_without_expected(detection):
    # was an AttributeError: 'NoneType' object has no attribute 'expected'
    with pytest.raises(ValueError, match=r"^detection must be a detection model with an "
                                         r"expected\(velocity_mean, velocity_covariance\)"):
        StoppedMode().detection_probability(detection)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: __import__("topotrack.behavior", fromlist=["x"]).sliding_windows(
            [1.0, np.nan, 3.0], 2), r"^values must hold finite numbers, got nan at index 1$"),
        (lambda: SpeedDetectionModel().pd([np.nan]),
         r"^speed must hold finite numbers, got nan at index 0$"),
        (lambda: SpeedDetectionModel().pd([-1.0]), r"^speed must hold values >= 0, got -1.0"),
        (lambda: __import__("topotrack.tracking", fromlist=["x"]).wrap_angle([np.inf]),
         r"^a must hold finite numbers, got inf at index 0$"),
        (lambda: StoppedMode().prior([np.nan], 1.0),
         r"^p_stop must hold finite numbers, got nan at index 0$"),
        (lambda: StoppedMode().prior([1.5], 1.0), r"^p_stop must hold values in \[0, 1\], got 1.5"),
    ],
)
def test_nan_where_no_nan_belongs_is_refused(call, match):
    # each returned NaN (or a probability outside [0, 1]) without an error
    with pytest.raises(ValueError, match=match):
        call()


def test_inf_speed_is_still_a_valid_detection_probability():
    assert SpeedDetectionModel().pd([np.inf]).tolist() == [0.95]


@pytest.mark.parametrize(
    ("fields", "match"),
    [
        (([0.0, np.nan], np.zeros((2, 4)), np.stack([np.eye(4)] * 2)),
         r"^times must hold finite numbers, got nan at index 1$"),
        (([1.0, 0.0], np.zeros((2, 4)), np.stack([np.eye(4)] * 2)),
         r"^times must be strictly increasing, got 0.0 after 1.0 at index 1$"),
        (([0.0, 1.0], np.full((2, 4), np.inf), np.stack([np.eye(4)] * 2)),
         r"^means must hold finite numbers, got inf at index \(0, 0\)$"),
        (([0.0, 1.0], np.zeros((3, 4)), np.stack([np.eye(4)] * 3)),
         r"^means must have shape \(2, n\), got shape \(3, 4\)$"),
        (([0.0, 1.0], np.zeros((2, 4)), np.full((2, 4, 4), np.nan)),
         r"^covariances must hold finite numbers, got nan at index \(0, 0, 0\)$"),
    ],
)
def test_a_history_built_by_hand_is_checked(fields, match):
    # History and SmoothedHistory took NaN, inf and mismatched shapes silently
    from topotrack.tracking.smoother import History, SmoothedHistory

    with pytest.raises(ValueError, match=match):
        History(*fields)
    if fields[0] == [0.0, 1.0]:
        with pytest.raises(ValueError, match=match if "means must have" not in match
                           else r"^covariances must have shape \(3, 4, 4\)"):
            SmoothedHistory(fields[1], fields[2] if "means must have" not in match
                            else np.stack([np.eye(4)] * 2))


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (([[3, 4]] * 4, [0.0, 1.0, 2.0, 3.0], np.nan),
         r"^t_intersection must be a finite number, got nan$"),
        (([[3, 4]] * 4, [0.0, 1.0, 2.0, 3.0], 0.0),
         r"^t_intersection must be in \(frame_times\[0\], frame_times\[-1\]\] = \(0.0, 3.0\], "
         r"got 0.0$"),
        (([[3, 4]] * 4, [0.0, 1.0, 2.0, 3.0], 1e300), r"^t_intersection must be in"),
        (([[3.0, np.inf]] * 4, [0.0, 1.0, 2.0, 3.0], 1.5),
         r"^matches must hold integers, got an array of dtype float64$"),
        (([[3, 4]] * 4, [3.0, 2.0, 1.0, 0.0], 1.5),
         r"^frame_times must be strictly increasing, got 2.0 after 3.0 at index 1$"),
    ],
)
def test_correction_time_refuses_what_it_cannot_answer(args, match):
    # each returned NaN, which reads as "never corrected"
    from topotrack.experiments.intersection_trial import correction_time

    matches, t, t_int = args
    with pytest.raises(ValueError, match=match):
        correction_time(np.array(matches), t, t_int)


@pytest.mark.parametrize(
    ("option", "match"),
    [
        ({"clutter_rate": 1e300}, r"^clutter_rate must be a finite number in \[0, 100000\], "
                                  r"got 1e\+300$"),
        ({"sigma_angle": 1e300}, r"^sigma_angle must be a finite number in \(0, 0.1\], "
                                 r"got 1e\+300$"),
        ({"lead_time": "25"}, r"^lead_time must be a finite number > 0, got str '25'$"),
        ({"duration_after": 1e300}, r"^frame_rate must be at most .* \(MAX_SCANS = 3000 scans "
                                    r"per trial; lead_time \+ duration_after = 1e\+300 s\)"),
    ],
)
def test_simulate_trial_names_a_bad_parameter_before_sumo_runs(option, match):
    # clutter_rate=1e300 was numpy's "lam value too large", sigma_angle=1e300 a "measurement
    # elevation must be < 0" from inside the scans, lead_time="25" a ufunc TypeError
    from topotrack.experiments.intersection_trial import simulate_trial

    with pytest.raises(ValueError, match=match):
        simulate_trial(0, **option)


@pytest.mark.parametrize(
    ("trackers", "match"),
    [
        (None, r"^trackers must be a sequence of tracker names, got NoneType None$"),
        ([], r"^trackers must name at least one tracker, got \(\)$"),
        (["kinematic"], r"^trackers must name exactly 2 trackers"),
    ],
)
def test_select_case_trial_checks_its_trackers(trackers, match):
    # None was "'NoneType' object is not iterable", [] "not enough values to unpack"
    from topotrack.experiments.intersection_trial import select_case_trial

    with pytest.raises(ValueError, match=match):
        select_case_trial([0], trackers=trackers, models=object())


@pytest.mark.parametrize(
    ("option", "match"),
    [
        ({"frame_rate": 1e300}, r"^frame_rate must be at most 1000 frames per second"),
        ({"depart_spread": 1e300}, r"^depart_spread must be at most 3600 seconds, got 1e\+300$"),
    ],
)
def test_intersection_scenario_refuses_what_sumo_cannot_run(option, match):
    # each was a TraCIException from SUMO ("Process Error", "Invalid departure time")
    from topotrack.simulation import intersection_scenario

    with pytest.raises(ValueError, match=match):
        intersection_scenario(0, **option)


def test_persistence_images_refuse_an_essential_point_and_no_diagrams():
    # inf gave NaN images; an empty X numpy's "need at least one array to concatenate"
    from topotrack.experiments.baselines import PersistenceImages

    X = [np.array([[0.0, 1.0], [0.2, 0.5]]), np.array([[0.1, 0.9]])]
    imager = PersistenceImages(resolution=4).fit(X)
    with pytest.raises(ValueError, match=r"^X\[1\] must hold finite points \(an image has no "
                                         r"place for an essential point"):
        imager.transform([X[0], np.array([[0.1, np.inf]])])
    with pytest.raises(ValueError, match=r"^X must contain at least one diagram, got an empty"):
        PersistenceImages().fit([])


@pytest.mark.parametrize("size", ["8", True, 0])
def test_the_diagram_plots_refuse_a_marker_size_that_is_not_a_positive_number(size):
    # a str or bool size was matplotlib's "s must be float, but has type <U1"
    from topotrack.plotting.classifiers import plot_diagrams
    from topotrack.plotting.persistence import plot_diagram, plot_skewed

    d = np.array([[0.0, 1.0]])
    for call in (lambda: plot_diagram(d, size=size), lambda: plot_skewed(d, size=size),
                 lambda: plot_diagrams([d], size=size)):
        with pytest.raises(ValueError, match=r"^size must be a finite number > 0, got "):
            call()


def test_plot_diagrams_refuses_no_diagrams():
    from topotrack.plotting.classifiers import plot_diagrams

    with pytest.raises(ValueError, match=r"^diagrams must contain at least one diagram"):
        plot_diagrams([])


# ------------------------------------------------- issue 26: the parts the first fuzz missed


def _seed_calls():
    from topotrack.experiments.ablation import run_ablation
    from topotrack.experiments.intersection_trial import simulate_trial
    from topotrack.experiments.sweep import trial_seeds
    from topotrack.models import logistic_regression, make_models
    from topotrack.simulation import generate_behavior_dataset

    return {
        "trial_seeds": lambda s: trial_seeds(s, 2),
        "simulate_trial": lambda s: simulate_trial(s, lead_time=4.0, duration_after=4.0),
        "run_ablation": lambda s: run_ablation([s]),
        "generate_behavior_dataset": lambda s: generate_behavior_dataset(4, 5, seed=s),
        "logistic_regression": lambda s: logistic_regression(seed=s),
        "make_models": lambda s: make_models(seed=s),
    }


@pytest.mark.parametrize("where", sorted(_seed_calls()))
@pytest.mark.parametrize(("seed", "got"), [(-1, "-1"), ("a", "str 'a'"), (1.5, "float 1.5"),
                                           (True, "bool True")])
def test_one_seed_rule_everywhere(where, seed, got):
    # the sweep, the trial and the data set had rules of their own ("non-negative integer"),
    # run_ablation read 1.5 as seed 1, logistic_regression took any seed until fit
    name = "seeds[0]" if where == "run_ablation" else "seed"
    rule = r"an integer in \[0, 2\*\*32 - 1\] \(a scikit-learn random_state\)" if where in (
        "logistic_regression", "make_models") else "an integer >= 0"
    with pytest.raises(ValueError, match=rf"^{re.escape(name)} must be {rule}, got "
                                         rf"{re.escape(got)}$"):
        _seed_calls()[where](seed)


def test_a_generator_is_a_seed_only_where_nothing_records_it():
    from topotrack._validation import check_seed
    from topotrack.experiments.sweep import trial_seeds

    rng = np.random.default_rng(0)
    assert check_seed(rng) is rng
    with pytest.raises(ValueError, match=r"^seed must be an integer >= 0, got Generator"):
        trial_seeds(rng, 2)
    with pytest.raises(ValueError, match=r"^seed must be .* \(a scikit-learn random_state\), "
                                         r"got 4294967296$"):
        __import__("topotrack.models", fromlist=["x"]).logistic_regression(seed=2**32)


@pytest.mark.parametrize("n_jobs", [0, 2.5, "2", True])
def test_one_n_jobs_rule_everywhere(n_jobs):
    # monte_carlo said "a positive integer or -1", generate_behavior_dataset "an integer >= 1",
    # run_ablation and evaluate passed anything on to joblib
    from topotrack.experiments.ablation import run_ablation
    from topotrack.experiments.intersection_trial import run_intersection_trial
    from topotrack.experiments.sweep import monte_carlo
    from topotrack.simulation import generate_behavior_dataset

    for call in (
        lambda: monte_carlo(run_intersection_trial, grid={"sigma_angle": [1e-4]}, n_trials=1,
                            n_jobs=n_jobs, use_cache=False, progress=False),
        lambda: generate_behavior_dataset(4, 5, n_jobs=n_jobs),
        lambda: run_ablation([0], n_jobs=n_jobs),
    ):
        with pytest.raises(ValueError, match=r"^n_jobs must be a nonzero integer or None, got "):
            call()


def _path_calls(tmp_path):
    from topotrack import datasets, paths, report, reproduce
    from topotrack.experiments.intersection_trial import run_intersection_trial
    from topotrack.experiments.sweep import monte_carlo
    from topotrack.plotting import save_figure
    from topotrack.simulation.network import build_intersection_network
    from topotrack.simulation.run import write_sumo_config

    return [
        ("data_dir", lambda p: datasets.load_behavior_dataset(p)),
        ("data_dir", lambda p: datasets.load_behavior_models(p)),
        ("data_dir", lambda p: datasets.read_manifest_section("x", p)),
        ("path", lambda p: datasets.file_sha256(p)),
        ("path", lambda p: datasets.write_npz(p, {"x": np.arange(3)})),
        ("directory", lambda p: paths.output_dir(p)),
        ("directory", lambda p: report.claims_files(p)),
        ("path", lambda p: report.read_claims(p)),
        ("target", lambda p: report.write_reproduction_report(tmp_path, p)),
        ("path", lambda p: reproduce.NotebookSpec.from_path(p)),
        ("figure_dir", lambda p: reproduce.reproduce(figure_dir=p)),
        ("build_dir", lambda p: reproduce.reproduce(build_dir=p)),
        ("figure_dir", lambda p: save_figure(__import__("matplotlib.figure").figure.Figure(),
                                             "x", p)),
        ("cache_dir", lambda p: monte_carlo(run_intersection_trial, grid={"sigma_angle": [1e-4]},
                                            n_trials=1, cache_dir=p, progress=False)),
        ("csv_path", lambda p: monte_carlo(run_intersection_trial, grid={"sigma_angle": [1e-4]},
                                           n_trials=1, csv_path=p, progress=False)),
        ("model_path", lambda p: run_intersection_trial(0, model_path=p)),
        ("directory", lambda p: build_intersection_network(p)),
        ("net_file", lambda p: write_sumo_config(tmp_path / "x.sumocfg", p, [])),
    ]


@pytest.mark.parametrize("k", range(18))
@pytest.mark.parametrize(("bad", "rule"), [(42, r"a file path \(str or os.PathLike\), got 42"),
                                           ("", r"a non-empty file path, got str ''")])
def test_every_path_parameter_names_a_bad_path(k, bad, rule, tmp_path):
    # each leaked pathlib's "argument should be a str or an os.PathLike object ..., not 'int'"
    # (or used the current folder for "")
    name, call = _path_calls(tmp_path)[k]
    with pytest.raises(ValueError, match=rf"^{name} must be {rule}$"):
        call(bad)


def _record_calls():
    from topotrack.datasets import write_behavior_dataset
    from topotrack.experiments.ablation import ablation_table
    from topotrack.experiments.binning import best_partitions
    from topotrack.experiments.evaluation import summarize
    from topotrack.plotting.persistence import plot_stability

    eval_rec = {"features": "f", "model": "m", "train_size": 4, "n_test": 10, "error": 0.1,
                "log_loss": 0.3}
    trial = {"tracker": "kinematic", "seed": 0, "correct": True, "features": "none",
             "window": np.nan, "correction_time": 1.0, "idf1": 1.0, "runtime": 0.1}
    return [
        (lambda: summarize([eval_rec, {k: v for k, v in eval_rec.items() if k != "log_loss"}]),
         r"^records must be dicts with the keys \['error', 'features', 'log_loss', 'model', "
         r"'n_test', 'train_size'\], got records\[1\] without 'log_loss'"),
        (lambda: summarize([{**eval_rec, "brier": 0.1}, eval_rec]),
         r"^records must be dicts with the keys \['brier'\], got records\[1\] without 'brier'"),
        (lambda: best_partitions([{"features": "f", "model": "m", "r_v": 5,
                                   "cv_error_mean": 0.2}, {"features": "f", "model": "m",
                                                           "cv_error_mean": 0.3}]),
         r"^records must be dicts with the keys \['cv_error_mean', 'r_v'\], got records\[1\] "
         r"without 'r_v'"),
        (lambda: ablation_table([{k: v for k, v in trial.items() if k != "runtime"}]),
         r"^records must be dicts with the keys \[.*'runtime'.*\], got records\[0\] without "
         r"'runtime'"),
        (lambda: write_behavior_dataset({"positions": np.zeros((1, 2, 3))}),
         r"^data must be a dict with the keys \[.*\], got data without 'times', 'target'"),
        (lambda: plot_stability({"sup_norm": np.zeros(3)}),
         r"^table must be a dict with the keys \['bottleneck', 'sup_norm'\], got table without "
         r"'bottleneck'"),
        (lambda: plot_stability({"sup_norm": np.zeros(3), "bottleneck": np.zeros(2)}),
         r"^table\['bottleneck'\] must have shape \(3,\), got shape \(2,\)$"),
    ]


@pytest.mark.parametrize("k", range(7))
def test_a_record_without_a_field_is_named(k):
    # each was a KeyError ('log_loss', 'brier', 'r_v', 'runtime', 'times', 'bottleneck'), or
    # for stability tables of two lengths a scatter of mismatched arrays
    call, match = _record_calls()[k]
    with pytest.raises(ValueError, match=match):
        call()


def test_a_numpy_array_in_a_table_field_is_named_not_leaked_from_json(tmp_path):
    # each was json's "Object of type ndarray is not JSON serializable" (or, for the CSV
    # writers, the array's str "[0. 0.]" in a cell, and np.float64(0.5) as "np.float64(0.5)")
    from topotrack.behavior_model import BehaviorModels
    from topotrack.datasets import update_manifest_section
    from topotrack.experiments.classifier_study import write_study_csv
    from topotrack.experiments.sweep import table_digest, write_csv

    rows = [{"seed": 0, "proba": np.zeros(2)}]
    cell = r"must hold one scalar \(str, number, bool or None\) per field, got array\(\[0., 0.\]\)"
    with pytest.raises(ValueError, match=rf"^records {cell} at records\[0\]\['proba'\]$"):
        table_digest(rows)
    with pytest.raises(ValueError, match=rf"^records {cell} at records\[0\]\['proba'\]$"):
        write_csv(rows, tmp_path / "t.csv")
    with pytest.raises(ValueError, match=rf"^rows {cell} at rows\[0\]\['proba'\]$"):
        write_study_csv(rows, tmp_path / "s.csv")
    json_rule = r"must hold JSON data \(dicts with str keys, lists, str, int, float, bool, None\)"
    with pytest.raises(ValueError, match=rf"^section {json_rule}, got array\(\[0, 1\]\) at "
                                         r"section\['grid'\]$"):
        update_manifest_section("fuzz", {"grid": np.arange(2)}, tmp_path)
    assert not (tmp_path / "manifest.json").exists()
    with pytest.raises(ValueError, match=rf"^params {json_rule}, got array"):
        BehaviorModels([], {"windows": np.array([5.0, 10.0])})
    # a NumPy scalar is its number: the same digest and the same CSV as the plain one
    assert table_digest([{"a": np.int64(3), "b": np.float64(0.5)}]) == table_digest(
        [{"a": 3, "b": 0.5}])
    assert write_csv([{"b": np.float64(0.5)}], tmp_path / "n.csv").read_text() == "b\n0.5\n"


@pytest.mark.parametrize(
    ("times", "kind", "match"),
    [
        ([0.0, np.nan, 2.0], "speed", r"^times must hold finite numbers, got nan at index 1$"),
        ([2.0, 1.0, 0.0], "turning", r"^times must be strictly increasing, got 1.0 after 2.0 "
                                     r"at index 1$"),
        ([0.0, 1.0, 1.0], "acceleration", r"^times must be strictly increasing, got 1.0 after "
                                          r"1.0 at index 2$"),
        ([0.0, 1.0], "turning", r"^times must hold at least 3 values, got shape \(2,\)$"),
        (["0", "1"], "speed", r"^times must hold real numbers, got an array of dtype <U1$"),
    ],
)
def test_sample_times_refuses_times_no_track_has(times, kind, match):
    # NaN, reversed and repeated times gave sample times (NaN, decreasing, repeated) without
    # a word, two times an empty turning grid, strings were parsed as numbers
    from topotrack.behavior import sample_times

    with pytest.raises(ValueError, match=match):
        sample_times(times, kind)


def test_behavior_functions_of_no_tracks_is_an_empty_batch():
    # was an IndexError (the shared grid was checked against positions[0])
    from topotrack.behavior import behavior_functions

    out = behavior_functions(np.zeros((0, 5, 2)), np.arange(5.0))
    assert {k: v.shape for k, v in out.items()} == {"speed": (0, 4), "acceleration": (0, 3),
                                                    "turning": (0, 3)}
    with pytest.raises(ValueError, match=r"^times must be strictly increasing, got 0.0 after "
                                         r"1.0 at index 1$"):
        behavior_functions(np.zeros((0, 2, 2)), [1.0, 0.0])
    with pytest.raises(ValueError, match=r"^positions must hold real numbers, got an array of "
                                         r"dtype <U32$"):
        behavior_functions(np.zeros((2, 5, 2)).astype(str), np.arange(5.0))


def test_a_constant_velocity_step_too_long_for_a_float_covariance_is_named():
    # ConstantVelocity().covariance(1e300) was an OverflowError from dt**3
    from topotrack.tracking.damped import DampedVelocity

    for model in (ConstantVelocity(), DampedVelocity(time_constant=1e200)):
        with pytest.raises(ValueError, match=r"^dt must be short enough for a finite process "
                                             r"noise covariance .*dt <= [\d.]+e\+102 s at "
                                             r"noise_intensity=(1.0|20.0)\), got 1e\+300$"):
            model.covariance(1e300)
    # as long as the covariance is a float it is computed, whatever the order of the product
    assert ConstantVelocity(noise_intensity=1e-300).covariance(1e150)[0, 0] == pytest.approx(
        1e150 / 3.0)
    with pytest.raises(ValueError, match=r"^noise_intensity must be a finite number > 0, got "
                                         r"str '2'$"):
        ConstantVelocity(noise_intensity="2")  # was read as 2.0


@pytest.mark.parametrize("tau", [1e120, 1e300, np.inf])
def test_a_very_long_time_constant_is_constant_velocity(tau):
    # 1e120 and 1e300 divided by zero (1/tau cubed underflows); inf was refused
    from topotrack.tracking.damped import DampedVelocity

    cv, damped = ConstantVelocity(noise_intensity=20.0), DampedVelocity(time_constant=tau)
    for dt in (0.0, 0.5, 7.0):
        np.testing.assert_array_equal(damped.transition(dt), cv.transition(dt))
        np.testing.assert_array_equal(damped.covariance(dt), cv.covariance(dt))


@pytest.mark.parametrize("tau", [1e-120, 1e-200, 1e-320])
def test_a_very_short_time_constant_is_its_own_limit(tau):
    # b**3 and b**2 of b = 1 / tau overflowed (an OverflowError), 1 / 1e-320 is inf (NaN)
    from topotrack.tracking.damped import DampedVelocity

    q, dt = 20.0, 0.5
    F, Q = (DampedVelocity(time_constant=tau, noise_intensity=q).transition(dt),
            DampedVelocity(time_constant=tau, noise_intensity=q).covariance(dt))
    # the velocity is forgotten within the step: x += tau v, v -> 0; Q -> q diag(tau^2 dt, tau/2)
    np.testing.assert_array_equal(F[2:, 2:], 0.0)
    assert F[0, 2] == pytest.approx(tau, rel=1e-12) and F[0, 0] == 1.0
    assert Q[2, 2] == pytest.approx(q * tau / 2, rel=1e-12)
    assert Q[0, 2] == pytest.approx(q * tau**2 / 2, rel=1e-12, abs=0.0) if tau > 1e-150 else \
        Q[0, 2] == 0.0
    assert Q[0, 0] == pytest.approx(q * tau**2 * (dt - 1.5 * tau), rel=1e-12, abs=0.0) \
        if tau > 1e-150 else Q[0, 0] == 0.0


def _plot_calls():
    from topotrack.features import BinnedDiagram
    from topotrack.plotting import association, persistence, tracking

    d = np.array([[0.0, 1.0], [0.2, 0.5]])
    return [
        (lambda: persistence.plot_diagram(np.zeros((3, 3))),
         r"^diagram must have shape \(k, 2\) \(birth, death\), got shape \(3, 3\)$"),
        (lambda: persistence.plot_diagram([[0.0, np.nan]]), r"^diagram must not contain NaN"),
        (lambda: persistence.plot_diagram([[1.0, 0.0]]), r"^diagram deaths must not be below "
                                                         r"births"),
        (lambda: persistence.plot_skewed(np.zeros((2, 4))), r"^diagram must have shape \(k, 2\)"),
        (lambda: persistence.plot_matching(d, d[:1], [[0, 5, 0.1]]),
         r"^matching\[:, 1\] must hold indices of b \(0 to 0\) or -1, got 5.0 in row 0$"),
        (lambda: persistence.plot_matching(d, d, [[0, 1]]),
         r"^matching must have shape \(K, 3\), rows \[i, j, d\], got shape \(1, 2\)$"),
        (lambda: persistence.plot_matched_diagrams(d, np.zeros(3), [[0, 0, 0.1]]),
         r"^b must have shape \(k, 2\)"),
        (lambda: association.plot_success_rates([]),
         r"^summary must be a list of at least 1 dict, got list \[\]$"),
        (lambda: association.plot_success_rates([{"tracker": "kinematic", "sigma_angle": 1e-4}]),
         r"^summary must be dicts with the keys .*, got summary\[0\] without 'success_rate'"),
        (lambda: association.plot_paired_difference([]),
         r"^paired must be a list of at least 1 dict, got list \[\]$"),
        (lambda: persistence.plot_partition(BinnedDiagram()),
         r"This BinnedDiagram instance is not fitted yet"),
        (lambda: persistence.plot_partition(None), r"^binner must be a fitted BinnedDiagram, "
                                                   r"got NoneType None$"),
        (lambda: tracking.plot_block_diagram([1, 2]),
         r"^mht must be a MultipleHypothesisTracker \(e.g. make_tracker\(\)\), got list \[1, 2\]$"),
    ]


@pytest.mark.parametrize("k", range(13))
def test_the_plot_helpers_refuse_what_they_cannot_draw(k):
    # wrong-shape diagrams were reshaped and drawn, NaN drawn as nothing, a matching with a
    # row out of range an IndexError; plot_success_rates([]) numpy's "zero-size array to
    # reduction operation", an unfitted binner or a list an AttributeError
    import matplotlib.pyplot as plt

    call, match = _plot_calls()[k]
    n_figures = len(plt.get_fignums())
    with pytest.raises(ValueError, match=match):
        call()
    assert len(plt.get_fignums()) == n_figures  # refused before a figure is made


def _quiet_calls(tmp_path):
    from topotrack.experiments.scenario import parse_tracker
    from topotrack.experiments.splits import held_out_splits
    from topotrack.reproduce import list_notebooks
    from topotrack.simulation.drivers import draw_driver_params, vtype_xml

    params = draw_driver_params(np.random.default_rng(0), [0])[0]
    return [
        # train_sizes=[6.7] trained on 6 samples
        (lambda: held_out_splits(np.repeat([0, 1], 10), train_sizes=[6.7], test_size=0.5),
         r"^train_sizes\[0\] must be an integer, got float 6.7$"),
        # a zero-second behavior window parsed as a tracker
        (lambda: parse_tracker("behavior-w0"),
         r"^tracker's window \(-w<seconds>\) must be > 0 s, got 'behavior-w0'$"),
        # a quote in the id ended the XML attribute: this one injected color="red"
        (lambda: vtype_xml('t0" color="red', params),
         r"^type_id must be a SUMO id of letters, digits and _ \. : - \(it is written into an "
         r"XML attribute\), got 't0\" color=\"red'$"),
        (lambda: vtype_xml("t0", {"speedFactor": 1.0}),
         r"^params must hold the driver parameter 'accel'"),
        # a missing (misspelt) folder looked like a folder without notebooks
        (lambda: list_notebooks(tmp_path / "nope"),
         r"^folder must be an existing folder, got '.*nope' \(no such folder\)$"),
    ]


@pytest.mark.parametrize("k", range(5))
def test_odd_inputs_that_were_quietly_taken_are_refused(k, tmp_path):
    call, match = _quiet_calls(tmp_path)[k]
    with pytest.raises(ValueError, match=match):
        call()


def test_the_valid_neighbours_of_the_odd_inputs_still_work(tmp_path):
    from topotrack.experiments.scenario import parse_tracker
    from topotrack.reproduce import list_notebooks

    assert parse_tracker("behavior-w0.5") == ("behavior", "persistence", 0.5)
    assert list_notebooks(tmp_path) == []


# ----------------------------------- what the extended fuzz reached (benchmarks/fuzz_api.py)


def _tiny():
    """Twelve short signals of two classes, their diagrams, splits and a fitted binner."""
    from topotrack.experiments.splits import held_out_splits
    from topotrack.features import BinnedDiagram
    from topotrack.persistence import sublevel_diagrams

    rng = np.random.default_rng(0)
    y = np.arange(12) % 2
    signals = 10.0 + np.cumsum(rng.normal(0, 1 + y[:, None], (12, 30)), axis=1)
    diagrams = sublevel_diagrams(signals, augmented=True)
    binner = BinnedDiagram(r_v=3, r_h=3).fit(diagrams)
    return NS(y=y, signals=signals, diagrams=diagrams, binner=binner,
              counts=np.asarray(binner.transform(diagrams)),
              splits=held_out_splits(y, train_sizes=[4], n_repeats=1, test_size=4))


def _reached_calls():
    from topotrack import distances
    from topotrack.experiments import claims, classifier_study, intersection_trial, statistics
    from topotrack.experiments.baselines import summary_statistics
    from topotrack.experiments.behavior_training import pair_evidence
    from topotrack.experiments.evaluation import evaluate
    from topotrack.experiments.learning_curves import BinnedFeatures, learning_curves
    from topotrack.models import PoissonNB, class_log_likelihood
    from topotrack.plotting import classifier_figures, persistence, tracking, windows
    from topotrack.reproduce import relative_paths, strip_outputs

    t = _tiny()
    rows = [{"sigma_angle": s, "tracker": k, "seed": i, "correct": bool(i % 2)}
            for s in (1e-4, 3e-4) for i in range(4) for k in ("kinematic", "behavior")]
    fitted = PoissonNB().fit(t.counts, t.y)
    return [
        # an object of the wrong kind: was an AttributeError deep inside
        (lambda: evaluate(BinnedFeatures({"f": t.diagrams}), {"poisson": PoissonNB()}, t.y,
                          None), r"^splits must be a HeldOutSplits \(from held_out_splits\), "
                                 r"got NoneType None$"),
        (lambda: learning_curves({"f": t.diagrams}, t.y[:3], t.splits),
         r"^y must hold a label for every sample the splits index \(at least 12\), got 3$"),
        (lambda: summary_statistics(None), r"^signals must be a dict with the keys \[\], got "
                                           r"NoneType None$"),
        (lambda: classifier_study.largest_size(3.0), r"^splits must be a HeldOutSplits"),
        (lambda: classifier_study.exact_condition(None, [0], name="x", label="x"),
         r"^data must be a dict with the keys \['positions', 'target', 'times'\], got NoneType"),
        (lambda: intersection_trial.stop_time(None), r"^trial must be an IntersectionTrial"),
        (lambda: pair_evidence(None), r"^models must be a BehaviorModels"),
        (lambda: persistence.plot_bin_image(np.zeros(9), None),
         r"^binner must be a fitted BinnedDiagram, got NoneType None$"),
        (lambda: classifier_figures.bin_means_figure(t.counts[:0], t.y, 0, t.binner,
                                                     names=["normal", "aggressive"]),
         r"^counts must hold at least 1 value, got shape \(0, 9\)$"),
        (lambda: tracking.plot_tracks(None, None, 0.0), r"^trial must be an IntersectionTrial"),
        (lambda: tracking.track_history(3.0), r"^node must be a track node"),
        (lambda: windows.plot_error_grid(None), r"^grid must be an ErrorGrid"),
        (lambda: strip_outputs(None), r"^nb must be a notebook"),
        (lambda: relative_paths(42), r"^text must be a str, got int 42$"),
        (lambda: claims.case_study_claims(None, sigma_angle=3e-4), r"^case must be a dict"),
        (lambda: claims.stability_claims({"noise": [0.1], "sup_norm": [0.1],
                                          "bottleneck": [0.1], "wasserstein": [0.1]},
                                         diagram=[[0.0, 1.0]], noisy_diagram=np.zeros((0, 2)),
                                         matching=[[0, 1, 0.5]]),
         r"^matching\[:, 1\] must hold -1 only \(noisy_diagram has no points, n_b = 0\)"),
        # errors of scikit-learn or NumPy that did not name the argument
        (lambda: fitted.predict(np.zeros((0, 9))), r"^X must be a 2-D array of bin counts"),
        (lambda: fitted.score(t.counts, t.y[:3]), r"^y must hold one label per row of X \(12\)"),
        (lambda: class_log_likelihood(None, t.counts), r"^model must be a fitted scikit-learn "
                                                       r"classifier"),
        (lambda: distances.check_matching([[0, 0, 1.0]], "1", 1),
         r"^n_a must be an integer >= 0"),
        # answers without an error: NaN evidence from no window after green
        (lambda: pair_evidence(__import__("topotrack.datasets", fromlist=["x"])
                               .load_behavior_models(), update_interval=0),
         r"^update_interval must be a finite number > 0, got 0$"),
        # records of the Monte Carlo statistics read with a key that is not one
        (lambda: statistics.summarize_trials(rows, outcome=42),
         r"^outcome must be a record key \(a non-empty str\), got int 42$"),
        (lambda: statistics.crossing_ratio(rows, treatment=""),
         r"^treatment must be a record key \(a non-empty str\), got str ''$"),
        (lambda: statistics.threshold_crossing(rows, threshold="0.5"),
         r"^threshold must be a finite number in \(0, 1\], got str '0.5'$"),
    ]


@pytest.mark.parametrize("k", range(24))
def test_what_the_extended_fuzz_reached_is_named(k):
    call, match = _reached_calls()[k]
    with pytest.raises(ValueError, match=match):
        call()


def test_a_flag_is_true_or_false_not_a_truthy_string():
    # verify="no" verified, tempered="no" tempered, progress="no" showed a bar: a str is truthy
    from topotrack.datasets import load_behavior_dataset, load_behavior_models
    from topotrack.experiments.stability import stability_curve

    model = load_behavior_models().get()
    for call, name in (
        (lambda: load_behavior_dataset(verify="no"), "verify"),
        (lambda: load_behavior_models(verify="no"), "verify"),
        (lambda: model.log_likelihood(np.zeros((1, model.n_samples)), tempered="no"),
         "tempered"),
    ):
        with pytest.raises(ValueError, match=rf"^{name} must be True or False, got str 'no'$"):
            call()
    # and a string is not a number: "1.0" was parsed
    with pytest.raises(ValueError, match=r"^values must hold real numbers, got an array of "
                                         r"dtype <U3$"):
        stability_curve(["1.0", "2.0", "1.5"], [0.1])


# ------------------------ the tracker: what the fuzz reached in topotrack.tracking (issue 26)


def _tracker_bits():
    from topotrack.tracking import CartesianSensor, RangeBearingSensor, Scan, crossing_truth

    sensor = AirborneEOSensor()
    scan = Scan(time=0.5, measurements=np.array([[np.pi, -0.6]]), origins=np.array([0]),
                volume=0.05)
    return NS(sensor=sensor, cartesian=CartesianSensor(), radar=RangeBearingSensor(), scan=scan,
              states=np.array([[10.0, -20.0, 5.0, 0.0], [-50.0, 30.0, 0.0, 2.0]]),
              mht=MultipleHypothesisTracker(sensor=sensor, motion=ConstantVelocity()),
              truth=crossing_truth(duration=4.0, dt=0.5), Scan=Scan)


def _tracker_boundary_calls():
    """The tracker's public boundary: each scan as it enters, and the sensors' times."""
    b = _tracker_bits()

    def scan(**fields):
        return b.Scan(**{"time": 0.5, "measurements": b.scan.measurements,
                         "origins": b.scan.origins, "volume": 0.05, **fields})

    return [
        # not a scan: an AttributeError inside step; a str time was parsed, a str or bool
        # measurement array cast to numbers (the bools became elevations of +1 rad)
        (lambda: b.mht.step(None), r"^scan must be a Scan \(time, measurements, volume\), got "
                                   r"NoneType None without time, measurements, volume$"),
        (lambda: b.mht.step(scan(time="0.5")), r"^scan.time must be a finite number, got "
                                               r"str '0.5'$"),
        (lambda: b.mht.step(scan(measurements=b.scan.measurements.astype(str))),
         r"^scan.measurements must hold real numbers, got an array of dtype <U"),
        (lambda: b.mht.step(scan(measurements=np.ones((1, 2), bool))),
         r"^scan.measurements must hold real numbers, got an array of dtype bool$"),
        (lambda: b.mht.run(None), r"^scans must be a sequence of Scan, got NoneType None$"),
        # the sensors' times: NaN was taken (the planar sensors ignored it, the EO sensor
        # returned NaN boxes and volumes and leaked NumPy's OverflowError from its clutter)
        (lambda: b.cartesian.measure(b.states, np.nan), r"^t must be a finite number, got nan$"),
        (lambda: b.radar.volume("0"), r"^t must be a finite number, got str '0'$"),
        (lambda: b.sensor.footprint_box(np.nan), r"^t must be a finite number, got nan$"),
        (lambda: b.sensor.volume(np.inf), r"^t must be a finite number, got inf$"),
        (lambda: b.sensor.sample_clutter(np.nan, np.random.default_rng(0)),
         r"^t must be a finite number, got nan$"),
        (lambda: b.sensor.measure_points(np.array([[np.nan, 0.0]]), 0.0),
         r"^xy must hold finite numbers, got nan at index \(0, 0\)$"),
        # an AttributeError and a TypeError from inside
        (lambda: b.sensor.sample_clutter(0.0, None), r"^rng must be a numpy.random.Generator"),
        (lambda: b.sensor.back_project(b.sensor.measure(b.states, 0.0), 0.0, iterations=2.5),
         r"^iterations must be an integer >= 1, got float 2.5$"),
    ]


@pytest.mark.parametrize("k", range(13))
def test_the_tracker_checks_each_scan_and_time_where_it_enters(k):
    call, match = _tracker_boundary_calls()[k]
    with pytest.raises(ValueError, match=match):
        call()


def _tracker_constructor_calls():
    """Parts that were built and broke later, or took a number and dropped it."""
    from topotrack.tracking import (
        CartesianSensor,
        MultiRateTerm,
        RangeBearingSensor,
        StoppedMode,
        TrackManagement,
        TypeTerm,
        build_tracker,
    )
    from topotrack.tracking.contracts import MotionModel, check_part

    sensor = AirborneEOSensor()
    return [
        # a scene the sensor cannot see: every scan's volume was 0 (refused by the tracker
        # only at its first scan), or every measurement looked up
        (lambda: AirborneEOSensor(orbit_radius=1e300),
         r"^orbit_radius, altitude, center and footprint_half_width must give a footprint of "
         r"nonzero angular size .* a volume of 0.0 rad\^2$"),
        (lambda: AirborneEOSensor(terrain=PlanarTerrain(height0=5000.0)),
         r"^terrain must lie below the platform's altitude \(3000 m\) over the footprint"),
        (lambda: RangeBearingSensor(position=(1e300, 0.0)),
         r"^position, center and footprint_half_width must give a bearing-range box of "
         r"nonzero size"),
        # volume() was Python's OverflowError; the noise covariance overflowed in the filter
        (lambda: CartesianSensor(footprint_half_width=1e300),
         r"^footprint_half_width must give a footprint whose area \(2 w\)\^2 is a finite "
         r"number > 0"),
        (lambda: RangeBearingSensor(sigma_range=1e300),
         r"^sigma_range must have a finite square"),
        # a ZeroDivisionError in the compiled births at the first scan (the behavior
        # training's: an OverflowError); an OverflowError when the filter asked the stopped
        # mode for its mean P_D
        (lambda: TrackManagement(initial_speed_sigma=1e300),
         r"^initial_speed_sigma must be a finite number in \[1e-150, 1e\+150\], got 1e\+300$"),
        (lambda: __import__("topotrack.experiments.behavior_training", fromlist=["x"])
         .training_filter(np.zeros((2, 4, 2)), np.full((2, 4), 10.0), sensor, ConstantVelocity(),
                          np.random.default_rng(0), initial_speed_sigma=1e300),
         r"^initial_speed_sigma must be a finite number in \[1e-150, 1e\+150\], got 1e\+300$"),
        (lambda: StoppedMode(speed_sigma=1e300), r"^speed_sigma must have a finite square"),
        # build_tracker dropped update_interval without a behavior model (NaN included)
        (lambda: build_tracker(sensor, update_interval=np.nan),
         r"^update_interval must be a finite number > 0, got nan$"),
        (lambda: build_tracker(sensor, update_interval=2.0),
         r"^update_interval must not be given without a behavior model"),
        (lambda: build_tracker(sensor, terms=None),
         r"^terms must be a sequence of ScoreTerm, got NoneType None$"),
        # a str confusion matrix was parsed, an empty one divided by zero, a bool was a number
        (lambda: TypeTerm(confusion=np.array([["0.9", "0.1"], ["0.2", "0.8"]])),
         r"^confusion must hold real numbers, got an array of dtype <U3$"),
        (lambda: TypeTerm(confusion=np.zeros((0, 2))),
         r"^confusion must be a 2-D array of probability rows"),
        (lambda: MultiRateTerm(update_interval=True, window=10.0),
         r"^update_interval must be a finite number > 0, got bool True$"),
        # the contract check: an AttributeError, and a name that was not one
        (lambda: check_part(ConstantVelocity(), None, "motion"),
         r"^protocol must be a contract \(a typing.Protocol class such as MotionModel\)"),
        (lambda: check_part(ConstantVelocity(), MotionModel, 42),
         r"^name must be the parameter's name \(a non-empty str\), got int 42$"),
        (lambda: TrackManagement().birth_log_ratio(0),
         r"^clutter_rate must be a finite number > 0, got 0$"),
    ]


@pytest.mark.parametrize("k", range(17))
def test_the_tracker_parts_refuse_what_would_break_them_later(k):
    call, match = _tracker_constructor_calls()[k]
    with pytest.raises(ValueError, match=match):
        call()


def test_a_tracker_on_an_extreme_detection_speed_scale_has_its_limit():
    # v_ref = 1e300 was an OverflowError in expected() and NaN hypothesis probabilities in
    # the compiled pass; the limit is P_D = p_min at every speed (p_max as v_ref -> 0)
    from topotrack.tracking import build_tracker, crossing_truth, simulate_scans

    big, small = SpeedDetectionModel(v_ref=1e300), SpeedDetectionModel(v_ref=1e-300)
    assert big.expected([3.0, 4.0], np.eye(2)) == big.p_min == big.pd(30.0)
    assert small.expected([3.0, 4.0], np.eye(2)) == small.p_max == small.pd(1.0)
    assert small.expected([0.0, 0.0], np.zeros((2, 2))) == small.p_min  # surely standing
    # just outside the closed form's range, the other form agrees with it just inside
    mu, S = np.array([1e150, -2e150]), np.diag([1e299, 4e299])
    inside, outside = SpeedDetectionModel(v_ref=1e150), SpeedDetectionModel(v_ref=1.01e150)
    assert outside.expected(mu, S) == pytest.approx(inside.expected(mu, S), rel=0.005)
    assert inside.p_min < inside.expected(mu, S) < inside.p_max
    truth = crossing_truth(duration=4.0, dt=0.5, offset=30.0)
    sensor = AirborneEOSensor(detection=big, clutter_rate=1.0)
    results = build_tracker(sensor).run(simulate_scans(times=truth.times,
                                                       positions=truth.positions,
                                                       sensor=sensor, seed=0))
    assert all(np.isfinite(p) for r in results for p, _ in r.hypotheses)


def _tracker_reader_calls():
    """What reads the tracker's output: verdicts, metrics, the smoother, the SRIF, Murty."""
    from topotrack.tracking import crossing_truth, metrics, simulate_scans, srif, stop_and_go_truth
    from topotrack.tracking.behavior_term import track_speeds, window_speeds
    from topotrack.tracking.hypotheses import NodeBlock, TrackNode
    from topotrack.tracking.murty import k_best_assignments
    from topotrack.tracking.smoother import smooth

    scans = [NS(time=0.0, origins=np.array([0]))]
    truth = crossing_truth(duration=4.0, dt=0.5)
    node = TrackNode(track_id=0, time=0.0, info=from_moments(np.zeros(4), np.eye(4)),
                     mean=np.zeros(4))
    return [
        # TypeErrors and an AttributeError from inside; n_vehicles=1e300 ran for ever
        (lambda: metrics.history_verdict([], scans, t_before=0.0, t_after=0.0, n_vehicles=2.5),
         r"^n_vehicles must be an integer >= 1, got float 2.5$"),
        (lambda: metrics.HistoryJudge(scans, t_before=0.0, t_after=0.0, n_vehicles=1e300),
         r"^n_vehicles must be an integer >= 1, got float 1e\+300$"),
        (lambda: metrics.HistoryJudge(scans, t_before="0", t_after=0.0),
         r"^t_before must be a finite number, got str '0'$"),
        (lambda: metrics.track_history(3.0), r"^node must be a track node \(a TrackNode"),
        # str truth was parsed; a str distance leaked NumPy's isfinite; "no" was truthy
        (lambda: metrics.clear_mot_matches(np.zeros((1, 1, 2)).astype(str), [{}],
                                           max_distance=1.0),
         r"^truth must hold real numbers, got an array of dtype <U"),
        (lambda: metrics.idf1(np.zeros((1, 1, 2)), [{}], max_distance="1"),
         r"^max_distance must be a finite number > 0, got str '1'$"),
        (lambda: metrics.track_frames([], confirmed_only="no"),
         r"^confirmed_only must be True or False, got str 'no'$"),
        (lambda: evaluate_tracking(truth_times=[0.0, 1.0], truth_positions=np.zeros((1, 2, 2)),
                                   results=None),
         r"^results must be a sequence of ScanResult, got NoneType None$"),
        # a NaN track state was scored as a track matching nothing (IDF1 0, RMSE NaN)
        (lambda: evaluate_tracking(
            truth_times=[0.0, 1.0], truth_positions=np.zeros((1, 2, 2)),
            results=[NS(time=0.0, tracks=[NS(track_id=1, state=np.full(4, np.nan),
                                             confirmed=True)])]),
         r"^results' track states must hold finite numbers, got nan at index \(0, 0\)$"),
        # str arrays were parsed as numbers
        (lambda: smooth([0.0, 1.0], np.zeros((2, 4)).astype(str), np.stack([np.eye(4)] * 2),
                        ConstantVelocity()), r"^means must hold real numbers"),
        (lambda: k_best_assignments(np.array([["1", "2"]]), 1),
         r"^cost must hold real numbers, got an array of dtype <U1$"),
        (lambda: track_speeds(np.zeros((2, 4)).astype(str)), r"^states must hold real numbers"),
        (lambda: simulate_scans(times=truth.times.astype(str), positions=truth.positions,
                                sensor=AirborneEOSensor(), seed=0),
         r"^times must hold real numbers, got an array of dtype <U"),
        # TypeErrors and AttributeErrors from inside
        (lambda: update_nonlinear(STATE, None, lambda x: np.eye(2), [0.0, 0.0], np.eye(2)),
         r"^measurement_function must be a function \(callable\), got NoneType None$"),
        (lambda: srif.stacked_covariances(None),
         r"^states must be a list of InformationState, got NoneType None$"),
        (lambda: NodeBlock.single(3.0, np.zeros(4)), r"^info must be an InformationState"),
        (lambda: node.history("1"), r"^window must be a number >= 0, got str '1'$"),
        (lambda: window_speeds(np.arange(21.0)[::-1] * 0.5, np.zeros((21, 4)), window=10.0,
                               n_samples=21),
         r"^times must be strictly increasing, got 9.5 after 10.0 at index 1$"),
        # NumPy's "Maximum allowed size exceeded", and a truth of one sample
        (lambda: crossing_truth(duration=1e300),
         r"^duration must give at most MAX_SAMPLES = 1e\+07 samples at dt = 0.1 s"),
        (lambda: crossing_truth(duration=4.0, dt=10.0),
         r"^dt must be at most the duration \(4 s: at least two samples\), got 10.0$"),
        (lambda: stop_and_go_truth(stop=1e300),
         r"^speeds, stop, decel and approach must give at most MAX_SAMPLES"),
        (lambda: simulate_scans(times=truth.times, positions=truth.positions,
                                sensor=AirborneEOSensor(frame_rate=1e300), seed=0),
         r"^sensor.frame_rate and times must give at most MAX_FRAMES = 1e\+07 frames"),
        # named the argument compared with, not the one that was wrong
        (lambda: collapse(np.zeros(0), np.zeros((3, 4)), np.zeros((3, 4, 4)), np.zeros((3, 4)),
                          np.zeros((3, 4, 4))),
         r"^mean_a must have one row per weight \(0\), got shape \(3, 4\)$"),
    ]


@pytest.mark.parametrize("k", range(23))
def test_what_reads_the_tracker_names_a_bad_argument(k):
    call, match = _tracker_reader_calls()[k]
    with pytest.raises(ValueError, match=match):
        call()


def test_a_scene_without_vehicles_is_scans_of_clutter():
    # was NumPy's "need at least one array to stack"
    from topotrack.tracking import crossing_truth, simulate_scans

    truth = crossing_truth(duration=4.0, dt=0.5)
    scans = simulate_scans(times=truth.times, positions=truth.positions[:0],
                           sensor=AirborneEOSensor(clutter_rate=3.0), seed=0)
    assert len(scans) == 21 and all((s.origins == -1).all() for s in scans)
    assert sum(len(s.measurements) for s in scans) > 0


def test_tracker_components_names_any_tracker_and_refuses_what_is_none():
    # None was an AttributeError; a tracker on another sensor than the EO one too (it read
    # sigma_angle, p_min and v_ref off every sensor)
    from topotrack.experiments.scenario import tracker_components
    from topotrack.tracking import CartesianSensor, build_tracker

    with pytest.raises(ValueError, match=r"^mht must be a MultipleHypothesisTracker \(from "
                                         r"make_tracker or build_tracker\), got NoneType None$"):
        tracker_components(None)
    parts = dict(tracker_components(build_tracker(CartesianSensor())))
    assert parts["sensor"].startswith("CartesianSensor(covariance=")
    assert parts["detection"] == "ConstantDetection(probability=0.9)"


# --------------- the fuzz's fifth pass (issue 26): the last names it reaches, what it found


def _trial_and_run():
    """A stand-in intersection trial (two cars, three samples) and a tracker's run on it."""
    fields = dict.fromkeys(("speeds", "behavior", "behavior_names", "driver_params", "lanes",
                            "turns", "roads"))
    trial = NS(times=np.arange(3.0), positions=np.zeros((2, 3, 3)), t_intersection=1.0,
               **fields)
    return trial, NS(tracker="kinematic", results=[NS(time=0.0)], best_tracks=[[]])


def _fifth_pass_calls(tmp_path):
    import matplotlib.pyplot as plt

    from topotrack.distances import check_matching
    from topotrack.experiments.learning_curves import behavior_diagrams
    from topotrack.experiments.scenario import parse_tracker
    from topotrack.plotting import (
        association,
        classifier_figures,
        classifiers,
        interactive,
        persistence,
        tracking,
    )
    from topotrack.reproduce import nan_in_outputs, shown_figures

    t = _tiny()
    trial, run = _trial_and_run()
    rows = [{"v_ref": 1.0, "tracker": "kinematic", "success_rate": 0.8, "success_low": 0.6,
             "success_high": 0.9}]
    curves = [{"features": "speed", "model": "poisson", "bin": 0, "count": 3,
               "mean_predicted": 0.1, "fraction_positive": 0.0}]
    not_json = tmp_path / "notes.ipynb"
    not_json.write_text("not a notebook")
    return [
        # names the fuzz could not reach before: an AttributeError, a TypeError or NumPy's and
        # matplotlib's errors from inside, or a NaN box
        (lambda: association.sweeps_figure([], sigma_urad=300, n_trials=2),
         r"^panels must be a non-empty list of \(what, x, xlabel, summary\) tuples, got an "
         r"empty list$"),
        (lambda: association.sweeps_figure(None, sigma_urad=300, n_trials=2),
         r"^panels must be a non-empty list .*, got NoneType None$"),
        (lambda: association.sweeps_figure([("a", "v_ref", "v", rows)], sigma_urad="300",
                                           n_trials=2),
         r"^sigma_urad must be a finite number >= 0, got str '300'$"),
        (lambda: interactive.png_bytes(None), r"^fig must be a matplotlib Figure, got NoneType$"),
        (lambda: persistence.noise_figure(np.arange(3.0), np.zeros(3), None),
         r"^copy must be a NoisyCopy \(from topotrack.experiments.stability.noisy_copy\), got "
         r"NoneType$"),
        (lambda: tracking.case_figure(None, {"a": run}, 0.0),
         r"^trial must be an IntersectionTrial"),
        (lambda: tracking.case_figure(trial, None, 0.0),
         r"^runs must be a non-empty mapping of column title to TrialRun, got NoneType$"),
        (lambda: tracking.case_figure(trial, {"a": run}, 0.0, figsize=(np.nan, 9.0)),
         r"^figsize must hold finite numbers, got nan at index 0$"),
        (lambda: tracking.zoom_box(3.0), r"^trial must be an IntersectionTrial"),
        (lambda: tracking.zoom_box(trial, margin=np.nan),
         r"^margin must be a finite number >= 0, got nan$"),
        (lambda: tracking.zoom_box(trial, before="25"),
         r"^before must be a finite number >= 0, got str '25'$"),
        (lambda: shown_figures(42), r"^path must be a file path \(str or os.PathLike\), got 42$"),
        (lambda: shown_figures(not_json),
         r"^path must be a notebook \(a .ipynb JSON file with cells\), got '.*notes.ipynb' "
         r"\(JSONDecodeError"),
        (lambda: nan_in_outputs(None), r"^outputs must be a list of dicts, got NoneType None$"),
        # NumPy's and matplotlib's errors that did not name the argument
        (lambda: classifier_figures.calibration_figure(curves, width=np.nan),
         r"^width must be a finite number > 0, got nan$"),
        (lambda: classifier_figures.calibration_figure(curves, width=0),
         r"^width must be a finite number > 0, got 0$"),
        (lambda: tracking.plot_tracks(trial, run, 0.0, aspect=""),
         r"^aspect must be 'equal' or 'auto', got str ''$"),
        # a TypeError from inside, or a message naming another argument or reading oddly
        (lambda: classifier_figures.calibration_figure(curves, width="7"),
         r"^width must be a finite number > 0, got str '7'$"),
        (lambda: classifiers.plot_reliability(curves, "speed", fontsize="8", ax=plt.figure()
                                              .add_subplot()),
         r"^fontsize must be a finite number > 1, got str '8'$"),
        (lambda: check_matching([[0, -1, 0.5]], 0, 0),
         r"^matching\[:, 0\] must hold -1 only \(a has no points, n_a = 0\), got 0.0 in row 0$"),
        (lambda: behavior_diagrams(np.zeros((2, 5, 2)), np.zeros(0)),
         r"^times must have one entry per sample of positions \(5\), got shape \(0,\)$"),
        (lambda: classifier_figures.profiles_figure(np.arange(30.0), t.signals[:0], t.y,
                                                    names=["normal", "aggressive"]),
         r"^signals must hold at least 1 value, got shape \(0, 30\)$"),
        (lambda: classifier_figures.class_parameters_figure(np.ones((2, 9)), t.binner, names=[],
                                                            label="rate"),
         r"^names must be the class names by label \(data.target_names: at least one\), got "
         r"\[\]$"),
        (lambda: parse_tracker(tracker=""), r"^tracker must be 'kinematic' or 'behavior"),
        (lambda: parse_tracker(tracker=42), r"^tracker must be 'kinematic' or .* got 42$"),
    ]


@pytest.mark.parametrize("k", range(25))
def test_what_the_fuzz_reached_last_is_named(k, tmp_path):
    import matplotlib.pyplot as plt

    call, match = _fifth_pass_calls(tmp_path)[k]
    try:
        with pytest.raises(ValueError, match=match):
            call()
    finally:
        plt.close("all")


def test_the_valid_neighbours_of_the_fifth_pass_still_work(tmp_path):
    import matplotlib.pyplot as plt

    from topotrack.plotting import interactive, tracking
    from topotrack.reproduce import nan_in_outputs

    trial, _ = _trial_and_run()
    assert tracking.zoom_box(trial, before=0, after=0, margin=0) == ((0.0, 0.0), (0.0, 0.0))
    assert interactive.png_bytes(plt.figure(figsize=(1, 1)))[:4] == b"\x89PNG"
    assert nan_in_outputs([]) == []
    plt.close("all")


def test_an_essential_point_is_valid_and_its_distances_are_infinite_not_nan():
    # what the fuzz counted as "nan": inf in the last death (an essential point) is valid,
    # its distance to a diagram without one +inf as documented, never NaN; an inf birth is
    # refused (a NaN would come of it)
    from topotrack.distances import bottleneck, wasserstein
    from topotrack.features import check_diagram, skew, unskew

    a = np.array([[0.0, 1.0], [0.2, 0.5], [0.1, np.inf]])
    b = a[:2] + 0.05
    d, matching = bottleneck(a, b, matching=True)
    assert d == np.inf and matching[-1].tolist() == [2.0, -1.0, np.inf]
    assert wasserstein(a, b) == np.inf and wasserstein(b, a) == np.inf
    assert bottleneck(a, a) == 0.0 and wasserstein(a, a) == 0.0
    assert skew(a)[-1].tolist() == [0.1, np.inf] and unskew(skew(a))[-1].tolist() == [0.1, np.inf]
    for bad in ([[np.inf, np.inf]], [[np.inf, 1.0]]):
        with pytest.raises(ValueError, match=r"^diagram births must be finite"):
            check_diagram(bad)
        with pytest.raises(ValueError, match=r"^a must not have birth \+inf"):
            bottleneck(bad, b)


# --------------------- the Stone Soup bridge, peers, scenario and figures (the fifth pass)


def _stonesoup_calls():
    import datetime

    from stonesoup.models.measurement.linear import LinearGaussian

    from topotrack.experiments.stonesoup_peers import PeerSettings, measurement_of, run_peer
    from topotrack.experiments.stonesoup_scenario import scenario_detections, scenario_trial
    from topotrack.plotting.stonesoup import plot_scenario_scores, plot_scenario_tracks
    from topotrack.tracking import CartesianSensor
    from topotrack.tracking import stonesoup as bridge

    model = LinearGaussian(ndim_state=4, mapping=(0, 2), noise_covar=np.eye(2))
    eb = bridge.ElevationBearingSensor(platform_times=[0.0, 10.0],
                                       platform_positions=[[4000, 0, 3000], [0, 4000, 3000]],
                                       covariance=np.eye(2) * 1e-8)
    settings = PeerSettings(kind="GNN", motion_noise=3.0, prob_detect=0.9)
    run = NS(nodes=[], verdict=None)
    t0 = datetime.datetime(2026, 1, 1)
    return [
        # an AttributeError, a TypeError or an IndexError from inside
        (lambda: bridge.sensor_from_stonesoup(None, clutter_rate=1.0),
         r"^model must be a Stone Soup measurement model .* got NoneType$"),
        (lambda: bridge.sensor_from_stonesoup(model, clutter_rate=1.0,
                                              position_mapping=[0.0, 2.0]),
         r"^position_mapping must hold integers, got an array of dtype float64$"),
        (lambda: bridge.clutter_of(None), r"^simulator must be a Stone Soup "
                                          r"SimpleDetectionSimulator"),
        (lambda: bridge.scans_from_detections(None, clutter_rate=1.0, clutter_volume=1.0),
         r"^detections must be an iterable of \(timestamp, set of Detection\), got NoneType"),
        (lambda: bridge.detections_from_scans(None, CartesianSensor()),
         r"^scans must be a sequence of Scan, got NoneType None$"),
        (lambda: bridge.nodes_from_tracks(None, None), r"^tracks must be a set of Stone Soup "
                                                       r"Track, got NoneType None$"),
        (lambda: bridge.nodes_from_tracks(set(), 3.0),
         r"^converted must be a ConvertedScans \(from scans_from_detections\), got float$"),
        (lambda: bridge.stonesoup_metrics(set(), set(), velocity_mapping=[1.5, 3.0]),
         r"^velocity_mapping must hold integers"),
        (lambda: bridge.stonesoup_metrics(None, set()), r"^tracks must be a set of Stone Soup"),
        (lambda: bridge.tracks_from_results(None), r"^results must be a sequence of ScanResult"),
        (lambda: bridge.tracks_from_nodes([], converted=3.0),
         r"^converted must be a ConvertedScans"),
        (lambda: bridge.truth_positions([], [0.0], start=None),
         r"^start must be a datetime.datetime \(the time that is 0 s\), got NoneType None$"),
        (lambda: bridge.truth_positions([], [0.0], start=t0, position_mapping=(0, 0)),
         r"^position_mapping must be two distinct state indices \(x, y\), got \[0, 0\]$"),
        (lambda: eb.sample_clutter(0.0, None), r"^rng must be a numpy.random.Generator"),
        (lambda: measurement_of(None, CartesianSensor()),
         r"^detection must be a Stone Soup Detection, got NoneType$"),
        (lambda: run_peer(None, None, settings),
         r"^scans must be a list of Scan or a ConvertedScans, got NoneType$"),
        (lambda: plot_scenario_tracks(None, np.zeros((2, 3, 2))),
         r"^runs must be a non-empty mapping of tracker name to ScenarioRun, got NoneType$"),
        (lambda: plot_scenario_tracks({"a": run}, np.zeros((0, 3, 2))),
         r"^truth_xy must have shape \(n >= 2, K >= 1, 2\)"),
        (lambda: plot_scenario_tracks({"a": run}, np.zeros((2, 3, 2)), labels=[]),
         r"^labels must name each of the 2 vehicles, got \[\]$"),
        (lambda: plot_scenario_scores(None), r"^records must be a list of at least 1 dict"),
        # a message naming another argument ("probability", "model")
        (lambda: bridge.sensor_from_stonesoup(model, clutter_rate=1.0, detection_probability=0),
         r"^detection_probability must be a finite number in \(0, 1\), got 0$"),
        (lambda: bridge.sensor_from_stonesoup(model, clutter_rate=1.0, position_mapping=(2, 0)),
         r"^model.mapping must be \(2, 0\) \(the state's x, y in that order: position_mapping\)"),
        # NumPy's errors, a NaN result, a hang: refused before anything runs
        (lambda: plot_scenario_tracks({"a": run}, np.zeros((2, 3, 2)), radius=0),
         r"^radius must be a finite number > 0, got 0$"),
        (lambda: bridge.stonesoup_metrics(set(), set(), ospa_order=1e300),
         r"^ospa_order must keep ospa_cutoff \*\* ospa_order finite \(ospa_cutoff = 10.0\), "
         r"got 1e\+300$"),
        (lambda: bridge.stonesoup_state([np.nan, 0.0, 0.0, 0.0]),
         r"^mean must hold finite numbers, got nan at index 0$"),
        (lambda: bridge.stonesoup_state([]), r"^mean must hold at least 4 values, got shape "
                                             r"\(0,\)$"),
        (lambda: scenario_detections(0, sigma=1e300),
         r"^sigma must have a finite square \(sigma\*\*2 is the noise variance\), got 1e\+300$"),
        (lambda: scenario_detections(0, clutter_rate=1e300),
         r"^clutter_rate must be a finite number in \[0, 100000\], got 1e\+300$"),
        (lambda: PeerSettings(kind="GNN", motion_noise=1e300, prob_detect=0.9),
         r"^motion_noise must be a finite number in \(0, 1e\+12\], got 1e\+300$"),
        (lambda: scenario_trial(0, trackers=None),
         r"^trackers must be a non-empty sequence of names from \('topotrack MHT'"),
        (lambda: scenario_trial(0, motion_noise=1e300),
         r"^motion_noise must be a finite number in \(0, 1e\+12\], got 1e\+300$"),
    ]


@pytest.mark.parametrize("k", range(31))
def test_the_stone_soup_bridge_names_a_bad_argument(k):
    pytest.importorskip("stonesoup")
    import matplotlib.pyplot as plt

    call, match = _stonesoup_calls()[k]
    try:
        with pytest.raises(ValueError, match=match):
            call()
    finally:
        plt.close("all")


def test_a_truth_path_with_a_gap_has_finite_velocities():
    # a NaN position (the truth absent) gave its neighbours NaN velocities (central
    # differences through it): the differences are now over the times present
    pytest.importorskip("stonesoup")
    from topotrack.tracking import stonesoup as bridge

    t = np.arange(5.0)
    p = np.column_stack([10.0 * t, 0.0 * t])[None].copy()
    p[0, 2] = np.nan
    (path,) = bridge.paths_from_truth(t, p)
    vectors = np.array([s.state_vector.ravel() for s in path.states])
    assert len(path.states) == 4 and np.isfinite(vectors).all()
    np.testing.assert_allclose(vectors[:, 1], 10.0, rtol=1e-12)  # vx: 10 m/s throughout


def test_a_plot_flag_is_true_or_false_not_a_truthy_string(tmp_path):
    # log_x="no" drew a log axis, legend="no" a legend, counts="no" the counts, show="no" the
    # slider: a str is truthy (the fifth pass found them among the accepted values)
    import matplotlib.pyplot as plt

    from topotrack.plotting import (
        association,
        classifiers,
        interactive,
        persistence,
        tracking,
        windows,
    )
    from topotrack.simulation.run import generate_behavior_dataset
    from topotrack.tracking.stonesoup import tracks_from_nodes

    pytest.importorskip("stonesoup")
    t = _tiny()
    trial, run = _trial_and_run()
    rows = [{"sigma_angle": 1e-4, "tracker": "kinematic", "success_rate": 0.8,
             "success_low": 0.6, "success_high": 0.9}]
    calls = [
        (lambda: association.plot_success_rates(rows, log_x="no"), "log_x"),
        (lambda: association.plot_paired_difference([], annotate="no"), "annotate"),
        (lambda: classifiers.plot_baselines([], [], humanize="no"), "humanize"),
        (lambda: persistence.plot_partition(t.binner, counts="no"), "counts"),
        (lambda: persistence.plot_bin_image(np.zeros(9), t.binner, log_scale="no"),
         "log_scale"),
        (lambda: tracking.plot_p_speeder(trial, run, 0.0, legend="no"), "legend"),
        (lambda: tracking.plot_tracks(trial, run, 0.0, legend="no"), "legend"),
        (lambda: windows.plot_error_curve([], log_x="no"), "log_x"),
        (lambda: interactive.slider_figure(lambda v: plt.figure(), [1.0], value=1.0,
                                           show="no"), "show"),
        (lambda: generate_behavior_dataset(n_paths=4, n_samples=5, progress="no"), "progress"),
        (lambda: tracks_from_nodes([], confirmed_only="no"), "confirmed_only"),
    ]
    try:
        for call, name in calls:
            with pytest.raises(ValueError, match=rf"^{name} must be True or False, got str "
                                                 r"'no'$"):
                call()
    finally:
        plt.close("all")


def test_the_observation_time_study_names_each_bad_argument():
    """Found by the fuzz once notebook 07's names were public: a nested sigma_angles leaked a
    TypeError from float(), a float seed SeedSequence's, the figure read trackers=[] as an
    empty summary and took any n_trials or evidence; the oracle's label of a float and the
    Stone Soup track order of None were AttributeErrors."""
    import matplotlib.pyplot as plt

    from topotrack.datasets import load_behavior_models
    from topotrack.experiments import observation_time as obs
    from topotrack.experiments.oracle import OracleBehaviorTerm
    from topotrack.experiments.scenario import default_motion
    from topotrack.plotting.association import observation_figure
    from topotrack.tracking import Scan
    from topotrack.tracking.stonesoup import track_order

    rows = [{"lead_time": lead, "sigma_angle": 5.5e-4, "tracker": t, "seed": s,
             "correct": (s + len(t)) % 3 > 0, "observed_time": lead, "verdict": "right",
             "p_right": 1.0}
            for lead in (25.0, 60.0) for s in range(4) for t in ("kinematic", "behavior",
                                                                  "oracle")]
    summary = obs.observation_summary(rows)
    cases = [
        (lambda: obs.observation_evidence([25.0], [[5.5e-4]]), r"^sigma_angles must .*1"),
        (lambda: obs.observation_evidence([-25.0], [5.5e-4]), r"^lead_times must be positive"),
        (lambda: obs.observation_evidence([25.0], [5.5e-4], n_scenarios=0), r"^n_scenarios"),
        (lambda: obs.observation_sweep([25.0], ["a"]), r"^sigma_angles"),
        (lambda: obs.first_sufficient_lead(rows, sigma_angle=5.5e-4, seed=2.5), r"^seed"),
        (lambda: observation_figure(summary, n_trials=4, trackers=[]), r"^trackers"),
        (lambda: observation_figure(summary, n_trials=0), r"^n_trials"),
        (lambda: observation_figure(summary, n_trials=4, evidence="no"), r"^evidence"),
        (lambda: observation_figure(summary, n_trials=4, trackers=["kinematic", "behavior-w5"]),
         r"^summary .*behavior-w5_rate"),
        (lambda: track_order(None), r"^track must be a Stone Soup Track"),
    ]
    try:
        for call, pattern in cases:
            with pytest.raises(ValueError, match=pattern):
                call()
    finally:
        plt.close("all")
    scans = [Scan(time=0.0, measurements=np.zeros((1, 2)), origins=np.array([0]), volume=1.0)]
    term = OracleBehaviorTerm(scans=scans, behavior=[0, 1], t_switch=5.0,
                              model=load_behavior_models().get(), filter_motion=default_motion())
    with pytest.raises(ValueError, match=r"^node must be a track node"):
        term.label(3.0)
