"""Figure-ready records of finished runs: ``results/<preset>/<run name>.npz``, committed, read like run files.

A record is a compressed numpy archive (a fraction of the size HDF5's per-dataset metadata costs for
~30 small arrays) that :func:`read_record` returns as a run file's (attrs, series, profiles), so every
reader of run files reads it too: the run's attributes (resolved config, provenance: git commit, YADE version, seed,
wall time, packing, start state), ``summary`` (JSON of analysis.summary.summarize on the full-resolution
run), the series decimated to at most ``MAX_SERIES`` rows and the profiles to at most ``MAX_PROFILES``
(every k-th row, the last kept; the row of the peak |vx_top| kept too), and ``sha256``, a checksum over
every dataset and the summary, verified on each read. A record that fails the check, or whose config
does not give its own name back, is refused with its path. What is in results/ is never run again.
"""
import csv
import hashlib
import json
import os

import numpy as np


__all__ = ["PRE_FAILURE_CYCLES", "RecordError", "MAX_SERIES", "MAX_PROFILES", "record_path", "write_record", "read_record",
           "verify_record", "list_records", "write_csv", "write_json_record", "write_text", "csv_text"]

PRE_FAILURE_CYCLES = 3   # periods before a cyclic run's failure onset kept at full profile density: the window
#                          Figs. 7-8 and the momentum closure read (analysis/momentum.py pre_failure_window)
MAX_SERIES = 1200        # rows: 1200 x ~20 series x 4-8 bytes: ~0.1 MB a record (results/ <= 40 MB)
MAX_PROFILES = 150       # rows of (slab) profiles over the whole run, plus every row of the window below
PRE_FAILURE_PER_PERIOD = 25   # at most this many profiles a period kept there (issue 10 asks >= 20; a run
#                               sampled denser, e.g. by hand, would otherwise keep hundreds: ~1 kB each)
DROPPED = ("t_forcing", "P_base_applied")   # t - ramp_time; the base pressure the fluid last applied (= P_base)
GRIDS = ("P_grid", "phi_grid")              # kept as row means over x (what analysis.momentum reads)
DOUBLE = ("t", "t_forcing", "x_top", "y_top", "h")


class RecordError(ValueError):
    """A results record is unreadable, damaged, or not what its name says (message names the path)."""


def record_path(results_dir, preset, name):
    return os.path.join(results_dir, preset, name + ".npz")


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


def _pre_failure_rows(profiles, attrs, summary, m):
    """Profile rows within PRE_FAILURE_CYCLES periods before the failure onset (or the run's end if none)
    of a cyclic run: the momentum-balance figures' pre-failure window keeps every recorded profile, up to
    PRE_FAILURE_PER_PERIOD a period (every k-th of a denser series)."""
    if not m or "t" not in profiles or not attrs.get("period") or summary.get("mode") in (None, "ramp", "none"):
        return ()
    t = np.asarray(profiles["t"][:m])
    end = summary.get("t_fail")
    end = t[-1] if end is None else end
    rows = np.flatnonzero((t >= end - PRE_FAILURE_CYCLES * attrs["period"]) & (t <= end))
    return rows[_keep(len(rows), PRE_FAILURE_CYCLES * PRE_FAILURE_PER_PERIOD)]


MAX_BYTES = 150_000    # a record's size cap: a larger one is written again with its row caps halved


def write_record(path, attrs, series, profiles, summary, caps=(MAX_SERIES, MAX_PROFILES)):
    """Write the record of one run atomically (temporary file, then rename), within MAX_BYTES (its row caps
    halved until it fits: a thick layer's profiles have more slabs); returns its size [bytes]."""
    summary = dict(summary)        # its JSON form (an analysis.summary.Summary is a mapping)
    size = _write_record(path, attrs, series, profiles, summary, *caps)
    while size > MAX_BYTES and caps[1] > 10:
        caps = (caps[0] // 2 if size > 2 * MAX_BYTES else caps[0], caps[1] // 2)
        size = _write_record(path, attrs, series, profiles, summary, *caps)
    return size


def _write_record(path, attrs, series, profiles, summary, max_series, max_profiles):
    n = min((len(v) for v in series.values()), default=0)
    peak = [int(np.argmax(np.abs(series["vx_top"][:n])))] if "vx_top" in series and n else []
    rows = _keep(n, max_series, peak)
    data = {"series": {}, "profiles": {}}
    for k, v in series.items():
        if k in DROPPED:
            continue
        v = np.asarray(v[:n])[rows]
        data["series"][k] = v if k in DOUBLE else v.astype(np.float32)
    m = min((len(v) for v in profiles.values()), default=0)
    prows = _keep(m, max_profiles, _pre_failure_rows(profiles, attrs, summary, m))
    for k, v in profiles.items():
        v = np.asarray(v[:m])[prows]
        if k in GRIDS:
            v = v.mean(axis=-1, keepdims=True)
        data["profiles"][k] = v.astype(np.float32 if k != "t" else np.float64)
    summary = json.loads(json.dumps(summary, default=_jsonable))
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    meta = {k: v for k, v in attrs.items()}
    meta.update(summary=summary, sha256=_digest(data, summary), record_of=os.path.basename(path)[:-4])
    arrays = {"%s/%s" % (g, k): v for g in ("series", "profiles") for k, v in data[g].items()}
    arrays["attrs"] = np.array(json.dumps(meta, default=_jsonable))
    tmp = path + ".part.npz"
    np.savez_compressed(tmp, **arrays)
    os.replace(tmp, path)
    return os.path.getsize(path)


def _jsonable(v):
    if isinstance(v, (np.floating, np.integer, np.bool_)):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, bytes):
        return v.decode()
    raise TypeError("not JSON: %r" % (v,))


def read_record(path):
    """(attrs, series, profiles) of a record, like store.runfile.read_run; attrs["summary"] decoded.
    Raises RecordError naming the path when it is unreadable or its checksum does not match."""
    try:
        with np.load(path, allow_pickle=False) as z:
            attrs = json.loads(str(z["attrs"]))
            data = {"series": {}, "profiles": {}}
            for key in z.files:
                if "/" in key:
                    g, k = key.split("/", 1)
                    data[g][k] = z[key]
    except (OSError, ValueError, KeyError, EOFError) as e:
        raise RecordError("results record %s is unreadable (%s): restore it with git checkout, or delete it "
                          "and rerun the run" % (path, e)) from None
    except Exception as e:          # zipfile.BadZipFile and zlib errors on damaged bytes
        raise RecordError("results record %s is unreadable (%s: %s): restore it with git checkout, or delete it "
                          "and rerun the run" % (path, type(e).__name__, e)) from None
    if attrs.get("sha256") != _digest(data, attrs.get("summary", {})):
        raise RecordError("results record %s fails its checksum: restore it with git checkout, or delete it and "
                          "rerun the run" % path)
    return attrs, data["series"], data["profiles"]


def verify_record(path, expected_name=None):
    """read_record, and check the record is the run it is named for (its config hashes to its name)."""
    from store.naming import physics_hash
    attrs, s, prof = read_record(path)
    name = os.path.basename(path)[:-4]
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
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".npz"))


def write_csv(path, fields, rows):
    """rows (dicts) into a CSV at path (a figure-ready table of results/), floats to 6 significant digits,
    written beside it first (a killed write leaves the old file)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".part", "w", newline="") as f:
        w = csv.DictWriter(f, fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items() if k in fields})
    os.replace(path + ".part", path)


def write_json_record(path, record, made_by, root):
    """Write a script's JSON record (results/stability/*.json, results/accuracy/<preset>.json) atomically, with
    the script that made it and the code's provenance (store/runfile.py code_provenance of root)."""
    from store.runfile import code_provenance
    record = dict(record, made_by=made_by, **code_provenance(root))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".part", "w") as f:
        json.dump(record, f, indent=1, sort_keys=True)
    os.replace(path + ".part", path)
    return record


def write_text(path, text, root):
    """Write a generated results file (results/clocks.csv, results/thickness/regime_map.csv) atomically; returns
    its path relative to root."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".part", "w") as f:
        f.write(text)
    os.replace(path + ".part", path)
    return os.path.relpath(path, root)


def csv_text(fields, rows, fmt="%.4g"):
    """The text of a CSV of rows (dicts) over fields, floats formatted with fmt (the generated results tables:
    results/clocks.csv, results/thickness/regime_map.csv)."""
    import io
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (fmt % v if isinstance(v, float) else v) for k, v in r.items() if k in fields})
    return buf.getvalue()
