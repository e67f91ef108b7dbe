"""The start from rest shared by a protocol's cyclic runs (paper Sec. 3.1: "identical initial configuration").

A cyclic run with ``start.kind = "rest"`` does not begin from the prepared packing but from the state its
protocol reaches when the load is ramped from the packing's (sigma_n = sigma0, P = 0) to the cycle's mean
over ``forcing.ramp_t0`` and then held there until the top wall is at rest: its net slip rate and its rate
of thickness change over ``start.window_t0`` both below ``start.rest_rate_over_vstar`` V*
(analysis.failure.RestTest; docs/choices.md, "start from rest"). That hold is a run of its own (forcing
kind hold_sigma / hold_pressure, its run file beside the packings under ``<packing_dir>/starts/``); its
last state (scene, pore-fluid field) is saved once, atomically, and loaded by every frequency and
amplitude of the same protocol, mean load, packing and numerics. It depends on no key of the cycle, so
it costs nothing per frequency. A hold that does not reach rest within ``start.max_hold_t0`` slid at the
mean load: that is the draw's outcome, not an error of the run (:class:`StartSlides`; its record, written
by collect_results.py, keeps it on every machine: study/mean_load_slide.py).

Replicates (``start.replicate = k > 0``): every gouge grain gets a random velocity of rms
``start.perturbation_over_vstar`` V* (numpy generator seeded by k and the packing seed), far below the
creep of the non-failure window (~1e-5 V*). With ``start.perturb = "hold"`` (default) it is applied to the
packing before the ramp to the mean load, so it is amplified through the ramp's slip and the hold, and
each replicate has a start of its own; ``"cycle"`` applies it to the shared start at the cycle's start,
where a layer at rest barely amplifies it (docs/choices.md, "replicates"). Each replicate is a draw of
the run's outcome (docs/results.md, "The regime map": the mode of one run is a random draw).
"""
import fcntl
import json
import os
import shutil

import numpy as np

from study.mean_load_slide import hold_files, slid_source
from store.naming import run_path
from store.status import run_status
from configs.hold import hold_params, state_dir
from engines.checkpoint import save_scene_state
from engines.yade_env import O

__all__ = ["StartSlides", "hold_params", "ensure_start", "perturb"]   # hold_params: configs/hold.py


class StartSlides(RuntimeError):
    """The start's hold slid at the cycle's mean load: the draw's outcome, no cycle to run."""

    def __init__(self, path, p):
        super().__init__("start from rest %s slid at the mean load: not at rest (|slip rate|, |dh/dt| < "
                         "start.rest_rate_over_vstar = %g V*) within start.max_hold_t0 = %g t0. That is this draw's "
                         "outcome (a mean-load slide, recorded by yade_scripts/collect_results.py); there is no cycle "
                         "to run" % (path, p.start.rest_rate_over_vstar, p.start.max_hold_t0))


def _save_state(folder, session, hold_path):
    """Scene, fluid field and metadata of the held state, written to a temporary folder and renamed."""
    tmp = folder + ".part"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    _, scalars = save_scene_state(tmp, session)
    meta = dict(time=O.time, iter=O.iter, hold_run=os.path.basename(hold_path),
                wall_seconds=float(session.recorder.state()["wall"]),
                at_rest_t0=float(session.recorder.rest.since - session.p.ramp_time) / session.p.t0)
    if scalars is not None:
        meta["fluid"] = scalars
    with open(os.path.join(tmp, "state.json"), "w") as f:
        json.dump(meta, f)
    shutil.rmtree(folder, ignore_errors=True)
    os.replace(tmp, folder)


def ensure_start(p, root, run_hold, log=print):
    """Load the start state of cyclic Params p into O, making it first if missing by ``run_hold(hold Params,
    root, log)`` (engines.runner.run_session, passed in: the runner builds a run's start, and a start is made
    by a run of its own, so this module does not import the runner).

    Returns (meta, fluid arrays or None): meta holds ``time`` (O.time of the state), ``at_rest_t0`` (how long
    the hold took after its ramp) and, for wet runs, the fluid scalars. A lock serialises yade-batch jobs
    that share a start: one makes it, the others wait and load it."""
    hp = hold_params(p)
    path = run_path(hp, root)
    folder = state_dir(path)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".startlock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not os.path.exists(os.path.join(folder, "state.json")):
            if slid_source(path, hold_files(p, root)[1]):
                raise StartSlides(path, p)
            if run_status(path) in ("complete", "failed"):   # killed before its state was saved, or cut short
                os.remove(path)                              # by an error: hold again
            log("start from rest: ramp to the mean load, hold until at rest -> %s" % os.path.relpath(path, root))
            session = run_hold(hp, root, log)
            if run_status(path) != "complete":
                raise StartSlides(path, p)
            _save_state(folder, session, path)
        with open(os.path.join(folder, "state.json")) as f:
            meta = json.load(f)
        O.load(os.path.join(folder, "scene.yade.gz"))
        arrays = dict(np.load(os.path.join(folder, "fluid.npz"))) if p.wet else None
    meta["path"] = os.path.relpath(path, root)
    return meta, arrays


def perturb(p, layer):
    """Replicate k > 0: random gouge velocities of rms start.perturbation_over_vstar V* (seeded by k), on
    the packing of a hold or a ramp start, or on the shared start (start.perturb = "cycle")."""
    k = p.start.replicate
    if not k or (p.from_rest and p.start.perturb == "hold"):       # the start carries it already
        return
    rng = np.random.default_rng(1000003 * k + p.layer.seed)
    amp = p.start.perturbation_over_vstar * p.vstar / np.sqrt(2.0)      # per component: rms of |v| is amp*sqrt(2)
    for i, (a, b) in zip(layer.gouge, rng.normal(0.0, amp, size=(len(layer.gouge), 2))):
        v = O.bodies[i].state.vel
        O.bodies[i].state.vel = (v[0] + a, v[1] + b, 0.0)
