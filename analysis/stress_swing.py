"""How far a cyclic run's forcing swings sigma'_yy inside the layer, and the damped column it fits (docs/results.md,
"Mode III: the layer's quarter-wave resonance" and "What damps the wave"): the swing per slab over the
imposed amplitude, the forcing-frequency wave (analysis/momentum.py stress_wave) and the column of phase
speed c and quality factor Q (column_fit), beside the Q the contact dashpot alone would give. Pure."""
import numpy as np

from analysis.momentum import PRE_FAILURE_CYCLES, column_fit, column_over_window, stress_swing, stress_wave
from configs.params import params_of


FMIN = 100.0       # Hz: up to 200 Hz the swing is the imposed one (docs/results.md, "Mode III"): below, quasi-static


WAVE_FMIN = 1000.0  # Hz: from here the lag across the layer is > 1 rad (1.5-2 at 1 kHz, same table): its slope
#                     gives the wave speed; below it the phase is flat to 0.1 rad


STEADY_SKIP_CYCLES = 2.0  # the steady window starts this many periods after the forcing does: a column with Q ~ 10
#                           is still building up its resonance over the first ~Q/pi cycles, and a fit over the
#                           first 1-3 cycles (the pre-failure window of a run that fails in its second cycle) reads
#                           that transient as a low Q (docs/results.md, "What damps the wave")


LONG_CYCLES = 1000    # windows=1: runs this long (the run-through 10 kHz row: 3718 cycles) have windows to compare


WINDOW_EDGES = (0, 10, 50, 200, 500, 1000, 2000, 3000)   # cycles; the run's end closes the last window


def window(attrs, prof):
    """(start, end) [s] of the PRE_FAILURE_CYCLES periods before the onset, or before the end (no failure)."""
    t_fail = attrs.get("t_fail")
    t_end = float(t_fail) if t_fail is not None and np.isfinite(t_fail) else float(prof["t"][-1])
    return t_end - PRE_FAILURE_CYCLES * attrs["period"], t_end


def steady_window(attrs, prof):
    """(start, end) [s] from STEADY_SKIP_CYCLES periods after the forcing starts (attrs ramp_time) to the
    record's last profile, or None when the record ends before that start."""
    t0, t1 = attrs["ramp_time"] + STEADY_SKIP_CYCLES * attrs["period"], float(prof["t"][-1])
    return (t0, t1) if t1 > t0 else None


def swing_profile(attrs, prof):
    """(y/h from the bottom, swing / imposed amplitude, profiles in the window) per slab, over window()."""
    c = params_of(attrs)
    t0, t1 = window(attrs, prof)
    swing = stress_swing(prof["t"], prof["sigma_yy"], t0, t1)
    imposed = c.forcing.amplitude_over_sigma0 * c.load.sigma0
    y = np.asarray(prof["y_centre"][-1], float)
    y_rel = (y - y[0]) / (y[-1] - y[0])
    return y_rel, swing / imposed, int(np.count_nonzero((prof["t"] >= t0) & (prof["t"] <= t1)))


def wave_fit(attrs, prof):
    """stress_wave over window(): (amplitude per slab, phase per slab [rad], wave speed [m/s])."""
    return stress_wave(prof["t"], prof["sigma_yy"], prof["y_centre"][-1], attrs["period"], *window(attrs, prof))


def damped_column(attrs, prof, amp, phase):
    """(c [m/s], Q, rms misfit) of the damped column fitted to the profile, and the dashpot's Q = kn/(omega cn)."""
    w = 2.0 * np.pi / attrs["period"]
    s = np.asarray(prof["y_centre"][-1], float) - attrs["y_bottom"]      # above the fixed wall's centre line
    p = params_of(attrs)
    return column_fit(s, amp, phase, attrs["h0"], w) + (p.kn / (w * p.cn),)


def steady_column(attrs, prof):
    """The damped column (analysis/momentum.py column_over_window: c [m/s], Q, bottom/top ratio, profiles) of a
    dry cyclic run's sigma'_yy over its steady window, with the quarter-wave frequency f_res = c / 4 h0 [Hz] and
    the wave's phase lag across the layer, omega h0 / c [rad] (resolved from ~1 rad: WAVE_FMIN); None when the record ends before the window or the wave is not resolved."""
    win = steady_window(attrs, prof)
    if win is None or "sigma_yy" not in prof:
        return None
    fit = column_over_window(attrs, prof, *win)
    if not np.isfinite(fit["c"]):
        return None
    return dict(fit, f_res=fit["c"] / (4.0 * attrs["h0"]), lag=2.0 * np.pi * attrs["h0"] / (fit["c"] * attrs["period"]))
