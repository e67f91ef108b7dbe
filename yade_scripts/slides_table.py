"""Markdown table of each slide of the failing cyclic runs up to ``fmax``: where in the cycle it starts and
where it arrests, in effective normal stress (docs/results.md, "Mode II").

The paper's Mode I arrests between cycles and its Mode II "never fully arrests": the time the layer needs
to decelerate and re-jam outlasts the rising half of the cycle. Here a slide is a run of the windowed net
slip rate above v_th (analysis/failure.py ``slides``). Per slide the table gives σ'n at its start and at its
arrest, the cycle's peak σ'n (forcing mean + amplitude, in σ'n), the margin peak − arrest (how much
rising load the arrest needed: a layer that needs more than the swing gives no arrest, Mode II), the
duration over T and the largest rate.

Usage: /usr/bin/python3 yade_scripts/slides_table.py preset=paper [fmax=100]   (the study's dry, wet and
literal-load and replicate tables: records first, else run files)
"""
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, driver_options  # noqa: E402
from study.draws import WET_PAIRS, index, load, summarize  # noqa: E402
from bootstrap import Option  # noqa: E402
from analysis.slides import slide_rows  # noqa: E402
from physics.forcing import WET_CYCLE, is_periodic  # noqa: E402

TABLES = ("_dry.table", "_wet_i.table", "_wet_ii.table", "_literal.table", "_replicates.table")


def main(preset, fmax):
    runs = [d for d in index(preset, replicates=True)
            if any(t.endswith(TABLES) for t in d.tables) and is_periodic(d.p.forcing.kind)
            and d.p.forcing.frequency <= fmax]
    print("| protocol | loads | f [Hz] | packing | slide | start [cycles] | σ'n start | σ'n arrest | peak σ'n "
          "| peak − arrest | duration [T] | max rate [V*] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for d in sorted(runs, key=lambda r: (r.p.forcing.kind, r.p.forcing.mean_over_sigma0, r.p.forcing.frequency,
                                         r.p.layer.seed)):
        path, c = d.path, d.p
        attrs, s, prof = load(path)
        if summarize(attrs, s, prof)["mode"] == "non-failure":
            continue
        wet = c.forcing.kind == WET_CYCLE
        mean, amp = c.forcing.mean_over_sigma0, c.forcing.amplitude_over_sigma0
        peak = (1.0 - mean + amp) if wet else mean + amp      # σ'n peak: wet σ0 - (P0 - ΔP), dry σn mean + Δσn
        pair = next((k for k, a in WET_PAIRS.items() if abs(amp - a) < 1e-9), "?")
        label = ("wet (%s)" % pair) if wet else "dry"
        loads = "paper" if any(t.endswith("_literal.table") for t in d.tables) else "rule"
        for k, (start, s0, s1, dur, vmax) in enumerate(slide_rows(attrs, s), start=1):
            print("| %s | %s | %g | %d.%d | %d | %.2f | %.3f | %s | %.3f | %s | %s | %.2g |" % (
                label, loads, c.forcing.frequency, c.layer.seed, c.start.replicate, k, start,
                s0, "-" if s1 is None else "%.3f" % s1, peak, "-" if s1 is None else "%.3f" % (peak - s1),
                "no arrest" if dur is None else "%.2f" % dur, vmax))


if __name__ == "__main__":
    o = driver_options(sys.argv[1:], (PRESET, Option("fmax", float, 100.0, "Hz: the highest frequency")), "slides_table.py")
    main(o.preset, o.fmax)
