"""Markdown tables of the study for docs/results.md: per protocol and frequency, the failure mode, onset,
max V/V*, phi_f, ratchet drift and peak dilation (analysis/summary.py); the ramps' thresholds; lambda read off
the injection run's slide (analysis/timescales.py injection_lambda); Chen-Spiers (Eq. 2) at the failure points
(analysis/dilation.py chen_spiers_points).

Usage: /usr/bin/python3 yade_scripts/results_table.py [preset=small]      (records; no YADE, seconds)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, ROOT, driver_options  # noqa: E402

from analysis.dilation import chen_spiers_points  # noqa: E402
from analysis.timescales import injection_lambda  # noqa: E402
from study.draws import INJECTION_RATE, WET_PAIRS, find, index, load, per_frequency, summarize  # noqa: E402
from configs import load_params  # noqa: E402
from physics.forcing import DRY_CYCLE, DRY_RAMP, WET_CYCLE, WET_RAMP  # noqa: E402
from configs import params_of  # noqa: E402

SETS = (("dry (Protocol 1)", DRY_CYCLE, None, False), ("wet pair (i)", WET_CYCLE, WET_PAIRS["i"], False),
        ("wet pair (ii)", WET_CYCLE, WET_PAIRS["ii"], False), ("wet tau = 0", WET_CYCLE, WET_PAIRS["i"], True),
        ("dry tau = 0", DRY_CYCLE, None, True))
THRESHOLD_RATE = load_params([os.path.join(ROOT, "configs", "dry_threshold.toml")]).forcing.rate_over_sigma0  # = wet's


def fmt(x, f="%.3g"):
    return "-" if x is None or (isinstance(x, float) and not np.isfinite(x)) else f % x


def main(preset):
    runs = index(preset)
    for title, kind, amp, tau0 in SETS:
        sel = per_frequency(runs, kind, preset, amp, tau0)
        if not sel:
            continue
        a0 = params_of(load(next(iter(sel.values())))[0])
        print("\n### %s (mean %.4g sigma0, amplitude %.3g sigma0)\n" % (title, a0.forcing.mean_over_sigma0,
                                                                       a0.forcing.amplitude_over_sigma0))
        print("| f [Hz] | mode | t_fail [t0] | max V/V* | phi0 | phi_f | drift/cycle | max dh/h0 | cost [s] |")
        print("|---|---|---|---|---|---|---|---|---|")
        for f, path in sel.items():
            m = summarize(*load(path))
            print("| %g | %s | %s | %s | %.4f | %s | %s | %s | %.0f |" % (
                f, m["mode"], fmt(m["t_fail_t0"], "%.0f"), fmt(m["vmax"]), m["phi0"], fmt(m["phi_f"], "%.4f"),
                fmt(m["drift"], "%.2e"), fmt(m["dh_max"], "%.2e"), m["seconds"]))
    print("\n### Ramps\n")
    print("| run | failure sigma'_n/sigma0 | static friction | t_fail [t0] | phi_f | max V/V* |")
    print("|---|---|---|---|---|---|")
    for label, kind, rate in (("dry quasi-static", DRY_RAMP, THRESHOLD_RATE), ("wet quasi-static", WET_RAMP, THRESHOLD_RATE),
                              ("wet constant injection", WET_RAMP, INJECTION_RATE)):
        path = find(kind, preset, runs=runs, rate=rate)
        if path is None:
            print("| %s | not run | | | | |" % label)
            continue
        a, s, p = load(path)
        m = summarize(a, s, p)
        print("| %s | %s | %s | %s | %s | %s |" % (label, fmt(a.get("failure_sigma_eff_over_sigma0"), "%.4f"),
                                                  fmt(a.get("static_friction"), "%.3f"), fmt(m["t_fail_t0"], "%.0f"),
                                                  fmt(m["phi_f"], "%.4f"), fmt(m["vmax"])))
        fit = injection_lambda(a, s, m) if rate == INJECTION_RATE else None
        if fit:
            print("\nlambda fit (post-failure sliding of the injection run): mu_k = %.3f, lambda = %s t0 (r^2 = %s); "
                  "zeta_v = %s t0 (f_c = %s Hz simulated, %s Hz paper-equivalent); zeta_P = %.3g s"
                  % (fit["mu_k"], fmt(fit["lambda_t0"]), fmt(fit["r2"], "%.2f"), fmt(fit["zeta_v_t0"], "%.0f"),
                     fmt(fit["f_c_hz"]), fmt(fit["f_c_paper_hz"]), fit["zeta_p_s"]))
    chen_spiers(runs, preset)


def chen_spiers(runs, preset):
    """Eq. 2 against the failure points of every failing sheared run: mu_f = tau / sigma'_n(t_fail), phi_f."""
    pts, mu_sc = [], None
    for d in runs:
        path, c = d.path, d.p
        if c.preset != preset or c.load.tau_over_sigma0 == 0:
            continue
        a, s, p = load(path)
        m = summarize(a, s, p)
        mu_sc = c.grains.mu_g
        if m["t_fail"] is not None:
            seff = np.interp(m["t_fail"], s["t"], s["reaction_n"])
            pts.append((m["phi_f"], c.load.tau_over_sigma0 * c.load.sigma0 / seff))
    fit = chen_spiers_points(pts, mu_sc)
    if fit is None:
        return
    line = "\nChen-Spiers (Eq. 2) at the failure points of %d runs: phi_f %.4f-%.4f, mu_f %.3f-%.3f, correlation %.2f" % (
        fit["n"], fit["phi"][0], fit["phi"][1], fit["mu"][0], fit["mu"][1], fit["correlation"])
    line += ("; fit with mu_sc = %.2f: H = %.3g, phi_c = %.4f, r^2 = %.2f" % (mu_sc, fit["H"], fit["phi_c"], fit["r2"])
             if fit["H"] is not None else "; the fit did not converge")
    print(line)


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "results_table.py").preset)
