"""Every public function and method documents itself and each of its parameters (python-control style)."""

import importlib
import inspect

import pytest

MODULES = ["coleman.analysis", "coleman.critical", "coleman.polynomial", "coleman.tracking", "coleman.results",
           "coleman.rotor", "coleman.stability_chart", "coleman.real_imaginary", "coleman.damping",
           "coleman.design", "coleman.sensitivity", "coleman.identify", "coleman.config", "coleman.units",
           "coleman.physical", "coleman.fileio", "coleman.charts", "coleman.models", "coleman.curves",
           "coleman.ground_check", "coleman.floquet.model", "coleman.floquet.exponents",
           "coleman.floquet.sweep", "coleman.floquet.monodromy", "coleman.floquet.hill",
           "coleman.floquet.branches", "coleman.floquet.design", "coleman.floquet.simulate",
           "coleman.floquet.growth_estimate", "coleman.batch", "coleman.uncertainty", "coleman.worst_case",
           "coleman.monte_carlo", "coleman.sweep"]


def _public(mod):
    for name in getattr(mod, "__all__", []):
        obj = getattr(mod, name)
        if inspect.isfunction(obj):
            yield f"{mod.__name__}.{name}", obj
        elif inspect.isclass(obj):
            if obj.__doc__ is None:
                yield f"{mod.__name__}.{name}", obj
            for mname, m in vars(obj).items():
                if inspect.isfunction(m) and not mname.startswith("_"):
                    yield f"{mod.__name__}.{name}.{mname}", m


CASES = [(q, f) for m in MODULES for q, f in _public(importlib.import_module(m))]


@pytest.mark.parametrize("qualname,obj", CASES, ids=[q for q, _ in CASES])
def test_public_callable_documents_its_parameters(qualname, obj):
    doc = inspect.getdoc(obj)
    assert doc, f"{qualname} has no docstring"
    if inspect.isclass(obj):
        return
    params = [p for p in inspect.signature(obj).parameters.values()
              if p.name not in ("self", "cls") and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    if len(params) <= 1 and "Parameters" not in doc:
        return  # one obvious argument may be described in prose
    missing = [p.name for p in params if p.name not in doc]
    assert not missing, f"{qualname}: parameters not documented: {missing}"
