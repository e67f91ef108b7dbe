"""Resolved, validated scene parameters.

A scene is ``base.toml`` < a preset of ``presets.toml`` < a protocol file < overrides (command line
``key=value`` or a yade-batch table column, both with the dotted key names of ``base.toml``).
``load_params`` merges them, checks every key's name, type and range and the cross-key physics limits
(stable DEM step, forcing period resolved, loading below the measured threshold), and returns a
``Params`` whose sections read as attributes (``p.grains.d``) and whose derived quantities
(t0, kn, dt, simulated frequency, ...) are properties with units in their docstrings.

Nothing here imports YADE, so configs can be checked before any simulation time is spent.
"""
import json
import os
import tomllib

__all__ = ["ConfigError", "Params", "load_params", "params_of", "resolve", "time_scale_of", "parse_overrides", "parse_value", "CONFIG_DIR"]

CONFIG_DIR = os.path.dirname(os.path.abspath(__file__))
PRESETS = os.path.join(CONFIG_DIR, "presets.toml")
BASE = os.path.join(CONFIG_DIR, "base.toml")

from physics.forcing import KINDS as FORCING_KINDS, criterion_window, is_hold, is_periodic, is_ramp, is_velocity, is_wet  # noqa: E402
from physics import contact, fluid as fluid_physics, pore_fluid_ref  # noqa: E402 (pure)
from configs.legacy import upgrade_legacy  # noqa: E402

START_KINDS = ("rest", "ramp")                  # engines/start.py; docs/choices.md "start from rest"
VELOCITY_STARTS = ("rest", "linear")            # engines/scene.py linear_shear_start; docs/clocks.md
PERTURB_AT = ("hold", "cycle")                  # engines/start.py perturb; docs/choices.md "replicates"
DEFAULT_PRESET = "small"        # a forgotten preset= must not start a paper-scale (hours) job
SCHEMES = ("backward_euler", "crank_nicolson", "explicit")
PREP_KINDS = ("compaction", "granfrix")         # engines/packing.py PREPARATIONS
WALL_KINDS = ("uniform", "alternating")         # physics/geometry.py LAYOUTS
WALL_MASSES = ("sum", "mean_per_grain")
RESTITUTION_MATCHES = ("coefficient", "rebound")
CONTACT_LAWS = ("linear_viscoelastic",)         # engines/scene.py CONTACT_LAWS
WALL_SPREADINGS = ("rows", "centre")            # engines/pore_fluid.py
DRAGS = ("nodal_gradient", "consistent")        # engines/pore_fluid.py, physics/pore_fluid_ref.py
MIN_STEPS_PER_PERIOD = 50       # a forcing period resolved by fewer DEM steps is refused (make_sweeps asks 60)
MAX_DT_OVER_TCRIT = contact.MAX_DT_OVER_TCRIT


class ConfigError(ValueError):
    """A configuration key is unknown, of the wrong type or out of range (message names the key)."""


# ---- ranges: each helper gives the predicate and its message once ---------------------------------
def positive(unit=""):
    return (lambda v: v > 0), ("> 0 " + unit).strip()


def nonneg(note=""):
    return (lambda v: v >= 0), (">= 0 " + note).strip()


def at_least(lo, note=""):
    return (lambda v: v >= lo), (">= %g %s" % (lo, note)).strip()


def above(lo, note=""):
    return (lambda v: v > lo), ("> %g %s" % (lo, note)).strip()


def in_range(lo, hi, closed_lo=True, closed_hi=False, note=""):
    """lo <= v < hi by default; the brackets of the message follow the closedness."""
    def pred(v):
        return (v >= lo if closed_lo else v > lo) and (v <= hi if closed_hi else v < hi)
    text = "in %s%g, %g%s %s" % ("[" if closed_lo else "(", lo, hi, "]" if closed_hi else ")", note)
    return pred, text.strip()


def one_of(choices):
    return (lambda v: v in choices), "one of %s" % (tuple(choices),)


# key -> (predicate, description of the allowed range); every numeric or choice key of base.toml has one
# (tests/configs/test_config.py), booleans and free strings only get a type check
RANGES = {
    "grains.d": positive("m"),
    "grains.size_std_over_d": nonneg(),
    "grains.size_clip": in_range(0, 0.5),
    "grains.rho_s": positive("kg/m3"),
    "grains.E": positive("Pa (a stiffness must be positive)"),
    "grains.mu_g": nonneg(),
    "grains.restitution": in_range(0, 1, closed_lo=False, closed_hi=True),
    "grains.ks_over_kn": nonneg(),
    "grains.restitution_match": one_of(RESTITUTION_MATCHES),
    "grains.contact_law": one_of(CONTACT_LAWS),
    "layer.h_over_d": at_least(4),
    "layer.l_over_h": positive(),
    "layer.seed": nonneg(),
    "layer.walls": one_of(WALL_KINDS),
    "layer.top_wall_mass": one_of(WALL_MASSES),
    "prep.kind": one_of(PREP_KINDS),
    "prep.fill_porosity": in_range(0.1, 0.5),
    "prep.box_ratio": above(1.2, "(room above the draped rows)"),
    "prep.settle_accel": nonneg("d/t0^2"),
    "prep.settle_t0": nonneg(),
    "prep.load_min_t0": nonneg(),
    "prep.ocr": at_least(1),
    "prep.mu_compaction": nonneg(),
    "prep.damping": in_range(0, 1),
    "prep.unbalanced_tol": positive(),
    "prep.wall_speed_tol": positive(),
    "prep.max_steps": positive(),
    "prep.compaction_speed_over_vstar": positive(),
    "prep.shear_ramp_t0": nonneg(),
    "prep.final_relax_t0": nonneg(),
    "prep.dt_over_tcrit": in_range(0, MAX_DT_OVER_TCRIT, closed_lo=False, closed_hi=True),
    "load.sigma0": positive("Pa"),
    "load.tau_over_sigma0": in_range(0, 1),
    "forcing.kind": one_of(FORCING_KINDS),
    "forcing.frequency": positive("Hz"),
    "forcing.h_ref_over_d": positive(),
    "forcing.mean_over_sigma0": nonneg(),
    "forcing.amplitude_over_sigma0": nonneg(),
    "forcing.cycles": positive(),
    "forcing.ramp_t0": nonneg(),
    "forcing.rate_over_sigma0": nonneg(),
    "forcing.ramp_stop_over_sigma0": in_range(0, 1),
    "forcing.failure_threshold_over_sigma0": in_range(0, 1),
    "forcing.duration": nonneg("s"),
    "forcing.velocity_over_vstar": nonneg(),
    "forcing.velocity_step_t0": nonneg(),
    "forcing.velocity_after_over_vstar": nonneg(),
    "forcing.velocity_period_t0": nonneg(),
    "forcing.velocity_start": one_of(VELOCITY_STARTS),
    "start.kind": one_of(START_KINDS),
    "start.rest_rate_over_vstar": positive(),
    "start.window_t0": positive(),
    "start.max_hold_t0": positive(),
    "start.replicate": nonneg(),
    "start.perturbation_over_vstar": nonneg(),
    "start.perturb": one_of(PERTURB_AT),
    "failure.velocity_over_vstar": positive(),
    "failure.stop_after_t0": nonneg(),
    "failure.stop_cycles": nonneg(),
    "failure.observe_cycles": nonneg(),
    "failure.window_t0": nonneg(),
    "failure.sustain_t0": nonneg("(0: continuous sliding = first slip)"),
    "fluid.beta": nonneg("1/Pa (0 = incompressible limit)"),
    "fluid.eta": positive("Pa s"),
    "fluid.rho_f": positive(),
    "fluid.k_mean": positive("m2"),
    "fluid.carman_kozeny_exponent": positive(),
    "fluid.grid_spacing_over_d": at_least(1.0, "(below ~1 d the bilinear spreading loses solid area: grid "
                                               "phi0 0.433 against 0.189 at 0.5 d)"),
    "fluid.coupling_interval": at_least(1),
    "fluid.scheme": one_of(SCHEMES),
    "fluid.phi_clip_max": in_range(0, 1, closed_lo=False),
    "fluid.phi_clip_min": in_range(0, 0.5),
    "fluid.wall_spreading": one_of(WALL_SPREADINGS),
    "fluid.drag": one_of(DRAGS),
    "numerics.dt_over_tcrit": in_range(0, MAX_DT_OVER_TCRIT, closed_lo=False, closed_hi=True,
                                       note="(stable-step bound, docs/contact_law.md)"),
    "numerics.threads": at_least(1),
    "numerics.force_table_per_period": at_least(8),
    "output.samples_per_period": at_least(4),
    "output.min_sample_t0": positive(),
    "output.max_sample_over_window": nonneg("(0 = no cap)"),
    "output.max_samples": positive(),
    "output.profile_every": nonneg("(0 = no profiles)"),
    "output.profiles_per_period": nonneg("(0 = output.profile_every alone)"),
    "output.profile_bins_over_d": positive(),
    "output.progress_s": positive(),
    "output.checkpoint_s": nonneg(),
    "output.checkpoint_every": nonneg(),
}


def _flatten(tree, prefix=""):
    flat = {}
    for k, v in tree.items():
        key = prefix + k
        if isinstance(v, dict):
            flat.update(_flatten(v, key + "."))
        else:
            flat[key] = v
    return flat


def _read_toml(path):
    try:
        with open(path, "rb") as f:
            return _flatten(tomllib.load(f))
    except FileNotFoundError:
        raise ConfigError("config file not found: %s" % path) from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError("%s: %s" % (path, e)) from None


def parse_value(text):
    """Turn a command-line / batch-table string into a TOML scalar (number, bool, quoted or bare string)."""
    if not isinstance(text, str):
        return text
    try:
        return tomllib.loads("v = %s" % text)["v"]
    except tomllib.TOMLDecodeError:
        return text.strip("'\"")


def parse_overrides(args):
    """``['forcing.frequency=10', 'preset=small', 'configs/x.toml']`` -> (files, {key: value})."""
    files, over = [], {}
    for a in args:
        if "=" in a:
            k, v = a.split("=", 1)
            over[k.strip()] = parse_value(v.strip())
        elif a.endswith(".toml"):
            files.append(a)
        else:
            raise ConfigError("argument %r is neither key=value nor a .toml file" % a)
    return files, over


def _check_type(key, value, ref):
    if isinstance(ref, bool):
        ok = isinstance(value, bool)
    elif isinstance(ref, float):
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        value = float(value) if ok else value
    elif isinstance(ref, int):
        ok = isinstance(value, int) and not isinstance(value, bool)
        if not ok and isinstance(value, float) and value.is_integer():
            ok, value = True, int(value)
    else:
        ok = isinstance(value, type(ref))
    if not ok:
        raise ConfigError("%s = %r: expected %s" % (key, value, type(ref).__name__))
    return value


class _Section:
    """One config section's keys as read-only attributes."""

    def __init__(self, name, values):
        object.__setattr__(self, "_name", name)
        self.__dict__.update(values)

    def __setattr__(self, key, value):
        raise AttributeError("%s.%s is read-only: make a new Params with p.replace(**{%r: value})"
                             % (self._name, key, "%s.%s" % (self._name, key)))

    def __repr__(self):
        items = ", ".join("%s=%r" % kv for kv in self.__dict__.items() if not kv[0].startswith("_"))
        return "%s(%s)" % (self._name, items)


class Params:
    """Validated, frozen scene parameters: sections read as attributes (``p.forcing.frequency``), ``flat`` is a
    copy of every dotted key. Made by :func:`load_params` (files and overrides), :func:`params_of` (what a
    record or run file was) or :meth:`replace`; each validates."""

    def __init__(self, flat, preset, sources, physics_checks=True):
        object.__setattr__(self, "_flat", dict(flat))
        object.__setattr__(self, "preset", preset)
        object.__setattr__(self, "sources", tuple(sources))
        object.__setattr__(self, "physics_checks", physics_checks)
        sections = {}
        for key, v in flat.items():
            sec, name = key.split(".", 1)
            sections.setdefault(sec, {})[name] = v
        for sec, vals in sections.items():
            object.__setattr__(self, sec, _Section(sec, vals))

    def __setattr__(self, key, value):
        raise AttributeError("Params is frozen (%s): make a new one with p.replace(**{'section.key': value})" % key)

    @property
    def flat(self):
        """Every dotted key and its value (a copy)."""
        return dict(self._flat)

    def replace(self, **keys):
        """A new Params with the dotted ``keys`` changed (``p.replace(**{"output.dir": "runs/x"})``), validated
        as :func:`load_params` validates (the same physics checks as this one)."""
        flat = dict(self._flat)
        for key, v in keys.items():
            if key not in flat:
                raise ConfigError("unknown key %r (known keys are those of configs/base.toml)" % key)
            flat[key] = v
        return resolve(flat, self.preset, self.sources, self.physics_checks)

    # ---- grains and contacts (docs/contact_law.md) -------------------------------------------
    @property
    def d(self):
        """Mean grain diameter [m]."""
        return self.grains.d

    @property
    def kn(self):
        """Contact normal stiffness [N/m]: E*d, so that t0 = sqrt(m/kn) for the mean sphere mass."""
        return contact.kn(self.grains.E, self.grains.d)

    @property
    def mass_mean(self):
        """Mass of a sphere of the mean diameter [kg] (YADE/authors' 3D mass)."""
        return contact.sphere_mass(self.grains.rho_s, self.grains.d)

    @property
    def t0(self):
        """Characteristic time d*sqrt(pi rho_s / 6E) [s] (Table 1): 3.72e-6 s for its grains (docs/choices.md)."""
        return contact.t0(self.grains.d, self.grains.rho_s, self.grains.E)

    @property
    def vstar(self):
        """Characteristic velocity d/t0 [m/s] (Table 1)."""
        return self.grains.d / self.t0

    @property
    def d_min(self):
        """Smallest grain diameter [m] (the clipped size distribution)."""
        return self.grains.d * (1.0 - self.grains.size_clip)

    @property
    def d_max(self):
        """Largest grain diameter [m]."""
        return self.grains.d * (1.0 + self.grains.size_clip)

    @property
    def t_crit(self):
        """Critical step of one contact between two smallest grains [s] (physics.contact.t_crit)."""
        return contact.t_crit(self.grains.rho_s, self.d_min, self.kn)

    @property
    def dt(self):
        """DEM time step [s]."""
        return self.numerics.dt_over_tcrit * self.t_crit

    @property
    def damping_ratio(self):
        """Normal damping ratio zeta = cn / (2 sqrt(kn m*)) of a pair of mean grains (docs/contact_law.md).

        grains.restitution_match = "coefficient": the e of a dashpot that may pull (the authors' law; e = 0.3
        gives their damping 0.5 in E, d, m units); "rebound": the e that YADE's tension-free law gives."""
        e = self.grains.restitution
        if self.grains.restitution_match == "rebound":
            return contact.zeta_for_tension_free_rebound(e)
        return contact.restitution_damping_ratio(e)

    @property
    def cn(self):
        """Normal viscous coefficient [N s/m] of a pair of mean grains: 2 zeta sqrt(kn m*), m* = m/2."""
        return contact.cn(self.damping_ratio, self.kn, self.mass_mean)

    # ---- geometry ----------------------------------------------------------------------------
    @property
    def h(self):
        """Nominal layer thickness [m]."""
        return self.layer.h_over_d * self.grains.d

    @property
    def length(self):
        """Periodic cell length L [m] (l/h times h, paper l/h = 1)."""
        return self.layer.l_over_h * self.h

    # ---- forcing -----------------------------------------------------------------------------
    @property
    def wet(self):
        """True when the protocol needs the pore fluid (the base pressure carries the forcing)."""
        return is_wet(self.forcing.kind)

    @property
    def periodic(self):
        """True for cyclic forcings (a period, cycles, a frequency in the run name)."""
        return is_periodic(self.forcing.kind)

    @property
    def ramp(self):
        """True for the quasi-static threshold ramps."""
        return is_ramp(self.forcing.kind)

    @property
    def velocity_driven(self):
        """True when the top wall is driven at an imposed x velocity (physics.forcing.is_velocity)."""
        return is_velocity(self.forcing.kind)

    @property
    def from_rest(self):
        """True when the run starts from its protocol's state at rest at the mean load (engines/start.py)."""
        return self.periodic and self.start.kind == "rest"

    @property
    def time_scale(self):
        """(h_ref/h)^2 when frequencies are scaled to keep T/zeta_v (Eq. 16), else 1 (time_scale_of)."""
        return time_scale_of(self.forcing.frequency_scaling, self.forcing.h_ref_over_d, self.layer.h_over_d)

    @property
    def f_sim(self):
        """Simulated forcing frequency [Hz]."""
        return self.forcing.frequency * self.time_scale

    @property
    def period(self):
        """Simulated forcing period [s]."""
        return 1.0 / self.f_sim

    @property
    def ramp_time(self):
        """Time from the run's t = 0 to the forcing clock's zero [s]: forcing.ramp_t0, or 0 for a run that
        starts from rest (its ramp belongs to the shared start, engines/start.py)."""
        return 0.0 if self.from_rest else self.forcing.ramp_t0 * self.t0

    @property
    def rate_sim(self):
        """Ramp rate of sigma'_n [Pa/s] in simulated time (scaled like frequencies)."""
        return self.forcing.rate_over_sigma0 * self.load.sigma0 * self.time_scale

    @property
    def duration(self):
        """Simulated time after the ramp [s]."""
        fc = self.forcing
        if fc.duration > 0:
            return fc.duration
        if self.ramp:       # down to ramp_stop, then held long enough to tell continuous sliding
            return ((1.0 - fc.ramp_stop_over_sigma0) * self.load.sigma0 / self.rate_sim
                    + (self.failure.sustain_t0 + self.failure.window_t0) * self.t0)
        if is_hold(fc.kind):
            return self.start.max_hold_t0 * self.t0
        return fc.cycles * self.period

    @property
    def diffusivity(self):
        """Pressure diffusivity of Eq. 6 at Table 1's porosity [m2/s] (physics.fluid.diffusivity)."""
        fl = self.fluid
        return fluid_physics.diffusivity(fl.k_mean, fl.beta, fl.eta)

    @property
    def grid_dx(self):
        """Nominal pore-fluid grid spacing [m] (the grid fits the cell: engines/pore_fluid.py)."""
        return self.fluid.grid_spacing_over_d * self.d

    @property
    def fluid_dt(self):
        """Time between pore-fluid updates [s]."""
        return self.fluid.coupling_interval * self.dt

    @property
    def max_coupling_time(self):
        """Longest stable fluid coupling interval [s] (physics.fluid.max_coupling_time; docs/stability.md), at
        the grid's porosity floor fluid.phi_clip_min and its Carman-Kozeny permeability (Eq. 7, k_c from
        fluid.k_mean at Table 1's porosity), on the nominal square grid (dy = dx)."""
        fl, phi, k = self.fluid, self.stiffest_porosity, self.floor_permeability
        t = fluid_physics.max_coupling_time(self.d, self.mass_mean, self.grid_dx, self.grid_dx, self.grains.rho_s,
                                            fl.beta, fl.eta, k, phi, self.cn / self.mass_mean)
        return t if t > 0 else self.dt

    @property
    def stiffest_porosity(self):
        """The lowest porosity a node of the grid can have: the floor fluid.phi_clip_min, and without a floor the
        densest packing of disks (physics.fluid.PHI_DENSEST): lower only the wall grains' spreading over-fills."""
        return max(self.fluid.phi_clip_min, fluid_physics.PHI_DENSEST)

    @property
    def floor_permeability(self):
        """Carman-Kozeny permeability [m2] (Eq. 7) of a node at stiffest_porosity, with k_c from fluid.k_mean at
        Table 1's porosity."""
        fl = self.fluid
        k_c = pore_fluid_ref.calibrated_k_c(fl.k_mean, fluid_physics.PHI_REF, fl.carman_kozeny_exponent)
        return pore_fluid_ref.carman_kozeny(self.stiffest_porosity, k_c, fl.carman_kozeny_exponent)

    @property
    def sample_dt(self):
        """Time-series sampling interval [s]."""
        o = self.output
        dt = o.min_sample_t0 * self.t0            # ramps: as often as allowed, within max_samples
        if self.periodic:
            dt = max(self.period / o.samples_per_period, dt)
            if o.profile_every and o.profiles_per_period:     # dense enough for the profiles (Figs. 7-8)
                dt = min(dt, self.period / o.profiles_per_period)
            if o.max_sample_over_window:                      # dense enough for the failure criterion
                dt = min(dt, o.max_sample_over_window * self.slip_window)
        return max(dt, (self.ramp_time + self.duration) / o.max_samples)

    @property
    def slip_window(self):
        """The failure criterion's window W [s] (docs/analysis.md, "Slip rate"): failure.window_t0 t0, at most
        one period in a cyclic run."""
        return criterion_window(self.forcing.kind, self.failure.window_t0, self.t0, self.period)

    @property
    def profile_samples(self):
        """Time-series samples between two y-profiles (0 = no profiles): in a cyclic run, as many as leave
        max(output.samples_per_period / output.profile_every, output.profiles_per_period) profiles a period
        (samples made denser than samples_per_period, for the profiles or the failure window, do not add
        profiles); else output.profile_every."""
        o = self.output
        if not o.profile_every or not self.periodic or not o.profiles_per_period:
            return o.profile_every
        per_period = self.period / (self.sample_steps * self.dt)
        target = max(o.samples_per_period / o.profile_every, o.profiles_per_period)
        return max(1, int(per_period / target + 1e-9))

    @property
    def sample_steps(self):
        """DEM steps between two samples: sample_dt rounded down (never sparser than asked)."""
        return max(int(self.sample_dt / self.dt * (1.0 + 1e-9)), 1)


def _validate(flat):
    for key, (pred, text) in RANGES.items():
        if key in flat and not pred(flat[key]):
            raise ConfigError("%s = %r is out of range: must be %s" % (key, flat[key], text))


def _check_dry_load_stays_above_threshold(p):
    """Protocol 1: sigma_n stays positive and its trough above the measured failure threshold."""
    fc = p.forcing
    thr, low = fc.failure_threshold_over_sigma0, fc.mean_over_sigma0 - fc.amplitude_over_sigma0
    if low <= 0:
        raise ConfigError("forcing.amplitude_over_sigma0 = %g: sigma_n would reach %g sigma0 <= 0"
                          % (fc.amplitude_over_sigma0, low))
    if thr and low <= thr:
        raise ConfigError("forcing.amplitude_over_sigma0 = %g crosses the failure threshold: trough "
                          "sigma_n = %g sigma0 <= threshold %g sigma0" % (fc.amplitude_over_sigma0, low, thr))


def _check_wet_pressure_stays_physical(p):
    """Protocol 2: 0 <= P0 - dP and P0 + dP < sigma0, the peak's sigma'_n above the measured threshold."""
    fc = p.forcing
    thr, low = fc.failure_threshold_over_sigma0, 1.0 - fc.mean_over_sigma0 - fc.amplitude_over_sigma0
    if fc.amplitude_over_sigma0 > fc.mean_over_sigma0:
        raise ConfigError("forcing.amplitude_over_sigma0 = %g > forcing.mean_over_sigma0 = %g: the base "
                          "pressure P0 - Delta P would be negative" % (fc.amplitude_over_sigma0, fc.mean_over_sigma0))
    if low <= 0:
        raise ConfigError("forcing.amplitude_over_sigma0 = %g: peak P would exceed sigma0" % fc.amplitude_over_sigma0)
    if thr and low <= thr:
        raise ConfigError("forcing.amplitude_over_sigma0 = %g crosses the failure threshold: peak P "
                          "leaves sigma'_n = %g sigma0 <= threshold %g sigma0" % (fc.amplitude_over_sigma0, low, thr))


def _check_ramp_moves(p):
    """A threshold ramp must change the load."""
    if p.forcing.rate_over_sigma0 <= 0:
        raise ConfigError("forcing.rate_over_sigma0 must be > 0 for %s" % p.forcing.kind)


def _check_period_resolved(p):
    """A forcing period spans at least MIN_STEPS_PER_PERIOD DEM steps."""
    steps = p.period / p.dt
    if steps < MIN_STEPS_PER_PERIOD:
        raise ConfigError("forcing.frequency = %g Hz: simulated period %.3g s is only %.1f DEM steps "
                          "(< %d); lower the frequency or numerics.dt_over_tcrit"
                          % (p.forcing.frequency, p.period, steps, MIN_STEPS_PER_PERIOD))


def _check_cell_long_enough(p):
    """The periodic cell is longer than 4 of the largest grains (YADE's collider and the wall rows)."""
    if p.length < 4 * p.d_max:
        raise ConfigError("layer.l_over_h = %g: periodic length %.3g m is under 4 d_max" % (p.layer.l_over_h, p.length))


def _check_fluid_scheme_stable(p):
    """The pressure scheme is stable at this fluid step (docs/stability.md)."""
    fl, dt_f, D = p.fluid, p.fluid_dt, p.diffusivity
    number = D * dt_f / p.grid_dx ** 2
    if fl.scheme == "crank_nicolson" and number > fluid_physics.CN_MAX_DIFFUSION_NUMBER:
        raise ConfigError("fluid.scheme = 'crank_nicolson' with D dt_f/dx^2 = %.3g > %g: CN is not L-stable and "
                          "its stiff pressure modes, driven by the grains, blew up in this regime; use "
                          "backward_euler or a smaller fluid.coupling_interval"
                          % (number, fluid_physics.CN_MAX_DIFFUSION_NUMBER))
    if fl.scheme == "explicit":
        if fl.beta == 0:
            raise ConfigError("fluid.scheme = 'explicit' cannot solve the beta -> 0 (elliptic) limit")
        limit = fluid_physics.explicit_step_limit(p.grid_dx, D)
        if dt_f > limit:
            raise ConfigError("fluid.scheme = 'explicit' is unstable here: fluid step %.3g s > dx^2/(4D) = "
                              "%.3g s (D = %.3g m2/s); use an implicit scheme or a smaller "
                              "fluid.coupling_interval" % (dt_f, limit, D))


def _check_coupling_stable(p):
    """The staggered grain-fluid coupling interval is below its stability bound (physics.fluid)."""
    fl, t_max = p.fluid, p.max_coupling_time
    if p.fluid_dt > t_max:
        raise ConfigError("fluid.coupling_interval = %d: %.3g t0 between fluid updates exceeds the stable %.3g t0 "
                          "of the staggered grain-fluid coupling (fluid.beta = %g; docs/stability.md)"
                          % (fl.coupling_interval, p.fluid_dt / p.t0, t_max / p.t0, fl.beta))


# (applies to, check): the cross-key limits, each named for what it protects
def _check_velocity_drive(p):
    """A velocity-driven run needs a velocity and an end: it has no cycles and no threshold to stop at."""
    fc = p.forcing
    if fc.velocity_over_vstar <= 0:
        raise ConfigError("forcing.velocity_over_vstar = %r: a velocity-driven kind (%s) needs a wall velocity > 0"
                          % (fc.velocity_over_vstar, fc.kind))
    if fc.duration <= 0:
        raise ConfigError("forcing.duration = %r: a velocity-driven kind (%s) runs for a set time (s) > 0"
                          % (fc.duration, fc.kind))
    if fc.velocity_step_t0 > 0 and fc.velocity_step_t0 * p.t0 >= fc.duration:
        raise ConfigError("forcing.velocity_step_t0 = %g t0 lies beyond forcing.duration = %g s: the step would "
                          "never happen" % (fc.velocity_step_t0, fc.duration))


DARCY_MIN_T0 = 0.38   # t0: the shortest Darcy time of a grain (physics.fluid.darcy_time, at the porosity floor)
#   measured to run on the default walls and drag (results/stability/coupling_scan.json): k = 1e-12 m2 (0.385 t0)
#   runs, k = 1e-13 (0.0385 t0) blows up on alternating walls at every coupling interval tried, and the
#   nodal-gradient drag leaves an odd-even pressure pattern of 0.3-4 sigma0 on either wall (docs/stability.md
#   "The undrained limit")


def _check_undrained_grains(p):
    """Grains the fluid locks in place (a short Darcy time) run only on uniform walls with the consistent drag."""
    fl = p.fluid
    t = fluid_physics.darcy_time(p.grains.rho_s, p.floor_permeability, p.stiffest_porosity, fl.eta) / p.t0
    if t < DARCY_MIN_T0 and (p.layer.walls != "uniform" or fl.drag != "consistent"):
        raise ConfigError("fluid.k_mean = %g: a grain's Darcy time is %.3g t0 (< %g t0, the shortest measured to run "
                          "on layer.walls = %r with fluid.drag = %r); there the wall rows or the odd-even pressure "
                          "mode run away (docs/stability.md); use layer.walls = \"uniform\" and "
                          "fluid.drag = \"consistent\"" % (fl.k_mean, t, DARCY_MIN_T0, p.layer.walls, fl.drag))


PHYSICS_CHECKS = (
    (lambda p: p.velocity_driven, _check_velocity_drive),
    (lambda p: p.periodic and not p.wet, _check_dry_load_stays_above_threshold),
    (lambda p: p.periodic and p.wet, _check_wet_pressure_stays_physical),
    (lambda p: p.ramp, _check_ramp_moves),
    (lambda p: p.periodic, _check_period_resolved),
    (lambda p: True, _check_cell_long_enough),
    (lambda p: p.wet, _check_fluid_scheme_stable),
    (lambda p: p.wet, _check_undrained_grains),
    (lambda p: p.wet, _check_coupling_stable),
)


def _validate_physics(p):
    for applies, check in PHYSICS_CHECKS:
        if applies(p):
            check(p)


def base_value(key):
    """A key's value in configs/base.toml (before presets, protocol files and overrides)."""
    return _read_toml(BASE)[key]


def time_scale_of(scaling, h_ref_over_d, h_over_d):
    """The factor frequencies and ramp rates are simulated at: (h_ref/h)^2 under forcing.frequency_scaling, else 1
    (Params.time_scale; study/draws.py reads it off a record's flat config)."""
    return (h_ref_over_d / h_over_d) ** 2 if scaling else 1.0


def resolve(flat, preset, sources, physics_checks=True):
    """Params of a whole dotted config ``flat``: every key of configs/base.toml, each of its type and range,
    then (physics_checks) the cross-key limits PHYSICS_CHECKS. Raises ConfigError naming the key."""
    base = _read_toml(BASE)
    unknown = sorted(set(flat) - set(base))
    if unknown:
        raise ConfigError("unknown key %r (known keys are those of configs/base.toml)" % unknown[0])
    missing = sorted(set(base) - set(flat))
    if missing:
        raise ConfigError("%s: missing (every key of configs/base.toml must be given)" % missing[0])
    flat = {k: _check_type(k, v, base[k]) for k, v in flat.items()}
    _validate(flat)
    p = Params(flat, preset, sources, physics_checks)
    if physics_checks:
        _validate_physics(p)
    return p


def load_params(files=(), overrides=None, preset=None, physics_checks=True):
    """Merge base < preset < files < overrides, validate, return ``Params``.

    ``overrides`` may carry ``preset`` (name in presets.toml); files are protocol TOMLs. physics_checks=False
    leaves out the cross-key limits (PHYSICS_CHECKS), not the keys' own: for a measurement that goes beyond a
    limit on purpose (yade_scripts/coupling_scan.py measures the coupling bound)."""
    overrides = dict(overrides or {})
    preset = overrides.pop("preset", preset) or DEFAULT_PRESET
    base = _read_toml(BASE)
    with open(PRESETS, "rb") as f:
        presets = tomllib.load(f)
    if preset not in presets:
        raise ConfigError("preset = %r: unknown, choose one of %s" % (preset, sorted(presets)))
    layers = [("preset " + preset, _flatten(presets[preset]))]
    layers += [(f, _read_toml(f)) for f in files]
    layers.append(("overrides", overrides))
    flat = dict(base)
    for src, layer in layers:
        for key, v in layer.items():
            if key not in base:
                raise ConfigError("%s: unknown key %r (known keys are those of configs/base.toml)" % (src, key))
            flat[key] = _check_type(key, v, base[key])
    return resolve(flat, preset, [BASE] + [s for s, _ in layers], physics_checks)


def params_of(attrs):
    """The Params a record or run file was run with (its ``attrs``: store.records.read_record,
    store.runfile.read_run): its stored config, keys added since filled by configs/legacy.py, every key
    validated (not the cross-key limits: they held when it ran, and some rows cross them on purpose).
    The typed boundary: past it, analysis reads ``p.section.key``, and a mistyped key fails at once."""
    config = attrs["config"]
    if isinstance(config, (str, bytes)):
        config = json.loads(config)
    try:
        flat = upgrade_legacy({k: v for k, v in config.items() if "." in k}, _read_toml(BASE))
    except KeyError as e:
        raise ConfigError("%s: missing from the record %s and not in configs/legacy.py LEGACY"
                          % (e.args[0], attrs.get("run_name", ""))) from None
    return resolve(flat, attrs.get("preset", ""), attrs.get("sources", ()), physics_checks=False)
