"""Run files: appended in chunks, readable without a clean finish, never overwritten by accident."""
import numpy as np
import pytest

from store.runfile import RunFile, read_run


def test_unfinished_file_keeps_flushed_rows_and_refuses_overwrite(tmp_path):
    path = str(tmp_path / "r.h5")
    rf = RunFile(path, {"config": {"a": 1}}, flush_rows=10)
    for k in range(25):
        rf.append("series", {"t": k * 0.1, "v": np.sin(k)})
    # no finish(): as after a SIGKILL, only the two flushed chunks (20 rows) are on disk
    attrs, s, _ = read_run(path)
    assert attrs["status"] == "running" and attrs["config"] == {"a": 1}
    assert len(s["t"]) == 20 and s["t"][-1] == pytest.approx(1.9)
    with pytest.raises(FileExistsError, match="overwrite"):
        RunFile(path, {})
    RunFile(path, {}, overwrite=True)
    assert read_run(path)[1] == {}
