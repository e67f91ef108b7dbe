"""Pure numpy/scipy reference of the pore-fluid helper's discrete operators (engines/native/porefluid.cpp).

Same grid, weights and stencil as the compiled helper, written for clarity; the tests check the helper
against it to round-off, and against analytic solutions. Not used on the hot path.

Grid: nodes (j, i) at x = x0 + i dx (periodic, i < nx), y = y0 + j dy (j < ny); base row j = 0 carries the
Dirichlet pressure, the top row j = ny-1 is no-flux. Control volumes dx dy c_j, c_j = 1/2 on boundary rows.
Equation (paper Eq. 6 multiplied by beta*phi):   beta phi dP/dt = (1/eta) div(k grad P) - div(u_s).
"""
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

__all__ = ["bilinear_weights", "spread", "interpolate", "theta_step", "control_volumes", "step_response_1d", "gradient", "carman_kozeny", "calibrated_k_c",
           "couple", "consistent_drag"]


def bilinear_weights(x, y, x0, dx, nx, y0, dy, ny):
    """(i0, i1, j0, fx, fy) of each point: nodes (j0|j0+1, i0|i1) carry (1-fx|fx)(1-fy|fy)."""
    u = (np.asarray(x) - x0) / dx
    fu = np.floor(u)
    i0 = fu.astype(int) % nx
    v = np.clip((np.asarray(y) - y0) / dy, 0, ny - 1)
    j0 = np.minimum(np.floor(v).astype(int), ny - 2)
    return i0, (i0 + 1) % nx, j0, u - fu, v - j0


def consistent_drag(P, phi, x, y, vol_i, x0, dx, y0, dy):
    """Drag [N] that is the work the fluid takes from the grains: F_i = -V_i grad(Q)(x_i), Q the bilinear
    interpolant of P/(1 - phi) over the nodes. Eq. 6's source (phi - phi_prev)/((1 - phi) dt) makes a grain
    moved by dx_i change the fluid volume of node n by D A_i dw_n/(1 - phi_n), so the fluid does -sum_n P_n
    that on the grain: this force, conservative in the undrained limit (a grain moved round a closed loop
    gets no net work; tests/physics/test_pore_fluid_numerics.py). P, phi (ny, nx); x, y, vol_i [m3] per grain."""
    q = np.asarray(P, float) / (1.0 - np.asarray(phi, float))
    ny, nx = q.shape
    i0, i1, j0, fx, fy = bilinear_weights(x, y, x0, dx, nx, y0, dy, ny)
    j1 = j0 + 1
    gx = ((q[j0, i1] - q[j0, i0]) * (1 - fy) + (q[j1, i1] - q[j1, i0]) * fy) / dx
    gy = ((q[j1, i0] - q[j0, i0]) * (1 - fx) + (q[j1, i1] - q[j0, i1]) * fx) / dy
    vol_i = np.asarray(vol_i, float)
    return -vol_i * gx, -vol_i * gy


def spread(x, y, q, x0, dx, nx, y0, dy, ny):
    """Sum over points of bilinear weight * q onto the nodes, shape (ny, nx)."""
    i0, i1, j0, fx, fy = bilinear_weights(x, y, x0, dx, nx, y0, dy, ny)
    out = np.zeros((ny, nx))
    q = np.asarray(q, dtype=float)
    np.add.at(out, (j0, i0), q * (1 - fx) * (1 - fy))
    np.add.at(out, (j0, i1), q * fx * (1 - fy))
    np.add.at(out, (j0 + 1, i0), q * (1 - fx) * fy)
    np.add.at(out, (j0 + 1, i1), q * fx * fy)
    return out


def interpolate(fields, x, y, x0, dx, y0, dy):
    """Bilinear interpolation of node fields (nf, ny, nx) at points: (nf, n)."""
    fields = np.asarray(fields, dtype=float)
    ny, nx = fields.shape[1:]
    i0, i1, j0, fx, fy = bilinear_weights(x, y, x0, dx, nx, y0, dy, ny)
    return (fields[:, j0, i0] * (1 - fx) * (1 - fy) + fields[:, j0, i1] * fx * (1 - fy)
            + fields[:, j0 + 1, i0] * (1 - fx) * fy + fields[:, j0 + 1, i1] * fx * fy)


def step_response_1d(y, t, h, D, p_base, terms=200):
    """Analytic P(y, t) [Pa] of dP/dt = D P'' on [0, h] with P(0) = p_base, P'(h) = 0 and P(y, 0) = 0
    (Fourier series, ``terms`` odd modes): the 1D check of the pressure solver."""
    out = np.full_like(np.asarray(y, dtype=float), p_base)
    for n in range(terms):
        lam = (2 * n + 1) * np.pi / (2 * h)
        out -= p_base * 4 / ((2 * n + 1) * np.pi) * np.sin(lam * y) * np.exp(-D * lam ** 2 * t)
    return out


def control_volumes(nx, ny, dx, dy):
    """Node control areas [m2], shape (ny, nx): half cells on the base and top rows."""
    c = np.ones(ny)
    c[0] = c[-1] = 0.5
    return np.repeat((c * dx * dy)[:, None], nx, axis=1)


def _harmonic(a, b):
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where((a > 0) & (b > 0), 2 * a * b / (a + b), 0.0)


def _operator(k, eta, dx, dy):
    """Sparse L with (L P)_n = (1/eta) div(k grad P) at the unknown nodes (rows 1..ny-1), and the column
    b of base couplings so that the full operator is L P + b * P_base."""
    ny, nx = k.shape
    n = (ny - 1) * nx
    cj = np.ones(ny)
    cj[-1] = 0.5
    idx = lambda j, i: (j - 1) * nx + i % nx
    rows, cols, vals = [], [], []
    base = np.zeros(n)
    for j in range(1, ny):
        for i in range(nx):
            r = idx(j, i)
            vol = dx * dy * cj[j]
            nbrs = []
            if nx > 1:
                for ii in ((i + 1) % nx, (i - 1) % nx):
                    nbrs.append(((j, ii), _harmonic(k[j, i], k[j, ii]) * dy * cj[j] / dx / eta / vol))
            nbrs.append(((j - 1, i), _harmonic(k[j, i], k[j - 1, i]) * dx / dy / eta / vol))
            if j < ny - 1:
                nbrs.append(((j + 1, i), _harmonic(k[j, i], k[j + 1, i]) * dx / dy / eta / vol))
            for (jj, ii), g in nbrs:
                rows.append(r)
                cols.append(r)
                vals.append(-g)
                if jj == 0:
                    base[r] += g
                else:
                    rows.append(r)
                    cols.append(idx(jj, ii))
                    vals.append(g)
    return sp.csr_matrix((vals, (rows, cols)), shape=(n, n)), base


def theta_step(P, phi, k, src, pb_old, pb_new, beta, eta, dt, theta, dx, dy):
    """One theta-step (1 backward Euler, 1/2 Crank-Nicolson, 0 explicit) of beta phi dP/dt = L P - src."""
    ny, nx = P.shape
    L, b = _operator(np.asarray(k, float), eta, dx, dy)
    store = (beta * np.asarray(phi)[1:] / dt).ravel()
    p_old = np.asarray(P, float)[1:].ravel()
    rhs = store * p_old + (1 - theta) * (L @ p_old + b * pb_old) - np.asarray(src)[1:].ravel() + theta * b * pb_new
    A = sp.diags(store) - theta * L
    p_new = spla.spsolve(A.tocsc(), rhs) if theta > 0 else rhs / store
    out = np.empty((ny, nx))
    out[0] = pb_new
    out[1:] = p_new.reshape(ny - 1, nx)
    return out


def gradient(P, dx, dy):
    """Node (dP/dx, dP/dy): central, periodic in x (zero if nx <= 2), one-sided at the base, 0 at the top."""
    nx = P.shape[1]
    gx = (np.roll(P, -1, axis=1) - np.roll(P, 1, axis=1)) / (2 * dx) if nx > 2 else np.zeros_like(P)
    gy = np.empty_like(P)
    gy[1:-1] = (P[2:] - P[:-2]) / (2 * dy)
    gy[0] = (P[1] - P[0]) / dy
    gy[-1] = 0.0
    return gx, gy


def carman_kozeny(phi, k_c, exponent=2.0):
    """Permeability [m2] of paper Eq. 7, k = k_c (1 + 2 phi)^n / (1 - phi)^2, phi the 2D porosity; n = 2 as
    printed (``fluid.carman_kozeny_exponent``; the authors' code cubes the numerator)."""
    return k_c * (1 + 2 * phi) ** exponent / (1 - phi) ** 2


def calibrated_k_c(k_mean, phi0, exponent=2.0):
    """k_c [m2] such that carman_kozeny(phi0, k_c, exponent) = k_mean (Table 1's mean permeability)."""
    return k_mean / carman_kozeny(phi0, 1.0, exponent)


def couple(x, y, area, vol_i, P, phi_prev, k_c, beta, eta, dt_f, theta, pb_old, pb_new, dx, nx, y0, dy, ny,
           phi_max, n_drag, phi_min=0.0, ck_exponent=2.0):
    """One coupling (see engines.pore_fluid): returns (P, phi, fx, fy) like the helper's ``couple``."""
    phi = np.clip(1.0 - spread(x, y, area, 0.0, dx, nx, y0, dy, ny) / control_volumes(nx, ny, dx, dy), phi_min, phi_max)
    k = carman_kozeny(phi, k_c, ck_exponent)
    if dt_f > 0:
        src = (phi - phi_prev) / ((1.0 - phi) * dt_f)
        P = theta_step(P, phi, k, src, pb_old, pb_new, beta, eta, dt_f, theta, dx, dy)
    gx, gy = gradient(P, dx, dy)
    g = interpolate(np.stack([gx, gy, phi]), x[:n_drag], y[:n_drag], 0.0, dx, y0, dy)
    fac = -np.asarray(vol_i) / (1.0 - g[2])                       # Eq. 8
    return P, phi, fac * g[0], fac * g[1]
