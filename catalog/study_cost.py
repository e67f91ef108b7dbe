"""What a study's runs cost, from the committed records alone (docs/clocks.md, "What the study cost"): per table,
the recorded wall time of its runs (and of the runs of its rows they superseded), of the starts from rest
they made (each making once: a start shared by many rows cost one hold), and of the holds that slid at the
mean load (their row never ran a cycle). A record that another study holds is left to that study. Packings
record no cost of their own in results/ and are not counted. Pure: no YADE.
"""
import os

from catalog.records import read_record
from catalog.study import entries, records_only

__all__ = ["spent_seconds"]


def _attrs(path):
    return read_record(path)[0]


def spent_seconds(tables, root, exclude=()):
    """{table path: CPU seconds} of the tables' recorded runs (wall_seconds + superseded_seconds), the starts they
    made (hold_seconds, superseded_makings; each (start, seconds) once, under the first table naming it) and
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
                    total += float(a.get("wall_seconds") or 0.0) + float(a.get("superseded_seconds") or 0.0)
                    makings = ([(a["start_state"], a.get("hold_seconds"))] if a.get("start_state") else []) + \
                        [tuple(m) for m in a.get("superseded_makings", [])]
                    for m in makings:
                        if m not in made and m[1] is not None and m[1] == m[1]:
                            made.add(m)
                            total += float(m[1])
            out[table] = total
    return out
