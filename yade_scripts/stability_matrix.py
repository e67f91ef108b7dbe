"""Stiff and extreme cases, each run briefly and checked (analysis/stability.py) or refused up front.

Cases (small preset unless noted, wet 100 Hz paper-equivalent, ramp 500 t0 + 3 cycles): permeability
1e-16 ... 1e-8 m2, compressibility 1e-12 and 0 (incompressible limit), grains 10x stiffer (dry), tau = 0,
a grid of one cell row, the highest paper frequency 10 kHz and 20 kHz at the paper preset (dry),
50 kHz (refused), amplitude at the measured threshold (refused), explicit scheme outside its limit
(refused), CN at coupling 50 (refused). The fast ones are also in tests/test_stability.py. A case whose start
from rest slides at the mean load (engines.start.StartSlides: that draw's outcome, no cycle) is checked on a
ramp start instead, and its row says so ("start").

Usage: yade -n -x yade_scripts/stability_matrix.py      (~10 min; writes runs/stability/summary.json)
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, driver_options  # noqa: E402

from analysis.stability import violations      # noqa: E402
from configs import ConfigError, load_params   # noqa: E402
from engines import runner                     # noqa: E402
from engines.start import StartSlides          # noqa: E402
from catalog.runfile import read_run           # noqa: E402

OUT = os.path.join(ROOT, "runs", "stability")
WET = ("wet_cyclic.toml", {"preset": "small", "forcing.frequency": 100.0, "forcing.cycles": 3.0,
                           "forcing.ramp_t0": 500.0})
DRY = ("dry_cyclic.toml", dict(WET[1]))
CASES = [("k_%g" % k, WET, {"fluid.k_mean": k}) for k in (1e-16, 1e-14, 1e-12, 1e-10, 1e-8)] + [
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
    ("paper_10kHz", ("dry_cyclic.toml", {"preset": "paper", "forcing.frequency": 1e4, "forcing.cycles": 5.0,
                                         "forcing.ramp_t0": 500.0}), {}),
    ("paper_20kHz", ("dry_cyclic.toml", {"preset": "paper", "forcing.frequency": 2e4, "forcing.cycles": 5.0,
                                         "forcing.ramp_t0": 500.0}), {}),
    ("paper_50kHz", ("dry_cyclic.toml", {"preset": "paper", "forcing.frequency": 5e4}), {}),
    ("small_10kHz", DRY, {"forcing.frequency": 1e4}),
    ("at_threshold", DRY, {"forcing.failure_threshold_over_sigma0": 0.68}),
    ("explicit_k1e-10", WET, {"fluid.scheme": "explicit", "fluid.k_mean": 1e-10}),
    ("cn_coupling_50", WET, {"fluid.scheme": "crank_nicolson", "fluid.coupling_interval": 50}),
]


def main():
    driver_options(sys.argv[1:], (), "stability_matrix.py")      # no options: a one-line refusal of any
    rows = {}
    for name, (proto, base), over in CASES:
        o = dict(base, **over, **{"output.dir": OUT, "output.name": name, "output.overwrite": True,
                                  "output.progress_s": 1e9})
        try:
            p = load_params([os.path.join(ROOT, "configs", proto)], o)
        except ConfigError as e:
            rows[name] = dict(outcome="refused", message=str(e))
        else:
            start = "from rest"
            try:
                path = runner.run(p, ROOT, log=lambda *a: None)
            except StartSlides:       # this draw slides at the mean load: the case is checked on a ramp start
                start = "ramp (the start from rest slid at the mean load)"
                path = runner.run(load_params([os.path.join(ROOT, "configs", proto)], dict(o, **{"start.kind": "ramp"})),
                                  ROOT, log=lambda *a: None)
            attrs, s, _ = read_run(path)
            bad = violations(attrs, s)
            rows[name] = dict(outcome="unstable" if bad else "stable", problems=bad, start=start,
                              seconds=float(attrs["wall_seconds"]), max_v_over_vstar=float(
                                  max(abs(s["vx_top"]).max(), abs(s["vy_top"]).max()) / attrs["vstar"]),
                              P_top_range=[float(s["P_top"].min()), float(s["P_top"].max())] if "P_top" in s else None)
        print(name, json.dumps(rows[name]))
        sys.stdout.flush()
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "summary.json"), "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
sys.exit(0)
