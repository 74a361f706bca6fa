"""An independent formulation of the BHA equations with a rigid drill pipe (docs/drillstring.md, B3-B8).

Written from the equations with ``math`` only and nothing from coleman: the state ``y1, y2, y1', y2'`` and
``int a1^2`` (nondimensional, eq. B7), integrated by the caller with :func:`scipy.integrate.solve_ivp`.
The groups are passed in the order of :func:`rhs`'s arguments.
"""

from __future__ import annotations

import math

__all__ = ["rhs"]


def rhs(t, y, eta, eps, zs, k0, nu, cw, xi, z2, mus, muc, rs, rc, v, seps, pe):
    """``dy/dt`` with the surface speed and the pull-out speed prescribed."""
    y1, y2, u1, u2, _ = y
    d = math.hypot(y1, y2)
    cross = y1 * u2 - y2 * u1
    dd = (y1 * u1 + y2 * u2) / d
    ns = d - zs if d > zs else 0.0
    sts = zs * cross / (d * d) + rs * eta
    gs = mus * ns / math.sqrt(sts * sts + v * v + seps * seps)
    p = d - 1.0
    nw = max(nu * p + cw * dd * min(p / pe, 1.0), 0.0) if p > 0 else 0.0
    stw = cross / d + rc * eta
    gw = muc * nw / math.sqrt(stw * stw + v * v + seps * seps)
    damp = z2 + xi * math.hypot(u1, u2)
    ft = -gs * sts * zs / d - gw * stw
    nr = ns + nw + k0 * d
    a1 = -damp * u1 - nr * y1 / d - ft * y2 / d + eps * eta * eta * math.cos(eta * t)
    a2 = -damp * u2 - nr * y2 / d + ft * y1 / d + eps * eta * eta * math.sin(eta * t)
    return [u1, u2, a1, a2, a1 * a1]
