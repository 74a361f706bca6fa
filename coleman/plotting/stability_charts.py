"""Stability charts in the ``(omega^2, nu^2)`` plane: the report's Figs. 4-6 and the two-blade chart, Fig. 11.

:func:`plot_stability_chart` draws a :class:`coleman.theory.charts.StabilityChart`;
:func:`plot_two_blade_chart` the contours of :func:`coleman.theory.charts.two_blade_chart`
(eq. 38).  Contours are labelled with their ``A3`` where they leave the chart;
labels that would overlap are spread apart along the edge (labels of
contours leaving through the top stand above the frame, each joined to its
contour by a thin leader: give the title ``pad=TITLE_PAD``), and a bunch of
contours that leave too close together to label one by one gets one label
for the run, e.g. ``0.3-0.02`` (issue 18).
Functions return the artists they draw and change no global matplotlib
state.  See ``docs/theory.md`` for the chart coordinates.
"""

from __future__ import annotations

import numpy as np

from .axes import axes_or_new

__all__ = ["plot_stability_chart", "plot_two_blade_chart", "TITLE_PAD"]

TITLE_PAD = 24
"""Title pad (points) that clears the labels above the frame: ``ax.set_title(text, pad=TITLE_PAD)``."""

_STYLES = {"self-excited": dict(ls="-", lw=1.3), "shaft-critical": dict(ls=(0, (5, 3)), lw=1.0)}
_XLABEL = r"$\omega^2/\omega_r^2$  (rotor speed squared)"
_YLABEL = r"$\nu^2 = A_1\,\omega^2 + A_2$"


def _spread(pos, gap, lo: float, hi: float) -> np.ndarray:
    """Positions each as near its wish ``pos`` as possible, neighbours at least ``gap`` apart, inside ``[lo, hi]``.

    ``gap`` is one number, or one per position (the distance a label needs
    from the next one up).  Least squares under the ordering constraint
    (pool adjacent violators on ``pos - cumulative gap``); returned in the
    order of ``pos``.
    """
    pos = np.asarray(pos, dtype=float)
    order = np.argsort(pos, kind="stable")
    gaps = np.broadcast_to(np.asarray(gap, dtype=float), pos.shape)[order]
    offset = np.concatenate([[0.0], np.cumsum(gaps[:-1])]) if len(pos) else np.zeros(0)
    q = pos[order] - offset
    blocks: list[list[float]] = []   # [mean, count]
    for v in q:
        blocks.append([v, 1.0])
        while len(blocks) > 1 and blocks[-2][0] > blocks[-1][0]:
            m2, c2 = blocks.pop()
            m1, c1 = blocks.pop()
            blocks.append([(m1 * c1 + m2 * c2) / (c1 + c2), c1 + c2])
    fit = np.concatenate([np.full(int(c), m) for m, c in blocks] or [np.zeros(0)]) + offset
    if len(fit):
        fit += max(0.0, lo - fit[0]) - max(0.0, fit[-1] - hi)
    out = np.empty_like(fit)
    out[order] = fit
    return out


def _exit_point(X, Y, x_max, y_max):
    """Index of the point where a contour leaves the chart (furthest out, inside), or ``None``."""
    inside = np.flatnonzero((X <= x_max) & (Y <= y_max))
    if not inside.size:
        return None
    return int(inside[np.argmax(X[inside] / x_max + Y[inside] / y_max)])


def _label_width(text: str, fontsize: float) -> float:
    """Room a label needs beside its neighbours, in points (an estimate: 0.62 em a character, 6 pt apart)."""
    return 0.62 * fontsize * len(text) + 6.0


def _bunch(items, per_pt: float, fontsize: float) -> list:
    """Collapse runs of labels (same colour, sorted by ``x``) whose points are too close to label one by one.

    A run of neighbours that overlap at their own positions is kept if
    spreading it moves no label further than about its width; otherwise it
    becomes one label ``"first-last"`` (the values in the order in which the
    contours leave, left to right) at the run's middle point.
    """
    runs: list[list] = []
    for it in items:
        if runs and runs[-1][-1][3] == it[3]:
            prev = runs[-1][-1]
            need = (_label_width(prev[0], fontsize) + _label_width(it[0], fontsize)) / 2 * per_pt
            if it[1] - prev[1] < need:
                runs[-1].append(it)
                continue
        runs.append([it])
    out = []
    for run in runs:
        widths = [_label_width(t, fontsize) * per_pt for t, *_ in run]
        span = run[-1][1] - run[0][1]
        if len(run) > 2 and sum(widths) > 1.6 * (span + max(widths)):
            mid = run[len(run) // 2]
            out.append((f"{run[0][0]}\u2013{run[-1][0]}", (run[0][1] + run[-1][1]) / 2, mid[2], mid[3]))
        else:
            out += run
    return out


def _labels_above(ax, items, lo: float, hi: float, fontsize: float = 7) -> list:
    """Labels ``(text, x, y, color)`` above the frame, spread apart, each with a leader down to its point ``(x, y)``.

    Bunches too tight to label one by one get one label for the run (:func:`_bunch`).
    """
    fig = ax.get_figure()
    width_pt = ax.get_position().width * fig.get_figwidth() * 72.0   # axes width in points (before layout)
    per_pt = (hi - lo) / max(width_pt, 1.0)
    items = _bunch(sorted(items, key=lambda it: it[1]), per_pt, fontsize)
    gaps = [(_label_width(a[0], fontsize) + _label_width(b[0], fontsize)) / 2 * per_pt
            for a, b in zip(items, items[1:])]
    xs = _spread([it[1] for it in items], gaps + [0.0], lo, hi)
    return [ax.annotate(text, (x, y), xytext=(lx, 1.025), textcoords=("data", "axes fraction"),
                        fontsize=fontsize, color=color, ha="center", va="bottom", annotation_clip=False,
                        arrowprops=dict(arrowstyle="-", color="0.45", lw=0.5, shrinkA=1, shrinkB=0, relpos=(0.5, 0.0)))
            for (text, x, y, color), lx in zip(items, xs)]


def _top_exits(X, Y, y_max) -> list[int]:
    """Indices of the last points inside before a contour crosses the top edge ``y = y_max`` (either way)."""
    inside = Y <= y_max
    idx = np.flatnonzero(inside[:-1] != inside[1:])
    return [int(i if inside[i] else i + 1) for i in idx]


def _label_contours(ax, chart) -> list:
    """Label every contour with its ``A3`` where it leaves the chart, without overlaps.

    Contours that leave through the right edge are labelled beside it, those
    that leave through the top above it (with leaders, in the order in which
    they leave); self-excited labels black, shaft-critical grey.
    """
    right, top, other = [], [], []
    for c in chart.curves:
        color = "k" if c.kind == "self-excited" else "0.3"
        for _, X, Y in c.segments:
            k = _exit_point(X, Y, chart.x_max, chart.y_max)
            if k is None:
                continue
            ks = [j for j in _top_exits(X, Y, chart.y_max) if X[j] <= chart.x_max]
            if c.kind == "self-excited" and X[k] > 0.95 * chart.x_max:
                right.append((f"{c.A3:g}", float(X[k]), float(Y[k]), color))
            elif c.kind == "shaft-critical" and ks:
                top += [(f"{c.A3:g}", float(X[j]), float(Y[j]), color) for j in ks]
            elif Y[k] >= 0.97 * chart.y_max:
                top.append((f"{c.A3:g}", float(X[k]), float(Y[k]), color))
            else:
                other.append((f"{c.A3:g}", float(X[k]), float(Y[k]), color))
    artists = []
    ys = _spread([it[2] for it in right], 0.04 * chart.y_max, 0.0, chart.y_max)
    for (text, x, y0, color), y in zip(right, ys):   # beside the frame, at the height where each leaves it
        artists.append(ax.annotate(text, (x, y0), xytext=(1.008, y), textcoords=("axes fraction", "data"),
                                   fontsize=7, color=color, ha="left", va="center", annotation_clip=False))
    artists += _labels_above(ax, top, 0.0, chart.x_max)
    for text, x, y, color in other:   # a contour that ends inside the chart: labelled at its end
        artists.append(ax.annotate(text, (x, y), fontsize=7, xytext=(2, -9), textcoords="offset points", color=color))
    return artists


def plot_stability_chart(chart, ax=None, rotor_line: tuple[float, float] | None = None, mark_A3: float | None = None,
                         label_line: str = "AB"):
    """A stability chart like the report's Figs. 4-6.

    Solid: boundaries of the self-excited regions; dashed: shaft-critical
    curves; each contour labelled with its ``A3`` where it leaves the chart
    (beside the right edge, or above the top edge with a leader: give the
    title ``pad=TITLE_PAD``).

    Parameters
    ----------
    chart : StabilityChart
    ax : matplotlib Axes, optional
    rotor_line : (A1, A2), optional
        Overlay the rotor's line ``nu^2 = A1 omega^2 + A2``.
    mark_A3 : float, optional
        Mark the line's intersections with this ``A3`` contour.
    label_line : str
        Name of the line in the legend (``"AB"``, the report's worked example).

    Returns
    -------
    list of artists
    """
    import matplotlib.lines as mlines

    ax = axes_or_new(ax)
    artists = []
    for c in chart.curves:
        for _, X, Y in c.segments:
            artists += ax.plot(X, Y, color="k", **_STYLES[c.kind])
    artists += _label_contours(ax, chart)
    handles = [mlines.Line2D([], [], color="k", **_STYLES["self-excited"], label="boundary of self-excited region"),
               mlines.Line2D([], [], color="k", **_STYLES["shaft-critical"], label="shaft-critical")]
    if rotor_line is not None:
        A1, A2 = rotor_line
        x = np.array([0.0, chart.x_max])
        artists += ax.plot(x, A1 * x + A2, color="tab:blue", lw=1.2)
        handles.append(mlines.Line2D([], [], color="tab:blue",
                                     label=rf"rotor {label_line}: $\nu^2={A1:g}\,\omega^2+{A2:g}$"))
        if mark_A3 is not None:
            for kind, xs in chart.line_intersections(A1, A2).get(mark_A3, {}).items():
                for xi in xs:
                    artists += ax.plot([xi], [A1 * xi + A2], "o", color="tab:red", ms=5)
            handles.append(mlines.Line2D([], [], color="tab:red", marker="o", ls="",
                                         label=rf"intersections with $A_3={mark_A3:g}$"))
    ax.set_xlim(0, chart.x_max)
    ax.set_ylim(0, chart.y_max)
    ax.set_xlabel(_XLABEL)
    ax.set_ylabel(_YLABEL)
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=8,
              title=r"contours labelled by $A_3$", title_fontsize=8, frameon=False)
    return artists


def plot_two_blade_chart(data: dict, ax=None, *, rotor_line: tuple[float, float] | None = None,
                         own_A3: float | None = None, y_max: float | None = None, label_line: str = ""):
    """The two-blade chart (report Fig. 11, eq. 38): where the shaft-critical range begins, for each ``A3``.

    The range runs from the contour ``(1 - omega^2) nu^2 = 2 A3 omega^4``
    (solid, labelled with ``A3`` above the frame: give the title
    ``pad=TITLE_PAD``) to ``omega^2 = 1`` (dashed).

    Parameters
    ----------
    data : dict
        ``{A3: (omega_squared, nu_squared)}`` from :func:`coleman.theory.charts.two_blade_chart`.
    ax : matplotlib Axes, optional
    rotor_line : (A1, A2), optional
        Overlay the rotor's line ``nu^2 = A1 omega^2 + A2``.
    own_A3 : float, optional
        Draw the contour of this ``A3`` in red (the rotor's own).
    y_max : float, optional
        Top of the chart; default the highest contour point.
    label_line : str
        Name of the rotor's line in the legend.

    Returns
    -------
    list of artists
    """
    ax = axes_or_new(ax)
    top = y_max if y_max is not None else max((float(Y.max()) for _, Y in data.values() if len(Y)), default=1.0)
    artists = []
    label = r"start of the range (eq. 38), labelled by $A_3$ above"
    for X, Y in data.values():
        artists += ax.plot(X, Y, "-k", lw=1.2, label=label)
        label = None
    ends = []   # each contour's highest point inside the chart, where it leaves through the top
    for a, (X, Y) in data.items():
        inside = np.flatnonzero(Y <= top)
        if inside.size:
            k = inside[np.argmax(Y[inside])]
            ends.append((f"{a:g}", float(X[k]), float(Y[k]), "k"))
    artists += _labels_above(ax, ends, 0.0, 1.05, fontsize=8)
    artists.append(ax.axvline(1.0, color="k", ls=(0, (5, 3)), lw=1.0, label=r"end of the range, $\omega^2 = 1$"))
    if own_A3 is not None:
        X = np.linspace(0.0, 1.0, 400, endpoint=False)
        artists += ax.plot(X, 2 * own_A3 * X**2 / (1 - X), color="tab:red", lw=1.6,
                           label=rf"$A_3={own_A3:g}$ (this rotor)")
    if rotor_line is not None:
        A1, A2 = rotor_line
        name = f"rotor {label_line}".rstrip()
        artists += ax.plot([0, 1.05], [A2, A2 + 1.05 * A1], color="tab:blue", lw=1.3,
                           label=rf"{name}: $\nu^2={A1:g}\,\omega^2+{A2:g}$")
    ax.set_xlim(0, 1.05)
    ax.set_ylim(0, top)
    ax.set_xlabel(_XLABEL)
    ax.set_ylabel(_YLABEL)
    ax.legend(fontsize=8, loc="upper left")
    return artists
