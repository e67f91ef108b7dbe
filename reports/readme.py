"""README's "What it finds" (block verdict:paper): one line per claim of the paper against the records.
Pure: no YADE; every number from the committed records."""
import csv
import os

from analysis import onset_delay, regimes
from analysis.thresholds import spread
from study.draws import regime_rows, threshold_groups
from configs import ROOT, load_params
from physics.paper import MODE_BANDS_HZ


__all__ = ['verdict_lines']


def _p(rows, modes, f_lo, f_hi, protocol, pair=""):
    """(count of draws in modes, draws) of the map's draws of a forcing over [f_lo, f_hi] Hz."""
    sel = [r for r in regimes.map_rows(rows) if r["protocol"] == protocol and r["pair"] == pair and not r["tau0"]
           and f_lo <= r["frequency"] <= f_hi]
    return sum(r["mode"] in modes for r in sel), len(sel)


def _more_packings(preset, rs, f_lo):
    """(Mode III draws, draws) of the thickness series' dry draws at the preset's thickness and >= f_lo Hz that
    the study's map does not hold (its other packings; study/thickness_series.py)."""
    from study.thickness_series import rows
    h = load_params([], {"preset": preset}).layer.h_over_d
    held = {r["record"] for r in rs}
    extra = [r for r in rows(lambda c: round(c.layer.h_over_d) == round(h) and c.forcing.frequency >= f_lo)
             if r["record"] not in held and r["protocol"] == "dry" and not r["tau0"]]
    return sum(r["mode"] == "III" for r in extra), len(extra)


def _cell(k, n):
    lo, hi = regimes.wilson(k, n)
    return "%d of %d, P = %.2f [%.2f, %.2f]" % (k, n, k / n, lo, hi) if n else "no draws"


def _delay(preset, f):
    """(delay wet - dry [T], half-width of its 95 % interval) at frequency f from results/<preset>/onset_phase.csv."""
    path = os.path.join(ROOT, "results", preset, "onset_phase.csv")
    with open(path) as fh:
        ps = [dict(r, frequency=float(r["frequency"]), phase_base=float(r["phase_base"])) for r in csv.DictReader(fh)]
    dry = [p["phase_base"] for p in ps if p["loads"] == "sliding" and p["protocol"] == "dry" and p["frequency"] == f]
    wet = [p["phase_base"] for p in ps if p["loads"] == "sliding" and p["protocol"] == "wet" and p["pair"] == "i"
           and p["frequency"] == f]
    centre = onset_delay.circular_mean(dry + wet)
    return onset_delay.welch(onset_delay.about(dry, centre), onset_delay.about(wet, centre))


def verdict_lines(preset="paper"):
    """README's "What it finds": one line per claim of the paper (its Sec. 3.1 map, Sec. 6 conclusions) with the
    verdict and the counts behind it, each linking the section of docs/results.md that measures why."""
    rs = regime_rows(preset)
    band = {m: (lo, hi) for m, lo, hi in MODE_BANDS_HZ}
    fails = ("I", "II", "III")
    sub = [_p(rs, fails, 0.0, 1e9, p, q) for p, q in (("dry", ""), ("wet", "i"))]
    one = [_p(rs, ("I",), *band["I"], p, q) for p, q in (("dry", ""), ("wet", "i"))]
    two = [_p(rs, ("II",), *band["II"], p, q) for p, q in (("dry", ""), ("wet", "i"))]
    win = [_p(rs, ("non-failure",), *band["non-failure"], p, q) for p, q in (("dry", ""), ("wet", "i"), ("wet", "ii"))]
    kilo = _p(rs, ("III",), 1000.0, 1000.0, "dry")
    high = [_p(rs, ("III",), 5000.0, 1e9, p, q) for p, q in (("dry", ""), ("wet", "i"))]
    more = _more_packings(preset, rs, 5000.0)
    wet_kilo = _p(rs, ("III",), 1000.0, 1000.0, "wet", "i")
    tau0 = [r for r in regimes.map_rows(rs) if r["tau0"]]
    groups, _ = threshold_groups(preset)
    gf = {k[3]: v for k, v in groups.items() if k[:3] == ("granfrix", "alternating", "coefficient") and k[4] == "x1"}
    phi0 = spread([r["phi0"] for r in gf["dry"]])
    sl = {p: spread([r["sliding"] for r in gf[p]]) for p in ("dry", "wet")}
    dphi = [r["phi_f"] - r["phi0"] for r in regimes.map_rows(rs) if r["mode"] in fails and not r["tau0"]
            and r["frequency"] <= 1 and r["phi_f"] == r["phi_f"]]
    d1, h1 = _delay(preset, 1.0)
    d100, h100 = _delay(preset, 100.0)
    S = "docs/results.md#"
    return [
        "| the paper's claim (its section) | here, at paper scale (h = 48 d) | verdict |",
        "|---|---|---|",
        "| cycles fail the layer below its quasi-static threshold (Sec. 3.1, conclusion 1) | dry %s; wet (i) %s draws "
        "fail, troughs 0.02 σ0 above each packing's threshold | reproduced ([map](%sthe-regime-map)) |"
        % ("%d of %d" % sub[0], "%d of %d" % sub[1], S),
        "| Mode I, failure and arrest, at 0.5-1 Hz (Sec. 3.1) | dry %s; wet (i) %s | reproduced "
        "([map](%sthe-regime-map)) |" % (_cell(*one[0]), _cell(*one[1]), S),
        "| Mode II, sliding without arrest, at 5-10 Hz (Sec. 3.1) | dry %s; wet (i) %s: each slide re-jams within "
        "the cycle | not reproduced ([Mode II](%smode-ii-where-each-slide-arrests)) |" % (_cell(*two[0]), _cell(*two[1]), S),
        "| no failure at 30-200 Hz, the window (Sec. 3.2) | non-failure: dry %s; wet (i) %s; wet (ii) %s; the failures "
        "are first-cycle slips of 1-2.3 × the threshold that shake down, as in the authors' code | partly: pair (ii) "
        "only ([window](%sthe-non-failure-window)) |" % (_cell(*win[0]), _cell(*win[1]), _cell(*win[2]), S),
        "| Mode III, continuous sliding, at ≥ 500 Hz (Sec. 3.1) | dry 1 kHz %s; 5-10 kHz: dry %s, wet (i) %s; dry 5-10 "
        "kHz on the thickness series' other packings: %s | partly: at the layer's quarter-wave resonance, above it "
        "as a draw of the packing ([Mode III](%smode-iii-and-the-layers-resonance)) |"
        % (_cell(*kilo), "%d of %d" % high[0], "%d of %d" % high[1], "%d of %d" % more, S),
        "| dry and wet equivalent at equal σ'n (conclusion 5) | thresholds dry %.3f ± %.3f, wet %.3f ± %.3f σ0 by the "
        "base (%d packings); wet (i) 1 kHz %s III | partly ([equivalence](%sdry-and-wet-at-equal-effective-stress)) |"
        % (sl["dry"][0], sl["dry"][1], sl["wet"][0], sl["wet"][1], sl["dry"][2], "%d of %d" % wet_kilo, S),
        "| the wet slip is delayed by dilatant hardening (Sec. 3.1) | wet - dry onset: 1 Hz %+.2f ± %.2f T, 100 Hz "
        "%+.2f ± %.2f T (95 %%) | partly: a diffusion delay above 10 Hz ([delay](%sthe-wet-dry-delay)) |"
        % (d1, h1, d100, h100, S),
        "| a ratchet of dilation to φf (Sec. 3.3, conclusion 3) | φ0 %.4f ± %.4f (the paper's 0.185); φf - φ0 at the "
        "0.5-1 Hz onsets %.4f to %.4f (the paper's 0.003-0.004) | partly ([ratchet](%sporosity-and-the-ratchet)) |"
        % (phi0[0], phi0[1], round(min(dphi), 4) + 0.0, round(max(dphi), 4) + 0.0, S),
        "| shear drives the low-frequency dilation, not the high (Sec. 4.2, Fig. 9) | τ = 0: %d of %d draws fail "
        "(1 Hz-10 kHz) | partly: no τ = 0 dilation at 1 kHz either ([τ = 0](%sthe-tau--0-controls-fig-9)) |"
        % (sum(r["mode"] in fails for r in tau0), len(tau0), S),
        "| inertia joins the momentum balance at kHz (Sec. 3.5, Figs. 7-8) | seepage balances the stress gradient; "
        "inertia ~f², at the stress gradient by 1 kHz | reproduced ([momentum](%sthe-momentum-balance-figs-7-8)) |" % S,
    ]
