"""The slip ladder of a ramp and its prediction for a cycle (analysis/slip_ladder.py), on a synthetic ramp
with one arrested slip and a slide that goes on."""
from tests.study_helpers import full_config
import numpy as np
import pytest

from analysis import slip_ladder, thresholds

S0, RATE = 1e7, 0.004          # sigma0 [Pa]; sigma'_n falls by RATE sigma0 a second


def ramp(wet=False):
    """(attrs, series): sigma'_n = sigma0 (1 - RATE t), 0 <= t < 100 s; a slip of 0.5 d over 40-45 s, and
    sliding at 0.2 d/s from 75 s on (V* = 1 m/s, d = 1 m, criterion 1e-4 V* over 1 s)."""
    t = np.arange(0.0, 100.0, 0.1)
    x = 1e-7 * t + np.clip(t - 40.0, 0.0, 5.0) * 0.1 + np.clip(t - 75.0, 0.0, None) * 0.2
    config = full_config({"load.sigma0": S0, "failure.window_t0": 1.0, "failure.velocity_over_vstar": 1e-4, "grains.d": 1.0})
    s = dict(t=t, x_top=x, sigma_eff_target=S0 * (1.0 - RATE * t), sigma_n=np.full_like(t, S0))
    if wet:     # the layer's mean pressure lags the base's by 0.02 sigma0
        s["P_mean"] = S0 * (RATE * t - 0.02)
    return dict(config=config, t0=1.0, vstar=1.0, ramp_time=0.0), s


def test_ladder_finds_each_slip_where_the_criterion_holds():
    rungs = slip_ladder.ladder(*ramp())
    assert len(rungs) == 2
    first, last = rungs
    # the trailing 1 s window crosses 1e-4 V* a sample after the slip starts: sigma' within RATE x 1 s
    assert 1 - RATE * 41 <= first["sigma_start"] <= 1 - RATE * 40
    assert first["arrested"] and abs(first["slip"] - 0.5) < 0.05 and abs(first["max_rate"] - 0.1) < 1e-3
    assert 1 - RATE * 76 <= last["sigma_start"] <= 1 - RATE * 75 and not last["arrested"]
    assert abs(last["sigma_end"] - (1 - RATE * 99.9)) < 1e-9


@pytest.mark.parametrize("dt, phase", [(0.005, 0.0), (0.37, 0.0), (0.37, 0.2), (0.37, 0.31)])
def test_a_burst_shorter_than_a_sample_counts_whole(dt, phase):
    """A slip of 0.3 d in 0.05 W (W = 1 s) reads 0.3 d at 0.005 W and at 0.37 W sampling (a record's),
    whatever the samples' phase; the criterion's first W of slip (v_th W = 1e-4 d here) is not lost."""
    t = np.arange(phase, 60.0, dt)
    x = 1e-7 * t + np.clip((t - 30.0) / 0.05, 0.0, 1.0) * 0.3
    attrs = ramp()[0]
    s = dict(t=t, x_top=x, sigma_eff_target=S0 * (1.0 - RATE * t), sigma_n=np.full_like(t, S0))
    (rung,) = slip_ladder.ladder(attrs, s)
    assert rung["arrested"] and abs(rung["slip"] - 0.3) < 0.01


def test_layer_measure_shifts_the_rungs_by_the_pressure_lag():
    base = slip_ladder.ladder(*ramp(wet=True), measure="base")
    layer = slip_ladder.ladder(*ramp(wet=True), measure="layer")
    assert [r["sigma_start"] + 0.02 for r in base] == pytest.approx([r["sigma_start"] for r in layer])
    assert slip_ladder.ladder(*ramp(), measure="layer") == slip_ladder.ladder(*ramp())   # dry: one measure
    with pytest.raises(ValueError, match="measure: 'wall'"):
        slip_ladder.effective_stress(*ramp(), measure="wall")


def test_only_rungs_between_trough_and_mean_are_reached_by_the_cycle():
    rungs = slip_ladder.ladder(*ramp())          # rungs at ~0.839 and ~0.699
    assert [r["arrested"] for r in slip_ladder.rungs_in_window(rungs, 0.72, 0.90)] == [True]
    assert [r["arrested"] for r in slip_ladder.rungs_in_window(rungs, 0.60, 0.80)] == [False]
    assert slip_ladder.rungs_in_window(rungs, 0.72, 0.80) == []          # the start used up the first
    assert slip_ladder.rungs_in_window(rungs, 0.72, rungs[0]["sigma_start"]) == []   # mean at a rung: the start's


def test_cycle_window_by_carrier():
    from configs import params_of
    dry = params_of(dict(config=full_config({"forcing.kind": "cyclic_sigma", "forcing.mean_over_sigma0": 0.80,
                                             "forcing.amplitude_over_sigma0": 0.07})))
    wet = dry.replace(**{"forcing.kind": "cyclic_pressure", "forcing.mean_over_sigma0": 0.24, "load.sigma0": S0})
    assert slip_ladder.cycle_window(dry) == pytest.approx((0.73, 0.80))
    assert slip_ladder.cycle_window(wet) == pytest.approx((0.69, 0.76))   # P = 0.24 +- 0.07: sigma' = 1 - P
    t = np.linspace(0.0, 2.0, 201)
    s = dict(t=t, sigma_n=np.full_like(t, S0), P_mean=S0 * (0.24 + 0.05 * np.sin(np.pi * t)))
    assert slip_ladder.window(dict(config=wet.flat), s, "layer") == pytest.approx((0.71, 0.76))
    assert slip_ladder.window(dict(config=wet.flat), s, "base") == pytest.approx((0.69, 0.76))


def test_arrested_slips_counts_the_slides_that_stop():
    a, s = ramp()
    args = (s["t"], s["x_top"], a["vstar"], 1e-4, 1.0, 0.0)
    assert thresholds.arrested_slips(*args, None) == 1         # the slide from 75 s never arrests
    assert thresholds.arrested_slips(*args, 75.0) == 1
    assert thresholds.arrested_slips(*args, 44.0) == 0         # ends after until


def test_slip_ladder_table_reads_one_run_file_in_progress(tmp_path, monkeypatch):
    """analysis/slip_ladder.py ladder_lines (yade_scripts/slip_ladder_table.py run=): a ramp's run file still running (only its flushed rows, up to
    sigma' 0.76: the arrested slip and no slide yet) prints its status, its reach and that one rung."""
    from store.runfile import RunFile, read_run
    attrs, s = ramp()
    rf = RunFile(str(tmp_path / "ramp.h5"), attrs, flush_rows=10)
    for i in range(600):                                 # t < 60 s: sigma' down to 0.76, the slide at 75 s not reached
        rf.append("series", {k: v[i] for k, v in s.items()})
    rf.flush()
    head, base, layer = slip_ladder.ladder_lines(rf.path, *read_run(rf.path)[:2])
    assert head.endswith(": running, t = 59.9 s, sigma'_n/sigma0 = 0.760")
    first = slip_ladder.ladder(*ramp())[0]               # the whole ramp's first rung, read in memory
    assert base == "- by the base: " + slip_ladder.rung_text(first) and first["arrested"]
    assert layer.replace("layer", "base") == base                 # dry: one measure
