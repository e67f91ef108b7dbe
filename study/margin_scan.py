"""Rows of the margin scan (docs/results.md, "Failure cycle by cycle"): where the paper's failure modes live on
this layer. Dry Protocol 1 at ``SCAN_FREQS`` with the trough placed ``MARGINS`` sigma0 from each packing's own
continuous-sliding threshold (below it: negative), and the paper's literal load (sigma_n 0.75 +- 0.07 sigma0,
its Sec. 2.2), each run ``SCAN_CYCLES`` cycles with no stop rule, so that failure, arrest and the porosity
ratchet are read cycle by cycle over the same cycles at every margin.

The 1 Hz scan runs at 16 d (h16: 10 cycles ~ 10-20 CPU-min) because at paper scale a 1 Hz cycle costs 35-50
CPU-min; 10 Hz runs at both 16 d and 48 d, which checks the thinner layer against paper scale.
forcing.failure_threshold_over_sigma0 is 0 in every row (a trough at or below the threshold is what is tested);
the margin a row was placed at is in its description and is read back against the same thresholds
(:func:`study.clock_tables.measured_thresholds`). Pure: no YADE.
"""
from study.clock_tables import PREP, PRESET_OF_H
from physics.paper import PAIRS

__all__ = ["MARGINS", "SCAN_FREQS", "SCAN_PACKINGS", "SCAN_CYCLES", "LITERAL", "scan_rows", "margin_of", "scan_draws"]

MARGINS = (-0.04, -0.02, 0.0, 0.02, 0.04)   # sigma0, trough - threshold: from below it to a few 0.01 above
SCAN_FREQS = {16: (1, 10), 48: (10,)}       # Hz at h/d (module docstring)
SCAN_PACKINGS = (1, 2)                      # issue: >= 2 packings
SCAN_CYCLES = 10.0                          # issue: >= 10 cycles, no stop rule
LITERAL = (0.75, 0.07)                      # the paper's dry mean and amplitude / sigma0 (its Sec. 2.2, Fig. 1C)
SCAN_DT = 0.3                               # dt / t_crit: the study's rows up to 10 Hz (study/sweeps.py LOW_F_DT)


def _row(h, seed, f, mean, amp, tag):
    return {"description": "%s_h%d_s%d_f%g" % (tag, h, seed, f), "config": "configs/dry_cyclic.toml,%s" % PREP,
            "preset": PRESET_OF_H[h], "layer.seed": seed, "forcing.frequency": f,
            "forcing.mean_over_sigma0": round(mean, 4), "forcing.amplitude_over_sigma0": amp,
            "forcing.cycles": SCAN_CYCLES, "failure.stop_cycles": 0.0, "start.replicate": 0,
            "forcing.failure_threshold_over_sigma0": 0.0, "numerics.dt_over_tcrit": SCAN_DT}


def scan_rows(thresholds):
    """The scan's rows; thresholds: {(h/d, seed): continuous-sliding sigma'/sigma0}."""
    amp, rows = PAIRS["i"], []
    for h, freqs in SCAN_FREQS.items():
        for seed in SCAN_PACKINGS:
            thr = thresholds[(h, seed)]
            for f in freqs:
                for m in MARGINS:
                    rows.append(_row(h, seed, f, thr + m + amp, amp, "margin%+g" % m))
                rows.append(_row(h, seed, f, LITERAL[0], LITERAL[1], "literal"))
    return rows


def margin_of(mean, amp, threshold):
    """Trough - threshold [sigma0] of a row: the margin it was placed at (rounded as the table's mean is)."""
    return round(mean - amp - threshold, 3)


def scan_draws():
    """[dict(h, frequency, packing, margin, literal, slid, summary)] of the scan's recorded rows (summary None for a
    start that slid at the mean load), margins against the thresholds of study.clock_tables.measured_thresholds."""
    import os
    from configs import ROOT
    from study.clock_tables import measured_thresholds
    from study.draws import load, summarize
    from study.entries import entries
    thr, _ = measured_thresholds()
    out = []
    for e in entries([os.path.join(ROOT, "configs", "sweeps", "margin_scan.table")], ROOT):
        h, seed, fc = round(e.p.layer.h_over_d), e.p.layer.seed, e.p.forcing
        src = None if e.slid_source else e.source()
        if not e.slid_source and src is None:
            continue
        out.append(dict(h=h, frequency=fc.frequency, packing=seed, literal=e.description.startswith("literal"),
                        margin=margin_of(fc.mean_over_sigma0, fc.amplitude_over_sigma0, thr[(h, seed)]),
                        slid=bool(e.slid_source), summary=summarize(*load(src)) if src else None))
    return sorted(out, key=lambda r: (r["h"], r["frequency"], r["packing"], r["margin"]))
