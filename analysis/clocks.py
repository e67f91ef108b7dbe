"""The layer's own clocks from velocity-driven runs (docs/clocks.md): lambda from steady sliding, zeta_v from
the relaxation after a velocity step. Pure numpy/scipy; times in t0 where the name says so.

Steady sliding (``steady_friction``): the wall moves at V, the layer's shear rate is gamma_dot = V / h. The
steady window starts where the start's dilation is over (``steady_start``): the first time the running
mean of h over ``RUNNING_STRAIN`` of shear strain has made ``DILATED`` of the way from h at the start to the
mean of h over the run's last half, or comes within one standard deviation of that mean. Over the window, mu = <tau>/<sigma'_n> from the wall's contact reactions (the
contact force carries the effective stress; the fluid's pressure on an impermeable wall is not a contact),
with a standard error from ``BLOCKS`` block means (the window's autocorrelation is shorter than a block).

lambda (``fit_lambda``): mu = mu_k + lambda gamma_dot (paper Eq. 16's rheology, Table 1 lambda ~ 232.5 t0),
weighted least squares with 95 % intervals (Student t).

zeta_v (``relaxation``): after a step V1 -> V2 the velocity profile u(s, t) (s = height above the bottom
wall's line) relaxes to its new steady profile u_inf (the mean over the last ``LATE_FRACTION`` of the run
after the step). With u = 0 at the bottom wall and u = V2 at the driven top wall, the momentum equation
rho_s (1 - phi) u_t = sigma'_n lambda u_ss makes the projection a1(t) = (2/h) int (u - u_inf) sin(pi s/h) ds
decay as exp(-t/tau1), tau1 = h^2 / (pi^2 D), D = sigma'_n lambda / (rho_s (1 - phi)). The paper's zeta_v
(Eq. 16, 4 rho_s (1 - phi) h^2 / (pi^2 sigma'_n lambda)) is the slowest time of the same equation with a
stress-imposed top (sin(pi s / 2h)), so zeta_v = 4 tau1: measured from the data, not through lambda
(analysis.timescales.zeta_v is Eq. 16 itself).

zeta_v, second reading of the same runs (``periodic_lag``): steps up and down every half period P/2 make the
wall velocity a square wave, whose odd harmonics n omega (omega = 2 pi / P) the layer passes on with the
diffusion equation's transfer function G(s) = sinh(k s)/sinh(k h), k^2 = i n omega / D (u = 0 at the bottom
wall, the wall's velocity at the top). Each slab's complex amplitude at n omega over each whole period (its
linear trend removed: the drift of the profile's shape), divided by the wall's, gives the phase lag of
depth s, fitted with G's phase for x = n omega h^2 / D (weights |U/W|, x of either sign so that noise does not
bias it). The phase, not the amplitude, because the steady profile is not the linear one uniform rheology
gives (shear concentrates near the driven wall: docs/clocks.md), while the lag is the time momentum takes to
reach s. zeta_v = 4 h^2/(pi^2 D) = 4 x / (pi^2 n omega); the estimate is the fit of the periods' mean
transfer function, its 95 % interval Student t over the periods' own fits.
"""
import numpy as np
from scipy import optimize, stats
from analysis import steady
from configs import params_of

__all__ = ["RUNNING_STRAIN", "DILATED", "BLOCKS", "LATE_FRACTION", "steady_start", "steady_friction", "fit_lambda",
           "first_mode", "steps_of", "relaxation", "diffusion_lag", "periodic_lag", "power_law"]

RUNNING_STRAIN = 0.1   # shear strain of the running mean of h that decides the steady window's start
DILATED = 0.95         # share of the start's dilation after which the window may start (3 e-folds of it)
BLOCKS = 10            # block means over the steady window for the friction's standard error
LAG_HARMONICS = 9      # harmonics of the period fitted with the trend (a square wave's 9th: 1/9 of its fundamental)
LATE_FRACTION = 0.5    # the post-step steady profile: the mean over this last fraction of the run after the step


def _running_mean(x, n):
    n = max(int(n), 1)
    c = np.cumsum(np.insert(np.asarray(x, float), 0, 0.0))
    out = np.full(len(x), np.nan)
    out[n - 1:] = (c[n:] - c[:-n]) / n
    return out


def steady_start(t, x, h):
    """Index of the steady window's first sample (module docstring) in series t [s], x_top [m], h [m];
    None if the running mean never gets there."""
    t, x, h = (np.asarray(a, float) for a in (t, x, h))
    strain = (x - x[0]) / np.mean(h)
    if strain[-1] <= 2 * RUNNING_STRAIN:
        return None
    per_strain = len(t) / strain[-1]
    late = h[len(h) // 2:]
    run = _running_mean(h, RUNNING_STRAIN * per_strain)
    target = min(late.mean() - late.std(), h[0] + DILATED * (late.mean() - h[0]))
    hit = np.flatnonzero(run >= target)
    return int(hit[0]) if len(hit) else None


def steady_friction(t, x, h, tau, sigma, phi, t0, d, rho_s):
    """Steady sliding of one run: {start_t0, strain (of the window), gamma_dot_t0 (1/t0), inertial (I =
    gamma_dot d / sqrt(sigma'_n / rho_s)), mu, mu_se, phi, sigma (mean sigma'_n [Pa]), n} over the steady window
    of series t [s], x_top [m], h [m], tau and sigma (the wall's contact reactions [Pa]), phi; None without a
    steady window. d [m], rho_s [kg/m3]."""
    i0 = steady_start(t, x, h)
    if i0 is None:
        return None
    t, x, h, tau, sigma, phi = (np.asarray(a, float)[i0:] for a in (t, x, h, tau, sigma, phi))
    n = len(t)
    if n < 2 * BLOCKS:
        return None
    edges = np.linspace(0, n, BLOCKS + 1).astype(int)
    blocks = np.array([tau[a:b].mean() / sigma[a:b].mean() for a, b in zip(edges[:-1], edges[1:])])
    rate = (x[-1] - x[0]) / (t[-1] - t[0]) / h.mean()
    return dict(start_t0=float(t[0] / t0), strain=float((x[-1] - x[0]) / h.mean()), gamma_dot_t0=float(rate * t0),
                inertial=float(rate * d / np.sqrt(sigma.mean() / rho_s)),
                mu=float(tau.mean() / sigma.mean()), mu_se=float(blocks.std(ddof=1) / np.sqrt(BLOCKS)),
                phi=float(phi.mean()), sigma=float(sigma.mean()), h_over_d=float(h.mean() / d), n=int(n))


def fit_lambda(rate_t0, mu, mu_se=None, level=0.95):
    """mu = mu_k + lambda gamma_dot fitted to shear rates rate_t0 [1/t0] (weights 1/se^2 when given):
    {mu_k, lambda_t0, lambda_lo, lambda_hi, mu_k_lo, mu_k_hi, n, r2} with ``level`` intervals (Student t,
    n - 2 degrees of freedom, the residuals' scatter when it exceeds the weights')."""
    x, y = np.asarray(rate_t0, float), np.asarray(mu, float)
    w = np.ones_like(x) if mu_se is None else 1.0 / np.maximum(np.asarray(mu_se, float), 1e-12) ** 2
    A = np.vstack([np.ones_like(x), x]).T
    W = np.diag(w)
    cov = np.linalg.inv(A.T @ W @ A)
    beta = cov @ A.T @ W @ y
    res = y - A @ beta
    dof = max(len(x) - 2, 1)
    chi2 = float(res @ W @ res) / dof
    cov = cov * max(chi2, 1.0) if mu_se is not None else cov * float(res @ res) / dof
    q = stats.t.ppf(0.5 + level / 2, dof)
    se = np.sqrt(np.diag(cov))
    ss = float(np.sum((y - y.mean()) ** 2))
    return dict(mu_k=float(beta[0]), lambda_t0=float(beta[1]), mu_k_lo=float(beta[0] - q * se[0]),
                mu_k_hi=float(beta[0] + q * se[0]), lambda_lo=float(beta[1] - q * se[1]),
                lambda_hi=float(beta[1] + q * se[1]), n=int(len(x)), r2=float(1 - res @ res / ss) if ss > 0 else float("nan"))


def first_mode(y, u, y0, h):
    """(2/h) int_0^h u sin(pi s/h) ds of profiles u [..., slabs] at slab centres y [m] (s = y - y0),
    by the midpoint rule over the slabs (trapezoid weights of equal slabs)."""
    s = (np.asarray(y, float) - y0) / h
    ds = np.gradient(s, axis=-1)
    return 2.0 * np.sum(np.asarray(u, float) * np.sin(np.pi * s) * ds, axis=-1)


def steps_of(c, t0, ramp, t_end):
    """[(start, end [s], velocity before, after [m/s, / V*])] of a stepped velocity run's steps: one step at
    forcing.velocity_step_t0, or with forcing.velocity_period_t0 > 0 a step at every half period, up and down."""
    step = c.forcing.velocity_step_t0
    if step <= 0:
        return []
    v1, v2 = c.forcing.velocity_over_vstar, c.forcing.velocity_after_over_vstar
    start, half = ramp + step * t0, 0.5 * c.forcing.velocity_period_t0 * t0
    if half <= 0:
        return [(start, t_end, v1, v2)]
    out, k = [], 0
    while start + k * half < t_end - 0.5 * half:
        before, after = (v1, v2) if k % 2 == 0 else (v2, v1)
        out.append((start + k * half, min(start + (k + 1) * half, t_end), before, after))
        k += 1
    return out


def _fit(tt, a1):
    """(tau [t0], its standard error, amplitude) of a1 = A exp(-tt/tau) + C, or None. The offset C is what
    taking u_inf as the late mean of a step of finite span leaves (a1's late mean is zero, its true limit is
    not: -A <exp(-t/tau)> over the late part)."""
    below = np.flatnonzero(a1 / a1[0] < 1 / np.e) if a1[0] else []
    guess = max(float(tt[below[0]]) if len(below) else float(tt[-1]) / 3, 1.0)
    try:
        popt, pcov = optimize.curve_fit(lambda x, a, tau, c: a * np.exp(-x / tau) + c, tt, a1,
                                        p0=(a1[0], guess, 0.0), maxfev=20000)
    except (RuntimeError, ValueError):
        return None
    return float(popt[1]), float(np.sqrt(pcov[1, 1])), float(popt[0])


def relaxation(t, y, vx, y0, h, steps, t0):
    """The first-mode relaxation after the velocity steps (module docstring) of profiles vx [m/s] (rows at times
    t [s], slab centres y [m], bottom wall line y0, layer h [m]); steps: steps_of's [(start, end, V before,
    after / V*)]. Each step's a1(t), with u_inf its profile's mean over its last LATE_FRACTION and over its
    velocity jump (so that steps up and down add), is put on a common grid of the profile interval and
    averaged over the steps, then fitted with A exp(-t/tau1) + C over the whole span (_fit). Returns {tau1_t0, tau1_lo, tau1_hi (95 %:
    the fit's, widened to the jackknife over steps where there are >= 3), zeta_v_t0 (= 4 tau1), a0 (the
    fitted amplitude, over the stacked curve's first points), steps, n, t (t0 after a step), a1 (stacked)};
    None if too few rows follow."""
    t, vx, y = np.asarray(t, float), np.asarray(vx, float), np.asarray(y, float)
    dt_prof = float(np.median(np.diff(t))) if t.size > 1 else 0.0
    pieces = []
    for start, end, before, after in steps:
        m = (t > start) & (t <= end)
        if m.sum() < 8:
            continue
        ts, us, ys = t[m], vx[m], y[m]
        late = ts >= ts[0] + (1 - LATE_FRACTION) * (ts[-1] - ts[0])
        a1 = first_mode(ys, us - us[late].mean(axis=0), y0, h)
        pieces.append(((ts - start) / t0, a1 / (before - after)))   # steps up and down add
    if not pieces or dt_prof <= 0:
        return None
    span = min(p[0][-1] for p in pieces)
    grid = np.arange(0.5, span / (dt_prof / t0), 1.0) * dt_prof / t0

    def stack(ps):
        return np.mean([np.interp(grid, tt, a) for tt, a in ps], axis=0)
    a1 = stack(pieces)
    vstar_scale = np.abs(a1[:3]).mean()          # the stacked curve's scale (m/s per V*): its first points
    fit = _fit(grid, a1 / vstar_scale) if vstar_scale > 0 else None
    if fit is None:
        return None
    tau1, se, amp = fit
    if len(pieces) >= 3:                         # jackknife over the steps
        loo = [f[0] for f in (_fit(grid, stack(pieces[:k] + pieces[k + 1:]) / vstar_scale) for k in range(len(pieces)))
               if f is not None]
        if len(loo) == len(pieces):
            se = max(se, float(np.sqrt((len(loo) - 1) / len(loo) * np.sum((np.array(loo) - np.mean(loo)) ** 2))))
    q = stats.t.ppf(0.975, max(len(pieces) - 1, 1) if len(pieces) >= 3 else max(grid.size - 2, 1))
    return dict(tau1_t0=tau1, tau1_lo=tau1 - q * se, tau1_hi=tau1 + q * se, zeta_v_t0=4 * tau1, a0=amp,
                steps=len(pieces), n=int(grid.size), t=grid.tolist(), a1=(a1 / vstar_scale).tolist())


def diffusion_lag(s, x):
    """Phase lag [rad] behind the wall of the diffusion transfer function sinh(k s)/sinh(k) at heights s [/h]
    for x = omega h^2 / D (k^2 = i x; x < 0 the mirror image, a lead)."""
    s = np.asarray(s, float)
    if abs(x) < 1e-9:
        return np.zeros_like(s)
    k = np.sqrt(1j * abs(x))
    return np.sign(x) * -np.angle(np.sinh(k * s) / np.sinh(k))


def _lag_fit(s, ratio):
    """x = omega h^2/D of complex ratios U(s)/W (module docstring), or nan."""
    ok = np.isfinite(ratio) & (np.abs(ratio) > 0)
    if ok.sum() < 3:
        return float("nan")
    s, ratio = s[ok], ratio[ok]
    lag, w = -np.angle(ratio), np.abs(ratio)
    def res(q):
        return w * np.angle(np.exp(1j * (diffusion_lag(s, q[0]) - lag)))
    starts = [optimize.least_squares(res, [x0]) for x0 in (0.5, 3.0, 10.0, -3.0)]
    best = min(starts, key=lambda r: r.cost)
    return float(best.x[0])


def periodic_lag(t, y, vx, t_wall, v_wall, y0, h, t_start, period_t0, t0, harmonic=1, level=0.95):
    """zeta_v from the phase lag of the layer's velocity behind the wall's square wave (module docstring):
    profiles vx [m/s] (rows at times t [s], slab centres y [m]), the wall's velocity v_wall at t_wall, the
    bottom wall line y0 and height h [m], the first step at t_start [s], the square wave's period [t0].
    Returns {zeta_v_t0, zeta_lo, zeta_hi, x (omega h^2/D of the mean transfer function), periods, harmonic,
    per_period (each period's zeta_v), s, lag (the mean's lag of each slab [rad]), amplitude (|U/W|)}, or None
    with fewer than 2 whole periods."""
    t, vx, y = np.asarray(t, float), np.asarray(vx, float), np.asarray(y, float)
    period = period_t0 * t0
    n_per = int(np.floor((t[-1] - t_start) / period + 1e-9)) if t.size else 0
    if n_per < 2:
        return None
    w_at = np.interp(t, np.asarray(t_wall, float), np.asarray(v_wall, float))
    omega = 2 * np.pi * harmonic / period
    ratios, s_all = [], []
    for k in range(n_per):
        m = (t >= t_start + k * period) & (t < t_start + (k + 1) * period)
        if m.sum() < 4 * LAG_HARMONICS:
            return None
        tt = t[m] - t_start
        # a linear trend fitted jointly with the period's first LAG_HARMONICS harmonics (a trend removed alone
        # would take part of the square wave's fundamental with it)
        ph = 2 * np.pi * np.outer(tt / period, np.arange(1, LAG_HARMONICS + 1))
        basis = np.hstack([np.ones((tt.size, 1)), tt[:, None], np.cos(ph), np.sin(ph)])
        j = harmonic + 1                                  # the columns of cos, sin (n omega t)
        def amplitude(x):
            coef = np.linalg.lstsq(basis, x, rcond=None)[0]
            return coef[j] - 1j * coef[j + LAG_HARMONICS]
        ratios.append(amplitude(vx[m]) / amplitude(w_at[m]))
        s_all.append((y[m].mean(axis=0) - y0) / h)
    s = np.mean(s_all, axis=0)
    mean_ratio = np.mean(ratios, axis=0)
    x = _lag_fit(s, mean_ratio)
    per = np.array([_lag_fit(s, r) for r in ratios])
    scale = 4.0 / (np.pi ** 2 * omega * t0)      # zeta_v [t0] per unit x (omega is n 2 pi / P)
    zeta = scale * x
    good = per[np.isfinite(per)]
    se = float(np.std(good * scale, ddof=1) / np.sqrt(good.size)) if good.size >= 2 else float("nan")
    q = stats.t.ppf(0.5 + level / 2, max(good.size - 1, 1))
    return dict(zeta_v_t0=float(zeta), zeta_lo=float(zeta - q * se), zeta_hi=float(zeta + q * se), x=x,
                periods=n_per, harmonic=int(harmonic), per_period=(per * scale).tolist(), s=s.tolist(),
                lag=(-np.angle(mean_ratio)).tolist(), amplitude=np.abs(mean_ratio).tolist())


def power_law(x, y, level=0.95):
    """y = c x^b by least squares in logs: {b, b_lo, b_hi, c, n} with ``level`` intervals (Student t)."""
    lx, ly = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))
    fit = stats.linregress(lx, ly)
    q = stats.t.ppf(0.5 + level / 2, max(len(lx) - 2, 1))
    return dict(b=float(fit.slope), b_lo=float(fit.slope - q * fit.stderr), b_hi=float(fit.slope + q * fit.stderr),
                c=float(np.exp(fit.intercept)), n=int(len(lx)))


MAX_KEPT = 300    # rows of a relaxation's a1(t) kept in a run's summary (every k-th): the record's fit input


def velocity_run(attrs, s, prof):
    """The summary of a velocity-driven run (analysis.summary.summarize): ``steady`` (steady_friction over the
    run, or before the step of a stepped run: the window's start read from h, the second reading), ``steady_rule``
    (analysis.steady.steady_sliding: the steady rule on the profile and mu's drift) for an unstepped run, and, for a stepped run, ``relaxation`` (the first-mode fit
    after the step, its a1(t) thinned to MAX_KEPT rows) with the layer's h/d after the step, and for steps up and
    down ``lag`` (periodic_lag at the square wave's fundamental)."""
    c = params_of(attrs)
    t0, ramp = attrs["t0"], attrs["ramp_time"]
    t = np.asarray(s["t"], float)
    steps = steps_of(c, t0, ramp, float(t[-1]))
    t_step = steps[0][0] if steps else None
    keep = t <= t_step if t_step is not None else np.ones(t.size, bool)
    keep &= t >= ramp
    out = dict(velocity_over_vstar=c.forcing.velocity_over_vstar, t_step_t0=c.forcing.velocity_step_t0,
               steady=steady_friction(t[keep], s["x_top"][keep], s["h"][keep], s["reaction_t"][keep],
                                      s["reaction_n"][keep], s["phi"][keep], t0, c.grains.d, c.grains.rho_s))
    if not steps and prof and "vx" in prof:
        out["steady_rule"] = steady.steady_sliding(attrs, s, prof)
    if steps and prof and "vx" in prof:
        h = float(np.mean(np.asarray(s["h"], float)[t > t_step]))
        r = relaxation(prof["t"], prof["y_centre"], prof["vx"], attrs["y_bottom"], h, steps, t0)
        if r is not None:
            k = max(1, int(np.ceil(len(r["t"]) / MAX_KEPT)))
            r["t"], r["a1"] = r["t"][::k], r["a1"][::k]
            r["h_over_d"] = h / c.grains.d
            r["velocity_after_over_vstar"] = c.forcing.velocity_after_over_vstar
        out["relaxation"] = r
        if c.forcing.velocity_period_t0 > 0:
            out["lag"] = periodic_lag(prof["t"], prof["y_centre"], prof["vx"], t, s["vx_top"], attrs["y_bottom"], h,
                                      t_step, c.forcing.velocity_period_t0, t0)
    return out
