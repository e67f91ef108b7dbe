"""Which jobs of a yade-batch table are done, failed, resumable or missing; what to rerun.

Usage: /usr/bin/python3 yade_scripts/sweep_status.py configs/sweeps/small_dry.table [...]
Prints one line per job (table line, description, status, run file) and, per table, the yade-batch
command that reruns only the jobs not complete (`--lines`); complete run files are skipped by run.py
anyway, unfinished ones resume from their last checkpoint.
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from configs import ConfigError  # noqa: E402
from configs.cli import resolve  # noqa: E402
from engines import checkpoint, runner  # noqa: E402


def job_lines(table):
    """Line numbers (1-based) of the jobs of a yade-batch table."""
    lines, header = [], False
    with open(table) as f:
        for i, text in enumerate(f, start=1):
            body = text.split("#", 1)[0].strip()
            if body:
                if header:
                    lines.append(i)
                header = True
    return lines


def status(table):
    """[(line, description, status, path)] for every job of the table."""
    from configs.cli import read_table_row
    out = []
    for line in job_lines(table):
        desc = read_table_row(table, line).get("description", "l%d" % line)
        try:
            p, _ = resolve([], ROOT, environ={"YADE_BATCH": "%s:%d" % (table, line)})
        except ConfigError as e:
            out.append((line, desc, "invalid: %s" % e, ""))
            continue
        path = runner.run_path(p, ROOT)
        st = runner.run_status(path)
        if st in ("running", "failed") and checkpoint.latest(path):
            st += " (resumable)"
        out.append((line, desc, st, os.path.relpath(path, ROOT)))
    return out


def main(tables):
    for table in tables:
        rows = status(table)
        for line, desc, st, path in rows:
            print("%4d %-22s %-22s %s" % (line, desc, st, path))
        todo = [str(r[0]) for r in rows if r[2] != "complete"]
        done = len(rows) - len(todo)
        print("%s: %d/%d complete" % (table, done, len(rows)))
        if todo:
            print("  rerun: yade-batch -j 2 --lines %s %s yade_scripts/run.py" % (",".join(todo), table))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
