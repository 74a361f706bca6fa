"""Ends of unstable ranges and the largest growth inside one, located exactly.

Ends of unstable ranges, bracketed on the speed grid (with the sub-grid
speeds of :mod:`coleman.core.subgrid`, so ranges narrower than the grid are
bracketed too) and then refined:

- undamped: a pair of real roots merges (the vertical tangent B and D of
  Fig. 2).  Newton's method on ``P = dP/dw = 0`` in ``(w, omega)``;
- damped: a root crosses the real axis.  Brent's method on the largest
  growth rate (on the growth of the crossing root alone, followed by
  Newton's method, where that root is then certified the worst of all the
  roots at the answer), then Coleman's method (report p. 29): Newton on the real
  and imaginary parts of ``P(w, omega) = 0`` with ``w`` real.  Both values
  are kept; Coleman's crossing is reported when the two agree, or when the
  growth between them is below the verdict tolerance (a root leaving the
  axis slowly, as at point E with pylon damping only).

The largest growth rate in a range: :func:`maximise_growth` (its Brent
iterations also follow one root, certified by all the roots at the end).  The scalar
searches themselves are those of :mod:`coleman.core.search`; see ``docs/theory.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from .critical import point_e_speeds
from .polynomial import CharacteristicPolynomial
from .search import crossing, polish_maximum
from .verdict import growth_rate, root_tolerances, verdict_growth, worst_root

__all__ = ["Boundary", "refine_boundary", "maximise_growth"]

_RTOL = 1e-13


@dataclass(frozen=True)
class Boundary:
    """One end of an unstable range.

    Attributes
    ----------
    omega : float
        Rotor speed of the stability change (nondimensional).
    frequency : float
        Real whirl speed of the critical root there (fixed frame in results;
        the polynomial's own frame inside :func:`refine_boundary`).
    method : str
        ``"double-root"``, ``"coleman"`` (real/imaginary equations) or
        ``"bisection"`` (fallback).
    omega_growth : float or None
        For damped rotors, the same end from Brent's method on the growth rate.
    """

    omega: float
    frequency: float
    method: str
    omega_growth: float | None = None


def _newton2(F, x0: np.ndarray, tol: float = 1e-14, maxit: int = 60) -> np.ndarray | None:
    x = np.array(x0, dtype=float)
    for _ in range(maxit):
        f, J = F(x)
        try:
            dx = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            return None
        x = x + dx
        if not np.all(np.isfinite(x)):
            return None
        if np.all(np.abs(dx) <= tol * np.maximum(1.0, np.abs(x))):
            return x
    return None


def _derivatives(poly: CharacteristicPolynomial, w, om, second: bool = True) -> tuple:
    """``P``, ``P_w``, ``P_ww``, ``P_omega``, ``P_w omega`` at ``(w, om)`` (the last two ``None`` unless
    ``second``), from the coefficients once where the polynomial offers it."""
    fn = getattr(poly, "_derivatives", None)
    if fn is not None:
        return fn(w, om, second)
    return (poly.evaluate(w, om), poly.evaluate(w, om, dw=1), poly.evaluate(w, om, dw=2) if second else None,
            poly.evaluate(w, om, domega=True), poly.evaluate(w, om, dw=1, domega=True) if second else None)


def _double_root(poly: CharacteristicPolynomial, w0: float, om0: float) -> np.ndarray | None:
    def F(x):
        w, om = x
        P, Pw, Pww, Po, Pwo = (v.real for v in _derivatives(poly, w, om))
        scale = 1.0 + abs(P) + abs(Pw)
        return np.array([P, Pw]) / scale, np.array([[Pw, Po], [Pww, Pwo]]) / scale

    return _newton2(F, np.array([w0, om0]))


def _coleman(poly: CharacteristicPolynomial, w0: float, om0: float) -> np.ndarray | None:
    def F(x):
        w, om = x
        P, Pw, _, Po, _ = _derivatives(poly, w, om, second=False)
        scale = 1.0 + abs(P)
        return (np.array([P.real, P.imag]) / scale,
                np.array([[Pw.real, Po.real], [Pw.imag, Po.imag]]) / scale)

    return _newton2(F, np.array([w0, om0]))


class _Lost(Exception):
    """Newton's method lost the followed root (the caller falls back to all the roots)."""


_FOLLOW_STEPS = 16


class _Followed:
    """One root of the polynomial's own factor followed across speed by Newton's method.

    At each speed Newton's method (Horner's scheme with the ``w``-derivative,
    on the coefficients at that speed) starts from the root at the nearest
    speed already solved.  It is used inside Brent's iterations, where only
    the root that decides the growth matters; every answer found with it is
    then checked against all the roots (:func:`_certified`).
    """

    def __init__(self, poly: CharacteristicPolynomial, om0: float, w0: complex):
        self.coefficients = poly._coefficients_one
        self.seen = {float(om0): complex(w0)}

    def root(self, om: float) -> complex:
        om = float(om)
        if om in self.seen:
            return self.seen[om]
        w = self.seen[min(self.seen, key=lambda x: abs(x - om))]
        c = self.coefficients(om)
        head, tail = c[0], c[1:]
        for _ in range(_FOLLOW_STEPS):
            p, dp = head, 0j
            for a in tail:
                dp = dp * w + p
                p = p * w + a
            if dp == 0 or p != p or dp != dp:
                raise _Lost
            step = p / dp
            w -= step
            if abs(step) <= 1e-15 * (1.0 + abs(w)):
                self.seen[om] = w
                return w
        raise _Lost

    def growth(self, om: float) -> float:
        return -self.root(om).imag


def _follower(poly: CharacteristicPolynomial, om: float) -> _Followed | None:
    """A :class:`_Followed` from the worst root at ``om``, or ``None`` for a polynomial without
    ``_coefficients_one`` (airframe modes)."""
    if getattr(poly, "_coefficients_one", None) is None:
        return None
    return _Followed(poly, om, worst_root(poly, om))


def _certified(poly: CharacteristicPolynomial, fol: _Followed, om: float) -> bool:
    """The followed root at ``om`` is a root there (within ``1e-8``, relative) and the worst of all
    the roots (within ``1e-13``): then the largest growth equals the followed root's growth."""
    w = fol.root(om)
    r = poly.own_roots(np.array([om]))[0]
    scale = 1.0 + abs(w)
    return bool(np.min(np.abs(r - w)) <= 1e-8 * scale and np.max(-r.imag) <= -w.imag + 1e-13 * scale)


def _growth_scalar(poly: CharacteristicPolynomial, om: float) -> float:
    return float(growth_rate(poly, np.array([om]))[0])


def _is_unstable(poly: CharacteristicPolynomial, om: float) -> bool:
    return float(verdict_growth(poly, om)[0]) > 0.0


def _unresolved(poly: CharacteristicPolynomial, a: float, b: float) -> bool:
    """Growth within every root's tolerance of zero inside ``(a, b)`` (11 samples)."""
    r, tol = root_tolerances(poly, np.linspace(min(a, b), max(a, b), 13)[1:-1])
    return bool(np.all(np.max(-r.imag - tol, axis=1) <= 0) and np.all(np.max(-r.imag + tol, axis=1) >= 0))


def _bisect(poly: CharacteristicPolynomial, lo: float, hi: float) -> float:
    """Bisect the stability flag; ``lo`` and ``hi`` have different verdicts."""
    flo = _is_unstable(poly, lo)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if hi - lo <= _RTOL * max(1.0, abs(mid)):
            break
        if _is_unstable(poly, mid) == flo:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def refine_boundary(poly: CharacteristicPolynomial, om_stable: float, om_unstable: float) -> Boundary:
    """Locate the stability change between two speeds with different verdicts.

    Parameters
    ----------
    poly : CharacteristicPolynomial
    om_stable, om_unstable : float
        Neighbouring grid speeds, the first stable and the second unstable.
    """
    lo, hi = sorted((om_stable, om_unstable))
    h = hi - lo
    inside = lambda om: lo - 1e-9 * max(1.0, hi) <= om <= hi + 1e-9 * max(1.0, hi)  # noqa: E731
    if poly.rotor.damped:
        g = lambda om: _growth_scalar(poly, om)  # noqa: E731
        om_g = None
        if g(om_stable) < 0 < g(om_unstable):  # the exact crossing g = 0 is bracketed
            f = g
            # Brent's method on the growth of the crossing root alone, followed by Newton's method;
            # kept only where that root is the worst of all at the answer (else on all the roots)
            fol = _follower(poly, om_unstable)
            if fol is not None:
                try:
                    om_g = crossing(fol.growth, lo, hi)
                    om_g = om_g if _certified(poly, fol, om_g) else None
                except (_Lost, ValueError):
                    om_g = None
        else:  # the edge of the tolerance band
            f = lambda om: float(verdict_growth(poly, om)[0])  # noqa: E731
        if om_g is None:
            om_g = crossing(f, lo, hi)
        # the crossing root: the one nearest the unstable side's worst root (neutral modes that
        # no damper reaches may tie with it on growth at om_g)
        r_g = poly.own_roots(np.array([om_g]))[0]
        w_c = complex(r_g[np.argmin(np.abs(r_g - worst_root(poly, om_unstable)))])
        # Coleman's method from the crossing root; where the growth leaves zero too slowly for
        # Newton to start there, also from point E (a root w_f = 0 of the undamped determinant)
        starts = [(w_c.real, om_g)]
        if poly.frame == "fixed":
            starts += [(0.0, e) for e in point_e_speeds(poly, om_g + 0.25 * max(1.0, om_g))
                       if abs(e - om_g) <= 0.25 * max(1.0, om_g)]
        for w0, o0 in starts:
            sol = _coleman(poly, w0, o0)
            if sol is not None and np.isfinite(sol[1]) and (
                    (inside(sol[1]) and abs(sol[1] - om_g) <= 1e-7 * max(1.0, om_g))
                    or (abs(sol[1] - om_g) <= 0.25 * max(1.0, om_g) and _unresolved(poly, sol[1], om_g))):
                return Boundary(float(sol[1]), float(sol[0]), "coleman", float(om_g))
        return Boundary(float(om_g), float(w_c.real), "growth-rate", float(om_g))
    w_u = worst_root(poly, om_unstable)
    sol = _double_root(poly, w_u.real, om_unstable)
    if sol is not None and inside(sol[1]):
        return Boundary(float(sol[1]), float(sol[0]), "double-root")
    # Start Newton closer: bisect the flag first, then polish.  Newton's basin at a nearly degenerate
    # end can be narrow and miss the bisected end by rounding, so it also starts from the worst root a
    # little way into the unstable side (1e-6 .. 1e-4 relative); a solution counts only within 1e-6 of
    # the bisected end.
    om_b = _bisect(poly, lo, hi)
    w_b = worst_root(poly, om_b if _is_unstable(poly, om_b) else om_b + h * 1e-9)
    into = 1.0 if om_unstable > om_stable else -1.0
    starts = [(w_b.real, om_b)] + [(worst_root(poly, o).real, o) for o in
                                   (om_b + into * d * max(1.0, om_b) for d in (1e-6, 1e-5, 1e-4)) if lo <= o <= hi]
    for w0, o0 in starts:
        sol = _double_root(poly, w0, o0)
        if sol is not None and abs(sol[1] - om_b) <= 1e-6 * max(1.0, om_b):
            return Boundary(float(sol[1]), float(sol[0]), "double-root")
    return Boundary(float(om_b), float(w_b.real), "bisection")


def maximise_growth(poly: CharacteristicPolynomial, lo: float, hi: float, seed: float, *,
                    samples: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[float, float, complex]:
    """Largest growth rate over ``[lo, hi]``, searched over the whole interval.

    The growth is sampled at 33 speeds across ``[lo, hi]`` and at ``seed``
    (or, where the caller has at least as many inside, at its ``samples``
    and at ``lo`` and ``hi``);
    the three best local maxima of the samples are each polished by bounded
    Brent maximisation between their neighbouring samples
    (:func:`coleman.core.search.polish_maximum`), on the growth of the root
    that is the worst at that sample, followed by Newton's method.  The
    answer is kept only when, at every polished peak, that root is the worst
    of all the roots (else the peaks are polished on all the roots); the
    growth returned is that of all the roots at the answer.

    Parameters
    ----------
    poly : CharacteristicPolynomial
        The rotor's polynomial.
    lo, hi : float
        Speed interval searched (units of ``w_r``).
    seed : float
        A speed known to have a large growth rate (the best grid point); one
        of the starts.
    samples : (ndarray, ndarray), optional
        Increasing speeds inside ``(lo, hi)`` and the growth rate there (a
        grid the caller has solved), used instead of the 33 uniform samples
        when there are at least 31 of them.

    Returns
    -------
    omega : float
        Speed of the largest growth rate.
    growth : float
        That growth rate, per ``w_r``.
    root : complex
        The worst root there, in the polynomial's own frame (:func:`worst_root`).
    """
    seed = float(min(max(seed, lo), hi))
    if samples is not None and len(samples[0]) >= 31:
        ends = growth_rate(poly, np.array([lo, hi]))
        xs = np.concatenate([[lo], samples[0], [hi]])
        gs = np.concatenate([ends[:1], samples[1], ends[1:]])
    else:
        xs = np.union1d(np.linspace(lo, hi, 33), [seed])
        gs = growth_rate(poly, xs)
    f = lambda om: _growth_scalar(poly, om)  # noqa: E731
    if getattr(poly, "_coefficients_one", None) is not None:
        # each peak polished on the growth of the root that is the worst at its sample, followed by
        # Newton's method; the answer is kept where every polished peak is certified by all the roots
        polished: list[tuple[_Followed, float]] = []

        def local(k: int):
            fol = _follower(poly, float(xs[k]))

            def growth(om: float) -> float:
                polished.append((fol, float(om)))
                return fol.growth(om)
            return growth

        try:
            best_om, best_g = polish_maximum(f, xs, gs, local=local)
            last = {}
            for fol, om in polished:  # minimize_scalar's answer is its last evaluation of each peak
                last[id(fol)] = (fol, om)
            if all(_certified(poly, fol, om) for fol, om in last.values()):
                root = worst_root(poly, best_om)
                return best_om, float(-root.imag), root
        except _Lost:
            pass
    best_om, best_g = polish_maximum(f, xs, gs)
    return best_om, best_g, worst_root(poly, best_om)
