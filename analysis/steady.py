"""Steady sliding shown by the data (docs/clocks.md, "The steady rule"): where a velocity-driven run's shear flow has
left the start-up behind, read from its velocity profile and the drift of its friction, not from h.

A run is cut into blocks of equal duration, each at least ``ACF_BLOCKS`` times mu's autocorrelation time (measured
on the run's second half, ``autocorrelation_time``) and at most ``MAX_BLOCKS`` of them. A window of the run's last
blocks, from block k0 to the end, is steady when

1. **its profile is linear** (``profile_departure``): the first sine mode a1 = 2 int_0^1 (u - s) sin(pi s) ds of the
   window's time-mean velocity profile u = vx / V (s = height above the bottom wall's centre line over h) is within
   ``A1_TOL`` of zero. The start-up from a wall set moving over a layer at rest has a1 = -(2/pi) exp(-pi^2 nu t/h^2),
   -0.64 at the start, and passes -A1_TOL at nu t/h^2 = 0.26; a flow localized in a band has |a1| ~ 0.1-0.4 for as
   long as it stays localized (its shear rate is not V/h, so it gives no mu(V/h));
2. **its profile stays there**: the time-mean profile of each half of the window is within A1_TOL too (a window
   that holds the end of the start-up, or a band that forms or moves, fails in one half);
3. **its friction has stopped drifting**: mu's linear trend across the window (block means mu_b = sum tau / sum
   sigma'_n) is not distinguishable from zero at 95 %;

and holds at least ``MIN_BLOCKS`` blocks. The window opens at the first block k0 from which all three hold; a run
with no such window is not steady and gives no mu. Over the window: mu = sum tau / sum sigma'_n, its standard
error from the block means, and the shear rate V/h.

``steady_sliding(attrs, s, prof)`` applies it to a run (its Params through configs.params_of); ``start_up_profile``
is the analytic start-up, the rule's test case. Pure numpy/scipy; times in t0 where the name says so.
"""
import numpy as np
from scipy import stats

from configs import params_of

__all__ = ["A1_TOL", "ACF_BLOCKS", "MAX_BLOCKS", "MIN_BLOCKS", "autocorrelation_time", "profile_departure",
           "start_up_profile", "blocks", "steady_window", "steady_sliding"]

A1_TOL = 0.05      # |a1| of the window's mean profile (and its trend): the start-up solution there at nu t/h^2 = 0.26
ACF_BLOCKS = 2.0   # a block lasts at least this many autocorrelation times of mu: block means nearly independent
MAX_BLOCKS = 20    # at most this many blocks a run (shorter autocorrelation: the run's length / 20)
MIN_BLOCKS = 8     # a steady window holds at least this many blocks (a trend's 95 % test on >= 6 degrees of freedom)
LEVEL = 0.95


def autocorrelation_time(x, dt):
    """Integrated autocorrelation time [units of dt] of series x sampled every dt: dt (1/2 + sum of the normalized
    autocorrelation up to its first zero)."""
    x = np.asarray(x, float) - np.mean(x)
    n = len(x)
    if n < 4 or not np.any(x):
        return float(dt)
    f = np.fft.rfft(x, 2 * n)
    ac = np.fft.irfft(f * np.conj(f))[:n]
    ac = ac / ac[0]
    zero = np.flatnonzero(ac <= 0)
    k = int(zero[0]) if len(zero) else n
    return float(dt * (0.5 + np.sum(ac[1:k])))


def profile_departure(s, u):
    """First sine mode a1 = 2 int (u - s) sin(pi s) ds of profile u (velocity over the wall's, at heights s over h,
    0 at the bottom wall and 1 at the top), midpoint rule over the slabs: 0 for the linear profile u = s."""
    s, u = np.asarray(s, float), np.asarray(u, float)     # analysis.clocks.first_mode of u - s (clocks imports this)
    return float(2.0 * np.sum((u - s) * np.sin(np.pi * s) * np.gradient(s)))


def start_up_profile(s, nu_t_over_h2, modes=200):
    """u(s, t) of a layer at rest whose top wall is set moving at t = 0 (bottom fixed; a diffusion of momentum
    with diffusivity nu): s - sum_n 2 (-1)^(n+1) / (n pi) sin(n pi s) exp(-n^2 pi^2 nu t/h^2)."""
    s = np.asarray(s, float)
    n = np.arange(1, modes + 1)[:, None]
    return s - np.sum(2 * (-1.0) ** (n + 1) / (n * np.pi) * np.sin(n * np.pi * s) * np.exp(-(n * np.pi) ** 2 * nu_t_over_h2),
                      axis=0)


def blocks(t, tau, sigma, tp, s_prof, u_prof, t_start):
    """Block means from t_start [s] on: (edges [s], mu_b, the profiles' s and u means and count per block, mu's
    autocorrelation time [s]). t, tau, sigma: series [s, Pa, Pa]; tp, s_prof, u_prof: profile times [s], heights / h, velocities / V."""
    t, tau, sigma = (np.asarray(a, float) for a in (t, tau, sigma))
    on = t >= t_start
    mu = tau[on] / sigma[on]
    dt = float(np.median(np.diff(t[on]))) if on.sum() > 1 else 0.0
    run = t[on][-1] - t_start if on.any() else 0.0
    tau_mu = autocorrelation_time(mu[len(mu) // 2:], dt)
    n = int(min(MAX_BLOCKS, np.floor(run / max(ACF_BLOCKS * tau_mu, 1e-300))))
    if n < 1:
        return np.array([t_start]), np.array([]), [], tau_mu
    edges = t_start + run * np.arange(n + 1) / n
    mu_b, prof_b = [], []
    tp = np.asarray(tp, float)
    for a, b in zip(edges[:-1], edges[1:]):
        m = on & (t >= a) & (t <= b)
        mu_b.append(tau[m].sum() / sigma[m].sum())
        pm = (tp >= a) & (tp <= b)
        prof_b.append((np.mean(s_prof[pm], axis=0), np.mean(u_prof[pm], axis=0), int(pm.sum())) if pm.any()
                      else (None, None, 0))
    return edges, np.array(mu_b), prof_b, tau_mu


def _trend(x, y):
    """(change of y across x's span by its least-squares line, the change's 95 % half-width)."""
    fit = stats.linregress(x, y)
    span = x[-1] - x[0]
    q = stats.t.ppf(0.5 + LEVEL / 2, len(x) - 2)
    return float(fit.slope * span), float(q * fit.stderr * span)


def _window_a1(prof_b):
    """a1 of the time-mean profile of blocks prof_b (each weighted by its profile count)."""
    w = np.array([n for _, _, n in prof_b], float)
    sb = sum(p[0] * n for p, n in zip(prof_b, w)) / w.sum()
    ub = sum(p[1] * n for p, n in zip(prof_b, w)) / w.sum()
    return profile_departure(sb, ub)


def steady_window(edges, mu_b, prof_b):
    """The steady window of a run's blocks (module docstring): {k0, blocks, a1, a1_first, a1_second (the halves'),
    mu_drift, mu_drift_hw} of the first window that passes, or {reason, ...} of the longest one tried when none does."""
    n = len(mu_b)
    mid = 0.5 * (edges[:-1] + edges[1:])
    last = None
    for k0 in range(0, max(n - MIN_BLOCKS + 1, 0)):
        sel = slice(k0, n)
        if any(p[2] == 0 for p in prof_b[sel]):
            continue
        half = k0 + (n - k0) // 2
        a1, a1_first, a1_second = (_window_a1(prof_b[a:b]) for a, b in ((k0, n), (k0, half), (half, n)))
        mu_tr, mu_hw = _trend(mid[sel], mu_b[sel])
        checks = dict(k0=k0, blocks=n - k0, a1=a1, a1_first=a1_first, a1_second=a1_second, mu_drift=mu_tr,
                      mu_drift_hw=mu_hw)
        fails = []
        if abs(a1) > A1_TOL:
            fails.append("profile departs from linear (|a1| > %g)" % A1_TOL)
        elif max(abs(a1_first), abs(a1_second)) > A1_TOL:
            fails.append("profile changes within the window (a half's |a1| > %g)" % A1_TOL)
        if abs(mu_tr) > mu_hw:
            fails.append("mu drifts")
        if not fails:
            return checks
        if last is None:
            last = dict(checks, reason="; ".join(fails))
    return last or dict(reason="fewer than %d blocks" % MIN_BLOCKS, blocks=n)


def steady_sliding(attrs, s, prof):
    """The steady rule on one velocity-driven run (its record or run file: attrs, series, profiles): {steady (bool),
    reason, start_t0, window_t0, blocks, tau_mu_t0, a1 (and its halves'), mu_drift (+ its 95 % half-width), and when steady
    mu, mu_se, gamma_dot_t0 (V/h over the window [1/t0]), inertial, sigma (mean sigma'_n [Pa]), h_over_d, phi}."""
    p = params_of(attrs)
    t0, ramp = attrs["t0"], attrs["ramp_time"]
    t = np.asarray(s["t"], float)
    tp = np.asarray(prof["t"], float)
    h_p = np.interp(tp, t, s["h"])
    v_p = np.interp(tp, t, s["vx_top"])
    s_prof = (np.asarray(prof["y_centre"], float) - attrs["y_bottom"]) / h_p[:, None]
    u_prof = np.asarray(prof["vx"], float) / v_p[:, None]
    edges, mu_b, prof_b, tau_mu = blocks(t, s["reaction_t"], s["reaction_n"], tp, s_prof, u_prof, ramp)
    w = steady_window(edges, mu_b, prof_b)
    out = dict(steady="reason" not in w, reason=w.get("reason", ""), tau_mu_t0=tau_mu / t0,
               blocks_run=len(mu_b), block_t0=float((edges[1] - edges[0]) / t0) if len(edges) > 1 else float("nan"),
               **{k: float(v) if isinstance(v, (float, np.floating)) else v for k, v in w.items() if k != "reason"})
    if not out["steady"]:
        return out
    a = edges[w["k0"]]
    m = t >= a
    tau, sig = np.asarray(s["reaction_t"], float)[m], np.asarray(s["reaction_n"], float)[m]
    x, h = np.asarray(s["x_top"], float)[m], np.asarray(s["h"], float)[m]
    rate = (x[-1] - x[0]) / (t[m][-1] - t[m][0]) / h.mean()
    mu_w = mu_b[w["k0"]:]
    out.update(start_t0=float((a - ramp) / t0), window_t0=float((t[m][-1] - a) / t0),
               mu=float(tau.sum() / sig.sum()), mu_se=float(mu_w.std(ddof=1) / np.sqrt(len(mu_w))),
               gamma_dot_t0=float(rate * t0), inertial=float(rate * p.d / np.sqrt(sig.mean() / p.grains.rho_s)),
               sigma=float(sig.mean()), h_over_d=float(h.mean() / p.d), phi=float(np.mean(np.asarray(s["phi"])[m])))
    return out
