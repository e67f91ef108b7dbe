"""Figure-ready records: round trip, decimation, refusal of damage (store/records.py)."""
import os
import subprocess

import numpy as np
import pytest

from store import records


def test_records_round_trip_decimate_and_refuse_damage(tmp_path):
    n = 20000
    t = np.linspace(0, 1, n)
    v = np.sin(40 * t) * 1e-3
    v[12345] = 5.0                                             # the peak survives decimation
    series = dict(t=t, vx_top=v, phi=0.18 + 1e-3 * t, x_top=np.cumsum(v) * 1e-4)
    profiles = dict(t=t[::10], vx=np.ones((n // 10, 7)))
    attrs = dict(config={"a.b": 1, "output.name": "r"}, t0=1.0, status="complete")
    path = str(tmp_path / "paper" / "r.npz")
    size = records.write_record(path, attrs, series, profiles, {"mode": "I", "vmax": 5.0})
    assert size < 300e3
    a, s, p = records.read_record(path)
    assert a["summary"]["mode"] == "I" and a["config"]["a.b"] == 1
    assert len(s["t"]) <= records.MAX_SERIES + 2 and np.max(s["vx_top"]) == pytest.approx(5.0)
    assert len(p["t"]) <= records.MAX_PROFILES + 1 and s["t"].dtype == np.float64
    # a cyclic run keeps every profile of the PRE_FAILURE_CYCLES periods before its onset (Figs. 7-8), at 20
    # a period; at 100 a period, PRE_FAILURE_PER_PERIOD of them
    for every, kept in ((50, "all"), (10, records.PRE_FAILURE_CYCLES * records.PRE_FAILURE_PER_PERIOD)):
        prof = dict(t=t[::every], vx=np.ones((len(t[::every]), 7)))
        cyc = records.write_record(str(tmp_path / "paper" / "c.npz"), dict(attrs, period=0.05), series, prof,
                                   {"mode": "I", "vmax": 5.0, "t_fail": 0.6})
        _, _, pc = records.read_record(str(tmp_path / "paper" / "c.npz"))
        window = (prof["t"] >= 0.6 - records.PRE_FAILURE_CYCLES * 0.05) & (prof["t"] <= 0.6)
        inside = np.isin(prof["t"][window], pc["t"])
        if kept == "all":
            assert inside.all() and window.sum() >= 3 * 20 and cyc < 300e3
        else:
            assert kept <= inside.sum() < 0.5 * window.sum() and cyc < 300e3   # the cap, and the decimation's rows
    z = dict(np.load(path))                                     # a changed value: the checksum refuses it
    z["series/phi"] = z["series/phi"] + np.float32(0.01)
    np.savez_compressed(path[:-4] + "_x.npz", **z)
    os.replace(path[:-4] + "_x.npz", path)
    with pytest.raises(records.RecordError, match="checksum"):
        records.read_record(path)
    with open(path, "r+b") as f:                                # overwritten bytes: unreadable, path named
        f.seek(0)
        f.write(b"\0" * 64)
    with pytest.raises(records.RecordError, match=path):
        records.read_record(path)


def test_a_run_from_uncommitted_code_keeps_the_diff_that_leads_back_to_it(tmp_path):
    """store/runfile.py code_provenance: a clean work tree gives its commit alone; one with uncommitted changes
    to tracked files gives commit+dirty, the files, and the diff itself, which diff_of reads back."""
    from store.runfile import code_provenance, diff_of
    repo = str(tmp_path)
    git = ["git", "-C", repo, "-c", "user.email=t@t", "-c", "user.name=t"]
    subprocess.run(["git", "init", "-q", repo], check=True)
    (tmp_path / "a.py").write_text("x = 1\n")
    subprocess.run(git + ["add", "a.py"], check=True)
    subprocess.run(git + ["commit", "-qm", "a"], check=True)
    clean = code_provenance(repo)
    assert not clean["git_commit"].endswith("+dirty") and "git_diff" not in clean and diff_of(clean) == b""
    (tmp_path / "a.py").write_text("x = 2\n")
    (tmp_path / "untracked.py").write_text("y = 0\n")          # untracked files are not the code that ran
    dirty = code_provenance(repo)
    assert dirty["git_commit"] == clean["git_commit"] + "+dirty" and dirty["git_dirty_files"] == ["a.py"]
    assert b"-x = 1\n+x = 2" in diff_of(dirty)
