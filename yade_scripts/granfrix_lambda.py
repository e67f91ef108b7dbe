"""lambda measured with the authors' code: GranFrix (granfrix/adapter.py) slides its own packing of the paper's
layer at the clock study's imposed wall velocities (study/clock_tables.py LAMBDA_INERTIAL, LAMBDA_STRAIN,
sigma'_n = SIGMA_EFF sigma0, dry), and the same steady window and fit as this project's runs
(analysis/clocks.py steady_friction, fit_lambda) give mu_k and lambda. Writes
results/clocks/granfrix_lambda_s<seed>.json; docs/clocks.md's "GranFrix" table is generated from it.

Usage: /usr/bin/python3 yade_scripts/granfrix_lambda.py exe=PATH/GranFrixrm [seed=1]
       (GranFrix built from https://github.com/stanislav-parez/GrandFrix at 044589a: make in src/, gfortran;
       ~15 min on one core, the slowest rate ~10 of them; runs in runs/granfrix/, a finished one is reused)
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, driver_options  # noqa: E402

from analysis.clocks import fit_lambda, steady_friction  # noqa: E402
from granfrix import adapter as granfrix  # noqa: E402
from study.clock_tables import LAMBDA_INERTIAL, LAMBDA_STRAIN, SIGMA_EFF, velocity_over_vstar  # noqa: E402
from store.records import write_json_record  # noqa: E402
from configs.params import load_params  # noqa: E402

OPTIONS = (Option("exe", str, "", "path of GranFrix's executable (GranFrixrm)"),
           Option("seed", int, 1, "packing seed (layer.seed)"))


def record_path(seed):
    """The record of packing ``seed``."""
    return os.path.join(ROOT, "results", "clocks", "granfrix_lambda_s%d.json" % seed)


def _run(exe, run_dir, text, name, start=None):
    """Run GranFrix on input ``text`` in run_dir unless it finished there before; the CPU seconds it took (kept
    in run_dir/cpu_seconds, so a reused run still counts its cost); start: a packing's restart file, copied in as
    the run's ``start``."""
    cost = os.path.join(run_dir, "cpu_seconds")
    if granfrix.finished(run_dir):
        if not os.path.exists(cost):
            return float("nan")         # finished by a version of this driver that did not keep its cost
        with open(cost) as f:
            return float(f.read())
    os.makedirs(run_dir, exist_ok=True)
    with open(os.path.join(run_dir, name), "w") as f:
        f.write(text)
    if start:
        shutil.copyfile(start, os.path.join(run_dir, "start"))
    before = os.times()
    with open(os.path.join(run_dir, name)) as inp, open(os.path.join(run_dir, "out.log"), "w") as log:
        subprocess.run([exe], stdin=inp, stdout=log, stderr=subprocess.STDOUT, cwd=run_dir, check=True)
    after = os.times()
    seconds = (after.children_user + after.children_system) - (before.children_user + before.children_system)
    with open(cost, "w") as f:
        f.write("%.1f\n" % seconds)
    return seconds


def main(argv):
    o = driver_options(argv, OPTIONS, "granfrix_lambda.py")
    if not o.exe or not os.access(o.exe, os.X_OK):
        sys.exit("exe=%r: not an executable; build GranFrix (%s at %s, make in src/) and give its GranFrixrm"
                 % (o.exe, granfrix.URL, granfrix.COMMIT))
    p = load_params([os.path.join(ROOT, "configs", "dry_velocity.toml")], {"layer.seed": o.seed}, preset="paper")
    sigma_eff = SIGMA_EFF * p.load.sigma0
    base = os.path.join(ROOT, "runs", "granfrix", "paper_s%d" % o.seed)
    seconds = _run(o.exe, os.path.join(base, "prep"), granfrix.prep_input(p), "gran.init")
    restart = os.path.join(base, "prep", granfrix.RESTART)
    rows = []
    for inertial in sorted(LAMBDA_INERTIAL, reverse=True):      # the fast ones first
        v = velocity_over_vstar(inertial, p.layer.h_over_d, SIGMA_EFF, p)
        run_dir = os.path.join(base, "I%g" % inertial)
        seconds += _run(o.exe, run_dir, granfrix.shear_input(p, v, sigma_eff, LAMBDA_STRAIN * p.layer.h_over_d / v),
                        "gran.shear", restart)
        s = granfrix.read_shear(run_dir, p, sigma_eff)
        st = steady_friction(s["t"], s["x"], s["h"], s["tau"], s["sigma"], s["phi"], p.t0, p.d, p.grains.rho_s)
        rows.append(dict(target_inertial=inertial, v_over_vstar=v, steady=st))
        print(inertial, st)
        sys.stdout.flush()
    ok = [r["steady"] for r in rows if r["steady"]]
    fit = fit_lambda([st["gamma_dot_t0"] for st in ok], [st["mu"] for st in ok], [st["mu_se"] for st in ok])
    rec = write_json_record(record_path(o.seed), dict(code=granfrix.URL, code_commit=granfrix.COMMIT, seed=o.seed,
                                                      sigma_eff_over_sigma0=SIGMA_EFF, rows=rows, fit=fit,
                                                      cpu_seconds=seconds),
                            "yade_scripts/granfrix_lambda.py", ROOT)
    print("lambda = %.0f t0 [%.0f, %.0f], mu_k = %.3f: wrote %s" % (
        fit["lambda_t0"], fit["lambda_lo"], fit["lambda_hi"], fit["mu_k"], os.path.relpath(record_path(o.seed), ROOT)))
    return rec


if __name__ == "__main__":
    main(sys.argv[1:])
