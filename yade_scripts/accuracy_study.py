"""Error against run time: vary one numerical knob at a time on short dry and wet cyclic scenes.

Knobs (each against a refined reference run of the same scene, same packing):
  dry 10 Hz and 1 kHz (paper-equivalent): DEM step numerics.dt_over_tcrit 0.3, 0.15, 0.075 vs 0.0375;
  wet 1 kHz: fluid.coupling_interval 100, 50, 25, 10, 5 vs 1; grid spacing 4d, 2d vs 1d (coupling 1);
             scheme crank_nicolson and explicit vs backward_euler (coupling 1).
A "replicate" run (reference with dt changed by 1e-6) measures the chaotic floor: DEM trajectories of a
dense packing diverge from any perturbation, so no error can be read below it.
Norms (analysis/accuracy.py): relative L2 of the top-wall velocity trace, max |phi - phi_ref| of the layer
porosity, max |P - P_ref|/sigma0 of the mean and top-wall pore pressure; cost = wall-clock seconds.

Usage: yade -n -x yade_scripts/accuracy_study.py [preset=small] [cycles=1]
Writes runs/accuracy/<case>.h5 and runs/accuracy/summary.json (figures/fig_accuracy.py plots it).
Cost at small: docs/accuracy.md (measured there).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, PRESET, Option, driver_options  # noqa: E402

from analysis import accuracy                  # noqa: E402
from configs import ConfigError, load_params  # noqa: E402

OPTIONS = (PRESET, Option("cycles", float, 1.0, "cycles of the 10 Hz cases (x3 at 1 kHz)"))
from engines import runner                     # noqa: E402
from catalog.runfile import read_run           # noqa: E402

DT_REF = 0.0375


def cases(dry10, dry1k, wet1k):
    """(name, protocol file, overrides, reference name) of every run; references first."""
    out = []
    for tag, base in (("dry10", dry10), ("dry1k", dry1k)):
        ref = tag + "_dt%g" % DT_REF
        out.append((ref, "dry_cyclic.toml", dict(base, **{"numerics.dt_over_tcrit": DT_REF}), None))
        out.append((tag + "_replicate", "dry_cyclic.toml",
                    dict(base, **{"numerics.dt_over_tcrit": DT_REF * (1 + 1e-6)}), ref))
        for f in (0.3, 0.15, 0.075):
            out.append((tag + "_dt%g" % f, "dry_cyclic.toml", dict(base, **{"numerics.dt_over_tcrit": f}), ref))
    ref = "wet1k_c1"
    out.append((ref, "wet_cyclic.toml", dict(wet1k, **{"fluid.coupling_interval": 1}), None))
    out.append(("wet1k_replicate", "wet_cyclic.toml",
                dict(wet1k, **{"fluid.coupling_interval": 1, "numerics.dt_over_tcrit": 0.15 * (1 + 1e-6)}), ref))
    for c in (100, 50, 25, 10, 5):
        out.append(("wet1k_c%d" % c, "wet_cyclic.toml", dict(wet1k, **{"fluid.coupling_interval": c}), ref))
    gref = "wet1k_g1"
    out.append((gref, "wet_cyclic.toml", dict(wet1k, **{"fluid.coupling_interval": 1,
                                                        "fluid.grid_spacing_over_d": 1.0}), None))
    for g in (2.0, 4.0):
        out.append(("wet1k_g%g" % g, "wet_cyclic.toml",
                    dict(wet1k, **{"fluid.coupling_interval": 1, "fluid.grid_spacing_over_d": g}), gref))
    for sch in ("crank_nicolson", "explicit"):
        out.append(("wet1k_" + sch, "wet_cyclic.toml",
                    dict(wet1k, **{"fluid.coupling_interval": 1, "fluid.scheme": sch}), ref))
    return out


def main(argv):
    o = driver_options(argv, OPTIONS, "accuracy_study.py")
    preset, cycles = o.preset, o.cycles
    out_dir = os.path.join(ROOT, "runs", "accuracy")
    common = {"preset": preset, "forcing.cycles": cycles, "output.dir": out_dir, "output.overwrite": True,
              "output.progress_s": 1e9, "output.min_sample_t0": 1.0}
    dry10 = dict(common, **{"forcing.frequency": 10.0})
    dry1k = dict(common, **{"forcing.frequency": 1000.0, "forcing.cycles": 3 * cycles})
    wet1k = dict(common, **{"forcing.frequency": 1000.0, "forcing.cycles": 3 * cycles})
    rows = {}
    for name, proto, o, ref in cases(dry10, dry1k, wet1k):
        try:
            p = load_params([os.path.join(ROOT, "configs", proto)], dict(o, **{"output.name": name}))
        except ConfigError as e:          # e.g. a coupling interval beyond the stable one
            rows[name] = dict(case=name, reference=ref, refused=str(e))
            print(json.dumps(rows[name]))
            continue
        path = runner.run(p, ROOT, log=lambda *a: None)
        attrs, s, _ = read_run(path)
        row = dict(case=name, reference=ref, seconds=float(attrs["wall_seconds"]),
                   steps=int(attrs["steps"]), knobs={k: v for k, v in o.items() if k.startswith(("numerics", "fluid"))})
        if ref is not None:
            _, sr, _ = read_run(os.path.join(out_dir, ref + ".h5"))
            row["v_rel_l2"], row["v_max_over_vstar"] = accuracy.velocity_error(s, sr, p.vstar)
            row["phi_max"] = accuracy.porosity_error(s, sr)
            if "P_mean" in s:
                row["P_mean_max"], row["P_top_max"] = accuracy.pressure_error(s, sr, p.load.sigma0)
        rows[name] = row
        print(json.dumps(row))
        sys.stdout.flush()
    with open(os.path.join(out_dir, "summary.json"), "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main(sys.argv[1:])
    sys.exit(0)
