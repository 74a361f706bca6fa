"""The critical speed map: its branches against Prohl at a fixed stiffness, and both asymptotes."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from coleman.errors import ParameterError
from coleman.shaft import Bearing, Disc, Section, Shaft, critical_speed_map, critical_speeds

E, RHO = 2.1e11, 7850.0
EXAMPLES = Path(__file__).resolve().parents[2] / "coleman" / "examples"


def shaft():
    secs = [Section(0.1, 0.05, 0.0, E, RHO)] * 12
    return Shaft(secs, discs=(Disc(4, 15.0, 0.1, 0.12),), bearings=(Bearing(1, 1e7), Bearing(11, 1e7)))


def test_branches_asymptotes_and_rigid_body_modes():
    s = shaft()
    k = np.logspace(3, 13, 21)
    m = critical_speed_map(s, k, 20000.0, modes=3)
    # one column is Prohl at that stiffness
    one = critical_speeds(Shaft(s.sections, s.discs, (Bearing(1, k[10]), Bearing(11, k[10]))), 20000.0).speeds[:3]
    assert m.speeds[10] == pytest.approx(one, rel=1e-12)
    # stiff bearings: the rigid-bearing critical speeds
    assert m.speeds[-1, :2] == pytest.approx(m.rigid[:2], rel=1e-4)
    # soft bearings: two rigid-body branches rising as sqrt(k), then the free-free frequency
    assert m.speeds[1, :2] / m.speeds[0, :2] == pytest.approx(np.sqrt(k[1] / k[0]), rel=1e-3)
    assert m.speeds[0, 2] == pytest.approx(m.free_free[0], rel=1e-3)   # k = 1e3 N/m shifts it by ~k / (2 m w^2)
    # the free-free limit is the shaft without bearings (its disc's effective inertia is >= 0 here)
    bare = critical_speeds(Shaft(s.sections, s.discs, ()), 20000.0, omega_min=1.0).speeds
    assert m.free_free[:2] == pytest.approx(bare[:2], rel=1e-9)


def test_command_line(tmp_path):
    out = subprocess.run([sys.executable, "-m", "coleman.cli", "shaft", "map", str(EXAMPLES / "compressor_shaft.toml"),
                          "--points", "4", "--json", "--plot", str(tmp_path / "m.png")], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert len(d["stiffness_n_per_m"]) == 4 and d["rigid_bearings"] and d["free_free"]
    assert (tmp_path / "m.png").stat().st_size > 10_000


def test_bad_input():
    s = shaft()
    with pytest.raises(ParameterError, match="^stiffness"):
        critical_speed_map(s, [-1.0], 100.0)
    with pytest.raises(ParameterError, match="^bearings"):
        critical_speed_map(Shaft(s.sections), [1e6], 100.0)
    with pytest.raises(ParameterError, match="^modes"):
        critical_speed_map(s, [1e6], 100.0, modes=0)
