"""Assemble and run one protocol scene: packing -> engines the scene needs -> recorder -> run file.

An existing run file is never overwritten without ``output.overwrite=true``: a complete one raises
:class:`RunComplete` (drivers skip it, so a rerun sweep only runs what is missing), an unfinished one
with a checkpoint is resumed (engines/checkpoint.py), an unfinished one without is refused.

``build_run`` leaves a ready scene in ``O`` (used as is by an interactive ``yade`` session) and returns
the session objects; ``run`` also steps it to the end. The engines are, in order: YADE's stock loop, the
wall loads (C++), Newton (no numerical damping), the pore fluid PyRunner (wet scenes only), and the
recorder PyRunner. Session objects live in ``builtins._gouge`` so that PyRunner commands reach them.
"""
import builtins
import os
import types

import h5py
import numpy as np

from engines import checkpoint, packing, scene
from engines.recorder import Recorder
from engines.runfile import RunFile, git_commit
from engines.yade_env import O, VERSION, wrapper as w

__all__ = ["REPO", "RunComplete", "run_name", "run_path", "run_status", "build_run", "run"]

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_name(p):
    """Run-file stem built from the protocol, preset, frequency, seed and tau (unless output.name is set)."""
    if p.output.name:
        return p.output.name
    fc = p.forcing
    parts = [fc.kind, p.preset]
    if fc.kind.startswith("cyclic"):
        parts.append("f%g" % fc.frequency)
        parts.append("m%g_a%g" % (fc.mean_over_sigma0, fc.amplitude_over_sigma0))
    elif fc.kind.startswith("ramp"):
        parts.append("rate%g" % fc.rate_over_sigma0)
    if p.load.tau_over_sigma0 == 0:
        parts.append("tau0")
    parts.append("s%d" % p.layer.seed)
    return "_".join(parts)


def run_path(p, root=REPO):
    out = p.output.dir if os.path.isabs(p.output.dir) else os.path.join(root, p.output.dir)
    return os.path.join(out, run_name(p) + ".h5")


class RunComplete(FileExistsError):
    """The run file exists and is complete."""


def run_status(path):
    """'complete', 'running' (unfinished: killed or still going), 'failed', or 'missing'."""
    if not os.path.exists(path):
        return "missing"
    try:
        with h5py.File(path, "r") as f:
            return str(f.attrs.get("status", "running"))
    except OSError:
        return "unreadable"


def _check_existing(p, path):
    """None for a fresh start, or (folder, state) of the checkpoint to resume from."""
    if not os.path.exists(path):
        return None
    if p.output.overwrite:
        checkpoint.remove_all(path)
        return None
    status = run_status(path)
    if status == "complete":
        raise RunComplete("run file %s is complete; pass output.overwrite=true to run it again" % path)
    resume = checkpoint.latest(path)
    if resume is None:
        raise FileExistsError("run file %s exists (status %s) and has no checkpoint; pass "
                              "output.overwrite=true to start it again" % (path, status))
    return resume


def _set_threads(n):
    for e in O.engines:
        if hasattr(e, "ompThreads"):
            e.ompThreads = n


def build_run(p, root=REPO, log=print, path=None):
    """Load (or prepare) the packing of p and install the protocol's engines; returns a namespace."""
    path = path or run_path(p, root)
    resume = _check_existing(p, path)
    ids, meta, pack_path = packing.ensure_packing(p, root, log)
    state = None
    if resume is not None:
        folder, state = resume
        O.load(os.path.join(folder, "scene.yade.gz"))
        log("resuming %s from checkpoint %d at t = %.4g s" % (os.path.basename(path), state["k"], state["time"]))
    t_start = state["t_start"] if state else O.time
    session = types.SimpleNamespace(p=p, ids=ids, meta=meta, fluid=None, recorder=None, t_start=t_start)
    builtins._gouge = session
    extra = []
    if p.wet:
        from engines.pore_fluid import PoreFluid
        session.fluid = PoreFluid(p, ids, t_start)
        if state:
            session.fluid.restore(dict(np.load(os.path.join(folder, "fluid.npz"))), state["fluid"])
        extra.append(w.PyRunner(command="_gouge.fluid.step()", iterPeriod=p.fluid.coupling_interval,
                                label="pore_fluid"))
    n_sample = max(int(round(p.sample_dt / p.dt)), 1)
    extra.append(w.PyRunner(command="_gouge.recorder.sample()", iterPeriod=n_sample, label="recorder"))
    ckpt = checkpoint.Checkpointer(path, p.output.checkpoint_every, p.output.checkpoint_s,
                                   k=state["k"] if state else 0)
    session.checkpointer = ckpt
    scene.install_engines(p, ids, extra, t_start=t_start, first=[ckpt.engine])  # PyRunners fire at step 1
    if state:   # the next sample and coupling on the iterations they would have had without the kill
        for e in extra:             # nDone > 0, or PeriodicEngine's first call resets iterLast to now
            e.iterLast, e.nDone = state["iter_last"][e.label], 1
    _set_threads(p.numerics.threads)
    attrs = dict(config=p.flat, preset=p.preset, sources=p.sources, yade_version=VERSION,
                 git_commit=git_commit(), seed=p.layer.seed, t0=p.t0, vstar=p.vstar, dt=p.dt,
                 f_sim=p.f_sim, period=p.period, ramp_time=p.ramp_time, duration=p.duration,
                 length=ids.length, wall_area=ids.wall_area, thickness_D=ids.wall_area / ids.length,
                 y_bottom=ids.y_bottom, packing=os.path.relpath(pack_path, root), phi0=meta["phi0"],
                 h0=meta["h0"], n_gouge=meta["n_gouge"], sample_dt=n_sample * p.dt, wet=p.wet,
                 engines=[type(e).__name__ + (":" + e.label if e.label else "") for e in O.engines])
    if session.fluid is not None:
        attrs.update(session.fluid.attrs())
    if state:
        rf = RunFile.reopen(path, state["rows"])
    else:
        rf = RunFile(path, attrs, overwrite=p.output.overwrite)
    session.runfile = rf
    session.recorder = Recorder(p, ids, rf, t_start, fluid=session.fluid, log=log, checkpoint=ckpt.request)
    if state:
        session.recorder.restore(state["recorder"])
    return session


def run(p, root=REPO, log=print, path=None):
    """Build and run the scene to its end; returns the run-file path."""
    s = build_run(p, root, log, path)
    log("running %s: %d gouge grains, dt = %.3g t0, %.4g s of simulated time (%.3g steps)"
        % (os.path.basename(s.runfile.path), len(s.ids.gouge), p.dt / p.t0, p.ramp_time + p.duration,
           (p.ramp_time + p.duration) / p.dt))
    try:
        O.run()
        O.wait()
    except BaseException:
        s.recorder.finish("failed")
        raise
    if not s.recorder.done:
        s.recorder.finish("failed")
    elif run_status(s.runfile.path) == "complete":
        checkpoint.remove_all(s.runfile.path)
    return s.runfile.path
