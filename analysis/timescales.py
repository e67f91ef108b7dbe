"""Timescales of the layer (paper Sec. 3.4): momentum diffusion zeta_v (Eq. 16), pore-pressure diffusion
zeta_P, the crossover frequency f_c = 1/zeta_v, and the velocity-strengthening coefficient lambda.

  zeta_v = (4/pi^2) rho_s (1 - phi) h^2 / ((sigma_n - P) lambda)      [s]
  zeta_P = beta phi eta h^2 / k                                       [s]
  mu = mu_k + lambda * gamma_dot,  gamma_dot = V / h                   (lambda [s])
"""
import numpy as np

from physics.fluid import diffusivity
from configs import params_of

__all__ = ["zeta_v", "zeta_p", "fit_lambda_sliding", "injection_lambda"]


def zeta_v(rho_s, phi, h, sigma_eff, lam):
    """Momentum-diffusion time [s] of Eq. 16."""
    return 4.0 / np.pi ** 2 * rho_s * (1 - phi) * h ** 2 / (sigma_eff * lam)


def zeta_p(beta, phi, eta, h, k):
    """Pore-pressure diffusion time h^2 / D [s] (D: physics.fluid.diffusivity): Table 1's, the fluid's storage
    beta phi alone; the coupled layer's skeleton stores 2.1-2.4 x beta phi more under a ramp, 1.0-1.4 x (with a
    loss) under a cycle at 1-10 Hz and 0.3-0.7 x at 50-200 Hz (physics.fluid.skeleton_storage; docs/results.md,
    "The pressure lag is the skeleton's storage")."""
    return h ** 2 / diffusivity(k, beta, eta, phi)


def fit_lambda_sliding(v, h, mu, v_min=0.0):
    """(mu_k, lambda [s], r^2) of mu = mu_k + lambda V/h over samples with V > v_min (sliding)."""
    v, h, mu = map(np.asarray, (v, h, mu))
    m = v > v_min
    if np.count_nonzero(m) < 3:
        return float("nan"), float("nan"), float("nan")
    g = v[m] / h[m]
    A = np.stack([np.ones_like(g), g], axis=1)
    (mu_k, lam), *_ = np.linalg.lstsq(A, mu[m], rcond=None)
    pred = A @ np.array([mu_k, lam])
    ss = np.sum((mu[m] - mu[m].mean()) ** 2)
    r2 = 1 - np.sum((mu[m] - pred) ** 2) / ss if ss > 0 else float("nan")
    return float(mu_k), float(lam), float(r2)


def injection_lambda(attrs, s, m):
    """lambda read off the post-failure sliding of the constant-rate injection run (its record's attrs, series
    and summary m): {mu_k, lambda_t0, r2, zeta_v_t0, f_c_hz (simulated), f_c_paper_hz, zeta_p_s}, or None if it
    did not fail. A slide of a few hundred t0 under a changing load: a weak fit (docs/clocks.md measures
    lambda from steady sliding instead)."""
    if m.get("t_fail") is None:
        return None
    c = params_of(attrs)
    slide = np.asarray(s["t"]) > m["t_fail"]
    mu = np.asarray(s["reaction_t"])[slide] / np.maximum(np.asarray(s["reaction_n"])[slide], 1.0)
    mu_k, lam, r2 = fit_lambda_sliding(np.asarray(s["vx_top"])[slide], np.asarray(s["h"])[slide], mu,
                                       c.failure.velocity_over_vstar * attrs["vstar"])
    seff = float(np.mean(np.asarray(s["reaction_n"])[slide]))
    zv = zeta_v(c.grains.rho_s, m["phi0"], s["h"][0], seff, lam) if lam > 0 else float("nan")
    return dict(mu_k=mu_k, lambda_t0=lam / attrs["t0"], r2=r2, zeta_v_t0=zv / attrs["t0"], f_c_hz=1 / zv,
                f_c_paper_hz=1 / zv / (attrs["f_sim"] / c.forcing.frequency),
                zeta_p_s=zeta_p(c.fluid.beta, m["phi0"], c.fluid.eta, s["h"][0], c.fluid.k_mean))
