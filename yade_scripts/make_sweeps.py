"""Write the yade-batch tables of a preset's study, with each packing's loads set from its own thresholds.

The rows and their rules: study/sweeps.py.

Usage: /usr/bin/python3 yade_scripts/make_sweeps.py preset=paper [packings=1,2,3] [replicates=2] [margin=0.02]
           [replicate_all=1] [write=dry,wet_i,...]
Writes configs/sweeps/<preset>_<table>.table for each of TABLES (``write=``: those only; the main packing is
the first of ``packings``). Needs no YADE. Then: yade_scripts/sweep_status.py preset=<preset>.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, ROOT, Option, driver_options, flag, integers  # noqa: E402

from study.sweeps import LADDER, PAIRS, PREP, TABLES, table_names, loads, study_tables, thresholds  # noqa: E402
from configs import ConfigError  # noqa: E402
from configs.tables import write_table  # noqa: E402


OPTIONS = (PRESET,
           Option("packings", integers, [1, 2, 3], "packing seeds; the first is the main one"),
           Option("replicates", int, 2, "perturbed draws of the main packing (start.replicate 1..n)"),
           Option("margin", float, 0.02, "sigma0 between the peak load and the packing's threshold"),
           Option("replicate_all", flag, False, "the replicates 1..n of every packing, not only of the main one"),
           Option("write", table_names, None, "comma-separated tables to write (default: all); "
                  "the others are left as they are"))


def main(argv):
    o = driver_options(argv, OPTIONS, "make_sweeps.py")
    preset, margin, packs, n_rep = o.preset, o.margin, o.packings, o.replicates
    thr, missing = thresholds(preset)
    thr = {seed: v for (seed, prep), v in thr.items() if prep == PREP and "dry" in v and "wet" in v}
    ladder = sorted({s for s, _ in LADDER}) if "ladder" in (o.write or TABLES) else []
    lacking = [s for s in packs + ladder if s not in thr]
    if lacking:
        sys.exit("no dry and wet continuous-sliding thresholds for packings %s of preset %s (%s): run "
                 "configs/sweeps/%s_thresholds.table first" % (lacking, preset, "; ".join(missing) or "not in the table", preset))
    try:
        tables = study_tables(preset, thr, packs, n_rep, margin, o.replicate_all, o.write)
    except ConfigError as e:
        sys.exit(str(e))
    out = os.path.join(ROOT, "configs", "sweeps")
    for stem, (rows, header) in tables.items():          # every row validated above: nothing half-written
        print(write_table(os.path.join(out, "%s_%s.table" % (preset, stem)), rows, header, ROOT))
    for seed in packs:
        print("packing %d: thresholds dry %.4f wet %.4f -> dry mean %.4f, wet P0 %.4f (pair i)"
              % ((seed, thr[seed]["dry"], thr[seed]["wet"]) + loads(thr[seed], margin, PAIRS["i"])))


if __name__ == "__main__":
    main(sys.argv[1:])
