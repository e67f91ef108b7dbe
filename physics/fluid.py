"""The pore fluid's diffusivity and the stability bounds of its coupling to the grains (paper Eqs. 6-8;
docs/stability.md). SI units."""
import math

import numpy as np

__all__ = ["PHI_REF", "CN_MAX_DIFFUSION_NUMBER", "diffusivity", "explicit_step_limit", "max_coupling_time",
           "ramp_lag", "skeleton_storage", "column_response"]

from physics.paper import PHI0 as PHI_REF     # Table 1's initial porosity: the bounds below are estimated at it
CN_MAX_DIFFUSION_NUMBER = 2.0   # D dt_f / dx^2 above which CN coupled to the grains blew up (docs/stability.md)


def diffusivity(k, beta, eta, phi=PHI_REF):
    """Pressure diffusivity D = k / (beta phi eta) [m2/s] of Eq. 6 (~54 m2/s for Table 1); inf at beta = 0."""
    return k / (beta * phi * eta) if beta > 0 else math.inf


def explicit_step_limit(dx, D):
    """Largest stable fluid step [s] of the explicit 2D scheme on a grid of spacing dx: dx^2 / (4 D)."""
    return dx ** 2 / (4.0 * D)


def max_coupling_time(d, dx, beta, m, phi=PHI_REF):
    """Longest stable interval [s] between fluid updates of the staggered grain-fluid coupling.

    The pore fluid holds each grain with an undrained spring: moving a grain of area A = pi d^2/4 by delta
    across a grid cell of size dx changes the cell's porosity by A delta/dx^2, the pressure by that over
    beta phi (1 - phi) (Eq. 6), and the drag (Eq. 8, V = A D, D = pi d / 4 for a row of mean grains) by
    V/(1 - phi) dP/dx, so k_f = D A^2 / ((1 - phi)^2 beta phi dx^4). Held constant over the interval T
    (explicit staggering), such a spring is stable for omega T <= 2, omega = sqrt(k_f/m). Returns 0 at
    beta = 0, which has no finite spring (only coupling every step, measured stable, is allowed)."""
    if beta == 0:
        return 0.0
    area = math.pi * d ** 2 / 4
    thickness = math.pi * d / 4
    k_f = thickness * area ** 2 / ((1 - phi) ** 2 * beta * phi * dx ** 4)
    return 2.0 / math.sqrt(k_f / m)


def skeleton_storage(phi_a, phi_b, dP):
    """Storage [1/Pa] of the grain skeleton per node: Eq. 6's compaction source div(u_s) = dphi / ((1 - phi)
    dt) read as storage beside beta phi, from the porosities phi_a, phi_b before and after a pore-pressure
    rise dP [Pa] (the layer dilates as its effective stress falls)."""
    phi_a, phi_b = np.asarray(phi_a, float), np.asarray(phi_b, float)
    return (phi_b - phi_a) / ((1.0 - 0.5 * (phi_a + phi_b)) * dP)


def ramp_lag(storage, k, dy, rate, eta):
    """Steady lag P_base - P_top [Pa] of a base pressure rising at ``rate`` [Pa/s] through a column of grid
    nodes (bottom node first, at the imposed pressure; spacing dy [m]; half control lengths at both ends,
    as physics/pore_fluid_ref.py's grid; no flux through the top). Once steady, every node rises at the
    rate, so each face carries the storage above it, rate * sum(S l), across dy at the harmonic mean of
    its two nodes' k. storage S [1/Pa] (beta phi, plus skeleton_storage), k [m2] per node, eta [Pa s].
    Uniform S and k: rate S eta h^2 / (2 k), h = (n - 1) dy (Table 1's estimate, with S = beta phi)."""
    S, k = np.asarray(storage, float), np.asarray(k, float)
    length = np.full(S.size, float(dy))
    length[[0, -1]] = 0.5 * dy
    above = np.cumsum((S * length)[::-1])[::-1]          # above[j]: storage of nodes j..n-1 per unit area
    k_face = 2.0 / (1.0 / k[:-1] + 1.0 / k[1:])
    return float(np.sum(rate * above[1:] * eta * dy / k_face))


def column_response(omega, h, D):
    """Complex P_top / P_base of a column of height h [m] and diffusivity D [m2/s] whose base pressure
    oscillates at omega [rad/s], no flux through the top: 1 / cosh(h sqrt(i omega / D)) (modulus: the
    share of the swing that reaches the top; argument: its phase lag, negative)."""
    return 1.0 / np.cosh(h * np.sqrt(1j * omega / D))
