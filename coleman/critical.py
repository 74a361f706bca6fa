"""Critical speeds located by root-finding (never to grid resolution).

* Shaft-critical speeds: real roots in ``omega`` of the undamped determinant at
  ``w_a = 0`` (eq. 39 for an isotropic pylon, eq. 38 for two blades),
  polished by Newton's method.
* Point E: real roots of the undamped determinant at ``w_f = 0``.
* Ends of unstable ranges, bracketed on the speed grid and then refined:

  - undamped: a pair of real roots merges (the vertical tangent B and D of
    Fig. 2).  Newton's method on ``P = dP/dw = 0`` in ``(w, omega)``;
  - damped: a root crosses the real axis.  Brent's method on the largest
    growth rate, then Coleman's method (report p. 29): Newton on the real
    and imaginary parts of ``P(w, omega) = 0`` with ``w`` real.  Both values
    are kept and must agree.

Stability verdict: with ``g = max(-Im w)`` the largest growth rate (in units
of ``w_r``), a speed is unstable when ``g > growth_tol``.  Undamped roots are
computed to about ``1e-8`` near double roots, so ``growth_tol = 1e-7`` for
undamped rotors.  Damped rotors use ``growth_tol = 1e-11``: simple roots are
accurate to about ``1e-15``, and the margin keeps a mode that no damper
reaches (neutral, ``g = 0`` up to rounding) from being reported as a range.
The reported limits are then the exact crossings of ``g = 0``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from .polynomial import CharacteristicPolynomial

__all__ = [
    "growth_rate",
    "worst_root",
    "real_roots_in",
    "shaft_critical_speeds",
    "point_e_speeds",
    "Boundary",
    "refine_boundary",
    "maximise_growth",
    "UNDAMPED_GROWTH_TOL",
    "DAMPED_GROWTH_TOL",
    "growth_tolerance",
]

UNDAMPED_GROWTH_TOL = 1e-7
DAMPED_GROWTH_TOL = 1e-11


def growth_tolerance(damped: bool) -> float:
    """Growth rate above which a speed counts as unstable (see module notes)."""
    return DAMPED_GROWTH_TOL if damped else UNDAMPED_GROWTH_TOL
_RTOL = 1e-13


def growth_rate(poly: CharacteristicPolynomial, omega) -> np.ndarray:
    """Largest growth rate ``max(-Im w)`` at each speed (same in either frame).

    Parameters
    ----------
    poly : CharacteristicPolynomial
        The rotor's polynomial.
    omega : float or array_like
        Rotor speed(s) in units of ``w_r``.

    Returns
    -------
    ndarray
        One growth rate (per ``w_r``) per speed, shape of ``np.atleast_1d(omega)``.
    """
    r = poly.roots(omega)
    return np.max(-r.imag, axis=-1)


def worst_root(poly: CharacteristicPolynomial, omega: float) -> complex:
    """The root with the largest growth rate at ``omega`` (polynomial's frame).

    Only roots of the polynomial :meth:`CharacteristicPolynomial.evaluate`
    uses are candidates (on an isotropic pylon its mirror roots have the same
    growth rates).  Of roots with equal growth the one with the larger real
    part is returned.
    """
    r = poly.own_roots(np.array([omega]))[0]
    g = -r.imag
    close = np.flatnonzero(g >= g.max() - 1e-9 * (1 + np.abs(r).max()))
    return complex(r[close[np.argmax(r[close].real)]])


def _newton_poly(c: np.ndarray, x: float) -> float:
    dc = np.polyder(c)
    for _ in range(60):
        d = np.polyval(dc, x)
        if d == 0:
            break
        step = np.polyval(c, x) / d
        x -= step
        if abs(step) <= 1e-16 * max(1.0, abs(x)):
            break
    return float(x)


def real_roots_in(coeffs: np.ndarray, lo: float, hi: float) -> list[float]:
    """Real roots of a real polynomial in ``(lo, hi]``, polished by Newton.

    Candidates within ``1e-5`` of each other are one root of multiplicity
    ``m`` (such as point E on an isotropic pylon, where the determinant is a
    square); it is polished as a simple root of the ``(m-1)``-th derivative.
    Roots with ``|Im| > 1e-7 (1 + |x|)`` are discarded.

    Parameters
    ----------
    coeffs : array_like of float
        Polynomial coefficients, highest power first.
    lo, hi : float
        The interval ``(lo, hi]`` searched.

    Returns
    -------
    list of float
        The roots in increasing order.
    """
    c = np.trim_zeros(np.asarray(coeffs, dtype=float), "f")
    if c.size <= 1:
        return []
    z = np.roots(c)
    z = np.sort_complex(z[np.abs(z.imag) <= 1e-5 * (1 + np.abs(z))])
    clusters: list[list[complex]] = []
    for r in z:
        if clusters and abs(r - clusters[-1][-1]) <= 1e-5 * (1 + abs(r)):
            clusters[-1].append(r)
        else:
            clusters.append([r])
    out: list[float] = []
    for cl in clusters:
        centre = complex(np.mean(cl))
        if abs(centre.imag) > 1e-7 * (1 + abs(centre)):
            continue
        cm = c
        for _ in range(len(cl) - 1):
            cm = np.polyder(cm)
        x = _newton_poly(cm, centre.real)
        if lo < x <= hi and abs(np.polyval(c, x)) <= 1e-8 * np.sum(np.abs(c)) * max(1.0, abs(x)) ** (c.size - 1):
            out.append(x)
    return sorted(out)


def shaft_critical_speeds(poly: CharacteristicPolynomial, omega_max: float) -> list[float]:
    """Shaft-critical speeds in ``(0, omega_max]`` (eqs. 38, 39).

    Parameters
    ----------
    poly : CharacteristicPolynomial
        The rotor's polynomial; see
        :meth:`CharacteristicPolynomial.shaft_critical_polynomial`.
    omega_max : float
        Highest speed searched (units of ``w_r``).

    Returns
    -------
    list of float
        Increasing speeds.
    """
    return real_roots_in(poly.shaft_critical_polynomial(), 0.0, omega_max)


def point_e_speeds(poly: CharacteristicPolynomial, omega_max: float) -> list[float]:
    """Speeds of point E (``w_f = 0`` is a root, Fig. 2) in ``(0, omega_max]``.

    Empty for ``n < 3`` and for ``s = 0``, where ``w_f = 0`` is a root at
    every speed (the unsprung pylon's neutral drift).

    Parameters
    ----------
    poly : CharacteristicPolynomial
        The rotor's polynomial; see :meth:`CharacteristicPolynomial.point_e_polynomial`.
    omega_max : float
        Highest speed searched (units of ``w_r``).

    Returns
    -------
    list of float
        Increasing speeds.
    """
    if poly.rotor.blades < 3 or poly.rotor.s == 0.0:
        return []
    return real_roots_in(poly.point_e_polynomial(), 0.0, omega_max)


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


def _double_root(poly: CharacteristicPolynomial, w0: float, om0: float) -> np.ndarray | None:
    def F(x):
        w, om = x
        P = poly.evaluate(w, om).real
        Pw = poly.evaluate(w, om, dw=1).real
        Pww = poly.evaluate(w, om, dw=2).real
        Po = poly.evaluate(w, om, domega=True).real
        Pwo = poly.evaluate(w, om, dw=1, domega=True).real
        scale = 1.0 + abs(P) + abs(Pw)
        return np.array([P, Pw]) / scale, np.array([[Pw, Po], [Pww, Pwo]]) / scale

    return _newton2(F, np.array([w0, om0]))


def _coleman(poly: CharacteristicPolynomial, w0: float, om0: float) -> np.ndarray | None:
    def F(x):
        w, om = x
        P = poly.evaluate(w, om)
        Pw = poly.evaluate(w, om, dw=1)
        Po = poly.evaluate(w, om, domega=True)
        scale = 1.0 + abs(P)
        return (np.array([P.real, P.imag]) / scale,
                np.array([[Pw.real, Po.real], [Pw.imag, Po.imag]]) / scale)

    return _newton2(F, np.array([w0, om0]))


def _growth_scalar(poly: CharacteristicPolynomial, om: float) -> float:
    return float(growth_rate(poly, np.array([om]))[0])


def _is_unstable(poly: CharacteristicPolynomial, om: float) -> bool:
    return _growth_scalar(poly, om) > growth_tolerance(poly.rotor.damped)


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
    from scipy.optimize import brentq  # scipy is loaded on first use, not at import

    lo, hi = sorted((om_stable, om_unstable))
    h = hi - lo
    inside = lambda om: lo - 1e-9 * max(1.0, hi) <= om <= hi + 1e-9 * max(1.0, hi)  # noqa: E731
    if poly.rotor.damped:
        g = lambda om: _growth_scalar(poly, om)  # noqa: E731
        # the exact crossing g = 0 where it is bracketed, else the verdict threshold
        shift = 0.0 if g(om_stable) < 0 < g(om_unstable) else DAMPED_GROWTH_TOL
        om_g = brentq(lambda om: g(om) - shift, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)
        # the crossing root: the one nearest the unstable side's worst root (neutral modes that
        # no damper reaches may tie with it on growth at om_g)
        r_g = poly.own_roots(np.array([om_g]))[0]
        w_c = complex(r_g[np.argmin(np.abs(r_g - worst_root(poly, om_unstable)))])
        sol = _coleman(poly, w_c.real, om_g)
        if sol is not None and inside(sol[1]) and abs(sol[1] - om_g) <= 1e-7 * max(1.0, om_g):
            return Boundary(float(sol[1]), float(sol[0]), "coleman", float(om_g))
        return Boundary(float(om_g), float(w_c.real), "growth-rate", float(om_g))
    w_u = worst_root(poly, om_unstable)
    sol = _double_root(poly, w_u.real, om_unstable)
    if sol is not None and inside(sol[1]):
        return Boundary(float(sol[1]), float(sol[0]), "double-root")
    # Start Newton closer: bisect the flag first, then polish.
    om_b = _bisect(poly, lo, hi)
    w_b = worst_root(poly, om_b if _is_unstable(poly, om_b) else om_b + h * 1e-9)
    sol = _double_root(poly, w_b.real, om_b)
    if sol is not None and abs(sol[1] - om_b) <= 1e-6 * max(1.0, om_b):
        return Boundary(float(sol[1]), float(sol[0]), "double-root")
    return Boundary(float(om_b), float(w_b.real), "bisection")


def maximise_growth(poly: CharacteristicPolynomial, lo: float, hi: float, seed: float) -> tuple[float, float, complex]:
    """Largest growth rate over ``[lo, hi]`` starting from the grid maximum ``seed``.

    Returns ``(omega, growth, root)``.

    Parameters
    ----------
    poly : CharacteristicPolynomial
        The rotor's polynomial.
    lo, hi : float
        Speed interval searched (units of ``w_r``).
    seed : float
        Grid speed with the largest growth rate; the bounded search covers
        ``seed +- 0.05 (hi - lo)`` within ``[lo, hi]``.

    Returns
    -------
    omega : float
        Speed of the largest growth rate.
    growth : float
        That growth rate, per ``w_r``.
    root : complex
        The worst root there, in the polynomial's own frame (:func:`worst_root`).
    """
    from scipy.optimize import minimize_scalar

    width = hi - lo
    a = max(lo, seed - 0.05 * width)
    b = min(hi, seed + 0.05 * width)
    f = lambda om: -_growth_scalar(poly, om)  # noqa: E731
    best_om, best = seed, -f(seed)
    if b > a:
        res = minimize_scalar(f, bounds=(a, b), method="bounded", options={"xatol": 1e-10 * max(1.0, b)})
        if -res.fun > best:
            best_om, best = float(res.x), float(-res.fun)
    return best_om, best, worst_root(poly, best_om)
