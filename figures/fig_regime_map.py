"""The regime map beside the paper's: per forcing (dry, wet pair (i), wet pair (ii)) and frequency, the share of
the study's draws in each mode (bar heights; the number of draws above each bar), under a strip of the paper's
modes (physics/paper.py MODE_BANDS_HZ, its Sec. 3.1). Draws results/<preset>/regime_map.csv, written by
yade_scripts/regime_map.py from the records.

Usage: /usr/bin/python3 figures/fig_regime_map.py [preset=paper]      -> figures/out/regime_map_<preset>.png
"""
import csv
import os

import numpy as np

from common import ROOT, USED, Missing, plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from physics.paper import FREQUENCIES, MODE_BANDS_HZ  # noqa: E402

COLOURS = {"non-failure": "0.85", "I": "tab:blue", "II": "tab:orange", "III": "tab:red", "mean-load slide": "0.4"}
FORCINGS = (("dry", "", "dry (Protocol 1)"), ("wet", "i", "wet, pair (i)"), ("wet", "ii", "wet, pair (ii)"))


def cells(preset):
    path = os.path.join(ROOT, "results", preset, "regime_map.csv")
    if not os.path.exists(path):
        raise Missing("%s: run yade_scripts/regime_map.py preset=%s first" % (os.path.relpath(path, ROOT), preset))
    with open(path) as f:
        return [dict(r, frequency=float(r["frequency"]), p=float(r["p"]), draws=int(r["draws"]))
                for r in csv.DictReader(f) if r["tau0"] == "False"]


def main(preset):
    rows = cells(preset)
    freqs = sorted({r["frequency"] for r in rows} | set(FREQUENCIES))
    x = {f: i for i, f in enumerate(freqs)}
    fig, axes = plt.subplots(len(FORCINGS) + 1, 1, figsize=(9, 7), sharex=True,
                             gridspec_kw=dict(height_ratios=[0.35] + [1] * len(FORCINGS)))
    for mode, lo, hi in MODE_BANDS_HZ:             # the paper's map
        fs = [f for f in freqs if lo <= f <= hi]
        if fs:
            axes[0].barh(0, x[fs[-1]] - x[fs[0]] + 0.8, left=x[fs[0]] - 0.4, color=COLOURS[mode])
            axes[0].text(0.5 * (x[fs[0]] + x[fs[-1]]), 0, mode, ha="center", va="center", fontsize=8)
    axes[0].set(yticks=[], title="the paper's modes (Sec. 3.1) above; below, the share of this study's draws in each mode")
    for ax, (protocol, pair, label) in zip(axes[1:], FORCINGS):
        sel = [r for r in rows if r["protocol"] == protocol and r["pair"] == pair]
        bottom = np.zeros(len(freqs))
        for mode, colour in COLOURS.items():
            p = np.zeros(len(freqs))
            for r in sel:
                if r["mode"] == mode:
                    p[x[r["frequency"]]] = r["p"]
            ax.bar(range(len(freqs)), p, bottom=bottom, color=colour, width=0.8, label=mode if ax is axes[1] else None)
            bottom += p
        for f in {r["frequency"] for r in sel}:
            n = next(r["draws"] for r in sel if r["frequency"] == f)
            ax.text(x[f], 1.02, "%d" % n, ha="center", va="bottom", fontsize=7)
        ax.set(ylim=(0, 1.15), ylabel="P(mode)")
        ax.set_title(label, fontsize=9, loc="left")
    axes[1].legend(fontsize=7, ncol=5, loc="upper right", bbox_to_anchor=(1.0, 1.45))
    axes[-1].set_xticks(range(len(freqs)), ["%g" % f for f in freqs])
    axes[-1].set_xlabel("forcing frequency f [Hz] (numbers over the bars: draws)")
    fig.tight_layout()
    USED.append(os.path.join(ROOT, "results", preset, "regime_map.csv"))      # what the figure drew
    save(fig, "regime_map_" + preset)


if __name__ == "__main__":
    script(main, "fig_regime_map.py")
