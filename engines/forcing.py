"""Imposed loads as functions of run time t [s] (t = 0 when the run starts from the prepared packing).

Pure numpy. Every protocol is written as a target effective normal stress sigma'_n(t) [Pa], then split
into what the top wall carries (sigma_n) and what the base of the fluid carries (P):

- dry kinds (cyclic_sigma, ramp_sigma, none): sigma_n = sigma'_n, no fluid;
- wet kinds (cyclic_pressure, ramp_pressure): sigma_n = sigma0, P_base = sigma0 - sigma'_n.

A linear ramp of ``forcing.ramp_t0`` brings the load from the prepared state (sigma_n = sigma0, P = 0)
to the forcing's value at the forcing clock's zero, so the cycle starts without a shock.

Protocol 1 (Eq. 9):  sigma_n = sigma_m + Delta sin(w tau),   tau = t - t_ramp.
Protocol 2 (Eq. 10): P = P0 + Delta P cos(w tau).
Ramps: sigma'_n decreases at rate_sim from sigma0 down to ramp_stop*sigma0 and then stays there.
"""
import numpy as np

__all__ = ["effective_stress", "top_normal_stress", "base_pressure", "force_table", "forcing_clock"]


def forcing_clock(p, t):
    """Time since the end of the ramp [s] (negative during the ramp)."""
    return np.asarray(t, dtype=float) - p.ramp_time


def _forcing_value(p, tau):
    """Forcing-phase sigma'_n [Pa] at forcing clock tau >= 0."""
    fc, s0 = p.forcing, p.load.sigma0
    w = 2 * np.pi * p.f_sim
    if fc.kind == "cyclic_sigma":
        return s0 * (fc.mean_over_sigma0 + fc.amplitude_over_sigma0 * np.sin(w * tau))
    if fc.kind == "cyclic_pressure":
        return s0 * (1.0 - fc.mean_over_sigma0 - fc.amplitude_over_sigma0 * np.cos(w * tau))
    if fc.kind in ("ramp_sigma", "ramp_pressure"):
        return np.maximum(s0 - p.rate_sim * tau, fc.ramp_stop_over_sigma0 * s0)
    return np.full_like(tau, s0)


def effective_stress(p, t):
    """Target sigma'_n(t) [Pa] including the initial ramp."""
    t = np.asarray(t, dtype=float)
    tau = forcing_clock(p, t)
    target = _forcing_value(p, np.maximum(tau, 0.0))
    if p.ramp_time > 0:
        start = _forcing_value(p, np.zeros(1))[0]
        s0 = p.load.sigma0
        ramp = s0 + (start - s0) * np.clip(t / p.ramp_time, 0.0, 1.0)
        target = np.where(tau < 0, ramp, target)
    return target


def top_normal_stress(p, t):
    """Normal stress the top wall is pushed with [Pa]."""
    if p.wet:
        return np.full_like(np.asarray(t, dtype=float), p.load.sigma0)
    return effective_stress(p, t)


def base_pressure(p, t):
    """Pore pressure imposed at the base [Pa] (zero for dry kinds)."""
    if not p.wet:
        return np.zeros_like(np.asarray(t, dtype=float))
    return p.load.sigma0 - effective_stress(p, t)


def force_table(p):
    """(times [s], sigma_n [Pa]) for YADE's InterpolatingDirectedForceEngine over the whole run.

    Cyclic kinds: numerics.force_table_per_period points per period; ramps: their corner points."""
    end = p.ramp_time + p.duration
    knots = [0.0, p.ramp_time] if p.ramp_time > 0 else [0.0]
    if p.forcing.kind.startswith("cyclic"):
        n = int(np.ceil(p.duration / p.period * p.numerics.force_table_per_period)) + 2
        tail = p.ramp_time + np.arange(n) * (p.period / p.numerics.force_table_per_period)
    elif p.forcing.kind.startswith("ramp"):
        t_stop = (1.0 - p.forcing.ramp_stop_over_sigma0) * p.load.sigma0 / p.rate_sim
        tail = p.ramp_time + np.array([0.0, t_stop])
    else:
        tail = np.array([])
    # one knot past the last sample, so the engine never extrapolates
    t = np.unique(np.concatenate([knots, tail, [end + p.sample_dt + p.dt]]))
    return t, top_normal_stress(p, t)
