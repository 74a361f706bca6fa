"""Files at the edge: one guarded reader for input files, atomic output, plot targets.

* :func:`read_text_file` reads a small UTF-8 input file (rotor file,
  uncertainty file): regular files only (a FIFO, device, socket or directory is
  refused without blocking), at most :data:`MAX_INPUT_BYTES`, errors as one
  :class:`~coleman.errors.ConfigError` line naming the file;
* :func:`parse_toml` parses an input file's text, a syntax error as one such line with its line number;
* :func:`atomic_write` (from :mod:`coleman.atomic`, re-exported) writes a
  temporary file in the target folder, then renames it.
"""

from __future__ import annotations

import os
import re
import stat
import tomllib
from pathlib import Path

from ..atomic import atomic_write
from ..errors import ColemanError, ConfigError

__all__ = ["atomic_write", "ensure_dir", "plot_path", "write_figure", "read_text_file", "parse_toml", "PLOT_FORMATS",
           "MAX_INPUT_BYTES"]

#: Largest input file :func:`read_text_file` reads (bytes).  Rotor and uncertainty files are a few kB;
#: files of 10 MB (long comments) still load, while a runaway file cannot exhaust memory.
MAX_INPUT_BYTES = 64 << 20

#: File types a ``--plot`` option accepts.
PLOT_FORMATS = ("png", "svg", "pdf")


def ensure_dir(path: Path) -> Path:
    """Create ``path`` (and parents) or raise a :class:`ColemanError` that names it."""
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ColemanError(f"out = {str(path)!r}: cannot create folder ({e.strerror})") from None
    if not os.access(path, os.W_OK):
        raise ColemanError(f"out = {str(path)!r}: folder is not writable")
    return path


def _read_regular_file(p: Path, what: str, max_bytes: int) -> bytes:
    # O_NONBLOCK: opening a FIFO for reading must not wait for a writer; the
    # fstat then refuses anything but a regular file (FIFO, device, socket,
    # directory), so neither a pipe nor /dev/zero can hang or exhaust memory.
    fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0))
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = "a directory" if stat.S_ISDIR(st.st_mode) else "not a regular file"
            raise ConfigError(f"{p}: cannot read {what}: {kind}")
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        with os.fdopen(fd, "rb") as fh:
            fd = -1
            data = fh.read(max_bytes + 1)
    finally:
        if fd >= 0:
            os.close(fd)
    if len(data) > max_bytes:
        raise ConfigError(f"{p}: cannot read {what}: larger than {max_bytes} bytes")
    return data


def read_text_file(path: str | os.PathLike, what: str, *, max_bytes: int = MAX_INPUT_BYTES) -> str:
    """Read a small UTF-8 input file, refusing anything that is not a regular file.

    Parameters
    ----------
    path : str or path-like
        The file.
    what : str
        What it is, for messages (``"rotor file"``, ``"uncertainty file"``).
    max_bytes : int
        Largest size accepted.

    Returns
    -------
    str
        The decoded text.

    Raises
    ------
    ConfigError
        ``"<path>: cannot read <what>: <reason>"`` for a missing or unreadable
        file, a directory, a FIFO, device or socket (never blocking on it), a
        file over ``max_bytes``; ``"<path>: <what> is not UTF-8 text (...)"``.
    """
    p = Path(path)
    try:
        data = _read_regular_file(p, what, max_bytes)
    except OSError as err:
        raise ConfigError(f"{p}: cannot read {what}: {err.strerror or err}") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ConfigError(f"{p}: {what} is not UTF-8 text ({err.reason} at byte {err.start})") from None


def parse_toml(text: str, source: str) -> dict:
    """Parse the TOML text of an input file (rotor, shaft, drillstring, uncertainty file).

    Parameters
    ----------
    text : str
        The file's text.
    source : str
        Names the file in messages.

    Returns
    -------
    dict
        The document.

    Raises
    ------
    ConfigError
        ``"<source>: line N: invalid TOML: ..."`` for a syntax error; arrays or inline tables nested so deeply
        that the parser recurses too far (no input file needs more than one level) are refused as such.
    """
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        m = re.search(r"line (\d+)", str(err))
        where = f" line {m.group(1)}:" if m else ""
        raise ConfigError(f"{source}:{where} invalid TOML: {err}") from None
    except RecursionError:
        raise ConfigError(f"{source}: invalid TOML: arrays or inline tables nested too deeply") from None


def plot_path(path: str) -> Path:
    """Check a ``--plot`` target before any work: a known suffix, an existing folder.

    Parameters
    ----------
    path : str
        The file named on the command line.

    Raises a :class:`ColemanError` naming ``plot`` otherwise.
    """
    p = Path(path)
    if p.suffix.lower().lstrip(".") not in PLOT_FORMATS:
        raise ColemanError(f"plot = {path!r}: the file name must end in {', '.join('.' + f for f in PLOT_FORMATS)}")
    if not p.parent.is_dir():
        raise ColemanError(f"plot = {path!r}: folder {str(p.parent)!r} does not exist")
    return p


def write_figure(fig, path: Path, *, dpi: int = 120, **savefig) -> Path:
    """Render a matplotlib figure in the format of ``path``'s suffix and write it atomically.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : Path
        Target file; its suffix (``.png``, ``.svg``, ``.pdf``) sets the format.
    dpi : int
        Resolution of raster output.
    **savefig
        Further arguments of ``Figure.savefig`` (e.g. ``bbox_inches``).
    """
    import io

    path = Path(path)
    buf = io.BytesIO()
    fig.savefig(buf, format=path.suffix.lower().lstrip("."), dpi=dpi, **savefig)
    return atomic_write(path, buf.getvalue())
