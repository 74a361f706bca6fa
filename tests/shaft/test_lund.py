"""Lund's damped transfer matrices against closed forms, Prohl's method and a dense eigensolution."""

import numpy as np
import pytest

from coleman.errors import ParameterError
from coleman.shaft import Bearing, Disc, Section, Shaft, critical_speeds
from coleman.shaft.lumped import dense_eigenvalues
from coleman.shaft.lund import damped_modes, determinant

E, RHO = 2.1e11, 7850.0


def test_rigid_rotor_bounce_with_cross_coupled_bearings():
    """m s^2 + 2 c s + 2 (k -+ i q) = 0 for the bounce of a rigid rotor on two bearings [[k, q], [-q, k]]."""
    k, c, q, m = 2e6, 800.0, 3e5, 50.0
    secs = [Section(0.25, 0.3, 0.0, 1e21, 0.0)] * 2
    shaft = Shaft(secs, discs=(Disc(1, m, 0.0, 1.0),),
                  bearings=(Bearing(0, k, k, q, -q, c, c), Bearing(2, k, k, q, -q, c, c)))
    found = damped_modes(shaft, 400.0).eigenvalues
    exact = np.concatenate([np.roots([m, 2 * c, 2 * (k - 1j * q)]), np.roots([m, 2 * c, 2 * (k + 1j * q)])])
    exact = np.sort_complex(exact[exact.imag > 0])
    assert found.size == 2
    assert np.sort_complex(found) == pytest.approx(exact, rel=1e-9)
    assert max(found.real) > 0          # q > c omega_n: the cross-coupled stiffness drives the forward mode


@pytest.mark.parametrize("whirl", ["forward", "backward"])
def test_prohl_and_lund_agree_on_an_undamped_shaft(whirl):
    """At a spin equal to a Prohl critical speed, Lund's shaft has a mode at that frequency (synchronous whirl)."""
    secs = [Section(0.1, 0.05, 0.0, E, RHO)] * 12
    shaft = Shaft(secs, discs=(Disc(3, 15.0, 0.5, 0.3),), bearings=(Bearing(0, 3e7), Bearing(12, 3e7)))
    for w in critical_speeds(shaft, 5000.0, whirl=whirl).speeds[:2]:
        modes = damped_modes(shaft, 5000.0, spin=w)
        assert np.min(np.abs(modes.frequencies - w)) <= 1e-10 * w
        assert np.all(np.abs(modes.eigenvalues.real) <= 1e-9 * np.abs(modes.eigenvalues))  # undamped


@pytest.mark.parametrize("spin", [0.0, 800.0])
def test_dense_eigensolution_of_the_same_lumped_model(spin):
    """A stepped shaft, two discs, anisotropic damped bearings with cross-coupling: every eigenvalue."""
    secs = [Section(0.1, 0.06 if 5 <= i < 25 else 0.04, 0.01, E, RHO) for i in range(30)]
    shaft = Shaft(secs, discs=(Disc(10, 20.0, 0.4, 0.25), Disc(20, 35.0, 0.9, 0.5)),
                  bearings=(Bearing(2, 5e7, 8e7, kxy=1e6, kyx=-1e6, cxx=2e3, cyy=3e3),
                            Bearing(28, 4e7, 6e7, cxx=1e3, cyy=1e3)))
    top = 3000.0
    found = damped_modes(shaft, top, spin).eigenvalues
    ev = dense_eigenvalues(shaft, spin)
    ev = ev[(ev.imag > 1e-6 * top) & (ev.imag <= top) & (np.abs(ev.real) <= 0.93 * top)]
    ev = ev[np.argsort(ev.imag)]
    assert found.size == ev.size >= 14
    assert found == pytest.approx(ev, rel=1e-9)


def test_log_decrement_and_vocabulary():
    secs = [Section(0.1, 0.05, 0.0, E, RHO)] * 6
    shaft = Shaft(secs, discs=(Disc(3, 20.0),), bearings=(Bearing(0, 5e7, cxx=2e3), Bearing(6, 5e7, cxx=2e3)))
    m = damped_modes(shaft, 1000.0)
    z = m.eigenvalues[0]
    assert m.log_decrements[0] == pytest.approx(-2 * np.pi * z.real / z.imag)
    assert 0 < m.damping_ratios[0] < 0.1
    d = m.to_dict()
    assert set(d["modes"][0]) == {"frequency", "growth_rate_per_s", "log_decrement"}
    assert set(d["spin"]) == {"rad_s", "hz", "rpm"}
    D, L = determinant(shaft, [z, z * 1.01])
    assert abs(D[0]) < 1e-9 * abs(D[1])


def test_bad_input_is_refused():
    secs = [Section(0.1, 0.05)] * 4
    with pytest.raises(ParameterError, match="^spin"):
        damped_modes(Shaft(secs, bearings=(Bearing(0, 1e7), Bearing(4, 1e7))), 100.0, spin=-1.0)
