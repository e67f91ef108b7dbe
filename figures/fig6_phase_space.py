"""Fig. 6: phi against V/V* before failure, coloured by time: (A) constant injection, (B) 1 Hz, (C) 100 Hz,
(D) 1000 Hz, wet pair (i).

Usage: /usr/bin/python3 figures/fig6_phase_space.py [preset=small]
"""

from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import INJECTION_RATE, WET_PAIRS, find, load, require, summarize  # noqa: E402
from analysis.dilation import phase_space
from physics.forcing import WET_CYCLE, WET_RAMP
def main(preset):
    r = require({"injection": find(WET_RAMP, preset, rate=INJECTION_RATE),
                 "1 Hz": find(WET_CYCLE, preset, 1.0, WET_PAIRS["i"]),
                 "100 Hz": find(WET_CYCLE, preset, 100.0, WET_PAIRS["i"]),
                 "1000 Hz": find(WET_CYCLE, preset, 1000.0, WET_PAIRS["i"])}, preset)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for ax, (label, path), lab in zip(axes.flat, r.items(), "ABCD"):
        if not path:
            ax.set_axis_off()
            continue
        a, s, p = load(path)
        m = summarize(a, s, p)
        on = s["t"] > a["ramp_time"]
        phi, v, t = phase_space(s["t"][on], s["phi"][on], s["vx_top"][on], a["vstar"], m["t_fail"])
        sc = ax.scatter(v, phi, c=t / a["t0"], s=3, cmap="viridis")
        fig.colorbar(sc, ax=ax, label=r"$t/t_0$")
        ax.set(xlabel=r"$V/V^*$", ylabel=r"$\phi$", title="(%s) %s" % (lab, label))
    fig.tight_layout()
    save(fig, "fig6_phase_space_" + preset)


if __name__ == "__main__":
    script(main, "fig6")
