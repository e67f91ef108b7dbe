// Compiled helper of the pore-fluid engine (engines/pore_fluid.py): grain <-> grid transfers and the
// implicit pressure solve of paper Eq. 6 on a node grid periodic in x, Dirichlet at the base row j = 0,
// no flux through the top row j = ny-1. The same discrete operators, in numpy/scipy, are in
// engines/pore_fluid_ref.py; tests/test_pore_fluid_numerics.py checks that the two agree to round-off.
//
// Grid: nodes (j, i) at x = x0 + i dx (i < nx, periodic), y = y0 + j dy (j < ny). Row-major (ny, nx).
// Control volumes dx*dy*c_j with c_j = 1/2 on the two boundary rows, 1 inside.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace py = pybind11;
using Arr = py::array_t<double, py::array::c_style | py::array::forcecast>;

namespace {

struct Cell {
    long i0, i1, j0;
    double fx, fy;
};

inline Cell locate(double x, double y, double x0, double dx, long nx, double y0, double dy, long ny) {
    double u = (x - x0) / dx;
    double fu = std::floor(u);
    long i0 = static_cast<long>(fu) % nx;
    if (i0 < 0) i0 += nx;
    double v = (y - y0) / dy;
    if (v < 0) v = 0;
    if (v > ny - 1) v = ny - 1;
    long j0 = static_cast<long>(std::floor(v));
    if (j0 > ny - 2) j0 = ny - 2;
    return Cell{i0, (i0 + 1) % nx, j0, u - fu, v - j0};
}

// Bilinear spreading of per-grain quantities q onto the nodes: returns sum_i w_in q_i, shape (ny, nx).
Arr spread(Arr x, Arr y, Arr q, double x0, double dx, long nx, double y0, double dy, long ny) {
    auto X = x.unchecked<1>(), Y = y.unchecked<1>(), Q = q.unchecked<1>();
    if (X.shape(0) != Y.shape(0) || X.shape(0) != Q.shape(0)) throw std::invalid_argument("spread: lengths differ");
    if (nx < 1 || ny < 2) throw std::invalid_argument("spread: need nx >= 1, ny >= 2");
    Arr out({ny, nx});
    auto O = out.mutable_unchecked<2>();
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) O(j, i) = 0.0;
    for (py::ssize_t k = 0; k < X.shape(0); ++k) {
        Cell c = locate(X(k), Y(k), x0, dx, nx, y0, dy, ny);
        double w = Q(k);
        O(c.j0, c.i0) += w * (1 - c.fx) * (1 - c.fy);
        O(c.j0, c.i1) += w * c.fx * (1 - c.fy);
        O(c.j0 + 1, c.i0) += w * (1 - c.fx) * c.fy;
        O(c.j0 + 1, c.i1) += w * c.fx * c.fy;
    }
    return out;
}

// Bilinear interpolation of node fields f (nf, ny, nx) at points: returns (nf, n).
Arr interpolate(Arr f, Arr x, Arr y, double x0, double dx, double y0, double dy) {
    auto F = f.unchecked<3>();
    auto X = x.unchecked<1>(), Y = y.unchecked<1>();
    long nf = F.shape(0), ny = F.shape(1), nx = F.shape(2);
    Arr out({nf, static_cast<long>(X.shape(0))});
    auto O = out.mutable_unchecked<2>();
    for (py::ssize_t k = 0; k < X.shape(0); ++k) {
        Cell c = locate(X(k), Y(k), x0, dx, nx, y0, dy, ny);
        for (long m = 0; m < nf; ++m)
            O(m, k) = F(m, c.j0, c.i0) * (1 - c.fx) * (1 - c.fy) + F(m, c.j0, c.i1) * c.fx * (1 - c.fy) +
                      F(m, c.j0 + 1, c.i0) * (1 - c.fx) * c.fy + F(m, c.j0 + 1, c.i1) * c.fx * c.fy;
    }
    return out;
}

// Banded LU without pivoting (the matrix is an M-matrix), band half-width b, n unknowns, in place.
void banded_solve(std::vector<double>& A, std::vector<double>& rhs, long n, long b) {
    const long w = 2 * b + 1;
    auto at = [&](long r, long c) -> double& { return A[r * w + (c - r + b)]; };
    for (long k = 0; k < n; ++k) {
        double piv = at(k, k);
        if (piv == 0.0) throw std::runtime_error("banded_solve: zero pivot");
        long rmax = std::min(n - 1, k + b);
        for (long r = k + 1; r <= rmax; ++r) {
            double m = at(r, k) / piv;
            if (m == 0.0) continue;
            for (long c = k; c <= std::min(n - 1, k + b); ++c) at(r, c) -= m * at(k, c);
            rhs[r] -= m * rhs[k];
        }
    }
    for (long k = n - 1; k >= 0; --k) {
        double s = rhs[k];
        for (long c = k + 1; c <= std::min(n - 1, k + b); ++c) s -= at(k, c) * rhs[c];
        rhs[k] = s / at(k, k);
    }
}

// One theta-step of  beta*phi dP/dt = (1/eta) div(k grad P) - src  (src = div u_s [1/s], Eq. 6 times beta*phi)
// P (ny, nx) at time n; phi, k, src (ny, nx); base pressure at n and n+1; theta = 1 backward Euler,
// 1/2 Crank-Nicolson, 0 explicit. Face permeabilities are harmonic means. Returns P at n+1.
Arr theta_step(Arr P, Arr phi, Arr k, Arr src, double pb_old, double pb_new, double beta, double eta,
               double dt, double theta, double dx, double dy) {
    auto Pn = P.unchecked<2>(), PH = phi.unchecked<2>(), K = k.unchecked<2>(), S = src.unchecked<2>();
    const long ny = Pn.shape(0), nx = Pn.shape(1);
    const long n = (ny - 1) * nx;                    // unknowns: rows 1..ny-1
    const long b = nx;                                // band half-width (periodic wrap lies within nx)
    auto hm = [](double a, double c) { return (a > 0 && c > 0) ? 2 * a * c / (a + c) : 0.0; };
    std::vector<double> A(static_cast<size_t>(n) * (2 * b + 1), 0.0), rhs(n, 0.0);
    auto idx = [&](long j, long i) { return (j - 1) * nx + ((i % nx) + nx) % nx; };
    auto at = [&](long r, long c) -> double& { return A[r * (2 * b + 1) + (c - r + b)]; };
    auto Pold = [&](long j, long i) { return j == 0 ? pb_old : Pn(j, ((i % nx) + nx) % nx); };
    for (long j = 1; j < ny; ++j) {
        const double cj = (j == ny - 1) ? 0.5 : 1.0;
        for (long i = 0; i < nx; ++i) {
            const long r = idx(j, i);
            const long ip = (i + 1) % nx, im = (i + nx - 1) % nx;
            // conductances (face k / eta) * area / distance, per control volume dx*dy*cj
            const double vol = dx * dy * cj;
            double gxp = (nx > 1) ? hm(K(j, i), K(j, ip)) * dy * cj / dx / eta / vol : 0.0;
            double gxm = (nx > 1) ? hm(K(j, i), K(j, im)) * dy * cj / dx / eta / vol : 0.0;
            double gym = hm(K(j, i), K(j - 1, i)) * dx / dy / eta / vol;
            double gyp = (j < ny - 1) ? hm(K(j, i), K(j + 1, i)) * dx / dy / eta / vol : 0.0;
            const double store = beta * PH(j, i) / dt;
            // explicit part: (1-theta) L P^n
            double lp = gxp * (Pold(j, i + 1) - Pold(j, i)) + gxm * (Pold(j, i - 1) - Pold(j, i)) +
                        gym * (Pold(j - 1, i) - Pold(j, i));
            if (j < ny - 1) lp += gyp * (Pold(j + 1, i) - Pold(j, i));
            rhs[r] = store * Pn(j, i) + (1 - theta) * lp - S(j, i);
            double diag = store + theta * (gxp + gxm + gym + gyp);
            at(r, r) += diag;
            if (theta > 0) {
                if (nx > 1) {
                    at(r, idx(j, ip)) -= theta * gxp;
                    at(r, idx(j, im)) -= theta * gxm;
                }
                if (j - 1 >= 1) at(r, idx(j - 1, i)) -= theta * gym;
                else rhs[r] += theta * gym * pb_new;
                if (j < ny - 1) at(r, idx(j + 1, i)) -= theta * gyp;
            }
        }
    }
    Arr out({ny, nx});
    auto O = out.mutable_unchecked<2>();
    if (theta > 0) {
        banded_solve(A, rhs, n, b);
    } else {
        for (long r = 0; r < n; ++r) {
            if (at(r, r) == 0.0) throw std::runtime_error("explicit step with zero storage (beta = 0)");
            rhs[r] /= at(r, r);
        }
    }
    for (long i = 0; i < nx; ++i) O(0, i) = pb_new;
    for (long j = 1; j < ny; ++j)
        for (long i = 0; i < nx; ++i) O(j, i) = rhs[idx(j, i)];
    return out;
}

// Node pressure gradient: central differences, periodic in x (zero if nx <= 2), one-sided at the base
// row, zero on the no-flux top row. Checked by physics/pore_fluid_ref.py gradient (tests/test_pore_fluid_numerics.py compares them).
void gradient(const double* P, long ny, long nx, double dx, double dy, double* gx, double* gy) {
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const long c = j * nx + i;
            gx[c] = nx > 2 ? (P[j * nx + (i + 1) % nx] - P[j * nx + (i + nx - 1) % nx]) / (2 * dx) : 0.0;
            if (j == 0) gy[c] = (P[nx + i] - P[i]) / dy;
            else if (j == ny - 1) gy[c] = 0.0;
            else gy[c] = (P[(j + 1) * nx + i] - P[(j - 1) * nx + i]) / (2 * dy);
        }
}

// One whole coupling in a single call (the numpy path of engines.pore_fluid, fused to save ~15 array
// round trips): porosity from the disk areas of all points, compaction source from phi_prev over dt_f,
// Carman-Kozeny k (Eq. 7), theta-step of P (skipped when dt_f <= 0), gradient, and the drag
// -V_i/(1-phi) grad P (Eq. 8) on the first n_drag points. Returns (P, phi, fx, fy).
py::tuple couple(Arr x, Arr y, Arr area, Arr vol_i, Arr P, Arr phi_prev, double k_c, double beta, double eta,
                 double dt_f, double theta, double pb_old, double pb_new, double dx, long nx, double y0,
                 double dy, long ny, double phi_max, long n_drag, double phi_min, double ck_exponent) {
    Arr solid = spread(x, y, area, 0.0, dx, nx, y0, dy, ny);
    auto S = solid.mutable_unchecked<2>();
    auto PP = phi_prev.unchecked<2>();
    Arr phi({ny, nx}), src({ny, nx}), k({ny, nx});
    auto PH = phi.mutable_unchecked<2>(), SR = src.mutable_unchecked<2>(), K = k.mutable_unchecked<2>();
    for (long j = 0; j < ny; ++j) {
        const double cv = (j == 0 || j == ny - 1) ? 0.5 * dx * dy : dx * dy;
        for (long i = 0; i < nx; ++i) {
            double ph = 1.0 - S(j, i) / cv;
            ph = ph < phi_min ? phi_min : (ph > phi_max ? phi_max : ph);
            PH(j, i) = ph;
            SR(j, i) = dt_f > 0 ? (ph - PP(j, i)) / ((1.0 - ph) * dt_f) : 0.0;
            const double num = ck_exponent == 2.0 ? (1 + 2 * ph) * (1 + 2 * ph) : std::pow(1 + 2 * ph, ck_exponent);
            K(j, i) = k_c * num / ((1 - ph) * (1 - ph));
        }
    }
    Arr Pn = dt_f > 0 ? theta_step(P, phi, k, src, pb_old, pb_new, beta, eta, dt_f, theta, dx, dy) : Arr(P);
    std::vector<double> gx(ny * nx), gy(ny * nx);
    auto Pv = Pn.unchecked<2>();
    gradient(Pv.data(0, 0), ny, nx, dx, dy, gx.data(), gy.data());
    auto X = x.unchecked<1>(), Y = y.unchecked<1>(), V = vol_i.unchecked<1>();
    Arr fx(n_drag), fy(n_drag);
    auto FX = fx.mutable_unchecked<1>(), FY = fy.mutable_unchecked<1>();
    for (long n = 0; n < n_drag; ++n) {
        Cell c = locate(X(n), Y(n), 0.0, dx, nx, y0, dy, ny);
        const double w00 = (1 - c.fx) * (1 - c.fy), w01 = c.fx * (1 - c.fy), w10 = (1 - c.fx) * c.fy,
                     w11 = c.fx * c.fy;
        const long a = c.j0 * nx + c.i0, b = c.j0 * nx + c.i1, d = (c.j0 + 1) * nx + c.i0, e = (c.j0 + 1) * nx + c.i1;
        const double g1 = gx[a] * w00 + gx[b] * w01 + gx[d] * w10 + gx[e] * w11;
        const double g2 = gy[a] * w00 + gy[b] * w01 + gy[d] * w10 + gy[e] * w11;
        const double ph = PH(c.j0, c.i0) * w00 + PH(c.j0, c.i1) * w01 + PH(c.j0 + 1, c.i0) * w10 + PH(c.j0 + 1, c.i1) * w11;
        const double fac = -V(n) / (1.0 - ph);
        FX(n) = fac * g1;
        FY(n) = fac * g2;
    }
    return py::make_tuple(Pn, phi, fx, fy);
}

}  // namespace

PYBIND11_MODULE(porefluid_native, m) {
    m.doc() = "Grain<->grid bilinear transfers and theta-scheme pressure solve (paper Eq. 6)";
    m.def("spread", &spread, "bilinear spreading of grain quantities onto nodes");
    m.def("interpolate", &interpolate, "bilinear interpolation of node fields at points");
    m.def("theta_step", &theta_step, "one theta-scheme step of the pore-pressure equation");
    m.def("couple", &couple, "one whole grain-fluid coupling: porosity, source, k, solve, drag",
          py::arg("x"), py::arg("y"), py::arg("area"), py::arg("vol_i"), py::arg("P"), py::arg("phi_prev"),
          py::arg("k_c"), py::arg("beta"), py::arg("eta"), py::arg("dt_f"), py::arg("theta"), py::arg("pb_old"),
          py::arg("pb_new"), py::arg("dx"), py::arg("nx"), py::arg("y0"), py::arg("dy"), py::arg("ny"),
          py::arg("phi_max"), py::arg("n_drag"), py::arg("phi_min") = 0.0, py::arg("ck_exponent") = 2.0);
}
