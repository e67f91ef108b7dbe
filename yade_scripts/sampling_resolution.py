"""How far the failure criterion's max net slip rate falls when a run's samples are thinned (docs/analysis.md,
"Slip rate"; the measurement behind ``output.max_sample_over_window``).

Usage: /usr/bin/python3 yade_scripts/sampling_resolution.py run=<densely sampled run file> [until=<s>]
The run's top-wall series is taken every k-th sample, for the sample intervals of INTERVALS_T0 and for
every offset of that sub-grid, and the max |net slip rate| over W = min(T, failure.window_t0) (the
criterion's, analysis/failure.py) is printed against the full series': min, median and max over the
offsets (where the grid falls on a slip matters). ``until`` cuts the series there [s of run time]. A
markdown table; no figure.
"""
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, driver_options  # noqa: E402
from bootstrap import Option, positive  # noqa: E402
from analysis.sampling import resolution_lines  # noqa: E402
from store.runfile import RunFileError, read_run  # noqa: E402


def main(argv):
    o = driver_options(argv, (PRESET, Option("run", str, None, "a densely sampled run file"),
                                  Option("until", positive, None, "cut the series here [s]")), "sampling_resolution.py")
    if not o.run:
        raise SystemExit("sampling_resolution.py: run= is required (a run file, e.g. one sampled every ~30 t0)")
    if not os.path.exists(o.run):
        raise SystemExit("sampling_resolution.py: run = %s: no such file" % o.run)
    try:
        attrs, s, _ = read_run(o.run)
    except (RunFileError, OSError) as e:
        raise SystemExit("sampling_resolution.py: run = %s: %s" % (o.run, e))
    print("\n".join(resolution_lines(attrs, s, o.until)))


if __name__ == "__main__":
    main(sys.argv[1:])
