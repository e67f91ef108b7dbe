"""Fig. 9: Delta h/h0 of sheared (tau = 0.2 sigma0, orange) and non-sheared (tau = 0, blue) wet layers,
pair (i), at 1, 10, 100, 1000 Hz, against t/t0.

Usage: /usr/bin/python3 figures/fig9_shear.py [preset=small]
"""

from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import WET_PAIRS, find, load, require  # noqa: E402
from analysis.dilation import thickness_change
from physics.forcing import WET_CYCLE

FREQS = (1.0, 10.0, 100.0, 1000.0)


def main(preset):
    found = {}
    for f in FREQS:
        found["sheared %g Hz" % f] = find(WET_CYCLE, preset, f, WET_PAIRS["i"])
        found["tau=0 %g Hz" % f] = find(WET_CYCLE, preset, f, WET_PAIRS["i"], tau0=True)
    require(found, preset)
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5))
    for ax, f, lab in zip(axes.flat, FREQS, "ABCD"):
        for key, col in (("sheared", "tab:orange"), ("tau=0", "tab:blue")):
            if not found["%s %g Hz" % (key, f)]:
                continue
            a, s, _ = load(found["%s %g Hz" % (key, f)])
            on = s["t"] > a["ramp_time"]
            ax.plot(s["t"][on] / a["t0"], thickness_change(s["h"][on]), color=col, lw=0.8, label=key)
        ax.set(xlabel=r"$t/t_0$", ylabel=r"$\Delta h/h_0$", title="(%s) %g Hz" % (lab, f))
        ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, "fig9_shear_" + preset)


if __name__ == "__main__":
    script(main, "fig9")
