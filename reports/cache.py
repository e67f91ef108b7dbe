"""Which generated blocks need writing again: each block is keyed by a digest of the code that writes it and of every
file it read (or looked for) when it was last written, kept in docs/blocks.json beside the sha1 of its lines. A block
whose digest is unchanged and whose text in its page still hashes to the kept sha1 is what its generator would write
now, without running it; only the others are generated again (yade_scripts/update_docs.py, tests/reports/test_docs.py).

``traced(generate)`` runs a generator and returns (lines, inputs): the repository's files it opened, tested for or
listed while it ran (builtins.open, os.path.exists / isfile / isdir, os.listdir, glob.glob) under results/, configs/
and docs/data/ (INPUT_FOLDERS: what a clone has; runs/ and packings/ are this machine's, and the blocks are written
from the records alone). ``digest(inputs)`` hashes the code (every .py of physics, configs, store, analysis, study, reports and
configs/*.toml) and each input's content, its absence or its listing. No YADE.
"""
import builtins
import glob as _glob
import hashlib
import json
import os
from contextlib import contextmanager

from configs import ROOT

__all__ = ["CACHE", "CODE_FOLDERS", "traced", "digest", "lines_sha", "load", "save"]

CACHE = os.path.join(ROOT, "docs", "blocks.json")
CODE_FOLDERS = ("physics", "configs", "store", "analysis", "study", "reports")
_code = None


INPUT_FOLDERS = ("results", "configs", "docs/data")   # what a block may read that a clone has (runs/, packings/: not)


def _rel(path):
    try:
        p = os.path.relpath(os.path.abspath(os.fsdecode(os.fspath(path))), ROOT)
    except (TypeError, ValueError):
        return None
    return p if p.split(os.sep)[0] in INPUT_FOLDERS or p.startswith("docs/data") else None


@contextmanager
def _tracing(seen):
    saved = builtins.open, os.path.exists, os.path.isfile, os.path.isdir, os.listdir, _glob.glob

    def wrap(fn, kind):
        def inner(path, *a, **kw):
            rel = _rel(path) if isinstance(path, (str, bytes, os.PathLike)) else None
            if rel is not None:
                seen.add((kind, rel))
            return fn(path, *a, **kw)
        return inner
    builtins.open = wrap(saved[0], "file")
    os.path.exists, os.path.isfile, os.path.isdir = (wrap(f, "file") for f in saved[1:4])
    os.listdir, _glob.glob = wrap(saved[4], "list"), wrap(saved[5], "glob")
    try:
        yield
    finally:
        builtins.open, os.path.exists, os.path.isfile, os.path.isdir, os.listdir, _glob.glob = saved


def traced(generate):
    """(lines of generate(), sorted [(kind, path)] it read, tested for or listed)."""
    seen = set()
    with _tracing(seen):
        lines = generate()
    return lines, sorted(seen)


def _code_digest():
    global _code
    if _code is None:
        h = hashlib.sha1()
        files = sorted(f for d in CODE_FOLDERS for f in _glob.glob(os.path.join(ROOT, d, "*.py")))
        files += sorted(_glob.glob(os.path.join(ROOT, "configs", "*.toml")))
        for f in files:
            h.update(os.path.relpath(f, ROOT).encode())
            with open(f, "rb") as fh:
                h.update(fh.read())
        _code = h.hexdigest()
    return _code


def _input_digest(kind, rel):
    path = os.path.join(ROOT, rel)
    if kind == "glob":
        return json.dumps(sorted(os.path.relpath(p, ROOT) for p in _glob.glob(path)))
    if kind == "list" or os.path.isdir(path):
        return json.dumps(sorted(os.listdir(path))) if os.path.isdir(path) else "absent"
    if not os.path.isfile(path):
        return "absent"
    with open(path, "rb") as fh:
        return hashlib.sha1(fh.read()).hexdigest()


def digest(inputs):
    """sha1 of the code and of every input's content (or absence, or listing)."""
    h = hashlib.sha1(_code_digest().encode())
    for kind, rel in inputs:
        h.update(("%s %s %s\n" % (kind, rel, _input_digest(kind, rel))).encode())
    return h.hexdigest()


def lines_sha(lines):
    return hashlib.sha1("\n".join(lines).encode()).hexdigest()


def load():
    """{block id: {"digest", "lines", "inputs"}} of docs/blocks.json ({} without it); the file keeps each input path
    once (``paths``) and a block's inputs as [kind, index] pairs."""
    try:
        with open(CACHE) as fh:
            kept = json.load(fh)
    except (OSError, ValueError):
        return {}
    paths = kept.get("paths", [])
    return {bid: dict(b, inputs=[(kind, paths[i]) for kind, i in b["inputs"]]) for bid, b in kept.get("blocks", {}).items()}


def save(cache):
    paths = sorted({rel for b in cache.values() for _, rel in b["inputs"]})
    index = {rel: i for i, rel in enumerate(paths)}
    kept = dict(paths=paths, blocks={bid: dict(b, inputs=[[kind, index[rel]] for kind, rel in b["inputs"]])
                                     for bid, b in cache.items()})
    with open(CACHE + ".part", "w") as fh:
        json.dump(kept, fh, sort_keys=True, separators=(",", ":"))
        fh.write("\n")
    os.replace(CACHE + ".part", CACHE)
