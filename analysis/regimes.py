"""The regime map as probabilities (docs/results.md, "The regime map"): one row per cyclic draw of a study, and
P(mode | forcing, frequency) with 95 % Wilson intervals, beside the paper's map (physics/paper.py
MODE_BANDS_HZ). Pure: rows are built from a run's config, summary and attributes (study.draws reads them;
yade_scripts/regime_map.py writes results/<preset>/regimes.csv and regime_map.csv and prints the tables).

A draw whose start slid at the mean load, before any cycle, is a row of mode "mean-load slide" (its record:
the hold's; study/mean_load_slide.py), counted among the draws.
"""
import math
from collections.abc import Mapping
from dataclasses import dataclass, fields

from analysis.cycle_slips import magnitude_reading
from analysis.failure import MEAN_LOAD_SLIDE
from analysis.thresholds import spread
from physics.forcing import DRY_CYCLE, WET_CYCLE, is_periodic
from physics.paper import PAIRS as WET_PAIRS, paper_mode

MODES = ("non-failure", "I", "II", "III", MEAN_LOAD_SLIDE)   # the last: its start slid before any cycle
FIELDS = ("protocol", "pair", "loads", "mean", "frequency", "dt", "packing", "replicate", "perturb", "start", "tau0",
          "mode", "onset_t0",
          "onset_cycles", "vmax", "vmax_rate", "first_cycle_vmax", "after_first_vmax",
          "slide_periods", "slip_cycles", "last_slip_cycle", "quiet_cycles",
          "slide_at_stop", "phi0", "phi_f", "cycles", "undersampled", "record")
THRESHOLD_FACTORS = (0.5, 1.0, 2.0, 5.0)   # failure.velocity_over_vstar x these: does a mode hinge on it?
STUDY_TABLES = tuple("_%s.table" % k for k in ("dry", "wet_i", "wet_ii", "tau0", "thresholds", "injection"))  # issue 10 §2
SHORT = {"non-failure": "nf", "I": "I", "II": "II", "III": "III", MEAN_LOAD_SLIDE: "slide"}   # the map's cells


def wilson(k, n, z=1.96):
    """95 % Wilson score interval (lo, hi) of a binomial proportion k/n."""
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, c - h), min(1.0, c + h)


@dataclass(frozen=True)
class RegimeRow(Mapping):
    """One draw of a map: what the run was (protocol, loads, frequency, packing, replicate, start, step), what it
    found (mode, onset, rates, slips, porosity), its record, cost and tables. Read by attribute or by name
    (``r.mode``, ``r["mode"]``); a name that is not a field fails at once, ``get`` included. FIELDS are the
    columns of results/<preset>/regimes.csv."""
    protocol: str
    pair: str
    mean: float
    h_over_d: float
    loads: str
    frequency: float
    packing: int
    replicate: int
    start: str
    dt: float
    perturb: str
    tau0: bool
    mode: str
    onset_t0: object
    onset_cycles: object
    vmax: float
    vmax_rate: float
    v_th: float
    first_cycle_vmax: object
    after_first_vmax: object
    slide_periods: object
    slip_cycles: object
    last_slip_cycle: object
    quiet_cycles: object
    slide_at_stop: bool
    late_slide_cycles: object
    stop_rule: bool
    phi0: float
    phi_f: object
    cycles: object
    undersampled: bool
    record: str
    seconds: object
    tables: tuple
    makings: tuple
    magnitude: str = ""          # the magnitude reading's mode (analysis/cycle_slips.py magnitude_reading), "" unread
    dphi_to_slide: float = float("nan")   # porosity gained over the cycles before the first slide (>= 1e-3 V*)

    def _check(self, key):
        if key not in _ROW_FIELDS:
            raise KeyError("regime row has no field %r (analysis/regimes.py RegimeRow)" % (key,))

    def __getitem__(self, key):
        self._check(key)
        return getattr(self, key)

    def get(self, key, default=None):
        self._check(key)
        v = getattr(self, key)
        return default if v is None else v

    def __iter__(self):
        return iter(_ROW_FIELDS)

    def __len__(self):
        return len(_ROW_FIELDS)


_ROW_FIELDS = tuple(f.name for f in fields(RegimeRow))


def row(c, m, record, a, tables=(), undersampled=False):
    """One RegimeRow from a run's Params c, summary m, record path (relative to the repository), attributes a, the
    study tables naming it and whether its record is sampled sparser than its row asks now."""
    kind, amp = c.forcing.kind, c.forcing.amplitude_over_sigma0
    pair = "" if kind != WET_CYCLE else next((k for k, v in WET_PAIRS.items() if abs(v - amp) < 1e-9), "%g" % amp)
    return RegimeRow(protocol="dry" if kind == DRY_CYCLE else ("wet" if kind == WET_CYCLE else kind),
                     pair=pair, mean=c.forcing.mean_over_sigma0, h_over_d=c.layer.h_over_d,
                     loads=_loads(tables), frequency=c.forcing.frequency, packing=c.layer.seed,
                     replicate=c.start.replicate, start=c.start.kind,
                     dt=c.numerics.dt_over_tcrit, perturb=_perturbed_at(c),
                     tau0=c.load.tau_over_sigma0 == 0, mode=m["mode"], onset_t0=m.get("t_fail_t0"),
                     onset_cycles=m.get("t_fail_cycles"), vmax=m["vmax"], vmax_rate=m.get("vmax_rate", float("nan")),
                     v_th=c.failure.velocity_over_vstar, first_cycle_vmax=m.get("first_cycle_vmax"),
                     after_first_vmax=m.get("after_first_vmax"), slide_periods=m.get("slide_periods"),
                     slip_cycles=m.get("slip_cycles"), last_slip_cycle=m.get("last_slip_cycle"),
                     quiet_cycles=m.get("quiet_cycles"), slide_at_stop=m.get("slide_at_stop", False),
                     late_slide_cycles=m.get("late_slide_cycles"), stop_rule=c.failure.stop_cycles > 0,
                     phi0=m["phi0"], phi_f=m.get("phi_f"), cycles=m.get("cycles"), undersampled=bool(undersampled),
                     record=record, seconds=run_seconds(m.get("seconds"), a), tables=tuple(tables),
                     makings=tuple(makings_of(a)), **_magnitude(m))


def _magnitude(m):
    """The magnitude reading of a summary (its per-cycle table; a start that slid at the mean load: that)."""
    if m["mode"] == MEAN_LOAD_SLIDE:
        return dict(magnitude=MEAN_LOAD_SLIDE)
    pc = m.get("per_cycle")
    if not pc:
        return {}
    mr = magnitude_reading(pc)
    first = mr["first"]
    before = [d for c, d in zip(pc["cycle"], pc["dphi"]) if first is not None and c < first]
    return dict(magnitude=mr["mode"], dphi_to_slide=float(sum(before)) if first is not None else float("nan"))


def makings_of(a):
    """[(start state, hold seconds)] of the starts a record's row has made: its own, and those of the runs it
    superseded (collect_results.py carries them: a start made again elsewhere cost its own making)."""
    own = [(a["start_state"], a.get("hold_seconds", float("nan")))] if a.get("start_state") else []
    return own + [tuple(m) for m in a.get("superseded_makings", [])]


def run_seconds(seconds, a):
    """A run's recorded wall time [s] plus that of the runs of its row it superseded (collect_results.py
    carries it over when an under-sampled record is replaced): the CPU its row has cost."""
    return None if seconds is None else seconds + a.get("superseded_seconds", 0.0)


def is_cyclic(c):
    """True for a config whose run is a draw of the map (a periodic forcing: physics.forcing)."""
    return is_periodic(c.forcing.kind)


def sorted_rows(rs):
    """rs in the map's order: protocol, pair, tau = 0, start, frequency, step, packing, replicate."""
    return sorted(rs, key=lambda r: (r["protocol"], r["pair"], r["tau0"], r["start"], r["frequency"], r["dt"],
                                     r["packing"], r["replicate"]))


def _loads(named):
    """Which threshold set the run's loads: "first slip" when only the load-criterion table names it
    (where a packing's two thresholds coincide, the study's row and that table's are one run), "paper"
    for the paper's literal loads (the literal table), else "sliding"."""
    if named and all("_loadcriterion" in t for t in named):
        return "first slip"
    return "paper" if named and all("_literal" in t for t in named) else "sliding"


def _perturbed_at(c):
    """Where a replicate was perturbed (start.perturb; runs before the key: on the shared start), "" for none."""
    if not c.start.replicate:
        return ""
    return "before ramp" if c.start.kind == "ramp" else c.start.perturb


def map_rows(rs):
    """The study's draws that the map beside the paper's counts: start from rest, loads from continuous
    sliding, under the stop rule, replicates perturbed before their hold (not on the shared start, which
    barely decorrelates); every step pooled (docs/results.md, "The time step": 0.075-0.3 t_crit give the
    same outcome statistics); not the under-sampled ones (their criterion missed short slips: run again)."""
    return [r for r in study_draws(rs) if not r["undersampled"]]


def study_draws(rs):
    return [r for r in rs if r["start"] == "rest" and r["loads"] == "sliding" and r["stop_rule"]
            and r["perturb"] != "cycle"]


MAP_FIELDS = ("protocol", "pair", "tau0", "frequency", "paper_mode", "draws", "mode", "count", "p", "ci_lo", "ci_hi")


def map_cells(rs):
    """The map beside the paper's as rows (MAP_FIELDS): per forcing (protocol, pair, tau0), frequency and mode
    of MODES, the count of draws (map_rows) and its probability with a 95 % Wilson interval; paper_mode: the
    paper's mode of a sheared layer at that frequency (physics/paper.py paper_mode), "" where none is stated."""
    groups = {}
    for r in map_rows(rs):
        groups.setdefault((r["protocol"], r["pair"], r["tau0"], r["frequency"]), []).append(r["mode"])
    out = []
    for (protocol, pair, tau0, f), modes in sorted(groups.items()):
        n = len(modes)
        for m in MODES:
            lo, hi = wilson(modes.count(m), n)
            out.append(dict(protocol=protocol, pair=pair, tau0=tau0, frequency=f,
                            paper_mode="" if tau0 else paper_mode(f) or "", draws=n, mode=m, count=modes.count(m),
                            p=modes.count(m) / n, ci_lo=lo, ci_hi=hi))
    return out


SAME_ONSET_CYCLES = 1e-3    # a run-through repeats a stopped row's trajectory: the same onset, to the sample


ROW_KEYS = ("protocol", "pair", "tau0", "mean", "frequency", "dt", "packing", "replicate", "perturb", "start")


def run_through(rs, r):
    """The row of rs that runs r's draw through without the stop rule (a shakedown row), or None: the same row
    keys, and the same onset. A wet start made again on another kind of CPU is another draw, and so is a run
    resumed from a checkpoint before its onset: a resume matches to round-off, which grows (docs/choices.md,
    "Where a run is reproducible"; tests/engines/test_checkpoint.py)."""
    for o in _through_rows(rs, r):
        if ((o.get("onset_cycles") is None) == (r.get("onset_cycles") is None)
                and abs((o.get("onset_cycles") or 0.0) - (r.get("onset_cycles") or 0.0)) < SAME_ONSET_CYCLES):
            return o
    return None


def other_draw_through(rs, r):
    """A run-through row with r's row keys that is another draw (another onset), or None."""
    same = run_through(rs, r)
    return next((o for o in _through_rows(rs, r) if o is not same), None)


def _through_rows(rs, r):
    return [o for o in rs if not o["stop_rule"] and all(o.get(k) == r.get(k) for k in ROW_KEYS)]


DT_QUANTITIES = (("onset_t0", "onset [t0]"), ("vmax_rate", "max rate [V*]"), ("phi_f", "phi_f"))


def dt_matches(ref, other):
    """The time-step check (yade_scripts/dt_check.py): (True/False, reasons) of group `other` against the
    smallest-dt group `ref` (lists of regime rows);
    with one draw in each group only the modes are compared (reasons then says so, and True stays True)."""
    reasons, compared = [], 0
    for mode in MODES:
        a = wilson(sum(r["mode"] == mode for r in ref), len(ref))
        b = wilson(sum(r["mode"] == mode for r in other), len(other))
        if a[1] < b[0] or b[1] < a[0]:
            reasons.append("P(%s) intervals apart" % mode)
    for key, label in DT_QUANTITIES:
        (ma, sa, na), (mb, sb, nb) = spread([r[key] for r in ref]), spread([r[key] for r in other])
        if not (na and nb):
            continue
        sds = [s for s in (sa, sb) if s == s]
        if not sds:
            continue
        compared += 1
        se = math.sqrt(sum(s * s for s in sds) / len(sds)) * math.sqrt(1.0 / na + 1.0 / nb)
        if abs(ma - mb) > 2 * se:
            reasons.append("%s %.3g vs %.3g (2 s.e. %.2g)" % (label, mb, ma, 2 * se))
    ok = not reasons
    if not compared:
        reasons.append("modes only: one draw each")
    return ok, reasons


STEADY_FROM_CYCLE = 2   # the map's second reading counts slips from this complete cycle on (the first left out)


def steady_outcome(r):
    """A draw's outcome by the map's second reading, the cyclic steady state after the first cycle: its mode if
    it slips (windowed net rate over failure.velocity_over_vstar) in a complete cycle from STEADY_FROM_CYCLE on,
    "non-failure" if it slipped in the first cycle alone or never, a mean-load slide as it is; None when it has
    fewer than STEADY_FROM_CYCLE complete cycles (it cannot tell)."""
    if r["mode"] in ("non-failure", MEAN_LOAD_SLIDE):
        return r["mode"]
    if r.get("cycles") is None or not r["cycles"] >= STEADY_FROM_CYCLE or r.get("last_slip_cycle") is None:
        return None
    return r["mode"] if r["last_slip_cycle"] >= STEADY_FROM_CYCLE else "non-failure"

