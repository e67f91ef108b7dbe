"""Assemble a YADE scene: periodic 2D-locked gouge between two rough clumped walls, and its engines.

Bodies (:func:`create_bodies`): gouge grains are YADE spheres with ``blockedDOFs='zXY'`` (they move in
the x-y plane and spin about z only) with sphere mass and inertia; the bottom wall is one clump with all
DOFs blocked; the top wall is one clump with ``blockedDOFs='zXYZ'`` (free in x and y, no rotation),
mass = sum of its grains. The cell is periodic in x (length L), and in y and z by YADE's construction:
its y size leaves an empty gap so the walls never meet across it, its z size exceeds 2 d_max.

Contacts: ``grains.contact_law`` from :data:`CONTACT_LAWS`; the one law so far is the linear
spring-dashpot with Coulomb friction, ``ViscElMat`` + ``Ip2_ViscElMat_ViscElMat_ViscElPhys`` +
``Law2_ScGeom_ViscElPhys_Basic`` (docs/contact_law.md). Adding a law: its scales in physics/contact.py,
an entry here, its name in configs/params.py CONTACT_LAWS, a test.

Engines (:func:`install_engines`): only what the scene needs. The normal load is a C++
``InterpolatingDirectedForceEngine`` reading a precomputed sigma_n(t) table (no Python on the hot path);
the shear load is a ``ForceEngine`` and exists only when tau > 0. Extra engines (pore fluid, recorder)
are PyRunners passed in by the caller.

Out-of-plane thickness: a force is a stress times L*D with D = sum(pi r^2)/L over the top-wall grains,
i.e. F = sigma * wall_area where wall_area = sum(pi r^2) of the top wall (the authors' convention).
"""
import math

import numpy as np

from engines.yade_env import Matrix3, O, utils, wrapper as w
from physics import forcing

__all__ = ["BuiltLayer", "contact_material", "create_bodies", "install_engines", "set_friction",
           "MASK_GOUGE", "MASK_BOTTOM", "MASK_TOP"]

# collision masks: walls interact with gouge only (clump members never interact with each other)
MASK_BOTTOM, MASK_TOP, MASK_GOUGE = 0b001, 0b010, 0b011


class BuiltLayer:
    """The layer as built in YADE: body ids of the walls (clumps and members) and the gouge, and the
    geometric constants the engines and measurements need (cell length, wall area, ... SI units)."""

    FIELDS = ("bottom_clump", "top_clump", "bottom_members", "top_members", "gouge", "length",
              "y_bottom", "wall_area", "gouge_area", "wall_area_half", "cell_height")

    def __init__(self, **kw):
        for k in self.FIELDS:
            setattr(self, k, kw[k])

    def to_dict(self):
        out = {}
        for k in self.FIELDS:
            v = getattr(self, k)
            out[k] = [int(i) for i in v] if isinstance(v, (list, tuple, np.ndarray)) else v
        return out

    @classmethod
    def from_dict(cls, d):
        return cls(**{k: d[k] for k in cls.FIELDS})


def _viscoelastic_material(p, mu):
    """ViscElMat whose pair values (YADE combines a1*a2/(a1+a2)) are kn = E d, ks, cn of the config."""
    g = p.grains
    return w.ViscElMat(kn=2 * p.kn, ks=2 * g.ks_over_kn * p.kn, cn=2 * p.cn, cs=0.0,
                       frictionAngle=math.atan(mu), density=g.rho_s, label="grains")


class ContactLaw:
    """A contact law: its material (from Params and the friction coefficient) and its YADE functors."""

    def __init__(self, material, ip2, law2):
        self.material, self.ip2, self.law2 = material, ip2, law2


# grains.contact_law -> law (configs/params.py CONTACT_LAWS names them; physics/contact.py their scales)
CONTACT_LAWS = {
    "linear_viscoelastic": ContactLaw(_viscoelastic_material, lambda: [w.Ip2_ViscElMat_ViscElMat_ViscElPhys()],
                                      lambda: [w.Law2_ScGeom_ViscElPhys_Basic()]),
}


def contact_material(p, friction=True):
    """The material of the config's contact law, with friction mu_g (or none)."""
    return CONTACT_LAWS[p.grains.contact_law].material(p, p.grains.mu_g if friction else 0.0)


def set_friction(mu):
    """Set the friction coefficient of the material and of every existing contact."""
    for m in O.materials:
        m.frictionAngle = math.atan(mu)
    for i in O.interactions:
        if i.isReal:
            i.phys.tangensOfFrictionAngle = mu


def _spheres(mat, dia, x, y, z, mask):
    return [utils.sphere((float(xi), float(yi), z), float(0.5 * di), material=mat, mask=mask)
            for di, xi, yi in zip(dia, x, y)]


def create_bodies(p, lay, friction=False):
    """Reset YADE and create the periodic cell and bodies of layout ``lay`` (physics.geometry.layout)."""
    O.reset()
    O.periodic = True
    d_big = max(p.d_max, float(np.max(lay.bottom[0])), float(np.max(lay.top[0])))
    lz = 3.0 * d_big                        # > 2 x the largest diameter, or the collider aborts (DESIGN.md)
    O.cell.hSize = Matrix3(lay.length, 0, 0, 0, lay.cell_height, 0, 0, 0, lz)
    mat = O.materials.append(contact_material(p, friction))
    mat = O.materials[mat]
    z = 0.5 * lz
    bottom_id, bottom_members = O.bodies.appendClumped(_spheres(mat, *lay.bottom, z, MASK_BOTTOM))
    top_id, top_members = O.bodies.appendClumped(_spheres(mat, *lay.top, z, MASK_TOP))
    gouge = O.bodies.append(_spheres(mat, *lay.gouge, z, MASK_GOUGE))
    O.bodies[bottom_id].state.blockedDOFs = "xyzXYZ"
    O.bodies[bottom_id].dynamic = False      # fixed: excluded from the unbalanced-force measure
    O.bodies[top_id].state.blockedDOFs = "zXYZ"
    if p.layer.top_wall_mass == "mean_per_grain":     # GranFrix: one mean-grain mass per wall grain
        O.bodies[top_id].state.mass = len(top_members) * p.mass_mean
    for i in gouge:
        O.bodies[i].state.blockedDOFs = "zXY"
    O.dt = p.dt
    wall_area = float(np.sum(np.pi * lay.top[0] ** 2 / 4))
    return BuiltLayer(bottom_clump=bottom_id, top_clump=top_id, bottom_members=list(bottom_members),
                    top_members=list(top_members), gouge=list(gouge), length=lay.length,
                    y_bottom=float(lay.bottom[2][0]), wall_area=wall_area, gouge_area=lay.gouge_area,
                    wall_area_half=lay.wall_area_half, cell_height=lay.cell_height)


def base_engines(p):
    """Stock engines every scene has, in YADE's order (reset, collide, the config's contact law)."""
    law = CONTACT_LAWS[p.grains.contact_law]
    return [
        w.ForceResetter(),
        w.InsertionSortCollider([w.Bo1_Sphere_Aabb()], label="collider"),
        w.InteractionLoop([w.Ig2_Sphere_Sphere_ScGeom()], law.ip2(), law.law2(), label="contacts"),
    ]


def wall_load_engines(p, layer, t_start):
    """Engines loading the top wall: sigma_n(t) table (dry) or constant sigma0 (wet), and tau if > 0."""
    eng = []
    tau = p.load.tau_over_sigma0 * p.load.sigma0
    if p.wet or p.forcing.kind == "none":
        eng.append(w.ForceEngine(ids=[layer.top_clump], force=(0, -p.load.sigma0 * layer.wall_area, 0),
                                 label="normal_load"))
    else:
        t, s = forcing.force_table(p)
        eng.append(w.InterpolatingDirectedForceEngine(
            ids=[layer.top_clump], direction=(0, -1, 0), times=list(t_start + t),
            magnitudes=list(s * layer.wall_area), wrap=False, label="normal_load"))
    if tau > 0 and not forcing.is_velocity(p.forcing.kind):     # a driven wall's x is imposed, not loaded
        eng.append(w.ForceEngine(ids=[layer.top_clump], force=(tau * layer.wall_area, 0, 0), label="shear_load"))
    return eng


def drive_steps(p):
    """DEM steps between updates of a driven wall's velocity: at most DRIVE_T0 t0 apart."""
    return max(1, int(DRIVE_T0 * p.t0 / p.dt))


# t0 between updates of a velocity-driven top wall's x velocity: the velocity step is placed to within this,
# against the momentum-diffusion times it is used to measure (>= 1e3 t0 at h >= 16 d, docs/clocks.md)
DRIVE_T0 = 10.0


def drive_wall(p, layer, t):
    """Set the top wall's x velocity to the imposed one at run time t [s] (velocity kinds): its x degree of
    freedom is blocked, so Newton keeps that velocity, while y stays free under sigma_n."""
    st = O.bodies[layer.top_clump].state
    st.blockedDOFs = "xzXYZ"
    v = st.vel
    st.vel = type(v)(float(forcing.wall_velocity(p, t)), v[1], 0.0)


def install_engines(p, layer, extra=(), t_start=None, damping=0.0, loads=None, first=()):
    """Replace O.engines with: ``first`` engines, stock engines, wall loads, Newton, ``extra`` engines.

    loads: the wall-load engines; None = those of the protocol (:func:`wall_load_engines`).
    first: engines that must run at a step boundary (before ForceResetter), e.g. the checkpoint."""
    t_start = O.time if t_start is None else t_start
    eng = list(first) + base_engines(p)
    eng += wall_load_engines(p, layer, t_start) if loads is None else list(loads)
    eng.append(w.NewtonIntegrator(damping=damping, label="newton"))
    eng += list(extra)
    O.engines = eng
    O.dt = p.dt
    return eng


def linear_shear_start(p, layer):
    """Give every gouge grain the uniform shear of the imposed wall velocity V (velocity kinds,
    ``forcing.velocity_start = "linear"``): vx = V (y - y_bottom)/h and spin -V/(2h) about z, so that the run
    starts on the steady profile instead of the start-up diffusion from the moving wall (docs/clocks.md)."""
    h = O.bodies[layer.top_clump].state.pos[1] - layer.y_bottom
    v_wall = float(forcing.wall_velocity(p, 0.0))
    for i in layer.gouge:
        st = O.bodies[i].state
        st.vel = type(st.vel)(v_wall * (st.pos[1] - layer.y_bottom) / h, st.vel[1], 0.0)
        st.angVel = type(st.angVel)(0.0, 0.0, -0.5 * v_wall / h)
