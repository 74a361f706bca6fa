"""Instabilities narrower than the speed grid: where to look between grid points.

A speed grid can step over an unstable range of any width below its spacing.
Two mechanisms make such narrow ranges, and each is detected from data the
grid already has, the roots ``w_j`` and their speed derivatives
``w_j' = -P_omega / P_w`` (implicit differentiation of ``P(w, omega) = 0``);
where those data cannot be trusted, the interval is bisected:

* **Near-double roots.**  A narrow range of an undamped rotor lies between two
  folds B and D (Fig. 2) where a pair of real roots merges, and a damped one
  near a branch point close to the real axis.  The roots themselves are
  singular there, but ``D_jk = (w_j - w_k)^2`` and its derivative
  ``D_jk' = 2 (w_j - w_k)(w_j' - w_k')`` are smooth, so the pair's point of
  closest approach is found by the secant method on ``D_jk' = 0`` (complex
  secant, real part kept), which is exact for the local quadratic model of
  ``D_jk`` whatever the width of the range.  Pairs that, extrapolated
  linearly, close in by half within an interval are examined.
* **Smooth humps.**  A simple root whose growth rate ``-Im w_j`` rises just
  above zero between two grid points where it is negative (as just below a
  least-stabilising damping).  A cubic Hermite interpolant of ``-Im w_j``
  (values and derivatives at both ends, roots matched across the interval)
  predicts the peak; where it reaches at least half-way from the lower end to
  zero, the growth is maximised on that interval by Brent's method.
* **Fast-moving roots.**  Where a root moves more than the tracking's
  ``max_step`` (relative) between two grid points, has no finite derivative
  there, or lands further than a quarter of it from its velocity
  prediction, neither model can be trusted (three roots meeting, as at the
  narrow stable window of the undamped ``s = 0.5`` worked example near
  ``omega^2 = 2.2113``); such an interval is bisected as the branch tracking
  does (:func:`coleman.core.tracking.track_roots` on that interval alone),
  down to its folds, and every speed of the bisection is added.

The speeds found are inserted into the grid that brackets the ranges
(:func:`coleman.core.ranges.unstable_ranges_on_grid`); the range ends are then
refined by :func:`coleman.core.range_ends.refine_boundary` as usual.

Limits: the local models assume that only one pair of roots is close within
an interval; three roots meeting at one point where none of them moves fast
between the grid points, or two narrow features in the same interval of the
same pair, may still be missed.
"""

from __future__ import annotations

import numpy as np

from .polynomial import CharacteristicPolynomial, batched_roots, deflate, polyder, polyval
from .tracking import MAX_STEP, match_roots, track_roots

__all__ = ["root_velocities", "match_roots", "subgrid_speeds"]

_SECANT_STEPS = 12
_BISECTED_POINTS = 64  # most speeds of one fast interval's bisection
_HUMP_STEPS = 16
_PROBES = 2.0 ** -np.arange(0, 34, 1.5)  # relative offsets probed around a closest approach


def _own_parts(poly: CharacteristicPolynomial, om: np.ndarray, k: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Coefficients and their ``omega``-derivative at ``om``, ``k`` structural zero roots deflated
    (``k`` = :attr:`CharacteristicPolynomial.deflation` when not given)."""
    c = poly.coefficients(om)
    dc = poly.coefficients_domega(om)
    k = poly.deflation if k is None else k
    if k:
        c, dc = c[..., : c.shape[-1] - k], dc[..., : dc.shape[-1] - k]
    return c, dc


def _velocities(c: np.ndarray, dc: np.ndarray, r: np.ndarray) -> np.ndarray:
    """``-P_omega / P_w`` at the roots ``r`` (``inf`` where not finite)."""
    Pw = polyval(polyder(c)[:, None, :], r)
    Po = polyval(dc[:, None, :], r)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        v = -Po / Pw
    return np.where(np.isfinite(v), v, np.inf)


def root_velocities(poly: CharacteristicPolynomial, om: np.ndarray, own: np.ndarray) -> np.ndarray:
    """``dw/d omega`` of the polynomial's own roots ``own`` (shape ``(N, m)``) at the speeds ``om``.

    Parameters
    ----------
    poly : CharacteristicPolynomial
    om : ndarray, shape (N,)
        Rotor speeds.
    own : ndarray, shape (N, m)
        Roots of :meth:`CharacteristicPolynomial.own_roots` at ``om``.

    Returns
    -------
    ndarray, shape (N, m), complex
        ``-P_omega / P_w`` at each root (``inf`` at an exact double root).
    """
    c, dc = _own_parts(poly, np.atleast_1d(om))
    return _velocities(c, dc, own)


def _roots_and_velocities(poly: CharacteristicPolynomial, x: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Own roots at ``x`` and their speed derivatives, from one evaluation of the coefficients
    (``k`` = :attr:`CharacteristicPolynomial.deflation`)."""
    c, dc = _own_parts(poly, x, k)
    r = batched_roots(deflate(c, 0))
    return r, _velocities(c, dc, r)


def _pair_data(poly: CharacteristicPolynomial, x: np.ndarray, centre: np.ndarray, k: int):
    """At each speed ``x[i]``, ``(d, dv, c, cv)`` of the two roots nearest ``centre[i]``: their
    difference, its speed derivative, their mean and its derivative (vectorised)."""
    r, v = _roots_and_velocities(poly, x, k)
    ab = np.argsort(np.abs(r - centre[:, None]), axis=1)[:, :2]
    ra, rb = np.take_along_axis(r, ab, axis=1).T
    va, vb = np.take_along_axis(v, ab, axis=1).T
    with np.errstate(invalid="ignore"):
        return ra - rb, va - vb, 0.5 * (ra + rb), 0.5 * (va + vb)


def _closest_approaches(poly, lo, hi, d0, dv0, d1, dv1, c0, c1, k):
    """Secant on ``D' = 2 d dv = 0`` in every interval ``[lo_i, hi_i]`` at once (complex secant, real
    part kept, clipped to the interval).

    Returns the speed ``x`` of each pair's closest approach and the local
    model there: ``D = d^2``, ``D'``, ``D''`` (the last secant slope), the
    pair's mean ``c`` and ``c'``.
    """
    n = lo.size
    h = hi - lo
    slope_c = (c1 - c0) / h
    centre = lambda x, i: c0[i] + slope_c[i] * (x - lo[i])  # noqa: E731
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        x0, x1 = lo.copy(), hi.copy()
        f0, f1 = 2 * d0 * dv0, 2 * d1 * dv1
        # an exact double root at a grid point: start just inside
        for bad, x, f, d, dv, frac in ((~np.isfinite(f0), x0, f0, d0, dv0, 0.1),
                                       (~np.isfinite(f1), x1, f1, d1, dv1, 0.9)):
            if bad.any():
                x[bad] = lo[bad] + frac * h[bad]
                dd, ddv, _, _ = _pair_data(poly, x[bad], centre(x[bad], bad), k)
                d[bad], dv[bad], f[bad] = dd, ddv, 2 * dd * ddv
        first = np.abs(d0) < np.abs(d1)
        best = np.where(first, x0, x1)
        best_d, best_dv = np.where(first, d0, d1), np.where(first, dv0, dv1)
        best_c, best_cv = np.where(first, c0, c1), np.full(n, slope_c)
        curv = (f1 - f0) / (x1 - x0)
        active = np.ones(n, dtype=bool)
        for _ in range(_SECANT_STEPS):
            active &= np.isfinite(f0) & np.isfinite(f1) & (f1 != f0)
            if not active.any():
                break
            x = np.where(active, x1 - f1 * (x1 - x0) / np.where(active, f1 - f0, 1.0), x1)
            x = np.clip(np.real(x), lo, hi)
            active &= np.abs(x - x1) > 1e-15 * np.maximum(1.0, np.abs(x))
            idx = np.flatnonzero(active)
            if not idx.size:
                break
            d, dv, c, cv = _pair_data(poly, x[idx], centre(x[idx], idx), k)
            f = 2 * d * dv
            curv[idx] = np.where(x[idx] != x1[idx], (f - f1[idx]) / (x[idx] - x1[idx]), curv[idx])
            better = np.abs(d) <= np.abs(best_d[idx])
            b = idx[better]
            best[b], best_d[b], best_dv[b], best_c[b], best_cv[b] = x[b], d[better], dv[better], c[better], cv[better]
            x0[idx], f0[idx] = x1[idx], f1[idx]
            x1[idx], f1[idx] = x[idx], f
        # NaN for pairs whose data was not finite (they are not refined)
        out = best, best_d**2, 2 * best_d * best_dv, curv, best_c, best_cv
    return out


def _model_peaks(x, h, D, D1, D2, c, cv, lo, hi) -> np.ndarray:
    """Speed of the largest growth of the pair ``c(u) +- sqrt(D(u)) / 2`` near each closest approach.

    ``c(u) = c + c' u`` and ``D(u) = D + D' u + D'' u^2 / 2`` (``u = omega - x``),
    searched at offsets ``u = 0, +-h 2^-k`` (``k = 0, 1.5, ..., 33``) with no
    root-finding.
    """
    offs = np.concatenate([[0.0], _PROBES, -_PROBES])
    u = np.clip(x[:, None] + h[:, None] * offs[None, :], lo[:, None], hi[:, None]) - x[:, None]
    ok = lambda a: np.where(np.isfinite(a), a, 0.0)  # noqa: E731
    with np.errstate(invalid="ignore", over="ignore"):
        Du = D[:, None] + ok(D1)[:, None] * u + 0.5 * ok(D2)[:, None] * u**2
        g = -(c[:, None] + ok(cv)[:, None] * u).imag + 0.5 * np.abs(np.sqrt(Du).imag)
    g = np.where(np.isfinite(g), g, -np.inf)
    return x + u[np.arange(x.size), np.argmax(g, axis=1)]


def _hermite_peak(y0, y1, s0, s1, h):
    """Largest value of the cubic Hermite interpolant on ``[0, 1]`` (vectorised) and its ``t``."""
    m0, m1 = s0 * h, s1 * h
    # y(t) = a t^3 + b t^2 + m0 t + y0
    a = 2 * y0 + m0 - 2 * y1 + m1
    b = -3 * y0 - 2 * m0 + 3 * y1 - m1
    A, B, C = 3 * a, 2 * b, m0
    # near a double root the slopes can be huge: B * B may overflow, and the peak is then clipped to an end
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        disc = np.sqrt(np.maximum(B * B - 4 * A * C, 0.0))
        t1 = np.where(A != 0, (-B + disc) / (2 * A), np.where(B != 0, -C / B, 0.5))
        t2 = np.where(A != 0, (-B - disc) / (2 * A), 0.5)
    best_y = np.full(np.shape(y0), -np.inf)
    best_t = np.full(np.shape(y0), 0.5)
    for t in (t1, t2):
        t = np.clip(np.nan_to_num(t, nan=0.5), 0.0, 1.0)
        y = ((a * t + b) * t + m0) * t + y0
        better = y > best_y
        best_y, best_t = np.where(better, y, best_y), np.where(better, t, best_t)
    return best_y, best_t


def _hump_peaks(poly, lo, hi, w0, w1, v0, v1, tp, k) -> np.ndarray:
    """Speed of the largest growth of one root in every interval ``[lo_i, hi_i]`` at once.

    Safeguarded secant (regula falsi, Illinois) on the root's growth slope
    ``-Im w'`` (``w' = -P_omega / P_w``), started at the Hermite peak ``tp``;
    the root is followed as the one nearest its cubic Hermite prediction.
    """
    h = hi - lo

    v0, v1 = np.where(np.isfinite(v0), v0, 0.0), np.where(np.isfinite(v1), v1, 0.0)

    def predict(x, i):  # cubic Hermite of the complex root between the ends
        t = (x - lo[i]) / h[i]
        h00, h10, h01, h11 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2, t**3 - t**2
        return h00 * w0[i] + h10 * h[i] * v0[i] + h01 * w1[i] + h11 * h[i] * v1[i]

    def slope(x, i):
        r, v = _roots_and_velocities(poly, x, k)
        j = np.argmin(np.abs(r - predict(x, i)[:, None]), axis=1)[:, None]
        y = -np.take_along_axis(r, j, axis=1)[:, 0].imag
        s = -np.take_along_axis(v, j, axis=1)[:, 0].imag
        return y, np.where(np.isfinite(s), s, 0.0)

    xm = lo + tp * h
    ym, sm = slope(xm, np.arange(lo.size))
    best, best_y = xm.copy(), ym.copy()
    s_lo, s_hi = -v0.imag, -v1.imag  # finite: hump intervals have finite end slopes
    # bracket the zero of the slope: [a, b] with s(a) > 0 > s(b)
    a = np.where(sm > 0, xm, lo)
    b = np.where(sm > 0, hi, xm)
    sa = np.where(sm > 0, sm, s_lo)
    sb = np.where(sm > 0, s_hi, sm)
    active = (sa > 0) & (sb < 0) & np.isfinite(sa) & np.isfinite(sb)
    side = np.zeros(lo.size)
    for _ in range(_HUMP_STEPS):
        idx = np.flatnonzero(active)
        if not idx.size:
            break
        x = (a[idx] * sb[idx] - b[idx] * sa[idx]) / (sb[idx] - sa[idx])
        y, s = slope(x, idx)
        better = y > best_y[idx]
        best[idx[better]], best_y[idx[better]] = x[better], y[better]
        pos = s > 0
        # Illinois: halve the slope kept at the end that stays
        ia, ib = idx[pos], idx[~pos]
        a[ia], sa[ia] = x[pos], s[pos]
        sb[ia] = np.where(side[ia] == 1, 0.5 * sb[ia], sb[ia])
        b[ib], sb[ib] = x[~pos], s[~pos]
        sa[ib] = np.where(side[ib] == -1, 0.5 * sa[ib], sa[ib])
        side[ia], side[ib] = 1, -1
        active[idx] &= (b[idx] - a[idx] > 1e-13 * np.maximum(1.0, b[idx])) & (s != 0)
    return best


def subgrid_speeds(poly: CharacteristicPolynomial, om: np.ndarray, *, own: np.ndarray | None = None,
                   max_features: int = 200) -> np.ndarray:
    """Speeds between the grid points ``om`` where a narrow instability may lie (see module notes).

    All candidate intervals are refined together, a few batched root
    computations per step.

    Parameters
    ----------
    poly : CharacteristicPolynomial
    om : ndarray, shape (N,)
        Increasing speed grid.
    own : ndarray, shape (N, m), optional
        :meth:`CharacteristicPolynomial.own_roots` at ``om``, when the caller
        has them (computed otherwise).
    max_features : int
        Bound on the near-double-root pairs, the humps and the fast intervals
        examined (the work of one call).

    Returns
    -------
    ndarray
        Sorted speeds strictly inside ``(om[0], om[-1])``, to be added to the
        grid; each is the growth-rate maximum found near one feature.

    Examples
    --------
    Undamped, ``A3 = 1e-6``: a range about ``3e-3`` wide near ``omega = 1.64``
    lies between two points of a grid with spacing ``0.0075``; a sub-grid
    speed falls inside it.

    >>> import numpy as np
    >>> from coleman import Rotor
    >>> from coleman.core.verdict import growth_rate
    >>> from coleman.core.polynomial import CharacteristicPolynomial
    >>> poly = CharacteristicPolynomial(Rotor(A1=0.07, A2=0.22, A3=1e-6, s=1.0))
    >>> om = np.linspace(0.0, 3.0, 401)
    >>> bool(growth_rate(poly, om).max() > 1e-7)
    False
    >>> bool(growth_rate(poly, subgrid_speeds(poly, om)).max() > 1e-7)
    True
    """
    om = np.asarray(om, dtype=float)
    if om.size < 2:
        return np.empty(0)
    k = poly.deflation
    if own is None:
        own, vel = _roots_and_velocities(poly, om, k)
    else:
        vel = root_velocities(poly, om, own)
    h = np.diff(om)
    w0, v0 = own[:-1], vel[:-1]
    pred = w0 + np.where(np.isfinite(v0), v0, 0.0) * h[:, None]
    perm = match_roots(own[1:], pred)
    w1, v1 = np.take_along_axis(own[1:], perm, axis=1), np.take_along_axis(vel[1:], perm, axis=1)
    found: list[np.ndarray] = []

    # --- fast-moving roots: bisected as the tracking does ------------------------------------------
    with np.errstate(invalid="ignore", over="ignore"):
        step = np.max(np.abs(w1 - w0) / (1.0 + np.abs(w0)), axis=1)
        miss = np.max(np.abs(w1 - pred) / (1.0 + np.abs(pred)), axis=1)
    fast = ~(step <= MAX_STEP) | ~(miss <= 0.25 * MAX_STEP) | ~np.all(np.isfinite(v0) & np.isfinite(v1), axis=1)
    fi = np.flatnonzero(fast & (h > 1e-9 * (1.0 + np.abs(om[1:]))))
    if fi.size > max_features:  # the worst predicted first
        fi = np.sort(fi[np.argsort(-np.nan_to_num(miss[fi], nan=np.inf))[:max_features]])
    for i in fi:   # from the roots the grid has at the interval's ends
        found.append(track_roots(poly, float(om[i]), float(om[i + 1]), points=2, max_step=MAX_STEP,
                                 max_points=_BISECTED_POINTS, roots=poly.with_mirrors(own[i:i + 2]))[0][1:-1])

    # --- near-double roots: pairs that close in by half within an interval ---------------------
    m = own.shape[1]
    J, K = np.triu_indices(m, 1)
    d0, d1 = w0[:, J] - w0[:, K], w1[:, J] - w1[:, K]
    hh = h[:, None]
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        dv0, dv1 = v0[:, J] - v0[:, K], v1[:, J] - v1[:, K]
        a0, a1 = np.abs(d0), np.abs(d1)
        # |d + t h dv| <= |d| / 2 with t <= 1 needs h |dv| >= |d| / 2: the pairs that cannot close in by
        # half from either end are left out before the exact test (a margin of 1 % for rounding)
        far = (2.02 * hh * np.abs(dv0) < a0) & (2.02 * hh * np.abs(dv1) < a1)
    close = np.zeros(d0.shape, dtype=bool)
    ic, pc = np.nonzero(~far)
    if ic.size:
        e0, e1, f0, f1, hc = d0[ic, pc], d1[ic, pc], dv0[ic, pc], dv1[ic, pc], h[ic]
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            # smallest |d + t h dv| over t in [0, 1], extrapolated from either end
            t0 = np.clip(np.nan_to_num(-np.real(np.conj(e0) * f0) / (np.abs(f0) ** 2 * hc), nan=0.0), 0.0, 1.0)
            t1 = np.clip(np.nan_to_num(np.real(np.conj(e1) * f1) / (np.abs(f1) ** 2 * hc), nan=0.0), 0.0, 1.0)
            close0 = np.abs(e0 + t0 * hc * f0) <= 0.5 * a0[ic, pc]
            close1 = np.abs(e1 - t1 * hc * f1) <= 0.5 * a1[ic, pc]
        close[ic, pc] = (close0 | close1 | ~np.isfinite(f0) | ~np.isfinite(f1)) & (a0[ic, pc] + a1[ic, pc] > 0)
    ii, pp = np.nonzero(close)
    if not poly.mirrored:  # eq. 31's roots pair as w, -conj(w) with equal growth: one pair of each mirror image
        keep = np.real(w0[ii, J[pp]] + w0[ii, K[pp]]) >= 0
        ii, pp = ii[keep], pp[keep]
    if ii.size > max_features:  # the nearest approaches first
        keep = np.argsort(np.minimum(np.abs(d0), np.abs(d1))[ii, pp])[:max_features]
        ii, pp = ii[keep], pp[keep]
    if ii.size:
        jj, kk = J[pp], K[pp]
        c0, c1 = 0.5 * (w0[ii, jj] + w0[ii, kk]), 0.5 * (w1[ii, jj] + w1[ii, kk])
        xs, D, D1, D2, c, cv = _closest_approaches(poly, om[ii], om[ii + 1], d0[ii, pp], dv0[ii, pp], d1[ii, pp],
                                                   dv1[ii, pp], c0, c1, k)
        found.append(xs)
        # the growth peak of the pair's local model near each closest approach
        found.append(_model_peaks(xs, h[ii], D, D1, D2, c, cv, om[ii], om[ii + 1]))

    # --- smooth humps of one root's growth rate --------------------------------------------------
    y0, y1 = -w0.imag, -w1.imag
    s0, s1 = -v0.imag, -v1.imag
    ok = np.isfinite(s0) & np.isfinite(s1)
    yp, tp = _hermite_peak(y0, y1, np.where(ok, s0, 0.0), np.where(ok, s1, 0.0), hh)
    hump = ok & (yp > np.maximum(y0, y1)) & (2 * yp >= np.minimum(y0, y1)) & (tp > 0) & (tp < 1)
    if not poly.mirrored:  # the mirror root -conj(w) has the same hump
        hump &= w0.real >= 0
    if poly.rotor.damped:
        # a damped root that grows at an end of its interval makes that grid speed not stable: the hump's
        # peak would only join the range that speed is in already, so only humps stable at both ends count
        hump &= ~(np.maximum(y0, y1) > 0)
    ih, jh = np.nonzero(hump)
    if ih.size > max_features:  # the highest predicted peaks first
        keep = np.argsort(-yp[ih, jh])[:max_features]
        ih, jh = ih[keep], jh[keep]
    if ih.size:
        found.append(_hump_peaks(poly, om[ih], om[ih + 1], w0[ih, jh], w1[ih, jh], v0[ih, jh], v1[ih, jh],
                                 tp[ih, jh], k))

    out = np.unique(np.concatenate(found)) if found else np.empty(0)
    return out[(out > om[0]) & (out < om[-1])]
