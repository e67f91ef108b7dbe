"""How far the cycle swings the load inside the layer (docs/results.md, "Mode III"): for the study's
cyclic runs of the main packing at >= FMIN, the half-range of sigma'_yy in each slab over the
``records.PRE_FAILURE_CYCLES`` periods before the onset (before the end if the layer does not fail),
over the imposed amplitude (dry: delta sigma_n; wet: delta P at the base), against height y/h (0: the
fixed bottom wall). A layer in which the bottom swings more than the top (a standing wave) sees troughs
deeper than the imposed one; a layer in which it swings less is shielded from the cycle.

Usage: /usr/bin/python3 figures/fig_stress_swing.py [preset=paper]   (also prints the table)
"""
import numpy as np

from common import WET_PAIRS, Missing, index, load, per_frequency, plt, save, script, units_note
from analysis.momentum import stress_swing
from catalog.records import PRE_FAILURE_CYCLES

FMIN = 100.0       # Hz: below it the layer follows the load quasi-statically (swing = imposed amplitude)
PROTOCOLS = (("dry", "cyclic_sigma", None), ("wet (i)", "cyclic_pressure", WET_PAIRS["i"]))


def window(attrs, prof):
    """(start, end) [s] of the PRE_FAILURE_CYCLES periods before the onset, or before the end (no failure)."""
    t_fail = attrs.get("t_fail")
    t_end = float(t_fail) if t_fail is not None and np.isfinite(t_fail) else float(prof["t"][-1])
    return t_end - PRE_FAILURE_CYCLES * attrs["period"], t_end


def swing_profile(attrs, prof):
    """(y/h from the bottom, swing / imposed amplitude, profiles in the window) per slab, over window()."""
    c = attrs["config"]
    t0, t1 = window(attrs, prof)
    swing = stress_swing(prof["t"], prof["sigma_yy"], t0, t1)
    imposed = c["forcing.amplitude_over_sigma0"] * c["load.sigma0"]
    y = np.asarray(prof["y_centre"][-1], float)
    y_rel = (y - y[0]) / (y[-1] - y[0])
    return y_rel, swing / imposed, int(np.count_nonzero((prof["t"] >= t0) & (prof["t"] <= t1)))


def main(preset):
    runs = index(preset)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    drawn, attrs = 0, None
    print("| protocol | f [Hz] | profiles | swing / imposed: bottom | mid-height | top |")
    print("|---|---|---|---|---|---|")
    for ax, (label, kind, amp) in zip(axes, PROTOCOLS):
        found = {f: p for f, p in per_frequency(runs, kind, preset, amp).items() if f >= FMIN}
        cmap = plt.get_cmap("viridis")
        for k, (f, path) in enumerate(sorted(found.items())):
            attrs, s, prof = load(path)
            if not prof or "sigma_yy" not in prof:
                continue
            y, r, n = swing_profile(attrs, prof)
            if np.all(np.isnan(r)):
                continue
            ax.plot(r, y, "o-", ms=3, color=cmap(k / max(len(found) - 1, 1)), label="%g Hz (%d profiles)" % (f, n))
            print("| %s | %g | %d | %.2f | %.2f | %.2f |" % (label, f, n, r[0], r[len(r) // 2], r[-1]))
            drawn += 1
        ax.axvline(1.0, color="0.5", lw=0.8, ls="--")
        ax.set_xlabel(r"swing of $\sigma'_{yy}$ / imposed amplitude")
        ax.set_title("%s: %d periods before failure (or the end)" % (label, PRE_FAILURE_CYCLES), fontsize=9)
        ax.legend(fontsize=7)
    if not drawn:
        raise Missing("no cyclic run at >= %g Hz with stress profiles" % FMIN)
    axes[0].set_ylabel("y / h (0: fixed bottom wall, 1: loaded top wall)")
    units_note(fig, attrs)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    save(fig, "fig_stress_swing_%s" % preset)


if __name__ == "__main__":
    script(main, "fig_stress_swing.py")
