"""docs/results.md's generated tables: thresholds, the time-step check, the momentum closure, the map, the cost.
Pure: no YADE; every number from the committed records."""

from analysis import regimes
from reports import map_tables
from analysis.momentum import closure
from analysis.thresholds import spread
from study.draws import WET_PAIRS, index, load, per_frequency, regime_rows, summarize, threshold_groups
from physics.forcing import DRY_CYCLE, WET_CYCLE

from reports.common import fmt_spread

__all__ = ['threshold_lines', 'dt_check_lines', 'closure_lines', 'map_lines', 'cost_lines', 'margin_scan_lines']


def threshold_lines(preset):
    """The quasi-static thresholds over packings: per preparation and protocol, mean ± std (packings)."""
    groups, missing = threshold_groups(preset)
    out = ["| preparation | walls | damping | protocol | ramp rate simulated | packings | phi0 | first slip "
           "| continuous sliding | phi at sliding | arrested slips |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for key in sorted(groups):
        rows = groups[key]
        cells = [fmt_spread(*spread([r[k] for r in rows]), f=f) for k, f in
                 (("phi0", "%.4f"), ("first", "%.3f"), ("sliding", "%.3f"), ("phi_sliding", "%.4f"),
                  ("arrested_slips", "%.1f"))]
        out.append("| %s | %s | %s | %s | %s | %d | %s |" % (key + (len(rows), " | ".join(cells))))
    out += ["", "per packing (first slip / continuous sliding, sigma'_n/sigma0):", ""]
    for key in sorted(groups):
        out.append("- %s: " % " ".join(key) + ", ".join(
            "s%d %s/%s" % (r["seed"], "%.3f" % r["first"] if r["first"] else "-", "%.3f" % r["sliding"] if r["sliding"] else "-")
            for r in sorted(groups[key], key=lambda r: r["seed"])))
    if missing:
        out += ["", "(%d threshold runs not done yet: yade_scripts/sweep_status.py preset=%s)" % (missing, preset)]
    return out


def dt_check_lines(preset):
    """The time-step check: per protocol, frequency and packing run at more than one dt, each dt's draws and
    whether they match the smallest step's (analysis/regimes.py dt_matches)."""
    groups, out = {}, []
    for r in regime_rows(preset):
        if r["start"] == "rest" and r["loads"] == "sliding" and r["perturb"] != "cycle":
            key = (r["protocol"], r["pair"], r["tau0"], r["frequency"], r["packing"])
            groups.setdefault(key, {}).setdefault(r["dt"], []).append(r)
    for key in sorted(groups):
        by_dt = groups[key]
        if len(by_dt) < 2:
            continue
        out += ["", "%s%s, f = %g Hz%s, packing %d" % (key[0], " (%s)" % key[1] if key[1] else "", key[3],
                                                      ", tau = 0" if key[2] else "", key[4]), "",
                "| dt/t_crit | draws | modes | " + " | ".join(label for _, label in regimes.DT_QUANTITIES)
                + " | matches the smallest |", "|---|---|---|" + "---|" * len(regimes.DT_QUANTITIES) + "---|"]
        dts = sorted(by_dt)
        ref, verdict = by_dt[dts[0]], dts[0]
        for dt in dts:
            g = by_dt[dt]
            modes = ", ".join("%s %d" % (m, sum(r["mode"] == m for r in g)) for m in regimes.MODES
                              if any(r["mode"] == m for r in g))
            cells = []
            for q, _ in regimes.DT_QUANTITIES:
                m, sd, n = spread([r[q] for r in g])
                cells.append("-" if not n else ("%.4g" % m if n == 1 else "%.4g ± %.2g" % (m, sd)))
            ok, why = regimes.dt_matches(ref, g) if dt != dts[0] else (True, [])
            if ok and dt > verdict:
                verdict = dt
            out.append("| %g | %d | %s | %s | %s |" % (dt, len(g), modes, " | ".join(cells), "reference" if dt == dts[0]
                                                      else ("yes" if ok else "no") + (": " + "; ".join(why) if why else "")))
        out += ["", "largest matching dt: %g t_crit" % verdict]
    return out[1:] if out else ["no protocol and frequency of preset %s ran at more than one dt" % preset]


def closure_lines(preset):
    """How well Eq. 18 closes per protocol and frequency (main packing, replicate 0; analysis/momentum.py)."""
    runs = index(preset)
    out = ["| protocol | f [Hz] | profiles | stress | seepage | inertia | residual | residual / largest |",
           "|---|---|---|---|---|---|---|---|"]
    for kind, amp, label in ((DRY_CYCLE, None, "dry"), (WET_CYCLE, WET_PAIRS["i"], "wet (i)"),
                             (WET_CYCLE, WET_PAIRS["ii"], "wet (ii)")):
        for f, path in per_frequency(runs, kind, preset, amp).items():
            attrs, s, prof = load(path)
            m = closure(attrs, summarize(attrs, s, prof), prof)
            if m is not None:
                out.append("| %s | %g | %d | %.2g | %s | %.2g | %.2g | %.3f |" % (
                    label, f, m["profiles"], m["stress"], "-" if label == "dry" else "%.2g" % m["seepage"],
                    m["inertia"], m["residual"], m["ratio"]))
    return out


def map_lines(preset):
    """The map beside the paper's (reports/map_tables.py paper_map)."""
    rows = regime_rows(preset)
    if not regimes.map_rows(rows):
        return ["(no draw of the study recorded yet: /usr/bin/python3 yade_scripts/sweep_status.py preset=%s)" % preset]
    return map_tables.paper_map(rows)


def cost_lines(preset):
    """The study's cost by table, as its runs recorded it (reports/map_tables.py cost_by_table)."""
    from study.draws import other_run_costs
    return map_tables.cost_lines(map_tables.cost_by_table(regime_rows(preset), other_run_costs(preset)))[1:-1]


def margin_scan_lines():
    """The margin scan (configs/sweeps/margin_scan.table; study/margin_scan.py): per thickness, frequency, packing and
    load, both readings of failure (the criterion's mode, the magnitude reading's: analysis/cycle_slips.py), the
    peak windowed V/V* and the largest slip of a cycle, which cycles slide (>= 1e-3 V*), and the porosity each
    cycle added before the first slide and after it."""
    from analysis.cycle_slips import SLIDE_RATE, magnitude_reading
    from study.margin_scan import scan_draws
    draws = scan_draws()
    if not draws:
        return ["(no run of configs/sweeps/margin_scan.table recorded yet)"]
    out = ["| h/d | f [Hz] | packing | trough - threshold [σ0] | criterion | magnitude | cycles | peak V/V* | "
           "largest slip [d] | sliding cycles | dphi a cycle before / after the first slide [1e-4] |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]

    def mean(x):
        return "%.1f" % (1e4 * sum(x) / len(x)) if x else "-"
    for d in draws:
        label = ("%+.2f" % (round(d["margin"], 2) + 0.0)) + (" (literal 0.75 ± 0.07)" if d["literal"] else "")
        head = "| %d | %g | %d | %s |" % (d["h"], d["frequency"], d["packing"], label)
        if d["slid"]:
            out.append(head + " mean-load slide | mean-load slide | - | - | - | - | - |")
            continue
        m = d["summary"]
        pc = m["per_cycle"]
        mr = magnitude_reading(pc)
        sliding = [c for c, p in zip(pc["cycle"], pc["peak_rate"]) if p >= SLIDE_RATE]
        first = sliding[0] if sliding else len(pc["cycle"])
        before = [x for c, x in zip(pc["cycle"], pc["dphi"]) if c < first]
        after = [x for c, x in zip(pc["cycle"], pc["dphi"]) if c > first]
        out.append(head + " %s | %s | %d | %.1e | %.2g | %s | %s / %s |" % (
            m["mode"], mr["mode"], mr["cycles"], mr["peak"], max(pc["slip_d"]),
            ",".join(str(c) for c in sliding) or "none", mean(before), mean(after)))
    return out
