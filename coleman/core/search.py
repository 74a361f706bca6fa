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

The peaks of a response curve (an amplitude against speed) are refined the
same way: :func:`curve_peaks` brackets each by the grid, finds it by Brent's
method (the root of the slope, or the bounded maximum) and its half-power
speeds by Brent's method too, for the amplification factor of API 684
(docs/theory.md, eq. R11; docs/shafts.md, "Unbalance response").

The callers are :mod:`coleman.core.ranges` (``stability`` and its fast mode),
:mod:`coleman.uncertainty.probability` (Monte Carlo) and
:mod:`coleman.floquet.sweep`; of :func:`curve_peaks`, :mod:`coleman.shaft.unbalance`
and :mod:`coleman.floquet.response_sweep`.  See ``docs/theory.md`` for the verdict.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import ColemanError, ParameterError

__all__ = ["runs", "crossing", "bisect_brackets", "polish_maximum", "bracket_maximum", "least_zero", "local_maxima",
           "CurvePeak", "curve_peaks"]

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
    xs, gs = np.asarray(xs, dtype=float), np.asarray(gs, dtype=float)
    best = int(np.argmax(gs))
    best_x, best_g = float(xs[best]), float(gs[best])
    n = len(xs)
    if n < 2 or xs[-1] <= xs[0]:
        return best_x, best_g
    for k in local_maxima(gs, peaks):
        a, b = xs[max(k - 1, 0)], xs[min(k + 1, n - 1)]
        tol = xrtol * max(1.0, b) if xatol is None else xatol
        x, g = _bounded_maximum(f if local is None else local(k), a, b, tol)
        if g > best_g:
            best_x, best_g = x, g
    return best_x, best_g


def _bounded_maximum(f: Callable[[float], float], a: float, b: float, xatol: float) -> tuple[float, float]:
    """``(x, f(x))`` at the maximum of ``f`` on ``[a, b]`` by bounded Brent maximisation (``minimize_scalar``)."""
    from scipy.optimize import minimize_scalar  # scipy is loaded on first use, not at import

    res = minimize_scalar(lambda x: -f(x), bounds=(a, b), method="bounded", options={"xatol": xatol})
    return float(res.x), float(-res.fun)


@dataclass(frozen=True)
class CurvePeak:
    """A peak of a response curve with its half-power speeds (docs/theory.md, eq. R11; API 684).

    Attributes
    ----------
    speed : float
        ``w_p``, the peak's speed (by root-finding or bounded maximisation, never a grid speed).
    amplitude : float
        The amplitude there.
    half_power : (float, float) or None
        ``w_1 < w_p < w_2`` where the amplitude is ``1/sqrt(2)`` of the peak, by Brent's method (``None``
        where the curve does not fall that far on both sides inside its run of the grid).
    amplification_factor : float or None
        ``Q = w_p / (w_2 - w_1)`` (``None`` without the half-power speeds).
    method : str
        How the peak was found: ``"derivative root"`` (Brent's method on the slope) or ``"bounded maximum"``.
    """

    speed: float
    amplitude: float
    half_power: tuple[float, float] | None
    amplification_factor: float | None
    method: str = "bounded maximum"


def curve_peaks(xs, values, f: Callable[[float], float], *, slope: Callable[[float], float] | None = None,
                xrtol: float = 1e-12, maximum_xrtol: float | None = None) -> list[CurvePeak]:
    """Every local peak of a response curve sampled on a grid, refined on the curve itself.

    The finite ``values`` fall into runs of consecutive grid speeds (``NaN`` separates them, for
    speeds with no response).  A grid speed ``xs[k]`` inside a run, higher than the speed before
    it and not lower than the one after, brackets a peak in ``[xs[k-1], xs[k+1]]``.  The peak is
    the root of ``slope`` there by Brent's method when ``slope`` is given and changes sign
    from ``+`` to ``-`` on the bracket; otherwise (or when ``slope`` raises a
    :class:`~coleman.errors.ColemanError`) the maximum of ``f`` by bounded Brent maximisation
    (``scipy.optimize.minimize_scalar``, whose answer, the curve being flat at its top, is good
    to about ``sqrt(eps)`` relative in speed while the amplitude is exact).  The half-power
    speeds are the roots of ``f - peak / sqrt(2)`` by Brent's method, each bracketed by the
    peak and the nearest grid speed of the run on that side whose value is below that level.

    Parameters
    ----------
    xs : array_like
        Increasing grid speeds.
    values : array_like
        The amplitude ``f(xs)`` (``NaN`` where there is none).
    f : callable
        ``f(x) -> float``, the amplitude at any speed of the grid's range.
    slope : callable, optional
        ``slope(x) -> float``, the derivative of ``f`` (analytic or a difference quotient).
    xrtol : float
        Relative tolerance on speed of the Brent roots: ``xrtol xs[k+1]`` for the slope's root in
        bracket ``k`` (as :func:`polish_maximum`, relative to the bracket's upper end), ``xrtol w_p``
        for the half-power speeds of the peak ``w_p``.
    maximum_xrtol : float, optional
        ``xatol / xs[k+1]`` of the bounded maximisation in bracket ``k`` (``xrtol`` by default); its
        answer is no finer than about ``sqrt(eps)`` relative whatever this is.

    Returns
    -------
    list of CurvePeak
        In order of speed.

    Examples
    --------
    >>> import numpy as np
    >>> f = lambda r: 1 / abs(1 - r * r + 0.2j * r)     # one degree of freedom, zeta = 0.1
    >>> xs = np.linspace(0.1, 3.0, 30)
    >>> (p,) = curve_peaks(xs, [f(x) for x in xs], f)
    >>> round(p.speed, 7), round(p.amplitude, 10)       # sqrt(1 - 2 zeta^2), 1 / (2 zeta sqrt(1 - zeta^2))
    (0.9899495, 5.0251890763)
    """
    xs, v = np.asarray(xs, dtype=float), np.asarray(values, dtype=float)
    if xs.ndim != 1 or v.shape != xs.shape:
        raise ParameterError("values", v.shape, f"must be one per grid speed ({xs.shape})")
    if np.any(np.diff(xs) <= 0) or not np.all(np.isfinite(xs)):
        raise ParameterError("xs", xs.size, "must be increasing finite speeds")
    out = []
    for i, j in runs(np.isfinite(v)):
        for k in range(i + 1, j):
            if not (v[k] > v[k - 1] and v[k] >= v[k + 1]):
                continue
            a, b = float(xs[k - 1]), float(xs[k + 1])
            xp = None
            if slope is not None:
                try:
                    if slope(a) > 0 > slope(b):
                        xp = crossing(slope, a, b, xtol=xrtol * b)
                except ColemanError:   # a speed where the curve cannot be evaluated: fall back
                    xp = None
            if xp is None:
                xp, top = _bounded_maximum(f, a, b, (xrtol if maximum_xrtol is None else maximum_xrtol) * b)
                how = "bounded maximum"
            else:
                top, how = float(f(xp)), "derivative root"
            level = top / math.sqrt(2.0)
            left = next((m for m in range(k, i - 1, -1) if xs[m] < xp and v[m] < level), None)
            right = next((m for m in range(k, j + 1) if xs[m] > xp and v[m] < level), None)
            if left is None or right is None:
                out.append(CurvePeak(xp, top, None, None, how))
                continue
            g = lambda x: f(x) - level  # noqa: E731
            w1 = crossing(g, float(xs[left]), xp, xtol=xrtol * xp)
            w2 = crossing(g, xp, float(xs[right]), xtol=xrtol * xp)
            out.append(CurvePeak(xp, top, (w1, w2), xp / (w2 - w1), how))
    return out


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
