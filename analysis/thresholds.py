"""Quasi-static thresholds of a ramp run (dashed lines of Fig. 1C/D), by both failure criteria.

From a threshold run's attributes and series (configs/dry_threshold.toml, wet_threshold.toml): the
effective normal stress sigma'_n/sigma0 at the *first slip* and at the onset of *continuous sliding*
(analysis.failure.slip_onsets, docs/analysis.md), the layer's friction tau/sigma'_n at each, phi0 and the
porosity at each onset. Pure numpy.
"""
import numpy as np

from analysis import failure
from configs import params_of

__all__ = ["ramp_thresholds", "thresholds_of", "arrested_slips", "spread"]


def ramp_thresholds(attrs, s):
    """dict(phi0, first, sliding, mu_first, mu_sliding, phi_first, phi_sliding) [sigma'/sigma0, -] of one
    ramp run; None entries where the criterion was never met."""
    c = params_of(attrs)
    t0, vstar = attrs["t0"], attrs["vstar"]
    first, sliding = failure.slip_onsets(s["t"], s["x_top"], vstar, c.failure.velocity_over_vstar,
                                         c.failure.window_t0 * t0, c.failure.sustain_t0 * t0,
                                         attrs["ramp_time"])
    s0 = c.load.sigma0
    tau = c.load.tau_over_sigma0
    out = dict(phi0=float(s["phi"][0]), h0_over_d=float(s["h"][0] / c.grains.d),
               arrested_slips=arrested_slips(s["t"], s["x_top"], vstar, c.failure.velocity_over_vstar,
                                             c.failure.window_t0 * t0, attrs["ramp_time"], sliding))
    for name, onset in (("first", first), ("sliding", sliding)):
        if onset is None:
            out.update({name: None, "mu_" + name: None, "phi_" + name: None})
            continue
        sig = float(np.interp(onset, s["t"], s["sigma_eff_target"])) / s0
        out[name] = sig
        out["mu_" + name] = tau / sig
        out["phi_" + name] = float(np.interp(onset, s["t"], s["phi"]))
    return out


def thresholds_of(attrs, s):
    """ramp_thresholds of a run file, or the ones a results record stores in its summary (computed on the
    full-resolution run: a decimated series can move a near-threshold onset)."""
    summary = attrs.get("summary")
    if isinstance(summary, dict) and "sliding" in summary:
        return summary
    return ramp_thresholds(attrs, s)


def arrested_slips(t, x, vstar, v_th, window, t_after, until):
    """Number of slides (analysis.failure.slides of the windowed net slip rate over window [s]) that
    arrest before ``until`` [s] (the onset of continuous sliding; None = the whole series)."""
    rate = failure.windowed_slip_rate(t, x, window)
    return sum(1 for _, end in failure.slides(t, rate, vstar, v_th, t_after)
               if end is not None and (until is None or end < until))


def spread(values):
    """(mean, sample std, n) of the finite values (std = nan for n < 2)."""
    v = np.array([x for x in values if x is not None and np.isfinite(x)], float)
    if v.size == 0:
        return float("nan"), float("nan"), 0
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else float("nan"), int(v.size)
