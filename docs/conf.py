"""Sphinx configuration for the coleman documentation site.

Build (from the repository root): ``python -m sphinx -W --keep-going -b html docs docs/_build/html``.
"""

import os
import shutil
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(DOCS / "_ext"))
os.environ.setdefault("MPLBACKEND", "Agg")

import coleman  # noqa: E402

project = "coleman"
author = "the coleman developers"
copyright = "the coleman developers"
version = release = coleman.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_nb",
    "sphinxarg.ext",
    "sphinx_copybutton",
    "coleman_docs",
]

source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store", "**.ipynb_checkpoints"]
nitpicky = True

# --- autodoc / numpydoc --------------------------------------------------------------------------
autodoc_default_options = {"member-order": "bysource"}
autodoc_typehints = "none"  # the numpydoc sections carry the types
autosummary_generate = False
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_validation_checks = {"GL08"}  # a documented object without a docstring fails the build
numpydoc_validation_exclude = {r"^coleman\.symbolic\.multiblade\.(zeta|zetabar|z|zbar)$"}  # sympy symbols

# --- MyST / notebooks ----------------------------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 4
myst_dmath_double_inline = True
nb_execution_mode = os.environ.get("COLEMAN_DOCS_EXECUTE", "force")  # "off" renders without running
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_merge_streams = True

# The notebooks live in notebooks/ (kept without outputs); copy them next to the sources.
_TUTORIALS = DOCS / "tutorials"
_TUTORIALS.mkdir(exist_ok=True)
for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
    target = _TUTORIALS / nb.name
    if not target.exists() or target.read_bytes() != nb.read_bytes():
        shutil.copyfile(nb, target)

# --- HTML ----------------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"coleman {release}"
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "header_links_before_dropdown": 8,
}
html_static_path = []

from coleman_docs import EXTERNAL  # noqa: E402

nitpick_ignore_regex = [(r"py:.*", EXTERNAL)]

import warnings  # noqa: E402

# numpydoc reading sympy's own docstrings (the symbols of coleman.symbolic): not ours to fix.
warnings.filterwarnings("ignore", message="Unknown section", category=UserWarning)
