"""The notebooks are part of the product: every one runs headless, and every committed one is stripped.

Execution uses nbclient with a ``python3`` kernel that runs *this* interpreter
(a kernelspec written to a temporary ``JUPYTER_PATH``, so a user-level
``python3`` kernel pointing at another environment is not picked up), with the
repository on ``PYTHONPATH`` and the notebooks folder as working directory.
The tests skip, saying why, only when nbformat, nbclient or ipykernel are
missing (``python -m pip install -e ".[test]"`` installs them).
"""

from __future__ import annotations

import importlib.util
import json
import os
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NB_DIR = ROOT / "notebooks"
NOTEBOOKS = sorted(NB_DIR.glob("*.ipynb"))
TIMEOUT = 300
"""Seconds allowed per notebook (and per cell)."""
WIDGET_CELL_TIMEOUT = 30
"""Seconds allowed for a cell that creates widgets (it runs one dashboard update, about a second).

Executing a cell that opens widget comms, nbclient sometimes receives the
kernel's execute reply only when the cell's timeout expires, and then goes on
normally (jupyter/nbclient#312, open; seen here under CPU load with nbclient
0.11, jupyter_client 8.10, ipykernel 7.4).  A short timeout for those cells
bounds that stall; a genuine hang still fails the test.
"""

EXPECTED = {
    # notebook: strings its outputs must contain
    "01_theory_walkthrough.ipynb": ["omega^2 = 0.7790", "double roots at omega^2 = 1.6093, 4.8360",
                                    "| 136.8 | 136 |", "| 196.6 | 196 |", "| 340.9 | 342 |"],
    "02_interactive_explorer.ipynb": ["shaft-critical: omega = 0.8826 (omega^2 = 0.7790), 136.8 rpm",
                                      "worked example: update"],
    "05_rotorcraft_configurations.ipynb": ["damper 0-1 inoperative   [(195.75, 214.63)]",
                                           "spread over four (eq. D2) stable",
                                           "| 200.0 | -0.344875917 | -0.344875917 |",
                                           "unstable ranges [rpm]: [(122.1, 161.1), (334.2, 'beyond')]",
                                           "smallest threshold 1.792 deg at 180 rpm"],
    "06_shafts.ipynb": ["| 1 | 5866.74 | +30.4% |", "the shaft's band: 5866.7, 6829.4, 9139.9, 11791.0 rpm",
                        "| 8685.7 | 319.47 | 209.38 | 209.50 |",
                        "threshold speed 9395.02 rpm; whirl at onset 3757.86 rpm, whirl ratio 0.400"],
    "07_drillstring_backreaming.ipynb": ["first bending frequency 40.6 Hz = 2437 rpm", "chaotic/intermittent",
                                         "whirl: no contact", "(critical 2438 rpm)"],
}

MISSING = [m for m in ("nbformat", "nbclient", "ipykernel") if importlib.util.find_spec(m) is None]
needs_jupyter = pytest.mark.skipif(
    bool(MISSING), reason=f"notebook execution needs {', '.join(MISSING)} (python -m pip install -e '.[test]')")


def test_the_notebooks_are_there():
    names = {p.name for p in NOTEBOOKS}
    assert {"01_theory_walkthrough.ipynb", "02_interactive_explorer.ipynb"} <= names, names
    assert set(EXPECTED) <= names


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_committed_notebook_is_stripped(path):
    """No outputs, no execution counts, no saved widget state: the notebooks are committed clean."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    assert nb.get("nbformat") == 4, path.name
    dirty = [i for i, c in enumerate(nb["cells"]) if c["cell_type"] == "code"
             and (c.get("outputs") or c.get("execution_count") is not None)]
    assert not dirty, f"{path.name}: code cells {dirty} have outputs or execution counts (strip them)"
    assert "widgets" not in nb.get("metadata", {}), f"{path.name}: saved widget state in the metadata"
    assert nb["metadata"].get("kernelspec", {}).get("name") == "python3", path.name


@pytest.fixture(scope="module")
def kernel_env(tmp_path_factory):
    """A ``python3`` kernelspec for this interpreter, first on ``JUPYTER_PATH``; the repository on ``PYTHONPATH``."""
    base = tmp_path_factory.mktemp("jupyter")
    spec = base / "kernels" / "python3"
    spec.mkdir(parents=True)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (tests)",
        "language": "python",
    }), encoding="utf-8")
    env = {
        "JUPYTER_PATH": os.pathsep.join([str(base), *filter(None, [os.environ.get("JUPYTER_PATH")])]),
        "PYTHONPATH": os.pathsep.join([str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]),
        "MPLBACKEND": "module://matplotlib_inline.backend_inline",
    }
    saved = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    yield env
    for k, v in saved.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v


def _cell_timeout(cell) -> int:
    return WIDGET_CELL_TIMEOUT if "ipywidgets" in cell.get("source", "") else TIMEOUT


def _widget_outputs(nb) -> list:
    """Outputs captured by Output widgets (e.g. ``interactive_output``), from the saved widget state."""
    state = nb.metadata.get("widgets", {}).get("application/vnd.jupyter.widget-state+json", {}).get("state", {})
    return [o for m in state.values() if m.get("model_name") == "OutputModel"
            for o in m.get("state", {}).get("outputs", [])]


def _outputs(nb) -> list:
    return [o for c in nb.cells for o in c.get("outputs", [])] + _widget_outputs(nb)


def _text(outputs) -> str:
    parts = []
    for out in outputs:
        if out.get("output_type") == "stream":
            parts.append(out.get("text", ""))
        for key in ("text/plain", "text/markdown", "text/latex"):
            parts.append(str(out.get("data", {}).get(key, "")))
    return "\n".join(parts)


@needs_jupyter
@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_executes_headless(path, kernel_env):
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=TIMEOUT, kernel_name="python3", allow_errors=False,
                            timeout_func=_cell_timeout, resources={"metadata": {"path": str(NB_DIR)}})
    t0 = time.perf_counter()
    client.execute()          # raises CellExecutionError on the first failing cell
    elapsed = time.perf_counter() - t0
    assert elapsed < TIMEOUT, f"{path.name} took {elapsed:.0f} s"
    outputs = _outputs(nb)
    errors = [o for o in outputs if o.get("output_type") == "error"]
    assert not errors, errors
    text = _text(outputs)
    for needle in EXPECTED.get(path.name, []):
        assert needle in text, f"{path.name}: expected {needle!r} in the outputs"
    assert "Traceback" not in text, f"{path.name}: a traceback in the outputs"
    if path.name == "02_interactive_explorer.ipynb" and importlib.util.find_spec("ipywidgets"):
        # headless, interactive_output still calls the update once; its output lands in the widget state
        captured = _text(_widget_outputs(nb))
        assert "136.8 rpm" in captured and "update:" in captured, captured[:500]
        assert "not analysed" not in captured
