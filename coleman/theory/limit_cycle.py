"""Limit cycles of a rotor with a nonlinear lag damper, by equivalent linearisation (docs/limit_cycles.md).

At rotor speed ``omega`` and lag amplitude ``A`` the damper law is replaced
by its describing function (:meth:`coleman.rotor.damper_law.DamperLaw.equivalent`):
the *equivalent linear rotor* has

* ``lag_damper = B_beta + B_eq(A, nu)`` and ``lag_spring = K_beta + K_eq(A, nu)``
  (the file's linear damper and spring act in parallel with the law),

and its growth rates are those of the exact constant-coefficient analysis
(eq. 31, :class:`~coleman.core.polynomial.CharacteristicPolynomial`).  ``nu``
is the frequency of the lag motion of the mode, in the rotating frame:
``nu = |Re w_f - omega| w_r`` for the mode's fixed-frame whirl speed ``w_f``
(eq. 33).  Since ``w_f`` itself depends on ``B_eq(A, nu)``, each mode is
iterated to self-consistency (:func:`mode_growth`).  The growth rate ``g(omega, A)``
[1/s] is the largest over the modes.

Limit cycles at one speed are the amplitudes where ``g = 0``: bracketed on a
log-spaced amplitude grid and found by Brent's method, never read off the
grid.  A cycle through which ``g`` increases with ``A`` is unstable (a
disturbance just above it grows, one just below decays); one through which
``g`` decreases is stable.  The *threshold amplitude* at a speed is the
smallest unstable cycle: disturbances above it diverge (docs/limit_cycles.md,
"Limit cycles").

Restrictions: ``n >= 3`` equal blades (the fixed-frame determinant).  On an
isotropic pylon the modes are circular whirls and the lag motion of every
blade is exactly harmonic at ``nu``; on an anisotropic one each mode also has
a component at ``|Re w_f + omega|``, and the root with ``Re w_f >= 0`` of each
mirror pair (the component at ``|Re w_f - omega|``) is the one used.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from ..errors import ColemanError, ParameterError
from ..rotor.damper_law import DamperLaw
from ..rotor.nondimensional import Rotor
from ..rotor.physical import PhysicalRotor
from ..rotor.reduction import reduce
from ..core.polynomial import CharacteristicPolynomial
from ..core.results import speed_record

__all__ = ["LimitCycle", "LimitCycleMap", "equivalent_rotor", "mode_growth", "growth_at", "limit_cycles_at",
           "limit_cycle_map", "DEFAULT_AMPLITUDE_RANGE", "DEFAULT_AMPLITUDE_POINTS", "MAX_MAP_POINTS",
           "MAX_LAMBDA_BETA"]

DEFAULT_AMPLITUDE_RANGE = (math.radians(0.01), math.radians(20.0))
"""Default lag-amplitude range [rad] of a map (0.01 to 20 degrees); an elastomeric law's table range instead."""
DEFAULT_AMPLITUDE_POINTS = 49
"""Default number of log-spaced amplitudes (about 15 per decade over the default range)."""
MAX_MAP_POINTS = 200_000
"""Largest map (speeds times amplitudes) one call may ask for."""
MAX_LAMBDA_BETA = 1e4
"""Equivalent lag damping ratio ``B_eq / (I w_r)`` above which the hinge counts as locked and is held there
(a friction damper at vanishing lag amplitude or frequency)."""

_NU_FLOOR = 1e-9  # smallest lag frequency, in w_r: a mode stationary in the rotating frame
_ITERATIONS = 60
_NU_RTOL = 1e-13


class _Equivalent:
    """The rotor's fixed reduction and a factory of equivalent nondimensional rotors."""

    def __init__(self, rotor: PhysicalRotor, law: DamperLaw):
        if not isinstance(rotor, PhysicalRotor):
            raise ParameterError("rotor", rotor, "must be a PhysicalRotor")
        if not isinstance(law, DamperLaw):
            raise ParameterError("law", law, "must be a DamperLaw (coleman.rotor.damper_law)")
        if rotor.blades < 3:
            raise ParameterError("blades", rotor.blades, "the limit-cycle analysis needs n >= 3 equal blades "
                                 "(the fixed-frame determinant, eq. 31)")
        self.rotor, self.law = rotor, law
        self.base = rotor.to_rotor()  # validates, names the field of an unreducible rotor
        self.w_r = self.base.w_r
        self.inertia = rotor.inertia
        self.fields = {f.name: getattr(rotor, f.name) for f in fields(rotor) if f.name != "blades"}
        self.isotropic = self.base.isotropic

    def nondimensional(self, amplitude: float, nu: float) -> Rotor:
        """The equivalent rotor at lag amplitude ``amplitude`` [rad] and frequency ``nu`` [w_r]."""
        b_eq, k_eq = self.law.equivalent(amplitude, nu * self.w_r)
        b_eq = min(float(b_eq), MAX_LAMBDA_BETA * self.inertia * self.w_r)
        f = dict(self.fields)
        f["lag_damper"] = f["lag_damper"] + b_eq
        f["lag_spring"] = f["lag_spring"] + float(k_eq)
        params, wr = reduce(f, self.rotor.blades)
        return Rotor(**params, blades=self.rotor.blades, w_r=wr)

    def candidates(self, roots: np.ndarray) -> np.ndarray:
        """The roots standing for distinct modes, sorted by real part.

        All own roots on an isotropic pylon (eq. 32); otherwise the half of eq. 31's roots with the larger
        real parts: the roots come in exact mirror pairs ``w, -conj(w)``, so that half is the member with
        ``Re w >= 0`` of every pair, and always the same number of roots.
        """
        r = np.sort_complex(roots)
        return r if self.isotropic else r[r.size // 2:]


def equivalent_rotor(rotor: PhysicalRotor, law: DamperLaw, amplitude: float, frequency: float) -> PhysicalRotor:
    """The equivalent linear rotor at one lag amplitude and frequency (module docstring).

    Parameters
    ----------
    rotor : PhysicalRotor
        The rotor; its ``lag_damper`` and ``lag_spring`` act in parallel with the law.
    law : DamperLaw
        The nonlinear lag-damper law.
    amplitude : float
        Lag amplitude ``A`` > 0 [rad].
    frequency : float
        Lag frequency ``nu`` > 0 [rad/s] in the rotating frame.

    Returns
    -------
    PhysicalRotor
        ``rotor`` with ``lag_damper + B_eq(A, nu)`` and ``lag_spring + K_eq(A, nu)``.

    Notes
    -----
    The analysis itself (:func:`growth_at`, :func:`limit_cycle_map`) also holds ``B_eq`` at most
    :data:`MAX_LAMBDA_BETA` times ``I w_r`` (a locked hinge); this function does not.
    """
    from dataclasses import replace

    if not isinstance(rotor, PhysicalRotor):
        raise ParameterError("rotor", rotor, "must be a PhysicalRotor")
    b_eq, k_eq = law.equivalent(amplitude, frequency)
    return replace(rotor, lag_damper=rotor.lag_damper + float(b_eq), lag_spring=rotor.lag_spring + float(k_eq))


def _own_roots(rotor: Rotor, omega: float) -> np.ndarray:
    return CharacteristicPolynomial(rotor).own_roots(np.array([omega]))[0]


def _settle(eq: _Equivalent, omega: float, amplitude: float, rank: int, nu: float) -> tuple[complex, float]:
    """Mode ``rank`` made self-consistent: a root of ``h(nu) = max(|Re w(nu) - omega|, floor) - nu``.

    ``w(nu)`` is the root of rank ``rank``, by increasing real part, among the candidate roots of the
    equivalent rotor at ``(amplitude, nu)``.  Sorted real parts are continuous in ``nu`` even where two
    lag roots meet and part again (a friction damper locking the hinges), so ``h`` is continuous; the
    secant method from ``nu`` finds its root, Brent's method on a bracket where the secant fails.
    """
    def at(nu_k: float) -> tuple[complex, float]:
        r = eq.candidates(_own_roots(eq.nondimensional(amplitude, nu_k), omega))
        w_k = complex(r[rank])
        return w_k, max(abs(w_k.real - omega), _NU_FLOOR) - nu_k

    def close(nu_k, h_k):
        return abs(h_k) <= _NU_RTOL * max(nu_k, 1.0)

    nu_a = nu
    w, h_a = at(nu_a)
    if close(nu_a, h_a):
        return w, nu_a
    nu_b = max(nu_a + h_a, _NU_FLOOR)
    for _ in range(_ITERATIONS // 2):
        w, h_b = at(nu_b)
        if close(nu_b, h_b):
            return w, nu_b
        denom = h_b - h_a
        nxt = nu_b - h_b * (nu_b - nu_a) / denom if denom != 0.0 else nu_b + h_b
        if not (math.isfinite(nxt) and nxt > 0.0):
            nxt = nu_b + h_b
        nu_a, h_a, nu_b = nu_b, h_b, max(nxt, _NU_FLOOR)
    # Brent's method: h(floor) >= 0, and h < 0 once nu exceeds every |Re w - omega| the damper allows
    from scipy.optimize import brentq

    lo, hi = _NU_FLOOR, max(nu, 1.0, omega)
    for _ in range(60):
        if at(hi)[1] < 0:
            break
        lo, hi = hi, 2.0 * hi
    else:  # pragma: no cover - |Re w| is bounded by the undamped frequencies
        raise ColemanError(f"the lag frequency did not settle at omega = {omega:.6g} w_r, amplitude "
                           f"{math.degrees(amplitude):.6g} deg")
    if at(lo)[1] == 0.0:
        return at(lo)[0], lo
    root = brentq(lambda x: at(x)[1], lo, hi, xtol=1e-15, rtol=1e-14, maxiter=200)
    return at(root)[0], root


def _modes(eq: _Equivalent, omega: float, amplitude: float) -> tuple[np.ndarray, np.ndarray]:
    """Self-consistent modes at ``(omega [w_r], amplitude [rad])``: whirl speeds ``w_f`` and lag frequencies [w_r].

    Every call starts from the same guess, so the result is a function of ``(omega, amplitude)``
    alone.  ``h`` may have several roots (docs/limit_cycles.md, "Which frequency, and why"); the one
    reached from a light first ``B_eq`` is the mode's oscillating branch.
    """
    # the first equivalent rotor: B_eq at the larger of the hub-held lag frequency and omega, a high
    # frequency and so a light B_eq, so that every mode starts on its oscillating (slipping) branch
    nu0 = max(math.sqrt(eq.base.nu2(omega)), omega, _NU_FLOOR)
    w0 = eq.candidates(_own_roots(eq.nondimensional(amplitude, nu0), omega))
    out = [_settle(eq, omega, amplitude, j, max(abs(wj.real - omega), _NU_FLOOR)) for j, wj in enumerate(w0)]
    return np.array([o[0] for o in out]), np.array([o[1] for o in out])


def mode_growth(rotor: PhysicalRotor, law: DamperLaw, speed: float,
                amplitude: float) -> tuple[np.ndarray, np.ndarray]:
    """Growth rates and lag frequencies of the self-consistent modes at one speed and lag amplitude.

    For each mode ``j`` the lag frequency ``nu_j = |Re w_f - omega| w_r`` is
    iterated until the mode of the equivalent rotor at ``(A, nu_j)`` has the
    frequency ``nu_j`` (to ``1e-13`` relative).

    Parameters
    ----------
    rotor : PhysicalRotor
        ``n >= 3`` equal blades.
    law : DamperLaw
    speed : float
        Rotor speed [rad/s], > 0.
    amplitude : float
        Lag amplitude ``A`` > 0 [rad].

    Returns
    -------
    growth : ndarray
        ``-Im w_f`` of each mode [1/s].
    frequency : ndarray
        Its lag frequency ``nu`` in the rotating frame [rad/s].
    """
    eq = _Equivalent(rotor, law)
    _check_speed(speed)
    _check_amplitude(amplitude)
    w, nu = _modes(eq, speed / eq.w_r, float(amplitude))
    return -w.imag * eq.w_r, nu * eq.w_r


def _check_speed(speed) -> float:
    if isinstance(speed, bool) or not isinstance(speed, (int, float, np.floating, np.integer)) \
            or not math.isfinite(speed) or speed <= 0:
        raise ParameterError("speed", speed, "must be a finite rotor speed > 0 [rad/s]")
    return float(speed)


def _check_amplitude(amplitude, name: str = "amplitude") -> float:
    if isinstance(amplitude, bool) or not isinstance(amplitude, (int, float, np.floating, np.integer)) \
            or not math.isfinite(amplitude) or amplitude <= 0:
        raise ParameterError(name, amplitude, "must be a finite lag amplitude > 0 [rad]")
    return float(amplitude)


def _growth(eq: _Equivalent, omega: float, amplitude: float) -> tuple[float, float]:
    """Largest growth [per w_r] and the lag frequency [w_r] of that mode."""
    w, nu = _modes(eq, omega, amplitude)
    k = int(np.argmax(-w.imag))
    return float(-w.imag[k]), float(nu[k])


def _growth_row(eq: _Equivalent, omega: float, amps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Growth [per w_r] and frequency [w_r] along an amplitude grid."""
    g, f = np.empty(amps.size), np.empty(amps.size)
    for k, a in enumerate(amps):  # each point started afresh: h(nu) may have several roots, so a
        g[k], f[k] = _growth(eq, omega, float(a))  # continuation would make g depend on the path
    return g, f


def growth_at(rotor: PhysicalRotor, law: DamperLaw, speed: float, amplitude: float) -> tuple[float, float]:
    """Largest growth rate over the self-consistent modes, and that mode's lag frequency.

    Parameters
    ----------
    rotor : PhysicalRotor
    law : DamperLaw
    speed : float
        Rotor speed [rad/s], > 0.
    amplitude : float
        Lag amplitude [rad], > 0.

    Returns
    -------
    growth : float
        ``g(omega, A)`` [1/s] (positive: the amplitude grows).
    frequency : float
        The critical mode's lag frequency ``nu`` [rad/s].
    """
    eq = _Equivalent(rotor, law)
    g, nu = _growth(eq, _check_speed(speed) / eq.w_r, _check_amplitude(amplitude))
    return g * eq.w_r, nu * eq.w_r


@dataclass(frozen=True)
class LimitCycle:
    """One limit cycle: a lag amplitude at which the critical mode's growth rate is zero.

    Attributes
    ----------
    speed : float
        Rotor speed [rad/s].
    amplitude : float
        Lag amplitude [rad] (root of ``g(omega, A) = 0`` by Brent's method).
    stable : bool
        ``dg/dA < 0`` through the root (nearby amplitudes return to it).
    frequency : float
        Lag frequency ``nu`` of the cycle in the rotating frame [rad/s].
    slope : float
        ``dg/dA`` at the root [1/s per rad] (central difference).
    """

    speed: float
    amplitude: float
    stable: bool
    frequency: float
    slope: float

    def to_dict(self, w_r: float) -> dict:
        """JSON form: speed point, amplitude in rad and deg, ``"stable"``/``"unstable"``, frequency, slope.

        Parameters
        ----------
        w_r : float
            Reference frequency [rad/s], for the speed point.
        """
        return {"speed": speed_record(self.speed / w_r, w_r),
                "amplitude": {"rad": self.amplitude, "deg": math.degrees(self.amplitude)},
                "stability": "stable" if self.stable else "unstable",
                "lag_frequency": {"value": self.frequency, "unit": "rad/s"},
                "growth_slope_per_s_per_rad": self.slope}


def _roots_on_grid(eq: _Equivalent, speed: float, amps: np.ndarray, g: np.ndarray,
                   jumps: list | None = None) -> list[LimitCycle]:
    """Limit cycles between grid points of opposite growth; a sign change that is a jump of ``g`` (no root:
    the self-consistent frequency of the critical mode switches between two solutions) goes to ``jumps``."""
    from scipy.optimize import brentq

    out = []
    w_r = eq.w_r
    omega = speed / w_r
    for k in range(len(amps) - 1):
        lo, hi = amps[k], amps[k + 1]
        glo, ghi = g[k], g[k + 1]
        if glo == 0.0 and k > 0:
            continue  # counted as the upper end of the previous bracket
        if glo == 0.0:
            root = lo
        elif ghi == 0.0:
            root = hi
        elif (glo < 0) != (ghi < 0):
            root = brentq(lambda a: _growth(eq, omega, a)[0], lo, hi, xtol=1e-15 * lo, rtol=1e-13, maxiter=200)
        else:
            continue
        g_root, nu_root = _growth(eq, omega, root)
        if abs(g_root) > 1e-9 * max(abs(glo), abs(ghi)) + 1e-14:
            if jumps is not None:
                jumps.append((float(speed), float(root)))
            continue
        h = 1e-5 * root
        slope = (_growth(eq, omega, root + h)[0] - _growth(eq, omega, root - h)[0]) / (2 * h) * w_r
        rising = ghi > glo if slope == 0.0 else slope > 0
        out.append(LimitCycle(speed=float(speed), amplitude=float(root), stable=not rising,
                              frequency=nu_root * w_r, slope=float(slope)))
    return out


def _amplitude_grid(law: DamperLaw, amplitudes, amplitude_range, points: int) -> np.ndarray:
    if amplitudes is not None:
        a = np.asarray(amplitudes, dtype=float)
        if a.ndim != 1 or a.size < 2 or not np.all(np.isfinite(a)) or np.any(a <= 0) or np.any(np.diff(a) <= 0):
            raise ParameterError("amplitudes", amplitudes, "must be at least two increasing lag amplitudes > 0 [rad]")
        return a
    if amplitude_range is None:
        amp = getattr(law, "amplitude", None)
        amplitude_range = (amp[0], amp[-1]) if law.kind == "elastomeric" else DEFAULT_AMPLITUDE_RANGE
    if len(amplitude_range) != 2:
        raise ParameterError("amplitude_range", amplitude_range, "must be (smallest, largest) lag amplitude [rad]")
    lo = _check_amplitude(amplitude_range[0], "amplitude_range")
    hi = _check_amplitude(amplitude_range[1], "amplitude_range")
    if not hi > lo:
        raise ParameterError("amplitude_range", amplitude_range, "the largest amplitude must exceed the smallest")
    if isinstance(points, bool) or not isinstance(points, (int, np.integer)) or points < 2:
        raise ParameterError("amplitude_points", points, "must be an integer >= 2")
    return np.geomspace(lo, hi, int(points))


def limit_cycles_at(rotor: PhysicalRotor, law: DamperLaw, speed: float, *, amplitudes=None,
                    amplitude_range=None, amplitude_points: int = DEFAULT_AMPLITUDE_POINTS) -> list[LimitCycle]:
    """The limit cycles at one rotor speed, by Brent's method between grid points of opposite growth.

    Parameters
    ----------
    rotor : PhysicalRotor
    law : DamperLaw
    speed : float
        Rotor speed [rad/s], > 0.
    amplitudes : array_like, optional
        Bracketing amplitude grid [rad], increasing; default log-spaced over ``amplitude_range``.
    amplitude_range : (float, float), optional
        Smallest and largest amplitude [rad]; default :data:`DEFAULT_AMPLITUDE_RANGE`
        (an elastomeric law: its table's range).
    amplitude_points : int
        Points of the log-spaced grid.

    Returns
    -------
    list of LimitCycle
        By increasing amplitude.
    """
    eq = _Equivalent(rotor, law)
    speed = _check_speed(speed)
    amps = _amplitude_grid(law, amplitudes, amplitude_range, amplitude_points)
    g, _ = _growth_row(eq, speed / eq.w_r, amps)
    return _roots_on_grid(eq, speed, amps, g)


#: Per-speed status of a map (:attr:`LimitCycleMap.status`).
_STATUS = {
    "stable": "stable at every amplitude in the range (no limit cycle)",
    "threshold": "disturbances above the threshold amplitude (the smallest unstable limit cycle) diverge",
    "bounded": "small disturbances grow to a stable limit cycle; no unstable cycle in the range",
    "unstable": "unstable at every amplitude in the range (no limit cycle)",
    "jump": "the growth rate changes sign only by a jump (see growth_jumps), not through a limit cycle",
}


@dataclass(frozen=True)
class LimitCycleMap:
    """Growth rate over (rotor speed, lag amplitude), the limit cycles and the threshold amplitudes.

    Attributes
    ----------
    rotor : PhysicalRotor
    law : DamperLaw
    speeds : ndarray, shape (S,)
        Rotor speeds [rad/s].
    amplitudes : ndarray, shape (A,)
        Lag amplitudes [rad] of the grid.
    growth : ndarray, shape (S, A)
        Largest growth rate [1/s] of the self-consistent modes.
    frequency : ndarray, shape (S, A)
        Lag frequency ``nu`` [rad/s] of the mode with that growth.
    cycles : tuple of LimitCycle
        Every limit cycle found, by speed then amplitude.
    threshold : ndarray, shape (S,)
        Smallest unstable-cycle amplitude [rad] per speed; ``nan`` where there is none.
    status : tuple of str
        Per speed: ``"stable"``, ``"threshold"``, ``"bounded"``, ``"unstable"`` or ``"jump"`` (see
        :meth:`to_dict`).
    jumps : tuple of (float, float)
        ``(speed [rad/s], amplitude [rad])`` where the growth rate changes sign by a jump, not through
        zero (the critical mode's self-consistent frequency switches between two solutions): not a
        limit cycle, and not used for the status.
    """

    rotor: PhysicalRotor
    law: DamperLaw
    speeds: np.ndarray
    amplitudes: np.ndarray
    growth: np.ndarray
    frequency: np.ndarray
    cycles: tuple
    threshold: np.ndarray
    status: tuple
    jumps: tuple = ()

    @property
    def w_r(self) -> float:
        """Reference frequency of the rotor [rad/s]."""
        return self.rotor.reference_frequency

    def cycles_at(self, index: int) -> list[LimitCycle]:
        """The limit cycles at ``speeds[index]``, by amplitude.

        Parameters
        ----------
        index : int
            Index into :attr:`speeds`.
        """
        s = self.speeds[index]
        return [c for c in self.cycles if c.speed == s]

    def branches(self) -> list[tuple[bool, np.ndarray, np.ndarray]]:
        """Limit cycles joined across neighbouring speeds into branches of one stability.

        A cycle continues the branch of the previous speed with the same
        stability whose amplitude is nearest in ``log A`` (within a factor 3).

        Returns
        -------
        list of (stable, speeds [rad/s], amplitudes [rad])
        """
        open_, done = [], []
        for i in range(len(self.speeds)):
            here = self.cycles_at(i)
            taken, nxt = set(), []
            for br in open_:
                stable, sp, am, last = br
                best, dist = None, math.log(3.0)
                for j, c in enumerate(here):
                    if j in taken or c.stable != stable or last != i - 1:
                        continue
                    d = abs(math.log(c.amplitude / am[-1]))
                    if d < dist:
                        best, dist = j, d
                if best is None:
                    done.append(br)
                else:
                    taken.add(best)
                    nxt.append((stable, sp + [here[best].speed], am + [here[best].amplitude], i))
            nxt += [(c.stable, [c.speed], [c.amplitude], i) for j, c in enumerate(here) if j not in taken]
            open_ = nxt
        done += open_
        return [(s, np.array(sp), np.array(am)) for s, sp, am, _ in done]

    def to_dict(self) -> dict:
        """JSON form in the project's vocabulary (speeds as speed points, amplitudes in rad and deg).

        Keys: ``law``, ``speeds`` (speed points), ``amplitudes`` (``rad``,
        ``deg``), ``growth_per_s`` (rows per speed), ``lag_frequency_rad_s``,
        ``limit_cycles`` (:meth:`LimitCycle.to_dict`), ``thresholds`` (per
        speed: speed point, ``status``, ``amplitude`` or ``None``) and
        ``status_meaning``.
        """
        w_r = self.w_r
        thr = []
        for i, s in enumerate(self.speeds):
            a = self.threshold[i]
            thr.append({"speed": speed_record(s / w_r, w_r), "status": self.status[i],
                        "amplitude": None if not math.isfinite(a) else {"rad": float(a), "deg": math.degrees(a)}})
        return {
            "law": self.law.to_dict(),
            "speeds": [speed_record(s / w_r, w_r) for s in self.speeds],
            "amplitudes": {"rad": self.amplitudes.tolist(), "deg": np.degrees(self.amplitudes).tolist()},
            "growth_per_s": self.growth.tolist(),
            "lag_frequency_rad_s": self.frequency.tolist(),
            "limit_cycles": [c.to_dict(w_r) for c in self.cycles],
            "thresholds": thr,
            "status_meaning": dict(_STATUS),
            "growth_jumps": [{"speed": speed_record(sp / w_r, w_r), "amplitude": {"rad": a, "deg": math.degrees(a)}}
                             for sp, a in self.jumps],
        }

    def plot(self, ax=None, **kwargs):
        """Draw the growth-rate map and the limit-cycle branches.

        Calls :func:`coleman.plotting.limit_cycle.plot_limit_cycle_map`.

        Parameters
        ----------
        ax : matplotlib Axes, optional
        **kwargs
            Passed on.

        Returns
        -------
        dict
            The artists.
        """
        from ..plotting.limit_cycle import plot_limit_cycle_map

        return plot_limit_cycle_map(self, ax=ax, **kwargs)


def _status(g_row: np.ndarray, cycles: list[LimitCycle], jumped: bool) -> tuple[str, float]:
    unstable = [c.amplitude for c in cycles if not c.stable]
    if unstable:
        return "threshold", min(unstable)
    if np.all(g_row < 0):
        return "stable", math.nan
    if np.all(g_row > 0):
        return "unstable", math.nan
    if cycles and not jumped:
        return "bounded", math.nan
    return "jump", math.nan


def limit_cycle_map(rotor: PhysicalRotor, law: DamperLaw, speeds, *, amplitudes=None, amplitude_range=None,
                    amplitude_points: int = DEFAULT_AMPLITUDE_POINTS, progress: bool = False) -> LimitCycleMap:
    """Growth rate over (speed, lag amplitude), limit cycles and threshold amplitude at each speed.

    Parameters
    ----------
    rotor : PhysicalRotor
        ``n >= 3`` equal blades; its ``lag_damper`` and ``lag_spring`` act in parallel with ``law``.
    law : DamperLaw
        The lag-damper law (:mod:`coleman.rotor.damper_law`).
    speeds : array_like
        Rotor speeds [rad/s], each > 0.
    amplitudes : array_like, optional
        The amplitude grid [rad]; default log-spaced over ``amplitude_range``.
    amplitude_range : (float, float), optional
        Default :data:`DEFAULT_AMPLITUDE_RANGE` (an elastomeric law: its table's range).
    amplitude_points : int
        Points of the log-spaced grid (default :data:`DEFAULT_AMPLITUDE_POINTS`).
    progress : bool
        Show a tqdm progress bar over the speeds (on stderr).

    Returns
    -------
    LimitCycleMap

    Examples
    --------
    >>> from coleman.io.rotor_file import load_rotor
    >>> from coleman.models import example_file
    >>> cfg = load_rotor(example_file("friction_damped"))
    >>> m = limit_cycle_map(cfg.rotor, cfg.lag_damper_law, [18.0], amplitude_points=13)
    >>> m.status[0], round(float(np.degrees(m.threshold[0])), 3)
    ('threshold', 1.774)
    """
    eq = _Equivalent(rotor, law)
    sp = np.atleast_1d(np.asarray(speeds, dtype=float))
    if sp.ndim != 1 or sp.size < 1 or not np.all(np.isfinite(sp)) or np.any(sp <= 0):
        raise ParameterError("speeds", speeds, "must be rotor speeds > 0 [rad/s]")
    amps = _amplitude_grid(law, amplitudes, amplitude_range, amplitude_points)
    if sp.size * amps.size > MAX_MAP_POINTS:
        raise ParameterError("amplitude_points", amps.size, f"the map has {sp.size * amps.size} points; the limit "
                             f"is {MAX_MAP_POINTS}")
    it = sp
    if progress:
        from tqdm import tqdm

        it = tqdm(sp, desc="limit cycles", unit="speed", leave=False)
    G = np.empty((sp.size, amps.size))
    F = np.empty_like(G)
    cycles, thr, status, jumps = [], np.full(sp.size, math.nan), [], []
    for i, s in enumerate(it):
        om = s / eq.w_r
        G[i], F[i] = _growth_row(eq, om, amps)
        found = _roots_on_grid(eq, float(s), amps, G[i], jumps)
        cycles += found
        st, thr[i] = _status(G[i], found, any(j[0] == float(s) for j in jumps))
        status.append(st)
    return LimitCycleMap(rotor=rotor, law=law, speeds=sp, amplitudes=amps, growth=G * eq.w_r, frequency=F * eq.w_r,
                         cycles=tuple(cycles), threshold=thr, status=tuple(status), jumps=tuple(jumps))
