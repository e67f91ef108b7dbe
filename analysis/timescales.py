"""Timescales of the layer (paper Sec. 3.4): momentum diffusion zeta_v (Eq. 16), pore-pressure diffusion
zeta_P, the crossover frequency f_c = 1/zeta_v, and the velocity-strengthening coefficient lambda.

  zeta_v = (4/pi^2) rho_s (1 - phi) h^2 / ((sigma_n - P) lambda)      [s]
  zeta_P = beta phi eta h^2 / k                                       [s]
  mu = mu_k + lambda * gamma_dot,  gamma_dot = V / h                   (lambda [s])
"""
import numpy as np

from physics.fluid import diffusivity

__all__ = ["zeta_v", "zeta_p", "fit_lambda"]


def zeta_v(rho_s, phi, h, sigma_eff, lam):
    """Momentum-diffusion time [s] of Eq. 16."""
    return 4.0 / np.pi ** 2 * rho_s * (1 - phi) * h ** 2 / (sigma_eff * lam)


def zeta_p(beta, phi, eta, h, k):
    """Pore-pressure diffusion time h^2 / D [s] (D: physics.fluid.diffusivity): Table 1's, the fluid's storage
    beta phi alone; the coupled layer's skeleton stores 2.1-2.4 x beta phi more under a ramp, 1.0-1.4 x (with a
    loss) under a cycle at 1-10 Hz and 0.3-0.7 x at 50-200 Hz (physics.fluid.skeleton_storage; docs/results.md,
    "The pressure lag is the skeleton's storage")."""
    return h ** 2 / diffusivity(k, beta, eta, phi)


def fit_lambda(v, h, mu, v_min=0.0):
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
