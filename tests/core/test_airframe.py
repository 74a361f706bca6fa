"""Airframe modes at the hub (issue 14, docs/airframe_modes.md): exactness checks and an independent reference."""

from __future__ import annotations

import math

import numpy as np
import pytest

from coleman import stability
from coleman.core.airframe import ModalPolynomial
from coleman.core.polynomial import CharacteristicPolynomial
from coleman.errors import ParameterError
from coleman.rotor.airframe import AirframeMode, AirframeRotor, ModalMode, ModalRotor, blades_off_modes
from coleman.rotor.physical import PhysicalRotor
from reference import airframe_model as ref

BLADES = dict(blade_mass=40.0, hinge_offset=0.3, blade_cg_offset=2.5, blade_radius_of_gyration=1.6)


def _pylon_pair(damped: bool, n: int = 4, shaft: float = 0.0):
    """The README's pylon rotor and the same airframe as two modes, hub_x = 1 and hub_y = 1."""
    lag = 100.0 if damped else 0.0
    bx, by = (1e3, 1.2e3) if damped else (0.0, 0.0)
    pr = PhysicalRotor(blades=n, **BLADES, lag_damper=lag, pylon_mass_x=2500.0, pylon_mass_y=3500.0,
                       stiffness_x=420e3, stiffness_y=900e3, damping_x=bx, damping_y=by, shaft_damping=shaft)
    modes = (AirframeMode(math.sqrt(420e3 / 2500.0), 2500.0, damping=bx, hub_x=1.0),
             AirframeMode(math.sqrt(900e3 / 3500.0), 3500.0, damping=by, hub_y=1.0))
    ar = AirframeRotor(blades=n, **BLADES, lag_damper=lag, shaft_damping=shaft, modes=modes)
    return pr, ar


def _assert_same_roots(mine, theirs, rtol):
    """Every root of ``mine`` matched to one of ``theirs`` (optimal assignment), within ``rtol`` of its size."""
    from scipy.optimize import linear_sum_assignment

    cost = np.abs(mine[:, None] - theirs[None, :])
    i, j = linear_sum_assignment(cost)
    assert np.all(cost[i, j] <= rtol * (1.0 + np.abs(theirs[j]))), (mine, theirs)


def _same_results(a, b, tol=1e-12, mirror_ok=False):
    """``mirror_ok``: an end's whirl may be the mirror root ``-conj(w)`` (same mode; an isotropic pylon solves
    eq. 32 alone and reports its own root)."""
    assert len(a.shaft_critical) == len(b.shaft_critical)
    np.testing.assert_allclose(b.shaft_critical, a.shaft_critical, rtol=tol, atol=tol)
    np.testing.assert_allclose(b.point_e, a.point_e, rtol=tol, atol=tol)
    assert len(a.unstable_ranges) == len(b.unstable_ranges)
    for ra, rb in zip(a.unstable_ranges, b.unstable_ranges):
        assert ra.kind == rb.kind
        for ea, eb in ((ra.start, rb.start), (ra.end, rb.end)):
            assert (ea is None) == (eb is None)
            if ea is not None:
                assert eb.omega == pytest.approx(ea.omega, rel=tol, abs=tol)
                fb = abs(eb.frequency) if mirror_ok else eb.frequency
                assert fb == pytest.approx(abs(ea.frequency) if mirror_ok else ea.frequency, rel=1e-9, abs=1e-9)
        # the largest growth is exact to rounding; its speed only to sqrt(eps) (a flat maximum)
        assert rb.max_growth == pytest.approx(ra.max_growth, rel=tol, abs=tol)
        assert rb.omega_max_growth == pytest.approx(ra.omega_max_growth, rel=1e-7)


@pytest.mark.parametrize("damped,shaft", [(False, 0.0), (True, 0.0), (True, 300.0)])
def test_two_modes_reproduce_the_pylon_model(damped, shaft):
    pr, ar = _pylon_pair(damped, shaft=shaft)
    r_p, r_a = pr.to_rotor(), ar.to_rotor()
    assert r_a.w_r == pytest.approx(r_p.w_r, rel=1e-15)
    om = np.linspace(0.0, 3.0, 31)
    cp, ca = CharacteristicPolynomial(r_p).coefficients(om), ModalPolynomial(r_a).coefficients(om)
    np.testing.assert_allclose(ca / ca[:, :1], cp / cp[:, :1], rtol=1e-12, atol=1e-12 * np.abs(cp / cp[:, :1]).max())
    dp, da = CharacteristicPolynomial(r_p).coefficients_domega(om), ModalPolynomial(r_a).coefficients_domega(om)
    np.testing.assert_allclose(da / ca[:, :1], dp / cp[:, :1], rtol=1e-12, atol=1e-12 * np.abs(dp / cp[:, :1]).max())
    a, b = stability(r_p, 3.0), stability(r_a, 3.0)
    assert a.unstable_ranges  # the check is not empty
    _same_results(a, b)


def test_two_modes_isotropic_three_blades():
    """Equal frequencies in x and y (two distinct modes, not a duplicate): the isotropic pylon, eq. 32's mirror."""
    pr = PhysicalRotor(blades=3, **BLADES, pylon_mass_x=2500.0, stiffness_x=420e3)
    f = math.sqrt(420e3 / 2500.0)
    modes = (AirframeMode(f, 2500.0, hub_x=1.0), AirframeMode(f, 2500.0, hub_y=1.0))
    ar = AirframeRotor(blades=3, **BLADES, modes=modes)
    a, b = stability(pr.to_rotor(), 3.0), stability(ar.to_rotor(), 3.0)
    assert len(a.unstable_ranges) == 1
    _same_results(a, b, tol=1e-10, mirror_ok=True)  # eq. 32 is solved alone on the pylon side: to rounding


@pytest.mark.parametrize("kind", ["hub_roll", "hub_pitch"])
@pytest.mark.parametrize("damped", [False, True])
def test_rotation_mode_is_a_pylon_in_x(kind, damped):
    """A roll (or pitch) mode of inertia J, stiffness K_theta, hub height h = a pylon of J/h^2 and K_theta/h^2.

    Pitch moves the hub in x; roll moves it in -y, which for n >= 3 equal blades (polar symmetry of the
    rotor) has the same whirl speeds as the pylon flexible in x only (rigid in y, s = inf).
    """
    J, Kt, h, c = 4.0e4, 3.2e6, 1.9, 2.0e4 if damped else 0.0
    lag = 800.0 if damped else 0.0
    pr = PhysicalRotor(blades=4, **BLADES, lag_damper=lag, pylon_mass_x=J / h**2, stiffness_x=Kt / h**2,
                       stiffness_y=math.inf, damping_x=c / h**2)
    mode = AirframeMode(math.sqrt(Kt / J), J, damping=c or None, hub_height=h, **{kind: 1.0})
    ar = AirframeRotor(blades=4, **BLADES, lag_damper=lag, modes=(mode,))
    r_p, r_a = pr.to_rotor(), ar.to_rotor()
    om = np.linspace(0.1, 3.0, 7)
    for rp, ra in zip(CharacteristicPolynomial(r_p).roots(om), ModalPolynomial(r_a).roots(om)):
        _assert_same_roots(ra, rp, 1e-12)
    _same_results(stability(r_p, 3.0), stability(r_a, 3.0))


def test_mode_without_hub_participation_changes_nothing():
    _, ar = _pylon_pair(True)
    extra = AirframeMode(7.7, 900.0, damping_ratio=0.02)  # moves nothing at the hub
    ar2 = AirframeRotor(blades=4, **BLADES, lag_damper=ar.lag_damper, modes=ar.modes[:1] + (extra,) + ar.modes[1:])
    assert ar2.to_rotor() == ar.to_rotor()
    # and as the limit of a vanishing participation: the other roots tend to the uncoupled ones, and the extra
    # pair to the mode's own d_j = 0 (frequency and damping in units of w_r)
    base = ModalPolynomial(ar.to_rotor()).roots([1.3])[0]
    for eps in (1e-2, 1e-3):
        tiny = AirframeMode(7.7, 900.0, damping_ratio=0.02, hub_x=0.6 * eps, hub_y=0.8 * eps)
        rot3 = AirframeRotor(blades=4, **BLADES, lag_damper=ar.lag_damper, modes=ar.modes + (tiny,)).to_rotor()
        roots = ModalPolynomial(rot3).roots([1.3])[0]
        wr, z = rot3.w_r, 0.02
        own = 7.7 / wr * np.array([math.sqrt(1 - z * z) + 1j * z, -math.sqrt(1 - z * z) + 1j * z])
        _assert_same_roots(roots, np.concatenate([base, own]), 30 * eps**2)
    _same_results(stability(ar.to_rotor(), 3.0), stability(ar2.to_rotor(), 3.0), tol=0.0)


def _reference_kwargs(ar: AirframeRotor) -> dict:
    modes = [(m.modal_mass, m.stiffness, m.damping_coefficient,
              ref.mode_shape(m.hub_x, m.hub_y, m.hub_roll, m.hub_pitch, m.hub_height or 0.0)) for m in ar.modes]
    return dict(n=ar.blades, m_b=ar.blade_mass, a=ar.hinge_offset, b=ar.blade_cg_offset,
                r=ar.blade_radius_of_gyration, K_beta=ar.lag_spring, B_beta=ar.lag_damper, B_a=ar.shaft_damping,
                modes=modes)


def _three_modes(n=4, damped=True, shaft=0.0):
    z = 0.03 if damped else None
    modes = (AirframeMode(12.0, 2600.0, damping_ratio=z, hub_x=1.0, hub_y=0.15),
             AirframeMode(14.5, 3.1e4, damping_ratio=z, hub_roll=0.9, hub_height=1.8),
             AirframeMode(19.0, 1900.0, damping_ratio=z, hub_x=-0.4, hub_y=0.7))
    return AirframeRotor(blades=n, **BLADES, lag_spring=2.0e4, lag_damper=900.0 if damped else 0.0,
                         shaft_damping=shaft, modes=modes)


@pytest.mark.parametrize("n,damped,shaft", [(3, True, 0.0), (4, False, 0.0), (5, True, 150.0)])
def test_roots_against_the_independent_reference_model(n, damped, shaft):
    ar = _three_modes(n, damped, shaft)
    rot = ar.to_rotor()
    poly = ModalPolynomial(rot)
    kw = _reference_kwargs(ar)
    for om in (0.3, 1.1, 1.7, 2.6):
        _assert_same_roots(poly.roots([om])[0] * rot.w_r, ref.whirl_speeds(om * rot.w_r, **kw), 1e-9)


def test_range_ends_against_the_independent_reference_model():
    from scipy.optimize import brentq

    ar = _three_modes(4, True)
    rot = ar.to_rotor()
    res = stability(rot, 3.0)
    assert res.unstable_ranges, "the check needs an unstable range"
    kw = _reference_kwargs(ar)
    for rng in res.unstable_ranges:
        for end in (rng.start, rng.end):
            if end is None:
                continue
            g = lambda om: ref.growth(om * rot.w_r, **kw)  # noqa: E731
            lo, hi = end.omega - 1e-4, end.omega + 1e-4
            assert g(lo) * g(hi) < 0
            assert brentq(g, lo, hi, xtol=1e-14) == pytest.approx(end.omega, abs=1e-9)
        assert rng.max_growth * rot.w_r == pytest.approx(ref.growth(rng.omega_max_growth * rot.w_r, **kw), rel=1e-8)


def test_closed_form_equals_the_full_determinant():
    """The reduced formula of coleman.core.airframe against det of the (N+2)-square matrix of its module notes."""
    rot = _three_modes(4, True, 100.0).to_rotor()
    poly = ModalPolynomial(rot)
    rng = np.random.default_rng(3)
    for om in (0.0, 0.8, 2.3):
        for w in rng.normal(size=4) + 1j * rng.normal(size=4):
            N = len(rot.modes)
            p = np.array([m.hub for m in rot.modes])
            nu2, A3, e, lb, la = rot.nu2(om), rot.A3, rot.blade_mass_ratio, rot.lambda_beta, rot.lambda_a
            Lp = nu2 - (w - om) ** 2 + 1j * lb * (w - om)
            Lm = nu2 - (w + om) ** 2 + 1j * lb * (w + om)
            Xp, Xm = -e * w**2 + 1j * la * (w - om), -e * w**2 + 1j * la * (w + om)
            P = np.zeros((N + 2, N + 2), dtype=complex)
            for j, m in enumerate(rot.modes):
                P[j, j] = m.mass * (m.frequency**2 - w**2) + 1j * m.damping * w
                P[j, :N] += 0.5 * np.conj(p[j]) * Xp * p + 0.5 * p[j] * Xm * np.conj(p)
                P[j, N] = -0.5 * np.conj(p[j]) * A3 * w**2
                P[j, N + 1] = -0.5 * p[j] * A3 * w**2
            P[N, :N], P[N, N] = -w**2 * p, Lp
            P[N + 1, :N], P[N + 1, N + 1] = -w**2 * np.conj(p), Lm
            direct = np.linalg.det(P)
            formula = poly.evaluate(w, om)[()]
            # the formula is det(P) times 1 (both expand the same matrix); compare relative to the terms' size
            assert formula == pytest.approx(direct, rel=1e-10)


def test_whirl_speeds_show_every_mode():
    rot = _three_modes(4, False).to_rotor()
    res = stability(rot, 3.0)
    assert res.whirl.roots.shape[1] == 2 * len(rot.modes) + 4
    # at rest the whirl speeds are +- the coupled frequencies: the airframe modes with the blades as masses,
    # and the lag mode nu = sqrt(A2); every one of the three airframe modes is a branch
    at_rest = np.sort(np.abs(res.whirl.roots[0].real))[::2]
    assert at_rest.size == len(rot.modes) + 2


@pytest.mark.parametrize("kwargs,field", [
    (dict(frequency=-1.0, modal_mass=1.0, hub_x=1.0), "frequency"),
    (dict(frequency=1.0, modal_mass=0.0, hub_x=1.0), "modal_mass"),
    (dict(frequency=1.0, modal_mass=1.0, damping_ratio=-0.1, hub_x=1.0), "damping_ratio"),
    (dict(frequency=1.0, modal_mass=1.0, damping=-3.0, hub_x=1.0), "damping"),
    (dict(frequency=1.0, modal_mass=1.0, damping=3.0, damping_ratio=0.1, hub_x=1.0), "damping"),
    (dict(frequency=1.0, modal_mass=1.0, hub_roll=0.1), "hub_height"),
    (dict(frequency=1.0, modal_mass=1.0, hub_x=1.0, hub_height=2.0), "hub_height"),
    (dict(frequency=1.0, modal_mass=1.0, hub_x=1.0, hub_pitch=0.2, hub_height=2.0), "hub_pitch"),
    (dict(frequency=float("nan"), modal_mass=1.0, hub_x=1.0), "frequency"),
])
def test_bad_mode_names_the_field(kwargs, field):
    with pytest.raises(ParameterError, match=rf"^{field} = "):
        AirframeMode(**kwargs)


def test_bad_mode_sets():
    good = AirframeMode(10.0, 1000.0, hub_x=1.0)
    with pytest.raises(ParameterError, match="no airframe mode moves the hub"):
        AirframeRotor(blades=4, **BLADES, modes=(AirframeMode(10.0, 1000.0), AirframeMode(12.0, 1000.0)))
    with pytest.raises(ParameterError, match=r"^modes\[1\]\.frequency = .*same mode given twice"):
        AirframeRotor(blades=4, **BLADES, modes=(good, AirframeMode(10.0, 2000.0, hub_x=-2.0)))
    with pytest.raises(ParameterError, match=r"^modes = "):
        AirframeRotor(blades=4, **BLADES, modes=())
    with pytest.raises(ParameterError, match=r"^modes = 13"):
        AirframeRotor(blades=4, **BLADES, modes=tuple(AirframeMode(10.0 + k, 1000.0, hub_x=1.0) for k in range(13)))
    with pytest.raises(ParameterError, match=r"^blades = 2"):
        AirframeRotor(blades=2, **BLADES, modes=(good,))
    with pytest.raises(ParameterError, match=r"^A3 = "):
        ModalRotor(A1=0.1, A2=0.0, A3=0.2, blade_mass_ratio=0.1, modes=(ModalMode(1.0, 1.0, 0.0, 0.0),))
    # equal frequencies in different directions are two modes, not a duplicate
    AirframeRotor(blades=4, **BLADES, modes=(good, AirframeMode(10.0, 1000.0, hub_y=1.0)))


def test_blades_off_single_mode_closed_form():
    n, mb = 4, 40.0
    on = AirframeMode(2.0 * math.pi * 2.1, 3000.0, damping=1.5e4, hub_x=0.8, hub_y=0.6, name="gear")
    (off,) = blades_off_modes([on], n, mb)
    m_off = 3000.0 - n * mb * 1.0
    assert off.modal_mass == pytest.approx(m_off, rel=1e-13)
    assert off.stiffness == pytest.approx(on.stiffness, rel=1e-13)
    assert off.frequency == pytest.approx(on.frequency * math.sqrt(3000.0 / m_off), rel=1e-13)
    assert off.hub_shape == pytest.approx(on.hub_shape, rel=1e-13)
    assert off.damping_coefficient == pytest.approx(1.5e4, rel=1e-13)


def test_blades_off_modes_reproduce_the_shake_test():
    """Blades-off modes plus the blades as rigid hub masses: the measured frequencies come back."""
    n, mb = 4, 60.0
    on = (AirframeMode(11.0, 2800.0, hub_x=1.0, hub_y=0.2),
          AirframeMode(13.0, 3.5e4, hub_roll=0.8, hub_height=1.7),
          AirframeMode(18.0, 2100.0, hub_x=-0.3, hub_y=0.9))
    off = blades_off_modes(on, n, mb)
    Phi = np.array([m.hub_shape for m in off])
    M = np.diag([m.modal_mass for m in off]) + n * mb * Phi @ Phi.T
    K = np.diag([m.stiffness for m in off])
    w = np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real))
    np.testing.assert_allclose(w, [m.frequency for m in on], rtol=1e-12)
    assert all(o.frequency > m.frequency for o, m in zip(off, on))  # lighter without the blades
    with pytest.raises(ParameterError, match=r"^modes\[0\]\.modal_mass"):
        blades_off_modes([AirframeMode(11.0, 100.0, hub_x=1.0)], 4, 60.0)


def test_shaft_critical_speeds_against_the_reference_model():
    """Each shaft-critical speed is a speed where the reference model has the whirl ``w_f = omega`` (undamped),
    and the polished roots are those of the undamped determinant at ``w_f = omega`` (the general search)."""
    from coleman.core.critical import real_roots_in

    ar = _three_modes(4, True)
    rot = ar.to_rotor()
    poly = ModalPolynomial(rot)
    sc = stability(rot, 3.0).shaft_critical
    assert len(sc) >= 3
    np.testing.assert_allclose(sc, real_roots_in(poly._shaft_full(), 0.0, 3.0), rtol=1e-12)
    kw = _reference_kwargs(_three_modes(4, False))
    for om in sc:
        w = ref.whirl_speeds(om * rot.w_r, **kw)
        assert np.min(np.abs(w - om * rot.w_r)) <= 1e-7 * rot.w_r


def test_narrow_range_found_between_grid_points():
    """The sub-grid search works on the airframe polynomial: a range far narrower than the grid (A3 = 1e-6,
    the pylon model's narrow-range example) is found, with the pylon model's ends."""
    from coleman import Rotor, whirl_speeds
    from coleman.core.analysis import critical_speeds

    e = 2e-6
    pylon = Rotor(A1=0.07, A2=0.22, A3=1e-6, s=1.0, blades=4)
    mode = dict(mass=1.0 - e, frequency=1.0 / math.sqrt(1.0 - e), damping=0.0)
    modal = ModalRotor(A1=0.07, A2=0.22, A3=1e-6, blade_mass_ratio=e,
                       modes=(ModalMode(direction=0.0, **mode), ModalMode(direction=math.pi / 2, **mode)))
    a, b = stability(pylon, 3.0), stability(modal, 3.0)
    assert len(b.unstable_ranges) == 1
    width = b.unstable_ranges[0].end.omega - b.unstable_ranges[0].start.omega
    assert width < 0.5 * 3.0 / 400  # under half the grid spacing
    _same_results(a, b, mirror_ok=True)
    # the other entry points take a ModalRotor too
    sc, ranges = critical_speeds(modal, 3.0)
    assert sc == pytest.approx(b.shaft_critical, rel=1e-12) and len(ranges) == 1
    assert whirl_speeds(modal, 3.0).roots.shape[1] == 8
