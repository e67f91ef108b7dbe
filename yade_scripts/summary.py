"""What a run found, for any run file or record: failed or not by the criterion, the onset (t0 and cycles),
the mode, the max windowed slip rate, phi0 -> phi_f, and whether the run was long enough to decide
(analysis/summary.py outcome_lines; the summary a record stores, else computed from the run file).

Usage: /usr/bin/python3 yade_scripts/summary.py results/paper/<record>.npz [runs/<run>.h5 ...]
No YADE; a record is read in a fraction of a second.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import driver_options, parse_only_exit  # noqa: E402

from analysis.summary import outcome_lines, summarize  # noqa: E402
from store import records  # noqa: E402
from store.runfile import RunFileError, read_run  # noqa: E402


def main(argv):
    o = driver_options(argv, (), "summary.py", passthrough=True)
    if not o.rest:
        sys.exit(__doc__)
    missing = [p for p in o.rest if not os.path.isfile(p)]
    if missing:
        sys.exit("summary.py: no such run file or record: %s" % ", ".join(missing))
    parse_only_exit("summary.py")
    for path in o.rest:
        try:
            if path.endswith(".npz"):
                attrs, s, prof = records.read_record(path)
                m = dict(summarize(attrs, s, prof), **attrs["summary"])
            else:
                attrs, s, prof = read_run(path)
                m = summarize(attrs, s, prof)
        except (OSError, records.RecordError, RunFileError) as e:
            sys.exit("summary.py: %s: %s" % (path, e))
        print("\n".join(outcome_lines(attrs, m)))


if __name__ == "__main__":
    main(sys.argv[1:])
