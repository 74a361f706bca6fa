"""Lag dampers between blades: their dissipation function and what it does to the equations.

docs/theory.md, "Lag damper attachments".  Three attachments are modelled:

* hub to blade (the report's ``B_beta``, eq. 21): ``F = 1/2 B_beta sum_k betadot_k^2``;
* blade ``k`` to blade ``k + 1`` (an inter-blade damper, rotational coefficient
  ``C_1``) and blade ``k`` to blade ``k + 2`` (``C_2``, ``n >= 5``):
  ``F = 1/2 C_j sum_k (betadot_{k+j} - betadot_k)^2`` (indices mod ``n``).

:func:`lag_damping_matrix` forms the lag-rate Hessian of ``F`` for a given
``n``; :func:`multiblade_factor` shows that for equal, equally spaced blades
it acts on the cyclic lag modes (the ones that move the hub, ``zeta_1``) as a
hub-to-blade damper ``4 sin^2(pi j / n) C_j`` and on the collective mode not at
all.  :func:`geometric_coefficient` derives ``C_j`` from a linear damper of
coefficient ``c`` [N s/m] attached at radius ``R`` on both blades, by
linearising the damper's length about ``beta = 0``.
"""

from __future__ import annotations

import sympy as sp

from .symbols import a

__all__ = ["C_damper", "c_linear", "R_attach", "theta", "pair_dissipation", "pair_matrix", "lag_damping_matrix",
           "multiblade_factor", "geometric_coefficient"]

C_damper = sp.Symbol("C_d", nonnegative=True)      # rotational coefficient [N m s/rad]
c_linear = sp.Symbol("c_d", nonnegative=True)      # linear damper coefficient [N s/m]
R_attach = sp.Symbol("R_d", positive=True)         # attachment radius from the rotor axis [m]
theta = sp.Symbol("theta", positive=True)          # azimuth between the two blades [rad]
_bd = sp.symbols("betadot_k betadot_j", real=True)


def pair_dissipation() -> sp.Expr:
    """``1/2 C (betadot_j - betadot_k)^2`` of one damper between blades ``k`` and ``j``."""
    return sp.Rational(1, 2) * C_damper * (_bd[1] - _bd[0]) ** 2


def pair_matrix() -> sp.Matrix:
    """Lag-rate Hessian of :func:`pair_dissipation` on ``[betadot_k, betadot_j]``: ``C [[1, -1], [-1, 1]]``.

    Its product with the lag rates is the damper's generalised force on the
    two lag equations (Lagrange, ``dF / dbetadot``).
    """
    return sp.hessian(pair_dissipation(), _bd)


def lag_damping_matrix(blades: int, hub: sp.Expr = sp.Symbol("B_beta"), interblade=(sp.Symbol("C_1"),)) -> sp.Matrix:
    """Lag-rate Hessian of the lag dampers' dissipation function for ``blades`` equal blades.

    Parameters
    ----------
    blades : int
        ``n >= 3`` (with a damper between blades ``k`` and ``k + j`` for every
        ``j`` of ``interblade``, ``n > 2 j`` so that no pair is counted twice).
    hub : sympy.Expr
        Hub-to-blade coefficient ``B_beta``.
    interblade : sequence of sympy.Expr
        ``C_1, C_2, ...``: the coefficient of the dampers between blades
        ``k`` and ``k + j``.
    """
    bd = sp.symbols(f"betadot_0:{blades}", real=True)
    F = sp.Rational(1, 2) * hub * sum(v**2 for v in bd)
    for j, C in enumerate(interblade, start=1):
        if blades <= 2 * j:
            raise ValueError(f"a damper between blades k and k+{j} needs n > {2 * j}")
        F += sp.Rational(1, 2) * C * sum((bd[(k + j) % blades] - bd[k]) ** 2 for k in range(blades))
    return sp.hessian(F, bd)


def multiblade_factor(blades: int, step: int) -> tuple[sp.Expr, sp.Expr]:
    """What a damper between blades ``k`` and ``k + step`` does to the collective and cyclic lag modes.

    With ``n`` equal, equally spaced blades the lag damping matrix ``D`` of
    :func:`lag_damping_matrix` is circulant, so the blade harmonics
    ``v_k = e^{i m 2 pi k / n}`` are its eigenvectors.  The cyclic mode
    ``m = 1`` (the one in ``zeta_1``, eq. 26) is the only one that moves the
    hub.

    Returns
    -------
    collective, cyclic : sympy.Expr
        ``(D v)_0 / v_0`` for ``m = 0`` and ``m = 1`` with unit coefficient,
        simplified: ``0`` and ``4 sin^2(pi step / n)``; the function checks
        that ``v`` is an eigenvector (every row gives the same ratio).
    """
    C = sp.Symbol("C", positive=True)
    D = lag_damping_matrix(blades, sp.Integer(0), [0] * (step - 1) + [C])
    out = []
    for m in (0, 1):
        v = sp.Matrix([sp.exp(sp.I * 2 * sp.pi * m * k / blades) for k in range(blades)])
        ratios = [sp.simplify(sp.expand_complex(sp.expand((D * v)[k] / v[k] / C))) for k in range(blades)]
        if any(sp.simplify(r - ratios[0]) != 0 for r in ratios):
            raise AssertionError(f"harmonic {m} is not an eigenvector of the lag damping matrix")
        out.append(sp.simplify(ratios[0]))
    return out[0], out[1]


def geometric_coefficient() -> tuple[sp.Expr, sp.Expr]:
    """Rotational coefficient of a linear damper ``c`` attached at radius ``R`` on two blades.

    Blade ``k`` at azimuth 0 and blade ``j`` at azimuth ``theta``
    (``theta = 2 pi step / n``); the attachment points are
    ``P = a e^{i psi} + (R - a) e^{i (psi + beta)}`` (a point of the blade
    at distance ``R - a`` outboard of the lag hinge at radius ``a``).  The
    damper's force is ``c dL/dt`` along its length ``L = |P_j - P_k|``, so its
    dissipation function is ``1/2 c Ldot^2`` with, linearised about
    ``beta = 0``, ``Ldot = g_k betadot_k + g_j betadot_j``.

    Returns
    -------
    coefficient : sympy.Expr
        ``C = c g_j^2 = c (R - a)^2 cos^2(theta / 2)`` [N m s/rad]; the
        function checks that ``g_k = -g_j``, i.e. that the damper acts on
        the relative lag rate as :func:`pair_dissipation`.
    gain : sympy.Expr
        ``g_j = dL / dbeta_j`` at ``beta = 0``.
    """
    bk, bj = sp.symbols("beta_k beta_j", real=True)
    d = R_attach - a
    xk, yk = a + d * sp.cos(bk), d * sp.sin(bk)
    xj, yj = a * sp.cos(theta) + d * sp.cos(theta + bj), a * sp.sin(theta) + d * sp.sin(theta + bj)
    L2 = (xj - xk) ** 2 + (yj - yk) ** 2
    L0 = 2 * R_attach * sp.sin(theta / 2)          # L at beta = 0, > 0 for 0 < theta < 2 pi
    if sp.simplify(sp.trigsimp(L2.subs({bk: 0, bj: 0})) - L0**2) != 0:
        raise AssertionError("damper length at beta = 0")
    # dL/dbeta = d(L^2)/dbeta / (2 L)
    gk, gj = (sp.simplify(sp.trigsimp(sp.diff(L2, q).subs({bk: 0, bj: 0}) / (2 * L0))) for q in (bk, bj))
    if sp.simplify(gk + gj) != 0:
        raise AssertionError("a damper between equal radii does not act on the relative lag rate")
    return sp.simplify(c_linear * gj**2), gj
