"""Run locks and status: a live run holds its file, a dead one is told apart (store/status.py)."""
import os
import subprocess
import sys

import h5py
import pytest

from store.status import RunLock, RunLocked, lock_holder, run_status


def _hold(path, seconds):
    """A second process that holds the run lock of path for seconds (once it says so)."""
    code = ("import sys, time; sys.path.insert(0, %r); from store.status import RunLock; "
            "RunLock(%r).acquire(); print('held', flush=True); time.sleep(%g)" % (os.getcwd(), path, seconds))
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "held"
    return proc


def test_a_live_run_holds_its_file_and_a_dead_one_is_told_apart(tmp_path):
    path = str(tmp_path / "run.h5")
    with h5py.File(path, "w") as f:
        f.attrs["status"] = "running"
    proc = _hold(path, 30)
    try:
        assert run_status(path) == "running" and "pid %d" % proc.pid in lock_holder(path)
        with pytest.raises(RunLocked, match="pid %d" % proc.pid):
            RunLock(path).acquire()
    finally:
        proc.kill()
        proc.wait()
    assert run_status(path) == "dead" and lock_holder(path) is None
    with RunLock(path):                                        # free again once its holder died
        pass
