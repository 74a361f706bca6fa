"""Maps of the measures over speed x pull-out speed x stabilizer friction (docs/drillstring.md, "Outputs").

:func:`map_points` lays the grid out as a flat list of operating points (the friction varying fastest:
the order of :func:`numpy.meshgrid` with ``indexing="ij"``), :func:`map_chunk` integrates one slice of them
together (:func:`~coleman.drillstring.simulation.simulate_batch`; a module-level function, so that the
project's sweep machinery, :func:`coleman.uncertainty.executors.run_chunks`, can send it to other
processes or a dask cluster and resume a results file), and :func:`assemble` puts the chunks back into
a :class:`DrillstringMap`.  :func:`drillstring_map` does all three in this process.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..rotor.speed import speed_point
from .model import Drillstring
from .simulation import Measures, Settings, simulate_batch
from .whirl import WHIRL_CLASSES

__all__ = ["DrillstringMap", "map_points", "map_chunk", "assemble", "drillstring_map", "MAX_POINTS"]

MAX_POINTS = 20_000
"""Most points of one map."""


def map_points(speeds, pull_speeds, frictions) -> np.ndarray:
    """The grid ``speeds x pull_speeds x frictions`` as rows ``(speed, pull_speed, friction)``.

    Parameters
    ----------
    speeds : array_like
        Surface speeds [rad/s], > 0, at least one.
    pull_speeds : array_like
        Pull-out speeds [m/s], >= 0, at least one.
    frictions : array_like
        Stabilizer friction coefficients, >= 0, at least one.

    Returns
    -------
    ndarray (points, 3)
    """
    axes = []
    for name, v, lo in (("speed", speeds, "> 0"), ("pull_speed", pull_speeds, ">= 0"), ("friction", frictions, ">= 0")):
        a = np.atleast_1d(np.asarray(v, dtype=float))
        if a.size == 0:
            raise ParameterError(name, "[]", "the grid has no points")
        if not np.all(np.isfinite(a)) or (np.any(a <= 0) if lo == "> 0" else np.any(a < 0)):
            raise ParameterError(name, a.tolist()[:4], f"must be finite and {lo}")
        axes.append(a)
    n = axes[0].size * axes[1].size * axes[2].size
    if n > MAX_POINTS:
        raise ParameterError("points", n, f"a map has at most {MAX_POINTS} points")
    grid = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grid], axis=1)


def map_chunk(model: Drillstring, points: np.ndarray, settings: Settings) -> dict[str, np.ndarray]:
    """Integrate the operating ``points`` (rows of :func:`map_points`) together; flat result arrays.

    Parameters
    ----------
    model : Drillstring
    points : ndarray (n, 3)
    settings : Settings

    Returns
    -------
    dict of ndarray
        :meth:`Measures.to_arrays`.
    """
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    return simulate_batch(model, p[:, 0], p[:, 1], p[:, 2], settings=settings).to_arrays()


def assemble(chunks: list[dict], shape: tuple[int, int, int], speeds, pull_speeds, frictions,
             model: Drillstring, settings: Settings) -> "DrillstringMap":
    """The map from its chunk results, in chunk order.

    Parameters
    ----------
    chunks : list of dict
        From :func:`map_chunk` (a ``size`` entry, added by the sweep machinery, is ignored).
    shape : (int, int, int)
        ``(speeds, pull speeds, frictions)``.
    speeds, pull_speeds, frictions : array_like
        The axes.
    model : Drillstring
    settings : Settings

    Returns
    -------
    DrillstringMap
    """
    keys = [k for k in chunks[0] if k != "size"]
    flat = {k: np.concatenate([np.atleast_1d(c[k]) for c in chunks]) for k in keys}
    return DrillstringMap(np.asarray(speeds, float), np.asarray(pull_speeds, float), np.asarray(frictions, float),
                          Measures.from_arrays(flat), shape, model, settings)


@dataclass
class DrillstringMap:
    """The measures over speed x pull-out speed x friction (module docstring).

    Attributes
    ----------
    speeds, pull_speeds, frictions : ndarray
        The axes [rad/s], [m/s], [-].
    measures : Measures
        Flat, in :func:`map_points` order.
    shape : (int, int, int)
    model : Drillstring
    settings : Settings
    """

    speeds: np.ndarray
    pull_speeds: np.ndarray
    frictions: np.ndarray
    measures: Measures
    shape: tuple
    model: Drillstring
    settings: Settings

    def grid(self, name: str) -> np.ndarray:
        """A measure as an array ``(speeds, pull speeds, frictions)``.

        Parameters
        ----------
        name : str
            A :class:`Measures` attribute (``"acceleration_rms"``, ``"impulse"``, ``"whirl"``, ...).
        """
        return np.asarray(getattr(self.measures, name)).reshape(self.shape)

    def to_dict(self) -> dict:
        """JSON summary: the axes (speeds as speed points), each measure as nested lists, the class counts."""
        def clean(a):
            a = np.asarray(a, dtype=float)
            return np.where(np.isfinite(a), a, np.nan).tolist()

        out = {"speeds": [speed_point(w) for w in self.speeds],
               "pull_speeds": {"values": self.pull_speeds.tolist(), "unit": "m/s"},
               "stabilizer_frictions": self.frictions.tolist(),
               "shape": list(self.shape), "axes": ["speed", "pull_speed", "stabilizer_friction"],
               "settings": self.settings.to_dict(),
               "critical_speed": speed_point(self.model.natural_frequency),
               "whirl": self.grid("whirl").tolist(),
               "whirl_counts": {c: int(np.sum(self.measures.whirl == c)) for c in WHIRL_CLASSES},
               "acceleration_rms": {"values": clean(self.grid("acceleration_rms")), "unit": "omega^2 c_o",
                                    "of": "x1 (seed)"},
               "impulse": {"values": clean(self.grid("impulse")), "unit": "k c_o / omega"},
               "wall_contact_fraction": clean(self.grid("wall_contact")),
               "whirl_ratio": clean(self.grid("whirl_ratio")),
               "energy_closure_max": float(np.max(self.measures.energy_closure))}
        return _nan_to_none(out)

    def plot(self, quantity: str = "acceleration_rms", ax=None, *, friction: int = 0):
        """A map of ``quantity`` against speed [rpm] and pull-out speed [m/s] at one friction.

        Parameters
        ----------
        quantity : {"acceleration_rms", "impulse", "wall_contact", "whirl"}
        ax : matplotlib Axes, optional
        friction : int
            Index on the friction axis.

        Returns
        -------
        Axes
        """
        from ..plotting.drillstring import plot_map

        return plot_map(self, quantity, ax, friction=friction)


def _nan_to_none(v):
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, list):
        return [_nan_to_none(x) for x in v]
    if isinstance(v, dict):
        return {k: _nan_to_none(x) for k, x in v.items()}
    return v


def drillstring_map(model: Drillstring, speeds, pull_speeds=(0.0,), frictions=None, *,
                    settings: Settings | None = None) -> DrillstringMap:
    """The map over the grid, every point integrated together in this process (module docstring).

    Parameters
    ----------
    model : Drillstring
    speeds : array_like
        [rad/s].
    pull_speeds : array_like
        [m/s].
    frictions : array_like, optional
        Stabilizer friction coefficients (default the model's).
    settings : Settings, optional

    Returns
    -------
    DrillstringMap
    """
    settings = Settings() if settings is None else settings
    frictions = [model.stabilizer_friction] if frictions is None else frictions
    pts = map_points(speeds, pull_speeds, frictions)
    shape = (np.size(speeds), np.size(pull_speeds), np.size(frictions))
    return assemble([map_chunk(model, pts, settings)], shape, np.atleast_1d(speeds), np.atleast_1d(pull_speeds),
                    np.atleast_1d(frictions), model, settings)
