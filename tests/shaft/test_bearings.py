"""Bearing coefficients tabulated against speed (eqs. S11, S13) and pedestals (eq. S12): closed forms, the
lumped matrices and the independent model of tests/reference/shaft_model.py."""

import math
import warnings

import numpy as np
import pytest
from reference import shaft_model

from coleman.errors import ParameterError, SuspiciousInput
from coleman.io.shaft_file import loads_shaft
from coleman.shaft import Bearing, Disc, Section, Shaft, critical_speeds, damped_modes
from coleman.shaft.lumped import coupled_matrices, dense_eigenvalues, dense_frequencies, plane_matrices
from coleman.shaft.unbalance import Unbalance, response_at

E, RHO = 2.1e11, 7850.0
RIGID = [Section(0.25, 0.3, 0.0, 1e21, 0.0)] * 2     # a rigid massless shaft of length 0.5 m, the disc at its middle


def test_interpolation_and_clamping():
    b = Bearing(0, kxx=(1e6, 3e6, 4e6), kxy=(0.0, 2e5, 6e5), cxx=500.0, speeds=(100.0, 200.0, 400.0))
    at = b.at(300.0)
    assert (at.kxx, at.kyy, at.kxy, at.kyx, at.cxx, at.cyy) == pytest.approx((3.5e6, 3.5e6, 4e5, 0.0, 500.0, 500.0))
    assert not at.speed_dependent and b.speed_dependent
    with pytest.warns(SuspiciousInput, match="outside its table"):
        assert b.at(1000.0).kxx == 4e6                     # held at the table's end
    with pytest.warns(SuspiciousInput):
        assert b.at(0.0).kxy == 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        b.at(100.0), b.at(400.0)                           # the ends themselves are inside


def test_prohl_with_speed_dependent_stiffness_in_closed_form():
    """Rigid rotor (m, I_d) on two bearings k(W) = k0 + a W: the critical speeds solve W^2 = 2 k(W) / m (bounce)
    and W^2 = k(W) L^2 / (2 I_d) (rock), quadratics in W."""
    m, Id, k0, a, L, top = 100.0, 4.0, 1e6, 2e3, 0.5, 3000.0
    tab = Bearing(0, kxx=(k0, k0 + a * top), speeds=(0.0, top))
    shaft = Shaft(RIGID, discs=(Disc(1, m, 0.0, Id),), bearings=(tab, Bearing(2, tab.kxx, speeds=tab.speeds)))
    bounce = max(np.roots([m, -2 * a, -2 * k0]).real)
    rock = max(np.roots([2 * Id, -a * L * L, -k0 * L * L]).real)
    found = critical_speeds(shaft, top).speeds
    assert found == pytest.approx(sorted([bounce, rock]), rel=1e-10)
    # and at each the frozen shaft's natural frequency is the speed itself (omega_n(W) = W)
    for w in found:
        assert np.min(np.abs(critical_speeds(shaft.at(w), top).speeds - w)) <= 1e-10 * w


def test_lund_unbalance_and_dense_use_the_coefficients_at_the_spin():
    """A tabulated cross-coupled, damped bearing: at a spin between table points Lund's eigenvalues are the
    reference model's with the coefficients interpolated by hand; the unbalance response of a Jeffcott rotor on
    speed-dependent bearings is the closed form with k(W), c(W)."""
    secs = [Section(0.1, 0.05, 0.0, E, RHO)] * 10
    speeds = (0.0, 500.0, 1500.0)
    kxx, kxy, cxx = (2e7, 3e7, 5e7), (0.0, 1e6, 4e6), (2e3, 1.5e3, 1e3)
    tab = Bearing(1, kxx=kxx, kxy=kxy, kyx=tuple(-v for v in kxy), cxx=cxx, speeds=speeds)
    shaft = Shaft(secs, discs=(Disc(5, 12.0, 0.2, 0.12),), bearings=(tab, Bearing(9, 4e7, cxx=1e3)))
    spin = 1100.0
    f = (spin - 500.0) / 1000.0
    k, q, c = (lo + f * (hi - lo) for lo, hi in ((kxx[1], kxx[2]), (kxy[1], kxy[2]), (cxx[1], cxx[2])))
    ref = {"sections": [(s.length, s.bending_stiffness, s.mass) for s in secs], "discs": [(5, 12.0, 0.2, 0.12)],
           "bearings": [{"station": 1, "K": [[k, q], [-q, k]], "C": [[c, 0], [0, c]]},
                        {"station": 9, "K": [[4e7, 0], [0, 4e7]], "C": [[1e3, 0], [0, 1e3]]}]}
    top = 3000.0
    found = damped_modes(shaft, top, spin).eigenvalues
    for ev in (shaft_model.eigenvalues(ref, spin), dense_eigenvalues(shaft, spin)):
        ev = ev[(ev.imag > 1e-6 * top) & (ev.imag <= top) & (np.abs(ev.real) <= 0.93 * top)]
        assert found == pytest.approx(ev[np.argsort(ev.imag)], rel=1e-9)
    assert coupled_matrices(shaft, spin)[2][4, 6] == pytest.approx(q)
    # Jeffcott rotor on bearings kb(W), cb(W)
    m, L, U = 50.0, 1.0, 1e-3
    js = [Section(L / 2, 0.04, 0.0, E, 0.0)] * 2
    kb, cb, sp = (1e6, 3e6), (3e3, 1e3), (100.0, 600.0)
    jb = Bearing(0, kxx=kb, cxx=cb, speeds=sp)
    jeff = Shaft(js, discs=(Disc(1, m),), bearings=(jb, Bearing(2, kxx=kb, cxx=cb, speeds=sp)))
    ks = 48 * js[0].bending_stiffness / L**3
    for W in (150.0, 260.0, 420.0):
        kW = np.interp(W, sp, kb)
        cW = np.interp(W, sp, cb)
        keff = 1 / (1 / ks + 1 / (2 * (kW + 1j * W * cW)))
        X, _ = response_at(jeff, [Unbalance(1, U)], W)
        assert X[1] == pytest.approx(U * W * W / (keff - m * W * W), rel=1e-10)


def two_dof(mass, k, m_p, k_p, c=0.0, c_p=0.0):
    """Mass ``mass`` joined by (k, c) to a pedestal m_p on (k_p, c_p): every eigenvalue s (closed form, the quartic
    det([[m s^2 + c s + k, -(c s + k)], [-(c s + k), m_p s^2 + (c + c_p) s + k + k_p]]) = 0)."""
    a = np.polymul([mass, c, k], [m_p, c + c_p, k + k_p])
    return np.roots(np.polysub(a, np.polymul([c, k], [c, k])))


def test_rigid_rotor_on_pedestals_against_the_two_dof_closed_form():
    """Rigid rotor m, I_d on two bearings kb on pedestals m_p, k_p (x) and k_py (y): bounce is a 2-DOF system
    (m on 2 kb, 2 m_p on 2 k_p), rock another (I_d on 2 kb a^2, 2 m_p a^2 on 2 k_p a^2, a = L/2)."""
    m, Id, kb, mp, kpx, kpy, a = 120.0, 3.0, 4e6, 30.0, 9e6, 1.4e7, 0.25
    brg = dict(kxx=kb, pedestal_mass=mp, pedestal_kxx=kpx, pedestal_kyy=kpy)
    shaft = Shaft(RIGID, discs=(Disc(1, m, 0.0, Id),), bearings=(Bearing(0, **brg), Bearing(2, **brg)))
    exact = {}
    for plane, kp in (("x", kpx), ("y", kpy)):
        ev = np.concatenate([two_dof(m, 2 * kb, 2 * mp, 2 * kp), two_dof(Id, 2 * kb * a * a, 2 * mp * a * a,
                                                                         2 * kp * a * a)])
        exact[plane] = np.sort(ev.imag[ev.imag > 0])
        assert critical_speeds(shaft, 3000.0, plane=plane).speeds == pytest.approx(exact[plane], rel=1e-9)
    found = damped_modes(shaft, 3000.0).frequencies
    assert found == pytest.approx(np.sort(np.concatenate(list(exact.values()))), rel=1e-9)
    # damped: bearing and pedestal dashpots, bounce and rock in closed form (x plane = y plane here)
    c, cp = 2e3, 5e3
    brg = dict(kxx=kb, cxx=c, pedestal_mass=mp, pedestal_kxx=kpx, pedestal_cxx=cp)
    shaft = Shaft(RIGID, discs=(Disc(1, m, 0.0, Id),), bearings=(Bearing(0, **brg), Bearing(2, **brg)))
    ev = np.concatenate([two_dof(m, 2 * kb, 2 * mp, 2 * kpx, 2 * c, 2 * cp),
                         two_dof(Id, 2 * kb * a * a, 2 * mp * a * a, 2 * kpx * a * a, 2 * c * a * a, 2 * cp * a * a)])
    ev = np.sort_complex(ev[ev.imag > 0])
    lund = damped_modes(Shaft(RIGID, discs=shaft.discs, bearings=tuple(
        Bearing(b.station, kxx=kb, kyy=1.3 * kb, cxx=c, pedestal_mass=mp, pedestal_kxx=kpx, pedestal_kyy=kpy,
                pedestal_cxx=cp) for b in shaft.bearings)), 3000.0)
    xonly = [z for z in lund.eigenvalues if np.min(np.abs(z - ev)) < 1e-6 * abs(z)]
    assert len(xonly) == 4 and np.sort_complex(np.array(xonly)) == pytest.approx(ev, rel=1e-9)


def test_pedestals_transfer_matrices_against_the_lumped_matrices():
    """Flexible shaft, gyroscopic discs, bearings with cross-coupling on damped anisotropic pedestals: Lund vs the
    pedestal dofs of lumped.coupled_matrices (dense) and of the reference; Prohl vs plane_matrices; the
    unbalance response vs the reference."""
    secs = [Section(0.1, 0.06 if 3 <= i < 13 else 0.045, 0.0, E, RHO) for i in range(16)]
    p = dict(pedestal_mass=40.0, pedestal_kxx=6e7, pedestal_kyy=9e7, pedestal_cxx=4e3, pedestal_cyy=2e3)
    shaft = Shaft(secs, discs=(Disc(6, 25.0, 0.5, 0.3), Disc(11, 15.0, 0.3, 0.2)),
                  bearings=(Bearing(1, 3e7, 4e7, kxy=2e6, kyx=-2e6, cxx=1e3, cyy=1.2e3, **p),
                            Bearing(15, 2e7, cxx=800.0, **p)))
    ref = {"sections": [(s.length, s.bending_stiffness, s.mass) for s in secs],
           "discs": [(6, 25.0, 0.5, 0.3), (11, 15.0, 0.3, 0.2)],
           "bearings": [{"station": 1, "K": [[3e7, 2e6], [-2e6, 4e7]], "C": [[1e3, 0], [0, 1.2e3]],
                         "pedestal": (40.0, 6e7, 9e7, 4e3, 2e3)},
                        {"station": 15, "K": [[2e7, 0], [0, 2e7]], "C": [[800.0, 0], [0, 800.0]],
                         "pedestal": (40.0, 6e7, 9e7, 4e3, 2e3)}]}
    top = 5000.0
    for spin in (0.0, 1200.0):
        found = damped_modes(shaft, top, spin).eigenvalues
        for ev in (dense_eigenvalues(shaft, spin), shaft_model.eigenvalues(ref, spin)):
            ev = ev[(ev.imag > 1e-6 * top) & (ev.imag <= top) & (np.abs(ev.real) <= 0.93 * top)]
            assert found.size == ev.size >= 10
            assert found == pytest.approx(ev[np.argsort(ev.imag)], rel=1e-9)
    M, C, K = coupled_matrices(shaft, 0.0)
    assert M.shape == (4 * 17 + 4,) * 2 and M[68, 68] == 40.0
    for plane in ("x", "y"):
        for whirl in ("forward", "backward"):
            K, M, _ = plane_matrices(shaft, plane, whirl)
            dense = dense_frequencies(K, M)
            dense = dense[dense < top]
            assert critical_speeds(shaft, top, plane=plane, whirl=whirl).speeds == pytest.approx(dense, rel=1e-9)
    ub = [Unbalance(6, 1e-4, 0.4), Unbalance(11, 5e-5, 2.5)]
    for W in (300.0, 900.0, 2500.0):
        X, Y = response_at(shaft, ub, W)
        Xr, Yr = shaft_model.unbalance_response(ref, [(u.station, u.magnitude, u.angle) for u in ub], W)
        scale = max(np.abs(Xr).max(), np.abs(Yr).max())
        assert np.abs(X - Xr).max() <= 1e-10 * scale and np.abs(Y - Yr).max() <= 1e-10 * scale


BASE = """
range = ["0 rpm", "20000 rpm"]
[[section]]
length = "250 mm"
outer_diameter = "40 mm"
repeat = 4
[[bearing]]
station = 0
rigid = true
[[bearing]]
station = 4
"""


def test_shaft_file_tables_and_pedestals():
    cfg = loads_shaft(BASE + 'speeds = ["1000 rpm", "3000 rpm"]\nkxx = ["10 MN/m", "20 MN/m"]\n'
                      'kxy = ["1 MN/m", "4 MN/m"]\ncxx = "2 kN*s/m"\npedestal_mass = "50 kg"\n'
                      'pedestal_kxx = "80 MN/m"\npedestal_cyy = "1 kN*s/m"\n')
    b = cfg.shaft.bearings[1]
    assert b.speeds == pytest.approx((1000 * math.pi / 30, 3000 * math.pi / 30))
    assert b.kxx == pytest.approx((1e7, 2e7)) and b.kyy == b.kxx and b.cxx == 2e3
    assert (b.pedestal_mass, b.pedestal_kyy, b.pedestal_cxx, b.pedestal_cyy) == (50.0, 8e7, 0.0, 1e3)
    assert b.at(2000 * math.pi / 30).kxy == pytest.approx(2.5e6)


@pytest.mark.parametrize("text, name", [
    ('speeds = ["3000 rpm", "1000 rpm"]\nkxx = ["1 MN/m", "2 MN/m"]\n', r"bearing\[1\]\.speeds"),
    ('speeds = ["1000 rpm", "2000 rpm"]\nkxx = ["1 MN/m", "2 MN/m", "3 MN/m"]\n', r"bearing\[1\]\.kxx"),
    ('kxx = ["1 MN/m", "2 MN/m"]\n', r"bearing\[1\]\.kxx"),
    ('speeds = ["1000 rpm", "2000 m"]\nkxx = ["1 MN/m", "2 MN/m"]\n', r"bearing\[1\]\.speeds\[1\]"),
    ('speeds = ["1000 rpm", "2000 rpm"]\nkxx = ["1 MN/m", "2 kg"]\n', r"bearing\[1\]\.kxx\[1\]"),
    ('speeds = ["1000 rpm", "2000 rpm"]\nkxx = "1 MN/m"\n', r"bearing\[1\]\.speeds"),
    ('speeds = "1000 rpm"\nkxx = ["1 MN/m"]\n', r"bearing\[1\]\.speeds"),
    ('speeds = ["1000 rpm", "2000 rpm"]\nkxx = ["1 MN/m", "2 MN/m"]\ncxx = ["-1 kN*s/m", "1 kN*s/m"]\n',
     r"bearing\[1\]\.cxx\[0\]"),
    ('kxx = "1 MN/m"\npedestal_mass = "-5 kg"\npedestal_kxx = "1 MN/m"\n', r"bearing\[1\]\.pedestal_mass"),
    ('kxx = "1 MN/m"\npedestal_kxx = "1 MN/m"\n', r"bearing\[1\]\.pedestal_kxx"),
    ('kxx = "1 MN/m"\npedestal_mass = "5 kg"\npedestal_kxx = ["1 MN/m", "2 MN/m"]\n', r"bearing\[1\]\.pedestal_kxx"),
])
def test_bad_tables_name_the_field(text, name):
    with pytest.raises(ParameterError, match=rf"^{name}"):
        loads_shaft(BASE + text)


def test_bad_bearings_in_python():
    with pytest.raises(ParameterError, match="^speeds"):
        Bearing(0, kxx=(1.0, 2.0), speeds=(2.0, 1.0))
    with pytest.raises(ParameterError, match="^pedestal_mass"):
        Bearing(0, rigid=True, pedestal_mass=3.0)
    with pytest.raises(ParameterError, match="^shaft"):
        plane_matrices(Shaft(RIGID, bearings=(Bearing(0, kxx=(1.0, 2.0), speeds=(0.0, 1.0)),)))
