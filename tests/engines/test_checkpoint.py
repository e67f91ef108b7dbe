"""A run killed with SIGKILL and started again with the same command resumes and ends with the samples of
an uninterrupted run; a complete run is skipped, never overwritten."""
import os
import random
import re
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from store.runfile import read_run
from store.status import checkpoint_progress, run_status
from tests.conftest import ROOT

ARGS = ["configs/wet_cyclic.toml", "preset=tiny", "forcing.frequency=10", "forcing.cycles=10",
        "output.checkpoint_every=20", "output.checkpoint_s=0", "output.min_sample_t0=1"]


def yade_run(work_dir, name, wait=True, extra=()):
    cmd = ["yade", "-n", "-x", os.path.join(ROOT, "yade_scripts", "run.py")] + ARGS + list(extra) + [
        "output.dir=" + os.path.join(work_dir, "ckruns"), "output.name=" + name,
        "output.packing_dir=" + os.path.join(work_dir, "packings")]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, cwd=ROOT)
    if wait:
        out = proc.communicate(timeout=300)[0].decode()
        assert proc.returncode == 0, out
        return out
    return proc


def _time_to_first_step(work_dir):
    """s from starting a short run to its "running" line (YADE's start-up and the scene's build), the run's
    own end (its outcome read back from the file) left out."""
    t = time.time()
    proc = yade_run(work_dir, "startup", wait=False, extra=["forcing.cycles=0.05"])
    for line in iter(proc.stdout.readline, b""):
        if line.startswith(b"running startup.h5"):
            startup = time.time() - t
            break
    proc.communicate(timeout=300)
    return startup


_WHOLE = {}


def whole_run(work_dir):
    """The uninterrupted run both tests compare with, made once: (attrs, series, profiles)."""
    if work_dir not in _WHOLE:
        yade_run(work_dir, "whole")
        _WHOLE[work_dir] = read_run(os.path.join(work_dir, "ckruns", "whole.h5"))
    return _WHOLE[work_dir]


def test_kill_and_resume_matches_uninterrupted_run(work_dir, tiny_packing):
    whole_run(work_dir)
    proc = yade_run(work_dir, "killed", wait=False)
    pointer = os.path.join(work_dir, "ckruns", "killed.h5.ckpt.json")
    t0 = time.time()
    while not os.path.exists(pointer) and time.time() - t0 < 600 and proc.poll() is None:
        time.sleep(0.05)
    assert os.path.exists(pointer), "no first checkpoint within %.0f s (a loaded machine?)" % (time.time() - t0)
    time.sleep(random.uniform(0.0, 1.0))           # a random moment after the first checkpoint
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    _, part, _ = read_run(os.path.join(work_dir, "ckruns", "killed.h5"))   # readable after the kill
    done = checkpoint_progress(os.path.join(work_dir, "ckruns", "killed.h5"))   # what the status tools subtract
    out = yade_run(work_dir, "killed")
    k = int(re.search(r"from checkpoint (\d+)", out).group(1))
    resumed = 20 * k                                # rows kept from the checkpoint (checkpoint_every=20)
    a, s, prof = read_run(os.path.join(work_dir, "ckruns", "killed.h5"))
    aw, sw, profw = read_run(os.path.join(work_dir, "ckruns", "whole.h5"))
    assert a["status"] == "complete" and resumed <= len(part["t"]) < len(sw["t"])
    # the checkpoint's simulated time past t = 0 lies between its last kept row and the next one
    assert s["t"][resumed - 1] - s["t"][0] <= done + 1e-12 < s["t"][resumed] - s["t"][0] + 1e-12 < sw["t"][-1]
    assert np.array_equal(s["t"], sw["t"]) and set(s) == set(sw)
    for key in ("vx_top", "y_top", "phi", "P_top", "reaction_n"):
        scale = np.max(np.abs(sw[key]))
        # up to the checkpoint: the same bytes; the next 20 samples (~1000 steps): the same to round-off
        assert np.array_equal(s[key][:resumed], sw[key][:resumed]), key
        assert np.allclose(s[key][:resumed + 20], sw[key][:resumed + 20], rtol=0, atol=1e-9 * scale), key
        # later, round-off differences (new contacts found by a freshly built collider) grow chaotically,
        # as between any two runs differing at round-off (docs/accuracy.md, replicate): not compared
    assert prof["P_grid"].shape == profw["P_grid"].shape
    assert not os.path.exists(os.path.join(work_dir, "ckruns", "killed.h5.ckpt.json"))   # cleaned when done
    assert checkpoint_progress(os.path.join(work_dir, "ckruns", "killed.h5")) == 0.0
    out = yade_run(work_dir, "killed")             # complete: skipped, file untouched
    assert "is complete" in out
    assert read_run(os.path.join(work_dir, "ckruns", "killed.h5"))[1]["t"].size == sw["t"].size


def test_a_run_paused_at_its_deadline_resumes_losing_nothing(work_dir, tiny_packing):
    """pause_after= (run_study's and SLURM's $GOUGE_PAUSE_AT): checkpoint, status "paused", stop; the same
    command resumes from exactly there, and the run ends as an uninterrupted one does."""
    aw, sw, _ = whole_run(work_dir)                                    # (it made the start from rest)
    startup = _time_to_first_step(work_dir)                            # YADE's start-up and the scene's build
    path = os.path.join(work_dir, "ckruns", "paused.h5")
    # the deadline is wall clock: YADE's start-up varies between two launches by more than the run lasts
    # (2.7 s here), so a deadline that came after the run's end is tried again earlier, from scratch
    for fraction in (0.4, 0.15, 0.02):
        out = yade_run(work_dir, "paused", extra=["pause_after=%.2f" % (startup + fraction * aw["wall_seconds"])])
        if "paused paused.h5" in out:
            break
        for leftover in [f for f in os.listdir(os.path.dirname(path)) if f.startswith("paused.h5")]:
            p = os.path.join(os.path.dirname(path), leftover)
            shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
    assert "paused paused.h5" in out, out
    assert run_status(path) == "paused"                                # what sweep_status and run_study see
    a, part, _ = read_run(path)
    assert a["status"] == "paused" and 0 < len(part["t"]) < len(sw["t"])
    done = checkpoint_progress(path)
    # the pause's checkpoint holds every row written: nothing is simulated twice
    assert part["t"][-1] - part["t"][0] <= done + 1e-12 < part["t"][-1] - part["t"][0] + 2 * (sw["t"][1] - sw["t"][0])
    out = yade_run(work_dir, "paused")
    assert "resuming paused.h5" in out
    a, s, _ = read_run(path)
    assert a["status"] == "complete" and np.array_equal(s["t"], sw["t"])
    n = len(part["t"])
    for key in ("vx_top", "y_top", "phi", "P_top"):
        assert np.array_equal(s[key][:n], sw[key][:n]), key
    assert a["steps"] == aw["steps"]                                   # the step count runs on across the pause


def test_a_pause_deadline_in_the_past_is_refused_before_anything_runs(work_dir):
    env = dict(os.environ, GOUGE_PAUSE_AT="%.0f" % (time.time() - 60))
    cmd = ["yade", "-n", "-x", os.path.join(ROOT, "yade_scripts", "run.py")] + ARGS + [
        "output.dir=" + os.path.join(work_dir, "ckruns"), "output.name=never"]
    out = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=ROOT, timeout=120)
    assert out.returncode != 0 and "GOUGE_PAUSE_AT" in out.stderr and "past" in out.stderr
    assert not os.path.exists(os.path.join(work_dir, "ckruns", "never.h5"))


def test_a_resumed_pore_field_keeps_its_grid_when_the_layer_has_dilated(work_dir, tiny_packing):
    """A resume builds the fluid engine at the layer's height then; the restored field keeps the saved node
    count (the paper-scale 0.5 Hz row failed on resume with P (24, 24) against control areas (25, 24))."""
    from engines import runner
    from engines.pore_fluid import PoreFluid
    from physics.pore_fluid_ref import control_volumes
    from engines.yade_env import O
    from tests.conftest import tiny_params
    p = tiny_params(["wet_cyclic.toml"], output__packing_dir=os.path.join(work_dir, "packings"),
                    output__dir=os.path.join(work_dir, "ckruns"), output__name="regrid", output__overwrite=True,
                    forcing__cycles=0.05)
    s = runner.build_run(p, ROOT, log=lambda *a: None)
    try:
        fluid = s.fluid
        arrays, scalars = fluid.state()
        top = O.bodies[s.layer.top_clump].state
        spacing = p.fluid.grid_spacing_over_d * p.d
        top.pos = top.pos + (0, 1.5 * spacing, 0)                 # dilated by 1.5 grid spacings since the save
        fresh = PoreFluid(p, s.layer, s.t_start)
        assert fresh.ny > fluid.ny                                # what the height alone would give
        fresh.restore({k: np.array(v) for k, v in arrays.items()}, scalars)
        assert (fresh.ny, fresh.nx) == arrays["P"].shape == fresh.vol.shape
        assert fresh.dy == pytest.approx(fluid.dy + 1.5 * spacing / (fluid.ny - 1), rel=1e-12)
        cv = control_volumes(fluid.nx, fluid.ny, 1.0, 1.0)        # half cells on the walls
        assert fresh.mean_pressure() == pytest.approx(np.sum(arrays["P"] * cv) / np.sum(cv), rel=1e-12)
        fresh.step()                                              # the helper runs on the saved grid
        assert fresh.P.shape == arrays["P"].shape and np.all(np.isfinite(fresh.P))
    finally:
        s.lock.release()
