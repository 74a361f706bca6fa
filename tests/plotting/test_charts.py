"""Figure regeneration (coleman.plotting.figures, charts/regenerate.py) and atomic file output (coleman.io.files)."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(ROOT))

import coleman.io.files as fileio  # noqa: E402
from coleman.plotting.figures import regenerate  # noqa: E402
from coleman.io.files import atomic_write  # noqa: E402

STEMS = ("fig02_whirl_speeds", "fig03_complex_frequency", "fig04_chart_s1", "fig05_chart_s_inf", "fig06_chart_s0",
         "fig07_real_imaginary_s1", "fig08_real_imaginary_s_inf", "fig09_real_imaginary_s1_light",
         "fig10_required_damping", "fig11_two_blade_chart")
DATA = tuple(f"{s}.csv" for s in STEMS) + tuple(f"{s}_line_AB.json" for s in STEMS[2:5])
PNGS = tuple(f"{s}.png" for s in STEMS)
CSVS = ("fig02_whirl_speeds.csv", "fig03_complex_frequency.csv")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# worked example (README): shaft-critical speed and the ends of the unstable range, per w_r
OMEGA_SHAFT_CRITICAL = 0.882592
OMEGA_UNSTABLE = (1.268572, 2.199101)


def _leftovers(folder: Path) -> list[str]:
    return [p.name for p in folder.iterdir() if p.name.startswith(".") or p.name.endswith(".tmp")]


def _read_csv(path: Path) -> tuple[list[str], list[list[float]]]:
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in r] for r in rows[1:]]


@pytest.fixture(scope="module")
def charts(tmp_path_factory):
    """Two API runs into separate folders (images once, data twice): (folder, written paths) each."""
    runs = []
    for name, fmt in (("first", "png,csv"), ("second", "csv")):
        out = tmp_path_factory.mktemp(name) / "charts"  # created by regenerate
        runs.append((out, regenerate(out, formats=fmt, dpi=60, progress=False)))
    return runs


def test_regenerate_writes_every_figure_image_and_data(charts):
    out, written = charts[0]
    assert sorted(p.name for p in out.iterdir()) == sorted(DATA + PNGS)
    assert sorted(Path(p) for p in written) == sorted(out / n for n in DATA + PNGS)
    for name in PNGS:
        assert (out / name).read_bytes().startswith(PNG_SIGNATURE), name
    for name in CSVS:
        header, rows = _read_csv(out / name)
        assert header[0] == "omega" and len(rows) > 100, name
        assert all(len(r) == len(header) for r in rows), name


def test_regenerate_data_is_deterministic(charts):
    (a, _), (b, _) = charts
    for name in DATA:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name


def test_regenerate_leaves_no_temporary_files(charts):
    for out, _ in charts:
        assert _leftovers(out) == []


def test_regenerate_script_matches_api(charts, tmp_path):
    out = tmp_path / "script"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]))
    proc = subprocess.run([sys.executable, "charts/regenerate.py", "--out", str(out), "--format", "csv",
                           "--only", "2,3", "--no-progress"], capture_output=True, text=True, cwd=ROOT, env=env,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in out.iterdir()) == sorted(CSVS)  # csv only: no images
    api, _ = charts[0]
    for name in CSVS:
        assert (out / name).read_bytes() == (api / name).read_bytes(), name


def test_fig2_csv_has_shaft_critical_branch_on_omega(charts):
    out, _ = charts[0]
    header, rows = _read_csv(out / "fig02_whirl_speeds.csv")
    re_cols = [i for i, h in enumerate(header) if h.startswith("re_")]
    assert len(re_cols) == (len(header) - 1) // 2 and re_cols
    row = min(rows, key=lambda r: abs(r[0] - 0.8826))
    omega = row[0]
    assert omega == pytest.approx(OMEGA_SHAFT_CRITICAL, abs=1e-6)  # the exact speed is on the grid
    gaps = [abs(row[i] - omega) for i in re_cols]
    assert min(gaps) <= 1e-6, f"no branch with Re w_f = omega = {omega}: {gaps}"


def test_fig3_csv_spans_the_unstable_range_with_growth(charts):
    out, _ = charts[0]
    header, rows = _read_csv(out / "fig03_complex_frequency.csv")
    assert header == ["omega", "re_w_f", "im_w_f"]
    assert rows[0][0] == pytest.approx(OMEGA_UNSTABLE[0], abs=1e-6)
    assert rows[-1][0] == pytest.approx(OMEGA_UNSTABLE[1], abs=1e-6)
    assert all(r[2] < 0 for r in rows[1:-1])  # Im w_f < 0: the motion grows inside the range


# --- atomic writes --------------------------------------------------------------

def _boom(*args, **kwargs):
    raise OSError(28, "No space left on device (simulated)")


def test_atomic_write_interrupted_at_rename_leaves_no_file(tmp_path, monkeypatch):
    monkeypatch.setattr(fileio.os, "replace", _boom)
    target = tmp_path / "out.csv"
    with pytest.raises(OSError, match="simulated"):
        atomic_write(target, b"data")
    assert not target.exists()
    assert list(tmp_path.iterdir()) == []


def test_atomic_write_interrupted_while_writing_leaves_no_file(tmp_path, monkeypatch):
    monkeypatch.setattr(fileio.os, "fsync", _boom)
    target = tmp_path / "out.csv"
    with pytest.raises(OSError, match="simulated"):
        atomic_write(target, "data")
    assert list(tmp_path.iterdir()) == []


def test_atomic_write_interrupted_keeps_previous_file(tmp_path, monkeypatch):
    target = tmp_path / "out.csv"
    target.write_bytes(b"old")

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(fileio.os, "replace", interrupt)
    with pytest.raises(KeyboardInterrupt):
        atomic_write(target, b"new")
    assert target.read_bytes() == b"old"
    assert list(tmp_path.iterdir()) == [target]


def test_atomic_write_writes_with_umask_permissions(tmp_path):
    target = tmp_path / "out.csv"
    assert atomic_write(target, "a,b\n") == target
    assert target.read_bytes() == b"a,b\n"
    assert atomic_write(target, b"c\n") == target  # replaces
    assert target.read_bytes() == b"c\n"
    umask = os.umask(0)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask
    assert _leftovers(tmp_path) == []


# ---- readable figures: labels apart, legends complete, one drawing per kind, no global backend change ----

def _text_boxes(fig, texts):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.text import Text

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    return [Text.get_window_extent(t, renderer) for t in texts]   # the text alone, not an annotation's leader


def _overlapping(boxes):
    return [(i, j) for i in range(len(boxes)) for j in range(i + 1, len(boxes)) if boxes[i].overlaps(boxes[j])]


def _named(texts, values) -> set:
    """The ``A3`` values named by labels: ``"0.1"`` names one, ``"0.3\u20130.02"`` the run from 0.3 to 0.02."""
    order = sorted(values)
    named = set()
    for t in texts:
        if "\u2013" in t:
            a, b = sorted(float(v) for v in t.split("\u2013"))
            assert a in order and b in order, t
            named |= {v for v in order if a <= v <= b}
        else:
            named.add(float(t))
    return named


@pytest.mark.parametrize("s, contour_exits", [(1.0, 5), (float("inf"), 10), (0.0, 10)])
def test_chart_contour_labels_do_not_overlap(s, contour_exits):
    """Figs. 4-6: every contour label stands apart from every other, and bunches that leave the chart too close
    together to label one by one get one label for the run (they were a pile of leaders, issue 18)."""
    from matplotlib.figure import Figure
    from matplotlib.text import Annotation

    from coleman.theory.charts import stability_chart

    chart = stability_chart(s, x_max=5.0, y_max=2.5)
    fig = Figure(figsize=(7.5, 6.2), layout="constrained")
    ax = fig.subplots()
    arts = chart.plot(ax=ax, rotor_line=(0.07, 0.22), mark_A3=0.1 if s == 1.0 else None)
    labels = [a for a in arts if isinstance(a, Annotation)]
    leaders = [a for a in labels if a.arrow_patch is not None]   # shaft-critical: above the frame, with a leader
    assert 1 <= len(leaders) < contour_exits                       # fewer labels than contours leaving the top
    values = (0.02, 0.05, 0.1, 0.2, 0.3)
    assert _named([a.get_text() for a in leaders], values) == set(values)
    boxes = _text_boxes(fig, labels + [ax.title])
    assert not _overlapping(boxes), [(labels[i].get_text(), labels[j].get_text()) for i, j in _overlapping(boxes)
                                     if j < len(labels)]


def test_labels_bunch_only_where_they_would_pile_up():
    from coleman.plotting.stability_charts import _bunch

    tight = [(f"{a:g}", 1.0 + 0.005 * k, 2.5, "0.3") for k, a in enumerate((0.3, 0.2, 0.1, 0.05, 0.02))]
    wide = [(f"{a:g}", 1.0 + 0.6 * k, 2.5, "k") for k, a in enumerate((0.3, 0.2, 0.1))]
    out = _bunch(tight + wide, per_pt=5.0 / 400, fontsize=7)
    assert [t for t, *_ in out] == ["0.3\u20130.02", "0.3", "0.2", "0.1"]
    assert out[0][1] == pytest.approx(1.01)            # at the middle of the run
    # two close labels stay two (spreading them moves them little); another colour never joins a run
    pair = [("0.1", 1.0, 2.5, "k"), ("0.2", 1.01, 2.5, "k"), ("0.3", 1.02, 2.5, "0.3")]
    assert [t for t, *_ in _bunch(pair, per_pt=5.0 / 400, fontsize=7)] == ["0.1", "0.2", "0.3"]


def test_two_blade_chart_labels_apart_and_legend():
    """Fig. 11 and the explorer's two-blade panel come from one function; its labels do not overlap."""
    from matplotlib.figure import Figure
    from matplotlib.text import Annotation

    from coleman.plotting.stability_charts import plot_two_blade_chart
    from coleman.theory.charts import REPORT_A3, two_blade_chart

    fig = Figure(figsize=(7, 5.2), layout="constrained")
    ax = fig.subplots()
    arts = plot_two_blade_chart(two_blade_chart(REPORT_A3, x_max=1.0, y_max=2.5), ax=ax, own_A3=0.15,
                                rotor_line=(0.07, 0.22), y_max=2.5)
    labels = [a for a in arts if isinstance(a, Annotation)]
    assert sorted(a.get_text() for a in labels) == sorted(f"{v:g}" for v in REPORT_A3)
    assert not _overlapping(_text_boxes(fig, labels))
    names = ax.get_legend_handles_labels()[1]
    assert any("eq. 38" in n for n in names) and any(r"\omega^2 = 1" in n for n in names)
    assert any("this rotor" in n for n in names) and any("0.07" in n for n in names)
    assert ax.get_ylim() == (0.0, 2.5)


def test_fig2_legend_names_the_band_and_the_dotted_lines():
    from matplotlib.figure import Figure

    from coleman.core.analysis import stability
    from coleman.models import worked_example

    ax = Figure().subplots()
    stability(worked_example(), omega_max=2.6, points=201).plot(ax=ax)
    names = ax.get_legend_handles_labels()[1]
    assert "unstable range (self-excited)" in names
    assert any("complex pair" in n for n in names)
    assert any(n.startswith("A:") for n in names) and any(n.startswith("B, D:") for n in names)
    assert any(n.startswith("E:") for n in names)


def test_whirl_on_an_rpm_axis_is_the_same_drawing_scaled():
    """The ground check draws whirl speeds with plot_whirl's speed_scale, not a copy of it."""
    from matplotlib.figure import Figure

    from coleman.core.analysis import stability
    from coleman.models import worked_example
    from coleman.plotting.whirl import plot_whirl

    res = stability(worked_example(), omega_max=2.6, points=201)
    a, b = Figure().subplots(), Figure().subplots()
    plain = plot_whirl(res.whirl, ax=a)
    rpm = plot_whirl(res.whirl, ax=b, speed_scale=120.0, speed_unit="rpm", whirl_unit="cycles/min")
    assert len(plain) == len(rpm)
    for p, r in zip(plain, rpm):
        np.testing.assert_allclose(r.get_xdata(), 120.0 * p.get_xdata())
        np.testing.assert_allclose(r.get_ydata(), 120.0 * p.get_ydata())
    assert "rpm" in b.get_xlabel() and "cycles/min" in b.get_ylabel() and r"\omega/\omega_r" in a.get_xlabel()


def test_spread_keeps_order_gap_and_bounds():
    from coleman.plotting.stability_charts import _spread

    wish = np.array([0.95, 0.9, 0.93, 0.99, 0.98, 3.0])
    got = _spread(wish, 0.2, 0.0, 5.0)
    order = np.argsort(wish, kind="stable")
    assert np.all(np.diff(got[order]) >= 0.2 - 1e-12)
    assert got[5] == pytest.approx(3.0)           # a label far from the crowd stays where it is
    assert np.mean(got[:5]) == pytest.approx(np.mean(wish[:5]))
    edge = _spread([0.0, 0.01, 0.02], 0.5, 0.0, 5.0)
    assert edge.min() >= 0.0 and np.all(np.diff(np.sort(edge)) >= 0.5 - 1e-12)


def test_library_code_selects_no_matplotlib_backend():
    """No ``matplotlib.use`` in the package: the chart driver and the CLI draw on bare Figures."""
    import re

    hits = [str(p.relative_to(ROOT)) for p in (ROOT / "coleman").rglob("*.py")
            if re.search(r"matplotlib\.use\(|\bmpl\.use\(", p.read_text())]
    assert hits == []
