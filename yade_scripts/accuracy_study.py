"""Error against run time: one numerical knob at a time on scenes whose reference is not swamped by chaos
(study/accuracy_cases.py: a loaded layer's response to one cycle before any slip, tau = 0).

Knobs, each against a refined reference of the same scene: dry, the DEM step numerics.dt_over_tcrit 0.3,
0.15, 0.075 against 0.0375; wet, fluid.coupling_interval 2 ... 33 against 1, grid spacing 2d and 4d against
1d, Crank-Nicolson and explicit against backward Euler, the consistent drag (its own coupling error, and its
difference from the nodal-gradient drag). A replicate (the reference's step changed by 1e-6) is the floor.
Errors (analysis/accuracy.py): max |h - h_ref| over the reference's swing of h (the layer's elastic
response), max |P - P_ref| of the mean and top-wall pore pressure over the imposed swing; cost: wall-clock
seconds of the run. Runs of equal physics are run once (runs/accuracy/<preset>_<hash>.h5).

Usage: yade -n -x yade_scripts/accuracy_study.py [preset=small]
Writes the record results/accuracy/<preset>.json (docs/accuracy.md's tables are generated from it:
update_docs.py); figures/fig_accuracy.py plots it.
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, PRESET, driver_options  # noqa: E402

from analysis import accuracy                  # noqa: E402
from study.accuracy_cases import case_hash, cases, params, record_path   # noqa: E402
from store.records import write_json_record   # noqa: E402
from store.runfile import read_run           # noqa: E402
from configs import ConfigError                # noqa: E402
from engines import runner                     # noqa: E402

OPTIONS = (PRESET,)
OUT = os.path.join(ROOT, "runs", "accuracy")


def errors(p, s, ref):
    """The row's error norms against the reference's series (module docstring)."""
    row = dict(h=accuracy.swing_error(s, ref, "h"))
    if "P_mean" in s:
        swing = 2 * p.forcing.amplitude_over_sigma0 * p.load.sigma0
        row.update(P_mean=accuracy.scaled_error(s, ref, "P_mean", swing), P_top=accuracy.scaled_error(s, ref, "P_top", swing))
    return row


def main(argv):
    o = driver_options(argv, OPTIONS, "accuracy_study.py")
    rows, series, t = {}, {}, time.time()
    for case in cases(o.preset):
        name, scene, knob, ref = case
        h = case_hash(o.preset, case)
        if h.startswith("refused"):
            try:
                params(o.preset, case)
            except ConfigError as e:
                rows[name] = dict(scene=scene, knob=knob, reference=ref, hash=h, refused=str(e))
            print(name, json.dumps(rows[name]))
            continue
        if h not in series:
            p = params(o.preset, case, {"output.dir": OUT, "output.name": "%s_%s" % (o.preset, h),
                                        "output.overwrite": True, "output.progress_s": 1e9})
            attrs, s, _ = read_run(runner.run(p, ROOT, log=lambda *a: None))
            series[h] = (p, attrs, s)
        p, attrs, s = series[h]
        row = dict(scene=scene, knob=knob, reference=ref, hash=h, seconds=float(attrs["wall_seconds"]),
                   steps=int(attrs["steps"]), swing_h_over_d=float((s["h"].max() - s["h"].min()) / p.d))
        if ref is not None:
            row.update(errors(p, s, series[rows[ref]["hash"]][2]))
        rows[name] = row
        print(name, json.dumps(row))
        sys.stdout.flush()
    path = record_path(o.preset)
    record = write_json_record(path, dict(preset=o.preset, cases=rows, wall_seconds=time.time() - t),
                               "yade_scripts/accuracy_study.py", ROOT)
    print("wrote %s (%.0f s)" % (os.path.relpath(path, ROOT), record["wall_seconds"]))


if __name__ == "__main__":
    main(sys.argv[1:])
    sys.exit(0)
