"""Unstable ranges of one rotor from its growth on a speed grid: the one range-finding pipeline.

Every analysis of a constant-coefficient rotor (:func:`coleman.stability`,
the notebook explorer, the design queries) finds its ranges here, with the
searches of :mod:`coleman.core.search`:

1. the verdict (:func:`coleman.core.verdict.verdict_growth`) on the grid,
   completed with the sub-grid speeds of :mod:`coleman.core.subgrid`, gives
   runs of speeds that are not stable (:func:`coleman.core.search.runs`);
2. each end of a run is refined: ``tolerance="exact"`` by
   :func:`coleman.core.range_ends.refine_boundary` (Newton's, Brent's and
   Coleman's methods, to rounding), ``tolerance="fast"`` by a vectorised
   bisection of the same verdict to ``xtol`` (for sliders and sampling);
3. the largest growth in the range: exactly by
   :func:`coleman.core.range_ends.maximise_growth`, fast by a vectorised
   sampled search around the best grid speed (to ``1e-7`` relative);
4. a band that only a root through ``w_f = 0`` at one speed makes is dropped
   (:func:`coleman.core.verdict.static_neutral_speed`).

Either way a speed is called stable only where the verdict says so; the fast
mode differs only in where, inside a bracket of two verdicts, it puts an end.
See ``docs/theory.md``.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import ParameterError
from .polynomial import CharacteristicPolynomial
from .range_ends import Boundary, maximise_growth, refine_boundary
from .results import SELF_EXCITED, SHAFT_CRITICAL, UnstableRange
from .search import bisect_brackets, bracket_maximum, runs
from .subgrid import subgrid_speeds
from .verdict import growth_rate, growth_tolerance, static_neutral_speed, verdict_growth, worst_root

__all__ = ["unstable_ranges_on_grid", "TOLERANCES", "FAST_XTOL"]

TOLERANCES = ("exact", "fast")
"""Accepted ``tolerance`` options: ends and maxima to rounding, or a fast bisection to ``xtol``."""

FAST_XTOL = 1e-7
"""Default width (units of ``w_r``) to which ``tolerance="fast"`` bisects a range end."""


def check_tolerance(tolerance: str) -> None:
    """Raise a :class:`ParameterError` unless ``tolerance`` is one of :data:`TOLERANCES`."""
    if tolerance not in TOLERANCES:
        raise ParameterError("tolerance", tolerance, "must be 'exact' or 'fast'")


def _band(start, end, lo: float, hi: float) -> tuple[float, float]:
    """Every speed of a range that the verdict calls not stable: its ends and, for a damped rotor,
    Brent's estimates of them (``omega_growth``), whichever lie further out."""
    if start is not None and start.omega_growth is not None:
        lo = min(lo, start.omega_growth)
    if end is not None and end.omega_growth is not None:
        hi = max(hi, end.omega_growth)
    return lo, hi


def _fast_ends(poly: CharacteristicPolynomial, sides: list[tuple[float, float]], xtol: float) -> list[Boundary]:
    """Every bracket ``(stable, unstable)`` bisected on the verdict together, to ``xtol``."""
    if not sides:
        return []
    s, u = (np.array(v, dtype=float) for v in zip(*sides))
    a, b = bisect_brackets(lambda x: verdict_growth(poly, x.ravel()).reshape(x.shape) > 0, s, u,
                           samples=32, xtol=xtol, maxiter=12)
    return [Boundary(float(0.5 * (a[k] + b[k])), float(worst_root(poly, float(b[k])).real), "quick-bisection")
            for k in range(len(sides))]


def _fast_maxima(poly: CharacteristicPolynomial, om: np.ndarray, g: np.ndarray,
                 spans: list[tuple[int, int]]) -> list[tuple[float, float]]:
    """Largest growth of each run ``(i, j)``: sampled search between the best grid speed's neighbours."""
    if not spans:
        return []
    m = np.array([i + int(np.argmax(g[i:j + 1])) for i, j in spans])
    lo = np.array([om[max(k - 1, i)] for k, (i, _) in zip(m, spans)])
    hi = np.array([om[min(k + 1, j)] for k, (_, j) in zip(m, spans)])
    x, gx = bracket_maximum(lambda v: growth_rate(poly, v.ravel()).reshape(v.shape), lo, hi, samples=32,
                            xtol=FAST_XTOL)
    better = gx > g[m]
    return [(float(x[k]), float(gx[k])) if better[k] else (float(om[m[k]]), float(g[m[k]])) for k in range(len(m))]


def unstable_ranges_on_grid(poly: CharacteristicPolynomial, om: np.ndarray, g: np.ndarray | None = None, *,
                            subgrid: bool = True, own: np.ndarray | None = None, tolerance: str = "exact",
                            xtol: float = FAST_XTOL) -> list[UnstableRange]:
    """Unstable ranges bracketed on the speed grid ``om``, each end refined (module notes).

    The grid is first completed with the speeds of
    :func:`coleman.core.subgrid.subgrid_speeds`, so that ranges narrower than its
    spacing are bracketed too.  See :func:`coleman.core.range_ends.refine_boundary`
    for the exact refinement and :func:`coleman.core.verdict.verdict_growth` for the
    verdict (with a damped rotor, speeds whose growth is zero within the
    roots' tolerance belong to a range, flagged ``marginal``).  A band that
    only a root passing through ``w_f = 0`` at one speed makes (point E, or
    ``omega = 0`` without a lag spring) is that single static speed, not a
    range, and is dropped: see :func:`coleman.core.verdict.static_neutral_speed`.

    Parameters
    ----------
    poly : CharacteristicPolynomial
        The rotor's polynomial (eq. 31, or eqs. 33/38 for ``n <= 2``).
    om : ndarray, shape (N,)
        Increasing rotor speeds (units of ``w_r``).
    g : ndarray, shape (N,), optional
        Largest growth rate ``max(-Im w)`` at each speed of ``om`` (computed
        when not given).
    subgrid : bool
        Add the sub-grid speeds (``False`` only for tests of the grid alone).
    own : ndarray, shape (N, m), optional
        :meth:`CharacteristicPolynomial.own_roots` at ``om`` (computed when
        not given).
    tolerance : {"exact", "fast"}
        Ends and largest growth to rounding, or ends bisected to ``xtol`` and
        the largest growth by a sampled search (``Boundary.method`` is
        ``"quick-bisection"``).
    xtol : float
        Width of the fast mode's end brackets, in ``w_r``.

    Returns
    -------
    list of UnstableRange
        In order of speed; frequencies in the fixed frame.
    """
    check_tolerance(tolerance)
    rotor = poly.rotor
    om = np.asarray(om, dtype=float)
    own = poly.own_roots(om) if own is None else own
    g = np.max(-own.imag, axis=1) if g is None else np.asarray(g, dtype=float)
    v = verdict_growth(poly, om, roots=own)
    if subgrid:
        extra = np.setdiff1d(subgrid_speeds(poly, om, own=own), om)
        if extra.size:
            r_e = poly.own_roots(extra)
            om_all = np.concatenate([om, extra])
            order = np.argsort(om_all, kind="stable")
            om = om_all[order]
            g = np.concatenate([g, np.max(-r_e.imag, axis=1)])[order]
            v = np.concatenate([v, verdict_growth(poly, extra, roots=r_e)])[order]
    spans = runs(v > 0)
    N = len(om)
    if tolerance == "fast":
        sides = [(om[i - 1], om[i]) for i, _ in spans if i > 0] + [(om[j + 1], om[j]) for _, j in spans if j + 1 < N]
        found = dict(zip(sides, _fast_ends(poly, sides, xtol)))
        ends = [(found.get((om[i - 1], om[i])) if i > 0 else None,
                 found.get((om[j + 1], om[j])) if j + 1 < N else None) for i, j in spans]
        maxima = _fast_maxima(poly, om, g, spans)
    else:
        ends = [(refine_boundary(poly, om[i - 1], om[i]) if i > 0 else None,
                 refine_boundary(poly, om[j + 1], om[j]) if j + 1 < N else None) for i, j in spans]
        maxima = [None] * len(spans)
    ranges = []
    for (i, j), (start, end), best in zip(spans, ends, maxima):
        lo = start.omega if start else om[i]
        hi = end.omega if end else om[j]
        if best is None:
            inner = (om[i:j + 1] > lo) & (om[i:j + 1] < hi)
            om_w, gmax, root = maximise_growth(poly, lo, hi, om[i + int(np.argmax(g[i:j + 1]))],
                                               samples=(om[i:j + 1][inner], g[i:j + 1][inner]))
        else:
            (om_w, gmax), root = best, worst_root(poly, best[0])
        if (gmax <= growth_tolerance(rotor.damped) and (start is not None or end is not None)
                and (om0 := static_neutral_speed(poly, *_band(start, end, lo, hi))) is not None
                and (start is not None or om0 == lo) and (end is not None or om0 == hi)):
            # not stable only within the tolerance, and only through a root that passes w_f = 0 at
            # the single speed om0: a static configuration (point E, or omega = 0 without a lag
            # spring), stable on either side -- not a range (docs/robustness.md)
            continue
        w_f = root if poly.frame == "fixed" else root + om_w
        if poly.frame == "rotating":
            start = replace(start, frequency=start.frequency + start.omega) if start else None
            end = replace(end, frequency=end.frequency + end.omega) if end else None
        w_a = w_f - om_w
        kind = SHAFT_CRITICAL if rotor.blades <= 2 and abs(w_a.real) <= 1e-6 * (1 + abs(w_a)) else SELF_EXCITED
        ranges.append(UnstableRange(kind, start, end, float(gmax), float(om_w), float(w_f.real), float(w_a.real)))
    return ranges
