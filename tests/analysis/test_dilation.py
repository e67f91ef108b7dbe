"""Dilation, the ratchet and Chen-Spiers (analysis/dilation.py) on synthetic series."""
import numpy as np
import pytest

from analysis import dilation

T = 1.0   # s, the synthetic series' period


def test_ratchet_drift_and_failure_porosity():
    t = np.linspace(0, 10, 4000, endpoint=False)
    phi = 0.185 + 2e-4 * t / T + 1e-3 * np.sin(2 * np.pi * t)   # 2e-4 per cycle plus a reversible loop
    assert dilation.ratchet_drift(t, phi, T, 0.0) == pytest.approx(2e-4, rel=1e-3)
    assert dilation.ratchet_drift(t, 0.185 + 1e-3 * np.sin(2 * np.pi * t), T, 0.0) == pytest.approx(0, abs=1e-9)
    assert dilation.failure_porosity(t, phi, 5.0) == pytest.approx(0.186, abs=1e-6)
    assert dilation.thickness_change(np.array([2.0, 2.2]))[1] == pytest.approx(0.1)


def test_chen_spiers_limits_and_fit():
    assert dilation.chen_spiers_mu(0.2, 0.5, 1.0, 0.2) == pytest.approx(0.5)       # at phi_c: mu_sc
    phi = np.linspace(0.17, 0.2, 20)
    mu = dilation.chen_spiers_mu(phi, 0.3, 2.0, 0.21)
    assert np.all(np.diff(mu) < 0)                                                  # d mu / d phi < 0
    assert dilation.fit_chen_spiers(phi, mu, 0.3) == pytest.approx((2.0, 0.21), rel=1e-4)
