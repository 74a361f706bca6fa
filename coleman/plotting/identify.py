"""Plots of the identification fits (:mod:`coleman.identify`): the added-mass line, the free decay and the
Bode plot of a modal fit to a hub frequency response.

Functions return the artists they draw and change no global matplotlib state.
"""

from __future__ import annotations

import math

import numpy as np

from .axes import axes_or_new

__all__ = ["plot_added_mass_fit", "plot_decay_fit", "plot_modal_fit"]


def plot_added_mass_fit(fit, ax=None):
    """``1/w^2`` against added mass: the data and the fitted line (report p. 9).

    Parameters
    ----------
    fit : AddedMassFit
    ax : matplotlib Axes, optional

    Returns
    -------
    list of artists
        The measured points and the fitted line.
    """
    ax = axes_or_new(ax)
    dm, y = fit.points[:, 0], fit.points[:, 1]
    lo = min(0.0, float(dm.min()))
    span = float(dm.max()) - lo
    xs = np.linspace(lo, float(dm.max()) + 0.05 * span, 50)
    arts = ax.plot(dm, y, "o", color="k", label="measured")
    arts += ax.plot(xs, fit.intercept + fit.slope * xs, "-", color="C0",
                    label=f"fit: K_x = {fit.stiffness:.4g} N/m, M_x = {fit.mass:.4g} kg")
    ax.set_xlabel("added mass dM [kg]")
    ax.set_ylabel("1 / w_f^2  [s^2/rad^2]")
    ax.set_title("Added-mass test: 1/w_f^2 = (M_x + dM)/K_x")
    ax.legend(loc="best")
    return arts


def plot_decay_fit(fit, ax=None):
    """A free-decay record, the fitted curve and its envelope ``c +- A e^{-sigma t}``.

    Parameters
    ----------
    fit : DecayFit
    ax : matplotlib Axes, optional

    Returns
    -------
    list of artists
        Record, fit, both envelope lines and (when found) the peaks.
    """
    ax = axes_or_new(ax)
    fine = np.linspace(fit.t[0], fit.t[-1], max(2000, 40 * int(math.ceil(fit.cycles))))
    env = abs(fit.amplitude) * np.exp(-fit.sigma * (fine - fit.t[0]))
    arts = ax.plot(fit.t, fit.x, ".", ms=2, color="0.5", label="record")
    arts += ax.plot(fine, fit.model(fine), "-", lw=1, color="C0",
                    label=f"fit: sigma = {fit.sigma:.4g} 1/s, w_d = {fit.damped_frequency:.4g} rad/s")
    arts += ax.plot(fine, fit.offset + env, "--", lw=1, color="C3", label="envelope")
    arts += ax.plot(fine, fit.offset - env, "--", lw=1, color="C3")
    if len(fit.peaks):
        arts += ax.plot(fit.peaks[:, 0] + fit.t[0], fit.peaks[:, 1], "x", color="C2", label="peaks")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("displacement x")
    ax.set_title("Free decay: x ~ A exp(-sigma t) cos(w_d t + phi) + c")
    ax.legend(loc="best")
    return arts


_PHASE_CENTRE = {"receptance": -90.0, "mobility": 0.0, "accelerance": 90.0}
_RESPONSE_LABEL = {"receptance": "receptance |x/F|", "mobility": "mobility |v/F|", "accelerance": "accelerance |a/F|"}


def _phase_deg(z, centre: float) -> np.ndarray:
    """Phase of ``z`` in degrees, wrapped into ``centre +- 180`` (a driving point's response stays inside)."""
    return centre + np.mod(np.degrees(np.angle(z)) - centre + 180.0, 360.0) - 180.0


def plot_modal_fit(fit, ax=None):
    """Bode plot of a hub frequency response and its modal fit: magnitude (log scale) and phase [deg] vs Hz.

    Parameters
    ----------
    fit : ModalFit
    ax : pair of matplotlib Axes, optional
        Magnitude and phase axes (a new figure with both, stacked, when omitted).

    Returns
    -------
    list of artists
        Measured and fitted magnitude and phase, and the fitted natural frequencies.
    """
    ax_mag, ax_ph = axes_or_new(ax, nrows=2, sharex=True, figsize=(7.0, 6.0))
    lo, hi = float(fit.w[0]), float(fit.w[-1])
    fine = np.geomspace(lo, hi, max(2000, 4 * fit.w.size))
    for wj, zj in zip(fit.frequency, fit.damping_ratio):  # resolve each peak in the fitted curve
        if lo < wj < hi:
            fine = np.union1d(fine, wj * (1.0 + zj * np.linspace(-3.0, 3.0, 61)))
    fine = fine[(fine >= lo) & (fine <= hi)]
    model = fit.model(fine)
    centre = _PHASE_CENTRE[fit.response]
    hz, fine_hz = fit.w / (2 * math.pi), fine / (2 * math.pi)
    arts = ax_mag.semilogy(hz, np.abs(fit.measured), ".", ms=3, color="0.4", label="measured")
    label = ", ".join(f"{w / (2 * math.pi):.4g} Hz" for w in fit.frequency)
    arts += ax_mag.semilogy(fine_hz, np.abs(model), "-", lw=1.2, color="C0",
                            label=f"fit: {fit.n_modes} mode(s) at {label}")
    arts += ax_ph.plot(hz, _phase_deg(fit.measured, centre), ".", ms=3, color="0.4", label="measured")
    arts += ax_ph.plot(fine_hz, _phase_deg(model, centre), "-", lw=1.2, color="C0", label="fit")
    for wj in fit.frequency:
        arts.append(ax_mag.axvline(wj / (2 * math.pi), ls=":", lw=0.8, color="C3"))
        arts.append(ax_ph.axvline(wj / (2 * math.pi), ls=":", lw=0.8, color="C3"))
    ax_mag.set_ylabel(f"{_RESPONSE_LABEL[fit.response]}  [{fit.unit}]")
    ax_mag.set_title("Hub frequency response and its modal fit (shake test)")
    ax_mag.legend(loc="best", fontsize="small")
    ax_ph.set_ylabel("phase [deg]")
    ax_ph.set_xlabel("frequency f [Hz]")
    ax_ph.set_yticks(centre + np.arange(-180.0, 181.0, 45.0))
    ax_ph.set_ylim(centre - 190.0, centre + 190.0)
    return arts
