"""The runs of the accuracy study (yade_scripts/accuracy_study.py; docs/accuracy.md) and their record,
results/accuracy/<preset>.json, with the physics hash each was measured with (tests/analysis/test_accuracy.py fails
when the current defaults would measure a row differently: the tables cannot go stale silently). Pure: no YADE.

The scenes are the response of a loaded layer to one cycle before any slip, so that the reference is not
swamped by chaos: tau = 0 (no shear load, nothing to slip), the packing's own normal load sigma0 as the mean
(dry: no ramp; the layer starts where it was prepared, the same state for every knob, since a packing does not
depend on numerics or fluid keys), an amplitude of 0.07 sigma0 (dry) or a base pressure of 0.10 +- 0.05 sigma0
(wet), 1 kHz paper-equivalent (dry also 10 Hz, where a cycle is ~100 times more steps), one cycle. What is compared is deterministic: the layer's thickness h(t) (its
elastic swing) and the pore pressure (mean and at the top wall) against a refined reference run of the same
scene; a replicate (the reference's step changed by 1e-6) measures what round-off alone gives, the floor.
"""
import hashlib
import json
import os

from store.naming import physics_hash
from configs import ROOT, ConfigError, load_params

__all__ = ["DT_REF", "scenes", "cases", "record_path", "read_record", "stale_rows", "case_hash"]

DT_REF = 0.0375       # numerics.dt_over_tcrit of the dry reference (a quarter of the default 0.15)
# the scenes keep the h^2 frequency scaling they were measured with (at the small preset 1 kHz and 10 Hz are
# simulated at 9 kHz and 90 Hz): an accuracy scene is defined by its simulated cycle, whatever the preset's
# own scaling (docs/choices.md, "Frequencies of smaller layers"); at paper scale the scaling is the identity
SCENE_SCALING = True
LONG_SCENE_LEFT_OUT = ("paper",)   # presets without the dry 10 Hz scene: at paper scale its reference cycle is
#   7e5 steps (0.85 CPU-h for its five runs) for the knob the 1 kHz scene and the small preset resolve already


def scenes(preset):
    """{scene: (protocol file, overrides)} of the study at a preset."""
    common = {"preset": preset, "load.tau_over_sigma0": 0.0, "start.kind": "ramp", "forcing.frequency": 1000.0,
              "forcing.cycles": 1.0, "output.min_sample_t0": 1.0, "forcing.frequency_scaling": SCENE_SCALING}
    dry = {"forcing.mean_over_sigma0": 1.0, "forcing.amplitude_over_sigma0": 0.07, "forcing.ramp_t0": 0.0,
           "forcing.failure_threshold_over_sigma0": 0.0}
    return {"dry": ("dry_cyclic.toml", dict(common, **dry)),
            "dry10": ("dry_cyclic.toml", dict(common, **dry, **{"forcing.frequency": 10.0})),
            "wet": ("wet_cyclic.toml", dict(common, **{"forcing.mean_over_sigma0": 0.10, "forcing.amplitude_over_sigma0": 0.05,
                                                        "forcing.ramp_t0": 500.0}))}


def cases(preset):
    """[(name, scene, the knob's overrides, reference name or None)], references first."""
    out = [("dry_dt%g" % DT_REF, "dry", {"numerics.dt_over_tcrit": DT_REF}, None),
           ("dry_replicate", "dry", {"numerics.dt_over_tcrit": DT_REF * (1 + 1e-6)}, "dry_dt%g" % DT_REF)]
    out += [("dry_dt%g" % f, "dry", {"numerics.dt_over_tcrit": f}, "dry_dt%g" % DT_REF) for f in (0.3, 0.15, 0.075)]
    if preset not in LONG_SCENE_LEFT_OUT:
        out += [("dry10_dt%g" % DT_REF, "dry10", {"numerics.dt_over_tcrit": DT_REF}, None),
                ("dry10_replicate", "dry10", {"numerics.dt_over_tcrit": DT_REF * (1 + 1e-6)}, "dry10_dt%g" % DT_REF)]
        out += [("dry10_dt%g" % f, "dry10", {"numerics.dt_over_tcrit": f}, "dry10_dt%g" % DT_REF)
                for f in (0.3, 0.15, 0.075)]
    out += [("wet_c1", "wet", {"fluid.coupling_interval": 1}, None),
            ("wet_replicate", "wet", {"fluid.coupling_interval": 1, "numerics.dt_over_tcrit": 0.15 * (1 + 1e-6)}, "wet_c1")]
    out += [("wet_c%d" % c, "wet", {"fluid.coupling_interval": c}, "wet_c1") for c in (2, 5, 10, 20, 33)]
    out += [("wet_g1", "wet", {"fluid.coupling_interval": 1, "fluid.grid_spacing_over_d": 1.0}, None)]
    out += [("wet_g%g" % g, "wet", {"fluid.coupling_interval": 1, "fluid.grid_spacing_over_d": g}, "wet_g1") for g in (2.0, 4.0)]
    out += [("wet_" + s, "wet", {"fluid.coupling_interval": 1, "fluid.scheme": s}, "wet_c1")
            for s in ("crank_nicolson", "explicit")]
    out += [("wet_consistent_c1", "wet", {"fluid.coupling_interval": 1, "fluid.drag": "consistent"}, None),
            ("wet_consistent_c10", "wet", {"fluid.coupling_interval": 10, "fluid.drag": "consistent"}, "wet_consistent_c1"),
            ("wet_consistent_vs_nodal", "wet", {"fluid.coupling_interval": 1, "fluid.drag": "consistent"}, "wet_c1")]
    return out


def params(preset, case, extra=None):
    name, scene, knob, _ = case
    proto, over = scenes(preset)[scene]
    return load_params([os.path.join(ROOT, "configs", proto)], dict(over, **knob, **(extra or {})))


def case_hash(preset, case):
    try:
        return physics_hash(params(preset, case).flat)
    except ConfigError as e:
        return "refused:" + hashlib.sha1(str(e).encode()).hexdigest()[:8]


def record_path(preset):
    return os.path.join(ROOT, "results", "accuracy", "%s.json" % preset)


def read_record(preset):
    path = record_path(preset)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def stale_rows(preset, record):
    """[(case, why)] of the record's rows the current defaults would not measure again alike."""
    rows = record.get("cases", {})
    out = [(c[0], "not in the record") for c in cases(preset) if c[0] not in rows]
    for c in cases(preset):
        r = rows.get(c[0])
        if r is not None and r.get("hash") != case_hash(preset, c):
            out.append((c[0], "measured with %s, the defaults now give %s" % (r.get("hash"), case_hash(preset, c))))
    return out
