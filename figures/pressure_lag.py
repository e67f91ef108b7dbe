"""Markdown table: the pore pressure under the top wall lags the base during the wet threshold ramps; the
lag measured, against Table 1's estimate and against the lag of the grid's own storage and permeability
(physics/fluid.py ``ramp_lag``; docs/results.md, "Layer and thresholds", wet against dry).

Per wet threshold record (ramp_pressure), over the window WINDOW of its time to the first slip (after the
diffusive transient, before any slip): the measured lag P_base - P_top, the Table-1 estimate r h^2 / (2 D)
with D = k_mean / (beta phi0 eta), the lag of the recorded rows' porosity (Carman-Kozeny k per row, storage
beta phi), and with the skeleton's storage added (the rows' dilation over the window per pressure rise,
Eq. 6's compaction source: physics/fluid.py ``skeleton_storage``), which is what Eq. 6 holds.

Usage: /usr/bin/python3 figures/pressure_lag.py preset=paper
"""
import sys

import numpy as np

from common import figure_options, index, load, summarize  # noqa: E402
from engines.pore_fluid_ref import calibrated_k_c, carman_kozeny  # noqa: E402
from physics.fluid import ramp_lag, skeleton_storage  # noqa: E402

WINDOW = (0.25, 0.5)    # fractions of the time to the first slip: after ~3 diffusion times, well before it


def lags(attrs, s, prof, t_first):
    """(measured, Table 1, rows with beta phi, rows with beta phi + skeleton, skeleton over beta phi), the
    lags over sigma0, for one wet ramp: attrs, series, profiles of its record or run file."""
    c = attrs["config"]
    s0, beta, eta, k_mean = c["load.sigma0"], c["fluid.beta"], c["fluid.eta"], c["fluid.k_mean"]
    exponent = c.get("fluid.carman_kozeny_exponent", 2.0)
    ta, tb = (f * t_first for f in WINDOW)
    t = np.asarray(s["t"])
    m = (t >= ta) & (t <= tb)
    pb = np.asarray(s["P_base"])
    rate = float(np.polyfit(t[m], pb[m], 1)[0])        # [Pa/s] as run (a preset may scale time: small x 9)
    measured = float(np.mean(pb[m] - np.asarray(s["P_top"])[m]))
    tp = np.asarray(prof["t"])
    ia, ib = int(np.argmin(abs(tp - ta))), int(np.argmin(abs(tp - tb)))
    phi = np.asarray(prof["phi_grid"])[..., 0] if np.ndim(prof["phi_grid"]) == 3 else np.asarray(prof["phi_grid"])
    rows = 0.5 * (phi[ia] + phi[ib])
    dy = float(np.mean(np.asarray(prof["grid_dy"])[ia:ib + 1]))
    h = dy * (rows.size - 1)
    k = carman_kozeny(rows, calibrated_k_c(k_mean, attrs["phi0"], exponent), exponent)
    dP = rate * (tp[ib] - tp[ia])
    skeleton = skeleton_storage(phi[ia], phi[ib], dP)
    table1 = rate * h ** 2 * beta * attrs["phi0"] * eta / (2 * k_mean)
    return (measured / s0, table1 / s0, ramp_lag(beta * rows, k, dy, rate, eta) / s0,
            ramp_lag(beta * rows + skeleton, k, dy, rate, eta) / s0, float(np.mean(skeleton) / np.mean(beta * rows)))


def main(preset):
    runs = [(p, c) for p, c in index(preset) if c["forcing.kind"] == "ramp_pressure"
            and c["forcing.rate_over_sigma0"] > 0]
    print("| preparation | packing | rate [σ0/s] | window [s] | measured lag [σ0] | Table 1 | rows, β φ | "
          "rows, β φ + skeleton | skeleton / β φ |")
    print("|---|---|---|---|---|---|---|---|---|")
    for path, c in sorted(runs, key=lambda r: (r[1]["prep.kind"], r[1]["forcing.rate_over_sigma0"], r[1]["layer.seed"])):
        attrs, s, prof = load(path)
        t_first = summarize(attrs, s, prof).get("t_fail")
        if not t_first or "phi_grid" not in prof:
            continue
        row = lags(attrs, s, prof, t_first)
        print("| %s | %d | %g | %.3f-%.3f | %.4f | %.4f | %.4f | %.4f | %.2f |" % (
            c["prep.kind"], c["layer.seed"], c["forcing.rate_over_sigma0"], WINDOW[0] * t_first, WINDOW[1] * t_first,
            *row))


if __name__ == "__main__":
    main(figure_options(sys.argv[1:], "pressure_lag").preset)
