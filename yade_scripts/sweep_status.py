"""Where a study stands: each job of its tables recorded, complete, running, dead, failed or missing; what
to run next. Reads results/ (the committed records) as well as runs/, so it works on any machine.

Usage: /usr/bin/python3 yade_scripts/sweep_status.py configs/sweeps/paper_dry.table [...]
       /usr/bin/python3 yade_scripts/sweep_status.py preset=paper        # every table of the study
Prints one line per job (table line, description, status, run name) and per table the yade-batch
command for the jobs left (paused, dead, failed, missing: a paused or dead run resumes from its checkpoint,
whose share of the run is shown, or starts again; live ones are never listed) with the worst-case CPU time
of the jobs left, and the collect command for complete runs without a record. A row whose start slid at the mean load ("mean-load slide") is done:
that is its draw's outcome (study/mean_load_slide.py).
No YADE is started.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, driver_options, flag, preset  # noqa: E402

from study.entries import DAMAGED, MEAN_LOAD_SLIDE, TODO, entries, profile_ms, step_ms, tables_of  # noqa: E402

OPTIONS = (Option("preset", preset, None, "every table of this preset's study (repeatable)", repeat=True),
           Option("dirty", flag, False, "list the records made by code no commit holds (git_commit +dirty)"))


def main(argv):
    o = driver_options(argv, OPTIONS, "sweep_status.py", tables=True)
    tables = tables_of(o.tables, o.preset, ROOT)
    if not tables:
        sys.exit(__doc__)
    total, starts, left_h = {}, set(), 0.0
    for table in tables:
        rows = entries([table], ROOT, os.environ.get("GOUGE_RESULTS"))   # $GOUGE_RESULTS: records elsewhere (tests)
        for e in rows:
            status = e.status
            if status in ("dead", "paused") and e.progress() > 0:
                status += " %.0f%%" % (100 * e.progress())     # what its checkpoint holds: it resumes there
            print("%4d %-24s %-15s %s" % (e.line, e.description, status, e.name))
            if e.error:
                print("      " + e.error)
            total[e.status] = total.get(e.status, 0) + 1
        todo = [str(e.line) for e in rows if e.status in TODO]
        done = sum(e.status in ("recorded", MEAN_LOAD_SLIDE) for e in rows)
        rel = os.path.relpath(table, ROOT)
        print("%s: %d/%d done (recorded, or their start slid at the mean load), %d complete to collect, %d running, "
              "%d to run" % (rel, done, len(rows), sum(e.status == "complete" for e in rows),
                 sum(e.status == "running" for e in rows), len(todo)))
        cost = sum(e.max_cpu_hours(starts) for e in rows if e.status in TODO)
        left_h += cost
        if todo:
            print("  at most %.1f CPU-h left (%g ms/step dry, %g wet, %g ms/profile, no early stop; shared starts "
                  "counted once)" % (cost, step_ms(rows[0].p.preset), step_ms(rows[0].p.preset, wet=True),
                                     profile_ms(rows[0].p.preset)))
            print("  run: yade-batch -j 2 --lines %s --log 'runs/logs/%s.%%.log' %s yade_scripts/run.py"
                  % (",".join(todo), os.path.splitext(os.path.basename(table))[0], rel))
        dirty = [e for e in rows if e.dirty]
        if dirty:
            print("  %d records made by code no commit holds (git_commit +dirty; records made since keep the diff)%s"
                  % (len(dirty), ":" if o.dirty else ": dirty=1 lists them"))
            for e in dirty if o.dirty else ():
                print("    %d %s" % (e.line, os.path.relpath(e.record, ROOT)))
        damaged = [os.path.relpath(e.record, ROOT) for e in rows if e.status == DAMAGED]
        if damaged:
            print("  restore (damaged records are never run again): git checkout -- %s" % " ".join(damaged))
        if any(e.status == "complete" or (e.slid_source and e.slid_source == e.hold_run) for e in rows):
            print("  collect: /usr/bin/python3 yade_scripts/collect_results.py %s" % rel)
    print("all: " + ", ".join("%s %d" % kv for kv in sorted(total.items())))
    print("at most %.1f CPU-h left (study/entries.py STEP_MS, WET_OVER_DRY, PROFILE_MS; a failing cyclic run "
          "stops earlier)" % left_h)


if __name__ == "__main__":
    main(sys.argv[1:])
