"""Drillstring charts: the BHA's orbit in the borehole and maps over speed and pull-out speed (docs/drillstring.md).

Used by :meth:`coleman.drillstring.simulation.Simulation.plot` and
:meth:`coleman.drillstring.map.DrillstringMap.plot`.
"""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new

__all__ = ["plot_orbit", "plot_history", "plot_map"]

_LABELS = {"acceleration_rms": "RMS acceleration RMS(x1'')/(omega^2 c_o)", "impulse": "impulse I (eq. B11)",
           "wall_contact": "wall contact fraction", "whirl": "whirl class (eq. B12)"}


def plot_orbit(sim, ax=None):
    """The orbit ``x / c_o`` over the measuring window, with the stabilizer and collar clearances.

    Parameters
    ----------
    sim : coleman.drillstring.simulation.Simulation
    ax : matplotlib Axes, optional

    Returns
    -------
    Axes
    """
    ax = axes_or_new(ax, figsize=(5.0, 5.0))
    w = sim.window
    t = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(t), np.sin(t), color="k", lw=1.2, label="collar clearance c_o")
    zs = sim.model.stabilizer_clearance / sim.model.clearance
    if zs > 0:
        ax.plot(zs * np.cos(t), zs * np.sin(t), color="0.5", lw=0.8, ls="--", label="stabilizer clearance S")
    ax.plot(sim.states[0, w], sim.states[1, w], lw=0.7, color="C0", label="orbit")
    m = sim.measures
    ax.set_title(f"{m.speed[0] * 30 / np.pi:.0f} rpm, {m.pull_speed[0]:g} m/s: {m.whirl[0]}", fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlabel("x1 / c_o")
    ax.set_ylabel("x2 / c_o")
    ax.legend(fontsize=7, loc="upper right")
    return ax


def plot_history(sim, ax=None):
    """Radial deflection ``delta / c_o`` and the wall force against ``tau`` (two axes).

    Parameters
    ----------
    sim : coleman.drillstring.simulation.Simulation
    ax : sequence of two matplotlib Axes, optional

    Returns
    -------
    sequence of Axes
    """
    axes = axes_or_new(ax, nrows=2, figsize=(7.0, 4.5), sharex=True)
    axes[0].plot(sim.tau, sim.derived["radius"], lw=0.7)
    axes[0].axhline(1.0, color="k", lw=0.8)
    axes[0].set_ylabel("delta / c_o")
    axes[1].plot(sim.tau, sim.derived["wall_force"], lw=0.7, color="C3")
    axes[1].set_ylabel("F_w,rad / (k c_o)")
    axes[1].set_xlabel("tau = omega t")
    for a in axes:
        a.axvline(sim.settings.transient, color="0.6", lw=0.8, ls="--")
    return axes


def plot_map(result, quantity: str = "acceleration_rms", ax=None, *, friction: int = 0):
    """``quantity`` against speed [rpm] (x) and pull-out speed [m/s] (y), with the critical speed marked.

    Parameters
    ----------
    result : coleman.drillstring.map.DrillstringMap
    quantity : {"acceleration_rms", "impulse", "wall_contact", "whirl"}
    ax : matplotlib Axes, optional
    friction : int
        Index on the friction axis.

    Returns
    -------
    Axes
    """
    from ..drillstring.whirl import WHIRL_CLASSES

    if quantity not in _LABELS:
        raise ValueError(f"quantity = {quantity!r}: expected one of {', '.join(_LABELS)}")
    ax = axes_or_new(ax, figsize=(7.0, 4.5))
    rpm = result.speeds * 30 / np.pi
    z = result.grid(quantity)[:, :, friction].T
    if quantity == "whirl":
        z = np.vectorize(WHIRL_CLASSES.index)(z).astype(float)
    if rpm.size > 1 and result.pull_speeds.size > 1:
        if quantity == "whirl":   # one colour per class, one bin each on the colour bar
            from matplotlib.colors import BoundaryNorm, ListedColormap

            n = len(WHIRL_CLASSES)
            style = dict(cmap=ListedColormap([f"C{k}" for k in range(n)]),
                         norm=BoundaryNorm(np.arange(n + 1) - 0.5, n))
        else:
            style = dict(cmap="viridis")
        mesh = ax.pcolormesh(rpm, result.pull_speeds, z, shading="nearest", **style)
        cb = ax.figure.colorbar(mesh, ax=ax)
        if quantity == "whirl":
            cb.set_ticks(range(len(WHIRL_CLASSES)))
            cb.set_ticklabels(WHIRL_CLASSES, fontsize=7)
        else:
            cb.set_label(_LABELS[quantity], fontsize=8)
        ax.set_ylabel("pull-out speed [m/s]")
    else:
        for j, v in enumerate(result.pull_speeds):
            ax.plot(rpm, z[j], marker="o", ms=3, label=f"{v:g} m/s")
        ax.set_ylabel(_LABELS[quantity])
        ax.legend(fontsize=7)
    ax.axvline(result.model.natural_frequency * 30 / np.pi, color="w" if rpm.size > 1 else "0.5", lw=0.8, ls="--")
    ax.set_xlabel("surface speed [rpm]")
    ax.set_title(f"{_LABELS[quantity]}, stabilizer friction {result.frictions[friction]:g}", fontsize=9)
    return ax
