"""The contact network of a saved state: rattlers and load-free contacts (docs/results.md, "The wet layer's
extra contacts carry no load").

Pure numpy: the YADE side (yade_scripts/contact_network.py) hands over the real interactions as id pairs
with their normal-force magnitudes [N] and the ids of the gouge grains.
"""
import numpy as np

__all__ = ["network", "WEAK_FRACTION"]

WEAK_FRACTION = 1e-2   # a contact carrying less than this fraction of the mean normal force is load-free;
#                        0.1-5 % give the same conclusion (docs/results.md, "The wet layer's extra contacts")


def network(id1, id2, fn, gouge, weak_fraction=WEAK_FRACTION):
    """Counts of a contact network. id1, id2: body ids of each real contact; fn: its normal force [N];
    gouge: ids of the gouge grains (the walls' grains are not counted as rattlers).
    Returns contacts, weak (fn < weak_fraction * mean fn), bearing (the others), rattlers (gouge grains
    with fewer than 2 contacts), free (gouge grains with none), and the mean number of bearing contacts
    of a gouge grain that has at least 2 of them (z_bearing)."""
    id1, id2, fn = np.asarray(id1, int), np.asarray(id2, int), np.asarray(fn, float)
    gouge = np.asarray(gouge, int)
    weak = fn < weak_fraction * fn.mean() if fn.size else np.zeros(0, bool)
    size = int(max(id1.max(initial=0), id2.max(initial=0), gouge.max(initial=0))) + 1
    deg = np.bincount(id1, minlength=size) + np.bincount(id2, minlength=size)
    strong = np.bincount(id1[~weak], minlength=size) + np.bincount(id2[~weak], minlength=size)
    g_deg, g_strong = deg[gouge], strong[gouge]
    held = g_strong >= 2
    return dict(contacts=int(fn.size), weak=int(weak.sum()), bearing=int((~weak).sum()),
                rattlers=int((g_deg < 2).sum()), free=int((g_deg == 0).sum()),
                z_bearing=float(g_strong[held].mean()) if held.any() else float("nan"))
