"""The compliance report as plain text: the summary ``coleman report`` prints and the PDF's text pages."""

from __future__ import annotations

from ..io.text import range_text, sig, speed_point_text, with_unit

__all__ = ["margin_text", "pass_text", "verdict_text", "report_lines"]


def margin_text(m) -> str:
    """A verdict margin (``{"value", "unit"}`` or ``None``) as text."""
    if m is None:
        return "n/a"
    if m["unit"] == "fraction":
        return f"{m['value']:+.1%}"
    if m["unit"] == "probability":
        return sig(m["value"], 4)
    return f"{sig(m['value'], 5)} {m['unit']}"


def pass_text(p) -> str:
    """``PASS``, ``FAIL`` or ``info`` (a row that is not a requirement)."""
    return "info" if p is None else "PASS" if p else "FAIL"


def _ranges(ranges: list[dict]) -> list[str]:
    return ["    " + range_text(r) for r in ranges] or ["    none in the analysed speeds"]


def verdict_text(data: dict) -> str:
    """``COMPLIANT ...`` or ``NOT COMPLIANT (k requirement(s) fail)``."""
    if data["compliant"]:
        return "COMPLIANT (every requirement passes)"
    return f"NOT COMPLIANT ({sum(v['pass'] is False for v in data['verdict'])} requirement(s) fail)"


def report_lines(data: dict) -> list[str]:
    """The report's sections as lines of text (numbers as in ``report.json``, rounded).

    Parameters
    ----------
    data : dict
        :attr:`coleman.report.analysis.ComplianceReport.data`.

    Returns
    -------
    list of str
    """
    r = data["rotor"]
    a = data["analysis"]
    lo, hi = (speed_point_text(p) for p in a["operating_range"])
    lines = [f"Ground-resonance compliance report: {r['name'] or r['file']}",
             f"  rotor file {r['file']}; {r['blades']} blades; operating range {lo} .. {hi}; analysed "
             f"{speed_point_text(a['speed_range'][0])} .. {speed_point_text(a['speed_range'][1])}",
             "  verdict: " + verdict_text(data),
             "", "1. Rotor and airframe data (SI)"]
    for k, q in r["physical"].items():
        lines.append(f"    {k:26s} {with_unit(q['value'] if q['value'] != 'inf' else float('inf'), q['unit'])}"
                     + (f"   (file: {q['as_written']})" if q["as_written"] is not None else ""))
    nd = r["nondimensional"]
    lines.append("    nondimensional: " + ", ".join(f"{k} = {sig(v, 6) if isinstance(v, float) else v}"
                                                   for k, v in nd.items()))
    lines += ["", "2. Constant-coefficient analysis (eq. 31)", "  shaft-critical speeds (eq. 39):"]
    lines += [f"    {speed_point_text(s['speed'])}, margin {margin_text(s['margin'])}"
              for s in data["margins"]["shaft_critical"]] or ["    none"]
    lines.append("  unstable ranges:")
    lines += _ranges(data["stability"]["unstable_ranges"])
    lines += ["", "3. Single failures"]
    for c in data["single_failure"]["lag_damper_inoperative"]["cases"]:
        lines.append(f"  {c['label']} inoperative (Floquet):")
        lines += _ranges(c["unstable_ranges"])
    lines.append("    " + data["single_failure"]["lag_damper_inoperative"]["note"])
    for c in data["single_failure"]["landing_gear_damper_inoperative"]["cases"]:
        lines.append(f"  landing-gear damper {c['damper']} inoperative (constant-coefficient):")
        lines += _ranges(c["stability"]["unstable_ranges"])
    deg = data["single_failure"]["degraded_damper"]
    for key, label in (("one_damper", "one lag damper degraded (Floquet)"),
                       ("all_dampers", "all lag dampers degraded alike")):
        f = deg[key]["critical_effectiveness"]
        lines.append(f"  critical effectiveness, {label}: {sig(f, 5)}")
    lines += ["", "4. Least damping over the operating range"]
    ld = data["least_damping"]
    for free in ("lag", "pylon"):
        m = ld[free]
        phys = ", ".join(with_unit(q) for q in (m["physical"] or {}).values()) or "n/a"
        note = f" ({m['deutsch_note']})" if m["deutsch_note"] else ""
        lines.append(f"  {free}: exact {sig(m['value'])} ({phys}); report's criterion {sig(m['report_criterion'])}; "
                     f"Deutsch {sig(m['deutsch_criterion'])}{note}")
    lines.append("  fitted: " + ", ".join(f"{k} {with_unit(q)}" for k, q in ld["fitted"].items()))
    u = data["uncertainty"]
    if u is not None:
        wc = u["worst_case"]
        lines += ["", f"5. Uncertainty ({u['file']})",
                  f"  worst case: {'UNSTABLE' if wc['unstable'] else 'stable'}, growth {sig(wc['growth_per_s'])} 1/s "
                  f"at {speed_point_text(wc['speed'])}"]
        mc = u["monte_carlo"]
        if mc and mc["samples"]:
            ci = mc["confidence_95"]["wilson"]
            lines.append(f"  Monte Carlo: {mc['unstable']} of {mc['samples']} unstable, "
                         f"P = {sig(mc['probability'], 4)} (95 % Wilson {sig(ci[0], 4)} .. {sig(ci[1], 4)}), "
                         f"seed {mc['seed']}")
    lines += ["", "6. Verdict"]
    for v in data["verdict"]:
        lines.append(f"  {pass_text(v['pass']):4s}  {v['requirement']}; {v['case']}: margin {margin_text(v['margin'])}")
    lines.append("  verification:")
    for v in data["verification"]:
        lines.append(f"  {pass_text(v['pass']):4s}  {v['check']}")
    return lines
