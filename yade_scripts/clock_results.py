"""Write the clock study's figure-ready tables from its records (docs/clocks.md): results/clocks.csv (one row per
thickness and packing: lambda, zeta_v by both readings and Eq. 16, the wave clock; study/clock_records.py) and
results/thickness/regime_map.csv (the thickness series' map per h/d and frequency; study/thickness_series.py),
and print the map's table.

Usage: /usr/bin/python3 yade_scripts/clock_results.py [check=1]
check=1 writes nothing and exits 1 when a file is not what the records give now (tests/analysis/test_clocks.py,
tests/analysis/test_regimes.py check the same). Reads the committed records (no YADE).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, driver_options, flag  # noqa: E402

from analysis import thickness  # noqa: E402
from study import clock_records  # noqa: E402
from study import thickness_series  # noqa: E402
from store.records import write_text  # noqa: E402
from study.entries import records_only  # noqa: E402

OPTIONS = (Option("check", flag, False, "write nothing; exit 1 when a file is stale"),)


def main(argv):
    o = driver_options(argv, OPTIONS, "clock_results.py")
    with records_only():
        clocks, cells = clock_records.csv_text(), thickness_series.series_cells()
    files = ((clock_records.CSV, clocks), (thickness_series.CSV, thickness_series.csv_text(cells)))
    if o.check:
        stale = [p for p, text in files if not (os.path.exists(p) and open(p).read() == text)]
        print("stale: %s" % (", ".join(os.path.relpath(p, ROOT) for p in stale) or "none"))
        sys.exit(1 if stale else 0)
    for path, text in files:
        print("wrote %s" % write_text(path, text, ROOT))
    print("\n" + "\n".join(thickness.cell_lines(cells)))


if __name__ == "__main__":
    main(sys.argv[1:])
