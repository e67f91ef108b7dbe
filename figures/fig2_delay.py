"""Fig. 2: periodicity and wet-dry delay at 1 Hz: V/V* wet (solid) and dry (dotted) over P/E (red) and
sigma_n/E (green); the delay (analysis.failure.wet_dry_delay) is printed on the figure.

Usage: /usr/bin/python3 figures/fig2_delay.py [preset=small]
"""

from common import WET_PAIRS, find, load, plt, require, save, script
from analysis.failure import wet_dry_delay


def main(preset):
    r = require({"dry": find("cyclic_sigma", preset, 1.0), "wet": find("cyclic_pressure", preset, 1.0, WET_PAIRS["i"])})
    ad, sd, _ = load(r["dry"])
    aw, sw, _ = load(r["wet"])
    E = ad["config"]["grains.E"]
    fig, ax = plt.subplots(figsize=(8, 3.8))
    ax.plot(sw["t"] / aw["t0"], sw["vx_top"] / aw["vstar"], "k-", label="wet")
    ax.plot(sd["t"] / ad["t0"], sd["vx_top"] / ad["vstar"], "k:", label="dry")
    ax.set(xlabel=r"$t/t_0$", ylabel=r"$V/V^*$")
    ax2 = ax.twinx()
    ax2.plot(sw["t"] / aw["t0"], sw["P_base"] / E, "r", lw=0.8)
    ax2.plot(sd["t"] / ad["t0"], sd["sigma_n"] / E, "g", lw=0.8)
    ax2.set_ylabel(r"$P/E$ (red), $\sigma_n/E$ (green)")
    delay = wet_dry_delay((sd["t"], sd["vx_top"], sd["reaction_n"], ad["ramp_time"]),
                          (sw["t"], sw["vx_top"], sw["reaction_n"], aw["ramp_time"]), ad["period"])
    ax.set_title("1 Hz: wet slip delayed by %.0f t0 (%.2f T)" % (delay / ad["t0"], delay / ad["period"]))
    ax.legend(loc="upper left")
    fig.tight_layout()
    save(fig, "fig2_delay_" + preset)


if __name__ == "__main__":
    script(main, "fig2")
