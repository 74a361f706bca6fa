"""Start a simulation on the critical mode of the equivalent rotor, and measure the lag envelope.

Independent of :mod:`coleman.theory.limit_cycle` in how it finds the mode: the eigenvectors of the
individual-blade equations in the rotating frame (isotropic pylon), not eq. 31.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg

from coleman.floquet import BladedRotor
from coleman.floquet.simulate import simulate
from coleman.theory.limit_cycle import equivalent_rotor


def critical_mode_state(rotor, law, speed: float, amplitude: float, frequency: float) -> np.ndarray:
    """Fixed-frame state ``[q, q']`` at ``t = 0`` on the least stable mode of the equivalent rotor.

    The mode's complex eigenvector in the rotating frame is scaled so that every blade's lag amplitude
    is ``amplitude``; the rotating and the fixed frame coincide at ``t = 0``.
    """
    br = BladedRotor.from_physical(equivalent_rotor(rotor, law, amplitude, frequency))
    M, C, K = br.rotating_matrices(speed)
    N = br.dof
    A = np.block([[np.zeros((N, N)), np.eye(N)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    lam, vec = scipy.linalg.eig(A)
    k = int(np.argmax(lam.real))
    v = vec[:N, k]
    v = v / np.max(np.abs(v[2:])) * amplitude
    X, Xd = v, lam[k] * v
    q, qd = X.real.copy(), Xd.real.copy()
    # hub: x + i y = (X + i Y) e^{i omega t}; at t = 0 the velocity gains i omega (X + i Y)
    qd[0] = (Xd[0] - speed * X[1]).real
    qd[1] = (Xd[1] + speed * X[0]).real
    return np.concatenate([q, qd])


def lag_envelope(sim, frequency: float) -> np.ndarray:
    """Mean over the blades of ``|beta_k + i betadot_k / nu|`` at each sample (the harmonic lag amplitude)."""
    beta, rate = sim.q[:, 2:], sim.qdot[:, 2:]
    return np.mean(np.hypot(beta, rate / frequency), axis=1)


def run(rotor, law, speed, amplitude, frequency, revolutions):
    """Simulate the linearised rotor with the law from the critical mode at ``amplitude``."""
    br = BladedRotor.from_physical(rotor)
    x0 = critical_mode_state(rotor, law, speed, amplitude, frequency)
    sim = simulate(br, speed, revolutions * 2 * math.pi / speed, initial=x0, samples_per_rev=32, rtol=1e-8,
                   lag_damper_law=law)
    return sim, lag_envelope(sim, frequency)


def floquet_mode_state(rotor, law, speed: float, amplitude: float, frequency: float) -> np.ndarray:
    """State ``[q, q']`` at ``t = 0`` on the least stable Floquet mode of the equivalent rotor (any pylon).

    The eigenvector of the monodromy matrix with the largest multiplier, scaled so that the largest blade
    lag is ``amplitude``; its real part.
    """
    from coleman.floquet.monodromy import monodromy

    br = BladedRotor.from_physical(equivalent_rotor(rotor, law, amplitude, frequency))
    mu, vec = np.linalg.eig(monodromy(br, speed))
    v = vec[:, int(np.argmax(np.abs(mu)))]
    v = v / np.max(np.abs(v[2:br.dof])) * amplitude
    return v.real.copy()


def run_floquet(rotor, law, speed, amplitude, frequency, revolutions):
    """As :func:`run`, started on the Floquet mode (an anisotropic pylon)."""
    br = BladedRotor.from_physical(rotor)
    x0 = floquet_mode_state(rotor, law, speed, amplitude, frequency)
    sim = simulate(br, speed, revolutions * 2 * math.pi / speed, initial=x0, samples_per_rev=32, rtol=1e-8,
                   lag_damper_law=law)
    return sim, lag_envelope(sim, frequency)
