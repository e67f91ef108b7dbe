"""Assemble and run one protocol scene: packing -> engines the scene needs -> recorder -> run file.

``build_run`` leaves a ready scene in ``O`` (used as is by an interactive ``yade`` session) and returns
the session objects; ``run`` also steps it to the end. The engines are, in order: YADE's stock loop, the
wall loads (C++), Newton (no numerical damping), the pore fluid PyRunner (wet scenes only), and the
recorder PyRunner. Session objects live in ``builtins._gouge`` so that PyRunner commands reach them.
"""
import builtins
import os
import types

from engines import packing, scene
from engines.recorder import Recorder
from engines.runfile import RunFile, git_commit
from engines.yade_env import O, VERSION, wrapper as w

__all__ = ["REPO", "run_name", "build_run", "run"]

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


def _set_threads(n):
    for e in O.engines:
        if hasattr(e, "ompThreads"):
            e.ompThreads = n


def build_run(p, root=REPO, log=print, path=None):
    """Load (or prepare) the packing of p and install the protocol's engines; returns a namespace."""
    path = path or run_path(p, root)
    if os.path.exists(path) and not p.output.overwrite:
        raise FileExistsError("run file %s exists; pass output.overwrite=true to replace it" % path)
    ids, meta, pack_path = packing.ensure_packing(p, root, log)
    t_start = O.time
    session = types.SimpleNamespace(p=p, ids=ids, meta=meta, fluid=None, recorder=None)
    builtins._gouge = session
    extra = []
    if p.wet:
        from engines.pore_fluid import PoreFluid
        session.fluid = PoreFluid(p, ids, t_start)
        extra.append(w.PyRunner(command="_gouge.fluid.step()", iterPeriod=p.fluid.coupling_interval,
                                label="pore_fluid"))
    n_sample = max(int(round(p.sample_dt / p.dt)), 1)
    extra.append(w.PyRunner(command="_gouge.recorder.sample()", iterPeriod=n_sample, label="recorder"))
    scene.install_engines(p, ids, extra, t_start=t_start)   # PyRunners first fire at the first step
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
    rf = RunFile(path, attrs, overwrite=p.output.overwrite)
    session.runfile = rf
    session.recorder = Recorder(p, ids, rf, t_start, fluid=session.fluid, log=log)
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
    return s.runfile.path
