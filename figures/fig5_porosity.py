"""Fig. 5: porosity against t/t_fail at 1 Hz (red), 100 Hz (blue), 1000 Hz (magenta) and constant
injection (green), wet pair (i); the failure porosity phi_f of each failing run marked.

Usage: /usr/bin/python3 figures/fig5_porosity.py [preset=small]
"""

import numpy as np

from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import INJECTION_RATE, WET_PAIRS, find, load, require, summarize  # noqa: E402
from physics.forcing import WET_CYCLE, WET_RAMP  # noqa: E402
def main(preset):
    r = require({"1 Hz": find(WET_CYCLE, preset, 1.0, WET_PAIRS["i"]),
                 "100 Hz": find(WET_CYCLE, preset, 100.0, WET_PAIRS["i"]),
                 "1000 Hz": find(WET_CYCLE, preset, 1000.0, WET_PAIRS["i"]),
                 "injection": find(WET_RAMP, preset, rate=INJECTION_RATE)}, preset)
    fig, ax = plt.subplots(figsize=(7, 4))
    for (label, path), col in zip(r.items(), ("r", "b", "m", "g")):
        if not path:
            continue
        a, s, p = load(path)
        m = summarize(a, s, p)
        ref = m["t_fail"] if m["t_fail"] is not None else s["t"][-1]
        ax.plot(s["t"] / ref, s["phi"], col, lw=0.8,
                label="%s (%s, $\\phi_f$ = %s)" % (label, m["mode"], "%.4f" % m["phi_f"] if np.isfinite(m["phi_f"]) else "-"))
    ax.axvline(1.0, color="k", lw=0.5)
    ax.set(xlabel=r"$t/t_{fail}$ (end of run if no failure)", ylabel=r"$\phi$", xlim=(0, 1.2))
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, "fig5_porosity_" + preset)


if __name__ == "__main__":
    script(main, "fig5")
