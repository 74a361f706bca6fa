"""ROSS (``ross-rotordynamics``, finite elements) as a peer of the transfer matrices (issue 15).

Marked ``ross``: not in the default run; ``.ci/run`` installs the ``peer`` extra and runs
``pytest -m ross tests/shaft/peer``.  The same shafts are modelled in both codes with matched physics:
ours is Euler-Bernoulli with the section mass lumped to the stations and no section rotary inertia, so
ROSS's shaft elements get ``shear_effects=False, rotary_inertia=False, gyroscopic=False`` (ROSS puts the
sections' own polar inertia into a gyroscopic matrix unless told not to); the discs carry their
gyroscopic couples in both.  The Timoshenko option (``shear=True``: shear flexibility with Cowper's
coefficient, the sections' rotary and polar inertia lumped) is compared with ROSS's Timoshenko elements
(``shear_effects=True, rotary_inertia=True, gyroscopic=True``, ``shear_method_calc="cowper"``).  ROSS's
mass matrices are consistent, ours lumped: 40 sections make the difference (which falls like ``N^-2``,
shown by ``test_lumped_and_consistent_mass_converge``) a tenth of the tolerances or less.

ROSS's elements have six degrees of freedom per node (``x, y, z, alpha, beta, theta``); its axial and
torsional modes are left out by their eigenvectors (lateral share of the norm below 0.99).  Its
conventions are checked here, not assumed: the log decrement of ``run_modal`` against ``-2 pi sigma /
omega_d`` of its own eigenvalues, frequencies in rad/s against ours, and the unbalance (``kg m``, phase
from ``x`` with the rotation) by the complex response itself, not only its amplitude.

Tolerances (issue 15): 0.5 % on frequencies, 2 % on log decrements and amplitudes.  Each test prints its
worst agreement (``pytest -s``).
"""

import math
import warnings

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from coleman.shaft import Bearing, Disc, Section, Shaft, critical_speeds, damped_modes
from coleman.shaft.unbalance import Unbalance, response_at, response_peaks

pytestmark = pytest.mark.ross

E, RHO, NU = 2.1e11, 7850.0, 0.3
N = 40
FREQ, LOGDEC, AMP = 5e-3, 2e-2, 2e-2


@pytest.fixture(scope="module")
def rs():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return pytest.importorskip("ross")


def models(rs, L, D, discs, bearings, *, n=N, shear=False, d_in=0.0):
    """The same shaft in both codes: ``n`` equal sections; discs ``(station fraction, m, Ip, Id)``;
    bearings ``(station fraction, {kxx, kyy, kxy, kyx, cxx, cyy, cxy, cyx})``."""
    st = lambda p: int(round(p * n))  # noqa: E731
    ours = Shaft([Section(L / n, D, d_in, E, RHO, shear=shear, poissons_ratio=NU if shear else None)] * n,
                 discs=[Disc(st(p), m, ip, idd) for p, m, ip, idd in discs],
                 bearings=[Bearing(st(p), **kw) for p, kw in bearings])
    mat = rs.Material(name="peer_steel", rho=RHO, E=E, Poisson=NU)
    elements = [rs.ShaftElement(L=L / n, idl=d_in, odl=D, material=mat, shear_effects=shear, rotary_inertia=shear,
                                gyroscopic=shear, shear_method_calc="cowper") for _ in range(n)]
    disks = [rs.DiskElement(n=st(p), m=m, Id=idd, Ip=ip) for p, m, ip, idd in discs]
    brgs = []
    for p, kw in bearings:
        b = Bearing(0, **kw)
        brgs.append(rs.BearingElement(n=st(p), kxx=b.kxx, kyy=b.kyy, kxy=b.kxy, kyx=b.kyx, cxx=b.cxx, cyy=b.cyy,
                                      cxy=b.cxy, cyx=b.cyx))
    return ours, rs.Rotor(elements, disks, brgs)


def _lateral(rotor, ev, V, top):
    lateral = np.isin(np.arange(rotor.ndof) % rotor.number_dof, [0, 1, 3, 4])
    V = V[:rotor.ndof]
    share = np.linalg.norm(V[lateral], axis=0) / np.linalg.norm(V, axis=0)
    return (share > 0.99) & (ev.imag > 0) & (ev.imag <= top) & (ev.real >= -top)   # our search rectangle


def ross_eigs(rotor, speed, top):
    """The lateral eigenvalues of ROSS's state matrix ``rotor.A(speed)`` with ``0 < omega_d <= top`` (what
    ``run_modal(speed, sparse=False)`` solves, without its mode-shape post-processing, a quarter of a
    second per mode) and their log decrements ``-2 pi sigma / omega_d``."""
    import scipy.linalg as sla

    ev, V = sla.eig(rotor.A(speed))
    keep = _lateral(rotor, ev, V, top)
    ev = ev[keep][np.argsort(ev[keep].imag)]
    return ev, -2 * math.pi * ev.real / ev.imag


def ross_modes(rotor, speed, top):
    """ROSS ``run_modal`` at ``speed``: the lateral eigenvalues with ``0 < omega_d <= top``, the log
    decrements as ROSS reports them, and the whirl directions; its conventions are checked here: its log
    decrement is ``-2 pi sigma / omega_d`` of its eigenvalues, and its eigenvalues are those of
    :func:`ross_eigs`."""
    import scipy.linalg as sla

    ev = sla.eigvals(rotor.A(speed))
    modes = int(np.count_nonzero((ev.imag > 1e-6) & (ev.imag <= top))) + 1    # the fewest shapes run_modal makes
    m = rotor.run_modal(speed, num_modes=2 * modes, sparse=False)
    k = len(m.log_dec)
    ev = m.evalues[:k]
    assert ev.imag[k - 1] > top, "ask ROSS for more modes"
    keep = _lateral(rotor, ev, m.evectors[:, :k], top)
    ld = np.asarray(m.log_dec)[keep]
    assert ld == pytest.approx(-2 * math.pi * ev[keep].real / ev[keep].imag, rel=1e-9, abs=1e-12)
    assert ev[keep] == pytest.approx(ross_eigs(rotor, speed, top)[0], rel=1e-9)
    return ev[keep], ld, np.asarray(m.whirl_direction())[keep]


def compare(ours, theirs, what):
    """Relative differences, the same number of modes in both."""
    assert ours.size == theirs.size, f"{what}: {ours.size} modes here, {theirs.size} in ROSS"
    return np.abs(ours / theirs - 1)


def report(name, **worst):
    print(f"\n[ross peer] {name}: " + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))


DISCS = ((1 / 3, 15.0, 0.6, 0.3), (2 / 3, 10.0, 0.3, 0.16))


def test_discs_and_gyroscopics_critical_speeds_and_campbell_points(rs):
    """Two discs with large polar inertia on stiff isotropic bearings: forward and backward critical
    speeds (synchronous whirl) and the damped frequencies at three spins (Campbell points)."""
    ours, rotor = models(rs, 1.5, 0.05, DISCS, ((0.0, dict(kxx=5e7)), (1.0, dict(kxx=5e7))))
    top, worst_c, worst_f = 2000.0, 0.0, 0.0
    for spin in (300.0, 800.0, 1500.0):
        here = damped_modes(ours, top, spin).frequencies
        there, _ = ross_eigs(rotor, spin, top)
        worst_f = max(worst_f, compare(here, there.imag, f"spin {spin}").max())
    for whirl in ("forward", "backward"):
        for w in critical_speeds(ours, 2000.0, whirl=whirl).speeds[:2]:
            # ROSS's critical speed: the spin at which its mode of that whirl (ROSS's own classification at
            # the start, then followed by frequency) runs at the spin, by the secant method
            ev, _, dirs = ross_modes(rotor, w, 1.2 * w)
            cand = ev.imag[dirs == whirl.capitalize()]
            track = [cand[np.argmin(np.abs(cand - w))]]

            def g(spin):
                f = ross_eigs(rotor, spin, 1.5 * spin)[0].imag
                track.append(f[np.argmin(np.abs(f - track[-1]))])
                return track[-1] - spin

            x0, g0 = w, track[0] - w
            x1 = w + g0
            for _ in range(8):
                g1 = g(x1)
                if abs(g1) < 1e-7 * x1:
                    break
                x0, x1, g0 = x1, x1 - g1 * (x1 - x0) / (g1 - g0), g1
            else:
                raise AssertionError("the secant on ROSS's modes did not converge")
            worst_c = max(worst_c, abs(w / x1 - 1))
    report("discs and gyroscopics", critical_speeds=worst_c, campbell_frequencies=worst_f)
    assert worst_c < FREQ and worst_f < FREQ


ANISOTROPIC = ((0.05, dict(kxx=1e7, kyy=2e7, cxx=5e3, cyy=7.5e3)),
               (0.95, dict(kxx=1.5e7, kyy=2.5e7, cxx=4e3, cyy=6e3)))


def test_anisotropic_damped_bearings(rs):
    """Damped frequencies and log decrements on anisotropic damped bearings, at rest and spinning."""
    ours, rotor = models(rs, 1.2, 0.05, DISCS, ANISOTROPIC)
    top, wf, wl = 2000.0, 0.0, 0.0
    for spin in (0.0, 800.0):
        here = damped_modes(ours, top, spin)
        there, ld, _ = ross_modes(rotor, spin, top) if spin else (*ross_eigs(rotor, spin, top), None)
        wf = max(wf, compare(here.frequencies, there.imag, f"spin {spin}").max())
        wl = max(wl, compare(here.log_decrements, ld, f"spin {spin}").max())
        assert np.all(ld > 0.015)
    report("anisotropic damped bearings", frequencies=wf, log_decrements=wl)
    assert wf < FREQ and wl < LOGDEC


def test_cross_coupled_stiffness_drives_a_mode_unstable(rs):
    """Cross-coupled stiffness (an oil film, a seal): the forward mode's log decrement turns negative in
    both codes, the others stay positive, and every log decrement agrees."""
    def bearings(q):
        kw = dict(kxx=1e7, kyy=1e7, kxy=q, kyx=-q, cxx=5e3, cyy=5e3)
        return ((0.05, kw), (0.95, kw))

    top, wf, wl, signs = 2000.0, 0.0, 0.0, []
    for q in (0.0, 5e6):
        ours, rotor = models(rs, 1.2, 0.05, DISCS, bearings(q))
        here = damped_modes(ours, top, 500.0)
        there, ld = ross_eigs(rotor, 500.0, top)
        wf = max(wf, compare(here.frequencies, there.imag, f"q {q}").max())
        wl = max(wl, compare(here.log_decrements, ld, f"q {q}").max())
        assert np.all(np.abs(ld) > 0.01)
        assert np.array_equal(np.sign(here.log_decrements), np.sign(ld))
        signs.append(np.sign(ld))
    assert np.all(signs[0] > 0) and np.any(signs[1] < 0) and np.any(signs[1] > 0)
    report("cross-coupled stiffness", frequencies=wf, log_decrements=wl,
           most_negative_log_decrement=float(np.min(ld)))
    assert wf < FREQ and wl < LOGDEC


def test_unbalance_response_peaks_and_phase(rs):
    """Unbalance response on the anisotropic damped bearings: each peak's speed and amplitude at the disc,
    and the complex response itself (magnitude in kg m and the phase convention of both codes)."""
    ours, rotor = models(rs, 1.2, 0.05, DISCS, ANISOTROPIC)
    st, U, phi = round(N / 3), 2e-4, 0.7
    ub = [Unbalance(st, U, phi)]

    def ross_xy(w):
        r = rotor.run_unbalance_response(st, U, phi, frequency=np.array([w]))
        return r.forced_resp[6 * st, 0], r.forced_resp[6 * st + 1, 0]

    def ross_amp(w):
        x, y = ross_xy(w)
        return abs(x - 1j * y) / 2 + abs(x + 1j * y) / 2     # the orbit's semi-major axis, as ours

    wc = 0.0
    for w in (150.0, 700.0, 2200.0):
        X, Y = response_at(ours, ub, w)
        x, y = ross_xy(w)
        wc = max(wc, abs(X[st] - x) / abs(x), abs(Y[st] - y) / abs(y))
    peaks = response_peaks(ours, ub, np.linspace(50.0, 2000.0, 150), st)
    assert len(peaks) >= 3
    ws, wa = 0.0, 0.0
    for p in peaks:
        # ROSS's peak: the largest of a fine grid within 2 % (one call), refined by Brent's method
        grid = np.linspace(0.98 * p.speed, 1.02 * p.speed, 81)
        r = rotor.run_unbalance_response(st, U, phi, frequency=grid)
        x, y = r.forced_resp[6 * st], r.forced_resp[6 * st + 1]
        k = int(np.argmax(np.abs(x - 1j * y) / 2 + np.abs(x + 1j * y) / 2))
        assert 0 < k < grid.size - 1, "ROSS's peak is not within 2 % of ours"
        o = minimize_scalar(lambda w: -ross_amp(w), bounds=(grid[k - 1], grid[k + 1]), method="bounded",
                            options={"xatol": 1e-9 * p.speed})
        ws, wa = max(ws, abs(p.speed / o.x - 1)), max(wa, abs(p.amplitude / -o.fun - 1))
    report("unbalance response", peak_speeds=ws, peak_amplitudes=wa, complex_response=wc, peaks=len(peaks))
    assert ws < FREQ and wa < AMP and wc < AMP


def test_timoshenko_sections_against_ross_timoshenko_elements(rs):
    """A stubby shaft (L / D = 3.3) with a disc on damped bearings, shear on in both codes: damped frequencies
    and log decrements at rest and spinning (the sections' own gyroscopic couples in both)."""
    disc = ((0.5, 20.0, 0.25, 0.13),)
    brg = ((0.0, dict(kxx=4e8, kyy=6e8, cxx=4e3, cyy=4e3)), (1.0, dict(kxx=4e8, kyy=6e8, cxx=4e3, cyy=4e3)))
    top, wf, wl, drop = 16000.0, 0.0, 0.0, 0.0
    for spin in (0.0, 3000.0):
        ours, rotor = models(rs, 0.5, 0.15, disc, brg, shear=True)
        here = damped_modes(ours, top, spin)
        there, ld = ross_eigs(rotor, spin, top)
        wf = max(wf, compare(here.frequencies, there.imag, f"spin {spin}").max())
        wl = max(wl, compare(here.log_decrements, ld, f"spin {spin}").max())
        eb = damped_modes(models(rs, 0.5, 0.15, disc, brg)[0], top, spin).frequencies
        drop = max(drop, float(np.max(1 - here.frequencies[:4] / eb[:4])))
    report("Timoshenko", frequencies=wf, log_decrements=wl, largest_shear_drop=drop)
    assert drop > 0.03                       # shear matters here, so the agreement tests it
    assert wf < FREQ and wl < LOGDEC


def test_lumped_and_consistent_mass_converge(rs):
    """The lumped (ours) and consistent (ROSS) masses differ by O(N^-2): 20, 40 and 80 sections."""
    diffs = []
    for n in (20, 40, 80):
        ours, rotor = models(rs, 1.2, 0.05, DISCS, ANISOTROPIC, n=n)
        here = damped_modes(ours, 2000.0, 800.0)
        there, ld = ross_eigs(rotor, 800.0, 2000.0)
        diffs.append((compare(here.frequencies, there.imag, f"n {n}").max(),
                      compare(here.log_decrements, ld, f"n {n}").max()))
    d = np.array(diffs)
    report("lumped vs consistent mass", **{f"freq_{n}": f for n, (f, _) in zip((20, 40, 80), d)},
           **{f"logdec_{n}": g for n, (_, g) in zip((20, 40, 80), d)})
    assert np.all(d[1] / d[0] < 0.35) and np.all(d[2] / d[1] < 0.35)   # ~ N^-2
    assert d[1, 0] < FREQ / 10 and d[1, 1] < LOGDEC / 5
