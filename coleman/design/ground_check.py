"""A designer's ground-resonance check of a physical rotor over its operating range, in rpm.

:func:`check_ground_resonance` analyses a :class:`~coleman.rotor.physical.PhysicalRotor`
from rest to somewhat above its operating range, and collects what a design
report states (report pp. 28-29):

* the shaft-critical speeds (eq. 39) and the self-excited ranges, in rpm, each
  with its margin to the operating range (the ends are root-found by
  :func:`coleman.core.analysis.stability`, never read off the grid);
* the least lag damper that keeps every speed of the operating range stable
  (:func:`coleman.design.queries.min_damping`, exact), beside the report's Fig. 10
  criterion and Deutsch's product criterion, all in N m s/rad, and the margin
  of the fitted damper over each;
* optionally the pylon parameters identified from an added-mass test
  (:class:`coleman.identify.AddedMassFit`) with their standard errors.

:meth:`GroundResonanceCheck.summary_rows` gives the summary table (quantity,
value, unit, margin), :meth:`GroundResonanceCheck.summary_table` the same as
Markdown.  Numbers are SI except speeds, which are in rpm (revolutions, or
whirl cycles, per minute).  The module uses numpy and scipy; matplotlib is
imported by :meth:`GroundResonanceCheck.plot` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import ParameterError
from ..rotor.physical import PhysicalRotor
from ..rotor.speed import RAD_S_PER_RPM, to_hz

__all__ = ["RPM", "GroundResonanceCheck", "check_ground_resonance"]

RPM = RAD_S_PER_RPM
"""One revolution per minute in rad/s."""


def _fraction_range(value) -> tuple[float, float]:
    try:
        lo, hi = (float(x) for x in value)
    except (TypeError, ValueError):
        raise ParameterError("operating_range", value, "must be two fractions of the rated speed (lo, hi)") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 <= lo < hi):
        raise ParameterError("operating_range", value, "must satisfy 0 <= lo < hi, finite (fractions of rated)")
    return lo, hi


def _speed(value) -> float:
    from ..io.units import parse_quantity

    v = parse_quantity("rated_speed", value, "angular_speed")
    if not (math.isfinite(v) and v > 0):
        raise ParameterError("rated_speed", value, "must be a finite speed > 0")
    return v


def _distance(a: float, b: float, lo: float, hi: float) -> float:
    """Signed distance from ``[a, b]`` to ``[lo, hi]``: positive when apart, negative when they overlap."""
    return max(lo - b, a - hi)


@dataclass(frozen=True)
class GroundResonanceCheck:
    """Ground-resonance margins of a physical rotor over its operating range (report pp. 28-29).

    Attributes
    ----------
    rotor : PhysicalRotor
        The rotor checked, with its fitted lag damper.
    rated_speed : float
        Rated rotor speed [rad/s].
    operating_range : tuple of float
        Operating speeds [rad/s].
    result : StabilityResult
        :func:`coleman.core.analysis.stability` from rest to ``analysis_max`` (in
        units of ``w_r``; the rotor's ``w_r`` converts).
    damping : MinimumDamping
        :func:`coleman.design.queries.min_damping` of the lag damper over the
        operating range.
    identified : AddedMassFit or None
        The added-mass fit the pylon's ``K_x`` and ``M_x`` came from, if given.
    """

    rotor: PhysicalRotor
    rated_speed: float
    operating_range: tuple[float, float]
    result: object = field(repr=False)
    damping: object = field(repr=False)
    identified: object = field(default=None, repr=False)

    @property
    def reference_frequency(self) -> float:
        """``w_r = sqrt(K_x / M_x)`` [rad/s]."""
        return self.rotor.reference_frequency

    @property
    def shaft_critical_rpm(self) -> list[float]:
        """Shaft-critical speeds (eq. 39) in the analysed range [rpm]."""
        return [w * self.reference_frequency / RPM for w in self.result.shaft_critical]

    def _ranges_rpm(self, marginal: bool) -> list[tuple[float, float]]:
        k = self.reference_frequency / RPM
        return [(r.start.omega * k if r.start else self.result.omega_range[0] * k,
                 r.end.omega * k if r.end else math.inf) for r in self.result.unstable_ranges
                if r.marginal is marginal]

    @property
    def unstable_ranges_rpm(self) -> list[tuple[float, float]]:
        """``(start, end)`` of each growing range [rpm]; ``inf`` where it runs past the analysed speeds.

        Ranges flagged ``marginal`` by the analysis (growth below
        :data:`coleman.core.results.MARGINAL_GROWTH`, the level of rounding) are in
        :attr:`marginal_ranges_rpm` instead.
        """
        return self._ranges_rpm(False)

    @property
    def marginal_ranges_rpm(self) -> list[tuple[float, float]]:
        """``(start, end)`` of the marginal ranges [rpm], e.g. a lag mode without a spring at rest."""
        return self._ranges_rpm(True)

    def _lag_si(self, ratio: float) -> float:
        """A lag damping ratio ``lambda_beta`` as ``B_beta = lambda_beta I w_r`` [N m s/rad]."""
        return ratio * self.rotor.inertia * self.reference_frequency if math.isfinite(ratio) else math.nan

    @property
    def min_lag_damper(self) -> float:
        """Least lag damper for stability over the operating range [N m s/rad] (exact; NaN if none)."""
        return self._lag_si(self.damping.value)

    @property
    def report_criterion(self) -> float:
        """Lag damper of the report's approximate criterion (Fig. 10) [N m s/rad]."""
        return self._lag_si(self.damping.approximate)

    @property
    def deutsch_criterion(self) -> float:
        """Lag damper of Deutsch's product criterion [N m s/rad] (NaN off an isotropic pylon)."""
        return self._lag_si(self.damping.deutsch)

    def tradeoff(self, pylon_dampers) -> dict:
        """Least lag damper for each pylon damper (both pylon directions alike), in SI, with the criteria.

        :func:`coleman.design.queries.damping_tradeoff` over the operating range,
        converted with ``B_x = lambda_x M_x w_r`` and ``B_beta = lambda_beta I w_r``.

        Parameters
        ----------
        pylon_dampers : sequence of float
            Pylon dampers ``B_x = B_y`` [N s/m].

        Returns
        -------
        dict
            Lists keyed ``pylon_damper`` [N s/m], ``lag_damper`` (exact),
            ``report_criterion`` and ``deutsch`` [N m s/rad]; NaN where no
            lag damper up to the search limit suffices.
        """
        from .queries import damping_tradeoff

        wr = self.reference_frequency
        nd = self.rotor.to_rotor()
        lams = [float(b) / (self.rotor.total_mass_x * wr) for b in pylon_dampers]
        rng = tuple(w / wr for w in self.operating_range)
        t = damping_tradeoff(nd, lams, rng)
        return {"pylon_damper": [float(b) for b in pylon_dampers],
                **{k: [self._lag_si(v) for v in t[key]] for k, key in
                   (("lag_damper", "lambda_beta"), ("report_criterion", "report_criterion"), ("deutsch", "deutsch"))}}

    def summary_rows(self) -> list[dict]:
        """The report's summary table: one dict per row.

        Each row has ``quantity``, ``value`` (a float, or ``(lo, hi)`` for a
        range), ``stderr`` (float or ``None``), ``unit`` and ``margin``, with
        ``margin_unit`` and a short ``note``.  Speed margins are signed
        distances to the operating range in rpm (negative: inside it);
        damper margins are the fitted damper over the required one, minus 1.

        Returns
        -------
        list of dict
        """
        lo, hi = (w / RPM for w in self.operating_range)
        rated = self.rated_speed / RPM
        rows: list[dict] = []

        def row(quantity, value, unit, margin=None, margin_unit="", note="", stderr=None):
            rows.append(dict(quantity=quantity, value=value, stderr=stderr, unit=unit, margin=margin,
                             margin_unit=margin_unit, note=note))

        fit = self.identified
        if fit is not None:
            row("pylon stiffness K_x (added-mass test)", fit.stiffness, "N/m", stderr=fit.stiffness_stderr,
                note=f"{100 * fit.confidence:.10g}% interval {fit.stiffness_ci[0]:.4g} .. {fit.stiffness_ci[1]:.4g}")
            row("pylon mass M_x (added-mass test)", fit.mass, "kg", stderr=fit.mass_stderr,
                note=f"{100 * fit.confidence:.10g}% interval {fit.mass_ci[0]:.4g} .. {fit.mass_ci[1]:.4g}")
        row("pylon frequency w_r = sqrt(K_x/M_x)", self.reference_frequency / RPM, "cpm",
            note=f"{to_hz(self.reference_frequency):.4g} Hz")
        row("rated rotor speed", rated, "rpm")
        row("operating range", (lo, hi), "rpm", note=f"{lo / rated:.0%} .. {hi / rated:.0%} of rated")
        n = self.rotor.blades
        for w in self.shaft_critical_rpm:
            d = _distance(w, w, lo, hi)
            note = "passed through at run-up; forced, not self-excited for n >= 3" if n >= 3 and d < 0 else ""
            row("shaft-critical speed (eq. 39)", w, "rpm", d, "rpm", note)
        for a, b in self.unstable_ranges_rpm:
            d = _distance(a, b, lo, hi)
            row("self-excited range", (a, b), "rpm", d, "rpm", "INSIDE the operating range" if d < 0 else "")
        for a, b in self.marginal_ranges_rpm:
            row("marginal range (growth at rounding level)", (a, b), "rpm",
                note="reported, not a growing mode: growth < 1e-6 w_r")
        if not self.unstable_ranges_rpm:
            top = self.result.omega_range[1] * self.reference_frequency / RPM
            row("self-excited range", None, "rpm", top - hi, "rpm",
                f"none up to {top:.4g} rpm, the top of the analysis: the margin is at least this")
        fitted = self.rotor.equivalent_lag_damper
        ib = self.rotor.interblade_damper > 0 or self.rotor.interblade2_damper > 0
        row("lag damper fitted B_beta" + (" (equivalent hub damper of the inter-blade dampers, eq. D2)" if ib
                                          else ""), fitted, "N m s/rad")
        for name, req in (("least lag damper (exact, over the operating range)", self.min_lag_damper),
                          ("lag damper, report's criterion (Fig. 10)", self.report_criterion),
                          ("lag damper, Deutsch's criterion", self.deutsch_criterion)):
            m = fitted / req - 1.0 if math.isfinite(req) and req > 0 else None
            note = "does not apply" if not math.isfinite(req) else "none needed" if req == 0 else ""
            row(name, req, "N m s/rad", m, "fraction", note)
        return rows

    def summary_table(self) -> str:
        """:meth:`summary_rows` as a Markdown table (quantity | value | unit | margin).

        Returns
        -------
        str
        """
        def num(v):
            return "--" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.4g}"

        out = ["| quantity | value | unit | margin |", "|---|---|---|---|"]
        for r in self.summary_rows():
            v = r["value"]
            if isinstance(v, tuple):
                text = f"{num(v[0])} .. {num(v[1])}"
            else:
                text = num(v)
                if r["stderr"] is not None and math.isfinite(r["stderr"]):
                    text += f" ± {r['stderr']:.2g}"
            m = r["margin"]
            if m is None:
                mtext = ""
            elif r["margin_unit"] == "fraction":
                mtext = f"{m:+.1%}"
            else:
                mtext = f"{m:+.4g} {r['margin_unit']}"
            if r["note"]:
                mtext = f"{mtext} ({r['note']})" if mtext else r["note"]
            out.append(f"| {r['quantity']} | {text} | {r['unit']} | {mtext} |")
        return "\n".join(out)

    def to_dict(self) -> dict:
        """JSON-ready dict in the vocabulary of :mod:`coleman.io.text`; NaN becomes ``None``.

        ``rotor`` (SI); ``reference_frequency`` (``w_r``), ``rated_speed`` and
        the two ends of ``operating_range`` are speed points
        (:func:`coleman.core.results.speed_record`); ``shaft_critical`` is a
        list of speed points; ``unstable_ranges`` and ``marginal_ranges`` are
        ranges (``{"kind", "start", "end", "max_growth", "max_growth_per_s",
        "worst_mode", ...}``, an open end ``None``); the three lag dampers
        (``min_lag_damper``, ``report_criterion_lag_damper``,
        ``deutsch_criterion_lag_damper``) are ``{"value", "unit"}`` in SI, with
        ``deutsch_note`` saying why Deutsch's criterion does not apply; ``summary``
        is :meth:`summary_rows` (each row carries its ``unit``).

        Returns
        -------
        dict
        """
        from ..core.results import speed_record
        from ..io.rotor_file import KEY_DIMENSIONS
        from ..io.text import quantity
        from ..io.units import DIMENSIONS

        def clean(v):
            if isinstance(v, dict):
                return {k: clean(x) for k, x in v.items()}
            if isinstance(v, (list, tuple)):
                return [clean(x) for x in v]
            if isinstance(v, float):
                return v if math.isfinite(v) else None
            return v

        wr = self.reference_frequency
        unit = DIMENSIONS[KEY_DIMENSIONS["lag_damper"]][0]
        ranges = self.result.unstable_ranges
        return clean({
            "rotor": self.rotor.to_dict(),
            "reference_frequency": speed_record(1.0, wr),
            "rated_speed": speed_record(self.rated_speed / wr, wr),
            "operating_range": [speed_record(w / wr, wr) for w in self.operating_range],
            "shaft_critical": [speed_record(w, wr) for w in self.result.shaft_critical],
            "unstable_ranges": [r.to_dict(wr) for r in ranges if not r.marginal],
            "marginal_ranges": [r.to_dict(wr) for r in ranges if r.marginal],
            "min_lag_damper": quantity(self.min_lag_damper, unit),
            "report_criterion_lag_damper": quantity(self.report_criterion, unit),
            "deutsch_criterion_lag_damper": quantity(self.deutsch_criterion, unit),
            "deutsch_note": self.damping.deutsch_note,
            "summary": self.summary_rows(),
        })

    def plot(self, axes=None):
        """Whirl speeds and growth rate against rotor speed, in rpm (:func:`coleman.plotting.design.plot_ground_check`).

        Top: the real whirl speeds ``Re w_f`` [cycles per minute] (solid where
        the root is real, dashed where it is complex), the line ``w_f = omega``
        whose crossings are the shaft-critical speeds, and the critical speeds
        marked.  Bottom: the largest growth rate ``-Im w_f`` [1/s].  Unstable
        ranges are shaded red, the operating range green.

        Parameters
        ----------
        axes : sequence of two matplotlib Axes, optional
            Where to draw; a new figure with two rows when omitted.

        Returns
        -------
        list
            The artists drawn.
        """
        from ..plotting.design import plot_ground_check

        return plot_ground_check(self, axes=axes)


def check_ground_resonance(rotor: PhysicalRotor, rated_speed, *, operating_range=(0.0, 1.1),
                           analysis_max: float = 1.5, points: int = 401, identified=None) -> GroundResonanceCheck:
    """Check a physical rotor for ground resonance over its operating range (report pp. 28-29).

    Parameters
    ----------
    rotor : PhysicalRotor
        The rotor on its landing gear, with its fitted lag damper.
    rated_speed : float or str
        Rated rotor speed: rad/s, or a string with a unit read by
        :func:`coleman.io.units.parse_quantity` (``"240 rpm"``, ``"4 Hz"``).
    operating_range : (lo, hi)
        Operating speeds as fractions of ``rated_speed`` (default 0 to 110%).
    analysis_max : float
        Speeds analysed, from rest to ``analysis_max`` times rated (> ``hi``),
        so that a range just above the operating range shows with its margin.
    points : int
        Initial speed grid of :func:`coleman.core.analysis.stability`.
    identified : AddedMassFit, optional
        The added-mass fit that gave the pylon's ``K_x`` and ``M_x``; its
        values and standard errors head the summary.

    Returns
    -------
    GroundResonanceCheck

    Raises
    ------
    ParameterError
        ``rotor`` not a :class:`PhysicalRotor`, a bad ``rated_speed``, an
        ``operating_range`` not ``0 <= lo < hi``, or ``analysis_max <= hi``.

    References
    ----------
    .. [1] R. P. Coleman, NACA ARR 3G29 (1943), eq. 39 and pp. 28-29.
    """
    from ..core.analysis import stability
    from .queries import min_damping

    if not isinstance(rotor, PhysicalRotor):
        raise ParameterError("rotor", rotor, "must be a PhysicalRotor")
    rated = _speed(rated_speed)
    lo, hi = _fraction_range(operating_range)
    if isinstance(analysis_max, bool) or not isinstance(analysis_max, (int, float)) \
            or not math.isfinite(analysis_max) or analysis_max <= hi:
        raise ParameterError("analysis_max", analysis_max, f"must be a finite number > {hi:g} (top of the range)")
    wr = rotor.reference_frequency
    nd = rotor.to_rotor()
    result = stability(nd, analysis_max * rated / wr, points=points)
    rng = (lo * rated, hi * rated)
    damping = min_damping(rotor, "lag", rng)
    return GroundResonanceCheck(rotor, rated, rng, result, damping, identified)
