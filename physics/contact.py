"""Grain scales and the linear spring-dashpot contact (paper Table 1; docs/contact_law.md). SI units."""
import math

__all__ = ["sphere_mass", "t0", "kn", "t_crit", "restitution_damping_ratio", "tension_free_rebound",
           "zeta_for_tension_free_rebound", "cn", "MAX_DT_OVER_TCRIT"]

# dense 2D packings: ~4 contacts per grain raise the effective stiffness above one contact's, so the
# stable step is below t_crit (docs/contact_law.md)
MAX_DT_OVER_TCRIT = 0.5


def sphere_mass(rho_s, d):
    """Mass [kg] of a sphere of diameter d [m] (YADE's and the authors' 3D mass)."""
    return math.pi * rho_s * d ** 3 / 6.0


def t0(d, rho_s, E):
    """Characteristic time d sqrt(pi rho_s / 6E) [s] (Table 1): 3.72e-6 s for Table 1's grains (the table prints
    3.63e-6: docs/choices.md)."""
    return d * math.sqrt(math.pi * rho_s / (6.0 * E))


def kn(E, d):
    """Contact normal stiffness [N/m]: E d, so that t0 = sqrt(m/kn) for the mean sphere mass."""
    return E * d


def t_crit(rho_s, d_min, k):
    """Critical step [s] of one contact of stiffness k between two smallest grains: 2 sqrt((m_min/2)/k)."""
    return 2.0 * math.sqrt(0.5 * sphere_mass(rho_s, d_min) / k)


def restitution_damping_ratio(e):
    """Damping ratio zeta of a linear dashpot that may pull whose restitution is e: -ln e / sqrt(pi^2 + ln^2 e)."""
    if e >= 1.0:
        return 0.0
    le = math.log(e)
    return -le / math.sqrt(math.pi ** 2 + le ** 2)


def tension_free_rebound(zeta):
    """Restitution of a linear spring-dashpot whose contact ends when its force k x + c x' reaches zero
    (YADE's ViscEl law, no tension): -x'(t_s)/x'(0) with omega_d t_s = pi - atan(2 z sqrt(1-z^2)/(1-2z^2))."""
    wd = math.sqrt(1.0 - zeta * zeta)
    ts = (math.pi - math.atan2(2.0 * zeta * wd, 1.0 - 2.0 * zeta * zeta)) / wd      # in 1/omega_0
    return -math.exp(-zeta * ts) * (math.cos(wd * ts) - zeta / wd * math.sin(wd * ts))


def zeta_for_tension_free_rebound(e):
    """Damping ratio whose tension-free rebound (:func:`tension_free_rebound`) is e, by bisection."""
    if e >= 1.0:
        return 0.0
    lo, hi = 0.0, 0.7
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if tension_free_rebound(mid) > e else (lo, mid)
    return 0.5 * (lo + hi)


def cn(zeta, k, m):
    """Normal viscous coefficient [N s/m] of a pair of grains of mass m: 2 zeta sqrt(k m*), m* = m/2."""
    return 2.0 * zeta * math.sqrt(k * 0.5 * m)
