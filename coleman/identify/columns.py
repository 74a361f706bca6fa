"""Numeric columns of a CSV test record (header row, line numbers in every error)."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Sequence

import numpy as np

from ..errors import ConfigError

__all__ = ["read_columns"]


def read_columns(path: str | Path, names: Sequence[str]) -> dict[str, np.ndarray]:
    """Numeric columns of a CSV file with a header row.

    The first line that is neither blank nor a comment (``#`` first) is the
    header; it must name every column in ``names`` (case and surrounding
    spaces ignored; other columns are allowed and not read).  Every later
    line that is not blank or a comment is a data row with as many fields as
    the header, and each requested field must be a finite number (parsed by
    ``float``; nothing is evaluated).

    Parameters
    ----------
    path : str or Path
        The file (UTF-8; a byte-order mark is accepted).
    names : sequence of str
        The columns to return, e.g. ``("added_mass", "frequency")``.

    Returns
    -------
    dict of str to ndarray
        One float array per requested name, in file order.

    Raises
    ------
    ConfigError
        The file cannot be read, has no header or no data rows, lacks a
        column, or has a bad row; the message names the file and the line
        number, e.g. ``tests.csv line 7: 'abc' is not a number (column frequency)``.
    """
    path = Path(path)
    names = [str(n).strip().lower() for n in names]
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as e:
        raise ConfigError(f"{path}: cannot read ({e.strerror or e})") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a UTF-8 text file") from None
    header: list[str] | None = None
    cols: list[int] = []
    data: list[list[float]] = []
    for lineno, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = [f.strip() for f in next(csv.reader([line]))]
        if header is None:
            header = [f.lower() for f in fields]
            dup = sorted({h for h in header if header.count(h) > 1 and h})
            if dup:
                raise ConfigError(f"{path} line {lineno}: column {dup[0]!r} appears twice in the header")
            missing = [n for n in names if n not in header]
            if missing:
                raise ConfigError(f"{path} line {lineno}: header has no column {', '.join(map(repr, missing))} "
                                  f"(need {','.join(names)}; got {','.join(fields)})")
            cols = [header.index(n) for n in names]
            continue
        if len(fields) != len(header):
            raise ConfigError(f"{path} line {lineno}: {len(fields)} fields, the header has {len(header)}")
        row = []
        for n, j in zip(names, cols):
            cell = fields[j]
            try:
                v = float(cell)
            except ValueError:
                raise ConfigError(f"{path} line {lineno}: {cell!r} is not a number (column {n})") from None
            if not math.isfinite(v):
                raise ConfigError(f"{path} line {lineno}: {cell!r} is not a finite number (column {n})")
            row.append(v)
        data.append(row)
    if header is None:
        raise ConfigError(f"{path}: empty file (need a header row {','.join(names)})")
    if not data:
        raise ConfigError(f"{path}: no data rows after the header")
    arr = np.array(data, dtype=float)
    return {n: arr[:, i].copy() for i, n in enumerate(names)}
