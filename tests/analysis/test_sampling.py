"""The failure criterion against thinned samples (analysis/sampling.py)."""
from tests.study_helpers import full_config
import pytest



def test_sampling_resolution_finds_a_short_slip_only_where_the_samples_resolve_the_window(monkeypatch):
    """analysis/sampling.py: a slip of 0.2 d within 500 t0 reads 2e-4 V* over W = 1000 t0 from
    samples 10 t0 apart, the same within a few % from samples 250 t0 apart, and under half of it from
    samples 2690 t0 apart (the study's 1 Hz sampling before output.max_sample_over_window)."""
    import numpy as np
    from analysis.sampling import resolution_lines as table, thinned_max_rates
    t0, d = 1e-6, 1e-2
    t = np.arange(0, 50000) * 10 * t0                                   # 5e5 t0, a sample every 10 t0
    x = 1e-7 * d * t / t0 + 0.2 * d * np.clip((t / t0 - 200000) / 500, 0, 1)   # creep + a 0.2 d slip
    attrs = dict(t0=t0, vstar=d / t0, period=1.0, config=full_config({"failure.window_t0": 1000.0}))
    full = thinned_max_rates(t, x, 1000 * t0, 1)[0] / (d / t0)
    assert full == pytest.approx(2e-4, rel=0.01)
    assert min(thinned_max_rates(t, x, 1000 * t0, 25)) / (d / t0) > 0.93 * full
    assert max(thinned_max_rates(t, x, 1000 * t0, 269)) / (d / t0) < 0.5 * full
    rows = table(attrs, dict(t=t, x_top=x))
    assert rows[0].endswith("= 0.0002") and len(rows) == 4 + 10
