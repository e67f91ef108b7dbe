"""The thickness test of the map (docs/clocks.md): per h/d and frequency of the thickness series' draws, P(fail)
by the study's criterion, P(fail after the first cycle) (the second reading), P(Mode III) (95 % Wilson
intervals) and the median slide duration [periods], against f zeta_v(h) (left; zeta_v measured per h,
results/clocks.csv) and against f h/c (right; c the wave clock's per h, else the 48 d phase speed). The axis on
which the thicknesses fall on one curve is the clock that sets the boundary. Draws results/thickness/regime_map.csv,
written by yade_scripts/clock_results.py from the records.

Usage: /usr/bin/python3 figures/fig_thickness_collapse.py      -> figures/out/thickness_collapse.png
"""
import csv
import os

from common import ROOT, USED, Missing, plt, save, script  # noqa: E402 (common puts the repository on sys.path)

CSV = os.path.join(ROOT, "results", "thickness", "regime_map.csv")


def cells():
    if not os.path.exists(CSV):
        raise Missing("%s: run yade_scripts/clock_results.py first" % os.path.relpath(CSV, ROOT))
    with open(CSV) as f:
        return [{k: (v if k == "modes" else float(v) if v not in ("", "nan") else float("nan")) for k, v in r.items()}
                for r in csv.DictReader(f)]


PANELS = (("p_fail", "P(fail), study's criterion"), ("p_after_first", "P(fail after the first cycle)"),
          ("p_III", "P(Mode III)"), ("slide_periods_median", "slide duration [T]"))


def main(preset=None):
    cs = cells()
    hs = sorted({c["h_over_d"] for c in cs})
    fig, axes = plt.subplots(len(PANELS), 2, figsize=(10, 11), sharey="row", sharex="col")
    for j, (xkey, xlabel) in enumerate((("f_zeta_v", r"$f\,\zeta_v(h)$ (measured $\zeta_v$)"),
                                        ("f_h_over_c", r"$f\,h/c$ ($c$: the wave clock's, per $h$)"))):
        for i, (p, label) in enumerate(PANELS):
            ax = axes[i, j]
            for k, h in enumerate(hs):
                sel = sorted((c for c in cs if c["h_over_d"] == h and c[xkey] == c[xkey] and c[p] == c[p]),
                             key=lambda c: c[xkey])
                if not sel:
                    continue
                x = [c[xkey] for c in sel]
                y = [c[p] for c in sel]
                err = [[c[p] - c[p + "_lo"] for c in sel], [c[p + "_hi"] - c[p] for c in sel]] \
                    if p + "_lo" in sel[0] else None
                ax.errorbar(x, y, yerr=err, fmt="o-", ms=4, capsize=2, color="C%d" % k, label="h = %d d" % h)
            ax.set_xscale("log")
            if p.startswith("p_"):
                ax.set_ylim(-0.05, 1.05)
            else:
                ax.set_yscale("log")
            if j == 0:
                ax.set_ylabel(label + (" (95 % Wilson)" if p.startswith("p_") else ""), fontsize=8)
            if i == len(PANELS) - 1:
                ax.set_xlabel(xlabel)
    axes[0, 0].legend(fontsize=7)
    if not any(c["f_zeta_v"] == c["f_zeta_v"] for c in cs):
        axes[0, 0].text(0.5, 0.5, "no thickness with a resolved zeta_v yet", transform=axes[0, 0].transAxes,
                        ha="center", fontsize=8)
    fig.suptitle("Dry Protocol 1 without frequency scaling, h = %s d: which clock collapses the map?"
                 % ", ".join("%d" % h for h in hs), fontsize=10)
    USED.append(CSV)
    save(fig, "thickness_collapse")


if __name__ == "__main__":
    script(main, "fig_thickness_collapse.py", ())
