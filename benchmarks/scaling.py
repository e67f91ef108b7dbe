"""Cost per DEM step against the number of grains and OpenMP threads (bare / dry / wet / helper).

Runs benchmarks/step_cost.py (clock=wall: the threads' gain is a wall-clock one) in a fresh process per point, layer heights
h/d = 8, 16, 32, 48, 64 (l/h = 1: ~60 to ~4100 grains), 1 and 2 threads. Packings are prepared on first
use (h = 64: ~6 min). Writes benchmarks/out/scaling.json and docs/img/scaling.png.

Usage: /usr/bin/python3 benchmarks/scaling.py [heights=8,16,32,48,64] [threads=1,2]   (~20 min)
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, integers, driver_options  # noqa: E402

OUT = os.path.join(ROOT, "benchmarks", "out")
OPTIONS = (Option("heights", lambda t: [float(x) for x in t.split(",")], [8, 16, 32, 48, 64], "layer heights h/d"),
           Option("threads", integers, [1, 2], "OpenMP threads"))


def point(h, threads):
    tag = "scaling_h%g_t%d" % (h, threads)
    steps = max(int(60000 / h ** 1.5), 1500)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "benchmarks", "step_cost.py"), "preset=paper",
                    "layer.h_over_d=%g" % h, "numerics.threads=%d" % threads, "steps=%d" % steps, "tag=" + tag, "clock=wall"],
                   check=True, env=env, stdout=subprocess.DEVNULL)
    with open(os.path.join(OUT, "step_cost_%s.json" % tag)) as f:
        return json.load(f)


def main(argv):
    o = driver_options(argv, OPTIONS, "scaling.py")
    heights, threads = o.heights, o.threads
    rows = [point(h, t) for t in threads for h in heights]
    with open(os.path.join(OUT, "scaling.json"), "w") as f:
        json.dump(rows, f, indent=1)
    print("| grains | threads | bare ms | dry ms | wet ms | helper ms/coupling | us/(t0 grain) dry | wet |")
    for r in rows:
        print("| %d | %d | %.3f | %.3f | %.3f | %.3f | %.2f | %.2f |" % (
            r["n_gouge"], r["threads"], 1e3 * r["bare_s"], 1e3 * r["dry_s"], 1e3 * r["wet_s"],
            1e3 * r["helper_per_coupling_s"], r["us_per_t0_per_grain_dry"], r["us_per_t0_per_grain_wet"]))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for t, ls in zip(threads, ("-", "--")):
        rr = [r for r in rows if r["threads"] == t]
        n = [r["n_gouge"] for r in rr]
        for key, c in (("bare_s", "k"), ("dry_s", "g"), ("wet_s", "b")):
            ax.loglog(n, [1e3 * r[key] for r in rr], "o" + ls, color=c, label="%s, %d thr" % (key[:-2], t))
    ax.loglog(n, [1e3 * rows[0]["bare_s"] * x / rows[0]["n_gouge"] for x in n], "k:", lw=0.8, label="linear")
    ax.set(xlabel="gouge grains", ylabel="ms per DEM step")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "docs", "img", "scaling.png"), dpi=100)


if __name__ == "__main__":
    main(sys.argv[1:])
