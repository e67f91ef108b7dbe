"""Sampling of a running scene into its run file, progress lines, and the run's stop condition.

Called from a PyRunner every ``p.sample_steps`` steps. Series (SI units, one row per sample):

  t [s] run time since the packing was loaded      t_forcing [s] time since the end of the ramp
  x_top, y_top [m], vx_top, vy_top [m/s]            top-wall clump position and velocity
  h [m]       distance between the wall centre lines  phi [-] 2D porosity of that layer
  sigma_n [Pa] normal stress applied to the top wall (read back from the load engine)
  tau [Pa]     shear stress applied (0 when tau = 0: no shear engine)
  sigma_eff_target [Pa] the protocol's target sigma'_n(t);  P_base [Pa] base pore pressure (0 dry)
  reaction_n, reaction_t [Pa] contact force of the layer on the top wall over the wall area
  n_contacts [-] real contacts, e_kin [J] kinetic energy of all bodies
  + what the pore-fluid engine adds (engines.pore_fluid.PoreFluid.series_row)

Profiles every ``Params.profile_samples`` samples (output.profile_every, output.profiles_per_period) over
a fixed number of slabs between the walls (about ``output.profile_bins_over_d`` d thick at the start,
stretching with the layer): y_centre [m], solid_fraction [-] (exact disk areas, wall grains' inner halves
included), vx, vy [m/s] (sphere-mass-weighted means over the slab: momentum / mass, Eq. 18), density
[kg/m3], sigma_yy [Pa] (method of planes, below).
"""
import sys
import time

import numpy as np

from analysis.failure import OnsetTracker, RestTest
from physics import forcing, geometry
from engines.observables import layer_state, top_reaction
from engines.yade_env import O, utils

__all__ = ["Recorder", "Grains"]


class Grains:
    """The layer's grains, gouge then wall members (the column order of every array here), with their
    YADE bodies looked up once: a profile reads ~2300 states, and O.bodies[i] costs as much as the read."""

    def __init__(self, layer):
        self.ids = list(layer.gouge) + list(layer.bottom_members) + list(layer.top_members)
        self.bodies = [O.bodies[i] for i in self.ids]
        self.r = np.array([b.shape.radius for b in self.bodies])
        self.length = layer.length
        self.column = np.full(max(self.ids) + 1, -1, dtype=np.int64)     # body id -> column
        self.column[self.ids] = np.arange(len(self.ids))

    def arrays(self):
        """(x [m] wrapped into the cell, y [m], vx, vy [m/s]) of every grain."""
        out = np.empty((4, len(self.bodies)))
        for k, b in enumerate(self.bodies):
            s = b.state
            pos, vel = s.pos, s.vel
            out[0, k], out[1, k], out[2, k], out[3, k] = pos[0], pos[1], vel[0], vel[1]
        out[0] %= self.length
        return out


class Recorder:
    """Samples the scene; owns the stop condition and the progress log."""

    def __init__(self, p, layer, runfile, t_start, fluid=None, log=print, checkpoint=None):
        self.p, self.layer, self.rf, self.t_start, self.fluid, self.log = p, layer, runfile, t_start, fluid, log
        self.checkpoint = checkpoint        # called with the sample count after each sample (may arm one)
        self.end = p.ramp_time + p.duration
        self.n = 0
        self.done = False
        self.error = None
        self._wall0 = time.time()
        self._iter0 = O.iter
        self._last_log = time.time()
        eng = {e.label: e for e in O.engines if e.label}
        self.normal = eng.get("normal_load")
        h0, _ = layer_state(layer)            # slab count fixed at the start; slabs stretch with the layer
        self.n_slabs = max(int(round(h0 / (p.output.profile_bins_over_d * p.d))), 1)
        self.window = p.slip_window
        self.onsets = OnsetTracker(p.vstar, p.failure.velocity_over_vstar, self.window,
                                   p.failure.sustain_t0 * p.t0, t_after=p.ramp_time)
        self.hold = forcing.is_hold(p.forcing.kind)      # a start from rest: stop once at rest
        self.rest = RestTest(p.start.rest_rate_over_vstar * p.vstar, p.start.window_t0 * p.t0, p.ramp_time)
        self.rho_s = p.grains.rho_s
        self.profile_samples = p.profile_samples
        self._grains = None                   # Grains, looked up at the first profile
        self.shear = eng.get("shear_load")

    def sample(self):
        """The PyRunner's command: one sample; a failing write (full disk) stops the run with the error
        kept in self.error (the driver reports it; what was flushed stays)."""
        try:
            self._sample()
        except OSError as e:
            self.error = str(e)
            self.done = True
            O.pause()

    def _sample(self):
        p, layer = self.p, self.layer
        t = O.time - self.t_start
        top = O.bodies[layer.top_clump].state
        h, phi = layer_state(layer)
        fx, fy = top_reaction(layer)
        row = dict(t=t, t_forcing=t - p.ramp_time, x_top=top.pos[0], y_top=top.pos[1],
                   vx_top=top.vel[0], vy_top=top.vel[1], h=h, phi=phi,
                   sigma_n=-self.normal.force[1] / layer.wall_area if self.normal else 0.0,
                   tau=self.shear.force[0] / layer.wall_area if self.shear else 0.0,
                   sigma_eff_target=float(forcing.effective_stress(p, t)),
                   P_base=float(forcing.base_pressure(p, t)),
                   reaction_n=fy / layer.wall_area, reaction_t=-fx / layer.wall_area,
                   n_contacts=O.interactions.countReal(), e_kin=utils.kineticEnergy())
        if self.fluid is not None:
            row.update(self.fluid.series_row())
        self.rf.append("series", row)
        if self.profile_samples and self.n % self.profile_samples == 0:
            self.rf.append("profiles", self.profile(h))
        self.n += 1
        self._check_failure(t, top.pos[0])
        self._progress(t)
        if self.hold and self.rest.update(t, top.pos[0], h):
            self.finish(at_rest_t0=(t - p.ramp_time) / p.t0)
        elif t >= self.end:
            self.finish("failed" if self.hold else "complete")   # a hold that never came to rest failed
        elif self._stop_after_failure(t):
            self.finish()
        elif self.checkpoint is not None:
            self.checkpoint(self.n)

    def state(self):
        """What a checkpoint must keep to resume sampling as if never interrupted."""
        return dict(n=self.n, n_slabs=self.n_slabs, steps=O.iter - self._iter0,
                    wall=time.time() - self._wall0, onsets=self.onsets.state(),
                    rest=[self.rest.vx.hist, self.rest.vy.hist, self.rest.since])

    def restore(self, st):
        self.n, self.n_slabs = st["n"], st["n_slabs"]
        self.onsets.restore(st["onsets"])
        if "rest" in st:
            self.rest.vx.hist, self.rest.vy.hist = [tuple(h) for h in st["rest"][0]], [tuple(h) for h in st["rest"][1]]
            self.rest.since = st["rest"][2]
        self._iter0 = O.iter - st["steps"]
        self._wall0 = time.time() - st["wall"]

    def profile(self, h):
        p, layer = self.p, self.layer
        if self._grains is None:
            self._grains = Grains(layer)
        x, y, vx, vy = self._grains.arrays()                 # wall halves count in the end slabs
        r = self._grains.r
        edges = layer.y_bottom + np.linspace(0.0, h, self.n_slabs + 1)
        w = np.diff(geometry.disk_area_below(y[None, :], r[None, :], edges[:, None]), axis=0)  # (slab, grain)
        area = w.sum(axis=1)
        mass = w @ (self.rho_s * 4.0 / 3.0 * r)       # sphere mass in the slab: rho (4/3) pi r^3 x area share
        with np.errstate(invalid="ignore", divide="ignore"):
            mvx = np.where(mass > 0, w @ (vx * self.rho_s * 4.0 / 3.0 * r) / mass, 0.0)
            mvy = np.where(mass > 0, w @ (vy * self.rho_s * 4.0 / 3.0 * r) / mass, 0.0)
        volume = layer.length * np.diff(edges) * layer.wall_area / layer.length      # L dy D
        row = dict(y_centre=0.5 * (edges[1:] + edges[:-1]), solid_fraction=area / (layer.length * np.diff(edges)),
                   density=mass / volume, vx=mvx, vy=mvy, t=O.time - self.t_start)
        if p.output.stress_profiles:
            row["sigma_yy"] = self.stress_profile(edges, volume, y)
        if self.fluid is not None:
            row.update(self.fluid.profile_row())
        return row

    def stress_profile(self, edges, volume, y):
        """Effective stress sigma'_yy [Pa] (compression > 0) per slab, Irving-Kirkwood/Love: each contact's
        f_y l_y spread along its branch vector l (from the centre of body 1 to that of body 2) in proportion
        to the branch length inside each slab. Unlike binning by contact point this is the method of planes
        averaged over the slab, so a static layer gives a flat profile and Eq. 18 balances. ``y``: the
        grains' centres [m] in Grains column order (l_y = y2 - y1: the layer does not cross the cell in y;
        from the centres now rather than the contact geometry of the last force evaluation, which differ by
        the step's motion, ~1e-5 of the stress)."""
        c = []
        for i in O.interactions:                      # the one Python loop: ids and f_y on body 2 only
            if i.isReal:
                ph = i.phys
                c.append((i.id1, i.id2, ph.normalForce[1] + ph.shearForce[1]))
        if not c:
            return np.zeros(edges.size - 1)
        c = np.array(c)
        k1, k2 = self._grains.column[c[:, 0].astype(np.int64)], self._grains.column[c[:, 1].astype(np.int64)]
        if min(k1.min(), k2.min()) < 0:
            raise RuntimeError("stress_profile: a contact of a body that is not a grain of the layer")
        y1, y2 = y[k1], y[k2]
        fl = c[:, 2] * (y2 - y1)
        lo, hi = np.minimum(y1, y2), np.maximum(y1, y2)
        span = np.maximum(hi - lo, 1e-12 * np.abs(edges[-1] - edges[0]))
        inside = np.clip(np.minimum(hi[None, :], edges[1:, None]) - np.maximum(lo[None, :], edges[:-1, None]), 0, None)
        frac = np.where(hi - lo > 0, inside / span, 0.0)
        return (frac @ fl) / volume

    @property
    def t_fail(self):
        """First slip [s] (analysis.failure.slip_onsets), None before."""
        return self.onsets.first

    def _check_failure(self, t, x):
        """Feed the onset tracker (first slip, continuous sliding: analysis.failure)."""
        was_sliding = self.onsets.sliding
        if self.onsets.update(t, x):
            self.log("first slip: net slip rate / V* > %g at t = %.4g s" % (self.p.failure.velocity_over_vstar, t))
        if was_sliding is None and self.onsets.sliding is not None:
            self.log("continuous sliding since t = %.4g s (above for %g t0)" % (self.onsets.sliding, self.p.failure.sustain_t0))

    def _stop_after_failure(self, t):
        """Stop rule (docs/analysis.md, "stop rule"). Cyclic runs: with failure.observe_cycles > 0, after that many
        whole cycles past the cycle of the first slip (physics.forcing.observation_end); else once the mode is
        decided, max(failure.stop_cycles periods, failure.sustain_t0) after the first slip (0 cycles = run the
        whole duration). Ramps: failure.stop_after_t0 after the onset of continuous sliding (after the first slip
        when failure.sustain_t0 = 0); 0 = never stop early."""
        f = self.p.failure
        if self.p.periodic:
            if self.onsets.first is None:
                return False
            if f.observe_cycles > 0:
                return t >= forcing.observation_end(self.onsets.first, self.p.ramp_time, self.p.period, f.observe_cycles)
            if f.stop_cycles <= 0:
                return False
            return t - self.onsets.first > max(f.stop_cycles * self.p.period, f.sustain_t0 * self.p.t0)
        onset = self.onsets.sliding if f.sustain_t0 > 0 else self.onsets.first
        return f.stop_after_t0 > 0 and onset is not None and t - onset > f.stop_after_t0 * self.p.t0

    def _progress(self, t):
        now = time.time()
        if now - self._last_log < self.p.output.progress_s:
            return
        self._last_log = now
        el = now - self._wall0
        rate = (O.iter - self._iter0) / max(el, 1e-9)
        eta = (self.end - t) / max(t, 1e-30) * el
        cyc = max(t - self.p.ramp_time, 0.0) / self.p.period if self.p.periodic else 0.0
        self.log("t = %.4g / %.4g s (%.1f%%), cycles %.2f, %.0f steps/s, ETA %.0f s"
                 % (t, self.end, 100 * t / self.end, cyc, rate, eta))
        sys.stdout.flush()

    def finish(self, status="complete", **more):
        if self.done:
            return
        self.done = True
        el = time.time() - self._wall0
        steps = O.iter - self._iter0
        extra = {}
        for name, onset in (("failure", self.onsets.first), ("sliding", self.onsets.sliding)):
            if onset is None:
                continue
            # quasi-static threshold: effective normal stress at the onset and the layer's static friction
            s_fail = float(forcing.effective_stress(self.p, onset))
            extra["%s_sigma_eff_over_sigma0" % name] = s_fail / self.p.load.sigma0
            extra["%s_friction" % name] = self.p.load.tau_over_sigma0 * self.p.load.sigma0 / s_fail
            self.log("%s at sigma'_n/sigma0 = %.4f, tau/sigma'_n = %.4f"
                     % ("first slip" if name == "failure" else "continuous sliding",
                        extra["%s_sigma_eff_over_sigma0" % name], extra["%s_friction" % name]))
        if "failure_friction" in extra:
            extra["static_friction"] = extra["failure_friction"]
        extra.update(more)
        self.rf.finish(status, steps=steps, wall_seconds=el, seconds_per_step=el / max(steps, 1),
                       t_fail=self.t_fail if self.t_fail is not None else np.nan,
                       t_sliding=self.onsets.sliding if self.onsets.sliding is not None else np.nan, **extra)
        self.log("run file %s: %d samples, %d steps in %.1f s (%.3g ms/step), status %s"
                 % (self.rf.path, self.n, steps, el, 1e3 * el / max(steps, 1), status))
        # pause last: O.wait() in the driver returns as soon as the loop stops, and the file must be whole
        O.pause()
