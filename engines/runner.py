"""Assemble and run one protocol scene: initial state -> engines the scene needs -> recorder -> run file.

A run holds its run file's lock (store/status.py) from start to end: a second process on the same run
is refused at once, naming the holder. An existing run file is never overwritten without
``output.overwrite=true``: a complete one raises :class:`RunComplete` (drivers skip it, so a rerun
sweep only runs what is missing); an unfinished one nobody holds is a dead run, resumed from its
checkpoint (engines/checkpoint.py) or started again when it has none. A resumed run keeps the sampling
it started with (store.status.SAMPLING_KEYS from its run file). A run file that samples sparser than
its config asks now (store.status.undersampled) is moved to ``superseded/`` beside it and the run starts
again, so nothing written is lost.

``build_run`` leaves a ready scene in ``O`` (used as is by an interactive ``yade`` session) and returns
the session objects; ``run`` also steps it to the end. The engines are, in order: the checkpoint PyRunner (first: a
checkpoint is written at a step boundary, engines/checkpoint.py), YADE's stock loop, the wall loads (C++),
Newton (no numerical damping), the pore fluid PyRunner (wet scenes only), the wall's drive PyRunner (velocity
kinds only), and the recorder PyRunner. Session objects live in ``builtins._gouge`` so that PyRunner commands reach them.
"""
import builtins
import os
import types

import numpy as np

from configs import ROOT as REPO

from store import lifecycle, naming
from store.naming import run_name
from store.status import SAMPLING_KEYS, RunLock, RunLocked, file_undersampled, run_status
from engines import checkpoint, packing, scene, start
from physics import forcing
from engines.recorder import Recorder
from store.runfile import RunFile, code_provenance, machine, read_attr
from engines.yade_env import O, VERSION, wrapper as w

__all__ = ["REPO", "RunComplete", "RunLocked", "run_name", "run_path", "run_status", "build_run", "run", "run_session"]


class RunComplete(FileExistsError):
    """The run file exists and is complete."""


def run_path(p, root=REPO):
    return naming.run_path(p, root)


def _check_existing(p, path, log):
    """Carry out the run file's plan (store/lifecycle.py; the caller holds the run's lock, so an unfinished file
    is a dead run): None for a new run file, or (folder, state) of the checkpoint to resume from."""
    todo = lifecycle.inspect(path, p, lambda q: checkpoint.latest(q, log), file_undersampled, run_status)
    if todo.action == "complete":
        raise RunComplete(todo.note)
    if todo.action == "supersede":
        log("run file %s samples sparser than its config asks now: moved to %s, starting it again"
            % (path, supersede(path)))
    elif todo.action in ("overwrite", "restart"):
        if todo.action == "restart":
            log(todo.note)
        checkpoint.remove_all(path)
        if todo.action == "restart":
            os.remove(path)
    return todo.checkpoint


def supersede(path):
    """Move a run file to ``superseded/<name>.<k>.h5`` beside it (k: the first free number) and drop its
    checkpoints; returns the new path."""
    folder = os.path.join(os.path.dirname(os.path.abspath(path)), "superseded")
    os.makedirs(folder, exist_ok=True)
    stem, k = os.path.basename(path)[:-3], 1
    while os.path.exists(os.path.join(folder, "%s.%d.h5" % (stem, k))):
        k += 1
    dest = os.path.join(folder, "%s.%d.h5" % (stem, k))
    checkpoint.remove_all(path)
    os.replace(path, dest)
    return dest


def _with_own_sampling(p, path):
    """Params p with the sampling keys of the existing run file at path (a resumed run keeps the sample and
    profile times it started with, whatever the defaults are now); p itself if there is no such file."""
    if p.output.overwrite or not os.path.exists(path) or file_undersampled(path, p):
        return p
    own = read_attr(path, "config", {}) or {}
    flat = p.flat
    keys = {k: own.get(k, legacy if legacy is not None else flat[k]) for k, legacy in SAMPLING_KEYS.items()}
    return p if all(flat[k] == v for k, v in keys.items()) else p.replace(**keys)


def _set_threads(n):
    for e in O.engines:
        if hasattr(e, "ompThreads"):
            e.ompThreads = n


def build_run(p, root=REPO, log=print, path=None, pause_at=None):
    """Load the run's initial state and install the protocol's engines; returns the session namespace.
    ``pause_at`` [s since the epoch]: checkpoint and pause there (engines/checkpoint.py).

    Steps: lock the run file (refused if another process holds it); resume from its checkpoint, or
    load the packing (preparing it if missing) and, for cyclic runs starting from rest, the shared start
    state (engines/start.py, made if missing) and the replicate's perturbation; then the pore fluid (wet),
    the recorder's sampling, the checkpoint engine, the wall loads; then the run file with its provenance."""
    # 1. the run file and its lock
    path = path or run_path(p, root)
    lock = RunLock(path).acquire()
    try:
        return _build(_with_own_sampling(p, path), root, log, path, lock, pause_at)
    except BaseException:
        lock.release()
        raise


def _initial_state(p, root, log, path):
    """Step 2: load the checkpoint to resume from, or the packing (+ the start from rest and the
    replicate's perturbation). Returns (layer, packing meta, packing path, checkpoint folder and state or
    None, start meta or None, start fluid arrays or None)."""
    resume = _check_existing(p, path, log)
    layer, meta, pack_path = packing.ensure_packing(p, root, log)
    folder = state = start_meta = start_fluid = None
    if resume is not None:
        folder, state = resume
        O.load(os.path.join(folder, "scene.yade.gz"))
        log("resuming %s from checkpoint %d at t = %.4g s" % (os.path.basename(path), state["k"], state["time"]))
    else:
        if p.from_rest:
            start_meta, start_fluid = start.ensure_start(p, root, run_session, log)
        start.perturb(p, layer)                  # replicates only (start.replicate > 0)
    return layer, meta, pack_path, folder, state, start_meta, start_fluid


def _pore_fluid(session, folder, state, start_meta, start_fluid):
    """Step 3 (wet): the pore-fluid engine, its field from the checkpoint or the start; returns its PyRunner."""
    from engines.pore_fluid import PoreFluid
    p = session.p
    session.fluid = PoreFluid(p, session.layer, session.t_start)
    if state:
        session.fluid.restore(dict(np.load(os.path.join(folder, "fluid.npz"))), state["fluid"])
    elif start_fluid is not None:
        session.fluid.restore(start_fluid, start_meta["fluid"])
    return w.PyRunner(command="_gouge.fluid.step()", iterPeriod=p.fluid.coupling_interval, label="pore_fluid")


def _provenance(p, root, layer, meta, pack_path, path, n_sample, start_meta, fluid):
    """Step 5: the run file's attributes: config, provenance, scales, geometry, start, engines."""
    sm = start_meta or {}
    attrs = dict(config=p.flat, preset=p.preset, sources=list(p.sources), yade_version=VERSION,
                 machine=machine(), seed=p.layer.seed, t0=p.t0, vstar=p.vstar, dt=p.dt,
                 f_sim=p.f_sim, period=p.period, ramp_time=p.ramp_time, duration=p.duration,
                 length=layer.length, wall_area=layer.wall_area, thickness_D=layer.wall_area / layer.length,
                 y_bottom=layer.y_bottom, packing=os.path.relpath(pack_path, root), phi0=meta["phi0"],
                 h0=meta["h0"], n_gouge=meta["n_gouge"], sample_dt=n_sample * p.dt, wet=p.wet,
                 entry_phase=float(forcing.entry_phase(p)), run_name=os.path.basename(path)[:-3],
                 start_state=sm.get("path", ""), hold_t0=sm.get("at_rest_t0", np.nan),
                 hold_seconds=sm.get("wall_seconds", np.nan),
                 engines=[type(e).__name__ + (":" + e.label if e.label else "") for e in O.engines])
    if fluid is not None:
        attrs.update(fluid.attrs())
    attrs.update(code_provenance())          # the commit, and the diff of uncommitted code if there is one
    return attrs


def _build(p, root, log, path, lock, pause_at=None):
    # 2. the initial state: checkpoint, or packing (+ start from rest)
    layer, meta, pack_path, folder, state, start_meta, start_fluid = _initial_state(p, root, log, path)
    t_start = state["t_start"] if state else O.time
    session = types.SimpleNamespace(p=p, layer=layer, meta=meta, fluid=None, recorder=None, t_start=t_start, lock=lock,
                                    paused=False)
    builtins._gouge = session
    # 3. the engines: pore fluid (wet), recorder's sampling, checkpoints, wall loads
    extra = [_pore_fluid(session, folder, state, start_meta, start_fluid)] if p.wet else []
    if p.velocity_driven:       # the top wall driven in x at the imposed velocity (physics.forcing.wall_velocity)
        session.drive = lambda: scene.drive_wall(p, layer, O.time - session.t_start)
        session.drive()
        if not state and p.forcing.velocity_start == "linear":
            scene.linear_shear_start(p, layer)
        extra.append(w.PyRunner(command="_gouge.drive()", iterPeriod=scene.drive_steps(p), label="drive"))
    n_sample = p.sample_steps
    extra.append(w.PyRunner(command="_gouge.recorder.sample()", iterPeriod=n_sample, label="recorder"))
    ckpt = checkpoint.Checkpointer(path, p.output.checkpoint_every, p.output.checkpoint_s,
                                   k=state["k"] if state else 0, pause_at=pause_at)
    session.checkpointer = ckpt
    scene.install_engines(p, layer, extra, t_start=t_start, first=[ckpt.engine])  # PyRunners fire at step 1
    # 4. a resumed run: the next sample and coupling on the iterations they would have had without the kill
    if state:
        for e in extra:             # nDone > 0, or PeriodicEngine's first call resets iterLast to now
            e.iterLast, e.nDone = state["iter_last"].get(e.label, O.iter), 1
    _set_threads(p.numerics.threads)
    # 5. the run file (new, or reopened at the checkpoint's row count) and the recorder writing it
    if state:
        rf = RunFile.reopen(path, state["rows"])
    else:
        rf = RunFile(path, _provenance(p, root, layer, meta, pack_path, path, n_sample, start_meta, session.fluid),
                     overwrite=p.output.overwrite)
    session.runfile = rf
    session.recorder = Recorder(p, layer, rf, t_start, fluid=session.fluid, log=log, checkpoint=ckpt.request)
    if state:
        session.recorder.restore(state["recorder"])
    return session


def run_session(p, root=REPO, log=print, path=None, pause_at=None, prepare=None):
    """Build and run the scene to its end, or to its pause at ``pause_at`` [s since the epoch] (then
    session.paused); ``prepare(session)`` is called once the scene is built, before the first step (a
    probe that changes the scene: yade_scripts/loss_probe.py). The run's lock is held for all of it and
    released however it ends. Returns the session (its scene left in O)."""
    path = path or run_path(p, root)
    with RunLock(path) as lock:
        s = _build(_with_own_sampling(p, path), root, log, path, lock, pause_at)
        if prepare is not None:
            prepare(s)
        log("running %s: %d gouge grains, dt = %.3g t0, %.4g s of simulated time (%.3g steps)"
            % (os.path.basename(s.runfile.path), len(s.layer.gouge), p.dt / p.t0, p.ramp_time + p.duration,
               (p.ramp_time + p.duration) / p.dt))
        try:
            O.run()
            O.wait()
        except BaseException:
            s.recorder.finish("failed")
            raise
        error = getattr(s, "error", None) or s.recorder.error
        if error:
            raise OSError(error)
        if s.paused:
            log("paused %s at t = %.4g s (%.1f%%), checkpoint %d: the same command resumes it"
                % (os.path.basename(s.runfile.path), O.time - s.t_start, 100 * (O.time - s.t_start)
                   / max(p.ramp_time + p.duration, 1e-300), s.checkpointer.k))
        elif not s.recorder.done:
            s.recorder.finish("failed")
        elif run_status(s.runfile.path) == "complete":
            checkpoint.remove_all(s.runfile.path)
    return s


def run(p, root=REPO, log=print, path=None, pause_at=None):
    """Build and run the scene to its end (or its pause at ``pause_at``); returns the run-file path."""
    return run_session(p, root, log, path, pause_at).runfile.path
