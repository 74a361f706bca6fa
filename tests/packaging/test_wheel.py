"""The built wheel works without the source tree (issue 17): ``pytest -m wheel`` (run by ``.ci/run``).

Builds the wheel and the sdist with ``python -m build``, checks them with ``twine check``, installs the
wheel into a fresh virtual environment in a temporary folder (its dependencies from the package index),
and runs the installed command there, away from the repository: ``--version``, ``stability`` on the
report's worked example (the shaft-critical speed ``omega^2 = 0.779`` of its Fig. 4, read by the report
as 136 rpm), ``stability --example hammond`` and ``floquet --example one_damper_inoperative`` on the
rotor files shipped as package data, and ``charts`` into a temporary folder.  About two minutes.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import venv
from pathlib import Path

import pytest

import coleman

pytestmark = pytest.mark.wheel


def _run(cmd, cwd, **kw):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["MPLBACKEND"] = "Agg"
    proc = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True, timeout=900, **kw)
    assert proc.returncode == 0, f"{cmd}: exit {proc.returncode}\n{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    return proc.stdout


@pytest.fixture(scope="module")
def installed(tmp_path_factory, repo_root):
    tmp = tmp_path_factory.mktemp("wheel")
    dist = tmp / "dist"
    _run([sys.executable, "-m", "build", "--outdir", dist, repo_root], cwd=tmp)
    wheels, sdists = sorted(dist.glob("*.whl")), sorted(dist.glob("*.tar.gz"))
    assert len(wheels) == 1 and len(sdists) == 1, sorted(dist.iterdir())
    _run([sys.executable, "-m", "twine", "check", "--strict", wheels[0], sdists[0]], cwd=tmp)
    env_dir = tmp / "venv"
    venv.EnvBuilder(with_pip=True, clear=True).create(env_dir)
    bin_dir = env_dir / ("Scripts" if os.name == "nt" else "bin")
    _run([bin_dir / "python", "-m", "pip", "install", "-q", wheels[0]], cwd=tmp)
    work = tmp / "work"
    work.mkdir()
    return bin_dir, work


def test_installed_package_is_the_wheel(installed, repo_root):
    bin_dir, work = installed
    where = Path(_run([bin_dir / "python", "-c", "import coleman; print(coleman.__file__)"], cwd=work).strip())
    assert bin_dir.parent in where.parents and repo_root not in where.parents
    assert _run([bin_dir / "coleman", "--version"], cwd=work).strip() == f"coleman {coleman.__version__}"


def test_installed_command_analyses_the_worked_example(installed):
    bin_dir, work = installed
    out = json.loads(_run([bin_dir / "coleman", "stability", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1",
                           "--json"], cwd=work))
    assert [round(p["omega"] ** 2, 3) for p in out["shaft_critical"]] == [0.779]
    assert out["unstable_ranges"]


def test_shipped_rotor_files(installed):
    bin_dir, work = installed
    ham = json.loads(_run([bin_dir / "coleman", "stability", "--example", "hammond", "--json"], cwd=work))
    assert ham["shaft_critical"] and ham["unstable_ranges"] == []  # Hammond's dampers: stable on 100 .. 400 rpm
    one = json.loads(_run([bin_dir / "coleman", "floquet", "--example", "one_damper_inoperative", "--points", "21",
                           "--json"], cwd=work))
    assert one["unstable_ranges"]  # one lag damper inoperative: a self-excited range (14 CFR 27.663's case)


def test_installed_charts(installed):
    bin_dir, work = installed
    _run([bin_dir / "coleman", "charts", "--out", work / "charts", "--only", "4", "--format", "png,csv"], cwd=work)
    names = sorted(p.name for p in (work / "charts").iterdir())
    assert "fig04_chart_s1.png" in names and "fig04_chart_s1.csv" in names
