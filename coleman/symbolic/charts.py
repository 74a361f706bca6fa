"""Symbolic ingredients of the stability charts (report Figs. 4-6, 11).

Without damping, and with ``mu = 1``, the characteristic equation depends only
on ``(w, omega, nu^2, A3)`` for each stiffness ratio (the report's reason the
charts are universal).  For ``s = 1`` it is eq. 32's factor; for ``s = inf``
the ``s``-coefficient ``D1`` of eq. 31; for ``s = 0`` the ``s``-free part
``D0`` divided by the free-drift factor ``w^2``.

Boundaries of the self-excited regions are double roots in ``w``: ``P = 0``
and ``dP/dw = 0``.  Eliminating ``nu^2`` with a resultant leaves, for each
chosen ``w`` (the report's indirect method), a polynomial in ``omega`` whose
real roots are exact boundary points.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import symbols as S
from .determinant import characteristic_polynomial, isotropic_factor

__all__ = ["chart_polynomial", "boundary_resultant", "CHART_CASES"]

CHART_CASES = ("iso", "inf", "zero")
_UNDAMPED = {S.lambda_x: 0, S.lambda_y: 0, S.lambda_beta: 0, S.lambda_a: 0, S.mu: 1}


@lru_cache(maxsize=None)
def chart_polynomial(case: str) -> sp.Expr:
    """Undamped characteristic polynomial in ``(w, omega, nu2, A3)`` for ``case``.

    ``case`` is ``"iso"`` (``s = 1``, eq. 32), ``"inf"`` or ``"zero"``.
    """
    if case == "iso":
        P = isotropic_factor().subs(_UNDAMPED)
    else:
        full = sp.expand(characteristic_polynomial().as_expr().subs(_UNDAMPED))
        P = full.coeff(S.s, 1) if case == "inf" else sp.cancel(full.coeff(S.s, 0) / S.w**2)
    P = sp.expand(sp.expand(P).subs(S.A2, S.nu2 - S.A1 * S.omega**2))
    if S.A1 in P.free_symbols:
        raise AssertionError("chart polynomial depends on A1 apart from nu^2")
    return P


@lru_cache(maxsize=None)
def boundary_resultant(case: str) -> sp.Expr:
    """The factor of ``Res_nu2(P, dP/dw)`` that contains ``omega`` (the others depend on ``w`` only)."""
    P = chart_polynomial(case)
    R = sp.resultant(sp.Poly(P, S.nu2), sp.Poly(sp.diff(P, S.w), S.nu2))
    R = R.as_expr() if isinstance(R, sp.Poly) else R
    factors = [f for f, _ in sp.factor_list(sp.expand(R))[1] if S.omega in f.free_symbols]
    if len(factors) != 1:
        raise AssertionError(f"expected one omega-dependent factor, got {factors}")
    return sp.expand(factors[0])
