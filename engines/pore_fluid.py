"""Pore-fluid engine: pore pressure on a grid between the walls, coupled to the grains (paper Eqs. 6-8).

Called from a PyRunner every ``fluid.coupling_interval`` DEM steps. Each call:

1. positions of all bodies in two C++ calls (``utils.coordsAndDisplacements``), no per-body Python loop;
2. grain -> grid: bilinear spreading of disk areas (gouge grains whole, wall grains' inner halves on the
   boundary rows) -> solid fraction and 2D porosity phi on the nodes (control areas, half cells on the
   boundary rows); the grid spans the current wall centre lines, so it stretches with the layer. With
   ``fluid.wall_spreading = "rows"`` each wall grain's inner half is split by exact disk areas between its
   boundary half-cell (within dy/2 of the wall line) and the next row: a 2x GranFrix wall grain (radius
   up to 1.2 d) reaches past the half-cell of a 2 d grid, and "centre" (all of it on the wall row, the
   first version) over-filled those nodes (nodal phi clipped at 0, docs/stability.md);
3. compaction source div(u_s) = (phi - phi_prev) / ((1 - phi) dt_f) from the change of nodal porosity over
   the coupling interval dt_f (solid mass conservation, Eq. 3, in the frame of the stretching grid);
4. permeability from Carman-Kozeny (Eq. 7) with k_c set so that k(phi0) = ``fluid.k_mean`` (Table 1);
5. implicit theta-step of beta phi dP/dt = div(k grad P)/eta - div(u_s) (Eq. 6), P imposed at the base
   (physics.forcing.base_pressure), no flux through the impermeable top wall, periodic in x;
6. grid -> grain: drag F_i = -V_i/(1 - phi) grad P (Eq. 8) interpolated bilinearly (``fluid.drag =
   "consistent"``: -V_i grad of the interpolant of P/(1 - phi), physics.pore_fluid_ref.consistent_drag), V_i = pi r_i^2 D with
   the scene's out-of-plane thickness D = wall_area/L, set as permanent forces (kept between couplings);
   the top wall gets the pore pressure under it, mean(P_top) * wall_area, so sigma'_n = sigma_n - P.

Steps 2-6 are one call of the compiled helper ``engines.native.porefluid_native.couple`` (``make build``);
``physics.pore_fluid_ref.couple`` is the same computation in numpy/scipy (tests compare them).
"""
import numpy as np

from physics import forcing, geometry
from physics.pore_fluid_ref import calibrated_k_c, consistent_drag, control_volumes
from engines.yade_env import O, utils

try:
    from engines.native import porefluid_native as native
except ImportError as e:      # pragma: no cover - build step missing
    raise ImportError("the pore-fluid helper is not built: run `make build` (%s)" % e) from None

__all__ = ["PoreFluid", "THETA"]

THETA = {"backward_euler": 1.0, "crank_nicolson": 0.5, "explicit": 0.0}


class PoreFluid:
    """State and coupling of the pore fluid; ``step()`` is the PyRunner's command."""

    def __init__(self, p, layer, t_start):
        self.p, self.layer, self.t_start = p, layer, t_start
        fl = p.fluid
        self.theta = THETA[fl.scheme]
        self.thickness = layer.wall_area / layer.length                          # D [m]
        bodies = O.bodies
        self.gouge = np.asarray(layer.gouge)
        self.walls = np.asarray(list(layer.bottom_members) + list(layer.top_members))
        r_g = np.array([bodies[int(i)].shape.radius for i in self.gouge])
        r_w = np.array([bodies[int(i)].shape.radius for i in self.walls])
        self.volume = np.pi * r_g ** 2 * self.thickness                       # V_i [m3]
        self.area = np.concatenate([np.pi * r_g ** 2, 0.5 * np.pi * r_w ** 2])  # in-layer disk areas [m2]
        self.r_w = r_w
        self.inward = np.concatenate([np.ones(len(layer.bottom_members)), -np.ones(len(layer.top_members))])
        self.split = fl.wall_spreading == "rows"
        self.nx = max(int(round(layer.length / (fl.grid_spacing_over_d * p.d))), 1)
        self._set_grid(max(int(round(self._h() / (fl.grid_spacing_over_d * p.d))) + 1, 2))
        self._idx = np.concatenate([self.gouge, self.walls])
        self._update_geometry()
        self.P = np.zeros((self.ny, self.nx))
        phi = self._couple(np.zeros_like(self.P), 0.0, 0.0, 0.0, 0.0)[1]   # dt_f = 0: porosity only
        phi0 = float(np.sum(phi * self.vol) / np.sum(self.vol))
        self.k_c = calibrated_k_c(fl.k_mean, phi0, fl.carman_kozeny_exponent)   # so that k(phi0) = k_mean
        self.phi0_grid = phi0
        self.phi_prev = phi
        self.pb = float(forcing.base_pressure(p, O.time - t_start))
        self.P = np.full((self.ny, self.nx), self.pb)
        self.t_prev = O.time
        self.drag = np.zeros(2)
        self.p_top = self.pb
        self.calls = 0
        self._fx = self._fy = np.zeros(self.gouge.size)

    # ---- grid geometry: x0 = 0, y0 = y_bottom; spacing follows the wall positions ------------
    def _set_grid(self, ny):
        """ny node rows (base to top wall, fixed for the run) and their control areas / (dx dy): half cells
        on the walls."""
        self.ny = ny
        self._cv = control_volumes(self.nx, self.ny, 1.0, 1.0)

    def _h(self):
        return O.bodies[self.layer.top_clump].state.pos[1] - self.layer.y_bottom

    def _update_geometry(self):
        self.dx = self.layer.length / self.nx
        self.dy = self._h() / (self.ny - 1)
        self.vol = self._cv * (self.dx * self.dy)                              # node control areas [m2]

    def _read_positions(self):
        """Grain and wall-grain centres (x wrapped into the cell) in two C++ calls, no per-body loop."""
        xs = np.asarray(utils.coordsAndDisplacements(0)[0])
        ys = np.asarray(utils.coordsAndDisplacements(1)[0])
        self._x, self._y = xs[self._idx] % self.layer.length, ys[self._idx]

    def _spread_points(self):
        """(x, y, area) handed to the helper: gouge grains, then wall grains' inner halves; with
        wall_spreading = "rows" the part of each inner half beyond dy/2 from the wall line is a second point
        one row inward, so each boundary half-cell holds exactly the wall area inside it."""
        if not self.split:
            return self._x, self._y, self.area
        n = self.gouge.size
        xw, yw = self._x[n:], self._y[n:]
        half = 0.5 * np.pi * self.r_w ** 2
        beyond = np.pi * self.r_w ** 2 - geometry.disk_area_below(0.0, self.r_w, 0.5 * self.dy)   # past dy/2
        near = half - beyond
        return (np.concatenate([self._x, xw]), np.concatenate([self._y[:n], yw, yw + self.inward * self.dy]),
                np.concatenate([self.area[:n], near, beyond]))

    def _couple(self, phi_prev, k_c, dt_f, pb_old, pb_new):
        """(P, phi, fx, fy) from the helper at the current positions (steps 2-6 of the module docstring)."""
        fl = self.p.fluid
        self._read_positions()
        x, y, area = self._spread_points()
        n = self.gouge.size
        consistent = fl.drag == "consistent"       # the helper then computes no drag (n_drag = 0)
        P, phi, fx, fy = native.couple(x, y, area, self.volume, self.P, phi_prev, k_c, fl.beta, fl.eta,
                                       dt_f, self.theta, pb_old, pb_new, self.dx, self.nx, self.layer.y_bottom,
                                       self.dy, self.ny, fl.phi_clip_max, 0 if consistent else n, fl.phi_clip_min,
                                       fl.carman_kozeny_exponent)
        if consistent:
            fx, fy = consistent_drag(P, phi, x[:n], y[:n], self.volume, 0.0, self.dx, self.layer.y_bottom, self.dy)
        return P, phi, fx, fy

    # ---- one coupling ----------------------------------------------------------------------
    def step(self):
        """One coupling: all of steps 2-6 in one call of the helper, then the permanent forces."""
        dt_f = O.time - self.t_prev
        self._update_geometry()
        pb_new = float(forcing.base_pressure(self.p, O.time - self.t_start))
        self.P, phi, self._fx, self._fy = self._couple(self.phi_prev, self.k_c, dt_f, self.pb, pb_new)
        self.pb, self.phi_prev, self.t_prev = pb_new, phi, O.time
        self.p_top = float(np.mean(self.P[-1]))
        self._set_forces()
        self.calls += 1

    def _set_forces(self):
        """Permanent forces on the gouge grains (drag) and on the top wall (pore pressure under it)."""
        fx, fy = self._fx, self._fy
        setp = O.forces.setPermF
        # tuples, not Vector3: YADE converts a tuple 3x faster than Python constructs a Vector3
        # (0.20 against 0.61 us a call, docs/performance.md)
        for i, a, b in zip(self.gouge.tolist(), fx.tolist(), fy.tolist()):
            setp(i, (a, b, 0.0))
        setp(self.layer.top_clump, (0.0, self.p_top * self.layer.wall_area, 0.0))
        self.drag = np.array([fx.sum(), fy.sum()])

    # ---- checkpoints -----------------------------------------------------------------------
    def state(self):
        """(arrays, scalars) a checkpoint keeps: O.load loses the permanent forces and this object."""
        arrays = dict(P=self.P, phi_prev=self.phi_prev, fx=self._fx, fy=self._fy)
        scalars = dict(t_prev=self.t_prev, pb=self.pb, p_top=self.p_top, calls=self.calls,
                       drag=list(self.drag), k_c=self.k_c, phi0_grid=self.phi0_grid)
        return arrays, scalars

    def restore(self, arrays, scalars):
        """The saved field on its own grid: the node count is the saved one, not one rounded from the layer's
        height now (a resume after the layer dilated by half a grid spacing would otherwise change ny)."""
        self.P, self.phi_prev = arrays["P"], arrays["phi_prev"]
        self._set_grid(self.P.shape[0])                  # nx is the cell's length over the spacing: unchanged
        self._fx, self._fy = arrays["fx"], arrays["fy"]
        for k in ("t_prev", "pb", "p_top", "calls", "k_c", "phi0_grid"):
            setattr(self, k, scalars[k])
        self.drag = np.array(scalars["drag"])
        self._update_geometry()
        self._set_forces()

    # ---- records ---------------------------------------------------------------------------
    def mean_pressure(self):
        return float(np.sum(self.P * self.vol) / np.sum(self.vol))

    def series_row(self):
        return dict(P_base_applied=self.pb, P_mean=self.mean_pressure(), P_top=self.p_top,
                    drag_x=self.drag[0], drag_y=self.drag[1])

    def profile_row(self):
        return dict(P_grid=self.P, phi_grid=self.phi_prev, grid_dy=self.dy)

    def attrs(self):
        return dict(grid_nx=self.nx, grid_ny=self.ny, k_c=self.k_c, phi0_grid=self.phi0_grid,
                    fluid_scheme=self.p.fluid.scheme, coupling_interval=self.p.fluid.coupling_interval,
                    grid_dx=self.layer.length / self.nx)
