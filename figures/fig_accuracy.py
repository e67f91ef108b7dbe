"""Work-precision plots of the accuracy study (yade_scripts/accuracy_study.py): error against wall-clock.

Usage: /usr/bin/python3 figures/fig_accuracy.py [summary=runs/accuracy/summary.json] [out=docs/img/accuracy.png]
Left: dry, top-wall velocity relative L2 error against seconds for each DEM step (10 Hz and 1 kHz), with the
chaotic floor (replicate) as a dashed line. Right: wet 1 kHz, max |P_top - P_ref|/sigma0 against seconds
for coupling intervals, grid spacings and schemes.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import Option  # noqa: E402
from common import Missing, script, write_png  # noqa: E402

OPTIONS = (Option("summary", str, "runs/accuracy/summary.json", "accuracy study summary (JSON)"),
           Option("out", str, "docs/img/accuracy.png", "PNG to write"))


def main(summary, out):
    if not os.path.isfile(summary):
        raise Missing("summary=%s: no such file (yade_scripts/accuracy_study.py writes it)" % summary)
    with open(summary) as f:
        rows = json.load(f)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for tag, c in (("dry10", "C0"), ("dry1k", "C1")):
        r = [v for k, v in rows.items() if k.startswith(tag + "_dt") and "v_rel_l2" in v]
        ax[0].loglog([v["seconds"] for v in r], [v["v_rel_l2"] for v in r], "o-", color=c, label=tag + " dt")
        for v in r:
            ax[0].annotate("%g" % v["knobs"]["numerics.dt_over_tcrit"], (v["seconds"], v["v_rel_l2"]))
        ax[0].axhline(rows[tag + "_replicate"]["v_rel_l2"], color=c, ls="--", label=tag + " chaotic floor")
    ax[0].set_xlabel("wall-clock [s]")
    ax[0].set_ylabel("top-wall V: relative L2 error")
    ax[0].legend(fontsize=8)
    for prefix, label in (("wet1k_c", "coupling interval"), ("wet1k_g", "grid spacing / d")):
        r = [(k, v) for k, v in rows.items() if k.startswith(prefix) and "P_top_max" in v]
        ax[1].loglog([v["seconds"] for _, v in r], [v["P_top_max"] for _, v in r], "o-", label=label)
        for k, v in r:
            ax[1].annotate(k[len(prefix):], (v["seconds"], v["P_top_max"]))
    for k in ("wet1k_crank_nicolson", "wet1k_explicit", "wet1k_replicate"):
        v = rows[k]
        ax[1].loglog([v["seconds"]], [v["P_top_max"]], "s", label=k[6:])
    ax[1].set_xlabel("wall-clock [s]")
    ax[1].set_ylabel(r"max $|P_{top}-P_{ref}|/\sigma_0$")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    write_png(fig, out, 100)


if __name__ == "__main__":
    script(main, "fig_accuracy.py", OPTIONS)
