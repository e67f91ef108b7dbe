"""Fig. 7: momentum-balance terms of Eq. 18 (normalised by E/d, mean over the slabs) against t/t0, pre-failure,
dry (top) and wet pair (i) (bottom) at 1, 100, 10^4 Hz. Green stress gradient, red kinetic-energy gradient,
black inertia, blue seepage (wet).

Window: the store.records.PRE_FAILURE_CYCLES periods before the first slip (from the end of the ramp if
it fails sooner), or before the end of a run that does not fail: the rows a record keeps at full profile
density. Run: the study's row of the main packing, or its run-through twin of the shakedown table when
that is the same trajectory (same hold, onset and first-cycle rate: the stop rule acts only after the
onset) and has more profiles in the window (the study's 100 Hz rows were recorded at 10 profiles a
period, the twins at 20).

Usage: /usr/bin/python3 figures/fig7_momentum_time.py [preset=small]
"""

from common import TERM_COLOURS as COLOURS, plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing, USED, dry_wet, index, load, summarize  # noqa: E402
from analysis.summary import same_trajectory
from study.draws import twins
from analysis.momentum import momentum_terms, pre_failure_window
from configs import params_of
FREQS = (1.0, 100.0, 10000.0)


def best_run(path, runs):
    """(attrs, series, profiles, summary, mask, label, path) of the study's run or of a twin on the same
    trajectory, whichever has the most profiles in its window."""
    best, candidates = None, twins(path, runs)
    for q in candidates:
        a, s, prof = load(q)
        if "sigma_yy" not in prof:
            raise Missing("run %s has no stress profiles (output.stress_profiles)" % q)
        m = summarize(a, s, prof)
        on, label = pre_failure_window(a, m, prof)
        if best is not None and not same_trajectory(best[3], m):
            continue
        if best is None or on.sum() > best[4].sum():
            best = (a, s, prof, m, on, label, q)
    for q in candidates:                        # the figure's run list names the drawn twin only
        if q != best[6]:
            USED.remove(q)
    return best


def main(preset):
    found = dry_wet(preset, FREQS)
    runs = index(preset, replicates=True)
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5))
    for row, kind in enumerate(("dry", "wet")):
        for col, f in enumerate(FREQS):
            ax = axes[row, col]
            if not found["%s %g Hz" % (kind, f)]:
                ax.set_axis_off()
                continue
            a, s, prof, m, on, note, _ = best_run(found["%s %g Hz" % (kind, f)], runs)
            terms = momentum_terms(prof, params_of(a).grains.E, params_of(a).grains.d, a["y_bottom"])
            if on.sum() < 3:                    # failed too early to show: the whole forcing phase instead
                on, note = prof["t"] > a["ramp_time"], "whole run (fails early)"
            for name, c in COLOURS.items():
                if kind == "dry" and name == "seepage":
                    continue
                ax.plot(prof["t"][on] / a["t0"], terms[name][on].mean(axis=1), c, lw=0.8, label=name)
            ax.set_title("(%s) %s %g Hz, %s (%d profiles)" % ("ABCDEF"[3 * row + col], kind, f, note, on.sum()),
                         fontsize=9)
            ax.set_xlabel(r"$t/t_0$")
            ax.ticklabel_format(axis="x", useOffset=False)
            if col == 0:
                ax.set_ylabel("term / (E/d)")
    axes[1, 0].legend(fontsize=8)
    fig.tight_layout()
    save(fig, "fig7_momentum_time_" + preset)


if __name__ == "__main__":
    script(main, "fig7")
