"""The wet-dry delay over the draws (analysis/onset_delay.py): each failing draw's onset phase, dry against wet.

Prints per loads, wet pair and frequency: the dry and wet draws' onset phases (mean, sd), the delay wet - dry
[periods and ms] with a Welch 95 % interval where both sides have two draws or more; for each layer reference
its lag and the share of the base's swing it holds, and the delay left; the median max windowed rates (the
paper: the wet peak rate "reduced by fluid drag"). A second table times each draw by its burst, the peak |V| in
the failure window that crossed the threshold. Writes results/<preset>/onset_phase.csv (one row a draw, with
sigma'_n at the onset over sigma0: imposed, sigma_base; by each layer reference, sigma_mean and sigma_top),
which figures/fig_onset_delay.py draws.

Usage: /usr/bin/python3 yade_scripts/onset_delay.py [preset=paper]      (records; no YADE, seconds)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, ROOT, driver_options  # noqa: E402

from analysis import onset_delay as od  # noqa: E402
from study.draws import load, regime_rows  # noqa: E402
from store.records import write_csv  # noqa: E402


def main(preset):
    ps = []
    for r in od.draws(regime_rows(preset)):
        attrs, s, _ = load(os.path.join(ROOT, r["record"]))
        ps.append(od.phases(r, attrs, s))
    if not ps:
        sys.exit("onset_delay.py: no failing draw among the %s study's records" % preset)
    write_csv(os.path.join(ROOT, "results", preset, "onset_phase.csv"), od.FIELDS, ps)
    print("\n".join(od.table(ps)))
    print("\nthe same delays timed by each draw's burst (its peak |V| in the window that crossed the threshold):\n")
    print("\n".join(od.peak_table(ps)))


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "onset_delay.py").preset)
