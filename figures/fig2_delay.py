"""Fig. 2: periodicity and wet-dry delay at 1 Hz: |V|/V* wet (solid) and dry (dotted), on a log axis so that a
creeping run shows beside a sliding one, with the failure threshold, over P/E (red) and
sigma_n/E (green); the delay (analysis.failure.wet_dry_delay) and both runs' modes are printed on each panel
(a slip delay when both fail, timed on the cycles whose peak |V| exceeds v_th, so a layer that slips once is
timed by its slip; else the lag between all the cycles' velocity peaks: delay_title()).

One panel per 1 Hz pair of packing 1: the study's (its trough 0.02 sigma0 short of the packing's
continuous-sliding threshold, docs/choices.md) and, once both of its rows are run, the pair at the paper's literal loads
(configs/sweeps/<preset>_literal.table: dry mean 0.75 sigma0, wet P0 0.25 sigma0), where the dry layer
fails, as the paper's Fig. 2 does. The panels are two pairs of runs, never one pair mixed from both.

Usage: /usr/bin/python3 figures/fig2_delay.py [preset=small]
"""

import numpy as np

from common import delay_title, plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import delay_pairs, load, summarize  # noqa: E402
from analysis.failure import wet_dry_delay
from configs import params_of

V_FLOOR = 1e-3   # |V| drawn down to 1e-3 v_th: the sampled creep of a non-failing run (~1e-6 V*) stays in view


def panel(ax, label, dry, wet):
    """One pair's |V|/V* (left axis, log) and loads over E (right axis), titled with its modes and delay."""
    ad, sd, pd = load(dry)
    aw, sw, pw = load(wet)
    E = params_of(ad).grains.E
    floor = params_of(ad).failure.velocity_over_vstar * V_FLOOR
    ax.semilogy(sw["t"] / aw["t0"], np.maximum(np.abs(sw["vx_top"]) / aw["vstar"], floor), "k-", lw=0.8, label="wet")
    ax.semilogy(sd["t"] / ad["t0"], np.maximum(np.abs(sd["vx_top"]) / ad["vstar"], floor), "k:", label="dry")
    ax.axhline(params_of(ad).failure.velocity_over_vstar, color="0.5", lw=0.6, ls="--")
    ax.set(xlabel=r"$t/t_0$", ylabel=r"$|V|/V^*$ (dashed: failure threshold $v_{th}$)")
    ax2 = ax.twinx()
    ax2.plot(sw["t"] / aw["t0"], sw["P_base"] / E, "r", lw=0.8)
    ax2.plot(sd["t"] / ad["t0"], sd["sigma_n"] / E, "g", lw=0.8)
    ax2.set_ylabel(r"$P/E$ (red), $\sigma_n/E$ (green)")
    modes = (summarize(ad, sd, pd)["mode"], summarize(aw, sw, pw)["mode"])
    v_th = params_of(ad).failure.velocity_over_vstar * ad["vstar"]   # both fail: time their slipping cycles only
    # each lag counted from the imposed sigma'_n minimum: the wall reaction dips in a burst (docs/results.md,
    # "The wet partner at the paper's loads"), and its argmin at a flat trough is noise
    delay = wet_dry_delay((sd["t"], sd["vx_top"], sd["sigma_eff_target"], ad["ramp_time"]),
                          (sw["t"], sw["vx_top"], sw["sigma_eff_target"], aw["ramp_time"]), ad["period"],
                          v_min=v_th if "non-failure" not in modes else 0.0)
    ax.set_title(delay_title(label, (params_of(ad).forcing.mean_over_sigma0, params_of(aw).forcing.mean_over_sigma0),
                       modes, delay / ad["t0"], delay / ad["period"]), fontsize=9)
    ax.legend(loc="upper left")


def main(preset):
    found = delay_pairs(preset)
    fig, axes = plt.subplots(len(found), 1, figsize=(8, 3.8 * len(found)), squeeze=False)
    for ax, (label, dry, wet) in zip(axes[:, 0], found):
        panel(ax, label, dry, wet)
    fig.tight_layout()
    save(fig, "fig2_delay_" + preset)


if __name__ == "__main__":
    script(main, "fig2")
