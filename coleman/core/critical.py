"""Critical speeds located by root-finding (never to grid resolution).

* Shaft-critical speeds: real roots in ``omega`` of the undamped determinant at
  ``w_a = 0`` (eq. 39 for an isotropic pylon, eq. 38 for two blades),
  polished by Newton's method.
* Point E: real roots of the undamped determinant at ``w_f = 0``.

The ends of unstable ranges are in :mod:`coleman.core.range_ends`, the
stability verdict in :mod:`coleman.core.verdict` (see ``docs/theory.md``).
"""

from __future__ import annotations

import math

import numpy as np
from .polynomial import CharacteristicPolynomial, _horner

__all__ = ["real_roots_in", "shaft_critical_speeds", "point_e_speeds"]


def _newton_poly(c: np.ndarray, x: float) -> float:
    dc = np.polyder(c).tolist()
    c = c.tolist()
    x = float(x)
    for _ in range(60):
        d = _horner(dc, x)
        if d == 0:
            break
        step = _horner(c, x) / d
        x -= step
        if abs(step) <= 1e-16 * max(1.0, abs(x)):
            break
    return float(x)


def real_roots_in(coeffs: np.ndarray, lo: float, hi: float) -> list[float]:
    """Real roots of a real polynomial in ``(lo, hi]``, polished by Newton.

    A leading coefficient below ``1e-8`` of the largest is handled through
    the reversed polynomial (roots ``1 / y``), so the finite roots survive it.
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
    if abs(c[0]) < 1e-8 * np.max(np.abs(c)) and c[-1] != 0:
        # a negligible leading coefficient puts entries ~1/c0 in the companion matrix and
        # loses the finite roots: take the reciprocals of the reversed polynomial's roots
        y = np.roots(c[::-1])
        z = 1.0 / y[y != 0]
    else:
        z = np.roots(c)
    z = np.sort_complex(z[np.abs(z.imag) <= 1e-5 * (1 + np.abs(z))])
    clusters: list[list[complex]] = []
    for r in z:
        if clusters and abs(r - clusters[-1][-1]) <= 1e-5 * (1 + abs(r)):
            clusters[-1].append(r)
        else:
            clusters.append([r])
    out: list[float] = []
    terms, scale = c.tolist(), 1e-8 * float(np.sum(np.abs(c)))
    for cl in clusters:
        centre = complex(cl[0] if len(cl) == 1 else np.mean(cl))
        if abs(centre.imag) > 1e-7 * (1 + abs(centre)):
            continue
        cm = c
        for _ in range(len(cl) - 1):
            cm = np.polyder(cm)
        x = _newton_poly(cm, centre.real)
        if lo < x <= hi and abs(_horner(terms, x)) <= scale * max(1.0, abs(x)) ** (c.size - 1):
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
    own = getattr(poly, "shaft_critical_speeds", None)  # a polynomial that locates them itself (airframe modes)
    if own is not None:
        return own(omega_max)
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
    if poly.rotor.blades < 3 or getattr(poly.rotor, "s", None) == 0.0:  # a ModalRotor has no s
        return []
    # every positive one, once per polynomial (the range ends ask again near each end); the Newton
    # polish of real_roots_in does not depend on the interval, so this is its answer on (0, omega_max]
    memo = poly.__dict__
    if "_point_e_all" not in memo:
        memo["_point_e_all"] = real_roots_in(poly.point_e_polynomial(), 0.0, math.inf)
    return [w for w in memo["_point_e_all"] if w <= omega_max]
