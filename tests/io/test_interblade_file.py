"""Rotor-file keys for inter-blade lag dampers: both forms, [[blade]] overrides, and bad input."""

import math
import subprocess
import sys

import pytest

from coleman.errors import ConfigError, ParameterError
from coleman.io.rotor_file import loads_rotor

HEAD = """
blades = 5
blade_mass = "55 kg"
hinge_offset = "0.25 m"
blade_cg_offset = "2.6 m"
blade_radius_of_gyration = "1.5 m"
pylon_mass_x = "3200 kg"
stiffness_x = "700 kN/m"
"""


def test_rotational_form_with_units():
    cfg = loads_rotor(HEAD + 'interblade_damper = "2 kN*m*s/rad"\ninterblade2_damper = 500\n')
    assert cfg.rotor.interblade_damper == pytest.approx(2000.0)
    assert cfg.rotor.interblade2_damper == pytest.approx(500.0)
    eq = 4 * math.sin(math.pi / 5) ** 2 * 2000 + 4 * math.sin(2 * math.pi / 5) ** 2 * 500
    assert cfg.rotor.equivalent_lag_damper == pytest.approx(eq, rel=1e-15)


def test_geometric_form():
    cfg = loads_rotor(HEAD + 'interblade_damper = { linear = "40 kN*s/m", radius = "55 cm" }\n')
    assert cfg.rotor.interblade_damper == pytest.approx(4e4 * 0.3**2 * math.cos(math.pi / 5) ** 2, rel=1e-14)


def test_blade_override_removes_one_damper():
    text = HEAD + 'interblade_damper = 800\n[[blade]]\nindex = 3\ninterblade_damper = 0\n'
    with pytest.raises(ConfigError, match="no polar symmetry"):
        loads_rotor(text)
    model = loads_rotor(text, per_blade=True).bladed_rotor()
    assert model.interblade_dampers == (800.0, 800.0, 800.0, 0.0, 800.0)
    D = model.lag_coupling()
    assert D[3, 4] == 0 and D[3, 3] == 800.0 and D[4, 4] == 800.0 and D[0, 0] == 1600.0 and D[0, 1] == -800.0


def test_blade_override_adds_a_damper_with_none_at_the_top_level():
    text = HEAD + '[[blade]]\nindex = 1\ninterblade2_damper = { linear = "1 kN*s/m", radius = "0.75 m" }\n'
    model = loads_rotor(text, per_blade=True).bladed_rotor()
    assert model.interblade_dampers == ()
    assert model.interblade2_dampers[1] == pytest.approx(1e3 * 0.5**2 * math.cos(2 * math.pi / 5) ** 2)
    assert model.interblade2_dampers[0] == 0.0


@pytest.mark.parametrize("line, name, reason", [
    ('interblade_damper = "-1 N*m*s/rad"', "interblade_damper", ">= 0"),
    ('interblade_damper = "3 kg"', "interblade_damper", ""),
    ('interblade_damper = { linear = "4 kN*s/m" }', "interblade_damper", "missing key 'radius'"),
    ('interblade_damper = { linear = "4 kN*s/m", radius = "1 m", angle = 1 }', "interblade_damper",
     "unknown key 'angle'"),
    ('interblade_damper = { linear = "4 kN*s/m", radius = "0.2 m" }', "interblade_damper.radius", "hinge_offset"),
    ('interblade_damper = { linear = "-4 kN*s/m", radius = "1 m" }', "interblade_damper.linear", ">= 0"),
])
def test_bad_values_name_the_key(line, name, reason):
    with pytest.raises(ParameterError, match=rf"{name}\b.*{reason}"):
        loads_rotor(HEAD + line + "\n")


@pytest.mark.parametrize("n, key", [(2, "interblade_damper"), (4, "interblade2_damper")])
def test_too_few_blades(n, key):
    with pytest.raises(ParameterError, match=rf"{key}.*needs blades >= "):
        loads_rotor(HEAD.replace("blades = 5", f"blades = {n}") + f"{key} = 100\n")


def test_too_few_blades_in_an_override_names_the_key():
    text = HEAD.replace("blades = 5", "blades = 4") + "[[blade]]\nindex = 0\ninterblade2_damper = 5\n"
    with pytest.raises(ParameterError, match=r"interblade2_damper.*at least 5 blades"):
        loads_rotor(text, per_blade=True)


def test_command_line_error_is_one_line_exit_2(tmp_path):
    p = tmp_path / "r.toml"
    p.write_text(HEAD + 'interblade_damper = { linear = "4 kN*s/m", radius = "0.1 m" }\n')
    out = subprocess.run([sys.executable, "-m", "coleman.cli", "stability", str(p)], capture_output=True, text=True)
    assert out.returncode == 2
    assert out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "interblade_damper.radius" in lines[0], out.stderr
