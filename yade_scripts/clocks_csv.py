"""Write results/clocks.csv from the clock study's records (catalog/clock_records.py): one row per thickness
and packing, lambda (48 d), zeta_v by both readings and Eq. 16, the wave clock where measured.

Usage: /usr/bin/python3 yade_scripts/clocks_csv.py [check=1]
check=1 writes nothing and exits 1 when the file is not what the records give now (tests/test_clocks.py).
Reads the records (no YADE).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, driver_options, flag  # noqa: E402

from catalog.clock_records import CSV, csv_text  # noqa: E402
from catalog.study import records_only  # noqa: E402

OPTIONS = (Option("check", flag, False, "write nothing; exit 1 when results/clocks.csv is stale"),)


def main(argv):
    o = driver_options(argv, OPTIONS, "clocks_csv.py")
    with records_only():
        text = csv_text()
    old = open(CSV).read() if os.path.exists(CSV) else None
    if o.check:
        print("%s: %s" % (os.path.relpath(CSV, ROOT), "current" if old == text else "stale"))
        sys.exit(0 if old == text else 1)
    with open(CSV + ".part", "w") as f:
        f.write(text)
    os.replace(CSV + ".part", CSV)
    print("wrote %s (%d rows)" % (os.path.relpath(CSV, ROOT), text.count("\n") - 1))


if __name__ == "__main__":
    main(sys.argv[1:])
