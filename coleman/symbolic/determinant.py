"""Coleman's characteristic determinant (report eqs. 26-33).

The four complex equations in ``z_f, conj(z_f), zeta_1, conj(zeta_1)`` are
solved by the elliptic whirl ``q = C e^{i w_f t}`` (eq. 27, with the
conjugate coordinates treated as independent), giving a 4x4 matrix whose
determinant is the characteristic equation (eq. 31).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import symbols as S
from .energies import fixed_frame_equations
from .multiblade import blade_sum, complex_pylon_equations, z, zbar, zeta, zetabar

__all__ = [
    "physical_matrix",
    "characteristic_matrix",
    "characteristic_polynomial",
    "isotropic_factor",
    "rotating_frame_polynomial",
    "locked_hinge_polynomial",
]

COORDINATES = (z, zbar, zeta, zetabar)


def _whirl_ansatz(eq: sp.Expr, coords=COORDINATES) -> list[sp.Expr]:
    """Row of coefficients of ``C_j`` after ``q_j = C_j e^{i w t}``."""
    Cs = sp.symbols(f"C0:{len(coords)}")
    sub = {q: c * sp.exp(sp.I * S.w * S.t) for q, c in zip(coords, Cs)}
    e = sp.expand(sp.simplify(eq.subs(sub).doit() * sp.exp(-sp.I * S.w * S.t)))
    return [sp.expand(e.coeff(c)) for c in Cs]


@lru_cache(maxsize=None)
def physical_matrix() -> sp.Matrix:
    """The 4x4 matrix of eq. 28-31 in physical parameters.

    Rows: the ``z_f`` and ``conj(z_f)`` pylon equations, then the ``zeta_1``
    and ``conj(zeta_1)`` lag equations.  Columns: ``z_f, conj(z_f), zeta_1,
    conj(zeta_1)``.  ``w`` is the fixed-frame whirl speed ``w_f``.
    """
    eqs = fixed_frame_equations()
    ex = eqs.pylon_x + blade_sum(eqs.blade_part_x)
    ey = eqs.pylon_y + blade_sum(eqs.blade_part_y)
    pz, pzbar = complex_pylon_equations(ex, ey)
    lz, lzbar = blade_sum(eqs.blade, +1), blade_sum(eqs.blade, -1)
    to_z = {
        sp.Function("x", real=True)(S.t): (z + zbar) / 2,
        sp.Function("y", real=True)(S.t): (z - zbar) / (2 * sp.I),
    }
    lz = sp.expand(lz.subs(to_z).doit())
    lzbar = sp.expand(lzbar.subs(to_z).doit())
    return sp.Matrix([_whirl_ansatz(e) for e in (pz, pzbar, lz, lzbar)])


@lru_cache(maxsize=None)
def characteristic_matrix() -> sp.Matrix:
    """Nondimensional 4x4 matrix (eq. 31) in ``w, omega, A1, A2, A3, s, mu`` and the lambdas.

    Scaling (rows and columns by nonzero constants, which leaves the roots
    unchanged): the pylon rows are divided by ``M_x w_r^2``; each lag row by
    minus the ``w^2`` coefficient of its diagonal entry; the lag columns are
    multiplied by ``m_b b^2 / (2 I)``, which makes the lag equations' coupling
    to the hub unity and leaves ``A3`` on the pylon rows.
    """
    P = physical_matrix()
    c = S.m_b * S.b**2 / (2 * S.I)
    rows = []
    for i in range(4):
        row = [P[i, j] * (c if j >= 2 else 1) for j in range(4)]
        if i < 2:
            scale = S.M_x * S.w_r**2
        else:
            scale = -sp.expand(P[i, i]).coeff(S.w, 2) * c * S.w_r**2
        rows.append([sp.factor(sp.simplify(S.to_nondimensional(e / scale))) for e in row])
    return sp.Matrix(rows)


@lru_cache(maxsize=None)
def characteristic_polynomial() -> sp.Poly:
    """``det`` of :func:`characteristic_matrix` as a polynomial in ``w_f`` (eq. 31)."""
    det = sp.expand(characteristic_matrix().det(method="berkowitz"))
    return sp.Poly(det, S.w)


def isotropic_factor() -> sp.Expr:
    """The 2x2 factor that remains for an isotropic pylon (eq. 32).

    Isotropy is ``s = 1, mu = 1, lambda_y = lambda_x``; the matrix is then block
    diagonal in ``(z_f, zeta_1)`` and ``(conj z_f, conj zeta_1)``.
    """
    M = characteristic_matrix().subs({S.s: 1, S.mu: 1, S.lambda_y: S.lambda_x})
    off = [M[0, 1], M[0, 3], M[2, 1], M[2, 3], M[1, 0], M[1, 2], M[3, 0], M[3, 2]]
    if any(sp.simplify(e) != 0 for e in off):
        raise AssertionError("isotropic matrix is not block diagonal")
    return sp.expand(M[0, 0] * M[2, 2] - M[0, 2] * M[2, 0])


def rotating_frame_polynomial() -> sp.Expr:
    """Eq. 33: the characteristic polynomial in the rotating-frame whirl ``w_a = w_f - omega``.

    Returned as an expression in ``w`` standing for ``w_a``.
    """
    return sp.expand(characteristic_polynomial().as_expr().subs(S.w, S.w + S.omega))


def locked_hinge_polynomial() -> sp.Expr:
    """Locked hinges (eqs. 1-10): a flywheel of mass ``M`` on a flexible shaft.

    Derived from the same pylon energies with ``beta_k = 0``, an isotropic
    pylon of total mass ``M``, stiffness ``K``, fixed-frame damping ``B_f``
    and rotating damping ``B_a``.  Returns the ``z_f`` factor in physical
    symbols ``M, K, B_f, B_a, omega, w``.
    """
    from .energies import dissipation_pylon, linearise, pylon_kinetic_energy, potential_energy_pylon, x, y

    M, K, B_f = sp.symbols("M K B_f", positive=True)
    sub = {S.m_x: M, S.m_y: M, S.K_x: K, S.K_y: K, S.B_x: B_f, S.B_y: B_f}
    L = (pylon_kinetic_energy() - potential_energy_pylon()).subs(sub)
    F = dissipation_pylon().subs(sub)

    def lag(q):
        qd = sp.diff(q, S.t)
        return linearise(sp.diff(sp.diff(L, qd), S.t) - sp.diff(L, q) + sp.diff(F, qd))

    pz, _ = complex_pylon_equations(lag(x), lag(y))
    row = _whirl_ansatz(pz, (z, zbar))
    if row[1] != 0:
        raise AssertionError("locked-hinge z_f equation couples to its conjugate")
    return sp.expand(row[0])
