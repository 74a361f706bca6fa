"""Characteristic-polynomial coefficients as polynomials in the rotor speed, per rotor.

The generated functions of :mod:`coleman._generated.polynomials` give the
coefficients of eqs. 31, 32, 33 and 38 at given speeds ``omega``.  Their
entries are polynomials in ``omega`` whose coefficients depend only on the
rotor.  :func:`omega_tables` runs the *same* generated code once per group of
rotors, with ``omega`` replaced by the indeterminate of a small polynomial
ring (arrays of coefficients, one row per rotor), so that a batch evaluates
the characteristic polynomial at a point by a short Horner scheme in
``omega`` instead of re-running the whole generated expression at every
point (about 5 us per point for eq. 31).  No sympy is involved: the
generated function is re-bound to a namespace in which ``zeros``,
``broadcast`` and ``stack`` understand the ring elements.
"""

from __future__ import annotations

import types
from typing import Callable

import numpy as np

__all__ = ["OmegaSeries", "omega_tables"]


class OmegaSeries:
    """Polynomials in ``omega``, one per rotor: ``coef[r, j]`` multiplies ``omega**j``.

    Supports ``+``, ``-``, ``*`` and non-negative integer powers with other
    series, scalars and per-rotor arrays of shape ``(R,)``.
    """

    __array_ufunc__ = None  # ndarray (op) OmegaSeries defers to our reflected operators

    def __init__(self, coef: np.ndarray):
        self.coef = coef

    @staticmethod
    def _lift(x, R: int) -> np.ndarray:
        if isinstance(x, OmegaSeries):
            return x.coef
        a = np.asarray(x, dtype=complex)  # a scalar or one value per rotor: a column that broadcasts to R rows
        return a.reshape(-1, 1) if a.ndim else a.reshape(1, 1)

    def __add__(self, other):
        a, b = self.coef, self._lift(other, self.coef.shape[0])
        if a.shape[1] == b.shape[1]:
            return OmegaSeries(a + b)
        if a.shape[1] < b.shape[1]:
            a, b = b, a
        out = np.array(a, dtype=complex)  # the longer one; the other added to its leading columns
        out[:, : b.shape[1]] += b
        return OmegaSeries(out)

    __radd__ = __add__

    def __neg__(self):
        return OmegaSeries(-self.coef)

    def __sub__(self, other):
        return self + (-other if isinstance(other, OmegaSeries) else -np.asarray(other))

    def __rsub__(self, other):
        return (-self) + other

    def __mul__(self, other):
        a, b = self.coef, self._lift(other, self.coef.shape[0])
        if b.shape[1] == 1:
            return OmegaSeries(a * b)
        if a.shape[1] == 1:
            return OmegaSeries(b * a)
        out = np.zeros((a.shape[0], a.shape[1] + b.shape[1] - 1), dtype=complex)
        for i in range(a.shape[1]):
            out[:, i: i + b.shape[1]] += a[:, i: i + 1] * b
        return OmegaSeries(out)

    __rmul__ = __mul__

    def __pow__(self, k: int):
        if not isinstance(k, int) or k < 0:
            raise ValueError("OmegaSeries supports non-negative integer powers only")
        out = OmegaSeries(np.ones((self.coef.shape[0], 1), dtype=complex))
        for _ in range(k):
            out = out * self
        return out


class _Shape:
    def __init__(self, shape):
        self.shape = shape


def _ns(R: int) -> types.SimpleNamespace:
    def broadcast(*args):
        return _Shape((R,))

    def zeros(shape, dtype=complex):
        return np.zeros(shape, dtype=dtype)

    def stack(items, axis=-1):
        cols = [OmegaSeries._lift(x, R) for x in items]
        K = max(c.shape[1] for c in cols)
        out = np.zeros((R, len(cols), K), dtype=complex)
        for k, c in enumerate(cols):
            out[:, k, : c.shape[1]] = c
        return out

    return types.SimpleNamespace(broadcast=broadcast, zeros=zeros, stack=stack)


def omega_tables(fn: Callable, *params: np.ndarray) -> tuple[np.ndarray, ...]:
    """Coefficient tables of a generated polynomial function as polynomials in ``omega``.

    Parameters
    ----------
    fn : callable
        A function of :mod:`coleman._generated.polynomials` whose first
        argument is ``omega`` (e.g. ``fixed_frame``, eq. 31).
    *params : ndarray, shape (R,)
        Its remaining arguments, one value per rotor.

    Returns
    -------
    tuple of ndarray, shape (R, d + 1, K), complex
        One table per returned part: ``T[r, k, j]`` is the coefficient of
        ``omega**j`` in the ``k``-th polynomial coefficient (highest power of
        the whirl speed first), so that ``fn(omega, ...)[i][r, k] ==
        sum_j T[r, k, j] omega**j`` up to rounding.

    Examples
    --------
    >>> import numpy as np
    >>> from coleman._generated import polynomials as gen
    >>> p = [np.array([v]) for v in (0.07, 0.22, 0.1, 0.0, 0.0, 0.0)]
    >>> (T,) = omega_tables(gen.isotropic, *p)
    >>> direct = gen.isotropic(1.3, *p)[0][0]
    >>> bool(np.allclose(T[0] @ 1.3 ** np.arange(T.shape[2]), direct, rtol=1e-14, atol=1e-15))
    True
    """
    params = [np.asarray(p, dtype=float) for p in params]
    R = params[0].shape[0]
    g = types.FunctionType(fn.__code__, {"_np": _ns(R)}, fn.__name__)
    omega = OmegaSeries(np.tile(np.array([[0.0, 1.0]], dtype=complex), (R, 1)))
    return tuple(g(omega, *params))
