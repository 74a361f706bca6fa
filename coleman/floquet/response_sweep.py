"""The imbalance response against rotor speed: Bode curves, resonance peaks, and the self-excited gaps.

docs/theory.md, "Imbalance response", eqs. R10-R12.  :func:`imbalance_response` computes the
steady response (:func:`~coleman.floquet.response.steady_response`) on a grid of speeds with the
shaft-critical speeds inserted, and around each of them the speeds ``omega_c (1 +- d)``,
``d = 0.01, 0.02, 0.04, 0.08`` (so that a resonance peak near a shaft-critical speed is bracketed
however coarse the grid; elsewhere a peak closer to another than the grid spacing can be missed, as
an unstable range can: refine the grid), and then

* **stability first**: for equal blades the unstable ranges are those of :func:`coleman.core.analysis.stability`
  (eq. 31, ends by root-finding), otherwise of :func:`~coleman.floquet.sweep.floquet_sweep`.  Inside an
  unstable range there is no steady response: the curves are blank there (``NaN``; ``null`` in JSON)
  and the range is reported as such.
* **peaks**: every interior local maximum of the grid amplitude (the 1/rev semi-major axis, eq. R10)
  inside a stable run is refined to the zero of the amplitude's derivative (a central difference,
  step ``1e-6 omega``) by Brent's method, bracketed by the grid neighbours (bounded Brent
  maximisation where the derivative does not change sign there); its half-power speeds are the roots of
  ``amplitude - peak / sqrt(2)`` (Brent), and the amplification factor ``AF = omega_p / (omega_2 - omega_1)``
  (eq. R11, as API 684 and :mod:`coleman.shaft.unbalance`).
* **the shaft-critical speeds** (eq. 39, from ``stability()`` of the nominal equal-blade rotor): each is
  paired with the nearest of the peaks that lie nearer to it than to any other, and the response at the shaft-critical
  speed itself is computed, so a strong resonance (a peak, with its amplitude) is told from a weak one
  (no peak of its own, or a small one) on an anisotropic pylon (eq. R12).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import FloquetRequired, ParameterError
from .imbalance import HubImbalance
from .model import BladedRotor
from .response import SteadyResponse, choose_method, equal_blades, steady_response

__all__ = ["ResponsePeak", "CriticalResponse", "ImbalanceResponse", "imbalance_response", "nominal_rotor",
           "MAX_RESPONSE_SPEEDS"]

MAX_RESPONSE_SPEEDS = 5000
"""Most grid speeds of one :func:`imbalance_response`."""
_DIFF_STEP = 1e-6       # relative step of the central difference whose zero is the peak
_XTOL = 1e-12           # relative tolerance of the Brent searches on speed
_NEAR = (-0.08, -0.04, -0.02, -0.01, 0.01, 0.02, 0.04, 0.08)
"""Relative offsets of the speeds added around each shaft-critical speed (module docstring)."""


@dataclass(frozen=True)
class ResponsePeak:
    """A resonance peak of the hub's 1/rev amplitude (eq. R11).

    Attributes
    ----------
    speed : float
        ``omega_p`` [rad per time unit].
    amplitude : float
        Semi-major axis there.
    phase_x : float
        Phase lag of ``x`` behind ``Q_x`` there [deg].
    half_power : (float, float) or None
        ``omega_1 < omega_p < omega_2`` where the amplitude is ``1/sqrt(2)`` of the peak (``None`` when
        it does not fall that far inside the stable run).
    amplification_factor : float or None
        ``omega_p / (omega_2 - omega_1)``.
    method : str
        ``"derivative root"`` or ``"bounded maximum"``.
    response : SteadyResponse or None
        The whole steady response at the peak (harmonic content, cyclic lag, lag angles).
    """

    speed: float
    amplitude: float
    phase_x: float
    half_power: tuple[float, float] | None
    amplification_factor: float | None
    method: str
    response: SteadyResponse | None = field(default=None, repr=False)

    def to_dict(self, w_r: float, length_unit: str = "m") -> dict:
        """JSON form (speed points of :func:`coleman.core.results.speed_record`).

        Parameters
        ----------
        w_r : float
            Reference frequency of the speed points.
        length_unit : str
            Unit of the amplitude.
        """
        from ..core.results import speed_record

        hp = None if self.half_power is None else [speed_record(w / w_r, w_r) for w in self.half_power]
        return {"speed": speed_record(self.speed / w_r, w_r), "amplitude": {"value": self.amplitude,
                                                                             "unit": length_unit},
                "phase_x": {"value": self.phase_x, "unit": "deg"}, "half_power": hp,
                "amplification_factor": self.amplification_factor, "method": self.method,
                "response": None if self.response is None else self.response.to_dict(w_r, length_unit)}


@dataclass(frozen=True)
class CriticalResponse:
    """A shaft-critical speed with the response it brings (eq. R12).

    Attributes
    ----------
    speed : float
        The shaft-critical speed ``omega_c`` (eq. 39) [rad per time unit].
    unstable : bool
        ``omega_c`` lies in a self-excited range: no steady response.
    amplitude : float or None
        The 1/rev semi-major axis at ``omega_c`` itself (``None`` when unstable).
    peak : ResponsePeak or None
        The resonance peak paired with ``omega_c`` (``None``: the response has no peak of its own there).
    relative : float or None
        ``amplitude`` over the largest ``amplitude`` of all the shaft-critical speeds.
    response : SteadyResponse or None
        The whole steady response at ``omega_c`` (``None`` when unstable).
    """

    speed: float
    unstable: bool
    amplitude: float | None
    peak: ResponsePeak | None
    relative: float | None = None
    response: SteadyResponse | None = field(default=None, repr=False)

    def to_dict(self, w_r: float, length_unit: str = "m") -> dict:
        """JSON form.

        Parameters
        ----------
        w_r : float
            Reference frequency of the speed points.
        length_unit : str
            Unit of the amplitudes.
        """
        from ..core.results import speed_record

        return {"speed": speed_record(self.speed / w_r, w_r), "unstable": self.unstable,
                "amplitude": None if self.amplitude is None else {"value": self.amplitude, "unit": length_unit},
                "relative_amplitude": self.relative,
                "response": None if self.response is None else self.response.to_dict(w_r, length_unit),
                "peak": None if self.peak is None else self.peak.to_dict(w_r, length_unit)}


@dataclass(frozen=True)
class ImbalanceResponse:
    """The imbalance response of a rotor on its pylon against speed (eqs. R4-R12).

    Attributes
    ----------
    rotor : BladedRotor
    hub : HubImbalance or None
    speeds : ndarray (S,)
        Grid speeds [rad per time unit], the shaft-critical speeds inserted.
    responses : list of SteadyResponse or None
        ``None`` at a speed inside an unstable range.
    unstable : list of (float, float)
        The unstable ranges as speed intervals (clipped to the grid's span).
    unstable_ranges : list of dict
        The same ranges in the vocabulary of ``coleman stability`` / ``coleman floquet``.
    critical : list of CriticalResponse
    peaks : list of ResponsePeak
        Every peak found, in increasing speed.
    method : str
        The steady-response method used.
    stability_source : str
        Where the unstable ranges and shaft-critical speeds come from.
    """

    rotor: BladedRotor
    hub: HubImbalance | None
    speeds: np.ndarray
    responses: list = field(repr=False)
    unstable: list
    unstable_ranges: list
    critical: list
    peaks: list
    method: str
    stability_source: str

    def _array(self, get) -> np.ndarray:
        return np.array([np.nan if r is None else get(r) for r in self.responses])

    @property
    def amplitude(self) -> np.ndarray:
        """Semi-major axis of the hub's 1/rev ellipse at each speed (``NaN`` where unstable)."""
        return self._array(lambda r: r.amplitude)

    def phase(self, direction: str = "x") -> np.ndarray:
        """Phase lag [deg] of the hub's ``direction`` motion behind the force's component (``NaN`` where unstable).

        Parameters
        ----------
        direction : {"x", "y"}
        """
        return self._array(lambda r: r.phase(direction))

    @property
    def cyclic_lag(self) -> np.ndarray:
        """Semi-major axis [rad] of the 1/rev cyclic lag at each speed (``NaN`` where unstable)."""
        return self._array(lambda r: r.cyclic_lag_amplitude)

    @property
    def shaft_critical(self) -> list[float]:
        """The shaft-critical speeds [rad per time unit]."""
        return [c.speed for c in self.critical]

    def to_dict(self, length_unit: str = "m", curves: bool = True) -> dict:
        """JSON-ready: imbalance, the shaft-critical speeds with their responses, peaks, unstable ranges, curves.

        Parameters
        ----------
        length_unit : str
            The unit of the rotor's lengths (``"m"`` for SI).
        curves : bool
            Include the per-speed curves (amplitude, phases, cyclic lag, harmonic content).
        """
        from ..core.results import speed_record
        from .imbalance import rotor_imbalance

        w_r = self.rotor.reference_frequency
        S = rotor_imbalance(self.rotor)
        d = {
            "imbalance": {
                "hub": None if self.hub is None else {"magnitude": {"value": self.hub.magnitude,
                                                                    "unit": f"kg*{length_unit}"},
                                                      "angle": {"value": math.degrees(self.hub.angle), "unit": "deg"}},
                "blades": {"magnitude": {"value": abs(S), "unit": f"kg*{length_unit}"},
                           "angle": {"value": _degrees(S), "unit": "deg"},
                           "note": "sum_k m_k (a_k + b_k) e^{i phi_k} of the undeflected blades (eq. R3)"},
            },
            "method": self.method,
            "stability_source": self.stability_source,
            "speed_range": [speed_record(w / w_r, w_r) for w in (self.speeds[0], self.speeds[-1])],
            "points": int(self.speeds.size),
            "shaft_critical": [c.to_dict(w_r, length_unit) for c in self.critical],
            "peaks": [p.to_dict(w_r, length_unit) for p in self.peaks],
            "unstable_ranges": self.unstable_ranges,
            "no_steady_response": [{"start": speed_record(a / w_r, w_r), "end": speed_record(b / w_r, w_r),
                                    "note": "self-excited: no steady imbalance response"} for a, b in self.unstable],
        }
        if curves:
            nan = lambda v: None if not np.isfinite(v) else float(v)  # noqa: E731
            d["curves"] = {
                "speed_rad_s": self.speeds.tolist(),
                "amplitude": {"values": [nan(v) for v in self.amplitude], "unit": length_unit},
                "phase_x": {"values": [nan(v) for v in self.phase("x")], "unit": "deg"},
                "phase_y": {"values": [nan(v) for v in self.phase("y")], "unit": "deg"},
                "cyclic_lag": {"values": [nan(math.degrees(v)) if np.isfinite(v) else None for v in self.cyclic_lag],
                               "unit": "deg"},
            }
        return d

    def to_json(self, length_unit: str = "m", curves: bool = True, **kwargs) -> str:
        """:meth:`to_dict` as JSON (``NaN`` never written).

        Parameters
        ----------
        length_unit : str
            As :meth:`to_dict`.
        curves : bool
            As :meth:`to_dict`.
        **kwargs
            Passed to :func:`json.dumps`.
        """
        return json.dumps(self.to_dict(length_unit, curves), allow_nan=False, **kwargs)

    def plot(self, axes=None, *, speed_scale: float = 1.0, amplitude_scale: float = 1.0,
             speed_label: str = r"rotor speed $\Omega$",
             amplitude_label: str = "hub amplitude (1/rev semi-major axis)"):
        """Bode plot: hub amplitude and phase against speed, shaft-critical speeds marked, unstable ranges shaded.

        Parameters
        ----------
        axes : pair of matplotlib Axes, optional
            Amplitude (top) and phase (bottom); a new figure when omitted.
        speed_scale, amplitude_scale : float
            Multiply speeds (e.g. to rpm) and amplitudes (e.g. to mm).
        speed_label, amplitude_label : str
            Axis labels.

        Returns
        -------
        pair of Axes
        """
        from ..plotting.response import plot_imbalance_response

        return plot_imbalance_response(self, axes, speed_scale=speed_scale, amplitude_scale=amplitude_scale,
                                       speed_label=speed_label, amplitude_label=amplitude_label)


# ------------------------------------------------------------------ helpers
def _degrees(z: complex) -> float:
    """The angle of ``z`` in degrees, rounded to 1e-9 deg (an imbalance at 0 deg is not written 1e-12 deg)."""
    return round(math.degrees(math.atan2(z.imag, z.real)), 9) + 0.0 if z else 0.0


def nominal_rotor(rotor):
    """The :class:`~coleman.rotor.physical.PhysicalRotor` of an equal-blade :class:`BladedRotor` (or ``None``).

    Parameters
    ----------
    rotor : BladedRotor or PhysicalRotor or None
        A :class:`~coleman.rotor.physical.PhysicalRotor` is returned as it is.

    Returns
    -------
    PhysicalRotor or None
        ``None`` when the blades differ (eq. 31 does not hold).
    """
    from ..rotor.physical import PhysicalRotor

    if rotor is None or isinstance(rotor, PhysicalRotor):
        return rotor
    if not isinstance(rotor, BladedRotor):
        raise ParameterError("nominal", rotor, "must be a PhysicalRotor, an equal-blade BladedRotor or None")
    if not equal_blades(rotor):
        return None
    b = rotor.blades[0]
    ib = {name: (getattr(rotor, f)[0] if getattr(rotor, f) else 0.0)
          for name, f in (("interblade_damper", "interblade_dampers"), ("interblade2_damper", "interblade2_dampers"))}
    return PhysicalRotor(rotor.n, b.mass, b.hinge_offset, b.cg_offset, rotor.pylon_mass_x, rotor.stiffness_x,
                         blade_inertia=b.inertia, lag_spring=b.lag_spring, lag_damper=b.lag_damper,
                         pylon_mass_y=rotor.pylon_mass_y, stiffness_y=rotor.stiffness_y, damping_x=rotor.damping_x,
                         damping_y=rotor.damping_y, shaft_damping=rotor.shaft_damping, **ib)


def _constant_stability(physical, lo: float, hi: float):
    """Shaft-critical speeds and unstable ranges of eq. 31 (``stability()``), in rad per time unit."""
    from ..core.analysis import stability

    nd = physical.to_rotor()
    w_r = nd.w_r
    res = stability(nd, hi / w_r, omega_min=lo / w_r)
    ranges = [((lo if r.start is None else r.start.omega * w_r), (hi if r.end is None else r.end.omega * w_r))
              for r in res.unstable_ranges]
    return [w * w_r for w in res.shaft_critical], ranges, [r.to_dict(w_r) for r in res.unstable_ranges]


def _undamped(rotor: BladedRotor) -> bool:
    return not (rotor.damping_x or rotor.damping_y or rotor.shaft_damping or any(b.lag_damper for b in rotor.blades)
                or any(rotor.interblade_dampers) or any(rotor.interblade2_dampers))


def imbalance_response(rotor: BladedRotor, speeds, hub: HubImbalance | None = None, *, nominal=None,
                       method: str = "auto", progress: bool = False) -> ImbalanceResponse:
    """The steady imbalance response over ``speeds``, its peaks and the shaft-critical speeds (eqs. R4-R12).

    Parameters
    ----------
    rotor : BladedRotor
        On a pylon, damped; its unequal blades (a heavier blade: :func:`~coleman.floquet.imbalance.add_blade_mass`)
        make their own imbalance (eq. R3).
    speeds : array_like
        Increasing speeds > 0 [rad per time unit], 3 .. :data:`MAX_RESPONSE_SPEEDS`.
    hub : HubImbalance, optional
        A hub imbalance (eq. R1).
    nominal : PhysicalRotor or BladedRotor, optional
        For a rotor with unequal blades, the equal-blade rotor whose shaft-critical speeds (eq. 39)
        are reported (the rotor file's top-level rotor, say).  Ignored when the blades of ``rotor``
        are equal: its own shaft-critical speeds and unstable ranges are those of ``stability()``.
        Without one, a rotor with unequal blades reports no shaft-critical speed, only its peaks.
    method : str
        As :func:`~coleman.floquet.response.steady_response`.
    progress : bool
        A tqdm progress bar over the speeds (stderr).

    Returns
    -------
    ImbalanceResponse
    """
    if not isinstance(rotor, BladedRotor):
        raise ParameterError("rotor", rotor, "must be a BladedRotor (a rotor on a pylon)")
    method = choose_method(rotor, method)     # before any work: a method that does not apply is refused at once
    try:
        s = np.asarray(speeds, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ParameterError("speeds", speeds, "must be an array of rotor speeds") from None
    if not 3 <= s.size <= MAX_RESPONSE_SPEEDS or not np.all(np.isfinite(s)) or np.any(s <= 0) \
            or np.any(np.diff(s) <= 0):
        raise ParameterError("speeds", f"{s.size} values",
                             f"must be 3 .. {MAX_RESPONSE_SPEEDS} increasing finite speeds > 0")
    if _undamped(rotor):
        raise ParameterError("rotor", "undamped", "has no damping: its imbalance response is unbounded at every "
                             "shaft-critical speed (give a pylon, shaft or lag damper)")
    lo, hi = float(s[0]), float(s[-1])
    own = nominal_rotor(rotor)
    base = own if own is not None else nominal_rotor(nominal)
    critical: list[float] = []
    try:
        if base is not None:
            critical, const_ranges, const_dicts = _constant_stability(base, lo, hi)
        if own is not None:
            unstable, ranges, source = const_ranges, const_dicts, "stability() of eq. 31 (equal blades)"
        else:
            raise FloquetRequired("unequal blades")
    except FloquetRequired:
        from .sweep import floquet_sweep

        sw = floquet_sweep(rotor, s, progress=progress)
        unstable = [(lo if r.start is None else r.start, hi if r.end is None else r.end) for r in sw.unstable_ranges]
        ranges = sw.to_dict()["unstable_ranges"]
        source = "Floquet sweep of the individual-blade equations (ends by root-finding)" + (
            "; shaft-critical speeds from stability() of the nominal equal-blade rotor" if critical else "")
    critical = [w for w in critical if lo <= w <= hi]
    near = [w * (1 + d) for w in critical for d in _NEAR]
    grid = np.union1d(s, critical + [w for w in near if lo < w < hi])

    def stable(w: float) -> bool:
        return not any(a <= w <= b for a, b in unstable)

    def solve(w: float) -> SteadyResponse:
        return steady_response(rotor, float(w), hub, method)

    it = grid
    if progress:
        from tqdm import tqdm

        it = tqdm(grid, desc="response", unit="speed", leave=False)
    responses = [solve(w) if stable(w) else None for w in it]
    amp = np.array([np.nan if r is None else r.amplitude for r in responses])
    peaks = _peaks(grid, amp, solve)
    rows = _pair(critical, peaks, stable, solve)
    return ImbalanceResponse(rotor, hub, grid, responses, unstable, ranges, rows, peaks, method, source)


def _peaks(grid: np.ndarray, amp: np.ndarray, solve) -> list[ResponsePeak]:
    """Every interior local maximum of ``amp`` within a stable run, refined (module docstring)."""
    from ..core.search import curve_peaks

    seen: dict[float, SteadyResponse] = {}   # the peak's response is solved once, by the search

    def at(w: float) -> SteadyResponse:
        if w not in seen:
            seen[w] = solve(w)
        return seen[w]

    def f(w):
        return at(w).amplitude

    def slope(w):
        h = _DIFF_STEP * w
        return (f(w + h) - f(w - h)) / (2 * h)

    out = []
    for p in curve_peaks(grid, amp, f, slope=slope, xrtol=_XTOL):
        peak = at(p.speed)
        out.append(ResponsePeak(p.speed, p.amplitude, peak.phase("x"), p.half_power, p.amplification_factor,
                                p.method, peak))
    return out


def _pair(critical: list[float], peaks: list[ResponsePeak], stable, solve) -> list[CriticalResponse]:
    """Each shaft-critical speed with the nearest of the peaks whose nearest shaft-critical speed it is."""
    got: dict[int, ResponsePeak] = {}
    for p in peaks:
        if critical:
            i = int(np.argmin([abs(p.speed - w) for w in critical]))
            if i not in got or abs(p.speed - critical[i]) < abs(got[i].speed - critical[i]):
                got[i] = p
    resp = [solve(w) if stable(w) else None for w in critical]
    amps = [None if r is None else r.amplitude for r in resp]
    top = max((a for a in amps if a is not None), default=None)
    return [CriticalResponse(w, r is None, a, got.get(i), None if a is None or not top else a / top, r)
            for i, (w, r, a) in enumerate(zip(critical, resp, amps))]
