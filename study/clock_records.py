"""The clock study's records read back (docs/clocks.md): each clock table row's summary, the dry lambda fit,
and results/clocks.csv, one row per thickness and packing (yade_scripts/clock_results.py writes it,
tests/analysis/test_clocks.py checks it is what the records give now). Pure: no YADE.
"""
import math
import os

from analysis.clocks import fit_lambda
from analysis.timescales import zeta_v
from store import records
from study.clock_tables import SIGMA_EFF
from study.draws import load, summarize
from configs import ROOT

__all__ = ["summaries", "dry_lambda", "zeta_exponents", "wave_speed_by_h", "CSV", "CSV_FIELDS", "MAP_TABLE", "RESONANCE_TABLE", "MAP_TABLES", "csv_rows", "csv_text", "wave_fits", "steady_points", "steady_lambda", "nominal_inertial", "STEADY_TABLE", "VISITED_I",
           "wave_by_packing"]

CSV = os.path.join(ROOT, "results", "clocks.csv")
MAP_TABLE = os.path.join(ROOT, "configs", "sweeps", "thickness_map.table")   # the thickness series' map: its
#                                                                              >= 1 kHz rows give the wave clock
RESONANCE_TABLE = os.path.join(ROOT, "configs", "sweeps", "thickness_resonance.table")   # its Mode III test rows
MAP_TABLES = [MAP_TABLE, RESONANCE_TABLE]   # the series' draws: both tables
CSV_FIELDS = ("h_over_d", "packing", "lambda_t0", "lambda_lo", "lambda_hi", "zeta_v_t0", "zeta_v_lo", "zeta_v_hi",
              "zeta_v_reading", "zeta_v_relax_t0", "zeta_v_relax_lo", "zeta_v_relax_hi", "zeta_v_eq16_t0", "f_res_hz", "Q",
              "lambda_steady_t0", "lambda_steady_lo", "lambda_steady_hi", "steady_runs")


def summaries(table):
    """(entry, summarize() of its record, or None when not recorded yet) for each row of a clock table."""
    from study.entries import entries
    for e in entries([os.path.join(ROOT, "configs", "sweeps", table)], ROOT):
        src = e.source()
        yield e, None if src is None else summarize(*load(src))


def dry_lambda(packing=None):
    """The dry fit mu = mu_k + lambda gamma_dot (analysis/clocks.py fit_lambda) of the recorded clocks_lambda.table
    runs, of one packing or all (the check rows left out: clock_tables.lambda_check), or None with fewer than 3
    runs."""
    from study.clock_tables import lambda_check
    sts = [summary["steady"] for e, summary in summaries("clocks_lambda.table")
           if summary and summary.get("steady") and not e.p.wet and not lambda_check(e.description)
           and (packing is None or e.p.layer.seed == packing)]
    if len(sts) < 3:
        return None
    return fit_lambda([st["gamma_dot_t0"] for st in sts], [st["mu"] for st in sts], [st["mu_se"] for st in sts])


def zeta_exponents():
    """{reading: analysis/clocks.py power_law of zeta_v against h/d, with ``hs``}, for each of the two readings
    of clocks_zeta.table's runs (the phase lag, the stacked relaxation: zeta_v = 4 tau1) over the runs whose
    interval excludes zero, where they span two thicknesses and three runs."""
    from analysis.clocks import power_law
    pts = {"phase lag": [], "stacked relaxation": []}
    for e, summary in summaries("clocks_zeta.table"):
        if summary is None:
            continue
        r, g = summary.get("relaxation"), summary.get("lag")
        if g and g["zeta_lo"] > 0:
            pts["phase lag"].append((e.p.layer.h_over_d, g["zeta_v_t0"]))
        if r and r["tau1_lo"] > 0:
            pts["stacked relaxation"].append((e.p.layer.h_over_d, 4 * r["tau1_t0"]))
    out = {}
    for reading, hz in pts.items():
        if len({h for h, _ in hz}) >= 2 and len(hz) >= 3:
            out[reading] = dict(power_law(*zip(*hz)), hs=sorted({round(h) for h, _ in hz}))
    return out


def wave_speed_by_h(best=None):
    """{h/d: c [m/s]}: the damped column's wave speed per thickness, the mean over its packings of
    wave_by_packing (``best``: its result, if at hand)."""
    best = wave_by_packing(wave_fits()) if best is None else best
    by = {}
    for (h, _), (_, fit) in best.items():
        by.setdefault(h, []).append(fit["c"])
    return {h: sum(cs) / len(cs) for h, cs in by.items()}


def wave_fits():
    """[(h/d, packing, f [Hz], analysis/stress_swing.py steady_column)] of the thickness series' sheared dry records
    at >= WAVE_FMIN whose wave lags >= 1 rad across the layer (the wave clock: docs/clocks.md; 48 d: the paper
    study's)."""
    from analysis.stress_swing import WAVE_FMIN, steady_column
    from study.draws import index
    out = []
    for d in index(None, replicates=True, table_list=[t for t in MAP_TABLES if os.path.exists(t)]):
        path, c = d.path, d.p
        if c.forcing.kind != "cyclic_sigma" or c.forcing.frequency < WAVE_FMIN or c.load.tau_over_sigma0 == 0:
            continue
        attrs, s, prof = load(path)
        fit = steady_column(attrs, prof)
        if fit is not None and fit["lag"] >= 1.0:       # the wave resolved across the layer (WAVE_FMIN's rule, per h)
            out.append((round(c.layer.h_over_d), int(c.layer.seed), c.forcing.frequency, fit))
    return out


def wave_by_packing(fits):
    """{(h/d, packing): (f [Hz], steady column)} of the frequency at which the bottom swings most against the top
    (nearest the quarter-wave resonance, where the column's c and Q are best determined; far below it the
    profile is nearly uniform and the fit's Q unbounded)."""
    out = {}
    for h, seed, f, fit in fits:
        if (h, seed) not in out or fit["ratio"] > out[(h, seed)][1]["ratio"]:
            out[(h, seed)] = (f, fit)
    return out


def csv_rows():
    """results/clocks.csv's rows: per thickness and packing of clocks_zeta.table (48 d: also clocks_lambda's
    packings), lambda where measured (its packing's fit, at 48 d), zeta_v by the phase lag of its longest run
    (analysis/clocks.py periodic_lag; the most periods) and by the stacked relaxation, Eq. 16's zeta_v with the
    steady lambda of its own thickness (the steady rule's runs from the linear start, every packing; blank where
    there is none: no thickness borrows another's), the wave clock where measured, and the packing's own steady
    lambda with the count of its runs the steady rule passed (steady_runs: steady / recorded)."""
    by = {}
    for e, summary in summaries("clocks_zeta.table"):
        if summary is None:
            continue
        key = (round(e.p.layer.h_over_d), e.p.layer.seed)
        g, r = summary.get("lag"), summary.get("relaxation")
        cur = by.get(key)
        if cur is None or (g and g["periods"] > cur[0]):
            by[key] = (g["periods"] if g else 0, e.p, summary)
    wave = wave_by_packing(wave_fits())
    for key in wave:
        by.setdefault(key, (0, None, None))
    for e, _ in steady_points():
        by.setdefault((round(e.p.layer.h_over_d), e.p.layer.seed), (0, None, None))
    lam_h = {h: steady_lambda(h) for h in {h for h, _ in by}}
    rows = []
    for (h, seed), (_, p, summary) in sorted(by.items()):
        row = dict(h_over_d=h, packing=seed)
        if (h, seed) in wave:
            row.update(f_res_hz=wave[(h, seed)][1]["f_res"], Q=wave[(h, seed)][1]["Q"])
        lam = dry_lambda(seed) if h == 48 else None
        if lam:
            row.update(lambda_t0=lam["lambda_t0"], lambda_lo=lam["lambda_lo"], lambda_hi=lam["lambda_hi"])
        own = steady_lambda(h, packing=seed)
        pts = steady_points(h, "linear", seed)
        if pts:
            row["steady_runs"] = "%d/%d" % (sum(m["steady_rule"]["steady"] for _, m in pts), len(pts))
        if own:
            row.update(lambda_steady_t0=own["lambda_t0"], lambda_steady_lo=own["lambda_lo"],
                       lambda_steady_hi=own["lambda_hi"])
        if summary is None:
            rows.append(row)
            continue
        g, r = summary.get("lag"), summary.get("relaxation")
        if g:
            row.update(zeta_v_t0=g["zeta_v_t0"], zeta_v_lo=g["zeta_lo"], zeta_v_hi=g["zeta_hi"],
                       zeta_v_reading="phase lag, %d periods" % g["periods"])
        if r:
            row.update(zeta_v_relax_t0=4 * r["tau1_t0"], zeta_v_relax_lo=4 * r["tau1_lo"], zeta_v_relax_hi=4 * r["tau1_hi"])
        lam_own = lam_h.get(h)
        if lam_own and lam_own["lambda_t0"] > 0 and summary.get("steady"):
            row["zeta_v_eq16_t0"] = zeta_v(p.grains.rho_s, summary["steady"]["phi"], p.layer.h_over_d * p.d,
                                           SIGMA_EFF * p.load.sigma0, lam_own["lambda_t0"] * p.t0) / p.t0
        rows.append(row)
    return rows


def csv_text(rows=None):
    """The CSV file's text (4 significant digits of every float)."""
    return records.csv_text(CSV_FIELDS, csv_rows() if rows is None else rows)


STEADY_TABLE = "clocks_steady.table"
VISITED_I = 1e-2   # the cyclic runs' slips reach 1e-4-1e-2 V* at 48 d, I = gamma_dot t_i up to ~1e-2: the local
#                    slope dmu/dgamma_dot is fitted over the steady runs with I <= this (docs/clocks.md, "Steady")


def steady_points(h=None, start=None, packing=None):
    """[(entry, its summary)] of the recorded clocks_steady.table runs (those at h/d, from ``start``, of ``packing``
    when given), steady or not: summary["steady_rule"] is the steady rule's reading, summary["steady"] the window
    from h (the second reading)."""
    out = []
    for e, summary in summaries(STEADY_TABLE):
        if summary is None or not summary.get("steady_rule"):
            continue
        if h is not None and round(e.p.layer.h_over_d) != h:
            continue
        if start is not None and e.p.forcing.velocity_start != start:
            continue
        if packing is not None and e.p.layer.seed != packing:
            continue
        out.append((e, summary))
    return out


def nominal_inertial(e):
    """The inertial number a clocks_steady.table row was placed at (its description's ``I<value>``)."""
    return float(e.description.split("_I")[1].split("_")[0])


def steady_lambda(h, start="linear", packing=None, max_inertial=None):
    """fit_lambda over the steady runs (the steady rule passed) at h/d from ``start`` (of one packing, up to
    ``max_inertial``), with ``runs`` (steady ones) and ``of`` (recorded ones) added; None with fewer than 3 steady
    runs or fewer than 2 rates."""
    pts = steady_points(h, start, packing)
    ok = [m["steady_rule"] for e, m in pts if m["steady_rule"]["steady"]
          and (max_inertial is None or nominal_inertial(e) <= max_inertial)]
    if len(ok) < 3 or len({round(math.log10(st["inertial"]), 1) for st in ok}) < 2:
        return None
    fit = fit_lambda([st["gamma_dot_t0"] for st in ok], [st["mu"] for st in ok], [st["mu_se"] for st in ok])
    return dict(fit, runs=len(ok), of=len(pts))
