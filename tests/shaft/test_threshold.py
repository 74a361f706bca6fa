"""The stability threshold speed (eq. S14) and the damped critical speeds (eq. S15): closed forms, a direct
eigenvalue analysis of the same lumped model, the command line."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from coleman.errors import ParameterError
from coleman.io.shaft_file import load_shaft
from coleman.shaft import (Bearing, Disc, Section, Shaft, critical_speeds, damped_critical_speeds, damped_modes,
                           threshold_speed)
from coleman.shaft.lumped import dense_eigenvalues

E = 2.1e11
pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")   # a mode lost while followed fails
EXAMPLES = Path(__file__).resolve().parents[2] / "coleman" / "examples"


def jeffcott(q, c=1.5e3, m=40.0, L=0.8):
    """Central disc on a massless shaft between two pinned supports, a seal at the disc: cross-coupled
    stiffness q (a number, or a table against speed) and damping c.  Its modes solve m s^2 + c s + k -+ i q = 0."""
    secs = [Section(L / 2, 0.04, 0.0, E, 0.0)] * 2
    k = 48 * secs[0].bending_stiffness / L**3
    if isinstance(q, tuple):
        seal = Bearing(1, kxy=q[1], kyx=tuple(-v for v in q[1]), cxx=c, speeds=q[0])
    else:
        seal = Bearing(1, kxy=q, kyx=-q, cxx=c)
    return Shaft(secs, discs=(Disc(1, m),), bearings=(Bearing(0, rigid=True), Bearing(2, rigid=True), seal)), k, m, c


def test_jeffcott_threshold_in_closed_form():
    """q = a Omega: the forward mode's growth rate is zero where q = c omega_n (at s = i omega_n), so the
    threshold is Omega* = c omega_n / a and the whirl frequency at onset omega_n."""
    top = 700.0
    for a in (1.0e3, 2.2e3):
        shaft, k, m, c = jeffcott(((0.0, top), (0.0, a * top)))
        wn = math.sqrt(k / m)
        r = threshold_speed(shaft, (0.0, top), points=6)
        assert r.speed == pytest.approx(c * wn / a, rel=1e-12), a
        assert r.whirl_frequency == pytest.approx(wn, rel=1e-12)
        assert r.whirl_ratio == pytest.approx(wn * a / (c * wn), rel=1e-12)
        assert abs(r.eigenvalue.real) <= 1e-10 * wn and not r.stable


def test_threshold_agrees_with_the_dense_eigenvalues():
    """The example's oil-film rotor: Brent's method on the real part of the dense eigenvalue (lumped.
    dense_eigenvalues, the bearings at each spin) nearest the onset mode gives the same speed."""
    cfg = load_shaft(EXAMPLES / "oil_film_rotor.toml")
    r = threshold_speed(cfg.shaft, cfg.speed_range, points=9)
    assert r.speed is not None and cfg.speed_range[0] < r.speed < cfg.speed_range[1]

    def sigma(w):
        ev = dense_eigenvalues(cfg.shaft, w)
        return ev[np.argmin(np.abs(ev - r.eigenvalue))].real

    dense = brentq(sigma, 0.99 * r.speed, 1.01 * r.speed, xtol=1e-14 * r.speed, rtol=4 * np.finfo(float).eps)
    assert r.speed == pytest.approx(dense, rel=1e-8)
    assert 0.3 < r.whirl_ratio < 0.5                 # sub-synchronous, near the oil film's half frequency
    below = damped_modes(cfg.shaft, cfg.speed_range[1], 0.999 * r.speed).eigenvalues
    above = damped_modes(cfg.shaft, cfg.speed_range[1], 1.001 * r.speed).eigenvalues
    assert below.real.max() < 0 < above.real.max()


def test_stable_and_unstable_from_the_start():
    shaft, *_ = jeffcott(1e5)                        # q < c omega_n at every speed
    r = threshold_speed(shaft, (0.0, 600.0), points=3)
    assert r.stable and r.speed is None and r.to_dict()["threshold"] is None
    shaft, *_ = jeffcott(1e6)                        # q > c omega_n: grows at rest already
    r = threshold_speed(shaft, (0.0, 600.0), points=3)
    assert r.unstable_at_lowest_speed and not r.stable
    with pytest.raises(ParameterError, match="^speed_range"):
        threshold_speed(shaft, (600.0, 100.0))
    with pytest.raises(ParameterError, match="^points"):
        threshold_speed(shaft, (0.0, 600.0), points=1)


def test_damped_critical_speeds_of_the_jeffcott_rotor_in_closed_form():
    """Constant cross-coupling q: the forward mode m s^2 + c s + k - i q = 0 and the backward one (+ i q) have
    damped frequencies that do not change with spin; each crosses the 1x line at its own frequency."""
    q = 2e5
    shaft, k, m, c = jeffcott(q)
    sf = [z for z in np.roots([m, c, k - 1j * q]) if z.imag > 0][0]
    sb = [z for z in np.roots([m, c, k + 1j * q]) if z.imag > 0][0]
    found = damped_critical_speeds(shaft, (0.0, 600.0), points=7)
    assert [f.whirl for f in found] in (["forward", "backward"], ["backward", "forward"])
    for f in found:
        exact = sf if f.whirl == "forward" else sb
        assert f.speed == pytest.approx(exact.imag, rel=1e-12)
        assert f.eigenvalue == pytest.approx(exact, rel=1e-12)
        assert f.forward_fraction == pytest.approx(1.0 if f.whirl == "forward" else 0.0, abs=1e-12)
    assert damped_critical_speeds(shaft, (0.0, 600.0), points=7, whirl="forward")[0].whirl == "forward"


def test_damped_critical_speeds_of_an_undamped_shaft_are_prohls():
    """Undamped, gyroscopic disc, two pinned supports and an elastic bearing: the forward and backward damped
    critical speeds are Prohl's forward and backward critical speeds (synchronous whirl, eq. S4)."""
    secs = [Section(0.1, 0.05, 0.0, E, 7850.0)] * 14
    shaft = Shaft(secs, discs=(Disc(5, 15.0, 0.5, 0.3),),
                  bearings=(Bearing(1, rigid=True), Bearing(13, rigid=True), Bearing(9, 2e7)))
    top = 3000.0
    found = damped_critical_speeds(shaft, (0.0, top), points=7)
    for whirl in ("forward", "backward"):
        prohl = critical_speeds(shaft, top, whirl=whirl).speeds
        mine = [f.speed for f in found if f.whirl == whirl]
        assert len(prohl) >= 2 and mine == pytest.approx(list(prohl), rel=1e-10), whirl


def test_damped_critical_speeds_of_the_compressor_against_the_dense_model():
    """At each crossing the dense eigensolution has an eigenvalue with damped frequency equal to the spin."""
    cfg = load_shaft(EXAMPLES / "compressor_shaft.toml")
    found = damped_critical_speeds(cfg.shaft, cfg.speed_range, points=9)
    assert len(found) >= 2 and "forward" in [f.whirl for f in found]
    for f in found:
        ev = dense_eigenvalues(cfg.shaft, f.speed)
        z = ev[np.argmin(np.abs(ev - f.eigenvalue))]
        assert z == pytest.approx(f.eigenvalue, rel=1e-10) and z.imag == pytest.approx(f.speed, rel=1e-10)


def _run(*argv):
    return subprocess.run([sys.executable, "-m", "coleman.cli", "shaft", *argv], capture_output=True, text=True)


def test_threshold_on_the_command_line(tmp_path):
    out = _run("threshold", str(EXAMPLES / "oil_film_rotor.toml"), "--points", "7", "--json", "--no-progress",
               "--plot", str(tmp_path / "t.png"))
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["stable"] is False and set(d["threshold"]["speed"]) == {"rad_s", "hz", "rpm"}
    cfg = load_shaft(EXAMPLES / "oil_film_rotor.toml")
    direct = threshold_speed(cfg.shaft, cfg.speed_range, points=7)
    assert d["threshold"]["speed"]["rad_s"] == pytest.approx(direct.speed, rel=1e-12)
    assert d["threshold"]["whirl_ratio"] == pytest.approx(direct.whirl_ratio, rel=1e-12)
    assert (tmp_path / "t.png").stat().st_size > 10_000
    text = _run("threshold", str(EXAMPLES / "oil_film_rotor.toml"), "--points", "5", "--no-progress")
    rpm = direct.speed / (2 * math.pi / 60)
    assert text.returncode == 0 and f"Stability threshold speed: {rpm:.2f} rpm" in text.stdout
    assert "whirl ratio" in text.stdout


def test_campbell_json_has_the_damped_critical_speeds_and_the_threshold(tmp_path):
    out = _run("campbell", str(EXAMPLES / "oil_film_rotor.toml"), "--points", "7", "--json", "--no-progress",
               "--plot", str(tmp_path / "c.png"))
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["damped_critical_speeds"] and {"speed", "whirl", "log_decrement"} <= set(d["damped_critical_speeds"][0])
    assert d["stability"]["threshold"]["speed"]["rpm"] > 0
    assert (tmp_path / "c.png").stat().st_size > 10_000


def test_bad_table_on_the_command_line_is_one_line(tmp_path):
    text = (EXAMPLES / "oil_film_rotor.toml").read_text().replace('"3000 rpm", "6000 rpm"', '"6000 rpm", "3000 rpm"', 1)
    p = tmp_path / "bad.toml"
    p.write_text(text)
    out = _run("threshold", str(p))
    assert out.returncode == 2 and out.stdout == "" and len(out.stderr.strip().splitlines()) == 1
    assert "bearing[0].speeds" in out.stderr
