"""The API reference (docs/api/*.rst) lists every public name: each module's ``__all__``, in that module's section.

A section starts at ``.. automodule:: M``; it lists a name through the directive's ``:members:``,
an ``.. autodata:: M.NAME`` or ``.. autoclass:: M.NAME``, an ``.. autosummary::`` entry (a name
re-exported from where it is defined) or an ``Aliases`` bullet (``* ``NAME``: :obj:`target```).
A public name added to an ``__all__`` without a reference entry, or a public module without a
section, fails here; Sphinx itself (``-W``) fails on an entry that does not import.
"""

import importlib
import pkgutil
import re
from pathlib import Path

import pytest

import coleman

API = Path(__file__).resolve().parents[1] / "docs" / "api"
SUBPACKAGES = ("rotor", "core", "theory", "floquet", "drillstring", "design", "uncertainty", "identify", "io",
               "plotting", "cli", "symbolic", "models", "errors", "config")


def _public_modules():
    """``coleman`` and every module below it whose dotted name has no part starting with ``_``."""
    names = ["coleman"]
    for info in pkgutil.walk_packages(coleman.__path__, "coleman."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return names


def _listed():
    """``module -> set of names`` its section of the reference lists."""
    listed, current = {}, None
    in_autosummary = False
    for page in sorted(API.glob("*.rst")):
        for line in page.read_text().splitlines():
            if m := re.match(r"\.\. automodule:: (\S+)", line):
                current, in_autosummary = m.group(1), False
                listed.setdefault(current, set())
            elif m := re.match(r"\s+:members: (.+)", line):
                listed[current] |= {n.strip() for n in m.group(1).split(",")}
            elif m := re.match(r"\.\. auto(?:data|class):: (\S+)", line):
                module, _, name = m.group(1).rpartition(".")
                assert module == current, f"{page.name}: {line!r} outside the section of {module}"
                listed[current].add(name)
            elif line.startswith(".. autosummary::"):
                in_autosummary = True
            elif in_autosummary and (m := re.match(r"\s+~?(\S+)$", line)):
                listed[current].add(m.group(1).rpartition(".")[2])
            elif m := re.match(r"\* ``(\w+)``: :obj:`", line):
                listed[current].add(m.group(1))
            elif line and not line.startswith(" "):
                in_autosummary = False
    return listed


MODULES = _public_modules()
LISTED = _listed()


def test_every_subpackage_named_in_the_issue_is_walked():
    assert {f"coleman.{s}" for s in SUBPACKAGES} <= set(MODULES)


@pytest.mark.parametrize("module", MODULES)
def test_module_has_a_section(module):
    assert module in LISTED, f"docs/api: no '.. automodule:: {module}' section"


@pytest.mark.parametrize("module", [m for m in MODULES if hasattr(importlib.import_module(m), "__all__")])
def test_every_public_name_is_in_the_reference(module):
    public = set(importlib.import_module(module).__all__)
    listed = LISTED.get(module, set())
    missing = sorted(public - listed)
    assert not missing, f"docs/api: {module}.__all__ names without a reference entry: {missing}"
    stale = sorted(listed - public)
    assert not stale, f"docs/api: section {module} lists names not in its __all__: {stale}"
