"""Run one protocol scene (dry Protocol 1, wet Protocol 2, thresholds, injection) from its saved packing.

Physics: a periodic 2D gouge layer between rough walls (engines/scene.py) under the loads of the
protocol file (configs/*.toml, engines/forcing.py); wet protocols add the pore-fluid engine.
Non-dimensional output uses t0 = d sqrt(pi rho_s/6E) and V* = d/t0 (paper Table 1).

Usage (from the repository root):
    yade -n -x yade_scripts/run.py configs/dry_cyclic.toml preset=small forcing.frequency=10
    yade-batch sweeps/small_dry.table yade_scripts/run.py     # columns are config keys
    yade yade_scripts/run.py configs/dry_cyclic.toml preset=small interactive=1   # inspect, then O.run()
The packing is prepared on first use and cached in packings/. One HDF5 file per run goes to runs/.
Runs checkpoint every output.checkpoint_s of wall clock; the same command after a kill resumes from the
last checkpoint; a complete run file is skipped (output.overwrite=true runs it again).
Cost: ~0.1 ms per DEM step at preset small (~250 grains), ~1.3 ms at paper (~2400 grains).
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
sys.path.insert(0, ROOT)

from configs.cli import resolve            # noqa: E402
from engines import runner                 # noqa: E402
from engines.yade_env import utils         # noqa: E402

p, flags = resolve(sys.argv[1:], ROOT)
if flags.get("interactive"):
    session = runner.build_run(p, ROOT)
    print("scene ready: O.step() / O.run(); session objects in _gouge (p, ids, recorder, fluid)")
else:
    try:
        runner.run(p, ROOT)
    except runner.RunComplete as e:          # a rerun sweep skips what is done
        print(e)
    if utils.runningInBatch():
        utils.waitIfBatch()
    else:
        sys.exit(0)
