"""Summation over equally spaced blades and Coleman's complex variables.

For ``n >= 3`` equal, equally spaced blades ``sum_k e^{i m psi_k} = 0`` for
``m = +-1, +-2``, and the lag angles enter the pylon equations only through

    zeta_1 = (i b / n) sum_k beta_k e^{i psi_k},

the complex displacement of the blades' common centre of mass caused by lag.
Summing ``e^{+i psi_k}`` times the blade equations gives the ``zeta_1``
equation and ``e^{-i psi_k}`` its conjugate (report eqs. 22-26).
"""

from __future__ import annotations

import sympy as sp

from .energies import beta, phi, x, y
from .symbols import b, n, omega, t

__all__ = ["zeta", "zetabar", "z", "zbar", "blade_sum", "complex_pylon_equations"]

zeta = sp.Function("zeta")(t)
zetabar = sp.Function("zetabar")(t)
z = sp.Function("z")(t)
zbar = sp.Function("zbar")(t)
_Psi = sp.Symbol("Psi", real=True)
_E = sp.Symbol("E")

_PYLON = [sp.diff(q, t, k) for q in (x, y) for k in range(3)]
_BLADE = [sp.diff(beta, t, k) for k in range(3)]


def _weighted_beta_sum(order: int, sign: int) -> sp.Expr:
    """``sum_k d^order beta_k/dt^order e^{sign i psi_k}`` in terms of zeta_1."""
    base = n / (sp.I * b) * zeta if sign > 0 else -n / (sp.I * b) * zetabar
    # d/dt sum(beta e^{i s psi}) = sum(betadot e^{i s psi}) + i s omega sum(beta e^{i s psi})
    sums = [base]
    for _ in range(order):
        sums.append(sp.diff(sums[-1], t) - sign * sp.I * omega * sums[-1])
    return sums[order]


def _fourier_terms(expr: sp.Expr):
    e = sp.expand(expr.subs(phi, _Psi - omega * t))
    e = sp.expand(e.subs(sp.exp(sp.I * _Psi), _E))
    for term in sp.Add.make_args(e):
        coeff, m = term.as_coeff_exponent(_E)
        yield coeff, int(m)


def blade_sum(expr: sp.Expr, weight: int = 0) -> sp.Expr:
    """Sum ``expr * e^{i weight psi_k}`` over ``n >= 3`` equally spaced blades.

    Parameters
    ----------
    expr : sympy.Expr
        Linear in the pylon and generic-blade coordinates, with coefficients
        that are trigonometric polynomials in ``psi``.
    weight : int
        Harmonic multiplying ``expr`` before the sum.

    Raises
    ------
    ValueError
        If a term cannot be expressed with ``zeta_1`` (a harmonic the
        ``n >= 3`` summation rules do not cover).
    """
    out = sp.Integer(0)
    for coeff, m in _fourier_terms(expr):
        m += weight
        done = False
        for q in _PYLON:
            c = coeff.coeff(q)
            if c != 0:
                if abs(m) > 2:
                    raise ValueError(f"harmonic {m} on a pylon term needs n > {abs(m)}")
                out += n * c * q if m == 0 else 0
                done = True
                break
        if done:
            continue
        for order, q in enumerate(_BLADE):
            c = coeff.coeff(q)
            if c != 0:
                if abs(m) != 1:
                    raise ValueError(f"blade term with harmonic {m} does not couple through zeta_1")
                out += c * _weighted_beta_sum(order, m)
                done = True
                break
        if not done and coeff != 0:
            raise ValueError(f"term {coeff} is not linear in the coordinates")
    return sp.expand(out.doit())


def complex_pylon_equations(eq_x: sp.Expr, eq_y: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Combine ``eq_x +- i eq_y`` and rewrite ``x, y`` with ``z_f`` and its conjugate."""
    to_z = {x: (z + zbar) / 2, y: (z - zbar) / (2 * sp.I)}
    plus = sp.expand((eq_x + sp.I * eq_y).subs(to_z).doit())
    minus = sp.expand((eq_x - sp.I * eq_y).subs(to_z).doit())
    return plus, minus
