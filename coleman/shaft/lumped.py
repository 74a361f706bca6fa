"""The lumped shaft as matrices: stiffness ``K`` and effective mass ``M`` of one plane (docs/shafts.md).

A massless Euler-Bernoulli section's stiffness matrix on ``(y_i, theta_i,
y_j, theta_j)`` is exact (the cubic Hermite one), so this model and Prohl's
transfer matrices (:mod:`coleman.shaft.prohl`) describe the same system: its
eigenvalues are the transfer-matrix roots, and Sylvester's law of inertia
counts them below any trial frequency (the Wittrick-Williams idea), so that no
root is missed between grid points.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from ..errors import ParameterError
from .field import section_stiffness
from .model import Shaft

__all__ = ["PLANES", "WHIRLS", "plane_matrices", "count_below", "dense_frequencies", "coupled_matrices",
           "dense_eigenvalues"]

PLANES = ("x", "y")
#: Synchronous whirl direction and the sign of the polar inertia in the effective diametral inertia.
WHIRLS = {"forward": -1.0, "backward": 1.0}


def _check(plane: str, whirl: str) -> None:
    if plane not in PLANES:
        raise ParameterError("plane", plane, f"must be one of {', '.join(PLANES)}")
    if whirl not in WHIRLS:
        raise ParameterError("whirl", whirl, f"must be one of {', '.join(WHIRLS)}")


def plane_matrices(shaft: Shaft, plane: str = "x", whirl: str = "forward", ratio: float = 1.0):
    """``K`` and ``M`` of one plane, on ``(y_0, theta_0, y_1, ...)`` with pinned deflections removed, then one
    deflection per pedestal (in the order of ``shaft.bearings``).

    Parameters
    ----------
    shaft : Shaft
        Constant bearing coefficients (a tabulated shaft: :meth:`~coleman.shaft.model.Shaft.at` a speed first).
    plane : {"x", "y"}
        Which direct bearing stiffness (``kxx`` or ``kyy``) acts.
    whirl : {"forward", "backward"}
        The disc's effective diametral inertia is ``I_d - I_p ratio`` (forward) or
        ``I_d + I_p ratio`` (backward) (docs/shafts.md, eq. S4).
    ratio : float
        Spin over whirl speed (1 for critical speeds, synchronous whirl).

    Returns
    -------
    K, M : ndarray
        Symmetric; ``M`` is diagonal (station masses and effective inertias).
    keep : ndarray of int
        The kept degrees of freedom of the full ``2 (N + 1) + pedestals`` list.
    """
    _check(plane, whirl)
    if shaft.speed_dependent:
        raise ParameterError("shaft", shaft.name, "has bearing coefficients tabulated against speed: evaluate it "
                             "at a spin speed first (Shaft.at)")
    n = shaft.stations
    peds = [b for b in shaft.bearings if b.has_pedestal]
    K = np.zeros((2 * n + len(peds), 2 * n + len(peds)))
    for i, s in enumerate(shaft.sections):
        K[2 * i:2 * i + 4, 2 * i:2 * i + 4] += section_stiffness(s)
    pinned = []
    m = np.zeros(2 * n + len(peds))
    p = 2 * n
    for b in shaft.bearings:
        u = 2 * b.station
        if b.rigid:
            pinned.append(u)
            continue
        kb = b.kxx if plane == "x" else b.kyy
        K[u, u] += kb
        if b.has_pedestal:   # eq. S12: the bearing joins the station to the pedestal, the pedestal to the ground
            K[u, p] -= kb
            K[p, u] -= kb
            K[p, p] += kb + (b.pedestal_kxx if plane == "x" else b.pedestal_kyy)
            m[p] = b.pedestal_mass
            p += 1
    ip, idm = shaft.station_inertias()
    sign = WHIRLS[whirl]
    m[0:2 * n:2] = shaft.station_masses()
    m[1:2 * n:2] = np.asarray(idm) + sign * ratio * np.asarray(ip)
    keep = np.array([d for d in range(m.size) if d not in pinned])
    return K[np.ix_(keep, keep)], np.diag(m[keep]), keep


def count_below(K: np.ndarray, M: np.ndarray, omega: float) -> int:
    """Number of natural frequencies below ``omega`` (Sylvester's inertia of ``K - omega^2 M``).

    The inertia is read off the banded ``L D L^T`` factorisation (no pivoting; the matrix of a
    shaft has bandwidth 3, so the cost grows linearly with the stations), the Sturm count of the
    Wittrick-Williams algorithm.  Exact for a positive definite ``K`` (a supported shaft) with any
    symmetric ``M``, and for a positive semidefinite ``K`` with ``M >= 0`` (rigid-body modes count as
    frequencies 0).  A pivot that vanishes exactly (a frequency at ``omega`` itself) is not counted.

    Parameters
    ----------
    K, M : ndarray
        From :func:`plane_matrices`.
    omega : float
        Trial frequency [rad/s], >= 0.
    """
    A = K - omega * omega * M
    n = A.shape[0]
    p = _bandwidth(A)
    band = [np.diagonal(A, -k).tolist() for k in range(p + 1)]   # band[k][j] = A[j + k, j]
    scale = max(map(abs, band[0])) or 1.0
    lb = [[0.0] * (n - k) for k in range(p + 1)]                 # lb[k][j] = L[j + k, j]
    d = [0.0] * n
    negative = 0
    for j in range(n):
        dj = band[0][j] - sum(lb[j - k][k] ** 2 * d[k] for k in range(max(0, j - p), j))
        if dj == 0.0:
            dj = 1e-300 * scale
        d[j] = dj
        negative += dj < 0.0
        for i in range(j + 1, min(n, j + p + 1)):
            lb[i - j][j] = (band[i - j][j] - sum(lb[i - k][k] * lb[j - k][k] * d[k]
                                                 for k in range(max(0, i - p), j))) / dj
    return int(negative)


def _bandwidth(A: np.ndarray) -> int:
    rows, cols = np.nonzero(A)
    return int(np.max(np.abs(rows - cols))) if rows.size else 0


def dense_frequencies(K: np.ndarray, M: np.ndarray) -> np.ndarray:
    """Every positive natural frequency of ``K q = omega^2 M q`` [rad/s], ascending, by a dense eigensolver.

    The same lumped model as Prohl's transfer matrices: the independent check in the tests and the
    peer in ``benchmarks/bench_shaft.py``.

    Parameters
    ----------
    K, M : ndarray
        From :func:`plane_matrices`.
    """
    lam = sla.eigvals(K, M)
    lam = lam[np.isfinite(lam)]
    lam = lam.real[(np.abs(lam.imag) <= 1e-9 * np.abs(lam)) & (lam.real > 0)]
    return np.sort(np.sqrt(lam))


def coupled_matrices(shaft: Shaft, spin: float = 0.0):
    """``M``, ``C + Omega G``, ``K`` of both planes on ``(x_0, theta_x0, y_0, theta_y0, x_1, ...)`` (eq. S5).

    Bearings add their direct and cross-coupled stiffness and damping on the deflections, with their
    coefficients at ``spin`` (eq. S11); a pedestal adds two dofs ``(x_p, y_p)`` after the stations' (in the
    order of ``shaft.bearings``), its bearing acting on the relative motion (eq. S12); a disc's
    gyroscopic couple ``I_p Omega`` couples the two slopes (``+I_p Omega`` in the ``theta_x`` row on
    ``theta_y'``, ``-I_p Omega`` in the ``theta_y`` row on ``theta_x'``).  Pinned supports are not allowed
    here (their deflections are no degrees of freedom; :func:`dense_eigenvalues` removes them).

    Parameters
    ----------
    shaft : Shaft
    spin : float
        Spin speed ``Omega`` [rad/s].
    """
    for b in shaft.bearings:
        if b.rigid:
            raise ParameterError("bearings", b, "pinned supports are not in the coupled (damped) model")
    M, C, K, _ = _coupled(shaft, spin)
    return M, C, K


def _coupled(shaft: Shaft, spin: float):
    """:func:`coupled_matrices` with the pinned stations' deflection dofs listed (last), not refused."""
    Kx, Mx, _ = plane_matrices(Shaft(shaft.sections, shaft.discs, ()), "x", ratio=0.0)   # J = I_d
    n = shaft.stations
    peds = [b for b in shaft.bearings if b.has_pedestal]
    N = 4 * n + 2 * len(peds)
    M, C, K = np.zeros((N, N)), np.zeros((N, N)), np.zeros((N, N))
    xi, yi = np.arange(n) * 4, np.arange(n) * 4 + 2
    px = np.ravel(np.column_stack([xi, xi + 1]))
    py = np.ravel(np.column_stack([yi, yi + 1]))
    for p in (px, py):
        K[np.ix_(p, p)] = Kx
        M[np.ix_(p, p)] = Mx
    ip, _ = shaft.station_inertias()
    for i in range(n):
        C[4 * i + 1, 4 * i + 3] += ip[i] * spin
        C[4 * i + 3, 4 * i + 1] -= ip[i] * spin
    pinned = []
    q = 4 * n
    for b in shaft.bearings:
        x, y = 4 * b.station, 4 * b.station + 2
        if b.rigid:
            pinned += [x, y]
            continue
        b = b.at(spin)
        kb, cb = np.array([[b.kxx, b.kxy], [b.kyx, b.kyy]]), np.array([[b.cxx, b.cxy], [b.cyx, b.cyy]])
        u = [x, y]
        K[np.ix_(u, u)] += kb
        C[np.ix_(u, u)] += cb
        if b.has_pedestal:
            v = [q, q + 1]
            q += 2
            for X, B in ((K, kb), (C, cb)):
                X[np.ix_(u, v)] -= B
                X[np.ix_(v, u)] -= B
                X[np.ix_(v, v)] += B
            K[np.ix_(v, v)] += np.diag([b.pedestal_kxx, b.pedestal_kyy])
            C[np.ix_(v, v)] += np.diag([b.pedestal_cxx, b.pedestal_cyy])
            M[np.ix_(v, v)] += b.pedestal_mass * np.eye(2)
    return M, C, K, pinned


def dense_eigenvalues(shaft: Shaft, spin: float = 0.0) -> np.ndarray:
    """Every finite eigenvalue ``s`` of ``M s^2 + (C + Omega G) s + K`` by a dense solver (the check of Lund's method).

    Rows without inertia (slopes of stations without a disc) are condensed statically first, so the
    first-order matrix is regular; the deflections of pinned stations are removed.

    Parameters
    ----------
    shaft : Shaft
    spin : float
        Spin speed [rad/s].
    """
    M, C, K, pinned = _coupled(shaft, spin)
    free = np.setdiff1d(np.arange(M.shape[0]), pinned)
    M, C, K = (X[np.ix_(free, free)] for X in (M, C, K))
    d = np.diag(M)
    a = np.flatnonzero(d != 0)       # dofs with inertia
    z = np.flatnonzero(d == 0)       # massless dofs, K_zz q_z + K_za q_a = 0 (no damping on them)
    if np.any(C[np.ix_(z, z)]) or np.any(C[np.ix_(z, a)]) or np.any(C[np.ix_(a, z)]):
        raise ParameterError("shaft", shaft, "damping on a degree of freedom without inertia")
    T = -np.linalg.solve(K[np.ix_(z, z)], K[np.ix_(z, a)]) if z.size else np.zeros((0, a.size))
    Kc = K[np.ix_(a, a)] + K[np.ix_(a, z)] @ T
    Ma, Ca = M[np.ix_(a, a)], C[np.ix_(a, a)]
    n = a.size
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(Ma, Kc), -np.linalg.solve(Ma, Ca)]])
    return np.linalg.eigvals(A)
