"""Why some keys are left out of a run's physics hash: the run names' compatibility with the runs made before
those keys existed (store/naming.py reads it). A key added later, at the value that reproduces the runs
made before it, is left out of every hash while it holds that value, so those runs keep their names (and
their records stay theirs); a key that cannot change a run (a pore-fluid key of a dry run, where a
replicate is perturbed without a replicate) is left out of it. Nothing here changes the physics.
"""

__all__ = ["NON_PHYSICS", "LATE_FLUID_KEYS", "LATE_DEFAULTS", "left_out"]

NON_PHYSICS = ("output.", "numerics.threads")
# pore-fluid keys added after the first study runs: they cannot change a dry run, and leaving them out of
# dry runs' hashes keeps those runs' names (a wet run's name changes with them, as its physics does)
LATE_FLUID_KEYS = ("fluid.wall_spreading", "fluid.phi_clip_min", "fluid.carman_kozeny_exponent")
# keys added later still, at the value that reproduces the runs made before them: left out of every hash
# while they hold it, so those runs keep their names
LATE_DEFAULTS = {"fluid.carman_kozeny_exponent": 2.0, "fluid.drag": "nodal_gradient", "grains.contact_law": "linear_viscoelastic",
                 "forcing.velocity_over_vstar": 0.0, "forcing.velocity_step_t0": 0.0,
                 "forcing.velocity_after_over_vstar": 0.0, "forcing.velocity_period_t0": 0.0,
                 "forcing.velocity_start": "rest", "failure.observe_cycles": 0.0}


def _irrelevant(flat):
    """Keys that cannot change this run: where a replicate is perturbed means nothing without a replicate or
    for a ramp start (perturbed before its ramp either way); "cycle" is how replicates were made before the
    key existed, so those runs keep their names."""
    if (not flat.get("start.replicate", 0) or flat.get("start.kind") == "ramp"
            or flat.get("start.perturb", "cycle") == "cycle"):
        return ("start.perturb",)
    return ()


def left_out(flat, wet):
    """The keys of resolved flat config ``flat`` that its physics hash leaves out (module docstring): output
    keys, the late pore-fluid keys of a dry run (``wet`` False), keys that cannot change this run, and the late
    keys at their old value."""
    skip = (() if wet else LATE_FLUID_KEYS) + _irrelevant(flat)
    return {k for k, v in flat.items() if k.startswith(NON_PHYSICS) or k in skip
            or (k in LATE_DEFAULTS and v == LATE_DEFAULTS[k])}
