"""Figure-ready records of finished runs: ``results/<preset>/<run name>.h5``, committed, read like run files.

A record is a small HDF5 file with the layout of a run file (engines/runfile.py), so every reader of run
files reads it too: the run's attributes (resolved config, provenance: git commit, YADE version, seed,
wall time, packing, start state), ``summary`` (JSON of analysis.study.summarize on the full-resolution
run), the series decimated to at most ``MAX_SERIES`` rows and the profiles to at most ``MAX_PROFILES``
(every k-th row, the last kept; the row of the peak |vx_top| kept too), and ``sha256``, a checksum over
every dataset and the summary, verified on each read. A record that fails the check, or whose config
does not give its own name back, is refused with its path. What is in results/ is never run again.
"""
import hashlib
import json
import os

import h5py
import numpy as np

__all__ = ["RecordError", "MAX_SERIES", "MAX_PROFILES", "record_path", "write_record", "read_record",
           "verify_record", "list_records"]

MAX_SERIES = 2000        # rows: 2000 x ~20 series x 4 bytes ~ 0.16 MB raw, ~0.1 MB gzipped
MAX_PROFILES = 200       # rows of (slab) profiles
DROPPED = ("t_forcing", "P_base_applied")   # t - ramp_time; the base pressure the fluid last applied (= P_base)
GRIDS = ("P_grid", "phi_grid")              # kept as row means over x (what analysis.momentum reads)
JSON_ATTRS = ("config", "engines", "sources", "summary")
FLOAT32_OK = ("series",)  # series are stored in float32 except these, which need double precision
DOUBLE = ("t", "t_forcing", "x_top", "y_top", "h")


class RecordError(ValueError):
    """A results record is unreadable, damaged, or not what its name says (message names the path)."""


def record_path(results_dir, preset, name):
    return os.path.join(results_dir, preset, name + ".h5")


def _keep(n, cap, also=()):
    """Row indices: every k-th of n so that at most ~cap remain, the last, and the extra rows also."""
    if n <= cap:
        return np.arange(n)
    k = int(np.ceil(n / cap))
    idx = set(range(0, n, k)) | {n - 1} | {int(i) for i in also if 0 <= i < n}
    return np.array(sorted(idx))


def _digest(groups, summary):
    h = hashlib.sha256()
    for g in ("series", "profiles"):
        for name in sorted(groups[g]):
            a = np.ascontiguousarray(groups[g][name])
            h.update(("%s/%s%s%s" % (g, name, a.dtype.str, a.shape)).encode())
            h.update(a.tobytes())
    h.update(json.dumps(summary, sort_keys=True, default=float).encode())
    return h.hexdigest()


def write_record(path, attrs, series, profiles, summary):
    """Write the record of one run atomically (temporary file, then rename); returns its size [bytes]."""
    n = min((len(v) for v in series.values()), default=0)
    peak = [int(np.argmax(np.abs(series["vx_top"][:n])))] if "vx_top" in series and n else []
    rows = _keep(n, MAX_SERIES, peak)
    data = {"series": {}, "profiles": {}}
    for k, v in series.items():
        if k in DROPPED:
            continue
        v = np.asarray(v[:n])[rows]
        data["series"][k] = v if k in DOUBLE else v.astype(np.float32)
    m = min((len(v) for v in profiles.values()), default=0)
    prows = _keep(m, MAX_PROFILES)
    for k, v in profiles.items():
        v = np.asarray(v[:m])[prows]
        if k in GRIDS:
            v = v.mean(axis=-1, keepdims=True)
        data["profiles"][k] = v.astype(np.float32 if k != "t" else np.float64)
    summary = json.loads(json.dumps(summary, default=_jsonable))
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".part"
    with h5py.File(tmp, "w") as f:
        for k, v in attrs.items():
            if k in JSON_ATTRS or isinstance(v, (dict, list)):
                f.attrs[k] = json.dumps(v, default=_jsonable)
            else:
                f.attrs[k] = v
        f.attrs["summary"] = json.dumps(summary)
        f.attrs["sha256"] = _digest(data, summary)
        f.attrs["record_of"] = os.path.basename(path)[:-3]
        for g in ("series", "profiles"):
            grp = f.create_group(g)
            for k, v in data[g].items():
                grp.create_dataset(k, data=v, compression="gzip", compression_opts=6, shuffle=True,
                                   fletcher32=True)
    os.replace(tmp, path)
    return os.path.getsize(path)


def _jsonable(v):
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, bytes):
        return v.decode()
    raise TypeError("not JSON: %r" % (v,))


def read_record(path):
    """(attrs, series, profiles) of a record, like engines.runfile.read_run; attrs["summary"] decoded.
    Raises RecordError naming the path when it is unreadable or its checksum does not match."""
    try:
        with h5py.File(path, "r") as f:
            attrs = {k: f.attrs[k] for k in f.attrs}
            data = {g: {k: f[g][k][()] for k in f[g]} for g in ("series", "profiles")}
    except (OSError, KeyError) as e:
        raise RecordError("results record %s is unreadable (%s): restore it with git checkout, or delete it "
                          "and rerun the run" % (path, e)) from None
    for k in JSON_ATTRS:
        if k in attrs:
            attrs[k] = json.loads(attrs[k])
    if attrs.get("sha256") != _digest(data, attrs.get("summary", {})):
        raise RecordError("results record %s fails its checksum: restore it with git checkout, or delete it and "
                          "rerun the run" % path)
    return attrs, data["series"], data["profiles"]


def verify_record(path, expected_name=None):
    """read_record, and check the record is the run it is named for (its config hashes to its name)."""
    from catalog.naming import physics_hash
    attrs, s, prof = read_record(path)
    name = os.path.basename(path)[:-3]
    if attrs.get("record_of") != name or (expected_name and expected_name != name):
        raise RecordError("results record %s holds run %r, not %r" % (path, attrs.get("record_of"), expected_name or name))
    if not name.endswith(physics_hash(attrs["config"])) and not attrs["config"].get("output.name"):
        raise RecordError("results record %s: its config does not hash to its name (provenance mismatch)" % path)
    return attrs, s, prof


def list_records(results_dir, preset):
    """Paths of the records of a preset, sorted."""
    folder = os.path.join(results_dir, preset)
    if not os.path.isdir(folder):
        return []
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".h5"))
