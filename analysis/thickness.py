"""The thickness test of the map (docs/clocks.md, "The thickness test of the map"): dry Protocol 1 at h = 16-64 d
without frequency scaling, per thickness and frequency the draws' failure and mode probabilities with 95 %
Wilson intervals, their slip rates, and the dimensionless frequencies the map is tested to collapse on:
f zeta_v(h) (the paper's Sec. 5: boundaries move with the momentum-diffusion time) and f h / c (the
quarter-wave resonance's clock). Pure: rows are analysis/regimes.py rows (with h_over_d).
"""
import math

from analysis.clocks import power_law
from analysis.failure import MEAN_LOAD_SLIDE
from analysis.regimes import SHORT, MODES, steady_outcome, wilson

__all__ = ["CELL_FIELDS", "cells", "cell_lines", "zeta_by_h", "boundaries", "slope_range", "boundary_exponents",
           "boundary_lines"]

CELL_FIELDS = ("h_over_d", "frequency", "draws", "p_fail", "p_fail_lo", "p_fail_hi", "p_III", "p_III_lo", "p_III_hi",
               "p_after_first", "p_after_first_lo", "p_after_first_hi", "modes", "vmax_rate_median",
               "first_cycle_vmax_median", "after_first_vmax_median", "slide_periods_median", "f_zeta_v", "f_h_over_c")


def _median(values):
    v = sorted(x for x in values if x is not None and x == x)
    return v[len(v) // 2] if v else float("nan")


def cells(rows, zeta_t0=None, t0=None, d=None, c=None):
    """Per (h/d, frequency) of dry cyclic rows: draws, P(fail) (any mode but non-failure, a mean-load slide
    included), P(III), P(fail after the first cycle) (analysis/regimes.py steady_outcome; over the draws that can
    tell), the modes, the median max windowed rate, first-cycle rate and rate after the first cycle [V*], the
    median of the draws' median slide durations [periods] (over the draws that slide), and where given the clocks:
    zeta_t0 {h/d: zeta_v [t0]} and t0 [s] give f zeta_v; d [m] and c (m/s, or {h/d: m/s}) give f h / c."""
    groups = {}
    for r in rows:
        if r["protocol"] == "dry" and not r["tau0"]:
            groups.setdefault((round(r["h_over_d"]), r["frequency"]), []).append(r)
    out = []
    for (h, f), group in sorted(groups.items()):
        n = len(group)
        modes = [r["mode"] for r in group]
        k_fail = sum(m != "non-failure" for m in modes)
        k3 = modes.count("III")
        told = [m for m in (steady_outcome(r) for r in group) if m is not None]
        k_after = sum(m != "non-failure" for m in told)
        row = dict(h_over_d=h, frequency=f, draws=n, p_fail=k_fail / n, p_III=k3 / n,
                   p_after_first=k_after / len(told) if told else float("nan"),
                   modes=", ".join("%d %s" % (modes.count(m), SHORT[m]) for m in MODES if modes.count(m)),
                   vmax_rate_median=_median(r["vmax_rate"] for r in group if r["mode"] != MEAN_LOAD_SLIDE),
                   first_cycle_vmax_median=_median(r["first_cycle_vmax"] for r in group),
                   after_first_vmax_median=_median(r.get("after_first_vmax") for r in group),
                   slide_periods_median=_median(r.get("slide_periods") for r in group),
                   f_zeta_v=f * zeta_t0[h] * t0 if zeta_t0 and h in zeta_t0 and t0 else float("nan"),
                   f_h_over_c=f * h * d / (c.get(h, math.nan) if isinstance(c, dict) else c) if d and c else math.nan)
        row["p_fail_lo"], row["p_fail_hi"] = wilson(k_fail, n)
        row["p_III_lo"], row["p_III_hi"] = wilson(k3, n)
        row["p_after_first_lo"], row["p_after_first_hi"] = wilson(k_after, len(told)) if told else (math.nan, math.nan)
        out.append(row)
    return out


def cell_lines(cs):
    """Markdown lines of cells()."""
    out = ["| h/d | f [Hz] | draws | modes | P(fail) | P(III) | P(fail after the first cycle) | max windowed rate "
           "[V*] | first cycle [V*] | after the first cycle [V*] | slide [T] | f ζv | f h/c |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cs:
        out.append("| %d | %g | %d | %s | %.2f [%.2f, %.2f] | %.2f [%.2f, %.2f] | %s | %.2g | %.2g | %.2g | %s | %s | %s |" % (
            c["h_over_d"], c["frequency"], c["draws"], c["modes"], c["p_fail"], c["p_fail_lo"], c["p_fail_hi"],
            c["p_III"], c["p_III_lo"], c["p_III_hi"],
            "-" if c["p_after_first"] != c["p_after_first"] else "%.2f [%.2f, %.2f]" % (
                c["p_after_first"], c["p_after_first_lo"], c["p_after_first_hi"]),
            c["vmax_rate_median"], c["first_cycle_vmax_median"], c["after_first_vmax_median"],
            "-" if c["slide_periods_median"] != c["slide_periods_median"] else "%.2g" % c["slide_periods_median"],
            "-" if c["f_zeta_v"] != c["f_zeta_v"] else "%.3g" % c["f_zeta_v"],
            "-" if c["f_h_over_c"] != c["f_h_over_c"] else "%.3g" % c["f_h_over_c"]))
    return out


def zeta_by_h(clock_rows):
    """{h/d: zeta_v [t0]} from results/clocks.csv's rows (study/clock_records.py csv_rows): per thickness, of
    the two readings the one whose runs resolve it (interval above zero) with the smaller mean relative
    half-width, averaged over those runs. A thickness neither reading resolves is left out."""
    by = {}
    for r in clock_rows:
        for reading, (v, lo, hi) in (("lag", ("zeta_v_t0", "zeta_v_lo", "zeta_v_hi")),
                                     ("relax", ("zeta_v_relax_t0", "zeta_v_relax_lo", "zeta_v_relax_hi"))):
            if r.get(lo) is not None and r[lo] > 0:
                by.setdefault(r["h_over_d"], {}).setdefault(reading, []).append((r[v], (r[hi] - r[lo]) / 2 / r[v]))
    out = {}
    for h, readings in by.items():
        best = min(readings.values(), key=lambda vs: sum(w for _, w in vs) / len(vs))
        out[h] = sum(v for v, _ in best) / len(best)
    return out


FEATURES = {"III": "Mode III (largest P(III))", "minimum": "response minimum",
            "steady": "failing after the first cycle (P >= 1/2) from"}


def _bracket(fs, i):
    """(lo, hi) [Hz] of the i-th of sorted frequencies fs: the geometric midpoints to its neighbours (itself
    at an end of the set), the range a boundary found at fs[i] can lie in."""
    lo = math.sqrt(fs[i - 1] * fs[i]) if i > 0 else fs[i]
    hi = math.sqrt(fs[i] * fs[i + 1]) if i + 1 < len(fs) else fs[i]
    return lo, hi


def boundaries(cs):
    """The map's two features per thickness, read off cells cs by stated rules: "III", the frequency where
    P(III) is largest (the lowest of ties; none where no draw is Mode III), "minimum", the frequency of the
    smallest median max windowed rate (the response minimum), and "steady", the lowest frequency at which at
    least half the draws that can tell still fail after the first cycle (the map's second reading: where the
    layer stops shaking down); each with its bracket (_bracket), whether it
    lies at an end of the frequencies run (``edge``: not bracketed, the feature may lie beyond) and the
    dimensionless frequencies of that cell. [{h_over_d, boundary, f, f_lo, f_hi, value, edge, f_zeta_v,
    f_h_over_c}]"""
    out = []
    for h in sorted({c["h_over_d"] for c in cs}):
        row = sorted((c for c in cs if c["h_over_d"] == h), key=lambda c: c["frequency"])
        fs = [c["frequency"] for c in row]
        picks = []
        if max(c["p_III"] for c in row) > 0:
            picks.append(("III", max(range(len(row)), key=lambda i: (row[i]["p_III"], -fs[i])), "p_III"))
        rates = [(c["vmax_rate_median"], i) for i, c in enumerate(row) if c["vmax_rate_median"] == c["vmax_rate_median"]]
        if rates:
            picks.append(("minimum", min(rates)[1], "vmax_rate_median"))
        steady = [i for i, c in enumerate(row) if c["p_after_first"] >= 0.5]
        if steady:
            picks.append(("steady", steady[0], "p_after_first"))
        for name, i, key in picks:
            lo, hi = _bracket(fs, i)
            out.append(dict(h_over_d=h, boundary=name, f=fs[i], f_lo=lo, f_hi=hi, value=row[i][key],
                            edge=i in (0, len(fs) - 1), f_zeta_v=row[i]["f_zeta_v"], f_h_over_c=row[i]["f_h_over_c"]))
    return out


def slope_range(hs, lo, hi):
    """(least, greatest) least-squares slope of log f against log h when each f_i may lie anywhere in
    [lo_i, hi_i]: the slope is sum_i w_i log f_i with w_i = (x_i - mean x) / sum (x - mean x)^2, x = log h, so
    its extremes take each f_i at the end its weight's sign picks."""
    x = [math.log(h) for h in hs]
    m = sum(x) / len(x)
    s = sum((v - m) ** 2 for v in x)
    w = [(v - m) / s for v in x]
    top = sum(wi * math.log(b if wi > 0 else a) for wi, a, b in zip(w, lo, hi))
    bottom = sum(wi * math.log(a if wi > 0 else b) for wi, a, b in zip(w, lo, hi))
    return bottom, top


def boundary_exponents(bs):
    """{boundary: analysis/clocks.py power_law of its frequency against h/d} over the thicknesses where it is
    found inside its frequencies (not at an edge; at least three), with b_grid_lo/hi, the range of exponents
    the frequency grid alone allows (slope_range over the features' brackets)."""
    out = {}
    for name in sorted({b["boundary"] for b in bs}):
        sel = [b for b in bs if b["boundary"] == name and not b["edge"]]
        if len({b["h_over_d"] for b in sel}) < 3:
            continue
        hs = [b["h_over_d"] for b in sel]
        fit = power_law(hs, [b["f"] for b in sel])
        lo, hi = slope_range(hs, [b["f_lo"] for b in sel], [b["f_hi"] for b in sel])
        fit.update(hs=hs, b_grid_lo=lo, b_grid_hi=hi)
        out[name] = fit
    return out


def boundary_lines(bs, zeta_exponents=()):
    """Markdown of boundaries() and their exponents, beside the clocks' own exponents of h: the wave's -1 and
    zeta_exponents [(reading, b)] of zeta_v (a boundary set by T ~ zeta_v moves as h^-b)."""
    out = ["| h/d | feature | f [Hz] | bracket [Hz] | value | f ζv | f h/c |", "|---|---|---|---|---|---|---|"]
    for b in bs:
        out.append("| %d | %s | %g | %s | %.2g | %s | %s |" % (
            b["h_over_d"], FEATURES[b["boundary"]],
            b["f"], "at the end of the set run" if b["edge"] else "%.3g-%.3g" % (b["f_lo"], b["f_hi"]), b["value"],
            "-" if b["f_zeta_v"] != b["f_zeta_v"] else "%.3g" % b["f_zeta_v"],
            "-" if b["f_h_over_c"] != b["f_h_over_c"] else "%.3g" % b["f_h_over_c"]))
    out.append("")
    clocks = "; ".join(["the wave clock: -1"] + ["zeta_v by the %s: %.2f" % (r, -b) for r, b in zeta_exponents])
    for name, fit in boundary_exponents(bs).items():
        out.append("%s: f ~ h^b, **b = %.2f [%.2f, %.2f]** over h/d = %s (the frequency grid alone allows %.2f to "
                   "%.2f); a boundary set by a clock moves as h^-(its exponent): %s" % (
                       FEATURES[name], fit["b"], fit["b_lo"], fit["b_hi"], fit["hs"], fit["b_grid_lo"],
                       fit["b_grid_hi"], clocks))
    return out
