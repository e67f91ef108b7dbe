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


def part_of(table):
    """"study" (the paper's protocols, controls, thresholds, injection), "replicates" (the draws reported on
    top of the study's cost, issue 10) or "comparison" (dt check, shakedown, literal loads, ...)."""
    if table.endswith("_replicates.table"):
        return "replicates"
    return "study" if table.endswith(STUDY_TABLES) else "comparison"


def cost_by_table(rs, other_runs):
    """{table: [runs, run seconds, starts made, their seconds]}: every recorded run of the study's tables (the
    cyclic rows rs, and other_runs: [(first table naming it, wall seconds)] of the thresholds and injection runs)
    under the first table naming it, each
    making of a shared start (start_makings) under the table of the first row (rs order) that used it;
    costs as the runs recorded them."""
    out = {}

    def add(table, i, seconds):
        cell = out.setdefault(table.rsplit("/", 1)[-1], [0, 0.0, 0, 0.0])
        cell[i] += 1
        cell[i + 1] += seconds if seconds == seconds else 0.0        # NaN: no recorded cost

    made = set(start_makings(rs))
    for r in rs:
        table = r["tables"][0] if r["tables"] else "?"
        if r["seconds"] is not None:
            add(table, 0, r["seconds"])
        for m in r["makings"]:
            if m in made:
                made.discard(m)
                add(table, 2, m[1])
    for table, seconds in other_runs:
        add(table, 0, seconds)
    return out


def start_makings(rs):
    """[(start state, seconds)] once per making of a shared start: a start lost with its machine is made
    again (other seconds), and each making cost its own; rows that loaded a made start carry its seconds."""
    out = []
    for m in (m for r in rs for m in r["makings"]):
        if m not in out:
            out.append(m)
    return out


def cost_lines(costs):
    """Markdown lines of cost_by_table, closed by the study's, the replicates', the comparisons' and all
    rows' totals (packings are not counted: they record no cost of their own in results/)."""
    out = []
    out.append("cost by table (each run once, under the first table naming it; each making of a shared start under its "
          "first run's; packings, 5-8 min each, not counted):\n")
    out.append("| table | part | runs | CPU-h | starts made | CPU-h | total CPU-h |")
    out.append("|---|---|---|---|---|---|---|")
    parts = {}
    for table in sorted(costs, key=lambda t: (part_of(t) != "study", part_of(t), t)):
        n, sec, k, hold = costs[table]
        tot = parts.setdefault(part_of(table), [0, 0.0, 0, 0.0])
        for i, v in enumerate((n, sec, k, hold)):
            tot[i] += v
        out.append("| %s | %s | %d | %.2f | %d | %.2f | %.2f |" % (table, part_of(table), n, sec / 3600, k, hold / 3600,
                                                             (sec + hold) / 3600))
    everything = [sum(v[i] for v in parts.values()) for i in range(4)]
    for label, (n, sec, k, hold) in [(p, parts[p]) for p in ("study", "replicates", "comparison") if p in parts] + \
            [("all", everything)]:
        out.append("| **%s** | | %d | %.2f | %d | %.2f | %.2f |" % (label, n, sec / 3600, k, hold / 3600, (sec + hold) / 3600))
    out.append("")
    return out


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


def probability_lines(rs):
    """Markdown lines: per protocol, pair, tau = 0, start, frequency, loads and step of the rows under the stop
    rule (a row run through repeats a stopped row's draw), the draws and P(mode) [95 % Wilson] of MODES."""
    out = []
    groups = {}
    for r in (r for r in rs if r["stop_rule"]):       # a row run through repeats a stopped row's draw
        draw = "cycle" if r["perturb"] == "cycle" else "hold"     # "cycle" replicates barely decorrelate
        groups.setdefault((r["protocol"], r["pair"], r["tau0"], r["start"], r["frequency"], r["loads"], r["dt"], draw),
                          []).append(r["mode"])
    out.append("| protocol | pair | tau = 0 | start | f [Hz] | loads from | dt/t_crit | draws | "
          + " | ".join("P(%s) [95 %% CI]" % m for m in MODES) + " |")
    out.append("|---|---|---|---|---|---|---|---|" + "---|" * len(MODES))
    for key in sorted(groups):
        modes = groups[key]
        n = len(modes)
        cells = []
        for m in MODES:
            k = modes.count(m)
            lo, hi = wilson(k, n)
            cells.append("%.2f [%.2f, %.2f]" % (k / n, lo, hi) if k else "0 [0, %.2f]" % hi)
        start = key[3] + (" (replicates on the shared start)" if key[7] == "cycle" else "")
        out.append("| %s | %s | %s | %s | %g | %s | %g | %d | %s |" % (key[0], key[1] or "-", "yes" if key[2] else "no", start,
                                                                key[4], key[5], key[6], n, " | ".join(cells)))
    return out


def map_rows(rs):
    """The study's draws that the map beside the paper's counts: start from rest, loads from continuous
    sliding, under the stop rule, replicates perturbed before their hold (not on the shared start, which
    barely decorrelates); every step pooled (docs/results.md, "The time step": 0.075-0.3 t_crit give the
    same outcome statistics); not the under-sampled ones (their criterion missed short slips: run again)."""
    return [r for r in study_draws(rs) if not r["undersampled"]]


def study_draws(rs):
    return [r for r in rs if r["start"] == "rest" and r["loads"] == "sliding" and r["stop_rule"]
            and r["perturb"] != "cycle"]


def _column(key):
    protocol, pair, tau0 = key
    return protocol + (" (%s)" % pair if pair else "") + (", tau = 0" if tau0 else "")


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


def _undersampled_row(rs, keys):
    """[The map's row of the draws it leaves out as under-sampled: per forcing of keys, their modes by
    frequency], or [] if there are none."""
    by = {}
    for r in study_draws(rs):
        if r["undersampled"]:
            by.setdefault((r["protocol"], r["pair"], r["tau0"]), {}).setdefault(r["frequency"], []).append(r["mode"])
    if not by:
        return []
    cell = {k: "; ".join("%g Hz: %s" % (f, ", ".join("%d %s" % (ms.count(m), SHORT[m]) for m in MODES if m in ms))
                         for f, ms in sorted(by_f.items())) for k, by_f in by.items()}
    return ["| - | under-sampled, not counted (run again) | %s |" % " | ".join(cell.get(k, "-") for k in keys)]


def paper_map(rs):
    """Markdown lines of map_cells: per frequency, the paper's mode and each forcing's draws as mode counts,
    with P(the paper's mode) [95 % Wilson] where the paper states one; then the draws agreeing with the
    paper, per forcing, and the draws that fail (any mode) in the paper's Mode I band (0.5-1 Hz) and above
    it (the frequencies each row spans: "f [Hz]"). A cell says how many of its Mode I draws the stop rule ended
    in a slide (stopped_in_slide) are provisional (not run through without it) or ran through to another mode."""
    cells = {}
    for c in map_cells(rs):
        cells.setdefault(c["frequency"], {}).setdefault((c["protocol"], c["pair"], c["tau0"]), {})[c["mode"]] = c
    keys = sorted({k for by in cells.values() for k in by}, key=lambda k: (k[2], k[0], k[1]))
    cut = {}            # Mode I draws stopped in a slide (stopped_in_slide): provisional, or their run-through's mode
    for r in (r for r in map_rows(rs) if r["mode"] == "I" and r.get("slide_at_stop")):
        o = run_through(rs, r)
        seen = o["mode"] if o else None
        if seen != "I":
            cut.setdefault((r["frequency"], (r["protocol"], r["pair"], r["tau0"])), []).append(
                "run through: %s" % seen if seen else "provisional")
    out = ["| f [Hz] | paper (Sec. 3.1) | " + " | ".join(_column(k) for k in keys) + " |",
           "|---|---|" + "---|" * len(keys)]
    agree = {k: [0, 0] for k in keys}
    fail = {band: {k: [0, 0] for k in keys} for band in ("low", "high")}
    for f in sorted(cells):
        want = paper_mode(f)
        row = []
        for k in keys:
            by_mode = cells[f].get(k)
            if not by_mode:
                row.append("-")
                continue
            counts = fail["low" if want == "I" else "high"][k]
            counts[0] += sum(c["count"] for m, c in by_mode.items() if m != "non-failure")
            counts[1] += next(iter(by_mode.values()))["draws"]
            text = ", ".join("%d %s" % (c["count"], SHORT[m]) for m, c in by_mode.items() if c["count"])
            if (f, k) in cut:
                text += " (%s)" % ", ".join("%d I %s" % (cut[(f, k)].count(v), v) for v in sorted(set(cut[(f, k)])))
            stated = next(iter(by_mode.values()))["paper_mode"]      # "" for tau = 0 and between the bands
            hit = by_mode[stated] if stated else None
            if hit:
                text += "; P = %.2f [%.2f, %.2f]" % (hit["p"], hit["ci_lo"], hit["ci_hi"])
                agree[k][0] += hit["count"]
                agree[k][1] += hit["draws"]
            row.append(text)
        out.append("| %g | %s | %s |" % (f, want or "-", " | ".join(row)))
    out.append("| all | agree with the paper | " + " | ".join("%d of %d" % tuple(agree[k]) if not k[2] else "-"
                                                              for k in keys) + " |")
    out.extend(_undersampled_row(rs, keys))
    for band, label in (("low", "fail, in the paper's Mode I band"), ("high", "fail, above it")):
        fs = [f for f in cells if (paper_mode(f) == "I") == (band == "low")]
        if fs:
            out.append("| %s | %s | %s |" % ("-".join("%g" % x for x in sorted({min(fs), max(fs)})), label,
                                             " | ".join("%d of %d" % tuple(fail[band][k]) if fail[band][k][1] else "-"
                                                        for k in keys)))
    return out


def threshold_sensitivity(rs):
    """Per protocol and frequency: the fraction of draws whose windowed slip rate ever exceeds the failure
    threshold times each THRESHOLD_FACTORS (failure = the windowed net slip rate above it, docs/analysis.md)."""
    out = []
    groups = {}
    for r in rs:
        if r["start"] == "rest" and r["perturb"] != "cycle" and r["loads"] == "sliding" and r["stop_rule"]:
            groups.setdefault((r["protocol"], r["pair"], r["tau0"], r["frequency"], r["dt"]), []).append(r)
    out.append("\nfailure against the velocity threshold, start from rest, loads from continuous sliding (draws failing;"
          " range of the max windowed net slip rate / V*):\n")
    out.append("| protocol | pair | tau = 0 | f [Hz] | dt/t_crit | draws | " + " | ".join("x%g" % k for k in THRESHOLD_FACTORS)
          + " | max rate / V* |")
    out.append("|---|---|---|---|---|---|" + "---|" * len(THRESHOLD_FACTORS) + "---|")
    for key in sorted(groups):
        g = groups[key]
        rates = [r["vmax_rate"] for r in g]
        cells = ["%d/%d" % (sum(v > k * r["v_th"] for v, r in zip(rates, g)), len(g)) for k in THRESHOLD_FACTORS]
        out.append("| %s | %s | %s | %g | %g | %d | %s | %.2g-%.2g |" % (key[0], key[1] or "-", "yes" if key[2] else "no",
              key[3], key[4], len(g), " | ".join(cells), min(rates), max(rates)))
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


def stopped_in_slide(rs):
    """The Mode I draws the stop rule ended less than a period after a slide began (summary ``slide_at_stop``):
    provisional, their last slide's arrest not seen (docs/analysis.md, "Stop rule"), with the mode of the same
    draw run through without the stop rule where the shakedown table has it (run_through). (A Mode II or III
    stopped in a slide is its mode.)"""
    out = []
    cut = [r for r in rs if r["slide_at_stop"] and r["mode"] == "I"]
    out.append("\nMode I stopped by the stop rule less than a period after a slide began (provisional)\n")
    out.append("| protocol | pair | f [Hz] | packing | replicate | onset [cycles] | last slide from [cycles] | cycles run "
          "| run through: mode, cycles slipping / run | record |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in cut:
        o, other = run_through(rs, r), other_draw_through(rs, r)
        seen = "%s, %s / %.0f" % (o["mode"], o["slip_cycles"], o["cycles"]) if o else "not run"
        if other is not None:
            seen += "; another draw (onset %s) run through: %s" % (
                "-" if other["onset_cycles"] is None else "%.3f" % other["onset_cycles"],
                "%s, %s / %.0f" % (other["mode"], other["slip_cycles"], other["cycles"]))
        out.append("| %s | %s | %g | %d | %d | %.2f | %.2f | %.2f | %s | %s |" % (
            r["protocol"], r["pair"] or "-", r["frequency"], r["packing"], r["replicate"], r["onset_cycles"],
            r["late_slide_cycles"], r["cycles"], seen, r["record"].rsplit("/", 1)[-1]))
    if not cut:
        out.append("(none)")
    return out


def shakedown(rs):
    """The runs made without the stop rule (configs/sweeps/<preset>_shakedown.table): which cycles slip."""
    out = []
    through = [r for r in rs if not r["stop_rule"]]
    if not through:
        return out
    out.append("\nrun through without the stop rule: cycles whose max windowed net slip rate exceeds the threshold\n")
    out.append("| protocol | pair | f [Hz] | packing | cycles run | mode (classifier) | cycles slipping | last slipping cycle "
          "| quiet cycles at the end | max rate / V* |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in through:
        out.append("| %s | %s | %g | %d | %.1f | %s | %s | %s | %s | %.2e |" % (
            r["protocol"], r["pair"] or "-", r["frequency"], r["packing"], r["cycles"], r["mode"], r["slip_cycles"],
            r["last_slip_cycle"], r["quiet_cycles"], r["vmax_rate"]))
    return out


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


def two_readings_lines(rs):
    """Markdown lines: per forcing and frequency of the map's draws (map_rows), P(fail) by the study's criterion
    (any windowed slip over the threshold, first cycle included) beside P(fail) by the cyclic steady state after
    the first cycle (steady_outcome, read on the draw's run without the stop rule where one exists: run_through),
    each with its 95 % Wilson interval, and the second reading's modes."""
    groups = {}
    for r in map_rows(rs):
        groups.setdefault(((r["protocol"], r["pair"], r["tau0"]), r["frequency"]), []).append(r)
    out = ["| forcing | f [Hz] | draws | P(fail), study's criterion | P(fail), after the first cycle | modes after the "
           "first cycle | complete cycles after the first (median) |", "|---|---|---|---|---|---|---|"]
    for (key, f), group in sorted(groups.items(), key=lambda kv: (kv[0][0][2], kv[0][0][0], kv[0][0][1], kv[0][1])):
        n = len(group)
        k1 = sum(r["mode"] != "non-failure" for r in group)
        longest = [run_through(rs, r) or r for r in group]
        steady = [steady_outcome(r) for r in longest]
        told = [m for m in steady if m is not None]
        k2 = sum(m != "non-failure" for m in told)
        lo1, hi1 = wilson(k1, n)
        lo2, hi2 = wilson(k2, len(told))
        modes = ", ".join("%d %s" % (told.count(m), SHORT[m]) for m in MODES if told.count(m))
        seen = sorted(math.floor(r["cycles"]) - 1 for r in longest if r.get("cycles") is not None and r["cycles"] >= 1)
        out.append("| %s | %g | %d | %.2f [%.2f, %.2f] | %s | %s%s | %s |" % (
            _column(key), f, n, k1 / n, lo1, hi1,
            "%.2f [%.2f, %.2f]" % (k2 / len(told), lo2, hi2) if told else "-", modes or "-",
            "; %d too short to tell" % (len(steady) - len(told)) if len(told) < len(steady) else "",
            "%g" % seen[len(seen) // 2] if seen else "-"))
    return out
