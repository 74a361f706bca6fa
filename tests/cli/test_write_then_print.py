"""The one ending of the commands, :func:`coleman.cli.options.write_then_print`."""

import json

import pytest

from coleman.cli.options import write_then_print


def _line(fig):
    fig.subplots().plot([0, 1], [1, 0])


def test_plot_then_text_names_the_plot(tmp_path, capsys):
    d = {"a": 1}
    assert write_then_print(d, False, "TEXT", figures=[(tmp_path / "p.svg", (3, 2), _line)]) == 0
    assert capsys.readouterr().out == f"TEXT\nPlot written to {tmp_path / 'p.svg'}\n"
    assert d["plot"] == str(tmp_path / "p.svg") and (tmp_path / "p.svg").read_text().startswith("<?xml")


def test_json_is_the_dict_with_the_plot_and_the_text_is_not_made(tmp_path, capsys):
    def text():
        raise AssertionError("text made with --json")

    write_then_print({"a": 1.5}, True, text, figures=[(tmp_path / "p.png", (3, 2), _line)])
    out = capsys.readouterr().out
    assert json.loads(out) == {"a": 1.5, "plot": str(tmp_path / "p.png")}
    assert out == json.dumps({"a": 1.5, "plot": str(tmp_path / "p.png")}, indent=2) + "\n"


def test_no_plot_asked_for(capsys):
    d = {"a": 1}
    write_then_print(d, False, lambda: print("line 1\nline 2"), figures=[(None, (3, 2), _line)])
    assert capsys.readouterr().out == "line 1\nline 2\n" and d == {"a": 1}


def test_out_folder_figures_and_summary(tmp_path, capsys):
    d = {"files": ["a.png", "b.png", "summary.json"]}
    figures = [(tmp_path / "a.png", (3, 2), _line), (tmp_path / "b.png", (3, 2), _line)]
    write_then_print(d, True, "unused", figures=figures, plot_key=None, summary=tmp_path / "summary.json")
    out = capsys.readouterr().out
    assert (tmp_path / "summary.json").read_text() == out and json.loads(out) == d   # no "plot" key
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.png", "b.png", "summary.json"]


def test_silent_plot_key_none(tmp_path, capsys):
    write_then_print({}, False, "T", figures=[(tmp_path / "p.png", (3, 2), _line)], plot_key=None, layout=None,
                     dpi=50)
    assert capsys.readouterr().out == "T\n" and (tmp_path / "p.png").stat().st_size > 0


def test_a_failing_figure_leaves_no_file_and_prints_nothing(tmp_path, capsys):
    def broken(fig):
        raise ValueError("cannot draw")

    with pytest.raises(ValueError, match="cannot draw"):
        write_then_print({}, True, "T", figures=[(tmp_path / "p.png", (3, 2), broken)],
                         summary=tmp_path / "summary.json")
    assert not list(tmp_path.iterdir()) and capsys.readouterr().out == ""


def test_nan_is_refused_before_anything_is_printed(tmp_path, capsys):
    with pytest.raises(ValueError):
        write_then_print({"x": float("nan")}, True, "T", summary=tmp_path / "summary.json")
    assert not list(tmp_path.iterdir()) and capsys.readouterr().out == ""
