"""The stiff and extreme cases of ``make stability`` (yade_scripts/stability_matrix.py, docs/stability.md) and
their record, results/stability/matrix.json: each case resolved on the current defaults, the physics hash it
was measured with (store/naming.py, the hash that names runs), and which rows of the record the current
defaults no longer reproduce (tests/analysis/test_stability.py fails on them: the table cannot go stale silently).
Pure: no YADE.

Cases: small preset unless noted, wet 100 Hz paper-equivalent (ramp 500 t0 + 3 cycles), each a single change
of the defaults, or two where the second is what makes the first runnable (named in the case).
"""
import hashlib
import json
import os

from store.naming import physics_hash
from configs import ROOT, ConfigError, load_params

__all__ = ["CASES", "RECORD", "SCAN", "SCAN_RECORD", "resolve", "case_hash", "stale_rows", "read_record", "scan_params"]

RECORD = os.path.join(ROOT, "results", "stability", "matrix.json")
WET = ("wet_cyclic.toml", {"preset": "small", "forcing.frequency": 100.0, "forcing.cycles": 3.0,
                           "forcing.ramp_t0": 500.0, "forcing.frequency_scaling": True})
#   simulated at 900 Hz: the cases keep the h^2 frequency scaling they were measured with (docs/choices.md,
#   "Frequencies of smaller layers"); a stability case is defined by its simulated forcing
DRY = ("dry_cyclic.toml", dict(WET[1]))
PAPER_DRY = {"preset": "paper", "forcing.cycles": 5.0, "forcing.ramp_t0": 500.0}
UNDRAINED_OK = {"layer.walls": "uniform", "fluid.drag": "consistent", "fluid.coupling_interval": 8}
#   where an undrained grid runs (configs/params.py _check_undrained_grid), at the coupling its bound allows

# (name, (protocol file, base overrides), the case's overrides)
CASES = [("k_%g" % k, WET, {"fluid.k_mean": k}) for k in (1e-16, 1e-14, 1e-12, 1e-10, 1e-8)] + [
    ("k_1e-16_uniform_consistent", WET, dict(UNDRAINED_OK, **{"fluid.k_mean": 1e-16})),
    ("k_1e-14_uniform_consistent", WET, dict(UNDRAINED_OK, **{"fluid.k_mean": 1e-14})),
    ("beta_1e-11_c10", WET, {"fluid.beta": 1e-11}),
    ("beta_1e-11_c3", WET, {"fluid.beta": 1e-11, "fluid.coupling_interval": 3}),
    ("beta_1e-12_c2", WET, {"fluid.beta": 1e-12, "fluid.coupling_interval": 2}),
    ("beta_0_c10", WET, {"fluid.beta": 0.0}),
    ("beta_0_c1", WET, {"fluid.beta": 0.0, "fluid.coupling_interval": 1}),
    ("coupling_50", WET, {"fluid.coupling_interval": 50}),
    ("coupling_100", WET, {"fluid.coupling_interval": 100}),
    ("stiff_E1e11", DRY, {"grains.E": 1e11}),
    ("tau_0", WET, {"load.tau_over_sigma0": 0.0}),
    ("one_cell_row", WET, {"fluid.grid_spacing_over_d": 16.0}),
    ("paper_10kHz", ("dry_cyclic.toml", PAPER_DRY), {"forcing.frequency": 1e4}),
    ("paper_20kHz", ("dry_cyclic.toml", PAPER_DRY), {"forcing.frequency": 2e4}),
    ("paper_50kHz", ("dry_cyclic.toml", PAPER_DRY), {"forcing.frequency": 5e4}),
    ("small_10kHz", DRY, {"forcing.frequency": 1e4}),
    ("at_threshold", DRY, {"forcing.failure_threshold_over_sigma0": 0.68}),
    ("explicit_k1e-10", WET, {"fluid.scheme": "explicit", "fluid.k_mean": 1e-10}),
    ("cn_coupling_50", WET, {"fluid.scheme": "crank_nicolson", "fluid.coupling_interval": 50}),
]


# The coupling scan (yade_scripts/coupling_scan.py): the interval between fluid updates across the limit, on
# both walls and drags, at k from the undrained limit to the default and at stiff fluids, each on a ramp start
# (500 t0 ramp, 3 cycles at 100 Hz); rows (walls, drag, k [m2], beta [1/Pa], coupling intervals [steps]).
SCAN_RECORD = os.path.join(ROOT, "results", "stability", "coupling_scan.json")
SCAN = [("uniform", "consistent", 1e-16, 1e-9, (4, 10, 13, 16, 20)),
        ("uniform", "consistent", 1e-14, 1e-9, (8, 20)),
        ("uniform", "consistent", 1e-12, 1e-9, (20, 40)),
        ("uniform", "nodal_gradient", 1e-16, 1e-9, (1, 10)),
        ("alternating", "consistent", 1e-16, 1e-9, (1, 4, 6, 8)),
        ("alternating", "nodal_gradient", 1e-16, 1e-9, (1, 4)),
        ("alternating", "consistent", 1e-13, 1e-9, (10,)),
        ("alternating", "nodal_gradient", 1e-13, 1e-9, (10,)),
        ("alternating", "consistent", 1e-12, 1e-9, (10,)),
        ("alternating", "nodal_gradient", 1e-12, 1e-9, (10,)),
        ("alternating", "consistent", 1e-11, 1e-9, (30, 50)),
        ("alternating", "nodal_gradient", 1e-11, 1e-9, (10, 30, 50)),
        ("alternating", "nodal_gradient", 1e-11, 1e-11, (3, 10, 20)),
        ("alternating", "nodal_gradient", 1e-11, 0.0, (1, 2, 10))]


def scan_params(walls, drag, k, beta, coupling, extra=None, physics_checks=False):
    """Params of one coupling-scan run (SCAN), the physics checks left out by default (the scan measures
    beyond the coupling bound on purpose)."""
    proto, base = WET
    over = dict(base, **{"start.kind": "ramp", "layer.walls": walls, "fluid.drag": drag, "fluid.k_mean": k,
                         "fluid.beta": beta, "fluid.coupling_interval": coupling}, **(extra or {}))
    return load_params([os.path.join(ROOT, "configs", proto)], over, physics_checks=physics_checks)


def resolve(case, extra=None):
    """Params of a case on the current defaults (ConfigError when they refuse it); extra: output keys etc."""
    name, (proto, base), over = case
    return load_params([os.path.join(ROOT, "configs", proto)], dict(base, **over, **(extra or {})))


def case_hash(case):
    """The physics hash of the case on the current defaults, or ``refused:<sha1 of the message>[:8]``."""
    try:
        return physics_hash(resolve(case).flat)
    except ConfigError as e:
        return "refused:" + hashlib.sha1(str(e).encode()).hexdigest()[:8]


def read_record(path=RECORD):
    """The matrix's record {case name: row} (row: outcome, hash, ...), or None when it was never made."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def stale_rows(record):
    """[(case name, why)] for the rows of a record that the current defaults would not measure again alike:
    a case whose hash changed, a case the record lacks, a row of a case no longer in CASES."""
    rows = record.get("cases", {})
    out = [(name, "not in the record") for name, _, _ in CASES if name not in rows]
    out += [(name, "no longer a case") for name in rows if name not in {c[0] for c in CASES}]
    for case in CASES:
        row = rows.get(case[0])
        if row is not None and row.get("hash") != case_hash(case):
            out.append((case[0], "measured with %s, the defaults now give %s" % (row.get("hash"), case_hash(case))))
    return out
