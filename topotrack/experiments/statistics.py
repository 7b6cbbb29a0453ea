"""Statistics of trial tables: binomial intervals, paired comparisons, threshold crossings.

* :func:`wilson_interval`: the Wilson score interval of a success rate;
* :func:`summarize_trials`: success rate per level and tracker with its Wilson interval and
  the mean metrics;
* :func:`paired_comparison`: the paired 2x2 table per level, McNemar's exact test
  (:func:`mcnemar_exact`) and Newcombe's interval for the paired difference of success rates
  (:func:`newcombe_paired_interval`);
* :func:`threshold_crossing`: for each tracker the level at which its success rate falls
  below a threshold, with a bootstrap interval over trials.

They read the flat records of :func:`~topotrack.experiments.sweep.monte_carlo` (any table of
dicts with the named keys) and return lists of dict records.
"""

from __future__ import annotations

import math
from numbers import Integral

import numpy as np
from scipy import stats

from topotrack._validation import (
    ParameterError,
    check_integer,
    check_probability,
    check_records,
    check_seed,
)

__all__ = [
    "mcnemar_exact",
    "newcombe_paired_interval",
    "paired_comparison",
    "crossing_ratio",
    "summarize_trials",
    "threshold_crossing",
    "wilson_interval",
]


def wilson_interval(rate, n, *, confidence=0.95):
    """Wilson score interval of a binomial proportion ``rate`` observed over ``n`` trials.

    .. math::

        \\frac{\\hat p + \\frac{z^2}{2n} \\pm z \\sqrt{\\frac{\\hat p(1-\\hat p)}{n}
            + \\frac{z^2}{4n^2}}}{1 + \\frac{z^2}{n}}

    with :math:`z` the two-sided normal quantile of ``confidence``; ``rate`` in [0, 1],
    ``n`` an integer >= 1, ``confidence`` in (0, 1).

    Examples
    --------
    >>> np.round(wilson_interval(0.02, 300), 4)
    array([0.0092, 0.0429])
    """
    rate = check_probability(rate, "rate")
    n = check_integer(n, "n", minimum=1)
    confidence = check_probability(confidence, "confidence", open_low=True, open_high=True)
    z = stats.norm.ppf(0.5 + confidence / 2)
    centre = (rate + z**2 / (2 * n)) / (1 + z**2 / n)
    half = z * np.sqrt(rate * (1 - rate) / n + z**2 / (4 * n**2)) / (1 + z**2 / n)
    # The interval always contains the rate; at a rate of 0 or 1 round-off could miss it by 1e-18.
    return np.array([min(centre - half, rate), max(centre + half, rate)])


def _key(value, name):
    """``value`` if it is a record key (a non-empty str)."""
    if not isinstance(value, str) or not value:
        raise ParameterError(f"{name} must be a record key (a non-empty str), got "
                             f"{type(value).__name__} {value!r}")  # fmt: skip
    return value


def _by_keys(by):
    if not isinstance(by, str) and not (hasattr(by, "__iter__") and not isinstance(by, bytes)):
        raise ParameterError(f"by must be a record key or a sequence of them, got "
                             f"{type(by).__name__} {by!r}")  # fmt: skip
    keys = (by,) if isinstance(by, str) else tuple(by)
    if not keys:
        raise ValueError("by must name at least one record key")
    return tuple(_key(k, "by") for k in keys)


def _field(record, key):
    try:
        return record[key]
    except KeyError as err:
        raise ValueError(
            f"records must have the key {key!r}; a record has {sorted(record)}"
        ) from err


def _mean(values):
    values = [v for v in values if not (isinstance(v, float) and math.isnan(v))]
    return float(np.mean(values)) if values else math.nan


def summarize_trials(records, *, by="sigma_angle", outcome="correct", confidence=0.95):
    """Success rate per level and tracker, with its Wilson interval and the mean metrics.

    For the :math:`n` trials of one level and tracker, :math:`x` of them right,

    .. math::

        \\hat p = x / n, \\qquad
        \\hat p \\in [\\,L, U\\,] \\text{ (Wilson score interval at ``confidence``)},

    from :func:`~topotrack.experiments.evaluation.wilson_interval`. The paper
    shows "statistical error bars" without saying which; the Wilson interval
    stays inside [0, 1] and keeps its coverage near rates of 0 and 1, where the
    normal-approximation bar the paper may have used collapses to zero width.

    Parameters
    ----------
    records : list of dict
        From :func:`monte_carlo`.
    by : str or sequence of str, default="sigma_angle"
        The level key(s).
    outcome : str, default="correct"
        The boolean success key.
    confidence : float, default=0.95

    Returns
    -------
    list of dict
        In first-seen order of (level, tracker): the ``by`` keys, ``tracker``,
        ``n_trials``, ``n_correct``, ``success_rate``, ``success_low``,
        ``success_high``, and the means (NaN-free values only) of whichever of
        ``id_switches``, ``idf1``, ``position_rmse``, ``runtime`` are recorded;
        ``corrected_fraction`` and ``correction_time_median`` from
        ``correction_time`` (NaN where never corrected).

    Examples
    --------
    >>> rows = [{"sigma_angle": 1.0, "tracker": "k", "correct": c} for c in (1, 1, 1, 0)]
    >>> s = summarize_trials(rows)[0]
    >>> s["success_rate"], round(s["success_low"], 3), round(s["success_high"], 3)
    (0.75, 0.301, 0.954)
    """
    keys = _by_keys(by)
    outcome = _key(outcome, "outcome")
    confidence = check_probability(confidence, "confidence", open_low=True, open_high=True)
    records = check_records(records, min_size=1)
    groups = {}
    for r in records:
        group = tuple(_field(r, k) for k in keys) + (_field(r, "tracker"),)
        groups.setdefault(group, []).append(r)
    out = []
    for group, rows in groups.items():
        outcomes = [_field(r, outcome) for r in rows]
        bad = [v for v in outcomes if v not in (True, False)]
        if bad:
            raise ValueError(f"{outcome} must be boolean in every record; got {bad[0]!r}")
        n, x = len(outcomes), int(sum(bool(v) for v in outcomes))
        low, high = wilson_interval(x / n, n, confidence=confidence)
        row = dict(zip(keys, group[:-1], strict=True))
        row.update(
            tracker=group[-1],
            n_trials=n,
            n_correct=x,
            success_rate=x / n,
            success_low=float(low),
            success_high=float(high),
        )
        for key in ("id_switches", "idf1", "position_rmse", "runtime"):
            if key in rows[0]:
                row[f"{key}_mean"] = _mean([r[key] for r in rows])
        if "correction_time" in rows[0]:
            times = [r["correction_time"] for r in rows if not math.isnan(r["correction_time"])]
            row["corrected_fraction"] = len(times) / n
            row["correction_time_median"] = float(np.median(times)) if times else math.nan
        out.append(row)
    return out


def mcnemar_exact(b, c):
    """McNemar's exact two-sided p-value for the discordant counts ``b`` and ``c``.

    Under the null hypothesis that both trackers succeed equally often, each of
    the :math:`b + c` discordant pairs favours either tracker with probability
    1/2, so

    .. math::

        p = \\min\\Bigl(1,\\; 2 \\sum_{i=0}^{\\min(b,c)} \\binom{b+c}{i} 2^{-(b+c)}\\Bigr),

    computed with :func:`scipy.stats.binomtest`; :math:`p = 1` when there is no
    discordant pair.

    Examples
    --------
    >>> round(mcnemar_exact(1, 9), 4)
    0.0215
    """
    for name, value in (("b", b), ("c", c)):
        if isinstance(value, bool) or not isinstance(value, Integral) or value < 0:
            raise ValueError(f"{name} must be a non-negative integer count; got {value!r}")
    b, c = int(b), int(c)
    if b + c == 0:
        return 1.0
    return float(stats.binomtest(int(b), int(b + c), 0.5, alternative="two-sided").pvalue)


def newcombe_paired_interval(a, b, c, d, *, confidence=0.95):
    """Newcombe's interval for a paired difference of proportions :math:`p_2 - p_1`.

    For the paired table (:math:`a`: both right, :math:`b`: only the first,
    :math:`c`: only the second, :math:`d`: neither, :math:`n` their sum),
    :math:`p_1 = (a+b)/n`, :math:`p_2 = (a+c)/n`, :math:`\\hat\\Delta = p_2 - p_1
    = (c-b)/n`, with Wilson intervals :math:`[l_i, u_i]` for :math:`p_i`,

    .. math::

        L = \\hat\\Delta - \\sqrt{(p_2-l_2)^2 - 2\\phi(p_2-l_2)(u_1-p_1) + (u_1-p_1)^2},\\\\
        U = \\hat\\Delta + \\sqrt{(u_2-p_2)^2 - 2\\phi(u_2-p_2)(p_1-l_1) + (p_1-l_1)^2},

    where :math:`\\phi` is the correlation of the table with Newcombe's
    continuity correction: :math:`\\phi = C/\\sqrt{(a+b)(c+d)(a+c)(b+d)}`, with
    :math:`C = ad - bc - n/2` if :math:`ad - bc > n/2`, :math:`C = ad - bc` if it
    is negative, else 0 (and :math:`\\phi = 0` when a margin is empty). Newcombe
    (1998), "Improved confidence intervals for the difference between binomial
    proportions based on paired data", Stat. Med. 17, method 10.

    Returns
    -------
    (2,) ndarray
        ``[L, U]``.

    Examples
    --------
    >>> np.round(newcombe_paired_interval(14, 0, 5, 22), 4)
    array([0.0115, 0.2265])
    """
    counts = (a, b, c, d)
    for name, value in zip("abcd", counts, strict=True):
        if isinstance(value, bool) or not isinstance(value, Integral) or value < 0:
            raise ValueError(f"{name} must be a non-negative integer count; got {value!r}")
    a, b, c, d = (int(v) for v in counts)  # Python ints: NumPy's small ones overflow in a + b
    confidence = check_probability(confidence, "confidence", open_low=True, open_high=True)
    n = a + b + c + d
    if n == 0:
        raise ValueError("the paired table must hold at least one pair; got a=b=c=d=0")
    p1, p2 = (a + b) / n, (a + c) / n
    l1, u1 = wilson_interval(p1, n, confidence=confidence)
    l2, u2 = wilson_interval(p2, n, confidence=confidence)
    margins = float(a + b) * (c + d) * (a + c) * (b + d)
    cross = float(a * d - b * c)
    corrected = cross - n / 2 if cross > n / 2 else (cross if cross < 0 else 0.0)
    phi = corrected / math.sqrt(margins) if margins > 0 else 0.0
    delta = p2 - p1
    low = delta - math.sqrt(
        max((p2 - l2) ** 2 - 2 * phi * (p2 - l2) * (u1 - p1) + (u1 - p1) ** 2, 0.0)
    )
    high = delta + math.sqrt(
        max((u2 - p2) ** 2 - 2 * phi * (u2 - p2) * (p1 - l1) + (p1 - l1) ** 2, 0.0)
    )
    return np.array([low, high])


def _paired_outcomes(records, keys, baseline, treatment, outcome):
    """``{level: {seed: {tracker: bool}}}`` for the two trackers."""
    levels = {}
    for r in records:
        tracker = _field(r, "tracker")
        if tracker not in (baseline, treatment):
            continue
        level = tuple(_field(r, k) for k in keys)
        unit = _field(r, "seed")
        slot = levels.setdefault(level, {}).setdefault(unit, {})
        if tracker in slot:
            raise ValueError(
                f"two records of tracker {tracker!r} for seed {unit} at "
                f"{dict(zip(keys, level, strict=True))}"
            )
        slot[tracker] = bool(_field(r, outcome))
    if not levels:
        raise ValueError(f"records hold no tracker named {baseline!r} or {treatment!r}")
    for level, units in levels.items():
        for unit, slot in units.items():
            if len(slot) != 2:
                lacking = treatment if baseline in slot else baseline
                raise ValueError(
                    f"seed {unit} at {dict(zip(keys, level, strict=True))} has no {lacking!r} "
                    "record: trials must be paired"
                )
    return levels


def paired_comparison(
    records, *, by="sigma_angle", baseline="kinematic", treatment="behavior", outcome="correct",
    confidence=0.95,
):
    """Per level: the paired table of two trackers, McNemar's exact test, the difference.

    Trials are paired by ``seed`` (the same truth and measurements for both).
    With :math:`b` the trials only ``baseline`` got right and :math:`c` those
    only ``treatment`` got right, the difference of success rates is
    :math:`(c - b)/n` with :func:`newcombe_paired_interval`, and
    :func:`mcnemar_exact` tests it.

    Returns
    -------
    list of dict
        Per level, in first-seen order: the ``by`` keys, ``n_pairs``,
        ``both``, ``baseline_only``, ``treatment_only``, ``neither``,
        ``difference``, ``difference_low``, ``difference_high``, ``mcnemar_p``.

    Examples
    --------
    >>> rows = [{"sigma_angle": 1, "seed": s, "tracker": t, "correct": ok}
    ...         for s, (k, b) in enumerate([(1, 1), (0, 1), (0, 1), (1, 0)])
    ...         for t, ok in (("kinematic", k), ("behavior", b))]
    >>> r = paired_comparison(rows)[0]
    >>> r["baseline_only"], r["treatment_only"], r["difference"], r["mcnemar_p"]
    (1, 2, 0.25, 1.0)
    """
    keys = _by_keys(by)
    baseline, treatment = _key(baseline, "baseline"), _key(treatment, "treatment")
    outcome = _key(outcome, "outcome")
    confidence = check_probability(confidence, "confidence", open_low=True, open_high=True)
    records = check_records(records, min_size=1)
    out = []
    for level, units in _paired_outcomes(records, keys, baseline, treatment, outcome).items():
        table = np.zeros((2, 2), dtype=int)  # [baseline right?][treatment right?]
        for slot in units.values():
            table[int(not slot[baseline]), int(not slot[treatment])] += 1
        a, b, c, d = int(table[0, 0]), int(table[0, 1]), int(table[1, 0]), int(table[1, 1])
        n = a + b + c + d
        low, high = newcombe_paired_interval(a, b, c, d, confidence=confidence)
        row = dict(zip(keys, level, strict=True))
        row.update(
            n_pairs=n,
            both=a,
            baseline_only=b,
            treatment_only=c,
            neither=d,
            difference=(c - b) / n,
            difference_low=float(low),
            difference_high=float(high),
            mcnemar_p=mcnemar_exact(b, c),
        )
        out.append(row)
    return out


def _crossings(levels, rates, threshold):
    """First crossing below ``threshold`` of each row of ``rates`` over increasing ``levels``.

    ``rates`` has shape (..., n_levels). Linear interpolation between the last
    level at or above the threshold and the first below it; ``-inf`` if the
    first level is already below, ``+inf`` if no level is.
    """
    below = rates < threshold
    first = np.argmax(below, axis=-1)
    none = ~below.any(axis=-1)
    j = np.maximum(first, 1)
    r_hi = np.take_along_axis(rates, (j - 1)[..., None], axis=-1)[..., 0]
    r_lo = np.take_along_axis(rates, j[..., None], axis=-1)[..., 0]
    x_hi, x_lo = levels[j - 1], levels[j]
    with np.errstate(divide="ignore", invalid="ignore"):
        x = x_hi + (r_hi - threshold) / (r_hi - r_lo) * (x_lo - x_hi)
    x = np.where(first == 0, -np.inf, x)
    return np.where(none, np.inf, x)


def _bootstrap_crossings(records, *, level, threshold, outcome, n_boot, confidence, seed):
    """Each tracker's crossing and its bootstrap replicates, the trials resampled jointly.

    Returns ``(trackers, n_trials, point (n_trackers,), boot (n_trackers, n_boot))``; every
    replicate draws the same trial seeds for every tracker (a paired bootstrap).
    """
    level, outcome = _key(level, "level"), _key(outcome, "outcome")
    threshold = check_probability(threshold, "threshold", open_low=True)
    n_boot = check_integer(n_boot, "n_boot", minimum=1)
    confidence = check_probability(confidence, "confidence", open_low=True, open_high=True)
    records = check_records(records, min_size=1)
    trackers = list(dict.fromkeys(_field(r, "tracker") for r in records))
    xs = sorted({float(_field(r, level)) for r in records})
    if len(xs) < 2:
        raise ValueError(f"records need at least two {level!r} levels for a crossing, got {xs}")
    units = sorted({_field(r, "seed") for r in records})
    x_index = {x: j for j, x in enumerate(xs)}
    u_index = {u: k for k, u in enumerate(units)}
    cube = np.full((len(trackers), len(xs), len(units)), -1, dtype=np.int8)
    for r in records:
        t = trackers.index(r["tracker"])
        cube[t, x_index[float(r[level])], u_index[r["seed"]]] = bool(_field(r, outcome))
    if (cube < 0).any():
        raise ValueError(
            "every tracker needs a record for every (level, seed): the bootstrap resamples "
            "whole trials"
        )
    levels = np.array(xs)
    rng = np.random.default_rng(check_seed(seed, generator=False))
    draws = rng.integers(0, len(units), size=(n_boot, len(units)))
    outcomes = cube.astype(float)
    point = _crossings(levels, outcomes.mean(axis=2), threshold)
    boot = np.stack([_crossings(levels, outcomes[t][:, draws].mean(axis=-1).T, threshold)
                     for t in range(len(trackers))])
    return trackers, len(units), point, boot


def crossing_ratio(records, *, treatment="behavior", baseline="kinematic", level="sigma_angle",
                   threshold=0.7, outcome="correct", n_boot=1000, confidence=0.95, seed=0):
    r"""How much more noise ``treatment`` tolerates: the ratio of the two threshold crossings.

    :math:`\rho = x_{\text{treatment}} / x_{\text{baseline}}` with :math:`x` the level at which
    the success rate falls below ``threshold`` (:func:`threshold_crossing`), and its
    percentile interval from the paired bootstrap over trials (both trackers' crossings from
    the same resampled trials). Infinite or negative crossings give infinite or NaN ratios.

    Returns
    -------
    dict
        ``treatment``, ``baseline``, ``threshold``, ``ratio``, ``ratio_low``, ``ratio_high``,
        ``n_trials``, ``n_boot``.

    Examples
    --------
    >>> rows = [{"sigma_angle": x, "seed": s, "tracker": t, "correct": s < n}
    ...         for x, k, b in ((1.0, 10, 10), (2.0, 5, 9), (4.0, 0, 2))
    ...         for t, n in (("kinematic", k), ("behavior", b)) for s in range(10)]
    >>> round(crossing_ratio(rows, n_boot=100)["ratio"], 3)  # 2.571 / 1.6
    1.607
    """
    treatment, baseline = _key(treatment, "treatment"), _key(baseline, "baseline")
    trackers, n_units, point, boot = _bootstrap_crossings(
        records, level=level, threshold=threshold, outcome=outcome, n_boot=n_boot,
        confidence=confidence, seed=seed)
    for name in (treatment, baseline):
        if name not in trackers:
            raise ValueError(f"records have no tracker {name!r}; they have {trackers}")
    a, b = trackers.index(treatment), trackers.index(baseline)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = point[a] / point[b]
        reps = boot[a] / boot[b]
    tail = (1 - confidence) / 2
    low, high = np.quantile(reps, [tail, 1 - tail], method="inverted_cdf")
    return {"treatment": treatment, "baseline": baseline, "threshold": float(threshold),
            "ratio": float(ratio), "ratio_low": float(low), "ratio_high": float(high),
            "n_trials": n_units, "n_boot": int(check_integer(n_boot, "n_boot", minimum=1))}


def threshold_crossing(
    records, *, level="sigma_angle", threshold=0.9, outcome="correct", n_boot=1000,
    confidence=0.95, seed=0,
):
    """For each tracker, the level at which its success rate first falls below ``threshold``.

    With the success rates :math:`\\hat p_j` at the increasing levels
    :math:`x_j`, the crossing is interpolated linearly between the last level
    still at or above the threshold :math:`\\tau` and the first below it,

    .. math::

        x^* = x_{j-1} + \\frac{\\hat p_{j-1} - \\tau}{\\hat p_{j-1} - \\hat p_j}
              (x_j - x_{j-1}),
        \\qquad j = \\min\\{\\, j : \\hat p_j < \\tau \\,\\},

    :math:`-\\infty` if the lowest level is already below and :math:`+\\infty`
    if no level is (the crossing lies outside the grid). Its interval is the
    percentile bootstrap over trials: ``n_boot`` resamples of the trial seeds
    with replacement, the same resample for every level and tracker (the
    trials are paired across both), drawn from ``seed``.

    Returns
    -------
    list of dict
        One per tracker: ``tracker``, ``threshold``, ``level`` (the key),
        ``crossing``, ``crossing_low``, ``crossing_high``, ``n_trials``,
        ``n_boot``. Infinite bounds mean beyond the grid.

    Examples
    --------
    >>> rows = [{"sigma_angle": x, "seed": s, "tracker": "k", "correct": s < n}
    ...         for x, n in ((1.0, 10), (2.0, 8), (3.0, 2)) for s in range(10)]
    >>> r = threshold_crossing(rows, n_boot=200)[0]
    >>> r["crossing"], bool(r["crossing_low"] <= 1.5 <= r["crossing_high"])
    (1.5, True)
    """
    trackers, n_units, point, boot = _bootstrap_crossings(
        records, level=level, threshold=threshold, outcome=outcome, n_boot=n_boot,
        confidence=confidence, seed=seed)
    out = []
    tail = (1 - confidence) / 2
    for t, tracker in enumerate(trackers):
        low, high = np.quantile(boot[t], [tail, 1 - tail], method="inverted_cdf")
        out.append(
            {
                "tracker": tracker,
                "threshold": float(threshold),
                "level": level,
                "crossing": float(point[t]),
                "crossing_low": float(low),
                "crossing_high": float(high),
                "n_trials": n_units,
                "n_boot": n_boot,
            }
        )
    return out
