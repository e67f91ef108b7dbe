"""The figure-ready record of one finished run (the library of yade_scripts/collect_results.py): its
summary (analysis.summary.summarize on the full-resolution run), the study row it answers, and what a
record it replaces had cost (an under-sampled record's run and start stay counted: yade_scripts/regime_map.py)."""
import os

from analysis.summary import summarize
from store import records
from store.runfile import read_run
from store.status import undersampled
from configs import ROOT

__all__ = ["SUPERSEDED", "collect"]

SUPERSEDED = ("superseded_seconds", "superseded_makings")   # what a record keeps of the runs it replaced


def collect(entry, run_file=None, record=None, description=None):
    """Write the record of one complete run (or of the hold its start slid in); returns its size [bytes]."""
    attrs, s, prof = read_run(run_file or entry.run_file)
    summary = summarize(attrs, s, prof)
    path = record or entry.record
    if os.path.exists(path):                                        # an under-sampled record, replaced:
        old = records.read_record(path)[0]                          # its cost stays counted (regimes.py)
        if undersampled(old.get("sample_dt"), entry.p) and old.get("wall_seconds") == old.get("wall_seconds"):
            attrs["superseded_seconds"] = old.get("superseded_seconds", 0.0) + float(old["wall_seconds"])
            attrs["superseded_makings"] = old.get("superseded_makings", []) + (        # its start's making too
                [[old["start_state"], old.get("hold_seconds", float("nan"))]] if old.get("start_state") else [])
        else:                                                       # the same run collected again (again=1)
            attrs.update({k: old[k] for k in SUPERSEDED if k in old})
    attrs["study_table"] = os.path.relpath(entry.table, ROOT)
    attrs["study_line"] = entry.line
    attrs["description"] = description or entry.description
    return records.write_record(path, attrs, s, prof, summary)
