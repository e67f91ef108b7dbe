"""Prepare (or find cached) the dense, over-consolidated, pre-sheared packing of a preset and print phi0.

Usage: yade -n -x yade_scripts/prepare.py preset=small [layer.seed=2] [prep.ocr=2]
The packing (engines/packing.py) is saved once in packings/ with a JSON of metadata and reused by every
protocol run with the same grains, layer, load and prep keys. Cost: ~15 s at small, minutes at paper.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import ROOT  # noqa: E402

from configs.cli import resolve            # noqa: E402
from configs.params import ConfigError     # noqa: E402

try:
    p, _ = resolve(sys.argv[1:], ROOT)
except ConfigError as e:
    sys.exit("config error: %s" % e)
from engines import packing                # noqa: E402
layer, meta, path = packing.ensure_packing(p, ROOT)
shown = {k: meta[k] for k in ("phi0", "h0", "n_gouge", "n_contacts", "unbalanced", "reaction_sigma_over_sigma0",
                              "reaction_tau_over_sigma0")}
shown["wall_seconds_of_its_making" if meta["cached"] else "wall_seconds"] = meta["wall_seconds"]
print(json.dumps(shown, indent=1))
print("packing: %s (%s)" % (os.path.relpath(path, ROOT), "found in the cache, made earlier" if meta["cached"] else "made now"))
sys.exit(0)
