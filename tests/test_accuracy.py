"""Error measures and the stability criterion (analysis/accuracy.py, analysis/stability.py)."""
import numpy as np
import pytest

from analysis import accuracy, stability


def test_error_norms_and_stability_checks():
    s = dict(t=np.arange(5.0), t_forcing=np.arange(5.0), vx_top=np.ones(5), phi=np.full(5, 0.2))
    r = dict(s, vx_top=np.full(5, 2.0), phi=np.full(5, 0.21))
    assert accuracy.velocity_error(s, r, 1.0) == pytest.approx((0.5, 1.0))
    assert accuracy.porosity_error(s, r) == pytest.approx(0.01)
    attrs = dict(config={"load.sigma0": 1e7, "grains.E": 1e10}, vstar=1e3, length=1.0, thickness_D=0.01)
    good = dict(vx_top=np.zeros(3), vy_top=np.zeros(3), h=np.ones(3), e_kin=np.zeros(3))
    assert stability.violations(attrs, good) == []
    assert stability.violations(attrs, dict(good, vx_top=np.array([0, np.nan, 0]))) == ["vx_top is not finite"]
    assert "wall speed" in stability.violations(attrs, dict(good, vx_top=np.array([0, 500.0, 0])))[0]
