"""Pinned supports in Lund's method and the unbalance response (eq. S10): against Prohl, a closed form and
the independent lumped model of tests/reference/shaft_model.py."""

import math

import numpy as np
import pytest
from reference import shaft_model

from coleman.shaft import Bearing, Disc, Section, Shaft, critical_speeds, damped_modes
from coleman.shaft.lumped import dense_eigenvalues
from coleman.shaft.unbalance import Unbalance, response_at

E, RHO = 2.1e11, 7850.0


def reference(shaft, spin_dependent=None):
    """The reference model's dict for a coleman Shaft (plain numbers only)."""
    return {"sections": [(s.length, s.bending_stiffness, s.mass) for s in shaft.sections],
            "discs": [(d.station, d.mass, d.polar_inertia, d.diametral_inertia) for d in shaft.discs],
            "bearings": [{"station": b.station, "pinned": b.rigid, "K": [[b.kxx, b.kxy], [b.kyx, b.kyy]],
                          "C": [[b.cxx, b.cxy], [b.cyx, b.cyy]]} for b in shaft.bearings]}


@pytest.mark.parametrize("whirl", ["forward", "backward"])
def test_lund_on_pinned_supports_equals_prohl(whirl):
    """Undamped shaft with a gyroscopic disc on two pinned supports and a third elastic one: at a spin equal to
    a Prohl critical speed Lund has an undamped mode at that frequency; at zero spin every Lund frequency is a
    Prohl natural frequency of one of the two planes."""
    secs = [Section(0.1, 0.05, 0.0, E, RHO)] * 14
    shaft = Shaft(secs, discs=(Disc(5, 15.0, 0.5, 0.3),),
                  bearings=(Bearing(1, rigid=True), Bearing(13, rigid=True), Bearing(9, 2e7)))
    for w in critical_speeds(shaft, 6000.0, whirl=whirl).speeds[:3]:
        modes = damped_modes(shaft, 6000.0, spin=w)
        assert np.min(np.abs(modes.frequencies - w)) <= 1e-10 * w
        assert np.all(np.abs(modes.eigenvalues.real) <= 1e-9 * np.abs(modes.eigenvalues))
    # at zero spin, anisotropic elastic bearing: Lund's frequencies are Prohl's of the x and the y plane
    still = Shaft(secs, discs=(Disc(5, 15.0, 0.0, 0.3),),
                  bearings=(Bearing(1, rigid=True), Bearing(13, rigid=True), Bearing(9, 2e7, 5e7)))
    planes = np.sort(np.concatenate([critical_speeds(still, 6000.0, plane=p).speeds for p in ("x", "y")]))
    assert planes.size >= 8
    assert damped_modes(still, 6000.0).frequencies == pytest.approx(planes, rel=1e-10)
    # isotropic at zero spin: every Prohl frequency twice (coincident x and y modes, counted with multiplicity)
    iso = Shaft(secs, discs=(Disc(5, 15.0, 0.0, 0.3),), bearings=shaft.bearings)
    assert damped_modes(iso, 3000.0).frequencies == pytest.approx(np.repeat(critical_speeds(iso, 3000.0).speeds, 2),
                                                                   rel=1e-10)


def test_lund_with_pinned_supports_against_the_dense_models():
    """Damped, cross-coupled, with pinned supports: every eigenvalue vs dense_eigenvalues and vs the reference."""
    secs = [Section(0.1, 0.06 if 4 <= i < 16 else 0.04, 0.01, E, RHO) for i in range(20)]
    shaft = Shaft(secs, discs=(Disc(7, 20.0, 0.4, 0.25), Disc(14, 25.0, 0.6, 0.3)),
                  bearings=(Bearing(0, rigid=True), Bearing(20, rigid=True),
                            Bearing(10, 3e6, 5e6, kxy=2e6, kyx=-2e6, cxx=3e3, cyy=2e3)))
    top = 4000.0
    for spin in (0.0, 900.0):
        found = damped_modes(shaft, top, spin).eigenvalues
        for ev in (dense_eigenvalues(shaft, spin), shaft_model.eigenvalues(reference(shaft), spin)):
            ev = ev[(ev.imag > 1e-6 * top) & (ev.imag <= top) & (np.abs(ev.real) <= 0.93 * top)]
            ev = ev[np.argsort(ev.imag)]
            assert found.size == ev.size >= 8
            assert found == pytest.approx(ev, rel=1e-9)


def test_unbalance_of_a_pinned_jeffcott_rotor_in_closed_form():
    """Central disc on a massless shaft on two pinned supports with a damper at the disc:
    X = U W^2 / (48 EI / L^3 - m W^2 + i W c), a circular forward orbit, zero at the supports."""
    m, L, c, U = 40.0, 0.8, 1.5e3, 2e-4
    secs = [Section(L / 2, 0.04, 0.0, E, 0.0)] * 2
    shaft = Shaft(secs, discs=(Disc(1, m),),
                  bearings=(Bearing(0, rigid=True), Bearing(2, rigid=True), Bearing(1, 0.0, cxx=c)))
    k = 48 * secs[0].bending_stiffness / L**3
    wn = math.sqrt(k / m)
    for r in (0.4, 1.0, 2.5):
        W = r * wn
        X, Y = response_at(shaft, [Unbalance(1, U, 0.7)], W)
        exact = U * W * W * np.exp(0.7j) / (k - m * W * W + 1j * W * c)
        assert X[1] == pytest.approx(exact, rel=1e-10)
        assert Y[1] == pytest.approx(-1j * exact, rel=1e-10)
        assert abs(X[0]) <= 1e-12 * abs(X[1]) and abs(Y[2]) <= 1e-12 * abs(X[1])


def test_unbalance_of_a_uniform_pinned_shaft_against_the_reference():
    """Uniform pinned-pinned shaft with distributed mass, two unbalances, a damped cross-coupled mid bearing:
    every station's amplitude vs the separately written lumped model."""
    L, N = 1.6, 16
    secs = [Section(L / N, 0.05, 0.0, E, RHO)] * N
    shaft = Shaft(secs, discs=(Disc(5, 8.0, 0.05, 0.03),),
                  bearings=(Bearing(0, rigid=True), Bearing(N, rigid=True),
                            Bearing(11, 1e6, 2e6, kxy=5e5, kyx=-5e5, cxx=800.0, cyy=600.0)))
    ub = [Unbalance(5, 1e-4, 0.0), Unbalance(12, 5e-5, 2.0)]
    first = (math.pi / L) ** 2 * math.sqrt(secs[0].bending_stiffness / (RHO * secs[0].area))
    for W in (0.3 * first, 0.98 * first, 2.7 * first):
        X, Y = response_at(shaft, ub, W)
        Xr, Yr = shaft_model.unbalance_response(reference(shaft), [(u.station, u.magnitude, u.angle) for u in ub], W)
        scale = max(np.max(np.abs(Xr)), np.max(np.abs(Yr)))
        assert np.max(np.abs(X - Xr)) <= 1e-10 * scale and np.max(np.abs(Y - Yr)) <= 1e-10 * scale
        assert X[0] == 0 or abs(X[0]) <= 1e-12 * scale
