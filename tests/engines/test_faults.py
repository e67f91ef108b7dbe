"""Faults a run must survive: a full disk, damaged run files and checkpoints (one-line errors naming the
path, nothing already written lost)."""
import json
import os
import shutil
from collections import namedtuple

import pytest

from store.status import run_status
from store import runfile
from engines import checkpoint
from store.runfile import RunFileError, read_run
from tests.conftest import run_tiny


def test_full_disk_stops_the_run_with_a_one_line_error_and_keeps_what_was_written(work_dir, tiny_packing, monkeypatch):
    real = shutil.disk_usage
    calls = {"n": 0}

    def filling(path):                      # plenty of space for the first flushes, then a full disk
        calls["n"] += 1
        u = real(path)
        free = u.free if calls["n"] < 3 else 1e6
        return namedtuple("usage", "total used free")(u.total, u.used, free)

    run_tiny(work_dir, ["dry_cyclic.toml"], "full_disk_warm", forcing__cycles=0.25, forcing__frequency=10.0)  # the start
    monkeypatch.setattr(runfile.shutil, "disk_usage", filling)
    with pytest.raises(OSError, match="disk full.*free space"):
        run_tiny(work_dir, ["dry_cyclic.toml"], "full_disk", forcing__cycles=20.0, forcing__frequency=10.0)
    path = os.path.join(work_dir, "runs", "full_disk.h5")
    attrs, s, _ = read_run(path)                # readable, with the rows flushed before the disk filled
    assert len(s["t"]) >= 50 and attrs["status"] == "running"
    assert run_status(path) == "dead"            # the next sweep restarts or resumes it


def test_truncated_run_file_is_reported_with_its_path(work_dir, tiny_packing):
    _, path = run_tiny(work_dir, ["dry_cyclic.toml"], "to_truncate", forcing__cycles=1.0)
    with open(path, "r+b") as f:
        f.truncate(os.path.getsize(path) // 2)
    with pytest.raises(RunFileError, match=path):
        read_run(path)


def test_damaged_newest_checkpoint_falls_back_to_the_one_before(tmp_path):
    run = str(tmp_path / "r.h5")
    for k in (1, 2):
        d = tmp_path / ("r.h5.ckpt-%d" % k)
        d.mkdir()
        (d / "scene.yade.gz").write_bytes(b"scene %d" % k)
        state = dict(k=k, files={"scene.yade.gz": checkpoint._sha256(str(d / "scene.yade.gz"))})
        (d / "state.json").write_text(json.dumps(state))
    (tmp_path / "r.h5.ckpt.json").write_text(json.dumps(dict(k=2, folder="r.h5.ckpt-2")))
    said = []
    assert checkpoint.latest(run, said.append)[1]["k"] == 2 and said == []
    (tmp_path / "r.h5.ckpt-2" / "scene.yade.gz").write_bytes(b"scene 2 but cut")
    assert checkpoint.latest(run, said.append)[1]["k"] == 1                   # the fall-back is said, with why
    assert said == ["checkpoint 2 of r.h5 is damaged (scene.yade.gz fails its checksum): resuming from checkpoint 1 "
                    "instead"]
    (tmp_path / "r.h5.ckpt-1" / "state.json").write_text("{trunc")
    assert checkpoint.latest(run, said.append) is None                        # both: each one's damage named
    assert "both checkpoints of r.h5 are damaged (2: scene.yade.gz fails its checksum; 1: state.json is damaged" in said[-1]


def test_the_disk_check_is_sized_from_the_state_and_says_whether_a_rerun_resumes(tmp_path, monkeypatch):
    """The first checkpoint asks COEXIST x BYTES_PER_BODY per body (a tiny state: ~kB, not 50 MB); before any
    checkpoint the message says the rerun starts again, after one that it resumes from it."""
    import types
    from engines.yade_env import O
    O.reset()
    from yade import utils
    O.bodies.append([utils.sphere((0, 0, i), 0.5) for i in range(40)])
    ck = checkpoint.Checkpointer(str(tmp_path / "r.h5"))
    rf = types.SimpleNamespace(flush=lambda: None)
    need = checkpoint.COEXIST * checkpoint.BYTES_PER_BODY * 40
    monkeypatch.setattr(checkpoint.shutil, "disk_usage", lambda d: types.SimpleNamespace(free=need - 1))
    with pytest.raises(checkpoint.DiskFull, match="needs 0.12 MB.*starts again: no checkpoint was written yet"):
        ck.save(types.SimpleNamespace(runfile=rf))
    ck.k, ck._size = 3, 1e6
    with pytest.raises(checkpoint.DiskFull, match="needs 3 MB.*resumes from checkpoint 3"):
        ck.save(types.SimpleNamespace(runfile=rf))
    O.reset()
