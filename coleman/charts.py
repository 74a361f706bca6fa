"""Regenerate the report's figures from the theory.

So far: Fig. 2 (whirl speeds of the worked example, coupled and uncoupled)
and Fig. 3 (the complex frequency in the unstable range).  The stability
charts (Figs. 4-11) are the subject of a later issue.

Every figure is written as the requested image formats plus a CSV of the data
behind it; all writes are atomic, and the data files are deterministic.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from .analysis import stability
from .errors import ColemanError
from .fileio import atomic_write, ensure_dir
from .models import worked_example

__all__ = ["regenerate", "FORMATS"]

FORMATS = ("png", "svg", "pdf", "csv")


def _csv(header: list[str], cols: list[np.ndarray]) -> str:
    buf = io.StringIO()
    buf.write(",".join(header) + "\n")
    for row in zip(*cols):
        buf.write(",".join(f"{v:.12g}" for v in row) + "\n")
    return buf.getvalue()


def _save(fig, out: Path, stem: str, formats: list[str], dpi: int) -> list[Path]:
    written = []
    for fmt in formats:
        if fmt == "csv":
            continue
        buf = io.BytesIO()
        meta = {"Software": None} if fmt == "png" else ({"Date": None} if fmt == "svg" else {"CreationDate": None})
        fig.savefig(buf, format=fmt, dpi=dpi, metadata=meta)
        written.append(atomic_write(out / f"{stem}.{fmt}", buf.getvalue()))
    return written


def fig2(out: Path, formats: list[str], dpi: int) -> list[Path]:
    """Fig. 2: coupling between pylon and hinge motion (worked example)."""
    import matplotlib.pyplot as plt
    from matplotlib.figure import Figure

    res = stability(worked_example(), omega_max=2.6, points=801)
    unc = stability(worked_example(A3=0.0), omega_max=2.6, points=801)
    written = []
    if "csv" in formats:
        wr = res.whirl
        cols = [wr.omega] + [c for j in range(wr.roots.shape[1]) for c in (wr.roots[:, j].real, wr.roots[:, j].imag)]
        head = ["omega"] + [f"{p}_w{j}" for j in range(wr.roots.shape[1]) for p in ("re", "im")]
        written.append(atomic_write(out / "fig02_whirl_speeds.csv", _csv(head, cols)))
    fig = Figure(figsize=(7, 5.5))
    ax = fig.subplots()
    unc.whirl.plot(ax=ax, color="0.55", show_complex=False, ls=(0, (8, 4)), label="uncoupled ($A_3=0$)")
    res.plot(ax=ax)
    ax.legend(loc="lower left", fontsize=8)
    ax.set_ylim(-2.6, 2.6)
    ax.set_title("Fig. 2  Coupling between pylon and hinge motion\n"
                 r"$A_1=0.07,\ A_2=0.22,\ A_3=0.1,\ s=1$ (uncoupled $A_3=0$ long-dashed)", fontsize=10)
    written += _save(fig, out, "fig02_whirl_speeds", formats, dpi)
    plt.close("all")
    return written


def fig3(out: Path, formats: list[str], dpi: int) -> list[Path]:
    """Fig. 3: real and imaginary parts of the whirl speed in the unstable range."""
    from matplotlib.figure import Figure

    res = stability(worked_example(), omega_max=2.6, points=801)
    rng = res.unstable_ranges[0]
    om = np.linspace(rng.start.omega, rng.end.omega, 400)
    from .polynomial import CharacteristicPolynomial

    roots = CharacteristicPolynomial(res.rotor).roots(om)
    j = np.argmax(-roots.imag, axis=1)
    w = roots[np.arange(len(om)), j]
    written = []
    if "csv" in formats:
        written.append(atomic_write(out / "fig03_complex_frequency.csv",
                                    _csv(["omega", "re_w_f", "im_w_f"], [om, w.real, w.imag])))
    fig = Figure(figsize=(7, 4.5))
    ax = fig.subplots()
    ax.plot(om, w.real, "-k", label=r"$\mathrm{Re}\,\omega_f/\omega_r$")
    ax.plot(om, w.imag, "--k", label=r"$\mathrm{Im}\,\omega_f/\omega_r$")
    ax.plot(om, -w.imag, ":k", lw=0.8, label=r"$\mathrm{Im}$ of the conjugate root (decaying)")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel(r"rotor speed $\omega/\omega_r$")
    ax.set_ylabel(r"$\omega_f/\omega_r$")
    ax.legend()
    ax.set_title("Fig. 3  The complex frequency in the unstable range\n"
                 r"$A_1=0.07,\ A_2=0.22,\ A_3=0.1,\ s=1$", fontsize=10)
    written += _save(fig, out, "fig03_complex_frequency", formats, dpi)
    return written


FIGURES = (fig2, fig3)


def regenerate(out: Path, formats: str | list[str] = "png,csv", dpi: int = 150, progress: bool = True) -> list[Path]:
    """Write every available figure into ``out``.

    Parameters
    ----------
    out : path
        Output folder, created if needed.
    formats : str or list of str
        Any of ``png, svg, pdf, csv``.
    dpi : int
        Raster resolution, 20 to 1200.
    progress : bool
        Show a progress bar (tqdm) on stderr.
    """
    fmts = [f.strip().lower() for f in formats.split(",")] if isinstance(formats, str) else list(formats)
    bad = [f for f in fmts if f not in FORMATS]
    if bad or not fmts:
        raise ColemanError(f"format = {','.join(fmts)!r}: choose from {', '.join(FORMATS)}")
    if isinstance(dpi, bool) or not isinstance(dpi, int) or not 20 <= dpi <= 1200:
        raise ColemanError(f"dpi = {dpi!r}: must be an integer in [20, 1200]")
    import matplotlib

    matplotlib.use("Agg", force=False)
    out = ensure_dir(Path(out))
    from tqdm import tqdm

    written: list[Path] = []
    for fn in tqdm(FIGURES, desc="charts", unit="fig", disable=not progress):
        written += fn(out, fmts, dpi)
    return written
