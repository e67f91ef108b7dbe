"""A run's summary in words (analysis/summary.py outcome_lines): the verdict, and whether the run could decide it."""
from tests.study_helpers import full_config
from analysis.summary import outcome_lines


def _cyclic(**m):
    attrs = dict(run_name="r", config=full_config({"forcing.kind": "cyclic_pressure", "failure.velocity_over_vstar": 1e-4,
                                       "failure.sustain_t0": 3000.0}))
    base = dict(mode="III", t_fail=1e-3, t_fail_t0=2.0, t_fail_cycles=0.006, vmax_rate=1.6e-2, first_cycle_vmax=1.3e-2,
                phi0=0.187, phi_f=0.198, cycles=10.0, sim_t0=900.0, slide_at_stop=False)
    return attrs, dict(base, **m)


def test_a_run_shorter_than_the_sustain_time_says_it_cannot_decide_continuous_sliding():
    lines = outcome_lines(*_cyclic())
    assert lines[0] == "r: failed by the criterion (windowed net slip rate > 0.0001 V*); onset 2 t0 = 0.006 cycles; mode III"
    assert "too short to decide: 900 t0 run, shorter than failure.sustain_t0 = 3000 t0" in lines[-1]
    assert not any("too short" in x for x in outcome_lines(*_cyclic(sim_t0=5000.0)))


def test_a_run_that_does_not_fail_says_so_and_a_stopped_slide_is_provisional():
    assert "did not fail" in outcome_lines(*_cyclic(t_fail=None, mode="non-failure", sim_t0=5000.0))[0]
    assert "provisional" in outcome_lines(*_cyclic(mode="I", slide_at_stop=True, sim_t0=5000.0))[-1]
