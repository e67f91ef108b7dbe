"""Imposed loads as functions of run time t [s] (t = 0 when the run starts from its initial state).

Pure numpy, no YADE (configs.params imports the vocabulary). Every protocol is a target effective
normal stress sigma'_n(t) [Pa], split into what carries it:

- carrier "wall": the top wall is pushed with sigma_n = sigma'_n, no fluid (dry);
- carrier "base": sigma_n = sigma0 on the wall and P_base = sigma0 - sigma'_n at the base (wet).

Forcing kinds (``forcing.kind``) are declared once in :data:`KINDS` as (carrier, waveform); everything
else reads the derived flags :func:`is_periodic`, :func:`is_wet`, :func:`is_ramp`, :func:`is_hold`.
An unknown kind is refused by the config validation. Waveforms, tc = forcing clock [s], s0 = sigma0,
m = forcing.mean_over_sigma0, a = forcing.amplitude_over_sigma0:

- "sine"   (Protocol 1, Eq. 9):   sigma_n = s0 (m + a sin(w tc + phase))
- "cosine" (Protocol 2, Eq. 10):  P = s0 (m + a cos(w tc + phase))
- "square" (sigma_n):             sigma_n = s0 (m + a sgn(sin(w tc + phase)))
- "ramp":  sigma'_n falls at rate_sim from s0 to ramp_stop*s0, then stays (quasi-static thresholds)
- "hold":  the mean load of a cyclic protocol, held (the start from rest, engines/start.py)
- "steady": sigma'_n held at m (from s0 over the ramp), while the top wall is driven at an imposed velocity
- "none":  sigma'_n = s0

Shear (the third field of a kind): "stress" (the paper's protocols: the shear stress imposed on the top wall) or
"velocity" (the velocity-controlled kinds: the top wall moves in x at :func:`wall_velocity`, its x degree of
freedom blocked, while sigma_n stays imposed in y; its shear resistance is what is measured: docs/clocks.md).
The wall velocity is forcing.velocity_over_vstar V* from the run's start, and forcing.velocity_after_over_vstar
V* from forcing-clock time forcing.velocity_step_t0 t0 on (a velocity step; 0 = none); with
forcing.velocity_period_t0 > 0 it then alternates between the two every half period (a square wave of steps
up and down, whose responses are stacked: analysis/clocks.py).

Entry into the cycle (docs/choices.md, "start from rest"): with ``start.kind = "rest"`` a cyclic run
begins from the state held at rest at its mean load, with phase 0 for the sine (sigma_n at its mean,
rising) and pi/2 for the cosine (P at P0, falling): both enter at the mean effective stress, moving to
the safe side first, with no jump and no hold at the critical load, and dry and wet runs are aligned in
sigma'_n(tc). With ``start.kind = "ramp"`` (the first sweeps) a linear ramp of ``forcing.ramp_t0``
brings the load from the prepared state to the forcing's value at tc = 0 (phase 0: the cosine starts
at its peak pressure), and the forcing clock starts after it.
"""
from collections import namedtuple

import numpy as np

__all__ = ["Kind", "KINDS", "DRY_CYCLE", "WET_CYCLE", "DRY_RAMP", "WET_RAMP", "is_periodic", "is_wet", "is_ramp", "is_hold", "is_velocity", "wall_velocity", "observation_end", "criterion_window", "entry_phase", "waveform_entry_phase", "trough_cycles", "effective_stress",
           "top_normal_stress", "base_pressure", "force_table", "forcing_clock", "hold_kind"]

Kind = namedtuple("Kind", "carrier waveform shear", defaults=("stress",))
KINDS = {
    "none": Kind("wall", "none"),
    "cyclic_sigma": Kind("wall", "sine"),
    "square_sigma": Kind("wall", "square"),
    "cyclic_pressure": Kind("base", "cosine"),
    "ramp_sigma": Kind("wall", "ramp"),
    "ramp_pressure": Kind("base", "ramp"),
    "hold_sigma": Kind("wall", "hold"),
    "hold_pressure": Kind("base", "hold"),
    "velocity_sigma": Kind("wall", "steady", "velocity"),        # dry: sigma_n = m s0, wall driven at V
    "velocity_pressure": Kind("base", "steady", "velocity"),     # wet: P_base = m s0, sigma_n = s0, wall driven at V
}
# the protocols' kinds by name (the paper's Sec. 2.2): Protocol 1, dry cyclic sigma_n; Protocol 2, wet cyclic
# base pressure; the quasi-static dry threshold ramp; the wet threshold ramp and the constant-rate injection
DRY_CYCLE, WET_CYCLE, DRY_RAMP, WET_RAMP = "cyclic_sigma", "cyclic_pressure", "ramp_sigma", "ramp_pressure"
PERIODIC = ("sine", "cosine", "square")
JUMPS = ("square",)          # waveforms with discontinuities: the force table gets knots at the jumps


def is_periodic(kind):
    return KINDS[kind].waveform in PERIODIC


def is_wet(kind):
    return KINDS[kind].carrier == "base"


def is_ramp(kind):
    return KINDS[kind].waveform == "ramp"


def is_hold(kind):
    return KINDS[kind].waveform == "hold"


def is_velocity(kind):
    """True for the velocity-controlled kinds (the top wall driven in x, module docstring)."""
    return KINDS[kind].shear == "velocity"


def wall_velocity(p, t):
    """Imposed x velocity of the top wall [m/s] at run time t [s] (velocity kinds; 0 for the others)."""
    t = np.asarray(t, dtype=float)
    fc = p.forcing
    if not is_velocity(fc.kind):
        return np.zeros_like(t)
    v = np.full_like(t, fc.velocity_over_vstar * p.vstar)
    if fc.velocity_step_t0 > 0:
        since = forcing_clock(p, t) - fc.velocity_step_t0 * p.t0
        after = since >= 0
        if fc.velocity_period_t0 > 0:           # the steps' square wave: V2 in even half periods, V1 in odd
            after &= np.floor(since / (0.5 * fc.velocity_period_t0 * p.t0)) % 2 == 0
        v = np.where(after, fc.velocity_after_over_vstar * p.vstar, v)
    return v


def observation_end(t_first, t_start, period, cycles):
    """End [s] of a cyclic run observed ``cycles`` whole cycles past the cycle that holds its first slip at t_first
    [s] (cycles counted from t_start [s], period [s]): failure.observe_cycles' stop."""
    k = np.floor((t_first - t_start) / period + 1e-9)
    return t_start + (k + 1 + cycles) * period


def criterion_window(kind, window_t0, t0, period):
    """The failure criterion's averaging window W [s] (docs/analysis.md, "Slip rate"): window_t0 t0 (config
    failure.window_t0), at most one period of a cyclic kind (period [s]), so that the elastic back-and-forth
    of the wall at the forcing frequency, which carries no net slip, is not taken for sliding."""
    w = window_t0 * t0
    return min(w, period) if is_periodic(kind) else w


def hold_kind(kind):
    """The hold kind with the same carrier as kind (the start from rest of a cyclic protocol)."""
    return "hold_pressure" if is_wet(kind) else "hold_sigma"


def entry_phase(p):
    """Phase [rad] of the waveform at the forcing clock's zero (module docstring)."""
    return waveform_entry_phase(p.forcing.kind, p.start.kind)


def waveform_entry_phase(kind, start_kind):
    """entry_phase of a forcing kind entered by start_kind ("rest" or "ramp")."""
    return 0.5 * np.pi if start_kind == "rest" and KINDS[kind].waveform == "cosine" else 0.0


def trough_cycles(kind, start_kind):
    """Forcing-clock phase [cycles, in [0, 1)] of the periodic kinds' sigma'_n minimum: the sine's
    sigma_n at m - a, the cosine's P at m + a; the middle of the square's low half. 0.75 for every kind
    entered from rest (dry and wet are aligned in sigma'_n)."""
    wave = KINDS[kind].waveform
    if wave not in ("sine", "cosine", "square"):
        raise ValueError("forcing.kind %r has no cycle, so no trough" % kind)
    low = 0.0 if wave == "cosine" else 1.5 * np.pi        # the argument at which sigma'_n is lowest
    return float(((low - waveform_entry_phase(kind, start_kind)) / (2 * np.pi)) % 1.0)


def forcing_clock(p, t):
    """Time since the end of the ramp [s] (negative during the ramp)."""
    return np.asarray(t, dtype=float) - p.ramp_time


def _wall_level(p, x):
    """sigma'_n [Pa] when the wall carries x*sigma0."""
    return p.load.sigma0 * x


def _base_level(p, x):
    """sigma'_n [Pa] when the base carries a pressure x*sigma0."""
    return p.load.sigma0 * (1.0 - x)


def _forcing_value(p, tc):
    """Forcing-phase sigma'_n [Pa] at forcing clock tc >= 0."""
    fc, s0 = p.forcing, p.load.sigma0
    kind = KINDS[fc.kind]
    level = _base_level if kind.carrier == "base" else _wall_level
    arg = 2 * np.pi * p.f_sim * tc + entry_phase(p)
    m, a = fc.mean_over_sigma0, fc.amplitude_over_sigma0
    if kind.waveform == "sine":
        return level(p, m + a * np.sin(arg))
    if kind.waveform == "cosine":
        return level(p, m + a * np.cos(arg))
    if kind.waveform == "square":
        return level(p, m + a * np.where(np.sin(arg) >= 0, 1.0, -1.0))
    if kind.waveform in ("hold", "steady"):
        return level(p, m + 0 * tc)
    if kind.waveform == "ramp":
        return np.maximum(s0 - p.rate_sim * tc, fc.ramp_stop_over_sigma0 * s0)
    return np.full_like(tc, s0)


def effective_stress(p, t):
    """Target sigma'_n(t) [Pa] including the initial ramp."""
    t = np.asarray(t, dtype=float)
    tc = forcing_clock(p, t)
    target = _forcing_value(p, np.maximum(tc, 0.0))
    if p.ramp_time > 0:
        start = _forcing_value(p, np.zeros(1))[0]
        s0 = p.load.sigma0
        ramp = s0 + (start - s0) * np.clip(t / p.ramp_time, 0.0, 1.0)
        target = np.where(tc < 0, ramp, target)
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

    Periodic kinds: numerics.force_table_per_period points per period, plus a knot on each side of every
    jump of a discontinuous waveform; ramps and holds: their corner points."""
    end = p.ramp_time + p.duration
    knots = [0.0, p.ramp_time] if p.ramp_time > 0 else [0.0]
    wave = KINDS[p.forcing.kind].waveform
    extra = np.array([])
    if wave in PERIODIC:
        n = int(np.ceil(p.duration / p.period * p.numerics.force_table_per_period)) + 2
        tail = p.ramp_time + np.arange(n) * (p.period / p.numerics.force_table_per_period)
        if wave in JUMPS:           # sgn(sin) jumps where the phase crosses k pi: a knot just before each
            k0 = entry_phase(p) / np.pi
            jumps = p.ramp_time + (np.arange(np.ceil(k0), k0 + 2 * p.duration / p.period + 2) - k0) * 0.5 * p.period
            eps = 1e-9 * p.period
            extra = np.concatenate([jumps - eps, jumps + eps])
            tail = tail[np.min(np.abs(tail[:, None] - jumps[None, :]), axis=1) > 2 * eps]
    elif wave == "ramp":
        t_stop = (1.0 - p.forcing.ramp_stop_over_sigma0) * p.load.sigma0 / p.rate_sim
        tail = p.ramp_time + np.array([0.0, t_stop])
    else:
        tail = np.array([])
    # one knot past the last sample, so the engine never extrapolates
    t = np.unique(np.concatenate([knots, tail, extra, [end + p.sample_dt + p.dt]]))
    t = t[t >= 0]
    return t, top_normal_stress(p, t)
