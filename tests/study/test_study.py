"""A study's runs and where each stands (study/entries.py, store/status.py, yade_scripts/sweep_status.py)."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from study.entries import entries
from store.runfile import read_run
from tests.conftest import ROOT
from tests.study_helpers import ENV, run_line, tiny_table


def test_status_and_slurm_array_list_only_unfinished_jobs(work_dir, tiny_packing):
    table = tiny_table(work_dir, "sweep", [("a", 0.25, 1), ("b", 0.25, 2)])
    assert run_line(table, 2).returncode == 0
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
    again = run_line(table, 2)                     # rerunning a done job is a no-op that succeeds
    assert again.returncode == 0 and "is complete" in again.stdout


def test_a_second_process_on_a_live_run_is_refused_and_the_run_stays_whole(work_dir, tiny_packing):
    table = tiny_table(work_dir, "lock", [("same", 6, 1)])
    first = run_line(table, 2, wait=False)
    path = [e.run_file for e in entries([table], ROOT)][0]
    t0 = time.time()
    while not os.path.exists(path + ".lock") and time.time() - t0 < 120:
        time.sleep(0.05)
    second = run_line(table, 2)
    assert second.returncode != 0 and "in use by" in second.stderr and "pid" in second.stderr
    assert first.wait(timeout=300) == 0
    attrs, s, _ = read_run(path)
    assert attrs["status"] == "complete" and np.all(np.diff(s["t"]) > 0)


def test_a_run_killed_without_checkpoint_starts_again_by_itself(work_dir, tiny_packing):
    table = tiny_table(work_dir, "kill", [("k", 6, 1)])
    proc = run_line(table, 2, wait=False)
    path = [e.run_file for e in entries([table], ROOT)][0]
    t0 = time.time()
    while not os.path.exists(path) and time.time() - t0 < 120:
        time.sleep(0.05)
    time.sleep(0.5)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert [e.status for e in entries([table], ROOT)] == ["dead"]
    out = run_line(table, 2)
    assert out.returncode == 0 and "starting it again" in out.stdout
    assert "dead: its last status 'running', no process holds it" in out.stdout       # not "unfinished (running)"
    assert read_run(path)[0]["status"] == "complete"


def test_a_start_that_slides_at_the_mean_load_is_an_outcome_kept_by_its_record(work_dir, tiny_packing, monkeypatch):
    """A hold that cannot come to rest (start.max_hold_t0 below the at-rest window) slid at the mean load:
    the row ends with exit 0 and no cycle, is done ("mean-load slide", not a job left), is not held again,
    its hold's record keeps the outcome once the run files are gone, and the regime table counts it."""
    from study.entries import MEAN_LOAD_SLIDE, TODO
    runs, packs = os.path.join(work_dir, "slid_runs"), os.path.join(work_dir, "packings")
    table, results = os.path.join(work_dir, "slid.table"), os.path.join(work_dir, "slid_results")
    with open(table, "w") as f:
        f.write("description config preset output.dir output.packing_dir forcing.frequency start.max_hold_t0\n")
        f.write("slid configs/dry_cyclic.toml tiny %s %s 10 500\n" % (runs, packs))
    first = run_line(table, 2)
    assert first.returncode == 0 and "slid at the mean load" in first.stdout, first.stdout + first.stderr
    e = entries([table], ROOT, results)[0]
    assert e.status == MEAN_LOAD_SLIDE and e.status not in TODO and e.slid_source == e.hold_run
    assert not os.path.exists(e.run_file)                                      # no cycle ran
    again = run_line(table, 2)                                                     # not held again
    assert again.returncode == 0 and "slid at the mean load" in again.stdout and "hold until at rest" not in again.stdout
    from study.collect import collect
    assert collect(e, e.hold_run, e.hold_record, "start of slid") > 0
    os.remove(e.hold_run)                                                      # a fresh machine: the record only
    e = entries([table], ROOT, results)[0]
    assert e.status == MEAN_LOAD_SLIDE and e.slid_source == e.hold_record and e.source() is None
    from study.mean_load_slide import hold_summary
    m = hold_summary(e.hold_record)
    assert m["slid"] and not m["at_rest"] and m["sim_t0"] >= 500 and m["mode"] == MEAN_LOAD_SLIDE
    monkeypatch.setenv("GOUGE_TABLES", table)
    monkeypatch.setenv("GOUGE_RESULTS", results)
    from study.draws import regime_rows
    (row,) = regime_rows("tiny")                                             # one draw, of that outcome
    assert row["mode"] == MEAN_LOAD_SLIDE and row["frequency"] == 10 and row["cycles"] == 0


def test_a_wet_jobs_worst_case_counts_a_wet_step(work_dir):
    """study.entries: a wet row's worst case is WET_OVER_DRY times a dry row's per DEM step (a wet step is
    measured 1.38-1.40 x a dry one, docs/performance.md), so a scheduler's budget holds the wet runs too."""
    from study.entries import WET_OVER_DRY, profile_ms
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


def test_a_record_sampled_sparser_than_its_row_asks_is_undersampled_and_left_to_run(work_dir, tiny_packing,
                                                                                  monkeypatch):
    """study/entries.py: a row whose record (or complete run file) samples sparser than the row's config
    asks now is "undersampled", a job left (TODO), its old record still what the figures draw; run again,
    the old run file goes to superseded/ and the collected record carries its cost; with the sampling
    unchanged a row is "recorded"."""
    import shutil
    from store import records
    from study.entries import TODO
    runs, packs = os.path.join(work_dir, "sparse_runs"), os.path.join(work_dir, "packings")
    table, results = os.path.join(work_dir, "sparse.table"), os.path.join(work_dir, "sparse_results")

    def write(cap):
        with open(table, "w") as f:
            f.write("description config preset output.dir output.packing_dir forcing.frequency forcing.cycles "
                    "output.samples_per_period output.profiles_per_period output.max_sample_over_window\n")
            f.write("sparse configs/dry_cyclic.toml tiny %s %s 1 0.2 4 0 %g\n" % (runs, packs, cap))
    write(0.0)
    out = run_line(table, 2)
    assert out.returncode == 0, out.stdout + out.stderr
    from study.collect import collect
    e = entries([table], ROOT, results)[0]
    assert e.status == "complete" and collect(e) > 0
    assert entries([table], ROOT, results)[0].status == "recorded"
    write(0.3)                                     # the same run name (output.* is not physics), denser samples
    e = entries([table], ROOT, results)[0]
    assert e.status == "undersampled" and e.status in TODO and e.source() == e.record
    old = records.read_record(e.record)[0]
    shutil.copy(e.record, e.record + ".old")
    out = run_line(table, 2)                           # run again: the old run file superseded, the new one dense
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
    import study.entries
    monkeypatch.setattr(study.entries, "run_status", lambda path: "paused")    # its row running again, in pieces:
    e = entries([table], ROOT, results)[0]                                   # the old record is still drawn, as
    assert e.status == "paused" and e.source() == e.record and e.sparse_source()   # under-sampled


def test_a_damaged_record_is_restored_from_git_not_run_again(work_dir, tiny_packing, tmp_path):
    """A record that fails its checksum is status DAMAGED: not among the lines sweep_status offers to run (a
    paper row is hours), and the command it prints restores it from git."""
    from study.entries import DAMAGED, TODO
    table = tiny_table(work_dir, "damaged", [("d", 1, 1)])
    results = str(tmp_path / "results")
    e = entries([table], ROOT, results)[0]
    os.makedirs(os.path.dirname(e.record))
    with open(e.record, "wb") as f:
        f.write(b"not a record")
    assert entries([table], ROOT, results)[0].status == DAMAGED and DAMAGED not in TODO
    out = subprocess.run([sys.executable, "yade_scripts/sweep_status.py", table], cwd=ROOT, capture_output=True,
                         text=True, env=dict(ENV, GOUGE_RESULTS=results))
    assert out.returncode == 0 and "--lines" not in out.stdout
    assert "restore (damaged records are never run again): git checkout -- " in out.stdout


def test_a_fresh_clone_has_the_folder_the_batch_logs_go_to():
    """README's yade-batch lines log into runs/logs/, and yade-batch waits for ever when the folder is missing:
    the repository carries it (runs/logs/.keep; its logs are ignored)."""
    tracked = subprocess.run(["git", "-C", ROOT, "ls-files", "runs"], capture_output=True, text=True).stdout.split()
    assert tracked == ["runs/logs/.keep"]
    ignored = subprocess.run(["git", "-C", ROOT, "check-ignore", "runs/logs/x.1.log", "runs/x.h5"],
                             capture_output=True, text=True).stdout.split()
    assert ignored == ["runs/logs/x.1.log", "runs/x.h5"]


def test_a_run_file_under_another_rows_name_is_that_rows_error_not_its_run(work_dir, tiny_packing, tmp_path):
    """A run file copied to the path another row names (a tiny run given the name of an unrecorded row) is not
    called complete, drawn or collected: its status says it holds another run, naming both."""
    import shutil
    from study.entries import MISMATCH
    table = tiny_table(work_dir, "mismatch", [("a", 0.25, 1), ("b", 0.25, 2)])
    a, b = entries([table], ROOT, str(tmp_path))
    assert run_line(table, 2).returncode == 0
    shutil.copy(a.run_file, b.run_file)                 # row a's run under row b's name
    a, b = entries([table], ROOT, str(tmp_path))
    assert a.status == "complete" and b.status == MISMATCH and b.source() is None
    assert "holds a run of preset tiny, physics %s" % a.name.rsplit("_", 1)[1] in b.error and ":3 asks" in b.error
    from study.draws import index
    os.environ["GOUGE_TABLES"] = table
    try:
        assert [d.path for d in index("tiny")] == [a.run_file]    # the figures draw row a only
    finally:
        del os.environ["GOUGE_TABLES"]
    out = subprocess.run([sys.executable, "yade_scripts/collect_results.py", table], cwd=ROOT, capture_output=True,
                         text=True, env=dict(ENV, GOUGE_RESULTS=str(tmp_path)))
    assert out.returncode == 0 and "1 new records" in out.stdout                   # row a's, not b's
    assert os.listdir(os.path.join(str(tmp_path), "tiny")) == [os.path.basename(a.record)]


def test_the_docs_bound_is_a_fresh_clones(work_dir, tiny_packing, monkeypatch, tmp_path):
    """Under records_only() (the docs' generated blocks) a dead run's checkpoint on this machine does not
    shorten the bound: the block a clone writes is the block committed."""
    import study.entries
    from study.entries import records_only
    table = tiny_table(work_dir, "fresh", [("f", 1, 1)])
    monkeypatch.setattr(study.entries, "run_status", lambda path: "dead")
    monkeypatch.setattr(study.entries, "checkpoint_progress", lambda path: 0.5 * e.p.duration)
    e = entries([table], ROOT, str(tmp_path / "results"))[0]
    whole = e.p.ramp_time + e.p.duration
    assert e.status == "dead" and e.time_left() == pytest.approx(whole - 0.5 * e.p.duration)
    with records_only():
        assert e.time_left() == pytest.approx(whole)
