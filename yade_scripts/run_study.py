"""Run what is left of a study, across its tables, a few jobs at a time, within a wall-clock budget.

Usage: /usr/bin/python3 yade_scripts/run_study.py preset=paper [jobs=2] [mine=1] [hours=2.5 | until=HH:MM]
           [slowdown=1] [order=cost] [pieces=0] [only=<description>] [autogroup=-5] [plan=1]
       /usr/bin/python3 yade_scripts/run_study.py configs/sweeps/paper_dry.table configs/sweeps/paper_tau0.table
The jobs are the dead, failed and missing lines of the tables (study/entries.py TODO), each run as
yade-batch would run it (``YADE_BATCH=<table>:<line> yade -n -x yade_scripts/run.py``, one OpenMP thread,
log in logs/<table>.<line>.log beside its run file: runs/logs for the studies), so a recorded or complete
run is skipped and a dead one resumes.
A job is started only if its worst case (no early stop: ``Entry.max_cpu_hours``: study/entries.py) ends
within ``hours`` of the start (or by ``until``), so the runs finish inside the budget (on a slower machine,
``slowdown`` scales the worst cases: docs/performance.md, "This machine"). Every job is given the end
of the budget less PAUSE_MARGIN_S (configs/cli.py) as its pause deadline ($GOUGE_PAUSE_AT,
engines/checkpoint.py): one that runs slower than its worst case checkpoints and pauses instead of being
killed when the allocation ends. ``pieces=1`` also starts the jobs that do not fit, once none that fits is left
for a free core, if the part before their first step (start from rest, maybe packing) fits or they have a
checkpoint (``_pausable``): each runs until the deadline, pauses, and the next run_study resumes
it where it stopped (its worst case shrinks by what its checkpoint holds), so a run longer than any
allocation is done over several. Two jobs that need the same start
from rest that is not made yet never run at once (one would wait on the other's lock). ``order=cost``
starts the cheapest first, ``order=long`` the dearest first (fills a budget best: the short jobs fill the gaps
the long ones leave), ``order=table`` keeps the tables' order. ``only=<description>`` (repeatable, the table's
description column, e.g. ``only=wet_i_s1_r0_f1``) runs those lines only. ``autogroup=-5`` raises each
job's CPU share over other sessions' work (set_autogroup). ``plan=1`` prints the jobs and exits.
``jobs`` counts the live runs already running elsewhere in the tables' run folders (another run_study of
any preset, yade-batch, a killed run_study's orphans, an ad-hoc run), so a second run_study never
oversubscribes the cores; ``mine=N`` caps this scheduler's own jobs, so that two studies share the cores
(``mine=1`` for one, the other fills the rest). Counting and launching hold runs/.run_study.lock, and a
launched job is waited for until it holds its run lock. Needs no YADE itself;
collect the records afterwards (yade_scripts/collect_results.py).
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, clock, driver_options, flag, positive, preset  # noqa: E402
from study.schedule import fill, jobs_left, over_budget, parse_nice, parse_order  # noqa: E402
from store.status import run_status  # noqa: E402
from study.entries import tables_of  # noqa: E402


OPTIONS = (Option("preset", preset, None, "every table of this preset's study (repeatable)", repeat=True),
           Option("jobs", int, 2, "jobs at once (one core each), counting live runs in the tables' run folders"),
           Option("mine", int, 0, "at most this many of those jobs this scheduler's own (0: all jobs): two studies "
                  "sharing the cores, e.g. mine=1 for one, mine=0 for the other"),
           Option("hours", float, 2.5, "wall-clock budget: a job starts only if its worst case ends within it"),
           Option("until", clock, None, "HH:MM (its next occurrence) by which every job must end (instead of hours)"),
           Option("slowdown", positive, 1.0, "this machine's ms/step over study/entries.py STEP_MS (benchmarks/"
                  "step_cost.py against docs/performance.md): the worst cases are scaled by it"),
           Option("order", parse_order, "cost", "cost: cheapest first; long: dearest first; table: the tables' order"),
           Option("pieces", flag, False, "also start jobs that do not fit, to pause at the budget's end and resume "
                  "in the next run (after those that fit)"),
           Option("only", str, None, "run only the line with this description (repeatable)", repeat=True),
           Option("autogroup", parse_nice, None, "nice value [-20, 19] of each job's autogroup (Linux, /proc/<pid>/"
                  "autogroup; below 0 needs root): e.g. -5 so that work beside the study takes its CPU from neither"),
           Option("poll", float, 30.0, "seconds between looks at the jobs (reading every run's status takes ~1 s)"),
           Option("plan", flag, False, "print the jobs that would run, and exit"))


def main(argv):
    o = driver_options(argv, OPTIONS, "run_study.py", tables=True)
    tables = tables_of(o.tables, o.preset, ROOT)
    if not tables:
        sys.exit(__doc__)
    todo = [(e, h * o.slowdown, start) for e, h, start in jobs_left(tables)]
    hours = (o.until - time.time()) / 3600 if o.until else o.hours
    if o.only:
        unknown = sorted(set(o.only) - {e.description for e, _, _ in todo})
        if unknown:
            sys.exit("run_study.py: only=%s: no line left to run has this description" % ",".join(unknown))
        todo = [j for j in todo if j[0].description in o.only]
    if o.order != "table":
        todo.sort(key=lambda j: j[1], reverse=o.order == "long")
    if o.plan:
        held = {id(e) for e, _, _ in over_budget(todo, hours, o)}
        for e, h, _ in todo:
            print("%-28s %4d %-26s at most %5.2f h%s" % (os.path.basename(e.table), e.line, e.description, h,
                                                          "" if h <= hours else "  (over the budget: not started)"
                                                          if id(e) in held else "  (over the budget: a piece)"))
        print("%d jobs, at most %.1f CPU-h" % (len(todo), sum(h for _, h, _ in todo)))
        return
    t_end = o.until or time.time() + o.hours * 3600
    for e, h, _ in over_budget(todo, hours, o):
        print("%s over the budget: %s:%d (%s), at most %.3g h > %.3g h left: not started%s" % (
            time.strftime("%H:%M"), os.path.basename(e.table), e.line, e.description, h, hours,
            "" if o.pieces else " (pieces=1 runs it as a piece, pausing at the deadline)"), flush=True)
    running, done = {}, []
    while todo or running:
        for p in [p for p in running if p.poll() is not None]:
            e, _ = running.pop(p)
            done.append((e, p.returncode))
            print("%s %s: %s:%d (%s), exit %d" % (time.strftime("%H:%M"), "paused" if run_status(e.run_file)
                                                  == "paused" else "done", os.path.basename(e.table), e.line,
                                                  e.description, p.returncode), flush=True)
        others = fill(o, tables, todo, running, t_end) if len(running) < o.jobs and todo else 0
        if not running and not others:
            break
        time.sleep(o.poll)
    print("%d jobs ran (%d failed); %d not started (over the budget): yade_scripts/sweep_status.py says what "
          "is left" % (len(done), sum(rc != 0 for _, rc in done), len(todo)))


if __name__ == "__main__":
    main(sys.argv[1:])
