"""The momentum balance of Eq. 18 and the stress wave (analysis/momentum.py) on synthetic profiles."""
from tests.study_helpers import full_config
import numpy as np
import pytest

from analysis import momentum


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


def test_momentum_closure_reads_a_balanced_layer_as_closed_and_an_unbalanced_one_as_open(monkeypatch):
    """A drained layer whose sigma' + P is uniform closes (residual / largest term ~ 0) over the 3 periods
    before its onset; the same layer with the skeleton's gradient reversed leaves the residual at twice
    the largest term."""
    import numpy as np
    from analysis import momentum as momentum_closure
    t = np.linspace(0.0, 10.0, 101)
    y = np.tile(np.linspace(0.0, 1.0, 11), (t.size, 1))
    P = np.tile((5.0 - 2.0 * np.linspace(0.0, 1.0, 21))[None, :, None], (t.size, 1, 3)) * (1 + 0.1 * np.sin(t))[:, None, None]
    zero = np.zeros_like(y)
    prof = dict(t=t, y_centre=y, density=zero + 2.0, vx=zero, vy=zero, sigma_yy=1.0 + 2.0 * y * (1 + 0.1 * np.sin(t))[:, None],
                P_grid=P, grid_dy=np.full(t.size, 0.05))
    attrs = dict(config=full_config({"grains.E": 1.0, "grains.d": 1.0}), y_bottom=0.0, ramp_time=0.0, period=1.0)
    m = momentum_closure.closure(attrs, {"t_fail": 6.0}, prof)
    assert m["profiles"] == 30 and m["ratio"] < 1e-9                       # t in (3, 6]: 30 profiles
    m = momentum_closure.closure(attrs, {"t_fail": 6.0}, dict(prof, sigma_yy=1.0 - 2.0 * y * (1 + 0.1 * np.sin(t))[:, None]))
    assert m["ratio"] == pytest.approx(2.0)
