"""Shared helpers of the figure scripts: find run files by what they are, normalise, save PNG + PDF.

A run is identified from its own attributes (the resolved config), not its file name:
protocol kind, preset, paper-equivalent frequency, amplitude and whether tau = 0. Only complete runs count.
"""
import glob
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from engines.runfile import read_run  # noqa: E402

OUT = os.path.join(ROOT, "figures", "out")
WET_PAIRS = {"i": 0.07, "ii": 0.05}          # Delta P / sigma0 of the paper's two pairs


class Missing(Exception):
    """A figure lacks runs; the message lists them."""


def index(runs_dir=None):
    """[(path, config)] of every complete run file in runs_dir (default runs/ or $GOUGE_RUNS; the study
    folders runs/accuracy and runs/stability are not looked into)."""
    runs_dir = runs_dir or os.environ.get("GOUGE_RUNS", os.path.join(ROOT, "runs"))
    out = []
    for path in sorted(glob.glob(os.path.join(runs_dir, "*.h5"))):
        try:
            with h5py.File(path, "r") as f:
                if f.attrs.get("status") != "complete":
                    continue
                cfg = json.loads(f.attrs["config"])
                cfg["preset"] = str(f.attrs["preset"])
                out.append((path, cfg))
        except (OSError, KeyError):
            continue
    return out


INJECTION_RATE = 10.0                        # configs/wet_injection.toml (thresholds ramp at 2)


def find(kind, preset, frequency=None, amplitude=None, tau0=False, runs=None, rate=None):
    """Path of the newest complete run matching, or None (frequency is ignored for ramps)."""
    hits = []
    for path, c in runs if runs is not None else index():
        if c["forcing.kind"] != kind or c["preset"] != preset:
            continue
        if rate is not None and abs(c["forcing.rate_over_sigma0"] - rate) > 1e-9:
            continue
        if kind.startswith("ramp"):
            frequency = None
        if frequency is not None and abs(c["forcing.frequency"] - frequency) > 1e-9 * frequency:
            continue
        if amplitude is not None and abs(c["forcing.amplitude_over_sigma0"] - amplitude) > 1e-9:
            continue
        if (c["load.tau_over_sigma0"] == 0) != tau0:
            continue
        hits.append(path)
    return max(hits, key=os.path.getmtime) if hits else None


def newest_per_frequency(runs, kind, preset, amplitude=None, tau0=False):
    """{frequency: path} of the newest complete cyclic run per frequency (a rerun sweep supersedes)."""
    best = {}
    for path, c in runs:
        if c["forcing.kind"] != kind or c["preset"] != preset or (c["load.tau_over_sigma0"] == 0) != tau0:
            continue
        if amplitude is not None and abs(c["forcing.amplitude_over_sigma0"] - amplitude) > 1e-9:
            continue
        f = c["forcing.frequency"]
        if f not in best or os.path.getmtime(path) > os.path.getmtime(best[f]):
            best[f] = path
    return dict(sorted(best.items()))


def load(path):
    """(attrs, series, profiles) of a run file."""
    return read_run(path)


def require(found):
    """found: {label: path or None}; raise Missing naming the absent ones."""
    missing = [k for k, v in found.items() if v is None]
    if missing:
        raise Missing("missing runs: " + ", ".join(missing))
    return found


def dry_wet(preset, freqs, runs=None):
    """{"dry f Hz": path, "wet f Hz": path (pair i)} for each frequency; raises Missing if any is absent."""
    runs = runs if runs is not None else index()
    found = {}
    for f in freqs:
        found["dry %g Hz" % f] = find("cyclic_sigma", preset, f, runs=runs)
        found["wet %g Hz" % f] = find("cyclic_pressure", preset, f, WET_PAIRS["i"], runs=runs)
    return require(found)


def script(main, name):
    """Command-line entry of a figure script: main(preset) or a one-line message naming missing runs."""
    try:
        main(preset_from_argv(sys.argv[1:]))
    except Missing as e:
        sys.exit("%s: %s" % (name, e))


def save(fig, name):
    os.makedirs(OUT, exist_ok=True)
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(OUT, "%s.%s" % (name, ext)), dpi=120)
    print("figure:", os.path.join(OUT, name + ".png"))


def preset_from_argv(argv):
    """preset=... from the command line (default small)."""
    for a in argv:
        if a.startswith("preset="):
            return a.split("=", 1)[1]
    return "small"
