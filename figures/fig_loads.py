"""Where the loads sit (docs/results.md, "1 Hz at the paper's loads, and 10 kHz"): the 1 Hz runs of packing 1 under
this study's rule (trough 0.02 sigma0 above the packing's continuous-sliding threshold) and at the
paper's literal loads (configs/sweeps/<preset>_literal.table), against cycles: (A) sigma'_n / sigma0 with
the packing's quasi-static thresholds (first slip, continuous sliding; from its threshold ramp), (B) the
net slip rate / V* with the failure threshold, (C) porosity. One column per protocol that has both runs.

Usage: /usr/bin/python3 figures/fig_loads.py [preset=paper]
"""
import numpy as np

from common import plt, save, script, units_note  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing, WET_PAIRS, index, load, summarize  # noqa: E402
from analysis.summary import slip_rate
from analysis.thresholds import thresholds_of
from physics.forcing import DRY_CYCLE, DRY_RAMP, WET_CYCLE, WET_RAMP
from configs import params_of

FREQUENCY = 1.0      # Hz: the paper's Mode I frequency (its Fig. 3A)
PROTOCOLS = (("dry", DRY_CYCLE, DRY_RAMP), ("wet (i)", WET_CYCLE, WET_RAMP))


def _runs(preset, kind):
    """{"study": path, "paper literal": path} of the packing-1 1 Hz runs of ``kind`` that exist."""
    out = {}
    for d in index(preset, replicates=True):
        path, c = d.path, d.p
        if c.forcing.kind != kind or c.layer.seed != 1 or c.start.replicate != 0 \
                or c.load.tau_over_sigma0 == 0 or abs(c.forcing.frequency - FREQUENCY) > 1e-9 \
                or (kind == WET_CYCLE and abs(c.forcing.amplitude_over_sigma0 - WET_PAIRS["i"]) > 1e-9):
            continue
        tables = d.tables
        if any(t.endswith("_literal.table") for t in tables):
            out["paper literal"] = path
        elif any(t.endswith(("_dry.table", "_wet_i.table")) for t in tables):
            out["study"] = path
    return out


def _thresholds(preset, ramp_kind, prep):
    """(first slip, continuous sliding) sigma'/sigma0 of packing 1's threshold ramp on preparation ``prep``,
    or (None, None)."""
    for d in index(preset):
        path, c = d.path, d.p
        if c.forcing.kind == ramp_kind and c.layer.seed == 1 and c.prep.kind == prep:
            a, s, _ = load(path)
            r = thresholds_of(a, s)
            return r["first"], r["sliding"]
    return None, None


def main(preset):
    cols = [(label, kind, ramp, _runs(preset, kind)) for label, kind, ramp in PROTOCOLS]
    cols = [c for c in cols if len(c[3]) == 2]
    if not cols:
        raise Missing("missing runs: a 1 Hz packing-1 row of %s_dry.table (or _wet_i) and its %s_literal.table "
                      "row" % (preset, preset))
    fig, axes = plt.subplots(3, len(cols), figsize=(6 * len(cols), 8), sharex=True, squeeze=False)
    for j, (label, kind, ramp, runs) in enumerate(cols):
        first = sliding = None
        for name, style in (("study", "b-"), ("paper literal", "r-")):
            a, s, prof = load(runs[name])
            if name == "study":                  # the thresholds of the study run's own preparation
                first, sliding = _thresholds(preset, ramp, params_of(a).prep.kind)
            m = summarize(a, s, prof)
            cyc = (s["t"] - a["ramp_time"]) / a["period"]
            on = cyc >= 0
            sig = (s["sigma_eff_target"] if "sigma_eff_target" in s else s["sigma_n"] - s["P_base"]) / params_of(a).load.sigma0
            text = "%s: mean %.3f, mode %s, max %.1e V*" % (name, params_of(a).forcing.mean_over_sigma0,
                                                          m["mode"], m["vmax_rate"])
            axes[0, j].plot(cyc[on], sig[on], style, lw=0.8, label=text)
            axes[1, j].semilogy(cyc[on], np.maximum(np.abs(slip_rate(a, s)[on]) / a["vstar"], 1e-9), style, lw=0.8)
            axes[2, j].plot(cyc[on], s["phi"][on], style, lw=0.8)
        for value, ls, what in ((first, "--", "first slip"), (sliding, ":", "continuous sliding")):
            if value is not None:
                axes[0, j].axhline(value, color="k", ls=ls, lw=0.8, label="quasi-static %s %.3f" % (what, value))
        axes[1, j].axhline(params_of(a).failure.velocity_over_vstar, color="k", ls=":", lw=0.8)
        axes[0, j].set(title="(%s) %s, %g Hz, packing 1" % ("AB"[j], label, FREQUENCY))
        axes[0, j].legend(fontsize=6, loc="lower right", framealpha=0.9)
        axes[2, j].set_xlabel("forcing cycles")
    axes[0, 0].set_ylabel(r"$\sigma'_n/\sigma_0$")
    axes[1, 0].set_ylabel(r"net slip rate $/V^*$ (dotted: failure threshold)")
    axes[2, 0].set_ylabel(r"porosity $\phi$")
    units_note(fig, a)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    save(fig, "fig_loads_" + preset)


if __name__ == "__main__":
    script(main, "fig_loads")
