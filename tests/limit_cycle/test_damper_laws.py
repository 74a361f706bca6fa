"""Describing functions of the lag-damper laws against numerical quadrature of the first Fourier coefficient.

The quadrature is an independent computation: the moment ``law.moment(A nu cos t)`` of a harmonic lag
motion ``beta = A sin(nu t)`` (or, for the table law, the moment its definition gives) is integrated
against ``cos t`` and ``sin t`` by adaptive quadrature (scipy.integrate.quad), not by the closed forms.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from coleman.errors import ParameterError
from coleman.rotor.damper_law import (ElastomericLaw, FrictionLaw, LinearLaw, ReliefValveLaw,
                                      saturation_describing_function)


def first_harmonic(moment, amplitude: float, frequency: float, kinks=()) -> tuple[float, float]:
    """``(B_eq, K_eq)`` by quadrature: ``a1 = (1/pi) int M cos``, ``b1 = (1/pi) int M sin`` over a period.

    ``kinks``: lag rates where the law bends (the quadrature is split at the times the rate passes them).
    """
    V = amplitude * frequency

    def m(t):
        return float(moment(V * math.cos(t)))

    pts = {0.5 * math.pi, 1.5 * math.pi}  # where the rate changes sign
    for v in kinks:
        if abs(v) < V:
            t = math.acos(v / V)
            pts |= {t, 2 * math.pi - t}
    pts = sorted(pts)
    tol = 1e-12 * (abs(m(0.0)) + 1e-300)  # b1 vanishes: an absolute tolerance on the moment's scale
    a1 = quad(lambda t: m(t) * math.cos(t), 0.0, 2 * math.pi, points=pts, limit=400, epsabs=tol, epsrel=1e-12)[0]
    b1 = quad(lambda t: m(t) * math.sin(t), 0.0, 2 * math.pi, points=pts, limit=400, epsabs=tol, epsrel=1e-12)[0]
    return a1 / math.pi / V, b1 / math.pi / amplitude


@pytest.mark.parametrize("amplitude, frequency", [(0.01, 5.0), (0.05, 3.0), (0.2, 12.0)])
def test_linear_law_is_its_coefficient(amplitude, frequency):
    law = LinearLaw(812.5)
    b, k = law.equivalent(amplitude, frequency)
    assert b == 812.5 and k == 0.0
    qb, qk = first_harmonic(law.moment, amplitude, frequency)
    assert qb == pytest.approx(812.5, rel=1e-11) and abs(qk) < 1e-9


@pytest.mark.parametrize("amplitude, frequency", [(0.01, 5.0), (0.03, 4.0), (0.1, 8.0)])
def test_friction_closed_form_against_quadrature(amplitude, frequency):
    Mf, V = 60.0, amplitude * frequency
    eps = V / 300
    law = FrictionLaw(Mf, eps)
    b, k = law.equivalent(amplitude, frequency)
    assert b == pytest.approx(4 * Mf / (math.pi * amplitude * frequency), rel=1e-15) and k == 0.0
    # the ideal Coulomb law sign(v): the closed form exactly
    qb, qk = first_harmonic(lambda v: Mf * np.sign(v), amplitude, frequency)
    assert qb == pytest.approx(b, rel=1e-10) and abs(qk) < 1e-6
    # the regularised law: the closed form to pi^2 eps^2 / (24 V^2) (docs/limit_cycles.md)
    qb, _ = first_harmonic(law.moment, amplitude, frequency, kinks=[s * eps * k for s in (-1, 1) for k in (1, 3, 10)])
    assert 1 - qb / b == pytest.approx(math.pi**2 * eps**2 / (24 * V**2), rel=0.05)


def test_friction_regularisation_error_estimate_is_its_leading_term():
    law = FrictionLaw(1.0, 0.05)
    errs = []
    for V in (5.0, 10.0, 20.0):
        qb, _ = first_harmonic(law.moment, V, 1.0, kinks=[s * 0.05 * k for s in (-1, 1) for k in (1, 3, 10)])
        errs.append((1 - qb / law.equivalent(V, 1.0)[0]) / (math.pi**2 * 0.05**2 / (24 * V**2)))
    assert errs == pytest.approx([1.0, 1.0, 1.0], rel=1e-3)


@pytest.mark.parametrize("c1, c2", [(3000.0, 400.0), (300.0, 3000.0), (1000.0, 0.0)])
@pytest.mark.parametrize("amplitude", [0.002, 0.01, 0.03, 0.2])
def test_relief_valve_closed_form_against_quadrature(c1, c2, amplitude):
    law = ReliefValveLaw(c1, c2, 30.0)
    nu = 5.0
    b, k = law.equivalent(amplitude, nu)
    qb, qk = first_harmonic(law.moment, amplitude, nu, kinks=[law.relief_rate, -law.relief_rate])
    assert b == pytest.approx(qb, rel=1e-10) and k == 0.0 and abs(qk) < 1e-6 * c1
    if amplitude * nu <= law.relief_rate:  # below the relief rate the law is linear with slope C1
        assert b == pytest.approx(c1, rel=1e-14)


def test_relief_valve_law_is_continuous_and_bilinear():
    law = ReliefValveLaw(3000.0, 400.0, 30.0)
    vr = law.relief_rate
    assert vr == pytest.approx(0.01)
    assert law.moment(vr) == pytest.approx(30.0) and law.moment(-vr) == pytest.approx(-30.0)
    assert law.moment(2 * vr) == pytest.approx(30.0 + 400.0 * vr)
    assert law.moment(0.5 * vr) == pytest.approx(0.5 * 30.0)
    assert ReliefValveLaw.from_force(3000.0, 400.0, 150.0, 0.2) == law


def test_saturation_describing_function_limits():
    assert saturation_describing_function(1.0) == 1.0 and saturation_describing_function(3.0) == 1.0
    assert saturation_describing_function(0.0) == 0.0
    r = 1e-4  # N(r) ~ 4 r / pi for a small saturation level
    assert saturation_describing_function(r) == pytest.approx(4 * r / math.pi, rel=1e-7)


def test_elastomeric_interpolates_the_table():
    law = ElastomericLaw([0.01, 0.02, 0.04], [3e4, 2e4, 1.5e4], [9e3, 8e3, 5e3])
    nu = 4.0
    b, k = law.equivalent(np.array([0.005, 0.01, 0.015, 0.04, 0.1]), nu)
    assert k.tolist() == [3e4, 3e4, 2.5e4, 1.5e4, 1.5e4]
    assert (b * nu).tolist() == pytest.approx([9e3, 9e3, 8.5e3, 5e3, 5e3])
    # the harmonic moment its definition gives, M = K' beta + (K''/nu) betadot, by quadrature
    A = 0.015
    qb, qk = first_harmonic_of_motion(lambda beta, rate: 2.5e4 * beta + 8.5e3 / nu * rate, A, nu)
    assert (qb, qk) == pytest.approx((8.5e3 / nu, 2.5e4), rel=1e-10)


def first_harmonic_of_motion(moment, amplitude, frequency):
    def m(t):
        return moment(amplitude * math.sin(t), amplitude * frequency * math.cos(t))

    a1 = quad(lambda t: m(t) * math.cos(t), 0, 2 * math.pi, epsabs=1e-12, epsrel=1e-12)[0]
    b1 = quad(lambda t: m(t) * math.sin(t), 0, 2 * math.pi, epsabs=1e-12, epsrel=1e-12)[0]
    return a1 / math.pi / (amplitude * frequency), b1 / math.pi / amplitude


@pytest.mark.parametrize("kwargs, name", [
    (dict(amplitude=[0.02, 0.01], storage_stiffness=[1, 1], loss_stiffness=[1, 1]), "amplitude[1]"),
    (dict(amplitude=[0.01, 0.01], storage_stiffness=[1, 1], loss_stiffness=[1, 1]), "amplitude[1]"),
    (dict(amplitude=[0.01, 0.02], storage_stiffness=[1, -1], loss_stiffness=[1, 1]), "storage_stiffness[1]"),
    (dict(amplitude=[0.01, 0.02], storage_stiffness=[1, 1], loss_stiffness=[-1, 1]), "loss_stiffness[0]"),
    (dict(amplitude=[0.0, 0.02], storage_stiffness=[1, 1], loss_stiffness=[1, 1]), "amplitude[0]"),
    (dict(amplitude=[0.01, 0.02], storage_stiffness=[1, 1, 1], loss_stiffness=[1, 1]), "storage_stiffness"),
    (dict(amplitude=[0.01], storage_stiffness=[1], loss_stiffness=[1]), "amplitude"),
])
def test_elastomeric_refuses_bad_tables(kwargs, name):
    with pytest.raises(ParameterError) as err:
        ElastomericLaw(**kwargs)
    assert err.value.name == name


@pytest.mark.parametrize("make, name", [
    (lambda: LinearLaw(-1.0), "damping"),
    (lambda: FrictionLaw(-5.0, 0.01), "friction_moment"),
    (lambda: FrictionLaw(5.0, 0.0), "regularisation"),
    (lambda: ReliefValveLaw(0.0, 1.0, 1.0), "slope"),
    (lambda: ReliefValveLaw(1.0, -1.0, 1.0), "relief_slope"),
    (lambda: ReliefValveLaw(1.0, 1.0, float("nan")), "relief_moment"),
    (lambda: ReliefValveLaw.from_force(1.0, 1.0, 10.0, -0.1), "arm"),
])
def test_laws_refuse_negative_parameters(make, name):
    with pytest.raises(ParameterError) as err:
        make()
    assert err.value.name == name


def test_equivalent_refuses_zero_amplitude_and_elastomeric_has_no_moment():
    with pytest.raises(ParameterError, match="amplitude"):
        FrictionLaw(1.0, 0.1).equivalent(0.0, 1.0)
    with pytest.raises(ParameterError, match="frequency"):
        FrictionLaw(1.0, 0.1).equivalent(0.1, -1.0)
    law = ElastomericLaw([0.01, 0.02], [1.0, 1.0], [1.0, 1.0])
    assert not law.time_domain
    with pytest.raises(ParameterError, match="time-domain"):
        law.moment(0.1)

_pos = st.floats(1e-3, 1e3)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(c1=_pos, c2=st.floats(0.0, 1e3), mr=_pos, a1=st.floats(1e-4, 1.0), a2=st.floats(1e-4, 1.0), nu=_pos)
def test_relief_valve_damping_moves_monotonically_from_c1_towards_c2(c1, c2, mr, a1, a2, nu):
    """Between the two slopes; monotone in amplitude (towards C2); a function of A nu alone."""
    law = ReliefValveLaw(c1, c2, mr)
    lo, hi = sorted((a1, a2))
    b_lo, b_hi = (float(law.equivalent(a, nu)[0]) for a in (lo, hi))
    eps = 1e-12 * max(c1, c2)
    for b in (b_lo, b_hi):
        assert min(c1, c2) - eps <= b <= max(c1, c2) + eps
    assert (b_hi - b_lo) * (c2 - c1) >= -eps  # moves towards C2 as the amplitude grows
    assert float(law.equivalent(lo * 2.0, nu / 2.0)[0]) == pytest.approx(float(law.equivalent(lo, nu)[0]),
                                                                      rel=1e-12, abs=eps)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(mf=_pos, a=st.floats(1e-5, 1.0), nu=_pos)
def test_friction_dissipates_four_mf_a_per_cycle(mf, a, nu):
    """Energy per cycle of the equivalent damper, pi B_eq A^2 nu, is the Coulomb work 4 M_f A."""
    b, _ = FrictionLaw(mf, 1e-6).equivalent(a, nu)
    assert math.pi * float(b) * a * a * nu == pytest.approx(4 * mf * a, rel=1e-13)
