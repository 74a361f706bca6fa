"""The numba-compiled drillstring integrator: the optional fast path of :func:`~coleman.drillstring.simulate_batch`.

The same equations as :mod:`coleman.drillstring.rhs` (docs/drillstring.md, eqs. B3-B11), written for one
run with scalars, and the same Dormand-Prince 5(4) as :func:`~coleman.drillstring.integrate.integrate_runs`
(the same tableau, error norm over the first ``controlled`` rows, controller ``h 0.9 err^(-1/5)`` limited to
0.2 .. 5, landing exactly on the window start and on the end, the gate of the window integrals, FSAL), run
by run in a compiled loop.  The numpy path stays the reference; ``tests/drillstring/test_kernel.py`` checks
that the two agree.

This module imports numba at its top; it is imported only on first use (``coleman.drillstring.simulation``),
never by ``import coleman``.  Functions are compiled with ``cache=True`` (numba keeps the machine code in
``__pycache__`` or, for a read-only installation, in its user-wide cache).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .model import PARAMETERS

__all__ = ["integrate_kernel"]

_P = {name: i for i, name in enumerate(PARAMETERS)}
(ETA, EPS, ZS, K0, NU, CW, PE, XI, Z2, MUS, MUC, RS, RC, SEPS, J, KT, CT, MUA, KA, CA, V, RT, RA) = (
    _P[n] for n in PARAMETERS)

_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.zeros((7, 7))
for _i, _row in enumerate([[1 / 5],
                           [3 / 40, 9 / 40],
                           [44 / 45, -56 / 15, 32 / 9],
                           [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
                           [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
                           [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]], start=1):
    _A[_i, :len(_row)] = _row
_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0.0])
_E = _B - np.array([5179 / 57600, 0.0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])


@njit(cache=True)
def _rhs(tau, y, p, gate, out):  # pragma: no cover - compiled
    """``dy/d tau`` of one run into ``out`` (the scalar form of :func:`coleman.drillstring.rhs.rhs`)."""
    eta, eps, zs = p[ETA], p[EPS], p[ZS]
    y1, y2, u1, u2 = y[0], y[1], y[2], y[3]
    psi, dpsi, w, dw = y[4], y[5], y[6], y[7]
    rt, ra = p[RT], p[RA]
    rigid = rt != 0.0 and ra != 0.0
    if rigid:
        phi, dphi, dz = eta * tau, eta, p[V]
    else:
        phi = eta * tau + psi
        dphi = eta + dpsi
        dz = p[V] + dw
    s, c = math.sin(phi), math.cos(phi)
    d = max(math.sqrt(y1 * y1 + y2 * y2), 1e-300)
    inv = 1.0 / d
    cross = y1 * u2 - y2 * u1
    dd = (y1 * u1 + y2 * u2) * inv
    thd = cross * inv * inv
    dz2 = dz * dz
    slip2 = dz2 + p[SEPS] ** 2
    # stabilizers (B3, B5)
    ns = max(d - zs, 0.0)
    sts = zs * thd + p[RS] * dphi
    gs = p[MUS] * ns / math.sqrt(sts * sts + slip2)
    # the wall (B4)
    pw = max(d - 1.0, 0.0)
    nw = max(p[NU] * pw + p[CW] * dd * min(pw / p[PE], 1.0), 0.0)
    stw = cross * inv + p[RC] * dphi
    gw = p[MUC] * nw / math.sqrt(stw * stw + slip2)
    # generalised forces (B6)
    speed = math.sqrt(u1 * u1 + u2 * u2)
    damp = p[Z2] + p[XI] * speed
    gss, gws = gs * sts, gw * stw
    ft = -(gss * zs * inv + gws) * inv
    nr = (ns + nw) * inv + p[K0]
    q1 = -damp * u1 - nr * y1 - ft * y2
    q2 = -damp * u2 - nr * y2 + ft * y1
    fric_t = -(gss * p[RS] + gws * p[RC])
    gsum = gs + gw
    lat = c * q2 - s * q1
    dphi2 = dphi * dphi
    friction = gss * sts + gws * stw + gsum * dz2
    if rigid:
        a1 = q1 + eps * dphi2 * c
        a2 = q2 + eps * dphi2 * s
        ddphi = 0.0
        ddz = 0.0
        p_in = eta * (eps * lat - fric_t) + dz * gsum * dz
        d_pipe = 0.0
        out[4] = 0.0
        out[6] = 0.0
    else:
        fric_a = -gsum * dz
        drive_t = -p[KT] * psi - p[CT] * dpsi
        drive_a = -p[KA] * w - p[CA] * dw
        ddphi = (1.0 - rt) * (drive_t + fric_t - eps * lat) / (p[J] - eps * eps)
        a1 = q1 + eps * (ddphi * s + dphi2 * c)
        a2 = q2 - eps * (ddphi * c - dphi2 * s)
        ddz = (1.0 - ra) * (drive_a + fric_a) / p[MUA]
        p_in = (eta * (rt * (eps * lat - fric_t - drive_t) + drive_t)
                + p[V] * (drive_a - ra * (fric_a + drive_a)))
        d_pipe = p[CT] * dpsi * dpsi + p[CA] * dw * dw
        out[4] = dpsi
        out[6] = dw
    out[0], out[1], out[2], out[3] = u1, u2, a1, a2
    out[5], out[7] = ddphi, ddz
    out[8] = p_in
    out[9] = damp * speed * speed
    out[10] = (nw - p[NU] * pw) * dd
    out[11] = friction
    out[12] = d_pipe
    wall = 1.0 if pw > 0.0 else 0.0
    a11 = a1 * a1
    out[13] = gate * a11
    out[14] = gate * (a11 + a2 * a2)
    out[15] = gate * (ns + nw)
    out[16] = gate * wall
    out[17] = gate * (1.0 if ns > 0.0 else 0.0)
    wt = wall * thd
    out[18] = gate * wt
    out[19] = gate * (wt * thd)
    out[20] = gate * (wall * abs(stw))


@njit(cache=True)
def _run(y, p, tw, te, h, rtol, atol, nc, budget, A, C, E, K, yi, ynew):  # pragma: no cover - compiled
    """One run of the adaptive Dormand-Prince loop; ``y`` is advanced in place.

    Returns ``(steps, rejected, max_radius, attempts, status)``; status 0: done, 1: the budget of step
    attempts is spent, 2: a non-finite error estimate.
    """
    n = y.size
    t = 0.0
    steps = 0
    rejected = 0
    rmax = 0.0
    attempts = 0
    gate = 1.0 if t >= tw else 0.0
    _rhs(t, y, p, gate, K[0])
    while True:
        attempts += 1
        if attempts > budget:
            return steps, rejected, rmax, attempts, 1
        before = t < tw
        target = tw if before else te
        limit = target - t
        hs = min(h, limit)
        gate = 0.0 if before else 1.0
        for i in range(1, 7):
            for r in range(n):
                acc = 0.0
                for jj in range(i):
                    acc += A[i, jj] * K[jj, r]
                yi[r] = y[r] + acc * hs
            _rhs(t + C[i] * hs, yi, p, gate, K[i])
        ssum = 0.0
        for r in range(nc):
            e = 0.0
            for jj in range(7):
                e += E[jj] * K[jj, r]
            e *= hs
            sc = atol + rtol * max(abs(y[r]), abs(yi[r]))
            q = e / sc
            ssum += q * q
        en = math.sqrt(ssum / nc)
        if not math.isfinite(en):
            return steps, rejected, rmax, attempts, 2
        ok = en <= 1.0
        fac = min(0.9 * max(en, 1e-10) ** -0.2, 5.0 if ok else 1.0)
        fac = max(fac, 0.2)
        landed = hs >= limit
        if ok:
            t = target if landed else t + hs
            for r in range(n):
                y[r] = yi[r]
                K[0, r] = K[6, r]
            if before and landed:           # the gate opens: the first stage needs the window integrands
                _rhs(t, y, p, 1.0, K[0])
            h = max(h, hs * fac) if landed else hs * fac
            steps += 1
            if not before:
                rmax = max(rmax, math.sqrt(y[0] * y[0] + y[1] * y[1]))
            if t >= te:
                return steps, rejected, rmax, attempts, 0
        else:
            h = hs * fac
            rejected += 1


@njit(cache=True)
def _runs(Y, P, tw, te, h0, rtol, atol, nc, max_steps, A, C, E):  # pragma: no cover - compiled
    n, N = Y.shape
    steps = np.zeros(N, dtype=np.int64)
    rejected = np.zeros(N, dtype=np.int64)
    rmax = np.zeros(N)
    K = np.empty((7, n))
    yi = np.empty(n)
    ynew = np.empty(n)
    y = np.empty(n)
    p = np.empty(P.shape[0])
    used = 0
    for k in range(N):
        for r in range(n):
            y[r] = Y[r, k]
        for r in range(P.shape[0]):
            p[r] = P[r, k]
        s, rj, rm, att, status = _run(y, p, tw[k], te[k], h0[k], rtol, atol, nc, max_steps - used, A, C, E, K, yi,
                                      ynew)
        used += att
        if status != 0:
            return steps, rejected, rmax, status
        for r in range(n):
            Y[r, k] = y[r]
        steps[k], rejected[k], rmax[k] = s, rj, rm
    return steps, rejected, rmax, 0


def integrate_kernel(y0, P, t_window, t_end, *, rtol, atol, controlled, h0, max_steps):
    """The compiled counterpart of :func:`~coleman.drillstring.integrate.integrate_runs` with ``f = rhs``.

    Parameters
    ----------
    y0 : ndarray (states, runs)
    P : ndarray (params, runs)
    t_window, t_end : float or ndarray (runs,)
    rtol, atol : float
    controlled : int
    h0 : float or ndarray (runs,)
    max_steps : int

    Returns
    -------
    y, steps, rejected, max_radius, status : ndarray, ndarray, ndarray, ndarray, int
        ``status`` 0: done; 1: more than ``max_steps`` attempts; 2: a non-finite state.
    """
    Y = np.array(y0, dtype=float, order="C")
    N = Y.shape[1]
    P = np.ascontiguousarray(P, dtype=float)
    tw = np.broadcast_to(np.asarray(t_window, dtype=float), (N,)).copy()
    te = np.broadcast_to(np.asarray(t_end, dtype=float), (N,)).copy()
    h = np.broadcast_to(np.asarray(h0, dtype=float), (N,)).copy()
    steps, rejected, rmax, status = _runs(Y, P, tw, te, h, float(rtol), float(atol), int(controlled), int(max_steps),
                                          _A, _C, _E)
    return Y, steps, rejected, rmax, int(status)
