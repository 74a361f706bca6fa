"""Vectorised factorisation of many real polynomials into quadratic factors (Bairstow), with a check.

Used by :mod:`coleman.batch` to find the largest real part of the roots of
the real characteristic polynomial in ``lambda = i w`` at many rotor-speed
points at once, without LAPACK.  Polynomials are stored column-wise:
``a[k, m]`` is the coefficient of ``lambda**(d - k)`` of polynomial ``m``
(``a[0] == 1``, monic).  A factorisation is ``d // 2`` quadratic factors
``lambda**2 + u lambda + v`` (arrays ``u, v`` of shape ``(F, M)``) and, for
odd ``d``, one linear factor ``lambda + t``.

* :func:`refine` improves given factors by Bairstow's method (Newton's
  method on the remainder of the division by each quadratic; Newton's method
  on the root for the linear factor), every factor against the full
  polynomial.
* :func:`backward_ok` is the acceptance test: the product of the factors,
  expanded, must reproduce every coefficient to ``64 eps`` times the size of
  the terms in the expansion (a coefficient-wise backward error, as small as
  that of LAPACK's companion eigenvalues).  The product of the factors is then
  the exact characteristic polynomial of nearby coefficients, so the roots
  are *all* the roots, with no root missed or found twice.  Factors that
  converged to the same quadratic, diverged, or stalled at a multiple root
  fail it, and :mod:`coleman.batch` recomputes those points by eigenvalues.
* :func:`factors_from_roots` turns roots (from eigenvalues) into factors,
  the start of the tracking along each rotor's speed grid.
"""

from __future__ import annotations

import numpy as np

__all__ = ["companion_roots", "factors_from_roots", "refine", "backward_ok", "max_real_part", "BACKWARD_TOL"]

BACKWARD_TOL = 64 * np.finfo(float).eps
"""Accepted coefficient-wise backward error of a factorisation (relative to the expansion's terms)."""


def companion_roots(a: np.ndarray) -> np.ndarray:
    """Roots of monic real polynomials ``a`` (shape ``(d + 1, M)``) by LAPACK, shape ``(M, d)``."""
    d = a.shape[0] - 1
    M = a.shape[1]
    if d == 0:
        return np.zeros((M, 0), dtype=complex)
    comp = np.zeros((M, d, d))
    comp[:, 0, :] = -a[1:].T
    idx = np.arange(d - 1)
    comp[:, idx + 1, idx] = 1.0
    return np.linalg.eigvals(comp).astype(complex)


def factors_from_roots(r: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """Quadratic (and, for odd degree, linear) factors from the roots of real polynomials.

    Parameters
    ----------
    r : ndarray, shape (M, d), complex
        Roots as LAPACK returns them for real matrices: complex ones in exact
        conjugate pairs, real ones with zero imaginary part.

    Returns
    -------
    u, v : ndarray, shape (d // 2, M)
        ``lambda**2 + u lambda + v``: each root of positive imaginary part
        with its conjugate, then the real roots in increasing order, paired.
    t : ndarray, shape (M,), or None
        ``lambda + t`` (the largest real root) when ``d`` is odd.
    """
    M, d = r.shape
    F = d // 2
    im = r.imag
    cls = np.where(im > 0, 0, np.where(im == 0, 1, 2))
    order = np.lexsort((r.real, cls), axis=-1)
    rs = np.take_along_axis(r, order, axis=-1)
    nc = np.sum(cls == 0, axis=-1)
    f = np.arange(F)[:, None]
    cplx = f < nc[None, :]
    i1 = np.where(cplx, f, nc[None, :] + 2 * (f - nc[None, :]))
    i2 = np.where(cplx, f, i1 + 1)
    i1, i2 = np.clip(i1, 0, d - 1), np.clip(i2, 0, d - 1)
    cols = np.arange(M)[None, :]
    z1, z2 = rs[cols, i1], rs[cols, i2]
    u = np.where(cplx, -2.0 * z1.real, -(z1.real + z2.real))
    v = np.where(cplx, z1.real**2 + z1.imag**2, z1.real * z2.real)
    t = None
    if d % 2:
        t = -rs[np.arange(M), d - 1 - nc].real  # the last real root (nc complex, then d - 2 nc real)
    return u, v, t


def refine(a: np.ndarray, u: np.ndarray, v: np.ndarray, t: np.ndarray | None, iterations: int):
    """Bairstow steps on every quadratic factor (Newton steps on the linear one), in place.

    Parameters
    ----------
    a : ndarray, shape (d + 1, M)
        Monic coefficients, highest power first.
    u, v : ndarray, shape (F, M)
        Quadratic factors ``lambda**2 + u lambda + v``; overwritten.
    t : ndarray, shape (M,), or None
        Linear factor ``lambda + t`` (odd degree); overwritten.
    iterations : int
        Steps taken (no convergence test here: see :func:`backward_ok`).
    """
    d = a.shape[0] - 1
    with np.errstate(all="ignore"):
        for _ in range(iterations):
            if u.shape[0]:
                # b_k = a_k - u b_{k-1} - v b_{k-2}, c_k = b_k - u c_{k-1} - v c_{k-2}; then Newton on
                # the remainder (b_{d-1}, b_d):  [c_{d-2} c_{d-3}; c_{d-1} c_{d-2}] [du dv]' = [b_{d-1} b_d]'
                b = [np.broadcast_to(a[0], u.shape), a[1] - u * a[0]]
                for k in range(2, d + 1):
                    b.append(a[k] - u * b[k - 1] - v * b[k - 2])
                c = [b[0], b[1] - u * b[0]]
                for k in range(2, d):
                    c.append(b[k] - u * c[k - 1] - v * c[k - 2])
                cm3 = c[d - 3] if d >= 3 else 0.0
                det = c[d - 2] * c[d - 2] - cm3 * c[d - 1]
                u += (b[d - 1] * c[d - 2] - b[d] * cm3) / det
                v += (b[d] * c[d - 2] - b[d - 1] * c[d - 1]) / det
            if t is not None:
                x = -t
                p, dp = a[0] * np.ones_like(x), np.zeros_like(x)
                for k in range(1, d + 1):
                    dp = dp * x + p
                    p = p * x + a[k]
                t += p / dp


def _expand(u: np.ndarray, v: np.ndarray, t: np.ndarray | None) -> np.ndarray:
    """Coefficients of the product of the factors, shape ``(d + 1, M)``."""
    F, M = u.shape
    e = [np.ones(M)] if t is None else [np.ones(M), t]
    for f in range(F):
        n = len(e)
        new = []
        for k in range(n + 2):
            term = e[k] if k < n else 0.0
            if 0 <= k - 1 < n:
                term = term + u[f] * e[k - 1]
            if 0 <= k - 2 < n:
                term = term + v[f] * e[k - 2]
            new.append(term)
        e = new
    return np.array(e)


def backward_ok(a: np.ndarray, u: np.ndarray, v: np.ndarray, t: np.ndarray | None) -> np.ndarray:
    """Per polynomial: the factors reproduce ``a`` to :data:`BACKWARD_TOL` (module notes).

    Returns a boolean array of shape ``(M,)``; NaN or infinite factors fail.
    """
    with np.errstate(all="ignore"):
        e = _expand(u, v, t)
        s = _expand(np.abs(u), np.abs(v), None if t is None else np.abs(t))
        ok = np.abs(e - a) <= BACKWARD_TOL * (s + np.abs(a))
        return np.all(ok, axis=0) & np.all(np.isfinite(s), axis=0)


def max_real_part(u: np.ndarray, v: np.ndarray, t: np.ndarray | None) -> np.ndarray:
    """Largest real part of the roots of the factors, shape ``(M,)``."""
    with np.errstate(invalid="ignore"):
        disc = u * u - 4.0 * v
        sq = np.sqrt(np.maximum(disc, 0.0))
        # the larger real root without cancellation: (-u + sq) / 2, or 2 v / (-u - sq) for u > 0
        big = np.where(u > 0, np.where(u + sq > 0, 2.0 * v / (-u - sq), 0.0), 0.5 * (-u + sq))
        re = np.where(disc < 0, -0.5 * u, big)
        g = np.max(re, axis=0) if u.shape[0] else np.full(u.shape[1], -np.inf)
    if t is not None:
        g = np.maximum(g, -t)
    return g
