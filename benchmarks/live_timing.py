"""Where a running yade job spends its steps, measured in the live run, without stopping or changing it.

Usage: /usr/bin/python3 benchmarks/live_timing.py log=runs/logs/paper_wet_i.4.log [seconds=60]
Every yade process serves a Python prompt on localhost (yade/remote.py; the port and auth cookie are in
its log's third line). This connects to it, turns on ``O.timingEnabled`` for ``seconds`` of wall time,
reads each engine's ``execTime`` before and after, turns the timing off again and prints, per engine,
ms per DEM step, its share of the window's wall time and its calls. The run goes on as before (the
timing adds two clock reads per engine call); its results do not depend on it. Measurements, not tests:
docs/performance.md, "Inside a study run".
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import Option, driver_options, positive  # noqa: E402
from catalog.live_timing import Prompt, measure, prompt_of, table  # noqa: E402

OPTIONS = (Option("log", str, None, "the run's log (runs/logs/<table>.<line>.log, or yade's output)"),
           Option("seconds", positive, 60.0, "wall-clock seconds of the timing window"))


def main(argv):
    o = driver_options(argv, OPTIONS, "live_timing.py")
    if not o.log:
        raise SystemExit("live_timing.py: log= is required (the running job's log)")
    try:
        port, cookie = prompt_of(o.log)
    except ValueError as e:
        raise SystemExit("live_timing.py: %s" % e)
    try:
        prompt = Prompt(port, cookie)
    except OSError as e:
        raise SystemExit("live_timing.py: %s: port %d: %s" % (o.log, port, e.strerror or e))
    try:
        print("\n".join(table(measure(prompt, o.seconds))))
    finally:
        prompt.close()


if __name__ == "__main__":
    main(sys.argv[1:])
