r"""How long must the tracker watch? Success against the observation time before the light.

Beyond the paper (issue 27). The paper's tracker "estimated driver behavior before the
intersection"; the trial shows it each car for ``lead_time`` = 25 s before green, most of it a
deceleration and a wait at the light. What the behavior term can learn of each car from that
is what limits it: :func:`~topotrack.experiments.behavior_training.pair_evidence` measures
0.4-1 nat per intersection learned from the track before green against 5-10 nats in the
windows after it, with the labels known. Here the tracker watches longer:

* :func:`observation_trial` is the paired intersection trial
  (:func:`~topotrack.experiments.intersection_trial.run_intersection_trial`) with the lead time
  ``lead_time`` and an approach long enough for it (:func:`approach_length`: the cars enter
  that far upstream, so they are on the road the whole lead time); at the paper's 25 s the
  approach is the paper's 300 m, so that cell is fig26's setting (other seeds). Each record
  gains ``approach_length`` and ``observed_time``, the seconds the tracker actually saw before
  green: green minus the first scan's time (shorter than ``lead_time`` when the pair entered
  later than that before green);
* :func:`observation_sweep` runs it through the sweep engine
  (:func:`~topotrack.experiments.sweep.monte_carlo`: cached, joblib or Dask) over
  :data:`LEAD_TIMES` x :data:`SIGMA_ANGLES`, the trackers ``kinematic``, ``behavior`` and
  ``oracle`` (the behavior tracker told each track's true label at green,
  :mod:`topotrack.experiments.oracle`: the ceiling), on seeds from :data:`OBSERVATION_ROOT`,
  which no other study uses;
* :func:`observation_evidence` is ``pair_evidence`` of the tracker's model per cell: the
  evidence the term learns before green (``learned``) and what the windows after green give
  with the labels known (``known``), on held-out scenarios with the same approach and lead;
* :func:`observation_summary` is the per-cell table: each tracker right with its Wilson
  interval, the discordant pairs and McNemar's exact p of behavior against kinematic and
  against the oracle, the wrong-rate ratios, and the evidence.

The sensor's clutter covers its 1.2 km footprint around the junction; on the longer
approaches the cars are first seen beyond it (up to 1.6 km out), where they are detected as
anywhere else but no false alarm falls near them, so the extra observation comes with no
extra clutter.
"""

from __future__ import annotations

import math

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_integer,
    check_positive,
    check_probability,
    check_records,
    check_seed,
)
from topotrack.experiments.intersection_trial import check_trackers, run_intersection_trial
from topotrack.experiments.statistics import paired_comparison, summarize_trials
from topotrack.experiments.sweep import monte_carlo

__all__ = [
    "APPROACH_SPEED",
    "LEAD_TIMES",
    "OBSERVATION_ROOT",
    "PAPER_APPROACH",
    "PAPER_LEAD",
    "SIGMA_ANGLES",
    "TRACKERS",
    "approach_length",
    "first_sufficient_lead",
    "observation_evidence",
    "observation_summary",
    "observation_sweep",
    "observation_trial",
]

OBSERVATION_ROOT = 20261227
"""Root of the study's trial seeds (:func:`~topotrack.experiments.sweep.trial_seeds`): no other
study uses it (fig26 and its sweeps use 0; the behavior training and evaluation scenarios their
own roots; a test checks that the truth seeds are disjoint)."""

LEAD_TIMES = (25.0, 40.0, 60.0, 90.0)
"""Seconds tracked before green: the paper's 25 and longer."""

SIGMA_ANGLES = (250e-6, 550e-6)
"""Angle noise levels (radians) of the study: where fig26's behavior term starts to gain, and
where it is still wrong about a quarter of the time."""

TRACKERS = ("kinematic", "behavior", "oracle")
"""Without the behavior term, with it, and with it told the true labels at green."""

PAPER_LEAD = 25.0
"""The trials' default lead time, seconds (:func:`run_intersection_trial`)."""

PAPER_APPROACH = 300.0
"""The scenario's default approach, metres (:func:`~topotrack.simulation.intersection_scenario`)."""

APPROACH_SPEED = 20.0
"""Metres of approach added per second of lead beyond :data:`PAPER_LEAD` (m/s).

Faster than the cars approach: measured on 8 of the study's seeds, green came 0.067-0.074 s
after the trial's start per metre of approach (about 14 m/s), 24-28 s at 300 m, 52-62 s at
700 m, 86-104 s at 1200 m. So 20 m/s leaves a margin; the records' ``observed_time`` says what
each trial showed.
"""


def approach_length(lead_time):
    """Metres of approach for ``lead_time`` seconds before green.

    :data:`PAPER_APPROACH` up to :data:`PAPER_LEAD`, then :data:`APPROACH_SPEED` metres more per
    second.

    Examples
    --------
    >>> [approach_length(t) for t in (25, 40, 60, 90)]
    [300.0, 600.0, 1000.0, 1600.0]
    """
    lead_time = check_positive(lead_time, "lead_time")
    return PAPER_APPROACH + APPROACH_SPEED * max(0.0, lead_time - PAPER_LEAD)


def observation_trial(seed, *, lead_time=PAPER_LEAD, **kwargs):
    """:func:`run_intersection_trial` watching ``lead_time`` s before green, approach to fit.

    The scenario's approach is :func:`approach_length` ``(lead_time)`` (left at the scenario's
    default, 300 m, up to 25 s, so that cell is fig26's trial). ``kwargs`` go to
    ``run_intersection_trial`` (``sigma_angle``, ``trackers``, ...; not ``scenario_knobs``,
    which this sets). Each record gains ``approach_length`` (m) and ``observed_time``: green
    minus the first scan's time, seconds. The trial's clock starts at 0 with the first frame
    in which both cars are on the road and the scans are the frames from ``lead_time`` before
    green, so the first scan is at :math:`\\max(0, t_\\times - \\text{lead})` and the observed
    time :math:`\\min(\\text{lead}, t_\\times)`.
    """
    if "scenario_knobs" in kwargs:
        raise ParameterError("scenario_knobs must not be given: observation_trial sets the "
                             "approach_length for the lead_time")
    length = approach_length(lead_time)
    knobs = None if length == PAPER_APPROACH else {"approach_length": length}
    records = run_intersection_trial(seed, lead_time=lead_time, scenario_knobs=knobs, **kwargs)
    out = []
    for r in records:
        first = max(0.0, r["t_intersection"] - float(lead_time))
        out.append({**r, "approach_length": length,
                    "observed_time": r["t_intersection"] - first})
    return out


def _check_cells(lead_times, sigma_angles):
    """``lead_times`` and ``sigma_angles`` as lists of positive finite floats (one rule)."""
    leads = check_array(lead_times, "lead_times", ndim=1, min_size=1)
    if np.any(leads <= 0):
        raise ParameterError(f"lead_times must be positive seconds, got {leads.tolist()!r}")
    sigmas = check_array(sigma_angles, "sigma_angles", ndim=1, min_size=1)
    if np.any(sigmas <= 0):
        raise ParameterError(f"sigma_angles must be positive radians, got {sigmas.tolist()!r}")
    return [float(x) for x in leads], [float(x) for x in sigmas]


def observation_sweep(lead_times=LEAD_TIMES, sigma_angles=SIGMA_ANGLES, *, n_trials=100,
                      trackers=TRACKERS, seed=OBSERVATION_ROOT, **run):
    """The study: :func:`observation_trial` at every lead time and angle noise, paired trials.

    Parameters
    ----------
    lead_times : sequence of float, default=LEAD_TIMES
        Seconds tracked before green.
    sigma_angles : sequence of float, default=SIGMA_ANGLES
        Angle noise, radians.
    n_trials : int, default=100
        Trials (seeds) per cell; the same seeds in every cell.
    trackers : sequence of str, default=TRACKERS
    seed : int, default=OBSERVATION_ROOT
        Root of the trial seeds.
    **run
        Passed to :func:`~topotrack.experiments.sweep.monte_carlo` (``backend``, ``n_jobs``,
        ``use_cache``, ``csv_path``, ...).

    Returns
    -------
    list of dict
        One record per cell, trial and tracker (:func:`observation_trial`).
    """
    leads, sigmas = _check_cells(lead_times, sigma_angles)
    return monte_carlo(observation_trial, grid={"lead_time": leads, "sigma_angle": sigmas},
                       n_trials=n_trials, seed=seed,
                       trial_kwargs={"trackers": check_trackers(trackers)}, **run)


def observation_evidence(lead_times=LEAD_TIMES, sigma_angles=SIGMA_ANGLES, *, models=None,
                         model="persistence_w10", n_scenarios=100, n_jobs=1):
    """The learned and known evidence of the tracker's model per lead time and angle noise.

    :func:`~topotrack.experiments.behavior_training.pair_evidence` of ``model`` (the
    ``behavior`` tracker's) on ``n_scenarios`` held-out scenarios per lead time (the
    evaluation scenarios, shared out over ``sigma_angles``), cut from ``lead_time`` s before
    green with :func:`approach_length`. Returns one row per cell: ``lead_time``,
    ``sigma_angle`` and pair_evidence's columns (``learned_median``, ``evidence_median``,
    quartiles, ``positive``, ...).
    """
    from topotrack.datasets import load_behavior_models
    from topotrack.experiments.behavior_training import pair_evidence

    leads, sigmas = _check_cells(lead_times, sigma_angles)
    n_scenarios = check_integer(n_scenarios, "n_scenarios", minimum=1)
    models = load_behavior_models() if models is None else models
    rows = []
    for lead in leads:
        length = approach_length(lead)
        knobs = None if length == PAPER_APPROACH else {"approach_length": length}
        for row in pair_evidence(models, n_scenarios=n_scenarios,
                                 sigma_angles=sigmas, lead=lead,
                                 scenario_knobs=knobs, keys=[model], n_jobs=n_jobs):
            rows.append({"lead_time": float(lead), "approach_length": length, **row})
    return rows


def observation_summary(records, evidence=None, *, trackers=TRACKERS):
    """The per-cell table of the study.

    Per (``lead_time``, ``sigma_angle``): ``n_trials``, the median and least
    ``observed_time``, per tracker ``<tracker>_right`` (trials right), ``_rate``, ``_low``,
    ``_high`` (Wilson 95 %); for behavior against kinematic and against the oracle the
    discordant pairs (``behavior_only`` / ``kinematic_only``, ``behavior_only_vs_oracle`` /
    ``oracle_only``) and McNemar's exact p (``p_vs_kinematic``, ``p_vs_oracle``); the ratios of
    behavior's wrong trials to the oracle's and the kinematic tracker's (``wrong_vs_oracle``,
    ``wrong_vs_kinematic``: inf when the other is never wrong, NaN when neither is). With
    ``evidence`` (:func:`observation_evidence`), its ``learned_median``, ``learned_q25``,
    ``learned_q75``, ``learned_positive``, ``evidence_median`` (known), ``evidence_q25``,
    ``evidence_q75``, ``evidence_positive`` (the fraction of scenarios whose evidence favours
    the right pairing) and ``evidence_scenarios``. Per tracker also ``<tracker>_p_right``, the
    mean over trials of the probability of the final hypotheses that are right, and
    ``<tracker>_swapped`` / ``_lost`` / ``_other``, the wrong trials by verdict.
    """
    records = check_records(records, min_size=1, keys=("lead_time", "sigma_angle", "tracker",
                                                        "correct", "seed", "observed_time"))
    trackers = check_trackers(trackers)
    by = ("lead_time", "sigma_angle")
    summary = {(r["lead_time"], r["sigma_angle"], r["tracker"]): r
               for r in summarize_trials(records, by=by)}
    pairs = {}
    for base, treat in (("kinematic", "behavior"), ("oracle", "behavior")):
        if {base, treat} <= set(trackers):
            for r in paired_comparison(records, by=by, baseline=base, treatment=treat):
                pairs[(r["lead_time"], r["sigma_angle"], base)] = r
    ev = {}
    for e in evidence or ():
        ev[(float(e["lead_time"]), float(e["sigma_angle"]))] = e
    cells = sorted({(r["lead_time"], r["sigma_angle"]) for r in records})
    out = []
    for lead, sigma in cells:
        seen = [r["observed_time"] for r in records
                if r["lead_time"] == lead and r["sigma_angle"] == sigma and
                r["tracker"] == trackers[0]]
        row = {"lead_time": lead, "sigma_angle": sigma,
               "n_trials": summary[(lead, sigma, trackers[0])]["n_trials"],
               "observed_median": float(np.median(seen)), "observed_min": float(np.min(seen))}
        for t in trackers:
            s = summary[(lead, sigma, t)]
            row.update({f"{t}_right": s["n_correct"], f"{t}_rate": s["success_rate"],
                        f"{t}_low": s["success_low"], f"{t}_high": s["success_high"]})
            mine = [r for r in records if r["lead_time"] == lead and r["sigma_angle"] == sigma
                    and r["tracker"] == t]
            if all("p_right" in r for r in mine):
                row[f"{t}_p_right"] = float(np.mean([r["p_right"] for r in mine]))
            if all("verdict" in r for r in mine):
                for kind in ("swapped", "lost", "other"):
                    row[f"{t}_{kind}"] = sum(r["verdict"] == kind for r in mine)
        k = pairs.get((lead, sigma, "kinematic"))
        if k is not None:
            row.update(behavior_only=k["treatment_only"], kinematic_only=k["baseline_only"],
                       p_vs_kinematic=k["mcnemar_p"])
        o = pairs.get((lead, sigma, "oracle"))
        if o is not None:
            row.update(behavior_only_vs_oracle=o["treatment_only"], oracle_only=o["baseline_only"],
                       p_vs_oracle=o["mcnemar_p"])
        n = row["n_trials"]
        wrong = {t: n - row[f"{t}_right"] for t in trackers}
        for other in ("oracle", "kinematic"):
            if "behavior" in wrong and other in wrong:
                row[f"wrong_vs_{other}"] = _ratio(wrong["behavior"], wrong[other])
        e = ev.get((float(lead), float(sigma)))
        if e is not None:
            row.update({key: e[key] for key in ("learned_median", "learned_q25", "learned_q75",
                                                 "learned_positive", "evidence_median",
                                                 "evidence_q25", "evidence_q75")})
            row["evidence_positive"] = e["positive"]
            row["evidence_scenarios"] = e["n_scenarios"]
        out.append(row)
    return out


def _ratio(a, b):
    if b == 0:
        return math.nan if a == 0 else math.inf
    return a / b


def first_sufficient_lead(records, *, sigma_angle, vs_oracle=1.5, vs_kinematic=0.3,
                          n_boot=2000, seed=0, confidence=0.95):
    """The shortest lead time at which the behavior tracker nears the oracle, with its interval.

    The issue's goal: at ``sigma_angle`` the behavior tracker wrong at most ``vs_oracle`` times
    as often as the oracle tracker and at most ``vs_kinematic`` times as often as the kinematic
    one (wrong trials counted per cell, :func:`observation_summary`'s ratios; a cell where the
    oracle is never wrong needs behavior never wrong). ``lead`` is the first lead time of the
    records' grid where both hold (inf if none); the interval is the percentile interval of it
    over ``n_boot`` bootstrap resamples of the trial seeds (paired: a seed keeps its trackers
    and lead times together), inf where a resample never reaches it. Returns a dict ``lead``,
    ``lead_low``, ``lead_high``, ``reached`` (fraction of resamples in which some lead does),
    ``n_boot``, and per lead the wrong counts.
    """
    records = check_records(records, min_size=1, keys=("lead_time", "sigma_angle", "tracker",
                                                        "correct", "seed"))
    sigma_angle = check_positive(sigma_angle, "sigma_angle")
    vs_oracle = check_positive(vs_oracle, "vs_oracle")
    vs_kinematic = check_positive(vs_kinematic, "vs_kinematic")
    n_boot = check_integer(n_boot, "n_boot", minimum=1)
    confidence = check_probability(confidence, "confidence", open_low=True, open_high=True)
    rows = [r for r in records if math.isclose(r["sigma_angle"], sigma_angle, rel_tol=1e-9)]
    if not rows:
        raise ParameterError(f"sigma_angle must be one of the records' levels "
                             f"{sorted({r['sigma_angle'] for r in records})}, got {sigma_angle!r}")
    leads = sorted({r["lead_time"] for r in rows})
    seeds = sorted({r["seed"] for r in rows})
    col = {s: i for i, s in enumerate(seeds)}
    wrong = {t: np.zeros((len(leads), len(seeds)), dtype=int) for t in TRACKERS}
    for r in rows:
        if r["tracker"] in wrong:
            wrong[r["tracker"]][leads.index(r["lead_time"]), col[r["seed"]]] = not r["correct"]

    def first(w):  # w: tracker -> (leads,) wrong counts
        ok = ((w["behavior"] <= vs_oracle * w["oracle"]) &
              (w["behavior"] <= vs_kinematic * w["kinematic"]))
        hit = np.flatnonzero(ok)
        return float(leads[hit[0]]) if hit.size else math.inf

    point = first({t: m.sum(axis=1) for t, m in wrong.items()})
    rng = np.random.default_rng(check_seed(seed, generator=False))
    boot = np.array([first({t: m[:, idx].sum(axis=1) for t, m in wrong.items()})
                     for idx in rng.integers(0, len(seeds), size=(int(n_boot), len(seeds)))])
    alpha = (1.0 - confidence) / 2.0
    low, high = (np.quantile(boot, [alpha, 1.0 - alpha], method="inverted_cdf")
                 if boot.size else (math.nan, math.nan))
    return {"sigma_angle": sigma_angle, "lead": point, "lead_low": float(low),
            "lead_high": float(high), "reached": float(np.mean(np.isfinite(boot))),
            "n_boot": int(n_boot), "vs_oracle": vs_oracle, "vs_kinematic": vs_kinematic,
            "leads": leads,
            **{f"{t}_wrong": wrong[t].sum(axis=1).tolist() for t in TRACKERS}}
