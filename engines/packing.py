"""Prepare, save and reload the dense, pre-sheared packing every protocol starts from.

Two preparations (``prep.kind``, docs/preparation.md), each ending in static equilibrium under sigma0:

- "compaction" (this project's first): grain friction prep.mu_compaction, the top wall driven down at
  ``prep.compaction_speed_over_vstar`` V* until its reaction reaches ocr*sigma0; force control at
  ocr*sigma0 to static equilibrium (gouge unbalanced force < ``prep.unbalanced_tol``, wall at rest);
  friction mu_g on and the load lowered to sigma0, equilibrium again; Newton damping ``prep.damping``.
- "granfrix" (a port of the authors' code): draped rows settled under a body force with friction mu_g
  and the top wall fixed, then the wall set on the highest grain and sigma0 applied at once, to
  equilibrium; no damping, no over-consolidation.

Then for both: the wall is freed in x and tau raised linearly to tau_over_sigma0*sigma0, equilibrium
again, and ``prep.final_relax_t0`` of undamped relaxation (the runs use no numerical damping).
"""
import fcntl
import hashlib
import json
import os
import time


from store.name_history import LATE_DEFAULTS
from store.runfile import machine
from engines import scene
from physics import geometry
from engines.observables import gouge_unbalanced, layer_state, top_reaction
from engines.yade_env import O, VERSION, wrapper as w

__all__ = ["packing_key", "packing_paths", "prepare", "load_packing", "ensure_packing"]

KEY_SECTIONS = ("grains.", "layer.", "load.", "prep.")
CHECK_EVERY = 500   # steps between equilibrium checks (a check costs one unbalancedForce call)


def packing_key(p):
    """Hash of every parameter the packing depends on."""
    items = sorted((k, v) for k, v in p.flat.items() if k.startswith(KEY_SECTIONS)
                   and not (k in LATE_DEFAULTS and v == LATE_DEFAULTS[k]))   # keys added later (store/name_history.py)
    items.append(("yade", VERSION))
    return hashlib.sha1(json.dumps(items).encode()).hexdigest()[:10]


def packing_paths(p, root):
    """(scene file, metadata file) of the packing for p, under root/output.packing_dir."""
    stem = "%s_h%g_%s_seed%d_%s" % (p.preset, p.layer.h_over_d, p.prep.kind, p.layer.seed, packing_key(p))
    folder = os.path.join(root, p.output.packing_dir)
    return os.path.join(folder, stem + ".yade.gz"), os.path.join(folder, stem + ".json")


def _at_rest(p, layer):
    v = O.bodies[layer.top_clump].state.vel
    return (gouge_unbalanced(layer) < p.prep.unbalanced_tol
            and max(abs(v[0]), abs(v[1])) < p.prep.wall_speed_tol * p.vstar)


def _run_until(p, layer, done, budget, log, stage):
    start = O.iter
    while O.iter - start < budget:
        O.run(CHECK_EVERY, True)
        if done():
            log("  %-16s done after %7d steps, unbalanced %.2e" % (stage, O.iter - start, gouge_unbalanced(layer)))
            return
    raise RuntimeError("preparation stage %r did not converge within %d steps (unbalanced force %.3g); "
                       "raise prep.max_steps or prep.damping" % (stage, budget, gouge_unbalanced(layer)))


def _compaction(p, layer, normal, log):
    """Stages 1-3 of prep.kind = "compaction": close the loose lattice at controlled wall speed with
    friction prep.mu_compaction, over-consolidate at ocr*sigma0, friction mu_g on, unload to sigma0."""
    s0, area, budget = p.load.sigma0, layer.wall_area, p.prep.max_steps
    top = O.bodies[layer.top_clump]
    scene.set_friction(p.prep.mu_compaction)
    top.state.blockedDOFs = "xyzXYZ"
    top.state.vel = (0, -p.prep.compaction_speed_over_vstar * p.vstar, 0)
    target = p.prep.ocr * s0 * area
    _run_until(p, layer, lambda: top_reaction(layer)[1] >= target, budget, log, "compaction")
    top.state.vel = (0, 0, 0)
    top.state.blockedDOFs = "xzXYZ"
    normal.force = (0, -target, 0)
    _run_until(p, layer, lambda: _at_rest(p, layer), budget, log, "over-consolidate")
    scene.set_friction(p.grains.mu_g)
    normal.force = (0, -s0 * area, 0)
    _run_until(p, layer, lambda: _at_rest(p, layer), budget, log, "unload")


def _granfrix(p, layer, normal, log):
    """Stages 1-2 of prep.kind = "granfrix" (GranFrix GranLayer.f90 with examples/init/gran.init):
    settle the draped rows for prep.settle_t0 under a body force of prep.settle_accel d/t0^2, full
    friction mu_g, top wall fixed; then gravity off, the top wall set down on the highest grain (its
    largest grain touching it, GranFrix set_phi) and sigma0 applied at once, held at least
    prep.load_min_t0 and until at rest."""
    top = O.bodies[layer.top_clump]
    newton = O.engines[-1]
    scene.set_friction(p.grains.mu_g)
    top.state.blockedDOFs = "xyzXYZ"
    newton.gravity = (0, -p.prep.settle_accel * p.d / p.t0 ** 2, 0)
    O.run(max(int(p.prep.settle_t0 * p.t0 / O.dt), 1), True)
    log("  %-16s done after %7d steps, unbalanced %.2e" % ("settle", O.iter, gouge_unbalanced(layer)))
    newton.gravity = (0, 0, 0)
    highest = max(O.bodies[i].state.pos[1] + O.bodies[i].shape.radius for i in layer.gouge)
    w_max = max(O.bodies[i].shape.radius for i in layer.top_members)
    pos = top.state.pos
    top.state.pos = (pos[0], highest + w_max, pos[2])
    top.state.vel = (0, 0, 0)
    top.state.blockedDOFs = "xzXYZ"
    normal.force = (0, -p.load.sigma0 * layer.wall_area, 0)
    O.run(max(int(p.prep.load_min_t0 * p.t0 / O.dt), 1), True)
    _run_until(p, layer, lambda: _at_rest(p, layer), p.prep.max_steps, log, "sigma0 at once")


PREPARATIONS = {"compaction": _compaction, "granfrix": _granfrix}   # prep.kind -> stages up to sigma0


def prepare(p, log=print):
    """Build and equilibrate the packing for p in the current YADE scene; return its metadata dict.

    Stages up to static equilibrium under sigma0 by prep.kind (:data:`PREPARATIONS`), then for every
    kind: the wall freed in x and tau ramped over prep.shear_ramp_t0, equilibrium, and
    prep.final_relax_t0 of undamped relaxation."""
    t_wall = time.time()
    lay = geometry.layout(p)
    layer = scene.create_bodies(p, lay, friction=False)
    s0, area = p.load.sigma0, layer.wall_area
    top = O.bodies[layer.top_clump]
    normal = w.ForceEngine(ids=[layer.top_clump], force=(0, 0, 0), label="normal_load")
    scene.install_engines(p, layer, damping=p.prep.damping, loads=[normal])
    O.dt = p.prep.dt_over_tcrit * p.t_crit
    log("preparing %d gouge grains (%s, %s walls), L = %.3g m, target sigma0 = %.3g Pa"
        % (len(layer.gouge), p.prep.kind, p.layer.walls, layer.length, s0))
    PREPARATIONS[p.prep.kind](p, layer, normal, log)
    # shear stress; the wall is freed in x even when tau = 0 (the runs need it free)
    tau = p.load.tau_over_sigma0 * s0
    top.state.blockedDOFs = "zXYZ"
    if tau > 0:
        n_ramp = max(int(p.prep.shear_ramp_t0 * p.t0 / O.dt), 1)
        for k in range(1, 21):
            normal.force = (tau * area * k / 20.0, -s0 * area, 0)
            O.run(max(n_ramp // 20, 1), True)
        _run_until(p, layer, lambda: _at_rest(p, layer), p.prep.max_steps, log, "shear")
    else:
        _run_until(p, layer, lambda: _at_rest(p, layer), p.prep.max_steps, log, "free in x")
    # undamped relaxation
    O.engines[-1].damping = 0.0
    O.run(max(int(p.prep.final_relax_t0 * p.t0 / O.dt), 1), True)
    h0, phi0 = layer_state(layer)
    fx, fy = top_reaction(layer)
    meta = dict(ids=layer.to_dict(), h0=h0, phi0=phi0, n_gouge=len(layer.gouge), n_bodies=len(O.bodies),
                unbalanced=gouge_unbalanced(layer), reaction_sigma_over_sigma0=fy / area / s0,
                reaction_tau_over_sigma0=-fx / area / s0, steps=O.iter, sim_time=O.time,
                wall_seconds=time.time() - t_wall, key=packing_key(p), preset=p.preset, yade=VERSION, machine=machine(),
                n_contacts=O.interactions.countReal(), config=p.flat, prep_kind=p.prep.kind,
                walls=p.layer.walls)
    log("  phi0 = %.4f, h0/d = %.2f, unbalanced %.2e, wall reaction sigma/sigma0 = %.4f, tau/sigma0 = %.4f"
        % (phi0, h0 / p.d, meta["unbalanced"], meta["reaction_sigma_over_sigma0"], meta["reaction_tau_over_sigma0"]))
    return meta


def save_packing(path, meta_path, meta):
    """Write the scene and its metadata atomically (a half-written file is never taken for a packing)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".part.yade.gz"
    O.save(tmp)
    os.replace(tmp, path)
    with open(meta_path + ".part", "w") as f:
        json.dump(meta, f, indent=1, default=float)
    os.replace(meta_path + ".part", meta_path)


def load_packing(path, meta_path):
    """Load a saved packing into O; return (BuiltLayer, metadata)."""
    with open(meta_path) as f:
        meta = json.load(f)
    O.load(path)
    return scene.BuiltLayer.from_dict(meta["ids"]), meta


def ensure_packing(p, root, log=print):
    """Load the packing of p from the cache, preparing and saving it first if missing.

    A lock file serialises concurrent yade-batch jobs: one prepares, the others wait and load it."""
    path, meta_path = packing_paths(p, root)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        made = not (os.path.exists(path) and os.path.exists(meta_path))
        if made:
            meta = prepare(p, log)
            save_packing(path, meta_path, meta)
            log("saved packing %s" % path)
        layer, meta = load_packing(path, meta_path)
    meta = dict(meta, cached=not made)        # wall_seconds is the making's, not this call's
    return layer, meta, path
