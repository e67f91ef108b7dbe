"""Fig. 4: maximum slip velocity V/V* against frequency: wet pair (i) blue, pair (ii) red, dry green;
the paper's non-failure window 30-200 Hz as a dashed box; the failure threshold dotted.

Usage: /usr/bin/python3 figures/fig4_vmax.py [preset=small]
"""

from common import WET_PAIRS, index, load, Missing, per_frequency, plt, save, script
from common import summarize
from configs import load_params
from physics.paper import NON_FAILURE_WINDOW_HZ


def curve(runs, kind, preset, amplitude=None):
    return [(f, summarize(*load(p))["vmax"]) for f, p in per_frequency(runs, kind, preset, amplitude).items()]


def main(preset):
    runs = index(preset)
    curves = {"wet (i)": ("b", curve(runs, "cyclic_pressure", preset, WET_PAIRS["i"])),
              "wet (ii)": ("r", curve(runs, "cyclic_pressure", preset, WET_PAIRS["ii"])),
              "dry": ("g", curve(runs, "cyclic_sigma", preset))}
    if not any(c for _, c in curves.values()):
        raise Missing("missing runs: any cyclic sweep of preset %s" % preset)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for label, (col, pts) in curves.items():
        if pts:
            ax.loglog(*zip(*pts), "o-", color=col, label=label)
    ax.axvspan(*NON_FAILURE_WINDOW_HZ, fill=False, ls="--", ec="k", label="paper non-failure window")
    v_fail = load_params([], {"preset": preset}).failure.velocity_over_vstar
    ax.axhline(v_fail, color="k", ls=":", lw=0.8, label="failure threshold (failure.velocity_over_vstar)")
    ax.set(xlabel="frequency [Hz] (paper-equivalent)", ylabel=r"$\max V/V^*$", title="preset " + preset)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, "fig4_vmax_" + preset)


if __name__ == "__main__":
    script(main, "fig4")
