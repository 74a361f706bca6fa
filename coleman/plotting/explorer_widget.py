"""The notebook's interactive explorer: ipywidgets controls over :func:`coleman.plotting.explorer.update`.

:class:`ExplorerApp` lays out sliders for Coleman's parameters, an image of
the dashboard and a text readout.  A slider move updates the figure's
artists in place (:func:`~coleman.plotting.explorer.update`) and sends only
a new PNG of it to the browser (:func:`~coleman.plotting.explorer.render_image`:
cached background, moving artists drawn on it, sent as JPEG in an ``ipywidgets.Image``, no
figure re-rendering and no output-area churn).

Slider events are coalesced so that the last value always wins: an event
only records the controls' values and wakes one worker thread; the worker
draws the newest values, and if more events came in while it drew, it draws
once more with the newest values then.  A burst of key presses therefore
costs at most two redraws after the last press, and ends on the last value.

The first drawing happens in the calling thread, so that headless execution
(nbclient) records the picture and the readout in the widget state.
ipywidgets is imported when an :class:`ExplorerApp` is made, not before.
"""

from __future__ import annotations

import threading
import time

from ..errors import ColemanError, ParameterError
from .explorer import FIGSIZE, S_OPTIONS, render_image, rotor_from_controls, update

__all__ = ["ExplorerApp"]

_LABEL_WIDTH = "110px"   # fits "s = K_y/K_x" and "omega_max" in the widget font
_WIDTH = "330px"


class ExplorerApp:
    """Sliders, a dashboard image and a readout, for one rotor at a time.

    Parameters
    ----------
    omega_max : float
        Initial upper end of the speed range, in ``w_r``.
    figsize : tuple of float
        Figure size in inches (100 dpi: the default is 1000 px wide).
    threaded : bool
        Draw slider moves in a worker thread (coalescing bursts; the default).
        ``False`` draws each event in the calling thread.
    image_format : {"jpeg", "png"}
        Picture sent to the browser: JPEG (quality 92, no chroma subsampling;
        encodes in about 4 ms) or PNG (lossless, about 20 ms).

    Attributes
    ----------
    widget : ipywidgets.VBox
        The whole explorer: ``display(app.widget)``.
    controls : dict
        The control widgets by parameter name.
    image : ipywidgets.Image
    readout : ipywidgets.Output
        The text readout and the timing of the last update.
    snapshot : Snapshot
        What the last update drew.
    frames : int
        How many pictures were sent.

    Examples
    --------
    >>> app = ExplorerApp()                                      # doctest: +SKIP
    >>> display(app.widget)                                      # doctest: +SKIP
    """

    def __init__(self, omega_max: float = 2.5, *, figsize=FIGSIZE, threaded: bool = True,
                 image_format: str = "jpeg"):
        import ipywidgets as widgets
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self._w = widgets
        self.fig = Figure(figsize=figsize, dpi=100)
        FigureCanvasAgg(self.fig)
        self.threaded = bool(threaded)
        if image_format not in ("png", "jpeg"):
            raise ParameterError("image_format", image_format, "must be 'png' or 'jpeg'")
        self.format = image_format
        self.frames = 0
        self.snapshot = None
        self._lock = threading.Condition()
        self._pending = None
        self._worker = None

        def slider(name, label, value, lo, hi, step, fmt=".2f"):
            w = widgets.FloatSlider(value=value, min=lo, max=hi, step=step, description=label,
                                    readout_format=fmt, continuous_update=False,
                                    style={"description_width": _LABEL_WIDTH}, layout=widgets.Layout(width=_WIDTH))
            w.add_class(f"coleman-{name}")
            return w

        c = {
            "A1": slider("A1", r"$A_1$", 0.07, 0.0, 1.2, 0.01),
            "A2": slider("A2", r"$A_2$", 0.22, 0.0, 1.0, 0.01),
            "A3": slider("A3", r"$A_3$", 0.10, 0.01, 0.45, 0.01),
            "s": widgets.Dropdown(options=list(S_OPTIONS), value=1.0, description=r"$s = K_y/K_x$",
                                  style={"description_width": _LABEL_WIDTH}, layout=widgets.Layout(width=_WIDTH)),
            "lambda_x": slider("lambda_x", r"$\lambda_x$", 0.0, 0.0, 0.3, 0.005, ".3f"),
            "lambda_y": slider("lambda_y", r"$\lambda_y$", 0.0, 0.0, 0.3, 0.005, ".3f"),
            "lambda_beta": slider("lambda_beta", r"$\lambda_\beta$", 0.0, 0.0, 0.3, 0.005, ".3f"),
            "lambda_a": slider("lambda_a", r"$\lambda_a$", 0.0, 0.0, 0.3, 0.005, ".3f"),
            "blades": widgets.IntSlider(value=4, min=1, max=8, description=r"blades $n$", continuous_update=False,
                                        style={"description_width": _LABEL_WIDTH},
                                        layout=widgets.Layout(width=_WIDTH)),
            "omega_max": slider("omega_max", r"$\omega_{\max}$", float(omega_max), 1.0, 4.0, 0.25),
            "exact": widgets.Checkbox(value=False, description="exact ends (slower)", indent=False),
        }
        c["blades"].add_class("coleman-blades")
        c["s"].add_class("coleman-s")
        self.controls = c
        self.image = widgets.Image(format=self.format, layout=widgets.Layout(width=f"{int(figsize[0] * 100)}px"))
        self.readout = widgets.Output()
        ui = widgets.HBox([widgets.VBox([c["A1"], c["A2"], c["A3"], c["s"]]),
                           widgets.VBox([c["lambda_x"], c["lambda_y"], c["lambda_beta"], c["lambda_a"]]),
                           widgets.VBox([c["blades"], c["omega_max"], c["exact"]])])
        self.widget = widgets.VBox([ui, self.image, self.readout])
        self.widget.add_class("coleman-explorer")
        self.draw(self.values())
        for w in c.values():
            w.observe(self._changed, names="value")

    def values(self) -> dict:
        """The controls' current values."""
        return {k: w.value for k, w in self.controls.items()}

    def draw(self, values: dict, since: float | None = None) -> None:
        """Analyse and draw the rotor of ``values`` (a :meth:`values` dict) now, in this thread.

        ``since`` (a ``time.perf_counter()`` value: when the slider event came in) adds the time from the
        event to the picture's dispatch to the readout.
        """
        v = dict(values)
        omega_max, exact = v.pop("omega_max"), v.pop("exact")
        try:
            rotor = rotor_from_controls(**v)
        except ColemanError as err:
            self._text(f"not analysed: {err}")
            return
        snap = update(self.fig, rotor, omega_max=omega_max, exact=exact)
        t1 = time.perf_counter()
        png = render_image(self.fig, self.format)
        t2 = time.perf_counter()
        sec = snap.seconds
        self.image.value = png      # the picture first: the page shows it before it re-flows the text
        self._text(f"{snap.text}\nupdate: {1e3 * sec['total']:.0f} ms (analysis {1e3 * sec['analysis']:.0f} ms, "
                   f"chart {1e3 * sec['chart']:.0f} ms, artists {1e3 * sec['draw']:.0f} ms), "
                   f"picture {1e3 * (t2 - t1):.0f} ms, {len(png) // 1024} KB"
                   + ("" if since is None else f"; event to picture sent {1e3 * (time.perf_counter() - since):.0f} ms")
                   + "\n")
        self.frames += 1
        self.snapshot = snap  # last: a new snapshot means the picture and the readout are shown

    def _text(self, text: str) -> None:
        self.readout.outputs = ({"output_type": "stream", "name": "stdout", "text": text},)

    def _changed(self, change) -> None:
        if not self.threaded:
            self.draw(self.values(), time.perf_counter())
            return
        with self._lock:
            self._pending = (self.values(), time.perf_counter())
            if self._worker is None or not self._worker.is_alive():
                self._worker = threading.Thread(target=self._run, name="coleman-explorer", daemon=True)
                self._worker.start()
            self._lock.notify()

    def _run(self) -> None:
        while True:
            with self._lock:
                if self._pending is None:
                    self._lock.wait(timeout=30.0)
                    if self._pending is None:
                        self._worker = None
                        return
                (values, since), self._pending = self._pending, None
            try:
                self.draw(values, since)
            except Exception as err:   # noqa: BLE001  (shown to the user; the worker keeps serving)
                self._text(f"update failed: {type(err).__name__}: {err}")
