"""Rotor files with ``[[airframe_mode]]`` tables (issue 14): reading, bad input, the command line."""

from __future__ import annotations

import math
import re

import pytest

from coleman import stability
from coleman.errors import ConfigError, ParameterError
from coleman.io.rotor_file import load_rotor, loads_rotor
from coleman.models import example_file
from coleman.rotor.airframe import AirframeMode, AirframeRotor

from cli.test_cli import _assert_one_line_error, _main, _ok_json  # tests/ is on sys.path (conftest)

HEAD = """
blades = 4
blade_mass = "40 kg"
hinge_offset = "0.3 m"
blade_cg_offset = "2.5 m"
blade_radius_of_gyration = "1.6 m"
lag_damper = "1500 N*m*s/rad"
"""

MODES = """
[[airframe_mode]]
frequency = "1.9 Hz"
modal_mass = "9000 kg*m^2"
damping_ratio = 0.04
hub_roll = 1.0
hub_height = "2.1 m"

[[airframe_mode]]
frequency = "4.6 Hz"
modal_mass = "1400 kg"
damping = "2.5 kN*s/m"
hub_x = 0.1
hub_y = 0.8
"""


def test_file_is_the_api_rotor():
    cfg = loads_rotor(HEAD + MODES, airframe=True)
    assert cfg.rotor is None
    two_pi = 2 * math.pi
    expect = AirframeRotor(blades=4, blade_mass=40.0, hinge_offset=0.3, blade_cg_offset=2.5,
                           blade_radius_of_gyration=1.6, lag_damper=1500.0,
                           modes=(AirframeMode(1.9 * two_pi, 9000.0, damping_ratio=0.04, hub_roll=1.0, hub_height=2.1),
                                  AirframeMode(4.6 * two_pi, 1400.0, damping=2500.0, hub_x=0.1, hub_y=0.8)))
    got = cfg.airframe
    a, b = got.to_rotor(), expect.to_rotor()
    for k in ("A1", "A2", "A3", "blade_mass_ratio", "lambda_beta", "w_r"):
        assert getattr(a, k) == pytest.approx(getattr(b, k), rel=1e-12), k
    for a, b in zip(got.modes, expect.modes):
        for k in ("frequency", "modal_mass", "hub_x", "hub_y", "hub_roll", "hub_height"):
            assert (getattr(a, k) or 0.0) == pytest.approx(getattr(b, k) or 0.0, rel=1e-12), k
        assert a.damping_coefficient == pytest.approx(b.damping_coefficient, rel=1e-12)
    # the roll mode moves the hub in -y (right-handed rotation about x, hub above the axis)
    assert got.modes[0].hub_shape == pytest.approx((0.0, -2.1))


def test_shipped_example():
    cfg = load_rotor(example_file("helicopter_modes"), airframe=True)
    assert len(cfg.airframe.modes) == 3 and any(m.hub_roll for m in cfg.airframe.modes)
    res = stability(cfg.airframe.to_rotor(), cfg.speed_range[1] / cfg.airframe.reference_frequency)
    assert res.whirl.roots.shape[1] == 2 * 3 + 4


@pytest.mark.parametrize("text, exc, pattern", [
    (HEAD + 'pylon_mass_x = "2500 kg"\n' + MODES, ConfigError, r"pylon_mass_x: the pylon keys"),
    (HEAD + 'stiffness_y = "1 kN/m"\n' + MODES, ConfigError, r"stiffness_y"),
    (HEAD + MODES.replace('frequency = "4.6 Hz"\n', ""), ConfigError, r"#2: missing required key: frequency"),
    (HEAD + MODES.replace("hub_y = 0.8", "hub_z = 0.8"), ConfigError, r"unknown key 'hub_z'"),
    (HEAD + MODES.replace('"1400 kg"', '"-1400 kg"'), ParameterError, r"^airframe_mode\[1\]\.modal_mass = "),
    (HEAD + MODES.replace('"1400 kg"', '"1400 m"'), ParameterError, r"^airframe_mode\[1\]\.modal_mass = "),
    (HEAD + MODES.replace('"9000 kg*m^2"', '"9000 kg"'), ParameterError, r"^airframe_mode\[0\]\.modal_mass = "),
    (HEAD + MODES.replace("damping_ratio = 0.04", "damping_ratio = -0.04"), ParameterError,
     r"^airframe_mode\[0\]\.damping_ratio = "),
    (HEAD + MODES.replace('hub_height = "2.1 m"\n', ""), ParameterError, r"^airframe_mode\[0\]\.hub_height = "),
    (HEAD + MODES.split("[[airframe_mode]]")[2].join(["[[airframe_mode]]", ""]).replace("hub_x = 0.1", "hub_x = 0")
     .replace("hub_y = 0.8", "hub_y = 0"), ParameterError, r"^airframe_mode\.hub_x = .*no airframe mode moves the hub"),
    (HEAD + MODES + MODES.split("[[airframe_mode]]")[2].join(["[[airframe_mode]]", ""]), ParameterError,
     r"^airframe_mode\[2\]\.frequency = .*same mode given twice"),
    (HEAD.replace("blades = 4", "blades = 2") + MODES, ParameterError, r"^blades = 2"),
])
def test_bad_files_name_the_field(text, exc, pattern):
    with pytest.raises(exc, match=pattern):
        loads_rotor(text, airframe=True, per_blade=True)


def test_blade_overrides_are_read_only_for_the_individual_blade_model():
    """The constant-coefficient reader refuses [[blade]] next to modes; per_blade=True gives the modal Floquet rotor."""
    text = HEAD + "[[blade]]\nindex = 0\nlag_damper = 0\n" + MODES
    with pytest.raises(ConfigError, match=r"\[\[blade\]\] overrides make the blades differ.*coleman floquet"):
        loads_rotor(text, airframe=True)
    cfg = loads_rotor(text, airframe=True, per_blade=True)
    assert cfg.blade_overrides == ({"index": 0, "lag_damper": 0.0},)
    assert [b.lag_damper for b in cfg.bladed_rotor().blades] == [0.0] + [cfg.airframe.lag_damper] * 3


def test_readers_that_need_a_pylon_refuse_modes():
    with pytest.raises(ConfigError, match=r"airframe modes are analysed by coleman stability"):
        loads_rotor(HEAD + MODES)


def test_cli_stability_json_and_plot(tmp_path, capsys):
    png = tmp_path / "whirl.png"
    d = _ok_json(_main(["stability", "--example", "helicopter_modes", "--json", "--plot", str(png)], capsys))
    assert len(d["parameters"]["modes"]) == 3
    assert d["unstable_ranges"] and d["plot"] == str(png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(d["unstable_ranges"][0]["start"]) and "rpm" in d["shaft_critical"][0]


def test_cli_stability_text(capsys):
    proc = _main(["stability", "--example", "helicopter_modes"], capsys)
    assert proc.returncode == 0, proc.stderr
    assert len(re.findall(r"airframe mode \d:", proc.stdout)) == 3
    assert "Unstable ranges:" in proc.stdout


@pytest.mark.parametrize("argv, says", [
    (["design", "min-damping", "--example", "helicopter_modes", "--range", "0 rpm", "400 rpm"],
     "coleman stability"),
    (["stability", "BAD"], "airframe_mode"),
])
def test_cli_bad_input_is_one_line(argv, says, capsys, tmp_path):
    if argv[-1] == "BAD":
        bad = tmp_path / "bad.toml"
        bad.write_text(HEAD + MODES.replace('"1400 kg"', '"-1400 kg"'))
        argv = [argv[0], str(bad)]
    line = _assert_one_line_error(_main(argv, capsys))
    assert says in line, line


@pytest.mark.parametrize("old, new, field", [
    ('"4.6 Hz"', '"1e300 Hz"', r"airframe_mode\[1\]\.frequency"),
    ('"1400 kg"', '"1e-300 kg"', r"airframe_mode\[1\]\.modal_mass"),
    ("damping_ratio = 0.04", "damping_ratio = 1e200", r"airframe_mode\[0\]\.damping_ratio"),
    ('"9000 kg*m^2"', '"1e300 kg*m^2"', r"airframe_mode\[1\]\.modal_mass"),  # tiny beside the reference
])
def test_extreme_values_name_the_field(old, new, field):
    """Values whose nondimensional form is out of range: refused on reading, naming the file's field."""
    with pytest.raises(ParameterError, match=rf"^{field} = .*gives"):
        loads_rotor(HEAD + MODES.replace(old, new), airframe=True)


def test_interblade_dampers_with_airframe_modes_are_refused_not_ignored():
    from coleman.errors import ConfigError
    from coleman.io.rotor_file import loads_rotor
    from coleman.models import example_file

    text = example_file("helicopter_modes").read_text()
    with pytest.raises(ConfigError, match="interblade_damper: not read with"):
        loads_rotor("interblade_damper = 100\n" + text, airframe=True)
