"""Markdown tables of the quasi-static thresholds over packings (docs/results.md, "Layer and thresholds"):
per preparation choice (prep.kind, layer.walls, grains.restitution_match) and protocol, phi0, the first
slip and the onset of continuous sliding (sigma'_n/sigma0, analysis/thresholds.py), the porosity at
sliding, and the slips that arrested before it, as mean +- std over packings, then one row per packing.

Usage: /usr/bin/python3 yade_scripts/thresholds_table.py [preset=small]   (reads the study's threshold tables:
configs/sweeps/<preset>_thresholds.table and <preset>_prepcompare.table, records first, else run files)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, driver_options  # noqa: E402
from catalog.draws import threshold_groups  # noqa: E402
from analysis.thresholds import spread  # noqa: E402


def fmt(m, s, n, f="%.3f"):
    return "-" if n == 0 else (f % m) + ("" if n < 2 else (" ± " + f % s)) + " (%d)" % n


def main(preset):
    groups, missing = threshold_groups(preset)
    print("| preparation | walls | damping | protocol | packings | phi0 | first slip | continuous sliding | phi at sliding | arrested slips |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for key in sorted(groups):
        rows = groups[key]
        cells = [fmt(*spread([r[k] for r in rows]), f=f) for k, f in
                 (("phi0", "%.4f"), ("first", "%.3f"), ("sliding", "%.3f"), ("phi_sliding", "%.4f"), ("arrested_slips", "%.1f"))]
        print("| %s | %s | %s | %s | %d | %s |" % (key + (len(rows), " | ".join(cells))))
    print("\nper packing (first slip / continuous sliding, sigma'_n/sigma0):\n")
    for key in sorted(groups):
        print("- %s: " % " ".join(key) + ", ".join(
            "s%d %s/%s" % (r["seed"], "%.3f" % r["first"] if r["first"] else "-", "%.3f" % r["sliding"] if r["sliding"] else "-")
            for r in sorted(groups[key], key=lambda r: r["seed"])))
    if missing:
        print("\n(%d threshold runs not done yet: yade_scripts/sweep_status.py preset=%s)" % (missing, preset))


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "thresholds_table.py").preset)
