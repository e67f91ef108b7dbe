"""Markdown tables of the quasi-static thresholds over packings (docs/results.md, "Layer and thresholds"):
per preparation choice (prep.kind, layer.walls, grains.restitution_match), protocol and simulated ramp rate, phi0, the first
slip and the onset of continuous sliding (sigma'_n/sigma0, analysis/thresholds.py), the porosity at
sliding, and the slips that arrested before it, as mean +- std over packings, then one row per packing.

Usage: /usr/bin/python3 yade_scripts/thresholds_table.py [preset=small]   (reads the study's threshold tables:
configs/sweeps/<preset>_thresholds.table and <preset>_prepcompare.table, records first, else run files)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, driver_options  # noqa: E402
from reports.results import threshold_lines  # noqa: E402


def main(preset):
    print("\n".join(threshold_lines(preset)))


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "thresholds_table.py").preset)
