"""Reference rotors shared by the tests, the command line and the notebooks.

* :func:`worked_example` -- the report's numerical example (p. 28, Fig. 4):
  ``A1 = 0.07, A2 = 0.22, A3 = 0.1, s = 1``, ``w_r = 155`` cycles per minute.
  The report reads 136, 196 and 342 rpm off the chart.
* :func:`example_helicopter` -- a physical-unit four-blade helicopter on its
  landing gear: Hammond's (1974) rotor, SI values (see :func:`hammond_1974`).
* :func:`two_blade_example` -- a two-blade rotor on an isotropic pylon (eq. 38).

Rotors without polar symmetry (individual-blade
:class:`~coleman.floquet.BladedRotor`, analysed with Floquet theory):

* :func:`hammond_1974` -- Hammond's four-blade rotor, optionally with one lag
  damper inoperative (the standard certification case, 14 CFR 27.663).
* :func:`one_damper_inoperative`, :func:`degraded_damper`,
  :func:`mistuned_lag_spring` -- one dissimilar blade on a 3-, 4- or 5-blade
  version of that rotor.
* :func:`two_blade_anisotropic` -- two blades on an anisotropic pylon.

Hammond's hub masses
--------------------
Hammond lists "hub" masses ``m_x = 8026.6 kg`` and ``m_y = 3283.6 kg`` next to
the blade mass ``m_b = 94.9 kg``.  We read them as **excluding** the blades
(the rotor's ``M_x = m_x + 4 m_b = 8406.2 kg``), because the blade mass and
inertia are given separately and enter the hub equations through the blade
coordinates, as in eqs. 17-24; the individual-blade model and
:class:`~coleman.rotor.physical.PhysicalRotor` both add ``n m_b`` to the hub.
Pass ``hub_includes_blades=True`` to :func:`hammond_1974` for the other
reading (``m_x = 8026.6 - 4 m_b``).  The test suite
(``tests/floquet/test_floquet.py::test_hammond_hub_mass_readings``) reports how much
the unstable range moves between the two readings; the sources available to
us do not settle the question beyond this argument.
"""

from __future__ import annotations


from .rotor.nondimensional import Rotor
from .rotor.speed import RAD_S_PER_RPM

__all__ = ["CPM", "worked_example", "two_blade_example", "example_helicopter", "WORKED_EXAMPLE_REPORT_RPM",
           "hammond_1974", "one_damper_inoperative", "degraded_damper", "mistuned_lag_spring",
           "two_blade_anisotropic", "HAMMOND_1974", "EXAMPLE_FILES", "example_file"]

EXAMPLE_FILES = ("rotor", "hammond", "one_damper_inoperative", "interblade_5blade", "interblade_5blade_one_inoperative",
                 "helicopter_modes", "helicopter_modes_one_damper_inoperative", "friction_damped")
"""Rotor files shipped with the package (``coleman/examples/NAME.toml``; ``--example NAME`` on the command line):
the README's illustrative 4-blade rotor, Hammond's (1974) rotor (:data:`HAMMOND_1974`), Hammond's rotor
with the lag damper of blade 0 removed (``[[blade]]`` override, for ``coleman floquet``), a five-blade rotor
with inter-blade lag dampers (docs/theory.md, "Lag damper attachments"), that rotor with the damper
between blades 0 and 1 inoperative (for ``coleman floquet``), the README's rotor on a helicopter given
by three airframe modes, one a roll mode (``[[airframe_mode]]``, for ``coleman stability``;
docs/airframe_modes.md), that helicopter with the lag damper of blade 0 inoperative (``[[blade]]``
override on the airframe modes, for ``coleman floquet``), and a friction-damped rotor (``[lag_damper_law]`` table, for
``coleman limit-cycle``)."""


def example_file(name: str):
    """Path of the shipped rotor file ``name`` (one of :data:`EXAMPLE_FILES`), in the installed package.

    Parameters
    ----------
    name : str
        One of :data:`EXAMPLE_FILES`.

    Returns
    -------
    pathlib.Path
    """
    from importlib.resources import files
    from pathlib import Path

    from .errors import ParameterError

    if name not in EXAMPLE_FILES:
        raise ParameterError("example", name, f"must be one of {', '.join(EXAMPLE_FILES)}")
    return Path(str(files("coleman") / "examples" / f"{name}.toml"))

CPM = RAD_S_PER_RPM
"""One cycle per minute in rad/s."""

WORKED_EXAMPLE_REPORT_RPM = {"shaft_critical": 136.0, "self_excited_start": 196.0, "self_excited_end": 342.0}
"""Speeds the report reads off Fig. 4 (two significant figures in omega^2)."""


def worked_example(**changes) -> Rotor:
    """The report's worked example (p. 28): ``A1=0.07, A2=0.22, A3=0.1, s=1``, ``w_r = 155 cpm``."""
    base = dict(A1=0.07, A2=0.22, A3=0.1, s=1.0, blades=4, w_r=155 * CPM)
    base.update(changes)
    return Rotor(**base)


def two_blade_example(**changes) -> Rotor:
    """Two blades on an isotropic pylon with the worked example's parameters (eq. 38)."""
    return worked_example(blades=2, **changes)


HAMMOND_1974 = dict(
    blades=4,
    blade_mass=94.9,                 # kg
    hinge_offset=0.3048,             # m
    blade_cg_offset=289.1 / 94.9,    # m, from S_b = m_b b = 289.1 kg m
    blade_inertia=1084.7,            # kg m^2 about the lag hinge
    lag_spring=0.0,
    lag_damper=4067.5,               # N m s/rad
    pylon_mass_x=8026.6,             # kg ("hub" mass; blades excluded, see module docstring)
    pylon_mass_y=3283.6,             # kg
    stiffness_x=1_240_481.8,         # N/m
    stiffness_y=1_240_481.8,         # N/m
    damping_x=51_078.7,              # N s/m
    damping_y=25_539.35,             # N s/m, half of damping_x
)
"""Hammond (1974), J. American Helicopter Society 19(4), SI units."""


def example_helicopter(**changes):
    """A four-blade helicopter on its landing gear, in SI units: Hammond's (1974) rotor.

    Returns a :class:`coleman.rotor.physical.PhysicalRotor` (imports the units layer
    lazily); ``changes`` override fields, e.g. ``blades=3``.
    """
    from .rotor.physical import PhysicalRotor

    return PhysicalRotor(**{**HAMMOND_1974, **changes})


def hammond_1974(inoperative: int | None = None, *, hub_includes_blades: bool = False):
    """Hammond's four-blade rotor as an individual-blade :class:`~coleman.floquet.BladedRotor` (SI).

    Parameters
    ----------
    inoperative : int, optional
        Index of a blade whose lag damper is removed (``B_beta = 0``).
    hub_includes_blades : bool
        Read the hub masses as including the four blades (see the module docstring).
    """
    from .floquet import BladedRotor

    changes = {}
    if hub_includes_blades:
        nb = HAMMOND_1974["blades"] * HAMMOND_1974["blade_mass"]
        changes = dict(pylon_mass_x=HAMMOND_1974["pylon_mass_x"] - nb, pylon_mass_y=HAMMOND_1974["pylon_mass_y"] - nb)
    rotor = BladedRotor.from_physical(example_helicopter(**changes))
    return rotor if inoperative is None else rotor.with_blade(inoperative, lag_damper=0.0)


def _dissimilar(blades: int, index: int, **blade_changes):
    from .floquet import BladedRotor

    return BladedRotor.from_physical(example_helicopter(blades=blades)).with_blade(index, **blade_changes)


def one_damper_inoperative(blades: int = 4, index: int = 0):
    """Hammond's rotor with ``blades`` blades (3, 4, 5, ...) and the lag damper of blade ``index`` removed.

    Parameters
    ----------
    blades : int
        Number of equal, equally spaced blades.
    index : int
        Blade whose damper is inoperative.
    """
    return _dissimilar(blades, index, lag_damper=0.0)


def degraded_damper(k: float, blades: int = 4, index: int = 0):
    """Hammond's rotor with the lag damping of blade ``index`` scaled by ``k``.

    Parameters
    ----------
    k : float
        Damper effectiveness, ``>= 0`` (0: inoperative, 1: nominal).
    blades : int
        Number of blades.
    index : int
        The degraded blade.
    """
    from .floquet.model import _value

    return _dissimilar(blades, index, lag_damper=_value("k", k) * HAMMOND_1974["lag_damper"])


def mistuned_lag_spring(lag_spring: float, blades: int = 4, index: int = 0, nominal: float = 0.0):
    """Hammond's rotor with a mistuned lag spring on one blade.

    Parameters
    ----------
    lag_spring : float
        Spring of blade ``index`` [N m/rad].
    blades : int
        Number of blades.
    index : int
        The mistuned blade.
    nominal : float
        Spring of the other blades [N m/rad] (Hammond's rotor has none).
    """
    from .floquet import BladedRotor

    rotor = BladedRotor.from_physical(example_helicopter(blades=blades, lag_spring=nominal))
    return rotor.with_blade(index, lag_spring=lag_spring)


def two_blade_anisotropic(s: float = 2.0, mu: float = 1.0, **changes):
    """Two blades on an anisotropic pylon, with the worked example's other parameters.

    Nondimensional (``w_r = 1``); the report stops at this case (p. 22).

    Parameters
    ----------
    s : float
        Stiffness ratio ``K_y / K_x``.
    mu : float
        Mass ratio ``M_y / M_x``.
    **changes
        Other arguments of :meth:`coleman.floquet.BladedRotor.nondimensional`
        (``A1``, ``lambda_beta``, ...).
    """
    from .floquet import BladedRotor

    base = dict(A1=0.07, A2=0.22, A3=0.1, s=s, mu=mu, blades=2)
    base.update(changes)
    return BladedRotor.nondimensional(**base)
