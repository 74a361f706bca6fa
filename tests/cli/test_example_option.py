"""``--example NAME``: the rotor files shipped with the package (issue 17).

The shipped files are the models they name (so they cannot drift from ``coleman.models``), each command
that reads a rotor file takes them, and a wrong or conflicting use is one line on stderr with exit 2.
"""

from __future__ import annotations

import math

import pytest

from coleman.io.rotor_file import load_rotor
from coleman.models import EXAMPLE_FILES, HAMMOND_1974, example_file, example_helicopter

from cli.test_cli import _assert_one_line_error, _main, _ok_json  # tests/ is on sys.path (conftest)


def test_every_listed_example_is_shipped_and_loads():
    for name in EXAMPLE_FILES:
        path = example_file(name)
        assert path.is_file() and path.parent.name == "examples" and path.parent.parent.name == "coleman"
        load_rotor(path, per_blade=True, airframe=True)


def test_hammond_file_is_the_model():
    cfg = load_rotor(example_file("hammond"))
    model = example_helicopter()
    for key in HAMMOND_1974:
        assert getattr(cfg.rotor, key) == pytest.approx(getattr(model, key), rel=1e-9, abs=1e-12), key
    a, b = cfg.rotor.to_rotor(), model.to_rotor()
    for key in ("A1", "A2", "A3", "s", "mu", "lambda_x", "lambda_y", "lambda_beta"):
        assert math.isclose(getattr(a, key), getattr(b, key), rel_tol=1e-9, abs_tol=1e-15), key


def test_one_damper_inoperative_file_is_hammond_with_blade_0_undamped():
    cfg = load_rotor(example_file("one_damper_inoperative"), per_blade=True)
    rotor = cfg.bladed_rotor()
    dampers = [b.lag_damper for b in rotor.blades]
    assert dampers[0] == 0.0 and all(d == pytest.approx(HAMMOND_1974["lag_damper"]) for d in dampers[1:])


@pytest.mark.parametrize("argv", [["stability", "--example", "hammond", "--json"],
                                  ["design", "min-damping", "--example", "rotor", "--range", "0 rpm", "400 rpm",
                                   "--json"],
                                  ["floquet", "--example", "one_damper_inoperative", "--points", "5", "--json"]])
def test_commands_take_the_example(argv, capsys):
    _ok_json(_main(argv, capsys))


def test_example_and_the_same_file_give_the_same_answer(capsys):
    by_name = _ok_json(_main(["stability", "--example", "rotor", "--json"], capsys))
    by_path = _ok_json(_main(["stability", str(example_file("rotor")), "--json"], capsys))
    assert by_name == by_path


@pytest.mark.parametrize("argv, says", [
    (["stability", "--example", "nope"], "invalid choice"),
    (["stability", "--example", "hammond", "x.toml"], "not both"),
    (["floquet"], "--example NAME"),
    (["sweep", "--uncertainty", "u.toml", "--out", "o"], "--example NAME"),
])
def test_bad_example_use_is_one_line(argv, says, capsys):
    assert says in _assert_one_line_error(_main(argv, capsys))
