"""Drive the interactive explorer notebook in a real browser: JupyterLab plus headless Chromium (playwright).

Used by ``tests/browser/test_explorer_browser.py`` and
``benchmarks/bench_explorer_browser.py``.  :func:`jupyterlab` starts JupyterLab
on ``127.0.0.1`` with a random token, a temporary working directory holding a
copy of the notebook and temporary config, data and settings directories (so
the user's own JupyterLab state plays no part), with this repository first on
the kernel's ``PYTHONPATH``.  :class:`Explorer` opens the notebook in
Chromium (``/usr/bin/chromium`` by default, never a downloaded browser), runs
all cells, and moves the explorer's controls with the keyboard.

Redraws are observed in the page: a ``MutationObserver`` on the explorer's
cell records the time (``performance.now()``) at which each new or changed
``<img>`` in its output has *loaded*, i.e. the new picture is decoded and on
screen; a capturing ``keydown`` listener records each key press.  The
press-to-redraw latency of a move is the first such load after its key press.
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOK = ROOT / "notebooks" / "02_interactive_explorer.ipynb"
CHROMIUM = os.environ.get("COLEMAN_CHROMIUM", "/usr/bin/chromium")

# controls moved by the test and the benchmark: (css class on the widget, index among the sliders, readout name)
CONTROLS = {"A2": ("coleman-A2", 1, "A2"), "A3": ("coleman-A3", 2, "A3"), "lambda_x": ("coleman-lambda_x", 3, None)}

_OBSERVER_JS = """
(cell) => {
  window.__redraws = [];
  window.__keys = [];
  document.addEventListener('keydown', () => window.__keys.push(performance.now()), true);
  const seen = new WeakMap();
  const onload = (img) => {
    const src = img.getAttribute('src') || '';
    if (seen.get(img) === src) return;
    seen.set(img, src);
    const done = () => window.__redraws.push({t: performance.now(), text: cell.innerText});
    if (img.complete && img.naturalWidth > 0) { done(); } else { img.addEventListener('load', done, {once: true}); }
  };
  const obs = new MutationObserver((muts) => {
    for (const m of muts) {
      if (m.type === 'attributes' && m.target.tagName === 'IMG') onload(m.target);
      for (const n of m.addedNodes || []) {
        if (n.tagName === 'IMG') onload(n);
        else if (n.querySelectorAll) n.querySelectorAll('img').forEach(onload);
      }
    }
  });
  obs.observe(cell, {subtree: true, childList: true, attributes: true, attributeFilter: ['src']});
  cell.querySelectorAll('img').forEach((img) => seen.set(img, img.getAttribute('src') || ''));
}
"""


def missing() -> str | None:
    """Why the browser test cannot run here (``None`` if it can)."""
    if not Path(CHROMIUM).exists():
        return f"no Chromium at {CHROMIUM} (apt-get install chromium)"
    for mod in ("playwright", "jupyterlab", "ipywidgets", "ipykernel"):
        try:
            __import__(mod)
        except ImportError:
            return f"{mod} is not installed (python -m pip install {mod})"
    return None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def jupyterlab(notebook: Path = NOTEBOOK, *, root: Path = ROOT, timeout: float = 60.0):
    """Run JupyterLab on 127.0.0.1 in a temporary directory; yield ``(url of the notebook, work dir)``.

    ``root`` is the checkout whose ``coleman`` the kernel imports (first on its ``PYTHONPATH``).
    """
    tmp = Path(tempfile.mkdtemp(prefix="coleman-lab-"))
    work = tmp / "work"
    work.mkdir()
    shutil.copy(notebook, work / notebook.name)
    port, token = _free_port(), secrets.token_hex(16)
    env = dict(os.environ)
    env.update({
        "PYTHONPATH": os.pathsep.join([str(root), *filter(None, [os.environ.get("PYTHONPATH")])]),
        "JUPYTER_CONFIG_DIR": str(tmp / "config"),
        "JUPYTERLAB_SETTINGS_DIR": str(tmp / "settings"),
        "JUPYTERLAB_WORKSPACES_DIR": str(tmp / "workspaces"),
        "JUPYTER_RUNTIME_DIR": str(tmp / "runtime"),
        "IPYTHONDIR": str(tmp / "ipython"),
        "MPLCONFIGDIR": str(tmp / "mpl"),
        "OPENBLAS_NUM_THREADS": "1",
    })
    env.pop("MPLBACKEND", None)        # the notebook chooses its own backend, as for a user
    # no "news" prompt: announcements off in the temporary settings directory
    ann = tmp / "settings" / "@jupyterlab" / "apputils-extension"
    ann.mkdir(parents=True)
    (ann / "notification.jupyterlab-settings").write_text(json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    cmd = [sys.executable, "-m", "jupyterlab", "--no-browser", "--ip=127.0.0.1", f"--port={port}",
           f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={work}", "--LabApp.expose_app_in_browser=True",
           "--ServerApp.log_level=WARN"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:      # containers and CI run as root
        cmd.append("--allow-root")
    log = open(tmp / "lab.log", "wb")
    proc = subprocess.Popen(cmd, cwd=work, env=env, stdout=log, stderr=subprocess.STDOUT)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + timeout
        while True:
            try:
                with urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2) as r:
                    if r.status == 200:
                        break
            except OSError:
                pass
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"JupyterLab did not start: {(tmp / 'lab.log').read_text(errors='replace')[-2000:]}")
            time.sleep(0.3)
        yield f"{base}/lab/tree/{notebook.name}?token={token}", work
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()
        shutil.rmtree(tmp, ignore_errors=True)


class Explorer:
    """The explorer notebook open in headless Chromium.

    Parameters
    ----------
    page : playwright.sync_api.Page
    url : str
        The notebook's URL (from :func:`jupyterlab`).
    """

    def __init__(self, page, url: str):
        self.page = page
        page.goto(url, timeout=90_000)
        page.wait_for_function("window.jupyterapp && window.jupyterapp.shell.currentWidget "
                               "&& window.jupyterapp.shell.currentWidget.sessionContext "
                               "&& window.jupyterapp.shell.currentWidget.sessionContext.session "
                               "&& window.jupyterapp.shell.currentWidget.sessionContext.session.kernel",
                               timeout=90_000)
        page.wait_for_function("window.jupyterapp.shell.currentWidget.sessionContext.session.kernel.status === 'idle'",
                               timeout=90_000)

    def run_all(self, timeout: float = 180.0) -> float:
        """Run all cells and wait until every code cell has run; return the seconds it took."""
        t0 = time.perf_counter()
        self.page.evaluate("window.jupyterapp.commands.execute('notebook:run-all-cells')")
        self.page.wait_for_function(
            """() => {
                const w = window.jupyterapp.shell.currentWidget;
                const cells = w.content.widgets.filter((c) => c.model.type === 'code');
                return w.sessionContext.session.kernel.status === 'idle'
                    && cells.every((c) => c.model.executionCount !== null);
            }""", timeout=timeout * 1000, polling=250)
        return time.perf_counter() - t0

    def errors(self) -> list[str]:
        """Error outputs of any cell, and widgets that failed to display."""
        errs = self.page.evaluate(
            """() => {
                const out = [];
                for (const c of window.jupyterapp.shell.currentWidget.content.widgets) {
                    if (c.model.type !== 'code') continue;
                    for (const o of c.model.outputs.toJSON()) {
                        if (o.output_type === 'error') out.push(o.ename + ': ' + o.evalue);
                    }
                }
                return out;
            }""")
        body = self.page.inner_text("body")
        errs += [line for line in body.splitlines() if "Error displaying widget" in line or "Traceback" in line]
        return errs

    def explorer_cell(self):
        """The cell whose output holds the sliders."""
        cell = self.page.locator(".jp-CodeCell", has=self.page.locator(".widget-hslider")).last
        cell.wait_for(timeout=60_000)
        return cell

    def screenshot(self, path) -> None:
        """Save a PNG of the explorer cell (the window made tall enough to hold it)."""
        cell = self.explorer_cell()
        height = int(cell.evaluate("(c) => c.getBoundingClientRect().height"))
        self.page.set_viewport_size({"width": 1400, "height": max(1000, height + 200)})
        cell.evaluate("(c) => c.scrollIntoView({block: 'start'})")
        self.page.wait_for_timeout(500)
        cell.screenshot(path=str(path))
        self.page.set_viewport_size({"width": 1400, "height": 1000})

    def slider(self, name: str):
        cls, index, _ = CONTROLS[name]
        own = self.page.locator(f".{cls}")
        loc = own if own.count() else self.page.locator(".widget-hslider").nth(index)
        return loc.locator(".noUi-handle").first

    def observe(self) -> None:
        """Start recording key presses and redraws in the explorer cell."""
        cell = self.explorer_cell()
        cell.scroll_into_view_if_needed()
        cell.evaluate(_OBSERVER_JS)

    def images(self) -> int:
        """Number of loaded pictures in the explorer cell's output."""
        return self.explorer_cell().evaluate("(c) => [...c.querySelectorAll('img')].filter("
                                             "(i) => i.complete && i.naturalWidth > 0).length")

    def _counts(self) -> tuple[int, int]:
        return tuple(self.page.evaluate("[window.__keys.length, window.__redraws.length]"))

    def settle(self, quiet: float = 0.4, timeout: float = 10.0) -> None:
        """Wait until no redraw has happened for ``quiet`` seconds and the kernel is idle."""
        deadline = time.monotonic() + timeout
        last = self._counts()[1]
        still = time.monotonic()
        while time.monotonic() < deadline:
            time.sleep(0.05)
            n = self._counts()[1]
            idle = self.page.evaluate("window.jupyterapp.shell.currentWidget.sessionContext.session.kernel.status"
                                      " === 'idle'")
            if n != last:
                last, still = n, time.monotonic()
            elif idle and time.monotonic() - still >= quiet:
                return

    def press(self, name: str, key: str = "ArrowRight", timeout: float = 10.0) -> float | None:
        """Press ``key`` on a slider; return the press-to-redraw latency in ms (``None``: no redraw in ``timeout``)."""
        handle = self.slider(name)
        handle.focus()
        keys, redraws = self._counts()
        handle.press(key)
        try:
            self.page.wait_for_function(f"window.__redraws.length > {redraws} && window.__keys.length > {keys}",
                                        timeout=timeout * 1000, polling="raf")
        except Exception:       # playwright's TimeoutError: no redraw
            return None
        return self.page.evaluate(f"window.__redraws[{redraws}].t - window.__keys[{keys}]")

    def burst(self, name: str, presses: int = 5, gap_ms: float = 60.0, key: str = "ArrowRight",
              wait: float = 3.0) -> dict:
        """``presses`` key presses ``gap_ms`` apart; what was drawn after them.

        Returns
        -------
        dict
            ``redraws`` (pictures loaded after the first press), ``after_last_ms``
            (last picture's load time after the last press; ``None`` if nothing
            loaded after it), ``value`` (the slider's readout at the end) and
            ``text`` (the explorer cell's text once everything settled).
        """
        handle = self.slider(name)
        handle.focus()
        keys, redraws = self._counts()
        for i in range(presses):
            handle.press(key)
            if i < presses - 1:
                self.page.wait_for_timeout(gap_ms)
        time.sleep(wait)
        self.settle()
        r = self.page.evaluate(f"""() => {{
            const k = window.__keys.slice({keys}), d = window.__redraws.slice({redraws});
            const last = k[k.length - 1];
            const after = d.filter((e) => e.t > last);
            return {{presses: k.length, redraws: d.length,
                     after_last_ms: after.length ? after[after.length - 1].t - last : null}};
        }}""")
        slider = self.page.locator(f".{CONTROLS[name][0]}")
        if not slider.count():
            slider = self.page.locator(".widget-hslider").nth(CONTROLS[name][1])
        r["value"] = slider.locator(".widget-readout").first.inner_text().strip()
        r["text"] = self.explorer_cell().inner_text()
        return r


def ends_on(text: str, name: str, value: str) -> bool:
    """Whether the readout ``text`` shows parameter ``name`` at the slider's ``value`` (e.g. ``"A2 = 0.27"``)."""
    try:
        v = float(value)
    except ValueError:
        return False
    return f"{name} = {v:g}," in text or f"{name} = {v:g};" in text


@contextlib.contextmanager
def chromium(headless: bool = True):
    """A playwright Chromium browser on ``/usr/bin/chromium``; yields a page about 1400 x 1000 px."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=headless,
                                    args=["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"])
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            yield page
        finally:
            browser.close()
