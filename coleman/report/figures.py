"""The figures of the compliance report, drawn by :mod:`coleman.plotting` on bare matplotlib figures.

:func:`report_figures` returns ``(name, caption, Figure)`` for each figure
that applies; :func:`png_bytes` renders one.  No pyplot, no global matplotlib
state: each figure is a :class:`matplotlib.figure.Figure`.
"""

from __future__ import annotations

import io

from ..rotor.speed import RAD_S_PER_RPM

__all__ = ["report_figures", "png_bytes", "DPI"]

#: Resolution of the embedded PNGs.
DPI = 100


def png_bytes(fig) -> bytes:
    """The figure as PNG bytes (deterministic for the same figure)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
    return buf.getvalue()


def _operating(ax, lo: float, hi: float, label: bool = True) -> None:
    ax.axvspan(lo, hi, color="tab:green", alpha=0.12, lw=0, label="operating range" if label else None)


def _margin_text(m: dict) -> str:
    v = m["margin"]["value"]
    if v < 0:
        return f"margin {v:.4g} rpm: a growing range lies in the operating range"
    return f"margin {'>= ' if m['lower_bound'] else ''}{v:.4g} rpm to the nearest growing range"


def report_figures(rep) -> list[tuple[str, str, object]]:
    """The report's figures.

    Parameters
    ----------
    rep : ComplianceReport

    Returns
    -------
    list of (name, caption, matplotlib.figure.Figure)
    """
    from matplotlib.figure import Figure

    from ..plotting.whirl import plot_growth

    d = rep.data
    lo, hi = (p["rpm"] for p in d["analysis"]["operating_range"])
    check = rep.check
    w_r = check.reference_frequency
    k = w_r / RAD_S_PER_RPM
    figs = []

    fig = Figure(figsize=(8, 7), layout="constrained")
    axes = fig.subplots(2, 1, sharex=True)
    check.plot(axes=axes)
    axes[1].set_title(_margin_text(d["margins"]["unstable_range"]) + "; shaft-critical: "
                      + (", ".join(f"{s['speed']['rpm']:.1f} rpm (margin {s['margin']['value']:.4g})"
                                   for s in d["margins"]["shaft_critical"]) or "none"), fontsize=9)
    figs.append(("whirl_speeds", "Coleman whirl-speed diagram (top, whirl speeds in cycles per minute) and largest "
                 "growth rate (bottom) against rotor speed, constant-coefficient analysis (eq. 31); operating range "
                 "green, growing ranges red.", fig))

    for k, (sweep, case) in enumerate(zip(rep.lag_sweeps, d["single_failure"]["lag_damper_inoperative"]["cases"])):
        fig = Figure(figsize=(8, 6.5), layout="constrained")
        axes = fig.subplots(2, 1, sharex=True)
        sweep.plot(axes, speed_scale=1 / RAD_S_PER_RPM, speed_label="rotor speed [rpm]",
                   frequency_label=r"frequency Im $\lambda / 2\pi$ [cycles/min]",
                   growth_label=r"growth rate Re $\lambda$ [1/s]")
        for i, ax in enumerate(axes):
            _operating(ax, lo, hi, i == 0)
        axes[0].legend(loc="upper left", fontsize=8)
        axes[1].set_title(f"{case['label']} inoperative: {_margin_text(case)}", fontsize=9)
        figs.append(("lag_damper_inoperative" + (f"_{k + 1}" if k else ""),
                     f"One lag damper inoperative ({case['label']}): Floquet exponents of the individual-blade "
                     "equations against rotor speed; unstable ranges shaded red, operating range green.", fig))

    fig = Figure(figsize=(8, 4.2), layout="constrained")
    ax = fig.subplots()
    plot_growth(check.result, ax=ax, speed_scale=k, growth_scale=w_r, speed_unit="rpm", growth_unit="1/s",
                shade=False, label="all dampers working")
    for (key, res), color in zip(rep.gear, ("tab:red", "tab:purple")):
        plot_growth(res, ax=ax, speed_scale=k, growth_scale=w_r, speed_unit="rpm", growth_unit="1/s",
                    shade=False, color=color, label=f"{key} = 0 (inoperative)")
    _operating(ax, lo, hi)
    ax.legend(fontsize=8)
    figs.append(("landing_gear_damper_inoperative", "Each landing-gear damper inoperative: largest growth rate "
                 "against rotor speed (constant-coefficient analysis, eq. 31), beside the rotor with all dampers "
                 "working.", fig))

    deg = d["single_failure"]["degraded_damper"]
    s = deg["sweep"]
    fig = Figure(figsize=(7, 4.2), layout="constrained")
    ax = fig.subplots()
    ax.plot(s["effectiveness"], s["one_damper_worst_growth_per_s"], "o-", color="tab:red", ms=3,
            label="blade 0 damper degraded, others working (Floquet)")
    ax.plot(s["effectiveness"], s["all_dampers_worst_growth_per_s"], "s-", color="tab:blue", ms=3,
            label="all dampers degraded alike (constant-coefficient)")
    ax.axhline(0.0, color="0.5", lw=0.8)
    for key, color in (("one_damper", "tab:red"), ("all_dampers", "tab:blue")):
        f = deg[key]["critical_effectiveness"]
        if f is not None:
            ax.axvline(f, color=color, lw=0.8, ls="--")
            ax.annotate(f"{f:.3g}", (f, 0), textcoords="offset points", xytext=(3, 5), fontsize=8, color=color)
    ax.set_xlabel("lag-damper effectiveness (fraction of the fitted damper)")
    ax.set_ylabel("largest growth rate over the operating range [1/s]")
    ax.legend(fontsize=8)
    figs.append(("degraded_damper", "Degraded lag damper: largest growth rate over the operating range against the "
                 "damper's effectiveness; dashed: the critical effectiveness found by Brent's method.", fig))

    if rep.worst_case is not None:
        fig = Figure(figsize=(7, 0.6 * len(rep.worst_case.names) + 1.6), layout="constrained")
        rep.worst_case.plot(ax=fig.subplots())
        figs.append(("worst_case", "Worst case over the tolerance box: where each parameter sits in its interval.",
                     fig))
    if rep.monte_carlo is not None and rep.monte_carlo.n:
        fig = Figure(figsize=(11, 4.2), layout="constrained")
        rep.monte_carlo.plot("histograms", ax=fig.subplots(1, 2))
        figs.append(("monte_carlo", "Monte Carlo: distributions of the stability margin and of the onset speed.",
                     fig))
    return figs
