"""Parameter uncertainty as data: uncertain parameters, their box and distributions, in SI.

:class:`Uncertain` is one rotor parameter (a
:class:`~coleman.rotor.physical.PhysicalRotor` field) with an interval (the
worst-case box) and a distribution truncated to it (for Monte Carlo);
:class:`UncertaintySpec` holds them with the sampling settings.  The file that
describes them is read by :mod:`coleman.io.uncertainty_file`
(:func:`~coleman.io.uncertainty_file.load_uncertainty`).

:func:`nondimensional` reduces many variants of a rotor at once through the
reduction of :mod:`coleman.rotor.reduction`; :func:`physical_growth` gives
their growth rates at physical speeds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..rotor.physical import PhysicalRotor
from ..rotor.reduction import reduce, valid

__all__ = ["Uncertain", "UncertaintySpec", "nondimensional", "physical_growth", "DISTRIBUTIONS"]

#: Distributions an :class:`Uncertain` parameter may have.
DISTRIBUTIONS = ("uniform", "normal", "lognormal")


@dataclass(frozen=True)
class Uncertain:
    """One uncertain parameter.

    Attributes
    ----------
    name : str
        Rotor-file key (a :class:`~coleman.rotor.physical.PhysicalRotor` field).
    nominal : float
        Its value in the rotor file (SI).
    lo, hi : float
        The interval (SI), ``lo <= hi``.
    distribution : {"uniform", "normal", "lognormal"}
    a, b : float
        Distribution parameters: ``mean, std`` (normal), ``log(median), sigma``
        (lognormal); unused for uniform.
    """

    name: str
    nominal: float
    lo: float
    hi: float
    distribution: str = "uniform"
    a: float = 0.0
    b: float = 0.0

    def from_unit(self, u: np.ndarray) -> np.ndarray:
        """Map uniform numbers ``u`` in ``[0, 1)`` to samples (inverse distribution function).

        Parameters
        ----------
        u : ndarray
            Uniform random numbers.

        Returns
        -------
        ndarray
            Samples in ``[lo, hi]``, SI.
        """
        if self.distribution == "uniform" or self.lo == self.hi:
            return self.lo + u * (self.hi - self.lo)
        from scipy.special import ndtr, ndtri

        if self.distribution == "normal":
            za, zb = (self.lo - self.a) / self.b, (self.hi - self.a) / self.b
            x = self.a + self.b * ndtri(ndtr(za) + u * (ndtr(zb) - ndtr(za)))
        else:
            za, zb = (math.log(self.lo) - self.a) / self.b, (math.log(self.hi) - self.a) / self.b
            x = np.exp(self.a + self.b * ndtri(ndtr(za) + u * (ndtr(zb) - ndtr(za))))
        return np.clip(x, self.lo, self.hi)

    def to_dict(self) -> dict:
        """Plain-dict form (SI values)."""
        d = {"name": self.name, "nominal": self.nominal, "interval": [self.lo, self.hi],
             "distribution": self.distribution}
        if self.distribution == "normal":
            d.update(mean=self.a, std=self.b)
        elif self.distribution == "lognormal":
            d.update(median=math.exp(self.a), sigma=self.b)
        return d


@dataclass(frozen=True)
class UncertaintySpec:
    """A loaded uncertainty file.

    Attributes
    ----------
    parameters : tuple of Uncertain
        In file order.
    seed : int
        Monte Carlo seed.
    samples : int
        Monte Carlo samples.
    speed_range : (float, float) or None
        Operating range in rad/s (``None``: use the rotor file's).
    points : int
        Speeds per sample on which instabilities are bracketed.
    """

    parameters: tuple[Uncertain, ...]
    seed: int = 0
    samples: int = 1000
    speed_range: tuple[float, float] | None = None
    points: int = 101

    @property
    def names(self) -> tuple[str, ...]:
        """Parameter names in file order."""
        return tuple(p.name for p in self.parameters)

    @property
    def bounds(self) -> np.ndarray:
        """The box, shape ``(k, 2)``, SI."""
        return np.array([[p.lo, p.hi] for p in self.parameters], dtype=float).reshape(-1, 2)

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` samples, shape ``(n, k)``, from one ``rng.random((n, k))`` draw.

        Parameters
        ----------
        rng : numpy.random.Generator
            Source of the uniform numbers.
        n : int
            Number of samples.
        """
        u = rng.random((n, len(self.parameters)))
        if not self.parameters:
            return u
        return np.stack([p.from_unit(u[:, j]) for j, p in enumerate(self.parameters)], axis=1)

    def to_dict(self) -> dict:
        """Plain-dict form (SI values)."""
        return {"seed": self.seed, "samples": self.samples,
                "range": None if self.speed_range is None else list(self.speed_range), "points": self.points,
                "parameters": [p.to_dict() for p in self.parameters]}


def nondimensional(rotor: PhysicalRotor, names, values: np.ndarray) -> tuple[dict, np.ndarray]:
    """Vectorised :meth:`PhysicalRotor.to_rotor` for many variants of one rotor (one reduction,
    :func:`coleman.rotor.reduction.reduce`; an invalid variant raises the error ``to_rotor`` raises for it).

    Parameters
    ----------
    rotor : PhysicalRotor
        The nominal rotor.
    names : sequence of str
        Fields that vary.
    values : ndarray, shape (N, k)
        Their values (SI), one row per variant.

    Returns
    -------
    params : dict of ndarray
        Nondimensional parameters (:data:`coleman.core.batch.PARAMETERS`), each ``(N,)``.
    w_r : ndarray, shape (N,)
        Reference frequency ``sqrt(K_x / M_x)`` of each variant, rad/s.
    """
    values = np.atleast_2d(np.asarray(values, dtype=float))
    N = values.shape[0]
    f = {k: np.full(N, float(v)) for k, v in rotor._fields().items() if v is not None}
    for j, k in enumerate(names):
        f[k] = values[:, j]
    with np.errstate(all="ignore"):
        params, wr = reduce(f, rotor.blades)
    bad = np.flatnonzero(~valid(f, params, wr))
    if bad.size:  # the scalar reduction names the field and the reason
        row = {k: float(v[bad[0]]) for k, v in f.items()}
        PhysicalRotor(blades=rotor.blades, **row).to_rotor()
        raise ParameterError(names[0] if len(names) else "rotor", values[bad[0]].tolist(),
                             "gives nondimensional parameters out of range")
    params["blades"] = np.full(N, rotor.blades)
    return params, wr


def physical_growth(rotor: PhysicalRotor, names, values: np.ndarray, speeds: np.ndarray, **kw):
    """Growth rates of rotor variants at physical speeds, in 1/s.

    Parameters
    ----------
    rotor : PhysicalRotor
        The nominal rotor.
    names : sequence of str
        Fields that vary.
    values : ndarray, shape (N, k)
        Their values (SI).
    speeds : ndarray, shape (S,) or (N, S)
        Rotor speeds, rad/s.
    **kw
        Passed to :func:`coleman.core.batch.stability` (``floquet``, ``chunk_points``).

    Returns
    -------
    sigma : ndarray, shape (N, S)
        Largest growth rate ``max(-Im w) w_r`` in 1/s.
    unstable : ndarray of bool, shape (N, S)
        The verdict (:func:`coleman.core.verdict.growth_tolerance`, nondimensional).
    params : dict of ndarray
        The nondimensional parameters of the variants.
    w_r : ndarray, shape (N,)
        Their reference frequencies, rad/s.
    """
    from ..core.batch import stability

    params, wr = nondimensional(rotor, names, values)
    sp = np.asarray(speeds, dtype=float)
    om = (sp[None, :] if sp.ndim == 1 else sp) / wr[:, None]
    res = stability(params, om, **kw)
    return res.growth * wr[:, None], res.unstable, params, wr
