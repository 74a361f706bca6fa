"""Mode shapes of a shaft's critical speeds (:meth:`coleman.shaft.prohl.CriticalSpeeds.plot`)."""

from __future__ import annotations

from .axes import axes_or_new

__all__ = ["plot_mode_shapes", "plot_campbell", "plot_speed_map"]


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


def plot_campbell(result, axes=None):
    """Campbell diagram of :class:`coleman.shaft.lund.Campbell`: damped frequencies against spin with the
    1x (synchronous) line, and the logarithmic decrements, rpm and cycles per minute.

    Parameters
    ----------
    result : coleman.shaft.lund.Campbell
    axes : pair of matplotlib Axes, optional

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
