"""Resolved, validated scene parameters.

A scene is ``base.toml`` < a preset of ``presets.toml`` < a protocol file < overrides (command line
``key=value`` or a yade-batch table column, both with the dotted key names of ``base.toml``).
``load_params`` merges them, checks every key's name, type and range and the cross-key physics limits
(stable DEM step, forcing period resolved, loading below the measured threshold), and returns a
``Params`` whose sections read as attributes (``p.grains.d``) and whose derived quantities
(t0, kn, dt, simulated frequency, ...) are properties with units in their docstrings.

Nothing here imports YADE, so configs can be checked before any simulation time is spent.
"""
import math
import os
import tomllib

__all__ = ["ConfigError", "Params", "load_params", "parse_overrides", "parse_value", "CONFIG_DIR"]

CONFIG_DIR = os.path.dirname(os.path.abspath(__file__))
PRESETS = os.path.join(CONFIG_DIR, "presets.toml")
BASE = os.path.join(CONFIG_DIR, "base.toml")

from engines.forcing import KINDS as FORCING_KINDS, is_hold, is_periodic, is_ramp, is_wet  # noqa: E402 (pure numpy)
START_KINDS = ("rest", "ramp")
PERTURB_AT = ("hold", "cycle")                  # engines/start.py perturb; docs/choices.md "replicates"
DEFAULT_PRESET = "small"        # a forgotten preset= must not start a paper-scale (hours) job                  # engines/start.py; docs/choices.md "start from rest"
SCHEMES = ("backward_euler", "crank_nicolson", "explicit")
PREP_KINDS = ("compaction", "granfrix")         # engines/packing.py PREPARATIONS
WALL_KINDS = ("uniform", "alternating")         # engines/geometry.py WALL_ROWS
WALL_MASSES = ("sum", "mean_per_grain")
PHI_REF = 0.185        # paper Table 1 initial porosity, used only for the explicit-scheme limit estimate
MAX_DT_OVER_TCRIT = 0.5  # dense 2D packings: ~4 contacts per grain raise the stiffness (docs/contact_law.md)
MIN_STEPS_PER_PERIOD = 50
CN_MAX_DIFFUSION_NUMBER = 2.0   # D dt_f / dx^2 above which CN coupled to the grains blew up (docs/stability.md)


def tension_free_rebound(zeta):
    """Restitution of a linear spring-dashpot whose contact ends when its force k x + c x' reaches zero
    (YADE's ViscEl law, no tension): -x'(t_s)/x'(0) with omega_d t_s = pi - atan(2 z sqrt(1-z^2)/(1-2z^2))."""
    wd = math.sqrt(1.0 - zeta * zeta)
    ts = (math.pi - math.atan2(2.0 * zeta * wd, 1.0 - 2.0 * zeta * zeta)) / wd      # in 1/omega_0
    return -math.exp(-zeta * ts) * (math.cos(wd * ts) - zeta / wd * math.sin(wd * ts))


def zeta_for_tension_free_rebound(e):
    """Damping ratio whose tension-free rebound (:func:`tension_free_rebound`) is e, by bisection."""
    lo, hi = 0.0, 0.7
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if tension_free_rebound(mid) > e else (lo, mid)
    return 0.5 * (lo + hi)


class ConfigError(ValueError):
    """A configuration key is unknown, of the wrong type or out of range (message names the key)."""


def _pos(v):
    return v > 0


def _nonneg(v):
    return v >= 0


# key -> (predicate, description of the allowed range); keys absent here only get a type check
RANGES = {
    "grains.d": (_pos, "> 0 m"),
    "grains.size_std_over_d": (_nonneg, ">= 0"),
    "grains.size_clip": (lambda v: 0 <= v < 0.5, "in [0, 0.5)"),
    "grains.rho_s": (_pos, "> 0 kg/m3"),
    "grains.E": (_pos, "> 0 Pa (a stiffness must be positive)"),
    "grains.mu_g": (_nonneg, ">= 0"),
    "grains.restitution": (lambda v: 0 < v <= 1, "in (0, 1]"),
    "grains.ks_over_kn": (_nonneg, ">= 0"),
    "grains.restitution_match": (lambda v: v in ("coefficient", "rebound"), "one of ('coefficient', 'rebound')"),
    "layer.h_over_d": (lambda v: v >= 4, ">= 4"),
    "layer.l_over_h": (_pos, "> 0"),
    "layer.seed": (_nonneg, ">= 0"),
    "layer.walls": (lambda v: v in WALL_KINDS, "one of %s" % (WALL_KINDS,)),
    "layer.top_wall_mass": (lambda v: v in WALL_MASSES, "one of %s" % (WALL_MASSES,)),
    "prep.kind": (lambda v: v in PREP_KINDS, "one of %s" % (PREP_KINDS,)),
    "prep.fill_porosity": (lambda v: 0.1 <= v < 0.5, "in [0.1, 0.5)"),
    "prep.box_ratio": (lambda v: v > 1.2, "> 1.2 (room above the draped rows)"),
    "prep.settle_accel": (_nonneg, ">= 0 d/t0^2"),
    "prep.settle_t0": (_nonneg, ">= 0"),
    "prep.load_min_t0": (_nonneg, ">= 0"),
    "load.sigma0": (_pos, "> 0 Pa"),
    "load.tau_over_sigma0": (lambda v: 0 <= v < 1, "in [0, 1)"),
    "prep.ocr": (lambda v: v >= 1, ">= 1"),
    "prep.mu_compaction": (_nonneg, ">= 0"),
    "prep.damping": (lambda v: 0 <= v < 1, "in [0, 1)"),
    "prep.unbalanced_tol": (_pos, "> 0"),
    "prep.wall_speed_tol": (_pos, "> 0"),
    "prep.max_steps": (_pos, "> 0"),
    "prep.compaction_speed_over_vstar": (_pos, "> 0"),
    "prep.shear_ramp_t0": (_nonneg, ">= 0"),
    "prep.final_relax_t0": (_nonneg, ">= 0"),
    "prep.dt_over_tcrit": (lambda v: 0 < v <= MAX_DT_OVER_TCRIT, "in (0, %g]" % MAX_DT_OVER_TCRIT),
    "forcing.kind": (lambda v: v in FORCING_KINDS, "one of %s" % (tuple(FORCING_KINDS),)),
    "start.kind": (lambda v: v in START_KINDS, "one of %s" % (START_KINDS,)),
    "start.rest_rate_over_vstar": (_pos, "> 0"),
    "start.window_t0": (_pos, "> 0"),
    "start.max_hold_t0": (_pos, "> 0"),
    "start.replicate": (_nonneg, ">= 0"),
    "start.perturbation_over_vstar": (_nonneg, ">= 0"),
    "start.perturb": (lambda v: v in PERTURB_AT, "one of %s" % (PERTURB_AT,)),
    "forcing.frequency": (_pos, "> 0 Hz"),
    "forcing.h_ref_over_d": (_pos, "> 0"),
    "forcing.mean_over_sigma0": (lambda v: v >= 0, ">= 0"),
    "forcing.amplitude_over_sigma0": (_nonneg, ">= 0"),
    "forcing.cycles": (_pos, "> 0"),
    "forcing.ramp_t0": (_nonneg, ">= 0"),
    "forcing.rate_over_sigma0": (_nonneg, ">= 0"),
    "forcing.ramp_stop_over_sigma0": (lambda v: 0 <= v < 1, "in [0, 1)"),
    "forcing.failure_threshold_over_sigma0": (lambda v: 0 <= v < 1, "in [0, 1)"),
    "forcing.duration": (_nonneg, ">= 0 s"),
    "failure.velocity_over_vstar": (_pos, "> 0"),
    "failure.stop_after_t0": (_nonneg, ">= 0"),
    "failure.stop_cycles": (_nonneg, ">= 0"),
    "failure.window_t0": (_nonneg, ">= 0"),
    "failure.sustain_t0": (_nonneg, ">= 0 (0: continuous sliding = first slip)"),
    "fluid.beta": (_nonneg, ">= 0 1/Pa (0 = incompressible limit)"),
    "fluid.eta": (_pos, "> 0 Pa s"),
    "fluid.rho_f": (_pos, "> 0"),
    "fluid.k_mean": (_pos, "> 0 m2"),
    "fluid.carman_kozeny_exponent": (_pos, "> 0"),
    "fluid.grid_spacing_over_d": (lambda v: v >= 1.0, ">= 1 (below ~1 d the bilinear spreading loses solid area: "
                                  "grid phi0 0.433 against 0.189 at 0.5 d)"),
    "fluid.coupling_interval": (lambda v: v >= 1, ">= 1"),
    "fluid.scheme": (lambda v: v in SCHEMES, "one of %s" % (SCHEMES,)),
    "fluid.phi_clip_max": (lambda v: 0 < v < 1, "in (0, 1)"),
    "fluid.phi_clip_min": (lambda v: 0 <= v < 0.5, "in [0, 0.5)"),
    "fluid.wall_spreading": (lambda v: v in ("rows", "centre"), "one of ('rows', 'centre')"),
    "numerics.dt_over_tcrit": (lambda v: 0 < v <= MAX_DT_OVER_TCRIT,
                               "in (0, %g] (stable-step bound, docs/contact_law.md)" % MAX_DT_OVER_TCRIT),
    "numerics.threads": (lambda v: v >= 1, ">= 1"),
    "numerics.force_table_per_period": (lambda v: v >= 8, ">= 8"),
    "output.samples_per_period": (lambda v: v >= 4, ">= 4"),
    "output.min_sample_t0": (_pos, "> 0"),
    "output.max_samples": (_pos, "> 0"),
    "output.profile_every": (_nonneg, ">= 0 (0 = no profiles)"),
    "output.profile_bins_over_d": (_pos, "> 0"),
    "output.progress_s": (_pos, "> 0"),
    "output.checkpoint_s": (_nonneg, ">= 0"),
    "output.checkpoint_every": (_nonneg, ">= 0"),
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
    def __init__(self, name, values):
        self._name = name
        self.__dict__.update(values)

    def __repr__(self):
        items = ", ".join("%s=%r" % kv for kv in self.__dict__.items() if not kv[0].startswith("_"))
        return "%s(%s)" % (self._name, items)


class Params:
    """Validated scene parameters; ``flat`` holds every dotted key, sections read as attributes."""

    def __init__(self, flat, preset, sources):
        self.flat = dict(flat)
        self.preset = preset
        self.sources = list(sources)
        sections = {}
        for key, v in flat.items():
            sec, name = key.split(".", 1)
            sections.setdefault(sec, {})[name] = v
        for sec, vals in sections.items():
            setattr(self, sec, _Section(sec, vals))

    # ---- grains and contacts (docs/contact_law.md) -------------------------------------------
    @property
    def d(self):
        """Mean grain diameter [m]."""
        return self.grains.d

    @property
    def kn(self):
        """Contact normal stiffness [N/m]: E*d, so that t0 = sqrt(m/kn) for the mean sphere mass."""
        return self.grains.E * self.grains.d

    @property
    def mass_mean(self):
        """Mass of a sphere of the mean diameter [kg] (YADE/authors' 3D mass)."""
        return math.pi * self.grains.rho_s * self.grains.d ** 3 / 6.0

    @property
    def t0(self):
        """Characteristic time d*sqrt(pi rho_s / 6E) [s] (Table 1): 3.63e-6 s for Table 1."""
        return self.grains.d * math.sqrt(math.pi * self.grains.rho_s / (6.0 * self.grains.E))

    @property
    def vstar(self):
        """Characteristic velocity d/t0 [m/s] (Table 1)."""
        return self.grains.d / self.t0

    @property
    def d_min(self):
        return self.grains.d * (1.0 - self.grains.size_clip)

    @property
    def d_max(self):
        return self.grains.d * (1.0 + self.grains.size_clip)

    @property
    def t_crit(self):
        """Critical step of one contact between two smallest grains, 2/omega = 2 sqrt((m_min/2)/kn) [s]."""
        m_min = math.pi * self.grains.rho_s * self.d_min ** 3 / 6.0
        return 2.0 * math.sqrt(0.5 * m_min / self.kn)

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
        if e >= 1.0:
            return 0.0
        if self.grains.restitution_match == "rebound":
            return zeta_for_tension_free_rebound(e)
        le = math.log(e)
        return -le / math.sqrt(math.pi ** 2 + le ** 2)

    @property
    def cn(self):
        """Normal viscous coefficient [N s/m] of a pair of mean grains: 2 zeta sqrt(kn m*), m* = m/2."""
        return 2.0 * self.damping_ratio * math.sqrt(self.kn * 0.5 * self.mass_mean)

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
    def from_rest(self):
        """True when the run starts from its protocol's state at rest at the mean load (engines/start.py)."""
        return self.periodic and self.start.kind == "rest"

    @property
    def time_scale(self):
        """(h_ref/h)^2 when frequencies are scaled to keep T/zeta_v (Eq. 16), else 1."""
        if not self.forcing.frequency_scaling:
            return 1.0
        return (self.forcing.h_ref_over_d / self.layer.h_over_d) ** 2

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
    def max_coupling_time(self):
        """Longest stable fluid coupling interval [s] (docs/stability.md).

        The pore fluid holds each grain with an undrained spring: moving a grain of area A = pi d^2/4 by
        delta across a grid cell of size dx changes the cell's porosity by A delta/dx^2, the pressure by that
        over beta phi (1 - phi) (Eq. 6), and the drag (Eq. 8, V = A D) by V/(1 - phi) dP/dx, so
        k_f = D A^2 / ((1 - phi)^2 beta phi dx^4). Held constant over the coupling interval T (explicit
        staggering), such a spring is stable for omega T <= 2, omega = sqrt(k_f/m). beta = 0 has no finite
        spring: only coupling every step (measured stable) is allowed."""
        fl = self.fluid
        if fl.beta == 0:
            return self.dt
        area = math.pi * self.d ** 2 / 4
        dx = fl.grid_spacing_over_d * self.d
        thickness = math.pi * self.d / 4            # D = sum(pi r^2)/L for a row of mean grains
        k_f = thickness * area ** 2 / ((1 - PHI_REF) ** 2 * fl.beta * PHI_REF * dx ** 4)
        return 2.0 / math.sqrt(k_f / self.mass_mean)

    @property
    def sample_dt(self):
        """Time-series sampling interval [s]."""
        o = self.output
        dt = o.min_sample_t0 * self.t0            # ramps: as often as allowed, within max_samples
        if self.periodic:
            dt = max(self.period / o.samples_per_period, dt)
        return max(dt, (self.ramp_time + self.duration) / o.max_samples)

    def describe(self):
        return "\n".join("%s = %r" % kv for kv in sorted(self.flat.items()))


def _validate(flat):
    for key, (pred, text) in RANGES.items():
        if key in flat and not pred(flat[key]):
            raise ConfigError("%s = %r is out of range: must be %s" % (key, flat[key], text))


def _validate_physics(p):
    fc = p.forcing
    thr = fc.failure_threshold_over_sigma0
    if p.periodic and not p.wet:
        low = fc.mean_over_sigma0 - fc.amplitude_over_sigma0
        if low <= 0:
            raise ConfigError("forcing.amplitude_over_sigma0 = %g: sigma_n would reach %g sigma0 <= 0"
                              % (fc.amplitude_over_sigma0, low))
        if thr and low <= thr:
            raise ConfigError("forcing.amplitude_over_sigma0 = %g crosses the failure threshold: trough "
                              "sigma_n = %g sigma0 <= threshold %g sigma0" % (fc.amplitude_over_sigma0, low, thr))
    if p.periodic and p.wet:
        low = 1.0 - fc.mean_over_sigma0 - fc.amplitude_over_sigma0
        if fc.amplitude_over_sigma0 > fc.mean_over_sigma0:
            raise ConfigError("forcing.amplitude_over_sigma0 = %g > forcing.mean_over_sigma0 = %g: the base "
                              "pressure P0 - Delta P would be negative" % (fc.amplitude_over_sigma0, fc.mean_over_sigma0))
        if low <= 0:
            raise ConfigError("forcing.amplitude_over_sigma0 = %g: peak P would exceed sigma0"
                              % fc.amplitude_over_sigma0)
        if thr and low <= thr:
            raise ConfigError("forcing.amplitude_over_sigma0 = %g crosses the failure threshold: peak P "
                              "leaves sigma'_n = %g sigma0 <= threshold %g sigma0"
                              % (fc.amplitude_over_sigma0, low, thr))
    if p.ramp and fc.rate_over_sigma0 <= 0:
        raise ConfigError("forcing.rate_over_sigma0 must be > 0 for %s" % fc.kind)
    if p.periodic:
        steps = p.period / p.dt
        if steps < MIN_STEPS_PER_PERIOD:
            raise ConfigError("forcing.frequency = %g Hz: simulated period %.3g s is only %.1f DEM steps "
                              "(< %d); lower the frequency or numerics.dt_over_tcrit"
                              % (fc.frequency, p.period, steps, MIN_STEPS_PER_PERIOD))
    if p.length < 4 * p.d_max:
        raise ConfigError("layer.l_over_h = %g: periodic length %.3g m is under 4 d_max" % (p.layer.l_over_h, p.length))
    if p.wet:
        fl = p.fluid
        dx = fl.grid_spacing_over_d * p.d
        dt_f = fl.coupling_interval * p.dt
        diff = fl.k_mean / (fl.beta * PHI_REF * fl.eta) if fl.beta > 0 else math.inf  # m2/s, ~54 for Table 1
        if fl.scheme == "crank_nicolson" and diff * dt_f / dx ** 2 > CN_MAX_DIFFUSION_NUMBER:
            raise ConfigError("fluid.scheme = 'crank_nicolson' with D dt_f/dx^2 = %.3g > %g: CN is not L-stable and "
                              "its stiff pressure modes, driven by the grains, blew up in this regime; use "
                              "backward_euler or a smaller fluid.coupling_interval"
                              % (diff * dt_f / dx ** 2, CN_MAX_DIFFUSION_NUMBER))
        if fl.scheme == "explicit":
            if fl.beta == 0:
                raise ConfigError("fluid.scheme = 'explicit' cannot solve the beta -> 0 (elliptic) limit")
            limit = dx ** 2 / (4.0 * diff)
            if dt_f > limit:
                raise ConfigError("fluid.scheme = 'explicit' is unstable here: fluid step %.3g s > dx^2/(4D) = "
                                  "%.3g s (D = %.3g m2/s); use an implicit scheme or a smaller "
                                  "fluid.coupling_interval" % (dt_f, limit, diff))
        t_max = p.max_coupling_time
        if dt_f > t_max:
            raise ConfigError("fluid.coupling_interval = %d: %.3g t0 between fluid updates exceeds the stable %.3g t0 "
                              "of the staggered grain-fluid coupling (fluid.beta = %g; docs/stability.md)"
                              % (fl.coupling_interval, dt_f / p.t0, t_max / p.t0, fl.beta))


def load_params(files=(), overrides=None, preset=None):
    """Merge base < preset < files < overrides, validate, return ``Params``.

    ``overrides`` may carry ``preset`` (name in presets.toml); files are protocol TOMLs."""
    overrides = dict(overrides or {})
    preset = overrides.pop("preset", preset) or DEFAULT_PRESET
    base = _read_toml(BASE)
    presets = {}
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
    _validate(flat)
    p = Params(flat, preset, [BASE] + [s for s, _ in layers])
    _validate_physics(p)
    return p
