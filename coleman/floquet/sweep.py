"""Floquet growth rates against rotor speed, and unstable ranges by root-finding.

The largest Floquet growth rate ``g(omega) = max_j Re lambda_j`` is a
continuous function of the rotor speed.  A range is unstable where
``g > tol`` with ``tol = GROWTH_TOL * w_r`` (``w_r = sqrt(K_x / M_x)``; the
integrator's own error is about 1e-11 ``w_r``, see
:mod:`coleman.floquet.monodromy`).  Each range end is the root of
``g(omega) - tol`` found by Brent's method to ``xtol = 1e-10 w_r`` between
the two grid speeds that bracket it, and the peak growth inside a range is
the best sample (grid speeds and ends) polished by bounded Brent
maximisation between its neighbours: the searches of
:mod:`coleman.core.search` that the constant-coefficient ranges use too.  As in the
constant-coefficient core, an unstable range narrower than the grid spacing
can be missed: refine the grid (``points``) when a range is suspected.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError
from .airframe_model import ModalBladedRotor
from .exponents import FloquetExponents, floquet_exponents
from .model import BladedRotor
from ..core.search import crossing, polish_maximum, runs

__all__ = ["FloquetRange", "FloquetSweep", "floquet_sweep", "max_growth", "GROWTH_TOL", "MAX_SPEEDS"]

GROWTH_TOL = 1e-9
MAX_SPEEDS = 20_000


@dataclass(frozen=True)
class FloquetRange:
    """One self-excited range ``start < omega < end`` (rad per time unit).

    ``start``/``end`` are ``None`` when the range runs past the swept speeds
    (open at that side); ``max_growth`` is the peak ``Re lambda`` at
    ``omega_at_max``.
    """

    start: float | None
    end: float | None
    max_growth: float
    omega_at_max: float

    def to_dict(self, w_r: float = 1.0) -> dict:
        """The range in the vocabulary of ``coleman stability`` (see :mod:`coleman.io.text`).

        Parameters
        ----------
        w_r : float
            Reference frequency (rad/s for a physical rotor) that the speeds
            are divided by for ``omega``.

        Returns
        -------
        dict
            ``kind`` (``"self-excited"``), ``start`` and ``end`` (speed points,
            ``None`` for an open end), ``max_growth`` per ``w_r``,
            ``max_growth_per_s`` (``Re lambda``, 1/s) and ``worst_mode`` (the
            speed point of the peak).
        """
        from ..core.results import speed_record

        point = lambda w: None if w is None else speed_record(w / w_r, w_r)  # noqa: E731
        return {"kind": "self-excited", "start": point(self.start), "end": point(self.end),
                "max_growth": self.max_growth / w_r, "max_growth_per_s": self.max_growth,
                "worst_mode": point(self.omega_at_max)}


@dataclass(frozen=True)
class FloquetSweep:
    """Floquet exponents over a speed grid, with the unstable ranges.

    Attributes
    ----------
    rotor : BladedRotor
    speeds : ndarray
    exponents : list of FloquetExponents
    unstable_ranges : list of FloquetRange
    tolerance : float
        Growth above which a speed is called unstable.
    """

    rotor: BladedRotor
    speeds: np.ndarray
    exponents: list[FloquetExponents]
    unstable_ranges: list[FloquetRange] = field(default_factory=list)
    tolerance: float = 0.0

    @property
    def max_growth(self) -> np.ndarray:
        """Largest growth rate at each speed."""
        return np.array([e.max_growth for e in self.exponents])

    @property
    def stable(self) -> bool:
        """No unstable range in the swept speeds."""
        return not self.unstable_ranges

    def to_dict(self) -> dict:
        """JSON-ready summary: verdict, ranges, per-speed maximum growth and all modes."""
        return {
            "stable": self.stable,
            "tolerance": self.tolerance,
            "method": sorted({e.method for e in self.exponents}),
            "unstable_ranges": [r.to_dict(self.rotor.reference_frequency) for r in self.unstable_ranges],
            "speeds": self.speeds.tolist(),
            "max_growth": self.max_growth.tolist(),
            "modes": [e.to_dict()["modes"] for e in self.exponents],
        }

    def plot(self, axes=None, *, speed_scale: float = 1.0, growth_scale: float = 1.0,
             speed_label: str = r"rotor speed $\Omega$", frequency_label: str = r"frequency Im $\lambda$",
             growth_label: str = r"growth rate Re $\lambda$"):
        """Frequencies and growth rates of every Floquet exponent against rotor speed.

        Parameters
        ----------
        axes : pair of matplotlib Axes, optional
            Frequency and growth panels (new figure if omitted).
        speed_scale : float
            Multiplies speeds and frequencies (e.g. ``60 / (2 pi)`` for rpm and
            cycles per minute from rad/s).
        growth_scale : float
            Multiplies growth rates (keep 1 for 1/s).
        speed_label, frequency_label, growth_label : str
            Axis labels.

        Unstable ranges are shaded.  Returns the two axes.
        """
        from ..plotting.floquet import floquet_sweep_plot

        return floquet_sweep_plot(self, axes, speed_scale=speed_scale, growth_scale=growth_scale,
                                  speed_label=speed_label, frequency_label=frequency_label, growth_label=growth_label)


def _speeds(speeds) -> np.ndarray:
    try:
        s = np.asarray(speeds, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ParameterError("speeds", speeds, "must be an array of rotor speeds") from None
    if s.size == 0 or s.size > MAX_SPEEDS:
        raise ParameterError("speeds", f"{s.size} values", f"must hold 1 .. {MAX_SPEEDS} speeds")
    if not np.all(np.isfinite(s)) or np.any(s < 0):
        raise ParameterError("speeds", speeds, "must be finite and >= 0")
    return s


def max_growth(rotor: BladedRotor, speeds, method: str = "auto") -> np.ndarray:
    """Largest Floquet growth rate ``max Re lambda`` at each speed (``-Im w`` in Coleman's terms, eq. 25).

    Parameters
    ----------
    rotor : BladedRotor
    speeds : array_like
        Rotor speeds >= 0, at most :data:`MAX_SPEEDS`.
    method : str
        As :func:`coleman.floquet.floquet_exponents`.
    """
    return np.array([floquet_exponents(rotor, float(w), method).max_growth for w in _speeds(speeds)])


def _range(g, s: np.ndarray, i: int, j: int, tol: float, xtol: float) -> FloquetRange:
    """The range of grid speeds ``s[i..j]``: its ends by Brent's method on ``g - tol`` between the grid
    speeds that bracket them (``None``: open), then the peak growth polished around the best sample."""
    start = crossing(lambda w: g(w) - tol, s[i - 1], s[i], xtol=xtol) if i > 0 else None
    stop = crossing(lambda w: g(w) - tol, s[j], s[j + 1], xtol=xtol) if j + 1 < len(s) else None
    xs = np.concatenate([[start] if start is not None else [], s[i:j + 1], [stop] if stop is not None else []])
    best_w, best_g = polish_maximum(g, xs, np.array([g(float(w)) for w in xs]), peaks=1, xatol=10 * xtol)
    return FloquetRange(start, stop, best_g, best_w)


def floquet_sweep(rotor: BladedRotor, speeds, method: str = "auto", *, progress: bool = False) -> FloquetSweep:
    """Floquet exponents at each speed and the unstable ranges (ends by Brent's method).

    Parameters
    ----------
    rotor : BladedRotor or ModalBladedRotor
    speeds : array_like
        Increasing rotor speeds >= 0 (rad per time unit), at most :data:`MAX_SPEEDS`.
    method : str
        As :func:`coleman.floquet.floquet_exponents`.
    progress : bool
        Show a tqdm progress bar over the speeds (on stderr).

    Returns
    -------
    FloquetSweep
    """
    if not isinstance(rotor, (BladedRotor, ModalBladedRotor)):
        raise ParameterError("rotor", rotor, "must be a BladedRotor or a ModalBladedRotor")
    s = _speeds(speeds)
    if s.size > 1 and np.any(np.diff(s) <= 0):
        raise ParameterError("speeds", speeds, "must be strictly increasing")
    if progress:
        from tqdm import tqdm

        grid = tqdm(s, desc="Floquet", unit="speed", leave=False)
    else:
        grid = s
    exps = [floquet_exponents(rotor, float(w), method) for w in grid]
    gs = np.array([e.max_growth for e in exps])
    w_r = rotor.reference_frequency or 1.0   # 0 for a pylon with no stiffness in x
    tol = GROWTH_TOL * w_r
    xtol = 1e-10 * w_r
    cache: dict[float, float] = dict(zip(s.tolist(), gs.tolist()))   # Brent starts at grid speeds

    def g(w: float) -> float:
        if w not in cache:
            cache[w] = floquet_exponents(rotor, float(w), method).max_growth
        return cache[w]

    ranges = [_range(g, s, i, j, tol, xtol) for i, j in runs(gs > tol)]
    return FloquetSweep(rotor, s, exps, ranges, tol)

