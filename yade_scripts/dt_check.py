"""The time-step check (issue: the largest dt whose outcome statistics match the smallest step's).

Reads the study's cyclic runs (records or complete run files, every table of the preset: the study's
0.15 t_crit rows, configs/sweeps/<preset>_dtcheck.table at 0.075 and 0.3, and the replicates) and, per
protocol, frequency and packing where more than one dt ran, prints per dt (the draws: replicates): the draws, their modes, and mean ±
standard deviation of the onset [t0], the max windowed slip rate [V*] and phi_f. A dt *matches* the
smallest one when every mode's Wilson 95 % interval overlaps the smallest dt's and the means of onset,
max rate and phi_f lie within the smallest dt's mean ± 2 standard errors of the pair (at least one draw
each; with one draw, the spread of the other). The verdict is the largest matching dt.

Usage: /usr/bin/python3 yade_scripts/dt_check.py [preset=paper]

The table is reports/results.py dt_check_lines's (docs/results.md's generated block): printed here, written there.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, driver_options  # noqa: E402
from reports.results import dt_check_lines  # noqa: E402


def main(preset):
    print("\n".join(dt_check_lines(preset)))


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "dt_check.py").preset)
