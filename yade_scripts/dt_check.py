"""The time-step check (issue: the largest dt whose outcome statistics match the smallest step's).

Reads the study's cyclic runs (records or complete run files, every table of the preset: the study's
0.15 t_crit rows, configs/sweeps/<preset>_dtcheck.table at 0.075 and 0.3, and the replicates) and, per
protocol, frequency and packing where more than one dt ran, prints per dt (the draws: replicates): the draws, their modes, and mean ±
standard deviation of the onset [t0], the max windowed slip rate [V*] and phi_f. A dt *matches* the
smallest one when every mode's Wilson 95 % interval overlaps the smallest dt's and the means of onset,
max rate and phi_f lie within the smallest dt's mean ± 2 standard errors of the pair (at least one draw
each; with one draw, the spread of the other). The verdict is the largest matching dt.

Usage: /usr/bin/python3 yade_scripts/dt_check.py [preset=paper]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, driver_options  # noqa: E402
from analysis.regimes import DT_QUANTITIES, MODES, mean_sd_n, dt_matches  # noqa: E402
from study.draws import regime_rows  # noqa: E402


def main(preset):
    groups = {}
    for r in regime_rows(preset):
        if r["start"] == "rest" and r["loads"] == "sliding" and r["perturb"] != "cycle":
            key = (r["protocol"], r["pair"], r["tau0"], r["frequency"], r["packing"])    # draws of one packing
            groups.setdefault(key, {}).setdefault(r["dt"], []).append(r)
    found = False
    for key in sorted(groups):
        by_dt = groups[key]
        if len(by_dt) < 2:
            continue
        found = True
        print("\n%s%s, f = %g Hz%s, packing %d" % (key[0], " (%s)" % key[1] if key[1] else "", key[3],
                                                 ", tau = 0" if key[2] else "", key[4]))
        print("| dt/t_crit | draws | modes | " + " | ".join(label for _, label in DT_QUANTITIES) + " | matches the smallest |")
        print("|---|---|---|" + "---|" * len(DT_QUANTITIES) + "---|")
        dts = sorted(by_dt)
        ref, verdict = by_dt[dts[0]], dts[0]
        for dt in dts:
            g = by_dt[dt]
            modes = ", ".join("%s %d" % (m, sum(r["mode"] == m for r in g)) for m in MODES if any(r["mode"] == m for r in g))
            cells = []
            for q, _ in DT_QUANTITIES:
                m, sd, n = mean_sd_n([r[q] for r in g])
                cells.append("-" if not n else ("%.4g" % m if n == 1 else "%.4g ± %.2g" % (m, sd)))
            ok, why = dt_matches(ref, g) if dt != dts[0] else (True, [])
            if ok and dt > verdict:
                verdict = dt
            print("| %g | %d | %s | %s | %s |" % (dt, len(g), modes, " | ".join(cells),
                                                 "reference" if dt == dts[0] else
                                                 ("yes" if ok else "no") + (": " + "; ".join(why) if why else "")))
        print("largest matching dt: %g t_crit" % verdict)
    if not found:
        print("no protocol and frequency of preset %s ran at more than one dt" % preset)


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "dt_check.py").preset)
