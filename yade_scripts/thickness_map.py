"""The thickness series' map (docs/clocks.md, "The thickness test of the map"): write
results/thickness/regime_map.csv (per h/d and frequency: draws, P(fail), P(III), P(fail after the first cycle)
with 95 % Wilson intervals, the modes, slip rates, f zeta_v and f h/c; analysis/thickness.py CELL_FIELDS) and
print its table. Reads the records (catalog/thickness_series.py); no YADE.

Usage: /usr/bin/python3 yade_scripts/thickness_map.py [check=1]
check=1 writes nothing and exits 1 when the CSV is not what the records give now (tests/test_regimes.py).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, driver_options, flag  # noqa: E402

from analysis import thickness  # noqa: E402
from catalog.study import records_only  # noqa: E402
from catalog.thickness_series import CSV, csv_text, series_cells  # noqa: E402

OPTIONS = (Option("check", flag, False, "write nothing; exit 1 when results/thickness/regime_map.csv is stale"),)


def main(argv):
    o = driver_options(argv, OPTIONS, "thickness_map.py")
    with records_only():
        cs = series_cells()
    text = csv_text(cs)
    old = open(CSV).read() if os.path.exists(CSV) else None
    if o.check:
        print("%s: %s" % (os.path.relpath(CSV, ROOT), "current" if old == text else "stale"))
        sys.exit(0 if old == text else 1)
    os.makedirs(os.path.dirname(CSV), exist_ok=True)
    with open(CSV + ".part", "w") as f:
        f.write(text)
    os.replace(CSV + ".part", CSV)
    print("wrote %s (%d cells)\n" % (os.path.relpath(CSV, ROOT), len(cs)))
    print("\n".join(thickness.cell_lines(cs)))


if __name__ == "__main__":
    main(sys.argv[1:])
