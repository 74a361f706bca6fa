"""Numeric characteristic polynomials and their roots (no sympy at run time).

The coefficients come from :mod:`coleman._generated.polynomials`, written by
the symbolic layer.  For ``n >= 3`` blades the polynomial is eq. 31 in the
fixed-frame whirl ``w_f``; for ``n = 1, 2`` on an isotropic pylon it is the
rotating-frame determinant in ``w_a = w_f - omega`` (eqs. 33, 38).

Isotropic pylon (``s = mu = 1``, ``lambda_x = lambda_y``) with ``n >= 3``:
eq. 31 factors into eq. 32 and its mirror image, so the degree-4 factor of
eq. 32 is solved and the mirror roots ``-conj(w_f)`` are appended.  Solving
the product instead would put every root twice at ``omega = 0`` and lose half
the digits there.

Stiffness ratio: eq. 31 is affine in ``s``, ``D = D0 + s D1``.  ``s = 0`` uses
``D0`` and ``s = inf`` uses ``D1`` exactly; ``s > 1`` uses ``D1 + D0 / s`` so
no coefficient overflows.  Exactly-zero trailing coefficients (the neutral
rigid-body drift of an unsprung pylon at ``s = 0``) are deflated, and the
companion matrices are balanced by LAPACK before the eigenvalues are taken.

The coefficient algebra (:func:`combine_s`, :func:`pad_degree`,
:func:`structural_zeros`, :func:`deflate`) is written once, here, for one
rotor and for arrays of rotors: :mod:`coleman.core.batch_polynomials` uses
the same functions, and every companion matrix of the package is built by
:func:`coleman.core.polyroots.companion_roots`.  Theory: ``docs/theory.md``,
"The characteristic determinant (eq. 31)".
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .._generated import polynomials as gen
from ..rotor.nondimensional import Rotor
from .polyroots import companion_roots

__all__ = ["CharacteristicPolynomial", "polyval", "polyder", "batched_roots", "combine_s", "s_kind", "pad_degree",
           "structural_zeros", "deflate", "S_BELOW_1", "S_ABOVE_1", "S_ZERO", "S_INF"]


def polyval(c: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Evaluate polynomials with coefficients ``c[..., :]`` (highest first) at ``w``."""
    out = np.zeros(np.broadcast(c[..., 0], w).shape, dtype=complex)
    for k in range(c.shape[-1]):
        out = out * w + c[..., k]
    return out


def _horner(c, w):
    """:func:`polyval` of one polynomial (coefficients ``c``, highest first, a sequence of Python numbers)
    at one point ``w`` on Python numbers: the same operations without numpy's per-call overhead (a float
    for real ``c`` and ``w``)."""
    out = 0.0
    for a in c:
        out = out * w + a
    return out


def polyder(c: np.ndarray) -> np.ndarray:
    """Coefficients of the ``w``-derivative, same layout."""
    d = c.shape[-1] - 1
    return c[..., :-1] * np.arange(d, 0, -1)


_TURN = np.array([1.0, -1j, -1.0, 1j])
"""``(-i)**k`` for ``k mod 4``, exact (``(-1j)**k`` in floating point is not)."""


def _real_form(c: np.ndarray) -> tuple[np.ndarray, complex]:
    """``(a, turn)``: real coefficients ``a`` whose roots times ``turn`` are those of ``c``, or ``(c, 1)``.

    Coefficients with no imaginary part (an undamped rotor) are real (``turn = 1``); coefficients
    ``c_k = i**k r_k`` with real ``r_k`` (eq. 31 and the rotating-frame determinants, damped or
    not: a real polynomial in ``lambda = i w``, docs/theory.md, "Frames and sign conventions")
    give the real polynomial ``sum r_k z**(d - k)`` in ``w = i z`` (``turn = 1j``).  Both steps
    multiply by powers of ``i``, which is exact.
    """
    if not np.iscomplexobj(c):
        return c.astype(float), 1
    if not np.any(c.imag):
        return c.real.astype(float), 1
    r = c * _TURN[np.arange(c.shape[-1]) % 4]
    if not np.any(r.imag):
        return r.real, 1j
    return c.astype(complex), 1


def batched_roots(c: np.ndarray) -> np.ndarray:
    """Roots of many polynomials of equal degree at once (companion eigenvalues).

    ``c`` has shape ``(N, d + 1)`` with nonzero leading coefficients; returns
    ``(N, d)`` complex.  Real companion matrices are about 3x faster in LAPACK
    than complex ones, so polynomials with a real form (:func:`_real_form`)
    are solved in it; their roots come in exact pairs ``w``, ``-conj(w)``, as
    the physics has them.
    """
    a, turn = _real_form(np.asarray(c))
    r = companion_roots(a)
    return r if turn == 1 else 1j * r


_SUBDIAGONAL: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def _roots_one(c: np.ndarray) -> np.ndarray:
    """:func:`batched_roots` of one polynomial ``c`` (shape ``(d + 1,)``, complex, ``c[0] == 1``), shape
    ``(1, d)``: the same real form, companion matrix and eigenvalues, without the batch overhead."""
    if not c.imag.any():
        a, turn = c.real.copy(), 1
    else:
        r = c * _TURN[np.arange(c.size) % 4]
        a, turn = (r.real, 1j) if not r.imag.any() else (c, 1)
    d = a.size - 1
    if d <= 0:
        return np.zeros((1, 0), dtype=complex)
    sub = _SUBDIAGONAL.get(d)
    if sub is None:
        sub = _SUBDIAGONAL[d] = (np.arange(1, d), np.arange(d - 1))
    comp = np.zeros((1, d, d), dtype=a.dtype)
    comp[0, 0, :] = -a[1:] / a[:1]
    comp[0, sub[0], sub[1]] = 1.0
    r = np.linalg.eigvals(comp).astype(complex)
    return r if turn == 1 else 1j * r


_ANCHOR_STEP = 8
"""On a speed array of at least :data:`_ANCHORED_POINTS` speeds, every ``_ANCHOR_STEP``-th speed is solved
by companion eigenvalues and the others by Newton's method from the interpolated roots of such speeds."""

_ANCHORED_POINTS = 64


def _anchored_roots(c: np.ndarray) -> np.ndarray:
    """:func:`batched_roots` of the rows of ``c`` (shape ``(N, d + 1)``, neighbouring speeds of one rotor).

    Every :data:`_ANCHOR_STEP`-th row (and the last) is solved by companion
    eigenvalues; each other row by Newton's method on every root
    (:func:`coleman.core.polyroots.newton`, at most :data:`_NEWTON_STEPS`
    steps), started at the quadratic interpolation of the solved rows around
    it, and accepted only when all ``d`` roots converged and are distinct (so
    they are all the roots); the rows not accepted are solved by eigenvalues.
    The roots come in the same exact pairs as :func:`batched_roots` gives them.
    """
    from .polyroots import newton

    a, turn = _real_form(np.asarray(c))
    N = a.shape[0]
    anchors = np.arange(0, N, _ANCHOR_STEP)
    if anchors[-1] != N - 1:
        anchors = np.append(anchors, N - 1)
    out = np.empty((N, a.shape[1] - 1), dtype=complex)
    out[anchors] = companion_roots(a[anchors])
    rest = np.setdiff1d(np.arange(N), anchors, assume_unique=True)
    pos = np.searchsorted(anchors, rest)  # anchors[pos - 1] < rest < anchors[pos]
    # each anchor's roots in the order of the one before it (nearest neighbours: only a start)
    near = lambda x, y: np.take_along_axis(y, np.argmin(np.abs(x[:, :, None] - y[:, None, :]), axis=2), axis=1)  # noqa: E731
    lo, hi = out[anchors[:-1]], near(out[anchors[:-1]], out[anchors[1:]])
    before = np.concatenate([lo[:1], near(lo[1:], out[anchors[:-2]])])  # the anchor before lo (lo itself first)
    x, x0, x1 = rest[:, None], anchors[pos - 1][:, None], anchors[pos][:, None]
    xp = np.concatenate([[anchors[0] - 1], anchors[:-2]])[pos - 1][:, None]  # a dummy where there is none
    P, L, H = before[pos - 1], lo[pos - 1], hi[pos - 1]
    quad = pos > 1  # Lagrange through three anchors; linear in the first interval
    lin = L + (x - x0) / (x1 - x0) * (H - L)
    start = np.where(quad[:, None], P * ((x - x0) * (x - x1)) / ((xp - x0) * (xp - x1))
                     + L * ((x - xp) * (x - x1)) / ((x0 - xp) * (x0 - x1))
                     + H * ((x - xp) * (x - x0)) / ((x1 - xp) * (x1 - x0)), lin)
    z, ok = newton(a[rest], start, _NEWTON_STEPS, real=not np.iscomplexobj(a))
    out[rest[ok]] = z[ok]
    if not ok.all():
        out[rest[~ok]] = companion_roots(a[rest[~ok]])
    return out if turn == 1 else 1j * out


_NEWTON_STEPS = 5
"""Newton steps tried on a row of :func:`_anchored_roots` before its eigenvalues are taken (the few rows
that need more, near fast-moving roots, cost less by eigenvalues than further steps on every row)."""


_ONE_SPEED_MEMO = 256
"""Most single speeds whose roots one :class:`CharacteristicPolynomial` remembers (then it forgets them all)."""

_SCALAR_POINTS = 16
"""Up to this many speeds, the generated coefficients are evaluated point by point on Python numbers
(``*_scalar``, ~10 us a point) instead of on arrays (~150 us a call, whatever its size up to ~100)."""

S_BELOW_1, S_ABOVE_1, S_ZERO, S_INF = range(4)
"""Kinds of stiffness ratio for :func:`combine_s`: ``0 < s <= 1``, ``s > 1``, ``s = 0``, ``s = inf``."""


def s_kind(s) -> np.ndarray:
    """The kind of each stiffness ratio ``s`` (:data:`S_BELOW_1` ... :data:`S_INF`), same shape.

    Parameters
    ----------
    s : float or array_like
        Stiffness ratios ``s >= 0`` (``inf`` allowed), eq. 31.
    """
    s = np.asarray(s, dtype=float)
    return np.select([np.isinf(s), s == 0.0, s > 1.0], [S_INF, S_ZERO, S_ABOVE_1], S_BELOW_1)


def pad_degree(c: np.ndarray, degree: int, axis: int = -1) -> np.ndarray:
    """``c`` with leading zero coefficients along ``axis`` (highest power first), ``degree + 1`` in all.

    Parameters
    ----------
    c : ndarray
        Coefficients, highest power first along ``axis``.
    degree : int
        Degree to pad to (``c`` is returned as is when it has that many coefficients or more).
    axis : int
        Axis of the coefficients.
    """
    pad = degree + 1 - c.shape[axis]
    if pad <= 0:
        return c
    shape = list(c.shape)
    shape[axis] = degree + 1
    out = np.zeros(shape, dtype=c.dtype)  # np.pad's result, without its per-call overhead
    index = [slice(None)] * c.ndim
    index[axis] = slice(pad, None)
    out[tuple(index)] = c
    return out


def combine_s(parts: tuple[np.ndarray, np.ndarray], s, kind: int | None = None, axis: int = -1) -> np.ndarray:
    """``D0 + s D1`` (eq. 31 is affine in ``s``) from its two parts, exact at ``s = 0`` and ``s = inf``.

    ``s = 0`` gives ``D0`` and ``s = inf`` gives ``D1`` (each of its own
    degree); ``s > 1`` gives ``D1 + D0 / s`` so that no coefficient
    overflows; otherwise ``D0 + s D1`` (module notes).  Used by
    :class:`CharacteristicPolynomial` for one rotor and by
    :mod:`coleman.core.batch_polynomials` for many.

    Parameters
    ----------
    parts : (ndarray, ndarray)
        ``D0`` and ``D1``, coefficients highest power first along ``axis``.
    s : float or ndarray
        Stiffness ratio(s), broadcastable against the parts (e.g. shape
        ``(R, 1)`` for rows of coefficients), all of one :func:`s_kind`.
    kind : int, optional
        Their :func:`s_kind`, when the caller has it.
    axis : int
        Axis of the coefficients.

    Returns
    -------
    ndarray
    """
    c0, c1 = parts
    if kind is None:
        kinds = np.unique(s_kind(s))
        if kinds.size != 1:
            raise ValueError("combine_s needs stiffness ratios of one kind (group them by s_kind)")
        kind = int(kinds[0])
    if kind == S_INF:
        return c1
    if kind == S_ZERO:
        return c0
    deg = max(c0.shape[axis], c1.shape[axis]) - 1
    c0, c1 = pad_degree(c0, deg, axis), pad_degree(c1, deg, axis)
    if kind == S_ABOVE_1:
        return c1 + c0 / s
    return c0 + s * c1


def structural_zeros(c: np.ndarray) -> np.ndarray:
    """Number of trailing coefficients that are exactly zero at every probe speed (structural zero roots).

    Parameters
    ----------
    c : ndarray, shape (..., P, d + 1)
        Coefficients at ``P`` probe speeds (``omega = 1, 2``), highest power first.

    Returns
    -------
    ndarray of int, shape (...)
        The count, at most ``d`` (the leading coefficient is never removed).
    """
    zero = np.all(c == 0, axis=-2)[..., ::-1]  # trailing first
    return np.minimum(np.cumprod(zero, axis=-1).sum(axis=-1), c.shape[-1] - 1)


def deflate(c: np.ndarray, k: int) -> np.ndarray:
    """Coefficients ``c`` (highest power first) with ``k`` zero roots removed and a unit leading term.

    Parameters
    ----------
    c : ndarray, shape (..., d + 1)
        Coefficients, highest power first.
    k : int
        Structural zero roots (:func:`structural_zeros`).
    """
    if k:
        c = c[..., : c.shape[-1] - k]
    return c / c[..., :1]


class _DeflatedRoots:
    """Roots of a characteristic polynomial with its structural zero roots deflated, from its
    ``coefficients(omega)`` (:class:`CharacteristicPolynomial`, :class:`~coleman.core.airframe.ModalPolynomial`)."""

    @cached_property
    def deflation(self) -> int:
        """Number of roots at exactly ``0`` removed (neutral rigid-body modes)."""
        return int(structural_zeros(self.coefficients(np.array([1.0, 2.0]))))

    def reduced_coefficients(self, omega) -> np.ndarray:
        """Coefficients with structural zero roots deflated and unit leading term."""
        return deflate(self.coefficients(omega), self.deflation)

    def own_roots(self, omega) -> np.ndarray:
        """Roots of :meth:`reduced_coefficients` at each speed, ``(len(omega), degree)``: the polynomial that
        ``evaluate`` uses (eq. 32 alone on an isotropic pylon)."""
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        return batched_roots(self.reduced_coefficients(omega))

    def with_mirrors(self, own: np.ndarray) -> np.ndarray:
        """All the roots (:meth:`roots`) from :meth:`own_roots` ``own``: on an isotropic pylon (:attr:`mirrored`)
        eq. 32's roots ``w`` and their mirrors ``-conj(w)``, otherwise ``own`` itself."""
        return np.concatenate([own, -np.conj(own)], axis=-1) if self.mirrored else own


@dataclass(frozen=True)
class CharacteristicPolynomial(_DeflatedRoots):
    """The characteristic polynomial of one :class:`~coleman.rotor.nondimensional.Rotor`.

    Attributes
    ----------
    rotor : Rotor
    frame : {"fixed", "rotating"}
        The frame in which the polynomial's variable is measured.
    """

    rotor: Rotor

    @property
    def frame(self) -> str:
        return "fixed" if self.rotor.blades >= 3 else "rotating"

    @property
    def mirrored(self) -> bool:
        """``True`` when only eq. 32 is solved and its mirror roots appended."""
        return self.rotor.blades >= 3 and self.rotor.isotropic

    @cached_property
    def _s_kind(self) -> int:
        return int(s_kind(self.rotor.s))

    def combine_s(self, parts: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
        """``D0 + s D1`` from the two parts, exactly at ``s = 0`` and ``s = inf`` (see module notes)."""
        return combine_s(parts, self.rotor.s, self._s_kind)

    def _args(self, omega):
        r = self.rotor
        if self.frame == "fixed" and not self.mirrored:
            return (omega, r.A1, r.A2, r.A3, r.mu, r.lambda_x, r.lambda_y, r.lambda_beta, r.lambda_a)
        return (omega, r.A1, r.A2, r.A3, r.lambda_x, r.lambda_beta, r.lambda_a)

    @property
    def _generated_name(self) -> str:
        if self.mirrored:
            return "isotropic"
        return "fixed_frame" if self.frame == "fixed" else f"rotating_{self.rotor.blades}"

    @cached_property
    def _scalar_rest(self) -> tuple[float, ...]:
        return tuple(float(a) for a in self._args(0.0)[1:])

    @cached_property
    def _memo(self) -> dict:
        # the coefficients at the last large speed array of each kind (a grid is evaluated by the
        # tracking, the verdict and the sub-grid search); read-only, so no caller can change them
        return {}

    def _generated(self, omega, suffix: str) -> np.ndarray:
        omega = np.asarray(omega, dtype=float)
        if omega.size > _SCALAR_POINTS:
            key = omega.tobytes()
            hit = self._memo.get(suffix)
            if hit is not None and hit[0] == key and hit[1].shape[:-1] == omega.shape:
                return hit[1]
            out = self._extended(hit[2], hit[1], omega, suffix) if hit is not None and hit[2] is not None else None
            if out is None:
                out = self._generated_array(omega, suffix)
            out.setflags(write=False)
            increasing = omega.ndim == 1 and bool(np.all(omega[1:] > omega[:-1]))
            self._memo[suffix] = (key, out, omega.copy() if increasing else None)
            return out
        return self._generated_array(omega, suffix)

    def _extended(self, known: np.ndarray, values: np.ndarray, omega: np.ndarray, suffix: str) -> np.ndarray | None:
        """The coefficients at ``omega`` (1-d) from those at the increasing speeds ``known``, computed only at
        the few speeds not among them (a refined grid: the bisection and range-end speeds); ``None`` when
        more than a few are new."""
        if omega.ndim != 1:
            return None
        pos = np.minimum(np.searchsorted(known, omega), known.size - 1)
        new = known[pos] != omega
        count = int(np.count_nonzero(new))
        if count > _SCALAR_POINTS:
            return None
        out = values[pos]
        if count:
            fresh = self._generated_array(omega[new], suffix)
            if fresh.shape[-1] != out.shape[-1]:
                return None
            out[new] = fresh
        return out

    def _generated_array(self, omega: np.ndarray, suffix: str) -> np.ndarray:
        parts = None
        if 0 < omega.size <= _SCALAR_POINTS:  # root-finding steps: the generated code on Python numbers
            fn = getattr(gen, self._generated_name + suffix + "_scalar")
            rest = self._scalar_rest
            try:
                each = [fn(w, *rest) for w in omega.ravel().tolist()]
                parts = tuple(np.array(p, dtype=complex).reshape(omega.shape + (-1,)) for p in zip(*each))
            except OverflowError:  # a speed so large (a diverging Newton step) that a power overflows
                parts = None
        if parts is None:  # on arrays, an overflow gives inf (the callers' tests for finite values catch it)
            with np.errstate(over="ignore", invalid="ignore"):
                parts = getattr(gen, self._generated_name + suffix)(*self._args(omega))
        return self.combine_s(parts) if len(parts) == 2 else parts[0]

    def _scalar_coefficients(self, omega: float, suffix: str = "") -> list | None:
        """:meth:`coefficients` (``suffix=""``) or :meth:`coefficients_domega` (``"_domega"``) at one speed as
        Python numbers, by the ``*_scalar`` twins and :func:`combine_s`'s arithmetic; ``None`` where a power
        overflows (a diverging Newton step: the array path gives its inf and nan)."""
        fn = getattr(gen, self._generated_name + suffix + "_scalar")
        try:
            parts = fn(omega, *self._scalar_rest)
        except OverflowError:
            return None
        kind, s = self._s_kind, float(self.rotor.s)
        if len(parts) == 1 or kind == S_ZERO:
            return list(parts[0])
        if kind == S_INF:
            return list(parts[1])
        c0, c1 = list(parts[0]), list(parts[1])
        n = max(len(c0), len(c1))
        c0, c1 = [0.0] * (n - len(c0)) + c0, [0.0] * (n - len(c1)) + c1
        return [b + a / s for a, b in zip(c0, c1)] if kind == S_ABOVE_1 else [a + s * b for a, b in zip(c0, c1)]

    def _coefficients_one(self, omega: float) -> list:
        """:meth:`reduced_coefficients` at one speed as Python numbers (to rounding; Newton steps that
        follow one root)."""
        c = self._scalar_coefficients(omega)
        if c is None:
            return [complex(v) for v in self.reduced_coefficients(np.array([omega]))[0]]
        k = self.deflation
        if k:
            c = c[: len(c) - k]
        lead = c[0]
        return [complex(v) / lead for v in c]

    def own_roots(self, omega) -> np.ndarray:
        """Roots of :meth:`reduced_coefficients` at each speed, ``(len(omega), degree)`` (see
        :meth:`_DeflatedRoots.own_roots`); one speed takes a short path with the same arithmetic."""
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        if omega.shape != (1,):
            c = self.reduced_coefficients(omega)
            return _anchored_roots(c) if omega.ndim == 1 and omega.size >= _ANCHORED_POINTS else batched_roots(c)
        # one speed is often asked again (a range end's bracket, its certificate, its crossing root)
        key = float(omega[0])
        seen = self._memo.setdefault("own_roots", {})
        hit = seen.get(key)
        if hit is None:
            if len(seen) >= _ONE_SPEED_MEMO:
                seen.clear()
            hit = seen[key] = self._own_roots_one(key)
            hit.setflags(write=False)
        return hit.copy()

    def _own_roots_one(self, omega: float) -> np.ndarray:
        c = self._generated_array(np.array([omega]), "")[0]  # the scalar twins, or the arrays' inf on overflow
        k = self.deflation
        if k:
            c = c[: c.size - k]
        return _roots_one(c / c[:1])

    def coefficients(self, omega) -> np.ndarray:
        """Coefficients at rotor speed(s) ``omega``, shape ``omega.shape + (d + 1,)``."""
        return self._generated(omega, "")

    def coefficients_domega(self, omega) -> np.ndarray:
        """``d/d omega`` of :meth:`coefficients`, same layout."""
        return self._generated(omega, "_domega")

    def coefficients_dparams(self, omega) -> dict[str, np.ndarray]:
        """``d/d p`` of :meth:`coefficients` for every parameter ``p`` (``n >= 3``; same layout).

        On an isotropic pylon ``lambda_x`` stands for the common pylon damping
        (``lambda_y = lambda_x``) and ``s``, ``mu`` are not varied.  ``s`` is
        absent at the exact limits ``s = 0`` and ``s = inf``.
        """
        if self.frame != "fixed":
            raise ValueError("parameter derivatives are generated for n >= 3 blades")
        omega = np.asarray(omega, dtype=float)
        if self.mirrored:
            parts = gen.isotropic_dparams(*self._args(omega))
            return dict(zip(("A1", "A2", "A3", "lambda_x", "lambda_beta", "lambda_a"), parts))
        parts = gen.fixed_frame_dparams(*self._args(omega))
        names = ("A1", "A2", "A3", "mu", "lambda_x", "lambda_y", "lambda_beta", "lambda_a")
        out = {n: self.combine_s((parts[2 * k], parts[2 * k + 1])) for k, n in enumerate(names)}
        s = self.rotor.s
        if 0.0 < s < math.inf:
            d0, d1 = gen.fixed_frame(*self._args(omega))
            deg = d0.shape[-1] - 1
            out["s"] = -pad_degree(d0, deg) / s**2 if s > 1.0 else pad_degree(d1, deg)
        return out


    def roots(self, omega) -> np.ndarray:
        """Whirl speeds at each ``omega`` in this polynomial's own frame, ``(N, d)``.

        All roots of eq. 31 (or of the rotating-frame determinant), including
        the mirror roots of eq. 32 on an isotropic pylon.
        """
        return self.with_mirrors(self.own_roots(omega))

    @property
    def degree(self) -> int:
        """Number of roots :meth:`roots` returns (structural zero roots deflated)."""
        return self.roots(np.array([1.0])).shape[-1]

    def evaluate(self, w, omega, *, dw: int = 0, domega: bool = False) -> np.ndarray:
        """``P``, ``P_w``, ``P_ww`` (``dw``) or their ``omega``-derivative at ``(w, omega)``.

        ``P`` is eq. 32 on an isotropic pylon: a root of its mirror is found
        as the mirror of a root of ``P``.

        Parameters
        ----------
        w : complex or array_like
            Whirl speed in this polynomial's own frame (:attr:`frame`).
        omega : float or array_like
            Rotor speed(s) in units of ``w_r``.
        dw : int
            Order of the derivative in ``w`` (0 gives ``P``).
        domega : bool
            Also differentiate once in ``omega``.

        Returns
        -------
        ndarray of complex
            Broadcast over ``w`` and ``omega``.
        """
        c = self.coefficients_domega(omega) if domega else self.coefficients(omega)
        for _ in range(dw):
            c = polyder(c)
        return polyval(c, w)

    def _derivatives(self, w, omega, second: bool = True) -> tuple:
        """``P``, ``P_w``, ``P_ww``, ``P_omega``, ``P_w omega`` at one point (the Newton steps of the range
        ends): :meth:`evaluate`'s arithmetic, the coefficients computed once (``P_ww``, ``P_w omega``
        are ``None`` unless ``second``)."""
        if np.ndim(w) == 0 and np.ndim(omega) == 0:  # one point: the same arithmetic on Python numbers
            c = self._scalar_coefficients(float(omega))
            dc = self._scalar_coefficients(float(omega), "_domega")
            if c is not None and dc is not None:
                w = complex(w)
                d = len(c) - 1
                cw = [a * (d - k) for k, a in enumerate(c[:-1])]
                dcw = [a * (len(dc) - 1 - k) for k, a in enumerate(dc[:-1])]
                if not second:
                    return _horner(c, w), _horner(cw, w), None, _horner(dc, w), None
                cww = [a * (d - 1 - k) for k, a in enumerate(cw[:-1])]
                return _horner(c, w), _horner(cw, w), _horner(cww, w), _horner(dc, w), _horner(dcw, w)
        c = self.coefficients(omega)
        dc = self.coefficients_domega(omega)
        cw = polyder(c)
        if not second:
            return polyval(c, w), polyval(cw, w), None, polyval(dc, w), None
        return polyval(c, w), polyval(cw, w), polyval(polyder(cw), w), polyval(dc, w), polyval(polyder(dc), w)

    # --- static polynomials in omega (undamped) ---------------------------------

    def shaft_critical_polynomial(self) -> np.ndarray:
        """Undamped determinant at ``w_a = 0`` as a polynomial in ``omega`` (highest first).

        For ``n >= 3`` on an isotropic pylon only the forward factor of eq. 32 is
        used, ``(1 - omega^2) nu^2 - A3 omega^4`` (eq. 39): unbalance does not
        excite the backward whirl there.  On an anisotropic pylon, forward and
        backward whirl couple and every root of eq. 31 at ``w_f = omega`` is a
        shaft-critical speed.
        """
        r = self.rotor
        if r.blades <= 2:
            fn = gen.shaft_critical_1 if r.blades == 1 else gen.shaft_critical_2
            return np.real(fn(r.A1, r.A2, r.A3)[0])
        if r.isotropic:
            return np.real(gen.shaft_critical_isotropic(r.A1, r.A2, r.A3)[0])
        return np.real(self.combine_s(gen.shaft_critical(r.A1, r.A2, r.A3, r.mu)))

    def point_e_polynomial(self) -> np.ndarray:
        """Undamped eq. 31 at ``w_f = 0`` as a polynomial in ``omega`` (point E, Fig. 2)."""
        r = self.rotor
        if r.blades <= 2:
            raise ValueError("point E is defined for n >= 3 in the fixed frame")
        if self.mirrored:
            return np.real(gen.point_e_isotropic(r.A1, r.A2, r.A3)[0])
        return np.real(self.combine_s(gen.point_e(r.A1, r.A2, r.A3, r.mu)))
