"""The limit-cycle map of a rotor with a nonlinear lag damper (:class:`coleman.theory.limit_cycle.LimitCycleMap`).

Growth-rate contours over rotor speed [rpm] and lag amplitude [deg] (log
scale), the zero contour, and the limit-cycle branches found by root-finding:
stable solid, unstable dashed.  The function returns its artists and changes
no global matplotlib state.
"""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new

__all__ = ["plot_limit_cycle_map"]

_RPM = 60.0 / (2.0 * np.pi)


def plot_limit_cycle_map(result, ax=None, *, levels: int = 21, colorbar: bool = True, title: str | None = None):
    """Draw a :class:`~coleman.theory.limit_cycle.LimitCycleMap` (docs/limit_cycles.md).

    Parameters
    ----------
    result : LimitCycleMap
    ax : matplotlib Axes, optional
        A new figure when omitted.
    levels : int
        Number of filled growth-rate contour levels (symmetric about zero).
    colorbar : bool
        Add a colour bar of the growth rate [1/s].
    title : str, optional
        Axes title.

    Returns
    -------
    dict
        ``"axes"``, ``"contours"``, ``"zero"`` (the ``g = 0`` contour or ``None``) and
        ``"branches"`` (one line per limit-cycle branch).
    """
    ax = axes_or_new(ax)
    rpm = result.speeds * _RPM
    deg = np.degrees(result.amplitudes)
    g = result.growth
    out = {"axes": ax, "contours": None, "zero": None, "branches": []}
    if len(rpm) >= 2:
        lim = float(np.max(np.abs(g))) or 1.0
        out["contours"] = ax.contourf(rpm, deg, g.T, levels=np.linspace(-lim, lim, levels), cmap="RdBu_r")
        if colorbar:
            ax.figure.colorbar(out["contours"], ax=ax, label="growth rate [1/s]")
        if np.nanmin(g) < 0 < np.nanmax(g):
            out["zero"] = ax.contour(rpm, deg, g.T, levels=[0.0], colors="0.3", linewidths=0.6)
    seen = set()
    for stable, sp, am in result.branches():
        label = ("stable" if stable else "unstable") + " limit cycle"
        style = dict(color="k", lw=1.8, ls="-" if stable else "--", marker="o" if len(sp) == 1 else None, ms=3)
        (line,) = ax.plot(sp * _RPM, np.degrees(am), label=None if label in seen else label, **style)
        seen.add(label)
        out["branches"].append(line)
    ax.set_yscale("log")
    ax.set_xlabel("rotor speed [rpm]")
    ax.set_ylabel("lag amplitude [deg]")
    if title:
        ax.set_title(title)
    if seen:
        ax.legend(loc="upper right", fontsize="small")
    return out
