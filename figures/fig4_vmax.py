"""Fig. 4: the fastest slip of each draw against frequency: wet pair (i) blue, pair (ii) red, dry green; the
paper's non-failure window 30-200 Hz as a dashed box; the failure threshold dotted.

The ordinate is what the failure criterion reads: the largest net slip rate of the top wall over the
criterion's window W = min(T, failure.window_t0 t0) (docs/analysis.md), over V* = d/t0, so a marker above the
threshold is a failure and one below it is not. The paper's ordinate, the instantaneous max |V|/V*, is drawn
for the main packing as a thin dashed line beside it (it carries the wall's elastic back-and-forth).

The lines join the main packing's draw (replicate 0 of the lowest seed); the small markers are the other
draws the regime map counts (analysis/regimes.py map_rows: other packings and replicates perturbed before
their hold), so the spread between draws shows at the replicated frequencies. A marker is filled where its
run failed (any mode), open where it did not. A cross: a draw whose start slid at the mean load (its hold's
net slip rate, no cycle).

Usage: /usr/bin/python3 figures/fig4_vmax.py [preset=small]
"""

import os

from common import ROOT, plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing, USED, WET_PAIRS, index, load, per_frequency, summarize  # noqa: E402
from configs import load_params
from physics.forcing import DRY_CYCLE, WET_CYCLE
from physics.paper import NON_FAILURE_WINDOW_HZ
from analysis.failure import MEAN_LOAD_SLIDE
from analysis.regimes import map_rows
from study.draws import regime_rows

FORCINGS = {"wet (i)": ("b", WET_CYCLE, "wet", "i"), "wet (ii)": ("r", WET_CYCLE, "wet", "ii"),
            "dry": ("g", DRY_CYCLE, "dry", "")}      # label: colour, forcing.kind, regimes protocol, pair
SIDE = {"i": 1.08, "ii": 0.93, "": 1.0}       # display only: a pair's draws set beside the dry ones (x factor)


def curve(runs, kind, preset, amplitude=None):
    """[(f, max windowed net slip rate / V*, failed, record, max |V| / V*)] of the main packing's draw per
    frequency."""
    out = []
    for f, p in per_frequency(runs, kind, preset, amplitude).items():
        m = summarize(*load(p))
        out.append((f, m["vmax_rate"], m["mode"] != "non-failure", p, m["vmax"]))
    return out


def main(preset):
    runs = index(preset)
    curves = {label: (col, curve(runs, kind, preset, WET_PAIRS[pair] if pair else None))
              for label, (col, kind, _, pair) in FORCINGS.items()}
    if not any(c for _, c in curves.values()):
        raise Missing("missing runs: any cyclic sweep of preset %s" % preset)
    on_line = {os.path.relpath(p[3], ROOT) for _, pts in curves.values() for p in pts}
    read = len(USED)
    draws = [r for r in map_rows(regime_rows(preset)) if not r["tau0"] and r["record"] not in on_line]
    del USED[read:]                                  # rows() read every record of the study: list those drawn
    USED.extend(os.path.join(ROOT, r["record"]) for r in draws)
    fig, ax = plt.subplots(figsize=(10, 5))
    sparse = {d.path for d in runs if d.undersampled}     # study/entries.py: to be run again
    for label, (col, pts) in curves.items():
        f, v, failed, paths, inst = zip(*pts) if pts else ((), (), (), (), ())
        ax.plot(f, v, "-", color=col, label=label)          # (a forcing without a main-packing draw: its label)
        ax.plot(f, inst, "--", color=col, lw=0.6, alpha=0.6)
        for fk, vk, ok, pk in zip(f, v, failed, paths):
            ax.plot(fk, vk, "o", color=col, mfc=col if ok else "none")
            if pk in sparse:
                ax.plot(fk, vk, "o", ms=11, mfc="none", mec="0.5")
        _, _, protocol, pair = FORCINGS[label]
        for r in (r for r in draws if r["protocol"] == protocol and r["pair"] == pair):
            slid = r["mode"] == MEAN_LOAD_SLIDE                  # its max |V| is the hold's, before any cycle
            ax.plot(r["frequency"] * SIDE[pair], r["vmax_rate"],
                    "x" if slid else "o", ms=3.5, color=col, alpha=0.7,
                    mfc=col if r["mode"] != "non-failure" else "none")
    ax.set(xscale="log", yscale="log")
    ax.plot([], [], "ko", ms=3.5, alpha=0.7, label="other draws (packings, replicates)")
    ax.plot([], [], "ko", mfc="none", label="open: non-failure")
    ax.plot([], [], "k--", lw=0.6, alpha=0.6, label="thin dashed: max |V| (the paper's ordinate), packing 1")
    if sparse & {p[3] for _, pts in curves.values() for p in pts}:
        ax.plot([], [], "o", ms=11, mfc="none", mec="0.5", label="ring: under-sampled, mode in question\n"
                "(docs/results.md; run again)")
    if any(r["mode"] == MEAN_LOAD_SLIDE for r in draws):
        ax.plot([], [], "kx", ms=3.5, label="x: slid at the mean load, before any cycle")
    ax.axvspan(*NON_FAILURE_WINDOW_HZ, fill=False, ls="--", ec="k", label="paper non-failure window")
    v_fail = load_params([], {"preset": preset}).failure.velocity_over_vstar
    ax.axhline(v_fail, color="k", ls=":", lw=0.8, label="failure threshold (windowed net slip rate)")
    ax.set(xlabel="forcing frequency f [Hz] (paper-equivalent)",
           ylabel="max net slip rate over W = min(T, 1000 $t_0$) / $V^*$\n($V^* = d/t_0$ = %.3g m/s)" % load(next(
               p[3] for _, pts in curves.values() for p in pts))[0]["vstar"],
           title="Fig. 4 (preset %s): each draw's fastest slip, as the failure criterion reads it\n"
                 "lines: the main packing (%d draws); dots: %d more draws (packings, replicates)"
                 % (preset, len(on_line), len(draws)))
    ax.title.set_fontsize(9)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    save(fig, "fig4_vmax_" + preset)


if __name__ == "__main__":
    script(main, "fig4")
