"""The verdict table and the verification checks of the compliance report (section 6).

:func:`verdict_rows` reads the numbers :func:`coleman.report.analysis.compliance_analysis`
collected and states each requirement of 14 CFR 27.663 / 29.663 with the
case, its margin (``{"value", "unit"}``) and ``pass`` (``True``/``False``,
``None`` for a row that informs and is not a requirement).
:func:`verification` checks the methods used against each other on this rotor:
the Floquet analysis against the constant-coefficient one on the equal-blade
rotor, the monodromy matrix against Hill's method on the failure case, and the
two root-found damper values against the analysis just below and above them.
"""

from __future__ import annotations

import math
import numpy as np

from ..io.text import quantity

__all__ = ["verdict_rows", "verification"]


def _row(requirement: str, case: str, method: str, margin, passed, note: str = "") -> dict:
    return {"requirement": requirement, "case": case, "method": method, "margin": margin, "pass": passed,
            "note": note}


def _speed_row(requirement: str, case: str, method: str, m: dict) -> dict:
    v = m["margin"]["value"]
    note = ("no growing range in the analysed speeds: margin to their ends, a lower bound" if m["lower_bound"]
            else "the nearest growing range reaches into the operating range" if v < 0 else "")
    return _row(requirement, case, method, m["margin"], m["lower_bound"] or v > 0, note)


def verdict_rows(data: dict) -> list[dict]:
    """One row per requirement and case.

    Parameters
    ----------
    data : dict
        :attr:`coleman.report.analysis.ComplianceReport.data` up to section 5.

    Returns
    -------
    list of dict
        ``requirement``, ``case``, ``method``, ``margin``, ``pass``, ``note``.
    """
    rows = []
    cc = "constant-coefficient (eq. 31)"
    rows.append(_speed_row("free of ground resonance over the operating range", "all dampers working", cc,
                           data["margins"]["unstable_range"]))
    n = data["rotor"]["blades"]
    for s in data["margins"]["shaft_critical"]:
        m, at = s["margin"], f"{s['speed']['rpm']:.2f} rpm"
        if n >= 3:
            rows.append(_row("shaft-critical speed (eq. 39) outside the operating range", at, "eq. 39", m, None,
                             "information: forced, not self-excited, for n >= 3 blades"
                             + ("; inside the operating range" if s["inside"] else "")))
        else:
            rows.append(_row("shaft-critical speed (eq. 38) outside the operating range", at, "eq. 38", m,
                             m["value"] > 0))
    sf = data["single_failure"]
    for c in sf["lag_damper_inoperative"]["cases"]:
        rows.append(_speed_row("single failure does not cause ground resonance",
                               f"{c['label']} inoperative", "Floquet", c))
    for c in sf["landing_gear_damper_inoperative"]["cases"]:
        rows.append(_speed_row("single failure does not cause ground resonance",
                               f"landing-gear damper {c['damper']} inoperative", cc, c))
    deg = sf["degraded_damper"]
    f1 = deg["one_damper"]["critical_effectiveness"]
    rows.append(_row("critical effectiveness of one lag damper (others working)", "blade 0 damper degraded",
                     "Floquet, Brent", None if f1 is None else quantity(1.0 - f1, "fraction"), None,
                     "information: margin = share of the fitted damper that may be lost"
                     + ("" if f1 is None else f" (critical effectiveness {f1:.4g})")))
    ld = data["least_damping"]
    fitted = ld["fitted"]
    for free, key, label in (("lag", "lag_damper", "lag damper"), ("pylon", "damping_x", "landing-gear damping")):
        need = ld[free]["physical"][key]["value"] if ld[free]["physical"] else None
        have = fitted["equivalent_lag_damper" if free == "lag" else key]["value"] if fitted[key] else 0.0
        if need is None:
            rows.append(_row(f"fitted {label} at least the least required", "all dampers working",
                             "Brent's method", None, False, "no damping up to the search limit stabilises the rotor"))
            continue
        m = have / need - 1.0 if need > 0 else math.inf
        rows.append(_row(f"fitted {label} at least the least required", "all dampers working", "Brent's method",
                         quantity(m, "fraction") if math.isfinite(m) else None, m >= 0,
                         "" if need > 0 else "none needed"))
    u = data.get("uncertainty")
    if u is not None:
        wc = u["worst_case"]
        rows.append(_row("free of ground resonance over the tolerance box", "worst case", "differential evolution",
                         quantity(wc["margin_per_s"], "1/s"), not wc["unstable"],
                         "margin: minus the largest growth rate over the box and the operating range"))
        mc = u["monte_carlo"]
        if mc and mc["samples"]:
            lo, hi = mc["confidence_95"]["wilson"]
            rows.append(_row("probability of instability", f"{mc['samples']} Monte Carlo samples", "Monte Carlo",
                             quantity(mc["probability"], "probability"), None,
                             f"information: 95 % Wilson interval {lo:.4g} .. {hi:.4g}"))
    return rows


def verification(rep, bladed, op_grid) -> list[dict]:
    """Cross-checks of the methods on this rotor.

    Parameters
    ----------
    rep : ComplianceReport
        Sections 1-5 computed.
    bladed : BladedRotor
        The equal-blade individual-blade model of the rotor.
    op_grid : ndarray
        The Floquet grid over the operating range [rad/s].

    Returns
    -------
    list of dict
        ``check``, ``values`` (what was compared), ``difference``, ``tolerance``, ``pass``.
    """
    from ..core.analysis import stability
    from ..floquet import floquet_exponents
    from ..floquet.design import worst_growth

    out = []
    check = rep.check
    w_r = check.reference_frequency
    res = check.result
    om = res.whirl.omega
    lo, hi = (w / w_r for w in check.operating_range)
    inside = np.flatnonzero((om >= max(lo, op_grid[0] / w_r)) & (om <= hi))
    i = inside[int(np.argmax(np.max(-res.whirl.roots.imag[inside], axis=1)))] if inside.size else 0
    # eq. 31 holds the whirling lag modes; the others (collective, ...) are decoupled lag oscillators
    cc = max(float(np.max(-res.whirl.roots.imag[i])) * w_r, check.rotor.decoupled_lag_growth(float(om[i]) * w_r))
    fl = floquet_exponents(bladed, float(om[i]) * w_r).max_growth
    tol = 1e-6 * w_r
    out.append({"check": "Floquet (individual-blade equations) against the constant-coefficient determinant "
                         "(with the decoupled lag modes) on the equal-blade rotor, largest growth rate at "
                         f"{om[i] * w_r / (2 * math.pi / 60):.2f} rpm",
                "values": {"floquet_per_s": fl, "constant_coefficient_per_s": cc},
                "difference": abs(fl - cc), "tolerance": tol, "pass": abs(fl - cc) <= tol})
    sweep = rep.lag_sweeps[0]
    k = int(np.argmax(sweep.max_growth))
    w = float(sweep.speeds[k])
    a, b = (floquet_exponents(sweep.rotor, w, method=m).max_growth for m in ("monodromy", "hill"))
    out.append({"check": "one lag damper inoperative: monodromy matrix against Hill's method, largest growth rate "
                         f"at {w / (2 * math.pi / 60):.2f} rpm",
                "values": {"monodromy_per_s": a, "hill_per_s": b}, "difference": abs(a - b), "tolerance": tol,
                "pass": abs(a - b) <= tol})
    need = check.damping.value
    if math.isfinite(need) and need > 0:
        growing = []
        for f in (0.99, 1.01):
            r = stability(check.rotor.to_rotor().replace(lambda_beta=f * need), hi, omega_min=lo)
            growing.append(any(not u.marginal for u in r.unstable_ranges))
        out.append({"check": "least lag damper (Brent): unstable range in the operating range at 0.99 times it, "
                             "none at 1.01 times it (constant-coefficient analysis)",
                    "values": {"unstable_at_0.99": growing[0], "unstable_at_1.01": growing[1]},
                    "difference": None, "tolerance": None, "pass": growing == [True, False]})
    least = rep.data["single_failure"]["degraded_damper"]["one_damper"]["least_lag_damper"]
    one = 0.0 if least is None else least["value"]["value"]
    if one > 0:
        g = [worst_growth(bladed.with_blade(0, lag_damper=f * one), op_grid)[0] for f in (0.99, 1.01)]
        out.append({"check": "critical damper effectiveness (Brent): worst Floquet growth over the operating range "
                             "positive at 0.99 times blade 0's least damper, negative at 1.01 times it",
                    "values": {"growth_at_0.99_per_s": g[0], "growth_at_1.01_per_s": g[1]},
                    "difference": None, "tolerance": None, "pass": g[0] > 0 > g[1]})
    return out
