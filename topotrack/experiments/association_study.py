"""The paper's Monte Carlo study (fig26) and sweeps beyond it: association through the intersection.

"For each measurement uncertainty, 100 trials were performed and statistical error bars are
shown" (paper, "Tracker Numerical Examples"). :func:`noise_sweep` is that study: the paired
intersection trial
(:func:`~topotrack.experiments.intersection_trial.run_intersection_trial`) at each angular
noise level for ``n_trials`` seeds, by the sweep engine
(:func:`~topotrack.experiments.sweep.monte_carlo`). :func:`clutter_sweep` and
:func:`detection_sweep` vary the clutter density and the detection curve at one noise level.
The tables go to :mod:`topotrack.experiments.statistics`.

The path of one parameter: ``python -m topotrack montecarlo --levels 300`` ->
:func:`noise_sweep` (``levels`` in radians) -> ``monte_carlo(run_intersection_trial,
grid={"sigma_angle": levels})`` -> ``run_intersection_trial(seed, sigma_angle=...)`` ->
:func:`~topotrack.experiments.intersection_trial.simulate_trial` ->
:func:`~topotrack.experiments.scenario.make_sensor` ``(sigma_angle=...)``.
"""

from __future__ import annotations

from topotrack._validation import check_array, check_positive
from topotrack.experiments.intersection_trial import check_trackers, run_intersection_trial
from topotrack.experiments.sweep import monte_carlo
from topotrack.tracking import SpeedDetectionModel

__all__ = [
    "PAPER_LEVELS",
    "clutter_sweep",
    "detection_sweep",
    "detection_trial",
    "noise_sweep",
]

PAPER_LEVELS = (50e-6, 75e-6, 110e-6, 170e-6, 250e-6, 370e-6, 550e-6, 800e-6)
"""The study's angular noise levels (radians): 50 to 800 microradians, about evenly in log."""


def detection_trial(seed, *, v_ref, p_min=0.02, p_max=0.95, **kwargs):
    """The intersection trial with the detection curve set by plain numbers (for sweeps).

    Runs ``run_intersection_trial(seed, detection=SpeedDetectionModel(p_max=p_max,
    p_min=p_min, v_ref=v_ref), **kwargs)``: detection probability

    .. math::

        P_D(v) = P_{\\min} + (P_{\\max} - P_{\\min})\\left(1 - e^{-v^2/v_0^2}\\right)

    with :math:`v_0` = ``v_ref`` (m/s), :math:`P_{\\min}` = ``p_min``,
    :math:`P_{\\max}` = ``p_max``. The larger :math:`v_0`, the faster detection
    fails as the vehicles slow for the light (the paper: "sensor detection
    degrades as vehicles slow and stop"; it gives no curve). Each record gains
    ``v_ref``, ``p_min`` and ``p_max``, so the sweep's table has scalar columns.
    """
    detection = SpeedDetectionModel(p_max=p_max, p_min=p_min, v_ref=v_ref)
    records = run_intersection_trial(seed, detection=detection, **kwargs)
    return [{**r, "v_ref": float(v_ref), "p_min": float(p_min), "p_max": float(p_max)}
            for r in records]


def noise_sweep(levels=PAPER_LEVELS, *, n_trials=100, trackers=("kinematic", "behavior"),
                **run):
    """The fig26 study: the paired intersection trial at each angular noise level.

    Parameters
    ----------
    levels : sequence of float, default=PAPER_LEVELS
        Angular noise :math:`\\sigma_\\theta`, radians.
    n_trials : int, default=100
        Trials (seeds) per level, as in the paper.
    trackers : sequence of str, default=("kinematic", "behavior")
        Without and with the behavior term
        (:func:`~topotrack.experiments.scenario.parse_tracker`).
    **run
        Passed to :func:`~topotrack.experiments.sweep.monte_carlo` (``seed``, ``backend``,
        ``n_jobs``, ``use_cache``, ``csv_path``, ...).

    Returns
    -------
    list of dict
        One record per trial and tracker (see ``run_intersection_trial``).
    """
    check_array(levels, "levels", ndim=1, min_size=1)
    return monte_carlo(run_intersection_trial, grid={"sigma_angle": [float(x) for x in levels]},
                       n_trials=n_trials, trial_kwargs={"trackers": check_trackers(trackers)},
                       **run)


def clutter_sweep(clutter_rates, *, sigma_angle=300e-6, n_trials=40,
                  trackers=("kinematic", "behavior"), **run):
    """The paired trial at one noise level for each clutter rate (false alarms per frame)."""
    check_array(clutter_rates, "clutter_rates", ndim=1, min_size=1)  # the values as given
    return monte_carlo(run_intersection_trial, grid={"clutter_rate": list(clutter_rates)},
                       n_trials=n_trials, trial_kwargs={"trackers": check_trackers(trackers),
                                                        "sigma_angle": float(
                                                            check_positive(sigma_angle,
                                                                           "sigma_angle"))},
                       **run)  # fmt: skip


def detection_sweep(v_refs, *, sigma_angle=300e-6, n_trials=40,
                    trackers=("kinematic", "behavior"), **run):
    """The paired trial at one noise level for each detection speed scale :math:`v_0` (m/s)."""
    check_array(v_refs, "v_refs", ndim=1, min_size=1)  # the values as given
    return monte_carlo(detection_trial, grid={"v_ref": list(v_refs)}, n_trials=n_trials,
                       trial_kwargs={"trackers": check_trackers(trackers),
                                     "sigma_angle": float(check_positive(sigma_angle,
                                                                         "sigma_angle"))},
                       **run)  # fmt: skip
