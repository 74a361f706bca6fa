"""Largest growth rates of a :class:`~coleman.core.rotor_batch.RotorBatch` at many speeds, vectorised.

The root finding behind :func:`coleman.core.batch.stability` for the
constant-coefficient rotors (the two methods of :data:`METHODS` are described
in :mod:`coleman.core.batch`): quadratic factors of the real polynomial in
``lambda = i w`` (:func:`coleman.core.batch_polynomials.tables`) tracked along
each rotor's sorted speeds by Bairstow's method
(:mod:`coleman.core.polyroots`), with companion eigenvalues
(:func:`coleman.core.polyroots.companion_roots`) at the first speed; where a
factorisation is not accepted, the Aberth-Ehrlich method
(:func:`coleman.core.polyroots.aberth`) from the predicted factors' roots,
and companion eigenvalues where that is not accepted either (fewer than
0.1 % of the points in ``benchmarks/bench_batch.py``); or companion
eigenvalues at every point.  Theory: ``docs/theory.md``, "The characteristic determinant (eq. 31)"
and "Frames and sign conventions".
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import FloquetRequired, ParameterError
from .engine import resolve_engine
from .batch_polynomials import FLOQUET, coefficients, groups, horner, parameters, paths, tables
from .polynomial import batched_roots, deflate
from .polyroots import (SEPARATION_TOL, STEP_TOL, aberth, companion_roots, converge, factors_from_roots,
                        match_factors, max_real_part)
from .rotor_batch import RotorBatch

__all__ = ["METHODS", "CHUNK_POINTS", "COMPILED_POINTS", "growth_rates", "eig_points"]

COMPILED_POINTS = 1_000_000
"""Points of one call from which ``engine="auto"`` runs the compiled march: numba's start-up, about 0.8 s a
process, is then repaid (:mod:`coleman.core.engine`).  The choice depends on the call alone, never on what
the process ran before, so that a sweep gives the same bits serially and on any executor."""

CHUNK_POINTS = 16_384
"""Rotor-speed points evaluated together (bounds the temporaries to a few tens of MB)."""

METHODS = ("bairstow", "eigvals")
"""Root-finding methods of :func:`growth_rates` and :func:`coleman.core.batch.stability` (see the notes there)."""

TABLE_ROTORS = 4096  # rotors per omega_tables call and per march (and per verdict call)
_LANES = 4096  # tracked polynomials per vectorised step
_MIN_LANES = 256  # below this, rotors' speed grids are split into blocks (each block starts by eigenvalues)
_FIRST = 4  # Bairstow steps from the predicted factors before the first test (the last one is the error estimate)
_ITERATIONS = 8  # most Bairstow steps (the points not converged after _FIRST go on alone, up to this many)


def growth_rates(batch: RotorBatch, omega: np.ndarray, *, method: str = "bairstow",
                 chunk_points: int = CHUNK_POINTS, counts: dict | None = None, engine: str | None = None) -> np.ndarray:
    """Largest growth rate at every rotor and speed, constant-coefficient rotors only.

    Parameters
    ----------
    batch : RotorBatch
        Rotors with no Floquet case (see :attr:`~coleman.core.rotor_batch.RotorBatch.floquet`).
    omega : ndarray, shape (R, S)
        Speeds, in units of ``w_r``, per rotor.
    method : {"bairstow", "eigvals"}
        ``"bairstow"`` (default): quadratic factors of the real polynomial in
        ``lambda = i w`` tracked along each rotor's sorted speeds and accepted
        only when converged to distinct roots (:func:`coleman.core.polyroots.accepted`);
        points that fail are solved by eigenvalues.  ``"eigvals"``: companion eigenvalues at every point,
        the single-rotor arithmetic.
    chunk_points : int
        Points per companion-eigenvalue call (``"eigvals"``).
    counts : dict, optional
        Adds to ``counts["eigenvalues"]`` the points solved by companion
        eigenvalues (the first speed of each march, the fallbacks, or every
        point with ``"eigvals"``) and to ``counts["aberth"]`` those rescued
        by :func:`coleman.core.polyroots.aberth` after Bairstow's method
        failed; the other points are Bairstow's.
    engine : {"auto", "numba", "numpy"}, optional
        Who runs the Bairstow march (:func:`coleman.core.engine.resolve_engine`; ``None`` reads
        ``COLEMAN_ROOTS_ENGINE``, unset: ``"auto"``, numba when installed, the ``fast`` extra, for at least
        :data:`COMPILED_POINTS` points in the call).  Both take the same steps with the
        same tests (:mod:`coleman.core._batch_kernel`); numpy is the reference.

    Returns
    -------
    ndarray, shape (R, S)
        ``max(-Im w)`` per ``w_r``.
    """
    if method not in METHODS:
        raise ParameterError("method", method, f"must be one of {METHODS}")
    R, S = omega.shape
    out = np.empty((R, S))
    counts = {} if counts is None else counts
    for key in ("eigenvalues", "aberth"):
        counts.setdefault(key, 0)
    if R == 0 or S == 0:
        return out
    if np.any(paths(batch) == FLOQUET):
        raise FloquetRequired("growth_rates handles constant-coefficient rotors only")
    worth_it = R * S >= COMPILED_POINTS
    march = _march_compiled if resolve_engine(engine, "COLEMAN_ROOTS_ENGINE", worth_it=worth_it) == "numba" else _march
    real = ~batch.damped
    params = parameters(batch)
    tracked: dict = {}  # polynomials of equal shape are marched together, whatever their case
    for pth, sk, k, rows in groups(batch):
        if method == "bairstow":
            for a in range(0, rows.size, TABLE_ROTORS):
                r = rows[a:a + TABLE_ROTORS]
                T, q, even = tables(pth, sk, k, {n: v[r] for n, v in params.items()})
                key = (T.shape[1:], even, None if q is None else q.shape[1:])
                tracked.setdefault(key, []).append((r, T, q))
            continue
        for rl in (False, True):  # damped and undamped apart: each solved as a single rotor would be
            sub = rows[real[rows] == rl]
            if sub.size:
                _fill(out, omega, sub, pth, sk, k, params, chunk_points)
                counts["eigenvalues"] += sub.size * S
    for (_, even, _), parts in tracked.items():
        rows = np.concatenate([p[0] for p in parts])
        T = np.concatenate([p[1] for p in parts])
        q = None if parts[0][2] is None else np.concatenate([p[2] for p in parts])
        for a in range(0, rows.size, TABLE_ROTORS):
            sl = slice(a, a + TABLE_ROTORS)
            _track_rows(out, omega, rows[sl], T[sl], None if q is None else q[sl], even, counts, march)
    return out


def eig_points(a: np.ndarray, q: np.ndarray | None):
    """Growth rates and factors of the columns of ``a`` by companion eigenvalues.

    Parameters
    ----------
    a : ndarray, shape (d + 1, M)
        Monic real polynomials in ``lambda``, column-wise (:mod:`coleman.core.polyroots`).
    q : ndarray, shape (d / 2 + 1, M), or None
        On an isotropic pylon, eq. 32's complex coefficients (``a = q conj(q)``):
        its roots are found instead, and each paired with its conjugate.

    Returns
    -------
    g : ndarray, shape (M,)
        Largest real part of the roots.
    u, v, t
        Their factors (:func:`coleman.core.polyroots.factors_from_roots`).
    """
    if q is None:
        r = companion_roots(a.T)
        u, v, t = factors_from_roots(r)
        return np.max(r.real, axis=1) if r.shape[1] else np.full(a.shape[1], -np.inf), u, v, t
    rho = companion_roots(q.T)  # roots of q in lambda; the product's factors pair each with its conjugate
    return np.max(rho.real, axis=1), (-2.0 * rho.real).T.copy(), (rho.real**2 + rho.imag**2).T.copy(), None


def _track_rows(out, omega, rows, T, q, even, counts: dict, march) -> None:
    """Growth rates of ``rows`` (tables ``T``, ``q`` of :func:`~coleman.core.batch_polynomials.tables`), tracked
    Bairstow factors marched by ``march`` (:func:`_march` or :func:`_march_compiled`)."""
    S = omega.shape[1]
    nr = rows.size
    order = np.argsort(omega[rows], axis=1, kind="stable")
    oms = np.take_along_axis(omega[rows], order, axis=1)
    # few rotors with many speeds: split each rotor's speeds into blocks marched side by side
    B = 1 if nr >= _MIN_LANES else int(min(math.ceil(_MIN_LANES / nr), max(1, S // 64)))
    L = math.ceil(S / B)
    padded = np.concatenate([oms, np.repeat(oms[:, -1:], B * L - S, axis=1)], axis=1) if B * L > S else oms
    lane_om = padded.reshape(nr * B, L)
    lane_rotor = np.repeat(np.arange(nr), B)
    g = np.empty((nr * B, L))
    for a in range(0, nr * B, _LANES):
        sl = slice(a, a + _LANES)
        lr = lane_rotor[sl]
        TL = np.ascontiguousarray(T[lr].transpose(2, 1, 0))
        QL = None if q is None else np.ascontiguousarray(q[lr].transpose(2, 1, 0))
        g[sl] = march(TL, QL, lane_om[sl], even, counts)
    g = g.reshape(nr, B * L)[:, :S]
    res = np.empty((nr, S))
    np.put_along_axis(res, order, g, axis=1)
    out[rows] = res


def _extrapolate(hist: list, xs: list, x: np.ndarray):
    """Lagrange extrapolation of the factor history (``hist[i]``: factors at speeds ``xs[i]``) to ``x``."""
    n = len(hist)
    if n == 1:
        return hist[0]
    nodes = xs[-min(n, 3):]
    w = []
    for i, xi in enumerate(nodes):
        li = None
        for m, xm in enumerate(nodes):
            if m != i:
                li = (x - xm) / (xi - xm) if li is None else li * (x - xm) / (xi - xm)
        w.append(li)
    bad = ~np.isfinite(w[0])  # repeated speeds (padded lanes): the last factors
    for wi in w[1:]:
        bad |= ~np.isfinite(wi)
    if bad.any():
        w = [np.where(bad, float(i == len(nodes) - 1), wi) for i, wi in enumerate(w)]
    hist = hist[-len(nodes):]
    u = sum(wi * h[0] for wi, h in zip(w, hist))
    v = sum(wi * h[1] for wi, h in zip(w, hist))
    t = None if hist[0][2] is None else sum(wi * h[2] for wi, h in zip(w, hist))
    return u, v, t


def _factor_roots(u: np.ndarray, v: np.ndarray, t: np.ndarray | None) -> np.ndarray:
    """Roots ``(M, d)`` of the factors ``lambda**2 + u lambda + v`` (shape ``(F, M)``) and ``lambda + t``."""
    sq = np.sqrt((u * u - 4.0 * v).astype(complex))
    r = [0.5 * (-u + sq), 0.5 * (-u - sq)] + ([] if t is None else [-t[None, :].astype(complex)])
    return np.concatenate(r, axis=0).T


_SPREAD = 1e-3  # how far the Aberth starts are moved apart, relative to each root's scale


def start_offsets(d: int) -> np.ndarray:
    """``_SPREAD e^{2 pi i (j + 0.3) / d}``, ``j < d``: the moves of :func:`_aberth_starts` (also the kernel's)."""
    return _SPREAD * np.exp(2j * np.pi * (np.arange(d) + 0.3) / d)


def _aberth_starts(u: np.ndarray, v: np.ndarray, t: np.ndarray | None) -> np.ndarray:
    """Aberth's starts from predicted factors: their roots (:func:`_factor_roots`), root ``j`` moved by
    ``(1 + |z_j|)`` times :func:`start_offsets` ``[j]``, a direction of its own off both axes.

    The roots of the factors alone keep symmetries that Aberth's steps keep too, so the steps could never
    reach the roots: an undamped rotor's predicted roots lie on the imaginary axis (``lambda = i w``), and
    from there the steps never leave it for the quartet ``+-a +- ib`` inside an unstable range; an
    isotropic pylon's are double at ``omega = 0`` (eq. 32 and its conjugate coincide), and coincident
    starts never part.
    """
    z = _factor_roots(u, v, t)
    return z + (1.0 + np.abs(z)) * start_offsets(z.shape[1])


def _march(TL: np.ndarray, QL: np.ndarray | None, om: np.ndarray, even: bool, counts: dict) -> np.ndarray:
    """Growth rates along the speeds ``om`` (shape ``(M, L)``, increasing along each lane); ``counts`` as for
    :func:`growth_rates`."""
    M, L = om.shape
    g = np.empty((M, L))
    hist, xs = [], []
    with np.errstate(all="ignore"):
        for j in range(L):
            x = om[:, j]
            a = horner(TL, x * x if even else x)
            a /= a[0]
            qa = None if QL is None else horner(QL, (x * x if even else x).astype(complex))
            if j == 0:
                g[:, 0], u, v, t = eig_points(a, qa)
                counts["eigenvalues"] += M
            else:
                u_p, v_p, t_p = _extrapolate(hist, xs, x)
                u, v = u_p.copy(), v_p.copy()
                t = None if t_p is None else t_p.copy()
                bad = np.flatnonzero(~converge(a, u, v, t, _ITERATIONS, _FIRST))
                if bad.size:  # Aberth-Ehrlich from the predicted factors' roots
                    z, ok = aberth(a[:, bad].T, _aberth_starts(u_p[:, bad], v_p[:, bad],
                                                               None if t_p is None else t_p[bad]), real=True)
                    if ok.any():
                        good = bad[ok]
                        ug, vg, tg = factors_from_roots(z[ok])
                        u[:, good], v[:, good] = match_factors(ug, vg, u_p[:, good], v_p[:, good])
                        if t is not None:
                            t[good] = tg
                    counts["aberth"] += int(ok.sum())
                    bad = bad[~ok]
                gj = max_real_part(u, v, t)
                if bad.size:
                    counts["eigenvalues"] += bad.size
                    gb, ub, vb, tb = eig_points(a[:, bad], None if qa is None else qa[:, bad])
                    ub, vb = match_factors(ub, vb, u_p[:, bad], v_p[:, bad])
                    gj[bad], u[:, bad], v[:, bad] = gb, ub, vb
                    if t is not None:
                        t[bad] = tb
                g[:, j] = gj
            hist.append((u, v, t))
            xs.append(x)
            if len(hist) > 3:
                hist.pop(0)
                xs.pop(0)
    return g


def _march_compiled(TL: np.ndarray, QL: np.ndarray | None, om: np.ndarray, even: bool, counts: dict) -> np.ndarray:
    """:func:`_march` with each speed's root finding in compiled code (:mod:`coleman.core._batch_kernel`): the
    first speed by Aberth's method from a circle, the others by Bairstow's and Aberth's as in :func:`_march`;
    the points where those fail are solved by companion eigenvalues here."""
    from ._batch_kernel import ABERTH, EIGENVALUES, march_first, march_step

    M, L = om.shape
    d = TL.shape[1] - 1
    F, odd = d // 2, bool(d % 2)
    g = np.empty((M, L))
    xs, Th = np.zeros((3, M)), np.zeros((3, M))
    Uh, Vh = np.zeros((3, F, M)), np.zeros((3, F, M))
    u, v, t = np.empty((F, M)), np.empty((F, M)), np.zeros(M)
    status = np.empty(M, dtype=np.int64)
    offsets = start_offsets(d)
    nh = 0
    with np.errstate(all="ignore"):
        for j in range(L):
            x = np.ascontiguousarray(om[:, j])
            y = x * x if even else x
            if j == 0:
                march_first(TL, np.zeros((0, 0, 0), dtype=complex) if QL is None else QL, y, STEP_TOL,
                            SEPARATION_TOL, u, v, t, g[:, 0], status)
            else:  # the convergence test after every step (cheap here; numpy tests from step _FIRST on)
                march_step(TL, x, y, xs, Uh, Vh, Th, nh, odd, 1, _ITERATIONS, STEP_TOL, SEPARATION_TOL, offsets,
                           u, v, t, g[:, j], status)
            counts["aberth"] += int(np.count_nonzero(status == ABERTH))
            bad = np.flatnonzero(status == EIGENVALUES)
            if bad.size:
                counts["eigenvalues"] += bad.size
                a = horner(TL[:, :, bad], y[bad])
                gb, ub, vb, tb = eig_points(a / a[0], None if QL is None else horner(QL[:, :, bad],
                                                                                      y[bad].astype(complex)))
                g[bad, j] = gb
                u[:, bad], v[:, bad] = (ub, vb) if j == 0 else match_factors(ub, vb, u[:, bad], v[:, bad])
                if odd:
                    t[bad] = tb
            if nh == 3:
                xs[:2], Uh[:2], Vh[:2], Th[:2] = xs[1:].copy(), Uh[1:].copy(), Vh[1:].copy(), Th[1:].copy()
                nh = 2
            xs[nh], Uh[nh], Vh[nh], Th[nh] = x, u, v, t
            nh += 1
    return g


def _fill(out, omega, rows, path, skind, k, params, chunk_points) -> None:
    """Growth rates of ``rows`` (one group of :func:`~coleman.core.batch_polynomials.groups`) by companion
    eigenvalues at every point (:func:`coleman.core.polynomial.batched_roots`)."""
    S = omega.shape[1]
    flat_r = np.repeat(rows, S)
    flat_s = np.tile(np.arange(S), rows.size)
    step = max(1, int(chunk_points))
    for a in range(0, flat_r.size, step):
        r, s = flat_r[a:a + step], flat_s[a:a + step]
        c = deflate(coefficients(path, skind, omega[r, s], {n: v[r] for n, v in params.items()}), k)
        if c.shape[-1] > 1:
            out[r, s] = np.max(-batched_roots(c).imag, axis=-1)
        else:
            out[r, s] = -np.inf
