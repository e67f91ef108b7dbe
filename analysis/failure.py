"""Failure onset and failure modes from the top-wall slip velocity (paper Sec. 3.1, Figs. 2-4).

Inputs are plain arrays: time t [s], slip velocity V [m/s] (top-wall vx), V* [m/s], forcing period T [s]
and the forcing clock's zero t_ramp [s]. Criteria (docs/analysis.md), with v_th the failure threshold
(config ``failure.velocity_over_vstar``, 1e-4). V is first averaged over a window W (``running_mean``:
the wall's net slip over W divided by W, W = min(T, ``failure.window_t0`` t0)), so that the elastic
back-and-forth of the wall at the forcing frequency, which carries no net slip, is not taken for sliding:

- failure onset t_fail: first time after the ramp with |<V>_W|/V* > v_th;
- per forcing cycle after t_fail: the cycle's maximum and minimum of |V|/V*;
- Mode I  (failure and arrest): in most post-failure cycles |V| falls back below v_th (arrest) and rises
  above it again (slip in every cycle, locked to the forcing);
- Mode II (cyclic sliding without arrest): |V| stays above v_th but is modulated by the cycle,
  per-cycle (max - min)/max > ``MODULATION``;
- Mode III (continuous sliding not locked to the cycle): above v_th, modulation below ``MODULATION``;
- non-failure (cyclic creep): |V|/V* never exceeds v_th.
"""
import numpy as np

__all__ = ["running_mean", "failure_onset", "cycle_extrema", "classify_mode", "max_velocity", "slip_lag", "wet_dry_delay", "MODES", "MODULATION",
           "ARREST_FRACTION"]

MODES = ("non-failure", "I", "II", "III")
MODULATION = 0.5        # per-cycle relative modulation separating Mode II (locked) from Mode III
ARREST_FRACTION = 0.5   # share of post-failure cycles that must arrest for Mode I


def running_mean(t, v, window):
    """Mean of v over the trailing window [s] at each sample (net displacement / window); v itself where
    less than a window has elapsed or window <= 0."""
    t, v = np.asarray(t, float), np.asarray(v, float)
    if window <= 0:
        return v
    x = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])   # displacement
    back = np.interp(t - window, t, x)
    out = (x - back) / window
    return np.where(t - t[0] >= window, out, v)


def failure_onset(t, v, vstar, v_th, t_ramp=0.0):
    """First time [s] after t_ramp with |V|/V* > v_th, or None (pass V already averaged if wanted)."""
    t, v = np.asarray(t), np.abs(np.asarray(v)) / vstar
    idx = np.nonzero((t > t_ramp) & (v > v_th))[0]
    return float(t[idx[0]]) if idx.size else None


def cycle_extrema(t, v, vstar, period, t_start):
    """(max, min) of |V|/V* in each complete forcing cycle starting at t_start: two arrays."""
    t, v = np.asarray(t), np.abs(np.asarray(v)) / vstar
    n = int(np.floor((t[-1] - t_start) / period + 1e-9))
    mx, mn = [], []
    for k in range(n):
        m = (t >= t_start + k * period) & (t < t_start + (k + 1) * period)
        if np.count_nonzero(m) >= 2:
            mx.append(v[m].max())
            mn.append(v[m].min())
    return np.array(mx), np.array(mn)


def classify_mode(t, v, vstar, v_th, period, t_ramp=0.0, window=0.0):
    """(mode, t_fail) with mode one of MODES; cycles counted on the forcing clock from t_ramp; V averaged
    over min(period, window) first (window = 0: no averaging)."""
    v = running_mean(t, v, min(period, window)) if window > 0 else np.asarray(v)
    t_fail = failure_onset(t, v, vstar, v_th, t_ramp)
    if t_fail is None:
        return "non-failure", None
    first = t_ramp + np.ceil((t_fail - t_ramp) / period) * period     # first whole cycle after onset
    mx, mn = cycle_extrema(t, v, vstar, period, first)
    if mx.size == 0:                     # failed in the last cycle: too short to tell the mode
        mx, mn = cycle_extrema(t, v, vstar, period, first - period)
    if mx.size == 0:
        return "III", t_fail
    arrest = np.mean(mn < v_th)
    if arrest >= ARREST_FRACTION:
        return "I", t_fail
    modulation = np.median((mx - mn) / mx)
    return ("II" if modulation > MODULATION else "III"), t_fail


def max_velocity(t, v, vstar, t_ramp=0.0):
    """max |V|/V* after the ramp (Fig. 4)."""
    t = np.asarray(t)
    return float(np.max(np.abs(np.asarray(v)[t > t_ramp])) / vstar)


def slip_lag(t, v, sigma_eff, period, t_start):
    """Mean over cycles of (time of peak |V|) - (time of minimum sigma'_n) [s]: how long after the
    weakest point of each cycle the layer slips fastest."""
    t, v, s = np.asarray(t), np.abs(np.asarray(v)), np.asarray(sigma_eff)
    n = int(np.floor((t[-1] - t_start) / period + 1e-9))
    lags = []
    for k in range(n):
        m = (t >= t_start + k * period) & (t < t_start + (k + 1) * period)
        if np.count_nonzero(m) >= 3:
            lags.append(t[m][np.argmax(v[m])] - t[m][np.argmin(s[m])])
    return float(np.mean(lags)) if lags else float("nan")


def wet_dry_delay(dry, wet, period):
    """Fig. 2 delay [s]: slip lag of the wet run minus that of the dry run, each measured against its own
    effective-stress minimum (dry forcing is sin, wet cos, so clock times are not comparable).
    dry, wet: (t, V, sigma'_n, t_start) tuples."""
    return slip_lag(*wet[:3], period, wet[3]) - slip_lag(*dry[:3], period, dry[3])
