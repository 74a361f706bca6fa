"""The Timoshenko option (``Section(shear=True)``): the closed form of a simply supported beam, the transfer
matrices against the dense solution of the same lumped model, Cowper's coefficient, and bad input."""

import math

import numpy as np
import pytest

from coleman.errors import ParameterError
from coleman.shaft import Bearing, Disc, Section, Shaft, critical_speeds, damped_modes
from coleman.shaft.field import cowper_shear_coefficient
from coleman.shaft.lumped import dense_eigenvalues, dense_frequencies, plane_matrices
from coleman.shaft.unbalance import Unbalance, response_at

E, RHO, NU = 2.1e11, 7850.0, 0.3
L, D = 0.5, 0.1          # a short stubby shaft, L / D = 5


def timoshenko_simply_supported(k, sec, spin_ratio=0.0):
    """Mode ``k`` of a simply supported uniform Timoshenko beam (docs/shafts.md, eq. S9).

    ``y = Y sin(a z)``, ``psi = Psi cos(a z)``, ``a = k pi / L`` in ``kGA (y'' - psi') + rho A w^2 y = 0`` and
    ``EI psi'' + kGA (y' - psi) + rho I (1 - 2 r) w^2 psi = 0`` (``r`` the spin over whirl speed, ``+1``
    forward synchronous, ``-1`` backward; 0 without spin) give a quadratic in ``w^2`` whose lower root is the
    flexural frequency (Han, Benaroya & Wei 1999, hinged-hinged, for ``r = 0``).  Written from that, not from
    the package.
    """
    A, I, kga = sec.area, sec.second_moment, sec.shear_stiffness
    a = k * math.pi / L
    ri = RHO * I * (1.0 - 2.0 * spin_ratio)
    x = np.roots([RHO * A * ri, -(RHO * A * E * I * a * a + RHO * A * kga + ri * kga * a * a), kga * E * I * a**4])
    x = x[np.isreal(x) & (x.real > 0)].real
    return math.sqrt(x.min())


def beam(N, shear=True, **kw):
    sec = Section(L / N, D, 0.0, E, RHO, shear=shear, poissons_ratio=NU if shear else None)
    return sec, Shaft([sec] * N, bearings=(Bearing(0, rigid=True), Bearing(N, rigid=True)), **kw)


@pytest.mark.parametrize("whirl, r", [(None, 0.0), ("forward", 1.0), ("backward", -1.0)])
def test_simply_supported_timoshenko_beam_converges_to_the_closed_form(whirl, r):
    errors = []
    for N in (20, 40, 80):
        sec, shaft = beam(N)
        exact = np.array([timoshenko_simply_supported(k, sec, r) for k in (1, 2, 3)])
        if whirl is None:   # not spinning: the lumped model with J = I_d
            K, M, _ = plane_matrices(shaft, ratio=0.0)
            found = dense_frequencies(K, M)[:3]
        else:               # synchronous whirl: the sections' own gyroscopic couples (polar 2 rho I l)
            found = critical_speeds(shaft, 1.05 * exact[-1], whirl=whirl).speeds
        assert found.size == 3
        errors.append(np.abs(found / exact - 1))
    assert np.all(errors[2] < 1e-3) and np.all(errors[1][:2] < 1e-3)   # 0.1 %: 80 stations, 40 for two modes
    assert np.all(errors[1] / errors[0] < 1 / 3.5) and np.all(errors[2] / errors[1] < 1 / 3.5)   # ~ N^-2


def test_shear_lowers_the_frequencies_of_a_stubby_shaft_by_the_right_amount():
    N = 80
    sec, tim = beam(N)
    _, eb = beam(N, shear=False)
    top = 1.05 * (3 * math.pi / L) ** 2 * math.sqrt(E * sec.second_moment / (RHO * sec.area))
    K, M, _ = plane_matrices(tim, ratio=0.0)
    t = dense_frequencies(K, M)[:3]
    e = critical_speeds(eb, top).speeds[:3]
    ebx = (np.arange(1, 4) * math.pi / L) ** 2 * math.sqrt(E * sec.second_moment / (RHO * sec.area))
    drop = 1 - np.array([timoshenko_simply_supported(k, sec) for k in (1, 2, 3)]) / ebx
    assert drop == pytest.approx([0.0445, 0.1448, 0.2531], abs=5e-4)   # 4.5, 14.5, 25 % at L / D = 5
    assert 1 - t / e == pytest.approx(drop, abs=1e-3)
    # and a slender shaft hardly notices: L / D = 40
    slender = Section(2.0 / 40, 0.05, 0.0, E, RHO, shear=True)
    s = Shaft([slender] * 40, bearings=(Bearing(0, rigid=True), Bearing(40, rigid=True)))
    K, M, _ = plane_matrices(s, ratio=0.0)
    w1 = dense_frequencies(K, M)[0]
    assert 0 < 1 - w1 / ((math.pi / 2.0) ** 2 * math.sqrt(E * slender.second_moment / (RHO * slender.area))) < 2e-3


def stepped(shear=True):
    secs = [Section(0.05, 0.12 if 5 <= i < 25 else 0.08, 0.02, E, RHO, shear=shear, shear_modulus=8.1e10)
            for i in range(30)]
    return Shaft(secs, discs=(Disc(10, 20.0, 0.4, 0.25), Disc(20, 35.0, 0.9, 0.5)),
                 bearings=(Bearing(2, 5e7, 8e7, kxy=1e6, kyx=-1e6, cxx=2e3, cyy=3e3),
                           Bearing(28, 4e7, 6e7, cxx=1e3, cyy=1e3)))


@pytest.mark.parametrize("whirl", ["forward", "backward"])
def test_prohl_against_the_dense_solution_of_the_same_timoshenko_model(whirl):
    shaft = stepped()
    K, M, _ = plane_matrices(shaft, "y", whirl)
    dense = dense_frequencies(K, M)
    top = 0.5 * (dense[11] + dense[12])
    found = critical_speeds(shaft, top, plane="y", whirl=whirl).speeds
    assert found.size == 12
    assert found == pytest.approx(dense[:12], rel=1e-9)


def test_lund_and_unbalance_against_the_dense_solution_of_the_same_timoshenko_model():
    shaft, spin, top = stepped(), 900.0, 12000.0
    found = damped_modes(shaft, top, spin).eigenvalues
    ev = dense_eigenvalues(shaft, spin)
    ev = ev[(ev.imag > 1e-6 * top) & (ev.imag <= top) & (np.abs(ev.real) <= 0.93 * top)]
    ev = ev[np.argsort(ev.imag)]
    assert found.size == ev.size >= 6
    assert found == pytest.approx(ev, rel=1e-9)
    # and shear changes them (the option is not a no-op)
    eb = damped_modes(stepped(shear=False), top, spin).eigenvalues
    assert np.all(found.imag[:eb.size] < eb.imag[:found.size])
    from coleman.shaft.lumped import coupled_matrices

    ub = [Unbalance(10, 1e-4, 0.3), Unbalance(20, 2e-4, 2.0)]
    for W in (300.0, 2500.0):
        X, Y = response_at(shaft, ub, W)
        M, C, K = coupled_matrices(shaft, W)
        F = np.zeros(M.shape[0], dtype=complex)
        for u in ub:
            F[4 * u.station] += u.magnitude * W * W * np.exp(1j * u.angle)
            F[4 * u.station + 2] += -1j * u.magnitude * W * W * np.exp(1j * u.angle)
        q = np.linalg.solve(K - W * W * M + 1j * W * C, F)
        assert np.max(np.abs(X - q[0::4])) <= 1e-10 * np.max(np.abs(q[0::4]))
        assert np.max(np.abs(Y - q[2::4])) <= 1e-10 * np.max(np.abs(q[2::4]))


def test_cowper_coefficient_and_the_lumped_rotary_inertia():
    assert cowper_shear_coefficient(0.1, 0.0, 0.3) == pytest.approx(6 * 1.3 / (7 + 1.8))     # solid: 0.886
    assert cowper_shear_coefficient(1.0, 0.99999, 0.3) == pytest.approx(2 * 1.3 / (4 + 0.9), rel=1e-4)   # thin
    s = Section(0.2, 0.1, 0.04, E, RHO, shear=True, shear_modulus=E / 2.6)
    assert s.shear_coefficient == pytest.approx(cowper_shear_coefficient(0.1, 0.04, 0.3))
    assert s.shear_stiffness == pytest.approx(s.shear_coefficient * E / 2.6 * s.area)
    shaft = Shaft([s, s], discs=(Disc(1, 1.0, 0.5, 0.3),))
    ip, idm = shaft.station_inertias()
    ri = RHO * s.second_moment * 0.2
    assert idm == pytest.approx([ri / 2, 0.3 + ri, ri / 2]) and ip == pytest.approx([ri, 0.5 + 2 * ri, ri])
    assert Shaft([Section(0.2, 0.1)] * 2).station_inertias() == ([0.0] * 3, [0.0] * 3)   # Euler-Bernoulli


@pytest.mark.parametrize("kw, name", [
    (dict(shear=True, shear_modulus=-8e10), "shear_modulus"),
    (dict(shear=True, shear_modulus=6e10), "shear_modulus"),     # nu = E / 2G - 1 = 0.75
    (dict(shear=True, poissons_ratio=0.5), "poissons_ratio"),
    (dict(shear=True, poissons_ratio=-1.0), "poissons_ratio"),
    (dict(shear=True, poissons_ratio=0.3, shear_modulus=8e10), "shear_modulus"),
    (dict(shear="yes"), "shear"),
])
def test_bad_input_names_the_field(kw, name):
    with pytest.raises(ParameterError, match=rf"^{name}\b"):
        Section(0.1, 0.05, 0.0, E, RHO, **kw)


FILE = """
range = ["0 rpm", "60000 rpm"]
shear = true
poissons_ratio = 0.3
[[section]]
length = "50 mm"
outer_diameter = "100 mm"
repeat = 10
[[section]]
length = "50 mm"
outer_diameter = "100 mm"
shear = false
[[section]]
length = "50 mm"
outer_diameter = "100 mm"
shear_modulus = "81 GPa"
[[bearing]]
station = 0
rigid = true
[[bearing]]
station = 12
rigid = true
"""


def test_shaft_file_keys():
    from coleman.io.shaft_file import loads_shaft

    secs = loads_shaft(FILE).shaft.sections
    assert all(s.shear and s.poissons_ratio == 0.3 and s.shear_modulus is None for s in secs[:10])
    assert not secs[10].shear
    assert secs[11].shear and secs[11].shear_modulus == pytest.approx(8.1e10) and secs[11].poissons_ratio is None
    assert not any(s.shear for s in loads_shaft(FILE.replace("shear = true\n", "")).shaft.sections)


@pytest.mark.parametrize("old, new, name", [
    ("poissons_ratio = 0.3", "poissons_ratio = 0.6", r"section\[0\]\.poissons_ratio"),
    ("poissons_ratio = 0.3", 'poissons_ratio = "0.3"', "poissons_ratio"),
    ('shear_modulus = "81 GPa"', 'shear_modulus = "-81 GPa"', r"section\[2\]\.shear_modulus"),
    ('shear_modulus = "81 GPa"', 'shear_modulus = "81 kg"', r"section\[2\]\.shear_modulus"),
    ("shear = false", "shear = 1", r"section\[1\]\.shear"),
    ("poissons_ratio = 0.3", 'poissons_ratio = 0.3\nshear_modulus = "80 GPa"', "shear_modulus"),
])
def test_shaft_file_bad_values_name_the_field(old, new, name):
    from coleman.io.shaft_file import loads_shaft

    with pytest.raises(ParameterError, match=rf"^{name}\b"):
        loads_shaft(FILE.replace(old, new, 1))


def test_command_line_error_is_one_line(tmp_path):
    import subprocess
    import sys

    p = tmp_path / "s.toml"
    p.write_text(FILE.replace("poissons_ratio = 0.3", "poissons_ratio = -1.5"))
    out = subprocess.run([sys.executable, "-m", "coleman.cli", "shaft", "critical-speeds", str(p)],
                         capture_output=True, text=True)
    assert out.returncode == 2 and out.stdout == ""
    assert len(out.stderr.strip().splitlines()) == 1 and "poissons_ratio" in out.stderr, out.stderr
    p.write_text(FILE)
    out = subprocess.run([sys.executable, "-m", "coleman.cli", "shaft", "critical-speeds", str(p), "--json"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
