"""The pore fluid's diffusivity and the stability bounds of its coupling to the grains (paper Eqs. 6-8;
docs/stability.md). SI units."""
import math

import numpy as np

__all__ = ["PHI_REF", "CN_MAX_DIFFUSION_NUMBER", "diffusivity", "explicit_step_limit", "checkerboard_stiffness", "UNDRAINED_MARGIN", "PHI_DENSEST",
           "single_grain_coupling_time", "max_coupling_time", "darcy_time",
           "ramp_lag", "skeleton_storage", "column_response"]

from physics.paper import PHI0 as PHI_REF     # Table 1's initial porosity: the bounds below are estimated at it
PHI_DENSEST = 1.0 - math.pi / (2.0 * math.sqrt(3.0))   # 0.0931: the densest packing of disks (hexagonal); a node
#   below it is over-filled by the wall grains' spreading, not by grains (configs/base.toml fluid.phi_clip_min)
UNDRAINED_MARGIN = 2.0   # the undrained coupling limit's margin on its energy balance (max_coupling_time)
CN_MAX_DIFFUSION_NUMBER = 2.0   # D dt_f / dx^2 above which CN coupled to the grains blew up (docs/stability.md)


def diffusivity(k, beta, eta, phi=PHI_REF):
    """Pressure diffusivity D = k / (beta phi eta) [m2/s] of Eq. 6 (~54 m2/s for Table 1); inf at beta = 0."""
    return k / (beta * phi * eta) if beta > 0 else math.inf


def explicit_step_limit(dx, D):
    """Largest stable fluid step [s] of the explicit 2D scheme on a grid of spacing dx: dx^2 / (4 D)."""
    return dx ** 2 / (4.0 * D)


def checkerboard_stiffness(dx, dy, rho_s, beta, phi):
    """omega^2 [1/s^2] of the grid's stiffest undrained mode, the odd-even (checkerboard) pattern of nodal
    porosity: a grain displacement delta changes its nodes' porosity through the bilinear weights' gradient,
    the pressure by that over beta phi (1 - phi) (Eq. 6 undrained) and pushes the grain back with the drag
    -V grad(P/(1 - phi)); summed over the grains of a node, the mass-weighted stiffness of the pattern
    (-1)^(i+j) is (4/3)(1/dx^2 + 1/dy^2)/(rho_s beta phi (1 - phi)) (the 4/3: the interpolant's gradient
    squared, averaged over a cell), independent of the grain size: the undrained pressure wave of speed
    1/sqrt(rho_s beta phi (1 - phi)) at the grid's shortest wavelength. inf at beta = 0."""
    if beta == 0:
        return math.inf
    return (4.0 / 3.0) * (1.0 / dx ** 2 + 1.0 / dy ** 2) / (rho_s * beta * phi * (1.0 - phi))


def single_grain_coupling_time(d, dx, beta, m, phi):
    """The single-grain limit [s] of the coupling interval (max_coupling_time).

    The pore fluid holds each grain with an undrained spring: moving a grain of area A = pi d^2/4 by delta
    across a grid cell of size dx changes the cell's porosity by A delta/dx^2, the pressure by that over
    beta phi (1 - phi) (Eq. 6), and the drag (Eq. 8, V = A D, D = pi d / 4 for a row of mean grains) by
    V/(1 - phi) dP/dx, so k_f = D A^2 / ((1 - phi)^2 beta phi dx^4). Held constant over the interval T
    (explicit staggering), such a spring is stable for omega T <= 2, omega = sqrt(k_f/m). Returns 0 at
    beta = 0, which has no finite spring (only coupling every step is allowed)."""
    if beta == 0:
        return 0.0
    area = math.pi * d ** 2 / 4
    thickness = math.pi * d / 4
    k_f = thickness * area ** 2 / ((1 - phi) ** 2 * beta * phi * dx ** 4)
    return 2.0 / math.sqrt(k_f / m)


def max_coupling_time(d, m, dx, dy, rho_s, beta, eta, k, phi, damping_rate):
    """Longest stable interval [s] between fluid updates of the staggered grain-fluid coupling
    (docs/stability.md "The coupling-interval limit", checked there against the measured stable and unstable
    intervals of results/stability/coupling_scan.json): the smaller of single_grain_coupling_time (d, m:
    mean grain diameter [m] and mass [kg]; what the stiff fluids, beta <= 1e-11 and 0, follow) and the sum of
    the grid's two limits (what the default beta follows at k = 1e-16 ... 1e-11 m2):

    - undrained: the fluid force, held over the interval T while the grains move, feeds the checkerboard
      mode (checkerboard_stiffness, omega^2) energy at the amplitude rate omega^2 T / 4; the contact
      dashpots take it out at damping_rate / 2 (cn/m of a mean pair [1/s]). The balance, 2 damping_rate /
      omega^2, lies on the measured edge (uniform walls, k = 1e-16: stable at 1.97 t0, unstable at 2.43 t0
      against 2.45 t0): the dashpots damp only the normal relative motion of the mode's contacts, so the
      bound takes UNDRAINED_MARGIN of it, T_u = 2 damping_rate / (UNDRAINED_MARGIN omega^2) (0 at beta = 0);
    - drained: where the fluid drains within the interval the held force is Darcy's drag on the grains
      relative to the fluid, a damper of rate eta / (rho_s k (1 - phi)); held explicitly it must not
      overshoot (reverse the velocity it damps) within one interval: T_d = rho_s k (1 - phi) / eta.

    phi, k: the porosity and Carman-Kozeny permeability (Eq. 7) of the grid's stiffest node, its porosity
    floor (fluid.phi_clip_min: the wall rows of the default walls sit there), not the mean."""
    t_u = 0.0 if beta == 0 else 2.0 * damping_rate / (UNDRAINED_MARGIN * checkerboard_stiffness(dx, dy, rho_s, beta, phi))
    t_d = darcy_time(rho_s, k, phi, eta)
    return min(single_grain_coupling_time(d, dx, beta, m, phi), t_u + t_d)


def darcy_time(rho_s, k, phi, eta):
    """Time [s] Darcy's drag (Eqs. 6-8 drained: the force on a grain moving through the fluid, V eta/(k (1 - phi))
    per unit velocity) takes to bring a grain to the fluid's velocity, rho_s k (1 - phi) / eta; the drained
    limit of max_coupling_time."""
    return rho_s * k * (1.0 - phi) / eta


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
