"""Checks that a run stayed numerically sane: finite, bounded energy and pressure, physical wall motion.

``violations(attrs, series)`` returns a list of human-readable problems (empty = sane); ``classify`` tells
what a run with problems is. Bounds:
- every series finite;
- top-wall speed below ``V_MAX_OVER_VSTAR`` V* (a rigid wall moving at a sizeable fraction of the grain
  collision velocity scale d/t0 means the integration has blown up);
- layer thickness within ``H_CHANGE_MAX`` of its initial value (no explosion or collapse);
- kinetic energy below the elastic energy the layer can store at sigma0 (~ sigma0^2/E per unit volume,
  times ``ENERGY_FACTOR``) -- a blow-up grows without bound, a physical run stays of that order;
- pore pressure within the imposed base range widened by sigma0 on each side: dilatancy can lower P,
  compaction raise it, by at most the load the skeleton carries.

``classify(attrs, series)`` sorts a run into ``stable`` (no problem), ``unstable`` (a mechanical bound broken:
not finite, wall speed, thickness, kinetic energy: the integration has run away), and, with mechanics within
every bound and only the pore pressure outside the drained range, the two physical outcomes of an undrained
layer: ``liquefied`` (the mean pore pressure reached the total normal stress: no effective stress left) or
``undrained`` (a pressure the skeleton's dilation or compaction froze in because the fluid cannot drain in the
run's time; docs/stability.md "The undrained limit"). A pressure outside the range is a numerical failure only
together with a broken mechanical bound: a coupling that runs away drives the grains as well.
"""
import numpy as np
from configs import params_of

__all__ = ["violations", "classify", "OUTCOMES", "V_MAX_OVER_VSTAR", "H_CHANGE_MAX", "ENERGY_FACTOR"]

OUTCOMES = ("stable", "undrained", "liquefied", "unstable")

V_MAX_OVER_VSTAR = 0.1
H_CHANGE_MAX = 0.5
ENERGY_FACTOR = 100.0


def _pressure_problems(s, s0):
    """The pore pressure's excursions beyond the drained range (module docstring)."""
    out = []
    if "P_mean" in s:
        lo, hi = np.min(s["P_base"]) - s0, np.max(s["P_base"]) + s0
        for k in ("P_mean", "P_top"):
            if np.min(s[k]) < lo or np.max(s[k]) > hi:
                out.append("%s left [%.3g, %.3g] Pa" % (k, lo, hi))
    return out


def violations(attrs, s):
    """Every problem of a run (module docstring), mechanical and pressure, as one-line messages."""
    return _classified(attrs, s)[1]


def classify(attrs, s):
    """(outcome, problems): outcome one of OUTCOMES (module docstring)."""
    return _classified(attrs, s)


def _classified(attrs, s):
    mech = _mechanical_problems(attrs, s)
    if mech and mech[0].endswith("not finite"):
        return "unstable", mech
    pressure = _pressure_problems(s, params_of(attrs).load.sigma0)
    if mech:
        return "unstable", mech + pressure
    if not pressure:
        return "stable", []
    if "sigma_n" in s and np.max(np.asarray(s["P_mean"]) - np.asarray(s["sigma_n"])) >= 0:
        return "liquefied", pressure
    return "undrained", pressure


def _mechanical_problems(attrs, s):
    cfg = params_of(attrs)
    s0, E = cfg.load.sigma0, cfg.grains.E
    out = []
    for k, v in s.items():
        if not np.all(np.isfinite(v)):
            out.append("%s is not finite" % k)
    if out:
        return out
    v = np.max(np.abs(np.stack([s["vx_top"], s["vy_top"]]))) / attrs["vstar"]
    if v > V_MAX_OVER_VSTAR:
        out.append("wall speed %.3g V* > %g V*" % (v, V_MAX_OVER_VSTAR))
    dh = np.max(np.abs(s["h"] / s["h"][0] - 1))
    if dh > H_CHANGE_MAX:
        out.append("layer thickness changed by %.0f %%" % (100 * dh))
    volume = attrs["length"] * attrs["thickness_D"] * s["h"][0]
    e_scale = ENERGY_FACTOR * s0 ** 2 / E * volume
    if np.max(s["e_kin"]) > e_scale:
        out.append("kinetic energy %.3g J > %.3g J" % (np.max(s["e_kin"]), e_scale))
    return out
