"""Energies and Lagrange's equations in fixed coordinates (report eqs. 15-24).

The pylon moves as ``z_f = x + i y``; blade ``k`` sits at azimuth
``psi_k = omega t + phi_k`` with lag angle ``beta_k``.  Its centre of mass is
``Z_k = z_f + (a + b e^{i beta_k}) e^{i psi_k}`` (eq. 15).  The equations are
formed for one generic blade; :mod:`coleman.symbolic.multiblade` sums them.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .symbols import B_a, B_beta, B_x, B_y, I, K_beta, K_x, K_y, a, b, m_b, m_x, m_y, omega, r, t

__all__ = ["FixedFrameEquations", "fixed_frame_equations", "linearise"]

phi = sp.Symbol("phi", real=True)            # azimuth offset of the generic blade
psi = omega * t + phi
x = sp.Function("x", real=True)(t)
y = sp.Function("y", real=True)(t)
beta = sp.Function("beta", real=True)(t)
_eps = sp.Symbol("epsilon")


def _abs2(z: sp.Expr) -> sp.Expr:
    """``|z|^2`` for an expression in real symbols and real functions of time.

    Conjugation is ``i -> -i``, which is exact here because every other symbol
    and function is real; it avoids sympy's unevaluated ``re``/``im`` of
    derivatives.
    """
    return sp.expand(sp.expand(z) * sp.expand(z).subs(sp.I, -sp.I))


def blade_kinetic_energy() -> sp.Expr:
    """Translational plus rotational kinetic energy of one blade (eqs. 17-18)."""
    zf = x + sp.I * y
    Zk = zf + (a + b * sp.exp(sp.I * beta)) * sp.exp(sp.I * psi)
    return sp.Rational(1, 2) * m_b * _abs2(sp.diff(Zk, t)) + sp.Rational(1, 2) * m_b * r**2 * (
        omega + sp.diff(beta, t)
    ) ** 2


def pylon_kinetic_energy() -> sp.Expr:
    """``1/2 (m_x xdot^2 + m_y ydot^2)`` (eq. 19), blades excluded."""
    return sp.Rational(1, 2) * (m_x * sp.diff(x, t) ** 2 + m_y * sp.diff(y, t) ** 2)


def potential_energy_pylon() -> sp.Expr:
    """``1/2 (K_x x^2 + K_y y^2)`` (eq. 20)."""
    return sp.Rational(1, 2) * (K_x * x**2 + K_y * y**2)


def potential_energy_blade() -> sp.Expr:
    """``1/2 K_beta beta^2`` for one blade (eq. 20)."""
    return sp.Rational(1, 2) * K_beta * beta**2


def dissipation_pylon() -> sp.Expr:
    """Pylon dampers and the rotating-shaft damper ``B_a`` (eq. 21)."""
    zf = x + sp.I * y
    rel = sp.diff(zf, t) - sp.I * omega * zf
    return sp.Rational(1, 2) * (B_x * sp.diff(x, t) ** 2 + B_y * sp.diff(y, t) ** 2 + B_a * _abs2(rel))


def dissipation_blade() -> sp.Expr:
    """``1/2 B_beta betadot^2`` for one blade (eq. 21)."""
    return sp.Rational(1, 2) * B_beta * sp.diff(beta, t) ** 2


def _lagrange(L: sp.Expr, F: sp.Expr, q: sp.Expr) -> sp.Expr:
    qd = sp.diff(q, t)
    return sp.diff(sp.diff(L, qd), t) - sp.diff(L, q) + sp.diff(F, qd)


def linearise(expr: sp.Expr) -> sp.Expr:
    """First-order part of ``expr`` in the small motions ``x, y, beta``.

    Zeroth-order terms (the steady centrifugal force of one blade on the hub)
    are dropped: for ``n >= 2`` equally spaced blades they sum to zero.
    """
    small = {x: _eps * x, y: _eps * y, beta: _eps * beta}
    e = expr.subs(small).doit()
    return sp.expand(sp.diff(e, _eps).subs(_eps, 0))


@dataclass(frozen=True)
class FixedFrameEquations:
    """Linearised Lagrange equations of the pylon and one generic blade.

    Attributes
    ----------
    pylon_x, pylon_y : sympy.Expr
        Pylon equations without the blades, plus the contribution of the generic
        blade (to be summed over blades).
    blade_part_x, blade_part_y : sympy.Expr
        The generic blade's contribution to the x and y equations.
    blade : sympy.Expr
        The lag equation of the generic blade.
    """

    pylon_x: sp.Expr
    pylon_y: sp.Expr
    blade_part_x: sp.Expr
    blade_part_y: sp.Expr
    blade: sp.Expr


def fixed_frame_equations() -> FixedFrameEquations:
    """Form Lagrange's equations in fixed coordinates (eq. 24, before summation).

    The energies are eqs. 17-21 with ``I = m_b (b^2 + r^2)`` substituted
    afterwards.
    """
    Tb = blade_kinetic_energy()
    Lb = Tb - potential_energy_blade()
    Fb = dissipation_blade()
    Lp = pylon_kinetic_energy() - potential_energy_pylon()
    Fp = dissipation_pylon()
    sub_I = {r**2: I / m_b - b**2}

    def lin(e: sp.Expr) -> sp.Expr:
        return sp.expand(linearise(e).subs(sub_I))

    return FixedFrameEquations(
        pylon_x=lin(_lagrange(Lp, Fp, x)),
        pylon_y=lin(_lagrange(Lp, Fp, y)),
        blade_part_x=lin(_lagrange(Lb, 0, x)),
        blade_part_y=lin(_lagrange(Lb, 0, y)),
        blade=lin(_lagrange(Lb, Fb, beta)),
    )
