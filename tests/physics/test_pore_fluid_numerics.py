"""Pressure solver and grain<->grid transfers against analytic solutions and the numpy reference."""
import numpy as np
import pytest

from physics import pore_fluid_ref as ref
from engines.native import porefluid_native as native

RNG = np.random.default_rng(3)


def grid(nx=6, ny=9, h=1.0, length=0.6):
    return length / nx, h / (ny - 1)


@pytest.mark.parametrize("theta", [1.0, 0.5, 0.0])
def test_helper_matches_reference_to_roundoff(theta):
    nx, ny = 5, 7
    dx, dy = 0.02, 0.02
    P = RNG.uniform(0, 1e6, (ny, nx))
    phi = RNG.uniform(0.15, 0.25, (ny, nx))
    k = RNG.uniform(0.5e-11, 2e-11, (ny, nx))
    src = RNG.normal(0, 1e-3, (ny, nx))
    dt = 1e-7 if theta == 0 else 1e-4
    a = native.theta_step(P, phi, k, src, 1e5, 2e5, 1e-9, 1e-3, dt, theta, dx, dy)
    b = ref.theta_step(P, phi, k, src, 1e5, 2e5, 1e-9, 1e-3, dt, theta, dx, dy)
    assert np.allclose(a, b, rtol=1e-10, atol=1e-6)
    x, y = RNG.uniform(-0.1, 0.2, 50), RNG.uniform(0, dy * (ny - 1), 50)
    q = RNG.uniform(1, 2, 50)
    assert np.allclose(native.spread(x, y, q, 0, dx, nx, 0, dy, ny), ref.spread(x, y, q, 0, dx, nx, 0, dy, ny))
    f = RNG.normal(size=(3, ny, nx))
    assert np.allclose(native.interpolate(f, x, y, 0, dx, 0, dy), ref.interpolate(f, x, y, 0, dx, 0, dy))


@pytest.mark.parametrize("dt_f,theta,extra", [(1e-6, 1.0, ()), (1e-6, 0.5, ()), (0.0, 1.0, ()),
                                              (1e-6, 1.0, (0.0931, 3.0))])   # porosity floor, n = 3 (authors')
def test_fused_coupling_matches_reference(dt_f, theta, extra):
    nx, ny, dx, dy, y0 = 6, 8, 0.02, 0.021, 0.006
    n, n_drag = 120, 100
    x, y = RNG.uniform(-0.05, 0.2, n), RNG.uniform(y0, y0 + dy * (ny - 1), n)
    area = RNG.uniform(0.5, 1.5, n) * np.pi * 0.005 ** 2
    vol = area[:n_drag] * 0.008
    P = RNG.uniform(0, 1e6, (ny, nx))
    phi_prev = RNG.uniform(0.15, 0.3, (ny, nx))
    args = (x, y, area, vol, P, phi_prev, 3.6e-12, 1e-9, 1e-3, dt_f, theta, 1e5, 2e5, dx, nx, y0, dy, ny, 0.9,
            n_drag) + tuple(extra)
    for a, b in zip(native.couple(*args), ref.couple(*args)):
        assert np.allclose(a, b, rtol=1e-9, atol=1e-9 * np.max(np.abs(b)))


def test_bilinear_weights_sum_to_one_and_are_periodic():
    nx, ny, dx, dy = 4, 5, 0.1, 0.1
    x, y = RNG.uniform(-1, 1, 200), RNG.uniform(0, 0.4, 200)
    S = native.spread(x, y, np.ones(200), 0, dx, nx, 0, dy, ny)
    assert S.sum() == pytest.approx(200)
    shifted = native.spread(x + nx * dx, y, np.ones(200), 0, dx, nx, 0, dy, ny)
    assert np.allclose(S, shifted)                          # periodic in x
    f = RNG.normal(size=(1, ny, nx))
    assert np.allclose(native.interpolate(f, x, y, 0, dx, 0, dy), native.interpolate(f, x + 3 * nx * dx, y, 0, dx, 0, dy))
    assert np.allclose(native.interpolate(np.ones((1, ny, nx)), x, y, 0, dx, 0, dy), 1.0)


series_solution = ref.step_response_1d


def diffuse(ny, dt, t_end, theta, nx=3, h=1.0, beta=1e-9, eta=1e-3, phi=0.2, k=1e-11):
    dy = h / (ny - 1)
    P = np.zeros((ny, nx))
    P[0] = 1e6
    n = int(round(t_end / dt))
    for _ in range(n):
        P = native.theta_step(P, np.full((ny, nx), phi), np.full((ny, nx), k), np.zeros((ny, nx)),
                              1e6, 1e6, beta, eta, dt, theta, 0.1, dy)
    y = np.linspace(0, h, ny)
    D = k / (beta * phi * eta)
    return np.max(np.abs(P[:, 0] - series_solution(y, n * dt, h, D, 1e6))) / 1e6


def test_1d_diffusion_converges_in_space_at_second_order():
    D = 1e-11 / (1e-9 * 0.2 * 1e-3)              # 50 m2/s
    t_end = 0.1 / D                                # diffusion time 0.1 h^2/D
    errs = [diffuse(ny, t_end / 4000, t_end, 0.5) for ny in (9, 17, 33)]
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(orders > 1.7), (errs, orders)


@pytest.mark.parametrize("theta,order", [(1.0, 1.0), (0.5, 2.0)])
def test_1d_diffusion_converges_in_time_at_the_scheme_order(theta, order):
    D = 50.0
    t_end = 0.1 / D
    fine = [diffuse(65, t_end / n, t_end, theta) for n in (10, 20, 40)]
    # spatial error fixed: difference successive errors against a very fine time reference instead
    ref_err = diffuse(65, t_end / 2000, t_end, 0.5)
    e = np.abs(np.array(fine) - ref_err)
    orders = np.log2(e[:-1] / e[1:])
    assert np.all(orders > order - 0.3), (fine, orders)


def test_uniform_compaction_source_raises_pressure_at_the_rate_of_eq6():
    """No flow (k = 0): beta phi dP/dt = -div u_s, so dP/dt = -src/(beta phi) exactly."""
    nx, ny = 3, 5
    src = np.full((ny, nx), -1e-3)                 # compaction: div u_s < 0
    P = native.theta_step(np.zeros((ny, nx)), np.full((ny, nx), 0.2), np.zeros((ny, nx)), src, 0, 0,
                          1e-9, 1e-3, 1e-4, 1.0, 0.1, 0.1)
    assert np.allclose(P[1:], 1e-3 / (1e-9 * 0.2) * 1e-4)


def test_beta_zero_gives_the_elliptic_solution():
    """beta -> 0: div(k grad P)/eta = div u_s. Uniform src s, P(0) = 0, P'(h) = 0: P = (eta s/k)(y^2/2 - h y)."""
    nx, ny, h = 3, 41, 1.0
    dy = h / (ny - 1)
    s, k, eta = 1e-4, 1e-11, 1e-3
    P = native.theta_step(np.zeros((ny, nx)), np.full((ny, nx), 0.2), np.full((ny, nx), k), np.full((ny, nx), s),
                          0, 0, 0.0, eta, 1.0, 1.0, 0.1, dy)
    y = np.linspace(0, h, ny)
    exact = eta * s / k * (y ** 2 / 2 - h * y)
    assert np.max(np.abs(P[:, 1] - exact)) < 1e-3 * np.max(np.abs(exact))


def test_high_permeability_large_step_stays_bounded():
    nx, ny = 4, 9
    P = np.zeros((ny, nx))
    for _ in range(50):
        P = native.theta_step(P, np.full((ny, nx), 0.2), np.full((ny, nx), 1e-8), np.zeros((ny, nx)),
                              1e6, 1e6, 1e-9, 1e-3, 1e-2, 1.0, 0.02, 0.02)
    assert np.all(np.isfinite(P)) and P.min() >= -1e-6 and P.max() <= 1e6 * (1 + 1e-12)


@pytest.mark.parametrize("n", [2.0, 3.0])
def test_carman_kozeny_calibration_gives_the_mean_permeability(n):
    """Eq. 7 with the printed exponent 2 or the authors' 3, against its closed form worked by hand:
    k = k_c (1 + 2 phi)^n / (1 - phi)^2, so k_c = 1e-11 (0.815^2 / 1.37^n) at phi0 = 0.185, and from 0.185 to 0.25
    k grows by (1.5/1.37)^n (0.815/0.75)^2 (1.416 for n = 2, 1.550 for n = 3)."""
    k_c = ref.calibrated_k_c(1e-11, 0.185, n)
    assert k_c == pytest.approx(1e-11 * 0.815 ** 2 / 1.37 ** n, rel=1e-12)
    assert ref.carman_kozeny(0.25, k_c, n) / 1e-11 == pytest.approx({2.0: 1.4157, 3.0: 1.5500}[n], abs=2e-4)


def test_ramp_lag_is_table1s_estimate_when_uniform_and_the_solvers_steady_lag_when_not():
    """physics.fluid.ramp_lag: uniform storage and permeability give r S eta h^2 / (2 k) exactly; with k
    and S varying by row (wall rows tighter, a skeleton storage on top of beta phi) it is the lag the
    solver reaches under a base pressure ramped at r, to 1e-4 (backward Euler, exact for a ramp once steady)."""
    from physics.fluid import ramp_lag, skeleton_storage
    ny, dy, r, eta, beta = 12, 0.02, 2e7, 1e-3, 1e-9
    h = (ny - 1) * dy
    assert abs(ramp_lag(np.full(ny, 1.8e-10), np.full(ny, 1e-11), dy, r, eta) / (r * 1.8e-10 * eta * h ** 2 / 2e-11) - 1) < 1e-12
    phi = np.linspace(0.17, 0.19, ny)
    phi[[0, -1]] = 0.12
    k = ref.carman_kozeny(phi, ref.calibrated_k_c(1e-11, 0.18))
    extra = skeleton_storage(phi, phi + 4e-4 * (1 - phi), 1.6e6)         # 2.5e-10 /Pa, over beta phi
    assert np.allclose(extra, 2.5e-10, rtol=1e-3)
    S = beta * phi + extra
    D = 1e-11 / (eta * S.mean())
    dt = 0.02 * h ** 2 / D
    P = np.zeros((ny, 1))
    t = 0.0
    src = np.zeros((ny, 1))
    for _ in range(300):                       # 6 diffusion times: the transient is gone
        P = ref.theta_step(P, (S / beta)[:, None], k[:, None], src, r * t, r * (t + dt), beta, eta, dt, 1.0, 1.0, dy)
        t += dt
    lag = P[0, 0] - P[-1, 0]
    assert abs(lag / ramp_lag(S, k, dy, r, eta) - 1) < 1e-4


def test_column_response_is_what_the_solver_gives_under_an_oscillating_base():
    """physics.fluid.column_response: the solver (Crank-Nicolson, 1-column grid of 41 rows) driven by a
    sinusoidal base pressure at omega h^2 / D = 10 carries the swing to the top with the analytic modulus
    and phase, to 1 % and 0.02 rad, after the transient."""
    from physics.fluid import column_response
    ny, h, beta, eta, k, phi = 41, 0.46, 1e-9, 1e-3, 1e-11, 0.18
    dy = h / (ny - 1)
    D = k / (beta * phi * eta)
    w = 10 * D / h ** 2
    T = 2 * np.pi / w
    dt = T / 400
    P, t, src = np.zeros((ny, 1)), 0.0, np.zeros((ny, 1))
    tops, times = [], []
    for _ in range(400 * 6):
        P = native.theta_step(P, np.full((ny, 1), phi), np.full((ny, 1), k), src, np.sin(w * t),
                              np.sin(w * (t + dt)), beta, eta, dt, 0.5, 1.0, dy)
        t += dt
        tops.append(P[-1, 0])
        times.append(t)
    tt, top = np.array(times[-800:]), np.array(tops[-800:])      # the last two periods
    z = np.mean(top * np.exp(-1j * w * tt)) / np.mean(np.sin(w * tt) * np.exp(-1j * w * tt))   # top over base
    want = column_response(w, h, D)
    assert abs(abs(z) / abs(want) - 1) < 1e-2 and abs(np.angle(z) - np.angle(want)) < 0.02


def _loop_work(drag, centre, radius, n=2000, a=0.05):
    """Net work [J] the fluid does on one grain moved round a circle through an undrained grid (k -> 0, unit
    beta, eta, spacing) of background porosity 0.8, and the scale |F| * path of that loop."""
    nx, ny = 8, 9
    J, I = np.mgrid[0:ny, 0:nx]
    bx, by = I.ravel().astype(float), J.ravel().astype(float)
    ba = 0.2 * ref.control_volumes(nx, ny, 1.0, 1.0).ravel()
    th = np.linspace(0, 2 * np.pi, n + 1)
    px, py = centre[0] + radius * np.cos(th), centre[1] + radius * np.sin(th)
    P, phi, work, scale, f_old = np.zeros((ny, nx)), None, 0.0, 0.0, None
    for k in range(n + 1):
        x, y = np.r_[px[k], bx], np.r_[py[k], by]
        P, phi, fx, fy = ref.couple(x, y, np.r_[a, ba], [a], P, np.zeros((ny, nx)) if phi is None else phi, 1e-30,
                                    1.0, 1.0, 0.0 if phi is None else 1.0, 1.0, 0.0, 0.0, 1.0, nx, 0.0, 1.0, ny, 0.99, 1)
        if drag == "consistent":
            fx, fy = ref.consistent_drag(P, phi, x[:1], y[:1], [a], 0.0, 1.0, 0.0, 1.0)
        f = np.array([fx[0], fy[0]])
        if f_old is not None:
            step = np.array([px[k] - px[k - 1], py[k] - py[k - 1]])
            work += 0.5 * (f + f_old) @ step
            scale += np.abs(f) @ np.abs(step)
        f_old = f
    return work, scale


@pytest.mark.parametrize("centre,radius", [((3.3, 4.2), 0.45), ((3.5, 7.6), 0.3), ((3.5, 0.5), 0.3)])
def test_consistent_drag_does_no_net_work_round_a_closed_loop_undrained(centre, radius):
    """The undrained fluid is a spring: the consistent drag takes back what it gives (measured |W| <= 1.5e-4 of
    |F| * path, either sign, the path's discretisation), where the nodal-gradient drag pumps energy in
    (+7 % to +18 % of the scale a loop, the same at 1000 and 2000 steps: the energy source of the undrained
    case in docs/stability.md)."""
    w, scale = _loop_work("consistent", centre, radius)
    assert abs(w) < 1e-3 * scale
    w_old, scale_old = _loop_work("nodal_gradient", centre, radius)
    assert w_old > 5e-2 * scale_old


def test_consistent_drag_is_eq8_in_a_uniform_gradient():
    """Linear P and uniform phi: -V/(1 - phi) grad P (Eq. 8) exactly, at any point of any cell."""
    nx, ny, dx, dy, y0 = 6, 8, 0.02, 0.021, 0.006
    J, I = np.mgrid[0:ny, 0:nx]
    P = 1e5 + 3e6 * (J * dy) + 0.0 * I
    phi = np.full((ny, nx), 0.2)
    x, y = RNG.uniform(0, nx * dx, 40), RNG.uniform(y0, y0 + dy * (ny - 1), 40)
    vol = RNG.uniform(1, 2, 40) * 1e-8
    fx, fy = ref.consistent_drag(P, phi, x, y, vol, 0.0, dx, y0, dy)
    assert np.allclose(fx, 0.0, atol=1e-15) and np.allclose(fy, -vol / 0.8 * 3e6, rtol=1e-12)


def test_the_nodal_gradient_is_blind_to_the_odd_even_mode_and_the_consistent_drag_is_not():
    """P alternating row to row (the undrained mode of docs/stability.md): the central-difference gradient of
    Eq. 8 is zero at every interior node, so no grain there feels it; the consistent drag pushes grains
    between rows with the full jump 2 P/dy."""
    nx, ny, dx, dy = 6, 9, 0.02, 0.02
    J = np.mgrid[0:ny, 0:nx][0]
    P = 1e6 * (-1.0) ** J
    P[0] = 0.0                                            # the imposed base node
    phi = np.full((ny, nx), 0.2)
    gx, gy = ref.gradient(P, dx, dy)
    assert np.allclose(gy[2:-1], 0.0)
    y = np.full(nx, 4.5 * dy)                             # grains midway between rows 4 and 5
    fx, fy = ref.consistent_drag(P, phi, np.arange(nx) * dx, y, np.ones(nx), 0.0, dx, 0.0, dy)
    assert np.allclose(np.abs(fy), 2e6 / dy / 0.8)
