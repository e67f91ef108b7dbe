"""Porosity, dilation and friction: ratchet drift, failure porosity, phase space, Chen-Spiers mu(phi).

Arrays in SI; porosity is the layer's 2D porosity (physics.geometry.layer_porosity).
"""
import numpy as np

from analysis.cycles import cycle_masks
from scipy.optimize import curve_fit

__all__ = ["failure_porosity", "cycle_means", "ratchet_drift", "thickness_change", "phase_space",
           "chen_spiers_mu", "fit_chen_spiers"]


def failure_porosity(t, phi, t_fail):
    """phi at the failure onset (Fig. 5, phi_f); nan if the run did not fail."""
    return float(np.interp(t_fail, t, phi)) if t_fail is not None else float("nan")


def cycle_means(t, y, period, t_start, t_end=None):
    """Mean of y over each complete forcing cycle from t_start (to t_end): (cycle index, means)."""
    y = np.asarray(y)
    means = np.array([y[m].mean() for m in cycle_masks(t, period, t_start, t_end) if m.any()])
    return np.arange(means.size), means


def ratchet_drift(t, phi, period, t_start, t_end=None):
    """Net porosity increment per cycle [1/cycle]: slope of the cycle-mean porosity against cycle number.

    A closed reversible loop gives 0; the ratchet of Fig. 6B a positive slope. Needs >= 2 cycles."""
    k, m = cycle_means(t, phi, period, t_start, t_end)
    if k.size < 2:
        return float("nan")
    return float(np.polyfit(k, m, 1)[0])


def thickness_change(h):
    """Delta h / h0 of a layer-thickness series (Fig. 9)."""
    h = np.asarray(h)
    return h / h[0] - 1.0


def phase_space(t, phi, v, vstar, t_fail=None):
    """(phi, V/V*, t) before failure (all samples if it did not fail), for Fig. 6."""
    t = np.asarray(t)
    m = t < t_fail if t_fail is not None else np.ones_like(t, dtype=bool)
    return np.asarray(phi)[m], np.asarray(v)[m] / vstar, t[m]


def chen_spiers_mu(phi, mu_sc, H, phi_c):
    """Chen-Spiers friction (paper Eq. 2): (mu_sc + 2H(phi_c - phi)) / (1 - 2 mu_sc H (phi_c - phi))."""
    x = 2 * H * (phi_c - np.asarray(phi))
    return (mu_sc + x) / (1 - mu_sc * x)


def fit_chen_spiers(phi, mu, mu_sc):
    """Least-squares (H, phi_c) of Eq. 2 to measured (phi, mu) pairs at given contact friction mu_sc."""
    (H, phi_c), _ = curve_fit(lambda p, H, pc: chen_spiers_mu(p, mu_sc, H, pc), np.asarray(phi),
                              np.asarray(mu), p0=(1.0, float(np.max(phi)) + 0.01))
    return float(H), float(phi_c)


def chen_spiers_points(points, mu_sc):
    """Eq. 2 against failure points [(phi_f, mu_f = tau / sigma'_n at the onset)] of the failing sheared runs:
    {n, phi (lo, hi), mu (lo, hi), correlation, H, phi_c, r2} (H, phi_c, r2 None when the fit fails), or None
    with fewer than 3 points."""
    if len(points) < 3:
        return None
    phi, mu = map(np.array, zip(*points))
    out = dict(n=len(points), phi=(float(phi.min()), float(phi.max())), mu=(float(mu.min()), float(mu.max())),
               correlation=float(np.corrcoef(phi, mu)[0, 1]), mu_sc=mu_sc, H=None, phi_c=None, r2=None)
    try:
        H, pc = fit_chen_spiers(phi, mu, mu_sc)
    except RuntimeError:
        return out
    pred = chen_spiers_mu(phi, mu_sc, H, pc)
    out.update(H=H, phi_c=pc, r2=float(1 - np.sum((mu - pred) ** 2) / np.sum((mu - mu.mean()) ** 2)))
    return out
