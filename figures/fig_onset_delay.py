"""When each failing draw first slips, against frequency: dry, wet from the base's trough, wet from the trough
under its top wall (the wet-dry delay, docs/results.md). Draws results/<preset>/onset_phase.csv, written by
yade_scripts/onset_delay.py from the study's records.

Usage: /usr/bin/python3 figures/fig_onset_delay.py [preset=paper]      -> figures/out/onset_delay_<preset>.png
"""
import csv
import os

import numpy as np

from common import ROOT, plt, save, script, units_note  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing, USED, load  # noqa: E402
JITTER = {"dry": 0.94, "wet": 1.06}    # x offsets of the protocols' markers, so coincident draws stay visible


def rows(preset):
    path = os.path.join(ROOT, "results", preset, "onset_phase.csv")
    if not os.path.exists(path):
        raise Missing("%s: run yade_scripts/onset_delay.py preset=%s first" % (os.path.relpath(path, ROOT), preset))
    with open(path) as f:
        out = list(csv.DictReader(f))
    for r in out:
        for k in ("frequency", "phase_base", "phase_top"):
            r[k] = float(r[k]) if r[k] not in ("", "nan") else float("nan")
    return [r for r in out if r["loads"] == "sliding"]


def main(preset):
    sliding = rows(preset)
    if not sliding:
        raise Missing("no failing draw at the study's loads in results/%s/onset_phase.csv" % preset)
    fig, ax = plt.subplots(figsize=(7, 4))
    for protocol, pair, style, label in (("dry", "", "ko", "dry"), ("wet", "i", "b^", "wet (i), from the base's trough"),
                                         ("wet", "ii", "gs", "wet (ii), from the base's trough")):
        sel = [p for p in sliding if p["protocol"] == protocol and p["pair"] == pair]
        ax.semilogx([p["frequency"] * JITTER[protocol] for p in sel], [p["phase_base"] for p in sel], style,
                    ms=5, alpha=0.8, label=label)
    wet = [p for p in sliding if p["protocol"] == "wet" and not np.isnan(p["phase_top"])]
    ax.semilogx([p["frequency"] * 1.12 for p in wet], [p["phase_top"] for p in wet], "^", mfc="none", mec="r",
                ms=5, label="wet, from the trough under its top wall (σ0 − P_top)")
    ax.axhline(0, color="0.5", lw=0.6, ls="--")
    ax.set(xlabel="f [Hz]", ylabel="onset − nearest σ'n trough [periods T]", ylim=(-0.5, 0.5),
           title="When each failing draw first slips (study loads; > 0: after the trough)")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    units_note(fig, load(os.path.join(ROOT, sliding[0]["record"]))[0])
    del USED[:]                                      # list the draws drawn
    USED.extend(os.path.join(ROOT, p["record"]) for p in sliding)
    save(fig, "onset_delay_" + preset)


if __name__ == "__main__":
    script(main, "fig_onset_delay.py")
