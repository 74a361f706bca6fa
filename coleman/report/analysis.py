"""The numbers of a ground-resonance compliance report (14 CFR 27.663 / 29.663), computed by the existing analyses.

:func:`compliance_analysis` runs, for one physical rotor file with equal
blades and an operating range:

1. the rotor and airframe data as read, with the nondimensional parameters
   (:meth:`coleman.rotor.physical.PhysicalRotor.to_rotor`);
2. the constant-coefficient analysis over the analysed speeds
   (:func:`coleman.core.analysis.stability`, as ``coleman stability``) and the
   margins of the operating range to every unstable range and shaft-critical
   speed (:class:`coleman.design.ground_check.GroundResonanceCheck`);
3. the single-failure cases: one lag damper inoperative (Floquet,
   :func:`coleman.floquet.floquet_sweep`, as ``coleman floquet``), each
   landing-gear damper inoperative (constant-coefficient), and the degraded
   damper (critical effectiveness by Brent's method:
   :func:`coleman.floquet.design.least_lag_damper` for one blade,
   :func:`coleman.design.min_damping.min_damping` for all blades);
4. the least lag and pylon damping (:func:`coleman.design.min_damping.min_damping`,
   as ``coleman design min-damping``) with the report's and Deutsch's criteria;
5. with an uncertainty file, the worst case over the tolerance box and the
   Monte Carlo probability of instability (:mod:`coleman.uncertainty`, as
   ``coleman sweep``);
6. the verdict table and the verification checks (:mod:`coleman.report.verdict`).

Numbers go into :attr:`ComplianceReport.data` in the vocabulary of
:mod:`coleman.io.text` (speed points, ranges, ``{"value", "unit"}``).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, replace

import numpy as np

from ..core.results import speed_record
from ..errors import ColemanError, ParameterError
from ..io.rotor_file import KEY_DIMENSIONS
from ..io.text import quantity
from ..io.units import DIMENSIONS
from ..rotor.speed import RAD_S_PER_RPM

__all__ = ["ComplianceReport", "compliance_analysis", "range_margin", "DEFAULT_FLOQUET_POINTS",
           "DEFAULT_POINTS", "DEFAULT_OMEGA_MAX", "EFFECTIVENESS", "FLOQUET_FLOOR"]

#: Speeds of the Floquet sweeps over the analysed range (``coleman floquet --points``).
DEFAULT_FLOQUET_POINTS = 121
#: Top of the analysed speeds [per ``w_r``] without ``range`` in the rotor file, as ``coleman stability``.
DEFAULT_OMEGA_MAX = 3.0
#: Speed grid of the constant-coefficient analysis without ``points`` in the rotor file, as ``coleman stability``.
DEFAULT_POINTS = 401
#: Damper effectiveness fractions of the degraded-damper sweep.
EFFECTIVENESS = tuple(np.round(np.linspace(0.0, 1.2, 13), 10).tolist())
# Floquet grid over the operating range for the worst growth (refined between points): at least 11 speeds, as
# fine as the sweep over the analysed range, at most 41
_OPERATING_GRID = (11, 41)
#: Lowest speed [per ``w_r``] of the degraded-damper Floquet grid: nearer rest the monodromy matrix needs many
#: steps per revolution (and the rotor at rest has constant coefficients), while the lag mode meets a pylon mode
#: (``omega - nu = w_x`` or ``w_y``, ``nu >= 0``) only at ``omega >= w_x, w_y``.
FLOQUET_FLOOR = 0.2

RPM = RAD_S_PER_RPM


def _unit(key: str) -> str:
    return DIMENSIONS[KEY_DIMENSIONS[key]][0]


def range_margin(ranges: list[dict], operating: tuple[float, float], analysed: tuple[float, float]) -> dict:
    """Margin of the operating range to the nearest growing range, in rpm.

    Parameters
    ----------
    ranges : list of dict
        Ranges of the JSON vocabulary (``start``/``end`` speed points, ``None``
        for an open end); those flagged ``marginal`` are left out.
    operating, analysed : (lo, hi)
        Operating and analysed speeds [rpm].

    Returns
    -------
    dict
        ``margin`` (``{"value", "unit": "rpm"}``; negative when a range reaches
        into the operating range), ``lower_bound`` (``True`` when no range was
        found: the margin is then the distance to the ends of the analysed
        speeds, a lower bound) and ``nearest`` (the range, or ``None``).
    """
    from ..design.ground_check import _distance

    lo, hi = operating
    best, nearest = math.inf, None
    for r in ranges:
        if r.get("marginal"):
            continue
        a = r["start"]["rpm"] if r["start"] is not None else analysed[0]
        b = r["end"]["rpm"] if r["end"] is not None else math.inf
        d = _distance(a, b, lo, hi)
        if d < best:
            best, nearest = d, r
    if nearest is None:
        return {"margin": quantity(min(lo - analysed[0], analysed[1] - hi), "rpm"), "lower_bound": True,
                "nearest": None}
    return {"margin": quantity(best, "rpm"), "lower_bound": False, "nearest": nearest}


@dataclass
class ComplianceReport:
    """The result of :func:`compliance_analysis`: the numbers and the objects the figures are drawn from.

    Attributes
    ----------
    data : dict
        Everything ``report.json`` holds (see :func:`compliance_analysis`).
    check : GroundResonanceCheck
        Baseline margins; its ``result`` is the constant-coefficient analysis.
    lag_sweeps : list of FloquetSweep
        One lag damper inoperative, per case.
    gear : list of (str, StabilityResult)
        Each landing-gear damper inoperative.
    worst_case, monte_carlo : WorstCase, MonteCarlo or None
        With an uncertainty file.
    """

    data: dict
    check: object = field(repr=False)
    lag_sweeps: list = field(default_factory=list, repr=False)
    gear: list = field(default_factory=list, repr=False)
    worst_case: object = field(default=None, repr=False)
    monte_carlo: object = field(default=None, repr=False)


def _stage(bar, name: str) -> None:
    if bar is not None:
        bar.set_postfix_str(f"done: {name}")
        bar.update(1)


def _as_read(path: str) -> dict:
    """The rotor file's top-level values as written (strings with units, or numbers)."""
    with open(path, "rb") as f:
        raw = tomllib.load(f)
    return {k: v for k, v in raw.items() if not isinstance(v, (dict, list))}


def _rotor_section(cfg, path: str, nd) -> dict:
    p = cfg.rotor
    written = _as_read(path)
    rows = {}
    for k, v in p.to_dict().items():
        if k == "blades":
            continue
        value = math.inf if v == "inf" else v
        rows[k] = {"value": v if v == "inf" else float(value), "unit": _unit(k), "as_written": written.get(k)}
    return {
        "name": cfg.name, "file": str(path), "blades": p.blades, "physical": rows,
        "derived": {"blade_inertia": quantity(p.inertia, _unit("blade_inertia")),
                    "total_mass_x": quantity(p.total_mass_x, "kg"), "total_mass_y": quantity(p.total_mass_y, "kg"),
                    "reference_frequency": speed_record(1.0, nd.w_r)},
        "nondimensional": nd.to_dict(),
        "method": "PhysicalRotor.to_rotor: A1 = m_b a b / I, A2 = K_beta/(I w_r^2), A3 = n m_b^2 b^2/(2 M_x I), "
                  "s = K_y/K_x, mu = M_y/M_x, lambda_x = B_x/(M_x w_r), lambda_y = B_y/(M_y w_r), "
                  "lambda_beta = B_beta/(I w_r), w_r = sqrt(K_x/M_x), M = m + n m_b (docs/theory.md, eqs. 26-31)",
    }


def _floquet_case(sweep, speeds, w_r: float) -> dict:
    """A Floquet sweep's numbers in the keys of ``coleman floquet --json`` (modes left out)."""
    g = sweep.max_growth
    k = int(np.argmax(g))
    flo = sweep.to_dict()
    return {"speed_range": [speed_record(speeds[0] / w_r, w_r), speed_record(speeds[-1] / w_r, w_r)],
            "points": int(len(speeds)), "stable": sweep.stable, "unstable_ranges": flo["unstable_ranges"],
            "least_stable": {"speed": speed_record(speeds[k] / w_r, w_r), "max_growth_per_s": float(g[k]),
                             "note": "largest growth rate Re(lambda) on the speed grid"},
            "method": flo["method"], "speeds_rpm": (np.asarray(speeds) / RPM).tolist(),
            "max_growth_per_s": g.tolist()}


def _grid_growth(result, lo: float, hi: float) -> float:
    """Largest growth [per w_r] on a constant-coefficient result's grid, speeds in ``[lo, hi]`` (per w_r)."""
    om = result.whirl.omega
    inside = (om >= lo) & (om <= hi)
    return float(np.max(-result.whirl.roots.imag[inside])) if inside.any() else math.nan


def compliance_analysis(cfg, rotor_file: str, *, operating=None, rated=None, spec=None, uncertainty_file=None,
                        floquet_points: int = DEFAULT_FLOQUET_POINTS, samples: int | None = None,
                        seed: int | None = None, workers: int | None = 1, progress: bool = False) -> ComplianceReport:
    """Run every analysis of the compliance report on one rotor file.

    Parameters
    ----------
    cfg : RotorConfig
        The loaded rotor file (:func:`coleman.io.rotor_file.load_rotor`), equal blades.
    rotor_file : str
        Its path (read again for the values as written).
    operating : (lo, hi), optional
        Operating range [rad/s]; default the uncertainty file's range, else the analysed range.
    rated : float, optional
        Rated speed [rad/s]; default the top of the operating range.
    spec : UncertaintySpec, optional
        Tolerance box and distributions (:func:`coleman.io.uncertainty_file.load_uncertainty`).
    uncertainty_file : str, optional
        Its path, for the record.
    floquet_points : int
        Speeds of each Floquet sweep over the analysed range (3 .. 2000).
    samples, seed : int, optional
        Monte Carlo samples and seed (default: the uncertainty file's).
    workers : int or None
        Monte Carlo processes (1: serial in this process; ``None``: all cores).
    progress : bool
        Show a tqdm bar over the stages (and the Monte Carlo chunks).

    Returns
    -------
    ComplianceReport

    Raises
    ------
    ColemanError
        Unequal blades, an operating range outside the analysed speeds (naming
        ``operating``), or a bad ``floquet_points``.
    """
    from ..core.analysis import stability
    from ..design.ground_check import GroundResonanceCheck
    from ..design.min_damping import min_damping
    from ..floquet import floquet_sweep
    from ..floquet.design import least_lag_damper, worst_growth

    if cfg.blade_overrides:
        raise ColemanError(f"{rotor_file}: the report needs equal blades (no [[blade]] tables); it makes the "
                           "single-failure cases itself")
    if not 3 <= floquet_points <= 2000:
        raise ColemanError(f"floquet-points = {floquet_points}: must be between 3 and 2000")
    p = cfg.rotor
    nd = p.to_rotor()
    w_r = nd.w_r
    if cfg.speed_range is not None:
        a_lo, a_hi = cfg.speed_range
        source = f"range in {rotor_file}"
    else:
        a_lo, a_hi = 0.0, DEFAULT_OMEGA_MAX * w_r
        source = f"0 .. {DEFAULT_OMEGA_MAX:g} w_r (no range in {rotor_file})"
    points = cfg.points if cfg.points is not None else DEFAULT_POINTS
    if operating is None:
        operating = spec.speed_range if spec is not None and spec.speed_range is not None else (a_lo, a_hi)
    lo, hi = (float(w) for w in operating)
    if not lo < hi:
        raise ColemanError(f"operating = {lo / RPM:g} .. {hi / RPM:g} rpm: the lower speed must be below the upper")
    tol = 1e-9 * a_hi
    if lo < a_lo - tol or hi > a_hi + tol:
        raise ColemanError(f"operating = {lo / RPM:g} .. {hi / RPM:g} rpm: outside the analysed speeds "
                           f"{a_lo / RPM:g} .. {a_hi / RPM:g} rpm ({source}); give --operating inside them "
                           "or widen range in the rotor file")
    rated = hi if rated is None else float(rated)
    op_rpm, an_rpm = (lo / RPM, hi / RPM), (a_lo / RPM, a_hi / RPM)
    n_stages = 8 + (2 if spec is not None else 0)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=n_stages, desc="coleman report", unit="step", leave=False)
    try:
        data = {"rotor": _rotor_section(cfg, rotor_file, nd),
                "analysis": {"speed_range": [speed_record(w / w_r, w_r) for w in (a_lo, a_hi)], "points": points,
                             "source": source,
                             "operating_range": [speed_record(w / w_r, w_r) for w in (lo, hi)],
                             "rated_speed": speed_record(rated / w_r, w_r), "floquet_points": floquet_points}}

        # 2. baseline: constant-coefficient analysis (as `coleman stability`), margins (ground check)
        result = stability(nd, a_hi / w_r, omega_min=a_lo / w_r, points=points)
        lag = min_damping(p, "lag", (lo, hi))
        check = GroundResonanceCheck(p, rated, (lo, hi), result, lag)
        sd = result.to_dict()
        base_margin = range_margin(sd["unstable_ranges"], op_rpm, an_rpm)
        shaft = [{"speed": s, "margin": quantity(max(op_rpm[0] - s["rpm"], s["rpm"] - op_rpm[1]), "rpm"),
                  "inside": op_rpm[0] <= s["rpm"] <= op_rpm[1]} for s in sd["shaft_critical"]]
        data["stability"] = sd
        data["margins"] = {"method": "constant-coefficient determinant (eq. 31), range ends by root-finding; "
                                     "margins are signed distances to the operating range (negative: inside)",
                           "unstable_range": base_margin, "shaft_critical": shaft,
                           "summary": check.to_dict()["summary"]}
        _stage(bar, "baseline")

        # 3a. one lag damper inoperative (Floquet, as `coleman floquet`): the hub-to-blade damper of blade 0 and,
        # when fitted, the inter-blade damper between blades 0 and 1 (and 0 and 2)
        bladed = cfg.bladed_rotor()
        speeds = np.linspace(a_lo, a_hi, floquet_points)
        failures = []  # equal blades: every blade (pair) gives the same rotor turned by 2 pi k / n
        if p.lag_damper > 0 or not (p.interblade_damper or p.interblade2_damper):
            failures.append(("lag_damper", "lag damper of blade 0", bladed.with_blade(0, lag_damper=0.0)))
        for name, step, what in (("interblade_dampers", 1, "inter-blade"),
                                 ("interblade2_dampers", 2, "blade-to-second-blade")):
            if getattr(bladed, name):
                failures.append((name.removesuffix("s"), f"{what} damper between blades 0 and {step}",
                                 replace(bladed, **{name: (0.0,) + getattr(bladed, name)[1:]})))
        lag_sweeps, lag_cases = [], []
        for damper, label, rotor_k in failures:
            sweep = floquet_sweep(rotor_k, speeds)
            case = {"blade": 0, "damper": damper, "label": label, **_floquet_case(sweep, speeds, w_r)}
            case.update(range_margin(case["unstable_ranges"], op_rpm, an_rpm))
            lag_sweeps.append(sweep)
            lag_cases.append(case)
        data["single_failure"] = {"lag_damper_inoperative": {
            "method": "Floquet exponents of the individual-blade equations (monodromy matrix, or the rotating-frame "
                      "eigenproblem on an isotropic pylon), unstable-range ends by Brent's method",
            "equal_blades": True,
            "note": f"The {p.blades} blades are equal, so the rotor with blade k's damper (or the damper between "
                    "blades k and k+j) inoperative is the rotor with blade 0's turned by 2 pi k / n: one case "
                    "per kind of damper suffices",
            "cases": lag_cases}}
        _stage(bar, "lag damper inoperative")

        # 3b. each landing-gear damper inoperative (constant-coefficient)
        gear, gear_cases = [], []
        for key in ("damping_x", "damping_y"):
            r = stability(replace(p, **{key: 0.0}).to_rotor(), a_hi / w_r, omega_min=a_lo / w_r, points=points)
            d = r.to_dict()
            gear.append((key, r))
            gear_cases.append({"damper": key, "fitted": quantity(getattr(p, key), _unit(key)),
                               "stability": d, **range_margin(d["unstable_ranges"], op_rpm, an_rpm)})
        data["single_failure"]["landing_gear_damper_inoperative"] = {
            "method": "constant-coefficient determinant (eq. 31) with the damper set to 0, as coleman stability "
                      "on the rotor file with that damper 0", "cases": gear_cases}
        _stage(bar, "landing-gear damper inoperative")

        # 3c. degraded damper: critical effectiveness (Brent) and the sweep
        fitted = p.lag_damper
        g_lo = max(lo, FLOQUET_FLOOR * w_r)
        n_grid = int(np.clip(math.ceil((hi - g_lo) / (speeds[1] - speeds[0])) + 1, *_OPERATING_GRID))
        op_grid = np.linspace(g_lo, hi, n_grid)
        try:
            one = least_lag_damper(bladed.with_blade(0, lag_damper=0.0), op_grid, working=(0,),
                                   upper=max(fitted, 1e-9))
            one_note = None
        except ParameterError as e:   # no damper on blade 0 alone stabilises the rotor
            one, one_note = None, str(e)
        _stage(bar, "critical damper effectiveness")
        one_growth, all_growth = [], []
        for f in EFFECTIVENESS:
            one_growth.append(worst_growth(bladed.with_blade(0, lag_damper=f * fitted), op_grid)[0])
            r = stability(replace(p, lag_damper=f * fitted).to_rotor(), hi / w_r, omega_min=lo / w_r, points=41)
            all_growth.append(_grid_growth(r, lo / w_r, hi / w_r) * w_r)
        all_need = check.min_lag_damper
        data["single_failure"]["degraded_damper"] = {
            "one_damper": {
                "method": f"Floquet worst growth over the operating range (grid of {n_grid} speeds from "
                          f"{op_grid[0] / RPM:.6g} rpm, peak refined), "
                          "its zero in blade 0's lag damper by Brent's method "
                          "(coleman.floquet.design.least_lag_damper)",
                "critical_effectiveness": one.value / fitted if one is not None and fitted > 0 else None,
                "least_lag_damper": None if one is None else one.to_dict(w_r), "note": one_note},
            "all_dampers": {
                "method": "constant-coefficient least lag damper over the operating range (Brent's method, "
                          "coleman design min-damping --free lag) over the fitted one",
                "critical_effectiveness": all_need / fitted if fitted > 0 and math.isfinite(all_need) else None,
                "least_lag_damper": quantity(all_need, _unit("lag_damper"))},
            "fitted_lag_damper": quantity(fitted, _unit("lag_damper")),
            "sweep": {"effectiveness": list(EFFECTIVENESS), "one_damper_worst_growth_per_s": one_growth,
                      "all_dampers_worst_growth_per_s": all_growth,
                      "note": "largest growth rate over the operating range; all dampers: on a 41-speed grid"}}
        _stage(bar, "degraded-damper sweep")

        # 4. least damping (as `coleman design min-damping`)
        pylon = min_damping(p, "pylon", (lo, hi))
        data["least_damping"] = {
            "method": "least damping ratio for which the largest growth rate over the operating range is zero "
                      "(Brent's method), beside the report's approximate criterion (Fig. 10) and Deutsch's "
                      "product criterion",
            "lag": lag.to_dict(), "pylon": pylon.to_dict(),
            "fitted": {**{k: quantity(getattr(p, k), _unit(k)) for k in ("lag_damper", "damping_x", "damping_y")},
                       # what the least lag damper is compared with: the hub damper equivalent to all (eq. D2)
                       "equivalent_lag_damper": quantity(p.equivalent_lag_damper, _unit("lag_damper"))}}
        _stage(bar, "least damping")

        # 5. uncertainty (as `coleman sweep`)
        wc = mc = None
        if spec is not None:
            from ..uncertainty.probability import monte_carlo
            from ..uncertainty.tolerance_box import worst_case

            seed = spec.seed if seed is None else seed
            samples = spec.samples if samples is None else samples
            wc = worst_case(p, spec, (lo, hi), seed=seed)
            w = wc.to_dict()
            for n, q in w["parameters"].items():
                q["unit"] = _unit(n)
            _stage(bar, "worst case")
            m = None
            if samples:
                mc = monte_carlo(p, spec, samples=samples, seed=seed, speed_range=(lo, hi),
                                 executor="serial" if workers == 1 else None, workers=workers, progress=progress)
                m = mc.to_dict()
                for q in m["parameters"]:
                    q["unit"] = _unit(q["name"])
            _stage(bar, "Monte Carlo")
            data["uncertainty"] = {
                "file": str(uncertainty_file), "parameters": list(spec.names),
                "method": "worst case: differential evolution over the tolerance box and the speed, started from "
                          "the box's corners; Monte Carlo: samples of the distributions, each analysed over the "
                          "operating range, probability with its 95 % Wilson interval",
                "worst_case": w, "monte_carlo": m}
        else:
            data["uncertainty"] = None
        rep = ComplianceReport(data, check, lag_sweeps, gear, wc, mc)

        from .verdict import verdict_rows, verification

        data["verdict"] = verdict_rows(data)
        data["compliant"] = all(r["pass"] is not False for r in data["verdict"])
        _stage(bar, "verdict")
        data["verification"] = verification(rep, bladed, op_grid)
        _stage(bar, "verification")
    finally:
        if bar is not None:
            bar.close()
    return rep
