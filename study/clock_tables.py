"""Rows of the clock study's tables (docs/clocks.md): the layer's own times measured, and the thickness series.

- ``lambda_rows``: steady sliding at an imposed wall velocity (configs/dry_velocity.toml, wet_velocity.toml) at
  paper scale, the shear rates ``LAMBDA_INERTIAL`` in inertial number I = gamma_dot d / sqrt(sigma'_n/rho_s), each
  run long enough for ``LAMBDA_STRAIN`` of shear strain: mu(gamma_dot) = tau/sigma'_n against mu_k + lambda
  gamma_dot (paper Eq. 16, Table 1).
- ``zeta_rows``: the same sliding at ``STEP_INERTIAL[0]``, then ``ZETA_HALVES`` steps between it and ``STEP_INERTIAL[1]``
  after ``STEP_STRAIN``, at every thickness of ``THICKNESSES``: the stacked relaxation of the velocity profile
  gives the momentum diffusion time zeta_v.
- ``map_rows``: the thickness series of the map (dry Protocol 1, no frequency scaling),
  loads by the study's rule from each packing's own threshold (analysis.thresholds), ``MAP_FREQS`` at each h.

A wall velocity / V* for a shear rate is I sqrt(sigma'_n/rho_s) h / V*: the same I at every h is the same shear
rate, so the rate-dependent friction the relaxation probes is the same. Pure: no YADE.
"""
import math
import os

from analysis.thresholds import thresholds_of
from store import records
from store.runfile import read_run
from study.entries import entries
from configs import ROOT

__all__ = ["THICKNESSES", "PRESET_OF_H", "LAMBDA_INERTIAL", "LAMBDA_STRAIN", "STEP_INERTIAL", "STEP_STRAIN",
           "ZETA_HALVES", "ZETA_SCALED", "ZETA_SCALED_HALVES", "zeta_half_t0", "MAP_FREQS", "RESONANCE_FREQS", "velocity_over_vstar", "lambda_rows", "lambda_check", "REBOUND_INERTIAL", "LAMBDA_CHECKS", "zeta_rows", "steady_t0", "steady_rows", "map_rows", "measured_thresholds"]

THICKNESSES = (16, 24, 32, 48, 64)                         # h/d of the series (issue: 16, 24, 32, 48, 64 d)
PRESET_OF_H = {16: "h16", 24: "h24", 32: "h32", 48: "paper", 64: "h64"}   # configs/presets.toml
LAMBDA_INERTIAL = (3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1)    # I of the steady-sliding runs (issue: 3e-4 to 1e-1)
LAMBDA_STRAIN = 1.5        # shear strain of each run: the start's dilation transient is over by ~0.5 (docs/clocks.md)
LAMBDA_PACKINGS = (1, 2, 3)                                 # dry; the wet runs on the first
SLOW_I, SLOW_DT = 3e-3, 0.3    # up to this I, dt = 0.3 t_crit (gentle contacts, as the cyclic runs up to 10 Hz:
#                                docs/choices.md "time step"); faster runs keep base.toml's 0.15, and one row checks it
REBOUND_INERTIAL = (3e-2, 1e-1)   # the rates where GranFrix's mu rises above this code's (docs/clocks.md, "GranFrix"),
#   run again with grains.restitution_match = "rebound": whether the damping match (docs/contact_law.md) is why
LAMBDA_CHECKS = {"dt0.15": "dt 0.15", "rebound": "rebound-matched damping"}   # row suffix: check, not in the fit
STEP_INERTIAL = (3e-3, 1e-2)   # I before and after the velocity step (the lambda range's middle)
STEP_STRAIN = 1.0              # shear strain of steady sliding before the step
ZETA_HALVES = 6                # steps up and down after the steady sliding (forcing.velocity_period_t0), stacked
ZETA_HALF_MIN_T0, ZETA_HALF_PER_D2 = 4000.0, 6.0   # each step lasts max(4000, 6 (h/d)^2) t0: >= 4-6 relaxation
#   times if tau1 grows as h^2 from the 500-800 t0 a single step gave at 16-24 d (docs/clocks.md), and the fit's
#   offset (analysis/clocks.py _fit) takes what a shorter span leaves
ZETA_PACKINGS = (1, 2)
ZETA_SCALED = {16: (1, 2, 3), 24: (1, 2, 3), 32: (1, 2, 3), 48: (1, 2, 3)}
#   h/d and packings of the rows for the phase-lag reading (analysis/clocks.py periodic_lag; docs/clocks.md): steps
#   of ZETA_HALF_PER_D2 (h/d)^2 t0 with no floor (the same omega zeta_v at every h if zeta_v ~ h^2; the floor
#   broke it at 16-24 d), ZETA_SCALED_HALVES of them; 64 d keeps the first design's 3 periods (8 would cost
#   ~2.5 CPU-h a run)
ZETA_SCALED_HALVES = 16        # 8 periods: the lag's interval is over periods (3 left it wide: docs/clocks.md)
ZETA_SAMPLE_T0 = 4.0           # a sample every 4 t0, a profile every 20 t0 after (and before) the step
ZETA_PROFILE_EVERY = 5
MAP_FREQS = {16: (100, 500, 1000, 2000, 5000, 10000), 24: (100, 500, 1000, 2000, 5000, 10000),
             32: (30, 100, 500, 1000, 2000, 5000), 48: (10, 30, 100, 500, 1000, 5000),
             64: (10, 30, 100, 500, 1000, 2000)}
# Hz at each h/d: a common grid 30 Hz - 5 kHz shifted with h so that each set brackets both candidate clocks of
# the response minimum and of the Mode III onset at that h: the paper's zeta_v (25 Hz at 48 d, x (48/h)^2) and
# the quarter-wave resonance (970 Hz at 48 d, x 48/h; docs/results.md "Mode III"); 48 d uses the paper study's
# frequencies, so that its records are those cells' draws
RESONANCE_FREQS = {16: (3000,), 32: (1500,), 64: (750,)}
# Hz: the Mode III test. Mode III came where the map's frequency lay just above the measured quarter-wave
# resonance (f / f_res = 1.14 at 24 d, 2 kHz, and at 48 d, 1 kHz: 3 of 3 draws each; docs/clocks.md, "The wave
# clock"), and not at 32 d, whose 1 and 2 kHz lie at 0.72 and 1.45 f_res, nor at 2-6 f_res at 24 and 48 d
# (5 and 10 kHz at 24 d: 3 I each; 5 kHz at 48 d: I); at 16 d one draw of three was Mode III at each of 2, 5 and
# 10 kHz (0.8, 2 and 4 f_res). So the prediction, written before these rows ran: Mode III at f = 1.14 f_res, with f_res = 880 Hz x 48/h (the 48 d
# mean; f_res ~ h^-0.98): 3.0 kHz at 16 d (where 2 kHz, 0.8 f_res, gave 1 of 3), 1.5 kHz at 32 d, 750 Hz at 64 d
MAP_PACKINGS = (1, 2, 3)
STEADY_INERTIAL = (1e-3, 3e-3, 1e-2, 3e-2, 1e-1)   # I of the steady-rheology runs (issue: >= 5 rates, 1e-3 to 1e-1)
NU_D2_PER_T0 = 0.046   # momentum diffusivity nu [d^2/t0] the run lengths are planned with: (dmu/dI) d^2/t_i of the
#   short-window mu(I) runs, h^2/nu ~ 5e4 t0 at 48 d (docs/clocks.md, "Steady sliding"); the steady rule, not this,
#   decides from each run's profiles whether and where it is steady
STEADY_DIFFUSIONS = {"rest": 1.5, "linear": 0.75}   # nu t / h^2 of a run by its start (forcing.velocity_start):
#   from rest the start-up takes ~0.5 and leaves >= 1 for the window; the linear start skips it
STEADY_STRAIN = 2.0    # and at least this shear strain: mu's autocorrelation time at I = 1e-3 is 150-400 t0 at 16 d
#   (~0.005 strain), so a block of 2 autocorrelation times is ~0.01 strain and 2 strain hold >= 100 of them
STEADY_STARTS = {16: {"rest": (1, 2, 3), "linear": (1, 2, 3)}, 24: {"rest": (1, 2, 3), "linear": (1, 2, 3)},
                 32: {"rest": (1, 2, 3), "linear": (1, 2, 3)}, 48: {"rest": (1,), "linear": (1, 2, 3)},
                 64: {"linear": (1, 2, 3)}}
#   packings of each start at h/d: the linear start everywhere; from rest, the comparison, at 48 d on one packing
#   and not at 64 d (from rest those cost ~1 and ~2.5 CPU-h more of the clocks' 10)
STEADY_SAMPLES, STEADY_PROFILE_EVERY = 4000, 8   # series samples a run (>= 2 t0 apart) and a profile every 8 of them
PREP = "configs/prep/granfrix.toml"
SWEEPS = os.path.join(ROOT, "configs", "sweeps")
SIGMA_EFF = 0.75   # sigma'_n/sigma0 of the velocity runs: configs/dry_velocity.toml's mean, 1 - wet_velocity.toml's P0


def velocity_over_vstar(inertial, h_over_d, sigma_eff_over_sigma0, p):
    """Wall velocity / V* of a uniform shear at inertial number I over a layer h_over_d thick (Params p for
    sigma0, rho_s, d, V*): gamma_dot = I sqrt(sigma'_n/rho_s)/d, V = gamma_dot h."""
    rate = inertial * math.sqrt(sigma_eff_over_sigma0 * p.load.sigma0 / p.grains.rho_s) / p.d
    return rate * h_over_d * p.d / p.vstar


def _velocity_row(p, h, inertial, strain, proto, seed, tag, extra=None):
    v = velocity_over_vstar(inertial, h, SIGMA_EFF, p)
    row = {"description": tag, "config": "configs/%s,%s" % (proto, PREP), "preset": PRESET_OF_H[h],
           "layer.seed": seed, "forcing.velocity_over_vstar": float("%.4g" % v),
           "forcing.duration": float("%.4g" % (strain * h / v * p.t0)),
           "numerics.dt_over_tcrit": SLOW_DT if inertial <= SLOW_I else 0.15}
    row["grains.restitution_match"] = p.grains.restitution_match   # the damping check's column: the base's value
    row.update(extra or {})
    return row


def lambda_rows(p):
    """Steady sliding at paper scale (h = 48 d): dry on LAMBDA_PACKINGS, wet on the first, every LAMBDA_INERTIAL;
    one dry row at SLOW_I with the faster runs' step checks SLOW_DT. p: Params of any preset (for the scales)."""
    rows = []
    for proto, packs in (("dry_velocity.toml", LAMBDA_PACKINGS), ("wet_velocity.toml", LAMBDA_PACKINGS[:1])):
        for seed in packs:
            for i in LAMBDA_INERTIAL:
                rows.append(_velocity_row(p, 48, i, LAMBDA_STRAIN, proto, seed,
                                          "lambda_%s_s%d_I%g" % (proto.split("_")[0], seed, i)))
    rows.append(_velocity_row(p, 48, SLOW_I, LAMBDA_STRAIN, "dry_velocity.toml", LAMBDA_PACKINGS[0],
                              "lambda_dry_s%d_I%g_dt0.15" % (LAMBDA_PACKINGS[0], SLOW_I),
                              {"numerics.dt_over_tcrit": 0.15}))
    for seed in LAMBDA_PACKINGS:
        for i in REBOUND_INERTIAL:
            rows.append(_velocity_row(p, 48, i, LAMBDA_STRAIN, "dry_velocity.toml", seed,
                                      "lambda_dry_s%d_I%g_rebound" % (seed, i), {"grains.restitution_match": "rebound"}))
    return rows


def lambda_check(description):
    """The check a clocks_lambda.table row is (LAMBDA_CHECKS' label), or "" for a row of the fit."""
    return next((label for tag, label in LAMBDA_CHECKS.items() if description.endswith("_" + tag)), "")


def zeta_half_t0(h):
    """t0 each velocity step of the zeta_v runs lasts at h/d (ZETA_HALF_MIN_T0, ZETA_HALF_PER_D2)."""
    return max(ZETA_HALF_MIN_T0, ZETA_HALF_PER_D2 * h ** 2)


def _zeta_row(p, h, seed, half, halves, tag):
    v1 = velocity_over_vstar(STEP_INERTIAL[0], h, SIGMA_EFF, p)
    v2 = velocity_over_vstar(STEP_INERTIAL[1], h, SIGMA_EFF, p)
    t_step = STEP_STRAIN * h / v1                                   # t0
    return {"description": tag, "config": "configs/dry_velocity.toml,%s" % PREP,
            "preset": PRESET_OF_H[h], "layer.seed": seed,
            "forcing.velocity_over_vstar": float("%.4g" % v1),
            "forcing.velocity_after_over_vstar": float("%.4g" % v2),
            "forcing.velocity_step_t0": float("%.5g" % t_step),
            "forcing.velocity_period_t0": 2 * half,
            "forcing.duration": float("%.4g" % ((t_step + halves * half) * p.t0 + 1000 * p.t0)),
            "output.min_sample_t0": ZETA_SAMPLE_T0, "output.profile_every": ZETA_PROFILE_EVERY,
            "numerics.dt_over_tcrit": 0.15}


def zeta_rows(p):
    """Velocity steps at every THICKNESSES on ZETA_PACKINGS (dry): STEP_STRAIN at STEP_INERTIAL[0], then
    ZETA_HALVES steps of zeta_half_t0 between the two rates, densely profiled; then the ZETA_SCALED rows."""
    rows = [_zeta_row(p, h, seed, zeta_half_t0(h), ZETA_HALVES, "zeta_h%d_s%d" % (h, seed))
            for h in THICKNESSES for seed in ZETA_PACKINGS]
    for h, seeds in ZETA_SCALED.items():
        half = ZETA_HALF_PER_D2 * h ** 2
        rows += [_zeta_row(p, h, seed, half, ZETA_SCALED_HALVES, "zeta_h%d_s%d_P%g" % (h, seed, 2 * half))
                 for seed in seeds]
    return rows


def steady_t0(h, start, v_over_vstar):
    """Length [t0] of a steady-rheology run at h/d started ``start`` with the wall at v_over_vstar V*: the longer of
    STEADY_DIFFUSIONS[start] h^2/nu and STEADY_STRAIN of shear strain (gamma_dot = V/h)."""
    return max(STEADY_DIFFUSIONS[start] * h ** 2 / NU_D2_PER_T0, STEADY_STRAIN * h / v_over_vstar)


def steady_rows(p):
    """Steady sliding at every THICKNESSES and STEADY_INERTIAL, from each start on the packings of STEADY_STARTS
    (dry, configs/dry_velocity.toml), each run steady_t0 long (the diffusion or the strain, the longer): mu(I), lambda and dmu/dgamma_dot per h, read where
    the steady rule (analysis/steady.py) passes."""
    rows = []
    for h in THICKNESSES:
        for start, seeds in STEADY_STARTS[h].items():
            for seed in seeds:
                for i in STEADY_INERTIAL:
                    v = velocity_over_vstar(i, h, SIGMA_EFF, p)
                    t_run = steady_t0(h, start, float("%.4g" % v))
                    rows.append({"description": "steady_h%d_s%d_I%g_%s" % (h, seed, i, start),
                                 "config": "configs/dry_velocity.toml,%s" % PREP, "preset": PRESET_OF_H[h],
                                 "layer.seed": seed, "forcing.velocity_over_vstar": float("%.4g" % v),
                                 "forcing.velocity_start": start,
                                 "forcing.duration": float("%.4g" % (t_run * p.t0)),
                                 "output.min_sample_t0": float("%.3g" % max(2.0, t_run / STEADY_SAMPLES)),
                                 "output.profile_every": STEADY_PROFILE_EVERY,
                                 "numerics.dt_over_tcrit": SLOW_DT if i <= SLOW_I else 0.15})
    return rows


def map_rows(thresholds, duration_keys, margin, amplitude, freqs=None):
    """The thickness series' map: dry Protocol 1 at freqs[h] (default MAP_FREQS; RESONANCE_FREQS for the
    Mode III test) on MAP_PACKINGS, loads by the study's rule (trough ``margin`` above the packing's
    continuous-sliding threshold, amplitude ``amplitude``). thresholds: {(h, seed): sigma'/sigma0};
    duration_keys(preset, f) -> the study's duration and step keys."""
    freqs = MAP_FREQS if freqs is None else freqs
    rows = []
    for h in (h for h in THICKNESSES if h in freqs):
        preset = PRESET_OF_H[h]
        for seed in MAP_PACKINGS:
            thr = thresholds[(h, seed)]
            for f in freqs[h]:
                row = {"description": "dry_s%d_r0_f%g" % (seed, f) if h == 48 else "h%d_dry_s%d_f%g" % (h, seed, f),
                       "config": "configs/dry_cyclic.toml,%s" % PREP, "preset": preset,
                       "forcing.mean_over_sigma0": round(thr + margin + amplitude, 4),
                       "forcing.amplitude_over_sigma0": amplitude, "layer.seed": seed, "start.replicate": 0,
                       "forcing.failure_threshold_over_sigma0": round(thr, 4)}
                row.update(duration_keys(preset, f))
                rows.append(row)
    return rows


def measured_thresholds():
    """{(h/d, seed): continuous-sliding sigma'/sigma0} of the series' dry ramps and the paper study's, and the
    rows still missing."""
    out, missing = {}, []
    for table in ("thickness_thresholds.table", "paper_thresholds.table"):
        for e in entries([os.path.join(SWEEPS, table)], ROOT):
            if e.p.wet or "granfrix" not in e.row.get("config", "") or e.p.layer.seed not in MAP_PACKINGS:
                continue
            src = e.source()
            thr = None
            if src is not None:
                attrs, s, _ = records.read_record(src) if src == e.record else read_run(src)
                thr = thresholds_of(attrs, s)["sliding"]
            if thr is None:
                missing.append("%s (%s)" % (e.description, e.status))
            else:
                out[(int(round(e.p.layer.h_over_d)), e.p.layer.seed)] = thr
    return out, missing
