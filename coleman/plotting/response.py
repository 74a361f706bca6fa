"""Bode plot of the imbalance response of a rotor on its pylon
(:class:`coleman.floquet.response_sweep.ImbalanceResponse`).

The function returns the axes it draws on and changes no global matplotlib state.
"""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new

__all__ = ["plot_imbalance_response"]


def plot_imbalance_response(result, axes=None, *, speed_scale: float = 1.0, amplitude_scale: float = 1.0,
                            speed_label: str = r"rotor speed $\Omega$",
                            amplitude_label: str = "hub amplitude (1/rev semi-major axis)"):
    """Hub amplitude (log scale) and phase lag of ``x`` behind ``Q_x`` against rotor speed.

    The shaft-critical speeds are dashed vertical lines, each refined peak a dot (labelled with its
    amplification factor), and the self-excited ranges, where there is no steady response, are
    shaded on both panels.

    Parameters
    ----------
    result : ImbalanceResponse
    axes : pair of matplotlib Axes, optional
        Amplitude (top) and phase (bottom); a new two-row figure when omitted.
    speed_scale, amplitude_scale : float
        Multiply speeds (e.g. rad/s to rpm) and amplitudes (e.g. m to mm).
    speed_label, amplitude_label : str
        Axis labels.

    Returns
    -------
    pair of Axes
    """
    axes = axes_or_new(axes, 2, 1, figsize=(7.5, 6.5), sharex=True)
    ax_a, ax_p = axes
    w = result.speeds * speed_scale
    ax_a.semilogy(w, result.amplitude * amplitude_scale, color="k", lw=1.2, label="semi-major axis")
    amp = result.amplitude * amplitude_scale
    minor = np.array([np.nan if r is None else r.semi_minor for r in result.responses]) * amplitude_scale
    low = np.nanmin(amp, initial=np.inf)
    if np.nanmax(minor, initial=0.0) > 1e-6 * np.nanmax(amp, initial=0.0):
        ax_a.semilogy(w, minor, color="0.55", lw=0.9, ls="-.", label="semi-minor axis")
        low = min(low, np.nanmin(minor, initial=np.inf))
    ax_p.plot(w, result.phase("x"), color="k", lw=1.2, label="x behind $Q_x$")
    ax_p.plot(w, result.phase("y"), color="tab:blue", lw=0.9, ls="--", label="y behind $Q_y$")
    for k, c in enumerate(result.critical):
        for ax in axes:
            ax.axvline(c.speed * speed_scale, color="tab:green", lw=0.9, ls="--",
                       label="shaft-critical (eq. 39)" if (k == 0 and ax is ax_a) else None)
    for p in result.peaks:
        ax_a.plot(p.speed * speed_scale, p.amplitude * amplitude_scale, "o", color="tab:orange", ms=5)
        text = f"AF {p.amplification_factor:.3g}" if p.amplification_factor is not None else "peak"
        ax_a.annotate(text, (p.speed * speed_scale, p.amplitude * amplitude_scale), textcoords="offset points",
                      xytext=(4, 4), fontsize=8)
    for k, (a, b) in enumerate(result.unstable):
        for ax in axes:
            ax.axvspan(a * speed_scale, b * speed_scale, color="tab:red", alpha=0.15, lw=0,
                       label="self-excited: no steady response" if (k == 0 and ax is ax_a) else None)
    top = np.nanmax(amp, initial=0.0)
    if top > 0:   # the amplitude grows as omega^2 from zero speed: keep three decades below the peak
        ax_a.set_ylim(bottom=max(0.8 * low, 1e-3 * top), top=1.5 * top)
    ax_a.set_ylabel(amplitude_label)
    ax_p.set_ylabel("phase lag [deg]")
    ax_p.set_ylim(0, 360)
    ax_p.set_yticks([0, 90, 180, 270, 360])
    ax_p.set_xlabel(speed_label)
    ax_a.legend(fontsize=8, loc="best")
    ax_p.legend(fontsize=8, loc="best")
    ax_a.set_title("Imbalance response of the rotor on its pylon", fontsize=10)
    return axes
