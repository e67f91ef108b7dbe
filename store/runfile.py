"""One HDF5 file per run, appended in chunks so that a killed run keeps everything flushed before.

Layout::

    /attrs            config (JSON of every resolved key), preset, yade_version, git_commit, machine, seed,
                      t0, vstar, dt, f_sim, length, wall_area, packing, phi0, h0, status
    /series/<name>    1D time series, one row per sample (see engines.recorder for names and units)
    /profiles/<name>  2D (sample, slab) arrays; /profiles/y_centre the slab centres at each sample

The file is opened, extended and closed at each flush, never kept open between flushes, so a SIGKILL
leaves a readable file whose datasets hold every flushed row. ``status`` is "running" until
:meth:`RunFile.finish` sets "complete" (or "failed").
"""
import json
import os
import shutil
import subprocess

import h5py
import numpy as np

from configs import ROOT as REPO

__all__ = ["code_provenance", "diff_of", "RunFile", "RunFileError", "git_commit", "machine", "read_attr", "read_run", "read_status"]

JSON_ATTRS = ("config", "engines", "sources", "machine")   # attributes stored as JSON text
MIN_FREE = 10e6                                  # bytes a flush needs free (a flush writes far less)


class RunFileError(OSError):
    """A run file is unreadable or damaged (the message names the path)."""


def git_commit(repo=None):
    """HEAD commit of the repository, with '+dirty' when the work tree has changes ('unknown' outside git)."""
    repo = repo or REPO
    try:
        head = subprocess.run(["git", "-C", repo, "rev-parse", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", repo, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return head + ("+dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


DIFF_KEEP_BYTES = 40_000   # a diff larger than this, compressed, is kept by its sha256 alone (records <= 150 kB)


def code_provenance(repo=None):
    """{git_commit, and when the work tree holds uncommitted changes to tracked files: git_dirty_files (their
    paths), git_diff (``git diff HEAD``, zlib-compressed and base64, or its sha256 when larger than
    DIFF_KEEP_BYTES), git_diff_sha256}: with it a run made by code no commit holds leads back to its code
    (``git apply`` on the commit; store.runfile.diff_of reads it back)."""
    import base64
    import hashlib
    import zlib
    repo = repo or REPO
    out = dict(git_commit=git_commit(repo))
    if not out["git_commit"].endswith("+dirty"):
        return out
    files = subprocess.run(["git", "-C", repo, "diff", "HEAD", "--name-only"], capture_output=True,
                           text=True).stdout.split()
    diff = subprocess.run(["git", "-C", repo, "diff", "HEAD"], capture_output=True).stdout
    packed = base64.b64encode(zlib.compress(diff, 9)).decode()
    out.update(git_dirty_files=files, git_diff_sha256=hashlib.sha256(diff).hexdigest(),
               git_diff=packed if len(packed) <= DIFF_KEEP_BYTES else "")
    return out


def diff_of(attrs):
    """The uncommitted diff a run was made with (bytes), b"" for a clean commit, None if only its hash was kept."""
    import base64
    import zlib
    if not str(attrs.get("git_commit", "")).endswith("+dirty"):
        return b""
    packed = attrs.get("git_diff")
    return zlib.decompress(base64.b64decode(packed)) if packed else None


def machine():
    """The CPU a run stepped on: its model name and the SIMD features numpy finds on it (FMA3 and AVX2 among
    them also choose glibc's libm path). A wet start made again on another CPU is another draw
    (docs/choices.md, "Where a run is reproducible")."""
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            model = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), model)
    except OSError:
        pass
    try:
        from numpy.core._multiarray_umath import __cpu_dispatch__, __cpu_features__
        simd = [k for k in __cpu_dispatch__ if __cpu_features__.get(k)]
    except ImportError:
        simd = []
    return dict(cpu=model, numpy_simd=simd)


class RunFile:
    """Buffered appender of named series and profiles to one HDF5 file."""

    def __init__(self, path, attrs, overwrite=False, flush_rows=50):
        self.path = path
        self.flush_rows = flush_rows
        self._buf = {"series": {}, "profiles": {}}
        if os.path.exists(path) and not overwrite:
            raise FileExistsError("run file %s exists; pass output.overwrite=true to replace it" % path)
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        tmp = path + ".part"
        with h5py.File(tmp, "w") as f:
            for k, v in attrs.items():
                f.attrs[k] = json.dumps(v) if isinstance(v, (dict, list)) else v
            f.attrs["status"] = "running"
            f.create_group("series")
            f.create_group("profiles")
        os.replace(tmp, path)

    def append(self, group, row):
        """Queue one row: {name: scalar or 1D array}; flushed every flush_rows rows of 'series'."""
        buf = self._buf[group]
        for k, v in row.items():
            buf.setdefault(k, []).append(np.asarray(v, dtype=float))
        if group == "series" and len(buf[next(iter(buf))]) >= self.flush_rows:
            self.flush()

    def flush(self):
        if not any(self._buf[g] for g in self._buf):
            return
        free = shutil.disk_usage(os.path.dirname(os.path.abspath(self.path))).free
        if free < MIN_FREE:             # h5py on a full disk can leave a file it then crashes on
            raise OSError("disk full: %.3g MB free for run file %s; free space and run the same command again "
                          "(it resumes from its last checkpoint)" % (free / 1e6, self.path))
        with h5py.File(self.path, "a") as f:
            for group, buf in self._buf.items():
                g = f[group]
                for name, rows in buf.items():
                    data = np.stack(rows)
                    if name not in g:
                        g.create_dataset(name, data=data, maxshape=(None,) + data.shape[1:],
                                         chunks=(max(64, len(rows)),) + data.shape[1:], fletcher32=True)
                    else:
                        ds = g[name]
                        n = ds.shape[0]
                        ds.resize(n + data.shape[0], axis=0)
                        ds[n:] = data
                buf.clear()
            f.flush()

    @classmethod
    def reopen(cls, path, rows, flush_rows=50):
        """Continue an existing run file, cut back to ``rows`` = {"group/name": n} (a checkpoint's rows)."""
        self = cls.__new__(cls)
        self.path, self.flush_rows = path, flush_rows
        self._buf = {"series": {}, "profiles": {}}
        with h5py.File(path, "a") as f:
            for group in ("series", "profiles"):
                for name in list(f[group]):
                    key = group + "/" + name
                    if key in rows:
                        f[group][name].resize(rows[key], axis=0)
                    else:
                        del f[group][name]
            f.attrs["status"] = "running"
        return self

    def rows(self):
        """{"group/name": rows on disk} (call after flush)."""
        with h5py.File(self.path, "r") as f:
            return {g + "/" + k: int(f[g][k].shape[0]) for g in ("series", "profiles") for k in f[g]}

    def set_attrs(self, **attrs):
        self.flush()
        with h5py.File(self.path, "a") as f:
            for k, v in attrs.items():
                f.attrs[k] = json.dumps(v) if isinstance(v, (dict, list)) else v

    def finish(self, status="complete", **attrs):
        self.set_attrs(status=status, **attrs)


def read_status(path):
    """The run file's ``status`` attribute ("running" until finished); RunFileError if it is unreadable."""
    try:
        with h5py.File(path, "r") as f:
            return str(f.attrs.get("status", "running"))
    except OSError as e:
        raise RunFileError("run file %s is unreadable (%s)" % (path, e)) from None


def read_attr(path, key, default=None):
    """One attribute of a run file (JSON ones decoded), default if absent; RunFileError if unreadable."""
    try:
        with h5py.File(path, "r") as f:
            v = f.attrs.get(key, default)
    except OSError as e:
        raise RunFileError("run file %s is unreadable (%s)" % (path, e)) from None
    return json.loads(v) if key == "config" and isinstance(v, str) else v


def read_run(path):
    """Read a run file into plain dicts: (attrs, series, profiles); config attrs decoded from JSON.
    Raises RunFileError naming the path when the file is truncated or a dataset fails its checksum."""
    try:
        with h5py.File(path, "r") as f:
            attrs = {k: f.attrs[k] for k in f.attrs}
            series = {k: f["series"][k][()] for k in f["series"]}
            profiles = {k: f["profiles"][k][()] for k in f["profiles"]}
    except (OSError, KeyError) as e:
        raise RunFileError("run file %s is unreadable or damaged (%s): delete it and run it again" % (path, e)) from None
    for k in JSON_ATTRS:
        if k in attrs:
            attrs[k] = json.loads(attrs[k])
    n = min((len(v) for v in series.values()), default=0)   # a killed run may have ragged tails
    series = {k: v[:n] for k, v in series.items()}
    return attrs, series, profiles
