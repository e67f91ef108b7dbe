"""Markdown table of the τ = 0 controls' net drift of the top wall, and of their windowed net slip rate over
windows of 1 to 100 forcing periods (docs/results.md, "The τ = 0 controls that count as failing").

With no shear stress imposed, a τ = 0 layer has no reason to slip in either direction; a drift is a property
of its packing. The failure criterion reads the net slip over W = min(T, failure.window_t0) (docs/analysis.md):
v_th over one period is a net slip of v_th (T/t0) d, 3e-4 d at T = 3 t0 (the small preset's 10 kHz). The
table tells a one-window event (above v_th at W = T only) from a drift that lasts (above at W ≫ T). For
each run the classifier calls failing, a second table follows its drift, porosity, contact count and
kinetic energy per BLOCK_CYCLES periods (more where the run is long).

Each row reads the run file when it is on this machine and complete (full resolution), else the results
record (series decimated: its samples per period are printed; a window below ~2 samples is not resolved).

Usage: /usr/bin/python3 yade_scripts/tau0_drift.py preset=paper
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, ROOT, driver_options  # noqa: E402
from study.draws import index, load, summarize, tables  # noqa: E402
from analysis.drift import BLOCK_CYCLES, MAX_BLOCKS, WINDOWS_T, blocks, drift_row  # noqa: E402
from store.runfile import read_run  # noqa: E402
from store.status import run_status  # noqa: E402
from study.entries import entries  # noqa: E402
from physics.forcing import WET_CYCLE, is_periodic  # noqa: E402


def full_resolution(preset):
    """{record or run-file path: complete run file on this machine} of the study's τ = 0 cyclic jobs."""
    return {e.source(): e.run_file for e in entries(tables(preset), ROOT)
            if e.p.load.tau_over_sigma0 == 0 and run_status(e.run_file) == "complete"}


def main(preset):
    full = full_resolution(preset)
    failing = []
    runs = [d for d in index(preset) if d.p.load.tau_over_sigma0 == 0 and is_periodic(d.p.forcing.kind)]
    print("| protocol | f [Hz] | packing | mode | cycles | drift [d] | samples a period | "
          + " | ".join("W = %d T" % k for k in WINDOWS_T) + " | read from |")
    print("|" + "---|" * (8 + len(WINDOWS_T)))
    for d in sorted(runs, key=lambda r: (r.p.forcing.kind, r.p.forcing.frequency)):
        path, c = d.path, d.p
        src = full.get(path, path)
        recorded = load(path)                               # the study's summary (the record's, if there is one)
        summ = summarize(*recorded)
        attrs, s, prof = recorded if src == path else read_run(src)
        drift, per_period, peaks, at = drift_row(attrs, s)
        if summ["mode"] != "non-failure":
            failing.append((src, c, attrs, s))
        print("| %s | %g | %d | %s | %.0f | %+.2e | %.1f | %s | %s |" % (
            "wet (i)" if c.forcing.kind == WET_CYCLE else "dry", c.forcing.frequency,
            c.layer.seed, summ["mode"], summ["cycles"], drift, per_period,
            " | ".join("-" if v is None else "%.1e (cycle %.0f)" % (v, k) for v, k in zip(peaks, at)),
            "run file" if src != path else "record"))
    print("\nrates: max |net slip over W| / (W V*) after the ramp; v_th = %g" % c.failure.velocity_over_vstar)
    for path, c, attrs, s in failing:
        n = max(BLOCK_CYCLES, int(np.ceil((s["t"][-1] - attrs["ramp_time"]) / attrs["period"] / MAX_BLOCKS)))
        print("\n%s (%s): per %d periods\n" % (os.path.basename(path), "run file" if path in full.values() else
                                                  "record", n))
        print("| cycles | drift [d] | porosity | contacts | kinetic energy [J] |\n|---|---|---|---|---|")
        for c0, dx, phi, nc, ek in blocks(attrs, s, n):
            print("| %g-%g | %+.4f | %.5f | %.1f | %.3g |" % (c0, c0 + n, dx, phi, nc, ek))


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "tau0_drift").preset)
