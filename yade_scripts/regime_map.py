"""The regime map as probabilities: write results/<preset>/regimes.csv (one row per cyclic draw of the study,
replicates and comparisons included: analysis/regimes.py FIELDS) and regime_map.csv (per forcing, frequency
and mode: the draws, P and its 95 % Wilson interval, beside the paper's mode), and print the tables of
docs/results.md: P(mode) per protocol and frequency, the cost by table, the map beside the paper's, the
failures against the velocity threshold, the Mode I draws the stop rule ended in a slide, the run-throughs.

Usage: /usr/bin/python3 yade_scripts/regime_map.py [preset=paper] [out=results/<preset>/regimes.csv]
Reads the study's records (study/draws.py); no YADE. Seconds.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, ROOT, Option, driver_options  # noqa: E402

from analysis import regimes  # noqa: E402
from reports import map_tables  # noqa: E402
from study.draws import Missing, other_run_costs, regime_rows  # noqa: E402
from store.records import write_csv  # noqa: E402

OPTIONS = (PRESET, Option("out", str, None, "CSV path (default results/<preset>/regimes.csv)"))


def main(preset, out=None):
    rs = regime_rows(preset)
    out = out or os.path.join(ROOT, "results", preset, "regimes.csv")
    write_csv(out, regimes.FIELDS, rs)
    cells = os.path.join(os.path.dirname(out), "regime_map.csv")
    write_csv(cells, regimes.MAP_FIELDS, regimes.map_cells(rs))
    print("wrote %s (%d runs) and %s (the map beside the paper's)\n" % (os.path.relpath(out, ROOT), len(rs),
                                                                      os.path.relpath(cells, ROOT)))
    runs_s = sum(r["seconds"] for r in rs if r["seconds"] == r["seconds"])
    made = map_tables.start_makings(rs)
    holds_s = sum(v for _, v in made if v == v)
    print("cost: %.2f CPU-hours in %d cyclic runs (their own wall time) + %.2f in %d makings of %d shared starts (%d "
          "without a recorded cost)\n" % (runs_s / 3600, len(rs), holds_s / 3600, len(made), len({k for k, _ in made}),
                                           sum(v != v for _, v in made)))
    print("\n".join(map_tables.cost_lines(map_tables.cost_by_table(rs, other_run_costs(preset)))))
    print("\n".join(map_tables.probability_lines(rs)))
    print("\nthe map beside the paper's (draws: packings and replicates perturbed before their hold; nf: non-failure;"
          " P: of the paper's mode):\n")
    for lines in (map_tables.paper_map(rs), map_tables.threshold_sensitivity(rs), map_tables.stopped_in_slide(rs),
                  map_tables.shakedown(rs)):
        print("\n".join(lines))
    return rs


if __name__ == "__main__":
    o = driver_options(sys.argv[1:], OPTIONS, "regime_map.py")
    try:
        main(o.preset, o.out)
    except Missing as e:
        sys.exit("regime_map.py: %s" % e)
