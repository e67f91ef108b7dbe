"""Fig. 1C/D: imposed forcing sigma_n/E (dry) and base P/E (wet, both pairs) against t/t0 at 1 Hz, with the
measured quasi-static failure thresholds dashed (never crossed). Panels A/B of the paper are sketches.

Usage: /usr/bin/python3 figures/fig1_forcing.py [preset=small]
"""

from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import WET_PAIRS, find, load, require  # noqa: E402
from physics.forcing import DRY_CYCLE, WET_CYCLE  # noqa: E402
from configs import params_of  # noqa: E402
def main(preset):
    runs = require({"dry 1 Hz": find(DRY_CYCLE, preset, 1.0),
                    "wet (i) 1 Hz": find(WET_CYCLE, preset, 1.0, WET_PAIRS["i"]),
                    "wet (ii) 1 Hz": find(WET_CYCLE, preset, 1.0, WET_PAIRS["ii"])}, preset)
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    if runs["dry 1 Hz"]:
        a, s, _ = load(runs["dry 1 Hz"])
        E, s0 = params_of(a).grains.E, params_of(a).load.sigma0
        ax[0].plot(s["t"] / a["t0"], s["sigma_n"] / E, "g")
        thr = params_of(a).forcing.failure_threshold_over_sigma0
        if thr > 0:                              # 0 = not measured for this run: no line
            ax[0].axhline(thr * s0 / E, color="k", ls="--", label="dry threshold")
    ax[0].set(xlabel=r"$t/t_0$", ylabel=r"$\sigma_n/E$", title="(C) dry forcing")
    ax[0].legend()
    for key, c in (("wet (i) 1 Hz", "b"), ("wet (ii) 1 Hz", "r")):
        if not runs[key]:
            continue
        a, s, _ = load(runs[key])
        E, s0 = params_of(a).grains.E, params_of(a).load.sigma0
        ax[1].plot(s["t"] / a["t0"], s["P_base"] / E, c, label=key)
    thr = params_of(a).forcing.failure_threshold_over_sigma0 if (runs["wet (i) 1 Hz"] or runs["wet (ii) 1 Hz"]) else 0
    if thr > 0:
        ax[1].axhline((1 - thr) * s0 / E, color="k", ls="--", label="wet threshold")
    ax[1].set(xlabel=r"$t/t_0$", ylabel=r"$P/E$", title="(D) wet forcing")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    save(fig, "fig1_forcing_" + preset)


if __name__ == "__main__":
    script(main, "fig1")
