"""Atomic file output: write a temporary file in the target folder, then rename."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from .errors import ColemanError

__all__ = ["atomic_write", "ensure_dir"]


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


def atomic_write(path: Path, data: bytes | str) -> Path:
    """Write ``data`` to ``path`` atomically; an interrupted write leaves no partial file."""
    path = Path(path)
    raw = data.encode() if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as f:
            f.write(raw)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return path
