r"""The filter's compiled pass over one scan: every track's prediction, gate, miss and updates.

:meth:`TwoModeFilter.step <topotrack.tracking.filter.TwoModeFilter.step>` runs the same
arithmetic as its NumPy methods (``predict``, ``gate``, ``miss``, ``update``; see
:mod:`topotrack.tracking.filter`) in one compiled call, when the measurement model offers a
compiled form (``compiled_model(t)``: the airborne EO sensor on planar terrain, Cartesian
positions, range and bearing), the detection model is a
:class:`~topotrack.tracking.SpeedDetectionModel` or
:class:`~topotrack.tracking.ConstantDetection` and the second mode, if any, a
:class:`~topotrack.tracking.StoppedMode`. Per track (a few 4-by-4 matrices) NumPy spends its
time on call overhead; here the loops run over all tracks and gated pairs at once, with the
same algorithms (Householder QR of the stacked square-root equations, Gauss-Newton updates,
the IMM mixing and the moment-matched merges), so the results agree with the NumPy methods
to rounding (tested), not bit for bit: sums are taken in another order.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._kernels import back_substitute, householder_rows, inverse_upper
from ._kernels import information_one as _information

__all__ = ["EO", "CARTESIAN", "RANGE_BEARING", "births", "scan_step"]

EO, CARTESIAN, RANGE_BEARING = 1, 2, 3
"""Codes of the compiled measurement models (``compiled_model(t)[0]``)."""

_LOG_2PI = math.log(2.0 * math.pi)
_LOGE2 = math.log(2.0)


# ----------------------------------------------------------------- scalars
@njit(cache=True)
def _wrap(a):
    return (a + np.pi) % (2.0 * np.pi) - np.pi


@njit(cache=True)
def _logaddexp(x, y):
    """NumPy's ``logaddexp`` for two floats (the same branches)."""
    if x == y:
        return x + _LOGE2
    tmp = x - y
    if tmp > 0:
        return x + math.log1p(math.exp(-tmp))
    if tmp <= 0:
        return y + math.log1p(math.exp(tmp))
    return tmp


# ----------------------------------------------------- measurement models
@njit(cache=True)
def _measure(kind, p, x, h, H):
    """``h`` (2,) and ``H`` (2, 4) of the model ``kind`` with parameters ``p`` at state ``x``."""
    H[:, :] = 0.0
    if kind == EO:  # p: platform (3), terrain height0 and slope (3)
        dx, dy = x[0] - p[0], x[1] - p[1]
        dz = p[3] + p[4] * x[0] + p[5] * x[1] - p[2]
        rho2 = dx * dx + dy * dy
        rho = math.sqrt(rho2)
        r2 = rho2 + dz * dz
        h[0] = math.atan2(dy, dx)
        h[1] = math.atan2(dz, math.hypot(dx, dy))
        H[0, 0] = -dy / rho2
        H[0, 1] = dx / rho2
        H[1, 0] = -dz * dx / (rho * r2) + p[4] * rho / r2
        H[1, 1] = -dz * dy / (rho * r2) + p[5] * rho / r2
    elif kind == CARTESIAN:
        h[0], h[1] = x[0], x[1]
        H[0, 0] = H[1, 1] = 1.0
    else:  # RANGE_BEARING, p: the radar's position (2)
        dx, dy = x[0] - p[0], x[1] - p[1]
        r = math.hypot(dx, dy)
        h[0] = math.atan2(dy, dx)
        h[1] = r
        H[0, 0] = -dy / (r * r)
        H[0, 1] = dx / (r * r)
        H[1, 0] = dx / r
        H[1, 1] = dy / r


@njit(cache=True)
def _residual(kind, z, h, r):
    r[0] = z[0] - h[0]
    r[1] = z[1] - h[1]
    if kind != CARTESIAN:
        r[0] = _wrap(r[0])


# ------------------------------------------------------- small matrices
@njit(cache=True)
def _moments(R, z, x, P, Rinv, e, col):
    """``x = R^{-1} z`` and ``P = R^{-1} R^{-T}``."""
    n = R.shape[0]
    _covariance(R, P, Rinv, e, col)
    for i in range(n):
        s = 0.0
        for j in range(n):
            s += Rinv[i, j] * z[j]
        x[i] = s


@njit(cache=True)
def _covariance(R, P, Rinv, e, col):
    """``P = R^{-1} R^{-T}`` (``Rinv`` = :math:`R^{-1}` too)."""
    n = R.shape[0]
    inverse_upper(R, Rinv, e, col)
    for i in range(n):
        for j in range(n):
            s = 0.0
            for q in range(n):
                s += Rinv[i, q] * Rinv[j, q]
            P[i, j] = s


@njit(cache=True)
def _collapse(w, ma, Pa, mb, Pb, m, P, d):
    """Moment-matched ``w N(ma, Pa) + (1 - w) N(mb, Pb)`` into ``m``, ``P`` (symmetrized)."""
    n = ma.shape[0]
    for i in range(n):
        d[i] = ma[i] - mb[i]
    for i in range(n):
        m[i] = mb[i] + w * d[i]
    ww = w * (1.0 - w)
    for i in range(n):
        for j in range(n):
            P[i, j] = w * Pa[i, j] + (1.0 - w) * Pb[i, j] + ww * d[i] * d[j]
    for i in range(n):
        for j in range(i + 1, n):
            s = (P[i, j] + P[j, i]) / 2.0
            P[i, j] = s
            P[j, i] = s


@njit(cache=True)
def _expected_pd(vx, vy, s00, s01, s10, s11, p_min, p_max, v_ref):
    """Mean of the speed-dependent :math:`P_D` over the velocity law N(v, S) (closed form)."""
    v2 = v_ref * v_ref
    a, b, c, dd = 1.0 + 2.0 * s00 / v2, 2.0 * s01 / v2, 2.0 * s10 / v2, 1.0 + 2.0 * s11 / v2
    det = a * dd - b * c
    m00, m01, m10, m11 = v2 + 2.0 * s00, 2.0 * s01, 2.0 * s10, v2 + 2.0 * s11
    dm = m00 * m11 - m01 * m10
    sol0 = (m11 * vx - m01 * vy) / dm
    sol1 = (-m10 * vx + m00 * vy) / dm
    quad = vx * sol0 + vy * sol1
    e = math.exp(-quad) / math.sqrt(det)
    return p_min + (p_max - p_min) * (1.0 - e)


# ------------------------------------------------------------ the update
@njit(cache=True)
def _gauss_newton(R0, z0, y, kind, p, Linv, max_iter, tol, Rp, zp, x, A, h, H, r, yl, xn, e):
    """Gauss-Newton SRIF update of prior ``(R0, z0)`` on measurement ``y``; returns :math:`e^2`.

    The posterior goes into ``Rp``, ``zp`` and its mean into ``x`` (the iterations of
    :func:`~topotrack.tracking.srif.update_nonlinear_batch`: each linearizes at the iterate
    and updates the prior with :math:`y - h(x_i) + H_i x_i`, until the step is below
    ``tol * (1 + |x|)``).
    """
    n = 4
    back_substitute(R0, z0, x)
    e2 = 0.0
    for _ in range(max_iter):
        _measure(kind, p, x, h, H)
        _residual(kind, y, h, r)
        for q in range(2):
            s = r[q]
            for b in range(n):
                s += H[q, b] * x[b]
            yl[q] = s
        for a in range(n):
            for b in range(n):
                A[a, b] = R0[a, b]
            A[a, n] = z0[a]
        for a in range(2):
            for b in range(n):
                s = 0.0
                for q in range(2):
                    s += Linv[a, q] * H[q, b]
                A[n + a, b] = s
            s = 0.0
            for q in range(2):
                s += Linv[a, q] * yl[q]
            A[n + a, n] = s
        householder_rows(A)
        for a in range(n):
            for b in range(n):
                Rp[a, b] = A[a, b]
            zp[a] = A[a, n]
        e2 = A[n, n] * A[n, n]
        back_substitute(Rp, zp, xn)
        step, size = 0.0, 0.0
        for a in range(n):
            step += (xn[a] - x[a]) ** 2
            size += xn[a] * xn[a]
            x[a] = xn[a]
        if math.sqrt(step) <= tol * (1.0 + math.sqrt(size)):
            break
    return e2


@njit(cache=True)
def _log_det(R):
    s = 0.0
    for i in range(R.shape[0]):
        s += math.log(abs(R[i, i]))
    return s


@njit(cache=True)
def _predict_moving(R, z, Finv, Rw, has_rw, Rb, zb, RF, A8, A4):
    """The square-root time update of ``(R, z)`` by ``F^{-1}`` and ``R_w`` into ``Rb, zb``."""
    n = 4
    for i in range(n):
        for j in range(n):
            s = 0.0
            for q in range(n):
                s += R[i, q] * Finv[q, j]
            RF[i, j] = s
    if has_rw:
        A8[:, :] = 0.0
        for i in range(n):
            for j in range(n):
                A8[i, j] = Rw[i, j]
                A8[n + i, j] = -RF[i, j]
                A8[n + i, n + j] = RF[i, j]
            A8[n + i, 2 * n] = z[i]
        householder_rows(A8)
        for i in range(n):
            for j in range(n):
                Rb[i, j] = A8[n + i, n + j]
            zb[i] = A8[n + i, 2 * n]
    else:
        for i in range(n):
            for j in range(n):
                A4[i, j] = RF[i, j]
            A4[i, n] = z[i]
        householder_rows(A4)
        for i in range(n):
            for j in range(n):
                Rb[i, j] = A4[i, j]
            zb[i] = A4[i, n]


@njit(cache=True)
def _gated(kind, sp, x, P, Z, LL, gate, row, h, H):
    """Mark in ``row`` (m,) the measurements ``Z`` within ``gate`` of the state ``N(x, P)``."""
    _measure(kind, sp, x, h, H)
    # S = H P H^T + L L^T
    S = np.empty((2, 2))
    for a in range(2):
        for b in range(2):
            s = 0.0
            for i in range(4):
                t = 0.0
                for j in range(4):
                    t += P[i, j] * H[b, j]
                s += H[a, i] * t
            S[a, b] = s + LL[a, b]
    det = S[0, 0] * S[1, 1] - S[0, 1] * S[1, 0]
    i00, i01, i10, i11 = S[1, 1] / det, -S[0, 1] / det, -S[1, 0] / det, S[0, 0] / det
    r = np.empty(2)
    for j in range(Z.shape[0]):
        _residual(kind, Z[j], h, r)
        d2 = r[0] * (i00 * r[0] + i01 * r[1]) + r[1] * (i10 * r[0] + i11 * r[1])
        if d2 <= gate:
            row[j] = True


@njit(cache=True)
def scan_step(R, z, mm, mP, sm, sP, confirmed, p_stop, seen_speed, since_seen, use_floor, dt,
              dt_index, Finv, Rw, has_rw, Z, kind, sp, LL, Linv, log_det_L, gate, speed_pd,
              p_min, p_max, v_ref, two_mode, mixing, stop, pd_s, max_iter, tol):
    """One scan of ``k`` tracks: the compiled form of ``TwoModeFilter.step`` (see the module).

    ``R, z`` (k, 4, 4), (k, 4) the posteriors; ``mm, mP, sm, sP`` the mode-conditioned ones
    (the merged posterior twice where a track has none; used with a stopped mode);
    ``confirmed``, ``p_stop``, ``seen_speed``, ``since_seen`` and ``dt`` (k,) per track;
    ``dt_index`` (k,) picks each track's motion factors ``Finv`` (S, 4, 4), ``Rw`` (S, 4, 4),
    ``has_rw`` (S,); ``Z`` (m, 2) the scan; ``kind``, ``sp`` the measurement model; ``LL`` its
    noise covariance, ``Linv`` its factor's inverse, ``log_det_L`` its log-determinant;
    ``speed_pd``: a confirmed single-mode track takes :math:`P_D` at its predicted speed;
    ``stop`` the stopped mode's (stop_time, go_time, speed_sigma, position_noise,
    max_deceleration, stop_speed), ``pd_s`` its mean :math:`P_D`.

    Returns the rows (k misses, then one per gated pair): ``R, z, mean, cov`` (n, ...),
    ``log_likelihood`` (n,), ``p_stop`` (n,), the mode states ``mm, mP, sm, sP`` (n, ...; empty
    without a stopped mode) and ``pairs`` (p, 2).
    """
    k, m = R.shape[0], Z.shape[0]
    n = 4
    Rb, zb = np.empty((k, n, n)), np.empty((k, n))
    xb, Pb = np.empty((k, n)), np.empty((k, n, n))
    ln_pd, ln_miss = np.empty(k), np.empty(k)
    nk = k if two_mode else 0
    Rs, zs = np.empty((nk, n, n)), np.empty((nk, n))
    xs, Ps = np.empty((nk, n)), np.empty((nk, n, n))
    mu, ln_mu, ln_mv = np.empty(nk), np.empty(nk), np.empty(nk)
    # scratch
    Ra, za = np.empty((n, n)), np.empty(n)
    xt, Pt, d = np.empty(n), np.empty((n, n)), np.empty(n)
    U, e, col, Rinv = np.empty((n, n)), np.empty(n), np.empty(n), np.empty((n, n))
    RF, A8, A4 = np.empty((n, n)), np.empty((2 * n, 2 * n + 1)), np.empty((n, n + 1))
    for a in range(k):
        Ra[:, :] = R[a]
        za[:] = z[a]
        if two_mode:
            p_ms = -math.expm1(-dt[a] / stop[0])
            p_sm = -math.expm1(-dt[a] / stop[1])
            if use_floor:
                v_min = max(0.0, seen_speed[a] - stop[4] * since_seen[a])
                p_ms = p_ms * math.exp(-((v_min / stop[5]) ** 2))
            mu0 = p_stop[a] if confirmed[a] else 0.0
            mu_a = mu0 * (1.0 - p_sm) + (1.0 - mu0) * p_ms if confirmed[a] else 0.0
            w_move = mu0 * p_sm / (1.0 - mu_a)
            w_stop = mu0 * (1.0 - p_sm) / mu_a if mu_a > 0 else 0.0
            if mixing and mu0 > 0:  # the moving mode's mixed start replaces the merged posterior
                _collapse(w_move, sm[a], sP[a], mm[a], mP[a], xt, Pt, d)
                _information(xt, Pt, Ra, za, U, e, col)
            _collapse(w_stop, sm[a], sP[a], mm[a], mP[a], xt, Pt, d)
            for i in range(n):  # the stopped mode's prediction: parked, position diffuses
                xs[a, i] = xt[i] if i < 2 else 0.0
                for j in range(n):
                    Ps[a, i, j] = 0.0
            for i in range(2):
                for j in range(2):
                    Ps[a, i, j] = Pt[i, j] + (stop[3] * dt[a] if i == j else 0.0)
            Ps[a, 2, 2] = Ps[a, 3, 3] = stop[2] * stop[2]
            _information(xs[a], Ps[a], Rs[a], zs[a], U, e, col)
            mu[a] = mu_a
            ln_mu[a] = math.log(mu_a) if mu_a > 0 else -np.inf
            ln_mv[a] = math.log1p(-mu_a)
        s_ = dt_index[a]
        _predict_moving(Ra, za, Finv[s_], Rw[s_], has_rw[s_], Rb[a], zb[a], RF, A8, A4)
        _moments(Rb[a], zb[a], xb[a], Pb[a], Rinv, e, col)
        if speed_pd and confirmed[a] and not two_mode:
            v = math.hypot(xb[a, 2], xb[a, 3])
            pd = p_min + (p_max - p_min) * (1.0 - math.exp(-((v / v_ref) ** 2)))
        else:
            pd = _expected_pd(xb[a, 2], xb[a, 3], Pb[a, 2, 2], Pb[a, 2, 3], Pb[a, 3, 2],
                              Pb[a, 3, 3], p_min, p_max, v_ref)
        ln_pd[a] = math.log(pd)
        ln_miss[a] = math.log1p(-pd)
    # the gates: either mode's (the stopped mode's for confirmed tracks only)
    gated = np.zeros((k, m), dtype=np.bool_)
    h, H = np.empty(2), np.empty((2, n))
    if m > 0:
        for a in range(k):
            _gated(kind, sp, xb[a], Pb[a], Z, LL, gate, gated[a], h, H)
            if two_mode and confirmed[a]:
                _gated(kind, sp, xs[a], Ps[a], Z, LL, gate, gated[a], h, H)
    n_pairs = 0
    for a in range(k):
        for j in range(m):
            if gated[a, j]:
                n_pairs += 1
    pairs = np.empty((n_pairs, 2), dtype=np.int64)
    q = 0
    for a in range(k):
        for j in range(m):
            if gated[a, j]:
                pairs[q, 0], pairs[q, 1] = a, j
                q += 1
    rows = k + n_pairs
    oR, oz = np.empty((rows, n, n)), np.empty((rows, n))
    ox, oP = np.empty((rows, n)), np.empty((rows, n, n))
    oll, op = np.empty(rows), np.zeros(rows)
    nm = rows if two_mode else 0
    omm, omP = np.empty((nm, n)), np.empty((nm, n, n))
    osm, osP = np.empty((nm, n)), np.empty((nm, n, n))
    # misses
    for a in range(k):
        if two_mode:
            lw_s = ln_mu[a] + math.log1p(-pd_s)
            lw_m = ln_mv[a] + ln_miss[a]
            ln = _logaddexp(lw_s, lw_m)
            w = math.exp(lw_s - ln)
            oll[a], op[a] = ln, w
            omm[a], omP[a], osm[a], osP[a] = xb[a], Pb[a], xs[a], Ps[a]
            _collapse(w, xs[a], Ps[a], xb[a], Pb[a], ox[a], oP[a], d)
            _information(ox[a], oP[a], oR[a], oz[a], U, e, col)
        else:
            oR[a], oz[a], ox[a], oP[a] = Rb[a], zb[a], xb[a], Pb[a]
            oll[a] = ln_miss[a]
    # updates
    Rq, zq, xq, Pq = np.empty((n, n)), np.empty(n), np.empty(n), np.empty((n, n))
    Pp = np.empty((n, n))
    A6, r, yl, xn = np.empty((n + 2, n + 1)), np.empty(2), np.empty(2), np.empty(n)
    base = -0.5 * 2 * _LOG_2PI - log_det_L
    for q in range(n_pairs):
        a, j = pairs[q, 0], pairs[q, 1]
        o = k + q
        e2 = _gauss_newton(Rb[a], zb[a], Z[j], kind, sp, Linv, max_iter, tol, oR[o], oz[o],
                           ox[o], A6, h, H, r, yl, xn, e)
        ll = base - _log_det(oR[o]) + _log_det(Rb[a]) - 0.5 * e2
        ll = ll + ln_pd[a]
        _covariance(oR[o], Pp, Rinv, e, col)
        if two_mode:
            omm[o], omP[o], osm[o], osP[o] = ox[o], Pp, ox[o], Pp
        if two_mode and mu[a] > 0:  # may be stopped: update the stopped mode too, merge both
            e2 = _gauss_newton(Rs[a], zs[a], Z[j], kind, sp, Linv, max_iter, tol, Rq, zq, xq,
                               A6, h, H, r, yl, xn, e)
            lq = base - _log_det(Rq) + _log_det(Rs[a]) - 0.5 * e2
            lw_s = ln_mu[a] + math.log(pd_s) + lq
            lw_m = ln_mv[a] + ll
            ll = _logaddexp(lw_s, lw_m)
            w = math.exp(lw_s - ll)
            op[o] = w
            _covariance(Rq, Pq, Rinv, e, col)
            osm[o], osP[o] = xq, Pq
            _collapse(w, xq, Pq, omm[o], omP[o], ox[o], Pt, d)
            _information(ox[o], Pt, oR[o], oz[o], U, e, col)
            _covariance(oR[o], oP[o], Rinv, e, col)
        else:
            oP[o] = Pp
        oll[o] = ll
    return oR, oz, ox, oP, oll, op, omm, omP, osm, osP, pairs


@njit(cache=True)
def births(Z, kind, sp, g_center, Linv, speed_sigma):
    """``(R, z, x0, cov)`` of tracks started by measurements ``Z`` (m, 2).

    The compiled :func:`~topotrack.tracking.filter.birth_information`: the measurement
    back-projected to the ground (for the EO sensor by Newton's method on planar terrain,
    ``sp`` = platform (3), height0, slope (2)), the information of one measurement there,
    the velocity zero with ``speed_sigma`` per axis.
    """
    m = Z.shape[0]
    n = 4
    R, zz = np.zeros((m, n, n)), np.empty((m, n))
    x0, P = np.zeros((m, n)), np.empty((m, n, n))
    h, H = np.empty(2), np.empty((2, n))
    info = np.zeros((n, n))
    Rinv, e, col = np.empty((n, n)), np.empty(n), np.empty(n)
    for a in range(m):
        az, el = Z[a, 0], Z[a, 1]
        if kind == EO:
            ux, uy, uz = math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)
            lam = (g_center - sp[2]) / uz
            for _ in range(20):
                px, py, pz = sp[0] + lam * ux, sp[1] + lam * uy, sp[2] + lam * uz
                g = sp[3] + sp[4] * px + sp[5] * py
                step = (pz - g) / (uz - sp[4] * ux - sp[5] * uy)
                lam = lam - step
                if abs(step) < 1e-9 * (1.0 + abs(lam)):
                    break
            x0[a, 0], x0[a, 1] = sp[0] + lam * ux, sp[1] + lam * uy
        elif kind == CARTESIAN:
            x0[a, 0], x0[a, 1] = az, el
        else:
            x0[a, 0] = sp[0] + el * math.cos(az)
            x0[a, 1] = sp[1] + el * math.sin(az)
        _measure(kind, sp, x0[a], h, H)
        # A = L^{-1} J (the position columns), info = A^T A, velocities 1 / sigma^2
        info[:, :] = 0.0
        for i in range(2):
            for j in range(2):
                s = 0.0
                for q in range(2):
                    s += (Linv[q, 0] * H[0, i] + Linv[q, 1] * H[1, i]) * (
                        Linv[q, 0] * H[0, j] + Linv[q, 1] * H[1, j])
                info[i, j] = s
        info[2, 2] = info[3, 3] = 1.0 / (speed_sigma * speed_sigma)
        # R = chol(info)^T: upper, R^T R = info
        l00 = math.sqrt(info[0, 0])
        l10 = info[1, 0] / l00
        l11 = math.sqrt(info[1, 1] - l10 * l10)
        R[a, 0, 0], R[a, 0, 1], R[a, 1, 1] = l00, l10, l11
        R[a, 2, 2] = R[a, 3, 3] = math.sqrt(info[2, 2])
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += R[a, i, j] * x0[a, j]
            zz[a, i] = s
        _covariance(R[a], P[a], Rinv, e, col)
    return R, zz, x0, P
