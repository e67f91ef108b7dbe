"""A packing's quasi-static slip ladder, and what it predicts for a slow cycle (docs/results.md, "Which
packings fail at 1-10 Hz: the slip ladder").

A threshold ramp (sigma'_n falling slowly at fixed tau, configs/dry_threshold.toml, wet_threshold.toml)
slips in episodes before it slides on: each episode is a run of samples whose windowed net slip rate
(analysis.failure.windowed_slip_rate, over failure.window_t0) exceeds failure.velocity_over_vstar V*,
the failure criterion itself. The ladder lists them with the sigma'_n/sigma0 at which the criterion
first and last held (the trailing window puts that up to rate x W, 0.007 sigma0 at rate 2, below where
the slip began).

A cyclic run starting from rest (engines/start.py) is held at its mean sigma'_n, so every rung above
the mean has been passed in the start; the cycle then lowers sigma'_n to its trough. Quasi-statically it
fails iff a rung starts inside [trough, mean): a slip the start did not use up.

Two measures of sigma'_n (``measure``): "base", the imposed one (the wall's stress less the base
pressure); "layer", the wall's stress less the layer's mean pore pressure (the series P_mean), which
lags the base in a wet ramp (docs/results.md, "The pressure lag is the skeleton's storage") and in a
fast cycle. Dry, the two are one. Pure numpy.
"""
import numpy as np

from analysis import failure
from physics.forcing import KINDS
from configs import params_of

__all__ = ["MEASURES", "effective_stress", "ladder", "net_slip", "cycle_window", "window", "rungs_in_window", "rung_text",
           "rungs_text", "ladder_lines"]

MEASURES = ("base", "layer")


def effective_stress(attrs, s, measure="base"):
    """sigma'_n/sigma0 at the samples of a run (its attrs and series): the imposed target ("base"), or
    the wall's stress less the layer's mean pore pressure ("layer"; the imposed one where the run has
    no fluid)."""
    if measure not in MEASURES:
        raise ValueError("measure: %r is not one of %s" % (measure, ", ".join(MEASURES)))
    s0 = params_of(attrs).load.sigma0
    if measure == "layer" and "P_mean" in s:
        return (np.asarray(s["sigma_n"], float) - np.asarray(s["P_mean"], float)) / s0
    return np.asarray(s["sigma_eff_target"], float) / s0


def ladder(attrs, s, measure="base", t_after=None):
    """The slip episodes of a ramp run (its attrs and series, run file or record; analysis.failure.slides
    of its windowed net slip rate): a list of dicts sigma_start, sigma_end [sigma'_n/sigma0 by ``measure``
    where the criterion began to hold and where it stopped, or at the series' end], slip [grain diameters,
    net, from one window W before the criterion first held to its end: the window whose slip made it
    hold, so a slip shorter than a sample interval is counted whole whatever the sampling; it includes
    the creep in that window before the slip, under the criterion's rate], max_rate [V*]."""
    c = params_of(attrs)
    t, x = np.asarray(s["t"], float), np.asarray(s["x_top"], float)
    w = c.failure.window_t0 * attrs["t0"]
    rate = failure.windowed_slip_rate(t, x, w)
    sig = effective_stress(attrs, s, measure)
    out = []
    after = attrs["ramp_time"] if t_after is None else t_after
    for start, end in failure.slides(t, rate, attrs["vstar"], c.failure.velocity_over_vstar, after):
        i0 = int(np.searchsorted(t, start))
        i1 = t.size - 1 if end is None else int(np.searchsorted(t, end))
        slip = x[i1] - np.interp(max(start - w, t[0]), t, x)
        out.append(dict(sigma_start=float(sig[i0]), sigma_end=float(sig[i1]), slip=float(slip / c.grains.d),
                        max_rate=float(np.nanmax(np.abs(rate[i0:i1 + 1]))) / attrs["vstar"], arrested=end is not None))
    return out


def net_slip(attrs, s):
    """Net slip of the top wall over a run [grain diameters] (a start's: what its ramp and hold used up)."""
    x = np.asarray(s["x_top"], float)
    return float((x[-1] - x[0]) / params_of(attrs).grains.d)


def cycle_window(config):
    """(trough, mean) imposed sigma'_n/sigma0 of a cyclic run's forcing (physics/forcing.py: a wall
    carrier imposes m +- a; a base carrier imposes the pressure m +- a, so sigma'_n = 1 - m -+ a)."""
    m, a = config.forcing.mean_over_sigma0, config.forcing.amplitude_over_sigma0
    if KINDS[config.forcing.kind].carrier == "base":
        m = 1.0 - m
    return m - a, m


def window(attrs, s, measure="base"):
    """(trough, mean) sigma'_n/sigma0 of a cyclic run from rest: the forcing's ("base"), or the layer's
    ("layer": its lowest over the run, and its value at the first sample, the held start)."""
    if measure == "base" or "P_mean" not in s:
        return cycle_window(params_of(attrs))
    sig = effective_stress(attrs, s, measure)
    return float(np.min(sig)), float(sig[0])


def rungs_in_window(rungs, trough, mean):
    """The rungs of a ladder whose slip begins at trough <= sigma' < mean: reached by the cycle, not by
    the start's hold at the mean."""
    return [r for r in rungs if trough <= r["sigma_start"] < mean]


def rung_text(r):
    """A rung as text: sigma'_n/sigma0 at its slide's start and end, its net slip [d] and max rate [V*]."""
    return "%.3f-%.3f (%.2f d, %.1e V*)" % (r["sigma_start"], r["sigma_end"], r["slip"], r["max_rate"])


def rungs_text(rungs):
    return "; ".join(rung_text(r) for r in rungs) or "none"


def ladder_lines(name, a, s):
    """Lines of a ramp's ladder (attrs a, series s; a run in progress too): its status, the t [s] and
    sigma'_n/sigma0 (imposed) it has reached, then its rungs by each measure of MEASURES."""
    sig = effective_stress(a, s)
    return ["%s: %s, t = %.4g s, sigma'_n/sigma0 = %.3f" % (name, a.get("status"), s["t"][-1], sig[-1])] + [
        "- by the %s: %s" % (m, rungs_text(ladder(a, s, m))) for m in MEASURES]
