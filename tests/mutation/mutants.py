"""The planted bugs of the mutation check (:mod:`run`): each a small, plausible slip in a key computation.

Each :class:`Mutant` replaces ``old`` (which must occur exactly ``count``
times in ``file``, once by default) by ``new``, and each ``(old, new)`` pair
of ``extra`` likewise (once each), and names the fast tests that must catch
it.  A slip in the generated coefficients is planted in both the array
function and its ``*_scalar`` twin, as the generator would make it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Mutant:
    id: str
    file: str
    old: str
    new: str
    tests: tuple[str, ...]
    why: str
    count: int = 1
    extra: tuple[tuple[str, str], ...] = ()


REF = "tests/core/test_independent_references.py"
NARROW = "tests/core/test_independent_narrow_ranges.py"
VERDICTS = "tests/core/test_independent_verdicts.py"
GEN = "coleman/_generated/polynomials.py"

MUTANTS: list[Mutant] = [
    # --- the generated coefficients (eqs. 31, 32, 38) ---
    Mutant("iso-pylon-damping-sign", GEN, "    _x1 = 1j*lambda_x\n    _x2 = 2*omega\n",
           "    _x1 = -1j*lambda_x\n    _x2 = 2*omega\n", (REF,),
           "eq. 32: the isotropic pylon damping term with the wrong sign", count=2),
    Mutant("aniso-damping-axis", GEN, "    _x8 = lambda_x*mu\n", "    _x8 = lambda_y*mu\n",
           (REF,), "eq. 31: the x damping multiplied into the y-axis term", count=2),
    Mutant("iso-blade-inertia-term", GEN, "_zero + (1 - A3), _zero + (-_x0 - _x1 - _x4)",
           "_zero + (1 - 0.9*A3), _zero + (-_x0 - _x1 - _x4)",
           (REF,), "eq. 32: the leading coefficient 1 - A3 with A3 scaled",
           extra=(("    return ((1 - A3, -_x0 - _x1 - _x4,", "    return ((1 - 0.9*A3, -_x0 - _x1 - _x4,"),)),
    # --- the physical -> nondimensional reduction ---
    Mutant("reduction-total-mass", "coleman/rotor/reduction.py",
           'mx, my = f["pylon_mass_x"] + n * mb, f["pylon_mass_y"] + n * mb',
           'mx, my = f["pylon_mass_x"] + mb, f["pylon_mass_y"] + n * mb',
           ("tests/io/test_units_config.py", "tests/test_literature.py"),
           "M_x = m_x + n m_b with the blade count dropped"),
    Mutant("reduction-A3-power", "coleman/rotor/reduction.py", "A3=0.5 * n * (mb / mx) * bh * bh,",
           "A3=0.5 * n * (mb / mx) * bh,", ("tests/io/test_units_config.py", "tests/test_literature.py"),
           "A3 = n m_b^2 b^2 / (2 M_x I) with b/h to the first power"),
    Mutant("reduction-lambda-y-mass", "coleman/rotor/reduction.py", 'lambda_y=f["damping_y"] / my / wr,',
           'lambda_y=f["damping_y"] / mx / wr,',
           ("tests/io/test_units_config.py", "tests/uncertainty/test_uncertainty.py"),
           "lambda_y = B_y / (M_y w_r) with M_x"),
    Mutant("rpm-conversion", "coleman/rotor/speed.py", "    return rad_s * 60.0 / TWO_PI\n",
           "    return rad_s * 60.0 / math.pi\n", ("tests/test_literature.py", "tests/design/test_ground_check.py"),
           "rad/s -> rpm with pi for 2 pi"),
    # --- verdict tolerances ---
    Mutant("damped-tolerance", "coleman/core/verdict.py", "DAMPED_GROWTH_TOL = 1e-11", "DAMPED_GROWTH_TOL = 1e-9",
           (VERDICTS,), "the damped growth tolerance 100 times too loose"),
    Mutant("undamped-tolerance", "coleman/core/verdict.py", "UNDAMPED_GROWTH_TOL = 1e-7", "UNDAMPED_GROWTH_TOL = 1e-5",
           (VERDICTS,), "the undamped growth tolerance 100 times too loose"),
    # --- range ends and searches ---
    Mutant("crossing-xtol", "coleman/core/search.py",
           "def crossing(f: Callable[[float], float], lo: float, hi: float, *, xtol: float = 1e-15,",
           "def crossing(f: Callable[[float], float], lo: float, hi: float, *, xtol: float = 1e-6,",
           (REF,), "range ends by Brent stopped at 1e-6 instead of rounding"),
    Mutant("half-power-level", "coleman/core/search.py", "level = top / math.sqrt(2.0)", "level = top / 2.0",
           ("tests/core/test_search.py",),
           "eq. R11: the half-power speeds of a response peak at half the peak instead of 1/sqrt(2) of it"),
    # --- the Floquet individual-blade model ---
    Mutant("floquet-coupling-sign", "coleman/floquet/model.py", "        mat[..., 2:, :2] = blade[..., 2, :2]\n",
           "        mat[..., 2:, :2] = -blade[..., 2, :2]\n",
           ("tests/floquet/test_floquet_crosscheck.py", "tests/floquet/test_floquet.py"),
           "the blade-to-hub coupling of the periodic equations with the wrong sign"),
    Mutant("airframe-floquet-modal-damping", "coleman/floquet/airframe_model.py",
           "[m.damping_coefficient for m in self.modes]", "[0.0 for m in self.modes]",
           ("tests/floquet/test_airframe_floquet.py",),
           "the airframe modes' own dampers left out of the individual-blade model on airframe modes"),
    Mutant("airframe-floquet-shaft-damper", "coleman/floquet/airframe_model.py",
           "0.0, 0.0, 0.0, 0.0, 0.0, 0.0, self.shaft_damping)", "0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)",
           ("tests/floquet/test_airframe_floquet.py",),
           "the rotating-shaft damper B_a left out of the individual-blade model on airframe modes"),
    Mutant("floquet-growth-tol", "coleman/floquet/sweep.py", "GROWTH_TOL = 1e-9", "GROWTH_TOL = 1e-3",
           ("tests/floquet/test_floquet.py",), "the Floquet sweep's growth tolerance far too loose"),
    # --- the narrow-range search ---
    Mutant("subgrid-last-interval", "coleman/core/subgrid.py", "    return out[(out > om[0]) & (out < om[-1])]\n",
           "    return out[(out > om[0]) & (out < om[-2])]\n", ("tests/core/test_subgrid.py", NARROW),
           "the last grid interval dropped from the narrow-range search"),
    Mutant("subgrid-one-feature-fewer", "coleman/core/subgrid.py",
           "keep = np.argsort(np.minimum(np.abs(d0), np.abs(d1))[ii, pp])[:max_features]",
           "keep = np.argsort(np.minimum(np.abs(d0), np.abs(d1))[ii, pp])[:max_features - 1]",
           ("tests/core/test_subgrid.py",), "one near-double-root feature fewer than max_features kept"),
    Mutant("subgrid-interval-shift", "coleman/core/subgrid.py",
           "_closest_approaches(poly, om[ii], om[ii + 1], d0[ii, pp]",
           "_closest_approaches(poly, om[ii + 1], om[np.minimum(ii + 2, om.size - 1)], d0[ii, pp]",
           ("tests/core/test_subgrid.py", NARROW), "the secant interval shifted by one grid step"),
    Mutant("subgrid-fast-step", "coleman/core/subgrid.py", "~(step <= MAX_STEP)", "~(step <= 10 * MAX_STEP)",
           (NARROW,), "the fast-moving roots' largest step ten times too loose (three roots meeting not bisected)",
           extra=(("~(miss <= 0.25 * MAX_STEP)", "~(miss <= 2.5 * MAX_STEP)"),)),
    # --- branch tracking ---
    Mutant("tracking-no-extrapolation", "coleman/core/tracking.py",
           "    return prev + (prev - before) * fac\n",
           "    return prev\n", ("tests/core/test_analysis.py",),
           "roots matched to the previous point instead of the linear extrapolation (branches swap at crossings)"),
    # --- the batch path ---
    Mutant("bairstow-acceptance", "coleman/core/polyroots.py", "STEP_TOL = 1e-13", "STEP_TOL = 1e-3",
           ("tests/core/test_batch.py",), "unconverged Bairstow factors accepted"),
    Mutant("hurwitz-pivot", "coleman/core/hurwitz.py", "PIVOT_TOL = 1e-9", "PIVOT_TOL = 1e-1",
           ("tests/core/test_batch.py",), "Routh-Hurwitz pivots treated as zero far too early"),
    # --- the faster root-finding of issue 13 ---
    Mutant("real-form-turn", "coleman/core/polynomial.py", "_TURN = np.array([1.0, -1j, -1.0, 1j])",
           "_TURN = np.array([1.0, 1j, -1.0, -1j])", (REF, "tests/core/test_root_methods.py"),
           "eq. 31's real form in lambda = i w taken with the wrong power of i (roots mirrored)"),
    Mutant("aberth-pairing", "coleman/core/polyroots.py",
           "z = 0.5 * (z + np.conj(np.take_along_axis(z, partner, axis=1)))",
           "z = 0.5 * (z + np.take_along_axis(z, partner, axis=1))",
           ("tests/core/test_root_methods.py", "tests/core/test_batch.py"),
           "conjugate pairs of a real polynomial averaged without the conjugate"),
    Mutant("kernel-aberth-pairing", "coleman/core/_batch_kernel.py",
           "paired[j] = 0.5 * (z[j] + z[partner[j]].conjugate())", "paired[j] = 0.5 * (z[j] + z[partner[j]])",
           ("tests/core/test_batch.py",), "the compiled Aberth rescue: conjugate pairs averaged without the conjugate"),
    Mutant("kernel-bairstow-step", "coleman/core/_batch_kernel.py",
           "            b1 = ak - u1 * bp1 - v1 * bq1\n", "            b1 = ak - u1 * bp1 + v1 * bq1\n",
           ("tests/core/test_root_methods.py",),
           "the compiled Bairstow recurrence with a wrong sign (every second factor never converges)"),
    Mutant("aberth-starts-unspread", "coleman/core/batch_growth.py",
           "    return z + (1.0 + np.abs(z)) * start_offsets(z.shape[1])\n", "    return z\n",
           ("tests/core/test_root_methods.py",),
           "the Aberth rescue from the predicted roots themselves (undamped quartets and double roots unreachable)"),
    Mutant("kernel-aberth-starts-unspread", "coleman/core/_batch_kernel.py",
           "z[j] += (1.0 + abs(z[j])) * offsets[j]", "z[j] += 0.0 * offsets[j]",
           ("tests/core/test_root_methods.py",),
           "the compiled Aberth rescue from the predicted roots themselves"),
    Mutant("kernel-iso-first-speed", "coleman/core/_batch_kernel.py", "        if nq:\n", "        if nq and False:\n",
           ("tests/core/test_root_methods.py",),
           "an isotropic pylon's first speed on the product q conj(q), whose roots are all double at omega = 0"),
    Mutant("damping-scan-probe", "coleman/theory/damping.py", "if gp.max() > 10.0 * DAMPED_GROWTH_TOL:",
           "if gp.max() > -1.0:", ("tests/core/test_root_methods.py", "tests/theory/test_stability_chart.py"),
           "every probe of the damping scan taken as proof of instability"),
    # --- inter-blade lag dampers (issue 14) and shafts (issue 15) ---
    Mutant("interblade-cyclic-factor", "coleman/rotor/lag_dampers.py",
           "return 4.0 * math.sin(math.pi * step / blades) ** 2",
           "return 4.0 * math.sin(0.5 * math.pi * step / blades) ** 2", ("tests/floquet/test_interblade.py",),
           "eq. D2: the inter-blade damper's weight on the cyclic lag modes with half the blade angle"),
    Mutant("interblade-pair-sign", "coleman/_generated/blades.py", "    _x0 = -C_d\n", "    _x0 = C_d\n",
           ("tests/floquet/test_interblade.py",),
           "eq. D1: the damper between two blades acting on the sum of their lag rates"),
    Mutant("prohl-point-moment-sign", "coleman/shaft/prohl.py", "            c[2] -= pm * c[1]",
           "            c[2] += pm * c[1]", ("tests/shaft/test_prohl.py",),
           "eq. S2: the disc's inertia couple with the wrong sign"),
    Mutant("prohl-field-shear", "coleman/shaft/field.py", "L * L / 2 * M + L**3 / 6 * V",
           "L * L / 2 * M + L**3 / 3 * V", ("tests/shaft/test_prohl.py",),
           "eq. S1: the shear's deflection over a section with l^3/3 for l^3/6"),
    Mutant("timoshenko-shear-flexibility-sign", "coleman/shaft/field.py", "- h * L * V", "+ h * L * V",
           ("tests/shaft/test_timoshenko.py",),
           "eq. S8: the shear flexibility stiffening the section instead of softening it"),
    Mutant("timoshenko-rotary-inertia-left-out", "coleman/shaft/model.py", "idm[j] += 0.5 * s.rotary_inertia",
           "idm[j] += 0.0 * s.rotary_inertia", ("tests/shaft/test_timoshenko.py",),
           "a Timoshenko section's own rotary inertia not lumped to its stations"),
    Mutant("unbalance-force-direction", "coleman/shaft/unbalance.py", "A[7, -1] += -1j * force[i]",
           "A[7, -1] += 1j * force[i]", ("tests/shaft/test_unbalance.py",),
           "eq. S6: the unbalance force turning against the shaft"),
    Mutant("unbalance-peaks-grid-only", "coleman/shaft/unbalance.py", "grid = _peak_grid(shaft, speeds)",
           "grid = speeds", ("tests/shaft/test_unbalance.py",),
           "the response's peaks bracketed on the caller's grid alone (narrow and close peaks missed)"),
    Mutant("lund-pinned-condition", "coleman/shaft/lund.py", "C = A[..., [0, 4], :]",
           "C = A[..., [0, 5], :]", ("tests/shaft/test_pinned.py",),
           "eq. S10: a pinned station's y condition taken on the slope instead of the deflection"),
    Mutant("pedestal-series", "coleman/shaft/model.py", "return tuple(bi - qi for bi, qi in zip(b, q))",
           "return tuple(bi + qi for bi, qi in zip(b, q))", ("tests/shaft/test_bearings.py",),
           "eq. S12: the pedestal stiffening the bearing instead of softening it (in series)"),
    Mutant("threshold-growth-offset", "coleman/shaft/threshold.py", "lambda w, s: s.real",
           "lambda w, s: s.real + 1e-9 * w",
           ("tests/shaft/test_threshold.py",),
           "eq. S14: the growth rate's zero offset, the threshold a little off the root"),
    # --- the imbalance response of the rotor on its pylon (issue 15, item 5) ---
    Mutant("imbalance-force-direction", "coleman/floquet/response.py", "    f[0], f[1] = F, -1j * F\n",
           "    f[0], f[1] = F, 1j * F\n", ("tests/floquet/test_imbalance_response.py",),
           "eq. R4: the imbalance force turning against the rotor in the periodic methods"),
    Mutant("blade-imbalance-hinge", "coleman/floquet/imbalance.py",
           "moments = [b.mass * (b.hinge_offset + b.cg_offset) for b in rotor.blades]",
           "moments = [b.mass * b.cg_offset for b in rotor.blades]", ("tests/floquet/test_imbalance_response.py",),
           "eq. R3: a blade's centrifugal force taken about the hinge instead of the shaft"),
    Mutant("blade-mass-inertia", "coleman/floquet/imbalance.py", "inertia = bl.inertia + dm * rho * rho",
           "inertia = bl.inertia + dm * rho", ("tests/floquet/test_imbalance_response.py",),
           "eq. R5: the point mass's inertia about the hinge with rho for rho^2"),
    Mutant("multiblade-coriolis", "coleman/floquet/response.py", "L @ (2 * M @ T1 + C @ T0)", "L @ (M @ T1 + C @ T0)",
           ("tests/floquet/test_imbalance_response.py",),
           "eq. R7: the multiblade projection's damping without the factor 2 of q'' = T p'' + 2 T' p' + T'' p"),
    Mutant("hill-velocity-sign", "coleman/floquet/response.py", "+ 1j * m * omega * Ck[d + 1]",
           "- 1j * m * omega * Ck[d + 1]", ("tests/floquet/test_imbalance_response.py",),
           "eq. R8: harmonic balance with the velocity of harmonic m taken as -i m omega"),
]
