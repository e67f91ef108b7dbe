"""The authors' code, GranFrix (https://github.com/stanislav-parez/GrandFrix at commit 044589a), as a second
measurement beside this project's: its input files written from this project's config, and its output
series read back in SI units for analysis/clocks.py. Nothing of GranFrix is part of the project; it is built
from that commit (``make`` in src/, gfortran) and its executable given to the driver
(yade_scripts/granfrix_lambda.py). What its inputs mean, read off its sources (src/inputReader.f90,
src/GranLayer.f90, src/force.f90): docs/preparation.md, "The authors' code on this protocol".

GranFrix's units are d, E and the mean grain's mass, so its time unit is t0 and its velocity unit V*; a wall
load ``presy`` is sigma/E, applied to each wall grain as presy * pi r^2, as this project's wall force
(sigma * sum of pi d^2/4 over the wall grains, engines/scene.py).
"""
import math
import os

import numpy as np

__all__ = ["COMMIT", "URL", "PREP_STEPS", "SAMPLES", "prep_input", "shear_input", "finished", "read_shear"]

COMMIT = "044589a"
URL = "https://github.com/stanislav-parez/GrandFrix"
# steps of each of GranFrix's two preparation stages (settling under gy, then sigma0 on a free top wall):
# 60000 steps of its dt (0.0614 t0 on these grains) are 3700 t0 a stage; at 48 d the porosity is constant
# to 1e-3 over the last 2000 t0 of the second stage (docs/clocks.md, "GranFrix"), where gran.init's 10000
# steps (614 t0) leave it still compacting.
PREP_STEPS = 60000
SAMPLES = 2000        # output samples of a shear run (iprintf = its steps / SAMPLES)
RESTART = "restart_final"   # what a finished GranFrix run writes (GranLayer.f90 write_restart("final"))
DT_T0 = 0.0614        # GranFrix's step on these grains [t0], measured: its prep ran 20000 steps in 1228 t0 (dt factor 0.1)


def _grains(p):
    """The grain and contact lines shared by every input: sizes, friction, tangential stiffness, as
    configured (GranFrix's damping gamma = 0.5 is the default, the restitution of grains.restitution)."""
    g = p.grains
    return ["std1 %g" % g.size_std_over_d, "logr %g" % (1 - g.size_clip), "higr %g" % (1 + g.size_clip),
            "friction %g" % g.mu_g, "skshear %g" % g.ks_over_kn, "contact_model 0"]


def _cells(p):
    n = max(int(p.layer.l_over_h * p.layer.h_over_d / 2), 2)     # pore-pressure grid, unused dry: cells >= 2 d
    return ["mx %d" % n, "my %d" % n]


def prep_input(p):
    """gran.init of a GranFrix packing of Params p's layer (h, l, seed, sigma0, the granfrix preparation's
    fill porosity, box ratio and settling acceleration): grains poured and settled with both walls fixed,
    then the top wall set onto them under sigma0 (GranLayer.f90 set_phi). The seed is written negative: its
    generator (generate.f90 rand1, Numerical Recipes' ran1) starts from max(-seed, 1), so every positive seed
    gives seed 1's packing."""
    h = p.layer.h_over_d
    lines = ["title init", "nstep %d" % PREP_STEPS, "iprint 1000000000", "iprintf 1000", "irstart 0",
             "ifill -1", "seed %d" % -p.layer.seed, "boxx %g" % (p.layer.l_over_h * h),
             "boxy %g" % (p.prep.box_ratio * h), "boxfy %g" % h, "phigoal %g" % p.prep.fill_porosity,
             "ib 0 0 -1 -1", "presy %.6g" % (p.load.sigma0 / p.grains.E), "gy %g" % -p.prep.settle_accel]
    return "\n".join(lines + _grains(p) + _cells(p)) + "\n"


def shear_input(p, v_over_vstar, sigma_eff, duration_t0, start="start"):
    """gran.shear: from the packing's restart file ``start`` (in the run's folder), the top wall driven at
    v_over_vstar V* in x (ib(2) = 2, its x velocity held at fb(2), its y motion under the load:
    src/vel_ver.f90) under sigma_eff [Pa], for duration_t0, SAMPLES output rows."""
    nstep = int(math.ceil(duration_t0 / DT_T0))
    lines = ["title %s" % start, "nstep %d" % nstep, "iprint 1000000000", "iprintf %d" % max(nstep // SAMPLES, 1),
             "irstart 1", "iztau 0", "izmom 0", "izslip 1", "ib 0 2 -1 -1",
             "fb 0.0 %.9g 0. 0." % v_over_vstar, "presy %.6g" % (sigma_eff / p.grains.E)]
    return "\n".join(lines + _grains(p) + _cells(p)) + "\n"


def finished(run_dir):
    """True when GranFrix ran to its end in run_dir (it writes its restart file last)."""
    return os.path.exists(os.path.join(run_dir, RESTART))


def _table(run_dir, name):
    return np.loadtxt(os.path.join(run_dir, name), ndmin=2)


def read_shear(run_dir, p, sigma_eff):
    """A finished shear run's series in SI: t [s], x_top [m] (the imposed velocity integrated), h [m] (wall
    to wall, dilatation.out), tau and sigma [Pa] (the top wall grains' mean contact force in x and y over
    the force each carries, fgrain = presy pi r^2, times sigma_eff: topfriction.out), phi (porosity.out)."""
    top = _table(run_dir, "topfriction.out")        # tau, fx, fy (contact - fgrain), fgrain, vx top, vx(1), fb(2)
    dil = _table(run_dir, "dilatation.out")
    por = _table(run_dir, "porosity.out")
    n = min(len(top), len(dil), len(por))
    t = top[:n, 0] * p.t0
    x = np.concatenate([[0.0], np.cumsum(np.diff(top[:n, 0]) * top[1:n, 4])]) * p.d
    fgrain = top[:n, 3]
    return dict(t=t, x=x, h=dil[:n, 1] * p.d, tau=-top[:n, 1] / fgrain * sigma_eff,
                sigma=(top[:n, 2] + fgrain) / fgrain * sigma_eff, phi=por[:n, 1])
