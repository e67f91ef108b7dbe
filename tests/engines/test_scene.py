"""The gouge scene: geometry, periodicity, grain and contact values as documented, wall loads held."""
import math

import numpy as np
import pytest

from physics.contact import tension_free_rebound

from engines import packing, scene
from physics import geometry
from engines.yade_env import Matrix3, O, utils, wrapper as w
from tests.conftest import ROOT, tiny_params


def test_layout_geometry_and_periodicity():
    p = tiny_params()
    lay = geometry.layout(p)
    for dia, x, y in (lay.bottom, lay.top):
        assert dia.sum() == pytest.approx(lay.length)          # wall rows tile the periodic length
        gaps = np.diff(np.concatenate([x, [x[0] + lay.length]])) - 0.5 * (dia + np.roll(dia, -1))
        assert np.max(np.abs(gaps)) < 1e-12                     # neighbours touch, across the boundary too
    d = lay.gouge[0]
    assert d.min() >= p.d_min and d.max() <= p.d_max
    assert lay.cell_height > 2 * lay.top[2][0]                 # walls never meet across the y period
    again = geometry.layout(p)
    assert np.array_equal(again.gouge[1], lay.gouge[1])         # seeded: reproducible


def test_grain_mass_inertia_and_locked_dofs():
    p = tiny_params()
    layer = scene.create_bodies(p, geometry.layout(p))
    b = O.bodies[layer.gouge[0]]
    r = b.shape.radius
    assert b.state.mass == pytest.approx(4 / 3 * math.pi * r ** 3 * p.grains.rho_s)
    assert b.state.inertia[2] == pytest.approx(0.4 * b.state.mass * r ** 2)
    assert b.state.blockedDOFs == "zXY"
    top = O.bodies[layer.top_clump]
    assert top.state.blockedDOFs == "zXYZ"
    if p.layer.top_wall_mass == "sum":
        assert top.state.mass == pytest.approx(sum(O.bodies[i].state.mass for i in layer.top_members))
    else:                                           # GranFrix: one mean-grain mass per wall grain
        assert top.state.mass == pytest.approx(len(layer.top_members) * p.mass_mean)
    assert O.cell.hSize[2, 2] > 2 * p.d_max


def test_contact_values_yade_produces(tiny_packing):
    p, layer, _ = tiny_packing
    packing.load_packing(*packing.packing_paths(p, ROOT))
    phys = [i.phys for i in O.interactions if i.isReal]
    assert phys
    for ph in phys[:20]:
        assert ph.kn == pytest.approx(p.kn)                      # E d (not YADE's E r)
        assert ph.ks == pytest.approx(p.grains.ks_over_kn * p.kn)
        assert ph.cn == pytest.approx(p.cn)
        assert ph.tangensOfFrictionAngle == pytest.approx(p.grains.mu_g)


def clamped_dashpot_restitution(k, c, m_red, steps=200000):
    """Rebound of m x'' = -k x - c x' with the contact ending when the force k x + c x' reaches zero
    (no tension), integrated with a fine semi-implicit Euler step: the law YADE's ViscElPhys applies."""
    dt = 2 * math.pi * math.sqrt(m_red / k) / steps
    x, v = 0.0, 1.0
    while True:
        f = -k * x - c * v
        v += f / m_red * dt
        x += v * dt
        if x < 0 or k * x + c * v < 0:
            return -v


def test_measured_restitution_of_a_binary_collision():
    """Two mean grains colliding head on: the restitution the configured kn, cn give for a linear
    spring-dashpot without tension (docs/contact_law.md: above the no-clamp value exp(-pi z/sqrt(1-z^2)))."""
    p = tiny_params(numerics__dt_over_tcrit=0.015)   # converged in dt (0.36 at the default 0.15)
    O.reset()
    O.periodic = True
    O.cell.hSize = Matrix3(20 * p.d, 0, 0, 0, 20 * p.d, 0, 0, 0, 3 * p.d_max)
    mat = O.materials.append(scene.contact_material(p))
    a = O.bodies.append(utils.sphere((5 * p.d, 5 * p.d, p.d), p.d / 2, material=mat))
    b = O.bodies.append(utils.sphere((6.01 * p.d, 5 * p.d, p.d), p.d / 2, material=mat))
    v0 = 1e-3 * p.vstar
    O.bodies[a].state.vel = (v0, 0, 0)
    O.bodies[b].state.vel = (-v0, 0, 0)
    O.engines = scene.base_engines(p) + [w.NewtonIntegrator(damping=0)]
    O.dt = p.dt
    O.run(int(20 * p.t0 / p.dt), True)
    e = (O.bodies[b].state.vel[0] - O.bodies[a].state.vel[0]) / (2 * v0)
    e_clamped = clamped_dashpot_restitution(p.kn, p.cn, 0.5 * p.mass_mean)
    assert e == pytest.approx(e_clamped, rel=0.02)
    assert e > p.grains.restitution        # the no-tension cut removes part of the dashpot work
    assert e == pytest.approx(tension_free_rebound(p.damping_ratio), rel=0.02)    # the closed form


def test_rebound_matched_damping_gives_the_authors_rebound():
    """restitution_match = "rebound": YADE's tension-free law rebounds at grains.restitution (0.30, the
    authors' law's rebound), with cn 1.39 times the coefficient-matched one."""
    p = tiny_params(numerics__dt_over_tcrit=0.015, grains__restitution_match="rebound")
    assert tension_free_rebound(p.damping_ratio) == pytest.approx(0.3, abs=1e-9)
    assert p.cn / tiny_params().cn == pytest.approx(1.389, abs=0.002)
    e_clamped = clamped_dashpot_restitution(p.kn, p.cn, 0.5 * p.mass_mean)
    assert e_clamped == pytest.approx(0.3, rel=0.01)


def test_top_wall_is_free_in_x_after_preparation_also_without_shear(tiny_packing, work_dir):
    import os
    p0 = tiny_params(load__tau_over_sigma0=0.0, output__packing_dir=os.path.join(work_dir, "packings"))
    layer, meta, _ = packing.ensure_packing(p0, ROOT, log=lambda *a: None)
    assert O.bodies[layer.top_clump].state.blockedDOFs == "zXYZ"
    assert abs(meta["reaction_tau_over_sigma0"]) < 0.01


def test_prepared_packing_holds_sigma_and_tau(tiny_packing):
    p, layer, meta = tiny_packing
    assert meta["reaction_sigma_over_sigma0"] == pytest.approx(1.0, rel=0.02)
    assert meta["reaction_tau_over_sigma0"] == pytest.approx(p.load.tau_over_sigma0, rel=0.02)
    assert 0.12 < meta["phi0"] < 0.25
    assert meta["unbalanced"] < p.prep.unbalanced_tol


def test_every_configured_contact_law_has_a_scene_entry_and_others_are_refused():
    from configs import ConfigError
    from configs.params import CONTACT_LAWS
    assert set(CONTACT_LAWS) == set(scene.CONTACT_LAWS)
    with pytest.raises(ConfigError, match="grains.contact_law"):
        tiny_params(grains__contact_law="hertz")


def test_a_cached_packing_says_it_was_made_earlier(tiny_packing):
    """engines/packing.py ensure_packing: the second call loads the cache and says so (its wall_seconds are the
    making's; yade_scripts/prepare.py prints them under that name)."""
    p, _, meta = tiny_packing
    _, again, _ = packing.ensure_packing(p, ROOT, log=lambda *a: None)
    assert again["cached"] and again["wall_seconds"] == meta["wall_seconds"]
