"""The draws of a study that figures and reports read: the jobs of its tables, each from its results record
(results/<preset>/, committed) or else its complete run file (study/entries.py), never "the newest file in
runs/", so the demo and ad-hoc runs never enter a study's figure or table.

A preset's tables are ``configs/sweeps/<preset>_*.table`` (or those of $GOUGE_TABLES, colon-separated; records
under $GOUGE_RESULTS instead of results/); the replicate and comparison tables (``EXCLUDED``) enter only where
asked (``replicates=True``: the regime map, the probability statements). ``load`` remembers what it read
(``USED``), so a figure can list the files it drew. No YADE, no plotting.
"""
import os
import re
from dataclasses import dataclass, field

from analysis.summary import Summary, summarize as _summarize
from store import records
from store.runfile import read_run
from study.entries import entries, study_tables
from configs import ROOT, Params, load_params, params_of
from physics.forcing import DRY_CYCLE, DRY_RAMP, WET_CYCLE, is_hold, is_ramp
from physics.paper import PAIRS as WET_PAIRS   # Delta P / sigma0 of the two pairs

__all__ = ["Draw", "INJECTION_RATE", "EXCLUDED", "USED", "UNDERSAMPLED", "GAPS", "Missing", "tables", "index", "find", "regime_rows", "threshold_groups", "pinned_scaling", "delay_pairs", "twins",
           "other_run_costs",
           "per_frequency", "load", "summarize", "require", "dry_wet"]

# the constant-injection run's rate (the thresholds ramp at 2): read from its protocol file
INJECTION_RATE = load_params([os.path.join(ROOT, "configs", "wet_injection.toml")]).forcing.rate_over_sigma0
EXCLUDED = ("_replicates.table", "_startcompare.table", "_loadcriterion.table", "_dtcheck.table",
            "_shakedown.table", "_literal.table", "_ladder.table",
            "_ladder_ramps.table", "_ramprate.table")  # draws, comparisons:
#                                              the regime map (analysis/regimes.py) reads them, the figures do not
USED = []                                    # files drawn since the last save()
UNDERSAMPLED = set()                         # records index() found sampled sparser than their rows ask now


@dataclass
class Draw:
    """One job of a study with something to read: ``path`` (its record, or complete run file), ``p`` the Params
    its table row resolves to, ``tables`` the study tables that name it (file names), ``undersampled``: its
    record samples sparser than its row asks now (study/entries.py), to be run again."""
    path: str
    p: Params
    tables: list = field(default_factory=list)
    undersampled: bool = False


class Missing(Exception):
    """A figure or table lacks runs; the message lists them. ``outcome``: every run it lacks is an outcome
    (its start slid at the mean load, no cycle to draw), not a run left to make."""

    def __init__(self, message, outcome=False):
        super().__init__(message)
        self.outcome = outcome


def tables(preset, replicates=False):
    """The study's tables for preset ($GOUGE_TABLES overrides)."""
    env = os.environ.get("GOUGE_TABLES")
    found = env.split(":") if env else study_tables(ROOT, preset)
    return [t for t in found if replicates or not t.endswith(EXCLUDED)]


def pinned_scaling(p):
    """True when Params p, a table row's, simulates its frequencies at another scale than its preset does now:
    a comparison pinned to the frequency scaling it was run with (the small preset's h^2-scaled tables,
    docs/choices.md). Such a row is not a draw of the preset's study."""
    if p.preset not in _PRESET_SCALE:
        _PRESET_SCALE[p.preset] = load_params(preset=p.preset).time_scale
    return abs(p.time_scale - _PRESET_SCALE[p.preset]) > 1e-12


_PRESET_SCALE = {}


def index(preset, replicates=False, slid=False, table_list=None, pinned=False):
    """[Draw] of every job of the study with a record or a complete run file; unreadable records raise Missing
    naming the path. With ``slid``: instead, the jobs whose start slid at the mean load, each with its hold's
    record or run file (study/mean_load_slide.py; no cycle of theirs to draw). Rows pinned to another frequency
    scaling than their preset's (pinned_scaling) are left out unless ``pinned``."""
    out, by_src = [], {}
    for e in entries(table_list or tables(preset, replicates), ROOT, os.environ.get("GOUGE_RESULTS")):
        if e.status == "damaged record":
            raise Missing("unreadable: " + e.error)
        if not pinned and pinned_scaling(e.p):
            continue
        src = e.slid_source if slid else e.source()
        if src is None:
            continue
        key = e.name if slid else src                    # the rows on one slid start are draws of their own
        if key not in by_src:                            # a run named by two tables counts once
            sparse = not slid and e.sparse_source()
            by_src[key] = Draw(src, e.p, [], bool(sparse))
            out.append(by_src[key])
            if sparse:
                UNDERSAMPLED.add(src)
        by_src[key].tables.append(os.path.basename(e.table))
    return out


def _match(p, kind, preset, frequency, amplitude, tau0, rate):
    fc = p.forcing
    if fc.kind != kind or p.preset != preset or (p.load.tau_over_sigma0 == 0) != tau0:
        return False
    if rate is not None and abs(fc.rate_over_sigma0 - rate) > 1e-9:
        return False
    if frequency is not None and not (is_ramp(kind) or is_hold(kind)) and abs(fc.frequency - frequency) > 1e-9 * frequency:
        return False
    return amplitude is None or abs(fc.amplitude_over_sigma0 - amplitude) <= 1e-9


def find(kind, preset, frequency=None, amplitude=None, tau0=False, runs=None, rate=None):
    """Path of the study's run matching (the main packing's, replicate 0), or None. runs: [Draw] (default:
    index(preset))."""
    hits = [(d.p.layer.seed, d.p.start.replicate, d.path) for d in (runs if runs is not None else index(preset))
            if _match(d.p, kind, preset, frequency, amplitude, tau0, rate)]
    return min(hits)[2] if hits else None


def per_frequency(runs, kind, preset, amplitude=None, tau0=False):
    """{frequency: path} of the study's cyclic run per frequency (main packing, replicate 0); runs: [Draw]."""
    best = {}
    for d in runs:
        if _match(d.p, kind, preset, None, amplitude, tau0, None):
            key = (d.p.layer.seed, d.p.start.replicate)
            f = d.p.forcing.frequency
            if f not in best or key < best[f][0]:
                best[f] = (key, d.path)
    return {f: v[1] for f, v in sorted(best.items())}


def load(path):
    """(attrs, series, profiles) of a record (checksum verified) or a run file; remembered for save()."""
    USED.append(path)
    try:
        if os.path.abspath(path).startswith(os.path.join(os.environ.get("GOUGE_RESULTS", os.path.join(ROOT, "results")), "")):
            return records.read_record(path)
        return read_run(path)
    except (OSError, records.RecordError) as e:
        raise Missing("unreadable: %s (%s)" % (path, e)) from None


def summarize(attrs, s, prof):
    """The run's summary: the one stored in its record (made on the full-resolution run), else computed;
    keys added to the summary after a record was made are computed from the record's series."""
    if "summary" not in attrs:
        return _summarize(attrs, s, prof)
    return Summary(dict(_summarize(attrs, s, prof), **attrs["summary"]))


GAPS = []      # (label, why) of the runs a figure asked for and did not find since the last save()
SLID = "its start slid at the mean load before any cycle (a mean-load slide: no cycle to draw)"


def _why_missing(label, preset):
    """Why a labelled run ("dry 1 Hz", "wet (i) 100 Hz", ...) is missing: its start slid at the mean load (a
    draw's outcome: no cycle to draw), or it is not recorded (what to run)."""
    m = re.search(r"([\d.]+) Hz", label)
    wet = "wet" in label or "sheared" in label or "tau=0" in label
    if m and preset:
        f = float(m.group(1))
        for d in index(preset, slid=True):
            if abs(d.p.forcing.frequency - f) < 1e-9 * f and (d.p.forcing.kind == WET_CYCLE) == wet:
                return SLID
    return "not recorded: yade_scripts/sweep_status.py preset=%s says what to run" % preset


def require(found, preset=None):
    """found: {label: path or None}. The absent ones are kept in GAPS with why (the figure says so on itself,
    common.save); Missing only when none is there, naming what to do."""
    missing = [k for k, v in found.items() if v is None]
    if missing and len(missing) == len(found):
        why = {k: _why_missing(k, preset) for k in missing}
        raise Missing("nothing to draw: %s" % "; ".join("%s: %s" % kv for kv in why.items()),
                      outcome=all(w == SLID for w in why.values()))
    GAPS.extend((k, _why_missing(k, preset)) for k in missing)
    return found


def dry_wet(preset, freqs, runs=None):
    """{"dry f Hz": path, "wet f Hz": path (pair i)} for each frequency; raises Missing if any is absent."""
    runs = runs if runs is not None else index(preset)
    found = {}
    for f in freqs:
        found["dry %g Hz" % f] = find(DRY_CYCLE, preset, f, runs=runs)
        found["wet %g Hz" % f] = find(WET_CYCLE, preset, f, WET_PAIRS["i"], runs=runs)
    return require(found, preset)


def regime_rows(preset, table_list=None, keep=None):
    """analysis.regimes rows of every cyclic draw of a preset's study (replicates and comparisons included), and
    of its rows whose start slid at the mean load (mode MEAN_LOAD_SLIDE: no cycle, no run cost; the hold's wall
    time counts as its start's), in the map's order; with table_list, of those tables' rows instead (any
    preset: the thickness series, configs/sweeps/thickness_map.table); with keep (Params -> bool), of the
    draws it keeps alone (their records alone are read)."""
    from analysis import regimes
    from study.mean_load_slide import hold_summary
    out = []
    for d in index(preset, replicates=True, table_list=table_list):
        if not regimes.is_cyclic(d.p) or (keep is not None and not keep(d.p)):
            continue
        a, s, prof = load(d.path)
        out.append(regimes.row(d.p, summarize(a, s, prof), os.path.relpath(d.path, ROOT), a, d.tables, d.undersampled))
    for d in index(preset, replicates=True, slid=True, table_list=table_list):
        if keep is not None and not keep(d.p):
            continue
        m = hold_summary(d.path)
        out.append(regimes.row(d.p, dict(m, cycles=0.0, seconds=0.0, vmax_rate=m["slip_rate"]),
                               os.path.relpath(d.path, ROOT),
                               dict(start_state=os.path.relpath(d.path, ROOT), hold_seconds=m["seconds"]), d.tables))
    return regimes.sorted_rows(out)


def other_run_costs(preset):
    """[(first table naming it, wall seconds)] of the study's recorded runs that are not draws of the map (the
    thresholds, the injection): reports.map_tables.cost_by_table counts them."""
    from analysis import regimes
    return [(d.tables[0], load(d.path)[0].get("wall_seconds", float("nan")))
            for d in index(preset, replicates=True) if not regimes.is_cyclic(d.p)]


TWIN_KEYS = ("forcing.kind", "forcing.frequency", "forcing.mean_over_sigma0", "forcing.amplitude_over_sigma0",
             "layer.seed", "start.replicate", "load.tau_over_sigma0", "numerics.dt_over_tcrit")


def twins(path, runs):
    """The study's run at ``path`` and the shakedown table's runs with the same physics up to the stop rule
    (runs: [Draw])."""
    flat = next(d.p.flat for d in runs if d.path == path)
    return [path] + [d.path for d in runs if d.path != path and any(t.endswith("_shakedown.table") for t in d.tables)
                     and all(d.p.flat[k] == flat[k] for k in TWIN_KEYS)]


LITERAL = "_literal.table"     # the table of the paper's literal loads (study/sweeps.py literal_rows)


def delay_pairs(preset, runs=None, study=None):
    """Fig. 2's runs: [(label, dry path, wet path)]: the paper's-loads pair if both of its 1 Hz rows are run, then the
    study's pair (Missing if either of the study's is absent). runs: index(preset, replicates=True);
    study: index(preset) (both read here if None)."""
    runs = index(preset, replicates=True) if runs is None else runs
    literal = [d for d in runs if any(t.endswith(LITERAL) for t in d.tables)]
    out = []
    d, w = (find(DRY_CYCLE, preset, 1.0, runs=literal),
            find(WET_CYCLE, preset, 1.0, WET_PAIRS["i"], runs=literal))
    if d and w:
        out.append(("the paper's loads", d, w))
    main_ = {"dry 1 Hz": find(DRY_CYCLE, preset, 1.0, runs=study),
             "wet 1 Hz": find(WET_CYCLE, preset, 1.0, WET_PAIRS["i"], runs=study)}
    gone = [k for k, v in main_.items() if v is None]
    if gone and not out:                       # a pair is the figure's point: half of one is nothing to draw
        why = {k: _why_missing(k, preset) for k in gone}
        raise Missing("nothing to draw: %s" % "; ".join("%s: %s" % kv for kv in why.items()),
                      outcome=all(w == SLID for w in why.values()))
    if gone:
        GAPS.extend(("the study's pair, " + k, _why_missing(k, preset)) for k in gone)
        return out
    return out + [("the study's loads", main_["dry 1 Hz"], main_["wet 1 Hz"])]


def threshold_groups(preset):
    """({(prep.kind, layer.walls, grains.restitution_match, "dry" | "wet", "x<s>"): [thresholds_of a packing's ramp,
    with its seed]}, the count of threshold rows not done yet) of a preset's thresholds and prepcompare tables;
    s is the factor its ramp rate was simulated at (Params.time_scale: 9 for the small preset's ramps made under
    the h^2 frequency scaling, docs/choices.md)."""
    from analysis.thresholds import thresholds_of
    tables = [os.path.join(ROOT, "configs", "sweeps", "%s_%s.table" % (preset, n)) for n in ("thresholds", "prepcompare")]
    groups, missing = {}, 0
    for e in entries([t for t in tables if os.path.exists(t)], ROOT):
        src = e.source()
        if src is None:
            missing += 1
            continue
        a, s, _ = load(src)
        p = params_of(a)
        key = (p.prep.kind, p.layer.walls, p.grains.restitution_match,
               "dry" if p.forcing.kind == DRY_RAMP else "wet", "x%g" % p.time_scale)
        r = thresholds_of(a, s)
        r["seed"] = p.layer.seed
        groups.setdefault(key, []).append(r)
    return groups, missing
