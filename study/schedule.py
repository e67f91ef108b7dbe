"""Scheduling a study's jobs on a machine's cores within a wall-clock budget (the library of
yade_scripts/run_study.py, whose docstring gives the rules): which jobs are left and what each costs at
most, which fit the budget, which may run as a piece that pauses at the deadline, and launching one as
yade-batch would (``YADE_BATCH=<table>:<line> yade -n -x yade_scripts/run.py``). No YADE is started here.
"""
import contextlib
import fcntl
import os
import subprocess
import time

from store.status import checkpoint_progress, live_runs, lock_holder, run_status
from study.entries import TODO, entries, step_ms
from configs import ROOT
from configs.cli import PAUSE_ENV, PAUSE_MARGIN_S
from configs.tables import table_lines

ORDERS = ("cost", "long", "table")
LAUNCH_WAIT_S = 120.0   # s a launched job may take to hold its run lock (YADE's start-up: ~5 s here)
PACKING_OVER_START = 3.2   # a packing's steps over a start's (paper: ~290 k against ~90 k, docs/performance.md)
PACKING_STEPS = 2.9e5      # DEM steps of a granfrix paper packing (docs/performance.md, "granfrix packing")


def parse_nice(text):
    n = int(text)
    if not -20 <= n <= 19:
        raise ValueError("expected a nice value in [-20, 19]")
    return n


def parse_order(text):
    if text not in ORDERS:
        raise ValueError("expected one of %s" % (ORDERS,))
    return text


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


def pausable(e, left_h, slowdown):
    """A job may run as a piece if what it does before its first step, which cannot pause (its start from
    rest and maybe its packing), ends within left_h [h]: the allocation's end would lose it. A made start proves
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
    return [j for j in todo if j[1] > hours and not (o.pieces and pausable(j[0], hours, o.slowdown))]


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
            pick = next((j for j in free if pausable(j[0], left_h, o.slowdown)), None)   # a piece: pauses at the deadline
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


