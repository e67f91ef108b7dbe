"""Shared helpers of the figure scripts: the study's runs, loading, normalising, saving PNG + PDF.

Figures draw only the runs of the study they show (catalog/study.py): the jobs of its tables
``configs/sweeps/<preset>_*.table`` (or the tables of $GOUGE_TABLES, colon-separated), each read from
its results record (results/<preset>/, committed) or else its complete run file; the replicate table
enters only the probability statements. Never "the newest file in runs/": the demo and ad-hoc runs
never enter a study's figure. Each figure prints the files it drew and writes them beside itself
(``<figure>.runs.txt``). Figures go to figures/out (or $GOUGE_FIG_OUT).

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

from analysis.study import summarize as _summarize  # noqa: E402
from catalog import records  # noqa: E402
from catalog.study import entries, study_tables  # noqa: E402
from catalog.runfile import read_run  # noqa: E402

from configs import load_params  # noqa: E402
from physics.paper import PAIRS as WET_PAIRS  # noqa: E402,F401  (Delta P / sigma0 of the two pairs)

# the constant-injection run's rate (the thresholds ramp at 2): read from its protocol file
INJECTION_RATE = load_params([os.path.join(ROOT, "configs", "wet_injection.toml")]).forcing.rate_over_sigma0
EXCLUDED = ("_replicates.table", "_startcompare.table", "_loadcriterion.table", "_dtcheck.table",
            "_shakedown.table", "_literal.table", "_ladder.table",
            "_ladder_ramps.table", "_ramprate.table")  # draws, comparisons:
#                                              the regime table (figures/regimes.py) reads them, the figures do not
USED = []                                    # files drawn since the last save()
UNDERSAMPLED = set()                         # records index() found sampled sparser than their rows ask now


class Missing(Exception):
    """A figure lacks runs; the message lists them."""


def out_dir():
    return os.environ.get("GOUGE_FIG_OUT", os.path.join(ROOT, "figures", "out"))


def tables(preset, replicates=False):
    """The study's tables for preset ($GOUGE_TABLES overrides)."""
    env = os.environ.get("GOUGE_TABLES")
    found = env.split(":") if env else study_tables(ROOT, preset)
    return [t for t in found if replicates or not t.endswith(EXCLUDED)]


def index(preset, replicates=False, slid=False):
    """[(path, config)] of every job of the study with a record or a complete run file (config: the
    resolved keys, ``preset``, ``study_tables``: the tables that name the run, and ``undersampled``: its
    record samples sparser than its row asks now, catalog/study.py, to be run again); unreadable records
    raise Missing naming the path. With ``slid``: instead, the jobs whose start slid at the mean load, each
    with its hold's record or run file (catalog/mean_load_slide.py; no cycle of theirs to draw)."""
    out, by_src = [], {}
    for e in entries(tables(preset, replicates), ROOT, os.environ.get("GOUGE_RESULTS")):
        if e.status == "damaged record":
            raise Missing("unreadable: " + e.error)
        src = e.slid_source if slid else e.source()
        if src is None:
            continue
        key = e.name if slid else src                    # the rows on one slid start are draws of their own
        if key not in by_src:                            # a run named by two tables counts once
            sparse = not slid and e.sparse_source()
            by_src[key] = dict(e.p.flat, preset=e.p.preset, study_tables=[], undersampled=sparse)
            out.append((src, by_src[key]))
            if sparse:
                UNDERSAMPLED.add(src)
        by_src[key]["study_tables"].append(os.path.basename(e.table))
    return out


def _match(c, kind, preset, frequency, amplitude, tau0, rate):
    if c["forcing.kind"] != kind or c["preset"] != preset or (c["load.tau_over_sigma0"] == 0) != tau0:
        return False
    if rate is not None and abs(c["forcing.rate_over_sigma0"] - rate) > 1e-9:
        return False
    if frequency is not None and not kind.startswith(("ramp", "hold")) and \
            abs(c["forcing.frequency"] - frequency) > 1e-9 * frequency:
        return False
    return amplitude is None or abs(c["forcing.amplitude_over_sigma0"] - amplitude) <= 1e-9


def find(kind, preset, frequency=None, amplitude=None, tau0=False, runs=None, rate=None):
    """Path of the study's run matching (the main packing's, replicate 0), or None."""
    hits = [(c["layer.seed"], c.get("start.replicate", 0), path) for path, c in (runs if runs is not None else index(preset))
            if _match(c, kind, preset, frequency, amplitude, tau0, rate)]
    return min(hits)[2] if hits else None


def per_frequency(runs, kind, preset, amplitude=None, tau0=False):
    """{frequency: path} of the study's cyclic run per frequency (main packing, replicate 0)."""
    best = {}
    for path, c in runs:
        if _match(c, kind, preset, None, amplitude, tau0, None):
            key = (c["layer.seed"], c.get("start.replicate", 0))
            f = c["forcing.frequency"]
            if f not in best or key < best[f][0]:
                best[f] = (key, path)
    return {f: v[1] for f, v in sorted(best.items())}




def load(path):
    """(attrs, series, profiles) of a record (checksum verified) or a run file; remembered for save()."""
    USED.append(path)
    try:
        if os.path.abspath(path).startswith(os.path.join(os.environ.get("GOUGE_RESULTS", os.path.join(ROOT, "results")), "")):
            return records.read_record(path)
        return read_run(path)
    except (OSError, records.RecordError) as e:
        raise Missing("unreadable: %s (%s)" % (path, e)) from None


def summarize(attrs, s, prof):
    """The run's summary: the one stored in its record (made on the full-resolution run), else computed;
    keys added to the summary after a record was made are computed from the record's series."""
    if "summary" not in attrs:
        return _summarize(attrs, s, prof)
    return dict(_summarize(attrs, s, prof), **attrs["summary"])


def require(found):
    """found: {label: path or None}; raise Missing naming the absent ones."""
    missing = [k for k, v in found.items() if v is None]
    if missing:
        raise Missing("missing runs: " + ", ".join(missing))
    return found


def dry_wet(preset, freqs, runs=None):
    """{"dry f Hz": path, "wet f Hz": path (pair i)} for each frequency; raises Missing if any is absent."""
    runs = runs if runs is not None else index(preset)
    found = {}
    for f in freqs:
        found["dry %g Hz" % f] = find("cyclic_sigma", preset, f, runs=runs)
        found["wet %g Hz" % f] = find("cyclic_pressure", preset, f, WET_PAIRS["i"], runs=runs)
    return require(found)


def units_note(fig, attrs):
    """Footer defining t0 and V* with this run's values."""
    fig.text(0.005, 0.005, r"$t_0 = d\sqrt{\pi\rho_s/6E}$ = %.3g s, $V^* = d/t_0$ = %.3g m/s, $\sigma_0$ = %.3g Pa"
             % (attrs["t0"], attrs["vstar"], attrs["config"]["load.sigma0"]), fontsize=6, color="0.4")


def script(main, name):
    """Command-line entry of a figure script: main(preset) or a one-line message naming missing runs."""
    try:
        main(figure_options(sys.argv[1:], name).preset)
    except Missing as e:
        sys.exit("%s: %s" % (name, e))


def write_png(fig, path, dpi):
    """Write one figure to ``path`` (its folder made) at ``dpi``; print the path."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=dpi)
    print("figure:", path)


SPARSE_NOTE = "under-sampled (mode and onset in question; to be run again: docs/results.md, session 16)"


def save(fig, name):
    """Write PNG + PDF and the list of files drawn; print both. The under-sampled records among them
    (index()) are named on the figure, below its axes, and marked in the list."""
    out = out_dir()
    os.makedirs(out, exist_ok=True)
    used = sorted(set(USED))
    sparse = [u for u in used if u in UNDERSAMPLED]
    if sparse:
        fig.text(0.005, -0.01, "%s: %s" % (SPARSE_NOTE, ", ".join(_short(u) for u in sparse)),
                 fontsize=6, va="top", wrap=True)
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(out, "%s.%s" % (name, ext)), dpi=120, bbox_inches="tight" if sparse else None)
    with open(os.path.join(out, name + ".runs.txt"), "w") as f:
        f.write("\n".join(os.path.relpath(u, ROOT) + ("  # " + SPARSE_NOTE if u in UNDERSAMPLED else "")
                          for u in used) + "\n")
    del USED[:]
    plt.close(fig)
    print("figure: %s (from %d runs: %s)" % (os.path.join(out, name + ".png"), len(used),
                                             ", ".join(os.path.basename(u) for u in used)))


def _short(path):
    """A record's name without its hash and extension: cyclic_sigma_paper_granfrix_s1_f1_m0.8084_a0.07."""
    return os.path.basename(path).rsplit("_", 1)[0]


def figure_options(argv, name, extra=()):
    """A figure script's options (preset=, plus ``extra`` Options), or a one-line exit naming the bad one."""
    return driver_options(argv, (PRESET,) + tuple(extra), name)
