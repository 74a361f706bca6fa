"""Helpers for the exploration notebooks: a fast dashboard of one rotor.

:func:`dashboard` (new figure) and :func:`update` (redraw an existing figure)
draw, for one rotor,

* the whirl-speed diagram ``w_f(omega)`` (report Fig. 2) with the
  shaft-critical speeds (A), point E and the ends of the unstable ranges
  (B, D) marked and the unstable ranges shaded;
* the largest growth rate ``-Im w_f`` against rotor speed, same shading;
* the rotor's line ``nu^2 = A1 omega^2 + A2`` on the stability chart for
  ``s = 1``, ``inf`` or ``0`` (Figs. 4-6), whichever is nearest to the rotor's
  ``s`` (:func:`nearest_chart_s`), or on the two-blade chart (Fig. 11);

and return a text readout of the critical speeds.  Nothing here needs a
widget toolkit, so the notebooks' interactive explorer is a thin layer of
sliders over :func:`update`, and the tests call it directly.

Speed: an update must take well under a second.  Stability charts depend only
on ``s``, the ``A3`` contours and the chart's extent, so they are computed
once and cached (:func:`cached_chart`; the chart panel is drawn by
:mod:`coleman.plotting.dashboard_chart`).  By default the analysis is
:func:`quick_stability`: the same polynomials, shaft-critical speeds and
point E as :func:`coleman.stability` (exact), but the ends of the unstable
ranges are located by a vectorised bisection of the stability verdict to
``xtol`` (``1e-7`` by default) instead of by Newton's and Brent's methods to
rounding (``stability(..., tolerance="fast")``, :mod:`coleman.core.ranges`).
``exact=True`` calls :func:`coleman.stability` instead (slower, up to a
second or two for a damped anisotropic rotor).

matplotlib is imported only when something is drawn.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..core.analysis import check_speed_range, stability
from ..core.results import SELF_EXCITED, StabilityResult
from ..models import CPM, WORKED_EXAMPLE_REPORT_RPM, worked_example
from ..rotor.nondimensional import Rotor
from ..rotor.speed import to_rpm
from .dashboard_chart import CHART_S, cached_chart, chart_extent, nearest_chart_s

__all__ = [
    "CHART_S",
    "FIGSIZE",
    "S_OPTIONS",
    "WORKED_EXAMPLE_REPORT_OMEGA2",
    "Snapshot",
    "nearest_chart_s",
    "chart_extent",
    "cached_chart",
    "quick_stability",
    "readout",
    "rotor_from_controls",
    "update",
    "render_image",
    "dashboard",
    "worked_example_comparison",
]

S_OPTIONS = (
    ("0 (no y-spring, Fig. 6)", 0.0),
    ("0.25", 0.25),
    ("0.5", 0.5),
    ("1 (isotropic, Fig. 4)", 1.0),
    ("2", 2.0),
    ("4", 4.0),
    ("inf (rigid in y, Fig. 5)", math.inf),
)
"""``(label, s)`` pairs for a stiffness-ratio selector, including the chart cases."""

WORKED_EXAMPLE_REPORT_OMEGA2 = {"shaft_critical": 0.77, "self_excited_start": 1.6, "self_excited_end": 4.85}
"""``omega^2`` the report reads off Fig. 4 for its worked example (p. 28)."""

def _check_speeds(omega_min: float, omega_max: float, points: int) -> None:
    check_speed_range(omega_min, omega_max, points, min_points=20, max_points=5000)


def quick_stability(rotor: Rotor, omega_max: float = 3.0, *, omega_min: float = 0.0, points: int = 201,
                    xtol: float = 1e-7) -> StabilityResult:
    """A fast :func:`coleman.stability` for interactive use: ``stability(..., tolerance="fast")``.

    Parameters
    ----------
    rotor : Rotor
    omega_max, omega_min : float
        Speed range in units of ``w_r``.
    points : int
        Speed grid for bracketing and drawing, in ``[20, 5000]`` (the tracked
        branches are refined where they move fast, up to about twice as many points).
    xtol : float
        Width to which each end of an unstable range is bisected.

    Returns
    -------
    StabilityResult
        Shaft-critical speeds and point E are exact, as in
        :func:`coleman.stability`, and the verdict is the same.  Each end of an
        unstable range is the midpoint of a bracket narrower than ``xtol``
        (``Boundary.method`` is ``"quick-bisection"``); the largest growth in a
        range is a sampled maximum around the best grid speed.

    Examples
    --------
    >>> res = quick_stability(worked_example())
    >>> r = res.unstable_ranges[0]
    >>> round(r.start.omega**2, 4), round(r.end.omega**2, 4)
    (1.6093, 4.836)
    """
    _check_speeds(omega_min, omega_max, points)
    return stability(rotor, omega_max, omega_min=omega_min, points=points, tolerance="fast", xtol=xtol)


def readout(result: StabilityResult, chart_note: str | None = None) -> str:
    """Plain-text summary of a result: parameters, shaft-critical speeds, point E, unstable ranges.

    Parameters
    ----------
    result : StabilityResult
    chart_note : str, optional
        A last line about the stability chart (see :func:`update`).

    Returns
    -------
    str

    Examples
    --------
    >>> print(readout(quick_stability(worked_example())).splitlines()[2])
    shaft-critical: omega = 0.8826 (omega^2 = 0.7790), 136.8 rpm
    """
    from ..io.text import stability_text

    return stability_text(result.to_dict(), compact=True, note=chart_note)


def rotor_from_controls(A1: float, A2: float, A3: float, s: float, lambda_x: float = 0.0, lambda_y: float = 0.0,
                        lambda_beta: float = 0.0, lambda_a: float = 0.0, blades: int = 4,
                        w_r: float | None = 155 * CPM) -> Rotor:
    """A :class:`Rotor` from widget values, with ``mu = 1``.

    Parameters
    ----------
    A1, A2, A3 : float
        Coleman's parameters (eq. 25).
    s : float
        Stiffness ratio ``K_y / K_x`` (``inf`` allowed).
    lambda_x, lambda_y, lambda_beta, lambda_a : float
        Damping ratios.
    blades : int
        Number of blades (a float with an integer value is accepted).
    w_r : float or None
        Reference frequency in rad/s, for rpm in the readout; default the
        worked example's 155 cycles per minute.

    Returns
    -------
    Rotor

    Raises
    ------
    coleman.ColemanError
        As :class:`Rotor` does, e.g. ``FloquetRequired`` for one or two
        blades on an anisotropic pylon.

    Examples
    --------
    >>> rotor_from_controls(0.07, 0.22, 0.1, 1.0) == worked_example()
    True
    """
    return Rotor(A1=float(A1), A2=float(A2), A3=float(A3), s=float(s), lambda_x=float(lambda_x),
                 lambda_y=float(lambda_y), lambda_beta=float(lambda_beta), lambda_a=float(lambda_a),
                 blades=int(blades), w_r=w_r)


@dataclass
class Snapshot:
    """What :func:`update` drew.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
    result : StabilityResult
    text : str
        The readout (:func:`readout` plus a line about the chart).
    chart_s : float or None
        Stiffness ratio of the chart drawn (``None`` when none was drawn; for
        two blades the two-blade chart, Fig. 11, is drawn and this is ``1``).
    line_hits : dict
        Where the rotor's line meets the rotor's own ``A3`` contour on that
        chart, ``{kind: [omega^2, ...]}`` (empty for no chart or two blades).
    seconds : dict
        Wall time in seconds of ``"analysis"``, ``"chart"`` (including the
        line intersections), ``"draw"`` (creating the artists) and
        ``"total"``; ``"cpu"`` is the process time of the whole update
        (the same as ``"total"`` on an idle machine).  Rendering the figure
        is not included.
    """

    figure: object
    result: StabilityResult
    text: str
    chart_s: float | None
    line_hits: dict = field(default_factory=dict)
    seconds: dict = field(default_factory=dict)


FIGSIZE = (10.0, 6.2)
"""Dashboard size in inches: 1000 x 620 px at 100 dpi, the width of a JupyterLab output area."""

_LEFT = dict(left=0.075, right=0.545, bottom=0.085, top=0.885, hspace=0.22, height_ratios=(1.3, 1.0))
_RIGHT = dict(left=0.615, right=0.965, bottom=0.235, top=0.875)
_UNSTABLE = dict(color="tab:red", lw=2.2, solid_capstyle="butt")
_STABLE = dict(color="k", lw=1.1)


def _nice(v: float) -> float:
    """The first of 1, 2, 5 times a power of ten at least 10% above ``v > 0`` (axis limits that rarely change)."""
    e = math.floor(math.log10(v))
    for m in (1.0, 2.0, 5.0, 10.0):
        if m * 10.0**e >= 1.1 * v:
            return m * 10.0**e
    return 10.0 ** (e + 2)   # pragma: no cover  (1.1 * v < 10^(e+1) * 1.1 <= 20 * 10^e)


def _growth_limits(g: np.ndarray) -> tuple[float, float]:
    top = _nice(max(float(np.max(g)) if g.size else 0.0, 0.02))
    low = float(np.min(g)) if g.size else 0.0
    return (-_nice(-low) if low < -0.3 * top else -0.05 * top), top


class _Dashboard:
    """The dashboard's persistent artists in one figure, and a cached background for fast frames.

    Static: the axes, ticks, labels, legends and the stability chart (its
    contours and labels), which depend on :attr:`key` only.  Moving (redrawn
    on every update): branches, marks, shading, titles, the rotor's line.
    """

    def __init__(self, fig):
        fig.clear()
        fig.set_layout_engine("none")   # fixed margins: a layout engine would double the rendering time
        left = fig.add_gridspec(2, 1, **_LEFT)
        right = fig.add_gridspec(1, 1, **_RIGHT)
        self.fig = fig
        self.ax_w = fig.add_subplot(left[0, 0])
        self.ax_g = fig.add_subplot(left[1, 0], sharex=self.ax_w)
        self.ax_c = fig.add_subplot(right[0, 0])
        self.axes = (self.ax_w, self.ax_g, self.ax_c)
        self.key = None            # what the static artists show
        self.chart_key = None
        self.moving: list = []     # artists redrawn on every update
        self.branches: list = []   # (stable, unstable) Line2D per root
        self.overlays: list = []   # static artists drawn above moving ones
        self.background = None     # (key, pixels) of the static artists
        self.patches: dict = {}    # (background key, text): pixels of the chart's title drawn on the background
        fig._coleman_dashboard = self

    @classmethod
    def of(cls, fig) -> _Dashboard:
        d = getattr(fig, "_coleman_dashboard", None)
        if d is None or list(fig.axes) != list(d.axes):
            d = cls(fig)
        return d

    def _static(self, res, panel, omega_max, glim):
        ax_w, ax_g, ax_c = self.axes
        lo, hi = res.omega_range
        if panel.key != self.chart_key:
            ax_c.cla()
            from .dashboard_chart import draw_chart_static

            draw_chart_static(ax_c, panel)
            self.chart_key = panel.key
        key = (lo, hi, glim, panel.key)
        if key == self.key:
            return
        import matplotlib.lines as mlines
        import matplotlib.patches as mpatches

        self.branches = []
        for ax in (ax_w, ax_g):
            ax.cla()
        lim = max(1.5, omega_max + 0.3)
        ax_w.set_ylim(-lim, lim)
        ax_w.set_xlim(lo, hi)
        ax_w.tick_params(labelbottom=False)
        self.overlays = [ax_w.axhline(0.0, color="0.6", lw=0.6),
                         *ax_w.plot([lo, hi], [lo, hi], color="0.5", lw=0.8, ls=(0, (6, 3)))]
        ax_w.set_ylabel(r"whirl speed $\omega_f/\omega_r$")
        handles = [mlines.Line2D([], [], **_STABLE, label=r"stable mode ($\mathrm{Im}\,\omega_f \geq 0$)"),
                   mlines.Line2D([], [], **_UNSTABLE, label=r"growing mode ($\mathrm{Im}\,\omega_f < 0$)"),
                   mpatches.Patch(color="tab:red", alpha=0.12, label="unstable range"),
                   mlines.Line2D([], [], color="0.5", lw=0.8, ls=(0, (6, 3)), label=r"$\omega_f=\omega$")]
        # the legend above the frame, where nothing moves (drawing a legend costs tens of ms a frame)
        ax_w.legend(handles=handles, loc="lower left", bbox_to_anchor=(0.0, 1.0), fontsize=7.5, ncol=4,
                    frameon=False, handlelength=1.8, columnspacing=1.0, borderaxespad=0.2, borderpad=0.2,
                    title="Whirl speeds (Fig. 2)", title_fontsize=9, alignment="left")
        self.overlays.append(ax_g.axhline(0.0, color="0.6", lw=0.6))
        ax_g.set_xlim(lo, hi)
        ax_g.set_ylim(*glim)
        ax_g.set_xlabel(r"rotor speed $\omega/\omega_r$")
        ax_g.set_ylabel(r"growth rate $-\mathrm{Im}\,\omega_f/\omega_r$")
        ax_g.set_title("Largest growth rate (unstable ranges shaded, shaft-critical speeds A dotted)", fontsize=9)
        self.growth = ax_g.plot([], [], "-k", lw=1.2)[0]
        self.key = key

    def _branches(self, res):
        w = res.whirl.roots
        om = res.whirl.omega
        tol = max(res.whirl.growth_tol, 1e-7)
        while len(self.branches) < w.shape[1]:
            self.branches.append((self.ax_w.plot([], [], **_STABLE)[0], self.ax_w.plot([], [], **_UNSTABLE)[0]))
        for j, (stable, unstable) in enumerate(self.branches):
            if j >= w.shape[1]:
                stable.set_data([], [])
                unstable.set_data([], [])
                continue
            re = w[:, j].real
            grow = -w[:, j].imag > tol * (1 + np.abs(w[:, j]))
            near = grow | np.r_[grow[1:], False] | np.r_[False, grow[:-1]]   # joined to the stable parts
            stable.set_data(om, np.where(grow, np.nan, re))
            unstable.set_data(om, np.where(near, re, np.nan))

    def _offset(self, transform, dx: float, dy: float):
        """``transform`` shifted by ``(dx, dy)`` points (plain texts: cheaper to draw than annotations)."""
        from matplotlib.transforms import ScaledTranslation

        return transform + ScaledTranslation(dx / 72.0, dy / 72.0, self.fig.dpi_scale_trans)

    def draw(self, res, panel, omega_max):
        """Bring every artist up to date with ``res`` and ``panel``."""
        for a in self.moving:
            a.remove()
        self.moving = []
        g = np.max(-res.whirl.roots.imag, axis=1)
        self._static(res, panel, omega_max, _growth_limits(g))
        ax_w, ax_g, ax_c = self.axes
        moving = []
        self._branches(res)
        self.growth.set_data(res.whirl.omega, g)
        lo, hi = res.omega_range
        for r in res.unstable_ranges:
            a = r.start.omega if r.start else lo
            b = r.end.omega if r.end else hi
            moving += [ax.axvspan(a, b, color="tab:red", alpha=0.12, lw=0) for ax in (ax_w, ax_g)]
        marks = {"A": ([], [], "o"), "B": ([], [], "^"), "E": ([], [], "s")}
        for w in res.shaft_critical:
            marks["A"][0].append(w)
            marks["A"][1].append(w)
            moving.append(ax_g.axvline(w, color="tab:blue", ls=":", lw=1.0))
            moving.append(ax_g.text(w, 1.0, "A", transform=self._offset(ax_g.get_xaxis_transform(), 3, -12),
                                    fontsize=9, color="tab:blue"))
        for w in res.point_e:
            marks["E"][0].append(w)
            marks["E"][1].append(0.0)
        letters = [(x, y, "A") for x, y in zip(*marks["A"][:2])] + [(x, y, "E") for x, y in zip(*marks["E"][:2])]
        for r in res.unstable_ranges:
            for b, lab in ((r.start, "B"), (r.end, "D")):
                if b is not None:
                    marks["B"][0].append(b.omega)
                    marks["B"][1].append(b.frequency)
                    letters.append((b.omega, b.frequency, lab))
        for xs, ys, m in marks.values():
            if xs:
                moving += ax_w.plot(xs, ys, m, color="tab:blue", ms=5)
        for x, y, lab in letters:
            moving.append(ax_w.text(x, y, lab, transform=self._offset(ax_w.transData, 4, 4), fontsize=9))
        from .dashboard_chart import draw_chart_dynamic
        from .stability_charts import TITLE_PAD

        moving += draw_chart_dynamic(ax_c, panel)
        ax_c.set_title(panel.title, fontsize=9, pad=TITLE_PAD if panel.key[0] != "none" else 6)
        self.moving = moving

    def animated(self) -> list:
        """Every artist that changes between updates with the same :attr:`key`, in drawing order.

        With them, the static artists drawn above any of them (the zero lines, the legend, the frames), so
        that the fast picture is the full drawing (sorted by ``zorder`` as ``Axes.draw`` does).
        """
        spines = [sp for ax in self.axes[:2] for sp in ax.spines.values() if sp.get_visible()]
        arts = self.overlays + [a for pair in self.branches for a in pair] + [self.ax_c.title, self.growth]
        return sorted(arts + self.moving + spines, key=lambda a: a.get_zorder())


def render_image(fig, fmt: str = "png", *, quality: int = 92) -> bytes:
    """The figure as PNG or JPEG bytes, fast: cached background of the static artists, moving ones drawn on it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure drawn by :func:`update` (any other figure is drawn in full).
        It gets an Agg canvas if its own cannot copy pixels.
    fmt : {"png", "jpeg"}
        PNG (lossless, zlib level 1) or JPEG (no chroma subsampling; about
        five times faster to encode, what the notebook explorer sends).
    quality : int
        JPEG quality, 1-95.

    Returns
    -------
    bytes
        The picture ``fig.savefig`` would make at the figure's dpi.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> fig = update(Figure(figsize=FIGSIZE), worked_example()).figure
    >>> render_image(fig)[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
    True
    """
    import io

    from PIL import Image

    from ..errors import ParameterError

    if fmt not in ("png", "jpeg"):
        raise ParameterError("fmt", fmt, "must be 'png' or 'jpeg'")
    if not (isinstance(quality, int) and 1 <= quality <= 95):
        raise ParameterError("quality", quality, "must be an integer 1 .. 95")
    if not hasattr(fig.canvas, "copy_from_bbox"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    canvas = fig.canvas
    d = getattr(fig, "_coleman_dashboard", None)
    size = tuple(canvas.get_width_height())
    if d is None:
        canvas.draw()
    else:
        moving = d.animated()
        if d.background is None or d.background[0] != (d.key, size, fig.dpi):
            for a in moving:
                a.set_animated(True)
            canvas.draw()
            d.background = ((d.key, size, fig.dpi), canvas.copy_from_bbox(fig.bbox))
            for a in moving:
                a.set_animated(False)
        else:
            canvas.restore_region(d.background[1])
        title = d.ax_c.title
        for a in moving:
            if a is title:   # a patch per title text: nothing else moves up there, and text is slow to draw
                key = (d.background[0], a.get_text())
                if key in d.patches:
                    canvas.restore_region(d.patches[key])
                    continue
                fig.draw_artist(a)
                if len(d.patches) > 32:
                    d.patches.clear()
                d.patches[key] = canvas.copy_from_bbox(a.get_window_extent().expanded(1.02, 1.2))
                continue
            fig.draw_artist(a)
    buf = io.BytesIO()
    rgb = Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3])
    if fmt == "png":
        rgb.save(buf, format="png", compress_level=1)
    else:
        rgb.save(buf, format="jpeg", quality=quality, subsampling=0)
    return buf.getvalue()


def update(fig, rotor: Rotor, *, omega_max: float = 2.5, exact: bool = False, points: int = 201) -> Snapshot:
    """Draw the dashboard of ``rotor`` into ``fig``, updating its artists in place when it already shows one.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        Any figure (pyplot's or a bare ``Figure``).  A figure that does not
        show a dashboard yet is cleared first and its layout engine switched
        off (the margins are fixed, for speed); later updates reuse the
        artists (``set_data``), so only what moved is redrawn
        (:func:`render_image`).  :data:`FIGSIZE` suits the layout.
    rotor : Rotor
    omega_max : float
        Upper end of the speed range, in ``w_r``; the chart shows ``omega^2``
        up to ``omega_max^2``.
    exact : bool
        Use :func:`coleman.stability` (every end to rounding, slower) instead
        of :func:`quick_stability`.
    points : int
        Speed grid.

    Returns
    -------
    Snapshot
        The figure, the result, the readout and the timings.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> snap = update(Figure(figsize=FIGSIZE), worked_example())
    >>> snap.chart_s, [round(x, 3) for x in snap.line_hits["self-excited"]]
    (1.0, [1.609, 4.836])
    """
    from .dashboard_chart import chart_panel

    t0, c0 = time.perf_counter(), time.process_time()
    res = (stability(rotor, omega_max, points=points) if exact
           else quick_stability(rotor, omega_max, points=points))
    t1 = time.perf_counter()
    panel = chart_panel(rotor, omega_max)
    t2 = time.perf_counter()
    _Dashboard.of(fig).draw(res, panel, omega_max)
    t3 = time.perf_counter()
    note = panel.note + ("" if exact else "; range ends by quick bisection (exact=False)")
    text = readout(res, note)
    seconds = {"analysis": t1 - t0, "chart": t2 - t1, "draw": t3 - t2, "total": t3 - t0,
               "cpu": time.process_time() - c0}
    return Snapshot(fig, res, text, panel.chart_s, panel.line_hits, seconds)


def dashboard(rotor: Rotor | None = None, *, omega_max: float = 2.5, exact: bool = False, points: int = 201,
              figsize=FIGSIZE) -> Snapshot:
    """:func:`update` into a new bare ``matplotlib.figure.Figure`` (no pyplot state).

    Parameters
    ----------
    rotor : Rotor, optional
        Default the report's worked example.
    omega_max, exact, points
        As for :func:`update`.
    figsize : tuple of float
        Figure size in inches.

    Returns
    -------
    Snapshot
    """
    from matplotlib.figure import Figure

    return update(Figure(figsize=figsize), worked_example() if rotor is None else rotor,
                  omega_max=omega_max, exact=exact, points=points)


def worked_example_comparison(result: StabilityResult | None = None) -> list[dict]:
    """The worked example's critical speeds beside the report's (p. 28, read off Fig. 4).

    Parameters
    ----------
    result : StabilityResult, optional
        Analysis of :func:`coleman.models.worked_example`; computed if omitted.

    Returns
    -------
    list of dict
        One row per speed: ``quantity``, ``omega2`` and ``rpm`` computed,
        ``report_omega2`` and ``report_rpm``.

    Examples
    --------
    >>> for r in worked_example_comparison():
    ...     print(r["quantity"], round(r["omega2"], 3), round(r["rpm"], 1))
    shaft-critical speed 0.779 136.8
    self-excited range begins 1.609 196.6
    self-excited range ends 4.836 340.9
    """
    res = stability(worked_example(), omega_max=3.0) if result is None else result
    w_r = res.rotor.w_r
    rng = next(r for r in res.unstable_ranges if r.kind == SELF_EXCITED)
    rows = []
    for name, key, om in (("shaft-critical speed", "shaft_critical", res.shaft_critical[0]),
                          ("self-excited range begins", "self_excited_start", rng.start.omega),
                          ("self-excited range ends", "self_excited_end", rng.end.omega)):
        rows.append({"quantity": name, "omega2": om**2, "rpm": to_rpm(om * w_r),
                     "report_omega2": WORKED_EXAMPLE_REPORT_OMEGA2[key], "report_rpm": WORKED_EXAMPLE_REPORT_RPM[key]})
    return rows
