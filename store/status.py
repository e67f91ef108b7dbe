"""Status of a run file, and the exclusive lock a live run holds on it.

A run holds ``<run>.h5.lock`` (fcntl.flock, exclusive, non-blocking) for its whole life and writes its
host and pid into it. A second process on the same run is refused at once, naming the holder. The lock
dies with its process (kill -9 included), so a run file whose status is "running" and whose lock is free
is *dead*: its next run resumes it from its checkpoint, or starts it again. A run that stopped itself at a
wall-clock deadline (``pause_at``: engines/checkpoint.py) is *paused*: status "paused", a checkpoint written
at the stop, so its next run resumes it losing nothing.
"""
import fcntl
import json
import os
import socket

from store.runfile import RunFileError, read_attr, read_status

__all__ = ["RunLocked", "RunLock", "lock_holder", "live_runs", "run_status", "STATUSES", "undersampled",
           "file_undersampled", "SAMPLING_KEYS"]

# the output keys that set when a run samples and profiles (configs/params.py sample_dt, profile_samples),
# with the value a run file made before the key existed behaved as
SAMPLING_KEYS = {"output.samples_per_period": None, "output.min_sample_t0": None, "output.max_samples": None,
                 "output.profile_every": None, "output.profiles_per_period": 0, "output.max_sample_over_window": 0.0}

STATUSES = ("complete", "running", "paused", "dead", "failed", "unreadable", "missing")


class RunLocked(RuntimeError):
    """Another live process holds the run's lock."""


def _lock_path(path):
    return path + ".lock"


class RunLock:
    """Exclusive lock of one run file, held from acquire() until release() or the process's end."""

    def __init__(self, path):
        self.path = path
        self._fd = None

    def acquire(self):
        os.makedirs(os.path.dirname(os.path.abspath(self.path)) or ".", exist_ok=True)
        fd = os.open(_lock_path(self.path), os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.read(fd, 200).decode(errors="replace").strip() or "unknown process"
            os.close(fd)
            raise RunLocked("run file %s is in use by %s: wait for it, or stop that process" % (self.path, holder)) from None
        os.ftruncate(fd, 0)
        os.write(fd, ("%s pid %d" % (socket.gethostname(), os.getpid())).encode())
        self._fd = fd
        return self

    def release(self):
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def __enter__(self):
        return self.acquire()

    def __exit__(self, *exc):
        self.release()


def lock_holder(path):
    """'host pid N' of the live process holding the run's lock, or None if nobody holds it."""
    lp = _lock_path(path)
    if not os.path.exists(lp):
        return None
    fd = os.open(lp, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except BlockingIOError:
        text = os.read(fd, 200).decode(errors="replace").strip()
        return text or "unknown process"
    else:
        fcntl.flock(fd, fcntl.LOCK_UN)
        return None
    finally:
        os.close(fd)


def checkpoint_pointer(path):
    """The file naming a run's newest checkpoint folder, ``<run>.ckpt.json`` (written by engines/checkpoint.py)."""
    return path + ".ckpt.json"


def checkpoint_progress(path):
    """Simulated time [s] past its t = 0 that a run's newest checkpoint holds (``<run>.ckpt.json`` and its
    folder's state.json, engines/checkpoint.py), or 0.0 without a readable one: what a resumed dead run
    need not simulate again. Not verified against its checksums (the resume does that)."""
    try:
        with open(checkpoint_pointer(path)) as f:
            folder = json.load(f)["folder"]
        with open(os.path.join(os.path.dirname(path), folder, "state.json")) as f:
            state = json.load(f)
        return max(0.0, float(state["time"]) - float(state["t_start"]))
    except (OSError, ValueError, KeyError, TypeError):
        return 0.0


def live_runs(folder):
    """Run files in folder whose lock a live process holds, whatever study or table they belong to."""
    if not os.path.isdir(folder):
        return []
    runs = (os.path.join(folder, n[:-len(".lock")]) for n in sorted(os.listdir(folder)) if n.endswith(".h5.lock"))
    return [r for r in runs if lock_holder(r)]


def run_status(path):
    """One of STATUSES: 'running' is a live run (its lock held), 'dead' an unfinished one nobody runs,
    'paused' one that stopped itself at its deadline after a checkpoint (a live one resuming it is 'running')."""
    if not os.path.exists(path):
        return "running" if lock_holder(path) else "missing"   # a live run still making its start state
    try:
        st = read_status(path)
    except RunFileError:
        return "running" if lock_holder(path) else "unreadable"
    if st in ("running", "paused"):
        return "running" if lock_holder(path) else ("dead" if st == "running" else "paused")
    return st


def undersampled(sample_dt, p):
    """True if a run sampled every ``sample_dt`` [s] (its run file's or record's attribute) samples sparser
    than Params p ask (p.sample_steps p.dt) by more than one DEM step (earlier recorded runs sit one step
    above today's interval: an older rounding of sample_dt to steps, measured on the paper records): e.g. a 0.5-5 Hz paper run made before
    output.max_sample_over_window, whose failure criterion missed slips shorter than its sample interval
    (docs/analysis.md, "Slip rate"). Such a run is run again."""
    return sample_dt is not None and float(sample_dt) > (p.sample_steps + 1) * p.dt * (1.0 + 1e-6)


def file_undersampled(path, p):
    """:func:`undersampled` for an existing, readable run file (False if it is missing or unreadable)."""
    try:
        return os.path.exists(path) and undersampled(read_attr(path, "sample_dt"), p)
    except RunFileError:
        return False
