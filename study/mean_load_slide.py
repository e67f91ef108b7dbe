"""Did a cyclic run's start from rest slide at the cycle's mean load? Read from the hold's record or run file.

A start from rest is a hold at the cycle's mean load (engines/start.py, configs/hold.py). A hold that runs
to ``start.max_hold_t0`` without coming to rest is not an error of the run but an outcome of its draw: the
layer slides before any cycle, at every frequency (analysis.failure.MEAN_LOAD_SLIDE; docs/analysis.md,
"A start that slides at the mean load"). Its record, ``results/<preset>/<hold run name>.npz``, is written
by collect_results.py like any run's, so a fresh machine knows the outcome without holding again, and the
study counts every cyclic row on that start as done. No YADE here.
"""
import os

from store import records
from store.naming import run_name, run_path
from store.runfile import RunFileError, read_run
from store.status import run_status

__all__ = ["hold_files", "slid_source", "hold_summary"]

_CACHE = {}      # (path, mtime, size) -> slid: study tables poll many rows sharing one hold


def hold_files(p, root, results_dir=None):
    """(run file, record path) of the hold that makes cyclic Params p's start from rest, or (None, None)."""
    if not p.from_rest:
        return None, None
    from configs.hold import hold_params
    hp = hold_params(p)
    return run_path(hp, root), records.record_path(results_dir or os.path.join(root, "results"), hp.preset, run_name(hp))


def hold_summary(path):
    """analysis.summary.summarize of a hold's record or finished run file (RecordError / RunFileError if unreadable)."""
    from analysis.summary import summarize
    if path.endswith(".npz"):
        return records.verify_record(path)[0]["summary"]
    return summarize(*read_run(path))


def _slid(path):
    st = os.stat(path)
    key = (path, st.st_mtime_ns, st.st_size)
    if key not in _CACHE:
        _CACHE[key] = bool(hold_summary(path).get("slid"))
    return _CACHE[key]


def slid_source(run_file, record):
    """The hold's record, or its failed run file, when the hold slid at the mean load; else None. A damaged
    record raises RecordError naming it; a run file that is not a finished, failed hold counts as not slid."""
    if record and os.path.exists(record):
        return record if _slid(record) else None
    if run_file and run_status(run_file) == "failed":
        try:
            return run_file if _slid(run_file) else None
        except RunFileError:
            return None
    return None
