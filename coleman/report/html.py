"""The compliance report as one self-contained HTML page: inline CSS, figures as base64 PNG, no scripts, no links out.

:func:`render_html` takes the report's data and its rendered figures; the only
line that differs between two runs on the same input is the one holding
:data:`TIMESTAMP_MARK`.
"""

from __future__ import annotations

import base64
import html

from ..io.text import range_text, sig, speed_point_text, with_unit
from .text import margin_text, pass_text, verdict_text

__all__ = ["render_html", "TIMESTAMP_MARK"]

#: Marks the one line of the page that holds the time of generation.
TIMESTAMP_MARK = 'class="timestamp"'

_CSS = """body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:2em}h3{font-size:1em}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left;
vertical-align:top}th{background:#f3f3f3}td.num{text-align:right;font-variant-numeric:tabular-nums}
.pass{color:#060;font-weight:bold}.fail{color:#b00;font-weight:bold}.info{color:#555}
.method{color:#555;font-size:.9em}figure{margin:1em 0}figure img{max-width:100%}figcaption{font-size:.9em;color:#444}
.verdict{font-size:1.1em;padding:.5em;border:2px solid}.verdict.ok{border-color:#060}.verdict.no{border-color:#b00}"""


def _e(x) -> str:
    return html.escape(str(x), quote=True)


def _table(head: list[str], rows: list[list], num: set[int] = frozenset()) -> str:
    out = ["<table>", "<tr>" + "".join(f"<th>{_e(h)}</th>" for h in head) + "</tr>"]
    for r in rows:
        cells = []
        for i, c in enumerate(r):
            raw = isinstance(c, _Raw)
            text = c.text if raw else _e(c)
            cls = ' class="num"' if i in num else ""
            cells.append(f"<td{cls}>{text}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


class _Raw:
    def __init__(self, text: str):
        self.text = text


def _verdict_cell(p) -> _Raw:
    cls = "info" if p is None else "pass" if p else "fail"
    return _Raw(f'<span class="{cls}">{pass_text(p)}</span>')


def _method(text: str) -> str:
    return f'<p class="method">Method: {_e(text)}</p>'


def _ranges(ranges: list[dict]) -> str:
    if not ranges:
        return "<p>No unstable range in the analysed speeds.</p>"
    return "<ul>" + "".join(f"<li>{_e(range_text(r))}</li>" for r in ranges) + "</ul>"


def _figure(name: str, caption: str, png: bytes) -> str:
    data = base64.b64encode(png).decode("ascii")
    return (f'<figure id="fig-{_e(name)}"><img alt="{_e(name)}" src="data:image/png;base64,{data}">'
            f"<figcaption>{_e(caption)}</figcaption></figure>")


def render_html(data: dict, figures: list[tuple[str, str, bytes]], timestamp: str) -> str:
    """The report page.

    Parameters
    ----------
    data : dict
        :attr:`coleman.report.analysis.ComplianceReport.data` with ``software``.
    figures : list of (name, caption, png bytes)
    timestamp : str
        Time of generation, written on one line.

    Returns
    -------
    str
    """
    figs = {n: _figure(n, c, png) for n, c, png in figures}
    r, a = data["rotor"], data["analysis"]
    title = f"Ground-resonance compliance report: {r['name'] or r['file']}"
    lo, hi = (speed_point_text(p) for p in a["operating_range"])
    ok = data["compliant"]
    sw = data["software"]
    out = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
           f"<title>{_e(title)}</title>", f"<style>{_CSS}</style>", "</head>", "<body>", f"<h1>{_e(title)}</h1>",
           f"<p>Rotor file <code>{_e(r['file'])}</code>"
           + (f", uncertainty file <code>{_e(data['uncertainty']['file'])}</code>" if data["uncertainty"] else "")
           + f". Operating range {_e(lo)} .. {_e(hi)}; rated speed {_e(speed_point_text(a['rated_speed']))}; "
           f"analysed speeds {_e(speed_point_text(a['speed_range'][0]))} .. "
           f"{_e(speed_point_text(a['speed_range'][1]))} ({_e(a['source'])}).</p>",
           f'<p class="verdict {"ok" if ok else "no"}">Verdict: {_e(verdict_text(data))}. Requirements of 14 CFR '
           "27.663 / 29.663: free of ground resonance over the operating range on the ground, and no single failure "
           "of a means of preventing it (one lag damper, one landing-gear damper) causes it.</p>",
           f'<p {TIMESTAMP_MARK}>Generated {_e(timestamp)}</p>',
           f"<p>Software: coleman {_e(sw['coleman'])} (numpy {_e(sw['numpy'])}, scipy {_e(sw['scipy'])}, "
           f"matplotlib {_e(sw['matplotlib'])}, Python {_e(sw['python'])}). Every number is in "
           "<code>report.json</code>.</p>"]

    out.append("<h2>1. Rotor and airframe data</h2>")
    rows = [[k, sig(q["value"] if q["value"] != "inf" else float("inf"), 6), q["unit"],
             "" if q["as_written"] is None else q["as_written"]] for k, q in r["physical"].items()]
    rows.insert(0, ["blades", str(r["blades"]), "", str(r["blades"])])
    out.append(_table(["quantity", "value (SI)", "unit", "as written in the file"], rows, {1}))
    der = r["derived"]
    out.append(_table(["derived", "value"], [
        ["blade inertia about the lag hinge I", with_unit(der["blade_inertia"], digits=6)],
        ["M_x = m_x + n m_b", with_unit(der["total_mass_x"], digits=6)],
        ["M_y = m_y + n m_b", with_unit(der["total_mass_y"], digits=6)],
        ["pylon frequency w_r = sqrt(K_x/M_x)", speed_point_text(der["reference_frequency"])
         + f" ({sig(der['reference_frequency']['rad_s'], 6)} rad/s, {sig(der['reference_frequency']['hz'], 5)} Hz)"]]))
    nd = r["nondimensional"]
    out.append(_table(["nondimensional parameter", "value"],
                      [[k, sig(v, 6) if isinstance(v, float) else str(v)] for k, v in nd.items()], {1}))
    out.append(_method(r["method"]))

    out.append("<h2>2. Whirl speeds, growth rate and margins</h2>")
    out.append(_method(data["margins"]["method"]))
    out.append(figs.get("whirl_speeds", ""))
    m = data["margins"]
    out.append("<h3>Shaft-critical speeds (eq. 39)</h3>")
    out.append(_table(["speed", "margin to the operating range", "inside"],
                      [[speed_point_text(s["speed"]), margin_text(s["margin"]), "yes" if s["inside"] else "no"]
                       for s in m["shaft_critical"]], {1}) if m["shaft_critical"] else "<p>None.</p>")
    out.append("<h3>Unstable ranges</h3>")
    out.append(_ranges(data["stability"]["unstable_ranges"]))
    um = m["unstable_range"]
    out.append(f"<p>Margin of the operating range to the nearest growing range: {_e(margin_text(um['margin']))}"
               + (" (no growing range in the analysed speeds: distance to their ends, a lower bound)"
                  if um["lower_bound"] else "") + ".</p>")

    sf = data["single_failure"]
    out.append("<h2>3. Single-failure cases</h2>")
    li = sf["lag_damper_inoperative"]
    out.append("<h3>One lag damper inoperative</h3>")
    out.append(_method(li["method"]))
    out.append(f"<p>{_e(li['note'])}.</p>")
    for c in li["cases"]:
        out.append(f"<p>{_e(c['label'][0].upper() + c['label'][1:])} inoperative, {c['points']} speeds "
                   f"({_e(', '.join(c['method']))}); margin {_e(margin_text(c['margin']))}:</p>")
        out.append(_ranges(c["unstable_ranges"]))
    out += [f for name, f in figs.items() if name.startswith("lag_damper_inoperative")]
    lg = sf["landing_gear_damper_inoperative"]
    out.append("<h3>One landing-gear damper inoperative</h3>")
    out.append(_method(lg["method"]))
    for c in lg["cases"]:
        out.append(f"<p>{_e(c['damper'])} = 0 (fitted {_e(with_unit(c['fitted']))}); margin "
                   f"{_e(margin_text(c['margin']))}:</p>")
        out.append(_ranges(c["stability"]["unstable_ranges"]))
    out.append(figs.get("landing_gear_damper_inoperative", ""))
    deg = sf["degraded_damper"]
    out.append("<h3>Degraded lag damper</h3>")
    rows = []
    for key, label in (("one_damper", "blade 0's damper degraded, the others working"),
                       ("all_dampers", "all dampers degraded alike")):
        q = deg[key]
        need = q["least_lag_damper"]
        if key == "one_damper" and need is not None:
            need = need["value"]
        rows.append([label, sig(q["critical_effectiveness"], 5), with_unit(need) if need else "none found",
                     q["method"] + (f" ({q['note']})" if q.get("note") else "")])
    out.append(_table(["case", "critical effectiveness", "least lag damper", "method"], rows, {1}))
    out.append(f"<p>Critical effectiveness: the least fraction of the fitted lag damper "
               f"({_e(with_unit(deg['fitted_lag_damper']))}) that keeps the operating range stable.</p>")
    out.append(figs.get("degraded_damper", ""))

    ld = data["least_damping"]
    out.append("<h2>4. Least damping required</h2>")
    out.append(_method(ld["method"]))
    rows = []
    for free, key in (("lag", "equivalent_lag_damper"), ("pylon", "damping_x")):
        q = ld[free]
        phys = ", ".join(f"{k} {with_unit(v)}" for k, v in (q["physical"] or {}).items()) or "n/a"
        rows.append([free, sig(q["value"]), phys, sig(q["report_criterion"]), sig(q["deutsch_criterion"])
                     + (f" ({q['deutsch_note']})" if q["deutsch_note"] else ""), with_unit(ld["fitted"][key])])
    out.append(_table(["damper", "exact (ratio)", "exact (SI)", "report's criterion (Fig. 10)",
                       "Deutsch's criterion", "fitted"], rows, {1}))
    out.append("<p>Ratios: lag lambda_beta = B_beta/(I w_r); pylon lambda_x = B_x/(M_x w_r) with lambda_y/lambda_x "
               "kept.</p>")

    u = data["uncertainty"]
    out.append("<h2>5. Uncertainty</h2>")
    if u is None:
        out.append("<p>No uncertainty file given (<code>--uncertainty UNC.toml</code>).</p>")
    else:
        out.append(_method(u["method"]))
        wc = u["worst_case"]
        out.append(f"<p>Worst case over the box: {'UNSTABLE' if wc['unstable'] else 'stable'}, largest growth rate "
                   f"{_e(sig(wc['growth_per_s']))} 1/s (margin {_e(sig(wc['margin_per_s']))} 1/s) at "
                   f"{_e(speed_point_text(wc['speed']))}.</p>")
        out.append(_table(["parameter", "worst value", "unit", "interval", "at bound"],
                          [[n, sig(p["value"], 6), p["unit"],
                            f"{sig(p['interval'][0], 6)} .. {sig(p['interval'][1], 6)}", p["at_bound"] or ""]
                           for n, p in wc["parameters"].items()], {1}))
        out.append(figs.get("worst_case", ""))
        mc = u["monte_carlo"]
        if mc and mc["samples"]:
            ci = mc["confidence_95"]["wilson"]
            out.append(f"<p>Monte Carlo: {mc['unstable']} of {mc['samples']} samples unstable, probability of "
                       f"instability {_e(sig(mc['probability'], 4))} (95 % Wilson interval {_e(sig(ci[0], 4))} .. "
                       f"{_e(sig(ci[1], 4))}), seed {mc['seed']}.</p>")
            out.append(figs.get("monte_carlo", ""))

    out.append("<h2>6. Verdict</h2>")
    out.append(_table(["requirement", "case", "method", "margin", "result", "note"],
                      [[v["requirement"], v["case"], v["method"], margin_text(v["margin"]), _verdict_cell(v["pass"]),
                        v["note"]] for v in data["verdict"]], {3}))
    out.append("<h3>Verification</h3>")
    out.append("<p>Checks of the methods against each other on this rotor:</p>")
    out.append(_table(["check", "values", "difference", "result"],
                      [[v["check"], ", ".join(f"{k} = {sig(x, 10) if isinstance(x, float) else x}"
                                              for k, x in v["values"].items()),
                        "" if v["difference"] is None else f"{v['difference']:.3g} (tolerance {v['tolerance']:.3g})",
                        _verdict_cell(v["pass"])] for v in data["verification"]]))
    out += ["</body>", "</html>", ""]
    return "\n".join(out)
