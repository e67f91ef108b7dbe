"""The tau = 0 controls' drift (analysis/drift.py)."""
from tests.study_helpers import full_config


def test_tau0_drift_tells_a_lasting_drift_from_a_one_window_step(monkeypatch):
    """A wall creeping at 3e-4 V* reads 3e-4 V* over every window and its drift in d; a single step of
    3e-4 d inside one period reads step/(k T V*) over W = k T: above v_th at W = T, below at W = 10 T.
    A window longer than the forcing gives None. The block table puts the step in its block."""
    import numpy as np
    from analysis import drift as tau0_drift
    T, t0, vstar = 3.0, 1.0, 1.0                          # d = V* t0 = 1
    t = np.arange(0.0, 200 * T, T / 6)
    attrs = dict(config=full_config({}), vstar=vstar, period=T, ramp_time=0.0, t0=t0)
    drift, per_period, peaks, _ = tau0_drift.drift_row(attrs, dict(t=t, x_top=-3e-4 * t), windows=(1, 10, 100, 300))
    assert abs(drift + 3e-4 * t[-1]) < 1e-12 and abs(per_period - 6) < 1e-9
    assert np.allclose(peaks[:3], 3e-4) and peaks[3] is None
    step = np.where(t >= 100 * T + 1.0, 3e-4, 0.0)
    _, _, peaks, at = tau0_drift.drift_row(attrs, dict(t=t, x_top=step), windows=(1, 10))
    assert abs(peaks[0] - 1e-4) < 1e-12 and abs(peaks[1] - 1e-5) < 1e-12 and 100 <= at[0] <= 101
    ones = np.ones_like(t)
    rows = tau0_drift.blocks(attrs, dict(t=t, x_top=step, phi=0.19 * ones, n_contacts=300 * ones, e_kin=ones), 50)
    assert [r[0] for r in rows] == [0, 50, 100, 150]
    assert [round(r[1] / 3e-4, 9) for r in rows] == [0, 0, 1, 0] and np.allclose(rows[2][2:], (0.19, 300.0, 1.0))
