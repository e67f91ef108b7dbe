"""The forcing vocabulary and waveforms (physics/forcing.py): pure numpy, no YADE."""
import numpy as np
import pytest

from configs.params import ConfigError
from physics import forcing
from tests.conftest import tiny_params


@pytest.mark.parametrize("proto", ["dry_cyclic", "dry_square", "dry_threshold", "dry_velocity", "wet_cyclic",
                                   "wet_threshold", "wet_velocity"])
def test_each_kinds_flags_are_what_its_loads_do(proto):
    """A kind's carrier is where its load moves: a wall carrier varies the top's sigma_n and keeps the base
    pressure 0, a base carrier varies the base pressure under sigma_n = sigma0 (Terzaghi: sigma'_n = sigma_n - P);
    a velocity kind, and only it, drives the wall; a periodic kind repeats after one period."""
    p = tiny_params([proto + ".toml"])
    kind = p.forcing.kind
    span = 2 * p.period if forcing.is_periodic(kind) else p.duration
    t = p.ramp_time + span * (0.0123 + np.linspace(0.0, 0.97, 41))      # off the square wave's switching instants
    sig, pb = forcing.top_normal_stress(p, t), forcing.base_pressure(p, t)
    assert np.allclose(forcing.effective_stress(p, t), sig - pb)
    if forcing.is_wet(kind):
        assert np.allclose(sig, p.load.sigma0) and (np.ptp(pb) > 0 or forcing.is_velocity(kind))
    else:
        assert np.allclose(pb, 0.0) and (np.ptp(sig) > 0 or forcing.is_velocity(kind))
    assert np.any(forcing.wall_velocity(p, t) != 0) == forcing.is_velocity(kind)
    if forcing.is_periodic(kind):
        assert np.allclose(forcing.effective_stress(p, t + p.period), forcing.effective_stress(p, t))


def test_an_unknown_kind_is_refused():
    with pytest.raises(ConfigError, match="forcing.kind"):
        tiny_params(forcing__kind="sawtooth_sigma")


def test_from_rest_both_protocols_enter_at_the_mean_rising_and_agree_in_effective_stress():
    dry = tiny_params(["dry_cyclic.toml"], forcing__mean_over_sigma0=0.75)
    wet = tiny_params(["wet_cyclic.toml"], forcing__mean_over_sigma0=0.25)
    assert dry.ramp_time == 0 and wet.ramp_time == 0           # the ramp belongs to the shared start
    t = np.linspace(0, 2 * dry.period, 401)
    sd, sw = forcing.effective_stress(dry, t), forcing.effective_stress(wet, t)
    s0 = dry.load.sigma0
    assert sd[0] == pytest.approx(0.75 * s0) and sw[0] == pytest.approx(0.75 * s0)     # no jump from the hold
    assert sd[1] > sd[0] and sw[1] > sw[0]                                             # safe side first
    assert np.allclose(sd, sw, atol=1e-9 * s0)                                         # Terzaghi-aligned
    assert forcing.base_pressure(wet, 0.0) == pytest.approx(0.25 * s0)
    assert np.max(forcing.base_pressure(wet, t)) == pytest.approx(0.32 * s0, rel=1e-4)


def test_ramp_start_keeps_the_first_sweeps_forcing():
    wet = tiny_params(["wet_cyclic.toml"], start__kind="ramp")
    assert wet.ramp_time == pytest.approx(wet.forcing.ramp_t0 * wet.t0)
    # the cosine enters at its peak pressure after the ramp (the hold-at-critical-load the rest start avoids)
    assert forcing.base_pressure(wet, wet.ramp_time) == pytest.approx(0.32 * wet.load.sigma0)
    assert forcing.base_pressure(wet, 0.0) == pytest.approx(0.0)


def test_square_wave_table_reproduces_the_jumps():
    p = tiny_params(forcing__kind="square_sigma", forcing__mean_over_sigma0=0.8, forcing__amplitude_over_sigma0=0.05,
                    forcing__cycles=3.0)
    t, s = forcing.force_table(p)
    probe = np.linspace(0, p.duration, 3001)
    probe = probe[np.min(np.abs(((probe / (0.5 * p.period)) % 1.0)[:, None] - np.array([0.0, 1.0])[None, :]), axis=1) > 1e-6]
    exact = forcing.top_normal_stress(p, probe)
    assert np.allclose(np.interp(probe, t, s), exact, rtol=1e-9)       # linear interpolation is exact off the jumps
    assert set(np.round(exact / p.load.sigma0, 6)) == {0.75, 0.85}


def test_hold_and_ramp_levels():
    p = tiny_params(["dry_threshold.toml"])
    t = np.array([0.0, 1e9])
    assert forcing.effective_stress(p, t)[-1] == pytest.approx(p.forcing.ramp_stop_over_sigma0 * p.load.sigma0)
    # the threshold run goes on at the stop level long enough to tell continuous sliding
    stop_time = (1 - p.forcing.ramp_stop_over_sigma0) * p.load.sigma0 / p.rate_sim
    assert p.duration == pytest.approx(stop_time + (p.failure.sustain_t0 + p.failure.window_t0) * p.t0)


def test_negative_base_pressure_is_refused():
    with pytest.raises(ConfigError, match="negative"):
        tiny_params(["wet_cyclic.toml"], forcing__mean_over_sigma0=0.05, forcing__amplitude_over_sigma0=0.07)


@pytest.mark.parametrize("toml,start", [("dry_cyclic.toml", "rest"), ("wet_cyclic.toml", "rest"),
                                        ("dry_cyclic.toml", "ramp"), ("wet_cyclic.toml", "ramp")])
def test_trough_cycles_is_where_the_imposed_effective_stress_is_lowest(toml, start):
    p = tiny_params([toml], start__kind=start)
    tau = np.linspace(0, p.period, 4001)[:-1]
    got = forcing.trough_cycles(p.forcing.kind, start)
    lowest = tau[np.argmin(forcing.effective_stress(p, p.ramp_time + tau))] / p.period
    assert got == pytest.approx(lowest, abs=1e-3)
    assert (got == pytest.approx(0.75)) == (start == "rest" or "dry" in toml)   # the ramped cosine: its trough at 0
    with pytest.raises(ValueError, match="hold_sigma"):
        forcing.trough_cycles("hold_sigma", start)


def test_a_velocity_kind_holds_its_mean_and_steps_the_wall_velocity_once():
    p = tiny_params(["dry_velocity.toml"], forcing__velocity_over_vstar=1e-3, forcing__velocity_step_t0=500.0,
                    forcing__velocity_after_over_vstar=4e-3, forcing__duration=0.01)
    assert p.velocity_driven and not p.periodic and not p.wet
    t_step = p.ramp_time + 500.0 * p.t0
    t = np.array([0.0, p.ramp_time, t_step - 1e-9, t_step + 1e-9, p.duration])
    v = forcing.wall_velocity(p, t) / p.vstar
    assert np.allclose(v, [1e-3, 1e-3, 1e-3, 4e-3, 4e-3])
    assert forcing.effective_stress(p, p.ramp_time + 1e-9) == pytest.approx(0.75 * p.load.sigma0)
    wet = tiny_params(["wet_velocity.toml"], forcing__duration=0.01)
    assert wet.wet and forcing.base_pressure(wet, wet.ramp_time) == pytest.approx(0.25 * wet.load.sigma0)
    assert np.all(forcing.wall_velocity(tiny_params(["dry_cyclic.toml"]), t) == 0)    # stress-driven kinds


@pytest.mark.parametrize("keys, match", [
    (dict(forcing__velocity_over_vstar=0.0), "forcing.velocity_over_vstar"),
    (dict(forcing__duration=0.0), "forcing.duration"),
    (dict(forcing__velocity_step_t0=1e9), "forcing.velocity_step_t0"),
])
def test_a_velocity_run_without_a_velocity_or_an_end_is_refused(keys, match):
    with pytest.raises(ConfigError, match=match):
        tiny_params(["dry_velocity.toml"], **keys)
