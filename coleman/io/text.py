"""Results as text, and the one vocabulary of every result's JSON form.

Every command's readable output is built from the pieces here, so that a
speed, a range or a physical value reads the same wherever it is printed.

JSON vocabulary
---------------
*Speed point*: :func:`coleman.core.results.speed_record`: ``omega`` (per
``w_r``), ``omega_squared`` and, when ``w_r`` is known, ``rad_s``, ``hz`` and
``rpm``.

*Range*: ``{"kind", "start", "end", "max_growth", ...}``; ``start`` and ``end``
are speed points, or ``null`` where the range runs past the analysed speeds;
``max_growth`` is per ``w_r`` and ``max_growth_per_s`` in 1/s when ``w_r`` is
known; ``worst_mode`` is the speed point of the largest growth.

*Physical quantity* (anything with a unit that is not a speed point or a
growth rate): ``{"value": 630.76, "unit": "N*m*s/rad"}`` (:func:`quantity`),
with the unit written as :data:`coleman.io.units.DIMENSIONS` writes it.  The
names of the speed-point fields (``rpm``, ``rad_s``, ``hz``) and the suffix
``_per_s`` of growth rates are the units of those numbers.  Counts, ratios and
the nondimensional parameters of ``docs/theory.md`` are plain numbers.
"""

from __future__ import annotations

import math

__all__ = ["quantity", "sig", "with_unit", "speed_text", "speed_point_text", "range_text", "columns",
           "stability_text"]

CPM = 2 * math.pi / 60


def quantity(value, unit: str) -> dict | None:
    """A physical value for JSON: ``{"value": value, "unit": unit}``; ``None`` for a missing or non-finite value.

    Parameters
    ----------
    value : float or None
    unit : str
        The SI unit, e.g. ``"N*m*s/rad"``.
    """
    if value is None or not math.isfinite(value):
        return None
    return {"value": float(value), "unit": unit}


def sig(value, digits: int = 5) -> str:
    """``value`` to ``digits`` significant figures (``n/a`` for ``None`` or NaN, ``inf`` kept)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    if isinstance(value, float) and math.isinf(value):
        return "inf" if value > 0 else "-inf"
    if 1 <= abs(value) < 1e6:  # no exponent below a million: 483000, 2151.8, 16.232
        text = f"{value:.{max(digits - int(math.log10(abs(value))) - 1, 0)}f}"
        return text.rstrip("0").rstrip(".") if "." in text else text
    return f"{value:.{digits}g}"


def with_unit(value, unit: str = "", digits: int = 5) -> str:
    """``"12.566 rad/s"``: a value with its unit, to ``digits`` significant figures (4-6 in output).

    ``value`` may also be a :func:`quantity` dict.
    """
    if isinstance(value, dict):
        value, unit = value["value"], value["unit"]
    return sig(value, digits) if value is None else f"{sig(value, digits)} {unit}"


def speed_text(rec: dict) -> str:
    """A speed point as ``coleman stability`` prints it: ``omega``, ``omega^2`` and, with ``w_r``, rpm, rad/s, Hz."""
    s = f"omega = {rec['omega']:.6f}  (omega^2 = {rec['omega_squared']:.6f})"
    if "rpm" in rec:
        s += f"  {rec['rpm']:.2f} rpm  {rec['rad_s']:.4f} rad/s  {rec['hz']:.4f} Hz"
    return s


def speed_point_text(rec: dict | None, open_side: str = "") -> str:
    """A speed point in short form: ``"136.80 rpm"`` with ``w_r``, else ``"omega = 0.8826"``.

    Parameters
    ----------
    rec : dict or None
        A speed point (:func:`coleman.core.results.speed_record`); ``None`` is an open range end.
    open_side : {"", "start", "end"}
        Which end ``None`` stands for: it reads ``"below the range"`` / ``"beyond the range"``.
    """
    if rec is None:
        return {"start": "below the range", "end": "beyond the range"}.get(open_side, "n/a")
    if "rpm" in rec:
        return f"{rec['rpm']:.2f} rpm"
    return f"omega = {rec['omega']:.6g}"


def range_text(r: dict) -> str:
    """One line for a range of the JSON vocabulary: ends, largest growth and where it is."""
    g = f"{r['max_growth_per_s']:.4g} 1/s" if r.get("max_growth_per_s") is not None \
        else f"{r['max_growth']:.4g} (per w_r)"
    at = f" at {speed_point_text(r['worst_mode'])}" if r.get("worst_mode") else ""
    return (f"{r['kind']}: {speed_point_text(r['start'], 'start')} .. {speed_point_text(r['end'], 'end')}, "
            f"max growth {g}{at}")


def columns(rows: list[list[str]], indent: str = "  ", align: str | None = None) -> list[str]:
    """Rows of cells as aligned text lines.

    Parameters
    ----------
    rows : list of list of str
        The cells, row by row; every row has the same number of cells.
    indent : str
        Prefix of every line.
    align : str, optional
        One letter per column, ``"l"`` or ``"r"``; by default the first and
        last columns are left-aligned and the others right-aligned.
    """
    n = len(rows[0])
    align = align or ("l" + "r" * (n - 2) + "l" if n > 2 else "l" * n)
    widths = [max(len(r[i]) for r in rows) for i in range(n)]
    return [(indent + "  ".join(c.ljust(w) if a == "l" else c.rjust(w)
                                for c, w, a in zip(r, widths, align))).rstrip() for r in rows]


def _readout_speed(rec: dict) -> str:
    txt = f"omega = {rec['omega']:.4f} (omega^2 = {rec['omega_squared']:.4f})"
    if "rpm" in rec:
        txt += f", {rec['rpm']:.1f} rpm"
    return txt


def _compact(d: dict, note: str | None) -> str:
    p = d["parameters"]
    damp = ", ".join(f"{k} = {p[k]:g}" for k in ("lambda_x", "lambda_y", "lambda_beta", "lambda_a")
                     if p[k] > 0) or "undamped"
    s = p["s"] if isinstance(p["s"], str) else ("inf" if math.isinf(p["s"]) else f"{p['s']:g}")
    lo, hi = d["speed_range"]
    lines = [f"A1 = {p['A1']:g}, A2 = {p['A2']:g}, A3 = {p['A3']:g}, s = {s}, n = {p['blades']}; {damp}",
             f"speed range omega = {lo['omega']:g} .. {hi['omega']:g}"
             + (f" (w_r = {p['w_r'] / CPM:.4g} cpm)" if p.get("w_r") is not None else "")]
    lines += [f"shaft-critical: {_readout_speed(w)}" for w in d["shaft_critical"]] or ["shaft-critical: none"]
    lines += [f"point E (w_f = 0): {_readout_speed(w)}" for w in d["point_e"]]
    if not d["unstable_ranges"]:
        lines.append("stable: no unstable range in the speed range")
    for u in d["unstable_ranges"]:
        wm = u["worst_mode"]
        lines.append(f"{u['kind']} range:{' (marginal)' if u['marginal'] else ''}")
        lines.append(f"  from {_readout_speed(u['start']) if u['start'] else 'below the speed range'}")
        lines.append(f"  to   {_readout_speed(u['end']) if u['end'] else 'beyond the speed range'}")
        lines.append(f"  max growth -Im(w_f)/w_r = {u['max_growth']:.4g} at omega = {wm['omega']:.4f}, "
                     f"whirl w_f = {wm['frequency_fixed']:.4f}")
    if note:
        lines.append(note)
    return "\n".join(lines)


def stability_text(d: dict, *, compact: bool = False, note: str | None = None) -> str:
    """Readable text of :meth:`coleman.core.results.StabilityResult.to_dict`.

    Parameters
    ----------
    d : dict
        ``StabilityResult.to_dict()``.
    compact : bool
        ``False``: the table ``coleman stability`` prints; ``True``: the short
        readout of the notebook explorer (:func:`coleman.plotting.explorer.readout`).
    note : str, optional
        A last line (compact form only), e.g. about the stability chart.

    Returns
    -------
    str
    """
    if compact:
        return _compact(d, note)
    p = d["parameters"]
    lines = ["Coleman ground-resonance analysis",
             "  " + ", ".join(f"{k} = {sig(v, 6) if isinstance(v, float) else v}" for k, v in p.items()
                              if v is not None and not isinstance(v, list))]
    for j, m in enumerate(p.get("modes", [])):  # airframe modes (docs/airframe_modes.md), nondimensional
        lines.append(f"  airframe mode {j}: mass = {sig(m['mass'], 6)}, frequency = {sig(m['frequency'], 6)}, "
                     f"damping = {sig(m['damping'], 6)}, hub direction = {sig(m['direction_deg'], 6)} deg")
    if p.get("w_r") is not None:
        lines.append(f"  w_r = {with_unit(p['w_r'], 'rad/s')} = {with_unit(p['w_r'] / CPM, 'cpm')}")
    lo, hi = d["speed_range"]
    lines.append(f"  speed range: omega = {lo['omega']:g} .. {hi['omega']:g}")
    if "lag_dampers" in d:
        ld = d["lag_dampers"]
        lines.append("  lag dampers: " + ", ".join(f"{k} {with_unit(q)}" for k, q in ld.items() if k != "note"))
        lines.append(f"    {ld['note']}")
    lines.append("Shaft-critical speeds:")
    lines += ["  " + speed_text(r) for r in d["shaft_critical"]] or ["  none"]
    lines.append("Point E (w_f = 0):")
    lines += ["  " + speed_text(r) for r in d["point_e"]] or ["  none"]
    lines.append("Unstable ranges:")
    if not d["unstable_ranges"]:
        lines.append("  none: stable over the speed range")
    for r in d["unstable_ranges"]:
        lines.append(f"  {r['kind']}" + ("  (marginal: growth at rounding level)" if r["marginal"] else ""))
        lines.append("    start: " + (speed_text(r["start"]) if r["start"] else "below the speed range"))
        lines.append("    end:   " + (speed_text(r["end"]) if r["end"] else "beyond the speed range"))
        wm = r["worst_mode"]
        g = f"    max growth rate -Im(w_f)/w_r = {r['max_growth']:.6g}"
        if "max_growth_per_s" in r:
            g += f" ({r['max_growth_per_s']:.4g} 1/s)"
        lines.append(g + f" at omega = {wm['omega']:.6f}, whirl w_f = {wm['frequency_fixed']:.6f}")
    return "\n".join(lines)
