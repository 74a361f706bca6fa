"""Write the compliance report's files, each atomically: ``report.json``, ``report.html``, ``report.pdf``."""

from __future__ import annotations

import json
import math
import os
import platform
from datetime import datetime, timezone
from pathlib import Path

from ..errors import ColemanError
from ..io.files import atomic_write, ensure_dir

__all__ = ["write_report", "FORMATS", "TIMESTAMP_KEY"]

#: Documents ``--format`` may ask for (``report.json`` is always written).
FORMATS = ("html", "pdf")
#: The key of ``report.json`` holding the time of generation (the one line that differs between runs).
TIMESTAMP_KEY = "generated"


def _software() -> dict:
    import matplotlib
    import numpy
    import scipy

    from .. import __version__

    return {"coleman": __version__, "numpy": numpy.__version__, "scipy": scipy.__version__,
            "matplotlib": matplotlib.__version__, "python": platform.python_version()}


def _finite(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    raise TypeError(f"not JSON serialisable: {type(v).__name__}")


def _clean(v):
    """NaN and infinities as ``None`` (JSON has neither)."""
    if isinstance(v, dict):
        return {k: _clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def _now() -> str:
    """Now in UTC to the second, or ``SOURCE_DATE_EPOCH`` (reproducible builds) when that is set."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is not None:
        try:
            t = datetime.fromtimestamp(int(epoch), timezone.utc)
        except (ValueError, OverflowError, OSError):
            raise ColemanError(f"SOURCE_DATE_EPOCH = {epoch!r}: must be whole seconds since 1970") from None
    else:
        t = datetime.now(timezone.utc)
    return t.strftime("%Y-%m-%dT%H:%M:%SZ")


def write_report(rep, out, formats=("html",), *, timestamp: str | None = None) -> list[Path]:
    """Write ``report.json`` and the documents of ``formats`` to the folder ``out``.

    Parameters
    ----------
    rep : ComplianceReport
        From :func:`coleman.report.analysis.compliance_analysis`; its ``data``
        gains ``software``, ``generated`` and ``figures``.
    out : path-like
        Output folder (created if needed).
    formats : sequence of str
        Any of :data:`FORMATS`.
    timestamp : str, optional
        Time of generation (default: now, UTC, to the second; ``SOURCE_DATE_EPOCH``
        when set, for reproducible output).

    Returns
    -------
    list of Path
        The files written.
    """
    bad = [f for f in formats if f not in FORMATS]
    if bad:
        raise ColemanError(f"format = {','.join(formats)!r}: choose from {', '.join(FORMATS)}")
    from .figures import png_bytes, report_figures

    out = ensure_dir(Path(out))
    stamp = timestamp or _now()
    figures = report_figures(rep)
    data = rep.data
    data["software"] = _software()
    data[TIMESTAMP_KEY] = stamp
    data["figures"] = [{"name": n, "caption": c} for n, c, _ in figures]
    written = []
    text = json.dumps(_clean(data), indent=2, allow_nan=False, default=_finite)
    if "html" in formats:
        from .html import render_html

        pngs = [(n, c, png_bytes(f)) for n, c, f in figures]
        written.append(atomic_write(out / "report.html", render_html(data, pngs, stamp)))
    if "pdf" in formats:
        from .pdf import render_pdf
        from .text import report_lines

        title = f"Ground-resonance compliance report: {data['rotor']['name'] or data['rotor']['file']}"
        lines = report_lines(data) + ["", f"Generated {stamp} by coleman {data['software']['coleman']}"]
        written.append(atomic_write(out / "report.pdf", render_pdf(lines, figures, title)))
    written.append(atomic_write(out / "report.json", text + "\n"))
    return written
