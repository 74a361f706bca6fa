"""Imbalance response of the rotor on its pylon (docs/theory.md, "Imbalance response", eqs. R1-R12).

Checked against: each other (the four methods where they apply together), a long time simulation of
the independent reference model (``tests/reference/imbalance_model.py``, nothing from coleman), the
finite-lag-angle equations of ``simulate(..., linear=False)`` with a small imbalance, the Jeffcott
rotor (locked hinges), and the symmetries of the problem.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from reference.imbalance_model import ImbalancedRotor, simulate_steady

from coleman.errors import ParameterError
from coleman.floquet import BladedRotor
from coleman.floquet.imbalance import HubImbalance, add_blade_mass, imbalance_force, rotor_imbalance
from coleman.floquet.response import multiblade_matrices, steady_response
from coleman.floquet.response_sweep import imbalance_response
from coleman.floquet.simulate import simulate
from coleman.io.rotor_file import load_rotor

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "coleman" / "examples"


def _example(name: str):
    cfg = load_rotor(EXAMPLES / f"{name}.toml", per_blade=True)
    return cfg, cfg.bladed_rotor()


def _damped(rotor: BladedRotor) -> BladedRotor:
    """rotor.toml with its pylon dampers raised and its lag dampers lowered (its overdamped collective lag mode
    decays at 1.2 1/s, this rotor's slowest mode at 2.6 1/s), so that a time simulation settles in 16 revolutions."""
    return replace(rotor, damping_x=40e3, damping_y=40e3, blades=tuple(replace(b, lag_damper=2000.0)
                                                                         for b in rotor.blades))


def _reference(rotor: BladedRotor, hub: HubImbalance | None) -> ImbalancedRotor:
    bl = rotor.blades
    return ImbalancedRotor(rotor.pylon_mass_x, rotor.pylon_mass_y, rotor.stiffness_x, rotor.stiffness_y,
                           rotor.damping_x, rotor.damping_y, rotor.shaft_damping,
                           *(tuple(getattr(b, f) for b in bl) for f in ("mass", "hinge_offset", "cg_offset", "inertia",
                                                                       "lag_spring", "lag_damper", "azimuth")),
                           U=0.0 if hub is None else hub.magnitude, theta=0.0 if hub is None else hub.angle)


def _coefficients_close(a, b, k: int = 4) -> float:
    scale = max(np.abs(a.harmonics).max(), np.abs(b.harmonics).max())
    return max(float(np.abs(a.coefficient(m) - b.coefficient(m)).max()) for m in range(-k, k + 1)) / scale


WORKED = dict(A1=0.07, A2=0.22, A3=0.1, lambda_x=0.1, lambda_y=0.1, lambda_beta=0.1)


# ----------------------------------------------------------------- forcing
def test_forcing_of_hub_and_blades():
    _, r = _example("rotor")
    assert rotor_imbalance(r) == 0
    heavy = add_blade_mass(r, 1, 0.5)
    b = r.blades[1]
    assert rotor_imbalance(heavy) == pytest.approx(0.5 * (b.hinge_offset + b.cg_offset) * 1j, abs=1e-12)
    tip = add_blade_mass(r, 2, 2.0, radius=4.0)
    assert tip.blades[2].cg_offset == pytest.approx((40 * 2.5 + 2 * 4.0) / 42)
    assert tip.blades[2].inertia == pytest.approx(r.blades[2].inertia + 2 * 16)
    assert rotor_imbalance(tip) == pytest.approx(-2.0 * (0.3 + 4.0), abs=1e-12)
    F = imbalance_force(heavy, 20.0, HubImbalance(0.2, 0.3))
    assert F == pytest.approx(400 * (0.2 * np.exp(0.3j) + rotor_imbalance(heavy)))


def test_simulation_imbalance_is_the_same_sum():
    _, r = _example("rotor")
    heavy = add_blade_mass(r, 0, 1.0)
    sim = simulate(heavy, 10.0, 2 * math.pi / 10.0 * 0.5, initial={"x": 1e-6}, samples_per_rev=8)
    assert sim.imbalance == pytest.approx(abs(rotor_imbalance(heavy)))


# ------------------------------------------------------------ the methods
@pytest.mark.parametrize("omega", [0.5, 0.93, 1.2])
def test_four_methods_agree_on_equal_blades_isotropic_pylon(omega):
    r = BladedRotor.nondimensional(**WORKED)
    hub = HubImbalance(1e-3, 0.7)
    ref = steady_response(r, omega, hub, "multiblade")
    for m in ("rotating", "hill", "monodromy"):
        got = steady_response(r, omega, hub, m)
        assert _coefficients_close(got, ref) < (1e-9 if m == "monodromy" else 1e-13), (m, omega)
    assert abs(ref.hub_whirl[1]) < 1e-14 * ref.amplitude   # isotropic: a forward circular whirl
    assert ref.semi_minor == pytest.approx(ref.amplitude, rel=1e-13)


@pytest.mark.parametrize("omega", [0.24, 0.93, 1.25])
def test_multiblade_hill_monodromy_agree_on_an_anisotropic_pylon(omega):
    r = BladedRotor.nondimensional(**WORKED, s=2.0, mu=1.3)
    hub = HubImbalance(1e-3, -0.4)
    ref = steady_response(r, omega, hub, "multiblade")
    assert steady_response(r, omega, hub).method == "multiblade"
    assert _coefficients_close(steady_response(r, omega, hub, "hill"), ref) < 1e-13
    assert _coefficients_close(steady_response(r, omega, hub, "monodromy"), ref) < 1e-9
    assert ref.semi_minor < 0.999 * ref.amplitude and abs(ref.hub_whirl[1]) > 1e-4 * ref.amplitude  # an ellipse


def test_periodic_coefficients_hill_against_monodromy():
    """A heavier blade and a dead damper on an anisotropic pylon: harmonics 0..4 of hub and blades."""
    _, r = _example("rotor")
    rot = add_blade_mass(r, 1, 3.0, radius=4.0).with_blade(2, lag_damper=0.0)
    for w in (9.0, 14.0, 30.0):
        a = steady_response(rot, w, HubImbalance(0.1, 1.0))
        b = steady_response(rot, w, HubImbalance(0.1, 1.0), "monodromy")
        assert a.method == "hill" and a.truncation < 1e-12
        assert _coefficients_close(a, b) < 1e-9, w
        h = a.hub_harmonics
        assert h[1] == h.max() and h[3] > 1e-6 * h[1]     # 1/rev dominant, plus 3/rev from the 4-blade modulation


def test_rotating_frame_on_isotropic_pylon_with_unequal_blades():
    _, r = _example("friction_damped")
    rot = add_blade_mass(r, 0, 1.0)
    a = steady_response(rot, 15.0, None)
    assert a.method == "rotating"
    assert _coefficients_close(a, steady_response(rot, 15.0, None, "hill")) < 1e-12


def test_multiblade_matrices_are_eq_R7_and_time_invariant():
    _, r = _example("rotor")
    w = 13.0
    Mt, Ct, Kt = multiblade_matrices(r, w)
    for t in (0.1, 0.377):
        for a, b in zip((Mt, Ct, Kt), multiblade_matrices(r, w, t)):
            np.testing.assert_allclose(b, a, atol=1e-9 * np.abs(a).max())
    b = r.blades[0]
    n, mbb, I, B = r.n, b.mass * b.cg_offset, b.inertia, b.lag_damper
    Mx, My = r.total_mass_x, r.pylon_mass_y + r.blade_mass_total
    inu2 = b.lag_spring + b.mass * b.hinge_offset * b.cg_offset * w * w
    M = np.array([[Mx, 0, 0, -n / 2 * mbb], [0, My, n / 2 * mbb, 0], [0, mbb, I, 0], [-mbb, 0, 0, I]])
    C = np.array([[r.damping_x, 0, 0, 0], [0, r.damping_y, 0, 0], [0, 0, B, 2 * I * w], [0, 0, -2 * I * w, B]])
    K = np.array([[r.stiffness_x, 0, 0, 0], [0, r.stiffness_y, 0, 0], [0, 0, inu2 - I * w * w, B * w],
                  [0, 0, -B * w, inu2 - I * w * w]])
    for got, want in zip((Mt, Ct, Kt), (M, C, K)):
        np.testing.assert_allclose(got, want, atol=1e-9 * np.abs(want).max())


# -------------------------------------------- against time simulations
def test_multiblade_solve_against_the_reference_time_simulation():
    _, r = _example("rotor")
    rot, hub = _damped(r), HubImbalance(0.2, 0.4)
    w = 14.0
    s = steady_response(rot, w, hub)
    t, q = simulate_steady(_reference(rot, hub), w, 16)
    err = np.abs(q - s.q(t)).max() / np.abs(s.q(t)).max()
    assert s.method == "multiblade" and err < 1e-7, err     # measured 1.9e-8: the transient left after 16 rev
    # the cyclic lag of the simulated blades, beta_1c = (2/n) sum beta_k cos psi_k, against (B_1c, B_1s)
    psi = w * t[:, None] + np.array([b.azimuth for b in rot.blades])
    Bc, Bs = s.cyclic_lag
    for trig, B in ((np.cos, Bc), (np.sin, Bs)):
        sim = 2 / rot.n * np.sum(q[:, 2:] * trig(psi), axis=1)
        assert np.abs(sim - (B * np.exp(1j * w * t)).real).max() < 1e-6 * s.cyclic_lag_amplitude


def test_periodic_steady_state_against_the_reference_time_simulation():
    _, r = _example("rotor")
    rot, hub = add_blade_mass(_damped(r), 1, 2.0, radius=4.0), HubImbalance(0.2, 0.4)
    w = 12.0
    s = steady_response(rot, w, hub)
    t, q = simulate_steady(_reference(rot, hub), w, 16)
    err = np.abs(q - s.q(t)).max() / np.abs(s.q(t)).max()
    assert s.method == "hill" and err < 1e-7, err           # measured 4.4e-10


def test_heavier_blade_against_the_finite_lag_angle_equations():
    """coleman's nonlinear simulate keeps the blades' centrifugal forces (its own derivation of eq. R3)."""
    _, r = _example("rotor")
    rot = add_blade_mass(_damped(r), 3, 1e-3)
    w = 13.0
    s = steady_response(rot, w)
    T = 2 * math.pi / w
    sim = simulate(rot, w, 16 * T, initial=s.state(0.0) * 0.5, linear=False, samples_per_rev=32, rtol=1e-11)
    last = sim.t >= 15 * T - 1e-9
    want = s.q(sim.t[last])
    err = np.abs(sim.q[last] - want).max() / np.abs(want).max()
    assert err < 2e-7, err      # measured 3.0e-8, and 2.9e-7, 2.9e-6 with 10 and 100 times the mass: second order


# -------------------------------------------------------- closed forms
def _rigid(r: BladedRotor, **pylon) -> BladedRotor:
    """Locked hinges: every lag spring 1e13 N m/rad, on an isotropic damped pylon."""
    r = replace(r, **pylon)
    return replace(r, blades=tuple(replace(b, lag_spring=1e13) for b in r.blades))


def test_locked_hinges_are_the_jeffcott_rotor():
    _, r = _example("rotor")
    rot = _rigid(r, pylon_mass_y=r.pylon_mass_x, stiffness_y=r.stiffness_x, damping_x=8e3, damping_y=8e3)
    U, th = 0.2, 0.9
    M, K, B = rot.total_mass_x, rot.stiffness_x, rot.damping_x
    for w in (5.0, math.sqrt(K / M), 20.0):
        s = steady_response(rot, w, HubImbalance(U, th))
        zp, zm = s.hub_whirl
        want = U * w * w * np.exp(1j * th) / (K - M * w * w + 1j * B * w)
        assert abs(zp - want) < 1e-7 * abs(want) and abs(zm) < 1e-12 * abs(want)
    assert steady_response(rot, math.sqrt(K / M), HubImbalance(U, th)).phase("x") == pytest.approx(90.0, abs=1e-5)
    wr, zeta = math.sqrt(K / M), B / (2 * math.sqrt(K * M))
    res = imbalance_response(rot, np.linspace(0.3 * wr, 2 * wr, 60), HubImbalance(U, th))
    (c,) = res.critical
    assert c.speed == pytest.approx(wr, rel=1e-6)            # eq. 39 of the rigid rotor
    p = c.peak
    assert p.speed == pytest.approx(wr / math.sqrt(1 - 2 * zeta**2), rel=1e-7)
    assert p.amplitude == pytest.approx(U / (2 * M * zeta * math.sqrt(1 - zeta**2)), rel=1e-7)
    # half-power speeds: roots of the closed form r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2) = peak / sqrt 2
    from scipy.optimize import brentq

    amp = lambda x: x * x / math.hypot(1 - x * x, 2 * zeta * x)  # noqa: E731
    top = amp(1 / math.sqrt(1 - 2 * zeta**2)) / math.sqrt(2)
    r1, r2 = brentq(lambda x: amp(x) - top, 0.5, 1.0, xtol=1e-15), brentq(lambda x: amp(x) - top, 1.0, 1.5, xtol=1e-15)
    assert p.amplification_factor == pytest.approx(1 / math.sqrt(1 - 2 * zeta**2) / (r2 - r1), rel=1e-7)


def test_locked_hinges_with_a_heavier_blade_is_jeffcott_with_its_mass():
    _, r = _example("rotor")
    rot = add_blade_mass(_rigid(r, pylon_mass_y=r.pylon_mass_x, stiffness_y=r.stiffness_x, damping_x=8e3,
                                damping_y=8e3), 2, 0.8, radius=3.5)
    M, K, B = rot.total_mass_x, rot.stiffness_x, rot.damping_x
    S = 0.8 * (0.3 + 3.5) * np.exp(1j * math.pi)
    for w in (8.0, 12.9):
        s = steady_response(rot, w, None, "hill")
        zp, zm = s.hub_whirl
        want = S * w * w / (K - M * w * w + 1j * B * w)
        assert abs(zp - want) < 1e-7 * abs(want) and abs(zm) < 1e-6 * abs(want)


# ------------------------------------------------------------ symmetry
def test_rotating_the_imbalance_rotates_the_response_on_an_isotropic_pylon():
    r = BladedRotor.nondimensional(**WORKED)
    a = steady_response(r, 0.8, HubImbalance(1e-3, 0.0))
    for d in (0.5, 2.0, -1.3):
        b = steady_response(r, 0.8, HubImbalance(1e-3, d))
        assert abs(b.hub_whirl[0] - a.hub_whirl[0] * np.exp(1j * d)) < 1e-14
        assert b.amplitude == pytest.approx(a.amplitude, rel=1e-13)
        assert b.phase("x") == pytest.approx(a.phase("x"), abs=1e-9)


def test_moving_the_heavy_blade_shifts_the_response_in_time():
    """Blade k+1 leads blade k by a quarter revolution: the same orbit, T/4 earlier (q_B(t) = q_A(t + T/4))."""
    _, r = _example("rotor")
    w = 16.0
    T = 2 * math.pi / w
    a = steady_response(add_blade_mass(r, 0, 1.5), w)
    b = steady_response(add_blade_mass(r, 1, 1.5), w)
    t = np.linspace(0, T, 17)
    np.testing.assert_allclose(b.q(t)[:, :2], a.q(t + T / 4)[:, :2], atol=1e-12 * a.amplitude)
    np.testing.assert_allclose(b.q(t)[:, 3], a.q(t + T / 4)[:, 2], atol=1e-12 * a.lag_max.max())


# ------------------------------------------------------------ the sweep
def test_anisotropic_pylon_tells_a_strong_resonance_from_a_weak_one():
    """Eq. R12: the backward lag crossing nu = 2 omega is a shaft-critical speed of eq. 31, but weak."""
    r = BladedRotor.nondimensional(**WORKED, s=2.0)
    res = imbalance_response(r, np.linspace(0.05, 1.2, 231), HubImbalance(1e-3))
    weak, strong = res.critical
    nu2 = 0.22 + 0.07 * weak.speed**2
    assert nu2 == pytest.approx(4 * weak.speed**2, rel=2e-3)         # nu = 2 omega, shifted by the coupling A3
    assert weak.peak is None and weak.relative < 0.01
    assert strong.relative == 1.0 and strong.peak is not None
    assert strong.peak.amplification_factor > 10
    assert abs(strong.peak.speed - strong.speed) < 0.01 * strong.speed


def test_no_steady_response_inside_the_self_excited_range():
    cfg, r = _example("one_damper_inoperative")
    lo, hi = cfg.speed_range
    res = imbalance_response(r, np.linspace(lo, hi, 61), HubImbalance(0.2), nominal=cfg.rotor)
    ((a, b),) = res.unstable
    assert a == pytest.approx(22.030, abs=2e-3) and b == pytest.approx(32.157, abs=2e-3)
    inside = (res.speeds > a) & (res.speeds < b)
    assert inside.any() and np.all(np.isnan(res.amplitude[inside])) and np.all(np.isfinite(res.amplitude[~inside]))
    assert all(not (a < p.speed < b) for p in res.peaks)
    d = res.to_dict()
    assert d["no_steady_response"] and d["unstable_ranges"][0]["kind"] == "self-excited"
    assert all(v is None for v, w in zip(d["curves"]["amplitude"]["values"], res.speeds) if a < w < b)
    assert [c.speed for c in res.critical] == pytest.approx([11.412, 16.787], abs=1e-3)
    res.to_json()


def test_example_rotor_peaks_at_both_shaft_critical_speeds():
    cfg, r = _example("rotor")
    res = imbalance_response(r, np.linspace(2.0, 40.0, 120), HubImbalance(0.2))
    assert res.method == "multiblade" and not res.unstable
    assert len(res.critical) == 2 and all(c.peak is not None for c in res.critical)
    for p in res.peaks:   # the peak is the zero of dA/domega: no higher amplitude just beside it
        for dw in (1e-6, -1e-6):
            assert steady_response(r, p.speed * (1 + dw), HubImbalance(0.2)).amplitude < p.amplitude


# -------------------------------------------------------------- errors
def test_bad_input_names_the_parameter():
    _, r = _example("rotor")
    with pytest.raises(ParameterError, match="hub"):
        steady_response(r, 10.0)                          # equal blades, no hub imbalance: nothing forces it
    with pytest.raises(ParameterError, match="method"):
        steady_response(add_blade_mass(r, 0, 1.0), 10.0, method="multiblade")
    with pytest.raises(ParameterError, match="method"):
        steady_response(r, 10.0, HubImbalance(0.1), method="rotating")
    with pytest.raises(ParameterError, match="omega"):
        steady_response(r, -1.0, HubImbalance(0.1))
    with pytest.raises(ParameterError, match="index"):
        add_blade_mass(r, 4, 1.0)
    with pytest.raises(ParameterError, match="blade mass"):
        add_blade_mass(r, 0, -1.0)
    with pytest.raises(ParameterError, match="magnitude"):
        HubImbalance(-0.1)
    with pytest.raises(ParameterError, match="speeds"):
        imbalance_response(r, [3.0, 2.0, 4.0], HubImbalance(0.1))
    undamped = replace(r, damping_x=0.0, damping_y=0.0, blades=tuple(replace(b, lag_damper=0.0) for b in r.blades))
    with pytest.raises(ParameterError, match="damping"):
        imbalance_response(undamped, [1.0, 2.0, 3.0], HubImbalance(0.1))


def test_five_blades_with_inter_blade_dampers_take_eq_D2_in_the_multiblade_equations():
    """interblade_5blade.toml: the projection's cyclic lag damping is B_beta^eq of eq. D2, and the methods agree."""
    cfg, r = _example("interblade_5blade")
    w = 20.0
    _, Ct, _ = multiblade_matrices(r, w)
    assert Ct[2, 2] == pytest.approx(cfg.rotor.equivalent_lag_damper, rel=1e-12)
    assert Ct[2, 2] > 2 * r.blades[0].lag_damper
    hub = HubImbalance(0.3, 1.1)
    ref = steady_response(r, w, hub)
    assert ref.method == "multiblade"
    assert _coefficients_close(steady_response(r, w, hub, "hill"), ref) < 1e-13
    assert _coefficients_close(steady_response(r, w, hub, "monodromy"), ref) < 1e-9
    one = load_rotor(EXAMPLES / "interblade_5blade_one_inoperative.toml", per_blade=True).bladed_rotor()
    a, b = steady_response(one, w, hub), steady_response(one, w, hub, "monodromy")
    assert a.method == "hill" and _coefficients_close(a, b) < 1e-9


# ------------------------------------------------------------ properties
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from coleman import Rotor  # noqa: E402

#: Damped rotors of 3-6 equal blades on an anisotropic pylon (as ``strategies.anisotropic_rotors``, damping >= 0.02).
damped_rotors = st.builds(
    lambda n, A1, A2, frac, mu, s, lx, ly, lb: Rotor(A1=A1, A2=A2, A3=frac * 0.5 * min(1.0, mu), s=s, mu=mu, blades=n,
                                                   lambda_x=lx, lambda_y=ly, lambda_beta=lb),
    n=st.integers(3, 6), A1=st.floats(0.0, 0.3), A2=st.floats(0.02, 1.0), frac=st.floats(0.05, 0.8),
    mu=st.floats(0.7, 1.5), s=st.floats(0.3, 3.0), lx=st.floats(0.02, 0.1), ly=st.floats(0.02, 0.1),
    lb=st.floats(0.02, 0.1))


@settings(max_examples=25, deadline=None)
@given(rotor=damped_rotors, omega=st.floats(0.1, 2.5), angle=st.floats(-3.0, 3.0), shift=st.floats(0.1, 3.0))
def test_property_multiblade_equals_harmonic_balance_and_the_angle_is_a_time_shift(rotor, omega, angle, shift):
    """Any 3-6 equal blades on an anisotropic pylon: eq. R7 and eq. R8 give the same periodic response (it is the
    linear equations' periodic solution, stable or not, away from an exact resonance), and turning the imbalance
    by ``shift`` turns the hub's and the cyclic lag's 1/rev coefficients by ``e^{+-i shift}``: the same hub orbit,
    ``shift / omega`` earlier."""
    r = BladedRotor.from_rotor(rotor)
    a = steady_response(r, omega, HubImbalance(1e-3, angle), "multiblade")
    b = steady_response(r, omega, HubImbalance(1e-3, angle), "hill")
    assert _coefficients_close(a, b) < 1e-9
    c = steady_response(r, omega, HubImbalance(1e-3, angle + shift), "multiblade")
    for m in (-1, 1):   # the hub (the multiblade equations are time-invariant; single blades are not)
        np.testing.assert_allclose(c.coefficient(m)[:2], a.coefficient(m)[:2] * np.exp(1j * m * shift),
                                   atol=1e-12 * np.abs(a.harmonics).max())
    np.testing.assert_allclose(c.cyclic_lag, np.array(a.cyclic_lag) * np.exp(1j * shift),
                               atol=1e-12 * np.abs(a.cyclic_lag).max())
    assert c.amplitude == pytest.approx(a.amplitude, rel=1e-12)
