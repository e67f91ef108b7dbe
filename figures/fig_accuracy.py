"""Work-precision plots of the accuracy study (yade_scripts/accuracy_study.py): error against wall-clock.

Usage: /usr/bin/python3 figures/fig_accuracy.py [preset=small] [record=results/accuracy/<preset>.json]
       [out=docs/img/accuracy_<preset>.png] Left: dry, the error of the layer's elastic response h(t) (over its
swing) for each DEM step (10 Hz and 1 kHz), the replicate's round-off floor dashed. Right: wet 1 kHz, the
error of the mean pore pressure (over the imposed swing) for coupling intervals, grid spacings and schemes.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, Option  # noqa: E402
from common import Missing, script, write_png  # noqa: E402
from study.accuracy_cases import record_path  # noqa: E402

OPTIONS = (PRESET, Option("record", str, "", "the study's record (default results/accuracy/<preset>.json)"),
           Option("out", str, "", "PNG to write (default docs/img/accuracy_<preset>.png)"))


def main(preset, record, out):
    path = record or record_path(preset)
    if not os.path.isfile(path):
        raise Missing("record=%s: no such file (yade -n -x yade_scripts/accuracy_study.py preset=%s writes it)"
                      % (path, preset))
    with open(path) as f:
        rows = json.load(f)["cases"]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for tag, c, label in (("dry10", "C0", "dry 10 Hz"), ("dry", "C1", "dry 1 kHz")):
        r = [v for k, v in rows.items() if k.startswith(tag + "_dt") and "h" in v]
        ax[0].loglog([v["seconds"] for v in r], [v["h"] for v in r], "o-", color=c, label=label + ": DEM step")
        for v in r:
            ax[0].annotate("%g" % v["knob"]["numerics.dt_over_tcrit"], (v["seconds"], v["h"]), fontsize=8)
        ax[0].axhline(rows[tag + "_replicate"]["h"], color=c, ls="--", label=label + ": round-off floor")
    ax[0].set_xlabel("wall-clock of the run [s]")
    ax[0].set_ylabel(r"max $|h - h_{ref}|$ / swing of $h_{ref}$")
    ax[0].set_title("DEM step (reference dt = 0.0375 t_crit)", fontsize=9)
    ax[0].legend(fontsize=7)
    for prefix, label in (("wet_c", "coupling interval [steps]"), ("wet_g", "grid spacing [d]")):
        r = [(k, v) for k, v in rows.items() if k.startswith(prefix) and k[len(prefix):].replace(".", "").isdigit()
             and "P_mean" in v]
        ax[1].loglog([v["seconds"] for _, v in r], [v["P_mean"] for _, v in r], "o", label=label)
        for k, v in r:
            ax[1].annotate(k[len(prefix):], (v["seconds"], v["P_mean"]), fontsize=8)
    for k, label in (("wet_crank_nicolson", "Crank-Nicolson"), ("wet_explicit", "explicit"),
                     ("wet_consistent_c10", "consistent drag, coupling 10"), ("wet_replicate", "round-off floor")):
        v = rows.get(k, {})
        if "P_mean" in v:
            ax[1].loglog([v["seconds"]], [v["P_mean"]], "s", label=label)
    ax[1].set_xlabel("wall-clock of the run [s]")
    ax[1].set_ylabel(r"max $|P_{mean} - P_{ref}|$ / imposed swing")
    ax[1].set_title("wet 1 kHz (reference coupling 1, grid 1 d for the grid)", fontsize=9)
    ax[1].legend(fontsize=7)
    fig.suptitle("Error against run time, %s preset: a loaded layer's response to one cycle, tau = 0" % preset,
                 fontsize=10)
    fig.tight_layout()
    write_png(fig, out or os.path.join("docs", "img", "accuracy_%s.png" % preset), 100)


if __name__ == "__main__":
    script(main, "fig_accuracy.py", OPTIONS)
