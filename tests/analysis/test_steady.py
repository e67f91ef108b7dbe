"""The steady rule (analysis/steady.py) on synthetic velocity-driven runs with a known answer: the start-up from a
wall set moving over a layer at rest is rejected while it lasts, a linear profile with noise and a constant mu is
steady, a friction that drifts is not, and a run too short for its blocks says so."""
import numpy as np
import pytest

from analysis import steady
from tests.study_helpers import full_config

T0, D = 1.0, 1.0          # t0 [s], grain diameter [m] (the synthetic run's units)
H, SLABS = 16.0, 16


def run(t_end, nu, mu=lambda t: 0.3 + 0.0 * t, noise=0.02, seed=1, start="rest"):
    """(attrs, series, profiles) of a layer H thick sheared by its top wall at V = 1 from t = 0, momentum diffusing
    with diffusivity nu [d^2/t0] (start-up from rest, or the linear profile), mu(t) with white noise."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, t_end, 1.0)
    tp = t[::5]
    s_c = (np.arange(SLABS) + 0.5) / SLABS
    x = nu * tp[:, None] / H ** 2
    u = np.array([steady.start_up_profile(s_c, xi) for xi in x[:, 0]]) if start == "rest" else np.tile(s_c, (tp.size, 1))
    u = u + noise * rng.standard_normal(u.shape)
    sigma = np.full(t.size, 7.5e6)
    tau = sigma * (mu(t) + noise * rng.standard_normal(t.size))
    attrs = dict(config=full_config({"forcing.kind": "velocity_sigma", "forcing.velocity_over_vstar": 1.0,
                                     "forcing.duration": 1.0}),
                 t0=T0, ramp_time=0.0, y_bottom=0.0)
    s = dict(t=t, x_top=t * 1.0, h=np.full(t.size, H * D), vx_top=np.ones(t.size), reaction_t=tau, reaction_n=sigma,
             phi=np.full(t.size, 0.18))
    prof = dict(t=tp, y_centre=np.tile(s_c * H * D, (tp.size, 1)), vx=u)
    return attrs, s, prof


def test_start_up_profile_is_the_diffusion_solution():
    s = np.linspace(0, 1, 401)
    assert np.allclose(steady.start_up_profile(s, 10.0), s, atol=1e-12)           # late: linear
    assert abs(steady.profile_departure(s, steady.start_up_profile(s, 1e-4)) + 2 / np.pi) < 0.02   # at rest: -2/pi
    x = 0.1     # the first mode decays as exp(-pi^2 x) once the higher ones are gone
    assert steady.profile_departure(s, steady.start_up_profile(s, x)) == pytest.approx(-2 / np.pi * np.exp(-np.pi ** 2 * x),
                                                                                       rel=1e-3)


def test_a_run_inside_its_start_up_is_rejected():
    """Run for 0.2 h^2/nu: the whole run lies in the start-up (a1 < -0.09 throughout), so no window passes."""
    nu = 0.05
    r = steady.steady_sliding(*run(0.2 * H ** 2 / nu, nu))
    assert not r["steady"] and "mu" not in r and "linear" in r["reason"]


def test_the_window_opens_after_the_start_up():
    """Run for 2 h^2/nu from rest: steady, the window opening after the start-up has decayed below A1_TOL
    (nu t/h^2 >= 0.26) in its first half, and mu is the imposed one."""
    nu = 0.05
    r = steady.steady_sliding(*run(2.0 * H ** 2 / nu, nu))
    assert r["steady"]
    assert r["start_t0"] * nu / H ** 2 > 0.1
    assert abs(r["a1"]) <= steady.A1_TOL and r["mu"] == pytest.approx(0.3, abs=4 * r["mu_se"])


def test_a_drifting_friction_is_not_steady():
    """A linear profile throughout but mu falling by 0.05 over the run: the drift is resolved, no window passes."""
    r = steady.steady_sliding(*run(4000.0, 0.05, mu=lambda t: 0.35 - 0.05 * t / 4000.0, noise=0.005, start="linear"))
    assert not r["steady"] and "mu drifts" in r["reason"]


def test_a_linear_noisy_run_is_steady_from_its_start():
    r = steady.steady_sliding(*run(4000.0, 0.05, start="linear"))
    assert r["steady"] and r["start_t0"] == 0.0 and r["blocks"] == r["blocks_run"]
    assert r["gamma_dot_t0"] == pytest.approx(1.0 / H)


def test_autocorrelation_time_of_an_ar1_series():
    """AR(1) with coefficient r: integrated time (1 + r) / (2 (1 - r)) samples."""
    rng = np.random.default_rng(3)
    r, n = 0.9, 200000
    x = np.zeros(n)
    e = rng.standard_normal(n)
    for i in range(1, n):
        x[i] = r * x[i - 1] + e[i]
    assert steady.autocorrelation_time(x, 1.0) == pytest.approx((1 + r) / (2 * (1 - r)), rel=0.1)
