"""The wet layer's pore-pressure lag behind its base (docs/results.md, "The pressure lag is the skeleton's
storage"): on a ramp, the lag of the top's pressure against Table 1's diffusion estimate and the skeleton's
storage; on a cycle, the top's share and phase of the base's swing and the storage a column needs to give it.
Pure: (attrs, series, profiles) in."""
import cmath

import numpy as np
from scipy.optimize import fsolve

from analysis.cycles import harmonic_ratio
from physics.fluid import column_response, diffusivity, ramp_lag, skeleton_storage
from physics.pore_fluid_ref import carman_kozeny
from configs import params_of


WINDOW = (0.25, 0.5)    # fractions of the time to the first slip: after ~3 diffusion times, well before it


MIN_SAMPLES_PER_PERIOD = 10   # a cyclic record's series resolve the forcing frequency (records: <= 1200 rows)


STORAGE_RANGE = (0.05, 50.0)  # S / (beta phi) searched for the storage that fits a cyclic run


def lags(attrs, s, prof, t_first):
    """(measured, Table 1, rows with beta phi, rows with beta phi + skeleton, skeleton over beta phi), the
    lags over sigma0, for one wet ramp: attrs, series, profiles of its record or run file."""
    c = params_of(attrs)
    s0, beta, eta, k_mean = c.load.sigma0, c.fluid.beta, c.fluid.eta, c.fluid.k_mean
    exponent = c.fluid.carman_kozeny_exponent
    ta, tb = (f * t_first for f in WINDOW)
    t = np.asarray(s["t"])
    m = (t >= ta) & (t <= tb)
    pb = np.asarray(s["P_base"])
    rate = float(np.polyfit(t[m], pb[m], 1)[0])        # [Pa/s] as run (a preset may scale time: small x 9)
    measured = float(np.mean(pb[m] - np.asarray(s["P_top"])[m]))
    tp = np.asarray(prof["t"])
    ia, ib = int(np.argmin(abs(tp - ta))), int(np.argmin(abs(tp - tb)))
    phi = np.asarray(prof["phi_grid"])
    phi = phi.mean(axis=-1) if phi.ndim == 3 else phi            # row means (a record keeps them; a run file: x)
    rows = 0.5 * (phi[ia] + phi[ib])
    dy = float(np.mean(np.asarray(prof["grid_dy"])[ia:ib + 1]))
    h = dy * (rows.size - 1)
    k = carman_kozeny(rows, run_k_c(attrs), exponent)
    dP = rate * (tp[ib] - tp[ia])
    skeleton = skeleton_storage(phi[ia], phi[ib], dP)
    table1 = rate * h ** 2 / (2 * diffusivity(k_mean, beta, eta, attrs["phi0"]))     # Table 1's r h^2 / (2 D)
    return (measured / s0, table1 / s0, ramp_lag(beta * rows, k, dy, rate, eta) / s0,
            ramp_lag(beta * rows + skeleton, k, dy, rate, eta) / s0, float(np.mean(skeleton) / np.mean(beta * rows)))


def run_k_c(attrs):
    """The Carman-Kozeny constant k_c [m2] the run itself used (engines/pore_fluid.py calibrates it on its grid's
    initial porosity, ``phi0_grid``, and stores it): the analysis reads the permeability the run had, not one
    re-calibrated on another porosity."""
    return float(attrs["k_c"])


def at_sliding(attrs, s, sliding):
    """σ'n/σ0 at the wet ramp's onset of continuous sliding (``sliding``: σ0 - P_base then, its summary's),
    reckoned with the base, the layer's mean and the top pore pressure."""
    s0 = params_of(attrs).load.sigma0
    sig = np.asarray(s["sigma_n"])
    i = int(np.argmin(abs((sig - np.asarray(s["P_base"])) / s0 - sliding)))     # P_base rises monotonically
    return tuple(float(sig[i] - s[k][i]) / s0 for k in ("P_base", "P_mean", "P_top"))


def penetration(attrs, s):
    """(complex P_top / P_base at the forcing frequency over the whole cycles after the start, cycles used),
    or None when the series hold fewer than MIN_SAMPLES_PER_PERIOD samples a period."""
    ratio, n = harmonic_ratio(s["t"], s["P_top"], s["P_base"], attrs["period"], attrs["ramp_time"],
                              MIN_SAMPLES_PER_PERIOD)
    return None if np.isnan(ratio) else (ratio, n)


def table1_column(attrs):
    """(omega [rad/s], h0 [m], Table 1's diffusivity D [m2/s]) of a cyclic run's column."""
    c = params_of(attrs)
    return (2 * np.pi / attrs["period"], attrs["h0"],
            diffusivity(c.fluid.k_mean, c.fluid.beta, c.fluid.eta, attrs["phi0"]))


def storage_fits(ratio, attrs):
    """(S/(beta phi0) giving the modulus of ratio, giving its phase lag; NaN where none in STORAGE_RANGE) for
    a column of the layer's h0 and Table 1's k, eta, beta (physics/fluid.py column_response). The model's
    modulus falls and its lag grows with S: each is read at its first crossing on a fine grid of S, the
    lag unwrapped (a measured phase above 0 is a lag past pi)."""
    w, h, d1 = table1_column(attrs)
    x = np.geomspace(*STORAGE_RANGE, 4000)
    model = column_response(w, h, d1 / x)
    lag = -np.unwrap(np.angle(model))
    measured_lag = -cmath.phase(ratio) % (2 * np.pi)

    def first(curve, target):
        i = np.nonzero(np.diff(np.sign(curve - target)))[0]
        return float(x[i[0]]) if i.size else float("nan")
    return first(abs(model), abs(ratio)), first(lag, measured_lag)


def complex_storage(ratio, attrs, guess=(2.0, -0.5)):
    """Complex S/(beta phi0) for which the column (physics/fluid.py column_response, the layer's h0, Table 1's
    k, eta, beta) gives ratio exactly, modulus and phase both: S' stores, -S'' (> 0) is a skeleton whose
    dilation lags the pressure (a loss). NaN if no root is found near ``guess``."""
    w, h, d1 = table1_column(attrs)

    def g(v):
        z = column_response(w, h, d1 / complex(v[0], v[1])) - ratio
        return [z.real, z.imag]
    v, info, ok, _ = fsolve(g, guess, full_output=True)
    return complex(v[0], v[1]) if ok == 1 and abs(complex(*g(v))) < 1e-6 * abs(ratio) else complex(np.nan, np.nan)
