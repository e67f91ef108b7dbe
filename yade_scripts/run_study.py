"""Run what is left of a study, across its tables, a few jobs at a time, within a wall-clock budget.

Usage: /usr/bin/python3 yade_scripts/run_study.py preset=paper [jobs=2] [mine=1] [hours=2.5 | until=HH:MM]
           [slowdown=1] [order=cost] [pieces=0] [only=<description>] [autogroup=-5] [plan=1]
       /usr/bin/python3 yade_scripts/run_study.py configs/sweeps/paper_dry.table configs/sweeps/paper_tau0.table
The jobs are the dead, failed and missing lines of the tables (catalog/study.py TODO), each run as
yade-batch would run it (``YADE_BATCH=<table>:<line> yade -n -x yade_scripts/run.py``, one OpenMP thread,
log in logs/<table>.<line>.log beside its run file: runs/logs for the studies), so a recorded or complete
run is skipped and a dead one resumes.
A job is started only if its worst case (no early stop: ``Entry.max_cpu_hours``: catalog/study.py) ends
within ``hours`` of the start (or by ``until``), so a session's runs finish inside it (on a slower machine,
``slowdown`` scales the worst cases: docs/performance.md, "This machine"). Every job is given the end
of the budget less PAUSE_MARGIN_S (configs/cli.py) as its pause deadline ($GOUGE_PAUSE_AT,
engines/checkpoint.py): one that runs slower than its worst case checkpoints and pauses instead of being
killed with the session. ``pieces=1`` also starts the jobs that do not fit, once none that fits is left
for a free core, if the part before their first step (start from rest, maybe packing) fits or they have a
checkpoint (``_pausable``): each runs until the deadline, pauses, and the next session's run_study resumes
it where it stopped (its worst case shrinks by what its checkpoint holds), so a run longer than any
session is done over several. Two jobs that need the same start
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
import contextlib
import fcntl
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, clock, driver_options, flag, positive, preset  # noqa: E402
from catalog.status import checkpoint_progress, live_runs, lock_holder, run_status  # noqa: E402
from configs.cli import PAUSE_ENV, PAUSE_MARGIN_S  # noqa: E402
from catalog.study import TODO, entries, step_ms, table_lines, tables_of  # noqa: E402


ORDERS = ("cost", "long", "table")
LAUNCH_WAIT_S = 120.0   # s a launched job may take to hold its run lock (YADE's start-up: ~5 s here)
PACKING_OVER_START = 3.2   # a packing's steps over a start's (paper: ~290 k against ~90 k, docs/performance.md)
PACKING_STEPS = 2.9e5      # DEM steps of a granfrix paper packing (docs/performance.md, "granfrix packing")


def _nice(text):
    n = int(text)
    if not -20 <= n <= 19:
        raise ValueError("expected a nice value in [-20, 19]")
    return n


def _order(text):
    if text not in ORDERS:
        raise ValueError("expected one of %s" % (ORDERS,))
    return text


OPTIONS = (Option("preset", preset, None, "every table of this preset's study (repeatable)", repeat=True),
           Option("jobs", int, 2, "jobs at once (one core each), counting live runs in the tables' run folders"),
           Option("mine", int, 0, "at most this many of those jobs this scheduler's own (0: all jobs): two studies "
                  "sharing the cores, e.g. mine=1 for one, mine=0 for the other"),
           Option("hours", float, 2.5, "wall-clock budget: a job starts only if its worst case ends within it"),
           Option("until", clock, None, "HH:MM (its next occurrence) by which every job must end (instead of hours)"),
           Option("slowdown", positive, 1.0, "this machine's ms/step over catalog/study.py STEP_MS (benchmarks/"
                  "step_cost.py against docs/performance.md): the worst cases are scaled by it"),
           Option("order", _order, "cost", "cost: cheapest first; long: dearest first; table: the tables' order"),
           Option("pieces", flag, False, "also start jobs that do not fit, to pause at the budget's end and resume "
                  "in the next session (after those that fit)"),
           Option("only", str, None, "run only the line with this description (repeatable)", repeat=True),
           Option("autogroup", _nice, None, "nice value [-20, 19] of each job's autogroup (Linux, /proc/<pid>/"
                  "autogroup; below 0 needs root): e.g. -5 so that work beside the study takes its CPU from neither"),
           Option("poll", float, 30.0, "seconds between looks at the jobs (reading every run's status takes ~1 s)"),
           Option("plan", flag, False, "print the jobs that would run, and exit"))


def jobs_left(tables):
    """[(entry, worst-case hours, its start's state folder or None)] of the lines left to run."""
    out, starts = [], set()
    for e in entries(tables, ROOT):
        if e.status in TODO:
            out.append((e, e.max_cpu_hours(starts), e.start_folder))
    return out


_WATCHED = {}


def watched(tables):
    """(run files, their folders) of the tables' rows, read again only when a table changes (its mtime):
    reading every row's status (config, record check) takes seconds per poll over a study's tables."""
    key = tuple((t, os.path.getmtime(t)) for t in tables)
    if key not in _WATCHED:
        runs = [e.run_file for e in entries(tables, ROOT)]
        _WATCHED.clear()
        _WATCHED[key] = runs, sorted({os.path.dirname(r) for r in runs})
    return _WATCHED[key]


def running_elsewhere(tables, mine):
    """Live runs other than this scheduler's in the folders the tables' runs go to: any table's, any
    preset's, ad-hoc ones (they share the cores), plus the tables' own runs wherever they are (a run making
    its start state holds its lock before its run file exists)."""
    runs, folders = watched(tables)
    live = {r for folder in folders for r in live_runs(folder)}
    live |= {r for r in runs if lock_holder(r)}
    return sorted(live - set(mine))


@contextlib.contextmanager
def scheduling():
    """One run_study at a time counts the running jobs and launches (runs/.run_study.lock, fcntl): two that
    polled in the same second would each see a free core and both start a job."""
    path = os.path.join(ROOT, "runs", ".run_study.lock")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "a") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def until_locked(proc, e, timeout=LAUNCH_WAIT_S):
    """Wait until the launched job holds its run lock (so other schedulers count it) or has ended."""
    t = time.time()
    while proc.poll() is None and lock_holder(e.run_file) is None and time.time() - t < timeout:
        time.sleep(0.2)


def _unmade(start):
    return start is not None and not os.path.exists(start)


def _pausable(e, left_h, slowdown):
    """A job may run as a piece if what it does before its first step, which cannot pause (its start from
    rest and maybe its packing), ends within left_h [h]: a session's end would lose it. A made start proves
    its packing exists; an unmade one is given PACKING_OVER_START more for a packing that may be missing. A
    job without a start from rest (thresholds, ramp starts) does at most its packing before its first step
    (PACKING_STEPS at the preset's step cost); one with a checkpoint to resume from (a paused or dead run) is
    past its first step."""
    if e.status in ("paused", "dead") and checkpoint_progress(e.run_file) > 0:
        return True
    if e.start_folder is None:
        return PACKING_STEPS * step_ms(e.p.preset, e.p.wet) / 3.6e6 * slowdown <= left_h
    return e.start_cpu_hours() * slowdown * (1.0 + PACKING_OVER_START) <= left_h


def over_budget(todo, hours, o):
    """The jobs of ``todo`` that cannot start within ``hours`` [h] left: worst case longer and, with
    ``o.pieces``, not pausable either (said at once, so a job held back is not mistaken for one waiting)."""
    return [j for j in todo if j[1] > hours and not (o.pieces and _pausable(j[0], hours, o.slowdown))]


def current_line(e):
    """The line of e's table that holds e's row now (a table rewritten since the jobs were listed moves its
    rows: make_sweeps), or None if the row is gone."""
    return next((i for i, row in table_lines(e.table) if row == e.row), None)


def launch(e, line, pause_at):
    stem = os.path.splitext(os.path.basename(e.table))[0]
    log = os.path.join(os.path.dirname(e.run_file), "logs", "%s.%d.log" % (stem, line))   # beside the run files
    os.makedirs(os.path.dirname(log), exist_ok=True)
    env = dict(os.environ, YADE_BATCH="%s:%d" % (e.table, line), OMP_NUM_THREADS="1", DISPLAY="")
    env[PAUSE_ENV] = "%.0f" % pause_at
    with open(log, "w") as f:
        # a session of its own: Linux's autogroup scheduler shares the CPU between sessions, so jobs of one
        # session would split one share against another session's job (docs/performance.md)
        return subprocess.Popen(["yade", "-n", "-x", os.path.join(ROOT, "yade_scripts", "run.py")], cwd=ROOT,
                                env=env, stdout=f, stderr=subprocess.STDOUT, start_new_session=True)


def set_autogroup(pid, nice):
    """Give the autogroup (the session) of process pid the nice value ``nice``: Linux's autogroup scheduler
    shares the CPU between sessions, so this, not ``nice``, sets a job's share against other sessions'
    work (docs/performance.md). Returns None, or a one-line reason it could not."""
    try:
        with open("/proc/%d/autogroup" % pid, "w") as f:
            f.write("%d" % nice)
    except OSError as e:
        return "autogroup of %d not set to %d: %s" % (pid, nice, e.strerror or e)
    return None


def fill(o, tables, todo, running, t_end):
    """Start jobs from ``todo`` while fewer than o.jobs run here and elsewhere, and fewer than o.mine here
    (under the scheduling lock);
    returns the number running elsewhere."""
    with scheduling():
        return _fill(o, tables, todo, running, t_end)


def _fill(o, tables, todo, running, t_end):
    busy = {start for _, start in running.values() if _unmade(start)}   # a start being made
    others = len(running_elsewhere(tables, {e.run_file for e, _ in running.values()}))
    mine = getattr(o, "mine", 0) or o.jobs
    while len(running) + others < o.jobs and len(running) < mine and t_end - time.time() > 2 * PAUSE_MARGIN_S:
        left_h = (t_end - time.time()) / 3600    # (a job's pause deadline, t_end - PAUSE_MARGIN_S, lies ahead)
        free = [j for j in todo if not (_unmade(j[2]) and j[2] in busy)]
        pick = next((j for j in free if j[1] <= left_h), None)
        if pick is None and getattr(o, "pieces", False):
            pick = next((j for j in free if _pausable(j[0], left_h, o.slowdown)), None)   # a piece: pauses at the deadline
        if pick is None:
            break
        todo.remove(pick)
        e, h, start = pick
        line = current_line(e)
        if line is None:
            print("%s skip: %s:%d (%s): the table no longer has this row" % (
                time.strftime("%H:%M"), os.path.basename(e.table), e.line, e.description), flush=True)
            continue
        now = run_status(e.run_file)
        if now in ("running", "complete"):      # another scheduler took it since this one listed its jobs
            print("%s skip: %s:%d (%s): %s elsewhere" % (time.strftime("%H:%M"), os.path.basename(e.table),
                                                       e.line, e.description, now), flush=True)
            continue
        proc = launch(e, line, t_end - PAUSE_MARGIN_S)
        if getattr(o, "autogroup", None) is not None:
            why = set_autogroup(proc.pid, o.autogroup)
            if why:
                print("%s %s" % (time.strftime("%H:%M"), why), flush=True)
        running[proc] = (e, start)
        busy.add(start)
        print("%s start: %s:%d (%s), at most %.2f h%s" % (time.strftime("%H:%M"), os.path.basename(e.table),
                                                         line, e.description, h, "" if h <= left_h else
                                                         ": a piece, pausing at the deadline"), flush=True)
        until_locked(proc, e)
    return others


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
