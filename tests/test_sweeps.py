"""A study knows which of its jobs are done; reruns and SLURM arrays take only the rest; two processes
never write one run file; a run killed without a checkpoint starts again by itself."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from catalog.study import entries
from catalog.runfile import read_run
from tests.conftest import ROOT

ENV = dict(os.environ, OMP_NUM_THREADS="1")


def _table(work_dir, name, rows):
    runs = os.path.join(work_dir, name + "_runs")
    table = os.path.join(work_dir, name + ".table")
    common = "tiny %s %s" % (runs, os.path.join(work_dir, "packings"))
    with open(table, "w") as f:
        f.write("description config preset output.dir output.packing_dir forcing.cycles forcing.frequency\n")
        for desc, cycles, freq in rows:
            f.write("%s configs/dry_cyclic.toml %s %g %g\n" % (desc, common, cycles, freq))
    return table


def _run(table, line, wait=True):
    env = dict(ENV, YADE_BATCH="%s:%d" % (table, line))
    cmd = ["yade", "-n", "-x", "yade_scripts/run.py"]
    if not wait:
        return subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)


def test_status_and_slurm_array_list_only_unfinished_jobs(work_dir, tiny_packing):
    table = _table(work_dir, "sweep", [("a", 0.25, 1), ("b", 0.25, 2)])
    assert _run(table, 2).returncode == 0
    st = {e.description: e.status for e in entries([table], ROOT)}
    assert st == {"a": "complete", "b": "missing"}
    out = subprocess.run([sys.executable, "yade_scripts/slurm_array.py", table], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout
    assert out.startswith("#!/bin/bash") and "#SBATCH --array=3\n" in out      # a script, no YADE banner
    assert "YADE_BATCH=%s:$SLURM_ARRAY_TASK_ID" % table in out
    for word, said in (("time=2h", "time = '2h': expected a SLURM time"), ("--time", "unknown argument '--time'")):
        bad = subprocess.run([sys.executable, "yade_scripts/slurm_array.py", table, word], cwd=ROOT,
                             capture_output=True, text=True)
        assert bad.returncode != 0 and said in bad.stderr and "Traceback" not in bad.stderr
        assert len(bad.stderr.strip().splitlines()) == 1                                 # one line
    again = _run(table, 2)                     # rerunning a done job is a no-op that succeeds
    assert again.returncode == 0 and "is complete" in again.stdout


def test_a_second_process_on_a_live_run_is_refused_and_the_run_stays_whole(work_dir, tiny_packing):
    table = _table(work_dir, "lock", [("same", 6, 1)])
    first = _run(table, 2, wait=False)
    path = [e.run_file for e in entries([table], ROOT)][0]
    t0 = time.time()
    while not os.path.exists(path + ".lock") and time.time() - t0 < 120:
        time.sleep(0.05)
    second = _run(table, 2)
    assert second.returncode != 0 and "in use by" in second.stderr and "pid" in second.stderr
    assert first.wait(timeout=300) == 0
    attrs, s, _ = read_run(path)
    assert attrs["status"] == "complete" and np.all(np.diff(s["t"]) > 0)


def test_a_run_killed_without_checkpoint_starts_again_by_itself(work_dir, tiny_packing):
    table = _table(work_dir, "kill", [("k", 6, 1)])
    proc = _run(table, 2, wait=False)
    path = [e.run_file for e in entries([table], ROOT)][0]
    t0 = time.time()
    while not os.path.exists(path) and time.time() - t0 < 120:
        time.sleep(0.05)
    time.sleep(0.5)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert [e.status for e in entries([table], ROOT)] == ["dead"]
    out = _run(table, 2)
    assert out.returncode == 0 and "starting it again" in out.stdout
    assert read_run(path)[0]["status"] == "complete"


def test_run_study_runs_what_is_left_within_its_budget(work_dir, tiny_packing):
    table = _table(work_dir, "study", [("a", 0.25, 1), ("b", 0.25, 2)])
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
    from catalog.status import RunLock, run_status
    table = _table(work_dir, "busy", [("a", 0.25, 1), ("b", 0.25, 2)])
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
    import importlib
    from catalog.status import RunLock
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    run_study = importlib.import_module("run_study")
    table = _table(work_dir, "watch", [("a", 0.25, 1)])
    (a,) = (e.run_file for e in entries([table], ROOT))
    assert run_study.running_elsewhere([table], set()) == []
    os.makedirs(os.path.dirname(a), exist_ok=True)
    with RunLock(a):
        assert run_study.running_elsewhere([table], set()) == [a]
        assert run_study.running_elsewhere([table], {a}) == []            # the scheduler's own job
    with open(table, "a") as f:                                          # a row added: read again
        f.write("b configs/dry_cyclic.toml tiny %s %s 0.25 2\n" % (os.path.join(work_dir, "elsewhere_runs"),
                                                                      os.path.join(work_dir, "packings")))
    os.utime(table, (time.time() + 5, time.time() + 5))
    (b,) = (e.run_file for e in entries([table], ROOT) if e.description == "b")
    os.makedirs(os.path.dirname(b), exist_ok=True)
    with RunLock(b):
        assert run_study.running_elsewhere([table], set()) == [b]


def test_two_schedulers_filling_at_once_start_one_job(work_dir, monkeypatch):
    """jobs=1 in two run_study schedulers filling in the same instant, each job slow to take its run lock
    (YADE's start-up): exactly one job starts (the scheduling lock, then the wait for the job's lock)."""
    import importlib
    import threading
    import types
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    run_study = importlib.import_module("run_study")
    table = _table(work_dir, "race", [("a", 0.25, 1), ("b", 0.25, 2)])
    es = entries([table], ROOT)
    job = ("import os, sys, time; sys.path.insert(0, %r); from catalog.status import RunLock; time.sleep(1.0); "
           "os.makedirs(os.path.dirname(sys.argv[1]), exist_ok=True); lock = RunLock(sys.argv[1]).acquire(); "
           "time.sleep(3.0)" % ROOT)
    started = []
    monkeypatch.setattr(run_study, "launch", lambda e, line, pause_at: started.append(e.description) or
                        subprocess.Popen([sys.executable, "-c", job, e.run_file]))
    o = types.SimpleNamespace(jobs=1)
    go = threading.Barrier(2)

    def scheduler(e):
        running = {}
        go.wait()
        run_study.fill(o, [table], [(e, 0.0, None)], running, time.time() + 3600)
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
    import importlib
    import types
    from configs.cli import PAUSE_MARGIN_S
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    run_study = importlib.import_module("run_study")
    table = _table(work_dir, "pieces", [("long", 0.25, 1), ("short", 0.25, 2)])
    with open(table) as f:                       # a packing folder of its own: no other test makes its start
        text = f.read().replace(os.path.join(work_dir, "packings"), os.path.join(work_dir, "pieces_packings"))
    with open(table, "w") as f:
        f.write(text)
    es = {e.description: e for e in entries([table], ROOT)}
    started = []
    monkeypatch.setattr(run_study, "launch", lambda e, line, pause_at: started.append((e.description, pause_at))
                        or subprocess.Popen([sys.executable, "-c", "pass"]))
    t_end = time.time() + 3600
    made = es["long"].start_folder
    assert made is not None and es["long"].start_cpu_hours() > 0            # the table's start is not made yet
    prefix_h = es["long"].start_cpu_hours() * (1 + run_study.PACKING_OVER_START)
    # (pieces, hours the part before the first step takes on this machine (slowdown), jobs started); budget 1 h
    cases = ((False, 0.5, ["short"]), (True, 2.0, ["short"]), (True, 0.5, ["short", "long"]))
    for pieces, prefix_takes_h, want in cases:
        started.clear()
        todo = [(es["long"], 5.0, made), (es["short"], 0.5, None)]          # worst cases [h]: 5 over the budget
        running = {}
        o = types.SimpleNamespace(jobs=2, pieces=pieces, slowdown=prefix_takes_h / prefix_h)
        run_study.fill(o, [table], todo, running, t_end)
        for p in running:
            p.wait()
        assert [d for d, _ in started] == want
        assert all(abs(t - (t_end - PAUSE_MARGIN_S)) < 1e-6 for _, t in started)
        jobs = [(es["long"], 5.0, made), (es["short"], 0.5, None)]
        held = [e.description for e, _, _ in run_study.over_budget(jobs, 1.0, o)]
        assert held == ([] if "long" in want else ["long"])             # said at once: not started, not waiting
    # a job without a start from rest (a threshold ramp) is a piece if its packing fits, or once it has a
    # checkpoint (paused)
    ramp = types.SimpleNamespace(status="paused", run_file=os.path.join(work_dir, "pieces_ramp.h5"), start_folder=None,
                                 p=types.SimpleNamespace(preset="paper", wet=False))
    packing_h = run_study.PACKING_STEPS * run_study.step_ms("paper") / 3.6e6
    assert run_study._pausable(ramp, 1.1 * packing_h, 1.0) and not run_study._pausable(ramp, 0.9 * packing_h, 1.0)
    assert not run_study._pausable(ramp, 1.0, 1.1 / packing_h)          # slowdown scales the packing
    with open(ramp.run_file + ".ckpt.json", "w") as f:
        f.write('{"k": 1, "folder": "pieces_ramp.h5.ckpt-1"}')
    os.makedirs(ramp.run_file + ".ckpt-1", exist_ok=True)
    with open(os.path.join(ramp.run_file + ".ckpt-1", "state.json"), "w") as f:
        f.write('{"time": 2.5, "t_start": 0.5}')
    assert run_study._pausable(ramp, 0.9 * packing_h, 1.0)


def test_run_study_skips_a_job_another_scheduler_took_since_it_listed_it(work_dir, monkeypatch, capsys):
    """Two schedulers list the same rows at their start: when one comes to launch a row the other runs (or
    ran to completion) since, it skips it with a line saying so instead of launching a run its lock refuses."""
    import importlib
    import types
    from catalog.status import RunLock
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    run_study = importlib.import_module("run_study")
    table = _table(work_dir, "taken", [("a", 0.25, 1), ("b", 0.25, 2)])
    es = {e.description: e for e in entries([table], ROOT)}
    started = []
    monkeypatch.setattr(run_study, "launch", lambda e, line, pause_at: started.append(e.description)
                        or subprocess.Popen([sys.executable, "-c", "pass"]))
    os.makedirs(os.path.dirname(es["a"].run_file), exist_ok=True)
    todo = [(es["a"], 0.1, None), (es["b"], 0.1, None)]
    running = {}
    with RunLock(es["a"].run_file):                                     # "a" taken by another scheduler
        run_study.fill(types.SimpleNamespace(jobs=3, pieces=False, slowdown=1.0), [table], todo, running,
                       time.time() + 3600)
    for p in running:
        p.wait()
    assert started == ["b"] and "skip: taken.table:2 (a): running elsewhere" in capsys.readouterr().out


def test_run_study_finds_a_row_that_a_rewritten_table_moved(work_dir):
    """make_sweeps may rewrite a table while run_study works through it: a job runs the row it listed."""
    import importlib
    table = _table(work_dir, "moved", [("a", 0.25, 1), ("b", 0.25, 2)])
    e = {x.description: x for x in entries([table], ROOT)}
    head, ra, rb = open(table).read().splitlines()
    with open(table, "w") as f:
        f.write("\n".join([head, rb, ra]) + "\n")
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    run_study = importlib.import_module("run_study")
    assert run_study.current_line(e["a"]) == 3 and run_study.current_line(e["b"]) == 2
    with open(table, "w") as f:
        f.write("\n".join([head, rb]) + "\n")
    assert run_study.current_line(e["a"]) is None


def test_run_study_counts_a_live_run_of_another_table_in_its_run_folder(work_dir):
    """The cores are shared by every study: a live run of another table (another preset's run_study) in the
    same run folder counts against jobs=, a run lock nobody holds does not."""
    import importlib
    from catalog.status import RunLock
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    run_study = importlib.import_module("run_study")
    table = _table(work_dir, "shared", [("a", 0.25, 1)])
    folder = os.path.dirname(entries([table], ROOT)[0].run_file)
    other, stale = os.path.join(folder, "other_study_run.h5"), os.path.join(folder, "stale_run.h5")
    os.makedirs(folder, exist_ok=True)
    RunLock(stale).acquire().release()                        # a lock file left behind, nobody holds it
    assert run_study.running_elsewhere([table], set()) == []
    with RunLock(other):
        assert run_study.running_elsewhere([table], set()) == [other]
        assert run_study.running_elsewhere([table], {other}) == []


def test_run_study_mine_caps_its_own_jobs_below_jobs(work_dir, monkeypatch):
    """jobs=2 mine=1 with two jobs to run and free cores: one starts, the second core is left to another study."""
    import importlib
    import types
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    run_study = importlib.import_module("run_study")
    table = _table(work_dir, "mine", [("a", 0.25, 1), ("b", 0.25, 2)])
    started = []
    monkeypatch.setattr(run_study, "launch", lambda e, line, pause_at: started.append(e.description) or
                        subprocess.Popen([sys.executable, "-c", "pass"]))
    monkeypatch.setattr(run_study, "until_locked", lambda proc, e: proc.wait())
    running = {}
    todo = [(e, 0.0, None) for e in entries([table], ROOT)]
    run_study.fill(types.SimpleNamespace(jobs=2, mine=1), [table], todo, running, time.time() + 3600)
    assert started == ["a"] and len(todo) == 1
    run_study.fill(types.SimpleNamespace(jobs=2, mine=0), [table], todo, running, time.time() + 3600)
    assert started == ["a", "b"]


def test_replicate_rows_give_every_packing_its_draws():
    """make_sweeps replicate_all: 5 packings x 3 draws at each replicate frequency, dry and wet (i), the main
    packing's draw 0 left to the protocol tables; without it, the other packings and the main one's replicates."""
    import importlib
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    ms = importlib.import_module("make_sweeps")
    thr = {s: {"dry": 0.6, "wet": 0.6} for s in (2, 3, 4, 5, 6)}
    draws = lambda rows: {(r["description"].split("_s")[0], r["layer.seed"], r["start.replicate"],
                           r["forcing.frequency"]) for r in rows}
    every = ms.replicate_rows("small", thr, [2, 3, 4, 5, 6], 2, 0.02, every=True)
    got = draws(every)
    assert len(every) == len(got) == 14 * 2 * len(ms.REPLICATE_FREQS)
    assert ("dry", 2, 0, 1) not in got and ("wet_i", 6, 2, 1000) in got
    main_only = draws(ms.replicate_rows("small", thr, [2, 3, 4, 5, 6], 2, 0.02))
    assert {(s, k) for _, s, k, _ in main_only} == {(3, 0), (4, 0), (5, 0), (6, 0), (2, 1), (2, 2)}


def test_a_start_that_slides_at_the_mean_load_is_an_outcome_kept_by_its_record(work_dir, tiny_packing, monkeypatch):
    """A hold that cannot come to rest (start.max_hold_t0 below the at-rest window) slid at the mean load:
    the row ends with exit 0 and no cycle, is done ("mean-load slide", not a job left), is not held again,
    its hold's record keeps the outcome once the run files are gone, and the regime table counts it."""
    import importlib
    from catalog.study import MEAN_LOAD_SLIDE, TODO
    runs, packs = os.path.join(work_dir, "slid_runs"), os.path.join(work_dir, "packings")
    table, results = os.path.join(work_dir, "slid.table"), os.path.join(work_dir, "slid_results")
    with open(table, "w") as f:
        f.write("description config preset output.dir output.packing_dir forcing.frequency start.max_hold_t0\n")
        f.write("slid configs/dry_cyclic.toml tiny %s %s 10 500\n" % (runs, packs))
    first = _run(table, 2)
    assert first.returncode == 0 and "slid at the mean load" in first.stdout, first.stdout + first.stderr
    e = entries([table], ROOT, results)[0]
    assert e.status == MEAN_LOAD_SLIDE and e.status not in TODO and e.slid_source == e.hold_run
    assert not os.path.exists(e.run_file)                                      # no cycle ran
    again = _run(table, 2)                                                     # not held again
    assert again.returncode == 0 and "slid at the mean load" in again.stdout and "hold until at rest" not in again.stdout
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    collect = importlib.import_module("collect_results").collect
    assert collect(e, e.hold_run, e.hold_record, "start of slid") > 0
    os.remove(e.hold_run)                                                      # a fresh machine: the record only
    e = entries([table], ROOT, results)[0]
    assert e.status == MEAN_LOAD_SLIDE and e.slid_source == e.hold_record and e.source() is None
    from catalog.mean_load_slide import hold_summary
    m = hold_summary(e.hold_record)
    assert m["slid"] and not m["at_rest"] and m["sim_t0"] >= 500 and m["mode"] == MEAN_LOAD_SLIDE
    monkeypatch.setenv("GOUGE_TABLES", table)
    monkeypatch.setenv("GOUGE_RESULTS", results)
    monkeypatch.syspath_prepend(os.path.join(ROOT, "figures"))
    regimes = importlib.import_module("regimes")
    (row,) = regimes.rows("tiny")                                             # one draw, of that outcome
    assert row["mode"] == MEAN_LOAD_SLIDE and row["frequency"] == 10 and row["cycles"] == 0


def test_a_wet_jobs_worst_case_counts_a_wet_step(work_dir):
    """catalog.study: a wet row's worst case is WET_OVER_DRY times a dry row's per DEM step (a wet step is
    measured 1.38-1.40 x a dry one, docs/performance.md), so a scheduler's budget holds the wet runs too."""
    from catalog.study import WET_OVER_DRY, profile_ms
    table = os.path.join(work_dir, "wet_cost.table")
    common = "tiny %s %s 1 10" % (os.path.join(work_dir, "wet_cost_runs"), os.path.join(work_dir, "packings"))
    with open(table, "w") as f:
        f.write("description config preset output.dir output.packing_dir forcing.cycles forcing.frequency\n")
        f.write("dry configs/dry_cyclic.toml %s\nwet configs/wet_cyclic.toml %s\n" % (common, common))
    es = {e.description: e for e in entries([table], ROOT)}
    per_step = {k: (e.max_cpu_hours() - e.max_profiles() * profile_ms("tiny") / 3.6e6) / e.max_steps()
                for k, e in es.items()}                                     # CPU-h per DEM step
    assert es["wet"].p.wet and not es["dry"].p.wet
    assert per_step["wet"] / per_step["dry"] == pytest.approx(WET_OVER_DRY)


def test_run_study_sets_a_jobs_autogroup_and_says_why_when_it_cannot():
    """autogroup=N writes N to the launched job's /proc/<pid>/autogroup (its session's CPU share); a process
    that is gone gives a one-line reason instead; a value outside [-20, 19] is refused before any job."""
    import importlib
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    run_study = importlib.import_module("run_study")
    if not os.path.exists("/proc/self/autogroup"):
        pytest.skip("no autogroup scheduler on this kernel")
    proc = subprocess.Popen(["sleep", "30"], start_new_session=True)
    try:
        assert run_study.set_autogroup(proc.pid, 7) is None
        assert open("/proc/%d/autogroup" % proc.pid).read().split()[-1] == "7"
    finally:
        proc.kill()
        proc.wait()
    assert "not set to 7" in run_study.set_autogroup(proc.pid, 7)
    out = subprocess.run([sys.executable, os.path.join(ROOT, "yade_scripts", "run_study.py"), "preset=tiny",
                          "autogroup=-30", "plan=1"], capture_output=True, text=True)
    assert out.returncode != 0 and "autogroup" in (out.stderr + out.stdout)


def test_a_clock_time_means_its_next_occurrence():
    """bootstrap.clock: an HH:MM already passed today is the same time tomorrow (a session crossing
    midnight names its end), one still ahead is today's; an epoch time in the past is refused."""
    import time
    from bootstrap import clock
    earlier = time.localtime(time.time() - 120)
    ahead = clock("%02d:%02d" % (earlier.tm_hour, earlier.tm_min)) - time.time()
    soon = clock("%02d:%02d" % time.localtime(time.time() + 180)[3:5]) - time.time()
    assert 23 * 3600 < ahead < 24 * 3600 and 0 < soon < 240
    with pytest.raises(ValueError, match="lies in the past"):
        clock("1000")


def test_a_record_sampled_sparser_than_its_row_asks_is_undersampled_and_left_to_run(work_dir, tiny_packing,
                                                                                  monkeypatch):
    """catalog/study.py: a row whose record (or complete run file) samples sparser than the row's config
    asks now is "undersampled", a job left (TODO), its old record still what the figures draw; run again,
    the old run file goes to superseded/ and the collected record carries its cost; with the sampling
    unchanged a row is "recorded"."""
    import importlib
    import shutil
    from catalog import records
    from catalog.study import TODO
    runs, packs = os.path.join(work_dir, "sparse_runs"), os.path.join(work_dir, "packings")
    table, results = os.path.join(work_dir, "sparse.table"), os.path.join(work_dir, "sparse_results")

    def write(cap):
        with open(table, "w") as f:
            f.write("description config preset output.dir output.packing_dir forcing.frequency forcing.cycles "
                    "output.samples_per_period output.profiles_per_period output.max_sample_over_window\n")
            f.write("sparse configs/dry_cyclic.toml tiny %s %s 1 0.2 4 0 %g\n" % (runs, packs, cap))
    write(0.0)
    out = _run(table, 2)
    assert out.returncode == 0, out.stdout + out.stderr
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    collect = importlib.import_module("collect_results").collect
    e = entries([table], ROOT, results)[0]
    assert e.status == "complete" and collect(e) > 0
    assert entries([table], ROOT, results)[0].status == "recorded"
    write(0.3)                                     # the same run name (output.* is not physics), denser samples
    e = entries([table], ROOT, results)[0]
    assert e.status == "undersampled" and e.status in TODO and e.source() == e.record
    old = records.read_record(e.record)[0]
    shutil.copy(e.record, e.record + ".old")
    out = _run(table, 2)                           # run again: the old run file superseded, the new one dense
    assert out.returncode == 0 and "samples sparser than its config asks now: moved to" in out.stdout, out.stdout
    e = entries([table], ROOT, results)[0]
    assert e.status == "complete" and os.path.exists(os.path.join(runs, "superseded", e.name + ".1.h5"))
    collect(e)                                     # the record replaced; the old run's cost carried over
    new = records.read_record(e.record)[0]
    assert new["sample_dt"] < old["sample_dt"] and new["superseded_seconds"] == pytest.approx(old["wall_seconds"])
    assert old["start_state"] and new["superseded_makings"] == [[old["start_state"], old["hold_seconds"]]]
    collect(e)                                     # collected again (again=1): what it superseded stays
    again = records.read_record(e.record)[0]
    assert [again[k] for k in ("superseded_seconds", "superseded_makings")] == \
        [new[k] for k in ("superseded_seconds", "superseded_makings")]
    assert entries([table], ROOT, results)[0].status == "recorded"
    os.replace(e.record + ".old", e.record)        # a fresh machine with only the old record: left to run
    os.remove(e.run_file)
    e = entries([table], ROOT, results)[0]
    assert e.status == "undersampled" and e.time_left() == pytest.approx(e.p.ramp_time + e.p.duration)
    import catalog.study
    monkeypatch.setattr(catalog.study, "run_status", lambda path: "paused")    # its row running again, in pieces:
    e = entries([table], ROOT, results)[0]                                   # the old record is still drawn, as
    assert e.status == "paused" and e.source() == e.record and e.sparse_source()   # under-sampled


def test_ladder_rows_load_each_packing_from_its_own_threshold_and_ramps_name_their_replicate():
    """make_sweeps ladder: dry rows at LADDER_FREQS in LADDER's order (a table's lines stay put as draws join),
    trough margin above each packing's own continuous-sliding threshold; ladder_ramps: one dry threshold
    ramp per (packing, replicate) of LADDER_RAMPS, replicate kept."""
    import importlib
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    ms = importlib.import_module("make_sweeps")
    thr = {4: {"dry": 0.71, "wet": 0.66}, 5: {"dry": 0.7628, "wet": 0.70}}
    rows = ms.ladder_rows("small", thr, ((4, 0), (5, 0), (5, 1), (5, 2)), 0.02)
    assert [(r["layer.seed"], r["start.replicate"], r["forcing.frequency"]) for r in rows] == [
        (s, k, f) for s, k in ((4, 0), (5, 0), (5, 1), (5, 2)) for f in ms.LADDER_FREQS]   # in the given order
    assert rows[2]["forcing.mean_over_sigma0"] == rows[1]["forcing.mean_over_sigma0"]      # a draw: its packing's loads
    assert rows[2]["description"] != rows[1]["description"]
    for r in rows:
        trough = r["forcing.mean_over_sigma0"] - r["forcing.amplitude_over_sigma0"]
        assert abs(trough - (thr[r["layer.seed"]]["dry"] + 0.02)) < 1e-9 and r["config"].startswith("configs/dry_cyclic")
    ramps = ms.ladder_ramp_rows("small")
    assert {(r["layer.seed"], r["start.replicate"]) for r in ramps} == {
        (s, k) for s, reps in ms.LADDER_RAMPS.items() for k in reps}
    assert all(r["config"].startswith("configs/dry_threshold.toml") and r["start.replicate"] > 0 for r in ramps)


def test_ramp_rate_rows_are_the_threshold_ramps_slower_by_the_stated_factor():
    """make_sweeps ramprate: one dry threshold ramp per RAMP_RATE_PACKINGS, at the threshold config's rate over
    SLOWER, resolving to a run name of its own (not the threshold table's run of that packing)."""
    import importlib
    from catalog.naming import run_name
    from configs import load_params
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    ms = importlib.import_module("make_sweeps")
    files = [os.path.join(ROOT, "configs", "dry_threshold.toml"), os.path.join(ROOT, ms.PREP)]
    base = load_params(files, {"preset": "small"})
    rows = ms.ramp_rate_rows("small")
    assert [r["layer.seed"] for r in rows] == list(ms.RAMP_RATE_PACKINGS)
    for r in rows:
        assert abs(r["forcing.rate_over_sigma0"] * ms.SLOWER - base.forcing.rate_over_sigma0) < 1e-12
        keys = {k: v for k, v in r.items() if "." in k}
        slow = load_params(files, dict(keys, preset="small"))
        fast = load_params(files, {"preset": "small", "layer.seed": r["layer.seed"]})
        assert run_name(slow) != run_name(fast)


def test_shakedown_rows_run_the_cut_draws_through_as_the_study_rows_they_repeat():
    """make_sweeps shakedown: the SHAKEDOWN_CUT rows come last (the table's earlier lines stay put), without
    the stop rule, through the study row's whole duration (or SHAKEDOWN_CYCLES at SHAKEDOWN_FREQS), and
    otherwise the keys of the wet (i) study row or replicate they repeat (the same draw)."""
    import importlib
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    ms = importlib.import_module("make_sweeps")
    thr = {1: {"dry": 0.7184, "wet": 0.6686}, 2: {"dry": 0.7046, "wet": 0.7158}}
    rows = ms.shakedown_rows("paper", thr, [1, 2], 0.02)
    cut = rows[-len(ms.SHAKEDOWN_CUT):]
    _, p0 = ms.loads(thr[1], 0.02, ms.PAIRS["i"])
    for r, (f, k) in zip(cut, ms.SHAKEDOWN_CUT):
        study = ms.rows_for("paper", thr, "wet_cyclic.toml", 1, p0, ms.PAIRS["i"], (f,), "wet_i", replicate=k)[0]
        assert r["failure.stop_cycles"] == 0.0 and r["forcing.frequency"] == f and r["start.replicate"] == k
        want = ms.SHAKEDOWN_CYCLES if f in ms.SHAKEDOWN_FREQS else study["forcing.cycles"]
        assert r["forcing.cycles"] == want
        same = [key for key in study if "." in key and key not in ("forcing.cycles", "failure.stop_cycles")]
        assert all(r[key] == study[key] for key in same), [key for key in same if r[key] != study[key]]
    assert len({r["description"] for r in rows}) == len(rows)


def test_dt_check_rows_give_each_frequency_its_draws_at_every_step_the_study_does_not_use():
    """make_sweeps dtcheck: for each DT_CHECK_DRAWS frequency, replicates 0..n-1 at each DT_CHECK step other
    than the study's own for that frequency (issue 10: replicates at each step), at the study's dry loads."""
    import importlib
    sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
    ms = importlib.import_module("make_sweeps")
    thr = {1: {"dry": 0.7184, "wet": 0.6686}}
    rows = ms.dt_rows("paper", thr, 1, 0.02)
    for f, n in ms.DT_CHECK_DRAWS.items():
        mine = [r for r in rows if r["forcing.frequency"] == f]
        steps = {r["numerics.dt_over_tcrit"] for r in mine}
        assert len(steps) == len(ms.DT_CHECK) - 1 and steps < set(ms.DT_CHECK)   # the study's own step is its rows
        for dt in steps:
            assert sorted(r["start.replicate"] for r in mine if r["numerics.dt_over_tcrit"] == dt) == list(range(n))
    assert len({r["description"] for r in rows}) == len(rows)
    trough = thr[1]["dry"] + 0.02                                  # the margin above the sliding threshold
    assert all(abs(r["forcing.mean_over_sigma0"] - r["forcing.amplitude_over_sigma0"] - trough) < 1e-9 for r in rows)
