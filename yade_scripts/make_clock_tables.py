"""Write the clock study's yade-batch tables (docs/clocks.md; rows: analysis/clock_tables.py).

- configs/sweeps/clocks_lambda.table: steady sliding at imposed wall velocities, paper scale (lambda);
- configs/sweeps/clocks_zeta.table: velocity steps at h = 16-64 d (the momentum diffusion time zeta_v);
- configs/sweeps/margin_scan.table: the failure margin scan (study/margin_scan.py);
- configs/sweeps/clocks_steady.table: long steady sliding at h = 16-64 d from rest and from a linear profile;
- configs/sweeps/thickness_map.table: dry Protocol 1 at each h, loads by the study's rule from the dry
  thresholds of configs/sweeps/thickness_thresholds.table (h = 16, 24, 32, 64 d; a fixed table) and
  paper_thresholds.table (48 d), written once every one is measured;
- configs/sweeps/thickness_resonance.table: the same rows at the frequencies of the Mode III test
  (study/clock_tables.py RESONANCE_FREQS), read with the map's.

Usage: /usr/bin/python3 yade_scripts/make_clock_tables.py [margin=0.02]
Needs no YADE. Then: yade_scripts/sweep_status.py configs/sweeps/clocks_lambda.table (cost bound, lines left).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT, Option, driver_options  # noqa: E402

from study import clock_tables as ct  # noqa: E402
from study import margin_scan  # noqa: E402
from study import sweeps  # noqa: E402
from configs.tables import write_table  # noqa: E402
from configs import load_params  # noqa: E402
from physics.paper import PAIRS  # noqa: E402

OPTIONS = (Option("margin", float, 0.02, "sigma0 between the trough and the packing's threshold (the study's rule)"),)
SWEEPS = os.path.join(ROOT, "configs", "sweeps")
GENERATOR = "yade_scripts/make_clock_tables.py"


def main(argv):
    o = driver_options(argv, OPTIONS, "make_clock_tables.py")
    p = load_params([], {"preset": "paper"})
    print(write_table(os.path.join(SWEEPS, "clocks_lambda.table"), ct.lambda_rows(p),
                      "steady sliding at imposed wall velocities, inertial numbers %s, %g shear strain (lambda)"
                      % (list(ct.LAMBDA_INERTIAL), ct.LAMBDA_STRAIN), ROOT, GENERATOR))
    print(write_table(os.path.join(SWEEPS, "clocks_zeta.table"), ct.zeta_rows(p),
                      "velocity steps I = %g -> %g at h/d = %s; steps of %g (h/d)^2 t0 at h/d = %s (zeta_v)"
                      % (ct.STEP_INERTIAL + (list(ct.THICKNESSES), ct.ZETA_HALF_PER_D2, list(ct.ZETA_SCALED))),
                      ROOT, GENERATOR))
    print(write_table(os.path.join(SWEEPS, "clocks_steady.table"), ct.steady_rows(p),
                      "steady sliding at h/d = %s, I = %s, nu t/h^2 = %s by start (nu = %g d^2/t0) and >= %g strain, dry"
                      % (list(ct.THICKNESSES), list(ct.STEADY_INERTIAL), ct.STEADY_DIFFUSIONS, ct.NU_D2_PER_T0,
                         ct.STEADY_STRAIN),
                      ROOT, GENERATOR))
    thr, missing = ct.measured_thresholds()
    if missing:
        print("thickness_map.table not written: thresholds missing for %s" % "; ".join(missing))
        return
    print(write_table(os.path.join(SWEEPS, "margin_scan.table"), margin_scan.scan_rows(thr),
                      "dry Protocol 1, trough %s sigma0 from each packing's threshold and the literal load %s, %s Hz "
                      "at h/d, %g cycles, no stop rule (study/margin_scan.py)"
                      % (list(margin_scan.MARGINS), margin_scan.LITERAL, margin_scan.SCAN_FREQS,
                         margin_scan.SCAN_CYCLES), ROOT, GENERATOR))
    def keys(preset, f):
        return sweeps.study_duration_keys(preset, f, "dry_cyclic.toml", {}, ROOT, ct.PREP)
    rows = ct.map_rows(thr, keys, o.margin, PAIRS["i"])
    print(write_table(os.path.join(SWEEPS, "thickness_map.table"), rows,
                      "dry Protocol 1 at h/d = %s, trough %g sigma0 above each packing's threshold, amplitude %g"
                      % (list(ct.THICKNESSES), o.margin, PAIRS["i"]), ROOT, GENERATOR))
    rows = ct.map_rows(thr, keys, o.margin, PAIRS["i"], ct.RESONANCE_FREQS)
    print(write_table(os.path.join(SWEEPS, "thickness_resonance.table"), rows,
                      "the Mode III test: the map's rows at 1.14 f_res predicted per h, %s Hz (study/clock_tables.py "
                      "RESONANCE_FREQS)" % ct.RESONANCE_FREQS, ROOT, GENERATOR))


if __name__ == "__main__":
    main(sys.argv[1:])
