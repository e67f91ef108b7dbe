"""Where overrides come from: the command line and, under ``yade-batch``, one row of the sweep table.

Command line: ``yade yade_scripts/run.py configs/dry_cyclic.toml preset=small forcing.frequency=10``.
Batch table (yade-batch format: first non-comment line = column names, one job per line, the job's
line number in ``$YADE_BATCH`` as ``table:line``): columns are config keys with their dotted names, plus
``config`` (protocol TOML file(s), comma-separated, relative to the repository), ``preset`` and
``description`` (yade-batch's job name, ignored here). Table values override the command line.
Driver options that are not config keys (RUN_OPTIONS, bootstrap.py): ``interactive=1`` (build the scene,
do not run); ``pause_at=HH:MM`` (or seconds since the epoch; else $GOUGE_PAUSE_AT, which schedulers set) and
``pause_after=<s>`` of wall clock from now: checkpoint and pause there, the same command resumes
(engines/checkpoint.py).
"""
import os
import time

from .options import Option, OptionError, clock, flag, parse_only_exit, parse_options, positive
from .params import ConfigError, load_params, parse_overrides
from .tables import read_row, row_overrides

__all__ = ["read_table_row", "resolve", "RUN_OPTIONS", "PAUSE_ENV", "PAUSE_MARGIN_S"]

PAUSE_ENV = "GOUGE_PAUSE_AT"      # seconds since the epoch (or HH:MM) at which a scheduler's run pauses
PAUSE_MARGIN_S = 180.0            # s a schedule leaves between a run's pause deadline and its own end: one
                                  # sample interval (paper preset, 1 Hz: 8.9 k steps, ~70 s on the slowest
                                  # machine, docs/performance.md) and one checkpoint write (~1 s), with room
RUN_OPTIONS = (Option("interactive", flag, False, "build the scene, do not run; writes under runs/interactive/"),
               Option("pause_at", clock, None, "HH:MM (or s since the epoch): checkpoint and pause there"),
               Option("pause_after", positive, None, "s of wall clock from now: checkpoint and pause then"))


def pause_deadline(o, environ):
    """The earliest of pause_at, now + pause_after and $GOUGE_PAUSE_AT [s since the epoch], or None."""
    times = [t for t in (o.pause_at, o.pause_after and time.time() + o.pause_after) if t]
    if environ.get(PAUSE_ENV):
        try:
            times.append(clock(environ[PAUSE_ENV]))
        except ValueError as e:
            raise ConfigError("$%s = %r: %s" % (PAUSE_ENV, environ[PAUSE_ENV], e)) from None
    return min(times) if times else None


def read_table_row(table_file, line):
    """{column: value string} of the given (1-based, as in an editor) line of a yade-batch table."""
    try:
        return read_row(table_file, line)
    except (OSError, ValueError) as e:
        raise ConfigError(str(e)) from None


def resolve(argv, root, environ=os.environ):
    """Params and driver flags from argv (after the script name) and $YADE_BATCH; files relative to root."""
    try:
        o = parse_options(argv, RUN_OPTIONS, "run", passthrough=True)
    except OptionError as e:
        raise ConfigError(str(e)) from None
    files, over = parse_overrides(o.rest)
    batch = environ.get("YADE_BATCH", "")
    if batch:
        table, line = batch.rsplit(":", 1)
        files, row = row_overrides(read_table_row(table, int(line)), root, files)
        over.update(row)
    files = [f if os.path.isabs(f) else os.path.join(root, f) for f in files]
    flags = {"interactive": o.interactive, "pause_at": pause_deadline(o, environ)}
    p = load_params(files, over)
    parse_only_exit("run")                   # $GOUGE_PARSE_ONLY: the command line and its config are valid
    if flags.get("interactive"):         # an interactive session never writes a study's run file
        p = p.replace(**{"output.dir": os.path.join(p.output.dir, "interactive"), "output.overwrite": True})
    return p, flags
