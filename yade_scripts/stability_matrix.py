"""Stiff and extreme cases (study/stability_cases.py), each run briefly and classified (analysis/stability.py
``classify``: stable, undrained, liquefied or unstable) or refused up front; writes the record
results/stability/matrix.json (each case's outcome and the physics hash of the defaults it was measured on),
from which docs/stability.md's table is generated (yade_scripts/update_docs.py). A case whose start from rest
slides at the mean load (engines.start.StartSlides: that draw's outcome, no cycle) is checked on a ramp start
instead, and its row says so ("start"). Run files go to runs/stability/ (overwritten on every run).

Usage: yade -n -x yade_scripts/stability_matrix.py      (~10 min on one core; then update_docs.py, commit results/)
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, driver_options  # noqa: E402

from analysis.stability import classify        # noqa: E402
from store.records import write_json_record   # noqa: E402
from store.runfile import read_run           # noqa: E402
from study.stability_cases import CASES, RECORD, case_hash, resolve   # noqa: E402
from configs import ConfigError                # noqa: E402
from engines import runner                     # noqa: E402
from engines.start import StartSlides          # noqa: E402

OUT = os.path.join(ROOT, "runs", "stability")


def run_case(case):
    """The record's row of one case (module docstring)."""
    name = case[0]
    extra = {"output.dir": OUT, "output.name": name, "output.overwrite": True, "output.progress_s": 1e9}
    try:
        p = resolve(case, extra)
    except ConfigError as e:
        return dict(outcome="refused", message=str(e), hash=case_hash(case))
    start = "from rest"
    try:
        path = runner.run(p, ROOT, log=lambda *a: None)
    except StartSlides:       # this draw slides at the mean load: the case is checked on a ramp start
        start = "ramp (the start from rest slid at the mean load)"
        path = runner.run(resolve(case, dict(extra, **{"start.kind": "ramp"})), ROOT, log=lambda *a: None)
    attrs, s, _ = read_run(path)
    outcome, problems = classify(attrs, s)
    row = dict(outcome=outcome, problems=problems, start=start, hash=case_hash(case),
               seconds=float(attrs["wall_seconds"]), coupling_t0=float(p.fluid_dt / p.t0) if p.wet else None,
               e_kin_max=float(s["e_kin"].max()), dh_max_over_h=float(abs(s["h"] / s["h"][0] - 1).max()),
               max_v_over_vstar=float(max(abs(s["vx_top"]).max(), abs(s["vy_top"]).max()) / attrs["vstar"]))
    if "P_mean" in s:
        row.update(P_mean_range=[float(s["P_mean"].min()), float(s["P_mean"].max())],
                   P_top_range=[float(s["P_top"].min()), float(s["P_top"].max())], sigma0=p.load.sigma0)
    return row


def main():
    driver_options(sys.argv[1:], (), "stability_matrix.py")      # no options: a one-line refusal of any
    rows, t = {}, time.time()
    for case in CASES:
        rows[case[0]] = run_case(case)
        print(case[0], json.dumps(rows[case[0]]))
        sys.stdout.flush()
    record = write_json_record(RECORD, dict(cases=rows, wall_seconds=time.time() - t),
                               "yade_scripts/stability_matrix.py", ROOT)
    print("wrote %s (%.0f s); then: /usr/bin/python3 yade_scripts/update_docs.py" % (os.path.relpath(RECORD, ROOT),
                                                                                      record["wall_seconds"]))


if __name__ == "__main__":
    main()
sys.exit(0)
