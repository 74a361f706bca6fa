"""The characteristic polynomial of equal blades on an airframe given by modes (docs/airframe_modes.md).

Coordinates: the ``N`` modal coordinates ``q_j`` and Coleman's ``zeta_1``,
``conj(zeta_1)``; the hub moves as ``z_h = x_h + i y_h = sum_j p_j q_j``
(``p_j`` the unit hub direction of mode ``j``).  With ``q = C e^{i w t}``
the ``(N + 2)``-square matrix is::

    row j:      d_j q_j + 1/2 conj(p_j) [X_+ z_h - A3 w^2 zeta] + 1/2 p_j [X_- conj(z_h) - A3 w^2 conj(zeta)]
    lag rows:   -w^2 z_h + L_+ zeta,      -w^2 conj(z_h) + L_- conj(zeta)

with ``d_j = mu_j (Omega_j^2 - w^2) + i lambda_j w`` (the mode without the
blades), ``X_pm = -e w^2 + i lambda_a (w -+ omega)`` (the blades as masses at
the hub and the shaft damper) and ``L_pm = nu^2 - (w -+ omega)^2 + i
lambda_beta (w -+ omega)``, the entries of eq. 31.  The blades reach the
modes only through the two hub coordinates, so the determinant reduces
exactly (Schur complement on the lag block, then the matrix determinant
lemma on the rank-two hub coupling, docs/airframe_modes.md) to::

    det = l Delta + S (H_+ + H_-) + Sigma R,

    l = L_+ L_-,   H_+ + H_- = l (X_+ + X_-) - A3 w^4 (L_+ + L_-),
    R = l X_+ X_- - A3 w^4 (X_+ L_+ + X_- L_-) + A3^2 w^8,

where the airframe enters through three polynomials in ``w`` that do not
depend on the rotor speed: ``Delta = prod_j d_j``, ``S = 1/2 sum_j
prod_{k != j} d_k`` and ``Sigma = sum_{j<k} sin^2(theta_j - theta_k)
prod_{l != j,k} d_l`` (``theta_j`` the hub direction).  The determinant is formed once per rotor
as a polynomial in both ``omega`` and ``w`` (products and sums of polynomial
coefficients, as exactly as the generated eq. 31) and its coefficients at a
speed follow by Horner's rule in ``omega``; at one point ``(w, omega)`` the
Newton steps of the range ends evaluate it from the factors instead.  For
two modes along ``x`` and ``y`` it is eq. 31 itself up to a constant factor.
The degree is ``2 N + 4``.

:class:`ModalPolynomial` has the interface of
:class:`~coleman.core.polynomial.CharacteristicPolynomial` that the analysis
(:func:`coleman.stability`: tracking, exact range ends, sub-grid search,
shaft-critical speeds and point E) uses.
"""

from __future__ import annotations

import math
from functools import cached_property

import numpy as np

from ..rotor.airframe import ModalRotor
from .critical import real_roots_in
from .polynomial import _DeflatedRoots, polyder, polyval

__all__ = ["ModalPolynomial", "polymul"]


def polymul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Product of polynomials with coefficients along the last axis (highest first), broadcast over the rest.

    Parameters
    ----------
    a, b : ndarray
        Coefficients, shapes ``(..., p)`` and ``(..., q)``.

    Returns
    -------
    ndarray, shape ``(..., p + q - 1)``
    """
    a, b = np.asarray(a), np.asarray(b)
    if a.shape[-1] > b.shape[-1]:
        a, b = b, a
    p, q = a.shape[-1], b.shape[-1]
    shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1]) + (p + q - 1,)
    out = np.zeros(shape, dtype=np.result_type(a, b))
    for i in range(p):
        out[..., i:i + q] += a[..., i:i + 1] * b
    return out


def _add(*polys: np.ndarray) -> np.ndarray:
    """Sum of polynomials of any degrees (aligned at the constant term)."""
    d = max(p.shape[-1] for p in polys)
    shape = np.broadcast_shapes(*(p.shape[:-1] for p in polys)) + (d,)
    out = np.zeros(shape, dtype=np.result_type(*polys))
    for p in polys:
        out[..., d - p.shape[-1]:] += p
    return out


def _mul2(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Product of polynomials in two variables, ``a[i, j]`` the coefficient of ``x^(p-i) y^(q-j)``."""
    out = np.zeros((a.shape[0] + b.shape[0] - 1, a.shape[1] + b.shape[1] - 1), dtype=complex)
    for i in range(a.shape[0]):
        for j in range(a.shape[1]):
            if a[i, j] != 0:
                out[i:i + b.shape[0], j:j + b.shape[1]] += a[i, j] * b
    return out


def _add2(*polys: np.ndarray) -> np.ndarray:
    """Sum of polynomials in two variables (aligned at the constant term)."""
    shape = (max(p.shape[0] for p in polys), max(p.shape[1] for p in polys))
    out = np.zeros(shape, dtype=complex)
    for p in polys:
        out[shape[0] - p.shape[0]:, shape[1] - p.shape[1]:] += p
    return out


def _prod(polys: list[np.ndarray]) -> np.ndarray:
    out = np.ones(1, dtype=complex)
    for p in polys:
        out = polymul(out, p)
    return out


_TURN = np.array([1.0, -1j, -1.0, 1j])  # (-i)**k, exact

# Jets: Taylor coefficients (1, a, a^2, b, a b, a^2 b) of a function of (w0 + a, om0 + b), truncated at a^2 and b.
_ONE = (1.0, 0.0, 0.0, 0.0, 0.0, 0.0)
_ZERO = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


def _jmul(x: tuple, y: tuple) -> tuple:
    x0, x1, x2, x3, x4, x5 = x
    y0, y1, y2, y3, y4, y5 = y
    return (x0 * y0, x0 * y1 + x1 * y0, x0 * y2 + x1 * y1 + x2 * y0, x0 * y3 + x3 * y0,
            x0 * y4 + x1 * y3 + x3 * y1 + x4 * y0, x0 * y5 + x1 * y4 + x2 * y3 + x3 * y2 + x4 * y1 + x5 * y0)


def _jadd(*xs: tuple) -> tuple:
    return tuple(sum(c) for c in zip(*xs))


def _jscale(k, x: tuple) -> tuple:
    return tuple(k * c for c in x)


def _wmul(x: tuple, y: tuple) -> tuple:
    """Product of Taylor coefficients ``(1, a, a^2)``, truncated."""
    return (x[0] * y[0], x[0] * y[1] + x[1] * y[0], x[0] * y[2] + x[1] * y[1] + x[2] * y[0])


def _wadd(*xs: tuple) -> tuple:
    return (sum(x[0] for x in xs), sum(x[1] for x in xs), sum(x[2] for x in xs))


def _wsc(k, x: tuple) -> tuple:
    return (k * x[0], k * x[1], k * x[2])


class ModalPolynomial(_DeflatedRoots):
    """The characteristic polynomial (fixed frame, whirl ``w_f``) of one :class:`~coleman.rotor.airframe.ModalRotor`.

    Parameters
    ----------
    rotor : ModalRotor

    Notes
    -----
    Same interface as :class:`~coleman.core.polynomial.CharacteristicPolynomial`
    for the analysis (module notes).  The coefficients are projected onto
    the real form the physics gives them (a real polynomial in ``lambda = i w``;
    undamped, a real polynomial in ``w`` with only even powers of ``lambda``),
    which removes rounding only.
    """

    frame = "fixed"
    mirrored = False

    def __init__(self, rotor: ModalRotor):
        if not isinstance(rotor, ModalRotor):
            raise TypeError("ModalPolynomial needs a ModalRotor")
        self.rotor = rotor
        self._last = None  # the last point of _jet and its Taylor coefficients

    # --- the airframe's polynomials (independent of the rotor speed) ------------
    @staticmethod
    def _airframe(rotor: ModalRotor, damped: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        d = [np.array([-m.mass, 1j * m.damping if damped else 0.0, m.mass * m.frequency**2], dtype=complex)
             for m in rotor.modes]
        th = [m.direction for m in rotor.modes]
        N = len(d)
        Delta = _prod(d)
        S = _add(*[_prod([d[k] for k in range(N) if k != j]) for j in range(N)]) * 0.5
        terms = [np.sin(th[j] - th[k]) ** 2 * _prod([d[m] for m in range(N) if m not in (j, k)])
                 for j in range(N) for k in range(j + 1, N)]
        Sigma = _add(*terms) if terms else np.zeros(1, dtype=complex)
        return Delta, S, Sigma

    @cached_property
    def _constants(self):
        return self._airframe(self.rotor, True)

    @cached_property
    def _constants_undamped(self):
        return self._airframe(self.rotor, False)

    # --- the determinant as a polynomial in (omega, w) -------------------------------
    @cached_property
    def _bivariate(self) -> np.ndarray:
        """Coefficients ``C[a, b]`` of ``omega^(K-a) w^(d-b)`` (highest first in both), the real form projected.

        The entries are polynomials in both variables (rows ``omega^2, omega, 1``; columns ``w^2, w, 1``):
        ``L_pm = -w^2 +- 2 w omega + (A1 - 1) omega^2 + A2 + i lambda_beta (w -+ omega)`` and
        ``X_pm = -e w^2 + i lambda_a (w -+ omega)``; the airframe's ``Delta, S, Sigma`` do not depend on
        ``omega``.  Products are two-dimensional convolutions, so each coefficient is formed once, exactly
        as the generated eq. 31's, and the coefficients at any speed follow by Horner's rule in ``omega``.
        """
        r = self.rotor
        lb, la, e, A3 = r.lambda_beta, r.lambda_a, r.blade_mass_ratio, r.A3
        Lp = np.array([[0, 0, r.A1 - 1], [0, 2, -1j * lb], [-1, 1j * lb, r.A2]], dtype=complex)
        Lm = np.array([[0, 0, r.A1 - 1], [0, -2, 1j * lb], [-1, 1j * lb, r.A2]], dtype=complex)
        Xp = np.array([[0, 0, -1j * la], [-e, 1j * la, 0]], dtype=complex)
        Xm = np.array([[0, 0, 1j * la], [-e, 1j * la, 0]], dtype=complex)
        w4 = np.array([[1.0, 0, 0, 0, 0]], dtype=complex)
        Delta, S, Sigma = (c[None, :] for c in self._constants)
        ell = _mul2(Lp, Lm)
        H = _add2(_mul2(ell, _add2(Xp, Xm)), -A3 * _mul2(w4, _add2(Lp, Lm)))
        R = _add2(_mul2(ell, _mul2(Xp, Xm)), -A3 * _mul2(w4, _add2(_mul2(Xp, Lp), _mul2(Xm, Lm))),
                  A3 * A3 * _mul2(w4, w4))
        C = _add2(_mul2(ell, Delta), _mul2(S, H), _mul2(Sigma, R))
        C = C[:, C.shape[1] - self._degree - 1:]  # one mode: Sigma = 0 times R leaves exact leading zeros
        while C.shape[0] > 1 and not np.any(C[0]):
            C = C[1:]
        return self._real_form(C)

    @cached_property
    def _bivariate_domega(self) -> np.ndarray:
        C = self._bivariate
        K = C.shape[0] - 1
        if K == 0:
            return np.zeros_like(C)
        return C[:-1] * np.arange(K, 0, -1)[:, None]

    @cached_property
    def _degree(self) -> int:
        return 2 * len(self.rotor.modes) + 4

    def _real_form(self, c: np.ndarray) -> np.ndarray:
        """Project ``c`` (last axis: degree :attr:`_degree` in ``w``) onto ``c_k = (-i)^-k r_k``, ``r`` real."""
        turn = _TURN[np.arange(c.shape[-1]) % 4]
        r = (c * turn).real
        if not self.rotor.damped:  # only even powers of lambda = i w: odd powers of w vanish
            r[..., (self._degree - np.arange(c.shape[-1])) % 2 == 1] = 0.0
            return (r * np.conj(turn).real).astype(complex)  # the even-k turns are real (+-1)
        return r * np.conj(turn)

    def _coefficients(self, omega, domega: bool) -> np.ndarray:
        C = self._bivariate_domega if domega else self._bivariate
        omega = np.asarray(omega, dtype=float)
        om = omega[..., None]
        out = np.broadcast_to(C[0], omega.shape + C.shape[1:]).astype(complex)
        for row in C[1:]:
            out = out * om + row
        return out

    # --- the interface of CharacteristicPolynomial ----------------------------------
    def coefficients(self, omega) -> np.ndarray:
        """Coefficients in ``w_f`` (highest first) at rotor speed(s) ``omega``, shape ``omega.shape + (2N + 5,)``."""
        return self._coefficients(omega, False)

    def coefficients_domega(self, omega) -> np.ndarray:
        """``d/d omega`` of :meth:`coefficients`, same layout."""
        return self._coefficients(omega, True)

    def roots(self, omega) -> np.ndarray:
        """All ``2 N + 4`` whirl speeds ``w_f`` at each speed, ``(len(omega), 2 N + 4)`` (no mirror roots)."""
        return self.own_roots(omega)

    @property
    def degree(self) -> int:
        """Number of roots :meth:`roots` returns."""
        return self._degree - self.deflation

    def evaluate(self, w, omega, *, dw: int = 0, domega: bool = False) -> np.ndarray:
        """``P``, its ``w``-derivatives (``dw``) or their ``omega``-derivative at ``(w, omega)``.

        At one point (``w`` and ``omega`` scalars, ``dw <= 2``: the Newton steps of the range ends) ``P``
        is evaluated from its factors (:meth:`_jet`), which keeps the residual at the rounding of the
        factors rather than of the expanded degree ``2 N + 4`` polynomial; elsewhere from the coefficients.

        Parameters
        ----------
        w : complex or array_like
            Fixed-frame whirl speed.
        omega : float or array_like
            Rotor speed(s) in units of ``w_r``.
        dw : int
            Order of the derivative in ``w``.
        domega : bool
            Also differentiate once in ``omega``.

        Returns
        -------
        ndarray of complex
        """
        if np.ndim(w) == 0 and np.ndim(omega) == 0 and dw <= 2:
            jet = self._jet(complex(w), float(omega))
            k = dw + (3 if domega else 0)
            return np.asarray(jet[k] * (2.0 if dw == 2 else 1.0))
        c = self.coefficients_domega(omega) if domega else self.coefficients(omega)
        for _ in range(dw):
            c = polyder(c)
        return polyval(c, w)

    def _airframe_jet(self, w0: complex) -> tuple[tuple, tuple, tuple]:
        """``Delta, S, Sigma`` at ``w0 + a`` as Taylor coefficients ``(1, a, a^2)``, by one pass over the modes.

        With ``u_j`` the unit hub direction, ``E0 = prod d_j``, ``E1 = sum_j u_j u_j^T prod_{k!=j} d_k`` (2x2)
        and ``E2 = Sigma``; adding a mode ``(d, u)``: ``E2 <- E2 d + (J u)^T E1 (J u)`` (``J`` the quarter
        turn, ``(u_j x u)^2 = ((J u)^T u_j)^2``), ``E1 <- E1 d + u u^T E0``, ``E0 <- E0 d``; ``S = tr(E1) / 2``.
        Products and sums only: no division by a ``d_j`` that may vanish.
        """
        E0, E11, E12, E22, E2 = (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
        for m in self.rotor.modes:
            k, c = m.mass, 1j * m.damping
            d = (k * m.frequency**2 + c * w0 - k * w0 * w0, c - 2.0 * k * w0, -k)
            ux, uy = math.cos(m.direction), math.sin(m.direction)
            vx, vy = -uy, ux  # J u
            E2 = _wadd(_wmul(E2, d), _wsc(vx * vx, E11), _wsc(2.0 * vx * vy, E12), _wsc(vy * vy, E22))
            E11 = _wadd(_wmul(E11, d), _wsc(ux * ux, E0))
            E12 = _wadd(_wmul(E12, d), _wsc(ux * uy, E0))
            E22 = _wadd(_wmul(E22, d), _wsc(uy * uy, E0))
            E0 = _wmul(E0, d)
        return E0, _wsc(0.5, _wadd(E11, E22)), E2

    def _jet(self, w0: complex, om0: float) -> tuple:
        """Taylor coefficients of ``P(w0 + a, om0 + b)``: ``(1, a, a^2, b, a b, a^2 b)`` (module notes' formula)."""
        key = (w0, om0)
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        r = self.rotor
        lb, la, e, A3 = r.lambda_beta, r.lambda_a, r.blade_mass_ratio, r.A3
        W = (w0, 1.0, 0.0, 0.0, 0.0, 0.0)
        W2 = _jmul(W, W)
        W4 = _jmul(W2, W2)
        nu2 = (r.A2 + r.A1 * om0 * om0, 0.0, 0.0, 2.0 * r.A1 * om0, 0.0, 0.0)
        ent = []
        for sgn in (1.0, -1.0):
            u = (w0 - sgn * om0, 1.0, 0.0, -sgn, 0.0, 0.0)
            L = _jadd(nu2, _jscale(-1.0, _jmul(u, u)), _jscale(1j * lb, u))
            X = _jadd(_jscale(-e, W2), _jscale(1j * la, u))
            ent.append((L, X))
        (Lp, Xp), (Lm, Xm) = ent
        Delta, S, Sigma = (c + (0.0, 0.0, 0.0) for c in self._airframe_jet(w0))
        ell = _jmul(Lp, Lm)
        H = _jadd(_jmul(ell, _jadd(Xp, Xm)), _jscale(-A3, _jmul(W4, _jadd(Lp, Lm))))
        R = _jadd(_jmul(ell, _jmul(Xp, Xm)), _jscale(-A3, _jmul(W4, _jadd(_jmul(Xp, Lp), _jmul(Xm, Lm)))),
                  _jscale(A3 * A3, _jmul(W4, W4)))
        jet = _jadd(_jmul(ell, Delta), _jmul(S, H), _jmul(Sigma, R))
        self._last = (key, jet)
        return jet

    @cached_property
    def _undamped_bivariate(self) -> np.ndarray:
        return self._bivariate if not self.rotor.damped else ModalPolynomial(self.rotor.undamped())._bivariate

    def shaft_critical_polynomial(self) -> np.ndarray:
        """Undamped determinant at ``w_f = omega`` as a polynomial in ``omega`` (highest first).

        Every root is a shaft-critical speed (forward and backward whirl couple
        through an airframe without polar symmetry, as on an anisotropic pylon);
        on an airframe that is the same in every direction at the hub
        (:attr:`hub_isotropic`) only the forward whirl's, as eq. 39.
        """
        full = self._shaft_full()
        if not self.hub_isotropic:
            return full
        return np.poly(self._forward_shaft_critical()) if self._forward_shaft_critical() else np.ones(1)

    def _forward_shaft_critical(self) -> list[float]:
        """Isotropic at the hub: the positive roots of the forward factor at ``w_f = omega``.

        Then ``det Delta = f_+ f_-`` with ``f_pm = L_pm Delta + (L_pm X_pm - A3 w^4) S`` (forward and
        backward whirl decouple, as eq. 32 and its mirror), and only the forward whirl's roots are
        shaft-critical: unbalance does not excite the backward one.  ``Delta`` and ``S`` share the
        factors ``d_j`` of modes that are repeated in another direction (an isotropic pair); they are
        cancelled first (exact polynomial division), so that ``f_+`` keeps only roots of the determinant.
        At ``w_f = omega``, undamped, ``f_+`` is a polynomial in ``omega``.
        """
        r = self.rotor
        S = np.real(self._constants_undamped[1])
        left = []
        for m in r.modes:  # cancel each mode's d_j that divides S (and Delta = prod d_j) exactly
            d = np.array([-m.mass, 0.0, m.mass * m.frequency**2])
            q, rem = np.polydiv(S, d)
            if S.size > 1 and np.all(np.abs(rem) <= 1e-12 * np.abs(S).max()):
                S = q
            else:
                left.append(d)
        Delta = np.real(_prod(left)) if left else np.ones(1)
        Lp = np.array([r.A1, 0.0, r.A2])                          # nu^2 at w = omega
        LX = _add(polymul(Lp, np.array([-r.blade_mass_ratio, 0.0, 0.0])), -r.A3 * np.array([1.0, 0, 0, 0, 0]))
        return real_roots_in(np.real(_add(polymul(Lp, Delta), polymul(LX, S))), 0.0, math.inf)

    def shaft_critical_speeds(self, omega_max: float) -> list[float]:
        """Shaft-critical speeds in ``(0, omega_max]``: the real roots of :meth:`shaft_critical_polynomial`.

        The undamped determinant at ``w_f = omega`` is even in ``omega``: its roots in ``omega^2`` are
        found as companion eigenvalues and each positive one is polished by Newton's method on
        ``P(omega, omega)`` evaluated from its factors (:meth:`_jet`, derivative ``P_w + P_omega``),
        to rounding.  Used by :func:`coleman.core.critical.shaft_critical_speeds`.

        Parameters
        ----------
        omega_max : float
            Highest speed searched (units of ``w_r``).

        Returns
        -------
        list of float
            Increasing speeds.
        """
        if self.hub_isotropic:
            return [om for om in self._forward_shaft_critical() if om <= omega_max]
        full = self._shaft_full()
        if full.size < 2:
            return real_roots_in(full, 0.0, omega_max)
        c = np.trim_zeros(full, "b")
        if (full.size - c.size) % 2 or np.any(c[1::2]):  # not even in omega: the general search
            return real_roots_in(full, 0.0, omega_max)
        x = np.roots(c[::2])
        x = x[(np.abs(x.imag) <= 1e-6 * (1.0 + np.abs(x))) & (x.real > 0.0)].real
        poly = self if not self.rotor.damped else ModalPolynomial(self.rotor.undamped())
        out = []
        for om in np.sqrt(np.sort(x)):
            last = math.inf
            for _ in range(40):
                j = poly._jet(complex(om), float(om))
                slope = (j[1] + j[3]).real
                if slope == 0.0:
                    break
                step = j[0].real / slope
                om -= step
                if abs(step) <= 4.0 * np.finfo(float).eps * abs(om) or abs(step) >= last:
                    break
                last = abs(step)
            if 0.0 < om <= omega_max and not any(abs(om - o) <= 1e-9 * om for o in out):
                out.append(float(om))
        return sorted(out)

    def _shaft_full(self) -> np.ndarray:
        C = self._undamped_bivariate.real
        K, d = C.shape[0] - 1, C.shape[1] - 1
        full = np.zeros(K + d + 1)
        for a in range(K + 1):  # omega^(K-a) w^(d-b) at w = omega: omega^(K+d-a-b)
            full[a:a + d + 1] += C[a]
        return np.trim_zeros(full, "f")

    def point_e_polynomial(self) -> np.ndarray:
        """Undamped determinant at ``w_f = 0`` as a polynomial in ``omega`` (point E, Fig. 2).

        At ``w_f = 0`` the hub is not forced, so this is ``(nu^2 - omega^2)^2 prod_j mu_j Omega_j^2``:
        point E is where it is on a pylon, ``omega^2 = A2 / (1 - A1)``.
        """
        return np.trim_zeros(self._undamped_bivariate[:, -1].real.copy(), "f")

    @cached_property
    def hub_isotropic(self) -> bool:
        """``True`` when the airframe is the same in every direction at the hub (``sum_j p_j^2 prod_{k!=j} d_k = 0``).

        Then forward and backward whirl decouple, as on an isotropic pylon (eq. 32 and its mirror).
        """
        d = [np.array([-m.mass, 1j * m.damping, m.mass * m.frequency**2]) for m in self.rotor.modes]
        p2 = [m.hub**2 for m in self.rotor.modes]
        N = len(d)
        parts = [_prod([d[k] for k in range(N) if k != j]) for j in range(N)]
        S12 = _add(*[p2[j] * parts[j] for j in range(N)])
        S11 = _add(*parts)
        return bool(np.all(np.abs(S12) <= 1e-12 * np.abs(S11).max()))
