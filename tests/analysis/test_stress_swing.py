"""The swing of sigma'_yy inside the layer and the damped column (analysis/stress_swing.py)."""
from tests.study_helpers import full_config
import pytest

from tests.conftest import tiny_params


def test_stress_swing_profile_is_over_the_imposed_amplitude_before_failure_or_the_end(monkeypatch):
    """Slabs swinging 2x, 1x the imposed 0.07 sigma0 in the 3 periods before the onset read 2 and 1; with
    no onset (t_fail NaN, as records store it) the window is the last 3 periods."""
    import numpy as np
    from analysis import stress_swing as fig_stress_swing
    T, sigma0 = 1.0, 1e7
    t = np.linspace(0.0, 10.0, 1001)
    late = np.where(t > 7.0, 3.0, 1.0)                                      # the swing triples after t = 7
    sig = sigma0 * (0.8 + 0.07 * np.outer(np.sin(2 * np.pi * t) * late, [2.0, 1.0]))
    prof = dict(t=t, sigma_yy=sig, y_centre=np.tile([0.1, 0.3], (t.size, 1)))
    attrs = dict(config=full_config({"forcing.amplitude_over_sigma0": 0.07, "load.sigma0": sigma0}), period=T, t_fail=6.0)
    y, r, n = fig_stress_swing.swing_profile(attrs, prof)
    assert np.allclose(y, [0.0, 1.0]) and np.allclose(r, [2.0, 1.0], rtol=1e-3) and n == 301
    attrs["t_fail"] = float("nan")
    assert np.allclose(fig_stress_swing.swing_profile(attrs, prof)[1], [6.0, 3.0], rtol=1e-3)


def test_damped_column_reads_its_q_from_the_profile_and_the_dashpot_q_from_the_contact_law(monkeypatch):
    """A profile of a column with Q = 1.6 at 1 kHz gives Q = 1.6; the dashpot's Q is 1/(omega sqrt(2) zeta t0)
    (cn = 2 zeta sqrt(kn m/2), kn = E d, t0 = sqrt(m/kn): physics/contact.py) for the config's grains."""
    import numpy as np
    from analysis.momentum import column_profile
    from analysis import stress_swing as fig_stress_swing
    p = tiny_params()
    period, h, y_bottom = 1e-3, 0.47, 0.02
    y = y_bottom + np.linspace(0.01, 0.46, 23)
    z = column_profile(y - y_bottom, h, 2 * np.pi / period, 1800.0, 1.6)
    attrs = dict(config=p.flat, preset=p.preset, period=period, h0=h, y_bottom=y_bottom)
    c, q, rms, q_dash = fig_stress_swing.damped_column(attrs, dict(y_centre=[y]), np.abs(z), -np.angle(z))
    assert c == pytest.approx(1800.0, rel=1e-3) and q == pytest.approx(1.6, rel=1e-2)
    assert q_dash == pytest.approx(period / (2 * np.pi * np.sqrt(2.0) * p.damping_ratio * p.t0), rel=1e-9)


def test_the_steady_window_reads_a_resonant_column_the_first_cycles_do_not(monkeypatch):
    """A column with Q = 10 at 1 kHz whose resonance builds up from the imposed swing over the first cycle
    (envelope 1 - exp(-t / 0.5 T)): over steady_window (from STEADY_SKIP_CYCLES periods on) the fit gives
    Q = 10; over the first 1.3 cycles (the pre-failure window of a run failing in its second cycle) it reads
    the build-up as a much lower Q."""
    import numpy as np
    from analysis.momentum import column_profile, stress_wave
    from analysis import stress_swing as fig_stress_swing
    p = tiny_params()
    period, h, y_bottom, ramp = 1e-3, 0.47, 0.0, 0.0
    w, s = 2 * np.pi / period, np.linspace(0.01, 0.46, 23)
    z = column_profile(s, h, w, 1700.0, 10.0)
    t = np.linspace(0.0, 12 * period, 12 * 40 + 1)
    build = 1.0 - np.exp(-t / (0.5 * period))
    zt = z[-1] + np.outer(build, z - z[-1])                     # the top swings from the start, the rest builds up
    sig = 8e6 + 7e5 * np.real(zt * np.exp(1j * w * t)[:, None])
    prof = dict(t=t, sigma_yy=sig, y_centre=np.tile(s, (t.size, 1)))
    attrs = dict(config=p.flat, preset=p.preset, period=period, h0=h, y_bottom=y_bottom, ramp_time=ramp)
    win = fig_stress_swing.steady_window(attrs, prof)
    assert win == pytest.approx((fig_stress_swing.STEADY_SKIP_CYCLES * period, 12 * period))
    amp, ph, _ = stress_wave(t, sig, s, period, *win)
    assert fig_stress_swing.damped_column(attrs, prof | dict(y_centre=[s]), amp, ph)[1] == pytest.approx(10.0, rel=0.05)
    amp, ph, _ = stress_wave(t, sig, s, period, 0.0, 1.3 * period)
    assert fig_stress_swing.damped_column(attrs, prof | dict(y_centre=[s]), amp, ph)[1] < 6.0
    assert fig_stress_swing.steady_window(attrs, dict(t=t[t < 1.5 * period])) is None
