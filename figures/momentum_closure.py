"""Markdown table of how well Eq. 18 closes on the study's profiles (docs/results.md, "The momentum
balance"): per protocol and frequency (main packing, replicate 0, as Fig. 8), the time- and slab-averaged
|term| / (E/d) of the stress gradient, seepage and inertia before failure, the same of their sum (the
residual), and the residual over the largest term. A residual far below the terms says the recorded
profiles (Love-Weber sigma'_yy, grid pressure, slab velocities) balance as Eq. 18 says they must.

The window is Fig. 7's (fig7_momentum_time.window): the catalog.records.PRE_FAILURE_CYCLES periods before
the first slip, or before the end of a run that does not fail, where a record keeps every profile (it
decimates the rest, catalog/records.py, and a time derivative across decimated rows aliases the cycle).

Usage: /usr/bin/python3 figures/momentum_closure.py [preset=small]
"""
import sys

from common import WET_PAIRS, figure_options, index, load, per_frequency, summarize  # noqa: E402
from analysis.momentum import mean_magnitudes, momentum_terms  # noqa: E402
from fig7_momentum_time import window  # noqa: E402

TERMS = ("stress", "seepage", "inertia", "kinetic")


def closure(attrs, s, prof):
    """{term: mean |term|, 'residual': mean |sum|, 'ratio': residual / largest term, 'profiles': n} over
    the pre-failure window, or None without stress profiles (or with fewer than 3 in the window)."""
    if "sigma_yy" not in prof or prof["t"].size < 3:
        return None
    on, _ = window(attrs, summarize(attrs, s, prof), prof)
    if on.sum() < 3:
        return None
    c = attrs["config"]
    mags = mean_magnitudes(momentum_terms(prof, c["grains.E"], c["grains.d"], attrs["y_bottom"]), on)
    mags["ratio"] = mags["residual"] / max(mags[k] for k in TERMS)
    mags["profiles"] = int(on.sum())
    return mags


def main(preset):
    runs = index(preset)
    print("| protocol | f [Hz] | profiles | stress | seepage | inertia | residual | residual / largest |")
    print("|---|---|---|---|---|---|---|---|")
    for kind, amp, label in (("cyclic_sigma", None, "dry"), ("cyclic_pressure", WET_PAIRS["i"], "wet (i)"),
                             ("cyclic_pressure", WET_PAIRS["ii"], "wet (ii)")):
        for f, path in per_frequency(runs, kind, preset, amp).items():
            m = closure(*load(path))
            if m is None:
                continue
            print("| %s | %g | %d | %.2g | %s | %.2g | %.2g | %.3f |" % (
                label, f, m["profiles"], m["stress"], "-" if label == "dry" else "%.2g" % m["seepage"],
                m["inertia"], m["residual"], m["ratio"]))


if __name__ == "__main__":
    main(figure_options(sys.argv[1:], "momentum_closure.py").preset)
