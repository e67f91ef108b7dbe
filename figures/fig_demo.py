"""Demo figure: the top wall's slip velocity V/V* and the imposed loads over sigma0 against t/t0 for one run
file, titled with what the run is and what it found (analysis/summary.py outcome_lines).

Usage: /usr/bin/python3 figures/fig_demo.py run=runs/demo_dry.h5 out=figures/out/demo_dry.png
t0 = d sqrt(pi rho_s / 6E) and V* = d/t0 (the paper's Table 1) are written on the figure with the run's values.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import Option  # noqa: E402
from common import Missing, script, write_png  # noqa: E402
from analysis.summary import outcome_lines, summarize  # noqa: E402
from store.runfile import read_run  # noqa: E402
from configs import params_of  # noqa: E402

OPTIONS = (Option("run", str, None, "run file to draw"), Option("out", str, None, "PNG to write"))


def main(run, out):
    """Draw run file ``run`` into PNG ``out``."""
    if not (run and out):
        raise Missing("run= and out= are both needed (%s)" % __doc__.splitlines()[2].strip())
    if not os.path.isfile(run):
        raise Missing("run=%s: no such file (make demo writes runs/demo_dry.h5)" % run)
    try:
        attrs, s, _ = read_run(run)          # (_: the profiles, which summarize reads)
    except OSError as e:                 # RunFileError: truncated or failing its checksums
        raise Missing(str(e)) from None
    c = params_of(attrs)
    s0 = c.load.sigma0
    t = s["t"] / attrs["t0"]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, s["vx_top"] / attrs["vstar"], "k", lw=1)
    ax.axhline(c.failure.velocity_over_vstar, color="0.5", ls=":", lw=0.8)
    ax.set_xlabel(r"$t/t_0$")
    ax.set_ylabel(r"$V/V^*$ of the top wall (dotted: failure threshold)")
    ax2 = ax.twinx()
    ax2.plot(t, s["sigma_n"] / s0, "g", lw=1)
    if attrs["wet"]:
        ax2.plot(t, s["P_base"] / s0, "r", lw=1)
    ax2.set_ylabel(r"$\sigma_n/\sigma_0$ (green), base pressure $P/\sigma_0$ (red)")
    what = outcome_lines(attrs, summarize(attrs, s, _))[0].split(": ", 1)[-1]
    ax.set_title("%s, preset %s, f = %g Hz\n%s" % (c.forcing.kind, attrs.get("preset", "?"), c.forcing.frequency, what),
                 fontsize=9)
    fig.text(0.005, 0.005, r"$t_0 = d\sqrt{\pi\rho_s/6E}$ = %.3g s, $V^* = d/t_0$ = %.3g m/s, $\sigma_0$ = %.3g Pa"
             % (attrs["t0"], attrs["vstar"], s0), fontsize=7, color="0.4")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    write_png(fig, out, 120)


if __name__ == "__main__":
    script(main, "fig_demo.py", OPTIONS)
