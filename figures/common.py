"""Shared helpers of the figure scripts: saving PNG + PDF with the list of files drawn, units, options.

Figures draw only the runs of the study they show (study/draws.py, re-exported here: index, find, load,
...). Each figure prints the files it drew and writes them beside itself (``<figure>.runs.txt``). Figures go to
figures/out (or $GOUGE_FIG_OUT).

Units on the axes: t0 = d sqrt(pi rho_s / 6E) (Table 1), V* = d/t0; stresses over sigma0 where the
paper uses sigma0, over E where its axes do (Figs. 1, 2, 7, 8).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))   # the repository (bootstrap.py)
from bootstrap import PRESET, ROOT, driver_options  # noqa: E402

from study.draws import GAPS, USED, UNDERSAMPLED, Missing  # noqa: E402
from configs import params_of  # noqa: E402

def out_dir():
    return os.environ.get("GOUGE_FIG_OUT", os.path.join(ROOT, "figures", "out"))


def units_note(fig, attrs):
    """Footer defining t0 and V* with this run's values."""
    fig.text(0.005, 0.005, r"$t_0 = d\sqrt{\pi\rho_s/6E}$ = %.3g s, $V^* = d/t_0$ = %.3g m/s, $\sigma_0$ = %.3g Pa"
             % (attrs["t0"], attrs["vstar"], params_of(attrs).load.sigma0), fontsize=6, color="0.4")


def script(main, name, options=(PRESET,)):
    """The command-line entry of every figure script: its ``options`` (Options; default preset=) parsed from
    sys.argv, then main(**{option name: value}); a missing input (Missing) exits with one line naming it.
    Returns what main returns."""
    o = driver_options(sys.argv[1:], tuple(options), name)
    try:
        return main(**{opt.name: getattr(o, opt.name) for opt in options})
    except Missing as e:
        sys.exit("%s: %s" % (name, e))


def write_png(fig, path, dpi):
    """Write one figure to ``path`` (its folder made) at ``dpi``; print the path."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=dpi)
    print("figure:", path)


TERM_COLOURS = dict(stress="g", kinetic="r", inertia="k", seepage="b")   # Eq. 18's terms, as the paper's Figs. 7-8

SPARSE_NOTE = "under-sampled (mode and onset in question; to be run again: docs/analysis.md, \"Slip rate\")"


def save(fig, name):
    """Write PNG + PDF and the list of files drawn; print both. The under-sampled records among them
    (index()) are named on the figure, below its axes, and marked in the list."""
    out = out_dir()
    os.makedirs(out, exist_ok=True)
    used = sorted(set(USED))
    sparse = [u for u in used if u in UNDERSAMPLED]
    notes = (["%s: %s" % (SPARSE_NOTE, ", ".join(_short(u) for u in sparse))] if sparse else []) + \
        ["not drawn: %s (%s)" % gap for gap in GAPS]          # study.draws.require: what is missing, and why
    for k, note in enumerate(notes):
        fig.text(0.005, -0.01 - 0.03 * k, note, fontsize=6, va="top", wrap=True)
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(out, "%s.%s" % (name, ext)), dpi=120, bbox_inches="tight" if notes else None)
    with open(os.path.join(out, name + ".runs.txt"), "w") as f:
        f.write("\n".join([os.path.relpath(u, ROOT) + ("  # " + SPARSE_NOTE if u in UNDERSAMPLED else "")
                           for u in used] + ["# not drawn: %s (%s)" % gap for gap in GAPS]) + "\n")
    if GAPS:
        print("%s: drawn without %s" % (name, "; ".join("%s (%s)" % gap for gap in GAPS)))
    del USED[:], GAPS[:]
    plt.close(fig)
    print("figure: %s (from %d runs: %s)" % (os.path.join(out, name + ".png"), len(used),
                                             ", ".join(os.path.basename(u) for u in used)))


def _short(path):
    """A record's name without its hash and extension: cyclic_sigma_paper_granfrix_s1_f1_m0.8084_a0.07."""
    return os.path.basename(path).rsplit("_", 1)[0]


def figure_options(argv, name, extra=()):
    """A figure script's options (preset=, plus ``extra`` Options), or a one-line exit naming the bad one."""
    return driver_options(argv, (PRESET,) + tuple(extra), name)


def delay_title(label, means, modes, delay_t0, delay_T):
    """A Fig. 2 panel's title: its loads, both runs' modes, and the delay, called a slip delay only when both runs fail
    (a negative one: the wet slip ahead of the dry; else it is the lag between the two runs' velocity peaks
    in each cycle: creep bursts, not slips).
    means: (dry sigma_n, wet P0) over sigma0; modes: (dry, wet) as analysis.failure classifies them."""
    both_fail = "non-failure" not in modes
    named = tuple(m if m == "non-failure" else "Mode " + m for m in modes)
    if both_fail:   # a slip delay; a negative one is a lead, named so
        what = "wet slip delayed by" if delay_t0 >= 0 else "wet slip ahead of dry by"
        delay_t0, delay_T = abs(delay_t0), abs(delay_T)
    else:
        what = "wet - dry lag of the cycles' peak V:"
    return ("1 Hz, %s (dry mean %.3g $\\sigma_0$, wet $P_0$ %.3g $\\sigma_0$)\ndry %s, wet %s; %s %.0f t0 (%.2f T)"
            % ((label,) + tuple(means) + named + (what, delay_t0, delay_T)))
