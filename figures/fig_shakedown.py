"""Shakedown (docs/results.md): per forcing cycle, the max net slip rate of the top wall over
min(T, failure.window_t0) / V*, (A) for this study's rows run through without the stop rule
(configs/sweeps/<preset>_shakedown.table, from their records) and (B) for the authors' code, GranFrix, on
the same protocol (docs/data/granfrix_cycles.csv, measured by hand: docs/results.md); the failure
threshold dotted. A cycle above it slips; a layer that slips early and then stays below has shaken down.
Rows whose record is decimated below MIN_SAMPLES_PER_PERIOD samples a period (10 kHz) are left out.

Usage: /usr/bin/python3 figures/fig_shakedown.py [preset=paper]
"""
import csv
import os

from common import ROOT, plt, save, script  # noqa: E402 (common puts the repository on sys.path)
from study.draws import Missing, USED, index, load  # noqa: E402
from analysis.failure import cycle_extrema
from analysis.summary import slip_rate
from configs import load_params
from physics.forcing import DRY_CYCLE

GRANFRIX = os.path.join(ROOT, "docs", "data", "granfrix_cycles.csv")
MIN_SAMPLES_PER_PERIOD = 4   # a record decimated below this (the 10 kHz row: 1e5 t0 in <= MAX_SERIES rows)
                             # has no per-cycle rates; regimes.py's shakedown table gives its counts


def ours(preset):
    """{label: per-cycle max rates / V*} of the shakedown table's runs."""
    out = {}
    for d in index(preset, replicates=True):
        path, c = d.path, d.p
        if not any(t.endswith("_shakedown.table") for t in d.tables):
            continue
        a, s, _ = load(path)
        if len(s["t"]) < MIN_SAMPLES_PER_PERIOD * (s["t"][-1] - a["ramp_time"]) / a["period"]:
            USED.remove(path)                    # a decimated record (10 kHz): its table row has the counts
            continue
        mx, _ = cycle_extrema(s["t"], slip_rate(a, s), a["vstar"], a["period"], a["ramp_time"])
        proto = "dry" if c.forcing.kind == DRY_CYCLE else "wet (i)"
        out["%s, packing %d, %g Hz" % (proto, c.layer.seed, c.forcing.frequency)] = mx
    return out


def granfrix():
    """{label: per-cycle max rates / V*} of the GranFrix runs (docs/data/granfrix_cycles.csv)."""
    out = {}
    with open(GRANFRIX) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            label = "packing %s, %s Hz, %s" % (r["packing"], r["frequency_hz"], r["loads"])
            out.setdefault(label, []).append(float(r["max_rate_over_vstar"]))
    return out


def main(preset):
    mine = ours(preset)
    if not mine:
        raise Missing("missing runs: configs/sweeps/%s_shakedown.table" % preset)
    v_th = load_params([], {"preset": preset}).failure.velocity_over_vstar
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, (title, curves) in zip(axes, (("(A) this code, preset %s" % preset, mine),
                                          ("(B) GranFrix on the same protocol, 48 d", granfrix()))):
        for label, mx in sorted(curves.items()):
            ax.semilogy(range(1, len(mx) + 1), mx, "o-", ms=3, label=label)
        ax.axhline(v_th, color="k", ls=":", lw=0.8)
        ax.set(xlabel="forcing cycle", title=title)
        ax.legend(fontsize=6)
    axes[0].set_ylabel(r"max over the cycle of the net slip rate $/V^*$ ($V^* = d/t_0$)")
    fig.suptitle("dotted: failure threshold (failure.velocity_over_vstar); loads: trough 0.02 sigma0 above "
                 "each packing's continuous sliding unless 'paper literal'", fontsize=8)
    fig.tight_layout()
    save(fig, "fig_shakedown_" + preset)


if __name__ == "__main__":
    script(main, "fig_shakedown")
