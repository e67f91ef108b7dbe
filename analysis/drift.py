"""The tau = 0 controls' drift (docs/results.md, "The tau = 0 controls that count as failing"): the top wall's net
drift and its windowed net slip rate over windows of 1 to 100 forcing periods, and block means of a run. With
no shear stress imposed a tau = 0 layer has no reason to slip either way; the windows tell a one-window event
(above v_th at W = T only) from a drift that lasts (above at W >> T). Pure: (attrs, series) in, numbers out."""
import numpy as np

from analysis import failure


WINDOWS_T = (1, 3, 10, 30, 100)   # windows [forcing periods] the table reads the net slip rate over


BLOCK_CYCLES = 6                  # periods per row of the failing runs' block table (at least; <= MAX_BLOCKS rows)


MAX_BLOCKS = 30


def drift_row(attrs, s, windows=WINDOWS_T):
    """(net drift over the forcing [d], samples per period, [max |windowed rate|/V* at W = k T for k in
    windows, None where W is longer than the forcing], [cycle of that max]): attrs and s of a cyclic run."""
    t, x = np.asarray(s["t"], float), np.asarray(s["x_top"], float)
    period, vstar, ramp = attrs["period"], attrs["vstar"], attrs["ramp_time"]
    d = vstar * attrs["t0"]                                   # V* = d / t0 (Table 1)
    after = t >= ramp
    drift = (x[after][-1] - x[after][0]) / d
    per_period = period / float(np.median(np.diff(t)))
    peaks, at = [], []
    for k in windows:
        if k * period > t[-1] - ramp:
            peaks.append(None)
            at.append(None)
            continue
        r = np.nan_to_num(np.abs(failure.windowed_slip_rate(t, x, k * period)) / vstar) * after
        i = int(np.argmax(r))
        peaks.append(float(r[i]))
        at.append((t[i] - ramp) / period)
    return drift, per_period, peaks, at


def blocks(attrs, s, cycles=BLOCK_CYCLES):
    """[(first cycle, drift [d], mean porosity, mean contacts, mean kinetic energy [J])] per block of
    ``cycles`` forcing periods after the ramp: does the layer compact, and its contact network change,
    while it slips?"""
    t, x = np.asarray(s["t"], float), np.asarray(s["x_top"], float)
    period, ramp, d = attrs["period"], attrs["ramp_time"], attrs["vstar"] * attrs["t0"]
    out = []
    for c0 in np.arange(0.0, (t[-1] - ramp) / period, cycles):
        m = (t >= ramp + c0 * period) & (t < ramp + (c0 + cycles) * period)
        if m.sum() > 1:
            out.append((c0, (x[m][-1] - x[m][0]) / d, float(np.mean(s["phi"][m])), float(np.mean(s["n_contacts"][m])),
                        float(np.mean(s["e_kin"][m]))))
    return out
