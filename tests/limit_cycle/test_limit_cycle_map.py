"""The limit-cycle analysis: linear-law exactness, roots of the growth rate, and an independent check of a cycle.

The independent check re-derives a limit cycle's neutrality from the individual-blade equations in the
rotating frame (:meth:`coleman.floquet.BladedRotor.rotating_matrices`, a plain eigenproblem), not from
eq. 31, at the describing function's damping and the cycle's own lag frequency.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import scipy.linalg

from coleman.core.polynomial import CharacteristicPolynomial
from coleman.core.verdict import growth_rate
from coleman.errors import ParameterError
from coleman.floquet import BladedRotor
from coleman.io.rotor_file import load_rotor
from coleman.models import example_file, example_helicopter
from coleman.rotor.damper_law import ElastomericLaw, FrictionLaw, LinearLaw, ReliefValveLaw
from coleman.theory.limit_cycle import (equivalent_rotor, growth_at, limit_cycle_map, limit_cycles_at,
                                        mode_growth)

RPM = math.pi / 30


@pytest.fixture(scope="module")
def example():
    cfg = load_rotor(example_file("friction_damped"))
    return cfg.rotor, cfg.lag_damper_law


@pytest.mark.parametrize("rotor", [example_helicopter(), load_rotor(example_file("friction_damped")).rotor],
                         ids=["anisotropic", "isotropic"])
def test_linear_law_reproduces_the_linear_analysis_exactly(rotor):
    c = rotor.lag_damper
    plain = rotor.to_rotor()
    bare = replace(rotor, lag_damper=0.0)
    speeds = np.linspace(0.3, 2.5, 12) * plain.w_r
    expected = growth_rate(CharacteristicPolynomial(plain), speeds / plain.w_r) * plain.w_r
    for A in (1e-3, 0.05):
        got = [growth_at(bare, LinearLaw(c), s, A)[0] for s in speeds]
        assert got == expected.tolist(), A  # identical, not close
    m = limit_cycle_map(bare, LinearLaw(c), speeds, amplitude_points=4)
    assert not m.cycles and np.array_equal(m.growth, np.repeat(expected[:, None], 4, axis=1))


def test_limit_cycle_is_a_root_of_the_growth_rate(example):
    rotor, law = example
    for rpm in (150.0, 175.0, 210.0):
        cycles = limit_cycles_at(rotor, law, rpm * RPM)
        assert len(cycles) == 1 and not cycles[0].stable and cycles[0].slope > 0
        c = cycles[0]
        g, nu = growth_at(rotor, law, c.speed, c.amplitude)
        assert abs(g) < 1e-10, (rpm, g)
        assert nu == pytest.approx(c.frequency, rel=1e-12)
        assert growth_at(rotor, law, c.speed, 0.97 * c.amplitude)[0] < 0 < growth_at(rotor, law, c.speed,
                                                                                       1.03 * c.amplitude)[0]


def test_cycle_is_neutral_in_the_individual_blade_model(example):
    """At the cycle's (A, nu), the rotating-frame eigenproblem has a neutral mode whose lag frequency is nu."""
    rotor, law = example
    c = limit_cycles_at(rotor, law, 175 * RPM)[0]
    br = BladedRotor.from_physical(equivalent_rotor(rotor, law, c.amplitude, c.frequency))
    M, C, K = br.rotating_matrices(c.speed)
    N = br.dof
    lam = scipy.linalg.eigvals(np.block([[np.zeros((N, N)), np.eye(N)],
                                         [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]]))
    k = np.argmax(lam.real)
    assert abs(lam[k].real) < 1e-8
    assert abs(lam[k].imag) == pytest.approx(c.frequency, rel=1e-8)  # rotating frame: the lag frequency


def test_self_consistent_frequency(example):
    rotor, law = example
    g, nu = mode_growth(rotor, law, 170 * RPM, math.radians(2.0))
    w_r = rotor.reference_frequency
    k = int(np.argmax(g))
    # the equivalent rotor at that mode's frequency has a root with that growth and frequency
    nd = equivalent_rotor(rotor, law, math.radians(2.0), nu[k]).to_rotor()
    roots = CharacteristicPolynomial(nd).own_roots(np.array([170 * RPM / w_r]))[0]
    j = np.argmin(np.abs(-roots.imag * w_r - g[k]))
    assert -roots[j].imag * w_r == pytest.approx(g[k], abs=1e-10)
    assert abs(roots[j].real * w_r - 170 * RPM) == pytest.approx(nu[k], rel=1e-10)


def test_example_map(example):
    rotor, law = example
    m = limit_cycle_map(rotor, law, np.array([120.0, 175.0, 240.0]) * RPM)
    assert m.status == ("stable", "threshold", "stable")
    assert math.isnan(m.threshold[0]) and math.isnan(m.threshold[2])
    assert math.degrees(m.threshold[1]) == pytest.approx(1.7552, abs=5e-4)
    d = m.to_dict()
    assert d["thresholds"][1]["amplitude"]["deg"] == pytest.approx(math.degrees(m.threshold[1]))
    assert d["thresholds"][1]["speed"]["rpm"] == pytest.approx(175.0)
    assert d["limit_cycles"][0]["stability"] == "unstable"
    assert len(d["growth_per_s"]) == 3 and len(d["growth_per_s"][0]) == len(d["amplitudes"]["deg"])
    assert d["law"] == {"kind": "friction", "friction_moment": {"value": 60.0, "unit": "N*m"},
                        "regularisation": {"value": 0.002, "unit": "rad/s"}}


def test_stable_and_unstable_cycles_of_a_progressive_relief_valve():
    rotor = replace(load_rotor(example_file("friction_damped")).rotor, lag_damper=0.0)
    law = ReliefValveLaw(300.0, 3000.0, 30.0)  # too little damping at small amplitudes, enough at large
    m = limit_cycle_map(rotor, law, [170 * RPM])
    assert m.status == ("bounded",) and [c.stable for c in m.cycles] == [True]
    assert m.cycles[0].slope < 0 and m.growth[0, 0] > 0 > m.growth[0, -1]


def test_elastomeric_law_and_its_table_range():
    rotor = replace(load_rotor(example_file("friction_damped")).rotor, lag_damper=0.0)
    amp = np.radians([0.5, 1.0, 2.0, 4.0, 8.0])
    law = ElastomericLaw(amp, [5e3, 4e3, 3e3, 2e3, 1.5e3], [9e3, 6e3, 3e3, 1.5e3, 1e3])  # loss falls with amplitude
    m = limit_cycle_map(rotor, law, [170 * RPM], amplitude_points=15)
    assert m.amplitudes[0] == pytest.approx(amp[0]) and m.amplitudes[-1] == pytest.approx(amp[-1])
    assert m.status == ("threshold",) and len(m.cycles) == 1 and not m.cycles[0].stable
    c = m.cycles[0]
    assert 1.0 < math.degrees(c.amplitude) < 4.0
    assert abs(growth_at(rotor, law, c.speed, c.amplitude)[0]) < 1e-10


def test_branches_join_the_threshold_curve(example):
    rotor, law = example
    m = limit_cycle_map(rotor, law, np.linspace(150, 200, 6) * RPM, amplitude_points=25)
    br = m.branches()
    assert len(br) == 1 and br[0][0] is False and len(br[0][1]) == 6


@pytest.mark.parametrize("call, name", [
    (lambda r, law: growth_at(r, law, -1.0, 0.01), "speed"),
    (lambda r, law: growth_at(r, law, 10.0, 0.0), "amplitude"),
    (lambda r, law: growth_at(r, "friction", 10.0, 0.01), "law"),
    (lambda r, law: limit_cycle_map(r, law, [10.0], amplitude_range=(0.1, 0.01)), "amplitude_range"),
    (lambda r, law: limit_cycle_map(r, law, [0.0, 10.0]), "speeds"),
    (lambda r, law: limit_cycle_map(replace(r, blades=2), law, [10.0]), "blades"),
])
def test_bad_arguments_name_the_parameter(example, call, name):
    with pytest.raises(ParameterError) as err:
        call(*example)
    assert err.value.name == name


def test_friction_law_needs_a_positive_friction_moment():
    with pytest.raises(ParameterError, match="friction_moment"):
        FrictionLaw(0.0, 0.01)


def test_a_jump_of_the_growth_rate_is_not_a_limit_cycle(example, monkeypatch):
    """Where g changes sign by a jump (two self-consistent solutions), Brent's method ends at the jump:
    the root check finds |g| large there and reports a jump, not a cycle."""
    import coleman.theory.limit_cycle as lc

    rotor, law = example
    step = math.radians(1.0)
    monkeypatch.setattr(lc, "_growth", lambda eq, omega, a: (-0.1 if a < step else 0.1, 0.4))
    m = lc.limit_cycle_map(rotor, law, [18.0], amplitude_points=9)
    assert m.cycles == () and m.status == ("jump",) and math.isnan(m.threshold[0])
    assert len(m.jumps) == 1 and m.jumps[0][1] == pytest.approx(step, rel=1e-9)
    assert m.to_dict()["growth_jumps"][0]["amplitude"]["deg"] == pytest.approx(1.0, rel=1e-9)


def _all_self_consistent_growths(rotor, law, speed, amplitude):
    """Growth of every self-consistent solution of every mode, by a scan of h(nu) over 1e-4 .. 10 w_r.

    Written on the public pieces only (equivalent_rotor, the one-rotor polynomial), with its own ranking
    of the modes by real part; each sign change of h is refined by bisection.
    """
    w_r = rotor.reference_frequency
    om = speed / w_r

    def modes(nu):
        nd = equivalent_rotor(rotor, law, amplitude, nu * w_r).to_rotor()
        return np.sort_complex(CharacteristicPolynomial(nd).own_roots(np.array([om]))[0])

    grid = np.geomspace(1e-4, 10.0, 60)
    W = np.array([modes(nu) for nu in grid])
    H = np.abs(W.real - om) - grid[:, None]
    out = []
    for j in range(W.shape[1]):
        for k in np.flatnonzero(np.sign(H[:-1, j]) != np.sign(H[1:, j])):
            lo, hi = grid[k], grid[k + 1]
            for _ in range(60):
                mid = math.sqrt(lo * hi)
                if (abs(modes(mid)[j].real - om) - mid > 0) == (H[k, j] > 0):
                    lo = mid
                else:
                    hi = mid
            out.append(-modes(lo)[j].imag * w_r)
    return out


@pytest.mark.parametrize("rpm", [160.0, 180.0, 200.0])
def test_below_the_threshold_every_self_consistent_solution_is_stable(example, rpm):
    """The threshold is not masked: at 0.9 of it no solution of any mode grows; at 1.1 of it one does."""
    rotor, law = example
    (c,) = limit_cycles_at(rotor, law, rpm * RPM)
    below = _all_self_consistent_growths(rotor, law, c.speed, 0.9 * c.amplitude)
    above = _all_self_consistent_growths(rotor, law, c.speed, 1.1 * c.amplitude)
    assert below and max(below) < 0, (rpm, below)
    assert max(above) > 0
    assert max(above) == pytest.approx(growth_at(rotor, law, c.speed, 1.1 * c.amplitude)[0], rel=1e-6)
