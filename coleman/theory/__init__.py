"""The report's charts and criteria: stability charts (Figs. 4-6, 11), real and imaginary equations
(Figs. 7-9) and the damping that removes the self-excited range (Fig. 10).

* :mod:`coleman.theory.charts` -- :func:`stability_chart`, :func:`two_blade_chart`;
* :mod:`coleman.theory.real_imaginary` -- :func:`real_imaginary_curves`;
* :mod:`coleman.theory.damping` -- :func:`exact_required_damping`, :func:`approximate_required_damping`;
* :mod:`coleman.theory.limit_cycle` -- :func:`limit_cycle_map`, limit cycles of a nonlinear lag damper
  (docs/limit_cycles.md).
"""

from .damping import approximate_required_damping, exact_required_damping
from .real_imaginary import real_imaginary_curves
from .charts import stability_chart, two_blade_chart
from .limit_cycle import limit_cycle_map

__all__ = ["stability_chart", "two_blade_chart", "real_imaginary_curves", "exact_required_damping",
           "approximate_required_damping", "limit_cycle_map"]
