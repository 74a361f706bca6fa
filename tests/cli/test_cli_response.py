"""``coleman response``: the imbalance response on the command line (docs/theory.md, "Imbalance response")."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from coleman.cli.app import main
from coleman.floquet.imbalance import HubImbalance, add_blade_mass
from coleman.floquet.response import steady_response
from coleman.models import example_file
from coleman.io.rotor_file import load_rotor

RPM = math.pi / 30


def _run(capsys, *argv):
    try:
        rc = main([str(a) for a in argv])
    except SystemExit as e:   # argparse's own errors and --help
        rc = e.code
    out, err = capsys.readouterr()
    return rc, out, err


def test_help(capsys):
    rc, out, _ = _run(capsys, "response", "--help")
    assert rc == 0 and "--hub-imbalance" in out and "--blade-mass" in out and "shaft-critical" in out
    rc, out, _ = _run(capsys, "--help")
    assert rc == 0 and "response" in out


def test_text_names_each_shaft_critical_speed_with_its_response(capsys):
    rc, out, err = _run(capsys, "response", "--example", "hammond", "--hub-imbalance", "0.2 kg*m", "--points", "61")
    assert rc == 0, err
    lines = out.splitlines()
    crit = [ln for ln in lines if "rpm:" in ln and "% of the largest" in ln]
    assert len(crit) == 2
    assert "no peak of its own" in crit[0] and "amplification factor" in crit[1]
    assert "phase x 9" in crit[0]               # the x resonance: about 90 deg behind the force
    assert "none: stable over the speed range" in out


def test_json_is_the_api_result(capsys):
    rc, out, err = _run(capsys, "response", "--example", "rotor", "--hub-imbalance", "200 g*m", "--hub-angle",
                        "30 deg", "--points", "41", "--json")
    assert rc == 0, err
    d = json.loads(out)
    assert d["imbalance"]["hub"]["magnitude"] == {"value": pytest.approx(0.2), "unit": "kg*m"}
    assert d["imbalance"]["hub"]["angle"]["value"] == pytest.approx(30.0)
    assert d["method"] == "multiblade" and d["no_steady_response"] == []
    rotor = load_rotor(example_file("rotor"), per_blade=True).bladed_rotor()
    for c in d["shaft_critical"]:
        w = c["speed"]["rad_s"]
        assert set(c["speed"]) >= {"omega", "rad_s", "rpm", "hz"}
        want = steady_response(rotor, w, HubImbalance(0.2, math.radians(30))).amplitude
        assert c["amplitude"] == {"value": pytest.approx(want, rel=1e-12), "unit": "m"}
        assert c["peak"]["amplification_factor"] > 1
    assert len(d["curves"]["amplitude"]["values"]) == d["points"]


def test_heavier_blade_and_a_self_excited_range(capsys, tmp_path):
    png = tmp_path / "bode.png"
    rc, out, err = _run(capsys, "response", "--example", "one_damper_inoperative", "--blade-mass", "2:0.5 kg@4 m",
                        "--points", "41", "--json", "--plot", png)
    assert rc == 0, err
    d = json.loads(out)
    assert png.stat().st_size > 10_000 and d["plot"] == str(png)
    assert d["method"] == "hill" and d["blade_masses"][0]["blade"] == 2
    b = load_rotor(example_file("one_damper_inoperative"), per_blade=True).bladed_rotor().blades[2]
    assert d["imbalance"]["blades"]["magnitude"]["value"] == pytest.approx(0.5 * (b.hinge_offset + 4.0))
    assert d["imbalance"]["blades"]["angle"]["value"] == pytest.approx(180.0)
    (gap,) = d["no_steady_response"]
    lo, hi = gap["start"]["rad_s"], gap["end"]["rad_s"]
    assert 21 < lo < 23 and 31 < hi < 33
    w = np.array(d["curves"]["speed_rad_s"])
    amp = d["curves"]["amplitude"]["values"]
    assert all((v is None) == (lo <= x <= hi) for x, v in zip(w, amp))


def test_blade_mass_matches_the_api(capsys):
    rc, out, err = _run(capsys, "response", "--example", "rotor", "--blade-mass", "0:1 kg", "--rpm-min", "100",
                        "--rpm-max", "160", "--points", "13", "--json", "--method", "monodromy")
    assert rc == 0, err
    d = json.loads(out)
    rotor = add_blade_mass(load_rotor(example_file("rotor"), per_blade=True).bladed_rotor(), 0, 1.0)
    k = 5
    w = d["curves"]["speed_rad_s"][k]
    want = steady_response(rotor, w, None, "hill").amplitude
    assert d["curves"]["amplitude"]["values"][k] == pytest.approx(want, rel=1e-8)


@pytest.mark.parametrize(("argv", "name"), [
    (["--hub-imbalance", "0.2 kg"], "hub-imbalance"),
    (["--hub-imbalance", "lots"], "hub-imbalance"),
    (["--blade-mass", "9:1 kg"], "blade-mass"),
    (["--blade-mass", "0:1 m"], "blade-mass"),
    (["--blade-mass", "0 1 kg"], "blade-mass"),
    (["--blade-mass", "0:1 kg@-2 m"], "blade-mass radius"),
    (["--hub-angle", "3 deg"], "hub-angle"),
    ([], "no imbalance"),
    (["--blade-mass", "0:1 kg", "--method", "multiblade"], "method"),
    (["--hub-imbalance", "0.1 kg*m", "--method", "rotating"], "method"),
    (["--hub-imbalance", "0.1 kg*m", "--points", "2"], "points"),
])
def test_bad_input_is_one_line_naming_the_parameter(capsys, argv, name):
    rc, out, err = _run(capsys, "response", "--example", "rotor", *argv)
    assert rc == 2 and name in err and len(err.strip().splitlines()) == 1, err


def test_airframe_modes_are_refused(capsys):
    rc, _, err = _run(capsys, "response", "--example", "helicopter_modes", "--hub-imbalance", "0.1 kg*m")
    assert rc == 2 and "pylon" in err and len(err.strip().splitlines()) == 1
