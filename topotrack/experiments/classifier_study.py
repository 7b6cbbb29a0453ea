"""The classifier study: the paper's four classification claims, tested where they could fail.

The paper (section "Experimental results") claims, for binned augmented diagrams of the
SUMO paths and its three models (logistic regression, Poisson, multinomial):

1. the speed function gives the best test error;
2. combining the three functions "only marginally improves" on it;
3. the best test error is under 2 %;
4. the important bins are "generally the same" for each model (its learned-parameter images).

This module measures them under several **data conditions** (:class:`StudyCondition`): the
exact SUMO positions of the shipped data set, of the ``"overlap"`` variant (where no single
driver parameter gives the class away), and the speeds a tracker estimates from noisy
airborne measurements of the shipped paths
(:func:`tracked_condition`). :func:`condition_results` runs the learning-curve experiment
and the baselines of one condition on given splits; :func:`study_table` collects held-out
test errors with intervals; :func:`bin_contrasts` and :func:`contrast_agreement` quantify
claim 4; :func:`claim_records` words the four verdicts. Plain results, no plotting.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from itertools import combinations

import numpy as np
from scipy import stats

from topotrack._validation import (
    ParameterError,
    check_array,
    check_instance,
    check_integer_array,
    check_labels,
    check_path,
    check_positive,
    check_probability,
    check_real,
    check_record,
    check_records,
    check_table,
)
from topotrack.behavior import behavior_functions
from topotrack.experiments.baselines import baseline_curves
from topotrack.experiments.behavior_training import training_speeds
from topotrack.experiments.evaluation import summarize
from topotrack.experiments.learning_curves import BEHAVIOR_KINDS, learning_curves
from topotrack.experiments.splits import HeldOutSplits
from topotrack.features import BinnedDiagram, check_diagrams
from topotrack.models import make_models
from topotrack.persistence import sublevel_diagrams

__all__ = [
    "BASELINE_FEATURES",
    "STUDY_FEATURES",
    "StudyCondition",
    "best_by_condition",
    "bin_contrasts",
    "claim_records",
    "condition_results",
    "contrast_agreement",
    "exact_condition",
    "fit_contrasts",
    "largest_size",
    "study_table",
    "tracked_condition",
    "write_study_csv",
]

STUDY_FEATURES = ("speed", "acceleration", "turning", "combined")
"""The binned-diagram feature sets of the study (the three functions and their concatenation)."""

BASELINE_FEATURES = ("speed_max", "speed_stats", "combined_stats", "speed_image",
                     "combined_image")  # fmt: skip
"""The baselines shown beside them (logistic regression on standardized features)."""

SECTION = "Experimental results"
"""The paper's section that makes the four claims."""


@dataclass(frozen=True)
class StudyCondition:
    """One data condition of the study: behavior functions of a set of paths, and labels.

    Attributes
    ----------
    name : str
        Short key, e.g. ``"shipped"``, ``"overlap"``, ``"tracked 300 µrad"``.
    label : str
        What it is, for tables and legends.
    signals : dict of str to (n_paths, length) ndarray
        Behavior functions by kind (a subset of :data:`~topotrack.experiments.BEHAVIOR_KINDS`).
    y : (n_paths,) ndarray of int
        Labels, 0 normal, 1 aggressive.
    """

    name: str
    label: str
    signals: dict
    y: np.ndarray

    def diagrams(self):
        """Augmented sublevel-set diagrams (essential class at the maximum) of every signal."""
        return {kind: sublevel_diagrams(v, augmented=True, essential="max")
                for kind, v in self.signals.items()}  # fmt: skip


def _check_paths(data, keep):
    """``(data, keep)``: a behavior data set (its positions, times, target) and indices of
    its paths (integers, in range)."""
    data = check_record(data, "data", keys=("positions", "times", "target"))
    n = len(data["target"])
    keep = check_integer_array(keep, "keep", ndim=1, minimum=0)
    if keep.size == 0 or keep.max() >= n:
        raise ParameterError(f"keep must hold at least one index of the data set's {n} paths, "
                             f"got {keep.size} indices up to {keep.max(initial=-1)}")  # fmt: skip
    return data, keep


def _check_name(value, name):
    if not isinstance(value, str) or not value:
        raise ParameterError(f"{name} must be a non-empty str, got {type(value).__name__} "
                             f"{value!r}")  # fmt: skip
    return value


def exact_condition(data, keep, *, name, label):
    """The study condition of exact SUMO positions: all three behavior functions.

    Parameters
    ----------
    data : sklearn.utils.Bunch
        A behavior data set (:func:`topotrack.datasets.load_behavior_dataset`).
    keep : (n,) array-like of int
        The paths used.
    name, label : str
        As in :class:`StudyCondition`.
    """
    data, keep = _check_paths(data, keep)
    name, label = _check_name(name, "name"), _check_name(label, "label")
    signals = behavior_functions(data.positions[keep], data.times, kinds=BEHAVIOR_KINDS)
    return StudyCondition(name=name, label=label, signals=signals, y=np.asarray(data.target)[keep])


def tracked_condition(data, keep, *, sigma_angle, frame_rate=1.0, burn_in=10.0, seed=0):
    r"""The study condition of tracked paths: the speeds the tracker's filter estimates.

    Each kept path is observed by the tracker's airborne sensor with angle noise
    :math:`\sigma_\theta` = ``sigma_angle`` (radians) at ``frame_rate`` and estimated by
    the training filter (the SRIF with the trials' motion model and stopped mode), through
    :func:`topotrack.tracking.behavior.training_speeds`, one segment per path: the whole
    path, of which the first ``burn_in`` seconds (the filter settling) are dropped. At the
    default 1 Hz the frames fall on the data set's own samples, so the estimated speed is
    compared with the exact one at the same times. Only the speed function is available:
    the training filter returns speeds, not the velocity vectors acceleration and turning
    need.

    Returns
    -------
    StudyCondition
        Named ``"tracked <sigma_angle in µrad> µrad"``, signals ``{"speed": ...}``.
    """
    from sklearn.utils import Bunch

    sigma_angle = check_positive(sigma_angle, "sigma_angle")
    data, keep = _check_paths(data, keep)
    burn_in = check_real(burn_in, "burn_in", minimum=0.0)
    times = np.asarray(data.times, dtype=float)
    window = float(times[-1] - times[0] - burn_in)
    if not window > 0:
        raise ValueError(f"burn_in must be shorter than the paths ({times[-1] - times[0]} s), "
                         f"got {burn_in!r}")  # fmt: skip
    subset = Bunch(positions=np.asarray(data.positions)[keep], times=times,
                   target=np.asarray(data.target)[keep])  # fmt: skip
    out = training_speeds(data=subset, windows=[window], sigma_angles=[float(sigma_angle)],
                          frame_rate=frame_rate, burn_in=burn_in, seed=seed)  # fmt: skip
    if not np.array_equal(out["path"], np.arange(keep.size)):
        raise ValueError("expected one tracked segment per path")  # the segment is the path
    micro = round(float(sigma_angle) * 1e6)
    return StudyCondition(
        name=f"tracked {micro} µrad",
        label=f"tracker-estimated speeds, angle noise {micro} µrad",
        signals={"speed": out["speeds"][window]},
        y=np.asarray(out["target"]),
    )


def largest_size(splits):
    """``splits`` restricted to its largest training size (same test set, same subsets)."""
    splits = check_instance(splits, "splits", HeldOutSplits,
                            "a HeldOutSplits (from held_out_splits)")
    size = max(splits.train_sizes)
    return HeldOutSplits(
        test=splits.test, pool=splits.pool, train_sizes=(size,), n_repeats=splits.n_repeats,
        train={k: v for k, v in splits.train.items() if k[0] == size},
    )  # fmt: skip


def condition_results(condition, splits, *, r_v, r_h, seed=0, n_jobs=1):
    """Learning curves and baselines of one condition on ``splits``, summarized.

    The same experiment as notebook 02's learning curves and baselines
    (:func:`~topotrack.experiments.learning_curves.learning_curves`,
    :func:`~topotrack.experiments.baselines.baseline_curves`), on the condition's signals.

    Returns
    -------
    summary, baseline_summary : list of dict
        :func:`~topotrack.experiments.evaluation.summarize` rows of each.
    """
    condition = check_instance(condition, "condition", StudyCondition,
                               "a StudyCondition (from exact_condition or tracked_condition)")
    diagrams = condition.diagrams()
    records = learning_curves(diagrams, condition.y, splits,
                              binner=BinnedDiagram(r_v=r_v, r_h=r_h), seed=seed,
                              n_jobs=n_jobs)  # fmt: skip
    baseline = baseline_curves(condition.signals, diagrams, condition.y, splits, seed=seed,
                               n_jobs=n_jobs)  # fmt: skip
    return summarize(records), summarize(baseline)


def study_table(results, *, train_size=None):
    """The study table: one row per (condition, feature set, model) at one training size.

    Parameters
    ----------
    results : dict of str to (list of dict, list of dict)
        Per condition name, the ``(summary, baseline_summary)`` of
        :func:`condition_results` (or of notebook 02's own runs).
    train_size : int, default=None
        ``None``: the largest training size of each condition.

    Returns
    -------
    list of dict
        Keys ``condition``, ``family`` (``"bins"`` or ``"baseline"``), ``features``,
        ``model``, ``train_size``, ``n_test``, ``n_repeats``, ``error_mean``,
        ``error_ci_low``, ``error_ci_high`` (Student-*t* over repeats),
        ``error_wilson_low``, ``error_wilson_high`` (Wilson over the test set), in the
        order: conditions as given, the bins' feature sets (:data:`STUDY_FEATURES`) and
        models, then the baselines (:data:`BASELINE_FEATURES`) present.
    """
    keys = ("features", "model", "train_size", "n_test", "n_repeats", "error_mean",
            "error_ci_low", "error_ci_high", "error_wilson_low", "error_wilson_high")  # fmt: skip
    check_record(results, "results")
    for name, pair in results.items():
        if not (isinstance(pair, (tuple, list)) and len(pair) == 2):
            raise ParameterError(f"results[{name!r}] must be a (summary, baseline_summary) "
                                 f"pair, got {type(pair).__name__}")  # fmt: skip
        for part, what in zip(pair, ("summary", "baseline_summary"), strict=True):
            check_records(part, f"results[{name!r}] {what}", keys=keys)
    rows = []
    for name, (summary, baseline) in results.items():
        size = max(r["train_size"] for r in summary) if train_size is None else train_size
        for family, source, order in (("bins", summary, STUDY_FEATURES),
                                      ("baseline", baseline, BASELINE_FEATURES)):  # fmt: skip
            picked = [r for r in source if r["train_size"] == size and r["features"] in order]
            picked.sort(key=lambda r: order.index(r["features"]))
            for r in picked:
                rows.append({"condition": name, "family": family, **{k: r[k] for k in keys}})
    if not rows:
        raise ValueError("results must hold summary rows at the requested training size")
    return rows


def write_study_csv(rows, path):
    """Write the study table (:func:`study_table`) to ``path`` as CSV; returns the path."""
    rows = check_table(rows, "rows", min_size=1)
    columns = list(rows[0])
    check_records(rows, "rows", keys=columns)
    extra = [(i, k) for i, r in enumerate(rows) for k in r if k not in columns]
    if extra:
        i, k = extra[0]
        raise ParameterError(f"rows must all have the columns of rows[0] {columns}, got rows[{i}] "
                             f"with {k!r} as well")  # fmt: skip
    path = check_path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=columns, lineterminator="\n")
        writer.writeheader()
        for r in rows:
            writer.writerow({k: (f"{v:.6f}" if isinstance(v, float) else v) for k, v in r.items()})
    return path


def _best(rows, condition, features=None):
    """The bins row with the lowest mean error in a condition (optionally among ``features``)."""
    cand = [r for r in rows if r["condition"] == condition and r["family"] == "bins"
            and (features is None or r["features"] in features)]  # fmt: skip
    return min(cand, key=lambda r: r["error_mean"]) if cand else None


def best_by_condition(rows):
    """Per condition, the best binned-diagram row (function and model) of the study table."""
    rows = check_records(rows, "rows", min_size=1, keys=("condition", "family", "features",
                                                         "error_mean"))
    names = list(dict.fromkeys(r["condition"] for r in rows))
    return {name: _best(rows, name) for name in names}


def bin_contrasts(fitted):
    r"""Each model's weight of one count in each bin on the log-odds of *aggressive*.

    For a count vector :math:`\mathbf x` the three fitted models are linear in
    :math:`\mathbf x` on the log-odds scale, with per-bin weights

    .. math::

        w^{\mathrm{logistic}}_i = \beta_i, \qquad
        w^{\mathrm{Poisson}}_i = \log\frac{\lambda_{1,i}}{\lambda_{0,i}}, \qquad
        w^{\mathrm{multinomial}}_i = \log\frac{\theta_{1,i}}{\theta_{0,i}},

    the class contrast each model has learned for bin :math:`i`; the paper's
    learned-parameter images (lrcoeff, prates, mprobs) show these parameters.

    Parameters
    ----------
    fitted : dict
        ``{"logistic": SGDClassifier, "poisson": PoissonNB, "multinomial": MultinomialNB}``,
        fitted on the same binned features (:func:`topotrack.models.make_models`).

    Returns
    -------
    dict of str to (n_bins,) ndarray
    """
    check_record(fitted, "fitted")
    missing = {"logistic", "poisson", "multinomial"} - set(fitted)
    if missing:
        raise ValueError(f"fitted must hold the three models, missing {sorted(missing)}")
    rate = fitted["poisson"].rate_
    log_theta = fitted["multinomial"].feature_log_prob_
    return {
        "logistic": np.asarray(fitted["logistic"].coef_[0], dtype=float),
        "poisson": np.log(rate[1]) - np.log(rate[0]),
        "multinomial": log_theta[1] - log_theta[0],
    }


def fit_contrasts(diagrams, y, train, *, r_v, r_h, seed=0):
    """Fit the three models on one training set's binned diagrams; their :func:`bin_contrasts`.

    Returns
    -------
    contrasts : dict of str to (n_bins,) ndarray
    occupied : (n_bins,) ndarray of bool
        Bins holding at least one training count (only they carry any evidence).
    """
    diagrams = check_diagrams(diagrams, "diagrams")
    y = check_labels(y)
    if y.shape != (len(diagrams),):
        raise ParameterError(f"y must hold one label per diagram, shape ({len(diagrams)},), "
                             f"got shape {y.shape}")  # fmt: skip
    train = check_integer_array(train, "train", ndim=1, minimum=0)
    if train.size == 0 or train.max() >= len(diagrams):
        raise ParameterError(f"train must hold at least one index of the {len(diagrams)} "
                             f"diagrams, got {train.size} up to {train.max(initial=-1)}")
    binner = BinnedDiagram(r_v=r_v, r_h=r_h)
    X = np.asarray(binner.fit_transform([diagrams[i] for i in train]))
    fitted = {k: m.fit(X, y[train]) for k, m in make_models(seed=seed).items()}
    return bin_contrasts(fitted), X.sum(axis=0) > 0


def contrast_agreement(contrasts, occupied=None, *, confidence=0.95):
    r"""Spearman rank correlation of every pair of models' per-bin contrasts, with intervals.

    :math:`\rho_S` ranks the bins by each model's contrast (:func:`bin_contrasts`); it is 1
    if the models order the bins' evidence alike. The interval is Fisher's
    :math:`\tanh(\operatorname{artanh}\rho_S \pm z\,\sigma)` with the Spearman variance
    :math:`\sigma^2 = 1.06/(n-3)` of Fieller, Hartley and Pearson (1957), :math:`n` the bins
    compared.

    Parameters
    ----------
    contrasts : dict of str to (n_bins,) array
    occupied : (n_bins,) array of bool, default=None
        Bins to compare (``None``: all).
    confidence : float, default=0.95

    Returns
    -------
    list of dict
        Keys ``pair`` (``"logistic-poisson"``...), ``rho``, ``rho_low``, ``rho_high``,
        ``n_bins``.

    Examples
    --------
    >>> c = {"a": np.array([1.0, 2.0, 3.0, 4.0, 5.0]), "b": np.array([2.0, 4.0, 6.0, 8.0, 9.0])}
    >>> round(contrast_agreement(c)[0]["rho"], 6)
    1.0
    """
    check_record(contrasts, "contrasts")
    if len(contrasts) < 2:
        raise ParameterError(f"contrasts must hold at least two models' contrasts, got "
                             f"{sorted(contrasts)}")  # fmt: skip
    contrasts = {k: check_array(v, f"contrasts[{k!r}]", ndim=1) for k, v in contrasts.items()}
    confidence = check_probability(confidence, "confidence", open_low=True, open_high=True)
    names = list(contrasts)
    n_all = len(next(iter(contrasts.values())))
    mask = np.ones(n_all, dtype=bool) if occupied is None else np.asarray(occupied, dtype=bool)
    if mask.shape != (n_all,):
        raise ValueError(f"occupied must have shape ({n_all},), got {mask.shape}")
    n = int(mask.sum())
    if n < 4:
        raise ValueError(f"at least 4 bins must be compared, got {n}")
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1), got {confidence!r}")
    z = stats.norm.ppf(0.5 + confidence / 2)
    half = z * np.sqrt(1.06 / (n - 3))
    out = []
    for a, b in combinations(names, 2):
        rho = float(stats.spearmanr(contrasts[a][mask], contrasts[b][mask]).statistic)
        centre = np.arctanh(np.clip(rho, -1 + 1e-12, 1 - 1e-12))
        out.append({"pair": f"{a}-{b}", "rho": rho, "rho_low": float(np.tanh(centre - half)),
                    "rho_high": float(np.tanh(centre + half)), "n_bins": n})  # fmt: skip
    return out


def _pct(r):
    return (f"{100 * r['error_mean']:.1f} % (Wilson {100 * r['error_wilson_low']:.1f}-"
            f"{100 * r['error_wilson_high']:.1f} %)")  # fmt: skip


def _overall(flags):
    flags = list(flags)
    if not flags:
        return "not testable"
    if all(flags):
        return "holds"
    return "holds partly" if any(flags) else "does not hold"


def claim_records(rows, agreement, *, separability=None, rho_threshold=0.7, target=0.02):
    """The four claims' verdicts from the study table and the bin agreement, as plain dicts.

    Verdict rules (per condition, then: all conditions -> "holds", some -> "holds partly",
    none -> "does not hold", no condition where it can be measured -> "not testable"):

    1. ``speed_best``: the best speed error is at most the best acceleration and turning
       errors (conditions with all three functions);
    2. ``combined_marginal``: the combined error is at most the best single function's and
       their Wilson intervals overlap (an improvement, but not a significant one);
    3. ``best_under_2pct``: the best binned-diagram error is below ``target``;
    4. ``same_bins``: every pair of models' per-bin contrasts has Spearman
       :math:`\\rho_S \\ge` ``rho_threshold``.

    Parameters
    ----------
    rows : list of dict
        :func:`study_table`.
    agreement : dict of (str, str) to list of dict
        Per (condition, feature set), :func:`contrast_agreement`.
    separability : dict of str to dict, default=None
        Per condition, :func:`topotrack.datasets.driver_param_separability` of its data,
        quoted in the notes.
    rho_threshold, target : float

    Returns
    -------
    list of dict
        Keys ``key``, ``section``, ``paper``, ``measured``, ``verdict``, ``note`` (the
        fields of :class:`topotrack.report.Claim`).
    """
    rows = check_records(rows, "rows", min_size=1, keys=(
        "condition", "family", "features", "model", "error_mean", "error_wilson_low",
        "error_wilson_high"))
    check_record(agreement, "agreement")
    if separability is not None:
        check_record(separability, "separability")
    rho_threshold = check_real(rho_threshold, "rho_threshold", minimum=-1.0, maximum=1.0)
    target = check_probability(target, "target")
    conditions = list(dict.fromkeys(r["condition"] for r in rows))
    separability = separability or {}

    def sep_note(name):
        sep = separability.get(name)
        if not sep:
            return ""
        best = min(sep, key=sep.get)
        return f"{name}: best single driver parameter {best} errs {100 * sep[best]:.1f} %"

    speed_flags, speed_parts, speed_notes = [], [], []
    comb_flags, comb_parts = [], []
    best_flags, best_parts = [], []
    for name in conditions:
        have = {r["features"] for r in rows if r["condition"] == name and r["family"] == "bins"}
        best = _best(rows, name)
        best_flags.append(best["error_mean"] < target)
        best_parts.append(f"{name}: {best['features']} ({best['model']}) {_pct(best)}")
        if {"speed", "acceleration", "turning"} <= have:
            speed = _best(rows, name, ("speed",))
            other = _best(rows, name, ("acceleration", "turning"))
            speed_flags.append(speed["error_mean"] <= other["error_mean"])
            speed_parts.append(f"{name}: speed {_pct(speed)}, {other['features']} {_pct(other)}")
            if speed["error_mean"] > other["error_mean"] and sep_note(name):
                speed_notes.append(sep_note(name))
        if "combined" in have:
            single = _best(rows, name, ("speed", "acceleration", "turning"))
            comb = _best(rows, name, ("combined",))
            overlap = (comb["error_wilson_low"] <= single["error_wilson_high"]
                       and single["error_wilson_low"] <= comb["error_wilson_high"])  # fmt: skip
            gain = single["error_mean"] - comb["error_mean"]
            comb_flags.append(gain >= 0 and overlap)
            comb_parts.append(
                f"{name}: combined {_pct(comb)} vs {single['features']} {_pct(single)}, "
                f"{100 * gain:+.1f} points{'' if overlap else ' (intervals apart)'}")
    bins_flags, bins_parts = [], []
    for (name, features), pairs in agreement.items():
        low = min(pairs, key=lambda p: p["rho"])
        bins_flags.append(low["rho"] >= rho_threshold)
        high = max(pairs, key=lambda p: p["rho"])
        bins_parts.append(
            f"{name} {features}: lowest rho {low['rho']:.2f} [{low['rho_low']:.2f}, "
            f"{low['rho_high']:.2f}] ({low['pair']}), highest {high['rho']:.2f} "
            f"({high['pair']}), {low['n_bins']} bins")  # fmt: skip
    partial = [n for n in conditions if not {"speed", "acceleration", "turning"} <= {
        r["features"] for r in rows if r["condition"] == n and r["family"] == "bins"}]
    return [
        {"key": "speed_best", "section": SECTION,
         "paper": "the speed function gives the best test error",
         "measured": "; ".join(speed_parts), "verdict": _overall(speed_flags),
         "note": ("where it fails another function separates better: " + "; ".join(speed_notes)
                  if speed_notes else "")
         + (f" Not testable on {', '.join(partial)} (not all three functions)."
            if partial else "")},
        {"key": "combined_marginal", "section": SECTION,
         "paper": "the combined features only marginally improve the test error",
         "measured": "; ".join(comb_parts), "verdict": _overall(comb_flags),
         "note": "holds where combined is no worse than the best single function and within "
                 "its Wilson interval"},
        {"key": "best_under_2pct", "section": SECTION,
         "paper": "the best test error is under 2 %",
         "measured": "; ".join(best_parts), "verdict": _overall(best_flags),
         "note": "the paper's setting is exact SUMO positions (the shipped condition)"},
        {"key": "same_bins", "section": SECTION,
         "paper": "the important bins are generally the same for each model",
         "measured": "; ".join(bins_parts), "verdict": _overall(bins_flags),
         "note": f"holds where every pair of models ranks the bins' class contrasts with "
                 f"Spearman rho >= {rho_threshold}"},
    ]  # fmt: skip
