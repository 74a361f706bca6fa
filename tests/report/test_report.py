"""``coleman report``: the compliance report of Hammond's rotor against the separate commands' JSON outputs.

The report for ``--example hammond`` (rated 240 rpm, operating 240-265 rpm, the
landing-gear tolerances of ``coleman/examples/hammond_uncertainty.toml``) is
generated once; its numbers must equal, key for key, what ``coleman stability``,
``coleman floquet``, ``coleman design min-damping`` and ``coleman sweep`` print for
the same inputs.  Then: every figure is embedded in the HTML, the output is
deterministic, and bad input gives one line and exit status 2.
"""

from __future__ import annotations

import base64
import math
import json
import re
import subprocess
from pathlib import Path

import pytest

from coleman.models import example_file

OPERATING = ["--operating", "240 rpm", "265 rpm"]
FLOQUET_POINTS = 31   # few Floquet speeds: the test stays fast
SAMPLES = 40
EPOCH = "1700000000"
UNC = Path(__file__).resolve().parents[2] / "coleman" / "examples" / "hammond_uncertainty.toml"


def _main(argv: list[str], capsys) -> subprocess.CompletedProcess:
    from coleman.cli.app import main

    try:
        rc = main(argv)
    except SystemExit as e:  # argparse usage errors
        rc = e.code
    out, err = capsys.readouterr()
    return subprocess.CompletedProcess(["coleman", *argv], rc, out, err)


def _json(proc: subprocess.CompletedProcess) -> dict:
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def _report_argv(out: Path, formats: str = "html,pdf") -> list[str]:
    return ["report", "--example", "hammond", *OPERATING, "--rated", "240 rpm", "--uncertainty", str(UNC),
            "--floquet-points", str(FLOQUET_POINTS), "--samples", str(SAMPLES), "--format", formats,
            "--no-progress", "--out", str(out)]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The report written twice (same input, same SOURCE_DATE_EPOCH), with the stdout of ``--json``."""
    from coleman.cli.app import main

    mp = pytest.MonkeyPatch()
    mp.setenv("SOURCE_DATE_EPOCH", EPOCH)
    dirs = [tmp_path_factory.mktemp(f"report{i}") for i in range(2)]
    try:
        for d in dirs:
            assert main(_report_argv(d) + ["--json"]) == 0
    finally:
        mp.undo()
    return dirs


@pytest.fixture(scope="module")
def report(runs) -> dict:
    return json.loads((runs[0] / "report.json").read_text())


def test_baseline_equals_coleman_stability(report, capsys):
    st = _json(_main(["stability", "--example", "hammond", "--json"], capsys))
    assert report["stability"] == st
    assert report["rotor"]["nondimensional"] == st["parameters"]
    assert report["margins"]["unstable_range"]["lower_bound"] is (not st["unstable_ranges"])
    for s, t in zip(report["margins"]["shaft_critical"], st["shaft_critical"]):   # Hammond: 109 and 160 rpm
        assert s["speed"] == t
        assert s["margin"] == {"value": 240.0 - t["rpm"], "unit": "rpm"}


def test_lag_damper_inoperative_equals_coleman_floquet(report, capsys):
    """Hammond's rotor with blade 0's damper removed is coleman/examples/one_damper_inoperative.toml."""
    fl = _json(_main(["floquet", "--example", "one_damper_inoperative", "--points", str(FLOQUET_POINTS), "--json"],
                     capsys))
    li = report["single_failure"]["lag_damper_inoperative"]
    assert li["equal_blades"] and "one case per kind of damper suffices" in li["note"]
    (case,) = li["cases"]
    assert case["blade"] == 0
    for key in ("speed_range", "points", "stable", "unstable_ranges", "least_stable"):
        assert case[key] == fl[key], key
    assert case["max_growth_per_s"] == fl["floquet"]["max_growth"]
    assert case["method"] == fl["floquet"]["method"]
    (u,) = fl["unstable_ranges"]   # 210-307 rpm: through the whole operating range
    lo, hi = 240.0, 265.0
    assert case["margin"] == {"value": max(lo - u["end"]["rpm"], u["start"]["rpm"] - hi), "unit": "rpm"}
    row = next(v for v in report["verdict"] if v["case"] == "lag damper of blade 0 inoperative")
    assert row["pass"] is False and row["margin"] == case["margin"]


@pytest.mark.parametrize("key", ["damping_x", "damping_y"])
def test_landing_gear_damper_inoperative_equals_coleman_stability(report, key, tmp_path, capsys):
    text = example_file("hammond").read_text()
    changed, n = re.subn(rf'^{key}\s*=.*$', f"{key} = 0", text, flags=re.M)
    assert n == 1
    f = tmp_path / "rotor.toml"
    f.write_text(changed)
    st = _json(_main(["stability", str(f), "--json"], capsys))
    case = next(c for c in report["single_failure"]["landing_gear_damper_inoperative"]["cases"] if c["damper"] == key)
    assert case["stability"] == st
    row = next(v for v in report["verdict"] if v["case"] == f"landing-gear damper {key} inoperative")
    assert row["pass"] is (case["margin"]["value"] > 0) and row["margin"] == case["margin"]


@pytest.mark.parametrize("free", ["lag", "pylon"])
def test_least_damping_equals_coleman_design_min_damping(report, free, capsys):
    md = _json(_main(["design", "min-damping", "--example", "hammond", "--range", *OPERATING[1:], "--free", free,
                      "--json"], capsys))
    assert report["least_damping"][free] == md
    fitted = report["least_damping"]["fitted"]
    key = "lag_damper" if free == "lag" else "damping_x"
    assert fitted[key] == {"value": float(getattr(_hammond(), key)), "unit": md["physical"][key]["unit"]}
    if free == "lag":   # all dampers degraded alike: critical effectiveness = least / fitted
        deg = report["single_failure"]["degraded_damper"]["all_dampers"]
        assert deg["critical_effectiveness"] == md["physical"]["lag_damper"]["value"] / fitted[key]["value"]


def _hammond():
    from coleman.io.rotor_file import load_rotor

    return load_rotor(example_file("hammond")).rotor


def test_one_damper_critical_effectiveness_is_the_stability_boundary(report):
    """Blade 0's least damper (Brent, Floquet): the worst growth over the operating range changes sign there."""
    import numpy as np

    from coleman.floquet import BladedRotor
    from coleman.floquet.design import worst_growth
    from coleman.rotor.speed import from_rpm

    deg = report["single_failure"]["degraded_damper"]["one_damper"]
    fitted = _hammond().lag_damper
    need = deg["least_lag_damper"]["value"]["value"]
    assert 0 < deg["critical_effectiveness"] < 1 and deg["critical_effectiveness"] == need / fitted
    rotor = BladedRotor.from_physical(_hammond())
    grid = from_rpm(np.linspace(240.0, 265.0, 11))
    below, above = (worst_growth(rotor.with_blade(0, lag_damper=f * need), grid)[0] for f in (0.98, 1.02))
    assert below > 0 > above


def test_uncertainty_equals_coleman_sweep(report, tmp_path, capsys):
    sw = _json(_main(["sweep", "--example", "hammond", "--uncertainty", str(UNC), "--samples", str(SAMPLES),
                      "--workers", "1", "--no-plots", "--no-progress", "--out", str(tmp_path), "--json"], capsys))
    u = report["uncertainty"]
    assert u["worst_case"] == sw["worst_case"]
    assert u["monte_carlo"] == sw["monte_carlo"]
    row = next(v for v in report["verdict"] if v["case"] == "worst case")
    assert row["pass"] is (not sw["worst_case"]["unstable"])


def test_verdict_and_verification(report):
    v = report["verdict"]
    assert report["compliant"] is all(r["pass"] is not False for r in v)
    assert not report["compliant"]   # Hammond's rotor fails the single-failure cases
    assert {r["pass"] for r in v} <= {True, False, None}
    assert all(r["margin"] is None or set(r["margin"]) == {"value", "unit"} for r in v)
    assert len(report["verification"]) == 4 and all(c["pass"] for c in report["verification"])
    assert report["software"]["coleman"]


def test_every_figure_is_embedded(runs, report):
    html = (runs[0] / "report.html").read_text()
    names = [f["name"] for f in report["figures"]]
    assert names == ["whirl_speeds", "lag_damper_inoperative", "landing_gear_damper_inoperative", "degraded_damper",
                     "worst_case", "monte_carlo"]
    for name in names:
        m = re.search(rf'<figure id="fig-{name}"><img alt="{name}" src="data:image/png;base64,([A-Za-z0-9+/=]+)"',
                      html)
        assert m, name
        assert base64.b64decode(m.group(1)).startswith(b"\x89PNG\r\n\x1a\n"), name
    assert html.count("<img ") == len(names)
    assert "http://" not in html and "https://" not in html and "<script" not in html and "<link" not in html
    assert (runs[0] / "report.pdf").read_bytes().startswith(b"%PDF")


def test_deterministic(runs, report, tmp_path, monkeypatch, capsys):
    """Same input, same SOURCE_DATE_EPOCH: the same bytes; another time: only the timestamp line differs."""
    for name in ("report.json", "report.html", "report.pdf"):
        assert (runs[0] / name).read_bytes() == (runs[1] / name).read_bytes(), name
    monkeypatch.setenv("SOURCE_DATE_EPOCH", str(int(EPOCH) + 3600))
    assert _main(_report_argv(tmp_path, "html"), capsys).returncode == 0
    for name in ("report.json", "report.html"):
        a = (runs[0] / name).read_text().splitlines()
        b = (tmp_path / name).read_text().splitlines()
        assert len(a) == len(b)
        diff = [(x, y) for x, y in zip(a, b) if x != y]
        assert len(diff) == 1, (name, diff[:3])
        assert "2023-11-14T22:13:20Z" in diff[0][0] and "2023-11-14T23:13:20Z" in diff[0][1]
    assert report["generated"] == "2023-11-14T22:13:20Z"


@pytest.mark.parametrize("argv, match", [
    (["--example", "hammond", "--operating", "240 rpm", "500 rpm"], r"operating = 240 \.\. 500 rpm: outside the "
     r"analysed speeds 100 \.\. 400 rpm.*--operating"),
    (["--example", "hammond", "--operating", "50 rpm", "265 rpm"], r"outside the analysed speeds.*--operating"),
    (["--example", "hammond", "--operating", "265 rpm", "240 rpm"], r"operating = .*lower speed must be below"),
    (["--example", "hammond", "--operating", "240 kg", "265 rpm"], r"operating"),
    (["--example", "hammond", "--format", "html,docx"], r"format = 'html,docx'"),
    (["--example", "one_damper_inoperative"], r"equal blades"),
    ([], r"give ROTOR.toml or --example NAME"),
    (["no-such-rotor.toml"], r"no-such-rotor\.toml"),
    (["--example", "hammond", "--uncertainty", "no-such-unc.toml"], r"no-such-unc\.toml"),
    (["--example", "hammond", "--floquet-points", "2"], r"floquet-points = '2'"),
])
def test_bad_input_one_line_exit_2(argv, match, tmp_path, capsys):
    proc = _main(["report", *argv, "--out", str(tmp_path), "--no-progress"], capsys)
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("coleman report: error: "), proc.stderr
    assert re.search(match, lines[0]), lines[0]
    assert not list(tmp_path.iterdir())   # nothing written


def test_interblade_damper_inoperative_equals_coleman_floquet(tmp_path, capsys):
    """A rotor with inter-blade dampers: the failure of the damper between blades 0 and 1 is a case of its own,
    equal to ``coleman floquet`` on coleman/examples/interblade_5blade_one_inoperative.toml."""
    rep = _json(_main(["report", "--example", "interblade_5blade", *OPERATING, "--floquet-points",
                       str(FLOQUET_POINTS), "--format", "html", "--no-progress", "--out", str(tmp_path), "--json"],
                      capsys))
    fl = _json(_main(["floquet", "--example", "interblade_5blade_one_inoperative", "--points", str(FLOQUET_POINTS),
                      "--rpm-min", "50", "--rpm-max", "450", "--json"], capsys))
    hub, ib = rep["single_failure"]["lag_damper_inoperative"]["cases"]
    assert (hub["damper"], ib["damper"]) == ("lag_damper", "interblade_damper")
    assert ib["label"] == "inter-blade damper between blades 0 and 1"
    for key in ("speed_range", "points", "stable", "unstable_ranges", "least_stable"):
        assert ib[key] == fl[key], key
    assert fl["unstable_ranges"], "the inoperative damper must matter in this example"
    assert any(v["case"] == "inter-blade damper between blades 0 and 1 inoperative" for v in rep["verdict"])
    # the least lag damper is compared with the equivalent hub damper of all the lag dampers (eq. D2)
    fitted = rep["least_damping"]["fitted"]["equivalent_lag_damper"]["value"]
    assert fitted == pytest.approx(300 + 4 * math.sin(math.pi / 5) ** 2 * 4e4 * 0.3**2 * math.cos(math.pi / 5) ** 2)
    html = (tmp_path / "report.html").read_text()
    assert html.count("<img") >= 5 and "Inter-blade damper between blades 0 and 1 inoperative" in html
