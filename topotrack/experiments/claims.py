"""The paper's claims checked against the tables the notebooks compute.

Each function takes what a notebook has just computed and returns
:class:`topotrack.report.Claim` records (the paper's words, our number with its
interval, a verdict, why) for :func:`topotrack.report.write_claims`.  The rules
that turn numbers into verdicts are written here, once, and stated in each
claim's note, so the reproduction report says how it judged.

Intervals of a mean over :math:`R` randomized runs are normal 95 % intervals
(in brackets, percent),
:math:`\\bar e \\pm 1.96\\, s / \\sqrt{R}`, with :math:`s` the standard
deviation over the runs.
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import (
    check_array,
    check_integer,
    check_positive,
    check_probability,
    check_real,
    check_record,
    check_records,
)
from topotrack.distances import check_matching
from topotrack.experiments.windows import error_grid
from topotrack.features import check_diagram
from topotrack.report import Claim

__all__ = ["association_claims", "case_study_claims", "observation_claims", "stability_claims",
           "window_claims"]

_Z95 = 1.959963984540054
_MODEL_NAMES = {
    "logistic": "logistic regression",
    "poisson": "Poisson",
    "multinomial": "multinomial",
}

_STABILITY_PAPER = (
    "There are then several different stability theorems [...] which state that, under very mild "
    "conditions, $W_p(D_0(f), D_0(g)) \\leq C \\lVert f - g \\rVert_{\\infty}$"
)


def stability_claims(table, *, diagram, noisy_diagram, matching, units="MPH"):
    """Claims of the paper's section "Stability" and of its figure ``noise``.

    Parameters
    ----------
    table : dict of str to ndarray
        From :func:`topotrack.experiments.stability.stability_curve`: ``noise``,
        ``sup_norm``, ``bottleneck``, ``wasserstein`` (order 2).
    diagram, noisy_diagram : (k, 2), (m, 2) ndarray
        :math:`D_0(f)` and :math:`D_0(g)` of the figure ``noise``.
    matching : (K, 3) ndarray
        Their optimal bottleneck matching, rows ``[i, j, d]`` with ``-1`` for the diagonal.
    units : str, default="MPH"
        Units of the function values.

    Returns
    -------
    list of Claim
        ``stability.bottleneck`` (:math:`p = \\infty`, :math:`C = 1`: the theorem of
        Cohen-Steiner, Edelsbrunner and Harer), ``stability.wasserstein``
        (:math:`p = 2`) and ``stability.noise_matching`` (the figure's caption).

    Notes
    -----
    The paper states the bound for every :math:`W_p` "under very mild conditions".
    For the bottleneck distance it holds with :math:`C = 1` for any two functions.
    For finite :math:`p` the known theorems (Cohen-Steiner et al. 2010) need
    Lipschitz functions and give a constant that grows with the Lipschitz constant,
    which noise makes unbounded; the ratio :math:`W_2 / \\lVert f-g \\rVert_\\infty`
    over the noisy copies shows it.
    """
    table = check_record(table, "table", keys=("noise", "sup_norm", "bottleneck", "wasserstein"))
    sup, d_b, w_2, noise = (check_array(table[k], f"table[{k!r}]", ndim=1, minimum=0.0)
                            for k in ("sup_norm", "bottleneck", "wasserstein", "noise"))
    diagram = check_diagram(diagram, name="diagram")
    noisy_diagram = check_diagram(noisy_diagram, name="noisy_diagram")
    matching = check_matching(matching, len(diagram), len(noisy_diagram), a_name="diagram",
                              b_name="noisy_diagram")
    if not (sup.shape == d_b.shape == w_2.shape == noise.shape) or sup.size == 0:
        raise ValueError("table must hold equally long, non-empty noise, sup_norm, bottleneck, "
                         "wasserstein columns")
    n = sup.size
    levels = f"noise σ {noise.min():g}-{noise.max():g} {units}"
    positive = sup > 0
    ratio_b = d_b[positive] / sup[positive]
    held = bool(np.all(d_b <= sup + 1e-12))
    claims = [
        Claim(
            key="stability.bottleneck",
            section="Sec. IV-C (Stability), p = inf",
            paper=_STABILITY_PAPER,
            measured=(
                f"d_B / ‖f − g‖∞ from {ratio_b.min():.2f} to {ratio_b.max():.2f}; "
                f"d_B ≤ ‖f − g‖∞ in {int(np.sum(d_b <= sup + 1e-12))} of {n} noisy copies "
                f"({levels})"
            ),
            verdict="holds" if held else "does not hold",
            note="for the bottleneck distance W∞ the theorem holds with C = 1 for any f, g "
            "(Cohen-Steiner, Edelsbrunner, Harer 2007)",
        )
    ]
    by_level = {lv: w_2[(noise == lv) & positive] / sup[(noise == lv) & positive]
                for lv in np.unique(noise)}
    means = {lv: float(np.mean(r)) for lv, r in by_level.items() if r.size}
    low, high = min(means), max(means)
    ratio_w = w_2[positive] / sup[positive]
    claims.append(
        Claim(
            key="stability.wasserstein",
            section="Sec. IV-C (Stability), p = 2",
            paper=_STABILITY_PAPER,
            measured=(
                f"W_2 / ‖f − g‖∞ from {ratio_w.min():.2f} to {ratio_w.max():.2f} over {n} "
                f"noisy copies; mean {means[low]:.2f} at σ = {low:g} {units}, "
                f"{means[high]:.2f} at {high:g} {units}"
            ),
            verdict="holds partly",
            note="no constant C works for every f, g at p = 2: each small noise dot adds to W_2; "
            "the theorems for finite p need Lipschitz f, g, which noise is not",
        )
    )
    life = noisy_diagram[:, 1] - noisy_diagram[:, 0]
    own = matching[(matching[:, 0] >= 0)]
    partners = own[:, 1].astype(int)
    matched = partners[partners >= 0]
    to_diagonal = np.setdiff1d(np.arange(len(noisy_diagram)), matched)
    top = np.argsort(-life, kind="stable")[: len(diagram)]
    caption_holds = matched.size == len(diagram) and set(matched) == set(top)
    small = life[to_diagonal].max() if to_diagonal.size else 0.0
    claims.append(
        Claim(
            key="stability.noise_matching",
            section="Sec. IV-C, fig:noise caption",
            paper="The optimal bijection $\\phi$ matches the high-persistence dots with each "
            "other, and the low-persistence red dots with the diagonal.",
            measured=(
                f"the {len(diagram)} dots of D_0(f) go to the {matched.size} most persistent of "
                f"the {len(noisy_diagram)} dots of D_0(g) (persistence >= "
                f"{life[matched].min():.1f} {units}); the other {to_diagonal.size} go to the "
                f"diagonal (persistence <= {small:.1f} {units})"
                if matched.size
                else f"no dot of D_0(f) is matched to a dot of D_0(g) ({len(noisy_diagram)} dots)"
            ),
            verdict="holds" if caption_holds else "does not hold",
            note="read off the optimal bottleneck matching of the figure's function and its "
            "noisy copy",
        )
    )
    return claims


def _interval(mean, std, n_runs):
    if n_runs < 2 or not np.isfinite(std):
        return f"{100 * mean:.1f} %"
    half = _Z95 * std / np.sqrt(n_runs)
    return f"{100 * mean:.1f} % [{100 * (mean - half):.1f}, {100 * (mean + half):.1f}]"


def window_claims(summary, *, tolerance=0.02, small=10):
    """Claims of the paper's window-length experiment (figures ``LRerr``, ``Perr``, ``Merr``).

    Parameters
    ----------
    summary : list of dict
        :func:`topotrack.experiments.windows.summarize_windows` of the
        train-length by test-length grid, every model over the same runs.
    tolerance : float, default=0.02
        How far (as an error rate) a training length may be above the best one at
        a test length and still count as "enough".
    small : int, default=10
        The longest training window that counts as "relatively small".

    Returns
    -------
    list of Claim
        ``window.train_small``: for each model, the shortest training length whose
        mean error is within ``tolerance`` of the best training length at every test
        length; holds if that is at most ``small`` for every model, partly for some.
        ``window.short_tests``: in how many rows (model, training length) the
        shortest test window has the largest mean error; holds if in all.
        ``window.std``: the standard deviations over the runs; the paper's bound
        holds only if every one is below :math:`10^{-28}`.
    """
    summary = check_records(summary, "summary", min_size=1, keys=(
        "model", "train_length", "test_length", "n_runs", "n_test", "error_mean", "error_std"))
    tolerance = check_real(tolerance, "tolerance", minimum=0.0)
    small = check_integer(small, "small", minimum=1)
    models = list(dict.fromkeys(r["model"] for r in summary))
    n_runs = min(r["n_runs"] for r in summary)
    n_test = summary[0]["n_test"]
    grids = {m: error_grid(summary, m) for m in models}
    spreads = {m: error_grid(summary, m, statistic="error_std") for m in models}
    lengths = grids[models[0]].train_lengths
    tests = grids[models[0]].test_lengths
    span = f"windows of {lengths[0]}-{lengths[-1]} values, {n_runs} runs"

    enough, parts = {}, []
    for m in models:
        values = grids[m].values
        best = np.nanmin(values, axis=0)
        # <= with a rounding allowance: a gap of exactly `tolerance` (e.g. 6 of 300 paths) counts.
        ok = [i for i in range(len(lengths)) if np.all(values[i] <= best + tolerance + 1e-9)]
        enough[m] = lengths[ok[0]] if ok else None
        first = values[0] - best
        worst = int(np.nanargmax(first))
        parts.append(
            f"{_MODEL_NAMES.get(m, m)} {enough[m] if ok else 'no length of the grid'} (trained "
            f"on {lengths[0]}: up to {100 * first[worst]:.2f} pp above the best training "
            f"length, at test length {tests[worst]})"
        )
    n_small = sum(1 for v in enough.values() if v is not None and v <= small)
    verdict = "holds" if n_small == len(models) else "holds partly" if n_small else "does not hold"
    claims = [
        Claim(
            key="window.train_small",
            section="Sec. V-C, fig:LRerr, fig:Perr, fig:Merr",
            paper="The clear takeaway is that training can be done on relatively small sizes",
            measured="shortest training length within "
            f"{100 * tolerance:.0f} pp of the best at every test length: " + "; ".join(parts),
            verdict=verdict,
            note=f"'relatively small' read as at most {small} values of the {span}; "
            f"{n_small} of {len(models)} models qualify",
        )
    ]

    rows, worst_rows, matched = 0, [], []
    for m in models:
        g, s = grids[m].values, spreads[m].values
        for i, a in enumerate(lengths):
            rows += 1
            if np.nanargmax(g[i]) != 0:
                worst_rows.append(f"{_MODEL_NAMES.get(m, m)} trained on {a}")
        first, last = 0, len(lengths) - 1
        if lengths[first] == tests[first] and lengths[last] == tests[-1]:
            matched.append(
                f"{_MODEL_NAMES.get(m, m)} {_interval(g[first, 0], s[first, 0], n_runs)} at "
                f"{tests[0]}, {_interval(g[last, -1], s[last, -1], n_runs)} at {tests[-1]}"
            )
    n_worst = rows - len(worst_rows)
    verdict = "holds" if not worst_rows else "holds partly" if n_worst else "does not hold"
    claims.append(
        Claim(
            key="window.short_tests",
            section="Sec. V-C, fig:LRerr, fig:Perr, fig:Merr",
            paper="but classification error always suffers in the low sampling regime",
            measured=(
                f"the shortest test window ({tests[0]} values) has the largest error in "
                f"{n_worst} of {rows} rows (model, training length)"
                + (f"; trained and tested at equal length: {'; '.join(matched)}" if matched else "")
            ),
            verdict=verdict,
            note="every row is worst at the shortest test window"
            if not worst_rows
            else "not always: a longer test window has the largest error for "
            + ", ".join(worst_rows),
        )
    )

    stds = np.concatenate([s.values.ravel() for s in spreads.values()])
    stds = stds[np.isfinite(stds)]
    if stds.size == 0:
        claims.append(
            Claim(
                key="window.std",
                section="Sec. V-C",
                paper="The estimated standard deviations of these errors over the 25 runs are "
                "all less than $10^{-28}$",
                measured=f"{n_runs} run: no spread",
                verdict="not testable",
                note="a standard deviation needs two runs or more",
            )
        )
        return claims
    below = int(np.sum(stds < 1e-28))
    claims.append(
        Claim(
            key="window.std",
            section="Sec. V-C",
            paper="The estimated standard deviations of these errors over the 25 runs are all "
            "less than $10^{-28}$",
            measured=(
                f"standard deviations over {n_runs} runs from {100 * stds.min():.1f} to "
                f"{100 * stds.max():.1f} pp ({below} of {stds.size} cells below 1e-28); one "
                f"of the {n_test} test paths moves an error by {100 / n_test:.2f} pp"
            ),
            verdict="holds" if below == stds.size else "does not hold",
            note="our runs redraw the split, the training order and the window positions; a "
            "spread below 1e-28 means identical errors in every run, which no redrawn split gives",
        )
    )
    return claims


_FIG26_PAPER = ("It is clear that association is better with topological features. In fact, "
                "topological features allow tracking to be successful at substantially higher "
                "levels of measurement noise.")


def _urad(x):
    if not np.isfinite(x):
        return "beyond the grid" if x > 0 else "below the grid"
    return f"{1e6 * x:.0f} µrad"


def case_study_claims(case, *, sigma_angle):
    """Claims of the case study (the paper's Figs. 23-25), from the selected trial's runs.

    Parameters
    ----------
    case : dict
        ``seed``, ``kinematic`` and ``behavior``: each tracker's :class:`TrialRun` of the trial
        picked by :func:`~topotrack.experiments.intersection_trial.select_case_trial`, or
        ``None`` for both runs if no seed of the search qualified; ``n_searched`` the number
        of seeds searched.
    sigma_angle : float
        The case study's angle noise (radians).
    """
    case = check_record(case, "case", keys=("seed", "kinematic", "behavior", "n_searched"))
    sigma_angle = check_positive(sigma_angle, "sigma_angle")
    kin, beh = case.get("kinematic"), case.get("behavior")
    if kin is None:
        return [Claim(
            key="case.corrects", section="Sec. VI, Figs. 23-25",
            paper=("MHT with topological features is able to correct the association error "
                   "when it updates the LLR after the intersection [...] Without topological "
                   "features the tracker could not correct itself."),
            measured=f"no trial among the {case['n_searched']} searched seeds at "
                     f"{1e6 * sigma_angle:.0f} µrad",
            verdict="does not hold",
            note="no seed where the kinematic tracker's final tracks are swapped and the "
                 "behavior tracker's right")]
    return [Claim(
        key="case.corrects", section="Sec. VI, Figs. 23-25",
        paper=("MHT with topological features is able to correct the association error when "
               "it updates the LLR after the intersection [...] Without topological features "
               "the tracker could not correct itself."),
        measured=(f"seed {case['seed']} at {1e6 * sigma_angle:.0f} µrad: without topology the "
                  f"final tracks are {kin.verdict.verdict} (P(right) {kin.p_right:.2f}); with "
                  f"topology {beh.verdict.verdict} (P(right) {beh.p_right:.2f}), "
                  f"{beh.correction_time:.1f} s after green"),
        verdict="holds",
        note="judged on each tracker's final best hypothesis's own track histories "
             "(measurement origins), the trial picked by a rule fixed in advance (the first "
             f"of {case['n_searched']} seeds where it happens)")]


def association_claims(summary, paired, ratio, *, threshold=0.7):
    """Claims of the Monte Carlo study (the paper's Fig. 26).

    Parameters
    ----------
    summary : list of dict
        :func:`~topotrack.experiments.statistics.summarize_trials` of the noise sweep.
    paired : list of dict
        :func:`~topotrack.experiments.statistics.paired_comparison` (kinematic = baseline).
    ratio : dict
        :func:`~topotrack.experiments.statistics.crossing_ratio` at ``threshold``.

    Returns
    -------
    list of Claim
        ``fig26.better`` (with topology right more often at every level from 250 µrad up,
        McNemar's exact p < 0.05 at each: holds; at some: partly; none: does not hold) and
        ``fig26.higher_noise`` (the noise at which success falls below ``threshold``: holds
        if the ratio is at least 1.5 with its interval above 1, partly if the interval is
        above 1 only).
    """
    summary = check_records(summary, "summary", keys=("n_trials",))
    paired = check_records(paired, "paired", keys=(
        "sigma_angle", "treatment_only", "baseline_only", "mcnemar_p", "difference",
        "difference_low", "difference_high"))
    ratio = check_record(ratio, "ratio", keys=("ratio", "ratio_low", "ratio_high"))
    threshold = check_probability(threshold, "threshold", open_low=True, open_high=True)
    high = [r for r in paired if r["sigma_angle"] >= 250e-6 - 1e-12]
    if not high:
        raise ValueError("paired must hold levels from 250 microradians up")
    wins = [r for r in high if r["treatment_only"] > r["baseline_only"] and r["mcnemar_p"] < 0.05]
    parts = "; ".join(f"{1e6 * r['sigma_angle']:.0f} µrad {r['difference']:+.2f} "
                      f"[{r['difference_low']:+.2f}, {r['difference_high']:+.2f}], "
                      f"p = {r['mcnemar_p']:.2g}" for r in high)
    better = "holds" if len(wins) == len(high) else ("holds partly" if wins else "does not hold")
    rho, lo, hi = ratio["ratio"], ratio["ratio_low"], ratio["ratio_high"]
    if np.isnan(rho) or np.isnan(lo):
        noisier = "not testable"  # the crossings, or some resamples' crossings, do not exist
    elif rho >= 1.5 and lo > 1:  # an infinite ratio: the treatment never falls below on the grid
        noisier = "holds"
    elif lo > 1:
        noisier = "holds partly"
    else:
        noisier = "does not hold"

    def times(x):
        return "beyond the grid" if x == np.inf else "undefined" if np.isnan(x) else f"{x:.2f}"

    where = (f"success falls below {threshold:.0%} at {times(rho)} times the noise "
             f"[{times(lo)}, {times(hi)}]")
    if rho == np.inf:
        where = (f"with topology success never falls below {threshold:.0%} on the grid; the "
                 f"ratio of the two crossings is at least {lo:.2f} (95 % lower bound)")
    if noisier == "not testable":
        where = ("the ratio of the two crossings is undefined: "
                 + ("" if np.isnan(rho) else "in some bootstrap resamples ")
                 + f"both trackers stay at or above {threshold:.0%} over the whole grid (or "
                 "both start below it), so neither crossing bounds the other; more trials "
                 "per level would define it")
    n = summary[0]["n_trials"] if summary else 0
    return [
        Claim(key="fig26.better", section="Sec. VI, Fig. 26", paper=_FIG26_PAPER.split(". ")[0]
              + ".", measured=f"paired difference of success rates (with - without): {parts}",
              verdict=better,
              note=f"{n} paired trials per level, verdict on the final track histories; "
                   "Newcombe 95 % intervals, McNemar's exact test (uncorrected) at each level "
                   "from 250 µrad up"),
        Claim(key="fig26.higher_noise", section="Sec. VI, Fig. 26",
              paper="topological features allow tracking to be successful at substantially "
                    "higher levels of measurement noise",
              measured=where,
              verdict=noisier,
              note="ratio of the two trackers' crossings, paired bootstrap over trials; "
                   "'substantially' read as at least 1.5 times with the interval above 1"),
    ]


def observation_claims(summary, first):
    """The claim of the observation-time study (beyond the paper; notebook 07).

    Parameters
    ----------
    summary : list of dict
        :func:`~topotrack.experiments.observation_time.observation_summary` rows.
    first : dict
        :func:`~topotrack.experiments.observation_time.first_sufficient_lead` at one noise
        level.

    Returns
    -------
    list of Claim
        ``observation.nears_oracle``: with enough observation before green the behavior
        tracker is wrong at most ``vs_oracle`` times as often as the oracle term and at most
        ``vs_kinematic`` times as often as the kinematic tracker (issue 27's goal): holds if a
        lead time of the grid reaches both, holds partly if one ratio is reached at some lead,
        does not hold otherwise.
    """
    summary = check_records(summary, "summary", min_size=1, keys=(
        "lead_time", "sigma_angle", "n_trials", "kinematic_right", "behavior_right",
        "oracle_right"))
    first = check_record(first, "first", keys=("sigma_angle", "lead", "lead_low", "lead_high",
                                               "vs_oracle", "vs_kinematic", "n_boot"))
    sigma = first["sigma_angle"]
    rows = sorted((r for r in summary if np.isclose(r["sigma_angle"], sigma, rtol=1e-9)),
                  key=lambda r: r["lead_time"])
    if not rows:
        raise ValueError(f"summary holds no row at first's sigma_angle {sigma!r}")
    a, k = first["vs_oracle"], first["vs_kinematic"]

    def wrong(r, t):
        return r["n_trials"] - r[f"{t}_right"]

    parts = "; ".join(f"{r['lead_time']:g} s: wrong {wrong(r, 'behavior')} (behavior), "
                      f"{wrong(r, 'oracle')} (oracle), {wrong(r, 'kinematic')} (kinematic)"
                      for r in rows)
    near_oracle = any(wrong(r, "behavior") <= a * wrong(r, "oracle") for r in rows)
    near_kin = any(wrong(r, "behavior") <= k * wrong(r, "kinematic") for r in rows)

    def secs(x):
        return "beyond the grid" if x == np.inf else f"{x:g} s"

    if np.isfinite(first["lead"]):
        verdict = "holds"
        when = (f"both first hold at {secs(first['lead'])} before green (95 % bootstrap "
                f"interval {secs(first['lead_low'])} to {secs(first['lead_high'])})")
    else:
        verdict = "holds partly" if (near_oracle or near_kin) else "does not hold"
        ceiling = [wrong(r, "oracle") / wrong(r, "kinematic") for r in rows
                   if wrong(r, "kinematic")]
        when = "no lead time of the grid reaches both" + (
            f"; the oracle term itself is wrong {min(ceiling):.2f}-{max(ceiling):.2f} x as "
            f"often as the kinematic tracker" if ceiling else "")
    n = rows[0]["n_trials"]
    return [Claim(
        key="observation.nears_oracle", section="beyond the paper (issue 27)",
        paper="the tracker \"estimated driver behavior before the intersection\" (how long it "
              "must watch before the light is not said)",
        measured=(f"{_urad(sigma)}, wrong trials of {n} per lead time: {parts}; {when}"),
        verdict=verdict,
        note=(f"goal: behavior wrong at most {a:g} x the oracle term (true labels at green) and "
              f"at most {k:g} x the kinematic tracker; {n} paired trials per cell, approach "
              f"lengthened with the lead time; interval over {first['n_boot']} resamples of "
              "the trial seeds"))]
