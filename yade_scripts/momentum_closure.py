"""Markdown table of how well Eq. 18 closes on the study's profiles (docs/results.md, "The momentum
balance"): per protocol and frequency (main packing, replicate 0, as Fig. 8), the time- and slab-averaged
|term| / (E/d) of the stress gradient, seepage and inertia before failure, the same of their sum (the
residual), and the residual over the largest term. A residual far below the terms says the recorded
profiles (Love-Weber sigma'_yy, grid pressure, slab velocities) balance as Eq. 18 says they must.

The window is Fig. 7's (analysis/momentum.py pre_failure_window): the PRE_FAILURE_CYCLES periods before
the first slip, or before the end of a run that does not fail, where a record keeps every profile (it
decimates the rest, store/records.py, and a time derivative across decimated rows aliases the cycle).

Usage: /usr/bin/python3 yade_scripts/momentum_closure.py [preset=small]

The table is reports/results.py closure_lines's (docs/results.md's generated block): printed here, written there.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, driver_options  # noqa: E402
from reports.results import closure_lines  # noqa: E402


def main(preset):
    print("\n".join(closure_lines(preset)))


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "momentum_closure.py").preset)
