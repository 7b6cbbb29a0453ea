"""The behavior-term ablation: every tracker variant on the same intersection trials.

Variants (:func:`~topotrack.experiments.scenario.parse_tracker`): no
behavior term; the term on persistence features; on mean / max speed
features; on the window's speed samples themselves (the plain baseline); each with windows
of 5, 10 and 20 seconds. Every variant runs on the
same scans of each seed (paired), so differences are the variants' own.
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_bool,
    check_n_jobs,
    check_records,
    check_seed,
)

__all__ = ["ABLATION_TRACKERS", "ablation_table", "run_ablation"]

ABLATION_TRACKERS = (
    "kinematic",
    "behavior-w5", "behavior-w10", "behavior-w20",
    "behavior-summary-w5", "behavior-summary-w10", "behavior-summary-w20",
    "behavior-samples-w5", "behavior-samples-w10", "behavior-samples-w20",
)  # fmt: skip


def run_ablation(seeds, *, sigma_angle=3e-4, trackers=ABLATION_TRACKERS, n_jobs=1,
                 progress=False, **trial_options):
    """Records of :func:`~topotrack.experiments.intersection_trial.run_intersection_trial` per seed.

    ``n_jobs`` worker processes (joblib) give the same records as one.
    """
    from joblib import Parallel, delayed

    from topotrack.experiments.intersection_trial import check_trackers, run_intersection_trial

    if isinstance(seeds, (str, bytes)) or not hasattr(seeds, "__iter__"):
        raise ParameterError(f"seeds must be a sequence of seeds, got {type(seeds).__name__} "
                             f"{seeds!r}")  # fmt: skip
    seeds = [check_seed(s, f"seeds[{i}]", generator=False) for i, s in enumerate(seeds)]
    if not seeds:
        raise ParameterError("seeds must hold at least one seed, got none")
    n_jobs = check_n_jobs(n_jobs)
    trackers = check_trackers(trackers)
    progress = check_bool(progress, "progress")
    it = seeds
    if progress:
        from tqdm.auto import tqdm

        it = tqdm(seeds, desc=f"ablation at {sigma_angle * 1e6:g} urad")
    chunks = Parallel(n_jobs=n_jobs)(
        delayed(run_intersection_trial)(s, sigma_angle=sigma_angle, trackers=tuple(trackers),
                                        **trial_options)
        for s in it
    )  # fmt: skip
    return [r for chunk in chunks for r in chunk]


def ablation_table(records):
    """One row per tracker: wrong-identity rate with its 95 % Wilson interval, and more.

    Columns: ``features``, ``window``, ``trials``, ``wrong`` (fraction of
    trials whose association through the intersection is wrong),
    ``wrong_low``, ``wrong_high``, ``fixed_by_behavior`` (trials wrong
    without the term and right with it) and ``broken_by_behavior`` (the
    reverse; both against ``"kinematic"`` on the same seeds),
    ``median_correction_time`` (s after green, over right trials),
    ``idf1``, ``runtime`` (mean s per trial).

    Examples
    --------
    >>> recs = [{"tracker": "kinematic", "seed": 0, "correct": False, "features": "none",
    ...          "window": float("nan"), "correction_time": float("nan"), "idf1": 0.5,
    ...          "runtime": 0.1},
    ...         {"tracker": "behavior", "seed": 0, "correct": True, "features": "persistence",
    ...          "window": 10.0, "correction_time": 12.0, "idf1": 0.9, "runtime": 0.2}]
    >>> ablation_table(recs)[["wrong", "fixed_by_behavior"]].to_dict("list")
    {'wrong': [1.0, 0.0], 'fixed_by_behavior': [0, 1]}
    """
    import pandas as pd

    from topotrack.experiments.statistics import wilson_interval

    records = check_records(records, min_size=1, keys=(
        "tracker", "seed", "correct", "features", "window", "correction_time", "idf1",
        "runtime"))
    df = pd.DataFrame(records)
    base = df[df.tracker == "kinematic"].set_index("seed")["correct"]
    rows = []
    for name in dict.fromkeys(df.tracker):
        d = df[df.tracker == name]
        n = len(d)
        wrong = int((~d.correct.astype(bool)).sum())
        lo, hi = (float(v) for v in wilson_interval(wrong / n, n))
        paired = d.set_index("seed")["correct"].reindex(base.index)
        ok = paired.notna()
        fixed = int(((~base[ok].astype(bool)) & paired[ok].astype(bool)).sum())
        broken = int((base[ok].astype(bool) & ~paired[ok].astype(bool)).sum())
        right = d[d.correct.astype(bool)]
        rows.append({
            "tracker": name, "features": d.features.iloc[0], "window": d.window.iloc[0],
            "trials": n, "wrong": wrong / n, "wrong_low": lo, "wrong_high": hi,
            "fixed_by_behavior": fixed, "broken_by_behavior": broken,
            "median_correction_time": float(np.median(right.correction_time))
            if len(right) else float("nan"),
            "idf1": float(d.idf1.mean()), "runtime": float(d.runtime.mean()),
        })  # fmt: skip
    return pd.DataFrame(rows).set_index("tracker")
