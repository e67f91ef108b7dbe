"""How far the cycle swings the load inside the layer (docs/results.md, "Mode III"): for the study's
cyclic runs of the main packing at >= FMIN, the half-range of sigma'_yy in each slab over the
``analysis.momentum.PRE_FAILURE_CYCLES`` periods before the onset (before the end if the layer does not fail),
over the imposed amplitude (dry: delta sigma_n; wet: delta P at the base), against height y/h (0: the
fixed bottom wall). A layer in which the bottom swings more than the top (a standing wave) sees troughs
deeper than the imposed one; a layer in which it swings less is shielded from the cycle.

The table adds a fit of the forcing-frequency part of each slab (analysis/momentum.py ``stress_wave``): the
amplitude ratio, the phase lag across the layer and the wave speed it gives, and from the dry runs at
>= WAVE_FMIN the layer's quarter-wave frequency c / 4 h0 (a column fixed at the bottom, loaded at the top).
For those runs it also fits that damped column to the whole complex profile (``column_fit``: phase speed c
and quality factor Q) and prints the Q the contact dashpot alone would give, kn / (omega cn) (a
Kelvin-Voigt solid; docs/results.md, "What damps the wave").

Usage: /usr/bin/python3 figures/fig_stress_swing.py [preset=paper] [draws=1] [windows=1]   (also prints the
table; draws=1: the fits for every dry draw at >= WAVE_FMIN too, over the pre-failure and the steady
windows (steady_window); windows=1: the damped column over windows
of the dry runs at >= WAVE_FMIN that ran more than LONG_CYCLES cycles, before and after they stop slipping)
"""

import numpy as np

from common import plt, save, script, units_note  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing, WET_PAIRS, index, load, per_frequency  # noqa: E402
from bootstrap import PRESET, Option, flag  # noqa: E402
from analysis.momentum import PRE_FAILURE_CYCLES, column_over_window, stress_wave
from analysis.stress_swing import (FMIN, LONG_CYCLES, STEADY_SKIP_CYCLES, WAVE_FMIN, WINDOW_EDGES, damped_column,
                                   steady_window, swing_profile, wave_fit)
from physics.forcing import DRY_CYCLE, WET_CYCLE

PROTOCOLS = (("dry", DRY_CYCLE, None), ("wet (i)", WET_CYCLE, WET_PAIRS["i"]))


def dry_wave_records(preset):
    """(config, attrs, series, profiles) of every dry record at >= WAVE_FMIN with stress profiles (all
    packings, replicates, steps and tau), by frequency, packing and replicate."""
    for d in sorted(index(preset, replicates=True), key=lambda r: (r.p.forcing.frequency, r.p.layer.seed,
                                                                 r.p.start.replicate)):
        path, c = d.path, d.p
        if c.forcing.kind != DRY_CYCLE or c.forcing.frequency < WAVE_FMIN:
            continue
        attrs, s, prof = load(path)
        if prof and "sigma_yy" in prof:
            yield c, attrs, s, prof


def every_draw(preset):
    """Print the fits for every dry record at >= WAVE_FMIN (all packings, replicates, steps and tau), over the
    pre-failure window (the figure's) and over the steady window (steady_window)."""
    print("\n| f [Hz] | tau/sigma0 | packing.replicate | dt/t_crit | fitted amplitude bottom / top | phase lag [rad] "
          "| wave speed [m/s] | damped column: c [m/s] | Q | dashpot Q | steady window: cycles | profiles "
          "| bottom / top | c [m/s] | Q |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    speeds, qs, steady_qs = [], [], []
    for c, attrs, s, prof in dry_wave_records(preset):
        amp, phase, speed = wave_fit(attrs, prof)
        if np.isfinite(speed):
            cc, q, _, q_dash = damped_column(attrs, prof, amp, phase)
            steady = "| - | - | - | - | - |"
            win = steady_window(attrs, prof)
            if win is not None:
                sa, sp, sv = stress_wave(prof["t"], prof["sigma_yy"], prof["y_centre"][-1], attrs["period"], *win)
                if np.isfinite(sv):
                    sc, sq, _, _ = damped_column(attrs, prof, sa, sp)
                    n = int(np.count_nonzero((prof["t"] >= win[0]) & (prof["t"] <= win[1])))
                    steady = "| %.0f-%.0f | %d | %.2f | %.0f | %.2f |" % (
                        STEADY_SKIP_CYCLES, (win[1] - attrs["ramp_time"]) / attrs["period"], n, sa[0] / sa[-1], sc, sq)
                    if c.load.tau_over_sigma0 > 0:
                        steady_qs.append(sq)
            if c.load.tau_over_sigma0 > 0:
                speeds.append(speed)
                qs.append(q)
            print("| %g | %g | %d.%d | %g | %.2f | %.2f | %.0f | %.0f | %.2f | %.1f %s" % (
                c.forcing.frequency, c.load.tau_over_sigma0, c.layer.seed, c.start.replicate,
                c.numerics.dt_over_tcrit, amp[0] / amp[-1], phase[-1] - phase[0], speed, cc, q, q_dash, steady))
    if speeds:
        print("\nwave speed over %d dry runs under shear: %.0f +- %.0f m/s (range %.0f-%.0f); damped column Q %.2f +- "
              "%.2f (range %.2f-%.2f)\n" % (len(speeds), np.mean(speeds), np.std(speeds), min(speeds), max(speeds),
                                            np.mean(qs), np.std(qs), min(qs), max(qs)))
    if steady_qs:
        print("damped column Q over the steady windows (from cycle %g to the record's end), %d dry runs under shear: "
              "%.2f +- %.2f (range %.2f-%.2f)\n" % (STEADY_SKIP_CYCLES, len(steady_qs), np.mean(steady_qs),
                                                    np.std(steady_qs), min(steady_qs), max(steady_qs)))


def over_windows(preset):
    """Print the damped column fitted over windows of cycles (WINDOW_EDGES) of each long dry run: does Q
    change once the layer stops slipping? (A window needs >= 5 profiles; they need not fall in one period.)"""
    print("\n| run | cycles | profiles | fitted bottom / top | c [m/s] | Q |")
    print("|---|---|---|---|---|---|")
    for c, attrs, s, prof in dry_wave_records(preset):
        T, ramp = attrs["period"], attrs["ramp_time"]
        n_cycles = (s["t"][-1] - ramp) / T
        if n_cycles < LONG_CYCLES:
            continue
        edges = [e for e in WINDOW_EDGES if e < n_cycles] + [n_cycles]
        for c0, c1 in zip(edges[:-1], edges[1:]):
            fit = column_over_window(attrs, prof, ramp + c0 * T, ramp + c1 * T)
            if np.isfinite(fit["Q"]):
                print("| %s | %.0f-%.0f | %d | %.2f | %.0f | %.2f |" % (attrs.get("description", c.forcing.frequency),
                                                                     c0, c1, fit["profiles"], fit["ratio"], fit["c"],
                                                                     fit["Q"]))


def main(preset):
    runs = index(preset)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    drawn, attrs = 0, None
    print("| protocol | f [Hz] | profiles | swing / imposed: bottom | mid-height | top | fitted amplitude bottom / top "
          "| phase lag bottom - top [rad] | wave speed [m/s] | damped column: c [m/s] | Q | dashpot Q |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    speeds = []
    for ax, (label, kind, amp) in zip(axes, PROTOCOLS):
        found = {f: p for f, p in per_frequency(runs, kind, preset, amp).items() if f >= FMIN}
        cmap = plt.get_cmap("viridis")
        for k, (f, path) in enumerate(sorted(found.items())):
            attrs, s, prof = load(path)
            if not prof or "sigma_yy" not in prof:
                continue
            y, r, n = swing_profile(attrs, prof)
            if np.all(np.isnan(r)):
                continue
            ax.plot(r, y, "o-", ms=3, color=cmap(k / max(len(found) - 1, 1)), label="%g Hz (%d profiles)" % (f, n))
            fit, phase, c = wave_fit(attrs, prof)
            column = "| - | - | - |"                       # the column fits the dry layer only, where its phase runs
            if kind == DRY_CYCLE and f >= WAVE_FMIN:
                column = "| %.0f | %.2f | %.1f |" % tuple(np.array(damped_column(attrs, prof, fit, phase))[[0, 1, 3]])
            print("| %s | %g | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f %s" % (
                label, f, n, r[0], r[len(r) // 2], r[-1], fit[0] / fit[-1], phase[-1] - phase[0], c, column))
            if kind == DRY_CYCLE and f >= WAVE_FMIN and np.isfinite(c):
                speeds.append((c, attrs["h0"], attrs["f_sim"] / f))
            drawn += 1
        ax.axvline(1.0, color="0.5", lw=0.8, ls="--")
        ax.set_xlabel(r"swing of $\sigma'_{yy}$ / imposed amplitude")
        ax.set_title("%s: %d periods before failure (or the end)" % (label, PRE_FAILURE_CYCLES), fontsize=9)
        ax.legend(fontsize=7)
    if not drawn:
        raise Missing("no cyclic run at >= %g Hz with stress profiles" % FMIN)
    if speeds:
        c, h, scale = (np.mean([v[k] for v in speeds]) for k in range(3))
        print("\ndry, >= %g Hz: wave speed %.0f m/s (%d runs); quarter-wave frequency of the layer c / 4 h0 = %.0f Hz "
              "simulated, %.0f Hz paper-equivalent (the preset's frequencies run x %g)"
              % (WAVE_FMIN, c, len(speeds), c / (4 * h), c / (4 * h) / scale, scale))
    axes[0].set_ylabel("y / h (0: fixed bottom wall, 1: loaded top wall)")
    units_note(fig, attrs)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    save(fig, "fig_stress_swing_%s" % preset)


def entry(preset, draws=False, windows=False):
    """The command line's: the fits of every dry draw (draws=1) and over windows (windows=1), then the figure."""
    if draws:
        every_draw(preset)
    if windows:
        over_windows(preset)
    main(preset)


if __name__ == "__main__":
    script(entry, "fig_stress_swing.py",
           (PRESET, Option("draws", flag, False, "also the fit for every dry draw at >= WAVE_FMIN"),
            Option("windows", flag, False, "also the damped column over windows of the long dry runs")))
