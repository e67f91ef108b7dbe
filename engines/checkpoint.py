"""Checkpoints of a running scene, and resuming from the latest one.

A checkpoint is a folder ``<run>.h5.ckpt-<k>/`` with YADE's state (``O.save``: bodies, contacts with their
shear springs, time, iteration) and ``state.json`` + ``fluid.npz`` with what YADE does not keep: the
recorder's position (rows already in the run file, sample count, failure time, cost so far) and the pore
fluid's state (pressure field, previous porosity, the drag forces it last applied: O.load loses
``setPermF`` forces). The pointer ``<run>.h5.ckpt.json`` is replaced atomically only once the folder is
complete, so a killed checkpoint is never taken for a whole one. The two newest are kept, each with the
sha256 of its files in its state.json: resuming verifies the newest and falls back to the one before it
if it is damaged, and says so. Before writing, the free space of the run's folder is checked (COEXIST × the
last checkpoint's size, or before the first one BYTES_PER_BODY per body): on a full disk the run stops with a one-line error naming the
folder, and everything written before is kept.

The recorder only requests a checkpoint; it is written by a PyRunner placed first in the engine list,
at the next step boundary (positions, time and iteration counter agree there; inside a step Newton has
already moved the bodies but O.iter and O.time have not advanced, and a restart would be one step off).

A run given a wall-clock deadline (``pause_at``, seconds since the epoch: run.py's ``pause_at=`` /
``pause_after=``, or $GOUGE_PAUSE_AT, which run_study.py and slurm_array.py set) *pauses*: at the first
sample past it, a checkpoint is written at the next step boundary, the run file's status becomes "paused"
and the run stops. Its next run resumes it, losing nothing, so a run longer than a session or a SLURM
time limit is done in pieces. The pause comes at most one sample interval plus one checkpoint write after
the deadline (a schedule's deadline leaves configs/cli.py PAUSE_MARGIN_S for it).

Resuming (engines.runner.build_run) loads the scene, rebuilds the engines with the run's original t_start,
truncates the run file to the rows of the checkpoint, restores the recorder and fluid state, and sets the
PyRunners' ``iterLast`` so that samples and couplings fall on the same iterations as without the kill.
"""
import json
import os
import shutil
import time

import numpy as np

from store.status import checkpoint_pointer
from engines.yade_env import O, wrapper as w

__all__ = ["Checkpointer", "DiskFull", "latest", "remove_all", "BYTES_PER_BODY"]

BYTES_PER_BODY = 1000.0  # first checkpoint's size guess: a saved scene measured 380-430 B a body (the packings)
COEXIST = 3              # checkpoints on disk at once while one is written (k - 1, k, and k + 1 being written)


def save_scene_state(folder, session):
    """Write the scene (``scene.yade.gz``) and, for a wet session, the pore-fluid field (``fluid.npz``) into
    folder; returns (the file names written, the fluid's scalars or None). The one writer of a saved state:
    a checkpoint and the start from rest (engines/start.py) both call it."""
    O.save(os.path.join(folder, "scene.yade.gz"))
    scalars = None
    if session.fluid is not None:
        arrays, scalars = session.fluid.state()
        np.savez(os.path.join(folder, "fluid.npz"), **arrays)
    return [n for n in ("scene.yade.gz", "fluid.npz") if os.path.exists(os.path.join(folder, n))], scalars


# the PyRunners a resume puts back on the iterations they would have had without the kill (engines/runner.py)
PERIODIC_LABELS = ("recorder", "pore_fluid", "drive")


class DiskFull(OSError):
    """Not enough free space to write a checkpoint (names the folder)."""


def _sha256(path):
    import hashlib
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _verified(folder, k=None):
    """(state dict, None) of a checkpoint folder whose files match their checksums (and number k), else
    (None, what is wrong with it)."""
    try:
        with open(os.path.join(folder, "state.json")) as f:
            state = json.load(f)
        if k is not None and state.get("k") != k:
            return None, "its state.json is checkpoint %s's" % state.get("k")
        for name, digest in state.get("files", {}).items():
            if _sha256(os.path.join(folder, name)) != digest:
                return None, "%s fails its checksum" % name
        if not os.path.exists(os.path.join(folder, "scene.yade.gz")):
            return None, "scene.yade.gz is missing"
    except OSError as e:
        return None, "unreadable (%s)" % (e.strerror or e)
    except ValueError as e:
        return None, "state.json is damaged (%s)" % e
    return state, None


_pointer = checkpoint_pointer      # one naming convention for the writer and store/status.py


def latest(run_path, log=None):
    """(folder, state dict) of the newest checkpoint of a run that verifies (else the one before), or None.
    What was passed over and why is said through log (a damaged newest checkpoint, both damaged)."""
    say = log or (lambda *a: None)
    try:
        with open(_pointer(run_path)) as f:
            k = int(json.load(f)["k"])
    except FileNotFoundError:
        return None
    except (OSError, ValueError, KeyError) as e:
        say("the checkpoint pointer %s is damaged (%s): no checkpoint to resume from" % (_pointer(run_path), e))
        return None
    wrong = []
    for kk in (k, k - 1):
        folder = os.path.join(os.path.dirname(run_path), "%s.ckpt-%d" % (os.path.basename(run_path), kk))
        state, why = _verified(folder, kk)
        if state is not None:
            if wrong:
                say("checkpoint %d of %s is damaged (%s): resuming from checkpoint %d instead"
                    % (k, os.path.basename(run_path), wrong[0], kk))
            return folder, state
        wrong.append(why)
    say("both checkpoints of %s are damaged (%d: %s; %d: %s): none to resume from"
        % (os.path.basename(run_path), k, wrong[0], k - 1, wrong[1]))
    return None


def remove_all(run_path):
    """Delete every checkpoint of a run (when it completes, or is overwritten)."""
    d, base = os.path.split(run_path)
    for name in os.listdir(d or "."):
        if name.startswith(os.path.basename(base) + ".ckpt"):
            full = os.path.join(d, name)
            shutil.rmtree(full) if os.path.isdir(full) else os.remove(full)


class Checkpointer:
    """Decides when to checkpoint (every ``every`` samples and/or ``seconds`` of wall clock, and once at
    the ``pause_at`` deadline [s since the epoch], after which the run pauses) and writes."""

    def __init__(self, run_path, every=0, seconds=0.0, k=0, pause_at=None):
        self.run_path, self.every, self.seconds, self.k, self.pause_at = run_path, every, seconds, k, pause_at
        self.pausing = False
        self._last = time.time()
        self.engine = w.PyRunner(command="_gouge.checkpointer.write(_gouge)", iterPeriod=1, dead=True,
                                 label="checkpoint")

    def request(self, n_samples):
        """Called after each sample: arm the step-boundary engine when a checkpoint is due."""
        now = time.time()
        self.pausing = self.pause_at is not None and now >= self.pause_at
        if self.pausing or (self.every and n_samples % self.every == 0) or (
                self.seconds and now - self._last >= self.seconds):
            self.engine.dead = False

    def write(self, session):
        """The engine's command: checkpoint now, then pause the run if its deadline has passed (run file
        status "paused", session.paused); on a full disk stop the run with the error kept in session.error
        (the driver reports it; what was written stays)."""
        self.engine.dead = True
        try:
            self.save(session)
            if self.pausing:
                session.runfile.set_attrs(status="paused")
                session.paused = True
                O.pause()
        except OSError as e:
            session.error = str(e)
            O.pause()

    def save(self, session):
        rf = session.runfile
        rf.flush()
        d = os.path.dirname(os.path.abspath(self.run_path))
        size = getattr(self, "_size", 0) or BYTES_PER_BODY * len(O.bodies)       # the last one's, or a guess
        need = COEXIST * size
        free = shutil.disk_usage(d).free
        if free < need:
            again = ("it resumes from checkpoint %d" % self.k if self.k else
                     "it starts again: no checkpoint was written yet")
            raise DiskFull("disk full: %.3g MB free in %s, a checkpoint needs %.3g MB; free space there and run the "
                           "same command again (%s)" % (free / 1e6, d, need / 1e6, again))
        self.k += 1
        folder = "%s.ckpt-%d" % (os.path.basename(self.run_path), self.k)
        full = os.path.join(os.path.dirname(self.run_path), folder)
        if os.path.exists(full):
            shutil.rmtree(full)
        os.makedirs(full)
        files, scalars = save_scene_state(full, session)
        last = {e.label: e.iterLast for e in O.engines if e.label in PERIODIC_LABELS}
        state = dict(k=self.k, iter=O.iter, time=O.time, t_start=session.t_start, rows=rf.rows(),
                     recorder=session.recorder.state(), iter_last=last)
        if scalars is not None:
            state["fluid"] = scalars
        state["files"] = {n: _sha256(os.path.join(full, n)) for n in files}
        self._size = sum(os.path.getsize(os.path.join(full, n)) for n in files)
        with open(os.path.join(full, "state.json"), "w") as f:
            json.dump(state, f)
        tmp = _pointer(self.run_path) + ".part"
        with open(tmp, "w") as f:
            json.dump(dict(k=self.k, folder=folder), f)
        os.replace(tmp, _pointer(self.run_path))
        old = os.path.join(os.path.dirname(self.run_path), "%s.ckpt-%d" % (os.path.basename(self.run_path), self.k - 2))
        if os.path.isdir(old):
            shutil.rmtree(old)
        self._last = time.time()
