"""Sphinx extension for the coleman site: pages generated from the code's own tables, so they cannot drift.

* ``builder-inited`` writes ``docs/commands/<command>.rst`` (one page per entry of
  :data:`coleman.cli.commands.COMMANDS`, each an ``argparse`` directive on
  :func:`coleman.cli.app.build_parser`) and ``docs/commands/index.rst``.
* ``.. coleman-keys:: rotor | blade | airframe-mode | analysis | uncertainty | uncertainty-parameter | dimensions
  | shaft | drillstring``
  renders the keys of a file format with their units and defaults, read from
  :data:`coleman.io.rotor_file.KEY_DIMENSIONS`, :data:`coleman.io.units.DIMENSIONS`,
  :data:`coleman.io.shaft_file.SHAFT_KEYS`,
  the fields of :class:`~coleman.rotor.physical.PhysicalRotor` and
  :class:`~coleman.uncertainty.spec.UncertaintySpec`, and the key tuples of the readers.
  A key the tables add without a note here stops the build (``ExtensionError``).
* ``.. coleman-mutants::`` lists the planted bugs of ``tests/mutation/mutants.py``.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

from docutils.parsers.rst import Directive, directives
from docutils.statemachine import StringList
from sphinx.errors import ExtensionError
from sphinx.util.nodes import nested_parse_with_titles

# Defaults that are not a plain value of the dataclass field (``None`` means "derived").
_DERIVED_DEFAULTS = {
    "pylon_mass_y": "``pylon_mass_x``",
    "stiffness_y": "``stiffness_x`` (``0`` or ``\"inf\"``, rigid in y, allowed)",
    "blade_radius_of_gyration": "give exactly one of ``blade_radius_of_gyration`` and ``blade_inertia``",
    "blade_inertia": "give exactly one of ``blade_radius_of_gyration`` and ``blade_inertia``",
}
# Keys without a dimension in KEY_DIMENSIONS.
_PLAIN_KEYS = {
    "blades": ("integer >= 1", "--"),
    "index": ("integer 0 .. blades-1 (blade k sits at azimuth 2 pi k / n)", "--"),
    "azimuth": ("the blade's azimuth at t = 0: a number in rad, or ``\"95 deg\"``, ``\"1.6 rad\"``", "rad"),
    "name": ("any string, shown in reports", "--"),
    "points": ("integer, number of speeds analysed", "--"),
    "range": ("two angular speeds ``[lo, hi]``, ``0 <= lo < hi``", "rad/s"),
    "seed": ("integer >= 0, Monte Carlo seed", "--"),
    "samples": ("integer >= 0, Monte Carlo samples", "--"),
    "parameters": ("table: rotor-file key = interval or distribution (below)", "--"),
}


def _si(key: str) -> str:
    from coleman.io.rotor_file import KEY_DIMENSIONS
    from coleman.io.units import DIMENSIONS

    if key in KEY_DIMENSIONS:
        dim = KEY_DIMENSIONS[key]
        return f"``{DIMENSIONS[dim][0]}``", DIMENSIONS[dim][1]
    if key == "range":
        return f"``{DIMENSIONS['angular_speed'][0]}``", DIMENSIONS["angular_speed"][1]
    try:
        text, unit = _PLAIN_KEYS[key]
    except KeyError:
        raise ExtensionError(f"coleman-keys: no description of key {key!r}; add it to docs/_ext/coleman_docs.py")
    return unit, text


def _table(header, rows, widths):
    out = [".. list-table::", "   :header-rows: 1", f"   :widths: {' '.join(map(str, widths))}", ""]
    for row in [header] + rows:
        out.append(f"   * - {row[0]}")
        out += [f"     - {c}" for c in row[1:]]
    return out


def _rotor_rows():
    from coleman.io import rotor_file
    from coleman.rotor.physical import PhysicalRotor

    rows = []
    for f in dataclasses.fields(PhysicalRotor):
        unit, what = _si(f.name)
        if f.name in rotor_file._REQUIRED:
            default = "**required**"
        elif f.default is None:
            if f.name not in _DERIVED_DEFAULTS:
                raise ExtensionError(f"coleman-keys: PhysicalRotor.{f.name} defaults to None; say what that means")
            default = _DERIVED_DEFAULTS[f.name]
        elif f.default is dataclasses.MISSING:
            raise ExtensionError(f"coleman-keys: PhysicalRotor.{f.name} is required but not in rotor_file._REQUIRED")
        else:
            default = f"``{f.default!r}``"
        rows.append([f"``{f.name}``", unit, what, default])
    return rows


def _analysis_rows():
    from coleman.io import rotor_file

    rows = []
    for key in rotor_file._ANALYSIS_KEYS:
        unit, what = _si(key)
        if key == "points":
            what += f", ``{rotor_file._MIN_POINTS} <= points <= {rotor_file._MAX_POINTS}``"
        rows.append([f"``{key}``", unit, what, "the command's own (see its page)" if key != "name" else "none"])
    return rows


def _blade_rows():
    from coleman.io.rotor_file import BLADE_KEYS

    rows = []
    for key in BLADE_KEYS:
        unit, what = _si(key)
        default = "**required** (each index at most once)" if key == "index" else "the top-level value"
        if key == "azimuth":
            default = "``2 pi index / blades``"
        rows.append([f"``{key}``", unit, what, default])
    return rows


_AIRFRAME_MODE_KEYS = {  # key: (SI unit, what, default)
    "name": ("--", "any string", "none"),
    "frequency": ("rad/s", "natural frequency, blades excluded, > 0 (``rpm``, ``cpm``, ``Hz`` accepted)",
                  "**required**"),
    "modal_mass": ("kg, or kg m^2", "modal mass, blades excluded, > 0 (an inertia for a rotation mode)",
                   "**required**"),
    "damping_ratio": ("--", "modal damping ratio ``zeta >= 0``, damper ``2 zeta m w``", "0 (or ``damping``)"),
    "damping": ("N s/m, or N m s/rad", "modal damper ``c >= 0`` (per unit rotation for a rotation mode)",
                "0 (or ``damping_ratio``)"),
    "hub_x": ("--", "hub displacement in x per unit modal coordinate (translation mode)", "0"),
    "hub_y": ("--", "hub displacement in y per unit modal coordinate (translation mode)", "0"),
    "hub_roll": ("rad", "rotation about x per unit modal coordinate; moves the hub by ``-hub_height hub_roll`` "
                 "in y", "0"),
    "hub_pitch": ("rad", "rotation about y per unit modal coordinate; moves the hub by ``hub_height hub_pitch`` "
                  "in x", "0"),
    "hub_height": ("m", "height of the hub above the mode's rotation axis", "**required** with a rotation"),
}


def _airframe_mode_rows():
    from coleman.io.airframe_file import AIRFRAME_MODE_KEYS

    rows = []
    for key in AIRFRAME_MODE_KEYS:
        if key not in _AIRFRAME_MODE_KEYS:
            raise ExtensionError(f"coleman-keys: no description of [[airframe_mode]] key {key!r}")
        unit, what, default = _AIRFRAME_MODE_KEYS[key]
        rows.append([f"``{key}``", unit, what, default])
    return rows


def _uncertainty_rows():
    from coleman.io.uncertainty_file import TOP_KEYS
    from coleman.uncertainty.spec import UncertaintySpec

    defaults = {f.name: f.default for f in dataclasses.fields(UncertaintySpec)}
    defaults["range"] = defaults.pop("speed_range")
    rows = []
    for key in TOP_KEYS:
        unit, what = _si(key)
        if key == "parameters":
            default = "**required** (at least one parameter)"
        elif defaults.get(key, dataclasses.MISSING) is dataclasses.MISSING:
            raise ExtensionError(f"coleman-keys: uncertainty key {key!r} has no default in UncertaintySpec")
        elif defaults[key] is None:
            default = "the rotor file's ``range``"
        else:
            default = f"``{defaults[key]!r}``"
        rows.append([f"``{key}``", unit, what, default])
    return rows


_PARAMETER_KEYS = {
    "interval": ("``[lo, hi]`` (quantities or SI numbers), ``\"±x %\"`` or ``\"±<quantity>\"`` about the nominal",
                 "required for ``uniform``; ``normal``: ``mean ± 3 std``; ``lognormal``: ``median exp(±3 sigma)``"),
    "distribution": ("one of {dists}", "``\"uniform\"``"),
    "mean": ("``normal``: the mean, a quantity of the parameter's dimension", "the rotor file's value"),
    "std": ("``normal``: the standard deviation, a quantity or ``\"x %\"`` of the mean", "**required** (normal)"),
    "median": ("``lognormal``: the median, a quantity", "the rotor file's value"),
    "sigma": ("``lognormal``: the standard deviation of ``log x``, a plain number > 0", "**required** (lognormal)"),
}


def _parameter_rows():
    from coleman.io import uncertainty_file
    from coleman.uncertainty.spec import DISTRIBUTIONS

    rows = []
    for key in uncertainty_file._TABLE_KEYS:
        if key not in _PARAMETER_KEYS:
            raise ExtensionError(f"coleman-keys: no description of parameter-table key {key!r}")
        what, default = _PARAMETER_KEYS[key]
        rows.append([f"``{key}``", what.format(dists=", ".join(f"``{d!r}``" for d in DISTRIBUTIONS)), default])
    return rows


_SHAFT_KEY_NOTES = {  # key: (what, default); the unit comes from SHAFT_KEYS
    "name": ("any string, shown in reports", "none"),
    "range": ("two angular speeds ``[lo, hi]``, the speeds the commands search", "``--rpm-min/--rpm-max``"),
    "youngs_modulus": ("``E > 0`` (top level: of every section)", "211 GPa"),
    "density": ("``rho >= 0`` (top level: of every section)", "7850 kg/m^3"),
    "shear": ("``true``: Timoshenko sections, shear flexibility and the sections' rotary inertia (docs/shafts.md, "
              "eqs. S7-S8; top level: of every section)", "``false`` (Euler-Bernoulli)"),
    "poissons_ratio": ("``nu`` in ``(-1, 0.5)``, a plain number, for ``G = E / (2 (1 + nu))`` and Cowper's "
                       "shear coefficient; with ``shear``", "0.3"),
    "shear_modulus": ("``G > 0`` instead of ``poissons_ratio`` (not both); ``E / (2 G) - 1`` in ``(-1, 0.5)``",
                      "from ``poissons_ratio``"),
    "section": ("``[[section]]`` tables, in order along the shaft", "**required** (at least one)"),
    "disc": ("``[[disc]]`` tables", "none"),
    "bearing": ("``[[bearing]]`` tables", "none"),
    "unbalance": ("``[[unbalance]]`` tables (``coleman shaft unbalance``)", "none"),
    "length": ("``l > 0``", "**required**"),
    "outer_diameter": ("``D > 0``", "**required**"),
    "inner_diameter": ("``0 <= d < D``", "0 (solid)"),
    "repeat": ("integer >= 1: the section this many times in a row", "1"),
    "station": ("integer ``0 .. N`` (``N`` sections)", "**required**"),
    "mass": ("``>= 0``", "**required**"),
    "polar_inertia": ("``I_p >= 0``", "0"),
    "diametral_inertia": ("``I_d >= 0``", "0"),
    "magnitude": ("``m e > 0``, mass times eccentricity", "**required**"),
    "angle": ("from ``x``, in the sense of rotation", "0"),
    "kxx": ("direct stiffness in x, >= 0; a list when tabulated against ``speeds``", "**required** (or ``rigid``)"),
    "kyy": ("direct stiffness in y, >= 0 (a value or a list)", "``kxx``"),
    "kxy": ("cross-coupled stiffness, force in x per deflection in y, any sign (a value or a list)", "0"),
    "kyx": ("cross-coupled stiffness, force in y per deflection in x, any sign (a value or a list)", "0"),
    "cxx": ("direct damping in x, >= 0 (a value or a list)", "0"),
    "cyy": ("direct damping in y, >= 0 (a value or a list)", "``cxx``"),
    "cxy": ("cross-coupled damping, any sign (a value or a list)", "0"),
    "cyx": ("cross-coupled damping, any sign (a value or a list)", "0"),
    "rigid": ("``true``: a pinned support, zero deflection in x and y, free slope (no other key but ``station``)",
              "``false``"),
    "speeds": ("increasing spin speeds at which the coefficients given as lists are tabulated (eq. S11: linear "
               "in between, held at the ends with a warning); every list as long as ``speeds``", "none"),
    "pedestal_mass": ("support mass > 0 between the bearing and the ground (eq. S12)", "none (bearing to ground)"),
    "pedestal_kxx": ("the pedestal's stiffness to the ground in x, >= 0 (one value)", "0"),
    "pedestal_kyy": ("the pedestal's stiffness to the ground in y, >= 0", "``pedestal_kxx``"),
    "pedestal_cxx": ("the pedestal's damping to the ground in x, >= 0", "0"),
    "pedestal_cyy": ("the pedestal's damping to the ground in y, >= 0", "``pedestal_cxx``"),
}


def _shaft_rows():
    from coleman.io.shaft_file import SHAFT_KEYS
    from coleman.io.units import DIMENSIONS

    rows = []
    for table, keys in SHAFT_KEYS.items():
        for key, dim in keys.items():
            if key not in _SHAFT_KEY_NOTES:
                raise ExtensionError(f"coleman-keys: no description of shaft-file key {key!r}; add it to "
                                     "_SHAFT_KEY_NOTES in docs/_ext/coleman_docs.py")
            what, default = _SHAFT_KEY_NOTES[key]
            unit = f"``{DIMENSIONS[dim][0]}``" if dim else ("rad/s" if key == "range" else "--")
            rows.append([f"``[[{table}]]``" if table else "top level", f"``{key}``", unit, what, default])
    return rows


def _dimension_rows():
    from coleman.io.rotor_file import KEY_DIMENSIONS
    from coleman.io.units import DIMENSIONS

    rows = []
    for dim, (unit, what) in DIMENSIONS.items():
        keys = [k for k, d in KEY_DIMENSIONS.items() if d == dim] or (["range"] if dim == "angular_speed" else [])
        rows.append([f"``{dim}``", f"``{unit}``", what, ", ".join(f"``{k}``" for k in keys) or "--"])
    return rows




def _drillstring_rows():
    from coleman.io.drillstring_file import DRILLSTRING_KEYS
    from coleman.io.units import DIMENSIONS

    rows = []
    for table, keys in DRILLSTRING_KEYS.items():
        for key, (dim, what, default, _) in keys.items():
            unit = f"``{DIMENSIONS[dim][0]}``" if dim else "--"
            rows.append([f"``{table + '.' if table else ''}{key}``", unit, what, default])
    return rows


_KINDS = {
    "rotor": (["key", "SI unit (plain numbers)", "what", "default"], _rotor_rows, [22, 14, 34, 30]),
    "analysis": (["key", "SI unit (plain numbers)", "meaning", "default"], _analysis_rows, [12, 14, 44, 30]),
    "blade": (["key", "SI unit (plain numbers)", "what", "default"], _blade_rows, [22, 14, 40, 24]),
    "airframe-mode": (["key", "SI unit (plain numbers)", "what", "default"], _airframe_mode_rows, [16, 16, 44, 24]),
    "uncertainty": (["key", "SI unit", "meaning", "default"], _uncertainty_rows, [12, 10, 48, 30]),
    "uncertainty-parameter": (["key", "meaning", "default"], _parameter_rows, [14, 50, 36]),
    "dimensions": (["dimension", "SI unit", "meaning", "rotor-file keys"], _dimension_rows, [16, 12, 36, 36]),
    "shaft": (["table", "key", "SI unit (plain numbers)", "what", "default"], _shaft_rows, [12, 16, 12, 40, 20]),
    "drillstring": (["key", "SI unit (plain numbers)", "meaning", "default"], _drillstring_rows, [24, 14, 38, 24]),
}


class ColemanKeys(Directive):
    """``.. coleman-keys:: KIND``: the keys of a file format as a table (see the module docstring)."""

    required_arguments = 1
    has_content = False
    option_spec = {"class": directives.class_option}

    def run(self):
        kind = self.arguments[0]
        if kind not in _KINDS:
            raise self.error(f"coleman-keys: unknown kind {kind!r}; expected one of {', '.join(_KINDS)}")
        header, rows, widths = _KINDS[kind]
        lines = _table(header, rows(), widths)
        from docutils import nodes

        node = nodes.container()
        nested_parse_with_titles(self.state, StringList(lines, source="coleman-keys"), node)
        return node.children


class ColemanMutants(Directive):
    """``.. coleman-mutants::``: the planted bugs of ``tests/mutation/mutants.py`` and the tests that catch each."""

    has_content = False

    def run(self):
        import importlib.util

        path = Path(self.state.document.settings.env.srcdir).parent / "tests" / "mutation" / "mutants.py"
        spec = importlib.util.spec_from_file_location("_coleman_mutants", path)
        mod = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = mod  # its dataclass looks its module up
        spec.loader.exec_module(mod)
        rows = [[f"``{m.id}``", f"``{m.file}``", m.why.replace("|", "\\|"), ", ".join(f"``{t}``" for t in m.tests)]
                for m in mod.MUTANTS]
        lines = _table(["mutant", "file", "the planted bug", "tests that must fail"], rows, [18, 22, 34, 26])
        from docutils import nodes

        node = nodes.container()
        nested_parse_with_titles(self.state, StringList(lines, source="coleman-mutants"), node)
        return [nodes.paragraph(text=f"{len(rows)} planted bugs:")] + node.children


def write_command_pages(app):
    """Write ``commands/*.rst`` from the command table (replaced on every build, never edited by hand)."""
    from coleman.cli.commands import COMMANDS, HELP

    out = Path(app.srcdir) / "commands"
    out.mkdir(exist_ok=True)
    names = [name for name, _ in COMMANDS]
    pages = {"index": "\n".join(
        ["Commands", "========", "",
         "Generated from the argument parsers (:func:`coleman.cli.app.build_parser`) on every build, one page",
         "per command of :data:`coleman.cli.commands.COMMANDS`, so the options below are the ones",
         "``coleman COMMAND --help`` prints.", "",
         ".. list-table::", "   :header-rows: 1", "", "   * - command", "     - what it does"]
        + [f"   * - :doc:`coleman {n} <{n}>`\n     - {HELP[n]}" for n in names]
        + ["", ".. toctree::", "   :hidden:", ""] + [f"   {n}" for n in names]) + "\n"}
    for n in names:
        title = f"coleman {n}"
        pages[n] = "\n".join([f".. _command-{n}:", "", title, "=" * len(title), "",
                              HELP[n][0].upper() + HELP[n][1:] + ".", "", ".. argparse::",
                              "   :module: coleman.cli.app", "   :func: build_parser",
                              "   :prog: coleman", f"   :path: {n}", ""])
    for stem, text in pages.items():
        target = out / f"{stem}.rst"
        if not target.exists() or target.read_text() != text:
            target.write_text(text)
    for old in out.glob("*.rst"):
        if old.stem not in pages:
            old.unlink()


def _lookup(path: str):
    """The object a dotted ``path`` names (a module, then attributes), or ``None``."""
    import importlib

    parts = path.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except Exception:  # noqa: BLE001 -- any failure: not this split
            continue
        try:
            for attr in parts[i:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return None
        return obj
    return None


def _field_of_class(app, env, node, contnode, path):
    """A reference to an attribute of a documented class (a dataclass field, a property, a class
    attribute: described in the class's Attributes section): the class's entry, else ``None``."""
    parent_path, _, attr = path.rpartition(".")
    parent = _lookup(parent_path) if parent_path else None
    if not isinstance(parent, type) or not (attr in getattr(parent, "__dataclass_fields__", {})
                                            or attr in getattr(parent, "__annotations__", {})
                                            or hasattr(parent, attr)):
        return None
    domain = env.get_domain("py")
    for full in sorted(domain.objects):
        if full.endswith("." + parent.__name__) and _lookup(full) is parent:
            return domain.resolve_xref(env, node["refdoc"], app.builder, "class", full, node, contnode)
    return None


def resolve_reexport(app, env, node, contnode):
    """``missing-reference``: resolve a Python reference to a name re-exported or written short.

    The docstrings write ``:func:`coleman.stability``` or ``:func:`keep_out``` (the name as the
    current module sees it); the reference documents each object once, where it is defined.  The
    target is imported as the current module and class see it, and the reference goes to the
    documented name of the *same object*; an attribute (a dataclass field described in its class's
    Attributes section, a property) links to its class.  An object that exists but is in no ``__all__``
    (``coleman._generated``, a private helper) is rendered as code without a link.  A target that
    does not import stays unresolved, and under ``-W`` fails the build.
    """
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"].lstrip("~.")
    module, cls = node.get("py:module"), node.get("py:class")
    scopes = []
    if module:
        parts = module.split(".")
        scopes += [".".join(parts[:i]) for i in range(len(parts), 0, -1)]
        if cls:
            scopes.insert(0, f"{module}.{cls}")
    domain = env.get_domain("py")
    for path in [f"{s}.{target}" for s in scopes] + [target]:
        obj = _lookup(path)
        if obj is None:
            hit = _field_of_class(app, env, node, contnode, path)
            if hit is not None:
                return hit
            continue
        if not path.startswith("coleman"):
            return None
        last = path.rsplit(".", 1)[-1]
        for full in sorted(domain.objects):
            if full.endswith("." + last) and _lookup(full) is obj:
                hit = domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"] or "obj", full,
                                          node, contnode)
                if hit is not None:
                    return hit
        # it exists but is not exported (private, or in no ``__all__``): code, no link
        return _field_of_class(app, env, node, contnode, path) or contnode
    for full in sorted(domain.objects):  # Class.attribute written from outside the class's module
        if target.count(".") == 1 and full.endswith("." + target.split(".")[0]):
            hit = _field_of_class(app, env, node, contnode, f"{full}.{target.split('.')[1]}")
            if hit is not None:
                return hit
    # No scope that imports it (an autosummary line read outside its module): the one documented
    # object whose name ends with the target, if all such names are the same object.
    domain = env.get_domain("py")
    found = {id(_lookup(full)): full for full in sorted(domain.objects) if full.endswith("." + target)}
    found.pop(id(None), None)
    if len(found) == 1:
        return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"] or "obj",
                                   found.popitem()[1], node, contnode)
    return None


# Targets outside the project (no network for intersphinx): neither linked nor reported.
EXTERNAL = r"(builtins|float|int|str|dict|list|tuple|bool|json|tomllib|os|pathlib|argparse|concurrent|"\
           r"numbers|dataclasses|warnings|numpy|np|scipy|matplotlib|mpl|plt|sympy|sp|pint|dask|distributed|"\
           r"ipywidgets|tqdm|sphinx)(\..*)?"


def setup(app):
    app.add_directive("coleman-keys", ColemanKeys)
    app.add_directive("coleman-mutants", ColemanMutants)
    app.connect("missing-reference", resolve_reexport)
    app.connect("builder-inited", write_command_pages)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
