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

Usage: /usr/bin/python3 yade_scripts/pressure_lag.py preset=paper
"""
import os
import cmath
import sys


sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import PRESET, driver_options  # noqa: E402
from study.draws import index, load, summarize  # noqa: E402
from analysis.pressure_lag import (WINDOW, at_sliding, complex_storage, lags, penetration, storage_fits,  # noqa: E402
                                   table1_column)
from physics.fluid import column_response  # noqa: E402
from physics.forcing import DRY_RAMP, WET_CYCLE, WET_RAMP  # noqa: E402


def cyclic_table(runs):
    """Print the second table (module docstring) for the wet cyclic runs among runs."""
    print("\n| pair | f [Hz] | packing | mode | cycles | |P_top/P_base| | phase [rad] | Table 1: modulus | phase "
          "| S/βφ from the modulus | from the phase | complex S/βφ from both |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    wet = [d for d in runs if d.p.forcing.kind == WET_CYCLE and d.p.load.tau_over_sigma0 > 0]
    for d in sorted(wet, key=lambda r: (-r.p.forcing.amplitude_over_sigma0, r.p.forcing.frequency, r.p.layer.seed)):
        path, c = d.path, d.p
        attrs, s, prof = load(path)
        got = penetration(attrs, s)
        if got is None:
            continue
        ratio, n = got
        table1 = column_response(*table1_column(attrs))
        both = complex_storage(ratio, attrs)
        print("| %s | %g | %d | %s | %d | %.3f | %+.2f | %.3f | %+.2f | %.2f | %.2f | %.2f %+.2fi |" % (
            "i" if c.forcing.amplitude_over_sigma0 > 0.06 else "ii", c.forcing.frequency, c.layer.seed,
            summarize(attrs, s, prof)["mode"], n, abs(ratio), cmath.phase(ratio), abs(table1),
            cmath.phase(table1), *storage_fits(ratio, attrs), both.real, both.imag))


def _key(c):
    return c.prep.kind, c.layer.seed, c.forcing.rate_over_sigma0, c.preset


def main(preset):
    runs = index(preset)
    wet = [d for d in runs if d.p.forcing.kind == WET_RAMP and d.p.forcing.rate_over_sigma0 > 0]
    dry = {_key(d.p): d.path for d in runs if d.p.forcing.kind == DRY_RAMP}
    print("| preparation | packing | rate [σ0/s] | window [s] | measured lag [σ0] | Table 1 | rows, β φ | "
          "rows, β φ + skeleton | skeleton / β φ | σ'n at sliding: by P_base / P_mean / P_top | dry |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for d in sorted(wet, key=lambda r: (r.p.prep.kind, r.p.forcing.rate_over_sigma0, r.p.layer.seed)):
        path, c = d.path, d.p
        attrs, s, prof = load(path)
        m = summarize(attrs, s, prof)
        if not m.get("t_fail") or "phi_grid" not in prof:
            continue
        row = lags(attrs, s, prof, m["t_fail"])
        slid = at_sliding(attrs, s, m["sliding"]) if m.get("sliding") == m.get("sliding") and m.get("sliding") else None
        d = dry.get(_key(c))
        dry_sliding = summarize(*load(d)).get("sliding") if d else None
        print("| %s | %d | %g | %.3f-%.3f | %.4f | %.4f | %.4f | %.4f | %.2f | %s | %s |" % (
            c.prep.kind, c.layer.seed, c.forcing.rate_over_sigma0, WINDOW[0] * m["t_fail"],
            WINDOW[1] * m["t_fail"], *row, "%.3f / %.3f / %.3f" % slid if slid else "-",
            "%.3f" % dry_sliding if dry_sliding else "-"))
    cyclic_table(runs)


if __name__ == "__main__":
    main(driver_options(sys.argv[1:], (PRESET,), "pressure_lag").preset)
