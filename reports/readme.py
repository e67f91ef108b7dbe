"""README's "What it finds" (block verdict:paper): one row per claim of the paper, each declaring the paper's band,
the evidence it reads from the records and the rule that turns that evidence into a verdict. Nothing here is
typed by hand but the claims and their rules; ``rows(evidence)`` is pure, so a test can change a record's outcome
and see a verdict change.

The verdict rules (``RULES``):
- ``probability``: each cell is a count k of n draws; reproduced when every cell's 95 % Wilson interval lies at or
  above 1/2, not reproduced when every cell's lies below 1/2, else partly;
- ``delay``: reproduced when the wet - dry onset delay at the paper's band (1 Hz) is positive with its 95 %
  interval, partly when only at another frequency, else not reproduced;
- ``ratchet``: reproduced when the median porosity gained to the first failure at 0.5-1 Hz lies within the paper's
  phi_f - phi0 range (its Fig. 5), partly when it is positive but outside it, else not reproduced (none, or none
  gained);
- ``equivalence``: reproduced when the dry and wet thresholds differ by no more than twice the difference's standard
  error and the 1 kHz Mode III counts' Wilson intervals overlap, partly when one of the two holds;
- ``tau0``: reproduced when the tau = 0 draws do not fail at <= 10 Hz (probability rule: below 1/2) and fail at
  >= 500 Hz (at or above 1/2), partly when only the first holds;
- ``inertia``: reproduced when the dry inertia term is at least half the stress gradient at 1 kHz and at most a tenth
  of it at 1 Hz (docs/results.md's closure table), else partly.
The failure claims are read twice, by the 1e-4 V* criterion and by the magnitude reading (a slide reaches 1e-3 V*:
analysis/cycle_slips.py), each with its verdict. Pure: no YADE; every number from the committed records.
"""
import csv
import math
import os
from dataclasses import dataclass

from analysis import onset_delay, regimes
from analysis.cycle_slips import SLIDE_RATE
from analysis.thresholds import spread
from configs import ROOT, load_params
from physics.paper import MODE_BANDS_HZ
from study.draws import regime_rows, threshold_groups

__all__ = ["RULES", "Claim", "CLAIMS", "evidence", "rows", "verdict_lines"]

FAILS = ("I", "II", "III")                                  # the criterion's failure modes
SLIDES = ("I", "II", "III", "single slide")                 # the magnitude reading's: a cycle slid
PHI_GAIN = (0.003, 0.004)                                   # the paper's phi_f - phi0 (0.185 -> 0.188-0.189, Fig. 5)
S = "docs/results.md#"


def wilson_cell(k, n):
    lo, hi = regimes.wilson(k, n)
    return dict(k=k, n=n, lo=lo, hi=hi)


def _probability(cells):
    cells = [c for c in cells if c["n"]]
    if not cells:
        return "not measured"
    if all(c["lo"] >= 0.5 for c in cells):
        return "reproduced"
    if all(c["hi"] < 0.5 for c in cells):
        return "not reproduced"
    return "partly"


def _delay(ev):
    (d1, h1), (d100, h100) = ev["delay_1"], ev["delay_100"]
    if d1 - h1 > 0:
        return "reproduced"
    return "partly" if d100 - h100 > 0 else "not reproduced"


def _ratchet(gains):
    gains = sorted(g for g in gains if g == g)
    if not gains:
        return "not reproduced"
    med = gains[len(gains) // 2]
    if PHI_GAIN[0] <= med <= PHI_GAIN[1]:
        return "reproduced"
    return "partly" if med > 0 else "not reproduced"


def _equivalence(ev):
    (md, sd, nd), (mw, sw, nw) = ev["thr_dry"], ev["thr_wet"]
    same = abs(md - mw) <= 2 * math.sqrt(sd * sd / nd + sw * sw / nw)
    a, b = ev["kilo_dry"], ev["kilo_wet"]
    overlap = a["n"] and b["n"] and a["lo"] <= b["hi"] and b["lo"] <= a["hi"]
    return "reproduced" if same and overlap else ("partly" if same or overlap else "not reproduced")


def _tau0(ev):
    low, high = ev["tau0_low"], ev["tau0_high"]
    quiet = _probability([low]) == "not reproduced"
    loud = _probability([high]) == "reproduced"
    return "reproduced" if quiet and loud else ("partly" if quiet else "not reproduced")


def _inertia(ev):
    r1, r1k = ev["inertia_1"], ev["inertia_1k"]
    if r1 is None or r1k is None:
        return "not measured"
    return "reproduced" if r1k >= 0.5 and r1 <= 0.1 else "partly"


RULES = {"probability": _probability, "delay": _delay, "ratchet": _ratchet, "equivalence": _equivalence,
         "tau0": _tau0, "inertia": _inertia}


@dataclass(frozen=True)
class Claim:
    """A row of README's table: the paper's claim and its section, the section of docs/results.md that measures it,
    and ``read(evidence) -> (what the records show, verdict)``."""
    claim: str
    anchor: str
    read: object


def _cells_text(cells, labels):
    return "; ".join("%s %d of %d, P = %.2f [%.2f, %.2f]" % (lab, c["k"], c["n"], c["k"] / c["n"], c["lo"], c["hi"])
                     if c["n"] else "%s no draws" % lab for lab, c in zip(labels, cells))


def _two_readings(key, labels):
    """(text, verdict) of a failure claim read by the criterion and by magnitude: evidence[key] = {reading: cells}."""
    def read(ev):
        c, m = ev[key]["criterion"], ev[key]["magnitude"]
        text = "criterion (> 1e-4 V*): %s; magnitude (a slide >= %g V*): %s" % (
            _cells_text(c, labels), SLIDE_RATE, _cells_text(m, labels))
        return text, "criterion: %s; magnitude: %s" % (_probability(c), _probability(m))
    return read


def _window(ev):
    c = ev["window"]
    return "non-failure by the criterion: " + _cells_text(c, ("dry", "wet (i)", "wet (ii)")), _probability(c)


def _mode3(ev):
    c = [ev["kilo_dry"], ev["high_dry"], ev["high_wet"], ev["high_more"]]
    return ("Mode III: " + _cells_text(c, ("dry 1 kHz", "dry 5-10 kHz", "wet (i) 5-10 kHz",
                                           "dry 5-10 kHz on the thickness series' other packings")), _probability(c))


def _equiv(ev):
    (md, sd, nd), (mw, sw, _) = ev["thr_dry"], ev["thr_wet"]
    return ("thresholds dry %.3f ± %.3f, wet %.3f ± %.3f σ0 by the base (%d packings); 1 kHz Mode III: %s"
            % (md, sd, mw, sw, nd, _cells_text([ev["kilo_dry"], ev["kilo_wet"]], ("dry", "wet (i)"))), _equivalence(ev))


def _delay_text(ev):
    (d1, h1), (d100, h100) = ev["delay_1"], ev["delay_100"]
    return "wet - dry onset: 1 Hz %+.2f ± %.2f T, 100 Hz %+.2f ± %.2f T (95 %%)" % (d1, h1, d100, h100), _delay(ev)


def _ratchet_text(ev):
    def rng(g):
        g = [x for x in g if x == x]
        return "%.4f to %.4f (%d draws)" % (round(min(g), 4) + 0.0, round(max(g), 4) + 0.0, len(g)) if g else "no failing draw"
    crit, mag = ev["gain_criterion"], ev["gain_magnitude"]
    return ("φ0 %.4f ± %.4f (the paper's 0.185); porosity gained to the first failure at 0.5-1 Hz, the paper's "
            "%g-%g: by the criterion %s, to the first slide %s" % (ev["phi0"][0], ev["phi0"][1], PHI_GAIN[0],
                                                                  PHI_GAIN[1], rng(crit), rng(mag)),
            "criterion: %s; magnitude: %s" % (_ratchet(crit), _ratchet(mag)))


def _tau0_text(ev):
    return ("τ = 0 draws that fail: %s" % _cells_text([ev["tau0_low"], ev["tau0_high"]], ("<= 10 Hz", ">= 500 Hz")),
            _tau0(ev))


def _inertia_text(ev):
    r1, r1k = ev["inertia_1"], ev["inertia_1k"]
    fmt = (lambda r: "-" if r is None else "%.2g" % r)
    return "dry inertia / stress gradient before failure: 1 Hz %s, 1 kHz %s" % (fmt(r1), fmt(r1k)), _inertia(ev)


CLAIMS = (
    Claim("cycles fail the layer below its quasi-static threshold (Sec. 3.1, conclusion 1)", "the-regime-map",
          _two_readings("fail", ("dry", "wet (i)"))),
    Claim("Mode I, failure and arrest, at 0.5-1 Hz (Sec. 3.1)", "the-regime-map", _two_readings("mode1", ("dry", "wet (i)"))),
    Claim("Mode II, sliding without arrest, at 5-10 Hz (Sec. 3.1)", "mode-ii-where-each-slide-arrests",
          _two_readings("mode2", ("dry", "wet (i)"))),
    Claim("no failure at 30-200 Hz, the window (Sec. 3.2)", "the-non-failure-window", _window),
    Claim("Mode III, continuous sliding, at ≥ 500 Hz (Sec. 3.1)", "mode-iii-and-the-layers-resonance", _mode3),
    Claim("dry and wet equivalent at equal σ'n (conclusion 5)", "dry-and-wet-at-equal-effective-stress", _equiv),
    Claim("the wet slip is delayed by dilatant hardening (Sec. 3.1)", "the-wet-dry-delay", _delay_text),
    Claim("a ratchet of dilation to φf (Sec. 3.3, conclusion 3)", "porosity-and-the-ratchet", _ratchet_text),
    Claim("shear drives the low-frequency dilation, not the high (Sec. 4.2, Fig. 9)", "the-tau--0-controls-fig-9",
          _tau0_text),
    Claim("inertia joins the momentum balance at kHz (Sec. 3.5, Figs. 7-8)", "the-momentum-balance-figs-7-8",
          _inertia_text),
)


def _count(rs, modes, lo, hi, protocol, pair="", field="mode", tau0=False):
    sel = [r for r in regimes.map_rows(rs) if r["protocol"] == protocol and r["pair"] == pair and r["tau0"] == tau0
           and lo <= r["frequency"] <= hi]
    return wilson_cell(sum(r[field] in modes for r in sel), len(sel))


def _both(rs, crit, mag, lo, hi, protos=(("dry", ""), ("wet", "i"))):
    return dict(criterion=[_count(rs, crit, lo, hi, p, q) for p, q in protos],
                magnitude=[_count(rs, mag, lo, hi, p, q, "magnitude") for p, q in protos])


def _more_packings(preset, rs, f_lo):
    """Mode III cell of the thickness series' dry draws at the preset's thickness and >= f_lo Hz that the study's
    map does not hold (its other packings; study/thickness_series.py)."""
    from study.thickness_series import rows as series_rows
    h = load_params([], {"preset": preset}).layer.h_over_d
    held = {r["record"] for r in rs}
    extra = [r for r in series_rows(lambda c: round(c.layer.h_over_d) == round(h) and c.forcing.frequency >= f_lo)
             if r["record"] not in held and r["protocol"] == "dry" and not r["tau0"]]
    return wilson_cell(sum(r["mode"] == "III" for r in extra), len(extra))


def _onset_delay(preset, f):
    """(delay wet - dry [T], half-width of its 95 % interval) at frequency f from results/<preset>/onset_phase.csv."""
    with open(os.path.join(ROOT, "results", preset, "onset_phase.csv")) as fh:
        ps = [dict(r, frequency=float(r["frequency"]), phase_base=float(r["phase_base"])) for r in csv.DictReader(fh)]
    dry = [p["phase_base"] for p in ps if p["loads"] == "sliding" and p["protocol"] == "dry" and p["frequency"] == f]
    wet = [p["phase_base"] for p in ps if p["loads"] == "sliding" and p["protocol"] == "wet" and p["pair"] == "i"
           and p["frequency"] == f]
    centre = onset_delay.circular_mean(dry + wet)
    return onset_delay.welch(onset_delay.about(dry, centre), onset_delay.about(wet, centre))


def _inertia_ratio(preset, f):
    """Dry inertia / stress gradient over the pre-failure window of the study's main run at f (analysis/momentum.py
    closure), None without it."""
    from analysis.momentum import closure
    from physics.forcing import DRY_CYCLE
    from study.draws import index, load, per_frequency, summarize
    path = per_frequency(index(preset), DRY_CYCLE, preset).get(f)
    if path is None:
        return None
    a, s, prof = load(path)
    m = closure(a, summarize(a, s, prof), prof)
    return None if m is None else m["inertia"] / m["stress"]


def evidence(preset="paper"):
    """What the claims read, from the committed records of a preset's study."""
    rs = regime_rows(preset)
    band = {m: (lo, hi) for m, lo, hi in MODE_BANDS_HZ}
    groups, _ = threshold_groups(preset)
    gf = {k[3]: v for k, v in groups.items() if k[:3] == ("granfrix", "alternating", "coefficient") and k[4] == "x1"}
    low = [r for r in regimes.map_rows(rs) if not r["tau0"] and r["frequency"] <= 1]
    tau0 = [r for r in regimes.map_rows(rs) if r["tau0"]]
    return dict(
        fail=_both(rs, FAILS, SLIDES, 0.0, 1e9), mode1=_both(rs, ("I",), ("I",), *band["I"]),
        mode2=_both(rs, ("II",), ("II",), *band["II"]),
        window=[_count(rs, ("non-failure",), *band["non-failure"], p, q) for p, q in (("dry", ""), ("wet", "i"),
                                                                                       ("wet", "ii"))],
        kilo_dry=_count(rs, ("III",), 1000.0, 1000.0, "dry"), kilo_wet=_count(rs, ("III",), 1000.0, 1000.0, "wet", "i"),
        high_dry=_count(rs, ("III",), 5000.0, 1e9, "dry"), high_wet=_count(rs, ("III",), 5000.0, 1e9, "wet", "i"),
        high_more=_more_packings(preset, rs, 5000.0),
        thr_dry=spread([r["sliding"] for r in gf["dry"]]), thr_wet=spread([r["sliding"] for r in gf["wet"]]),
        delay_1=_onset_delay(preset, 1.0), delay_100=_onset_delay(preset, 100.0),
        phi0=spread([r["phi0"] for r in gf["dry"]]),
        gain_criterion=[r["phi_f"] - r["phi0"] for r in low if r["mode"] in FAILS and r["phi_f"] == r["phi_f"]],
        gain_magnitude=[r["dphi_to_slide"] for r in low if r["magnitude"] in SLIDES],
        tau0_low=wilson_cell(sum(r["mode"] in FAILS for r in tau0 if r["frequency"] <= 10),
                             sum(1 for r in tau0 if r["frequency"] <= 10)),
        tau0_high=wilson_cell(sum(r["mode"] in FAILS for r in tau0 if r["frequency"] >= 500),
                              sum(1 for r in tau0 if r["frequency"] >= 500)),
        inertia_1=_inertia_ratio(preset, 1.0), inertia_1k=_inertia_ratio(preset, 1000.0))


def rows(ev):
    """README's table from the evidence: the paper's claim, what the records show, the verdict by its rule."""
    out = ["| the paper's claim (its section) | here, at paper scale (h = 48 d) | verdict |", "|---|---|---|"]
    for c in CLAIMS:
        text, verdict = c.read(ev)
        out.append("| %s | %s | %s ([why](%s%s)) |" % (c.claim, text, verdict, S, c.anchor))
    return out


def verdict_lines(preset="paper"):
    """README's "What it finds" (module docstring)."""
    return rows(evidence(preset))
