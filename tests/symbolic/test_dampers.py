"""The inter-blade damper derivation (docs/theory.md, "Lag damper attachments") against hand results."""

import pytest
import sympy as sp

from coleman.symbolic import dampers as D
from coleman.symbolic.symbols import a


@pytest.mark.parametrize("n", [3, 4, 5, 6, 7, 8])
def test_cyclic_modes_see_four_sin_squared(n):
    collective, cyclic = D.multiblade_factor(n, 1)
    assert collective == 0
    assert sp.simplify(cyclic - 4 * sp.sin(sp.pi / n) ** 2) == 0


@pytest.mark.parametrize("n", [5, 6, 7, 8])
def test_second_blade_dampers_see_four_sin_squared_of_twice_the_angle(n):
    collective, cyclic = D.multiblade_factor(n, 2)
    assert collective == 0
    assert sp.simplify(cyclic - 4 * sp.sin(2 * sp.pi / n) ** 2) == 0


def test_pair_matrix_is_the_relative_rate_damper():
    C = D.C_damper
    assert D.pair_matrix() == sp.Matrix([[C, -C], [-C, C]])


def test_lag_damping_matrix_is_circulant_and_refuses_double_pairs():
    B, C = sp.symbols("B C")
    M = D.lag_damping_matrix(5, B, [C])
    assert M[0, 0] == B + 2 * C and M[0, 1] == -C and M[0, 4] == -C and M[0, 2] == 0
    with pytest.raises(ValueError, match="needs n > 4"):
        D.lag_damping_matrix(4, B, [0, C])


def test_geometric_coefficient_by_hand():
    """C = c (R - a)^2 cos^2(theta / 2): the chord rotates by theta/2 from each blade's tangent."""
    coefficient, gain = D.geometric_coefficient()
    expected = D.c_linear * (D.R_attach - a) ** 2 * sp.cos(D.theta / 2) ** 2
    assert sp.simplify(coefficient - expected) == 0
    assert sp.simplify(gain - (D.R_attach - a) * sp.cos(D.theta / 2)) == 0
