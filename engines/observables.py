"""What the preparation and the recorder measure on a built layer (SI units; no state of their own).

``top_reaction``: the contact force the gouge exerts on the top wall; ``layer_state``: thickness and 2D
porosity between the wall centre lines (physics.geometry.layer_porosity); ``gouge_unbalanced``: YADE's
unbalanced-force measure restricted to the gouge grains.
"""
import numpy as np

from physics import geometry
from engines.yade_env import O

__all__ = ["top_reaction", "layer_state", "gouge_unbalanced"]


def top_reaction(layer):
    """Contact force the gouge exerts on the top wall [N], (x, y): sum over its grains."""
    fx = fy = 0.0
    for i in layer.top_members:
        f = O.forces.f(i, sync=True)
        fx += f[0]
        fy += f[1]
    return fx, fy


def layer_state(layer):
    """(h [m], 2D porosity) of the layer between the wall centre lines."""
    h = O.bodies[layer.top_clump].state.pos[1] - layer.y_bottom
    return h, geometry.layer_porosity(h, layer.length, layer.gouge_area, layer.wall_area_half)


def gouge_unbalanced(layer):
    """Mean resultant force on gouge grains / mean contact normal force (YADE's measure restricted to the
    gouge: utils.unbalancedForce also counts the walls, whose blocked DOFs carry a reaction)."""
    net = np.mean([O.forces.f(i, sync=True).norm() for i in layer.gouge])
    fn = [i.phys.normalForce.norm() for i in O.interactions if i.isReal]
    return net / np.mean(fn) if fn else float("inf")
