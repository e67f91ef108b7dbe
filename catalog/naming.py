"""Run names: what a run is, readable, plus a hash of every key that changes its physics.

``run_name(p)`` = ``<kind>_<preset>_<prep>_s<seed>[_f<Hz>_m<mean>_a<amp>][_rate<r>][_tau0][_r<k>]_<hash>``
(or ``output.name`` when set). The hash covers every resolved key but ``output.*`` and
``numerics.threads``, so two runs of different physics never share a file, and the same row of any
table, on any machine, names the same run (a rerun finds and skips or resumes it).
"""
import hashlib
import json
import os

__all__ = ["physics_hash", "run_name", "run_path", "NON_PHYSICS"]

NON_PHYSICS = ("output.", "numerics.threads")
# pore-fluid keys added after the first study runs: they cannot change a dry run, and leaving them out of
# dry runs' hashes keeps those runs' names (a wet run's name changes with them, as its physics does)
LATE_FLUID_KEYS = ("fluid.wall_spreading", "fluid.phi_clip_min", "fluid.carman_kozeny_exponent")
# keys added later still, at the value that reproduces the runs made before them: left out of every hash
# while they hold it, so those runs keep their names
LATE_DEFAULTS = {"fluid.carman_kozeny_exponent": 2.0, "grains.contact_law": "linear_viscoelastic",
                 "forcing.velocity_over_vstar": 0.0, "forcing.velocity_step_t0": 0.0,
                 "forcing.velocity_after_over_vstar": 0.0}


def _irrelevant(flat):
    """Keys that cannot change this run: where a replicate is perturbed means nothing without a replicate or
    for a ramp start (perturbed before its ramp either way); "cycle" is how replicates were made before the
    key existed, so those runs keep their names."""
    if (not flat.get("start.replicate", 0) or flat.get("start.kind") == "ramp"
            or flat.get("start.perturb", "cycle") == "cycle"):
        return ("start.perturb",)
    return ()


def physics_hash(flat, n=8):
    """Short sha1 of every key of a resolved flat config that changes the simulated physics."""
    from physics.forcing import is_wet          # pure numpy
    skip = (() if is_wet(flat["forcing.kind"]) else LATE_FLUID_KEYS) + _irrelevant(flat)
    items = sorted((k, v) for k, v in flat.items() if not k.startswith(NON_PHYSICS) and k not in skip
                   and not (k in LATE_DEFAULTS and v == LATE_DEFAULTS[k]))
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
