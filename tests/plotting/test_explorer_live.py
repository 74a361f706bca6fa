"""The explorer's fast path: artists updated in place, cached background, coalesced slider events (issue 18)."""

from __future__ import annotations

import io
import time

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg", force=False)

from matplotlib.figure import Figure  # noqa: E402
from PIL import Image  # noqa: E402

from coleman.errors import ParameterError  # noqa: E402
from coleman.models import worked_example  # noqa: E402
from coleman.plotting import explorer as explore  # noqa: E402


def _pixels(data: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"), dtype=int)


def _full(fig) -> np.ndarray:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=fig.dpi)
    return _pixels(buf.getvalue())


SEQUENCE = [worked_example(A2=0.25), worked_example(A2=0.25, A3=0.13), worked_example(lambda_x=0.02, lambda_beta=0.05),
            worked_example(s=2.0, lambda_y=0.03), worked_example(s=0.0, A3=0.2), worked_example(blades=2),
            worked_example(blades=1), worked_example(A1=1.1), worked_example()]


def test_fast_picture_is_the_full_drawing():
    """After every update the blitted picture (cached background + moving artists) equals a full savefig."""
    fig = Figure(figsize=explore.FIGSIZE, dpi=100)
    explore.update(fig, worked_example())
    explore.render_image(fig)
    for rotor in SEQUENCE:
        explore.update(fig, rotor)
        fast = _pixels(explore.render_image(fig, "png"))
        full = _full(fig)
        assert fast.shape == full.shape == (620, 1000, 3)
        differ = np.abs(fast - full).max(axis=2) > 2
        # the same picture, but for a few pixels where a moving line crosses a static label's leader
        # (drawn in the other order); a missing or stale artist changes thousands
        assert differ.sum() <= 60, (rotor, np.argwhere(differ)[:10])


def test_update_reuses_the_artists():
    fig = Figure(figsize=explore.FIGSIZE)
    explore.update(fig, worked_example())
    axes = list(fig.axes)
    d = fig._coleman_dashboard
    lines = [a for pair in d.branches for a in pair]
    explore.update(fig, worked_example(A2=0.24, lambda_x=0.01))
    assert list(fig.axes) == axes and fig._coleman_dashboard is d
    assert [a for pair in d.branches for a in pair][:len(lines)] == lines   # set_data, not new lines
    assert all(line.axes is axes[0] for line in lines)


def test_damped_branches_solid_and_growing_parts_highlighted():
    snap = explore.dashboard(worked_example(lambda_x=0.02, lambda_beta=0.05))
    d = snap.figure._coleman_dashboard
    grown = [u for _, u in d.branches if np.isfinite(u.get_ydata()).any()]
    stable = [s for s, _ in d.branches if np.isfinite(s.get_ydata()).any()]
    assert grown and stable                                    # the self-excited mode grows somewhere
    assert all(s.get_linestyle() == "-" for s in stable) and all(u.get_color() == "tab:red" for u in grown)
    labels = [t.get_text() for t in snap.figure.axes[0].get_legend().get_texts()]
    assert any("stable" in t for t in labels) and any("growing" in t for t in labels)
    # a well-damped rotor has no growing part at all
    calm = explore.dashboard(worked_example(lambda_x=0.5, lambda_y=0.5, lambda_beta=0.5))
    assert calm.result.stable
    assert not any(np.isfinite(u.get_ydata()).any() for _, u in calm.figure._coleman_dashboard.branches)


def test_growth_limits_take_few_values():
    tops = {explore._growth_limits(np.array([0.0, g]))[1] for g in np.linspace(0.1, 0.17, 30)}
    assert tops <= {0.2}
    lo, hi = explore._growth_limits(np.array([-0.5, 0.01]))
    assert lo <= -0.5 and hi >= 0.011


def test_render_image_formats_and_bad_input():
    fig = explore.dashboard().figure
    assert explore.render_image(fig, "jpeg")[:2] == b"\xff\xd8"
    with pytest.raises(ParameterError, match="fmt"):
        explore.render_image(fig, "gif")
    with pytest.raises(ParameterError, match="quality"):
        explore.render_image(fig, "jpeg", quality=100)


def test_explorer_app_ends_on_the_last_value():
    pytest.importorskip("ipywidgets")
    from coleman.plotting.explorer_widget import ExplorerApp

    app = ExplorerApp()
    assert app.frames == 1 and "136.8 rpm" in app.readout.outputs[0]["text"]
    first = app.image.value
    a2 = app.controls["A2"]
    for v in (0.23, 0.24, 0.25, 0.26, 0.27):          # a burst, faster than one update
        a2.value = v
    deadline = time.monotonic() + 30
    # the app sets its snapshot after the picture and the readout: wait for the last value's snapshot
    while time.monotonic() < deadline and (app._pending is not None or app.snapshot.result.rotor.A2 != 0.27):
        time.sleep(0.02)
    assert app.snapshot.result.rotor.A2 == pytest.approx(0.27)
    assert "A2 = 0.27" in app.readout.outputs[0]["text"]
    assert 2 <= app.frames <= 6 and app.image.value != first


def test_explorer_app_reports_bad_controls():
    pytest.importorskip("ipywidgets")
    from coleman.plotting.explorer_widget import ExplorerApp

    app = ExplorerApp(threaded=False)
    app.controls["s"].value = 2.0
    app.controls["blades"].value = 2                    # two blades need an isotropic pylon
    assert app.readout.outputs[0]["text"].startswith("not analysed")
    with pytest.raises(ParameterError, match="image_format"):
        ExplorerApp(image_format="gif")
