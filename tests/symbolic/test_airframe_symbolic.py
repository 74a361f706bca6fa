"""The airframe-mode determinant (docs/airframe_modes.md) against the symbolic derivation of eq. 31.

* the blade entries the airframe model uses (``L_pm``, the couplings ``-A3 w^2`` and ``-w^2``, the
  blades' hub mass and the shaft damper ``X_pm``) are those of :func:`characteristic_matrix`,
  with the pylon written as two modes ``hub_x = 1``, ``hub_y = 1``;
* the closed form ``l Delta + S (H_+ + H_-) + Sigma R`` of :mod:`coleman.core.airframe` is the
  determinant of the ``(N + 2)``-square matrix, as an identity in free symbols (``N = 2``; for
  ``N = 3`` with integer hub shapes, the rest free).
"""

import pytest
import sympy as sp

from coleman.symbolic import symbols as S
from coleman.symbolic.determinant import characteristic_matrix

w, om = S.w, S.omega
e = sp.Symbol("e", positive=True)


def _entries():
    nu2 = S.A2 + S.A1 * om**2
    Lp = nu2 - (w - om) ** 2 + sp.I * S.lambda_beta * (w - om)
    Lm = nu2 - (w + om) ** 2 + sp.I * S.lambda_beta * (w + om)
    Xp = -e * w**2 + sp.I * S.lambda_a * (w - om)
    Xm = -e * w**2 + sp.I * S.lambda_a * (w + om)
    return Lp, Lm, Xp, Xm


def test_blade_entries_are_those_of_eq_31():
    M = characteristic_matrix()
    Lp, Lm, Xp, Xm = _entries()
    # the pylon as two modes without the blades (masses 1 - e and mu - e in units of M_x)
    dx = 1 - (1 - e) * w**2 + sp.I * S.lambda_x * w
    dy = S.s - (S.mu - e) * w**2 + sp.I * S.mu * S.lambda_y * w
    expected = sp.Matrix([
        [(dx + dy) / 2 + Xp, (dx - dy) / 2, -S.A3 * w**2, 0],
        [(dx - dy) / 2, (dx + dy) / 2 + Xm, 0, -S.A3 * w**2],
        [-w**2, 0, Lp, 0],
        [0, -w**2, 0, Lm],
    ])
    diff = (M - expected).applyfunc(lambda x: sp.simplify(sp.expand(x)))
    assert diff == sp.zeros(4, 4)


@pytest.mark.parametrize("N, shapes", [(2, None), (3, ((1, 0), (2, -3), (-1, 5)))])
def test_closed_form_is_the_determinant(N, shapes):
    """Free symbols for the hub shapes with two modes; integer shapes (and free everything else) with more."""
    d = sp.symbols(f"d0:{N}")
    if shapes is None:
        a = sp.symbols(f"a0:{N}", real=True)
        b = sp.symbols(f"b0:{N}", real=True)
    else:
        a, b = (tuple(sp.Integer(v[i]) for v in shapes) for i in (0, 1))
    Lp, Lm, Xp, Xm, A3 = sp.symbols("Lp Lm Xp Xm A3")
    p = [a[j] + sp.I * b[j] for j in range(N)]
    pc = [a[j] - sp.I * b[j] for j in range(N)]
    P = sp.zeros(N + 2, N + 2)
    for j in range(N):
        P[j, j] += d[j]
        for k in range(N):
            P[j, k] += sp.Rational(1, 2) * (pc[j] * Xp * p[k] + p[j] * Xm * pc[k])
        P[j, N] = -sp.Rational(1, 2) * pc[j] * A3 * w**2
        P[j, N + 1] = -sp.Rational(1, 2) * p[j] * A3 * w**2
    for k in range(N):
        P[N, k], P[N + 1, k] = -w**2 * p[k], -w**2 * pc[k]
    P[N, N], P[N + 1, N + 1] = Lp, Lm
    det = sp.expand(P.det(method="berkowitz"))

    def prod(idx):
        return sp.Mul(*[d[m] for m in range(N) if m not in idx])

    Delta = prod(())
    Sv = sp.Rational(1, 2) * sum((a[j] ** 2 + b[j] ** 2) * prod((j,)) for j in range(N))
    Sigma = sum((a[j] * b[k] - b[j] * a[k]) ** 2 * prod((j, k)) for j in range(N) for k in range(j + 1, N))
    ell = Lp * Lm
    H = ell * (Xp + Xm) - A3 * w**4 * (Lp + Lm)
    R = ell * Xp * Xm - A3 * w**4 * (Xp * Lp + Xm * Lm) + A3**2 * w**8
    assert sp.expand(det - (ell * Delta + Sv * H + Sigma * R)) == 0
