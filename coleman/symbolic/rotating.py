"""Individual blades in rotating coordinates on an isotropic pylon (report eqs. 33-38).

Any rotor on an isotropic pylon has constant coefficients in coordinates that
rotate with the shaft.  This module derives them for a concrete number of
blades with real coordinates only: the hub displacement ``(xi, eta)`` in the
rotating frame and every blade's lag angle.  No complex multiblade variables
are used, so for ``n >= 3`` it is an independent check on eq. 33; for
``n = 1, 2`` it is the report's two-blade theory (eq. 38).

For ``n = 1`` the blade's steady centrifugal force is taken as balanced (a
counterweight whose mass is part of the pylon mass), so the linearisation is
about the centred hub, as for ``n >= 2``.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import symbols as S
from .energies import _abs2

__all__ = ["rotating_matrix", "rotating_polynomial", "shaft_critical_factors"]


@lru_cache(maxsize=None)
def rotating_matrix(n_blades: int) -> sp.Matrix:
    """Nondimensional ``(2 + n) x (2 + n)`` matrix in the rotating whirl ``w_a``.

    Coordinates: ``xi, eta`` (hub, rotating frame, ``xi`` along blade 0), then
    ``beta_0 .. beta_{n-1}``; solution ``q = C e^{i w_a t}``.  The pylon is
    isotropic (``s = mu = 1``, ``lambda_y = lambda_x``); its fixed-frame damper
    acts on ``zdot_f`` and the shaft damper on the velocity relative to the
    rotating frame (eq. 21).

    Scaling: pylon rows divided by ``M_x w_r^2``, blade rows by ``I w_r^2`` and
    blade columns multiplied by ``m_b b / I``.
    """
    t, om = S.t, S.omega
    xi = sp.Function("xi", real=True)(t)
    eta = sp.Function("eta", real=True)(t)
    betas = [sp.Function(f"beta{k}", real=True)(t) for k in range(n_blades)]
    rot = sp.exp(sp.I * om * t)
    zr = xi + sp.I * eta
    zf = zr * rot
    T = sp.Rational(1, 2) * S.m_x * _abs2(sp.diff(zf, t))
    V = sp.Rational(1, 2) * S.K_x * _abs2(zr)
    F = sp.Rational(1, 2) * (S.B_x * _abs2(sp.diff(zf, t)) + S.B_a * _abs2(sp.diff(zr, t)))
    for k, bk in enumerate(betas):
        ek = sp.cos(2 * sp.pi * k / n_blades) + sp.I * sp.sin(2 * sp.pi * k / n_blades)
        Zk = rot * (zr + (S.a + S.b * sp.exp(sp.I * bk)) * ek)
        T += sp.Rational(1, 2) * S.m_b * _abs2(sp.diff(Zk, t))
        T += sp.Rational(1, 2) * S.m_b * S.r**2 * (om + sp.diff(bk, t)) ** 2
        V += sp.Rational(1, 2) * S.K_beta * bk**2
        F += sp.Rational(1, 2) * S.B_beta * sp.diff(bk, t) ** 2
    L = sp.expand(T - V)
    coords = [xi, eta, *betas]
    eps = sp.Symbol("epsilon")
    small = {q: eps * q for q in coords}
    C = sp.symbols(f"C0:{len(coords)}")
    ansatz = {q: c * sp.exp(sp.I * S.w * t) for q, c in zip(coords, C)}
    c_beta = S.m_b * S.b / S.I
    rows = []
    for i, q in enumerate(coords):
        qd = sp.diff(q, t)
        eq = sp.diff(sp.diff(L, qd), t) - sp.diff(L, q) + sp.diff(F, qd)
        eq = sp.diff(eq.subs(small).doit(), eps).subs(eps, 0)
        eq = sp.expand(sp.simplify(eq.subs(ansatz).doit() * sp.exp(-sp.I * S.w * t)))
        eq = eq.subs(S.r**2, S.I / S.m_b - S.b**2)
        scale = S.M_x * S.w_r**2 if i < 2 else S.I * S.w_r**2 * c_beta
        row = []
        for j, c in enumerate(C):
            e = sp.expand(eq).coeff(c) * (c_beta if j >= 2 else 1) / scale
            e = S.to_nondimensional(e.subs({S.m_y: S.m_x, S.K_y: S.K_x, S.B_y: S.B_x}))
            e = e.subs({S.mu: 1, S.n: n_blades})
            row.append(sp.factor(sp.simplify(e)))
        rows.append(row)
    return sp.Matrix(rows)


@lru_cache(maxsize=None)
def rotating_polynomial(n_blades: int) -> sp.Poly:
    """Characteristic polynomial in ``w_a`` for ``n_blades`` on an isotropic pylon."""
    det = sp.expand(rotating_matrix(n_blades).det(method="berkowitz"))
    return sp.Poly(det, S.w)


def shaft_critical_factors(n_blades: int) -> list[sp.Expr]:
    """Factors of the undamped ``w_a = 0`` determinant in ``omega`` (eq. 38 for ``n = 2``).

    Each factor is written with ``nu2 = A2 + A1 omega^2``.  For one and two
    blades their roots bound the shaft-critical (divergence) range.
    """
    undamped = {S.lambda_x: 0, S.lambda_beta: 0, S.lambda_a: 0}
    d0 = sp.factor(rotating_polynomial(n_blades).as_expr().subs(undamped).subs(S.w, 0))
    d0 = d0.subs(S.A2, S.nu2 - S.A1 * S.omega**2)
    return [sp.factor(sp.expand(f)) for f, _ in sp.factor_list(sp.expand(d0))[1]]
