"""Mode shapes of a shaft's critical speeds (:meth:`coleman.shaft.prohl.CriticalSpeeds.plot`)."""

from __future__ import annotations

from .axes import axes_or_new

__all__ = ["plot_mode_shapes"]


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
