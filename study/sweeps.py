"""The rows of a preset's study tables, with each packing's loads set from its own thresholds (the library of
yade_scripts/make_sweeps.py, which writes them; no YADE).

Thresholds: the quasi-static runs of configs/sweeps/<preset>_thresholds.table (dry lowering of sigma_n,
wet raising of P), read from their results records (or complete run files), by the onset of
*continuous sliding* (analysis/thresholds.py; docs/choices.md "which threshold sets the loads": at the
paper scale the paper's "~70 % of strength" is the onset of continuous sliding, the first slip comes
earlier and arrests). Loads (docs/choices.md, "loading against the measured threshold"): the paper's
amplitudes, dP = dsigma_n = 0.07 sigma0 (pair i) and 0.05 (pair ii), and the peak load ``margin`` (0.02
sigma0) short of the packing's threshold: dry trough sigma_n = sigma'_slide(dry) + margin, wet peak
P0 + dP = 1 - sigma'_slide(wet) - margin. Every row names its packing (layer.seed, prep) and replicate.

Frequencies: the paper's 0.5 Hz - 10 kHz (Sec. 2.2). Durations (docs/choices.md, "durations"): 4 cycles
up to 10 Hz (the stop rule ends a failing run 2 cycles after its onset), 10 cycles at 30-200 Hz, and
``HIGH_F_T0`` = 1e5 t0 from 500 Hz (Mode III appears "after many cycles", paper Fig. 3D). Rows whose period
would be under ``STEPS_PER_PERIOD`` DEM steps get a smaller numerics.dt_over_tcrit; rows up to ``LOW_F_HZ``
run at ``LOW_F_DT`` = 0.3 t_crit (docs/choices.md, "time step": the dt check found its outcome statistics
those of 0.075 t_crit).
Replicates: at ``REPLICATE_FREQS`` (dry and wet pair i) the other packings and perturbed draws of the main
packing (start.replicate, engines/start.py).
"""
import os

from analysis.thresholds import thresholds_of
from store import records
from store.runfile import read_run
from study.entries import entries
from configs import ROOT, ConfigError, load_params
from configs.params import base_value
from physics.paper import FREQUENCIES as FREQS, PAIRS   # Hz; Delta P / sigma0 of pairs i, ii


HIGH_F_T0 = 1.0e5                        # t0 of the runs from 500 Hz
STEPS_PER_PERIOD = 60                    # > the refused 50 (configs/params.py MIN_STEPS_PER_PERIOD)
LOW_F_HZ, LOW_F_DT = 10, 0.3             # rows up to 10 Hz run at 0.3 t_crit (docs/choices.md, "time step")


def study_duration_keys(preset, f, proto, extra, root, prep):
    """forcing.cycles, forcing.frequency and numerics.dt_over_tcrit of a row at frequency f [Hz] of preset
    (protocol file ``proto`` under configs/, preparation file ``prep``), validated with ``extra`` keys now."""
    p = load_params([], {"preset": preset})
    keys = {"forcing.frequency": f}
    if f <= 10:
        keys["forcing.cycles"] = 4.0
    elif f <= 200:
        keys["forcing.cycles"] = 10.0
    else:
        keys["forcing.cycles"] = round(HIGH_F_T0 * p.t0 * f * p.time_scale, 1)
    steps = 1.0 / (f * p.time_scale) / p.dt
    keys["numerics.dt_over_tcrit"] = LOW_F_DT if f <= LOW_F_HZ else p.numerics.dt_over_tcrit
    if steps < STEPS_PER_PERIOD:
        keys["numerics.dt_over_tcrit"] = round(p.numerics.dt_over_tcrit * steps / STEPS_PER_PERIOD, 4)
    load_params([os.path.join(root, "configs", proto), os.path.join(root, prep)], dict(keys, preset=preset, **extra))
    return keys

TAU0_FREQS = (1, 10, 100, 1000, 10000)                                   # paper Sec. 2.2 (Fig. 9: 1-1000)
REPLICATE_FREQS = (1, 10, 100, 1000)                                     # issue: >= 5 draws each
START_FREQS = (30, 100, 200)                                             # first-cycle creep, ramp vs rest
START_MODE_FREQS = (1, 1000)                                             # modes of both starts over replicates
SHAKEDOWN_FREQS = (100, 200)            # Hz: in the paper's non-failure window, where the first cycles slip
SHAKEDOWN_CYCLES = 20.0                  # run through: GranFrix's layer shook down within 4-7 cycles (docs/results.md)
SHAKEDOWN_HIGH_FREQS = (10000,)          # Hz: the study's duration (HIGH_F_T0) without the stop rule, main packing:
                                         # does a slip that arrests turn into the paper's late Mode III (Fig. 3D)?
SHAKEDOWN_CUT = ((0.5, 0),)             # (Hz, replicate) of the main packing's wet (i) Mode I draws the stop
                                         # rule ended in a slide (yade_scripts/regime_map.py; docs/analysis.md, "Stop rule"):
                                         # run through as the rows above at SHAKEDOWN_FREQS, else their whole duration
                                         # (not 100 Hz draw 2: its wet start was made on another kind of CPU, so a
                                         # run-through here would be another draw, docs/choices.md); a run-through
                                         # repeats its draw only if its first piece runs past the onset (a resume
                                         # matches to round-off: docs/choices.md, "A resume is another draw")
LITERAL_FREQS = (1, 10, 20, 30, 100, 1000)   # Hz: the paper's four regimes (its Fig. 3), and 20-30 Hz: does a slide
                                            # outlast the cycle (its Mode II) just above 10 Hz? (docs/results.md, "Mode II")
DT_CHECK = (0.075, 0.15, 0.3)            # dt/t_crit of the time-step check (issue: 0.3, 0.15, 0.075 t_crit)
DT_CHECK_DRAWS = {1000: 3, 10: 3}        # Hz: draws per step (replicates 0..n-1): a >= 500 Hz and a low-f failing case
LADDER_FREQS = (10,)                     # Hz: the slip ladder's test on packings without cyclic runs (dry; the
                                         # ladder predicts the dry draws at 1-10 Hz, docs/results.md "slip ladder")
LADDER_RAMPS = {1: (1, 2), 2: (1,)}      # packing: replicates whose own dry ladder is measured (a threshold ramp
                                         # from the replicate's perturbed packing: is a ladder the packing's?)
LADDER = ((4, 0), (5, 0), (6, 0), (2, 1), (7, 0), (8, 0))   # (packing, replicate) of the ladder table's rows,
                                         # in the order they joined the test, so its lines stay put: packings without
                                         # a cyclic row, and replicates whose own ladder is measured (LADDER_RAMPS)
RAMP_RATE_PACKINGS = (8, 7)              # packings whose dry threshold ramp is run again SLOWER times slower: does the
SLOWER = 10.0                            # ramp's rate (2 sigma0/s) set its onset below where the cycled layer slips
                                         # (packing 8 fails at 10 Hz 0.025 above it; docs/results.md, the slip ladder)?
PREP = "configs/prep/granfrix.toml"                                      # the default preparation
TABLES = ("dry", "wet_i", "wet_ii", "tau0", "injection", "replicates", "startcompare", "loadcriterion",
          "shakedown", "literal", "dtcheck", "ladder", "ladder_ramps", "ramprate")



def table_names(text):
    names = [t for t in str(text).split(",") if t]
    bad = [t for t in names if t not in TABLES]
    if bad or not names:
        raise ValueError("unknown table %s, choose from %s" % (bad or "(none)", ",".join(TABLES)))
    return names


def thresholds(preset, results_dir=None):
    """{(seed, prep file): {"dry": sigma'/sigma0, "wet": ...}} from the preset's threshold table."""
    table = os.path.join(ROOT, "configs", "sweeps", "%s_thresholds.table" % preset)
    out, missing = {}, []
    for e in entries([table], ROOT, results_dir):
        src = e.source()
        if src is None:
            missing.append("%s (%s)" % (e.description, e.status))
            continue
        attrs, s, _ = records.read_record(src) if src == e.record else read_run(src)
        thr = thresholds_of(attrs, s)
        if thr["sliding"] is None:
            missing.append("%s (never slid continuously)" % e.description)
            continue
        prep = [f for f in e.row.get("config", "").split(",") if "/prep/" in f]
        key = (e.p.layer.seed, prep[0] if prep else "")
        out.setdefault(key, {})["wet" if e.p.wet else "dry"] = thr["sliding"]
        out[key]["first_" + ("wet" if e.p.wet else "dry")] = thr["first"]
    return out, missing


def duration_keys(preset, f, proto, extra):
    """forcing.cycles and, if needed, a smaller DEM step for frequency f (study_duration_keys, the default
    preparation)."""
    return study_duration_keys(preset, f, proto, extra, ROOT, PREP)


def loads(thr, margin, amp):
    """(dry mean sigma_n/sigma0, wet P0/sigma0) for amplitude amp at a packing's thresholds."""
    return round(thr["dry"] + margin + amp, 4), round(1.0 - thr["wet"] - margin - amp, 4)


def rows_for(preset, thr, proto, seed, mean, amp, freqs, tag, extra=None, replicate=0):
    """Table rows of protocol file proto on packing seed at the given loads, one per frequency."""
    base = {"forcing.mean_over_sigma0": mean, "forcing.amplitude_over_sigma0": amp, "layer.seed": seed,
            "start.replicate": replicate,
            "forcing.failure_threshold_over_sigma0": round(thr[seed]["wet" if "wet" in proto else "dry"], 4)}
    base.update(extra or {})
    rows = []
    for f in freqs:
        try:
            r = dict(base, **duration_keys(preset, f, proto, base))
        except ConfigError as e:
            raise ConfigError("packing %d, %s at %g Hz: %s" % (seed, tag, f, e)) from None
        r.update(description="%s_s%d_r%d_f%g" % (tag, seed, replicate, f), config="configs/%s,%s" % (proto, PREP),
                 preset=preset)
        rows.append(r)
    return rows


def protocol_tables(preset, thr, seed, margin):
    """{table stem: rows} of the main study on the main packing: Protocol 1, Protocol 2 (both pairs), tau = 0."""
    amp = PAIRS["i"]
    dry_mean, p0 = loads(thr[seed], margin, amp)
    out = {"dry": rows_for(preset, thr, "dry_cyclic.toml", seed, dry_mean, amp, FREQS, "dry")}
    for name, a in PAIRS.items():
        _, p0a = loads(thr[seed], margin, a)
        out["wet_" + name] = rows_for(preset, thr, "wet_cyclic.toml", seed, p0a, a, FREQS, "wet_" + name)
    tau0 = {"load.tau_over_sigma0": 0.0}
    out["tau0"] = (rows_for(preset, thr, "wet_cyclic.toml", seed, p0, amp, TAU0_FREQS, "tau0_wet", tau0)
                   + rows_for(preset, thr, "dry_cyclic.toml", seed, dry_mean, amp, TAU0_FREQS, "tau0_dry", tau0))
    return out


def replicate_rows(preset, thr, packs, n_rep, margin, every=False):
    """The draws at REPLICATE_FREQS (dry, wet pair i): the other packings, and the replicates 1..n_rep of the
    main one (``every``: of every packing; replicate 0 of the main packing is a row of the dry and wet_i tables)."""
    amp, main_seed, reps = PAIRS["i"], packs[0], []
    draws = [(seed, 0) for seed in packs[1:]]
    draws += [(seed, k) for seed in (packs[1:] if every else []) for k in range(1, n_rep + 1)]
    draws += [(main_seed, k) for k in range(1, n_rep + 1)]
    for seed, k in draws:
        dm, pp = loads(thr[seed], margin, amp)
        reps += rows_for(preset, thr, "dry_cyclic.toml", seed, dm, amp, REPLICATE_FREQS, "dry", replicate=k)
        reps += rows_for(preset, thr, "wet_cyclic.toml", seed, pp, amp, REPLICATE_FREQS, "wet_i", replicate=k)
    return reps


def start_rows(preset, thr, seed, margin):
    """The start procedures compared (docs/choices.md, "start from rest"): the first sweeps' ramp into the
    cycle against the study's rows (start from rest), the first-cycle creep at START_FREQS, and at small the
    modes at START_MODE_FREQS over 5 draws of each start (perturbed on the shared start: "cycle")."""
    amp = PAIRS["i"]
    dry_mean, p0 = loads(thr[seed], margin, amp)
    ramp = {"start.kind": "ramp"}
    rows = rows_for(preset, thr, "dry_cyclic.toml", seed, dry_mean, amp, START_FREQS, "ramp_dry", ramp) + \
        rows_for(preset, thr, "wet_cyclic.toml", seed, p0, amp, START_FREQS, "ramp_wet_i", ramp)
    if preset != "paper":
        for k in range(0, 5):
            for extra, tag in ((ramp, "ramp_dry"), ({}, "dry")):
                rows += rows_for(preset, thr, "dry_cyclic.toml", seed, dry_mean, amp, START_MODE_FREQS, tag,
                                 dict(extra, **{"start.perturbation_over_vstar": 1e-6}), replicate=k)
    for r in rows:
        r.setdefault("start.kind", "rest")
        r.setdefault("start.perturbation_over_vstar", 1e-6)
        r.setdefault("start.perturb", "cycle")
    return rows


def criterion_rows(preset, thr, seed, margin):
    """Which threshold sets the loads (docs/choices.md): the trough / peak ``margin`` from the first slip
    instead of continuous sliding, at a frequency of the paper's non-failure window and one of Mode III."""
    fd, fp = loads({"dry": thr[seed]["first_dry"], "wet": thr[seed]["first_wet"]}, margin, PAIRS["i"])
    return (rows_for(preset, thr, "dry_cyclic.toml", seed, fd, PAIRS["i"], (100, 1000), "firstslip_dry") +
            rows_for(preset, thr, "wet_cyclic.toml", seed, fp, PAIRS["i"], (100, 1000), "firstslip_wet_i"))


def shakedown_rows(preset, thr, packs, margin):
    """Does a layer that slips in its first cycles go on failing, or shake down (docs/results.md, "shakedown")?
    The replicates' rows at SHAKEDOWN_FREQS on every packing, run through SHAKEDOWN_CYCLES without the stop rule,
    and the main packing's SHAKEDOWN_HIGH_FREQS rows through their whole duration, then its SHAKEDOWN_CUT draws."""
    amp, rows = PAIRS["i"], []

    def protocols(seed):
        dry_mean, p0 = loads(thr[seed], margin, amp)
        return (("dry_cyclic.toml", dry_mean, "shakedown_dry"), ("wet_cyclic.toml", p0, "shakedown_wet_i"))
    for seed in packs:
        for proto, mean, tag in protocols(seed):
            for r in rows_for(preset, thr, proto, seed, mean, amp, SHAKEDOWN_FREQS, tag, {"failure.stop_cycles": 0.0}):
                rows.append(dict(r, **{"forcing.cycles": SHAKEDOWN_CYCLES,
                                       "output.profiles_per_period": base_value("output.profiles_per_period")}))
    for proto, mean, tag in protocols(packs[0]):
        rows += rows_for(preset, thr, proto, packs[0], mean, amp, SHAKEDOWN_HIGH_FREQS, tag,
                         {"failure.stop_cycles": 0.0, "output.profiles_per_period": 0})   # not drawn in Figs. 7-8
    _, mean, tag = protocols(packs[0])[1]
    for f, k in SHAKEDOWN_CUT:
        for r in rows_for(preset, thr, "wet_cyclic.toml", packs[0], mean, amp, (f,), tag, {"failure.stop_cycles": 0.0},
                          replicate=k):
            r["output.profiles_per_period"] = base_value("output.profiles_per_period")
            rows.append(dict(r, **({"forcing.cycles": SHAKEDOWN_CYCLES} if f in SHAKEDOWN_FREQS else {})))
    return rows


def literal_rows(preset, seed):
    """The paper's literal loads (configs/dry_cyclic.toml, wet_cyclic.toml: dry 0.75 +- 0.07, wet P0 0.25 +-
    0.07 sigma0), not placed against the packing's threshold: GranFrix at these loads gives the paper's
    1 Hz Mode I (docs/results.md, "shakedown"). forcing.failure_threshold_over_sigma0 = 0: the trough may
    lie below the packing's measured threshold, which is what is tested."""
    thr0 = {seed: {"dry": 0.0, "wet": 0.0}}
    rows = []
    for proto, tag in (("dry_cyclic.toml", "literal_dry"), ("wet_cyclic.toml", "literal_wet_i")):
        p = load_params([os.path.join(ROOT, "configs", proto)])
        rows += rows_for(preset, thr0, proto, seed, p.forcing.mean_over_sigma0, p.forcing.amplitude_over_sigma0,
                         LITERAL_FREQS, tag)
    return rows


def dt_rows(preset, thr, seed, margin):
    """The time-step check (docs/choices.md, "time step"): dry rows of the study at the DT_CHECK steps other
    than the study's own for that frequency (those are rows of the dry and replicates tables), with replicates."""
    amp = PAIRS["i"]
    dry_mean, _ = loads(thr[seed], margin, amp)
    rows = []
    for f, n in DT_CHECK_DRAWS.items():
        for k in range(n):
            for row in rows_for(preset, thr, "dry_cyclic.toml", seed, dry_mean, amp, (f,), "dt", replicate=k):
                for dt in (d for d in DT_CHECK if d != row["numerics.dt_over_tcrit"]):
                    r = dict(row, **{"numerics.dt_over_tcrit": dt})
                    r["description"] = "dt%g_s%d_r%d_f%g" % (dt, seed, k, f)
                    load_params([os.path.join(ROOT, c) for c in r["config"].split(",")],
                                {key: v for key, v in r.items() if key not in ("description", "config")})
                    rows.append(r)
    return rows


def ladder_rows(preset, thr, draws, margin):
    """The slip ladder's test (docs/results.md, "Which packings fail at 1-10 Hz: the slip ladder"): dry
    rows at LADDER_FREQS for each (packing, replicate) of ``draws`` (LADDER), in its order, each predicted by
    its ladder before it is run; a replicate at its packing's loads, as every replicate of the study (its
    own ladder: a ladder_ramps row)."""
    amp, rows = PAIRS["i"], []
    for seed, k in draws:
        dry_mean, _ = loads(thr[seed], margin, amp)
        rows += rows_for(preset, thr, "dry_cyclic.toml", seed, dry_mean, amp, LADDER_FREQS, "ladder_dry", replicate=k)
    return rows


def ladder_ramp_rows(preset):
    """Dry threshold ramps of perturbed replicates (LADDER_RAMPS): the same perturbation a cyclic replicate's
    start gets (engines/start.py, seeded by packing and replicate), so each is that replicate's own ladder."""
    rows = []
    for seed, reps in LADDER_RAMPS.items():
        for k in reps:
            keys = {"layer.seed": seed, "start.replicate": k}
            load_params([os.path.join(ROOT, "configs", "dry_threshold.toml"), os.path.join(ROOT, PREP)], dict(keys, preset=preset))
            rows.append(dict(keys, description="ladder_ramp_dry_s%d_r%d" % (seed, k),
                             config="configs/dry_threshold.toml,%s" % PREP, preset=preset))
    return rows


def ramp_rate_rows(preset):
    """Dry threshold ramps of RAMP_RATE_PACKINGS at 1/SLOWER of the threshold table's rate (forcing.rate_over_sigma0
    of configs/dry_threshold.toml), otherwise the threshold table's rows."""
    files = [os.path.join(ROOT, "configs", "dry_threshold.toml"), os.path.join(ROOT, PREP)]
    rate = load_params(files, {"preset": preset}).forcing.rate_over_sigma0 / SLOWER
    rows = []
    for seed in RAMP_RATE_PACKINGS:
        keys = {"layer.seed": seed, "forcing.rate_over_sigma0": rate}
        load_params(files, dict(keys, preset=preset))
        rows.append(dict(keys, description="ramprate_dry_s%d" % seed, config="configs/dry_threshold.toml,%s" % PREP,
                         preset=preset))
    return rows


def study_tables(preset, thr, packs, n_rep, margin, replicate_all=False, wanted=None):
    """{table stem: (rows, header)} of the tables ``wanted`` (default: all of TABLES), every row validated;
    thr: {seed: thresholds} (:func:`thresholds`), packs: packing seeds, the first the main one."""
    main_seed = packs[0]
    head = "packing seed %d (%s), margin %g sigma0, thresholds (continuous sliding) dry %.4f wet %.4f" % (
        main_seed, PREP, margin, thr[main_seed]["dry"], thr[main_seed]["wet"])
    first = thr[main_seed]
    makers = {   # stem: () -> (rows, header); only the tables asked for are made (and validated)
        "injection": lambda: ([dict(description="injection_s%d" % s, config="configs/wet_injection.toml,%s" % PREP,
                                    preset=preset, **{"layer.seed": s}) for s in packs],
                              "constant-rate injection, one per packing used"),
        "replicates": lambda: (replicate_rows(preset, thr, packs, n_rep, margin, replicate_all),
                               "other packings %s (own thresholds) and replicates 1-%d of %s" % (
                                   packs[1:], n_rep, "every packing" if replicate_all else "packing %d" % main_seed)),
        "startcompare": lambda: (start_rows(preset, thr, main_seed, margin),
                                 "start.kind ramp (the first sweeps) against rest, packing %d" % main_seed),
        "loadcriterion": lambda: (criterion_rows(preset, thr, main_seed, margin),
                                  "loads from the first slip (dry %.4f, wet %.4f) instead of continuous sliding, "
                                  "packing %d" % (first["first_dry"], first["first_wet"], main_seed)),
        "shakedown": lambda: (shakedown_rows(preset, thr, packs, margin),
                              "the %s Hz rows run through %g cycles without the stop rule, packings %s; %s Hz "
                              "through the whole duration, packing %d; then wet (i) draws (Hz, replicate) %s the stop "
                              "rule ended in a slide"
                              % (SHAKEDOWN_FREQS, SHAKEDOWN_CYCLES, packs, SHAKEDOWN_HIGH_FREQS, main_seed,
                                 SHAKEDOWN_CUT)),
        "literal": lambda: (literal_rows(preset, main_seed),
                            "the paper's literal loads (dry 0.75, wet P0 0.25, +-0.07 sigma0), packing %d" % main_seed),
        "ladder": lambda: (ladder_rows(preset, thr, LADDER, margin),
                           "the slip ladder's test: dry at %s Hz on (packing, replicate) %s, in the order they "
                           "joined it" % (LADDER_FREQS, list(LADDER))),
        "ladder_ramps": lambda: (ladder_ramp_rows(preset), "dry threshold ramps of the replicates %s (packing: "
                                 "replicates): each replicate's own slip ladder" % LADDER_RAMPS),
        "ramprate": lambda: (ramp_rate_rows(preset), "dry threshold ramps %g x slower than the threshold table's, "
                             "packings %s" % (SLOWER, list(RAMP_RATE_PACKINGS))),
        "dtcheck": lambda: (dt_rows(preset, thr, main_seed, margin),
                            "the dry study rows at the dt/t_crit of %s they do not use, packing %d" % (DT_CHECK, main_seed)),
    }
    wanted = wanted or list(TABLES)
    tables = {}
    if set(wanted) & {"dry", "wet_i", "wet_ii", "tau0"}:
        tables.update((stem, (rows, head)) for stem, rows in protocol_tables(preset, thr, main_seed, margin).items()
                      if stem in wanted)
    tables.update((stem, makers[stem]()) for stem in wanted if stem in makers)
    return tables
