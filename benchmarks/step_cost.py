"""Cost per DEM step on one saved packing: (a) bare YADE loop, (b) our dry scene, (c) our wet scene at the
default coupling interval, (d) the fluid helper alone per coupling and its numpy reference, (e) one
y-profile of the recorder (wet scene: with the stress and pore-pressure rows).

Usage: /usr/bin/python3 benchmarks/step_cost.py [preset=small] [steps=20000] [clock=cpu] [numerics.threads=1]
           [key=value ...]
Prints a table and writes benchmarks/out/step_cost_<preset>.json. Measurements, not tests.
``clock=cpu`` (default) times this process's CPU seconds (time.process_time: all its threads), which other
jobs on the cores barely change, so it can be measured beside a running study (the CPU-hours the study
counts); ``clock=wall`` times the wall clock (what a second thread gains; needs the machine otherwise idle).
"""
import json
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, OptionError, parse_only_exit, parse_options  # noqa: E402

import numpy as np  # noqa: E402

from configs import ConfigError, load_params, parse_overrides  # noqa: E402

CLOCKS = {"cpu": time.process_time, "wall": time.time}


def _clock(text):
    if text not in CLOCKS:
        raise ValueError("expected one of %s" % sorted(CLOCKS))
    return text


OPTIONS = (Option("steps", int, 20000, "DEM steps timed per scene"),
           Option("clock", _clock, "cpu", "cpu: this process's CPU seconds; wall: the wall clock"),
           Option("tag", str, None, "suffix of the JSON file in benchmarks/out"))
from engines import packing, runner, scene  # noqa: E402
from physics import pore_fluid_ref  # noqa: E402
from engines.observables import layer_state  # noqa: E402
from engines.yade_env import O, wrapper as w  # noqa: E402


now = CLOCKS["cpu"]     # set by main from clock=


def timed_steps(n):
    O.run(n // 10, True)                       # warm-up (collider, first contacts)
    t = now()
    O.run(n, True)
    return (now() - t) / n


def bare(p, n):
    layer, _, _ = packing.ensure_packing(p, ROOT, log=lambda *a: None)
    tau = p.load.tau_over_sigma0 * p.load.sigma0
    O.engines = scene.base_engines(p) + [
        w.ForceEngine(ids=[layer.top_clump], force=(tau * layer.wall_area, -p.load.sigma0 * layer.wall_area, 0)),
        w.NewtonIntegrator(damping=0)]
    for e in O.engines:
        if hasattr(e, "ompThreads"):
            e.ompThreads = p.numerics.threads
    O.dt = p.dt
    return timed_steps(n), len(layer.gouge)


def ours(over, n, files):
    q = load_params([os.path.join(ROOT, "configs", f) for f in files],
                    dict(over, **{"output.dir": tempfile.mkdtemp(), "output.overwrite": True,
                                              "forcing.duration": 1.0, "output.progress_s": 1e9}))
    s = runner.build_run(q, ROOT, log=lambda *a: None)
    return timed_steps(n), s


def main(argv):
    try:                       # its options, then config keys (preset=, numerics.threads=, ...)
        o = parse_options(argv, OPTIONS, "step_cost.py", passthrough=True)
        _, over = parse_overrides(o.rest)
        p = load_params([], over)
        parse_only_exit("step_cost.py")
    except (OptionError, ConfigError) as e:
        sys.exit(str(e))
    global now
    n, tag, now = o.steps, o.tag, CLOCKS[o.clock]
    res = {"preset": p.preset, "threads": p.numerics.threads, "steps": n, "clock": o.clock}
    res["bare_s"], res["n_gouge"] = bare(p, n)
    res["dry_s"], _ = ours(over, n, ["dry_cyclic.toml"])
    res["wet_s"], sess = ours(over, n, ["wet_cyclic.toml"])
    fl = sess.fluid
    reps = 200
    t = now()
    for _ in range(reps):
        fl.step()
    res["helper_per_coupling_s"] = (now() - t) / reps
    dx, dy, y0 = fl.dx, fl.dy, sess.layer.y_bottom
    phi = fl.phi_prev
    k = np.full_like(phi, p.fluid.k_mean)
    t = now()
    for _ in range(20):
        pore_fluid_ref.spread(fl._x, fl._y, fl.area, 0.0, dx, fl.nx, y0, dy, fl.ny)
        pore_fluid_ref.theta_step(fl.P, phi, k, np.zeros_like(phi), 0, 0, p.fluid.beta, p.fluid.eta,
                                  p.dt * p.fluid.coupling_interval, 1.0, dx, dy)
    res["reference_per_coupling_s"] = (now() - t) / 20
    h, _ = layer_state(sess.layer)
    t = now()
    for _ in range(50):
        sess.recorder.profile(h)                  # one y-profile with its stress profile (Figs. 7-8)
    res["profile_s"] = (now() - t) / 50
    res["profile_over_step"] = res["profile_s"] / res["wet_s"]
    res["b_over_a"] = res["dry_s"] / res["bare_s"]
    res["c_over_b"] = res["wet_s"] / res["dry_s"]
    steps_per_t0 = p.t0 / p.dt
    res["us_per_t0_per_grain_bare"] = 1e6 * res["bare_s"] * steps_per_t0 / res["n_gouge"]
    res["us_per_t0_per_grain_dry"] = 1e6 * res["dry_s"] * steps_per_t0 / res["n_gouge"]
    res["us_per_t0_per_grain_wet"] = 1e6 * res["wet_s"] * steps_per_t0 / res["n_gouge"]
    res["minutes_per_simulated_second_dry"] = res["dry_s"] / p.dt / 60
    res["grid"] = [fl.ny, fl.nx]
    for k_, v in res.items():
        print("%-36s %s" % (k_, "%.4g" % v if isinstance(v, float) else v))
    out = os.path.join(ROOT, "benchmarks", "out")
    os.makedirs(out, exist_ok=True)
    tag = tag or "%s_h%g_t%d_%s" % (p.preset, p.layer.h_over_d, p.numerics.threads, o.clock)
    with open(os.path.join(out, "step_cost_%s.json" % tag), "w") as f:
        json.dump(res, f, indent=1)


if __name__ == "__main__":
    main(sys.argv[1:] or ["preset=small"])
