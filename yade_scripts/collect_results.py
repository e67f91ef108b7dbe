"""Write the figure-ready record (results/<preset>/<run name>.h5) of every complete run of a study's tables.

Usage: /usr/bin/python3 yade_scripts/collect_results.py configs/sweeps/paper_dry.table [...]
       /usr/bin/python3 yade_scripts/collect_results.py preset=paper [again=1]
again=1 rewrites the records whose run file is still here (after a change of analysis/summary.py). A record
that was under-sampled (study/entries.py) is replaced by its row's new run, keeping the old run's wall
time as ``superseded_seconds`` and its start's making as ``superseded_makings`` (yade_scripts/regime_map.py counts
both in the row's cost); collected again, a record keeps them.
Each record (store/records.py) holds the run's attributes and provenance, its summary
(analysis.summary.summarize on the full-resolution run) and its decimated series and profiles, with a
checksum. A row whose start from rest slid at the mean load (status "mean-load slide") has no run of its
own: the hold's run file is recorded instead, once for every row on it (study/mean_load_slide.py).
Commit results/ after it: what is recorded is never run again. No YADE is started.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, flag, driver_options, preset  # noqa: E402

from study.collect import collect  # noqa: E402
from study.entries import MEAN_LOAD_SLIDE, entries, tables_of  # noqa: E402

OPTIONS = (Option("preset", preset, None, "every table of this preset's study (repeatable)", repeat=True),
           Option("again", flag, False, "rewrite the records whose run file is still here"))


def main(argv):
    o = driver_options(argv, OPTIONS, "collect_results.py", tables=True)
    tables = tables_of(o.tables, o.preset, ROOT)
    if not tables:
        sys.exit(__doc__)
    again = o.again
    n, done = 0, set()
    for e in entries(tables, ROOT, os.environ.get("GOUGE_RESULTS")):   # $GOUGE_RESULTS: records elsewhere (tests)
        if e.name in done:
            continue
        done.add(e.name)
        if e.status == "complete" or (again and e.status == "recorded" and os.path.exists(e.run_file)):
            size = collect(e)
            print("recorded %s (%.0f kB)" % (os.path.relpath(e.record, ROOT), size / 1e3))
            n += 1
        elif e.status == MEAN_LOAD_SLIDE and e.slid_source == e.hold_run and e.hold_record not in done:
            done.add(e.hold_record)
            size = collect(e, e.hold_run, e.hold_record, "start of %s: slid at the mean load" % e.description)
            print("recorded %s (%.0f kB; the start slid at the mean load)" % (os.path.relpath(e.hold_record, ROOT), size / 1e3))
            n += 1
    print("%d new records" % n)


if __name__ == "__main__":
    main(sys.argv[1:])
