"""The margin scan (docs/results.md, "Failure cycle by cycle"; configs/sweeps/margin_scan.table): where the paper's
failure modes live on this layer. Left: each draw's peak windowed V/V* over its observed cycles against its
trough's margin to the packing's sliding threshold (negative: the trough dips below it), by thickness and
frequency, with the criterion (dashed), a slide (dotted, analysis/cycle_slips.py SLIDE_RATE) and the paper's Mode I
peak (grey); a start that slid at the mean load is drawn at the top. Right: the porosity each cycle adds, cycle by
cycle (the ratchet), for the draws whose first slide comes after a quiet cycle or that never slide.

Usage: /usr/bin/python3 figures/fig_margin_scan.py [preset=paper]   (the scan spans presets; preset names the file)
"""
from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from analysis.cycle_slips import SLIDE_RATE  # noqa: E402
from physics.paper import MODE_I_PEAK  # noqa: E402
from study.draws import Missing  # noqa: E402
from study.margin_scan import scan_draws  # noqa: E402

STYLE = {(16, 1.0): ("o", "C0"), (16, 10.0): ("s", "C1"), (48, 10.0): ("D", "C3"), (48, 1.0): ("^", "C2")}
TOP = 1.0        # where a mean-load slide is drawn (V/V*)


def main(preset):
    draws = scan_draws()
    if not draws:
        raise Missing("nothing to draw: no run of configs/sweeps/margin_scan.table recorded "
                      "(yade_scripts/sweep_status.py configs/sweeps/margin_scan.table says what to run)")
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    seen = set()
    for d in draws:
        mk, col = STYLE.get((d["h"], d["frequency"]), ("x", "k"))
        label = "%d d, %g Hz" % (d["h"], d["frequency"])
        y = TOP if d["slid"] else d["summary"]["per_cycle"] and max(d["summary"]["per_cycle"]["peak_rate"])
        ax.semilogy(d["margin"] + 0.002 * (d["packing"] - 1.5), y, mk, color=col, mfc="none" if d["literal"] else col,
                    label=None if label in seen else label)
        seen.add(label)
        if not d["slid"]:
            pc = d["summary"]["per_cycle"]
            ax2.plot(pc["cycle"], [1e4 * x for x in pc["dphi"]], "-" + mk, color=col, ms=3, lw=0.6)
    ax.axhline(1e-4, color="0.3", ls="--", lw=0.8)
    ax.axhline(SLIDE_RATE, color="0.3", ls=":", lw=0.8)
    ax.axhspan(MODE_I_PEAK / 2, MODE_I_PEAK * 2, color="0.85", zorder=0)
    ax.set(xlabel=r"trough $-$ sliding threshold [$\sigma_0$]", ylabel=r"peak windowed $|V|/V^*$ over the cycles",
           title="filled: margin rows; open: the literal load; top: slid at the mean load")
    ax.legend(fontsize=8)
    ax2.axhline(0.0, color="0.5", lw=0.6)
    ax2.set(xlabel="cycle", ylabel=r"$\Delta\phi$ over the cycle [$10^{-4}$]", title="the ratchet, cycle by cycle")
    fig.tight_layout()
    save(fig, "fig_margin_scan_" + preset)


if __name__ == "__main__":
    script(main, "fig_margin_scan")
