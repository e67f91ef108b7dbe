"""The coupling interval between fluid updates across its stability bound (study/stability_cases.py SCAN):
each run classified (analysis/stability.py ``classify``) beside the bound the current defaults give it
(Params.max_coupling_time) and whether they would refuse it; writes results/stability/coupling_scan.json,
which tests/analysis/test_stability.py holds the bound to (no run the bound allows is unstable) and docs/stability.md's
table is generated from. Run files go to runs/stability/ (overwritten). The physics checks are left out on
purpose: the scan measures beyond them.

Usage: yade -n -x yade_scripts/coupling_scan.py      (~40 runs, ~10 min on one core; run once, then
       update_docs.py and commit results/)
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, driver_options  # noqa: E402

from analysis.stability import classify        # noqa: E402
from store.naming import physics_hash        # noqa: E402
from store.records import write_json_record   # noqa: E402
from store.runfile import read_run           # noqa: E402
from study.stability_cases import SCAN, SCAN_RECORD, scan_params   # noqa: E402
from configs import ConfigError                # noqa: E402
from engines import runner                     # noqa: E402

OUT = os.path.join(ROOT, "runs", "stability")


def main():
    driver_options(sys.argv[1:], (), "coupling_scan.py")
    rows, t = [], time.time()
    for walls, drag, k, beta, couplings in SCAN:
        for c in couplings:
            name = "scan_%s_%s_k%g_beta%g_c%d" % (walls, drag, k, beta, c)
            p = scan_params(walls, drag, k, beta, c, {"output.dir": OUT, "output.name": name,
                                                       "output.overwrite": True, "output.progress_s": 1e9})
            try:
                scan_params(walls, drag, k, beta, c, physics_checks=True)
                refused = ""
            except ConfigError as e:
                refused = str(e)
            attrs, s, _ = read_run(runner.run(p, ROOT, log=lambda *a: None))
            outcome, problems = classify(attrs, s)
            rows.append(dict(walls=walls, drag=drag, k=k, beta=beta, coupling=c, T_t0=p.fluid_dt / p.t0,
                             bound_t0=p.max_coupling_time / p.t0, refused=refused, outcome=outcome, problems=problems,
                             e_kin_max=float(s["e_kin"].max()), dh_max_over_h=float(abs(s["h"] / s["h"][0] - 1).max()),
                             P_mean_range=[float(s["P_mean"].min()), float(s["P_mean"].max())],
                             hash=physics_hash(p.flat), seconds=float(attrs["wall_seconds"])))
            print(json.dumps(rows[-1]))
            sys.stdout.flush()
    record = write_json_record(SCAN_RECORD, dict(rows=rows, wall_seconds=time.time() - t),
                               "yade_scripts/coupling_scan.py", ROOT)
    print("wrote %s (%.0f s)" % (os.path.relpath(SCAN_RECORD, ROOT), record["wall_seconds"]))


if __name__ == "__main__":
    main()
sys.exit(0)
