"""Demo figure: top-wall slip velocity V/V* and normal stress sigma_n/E against t/t0 for one run file.

Usage: /usr/bin/python3 figures/fig_demo.py run=runs/demo_dry.h5 out=figures/out/demo_dry.png
Axes and normalisation as in the paper (Fig. 2/3: V/V*, Fig. 1C: sigma_n/E; t0, V* from Table 1).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import Option  # noqa: E402
from common import Missing, script, write_png  # noqa: E402
from catalog.runfile import read_run  # noqa: E402

OPTIONS = (Option("run", str, None, "run file to draw"), Option("out", str, None, "PNG to write"))


def main(run, out):
    """Draw run file ``run`` into PNG ``out``."""
    if not (run and out):
        raise Missing("run= and out= are both needed (%s)" % __doc__.splitlines()[2].strip())
    if not os.path.isfile(run):
        raise Missing("run=%s: no such file (make demo writes runs/demo_dry.h5)" % run)
    try:
        attrs, s, _ = read_run(run)
    except OSError as e:                 # RunFileError: truncated or failing its checksums
        raise Missing(str(e)) from None
    E = attrs["config"]["grains.E"]
    t = s["t"] / attrs["t0"]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, s["vx_top"] / attrs["vstar"], "k", lw=1)
    ax.set_xlabel(r"$t/t_0$")
    ax.set_ylabel(r"$V/V^*$")
    ax2 = ax.twinx()
    ax2.plot(t, s["sigma_n"] / E, "g", lw=1)
    if attrs["wet"]:
        ax2.plot(t, s["P_base"] / E, "r", lw=1)
    ax2.set_ylabel(r"$\sigma_n/E$ (green), $P/E$ (red)")
    ax.set_title(os.path.basename(run))
    fig.tight_layout()
    write_png(fig, out, 120)


if __name__ == "__main__":
    script(main, "fig_demo.py", OPTIONS)
