"""Markdown tables of the study for docs/results.md: per protocol and frequency, the failure mode, onset,
max V/V*, phi_f, ratchet drift and peak dilation (analysis/study.py), plus thresholds and timescales.

Usage: /usr/bin/python3 figures/results_table.py [preset=small]
"""
import sys

import numpy as np

from common import WET_PAIRS, figure_options, find, index, load, per_frequency
from analysis.dilation import chen_spiers_mu, fit_chen_spiers
from common import summarize
from analysis.timescales import fit_lambda, zeta_p, zeta_v

SETS = (("dry (Protocol 1)", "cyclic_sigma", None, False), ("wet pair (i)", "cyclic_pressure", WET_PAIRS["i"], False),
        ("wet pair (ii)", "cyclic_pressure", WET_PAIRS["ii"], False), ("wet tau = 0", "cyclic_pressure", WET_PAIRS["i"], True),
        ("dry tau = 0", "cyclic_sigma", None, True))


def fmt(x, f="%.3g"):
    return "-" if x is None or (isinstance(x, float) and not np.isfinite(x)) else f % x


def main(preset):
    runs = index(preset)
    for title, kind, amp, tau0 in SETS:
        sel = per_frequency(runs, kind, preset, amp, tau0)
        if not sel:
            continue
        a0 = load(next(iter(sel.values())))[0]["config"]
        print("\n### %s (mean %.4g sigma0, amplitude %.3g sigma0)\n" % (title, a0["forcing.mean_over_sigma0"],
                                                                       a0["forcing.amplitude_over_sigma0"]))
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
    for label, kind, rate in (("dry quasi-static", "ramp_sigma", 2.0), ("wet quasi-static", "ramp_pressure", 2.0),
                              ("wet constant injection", "ramp_pressure", 10.0)):
        path = find(kind, preset, runs=runs, rate=rate)
        if path is None:
            print("| %s | not run | | | | |" % label)
            continue
        a, s, p = load(path)
        m = summarize(a, s, p)
        print("| %s | %s | %s | %s | %s | %s |" % (label, fmt(a.get("failure_sigma_eff_over_sigma0"), "%.4f"),
                                                  fmt(a.get("static_friction"), "%.3f"), fmt(m["t_fail_t0"], "%.0f"),
                                                  fmt(m["phi_f"], "%.4f"), fmt(m["vmax"])))
        if kind == "ramp_pressure" and rate == 10.0 and m["t_fail"] is not None:
            c = a["config"]
            slide = s["t"] > m["t_fail"]
            mu = s["reaction_t"][slide] / np.maximum(s["reaction_n"][slide], 1.0)
            mu_k, lam, r2 = fit_lambda(s["vx_top"][slide], s["h"][slide], mu, c["failure.velocity_over_vstar"] * a["vstar"])
            seff = np.mean(s["reaction_n"][slide])
            zv = zeta_v(c["grains.rho_s"], m["phi0"], s["h"][0], seff, lam) if lam > 0 else float("nan")
            zp = zeta_p(c["fluid.beta"], m["phi0"], c["fluid.eta"], s["h"][0], c["fluid.k_mean"])
            print("\nlambda fit (post-failure sliding of the injection run): mu_k = %.3f, lambda = %s t0 (r^2 = %s); "
                  "zeta_v = %s s = %s t0 (f_c = %s Hz simulated, %s Hz paper-equivalent); zeta_P = %.3g s"
                  % (mu_k, fmt(lam / a["t0"]), fmt(r2, "%.2f"), fmt(zv), fmt(zv / a["t0"], "%.0f"),
                     fmt(1 / zv), fmt(1 / zv / (a["f_sim"] / c["forcing.frequency"])), zp))


def chen_spiers(runs, preset):
    """Eq. 2 against the failure points of every failing sheared run: mu_f = tau / sigma'_n(t_fail), phi_f."""
    pts = []
    for path, c in runs:
        if c["preset"] != preset or c["load.tau_over_sigma0"] == 0:
            continue
        a, s, p = load(path)
        m = summarize(a, s, p)
        if m["t_fail"] is not None:
            seff = np.interp(m["t_fail"], s["t"], s["reaction_n"])
            pts.append((m["phi_f"], c["load.tau_over_sigma0"] * c["load.sigma0"] / seff))
    if len(pts) < 3:
        return
    phi, mu = map(np.array, zip(*pts))
    mu_sc = load(runs[0][0])[0]["config"]["grains.mu_g"]
    line = "\nChen-Spiers (Eq. 2) at the failure points of %d runs: phi_f %.4f-%.4f, mu_f %.3f-%.3f, " \
           "correlation %.2f" % (len(pts), phi.min(), phi.max(), mu.min(), mu.max(), np.corrcoef(phi, mu)[0, 1])
    try:
        H, pc = fit_chen_spiers(phi, mu, mu_sc)
        pred = chen_spiers_mu(phi, mu_sc, H, pc)
        line += "; fit with mu_sc = %.2f: H = %.3g, phi_c = %.4f, r^2 = %.2f" % (
            mu_sc, H, pc, 1 - np.sum((mu - pred) ** 2) / np.sum((mu - mu.mean()) ** 2))
    except RuntimeError:
        line += "; the fit did not converge"
    print(line)


if __name__ == "__main__":
    preset = figure_options(sys.argv[1:], "results_table.py").preset
    main(preset)
    chen_spiers(index(preset), preset)
