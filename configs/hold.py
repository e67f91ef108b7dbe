"""The config of a cyclic run's start from rest (engines/start.py makes and loads it; no YADE here).

The hold is a run of its own: the cycle's protocol with the forcing held at its mean (forcing kind
hold_sigma / hold_pressure), no cycle keys, its run file under ``<packing_dir>/starts/``; a replicate
perturbed before the hold (``start.perturb = "hold"``) has a hold of its own.
"""
import os

from configs.params import base_value
from physics import forcing

__all__ = ["hold_params", "state_dir"]

# the cycle's stop rule does not act on the hold: pinned to its base value, so that runs that differ only in
# it (a row run through without the stop rule) share their start
_STOP_CYCLES = base_value("failure.stop_cycles")
_OBSERVE_CYCLES = base_value("failure.observe_cycles")


def state_dir(hold_run_file):
    """Folder of the saved start state beside the hold's run file (<hold>.state/)."""
    return hold_run_file[:-3] + ".state"


def hold_params(p):
    """Params of the hold run that makes the start state of cyclic Params p."""
    keys = {
        "forcing.kind": forcing.hold_kind(p.forcing.kind), "forcing.frequency": 1.0,
        "forcing.amplitude_over_sigma0": 0.0, "forcing.cycles": 1.0, "forcing.duration": 0.0,
        "forcing.failure_threshold_over_sigma0": 0.0, "forcing.rate_over_sigma0": 0.0,
        "forcing.ramp_stop_over_sigma0": 0.0, "failure.stop_after_t0": 0.0,
        "failure.stop_cycles": _STOP_CYCLES, "failure.observe_cycles": _OBSERVE_CYCLES, "output.name": "", "output.overwrite": False, "output.profile_every": 0,
        "output.dir": os.path.join(p.output.packing_dir, "starts"),
    }
    if p.start.perturb != "hold":           # one start shared by every replicate
        keys.update({"start.replicate": 0, "start.perturbation_over_vstar": 0.0})
    return p.replace(**keys)
