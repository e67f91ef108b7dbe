"""Run one protocol scene (dry Protocol 1, wet Protocol 2, thresholds, injection) from its initial state.

Physics: a periodic 2D gouge layer between rough walls (engines/scene.py) under the loads of the
protocol file (configs/*.toml, physics/forcing.py); wet protocols add the pore-fluid engine.
Non-dimensional output uses t0 = d sqrt(pi rho_s/6E) and V* = d/t0 (paper Table 1).

Usage (from the repository root):
    yade -n -x yade_scripts/run.py configs/dry_cyclic.toml preset=small forcing.frequency=10
    yade-batch --log 'runs/logs/small_dry.%.log' configs/sweeps/small_dry.table yade_scripts/run.py
    yade yade_scripts/run.py configs/dry_cyclic.toml preset=small interactive=1   # inspect, then O.run()
The packing is prepared on first use and cached in packings/, and so is a cyclic protocol's start from
rest (engines/start.py). One HDF5 file per run goes to runs/ (name: store/naming.py); the run holds
its lock, so a second process on it is refused. Runs checkpoint every output.checkpoint_s of wall
clock; the same command after a kill resumes from the last checkpoint (or starts again without one); a
run that is complete, or whose record is in results/, is skipped (output.overwrite=true runs it again),
unless it samples sparser than its config asks now (store.status.undersampled): then it runs again.
``pause_at=HH:MM`` / ``pause_after=<s>`` (or $GOUGE_PAUSE_AT, set by run_study.py and slurm_array.py):
checkpoint and stop there with status "paused"; the same command resumes it, losing nothing.
Cost: ~0.1 ms per DEM step at preset small (~250 grains), ~1.1 ms at paper (~2300 grains).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT  # noqa: E402

from store import records  # noqa: E402
from store.naming import run_name         # noqa: E402
from store.status import undersampled     # noqa: E402
from configs.cli import resolve            # noqa: E402
from configs.params import ConfigError     # noqa: E402


def print_outcome(path):
    """Say what a finished run found (analysis.summary.outcome_lines); a paused one says so instead."""
    from analysis.summary import outcome_lines, summarize
    from store.runfile import read_run
    attrs, s, prof = read_run(path)
    if attrs.get("status") != "complete":
        print("outcome: %s is %s (the same command resumes it)" % (os.path.basename(path), attrs.get("status")))
        return
    print("outcome: " + "\n".join(outcome_lines(attrs, summarize(attrs, s, prof))))


def main():
    try:
        p, flags = resolve(sys.argv[1:], ROOT)
    except ConfigError as e:
        return "config error: %s" % e
    from engines import runner
    from engines.start import StartSlides
    rec = records.record_path(os.path.join(ROOT, "results"), p.preset, run_name(p))
    if os.path.exists(rec) and not p.output.overwrite:
        try:
            sparse = undersampled(records.verify_record(rec, run_name(p))[0].get("sample_dt"), p)
        except records.RecordError as e:
            return str(e)
        if not sparse:
            print("run %s is recorded in %s: skipped" % (run_name(p), os.path.relpath(rec, ROOT)))
            return 0
        print("run %s is recorded in %s, sampled sparser than its config asks now: running it again"
              % (run_name(p), os.path.relpath(rec, ROOT)))
    try:
        if flags.get("interactive"):
            runner.build_run(p, ROOT)
            print("scene ready: O.step() / O.run(); session objects in _gouge (p, layer, recorder, fluid)")
            return None
        path = runner.run(p, ROOT, pause_at=flags["pause_at"])
        print_outcome(path)
    except (runner.RunComplete, StartSlides) as e:   # done already, or no cycle: the start slid at the mean
        print(e)                                      # load, which is the draw's outcome (engines/start.py)
    except (runner.RunLocked, OSError) as e:
        return "%s: %s" % (type(e).__name__, e)
    return 0


try:
    status = main()
except Exception:                        # yade -x would print the traceback and exit 0: a failed run must not
    import traceback                     # look like a success to yade-batch, SLURM or a queue
    traceback.print_exc()
    sys.exit(1)
if status is not None:
    from engines.yade_env import utils
    if isinstance(status, str):
        print(status, file=sys.stderr)
        sys.exit(2)
    if utils.runningInBatch():
        utils.waitIfBatch()
    else:
        sys.exit(0)
