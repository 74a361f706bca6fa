"""Write the numeric polynomial-coefficient module from the symbolic layer.

Run ``python -m coleman.symbolic.generate`` after changing the derivation; the
outputs, ``coleman/_generated/polynomials.py`` and ``coleman/_generated/blades.py``
(individual-blade matrices, :mod:`coleman.symbolic.generate_blades`), are
committed and the test suite fails if either is stale.  Pass ``--check`` to compare without writing.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from . import symbols as S
from .determinant import characteristic_polynomial, isotropic_factor
from .charts import CHART_CASES, boundary_resultant, chart_polynomial
from .rotating import rotating_polynomial

TARGET = Path(__file__).resolve().parent.parent / "_generated" / "polynomials.py"
BLADES_TARGET = TARGET.with_name("blades.py")

FIXED_ARGS = (S.omega, S.A1, S.A2, S.A3, S.mu, S.lambda_x, S.lambda_y, S.lambda_beta, S.lambda_a)
ROT_ARGS = (S.omega, S.A1, S.A2, S.A3, S.lambda_x, S.lambda_beta, S.lambda_a)
STATIC_ARGS = (S.A1, S.A2, S.A3, S.mu)
STATIC_ROT_ARGS = (S.A1, S.A2, S.A3)
OMEGA_ARGS = (S.w, S.A1, S.A2, S.A3, S.mu, S.lambda_x, S.lambda_y, S.lambda_beta, S.lambda_a)
OMEGA_ISO_ARGS = (S.w, S.A1, S.A2, S.A3, S.lambda_x, S.lambda_beta, S.lambda_a)
UNDAMPED = {S.lambda_x: 0, S.lambda_y: 0, S.lambda_beta: 0, S.lambda_a: 0}


@dataclass(frozen=True)
class Spec:
    name: str
    doc: str
    parts: tuple[sp.Expr, ...]   # polynomials in `var`, one per returned array
    var: sp.Symbol
    args: tuple[sp.Symbol, ...]
    degrees: tuple[int, ...] | None = None  # pad to these degrees (derivatives)


def _split_s(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    expr = sp.expand(expr)
    if sp.Poly(expr, S.s).degree() > 1:
        raise AssertionError("determinant is not affine in s")
    return expr.coeff(S.s, 0), expr.coeff(S.s, 1)


def specs() -> list[Spec]:
    fixed = characteristic_polynomial().as_expr()
    f0, f1 = _split_s(fixed)
    und = fixed.subs(UNDAMPED)
    sc0, sc1 = _split_s(sp.expand(und.subs(S.w, S.omega)))
    e0, e1 = _split_s(sp.expand(und.subs(S.w, 0)))
    iso = sp.expand(isotropic_factor())
    out = [
        Spec("fixed_frame", "Eq. 31, ``D = D0 + s D1``, coefficients in ``w_f`` (highest first).",
             (f0, f1), S.w, FIXED_ARGS),
        Spec("fixed_frame_domega", "``d/d omega`` of :func:`fixed_frame`.",
             (sp.diff(f0, S.omega), sp.diff(f1, S.omega)), S.w, FIXED_ARGS,
             (sp.degree(f0, S.w), sp.degree(f1, S.w))),
        Spec("shaft_critical", "Undamped eq. 31 at ``w_f = omega``, as polynomials in ``omega`` (D0, D1).",
             (sc0, sc1), S.omega, STATIC_ARGS),
        Spec("isotropic", "Eq. 32, the isotropic pylon's factor, coefficients in ``w_f`` (highest first).",
             (iso,), S.w, ROT_ARGS),
        Spec("isotropic_domega", "``d/d omega`` of :func:`isotropic`.",
             (sp.diff(iso, S.omega),), S.w, ROT_ARGS, (sp.degree(iso, S.w),)),
        Spec("point_e_isotropic", "Undamped eq. 32 at ``w_f = 0`` as a polynomial in ``omega``.",
             (sp.expand(iso.subs(UNDAMPED).subs(S.w, 0)),), S.omega, STATIC_ROT_ARGS),
        Spec("shaft_critical_isotropic",
             "Undamped eq. 32 at ``w_f = omega`` (eq. 39) as a polynomial in ``omega``.",
             (sp.expand(iso.subs(UNDAMPED).subs(S.w, S.omega)),), S.omega, STATIC_ROT_ARGS),
        Spec("point_e", "Undamped eq. 31 at ``w_f = 0``, as polynomials in ``omega`` (D0, D1).",
             (e0, e1), S.omega, STATIC_ARGS),
    ]
    for nb in (1, 2):
        rp = rotating_polynomial(nb).as_expr()
        out += [
            Spec(f"rotating_{nb}", f"{nb}-blade rotor on an isotropic pylon, coefficients in ``w_a`` (eq. 33-38).",
                 (rp,), S.w, ROT_ARGS),
            Spec(f"rotating_{nb}_domega", f"``d/d omega`` of :func:`rotating_{nb}`.",
                 (sp.diff(rp, S.omega),), S.w, ROT_ARGS, (sp.degree(rp, S.w),)),
            Spec(f"shaft_critical_{nb}",
                 f"Undamped {nb}-blade determinant at ``w_a = 0`` as a polynomial in ``omega`` (eq. 38).",
                 (sp.expand(rp.subs(UNDAMPED).subs(S.w, 0)),), S.omega, STATIC_ROT_ARGS),
        ]
    # parameter derivatives for sensitivities (implicit differentiation)
    iso_p = tuple(p for p in ROT_ARGS if p is not S.omega)
    fix_p = tuple(p for p in FIXED_ARGS if p is not S.omega)
    out.append(Spec("isotropic_dparams", "``d/d p`` of :func:`isotropic` for p in "
                    + ", ".join(str(p) for p in iso_p) + ".",
                    tuple(sp.diff(iso, p) for p in iso_p), S.w, ROT_ARGS, (sp.degree(iso, S.w),) * len(iso_p)))
    out.append(Spec("fixed_frame_dparams", "``d/d p`` of :func:`fixed_frame` (D0 then D1 for each p) for p in "
                    + ", ".join(str(p) for p in fix_p) + ".",
                    tuple(sp.diff(f, p) for p in fix_p for f in (f0, f1)), S.w, FIXED_ARGS,
                    (sp.degree(f0, S.w), sp.degree(f1, S.w)) * len(fix_p)))
    for nm, parts, args in (("isotropic_omega", (iso,), OMEGA_ISO_ARGS), ("fixed_frame_omega", (f0, f1), OMEGA_ARGS)):
        out.append(Spec(nm, f"Coefficients of :func:`{nm[:-6]}` as polynomials in ``omega`` for given ``w`` "
                        "(Coleman's real and imaginary equations, Figs. 7-9).", parts, S.omega, args))
    for case in CHART_CASES:
        P = chart_polynomial(case)
        Pw = sp.diff(P, S.w)
        out += [
            Spec(f"chart_{case}_resultant",
                 f"Stability chart ({case}): double-root resultant as a polynomial in ``omega`` for given ``w``.",
                 (boundary_resultant(case),), S.omega, (S.w, S.A3)),
            Spec(f"chart_{case}_nu2",
                 f"Stability chart ({case}): ``P`` and ``dP/dw`` as polynomials in ``nu^2``.",
                 (P, Pw), S.nu2, (S.w, S.omega, S.A3), (2, 2)),
            Spec(f"chart_{case}_shaft",
                 f"Stability chart ({case}): ``P`` at ``w = omega`` as a polynomial in ``nu^2`` (shaft-critical).",
                 (sp.expand(P.subs(S.w, S.omega)),), S.nu2, (S.omega, S.A3), (2,)),
        ]
    return out


def _render(spec: Spec) -> str:
    coeff_lists = [sp.Poly(p, spec.var).all_coeffs() if p != 0 else [sp.Integer(0)] for p in spec.parts]
    if spec.degrees is not None:
        coeff_lists = [[sp.Integer(0)] * (d + 1 - len(cl)) + cl for cl, d in zip(coeff_lists, spec.degrees)]
    flat = [c for cl in coeff_lists for c in cl]
    repl, reduced = sp.cse(flat, symbols=sp.numbered_symbols("_x"), optimizations="basic")
    names = ", ".join(str(a) for a in spec.args)
    lines = [f"def {spec.name}({names}):", f'    """{spec.doc}', "",
             f"    Degrees: {', '.join(str(len(cl) - 1) for cl in coeff_lists)}.", '    """']
    lines.append(f"    _zero = _np.zeros(_np.broadcast({names}).shape, dtype=complex)"
                 if len(spec.args) > 1 else f"    _zero = _np.zeros(_np.shape({names}), dtype=complex)")
    for sym, e in repl:
        lines.append(f"    {sym} = {sp.pycode(e)}")
    pos = 0
    arrays = []
    for cl in coeff_lists:
        items = ", ".join(f"_zero + ({sp.pycode(e)})" for e in reduced[pos:pos + len(cl)])
        pos += len(cl)
        arrays.append(f"_np.stack([{items}], axis=-1)")
    lines.append("    return (" + ", ".join(arrays) + ("," if len(arrays) == 1 else "") + ")")
    # the same arithmetic on Python numbers, for one point: the same IEEE operations in the same order
    # (bit for bit the array function's result), without numpy's per-operation overhead
    lines += ["", "", f"def {spec.name}_scalar({names}):",
              f'    """:func:`{spec.name}` at one point (Python numbers in, tuples of Python numbers out)."""']
    lines += [f"    {sym} = {sp.pycode(e)}" for sym, e in repl]
    pos = 0
    tuples = []
    for cl in coeff_lists:
        tuples.append("(" + ", ".join(sp.pycode(e) for e in reduced[pos:pos + len(cl)]) + ",)")
        pos += len(cl)
    lines.append("    return (" + ", ".join(tuples) + ("," if len(tuples) == 1 else "") + ")")
    return "\n".join(lines) + "\n"


def render() -> str:
    head = [
        '"""Polynomial coefficients generated by ``python -m coleman.symbolic.generate``.',
        "",
        "Do not edit: regenerate from the symbolic layer.  Each function takes",
        "nondimensional parameters (numpy-broadcastable) and returns a tuple of",
        "complex arrays of coefficients, highest power first, along the last axis.",
        '"""',
        "",
        "import numpy as _np",
        "",
    ]
    body = "\n\n".join(_render(sp_) for sp_ in specs())
    return "\n".join(head) + "\n" + body


def main(argv: list[str] | None = None) -> int:
    from .generate_blades import render as render_blades

    ap = argparse.ArgumentParser(prog="python -m coleman.symbolic.generate", description=__doc__)
    ap.add_argument("--check", action="store_true", help="exit 1 if a committed file is stale")
    args = ap.parse_args(argv)
    stale = 0
    for target, text in ((TARGET, render()), (BLADES_TARGET, render_blades())):
        if args.check:
            same = target.exists() and target.read_text() == text
            print("up to date" if same else f"stale: {target}")
            stale += not same
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = target.with_suffix(".tmp")
        tmp.write_text(text)
        tmp.replace(target)
        print(f"wrote {target}")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
