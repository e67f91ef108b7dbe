"""Rattlers and load-free contacts of saved scenes (start states, checkpoints), no step run.

Usage: yade -n -x yade_scripts/contact_network.py <scene.yade.gz> [...]
       e.g. packings/starts/hold_*_paper_granfrix_s1_*.state/scene.yade.gz
Prints one line a scene: real contacts, load-free ones (< analysis.contacts.WEAK_FRACTION of the mean
normal force), load-bearing ones, rattlers (gouge grains with < 2 contacts), free grains (none), and the
load-bearing coordination. Gouge grains: the free-standing dynamic spheres (the walls' grains are fixed
or members of the top wall's clump). Findings: docs/results.md, "The wet layer's extra contacts carry no load".
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import parse_only_exit  # noqa: E402
from analysis.contacts import network  # noqa: E402
from engines.yade_env import O  # noqa: E402


def scene_network(path):
    """network() of the scene saved at path."""
    O.load(path)
    gouge = [b.id for b in O.bodies if b is not None and b.isStandalone and b.dynamic
             and type(b.shape).__name__ == "Sphere"]
    real = [(i.id1, i.id2, i.phys.normalForce.norm()) for i in O.interactions if i.isReal]
    id1, id2, fn = zip(*real) if real else ((), (), ())
    return network(id1, id2, fn, gouge), len(gouge)


def main(paths):
    parse_only_exit("contact_network.py")
    if not paths:
        sys.exit(__doc__)
    missing = [p for p in paths if not os.path.isfile(p)]
    if missing:
        sys.exit("contact_network.py: no such scene: %s" % ", ".join(missing))
    print("| scene | gouge grains | contacts | load-free | load-bearing | rattlers | free | z bearing |")
    print("|---|---|---|---|---|---|---|---|")
    for p in paths:
        n, g = scene_network(p)
        name = os.path.basename(os.path.dirname(p)) if os.path.basename(p) == "scene.yade.gz" else os.path.basename(p)
        print("| %s | %d | %d | %d | %d | %d | %d | %.3f |" % (name.replace(".state", ""), g, n["contacts"], n["weak"],
                                                            n["bearing"], n["rattlers"], n["free"], n["z_bearing"]))


if __name__ == "__main__":
    main([a for a in sys.argv[1:] if not a.startswith("-")])
