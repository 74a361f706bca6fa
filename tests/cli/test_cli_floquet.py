"""``coleman floquet`` and ``coleman simulate``, and the ``[[blade]]`` rotor-file overrides."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from coleman.cli.app import main
from coleman.io.rotor_file import load_rotor, loads_rotor
from coleman.errors import ConfigError, ParameterError
from coleman.floquet import BladedRotor, floquet_exponents

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "coleman" / "examples" / "one_damper_inoperative.toml"
RPM = math.pi / 30


def _run(capsys, *argv):
    try:
        rc = main([str(a) for a in argv])
    except SystemExit as e:   # argparse's own errors (status 2, one line)
        rc = e.code
    out, err = capsys.readouterr()
    return rc, out, err


def _file(tmp_path, text, name="r.toml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


BASE = EXAMPLE.read_text(encoding="utf-8").split("[[blade]]")[0].replace('range = ["100 rpm", "400 rpm"]\n', "")


# ----------------------------------------------------------------- config
def test_example_file_is_hammond_with_one_damper_inoperative():
    from coleman.models import example_helicopter

    cfg = load_rotor(EXAMPLE, per_blade=True)
    got = cfg.bladed_rotor()
    want = BladedRotor.from_physical(example_helicopter()).with_blade(0, lag_damper=0.0)
    assert got.n == 4 and got.blades[0].lag_damper == 0.0
    for a, b in zip(got.blades, want.blades):
        np.testing.assert_allclose(a.args + (a.azimuth,), b.args + (b.azimuth,), rtol=1e-9, atol=1e-12)
    assert got.pylon_mass_y == pytest.approx(want.pylon_mass_y) and got.damping_y == pytest.approx(want.damping_y)


def test_blade_overrides_units_and_inertia_rule():
    text = BASE.replace('blade_inertia = "1084.7 kg*m^2"', 'blade_radius_of_gyration = "1.2 m"') + '''
[[blade]]
index = 3
blade_mass = "100 kg"
lag_spring = "2 kN*m/rad"
azimuth = "275 deg"
[[blade]]
index = 1
lag_damper = "3000 ft*lbf*s/rad"
blade_inertia = "1200 kg*m^2"
'''
    rotor = loads_rotor(text, per_blade=True).bladed_rotor()
    b0, b1, b3 = rotor.blades[0], rotor.blades[1], rotor.blades[3]
    assert b3.mass == 100.0 and b3.lag_spring == 2000.0
    assert b3.azimuth == pytest.approx(math.radians(275))
    # a blade that changes its mass keeps the file's radius of gyration: I = m (b^2 + r^2)
    assert b3.inertia == pytest.approx(100.0 * (b3.cg_offset**2 + 1.2**2))
    assert b0.inertia == pytest.approx(94.9 * (b0.cg_offset**2 + 1.2**2))
    assert b1.inertia == 1200.0 and b1.lag_damper == pytest.approx(4067.454, rel=1e-5)
    assert rotor.blades[2] == b0.__class__(*b0.args, math.pi)


def test_file_without_blades_unchanged_and_stability_refuses_per_blade_files(capsys):
    cfg = load_rotor(ROOT / "coleman" / "examples" / "rotor.toml")
    assert cfg.blade_overrides == ()
    rc, out, err = _run(capsys, "stability", EXAMPLE)
    assert rc == 2 and err.count("\n") == 1 and "coleman floquet" in err and "[[blade]]" in err


@pytest.mark.parametrize("extra,exc,match", [
    ("[[blade]]\nindex = 2\nlag_dampr = 0\n", ConfigError, "did you mean 'lag_damper'"),
    ("[[blade]]\nindex = 4\n", ParameterError, r"^index = 4: must be an integer 0 \.\. 3"),
    ("[[blade]]\nindex = 1\n[[blade]]\nindex = 1\n", ConfigError, "duplicate index = 1"),
    ("[[blade]]\nlag_damper = 0\n", ConfigError, "missing required key: index"),
    ("[[blade]]\nindex = true\n", ParameterError, "^index"),
    ('[[blade]]\nindex = 1\nlag_damper = "3 kg"\n', ParameterError, r"^blade\[1\]\.lag_damper"),
    ('[[blade]]\nindex = 1\nlag_damper = -1\n', ParameterError, r"^blade\[1\]\.lag_damper"),
    ('[[blade]]\nindex = 1\nazimuth = "__import__(\'os\') deg"\n', ParameterError, r"^blade\[1\]\.azimuth"),
    ('[[blade]]\nindex = 1\nazimuth = "1 kg"\n', ParameterError, r"^blade\[1\]\.azimuth"),
    ('[[blade]]\nindex = 1\nblade_inertia = "1 kg*m^2"\n', ParameterError, r"^blade\[1\]\.blade_inertia"),
    ('[[blade]]\nindex = 1\nblade_inertia = 2000\nblade_radius_of_gyration = 1\n', ParameterError, "not both"),
    ("[blade]\nindex = 1\n", ParameterError, r"^blade = .*\[\[blade\]\]"),
])
def test_blade_override_errors(extra, exc, match):
    with pytest.raises(exc, match=match):
        loads_rotor(BASE + extra, per_blade=True)


# ---------------------------------------------------------------- floquet
def test_floquet_json_ranges_are_roots(capsys):
    rc, out, err = _run(capsys, "floquet", EXAMPLE, "--rpm-min", 150, "--rpm-max", 350, "--points", 21, "--json")
    assert rc == 0, err
    d = json.loads(out)
    rotor = load_rotor(EXAMPLE, per_blade=True).bladed_rotor()
    [r] = d["unstable_ranges"]
    assert r["kind"] == "self-excited"
    for end in ("start", "end"):   # each end is where the largest growth rate crosses zero
        w = r[end]["rpm"] * RPM
        assert r[end]["rad_s"] == pytest.approx(w, rel=1e-12)
        assert r[end]["omega"] == pytest.approx(w / rotor.reference_frequency, rel=1e-12)
        lo, hi = (floquet_exponents(rotor, w * f).max_growth for f in (1 - 1e-6, 1 + 1e-6))
        assert lo * hi < 0, (end, lo, hi)
    assert 200 < r["start"]["rpm"] < r["worst_mode"]["rpm"] < r["end"]["rpm"] < 320
    assert r["max_growth_per_s"] == pytest.approx(floquet_exponents(rotor, r["worst_mode"]["rpm"] * RPM).max_growth)
    assert r["max_growth"] == pytest.approx(r["max_growth_per_s"] / rotor.reference_frequency, rel=1e-12)
    # spreading the lost damper over the four blades hides the instability (issue 6's comparison)
    est = d["mean_damper_estimate"]
    assert est["lag_damper"]["value"] == pytest.approx(0.75 * 4067.5, rel=1e-4) and est["unstable_ranges"] == []
    assert est["lag_damper"]["unit"] == "N*m*s/rad"
    mean = rotor.with_blade(0, lag_damper=rotor.blades[1].lag_damper * 0.75)
    for k in (1, 2, 3):
        mean = mean.with_blade(k, lag_damper=rotor.blades[1].lag_damper * 0.75)
    assert floquet_exponents(mean, r["worst_mode"]["rpm"] * RPM).max_growth < 0
    assert len(d["floquet"]["speeds"]) == 21
    assert [p["rpm"] for p in d["speed_range"]] == pytest.approx([150.0, 350.0], rel=1e-12)


def test_floquet_text_and_plot(capsys, tmp_path):
    plot = tmp_path / "growth.png"
    rc, out, err = _run(capsys, "floquet", EXAMPLE, "--points", 13, "--plot", plot)
    assert rc == 0, err
    assert "Unstable ranges" in out and "rpm" in out and "Constant-coefficient estimate" in out
    assert plot.read_bytes().startswith(b"\x89PNG")


@pytest.mark.parametrize("args,match", [
    (["--points", "2"], "points = 2"),
    (["--points", "100000"], "points = 100000"),
    (["--rpm-min", "300", "--rpm-max", "200"], "lower speed"),
    (["--rpm-max", "nan"], "rpm-max"),
    (["--plot", "out.txt"], "plot = 'out.txt'"),
    (["--method", "magic"], "invalid choice"),
])
def test_floquet_bad_input_one_line(capsys, args, match):
    rc, out, err = _run(capsys, "floquet", EXAMPLE, *args)
    assert rc == 2 and err.count("\n") == 1 and match in err, err


def test_floquet_bad_file_one_line(capsys, tmp_path):
    p = _file(tmp_path, BASE + "[[blade]]\nindex = 2\nlag_dampr = 0\n")
    rc, out, err = _run(capsys, "floquet", p)
    assert rc == 2 and err.count("\n") == 1 and "did you mean 'lag_damper'" in err
    rc, out, err = _run(capsys, "floquet", tmp_path / "missing.toml")
    assert rc == 2 and err.count("\n") == 1 and "cannot read" in err


# --------------------------------------------------------------- simulate
def test_simulate_writes_history_and_matches_floquet(capsys, tmp_path):
    out_dir = tmp_path / "sim"
    rc, out, err = _run(capsys, "simulate", EXAMPLE, "--rpm", 250, "--duration", "24 rev", "--out", out_dir,
                        "--samples-per-rev", 16, "--frames", 3, "--json")
    assert rc == 0, err
    d = json.loads(out)
    # the same least-damped mode: tests/floquet/test_simulate.py holds this fit to 1e-5 (24 revolutions, 16 samples)
    assert d["growth_estimate"]["max_growth"] == pytest.approx(d["floquet_max_growth_per_s"], rel=1e-5)
    names = sorted(p.name for p in out_dir.iterdir())
    assert names == ["frame_000.png", "frame_001.png", "frame_002.png", "rotor.gif", "simulation.csv",
                     "simulation.npz", "simulation.png", "summary.json"]
    table = np.loadtxt(out_dir / "simulation.csv", delimiter=",", skiprows=1)
    data = np.load(out_dir / "simulation.npz", allow_pickle=False)
    assert table.shape == (24 * 16 + 1, 1 + 12)
    np.testing.assert_array_equal(table[:, 1:7], data["q"])
    assert table[0, 3] == pytest.approx(math.radians(1.0))          # blade 0 lagged 1 degree
    assert json.loads((out_dir / "summary.json").read_text())["revolutions"] == pytest.approx(24)
    assert d["speed"]["rpm"] == pytest.approx(250.0, rel=1e-12) and d["speed"]["rad_s"] == pytest.approx(250 * RPM)
    assert d["duration"]["unit"] == "s" and d["duration"]["value"] == pytest.approx(24 / 250 * 60)
    assert (out_dir / "rotor.gif").read_bytes().startswith(b"GIF89a")


def test_simulate_nonlinear_text(capsys, tmp_path):
    rc, out, err = _run(capsys, "simulate", EXAMPLE, "--rpm", 250, "--duration", "0.5", "--out", tmp_path,
                        "--nonlinear", "--samples-per-rev", 8)
    assert rc == 0, err
    assert "finite lag angles" in out and "no estimate" in out and "Floquet exponent" in out


@pytest.mark.parametrize("args,match", [
    (["--rpm", "250", "--duration", "5000 rev"], "duration"),
    (["--rpm", "250", "--duration", "ten"], "duration = 'ten'"),
    (["--rpm", "0", "--duration", "1"], "rpm"),
    (["--rpm", "250", "--duration", "1", "--frames", "1000"], "frames = 1000"),
    (["--rpm", "250", "--duration", "1", "--blade", "7"], "blade = 7"),
    (["--rpm", "250", "--duration", "1", "--lag", "nan"], "beta"),
    (["--rpm", "250", "--duration", "1", "--samples-per-rev", "2"], "samples_per_rev"),
    (["--rpm", "250"], "--duration"),
])
def test_simulate_bad_input_one_line(capsys, tmp_path, args, match):
    rc, out, err = _run(capsys, "simulate", EXAMPLE, "--out", tmp_path / "o", *args)
    assert rc == 2 and err.count("\n") == 1 and match in err, err


@pytest.mark.parametrize("cmd", ["floquet", "simulate"])
def test_help(capsys, cmd):
    with pytest.raises(SystemExit) as e:
        main([cmd, "--help"])
    assert e.value.code == 0 and "ROTOR.toml" in capsys.readouterr().out
