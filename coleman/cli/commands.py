"""The table of ``coleman`` commands: name, one-line help, and the module that registers the parser.

:func:`coleman.cli.app.main` imports a command's module only when that
command runs (or its ``--help`` is asked for); ``coleman --help`` lists every
command from this table alone, so that it imports none of them, nor numpy or
scipy through them.  Each module's ``add_*_parser`` takes its one-line help
from :data:`HELP`, the one place it is written.
"""

from __future__ import annotations

__all__ = ["COMMANDS", "HELP"]

#: ``(command, module under coleman.cli that registers it)``, in the order of ``coleman --help``.
#: One module may register several commands (``floquet`` and ``simulate``).
COMMANDS = (
    ("stability", "stability"),
    ("charts", "charts"),
    ("design", "design"),
    ("identify", "identify"),
    ("sweep", "sweep"),
    ("floquet", "floquet"),
    ("simulate", "floquet"),
    ("response", "response"),
    ("limit-cycle", "limit_cycle"),
    ("report", "report"),
    ("shaft", "shaft"),
    ("drillstring", "drillstring"),
)

#: The one-line help of each command, as ``coleman --help`` lists it.
HELP = {
    "stability": "critical speeds and unstable ranges of one rotor",
    "charts": "regenerate the report's figures",
    "design": "inverse queries: keep instabilities out, minimum damping",
    "identify": "pylon mass, stiffness and damping (report p. 9) and airframe modes at the hub from tests",
    "sweep": "worst case over a tolerance box and Monte Carlo over parameter distributions",
    "floquet": "Floquet growth rates of a rotor without polar symmetry",
    "simulate": "time-domain response of the individual-blade equations",
    "response": "imbalance response on the pylon: amplitude at every shaft-critical speed, peaks, Bode plot",
    "limit-cycle": "limit cycles and threshold amplitudes with a nonlinear lag damper",
    "report": "ground-resonance compliance report (HTML, JSON, PDF) of one rotor",
    "shaft": "critical speeds of a flexible shaft on bearings (Prohl's transfer matrices)",
    "drillstring": "bottom-hole-assembly whirl during backreaming: simulations and maps",
}
