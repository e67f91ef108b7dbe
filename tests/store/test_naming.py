"""Run names: a hash of the physics, and only of it (store/naming.py, store/name_history.py)."""
from store.naming import physics_hash, run_name
from tests.conftest import tiny_params


def test_run_names_change_with_the_physics_and_only_with_it():
    a = tiny_params(["dry_cyclic.toml"])
    assert run_name(a) == run_name(tiny_params(["dry_cyclic.toml"], output__dir="elsewhere", numerics__threads=2))
    assert run_name(a) != run_name(tiny_params(["dry_cyclic.toml"], grains__mu_g=0.4))      # hash, not the label
    assert run_name(a) != run_name(tiny_params(["dry_cyclic.toml"], start__replicate=1))
    assert "_r1_" in run_name(tiny_params(["dry_cyclic.toml"], start__replicate=1))
    assert run_name(a).endswith(physics_hash(a.flat))
    # a key added later, at the value that reproduces the runs before it, renames nothing; changed, it does
    w = tiny_params(["wet_cyclic.toml"])
    flat = {k: v for k, v in w.flat.items() if k != "fluid.carman_kozeny_exponent"}
    assert physics_hash(flat) == physics_hash(w.flat)
    assert run_name(w) != run_name(tiny_params(["wet_cyclic.toml"], fluid__carman_kozeny_exponent=3.0))
    # where a replicate is perturbed: no key for an unperturbed run or a ramp start; "cycle" (the replicates
    # made before the key) keeps their names; "hold" (the default) is a different draw, a different name
    r1 = tiny_params(["dry_cyclic.toml"], start__replicate=1, start__perturb="cycle")
    assert physics_hash({k: v for k, v in r1.flat.items() if k != "start.perturb"}) == physics_hash(r1.flat)
    assert run_name(r1) != run_name(tiny_params(["dry_cyclic.toml"], start__replicate=1))
    assert run_name(a) == run_name(tiny_params(["dry_cyclic.toml"], start__perturb="cycle"))
    ramp = dict(start__kind="ramp", start__replicate=1)
    assert run_name(tiny_params(["dry_cyclic.toml"], **ramp)) == \
        run_name(tiny_params(["dry_cyclic.toml"], start__perturb="cycle", **ramp))
    # a dry run's name ignores the pore-fluid keys added after the first study runs
    assert run_name(a) == run_name(tiny_params(["dry_cyclic.toml"], fluid__wall_spreading="centre"))
