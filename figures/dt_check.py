"""The time-step check (issue: the largest dt whose outcome statistics match the smallest step's).

Reads the study's cyclic runs (records or complete run files, every table of the preset: the study's
0.15 t_crit rows, configs/sweeps/<preset>_dtcheck.table at 0.075 and 0.3, and the replicates) and, per
protocol, frequency and packing where more than one dt ran, prints per dt (the draws: replicates): the draws, their modes, and mean ±
standard deviation of the onset [t0], the max windowed slip rate [V*] and phi_f. A dt *matches* the
smallest one when every mode's Wilson 95 % interval overlaps the smallest dt's and the means of onset,
max rate and phi_f lie within the smallest dt's mean ± 2 standard errors of the pair (at least one draw
each; with one draw, the spread of the other). The verdict is the largest matching dt.

Usage: /usr/bin/python3 figures/dt_check.py [preset=paper]
"""
import math
import sys

from common import figure_options
from regimes import MODES, rows, wilson

QUANTITIES = (("onset_t0", "onset [t0]"), ("vmax_rate", "max rate [V*]"), ("phi_f", "phi_f"))


def _stats(values):
    v = [x for x in values if x is not None and x == x]
    if not v:
        return float("nan"), float("nan"), 0
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
    return m, sd, len(v)


def matches(ref, other):
    """(True/False, reasons) of group `other` against the smallest-dt group `ref` (lists of regime rows);
    with one draw in each group only the modes are compared (reasons then says so, and True stays True)."""
    reasons, compared = [], 0
    for mode in MODES:
        a = wilson(sum(r["mode"] == mode for r in ref), len(ref))
        b = wilson(sum(r["mode"] == mode for r in other), len(other))
        if a[1] < b[0] or b[1] < a[0]:
            reasons.append("P(%s) intervals apart" % mode)
    for key, label in QUANTITIES:
        (ma, sa, na), (mb, sb, nb) = _stats([r[key] for r in ref]), _stats([r[key] for r in other])
        if not (na and nb):
            continue
        spread = [s for s in (sa, sb) if s == s]
        if not spread:
            continue
        compared += 1
        se = math.sqrt(sum(s * s for s in spread) / len(spread)) * math.sqrt(1.0 / na + 1.0 / nb)
        if abs(ma - mb) > 2 * se:
            reasons.append("%s %.3g vs %.3g (2 s.e. %.2g)" % (label, mb, ma, 2 * se))
    ok = not reasons
    if not compared:
        reasons.append("modes only: one draw each")
    return ok, reasons


def main(preset):
    groups = {}
    for r in rows(preset):
        if r["start"] == "rest" and r["loads"] == "sliding" and r["perturb"] != "cycle":
            key = (r["protocol"], r["pair"], r["tau0"], r["frequency"], r["packing"])    # draws of one packing
            groups.setdefault(key, {}).setdefault(r["dt"], []).append(r)
    found = False
    for key in sorted(groups):
        by_dt = groups[key]
        if len(by_dt) < 2:
            continue
        found = True
        print("\n%s%s, f = %g Hz%s, packing %d" % (key[0], " (%s)" % key[1] if key[1] else "", key[3],
                                                 ", tau = 0" if key[2] else "", key[4]))
        print("| dt/t_crit | draws | modes | " + " | ".join(label for _, label in QUANTITIES) + " | matches the smallest |")
        print("|---|---|---|" + "---|" * len(QUANTITIES) + "---|")
        dts = sorted(by_dt)
        ref, verdict = by_dt[dts[0]], dts[0]
        for dt in dts:
            g = by_dt[dt]
            modes = ", ".join("%s %d" % (m, sum(r["mode"] == m for r in g)) for m in MODES if any(r["mode"] == m for r in g))
            cells = []
            for q, _ in QUANTITIES:
                m, sd, n = _stats([r[q] for r in g])
                cells.append("-" if not n else ("%.4g" % m if n == 1 else "%.4g ± %.2g" % (m, sd)))
            ok, why = matches(ref, g) if dt != dts[0] else (True, [])
            if ok and dt > verdict:
                verdict = dt
            print("| %g | %d | %s | %s | %s |" % (dt, len(g), modes, " | ".join(cells),
                                                 "reference" if dt == dts[0] else
                                                 ("yes" if ok else "no") + (": " + "; ".join(why) if why else "")))
        print("largest matching dt: %g t_crit" % verdict)
    if not found:
        print("no protocol and frequency of preset %s ran at more than one dt" % preset)


if __name__ == "__main__":
    main(figure_options(sys.argv[1:], "dt_check.py").preset)
