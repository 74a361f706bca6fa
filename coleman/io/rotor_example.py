"""The commented example rotor file, ``coleman/examples/rotor.toml`` (shipped with the package), as text.

Its layout is that of :mod:`coleman.io.rotor_file`, which re-exports
:func:`dumps_example`; ``coleman stability --example rotor`` reads the same file.
"""

from __future__ import annotations

__all__ = ["dumps_example"]


def dumps_example() -> str:
    """A complete, commented example rotor file (TOML text) that :func:`~coleman.io.rotor_file.loads_rotor` accepts."""
    from importlib.resources import files

    return (files("coleman") / "examples" / "rotor.toml").read_text(encoding="utf-8")
