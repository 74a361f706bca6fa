"""The compliance report as a PDF (matplotlib's PdfPages): text pages, then the figures, one per page."""

from __future__ import annotations

import io
import textwrap

__all__ = ["render_pdf", "LINES_PER_PAGE"]

#: Text lines on one A4 page.
LINES_PER_PAGE = 80
_WIDTH = 110   # characters per line before wrapping


def render_pdf(lines: list[str], figures: list[tuple[str, str, object]], title: str) -> bytes:
    """The PDF bytes: ``lines`` on A4 text pages, then each figure with its caption.

    Parameters
    ----------
    lines : list of str
        The text (:func:`coleman.report.text.report_lines`, with the timestamp line).
    figures : list of (name, caption, matplotlib.figure.Figure)
    title : str
        The document title (PDF metadata).

    Returns
    -------
    bytes
        No creation date in the metadata, so that the same input gives the same
        bytes apart from the timestamp line.
    """
    from matplotlib.backends.backend_pdf import PdfPages
    from matplotlib.figure import Figure

    from .. import __version__

    wrapped = []
    for line in lines:
        indent = len(line) - len(line.lstrip())
        wrapped += textwrap.wrap(line, _WIDTH, subsequent_indent=" " * (indent + 4)) or [""]
    buf = io.BytesIO()
    meta = {"Title": title, "Creator": f"coleman {__version__}", "CreationDate": None}
    with PdfPages(buf, metadata=meta) as pdf:
        for start in range(0, len(wrapped), LINES_PER_PAGE):
            page = Figure(figsize=(8.27, 11.69))
            page.text(0.06, 0.96, "\n".join(wrapped[start:start + LINES_PER_PAGE]), family="monospace", fontsize=7,
                      va="top", ha="left", linespacing=1.35, parse_math=False)
            pdf.savefig(page)
        for name, caption, fig in figures:
            fig.suptitle("\n".join(textwrap.wrap(caption, 100)), fontsize=8)
            pdf.savefig(fig, bbox_inches="tight")
    return buf.getvalue()
