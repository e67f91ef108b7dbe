"""Fig. 3: slip velocity V/V* against t/t0 at 1, 10, 100, 1000 Hz, wet (solid) and dry (dotted), failure
onsets as black points, the mode of analysis.failure.classify_mode in each panel title.

Usage: /usr/bin/python3 figures/fig3_modes.py [preset=small]
"""
import sys

from common import Missing, WET_PAIRS, find, load, plt, preset_from_argv, require, save
from analysis.failure import classify_mode

FREQS = (1.0, 10.0, 100.0, 1000.0)


def main(preset):
    found = {}
    for f in FREQS:
        found["dry %g Hz" % f] = find("cyclic_sigma", preset, f)
        found["wet %g Hz" % f] = find("cyclic_pressure", preset, f, WET_PAIRS["i"])
    require(found)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for ax, f, lab in zip(axes.flat, FREQS, "ABCD"):
        title = []
        for kind, ls in (("wet", "-"), ("dry", ":")):
            a, s, _ = load(found["%s %g Hz" % (kind, f)])
            c = a["config"]
            ax.plot(s["t"] / a["t0"], s["vx_top"] / a["vstar"], "k" + ls, lw=0.8, label=kind)
            mode, t_fail = classify_mode(s["t"], s["vx_top"], a["vstar"], c["failure.velocity_over_vstar"],
                                         a["period"], a["ramp_time"])
            if t_fail is not None:
                ax.plot(t_fail / a["t0"], c["failure.velocity_over_vstar"], "ko")
            title.append("%s: %s" % (kind, mode))
        ax.set(xlabel=r"$t/t_0$", ylabel=r"$V/V^*$", title="(%s) %g Hz  [%s]" % (lab, f, ", ".join(title)))
        ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, "fig3_modes_" + preset)


if __name__ == "__main__":
    try:
        main(preset_from_argv(sys.argv[1:]))
    except Missing as e:
        sys.exit("fig3: %s" % e)
