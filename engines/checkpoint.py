"""Checkpoints of a running scene, and resuming from the latest one.

A checkpoint is a folder ``<run>.h5.ckpt-<k>/`` with YADE's state (``O.save``: bodies, contacts with their
shear springs, time, iteration) and ``state.json`` + ``fluid.npz`` with what YADE does not keep: the
recorder's position (rows already in the run file, sample count, failure time, cost so far) and the pore
fluid's state (pressure field, previous porosity, the drag forces it last applied: O.load loses
``setPermF`` forces). The pointer ``<run>.h5.ckpt.json`` is replaced atomically only once the folder is
complete, so a killed checkpoint is never taken for a whole one; the previous folder is removed after.

The recorder only requests a checkpoint; it is written by a PyRunner placed first in the engine list,
at the next step boundary (positions, time and iteration counter agree there; inside a step Newton has
already moved the bodies but O.iter and O.time have not advanced, and a restart would be one step off).

Resuming (engines.runner.build_run) loads the scene, rebuilds the engines with the run's original t_start,
truncates the run file to the rows of the checkpoint, restores the recorder and fluid state, and sets the
PyRunners' ``iterLast`` so that samples and couplings fall on the same iterations as without the kill.
"""
import json
import os
import shutil
import time

import numpy as np

from engines.yade_env import O, wrapper as w

__all__ = ["Checkpointer", "latest", "remove_all"]


def _pointer(run_path):
    return run_path + ".ckpt.json"


def latest(run_path):
    """(folder, state dict) of the newest complete checkpoint of a run, or None."""
    try:
        with open(_pointer(run_path)) as f:
            ref = json.load(f)
        folder = os.path.join(os.path.dirname(run_path), ref["folder"])
        with open(os.path.join(folder, "state.json")) as f:
            state = json.load(f)
    except (OSError, ValueError, KeyError):
        return None
    if state.get("k") != ref.get("k") or not os.path.exists(os.path.join(folder, "scene.yade.gz")):
        return None
    return folder, state


def remove_all(run_path):
    """Delete every checkpoint of a run (when it completes, or is overwritten)."""
    d, base = os.path.split(run_path)
    for name in os.listdir(d or "."):
        if name.startswith(os.path.basename(base) + ".ckpt"):
            full = os.path.join(d, name)
            shutil.rmtree(full) if os.path.isdir(full) else os.remove(full)


class Checkpointer:
    """Decides when to checkpoint (every ``every`` samples and/or ``seconds`` of wall clock) and writes."""

    def __init__(self, run_path, every=0, seconds=0.0, k=0):
        self.run_path, self.every, self.seconds, self.k = run_path, every, seconds, k
        self._last = time.time()
        self.engine = w.PyRunner(command="_gouge.checkpointer.write(_gouge)", iterPeriod=1, dead=True,
                                 label="checkpoint")

    def request(self, n_samples):
        """Called after each sample: arm the step-boundary engine when a checkpoint is due."""
        if (self.every and n_samples % self.every == 0) or (
                self.seconds and time.time() - self._last >= self.seconds):
            self.engine.dead = False

    def write(self, session):
        self.engine.dead = True
        self.save(session)

    def save(self, session):
        rf = session.runfile
        rf.flush()
        self.k += 1
        folder = "%s.ckpt-%d" % (os.path.basename(self.run_path), self.k)
        full = os.path.join(os.path.dirname(self.run_path), folder)
        if os.path.exists(full):
            shutil.rmtree(full)
        os.makedirs(full)
        O.save(os.path.join(full, "scene.yade.gz"))
        last = {e.label: e.iterLast for e in O.engines if e.label in ("recorder", "pore_fluid")}
        state = dict(k=self.k, iter=O.iter, time=O.time, t_start=session.t_start, rows=rf.rows(),
                     recorder=session.recorder.state(), iter_last=last)
        if session.fluid is not None:
            arrays, scalars = session.fluid.state()
            np.savez(os.path.join(full, "fluid.npz"), **arrays)
            state["fluid"] = scalars
        with open(os.path.join(full, "state.json"), "w") as f:
            json.dump(state, f)
        tmp = _pointer(self.run_path) + ".part"
        with open(tmp, "w") as f:
            json.dump(dict(k=self.k, folder=folder), f)
        os.replace(tmp, _pointer(self.run_path))
        old = os.path.join(os.path.dirname(self.run_path), "%s.ckpt-%d" % (os.path.basename(self.run_path), self.k - 1))
        if os.path.isdir(old):
            shutil.rmtree(old)
        self._last = time.time()
