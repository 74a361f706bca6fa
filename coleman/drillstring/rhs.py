"""The vectorised right-hand side of the nondimensional BHA equations (docs/drillstring.md, eqs. B2-B11).

The state of a run is one column of ``Y`` (rows :data:`STATE`); many runs (the points of a map) are
the columns of one array, so one call advances them all.  Rows:

* ``y1, y2, u1, u2``: the BHA centre ``x / c_o`` and its velocity ``d/d tau``;
* ``psi, dpsi``: the twist ``phi - eta tau`` and its rate (zero with a rigid pipe);
* ``w, dw``: the axial lag ``(x_3 - V t)/c_o`` and its rate (zero with a rigid pipe);
* ``W_in, D_fluid, D_contact, D_friction, D_pipe``: the energy integrals of eq. (B10), in ``k c_o^2``;
* ``A1, A, I, Tw, Ts, L1, L2, Sl``: the window integrals of eq. (B11), gated by ``gate`` (1 in the
  measuring window): ``int a_1^2``, ``int |a|^2``, the impulse, the time in wall and in stabilizer contact,
  ``int theta'`` and ``int theta'^2`` in wall contact, and ``int |s_t|`` in wall contact.
"""

from __future__ import annotations

import numpy as np

from .contact import friction_factor, stabilizer_force, wall_force
from .model import PARAMETERS

__all__ = ["STATE", "CONTROLLED", "rhs", "diagnostics", "energy"]

#: Rows of the state (module docstring).
STATE = ("y1", "y2", "u1", "u2", "psi", "dpsi", "w", "dw", "W_in", "D_fluid", "D_contact", "D_friction",
         "D_pipe", "A1", "A", "I", "Tw", "Ts", "L1", "L2", "Sl")
#: Rows under the integrator's error control: the dynamics and the energy integrals (the window integrals
#: have indicator integrands and follow the controlled steps).
CONTROLLED = 13
_P = {name: i for i, name in enumerate(PARAMETERS)}


def _core(tau, Y, P):
    eta, eps, zs = P[_P["eta"]], P[_P["eps"]], P[_P["zeta_s"]]
    y1, y2, u1, u2, psi, dpsi, w, dw = Y[0], Y[1], Y[2], Y[3], Y[4], Y[5], Y[6], Y[7]
    rt, ra = P[_P["rigid_t"]], P[_P["rigid_a"]]
    rigid = bool(rt.all() and ra.all())   # every run with a rigid pipe: no twist, no axial lag (fewer operations)
    if rigid:
        phi, dphi, dz = eta * tau, eta, P[_P["v"]]
    else:
        phi = eta * tau + psi
        dphi = eta + dpsi
        dz = P[_P["v"]] + dw
    s, c = np.sin(phi), np.cos(phi)
    d = np.maximum(np.sqrt(y1 * y1 + y2 * y2), 1e-300)
    inv = 1.0 / d
    cross = y1 * u2 - y2 * u1              # delta^2 theta'
    dd = (y1 * u1 + y2 * u2) * inv         # delta'
    thd = cross * inv * inv                # theta'
    dz2 = dz * dz
    slip2 = dz2 + P[_P["s_eps"]] ** 2
    # stabilizers (B3) and their friction (B5)
    ns = stabilizer_force(d, zs)
    sts = zs * thd + P[_P["r_s"]] * dphi
    gs = friction_factor(ns, P[_P["mu_s"]], sts, 0.0, 0.0, slip2)
    # the wall (B4) and its friction
    nw, pw = wall_force(d, dd, P[_P["nu"]], P[_P["cw"]], P[_P["pe"]])
    stw = cross * inv + P[_P["r_c"]] * dphi
    gw = friction_factor(nw, P[_P["mu_c"]], stw, 0.0, 0.0, slip2)
    # generalised forces (B6)
    speed = np.sqrt(u1 * u1 + u2 * u2)
    damp = P[_P["z2"]] + P[_P["xi"]] * speed
    gss, gws = gs * sts, gw * stw
    ft = -(gss * zs * inv + gws) * inv      # tangential (over delta), along e_theta = (-y2, y1)/delta
    nr = (ns + nw) * inv + P[_P["k0"]]
    q1 = -damp * u1 - nr * y1 - ft * y2
    q2 = -damp * u2 - nr * y2 + ft * y1
    fric_t = -(gss * P[_P["r_s"]] + gws * P[_P["r_c"]])
    gsum = gs + gw
    lat = c * q2 - s * q1
    dphi2 = dphi * dphi
    friction = gss * sts + gws * stw + gsum * dz2
    if rigid:
        # B8 with phi'' = 0; the input is the work of the torque and the force that hold the speeds
        zero = np.zeros_like(y1)
        a1 = q1 + eps * dphi2 * c
        a2 = q2 + eps * dphi2 * s
        p_in = eta * (eps * lat - fric_t) + dz * gsum * dz
        dissip = (damp * speed * speed, (nw - P[_P["nu"]] * pw) * dd, friction, zero)
        return (u1, u2, a1, a2, zero, zero, zero, zero, p_in, dissip, ns, nw, pw, thd, d, stw)
    fric_a = -gsum * dz
    drive_t = -P[_P["kt"]] * psi - P[_P["ct"]] * dpsi
    drive_a = -P[_P["ka"]] * w - P[_P["ca"]] * dw
    # B8: eliminate the lateral accelerations
    ddphi = (1.0 - rt) * (drive_t + fric_t - eps * lat) / (P[_P["j"]] - eps * eps)
    a1 = q1 + eps * (ddphi * s + dphi2 * c)
    a2 = q2 - eps * (ddphi * c - dphi2 * s)
    ddz = (1.0 - ra) * (drive_a + fric_a) / P[_P["mua"]]
    # input power: the drives' work, or with a rigid pipe the work of the torque / force that holds the speed
    p_in = (eta * (rt * (eps * lat - fric_t - drive_t) + drive_t)
            + P[_P["v"]] * (drive_a - ra * (fric_a + drive_a)))
    dissip = (damp * speed * speed, (nw - P[_P["nu"]] * pw) * dd, friction,
              P[_P["ct"]] * dpsi * dpsi + P[_P["ca"]] * dw * dw)
    return (u1, u2, a1, a2, dpsi, ddphi, dw, ddz, p_in, dissip, ns, nw, pw, thd, d, stw)


def rhs(tau, Y, P, gate):
    """``dY/d tau`` of every run (columns).

    Parameters
    ----------
    tau : ndarray (runs,)
        Nondimensional time of each run.
    Y : ndarray (len(STATE), runs)
    P : ndarray (len(PARAMETERS), runs)
        From :func:`~coleman.drillstring.model.parameter_matrix`.
    gate : ndarray (runs,)
        1 inside the measuring window, 0 before it (the window integrals).

    Returns
    -------
    ndarray (len(STATE), runs)
    """
    (u1, u2, a1, a2, dpsi, ddphi, dw, ddz, p_in, dissip, ns, nw, pw, thd, ds, stw) = _core(tau, Y, P)
    out = np.empty_like(Y)
    out[0], out[1], out[2], out[3] = u1, u2, a1, a2
    out[4], out[5], out[6], out[7] = dpsi, ddphi, dw, ddz
    out[8] = p_in
    out[9], out[10], out[11], out[12] = dissip
    a11 = a1 * a1
    wall = pw > 0.0
    out[13] = a11
    out[14] = a11 + a2 * a2
    out[15] = ns + nw
    out[16] = wall
    out[17] = ns > 0.0
    out[18] = wall * thd
    out[19] = out[18] * thd
    out[20] = wall * np.abs(stw)
    out[13:] *= gate
    return out


def diagnostics(tau, Y, P) -> dict[str, np.ndarray]:
    """Derived quantities at the states ``Y`` (columns: runs or time samples).

    Parameters
    ----------
    tau : ndarray
    Y : ndarray (len(STATE), n)
    P : ndarray (len(PARAMETERS), n)

    Returns
    -------
    dict
        ``a1, a2`` (accelerations, eq. B8), ``stabilizer_force``, ``wall_force`` (B3, B4), ``whirl_rate``
        ``theta'``, ``slip`` (the collar's tangential slip ``s_t``), ``radius`` ``delta``.
    """
    (_, _, a1, a2, _, _, _, _, _, _, ns, nw, _, thd, ds, stw) = _core(tau, Y, P)
    return {"a1": a1, "a2": a2, "stabilizer_force": ns, "wall_force": nw, "whirl_rate": thd,
            "slip": stw, "radius": ds}


def energy(tau, Y, P):
    """Mechanical energy ``E`` of eq. (B10) in units of ``k c_o^2``.

    Parameters
    ----------
    tau : ndarray
    Y : ndarray (len(STATE), n)
    P : ndarray (len(PARAMETERS), n)

    Returns
    -------
    ndarray (n,)
    """
    eta, eps = P[_P["eta"]], P[_P["eps"]]
    y1, y2, u1, u2, psi, dpsi, w, dw = Y[:8]
    phi = eta * tau + psi
    dphi = eta + dpsi
    dz = P[_P["v"]] + dw
    d = np.sqrt(y1 * y1 + y2 * y2)
    kin = (0.5 * (u1 * u1 + u2 * u2) + eps * dphi * (-u1 * np.sin(phi) + u2 * np.cos(phi))
           + 0.5 * P[_P["j"]] * dphi * dphi + 0.5 * P[_P["mua"]] * dz * dz)
    pot = (0.5 * stabilizer_force(d, P[_P["zeta_s"]]) ** 2 + 0.5 * P[_P["k0"]] * d * d
           + 0.5 * P[_P["nu"]] * np.maximum(d - 1.0, 0.0) ** 2
           + 0.5 * P[_P["kt"]] * psi * psi + 0.5 * P[_P["ka"]] * w * w)
    return kin + pot
