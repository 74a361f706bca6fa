"""Time simulation of the BHA, many operating points at once (docs/drillstring.md, "Integration").

:func:`simulate_batch` integrates the nondimensional equations (B8) of every operating point
(speed, pull-out speed, stabilizer friction) together with :func:`~coleman.drillstring.integrate.integrate_runs`
and reduces each run to its :class:`Measures` (eqs. B10-B12); :func:`simulate` does one point and keeps its
time history (:class:`Simulation`, with ``.plot()``).  The work is bounded: the window and the transient
are at most :data:`MAX_DURATION` natural periods' worth of nondimensional time together, and the
integrator stops after :data:`~coleman.drillstring.integrate.MAX_STEPS` step attempts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..core.engine import ENGINES
from ..core.engine import resolve_engine as core_engine
from ..errors import ColemanError, ParameterError, check_real
from ..rotor.speed import speed_point
from .integrate import MAX_STEPS, Integration, integrate_runs
from .model import PARAMETERS, Drillstring, parameter_matrix
from .rhs import CONTROLLED, STATE, diagnostics, energy, rhs
from .whirl import classify

__all__ = ["Settings", "Measures", "Simulation", "simulate_batch", "simulate", "initial_state", "MAX_DURATION",
           "ENGINES", "resolve_engine"]

MAX_DURATION = 20_000.0
"""Longest run, transient plus window, in nondimensional time ``tau = omega t``."""
_P = {name: i for i, name in enumerate(PARAMETERS)}
_S = {name: i for i, name in enumerate(STATE)}


@dataclass(frozen=True)
class Settings:
    """How a run is integrated and measured (docs/drillstring.md, "Integration").

    Parameters
    ----------
    transient : float
        Nondimensional time ``omega t`` discarded before the window, >= 0.
    window : float
        Length of the measuring window (eq. B11), > 0.
    rtol, atol : float
        Local error tolerances of the integrator.
    slip : float
        Friction regularisation ``s_eps / (omega c_o)`` (eq. B5).
    ramp : float
        Contact-damping ramp ``p_eps / c_o`` (eq. B4).
    initial : {"synchronous", "rest"}
        Start on the linear unbalance orbit (B9, its radius held below the collar clearance) or centred at rest.
    """

    transient: float = 150.0
    window: float = 150.0
    rtol: float = 1e-7
    atol: float = 1e-9
    slip: float = 1e-3
    ramp: float = 1e-3
    initial: str = "synchronous"

    def __post_init__(self) -> None:
        object.__setattr__(self, "transient", check_real("transient", self.transient))
        object.__setattr__(self, "window", check_real("window", self.window, positive=True))
        for f in ("rtol", "atol", "slip", "ramp"):
            object.__setattr__(self, f, check_real(f, getattr(self, f), positive=True))
        if self.transient + self.window > MAX_DURATION:
            raise ParameterError("window", self.window, f"transient + window must be <= {MAX_DURATION:g}")
        if self.initial not in ("synchronous", "rest"):
            raise ParameterError("initial", self.initial, "must be 'synchronous' or 'rest'")

    def to_dict(self) -> dict:
        """JSON form."""
        return {"transient_tau": self.transient, "window_tau": self.window, "rtol": self.rtol, "atol": self.atol,
                "slip_regularisation": self.slip, "contact_ramp": self.ramp, "initial": self.initial}


def initial_state(P: np.ndarray, kind: str = "synchronous") -> np.ndarray:
    """Initial states (rows :data:`~coleman.drillstring.rhs.STATE`) of the runs with parameters ``P``.

    Parameters
    ----------
    P : ndarray (len(PARAMETERS), runs)
    kind : {"synchronous", "rest"}
        ``"synchronous"``: the orbit (B9, with the support stiffness ``k_0 / k`` for 1 when there is one) with
        the linear damping plus 0.05, scaled to a radius at most 0.9
        (inside the collar clearance); ``"rest"``: centred and at rest.

    Returns
    -------
    ndarray (len(STATE), runs)
    """
    N = P.shape[1]
    Y = np.zeros((len(STATE), N))
    if kind == "synchronous":
        eta, eps = P[_P["eta"]], P[_P["eps"]]
        k = np.where(P[_P["k0"]] > 0, P[_P["k0"]], 1.0)
        z = eps * eta**2 / (k - eta**2 + 1j * (P[_P["z2"]] + 0.05) * eta)
        z = z * np.minimum(1.0, 0.9 / np.maximum(np.abs(z), 1e-300))
        Y[0], Y[1] = z.real, z.imag
        Y[2], Y[3] = -eta * z.imag, eta * z.real
    return Y


@dataclass
class Measures:
    """The measures of every run of a batch (eqs. B10-B12), arrays of one entry per run.

    Attributes
    ----------
    speed : ndarray
        Surface speed ``Omega`` [rad/s].
    pull_speed : ndarray
        ``V`` [m/s].
    friction : ndarray
        Stabilizer friction ``mu_s``.
    eta : ndarray
        Speed ratio ``Omega / omega``.
    acceleration_rms : ndarray
        ``RMS(x1'') / (omega^2 c_o)`` (eq. B11).
    acceleration_rms_total : ndarray
        The same of ``|x''|``.
    impulse : ndarray
        ``I`` of eq. (B11) over the window.
    wall_contact, stabilizer_contact : ndarray
        Contact fractions of the window.
    whirl_ratio, whirl_spread : ndarray
        ``lambda`` and ``sigma_lambda`` in wall contact (``nan`` without contact).
    slip : ndarray
        Mean collar slip in contact over ``R Omega``.
    max_radius : ndarray
        Largest ``delta / c_o`` in the window.
    energy_input : ndarray
        ``W_in`` [k c_o^2] over the run.
    dissipation : dict of ndarray
        ``fluid``, ``contact``, ``friction``, ``pipe`` (eq. B10).
    energy_closure : ndarray
        ``|E(T) - E(0) - W_in + D| / max(|W_in|, D)``.
    whirl : ndarray of str
        The class of eq. (B12).
    steps : ndarray
        Accepted steps.
    """

    speed: np.ndarray
    pull_speed: np.ndarray
    friction: np.ndarray
    eta: np.ndarray
    acceleration_rms: np.ndarray
    acceleration_rms_total: np.ndarray
    impulse: np.ndarray
    wall_contact: np.ndarray
    stabilizer_contact: np.ndarray
    whirl_ratio: np.ndarray
    whirl_spread: np.ndarray
    slip: np.ndarray
    max_radius: np.ndarray
    energy_input: np.ndarray
    dissipation: dict = field(default_factory=dict)
    energy_closure: np.ndarray = None
    whirl: np.ndarray = None
    steps: np.ndarray = None

    ARRAYS = ("speed", "pull_speed", "friction", "eta", "acceleration_rms", "acceleration_rms_total", "impulse",
              "wall_contact", "stabilizer_contact", "whirl_ratio", "whirl_spread", "slip", "max_radius",
              "energy_input", "energy_closure", "steps")

    def to_arrays(self) -> dict[str, np.ndarray]:
        """Flat arrays (the chunk results of a map, :func:`from_arrays` reads them back)."""
        d = {k: np.asarray(getattr(self, k)) for k in self.ARRAYS}
        d.update({f"dissipation_{k}": v for k, v in self.dissipation.items()})
        d["whirl"] = np.asarray(self.whirl, dtype=str)
        return d

    @classmethod
    def from_arrays(cls, d: dict) -> "Measures":
        """Rebuild from :meth:`to_arrays` (possibly concatenated chunks).

        Parameters
        ----------
        d : dict of ndarray
        """
        kw = {k: np.asarray(d[k]) for k in cls.ARRAYS}
        diss = {k[len("dissipation_"):]: np.asarray(v) for k, v in d.items() if k.startswith("dissipation_")}
        return cls(dissipation=diss, whirl=np.asarray(d["whirl"]).astype(str), **kw)

    def record(self, i: int) -> dict:
        """Run ``i`` as JSON in the project's vocabulary (speeds as speed points, units named).

        Parameters
        ----------
        i : int
        """
        def num(v):
            v = float(v)
            return v if math.isfinite(v) else None

        return {"speed": speed_point(self.speed[i]), "pull_speed": {"value": num(self.pull_speed[i]), "unit": "m/s"},
                "stabilizer_friction": num(self.friction[i]), "speed_ratio": num(self.eta[i]),
                "whirl": str(self.whirl[i]),
                "acceleration_rms": {"value": num(self.acceleration_rms[i]), "unit": "omega^2 c_o",
                                     "of": "x1 (seed)"},
                "acceleration_rms_total": {"value": num(self.acceleration_rms_total[i]), "unit": "omega^2 c_o"},
                "impulse": {"value": num(self.impulse[i]), "unit": "k c_o / omega"},
                "wall_contact_fraction": num(self.wall_contact[i]),
                "stabilizer_contact_fraction": num(self.stabilizer_contact[i]),
                "whirl_ratio": num(self.whirl_ratio[i]), "whirl_spread": num(self.whirl_spread[i]),
                "slip_ratio": num(self.slip[i]), "max_radius": {"value": num(self.max_radius[i]), "unit": "c_o"},
                "energy": {"unit": "k c_o^2", "input": num(self.energy_input[i]),
                           **{f"dissipated_{k}": num(v[i]) for k, v in self.dissipation.items()},
                           "closure": num(self.energy_closure[i])},
                "steps": int(self.steps[i])}


@dataclass
class Simulation:
    """One run with its time history (from :func:`~coleman.drillstring.simulation.simulate`).

    Attributes
    ----------
    model : Drillstring
    settings : Settings
    measures : Measures
        One entry.
    tau : ndarray (n,)
        Nondimensional time of the accepted steps.
    states : ndarray (len(STATE), n)
    derived : dict of ndarray
        :func:`~coleman.drillstring.rhs.diagnostics` at the samples.
    """

    model: Drillstring
    settings: Settings
    measures: Measures
    tau: np.ndarray
    states: np.ndarray
    derived: dict

    @property
    def window(self) -> np.ndarray:
        """Mask of the samples inside the measuring window."""
        return self.tau >= self.settings.transient

    def to_dict(self) -> dict:
        """JSON summary: the model, the settings, the run's measures."""
        return {"model": self.model.to_dict(), "settings": self.settings.to_dict(), "run": self.measures.record(0),
                "samples": int(self.tau.size)}

    def plot(self, ax=None):
        """The orbit ``x / c_o`` in the window with the stabilizer and collar clearances.

        Parameters
        ----------
        ax : matplotlib Axes, optional

        Returns
        -------
        Axes
        """
        from ..plotting.drillstring import plot_orbit

        return plot_orbit(self, ax)


def _operating(model: Drillstring, speeds, pull_speeds, frictions, settings: Settings):
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    pull = np.broadcast_to(np.asarray(pull_speeds, dtype=float), speeds.shape)
    fr = np.broadcast_to(np.asarray(model.stabilizer_friction if frictions is None else frictions, dtype=float),
                         speeds.shape)
    if speeds.size == 0:
        raise ParameterError("speed", speeds.size, "no operating point: the speed grid is empty")
    groups = [model.groups(float(w), float(v), stabilizer_friction=float(m), slip=settings.slip, ramp=settings.ramp)
              for w, v, m in zip(speeds, pull, fr)]
    return speeds, np.asarray(pull, dtype=float), np.asarray(fr, dtype=float), parameter_matrix(groups)


def _measures(speeds, pull, fr, P, y0, res, settings: Settings) -> Measures:
    Y = res.y
    T = settings.window
    tau_end = settings.transient + settings.window
    eta = P[_P["eta"]]
    tw = Y[_S["Tw"]]
    with np.errstate(invalid="ignore", divide="ignore"):
        lam = np.where(tw > 0, Y[_S["L1"]] / tw / eta, np.nan)
        var = np.where(tw > 0, Y[_S["L2"]] / tw - (Y[_S["L1"]] / tw) ** 2, np.nan)
        spread = np.sqrt(np.maximum(var, 0.0)) / eta
        slip = np.where(tw > 0, Y[_S["Sl"]] / tw / (P[_P["r_c"]] * eta), np.nan)
    diss = {"fluid": Y[_S["D_fluid"]], "contact": Y[_S["D_contact"]], "friction": Y[_S["D_friction"]],
            "pipe": Y[_S["D_pipe"]]}
    total_d = sum(diss.values())
    win = Y[_S["W_in"]]
    de = energy(np.full(Y.shape[1], tau_end), Y, P) - energy(np.zeros(Y.shape[1]), y0, P)
    closure = np.abs(de - win + total_d) / np.maximum(np.maximum(np.abs(win), total_d), 1e-300)
    wall = tw / T
    return Measures(speeds, pull, fr, eta, np.sqrt(Y[_S["A1"]] / T), np.sqrt(Y[_S["A"]] / T), Y[_S["I"]], wall,
                    Y[_S["Ts"]] / T, lam, spread, slip, res.max_radius, win, diss, closure,
                    classify(wall, lam, spread, slip), res.steps)


def resolve_engine(engine: str | None = None) -> str:
    """The integrator that :func:`simulate_batch` uses: ``"numba"`` or ``"numpy"``.

    Parameters
    ----------
    engine : {"auto", "numba", "numpy"}, optional
        ``None`` reads ``COLEMAN_DRILLSTRING_ENGINE``; the rule of :func:`coleman.core.engine.resolve_engine`.

    Returns
    -------
    str
    """
    return core_engine(engine, "COLEMAN_DRILLSTRING_ENGINE")


def simulate_batch(model: Drillstring, speeds, pull_speeds=0.0, frictions=None, *, settings: Settings | None = None,
                   initial=None, engine: str | None = None) -> Measures:
    """Integrate every operating point together and measure each run (module docstring).

    With numba installed (the ``fast`` extra) the runs go through the compiled kernel
    (:mod:`coleman.drillstring._kernel`: the same equations, method and tolerances, run by run), otherwise
    through the vectorised numpy integrator, which is the reference (docs/drillstring.md, "Integration").

    Parameters
    ----------
    model : Drillstring
    speeds : array_like
        Surface speeds ``Omega`` [rad/s], > 0; one run each.
    pull_speeds : array_like
        Pull-out speeds ``V`` [m/s], >= 0 (broadcast against ``speeds``).
    frictions : array_like, optional
        Stabilizer friction ``mu_s`` of each run (default the model's).
    settings : Settings, optional
    initial : ndarray (4, runs) or (4,), optional
        ``y1, y2, y1', y2'`` at ``tau = 0`` instead of ``settings.initial``.
    engine : {"auto", "numba", "numpy"}, optional
        The integrator (default: the environment variable ``COLEMAN_DRILLSTRING_ENGINE``, else ``"auto"``:
        numba when it can be imported, numpy otherwise); see :func:`resolve_engine`.

    Returns
    -------
    Measures
    """
    settings = Settings() if settings is None else settings
    engine = resolve_engine(engine)
    speeds, pull, fr, P = _operating(model, speeds, pull_speeds, frictions, settings)
    y0 = _start(P, settings, initial)
    t_end = settings.transient + settings.window
    if engine == "numba":
        from ._kernel import integrate_kernel

        y, steps, rejected, rmax, status = integrate_kernel(y0, P, settings.transient, t_end, rtol=settings.rtol,
                                                            atol=settings.atol, controlled=CONTROLLED, h0=_h0(P),
                                                            max_steps=MAX_STEPS)
        if status == 1:
            raise ColemanError(f"the integration needed more than {MAX_STEPS} steps (all runs together): "
                               "loosen rtol/atol or shorten the run")
        if status == 2:
            raise ColemanError("the integration produced a non-finite state (check the parameters)")
        res = Integration(y, steps, rejected, rmax)
    else:
        res = integrate_runs(rhs, y0, P, settings.transient, t_end, rtol=settings.rtol, atol=settings.atol,
                             controlled=CONTROLLED, h0=_h0(P))
    return _measures(speeds, pull, fr, P, y0, res, settings)


def _start(P, settings, initial):
    y0 = initial_state(P, settings.initial)
    if initial is not None:
        a = np.asarray(initial, dtype=float)
        if a.shape[0] != 4 or not np.all(np.isfinite(a)):
            raise ParameterError("initial", a.shape, "must be finite y1, y2, y1', y2' (4 rows)")
        y0[:4] = a.reshape(4, -1) if a.ndim == 2 else a[:, None]
    return y0


def _h0(P):
    return 0.02 / np.maximum(1.0, P[_P["eta"]])


def simulate(model: Drillstring, speed: float, pull_speed: float = 0.0, friction: float | None = None, *,
             settings: Settings | None = None, initial=None) -> Simulation:
    """One run with its time history (module docstring).

    Parameters
    ----------
    model : Drillstring
    speed : float
        ``Omega`` [rad/s].
    pull_speed : float
        ``V`` [m/s].
    friction : float, optional
        Stabilizer friction (default the model's).
    settings : Settings, optional
    initial : ndarray (4,), optional
        ``y1, y2, y1', y2'`` at ``tau = 0``.

    Returns
    -------
    Simulation
    """
    settings = Settings() if settings is None else settings
    speeds, pull, fr, P = _operating(model, [speed], [pull_speed], None if friction is None else [friction], settings)
    y0 = _start(P, settings, initial)
    res = integrate_runs(rhs, y0, P, settings.transient, settings.transient + settings.window, rtol=settings.rtol,
                         atol=settings.atol, controlled=CONTROLLED, h0=_h0(P), record=True)
    tau, states = res.history[0]
    Pn = np.repeat(P, tau.size, axis=1)
    return Simulation(model, settings, _measures(speeds, pull, fr, P, y0, res, settings), tau, states,
                      diagnostics(tau, states, Pn))
