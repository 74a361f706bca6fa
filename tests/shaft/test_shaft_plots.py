"""The unbalance response's Bode and polar plots, and the Campbell markers, draw what the results hold."""

from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from coleman.io.shaft_file import load_shaft
from coleman.plotting.shaft import _unbalance_axes
from coleman.shaft import Bearing, Disc, Section, Shaft, campbell, damped_critical_speeds
from coleman.shaft.unbalance import Unbalance, response_peaks, unbalance_response

EXAMPLES = Path(__file__).resolve().parents[2] / "coleman" / "examples"


def test_bode_and_polar_plot_of_the_unbalance_response():
    secs = [Section(0.5, 0.04, 0.0, 2.1e11, 0.0)] * 2
    shaft = Shaft(secs, discs=(Disc(1, 50.0),), bearings=(Bearing(0, 2e6, cxx=4e3), Bearing(2, 2e6, cxx=4e3)))
    speeds = np.linspace(20.0, 600.0, 120)
    ub = [Unbalance(1, 1e-3)]
    resp = unbalance_response(shaft, ub, speeds)
    peaks = response_peaks(shaft, ub, speeds, 1)
    amp, ph, pol = resp.plot(1, _unbalance_axes(Figure()), peaks)
    assert pol.name == "polar" and pol.get_theta_direction() == -1         # lag against the rotation
    theta, r = pol.lines[0].get_data()
    assert np.degrees(theta) == pytest.approx(resp.phase(1)) and r == pytest.approx(resp.amplitude(1) * 1e6)
    assert amp.lines[0].get_ydata() == pytest.approx(resp.amplitude(1) * 1e6)
    assert ph.lines[0].get_ydata() == pytest.approx(resp.phase(1))
    assert any("peak" in t.get_text() for t in pol.texts) and len(peaks) == 1
    assert "phase lag" in ph.get_ylabel() and "Polar" in pol.get_title()


def test_campbell_marks_the_damped_critical_speeds():
    cfg = load_shaft(EXAMPLES / "compressor_shaft.toml")
    grid = campbell(cfg.shaft, np.linspace(0.0, cfg.speed_range[1], 5), cfg.speed_range[1])
    crit = damped_critical_speeds(cfg.shaft, cfg.speed_range, grid=grid)
    top, _ = grid.plot(Figure().subplots(2, 1), crit)
    marks = [ln for ln in top.lines if ln.get_marker() == "D"]
    assert len(marks) == len(crit) >= 2
    assert [ln.get_xdata()[0] for ln in marks] == pytest.approx([c.speed * 30 / np.pi for c in crit])
