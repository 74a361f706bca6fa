"""The Bode plot of the imbalance response (:func:`coleman.plotting.response.plot_imbalance_response`)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from coleman.floquet.imbalance import HubImbalance
from coleman.floquet.response_sweep import imbalance_response
from coleman.io.rotor_file import load_rotor
from coleman.models import example_file


def test_bode_plot_marks_critical_speeds_peaks_and_shades_the_unstable_range():
    cfg = load_rotor(example_file("one_damper_inoperative"), per_blade=True)
    lo, hi = cfg.speed_range
    res = imbalance_response(cfg.bladed_rotor(), np.linspace(lo, hi, 41), HubImbalance(0.2), nominal=cfg.rotor)
    fig = Figure()
    ax_a, ax_p = res.plot(fig.subplots(2, 1, sharex=True), speed_scale=30 / np.pi, amplitude_scale=1e3)
    assert ax_a.get_yscale() == "log" and ax_p.get_ylim() == (0, 360)
    shaded = [p for p in ax_a.patches if p.get_label() == "self-excited: no steady response"]
    assert len(shaded) == len(res.unstable) == 1
    xs = [ln.get_xdata()[0] for ln in ax_a.lines if ln.get_label() == "shaft-critical (eq. 39)" or
          (ln.get_linestyle() == "--" and ln.get_color() == "tab:green")]
    np.testing.assert_allclose(sorted(xs), np.array(res.shaft_critical) * 30 / np.pi)
    curve = ax_a.lines[0].get_ydata()
    assert np.isnan(curve).sum() == np.isnan(res.amplitude).sum() > 0      # blank where there is no response
    assert len(ax_a.texts) == len(res.peaks) >= 1
