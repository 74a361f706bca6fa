"""Ground-resonance compliance report (14 CFR 27.663 / 29.663): every analysis that applies, in one document.

:func:`compliance_analysis` computes the numbers (:mod:`coleman.report.analysis`,
:mod:`coleman.report.verdict`); :func:`write_report` writes ``report.json``,
a self-contained ``report.html`` and optionally ``report.pdf``
(:mod:`coleman.report.figures`, :mod:`coleman.report.html`,
:mod:`coleman.report.pdf`).  ``coleman report`` is the command line.
"""

from .analysis import ComplianceReport, compliance_analysis
from .write import FORMATS, write_report

__all__ = ["ComplianceReport", "compliance_analysis", "write_report", "FORMATS"]
