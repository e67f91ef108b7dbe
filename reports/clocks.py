"""docs/clocks.md's generated tables: the thickness thresholds, lambda, zeta_v, the wave clock, the thickness map
and its boundaries, the study's status, GranFrix's lambda.
Pure: no YADE; every number from the committed records."""
import os

from analysis.thresholds import spread
from study import clock_records
from study.draws import index
from configs import ROOT
from physics.paper import LAMBDA_T0

from reports.common import fmt_spread, read_json

__all__ = ['clock_threshold_lines', 'clock_lambda_lines', 'clock_zeta_lines', 'clock_wave_lines', 'CLOCK_TABLES', 'SMALL_TABLES', 'clock_status_lines', 'thickness_boundary_lines', 'granfrix_lambda_lines', 'thickness_map_lines', 'steady_lines']


def clock_threshold_lines():
    """The thickness series' continuous-sliding thresholds (its dry ramps; 48 d: the paper study's)."""
    from study.clock_tables import MAP_PACKINGS, THICKNESSES, measured_thresholds
    thr, missing = measured_thresholds()
    out = ["| h/d | " + " | ".join("packing %d" % s for s in MAP_PACKINGS) + " | mean ± sd |",
           "|---|" + "---|" * (len(MAP_PACKINGS) + 1)]
    for h in THICKNESSES:
        vals = [thr.get((h, s)) for s in MAP_PACKINGS]
        m, sd, n = spread([v for v in vals if v is not None])
        out.append("| %d | %s | %s |" % (h, " | ".join("-" if v is None else "%.3f" % v for v in vals),
                                         fmt_spread(m, sd, n)))
    if missing:
        out += ["", "(not measured yet: %s)" % "; ".join(missing)]
    return out


def clock_lambda_lines():
    """Steady sliding at imposed wall velocities (configs/sweeps/clocks_lambda.table): mu per run and the fit
    mu = mu_k + lambda gamma_dot per protocol (analysis/clocks.py)."""
    from analysis.clocks import fit_lambda
    from study.clock_tables import lambda_check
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
    from study.clock_tables import SIGMA_EFF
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


def clock_wave_lines():
    """The wave clock per thickness and packing (study/clock_records.py wave_fits, wave_by_packing): the damped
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
    (study/entries.py Entry.max_cpu_hours, starts counted once) and the CPU-h its records say it cost
    (reports/study_cost.py; the paper study's own records left to it), then GranFrix's lambda runs and the total."""
    import glob
    from study.mean_load_slide import slid_source
    from study.entries import entries
    from reports.study_cost import spent_seconds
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
    gf = sum(read_json(f)["cpu_seconds"] for f in glob.glob(os.path.join(ROOT, "results", "clocks", "granfrix_lambda_s*.json")))
    out.append("| GranFrix lambda (yade_scripts/granfrix_lambda.py) | | | | %.2f |" % (gf / 3600))
    out.append("| **all** | | | | **%.1f** |" % ((sum(spent.values()) + gf) / 3600))
    return out


def thickness_boundary_lines():
    """The map's features per thickness and their exponents of h beside the clocks' (analysis/thickness.py
    boundaries, boundary_lines; study/clock_records.py zeta_exponents)."""
    from analysis.thickness import boundaries, boundary_lines
    from study.thickness_series import series_cells
    bs = boundaries(series_cells())
    if not bs:
        return ["(no draw of configs/sweeps/thickness_map.table recorded yet)"]
    return boundary_lines(bs, [(r, f["b"]) for r, f in clock_records.zeta_exponents().items()])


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
        rec = read_json(path)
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
    pooled = [st for path in paths for st in (r["steady"] for r in read_json(path)["rows"]) if st]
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
    """The thickness series' map (study/thickness_series.py; analysis/thickness.py cell_lines)."""
    from analysis.thickness import cell_lines
    from study.thickness_series import series_cells
    cs = series_cells()
    return cell_lines(cs) if cs else ["(no draw of configs/sweeps/thickness_map.table recorded yet)"]


def steady_lines():
    """Steady sliding by the steady rule (configs/sweeps/clocks_steady.table; analysis/steady.py): per thickness,
    start and rate the runs that pass and their mu; per thickness and start lambda over every rate and the local
    slope over I <= study.clock_records.VISITED_I, beside the second reading (the window from h, analysis/clocks.py
    steady_start) over the same runs."""
    from analysis.clocks import fit_lambda
    from study.clock_records import VISITED_I, nominal_inertial, steady_lambda, steady_points
    pts = steady_points()
    if not pts:
        return ["(no run of configs/sweeps/clocks_steady.table recorded yet)"]
    cells = {}
    for e, m in pts:
        cells.setdefault((round(e.p.layer.h_over_d), e.p.forcing.velocity_start, nominal_inertial(e)), []).append(m)
    out = ["| h/d | start | I | steady runs | I measured | mu (mean ± sd, steady runs) | window opens [t0] | "
           "why not steady |", "|---|---|---|---|---|---|---|---|"]
    for (h, start, i), ms in sorted(cells.items()):
        sts = [m["steady_rule"] for m in ms]
        ok = [st for st in sts if st["steady"]]
        why = sorted({st["reason"].split(" (")[0] for st in sts if not st["steady"]})
        out.append("| %d | %s | %g | %d of %d | %s | %s | %s | %s |" % (
            h, start, i, len(ok), len(sts), "%.3g" % (sum(st["inertial"] for st in ok) / len(ok)) if ok else "-",
            fmt_spread(*spread([st["mu"] for st in ok])) if ok else "-",
            "%.0f-%.0f" % (min(st["start_t0"] for st in ok), max(st["start_t0"] for st in ok)) if ok else "-",
            "; ".join(why) or "-"))
    out += ["", "| h/d | start | runs | mu_k | lambda [t0], every rate | dmu/dgamma_dot [t0], I <= %g | "
            "second reading: lambda [t0], window from h, same runs |" % VISITED_I, "|---|---|---|---|---|---|---|"]

    def interval(f):
        return "%.0f [%.0f, %.0f]" % (f["lambda_t0"], f["lambda_lo"], f["lambda_hi"]) if f else "-"
    for h, start in sorted({(k[0], k[1]) for k in cells}):
        lam, low = steady_lambda(h, start), steady_lambda(h, start, max_inertial=VISITED_I)
        second = [m["steady"] for e, m in pts if round(e.p.layer.h_over_d) == h
                  and e.p.forcing.velocity_start == start and m.get("steady")]
        fit2 = fit_lambda([s2["gamma_dot_t0"] for s2 in second], [s2["mu"] for s2 in second],
                          [s2["mu_se"] for s2 in second]) if len(second) >= 3 else None
        n = sum(1 for e, _ in pts if round(e.p.layer.h_over_d) == h and e.p.forcing.velocity_start == start)
        out.append("| %d | %s | %s | %s | %s | %s | %s |" % (
            h, start, "%d of %d steady" % (lam["runs"], lam["of"]) if lam else "%d recorded" % n,
            "%.3f [%.3f, %.3f]" % (lam["mu_k"], lam["mu_k_lo"], lam["mu_k_hi"]) if lam else "-",
            interval(lam), interval(low), interval(fit2)))
    return out
