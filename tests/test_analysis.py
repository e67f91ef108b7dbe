"""Analysis functions on synthetic series with known answers."""
import numpy as np
import pytest

from analysis import accuracy, dilation, failure, momentum, stability, timescales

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


def test_ratchet_drift_and_failure_porosity():
    t = np.linspace(0, 10, 4000, endpoint=False)
    phi = 0.185 + 2e-4 * t / T + 1e-3 * np.sin(2 * np.pi * t)   # 2e-4 per cycle plus a reversible loop
    assert dilation.ratchet_drift(t, phi, T, 0.0) == pytest.approx(2e-4, rel=1e-3)
    assert dilation.ratchet_drift(t, 0.185 + 1e-3 * np.sin(2 * np.pi * t), T, 0.0) == pytest.approx(0, abs=1e-9)
    assert dilation.failure_porosity(t, phi, 5.0) == pytest.approx(0.186, abs=1e-6)
    assert dilation.thickness_change(np.array([2.0, 2.2]))[1] == pytest.approx(0.1)


def test_chen_spiers_limits_and_fit():
    assert dilation.chen_spiers_mu(0.2, 0.5, 1.0, 0.2) == pytest.approx(0.5)       # at phi_c: mu_sc
    phi = np.linspace(0.17, 0.2, 20)
    mu = dilation.chen_spiers_mu(phi, 0.3, 2.0, 0.21)
    assert np.all(np.diff(mu) < 0)                                                  # d mu / d phi < 0
    assert dilation.fit_chen_spiers(phi, mu, 0.3) == pytest.approx((2.0, 0.21), rel=1e-4)


def test_timescales_of_table1():
    # paper Sec. 3.4: zeta_v ~ 1e4 t0 ~ 0.04 s with lambda = 232.5 t0, h = 48 d, sigma' ~ 0.75 sigma0
    t0 = 3.63e-6
    z = timescales.zeta_v(2640, 0.185, 0.48, 0.75e7, 232.5 * t0)
    assert 0.02 < z < 0.05
    assert timescales.zeta_p(1e-9, 0.185, 1e-3, 0.48, 1e-11) == pytest.approx(0.185e-12 * 0.2304 / 1e-11)
    v = np.linspace(0.1, 1, 50)
    mu_k, lam, r2 = timescales.fit_lambda(v, np.full(50, 0.5), 0.3 + 0.01 * v / 0.5)
    assert (mu_k, lam, r2) == pytest.approx((0.3, 0.01, 1.0))


def test_momentum_terms_of_known_profiles():
    y = np.linspace(0, 1, 11)[None, :].repeat(3, axis=0)
    t = np.array([0.0, 1.0, 2.0])
    prof = dict(t=t, y_centre=y, density=np.full_like(y, 2.0), vx=np.zeros_like(y), vy=np.sqrt(y) * t[:, None],
                sigma_yy=5.0 * y)
    terms = momentum.momentum_terms(prof, E=1.0, d=1.0)
    assert np.allclose(terms["stress"], 5.0)                           # d(5y)/dy, compression positive
    assert np.allclose(terms["kinetic"][1], 1.0, atol=1e-12)          # d/dy(1/2 2 y t^2) at t = 1
    assert np.allclose(terms["inertia"][1], 2.0 * np.sqrt(y[1]))      # rho dv/dt
    assert np.all(terms["seepage"] == 0)
    assert momentum.mean_magnitudes(terms)["stress"] == pytest.approx(5.0)


def test_momentum_balance_closes_on_a_layer_at_rest_and_on_a_standing_wave():
    """Eq. 18 with sigma' compression-positive (the paper's Eq. 17): a drained layer at rest carries the
    seepage force in its skeleton (sigma' + P uniform), and a dry standing wave's stress gradient drives
    its acceleration; either way the four terms sum to zero, which a wrong sign doubles instead."""
    t = np.array([0.0, 1.0, 2.0])
    y = np.linspace(0.0, 1.0, 11)[None, :].repeat(t.size, axis=0)
    grid_y = np.linspace(0.0, 1.0, 21)
    P = np.tile((10.0 - 3.0 * grid_y)[None, :, None], (t.size, 1, 4))      # (samples, ny, nx), linear in y
    rest = dict(t=t, y_centre=y, density=np.full_like(y, 2.0), vx=np.zeros_like(y), vy=np.zeros_like(y),
                sigma_yy=2.0 + 3.0 * y, P_grid=P, grid_dy=np.full(t.size, 0.05))
    terms = momentum.momentum_terms(rest, E=1.0, d=1.0, y0=0.0)
    assert np.allclose(terms["seepage"], -3.0) and np.allclose(terms["stress"], 3.0)
    assert np.allclose(terms["residual"], 0.0, atol=1e-12)

    rho, amp, k, w = 3.0, 1e-6, np.pi, 2 * np.pi                            # v_y = amp sin(ky) cos(wt)
    t = np.linspace(0.0, 1.0, 401)
    y = np.linspace(0.0, 1.0, 201)[None, :].repeat(t.size, axis=0)
    vy = amp * np.sin(k * y) * np.cos(w * t)[:, None]
    sig = -rho * amp * w / k * np.cos(k * y) * np.sin(w * t)[:, None]      # rho dv/dt = -d sigma'/dy
    wave = dict(t=t, y_centre=y, density=np.full_like(y, rho), vx=np.zeros_like(y), vy=vy, sigma_yy=sig)
    terms = momentum.momentum_terms(wave, E=1.0, d=1.0)
    inner = (slice(1, -1), slice(1, -1))                                   # central differences only
    scale = np.max(np.abs(terms["inertia"][inner]))
    assert scale == pytest.approx(rho * amp * w, rel=1e-3)
    assert np.max(np.abs(terms["residual"][inner])) < 1e-3 * scale


def test_error_norms_and_stability_checks():
    s = dict(t=np.arange(5.0), t_forcing=np.arange(5.0), vx_top=np.ones(5), phi=np.full(5, 0.2))
    r = dict(s, vx_top=np.full(5, 2.0), phi=np.full(5, 0.21))
    assert accuracy.velocity_error(s, r, 1.0) == pytest.approx((0.5, 1.0))
    assert accuracy.porosity_error(s, r) == pytest.approx(0.01)
    attrs = dict(config={"load.sigma0": 1e7, "grains.E": 1e10}, vstar=1e3, length=1.0, thickness_D=0.01)
    good = dict(vx_top=np.zeros(3), vy_top=np.zeros(3), h=np.ones(3), e_kin=np.zeros(3))
    assert stability.violations(attrs, good) == []
    assert stability.violations(attrs, dict(good, vx_top=np.array([0, np.nan, 0]))) == ["vx_top is not finite"]
    assert "wall speed" in stability.violations(attrs, dict(good, vx_top=np.array([0, 500.0, 0])))[0]


def test_elastic_oscillation_is_not_failure_but_slip_is():
    t = np.linspace(0, 20, 20000, endpoint=False)
    wobble = 5e-4 * np.sin(2 * np.pi * t / T)                 # large elastic back-and-forth, no net slip
    assert failure.classify_mode(t, wobble, VSTAR, TH, T)[0] != "non-failure"          # instantaneous: fooled
    # averaged over a period (a full window after the ramp, here one period long): creep, no failure
    assert failure.classify_mode(t, wobble, VSTAR, TH, T, t_ramp=T, window=T)[0] == "non-failure"
    slip = wobble + np.where(t > 10, 5e-4, 0.0)              # plus steady sliding from t = 10
    mode, t_fail = failure.classify_mode(t, slip, VSTAR, TH, T, t_ramp=T, window=T)
    assert mode == "III" and 10 < t_fail < 11
    assert np.allclose(failure.running_mean(t, np.full_like(t, 2.0), 1.0), 2.0)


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


def test_stress_swing_is_the_half_range_of_each_slab_in_the_window():
    """A standing quarter wave: slab k swings as A cos(pi/2 * y_k) about a mean; the window picks whole
    periods, so the half-range is A cos(...) per slab; outside the window a large excursion is ignored."""
    t = np.linspace(0.0, 3.0, 601)
    y = np.linspace(0.0, 0.9, 10)
    amp = 0.2 * np.cos(np.pi / 2 * y)
    sig = 0.8 + np.outer(np.sin(2 * np.pi * t), amp)
    sig[t > 2.5] += 5.0                                                     # after the window
    got = momentum.stress_swing(t, sig, 0.0, 2.0)
    assert np.allclose(got, amp, rtol=1e-3)
    assert np.all(np.isnan(momentum.stress_swing(t, sig, 10.0, 11.0)))


def test_stress_wave_recovers_a_damped_travelling_wave():
    """sigma = A e^{-a z} cos(w t - k z) travelling down from the top at c = w / k: the fit returns the
    amplitudes per slab and c; a standing (in-phase) swing has no travel (infinite speed)."""
    f, c, a = 1000.0, 1900.0, 2.0
    w, k = 2 * np.pi * f, 2 * np.pi * f / c
    t = np.linspace(0.0, 3e-3, 90)
    y = np.linspace(0.02, 0.46, 12)
    z = y[-1] - y                                                           # distance from the loaded top
    sig = 8e6 + 7e5 * np.exp(-a * z) * np.cos(np.outer(w * t, np.ones_like(z)) - k * z)
    amp, phase, speed = momentum.stress_wave(t, sig, y, 1.0 / f, 0.0, 3e-3)
    assert np.allclose(amp, 7e5 * np.exp(-a * z), rtol=1e-6) and abs(speed - c) < 1e-6 * c
    standing = 8e6 + np.outer(np.sin(w * t), 7e5 * np.cos(z))
    assert momentum.stress_wave(t, standing, y, 1.0 / f, 0.0, 3e-3)[2] > 1e9


def test_a_hold_that_runs_to_its_cap_slid_and_one_cut_short_did_not():
    """hold_outcome: slip after the ramp and its mean rate / V* exactly; slid only when the series reaches
    the cap (a crash leaves a shorter series: not an outcome of the draw)."""
    t = np.linspace(0.0, 11.0, 1101)                         # ramp to t = 1, then a hold capped at t = 11
    x = np.where(t > 1.0, 2e-3 * (t - 1.0), 0.0)             # slides at 2e-3 m/s after the ramp
    slid, slip, rate = failure.hold_outcome(t, x, VSTAR, 1.0, 11.0)
    assert slid and slip == pytest.approx(2e-2) and rate == pytest.approx(2e-3 / VSTAR)
    assert not failure.hold_outcome(t[:600], x[:600], VSTAR, 1.0, 11.0)[0]
    assert failure.hold_outcome(t[:50], x[:50], VSTAR, 1.0, 11.0) == (False, 0.0, 0.0)   # still in its ramp


@pytest.mark.parametrize("f,c,q", [(1000.0, 1800.0, 1.6), (5000.0, 1750.0, 2.4), (10000.0, 2000.0, 20.0)])
def test_column_fit_recovers_the_speed_and_quality_factor_of_a_damped_column(f, c, q):
    """A profile made by column_profile (23 slabs of a 0.47 m column, fixed at the bottom) gives back its
    c and Q; the bottom/top ratio of an undamped column at its quarter-wave frequency diverges."""
    h, w = 0.47, 2 * np.pi * f
    s = np.linspace(0.01, 0.46, 23)
    z = 3.0 * np.exp(0.4j) * momentum.column_profile(s, h, w, c, q)
    got_c, got_q, rms = momentum.column_fit(s, np.abs(z), -np.angle(z), h, w)
    assert got_c == pytest.approx(c, rel=1e-3) and got_q == pytest.approx(q, rel=1e-2) and rms < 1e-4
    assert abs(momentum.column_profile(0.0, h, 2 * np.pi * c / (4 * h), c, 1e12)) > 1e6


def test_column_over_window_reads_a_run_s_profiles_between_two_times():
    """Profiles of a damped column (c, Q) sampled 20 times a period, plus a mean load and a drift, whose
    amplitude changes after t = 5 periods: each window gives back its own c and Q and counts its profiles."""
    f, h, y_bottom = 10000.0, 0.47, 0.012
    period, w = 1.0 / f, 2 * np.pi * f
    s = np.linspace(0.01, 0.46, 23)
    t = np.arange(0.0, 10 * period, period / 20)
    z1 = 5e4 * momentum.column_profile(s, h, w, 1950.0, 2.9)
    z2 = 5e4 * momentum.column_profile(s, h, w, 1900.0, 8.0)
    z = np.where((t < 5 * period)[:, None], z1[None, :], z2[None, :])
    sig = 8e5 + 1e3 * t[:, None] / period + np.real(z * np.exp(1j * w * t)[:, None])
    prof = dict(t=t, sigma_yy=sig, y_centre=np.tile(s + y_bottom, (t.size, 1)))
    attrs = dict(period=period, y_bottom=y_bottom, h0=h)
    first = momentum.column_over_window(attrs, prof, 0.0, 4.99 * period)
    second = momentum.column_over_window(attrs, prof, 5 * period, 10 * period)
    assert first["c"] == pytest.approx(1950.0, rel=1e-3) and first["Q"] == pytest.approx(2.9, rel=1e-2)
    assert second["c"] == pytest.approx(1900.0, rel=1e-3) and second["Q"] == pytest.approx(8.0, rel=1e-2)
    assert first["profiles"] == 100 and second["ratio"] == pytest.approx(abs(z2[0]) / abs(z2[-1]), rel=1e-6)
    assert np.isnan(momentum.column_over_window(attrs, prof, 0.0, 3 * period / 20)["Q"])   # 4 profiles: too few


@pytest.mark.parametrize("f, c, q", [(1000.0, 1700.0, 1.6), (1000.0, 1750.0, 12.0), (10000.0, 1900.0, 2.3),
                                     (10000.0, 2000.0, 12.0)])
def test_column_from_ratio_reads_c_and_q_from_the_fixed_wall_alone(f, c, q):
    """The fixed wall's complex amplitude over the top's, as column_profile gives it, inverts to the column's
    c and Q on the branch nearest a guess within 15 % (at 10 kHz the layer holds ~2.5 wavelengths)."""
    h, w = 0.487, 2 * np.pi * f
    ratio = complex(momentum.column_profile(np.array([0.0]), h, w, c, q)[0])
    got_c, got_q = momentum.column_from_ratio(ratio, h, w, c_near=1.15 * c)
    assert got_c == pytest.approx(c, rel=1e-9) and got_q == pytest.approx(q, rel=1e-9)
    assert all(np.isnan(momentum.column_from_ratio(1.0 + 0j, h, w, c)))       # no damped wave gives exactly 1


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
    from analysis.study import summarize
    cfg = {"forcing.kind": "cyclic_sigma", "forcing.frequency": 1.0, "load.tau_over_sigma0": 0.5, "layer.seed": 1,
           "forcing.mean_over_sigma0": 0.8, "forcing.amplitude_over_sigma0": 0.07, "failure.velocity_over_vstar": TH,
           "failure.window_t0": 0.05, "failure.stop_cycles": 2.0, "forcing.cycles": 4.0, "grains.d": 1.0}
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
