"""The rotors of a batch that need Floquet analysis: the routine the batch entry points receive.

One or two blades on an anisotropic pylon (:attr:`RotorBatch.floquet
<coleman.core.rotor_batch.RotorBatch.floquet>`) have periodic coefficients;
:func:`coleman.core.batch.stability` and :func:`coleman.core.batch.verdicts`
never answer them with a constant-coefficient result.  Their growth rates
come from a routine ``floquet(row, omega) -> growth`` that the core does not
import: the layers contract (``pyproject.toml``) puts :mod:`coleman.floquet`
above :mod:`coleman.core`.  The caller passes it (the ``floquet`` argument),
or the default registered with :func:`use_floquet` is taken: the package
root :mod:`coleman`, the one module above every layer, registers
:func:`coleman.floquet.batch_rows.floquet_growth` (imported on first use)
when it is imported, so ``from coleman.core.batch import stability`` answers
Floquet rows by default.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Callable

from ..errors import FloquetRequired, ParameterError

if TYPE_CHECKING:  # numpy and the batch are loaded by the batch entry points, not by registering
    import numpy as np

    from .rotor_batch import RotorBatch

__all__ = ["use_floquet", "default_floquet", "floquet_rows"]

_DEFAULT: list[Callable] = []


def use_floquet(fn: Callable) -> None:
    """Make ``fn(row, omega) -> growth`` the default Floquet routine of the batch entry points.

    Parameters
    ----------
    fn : callable
        ``fn(row, omega)``, with ``row`` a rotor's parameters
        (:meth:`~coleman.core.rotor_batch.RotorBatch.row`) and ``omega`` a 1-D
        array of speeds, returns ``max(-Im w)`` per ``w_r`` at each speed.
    """
    if not callable(fn):
        raise ParameterError("fn", fn, "must be a callable floquet(row, omega)")
    _DEFAULT[:] = [fn]


def default_floquet() -> Callable | None:
    """The routine registered by :func:`use_floquet` (``None`` when there is none)."""
    return _DEFAULT[0] if _DEFAULT else None


def _required(batch: RotorBatch, why: str) -> FloquetRequired:
    r = batch.row(0)
    return FloquetRequired(
        f"{len(batch)} rotor(s) have 1 or 2 blades on an anisotropic pylon (first: blades={r['blades']}, "
        f"s={r['s']:g}, mu={r['mu']:g}, lambda_x={r['lambda_x']:g}, lambda_y={r['lambda_y']:g}); their "
        f"coefficients are periodic and Floquet analysis is needed ({why})")


def floquet_rows(batch: RotorBatch, om: np.ndarray, floquet) -> np.ndarray:
    """Growth rates of rotors that all need Floquet analysis, one rotor at a time.

    Parameters
    ----------
    batch : RotorBatch
        The rotors.
    om : ndarray, shape (R, S)
        Their speeds.
    floquet : None, True, False or callable
        As in :func:`coleman.core.batch.stability`: ``None`` or ``True``, the
        default routine (:func:`default_floquet`); ``False`` raises
        :class:`~coleman.errors.FloquetRequired`; a callable is used.

    Returns
    -------
    ndarray, shape (R, S)
    """
    if floquet is False:
        raise _required(batch, "floquet=False was given")
    fn = default_floquet() if floquet is None or floquet is True else floquet
    if fn is None:
        raise _required(batch, "no Floquet routine is registered; pass floquet=coleman.floquet.batch_rows."
                        "floquet_growth")
    if not callable(fn):
        raise ParameterError("floquet", floquet, "must be None, True, False or a callable floquet(row, omega)")
    import numpy as np

    growth = np.empty(om.shape)
    for i in range(len(batch)):
        g = np.asarray(fn(batch.row(i), np.array(om[i])), dtype=float)
        if g.shape != (om.shape[1],):
            raise ValueError(f"floquet returned shape {g.shape}, expected ({om.shape[1]},)")
        growth[i] = g
    return growth
