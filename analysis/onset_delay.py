"""The wet-dry delay over the draws (docs/results.md, "The wet-dry delay"): when, in its cycle, each failing
draw first slips, dry against wet. The paper (Sec. 3.2): "in all sliding modes, slip onset in the saturated
layers is delayed relative to the dry case", by dilatant hardening.

Each failing draw of the map (analysis/regimes.py map_rows; and, apart, the pairs at the paper's literal loads)
gives its onset phase: cycles from the nearest trough of the imposed sigma'_n to its onset
(analysis/failure.py onset_phase; the trough from physics/forcing.py trough_cycles). A wet draw's onset is also
counted from the troughs of its layer's own sigma'_n, sigma0 - P, by its mean pore pressure (P_mean) and under
its top wall (P_top): the base's trough delayed by the lag of that pressure behind the base at the forcing
frequency (analysis/cycles.py harmonic). What is left of the delay once a lag is taken off is what the layer
adds beyond the pressure's diffusion. Pure: rows and (attrs, series) in, numbers and markdown lines out.
"""
import cmath
import math

import numpy as np
from scipy import stats

from analysis.cycles import harmonic
from analysis.failure import onset_phase
from analysis.pressure_lag import MIN_SAMPLES_PER_PERIOD   # a record resolves the forcing frequency
from analysis.regimes import map_rows
from analysis.summary import failure_window
from physics.forcing import trough_cycles
from configs import params_of


FAILING = ("I", "II", "III")


LAYER = (("mean", "P_mean"), ("top", "P_top"))   # the wet layer's own sigma'_n: by its mean, under the top wall


FIELDS = ("loads", "protocol", "pair", "frequency", "packing", "replicate", "dt", "mode", "onset_cycles",
          "phase_base", "phase_peak", "window", "sigma_base", "lag_mean", "swing_mean", "phase_mean", "sigma_mean", "lag_top", "swing_top",
          "phase_top", "sigma_top", "vmax_rate", "record")


def draws(rs):
    """The failing draws whose onsets are compared: the map's (loads "sliding") and those at the paper's
    literal loads ("paper"), each started from rest under the stop rule."""
    literal = [r for r in rs if r["loads"] == "paper" and r["start"] == "rest" and r["stop_rule"]
               and not r["undersampled"] and not r["tau0"]]
    return [r for r in map_rows(rs) + literal if r["mode"] in FAILING and not r["tau0"]
            and r["onset_cycles"] is not None]


def layer_response(attrs, s, key, t):
    """(lag [cycles, > 0 when behind], swing over the base's, sigma'_n [sigma0] at run time t [s]) of the pore
    pressure series key (P_mean: the layer's mean; P_top: under the top wall) against the base pressure at the
    forcing frequency, over the record's whole cycles: sigma'_n = sigma0 - (its mean + its forcing-frequency
    oscillation), the burst's own pressure drop left out. nan where the record does not resolve a period."""
    args = (attrs["period"], attrs["ramp_time"], MIN_SAMPLES_PER_PERIOD)
    (mean, amp, _), (_, base, _) = harmonic(s["t"], s[key], *args), harmonic(s["t"], s["P_base"], *args)
    if np.isnan(mean) or np.isnan(base):
        return float("nan"), float("nan"), float("nan")
    ratio = amp / base
    sigma = 1.0 - (mean + (amp * np.exp(2j * np.pi * t / attrs["period"])).real) / params_of(attrs).load.sigma0
    return -cmath.phase(ratio) / (2 * math.pi), abs(ratio), float(sigma)


def phases(r, attrs, s):
    """Regime row r (analysis/regimes.py) with phase_base (onset from the imposed sigma'_n trough [cycles]) and,
    for a wet draw and each layer reference of LAYER, lag_<ref>, swing_<ref> and phase_<ref> (onset from the
    trough of sigma0 - P there [cycles]; nan for a dry draw); attrs and series s of its record."""
    c = params_of(attrs)
    trough = trough_cycles(c.forcing.kind, c.start.kind)
    s0, t_on = c.load.sigma0, attrs["ramp_time"] + r["onset_cycles"] * attrs["period"]
    out = dict(r, phase_base=onset_phase(r["onset_cycles"], trough),
               phase_peak=onset_phase(burst_peak(attrs, s, t_on), trough),
               window=failure_window(attrs) / attrs["period"],
               sigma_base=float(np.interp(t_on, s["t"], s["sigma_eff_target"])) / s0)
    for ref, key in LAYER:
        nan = float("nan")
        lag, swing, sigma = layer_response(attrs, s, key, t_on) if r["protocol"] == "wet" else (nan, nan, nan)
        out.update({"lag_" + ref: lag, "swing_" + ref: swing, "sigma_" + ref: sigma,
                    "phase_" + ref: onset_phase(r["onset_cycles"], trough + lag)})
    return out


def burst_peak(attrs, s, t_on):
    """Forcing-clock time [cycles] of the peak |V| in the failure window that ends at the onset t_on [s]: the
    burst that crossed the threshold (nan if no sample falls in it). The onset itself comes up to a window W after the slip begins
    (the trailing window of analysis/summary.py failure_window), later for a slower slip."""
    t, v = np.asarray(s["t"]), np.abs(np.asarray(s["vx_top"]))
    m = (t >= t_on - failure_window(attrs)) & (t <= t_on)
    if not m.any():                                  # a record sampled sparser than W (>= 5 kHz): not resolved
        return float("nan")
    return float((t[m][np.argmax(v[m])] - attrs["ramp_time"]) / attrs["period"])


def welch(a, b):
    """(mean(b) - mean(a), half-width of its Welch 95 % interval; nan if either side has < 2 draws)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b.mean() - a.mean()
    if len(a) < 2 or len(b) < 2:
        return d, float("nan")
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    if va + vb == 0:
        return d, 0.0
    dof = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    return d, float(stats.t.ppf(0.975, dof) * math.sqrt(va + vb))


def circular_mean(xs):
    """Circular mean [cycles, in [-0.5, 0.5)] of phases xs [cycles]."""
    return onset_phase(np.angle(np.mean(np.exp(2j * np.pi * np.asarray(xs, float)))) / (2 * np.pi), 0.0)


def about(xs, centre):
    """Phases xs [cycles] each moved by whole cycles to within half a cycle of centre: a cluster that
    straddles +-0.5 (the 1 kHz dry onsets, near the sigma'_n peak) is one cluster, not two."""
    return [centre + onset_phase(x, centre) for x in xs]


def mean_sd(x):
    """Mean (wrapped into [-0.5, 0.5)) and sd of phases already moved about one centre."""
    m = onset_phase(np.mean(x), 0.0)
    return "%.3f ± %.3f" % (m, np.std(x, ddof=1)) if len(x) > 1 else "%.3f" % m


def delay_cell(d, h):
    """A delay [periods] and its 95 % interval as a table cell."""
    return "%+.3f" % d + ("" if np.isnan(h) else " [%+.3f, %+.3f]" % (d - h, d + h))


def delay_left(dry_phases, wet, ref):
    """(the layer's lag and swing, the delay left once the wet onsets are counted from that trough) cells."""
    lag = [p["lag_" + ref] for p in wet]
    if np.isnan(lag).any():
        return "-", "-"
    left = [p["phase_" + ref] for p in wet]
    centre = circular_mean(dry_phases + left)
    return ("%.3f, %.2f" % (np.mean(lag), np.mean([p["swing_" + ref] for p in wet])),
            delay_cell(*welch(about(dry_phases, centre), about(left, centre))))


def table(ps):
    """Markdown rows: per loads, wet pair and frequency where both dry and wet draws failed."""
    out = ["| loads | pair | f [Hz] | dry: draws, onset from trough [T] | wet: draws, onset from the base's trough [T] "
           "| delay wet - dry [T] (95 %) | [ms] | layer's mean P: lag [T], swing / base's | delay left, from the "
           "mean's trough [T] (95 %) | P under the top wall: lag, swing | delay left, from the top's trough "
           "| median max rate / V*: dry, wet |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for loads, pair, f, dry, wet in groups(ps):
        a, b = [p["phase_base"] for p in dry], [p["phase_base"] for p in wet]
        centre = circular_mean(a + b)
        a, b = about(a, centre), about(b, centre)
        d, h = welch(a, b)
        cells = delay_left(a, wet, "mean") + delay_left(a, wet, "top")
        out.append("| %s | %s | %g | %d, %s | %d, %s | %s | %+.1f | %s | %s | %s | %s | %.2e, %.2e |" % (
            (loads, pair, f, len(a), mean_sd(a), len(b), mean_sd(b), delay_cell(d, h), 1e3 * d / f) + cells
            + (np.median([p["vmax_rate"] for p in dry]), np.median([p["vmax_rate"] for p in wet]))))
    return out


def peak_table(ps):
    """Markdown rows: the delay wet - dry timed by each draw's onset and by the peak |V| of the burst that
    crossed the threshold (burst_peak), per loads, wet pair and frequency where both sides have >= 2 draws;
    W/T: the failure window over the period (the onset's possible lag behind the burst)."""
    out = ["| loads | pair | f [Hz] | W/T | delay by the onsets [T] (95 %) | by the bursts' peaks [T] (95 %) |",
           "|---|---|---|---|---|---|"]
    for loads, pair, f, dry, wet in groups(ps):
        if len(dry) < 2 or len(wet) < 2:
            continue
        cells = []
        for key in ("phase_base", "phase_peak"):
            a, b = [p[key] for p in dry], [p[key] for p in wet]
            centre = circular_mean(a + b)
            cells.append(delay_cell(*welch(about(a, centre), about(b, centre))))
        out.append("| %s | %s | %g | %.2f | %s | %s |" % (loads, pair, f, dry[0]["window"], *cells))
    return out


def groups(ps):
    """(loads, wet pair, frequency, dry draws, wet draws) where both protocols have failing draws."""
    for loads in ("sliding", "paper"):
        for pair in ("i", "ii"):
            for f in sorted({p["frequency"] for p in ps}):
                dry = [p for p in ps if p["loads"] == loads and p["protocol"] == "dry" and p["frequency"] == f]
                wet = [p for p in ps if p["loads"] == loads and p["protocol"] == "wet" and p["pair"] == pair
                       and p["frequency"] == f]
                if dry and wet:
                    yield loads, pair, f, dry, wet
