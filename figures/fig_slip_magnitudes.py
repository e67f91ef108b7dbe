"""The slips' magnitudes beside the paper's (its Fig. 3, modes; docs/results.md, "Failure cycle by cycle"): the top
wall's windowed net slip rate |V|/V* (the failure criterion's measure, analysis/summary.py slip_rate) against t/t0
at 1, 10, 100 and 1000 Hz, dry Protocol 1 on the study's main packing, on a log scale, with the 1e-4 V* criterion
(dashed), the magnitude reading's 1e-3 V* (dotted: analysis/cycle_slips.py SLIDE_RATE) and the paper's Mode I
peak V/V* ~ 1e-2 (grey). Each panel's title gives both readings of its draw.

Usage: /usr/bin/python3 figures/fig_slip_magnitudes.py [preset=paper]
"""
import numpy as np

from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from analysis.cycle_slips import SLIDE_RATE, magnitude_reading  # noqa: E402
from analysis.summary import slip_rate  # noqa: E402
from configs import params_of  # noqa: E402
from physics.forcing import DRY_CYCLE  # noqa: E402
from physics.paper import MODE_I_PEAK  # noqa: E402
from study.draws import find, load, require, summarize  # noqa: E402

FREQS = (1.0, 10.0, 100.0, 1000.0)
FLOOR = 1e-7     # |V|/V* drawn down to this: the creep of a layer at rest (~1e-6 V*) stays in view


def main(preset):
    found = require({"dry %g Hz" % f: find(DRY_CYCLE, preset, f) for f in FREQS}, preset)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for ax, f, lab in zip(axes.flat, FREQS, "ABCD"):
        path = found["dry %g Hz" % f]
        if not path:
            ax.set_title("(%s) %g Hz: not recorded" % (lab, f))
            continue
        a, s, prof = load(path)
        m = summarize(a, s, prof)
        rate = np.maximum(np.abs(slip_rate(a, s)) / a["vstar"], FLOOR)
        ax.semilogy(s["t"] / a["t0"], rate, "k-", lw=0.8)
        ax.axhline(params_of(a).failure.velocity_over_vstar, color="0.3", ls="--", lw=0.8)
        ax.axhline(SLIDE_RATE, color="0.3", ls=":", lw=0.8)
        ax.axhspan(MODE_I_PEAK / 2, MODE_I_PEAK * 2, color="0.85", zorder=0)
        reading = magnitude_reading(m["per_cycle"])["mode"] if m.get("per_cycle") else "-"
        ax.set(xlabel=r"$t/t_0$", ylabel=r"windowed $|V|/V^*$", ylim=(FLOOR, 1.0),
               title="(%s) %g Hz: criterion %s, magnitude %s, %.1f cycles" % (lab, f, m["mode"], reading,
                                                                          m.get("cycles") or 0))
    fig.suptitle("dashed: the 1e-4 V* criterion; dotted: a slide (1e-3 V*); grey: the paper's Mode I peaks", fontsize=9)
    fig.tight_layout()
    save(fig, "fig_slip_magnitudes_" + preset)


if __name__ == "__main__":
    script(main, "fig_slip_magnitudes")
