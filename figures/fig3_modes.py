"""Fig. 3: slip velocity V/V* against t/t0 at 1, 10, 100, 1000 Hz, wet (solid) and dry (dotted), failure
onsets as black points, the mode of analysis.failure.classify_mode in each panel title.

Usage: /usr/bin/python3 figures/fig3_modes.py [preset=small]
"""

from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import dry_wet, load, summarize  # noqa: E402
from configs import params_of  # noqa: E402
FREQS = (1.0, 10.0, 100.0, 1000.0)


def main(preset):
    found = dry_wet(preset, FREQS)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for ax, f, lab in zip(axes.flat, FREQS, "ABCD"):
        title = []
        for kind, ls in (("wet", "-"), ("dry", ":")):
            if not found["%s %g Hz" % (kind, f)]:
                continue
            a, s, prof = load(found["%s %g Hz" % (kind, f)])
            m = summarize(a, s, prof)
            ax.plot(s["t"] / a["t0"], s["vx_top"] / a["vstar"], "k" + ls, lw=0.8, label=kind)
            if m["t_fail"] is not None:
                ax.plot(m["t_fail"] / a["t0"], params_of(a).failure.velocity_over_vstar, "ko")
            title.append("%s: %s" % (kind, m["mode"]))
        ax.set(xlabel=r"$t/t_0$", ylabel=r"$V/V^*$", title="(%s) %g Hz  [%s]" % (lab, f, ", ".join(title)))
        ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, "fig3_modes_" + preset)


if __name__ == "__main__":
    script(main, "fig3")
