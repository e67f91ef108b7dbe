"""The start from rest: made once per protocol, mean load and packing, shared by every frequency; the
cycle begins from rest at the mean load with no jump; replicates are distinct draws; the stop rule."""
import glob
import os

import numpy as np
import pytest

from store.runfile import read_run
from tests.conftest import run_tiny, tiny_params


def test_frequencies_share_one_start_state_held_at_rest(work_dir, tiny_packing):
    over = dict(forcing__cycles=1.0, forcing__mean_over_sigma0=0.86, output__packing_dir=os.path.join(work_dir, "startpk"))
    p = tiny_params(["dry_cyclic.toml"], **over)
    _, a = run_tiny(work_dir, ["dry_cyclic.toml"], "share_f10", forcing__frequency=10.0, **over)
    _, b = run_tiny(work_dir, ["dry_cyclic.toml"], "share_f100", forcing__frequency=100.0, **over)
    holds = glob.glob(os.path.join(work_dir, "startpk", "starts", "hold_sigma_*.h5"))
    assert len(holds) == 1                                       # made once, reused by the second frequency
    ha, hs, _ = read_run(holds[0])
    assert ha["status"] == "complete" and ha["at_rest_t0"] >= p.start.window_t0
    for path in (a, b):
        attrs, s, _ = read_run(path)
        assert attrs["start_state"].endswith(os.path.basename(holds[0])) and attrs["ramp_time"] == 0
        assert s["sigma_n"][0] == pytest.approx(0.86 * p.load.sigma0, rel=1e-3)     # the held load: no jump
        assert s["x_top"][0] == pytest.approx(hs["x_top"][-1], abs=1e-4 * p.d)    # where the hold left it
        assert abs(s["vx_top"][0]) < 1e-5 * p.vstar


@pytest.mark.parametrize("where", ["cycle", "hold"])
def test_replicates_are_distinct_draws_of_the_same_state(work_dir, tiny_packing, where):
    over = dict(forcing__cycles=1.0, forcing__frequency=10.0, forcing__mean_over_sigma0=0.86,
                start__perturb=where, output__packing_dir=os.path.join(work_dir, "startpk_" + where))
    _, r0 = run_tiny(work_dir, ["dry_cyclic.toml"], "rep0" + where, **over)
    _, r1 = run_tiny(work_dir, ["dry_cyclic.toml"], "rep1" + where, start__replicate=1, **over)
    _, r1b = run_tiny(work_dir, ["dry_cyclic.toml"], "rep1b" + where, start__replicate=1, **over)
    (a0, s0, _), (a1, s1, _), (_, s1b, _) = (read_run(x) for x in (r0, r1, r1b))
    assert np.array_equal(s1["x_top"], s1b["x_top"])             # a replicate is reproducible
    assert not np.array_equal(s0["x_top"], s1["x_top"])          # and differs from the unperturbed run
    holds = glob.glob(os.path.join(work_dir, "startpk_" + where, "starts", "hold_sigma_*.h5"))
    if where == "cycle":                                         # one shared start, perturbed afterwards
        assert len(holds) == 1 and a1["start_state"] == a0["start_state"]
        assert s1["phi"][0] == pytest.approx(s0["phi"][0], abs=1e-9)
    else:                                                        # its own start, perturbed before the ramp
        assert len(holds) == 2 and a1["start_state"] != a0["start_state"] and "_r1_" in a1["start_state"]
        assert s1["phi"][0] == pytest.approx(s0["phi"][0], abs=2e-3)   # the same state, macroscopically


def test_a_failing_cyclic_run_stops_once_its_mode_is_decided(work_dir, tiny_packing):
    p, path = run_tiny(work_dir, ["dry_cyclic.toml"], "stops", forcing__frequency=100.0, forcing__cycles=60.0,
                       forcing__mean_over_sigma0=0.62, forcing__amplitude_over_sigma0=0.07)
    attrs, s, _ = read_run(path)
    assert np.isfinite(attrs["t_fail"])
    cap = max(p.failure.stop_cycles * p.period, p.failure.sustain_t0 * p.t0)
    assert s["t"][-1] == pytest.approx(attrs["t_fail"] + cap, abs=2 * attrs["sample_dt"])
    assert s["t"][-1] < p.duration


def test_cycle_keys_do_not_name_the_start():
    """Frequency, duration and the cycle's stop rule do not act on the hold: runs differing only in them
    share one start (a row run through without the stop rule loads the study's start)."""
    from store.naming import run_path
    from configs.hold import hold_params
    base = tiny_params(["dry_cyclic.toml"], forcing__mean_over_sigma0=0.86)
    other = tiny_params(["dry_cyclic.toml"], forcing__mean_over_sigma0=0.86, forcing__frequency=7.0,
                        forcing__cycles=20.0, failure__stop_cycles=0.0)
    moved = tiny_params(["dry_cyclic.toml"], forcing__mean_over_sigma0=0.87)
    assert run_path(hold_params(base), ".") == run_path(hold_params(other), ".")
    assert run_path(hold_params(base), ".") != run_path(hold_params(moved), ".")
