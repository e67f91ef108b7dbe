"""The wet layer's pressure lag (analysis/pressure_lag.py)."""
from tests.study_helpers import full_config


def test_pressure_lag_reads_the_ramp_rate_from_the_run_and_the_skeleton_from_the_rows(monkeypatch):
    """A synthetic wet ramp (base at 2e7 Pa/s, top 1e5 Pa behind, uniform rows): measured lag 0.01 sigma0;
    rows with beta phi alone give Table 1's estimate; rows that dilate by dphi give the skeleton's storage
    dphi / ((1 - phi) dP) over beta phi. At the onset of sliding, sigma'_n by the base, mean and top pressure."""
    import numpy as np
    from analysis import pressure_lag
    from physics.pore_fluid_ref import calibrated_k_c
    s0, r, beta, eta, k = 1e7, 2e7, 1e-9, 1e-3, 1e-11
    attrs = dict(config=full_config({"load.sigma0": s0, "fluid.beta": beta, "fluid.eta": eta, "fluid.k_mean": k}), phi0=0.18,
                 k_c=calibrated_k_c(k, 0.18), phi0_grid=0.18)      # the run's own k_c (engines/pore_fluid.py)
    t = np.linspace(0.0, 0.2, 2001)
    s = dict(t=t, P_base=r * t, P_top=r * t - 1e5)
    tp = np.linspace(0.0, 0.2, 201)
    rows = np.full((tp.size, 24), 0.18)
    prof = dict(t=tp, phi_grid=rows[:, :, None], grid_dy=np.full(tp.size, 0.02))
    measured, table1, rows_lag, skel_lag, ratio = pressure_lag.lags(attrs, s, prof, 0.16)
    assert abs(measured - 0.01) < 1e-9 and abs(table1 - r * 0.46 ** 2 * beta * 0.18 * eta / (2 * k) / s0) < 1e-12
    assert abs(rows_lag / table1 - 1) < 1e-9 and abs(skel_lag / rows_lag - 1) < 1e-9 and ratio == 0
    dilating = dict(prof, phi_grid=(0.18 + 2e-3 * tp[:, None] / 0.2 + 0 * rows)[:, :, None])   # dphi = 1e-2/s
    ratio = pressure_lag.lags(attrs, s, dilating, 0.16)[4]
    phi_mid = 0.18 + 2e-3 * 0.06 / 0.2
    assert abs(ratio - 1e-2 / ((1 - phi_mid) * r) / (beta * phi_mid)) / ratio < 2e-3
    s.update(sigma_n=np.full_like(t, s0), P_mean=r * t - 5e4)
    assert np.allclose(pressure_lag.at_sliding(attrs, s, 0.7), (0.7, 0.705, 0.71), atol=2e-3)
    # a cycle: the top carries 0.4 of the base's swing, 1.1 rad behind; the storage that a column would need
    from physics.fluid import column_response, diffusivity
    T = 0.01
    tc = np.arange(0.0, 0.1, T / 50)
    cyc = dict(t=tc, P_base=3e6 + 7e5 * np.sin(2 * np.pi * tc / T), P_top=3e6 + 2.8e5 * np.sin(2 * np.pi * tc / T - 1.1))
    ratio, n = pressure_lag.penetration(dict(period=T, ramp_time=0.0), cyc)
    assert n == 9 and abs(abs(ratio) - 0.4) < 5e-3 and abs(np.angle(ratio) + 1.1) < 5e-3
    sparse = {key: v[::10] for key, v in cyc.items()}                        # 5 samples a period: too few
    assert pressure_lag.penetration(dict(period=T, ramp_time=0.0), sparse) is None
    cyc_attrs = dict(attrs, period=T, h0=0.46)
    want = column_response(2 * np.pi / T, 0.46, diffusivity(k, beta, eta, 0.18) / 2.0)     # storage 2 beta phi
    assert np.allclose(pressure_lag.storage_fits(want, cyc_attrs), 2.0, rtol=3e-3)
    lossy = column_response(2 * np.pi / T, 0.46, diffusivity(k, beta, eta, 0.18) / (2.0 - 0.6j))
    assert abs(pressure_lag.complex_storage(lossy, cyc_attrs) - (2.0 - 0.6j)) < 1e-6
