"""Inter-blade lag dampers (docs/theory.md, "Lag damper attachments").

Checks, each against something written apart from the package's derivation:

* on ``n`` equal blades a damper ``C`` between blades ``k`` and ``k + j`` acts on
  the cyclic lag modes as a hub damper ``4 sin^2(pi j / n) C`` (eq. D2): the
  constant-coefficient analysis of the inter-blade rotor equals that of the
  hub-damped rotor;
* the package's individual-blade Floquet model with the dampers reproduces the
  constant-coefficient growth rates (with the decoupled lag modes, whose
  damping is written here by hand from the circulant damping matrix);
* the independent reference model ``tests/reference/floquet_model.py``
  (hand-written equations, imports nothing from ``coleman``) agrees with the
  package's Floquet model, with all dampers working and with one inoperative;
* the geometric form (eq. D3) agrees with a finite difference of the damper's
  length computed here with complex numbers;
* the finite-lag-angle simulation carries the dampers too.
"""

import cmath
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from reference import floquet_model as ref  # noqa: E402

from coleman.core.analysis import stability  # noqa: E402
from coleman.core.polynomial import CharacteristicPolynomial  # noqa: E402
from coleman.core.verdict import growth_rate  # noqa: E402
from coleman.errors import ParameterError  # noqa: E402
from coleman.floquet import BladedRotor, floquet_exponents, simulate  # noqa: E402
from coleman.rotor import PhysicalRotor  # noqa: E402
from coleman.rotor.lag_dampers import rotational_coefficient  # noqa: E402

BASE = dict(blade_mass=60.0, hinge_offset=0.3, blade_cg_offset=2.5, blade_radius_of_gyration=1.2,
            pylon_mass_x=3000.0, stiffness_x=5e5, pylon_mass_y=4000.0, stiffness_y=9e5,
            damping_x=2.5e3, damping_y=1.5e3, lag_damper=150.0)
C1, C2 = 900.0, 400.0


def rotors(n, c1=C1, c2=0.0):
    ib = PhysicalRotor(blades=n, **BASE, interblade_damper=c1, interblade2_damper=c2)
    hub = dict(BASE, lag_damper=BASE["lag_damper"] + 4 * math.sin(math.pi / n) ** 2 * c1
               + 4 * math.sin(2 * math.pi / n) ** 2 * c2)
    return ib, PhysicalRotor(blades=n, **hub)


def reference(n, c1, c2=0.0):
    """The same rotor in the independent reference model (SI)."""
    b = BASE
    return ref.BladeRotorSI(n=n, m_x=b["pylon_mass_x"], m_y=b["pylon_mass_y"], K_x=b["stiffness_x"],
                            K_y=b["stiffness_y"], B_x=b["damping_x"], B_y=b["damping_y"], B_a=0.0,
                            m_b=b["blade_mass"], a=b["hinge_offset"], b=b["blade_cg_offset"],
                            r=b["blade_radius_of_gyration"], K_beta=0.0, B_beta=b["lag_damper"], C1=c1, C2=c2)


def decoupled_lag_growth(n, c1, c2, omega):
    """Largest growth [1/s] of the lag harmonics that do not move the hub (m != +-1), by hand.

    The lag damping matrix ``B 1 + C1 (2 - S - S^T) + C2 (2 - S^2 - S^-2)`` (``S`` the cyclic
    shift) has eigenvalue ``B + 4 sin^2(pi m / n) C1 + 4 sin^2(2 pi m / n) C2`` on harmonic
    ``m``; each such harmonic is a lag oscillator ``I s^2 + d s + m_b a b omega^2 = 0``.
    """
    b = BASE
    inertia = b["blade_mass"] * (b["blade_cg_offset"] ** 2 + b["blade_radius_of_gyration"] ** 2)
    k = b["blade_mass"] * b["hinge_offset"] * b["blade_cg_offset"] * omega**2
    out = -math.inf
    for m in range(n):
        if m in (1, n - 1):
            continue
        d = b["lag_damper"] + 4 * math.sin(math.pi * m / n) ** 2 * c1 + 4 * math.sin(2 * math.pi * m / n) ** 2 * c2
        out = max(out, max(r.real for r in np.roots([inertia, d, k])))
    return out


@pytest.mark.parametrize("n, c2", [(3, 0.0), (4, 0.0), (5, C2), (6, C2), (7, C2)])
def test_constant_coefficient_analysis_equals_the_hub_damper(n, c2):
    ib, hub = rotors(n, C1, c2)
    r_ib, r_hub = ib.to_rotor(), hub.to_rotor()
    assert r_ib.lambda_beta == pytest.approx(r_hub.lambda_beta, rel=1e-15)
    assert r_ib.replace(lambda_beta=r_hub.lambda_beta) == r_hub
    a, b = stability(r_ib, omega_max=2.5), stability(r_hub, omega_max=2.5)
    assert len(a.unstable_ranges) == len(b.unstable_ranges)
    for u, v in zip(a.unstable_ranges, b.unstable_ranges):
        assert u.start.omega == pytest.approx(v.start.omega, abs=1e-12)
        assert u.end.omega == pytest.approx(v.end.omega, abs=1e-12)
    # the equivalent damper is what the cyclic modes see, and it is not the plain sum of the coefficients
    assert ib.equivalent_lag_damper == pytest.approx(hub.lag_damper, rel=1e-15)
    assert ib.equivalent_lag_damper != pytest.approx(BASE["lag_damper"] + C1 + c2)


@pytest.mark.parametrize("n, c2", [(3, 0.0), (5, C2)])
@pytest.mark.parametrize("speed", [0.7, 1.0, 1.3])
def test_floquet_model_reproduces_the_constant_coefficient_growth(n, c2, speed):
    ib, _ = rotors(n, C1, c2)
    rotor = ib.to_rotor()
    omega = speed * rotor.w_r
    g_det = float(growth_rate(CharacteristicPolynomial(rotor), np.array([speed]))[0]) * rotor.w_r
    g_det = max(g_det, decoupled_lag_growth(n, C1, c2, omega))
    g_flq = floquet_exponents(BladedRotor.from_physical(ib), omega).max_growth
    assert g_flq == pytest.approx(g_det, abs=1e-9 * rotor.w_r)


@pytest.mark.slow
@pytest.mark.parametrize("n, c2", [(4, 0.0), (5, C2)])
@pytest.mark.parametrize("inoperative", [None, 0, 2])
def test_independent_reference_model_agrees(n, c2, inoperative):
    """Package Floquet vs the hand-written reference, all dampers on and one inoperative."""
    ib, _ = rotors(n, C1, c2)
    model = BladedRotor.from_physical(ib)
    c1s = [C1] * n
    if inoperative is not None:
        c1s[inoperative] = 0.0
        model = BladedRotor(model.blades, model.pylon_mass_x, model.stiffness_x, model.pylon_mass_y,
                            model.stiffness_y, model.damping_x, model.damping_y, model.shaft_damping,
                            interblade_dampers=tuple(c1s), interblade2_dampers=model.interblade2_dampers)
    other = reference(n, np.array(c1s), c2)
    wr = ib.reference_frequency
    for speed in (0.8, 1.15):
        g_ref = ref.max_growth(other, speed * wr)
        g_pkg = floquet_exponents(model, speed * wr).max_growth
        assert g_pkg == pytest.approx(g_ref, abs=1e-9 * wr), (speed, g_pkg, g_ref)


def test_one_inoperative_damper_differs_from_all_working():
    """The asymmetric case is not the symmetric one, so the checks above would catch a dropped override.

    (Here the growth even falls: with the symmetry broken the whirling lag mode mixes with the
    m = 2 harmonic, which the inter-blade dampers damp 4 sin^2(2 pi/5) / 4 sin^2(pi/5) = 2.6 times more.)"""
    ib, _ = rotors(5, C1)
    model = BladedRotor.from_physical(ib)
    broken = BladedRotor(model.blades, model.pylon_mass_x, model.stiffness_x, model.pylon_mass_y, model.stiffness_y,
                         model.damping_x, model.damping_y, model.shaft_damping,
                         interblade_dampers=(0.0,) + (C1,) * 4)
    omega = 1.1 * ib.reference_frequency
    assert abs(floquet_exponents(broken, omega).max_growth - floquet_exponents(model, omega).max_growth) > 1e-2


def test_rotating_frame_equals_monodromy_on_an_isotropic_pylon():
    iso = dict(BASE, pylon_mass_y=BASE["pylon_mass_x"], stiffness_y=BASE["stiffness_x"],
               damping_y=BASE["damping_x"])
    model = BladedRotor.from_physical(PhysicalRotor(blades=4, **iso, interblade_damper=C1))
    model = BladedRotor(model.blades, model.pylon_mass_x, model.stiffness_x, model.pylon_mass_y, model.stiffness_y,
                        model.damping_x, model.damping_y, model.shaft_damping,
                        interblade_dampers=(C1, 0.0, C1, C1))
    omega = 9.0
    a = floquet_exponents(model, omega, method="rotating").max_growth
    b = floquet_exponents(model, omega, method="monodromy").max_growth
    assert a == pytest.approx(b, abs=1e-7)


def damper_length(c, R, a, theta, bk, bj):
    """|P_j - P_k| with P = a e^{i psi} + (R - a) e^{i (psi + beta)}, blade k at psi = 0."""
    pk = a + (R - a) * cmath.exp(1j * bk)
    pj = a * cmath.exp(1j * theta) + (R - a) * cmath.exp(1j * (theta + bj))
    return abs(pj - pk)


@pytest.mark.parametrize("n, step", [(3, 1), (4, 1), (5, 1), (5, 2), (8, 2)])
def test_geometric_form_is_the_linearised_damper_length(n, step):
    c, R, a = 1.2e4, 0.7, 0.25
    theta = 2 * math.pi * step / n
    h = 1e-6
    gj = (damper_length(c, R, a, theta, 0, h) - damper_length(c, R, a, theta, 0, -h)) / (2 * h)
    gk = (damper_length(c, R, a, theta, h, 0) - damper_length(c, R, a, theta, -h, 0)) / (2 * h)
    assert gk == pytest.approx(-gj, rel=1e-8)                   # a relative-rate damper
    assert rotational_coefficient(c, R, a, n, step) == pytest.approx(c * gj**2, rel=1e-8)


def test_geometric_form_refuses_a_radius_inside_the_hinge():
    with pytest.raises(ParameterError, match=r"interblade_damper\.radius.*hinge_offset"):
        rotational_coefficient(1e4, 0.2, 0.25, 5, 1)


@pytest.mark.parametrize("n, field, value", [(2, "interblade_damper", 10.0), (4, "interblade2_damper", 10.0)])
def test_too_few_blades_is_refused(n, field, value):
    with pytest.raises(ParameterError, match=rf"{field}.*needs blades >= "):
        PhysicalRotor(blades=n, **BASE, **{field: value})


def test_bladed_rotor_validates_the_damper_tuples():
    model = BladedRotor.from_physical(PhysicalRotor(blades=4, **BASE))
    fields = (model.blades, model.pylon_mass_x, model.stiffness_x)
    with pytest.raises(ParameterError, match="one coefficient per blade"):
        BladedRotor(*fields, interblade_dampers=(1.0, 2.0))
    with pytest.raises(ParameterError, match=r"interblade_dampers\[1\].*>= 0"):
        BladedRotor(*fields, interblade_dampers=(1.0, -2.0, 1.0, 1.0))
    with pytest.raises(ParameterError, match="at least 5 blades"):
        BladedRotor(*fields, interblade2_dampers=(1.0,) * 4)
    assert BladedRotor(*fields, interblade_dampers=[1, 2, 3, 4]).to_dict()["interblade_dampers"] == [1, 2, 3, 4]


def test_simulation_with_finite_lag_angles_carries_the_dampers():
    """At small amplitude the finite-angle equations reduce to the linear ones, inter-blade terms included."""
    ib, _ = rotors(5, C1)
    model = BladedRotor.from_physical(ib)
    model = BladedRotor(model.blades, model.pylon_mass_x, model.stiffness_x, model.pylon_mass_y, model.stiffness_y,
                        model.damping_x, model.damping_y, model.shaft_damping,
                        interblade_dampers=(0.0, C1, C1, 2 * C1, C1))
    omega = ib.reference_frequency
    start = {"beta": [1e-6, 0.0, -2e-6, 0.0, 0.0]}
    lin = simulate(model, omega, 20 * 2 * math.pi / omega, initial=start, linear=True)
    non = simulate(model, omega, 20 * 2 * math.pi / omega, initial=start, linear=False)
    scale = np.abs(lin.q[:, 2:]).max()
    assert np.abs(non.q[:, 2:] - lin.q[:, 2:]).max() < 1e-4 * scale
    # and the dampers matter at this amplitude (the check is not vacuous)
    plain = BladedRotor(model.blades, model.pylon_mass_x, model.stiffness_x, model.pylon_mass_y,
                        model.stiffness_y, model.damping_x, model.damping_y, model.shaft_damping)
    other = simulate(plain, omega, 20 * 2 * math.pi / omega, initial=start, linear=False)
    assert np.abs(other.q[:, 2:] - non.q[:, 2:]).max() > 0.1 * scale


def test_vectorised_reduction_of_the_uncertainty_sweeps_takes_the_dampers():
    """coleman.uncertainty varies any rotor-file key: the array reduction gives what to_rotor gives."""
    from coleman.uncertainty.spec import nondimensional

    ib, _ = rotors(5, C1, C2)
    values = np.array([[0.0, 0.0], [C1, 0.0], [2 * C1, 3 * C2]])
    params, _ = nondimensional(ib, ["interblade_damper", "interblade2_damper"], values)
    for row, lb in zip(values, params["lambda_beta"]):
        one = PhysicalRotor(blades=5, **BASE, interblade_damper=row[0], interblade2_damper=row[1]).to_rotor()
        assert lb == pytest.approx(one.lambda_beta, rel=1e-15)
    assert params["lambda_beta"][0] < params["lambda_beta"][1] < params["lambda_beta"][2]
