"""Whirl-speed diagrams and growth rates against rotor speed (report Figs. 2-3).

Speeds are per ``w_r`` by default (``omega/w_r``, ``w_f/w_r``); with
``speed_scale`` (e.g. ``w_r`` in rpm per unit) and ``speed_unit`` the same
drawing is in rpm, as the ground check (:mod:`coleman.plotting.design`) uses
it.  Functions return the artists they draw and never call ``plt.show()``;
they change no global matplotlib state.  See ``docs/theory.md`` for the
frames and sign conventions.
"""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new

__all__ = ["plot_whirl", "plot_stability", "plot_growth"]

#: Line style of the real part of a complex pair (short dashes, the report's dotted lines).
COMPLEX_LS = (0, (2, 2))


def _segments(x: np.ndarray, y: np.ndarray, mask: np.ndarray):
    """Split ``(x, y)`` into runs where ``mask`` holds."""
    idx = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0]))
    for a, b in zip(idx[::2], idx[1::2]):
        yield x[a:b], y[a:b]


def _speed_label(speed_unit: str | None) -> str:
    return r"rotor speed $\omega/\omega_r$" if speed_unit is None else f"rotor speed [{speed_unit}]"


def plot_whirl(whirl, ax=None, frame: str = "fixed", show_complex: bool = True, color: str = "k",
               ls="-", label: str | None = None, complex_label: str | None = None, *,
               speed_scale: float = 1.0, speed_unit: str | None = None, whirl_unit: str | None = None):
    """Real whirl speeds against rotor speed (report Fig. 2).

    Real roots are drawn solid; the real part of complex roots
    (``Im w_f < 0``, self-excited, and their conjugates) short-dashed.

    Parameters
    ----------
    whirl : WhirlSpeeds
    ax : matplotlib Axes, optional
    frame : {"fixed", "rotating"}
    show_complex : bool
        Draw the real part of complex roots (short-dashed).
    color, ls, label
        Style and legend label of the real roots.
    complex_label : str, optional
        Legend label of the complex roots' real part.
    speed_scale : float
        Multiplies both axes: ``1`` draws per ``w_r``; ``w_r`` in rpm draws
        rotor speed in rpm and whirl speed in cycles per minute.
    speed_unit, whirl_unit : str, optional
        Axis units when ``speed_scale`` is not 1 (e.g. ``"rpm"``, ``"cycles/min"``).

    Returns
    -------
    list of artists
    """
    ax = axes_or_new(ax)
    om = whirl.omega * speed_scale
    roots = whirl.in_frame(frame)
    artists = []
    tol = max(whirl.growth_tol, 1e-7)
    for j in range(roots.shape[1]):
        w = roots[:, j]
        real = np.abs(w.imag) <= tol * (1 + np.abs(w))
        for xs, ys in _segments(om, w.real * speed_scale, real):
            artists += ax.plot(xs, ys, color=color, ls=ls, lw=1.2, label=label)
            label = None
        if show_complex:
            for xs, ys in _segments(om, w.real * speed_scale, ~real):
                artists += ax.plot(xs, ys, color=color, ls=COMPLEX_LS, lw=1.0, label=complex_label)
                complex_label = None
    sym = r"\omega_f" if frame == "fixed" else r"\omega_a"
    ax.set_xlabel(_speed_label(speed_unit))
    ax.set_ylabel(rf"whirl speed ${sym}/\omega_r$" if whirl_unit is None
                  else rf"whirl speed $\mathrm{{Re}}\,{sym}$ [{whirl_unit}]")
    ax.axhline(0.0, color="0.6", lw=0.6)
    return artists


def plot_growth(result, ax=None, *, speed_scale: float = 1.0, growth_scale: float = 1.0,
                speed_unit: str | None = None, growth_unit: str | None = None, shade: bool = True, **kw):
    """Largest growth rate ``-Im w_f`` against rotor speed, unstable ranges shaded.

    Parameters
    ----------
    result : StabilityResult
    ax : matplotlib Axes, optional
    speed_scale, speed_unit
        As in :func:`plot_whirl`.
    growth_scale, growth_unit
        Growth rate scale and unit, e.g. ``w_r`` in rad/s and ``"1/s"``.
    shade : bool
        Shade the unstable ranges.
    **kw
        Line properties.

    Returns
    -------
    list of artists
    """
    ax = axes_or_new(ax)
    om = result.whirl.omega * speed_scale
    g = np.max(-result.whirl.roots.imag, axis=1) * growth_scale
    artists = ax.plot(om, g, "-", color=kw.pop("color", "k"), lw=kw.pop("lw", 1.2), **kw)
    ax.axhline(0.0, color="0.6", lw=0.6)
    if shade:
        artists += _shade(result, ax, speed_scale=speed_scale)
    ax.set_xlabel(_speed_label(speed_unit))
    ax.set_ylabel(r"largest growth rate $-\mathrm{Im}\,\omega_f/\omega_r$" if growth_unit is None
                  else rf"largest growth rate $-\mathrm{{Im}}\,\omega_f$ [{growth_unit}]")
    return artists


def _shade(result, ax, label: str | None = None, speed_scale: float = 1.0):
    lo, hi = result.omega_range
    out = []
    for r in result.unstable_ranges:
        a = r.start.omega if r.start else lo
        b = r.end.omega if r.end else hi
        out.append(ax.axvspan(a * speed_scale, b * speed_scale, color="tab:red", alpha=0.12, lw=0, label=label))
        label = None
    return out


def plot_stability(result, ax=None, frame: str = "fixed", annotate: bool = True):
    """Whirl-speed diagram with the critical speeds marked (Fig. 2).

    Marks: the 45-degree line ``w_f = omega`` and the shaft-critical points
    (A), the starts (B) and ends (D) of the unstable ranges, and point E
    (``w_f = 0``).  Unstable ranges are shaded.  Every line, mark and the
    band carry a legend label.

    Parameters
    ----------
    result : StabilityResult
    ax : matplotlib Axes, optional
    frame : {"fixed", "rotating"}
    annotate : bool
        Write the letters A, B, D, E beside the marks.

    Returns
    -------
    list of artists
    """
    ax = axes_or_new(ax)
    artists = plot_whirl(result.whirl, ax=ax, frame=frame, label="coupled",
                         complex_label=r"real part of a complex pair, $\mathrm{Im}\,\omega_f \ne 0$")
    lo, hi = result.omega_range
    if frame == "fixed":
        artists += ax.plot([lo, hi], [lo, hi], color="0.5", lw=0.8, ls=(0, (6, 3)), label=r"$\omega_f=\omega$")
    artists += _shade(result, ax, label="unstable range (self-excited)")
    shift = 0.0 if frame == "fixed" else 1.0
    kinds = {"A": ("o", "A: shaft-critical speed"), "B": ("^", "B, D: start and end of the unstable range"),
             "D": ("^", "B, D: start and end of the unstable range"), "E": ("s", r"E: $\omega_f = 0$")}
    marks = [(w, w * (1 - shift), "A") for w in result.shaft_critical]
    marks += [(w, -w * shift, "E") for w in result.point_e]
    for r in result.unstable_ranges:
        for b, lab in ((r.start, "B"), (r.end, "D")):
            if b is not None:
                marks.append((b.omega, b.frequency - shift * b.omega, lab))
    labelled = set()
    for x, y, lab in marks:
        m, text = kinds[lab]
        artists += ax.plot([x], [y], m, color="tab:blue", ms=5, label=None if m in labelled else text)
        labelled.add(m)
        if annotate:
            artists.append(ax.annotate(lab, (x, y), textcoords="offset points", xytext=(4, 4), fontsize=9))
    roots = result.whirl.in_frame(frame).real
    span = np.nanmax(np.abs(roots[np.isfinite(roots)])) if roots.size else 1.0
    ax.set_ylim(-min(span, 4.0) * 1.05, min(span, 4.0) * 1.05)
    ax.set_xlim(lo, hi)
    r = result.rotor
    support = rf"s={r.s:g}" if hasattr(r, "s") else rf"{len(r.modes)}\ airframe\ modes"
    ax.set_title(rf"$A_1={r.A1:g},\ A_2={r.A2:g},\ A_3={r.A3:g},\ {support},\ n={r.blades}$", fontsize=10)
    return artists
