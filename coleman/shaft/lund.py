"""Damped natural frequencies by Lund's transfer-matrix method with complex frequency (docs/shafts.md, "Lund's method").

At a spin speed ``Omega`` the shaft's motion goes as ``e^{s t}``, ``s = sigma + i omega_d``.  Both lateral
planes are carried together, ``[x, theta_x, M_x, V_x, y, theta_y, M_y, V_y]``: the sections by the field
matrix of Prohl's method (eq. S1) in each plane, the stations by the point matrix of eq. S5 (lumped mass,
bearing stiffness and damping with their cross-coupled terms, the disc's diametral inertia and its
gyroscopic couple ``I_p Omega s``).  From a free end (unknowns ``x_0, theta_x0, y_0, theta_y0``) to the far
free end, ``D(s) = det[M_x, V_x, M_y, V_y] = 0`` at each eigenvalue.

Every root in the search rectangle ``0 < omega_d <= omega_max``, ``|sigma| <= omega_max`` (all modes below
``omega_max`` with a damping ratio below 0.707, and every growing one) is counted by the argument
principle: the winding number of ``D`` around the rectangle.  The columns are carried orthonormalised with
positive triangular factors (again wherever an entry has grown past ``_GROWN``, at pinned stations and at the
far end), which changes the modulus of ``D`` but not its argument, so the count is exact
when the contour is sampled finely enough (each step is refined until ``D`` turns by less than ``pi / 4``).
The rectangle is split until each piece holds one root, which Muller's method then finds on ``D`` itself,
started at the sum of the piece's roots from its contour (Delves and Lyness); a small piece that still holds
several (a cluster: the two planes' modes at low spin) is solved by Muller's method with deflation.  The values
of ``D`` on the contours are kept (:class:`_Contour`): a piece shares three edges with the rectangle it was cut
from.
A pinned support (zero deflection, eq. S10) is met exactly by a change of the unknowns (:func:`_pin`):
two combinations satisfy ``x = y = 0`` there and are carried on, the station's two reactions join them,
and ``D`` stays an entire function with the same zeros.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..rotor.speed import speed_point
from .field import balanced_fields, carry
from .model import Shaft

__all__ = ["DampedModes", "damped_modes", "determinant", "damped_mode_shape", "Campbell", "campbell", "ROUNDING"]

_ARG_STEP = math.pi / 4
#: Relative size of a growth rate that is rounding, not growth (the roots are found to ~1e-13 relative).
ROUNDING = 1e-9
_EDGE_POINTS = 64
_MAX_SPLIT = 40
_GROWN = 4.0  # largest entry of the carried columns (orthonormal: at most 1) before they are orthonormalised again
_CLUSTER = 0.01  # a piece this small (relative to its centre) with several roots: a cluster, deflated
_SPLIT = 0.4871  # where a rectangle is cut (off-centre: no cut through a root on a symmetric grid)


_SETUPS: dict = {}  # (id(shaft), spin) -> (shaft, its _setup): a root search evaluates D thousands of times
_MAX_SETUPS = 64


def _setup(shaft: Shaft, spin: float):
    """Balancing scales, per station (mass, ``I_d``, ``I_p Omega``, the bearing at ``spin`` or ``None``, pinned)
    and the sections' field matrices on ``[x, theta_x, M_x, V_x, y, theta_y, M_y, V_y]``; remembered for the
    last few (frozen) shafts and speeds."""
    key = (id(shaft), float(spin))
    hit = _SETUPS.get(key)
    if hit is not None and hit[0] is shaft:
        return hit[1]
    if len(_SETUPS) >= _MAX_SETUPS:
        _SETUPS.clear()
    out = _SETUPS[key] = (shaft, _fresh_setup(shaft, spin))
    return out[1]


def _fresh_setup(shaft: Shaft, spin: float):
    ell = sum(s.length for s in shaft.sections) / len(shaft.sections)
    ei0 = max(s.bending_stiffness for s in shaft.sections)
    m = shaft.station_masses()
    ip, idm = shaft.station_inertias()
    st = []
    for i in range(shaft.stations):
        b = shaft.bearing_at(i)
        pinned = b is not None and b.rigid
        st.append((m[i], idm[i], ip[i] * spin, None if b is None or pinned else b.at(spin), pinned))
    fields = []  # each section's field matrix (eq. S1) in both planes, from carry's arithmetic
    for L, f, h in balanced_fields(shaft.sections, ell, ei0):
        F = np.eye(4)
        F[:3] = carry(*np.eye(4), L, f, h)
        fields.append(np.kron(np.eye(2), F))
    return ell, ei0, st, fields


_MOTION, _FORCES = [0, 1, 4, 5], [2, 3, 6, 7]  # rows x, theta_x, y, theta_y and M_x, V_x, M_y, V_y


def _point_couplings(ell: float, ei0: float, stations, s: np.ndarray) -> np.ndarray:
    """Every station's point matrix (eq. S5) at every ``s``, balanced: the jumps of ``[M_x, V_x, M_y, V_y]``
    as ``G @ [x, theta_x, y, theta_y]``, shape ``(stations,) + s.shape + (4, 4)`` (the disc's diametral
    inertia and gyroscopic couple in the moments; the mass and the bearing's dynamic stiffness, eq. S12,
    in the shears)."""
    m, Id, gyro = (np.array([st[k] for st in stations], dtype=float).reshape((-1,) + (1,) * s.ndim)
                   for k in range(3))
    fv, fm = ell**3 / ei0, ell / ei0
    s2 = s * s
    G = np.zeros((len(stations),) + s.shape + (4, 4), dtype=complex)
    G[..., 0, 1] = G[..., 2, 3] = fm * Id * s2
    G[..., 0, 3] = fm * gyro * s
    G[..., 2, 1] = -G[..., 0, 3]
    G[..., 1, 0] = G[..., 3, 2] = -fv * m * s2
    for i, (_, _, _, brg, _) in enumerate(stations):
        if brg is not None:
            zxx, zxy, zyx, zyy = brg.dynamic_stiffness(s)
            G[i, ..., 1, 0] -= fv * zxx
            G[i, ..., 1, 2] = -fv * zxy
            G[i, ..., 3, 0] = -fv * zyx
            G[i, ..., 3, 2] -= fv * zyy
    return G


def _pin(A: np.ndarray):
    """A pinned station (``x = y = 0``, eq. S10) on the carried columns ``A`` (``(..., 8, 4)``).

    A unitary change of the four unknowns, ``U`` with ``det U = 1`` (from the QR factorisation of the
    conjugate transpose of the condition rows ``C = [x; y]``), makes ``C U = [L, 0]`` with ``L`` lower
    triangular: the last two new columns meet both conditions whatever their coefficients, the first two
    are fixed by them (zero in a free vibration) and drop out of the far end's determinant, which keeps the
    factor ``det L``.  The station's two reactions (unit jumps of ``V_x``, ``V_y``) take their place, so four
    columns are carried on.

    Returns
    -------
    A_new : ndarray (..., 8, 4)
        ``[A U[:, 2:], e_Vx, e_Vy]``.
    det_L : ndarray of complex
    U : ndarray (..., 4, 4)
    L : ndarray (..., 2, 2)
    """
    C = A[..., [0, 4], :]
    Q, R = np.linalg.qr(np.conj(np.swapaxes(C, -1, -2)), mode="complete")   # C^H = Q R, so C Q = [R^H, 0]
    Q[..., :, 3] *= np.conj(np.linalg.det(Q))[..., None]                   # det Q = 1 (|det Q| = 1)
    L = np.conj(np.swapaxes(R[..., :2, :2], -1, -2))
    AU = A @ Q
    react = np.zeros(A.shape[:-1] + (2,), dtype=A.dtype)
    react[..., 3, 0] = 1.0
    react[..., 7, 1] = 1.0
    return np.concatenate([AU[..., 2:], react], axis=-1), L[..., 0, 0] * L[..., 1, 1], Q, L


def determinant(shaft: Shaft, s, spin: float = 0.0, *, record: list | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``D(s)`` for an array of complex ``s``, as ``(D_scaled, log_scale)``: ``D = D_scaled e^{log_scale}``.

    Parameters
    ----------
    shaft : Shaft
    s : complex or array_like
        Complex frequencies [1/s].
    spin : float
        Spin speed ``Omega`` [rad/s] (gyroscopic couples; bearing coefficients at ``Omega``, eq. S11).
    record : list, optional
        If given, each station appends ``(before, after, pinned)``: the carried columns after its point matrix
        (with a pinned station's two reaction columns appended) and after the station's change of unknowns
        and orthonormalisation (for :func:`damped_mode_shape`).

    Returns
    -------
    D_scaled : ndarray of complex
        ``D`` divided by the positive product of the discarded triangular factors (same argument as ``D``);
        times the pedestals' ``det P(s)`` (eq. S12), so that it has no poles, and the pinned stations'
        ``det L`` (eq. S10).
    log_scale : ndarray of float
        The logarithm of that product (up to a constant of the shaft).
    """
    s = np.atleast_1d(np.asarray(s, dtype=complex))
    ell, ei0, stations, fields = _setup(shaft, spin)
    G = _point_couplings(ell, ei0, stations, s)
    A = np.zeros(s.shape + (8, 4), dtype=complex)
    A[..., _MOTION, :] = np.eye(4)
    log_scale = np.zeros(s.shape)
    poles = np.ones(s.shape, dtype=complex)
    last = len(stations) - 1
    for i, (_, _, _, brg, pinned) in enumerate(stations):
        if brg is not None and brg.has_pedestal:
            poles = poles * brg.pedestal_determinant(s)
        A[..., _FORCES, :] += G[i] @ A[..., _MOTION, :]   # the station's point matrix (eq. S5)
        before = None
        if pinned:
            changed, det_l, _, _ = _pin(A)
            if record is not None:   # the columns before the change of unknowns, and the reactions
                before = np.concatenate([A, changed[..., 2:]], axis=-1)
            A = changed
            poles = poles * det_l
        elif record is not None:
            before = A.copy()
        # modified Gram-Schmidt (column operations: a row of small entries keeps its relative precision,
        # which Householder's reflections would not) with a positive real diagonal, so D keeps its argument:
        # where an entry has grown past _GROWN since the last time, and at the end
        if pinned or i == last or np.max(np.abs(A)) > _GROWN:
            for j in range(4):
                for k in range(j):
                    A[..., :, j] -= np.sum(np.conj(A[..., :, k]) * A[..., :, j], axis=-1)[..., None] * A[..., :, k]
                r = np.sqrt(np.sum(np.abs(A[..., :, j]) ** 2, axis=-1))
                r = np.where(r > 0, r, 1.0)
                A[..., :, j] /= r[..., None]
                log_scale += np.log(r)
        if record is not None:
            record.append((before, A.copy(), pinned))
        if i < len(fields):
            A = fields[i] @ A
    D = np.linalg.det(A[..., _FORCES, :]) * poles
    if record is not None:
        record.append((None, A, False))
    return D, log_scale


def damped_mode_shape(shaft: Shaft, s: complex, spin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """The complex deflections ``X, Y`` at every station of the mode at the eigenvalue ``s`` (a root of
    :func:`determinant`), largest ``|X|, |Y|`` of modulus 1.

    The null vector of the far end's equations (the smallest singular vector) is carried back through the
    stations' recorded columns.  The mode's motion is ``x = Re(X e^{s t})``, ``y = Re(Y e^{s t})``; its
    forward-whirling part at a station is ``|X + i Y| / 2``, its backward part ``|X - i Y| / 2``.

    Parameters
    ----------
    shaft : Shaft
    s : complex
        An eigenvalue at ``spin`` [1/s].
    spin : float
        Spin speed [rad/s].

    Returns
    -------
    X, Y : ndarray of complex (N + 1,)
    """
    record: list = []
    determinant(shaft, np.array([s], dtype=complex), spin, record=record)
    A = record.pop()[1][0]
    ends = A[[2, 3, 6, 7], :]
    u = np.linalg.svd(ends)[2][-1].conj()
    X = np.zeros(shaft.stations, dtype=complex)
    Y = np.zeros(shaft.stations, dtype=complex)
    for i in range(shaft.stations - 1, -1, -1):
        before, after, pinned = record[i]
        u = np.linalg.lstsq(before[0], after[0] @ u, rcond=None)[0]   # the same vector on the columns before
        X[i], Y[i] = before[0][0] @ u, before[0][4] @ u
        if pinned:
            u = u[:-2]
    big = max(np.abs(X).max(), np.abs(Y).max())
    return X / big, Y / big


class _Contour:
    """The values of ``D`` on the contours of one search (:func:`damped_modes`), kept by point: a piece cut from
    a rectangle shares three edges' points with it, and only its cut is new.  Every contour point lies on an
    axis-parallel line, so the points are also kept by line."""

    def __init__(self, shaft, spin: float):
        self.shaft, self.spin = shaft, spin
        self.values: dict[complex, tuple[complex, float]] = {}   # s -> (D_scaled, log_scale)
        self.rows: dict[float, list[complex]] = {}   # Im s -> the points on that horizontal line
        self.cols: dict[float, list[complex]] = {}   # Re s -> the points on that vertical line

    def at(self, path: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``D`` and its scale at ``path``, evaluated (in one call) where not kept."""
        new = np.array([z for z in dict.fromkeys(path.tolist()) if z not in self.values], dtype=complex)
        if new.size:
            D, L = determinant(self.shaft, new, self.spin)
            for z, d, lg in zip(new.tolist(), D.tolist(), L.tolist()):
                self.values[z] = (d, lg)
                self.rows.setdefault(z.imag, []).append(z)
                self.cols.setdefault(z.real, []).append(z)
        DL = [self.values[z] for z in path.tolist()]
        return np.array([d for d, _ in DL], dtype=complex), np.array([lg for _, lg in DL])

    def edge(self, a: complex, b: complex) -> np.ndarray:
        """Points from ``a`` towards ``b`` (an axis-parallel edge, ``b`` left out): the kept ones on it, and a
        uniform sampling where fewer than a quarter of :data:`_EDGE_POINTS` are kept."""
        if a.imag == b.imag:
            lo, hi = sorted((a.real, b.real))
            kept = [z for z in self.rows.get(a.imag, ()) if lo < z.real < hi]
        else:
            lo, hi = sorted((a.imag, b.imag))
            kept = [z for z in self.cols.get(a.real, ()) if lo < z.imag < hi]
        if len(kept) < _EDGE_POINTS // 4:
            t = np.linspace(0.0, 1.0, _EDGE_POINTS + 1)[1:-1]
            kept = kept + (a + (b - a) * t).tolist()
        pts = np.array(sorted(set(kept), key=lambda z: abs(z - a)), dtype=complex)
        return np.concatenate([[a], pts])


def _arg_steps(contour: _Contour, path: np.ndarray) -> tuple[float, complex]:
    """Along the closed polyline ``path``, refining any step where ``D`` turns by over pi/4: the total change
    of ``arg D`` and the moment ``sum s_mid Delta log D`` (``s_mid`` the step's midpoint; the contour
    integral of ``s D'/D``, by the midpoint rule)."""
    D, L = contour.at(path)
    for _ in range(12):
        step = np.angle(D[1:] / D[:-1])
        bad = np.flatnonzero(np.abs(step) > _ARG_STEP)
        if bad.size == 0:
            break
        mid = 0.5 * (path[bad] + path[bad + 1])
        Dm, Lm = contour.at(mid)
        path = np.insert(path, bad + 1, mid)
        D = np.insert(D, bad + 1, Dm)
        L = np.insert(L, bad + 1, Lm)
    step = np.angle(D[1:] / D[:-1])
    dlog = np.log(np.abs(D[1:] / D[:-1])) + np.diff(L) + 1j * step
    return float(np.sum(step)), complex(np.sum(0.5 * (path[1:] + path[:-1]) * dlog))


def _count(contour: _Contour, lo: complex, hi: complex) -> tuple[int, complex]:
    """Zeros of ``D`` inside the rectangle with corners ``lo``, ``hi`` (argument principle), and their sum
    (Delves and Lyness: ``(1 / 2 pi i)`` times the contour integral of ``s D'/D``; a start for Muller's
    method where there is one zero)."""
    corners = [lo, complex(hi.real, lo.imag), hi, complex(lo.real, hi.imag), lo]
    path = np.concatenate([contour.edge(a, b) for a, b in zip(corners[:-1], corners[1:])] + [np.array([lo])])
    turn, moment = _arg_steps(contour, path)
    return int(round(turn / (2 * math.pi))), moment / (2j * math.pi)


def _muller(shaft, spin, z0: complex, scale: float, tol: float = 1e-13, known=()) -> complex | None:
    """Muller's method on ``D`` (with its scale restored) from three points around ``z0``; with ``known``
    roots, on ``D / prod(s - z_k)`` (deflated: a simple known root is not found again, a multiple one is)."""
    def deflated(z, D):
        for k in known:
            D = D / (z - k)
        return D

    def f(z):
        D, L = determinant(shaft, np.array([z]), spin)
        return deflated(z, D[0]), L[0]

    pts = [z0 - 0.01 * scale, z0 + 0.01 * scale, z0 + 0.01j * scale]
    D3, L3 = determinant(shaft, np.array(pts), spin)   # the three starts in one evaluation
    ref = L3[0]
    F = [deflated(p, v) * math.exp(L - ref) for p, v, L in zip(pts, D3, L3)]
    for _ in range(100):
        x0, x1, x2 = pts
        f0, f1, f2 = F
        h1, h2 = x1 - x0, x2 - x1
        d1, d2 = (f1 - f0) / h1, (f2 - f1) / h2
        a = (d2 - d1) / (h2 + h1)
        b = a * h2 + d2
        disc = np.sqrt(b * b - 4 * f2 * a)
        den = b + disc if abs(b + disc) > abs(b - disc) else b - disc
        if den == 0:
            return None
        dx = -2 * f2 / den
        x3 = x2 + dx
        v, L = f(x3)
        pts = [x1, x2, x3]
        F = [f1, f2, v * math.exp(L - ref)]
        if abs(dx) <= tol * max(abs(x3), 1.0):
            return complex(x3)
    return None


@dataclass(frozen=True)
class DampedModes:
    """Damped natural frequencies of a shaft at one spin speed (Lund).

    Attributes
    ----------
    spin : float
        Spin speed [rad/s].
    eigenvalues : ndarray of complex
        ``s = sigma + i omega_d`` [1/s], by ascending ``omega_d``.
    method : str
    """

    spin: float
    eigenvalues: np.ndarray
    method: str = ("Lund's transfer matrices with complex frequency; every root in the search rectangle counted "
                   "by the argument principle and found by Muller's method")

    @property
    def frequencies(self) -> np.ndarray:
        """Damped natural frequencies ``omega_d`` [rad/s]."""
        return self.eigenvalues.imag

    @property
    def log_decrements(self) -> np.ndarray:
        """Logarithmic decrements ``-2 pi sigma / omega_d`` (negative: the mode grows)."""
        return -2 * math.pi * self.eigenvalues.real / self.eigenvalues.imag

    @property
    def growing(self) -> np.ndarray:
        """Modes whose growth rate exceeds the rounding of the roots, ``sigma > 1e-9 |s|`` (bool per mode)."""
        return self.eigenvalues.real > ROUNDING * np.abs(self.eigenvalues)

    @property
    def damping_ratios(self) -> np.ndarray:
        """``-sigma / |s|``."""
        return -self.eigenvalues.real / np.abs(self.eigenvalues)

    def to_dict(self) -> dict:
        """JSON form: the spin as a speed point, each mode's frequency, growth rate and log decrement."""
        return {"spin": speed_point(self.spin), "method": self.method,
                "modes": [{"frequency": speed_point(float(z.imag)), "growth_rate_per_s": float(z.real),
                           "log_decrement": float(-2 * math.pi * z.real / z.imag)} for z in self.eigenvalues]}


def damped_modes(shaft: Shaft, omega_max: float, spin: float = 0.0) -> DampedModes:
    """Every eigenvalue with ``0 < omega_d <= omega_max`` and ``|sigma| <= omega_max`` (module docstring).

    Parameters
    ----------
    shaft : Shaft
        Elastic bearings and pinned supports.
    omega_max : float
        Highest damped frequency sought [rad/s], > 0.
    spin : float
        Spin speed [rad/s], >= 0.

    Returns
    -------
    DampedModes
    """
    for name, v in (("omega_max", omega_max), ("spin", spin)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ParameterError(name, v, "must be a finite speed >= 0 [rad/s]")
    if omega_max <= 0:
        raise ParameterError("omega_max", omega_max, "must be > 0")
    # an asymmetric rectangle split off-centre, so that no edge runs along sigma = 0 (undamped roots)
    lo, hi = complex(-omega_max, 1e-6 * omega_max), complex(0.93 * omega_max, omega_max)
    roots: list[complex] = []
    contour = _Contour(shaft, spin)

    def search(a: complex, b: complex, n: int, total: complex, depth: int) -> None:
        # total: the sum of the n zeros inside (_count's moment; for one zero, a start near it)
        if n <= 0:
            return
        w, h = b.real - a.real, b.imag - a.imag
        if n >= 2 and max(w, h) <= _CLUSTER * abs(0.5 * (a + b)):
            # a cluster (the x and y modes of an isotropic shaft at rest coincide, and stay close at low
            # spin): its n roots by Muller's method, each deflated by those found, all inside or none
            found: list[complex] = []
            for _ in range(n):
                z = _muller(shaft, spin, total / n, 1e-3 * max(w, h), known=found)
                if z is None or not (a.real <= z.real <= b.real and a.imag <= z.imag <= b.imag):
                    break
                found.append(z)
            if len(found) == n:
                roots.extend(found)
                return
        if n == 1 or depth >= _MAX_SPLIT:
            inside = a.real <= total.real / n <= b.real and a.imag <= total.imag / n <= b.imag
            start, scale = (total / n, 1e-3 * max(w, h)) if inside else (0.5 * (a + b), max(w, h))
            z = _muller(shaft, spin, start, scale)
            if z is not None and a.real <= z.real <= b.real and a.imag <= z.imag <= b.imag:
                roots.extend([z] * (n if depth >= _MAX_SPLIT else 1))   # coincident roots: their multiplicity
                return
            if depth >= _MAX_SPLIT:
                roots.extend([0.5 * (a + b)] * n)
                return
        if w >= h:
            m1, m2 = complex(a.real + _SPLIT * w, b.imag), complex(a.real + _SPLIT * w, a.imag)
        else:
            m1, m2 = complex(b.real, a.imag + _SPLIT * h), complex(a.real, a.imag + _SPLIT * h)
        na, sa = _count(contour, a, m1)
        search(a, m1, na, sa, depth + 1)
        search(m2, b, n - na, total - sa, depth + 1)

    search(lo, hi, *_count(contour, lo, hi), 0)
    ev = np.array(sorted(roots, key=lambda z: z.imag), dtype=complex)
    return DampedModes(float(spin), ev)


@dataclass(frozen=True)
class Campbell:
    """Damped natural frequencies and logarithmic decrements against spin speed (Lund at each speed).

    Attributes
    ----------
    modes : tuple of DampedModes
        One per spin speed, ascending.
    omega_max : float
        The frequency range searched [rad/s].
    """

    modes: tuple
    omega_max: float

    @property
    def spins(self) -> np.ndarray:
        """Spin speeds [rad/s]."""
        return np.array([m.spin for m in self.modes])

    def to_dict(self) -> dict:
        """JSON form: the frequency range and every speed's modes (:meth:`DampedModes.to_dict`)."""
        return {"frequency_range": [speed_point(0.0), speed_point(self.omega_max)],
                "speeds": [m.to_dict() for m in self.modes]}

    def plot(self, axes=None, critical=(), threshold=None):
        """Campbell diagram (damped frequencies and the 1x line against speed, rpm and cpm) and log decrements.

        Parameters
        ----------
        axes : pair of matplotlib Axes, optional
        critical : sequence of DampedCriticalSpeed
            Damped critical speeds to mark on the 1x line
            (:func:`coleman.shaft.damped_critical.damped_critical_speeds`).
        threshold : ThresholdSpeed, optional
            The threshold speed to mark (:func:`coleman.shaft.threshold.threshold_speed`).

        Returns
        -------
        pair of Axes
        """
        from ..plotting.shaft import plot_campbell

        return plot_campbell(self, axes, critical, threshold)


def campbell(shaft: Shaft, spins, omega_max: float, *, progress: bool = False) -> Campbell:
    """:func:`damped_modes` at each spin speed (a Campbell diagram).

    Parameters
    ----------
    shaft : Shaft
    spins : array_like
        Spin speeds [rad/s], >= 0.
    omega_max : float
        Highest damped frequency sought [rad/s].
    progress : bool
        Show a tqdm progress bar over the speeds (on stderr).

    Returns
    -------
    Campbell
    """
    spins = np.atleast_1d(np.asarray(spins, dtype=float))
    if spins.size == 0 or spins.size > 400:
        raise ParameterError("spins", spins.size, "must hold 1 .. 400 speeds")
    grid = np.sort(spins)
    if progress:
        from tqdm import tqdm

        grid = tqdm(grid, desc="Lund", unit="speed", leave=False)
    return Campbell(tuple(damped_modes(shaft, omega_max, float(w)) for w in grid), float(omega_max))
