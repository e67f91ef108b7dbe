"""Per-run summary used by the frequency figures, the results records and docs/results.md.

summarize(attrs, series, profiles) -> one dict of numbers per run:
- every run: kind, frequency, phi0, max V/V* after the ramp, wall seconds, tau = 0 flag;
- cyclic runs: the cycles one by one (``per_cycle``: analysis.cycle_slips, peak rates, slip, arrest and dphi of
  each; ``cycles_after_slip``: whole cycles observed after the first failing one; ``samples_per_cycle`` of the
  series they were read from); mode and onset (analysis.failure.classify_mode on the net slip rate of the top wall over
  min(T, failure.window_t0) -- the recorder's criterion), onset in t0 and in cycles, phi_f, ratchet
  drift per cycle (pre-failure), peak Delta h/h0, the first cycle's max net slip rate / V*
  (``first_cycle_vmax``: max net slip rate over the windows that end within one window of the first
  cycle's end -- the start's imprint; ``first_cycle_vmax_inst``: max |V| in the first cycle), the max net slip
  rate / V* over the windows that end later (``after_first_vmax``: the cyclic steady state's slip), the median
  duration of its slides in periods (``slide_periods``: analysis.failure.slides, a slide under way at the end
  counted to there; NaN without a slide), the hold before the cycles
  (``hold_t0``), which cycles slip (``slip_cycles``, ``last_slip_cycle``, ``quiet_cycles``:
  analysis.failure.slip_history), whether the stop rule ended the run in a slide (``slide_at_stop``: its
  last slide after the onset began less than a period before the end, at ``late_slide_cycles``:
  analysis.failure.slide_at_end), time-averaged momentum-balance magnitudes (pre-failure, Eq. 18);
- ramps: the thresholds by both criteria (analysis.thresholds.ramp_thresholds);
- velocity-driven runs (the clocks): the steady friction and a velocity step's relaxation (analysis.clocks);
- holds (a start from rest): ``at_rest`` (the recorder's ``at_rest_t0``), ``slid`` (ran to start.max_hold_t0
  without rest: mode MEAN_LOAD_SLIDE), ``slip_d`` (net slip after the ramp [d]) and ``slip_rate`` (its mean / V*).
"""
from collections.abc import Mapping

import numpy as np

from analysis import clocks, cycle_slips, dilation, failure, momentum
from analysis.thresholds import ramp_thresholds
from physics.forcing import criterion_window, is_hold, is_periodic, is_ramp, is_velocity
from configs import params_of

__all__ = ["Summary", "SUMMARY_KEYS", "summarize", "slip_rate", "failure_window", "same_trajectory", "outcome_lines"]


SUMMARY_KEYS = (
    # every run
    "kind", "frequency", "f_sim", "phi0", "seconds", "tau0", "seed", "prep", "replicate", "start", "hold_t0", "mean",
    "amplitude", "sim_t0", "mode", "vmax",
    # cyclic runs (and the ramps' onset)
    "t_fail", "t_fail_t0", "t_fail_cycles", "vmax_rate", "first_cycle_vmax", "first_cycle_vmax_inst",
    "after_first_vmax", "slide_periods", "phi_f", "dh_max", "drift", "cycles", "slip_cycles", "last_slip_cycle",
    "quiet_cycles", "late_slide_cycles", "slide_at_stop", "per_cycle", "cycles_after_slip", "samples_per_cycle",
    "momentum",
    # ramps (analysis.thresholds.ramp_thresholds)
    "first", "sliding", "mu_first", "mu_sliding", "phi_first", "phi_sliding", "h0_over_d", "arrested_slips",
    # holds (a start from rest)
    "slid", "at_rest", "slip_d", "slip_rate",
    # velocity-driven runs (analysis.clocks.velocity_run)
    "velocity_over_vstar", "t_step_t0", "steady", "steady_rule", "relaxation", "lag",
)
_KEYSET = frozenset(SUMMARY_KEYS)


class Summary(Mapping):
    """What one run found: a read-only mapping of the declared SUMMARY_KEYS (those of its kind present), also read
    as attributes (``m.mode``). A key that is not declared fails at once, by item, ``get`` or attribute; a
    declared key the run's kind has not is absent (``m.get(k)`` is None). ``dict(m)`` is its JSON form."""
    __slots__ = ("_d",)

    def __init__(self, values=(), **more):
        d = dict(values, **more)
        bad = sorted(set(d) - _KEYSET)
        if bad:
            raise KeyError("summary key %r is not declared in analysis/summary.py SUMMARY_KEYS" % bad[0])
        object.__setattr__(self, "_d", d)

    def _check(self, key):
        if key not in _KEYSET:
            raise KeyError("summary key %r is not declared in analysis/summary.py SUMMARY_KEYS" % (key,))

    def __getitem__(self, key):
        self._check(key)
        return self._d[key]

    def get(self, key, default=None):
        self._check(key)
        return self._d.get(key, default)

    def __getattr__(self, key):
        if key.startswith("_"):
            raise AttributeError(key)
        self._check(key)
        return self._d.get(key)

    def __setattr__(self, key, value):
        raise AttributeError("a Summary is read-only: Summary(m, %s=...) makes a new one" % key)

    def __iter__(self):
        return iter(self._d)

    def __len__(self):
        return len(self._d)

    def __repr__(self):
        return "Summary(%r)" % self._d


def failure_window(attrs):
    """The failure criterion's window W [s]: failure.window_t0 t0, at most one period for a cyclic run."""
    c = params_of(attrs)
    window_t0 = c.failure.window_t0   # records made before the key: its value
    return criterion_window(c.forcing.kind, window_t0, attrs["t0"], attrs["period"])


def slip_rate(attrs, s):
    """Net slip rate of the top wall [m/s] over failure_window (the trailing window); 0 where less than a
    window has elapsed."""
    return np.nan_to_num(failure.windowed_slip_rate(s["t"], s["x_top"], failure_window(attrs)), nan=0.0)


def _median_slide(t, rate, vstar, v_th, period, t_after):
    """Median duration [periods] of the slides after t_after (analysis.failure.slides; one under way at the end
    counted to there: a lower bound), NaN if there is none."""
    got = failure.slides(t, rate, vstar, v_th, t_after)
    end = float(np.asarray(t)[-1])
    return float(np.median([((e if e is not None else end) - b) / period for b, e in got])) if got else float("nan")


def summarize(attrs, s, prof):
    """The Summary of one run from its attrs, series and profiles (module docstring)."""
    return Summary(_summary_dict(attrs, s, prof))


def _summary_dict(attrs, s, prof):
    c = params_of(attrs)
    t0, vstar, period, ramp = attrs["t0"], attrs["vstar"], attrs["period"], attrs["ramp_time"]
    v_th = c.failure.velocity_over_vstar
    cyclic = is_periodic(c.forcing.kind)
    rate = slip_rate(attrs, s) if "x_top" in s else np.asarray(s["vx_top"])
    out = dict(kind=c.forcing.kind, frequency=c.forcing.frequency, f_sim=attrs["f_sim"],
               phi0=float(s["phi"][0]), seconds=float(attrs.get("wall_seconds", np.nan)),
               tau0=c.load.tau_over_sigma0 == 0, seed=int(c.layer.seed), prep=c.prep.kind,
               replicate=int(c.start.replicate), start=c.start.kind,
               hold_t0=float(attrs.get("hold_t0", np.nan)), mean=c.forcing.mean_over_sigma0,
               amplitude=c.forcing.amplitude_over_sigma0, sim_t0=float((s["t"][-1] - ramp) / t0))
    if is_ramp(c.forcing.kind):
        out.update(mode="ramp", **ramp_thresholds(attrs, s))
        t_fail = failure.failure_onset(s["t"], rate, vstar, v_th, ramp)
        out.update(t_fail=t_fail, t_fail_t0=(t_fail - ramp) / t0 if t_fail is not None else None,
                   vmax=failure.max_velocity(s["t"], s["vx_top"], vstar, ramp),
                   phi_f=dilation.failure_porosity(s["t"], s["phi"], t_fail), drift=float("nan"),
                   dh_max=float(np.max(dilation.thickness_change(s["h"]))))
        return out
    if is_velocity(c.forcing.kind):      # the clocks' runs (analysis/clocks.py): no failure to look for
        out.update(mode="velocity", vmax=failure.max_velocity(s["t"], s["vx_top"], vstar, ramp),
                   **clocks.velocity_run(attrs, s, prof))
        return out
    if is_hold(c.forcing.kind):
        slid, slip, rate = failure.hold_outcome(s["t"], s["x_top"], vstar, ramp, ramp + c.start.max_hold_t0 * t0)
        out.update(mode=failure.MEAN_LOAD_SLIDE if slid else "none", slid=slid, at_rest="at_rest_t0" in attrs,
                   slip_d=slip / c.grains.d, slip_rate=rate,
                   vmax=failure.max_velocity(s["t"], s["vx_top"], vstar, ramp))
        return out
    if cyclic:
        mode, t_fail = failure.classify_mode(s["t"], rate, vstar, v_th, period, ramp)
    else:
        mode, t_fail = "none", None
    end = t_fail if t_fail is not None else s["t"][-1]
    after = s["t"] >= ramp
    if cyclic:
        out.update(zip(("slip_cycles", "last_slip_cycle", "quiet_cycles"),
                       failure.slip_history(s["t"], rate, vstar, v_th, period, ramp)))
        late = failure.slide_at_end(s["t"], rate, vstar, v_th, period, t_fail) if t_fail is not None else None
        gap = 1.5 * (s["t"][-1] - s["t"][-2]) if s["t"].size > 1 else 0.0     # the last sample ends the duration
        stopped = (c.failure.stop_cycles > 0 or c.failure.observe_cycles > 0) and \
            s["t"][-1] + gap < ramp + c.forcing.cycles * period
        out.update(late_slide_cycles=(late - ramp) / period if late is not None else None,
                   slide_at_stop=bool(stopped and late is not None))
        rows = cycle_slips.per_cycle(s["t"], s["x_top"], s["vx_top"], s["phi"], rate, period, ramp, vstar, v_th, c.d)
        n_after = cycle_slips.cycles_after_first(rows)
        out.update(per_cycle=cycle_slips.compact(rows), cycles_after_slip=n_after,
                   samples_per_cycle=float(np.sum(after) / max((s["t"][-1] - ramp) / period, 1e-300)))
    # the first cycle's slip, seen by the windowed rate up to one window after the cycle's end
    w = failure_window(attrs) if cyclic else 0.0
    first = after & (s["t"] <= ramp + period + w) if cyclic else after
    later = after & ~first
    out.update(mode=mode, t_fail=t_fail, t_fail_t0=(t_fail - ramp) / t0 if t_fail is not None else None,
               t_fail_cycles=(t_fail - ramp) / period if (t_fail is not None and cyclic) else None,
               vmax=failure.max_velocity(s["t"], s["vx_top"], vstar, ramp),
               vmax_rate=float(np.max(np.abs(rate[after])) / vstar) if after.any() else float("nan"),
               first_cycle_vmax=float(np.max(np.abs(rate[first])) / vstar) if first.any() else float("nan"),
               first_cycle_vmax_inst=float(np.max(np.abs(s["vx_top"][first])) / vstar) if first.any() else float("nan"),
               after_first_vmax=float(np.max(np.abs(rate[later])) / vstar) if later.any() else float("nan"),
               slide_periods=_median_slide(s["t"], rate, vstar, v_th, period, ramp) if cyclic else float("nan"),
               phi_f=dilation.failure_porosity(s["t"], s["phi"], t_fail),
               dh_max=float(np.max(dilation.thickness_change(s["h"][after]))) if after.any() else float("nan"),
               drift=dilation.ratchet_drift(s["t"], s["phi"], period, ramp, end) if cyclic else float("nan"),
               cycles=float((s["t"][-1] - ramp) / period) if cyclic else float("nan"))
    if "sigma_yy" in prof and prof["t"].size > 2:
        terms = momentum.momentum_terms(prof, c.grains.E, c.grains.d, attrs["y_bottom"])
        mask = (prof["t"] > ramp) & (prof["t"] < end)
        out["momentum"] = momentum.mean_magnitudes(terms, mask if mask.any() else None)
    return out


def same_trajectory(m1, m2):
    """Two runs' summaries show the same trajectory up to the onset: the same hold to rest, onset and
    first-cycle max rate (a start re-made by other code is another draw: docs/choices.md, "Where a run is
    reproducible")."""
    def same(x, y):
        return (x is None and y is None) or (x is not None and y is not None and abs(x - y) <= 1e-9 * max(abs(x), abs(y), 1e-300))
    return all(same(m1.get(k), m2.get(k)) for k in ("hold_t0", "t_fail", "first_cycle_vmax"))


def outcome_lines(attrs, m):
    """What a run found, in words (its summary m = summarize(...), its attrs): for a cyclic run whether it
    failed by the criterion, the onset [t0, cycles], the mode, the max windowed slip rate, phi0 -> phi_f, and
    whether it ran long enough to decide (continuous sliding needs failure.sustain_t0 after the onset); a
    ramp's thresholds; a hold's rest or slide; a velocity run's steady friction and relaxation."""
    c = params_of(attrs)
    kind, name = c.forcing.kind, attrs.get("run_name", "run")
    if m.get("mode") == "ramp":
        return ["%s: quasi-static ramp; first slip at sigma'_n/sigma0 = %s, continuous sliding from %s"
                % (name, _num(m.get("first"), "%.4f"), _num(m.get("sliding"), "%.4f"))]
    if m.get("mode") == "velocity":
        st, r = m.get("steady"), m.get("relaxation")
        out = ["%s: steady sliding at %g V*: %s" % (name, m["velocity_over_vstar"], "mu = %.4f +- %.4f at I = %.3g, "
               "from %.0f t0 on (%.2f of strain)" % (st["mu"], st["mu_se"], st["inertial"], st["start_t0"], st["strain"])
               if st else "no steady window (too short a run)")]
        if r:
            out.append("  relaxation after %d velocity steps: tau1 = %.0f t0 [%.0f, %.0f], zeta_v = %.0f t0"
                       % (r["steps"], r["tau1_t0"], r["tau1_lo"], r["tau1_hi"], r["zeta_v_t0"]))
        lag = m.get("lag")
        if lag:
            out.append("  phase lag behind the wall over %d periods: zeta_v = %.0f t0 [%.0f, %.0f]"
                       % (lag["periods"], lag["zeta_v_t0"], lag["zeta_lo"], lag["zeta_hi"]))
        return out
    if is_hold(kind):
        return ["%s: start from rest: %s" % (name, "slid at the mean load (the draw's outcome, no cycle)" if m.get("slid")
                                             else "at rest after its ramp")]
    if not is_periodic(kind):
        return ["%s: %s run, max V/V* %s" % (name, kind, _num(m.get("vmax"), "%.3g"))]
    run_t0 = m.get("sim_t0", float("nan"))
    sustain = c.failure.sustain_t0
    failed = m.get("t_fail") is not None
    out = ["%s: %s by the criterion (windowed net slip rate > %g V*)%s" % (
        name, "failed" if failed else "did not fail", c.failure.velocity_over_vstar,
        "; onset %.0f t0 = %.3f cycles; mode %s" % (m["t_fail_t0"], m["t_fail_cycles"], m["mode"]) if failed else ""),
        "  max windowed rate %s V* (first cycle %s); phi %.4f -> %s; %.1f cycles, %.0f t0 run"
        % (_num(m.get("vmax_rate"), "%.3g"), _num(m.get("first_cycle_vmax"), "%.3g"), m["phi0"],
           _num(m.get("phi_f"), "%.4f") if failed else "(no onset)", m.get("cycles", float("nan")), run_t0)]
    if run_t0 < sustain:
        out.append("  too short to decide: %.0f t0 run, shorter than failure.sustain_t0 = %g t0, so it cannot show "
                   "continuous sliding (Mode III) whatever it does" % (run_t0, sustain))
    elif failed and m.get("slide_at_stop"):
        out.append("  provisional: the stop rule ended it less than a period after a slide began (docs/analysis.md)")
    return out


def _num(x, fmt):
    return "-" if x is None or x != x else fmt % x
