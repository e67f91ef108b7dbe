"""Which packings fail in a slow cycle: each packing's quasi-static slip ladder against the cycle's window
(docs/results.md, "Which packings fail at 1-10 Hz: the slip ladder"; analysis/slip_ladder.py).

Prints, from the records: the slip episodes of each packing's threshold ramp (the <preset>_thresholds
table) and of perturbed replicates' own (<preset>_ladder_ramps), and of the slower ramps of the rate check
(<preset>_ramprate), then every map draw of the study (start
from rest, loads from continuous sliding, under the stop rule, sheared; analysis/regimes.py) with the
ladder it is scored by (its own where measured, else its packing's), its window [trough, mean) of
sigma'_n/sigma0, the rungs inside it, what the ladder predicts (a rung inside: it fails; none: it does
not), the net slip and the slides of the draw's own start where its run file is on this machine
(packings/starts/, not in git), and the mode the run found; then the agreement by frequency.
Under-sampled records (run again, docs/results.md) are marked and not counted.

Usage: /usr/bin/python3 yade_scripts/slip_ladder_table.py [preset=paper]
       /usr/bin/python3 yade_scripts/slip_ladder_table.py run=runs/<ramp>.h5
``run=`` prints one run file's ladder instead, read-only, also while it runs or once paused (a piece):
where it has reached, and its rungs by each measure.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, ROOT, driver_options  # noqa: E402
from study.draws import index, load  # noqa: E402
from bootstrap import Option  # noqa: E402
from analysis import regimes  # noqa: E402
from study.draws import regime_rows  # noqa: E402
from analysis.slip_ladder import MEASURES, ladder, ladder_lines, net_slip, rungs_in_window, rungs_text, window  # noqa: E402
from store.runfile import read_run  # noqa: E402
from physics.forcing import WET_RAMP, is_ramp  # noqa: E402
from configs import params_of  # noqa: E402


RAMP_TABLES = ("_thresholds", "_ladder_ramps")    # the packings' ladders, and the replicates' own
SLOW_TABLES = ("_ramprate",)                      # the same packings' ramps, slower (make_sweeps.py ramprate)


def ladders(preset, tables=RAMP_TABLES, runs=None):
    """{(protocol "dry"/"wet", prep.kind, layer.walls, seed, replicate): {measure: rungs}} of the threshold
    ramps of ``tables``: by default the packings' (<preset>_thresholds table) and the perturbed replicates'
    (<preset>_ladder_ramps). runs: the study's index (figures/common.py), read here if not given."""
    out = {}
    for d in (index(preset, replicates=True) if runs is None else runs):
        path, c = d.path, d.p
        if not is_ramp(c.forcing.kind) or not any(n in t for t in d.tables for n in tables):
            continue
        a, s, _ = load(path)
        key = ("wet" if c.forcing.kind == WET_RAMP else "dry", c.prep.kind, c.layer.walls,
               c.layer.seed, c.start.replicate)
        out[key] = {m: ladder(a, s, m) for m in MEASURES}
    return out


def ladder_of(lad, key, replicate):
    """(rungs by measure, whose): a draw's own ladder if measured ("own"), else its packing's ("packing's");
    (None, None) if neither was."""
    if key + (replicate,) in lad:
        return lad[key + (replicate,)], "own"
    return (lad[key + (0,)], "packing's") if key + (0,) in lad else (None, None)


def run_ladder(path):
    """Lines of one run file's ladder (read-only: a run in progress or paused too): analysis.slip_ladder
    ladder_lines of its series."""
    a, s, _ = read_run(path)
    return ladder_lines(path, a, s)


def _cell(rungs, trough, mean):
    """window, rungs inside, prediction: three table cells; and whether the ladder predicts failure."""
    inside = rungs_in_window(rungs, trough, mean)
    return ("[%.3f, %.3f)" % (trough, mean), ", ".join("%.3f" % x["sigma_start"] for x in inside) or "-",
            "fails" if inside else "no slip"), bool(inside)


def start_slips(a):
    """"net d: sigma' of each slide's start" of the start a cyclic record names (its ramp to the mean
    and its hold), or "-" where its run file is not on this machine."""
    path = os.path.join(ROOT, a.get("start_state") or "-")
    if not os.path.isfile(path):
        return "-"
    sa, ss, _ = read_run(path)
    return "%.2f d: %s" % (net_slip(sa, ss), ", ".join("%.3f" % r["sigma_start"] for r in ladder(sa, ss, t_after=0.0)) or "none")


def main(preset):
    runs = index(preset, replicates=True)
    lad = ladders(preset, runs=runs)
    for which, found in (("the threshold ramps", lad), ("the slower ramps (%s tables)" % ", ".join(SLOW_TABLES),
                                                        ladders(preset, SLOW_TABLES, runs))):
        for m in MEASURES:
            print("slip ladders of %s, sigma'_n by the %s (sigma'_n/sigma0 where the criterion first-last held; "
                  "net slip; max windowed rate; the last rung slides on):\n" % (which, m))
            for key in sorted(found):
                print("- %s %s %s s%d r%d: %s" % (key + (rungs_text(found[key][m]),)))
            print()
    print("| protocol | pair | f [Hz] | packing | replicate | ladder | " + " | ".join(
        "%s window | rungs inside | predicted" % m for m in MEASURES) + " | start's slip | mode | max V/V* |")
    print("|---|---|---|---|---|---|" + "---|---|---|" * len(MEASURES) + "---|---|---|")
    tally = {}
    for r in regimes.study_draws(regime_rows(preset)):
        if r["tau0"] or r["mode"] == regimes.MEAN_LOAD_SLIDE:
            continue
        a, s, _ = load(os.path.join(ROOT, r["record"]))
        c = params_of(a)
        rungs, whose = ladder_of(lad, (r["protocol"], c.prep.kind, c.layer.walls, r["packing"]), r["replicate"])
        if rungs is None:
            continue
        cells, fails = [], r["mode"] != "non-failure"
        band = "1-10 Hz" if r["frequency"] <= 10 else "above 10 Hz"
        for m in MEASURES:
            cell, predicted = _cell(rungs[m], *window(a, s, m))
            cells += cell
            if not r["undersampled"]:
                hit = tally.setdefault((r["protocol"], band, m, whose), [0, 0])
                hit[0] += predicted == fails
                hit[1] += 1
        print("| %s | %s | %g | %d | %d | %s | %s | %s | %s%s | %.1e |" % (
            r["protocol"], r["pair"] or "-", r["frequency"], r["packing"], r["replicate"], whose, " | ".join(cells),
            start_slips(a),
            r["mode"], " (under-sampled)" if r["undersampled"] else "", r["vmax"]))
    print("\nthe ladder's prediction (fails or not) against the runs, densely sampled draws:\n")
    for (protocol, band, m, whose), (k, n) in sorted(tally.items()):
        print("- %s, %s, sigma'_n by the %s, scored by its %s ladder: %d of %d" % (protocol, band, m, whose, k, n))


if __name__ == "__main__":
    opts = driver_options(sys.argv[1:], (PRESET,) +
                          (Option("run", str, None, "one run file: print its ladder only (a run in progress too)"),),
                          "slip_ladder_table.py")
    if opts.run is None:
        main(opts.preset)
    elif not os.path.isfile(opts.run):
        raise SystemExit("slip_ladder_table.py: run=%s: no such run file" % opts.run)
    else:
        print("\n".join(run_ladder(opts.run)))
