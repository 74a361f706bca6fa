"""Compiled (numba) step of the tracked Bairstow march of :mod:`coleman.batch`.

One call advances every lane (a rotor's speed grid, or a block of it) by one
speed: the Horner evaluation of the coefficient table, the Lagrange
prediction of the factors from the last speeds, the Bairstow steps
(:func:`coleman.polyroots.refine`), the acceptance test
(:func:`coleman.polyroots.accepted`) and the largest real part
(:func:`coleman.polyroots.max_real_part`), fused into one loop per lane with
no temporaries.  The arithmetic is that of the numpy functions, operation
for operation; lanes that fail the acceptance test are returned flagged and
:mod:`coleman.batch` solves them by eigenvalues, as the numpy path does.

This module imports numba, so it is imported only when a batch runs
(:func:`load`), never by ``import coleman``; without numba :func:`load`
returns ``None`` and the numpy path is used.
"""

from __future__ import annotations

import cmath
import math

__all__ = ["load"]

_STEP = None


def load():
    """The compiled step function, or ``None`` when numba is not installed.

    Returns
    -------
    callable or None
        ``step(T, x, xo, hu, hv, ht, hx, nh, a, u, v, t, up, vp, g, ok, has_t, iterations, extra)``
        (see the module notes); compiled on first use and cached on disk.
    """
    global _STEP
    if _STEP is None:
        try:
            import numba
        except ImportError:
            _STEP = False
        else:
            _STEP = _build(numba)
    return _STEP or None


def _build(numba):
    import numpy as np

    from .polyroots import SEPARATION_TOL, STEP_TOL

    step_tol, sep_tol = float(STEP_TOL), float(SEPARATION_TOL)

    @numba.njit(cache=True, error_model="numpy", nogil=True)
    def _refine(a, m, d, u, v, t, du, dv, has_t, iterations, quadratic):
        """Bairstow steps of lane ``m`` (in place); returns the last linear step."""
        F = u.shape[1] if quadratic else 0
        for f in range(F):
            uu = u[m, f]
            vv = v[m, f]
            for _ in range(iterations):
                bq = 1.0
                bp = a[m, 1] - uu
                cq = 1.0
                cp = bp - uu
                if d == 2:
                    c3 = 0.0
                elif d == 3:
                    c3 = 1.0
                else:
                    c3 = cp
                for k in range(2, d + 1):
                    bn = (a[m, k] - uu * bp) - vv * bq
                    bq = bp
                    bp = bn
                    if k <= d - 1:
                        cn = (bp - uu * cp) - vv * cq
                        cq = cp
                        cp = cn
                        if k == d - 3:
                            c3 = cp
                det = cq * cq - c3 * cp
                ddu = (bq * cq - bp * c3) / det
                ddv = (bp * cq - bq * cp) / det
                uu += ddu
                vv += ddv
                du[f] = ddu
                dv[f] = ddv
            u[m, f] = uu
            v[m, f] = vv
        dt = 0.0
        if has_t:
            tt = t[m]
            for _ in range(iterations):
                x = -tt
                p = 1.0
                dp = 0.0
                for k in range(1, d + 1):
                    dp = dp * x + p
                    p = p * x + a[m, k]
                dt = p / dp
                tt += dt
            t[m] = tt
        return dt

    @numba.njit(cache=True, error_model="numpy", nogil=True)
    def _accepted(m, u, v, t, du, dv, dt, has_t):
        F = u.shape[1]
        rmax = 0.0
        for f in range(F):
            uu, vv = u[m, f], v[m, f]
            if not (math.isfinite(uu) and math.isfinite(vv)):
                return False
            rho = max(abs(uu), math.sqrt(abs(vv)))
            if not (abs(du[f]) <= step_tol * rho and abs(dv[f]) <= step_tol * rho * rho):
                return False
            rmax = max(rmax, rho)
        for f in range(F):
            rf = max(abs(u[m, f]), math.sqrt(abs(v[m, f])))
            for h in range(f + 1, F):
                rg = max(abs(u[m, h]), math.sqrt(abs(v[m, h])))
                res = (v[m, f] - v[m, h]) ** 2 + (u[m, f] - u[m, h]) * (u[m, f] * v[m, h] - u[m, h] * v[m, f])
                if not (abs(res) > sep_tol * (rf * rg) ** 2):
                    return False
        if has_t:
            tt = t[m]
            if not math.isfinite(tt):
                return False
            if not (abs(dt) <= step_tol * max(abs(tt), rmax)):
                return False
            for f in range(F):
                rf = max(abs(u[m, f]), math.sqrt(abs(v[m, f])))
                if not (abs(tt * tt - u[m, f] * tt + v[m, f]) > sep_tol * max(rf, abs(tt)) ** 2):
                    return False
        return True

    @numba.njit(cache=True, error_model="numpy", nogil=True)
    def _rescue(a, m, d, u, v, t, up, vp, has_t, generic, z, ru, rv, used, du, dv, polish, stats):
        """Aberth-Ehrlich roots of lane ``m`` (from the predicted factors, or a circle when ``generic``),
        paired into real factors, matched to the prediction, polished and tested; True when accepted."""
        F = d // 2
        if d == 0:
            return False
        if generic:
            r = 0.0
            for k in range(1, d + 1):
                r = max(r, abs(a[m, k]) ** (1.0 / k))
            for k in range(d):
                z[k] = r * cmath.exp(1j * (2.0 * math.pi * k / d + 0.4))
        else:
            for f in range(F):
                pu, pv = up[m, f], vp[m, f]
                disc = pu * pu - 4.0 * pv
                if disc < 0:
                    sq = math.sqrt(-disc)
                    z[2 * f] = complex(-0.5 * pu, 0.5 * sq)
                    z[2 * f + 1] = complex(-0.5 * pu, -0.5 * sq)
                else:
                    sq = math.sqrt(disc)
                    z[2 * f] = 0.5 * (-pu + sq)
                    z[2 * f + 1] = 0.5 * (-pu - sq)
            if has_t:
                z[d - 1] = -t[m]
            for k in range(d):  # coincident starts would stall the iteration
                z[k] = z[k] + complex(1e-7 * (k + 1), 1e-7 * (k + 2)) * max(1.0, abs(z[k]))
        prev = math.inf
        for it in range(40 if generic else 20):
            stats[2] += 1
            big = 0.0
            for k in range(d):
                zk = z[k]
                p = complex(1.0, 0.0)
                dp = complex(0.0, 0.0)
                for j in range(1, d + 1):
                    dp = dp * zk + p
                    p = p * zk + a[m, j]
                sm = complex(0.0, 0.0)
                for j in range(d):
                    if j != k:
                        sm += 1.0 / (zk - z[j])
                nw = p / dp
                w = nw / (1.0 - nw * sm)
                if not (math.isfinite(w.real) and math.isfinite(w.imag)):
                    return False
                z[k] = zk - w
                big = max(big, abs(w) / max(abs(zk), 1e-300))
            if big < 1e-12 or (it >= 10 and big > 0.9 * prev):  # converged, or no longer converging fast
                break
            prev = big
        # real factors: each root of positive imaginary part with its conjugate, then the real ones, sorted
        scale = 0.0
        for k in range(d):
            scale = max(scale, abs(z[k]))
        tol = 1e-8 * scale
        npos = 0
        nneg = 0
        nr = 0
        for k in range(d):
            if z[k].imag > tol:
                ru[npos] = -2.0 * z[k].real
                rv[npos] = z[k].real ** 2 + z[k].imag ** 2
                npos += 1
            elif z[k].imag < -tol:
                nneg += 1
            else:
                used[nr] = z[k].real
                nr += 1
        if npos != nneg:
            return False
        for i in range(1, nr):  # insertion sort of the real roots
            x = used[i]
            j = i - 1
            while j >= 0 and used[j] > x:
                used[j + 1] = used[j]
                j -= 1
            used[j + 1] = x
        f = npos
        for i in range(0, nr - 1, 2):
            ru[f] = -(used[i] + used[i + 1])
            rv[f] = used[i] * used[i + 1]
            f += 1
        if has_t:
            t[m] = -used[nr - 1]
        # order the factors as the prediction (greedy, as coleman.polyroots.match_factors)
        if generic:
            for f in range(F):
                u[m, f] = ru[f]
                v[m, f] = rv[f]
        else:
            for f in range(F):
                used[F + f] = 0.0  # new factor f taken
                used[2 * F + f] = 0.0  # reference f matched
            for _ in range(F):
                best = math.inf
                bi = 0
                bj = 0
                for i in range(F):
                    if used[F + i] == 0.0:
                        for j in range(F):
                            if used[2 * F + j] == 0.0:
                                dd = abs(ru[i] - up[m, j]) + abs(rv[i] - vp[m, j])
                                if dd < best or best == math.inf:
                                    best = dd
                                    bi = i
                                    bj = j
                used[F + bi] = 1.0
                used[2 * F + bj] = 1.0
                u[m, bj] = ru[bi]
                v[m, bj] = rv[bi]
        dt = _refine(a, m, d, u, v, t, du, dv, has_t, polish, True)
        return _accepted(m, u, v, t, du, dv, dt, has_t)

    @numba.njit(cache=True, error_model="numpy", nogil=True)
    def step(T, x, xo, hu, hv, ht, hx, nh, a, u, v, t, up, vp, g, ok, has_t, iterations, extra, rescue, stats):
        M = T.shape[0]
        n = T.shape[1]
        K = T.shape[2]
        d = n - 1
        F = u.shape[1]
        du_a = np.empty(max(F, 1))
        dv_a = np.empty(max(F, 1))
        w = np.zeros(3)
        BL = 16
        uu, vv, bp, bq, cp, cq, c3 = (np.empty(BL), np.empty(BL), np.empty(BL), np.empty(BL), np.empty(BL),
                                      np.empty(BL), np.empty(BL))
        z = np.empty(max(d, 1), dtype=np.complex128)
        ru = np.empty(max(F, 1))
        rv = np.empty(max(F, 1))
        used = np.empty(max(3 * F, d, 1))
        DU = np.zeros((M, max(F, 1)))
        DV = np.empty((M, max(F, 1)))
        for m in range(M):
            xm = x[m]
            xs = xo[m]
            # coefficients: Horner in x, then monic
            for kk in range(n):
                s = T[m, kk, K - 1]
                for j in range(K - 2, -1, -1):
                    s = s * xm + T[m, kk, j]
                a[m, kk] = s
            a0 = a[m, 0]
            for kk in range(n):
                a[m, kk] = a[m, kk] / a0
            # Lagrange prediction from the last nh (<= 3) speeds
            if nh == 1:
                w[0] = 1.0
            else:
                fin = True
                for i in range(nh):
                    li = 1.0
                    for q in range(nh):
                        if q != i:
                            li = li * (xs - hx[m, q]) / (hx[m, i] - hx[m, q])
                    w[i] = li
                    fin = fin and math.isfinite(li)
                if not fin:
                    for i in range(nh):
                        w[i] = 1.0 if i == nh - 1 else 0.0
            for f in range(F):
                su = 0.0
                sv = 0.0
                for i in range(nh):
                    su += w[i] * hu[i, m, f]
                    sv += w[i] * hv[i, m, f]
                up[m, f] = su
                vp[m, f] = sv
                u[m, f] = su
                v[m, f] = sv
            if has_t:
                st = 0.0
                for i in range(nh):
                    st += w[i] * ht[m, i]
                t[m] = st
        # Bairstow steps, a block of lanes at a time (independent recurrences side by side)
        for m0 in range(0, M, BL):
            nb = min(BL, M - m0)
            for f in range(F):
                for i in range(nb):
                    uu[i] = u[m0 + i, f]
                    vv[i] = v[m0 + i, f]
                for _ in range(iterations):
                    for i in range(nb):
                        bq[i] = 1.0
                        bp[i] = a[m0 + i, 1] - uu[i]
                        cq[i] = 1.0
                        cp[i] = bp[i] - uu[i]
                        c3[i] = 0.0 if d == 2 else (1.0 if d == 3 else cp[i])
                    for k in range(2, d + 1):
                        for i in range(nb):
                            bn = (a[m0 + i, k] - uu[i] * bp[i]) - vv[i] * bq[i]
                            bq[i] = bp[i]
                            bp[i] = bn
                        if k <= d - 1:
                            for i in range(nb):
                                cn = (bp[i] - uu[i] * cp[i]) - vv[i] * cq[i]
                                cq[i] = cp[i]
                                cp[i] = cn
                            if k == d - 3:
                                for i in range(nb):
                                    c3[i] = cp[i]
                    for i in range(nb):
                        det = cq[i] * cq[i] - c3[i] * cp[i]
                        ddu = (bq[i] * cq[i] - bp[i] * c3[i]) / det
                        ddv = (bp[i] * cq[i] - bq[i] * cp[i]) / det
                        uu[i] += ddu
                        vv[i] += ddv
                        DU[m0 + i, f] = ddu
                        DV[m0 + i, f] = ddv
                for i in range(nb):
                    u[m0 + i, f] = uu[i]
                    v[m0 + i, f] = vv[i]
        for m in range(M):
            dt = 0.0
            if has_t:
                dt = _refine(a, m, d, u, v, t, du_a, dv_a, has_t, iterations, False)
            for f in range(F):
                du_a[f] = DU[m, f]
                dv_a[f] = DV[m, f]
            good = nh > 0 and _accepted(m, u, v, t, du_a, dv_a, dt, has_t)
            if not good and extra > 0 and nh > 0:
                stats[0] += 1
                dt = _refine(a, m, d, u, v, t, du_a, dv_a, has_t, extra, True)
                good = _accepted(m, u, v, t, du_a, dv_a, dt, has_t)
            if not good and rescue:
                stats[1] += 1
                good = _rescue(a, m, d, u, v, t, up, vp, has_t, nh == 0, z, ru, rv, used, du_a, dv_a, 3, stats)
            ok[m] = good
            # largest real part of the factors' roots
            gm = -math.inf
            for f in range(F):
                pu, pv = u[m, f], v[m, f]
                disc = pu * pu - 4.0 * pv
                sq = math.sqrt(max(disc, 0.0))
                if disc < 0:
                    re = -0.5 * pu
                elif pu > 0:
                    re = 2.0 * pv / (-pu - sq) if pu + sq > 0 else 0.0
                else:
                    re = 0.5 * (-pu + sq)
                if re > gm or math.isnan(re):
                    gm = re
            if has_t:
                gm = max(gm, -t[m])
            g[m] = gm
        return 0

    return step
