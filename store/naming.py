"""Run names: what a run is, readable, plus a hash of every key that changes its physics.

``run_name(p)`` = ``<kind>_<preset>_<prep>_s<seed>[_f<Hz>_m<mean>_a<amp>][_rate<r>][_v<V/V*>[_to<V/V*>]][_tau0][_r<k>]_<hash>``
(or ``output.name`` when set). The hash covers every resolved key but ``output.*`` and
``numerics.threads``, so two runs of different physics never share a file, and the same row of any
table, on any machine, names the same run (a rerun finds and skips or resumes it).
"""
import hashlib
import json
import os

from store.name_history import NON_PHYSICS, left_out
from physics.forcing import is_wet

__all__ = ["physics_hash", "run_name", "run_path", "NON_PHYSICS"]   # NON_PHYSICS: store/name_history.py


def physics_hash(flat, n=8):
    """Short sha1 of every key of a resolved flat config that changes the simulated physics (the keys
    store/name_history.py leaves out, to keep the names of runs made before them, aside)."""
    out = left_out(flat, is_wet(flat["forcing.kind"]))
    items = sorted((k, v) for k, v in flat.items() if k not in out)
    return hashlib.sha1(json.dumps(items).encode()).hexdigest()[:n]


def run_name(p):
    """Run-file stem of Params p (module docstring)."""
    if p.output.name:
        return p.output.name
    fc = p.forcing
    parts = [fc.kind, p.preset, p.prep.kind, "s%d" % p.layer.seed]
    if p.periodic:
        parts += ["f%g" % fc.frequency, "m%g_a%g" % (fc.mean_over_sigma0, fc.amplitude_over_sigma0)]
    elif p.ramp:
        parts.append("rate%g" % fc.rate_over_sigma0)
    elif p.velocity_driven:
        parts.append("v%g" % fc.velocity_over_vstar + ("_to%g" % fc.velocity_after_over_vstar if fc.velocity_step_t0 else ""))
    if p.load.tau_over_sigma0 == 0:
        parts.append("tau0")
    if p.start.replicate:
        parts.append("r%d" % p.start.replicate)
    parts.append(physics_hash(p.flat))
    return "_".join(parts)


def run_path(p, root):
    """Run file [path] of p: output.dir (relative to root unless absolute) / run_name(p).h5."""
    out = p.output.dir if os.path.isabs(p.output.dir) else os.path.join(root, p.output.dir)
    return os.path.join(out, run_name(p) + ".h5")
