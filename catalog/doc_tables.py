"""The tables and verdicts the docs quote, as markdown lines written from the committed records (the generated
blocks of catalog/doc_blocks.py; the report drivers in yade_scripts/ print the same lines). No YADE.

``GENERATORS``: block id -> () -> lines. Ids are ``<table>:<preset>``; ``verdict:paper`` is README's
"What it finds". Each function reads what it needs through catalog.draws (records first, else complete run
files), so a block is the records' word, not a number typed by hand.
"""
import csv
import os

from analysis import onset_delay, regimes
from analysis.momentum import closure
from analysis.thresholds import spread
from catalog import clock_records
from catalog.draws import WET_PAIRS, index, load, per_frequency, regime_rows, summarize, threshold_groups
from configs import ROOT, ConfigError, load_params
from physics.forcing import DRY_CYCLE, WET_CYCLE
from physics.paper import LAMBDA_T0, MODE_BANDS_HZ

__all__ = ["threshold_lines", "dt_check_lines", "closure_lines", "map_lines", "cost_lines", "verdict_lines",
           "GENERATORS", "generate"]


def _fmt(m, s, n, f="%.3f"):
    return "-" if n == 0 else (f % m) + ("" if n < 2 else (" ± " + f % s)) + " (%d)" % n


def threshold_lines(preset):
    """The quasi-static thresholds over packings: per preparation and protocol, mean ± std (packings)."""
    groups, missing = threshold_groups(preset)
    out = ["| preparation | walls | damping | protocol | ramp rate simulated | packings | phi0 | first slip "
           "| continuous sliding | phi at sliding | arrested slips |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for key in sorted(groups):
        rows = groups[key]
        cells = [_fmt(*spread([r[k] for r in rows]), f=f) for k, f in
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
                m, sd, n = regimes.mean_sd_n([r[q] for r in g])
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
    """The map beside the paper's (analysis/regimes.py paper_map)."""
    rows = regime_rows(preset)
    if not regimes.map_rows(rows):
        return ["(no draw of the study recorded yet: /usr/bin/python3 yade_scripts/sweep_status.py preset=%s)" % preset]
    return regimes.paper_map(rows)


def cost_lines(preset):
    """The study's cost by table, as its runs recorded it (analysis/regimes.py cost_by_table)."""
    from catalog.draws import other_run_costs
    return regimes.cost_lines(regimes.cost_by_table(regime_rows(preset), other_run_costs(preset)))[1:-1]


def _p(rows, modes, f_lo, f_hi, protocol, pair=""):
    """(count of draws in modes, draws) of the map's draws of a forcing over [f_lo, f_hi] Hz."""
    sel = [r for r in regimes.map_rows(rows) if r["protocol"] == protocol and r["pair"] == pair and not r["tau0"]
           and f_lo <= r["frequency"] <= f_hi]
    return sum(r["mode"] in modes for r in sel), len(sel)


def _more_packings(preset, rs, f_lo):
    """(Mode III draws, draws) of the thickness series' dry draws at the preset's thickness and >= f_lo Hz that
    the study's map does not hold (its other packings; catalog/thickness_series.py)."""
    from catalog.thickness_series import rows
    h = load_params([], {"preset": preset}).layer.h_over_d
    held = {r["record"] for r in rs}
    extra = [r for r in rows(lambda c: round(c.layer.h_over_d) == round(h) and c.forcing.frequency >= f_lo)
             if r["record"] not in held and r["protocol"] == "dry" and not r["tau0"]]
    return sum(r["mode"] == "III" for r in extra), len(extra)


def _cell(k, n):
    lo, hi = regimes.wilson(k, n)
    return "%d of %d, P = %.2f [%.2f, %.2f]" % (k, n, k / n, lo, hi) if n else "no draws"


def _delay(preset, f):
    """(delay wet - dry [T], half-width of its 95 % interval) at frequency f from results/<preset>/onset_phase.csv."""
    path = os.path.join(ROOT, "results", preset, "onset_phase.csv")
    with open(path) as fh:
        ps = [dict(r, frequency=float(r["frequency"]), phase_base=float(r["phase_base"])) for r in csv.DictReader(fh)]
    dry = [p["phase_base"] for p in ps if p["loads"] == "sliding" and p["protocol"] == "dry" and p["frequency"] == f]
    wet = [p["phase_base"] for p in ps if p["loads"] == "sliding" and p["protocol"] == "wet" and p["pair"] == "i"
           and p["frequency"] == f]
    centre = onset_delay.circular_mean(dry + wet)
    return onset_delay.welch(onset_delay.about(dry, centre), onset_delay.about(wet, centre))


def verdict_lines(preset="paper"):
    """README's "What it finds": one line per claim of the paper (its Sec. 3.1 map, Sec. 6 conclusions) with the
    verdict and the counts behind it, each linking the section of docs/results.md that measures why."""
    rs = regime_rows(preset)
    band = {m: (lo, hi) for m, lo, hi in MODE_BANDS_HZ}
    fails = ("I", "II", "III")
    sub = [_p(rs, fails, 0.0, 1e9, p, q) for p, q in (("dry", ""), ("wet", "i"))]
    one = [_p(rs, ("I",), *band["I"], p, q) for p, q in (("dry", ""), ("wet", "i"))]
    two = [_p(rs, ("II",), *band["II"], p, q) for p, q in (("dry", ""), ("wet", "i"))]
    win = [_p(rs, ("non-failure",), *band["non-failure"], p, q) for p, q in (("dry", ""), ("wet", "i"), ("wet", "ii"))]
    kilo = _p(rs, ("III",), 1000.0, 1000.0, "dry")
    high = [_p(rs, ("III",), 5000.0, 1e9, p, q) for p, q in (("dry", ""), ("wet", "i"))]
    more = _more_packings(preset, rs, 5000.0)
    wet_kilo = _p(rs, ("III",), 1000.0, 1000.0, "wet", "i")
    tau0 = [r for r in regimes.map_rows(rs) if r["tau0"]]
    groups, _ = threshold_groups(preset)
    gf = {k[3]: v for k, v in groups.items() if k[:3] == ("granfrix", "alternating", "coefficient") and k[4] == "x1"}
    phi0 = spread([r["phi0"] for r in gf["dry"]])
    sl = {p: spread([r["sliding"] for r in gf[p]]) for p in ("dry", "wet")}
    dphi = [r["phi_f"] - r["phi0"] for r in regimes.map_rows(rs) if r["mode"] in fails and not r["tau0"]
            and r["frequency"] <= 1 and r["phi_f"] == r["phi_f"]]
    d1, h1 = _delay(preset, 1.0)
    d100, h100 = _delay(preset, 100.0)
    S = "docs/results.md#"
    return [
        "| the paper's claim (its section) | here, at paper scale (h = 48 d) | verdict |",
        "|---|---|---|",
        "| cycles fail the layer below its quasi-static threshold (Sec. 3.1, conclusion 1) | dry %s; wet (i) %s draws "
        "fail, troughs 0.02 σ0 above each packing's threshold | reproduced ([map](%sthe-regime-map)) |"
        % ("%d of %d" % sub[0], "%d of %d" % sub[1], S),
        "| Mode I, failure and arrest, at 0.5-1 Hz (Sec. 3.1) | dry %s; wet (i) %s | reproduced "
        "([map](%sthe-regime-map)) |" % (_cell(*one[0]), _cell(*one[1]), S),
        "| Mode II, sliding without arrest, at 5-10 Hz (Sec. 3.1) | dry %s; wet (i) %s: each slide re-jams within "
        "the cycle | not reproduced ([Mode II](%smode-ii-where-each-slide-arrests)) |" % (_cell(*two[0]), _cell(*two[1]), S),
        "| no failure at 30-200 Hz, the window (Sec. 3.2) | non-failure: dry %s; wet (i) %s; wet (ii) %s; the failures "
        "are first-cycle slips of 1-2.3 × the threshold that shake down, as in the authors' code | partly: pair (ii) "
        "only ([window](%sthe-non-failure-window)) |" % (_cell(*win[0]), _cell(*win[1]), _cell(*win[2]), S),
        "| Mode III, continuous sliding, at ≥ 500 Hz (Sec. 3.1) | dry 1 kHz %s; 5-10 kHz: dry %s, wet (i) %s; dry 5-10 "
        "kHz on the thickness series' other packings: %s | partly: at the layer's quarter-wave resonance, above it "
        "as a draw of the packing ([Mode III](%smode-iii-and-the-layers-resonance)) |"
        % (_cell(*kilo), "%d of %d" % high[0], "%d of %d" % high[1], "%d of %d" % more, S),
        "| dry and wet equivalent at equal σ'n (conclusion 5) | thresholds dry %.3f ± %.3f, wet %.3f ± %.3f σ0 by the "
        "base (%d packings); wet (i) 1 kHz %s III | partly ([equivalence](%sdry-and-wet-at-equal-effective-stress)) |"
        % (sl["dry"][0], sl["dry"][1], sl["wet"][0], sl["wet"][1], sl["dry"][2], "%d of %d" % wet_kilo, S),
        "| the wet slip is delayed by dilatant hardening (Sec. 3.1) | wet - dry onset: 1 Hz %+.2f ± %.2f T, 100 Hz "
        "%+.2f ± %.2f T (95 %%) | partly: a diffusion delay above 10 Hz ([delay](%sthe-wet-dry-delay)) |"
        % (d1, h1, d100, h100, S),
        "| a ratchet of dilation to φf (Sec. 3.3, conclusion 3) | φ0 %.4f ± %.4f (the paper's 0.185); φf - φ0 at the "
        "0.5-1 Hz onsets %.4f to %.4f (the paper's 0.003-0.004) | partly ([ratchet](%sporosity-and-the-ratchet)) |"
        % (phi0[0], phi0[1], round(min(dphi), 4) + 0.0, round(max(dphi), 4) + 0.0, S),
        "| shear drives the low-frequency dilation, not the high (Sec. 4.2, Fig. 9) | τ = 0: %d of %d draws fail "
        "(1 Hz-10 kHz) | partly: no τ = 0 dilation at 1 kHz either ([τ = 0](%sthe-tau--0-controls-fig-9)) |"
        % (sum(r["mode"] in fails for r in tau0), len(tau0), S),
        "| inertia joins the momentum balance at kHz (Sec. 3.5, Figs. 7-8) | seepage balances the stress gradient; "
        "inertia ~f², at the stress gradient by 1 kHz | reproduced ([momentum](%sthe-momentum-balance-figs-7-8)) |" % S,
    ]


GENERATORS = {
    "verdict:paper": lambda: verdict_lines("paper"),
    "map:paper": lambda: map_lines("paper"),
    "map2:paper": lambda: regimes.two_readings_lines(regime_rows("paper")),
    "map:small": lambda: map_lines("small"),
    "cost:paper": lambda: cost_lines("paper"),
    "thresholds:paper": lambda: threshold_lines("paper"),
    "thresholds:small": lambda: threshold_lines("small"),
    "dtcheck:paper": lambda: dt_check_lines("paper"),
    "closure:paper": lambda: closure_lines("paper"),
}


def clock_threshold_lines():
    """The thickness series' continuous-sliding thresholds (its dry ramps; 48 d: the paper study's)."""
    from catalog.clock_tables import MAP_PACKINGS, THICKNESSES, measured_thresholds
    thr, missing = measured_thresholds()
    out = ["| h/d | " + " | ".join("packing %d" % s for s in MAP_PACKINGS) + " | mean ± sd |",
           "|---|" + "---|" * (len(MAP_PACKINGS) + 1)]
    for h in THICKNESSES:
        vals = [thr.get((h, s)) for s in MAP_PACKINGS]
        m, sd, n = spread([v for v in vals if v is not None])
        out.append("| %d | %s | %s |" % (h, " | ".join("-" if v is None else "%.3f" % v for v in vals),
                                         _fmt(m, sd, n)))
    if missing:
        out += ["", "(not measured yet: %s)" % "; ".join(missing)]
    return out


def clock_lambda_lines():
    """Steady sliding at imposed wall velocities (configs/sweeps/clocks_lambda.table): mu per run and the fit
    mu = mu_k + lambda gamma_dot per protocol (analysis/clocks.py)."""
    from analysis.clocks import fit_lambda
    from catalog.clock_tables import lambda_check
    rows, left = {}, 0
    for e, summary in clock_records.summaries("clocks_lambda.table"):
        if summary is None:
            left += 1
            continue
        st = summary.get("steady")
        if st:
            key = ("wet" if e.p.wet else "dry", lambda_check(e.description))
            rows.setdefault(key, []).append((e.p.layer.seed, st))
    out = ["| protocol | packing | I | gamma_dot [1/t0] | steady from [t0] | strain | mu (± se) | phi |",
           "|---|---|---|---|---|---|---|---|"]
    for (proto, check), rs in sorted(rows.items()):
        for seed, st in sorted(rs, key=lambda r: (r[0], r[1]["gamma_dot_t0"])):
            out.append("| %s%s | %d | %.2g | %.3g | %.0f | %.2f | %.3f ± %.3f | %.4f |" % (
                proto, " (%s)" % check if check else "", seed, st["inertial"], st["gamma_dot_t0"],
                st["start_t0"], st["strain"], st["mu"], st["mu_se"], st["phi"]))
    for (proto, check), rs in sorted(rows.items()):
        if check or len(rs) < 3:
            continue
        f = fit_lambda([r[1]["gamma_dot_t0"] for r in rs], [r[1]["mu"] for r in rs], [r[1]["mu_se"] for r in rs])
        out.append("")
        out.append("%s, %d runs: mu_k = %.3f [%.3f, %.3f], **lambda = %.0f t0 [%.0f, %.0f]** (the paper's Table 1: "
                   "%g t0)" % (proto, f["n"], f["mu_k"], f["mu_k_lo"], f["mu_k_hi"], f["lambda_t0"], f["lambda_lo"],
                               f["lambda_hi"], LAMBDA_T0))
    if left:
        out += ["", "(%d runs of the table not recorded yet: yade_scripts/sweep_status.py "
                "configs/sweeps/clocks_lambda.table)" % left]
    return out


def clock_zeta_lines():
    """zeta_v per run of configs/sweeps/clocks_zeta.table by its two readings (analysis/clocks.py): the phase
    lag behind the wall's square wave (periodic_lag) and the stacked relaxation (relaxation, zeta_v = 4 tau1);
    beside Eq. 16 with the measured dry lambda; the exponent of zeta_v(h) over the runs whose lag interval
    excludes zero."""
    from analysis.timescales import zeta_v
    from catalog.clock_tables import SIGMA_EFF
    lam = clock_records.dry_lambda()
    out = ["| h/d | packing | step [t0] | periods | zeta_v, phase lag [t0] (95 %) | zeta_v = 4 tau1, stacked [t0] (95 %) "
           "| Eq. 16, measured lambda [t0] |", "|---|---|---|---|---|---|---|"]
    left = 0
    for e, summary in clock_records.summaries("clocks_zeta.table"):
        if summary is None:
            left += 1
            continue
        p, r, g = e.p, summary.get("relaxation"), summary.get("lag")
        eq16 = "-"
        if lam and summary.get("steady"):
            ph = summary["steady"]["phi"]
            ze = [zeta_v(p.grains.rho_s, ph, p.layer.h_over_d * p.d, SIGMA_EFF * p.load.sigma0, x * p.t0) / p.t0
                  for x in (lam["lambda_t0"], lam["lambda_hi"], lam["lambda_lo"])]
            eq16 = "%.0f [%.0f, %.0f]" % tuple(ze)
        stacked = "%.0f [%.0f, %.0f]" % (4 * r["tau1_t0"], 4 * r["tau1_lo"], 4 * r["tau1_hi"]) if r else "no fit"
        lagged = "**%.0f** [%.0f, %.0f]" % (g["zeta_v_t0"], g["zeta_lo"], g["zeta_hi"]) if g else "-"
        out.append("| %d | %d | %.0f | %s | %s | %s | %s |" % (
            round(p.layer.h_over_d), p.layer.seed, p.forcing.velocity_period_t0 / 2, g["periods"] if g else "-",
            lagged, stacked, eq16))
    for reading, f in clock_records.zeta_exponents().items():
        out += ["", "zeta_v ~ h^b by the %s: **b = %.2f [%.2f, %.2f]** over the %d runs whose interval excludes "
                "zero, at h/d = %s (Eq. 16: b = 2)" % (reading, f["b"], f["b_lo"], f["b_hi"], f["n"], f["hs"])]
    if lam:
        out += ["", "Eq. 16's lambda: the dry fit of clocks_lambda.table, %.0f t0 [%.0f, %.0f]; sigma'_n = %g sigma0, "
                "phi the run's steady porosity" % (lam["lambda_t0"], lam["lambda_lo"], lam["lambda_hi"], SIGMA_EFF)]
    if left:
        out += ["", "(%d runs of the table not recorded yet)" % left]
    return out


def _stamp(hashes):
    """The defaults stamp of a table made on the current defaults: the sha1 of its rows' physics hashes."""
    import hashlib
    return hashlib.sha1(" ".join(hashes).encode()).hexdigest()[:8]


def _short(message, n=110):
    message = message.split(" (docs/")[0].split("; use ")[0]
    return message if len(message) <= n else message[:n - 1] + "…"


def stability_matrix_lines():
    """The stiff-case matrix as its record says (results/stability/matrix.json, make stability), stamped with
    the defaults it was measured on (tests/test_stability.py fails when they changed)."""
    from catalog.stability_cases import CASES, RECORD, read_record
    rec = read_record(RECORD)
    if rec is None:
        return ["(not measured: make stability)"]
    out = ["| case | outcome | start | e_kin max [J] | P_mean [sigma0] | note |", "|---|---|---|---|---|---|"]
    for name, _, _ in CASES:
        r = rec["cases"].get(name)
        if r is None:
            out.append("| %s | not measured | | | | |" % name)
            continue
        if r["outcome"] == "refused":
            out.append("| %s | refused | | | | %s |" % (name, _short(r["message"])))
            continue
        pm = r.get("P_mean_range")
        out.append("| %s | **%s** | %s | %.3g | %s | %s |" % (
            name, r["outcome"], "ramp (slid from rest)" if r["start"].startswith("ramp") else "rest", r["e_kin_max"],
            "%.2f … %.2f" % (pm[0] / r["sigma0"], pm[1] / r["sigma0"]) if pm else "-", "; ".join(r["problems"])))
    out += ["", "Measured on defaults %s (the physics hashes of the cases, catalog/stability_cases.py) at commit %s; "
            "`make stability` took %.0f s." % (_stamp([rec["cases"][n]["hash"] for n, _, _ in CASES if n in rec["cases"]]),
                                              rec.get("git_commit", "?")[:12], rec["wall_seconds"])]
    return out


def stability_coupling_lines():
    """The coupling scan as its record says (results/stability/coupling_scan.json): per walls, drag, k and beta
    the intervals that ran and that blew up, beside the bound the current defaults give."""
    from catalog.stability_cases import SCAN_RECORD, read_record, scan_params
    rec = read_record(SCAN_RECORD)
    if rec is None:
        return ["(not measured: yade -n -x yade_scripts/coupling_scan.py)"]
    groups = {}
    for r in rec["rows"]:
        groups.setdefault((r["walls"], r["drag"], r["k"], r["beta"]), []).append(r)
    out = ["| walls | drag | k [m²] | beta [1/Pa] | ran (T [t0]: outcome) | blew up at T [t0] | allowed now [t0] |",
           "|---|---|---|---|---|---|---|"]
    for (walls, drag, k, beta), rows in groups.items():
        ran = ["%.2f: %s" % (r["T_t0"], r["outcome"]) for r in rows if r["outcome"] != "unstable"]
        bad = ["%.2f" % r["T_t0"] for r in rows if r["outcome"] == "unstable"]
        p = scan_params(walls, drag, k, beta, 1)
        try:
            scan_params(walls, drag, k, beta, 1, physics_checks=True)
            limit = "%.2f" % (p.max_coupling_time / p.t0)
        except ConfigError as e:
            limit = "refused: Darcy time" if "Darcy time" in str(e) else "refused"
        out.append("| %s | %s | %g | %g | %s | %s | %s |" % (walls, drag, k, beta, ", ".join(ran) or "-",
                                                             ", ".join(bad) or "-", limit))
    out += ["", "Measured on defaults %s at commit %s (%d runs, %.0f s)." % (
        _stamp([r["hash"] for r in rec["rows"]]), rec.get("git_commit", "?")[:12], len(rec["rows"]), rec["wall_seconds"])]
    return out


def _accuracy_lines(preset):
    """The accuracy study's record (results/accuracy/<preset>.json) as one table, stamped."""
    from catalog.accuracy_cases import cases, read_record, record_path
    rec = read_record(preset)
    if rec is None:
        return ["(not measured: yade -n -x yade_scripts/accuracy_study.py preset=%s)" % preset]
    rows = rec["cases"]
    out = ["| scene | run | against | seconds | steps | h error [swing] | P_mean error [swing] | P_top error [swing] |",
           "|---|---|---|---|---|---|---|---|"]
    for name, scene, knob, ref in cases(preset):
        r = rows.get(name)
        if r is None:
            continue
        if "refused" in r:
            out.append("| %s | %s | %s | refused: %s | | | | |" % (scene, name, ref or "-", _short(r["refused"], 80)))
            continue
        def f(key):
            return "%.2g" % r[key] if key in r else "-"
        out.append("| %s | %s | %s | %.1f | %d | %s | %s | %s |" % (scene, name[len(scene) + 1:], (ref or "(reference)")[len(scene) + 1:] if ref else "(reference)",
                                                                  r["seconds"], r["steps"], f("h"), f("P_mean"), f("P_top")))
    out += ["", "Measured on defaults %s at commit %s (%s preset, %.0f s in all; %s)." % (
        _stamp([rows[c[0]]["hash"] for c in cases(preset) if c[0] in rows]), rec.get("git_commit", "?")[:12], preset,
        rec["wall_seconds"], os.path.relpath(record_path(preset), ROOT))]
    return out


def clock_wave_lines():
    """The wave clock per thickness and packing (catalog/clock_records.py wave_fits, wave_by_packing): the damped
    column of the frequency nearest the resonance, and the exponent of f_res(h)."""
    from analysis.clocks import power_law
    fits = clock_records.wave_fits()
    best = clock_records.wave_by_packing(fits)
    out = ["| h/d | packing | f [Hz] | lag across the layer [rad] | bottom / top swing | c [m/s] | Q | f_res = c/4h0 [Hz] |",
           "|---|---|---|---|---|---|---|---|"]
    for (h, seed), (f, fit) in sorted(best.items()):
        out.append("| %d | %d | %g | %.2f | %.2f | %.0f | %.1f | %.0f |" % (h, seed, f, fit["lag"], fit["ratio"], fit["c"],
                                                                            fit["Q"], fit["f_res"]))
    pts = [(h, fit["f_res"]) for (h, _), (_, fit) in best.items()]
    if len({h for h, _ in pts}) >= 2 and len(pts) >= 3:
        f = power_law(*zip(*pts))
        out += ["", "f_res ~ h^b: **b = %.2f [%.2f, %.2f]** over %d packings at h/d = %s (a wave: b = -1; Eq. 16's "
                "h^2 would be b = -2)" % (f["b"], f["b_lo"], f["b_hi"], f["n"], sorted({h for h, _ in pts}))]
    return out


CLOCK_TABLES = ("clocks_lambda", "clocks_zeta", "thickness_thresholds", "thickness_map", "thickness_resonance")


SMALL_TABLES = ("small_thresholds", "small_dry", "small_wet_i", "small_wet_ii", "small_tau0", "small_injection",
                "small_replicates")   # the small preset's study, made again at frequencies as given (docs/choices.md)


def clock_status_lines():
    """The clock study and the small preset's study from the committed records alone: per table, its rows with
    a record (or whose start slid at the mean load, its record too), the worst-case CPU-h of the others
    (catalog/study.py Entry.max_cpu_hours, starts counted once) and the CPU-h its records say it cost
    (catalog/study_cost.py; the paper study's own records left to it), then GranFrix's lambda runs and the total."""
    import glob
    from catalog.mean_load_slide import slid_source
    from catalog.study import entries
    from catalog.study_cost import spent_seconds
    stems = CLOCK_TABLES + SMALL_TABLES
    paths = [os.path.join(ROOT, "configs", "sweeps", s + ".table") for s in stems]
    paper = {d.path for d in index("paper", replicates=True)}
    spent = spent_seconds(paths, ROOT, exclude=paper)
    out = ["| table | rows | recorded | worst case of the rest [CPU-h] | spent [CPU-h] |", "|---|---|---|---|---|"]
    for stem, path in zip(stems, paths):
        rows = entries([path], ROOT)
        left = [e for e in rows if e.source() is None and not (e.hold_record and slid_source(None, e.hold_record))]
        starts = set()
        out.append("| %s | %d | %d | %.1f | %.2f |" % (stem, len(rows), len(rows) - len(left),
                                                       sum(e.max_cpu_hours(starts) for e in left), spent[path] / 3600))
    gf = sum(_json(f)["cpu_seconds"] for f in glob.glob(os.path.join(ROOT, "results", "clocks", "granfrix_lambda_s*.json")))
    out.append("| GranFrix lambda (yade_scripts/granfrix_lambda.py) | | | | %.2f |" % (gf / 3600))
    out.append("| **all** | | | | **%.1f** |" % ((sum(spent.values()) + gf) / 3600))
    return out


def thickness_boundary_lines():
    """The map's features per thickness and their exponents of h beside the clocks' (analysis/thickness.py
    boundaries, boundary_lines; catalog/clock_records.py zeta_exponents)."""
    from analysis.thickness import boundaries, boundary_lines
    from catalog.thickness_series import series_cells
    bs = boundaries(series_cells())
    if not bs:
        return ["(no draw of configs/sweeps/thickness_map.table recorded yet)"]
    return boundary_lines(bs, [(r, f["b"]) for r, f in clock_records.zeta_exponents().items()])


def _json(path):
    import json
    with open(path) as fh:
        return json.load(fh)


def granfrix_lambda_lines():
    """lambda by the authors' code beside this project's (results/clocks/granfrix_lambda_s*.json, written by
    yade_scripts/granfrix_lambda.py): per rate the steady window's mu, then both fits."""
    import glob
    paths = sorted(glob.glob(os.path.join(ROOT, "results", "clocks", "granfrix_lambda_s*.json")))
    if not paths:
        return ["(not measured yet: /usr/bin/python3 yade_scripts/granfrix_lambda.py exe=...)"]
    out = ["| code | packing | I | gamma_dot [1/t0] | steady from [t0] | strain | mu (± se) | phi |", "|---|---|---|---|---|---|---|---|"]
    fits = []
    for path in paths:
        rec = _json(path)
        for r in sorted(rec["rows"], key=lambda r: r["target_inertial"]):
            st = r["steady"]
            if st is None:
                out.append("| GranFrix %s | %d | %g | - | no steady window | | | |" % (rec["code_commit"], rec["seed"], r["target_inertial"]))
                continue
            out.append("| GranFrix %s | %d | %.2g | %.3g | %.0f | %.2f | %.3f ± %.3f | %.4f |" % (
                rec["code_commit"], rec["seed"], st["inertial"], st["gamma_dot_t0"], st["start_t0"], st["strain"],
                st["mu"], st["mu_se"], st["phi"]))
        fits.append((rec["seed"], rec["fit"], rec["cpu_seconds"]))
    ours = clock_records.dry_lambda()
    pooled = [st for path in paths for st in (r["steady"] for r in _json(path)["rows"]) if st]
    if len(fits) > 1:
        from analysis.clocks import fit_lambda
        fit = fit_lambda([st["gamma_dot_t0"] for st in pooled], [st["mu"] for st in pooled], [st["mu_se"] for st in pooled])
        out += ["", "GranFrix, %d runs on %d packings: mu_k = %.3f [%.3f, %.3f], **lambda = %.0f t0 [%.0f, %.0f]**"
                % (fit["n"], len(fits), fit["mu_k"], fit["mu_k_lo"], fit["mu_k_hi"], fit["lambda_t0"], fit["lambda_lo"],
                   fit["lambda_hi"])]
    for seed, fit, cpu in fits:
        out += ["", "GranFrix, packing %d, %d rates: mu_k = %.3f [%.3f, %.3f], **lambda = %.0f t0 [%.0f, %.0f]** (%.0f CPU-s)"
                % (seed, fit["n"], fit["mu_k"], fit["mu_k_lo"], fit["mu_k_hi"], fit["lambda_t0"], fit["lambda_lo"],
                   fit["lambda_hi"], cpu)]
    if ours:
        out += ["", "this project, dry, %d runs on 3 packings: mu_k = %.3f [%.3f, %.3f], lambda = %.0f t0 [%.0f, %.0f]; "
                "the paper's Table 1: %g t0" % (ours["n"], ours["mu_k"], ours["mu_k_lo"], ours["mu_k_hi"],
                                                ours["lambda_t0"], ours["lambda_lo"], ours["lambda_hi"], LAMBDA_T0)]
    return out


def thickness_map_lines():
    """The thickness series' map (catalog/thickness_series.py; analysis/thickness.py cell_lines)."""
    from analysis.thickness import cell_lines
    from catalog.thickness_series import series_cells
    cs = series_cells()
    return cell_lines(cs) if cs else ["(no draw of configs/sweeps/thickness_map.table recorded yet)"]


GENERATORS.update({
    "clocks:thickness_map": thickness_map_lines,
    "clocks:boundaries": thickness_boundary_lines,
    "clocks:status": clock_status_lines,
    "clocks:granfrix": granfrix_lambda_lines,
    "clocks:wave": clock_wave_lines,
    "accuracy:small": lambda: _accuracy_lines("small"),
    "accuracy:paper": lambda: _accuracy_lines("paper"),
    "stability:matrix": stability_matrix_lines,
    "stability:coupling": stability_coupling_lines,
    "clocks:thresholds": clock_threshold_lines,
    "clocks:lambda": clock_lambda_lines,
    "clocks:zeta": clock_zeta_lines,
})


def generate(block_id):
    """The lines of a generated block (GENERATORS), from the committed records alone (catalog.study
    records_only): what a clone of the repository would write."""
    from catalog.study import records_only
    with records_only():
        return GENERATORS[block_id]()
