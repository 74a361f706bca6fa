"""Prohl's transfer matrices against closed forms and against a dense eigensolution of the same lumped model."""

import math

import numpy as np
import pytest

from coleman.errors import ParameterError
from coleman.shaft import Bearing, Disc, Section, Shaft, critical_speeds
from coleman.shaft.lumped import count_below, dense_frequencies, plane_matrices
from coleman.shaft.prohl import mode_shape, residual

E, RHO = 2.1e11, 7850.0


def uniform(L, D, N, **kw):
    return [Section(L / N, D, 0.0, E, RHO)] * N


def beam_frequency(beta_l, L, s):
    """Euler-Bernoulli beam: omega = (beta L / L)^2 sqrt(E I / (rho A))."""
    return (beta_l / L) ** 2 * math.sqrt(s.bending_stiffness / (RHO * s.area))


def test_simply_supported_beam_converges_to_the_continuous_frequencies():
    L, D = 2.0, 0.05
    errors = []
    for N in (10, 20, 40):
        secs = uniform(L, D, N)
        shaft = Shaft(secs, bearings=(Bearing(0, rigid=True), Bearing(N, rigid=True)))
        exact = np.array([beam_frequency(k * math.pi, L, secs[0]) for k in (1, 2, 3)])
        found = critical_speeds(shaft, 1.1 * exact[-1]).speeds
        assert found.size == 3
        errors.append(np.abs(found / exact - 1))
    assert np.all(errors[1] < 1e-3)                       # 0.1 % with 20 stations
    assert np.all(errors[1] / errors[0] < 1 / 12) and np.all(errors[2] / errors[1] < 1 / 12)  # ~ N^-4


def test_free_free_beam():
    L, D, N = 2.0, 0.05, 80
    secs = uniform(L, D, N)
    exact = np.array([beam_frequency(b, L, secs[0]) for b in (4.730040745, 7.853204624)])
    found = critical_speeds(Shaft(secs), 1.05 * exact[-1], omega_min=1.0).speeds
    assert np.all(np.abs(found / exact - 1) < 1e-3)
    coarse = critical_speeds(Shaft(uniform(L, D, 40)), 1.05 * exact[-1], omega_min=1.0).speeds
    assert np.all(np.abs(found / exact - 1) < np.abs(coarse / exact - 1))   # converging
    # and the two rigid-body modes sit at zero: counted there, not in (1, ...)
    K, M, _ = plane_matrices(Shaft(secs))
    assert count_below(K, M, 1.0) == 2


def test_jeffcott_rotor():
    m, L = 50.0, 1.0
    secs = [Section(L / 2, 0.04, 0.0, E, 0.0)] * 2
    shaft = Shaft(secs, discs=(Disc(1, m),), bearings=(Bearing(0, rigid=True), Bearing(2, rigid=True)))
    (w,) = critical_speeds(shaft, 1e4).speeds
    assert w == pytest.approx(math.sqrt(48 * secs[0].bending_stiffness / (m * L**3)), rel=1e-12)


@pytest.mark.parametrize("whirl, sign", [("forward", -1.0), ("backward", 1.0)])
def test_gyroscopic_disc_off_centre(whirl, sign):
    """Disc at a = L/3 on a massless simply supported shaft: the 2 x 2 flexibility in closed form."""
    L, a, m, Ip, Id = 1.2, 0.4, 30.0, 1.2, 0.7
    b = L - a
    sec = Section(a, 0.05, 0.0, E, 0.0)
    shaft = Shaft([sec, Section(b, 0.05, 0.0, E, 0.0)], discs=(Disc(1, m, Ip, Id),),
                  bearings=(Bearing(0, rigid=True), Bearing(2, rigid=True)))
    EI = sec.bending_stiffness
    F = np.array([[a * a * b * b, a * b * (b - a)], [a * b * (b - a), 3 * a * a - 3 * a * L + L * L]]) / (3 * EI * L)
    Kd = np.linalg.inv(F)
    J = Id + sign * Ip
    # det(Kd - w^2 diag(m, J)) = 0, a quadratic in w^2
    c = [m * J, -(Kd[0, 0] * J + Kd[1, 1] * m), np.linalg.det(Kd)]
    w2 = np.sort(np.roots(c).real)
    exact = np.sqrt(w2[w2 > 0])
    found = critical_speeds(shaft, 1.2 * exact.max(), whirl=whirl).speeds
    assert found == pytest.approx(exact, rel=1e-10)


def test_rigid_rotor_on_flexible_bearings():
    """A (nearly) rigid rotor: bounce and rock modes of m, I_d on k1, k2 in closed form."""
    L, k1, k2 = 1.0, 2e6, 3e6
    secs = [Section(L / 2, 0.3, 0.0, 1e21, 0.0)] * 2
    m, Id = 200.0, 15.0
    shaft = Shaft(secs, discs=(Disc(1, m, 0.0, Id),), bearings=(Bearing(0, k1), Bearing(2, k2)))
    a = b = L / 2
    Kr = np.array([[k1 + k2, k2 * b - k1 * a], [k2 * b - k1 * a, k1 * a * a + k2 * b * b]])
    exact = np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(np.diag([m, Id]), Kr)).real))
    found = critical_speeds(shaft, 1.5 * exact.max()).speeds
    assert found == pytest.approx(exact, rel=1e-8)


def test_dense_eigensolution_of_the_same_lumped_model():
    """Twenty roots of a stepped shaft with discs and flexible bearings: transfer matrices vs scipy eig."""
    secs = [Section(0.1, 0.06 if 5 <= i < 25 else 0.04, 0.01, E, RHO) for i in range(30)]
    shaft = Shaft(secs, discs=(Disc(10, 20.0, 0.4, 0.25), Disc(20, 35.0, 0.9, 0.5)),
                  bearings=(Bearing(2, 5e7, 8e7), Bearing(28, 4e7, 6e7)))
    for plane in ("x", "y"):
        for whirl in ("forward", "backward"):
            K, M, _ = plane_matrices(shaft, plane, whirl)
            dense = dense_frequencies(K, M)
            top = 0.5 * (dense[19] + dense[20])
            found = critical_speeds(shaft, top, plane=plane, whirl=whirl).speeds
            assert found.size == 20
            assert found == pytest.approx(dense[:20], rel=1e-9)


def test_residual_vanishes_and_mode_shape_is_the_eigenvector():
    secs = uniform(1.5, 0.05, 12)
    shaft = Shaft(secs, discs=(Disc(4, 10.0, 0.1, 0.05),), bearings=(Bearing(1, 3e6), Bearing(11, rigid=True)))
    cs = critical_speeds(shaft, 2000.0)
    K, M, keep = plane_matrices(shaft)
    for w, y in zip(cs.speeds, cs.mode_shapes):
        assert abs(residual(shaft, w)) < 1e-9 * abs(residual(shaft, 0.9 * w)) + 1e-300
        yf, th = mode_shape(shaft, w)
        q = np.empty(2 * shaft.stations)
        q[0::2], q[1::2] = yf, th
        q = q[keep]
        r = (K - w * w * M) @ q
        assert np.linalg.norm(r) <= 1e-7 * np.linalg.norm(K @ q)
        assert abs(y[11]) < 1e-12 and max(abs(y)) == 1.0


def test_to_dict_vocabulary():
    shaft = Shaft(uniform(1.0, 0.05, 4), bearings=(Bearing(0, rigid=True), Bearing(4, rigid=True)))
    d = critical_speeds(shaft, 1000.0).to_dict()
    (c,) = d["critical_speeds"]
    assert set(c["speed"]) == {"rad_s", "hz", "rpm"} and len(c["mode_shape"]) == 5
    assert d["plane"] == "x" and d["whirl"] == "forward" and "Brent" in d["method"]


@pytest.mark.parametrize("make, name", [
    (lambda: Section(0.0, 0.05), "length"),
    (lambda: Section(0.1, 0.05, 0.06), "inner_diameter"),
    (lambda: Bearing(0, -1.0), "kxx"),
    (lambda: Disc(0, -2.0), "mass"),
    (lambda: Shaft([Section(0.1, 0.05)], bearings=(Bearing(2, 1e6),)), r"bearing\[0\]\.station"),
    (lambda: Shaft([Section(0.1, 0.05)], bearings=(Bearing(0, 1e6), Bearing(0, 2e6))), r"bearing\[1\]\.station"),
    (lambda: Shaft([]), "sections"),
    (lambda: critical_speeds(Shaft([Section(0.1, 0.05)]), -1.0), "omega_max"),
])
def test_bad_input_names_the_field(make, name):
    with pytest.raises(ParameterError, match=rf"^{name}\b"):
        make()
