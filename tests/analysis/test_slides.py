"""Each slide of a failing cyclic run (analysis/slides.py)."""
from tests.study_helpers import full_config


def test_slides_table_reads_the_load_at_slide_and_arrest(monkeypatch):
    """A wall that slides while sigma'_n = 0.75 + 0.07 sin(2 pi t/T) is below 0.72 (phases 0.571-0.929): the
    table's slide starts and arrests at those loads (within one 1e-3 T window), and lasts 0.359 T."""
    import numpy as np
    from analysis import slides as slides_table
    T, t0, vstar, sigma0 = 1.0, 1e-5, 1.0, 1e7
    t = np.arange(0.0, 1.0, 1e-4)
    sig = 0.75 + 0.07 * np.sin(2 * np.pi * t / T)
    x = np.cumsum(np.where(sig < 0.72, 1e-2, 0.0)) * 1e-4                     # slides at 1e-2 V* below 0.72
    attrs = dict(config=full_config({"load.sigma0": sigma0, "failure.velocity_over_vstar": 1e-4, "failure.window_t0": 100.0,
                         "forcing.kind": "cyclic_sigma"}), vstar=vstar, period=T, ramp_time=0.0, t0=t0)
    rows = slides_table.slide_rows(attrs, dict(t=t, x_top=x, sigma_eff_target=sig * sigma0))
    assert len(rows) == 1
    start, s0, s1, dur, vmax = rows[0]
    assert abs(s0 - 0.72) < 2e-3 and abs(s1 - 0.72) < 5e-3 and abs(dur - 0.359) < 3e-3 and abs(vmax - 1e-2) < 1e-3
