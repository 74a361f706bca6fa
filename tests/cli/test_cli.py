"""Command line (``coleman stability``, ``coleman charts``) and the API's input validation.

Every command runs in a fresh interpreter (``python -m coleman.cli.app`` or the
installed ``coleman`` console script).  The subprocesses are independent, so a
module fixture starts them all at once and the tests read their results; on two
cores this keeps the file well under half a minute.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(ROOT))

import coleman  # noqa: E402
import coleman.io.units  # noqa: E402
from coleman import FloquetRequired, ParameterError, Rotor  # noqa: E402
from coleman.io.rotor_file import dumps_example, load_rotor  # noqa: E402

MODULE = [sys.executable, "-m", "coleman.cli"]
WORKED = ["stability", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1", "--s", "1"]
WORKED_WR = [*WORKED, "--wr", "155 cpm"]
W_R_155_CPM = 155 * 2 * math.pi / 60  # rad/s (1 cpm = 1 rpm as an angular speed)
SPEED_KEYS = ("omega", "rpm", "rad_s", "hz")
STABILITY_OPTIONS = ("--A1", "--A2", "--A3", "--s", "--mu", "--lambda-x", "--lambda-y", "--lambda-beta",
                     "--lambda-a", "--blades", "--omega-max", "--points", "--wr", "--json")


def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])])
    env.pop("PYTHONWARNINGS", None)
    return env


def _console_script() -> str | None:
    """The installed ``coleman`` script: next to this interpreter first, then on PATH."""
    path = os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")])
    return shutil.which("coleman", path=path)


def _run(argv: list[str], exe: list[str] | None = None, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([*(exe or MODULE), *argv], capture_output=True, text=True, cwd=cwd, env=_env(),
                          timeout=120)


# --- the commands ---------------------------------------------------------------

def _bad_file_cases(tmp: Path) -> dict:
    regular = tmp / "regular-file"
    regular.write_text("not a folder\n")
    unknown = tmp / "unknown-key.toml"
    unknown.write_text(dumps_example().replace("blade_mass =", "blade_mas ="))
    missing = tmp / "no-such-rotor.toml"
    return {
        "A1_nan": (["stability", "--A1", "nan", "--A2", "0.22", "--A3", "0.1"], r"\bA1\b"),
        "A1_not_a_number": (["stability", "--A1", "abc", "--A2", "0.22", "--A3", "0.1"], r"\bA1\b"),
        "A3_too_large": (["stability", "--A1", "0.07", "--A2", "0.22", "--A3", "0.6"], r"\bA3\b"),
        "blades_zero": ([*WORKED, "--blades", "0"], r"\bblades\b"),
        "blades_fraction": ([*WORKED, "--blades", "2.5"], r"\bblades\b"),
        "s_negative": (["stability", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1", "--s", "-1"],
                       r"(--s\b|(^|\s)s = )"),
        "floquet_two_blades_anisotropic": (["stability", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1",
                                            "--blades", "2", "--s", "2"], r"\bblades\b.*Floquet"),
        "A2_missing": (["stability", "--A1", "0.07", "--A3", "0.1"], r"(missing|required).*\bA2\b"),
        "points_too_few": ([*WORKED, "--points", "5"], r"\bpoints\b"),
        "omega_max_zero": ([*WORKED, "--omega-max", "0"], r"\bomega[-_]max\b"),
        "wr_wrong_dimension": ([*WORKED, "--wr", "3 kg"], r"\bw_?r\b.*(dimension|angular speed)"),
        "toml_missing_file": (["stability", str(missing)], re.escape(missing.name)),
        "toml_unknown_key": (["stability", str(unknown)], r"'blade_mas'.*did you mean 'blade_mass'"),
        "charts_format_gif": (["charts", "--out", str(tmp / "gif"), "--format", "gif"], r"\bformat\b.*gif"),
        "charts_dpi_too_small": (["charts", "--out", str(tmp / "dpi"), "--dpi", "5"], r"\bdpi\b"),
        "charts_out_under_regular_file": (["charts", "--out", str(regular / "sub"), "--format", "csv"],
                                          r"\bout\b.*regular-file.*cannot create folder"),
    }


BAD_IDS = [  # the keys of _bad_file_cases, known before any file is written
    "A1_nan", "A1_not_a_number", "A3_too_large", "blades_zero", "blades_fraction", "s_negative",
    "floquet_two_blades_anisotropic", "A2_missing", "points_too_few", "omega_max_zero", "wr_wrong_dimension",
    "toml_missing_file", "toml_unknown_key", "charts_format_gif", "charts_dpi_too_small",
    "charts_out_under_regular_file",
]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("cli")


@pytest.fixture(scope="module")
def rotor_file(workdir) -> Path:
    p = workdir / "rotor.toml"
    p.write_text(dumps_example(), encoding="utf-8")
    return p


@pytest.fixture(scope="module")
def bad_cases(workdir) -> dict:
    cases = _bad_file_cases(workdir)
    assert sorted(cases) == sorted(BAD_IDS)
    return cases


#: Bad-input cases that also run as a real process (the rest run ``main()`` in-process,
#: which is what the console script calls; an uncaught exception fails the test either way).
SUBPROCESS_BAD = ("A1_not_a_number", "A3_too_large", "toml_missing_file", "charts_out_under_regular_file")


@pytest.fixture(scope="module")
def runs(workdir, rotor_file, bad_cases) -> dict[str, subprocess.CompletedProcess]:
    """Run this file's subprocess commands (concurrently); results by name."""
    script = _console_script()
    jobs: dict[str, tuple[list[str], list[str] | None]] = {
        "worked_json": ([*WORKED_WR, "--json"], None),
        "worked_table": (WORKED_WR, None),
        "toml_json": (["stability", str(rotor_file), "--json"], None),
        "no_subcommand": ([], None),
        "help": (["--help"], [script] if script else None),
    }
    if script is not None:
        jobs["worked_json_script"] = ([*WORKED_WR, "--json"], [script])
    for name in SUBPROCESS_BAD:
        jobs[f"bad_{name}"] = (bad_cases[name][0], None)
    with ThreadPoolExecutor(max_workers=max(2, min(4, os.cpu_count() or 2))) as pool:
        futures = {k: pool.submit(_run, argv, exe, workdir) for k, (argv, exe) in jobs.items()}
        return {k: f.result() for k, f in futures.items()}


def _main(argv: list[str], capsys) -> subprocess.CompletedProcess:
    """``coleman ARGV`` in this process: exit status, stdout and stderr."""
    from coleman.cli.app import main

    try:
        rc = main(argv)
    except SystemExit as e:  # argparse: --help and usage errors
        rc = e.code
    out, err = capsys.readouterr()
    return subprocess.CompletedProcess(["coleman", *argv], rc, out, err)


def _ok_json(proc: subprocess.CompletedProcess) -> dict:
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    d = json.loads(proc.stdout)  # the whole of stdout is one JSON document ...
    assert isinstance(d, dict)   # ... and it is an object
    return d


def _speed_records(d: dict):
    """Every speed object of a JSON result, with a label for messages."""
    for i, r in enumerate(d["speed_range"]):
        yield f"speed_range[{i}]", r
    for key in ("shaft_critical", "point_e"):
        for i, r in enumerate(d[key]):
            yield f"{key}[{i}]", r
    for i, r in enumerate(d["unstable_ranges"]):
        for key in ("start", "end", "worst_mode"):
            if r[key] is not None:
                yield f"unstable_ranges[{i}].{key}", r[key]


def _assert_consistent_units(d: dict, w_r: float) -> None:
    for where, r in _speed_records(d):
        assert r["rad_s"] == pytest.approx(r["omega"] * w_r, rel=1e-12, abs=1e-12), where
        assert r["hz"] == pytest.approx(r["rad_s"] / (2 * math.pi), rel=1e-12, abs=1e-12), where
        assert r["rpm"] == pytest.approx(60 * r["hz"], rel=1e-12, abs=1e-12), where


# --- JSON contract -------------------------------------------------------------

def test_stability_json_worked_example_values(runs):
    d = _ok_json(runs["worked_json"])
    assert runs["worked_json"].stderr == ""
    assert {"shaft_critical", "unstable_ranges", "parameters", "point_e", "speed_range"} <= set(d)

    assert isinstance(d["shaft_critical"], list) and len(d["shaft_critical"]) == 1
    for rec in d["shaft_critical"]:
        assert set(SPEED_KEYS) <= set(rec)
    sc = d["shaft_critical"][0]
    assert sc["omega"] ** 2 == pytest.approx(0.779, abs=1e-3)
    assert sc["rpm"] == pytest.approx(136.8, abs=0.1)

    assert len(d["unstable_ranges"]) == 1
    for r in d["unstable_ranges"]:
        assert r["kind"] in {"self-excited", "shaft-critical"}
        for key in ("start", "end"):
            assert set(SPEED_KEYS) <= set(r[key]), key
        assert isinstance(r["max_growth"], float) and r["max_growth"] > 0
    r = d["unstable_ranges"][0]
    assert r["kind"] == "self-excited"
    assert r["start"]["rpm"] == pytest.approx(196.6, abs=0.1)
    assert r["end"]["rpm"] == pytest.approx(340.9, abs=0.1)
    assert r["start"]["omega"] < r["worst_mode"]["omega"] < r["end"]["omega"]
    assert d["stable"] is False


def test_stability_json_parameters_are_the_nondimensional_ones_used(runs):
    p = _ok_json(runs["worked_json"])["parameters"]
    assert p == {"A1": 0.07, "A2": 0.22, "A3": 0.1, "s": 1.0, "mu": 1.0, "lambda_x": 0.0, "lambda_y": 0.0,
                 "lambda_beta": 0.0, "lambda_a": 0.0, "blades": 4, "w_r": pytest.approx(W_R_155_CPM, rel=1e-12)}


def test_stability_json_speed_units_are_consistent_with_wr(runs):
    d = _ok_json(runs["worked_json"])
    _assert_consistent_units(d, W_R_155_CPM)
    r = d["unstable_ranges"][0]
    assert r["max_growth_per_s"] == pytest.approx(r["max_growth"] * W_R_155_CPM, rel=1e-12)


def test_stability_json_same_from_console_script(runs):
    if "worked_json_script" not in runs:
        pytest.skip("the `coleman` console script is not installed (pip install -e .)")
    assert _ok_json(runs["worked_json_script"]) == _ok_json(runs["worked_json"])


def test_stability_json_matches_api(runs):
    from coleman.io.units import parse_quantity

    rotor = Rotor(A1=0.07, A2=0.22, A3=0.1, s=1.0, w_r=parse_quantity("wr", "155 cpm", "angular_speed"))
    api = json.loads(coleman.stability(rotor).to_json())
    assert _ok_json(runs["worked_json"]) == api


def test_stability_json_without_wr_has_omega_but_no_rpm(capsys):
    d = _ok_json(_main([*WORKED, "--json"], capsys))
    records = list(_speed_records(d))
    assert len(records) >= 6  # speed range, shaft-critical, point E, start, end, worst mode
    for where, rec in records:
        assert "omega" in rec, where
        assert not {"rpm", "rad_s", "hz"} & set(rec), where
    assert d["parameters"]["w_r"] is None
    assert "max_growth_per_s" not in d["unstable_ranges"][0]
    assert d["shaft_critical"][0]["omega"] ** 2 == pytest.approx(0.779, abs=1e-3)


def test_stability_s_inf(capsys):
    d = _ok_json(_main([*WORKED[:-1], "inf", "--json"], capsys))
    assert d["parameters"]["s"] == "inf"
    assert d["shaft_critical"], "an anisotropic pylon still has shaft-critical speeds"


def test_stability_json_open_ended_range_has_null_end(capsys):
    from coleman.io.text import stability_text as format_table

    d = _ok_json(_main([*WORKED_WR, "--omega-max", "1.5", "--json"], capsys))
    assert d["speed_range"][1]["omega"] == 1.5
    last = d["unstable_ranges"][-1]
    assert last["end"] is None
    assert last["start"] is not None and last["start"]["rpm"] == pytest.approx(196.6, abs=0.1)
    assert "beyond the speed range" in format_table(d)


def test_stability_table_output(runs):
    proc = runs["worked_table"]
    assert proc.returncode == 0, proc.stderr
    assert "Shaft-critical" in proc.stdout
    assert "136.80 rpm" in proc.stdout
    assert "self-excited" in proc.stdout
    with pytest.raises(json.JSONDecodeError):
        json.loads(proc.stdout)


def test_stability_toml_rotor_file(runs, rotor_file):
    d = _ok_json(runs["toml_json"])
    cfg = load_rotor(rotor_file)
    w_r = cfg.rotor.to_rotor().w_r
    assert d["parameters"]["w_r"] == pytest.approx(w_r, rel=1e-12)
    assert w_r == pytest.approx(12.57, abs=0.01)  # as the example file's header says
    _assert_consistent_units(d, w_r)
    # the file's range = ["0 rpm", "400 rpm"] is the analysed speed range
    assert d["speed_range"][0]["rpm"] == pytest.approx(0.0, abs=1e-9)
    assert d["speed_range"][1]["rpm"] == pytest.approx(400.0, rel=1e-12)
    assert d["shaft_critical"], "the example rotor has shaft-critical speeds"
    for rec in d["shaft_critical"]:
        assert 0 <= rec["rpm"] <= 400


# --- bad input ---------------------------------------------------------------

def _assert_one_line_error(proc: subprocess.CompletedProcess) -> str:
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 1, proc.stderr
    assert proc.stderr.endswith("\n")
    assert proc.stdout == ""
    line = lines[0]
    assert line.startswith("coleman") and "error:" in line, line
    return line


@pytest.mark.parametrize("case", BAD_IDS)
def test_bad_input_exits_2_with_one_line_naming_the_parameter(bad_cases, case, capsys):
    argv, pattern = bad_cases[case]
    line = _assert_one_line_error(_main(argv, capsys))
    assert re.search(pattern, line), f"{line!r} does not match {pattern!r}"


@pytest.mark.parametrize("case", SUBPROCESS_BAD)
def test_bad_input_in_a_real_process_exits_2_with_one_line(runs, bad_cases, case):
    line = _assert_one_line_error(runs[f"bad_{case}"])
    pattern = bad_cases[case][1]
    assert re.search(pattern, line), f"{line!r} does not match {pattern!r}"


def test_bad_charts_options_create_nothing(bad_cases, workdir, capsys):
    for case in ("charts_format_gif", "charts_dpi_too_small", "charts_out_under_regular_file"):
        _assert_one_line_error(_main(bad_cases[case][0], capsys))
    assert (workdir / "regular-file").read_text() == "not a folder\n"
    assert not (workdir / "gif").exists() and not (workdir / "dpi").exists()


def test_no_subcommand_exits_2(runs):
    proc = runs["no_subcommand"]
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert len(proc.stderr.splitlines()) == 1
    assert proc.stdout.startswith("usage: coleman")  # a bare `coleman` prints the help
    assert "stability" in proc.stdout and "floquet" in proc.stdout


def test_version(capsys):
    proc = _main(["--version"], capsys)
    assert proc.returncode == 0 and proc.stdout.strip() == f"coleman {coleman.__version__}"


def test_wr_without_unit_hint_matches_the_rule(capsys):
    """A command-line option is text: the hint must not offer a plain number (issue 12)."""
    line = _assert_one_line_error(_main([*WORKED, "--wr", "155"], capsys))
    assert "has no unit; write e.g. '155 rad/s'" in line and "plain number" not in line
    with pytest.raises(ParameterError, match="unquoted number for SI"):  # a rotor file takes one
        coleman.io.units.parse_quantity("range", "155", "angular_speed")


def test_stability_table_prints_wr_with_units(runs):
    assert "w_r = 16.232 rad/s = 155 cpm" in runs["worked_table"].stdout


@pytest.mark.parametrize("argv", [["--help"], ["stability", "--help"], ["charts", "--help"], ["design", "--help"],
                                  ["design", "keep-out", "--help"], ["design", "min-damping", "--help"],
                                  ["identify", "--help"], ["identify", "added-mass", "--help"],
                                  ["identify", "decay", "--help"], ["identify", "modal", "--help"], ["sweep", "--help"],
                                  ["floquet", "--help"],
                                  ["simulate", "--help"]], ids=" ".join)
def test_every_command_has_help(argv, capsys):
    proc = _main(argv, capsys)
    assert proc.returncode == 0 and proc.stdout.startswith("usage: coleman") and proc.stderr == ""


@pytest.mark.parametrize("argv, match", [
    (["stability", "--A1", "0.07", "--A2", "inf", "--A3", "0.1"], "A2 = 'inf': must be a finite number"),
    (["stability", "--A1", "0.07", "--A2", "0.2", "--A3", "0.1", "--s", "nan"], "s = 'nan': must be a finite"),
    (["design", "min-damping", "--A1", "0.07", "--A2", "0.2", "--A3", "0.1", "--range", "0", "1",
      "--limit", "nan"], "limit = 'nan'"),
    (["design", "keep-out", "--A1", "0.07", "--A2", "0.2", "--A3", "0.1", "--range", "0", "1", "--parameter", "A2",
      "--bounds", "0", "inf"], "bounds = 'inf'"),
    (["sweep", "r.toml", "--uncertainty", "u.toml", "--out", "o", "--workers", "0"], "workers = '0': must be an "
     "integer >= 1"),
    (["floquet", "r.toml", "--rpm-min", "-5"], "rpm-min = '-5': must be a finite number >= 0"),
])
def test_one_number_rule_everywhere(argv, match, capsys):
    line = _assert_one_line_error(_main(argv, capsys))
    assert match in line, line


def test_design_rejects_rotor_file_with_nondimensional_options(capsys):
    line = _assert_one_line_error(_main(["design", "min-damping", "coleman/examples/rotor.toml", "--A1", "0.1",
                                         "--range", "0 rpm", "400 rpm"], capsys))
    assert "not both" in line


def test_min_damping_text_has_units_columns_and_deutsch_reason(capsys):
    proc = _main(["design", "min-damping", "coleman/examples/rotor.toml", "--range", "0 rpm", "400 rpm"], capsys)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    rows = [ln for ln in lines if ln.startswith(("  exact", "  report's", "  Deutsch's"))]
    assert len(rows) == 3 and len({ln.index(ln.split()[-1]) for ln in rows[:2]}) == 1  # values end in one column
    assert "anisotropic pylon" in rows[2]
    d = _ok_json(_main(["design", "min-damping", "coleman/examples/rotor.toml", "--range", "0 rpm", "400 rpm",
                        "--json"], capsys))
    q = d["physical"]["lag_damper"]
    assert q["unit"] == "N*m*s/rad" and f"{q['value']:.5g} N*m*s/rad" in proc.stdout
    # the rotor file writes lag_damper in ft*lbf*s/rad: the value is shown in that unit too
    ft_lbf = 1.3558179483314004
    assert f"{q['value'] / ft_lbf:.5g} ft*lbf*s/rad" in proc.stdout
    assert d["deutsch_criterion"] is None and "anisotropic" in d["deutsch_note"]
    assert [p["rpm"] for p in d["operating_range"]] == pytest.approx([0.0, 400.0], abs=1e-9)


# The CLI passes validation on to the API, so both report the same message.
SAME_MESSAGE = {
    "A3_too_large": lambda: Rotor(A1=0.07, A2=0.22, A3=0.6),
    "blades_zero": lambda: Rotor(A1=0.07, A2=0.22, A3=0.1, blades=0),
    "s_negative": lambda: Rotor(A1=0.07, A2=0.22, A3=0.1, s=-1.0),
    "floquet_two_blades_anisotropic": lambda: Rotor(A1=0.07, A2=0.22, A3=0.1, blades=2, s=2.0),
    "points_too_few": lambda: coleman.stability(Rotor(A1=0.07, A2=0.22, A3=0.1), points=5),
    "omega_max_zero": lambda: coleman.stability(Rotor(A1=0.07, A2=0.22, A3=0.1), omega_max=0.0),
}


@pytest.mark.parametrize("case", sorted(SAME_MESSAGE))
def test_cli_error_message_is_the_api_message(bad_cases, case, capsys):
    line = _assert_one_line_error(_main(bad_cases[case][0], capsys))
    with pytest.raises(coleman.ColemanError) as err:
        SAME_MESSAGE[case]()
    assert line == f"coleman stability: error: {err.value}"


# --- help ------------------------------------------------------------------------

def test_help_exits_0_in_a_real_process(runs):
    proc = runs["help"]
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("usage: coleman")
    assert "stability" in proc.stdout and "charts" in proc.stdout


@pytest.mark.parametrize("argv", [["--help"], ["stability", "--help"], ["charts", "--help"]], ids=" ".join)
def test_help_exits_0(argv, capsys):
    proc = _main(argv, capsys)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("usage: coleman")
    assert proc.stderr == ""


def test_stability_help_mentions_every_option(capsys):
    out = _main(["stability", "--help"], capsys).stdout
    missing = [opt for opt in STABILITY_OPTIONS if not re.search(re.escape(opt) + r"(?![\w-])", out)]
    assert not missing, missing
    assert "ROTOR.toml" in out


def test_charts_help_mentions_every_option(capsys):
    out = _main(["charts", "--help"], capsys).stdout
    for opt in ("--out", "--format", "--dpi", "--no-progress"):
        assert opt in out, opt


# --- the API's validation ---------------------------------------------------------

BASE = dict(A1=0.07, A2=0.22, A3=0.1)


@pytest.mark.parametrize(
    ("changes", "name"),
    [
        ({"A1": float("nan")}, "A1"),
        ({"A1": float("inf")}, "A1"),
        ({"A2": -0.1}, "A2"),
        ({"A3": 0.5}, "A3"),
        ({"A3": 0.7}, "A3"),
        ({"A3": 0.3, "mu": 0.5}, "A3"),  # A3 < min(1, mu)/2
        ({"s": -1.0}, "s"),
        ({"s": -math.inf}, "s"),
        ({"mu": 0.0}, "mu"),
        ({"blades": 0}, "blades"),
        ({"blades": 2.5}, "blades"),
        ({"blades": True}, "blades"),
        ({"w_r": 0.0}, "w_r"),
        ({"w_r": -1.0}, "w_r"),
        ({"lambda_beta": -0.1}, "lambda_beta"),
    ],
    ids=lambda v: v if isinstance(v, str) else "-".join(f"{k}={v[k]}" for k in v),
)
def test_rotor_rejects_bad_parameter(changes, name):
    with pytest.raises(ParameterError, match=rf"^{re.escape(name)} = ") as err:
        Rotor(**{**BASE, **changes})
    assert err.value.name == name
    assert isinstance(err.value, ValueError)  # ParameterError is also a ValueError


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"omega_max": -1.0}, "omega_max"),
        ({"omega_max": float("nan")}, "omega_max"),
        ({"points": 5}, "points"),
        ({"points": 100.0}, "points"),
        ({"omega_min": 2.0, "omega_max": 1.0}, "omega_max"),
    ],
    ids=lambda v: v if isinstance(v, str) else "-".join(f"{k}={v[k]}" for k in v),
)
def test_stability_rejects_bad_range(kwargs, name):
    with pytest.raises(ParameterError, match=rf"^{re.escape(name)} = ") as err:
        coleman.stability(Rotor(**BASE), **kwargs)
    assert err.value.name == name


@pytest.mark.parametrize("blades", [1, 2])
def test_rotor_one_or_two_blades_on_anisotropic_pylon_needs_floquet(blades):
    with pytest.raises(FloquetRequired, match="Floquet"):
        Rotor(**BASE, blades=blades, s=2.0)
    with pytest.raises(FloquetRequired):
        Rotor(**BASE, blades=blades, lambda_x=0.01)  # unequal pylon damping is anisotropic too
    Rotor(**BASE, blades=blades)  # isotropic pylon: fine


def test_rotor_file_with_nondimensional_options_is_rejected(tmp_path, capsys):
    from coleman.cli.app import main
    from coleman.io.rotor_file import dumps_example

    f = tmp_path / "rotor.toml"
    f.write_text(dumps_example())
    assert main(["stability", str(f), "--A1", "0.1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not both" in err[0] and "--A1" in err[0]
    assert main(["stability", str(f), "--omega-max", "2"]) == 2
    assert "--omega-max conflicts" in capsys.readouterr().err


def test_points_zero_is_rejected_not_defaulted(capsys):
    from coleman.cli.app import main

    assert main(["stability", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1", "--points", "0"]) == 2
    assert "points" in capsys.readouterr().err


def test_charts_only_rejects_unknown_figure(tmp_path, capsys):
    from coleman.cli.app import main

    assert main(["charts", "--out", str(tmp_path / "o"), "--only", "4,99", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "only" in err[0] and "99" in err[0]


def test_suspicious_plain_number_warns_on_one_line_each(tmp_path):
    """An unquoted stiffness_x = 420 is 420 N/m: legal, so the analysis runs, but w_r (0.40 rad/s) and
    s (2143) are implausible; each warning is one line on stderr, without Python's source echo."""
    text = (ROOT / "coleman" / "examples" / "rotor.toml").read_text().replace('"420 kN/m"', "420")
    assert "stiffness_x = 420 " in text
    path = tmp_path / "plain.toml"
    path.write_text(text)
    proc = _run(["stability", str(path)])
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 2 and all(x.startswith("coleman stability: warning: ") for x in lines), proc.stderr
    assert "w_r = sqrt(stiffness_x / M_x) = 0.3974 rad/s" in lines[0] and "s = stiffness_y / stiffness_x" in lines[1]
