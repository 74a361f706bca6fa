"""The drillstring file, the model's checks and ``coleman drillstring simulate|map``."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import coleman
from coleman.cli import main
from coleman.cli.drillstring import parse_grid
from coleman.drillstring import Drillstring
from coleman.errors import ConfigError, ParameterError
from coleman.io.drillstring_file import load_drillstring, loads_drillstring

EXAMPLE = Path(coleman.__file__).parent / "examples" / "drillstring_backreaming.toml"
BASE = """
[bha]
length = "0.73 m"
outer_diameter = "12 mm"
eccentricity = "0.02 mm"
[stabilizer]
diameter = "19 mm"
friction = 0.13
[borehole]
diameter = "21 mm"
[operation]
speed = "1800 rpm"
"""


def test_example_file_units_and_derived_values():
    cfg = load_drillstring(EXAMPLE)
    m = cfg.model
    assert m.outer_diameter == pytest.approx(0.012) and m.wall_stiffness == pytest.approx(2.7e5)
    assert cfg.speed == pytest.approx(1800 * math.pi / 30) and cfg.pull_speed == pytest.approx(0.1)
    assert math.isinf(m.axial_stiffness) and m.torsional_stiffness == pytest.approx(0.17)
    assert m.clearance == pytest.approx(4.5e-3) and m.stabilizer_clearance == pytest.approx(1e-3)
    # first bending mode of the simply supported collar with the confined fluid's added mass: 40.6 Hz
    assert m.natural_frequency / (2 * math.pi) == pytest.approx(40.6, abs=0.1)
    assert cfg.settings.window == 150.0


@pytest.mark.parametrize("text, name", [
    (BASE.replace('diameter = "19 mm"', 'diameter = "22 mm"'), r"stabilizer\.diameter"),   # larger than the hole
    (BASE.replace('diameter = "19 mm"', 'diameter = "11 mm"'), r"stabilizer\.diameter"),   # below the collar
    (BASE.replace("friction = 0.13", "friction = -0.1"), r"stabilizer\.friction"),
    (BASE + '[fluid]\ndrag = "3 kg"\n', r"fluid\.drag"),
    (BASE.replace('length = "0.73 m"', 'length = "0 m"'), r"bha\.length"),
    (BASE.replace('diameter = "21 mm"', 'diameter = "12 mm"'), r"bha\.outer_diameter"),
])
def test_bad_values_name_the_field(text, name):
    with pytest.raises(ParameterError, match=rf"^{name}\b"):
        loads_drillstring(text)


def test_unknown_key_and_missing_table():
    with pytest.raises(ConfigError, match="unknown key 'lenght'.*did you mean 'length'"):
        loads_drillstring(BASE.replace("length =", "lenght =", 1))
    with pytest.raises(ParameterError, match=r"^borehole\.diameter"):
        loads_drillstring(BASE.replace('[borehole]\ndiameter = "21 mm"', "[borehole]"))
    with pytest.raises(ConfigError, match="empty"):
        loads_drillstring("")


def test_model_checks_name_the_field():
    with pytest.raises(ParameterError, match="^wall_friction"):
        Drillstring(0.73, 0.012, 0.019, 0.021, wall_friction=-0.2)
    with pytest.raises(ParameterError, match="^stabilizer_diameter.*larger than the borehole"):
        Drillstring(0.73, 0.012, 0.0215, 0.021)


def test_grids():
    assert parse_grid("rpm", "100:600:100") == [100.0, 200.0, 300.0, 400.0, 500.0, 600.0]
    assert parse_grid("friction", "0.13,0.26") == [0.13, 0.26]
    for text in ("600:100:20", "", "1:2", "a,b"):
        with pytest.raises(ParameterError, match="^rpm"):
            parse_grid("rpm", text, positive=True)
    with pytest.raises(ParameterError, match="^friction"):
        parse_grid("friction", "-0.1,0.2")


def test_simulate_command_writes_json_and_plots(tmp_path, capsys):
    assert main(["drillstring", "simulate", str(EXAMPLE), "--rpm", "2400", "--pull-speed", "0.2", "--transient", "30",
                 "--window", "20", "--out", str(tmp_path), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["run"]["speed"]["rpm"] == pytest.approx(2400.0)
    assert d["run"]["pull_speed"] == {"value": 0.2, "unit": "m/s"}
    assert d["run"]["whirl"] == "no contact"
    assert json.loads((tmp_path / "summary.json").read_text()) == d
    assert (tmp_path / "orbit.png").stat().st_size > 10_000 and (tmp_path / "history.png").exists()
    assert not list(tmp_path.glob("*.tmp*"))


def test_map_command_resumes(tmp_path, capsys):
    argv = ["drillstring", "map", str(EXAMPLE), "--rpm", "2000:2800:400", "--pull-speed", "0,0.5", "--friction",
            "0.13", "--transient", "20", "--window", "20", "--workers", "1", "--chunk-size", "2", "--no-progress",
            "--out", str(tmp_path)]
    assert main(argv + ["--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["shape"] == [3, 2, 1] and len(d["acceleration_rms"]["values"]) == 3
    assert [s["rpm"] for s in d["speeds"]] == pytest.approx([2000.0, 2400.0, 2800.0])
    assert sum(d["whirl_counts"].values()) == 6
    assert {"acceleration.png", "impulse.png", "whirl.png", "results.npz"} <= {p.name for p in tmp_path.iterdir()}
    before = (tmp_path / "results.npz").stat().st_mtime_ns
    assert main(argv + ["--json", "--no-plots"]) == 0              # every chunk stored: nothing recomputed
    assert json.loads(capsys.readouterr().out)["acceleration_rms"] == d["acceleration_rms"]
    assert (tmp_path / "results.npz").stat().st_mtime_ns == before
    with np.load(tmp_path / "results.npz") as z:
        assert sum(1 for k in z.files if k.endswith("/acceleration_rms")) == 3


@pytest.mark.parametrize("extra, field", [
    (["map", "--rpm", "600:100:20"], "rpm"),
    (["map", "--rpm", "600", "--friction", "-0.2"], "friction"),
])
def test_command_line_errors_are_one_line(tmp_path, extra, field):
    cmd, *rest = extra
    out = subprocess.run([sys.executable, "-m", "coleman.cli", "drillstring", cmd, str(EXAMPLE), *rest, "--out",
                          str(tmp_path)], capture_output=True, text=True)
    assert out.returncode == 2 and out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0], out.stderr


def test_file_error_on_the_command_line_is_one_line(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text(BASE.replace('diameter = "19 mm"', 'diameter = "25 mm"'))
    out = subprocess.run([sys.executable, "-m", "coleman.cli", "drillstring", "simulate", str(p), "--out",
                          str(tmp_path / "o")], capture_output=True, text=True)
    assert out.returncode == 2 and len(out.stderr.strip().splitlines()) == 1
    assert "stabilizer.diameter" in out.stderr and "larger than the borehole" in out.stderr


def test_high_unbalance_example_meets_the_wall_past_the_critical():
    """coleman/examples/drillstring_high_unbalance.toml (the README's map): off the wall below the critical,
    stabilizers bearing and the collar hitting the tube above it."""
    from coleman.drillstring import Settings, simulate_batch

    big = load_drillstring(EXAMPLE.with_name("drillstring_high_unbalance.toml")).model
    m = simulate_batch(big, np.array([1500.0, 3500.0]) * np.pi / 30, 0.1,
                       settings=Settings(transient=100.0, window=100.0))
    assert m.wall_contact[0] == 0 and m.impulse[0] == 0 and m.whirl[0] == "no contact"
    assert m.wall_contact[1] > 0.5 and m.stabilizer_contact[1] > 0.999 and m.whirl[1] != "no contact"
    assert m.energy_closure.max() < 1e-5
