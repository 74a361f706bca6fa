"""Unbalance response by transfer matrices against the Jeffcott closed form and a dense solution."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from coleman.errors import ParameterError
from coleman.shaft import Bearing, Disc, Section, Shaft
from coleman.shaft.lumped import coupled_matrices
from coleman.shaft.unbalance import Unbalance, response_at, response_peaks, unbalance_response

E, RHO = 2.1e11, 7850.0
EXAMPLES = Path(__file__).resolve().parents[2] / "coleman" / "examples"


def jeffcott(kb=2e6, cb=4e3, m=50.0, L=1.0):
    secs = [Section(L / 2, 0.04, 0.0, E, 0.0)] * 2
    shaft = Shaft(secs, discs=(Disc(1, m),), bearings=(Bearing(0, kb, cxx=cb), Bearing(2, kb, cxx=cb)))
    k = 48 * secs[0].bending_stiffness / L**3

    def exact(W, U=1e-3):
        """Central disc on a massless shaft in series with two damped bearings: X = U W^2 / (k_eff - m W^2)."""
        keff = 1 / (1 / k + 1 / (2 * (kb + 1j * W * cb)))
        return U * W * W / (keff - m * W * W)

    return shaft, exact, math.sqrt(1 / (1 / k + 1 / (2 * kb)) / m)


def test_jeffcott_amplitude_phase_and_self_centring():
    shaft, exact, wn = jeffcott()
    for r in (0.3, 0.9, 1.0, 1.1, 3.0):
        X, Y = response_at(shaft, [Unbalance(1, 1e-3)], r * wn)
        assert X[1] == pytest.approx(exact(r * wn), rel=1e-10)
        assert Y[1] == pytest.approx(-1j * X[1], rel=1e-10)          # a circular forward orbit
    resp = unbalance_response(shaft, [Unbalance(1, 1e-3)], [0.2 * wn, 30 * wn])
    lag = resp.phase(1)
    assert lag[0] < 5 and lag[1] > 175                               # in phase below, opposite above
    assert resp.amplitude(1)[1] == pytest.approx(1e-3 / 50.0, rel=2e-3)   # self-centring: radius -> U / m
    # the 90 degree phase where the real part of k_eff - m W^2 vanishes
    kb, cb, m, k = 2e6, 4e3, 50.0, 48 * Section(0.5, 0.04, 0.0, E, 0.0).bending_stiffness

    def real_part(W):
        return (1 / (1 / k + 1 / (2 * (kb + 1j * W * cb))) - m * W * W).real

    w90 = brentq(real_part, 0.5 * wn, 1.5 * wn)
    assert unbalance_response(shaft, [Unbalance(1, 1e-3)], [w90]).phase(1)[0] == pytest.approx(90.0, abs=1e-6)


def test_peak_and_amplification_factor_against_the_closed_form():
    shaft, exact, wn = jeffcott()
    (p,) = response_peaks(shaft, [Unbalance(1, 1e-3)], np.linspace(0.2 * wn, 3 * wn, 60), 1)
    o = minimize_scalar(lambda w: -abs(exact(w)), bounds=(0.8 * wn, 1.2 * wn), method="bounded",
                        options={"xatol": 1e-12 * wn})
    level = -o.fun / math.sqrt(2)
    n1 = brentq(lambda w: abs(exact(w)) - level, 0.5 * wn, o.x)
    n2 = brentq(lambda w: abs(exact(w)) - level, o.x, 2 * wn)
    assert p.speed == pytest.approx(o.x, rel=1e-7)
    assert p.half_power == pytest.approx((n1, n2), rel=1e-9)
    assert p.amplification_factor == pytest.approx(o.x / (n2 - n1), rel=1e-7)
    assert p.required_margin(above=False) == pytest.approx(0.17 * (1 - 1 / (p.amplification_factor - 1.5)))


def test_close_narrow_peaks_of_anisotropic_bearings_between_grid_points():
    """Light damping and bearings 5 % stiffer in y: the x and y resonances 0.6 % apart, each narrower than
    a thousandth of the speed, both between two points of a 30-point grid (closed form per plane)."""
    L, m, kx, ky, c, U = 1.0, 50.0, 2e6, 2.1e6, 150.0, 1e-3
    secs = [Section(L / 2, 0.04, 0.0, E, 0.0)] * 2
    shaft = Shaft(secs, discs=(Disc(1, m),),
                  bearings=(Bearing(0, kx, ky, cxx=c, cyy=c), Bearing(2, kx, ky, cxx=c, cyy=c)))
    k = 48 * secs[0].bending_stiffness / L**3

    def major(W):   # the orbit's semi-major axis from each plane's Jeffcott response
        X = U * W * W / (1 / (1 / k + 1 / (2 * (kx + 1j * W * c))) - m * W * W)
        Y = -1j * U * W * W / (1 / (1 / k + 1 / (2 * (ky + 1j * W * c))) - m * W * W)
        return (abs(X + 1j * Y) + abs(X - 1j * Y)) / 2

    wx, wy = (math.sqrt(1 / (1 / k + 1 / (2 * kb)) / m) for kb in (kx, ky))
    ws = np.linspace(0.9 * wx, 1.1 * wy, 20001)
    a = np.array([major(w) for w in ws])
    tops = [i for i in range(1, ws.size - 1) if a[i] > a[i - 1] and a[i] >= a[i + 1]]
    exact = [minimize_scalar(lambda w: -major(w), bounds=(ws[i - 1], ws[i + 1]), method="bounded",
                             options={"xatol": 1e-12 * wx}).x for i in tops]
    assert len(exact) == 2
    grid = np.linspace(0.2 * wx, 3 * wx, 30)
    assert np.count_nonzero((grid > 0.99 * wx) & (grid < 1.01 * wy)) == 0
    peaks = response_peaks(shaft, [Unbalance(1, U)], grid, 1)
    assert [p.speed for p in peaks] == pytest.approx(exact, rel=1e-8)
    assert all(p.amplification_factor > 300 for p in peaks)


def test_dense_frequency_response_of_the_same_model():
    secs = [Section(0.1, 0.06 if 5 <= i < 25 else 0.04, 0.01, E, RHO) for i in range(30)]
    shaft = Shaft(secs, discs=(Disc(10, 20.0, 0.4, 0.25), Disc(20, 35.0, 0.9, 0.5)),
                  bearings=(Bearing(2, 5e7, 8e7, kxy=1e6, kyx=-1e6, cxx=2e3, cyy=3e3),
                            Bearing(28, 4e7, 6e7, cxx=1e3, cyy=1e3)))
    ub = [Unbalance(10, 1e-4, 0.3), Unbalance(20, 2e-4, 2.0)]
    for W in (100.0, 700.0, 1500.0):
        X, Y = response_at(shaft, ub, W)
        M, C, K = coupled_matrices(shaft, W)
        F = np.zeros(M.shape[0], dtype=complex)
        for u in ub:
            F[4 * u.station] += u.magnitude * W * W * np.exp(1j * u.angle)
            F[4 * u.station + 2] += -1j * u.magnitude * W * W * np.exp(1j * u.angle)
        q = np.linalg.solve(K - W * W * M + 1j * W * C, F)
        assert np.max(np.abs(X - q[0::4])) <= 1e-10 * np.max(np.abs(q[0::4]))
        assert np.max(np.abs(Y - q[2::4])) <= 1e-10 * np.max(np.abs(q[2::4]))


def test_command_line(tmp_path):
    out = subprocess.run([sys.executable, "-m", "coleman.cli", "shaft", "unbalance",
                          str(EXAMPLES / "compressor_shaft.toml"), "--points", "80", "--operating", "9500", "12500",
                          "--json", "--plot", str(tmp_path / "b.png")], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["peaks"] and all("separation_margin" in p for p in d["peaks"])
    assert len(d["response"]["amplitude_m"]) == 80 and (tmp_path / "b.png").stat().st_size > 10_000


def test_bad_input():
    shaft, _, _ = jeffcott()
    with pytest.raises(ParameterError, match="^magnitude"):
        Unbalance(1, 0.0)
    with pytest.raises(ParameterError, match=r"^unbalance\.station"):
        response_at(shaft, [Unbalance(7, 1e-3)], 10.0)
    with pytest.raises(ParameterError, match="^speeds"):
        unbalance_response(shaft, [Unbalance(1, 1e-3)], [-1.0])
