"""A study: the runs its yade-batch tables name, where each one stands, and what is left to run.

A study is a set of tables (``configs/sweeps/<preset>_*.table``; columns are config keys, plus ``config``
and ``preset``). Each table line resolves, without YADE, to its Params and so to its run name
(store.naming): that name is the run's identity on every machine. A run is

- ``recorded``: its figure-ready record is in results/<preset>/ and verifies (never run again);
- ``complete``: its run file is complete, the record not written yet (``collect_results.py``);
- ``running``: a live process holds its lock; ``dead``: unfinished and nobody holds it (the next
  sweep resumes it from its checkpoint or starts it again); ``failed``, ``unreadable``, ``missing``;
- ``damaged record``: a record that fails its checksum: restored from git (``git checkout -- <record>``), never
  run again (a paper-scale row is hours; what is in results/ is never run again);
- ``undersampled``: its record or run file samples sparser than its config asks now (store.status
  .undersampled: a low-frequency run made before the sampling resolved the failure window), so it is run
  again; the figures still draw the old record until then, the regime map does not count it;
- ``mean-load slide``: no run of its own, because its start from rest slid at the cycle's mean load
  (study.mean_load_slide): an outcome of the draw, recorded with the hold's record, never run again.

Figures and tables draw a study's runs through :func:`entries`, never by searching runs/ for the newest
file, so the demo and ad-hoc runs never enter a study's figure.
"""
import contextlib
import glob
import os

from analysis.failure import MEAN_LOAD_SLIDE   # also the status of a row whose start slid
from store import records
from study.mean_load_slide import hold_files, slid_source
from store.naming import physics_hash, run_name, run_path
from store.runfile import RunFileError, read_attr
from store.status import checkpoint_progress, file_undersampled, run_status, undersampled
from configs.params import ConfigError
from configs.tables import row_params, table_lines

__all__ = ["Entry", "MEAN_LOAD_SLIDE", "DAMAGED", "MISMATCH", "entries", "records_only", "TODO", "study_tables", "tables_of",
           "STEP_MS", "WET_OVER_DRY", "step_ms", "PROFILE_MS", "profile_ms"]

TODO = ("paused", "dead", "failed", "missing", "unreadable", "undersampled")   # (re)run these
DAMAGED = "damaged record"        # restored from git, not run (the status tools print the command)
MISMATCH = "not this row's run"   # a record or run file at the row's path holding another run: an error, never used
# ms per DEM step of one job with another on the second core (docs/performance.md, "Measured on the study's
# own runs": 1.5-2.3 ms at paper, ~0.1 at small); the status tools' cost estimates only
STEP_MS = {"paper": 1.5, "small": 0.1, "tiny": 0.1}
# the thickness series' presets (configs/presets.toml h16-h64; l = h, so N ~ h^2 and a step ~ N, docs/performance.md):
# the paper's ms x (h/48)^2, an upper bound at h < 48 (small's measured 0.1 ms is 0.6 x that scaling)
STEP_MS.update({"h%d" % h: round(STEP_MS["paper"] * (h / 48.0) ** 2, 3) for h in (16, 24, 32, 64)})
# a wet step over a dry one (docs/performance.md, "Wet against dry": 1.39 with step_cost at paper scale, 1.38 in
# the study's own 1 Hz runs side by side, 1.40 at small): STEP_MS is a dry step's
WET_OVER_DRY = 1.4
# ms per y-profile with its stress profile (docs/performance.md, "Profiles": 12 at paper with two jobs
# on the 2 cores, 2 at small; ~7 measured in a 10 kHz run): ~10 % of a 1 kHz run, 40-50 % at 5-10 kHz, where
# a profile comes every 8-13 steps
PROFILE_MS = {"paper": 12.0, "small": 2.0, "tiny": 2.0}
PROFILE_MS.update({"h%d" % h: round(PROFILE_MS["paper"] * (h / 48.0) ** 2, 2) for h in (16, 24, 32, 64)})


def step_ms(preset, wet=False):
    """ms per DEM step the status tools assume for a preset (STEP_MS; a preset not listed: small's), a wet
    scene's WET_OVER_DRY times a dry one's."""
    return STEP_MS.get(preset, STEP_MS["small"]) * (WET_OVER_DRY if wet else 1.0)


def profile_ms(preset):
    """ms per y-profile the status tools assume for a preset (PROFILE_MS; not listed: small's)."""
    return PROFILE_MS.get(preset, PROFILE_MS["small"])


HOLD_T0 = 4000.0   # t0 a hold to rest takes after its ramp (measured 1834-4070 t0 at paper, docs/performance.md)


def study_tables(root, preset):
    """The tables of a preset's study: configs/sweeps/<preset>_*.table, sorted."""
    return sorted(glob.glob(os.path.join(root, "configs", "sweeps", "%s_*.table" % preset)))


def tables_of(paths, presets, root):
    """The tables a command line names: its ``*.table`` paths, and every table of each preset's study."""
    tables = [os.path.abspath(t) for t in paths]
    for preset in presets:
        tables += study_tables(root, preset)
    return tables


class Entry:
    """One job of a study table: its Params, run name, run file, record and status."""

    def __init__(self, table, line, row, p, root, results_dir):
        self.table, self.line, self.row, self.p, self.root = table, line, row, p, root
        self.description = row.get("description", "l%d" % line)
        self.name = run_name(p)
        self.run_file = run_path(p, root)
        self.record = records.record_path(results_dir, p.preset, self.name)
        self.hold_run, self.hold_record = hold_files(p, root, results_dir)
        self.error = None
        self.slid_source = None          # the hold's record or run file, when the start slid at the mean load
        self.sparse_record = False       # its record samples sparser than the row asks now (run again)
        self.dirty = False               # its record was made by code no commit holds (git_commit "+dirty")
        self.status = self._status()

    def _mismatch(self, what, path, attrs_preset, config):
        """An error naming both when a file at this row's path is not this row's run (another preset, other
        physics: a run file copied or named by hand), else None."""
        own = physics_hash(config) if config else None
        if attrs_preset == self.p.preset and own == physics_hash(self.p.flat):
            return None
        return ("%s %s holds a run of preset %s, physics %s; %s:%d asks preset %s, physics %s (its name): not this "
                "row's run" % (what, os.path.relpath(path, self.root), attrs_preset, own,
                               os.path.relpath(self.table, self.root), self.line, self.p.preset, physics_hash(self.p.flat)))

    def _status(self):
        if os.path.exists(self.record):
            try:
                attrs, _, _ = records.verify_record(self.record, self.name)
            except records.RecordError as e:
                self.error = str(e)
                return DAMAGED
            self.error = self._mismatch("record", self.record, attrs.get("preset"), attrs.get("config"))
            if self.error:
                return MISMATCH
            self.dirty = str(attrs.get("git_commit", "")).endswith("+dirty")
            if not undersampled(attrs.get("sample_dt"), self.p):
                return "recorded"
            self.sparse_record = True
        status = run_status(self.run_file)
        if status not in ("missing", "unreadable") and os.path.exists(self.run_file):
            try:
                self.error = self._mismatch("run file", self.run_file, read_attr(self.run_file, "preset"),
                                            read_attr(self.run_file, "config"))
            except RunFileError as e:
                self.error = str(e)
            if self.error:
                return MISMATCH
        if status in ("complete", "paused", "dead") and file_undersampled(self.run_file, self.p):
            return "undersampled"
        if self.sparse_record and status not in ("complete", "running", "paused", "dead"):
            return "undersampled"
        if status in ("missing", "failed", "dead") and self.hold_run:
            try:
                self.slid_source = slid_source(self.hold_run, self.hold_record)
            except records.RecordError as e:
                self.error = str(e)
                return DAMAGED
            if self.slid_source:
                return MEAN_LOAD_SLIDE
        return status

    def source(self):
        """Path the figures read: the record if there is one, else the complete run file, else None. An
        under-sampled record stays what they read while its row runs again, until the new run is complete.
        Under ``records_only()`` (the docs' generated blocks) only the committed record counts."""
        if _RECORDS_ONLY:
            return self.record if os.path.exists(self.record) else None
        if self.status == "recorded" or (self.sparse_record and self.status != "complete"):
            return self.record
        if self.status == "complete" or (self.status == "undersampled" and run_status(self.run_file) == "complete"):
            return self.run_file
        return None

    def sparse_source(self):
        """Whether source() samples sparser than the row asks now (a draw left out of the map)."""
        src = self.source()
        return src is not None and (self.status == "undersampled" or (self.sparse_record and src == self.record))

    @property
    def start_folder(self):
        """The saved start-from-rest state this run loads (configs/hold.py), or None for other starts."""
        if not self.hold_run:
            return None
        from configs.hold import state_dir
        return state_dir(self.hold_run)

    def max_steps(self, starts_made=None):
        """DEM steps of the run if it never stops early (a failing cyclic run stops sooner, docs/analysis.md),
        less what a dead or paused run's checkpoint already holds (:meth:`time_left`), plus its start from rest if
        that is not made yet nor in ``starts_made`` (folders, updated here). Under ``records_only()`` neither
        this machine's checkpoints nor its start states count: the bound of a fresh clone."""
        p, starts_made = self.p, set() if starts_made is None else starts_made
        steps = self.time_left() / p.dt
        start = self.start_folder
        if start is not None and start not in starts_made and (_RECORDS_ONLY or not os.path.exists(start)):
            steps += (p.forcing.ramp_t0 + HOLD_T0) * p.t0 / p.dt
            starts_made.add(start)
        return steps

    def start_cpu_hours(self):
        """Worst case [CPU-h, at STEP_MS] of making this job's start from rest, 0 if it is made or the job
        has none: the part of a job that cannot pause (engines/checkpoint.py)."""
        start = self.start_folder
        if start is None or os.path.exists(start):
            return 0.0
        p = self.p
        return (p.forcing.ramp_t0 + HOLD_T0) * p.t0 / p.dt * step_ms(p.preset, p.wet) / 3.6e6

    def time_left(self):
        """Simulated time [s] the run has left if it never stops early: all of it, less what a dead or
        paused run's checkpoint already holds (it resumes from there; none under ``records_only()``)."""
        p = self.p
        resumes = not _RECORDS_ONLY and self.status in ("dead", "paused")
        done = checkpoint_progress(self.run_file) if resumes else 0.0
        return max(0.0, p.ramp_time + p.duration - done)

    def progress(self):
        """Fraction of its simulated time a dead or paused run's checkpoint holds (0 for other runs)."""
        p = self.p
        return 1.0 - self.time_left() / max(p.ramp_time + p.duration, 1e-300)

    def max_profiles(self):
        """y-profiles the run records if it never stops early (none in its start from rest)."""
        p = self.p
        if not p.profile_samples:
            return 0.0
        return self.time_left() / (p.sample_steps * p.dt * p.profile_samples)

    def max_cpu_hours(self, starts_made=None):
        """:meth:`max_steps` at this preset's :func:`step_ms` (dry or wet) and :meth:`max_profiles` at its
        PROFILE_MS [CPU-hours]: the worst case of running this job."""
        p = self.p
        ms = self.max_steps(starts_made) * step_ms(p.preset, p.wet) + self.max_profiles() * profile_ms(p.preset)
        return ms / 3.6e6


_RECORDS_ONLY = False


@contextlib.contextmanager
def records_only():
    """Within it, Entry.source() reads the committed records alone, never a run file of this machine: what the
    docs quote is what results/ holds on any clone (reports/pages.py)."""
    global _RECORDS_ONLY
    old, _RECORDS_ONLY = _RECORDS_ONLY, True
    try:
        yield
    finally:
        _RECORDS_ONLY = old


def entries(tables, root, results_dir=None):
    """[Entry] of every job of the tables (invalid rows raise ConfigError naming table and line)."""
    results_dir = results_dir or os.path.join(root, "results")
    out = []
    for table in tables:
        for line, row in table_lines(table):
            try:
                p = row_params(row, root)
            except ConfigError as e:
                raise ConfigError("%s:%d: %s" % (table, line, e)) from None
            out.append(Entry(table, line, row, p, root, results_dir))
    return out
