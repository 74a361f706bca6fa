"""``coleman limit-cycle`` and the ``[lag_damper_law]`` table of a rotor file."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from coleman.errors import ParameterError
from coleman.io.rotor_file import load_rotor, loads_rotor
from coleman.models import example_file
from coleman.rotor.damper_law import ElastomericLaw, FrictionLaw, LinearLaw, ReliefValveLaw

from cli.test_cli import _assert_one_line_error, _main, _ok_json  # tests/ is on sys.path (conftest)

FAST = ["--rpm-min", "150", "--rpm-max", "200", "--points", "3", "--amplitudes", "13"]


def _rotor_text(table: str) -> str:
    text = example_file("friction_damped").read_text()
    return text[:text.index("[lag_damper_law]")] + table


def test_json(capsys):
    d = _ok_json(_main(["limit-cycle", "--example", "friction_damped", "--json", *FAST], capsys))
    assert [s["rpm"] for s in d["speeds"]] == pytest.approx([150.0, 175.0, 200.0])
    assert [t["status"] for t in d["thresholds"]] == ["threshold"] * 3
    assert d["thresholds"][1]["amplitude"]["deg"] == pytest.approx(1.7552, abs=5e-4)
    assert d["law"]["kind"] == "friction" and d["linear_lag_damper"] == {"value": 300.0, "unit": "N*m*s/rad"}
    assert all(c["stability"] == "unstable" for c in d["limit_cycles"])
    assert d["amplitudes"]["deg"][0] == pytest.approx(0.01) and d["amplitudes"]["deg"][-1] == pytest.approx(20.0)


def test_text_and_plot(tmp_path, capsys):
    png = tmp_path / "map.png"
    proc = _main(["limit-cycle", "--example", "friction_damped", "--plot", str(png), *FAST], capsys)
    assert proc.returncode == 0, proc.stderr
    assert "threshold" in proc.stdout and "Smallest threshold: 1.755 deg at 175 rpm" in proc.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_help(capsys):
    proc = _main(["limit-cycle", "--help"], capsys)
    assert proc.returncode == 0 and "threshold amplitude" in proc.stdout and "--plot" in proc.stdout
    assert "limit-cycle" in _main(["--help"], capsys).stdout


@pytest.mark.parametrize("table, says", [
    ('[lag_damper_law]\nkind = "frction"\n', "lag_damper_law.kind = 'frction'"),
    ('[lag_damper_law]\nkind = "friction"\nfriction_moment = "-5 N*m"\nregularisation = "0.01 rad/s"\n',
     "lag_damper_law.friction_moment"),
    ('[lag_damper_law]\nkind = "friction"\nfriction_moment = "5 N*m"\n', "lag_damper_law.regularisation"),
    ('[lag_damper_law]\nkind = "relief-valve"\nslope = 3000\nrelief_slope = 300\n', "lag_damper_law.relief_moment"),
    ('[lag_damper_law]\nkind = "relief-valve"\nslope = 3000\nrelief_slope = 300\nrelief_force = "1 kN"\n',
     "lag_damper_law.arm"),
    ('[lag_damper_law]\nkind = "linear"\ndamping = "5 N*m"\n', "lag_damper_law.damping"),
    ('[lag_damper_law]\nkind = "linear"\ndamping = 5\nslope = 3\n', "lag_damper_law.slope"),
    ('[lag_damper_law]\nkind = "elastomeric"\namplitude = ["2 deg", "1 deg"]\nstorage_stiffness = [1, 1]\n'
     'loss_stiffness = [1, 1]\n', "lag_damper_law.amplitude[1]"),
    ('[lag_damper_law]\nkind = "elastomeric"\namplitude = ["1 deg", "2 deg"]\nstorage_stiffness = [1, -1]\n'
     'loss_stiffness = [1, 1]\n', "lag_damper_law.storage_stiffness[1]"),
    ('[lag_damper_law]\nfriction_moment = 5\n', "lag_damper_law.kind"),
    ("", "no [lag_damper_law] table"),
])
def test_bad_input_is_one_line_naming_the_field(tmp_path, table, says, capsys):
    path = tmp_path / "r.toml"
    path.write_text(_rotor_text(table))
    line = _assert_one_line_error(_main(["limit-cycle", str(path), *FAST], capsys))
    assert says in line, line


@pytest.mark.parametrize("argv, says", [
    (["limit-cycle"], "--example NAME"),
    (["limit-cycle", "--example", "friction_damped", "--plot", "x.txt"], "plot"),
    (["limit-cycle", "--example", "friction_damped", "--amplitude-min", "-1"], "amplitude-min"),
    (["limit-cycle", "--example", "friction_damped", "--amplitudes", "1"], "amplitudes"),
    (["limit-cycle", "--example", "friction_damped", "--rpm-min", "300", "--rpm-max", "200"], "lower speed"),
])
def test_bad_options_are_one_line(argv, says, capsys):
    assert says in _assert_one_line_error(_main(argv, capsys))


def test_table_kinds_parse_to_the_laws():
    def law(table):
        return loads_rotor(_rotor_text(table)).lag_damper_law

    assert law('[lag_damper_law]\nkind = "linear"\ndamping = "300 N*m*s/rad"\n') == LinearLaw(300.0)
    assert law('[lag_damper_law]\nkind = "friction"\nfriction_moment = "60 N*m"\nregularisation = 0.002\n') == \
        FrictionLaw(60.0, 0.002)
    rv = law('[lag_damper_law]\nkind = "relief-valve"\nslope = 3000\nrelief_slope = "300 N*m*s/rad"\n'
             'relief_force = "1.5 kN"\narm = "0.2 m"\n')
    assert rv == ReliefValveLaw(3000.0, 300.0, 300.0)
    el = law('[lag_damper_law]\nkind = "elastomeric"\namplitude = ["1 deg", "2 deg"]\n'
             'storage_stiffness = ["2e4 N*m/rad", 1.5e4]\nloss_stiffness = [8e3, 6e3]\n')
    assert isinstance(el, ElastomericLaw) and el.amplitude == pytest.approx((math.radians(1), math.radians(2)))
    assert loads_rotor(_rotor_text("")).lag_damper_law is None


def test_parse_error_names_the_field_and_the_file(tmp_path):
    path = Path(tmp_path / "r.toml")
    path.write_text(_rotor_text('[lag_damper_law]\nkind = "friction"\nfriction_moment = "5 kg"\n'
                                'regularisation = 0.01\n'))
    with pytest.raises(ParameterError) as err:
        load_rotor(path)
    assert err.value.name == "lag_damper_law.friction_moment" and str(path) in str(err.value)


def test_example_file_has_its_law():
    cfg = load_rotor(example_file("friction_damped"))
    assert cfg.lag_damper_law == FrictionLaw(60.0, 0.002) and cfg.rotor.to_rotor().isotropic


def test_linear_analyses_say_they_leave_the_law_out(capsys):
    proc = _main(["stability", "--example", "friction_damped", "--json"], capsys)
    assert proc.returncode == 0
    (line,) = proc.stderr.splitlines()
    assert "warning" in line and "[lag_damper_law]" in line and "lag_damper = 300" in line
