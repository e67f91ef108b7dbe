"""docs/accuracy.md's generated table: the accuracy study's record, stamped with the defaults.
Pure: no YADE; every number from the committed records."""
import os

from configs import ROOT

from reports.common import stamp, short

__all__ = ['accuracy_lines']


def accuracy_lines(preset):
    """The accuracy study's record (results/accuracy/<preset>.json) as one table, stamped."""
    from study.accuracy_cases import cases, read_record, record_path
    rec = read_record(preset)
    if rec is None:
        return ["(not measured: yade -n -x yade_scripts/accuracy_study.py preset=%s)" % preset]
    rows = rec["cases"]
    out = ["| scene | run | against | seconds | steps | h error [swing] | P_mean error [swing] | P_top error [swing] |",
           "|---|---|---|---|---|---|---|---|"]
    for name, scene, knob, ref in cases(preset):
        r = rows.get(name)
        if r is None:
            continue
        if "refused" in r:
            out.append("| %s | %s | %s | refused: %s | | | | |" % (scene, name, ref or "-", short(r["refused"], 80)))
            continue
        def f(key):
            return "%.2g" % r[key] if key in r else "-"
        out.append("| %s | %s | %s | %.1f | %d | %s | %s | %s |" % (scene, name[len(scene) + 1:], (ref or "(reference)")[len(scene) + 1:] if ref else "(reference)",
                                                                  r["seconds"], r["steps"], f("h"), f("P_mean"), f("P_top")))
    out += ["", "Measured on defaults %s at commit %s (%s preset, %.0f s in all; %s)." % (
        stamp([rows[c[0]]["hash"] for c in cases(preset) if c[0] in rows]), rec.get("git_commit", "?")[:12], preset,
        rec["wall_seconds"], os.path.relpath(record_path(preset), ROOT))]
    return out
