"""Failure onset and failure modes from the top-wall slip velocity (paper Sec. 3.1, Figs. 2-4).

Inputs are plain arrays: time t [s], slip velocity V [m/s] (top-wall vx), V* [m/s], forcing period T [s]
and the forcing clock's zero t_ramp [s]. Criteria (docs/analysis.md), with v_th the failure threshold
(config ``failure.velocity_over_vstar``, 1e-4). V is first averaged over a window W (``windowed_slip_rate``:
the wall's net slip over W divided by W, W = min(T, ``failure.window_t0`` t0)), so that the elastic
back-and-forth of the wall at the forcing frequency, which carries no net slip, is not taken for sliding:

- failure onset t_fail: first time after the ramp with |<V>_W|/V* > v_th;
- per forcing cycle after t_fail: the cycle's maximum and minimum of |V|/V*;
- Mode I  (failure and arrest): in most post-failure cycles |V| falls back below v_th (arrest) and rises
  above it again (slip in every cycle, locked to the forcing);
- Mode II (cyclic sliding without arrest): |V| stays above v_th but is modulated by the cycle,
  per-cycle (max - min)/max > ``MODULATION``;
- Mode III (continuous sliding not locked to the cycle): above v_th, modulation below ``MODULATION``;
- non-failure (cyclic creep): |V|/V* never exceeds v_th.

Two onsets of failure under a quasi-static ramp (docs/analysis.md, "first slip and continuous sliding"):
the *first slip* is the first time the windowed slip rate exceeds v_th; the onset of *continuous
sliding* is the first time t1 from which it stays above v_th for ``failure.sustain_t0`` (3000 t0, as
as run on GranFrix here: docs/preparation.md). A layer that slips and arrests before it slides has the
first well before the second. The same definitions run online in the recorder (:class:`OnsetTracker`)
and offline on a run's series (:func:`slip_onsets`); tests check they agree.
"""
import numpy as np

from analysis.cycles import cycle_masks

__all__ = ["windowed_slip_rate", "slip_onsets", "WindowRate", "OnsetTracker", "RestTest", "failure_onset", "cycle_extrema", "slip_history", "slides", "slide_at_end", "classify_mode", "hold_outcome", "MEAN_LOAD_SLIDE", "max_velocity", "slip_lag", "onset_phase", "wet_dry_delay", "MODES", "MODULATION",
           "ARREST_FRACTION"]

MODES = ("non-failure", "I", "II", "III")
MEAN_LOAD_SLIDE = "mean-load slide"   # the outcome of a draw whose start slides at the cycle's mean load
MODULATION = 0.5        # per-cycle relative modulation separating Mode II (locked) from Mode III
ARREST_FRACTION = 0.5   # share of post-failure cycles that must arrest for Mode I


def windowed_slip_rate(t, x, window):
    """Net slip rate [m/s] of the top wall over the trailing window [s]: (x(t) - x(t - W)) / W, with x(t - W)
    linearly interpolated; NaN until a whole window has elapsed. t, x: samples [s], [m]."""
    t, x = np.asarray(t, float), np.asarray(x, float)
    if window <= 0:
        return np.gradient(x, t) if t.size > 1 else np.zeros_like(t)
    back = np.interp(t - window, t, x)
    return np.where(t - t[0] >= window - 1e-15 * max(abs(t[-1]), 1.0), (x - back) / window, np.nan)


def slip_onsets(t, x, vstar, v_th, window, sustain, t_after=0.0):
    """(first slip, onset of continuous sliding) [s] or None each, from top-wall positions x [m] at t [s].

    first slip: first sample after t_after with |windowed slip rate|/V* > v_th; continuous sliding: first
    such sample t1 from which every sample up to t1 + sustain [s] stays above (the series must reach it)."""
    t = np.asarray(t, float)
    above = np.abs(windowed_slip_rate(t, x, window)) / vstar > v_th
    above &= t > t_after
    idx = np.nonzero(above)[0]
    first = float(t[idx[0]]) if idx.size else None
    sliding = None
    if idx.size:
        # runs of consecutive True samples: start index and the time the run lasts to
        starts = idx[np.concatenate([[True], np.diff(idx) > 1])]
        ends = idx[np.concatenate([np.diff(idx) > 1, [True]])]
        for s, e in zip(starts, ends):
            if t[e] - t[s] >= sustain - 1e-12 * max(abs(t[-1]), 1.0):
                sliding = float(t[s])
                break
    return first, sliding


class WindowRate:
    """Online :func:`windowed_slip_rate` of one coordinate: feed (t, x) samples, get the rate [m/s] over the
    trailing window [s] (None until a whole window has elapsed)."""

    def __init__(self, window):
        self.window = window
        self.hist = []              # (t, x) over the last window and one sample before it

    def __call__(self, t, x):
        self.hist.append((t, x))
        while len(self.hist) > 2 and self.hist[1][0] <= t - self.window:
            self.hist.pop(0)
        if self.window <= 0:
            if len(self.hist) < 2:
                return None
            (t1, x1), (t2, x2) = self.hist[-2], self.hist[-1]
            return (x2 - x1) / (t2 - t1)
        (ta, xa), (tb, xb) = self.hist[0], self.hist[1] if len(self.hist) > 1 else self.hist[0]
        if t - ta < self.window - 1e-15 * max(abs(t), 1.0):
            return None
        tw = t - self.window
        xw = xa + (xb - xa) * (tw - ta) / (tb - ta) if tb > ta else xa
        return (x - xw) / self.window


class OnsetTracker:
    """Online version of :func:`slip_onsets`, fed one (t, x) sample at a time by the recorder."""

    def __init__(self, vstar, v_th, window, sustain, t_after=0.0):
        self.vstar, self.v_th, self.sustain, self.t_after = vstar, v_th, sustain, t_after
        self.rate = WindowRate(window)
        self.first = None           # first slip [s]
        self.sliding = None         # onset of continuous sliding [s]
        self.candidate = None       # start of the current run of samples above v_th

    def state(self):
        return dict(hist=self.rate.hist, first=self.first, sliding=self.sliding, candidate=self.candidate)

    def restore(self, st):
        self.rate.hist = [tuple(h) for h in st["hist"]]
        self.first, self.sliding, self.candidate = st["first"], st["sliding"], st["candidate"]

    def update(self, t, x):
        """Feed one sample; returns True when this sample is the first slip."""
        r = self.rate(t, x)
        above = r is not None and t > self.t_after and abs(r) / self.vstar > self.v_th
        new_first = False
        if above:
            if self.first is None:
                self.first, new_first = t, True
            if self.candidate is None:
                self.candidate = t
            if self.sliding is None and t - self.candidate >= self.sustain - 1e-12 * max(abs(t), 1.0):
                self.sliding = self.candidate
        else:
            self.candidate = None
        return new_first


class RestTest:
    """At rest (docs/choices.md, "start from rest"): after t_after, the top wall's net slip rate and its
    rate of thickness change over the trailing window both below rate [m/s] in absolute value."""

    def __init__(self, rate, window, t_after=0.0):
        self.limit, self.t_after = rate, t_after
        self.vx, self.vy = WindowRate(window), WindowRate(window)
        self.since = None            # first sample at rest [s]

    def update(self, t, x, h):
        """Feed one sample (t [s], wall x [m], thickness h [m]); True once at rest."""
        rx, ry = self.vx(t, x), self.vy(t, h)
        if self.since is None and t > self.t_after and rx is not None and ry is not None and \
                abs(rx) < self.limit and abs(ry) < self.limit and t - self.t_after >= self.vx.window:
            self.since = t
        return self.since is not None


def failure_onset(t, v, vstar, v_th, t_ramp=0.0):
    """First time [s] after t_ramp with |V|/V* > v_th, or None (pass V already averaged if wanted)."""
    t, v = np.asarray(t), np.abs(np.asarray(v)) / vstar
    idx = np.nonzero((t > t_ramp) & (v > v_th))[0]
    return float(t[idx[0]]) if idx.size else None


def cycle_extrema(t, v, vstar, period, t_start):
    """(max, min) of |V|/V* in each complete forcing cycle starting at t_start: two arrays."""
    t, v = np.asarray(t), np.abs(np.asarray(v)) / vstar
    mx, mn = [], []
    for m in cycle_masks(t, period, t_start):
        if np.count_nonzero(m) >= 2:
            mx.append(v[m].max())
            mn.append(v[m].min())
    return np.array(mx), np.array(mn)


def slip_history(t, rate, vstar, v_th, period, t_start):
    """Which complete forcing cycles from t_start slip: (cycles slipping, last slipping cycle (1-based, 0 for
    none), quiet cycles at the end), with rate the windowed net slip rate [m/s] and a cycle slipping when its
    max |rate|/V* exceeds v_th. A layer that slips in its first cycles and then no more has shaken down
    (docs/analysis.md, "shakedown"); Mode I of the paper slips in every cycle."""
    mx, _ = cycle_extrema(t, rate, vstar, period, t_start)
    slips = np.nonzero(mx > v_th)[0]
    last = int(slips[-1]) + 1 if slips.size else 0
    return int(slips.size), last, int(mx.size - last)


def slides(t, rate, vstar, v_th, t_after=0.0):
    """[(start, end)] [s] of each slide after t_after: a run of samples with |rate|/V* > v_th (rate the
    windowed net slip rate [m/s]); end is the first sample back below v_th, the arrest (None: the series
    ends sliding; a slide under way at t_after counts from there). The load at start and end tells Mode I
    (arrest before the load's peak) from Mode II."""
    t = np.asarray(t, float)
    r = np.abs(np.asarray(rate, float)) / vstar
    above = np.where(np.isfinite(r), r > v_th, False) & (t > t_after)
    edges = np.diff(np.concatenate([[0], above.astype(int), [0]]))
    starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
    return [(float(t[i]), float(t[j]) if j < t.size else None) for i, j in zip(starts, ends)]


def slide_at_end(t, rate, vstar, v_th, period, t_after=0.0):
    """Start [s] of the last slide after t_after (rate the windowed net slip rate [m/s], slides as in
    :func:`slides`) if it began less than one period [s] before the series' end or is under way there,
    else None: a run stopped there was cut short in a slide, and the arrest its mode reads may not have
    come (docs/analysis.md, "Stop rule")."""
    got = slides(t, rate, vstar, v_th, t_after)
    if not got:
        return None
    start, end = got[-1]
    return start if (end is None or float(np.asarray(t)[-1]) - start < period) else None


def classify_mode(t, v, vstar, v_th, period, t_ramp=0.0):
    """(mode, t_fail) with mode one of MODES; cycles counted on the forcing clock from t_ramp; v: the
    windowed net slip rate (analysis.summary.slip_rate), so that the elastic back-and-forth is no slip."""
    v = np.asarray(v)
    t_fail = failure_onset(t, v, vstar, v_th, t_ramp)
    if t_fail is None:
        return "non-failure", None
    first = t_ramp + np.ceil((t_fail - t_ramp) / period) * period     # first whole cycle after onset
    mx, mn = cycle_extrema(t, v, vstar, period, first)
    if mx.size == 0:                     # failed in the last cycle: too short to tell the mode
        mx, mn = cycle_extrema(t, v, vstar, period, first - period)
    if mx.size == 0:
        return "III", t_fail
    arrest = np.mean(mn < v_th)
    if arrest >= ARREST_FRACTION:
        return "I", t_fail
    modulation = np.median((mx - mn) / mx)
    return ("II" if modulation > MODULATION else "III"), t_fail


def hold_outcome(t, x, vstar, t_ramp, t_end):
    """A start from rest's hold (engines/start.py) after its ramp at t_ramp [s]: (slid, slip [m], mean net slip
    rate / V*). slid: it ran to its cap t_end [s] (ramp + start.max_hold_t0 t0) without coming to rest, so
    the draw slides at the cycle's mean load, before any cycle (outcome MEAN_LOAD_SLIDE; docs/analysis.md,
    "A start that slides at the mean load"). A hold cut short (a crash) is not slid."""
    t, x = np.asarray(t, float), np.asarray(x, float)
    after = t >= t_ramp
    if not after.any() or t[-1] <= t_ramp:
        return False, 0.0, 0.0
    slip = float(x[-1] - x[after][0])
    rate = slip / (t[-1] - t[after][0]) / vstar
    return bool(t[-1] >= t_end * (1.0 - 1e-9)), slip, float(rate)


def max_velocity(t, v, vstar, t_ramp=0.0):
    """max |V|/V* after the ramp (Fig. 4)."""
    t = np.asarray(t)
    return float(np.max(np.abs(np.asarray(v)[t > t_ramp])) / vstar)


def slip_lag(t, v, sigma_eff, period, t_start, v_min=0.0):
    """Mean over cycles of (time of peak |V|) - (time of minimum sigma'_n) [s]: how long after the
    weakest point of each cycle the layer slips fastest. v_min [m/s]: only cycles whose peak |V| exceeds
    it count (the slipping cycles; 0: all). nan if no cycle counts."""
    t, v, s = np.asarray(t), np.abs(np.asarray(v)), np.asarray(sigma_eff)
    lags = []
    for m in cycle_masks(t, period, t_start):
        if np.count_nonzero(m) >= 3 and v[m].max() > v_min:
            lags.append(t[m][np.argmax(v[m])] - t[m][np.argmin(s[m])])
    return float(np.mean(lags)) if lags else float("nan")


def onset_phase(onset_cycles, trough_cycles):
    """Cycles [-0.5, 0.5) from the nearest sigma'_n trough (at trough_cycles [cycles] in each period of the
    forcing clock) to an onset at onset_cycles [cycles]: negative before the trough, positive after."""
    return float((onset_cycles - trough_cycles + 0.5) % 1.0 - 0.5)


def wet_dry_delay(dry, wet, period, v_min=0.0):
    """Fig. 2 delay [s]: slip lag of the wet run minus that of the dry run, each measured against its own
    effective-stress minimum (dry forcing is sin, wet cos, so clock times are not comparable).
    dry, wet: (t, V, sigma'_n, t_start) tuples; v_min [m/s]: count only each run's cycles that peak above
    it (slip_lag), so a run that slips once is timed by its slip, not by the creep of its quiet cycles."""
    return slip_lag(*wet[:3], period, wet[3], v_min) - slip_lag(*dry[:3], period, dry[3], v_min)
