"""Independent lumped model of a shaft on bearings (imports nothing from ``coleman``).

Written from the finite-element form, not from the package's transfer matrices: degrees of freedom
``(x_i, theta_x_i, y_i, theta_y_i)`` per station, then two per pedestal ``(x_p, y_p)``; each massless
Euler-Bernoulli section adds its cubic Hermite stiffness ``EI/l^3 [[12, 6l, -12, 6l], ...]`` in both
planes, half of its mass ``rho A l`` to each end station; a disc adds ``m``, ``I_d`` (both slopes) and
the gyroscopic matrix ``I_p Omega [[0, 1], [-1, 0]]`` on ``(theta_x', theta_y')``.  A bearing joins its
station to the ground, or to its pedestal (mass ``m_p`` on springs and dashpots to the ground), with the
2 x 2 stiffness ``[[kxx, kxy], [kyx, kyy]]`` and damping; a pinned station loses its two deflections.

Eigenvalues come from the first-order companion matrix of the dofs with inertia, the massless slopes
condensed statically; the unbalance response from
``(K - W^2 M + i W (C + W G)) q = F`` with ``F_x = U W^2 e^{i phi}``, ``F_y = -i F_x``.

A shaft is a dict: ``sections`` list of ``(length, EI, mass)``; ``discs`` list of
``(station, mass, Ip, Id)``; ``bearings`` list of dicts with ``station``, ``K`` (2 x 2), ``C`` (2 x 2),
optional ``pinned`` and optional ``pedestal = (m, kx, ky, cx, cy)``.
"""

import numpy as np
import scipy.linalg as sla

__all__ = ["matrices", "eigenvalues", "unbalance_response"]


def matrices(shaft, spin):
    """``M``, ``C + Omega G``, ``K`` and the kept dofs."""
    secs = shaft["sections"]
    n = len(secs) + 1
    peds = [b for b in shaft.get("bearings", []) if b.get("pedestal") is not None]
    N = 4 * n + 2 * len(peds)
    M, C, K = np.zeros((N, N)), np.zeros((N, N)), np.zeros((N, N))
    for i, (l, EI, mass) in enumerate(secs):
        k = EI / l**3 * np.array([[12, 6 * l, -12, 6 * l], [6 * l, 4 * l * l, -6 * l, 2 * l * l],
                                  [-12, -6 * l, 12, -6 * l], [6 * l, 2 * l * l, -6 * l, 4 * l * l]])
        for off in (0, 2):
            idx = [4 * i + off, 4 * i + off + 1, 4 * (i + 1) + off, 4 * (i + 1) + off + 1]
            K[np.ix_(idx, idx)] += k
        for st in (i, i + 1):
            M[4 * st, 4 * st] += mass / 2
            M[4 * st + 2, 4 * st + 2] += mass / 2
    for st, m, ip, idm in shaft.get("discs", []):
        M[4 * st, 4 * st] += m
        M[4 * st + 2, 4 * st + 2] += m
        M[4 * st + 1, 4 * st + 1] += idm
        M[4 * st + 3, 4 * st + 3] += idm
        C[4 * st + 1, 4 * st + 3] += ip * spin
        C[4 * st + 3, 4 * st + 1] -= ip * spin
    drop = []
    p = 4 * n
    for b in shaft.get("bearings", []):
        st = b["station"]
        u = [4 * st, 4 * st + 2]
        if b.get("pinned"):
            drop += u
            continue
        Kb, Cb = np.asarray(b["K"], float), np.asarray(b["C"], float)
        if b.get("pedestal") is None:
            K[np.ix_(u, u)] += Kb
            C[np.ix_(u, u)] += Cb
            continue
        mp, kx, ky, cx, cy = b["pedestal"]
        v = [p, p + 1]
        p += 2
        # the bearing's force acts on the relative motion u - v
        for X, B in ((K, Kb), (C, Cb)):
            X[np.ix_(u, u)] += B
            X[np.ix_(u, v)] -= B
            X[np.ix_(v, u)] -= B
            X[np.ix_(v, v)] += B
        K[np.ix_(v, v)] += np.diag([kx, ky])
        C[np.ix_(v, v)] += np.diag([cx, cy])
        M[np.ix_(v, v)] += mp * np.eye(2)
    keep = np.array([d for d in range(N) if d not in drop])
    return M[np.ix_(keep, keep)], C[np.ix_(keep, keep)], K[np.ix_(keep, keep)], keep


def eigenvalues(shaft, spin):
    """Every eigenvalue ``s`` of ``M s^2 + (C + Omega G) s + K``, the massless slopes condensed out
    (``q_z = -K_zz^-1 K_za q_a``: they carry no inertia and no damping), then the companion matrix."""
    M, C, K, _ = matrices(shaft, spin)
    d = np.diag(M)
    a, z = np.flatnonzero(d > 0), np.flatnonzero(d == 0)
    assert not np.any(C[np.ix_(z, z)]) and not np.any(C[np.ix_(a, z)]) and not np.any(C[np.ix_(z, a)])
    Kc = K[np.ix_(a, a)] - K[np.ix_(a, z)] @ sla.solve(K[np.ix_(z, z)], K[np.ix_(z, a)])
    Minv = np.diag(1.0 / d[a])
    n = a.size
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ Kc, -Minv @ C[np.ix_(a, a)]]])
    return sla.eigvals(A)


def unbalance_response(shaft, unbalances, W):
    """Complex amplitudes ``X, Y`` at every station (0 at a pinned one); ``unbalances`` of ``(station, U, phi)``."""
    M, C, K, keep = matrices(shaft, W)
    n = len(shaft["sections"]) + 1
    F = np.zeros(4 * n + 2 * sum(b.get("pedestal") is not None for b in shaft.get("bearings", [])), complex)
    for st, U, phi in unbalances:
        F[4 * st] += U * W * W * np.exp(1j * phi)
        F[4 * st + 2] += -1j * U * W * W * np.exp(1j * phi)
    q = np.zeros(F.size, complex)
    q[keep] = np.linalg.solve(K - W * W * M + 1j * W * C, F[keep])
    return q[0:4 * n:4], q[2:4 * n:4]
