"""Vectorised root-finding of many polynomials: quadratic factors (Bairstow), Aberth-Ehrlich, eigenvalues.

Used by :mod:`coleman.core.batch` to find the largest real part of the roots of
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
* :func:`accepted` is the acceptance test: every factor's last Newton step
  is below :data:`STEP_TOL` of its root scale (the error estimate of a
  converged simple factor), and no two factors share a root (their
  resultants are not small).  Each factor then divides the polynomial and
  the ``d`` roots are distinct: they are *all* its roots, none missed or
  found twice.  Factors that converged to the same root, diverged, or stalled
  at a multiple root fail it, and :mod:`coleman.core.batch` recomputes those
  points by eigenvalues.
* :func:`converge` drives :func:`refine` point by point: each polynomial stops
  at its first step that passes :func:`converged`, the unconverged ones go on
  alone in smaller arrays, and the result is :func:`accepted` on each
  polynomial's last step (:func:`converged` and :func:`separated`).
* :func:`factors_from_roots` turns roots (from eigenvalues) into factors,
  the start of the tracking along each rotor's speed grid.
* :func:`aberth` polishes all roots of many polynomials at once from
  approximations (the Aberth-Ehrlich method), with the same kind of
  acceptance test; :mod:`coleman.core.batch` rescues with it the points
  where the factors are not accepted, before eigenvalues.
* :func:`newton` does the same by Newton's method on each root, from starts
  already close (the speeds between solved ones on one rotor's grid,
  :mod:`coleman.core.polynomial`), with the same acceptance.
"""

from __future__ import annotations

import numpy as np

__all__ = ["companion_roots", "aberth", "newton", "factors_from_roots", "refine", "converge", "match_factors",
           "accepted", "converged", "separated", "max_real_part",
           "STEP_TOL", "SEPARATION_TOL"]

STEP_TOL = 1e-13
"""Largest accepted last Newton step of a factor, relative to its root scale."""

SEPARATION_TOL = 1e-10
"""Smallest accepted resultant of two factors, relative to ``(rho_f rho_g)**2`` (root separation ~1e-10)."""


def companion_roots(c: np.ndarray) -> np.ndarray:
    """Roots of polynomials by the eigenvalues of their companion matrices (LAPACK balances them).

    The one companion-matrix builder of the package: used for single rotors
    (:func:`coleman.core.polynomial.batched_roots`) and for batches
    (:mod:`coleman.core.batch_growth`).

    Parameters
    ----------
    c : ndarray, shape (..., d + 1), real or complex
        Coefficients, highest power first, nonzero leading coefficient.  A
        real array gives real companion matrices (faster).

    Returns
    -------
    ndarray, shape (..., d), complex
    """
    d = c.shape[-1] - 1
    if d <= 0:
        return np.zeros(c.shape[:-1] + (0,), dtype=complex)
    comp = np.zeros(c.shape[:-1] + (d, d), dtype=c.dtype)
    comp[..., 0, :] = -c[..., 1:] / c[..., :1]
    idx = np.arange(d - 1)
    comp[..., idx + 1, idx] = 1.0
    return np.linalg.eigvals(comp).astype(complex)


def aberth(c: np.ndarray, z: np.ndarray, iterations: int = 12, *, real: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """All roots of many polynomials polished together from approximations, by the Aberth-Ehrlich method.

    Each step moves every root ``z_j`` by ``N_j / (1 - N_j sum_{k != j} 1 / (z_j - z_k))`` with the Newton
    correction ``N_j = p(z_j) / p'(z_j)``: Newton's method on ``p(z) / prod_{k != j}(z - z_k)``, which keeps
    the approximations apart, so converged ones are ``d`` distinct roots, all the roots (cubic convergence
    to simple roots, linear to multiple ones).  A polynomial is accepted when its last step is below
    :data:`STEP_TOL` of every root's scale ``1 + |z_j|`` and no two roots are closer than
    :data:`SEPARATION_TOL` of it; the others (multiple or near-multiple roots, poor starts) are left to
    :func:`companion_roots` by the caller.  Iterations stop early once every polynomial has converged.

    Parameters
    ----------
    c : ndarray, shape (N, d + 1), complex or real
        Coefficients, highest power first, nonzero leading coefficient.
    z : ndarray, shape (N, d), complex
        Approximate roots, in any order (e.g. the roots at a nearby rotor speed).
    iterations : int
        Most steps taken.
    real : bool
        The coefficients are real: the converged roots are made exact conjugate pairs (and real
        roots exactly real), as :func:`companion_roots` gives them, by averaging each root with
        the conjugate of its partner; a polynomial whose roots do not pair up is not accepted.

    Returns
    -------
    roots : ndarray, shape (N, d), complex
    ok : ndarray of bool, shape (N,)
        Accepted polynomials.
    """
    return _polish(c, z, iterations, real, repel=True)


def _distinct(z: np.ndarray, ok: np.ndarray, real: bool) -> tuple[np.ndarray, np.ndarray]:
    """The acceptance of :func:`aberth` and :func:`newton` after their steps: converged rows ``ok`` keep
    only finite roots no two closer than :data:`SEPARATION_TOL` of their scale (then they are ``d``
    distinct roots, all the roots); with ``real``, roots paired with their conjugates and made exact pairs."""
    N, d = z.shape
    with np.errstate(all="ignore"):
        scale = 1.0 + np.abs(z)
        dist = np.abs(z[:, :, None] - z[:, None, :])
        dist[:, np.arange(d), np.arange(d)] = np.inf
        ok &= np.all(np.isfinite(z), axis=1) & np.all(np.min(dist, axis=2) > SEPARATION_TOL * scale, axis=1)
        if real:
            partner = np.argmin(np.abs(z[:, :, None] - np.conj(z)[:, None, :]), axis=2)
            ok &= np.all(np.take_along_axis(partner, partner, axis=1) == np.arange(d), axis=1)
            z = 0.5 * (z + np.conj(np.take_along_axis(z, partner, axis=1)))
    return z, ok


def newton(c: np.ndarray, z: np.ndarray, iterations: int = 12, *, real: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """All roots of many polynomials polished together from close approximations, each by Newton's method.

    The cheap sibling of :func:`aberth` (no ``d x d`` repulsion term, about a third of its work), for
    starts already near the roots (the roots at neighbouring speeds of a fine grid): each root moves by
    ``p(z_j) / p'(z_j)`` until every step of the polynomial is below :data:`STEP_TOL` of the root's scale
    ``1 + |z_j|``.  Two starts that fall to the same root, or a start between two close roots, fail the
    same acceptance as :func:`aberth` (distinct roots, conjugate pairs with ``real``): an accepted row is
    all the roots.

    Parameters
    ----------
    c : ndarray, shape (N, d + 1), complex or real
        Coefficients, highest power first, nonzero leading coefficient.
    z : ndarray, shape (N, d), complex
        Approximate roots, in any order.
    iterations : int
        Most steps taken.
    real : bool
        As for :func:`aberth`.

    Returns
    -------
    roots : ndarray, shape (N, d), complex
        In the order of ``z``.
    ok : ndarray of bool, shape (N,)
        Accepted polynomials.
    """
    return _polish(c, z, iterations, real, repel=False)


def _polish(c: np.ndarray, z: np.ndarray, iterations: int, real: bool, repel: bool) -> tuple[np.ndarray, np.ndarray]:
    """The steps of :func:`aberth` (``repel``) or :func:`newton` on every root of every row, each row
    dropped at its first step below :data:`STEP_TOL`, then :func:`_distinct`."""
    N, d = z.shape
    c = np.asarray(c)
    z = np.array(z, dtype=complex)
    ok = np.zeros(N, dtype=bool)
    if not d:
        return z, ~ok
    ct = (c[:, 1:] / c[:, :1]).T[:, :, None]  # (d, N, 1): each coefficient a column over the rows
    dct = ct[:-1] * np.arange(d - 1, 0, -1)[:, None, None]
    diag = np.arange(d)
    todo = np.arange(N)
    zt = z
    with np.errstate(all="ignore"):
        for _ in range(iterations):
            p = zt + ct[0]
            dp = np.full_like(zt, d)
            for k in range(1, d):
                dp *= zt
                dp += dct[k - 1]
                p *= zt
                p += ct[k]
            step = p / dp
            if repel:
                diff = zt[:, :, None] - zt[:, None, :]
                diff[:, diag, diag] = np.inf
                step = step / (1.0 - step * np.sum(1.0 / diff, axis=2))
            step[p == 0] = 0.0
            zt = zt - step
            z[todo] = zt
            done = np.all(np.abs(step) <= STEP_TOL * (1.0 + np.abs(zt)), axis=1)
            if done.any():
                ok[todo[done]] = True
                keep = ~done
                todo = todo[keep]
                if not todo.size:
                    break
                zt, ct, dct = zt[keep], ct[:, keep], dct[:, keep]
    return _distinct(z, ok, real)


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
        Monic coefficients (``a[0] == 1``), highest power first.
    u, v : ndarray, shape (F, M)
        Quadratic factors ``lambda**2 + u lambda + v``; overwritten.
    t : ndarray, shape (M,), or None
        Linear factor ``lambda + t`` (odd degree); overwritten.
    iterations : int
        Steps taken (>= 1).

    Returns
    -------
    du, dv : ndarray, shape (F, M)
        The last steps (the error estimates of :func:`accepted`).
    dt : ndarray, shape (M,), or None
        The last step of the linear factor.

    Notes
    -----
    With ``b_k = a_k - u b_{k-1} - v b_{k-2}`` (the quotient and remainder of
    the division by the quadratic) and ``c_k = b_k - u c_{k-1} - v c_{k-2}``
    (their derivatives), Newton's step on the remainder ``(b_{d-1}, b_d)``
    solves ``[c_{d-2} c_{d-3}; c_{d-1} c_{d-2}] [du, dv] = [b_{d-1}, b_d]``.
    """
    d = a.shape[0] - 1
    F = u.shape[0]
    du = dv = np.zeros_like(u)
    dt = None
    with np.errstate(all="ignore"):
        if F:
            bp, bq, cp, cq, c3, tmp = (np.empty_like(u) for _ in range(6))
            for _ in range(iterations):
                np.subtract(a[1], u, out=bp)      # b_1   (bp: b_{k-1}, bq: b_{k-2})
                bq.fill(1.0)                      # b_0
                np.subtract(bp, u, out=cp)        # c_1
                cq.fill(1.0)                      # c_0
                if d == 2:
                    c3.fill(0.0)
                elif d == 3:
                    c3.fill(1.0)
                elif d == 4:
                    c3[...] = cp
                for k in range(2, d + 1):
                    np.multiply(u, bp, out=tmp)
                    np.subtract(a[k], tmp, out=tmp)
                    np.multiply(v, bq, out=bq)
                    np.subtract(tmp, bq, out=bq)
                    bp, bq = bq, bp               # bp = b_k
                    if k <= d - 1:
                        np.multiply(u, cp, out=tmp)
                        np.subtract(bp, tmp, out=tmp)
                        np.multiply(v, cq, out=cq)
                        np.subtract(tmp, cq, out=cq)
                        cp, cq = cq, cp           # cp = c_k
                        if k == d - 3:
                            c3[...] = cp
                # now bp = b_d, bq = b_{d-1}, cp = c_{d-1}, cq = c_{d-2}, c3 = c_{d-3}
                det = cq * cq - c3 * cp
                du = (bq * cq - bp * c3) / det
                dv = (bp * cq - bq * cp) / det
                u += du
                v += dv
        if t is not None:
            for _ in range(iterations):
                x = -t
                p, dp = np.ones_like(x), np.zeros_like(x)
                for k in range(1, d + 1):
                    dp = dp * x + p
                    p = p * x + a[k]
                dt = p / dp
                t += dt
    return du, dv, dt


def match_factors(u: np.ndarray, v: np.ndarray, u_ref: np.ndarray, v_ref: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Reorder the factors ``(u, v)`` (shape ``(F, M)``) to follow ``(u_ref, v_ref)``, greedily by distance."""
    F, M = u.shape
    if F <= 1:
        return u, v
    D = np.abs(u[:, None, :] - u_ref[None, :, :]) + np.abs(v[:, None, :] - v_ref[None, :, :])  # (new, ref, M)
    D = np.where(np.isfinite(D), D, np.inf)
    pos = np.empty((F, M), dtype=np.intp)  # pos[ref] = new
    cols = np.arange(M)
    for _ in range(F):
        flat = np.argmin(D.reshape(F * F, M), axis=0)
        i, j = np.divmod(flat, F)
        pos[j, cols] = i
        D[i, :, cols] = np.inf
        D[:, j, cols] = np.inf
    return np.take_along_axis(u, pos, axis=0), np.take_along_axis(v, pos, axis=0)


def accepted(u: np.ndarray, v: np.ndarray, t: np.ndarray | None, du: np.ndarray, dv: np.ndarray,
             dt: np.ndarray | None) -> np.ndarray:
    """Per polynomial: the factors are converged and share no root (module notes), shape ``(M,)``.

    Converged (:func:`converged`): the last Newton steps are below :data:`STEP_TOL` times the
    factor's root scale ``rho_f = max(|u_f|, sqrt|v_f|)`` (``rho_f**2`` for
    ``v``).  No shared root (:func:`separated`): the resultant of every two quadratic factors,
    ``(v_f - v_g)**2 + (u_f - u_g)(u_f v_g - u_g v_f)`` (the product of the
    four root differences), exceeds :data:`SEPARATION_TOL` times
    ``(rho_f rho_g)**2``, and so does ``|Q_f(-t)| / rho_f**2`` for the linear
    factor.  Each factor then divides the polynomial (to the step) and the
    ``d`` roots are distinct, so they are all its roots.  NaN fails.

    Parameters
    ----------
    u, v : ndarray, shape (F, M)
        Quadratic factors ``lambda**2 + u lambda + v``.
    t : ndarray, shape (M,), or None
        Linear factor ``lambda + t``.
    du, dv : ndarray, shape (F, M)
        Last steps of :func:`refine`.
    dt : ndarray, shape (M,), or None
        Last step of the linear factor.
    """
    return converged(u, v, t, du, dv, dt) & separated(u, v, t)


def converged(u: np.ndarray, v: np.ndarray, t: np.ndarray | None, du: np.ndarray, dv: np.ndarray,
              dt: np.ndarray | None) -> np.ndarray:
    """Per polynomial: every factor's last step is below :data:`STEP_TOL` of its root scale, shape ``(M,)``.

    The first half of :func:`accepted` (see there); NaN fails.

    Parameters
    ----------
    u, v, t, du, dv, dt
        As for :func:`accepted`.
    """
    with np.errstate(all="ignore"):
        rho = np.maximum(np.abs(u), np.sqrt(np.abs(v)))
        ok = np.all((np.abs(du) <= STEP_TOL * rho) & (np.abs(dv) <= STEP_TOL * rho * rho), axis=0)
        if t is not None:
            ok &= np.abs(dt) <= STEP_TOL * np.maximum(np.abs(t), np.max(rho, axis=0) if u.shape[0] else 0.0)
        return ok


def separated(u: np.ndarray, v: np.ndarray, t: np.ndarray | None) -> np.ndarray:
    """Per polynomial: no two factors share a root (resultants not small), shape ``(M,)``.

    The second half of :func:`accepted` (see there); NaN fails.

    Parameters
    ----------
    u, v, t
        As for :func:`accepted`.
    """
    with np.errstate(all="ignore"):
        rho = np.maximum(np.abs(u), np.sqrt(np.abs(v)))
        ok = np.ones(u.shape[1], dtype=bool)
        F = u.shape[0]
        for f in range(F):
            for g in range(f + 1, F):
                res = (v[f] - v[g]) ** 2 + (u[f] - u[g]) * (u[f] * v[g] - u[g] * v[f])
                ok &= np.abs(res) > SEPARATION_TOL * (rho[f] * rho[g]) ** 2
        if t is not None:
            for f in range(F):
                ok &= np.abs(t * t - u[f] * t + v[f]) > SEPARATION_TOL * np.maximum(rho[f], np.abs(t)) ** 2
        return ok


def converge(a: np.ndarray, u: np.ndarray, v: np.ndarray, t: np.ndarray | None, iterations: int,
             first: int = 1) -> np.ndarray:
    """Bairstow steps (:func:`refine`) on each polynomial until it passes :func:`accepted`, in place.

    ``first`` steps on every polynomial, then each polynomial stops at the first step that passes
    :func:`converged` (at most ``iterations`` steps in all); the polynomials still stepping are gathered into smaller
    arrays as the others stop, so the work follows the unconverged ones.  The result
    is the test of :func:`accepted` on each polynomial's last step.

    Parameters
    ----------
    a : ndarray, shape (d + 1, M)
        Monic coefficients (``a[0] == 1``), highest power first.
    u, v : ndarray, shape (F, M)
        Quadratic factors; overwritten with the refined ones.
    t : ndarray, shape (M,), or None
        Linear factor (odd degree); overwritten.
    iterations : int
        Most steps per polynomial (>= ``first``).
    first : int
        Steps taken by every polynomial before the first test (>= 1; tests cost about a step's
        time, so ``first`` is the number of steps most polynomials need).

    Returns
    -------
    ndarray of bool, shape (M,)
        Accepted polynomials (:func:`accepted` on their last step).
    """
    idx = np.arange(u.shape[1])
    ok = np.zeros(idx.size, dtype=bool)
    aa, uu, vv, tt = a, u, v, t  # the polynomials still stepping (at first the caller's arrays, in place)
    for it in range(first - 1, iterations):
        conv = converged(uu, vv, tt, *refine(aa, uu, vv, tt, first if uu is u else 1))
        if uu is not u:  # write the gathered factors back
            u[:, idx], v[:, idx] = uu, vv
            if t is not None:
                t[idx] = tt
        ok[idx[conv]] = True
        keep = np.flatnonzero(~conv)
        if not keep.size or it == iterations - 1:
            break
        idx = idx[keep]
        aa, uu, vv = aa[:, keep], uu[:, keep], vv[:, keep]
        tt = None if t is None else tt[keep]
    if ok.all():
        return separated(u, v, t)
    ok[ok] = separated(u[:, ok], v[:, ok], None if t is None else t[ok])
    return ok


def max_real_part(u: np.ndarray, v: np.ndarray, t: np.ndarray | None) -> np.ndarray:
    """Largest real part of the roots of the factors, shape ``(M,)``.

    Parameters
    ----------
    u, v : ndarray, shape (F, M)
        Quadratic factors ``lambda**2 + u lambda + v``.
    t : ndarray, shape (M,), or None
        Linear factor ``lambda + t``.
    """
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
