"""Quasi-static thresholds over packings, per preparation choice: sigma'_n/sigma0 at the first slip (open)
and at the onset of continuous sliding (filled) against phi0, dry (left) and wet (right); the paper's
sigma'_fail ~ 0.67-0.70 sigma0 and phi0 ~ 0.185 shaded (Table 1, Sec. 2.2).

Usage: /usr/bin/python3 figures/fig_thresholds.py [preset=small]
"""

from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing  # noqa: E402
from physics.paper import PHI0, SIGMA_FAIL_OVER_SIGMA0
from study.draws import threshold_groups  # noqa: E402

COLOURS = {"granfrix alternating coefficient": "C0", "granfrix uniform coefficient": "C1",
           "granfrix alternating rebound": "C2", "compaction uniform coefficient": "C3"}


def main(preset):
    groups, _ = threshold_groups(preset)
    if not groups:
        raise Missing("missing runs: the threshold tables of preset %s" % preset)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, proto in zip(axes, ("dry", "wet")):
        for key, rows in sorted(groups.items()):
            if key[3] != proto:
                continue
            label = " ".join(key[:3]) + ("" if key[4] == "x1" else ", ramp " + key[4])
            c, m = COLOURS.get(" ".join(key[:3]), "k"), "o" if key[4] == "x1" else "s"   # squares: a scaled ramp
            ax.plot([r["phi0"] for r in rows], [r["first"] or float("nan") for r in rows], m, mfc="none", color=c)
            ax.plot([r["phi0"] for r in rows], [r["sliding"] or float("nan") for r in rows], m, color=c, label=label)
        ax.axhspan(*SIGMA_FAIL_OVER_SIGMA0, color="0.85", zorder=0)
        ax.axvline(PHI0, color="0.6", ls="--", lw=0.8)
        ax.set(xlabel=r"$\phi_0$", title="%s, preset %s" % (proto, preset))
    axes[0].set_ylabel(r"$\sigma'_n/\sigma_0$ at failure")
    axes[0].legend(fontsize=7)
    fig.suptitle("open: first slip; filled: onset of continuous sliding; grey: the paper (%g-%g, %g)"
                 % (SIGMA_FAIL_OVER_SIGMA0 + (PHI0,)), fontsize=9)
    fig.tight_layout()
    save(fig, "fig_thresholds_" + preset)


if __name__ == "__main__":
    script(main, "fig_thresholds")
