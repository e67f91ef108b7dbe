"""Momentum balance of the grain-fluid mixture normal to the layer (paper Eqs. 17-18), from profiles.

  d/dy(rho v^2 / 2) + dP/dy + d sigma'_yy/dy + rho dv_y/dt = 0          (Eq. 18)

Terms are evaluated on the slab profiles of a run file: rho [kg/m3] = slab density, v the slab
mass-weighted velocity, sigma'_yy the slab effective stress (compression > 0), P the pore pressure
(grid row means, linearly interpolated to the slab centres; 0 in a dry run). Gradients by central
differences in y (one-sided at the end slabs), the time derivative by central differences between
profile samples. Each term is returned normalised by E/d (the paper's "normalised by d/E" multiplies a
force density by d/E), shape (samples, slabs), with the sign it has in Eq. 18. The paper's sigma' is
compression-positive, as ours is: its Eq. 17 reads rho Dv/Dt = -grad P - div sigma', so a layer at rest
has dP/dy = -d sigma'_yy/dy (the total stress uniform) and the two terms cancel; the 'residual', the sum
of the four, is what the profiles leave unbalanced (docs/analysis.md, "The momentum balance").
"""
import numpy as np
from configs import params_of
from store.records import PRE_FAILURE_CYCLES   # the record keeps these periods at full profile density

__all__ = ["momentum_terms", "mean_magnitudes", "pressure_profile", "stress_swing", "stress_wave", "column_profile",
           "column_fit", "column_over_window"]


def _ddy(f, y):
    return np.gradient(f, y, axis=-1)


def pressure_profile(P_grid, y0, dy_grid, y_slabs):
    """Row-mean pore pressure (samples, ny) interpolated at slab centres (samples, slabs)."""
    P_row = np.asarray(P_grid).mean(axis=-1)
    out = np.empty(np.shape(y_slabs))
    for k in range(out.shape[0]):
        yg = y0 + dy_grid[k] * np.arange(P_row.shape[1])
        out[k] = np.interp(y_slabs[k], yg, P_row[k])
    return out


def momentum_terms(prof, E, d, y0=None):
    """Dict of Eq. 18 terms / (E/d), each (samples, slabs): kinetic, seepage (0 if dry), stress, inertia,
    and 'residual', their sum (0 where the profiles balance)."""
    t, y = prof["t"], prof["y_centre"]
    rho, vx, vy = prof["density"], prof["vx"], prof["vy"]
    scale = E / d
    kin = np.array([_ddy(0.5 * rho[k] * (vx[k] ** 2 + vy[k] ** 2), y[k]) for k in range(t.size)])
    stress = np.array([_ddy(prof["sigma_yy"][k], y[k]) for k in range(t.size)])
    inertia = rho * np.gradient(vy, t, axis=0) if t.size > 1 else np.zeros_like(vy)
    if "P_grid" in prof:
        P = pressure_profile(prof["P_grid"], y0, prof["grid_dy"], y)
        seep = np.array([_ddy(P[k], y[k]) for k in range(t.size)])
    else:
        seep = np.zeros_like(kin)
    terms = dict(kinetic=kin / scale, seepage=seep / scale, stress=stress / scale, inertia=inertia / scale)
    terms["residual"] = sum(terms.values())
    return terms


def mean_magnitudes(terms, mask=None):
    """Time- and slab-averaged |term| (Fig. 8); mask selects samples (e.g. pre-failure)."""
    out = {}
    for k, v in terms.items():
        v = v if mask is None else v[mask]
        out[k] = float(np.mean(np.abs(v))) if v.size else float("nan")
    return out


def stress_swing(t, sigma_yy, t_start, t_end):
    """Half the range, (max - min) / 2, of each slab's sigma'_yy over the profiles at t_start <= t <= t_end:
    how far the cycle swings the load inside the layer [units of sigma_yy, one value per slab; NaN with
    fewer than 2 profiles]. Against the imposed amplitude it shows where the layer amplifies the cycle
    (a standing wave) or damps it (docs/results.md, "Mode III")."""
    t, sig = np.asarray(t, float), np.asarray(sigma_yy, float)
    m = (t >= t_start) & (t <= t_end)
    if np.count_nonzero(m) < 2:
        return np.full(sig.shape[1], np.nan)
    return (np.nanmax(sig[m], axis=0) - np.nanmin(sig[m], axis=0)) / 2.0


def stress_wave(t, sigma_yy, y, period, t_start, t_end):
    """(amplitude per slab, phase per slab [rad], wave speed [m/s]) of the forcing-frequency part of sigma'_yy
    over t_start <= t <= t_end: a least-squares fit of mean + drift + A cos(wt - phase) to each slab (w =
    2 pi / period [s]), and the speed w / |d phase / dy| of a straight-line fit of the phase against the
    slab heights y [m]. A wave travelling through the layer has a phase that grows with the distance from
    the loaded wall; a standing one has none (speed inf). NaNs with fewer than 5 profiles."""
    t, sig, y = np.asarray(t, float), np.asarray(sigma_yy, float), np.asarray(y, float)
    m = (t >= t_start) & (t <= t_end)
    if np.count_nonzero(m) < 5:
        nan = np.full(sig.shape[1], np.nan)
        return nan, nan, float("nan")
    w, tm = 2.0 * np.pi / period, t[m]
    basis = np.column_stack([np.cos(w * tm), np.sin(w * tm), np.ones_like(tm), tm - tm.mean()])
    coef = np.linalg.lstsq(basis, sig[m], rcond=None)[0]
    amp, phase = np.hypot(coef[0], coef[1]), np.unwrap(np.arctan2(coef[1], coef[0]))
    slope = np.polyfit(y, phase, 1)[0]
    return amp, phase, (w / abs(slope)) if slope != 0 else float("inf")


def column_profile(s, h, omega, c, q):
    """Complex sigma'_yy amplitude, over the top's, of a 1D column fixed at s = 0 and stress-loaded at s = h
    [m], for a wave of phase speed c [m/s] and quality factor Q at omega [rad/s]: cos(k s) / cos(k h) with
    k = (omega / c)(1 - i / 2Q) (attenuation alpha = omega / 2Qc; Q = inf: undamped, resonant at
    omega h / c = pi/2, 3 pi/2, ...). Q = 1/(omega tau) for a Kelvin-Voigt (dashpot) solid of relaxation
    time tau; a frequency-independent Q is a rate-independent (frictional, hysteretic) loss."""
    k = (omega / c) * (1.0 - 0.5j / q)
    return np.cos(k * np.asarray(s, float)) / np.cos(k * h)


def column_from_ratio(ratio, h, omega, c_near, branches=12):
    """(c [m/s], Q) of the column of :func:`column_profile` whose fixed wall sees ``ratio`` = complex
    amplitude at s = 0 over the loaded top's (e.g. the bottom wall's stress swing over the imposed one, as
    A exp(-i phase), phase the bottom's lag): 1/cos(k h) = ratio, k h = +-arccos(1/ratio) + 2 pi n, on the
    branch whose c lies nearest c_near [m/s] (two wall values cannot tell the wavelengths apart). (nan, nan)
    when no branch is a damped wave (Q > 0)."""
    best = (float("nan"), float("nan"))
    for n in range(branches):
        for sign in (1.0, -1.0):
            kh = sign * np.arccos(1.0 / complex(ratio)) + 2.0 * np.pi * n
            if kh.real <= 0 or kh.imag >= 0:
                continue
            c, q = omega * h / kh.real, -kh.real / (2.0 * kh.imag)
            if not np.isfinite(best[0]) or abs(c - c_near) < abs(best[0] - c_near):
                best = (float(c), float(q))
    return best


def column_fit(s, amp, phase, h, omega):
    """(c [m/s], Q, rms misfit / top amplitude) of :func:`column_profile` fitted to a measured profile of
    amplitude amp and phase [rad] (as :func:`stress_wave` returns) at heights s [m] above the fixed wall:
    least squares over the complex amplitudes, a free complex factor, (k h, 1/Q) from a grid then refined.
    NaNs when a value is missing."""
    from scipy.optimize import minimize
    s, amp, phase = (np.asarray(v, float) for v in (s, amp, phase))
    if not (np.all(np.isfinite(amp)) and np.all(np.isfinite(phase))) or amp.size < 4:
        return float("nan"), float("nan"), float("nan")
    z = amp * np.exp(-1j * phase)

    def misfit(x):                       # x = (k h, 1/Q): the best free factor C is linear least squares
        m = column_profile(s, h, omega, omega * h / x[0], 1.0 / x[1]) if x[0] > 0 and x[1] > 0 else None
        if m is None or not np.all(np.isfinite(m)):
            return np.inf
        cfac = np.vdot(m, z) / np.vdot(m, m)
        return float(np.sum(np.abs(z - cfac * m) ** 2))

    grid = [(kh, iq) for kh in np.linspace(0.1, 30.0, 300) for iq in np.geomspace(1e-3, 3.0, 40)]
    best = min(grid, key=misfit)
    res = minimize(misfit, best, method="Nelder-Mead", options=dict(xatol=1e-6, fatol=1e-14, maxiter=4000))
    kh, iq = res.x
    return float(omega * h / kh), float(1.0 / iq), float(np.sqrt(res.fun / s.size) / amp[-1])


def column_over_window(attrs, prof, t_start, t_end):
    """The damped column (:func:`column_fit`) of a run's sigma'_yy profiles over t_start <= t <= t_end [s]:
    dict(profiles, ratio = fitted amplitude bottom slab / top slab, c [m/s], Q, misfit), with heights taken
    above the fixed wall (attrs y_bottom), the layer height attrs h0 and the run's period; NaNs with fewer
    than 5 profiles."""
    t = np.asarray(prof["t"], float)
    y = np.asarray(prof["y_centre"][-1], float)
    amp, phase, speed = stress_wave(t, prof["sigma_yy"], y, attrs["period"], t_start, t_end)
    n = int(np.count_nonzero((t >= t_start) & (t <= t_end)))
    if not np.isfinite(speed):
        return dict(profiles=n, ratio=float("nan"), c=float("nan"), Q=float("nan"), misfit=float("nan"))
    c, q, mis = column_fit(y - attrs["y_bottom"], amp, phase, attrs["h0"], 2.0 * np.pi / attrs["period"])
    return dict(profiles=n, ratio=float(amp[0] / amp[-1]), c=c, Q=q, misfit=mis)




def pre_failure_window(a, m, prof):
    """Boolean mask of the profiles in the pre-failure window of a cyclic run (attrs a, summary m, profiles):
    the PRE_FAILURE_CYCLES periods before the first slip (from the end of the ramp if it fails sooner), or before
    the end of a run that does not fail; and its label."""
    t = prof["t"]
    failed = m["t_fail"] is not None
    end = m["t_fail"] if failed else t[-1]
    on = (t > max(a["ramp_time"], end - PRE_FAILURE_CYCLES * a["period"])) & (t <= end)
    return on, ("pre-failure" if failed else "last %d periods, no failure" % PRE_FAILURE_CYCLES)


TERMS = ("stress", "seepage", "inertia", "kinetic")     # Eq. 18's terms (momentum_terms)


def closure(attrs, m, prof):
    """How well Eq. 18 closes (docs/results.md, "The momentum balance"): {term: mean |term| / (E/d), 'residual':
    mean |sum|, 'ratio': residual / largest term, 'profiles': n} over the pre-failure window of a run (attrs,
    summary m, profiles), or None without stress profiles (or with fewer than 3 in the window)."""
    if "sigma_yy" not in prof or prof["t"].size < 3:
        return None
    on, _ = pre_failure_window(attrs, m, prof)
    if on.sum() < 3:
        return None
    c = params_of(attrs)
    mags = mean_magnitudes(momentum_terms(prof, c.grains.E, c.grains.d, attrs["y_bottom"]), on)
    mags["ratio"] = mags["residual"] / max(mags[k] for k in TERMS)
    mags["profiles"] = int(on.sum())
    return mags
