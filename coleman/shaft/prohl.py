"""Undamped critical speeds by Prohl's transfer-matrix method (docs/shafts.md, "Prohl's method").

The state of a plane at a station is ``s = [y, theta, M, V]`` (deflection,
slope, bending moment ``E I y''``, shear ``d M / dz``).  A massless section
carries it by the field matrix (eq. S1), a station by the point matrix of its
lumped mass ``m``, effective diametral inertia ``J`` and bearing stiffness
``k`` (eq. S2): ``V`` jumps by ``(m omega^2 - k) y`` and ``M`` by
``-J omega^2 theta``.  Starting from a free end (``M = V = 0``, unknowns ``y_0,
theta_0``), a pinned station trades the condition ``y = 0`` for its unknown
reaction, and the far end's ``M = V = 0`` gives the 2 x 2 residual determinant
``D(omega)``, zero at each natural frequency.

The state is carried in balanced units and the two columns are orthonormalised
at every station (the discarded triangular factors are positive), so ``D``
keeps its sign, never overflows and does not lose its digits to two columns
turning parallel; its roots are bracketed with the exact count of
natural frequencies below a trial frequency (:func:`coleman.shaft.lumped.count_below`)
and found by Brent's method, so every root in the range is found and none is
read off a grid.  Critical speeds are the synchronous whirls, forward and backward
(gyroscopic stiffening and softening of the discs, eq. S4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..errors import ParameterError
from ..rotor.speed import speed_point
from .field import balanced_fields, carry
from .lumped import WHIRLS, count_below, plane_matrices
from .model import Shaft

__all__ = ["CriticalSpeeds", "critical_speeds", "residual", "mode_shape"]

_XTOL = 1e-13
_MAX_DEPTH = 80


def _stations(shaft: Shaft, plane: str, whirl: str, ratio: float):
    """Per station: lumped mass, effective diametral inertia, bearing stiffness, pinned, pedestal
    ``(m_p, k_p)`` or ``None``."""
    ip, idm = shaft.station_inertias()
    m = shaft.station_masses()
    sign = WHIRLS[whirl]
    out = []
    for i in range(shaft.stations):
        b = shaft.bearing_at(i)
        k = 0.0 if b is None or b.rigid else (b.kxx if plane == "x" else b.kyy)
        ped = None if b is None or not b.has_pedestal else \
            (b.pedestal_mass, b.pedestal_kxx if plane == "x" else b.pedestal_kyy)
        out.append((m[i], idm[i] + sign * ratio * ip[i], k, b is not None and b.rigid, ped))
    return out


@lru_cache(maxsize=32)
def _setup(shaft: Shaft, plane: str, whirl: str, ratio: float):
    """Balancing length and stiffness, the sections' field data and the stations' point data."""
    ell = sum(s.length for s in shaft.sections) / len(shaft.sections)
    ei0 = max(s.bending_stiffness for s in shaft.sections)
    return ell, ei0, balanced_fields(shaft.sections, ell, ei0), _stations(shaft, plane, whirl, ratio)


def _sweep(shaft: Shaft, omega: float, plane: str, whirl: str, ratio: float, keep: bool = False):
    """Carry the two unknown columns from station 0 to station N; with ``keep`` also the per-station record.

    The state is carried in balanced units (``y / l``, ``theta``, ``M l / EI``, ``V l^2 / EI`` with
    ``l`` the mean section length and ``EI`` the largest bending stiffness) and the two columns are
    orthonormalised at every station (Gram-Schmidt, positive triangular factor), so that they never
    become parallel and the residual keeps the sign of the true determinant.  Plain floats: a station
    costs a few dozen operations.
    """
    w2 = omega * omega
    ell, ei0, fields, stations = _setup(shaft, plane, whirl, ratio)
    a, b = [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]   # the two columns [y, theta, M, V]
    record = []
    poles = 1.0
    for i, (m, J, k, pinned, ped) in enumerate(stations):
        if ped is not None:   # eq. S12 in one plane: k (k_p - m_p w^2) / (k + k_p - m_p w^2), its pole factored out
            mp, kp = ped
            den = k + kp - mp * w2
            poles *= den / (k + kp + 1.0)
            k = k * (kp - mp * w2) / den if den != 0.0 else 1e300
        pv, pm = (m * w2 - k) * ell**3 / ei0, J * w2 * ell / ei0
        for c in (a, b):
            c[3] += pv * c[0]
            c[2] -= pm * c[1]
        n0, n1 = 1.0, 0.0
        if pinned:  # y = 0: u = N c, and the reaction R is the new second unknown
            n0, n1 = (b[0], -a[0]) if (a[0] or b[0]) else (1.0, 0.0)
            a = [n0 * x + n1 * y for x, y in zip(a, b)]
            a[0] = 0.0
            b = [0.0, 0.0, 0.0, 1.0]
        r11 = math.sqrt(sum(x * x for x in a)) or 1.0
        a = [x / r11 for x in a]
        r12 = sum(x * y for x, y in zip(a, b))
        b = [y - r12 * x for x, y in zip(a, b)]
        r22 = math.sqrt(sum(x * x for x in b)) or 1.0
        b = [x / r22 for x in b]
        if keep:   # u_previous = T R^-1 u_new, with T = [[n0, 0], [n1, 0]] at a pinned station
            Rinv = np.array([[1 / r11, -r12 / (r11 * r22)], [0.0, 1 / r22]])
            T = np.array([[n0, 0.0], [n1, 0.0]]) if pinned else np.eye(2)
            record.append((np.column_stack([a, b]), T @ Rinv))
        if i < len(fields):
            for c in (a, b):
                c[0], c[1], c[2] = carry(*c, *fields[i])
    return np.column_stack([a, b]), record, ell, poles


def residual(shaft: Shaft, omega: float, plane: str = "x", whirl: str = "forward", ratio: float = 1.0) -> float:
    """``D(omega)``: the far end's ``M = V = 0`` determinant (eqs. S1-S3), divided by a positive factor;
    times each pedestal's ``k + k_p - m_p omega^2`` (eq. S12), so that it has no poles.

    Parameters
    ----------
    shaft : Shaft
    omega : float
        Whirl frequency [rad/s].
    plane, whirl, ratio
        As :func:`coleman.shaft.lumped.plane_matrices`.
    """
    A, _, _, poles = _sweep(shaft, omega, plane, whirl, ratio)
    return float(A[2, 0] * A[3, 1] - A[2, 1] * A[3, 0]) * poles


def mode_shape(shaft: Shaft, omega: float, plane: str = "x", whirl: str = "forward", ratio: float = 1.0):
    """Deflection and slope at every station for the natural frequency ``omega``, largest deflection 1.

    Parameters
    ----------
    shaft : Shaft
    omega : float
        A root of :func:`residual` [rad/s].
    plane, whirl, ratio
        As :func:`residual`.

    Returns
    -------
    y, theta : ndarray (N + 1,)
    """
    A, record, ell, _ = _sweep(shaft, omega, plane, whirl, ratio, keep=True)
    B = A[2:4]
    u = np.array([B[0, 1], -B[0, 0]]) if np.abs(B[0]).sum() >= np.abs(B[1]).sum() else np.array([B[1, 1], -B[1, 0]])
    y, th = np.zeros(shaft.stations), np.zeros(shaft.stations)
    for i in range(shaft.stations - 1, -1, -1):
        Ai, T = record[i]
        y[i], th[i] = Ai[0] @ u * ell, Ai[1] @ u
        u = T @ u
    big = y[np.argmax(np.abs(y))]
    if big == 0:
        big = th[np.argmax(np.abs(th))]
    return y / big, th / big


@dataclass(frozen=True)
class CriticalSpeeds:
    """Critical speeds (synchronous whirl) of a shaft in one plane and whirl direction.

    Attributes
    ----------
    speeds : ndarray
        [rad/s], ascending.
    plane, whirl : str
    omega_range : (float, float)
        The searched range [rad/s].
    mode_shapes : ndarray (k, N + 1)
        Deflection at every station, largest 1.
    positions : ndarray (N + 1,)
        Station positions [m].
    method : str
    """

    speeds: np.ndarray
    plane: str
    whirl: str
    omega_range: tuple[float, float]
    mode_shapes: np.ndarray
    positions: np.ndarray
    method: str = "Prohl transfer matrices; roots bracketed by Sylvester's inertia count and found by Brent's method"

    def plot(self, ax=None):
        """Mode shapes (deflection against axial position), one line per critical speed.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            New figure if omitted.

        Returns
        -------
        list of Line2D
        """
        from ..plotting.shaft import plot_mode_shapes

        return plot_mode_shapes(self, ax)

    def to_dict(self) -> dict:
        """JSON form: speed points (rad/s, Hz, rpm), the mode shapes and the method."""
        return {"plane": self.plane, "whirl": self.whirl, "method": self.method,
                "speed_range": [speed_point(w) for w in self.omega_range],
                "critical_speeds": [{"speed": speed_point(float(w)), "mode_shape": [float(v) for v in shape]}
                                    for w, shape in zip(self.speeds, self.mode_shapes)],
                "positions_m": [float(p) for p in self.positions]}


def _banded(shaft: Shaft, plane: str, whirl: str):
    """``K``, ``M`` of :func:`~coleman.shaft.lumped.plane_matrices` with each pedestal's dof moved next to its
    station's (Sylvester's inertia does not change under the permutation; the band stays narrow)."""
    K, M, keep = plane_matrices(shaft, plane, whirl)
    n2 = 2 * shaft.stations
    where = {}
    p = n2
    for b in shaft.bearings:
        if b.has_pedestal:
            where[p] = 2 * b.station + 1.5
            p += 1
    order = np.argsort([where.get(d, d) for d in keep], kind="stable")
    return K[np.ix_(order, order)], M[np.ix_(order, order)]


def _count(shaft: Shaft, plane: str, whirl: str, omega: float) -> int:
    K, M = _banded(shaft, plane, whirl)
    return count_below(K, M, omega)


def _brent(f, a: float, b: float) -> float:
    from scipy.optimize import brentq

    return float(brentq(f, a, b, xtol=_XTOL, rtol=4 * np.finfo(float).eps, maxiter=200))


def critical_speeds(shaft: Shaft, omega_max: float, *, omega_min: float = 0.0, plane: str = "x",
                    whirl: str = "forward") -> CriticalSpeeds:
    """Every critical speed in ``(omega_min, omega_max)`` by Prohl's method (module docstring).

    Parameters
    ----------
    shaft : Shaft
    omega_max : float
        Highest speed [rad/s], > ``omega_min``.
    omega_min : float
        Lowest speed [rad/s], >= 0.
    plane : {"x", "y"}
        Bearing stiffness ``kxx`` or ``kyy`` (the same on an isotropic shaft).
    whirl : {"forward", "backward"}
        Synchronous forward or backward whirl (eq. S4).

    With bearing coefficients tabulated against speed, a critical speed is a speed ``Omega`` at which a
    natural frequency of the shaft with its bearings at ``Omega`` equals ``Omega`` (eq. S13): the roots of
    ``D(Omega; k(Omega))``, bracketed where the count of the frozen shaft's natural frequencies below
    ``Omega`` changes and found by Brent's method.  A natural frequency that crosses ``Omega`` twice between
    two bisection points that the count cannot tell apart (it rises and falls back) would be missed; bearing
    stiffness that varies slowly with speed gives one crossing per mode.

    Returns
    -------
    CriticalSpeeds

    Raises
    ------
    ParameterError
        For a bad range, or a shaft whose roots cannot be counted (no support and discs whose polar
        inertia exceeds the diametral one in forward whirl).
    """
    for name, v in (("omega_min", omega_min), ("omega_max", omega_max)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ParameterError(name, v, "must be a finite speed >= 0 [rad/s]")
    if omega_max <= omega_min:
        raise ParameterError("omega_max", omega_max, f"must be > omega_min = {omega_min:g} rad/s")
    # K is positive definite when two stations are held (the sections join them elastically)
    frozen = shaft.at(omega_max)
    K, M = _banded(frozen, plane, whirl)
    held = {b.station for b in frozen.bearings if b.rigid or (b.kxx if plane == "x" else b.kyy) > 0}
    if len(held) < 2 and np.any(np.diag(M) < 0):
        raise ParameterError("bearings", shaft.bearings, "a shaft without support needs every disc's effective "
                             "diametral inertia >= 0 (I_d >= I_p in forward whirl) for its roots to be counted")
    if shaft.speed_dependent:
        # eq. S13: the bearings at the speed itself; a root of D(Omega; k(Omega)) is where a natural frequency
        # of the shaft frozen at Omega equals Omega, and the count of those below Omega steps there
        f = lambda w: residual(shaft.at(w), w, plane, whirl)  # noqa: E731
        count = lambda w: _count(shaft.at(w), plane, whirl, w)  # noqa: E731
    else:
        f = lambda w: residual(shaft, w, plane, whirl)  # noqa: E731
        count = lambda w: count_below(K, M, w)  # noqa: E731
    roots: list[float] = []

    def solve(a: float, b: float, na: int, nb: int, depth: int) -> None:
        k = abs(nb - na)
        if k == 0:
            return
        fa, fb = f(a), f(b)
        if k == 1 and fa * fb < 0:
            roots.append(_brent(f, a, b))
            return
        if depth >= _MAX_DEPTH or b - a <= _XTOL * max(1.0, b):
            roots.extend([0.5 * (a + b)] * k)  # a multiple root (k coincident frequencies)
            return
        c = 0.5 * (a + b)
        nc = count(c)
        solve(a, c, na, nc, depth + 1)
        solve(c, b, nc, nb, depth + 1)

    lo = omega_min
    solve(lo, omega_max, count(lo), count(omega_max), 0)
    roots.sort()
    shapes = np.array([mode_shape(shaft.at(w), w, plane, whirl)[0] for w in roots]).reshape(len(roots),
                                                                                          shaft.stations)
    return CriticalSpeeds(np.array(roots), plane, whirl, (float(omega_min), float(omega_max)), shapes,
                          np.array(shaft.positions))
