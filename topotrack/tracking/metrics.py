r"""Tracking metrics: CLEAR-MOT matching, identity switches, IDF1, intersection association.

Frames :math:`k = 1..K`; truth :math:`v` at :math:`p_v(k)`, track :math:`h` (when
reported) at :math:`\hat p_h(k)`; a pair may match when
:math:`\lVert p_v(k) - \hat p_h(k) \rVert \le d_{\max}` (``max_distance``).

* Per-frame matching follows CLEAR-MOT (Bernardin and Stiefelhagen 2008), as
  motmetrics does: a pair matched at the previous frame stays matched while it
  is within :math:`d_{\max}`; the rest are matched by minimum total distance
  (Hungarian). An identity switch is counted when truth :math:`v` is matched to
  a track other than the one it was last matched to.
* IDF1 (Ristani et al. 2016): truths and tracks are matched once for the whole
  run, maximizing the number of frames :math:`\mathrm{IDTP}` in which matched
  pairs are within :math:`d_{\max}`;
  :math:`\mathrm{IDF1} = 2\,\mathrm{IDTP} / (N_{\mathrm{truth}} + N_{\mathrm{track}})`,
  the denominators counting truth and track frames.

Those compare the tracker's per-scan *output* with truth by distance. What a multiple
hypothesis tracker finally *believes* is its best hypothesis's track histories: which
measurement each track took at each scan. :func:`history_verdict` judges an association
through an occlusion (the intersection) on those histories, by the measurements' true
origins: for each vehicle, the track that took most of its last ``n_last`` detections before
the occlusion must be the track that took most of its last ``n_last`` detections after it.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_increasing,
    check_integer,
    check_integer_array,
    check_node,
    check_positive,
    check_real,
)

__all__ = [
    "HistoryJudge",
    "HistoryVerdict",
    "TrackingMetrics",
    "association_correct",
    "detection_holders",
    "history_verdict",
    "track_history",
    "clear_mot_matches",
    "evaluate_tracking",
    "idf1",
    "track_frames",
]


def _sequence(value, name, what):
    """``value`` as a list if it is a sequence (not a str or a dict); ``what`` its items."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__"):
        raise ParameterError(f"{name} must be a sequence of {what}, got "
                             f"{type(value).__name__} {value!r:.60}")  # fmt: skip
    return list(value)


def _check_results(results):
    """``results`` as a list of ScanResults: each with ``tracks``, each track with
    ``track_id``, ``state`` and ``confirmed``."""
    results = _sequence(results, "results", "ScanResult")
    for k, r in enumerate(results):
        tracks = getattr(r, "tracks", None)
        if isinstance(tracks, (str, bytes)) or not hasattr(tracks, "__iter__"):
            raise ParameterError(f"results must be ScanResults (with tracks), got "
                                 f"{type(r).__name__} {r!r:.60} at index {k}")  # fmt: skip
        for t in tracks:
            missing = [a for a in ("track_id", "state", "confirmed") if not hasattr(t, a)]
            if missing:
                raise ParameterError(f"results' tracks must be TrackReports (track_id, state, "
                                     f"confirmed), got {type(t).__name__} without "
                                     f"{', '.join(missing)} at scan {k}")  # fmt: skip
    return results


def _check_positions(frames, name):
    """Every position of ``frames`` a pair of finite real numbers."""
    pos = [p for fr in frames for p in fr.values()]
    if not pos:
        return
    try:
        stacked = np.array([np.asarray(p) for p in pos])
    except ValueError:
        stacked = None
    if stacked is None or stacked.shape != (len(pos), 2):
        raise ParameterError(f"{name} must be positions (x, y), got "
                             f"{next(p for p in pos if np.shape(p) != (2,))!r:.60}")
    check_array(stacked, name)


def track_frames(results, *, confirmed_only=True):
    """Per scan, ``{track_id: (x, y)}`` of the best hypothesis's tracks.

    ``results`` are :class:`~topotrack.tracking.ScanResult` s (each track's ``state`` begins
    with its position, finite); ``confirmed_only`` keeps the confirmed tracks only.
    """
    results = _check_results(results)
    confirmed_only = check_bool(confirmed_only, "confirmed_only")
    raw = [{t.track_id: t.state[:2] for t in r.tracks if t.confirmed or not confirmed_only}
           for r in results]
    _check_positions(raw, "results' track states")
    return [{h: np.asarray(p, dtype=float) for h, p in fr.items()} for fr in raw]


def _check(truth, frames, max_distance):
    frames = _sequence(frames, "frames", "dicts {track_id: (x, y)}")
    for k, fr in enumerate(frames):
        if not isinstance(fr, dict):
            raise ParameterError(f"frames must be dicts {{track_id: (x, y)}}, got "
                                 f"{type(fr).__name__} {fr!r:.60} at index {k}")  # fmt: skip
    _check_positions(frames, "frames' positions")
    truth = check_array(truth, "truth", allow_nan=True)
    if truth.ndim != 3 or truth.shape[2] != 2 or truth.shape[1] != len(frames):
        raise ParameterError(
            f"truth must have shape (n_truth, {len(frames)}, 2) for {len(frames)} frames, "
            f"got {truth.shape}"
        )
    check_positive(max_distance, "max_distance")
    return truth, frames


def clear_mot_matches(truth, frames, *, max_distance):
    """CLEAR-MOT matching.

    Parameters
    ----------
    truth : (n_truth, K, 2) array
        Truth positions at the K frames (NaN where a truth is absent).
    frames : list of K dicts
        ``{track_id: (2,) position}`` per frame.
    max_distance : float

    Returns
    -------
    matches : (K, n_truth) int array
        The track id matched to each truth at each frame, -1 for none.
    switches : int

    Examples
    --------
    >>> truth = np.array([[[0.0, 0.0], [1.0, 0.0]]])
    >>> m, s = clear_mot_matches(truth, [{7: [0.1, 0.0]}, {8: [1.0, 0.2]}], max_distance=1.0)
    >>> m.tolist(), s
    ([[7], [8]], 1)
    """
    truth, frames = _check(truth, frames, max_distance)
    n = truth.shape[0]
    K = len(frames)
    matches = np.full((K, n), -1, dtype=int)
    previous = {}  # truth -> track at the previous frame
    last = {}  # truth -> last track ever matched
    switches = 0
    for k, fr in enumerate(frames):
        ids = list(fr)
        pos = np.array([fr[i] for i in ids], dtype=float).reshape(-1, 2)
        present = [v for v in range(n) if np.all(np.isfinite(truth[v, k]))]
        D = np.full((n, len(ids)), np.inf)
        for v in present:
            d = np.linalg.norm(pos - truth[v, k], axis=1)
            D[v, d <= max_distance] = d[d <= max_distance]
        used_v, used_h = set(), set()
        for v, h in previous.items():
            if h in fr and v in present and np.isfinite(D[v, ids.index(h)]):
                matches[k, v] = h
                used_v.add(v)
                used_h.add(h)
        rv = [v for v in present if v not in used_v]
        rh = [j for j, h in enumerate(ids) if h not in used_h]
        if rv and rh:
            sub = D[np.ix_(rv, rh)]
            big = 1e6 * (1.0 + max_distance)
            rows, cols = linear_sum_assignment(np.where(np.isfinite(sub), sub, big))
            for a, b in zip(rows, cols, strict=True):
                if np.isfinite(sub[a, b]):
                    matches[k, rv[a]] = ids[rh[b]]
        previous = {}
        for v in range(n):
            h = int(matches[k, v])
            if h >= 0:
                if v in last and last[v] != h:
                    switches += 1
                last[v] = h
                previous[v] = h
    return matches, switches


def _idtp_matrix(truth, frames, max_distance):
    ids = sorted({h for fr in frames for h in fr})
    col = {h: j for j, h in enumerate(ids)}
    M = np.zeros((truth.shape[0], len(ids)))
    for k, fr in enumerate(frames):
        for h, p in fr.items():
            d = np.linalg.norm(truth[:, k] - np.asarray(p, dtype=float), axis=1)
            M[np.isfinite(d) & (d <= max_distance), col[h]] += 1
    return M, ids


def idf1(truth, frames, *, max_distance):
    """IDF1 and the global truth -> track id matching ``{truth: track}``.

    Examples
    --------
    >>> truth = np.array([[[0.0, 0.0], [1.0, 0.0]]])
    >>> score, match = idf1(truth, [{7: [0.1, 0.0]}, {8: [1.0, 0.2]}], max_distance=1.0)
    >>> score, match
    (0.5, {0: 7})
    """
    truth, frames = _check(truth, frames, max_distance)
    M, ids = _idtp_matrix(truth, frames, max_distance)
    n_truth = int(np.sum(np.all(np.isfinite(truth), axis=2)))
    n_track = sum(len(fr) for fr in frames)
    if n_truth + n_track == 0:
        return 1.0, {}
    if M.size == 0:
        return 0.0, {}
    rows, cols = linear_sum_assignment(-M)
    idtp = float(M[rows, cols].sum())
    match = {int(r): ids[c] for r, c in zip(rows, cols, strict=True) if M[r, c] > 0}
    return 2.0 * idtp / (n_truth + n_track), match


def association_correct(matches, frame_times, t_intersection):
    """Per truth, whether the track holding it at the last matched frame before
    ``t_intersection`` also holds it at its last matched frame of the run.

    A truth never matched before (or after) the intersection counts as wrong.

    Examples
    --------
    >>> m = np.array([[3, 4], [3, 4], [4, 3]])
    >>> association_correct(m, [0.0, 1.0, 2.0], 0.5).tolist()
    [False, False]
    """
    matches = check_integer_array(matches, "matches", ndim=2, minimum=-1)
    t = check_increasing(frame_times, "frame_times")
    if t.shape != (matches.shape[0],):
        raise ValueError(
            f"frame_times must have shape ({matches.shape[0]},) (one time per row of matches "
            f"{matches.shape}), got {t.shape}"
        )
    t_intersection = check_real(t_intersection, "t_intersection")
    out = np.zeros(matches.shape[1], dtype=bool)
    for v in range(matches.shape[1]):
        before = np.flatnonzero((t < t_intersection) & (matches[:, v] >= 0))
        after = np.flatnonzero((t >= t_intersection) & (matches[:, v] >= 0))
        if before.size and after.size:
            out[v] = matches[before[-1], v] == matches[after[-1], v]
    return out


@dataclass(frozen=True, repr=False)
class TrackingMetrics:
    """Summary of one run (see :func:`evaluate_tracking`).

    Its repr gives the scores and the shape of ``matches`` (one row per scan), not the array.
    """

    idf1: float
    id_switches: int
    position_rmse: float
    false_tracks: int
    missed_truths: int
    missed_frames: int
    false_frames: int
    association_correct: np.ndarray | None
    matches: np.ndarray

    def __repr__(self):
        correct = (None if self.association_correct is None
                   else np.asarray(self.association_correct).tolist())  # fmt: skip
        return (f"TrackingMetrics(idf1={self.idf1:.3f}, id_switches={self.id_switches}, "
                f"position_rmse={self.position_rmse:.3f}, false_tracks={self.false_tracks}, "
                f"missed_truths={self.missed_truths}, missed_frames={self.missed_frames}, "
                f"false_frames={self.false_frames}, association_correct={correct}, "
                f"matches=<array of {len(self.matches)} scans x {np.shape(self.matches)[-1]} "
                "truths>)")


def evaluate_tracking(*, truth_times, truth_positions, results, max_distance=5.0,
                      t_intersection=None, confirmed_only=True):
    """All metrics of a tracker run against truth.

    Truth (``truth_times`` (T,), ``truth_positions`` (n, T, 2 or 3)) is linearly
    interpolated to the scan times (NaN outside its time span; a NaN position marks a truth
    absent at that time). False tracks are track ids never matched to a truth; missed truths
    are truths never matched. ``truth_times`` must be finite and strictly increasing, and
    ``results`` hold at least one scan, in increasing time: a run without scans is refused
    rather than scored (IDF1 has no frames to count).

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> res = [NS(time=0.0, tracks=[NS(track_id=1, state=np.zeros(4), confirmed=True)])]
    >>> m = evaluate_tracking(truth_times=[0.0, 1.0], truth_positions=np.zeros((1, 2, 2)),
    ...                       results=res)
    >>> m.idf1, m.id_switches, m.false_tracks
    (1.0, 0, 0)
    """
    tt = check_increasing(truth_times, "truth_times")
    tp = check_array(truth_positions, "truth_positions", ndim=3, allow_nan=True)
    if tp.shape[1] != tt.size or tp.shape[2] not in (2, 3):
        raise ParameterError(f"truth_positions must have shape (n, {tt.size}, 2 or 3) for "
                             f"{tt.size} truth times, got shape {tp.shape}")  # fmt: skip
    results = _check_results(results)
    if len(results) == 0:
        raise ParameterError(
            "results must hold the ScanResult of at least one scan (an empty run has nothing "
            f"to score), got {results!r:.60}"
        )
    times = check_increasing([getattr(r, "time", None) for r in results], "results' scan times")
    max_distance = check_positive(max_distance, "max_distance")
    if t_intersection is not None:
        check_real(t_intersection, "t_intersection")
    check_bool(confirmed_only, "confirmed_only")
    truth = np.full((tp.shape[0], len(times), 2), np.nan)
    inside = (times >= tt[0] - 1e-9) & (times <= tt[-1] + 1e-9)
    for v in range(tp.shape[0]):
        for c in range(2):
            truth[v, inside, c] = np.interp(times[inside], tt, tp[v, :, c])
    frames = track_frames(results, confirmed_only=confirmed_only)
    matches, switches = clear_mot_matches(truth, frames, max_distance=max_distance)
    score, _ = idf1(truth, frames, max_distance=max_distance)
    err = [np.linalg.norm(frames[k][h] - truth[v, k])
           for k in range(len(frames)) for v, h in enumerate(matches[k]) if h >= 0]
    all_ids = {h for fr in frames for h in fr}
    matched_ids = {int(h) for h in matches.ravel() if h >= 0}
    present = np.all(np.isfinite(truth), axis=2).T  # (K, n)
    n_matched = int(np.sum(matches >= 0))
    return TrackingMetrics(
        idf1=score,
        id_switches=switches,
        position_rmse=float(np.sqrt(np.mean(np.square(err)))) if err else float("nan"),
        false_tracks=len(all_ids - matched_ids),
        missed_truths=int(np.sum(np.all(matches < 0, axis=0))),
        missed_frames=int(np.sum(present)) - n_matched,
        false_frames=sum(len(fr) for fr in frames) - n_matched,
        association_correct=None if t_intersection is None
        else association_correct(matches, times, t_intersection),
        matches=matches,
    )


# --------------------------------------------------------- verdicts on track histories


def track_history(node):
    """``(times, rows)`` of a track node's chain, oldest first: each scan's measurement row.

    ``rows[i]`` is the row of the scan at ``times[i]`` that the track took, -1 for a miss
    (:class:`~topotrack.tracking.mht.TrackNode`'s ``measurement``; its ``parent`` is the
    track's previous scan).

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> a = NS(time=0.0, measurement=2, parent=None)
    >>> track_history(NS(time=0.5, measurement=-1, parent=NS(time=0.25, measurement=0, parent=a)))
    ([0.0, 0.25, 0.5], [2, 0, -1])
    """
    check_node(node, "node")
    times, rows = [], []
    while node is not None:
        times.append(float(node.time))
        rows.append(int(node.measurement))
        node = node.parent
    return times[::-1], rows[::-1]


def _check_tracks(tracks):
    """One hypothesis's tracks: a sequence of track nodes with ids."""
    tracks = _sequence(tracks, "tracks", "track nodes")
    for i, node in enumerate(tracks):
        check_node(node, f"tracks[{i}]")
        if not hasattr(node, "track_id"):
            raise ParameterError(f"tracks[{i}] must be a track node with a track_id, got "
                                 f"{type(node).__name__} {node!r:.60}")  # fmt: skip
    return tracks


def _check_scans(scans):
    """The scans of a run (at least one): each with a finite ``time`` and integer ``origins``
    (-1 clutter)."""
    scans = _sequence(scans, "scans", "Scan")
    if not scans:
        raise ParameterError("scans must hold at least one Scan (a run without scans has "
                             "nothing to judge), got an empty sequence")
    for k, scan in enumerate(scans):
        if not (hasattr(scan, "time") and hasattr(scan, "origins")):
            raise ParameterError(f"scans must be Scans (time, origins), got "
                                 f"{type(scan).__name__} {scan!r:.60} at index {k}")  # fmt: skip
        check_real(scan.time, f"scans[{k}].time")
        check_integer_array(scan.origins, f"scans[{k}].origins", ndim=1, minimum=-1)
    return scans


def _check_occlusion(t_before, t_after, n_vehicles, n_last):
    """The verdicts' numbers: finite times ``t_before <= t_after``, counts >= 1."""
    t_before = check_real(t_before, "t_before")
    t_after = check_real(t_after, "t_after")
    if not t_before <= t_after:
        raise ParameterError(f"t_before must be <= t_after ({t_after!r}), got {t_before!r}")
    if n_vehicles is not None:
        n_vehicles = check_integer(n_vehicles, "n_vehicles", minimum=1)
    return t_before, t_after, n_vehicles, check_integer(n_last, "n_last", minimum=1)


def detection_holders(tracks, scans):
    """``{(scan index, row): track_id}``: the measurements the ``tracks`` took, by scan.

    ``tracks`` are the track nodes of one hypothesis (each the last node of its chain);
    ``scans`` the scans they were built from (a track's node times are scan times).
    """
    tracks, scans = _check_tracks(tracks), _check_scans(scans)
    index = {float(scan.time): k for k, scan in enumerate(scans)}
    held = {}
    for node in tracks:
        times, rows = track_history(node)
        for t, j in zip(times, rows, strict=True):
            if j >= 0:
                k = index.get(t)
                if k is None:
                    raise ValueError(f"tracks hold a node at t = {t!r} s, which is no scan's time")
                held[(k, j)] = int(node.track_id)
    return held


@dataclass(frozen=True)
class HistoryVerdict:
    """How a hypothesis's tracks carried each vehicle through an occlusion.

    Attributes
    ----------
    verdict : {"right", "swapped", "lost", "other"}
        ``"right"``: each vehicle's track after is its track before, the tracks before being
        distinct; ``"swapped"``: the tracks after are the tracks before, exchanged;
        ``"lost"``: a vehicle has no track before or after, or one after that held no vehicle
        before (its track was deleted or wandered off and another took the car);
        ``"other"``: the rest (one track held both vehicles before, or both after).
    strict : bool
        Right, and each vehicle's track took only that vehicle's measurements over its
        whole life (no false alarm, no detection of the other vehicle).
    before, after : tuple
        Per vehicle, the holding track id (None: no track took most of those detections).
    """

    verdict: str
    strict: bool
    before: tuple
    after: tuple

    @property
    def right(self):
        return self.verdict == "right"


def _holder(keys, held):
    """The track id that took most of ``keys``; None if no track did, or on a tie."""
    counts = {}
    for key in keys:
        h = held.get(key)
        counts[h] = counts.get(h, 0) + 1
    if not counts:
        return None
    top = max(counts.values())
    best = [h for h, c in counts.items() if c == top]
    return best[0] if len(best) == 1 else None


def _classify(before, after):
    """The verdict of each vehicle's holder ``before`` and ``after`` (None: no holder).

    ``"lost"`` if a vehicle has no holder or a holder after was no vehicle's before;
    ``"other"`` if two vehicles share a holder; ``"right"`` if every vehicle keeps its
    holder; ``"swapped"`` otherwise.
    """
    if None in before or None in after or not set(after) <= set(before):
        return "lost"
    if len(set(before)) < len(before) or len(set(after)) < len(after):
        return "other"
    return "right" if list(after) == list(before) else "swapped"


def history_verdict(tracks, scans, *, t_before, t_after, n_vehicles=None, n_last=5):
    r"""Judge a hypothesis's track histories through an occlusion, by measurement origins.

    For each vehicle :math:`v` (``scans[k].origins``: the truth index of every
    measurement, -1 for a false alarm), take its last ``n_last`` detections at times
    :math:`t < t_{\text{before}}` and its last ``n_last`` at :math:`t \ge t_{\text{after}}`;
    its track before (after) is the track of ``tracks`` that took most of them (the
    plurality; none if no track took most, or on a tie). The verdict compares the two
    (:class:`HistoryVerdict`).

    Parameters
    ----------
    tracks : sequence of TrackNode
        One hypothesis's tracks (e.g. the tracker's final best hypothesis).
    scans : sequence of Scan
        The scans the tracker processed (up to the moment judged).
    t_before, t_after : float
        Seconds: the occlusion's start (both vehicles stopped) and end (green).
    n_vehicles : int, optional
        Default: the largest origin in ``scans`` plus one.
    n_last : int, default=5
        Detections per vehicle on each side.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> scans = [NS(time=float(t), origins=np.array([0, 1])) for t in range(4)]
    >>> def track(tid, rows):
    ...     node = None
    ...     for t, j in enumerate(rows):
    ...         node = NS(track_id=tid, time=float(t), measurement=j, parent=node)
    ...     return node
    >>> history_verdict([track(7, [0, 0, 0, 0]), track(8, [1, 1, 1, 1])], scans,
    ...                 t_before=2.0, t_after=2.0, n_last=2).verdict
    'right'
    >>> history_verdict([track(7, [0, 0, 1, 1]), track(8, [1, 1, 0, 0])], scans,
    ...                 t_before=2.0, t_after=2.0, n_last=2).verdict
    'swapped'
    """
    t_before, t_after, n_vehicles, n_last = _check_occlusion(t_before, t_after, n_vehicles,
                                                             n_last)
    tracks, scans = _check_tracks(tracks), _check_scans(scans)
    held = detection_holders(tracks, scans)
    if n_vehicles is None:
        n_vehicles = 1 + max((int(np.max(s.origins)) for s in scans if len(s.origins)),
                             default=-1)
    before, after = [], []
    for v in range(n_vehicles):
        dets = [(k, j, float(s.time)) for k, s in enumerate(scans)
                for j in np.flatnonzero(np.asarray(s.origins) == v).tolist()]
        pre = [(k, j) for k, j, t in dets if t < t_before][-n_last:]
        post = [(k, j) for k, j, t in dets if t >= t_after][-n_last:]
        before.append(_holder(pre, held))
        after.append(_holder(post, held))
    verdict = _classify(before, after)
    strict = False
    if verdict == "right":
        owner = {}
        for (k, j), h in held.items():
            owner.setdefault(h, set()).add(int(np.asarray(scans[k].origins)[j]))
        strict = all(owner.get(h) == {v} for v, h in enumerate(before))
    return HistoryVerdict(verdict=verdict, strict=strict, before=tuple(before),
                          after=tuple(after))


class HistoryJudge:
    """:func:`history_verdict` of many hypotheses of one run, each track node summarized once.

    A tracker's hypotheses share their nodes and each scan adds one node per track, so a
    node's summary (which of the detections that can decide a verdict its track took, and
    the origins of everything it took) is its parent's plus its own measurement: computed
    once per node and kept, a verdict costs O(tracks) instead of a walk through every track's
    history. The verdicts equal :func:`history_verdict`'s (tested); the judge reads the true
    origins of the scans, the tracker never does.

    Parameters
    ----------
    scans : sequence of Scan
        All the scans of the run.
    t_before, t_after, n_vehicles, n_last
        As for :func:`history_verdict`.
    """

    def __init__(self, scans, *, t_before, t_after, n_vehicles=None, n_last=5):
        t_before, t_after, n_vehicles, n_last = _check_occlusion(t_before, t_after, n_vehicles,
                                                                 n_last)
        self.scans = _check_scans(scans)
        self.n_last = int(n_last)
        self._index = {float(s.time): k for k, s in enumerate(self.scans)}
        self._origins = [np.asarray(s.origins).tolist() for s in self.scans]
        if n_vehicles is None:
            n_vehicles = 1 + max((max(o) for o in self._origins if o), default=-1)
        self.n_vehicles = int(n_vehicles)
        dets = [[] for _ in range(self.n_vehicles)]  # per vehicle: (k, j, t) in scan order
        for k, (s, origins) in enumerate(zip(self.scans, self._origins, strict=True)):
            for j, v in enumerate(origins):
                if 0 <= v < self.n_vehicles:
                    dets[v].append((k, j, float(s.time)))
        # per vehicle, its last n_last detections before the occlusion (fixed: every scan
        # before it is known) and all of its detections after it, in scan order
        self._pre = [frozenset((k, j) for k, j, t in [x for x in d if x[2] < t_before]
                               [-self.n_last:]) for d in dets]
        self._pre_any = frozenset().union(*self._pre)
        self._post = [[(k, j) for k, j, t in d if t >= t_after] for d in dets]
        self._post_scan = [[k for k, _ in post] for post in self._post]
        self._t_after = float(t_after)
        self._memo = {}

    def _summary(self, node):
        """``(pre keys held, per vehicle the last n_last post keys held, origins taken)``."""
        chain = []
        while node is not None and id(node) not in self._memo:
            chain.append(node)
            node = node.parent
        summary = ((frozenset(), ((),) * self.n_vehicles, frozenset()) if node is None
                   else self._memo[id(node)][1])
        for nd in reversed(chain):
            if nd.measurement >= 0:
                k = self._index.get(float(nd.time))
                if k is None:
                    raise ValueError(f"tracks hold a node at t = {nd.time!r} s, which is no "
                                     "scan's time")
                key, v = (k, int(nd.measurement)), self._origins[k][nd.measurement]
                pre, post, origins = summary
                if key in self._pre_any:
                    pre = pre | {key}
                if 0 <= v < self.n_vehicles and float(nd.time) >= self._t_after:
                    post = post[:v] + ((post[v] + (key,))[-self.n_last:],) + post[v + 1:]
                if v not in origins:
                    origins = origins | {v}
                summary = (pre, post, origins)
            self._memo[id(nd)] = (nd, summary)
        return summary

    def verdict(self, tracks, k=None):
        """The :class:`HistoryVerdict` of a hypothesis's ``tracks`` on the scans up to ``k``.

        ``k`` is a scan index (default the last scan); the tracks' nodes must not be newer.
        """
        k = len(self.scans) - 1 if k is None else check_integer(
            k, "k", minimum=0, maximum=len(self.scans) - 1)
        summaries = [(int(nd.track_id), self._summary(nd)) for nd in _check_tracks(tracks)]
        before, after = [], []
        for v in range(self.n_vehicles):
            pre = self._pre[v]
            counts = {}
            for tid, (held, _, _) in summaries:
                c = len(held & pre)
                if c:
                    counts[tid] = counts.get(tid, 0) + c
            before.append(_plurality(counts, len(pre)))
            last = bisect.bisect_right(self._post_scan[v], k)
            post = frozenset(self._post[v][max(0, last - self.n_last):last])
            counts = {}
            for tid, (_, held, _) in summaries:
                c = sum(key in post for key in held[v])
                if c:
                    counts[tid] = counts.get(tid, 0) + c
            after.append(_plurality(counts, len(post)))
        verdict = _classify(before, after)
        strict = False
        if verdict == "right":
            owner = {}
            for tid, (_, _, origins) in summaries:
                owner[tid] = owner.get(tid, frozenset()) | origins
            strict = all(owner.get(h) == {v} for v, h in enumerate(before))
        return HistoryVerdict(verdict=verdict, strict=strict, before=tuple(before),
                              after=tuple(after))


def _plurality(counts, n_keys):
    """:func:`_holder` from counts per track and the number of keys (the rest held by none)."""
    untaken = n_keys - sum(counts.values())
    if untaken:
        counts = {**counts, None: untaken}
    if not counts:
        return None
    top = max(counts.values())
    best = [h for h, c in counts.items() if c == top]
    return best[0] if len(best) == 1 else None
