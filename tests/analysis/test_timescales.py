"""The layer's timescales (analysis/timescales.py) on known answers."""
import numpy as np
import pytest

from analysis import timescales


def test_timescales_of_table1():
    # paper Sec. 3.4: zeta_v ~ 1e4 t0 ~ 0.04 s with lambda = 232.5 t0, h = 48 d, sigma' ~ 0.75 sigma0
    t0 = 3.63e-6
    z = timescales.zeta_v(2640, 0.185, 0.48, 0.75e7, 232.5 * t0)
    assert 0.02 < z < 0.05
    assert timescales.zeta_p(1e-9, 0.185, 1e-3, 0.48, 1e-11) == pytest.approx(0.185e-12 * 0.2304 / 1e-11)
    v = np.linspace(0.1, 1, 50)
    mu_k, lam, r2 = timescales.fit_lambda_sliding(v, np.full(50, 0.5), 0.3 + 0.01 * v / 0.5)
    assert (mu_k, lam, r2) == pytest.approx((0.3, 0.01, 1.0))
