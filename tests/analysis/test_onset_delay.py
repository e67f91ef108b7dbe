"""The wet-dry delay over the draws (analysis/onset_delay.py)."""
from tests.study_helpers import full_config
import pytest



def test_onset_delay_measures_the_wet_delay_and_what_the_layers_lag_leaves(monkeypatch):
    """Synthetic draws: wet onsets 0.2 T after the dry ones, the layer's pressure 0.2 T behind the base: the
    delay is 0.2 T with an interval that excludes 0, none of it left by the layer's own trough; a cluster
    that straddles +-0.5 T (the 1 kHz dry onsets) is one cluster, so its delay is ~0, not ~0.5 T."""
    from analysis.onset_delay import about, circular_mean, peak_table, table, welch
    def draw(protocol, f, phase, lag=float("nan")):
        layer = {k + ref: v for ref in ("mean", "top")
                 for k, v in (("lag_", lag), ("swing_", 0.5), ("phase_", phase - lag))}
        return dict(layer, loads="sliding", protocol=protocol, pair="i" if protocol == "wet" else "",
                    frequency=f, phase_base=phase, phase_peak=phase - 0.01, window=0.37, vmax_rate=1e-4)
    ps = ([draw("dry", 100.0, p) for p in (-0.12, -0.10, -0.08)]
          + [draw("wet", 100.0, p + 0.2, 0.2) for p in (-0.11, -0.10, -0.09)]
          + [draw("dry", 1000.0, p) for p in (0.48, -0.48, 0.49)] + [draw("wet", 1000.0, p) for p in (0.47, -0.49)])
    d, h = welch([-0.12, -0.10, -0.08], [0.09, 0.10, 0.11])
    assert d == pytest.approx(0.2) and 0 < h < 0.2
    assert abs(abs(circular_mean([0.48, -0.48, 0.49])) - 0.497) < 0.01
    assert max(about([0.48, -0.48], 0.49)) - min(about([0.48, -0.48], 0.49)) == pytest.approx(0.04)
    rows = {r.split(" | ")[2]: r.split(" | ") for r in table(ps)[2:]}
    assert rows["100"][5].startswith("+0.200 [") and rows["100"][8].startswith("+0.000 [")
    assert rows["100"][7] == "0.200, 0.50" and rows["100"][10].startswith("+0.000 [")
    lo = float(rows["100"][5].split("[")[1].split(",")[0])
    assert lo > 0
    assert abs(float(rows["1000"][5].split()[0])) < 0.05 and rows["1000"][8] == "-"
    peaks = {r.split(" | ")[2]: r.split(" | ") for r in peak_table(ps)[2:]}
    assert peaks["100"][3] == "0.37" and peaks["100"][5].startswith("+0.200 [")


def test_onset_delay_times_a_burst_by_its_peak_in_the_window_that_crossed(monkeypatch):
    """The onset comes up to a window W after the slip (trailing window): the burst's peak |V| in [t_on - W,
    t_on] is the slip's time; nan where no sample falls in the window."""
    import numpy as np
    from analysis.onset_delay import burst_peak
    attrs = dict(config=full_config({"failure.window_t0": 1000.0, "forcing.kind": "cyclic_sigma"}), t0=1e-6, period=0.01,
                 ramp_time=0.0)
    t = np.linspace(0, 0.02, 2001)
    v = 1e-6 + np.exp(-((t - 0.0071) / 2e-4) ** 2) + 2 * np.exp(-((t - 0.0150) / 2e-4) ** 2)   # the later one: bigger
    assert burst_peak(attrs, dict(t=t, vx_top=v), 0.0075) == pytest.approx(0.71, abs=0.002)
    assert np.isnan(burst_peak(attrs, dict(t=t[::1000], vx_top=v[::1000]), 0.0075))
