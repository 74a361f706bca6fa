"""Shared test setup.

The tests mirror the package (``tests/core/`` for ``coleman/core/``, ...); the
ones about the whole project (layers, README, notebooks, docstrings, public API,
literature, hostile input) sit at the top.  ``tests/`` is put on ``sys.path`` so
that every test can ``from reference import ...`` (the independent reference
models in ``tests/reference/``).
"""

import importlib.util
import os
import sys
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent
if str(TESTS) not in sys.path:
    sys.path.insert(0, str(TESTS))


@pytest.fixture(scope="session")
def repo_root() -> Path:
    """The repository root (README.md, coleman/examples/, charts/)."""
    return ROOT


@pytest.fixture(scope="session")
def examples_dir() -> Path:
    """``coleman/examples/``: the rotor, uncertainty and identification files the README uses."""
    return ROOT / "coleman" / "examples"


@pytest.fixture
def cli_env() -> dict:
    """Environment for a ``python -m coleman.cli`` subprocess that imports this checkout."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])])
    return env


@pytest.fixture(params=["numpy", "numba"])
def engine(request) -> str:
    """Each engine of the paths with a compiled kernel (coleman.core.engine); numba only when installed
    (the optional ``fast`` extra: CI installs it), numpy, the reference, always."""
    if request.param == "numba" and importlib.util.find_spec("numba") is None:
        pytest.skip("numba is not installed (the optional 'fast' extra): only the numpy path can run")
    return request.param
