"""Shaft charts: critical-speed mode shapes, the Campbell diagram (with the damped critical speeds and the
threshold speed), the critical speed map and the unbalance response (Bode and polar)."""

from __future__ import annotations

from .axes import axes_or_new

__all__ = ["plot_mode_shapes", "plot_campbell", "plot_speed_map", "plot_unbalance"]


def plot_mode_shapes(result, ax=None):
    """Deflection against axial position for every critical speed of ``result``, labelled in rpm.

    Parameters
    ----------
    result : coleman.shaft.prohl.CriticalSpeeds
    ax : matplotlib Axes, optional

    Returns
    -------
    list of Line2D
    """
    from ..rotor.speed import to_rpm

    ax = axes_or_new(ax, figsize=(7.0, 3.5))
    lines = []
    for w, y in zip(result.speeds, result.mode_shapes):
        lines += ax.plot(result.positions, y, marker=".", ms=3, label=f"{to_rpm(w):.0f} rpm")
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("axial position [m]")
    ax.set_ylabel("deflection (largest 1)")
    ax.set_title(f"{result.whirl} whirl, plane {result.plane}: critical-speed mode shapes (Prohl)", fontsize=9)
    if lines:
        ax.legend(fontsize=7, loc="best", ncol=2)
    return lines


def plot_campbell(result, axes=None, critical=(), threshold=None):
    """Campbell diagram of :class:`coleman.shaft.lund.Campbell`: damped frequencies against spin with the
    1x (synchronous) line, and the logarithmic decrements, rpm and cycles per minute; the damped critical
    speeds marked on the 1x line (filled: forward whirl, open: backward) and the threshold speed as a
    vertical line with its onset frequency.

    Parameters
    ----------
    result : coleman.shaft.lund.Campbell
    axes : pair of matplotlib Axes, optional
    critical : sequence of coleman.shaft.damped_critical.DampedCriticalSpeed
        Marked on the 1x line.
    threshold : coleman.shaft.threshold.ThresholdSpeed, optional
        Its speed drawn as a vertical line on both panels.

    Returns
    -------
    pair of Axes
    """
    import numpy as np

    from ..rotor.speed import to_rpm

    axes = axes_or_new(axes, 2, 1, figsize=(7.0, 6.0), sharex=True)
    top, bottom = axes
    for m in result.modes:
        rpm = to_rpm(m.spin)
        top.plot(np.full(m.frequencies.shape, rpm), to_rpm(m.frequencies), "o", ms=3, color="tab:blue")
        bottom.plot(np.full(m.frequencies.shape, rpm), m.log_decrements, "o", ms=3, color="tab:blue")
    spin_max = to_rpm(max(result.spins.max(), 1e-9))
    top.plot([0, spin_max], [0, spin_max], color="tab:red", lw=1.2, label="1x (synchronous)")
    for k, c in enumerate(critical):
        fwd = c.whirl == "forward"
        top.plot(to_rpm(c.speed), to_rpm(c.speed), "D", ms=7, mfc="tab:red" if fwd else "white", mec="tab:red",
                 label=(f"damped critical speeds ({'filled: forward' if fwd else 'open: backward'})"
                        if k == 0 else None))
        top.annotate(f"{to_rpm(c.speed):.0f}", (to_rpm(c.speed), to_rpm(c.speed)), textcoords="offset points",
                     xytext=(8, -12) if fwd else (-30, 6), fontsize=7, color="tab:red")
    if threshold is not None and threshold.speed is not None:
        for ax in axes:
            ax.axvline(to_rpm(threshold.speed), color="tab:purple", ls="--", lw=1.1)
        top.plot(to_rpm(threshold.speed), to_rpm(threshold.whirl_frequency), "*", ms=11, color="tab:purple",
                 label=f"threshold {to_rpm(threshold.speed):.0f} rpm, whirl ratio {threshold.whirl_ratio:.3f}")
    top.set_ylim(0, to_rpm(result.omega_max))
    top.set_ylabel("damped natural frequency [cpm]")
    top.legend(loc="upper left", fontsize=8)
    top.set_title("Campbell diagram (Lund's transfer matrices)", fontsize=9)
    bottom.axhline(0.0, color="0.5", lw=0.8)
    bottom.set_xlabel("rotor speed [rpm]")
    bottom.set_ylabel("logarithmic decrement")
    return axes


def plot_speed_map(result, ax=None):
    """Critical speed map of :class:`coleman.shaft.speed_map.SpeedMap`: log-log, critical speed [rpm] against
    bearing stiffness [N/m], the branches solid, the free-free (left) and rigid-bearing (right) asymptotes dashed.

    Parameters
    ----------
    result : coleman.shaft.speed_map.SpeedMap
    ax : matplotlib Axes, optional

    Returns
    -------
    Axes
    """
    from ..rotor.speed import to_rpm

    ax = axes_or_new(ax, figsize=(7.0, 5.0))
    k = result.stiffness
    for j in range(result.speeds.shape[1]):
        ax.loglog(k, to_rpm(result.speeds[:, j]), color="tab:blue", lw=1.6, label="critical speeds" if j == 0 else None)
    for w in result.free_free:
        ax.axhline(to_rpm(w), color="tab:green", ls="--", lw=0.9)
    for w in result.rigid:
        ax.axhline(to_rpm(w), color="tab:red", ls=":", lw=1.1)
    ax.plot([], [], color="tab:green", ls="--", label="free-free asymptotes")
    ax.plot([], [], color="tab:red", ls=":", label="rigid-bearing asymptotes")
    ax.set_xlabel("bearing stiffness [N/m]")
    ax.set_ylabel("critical speed [rpm]")
    ax.set_title(f"Critical speed map ({result.whirl} whirl, Prohl)", fontsize=9)
    ax.legend(fontsize=8, loc="upper left")
    return ax


def plot_unbalance(result, station: int, axes=None, peaks=(), labels: int = 6):
    """Unbalance response at ``station`` of :class:`coleman.shaft.unbalance.UnbalanceResponse` as the field
    draws it: a Bode plot (amplitude and phase lag against speed) and a polar plot (the 1x response vector,
    amplitude at its phase lag, the lag growing against the rotation, 0 deg at the top, speeds marked in rpm).

    Parameters
    ----------
    result : coleman.shaft.unbalance.UnbalanceResponse
    station : int
    axes : three matplotlib Axes, optional
        Amplitude, phase (Cartesian) and the polar panel (an Axes with ``projection="polar"``); a new
        figure if omitted.
    peaks : sequence of coleman.shaft.unbalance.ResponsePeak
        Marked on all three panels.
    labels : int
        Speeds labelled along the polar curve.

    Returns
    -------
    tuple of Axes
    """
    import numpy as np

    from ..rotor.speed import to_rpm

    if axes is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(11.0, 6.0), layout="constrained")
        axes = _unbalance_axes(fig)
    amp_ax, ph_ax, pol = axes
    rpm = to_rpm(result.speeds)
    amp = result.amplitude(station) * 1e6
    lag = result.phase(station)
    amp_ax.semilogy(rpm, amp, color="tab:blue")
    amp_ax.set_ylabel(f"amplitude at station {station} [um, 0-pk]")
    amp_ax.set_title("Bode plot (1x, unbalance response)", fontsize=9)
    ph_ax.plot(rpm, lag, color="tab:blue")
    ph_ax.set_ylabel("phase lag [deg]")
    ph_ax.set_xlabel("rotor speed [rpm]")
    ph_ax.set_ylim(0, 360)
    ph_ax.set_yticks(range(0, 361, 90))
    pol.plot(np.radians(lag), amp, color="tab:blue")
    pol.set_theta_zero_location("N")
    pol.set_theta_direction(-1)        # phase lag grows against the rotation (rotation counter-clockwise)
    pol.set_title(f"Polar plot at station {station}: amplitude [um] at phase lag [deg]", fontsize=9)
    z = amp * np.exp(1j * np.radians(lag))            # label speeds spread evenly along the curve
    arc = np.concatenate([[0.0], np.cumsum(np.abs(np.diff(z)))])
    marks = np.searchsorted(arc, np.linspace(0.0, arc[-1], labels)) if arc[-1] > 0 else np.array([0])
    for j in np.unique(np.clip(marks, 0, rpm.size - 1)):
        pol.plot(np.radians(lag[j]), amp[j], ".", color="0.3", ms=4)
        pol.annotate(f"{rpm[j]:.0f} rpm", (np.radians(lag[j]), amp[j]), fontsize=6, color="0.3")
    for p in peaks:
        r = to_rpm(p.speed)
        amp_ax.axvline(r, color="0.6", lw=0.8, ls="--")
        ph_ax.axvline(r, color="0.6", lw=0.8, ls="--")
        k = int(np.argmin(np.abs(result.speeds - p.speed)))
        pol.plot(np.radians(lag[k]), p.amplitude * 1e6, "o", mfc="none", mec="tab:red", ms=7)
        pol.annotate(f"peak {r:.0f} rpm", (np.radians(lag[k]), p.amplitude * 1e6), fontsize=7, color="tab:red")
    return amp_ax, ph_ax, pol


def _unbalance_axes(fig):
    """Amplitude and phase on the left (shared speed axis), the polar panel on the right."""
    grid = fig.add_gridspec(2, 2, width_ratios=[1.3, 1.0])
    amp = fig.add_subplot(grid[0, 0])
    ph = fig.add_subplot(grid[1, 0], sharex=amp)
    pol = fig.add_subplot(grid[:, 1], projection="polar")
    return amp, ph, pol
