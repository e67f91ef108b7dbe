"""The failure criterion, onsets and modes (analysis/failure.py) on synthetic series with known answers."""
import numpy as np
import pytest

from analysis import failure

VSTAR, TH, T = 1.0, 1e-4, 1.0


def series(kind, n_cycles=6, pts=400):
    t = np.linspace(0, n_cycles * T, n_cycles * pts, endpoint=False)
    ph = 2 * np.pi * t / T
    if kind == "creep":
        v = 1e-5 * (1 + np.sin(ph))
    elif kind == "I":        # fails at t = 2.25, then slips and arrests every cycle
        v = np.where(t < 2, 1e-6, 1e-2 * np.clip(np.sin(ph), 0, None) ** 4)
    elif kind == "II":       # above threshold, modulated by the cycle
        v = np.where(t < 2, 1e-6, 1e-2 * (1.2 + np.sin(ph)))
    else:                    # III: steady sliding with small ripple
        v = np.where(t < 2, 1e-6, 1e-2 * (1 + 0.05 * np.sin(ph)))
    return t, v


@pytest.mark.parametrize("kind,mode", [("creep", "non-failure"), ("I", "I"), ("II", "II"), ("III", "III")])
def test_modes_and_onset(kind, mode):
    t, v = series(kind)
    got, t_fail = failure.classify_mode(t, v, VSTAR, TH, T)
    assert got == mode
    if mode != "non-failure":
        assert 2.0 <= t_fail < 2.1


@pytest.mark.parametrize("kind", ["I", "II", "III"])
def test_mode_does_not_hinge_on_the_threshold(kind):
    t, v = series(kind)
    modes = {failure.classify_mode(t, v, VSTAR, th, T)[0] for th in (3e-5, 1e-4, 3e-4)}
    assert modes == {kind}


def test_max_velocity_and_lags():
    t, v = series("I")
    assert failure.max_velocity(t, v, VSTAR) == pytest.approx(1e-2, rel=1e-3)
    s = 1 - 0.1 * np.sin(2 * np.pi * t / T)                 # weakest at phase pi/2, V peaks at pi/2 too
    assert failure.slip_lag(t[t >= 2], v[t >= 2], s[t >= 2], T, 2.0) == pytest.approx(0.0, abs=2e-3)
    shifted = (t, np.roll(v, 40), s, 2.0)                   # 40 samples = 0.1 T later
    assert failure.wet_dry_delay((t, v, s, 2.0), shifted, T) == pytest.approx(0.1, abs=3e-3)
    quiet = np.where(t < 3, v, 1e-3 * v)                   # slips in one cycle only, creeps after
    late = np.where(t < 3, np.roll(v, 40), 1e-3 * np.roll(v, -40))   # its slip 0.1 T late, its creep early
    all_cycles = failure.wet_dry_delay((t, quiet, s, 2.0), (t, late, s, 2.0), T)
    slipping = failure.wet_dry_delay((t, quiet, s, 2.0), (t, late, s, 2.0), T, v_min=0.1 * v.max())
    assert slipping == pytest.approx(0.1, abs=3e-3) and all_cycles < 0.05
    assert np.isnan(failure.slip_lag(t, quiet, s, T, 2.0, v_min=10 * v.max()))


def test_elastic_oscillation_is_not_failure_but_slip_is():
    t = np.linspace(0, 20, 20000, endpoint=False)
    wobble = 5e-4 * np.sin(2 * np.pi * t / T)                 # large elastic back-and-forth, no net slip
    assert failure.classify_mode(t, wobble, VSTAR, TH, T)[0] != "non-failure"          # instantaneous: fooled
    # the net slip rate over a period (a full window after the ramp, here one period long): creep, no failure
    def windowed(v):
        x = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
        return np.nan_to_num(failure.windowed_slip_rate(t, x, T))
    assert failure.classify_mode(t, windowed(wobble), VSTAR, TH, T, t_ramp=T)[0] == "non-failure"
    slip = wobble + np.where(t > 10, 5e-4, 0.0)              # plus steady sliding from t = 10
    mode, t_fail = failure.classify_mode(t, windowed(slip), VSTAR, TH, T, t_ramp=T)
    assert mode == "III" and 10 < t_fail < 11


def test_slides_start_and_arrest_where_the_rate_crosses_the_threshold():
    """A rate above v_th in the second half of each cycle: one slide per cycle, from phase 0.5 to its end;
    a series that ends sliding has no arrest; a rate that never exceeds v_th has no slide."""
    t = np.arange(0.0, 3.0, 1e-3)                            # ends in the third slide
    rate = np.where((t % 1.0) >= 0.5, 1e-3, 1e-6)
    got = failure.slides(t, rate, VSTAR, TH)
    assert len(got) == 3 and all(abs(s - (k + 0.5)) < 2e-3 for k, (s, _) in enumerate(got))
    assert all(abs(e - (k + 1.0)) < 2e-3 for k, (_, e) in enumerate(got[:2])) and got[2][1] is None
    assert failure.slides(t, -rate, VSTAR, TH) == got                         # the sign of the slip is not asked
    late = failure.slides(t, rate, VSTAR, TH, t_after=1.7)                 # during the slide of cycle 2
    assert len(late) == 2 and abs(late[0][0] - 1.7) < 2e-3 and abs(late[0][1] - 2.0) < 2e-3
    assert failure.slides(t, np.full_like(t, 1e-5), VSTAR, TH) == []


def test_a_slide_less_than_a_period_before_the_end_is_one_the_run_was_stopped_in():
    """One slide per cycle from phase 0.5 to 0.6 (period 1): a series ending 0.3 or 0.9 periods after its last
    slide began was cut short in it; one whose slides stop 1.9 periods before its end (shaken down), or with
    no slide after t_after, was not; a slide under way at the end was."""
    t = np.arange(0.0, 4.4, 1e-3)
    r = np.where(((t % 1.0) >= 0.5) & ((t % 1.0) < 0.6), 1e-3, 1e-6)
    for end, last in ((2.8, 2.5), (3.4, 2.5)):
        m = t < end
        got = failure.slide_at_end(t[m], r[m], VSTAR, TH, 1.0, 0.7)
        assert got is not None and abs(got - last) < 2e-3
    assert failure.slide_at_end(t, np.where(t < 3.0, r, 1e-6), VSTAR, TH, 1.0, 0.7) is None   # quiet from 2.6
    under_way = np.where(t > 4.35, 1e-3, np.where(t < 3.0, r, 1e-6))
    assert abs(failure.slide_at_end(t, under_way, VSTAR, TH, 1.0, 0.7) - 4.35) < 2e-3
    assert failure.slide_at_end(t, np.where(t < 3.0, r, 1e-6), VSTAR, TH, 1.0, 3.6) is None   # none after t_after


def test_slip_history_tells_recurring_slip_from_shakedown():
    t, v = series("I", n_cycles=10)          # slips in every cycle from the third on; 9 complete cycles
    assert failure.slip_history(t, v, VSTAR, TH, T, 0.0) == (7, 9, 0)
    shaken = np.where(t < 5, v, 1e-5 * (1 + np.sin(2 * np.pi * t / T)))   # slips in cycles 3-5, then creeps
    assert failure.slip_history(t, shaken, VSTAR, TH, T, 0.0) == (3, 5, 4)
    assert failure.slip_history(*series("creep"), VSTAR, TH, T, 0.0) == (0, 0, 5)


def test_a_hold_that_runs_to_its_cap_slid_and_one_cut_short_did_not():
    """hold_outcome: slip after the ramp and its mean rate / V* exactly; slid only when the series reaches
    the cap (a crash leaves a shorter series: not an outcome of the draw)."""
    t = np.linspace(0.0, 11.0, 1101)                         # ramp to t = 1, then a hold capped at t = 11
    x = np.where(t > 1.0, 2e-3 * (t - 1.0), 0.0)             # slides at 2e-3 m/s after the ramp
    slid, slip, rate = failure.hold_outcome(t, x, VSTAR, 1.0, 11.0)
    assert slid and slip == pytest.approx(2e-2) and rate == pytest.approx(2e-3 / VSTAR)
    assert not failure.hold_outcome(t[:600], x[:600], VSTAR, 1.0, 11.0)[0]
    assert failure.hold_outcome(t[:50], x[:50], VSTAR, 1.0, 11.0) == (False, 0.0, 0.0)   # still in its ramp


def test_contact_network_tells_load_free_contacts_and_rattlers_from_the_bearing_network():
    """A triangle of gouge grains 1-3 pressed between wall grains 10, 11 (forces ~1 N), a rattler 4 touching
    grain 1 with 1e-4 N (load-free), and a free grain 5: the rattler's contact is the only load-free one,
    grains 4 and 5 are the rattlers, 5 the free one, and the bearing coordination counts 1-3 only."""
    from analysis.contacts import network
    id1 = [1, 2, 3, 1, 2, 4]
    id2 = [2, 3, 1, 10, 11, 1]
    fn = [1.0, 1.2, 0.8, 1.1, 0.9, 1e-4]
    n = network(id1, id2, fn, gouge=[1, 2, 3, 4, 5])
    assert (n["contacts"], n["weak"], n["bearing"], n["rattlers"], n["free"]) == (6, 1, 5, 2, 1)
    assert n["z_bearing"] == (3 + 3 + 2) / 3
    # a body force that presses the rattler harder makes its contact bear load
    m = network(id1, id2, fn[:-1] + [0.5], gouge=[1, 2, 3, 4, 5])
    assert (m["weak"], m["bearing"], m["rattlers"]) == (0, 6, 2)


def test_the_summary_flags_a_run_the_stop_rule_ended_in_a_slide():
    """A synthetic cyclic run (period 1 s, windowed rate over 0.05 s) slipping 1e-3 V* over phase 0.5-0.6 of
    cycles 0 and 2, stopped at 2.7 cycles by a 2-cycle stop rule: flagged, its last slide from 2.5 cycles;
    the same stopped at 2.4 (its last slide in cycle 0) or run to its whole duration is not flagged."""
    from analysis.summary import summarize
    from tests.study_helpers import full_config
    cfg = {"forcing.kind": "cyclic_sigma", "forcing.frequency": 1.0, "load.tau_over_sigma0": 0.5, "layer.seed": 1,
           "forcing.mean_over_sigma0": 0.8, "forcing.amplitude_over_sigma0": 0.07, "failure.velocity_over_vstar": TH,
           "failure.window_t0": 0.05, "failure.stop_cycles": 2.0, "forcing.cycles": 4.0, "grains.d": 1.0}
    cfg = full_config(cfg)
    attrs = dict(config=cfg, t0=1.0, vstar=VSTAR, period=T, ramp_time=0.0, f_sim=1.0)

    def run(t_end, c=cfg):
        t = np.arange(0.0, t_end, 1e-3)
        ph = t % 1.0
        v = np.where((ph >= 0.5) & (ph < 0.6) & (np.floor(t) != 1.0), 1e-3, 0.0)
        x = np.concatenate([[0.0], np.cumsum(v[1:] * np.diff(t))])
        s = dict(t=t, x_top=x, vx_top=v, phi=np.full_like(t, 0.18), h=np.ones_like(t))
        return summarize(dict(attrs, config=c), s, {})
    got = run(2.7)
    assert got["mode"] == "I" and got["slide_at_stop"] and abs(got["late_slide_cycles"] - 2.5) < 0.06
    assert not run(2.4)["slide_at_stop"]
    assert not run(2.7, dict(cfg, **{"forcing.cycles": 2.7}))["slide_at_stop"]      # ran its whole duration


def test_the_summary_reads_the_slip_after_the_first_cycle_and_the_slides_durations():
    """Slips of 1e-3 V* over phase 0.5-0.6 (0.1 T), read by a 0.05 T window: each slide lasts 0.1 + 0.05 T less
    the windows whose overlap is under 1/10 of the pulse's rate (2 x 0.005 T), 0.14 T; the rate after the first
    cycle is the later slips' 1e-3 V*, or 0 where only the first cycle slips."""
    from analysis.summary import summarize
    from tests.study_helpers import full_config
    cfg = {"forcing.kind": "cyclic_sigma", "forcing.frequency": 1.0, "load.tau_over_sigma0": 0.5, "layer.seed": 1,
           "forcing.mean_over_sigma0": 0.8, "forcing.amplitude_over_sigma0": 0.07, "failure.velocity_over_vstar": TH,
           "failure.window_t0": 0.05, "failure.stop_cycles": 0.0, "forcing.cycles": 4.0, "grains.d": 1.0}
    cfg = full_config(cfg)
    attrs = dict(config=cfg, t0=1.0, vstar=VSTAR, period=T, ramp_time=0.0, f_sim=1.0)

    def run(cycles_slipping):
        t = np.arange(0.0, 4.0, 1e-4)
        v = np.where((t % 1.0 >= 0.5) & (t % 1.0 < 0.6) & np.isin(np.floor(t), cycles_slipping), 1e-3, 0.0)
        x = np.concatenate([[0.0], np.cumsum(v[1:] * np.diff(t))])
        s = dict(t=t, x_top=x, vx_top=v, phi=np.full_like(t, 0.18), h=np.ones_like(t))
        return summarize(attrs, s, {})
    recurring, once, never = run([0, 2]), run([0]), run([])
    assert recurring["slide_periods"] == pytest.approx(0.14, abs=2e-3) == once["slide_periods"]
    assert recurring["after_first_vmax"] == pytest.approx(1e-3, rel=1e-2)
    assert once["first_cycle_vmax"] == pytest.approx(1e-3, rel=1e-2) and once["after_first_vmax"] < 1e-9
    assert np.isnan(never["slide_periods"]) and never["after_first_vmax"] < 1e-9


def test_onset_phase_counts_from_the_nearest_trough():
    assert failure.onset_phase(0.61, 0.75) == pytest.approx(-0.14)
    assert failure.onset_phase(2.80, 0.75) == pytest.approx(0.05)        # a later cycle's trough
    assert failure.onset_phase(1.30, 0.75) == pytest.approx(-0.45)       # nearer the next trough than the last
    assert failure.onset_phase(0.25, 0.75) == pytest.approx(-0.5)        # half way: [-0.5, 0.5)


def test_harmonic_reads_a_sinusoids_mean_amplitude_and_lag():
    from analysis.cycles import harmonic, harmonic_ratio
    t = np.linspace(0.0, 3.5, 7001)
    y = 2.0 + 0.5 * np.cos(2 * np.pi * t - 0.3) + 0.1 * np.cos(6 * np.pi * t)   # a third harmonic: ignored
    x = np.cos(2 * np.pi * t)
    mean, amp, n = harmonic(t, y, 1.0, 0.25)
    assert n == 3 and mean == pytest.approx(2.0, abs=1e-3) and amp == pytest.approx(0.5 * np.exp(-0.3j), abs=1e-3)
    ratio, _ = harmonic_ratio(t, y, x, 1.0, 0.25)
    assert abs(ratio) == pytest.approx(0.5, abs=1e-3) and np.angle(ratio) == pytest.approx(-0.3, abs=1e-3)
    assert np.isnan(harmonic_ratio(t[::1000], y[::1000], x[::1000], 1.0, 0.0)[0])   # 2 samples a cycle


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_online_and_offline_onsets_agree(seed):
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.5, 1.5, 3000)) * 1e-3
    v = np.where(rng.uniform(size=t.size) < 0.3, 2e-3, 0.0)
    v[1800:] = 3e-3                                            # continuous sliding from sample 1800
    x = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    off = failure.slip_onsets(t, x, 1.0, 1e-3, 0.02, 0.3, t_after=0.1)
    tr = failure.OnsetTracker(1.0, 1e-3, 0.02, 0.3, t_after=0.1)
    for a, b in zip(t, x):
        tr.update(a, b)
    assert off == (tr.first, tr.sliding)
    assert off[0] is not None and off[0] < off[1] <= t[1800] + 0.02 + 2e-3


def test_rest_test_needs_slip_and_thickness_at_rest_over_a_window():
    t = np.linspace(0, 10, 1001)
    x = np.where(t < 4, 1e-3 * t, 4e-3)
    h = np.where(t < 6, 1.0 - 1e-3 * t, 1.0 - 6e-3)
    rt = failure.RestTest(1e-5, 1.0, t_after=0.5)
    at = [rt.update(a, b, c) for a, b, c in zip(t, x, h)]
    assert rt.since == pytest.approx(7.0, abs=0.02)            # thickness settles last, then one window
    assert not any(at[:690]) and all(at[701:])
