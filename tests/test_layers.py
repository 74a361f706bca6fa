"""The package's layers: what each module imports, and no evaluation of text anywhere.

* ``import coleman`` (and the command line, the rotor-file reader and the units
  module) loads none of sympy, matplotlib, pint or tqdm;
* only ``coleman.symbolic`` uses sympy;
* the numeric modules import no sympy, matplotlib or pint when they are
  imported, directly or through another module of the package;
* nothing evaluates text (``eval``, ``exec``, ``sympify``, ``parse_expr``,
  ``pickle``).
"""

from __future__ import annotations

import ast
import io
import json
import os
import re
import subprocess
import sys
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "coleman"
HEAVY = ("sympy", "matplotlib", "pint", "tqdm", "numba")
#: Numeric packages and modules: no sympy, matplotlib or pint at import, directly or transitively.
NUMERIC = ("core", "rotor", "theory", "floquet", "uncertainty", "drillstring", "_generated", "errors", "models")


def _modname(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES: dict[str, Path] = {_modname(p): p for p in sorted(PKG.rglob("*.py"))}


def _is_symbolic(mod: str) -> bool:
    return mod == "coleman.symbolic" or mod.startswith("coleman.symbolic.")


def _is_numeric(mod: str) -> bool:
    return any(mod == f"coleman.{m}" or mod.startswith(f"coleman.{m}.") for m in NUMERIC)


def _imports(mod: str, *, top_level_only: bool) -> list[tuple[str, int]]:
    """Absolute names of the modules ``mod`` imports, with line numbers.

    ``top_level_only``: only the imports run when the module itself is
    imported (module body, ``if``/``try`` blocks, class bodies), not those
    inside functions.  ``importlib.import_module("x")`` and ``__import__("x")``
    with a literal name count as imports.
    """
    path = MODULES[mod]
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    found: list[tuple[str, int]] = []

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.Import):
            found.extend((a.name, node.lineno) for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found.append((target, node.lineno))
            # ``from pkg import sub`` may import the submodule pkg.sub
            found.extend((f"{target}.{a.name}", node.lineno) for a in node.names if a.name != "*")
        elif isinstance(node, ast.Call):
            f = node.func
            fname = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
            if fname in {"import_module", "__import__"} and node.args and isinstance(node.args[0], ast.Constant) \
                    and isinstance(node.args[0].value, str):
                found.append((node.args[0].value, node.lineno))
        if top_level_only and isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            # decorators and defaults run at import time; the body does not
            for sub in [*getattr(node, "decorator_list", []), *_defaults(node.args)]:
                visit(sub)
            return
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return found


def _defaults(args: ast.arguments) -> list[ast.AST]:
    return [*args.defaults, *(d for d in args.kw_defaults if d is not None)]


def _root(name: str) -> str:
    return name.split(".")[0]


def _internal(name: str) -> list[str]:
    """Package modules that importing ``name`` runs (the module and its parent packages)."""
    parts = name.split(".")
    return [m for m in (".".join(parts[:i]) for i in range(1, len(parts) + 1)) if m in MODULES]


def test_module_inventory():
    assert "coleman" in MODULES and "coleman.symbolic.generate" in MODULES
    for m in NUMERIC:
        assert f"coleman.{m}" in MODULES, m
    assert "coleman._generated.polynomials" in MODULES


def test_import_coleman_is_light():
    code = (
        "import importlib, json, sys\n"
        f"heavy = {HEAVY!r}\n"
        "out = {}\n"
        "for m in ('coleman', 'coleman.cli.app', 'coleman.io.rotor_file', 'coleman.io.units',\n"
        "          'coleman.plotting.figures'):\n"
        "    importlib.import_module(m)\n"
        "    out[m] = sorted({k.split('.')[0] for k in sys.modules} & set(heavy))\n"
        "print(json.dumps(out))\n"
    )
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]))
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, env=env,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    loaded = json.loads(proc.stdout)
    assert loaded["coleman"] == [], f"import coleman loads {loaded['coleman']}"
    assert loaded == {m: [] for m in loaded}, loaded


def test_import_checker_sees_sympy_and_lazy_imports():
    """The AST checks below can see what they look for."""
    assert any(_root(n) == "sympy" for n, _ in _imports("coleman.symbolic.symbols", top_level_only=True))
    lazy = {n for n, _ in _imports("coleman.core.results", top_level_only=False)}
    eager = {n for n, _ in _imports("coleman.core.results", top_level_only=True)}
    assert "coleman.plotting.whirl" in lazy - eager  # .plot() imports plotting on first use
    # the plotting package's one axes helper imports pyplot inside its function
    assert "matplotlib.pyplot" in {n for n, _ in _imports("coleman.plotting.axes", top_level_only=False)}
    assert not any(_root(n) == "matplotlib" for n, _ in _imports("coleman.plotting.axes", top_level_only=True))


@pytest.mark.parametrize("mod", [m for m in MODULES if not _is_symbolic(m)])
def test_only_symbolic_imports_sympy(mod):
    bad = [(n, line) for n, line in _imports(mod, top_level_only=False)
           if _root(n) == "sympy" or _is_symbolic(n)]
    assert not bad, f"{MODULES[mod].relative_to(ROOT)} imports sympy (or coleman.symbolic): {bad}"


@pytest.mark.parametrize("mod", [m for m in MODULES if _is_numeric(m)])
def test_numeric_module_imports_no_sympy_matplotlib_pint(mod):
    forbidden = {"sympy", "matplotlib", "pint"}
    direct = [(n, line) for n, line in _imports(mod, top_level_only=True) if _root(n) in forbidden]
    assert not direct, f"{MODULES[mod].relative_to(ROOT)} imports at module level: {direct}"

    # ... nor through the package modules it imports at module level (transitively)
    seen, todo, reached = set(), [mod, *_internal(mod)], []
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        for n, line in _imports(m, top_level_only=True):
            if _root(n) in forbidden:
                reached.append(f"{m}:{line} imports {n}")
            todo.extend(_internal(n))
    assert not reached, f"importing {mod} runs: {reached}"


# --- no evaluation of text -----------------------------------------------------

def _code_text(path: Path) -> str:
    """The source with comments and string literals (docstrings included) blanked out."""
    src = path.read_text(encoding="utf-8")
    lines = src.splitlines(keepends=True)
    drop = []
    for tok in tokenize.generate_tokens(io.StringIO(src).readline):
        if tok.type in (tokenize.COMMENT, tokenize.STRING) or tok.type == getattr(tokenize, "FSTRING_MIDDLE", -1):
            drop.append((tok.start, tok.end))
    out = [list(line) for line in lines]
    for (r0, c0), (r1, c1) in drop:
        for r in range(r0, r1 + 1):
            row = out[r - 1]
            a = c0 if r == r0 else 0
            b = c1 if r == r1 else len(row)
            for c in range(a, b):
                if row[c] != "\n":
                    row[c] = " "
    return "".join("".join(r) for r in out)


EVAL_CALL = re.compile(r"\b(eval|exec)\s*\(")
TEXT_EVALUATORS = re.compile(r"\b(sympify|parse_expr|pickle|cPickle|dill|marshal)\b")
SYMPIFY_ALIAS = re.compile(r"\b(sp|sympy)\.S\s*\(")  # sympy.S(...) is sympify


def _hits(pattern: re.Pattern, text: str) -> list[str]:
    return [f"line {text.count(chr(10), 0, m.start()) + 1}: {m.group(0)!r}" for m in pattern.finditer(text)]


def test_code_text_blanks_docstrings_and_comments():
    assert "tomllib.loads" in _code_text(PKG / "io" / "files.py")
    path = PKG / "io" / "rotor_file.py"
    text = _code_text(path)
    assert "parse_toml(text, source)" in text
    # the module docstring says "(no ``eval``, no sympy, no pickle)"; the code text has it blanked
    assert "no pickle" in path.read_text(encoding="utf-8") and "no pickle" not in text


@pytest.mark.parametrize("mod", list(MODULES))
def test_no_eval_exec_sympify_pickle(mod):
    path = MODULES[mod]
    raw, code = path.read_text(encoding="utf-8"), _code_text(path)
    # the call forms and the sympy parsers must not appear even in docs or comments
    problems = _hits(EVAL_CALL, raw) + _hits(re.compile(r"sympify|parse_expr"), raw)
    # names in code (docstrings may say "no pickle", as config.py's does)
    problems += _hits(TEXT_EVALUATORS, code) + _hits(SYMPIFY_ALIAS, code)
    if not _is_symbolic(mod):
        problems += _hits(re.compile(r"\bsympy\b"), code)
    assert not problems, f"{path.relative_to(ROOT)}: {problems}"


def test_checkers_catch_violations(tmp_path, monkeypatch):
    """The import and text checks flag a module written to break every rule."""
    fake = tmp_path / "fake.py"
    fake.write_text(
        '"""no pickle here: docs may say so."""\n'
        "import numpy\n"
        "import sympy as sp\n"
        "from . import plotting\n"
        "try:\n"
        "    import pint\n"
        "except ImportError:\n"
        "    pass\n"
        "class C:\n"
        "    from matplotlib import pyplot\n"
        "def f(x=__import__('tqdm')):\n"
        "    import scipy\n"
        "    return sp.S('x') + eval(x) + pickle.loads(x)\n",
        encoding="utf-8",
    )
    monkeypatch.setitem(MODULES, "coleman.fake", fake)
    top = {n for n, _ in _imports("coleman.fake", top_level_only=True)}
    assert {"numpy", "sympy", "coleman.plotting", "pint", "matplotlib", "matplotlib.pyplot", "tqdm"} <= top
    assert "scipy" not in top
    assert "scipy" in {n for n, _ in _imports("coleman.fake", top_level_only=False)}
    code = _code_text(fake)
    assert "no pickle" not in code
    assert _hits(EVAL_CALL, code) and _hits(TEXT_EVALUATORS, code) and _hits(SYMPIFY_ALIAS, code)


def test_import_coleman_does_not_load_scipy():
    """scipy is needed only once an analysis runs; `import coleman` stays light."""
    out = subprocess.run([sys.executable, "-c", "import coleman, sys; print('scipy' in sys.modules)"],
                         capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
