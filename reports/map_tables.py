"""The regime map's reports, as markdown lines (docs/results.md's blocks and yade_scripts/regime_map.py): the map beside
the paper's, P(mode) per cell, the criterion's threshold sensitivity, the stop rule's provisional draws, the
shakedown runs, the two readings of failure; and what the study cost by table (its runs' and starts' recorded
wall time). The rows and their rules are analysis/regimes.py's. Pure: no YADE."""
import math

from analysis.regimes import wilson, MODES, SHORT, map_rows, study_draws, map_cells, run_through, other_draw_through, steady_outcome, THRESHOLD_FACTORS, STUDY_TABLES
from physics.paper import paper_mode

__all__ = ["part_of", "cost_by_table", "start_makings", "cost_lines", "probability_lines", "paper_map",
           "threshold_sensitivity", "stopped_in_slide", "shakedown", "two_readings_lines"]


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


def _column(key):
    protocol, pair, tau0 = key
    return protocol + (" (%s)" % pair if pair else "") + (", tau = 0" if tau0 else "")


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
