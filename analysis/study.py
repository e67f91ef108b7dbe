"""Per-run summary used by the frequency figures and docs/results.md: one dict of numbers per run file.

summarize(attrs, series, profiles) -> mode, t_fail [s and t0], max V/V*, phi0, phi_f, ratchet drift per
cycle (pre-failure), peak Delta h/h0 after the ramp, and time-averaged momentum-balance magnitudes (pre-failure).
"""
import numpy as np

from analysis import dilation, failure, momentum

__all__ = ["summarize"]


def summarize(attrs, s, prof):
    c = attrs["config"]
    t0, vstar, period, ramp = attrs["t0"], attrs["vstar"], attrs["period"], attrs["ramp_time"]
    v_th = c["failure.velocity_over_vstar"]
    window = c.get("failure.window_t0", 1000.0) * t0
    cyclic = c["forcing.kind"].startswith("cyclic")
    if cyclic:
        mode, t_fail = failure.classify_mode(s["t"], s["vx_top"], vstar, v_th, period, ramp, window)
    else:
        v_mean = failure.running_mean(s["t"], s["vx_top"], window)
        t_fail = failure.failure_onset(s["t"], v_mean, vstar, v_th, ramp)
        mode = "ramp"
    end = t_fail if t_fail is not None else s["t"][-1]
    out = dict(kind=c["forcing.kind"], frequency=c["forcing.frequency"], f_sim=attrs["f_sim"], mode=mode,
               t_fail=t_fail, t_fail_t0=(t_fail - ramp) / t0 if t_fail is not None else None,
               vmax=failure.max_velocity(s["t"], s["vx_top"], vstar, ramp), phi0=float(s["phi"][0]),
               phi_f=dilation.failure_porosity(s["t"], s["phi"], t_fail),
               dh_max=float(np.max(dilation.thickness_change(s["h"][s["t"] >= ramp]))),   # from the ramp's end
               drift=dilation.ratchet_drift(s["t"], s["phi"], period, ramp, end) if cyclic else float("nan"),
               seconds=float(attrs.get("wall_seconds", np.nan)), tau0=c["load.tau_over_sigma0"] == 0)
    if "sigma_yy" in prof and prof["t"].size > 2:
        terms = momentum.momentum_terms(prof, c["grains.E"], c["grains.d"], attrs["y_bottom"])
        mask = (prof["t"] > ramp) & (prof["t"] < end)
        out["momentum"] = momentum.mean_magnitudes(terms, mask if mask.any() else None)
    return out
