"""Fig. 7: momentum-balance terms of Eq. 18 (normalised by E/d, mean over the slabs) against t/t0, pre-failure,
dry (top) and wet pair (i) (bottom) at 1, 100, 10^4 Hz. Green stress gradient, red kinetic-energy gradient,
black inertia, blue seepage (wet).

Usage: /usr/bin/python3 figures/fig7_momentum_time.py [preset=small]
"""

from common import dry_wet, load, Missing, plt, save, script
from analysis.momentum import momentum_terms
from common import summarize

FREQS = (1.0, 100.0, 10000.0)
COLOURS = dict(stress="g", kinetic="r", inertia="k", seepage="b")


def main(preset):
    found = dry_wet(preset, FREQS)
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5))
    for row, kind in enumerate(("dry", "wet")):
        for col, f in enumerate(FREQS):
            ax = axes[row, col]
            a, s, prof = load(found["%s %g Hz" % (kind, f)])
            if "sigma_yy" not in prof:
                raise Missing("run %s has no stress profiles (output.stress_profiles)" % found["%s %g Hz" % (kind, f)])
            m = summarize(a, s, prof)
            terms = momentum_terms(prof, a["config"]["grains.E"], a["config"]["grains.d"], a["y_bottom"])
            end = m["t_fail"] if m["t_fail"] is not None else prof["t"][-1]
            on = (prof["t"] > a["ramp_time"]) & (prof["t"] <= end)
            note = "pre-failure"
            if on.sum() < 3:                    # failed too early to show: the whole forcing phase instead
                on, note = prof["t"] > a["ramp_time"], "whole run (fails early)"
            for name, c in COLOURS.items():
                if kind == "dry" and name == "seepage":
                    continue
                ax.plot(prof["t"][on] / a["t0"], terms[name][on].mean(axis=1), c, lw=0.8, label=name)
            ax.set(title="(%s) %s %g Hz, %s" % ("ABCDEF"[3 * row + col], kind, f, note), xlabel=r"$t/t_0$")
            if col == 0:
                ax.set_ylabel("term / (E/d)")
    axes[1, 0].legend(fontsize=8)
    fig.tight_layout()
    save(fig, "fig7_momentum_time_" + preset)


if __name__ == "__main__":
    script(main, "fig7")
