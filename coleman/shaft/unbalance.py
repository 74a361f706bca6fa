"""Unbalance response of a shaft on bearings by transfer matrices (docs/shafts.md, "Unbalance response").

An unbalance ``U = m e`` [kg m] at a station, at angle ``phi``, turns with the shaft: at speed
``Omega`` it adds the force ``U Omega^2 (cos(Omega t + phi), sin(Omega t + phi))``, in complex amplitudes
``F_x = U Omega^2 e^{i phi}`` and ``F_y = -i U Omega^2 e^{i phi}``.  The steady response
``x = Re(X e^{i Omega t})``, ``y = Re(Y e^{i Omega t})`` is carried by Lund's point and field matrices
(eq. S5 at ``s = i Omega``, the discs' gyroscopic couples at spin ``Omega``) with one more column, the
particular solution, which the unbalance forces feed (eq. S6); the far end's ``M = V = 0`` fixes the four
unknowns of the free start.  The amplitude at a station is the semi-major axis of its orbit.

The peaks of a response curve and their amplification factors are those of API 684: the amplification
factor ``AF = N_c / (N_2 - N_1)``, ``N_1, N_2`` the speeds where the response is ``1/sqrt(2)`` of the peak
(found by Brent's method), and the separation margin of each peak from an operating speed range.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core.search import CurvePeak, curve_peaks
from ..errors import ParameterError, check_real
from ..rotor.speed import speed_point
from .lund import _FORCES, _MOTION, _pin, _point_couplings, _setup
from .model import Shaft

__all__ = ["Unbalance", "UnbalanceResponse", "unbalance_response", "response_at", "ResponsePeak", "response_peaks"]


@dataclass(frozen=True)
class Unbalance:
    """An unbalance at a station: ``magnitude`` ``m e`` [kg m] at ``angle`` [rad] (from the x axis, with the spin).

    Parameters
    ----------
    station : int
    magnitude : float
        [kg m], > 0.
    angle : float
        [rad].
    """

    station: int
    magnitude: float
    angle: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "magnitude", check_real("magnitude", self.magnitude, positive=True))
        object.__setattr__(self, "angle", check_real("angle", self.angle, signed=True))


def response_at(shaft: Shaft, unbalances, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """Complex amplitudes ``X, Y`` [m] at every station at the spin speed ``speed`` [rad/s] (eq. S6).

    Parameters
    ----------
    shaft : Shaft
        Elastic bearings and pinned supports (as Lund's method).
    unbalances : sequence of Unbalance
    speed : float
        [rad/s], > 0.

    Returns
    -------
    X, Y : ndarray of complex, shape (N + 1,)
    """
    W = check_real("speed", speed, positive=True)
    s = 1j * W
    ell, ei0, stations, fields = _setup(shaft, W)
    force = np.zeros(shaft.stations, dtype=complex)
    for u in unbalances:
        if not 0 <= u.station < shaft.stations:
            raise ParameterError("unbalance.station", u.station, f"must be a station 0 .. {shaft.stations - 1}")
        force[u.station] += u.magnitude * W * W * np.exp(1j * u.angle)
    G = _point_couplings(ell, ei0, stations, np.array([s]))[:, 0]   # every station's point matrix (eq. S5)
    # four homogeneous columns (unknowns x0, theta_x0, y0, theta_y0; at a pinned station two combinations
    # that meet x = y = 0 there and its two reactions, eq. S10) and the particular one (last)
    A = np.zeros((8, 5), dtype=complex)
    A[_MOTION, :4] = np.eye(4)
    record = []
    for i, (_, _, _, _, pinned) in enumerate(stations):
        A[_FORCES] += G[i] @ A[_MOTION]   # the bearings' dynamic stiffness at the spin (eqs. S11, S12)
        # the unbalance force in balanced units (V l^2 / EI), on the particular column
        A[3, -1] += force[i] * ell**2 / ei0
        A[7, -1] += -1j * force[i] * ell**2 / ei0
        change = None
        if pinned:   # the fixed combinations' coefficients u_f make the particular column meet x = y = 0
            H, _, U, L = _pin(A[:, :4])
            uf = -np.linalg.solve(L, A[[0, 4], 4])
            A = np.column_stack([H, A[:, 4] + (A[:, :4] @ U[:, :2]) @ uf])
            change = (U, uf)
        # orthonormalise the homogeneous columns; remove their part from the particular one
        Q, R = np.linalg.qr(A[:, :-1])
        c = Q.conj().T @ A[:, -1]
        A = np.column_stack([Q, A[:, -1] - Q @ c])
        record.append((A.copy(), R, c, change))
        if i < len(fields):
            A = fields[i] @ A
    ends = [2, 3, 6, 7]
    u = np.linalg.solve(A[ends, :-1], -A[ends, -1])   # far end: M = V = 0
    X, Y = np.zeros(shaft.stations, dtype=complex), np.zeros(shaft.stations, dtype=complex)
    for i in range(shaft.stations - 1, -1, -1):
        Ai, R, c, change = record[i]
        state = Ai[:, :-1] @ u + Ai[:, -1]
        X[i], Y[i] = state[0] * ell, state[4] * ell
        # back to the unknowns before this station's orthonormalisation: A_old u_old + p_old = Q u + p_new
        # with A_old = Q R and p_new = p_old - Q c, so u = R u_old + c; at a pinned station the unknowns before
        # the change are U [u_f, first two], its two reactions (the last two) dropped
        u = np.linalg.solve(R, u - c)
        if change is not None:
            U, uf = change
            u = U @ np.concatenate([uf, u[:2]])
    return X, Y


def _major(X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """Semi-major axis of the orbit ``(Re(X e^{it}), Re(Y e^{it}))``."""
    fwd, bwd = np.abs(X + 1j * Y) / 2, np.abs(X - 1j * Y) / 2   # forward and backward circular parts
    return fwd + bwd


@dataclass(frozen=True)
class UnbalanceResponse:
    """Unbalance response against speed.

    Attributes
    ----------
    speeds : ndarray (S,)
        [rad/s].
    x, y : ndarray of complex (S, N + 1)
        Complex amplitudes [m] at every station.
    unbalances : tuple of Unbalance
    """

    speeds: np.ndarray
    x: np.ndarray
    y: np.ndarray
    unbalances: tuple

    def amplitude(self, station: int) -> np.ndarray:
        """Orbit semi-major axis [m] at ``station`` against speed."""
        return _major(self.x[:, station], self.y[:, station])

    def phase(self, station: int, direction: str = "x") -> np.ndarray:
        """Phase lag [deg] of the ``direction`` motion behind the unbalance force at ``station``, in ``[0, 360)``."""
        z = self.x[:, station] if direction == "x" else self.y[:, station] * 1j
        lag = -np.degrees(np.angle(z))
        return np.mod(lag, 360.0)

    def plot(self, station: int, axes=None, peaks=()):
        """Bode plot (amplitude and phase lag against speed) and polar plot of the response at ``station``.

        Parameters
        ----------
        station : int
        axes : three matplotlib Axes, optional
            Amplitude, phase and a polar Axes (:func:`coleman.plotting.shaft.plot_unbalance`).
        peaks : sequence of ResponsePeak
            Marked on every panel.

        Returns
        -------
        tuple of Axes
        """
        from ..plotting.shaft import plot_unbalance

        return plot_unbalance(self, station, axes, peaks)

    def to_dict(self, station: int) -> dict:
        """JSON form at ``station``: speed points, amplitude [m], phase [deg]."""
        return {"station": station, "speeds": [speed_point(float(w)) for w in self.speeds],
                "amplitude_m": self.amplitude(station).tolist(), "phase_deg": self.phase(station).tolist()}


def unbalance_response(shaft: Shaft, unbalances, speeds) -> UnbalanceResponse:
    """:func:`response_at` at each of ``speeds`` [rad/s].

    Parameters
    ----------
    shaft : Shaft
    unbalances : sequence of Unbalance
        At least one.
    speeds : array_like
        Speeds > 0 [rad/s], at most 20000.

    Returns
    -------
    UnbalanceResponse
    """
    unbalances = tuple(unbalances)
    if not unbalances or not all(isinstance(u, Unbalance) for u in unbalances):
        raise ParameterError("unbalances", unbalances, "must be a non-empty sequence of Unbalance")
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if speeds.size == 0 or speeds.size > 20000 or not np.all(np.isfinite(speeds)) or np.any(speeds <= 0):
        raise ParameterError("speeds", speeds.size, "must be 1 .. 20000 finite speeds > 0 [rad/s]")
    rows = [response_at(shaft, unbalances, float(w)) for w in speeds]
    return UnbalanceResponse(speeds, np.array([r[0] for r in rows]), np.array([r[1] for r in rows]), unbalances)



@dataclass(frozen=True)
class ResponsePeak(CurvePeak):
    """A peak of the unbalance response at one station, in the form API 684 uses.

    The peak of :func:`coleman.core.search.curve_peaks` (whose fields it has) with API 684's margin.

    Attributes
    ----------
    speed : float
        ``N_c`` [rad/s], the peak's speed (maximum of the exact response, by Brent's method).
    amplitude : float
        The orbit's semi-major axis there [m].
    half_power : (float, float) or None
        ``N_1 < N_c < N_2`` [rad/s] where the amplitude is ``1/sqrt(2)`` of the peak (``None`` where the
        response does not fall that far inside the speed range).
    amplification_factor : float or None
        ``N_c / (N_2 - N_1)``.
    method : str
        ``"bounded maximum"`` (how :func:`~coleman.core.search.curve_peaks` found it).
    """

    def required_margin(self, above: bool) -> float | None:
        """API 684's separation margin [fraction of the speed]: ``None`` without an amplification factor,
        0 for ``AF < 2.5``, else
        ``0.17 (1 - 1 / (AF - 1.5))`` below the operating range and ``0.10 + 0.17 (1 - 1 / (AF - 1.5))`` above.

        Parameters
        ----------
        above : bool
            The peak lies above the operating range.
        """
        af = self.amplification_factor
        if af is None:
            return None
        if af < 2.5:
            return 0.0
        return (0.10 if above else 0.0) + 0.17 * (1.0 - 1.0 / (af - 1.5))

    def to_dict(self) -> dict:
        """JSON form: speed points, amplitude [m] and the amplification factor."""
        hp = None if self.half_power is None else [speed_point(w) for w in self.half_power]
        return {"speed": speed_point(self.speed), "amplitude_m": self.amplitude, "half_power": hp,
                "amplification_factor": self.amplification_factor}


_DISTINCT = 1e-6  # critical speeds closer than this (relative) to each other or to the grid are one speed


def _peak_grid(shaft: Shaft, speeds: np.ndarray) -> np.ndarray:
    """``speeds`` with the undamped critical speeds inside them (Prohl, :func:`coleman.shaft.prohl.critical_speeds`:
    both planes, forward and backward whirl) and the midpoint of every interval next to one of those.

    A lightly damped peak is narrower than any grid, and the x and y resonances of anisotropic bearings can
    lie closer together than its spacing, so that the grid would show one peak or none; each lies near a
    critical speed, and a midpoint between two neighbouring critical speeds separates their peaks.  (A shaft
    whose roots Prohl's count cannot take, free with gyroscopic discs, keeps the grid alone.)
    """
    from .prohl import critical_speeds

    lo, hi = float(speeds[0]), float(speeds[-1])
    crit: list[float] = []
    for plane in ("x",) if shaft.isotropic else ("x", "y"):   # isotropic: the planes are the same
        for whirl in ("forward", "backward"):
            try:
                crit.extend(critical_speeds(shaft, hi, omega_min=lo, plane=plane, whirl=whirl).speeds)
            except ParameterError:
                pass
    # one speed for critical speeds that coincide (forward and backward whirl without gyroscopic couples)
    # or fall on the grid: two speeds a rounding apart could make a false peak of the rounding
    kept: list[float] = []
    for w in sorted(w for w in crit if lo < w < hi):
        near_grid = np.min(np.abs(speeds - w)) <= _DISTINCT * w
        if not near_grid and (not kept or w - kept[-1] > _DISTINCT * w):
            kept.append(w)
    if not kept:
        return speeds
    crit = np.array(kept)
    grid = np.union1d(speeds, crit)
    near = np.isin(grid[:-1], crit) | np.isin(grid[1:], crit)
    return np.union1d(grid, 0.5 * (grid[:-1] + grid[1:])[near])


def response_peaks(shaft: Shaft, unbalances, speeds, station: int) -> list[ResponsePeak]:
    """Every peak of the amplitude at ``station`` over the grid ``speeds``, refined on the exact response.

    The grid is first completed near the undamped critical speeds (:func:`_peak_grid`), so that a peak
    narrower than its spacing is bracketed too.  A grid point higher than both neighbours brackets a peak;
    its speed is the maximum found by Brent's method (``scipy.optimize.minimize_scalar``, bounded) and the
    half-power speeds the roots of ``amplitude - peak / sqrt(2)`` on either side (``brentq``), bracketed by
    the grid (:func:`coleman.core.search.curve_peaks`).

    Parameters
    ----------
    shaft : Shaft
    unbalances : sequence of Unbalance
    speeds : array_like
        Increasing speeds [rad/s], at least 3.
    station : int

    Returns
    -------
    list of ResponsePeak
    """
    speeds = np.asarray(speeds, dtype=float)
    if speeds.size < 3 or np.any(np.diff(speeds) <= 0):
        raise ParameterError("speeds", speeds.size, "must be at least 3 increasing speeds")
    if not 0 <= station < shaft.stations:
        raise ParameterError("station", station, f"must be a station 0 .. {shaft.stations - 1}")
    amp = lambda w: float(_major(*(v[station:station + 1] for v in response_at(shaft, unbalances, w)))[0])  # noqa: E731
    grid = _peak_grid(shaft, speeds)
    found = curve_peaks(grid, [amp(w) for w in grid], amp, maximum_xrtol=1e-10)
    return [ResponsePeak(p.speed, p.amplitude, p.half_power, p.amplification_factor, p.method) for p in found]
