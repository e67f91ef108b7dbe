"""The layer's clocks from velocity-driven runs (analysis/clocks.py): known solutions recovered."""
import numpy as np
import pytest

from analysis import clocks, timescales


def test_lambda_is_recovered_with_an_interval_that_holds_it():
    rng = np.random.default_rng(3)
    rate = np.array([6e-6, 2e-5, 6e-5, 2e-4, 6e-4, 2e-3])        # 1/t0: I = 3e-4 .. 1e-1 at 48 d
    se = np.full(rate.size, 2e-3)
    mu = 0.30 + 232.5 * rate + rng.normal(0, 2e-3, rate.size)
    fit = clocks.fit_lambda(rate, mu, se)
    assert fit["lambda_lo"] < 232.5 < fit["lambda_hi"] and fit["mu_k_lo"] < 0.30 < fit["mu_k_hi"]
    assert fit["lambda_t0"] == pytest.approx(232.5, rel=0.05)


def _diffusion(s, t, D, h, v1, v2, modes=200):
    """u(s, t) after the wall velocity steps v1 -> v2 at t = 0 from the linear profile (Dirichlet both ends)."""
    n = np.arange(1, modes + 1)
    b = 2 * (v1 - v2) * (-1.0) ** (n + 1) / (n * np.pi)
    return v2 * s / h + np.sum(b[None, None, :] * np.exp(-(n * np.pi / h) ** 2 * D * t[:, None, None])
                               * np.sin(n[None, None, :] * np.pi * s[None, :, None] / h), axis=-1)


def test_the_relaxation_after_a_velocity_step_gives_eq16s_zeta_v():
    h, D, t0 = 0.48, 2.94, 3.63e-6             # m, m2/s (Table 1's lambda at 0.75 sigma0), s
    y0 = 0.1
    slabs = np.linspace(0, h, 25)[1:-1]
    t_step = 0.01
    t = t_step + np.arange(-20, 3000) * 40 * t0
    u = _diffusion(slabs, np.maximum(t - t_step, 0), D, h, 1.0, 3.0)
    u[t <= t_step] = 1.0 * slabs / h
    r = clocks.relaxation(t, np.broadcast_to(y0 + slabs, u.shape), u, y0, h, [(t_step, t[-1], 1.0, 3.0)], t0)
    tau1 = h ** 2 / (np.pi ** 2 * D) / t0
    assert r["tau1_t0"] == pytest.approx(tau1, rel=0.02) and r["tau1_lo"] < r["tau1_t0"] < r["tau1_hi"]
    lam = D * 2640 * (1 - 0.185) / 0.75e7                     # s: the lambda of that diffusivity
    assert r["zeta_v_t0"] == pytest.approx(timescales.zeta_v(2640, 0.185, h, 0.75e7, lam) / t0, rel=0.02)


def test_the_steady_window_starts_after_the_dilation_transient():
    rng = np.random.default_rng(1)
    t = np.linspace(0, 1.0, 4000)
    strain = 1.5 * t
    h = 0.48 * (1 + 0.01 * (1 - np.exp(-strain / 0.1))) + rng.normal(0, 2e-5, t.size)
    i0 = clocks.steady_start(t, strain * 0.48, h)
    assert 0.1 < strain[i0] < 0.6          # past one e-fold of the transient, well before the end


def test_a_power_law_exponent_comes_back():
    h = np.array([16, 24, 32, 48, 64.0])
    fit = clocks.power_law(h, 3.0 * h ** 2 * np.exp(np.random.default_rng(0).normal(0, 0.02, h.size)))
    assert fit["b_lo"] < 2.0 < fit["b_hi"] and fit["b"] == pytest.approx(2.0, abs=0.1)


def test_steps_up_and_down_stack_and_their_interval_holds_the_true_time():
    """A square wave of velocity steps (forcing.velocity_period_t0) on a noisy layer: the stacked first mode
    of six steps up and down gives tau1 with an interval that holds the diffusion's."""
    h, D, t0, y0 = 0.48, 2.94, 3.63e-6, 0.1
    slabs = np.linspace(0, h, 25)[1:-1]
    tau1 = h ** 2 / (np.pi ** 2 * D) / t0
    half, rng = 6 * tau1, np.random.default_rng(7)
    from configs import params_of
    from tests.study_helpers import full_config
    c = params_of(dict(config=full_config({"forcing.velocity_step_t0": 1000.0, "forcing.velocity_period_t0": 2 * half,
                                           "forcing.velocity_over_vstar": 1.0, "forcing.velocity_after_over_vstar": 3.0})))
    steps = clocks.steps_of(c, t0, 0.0, (1000.0 + 6 * half) * t0)
    assert len(steps) == 6 and [s[2:] for s in steps[:2]] == [(1.0, 3.0), (3.0, 1.0)]
    t = np.arange(0, 1000.0 + 6 * half, 20.0) * t0
    u = np.empty((t.size, slabs.size))
    for k, (start, end, v1, v2) in enumerate(steps):
        m = (t > start) & (t <= end)
        u[m] = _diffusion(slabs, t[m] - start, D, h, v1, v2)
    u[t <= steps[0][0]] = slabs / h
    u += rng.normal(0, 0.15, u.shape)                      # slab noise, 15 % of the slow speed
    r = clocks.relaxation(t, np.broadcast_to(y0 + slabs, u.shape), u, y0, h, steps, t0)
    assert r["steps"] == 6 and r["tau1_lo"] < tau1 < r["tau1_hi"] and r["tau1_t0"] == pytest.approx(tau1, rel=0.15)


def _square_wave_response(s, t, x1, omega, mean=2.0, amp=1.0, harmonics=199):
    """Periodic steady state u(s, t) of the diffusion equation (u = 0 at s = 0) under a square-wave wall
    velocity mean + amp sq(omega t) at s = 1, x1 = omega h^2 / D; and the wall's velocity."""
    u, w = mean * s[None, :] + 0 * t[:, None], mean + 0 * t
    for n in range(1, harmonics + 1, 2):
        k = np.sqrt(1j * n * x1)
        g = np.sinh(k * s) / np.sinh(k)
        e = np.exp(1j * n * omega * t)
        u = u + amp * 4 / (np.pi * n) * np.imag(g[None, :] * e[:, None])
        w = w + amp * 4 / (np.pi * n) * np.sin(n * omega * t)
    return u, w


def test_the_phase_lag_behind_a_square_wave_gives_the_diffusions_zeta_v():
    """Steps up and down on a noisy, drifting layer: the lag of the fundamental over 8 periods gives
    zeta_v = 4 h^2/(pi^2 D) with an interval that holds it; the 3rd harmonic gives the same D."""
    h, D, t0, y0 = 0.48, 2.94, 3.63e-6, 0.1
    zeta = 4 * h ** 2 / (np.pi ** 2 * D) / t0
    period = 2 * zeta                                       # t0: omega zeta_v = pi, the design's order
    omega = 2 * np.pi / (period * t0)
    slabs = (np.arange(23) + 0.5) / 23
    t = np.arange(0, 8 * period + 40, 20.0) * t0
    u, w = _square_wave_response(slabs, t, omega * h ** 2 / D, omega)
    rng = np.random.default_rng(11)
    u = u + rng.normal(0, 0.3, u.shape) + 0.2 * slabs[None, :] * (t[:, None] / t[-1])   # noise and a drift
    args = (t, np.broadcast_to(y0 + slabs * h, u.shape), u, t, w, y0, h, 0.0, period, t0)
    r = clocks.periodic_lag(*args)
    assert r["periods"] == 8 and r["zeta_lo"] < zeta < r["zeta_hi"]
    assert r["zeta_v_t0"] == pytest.approx(zeta, rel=0.1) and r["zeta_hi"] - r["zeta_lo"] < 0.4 * zeta
    assert clocks.periodic_lag(*args, harmonic=3)["zeta_v_t0"] == pytest.approx(zeta, rel=0.15)


def test_the_phase_lag_of_pure_noise_is_not_biased_away_from_zero():
    """No diffusion delay (the layer follows the wall at once) under noise: the interval holds zero (the fit
    takes x of either sign, so noise does not push zeta_v up)."""
    t0, period = 3.63e-6, 3000.0
    slabs = (np.arange(8) + 0.5) / 8
    t = np.arange(0, 6 * period, 20.0) * t0
    w = 2.0 + np.sign(np.sin(2 * np.pi * t / (period * t0)))
    u = slabs[None, :] * w[:, None] + np.random.default_rng(5).normal(0, 0.5, (t.size, slabs.size))
    r = clocks.periodic_lag(t, np.broadcast_to(0.1 + 0.16 * slabs, u.shape), u, t, w, 0.1, 0.16, 0.0, period, t0)
    assert r["zeta_lo"] < 0 < r["zeta_hi"]
    assert clocks.diffusion_lag(slabs, -2.0) == pytest.approx(-clocks.diffusion_lag(slabs, 2.0))


@pytest.mark.records
def test_results_clocks_csv_is_what_the_records_give_now():
    """results/clocks.csv (yade_scripts/clock_results.py) matches the committed records: a record added or a
    reading changed without writing the file again fails here."""
    from study.clock_records import CSV, csv_text
    from study.entries import records_only
    with records_only():
        text = csv_text()
    with open(CSV) as f:
        assert f.read() == text, "results/clocks.csv is stale: /usr/bin/python3 yade_scripts/clock_results.py"


def _cell(h, f, p3, rate, p_after=float("nan")):
    return dict(h_over_d=h, frequency=f, p_III=p3, vmax_rate_median=rate, p_after_first=p_after,
                f_zeta_v=float("nan"), f_h_over_c=f * h / 1e4)


def test_a_mode_iii_band_that_moves_as_one_over_h_gives_the_wave_exponent():
    """Synthetic cells whose Mode III band sits at f = 48 kHz d / h and whose response minimum sits at
    f = 25 Hz (48/h)^2 (both inside their frequency sets): the rules find them and their exponents are -1
    and -2; a minimum at the end of the set is flagged and left out of the fit."""
    from analysis.thickness import boundaries, boundary_exponents
    cs = []
    for h in (16, 24, 48, 64):
        f3, fmin = 1000.0 * 48 / h, 25.0 * (48 / h) ** 2
        for k in (-2, -1, 0, 1, 2):
            cs.append(_cell(h, f3 * 2.0 ** k, 1.0 if k == 0 else 0.0, 1.0))
            cs.append(_cell(h, fmin * 2.0 ** k, 0.0, 1e-4 * (1 + abs(k))))
    bs = boundaries(cs)
    got = {(b["h_over_d"], b["boundary"]): b for b in bs}
    assert got[(24, "III")]["f"] == pytest.approx(2000.0) and not got[(24, "III")]["edge"]
    assert got[(24, "minimum")]["f"] == pytest.approx(100.0)
    assert got[(24, "III")]["f_lo"] < 2000.0 < got[(24, "III")]["f_hi"]
    ex = boundary_exponents(bs)
    assert ex["III"]["b"] == pytest.approx(-1.0, abs=1e-9) and ex["minimum"]["b"] == pytest.approx(-2.0, abs=1e-9)
    edge = boundaries([_cell(32, f, 0.0, 1e-4 * f) for f in (30.0, 100.0, 500.0)])
    assert edge[0]["boundary"] == "minimum" and edge[0]["edge"] and edge[0]["f"] == 30.0
    assert boundary_exponents(edge) == {}
    steady = boundaries([_cell(48, f, 0.0, 1.0, p) for f, p in ((10.0, 0.0), (30.0, float("nan")), (100.0, 1.0),
                                                                (500.0, 0.5))])
    onset = [b for b in steady if b["boundary"] == "steady"][0]
    assert onset["f"] == 100.0 and not onset["edge"]        # the lowest with P(fail after the first cycle) >= 1/2


def test_the_grids_exponent_range_holds_every_line_through_the_brackets():
    """slope_range: with zero-width brackets it is the fit's slope; with brackets it holds the least-squares slope
    of every choice of points inside them (sampled), and its ends are reached at bracket ends."""
    from analysis.thickness import slope_range
    hs = [24.0, 32.0, 48.0, 64.0]
    f = [1000.0 * (48 / h) ** 2 for h in hs]
    lo, hi = slope_range(hs, f, f)
    assert lo == pytest.approx(-2.0) and hi == pytest.approx(-2.0)
    flo, fhi = [v / 1.4 for v in f], [v * 1.4 for v in f]
    lo, hi = slope_range(hs, flo, fhi)
    rng = np.random.default_rng(1)
    slopes = [np.polyfit(np.log(hs), np.log(rng.uniform(flo, fhi)), 1)[0] for _ in range(2000)]
    assert lo <= min(slopes) and max(slopes) <= hi and lo < -2.0 < hi
    corner = [b if x > np.mean(np.log(hs)) else a for x, a, b in zip(np.log(hs), flo, fhi)]
    assert np.polyfit(np.log(hs), np.log(corner), 1)[0] == pytest.approx(hi)


def test_granfrix_inputs_carry_this_projects_load_and_grains(tmp_path):
    """presy is sigma/E (GranFrix loads each wall grain with presy pi r^2, as the project's wall force), the
    wall velocity is in V*, and the shear run's series read back in SI with tau/sigma = the force ratio."""
    from granfrix import adapter as granfrix
    from configs import ROOT, load_params
    p = load_params([ROOT + "/configs/dry_velocity.toml"], {"preset": "paper"})
    prep = dict(line.split(" ", 1) for line in granfrix.prep_input(p).splitlines())
    assert float(prep["presy"]) == pytest.approx(p.load.sigma0 / p.grains.E)
    assert float(prep["boxx"]) == float(prep["boxfy"]) == p.layer.h_over_d and prep["friction"] == "%g" % p.grains.mu_g
    assert int(prep["seed"]) == -p.layer.seed        # ran1 seeds from max(-seed, 1): a positive seed is always 1
    shear = dict(line.split(" ", 1) for line in granfrix.shear_input(p, 0.01, 0.75 * p.load.sigma0, 1000.0).splitlines())
    assert shear["ib"] == "0 2 -1 -1" and float(shear["fb"].split()[1]) == pytest.approx(0.01)
    assert int(shear["nstep"]) == int(np.ceil(1000.0 / granfrix.DT_T0))
    t = np.arange(5.0)
    np.savetxt(tmp_path / "topfriction.out", np.c_[t, -0.3 * np.ones(5), np.zeros(5), np.ones(5), 0.01 * np.ones(5),
                                                    np.zeros(5), 0.01 * np.ones(5)])
    np.savetxt(tmp_path / "dilatation.out", np.c_[t, 48.0 * np.ones(5)])
    np.savetxt(tmp_path / "porosity.out", np.c_[t, 0.19 * np.ones(5), 0.19 * np.ones(5)])
    s = granfrix.read_shear(str(tmp_path), p, 7.5e6)
    assert np.allclose(s["tau"] / s["sigma"], 0.3) and s["sigma"][0] == pytest.approx(7.5e6)
    assert s["x"][-1] == pytest.approx(0.04 * p.d) and s["t"][-1] == pytest.approx(4 * p.t0)


def test_a_row_pinned_to_the_h2_scaling_is_not_a_draw_of_the_small_study():
    from study.draws import pinned_scaling
    from configs import ROOT, load_params
    files = [ROOT + "/configs/dry_cyclic.toml"]
    assert pinned_scaling(load_params(files, {"preset": "small", "forcing.frequency_scaling": True}))
    assert not pinned_scaling(load_params(files, {"preset": "small"}))
    assert not pinned_scaling(load_params(files, {"preset": "paper", "forcing.frequency_scaling": False}))  # x1 either way
