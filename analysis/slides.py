"""Each slide of a failing cyclic run (docs/results.md, "Mode II"): where in the cycle it starts and arrests, in
effective normal stress. A slide is a run of the windowed net slip rate above v_th (analysis/failure.py
``slides``). Pure."""
import numpy as np

from analysis import failure
from analysis.summary import slip_rate
from configs import params_of


def slide_rows(attrs, s):
    """[(start [cycles], sigma'_n at start, at arrest or None, duration [T] or None, max rate [V*])] [σ0]."""
    c = params_of(attrs)
    sigma0, vstar, period, ramp = c.load.sigma0, attrs["vstar"], attrs["period"], attrs["ramp_time"]
    rate = slip_rate(attrs, s)
    sig = np.asarray(s["sigma_eff_target"]) / sigma0
    t = np.asarray(s["t"])
    rows = []
    for start, end in failure.slides(t, rate, vstar, c.failure.velocity_over_vstar, ramp):
        m = (t >= start) & (t <= (end if end is not None else t[-1]))
        rows.append(((start - ramp) / period, float(np.interp(start, t, sig)),
                     None if end is None else float(np.interp(end, t, sig)),
                     None if end is None else (end - start) / period, float(np.max(np.abs(rate[m])) / vstar)))
    return rows
