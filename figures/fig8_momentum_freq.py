"""Fig. 8: time-averaged magnitudes of the Eq. 18 terms (normalised by E/d, pre-failure) against frequency:
(A) dry, (B) wet pair (i). Colours as Fig. 7.

Usage: /usr/bin/python3 figures/fig8_momentum_freq.py [preset=small]
"""

from common import plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing, WET_PAIRS, index, load, per_frequency, summarize  # noqa: E402
from physics.forcing import DRY_CYCLE, WET_CYCLE  # noqa: E402
from common import TERM_COLOURS as COLOURS


def main(preset):
    runs = index(preset)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    any_found = False
    for ax, (kind, amp, lab) in zip(axes, ((DRY_CYCLE, None, "(A) dry"),
                                           (WET_CYCLE, WET_PAIRS["i"], "(B) wet"))):
        pts = []
        for f, path in per_frequency(runs, kind, preset, amp).items():
            m = summarize(*load(path))
            if "momentum" in m:
                pts.append((f, m["momentum"]))
        any_found |= bool(pts)
        for name, col in COLOURS.items():
            if kind == DRY_CYCLE and name == "seepage":
                continue
            if pts:
                ax.loglog([f for f, _ in pts], [mm[name] for _, mm in pts], "o-", color=col, label=name)
        ax.set(xlabel="frequency [Hz] (paper-equivalent)", ylabel="<|term|> / (E/d)", title=lab)
        ax.legend(fontsize=8)
    if not any_found:
        raise Missing("missing runs: cyclic sweeps with stress profiles, preset %s" % preset)
    fig.tight_layout()
    save(fig, "fig8_momentum_freq_" + preset)


if __name__ == "__main__":
    script(main, "fig8")
