"""Pressure solver alone (engines/native): error against run time on analytic cases, per scheme and step.

Case A, transient: dP/dt = D P'' on [0, h], P(0) = P_b, P'(h) = 0, P(y, 0) = 0 (series solution), Table 1
  diffusivity D = k/(beta phi eta) = 54 m2/s (phi = 0.185), paper layer h = 0.48 m, grid spacing 2 cm,
  integrated to t = 0.05 h^2/D; backward Euler, Crank-Nicolson and explicit (only its stable steps).
Case B, periodic: base P0 + dP cos(wt), exact P = P0 + dP Re[cosh(kappa(h - y))/cosh(kappa h) e^{iwt}],
  kappa = sqrt(i w/D) (DESIGN.md); skin depth delta = sqrt(2D/w). Error of the periodic state (max over y
  and phase, / dP) against grid spacing d, 2d, 4d at 100 Hz, 2 kHz, 10 kHz, Crank-Nicolson with 200 steps
  per period: how finely the grid must resolve delta.

Usage: /usr/bin/python3 benchmarks/solver_accuracy.py   (about 1 min; writes benchmarks/out/solver_accuracy.json
and docs/img/solver_accuracy.png)
"""
import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, driver_options  # noqa: E402

from physics import pore_fluid_ref  # noqa: E402
from engines.native import porefluid_native as native  # noqa: E402
from physics.fluid import diffusivity  # noqa: E402
from physics.paper import PHI0  # noqa: E402

BETA, ETA, K, PHI = 1e-9, 1e-3, 1e-11, PHI0    # Table 1
D = diffusivity(K, BETA, ETA, PHI)
H = 0.48                                         # paper layer, 48 d
NX = 3                                           # uniform in x: a few columns suffice


def series(y, t, p_b, terms=400):
    return pore_fluid_ref.step_response_1d(y, t, H, D, p_b, terms)


def run(ny, dt, n_steps, theta, base):
    """Integrate n_steps with base(t_n) at the base row; returns final P column and wall seconds."""
    dy = H / (ny - 1)
    P = np.zeros((ny, NX))
    phi, k, src = np.full((ny, NX), PHI), np.full((ny, NX), K), np.zeros((ny, NX))
    t0 = time.perf_counter()
    for n in range(n_steps):
        P = native.theta_step(P, phi, k, src, base(n * dt), base((n + 1) * dt), BETA, ETA, dt, theta, 0.01, dy)
    return P[:, 0], time.perf_counter() - t0


def transient():
    ny = int(round(H / 0.02)) + 1
    t_end = 0.05 * H ** 2 / D
    y = np.linspace(0, H, ny)
    exact = series(y, t_end, 1e6)
    dt_stable = (H / (ny - 1)) ** 2 / (2 * D)
    rows = []
    for name, theta in (("backward_euler", 1.0), ("crank_nicolson", 0.5), ("explicit", 0.0)):
        for n in (5, 10, 20, 40, 80, 160, 320, 640):
            dt = t_end / n
            if theta == 0.0 and dt > dt_stable:
                continue
            P, sec = run(ny, dt, n, theta, lambda t: 1e6)
            rows.append(dict(scheme=name, dt=dt, steps=n, seconds=sec,
                             error=float(np.max(np.abs(P - exact)) / 1e6)))
    return rows, t_end, dt_stable


def periodic():
    rows = []
    for f in (100.0, 2000.0, 10000.0):
        w = 2 * np.pi * f
        kappa = np.sqrt(1j * w / D)
        delta = np.sqrt(2 * D / w)
        for dy in (0.01, 0.02, 0.04):
            ny = int(round(H / dy)) + 1
            y = np.linspace(0, H, ny)
            shape = np.cosh(kappa * (H - y)) / np.cosh(kappa * H)
            per = 200
            dt = 1 / f / per
            n_cycles = 6 if f > 500 else 3     # the slowest mode decays in ~ h^2/D = 4 ms
            dy_ = H / (ny - 1)
            P = np.zeros((ny, NX))
            phi, k, src = np.full((ny, NX), PHI), np.full((ny, NX), K), np.zeros((ny, NX))
            err = 0.0
            t_start = time.perf_counter()
            for n in range(n_cycles * per):
                t1 = (n + 1) * dt
                P = native.theta_step(P, phi, k, src, np.cos(w * n * dt), np.cos(w * t1), BETA, ETA, dt, 0.5,
                                      0.01, dy_)
                if n >= (n_cycles - 1) * per:
                    err = max(err, float(np.max(np.abs(P[:, 0] - np.real(shape * np.exp(1j * w * t1))))))
            rows.append(dict(f=f, delta=delta, dy=dy, cells_per_delta=delta / dy, error=err,
                             seconds=time.perf_counter() - t_start))
    return rows


def main():
    driver_options(sys.argv[1:], (), "solver_accuracy.py")
    tr, t_end, dt_stable = transient()
    pe = periodic()
    out = dict(D=D, h=H, t_end=t_end, explicit_dt_limit=dt_stable, transient=tr, periodic=pe)
    os.makedirs(os.path.join(ROOT, "benchmarks", "out"), exist_ok=True)
    with open(os.path.join(ROOT, "benchmarks", "out", "solver_accuracy.json"), "w") as f:
        json.dump(out, f, indent=1)
    for r in tr:
        print("transient %-15s dt/t_end = 1/%-4d error %.3e  %.4f s" % (r["scheme"], r["steps"], r["error"], r["seconds"]))
    for r in pe:
        print("periodic f = %6g Hz delta = %.3f m dy = %.2f m (%.1f cells/delta): error %.3e dP"
              % (r["f"], r["delta"], r["dy"], r["cells_per_delta"], r["error"]))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for name in ("backward_euler", "crank_nicolson", "explicit"):
        r = [x for x in tr if x["scheme"] == name]
        ax[0].loglog([x["seconds"] for x in r], [x["error"] for x in r], "o-", label=name)
    ax[0].set_xlabel("wall-clock [s]")
    ax[0].set_ylabel("max |P - P_exact| / P_b")
    ax[0].set_title("transient diffusion, h = 0.48 m, dy = 2 cm")
    ax[0].legend()
    for f in (100.0, 2000.0, 10000.0):
        r = [x for x in pe if x["f"] == f]
        ax[1].loglog([x["cells_per_delta"] for x in r], [x["error"] for x in r], "o-", label="%g Hz" % f)
    ax[1].set_xlabel("grid cells per skin depth delta")
    ax[1].set_ylabel("max error / dP (periodic state)")
    ax[1].set_title("periodic base forcing, CN, 200 steps/period")
    ax[1].legend()
    fig.tight_layout()
    os.makedirs(os.path.join(ROOT, "docs", "img"), exist_ok=True)
    fig.savefig(os.path.join(ROOT, "docs", "img", "solver_accuracy.png"), dpi=100)


if __name__ == "__main__":
    main()
