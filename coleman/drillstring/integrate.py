"""Dormand-Prince 5(4) with a step size of its own for every run, vectorised over the runs (docs/drillstring.md).

The runs of a map are independent; they are integrated together so that one numpy operation advances
all of them, but each keeps its own time and step size: a run's step is accepted or rejected on its own
error estimate (the RMS over its first ``controlled`` rows of ``err / (atol + rtol max(|y|, |y_new|))``),
and the next step follows the usual controller ``h 0.9 err^(-1/5)``, limited to 0.2 .. 5 times the step.
Runs that have reached the end leave the working arrays, so the cost follows the runs still going.
Every run lands exactly on ``t_window`` (the start of the measuring window) and on ``t_end``; the gate
passed to the right-hand side is 1 for the steps that start at or after ``t_window``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ColemanError, ParameterError

__all__ = ["Integration", "integrate_runs", "MAX_STEPS"]

MAX_STEPS = 2_000_000
"""Most step attempts (over all runs together) before the integration is abandoned."""

_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = [np.zeros(0),
      [1 / 5],
      [3 / 40, 9 / 40],
      [44 / 45, -56 / 15, 32 / 9],
      [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
      [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
      [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]]
_A = [np.array(a, dtype=float) for a in _A]
_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0.0])
_E = _B - np.array([5179 / 57600, 0.0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])


@dataclass
class Integration:
    """The end states of an :func:`integrate_runs` call.

    Attributes
    ----------
    y : ndarray (states, runs)
        States at ``t_end``.
    steps, rejected : ndarray (runs,)
        Accepted and rejected steps of each run.
    max_radius : ndarray (runs,)
        Largest ``sqrt(y0^2 + y1^2)`` at the accepted steps inside the window.
    history : list of (ndarray, ndarray) or None
        With ``record``: per run the accepted times ``(n,)`` and states ``(states, n)``.
    """

    y: np.ndarray
    steps: np.ndarray
    rejected: np.ndarray
    max_radius: np.ndarray
    history: list | None = None


def integrate_runs(f, y0, P, t_window, t_end, *, rtol: float = 1e-7, atol: float = 1e-9, controlled: int | None = None,
                   h0=None, record: bool = False, max_steps: int = MAX_STEPS) -> Integration:
    """Integrate ``y' = f(t, y, P, gate)`` for every column of ``y0`` from 0 to ``t_end`` (module docstring).

    Parameters
    ----------
    f : callable
        ``f(t (runs,), Y (states, runs), P (params, runs), gate (runs,)) -> (states, runs)``.
    y0 : ndarray (states, runs)
    P : ndarray (params, runs)
    t_window, t_end : float or ndarray (runs,)
        Start of the measuring window and end, ``0 <= t_window <= t_end``.
    rtol, atol : float
        Local error tolerances, > 0.
    controlled : int, optional
        The first ``controlled`` rows enter the error norm (default all).
    h0 : float or ndarray, optional
        First step (default ``1e-2 min(1, t_end)``).
    record : bool
        Keep every accepted state (for time histories; memory grows with the steps).
    max_steps : int
        Bound on the step attempts of all runs together.

    Returns
    -------
    Integration
    """
    y = np.array(y0, dtype=float)
    if y.ndim != 2:
        raise ParameterError("y0", y.shape, "must be (states, runs)")
    n, N = y.shape
    for name, v in (("rtol", rtol), ("atol", atol)):
        if not (np.isfinite(v) and v > 0):
            raise ParameterError(name, v, "must be a finite number > 0")
    nc = n if controlled is None else int(controlled)
    P = np.asarray(P, dtype=float)
    tw = np.broadcast_to(np.asarray(t_window, dtype=float), (N,)).copy()
    te = np.broadcast_to(np.asarray(t_end, dtype=float), (N,)).copy()
    if np.any(tw < 0) or np.any(te < tw) or np.any(te <= 0):
        raise ParameterError("duration", float(te.min()), "must have 0 <= window start <= end, end > 0")
    h = np.broadcast_to(np.asarray(1e-2 * np.minimum(1.0, te) if h0 is None else h0, dtype=float), (N,)).copy()
    t = np.zeros(N)
    steps = np.zeros(N, dtype=np.int64)
    rejected = np.zeros(N, dtype=np.int64)
    rmax = np.zeros(N)
    hist = [([0.0], [y[:, i].copy()]) for i in range(N)] if record else None

    idx = np.arange(N)                    # runs still going
    Yw, Pw, tw_w, te_w, t_w, h_w = y.copy(), P.copy(), tw.copy(), te.copy(), t.copy(), h.copy()
    st_w, rj_w, rm_w = np.zeros(N, dtype=np.int64), np.zeros(N, dtype=np.int64), np.zeros(N)
    gate = (t_w >= tw_w).astype(float)
    k1 = f(t_w, Yw, Pw, gate)
    attempts = 0
    while idx.size:
        m = idx.size
        attempts += m
        if attempts > max_steps:
            raise ColemanError(f"the integration needed more than {max_steps} steps (all runs together): "
                               "loosen rtol/atol or shorten the run")
        # land exactly on the window start and on the end
        before = t_w < tw_w
        target = np.where(before, tw_w, te_w)
        limit = target - t_w
        hs = np.minimum(h_w, limit)
        gate = 1.0 - before
        Kw = np.empty((7, n, m))
        Kw[0] = k1
        flat = Kw.reshape(7, n * m)
        for i in range(1, 7):
            yi = Yw + (_A[i] @ flat[:i]).reshape(n, m) * hs
            Kw[i] = f(t_w + _C[i] * hs, yi, Pw, gate)
        ynew = yi                           # stage 7 is evaluated at the 5th-order solution (FSAL)
        err = (_E @ flat).reshape(n, m)[:nc] * hs
        scale = atol + rtol * np.maximum(np.abs(Yw[:nc]), np.abs(ynew[:nc]))
        en = np.sqrt(np.mean((err / scale) ** 2, axis=0))
        if not np.all(np.isfinite(en)):     # a non-finite state or error: no step size would help
            raise ColemanError("the integration produced a non-finite state (check the parameters)")
        ok = en <= 1.0
        fac = np.minimum(0.9 * np.maximum(en, 1e-10) ** -0.2, np.where(ok, 5.0, 1.0))
        fac = np.maximum(fac, 0.2)
        # accept
        landed = hs >= limit
        t_w = np.where(ok, np.where(landed, target, t_w + hs), t_w)
        Yw = np.where(ok, ynew, Yw)
        k1 = np.where(ok, Kw[6], k1)
        entered = ok & before & landed
        if entered.any():                   # the gate opens: the first stage needs the window integrands
            k1[:, entered] = f(t_w[entered], Yw[:, entered], Pw[:, entered], np.ones(int(entered.sum())))
        h_w = np.where(ok & landed, np.maximum(h_w, hs * fac), hs * fac)
        st_w += ok
        rj_w += ~ok
        rm_w = np.maximum(rm_w, (ok & ~before) * np.sqrt(Yw[0] * Yw[0] + Yw[1] * Yw[1]))
        if record:
            for i in np.flatnonzero(ok):
                hist[idx[i]][0].append(float(t_w[i]))
                hist[idx[i]][1].append(Yw[:, i].copy())
        done = ok & (t_w >= te_w)
        if done.any():
            j = idx[done]
            y[:, j], steps[j], rejected[j], rmax[j] = Yw[:, done], st_w[done], rj_w[done], rm_w[done]
            keep = ~done
            idx = idx[keep]
            Yw, Pw, tw_w, te_w, t_w, h_w, k1 = (Yw[:, keep], Pw[:, keep], tw_w[keep], te_w[keep], t_w[keep],
                                                h_w[keep], k1[:, keep])
            st_w, rj_w, rm_w = st_w[keep], rj_w[keep], rm_w[keep]
    history = None
    if record:
        history = [(np.array(ts), np.array(ys).T) for ts, ys in hist]
    return Integration(y, steps, rejected, rmax, history)
