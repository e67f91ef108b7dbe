"""Error norms of a run against a reference run of the same scene (used by the accuracy study).

All functions take the ``series``/``profiles`` dicts of :func:`store.runfile.read_run`. Series are
compared on the reference's sample times (linear interpolation of the other run), over the forcing part
(t_forcing >= 0) only.
"""
import numpy as np

__all__ = ["relative_l2", "velocity_error", "porosity_error", "pressure_error", "series_on", "swing_error",
           "scaled_error"]


def series_on(t_ref, t, y):
    """y(t) interpolated at t_ref."""
    return np.interp(t_ref, t, y)


def relative_l2(a, b):
    """||a - b||_2 / ||b||_2 (b the reference); nan if b is identically zero."""
    nb = np.linalg.norm(b)
    return float(np.linalg.norm(a - b) / nb) if nb > 0 else float("nan")


def _forcing(s):
    return s["t_forcing"] >= 0


def velocity_error(s, ref, vstar):
    """(relative L2 of the top-wall vx trace, max |dV|/V*) against the reference, forcing part."""
    m = _forcing(ref)
    v = series_on(ref["t"][m], s["t"], s["vx_top"])
    return relative_l2(v, ref["vx_top"][m]), float(np.max(np.abs(v - ref["vx_top"][m])) / vstar)


def porosity_error(s, ref):
    """max |phi - phi_ref| of the layer porosity over the forcing part."""
    m = _forcing(ref)
    return float(np.max(np.abs(series_on(ref["t"][m], s["t"], s["phi"]) - ref["phi"][m])))


def pressure_error(s, ref, sigma0):
    """max |P_mean - P_mean_ref| / sigma0 and max |P_top - P_top_ref| / sigma0 over the forcing part."""
    m = _forcing(ref)
    out = []
    for key in ("P_mean", "P_top"):
        out.append(float(np.max(np.abs(series_on(ref["t"][m], s["t"], s[key]) - ref[key][m])) / sigma0))
    return tuple(out)


def swing_error(s, ref, key):
    """max |x - x_ref| over the forcing part / the reference's swing (max - min) there: the error of a response
    (the layer's thickness h) in units of the response itself; nan for a reference that does not move."""
    m = _forcing(ref)
    x, xr = series_on(ref["t"][m], s["t"], s[key]), np.asarray(ref[key])[m]
    swing = float(np.max(xr) - np.min(xr))
    return float(np.max(np.abs(x - xr)) / swing) if swing > 0 else float("nan")


def scaled_error(s, ref, key, scale):
    """max |x - x_ref| / scale over the forcing part (a pore pressure over the imposed swing, Pa)."""
    m = _forcing(ref)
    return float(np.max(np.abs(series_on(ref["t"][m], s["t"], s[key]) - np.asarray(ref[key])[m])) / scale)
