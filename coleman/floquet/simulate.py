"""Time-domain simulation of the individual-blade equations (linear or finite lag angles).

The equations are those of :class:`~coleman.floquet.model.BladedRotor` in the
fixed frame, ``q = [x, y, beta_0, ..., beta_{n-1}]``:

``linear=True``
    ``M(t) q'' + C(t) q' + K(t) q = 0`` (:meth:`BladedRotor.fixed_matrices`,
    the periodic-coefficient form of eqs. 15-21).  Every entry of these
    matrices is ``c0 + c1 cos(omega t) + c2 sin(omega t)``; the three
    coefficient matrices are taken once from three azimuths (and checked at a
    fourth), so a right-hand side costs two small products and one solve.
``linear=False``
    The exact equations for finite lag angles: each blade's mass matrix and
    remaining terms from the generated ``fixed_blade_nonlinear`` at
    ``psi_k = omega t + phi_k`` (centrifugal, Coriolis and ``sin beta``
    terms kept), plus the linear pylon ``fixed_pylon`` and the inter-blade
    dampers (:meth:`BladedRotor.lag_coupling`, on the relative lag rate at any
    lag angle); ``M(q, t) q'' = -rest``.
    The centrifugal forces of the undeflected blades are kept: they cancel for
    a balanced rotor (equal blade mass moments, equally spaced) and otherwise
    force a once-per-revolution whirl (:attr:`Simulation.imbalance`).

Integrator: :func:`scipy.integrate.solve_ivp` with ``DOP853`` (explicit
Runge-Kutta of order 8 with an embedded error estimate and dense output).
The problem is smooth and not stiff (its eigenvalues are lightly damped
oscillations a few times ``omega``), which is where a high-order explicit
method needs the fewest right-hand sides for ``rtol = 1e-10``; an adaptive
error-controlled integrator is also *independent* of the fixed-step Magnus
scheme that the Floquet analysis uses (:mod:`coleman.floquet.monodromy`), so
comparing the two is a real check.  The work is bounded: at most
:data:`MAX_REVOLUTIONS` rotor revolutions, :data:`MAX_SAMPLES` stored samples
and :data:`MAX_EVALUATIONS` right-hand-side evaluations.

Any consistent units may be used (SI throughout the docs).  The integrator is here;
its result, :class:`~coleman.floquet.simulation.Simulation`, is in
:mod:`coleman.floquet.simulation` (re-exported).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from .._generated import blades as gen
from ..errors import ColemanError, ParameterError
from .model import BladedRotor
from .simulation import Simulation

__all__ = ["Simulation", "simulate", "initial_state", "MAX_REVOLUTIONS", "MAX_SAMPLES", "MAX_EVALUATIONS",
           "MAX_EVALUATIONS_PER_REV",
           "DEFAULT_LAG"]

MAX_REVOLUTIONS = 2000
"""Longest simulation, in rotor revolutions."""
MAX_SAMPLES = 400_000
"""Most output samples (``samples_per_rev`` times revolutions)."""
MAX_EVALUATIONS = 1_000_000
"""Most right-hand-side evaluations before the integration is abandoned."""
MAX_EVALUATIONS_PER_REV = 20_000
"""Most right-hand-side evaluations per revolution (a smooth response needs a few hundred)."""
DEFAULT_LAG = math.radians(1.0)
"""Default disturbance: blade 0 lagged by 1 degree, everything else at rest."""

_INITIAL_KEYS = ("x", "y", "xdot", "ydot", "beta", "betadot")


def _real(name: str, value, *, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(name, value, "must be a real number")
    v = float(value)
    if not math.isfinite(v) or (positive and v <= 0):
        raise ParameterError(name, value, "must be finite and > 0" if positive else "must be finite")
    return v


def initial_state(rotor: BladedRotor, initial=None) -> np.ndarray:
    """The initial state ``[q, q']`` (length ``2 (2 + n)``) of a disturbance.

    Parameters
    ----------
    rotor : BladedRotor
    initial : None, mapping or array
        ``None``: blade 0 lagged by :data:`DEFAULT_LAG` (1 degree), which
        excites the collective, cyclic and differential lag modes and, through
        them, the hub.  A mapping with any of the keys ``x``, ``y`` (hub
        displacement), ``xdot``, ``ydot`` (hub velocity), ``beta`` and
        ``betadot`` (sequences of ``n`` lag angles [rad] and rates); missing
        entries are zero.  Or the full state as a sequence of ``2 (2 + n)``
        numbers.

    Returns
    -------
    ndarray
    """
    N = rotor.dof
    x0 = np.zeros(2 * N)
    if initial is None:
        x0[2] = DEFAULT_LAG
        return x0
    if isinstance(initial, Mapping):
        unknown = [k for k in initial if k not in _INITIAL_KEYS]
        if unknown:
            raise ParameterError("initial", unknown[0], f"unknown key; use {', '.join(_INITIAL_KEYS)}")
        for i, k in enumerate(("x", "y")):
            if k in initial:
                x0[i] = _real(k, initial[k])
        for i, k in enumerate(("xdot", "ydot")):
            if k in initial:
                x0[N + i] = _real(k, initial[k])
        for k, off in (("beta", 2), ("betadot", N + 2)):
            if k in initial:
                vals = np.atleast_1d(np.asarray(initial[k], dtype=object))
                if vals.ndim != 1 or len(vals) != rotor.n:
                    raise ParameterError(k, initial[k], f"must be a sequence of {rotor.n} values (one per blade)")
                x0[off:off + rotor.n] = [_real(f"{k}[{j}]", v) for j, v in enumerate(vals)]
    else:
        try:
            arr = np.asarray(initial, dtype=float)
        except (TypeError, ValueError):
            raise ParameterError("initial", initial, "must be None, a mapping or a state vector") from None
        if arr.shape != (2 * N,) or not np.all(np.isfinite(arr)):
            raise ParameterError("initial", initial, f"must be {2 * N} finite numbers [q, q'] for {rotor.n} blades")
        x0 = arr.copy()
    if not np.any(x0):
        raise ParameterError("initial", initial, "is the equilibrium (all zero): nothing would move")
    return x0


def _harmonic_matrices(rotor: BladedRotor, omega: float):
    """``(X0, X1, X2)`` with ``X(t) = X0 + X1 cos(omega t) + X2 sin(omega t)`` for X = M, C, K."""
    T = 2 * math.pi / omega
    a, b, c = (np.stack(rotor.fixed_matrices(t, omega)) for t in (0.0, T / 4, T / 2))
    X0 = (a + c) / 2
    X1 = (a - c) / 2
    X2 = b - X0
    t = 0.3137 * T  # the harmonic form must reproduce the matrices anywhere
    th = omega * t
    check = np.stack(rotor.fixed_matrices(t, omega))
    approx = X0 + X1 * math.cos(th) + X2 * math.sin(th)
    if not np.allclose(approx, check, rtol=1e-12, atol=1e-12 * np.max(np.abs(check))):
        raise ColemanError("fixed_matrices are not of first harmonic form in omega t")  # pragma: no cover
    return X0, X1, X2


def _linear_rhs(rotor: BladedRotor, omega: float, law=None):
    X0, X1, X2 = _harmonic_matrices(rotor, omega)          # each (3, N, N): M, C, K
    N = rotor.dof

    def rhs(t, z):
        th = omega * t
        W = X0 + math.cos(th) * X1 + math.sin(th) * X2
        f = W[1] @ z[N:] + W[2] @ z[:N]
        if law is not None:
            f[2:] += law.moment(z[N + 2:])
        return np.concatenate((z[N:], -np.linalg.solve(W[0], f)))

    return rhs


def _nonlinear_rhs(rotor: BladedRotor, omega: float, law=None):
    N, n = rotor.dof, rotor.n
    Mp, Cp, Kp = rotor._pylon(omega)
    args = [np.array(col) for col in zip(*(bl.args for bl in rotor.blades))]
    phi = np.array([bl.azimuth for bl in rotor.blades])
    k = np.arange(n)
    D = rotor.lag_coupling()  # inter-blade dampers, on the relative lag rate at any lag angle

    def rhs(t, z):
        q, v = z[:N], z[N:]
        Mb, rb = gen.fixed_blade_nonlinear(omega * t + phi, omega, *args, q[0], q[1], q[2:], v[0], v[1], v[2:])
        M = np.zeros((N, N))
        M[:2, :2] = Mp + Mb[:, :2, :2].sum(axis=0)
        M[:2, 2:] = Mb[:, :2, 2].T
        M[2:, :2] = Mb[:, 2, :2]
        M[2 + k, 2 + k] = Mb[:, 2, 2]
        rest = np.empty(N)
        rest[:2] = rb[:, :2].sum(axis=0) + Cp @ v[:2] + Kp @ q[:2]
        rest[2:] = rb[:, 2] + D @ v[2:]
        if law is not None:
            rest[2:] += law.moment(v[2:])
        return np.concatenate((v, -np.linalg.solve(M, rest)))

    return rhs


class _TooMuchWork(Exception):
    pass



def simulate(rotor: BladedRotor, omega: float, duration: float, *, initial=None, linear: bool = True,
             samples_per_rev: int = 64, rtol: float = 1e-10, lag_damper_law=None) -> Simulation:
    """Integrate the individual-blade equations from an initial disturbance.

    Parameters
    ----------
    rotor : BladedRotor
    omega : float
        Rotor speed > 0 [rad per time unit].
    duration : float
        Simulated time > 0 (at most :data:`MAX_REVOLUTIONS` revolutions).
    initial : None, mapping or array
        The disturbance; see :func:`initial_state` (default: blade 0 lagged 1 degree).
    linear : bool
        Linearised equations (eqs. 15-21 with periodic coefficients) or the
        exact finite-lag-angle equations (module docstring).
    samples_per_rev : int
        Output samples per revolution (4 .. 1024); every ``samples_per_rev``-th
        sample is at a whole revolution, for :meth:`Simulation.stroboscopic`.
    rtol : float
        Relative tolerance of DOP853 (1e-13 .. 1e-3); the absolute tolerance
        is ``rtol * 1e-8`` times the scale of the disturbance in each
        coordinate, so the result does not depend on the units.
    lag_damper_law : DamperLaw, optional
        A nonlinear lag damper (:mod:`coleman.rotor.damper_law`) at every
        hinge: each blade's lag equation gets the moment
        ``law.moment(betadot_k)`` in parallel with its linear
        ``B_beta betadot_k`` (set the blades' ``lag_damper`` to 0 for the law
        alone), in the linear and the finite-lag-angle equations alike
        (docs/limit_cycles.md).  The law's units must be the rotor's.  An
        elastomeric law has no time-domain form and is refused.

    Returns
    -------
    Simulation

    Examples
    --------
    >>> from coleman.floquet import BladedRotor, Blade
    >>> r = BladedRotor([Blade(1.0, 0.1, 1.0, 1.2, 0.0, 0.05, k * 3.14159265 / 2) for k in range(4)], 20.0, 25.0,
    ...                 damping_x=0.5)
    >>> sim = simulate(r, 1.0, 6.2832 * 3, samples_per_rev=16)
    >>> sim.q.shape
    (49, 6)
    """
    if not isinstance(rotor, BladedRotor):
        raise ParameterError("rotor", rotor, "must be a BladedRotor")
    omega = _real("omega", omega, positive=True)
    duration = _real("duration", duration, positive=True)
    if isinstance(samples_per_rev, bool) or not isinstance(samples_per_rev, (int, np.integer)) \
            or not 4 <= samples_per_rev <= 1024:
        raise ParameterError("samples_per_rev", samples_per_rev, "must be an integer 4 .. 1024")
    rtol = _real("rtol", rtol, positive=True)
    if not 1e-13 <= rtol <= 1e-3:
        raise ParameterError("rtol", rtol, "must be between 1e-13 and 1e-3")
    T = 2 * math.pi / omega
    revs = duration / T
    if revs > MAX_REVOLUTIONS:
        raise ParameterError("duration", duration, f"is {revs:.4g} revolutions at this speed; the limit is "
                             f"{MAX_REVOLUTIONS} (duration <= {MAX_REVOLUTIONS * T:.6g})")
    count = int(math.floor(revs * samples_per_rev + 1e-9)) + 1
    if count > MAX_SAMPLES:
        raise ParameterError("samples_per_rev", samples_per_rev,
                             f"gives {count} samples; the limit is {MAX_SAMPLES} (use fewer per revolution)")
    if count < 2:
        raise ParameterError("duration", duration, "is shorter than one output sample")
    if lag_damper_law is not None:
        from ..rotor.damper_law import DamperLaw

        if not isinstance(lag_damper_law, DamperLaw):
            raise ParameterError("lag_damper_law", lag_damper_law, "must be a DamperLaw (coleman.rotor.damper_law)")
        if not lag_damper_law.time_domain:
            raise ParameterError("lag_damper_law", lag_damper_law.kind, "has no time-domain form (a table of the "
                                 "response to harmonic motion); simulate a linear, friction or relief-valve law")
    x0 = initial_state(rotor, initial)
    N = rotor.dof

    # per-coordinate scale of the disturbance: hub lengths and angles linked by the mean c.g. offset
    bmean = float(np.mean([b.cg_offset for b in rotor.blades]))
    pos = x0[:N]
    vel = x0[N:] / max(omega, rotor.reference_frequency)
    ang = max(np.max(np.abs(pos[2:])), np.max(np.abs(vel[2:])), np.max(np.abs(pos[:2])) / bmean,
              np.max(np.abs(vel[:2])) / bmean)
    qscale = np.r_[bmean * ang, bmean * ang, np.full(rotor.n, ang)]
    fscale = max(omega, rotor.reference_frequency)
    # floor: rounding of the O(1) terms (a balanced rotor's centrifugal forces cancel only to rounding)
    floor = 1e-15 * np.r_[bmean, bmean, np.ones(rotor.n)]
    atol = np.maximum(rtol * 1e-8 * np.r_[qscale, qscale * fscale], np.r_[floor, floor * fscale])

    rhs = (_linear_rhs if linear else _nonlinear_rhs)(rotor, omega, lag_damper_law)
    calls = [0]
    budget = min(MAX_EVALUATIONS, int(MAX_EVALUATIONS_PER_REV * max(revs, 1.0)))

    def counted(t, z):
        calls[0] += 1
        if calls[0] > budget:
            raise _TooMuchWork
        return rhs(t, z)

    from scipy.integrate import solve_ivp

    t_eval = np.arange(count) * (T / samples_per_rev)
    with np.errstate(over="raise", invalid="raise"):
        try:
            sol = solve_ivp(counted, (0.0, t_eval[-1]), x0, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
        except _TooMuchWork:
            raise ParameterError("duration", duration, f"needs more than {budget} right-hand-side evaluations "
                                 f"(limits: {MAX_EVALUATIONS_PER_REV} per revolution, {MAX_EVALUATIONS} in all); "
                                 "shorten it or loosen rtol") from None
        except FloatingPointError:
            raise ParameterError("duration", duration, "the response overflows (grows without bound); "
                                 "shorten the duration") from None
    if sol.status != 0 or sol.y.shape[1] != count:
        raise ColemanError(f"integration failed at t = {sol.t[-1] if sol.t.size else 0:.6g}: {sol.message}")
    y = sol.y.T
    return Simulation(rotor=rotor, omega=omega, t=t_eval, q=y[:, :N].copy(), qdot=y[:, N:].copy(), linear=bool(linear),
                      samples_per_rev=int(samples_per_rev), rtol=rtol, atol=atol, evaluations=int(calls[0]))
