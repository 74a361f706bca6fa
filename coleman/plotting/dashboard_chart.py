"""The stability-chart panel of the notebook dashboard (:mod:`coleman.plotting.explorer`).

The rotor's line ``nu^2 = A1 omega^2 + A2`` on the stability chart for
``s = 1``, ``inf`` or ``0`` (Figs. 4-6), whichever is nearest to the rotor's
``s`` (:func:`nearest_chart_s`), or on the two-blade chart (Fig. 11).  Charts
depend only on ``s``, the ``A3`` contours and the extent, so they are computed
once and cached (:func:`cached_chart`).  See ``docs/theory.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache


from ..errors import ParameterError
from ..models import worked_example  # noqa: F401  (doctests)
from ..rotor.nondimensional import Rotor
from ..theory.charts import REPORT_A3, stability_chart, two_blade_chart
from .stability_charts import _STYLES, TITLE_PAD, plot_two_blade_chart

__all__ = ["CHART_S", "ChartPanel", "nearest_chart_s", "chart_extent", "cached_chart", "chart_panel", "draw_chart",
           "draw_chart_static", "draw_chart_dynamic"]

CHART_S = (1.0, math.inf, 0.0)
"""Stiffness ratios for which the report draws stability charts (Figs. 4, 5, 6)."""

_FIGS = {1.0: 4, math.inf: 5, 0.0: 6}


def nearest_chart_s(s: float) -> float:
    """The chart stiffness ratio (``1``, ``inf`` or ``0``) nearest to ``s``.

    Nearness is measured in ``t = s / (1 + s)``, which maps ``0, 1, inf`` to
    ``0, 1/2, 1``: ``s < 1/3`` gives ``0``, ``s > 3`` gives ``inf`` and
    anything in between ``1``.

    Parameters
    ----------
    s : float
        Stiffness ratio ``K_y / K_x``, ``>= 0`` (``inf`` allowed).

    Returns
    -------
    float

    Examples
    --------
    >>> [nearest_chart_s(v) for v in (0.0, 0.25, 0.5, 1.0, 2.0, 4.0, math.inf)]
    [0.0, 0.0, 1.0, 1.0, 1.0, inf, inf]
    """
    s = float(s)
    if math.isnan(s) or s < 0:
        raise ParameterError("s", s, "must be >= 0")
    if s < 1.0 / 3.0:
        return 0.0
    if s > 3.0:
        return math.inf
    return 1.0


def chart_extent(rotor: Rotor, omega_max: float) -> tuple[float, float]:
    """Chart extent ``(x_max, y_max)`` in ``(omega^2, nu^2)`` that shows the rotor's line up to ``omega_max``.

    ``x_max = omega_max^2``; ``y_max`` is the smallest of ``1.25, 2.5, 5``
    (a few fixed values, so charts can be cached) that holds the line with a
    margin, or 10.  Two blades (Fig. 11) use ``x_max = 1.05``.

    Examples
    --------
    >>> chart_extent(worked_example(), 2.5)
    (6.25, 1.25)
    >>> chart_extent(worked_example(A2=1.0), 3.0)
    (9.0, 2.5)
    """
    x_max = 1.05 if rotor.blades == 2 else float(omega_max) ** 2
    top = rotor.A1 * x_max + rotor.A2
    for y in (1.25, 2.5, 5.0):
        if top <= 0.9 * y:
            return x_max, y
    return x_max, 10.0


@lru_cache(maxsize=128)
def _chart(s: float, A3_values: tuple, x_max: float, y_max: float, samples: int):
    return stability_chart(s, A3_values, x_max=x_max, y_max=y_max, samples=samples)


def cached_chart(s: float, A3_values=None, *, x_max: float = 5.0, y_max: float = 2.5, samples: int = 200):
    """:func:`coleman.theory.charts.stability_chart`, memoised.

    Parameters
    ----------
    s : {1, inf, 0}
    A3_values : sequence of float, optional
        Contours; default the report's ``0.02, 0.05, 0.1, 0.2, 0.3``.
    x_max, y_max : float
        Chart extent in ``omega^2`` and ``nu^2``.
    samples : int
        Curve parameter samples per contour (the points are exact either way).

    Returns
    -------
    coleman.theory.charts.StabilityChart
        The same object for the same arguments (treat it as read-only).
    """
    a3 = tuple(float(a) for a in (REPORT_A3 if A3_values is None else A3_values))
    return _chart(float(s), a3, float(x_max), float(y_max), int(samples))


def _uname(s: float) -> str:
    return "\u221e" if math.isinf(s) else f"{s:g}"


def _fmt_s(s: float) -> str:
    return "inf" if math.isinf(s) else f"{s:g}"


@dataclass
class ChartPanel:
    """What the chart panel of one rotor shows (see :func:`chart_panel`).

    Attributes
    ----------
    key : tuple
        Everything the static part depends on: equal keys draw the same
        contours, labels, legend and title (the dashboard's cached background).
    chart_s : float or None
        As :class:`coleman.plotting.explorer.Snapshot`.
    line_hits : dict
        Where the rotor's line meets its own ``A3`` contour, ``{kind: [omega^2, ...]}``.
    note : str
        A line about the chart for the readout.
    rotor, x_max, y_max, chart, own, title
        What :func:`draw_chart_static` and :func:`draw_chart_dynamic` draw:
        the rotor, the extent, the cached chart, the rotor's own ``A3``
        contours and the panel's title.
    """

    key: tuple
    chart_s: float | None
    line_hits: dict
    note: str
    rotor: Rotor
    x_max: float = 1.0
    y_max: float = 1.0
    chart: object = None
    own: list = field(default_factory=list)
    title: str = ""


def chart_panel(rotor: Rotor, omega_max: float) -> ChartPanel:
    """The chart panel of ``rotor`` up to ``omega_max``: which chart, the line's crossings, the notes.

    Parameters
    ----------
    rotor : Rotor
    omega_max : float
        Upper end of the speed range, in ``w_r``.

    Returns
    -------
    ChartPanel
    """
    x_max, y_max = chart_extent(rotor, omega_max)
    sname = _fmt_s(rotor.s)
    if rotor.blades == 2:   # the rotor's own contour and line are part of the (small) two-blade chart
        key = ("two-blade", rotor.A1, rotor.A2, rotor.A3, y_max)
        return ChartPanel(key, 1.0, {}, "chart: two-blade chart (Fig. 11, eq. 38)", rotor, x_max, y_max,
                          title="Two blades (Fig. 11): shaft-critical range from the curve to $\\omega^2=1$")
    if rotor.blades < 3:
        return ChartPanel(("none",), None, {}, "chart: none for one blade", rotor)
    cs = nearest_chart_s(rotor.s)
    base = cached_chart(cs, x_max=x_max, y_max=y_max)
    own = []
    if rotor.A3 > 0:
        own = [c for c in base.curves if abs(c.A3 - rotor.A3) < 1e-12] or \
            list(cached_chart(cs, (rotor.A3,), x_max=x_max, y_max=y_max).curves)
    hits: dict = {}
    for c in own:   # each crossing once (Brent's method along the contour)
        hits.setdefault(c.kind, []).extend(c.intersections(rotor.A1, rotor.A2))
    hits = {k: sorted(v) for k, v in hits.items()}
    cname = _fmt_s(cs)
    # plain text (no mathtext): the title is redrawn with every update
    title = f"Stability chart, s = {_uname(cs)} (Fig. {_FIGS[cs]})"
    note = f"chart: s = {cname} (Fig. {_FIGS[cs]})"
    if cs != rotor.s:
        title += f"; nearest to s = {_uname(rotor.s)}"
        note += f"; charts exist only for s = 1, inf, 0, nearest to s = {sname} drawn"
    not_chart_rotor = rotor.damped or rotor.mu != 1.0
    if not_chart_rotor:
        title += "\n(the chart is undamped, \u03bc = 1)"
        note += "; the chart is for the undamped rotor"
    if own and cs == rotor.s:
        parts = [f"{k} at omega^2 = " + ", ".join(f"{v:.4f}" for v in vs) for k, vs in hits.items() if vs]
        note += f"; line meets A3 = {rotor.A3:g}: " + ("; ".join(parts) if parts else "nowhere")
    key = ("chart", cs, x_max, y_max)
    return ChartPanel(key, cs, hits, note, rotor, x_max, y_max, base, own, title)


def draw_chart_static(ax, panel: ChartPanel) -> None:
    """The static part of the chart panel: contours, their labels, the legend (not the title, ``panel.title``).

    Parameters
    ----------
    ax : matplotlib Axes
    panel : ChartPanel
        From :func:`chart_panel`.
    """
    import matplotlib.lines as mlines

    rotor = panel.rotor
    if panel.key[0] == "two-blade":
        plot_two_blade_chart(two_blade_chart(REPORT_A3, x_max=1.0, y_max=panel.y_max, samples=400), ax=ax,
                             own_A3=rotor.A3, rotor_line=(rotor.A1, rotor.A2), y_max=panel.y_max)
        return
    if panel.key[0] == "none":
        ax.text(0.5, 0.5, "no stability chart for one blade", ha="center", va="center", transform=ax.transAxes)
        ax.set_axis_off()
        return
    panel.chart.plot(ax=ax)
    handles = [mlines.Line2D([], [], color="k", **_STYLES["self-excited"], label="boundary of self-excited region"),
               mlines.Line2D([], [], color="k", **_STYLES["shaft-critical"], label="shaft-critical"),
               mlines.Line2D([], [], color="tab:blue", lw=1.2, label=r"rotor line $\nu^2=A_1\omega^2+A_2$"),
               mlines.Line2D([], [], color="tab:red", lw=0.9, marker="o", ms=4,
                             label=r"this rotor's $A_3$, crossings")]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8,
              title=r"contours labelled by $A_3$", title_fontsize=8, frameon=False)


def draw_chart_dynamic(ax, panel: ChartPanel) -> list:
    """The parts of the chart panel that move with the sliders: the rotor's line, own contour and crossings.

    Parameters
    ----------
    ax : matplotlib Axes
    panel : ChartPanel
        From :func:`chart_panel`.

    Returns
    -------
    list of artists
    """
    if panel.key[0] != "chart":
        return []
    rotor = panel.rotor
    x = [0.0, panel.x_max]
    z = 2.6   # above the frame (2.5), as the fast picture draws them (coleman.plotting.explorer.render_image)
    artists = ax.plot(x, [rotor.A2, rotor.A1 * panel.x_max + rotor.A2], color="tab:blue", lw=1.2, zorder=z)
    for c in panel.own:   # the rotor's own contour, highlighted
        for seg in c.segments:
            artists += ax.plot(seg[1], seg[2], color="tab:red", lw=0.9, alpha=0.8, zorder=z,
                               ls="-" if c.kind == "self-excited" else (0, (5, 3)))
    xs = [v for vs in panel.line_hits.values() for v in vs]
    if xs:
        artists += ax.plot(xs, [rotor.A1 * v + rotor.A2 for v in xs], "o", color="tab:red", ms=5, zorder=z)
    return artists


def draw_chart(ax, rotor: Rotor, omega_max: float):
    """Draw the chart panel of ``rotor`` up to ``omega_max`` into ``ax`` (static and moving parts).

    Parameters
    ----------
    ax : matplotlib Axes
    rotor : Rotor
    omega_max : float
        Upper end of the speed range, in ``w_r``.

    Returns
    -------
    chart_s : float or None
        Stiffness ratio of the chart drawn (see :class:`coleman.plotting.explorer.Snapshot`).
    line_hits : dict
        Where the line meets the rotor's own ``A3`` contour, ``{kind: [omega^2, ...]}``.
    note : str
        A line about the chart for the readout.
    """
    panel = chart_panel(rotor, omega_max)
    draw_chart_static(ax, panel)
    draw_chart_dynamic(ax, panel)
    ax.set_title(panel.title, fontsize=9, pad=TITLE_PAD)
    return panel.chart_s, panel.line_hits, panel.note
