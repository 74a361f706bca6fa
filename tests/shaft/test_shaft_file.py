"""Shaft files and ``coleman shaft critical-speeds``: units, examples, JSON, bad input (one line, exit 2)."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from coleman.errors import ConfigError, ParameterError
from coleman.io.shaft_file import load_shaft, loads_shaft
from coleman.shaft import critical_speeds

EXAMPLES = Path(__file__).resolve().parents[2] / "coleman" / "examples"
BASE = """
range = ["0 rpm", "20000 rpm"]
[[section]]
length = "250 mm"
outer_diameter = "40 mm"
repeat = 4
[[bearing]]
station = 0
rigid = true
[[bearing]]
station = 4
rigid = true
"""


def test_units_and_repeat():
    cfg = loads_shaft(BASE + '[[disc]]\nstation = 2\nmass = "50 kg"\n')
    s = cfg.shaft
    assert s.stations == 5 and s.sections[0].length == pytest.approx(0.25)
    assert s.sections[0].youngs_modulus == pytest.approx(2.11e11) and s.sections[0].density == 7850.0
    assert cfg.speed_range[1] == pytest.approx(20000 * 2 * math.pi / 60)
    (w, *_) = critical_speeds(s, 5000.0).speeds
    assert w < math.sqrt(48 * s.sections[0].bending_stiffness / (50 * 1.0**3))   # the shaft's own mass lowers it


def _run(*argv):
    return subprocess.run([sys.executable, "-m", "coleman.cli", "shaft", *argv], capture_output=True, text=True)


@pytest.mark.parametrize("name", ["compressor_shaft", "tail_rotor_drive_shaft"])
def test_examples_on_the_command_line(name, tmp_path):
    out = _run("critical-speeds", str(EXAMPLES / f"{name}.toml"), "--json", "--plot", str(tmp_path / "m.png"))
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    cfg = load_shaft(EXAMPLES / f"{name}.toml")
    case = d["cases"][0]
    direct = critical_speeds(cfg.shaft, cfg.speed_range[1], plane=case["plane"], whirl=case["whirl"]).speeds
    assert [c["speed"]["rad_s"] for c in case["critical_speeds"]] == pytest.approx(list(direct), rel=1e-12)
    assert (tmp_path / "m.png").stat().st_size > 10_000
    assert len(d["cases"]) == (2 if cfg.shaft.isotropic else 4)


def test_text_output():
    out = _run("critical-speeds", str(EXAMPLES / "tail_rotor_drive_shaft.toml"), "--whirl", "forward")
    assert out.returncode == 0, out.stderr
    assert "forward whirl:" in out.stdout and "1: 5866.74 rpm" in out.stdout


@pytest.mark.parametrize("text, name", [
    (BASE.replace('length = "250 mm"', 'length = "0 mm"'), r"section\[0\]\.length"),
    (BASE.replace("station = 4", "station = 7"), r"bearing\[1\]\.station"),
    (BASE + '[[bearing]]\nstation = 2\nkxx = "-3 MN/m"\n', r"bearing\[2\]\.kxx"),
    (BASE.replace('outer_diameter = "40 mm"', 'outer_diameter = "40 kg"'), r"section\[0\]\.outer_diameter"),
    (BASE + '[[bearing]]\nstation = 2\n', r"bearing\[2\]\.kxx"),
    (BASE.replace("rigid = true", 'rigid = true\nkxx = "1 MN/m"', 1), r"bearing\[0\]\.kxx"),
    (BASE.replace("repeat = 4", "repeat = 0"), r"section\[0\]\.repeat"),
    (BASE + '[[disc]]\nstation = 1\nmass = "-1 kg"\n', r"disc\[0\]\.mass"),
])
def test_bad_values_name_the_field(text, name):
    with pytest.raises(ParameterError, match=rf"^{name}\b"):
        loads_shaft(text)


def test_unknown_key_and_empty_file():
    with pytest.raises(ConfigError, match="unknown key 'lenght'.*did you mean 'length'"):
        loads_shaft(BASE.replace("length =", "lenght =", 1))
    with pytest.raises(ConfigError, match="empty"):
        loads_shaft("")
    with pytest.raises(ConfigError, match=r"\[\[section\]\]"):
        loads_shaft('name = "x"\n')


@pytest.mark.parametrize("text", [BASE.replace("station = 4", "station = 9"), "[[section]]\nlength = 1\n"])
def test_command_line_error_is_one_line(tmp_path, text):
    p = tmp_path / "s.toml"
    p.write_text(text)
    out = _run("critical-speeds", str(p))
    assert out.returncode == 2 and out.stdout == ""
    assert len(out.stderr.strip().splitlines()) == 1, out.stderr


def test_no_range_is_an_error_unless_given(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text(BASE.replace('range = ["0 rpm", "20000 rpm"]', ""))
    out = _run("critical-speeds", str(p))
    assert out.returncode == 2 and "no speed range" in out.stderr and len(out.stderr.strip().splitlines()) == 1
    out = _run("critical-speeds", str(p), "--rpm-max", "20000", "--json")
    assert out.returncode == 0 and json.loads(out.stdout)["cases"][0]["critical_speeds"]


def test_campbell_on_the_command_line(tmp_path):
    out = _run("campbell", str(EXAMPLES / "compressor_shaft.toml"), "--points", "2", "--json", "--plot",
               str(tmp_path / "c.png"), "--no-progress")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert [s["spin"]["rpm"] for s in d["speeds"]] == pytest.approx([0.0, 30000.0])
    from coleman.shaft import damped_modes

    cfg = load_shaft(EXAMPLES / "compressor_shaft.toml")
    direct = damped_modes(cfg.shaft, cfg.speed_range[1], cfg.speed_range[1])
    got = [m["frequency"]["rad_s"] for m in d["speeds"][1]["modes"]]
    assert got == pytest.approx(list(direct.frequencies), rel=1e-12)
    assert all(m["log_decrement"] > 0 for s in d["speeds"] for m in s["modes"])   # the bearings damp every mode
    assert (tmp_path / "c.png").stat().st_size > 10_000


def test_campbell_takes_pinned_supports(tmp_path):
    """A shaft on three pinned supports with a disc: Lund's frequencies at zero spin (the command's first
    speed) are Prohl's, each in both planes."""
    f = tmp_path / "pinned.toml"
    f.write_text(BASE.replace("repeat = 4", "repeat = 8").replace("station = 4", "station = 8")
                 + '[[bearing]]\nstation = 4\nrigid = true\n[[disc]]\nstation = 2\nmass = "20 kg"\n'
                 'polar_inertia = "0.2 kg*m^2"\ndiametral_inertia = "0.1 kg*m^2"\n')
    out = _run("campbell", str(f), "--points", "2", "--json", "--no-progress")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    cfg = load_shaft(f)
    from coleman.shaft import Disc, Shaft

    still = Shaft(cfg.shaft.sections, tuple(Disc(x.station, x.mass, 0.0, x.diametral_inertia) for x in cfg.shaft.discs),
                  cfg.shaft.bearings)
    prohl = critical_speeds(still, cfg.speed_range[1]).speeds
    got = [m["frequency"]["rad_s"] for m in d["speeds"][0]["modes"]]
    assert len(prohl) >= 2 and len(got) == 2 * len(prohl)
    assert sorted(got) == pytest.approx(sorted(list(prohl) * 2), rel=1e-9)
