"""What a run recorded before a key existed ran with: the one place old records are brought up to today's keys.

A record or run file stores its whole resolved config (``attrs["config"]``); a key added to configs/base.toml
after the run was made is missing there. ``LEGACY`` gives, for every such key, the value that reproduces what
those runs did (not today's default, where the two differ), and :func:`upgrade_legacy` fills them in, so that
:func:`configs.params.params_of` can validate the record's config like any other. A key missing from a record
with no entry here is an error naming the key: a record this code cannot read as it was run.
"""
__all__ = ["LEGACY", "upgrade_legacy"]

LEGACY = {
    # added at the value that reproduces the runs before them (store/name_history.py keeps their names)
    "fluid.carman_kozeny_exponent": 2.0, "fluid.drag": "nodal_gradient", "grains.contact_law": "linear_viscoelastic",
    "forcing.velocity_over_vstar": 0.0, "forcing.velocity_step_t0": 0.0, "forcing.velocity_after_over_vstar": 0.0,
    "forcing.velocity_period_t0": 0.0, "forcing.velocity_start": "rest", "failure.observe_cycles": 0.0,
    # before these keys the runs did otherwise than today's default
    "start.perturb": "cycle",                    # replicates were perturbed on the shared start (docs/choices.md)
    "output.max_sample_over_window": 0.0,        # no cap on the sample interval (such runs are "undersampled")
    "output.profiles_per_period": 0,             # profiles every output.profile_every samples only
    "fluid.phi_clip_min": 0.0,                   # no nodal porosity floor (docs/stability.md)
    "fluid.wall_spreading": "centre",            # wall grains spread onto the wall row (docs/stability.md)
}


def upgrade_legacy(flat, known):
    """``flat`` (a record's dotted config) with every key of ``known`` (today's keys) it lacks set to its LEGACY
    value; raises KeyError naming a missing key that has none."""
    out = dict(flat)
    for key in known:
        if key not in out:
            if key not in LEGACY:
                raise KeyError(key)
            out[key] = LEGACY[key]
    return out
