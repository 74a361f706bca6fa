"""Instabilities narrower than the speed grid: where to look between grid points.

A speed grid can step over an unstable range of any width below its spacing.
Two mechanisms make such narrow ranges, and each is detected from data the
grid already has, the roots ``w_j`` and their speed derivatives
``w_j' = -P_omega / P_w`` (implicit differentiation of ``P(w, omega) = 0``):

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
  above zero between two grid points (as just below a least-stabilising
  damping).  A cubic Hermite interpolant of ``-Im w_j`` (values and
  derivatives at both ends, roots matched across the interval) predicts the
  peak; where it reaches at least half-way from the lower end to zero, the
  growth is maximised on that interval by Brent's method.

The speeds found are inserted into the grid that brackets the ranges
(:func:`coleman.analysis.unstable_ranges_on_grid`); the range ends are then
refined by :func:`coleman.critical.refine_boundary` as usual.

Limits: the local models assume that only one pair of roots is close within
an interval; three roots meeting at one point, or two narrow features in the
same interval of the same pair, may still be missed.
"""

from __future__ import annotations

import numpy as np

from .polynomial import CharacteristicPolynomial, polyder, polyval

__all__ = ["root_velocities", "match_roots", "subgrid_speeds"]

_SECANT_STEPS = 12
_PROBES = 2.0 ** -np.arange(0, 34, 1.5)  # relative offsets probed around a closest approach


def _own_parts(poly: CharacteristicPolynomial, om: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    c = poly.coefficients(om)
    dc = poly.coefficients_domega(om)
    k = poly.deflation
    if k:
        c, dc = c[..., : c.shape[-1] - k], dc[..., : dc.shape[-1] - k]
    return c, dc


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
    Pw = polyval(polyder(c)[:, None, :], own)
    Po = polyval(dc[:, None, :], own)
    with np.errstate(divide="ignore", invalid="ignore"):
        v = -Po / Pw
    return np.where(np.isfinite(v), v, np.inf)


def match_roots(nxt: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """Permutation that matches the roots ``nxt[i]`` to the predictions ``pred[i]`` (both ``(N, m)``).

    Nearest prediction where that is one-to-one, an optimal assignment
    elsewhere.  Returns ``perm`` with ``nxt[i, perm[i, j]]`` matched to
    ``pred[i, j]``.
    """
    cost = np.abs(pred[:, :, None] - nxt[:, None, :])
    cost = np.where(np.isfinite(cost), cost, 1e300)
    perm = np.argmin(cost, axis=2)
    srt = np.sort(perm, axis=1)
    bad = np.flatnonzero(np.any(srt[:, 1:] == srt[:, :-1], axis=1))
    if bad.size:
        from scipy.optimize import linear_sum_assignment

        for i in bad:
            r, cols = linear_sum_assignment(cost[i])
            perm[i] = cols[np.argsort(r)]
    return perm


def _closest_pair(poly: CharacteristicPolynomial, x: float, centre: complex):
    r = poly.own_roots(np.array([x]))
    v = root_velocities(poly, np.array([x]), r)[0]
    r = r[0]
    a, b = np.argsort(np.abs(r - centre))[:2]
    with np.errstate(invalid="ignore"):
        return r[a] - r[b], v[a] - v[b], 0.5 * (r[a] + r[b])


def _closest_approach(poly, x0, x1, d0, dv0, d1, dv1, centre0, centre1) -> float:
    """Secant on ``D' = 2 d dv = 0`` between ``x0`` and ``x1``; the real speed of the closest approach."""
    lo, hi = x0, x1
    slope_c = (centre1 - centre0) / (x1 - x0)
    with np.errstate(invalid="ignore", over="ignore"):
        f0, f1 = 2 * d0 * dv0, 2 * d1 * dv1
    if not np.isfinite(f0):  # an exact double root at the grid point: start just inside
        x0 = lo + 0.1 * (hi - lo)
        d0, dv0, _ = _closest_pair(poly, x0, centre0 + slope_c * (x0 - lo))
        f0 = 2 * d0 * dv0
    if not np.isfinite(f1):
        x1 = hi - 0.1 * (hi - lo)
        d1, dv1, _ = _closest_pair(poly, x1, centre0 + slope_c * (x1 - lo))
        f1 = 2 * d1 * dv1
    best = x0 if abs(d0) < abs(d1) else x1
    best_d = min(abs(d0), abs(d1))
    for _ in range(_SECANT_STEPS):
        if not (np.isfinite(f0) and np.isfinite(f1)) or f1 == f0:
            break
        x = x1 - f1 * (x1 - x0) / (f1 - f0)
        x = float(min(max(np.real(x), lo), hi))
        if abs(x - x1) <= 1e-15 * max(1.0, abs(x)):
            break
        d, dv, _ = _closest_pair(poly, x, centre0 + slope_c * (x - lo))
        if abs(d) < best_d:
            best, best_d = x, abs(d)
        x0, f0, x1, f1 = x1, f1, x, 2 * d * dv
    return best


def _hermite_peak(y0, y1, s0, s1, h):
    """Largest value of the cubic Hermite interpolant on ``[0, 1]`` (vectorised) and its ``t``."""
    m0, m1 = s0 * h, s1 * h
    # y(t) = a t^3 + b t^2 + m0 t + y0
    a = 2 * y0 + m0 - 2 * y1 + m1
    b = -3 * y0 - 2 * m0 + 3 * y1 - m1
    A, B, C = 3 * a, 2 * b, m0
    with np.errstate(divide="ignore", invalid="ignore"):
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


def subgrid_speeds(poly: CharacteristicPolynomial, om: np.ndarray, *, max_features: int = 200) -> np.ndarray:
    """Speeds between the grid points ``om`` where a narrow instability may lie (see module notes).

    Parameters
    ----------
    poly : CharacteristicPolynomial
    om : ndarray, shape (N,)
        Increasing speed grid.
    max_features : int
        Bound on the near-double-root pairs examined (the work of one call).

    Returns
    -------
    ndarray
        Sorted speeds strictly inside ``(om[0], om[-1])``, to be added to the
        grid; each is the growth-rate maximum found near one feature.
    """
    from scipy.optimize import minimize_scalar

    om = np.asarray(om, dtype=float)
    if om.size < 2:
        return np.empty(0)
    own = poly.own_roots(om)
    vel = root_velocities(poly, om, own)
    h = np.diff(om)
    w0, v0 = own[:-1], vel[:-1]
    pred = w0 + np.where(np.isfinite(v0), v0, 0.0) * h[:, None]
    perm = match_roots(own[1:], pred)
    w1, v1 = np.take_along_axis(own[1:], perm, axis=1), np.take_along_axis(vel[1:], perm, axis=1)
    found: list[float] = []

    # --- near-double roots: pairs that close in by half within an interval ---------------------
    m = own.shape[1]
    J, K = np.triu_indices(m, 1)
    d0, d1 = w0[:, J] - w0[:, K], w1[:, J] - w1[:, K]
    hh = h[:, None]
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        dv0, dv1 = v0[:, J] - v0[:, K], v1[:, J] - v1[:, K]
        # smallest |d + t h dv| over t in [0, 1], extrapolated from either end
        t0 = np.clip(np.nan_to_num(-np.real(np.conj(d0) * dv0) / (np.abs(dv0) ** 2 * hh), nan=0.0), 0.0, 1.0)
        t1 = np.clip(np.nan_to_num(np.real(np.conj(d1) * dv1) / (np.abs(dv1) ** 2 * hh), nan=0.0), 0.0, 1.0)
        close0 = np.abs(d0 + t0 * hh * dv0) <= 0.5 * np.abs(d0)
        close1 = np.abs(d1 - t1 * hh * dv1) <= 0.5 * np.abs(d1)
    close = (close0 | close1 | ~np.isfinite(dv0) | ~np.isfinite(dv1)) & (np.abs(d0) + np.abs(d1) > 0)
    ii, pp = np.nonzero(close)
    if ii.size > max_features:  # the nearest approaches first
        keep = np.argsort(np.minimum(np.abs(d0), np.abs(d1))[ii, pp])[:max_features]
        ii, pp = ii[keep], pp[keep]
    centres: list[float] = []
    for i, p in zip(ii, pp):
        j, k = J[p], K[p]
        c0, c1 = 0.5 * (w0[i, j] + w0[i, k]), 0.5 * (w1[i, j] + w1[i, k])
        x = _closest_approach(poly, om[i], om[i + 1], d0[i, p], dv0[i, p], d1[i, p], dv1[i, p], c0, c1)
        centres.append(x)
        found.append(x)
    if centres:
        # probe the growth around each closest approach at geometrically shrinking offsets
        xs = np.asarray(centres)
        span = np.repeat(h[ii], 1)
        offs = np.concatenate([[0.0], _PROBES, -_PROBES])
        probes = np.clip(xs[:, None] + span[:, None] * offs[None, :], om[0], om[-1])
        g = np.max(-poly.own_roots(probes.ravel()).imag, axis=1).reshape(probes.shape)
        found.extend(probes[np.arange(len(xs)), np.argmax(g, axis=1)].tolist())

    # --- smooth humps of one root's growth rate --------------------------------------------------
    y0, y1 = -w0.imag, -w1.imag
    s0, s1 = -v0.imag, -v1.imag
    ok = np.isfinite(s0) & np.isfinite(s1)
    yp, tp = _hermite_peak(y0, y1, np.where(ok, s0, 0.0), np.where(ok, s1, 0.0), hh)
    hump = ok & (yp > np.maximum(y0, y1)) & (2 * yp >= np.minimum(y0, y1)) & (tp > 0) & (tp < 1)
    g_fn = lambda x: -float(np.max(-poly.own_roots(np.array([x])).imag))  # noqa: E731
    for i in np.unique(np.nonzero(hump)[0])[:max_features]:
        res = minimize_scalar(g_fn, bounds=(om[i], om[i + 1]), method="bounded",
                              options={"xatol": 1e-13 * max(1.0, om[i + 1])})
        found.append(float(res.x))

    out = np.unique(np.asarray(found, dtype=float))
    return out[(out > om[0]) & (out < om[-1])]
