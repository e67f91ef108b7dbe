"""Run names, run locks, status, results records and the two failure criteria (no YADE needed)."""
import os
import subprocess
import sys

import h5py
import numpy as np
import pytest

from analysis import failure
from catalog import records
from catalog.naming import physics_hash, run_name
from catalog.status import RunLock, RunLocked, lock_holder, run_status
from tests.conftest import tiny_params


def test_run_names_change_with_the_physics_and_only_with_it():
    a = tiny_params(["dry_cyclic.toml"])
    assert run_name(a) == run_name(tiny_params(["dry_cyclic.toml"], output__dir="elsewhere", numerics__threads=2))
    assert run_name(a) != run_name(tiny_params(["dry_cyclic.toml"], grains__mu_g=0.4))      # hash, not the label
    assert run_name(a) != run_name(tiny_params(["dry_cyclic.toml"], start__replicate=1))
    assert "_r1_" in run_name(tiny_params(["dry_cyclic.toml"], start__replicate=1))
    assert run_name(a).endswith(physics_hash(a.flat))
    # a key added later, at the value that reproduces the runs before it, renames nothing; changed, it does
    w = tiny_params(["wet_cyclic.toml"])
    flat = {k: v for k, v in w.flat.items() if k != "fluid.carman_kozeny_exponent"}
    assert physics_hash(flat) == physics_hash(w.flat)
    assert run_name(w) != run_name(tiny_params(["wet_cyclic.toml"], fluid__carman_kozeny_exponent=3.0))
    # where a replicate is perturbed: no key for an unperturbed run or a ramp start; "cycle" (the replicates
    # made before the key) keeps their names; "hold" (the default) is a different draw, a different name
    r1 = tiny_params(["dry_cyclic.toml"], start__replicate=1, start__perturb="cycle")
    assert physics_hash({k: v for k, v in r1.flat.items() if k != "start.perturb"}) == physics_hash(r1.flat)
    assert run_name(r1) != run_name(tiny_params(["dry_cyclic.toml"], start__replicate=1))
    assert run_name(a) == run_name(tiny_params(["dry_cyclic.toml"], start__perturb="cycle"))
    ramp = dict(start__kind="ramp", start__replicate=1)
    assert run_name(tiny_params(["dry_cyclic.toml"], **ramp)) == \
        run_name(tiny_params(["dry_cyclic.toml"], start__perturb="cycle", **ramp))
    # a dry run's name ignores the pore-fluid keys added after the first study runs
    assert run_name(a) == run_name(tiny_params(["dry_cyclic.toml"], fluid__wall_spreading="centre"))


def _hold(path, seconds):
    code = ("import sys, time; sys.path.insert(0, %r); from catalog.status import RunLock; "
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


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_online_and_offline_onsets_agree(seed):
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.5, 1.5, 3000)) * 1e-3
    v = np.where(rng.uniform(size=t.size) < 0.3, 2e-3, 0.0)
    v[1800:] = 3e-3                                            # continuous sliding from sample 1800
    x = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    off = failure.slip_onsets(t, x, 1.0, 1e-3, 0.02, 0.3, t_after=0.1)
    tr = failure.OnsetTracker(1.0, 1e-3, 0.02, 0.3, t_after=0.1)
    for a, b in zip(t, x):
        tr.update(a, b)
    assert off == (tr.first, tr.sliding)
    assert off[0] is not None and off[0] < off[1] <= t[1800] + 0.02 + 2e-3


def test_rest_test_needs_slip_and_thickness_at_rest_over_a_window():
    t = np.linspace(0, 10, 1001)
    x = np.where(t < 4, 1e-3 * t, 4e-3)
    h = np.where(t < 6, 1.0 - 1e-3 * t, 1.0 - 6e-3)
    rt = failure.RestTest(1e-5, 1.0, t_after=0.5)
    at = [rt.update(a, b, c) for a, b, c in zip(t, x, h)]
    assert rt.since == pytest.approx(7.0, abs=0.02)            # thickness settles last, then one window
    assert not any(at[:690]) and all(at[701:])
