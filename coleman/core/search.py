"""One-dimensional searches on a growth function of rotor speed, shared by every range finder.

An unstable range is found in three steps, whatever produces the growth
(the characteristic polynomial's roots, a batch of rotors, Floquet exponents):

1. **bracketing** on a speed grid: :func:`runs` gives the runs of grid speeds
   whose verdict is "not stable";
2. **refining the ends**: exactly, by Brent's method on a scalar function that
   changes sign at the end (:func:`crossing`), or, for sliders and sampling,
   by a vectorised bisection of the verdict to a width ``xtol``
   (:func:`bisect_brackets`);
3. **the largest growth** in a range: exactly, by bounded Brent maximisation
   of the best sampled peaks (:func:`polish_maximum`), or, fast, by a
   vectorised golden-section or sampled search around the best grid speed
   (:func:`bracket_maximum`).

The least damping that stabilises a rotor is the same kind of search, on the
largest growth over speed as a function of the damping (:func:`least_zero`).

The callers are :mod:`coleman.core.ranges` (``stability`` and its fast mode),
:mod:`coleman.uncertainty.probability` (Monte Carlo) and
:mod:`coleman.floquet.sweep`.  See ``docs/theory.md`` for the verdict.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

__all__ = ["runs", "crossing", "bisect_brackets", "polish_maximum", "bracket_maximum", "least_zero", "local_maxima"]

_GOLD = (math.sqrt(5.0) - 1.0) / 2.0


def runs(flag) -> list[tuple[int, int]]:
    """Index runs ``(i, j)`` (inclusive) where ``flag`` is true, in order.

    Examples
    --------
    >>> runs([False, True, True, False, True])
    [(1, 2), (4, 4)]
    """
    f = np.asarray(flag, dtype=bool)
    idx = np.flatnonzero(np.diff(np.r_[0, f.astype(int), 0]))
    return [(int(a), int(b) - 1) for a, b in zip(idx[::2], idx[1::2])]


def crossing(f: Callable[[float], float], lo: float, hi: float, *, xtol: float = 1e-15,
             rtol: float = 4 * np.finfo(float).eps) -> float:
    """The root of a scalar ``f`` that changes sign in ``[lo, hi]`` (Brent's method, to rounding by default).

    Parameters
    ----------
    f : callable
        Scalar function of speed with ``f(lo)`` and ``f(hi)`` of opposite signs.
    lo, hi : float
        The bracket.
    xtol, rtol : float
        Brent's absolute and relative tolerances.
    """
    from scipy.optimize import brentq  # scipy is loaded on first use, not at import

    return float(brentq(f, lo, hi, xtol=xtol, rtol=rtol, maxiter=200))


def bisect_brackets(unstable: Callable[[np.ndarray], np.ndarray], stable_end, unstable_end, *, samples: int = 1,
                    xtol: float = 0.0, rtol: float = 0.0, maxiter: int = 200) -> tuple[np.ndarray, np.ndarray]:
    """Shrink every bracket ``(stable_end[i], unstable_end[i])`` of a verdict change, all brackets per call.

    Each round evaluates ``samples`` equally spaced interior speeds of every
    bracket in one call of ``unstable`` and keeps the pair around the first
    unstable sample seen from the stable end (``samples = 1`` is bisection).
    The bracket always keeps one speed of each verdict, so the stable side is
    never taken on a guess.

    Parameters
    ----------
    unstable : callable
        ``unstable(x)`` with ``x`` of shape ``(n, samples)``: a boolean array
        of that shape, true where bracket ``i``'s rotor is not stable at ``x[i, k]``.
    stable_end, unstable_end : array_like, shape (n,)
        Speeds with a stable and a not-stable verdict.
    samples : int
        Interior speeds per bracket and round.
    xtol, rtol : float
        Stop when every ``|b - a| <= max(xtol, rtol max(1, |b|))``.
    maxiter : int
        Largest number of rounds.

    Returns
    -------
    a, b : ndarray, shape (n,)
        The shrunk brackets (``a`` stable, ``b`` not stable).
    """
    a = np.array(stable_end, dtype=float, copy=True)
    b = np.array(unstable_end, dtype=float, copy=True)
    t = np.arange(1, samples + 1) / (samples + 1)
    rows = np.arange(a.size)
    for _ in range(maxiter):
        if not a.size or np.all(np.abs(b - a) <= np.maximum(xtol, rtol * np.maximum(1.0, np.abs(b)))):
            break
        x = a[:, None] + (b - a)[:, None] * t[None, :]
        bad = np.asarray(unstable(x), dtype=bool).reshape(x.shape)
        first = np.where(bad.any(axis=1), np.argmax(bad, axis=1), samples)  # first unstable sample from a
        new_b = np.where(first < samples, x[rows, np.minimum(first, samples - 1)], b)
        a = np.where(first > 0, x[rows, np.maximum(first - 1, 0)], a)
        b = new_b
    return a, b


def local_maxima(gs, count: int) -> list[int]:
    """Indices of the ``count`` largest local maxima of the samples ``gs`` (ends included), largest first.

    Parameters
    ----------
    gs : array_like
        Samples.
    count : int
        Most maxima returned.
    """
    n = len(gs)
    tops = [k for k in range(n) if (k == 0 or gs[k] >= gs[k - 1]) and (k == n - 1 or gs[k] >= gs[k + 1])]
    return sorted(tops, key=lambda k: -gs[k])[:count]


def polish_maximum(f: Callable[[float], float], xs, gs, *, peaks: int = 3, xatol: float | None = None,
                   xrtol: float = 1e-12, local: Callable[[int], Callable[[float], float]] | None = None
                   ) -> tuple[float, float]:
    """Largest value of a scalar ``f`` over ``[xs[0], xs[-1]]`` from samples ``gs = f(xs)``.

    The ``peaks`` best local maxima of the samples are each polished by
    bounded Brent maximisation between their neighbouring samples; the best
    sample is kept when no polish beats it.

    Parameters
    ----------
    f : callable
        Scalar function of speed.
    xs, gs : array_like
        Increasing sample speeds and ``f`` there.
    peaks : int
        Local maxima polished.
    xatol : float, optional
        Brent's absolute tolerance; ``xrtol max(1, b)`` for a bracket ending at ``b`` by default.
    xrtol : float
        Relative tolerance used when ``xatol`` is not given.
    local : callable, optional
        ``local(k)``: the function maximised on the bracket of sample ``k``
        instead of ``f`` (a cheaper one that equals ``f`` near that peak,
        such as the growth of the one root that is the worst there); the
        caller certifies the answer against ``f``.

    Returns
    -------
    x, value : float
    """
    from scipy.optimize import minimize_scalar

    xs, gs = np.asarray(xs, dtype=float), np.asarray(gs, dtype=float)
    best = int(np.argmax(gs))
    best_x, best_g = float(xs[best]), float(gs[best])
    n = len(xs)
    if n < 2 or xs[-1] <= xs[0]:
        return best_x, best_g
    for k in local_maxima(gs, peaks):
        a, b = xs[max(k - 1, 0)], xs[min(k + 1, n - 1)]
        tol = xrtol * max(1.0, b) if xatol is None else xatol
        fk = f if local is None else local(k)
        res = minimize_scalar(lambda x: -fk(x), bounds=(a, b), method="bounded", options={"xatol": tol})
        if -res.fun > best_g:
            best_x, best_g = float(res.x), float(-res.fun)
    return best_x, best_g


def bracket_maximum(f: Callable[[np.ndarray], np.ndarray], a, b, *, samples: int | None = None,
                    xtol: float = 1e-9, maxiter: int = 200) -> tuple[np.ndarray, np.ndarray]:
    """Per bracket, the largest value of ``f`` over ``[a[i], b[i]]`` (vectorised over the brackets).

    ``samples=None``: golden-section search, one new speed per bracket and
    call (the fewest evaluations, for a batch of rotors).  ``samples=k``:
    each call evaluates ``k`` equally spaced interior speeds of every bracket,
    which then shrinks to the two intervals around the best one (the fewest
    calls, for one rotor whose every call carries a fixed cost).

    Parameters
    ----------
    f : callable
        ``f(x)`` with ``x`` of shape ``(n,)`` (golden) or ``(n, k)``: the value
        of bracket ``i``'s function at each ``x[i, ...]``.
    a, b : array_like, shape (n,)
        Brackets holding one local maximum each.
    samples : int, optional
        Interior speeds per call (``>= 2``), or ``None`` for golden section.
    xtol : float
        Stop when every ``b - a <= xtol max(1, b)``.
    maxiter : int
        Largest number of calls.

    Returns
    -------
    x, value : ndarray, shape (n,)
    """
    a, b = np.array(a, dtype=float, copy=True), np.array(b, dtype=float, copy=True)
    if samples is not None:
        t = np.arange(1, samples + 1) / (samples + 1)
        rows = np.arange(a.size)
        x_best, g_best = 0.5 * (a + b), np.full(a.size, -np.inf)
        for _ in range(maxiter):
            if not a.size or not np.any(b - a > xtol * np.maximum(1.0, b)):
                break
            x = a[:, None] + (b - a)[:, None] * t[None, :]
            gx = np.asarray(f(x)).reshape(x.shape)
            m = np.argmax(gx, axis=1)
            x_best, g_best = x[rows, m], gx[rows, m]
            step = (b - a) / (samples + 1)
            a, b = np.maximum(a, x_best - step), np.minimum(b, x_best + step)
        return x_best, g_best
    c, d = b - _GOLD * (b - a), a + _GOLD * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(maxiter):
        if not np.any(b - a > xtol * np.maximum(1.0, b)):
            break
        left = fc >= fd  # the maximum lies in [a, d]
        a, b = np.where(left, a, c), np.where(left, d, b)
        c, d, fc, fd = np.where(left, b - _GOLD * (b - a), d), np.where(left, c, a + _GOLD * (b - a)), \
            np.where(left, np.nan, fd), np.where(left, fc, np.nan)
        new = np.where(left, c, d)
        fn = f(new)
        fc, fd = np.where(left, fn, fc), np.where(left, fd, fn)
    best = fc >= fd
    return np.where(best, c, d), np.where(best, fc, fd)


def least_zero(G: Callable[[float], float], limit: float, *, steps: int = 200, doublings: int = 0,
               xtol: float | None = None, rtol: float = 4 * np.finfo(float).eps) -> float:
    """Least ``x >= 0`` with ``G(x) <= 0``: the first crossing on a scan of ``[0, limit]``, then Brent's method.

    ``G`` (for example the largest growth rate at damping scale ``x``) need
    not be monotone: the scan of ``steps`` intervals brackets the first
    crossing.  When none is found the limit is doubled, at most ``doublings``
    times, and the scan repeated.

    Parameters
    ----------
    G : callable
        ``G(x) -> float``, continuous.
    limit : float
        Upper end of the first scan.
    steps : int
        Intervals of each scan (``1``: Brent's method on ``[0, limit]`` directly,
        for a ``G`` that is expensive and known to change sign once).
    doublings : int
        Times the limit may be doubled.
    xtol : float, optional
        Brent's absolute tolerance; ``1e-12 limit`` (the limit of the last scan) by default.
    rtol : float
        Brent's relative tolerance.

    Returns
    -------
    float
        ``0`` when ``G(0) <= 0``; ``nan`` when no crossing is found.
    """
    memo: dict[float, float] = {}

    def g(x: float) -> float:   # Brent starts at the scan's bracket, already evaluated
        if x not in memo:
            memo[x] = G(x)
        return memo[x]

    if g(0.0) <= 0:
        return 0.0
    for _ in range(doublings + 1):
        xs = np.linspace(0.0, limit, steps + 1)
        for a, b in zip(xs[:-1], xs[1:]):
            if g(b) <= 0:
                return crossing(g, a, b, xtol=1e-12 * limit if xtol is None else xtol, rtol=rtol)
        limit *= 2
    return math.nan
