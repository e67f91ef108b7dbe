"""docs/stability.md's generated tables: the stiff-case matrix and the coupling scan, stamped with the defaults.
Pure: no YADE; every number from the committed records."""

from configs import ConfigError

from reports.common import stamp, short

__all__ = ['stability_matrix_lines', 'stability_coupling_lines']


def stability_matrix_lines():
    """The stiff-case matrix as its record says (results/stability/matrix.json, make stability), stamped with
    the defaults it was measured on (tests/analysis/test_stability.py fails when they changed)."""
    from study.stability_cases import CASES, RECORD, read_record
    rec = read_record(RECORD)
    if rec is None:
        return ["(not measured: make stability)"]
    out = ["| case | outcome | start | e_kin max [J] | P_mean [sigma0] | note |", "|---|---|---|---|---|---|"]
    for name, _, _ in CASES:
        r = rec["cases"].get(name)
        if r is None:
            out.append("| %s | not measured | | | | |" % name)
            continue
        if r["outcome"] == "refused":
            out.append("| %s | refused | | | | %s |" % (name, short(r["message"])))
            continue
        pm = r.get("P_mean_range")
        out.append("| %s | **%s** | %s | %.3g | %s | %s |" % (
            name, r["outcome"], "ramp (slid from rest)" if r["start"].startswith("ramp") else "rest", r["e_kin_max"],
            "%.2f … %.2f" % (pm[0] / r["sigma0"], pm[1] / r["sigma0"]) if pm else "-", "; ".join(r["problems"])))
    out += ["", "Measured on defaults %s (the physics hashes of the cases, study/stability_cases.py) at commit %s; "
            "`make stability` took %.0f s." % (stamp([rec["cases"][n]["hash"] for n, _, _ in CASES if n in rec["cases"]]),
                                              rec.get("git_commit", "?")[:12], rec["wall_seconds"])]
    return out


def stability_coupling_lines():
    """The coupling scan as its record says (results/stability/coupling_scan.json): per walls, drag, k and beta
    the intervals that ran and that blew up, beside the bound the current defaults give."""
    from study.stability_cases import SCAN_RECORD, read_record, scan_params
    rec = read_record(SCAN_RECORD)
    if rec is None:
        return ["(not measured: yade -n -x yade_scripts/coupling_scan.py)"]
    groups = {}
    for r in rec["rows"]:
        groups.setdefault((r["walls"], r["drag"], r["k"], r["beta"]), []).append(r)
    out = ["| walls | drag | k [m²] | beta [1/Pa] | ran (T [t0]: outcome) | blew up at T [t0] | allowed now [t0] |",
           "|---|---|---|---|---|---|---|"]
    for (walls, drag, k, beta), rows in groups.items():
        ran = ["%.2f: %s" % (r["T_t0"], r["outcome"]) for r in rows if r["outcome"] != "unstable"]
        bad = ["%.2f" % r["T_t0"] for r in rows if r["outcome"] == "unstable"]
        p = scan_params(walls, drag, k, beta, 1)
        try:
            scan_params(walls, drag, k, beta, 1, physics_checks=True)
            limit = "%.2f" % (p.max_coupling_time / p.t0)
        except ConfigError as e:
            limit = "refused: Darcy time" if "Darcy time" in str(e) else "refused"
        out.append("| %s | %s | %g | %g | %s | %s | %s |" % (walls, drag, k, beta, ", ".join(ran) or "-",
                                                             ", ".join(bad) or "-", limit))
    out += ["", "Measured on defaults %s at commit %s (%d runs, %.0f s)." % (
        stamp([r["hash"] for r in rec["rows"]]), rec.get("git_commit", "?")[:12], len(rec["rows"]), rec["wall_seconds"])]
    return out
