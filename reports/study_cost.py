"""What a study's runs cost, from the committed records alone (docs/clocks.md, "What the study cost"): per table,
the recorded wall time of its runs (and of the runs of its rows they superseded), of the starts from rest
they made (each making once: a start shared by many rows cost one hold), and of the holds that slid at the
mean load (their row never ran a cycle). A record that another study holds is left to that study. Packings
record no cost of their own in results/ and are not counted. Pure: no YADE.
"""
import os

from analysis.regimes import makings_of, run_seconds
from store.records import read_record
from study.entries import entries, records_only

__all__ = ["spent_seconds"]


def _attrs(path):
    return read_record(path)[0]


def spent_seconds(tables, root, exclude=()):
    """{table path: CPU seconds} of the tables' recorded runs (analysis/regimes.py run_seconds: wall_seconds +
    superseded_seconds), the starts they made (makings_of; each (start, seconds) once, under the first table) and
    their rows' slid holds (the hold record's wall_seconds); a record counts once, under the first table
    naming it, and not at all when it is in ``exclude`` (paths: another study's)."""
    out, seen, made = {}, set(exclude), set()
    with records_only():
        for table in tables:
            total = 0.0
            for e in entries([table], root):
                for path in (e.record, e.hold_record):
                    if not path or path in seen or not os.path.exists(path):
                        continue
                    seen.add(path)
                    a = _attrs(path)
                    total += run_seconds(float(a.get("wall_seconds") or 0.0), a)
                    for m in makings_of(a):          # NaN: a making without a recorded cost
                        if m not in made and m[1] == m[1]:
                            made.add(m)
                            total += float(m[1])
            out[table] = total
    return out
