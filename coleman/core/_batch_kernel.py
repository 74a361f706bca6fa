"""The numba-compiled Bairstow march: the optional fast path (the ``fast`` extra) of
:func:`coleman.core.batch.growth_rates`.

One speed of every lane of :func:`coleman.core.batch_growth._march`, point by point in compiled code, with
the arithmetic of :mod:`coleman.core.polyroots` (the reference): the coefficients from the ``omega``
tables by Horner's scheme, the factors predicted by Lagrange extrapolation of the last three speeds'
factors, Bairstow's steps until :func:`~coleman.core.polyroots.converged` (at most the march's
``iterations``), the :func:`~coleman.core.polyroots.separated` test, and where that fails the Aberth-Ehrlich
rescue from the predicted factors' roots, moved apart (:func:`~coleman.core.polyroots.aberth` with
``real=True``, then :func:`~coleman.core.polyroots.factors_from_roots` and
:func:`~coleman.core.polyroots.match_factors`).  The
points that fail both are left to the caller's companion eigenvalues, as in the numpy march.  Each lane's
first speed, which the numpy march solves by eigenvalues, is found by Aberth's method from a circle
(:func:`march_first`), eigenvalues only where that fails.  Theory: ``docs/theory.md``, "The characteristic
determinant (eq. 31)".

This module imports numba at its top; :mod:`coleman.core.batch_growth` imports it only on first use, never
``import coleman``.  Functions are compiled with ``cache=True`` (the
machine code is kept in ``__pycache__``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["march_first", "march_step", "BAIRSTOW", "ABERTH", "EIGENVALUES"]

BAIRSTOW, ABERTH, EIGENVALUES = 0, 1, 2
"""Status of a point after :func:`march_step`: accepted Bairstow factors, rescued by Aberth, left to eigenvalues."""

_ABERTH_STEPS = 12  # as the default of coleman.core.polyroots.aberth
_FIRST_STEPS = 60  # Aberth's steps from the circle start at a lane's first speed


@njit(cache=True, error_model="numpy")
def _monic(TL, y, m, a):
    """Lane ``m``'s coefficients ``a`` from the tables ``TL`` (real, or eq. 32's complex ones) at ``y`` by
    Horner's scheme, made monic."""
    K, n, _ = TL.shape
    for i in range(n):
        c = TL[K - 1, i, m]
        for k in range(K - 2, -1, -1):
            c = c * y + TL[k, i, m]
        a[i] = c
    a0 = a[0]
    for i in range(n):
        a[i] /= a0


@njit(cache=True, error_model="numpy")
def _refine(a, u, v, t, odd, du, dv):
    """One Bairstow step on every quadratic factor and a Newton step on the linear one; returns ``dt``.

    The recurrences of :func:`coleman.core.polyroots.refine`, two factors side by side (independent chains
    that the processor overlaps; with an odd number of factors the last pair is one factor twice).
    """
    d = a.size - 1
    F = u.size
    for f0 in range(0, F, 2):
        f1 = min(f0 + 1, F - 1)
        u0, v0, u1, v1 = u[f0], v[f0], u[f1], v[f1]
        bq0, bp0, bq1, bp1 = 1.0, a[1] - u0, 1.0, a[1] - u1    # b_{k-2}, b_{k-1}
        cq0, cp0, cq1, cp1 = 1.0, bp0 - u0, 1.0, bp1 - u1      # c_{k-2}, c_{k-1}
        if d == 2:                                             # c_{d-3}
            e0, e1 = 0.0, 0.0
        elif d == 3:
            e0, e1 = 1.0, 1.0
        else:
            e0, e1 = cp0, cp1
        for k in range(2, d + 1):
            ak = a[k]
            b0 = ak - u0 * bp0 - v0 * bq0
            b1 = ak - u1 * bp1 - v1 * bq1
            bq0, bp0, bq1, bp1 = bp0, b0, bp1, b1
            if k <= d - 1:
                c0 = bp0 - u0 * cp0 - v0 * cq0
                c1 = bp1 - u1 * cp1 - v1 * cq1
                cq0, cp0, cq1, cp1 = cp0, c0, cp1, c1
                if k == d - 3:
                    e0, e1 = cp0, cp1
        # bp = b_d, bq = b_{d-1}, cp = c_{d-1}, cq = c_{d-2}, e = c_{d-3}
        det0 = cq0 * cq0 - e0 * cp0
        du[f0] = (bq0 * cq0 - bp0 * e0) / det0
        dv[f0] = (bp0 * cq0 - bq0 * cp0) / det0
        u[f0], v[f0] = u0 + du[f0], v0 + dv[f0]
        if f1 != f0:
            det1 = cq1 * cq1 - e1 * cp1
            du[f1] = (bq1 * cq1 - bp1 * e1) / det1
            dv[f1] = (bp1 * cq1 - bq1 * cp1) / det1
            u[f1], v[f1] = u1 + du[f1], v1 + dv[f1]
    dt = 0.0
    if odd:
        x = -t[0]
        p, dp = 1.0, 0.0
        for k in range(1, d + 1):
            dp = dp * x + p
            p = p * x + a[k]
        dt = p / dp
        t[0] += dt
    return dt


@njit(cache=True, error_model="numpy")
def _converged(u, v, t, odd, du, dv, dt, step_tol):
    big = 0.0
    for f in range(u.size):
        rho = max(abs(u[f]), math.sqrt(abs(v[f])))
        if not (abs(du[f]) <= step_tol * rho and abs(dv[f]) <= step_tol * rho * rho):
            return False
        big = max(big, rho)
    if odd:
        return abs(dt) <= step_tol * max(abs(t[0]), big)
    return True


@njit(cache=True, error_model="numpy")
def _separated(u, v, t, odd, sep_tol):
    F = u.size
    for f in range(F):
        rf = max(abs(u[f]), math.sqrt(abs(v[f])))
        for g in range(f + 1, F):
            rg = max(abs(u[g]), math.sqrt(abs(v[g])))
            res = (v[f] - v[g]) ** 2 + (u[f] - u[g]) * (u[f] * v[g] - u[g] * v[f])
            if not abs(res) > sep_tol * (rf * rg) ** 2:
                return False
        if odd:
            tt = t[0]
            if not abs(tt * tt - u[f] * tt + v[f]) > sep_tol * max(rf, abs(tt)) ** 2:
                return False
    return True


@njit(cache=True, error_model="numpy")
def _max_real_part(u, v, t, odd):
    g = -np.inf
    for f in range(u.size):
        disc = u[f] * u[f] - 4.0 * v[f]
        if disc < 0:
            re = -0.5 * u[f]
        else:
            sq = math.sqrt(disc)
            if u[f] > 0:
                re = 2.0 * v[f] / (-u[f] - sq) if u[f] + sq > 0 else 0.0
            else:
                re = 0.5 * (-u[f] + sq)
        g = max(g, re)
    if odd:
        g = max(g, -t[0])
    return g


@njit(cache=True, error_model="numpy")
def _aberth(a, z, steps, step_tol, sep_tol, real=True):
    """Roots ``z`` (in place) of the monic ``a`` from approximations, at most ``steps`` steps; accepted
    (as :func:`coleman.core.polyroots.aberth`; with ``real``, ``a`` is real and the roots are paired)."""
    d = z.size
    step = np.empty(d, dtype=np.complex128)
    done = False
    for _ in range(steps):
        for j in range(d):
            zj = z[j]
            pj = zj + a[1]
            dpj = complex(d)
            for k in range(2, d + 1):
                pj = pj * zj + a[k]
            for k in range(1, d):
                dpj = dpj * zj + (d - k) * a[k]
            sr, si = 0.0, 0.0  # sum of 1 / (z_j - z_k), by hand (numba's complex division guards scaling)
            for k in range(d):
                if k != j:
                    dr, di = zj.real - z[k].real, zj.imag - z[k].imag
                    q = dr * dr + di * di
                    if q == 0:  # coincident approximations (numpy: inf, then NaN, not accepted)
                        return False
                    sr += dr / q
                    si -= di / q
            if pj == 0:
                step[j] = 0j
                continue
            if dpj == 0:  # (numba raises on a complex division by zero; numpy gives NaN, not accepted)
                return False
            newton = pj / dpj
            denom = 1.0 - newton * complex(sr, si)
            if denom == 0:
                return False
            step[j] = newton / denom
        done = True
        for j in range(d):
            z[j] -= step[j]
        for j in range(d):
            if not abs(step[j]) <= step_tol * (1.0 + abs(z[j])):
                done = False
        if done:
            break
    if not done:
        return False
    for j in range(d):
        if not (math.isfinite(z[j].real) and math.isfinite(z[j].imag)):
            return False
        sep = np.inf
        for k in range(d):
            if k != j:
                sep = min(sep, abs(z[j] - z[k]))
        if not sep > sep_tol * (1.0 + abs(z[j])):
            return False
    if not real:
        return True
    partner = np.empty(d, dtype=np.int64)
    for j in range(d):
        best, arg = np.inf, 0
        for k in range(d):
            dist = abs(z[j] - z[k].conjugate())
            if dist < best:
                best, arg = dist, k
        partner[j] = arg
    for j in range(d):
        if partner[partner[j]] != j:
            return False
    paired = np.empty(d, dtype=np.complex128)
    for j in range(d):
        paired[j] = 0.5 * (z[j] + z[partner[j]].conjugate())
    z[:] = paired
    return True


@njit(cache=True, error_model="numpy")
def _factors_from_roots(z, odd, u, v, t):
    """:func:`~coleman.core.polyroots.factors_from_roots` of one polynomial's paired roots ``z``."""
    d = z.size
    F = d // 2
    cls = np.empty(d, dtype=np.int64)
    for j in range(d):
        cls[j] = 0 if z[j].imag > 0 else (1 if z[j].imag == 0 else 2)
    order = np.empty(d, dtype=np.int64)
    n = 0
    for c in range(3):  # lexsort by (class, real part): stable insertion within each class
        start = n
        for j in range(d):
            if cls[j] == c:
                i = n
                while i > start and z[order[i - 1]].real > z[j].real:
                    order[i] = order[i - 1]
                    i -= 1
                order[i] = j
                n += 1
    nc = 0
    for j in range(d):
        if cls[j] == 0:
            nc += 1
    for f in range(F):
        if f < nc:
            z1 = z[order[f]]
            u[f] = -2.0 * z1.real
            v[f] = z1.real ** 2 + z1.imag ** 2
        else:
            i1 = min(max(nc + 2 * (f - nc), 0), d - 1)
            i2 = min(i1 + 1, d - 1)
            r1, r2 = z[order[i1]].real, z[order[i2]].real
            u[f] = -(r1 + r2)
            v[f] = r1 * r2
    if odd:
        t[0] = -z[order[d - 1 - nc]].real


@njit(cache=True, error_model="numpy")
def _match_factors(u, v, u_ref, v_ref):
    """:func:`~coleman.core.polyroots.match_factors` of one polynomial's factors, in place."""
    F = u.size
    if F <= 1:
        return
    D = np.empty((F, F))
    for i in range(F):
        for j in range(F):
            x = abs(u[i] - u_ref[j]) + abs(v[i] - v_ref[j])
            D[i, j] = x if math.isfinite(x) else np.inf
    pos = np.zeros(F, dtype=np.int64)
    for _ in range(F):
        best, bi, bj = np.inf, 0, 0
        first = True
        for i in range(F):
            for j in range(F):
                if first or D[i, j] < best:
                    best, bi, bj, first = D[i, j], i, j, False
        pos[bj] = bi
        for k in range(F):
            D[bi, k] = np.inf
            D[k, bj] = np.inf
    uu, vv = u.copy(), v.copy()
    for j in range(F):
        u[j], v[j] = uu[pos[j]], vv[pos[j]]


@njit(cache=True, error_model="numpy")
def march_step(TL, x, y, xs, Uh, Vh, Th, nh, odd, first, iterations, step_tol, sep_tol, offsets, u, v, t, g,
               status):
    """One speed of every lane: growth rates, factors and status (module notes).

    Parameters
    ----------
    TL : ndarray, shape (K, d + 1, M)
        The lanes' ``omega`` tables (``sum_k TL[k] y**k`` are the coefficients, highest power of
        ``lambda`` first).
    x, y : ndarray, shape (M,)
        The speed ``omega``, and the tables' variable (``omega`` or ``omega**2``).
    xs : ndarray, shape (3, M)
        Speeds of the factor history, oldest first; ``nh`` (1 to 3) are valid.
    Uh, Vh : ndarray, shape (3, F, M)
        The history's quadratic factors.
    Th : ndarray, shape (3, M)
        The history's linear factor (``odd`` degree; otherwise unused).
    nh : int
        Valid history entries.
    odd : bool
        Odd degree: a linear factor.
    first, iterations : int
        Bairstow steps before the first convergence test, and at most (:func:`~coleman.core.polyroots.converge`).
    step_tol, sep_tol : float
        :data:`~coleman.core.polyroots.STEP_TOL` and :data:`~coleman.core.polyroots.SEPARATION_TOL` (passed
        in, not read as globals: numba would freeze them into the cached machine code).
    offsets : ndarray, shape (d,), complex
        :func:`coleman.core.batch_growth.start_offsets`: the moves of the Aberth starts (as
        ``_aberth_starts`` there).
    u, v, t, g, status
        Out: factors ``(F, M)``, ``(M,)``; growth rate ``(M,)``; :data:`BAIRSTOW`, :data:`ABERTH` or
        :data:`EIGENVALUES` per point (``(M,)``).  For the last, the factors are the predicted ones and ``g``
        is not set: the caller solves those points by eigenvalues and matches their factors to these.
    """
    _, n, M = TL.shape
    d = n - 1
    F = u.shape[0]
    a = np.empty(n)
    uu, vv, tt = np.empty(F), np.empty(F), np.empty(1)
    up, vp, tp = np.empty(F), np.empty(F), np.empty(1)
    du, dv = np.empty(F), np.empty(F)
    z = np.empty(d, dtype=np.complex128)
    w = np.empty(3)
    for m in range(M):
        _monic(TL, y[m], m, a)
        bad = False  # Lagrange weights of the history at x (repeated speeds: the last factors)
        for i in range(nh):
            w[i] = 1.0
            for k in range(nh):
                if k != i:
                    w[i] *= (x[m] - xs[k, m]) / (xs[i, m] - xs[k, m])
            bad |= not math.isfinite(w[i])
        if bad:
            for i in range(nh):
                w[i] = 1.0 if i == nh - 1 else 0.0
        for f in range(F):
            su, sv = 0.0, 0.0
            for i in range(nh):
                su += w[i] * Uh[i, f, m]
                sv += w[i] * Vh[i, f, m]
            up[f], vp[f], uu[f], vv[f] = su, sv, su, sv
        tp[0] = 0.0
        if odd:
            for i in range(nh):
                tp[0] += w[i] * Th[i, m]
        tt[0] = tp[0]
        ok = False  # Bairstow's steps: `first`, then one at a time until converged
        for it in range(iterations):
            dt = _refine(a, uu, vv, tt, odd, du, dv)
            if it >= first - 1 and _converged(uu, vv, tt, odd, du, dv, dt, step_tol):
                ok = True
                break
        ok = ok and _separated(uu, vv, tt, odd, sep_tol)
        state = BAIRSTOW
        if not ok:  # Aberth-Ehrlich from the predicted factors' roots moved apart, as _aberth_starts
            for f in range(F):
                sq = np.sqrt(complex(up[f] * up[f] - 4.0 * vp[f]))
                z[f] = 0.5 * (-up[f] + sq)
                z[F + f] = 0.5 * (-up[f] - sq)
            if odd:
                z[d - 1] = -tp[0]
            for j in range(d):
                z[j] += (1.0 + abs(z[j])) * offsets[j]
            ok = _aberth(a, z, _ABERTH_STEPS, step_tol, sep_tol)
            if ok:
                _factors_from_roots(z, odd, uu, vv, tt)
                _match_factors(uu, vv, up, vp)
                state = ABERTH
        if ok:
            g[m] = _max_real_part(uu, vv, tt, odd)
            for f in range(F):
                u[f, m], v[f, m] = uu[f], vv[f]
            t[m] = tt[0]
        else:
            state = EIGENVALUES
            for f in range(F):
                u[f, m], v[f, m] = up[f], vp[f]
            t[m] = tp[0]
        status[m] = state


@njit(cache=True, error_model="numpy")
def _circle_start(a, z):
    """``d`` points on the circle of the roots' geometric mean modulus ``|a_d|**(1/d)`` (monic ``a``), turned
    off the real axis."""
    d = z.size
    r = abs(a[d]) ** (1.0 / d) if d else 1.0
    r = r if r > 0 and math.isfinite(r) else 1.0
    for j in range(d):
        z[j] = r * np.exp(1j * (2.0 * np.pi * j / d + 0.4))


@njit(cache=True, error_model="numpy")
def march_first(TL, QL, y, step_tol, sep_tol, u, v, t, g, status):
    """The first speed of every lane: all roots by Aberth's method from a circle (eigenvalues where it fails).

    The start is :func:`_circle_start`; at most 60 steps, accepted as
    :func:`coleman.core.polyroots.aberth` accepts (``real=True``).  On an isotropic pylon (``QL`` of
    shape ``(K, d/2 + 1, M)``, the complex table of eq. 32 ``q``, whose product with its conjugate the
    real polynomial is; otherwise shape ``(0, 0, 0)``), the roots ``rho`` of ``q`` instead, each paired
    with its conjugate (as :func:`coleman.core.batch_growth.eig_points`): the product's roots are all
    double at ``omega = 0``, where no method accepts them.  Other arguments as for :func:`march_step`;
    ``status`` is :data:`ABERTH` or :data:`EIGENVALUES` (the factors then unset: the caller solves
    those points).
    """
    _, n, M = TL.shape
    d = n - 1
    F = u.shape[0]
    a = np.empty(n)
    z = np.empty(d, dtype=np.complex128)
    uu, vv, tt = np.empty(F), np.empty(F), np.empty(1)
    odd = d % 2 == 1
    nq = QL.shape[1]
    qa = np.empty(nq, dtype=np.complex128)
    rho = np.empty(max(nq - 1, 0), dtype=np.complex128)
    for m in range(M):
        if nq:
            _monic(QL, y[m], m, qa)
            _circle_start(qa, rho)
            ok = rho.size > 0 and _aberth(qa, rho, _FIRST_STEPS, step_tol, sep_tol, False)
            if ok:
                big = -np.inf
                for f in range(F):
                    u[f, m], v[f, m] = -2.0 * rho[f].real, rho[f].real ** 2 + rho[f].imag ** 2
                    big = max(big, rho[f].real)
                g[m] = big
                t[m] = 0.0
        else:
            _monic(TL, y[m], m, a)
            _circle_start(a, z)
            ok = d > 0 and _aberth(a, z, _FIRST_STEPS, step_tol, sep_tol)
            if ok:
                _factors_from_roots(z, odd, uu, vv, tt)
                g[m] = _max_real_part(uu, vv, tt, odd)
                for f in range(F):
                    u[f, m], v[f, m] = uu[f], vv[f]
                t[m] = tt[0]
        status[m] = ABERTH if ok else EIGENVALUES

