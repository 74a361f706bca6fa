"""Which arithmetic runs the compiled-or-vectorised paths: numba when it is installed, numpy otherwise.

Two paths have a numba kernel beside their numpy reference: the Bairstow march of
:func:`coleman.core.batch.growth_rates` (:mod:`coleman.core._batch_kernel`), which reads
``COLEMAN_ROOTS_ENGINE``, and the drillstring integrator (:mod:`coleman.drillstring._kernel`), which reads
``COLEMAN_DRILLSTRING_ENGINE``.  :func:`resolve_engine` is the one rule for both.  Numba costs each process
about 0.3 s to import and 0.5 s to load the compiled code from its cache (a first compilation, once per
installation, about 6 s), so ``"auto"`` takes it only for work that repays that: every drillstring run, and
a batch call of at least :data:`coleman.core.batch_growth.COMPILED_POINTS` points (decided by the call, not
by what the process ran before, so that results do not depend on where they are computed).  Finding numba
does not import it (``import coleman`` stays light): that happens on a kernel's first use.
"""

from __future__ import annotations

import importlib.util
import os

from ..errors import ParameterError

__all__ = ["ENGINES", "resolve_engine"]

ENGINES = ("auto", "numba", "numpy")
"""Accepted engines: numba when installed (``"auto"``), numba (an error without it), or numpy."""


def resolve_engine(engine: str | None, variable: str, *, worth_it: bool = True) -> str:
    """The engine that runs: ``"numba"`` or ``"numpy"``.

    Parameters
    ----------
    engine : {"auto", "numba", "numpy"} or None
        ``None`` reads the environment variable ``variable`` (unset or empty: ``"auto"``).  ``"auto"`` is
        numba when ``numba`` can be found (the ``fast`` extra), numpy otherwise; ``"numba"`` without numba
        installed is an error.
    variable : str
        The environment variable of the path (named in the error when its value is not an engine).
    worth_it : bool
        Whether the work repays numba's start-up (module notes): ``"auto"`` is numpy when it does not.

    Returns
    -------
    str
    """
    name = "engine"
    if engine is None:
        name, engine = variable, os.environ.get(variable, "auto") or "auto"
    if engine not in ENGINES:
        raise ParameterError(name, engine, f"must be one of {', '.join(ENGINES)}")
    if engine == "numpy" or (engine == "auto" and not worth_it):
        return "numpy"   # without looking for numba (about 60 us: the batch path asks on every call)
    found = importlib.util.find_spec("numba") is not None
    if engine == "numba" and not found:
        raise ParameterError(name, engine, "numba is not installed (pip install 'coleman[fast]')")
    return "numba" if found else "numpy"
