"""Markdown table: the pore pressure under the top wall lags the base during the wet threshold ramps; the
lag measured, against Table 1's estimate and against the lag of the grid's own storage and permeability
(physics/fluid.py ``ramp_lag``; docs/results.md, "Layer and thresholds", wet against dry).

Per wet threshold record (ramp_pressure), over the window WINDOW of its time to the first slip (after the
diffusive transient, before any slip): the measured lag P_base - P_top, the Table-1 estimate r h^2 / (2 D)
with D = k_mean / (beta phi0 eta), the lag of the recorded rows' porosity (Carman-Kozeny k per row, storage
beta phi), and with the skeleton's storage added (the rows' dilation over the window per pressure rise,
Eq. 6's compaction source: physics/fluid.py ``skeleton_storage``), which is what Eq. 6 holds; then σ'n at
the onset of continuous sliding reckoned with the base, the mean and the top pore pressure, beside the
dry ramp's of the same packing.

A second table reads the wet cyclic runs: the share of the base's swing that reaches the top, P_top/P_base
at the forcing frequency (modulus and phase over the whole cycles after the start), against a column of
Table 1's diffusivity (physics/fluid.py ``column_response``), and the storage S/(beta phi) that would give
the measured modulus, and the measured phase, each alone (one diffusivity explains both only if they agree),
and the complex storage that gives both (its imaginary part: a skeleton whose dilation lags the pressure).

Usage: /usr/bin/python3 figures/pressure_lag.py preset=paper
"""
import cmath
import sys

import numpy as np
from scipy.optimize import fsolve

from common import figure_options, index, load, summarize  # noqa: E402
from analysis.cycles import harmonic_ratio  # noqa: E402
from catalog.naming import LATE_DEFAULTS  # noqa: E402
from physics.pore_fluid_ref import calibrated_k_c, carman_kozeny  # noqa: E402
from physics.fluid import column_response, diffusivity, ramp_lag, skeleton_storage  # noqa: E402

WINDOW = (0.25, 0.5)    # fractions of the time to the first slip: after ~3 diffusion times, well before it
MIN_SAMPLES_PER_PERIOD = 10   # a cyclic record's series resolve the forcing frequency (records: <= 1200 rows)
STORAGE_RANGE = (0.05, 50.0)  # S / (beta phi) searched for the storage that fits a cyclic run


def lags(attrs, s, prof, t_first):
    """(measured, Table 1, rows with beta phi, rows with beta phi + skeleton, skeleton over beta phi), the
    lags over sigma0, for one wet ramp: attrs, series, profiles of its record or run file."""
    c = attrs["config"]
    s0, beta, eta, k_mean = c["load.sigma0"], c["fluid.beta"], c["fluid.eta"], c["fluid.k_mean"]
    key = "fluid.carman_kozeny_exponent"
    exponent = c.get(key, LATE_DEFAULTS[key])                  # records made before the key existed
    ta, tb = (f * t_first for f in WINDOW)
    t = np.asarray(s["t"])
    m = (t >= ta) & (t <= tb)
    pb = np.asarray(s["P_base"])
    rate = float(np.polyfit(t[m], pb[m], 1)[0])        # [Pa/s] as run (a preset may scale time: small x 9)
    measured = float(np.mean(pb[m] - np.asarray(s["P_top"])[m]))
    tp = np.asarray(prof["t"])
    ia, ib = int(np.argmin(abs(tp - ta))), int(np.argmin(abs(tp - tb)))
    phi = np.asarray(prof["phi_grid"])
    phi = phi.mean(axis=-1) if phi.ndim == 3 else phi            # row means (a record keeps them; a run file: x)
    rows = 0.5 * (phi[ia] + phi[ib])
    dy = float(np.mean(np.asarray(prof["grid_dy"])[ia:ib + 1]))
    h = dy * (rows.size - 1)
    k = carman_kozeny(rows, calibrated_k_c(k_mean, attrs["phi0"], exponent), exponent)
    dP = rate * (tp[ib] - tp[ia])
    skeleton = skeleton_storage(phi[ia], phi[ib], dP)
    table1 = rate * h ** 2 / (2 * diffusivity(k_mean, beta, eta, attrs["phi0"]))     # Table 1's r h^2 / (2 D)
    return (measured / s0, table1 / s0, ramp_lag(beta * rows, k, dy, rate, eta) / s0,
            ramp_lag(beta * rows + skeleton, k, dy, rate, eta) / s0, float(np.mean(skeleton) / np.mean(beta * rows)))


def at_sliding(attrs, s, sliding):
    """σ'n/σ0 at the wet ramp's onset of continuous sliding (``sliding``: σ0 - P_base then, its summary's),
    reckoned with the base, the layer's mean and the top pore pressure."""
    s0 = attrs["config"]["load.sigma0"]
    sig = np.asarray(s["sigma_n"])
    i = int(np.argmin(abs((sig - np.asarray(s["P_base"])) / s0 - sliding)))     # P_base rises monotonically
    return tuple(float(sig[i] - s[k][i]) / s0 for k in ("P_base", "P_mean", "P_top"))


def penetration(attrs, s):
    """(complex P_top / P_base at the forcing frequency over the whole cycles after the start, cycles used),
    or None when the series hold fewer than MIN_SAMPLES_PER_PERIOD samples a period."""
    ratio, n = harmonic_ratio(s["t"], s["P_top"], s["P_base"], attrs["period"], attrs["ramp_time"],
                              MIN_SAMPLES_PER_PERIOD)
    return None if np.isnan(ratio) else (ratio, n)


def _column(attrs):
    """(omega [rad/s], h0 [m], Table 1's diffusivity D [m2/s]) of a cyclic run's column."""
    c = attrs["config"]
    return (2 * np.pi / attrs["period"], attrs["h0"],
            diffusivity(c["fluid.k_mean"], c["fluid.beta"], c["fluid.eta"], attrs["phi0"]))


def storage_fits(ratio, attrs):
    """(S/(beta phi0) giving the modulus of ratio, giving its phase lag; NaN where none in STORAGE_RANGE) for
    a column of the layer's h0 and Table 1's k, eta, beta (physics/fluid.py column_response). The model's
    modulus falls and its lag grows with S: each is read at its first crossing on a fine grid of S, the
    lag unwrapped (a measured phase above 0 is a lag past pi)."""
    w, h, d1 = _column(attrs)
    x = np.geomspace(*STORAGE_RANGE, 4000)
    model = column_response(w, h, d1 / x)
    lag = -np.unwrap(np.angle(model))
    measured_lag = -cmath.phase(ratio) % (2 * np.pi)

    def first(curve, target):
        i = np.nonzero(np.diff(np.sign(curve - target)))[0]
        return float(x[i[0]]) if i.size else float("nan")
    return first(abs(model), abs(ratio)), first(lag, measured_lag)


def complex_storage(ratio, attrs, guess=(2.0, -0.5)):
    """Complex S/(beta phi0) for which the column (physics/fluid.py column_response, the layer's h0, Table 1's
    k, eta, beta) gives ratio exactly, modulus and phase both: S' stores, -S'' (> 0) is a skeleton whose
    dilation lags the pressure (a loss). NaN if no root is found near ``guess``."""
    w, h, d1 = _column(attrs)

    def g(v):
        z = column_response(w, h, d1 / complex(v[0], v[1])) - ratio
        return [z.real, z.imag]
    v, info, ok, _ = fsolve(g, guess, full_output=True)
    return complex(v[0], v[1]) if ok == 1 and abs(complex(*g(v))) < 1e-6 * abs(ratio) else complex(np.nan, np.nan)


def cyclic_table(runs):
    """Print the second table (module docstring) for the wet cyclic runs among runs."""
    print("\n| pair | f [Hz] | packing | mode | cycles | |P_top/P_base| | phase [rad] | Table 1: modulus | phase "
          "| S/βφ from the modulus | from the phase | complex S/βφ from both |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    wet = [(p, c) for p, c in runs if c["forcing.kind"] == "cyclic_pressure" and c["load.tau_over_sigma0"] > 0]
    for path, c in sorted(wet, key=lambda r: (-r[1]["forcing.amplitude_over_sigma0"], r[1]["forcing.frequency"],
                                              r[1]["layer.seed"])):
        attrs, s, prof = load(path)
        got = penetration(attrs, s)
        if got is None:
            continue
        ratio, n = got
        table1 = column_response(*_column(attrs))
        both = complex_storage(ratio, attrs)
        print("| %s | %g | %d | %s | %d | %.3f | %+.2f | %.3f | %+.2f | %.2f | %.2f | %.2f %+.2fi |" % (
            "i" if c["forcing.amplitude_over_sigma0"] > 0.06 else "ii", c["forcing.frequency"], c["layer.seed"],
            summarize(attrs, s, prof)["mode"], n, abs(ratio), cmath.phase(ratio), abs(table1),
            cmath.phase(table1), *storage_fits(ratio, attrs), both.real, both.imag))


def _key(c):
    return c["prep.kind"], c["layer.seed"], c["forcing.rate_over_sigma0"], c["preset"]


def main(preset):
    runs = index(preset)
    wet = [(p, c) for p, c in runs if c["forcing.kind"] == "ramp_pressure" and c["forcing.rate_over_sigma0"] > 0]
    dry = {_key(c): p for p, c in runs if c["forcing.kind"] == "ramp_sigma"}
    print("| preparation | packing | rate [σ0/s] | window [s] | measured lag [σ0] | Table 1 | rows, β φ | "
          "rows, β φ + skeleton | skeleton / β φ | σ'n at sliding: by P_base / P_mean / P_top | dry |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for path, c in sorted(wet, key=lambda r: (r[1]["prep.kind"], r[1]["forcing.rate_over_sigma0"], r[1]["layer.seed"])):
        attrs, s, prof = load(path)
        m = summarize(attrs, s, prof)
        if not m.get("t_fail") or "phi_grid" not in prof:
            continue
        row = lags(attrs, s, prof, m["t_fail"])
        slid = at_sliding(attrs, s, m["sliding"]) if m.get("sliding") == m.get("sliding") and m.get("sliding") else None
        d = dry.get(_key(c))
        dry_sliding = summarize(*load(d)).get("sliding") if d else None
        print("| %s | %d | %g | %.3f-%.3f | %.4f | %.4f | %.4f | %.4f | %.2f | %s | %s |" % (
            c["prep.kind"], c["layer.seed"], c["forcing.rate_over_sigma0"], WINDOW[0] * m["t_fail"],
            WINDOW[1] * m["t_fail"], *row, "%.3f / %.3f / %.3f" % slid if slid else "-",
            "%.3f" % dry_sliding if dry_sliding else "-"))
    cyclic_table(runs)


if __name__ == "__main__":
    main(figure_options(sys.argv[1:], "pressure_lag").preset)
