"""Each protocol's scene has only the engines it needs, and its run file only the fields it records."""
import pytest

from store.runfile import read_run
from tests.conftest import run_tiny

FLUID_SERIES = {"P_mean", "P_top", "P_base_applied", "drag_x", "drag_y"}
FLUID_PROFILES = {"P_grid", "phi_grid", "grid_dy"}
SHORT = dict(forcing__ramp_t0=100.0, forcing__cycles=0.25)


@pytest.mark.parametrize("proto,over,engines,fluid", [
    ("dry_cyclic.toml", SHORT, ["InterpolatingDirectedForceEngine:normal_load", "ForceEngine:shear_load"], False),
    ("dry_cyclic.toml", dict(SHORT, load__tau_over_sigma0=0.0), ["InterpolatingDirectedForceEngine:normal_load"], False),
    ("wet_cyclic.toml", SHORT, ["ForceEngine:normal_load", "ForceEngine:shear_load", "PyRunner:pore_fluid"], True),
    ("wet_cyclic.toml", dict(SHORT, load__tau_over_sigma0=0.0), ["ForceEngine:normal_load", "PyRunner:pore_fluid"], True),
    ("dry_threshold.toml", dict(forcing__rate_over_sigma0=100.0, failure__stop_after_t0=100.0),
     ["InterpolatingDirectedForceEngine:normal_load", "ForceEngine:shear_load"], False),
    ("wet_threshold.toml", dict(forcing__rate_over_sigma0=100.0, failure__stop_after_t0=100.0),
     ["ForceEngine:normal_load", "ForceEngine:shear_load", "PyRunner:pore_fluid"], True),
])
def test_engine_list_and_run_file_contents(work_dir, tiny_packing, proto, over, engines, fluid):
    name = "contents_%s_%d" % (proto.split(".")[0], len(engines))
    _, path = run_tiny(work_dir, [proto], name, **over)
    attrs, s, prof = read_run(path)
    stock = ["PyRunner:checkpoint", "ForceResetter", "InsertionSortCollider:collider",
             "InteractionLoop:contacts"]
    assert attrs["engines"] == stock + engines[:1 + ("ForceEngine:shear_load" in engines)] + [
        "NewtonIntegrator:newton"] + (["PyRunner:pore_fluid"] if fluid else []) + ["PyRunner:recorder"]
    assert (FLUID_SERIES <= set(s)) == fluid and (FLUID_SERIES & set(s) == set()) == (not fluid)
    assert (FLUID_PROFILES <= set(prof)) == fluid
    assert ("grid_nx" in attrs) == fluid
    assert "sigma_yy" in prof                       # output.stress_profiles defaults to true


def test_recording_only_what_is_asked(work_dir, tiny_packing):
    _, path = run_tiny(work_dir, ["dry_cyclic.toml"], "no_profiles", output__profile_every=0, **SHORT)
    assert read_run(path)[2] == {}
    _, path = run_tiny(work_dir, ["dry_cyclic.toml"], "no_stress", output__stress_profiles=False, **SHORT)
    prof = read_run(path)[2]
    assert "solid_fraction" in prof and "sigma_yy" not in prof
