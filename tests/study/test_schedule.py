"""The scheduler (study/schedule.py, yade_scripts/run_study.py): what is left, within a budget, one job per run."""
import os
import subprocess
import sys
import time

import pytest

from study.entries import entries
from tests.conftest import ROOT
from tests.study_helpers import ENV, tiny_table


def test_run_study_runs_what_is_left_within_its_budget(work_dir, tiny_packing):
    table = tiny_table(work_dir, "study", [("a", 0.25, 1), ("b", 0.25, 2)])
    cmd = [sys.executable, "yade_scripts/run_study.py", table]
    plan = subprocess.run(cmd + ["plan=1", "hours=0"], cwd=ROOT, env=ENV, capture_output=True, text=True)
    assert plan.returncode == 0 and plan.stdout.count("over the budget") == 2 and "2 jobs" in plan.stdout
    slow = subprocess.run(cmd + ["plan=1", "hours=1", "slowdown=1e9"], cwd=ROOT, env=ENV, capture_output=True, text=True)
    assert slow.returncode == 0 and slow.stdout.count("over the budget") == 2     # a slower machine: nothing fits
    past = subprocess.run(cmd + ["plan=1", "until=1000"], cwd=ROOT, env=ENV, capture_output=True, text=True)
    assert past.returncode != 0 and "until = '1000': lies in the past" in past.stderr
    held = subprocess.run(cmd + ["hours=1e-6", "poll=1"], cwd=ROOT, env=ENV, capture_output=True, text=True)
    assert held.stdout.count("over the budget") == 3 and "pieces=1 runs it" in held.stdout   # said at the start
    out = subprocess.run(cmd + ["jobs=2", "hours=1", "poll=1"], cwd=ROOT, env=ENV, capture_output=True, text=True)
    assert "2 jobs ran (0 failed)" in out.stdout, out.stdout + out.stderr
    es = entries([table], ROOT)
    assert {e.status for e in es} == {"complete"}      # both, sharing one start
    logs = [os.path.join(os.path.dirname(e.run_file), "logs", "study.%d.log" % e.line) for e in es]
    assert all("status complete" in open(f).read() for f in logs)     # each job's log beside its run file,
    assert not os.path.exists(os.path.join(ROOT, "runs", "logs", "study.2.log"))   # not in the repository's
    bad = subprocess.run(cmd + ["order=newest"], cwd=ROOT, env=ENV, capture_output=True, text=True)
    assert bad.returncode != 0 and "order = 'newest'" in bad.stderr


def test_run_study_counts_runs_already_running_elsewhere(work_dir, tiny_packing):
    """jobs=1 while one of the table's runs is held by another process: run_study waits and starts nothing."""
    from store.status import RunLock, run_status
    table = tiny_table(work_dir, "busy", [("a", 0.25, 1), ("b", 0.25, 2)])
    a, b = (e.run_file for e in entries([table], ROOT))
    cmd = [sys.executable, "yade_scripts/run_study.py", table, "jobs=1", "hours=1", "poll=0.5"]
    with RunLock(a):                                              # "a" runs elsewhere all along
        proc = subprocess.Popen(cmd, cwd=ROOT, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            time.sleep(8)
            assert proc.poll() is None and run_status(b) == "missing"   # waiting: the one core is taken
        finally:
            proc.terminate()
            out, _ = proc.communicate(timeout=60)
    assert "start:" not in out, out


def test_a_scheduler_sees_a_run_held_elsewhere_without_reading_every_row_again(work_dir):
    """running_elsewhere counts a run whose lock another process holds; it reads the tables' rows once (their
    run files), and again only after a table changes, so that a poll does not cost seconds of CPU."""
    from store.status import RunLock
    from study import schedule
    table = tiny_table(work_dir, "watch", [("a", 0.25, 1)])
    (a,) = (e.run_file for e in entries([table], ROOT))
    assert schedule.running_elsewhere([table], set()) == []
    os.makedirs(os.path.dirname(a), exist_ok=True)
    with RunLock(a):
        assert schedule.running_elsewhere([table], set()) == [a]
        assert schedule.running_elsewhere([table], {a}) == []            # the scheduler's own job
    with open(table, "a") as f:                                          # a row added: read again
        f.write("b configs/dry_cyclic.toml tiny %s %s 0.25 2\n" % (os.path.join(work_dir, "elsewhere_runs"),
                                                                      os.path.join(work_dir, "packings")))
    os.utime(table, (time.time() + 5, time.time() + 5))
    (b,) = (e.run_file for e in entries([table], ROOT) if e.description == "b")
    os.makedirs(os.path.dirname(b), exist_ok=True)
    with RunLock(b):
        assert schedule.running_elsewhere([table], set()) == [b]


def test_two_schedulers_filling_at_once_start_one_job(work_dir, monkeypatch):
    """jobs=1 in two run_study schedulers filling in the same instant, each job slow to take its run lock
    (YADE's start-up): exactly one job starts (the scheduling lock, then the wait for the job's lock)."""
    import threading
    import types
    from study import schedule
    table = tiny_table(work_dir, "race", [("a", 0.25, 1), ("b", 0.25, 2)])
    es = entries([table], ROOT)
    job = ("import os, sys, time; sys.path.insert(0, %r); from store.status import RunLock; time.sleep(1.0); "
           "os.makedirs(os.path.dirname(sys.argv[1]), exist_ok=True); lock = RunLock(sys.argv[1]).acquire(); "
           "time.sleep(3.0)" % ROOT)
    started = []
    monkeypatch.setattr(schedule, "launch", lambda e, line, pause_at: started.append(e.description) or
                        subprocess.Popen([sys.executable, "-c", job, e.run_file]))
    o = types.SimpleNamespace(jobs=1)
    go = threading.Barrier(2)

    def scheduler(e):
        running = {}
        go.wait()
        schedule.fill(o, [table], [(e, 0.0, None)], running, time.time() + 3600)
        for p in running:
            p.wait()
    threads = [threading.Thread(target=scheduler, args=(e,)) for e in es]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert len(started) == 1, started


def test_run_study_starts_a_piece_of_a_long_job_only_with_pieces_and_after_those_that_fit(work_dir, monkeypatch):
    """A job over the budget is started with pieces=1 alone, after the jobs that fit, and only if the part
    before its first step (its start from rest, maybe a packing: it cannot pause) ends within the budget;
    every job gets the budget's end less PAUSE_MARGIN_S as its pause deadline ($GOUGE_PAUSE_AT)."""
    import types
    from configs.cli import PAUSE_MARGIN_S
    from study import schedule
    table = tiny_table(work_dir, "pieces", [("long", 0.25, 1), ("short", 0.25, 2)])
    with open(table) as f:                       # a packing folder of its own: no other test makes its start
        text = f.read().replace(os.path.join(work_dir, "packings"), os.path.join(work_dir, "pieces_packings"))
    with open(table, "w") as f:
        f.write(text)
    es = {e.description: e for e in entries([table], ROOT)}
    started = []
    monkeypatch.setattr(schedule, "launch", lambda e, line, pause_at: started.append((e.description, pause_at))
                        or subprocess.Popen([sys.executable, "-c", "pass"]))
    t_end = time.time() + 3600
    made = es["long"].start_folder
    assert made is not None and es["long"].start_cpu_hours() > 0            # the table's start is not made yet
    prefix_h = es["long"].start_cpu_hours() * (1 + schedule.PACKING_OVER_START)
    # (pieces, hours the part before the first step takes on this machine (slowdown), jobs started); budget 1 h
    cases = ((False, 0.5, ["short"]), (True, 2.0, ["short"]), (True, 0.5, ["short", "long"]))
    for pieces, prefix_takes_h, want in cases:
        started.clear()
        todo = [(es["long"], 5.0, made), (es["short"], 0.5, None)]          # worst cases [h]: 5 over the budget
        running = {}
        o = types.SimpleNamespace(jobs=2, pieces=pieces, slowdown=prefix_takes_h / prefix_h)
        schedule.fill(o, [table], todo, running, t_end)
        for p in running:
            p.wait()
        assert [d for d, _ in started] == want
        assert all(abs(t - (t_end - PAUSE_MARGIN_S)) < 1e-6 for _, t in started)
        jobs = [(es["long"], 5.0, made), (es["short"], 0.5, None)]
        held = [e.description for e, _, _ in schedule.over_budget(jobs, 1.0, o)]
        assert held == ([] if "long" in want else ["long"])             # said at once: not started, not waiting
    # a job without a start from rest (a threshold ramp) is a piece if its packing fits, or once it has a
    # checkpoint (paused)
    ramp = types.SimpleNamespace(status="paused", run_file=os.path.join(work_dir, "pieces_ramp.h5"), start_folder=None,
                                 p=types.SimpleNamespace(preset="paper", wet=False))
    packing_h = schedule.PACKING_STEPS * schedule.step_ms("paper") / 3.6e6
    assert schedule.pausable(ramp, 1.1 * packing_h, 1.0) and not schedule.pausable(ramp, 0.9 * packing_h, 1.0)
    assert not schedule.pausable(ramp, 1.0, 1.1 / packing_h)          # slowdown scales the packing
    with open(ramp.run_file + ".ckpt.json", "w") as f:
        f.write('{"k": 1, "folder": "pieces_ramp.h5.ckpt-1"}')
    os.makedirs(ramp.run_file + ".ckpt-1", exist_ok=True)
    with open(os.path.join(ramp.run_file + ".ckpt-1", "state.json"), "w") as f:
        f.write('{"time": 2.5, "t_start": 0.5}')
    assert schedule.pausable(ramp, 0.9 * packing_h, 1.0)


def test_run_study_skips_a_job_another_scheduler_took_since_it_listed_it(work_dir, monkeypatch, capsys):
    """Two schedulers list the same rows at their start: when one comes to launch a row the other runs (or
    ran to completion) since, it skips it with a line saying so instead of launching a run its lock refuses."""
    import types
    from store.status import RunLock
    from study import schedule
    table = tiny_table(work_dir, "taken", [("a", 0.25, 1), ("b", 0.25, 2)])
    es = {e.description: e for e in entries([table], ROOT)}
    started = []
    monkeypatch.setattr(schedule, "launch", lambda e, line, pause_at: started.append(e.description)
                        or subprocess.Popen([sys.executable, "-c", "pass"]))
    os.makedirs(os.path.dirname(es["a"].run_file), exist_ok=True)
    todo = [(es["a"], 0.1, None), (es["b"], 0.1, None)]
    running = {}
    with RunLock(es["a"].run_file):                                     # "a" taken by another scheduler
        schedule.fill(types.SimpleNamespace(jobs=3, pieces=False, slowdown=1.0), [table], todo, running,
                       time.time() + 3600)
    for p in running:
        p.wait()
    assert started == ["b"] and "skip: taken.table:2 (a): running elsewhere" in capsys.readouterr().out


def test_run_study_finds_a_row_that_a_rewritten_table_moved(work_dir):
    """make_sweeps may rewrite a table while run_study works through it: a job runs the row it listed."""
    table = tiny_table(work_dir, "moved", [("a", 0.25, 1), ("b", 0.25, 2)])
    e = {x.description: x for x in entries([table], ROOT)}
    head, ra, rb = open(table).read().splitlines()
    with open(table, "w") as f:
        f.write("\n".join([head, rb, ra]) + "\n")
    from study import schedule
    assert schedule.current_line(e["a"]) == 3 and schedule.current_line(e["b"]) == 2
    with open(table, "w") as f:
        f.write("\n".join([head, rb]) + "\n")
    assert schedule.current_line(e["a"]) is None


def test_run_study_counts_a_live_run_of_another_table_in_its_run_folder(work_dir):
    """The cores are shared by every study: a live run of another table (another preset's run_study) in the
    same run folder counts against jobs=, a run lock nobody holds does not."""
    from store.status import RunLock
    from study import schedule
    table = tiny_table(work_dir, "shared", [("a", 0.25, 1)])
    folder = os.path.dirname(entries([table], ROOT)[0].run_file)
    other, stale = os.path.join(folder, "other_study_run.h5"), os.path.join(folder, "stale_run.h5")
    os.makedirs(folder, exist_ok=True)
    RunLock(stale).acquire().release()                        # a lock file left behind, nobody holds it
    assert schedule.running_elsewhere([table], set()) == []
    with RunLock(other):
        assert schedule.running_elsewhere([table], set()) == [other]
        assert schedule.running_elsewhere([table], {other}) == []


def test_run_study_mine_caps_its_own_jobs_below_jobs(work_dir, monkeypatch):
    """jobs=2 mine=1 with two jobs to run and free cores: one starts, the second core is left to another study."""
    import types
    from study import schedule
    table = tiny_table(work_dir, "mine", [("a", 0.25, 1), ("b", 0.25, 2)])
    started = []
    monkeypatch.setattr(schedule, "launch", lambda e, line, pause_at: started.append(e.description) or
                        subprocess.Popen([sys.executable, "-c", "pass"]))
    monkeypatch.setattr(schedule, "until_locked", lambda proc, e: proc.wait())
    running = {}
    todo = [(e, 0.0, None) for e in entries([table], ROOT)]
    schedule.fill(types.SimpleNamespace(jobs=2, mine=1), [table], todo, running, time.time() + 3600)
    assert started == ["a"] and len(todo) == 1
    schedule.fill(types.SimpleNamespace(jobs=2, mine=0), [table], todo, running, time.time() + 3600)
    assert started == ["a", "b"]


def test_run_study_sets_a_jobs_autogroup_and_says_why_when_it_cannot():
    """autogroup=N writes N to the launched job's /proc/<pid>/autogroup (its session's CPU share); a process
    that is gone gives a one-line reason instead; a value outside [-20, 19] is refused before any job."""
    from study import schedule
    out = subprocess.run([sys.executable, os.path.join(ROOT, "yade_scripts", "run_study.py"), "preset=tiny",
                          "autogroup=-30", "plan=1"], capture_output=True, text=True)
    assert out.returncode != 0 and "autogroup" in (out.stderr + out.stdout)     # refused on any kernel
    gone = subprocess.Popen(["true"])
    gone.wait()
    assert schedule.set_autogroup(gone.pid, 7) is not None                     # a process that is gone: a reason
    if not os.path.exists("/proc/self/autogroup"):
        pytest.skip("no autogroup scheduler on this kernel: the write itself is not tested here")
    proc = subprocess.Popen(["sleep", "30"], start_new_session=True)
    try:
        assert schedule.set_autogroup(proc.pid, 7) is None
        assert open("/proc/%d/autogroup" % proc.pid).read().split()[-1] == "7"
    finally:
        proc.kill()
        proc.wait()
    assert "not set to 7" in schedule.set_autogroup(proc.pid, 7)
    out = subprocess.run([sys.executable, os.path.join(ROOT, "yade_scripts", "run_study.py"), "preset=tiny",
                          "autogroup=-30", "plan=1"], capture_output=True, text=True)
    assert out.returncode != 0 and "autogroup" in (out.stderr + out.stdout)
